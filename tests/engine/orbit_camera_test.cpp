// engine/scene/orbit_camera: the pan offset is additive (zero keeps the un-panned camera), the
// target is looked at (it projects to the image centre), the eye keeps its direction and
// distance from the target, and the near/far planes still enclose the bounds.
#include "engine/core/error.h"
#include "engine/scene/orbit_camera.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using ramus::engine::Bounds;
using ramus::engine::CameraMatrices;
using ramus::engine::orbit_camera;
using ramus::engine::OrbitCameraSpec;
using ramus::engine::UpAxis;

Bounds box() {
    Bounds b;
    b.min = {-1.0f, 0.5f, -2.0f};
    b.max = {3.0f, 2.5f, 1.0f};
    return b;
}

glm::vec2 project(const CameraMatrices& c, glm::vec3 p, float w, float h) {
    const glm::vec4 clip = c.projection * c.view * glm::vec4(p, 1.0f);
    return {(clip.x / clip.w * 0.5f + 0.5f) * w, (clip.y / clip.w * 0.5f + 0.5f) * h};
}

float view_depth(const CameraMatrices& c, glm::vec3 p) {
    return -(c.view * glm::vec4(p, 1.0f)).z;
}

} // namespace

TEST(OrbitCamera, ZeroOffsetLooksAtTheCentre) {
    for (UpAxis up : {UpAxis::Y, UpAxis::Z}) {
        OrbitCameraSpec spec;
        spec.up = up;
        const CameraMatrices c = orbit_camera(spec, box(), 1.5f);
        EXPECT_EQ(c.target, box().center());
        EXPECT_FLOAT_EQ(c.center_depth, c.distance);
        EXPECT_NEAR(glm::length(c.eye - box().center()), c.distance, 1e-4f * c.distance);
        const glm::vec2 p = project(c, box().center(), 300.0f, 200.0f);
        EXPECT_NEAR(p.x, 150.0f, 1e-3f);
        EXPECT_NEAR(p.y, 100.0f, 1e-3f);
    }
}

TEST(OrbitCamera, OffsetMovesTargetAndEyeTogether) {
    OrbitCameraSpec spec;
    spec.azimuth_deg = 70.0f;
    spec.elevation_deg = -35.0f;
    const CameraMatrices base = orbit_camera(spec, box(), 1.25f);
    spec.target_offset = {0.7f, -1.1f, 2.3f};
    const CameraMatrices c = orbit_camera(spec, box(), 1.25f);
    EXPECT_FLOAT_EQ(c.distance, base.distance) << "framing ignores the pan";
    const glm::vec3 target = box().center() + spec.target_offset;
    EXPECT_NEAR(glm::length(c.target - target), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length((c.eye - c.target) - (base.eye - base.target)), 0.0f, 1e-5f);
    const glm::vec2 p = project(c, target, 500.0f, 400.0f);
    EXPECT_NEAR(p.x, 250.0f, 1e-2f);
    EXPECT_NEAR(p.y, 200.0f, 1e-2f);
    // Same rotation: a pure translation of the view.
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            EXPECT_NEAR(c.view[i][j], base.view[i][j], 1e-6f);
        }
    }
    EXPECT_NEAR(c.center_depth, view_depth(c, box().center()), 1e-4f);
    const Bounds b = box();
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                               (i & 4) ? b.max.z : b.min.z);
        const float z = view_depth(c, corner);
        EXPECT_GE(z, c.near_plane);
        EXPECT_LE(z, c.far_plane);
    }
}

TEST(OrbitCamera, NonFiniteOffsetThrows) {
    OrbitCameraSpec spec;
    spec.target_offset.y = std::numeric_limits<float>::quiet_NaN();
    EXPECT_THROW(orbit_camera(spec, box(), 1.0f), ramus::engine::Error);
    spec.target_offset.y = std::numeric_limits<float>::infinity();
    EXPECT_THROW(orbit_camera(spec, box(), 1.0f), ramus::engine::Error);
}
