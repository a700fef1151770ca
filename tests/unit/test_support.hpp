#pragma once
// What several unit-test files need: a temporary folder that cleans up after itself, a file's
// bytes, and a disc made from a few numbers.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "model/particles.hpp"

namespace test_support {

// A fresh folder under the system temporary folder, removed with everything in it at the end.
struct TempDir {
    std::filesystem::path path;
    TempDir()
    {
        namespace fs = std::filesystem;
        static int serial = 0;
        path = fs::temp_directory_path() /
               ("crushbox_unit_" + std::to_string(fs::file_time_type::clock::now().time_since_epoch().count()) + "_" +
                std::to_string(serial++));
        fs::create_directories(path);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    ~TempDir()
    {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
    std::string file(const std::string& name) const { return (path / name).string(); }
};

inline std::string slurp(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// a disc of generation 0 at rest unless a velocity is given; m, m/s
inline crushbox::Disc disc_at(std::int64_t id, double x, double y, double radius, double vx = 0, double vy = 0)
{
    crushbox::Disc d;
    d.id = id;
    d.x = x;
    d.y = y;
    d.radius = radius;
    d.vx = vx;
    d.vy = vy;
    return d;
}

} // namespace test_support
