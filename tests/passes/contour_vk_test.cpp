// Contour geometry end to end on lavapipe with validation: raster (mask_depth_pass) -> contour
// quads (compute + indirect draw) -> mask -> depth-aware JFA -> V. A cylinder of radius 1 seen
// side-on must show contour pixels just outside both silhouette lines and max V = r within 2%;
// the contour (U, V) target holds the quads' own (U, V >= 0) exactly on the quad pixels and
// (0, -1) everywhere else.
#include "engine/scene/gpu_mesh.h"
#include "engine/vulkan/transfer.h"
#include "passes/contour_pass.h"
#include "passes/mask_depth_pass.h"
#include "tests/passes/jfa_vk_test_util.h"

#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

namespace {

using ramus::engine::MeshVertex;

/// Open cylinder along x, radius r, from -half to +half, with radial normals and U = x.
void make_cylinder(float r, float half, int around, int along, std::vector<MeshVertex>& v,
                   std::vector<std::uint32_t>& idx) {
    for (int i = 0; i <= along; ++i) {
        const float x = -half + 2.0f * half * float(i) / float(along);
        for (int j = 0; j < around; ++j) {
            const float a = 2.0f * 3.14159265f * float(j) / float(around);
            const float cy = std::cos(a), cz = std::sin(a);
            v.push_back({{x, r * cy, r * cz}, {0.0f, cy, cz}, x});
        }
    }
    for (int i = 0; i < along; ++i) {
        for (int j = 0; j < around; ++j) {
            const std::uint32_t a = i * around + j, b = i * around + (j + 1) % around;
            const std::uint32_t c = a + around, d = b + around;
            idx.insert(idx.end(), {a, b, d, a, d, c});
        }
    }
}

constexpr float kExtrusion = 0.02f;            // ~2 px at depth 10
const float kFovy = 2.0f * std::atan(0.1206f); // a radius-1 tube at distance 10 is ~200 px tall

struct ContourFrame {
    int w = 160, h = 240;
    std::vector<std::uint8_t> mask;
    std::vector<float> v;
    std::vector<float> contour_uv; // 2 floats per pixel
};

/// The cylinder along x seen side-on from distance 10: mask, V and contour (U, V) read back.
ContourFrame render_cylinder(ramus::test::VRunner& runner) {
    auto& ctx = runner.context();
    ContourFrame f;
    const int w = f.w, h = f.h;
    std::vector<MeshVertex> verts;
    std::vector<std::uint32_t> idx;
    make_cylinder(1.0f, 20.0f, 96, 8, verts, idx);
    ramus::engine::GpuMesh mesh(ctx, verts, idx);

    const VkExtent2D extent{std::uint32_t(w), std::uint32_t(h)};
    const float fovy = kFovy;
    const glm::vec3 eye(0.0f, 0.0f, 10.0f);
    const glm::mat4 view = glm::lookAt(eye, glm::vec3(0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    glm::mat4 proj = glm::perspectiveRH_ZO(fovy, float(w) / float(h), 0.1f, 100.0f);
    proj[1][1] *= -1.0f; // Vulkan clip space: y down

    ramus::engine::VulkanGraphBackend backend(ctx);
    ramus::engine::RenderGraph g(backend);
    ramus::passes::MaskDepthKernels raster(ctx);
    ramus::passes::ContourKernels contour_kernels(ctx);
    ramus::passes::JfaKernels jfa(ctx);
    ramus::passes::VResolveKernels vres(ctx);

    const auto mi = ramus::passes::import_mesh(g, mesh);
    ramus::engine::CameraMatrices cam;
    cam.view = view;
    cam.projection = proj;
    cam.eye = eye;
    const auto md = ramus::passes::add_mask_depth_pass(g, raster, {cam}, mi);
    ramus::passes::ContourParams cp;
    cp.extent = extent;
    cp.view = view;
    cp.projection = proj;
    cp.eye = eye;
    cp.extrusion = kExtrusion;
    cp.triangle_count = mesh.index_count() / 3;
    cp.vertex_count = mesh.vertex_count();
    const auto co = ramus::passes::add_contour_pass(
        g, contour_kernels, cp, {mi.vertices, mi.indices, md.depth, md.depth_buffer});
    ramus::passes::JfaParams jp;
    jp.extent = extent;
    jp.depth_ref = 10.0f;
    const auto jo = ramus::passes::add_jfa_pass(g, jfa, jp, {co.mask, co.v_depth});
    const auto scale = ramus::passes::perspective_pixel_scale(fovy, h);
    const auto vo = ramus::passes::add_v_resolve_pass(
        g, vres, {extent, scale, jo.key_depth_ref, jo.key_exponent}, {jo.seeds, jo.keys});

    const VkDeviceSize bytes = VkDeviceSize(w) * h * 4;
    ramus::engine::Buffer rb_mask(ctx, VkDeviceSize(w) * h, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  ramus::engine::MemoryUsage::Readback);
    ramus::engine::Buffer rb_v(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               ramus::engine::MemoryUsage::Readback);
    ramus::engine::Buffer rb_uv(ctx, 2 * bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                ramus::engine::MemoryUsage::Readback);
    auto import_buf = [&](const char* name, ramus::engine::Buffer& b) {
        ramus::engine::ImportedBuffer ib;
        ib.buffer = b.handle();
        ib.size = b.size();
        ib.final = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT,
                    VK_ACCESS_2_HOST_READ_BIT};
        return g.import_buffer(name, ib);
    };
    auto b_mask = import_buf("rb.mask", rb_mask);
    auto b_v = import_buf("rb.v", rb_v);
    auto b_uv = import_buf("rb.contour_uv", rb_uv);
    g.add_pass(
        "readback", ramus::engine::PassKind::Transfer,
        [&](ramus::engine::PassBuilder& b) {
            b.read(co.mask, ramus::engine::Access::TransferSrc);
            b.read(vo.v, ramus::engine::Access::TransferSrc);
            b.read(co.contour_uv, ramus::engine::Access::TransferSrc);
            b_mask = b.write(b_mask, ramus::engine::Access::TransferDst);
            b_v = b.write(b_v, ramus::engine::Access::TransferDst);
            b_uv = b.write(b_uv, ramus::engine::Access::TransferDst);
        },
        [=, mask = co.mask, v = vo.v, uv = co.contour_uv](ramus::engine::PassContext& c) {
            ramus::engine::cmd_copy_image_to_buffer(c.command_buffer(), c.image(mask),
                                                    VK_IMAGE_ASPECT_COLOR_BIT, extent,
                                                    c.buffer(b_mask));
            ramus::engine::cmd_copy_image_to_buffer(
                c.command_buffer(), c.image(v), VK_IMAGE_ASPECT_COLOR_BIT, extent, c.buffer(b_v));
            ramus::engine::cmd_copy_image_to_buffer(
                c.command_buffer(), c.image(uv), VK_IMAGE_ASPECT_COLOR_BIT, extent, c.buffer(b_uv));
        });
    g.compile(extent);
    ctx.submit_once([&](VkCommandBuffer cmd) { g.execute(cmd); });

    f.mask.resize(std::size_t(w) * h);
    f.v.resize(std::size_t(w) * h);
    f.contour_uv.resize(2 * std::size_t(w) * h);
    std::memcpy(f.mask.data(), rb_mask.mapped(), f.mask.size());
    std::memcpy(f.v.data(), rb_v.mapped(), f.v.size() * 4);
    std::memcpy(f.contour_uv.data(), rb_uv.mapped(), f.contour_uv.size() * 4);
    return f;
}

} // namespace

TEST(ContourVk, CylinderContourAndScale) {
    ramus::test::VRunner runner;
    const ContourFrame f = render_cylinder(runner);
    const int w = f.w, h = f.h;
    const auto& mask = f.mask;
    const auto& v = f.v;
    // Silhouette rows: the cylinder covers rows 20..219 (half-height 100 px about row 119.5).
    std::size_t contour = 0, surface = 0, misplaced = 0;
    float vmax = 0.0f;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            if (mask[i] >= 192) {
                ++contour;
                misplaced += std::abs(std::abs(y + 0.5f - 120.0f) - 100.0f) > 3.0f;
                EXPECT_EQ(v[i], 0.0f);
            } else if (mask[i] >= 64) {
                ++surface;
                vmax = std::max(vmax, v[i]);
            }
        }
    }
    std::printf("[ contour cylinder ] %zu contour, %zu surface pixels, %zu misplaced, max V "
                "%.4f\n",
                contour, surface, misplaced, vmax);
    EXPECT_GE(contour, std::size_t(2 * w));
    EXPECT_EQ(misplaced, 0u);
    EXPECT_GT(surface, std::size_t(190 * w));
    EXPECT_NEAR(vmax, 1.0f, 0.02f);
    runner.expect_validation_clean();
}

TEST(ContourVk, ContourUvHoldsTheQuadsUvExactlyOnQuadPixels) {
    ramus::test::VRunner runner;
    const ContourFrame f = render_cylinder(runner);
    const int w = f.w, h = f.h;
    // World x of a pixel column at the silhouette's depth (~10), where U = x.
    const float tan_x = std::tan(0.5f * kFovy) * float(w) / float(h);
    std::size_t quad_pixels = 0, wrong = 0;
    float worst_u = 0.0f;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const std::size_t i = std::size_t(y) * w + x;
            const float cu = f.contour_uv[2 * i], cv = f.contour_uv[2 * i + 1];
            // The quads write mask 1 and (U, V) in the same fragment: a depth-tested quad pixel.
            if (f.mask[i] == 255) {
                ++quad_pixels;
                wrong += !(cv >= 0.0f && cv <= kExtrusion * 1.0001f);
                const float expected_u = ((x + 0.5f) / float(w) * 2.0f - 1.0f) * tan_x * 10.0f;
                worst_u = std::max(worst_u, std::abs(cu - expected_u));
            } else {
                wrong += !(cu == 0.0f && cv == -1.0f);
            }
        }
    }
    std::printf("[ contour uv ] %zu quad pixels, %zu wrong, worst |U - x| %.4f\n", quad_pixels,
                wrong, worst_u);
    EXPECT_GE(quad_pixels, std::size_t(2 * w));
    EXPECT_EQ(wrong, 0u);
    EXPECT_LT(worst_u, 0.03f); // ~3 pixels of world x at depth 10
    runner.expect_validation_clean();
}
