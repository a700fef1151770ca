#pragma once
// A sweep file (docs/sweeps.md) as plain structs: a base scenario, an optional bed scenario made once
// per value of its `per` keys, a grid of --set values, and what gather groups and charts.
// Read by third_party_adapters/yaml/yaml_sweep, expanded by sweep_grid, constant afterwards.
#include <string>
#include <vector>

namespace crushbox {

// one --set KEY=VALUE of a run
struct Setting {
    std::string key;     // dotted scenario key, e.g. piles.0.shape
    std::string value;   // the YAML scalar as written in the sweep file, e.g. 1.0e-5
};

// one key of the grid and the values it takes, in file order
struct GridAxis {
    std::string key;
    std::vector<std::string> values;
};

struct SweepSpec {
    std::string name;                       // `sweep:`; default output folder runs/<name>
    std::string file;                       // the sweep file as the user named it
    std::string folder;                     // that file's folder (scenario paths are relative to it)
    std::string scenario;                   // base scenario, as written
    bool has_bed = false;                   // bed.scenario: a bed run per value of the per keys
    std::string bed_scenario;               // bed.scenario, as written
    std::vector<std::string> bed_per;       // bed.per: grid keys the bed depends on
    // bed.sweep instead of bed.scenario: each drive goes on from the final.bed of a run of another
    // sweep (docs/sweeps.md, "Going on from another sweep's runs"): that sweep file, as written
    // (relative to this one), and bed.run, its grid values that this grid's per keys do not give
    std::string bed_sweep;
    std::vector<Setting> bed_run;
    std::vector<GridAxis> grid;             // every combination is one run
    std::vector<std::string> group_by;      // grid keys that make a group in groups.csv
    std::vector<std::string> figures{"final_total_N"};   // summary.yaml figures charted per group
    // `study:` a folder (relative to the sweep file) that keeps each finished run's small files and
    // the tables across sweeps, machines and days (docs/sweeps.md); "" = none
    std::string study;
};

} // namespace crushbox
