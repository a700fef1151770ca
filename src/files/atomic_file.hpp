#pragma once
// Writing a whole file so that no reader ever sees half of it: a temporary file in the same
// folder, then renamed over the target (POSIX rename is atomic). Beds, checkpoints, frames, YAML.
#include <stdexcept>
#include <string>

namespace crushbox {

// an output file that cannot be written (full disk, removed folder): exit status 2, docs/command-line.md
class WriteError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Throws WriteError naming the path (and removes the temporary file) on any failure.
void write_file_atomically(const std::string& path, const std::string& text);

} // namespace crushbox
