#pragma once
// A small text file read whole (run.yaml and the like); "" where it cannot be read, for callers to
// which a missing file is the same as an empty one. The bed and VTP readers have their own, with
// their own error messages.
#include <fstream>
#include <sstream>
#include <string>

namespace crushbox {

inline std::string read_text_file(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

} // namespace crushbox
