#pragma once
// The text of a bed file's lines, shared by its writer and reader (src/files/bed_file.cpp, and the
// run-state section of formats 3 and 4 in src/files/bed_state.cpp; the format is in bed_file.hpp): numbers
// written so that they read back exactly, and a reader of lines that turns every problem into an
// InputError at its line and column. Internal to src/files.
#include <algorithm>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "model/input_error.hpp"
#include "model/text_join.hpp"

namespace crushbox::bed_format {

constexpr const char* kKeyPath = "sample.bed";
constexpr int kDigits = 17;            // "%.17g": every double reads back exactly
constexpr std::size_t kQuoteMax = 40;  // characters of a foreign line quoted in a message

inline void append_number(std::string& out, double v)
{
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, kDigits);
    assert(r.ec == std::errc());
    out.append(buf, r.ptr);
}

inline void append_number(std::string& out, std::int64_t v) { out += std::to_string(v); }

// a comma-joined list, "-" when empty
template <class T> std::string joined(const std::vector<T>& values)
{
    std::string out;
    for (const T& v : values) {
        if (!out.empty()) out += ',';
        if constexpr (std::is_same_v<T, double>) append_number(out, v);
        else out += std::to_string(v);
    }
    return out.empty() ? "-" : out;
}

// One token of a line: its text and the 1-based column where it starts.
struct Token {
    std::string_view text;
    int column = 0;
};

// Reads the lines of a bed file in order, turning every problem into an InputError at its line.
class BedReader {
public:
    BedReader(std::string path, std::string text) : path_(std::move(path)), text_(std::move(text)) {}

    [[noreturn]] void fail(int line, int column, const std::string& message) const
    {
        // a bad last line without its line break is most likely a cut-off write
        const std::string cut = "file is truncated (line " + std::to_string(line) + " ends without a line break): ";
        throw InputError(Problem{path_, line, column, kKeyPath, (unterminated_ && line == line_ ? cut : "") + message});
    }
    [[noreturn]] void fail(const Token& t, const std::string& message) const { fail(line_, t.column, message); }

    int line() const { return line_; }
    std::size_t remaining() const { return text_.size() - std::min(pos_, text_.size()); }

    // The next line split into tokens; false at the end of the file.
    bool next(std::vector<Token>& tokens, std::string_view& raw)
    {
        if (pos_ >= text_.size()) {
            unterminated_ = false;
            return false;
        }
        std::size_t end = text_.find('\n', pos_);
        unterminated_ = end == std::string::npos;
        if (unterminated_) end = text_.size();
        raw = std::string_view(text_).substr(pos_, end - pos_);
        if (!raw.empty() && raw.back() == '\r') raw.remove_suffix(1);
        pos_ = end + 1;
        ++line_;
        tokens.clear();
        for (std::size_t i = 0; i < raw.size();) {
            if (raw[i] == ' ' || raw[i] == '\t') {
                ++i;
                continue;
            }
            std::size_t j = i;
            while (j < raw.size() && raw[j] != ' ' && raw[j] != '\t') ++j;
            tokens.push_back(Token{raw.substr(i, j - i), static_cast<int>(i) + 1});
            i = j;
        }
        return true;
    }

    // Whether the next line begins with the word `keyword` (the line is not read).
    bool next_begins(std::string_view keyword) const
    {
        if (pos_ >= text_.size()) return false;
        const std::string_view rest = std::string_view(text_).substr(pos_);
        return rest.size() > keyword.size() && rest.substr(0, keyword.size()) == keyword &&
               (rest[keyword.size()] == ' ' || rest[keyword.size()] == '\t');
    }

    // The next line, which must exist; `what` names what was expected there.
    std::vector<Token> require(const std::string& what)
    {
        std::vector<Token> tokens;
        std::string_view raw;
        if (!next(tokens, raw)) fail(line_, 0, "file is truncated: it ends after line " + std::to_string(line_) + ", where " + what + " was expected");
        return tokens;
    }

    // A `keyword value...` line with exactly `values` values.
    std::vector<Token> keyed(const std::string& keyword, std::size_t values, const std::string& shape)
    {
        std::vector<Token> t = require("'" + shape + "'");
        if (t.empty() || t[0].text != keyword || t.size() != values + 1)
            fail(line_, 1, "expected '" + shape + "', found '" + quote(t) + "'");
        return t;
    }

    double real(const Token& t, const std::string& what) const
    {
        double v = 0;
        const char* b = t.text.data();
        const char* e = b + t.text.size();
        const auto r = std::from_chars(b, e, v);
        if (r.ec != std::errc() || r.ptr != e) fail(t, what + " '" + std::string(t.text) + "' is not a number");
        if (!std::isfinite(v)) fail(t, what + " is " + std::string(t.text) + " (must be finite)");
        return v;
    }

    std::int64_t integer(const Token& t, const std::string& what, std::int64_t min, std::int64_t max) const
    {
        std::int64_t v = 0;
        const char* b = t.text.data();
        const char* e = b + t.text.size();
        const auto r = std::from_chars(b, e, v);
        if (r.ec != std::errc() || r.ptr != e) fail(t, what + " '" + std::string(t.text) + "' is not an integer");
        if (v < min || v > max) fail(t, what + " is " + std::to_string(v) + " (must be in [" + std::to_string(min) + ", " + std::to_string(max) + "])");
        return v;
    }

    // the tokens of a line joined by single spaces
    static std::string join(const std::vector<Token>& t)
    {
        return join_text(t, " ", [](const Token& k) { return std::string(k.text); });
    }
    // the same, cut short for a message
    static std::string quote(const std::vector<Token>& t)
    {
        const std::string s = join(t);
        return s.size() > kQuoteMax ? s.substr(0, kQuoteMax) + "..." : s;
    }

private:
    std::string path_;
    std::string text_;
    std::size_t pos_ = 0;
    int line_ = 0;
    bool unterminated_ = false;  // the current line is the last and has no "\n"
};

// a number for a message ("%.6g")
std::string num(double v);

// a comma-joined list of numbers ("-": none)
std::vector<double> real_list(const BedReader& r, const Token& t, const std::string& what);

} // namespace crushbox::bed_format
