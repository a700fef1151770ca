#pragma once
// Writing a whole file so that no reader ever sees half of it: a temporary file in the same
// folder, then renamed over the target (POSIX rename is atomic). Beds, checkpoints, frames, YAML.
#include <string>

namespace crushbox {

// Throws std::runtime_error naming the path (and removes the temporary file) on any failure.
void write_file_atomically(const std::string& path, const std::string& text);

} // namespace crushbox
