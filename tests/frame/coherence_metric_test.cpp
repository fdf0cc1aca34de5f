// The temporal metric (frame/coherence_metric.h) on analytic frames: a cylinder of radius 1 about
// the y axis, ray-cast here per pixel (through the inverse of the camera's clip matrix, not the
// product's unprojection), with a V defined on the surface as r·(φ − φ_camera), φ the point's
// azimuth about the axis. Every frame of an orbit about the axis then looks the same, but each
// surface point's V changes by exactly r·Δφ: the metric must find that by reprojection (a metric
// that compared pixels would report 0), and 0 for a static camera. Also the cut rule of the
// coherent V's history (frame/v_history.h) and the orbit schedule.
#include "engine/scene/orbit_camera.h"
#include "passes/frame/coherence_metric.h"
#include "passes/frame/v_history.h"

#include <glm/gtc/constants.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace {

using ramus::engine::CameraMatrices;
using ramus::frame::CoherenceMeter;
using ramus::frame::CoherenceOptions;
using ramus::frame::SurfaceSample;

constexpr std::uint32_t kW = 160, kH = 120;
constexpr float kHalfHeight = 3.0f;

CameraMatrices cylinder_camera(float azimuth_deg, float elevation_deg = 15.0f) {
    ramus::engine::OrbitCameraSpec spec;
    spec.azimuth_deg = azimuth_deg;
    spec.elevation_deg = elevation_deg;
    const ramus::engine::Bounds bounds{{-1.0f, -kHalfHeight, -1.0f}, {1.0f, kHalfHeight, 1.0f}};
    return ramus::engine::orbit_camera(spec, bounds, float(kW) / float(kH));
}

SurfaceSample cylinder_sample(float azimuth_deg) {
    SurfaceSample s;
    s.width = kW;
    s.height = kH;
    s.camera = cylinder_camera(azimuth_deg);
    const std::size_t n = std::size_t(kW) * kH;
    s.depth.assign(n, 0.0f);
    s.v.assign(n, std::numeric_limits<float>::infinity());
    s.position.assign(n, glm::vec3(std::numeric_limits<float>::quiet_NaN()));
    const glm::mat4 inv = glm::inverse(s.camera.projection * s.camera.view);
    const double phi_camera = glm::radians(double(azimuth_deg));
    for (std::uint32_t y = 0; y < kH; ++y) {
        for (std::uint32_t x = 0; x < kW; ++x) {
            const glm::vec2 ndc{(x + 0.5f) / kW * 2.0f - 1.0f, (y + 0.5f) / kH * 2.0f - 1.0f};
            glm::vec4 a = inv * glm::vec4(ndc, 0.0f, 1.0f), b = inv * glm::vec4(ndc, 1.0f, 1.0f);
            const glm::dvec3 o = glm::dvec3(a) / double(a.w);
            const glm::dvec3 d = glm::normalize(glm::dvec3(b) / double(b.w) - o);
            // |o + t d|² in x, z = 1: the nearer root in front of the eye.
            const double qa = d.x * d.x + d.z * d.z, qb = 2.0 * (o.x * d.x + o.z * d.z),
                         qc = o.x * o.x + o.z * o.z - 1.0;
            const double disc = qb * qb - 4.0 * qa * qc;
            if (qa <= 0.0 || disc < 0.0) {
                continue;
            }
            const double t = (-qb - std::sqrt(disc)) / (2.0 * qa);
            const glm::dvec3 p = o + t * d;
            if (t <= 0.0 || std::abs(p.y) > kHalfHeight) {
                continue;
            }
            const std::size_t i = s.pixel(x, y);
            s.position[i] = glm::vec3(p);
            s.depth[i] = -(s.camera.view * glm::vec4(glm::vec3(p), 1.0f)).z;
            double rel = std::atan2(p.x, p.z) - phi_camera; // azimuth 0: the eye on +z
            rel = std::remainder(rel, 2.0 * glm::pi<double>());
            s.v[i] = float(rel); // r = 1
        }
    }
    return s;
}

TEST(CoherenceMetric, StaticCameraScoresZero) {
    const SurfaceSample s = cylinder_sample(30.0f);
    CoherenceMeter meter(CoherenceOptions{});
    meter.add(s, s);
    const auto st = meter.stats();
    ASSERT_GT(st.pixels, 0.9 * double(st.candidates)); // all but the rim pixels
    EXPECT_LT(st.mean, 1e-6);
    EXPECT_LT(st.p95, 1e-3);
    EXPECT_EQ(st.jump_share, 0.0);
    EXPECT_EQ(st.frame_pairs, 1);
}

TEST(CoherenceMetric, TubeTurningAboutItsAxisChangesVByTheAngle) {
    for (const float step : {1.0f, 4.0f}) {
        const SurfaceSample a = cylinder_sample(30.0f), b = cylinder_sample(30.0f + step);
        CoherenceMeter meter(CoherenceOptions{});
        meter.add(a, b);
        const auto st = meter.stats();
        const double expected = glm::radians(double(step)); // |ΔV| = r Δφ at every point
        ASSERT_GT(st.pixels, 0.8 * double(st.candidates)) << step;
        EXPECT_NEAR(st.mean, expected, 0.03 * expected) << step;
        // The tail is a little higher: near the rim V changes fast across a pixel, and the
        // bilinear reading of it is off by a fraction of that change.
        EXPECT_GE(st.p95, expected - 1e-3) << step;
        EXPECT_LE(st.p95, 1.1 * expected + 1e-3) << step;
        EXPECT_EQ(st.jump_share, 0.0) << step;
    }
}

TEST(CoherenceMetric, JumpsAboveHalfARadiusAreCounted) {
    // 40°: every point's V changes by 0.70 r > r/2; the points seen in both frames only.
    const SurfaceSample a = cylinder_sample(0.0f), b = cylinder_sample(40.0f);
    CoherenceMeter meter(CoherenceOptions{});
    meter.add(a, b);
    const auto st = meter.stats();
    EXPECT_GT(st.pixels, 0);
    EXPECT_LT(st.pixels, st.candidates); // the side turning away is not visible in b
    EXPECT_NEAR(st.mean, glm::radians(40.0), 0.02);
    EXPECT_GT(st.jump_share, 0.99);
    // The radius is the unit: r̄ = 2 halves every figure (the depth tolerance, in radii, then
    // lets a few more rim pixels in).
    CoherenceOptions two;
    two.radius = 2.0;
    CoherenceMeter half(two);
    half.add(a, b);
    EXPECT_NEAR(half.stats().mean, 0.5 * st.mean, 0.01 * st.mean);
    EXPECT_EQ(half.stats().jump_share, 0.0);
}

TEST(CoherenceMetric, RejectsBadInput) {
    CoherenceOptions bad;
    bad.radius = 0.0;
    EXPECT_THROW(CoherenceMeter{bad}, std::invalid_argument);
    SurfaceSample a = cylinder_sample(0.0f), b = a;
    b.width = kW / 2;
    CoherenceMeter meter(CoherenceOptions{});
    EXPECT_THROW(meter.add(a, b), std::invalid_argument);
    b = a;
    b.v.pop_back();
    EXPECT_THROW(meter.add(a, b), std::invalid_argument);
}

TEST(CoherentHistory, CutsOnJumpsAndZoomsOnly) {
    const CameraMatrices c0 = cylinder_camera(30.0f);
    EXPECT_FALSE(ramus::frame::camera_cut(c0, c0));
    EXPECT_FALSE(ramus::frame::camera_cut(c0, cylinder_camera(31.0f)));
    EXPECT_FALSE(
        ramus::frame::camera_cut(c0, cylinder_camera(30.0f + 0.9f * ramus::frame::kCutDegrees)));
    EXPECT_TRUE(
        ramus::frame::camera_cut(c0, cylinder_camera(30.0f + 1.5f * ramus::frame::kCutDegrees)));
    EXPECT_TRUE(ramus::frame::camera_cut(c0, cylinder_camera(210.0f)));
    CameraMatrices zoom = c0;
    zoom.tan_half_fov_x *= 0.8f;
    zoom.tan_half_fov_y *= 0.8f;
    EXPECT_TRUE(ramus::frame::camera_cut(c0, zoom));
    CameraMatrices moved = c0; // the eye and target moved sideways by 30% of the distance
    const glm::vec3 side = 0.3f * c0.distance * glm::vec3(1.0f, 0.0f, 0.0f);
    moved.eye += side;
    moved.target += side;
    EXPECT_TRUE(ramus::frame::camera_cut(c0, moved));
}

TEST(OrbitFrame, AdvancesToTheFullAngleOnTheLastFrame) {
    ramus::engine::OrbitCameraSpec start;
    start.azimuth_deg = 10.0f;
    EXPECT_FLOAT_EQ(ramus::engine::orbit_frame(start, 20.0f, 0, 4).azimuth_deg, 15.0f);
    EXPECT_FLOAT_EQ(ramus::engine::orbit_frame(start, 20.0f, 3, 4).azimuth_deg, 30.0f);
    EXPECT_FLOAT_EQ(ramus::engine::orbit_frame(start, 20.0f, 3, 4).elevation_deg,
                    start.elevation_deg);
}

} // namespace
