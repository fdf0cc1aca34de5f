#pragma once
// `--repeat N --verbose`: median and minimum of the frames' wall time, per-pass GPU time, their
// sum, the frame's GPU time ("gpu total": first pass start to last pass end) and the CPU time of
// declaring, compiling, recording and submitting. Scripts read the line
// `ramus: frame wall         median X ms`.
#include "passes/frame/frame_renderer.h"

#include <vector>

namespace ramus::app {

/// Prints to stderr (the first frame includes pipeline compilation on lavapipe).
void print_repeat_timings(const std::vector<frame::RenderedFrame>& frames);

} // namespace ramus::app
