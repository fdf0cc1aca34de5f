#include "passes/frame/style_presets.h"

#include <algorithm>
#include <stdexcept>

namespace ramus::frame {

const std::vector<StylePreset>& demo_gallery() {
    static const std::vector<StylePreset> g = {
        {"uv", "style=uv", "Fig. 7"},
        {"u", "style=u", "Fig. 1"},
        {"v", "style=v", "Fig. 5"},
        {"isolines", "style=isolines", "Figs. 1, 7"},
        {"hatching", "style=hatching", "Fig. 11 (right)"},
        {"glow", "style=glow,isolines;glow-line-spacing=6", "Fig. 9"},
        {"contour", "style=contour", "Fig. 16"},
        {"contour_dashed",
         "style=contour;contour-dashed=true;contour-chroma=false;contour-dash-scalar=true",
         "Fig. 15"},
        {"contour_arrows",
         "style=contour;contour-arrows=true;contour-width=14;contour-chroma=false;"
         "contour-colour=0.1,0.1,0.45",
         "Fig. 14 (top)"},
        {"decals", "style=decals", "Fig. 14 (bottom)"},
        {"texture", "style=texture", "Fig. 23"},
        {"stipple", "style=stipple", "Fig. 21"},
        {"scalar", "style=scalar", "Fig. 17 (colour map only)"},
        // One stroke set, so the scalar-driven variation (uniform to varied) is not hidden by a
        // second layer's strokes in between.
        {"hatching_scalar", "style=hatching;hatching-scalar-variation=true;hatching-layers=1",
         "Fig. 12"},
        {"fig10_glow_hatching",
         "style=glow,hatching;base-colour=0.85,0.85,0.85;glow-colour=0.9,0.55,0.1", "Fig. 10"},
        {"fig17_scalar_chroma_hatching", "style=scalar,contour,hatching;hatching-ink=0.6",
         "Fig. 17"},
    };
    return g;
}

StyleSettings preset_style_options(const StylePreset& preset, std::uint32_t height) {
    StyleSettings o;
    const std::string& spec = preset.spec;
    std::size_t start = 0;
    while (start < spec.size()) {
        const std::size_t end = std::min(spec.find(';', start), spec.size());
        const std::string kv = spec.substr(start, end - start);
        const std::size_t eq = kv.find('=');
        if (eq == std::string::npos) {
            throw std::invalid_argument("style preset " + preset.name + ": '" + kv +
                                        "' is not key=value");
        }
        set_style_parameter(o, kv.substr(0, eq), kv.substr(eq + 1));
        start = end + 1;
    }
    // Pixel sizes (contour width, line width, glow-line spacing) are tuned for 480 rows; keep the
    // look at other sizes. World lengths and the
    // glow radius follow the mesh (apply_length_defaults, default_glow_radius_px).
    const float k = std::max(1.0f, float(height) / 480.0f);
    if (!o.params.contour.world_width) {
        o.params.contour.width *= k;
    }
    o.params.line_width *= k;
    o.params.glow_line_spacing *= k;
    validate_style_settings(o);
    return o;
}

} // namespace ramus::frame
