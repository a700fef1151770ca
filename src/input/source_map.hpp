#pragma once
// Where each key of a scenario was written: lets checks made after reading name FILE:LINE:COLUMN.
#include <map>
#include <string>

#include "model/input_error.hpp"

namespace crushbox {

struct SourceMap {
    std::string file;                                        // the scenario file as named by the user
    std::map<std::string, std::pair<int, int>> marks;        // key path -> 1-based (line, column)
    std::map<std::string, std::string> overrides;            // key path -> "--set KEY=VALUE" that wrote it

    bool has(const std::string& path) const { return marks.count(path) || overrides.count(path); }

    // the "--set KEY=VALUE" that wrote `path` or a parent of it (a --set whose value is a mapping or
    // a list wrote every key inside it); nullptr when the file did
    const std::string* set_by(const std::string& path) const
    {
        for (std::string p = path;; p = p.substr(0, p.rfind('.'))) {
            if (auto o = overrides.find(p); o != overrides.end()) return &o->second;
            if (p.find('.') == std::string::npos) return nullptr;
        }
    }

    // A problem located at `path`, or at its nearest written parent.
    Problem at(const std::string& path, const std::string& message) const
    {
        for (std::string p = path;; p = p.substr(0, p.rfind('.'))) {
            if (auto o = overrides.find(p); o != overrides.end()) return Problem{o->second, 0, 0, path, message};
            if (auto m = marks.find(p); m != marks.end())
                return Problem{file, m->second.first, m->second.second, path, message};
            if (p.find('.') == std::string::npos) break;
        }
        return Problem{file, 0, 0, path, message};
    }
};

} // namespace crushbox
