#pragma once
// Bed files: a prepared sample saved by `preparation.save_bed` and read by `sample.bed` (docs/beds-and-resume.md).
//
// Format `crushbox-bed`, version 1, or 2 for a bed with shear springs (the soft method), or 4 (3
// before piles carried their figures) for a run's end state (`final.bed`: springs, the run's step
// and time, and the piles where they stopped). ASCII text, one record per line, fields separated by one space
// and lines ended by "\n" (reading also takes runs of spaces or tabs, and "\r\n"). SI units. Every real
// number is written as printf "%.17g" writes it in the C locale (17 significant digits: it reads
// back as the same double), so write -> read -> write gives the same bytes. Example:
//
//     crushbox-bed 1
//     container 0.40000000000000002 0.80000000000000004
//     next_id 6502
//     discs 2
//     columns id x_m y_m radius_m generation vx_m_s vy_m_s omega_rad_s
//     0 0.0037665466540427002 0.0035201935010541999 0.0030000000000000001 0 0 0 0
//     6501 0.010999999999999999 0.0032000000000000002 0.0015 1 -0.0011999999999999999 0 0.25
//     end 2
//
// line 1      `crushbox-bed VERSION`: the magic word and the format version (an integer)
// container   width and height of the open-topped box, m; bottom-left corner at (0, 0)
// next_id     the id the next new disc (fragment) will get; greater than every id in the file,
//             at most 2147483647
// discs       N, the number of disc lines that follow the columns line
// columns     the fixed column names, exactly as above
// disc lines  N lines: id (integer >= 0, unique), centre x and y (m), radius (m, > 0),
//             generation (integer >= 0; 0 original, parent + 1 for a fragment),
//             velocity vx and vy (m/s), angular velocity omega (rad/s, counter-clockwise)
// springs M   version 2 only, after the disc lines: M, the number of spring lines after its columns
//             line `columns disc_id other_kind other_index feature shear_N`: the soft method's
//             shear spring of each loaded contact (disc_id a disc of the bed; other_kind 0 disc,
//             1 wall (other_index 0 bottom, 1 left, 2 right, 3 top), 2 pile; feature the pile
//             edge; shear_N the spring force, N, along the tangent (n.y, -n.x) of the normal n
//             from the disc to the other body), so that a soft bed's frictional stress is kept
// version 3   the springs section always (M may be 0), its columns line
//             `columns disc_id other_kind other_index feature face shear_N` (face of a pile spring:
//             0 tip, 1 outer shaft, 2 inner shaft; 0 otherwise), then
//             `state STEP TIME_S`: the run's step count and time, s, where it ended, and
//             `piles P`, the columns line `columns name shape x_m tip_elevation_m width_m
//             wall_thickness_m tip_angle_deg length_m friction normal_stiffness_N_m
//             shear_stiffness_N_m vertices_m tip_edges inner_edges` and P pile lines: each pile as its
//             scenario gave it (piles[] keys) and the elevation of its tip, m; vertices_m
//             `x,y,x,y,...`, tip_edges and inner_edges `i,j,...` (polygon piles; `-` when empty)
// version 4   as version 3, and after the pile lines `figures F`, the columns line `columns name
//             final_tip_N final_outer_shaft_N final_inner_shaft_N depth_m steps particles_start
//             particles_end crushed max_generation ground_heave_m mean_diameter_m speed_m_s follows
//             generation_counts` and F lines: for each pile of the section a run drove (F <= P),
//             the figures its summary.yaml gave (docs/output-files.md; depth_m before summary.yaml
//             rounds it; mean_diameter_m the discs' mean diameter at its end, for its inertial
//             number; follows the index among the pile lines of the pile it was driven to the tip
//             of, for its ratios, -1 for none; generation_counts `n,n,...`), so that a run from
//             the bed reports them again; then `loads L`, the columns line `columns disc_id
//             other_kind other_index face average_N decay window_steps age` and L lines: box2d's
//             averaged breakage load of each contact (breakage.load_window; other_kind and
//             other_index as for springs, face the pile face, average_N in N, decay in [0, 1],
//             window_steps > 0 the window in steps, age >= 0 the steps since it was last loaded;
//             none for the soft method), so that a run from the bed crushes as the run went on
// end N       the last line, repeating N, so that a truncated file is detected
//
// Reading checks all of it: magic word and version, the columns line, every count, every value
// finite, ids unique and below next_id, radius > 0, every disc inside the container (centre x in
// [0.9 r, width - 0.9 r], y >= 0.9 r, allowing the slight sinking of a settled disc into a wall; the top is open, so y is not bounded above), and nothing after `end`.
// Any change to the format gets a new version number; a reader refuses versions it does not know.
#include <optional>
#include <string>
#include <vector>

#include "model/bodies.hpp"
#include "model/particles.hpp"
#include "model/scenario.hpp"

namespace crushbox {

// what summary.yaml reported of a pile the run drove (docs/output-files.md), kept in its final.bed
struct DrivenFigures {
    double tip_N = 0, outer_shaft_N = 0, inner_shaft_N = 0;   // final forces, N
    double depth_m = 0;
    long long steps = 0, particles_start = 0, particles_end = 0, crushed = 0;
    int max_generation = 0;
    std::vector<long long> generation_counts;   // max_generation + 1 of them
    double ground_heave_m = 0;
    double mean_diameter_m = 0;                 // of the discs at the drive's end: its inertial number
    double speed_m_s = 0;
    int follows = -1;                           // the bed's pile it was driven to the tip of (its ratios); -1: none
};

// a pile a run left in the ground: its scenario keys (shape, size, x, material), its tip, and the
// figures of its drive (none in a version 3 bed)
struct HeldPile {
    PileSpec spec;
    double tip_elevation_m = 0;
    std::optional<DrivenFigures> figures;
};

struct Bed {
    double width = 0, height = 0;  ///< m, the container
    Particles discs;
    std::vector<ShearSpring> springs;   ///< the soft method's shear springs (version 2); none for box2d
    // a run's end state (versions 3 and 4): a scenario starting from it goes on from this step and time,
    // with these piles held where they are (docs/beds-and-resume.md)
    bool end_state = false;
    long long step = 0;
    double time_s = 0;
    std::vector<HeldPile> piles;
    std::vector<WindowedLoad> loads;    ///< box2d's averaged breakage loads (breakage.load_window; version 4)
};

// Writes atomically: a temporary file in the same folder, then renamed over `path`, so a reader
// never sees half a bed. Throws WriteError on I/O failure (the message names the path).
void write_bed(const std::string& path, const Bed& bed);

// Throws InputError (file `path`, key path "sample.bed", the line and column where known) on a
// missing, unreadable, truncated, foreign or invalid file.
Bed read_bed(const std::string& path);
// The same from the file's text (`path` names it in errors).
Bed parse_bed(const std::string& path, std::string text);

} // namespace crushbox
