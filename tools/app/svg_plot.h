#pragma once
// A small self-contained SVG line plot (no dependencies): one polyline with markers per series,
// optional reference points drawn as labelled crosses, linear or logarithmic axes with ticks. Used
// by the bench commands to write their --plot file.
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
    /// Logarithmic axes (ticks at the powers of ten); points with a value <= 0 on a log axis
    /// are left out.
    bool log_x = false;
    bool log_y = false;
};

/// The plot as an SVG document (800 x 500). Linear axes start at 0 and end above the largest
/// value; logarithmic ones span the decades around the values.
std::string render_svg(const SvgPlot& plot);
/// Writes render_svg(plot) to path (throws std::runtime_error on I/O failure).
void write_svg(const std::filesystem::path& path, const SvgPlot& plot);

} // namespace ramus::app
