#pragma once
// Named styles: the `ramus demo` gallery (docs/gallery/README.md), one preset per style plus the
// combinations of the paper's Figures 10, 12 and 17.
#include "passes/frame/style_settings.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ramus::frame {

/// "key=value;key=value" assignments (as set_style_parameter takes them) and the paper figure the
/// preset reproduces.
struct StylePreset {
    std::string name;
    std::string spec;
    std::string figure;
};

const std::vector<StylePreset>& demo_gallery();

/// Settings of a preset; pixel sizes (contour width, line width) are tuned for 480 rows and
/// scaled up for taller images. Throws std::invalid_argument for a bad spec.
StyleSettings preset_style_options(const StylePreset& preset, std::uint32_t height);

} // namespace ramus::frame
