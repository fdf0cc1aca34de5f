#pragma once
// Runs the product's illustrative frame (frame::add_illustrative_frame: mask/depth raster with the
// scalar -> contour geometry -> depth-aware JFA -> V resolve -> composite) for composite tests
// (lavapipe, validation on), for a mesh given as engine vertices (attribute = U), indices and a
// per-vertex scalar, seen by a perspective look-at camera, with explicit composite parameters.
// Only the readback is the test's own: the composite image, the mask, the linear depth and U.
#include "engine/core/png_io.h"
#include "engine/graph/render_graph.h"
#include "engine/scene/gpu_mesh.h"
#include "engine/scene/orbit_camera.h"
#include "engine/vulkan/buffer.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/graph_backend.h"
#include "engine/vulkan/transfer.h"
#include "passes/frame/illustrative_frame.h"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

namespace ramus::test {

struct CompositeScene {
    std::vector<engine::MeshVertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<float> scalar; ///< one per vertex

    /// Appends an open cylinder of radius r from a to b (radial normals), U = distance from a +
    /// u0, scalar = fraction along the axis.
    void add_cylinder(glm::vec3 a, glm::vec3 b, float r, int around, int along, float u0 = 0.0f) {
        const glm::vec3 axis = glm::normalize(b - a);
        const float len = glm::length(b - a);
        const glm::vec3 helper = std::abs(axis.z) < 0.9f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
        const glm::vec3 e1 = glm::normalize(glm::cross(axis, helper));
        const glm::vec3 e2 = glm::cross(axis, e1);
        const auto base = std::uint32_t(vertices.size());
        for (int i = 0; i <= along; ++i) {
            const float t = float(i) / float(along);
            for (int j = 0; j < around; ++j) {
                const float ang = 2.0f * 3.14159265f * float(j) / float(around);
                const glm::vec3 n = std::cos(ang) * e1 + std::sin(ang) * e2;
                const glm::vec3 p = a + t * len * axis + r * n;
                vertices.push_back({{p.x, p.y, p.z}, {n.x, n.y, n.z}, u0 + t * len});
                scalar.push_back(t);
            }
        }
        for (int i = 0; i < along; ++i) {
            for (int j = 0; j < around; ++j) {
                const std::uint32_t p0 = base + i * around + j;
                const std::uint32_t p1 = base + i * around + (j + 1) % around;
                indices.insert(indices.end(), {p0, p1, p1 + around, p0, p1 + around, p0 + around});
            }
        }
    }
};

struct CompositeView {
    int width = 320, height = 240;
    glm::vec3 eye{0.0f, 0.0f, 10.0f};
    glm::vec3 target{0.0f};
    glm::vec3 up{0.0f, 1.0f, 0.0f};
    float fovy = 2.0f * std::atan(0.1206f); // a radius-1 tube at distance 10 is ~100 px tall
    float extrusion = 0.01f;                // contour geometry, world units
    float min_extrusion_px = 1.2f;          // ... and at least this many pixels (as ramus render)
    float depth_ref = 10.0f;
};

struct CompositeResult {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgba, mask;
    std::vector<float> depth, u;
    std::size_t at(int x, int y) const { return std::size_t(y) * width + x; }
};

class CompositeRunner {
public:
    CompositeRunner()
        : ctx_(engine::ContextConfig{}.validation(true).validation_log(log_)), backend_(ctx_),
          kernels_(ctx_) {}
    engine::Context& context() { return ctx_; }
    passes::CompositeKernels& kernels() { return kernels_.composite; }
    std::uint64_t validation_messages() const { return log_->count.load(); }
    /// Wall time of the last frame's record + submit + wait (the whole graph, no uploads).
    double last_submit_ms() const { return last_submit_ms_; }

    /// camera: when given, replaces the look-at camera of view (view.fovy must match it).
    CompositeResult run(const CompositeScene& scene, passes::CompositeParams params,
                        const CompositeView& view, const engine::CameraMatrices* camera = nullptr,
                        const std::vector<std::uint8_t>* texture = nullptr,
                        std::uint32_t texture_width = 0) {
        engine::GpuMesh mesh(ctx_, scene.vertices, scene.indices);
        engine::Buffer scalar = passes::upload_vertex_scalar(ctx_, scene.scalar);
        if (texture) {
            kernels_.composite.set_texture(
                texture_width, std::uint32_t(texture->size() / 4 / texture_width), *texture);
        }
        const VkExtent2D extent{std::uint32_t(view.width), std::uint32_t(view.height)};
        const float aspect = float(view.width) / float(view.height);
        engine::CameraMatrices cam;
        if (camera) {
            cam = *camera;
        } else {
            cam.view = glm::lookAt(view.eye, view.target, view.up);
            cam.projection = glm::perspectiveRH_ZO(view.fovy, aspect, 0.1f, 200.0f);
            cam.projection[1][1] *= -1.0f;
            cam.eye = view.eye;
            cam.tan_half_fov_y = std::tan(0.5f * view.fovy);
            cam.tan_half_fov_x = cam.tan_half_fov_y * aspect;
        }

        cam.center_depth = view.depth_ref;
        engine::RenderGraph g(backend_);
        frame::FrameScene fs;
        fs.mesh = &mesh;
        fs.scalar = scalar.handle();
        fs.scalar_bytes = scalar.size();
        frame::FrameView fv;
        fv.extent = extent;
        fv.camera = cam;
        frame::ResolvedStyle style;
        style.params = params;
        style.contour_extrusion = view.extrusion;
        style.min_extrusion_px = view.min_extrusion_px;
        const frame::FrameOutputs fo = frame::add_illustrative_frame(g, kernels_, fs, fv, style);
        const auto out = fo.colour;
        const auto co = fo.contour;
        const auto md = fo.mask_depth;

        const std::size_t n = std::size_t(view.width) * view.height;
        engine::Buffer rb_rgba(ctx_, n * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               engine::MemoryUsage::Readback);
        engine::Buffer rb_mask(ctx_, n, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               engine::MemoryUsage::Readback);
        engine::Buffer rb_depth(ctx_, n * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                engine::MemoryUsage::Readback);
        engine::Buffer rb_u(ctx_, n * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                            engine::MemoryUsage::Readback);
        auto import = [&](const char* name, engine::Buffer& b) {
            engine::ImportedBuffer ib;
            ib.buffer = b.handle();
            ib.size = b.size();
            ib.final = {VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_HOST_BIT,
                        VK_ACCESS_2_HOST_READ_BIT};
            return g.import_buffer(name, ib);
        };
        auto b_rgba = import("rb.rgba", rb_rgba);
        auto b_mask = import("rb.mask", rb_mask);
        auto b_depth = import("rb.depth", rb_depth);
        auto b_u = import("rb.u", rb_u);
        g.add_pass(
            "readback", engine::PassKind::Transfer,
            [&](engine::PassBuilder& b) {
                b.read(out, engine::Access::TransferSrc);
                b.read(co.mask, engine::Access::TransferSrc);
                b.read(md.depth, engine::Access::TransferSrc);
                b.read(md.attribute, engine::Access::TransferSrc);
                b_rgba = b.write(b_rgba, engine::Access::TransferDst);
                b_mask = b.write(b_mask, engine::Access::TransferDst);
                b_depth = b.write(b_depth, engine::Access::TransferDst);
                b_u = b.write(b_u, engine::Access::TransferDst);
            },
            [=, mask = co.mask, depth = md.depth, u = md.attribute](engine::PassContext& c) {
                const auto copy = [&](engine::ImageHandle i, engine::BufferHandle b) {
                    engine::cmd_copy_image_to_buffer(c.command_buffer(), c.image(i),
                                                     VK_IMAGE_ASPECT_COLOR_BIT, extent,
                                                     c.buffer(b));
                };
                copy(out, b_rgba);
                copy(mask, b_mask);
                copy(depth, b_depth);
                copy(u, b_u);
            });
        g.compile(extent);
        const auto t0 = std::chrono::steady_clock::now();
        ctx_.submit_once([&](VkCommandBuffer cmd) { g.execute(cmd); });
        last_submit_ms_ =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();

        CompositeResult r;
        r.width = view.width;
        r.height = view.height;
        r.rgba.resize(n * 4);
        r.mask.resize(n);
        r.depth.resize(n);
        r.u.resize(n);
        std::memcpy(r.rgba.data(), rb_rgba.mapped(), n * 4);
        std::memcpy(r.mask.data(), rb_mask.mapped(), n);
        std::memcpy(r.depth.data(), rb_depth.mapped(), n * 4);
        std::memcpy(r.u.data(), rb_u.mapped(), n * 4);
        // RAMUS_COMPOSITE_DUMP=DIR writes each frame as DIR/composite_<n>.png (debugging aid).
        if (const char* dir = std::getenv("RAMUS_COMPOSITE_DUMP")) {
            engine::write_png(std::string(dir) + "/composite_" + std::to_string(frames_++) + ".png",
                              extent.width, extent.height, 4, r.rgba);
        }
        return r;
    }

private:
    int frames_ = 0;
    double last_submit_ms_ = 0.0;
    std::shared_ptr<engine::ValidationLog> log_ = std::make_shared<engine::ValidationLog>();
    engine::Context ctx_;
    engine::VulkanGraphBackend backend_;
    frame::FrameKernels kernels_;
};

} // namespace ramus::test
