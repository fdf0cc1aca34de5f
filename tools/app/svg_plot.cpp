#include "tools/app/svg_plot.h"

#include "tools/app/svg_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>

namespace ramus::app {
namespace {

using svg::escape;
using svg::fmt;
using svg::nice_step;

} // namespace

// One axis: a linear one from 0 to a nice value above the largest, or a logarithmic one over
// the decades that hold the values.
struct Axis {
    bool log = false;
    double lo = 0.0, hi = 1.0, step = 1.0;

    Axis(bool logarithmic, const std::vector<double>& values) : log(logarithmic) {
        double vmin = std::numeric_limits<double>::infinity(), vmax = 0.0;
        for (const double v : values) {
            if (std::isfinite(v) && (!log || v > 0.0)) {
                vmin = std::min(vmin, v);
                vmax = std::max(vmax, v);
            }
        }
        if (log) {
            if (!(vmax > 0.0)) {
                vmin = 1.0;
                vmax = 10.0;
            }
            lo = std::pow(10.0, std::floor(std::log10(vmin)));
            hi = std::pow(10.0, std::ceil(std::log10(vmax)));
            if (!(hi > lo)) {
                hi = lo * 10.0;
            }
            return;
        }
        hi = vmax > 0.0 ? vmax : 1.0;
        step = nice_step(hi, 6);
        hi = std::ceil(hi / step * 1.02) * step;
    }
    [[nodiscard]] bool shows(double v) const { return std::isfinite(v) && (!log || v > 0.0); }
    /// v's place along the axis, 0 at its start and 1 at its end.
    [[nodiscard]] double at(double v) const {
        return log ? std::log10(v / lo) / std::log10(hi / lo) : v / hi;
    }
    [[nodiscard]] std::vector<double> ticks() const {
        std::vector<double> out;
        if (log) {
            for (double t = lo; t <= hi * (1.0 + 1e-9); t *= 10.0) {
                out.push_back(t);
            }
        } else {
            for (double t = 0.0; t <= hi + 1e-9; t += step) {
                out.push_back(t);
            }
        }
        return out;
    }
};

std::string render_svg(const SvgPlot& plot) {
    const double W = 800, H = 500, left = 70, right = 170, top = 40, bottom = 60;
    std::vector<double> xs_seen, ys_seen;
    for (const auto& s : plot.series) {
        for (const auto& p : s.points) {
            xs_seen.push_back(p.x);
            ys_seen.push_back(p.y);
        }
    }
    for (const auto& r : plot.references) {
        xs_seen.push_back(r.point.x);
        ys_seen.push_back(r.point.y);
    }
    const Axis ax(plot.log_x, xs_seen), ay(plot.log_y, ys_seen);
    const double pw = W - left - right, ph = H - top - bottom;
    auto X = [&](double x) {
        return left + ax.at(x) * pw;
    };
    auto Y = [&](double y) {
        return top + ph - ay.at(y) * ph;
    };
    auto shown = [&](const PlotPoint& p) {
        return ax.shows(p.x) && ay.shows(p.y);
    };
    static const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd",
                                   "#ff7f0e", "#8c564b", "#e377c2", "#17becf",
                                   "#7f7f7f", "#bcbd22", "#000000", "#aec7e8"};

    std::string o;
    o += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"800\" height=\"500\" "
         "font-family=\"sans-serif\" font-size=\"12\">\n";
    o += "<rect width=\"800\" height=\"500\" fill=\"white\"/>\n";
    o += "<text x=\"" + fmt("%.1f", left + pw / 2) +
         "\" y=\"22\" text-anchor=\"middle\" "
         "font-size=\"15\">" +
         escape(plot.title) + "</text>\n";
    for (const double x : ax.ticks()) {
        o += "<line x1=\"" + fmt("%.1f", X(x)) + "\" y1=\"" + fmt("%.1f", top) + "\" x2=\"" +
             fmt("%.1f", X(x)) + "\" y2=\"" + fmt("%.1f", top + ph) + "\" stroke=\"#e0e0e0\"/>\n";
        o += "<text x=\"" + fmt("%.1f", X(x)) + "\" y=\"" + fmt("%.1f", top + ph + 16) +
             "\" text-anchor=\"middle\">" + fmt("%g", x) + "</text>\n";
    }
    for (const double y : ay.ticks()) {
        o += "<line x1=\"" + fmt("%.1f", left) + "\" y1=\"" + fmt("%.1f", Y(y)) + "\" x2=\"" +
             fmt("%.1f", left + pw) + "\" y2=\"" + fmt("%.1f", Y(y)) + "\" stroke=\"#e0e0e0\"/>\n";
        o += "<text x=\"" + fmt("%.1f", left - 6) + "\" y=\"" + fmt("%.1f", Y(y) + 4) +
             "\" text-anchor=\"end\">" + fmt("%g", y) + "</text>\n";
    }
    o += "<rect x=\"" + fmt("%.1f", left) + "\" y=\"" + fmt("%.1f", top) + "\" width=\"" +
         fmt("%.1f", pw) + "\" height=\"" + fmt("%.1f", ph) +
         "\" fill=\"none\" stroke=\"black\"/>\n";
    o += "<text x=\"" + fmt("%.1f", left + pw / 2) + "\" y=\"" + fmt("%.1f", H - 18) +
         "\" text-anchor=\"middle\">" + escape(plot.x_label) + "</text>\n";
    o += "<text transform=\"translate(18," + fmt("%.1f", top + ph / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">" + escape(plot.y_label) + "</text>\n";
    double legend_y = top + 10;
    for (std::size_t i = 0; i < plot.series.size(); ++i) {
        const auto& s = plot.series[i];
        const char* c = colors[i % std::size(colors)];
        std::string pts;
        for (const auto& p : s.points) {
            if (!shown(p)) {
                continue;
            }
            pts += fmt("%.1f", X(p.x)) + "," + fmt("%.1f", Y(p.y)) + " ";
        }
        o += "<polyline fill=\"none\" stroke=\"" + std::string(c) +
             "\" stroke-width=\"2\" points=\"" + pts + "\"/>\n";
        for (const auto& p : s.points) {
            if (!shown(p)) {
                continue;
            }
            o += "<circle cx=\"" + fmt("%.1f", X(p.x)) + "\" cy=\"" + fmt("%.1f", Y(p.y)) +
                 "\" r=\"3.5\" fill=\"" + c + "\"/>\n";
        }
        o += "<line x1=\"" + fmt("%.1f", W - right + 12) + "\" y1=\"" + fmt("%.1f", legend_y) +
             "\" x2=\"" + fmt("%.1f", W - right + 36) + "\" y2=\"" + fmt("%.1f", legend_y) +
             "\" stroke=\"" + c + "\" stroke-width=\"2\"/>\n";
        o += "<text x=\"" + fmt("%.1f", W - right + 42) + "\" y=\"" + fmt("%.1f", legend_y + 4) +
             "\">" + escape(s.name) + "</text>\n";
        legend_y += 20;
    }
    for (const auto& r : plot.references) {
        if (!shown(r.point)) {
            continue;
        }
        const double x = X(r.point.x), y = Y(r.point.y);
        o += "<path d=\"M" + fmt("%.1f", x - 5) + "," + fmt("%.1f", y - 5) + " L" +
             fmt("%.1f", x + 5) + "," + fmt("%.1f", y + 5) + " M" + fmt("%.1f", x - 5) + "," +
             fmt("%.1f", y + 5) + " L" + fmt("%.1f", x + 5) + "," + fmt("%.1f", y - 5) +
             "\" stroke=\"black\" stroke-width=\"2\"/>\n";
        o += "<text x=\"" + fmt("%.1f", x + 8) + "\" y=\"" + fmt("%.1f", y - 6) +
             "\" font-size=\"11\">" + escape(r.label) + "</text>\n";
    }
    o += "</svg>\n";
    return o;
}

void write_svg(const std::filesystem::path& path, const SvgPlot& plot) {
    std::ofstream out(path);
    out << render_svg(plot);
    if (!out) {
        throw std::runtime_error("cannot write " + path.string());
    }
}

} // namespace ramus::app
