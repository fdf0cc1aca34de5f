#pragma once
// A small self-contained SVG stacked-bar chart (no dependencies), the bar counterpart of
// svg_plot.h: bars in labelled groups, each bar a stack of named segments (one colour per segment
// name, shared by all bars, with a legend) and an optional marker value drawn as a black tick
// across the bar. Used by `ramus bench frame --plot` (per-pass GPU medians stacked per style,
// grouped per mesh and size, the wall median as the marker).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace ramus::app {

struct StackedBar {
    std::string label;
    /// One value per SvgBarChart::segment_names entry (missing trailing values count as 0).
    std::vector<double> segments;
    std::optional<double> marker;
};

struct BarGroup {
    std::string label; ///< below the group's bars; '\n' separates lines
    std::vector<StackedBar> bars;
};

struct SvgBarChart {
    std::string title;
    std::string y_label;
    std::vector<std::string> segment_names; ///< stacking order, bottom first
    std::string marker_name;                ///< legend text of the marker
    std::vector<BarGroup> groups;
};

/// The chart as an SVG document; its width grows with the number of bars and its height with the
/// legend. The y axis starts at 0 and ends above the largest stack or marker.
std::string render_bar_svg(const SvgBarChart& chart);
/// Writes render_bar_svg(chart) to path (throws std::runtime_error on I/O failure).
void write_bar_svg(const std::filesystem::path& path, const SvgBarChart& chart);

} // namespace ramus::app
