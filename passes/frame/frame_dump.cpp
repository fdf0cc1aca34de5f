#include "passes/frame/frame_dump.h"

#include "engine/core/error.h"
#include "engine/core/png_io.h"
#include "engine/image/pfm.h"
#include "engine/vulkan/transfer.h"

#include "passes/frame/style_settings.h"
#include "passes/frame/surface_sample.h"

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>

namespace ramus::frame {

FrameDump add_frame_dump(engine::Context& context, engine::RenderGraph& graph,
                         const FrameOutputs& frame, const FrameScene& scene, const FrameView& view,
                         const ResolvedStyle& style) {
    const VkExtent2D extent = view.extent;
    const VkDeviceSize n = VkDeviceSize(extent.width) * extent.height;
    const std::array<std::pair<engine::ImageHandle, VkDeviceSize>, 6> sources = {
        std::pair{frame.contour.mask, n},
        std::pair{frame.mask_depth.depth, 4 * n},
        std::pair{frame.contour.v_depth, 4 * n},
        std::pair{frame.jfa.seeds, 4 * n},
        std::pair{frame.v.v, 4 * n},
        std::pair{frame.mask_depth.attribute, 4 * n}};
    FrameDump dump;
    dump.extent = extent;
    dump.camera = view.camera;
    dump.mesh_bounds = scene.mesh->bounds();
    dump.mesh_vertices = scene.mesh->vertex_count();
    dump.mesh_triangles = scene.mesh->index_count() / 3;
    dump.vessel_radius = scene.vessel_radius;
    dump.style = style.params;
    dump.style.v_from_image = view.coherent != nullptr;
    std::vector<engine::BufferHandle> handles;
    for (std::size_t i = 0; i < sources.size(); ++i) {
        dump.buffers.emplace_back(context, sources[i].second, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                  engine::MemoryUsage::Readback);
        engine::ImportedBuffer ib{};
        ib.buffer = dump.buffers.back().handle();
        ib.size = dump.buffers.back().size();
        ib.final.stages = VK_PIPELINE_STAGE_2_HOST_BIT;
        ib.final.access = VK_ACCESS_2_HOST_READ_BIT;
        handles.push_back(graph.import_buffer("dump." + std::to_string(i), ib));
    }
    graph.add_pass(
        "dump", engine::PassKind::Transfer,
        [&](engine::PassBuilder& b) {
            for (std::size_t i = 0; i < sources.size(); ++i) {
                b.read(sources[i].first, engine::Access::TransferSrc);
                handles[i] = b.write(handles[i], engine::Access::TransferDst);
            }
        },
        [sources, handles](engine::PassContext& ctx) {
            for (std::size_t i = 0; i < sources.size(); ++i) {
                engine::cmd_copy_image_to_buffer(
                    ctx.command_buffer(), ctx.image(sources[i].first), VK_IMAGE_ASPECT_COLOR_BIT,
                    ctx.image_extent(sources[i].first), ctx.buffer(handles[i]));
            }
        });
    return dump;
}

void write_frame_dump(const FrameDump& dump, const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) {
        throw engine::Error("cannot create directory " + dir.string() + ": " + ec.message());
    }
    const std::uint32_t width = dump.extent.width, height = dump.extent.height;
    const int w = int(width), h = int(height);
    const std::size_t n = std::size_t(width) * height;
    std::vector<std::uint8_t> mask(n);
    std::memcpy(mask.data(), dump.buffers[kDumpMask].mapped(), n);
    // mask.png: 0 background, 128 surface, 255 contour.
    for (std::uint8_t& m : mask) {
        m = m >= 192 ? 255 : (m >= 64 ? 128 : 0);
    }
    engine::write_png(dir / "mask.png", width, height, 1, mask);
    std::vector<float> f(n);
    std::memcpy(f.data(), dump.buffers[kDumpDepth].mapped(), 4 * n);
    engine::image::write_pfm(dir / "depth.pfm", w, h, f);
    // position.pfm: the pixel centre's ray at the surface's linear depth, in world space.
    const engine::CameraMatrices& cam = dump.camera;
    const std::vector<glm::vec3> positions = surface_sample(dump).position;
    static_assert(sizeof(glm::vec3) == 3 * sizeof(float));
    std::vector<float> position(3 * n);
    std::memcpy(position.data(), positions.data(), 4 * 3 * n);
    engine::image::write_pfm(dir / "position.pfm", w, h, position, 3);
    std::memcpy(f.data(), dump.buffers[kDumpContourDepth].mapped(), 4 * n);
    engine::image::write_pfm(dir / "contour_depth.pfm", w, h, f);
    std::vector<std::uint32_t> seeds(n);
    std::memcpy(seeds.data(), dump.buffers[kDumpSeeds].mapped(), 4 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t s = seeds[i];
        const float dx = float(s & 0xffffu) - float(i % width);
        const float dy = float(s >> 16) - float(i / width);
        f[i] = s == 0xffffffffu ? std::numeric_limits<float>::infinity()
                                : std::sqrt(dx * dx + dy * dy);
    }
    engine::image::write_pfm(dir / "seed.pfm", w, h, f);
    std::memcpy(f.data(), dump.buffers[kDumpV].mapped(), 4 * n);
    engine::image::write_pfm(dir / "v.pfm", w, h, f);
    std::memcpy(f.data(), dump.buffers[kDumpU].mapped(), 4 * n);
    engine::image::write_pfm(dir / "u.pfm", w, h, f);

    using nlohmann::json;
    const auto matrix = [](const glm::mat4& m) {
        json rows = json::array(); // row-major: rows[r][c] = m[c][r] (glm is column-major)
        for (int r = 0; r < 4; ++r) {
            rows.push_back(json::array({m[0][r], m[1][r], m[2][r], m[3][r]}));
        }
        return rows;
    };
    const auto vec3 = [](const glm::vec3& v) {
        return json::array({v.x, v.y, v.z});
    };
    const passes::CompositeParams& st = dump.style;
    json j;
    j["format"] = "ramus render dump 1";
    j["size"] = {width, height};
    j["pixel_order"] = "row-major, top row first in PNG; PFM rows bottom first (the format)";
    j["files"] = {
        {"mask.png",
         {{"holds", "pixel class"}, {"values", "0 background, 128 surface, 255 contour"}}},
        {"depth.pfm",
         {{"holds", "linear view depth of the surface"}, {"units", "world"}, {"background", 0}}},
        {"contour_depth.pfm",
         {{"holds", "linear view depth of the contour geometry on contour "
                    "pixels (the seeds' depths the JFA filter compares), the "
                    "surface depth elsewhere"},
          {"units", "world"},
          {"background", 0}}},
        {"seed.pfm",
         {{"holds", "distance to the chosen JFA seed"}, {"units", "pixels"}, {"none", "+inf"}}},
        {"v.pfm",
         {{"holds", "V the frame was drawn with: distance to the nearest contour, scaled at the "
                    "contour's depth (v_mode frame), or carried from the previous frames "
                    "(coherent)"},
          {"units", "world"},
          {"contour", 0},
          {"none", "+inf"}}},
        {"u.pfm", {{"holds", "U, interpolated"}, {"units", "world"}, {"background", 0}}},
        {"position.pfm",
         {{"holds", "world-space surface position (x, y, z)"},
          {"units", "world"},
          {"channels", 3},
          {"background", "NaN"}}}};
    j["camera"] = {{"view", matrix(cam.view)},
                   {"projection", matrix(cam.projection)},
                   {"eye", vec3(cam.eye)},
                   {"target", vec3(cam.target)},
                   {"near", cam.near_plane},
                   {"far", cam.far_plane},
                   {"tan_half_fov", {cam.tan_half_fov_x, cam.tan_half_fov_y}},
                   {"viewport", {0, 0, width, height}},
                   {"ndc", "Vulkan: x right, y down, depth 0..1"}};
    j["mesh"] = {{"vertices", dump.mesh_vertices},
                 {"triangles", dump.mesh_triangles},
                 {"bounds", {vec3(dump.mesh_bounds.min), vec3(dump.mesh_bounds.max)}},
                 {"vessel_radius", dump.vessel_radius}};
    j["style"] = {{"styles", style_list_name(st.styles)},
                  {"v_mode", st.v_from_image ? "coherent" : "frame"},
                  {"u_max", st.u_max},
                  {"v_max", st.v_max},
                  {"u_spacing", st.u_spacing},
                  {"v_spacing", st.v_spacing},
                  {"hatching_frequency", st.hatching.frequency},
                  {"hatching_length", st.hatching.length},
                  {"glow_radius_px", st.glow_radius},
                  {"contour_width", st.contour.width}};
    std::ofstream out(dir / "dump.json");
    out << j.dump(2) << "\n";
    if (!out.flush()) {
        throw engine::Error("cannot write " + (dir / "dump.json").string());
    }
}

} // namespace ramus::frame
