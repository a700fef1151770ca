#include "input_error.hpp"

namespace crushbox {

std::string format_problem(const Problem& p)
{
    std::string s = "crushbox: error: " + p.file;
    if (p.line > 0) s += ":" + std::to_string(p.line) + ":" + std::to_string(p.column);
    s += ": ";
    if (!p.key_path.empty()) s += p.key_path + ": ";
    s += p.message;
    return s;
}

static std::string join(const std::vector<Problem>& problems)
{
    std::string s;
    for (const Problem& p : problems) s += (s.empty() ? "" : "\n") + format_problem(p);
    return s;
}

InputError::InputError(std::vector<Problem> problems)
    : std::runtime_error(join(problems)), problems_(std::move(problems))
{
}

} // namespace crushbox
