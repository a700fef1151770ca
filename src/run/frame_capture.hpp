#pragma once
// Taking a Frame (src/model/frame.hpp) of the run as it stands, and saving it as frames/NNNN.vtp and
// pictures at each output.frames_at depth and at the end (docs/output-files.md).
#include "model/frame.hpp"
#include "run/run_context.hpp"

namespace crushbox {

Frame capture_frame(const RunContext& ctx, int index);

// true when the last pile's last step saved a frame (its final depth is in output.frames_at, or
// within its last advance, or an output.frames_every frame fell on it): the end frame would repeat it
bool frame_saved_at_end(const RunContext& ctx);

// writes frames/NNNN.vtp (output.vtk) and the three snapshots (output.images); ctx.frames_written + 1
void save_frame(RunContext& ctx);

} // namespace crushbox
