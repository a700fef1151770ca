#pragma once
// frames/NNNN.vtp (docs/output-files.md): one Frame as VTK XML PolyData, ASCII, that ParaView opens and
// that `crushbox render DIR` reads back (read_vtp reads this layout only, not VTK files in general).
//
// Layout: one <Piece>, numbers in the shortest form that reads back to the same double.
//   Points     the disc centres (z = 0) first, then the points of each polyline in order, then
//              the two ends (a, b) of each contact
//   Verts      one vertex cell per disc
//   Lines      one polyline cell per FramePolyline (walls and piles, in Frame::lines order),
//              then one two-point line cell per contact (a -> b)
//   PointData  radius (m), generation, velocity (m/s, 3 components), max_force_N (N), id;
//              on polyline and contact points: radius 0, generation -1, velocity 0, force 0, id -1
//   CellData   (verts first, then lines, as VTK orders cells)
//              kind: 0 disc, 1 wall or pile polyline, 2 contact
//              normal_N (N): the contact's normal force; 0 on the other cells
//   FieldData  TimeValue (s, ParaView's time), frame_index, depth_m (m), pile (string),
//              container_size (m, width and height), pile_axes (m, one tuple per pile),
//              line_names (string, one tuple per polyline cell)
// Strings are VTK's ASCII form of a String array: the character codes, each string ended by 0.
#include <string>

#include "model/frame.hpp"

namespace crushbox {

// CellData "kind" (see above)
constexpr int kind_disc = 0;
constexpr int kind_polyline = 1;
constexpr int kind_contact = 2;

// writes path + ".tmp", then renames it over path (a reader never sees half a frame);
// throws std::runtime_error when the file cannot be written
void write_vtp(const std::string& path, const Frame& frame);

// the Frame that write_vtp wrote; throws std::runtime_error naming the file and what is wrong
// when it is unreadable or not in the layout above
Frame read_vtp(const std::string& path);

} // namespace crushbox
