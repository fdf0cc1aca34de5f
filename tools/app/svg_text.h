#pragma once
// Text helpers of the SVG charts (svg_plot.h, svg_bars.h).
#include <string>

namespace ramus::app::svg {

/// XML-escapes text (&, <, >, "), dropping the control characters XML 1.0 does not allow.
std::string escape(const std::string& s);
/// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `ticks` intervals.
double nice_step(double range, int ticks);
/// printf-formats one number.
std::string fmt(const char* f, double v);

} // namespace ramus::app::svg
