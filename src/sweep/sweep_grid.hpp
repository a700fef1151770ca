#pragma once
// The runs of a sweep: every combination of the grid (the first key varies slowest, as nested loops
// in file order), each in its own folder named by its values, and the bed runs the drives start from.
//
// Folder names: "key=value,key=value" in grid order. Letters, digits and . _ + - are kept; every
// other byte of a key or value (/, =, %, :, a comma inside a value, ...) is written %XX (hex), so a
// name is one filesystem-safe path component and reads back unambiguously. A bed run's folder is
// beds/<its per values> the same way, or beds/shared when the bed depends on no key.
#include <string>
#include <vector>

#include "model/sweep_spec.hpp"

namespace crushbox {

// the bed file's name in a bed run's folder
inline constexpr const char* bed_file_name = "bed.bed";

struct BedRun {
    int index = 0;
    std::vector<Setting> settings;   // the `per` keys' values, in grid order
    std::string folder;              // relative to the sweep folder: beds/seed=1
    std::string bed_file() const { return folder + "/" + bed_file_name; }   // where its save_bed is redirected
};

struct DriveRun {
    int index = 0;
    std::vector<Setting> settings;   // one value of every grid key, in grid order
    std::string folder;              // relative to the sweep folder: piles.0.shape=flat,seed=1
    int bed = -1;                    // index into SweepPlan::beds; -1 without a bed
};

struct SweepPlan {
    std::vector<BedRun> beds;
    std::vector<DriveRun> runs;
};

// percent-encoding of one key or value (see above)
std::string encode_folder_part(const std::string& text);
// "key=value,key=value"
std::string folder_name(const std::vector<Setting>& settings);

// the grid's combinations, and one bed run per distinct combination of the per keys
SweepPlan expand_grid(const SweepSpec& spec);

} // namespace crushbox
