#include "files/bed_format.hpp"

#include <cstdio>

namespace crushbox::bed_format {

std::string num(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// a comma-joined list of numbers ("-": none)
std::vector<double> real_list(const BedReader& r, const Token& t, const std::string& what)
{
    std::vector<double> values;
    if (t.text == "-") return values;
    for (std::size_t from = 0; from <= t.text.size();) {
        const std::size_t comma = std::min(t.text.find(',', from), t.text.size());
        values.push_back(r.real(Token{t.text.substr(from, comma - from), t.column + int(from)}, what));
        from = comma + 1;
    }
    return values;
}

} // namespace crushbox::bed_format
