#pragma once
// A small self-contained SVG line plot (no dependencies): one polyline with markers per series,
// optional reference points drawn as labelled crosses, linear axes with ticks. Used by the bench
// commands to write their --plot file.
#include <filesystem>
#include <string>
#include <vector>

namespace ramus::app {

struct PlotPoint {
    double x = 0.0, y = 0.0;
};

struct PlotSeries {
    std::string name;
    std::vector<PlotPoint> points;
};

struct PlotReference {
    std::string label;
    PlotPoint point;
};

struct SvgPlot {
    std::string title;
    std::string x_label;
    std::string y_label;
    std::vector<PlotSeries> series;
    std::vector<PlotReference> references;
};

/// The plot as an SVG document (800 x 500). Axes start at 0 and end above the largest value.
std::string render_svg(const SvgPlot& plot);
/// Writes render_svg(plot) to path (throws std::runtime_error on I/O failure).
void write_svg(const std::filesystem::path& path, const SvgPlot& plot);

} // namespace ramus::app
