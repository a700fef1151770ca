// draw_charts (cairo_pictures.hpp): series.csv read back, then drawn with plot::draw_line_plot.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "cairo/cairo_pictures.hpp"
#include "cairo/cairo_plot.hpp"
#include "model/input_error.hpp"
#include "model/text_join.hpp"

namespace crushbox {

namespace fs = std::filesystem;
using namespace plot;

namespace {

// the columns of series.csv the charts use (docs/output-files.md)
struct PileSeries {
    std::string pile;
    std::vector<double> depth_m, tip_N, outer_shaft_N, inner_shaft_N, total_N, particles;
};

std::vector<std::string> split(const std::string& line)
{
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

// one series per pile, in the order the piles first appear; a last line cut short by a
// running (or killed) run is left out. A file that is not a series.csv is bad input (render's, exit 2).
std::vector<PileSeries> read_series(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(Problem{path, 0, 0, "", "cannot read the file"});
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const bool ends_whole = !text.empty() && text.back() == '\n';
    std::vector<std::string> lines;
    std::stringstream s(text);
    for (std::string line; std::getline(s, line);) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        lines.push_back(line);
    }
    if (lines.empty()) throw InputError(Problem{path, 0, 0, "", "empty (the series.csv header is expected)"});

    // column positions by header name
    const std::vector<std::string> header = split(lines[0]);
    auto column = [&](const std::string& name) {
        const auto it = std::find(header.begin(), header.end(), name);
        if (it == header.end()) throw InputError(Problem{path, 1, 1, "", "no column '" + name + "' in the header (docs/output-files.md)"});
        return static_cast<std::size_t>(it - header.begin());
    };
    const std::size_t pile = column("pile"), depth = column("depth_m"), tip = column("tip_N"),
                      outer = column("outer_shaft_N"), inner = column("inner_shaft_N"), total = column("total_N"),
                      particles = column("particles");

    std::vector<PileSeries> series;
    std::map<std::string, std::size_t> index_of;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        if (lines[i].empty()) continue;
        const bool last = i + 1 == lines.size();
        const std::vector<std::string> cells = split(lines[i]);
        if (cells.size() != header.size()) {
            if (last && !ends_whole) break;
            throw InputError(Problem{path, int(i + 1), 1, "",
                                     std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size())});
        }
        auto number = [&](std::size_t c) {
            char* end = nullptr;
            const double v = std::strtod(cells[c].c_str(), &end);
            if (cells[c].empty() || *end != '\0') {
                int at = 1;   // the cell's column: the characters of the cells and commas before it
                for (std::size_t k = 0; k < c; ++k) at += int(cells[k].size()) + 1;
                throw InputError(Problem{path, int(i + 1), at, "", header[c] + " is not a number ('" + cells[c] + "')"});
            }
            return v;
        };
        const auto [it, is_new] = index_of.try_emplace(cells[pile], series.size());
        if (is_new) series.push_back({cells[pile], {}, {}, {}, {}, {}, {}});
        PileSeries& p = series[it->second];
        p.depth_m.push_back(number(depth));
        p.tip_N.push_back(number(tip));
        p.outer_shaft_N.push_back(number(outer));
        p.inner_shaft_N.push_back(number(inner));
        p.total_N.push_back(number(total));
        p.particles.push_back(number(particles));
    }
    return series;
}

std::string pile_list(const std::vector<PileSeries>& series)
{
    return join_text(series, ", ", [](const PileSeries& p) { return p.pile; });
}

void save(const LinePlot& plot, const std::string& path)
{
    Canvas canvas(chart_width_px, chart_height_px);
    draw_line_plot(canvas.cr, plot, chart_width_px, chart_height_px);
    write_png(canvas.surface, path);
}

const Rgb pile_colours[] = {hex(0x1f4e9c), hex(0xc0392b), hex(0x2e8b57), hex(0x8e44ad), hex(0xd4801c)};

} // namespace

void draw_charts(const std::string& series_csv, const std::string& dir)
{
    const std::vector<PileSeries> series = read_series(series_csv);
    const fs::path charts = fs::path(dir) / "charts";
    std::error_code ec;
    fs::create_directories(charts, ec);
    if (ec) throw std::runtime_error("cannot create " + charts.string() + ": " + ec.message());
    const std::string piles = series.empty() ? "no rows yet" : pile_list(series);
    const bool several = series.size() > 1;

    // resistance: one colour per quantity, one line style per pile (paper Figs. 7, 8)
    struct Quantity {
        const char* label;
        std::vector<double> PileSeries::*values;
        Rgb colour;
    };
    std::vector<Quantity> quantities = {{"Tip", &PileSeries::tip_N, hex(0xc0392b)},
                                        {"Outer shaft", &PileSeries::outer_shaft_N, hex(0x1f4e9c)},
                                        {"Inner shaft", &PileSeries::inner_shaft_N, hex(0x2e8b57)},
                                        {"Total", &PileSeries::total_N, hex(0x111111)}};
    const bool any_inner = std::any_of(series.begin(), series.end(), [](const PileSeries& p) {
        return std::any_of(p.inner_shaft_N.begin(), p.inner_shaft_N.end(), [](double v) { return v != 0; });
    });
    if (!any_inner) quantities.erase(quantities.begin() + 2);

    LinePlot forces;
    forces.title = "Resistance to penetration: " + piles;
    forces.x_label = "Penetration depth (m)";
    forces.y_label = "Vertical resistance";
    forces.y_unit = "N/m";
    forces.y_power_of_ten = true;
    forces.depth_down = true;
    // drawn total first, tip last: for a closed pile the tip carries nearly all and must stay visible
    for (std::size_t k = 0; k < series.size(); ++k)
        for (auto q = quantities.rbegin(); q != quantities.rend(); ++q)
            forces.lines.push_back({series[k].depth_m, series[k].*q->values, q->colour, dash_of(static_cast<int>(k)),
                                    q->label == std::string("Total") ? 2.0 : 1.5});
    for (const Quantity& q : quantities) forces.legend.push_back({q.label, q.colour});
    if (several) {
        forces.legend.push_back(LegendEntry{});
        forces.legend.push_back({"Piles", {}, Dash::solid, true});
        for (std::size_t k = 0; k < series.size(); ++k)
            forces.legend.push_back({series[k].pile, hex(0x555555), dash_of(static_cast<int>(k))});
    }
    save(forces, (charts / "forces.png").string());

    // number of particles, one line per pile (paper Figs. 5, 12)
    LinePlot count;
    count.title = "Number of particles: " + piles;
    count.x_label = "Penetration depth (m)";
    count.y_label = "Number of particles";
    count.y_from_zero = false;
    count.depth_down = true;
    for (std::size_t k = 0; k < series.size(); ++k) {
        const Rgb c = pile_colours[k % (sizeof pile_colours / sizeof pile_colours[0])];
        count.lines.push_back({series[k].depth_m, series[k].particles, c, dash_of(static_cast<int>(k)), 2.0});
        count.legend.push_back({series[k].pile, c, dash_of(static_cast<int>(k))});
    }
    save(count, (charts / "particles.png").string());
}

} // namespace crushbox
