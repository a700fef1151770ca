// draw_depth_chart (cairo_depth_chart.hpp), drawn with plot::draw_line_plot.
#include "cairo/cairo_depth_chart.hpp"

#include "cairo/cairo_pictures.hpp"
#include "cairo/cairo_plot.hpp"

namespace crushbox {

using namespace plot;

void draw_depth_chart(const DepthChart& chart, const std::string& path)
{
    const Rgb colours[] = {hex(0x1f4e9c), hex(0xc0392b), hex(0x2e8b57), hex(0x8e44ad), hex(0xd4801c), hex(0x555555)};
    LinePlot plot;
    plot.title = chart.title;
    plot.x_label = "Penetration depth (m)";
    plot.y_label = chart.value_label;
    plot.y_unit = chart.value_unit;
    plot.y_power_of_ten = !chart.value_unit.empty();
    plot.depth_down = true;
    for (std::size_t k = 0; k < chart.lines.size(); ++k) {
        const DepthBandLine& l = chart.lines[k];
        const Rgb c = colours[k % (sizeof colours / sizeof colours[0])];
        plot.bands.push_back(PlotBand{l.depth_m, l.low, l.high, c});
        plot.lines.push_back(PlotLine{l.depth_m, l.mean, c, Dash::solid, 2.0});
        plot.legend.push_back({l.label, c});
    }
    if (!chart.lines.empty()) plot.legend.push_back({"band: ± 2 standard errors", hex(0xbbbbbb)});
    Canvas canvas(chart_width_px, chart_height_px);
    draw_line_plot(canvas.cr, plot, chart_width_px, chart_height_px);
    write_png(canvas.surface, path);
}

} // namespace crushbox
