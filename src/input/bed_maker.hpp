#pragma once
// Which shipped scenario makes a missing bed, so that the error for a sample.bed that does not
// exist can name the command that makes it (docs/scenario-guide.md, "Scenarios").
#include <string>

namespace crushbox {

// The scenario file (*.yaml) in `scenario_folder` or the folder above it, other than `reader` (the
// scenario that reads the bed), whose preparation.save_bed, taken relative to that file, is
// `bed_path`; the first by name, or "" when none is. The path is given relative to the working
// directory when it lies under it. The files are read as text: a line's `save_bed:` value (block or
// flow style, quoted or not), a comment (a `#` at a line's start or after a blank) left out.
std::string find_bed_maker(const std::string& bed_path, const std::string& scenario_folder,
                           const std::string& reader = "");

} // namespace crushbox
