#pragma once
// Beds made by another sweep (`crushbox sweep FILE --beds-from DIR`, docs/sweeps.md): two sweeps of
// the same bed scenario per the same keys want the same beds (a bed run is deterministic), so a
// sweep may copy a finished bed from another sweep folder instead of making it again, where that
// bed was made at the settings this sweep's bed run would be (run_settings.hpp: the same physics
// revision and resolved bed scenario, paths aside).
#include <string>
#include <vector>

#include "sweep/sweep_jobs.hpp"

namespace crushbox {

// Copies into this sweep's folder each bed among `jobs` that is not made here yet (no run and no
// checkpoint in its folder) and that `from_dir` holds finished (exit status 0) at the same settings,
// the whole bed folder (bed.bed, run.yaml, its other files). A bed there at other settings is left
// with a line on stderr saying why (unless `quiet`); one not there is made as usual. Returns how many
// were copied. `from_dir` is a folder (sweep_command checks it before the sweep folder is written).
int take_beds_from(const std::string& from_dir, const std::vector<SweepJob>& jobs, bool quiet);

} // namespace crushbox
