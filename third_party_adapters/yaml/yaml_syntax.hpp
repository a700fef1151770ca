#pragma once
// A YAML file read whole and parsed, with a syntax error told as crushbox tells errors: the file,
// line and column, and when the file indents with a tab (which YAML forbids, and yaml-cpp reports
// only as "illegal block entry" or the like) the line of that tab.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "model/input_error.hpp"

namespace crushbox {

// the first line (from 1) whose indentation holds a tab, the error's own line first; 0 if none
inline int tab_indented_line(const std::string& text, int error_line)
{
    int first = 0, n = 0;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) {
        ++n;
        const std::size_t lead = line.find_first_not_of(" \t-");   // a list's dash is indentation too
        const std::string indent = line.substr(0, lead == std::string::npos ? line.size() : lead);
        if (indent.find('\t') == std::string::npos) continue;
        if (n == error_line) return n;
        if (!first) first = n;
    }
    return first;
}

// parses `path` (`what` names the file's kind in the message: "scenario", "sweep"); throws InputError
inline YAML::Node load_yaml_file(const std::string& path, const std::string& what)
{
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw InputError(Problem{path, 0, 0, "", "a folder, not a " + what + " file (a YAML file is needed)"});
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(Problem{path, 0, 0, "", "cannot read the " + what + " file (does it exist?)"});
    std::ostringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    try {
        return YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        std::string message = "YAML syntax error: " + e.msg;
        if (const int tab = tab_indented_line(text, e.mark.line + 1))
            message += " (line " + std::to_string(tab) + " is indented with a tab: YAML indents with spaces only)";
        throw InputError(Problem{path, e.mark.line + 1, e.mark.column + 1, "", message});
    }
}

} // namespace crushbox
