#pragma once
// End-points, branch points and the root drawn as markers over a rendered frame
// (`ramus render --features auto|FILE.ply`; the viewer draws the same kinds in the same colours).
//
// Each marker's world position is projected with the frame's own camera
// (engine/scene/orbit_camera.h: the same spec, bounds and aspect give the same matrices), then
// drawn on the RGBA frame after readback (sRGB, rows top first):
//   root                          orange disc, larger, dark outline
//   end-point (sphere test)       magenta disc   (root detection on the contracted mesh, Sec. 3)
//   end-point (U)                 cyan disc, smaller (local maximum of U, Sec. 4.1)
//   branch point (U)              green diamond  (saddle of U, Sec. 4.1)
// A marker hidden behind the surface (the segment from the eye to it crosses a triangle farther
// than min(6 mean edge lengths, 2% of the mesh's diagonal) from it) is
// drawn hollow, as a ring of the same colour at 70% opacity, so that ends on the far side still
// show where they are. A legend line with the counts goes along the bottom edge.
#include "engine/scene/orbit_camera.h"
#include "geometry/mesh/mesh.h"
#include "geometry/param/parameterize.h"
#include "passes/frame/frame_renderer.h"

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ramus::frame {

enum class MarkerKind : std::uint8_t { end_point, detected_end_point, branch_point, root };

struct FeatureMarker {
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< world units
    MarkerKind kind = MarkerKind::end_point;
};

/// Markers from a mesh's `feature` vertex field (the PLY of `ramus param`: 1 end-point, 2 branch
/// point, 3 root; 0 none). Throws std::invalid_argument when the mesh has no such field or a
/// value is not one of 0..3.
std::vector<FeatureMarker> markers_from_feature_field(const geometry::Mesh& mesh);

/// Markers of a parameterization of `mesh`: its roots, the root-detection end-points, and the U
/// end-points and branch points.
std::vector<FeatureMarker> markers_from_param(const geometry::Mesh& mesh,
                                              const geometry::Parameterization& param);

struct ScreenPoint {
    double x = 0.0;        ///< pixels from the left edge (pixel i covers [i, i+1))
    double y = 0.0;        ///< pixels from the top edge
    double depth = 0.0;    ///< linear view depth (world units in front of the eye)
    bool in_front = false; ///< in front of the near plane (else x, y are meaningless)
};

/// Projects a world point with the camera of a width×height frame (Vulkan clip space, y down).
ScreenPoint project_to_pixel(const engine::CameraMatrices& camera, std::uint32_t width,
                             std::uint32_t height, const Eigen::Vector3d& point);

/// Per marker: 1 when no triangle of `mesh` crosses the segment from `eye` to the marker, hits
/// within `tolerance` of the marker (along the segment) not counting; else 0. Brute force over
/// the triangles (markers × triangles ray tests; ~20 ms per 100k triangles and 10 markers).
std::vector<char> marker_visibility(const geometry::Mesh& mesh, const Eigen::Vector3d& eye,
                                    const std::vector<FeatureMarker>& markers, double tolerance);

struct OverlayOptions {
    /// Marker radius in pixels; <= 0: max(4, height / 80).
    double radius_px = 0.0;
    bool legend = true;
};

struct OverlayStats {
    int visible = 0;
    int hidden = 0;
    int off_screen = 0;
};

/// The sRGB colour of a marker kind: the one marker colour table (render --features and the
/// viewer's glyphs).
std::array<std::uint8_t, 3> marker_colour(MarkerKind kind);

/// Draws the markers (and the legend) onto frame.rgba. `occluder` is the rendered mesh (for the
/// hidden test); `camera` the frame's camera matrices. Throws std::invalid_argument when the
/// frame's pixel buffer does not match its size.
OverlayStats draw_feature_overlay(RenderedFrame& frame, const engine::CameraMatrices& camera,
                                  const geometry::Mesh& occluder,
                                  const std::vector<FeatureMarker>& markers,
                                  const OverlayOptions& options = {});

/// Draws `text` (A-Z, 0-9, space and - ( ) : , . = /; lower case is drawn as upper case, other
/// characters as blanks) with a 5×7 pixel font scaled by `scale`, top-left corner at (x, y).
/// Returns the width drawn in pixels.
int draw_text(RenderedFrame& frame, int x, int y, const std::string& text, int scale,
              std::array<std::uint8_t, 3> colour);

} // namespace ramus::frame
