#pragma once
// Bad user input: a list of problems, each located in a file, reported all at once.
// Turned into exit status 2 at the top of the program (docs/command-line.md).
#include <stdexcept>
#include <string>
#include <vector>

namespace crushbox {

struct Problem {
    std::string file;     // path as the user gave it
    int line = 0;         // 1-based; 0 when unknown
    int column = 0;       // 1-based; 0 when unknown
    std::string key_path; // dotted path such as "piles.0.width"; empty when the whole file is meant
    std::string message;  // what is wrong (what is allowed)
};

// "crushbox: error: FILE:LINE:COLUMN: KEY.PATH: what is wrong (what is allowed)"
std::string format_problem(const Problem& p);

// "crushbox: warning: FILE:LINE:COLUMN: KEY.PATH: what is probably not meant"
std::string format_warning(const Problem& p);

// "FILE:LINE:COLUMN: KEY.PATH: what is wrong", the two above without their prefix (":LINE:COLUMN"
// only when the line is known, "KEY.PATH: " only when a key is meant)
std::string format_location(const Problem& p);

// A value of the wrong kind, in the form of every message: "'fast' is not allowed (a number > 0,
// or auto)", "a mapping is not allowed (a list)"; `found` as the readers describe a node.
inline std::string not_allowed(const std::string& found, const std::string& allowed)
{
    return found + " is not allowed (" + allowed + ")";
}

// Appends the problems of `later` whose key has no problem in `problems` yet: a key that could not
// be read keeps its default, and a check of that default would only add a made-up second error.
void add_new_keys(std::vector<Problem>& problems, const std::vector<Problem>& later);

class InputError : public std::runtime_error {
public:
    explicit InputError(std::vector<Problem> problems);
    explicit InputError(Problem problem) : InputError(std::vector<Problem>{std::move(problem)}) {}
    const std::vector<Problem>& problems() const { return problems_; }

private:
    std::vector<Problem> problems_;
};

} // namespace crushbox
