#include "model/input_error.hpp"
#include "model/text_join.hpp"

namespace crushbox {

std::string format_location(const Problem& p)
{
    std::string s = p.file;
    if (p.line > 0) s += ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
    s += ": ";
    if (!p.key_path.empty()) s += p.key_path + ": ";
    s += p.message;
    return s;
}

namespace {

std::string format_located(const char* level, const Problem& p)
{
    return std::string("crushbox: ") + level + ": " + format_location(p);
}

} // namespace

std::string format_problem(const Problem& p) { return format_located("error", p); }

std::string format_warning(const Problem& p) { return format_located("warning", p); }

void add_new_keys(std::vector<Problem>& problems, const std::vector<Problem>& later)
{
    const std::size_t first_count = problems.size();
    for (const Problem& p : later) {
        bool repeated = false;
        for (std::size_t i = 0; i < first_count && !repeated; ++i)
            repeated = !p.key_path.empty() && problems[i].key_path == p.key_path;
        if (!repeated) problems.push_back(p);
    }
}

InputError::InputError(std::vector<Problem> problems)
    : std::runtime_error(join_text(problems, "\n", format_problem)), problems_(std::move(problems))
{
}

} // namespace crushbox
