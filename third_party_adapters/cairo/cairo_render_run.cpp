// render_run and inspect_png (cairo_pictures.hpp): a run folder's frames redrawn, and a PNG read back.
#include <algorithm>
#include <cstdlib>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <unordered_set>
#include <utility>
#include <vector>

#include <cairo.h>

#include "cairo/cairo_pictures.hpp"
#include "files/vtp_writer.hpp"

namespace crushbox {

namespace fs = std::filesystem;

void render_run(const std::string& dir)
{
    const fs::path root(dir);
    if (!fs::is_directory(root)) throw std::runtime_error(dir + ": no such folder");

    // frames/NNNN.vtp, in order
    std::vector<std::pair<int, fs::path>> frames;
    if (fs::is_directory(root / "frames")) {
        for (const fs::directory_entry& e : fs::directory_iterator(root / "frames")) {
            const std::string stem = e.path().stem().string();
            if (e.path().extension() != ".vtp" || stem.empty() || stem.size() > 9 ||
                !std::all_of(stem.begin(), stem.end(), [](char c) { return c >= '0' && c <= '9'; }))
                continue;
            frames.emplace_back(std::stoi(stem), e.path());
        }
    }
    std::sort(frames.begin(), frames.end());
    const fs::path series = root / "series.csv";
    if (frames.empty() && !fs::exists(series))
        throw std::runtime_error(dir + ": nothing to draw (no frames/NNNN.vtp and no series.csv)");

    for (const auto& [index, path] : frames) draw_snapshots(read_vtp(path.string()), dir, index);
    if (fs::exists(series)) draw_charts(series.string(), dir);
}

PngInfo inspect_png(const std::string& path)
{
    PngInfo info;
    cairo_surface_t* image = cairo_image_surface_create_from_png(path.c_str());
    if (cairo_surface_status(image) == CAIRO_STATUS_SUCCESS) {
        cairo_surface_flush(image);
        info.ok = true;
        info.width = cairo_image_surface_get_width(image);
        info.height = cairo_image_surface_get_height(image);
        const int stride = cairo_image_surface_get_stride(image);
        const unsigned char* data = cairo_image_surface_get_data(image);
        const cairo_format_t format = cairo_image_surface_get_format(image);
        std::unordered_set<std::uint32_t> colours;
        for (int y = 0; y < info.height && colours.size() < 65536; ++y) {
            const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
            for (int x = 0; x < info.width; ++x)
                colours.insert(format == CAIRO_FORMAT_RGB24 ? row[x] & 0xffffffu : row[x]);
        }
        info.distinct_colours = static_cast<int>(std::min<std::size_t>(colours.size(), 65536));
    }
    cairo_surface_destroy(image);
    return info;
}

PixelStats pixels_near(const std::string& path, unsigned rgb, int tolerance)
{
    cairo_surface_t* image = cairo_image_surface_create_from_png(path.c_str());
    PixelStats stats;
    double sx = 0, sy = 0, sxy = 0;
    if (cairo_surface_status(image) == CAIRO_STATUS_SUCCESS) {
        cairo_surface_flush(image);
        stats.count = 0;
        const int width = cairo_image_surface_get_width(image), height = cairo_image_surface_get_height(image);
        const int stride = cairo_image_surface_get_stride(image);
        const unsigned char* data = cairo_image_surface_get_data(image);
        auto near = [&](std::uint32_t pixel, int shift) {
            return std::abs(int((pixel >> shift) & 0xffu) - int((rgb >> shift) & 0xffu)) <= tolerance;
        };
        for (int y = 0; y < height; ++y) {
            const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<std::size_t>(y) * stride);
            for (int x = 0; x < width; ++x)
                if (near(row[x], 16) && near(row[x], 8) && near(row[x], 0)) {
                    ++stats.count;
                    sx += x, sy += y, sxy += double(x) * y;
                }
        }
    }
    cairo_surface_destroy(image);
    if (stats.count > 0) {
        stats.mean_x = sx / stats.count;
        stats.mean_y = sy / stats.count;
        stats.covariance_xy = sxy / stats.count - stats.mean_x * stats.mean_y;
    }
    return stats;
}

int count_pixels_near(const std::string& path, unsigned rgb, int tolerance) { return pixels_near(path, rgb, tolerance).count; }

} // namespace crushbox
