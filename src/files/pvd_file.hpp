#pragma once
// frames/frames.pvd (docs/output-files.md): the ParaView collection of a run's frames/NNNN.vtp, so
// that ParaView opens the run as one time series (File > Open frames/frames.pvd), each frame at its
// simulated time in s, its file named from the collection's folder:
//   <VTKFile type="Collection" version="0.1">
//     <Collection>
//       <DataSet timestep="0.51" part="0" file="0000.vtp"/>
//       ...
// The same collection is also written at the run's top, frames.pvd, its files "frames/0000.vtp".
// Rewritten (atomically) each time a frame is saved; a frame saved again after a resume replaces
// those from its index on.
#include <string>
#include <vector>

namespace crushbox {

struct PvdEntry {
    int index = 0;          // NNNN of frames/NNNN.vtp
    double time_s = 0;      // the frame's simulated time
};

// the entries of a collection written by write_pvd (none if the file is missing)
std::vector<PvdEntry> read_pvd(const std::string& path);

// the collection of `entries`, written atomically, each frame's file named `folder` + "NNNN.vtp"
// ("" for frames/frames.pvd, "frames/" for the run's frames.pvd)
void write_pvd(const std::string& path, const std::vector<PvdEntry>& entries, const std::string& folder);

// adds frame `index` at `time_s` to the collection at `path`, dropping entries from `index` on
void add_to_pvd(const std::string& path, int index, double time_s, const std::string& folder);

} // namespace crushbox
