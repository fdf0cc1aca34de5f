#include "tools/app/svg_bars.h"

#include "tools/app/svg_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace ramus::app {
namespace {

using svg::escape;
using svg::fmt;
using svg::nice_step;

/// Rough width in pixels of sans-serif text (no font metrics here).
double text_width(const std::string& s, double font_size) {
    return 0.6 * font_size * double(s.size());
}

std::vector<std::string> lines_of(const std::string& s) {
    std::vector<std::string> out;
    std::size_t start = 0;
    while (true) {
        const std::size_t nl = s.find('\n', start);
        out.push_back(s.substr(start, nl - start));
        if (nl == std::string::npos) {
            return out;
        }
        start = nl + 1;
    }
}

double finite_or_zero(double v) {
    return std::isfinite(v) && v > 0.0 ? v : 0.0;
}

} // namespace

std::string render_bar_svg(const SvgBarChart& chart) {
    static const char* colors[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                   "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf",
                                   "#aec7e8", "#ffbb78", "#98df8a", "#ff9896"};
    constexpr std::size_t kColors = sizeof colors / sizeof colors[0];
    const double left = 70, top = 44, ph = 340, bottom = 140, legend = 230;
    const double bar_w = 34, bar_gap = 8, group_gap = 40, pad = 20;

    // Each group's slot: its bars, or its widest label line when that is wider (bars centred).
    std::vector<double> bars_width, slot_width;
    double content = 0.0;
    for (std::size_t g = 0; g < chart.groups.size(); ++g) {
        const std::size_t n = chart.groups[g].bars.size();
        bars_width.push_back(double(n) * bar_w + double(n > 0 ? n - 1 : 0) * bar_gap);
        double label = 0.0;
        for (const std::string& line : lines_of(chart.groups[g].label)) {
            label = std::max(label, text_width(line, 12) + 8);
        }
        slot_width.push_back(std::max(bars_width.back(), label));
        content += slot_width.back() + (g > 0 ? group_gap : 0.0);
    }
    const double pw = std::max(320.0, content + 2 * pad);
    const double W = std::max(left + pw + legend, text_width(chart.title, 15) + 40);
    const double legend_rows = double(chart.segment_names.size() + 1);
    const double H = std::max(top + ph + bottom, top + 20 + 20 * legend_rows + 20);

    double ymax = 0.0;
    for (const BarGroup& g : chart.groups) {
        for (const StackedBar& b : g.bars) {
            double total = 0.0;
            for (double v : b.segments) {
                total += finite_or_zero(v);
            }
            ymax = std::max({ymax, total, b.marker ? finite_or_zero(*b.marker) : 0.0});
        }
    }
    if (!(ymax > 0.0)) {
        ymax = 1.0;
    }
    const double ys = nice_step(ymax, 6);
    ymax = std::ceil(ymax / ys * 1.02) * ys;
    auto Y = [&](double y) {
        return top + ph - y / ymax * ph;
    };

    std::string o;
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt("%.0f", W) + "\" height=\"" +
         fmt("%.0f", H) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    o += "<rect width=\"" + fmt("%.0f", W) + "\" height=\"" + fmt("%.0f", H) +
         "\" fill=\"white\"/>\n";
    o += "<text x=\"" + fmt("%.1f", W / 2) + "\" y=\"24\" text-anchor=\"middle\" " +
         "font-size=\"15\">" + escape(chart.title) + "</text>\n";
    for (double y = 0.0; y <= ymax + 1e-9; y += ys) {
        o += "<line x1=\"" + fmt("%.1f", left) + "\" y1=\"" + fmt("%.1f", Y(y)) + "\" x2=\"" +
             fmt("%.1f", left + pw) + "\" y2=\"" + fmt("%.1f", Y(y)) + "\" stroke=\"#e0e0e0\"/>\n";
        o += "<text x=\"" + fmt("%.1f", left - 6) + "\" y=\"" + fmt("%.1f", Y(y) + 4) +
             "\" text-anchor=\"end\">" + fmt("%g", y) + "</text>\n";
    }
    o += "<text transform=\"translate(18," + fmt("%.1f", top + ph / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + escape(chart.y_label) + "</text>\n";

    double x = left + pad;
    for (std::size_t g = 0; g < chart.groups.size(); ++g) {
        const BarGroup& group = chart.groups[g];
        if (g > 0) {
            x += group_gap;
        }
        const double slot_x0 = x;
        x += (slot_width[g] - bars_width[g]) / 2;
        o += "<g>\n";
        for (std::size_t b = 0; b < group.bars.size(); ++b) {
            const StackedBar& bar = group.bars[b];
            if (b > 0) {
                x += bar_gap;
            }
            double base = 0.0;
            for (std::size_t s = 0; s < bar.segments.size() && s < chart.segment_names.size();
                 ++s) {
                const double v = finite_or_zero(bar.segments[s]);
                if (v <= 0.0) {
                    continue;
                }
                const double y0 = Y(base), y1 = Y(base + v);
                o += "<rect x=\"" + fmt("%.1f", x) + "\" y=\"" + fmt("%.2f", y1) + "\" width=\"" +
                     fmt("%.1f", bar_w) + "\" height=\"" + fmt("%.2f", std::max(0.0, y0 - y1)) +
                     "\" fill=\"" + colors[s % kColors] + "\"><title>" +
                     escape(chart.segment_names[s]) + ": " + fmt("%.3f", v) +
                     " ms</title></rect>\n";
                base += v;
            }
            if (bar.marker) {
                const double my = Y(finite_or_zero(*bar.marker));
                o += "<line x1=\"" + fmt("%.1f", x - 4) + "\" y1=\"" + fmt("%.2f", my) +
                     "\" x2=\"" + fmt("%.1f", x + bar_w + 4) + "\" y2=\"" + fmt("%.2f", my) +
                     "\" stroke=\"black\" stroke-width=\"2.5\"><title>" +
                     escape(chart.marker_name) + ": " + fmt("%.3f", *bar.marker) +
                     " ms</title></line>\n";
            }
            const double cx = x + bar_w / 2, ly = top + ph + 12;
            o += "<text transform=\"translate(" + fmt("%.1f", cx + 4) + "," + fmt("%.1f", ly) +
                 ") rotate(-40)\" text-anchor=\"end\" font-size=\"11\">" + escape(bar.label) +
                 "</text>\n";
            x += bar_w;
        }
        const std::vector<std::string> lines = lines_of(group.label);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const double y = top + ph + bottom - 14 - 15 * double(lines.size() - 1 - i);
            o += "<text x=\"" + fmt("%.1f", slot_x0 + slot_width[g] / 2) + "\" y=\"" +
                 fmt("%.1f", y) + "\" text-anchor=\"middle\">" + escape(lines[i]) + "</text>\n";
        }
        x = slot_x0 + slot_width[g];
        o += "</g>\n";
    }
    o += "<rect x=\"" + fmt("%.1f", left) + "\" y=\"" + fmt("%.1f", top) + "\" width=\"" +
         fmt("%.1f", pw) + "\" height=\"" + fmt("%.1f", ph) +
         "\" fill=\"none\" stroke=\"black\"/>\n";

    const double lx = left + pw + 14;
    double ly = top + 10;
    for (std::size_t s = 0; s < chart.segment_names.size(); ++s) {
        o += "<rect x=\"" + fmt("%.1f", lx) + "\" y=\"" + fmt("%.1f", ly - 6) +
             "\" width=\"14\" height=\"12\" fill=\"" + colors[s % kColors] + "\"/>\n";
        o += "<text x=\"" + fmt("%.1f", lx + 20) + "\" y=\"" + fmt("%.1f", ly + 4) + "\">" +
             escape(chart.segment_names[s]) + "</text>\n";
        ly += 20;
    }
    if (!chart.marker_name.empty()) {
        o += "<line x1=\"" + fmt("%.1f", lx - 2) + "\" y1=\"" + fmt("%.1f", ly) + "\" x2=\"" +
             fmt("%.1f", lx + 16) + "\" y2=\"" + fmt("%.1f", ly) +
             "\" stroke=\"black\" stroke-width=\"2.5\"/>\n";
        o += "<text x=\"" + fmt("%.1f", lx + 20) + "\" y=\"" + fmt("%.1f", ly + 4) + "\">" +
             escape(chart.marker_name) + "</text>\n";
    }
    o += "</svg>\n";
    return o;
}

void write_bar_svg(const std::filesystem::path& path, const SvgBarChart& chart) {
    std::ofstream out(path);
    out << render_bar_svg(chart);
    if (!out) {
        throw std::runtime_error("cannot write " + path.string());
    }
}

} // namespace ramus::app
