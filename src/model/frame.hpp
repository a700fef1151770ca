#pragma once
// A snapshot of the whole domain, for frames/NNNN.vtp and the pictures (docs/output-files.md).
// Plain data, SI units; made by the run at each output.frames_at depth and at the end.
#include <Eigen/Core>
#include <string>
#include <vector>

namespace crushbox {

struct FrameDisc {
    std::int64_t id = 0;
    double x = 0, y = 0, radius = 0;   // m
    int generation = 0;
    double vx = 0, vy = 0;             // m/s
    double max_force_N = 0;            // largest normal contact force on the disc last step
};

// a contact between two discs (or a disc and a wall/pile point): a force-chain segment
struct FrameContact {
    Eigen::Vector2d a{0, 0}, b{0, 0};   // m: centre of the first body, centre of the disc (or the contact point)
    double normal_N = 0;
};

struct FramePolyline {
    std::string name;                       // "container", "top wall", or the pile's name
    std::vector<Eigen::Vector2d> points;    // m, world frame; closed loops repeat the first point
};

struct Frame {
    int index = 0;                          // NNNN
    double depth_m = 0;                     // depth of the active pile (0 while preparing)
    std::string pile;                       // the active pile's name ("" while preparing)
    double time_s = 0;
    double container_width = 0.4, container_height = 0.8;   // m
    std::vector<FrameDisc> discs;
    std::vector<FrameContact> contacts;
    std::vector<FramePolyline> lines;       // container walls and piles
    std::vector<double> pile_axes;          // m, x of each pile placed so far (the pictures zoom on them)
};

} // namespace crushbox
