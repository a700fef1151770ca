#pragma once
// `crushbox render DIR --movie` (docs/outputs.md): the drive as a film, DIR/movie.mp4, one frame per
// frames/NNNN.png (the generation pictures saved at output.frames_at and every output.frames_every),
// encoded by Debian's ffmpeg (H.264, yuv420p: plays in browsers and ParaView-free viewers).
#include <string>

namespace crushbox {

constexpr int movie_frames_per_s = 10;

// Joins DIR/frames/0000.png, 0001.png, ... into DIR/movie.mp4 (written to a temporary name, then
// renamed; DIR/drive.mp4 a second name of it) and returns the number of frames. Throws
// std::runtime_error when there are no pictures, when they are not numbered 0 to N-1, when ffmpeg
// is not installed (the message says how to install it) or when it fails (its messages are passed on).
int make_movie(const std::string& dir);

} // namespace crushbox
