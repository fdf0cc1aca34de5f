#include "passes/frame/feature_markers.h"
#include "engine/core/error.h"

#include "geometry/io/write_mesh.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Geometry>
#include <glm/glm.hpp>

namespace ramus::frame {
namespace {

// 5×7 glyphs, one byte per row, bit 4 = leftmost column.
struct Glyph {
    char c;
    std::array<std::uint8_t, 7> rows;
};
constexpr Glyph kFont[] = {
    {'A', {0x0E, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
    {'D', {0x1E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1E}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},
    {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},
    {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x0A, 0x04, 0x04, 0x04, 0x04}},
    {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
    {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
    {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}},
    {',', {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},
    {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}},
    {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
    {'/', {0x01, 0x02, 0x02, 0x04, 0x08, 0x08, 0x10}},
};

const Glyph* glyph(char c) {
    if (c >= 'a' && c <= 'z') {
        c = static_cast<char>(c - 'a' + 'A');
    }
    for (const Glyph& g : kFont) {
        if (g.c == c) {
            return &g;
        }
    }
    return nullptr;
}

// Alpha-blends an sRGB colour into pixel (x, y) (no-op outside the frame).
void blend(RenderedFrame& frame, int x, int y, std::array<std::uint8_t, 3> rgb, double alpha) {
    if (x < 0 || y < 0 || x >= static_cast<int>(frame.width) ||
        y >= static_cast<int>(frame.height) || !(alpha > 0.0)) {
        return;
    }
    alpha = std::min(alpha, 1.0);
    std::uint8_t* px = frame.rgba.data() + (std::size_t(y) * frame.width + std::size_t(x)) * 4;
    for (int c = 0; c < 3; ++c) {
        px[c] = static_cast<std::uint8_t>(std::lround(px[c] * (1.0 - alpha) + rgb[c] * alpha));
    }
    px[3] = 255;
}

constexpr std::array<std::uint8_t, 3> kOutline{25, 25, 25};

// Coverage-weighted shapes centred at (cx, cy): filled disc with a dark outline, hollow ring,
// filled diamond with a dark outline.
void draw_disc(RenderedFrame& f, double cx, double cy, double r, std::array<std::uint8_t, 3> rgb) {
    const int x0 = static_cast<int>(std::floor(cx - r - 2));
    const int x1 = static_cast<int>(std::ceil(cx + r + 2));
    const int y0 = static_cast<int>(std::floor(cy - r - 2));
    const int y1 = static_cast<int>(std::ceil(cy + r + 2));
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
            blend(f, x, y, kOutline, std::clamp(r + 1.5 - d, 0.0, 1.0));
            blend(f, x, y, rgb, std::clamp(r - 0.5 - d, 0.0, 1.0));
        }
    }
}

void draw_ring(RenderedFrame& f, double cx, double cy, double r, double width,
               std::array<std::uint8_t, 3> rgb, double opacity) {
    const int x0 = static_cast<int>(std::floor(cx - r - 2));
    const int x1 = static_cast<int>(std::ceil(cx + r + 2));
    const int y0 = static_cast<int>(std::floor(cy - r - 2));
    const int y1 = static_cast<int>(std::ceil(cy + r + 2));
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
            const double coverage =
                std::clamp(0.5 * width + 0.5 - std::abs(d - (r - 0.5 * width)), 0.0, 1.0);
            blend(f, x, y, rgb, opacity * coverage);
        }
    }
}

void draw_diamond(RenderedFrame& f, double cx, double cy, double r, std::array<std::uint8_t, 3> rgb,
                  bool hollow, double opacity) {
    const int x0 = static_cast<int>(std::floor(cx - r - 2));
    const int x1 = static_cast<int>(std::ceil(cx + r + 2));
    const int y0 = static_cast<int>(std::floor(cy - r - 2));
    const int y1 = static_cast<int>(std::ceil(cy + r + 2));
    const double width = std::max(2.0, 0.25 * r);
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            // L1 distance scaled to a Euclidean-like edge distance.
            const double d = (std::abs(x + 0.5 - cx) + std::abs(y + 0.5 - cy)) / std::sqrt(2.0);
            const double edge = r / std::sqrt(2.0);
            if (hollow) {
                const double coverage =
                    std::clamp(0.5 * width + 0.5 - std::abs(d - (edge - 0.5 * width)), 0.0, 1.0);
                blend(f, x, y, rgb, opacity * coverage);
            } else {
                blend(f, x, y, kOutline, std::clamp(edge + 1.5 - d, 0.0, 1.0));
                blend(f, x, y, rgb, std::clamp(edge - 0.5 - d, 0.0, 1.0));
            }
        }
    }
}

// Draw order (later on top) and size relative to the base radius.
int draw_rank(MarkerKind k) {
    switch (k) {
    case MarkerKind::detected_end_point:
        return 0;
    case MarkerKind::end_point:
        return 1;
    case MarkerKind::branch_point:
        return 2;
    case MarkerKind::root:
        return 3;
    }
    return 0;
}

double size_factor(MarkerKind k) {
    switch (k) {
    case MarkerKind::root:
        return 1.4;
    case MarkerKind::end_point:
        return 0.55;
    default:
        return 1.0;
    }
}

const char* legend_name(MarkerKind k) {
    switch (k) {
    case MarkerKind::root:
        return "ROOT";
    case MarkerKind::detected_end_point:
        return "END-POINTS (SPHERE TEST)";
    case MarkerKind::end_point:
        return "END-POINTS (U)";
    case MarkerKind::branch_point:
        return "BRANCH POINTS (U)";
    }
    return "";
}

} // namespace

std::array<std::uint8_t, 3> marker_colour(MarkerKind kind) {
    switch (kind) {
    case MarkerKind::root:
        return {255, 128, 0};
    case MarkerKind::detected_end_point:
        return {225, 0, 225};
    case MarkerKind::end_point:
        return {0, 175, 255};
    case MarkerKind::branch_point:
        return {0, 200, 70};
    }
    return {255, 255, 255};
}

std::vector<FeatureMarker> markers_from_feature_field(const geometry::Mesh& mesh) {
    const auto it = mesh.vertex_fields.find(geometry::kFeatureField);
    if (it == mesh.vertex_fields.end()) {
        throw engine::Error(
            "--features: the mesh has no 'feature' vertex field (write one with ramus param "
            "--out FILE.ply)");
    }
    const Eigen::VectorXd& flags = it->second;
    std::vector<FeatureMarker> markers;
    for (Eigen::Index v = 0; v < flags.size() && v < mesh.V.rows(); ++v) {
        const double value = flags[v];
        if (!(value == 0.0 || value == 1.0 || value == 2.0 || value == 3.0)) {
            throw engine::Error("--features: vertex " + std::to_string(v) + " has feature value " +
                                std::to_string(value) + " (expected 0..3)");
        }
        if (value == 0.0) {
            continue;
        }
        FeatureMarker m;
        m.position = mesh.V.row(v).transpose();
        m.kind = value == 1.0   ? MarkerKind::end_point
                 : value == 2.0 ? MarkerKind::branch_point
                                : MarkerKind::root;
        markers.push_back(m);
    }
    return markers;
}

std::vector<FeatureMarker> markers_from_param(const geometry::Mesh& mesh,
                                              const geometry::Parameterization& param) {
    std::vector<FeatureMarker> markers;
    auto add = [&](const std::vector<int>& vertices, MarkerKind kind) {
        for (const int v : vertices) {
            if (v >= 0 && v < mesh.V.rows()) {
                markers.push_back({mesh.V.row(v).transpose(), kind});
            }
        }
    };
    add(param.endpoints, MarkerKind::detected_end_point);
    add(param.feature_endpoints, MarkerKind::end_point);
    add(param.branch_points, MarkerKind::branch_point);
    add(param.roots, MarkerKind::root);
    return markers;
}

ScreenPoint project_to_pixel(const engine::CameraMatrices& camera, std::uint32_t width,
                             std::uint32_t height, const Eigen::Vector3d& point) {
    const glm::vec4 world(static_cast<float>(point.x()), static_cast<float>(point.y()),
                          static_cast<float>(point.z()), 1.0f);
    const glm::vec4 view = camera.view * world;
    const glm::vec4 clip = camera.projection * view;
    ScreenPoint s;
    s.depth = -view.z;
    s.in_front = clip.w > 0.0f && s.depth >= camera.near_plane;
    if (!s.in_front) {
        return s;
    }
    // Vulkan: NDC x right, y down (the projection flips y), viewport covering the frame.
    s.x = (0.5 * (clip.x / clip.w) + 0.5) * width;
    s.y = (0.5 * (clip.y / clip.w) + 0.5) * height;
    return s;
}

std::vector<char> marker_visibility(const geometry::Mesh& mesh, const Eigen::Vector3d& eye,
                                    const std::vector<FeatureMarker>& markers, double tolerance) {
    std::vector<char> visible(markers.size(), 1);
    std::vector<Eigen::Vector3d> dir(markers.size());
    std::vector<double> t_max(markers.size());
    for (std::size_t m = 0; m < markers.size(); ++m) {
        const Eigen::Vector3d target = markers[m].position;
        dir[m] = target - eye;
        // Hits within `tolerance` of the marker (its own neighbourhood, met by grazing rays near
        // the silhouette) do not count.
        const double length = dir[m].norm();
        t_max[m] = length > 0.0 ? 1.0 - tolerance / length : 0.0;
    }
    // Möller–Trumbore per (triangle, marker), triangles outermost so the mesh streams once.
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
        const Eigen::Vector3d e1 = mesh.V.row(mesh.F(f, 1)).transpose() - a;
        const Eigen::Vector3d e2 = mesh.V.row(mesh.F(f, 2)).transpose() - a;
        const Eigen::Vector3d s = eye - a;
        const Eigen::Vector3d q = s.cross(e1);
        for (std::size_t m = 0; m < markers.size(); ++m) {
            if (visible[m] == 0 || !(t_max[m] > 0.0)) {
                continue;
            }
            const Eigen::Vector3d p = dir[m].cross(e2);
            const double det = e1.dot(p);
            if (std::abs(det) < 1e-300) {
                continue;
            }
            const double inv = 1.0 / det;
            const double u = s.dot(p) * inv;
            if (u < 0.0 || u > 1.0) {
                continue;
            }
            const double v = dir[m].dot(q) * inv;
            if (v < 0.0 || u + v > 1.0) {
                continue;
            }
            const double t = e2.dot(q) * inv;
            if (t > 0.0 && t < t_max[m]) {
                visible[m] = 0;
            }
        }
    }
    return visible;
}

int draw_text(RenderedFrame& frame, int x, int y, const std::string& text, int scale,
              std::array<std::uint8_t, 3> colour) {
    scale = std::max(scale, 1);
    int pen = x;
    for (const char c : text) {
        if (const Glyph* g = glyph(c)) {
            for (int row = 0; row < 7; ++row) {
                for (int col = 0; col < 5; ++col) {
                    if ((g->rows[static_cast<std::size_t>(row)] >> (4 - col)) & 1) {
                        for (int sy = 0; sy < scale; ++sy) {
                            for (int sx = 0; sx < scale; ++sx) {
                                blend(frame, pen + col * scale + sx, y + row * scale + sy, colour,
                                      1.0);
                            }
                        }
                    }
                }
            }
        }
        pen += 6 * scale;
    }
    return pen - x;
}

OverlayStats draw_feature_overlay(RenderedFrame& frame, const engine::CameraMatrices& camera,
                                  const geometry::Mesh& occluder,
                                  const std::vector<FeatureMarker>& markers,
                                  const OverlayOptions& options) {
    if (frame.rgba.size() != std::size_t(frame.width) * frame.height * 4) {
        throw std::invalid_argument("feature overlay: frame buffer does not match its size");
    }
    OverlayStats stats;
    const double radius =
        options.radius_px > 0.0 ? options.radius_px : std::max(4.0, frame.height / 80.0);
    // Hits closer than a few edge lengths to the marker are its own neighbourhood (grazing rays
    // near the silhouette: at 10 degrees a neighbour 1 edge away is hit ~6 edges along the
    // ray); at most 2% of the mesh's size, for coarse meshes.
    double edge = 0.0;
    for (Eigen::Index f = 0; f < occluder.F.rows(); ++f) {
        edge += (occluder.V.row(occluder.F(f, 0)) - occluder.V.row(occluder.F(f, 1))).norm();
    }
    edge = occluder.F.rows() > 0 ? edge / static_cast<double>(occluder.F.rows()) : 0.0;
    const double diagonal =
        occluder.V.rows() > 0
            ? (occluder.V.colwise().maxCoeff() - occluder.V.colwise().minCoeff()).norm()
            : 0.0;
    const double tolerance = std::min(6.0 * edge, 0.02 * diagonal);
    const Eigen::Vector3d eye(camera.eye.x, camera.eye.y, camera.eye.z);
    const std::vector<char> visible = marker_visibility(occluder, eye, markers, tolerance);

    std::vector<std::size_t> order(markers.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
    }
    // Kinds in draw order; hidden markers first so that visible ones lie on top.
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if (visible[a] != visible[b]) {
            return visible[a] < visible[b];
        }
        return draw_rank(markers[a].kind) < draw_rank(markers[b].kind);
    });
    for (const std::size_t i : order) {
        const FeatureMarker& m = markers[i];
        const ScreenPoint s = project_to_pixel(camera, frame.width, frame.height, m.position);
        const double r = radius * size_factor(m.kind);
        if (!s.in_front || s.x < -r || s.y < -r || s.x > frame.width + r ||
            s.y > frame.height + r) {
            ++stats.off_screen;
            continue;
        }
        const auto rgb = marker_colour(m.kind);
        if (visible[i] != 0) {
            ++stats.visible;
            if (m.kind == MarkerKind::branch_point) {
                draw_diamond(frame, s.x, s.y, 1.25 * r, rgb, false, 1.0);
            } else {
                draw_disc(frame, s.x, s.y, r, rgb);
            }
        } else {
            ++stats.hidden;
            if (m.kind == MarkerKind::branch_point) {
                draw_diamond(frame, s.x, s.y, 1.25 * r, rgb, true, 0.7);
            } else {
                draw_ring(frame, s.x, s.y, r, std::max(2.0, 0.3 * r), rgb, 0.7);
            }
        }
    }
    if (!options.legend || markers.empty()) {
        return stats;
    }
    // Legend: swatch + name + count per kind present, along the bottom edge.
    int counts[4] = {0, 0, 0, 0};
    for (const FeatureMarker& m : markers) {
        ++counts[static_cast<int>(m.kind)];
    }
    const MarkerKind kinds[] = {MarkerKind::root, MarkerKind::detected_end_point,
                                MarkerKind::end_point, MarkerKind::branch_point};
    std::vector<std::pair<MarkerKind, std::string>> items;
    for (const MarkerKind k : kinds) {
        if (counts[static_cast<int>(k)] > 0) {
            items.emplace_back(k, std::string(legend_name(k)) + " " +
                                      std::to_string(counts[static_cast<int>(k)]));
        }
    }
    const std::string hidden_note = "HOLLOW = HIDDEN";
    auto legend_width = [&](int scale) {
        int w = 0;
        for (const auto& [k, text] : items) {
            w += 10 * scale + static_cast<int>(text.size()) * 6 * scale + 8 * scale;
        }
        return w + static_cast<int>(hidden_note.size()) * 6 * scale;
    };
    int scale = std::max(1, static_cast<int>(frame.height / 360));
    while (scale > 1 && legend_width(scale) + 8 * scale > static_cast<int>(frame.width)) {
        --scale;
    }
    const int pad = 3 * scale;
    const int box_h = 7 * scale + 2 * pad;
    const int y0 = static_cast<int>(frame.height) - box_h;
    for (int y = std::max(0, y0); y < static_cast<int>(frame.height); ++y) {
        for (int x = 0; x < static_cast<int>(frame.width); ++x) {
            blend(frame, x, y, {255, 255, 255}, 0.8);
        }
    }
    int pen = pad;
    const double cy = y0 + pad + 3.5 * scale;
    for (const auto& [k, text] : items) {
        const double sr = 3.5 * scale;
        if (k == MarkerKind::branch_point) {
            draw_diamond(frame, pen + sr, cy, 1.2 * sr, marker_colour(k), false, 1.0);
        } else {
            draw_disc(frame, pen + sr, cy, sr, marker_colour(k));
        }
        pen += 10 * scale;
        pen += draw_text(frame, pen, y0 + pad, text, scale, {20, 20, 20});
        pen += 8 * scale;
    }
    draw_text(frame, pen, y0 + pad, hidden_note, scale, {90, 90, 90});
    return stats;
}

} // namespace ramus::frame
