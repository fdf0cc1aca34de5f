// passes/mask_depth_pass + passes/shade_pass on lavapipe against analytic answers: a square
// z = 0 plane [-1,1]^2 seen head-on from distance 4 (Y up, azimuth 0 puts the eye on +Z).
// Every surface pixel has linear depth exactly 4, normal (0,0,1), and attribute = world x of
// the pixel centre's ray hit, x = ndc_x * tan_half_fov_x * 4. With a per-vertex scalar the same
// raster also writes the interpolated scalar. Validation on; no messages allowed.
#include "tests/engine/vk_test_fixture.h"

#include "engine/core/error.h"
#include "engine/scene/gpu_mesh.h"
#include "engine/scene/orbit_camera.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/graph_backend.h"
#include "engine/vulkan/transfer.h"
#include "passes/mask_depth_pass.h"
#include "passes/shade_pass.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

constexpr std::uint32_t kSize = 64;

struct Readback {
    std::vector<float> normal; // per pixel: the decoded unit normal and 1 on the surface, else 0
    std::vector<float> depth;
    std::vector<float> attribute;
    std::vector<std::uint8_t> shaded;
    std::vector<float> scalar; // only when rendered with a scalar
};

class Raster : public ramus::test::VulkanTest {
protected:
    void release_resources() override {
        graph_.reset();
        backend_.reset();
        scalar_.reset();
        mesh_.reset();
    }

    static std::vector<ramus::engine::MeshVertex> square() {
        return {
            {{-1, -1, 0}, {0, 0, 1}, -1.0f},
            {{1, -1, 0}, {0, 0, 1}, 1.0f},
            {{1, 1, 0}, {0, 0, 1}, 1.0f},
            {{-1, 1, 0}, {0, 0, 1}, -1.0f},
        };
    }

    /// scalar: when given (one float per vertex), the raster also writes the scalar target.
    Readback render(const ramus::engine::CameraMatrices& camera,
                    const std::vector<ramus::engine::MeshVertex>& vertices = square(),
                    const std::vector<std::uint32_t>& indices = {0, 1, 2, 0, 2, 3},
                    const std::optional<std::vector<float>>& scalar = std::nullopt) {
        using namespace ramus;
        release_resources(); // a previous render's graph goes before its backend
        mesh_ = std::make_unique<engine::GpuMesh>(context(), vertices, indices);
        backend_ = std::make_unique<engine::VulkanGraphBackend>(context());
        graph_ = std::make_unique<engine::RenderGraph>(*backend_);
        passes::MaskDepthKernels raster(context());
        passes::ShadeKernels shade(context());

        auto inputs = passes::import_mesh(*graph_, *mesh_);
        if (scalar) {
            scalar_ =
                std::make_unique<engine::Buffer>(passes::upload_vertex_scalar(context(), *scalar));
            inputs.scalar = passes::import_vertex_scalar(*graph_, *scalar_);
        }
        const auto targets = passes::add_mask_depth_pass(*graph_, raster, {camera}, inputs);
        EXPECT_EQ(targets.scalar.valid(), scalar.has_value());
        passes::ShadeParams params;
        params.tan_half_fov_x = camera.tan_half_fov_x;
        params.tan_half_fov_y = camera.tan_half_fov_y;
        const auto shaded = passes::add_shade_pass(
            *graph_, shade, params, {targets.normal, targets.depth, targets.attribute});

        const VkDeviceSize pixels = kSize * kSize;
        std::vector<engine::Buffer> host;
        std::vector<std::pair<engine::ImageHandle, VkDeviceSize>> images = {
            {targets.normal, 4}, {targets.depth, 4}, {targets.attribute, 4}, {shaded, 4}};
        if (scalar) {
            images.emplace_back(targets.scalar, 4);
        }
        for (const auto& [image, texel] : images) {
            host.emplace_back(context(), pixels * texel, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                              engine::MemoryUsage::Readback);
            engine::ImportedBuffer imported;
            imported.buffer = host.back().handle();
            imported.size = host.back().size();
            imported.final = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT,
                              VK_ACCESS_2_HOST_READ_BIT};
            engine::BufferHandle dst =
                graph_->import_buffer("host" + std::to_string(host.size()), imported);
            const engine::ImageHandle src = image;
            graph_->add_pass(
                "copy" + std::to_string(host.size()), engine::PassKind::Transfer,
                [&](engine::PassBuilder& b) {
                    b.read(src, engine::Access::TransferSrc);
                    dst = b.write(dst, engine::Access::TransferDst);
                },
                [src, dst](engine::PassContext& ctx) {
                    const VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
                    engine::cmd_copy_image_to_buffer(ctx.command_buffer(), ctx.image(src), aspect,
                                                     ctx.image_extent(src), ctx.buffer(dst));
                });
        }
        graph_->compile({kSize, kSize});
        context().submit_once([&](VkCommandBuffer cmd) { graph_->execute(cmd); });

        Readback out;
        out.depth.resize(pixels);
        std::memcpy(out.depth.data(), host[1].mapped(), pixels * 4);
        out.normal.resize(pixels * 4);
        const auto* snorm = reinterpret_cast<const std::int16_t*>(host[0].mapped());
        for (std::size_t i = 0; i < pixels; ++i) {
            const bool covered = out.depth[i] > 0.0f;
            const glm::vec3 n =
                covered ? ramus::passes::decode_view_normal(snorm[2 * i], snorm[2 * i + 1])
                        : glm::vec3(0.0f);
            out.normal[4 * i] = n.x;
            out.normal[4 * i + 1] = n.y;
            out.normal[4 * i + 2] = n.z;
            out.normal[4 * i + 3] = covered ? 1.0f : 0.0f;
        }
        out.attribute.resize(pixels);
        std::memcpy(out.attribute.data(), host[2].mapped(), pixels * 4);
        out.shaded.resize(pixels * 4);
        std::memcpy(out.shaded.data(), host[3].mapped(), pixels * 4);
        if (scalar) {
            out.scalar.resize(pixels);
            std::memcpy(out.scalar.data(), host[4].mapped(), pixels * 4);
        }
        return out;
    }

    static ramus::engine::CameraMatrices head_on() {
        ramus::engine::OrbitCameraSpec spec;
        spec.azimuth_deg = 0.0f;
        spec.elevation_deg = 0.0f;
        spec.distance = 4.0f;
        const ramus::engine::Bounds bounds{{-1, -1, 0}, {1, 1, 0}};
        return ramus::engine::orbit_camera(spec, bounds, 1.0f);
    }

    std::unique_ptr<ramus::engine::GpuMesh> mesh_;
    std::unique_ptr<ramus::engine::Buffer> scalar_;
    std::unique_ptr<ramus::engine::VulkanGraphBackend> backend_;
    std::unique_ptr<ramus::engine::RenderGraph> graph_;
};

} // namespace

TEST_F(Raster, PlaneHeadOnMatchesAnalyticDepthNormalAttributeAndCoverage) {
    ramus::engine::OrbitCameraSpec spec;
    spec.azimuth_deg = 0.0f;
    spec.elevation_deg = 0.0f;
    spec.distance = 4.0f;
    ramus::engine::Bounds bounds{{-1, -1, 0}, {1, 1, 0}};
    const auto camera = ramus::engine::orbit_camera(spec, bounds, 1.0f);
    const Readback r = render(camera);

    int covered = 0, expected_covered = 0, mismatched = 0;
    for (std::uint32_t y = 0; y < kSize; ++y) {
        for (std::uint32_t x = 0; x < kSize; ++x) {
            const std::size_t i = y * kSize + x;
            // World position of the pixel centre's ray on z = 0 (y down in the image).
            const float ndc_x = (x + 0.5f) / kSize * 2.0f - 1.0f;
            const float ndc_y = (y + 0.5f) / kSize * 2.0f - 1.0f;
            const float wx = ndc_x * camera.tan_half_fov_x * 4.0f;
            const float wy = -ndc_y * camera.tan_half_fov_y * 4.0f;
            const bool inside = std::abs(wx) < 1.0f && std::abs(wy) < 1.0f;
            const bool surface = r.normal[4 * i + 3] > 0.5f;
            covered += surface;
            expected_covered += inside;
            // Pixels whose centre is within 1e-3 of the square's edge may go either way.
            const bool borderline =
                std::abs(std::abs(wx) - 1.0f) < 1e-3f || std::abs(std::abs(wy) - 1.0f) < 1e-3f;
            if (!borderline && surface != inside) {
                ++mismatched;
            }
            if (surface) {
                EXPECT_NEAR(r.depth[i], 4.0f, 1e-4f) << x << "," << y;
                EXPECT_NEAR(r.normal[4 * i + 0], 0.0f, 1e-3f);
                EXPECT_NEAR(r.normal[4 * i + 1], 0.0f, 1e-3f);
                EXPECT_NEAR(r.normal[4 * i + 2], 1.0f, 1e-3f);
                EXPECT_NEAR(r.attribute[i], wx, 2e-4f) << x << "," << y;
            } else {
                EXPECT_EQ(r.depth[i], 0.0f);
                EXPECT_EQ(r.attribute[i], 0.0f);
                // Background is the default white.
                EXPECT_EQ(r.shaded[4 * i + 0], 255);
                EXPECT_EQ(r.shaded[4 * i + 1], 255);
                EXPECT_EQ(r.shaded[4 * i + 2], 255);
            }
        }
    }
    EXPECT_EQ(mismatched, 0);
    EXPECT_GT(expected_covered, 100);
    EXPECT_NEAR(covered, expected_covered, 4 * kSize * 0.05);

    // Centre pixel: n = v = (0,0,~1), so diffuse = specular ~ 1:
    // colour = base * (ambient + (1 - ambient) * d) + specular * d^32, encoded with sqrt.
    const ramus::passes::ShadeParams p;
    const std::size_t c = (kSize / 2) * kSize + kSize / 2;
    const float ndc = 0.5f / kSize * 2.0f; // pixel centre offset from the image centre
    const float vx = ndc * camera.tan_half_fov_x, vy = ndc * camera.tan_half_fov_y;
    const float d = 1.0f / std::sqrt(1.0f + vx * vx + vy * vy);
    const float specular_term = std::pow(d, 32.0f);
    for (int k = 0; k < 3; ++k) {
        const float linear =
            p.base_colour[k] * (p.ambient + (1.0f - p.ambient) * d) + p.specular * specular_term;
        const float expected = 255.0f * std::sqrt(std::min(linear, 1.0f));
        EXPECT_NEAR(float(r.shaded[4 * c + k]), expected, 1.01f) << "channel " << k;
    }
    EXPECT_EQ(r.shaded[4 * c + 3], 255);
}

TEST_F(Raster, BackFaceIsMirroredAndFacesTheViewer) {
    // Seen from behind (azimuth 180: eye on -Z) the square shows its back face.
    ramus::engine::OrbitCameraSpec spec;
    spec.azimuth_deg = 180.0f;
    spec.elevation_deg = 0.0f;
    spec.distance = 4.0f;
    ramus::engine::Bounds bounds{{-1, -1, 0}, {1, 1, 0}};
    const auto camera = ramus::engine::orbit_camera(spec, bounds, 1.0f);
    const Readback r = render(camera);
    const std::size_t c = (kSize / 2) * kSize + kSize / 2;
    EXPECT_GT(r.normal[4 * c + 3], 0.5f);
    EXPECT_NEAR(r.depth[c], 4.0f, 1e-4f);
    // Back face: the stored normal faces the camera (+z in view space).
    EXPECT_NEAR(r.normal[4 * c + 2], 1.0f, 1e-3f);
    // Mirrored: the attribute (world x) now decreases to the right.
    const float ndc_x = (kSize / 2 + 0.5f) / kSize * 2.0f - 1.0f;
    EXPECT_NEAR(r.attribute[c], -ndc_x * camera.tan_half_fov_x * 4.0f, 2e-4f);
}

TEST_F(Raster, DepthTestKeepsTheNearerSurfaceInEitherDrawOrder) {
    // A small square at z = 0.5 (attribute 2) in front of the big one at z = 0 (attribute 1).
    std::vector<ramus::engine::MeshVertex> v = square();
    for (auto& x : v) {
        x.attribute = 1.0f;
    }
    for (auto& x : square()) {
        v.push_back({{0.5f * x.position[0], 0.5f * x.position[1], 0.5f}, {0, 0, 1}, 2.0f});
    }
    ramus::engine::OrbitCameraSpec spec;
    spec.azimuth_deg = 0.0f;
    spec.elevation_deg = 0.0f;
    spec.distance = 4.0f;
    // Bounds centred on z = 0 so the eye is at z = 4 (depths 3.5 and 4).
    const ramus::engine::Bounds bounds{{-1, -1, -0.5f}, {1, 1, 0.5f}};
    const auto camera = ramus::engine::orbit_camera(spec, bounds, 1.0f);
    const std::size_t c = (kSize / 2) * kSize + kSize / 2;
    for (const std::vector<std::uint32_t>& order :
         {std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7},
          std::vector<std::uint32_t>{4, 5, 6, 4, 6, 7, 0, 1, 2, 0, 2, 3}}) {
        const Readback r = render(camera, v, order);
        EXPECT_NEAR(r.depth[c], 3.5f, 1e-4f);
        EXPECT_FLOAT_EQ(r.attribute[c], 2.0f);
        // A pixel covered by the big square only.
        const std::size_t edge = (kSize / 2) * kSize + kSize / 2 + 20;
        EXPECT_NEAR(r.depth[edge], 4.0f, 1e-4f);
        EXPECT_FLOAT_EQ(r.attribute[edge], 1.0f);
    }
}

TEST_F(Raster, ScalarTargetIsTheInterpolatedScalarAndLeavesTheOtherTargetsAlone) {
    // s = 2 + x + y / 2 at the square's corners: linear in (x, y), so the barycentric
    // interpolation over either triangle reproduces it exactly at every pixel centre; four
    // distinct corner values also catch a wrong per-vertex fetch of binding 1.
    std::vector<float> scalar;
    for (const auto& v : square()) {
        scalar.push_back(2.0f + v.position[0] + 0.5f * v.position[1]);
    }
    const auto camera = head_on();
    const Readback plain = render(camera);
    const Readback r = render(camera, square(), {0, 1, 2, 0, 2, 3}, scalar);

    // The scalar variant's other targets are the plain raster's, bit for bit.
    EXPECT_EQ(r.normal, plain.normal);
    EXPECT_EQ(r.depth, plain.depth);
    EXPECT_EQ(r.attribute, plain.attribute);
    EXPECT_EQ(r.shaded, plain.shaded);

    int surface = 0;
    double worst = 0.0;
    for (std::uint32_t y = 0; y < kSize; ++y) {
        for (std::uint32_t x = 0; x < kSize; ++x) {
            const std::size_t i = y * kSize + x;
            if (r.normal[4 * i + 3] <= 0.5f) {
                EXPECT_EQ(r.scalar[i], 0.0f) << "background " << x << "," << y;
                continue;
            }
            ++surface;
            const double ndc_x = (x + 0.5) / kSize * 2.0 - 1.0;
            const double ndc_y = (y + 0.5) / kSize * 2.0 - 1.0;
            const double wx = ndc_x * camera.tan_half_fov_x * 4.0;
            const double wy = -ndc_y * camera.tan_half_fov_y * 4.0;
            const double expected = 2.0 + wx + 0.5 * wy;
            const double relative = std::abs(r.scalar[i] - expected) / expected;
            worst = std::max(worst, relative);
            EXPECT_LE(relative, 1e-4) << x << "," << y << ": " << r.scalar[i] << " vs " << expected;
        }
    }
    std::printf("[ raster scalar ] %d surface pixels, worst relative error %.3g\n", surface, worst);
    EXPECT_GT(surface, 100);
}

TEST_F(Raster, ScalarBufferShorterThanTheMeshThrowsWhenRecorded) {
    using namespace ramus;
    mesh_ = std::make_unique<engine::GpuMesh>(context(), square(),
                                              std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3});
    const std::vector<float> three = {0.0f, 1.0f, 2.0f}; // the square has four vertices
    scalar_ = std::make_unique<engine::Buffer>(passes::upload_vertex_scalar(context(), three));
    backend_ = std::make_unique<engine::VulkanGraphBackend>(context());
    graph_ = std::make_unique<engine::RenderGraph>(*backend_);
    passes::MaskDepthKernels raster(context());
    auto inputs = passes::import_mesh(*graph_, *mesh_);
    inputs.scalar = passes::import_vertex_scalar(*graph_, *scalar_);
    const auto targets = passes::add_mask_depth_pass(*graph_, raster, {head_on()}, inputs);
    // A reader of the scalar that the graph keeps, so the raster is not culled.
    graph_->add_pass(
        "consume", engine::PassKind::Transfer,
        [&](engine::PassBuilder& b) {
            b.read(targets.scalar, engine::Access::TransferSrc);
            b.side_effect();
        },
        [](engine::PassContext&) {});
    graph_->compile({kSize, kSize});
    try {
        context().submit_once([&](VkCommandBuffer cmd) { graph_->execute(cmd); });
        ADD_FAILURE() << "a short scalar buffer was drawn";
    } catch (const engine::Error& e) {
        EXPECT_NE(std::string(e.what()).find("scalar buffer"), std::string::npos) << e.what();
    }
    EXPECT_THROW(passes::upload_vertex_scalar(context(), {}), engine::Error);
}
