#include "tools/app/frame_renderer.h"

#include "engine/core/error.h"
#include "engine/core/png_io.h"
#include "engine/image/pfm.h"
#include "engine/vulkan/context.h"
#include "engine/vulkan/descriptors.h"
#include "engine/vulkan/pipeline.h"
#include "engine/vulkan/transfer.h"
#include "geometry/error.h"
#include "geometry/features/root_detection.h"
#include "geometry/mesh/topology.h"
#include "geometry/param/u_coordinate.h"
#include "tools/app/assets/brick_texture.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace ramus::app {

namespace {

// The host-visible buffer the final colour image is copied into (re-created on a size change).
void ensure_readback_buffer(engine::Context& context, engine::Buffer& buffer, VkDeviceSize bytes) {
    if (!buffer || buffer.size() != bytes) {
        buffer = engine::Buffer();
        buffer = engine::Buffer(context, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                engine::MemoryUsage::Readback);
    }
}

// Copies `colour` into the imported host buffer; the graph makes the copy visible to the host.
void add_readback_pass(engine::RenderGraph& graph, engine::ImageHandle colour,
                       const engine::Buffer& buffer) {
    engine::ImportedBuffer host{};
    host.buffer = buffer.handle();
    host.size = buffer.size();
    host.final.stages = VK_PIPELINE_STAGE_2_HOST_BIT;
    host.final.access = VK_ACCESS_2_HOST_READ_BIT;
    engine::BufferHandle readback = graph.import_buffer("readback", host);
    graph.add_pass(
        "readback", engine::PassKind::Transfer,
        [&](engine::PassBuilder& b) {
            b.read(colour, engine::Access::TransferSrc);
            readback = b.write(readback, engine::Access::TransferDst);
        },
        [colour, readback](engine::PassContext& ctx) {
            engine::cmd_copy_image_to_buffer(ctx.command_buffer(), ctx.image(colour),
                                             VK_IMAGE_ASPECT_COLOR_BIT, ctx.image_extent(colour),
                                             ctx.buffer(readback));
        });
}

double det3(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    return a.dot(b.cross(c));
}

// Reads whole storage buffers back through a compute copy (the GPU mesh's buffers have no
// TRANSFER_SRC usage).
std::vector<std::uint32_t> read_storage_words(engine::Context& context, VkBuffer src,
                                              std::uint32_t words) {
    const engine::UniqueDescriptorSetLayout layout =
        engine::DescriptorLayoutBuilder()
            .binding(0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT)
            .binding(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT)
            .build(context);
    const engine::Pipeline pipeline = engine::ComputePipelineBuilder()
                                          .shader("buffer_copy.comp")
                                          .set_layout(layout.get())
                                          .push_constants(sizeof(std::uint32_t))
                                          .build(context);
    engine::DescriptorPool pool(context, 1, {{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 2}});
    const VkDescriptorSet set = pool.allocate(layout.get());
    engine::Buffer dst(context, VkDeviceSize{words} * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                       engine::MemoryUsage::Readback);
    engine::DescriptorWriter()
        .storage_buffer(0, src, 0, VkDeviceSize{words} * 4)
        .storage_buffer(1, dst.handle())
        .update(context, set);
    context.submit_once([&](VkCommandBuffer cmd) {
        pipeline.bind(cmd);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline.layout(), 0, 1, &set,
                                0, nullptr);
        vkCmdPushConstants(cmd, pipeline.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof(words),
                           &words);
        vkCmdDispatch(cmd, std::min<std::uint32_t>((words + 63) / 64, 4096), 1, 1);
        VkMemoryBarrier2 barrier{};
        barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
        barrier.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
        barrier.srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
        barrier.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        barrier.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo dep{};
        dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
        dep.memoryBarrierCount = 1;
        dep.pMemoryBarriers = &barrier;
        vkCmdPipelineBarrier2(cmd, &dep);
    });
    std::vector<std::uint32_t> out(words);
    std::memcpy(out.data(), dst.mapped(), std::size_t{words} * 4);
    return out;
}

} // namespace

MeshScale measure_mesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    MeshScale m;
    if (V.rows() == 0 || F.rows() == 0) {
        return m;
    }
    const Eigen::Vector3d o = V.colwise().mean().transpose();
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const Eigen::Vector3d a = V.row(F(f, 0)).transpose() - o;
        const Eigen::Vector3d b = V.row(F(f, 1)).transpose() - o;
        const Eigen::Vector3d c = V.row(F(f, 2)).transpose() - o;
        m.area += 0.5 * (b - a).cross(c - a).norm();
        m.open_volume += det3(a, b, c) / 6.0;
    }
    m.volume = m.open_volume;
    const geometry::Topology topology(F, V.rows());
    for (const std::vector<int>& loop : topology.boundary_loops()) {
        if (loop.size() < 3) {
            continue;
        }
        ++m.boundary_loops;
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int v : loop) {
            c += V.row(v).transpose();
        }
        c = c / double(loop.size()) - o;
        // The loop follows its faces' half-edges a -> b; the cap triangle (b, a, c) continues the
        // orientation across the boundary.
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const Eigen::Vector3d a = V.row(loop[i]).transpose() - o;
            const Eigen::Vector3d b = V.row(loop[(i + 1) % loop.size()]).transpose() - o;
            m.volume += det3(b, a, c) / 6.0;
        }
    }
    const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
    m.radius = m.area > 0.0 && m.volume != 0.0 ? 2.0 * std::abs(m.volume) / m.area : 0.0;
    if (!(m.radius > 0.0) || !std::isfinite(m.radius)) {
        m.radius = diagonal > 0.0 ? 0.05 * diagonal : 1.0;
    }
    return m;
}

Eigen::MatrixX3d area_weighted_normals(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(V.rows(), 3);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const Eigen::Vector3d a = V.row(F(f, 0));
        const Eigen::Vector3d b = V.row(F(f, 1));
        const Eigen::Vector3d c = V.row(F(f, 2));
        // |(b-a)x(c-a)| is twice the area: the unnormalized face normal is area-weighted.
        const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();
        for (int k = 0; k < 3; ++k) {
            N.row(F(f, k)) += n;
        }
    }
    for (Eigen::Index v = 0; v < N.rows(); ++v) {
        const double len = N.row(v).norm();
        if (len > 0.0) {
            N.row(v) /= len;
        }
    }
    return N;
}

std::vector<engine::MeshVertex> mesh_vertices(const geometry::Mesh& mesh,
                                              const std::string& attribute_field) {
    const Eigen::Index n = mesh.V.rows();
    const Eigen::VectorXd* attribute = nullptr;
    if (!attribute_field.empty()) {
        const auto it = mesh.vertex_fields.find(attribute_field);
        if (it == mesh.vertex_fields.end()) {
            throw std::invalid_argument("mesh has no vertex field '" + attribute_field + "'");
        }
        attribute = &it->second;
    } else if (const auto it = mesh.vertex_fields.find("u"); it != mesh.vertex_fields.end()) {
        attribute = &it->second;
    }
    if (attribute && attribute->size() != n) {
        throw std::invalid_argument("vertex field length does not match the vertex count");
    }
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            if (mesh.F(f, k) < 0 || mesh.F(f, k) >= n) {
                throw std::invalid_argument("mesh face index out of range");
            }
        }
    }
    Eigen::MatrixX3d N = area_weighted_normals(mesh.V, mesh.F);
    if (measure_mesh(mesh.V, mesh.F).inward()) {
        N = -N;
    }
    std::vector<engine::MeshVertex> out(static_cast<std::size_t>(n));
    for (Eigen::Index v = 0; v < n; ++v) {
        engine::MeshVertex& mv = out[static_cast<std::size_t>(v)];
        for (int k = 0; k < 3; ++k) {
            mv.position[k] = static_cast<float>(mesh.V(v, k));
            mv.normal[k] = static_cast<float>(N(v, k));
        }
        mv.attribute = attribute ? static_cast<float>((*attribute)(v)) : 0.0f;
    }
    return out;
}

std::vector<std::uint32_t> mesh_indices(const geometry::Mesh& mesh) {
    std::vector<std::uint32_t> out;
    out.reserve(static_cast<std::size_t>(mesh.F.rows()) * 3);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            if (mesh.F(f, k) < 0) {
                throw std::invalid_argument("mesh has a negative face index");
            }
            out.push_back(static_cast<std::uint32_t>(mesh.F(f, k)));
        }
    }
    return out;
}

engine::GpuMesh upload_mesh(engine::Context& context, const geometry::Mesh& mesh,
                            const std::string& attribute_field) {
    const std::vector<engine::MeshVertex> vertices = mesh_vertices(mesh, attribute_field);
    const std::vector<std::uint32_t> indices = mesh_indices(mesh);
    return engine::GpuMesh(context, vertices, indices);
}

FrameOptions demo_frame_options(std::uint32_t width, std::uint32_t height) {
    FrameOptions options;
    options.width = width;
    options.height = height;
    options.camera.up = engine::UpAxis::Z; // the generated trees grow along +Z
    return options;
}

DemoScene make_demo_scene(const geometry::TubeTree& tree) {
    DemoScene scene;
    scene.mesh = tree.mesh;
    try {
        const geometry::RootDetection rd = geometry::detect_root(scene.mesh);
        if (rd.root >= 0) {
            scene.root = rd.endpoints[static_cast<std::size_t>(rd.root)].vertex;
        }
    } catch (const geometry::Error&) {
        scene.root = -1; // fall back to the generator's root end below
    }
    if (scene.root < 0) {
        Eigen::Index nearest = 0;
        (scene.mesh.V.rowwise() - tree.root.position.transpose())
            .rowwise()
            .squaredNorm()
            .minCoeff(&nearest);
        scene.root = static_cast<int>(nearest);
    }
    scene.mesh.vertex_fields["u"] = geometry::compute_u(scene.mesh, scene.root).U;
    scene.scalar.resize(static_cast<std::size_t>(tree.local_radius.size()));
    for (std::size_t i = 0; i < scene.scalar.size(); ++i) {
        scene.scalar[i] = static_cast<float>(tree.local_radius(static_cast<Eigen::Index>(i)));
    }
    scene.scale = measure_mesh(scene.mesh.V, scene.mesh.F);
    return scene;
}

FrameRenderer::FrameRenderer(engine::Context& context)
    : context_(context), backend_(context), mask_depth_(context), shade_(context),
      contour_(context), jfa_(context), v_resolve_(context), composite_(context),
      timestamps_(context, 64), graph_(std::make_unique<engine::RenderGraph>(backend_)) {}

FrameRenderer::~FrameRenderer() {
    // The graph's physical resources go back to the backend before the backend itself.
    graph_.reset();
}

RenderedFrame FrameRenderer::render(const engine::GpuMesh& mesh, const FrameOptions& options) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    if (options.width == 0 || options.height == 0) {
        throw engine::Error("frame size must be non-zero");
    }
    const VkDeviceSize bytes = VkDeviceSize{options.width} * options.height * 4;
    ensure_readback_buffer(context_, readback_, bytes);
    const float aspect = float(options.width) / float(options.height);
    const engine::CameraMatrices camera =
        engine::orbit_camera(options.camera, mesh.bounds(), aspect);

    engine::RenderGraph& graph = *graph_;
    graph.reset();
    const passes::MaskDepthInputs inputs = passes::import_mesh(graph, mesh);
    const passes::MaskDepthOutputs targets =
        passes::add_mask_depth_pass(graph, mask_depth_, {camera}, inputs);
    passes::ShadeParams shade = options.shade;
    shade.tan_half_fov_x = camera.tan_half_fov_x;
    shade.tan_half_fov_y = camera.tan_half_fov_y;
    shade.attribute_min = mesh.attribute_min();
    shade.attribute_max = mesh.attribute_max();
    const engine::ImageHandle shaded = passes::add_shade_pass(
        graph, shade_, shade, {targets.normal, targets.depth, targets.attribute});

    add_readback_pass(graph, shaded, readback_);
    return execute_frame(options, start);
}

RenderedFrame FrameRenderer::execute_frame(const FrameOptions& options,
                                           std::chrono::steady_clock::time_point start) {
    engine::RenderGraph& graph = *graph_;
    graph.compile({options.width, options.height});
    timestamps_.reset();
    context_.submit_once([&](VkCommandBuffer cmd) { graph.execute(cmd, &timestamps_); });

    RenderedFrame frame;
    frame.width = options.width;
    frame.height = options.height;
    const std::size_t bytes = std::size_t{options.width} * options.height * 4;
    frame.rgba.resize(bytes);
    std::memcpy(frame.rgba.data(), readback_.mapped(), bytes);
    frame.gpu_timings = timestamps_.results();
    frame.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return frame;
}

std::vector<float> resolve_vertex_scalar(const geometry::Mesh& mesh, const std::string& spec) {
    const auto n = static_cast<std::size_t>(mesh.V.rows());
    const auto from_field = [&](const Eigen::VectorXd& f) {
        if (static_cast<std::size_t>(f.size()) != n) {
            throw std::invalid_argument("scalar field length does not match the vertex count");
        }
        std::vector<float> out(n);
        for (std::size_t i = 0; i < n; ++i) {
            out[i] = static_cast<float>(f(static_cast<Eigen::Index>(i)));
        }
        return out;
    };
    if (spec.empty()) {
        // "feature" (param's 0/1/2/3 point classes) is categorical, not a scalar field.
        for (const auto& [name, field] : mesh.vertex_fields) {
            if (name != "u" && name != "feature") {
                return from_field(field);
            }
        }
        if (const auto it = mesh.vertex_fields.find("u"); it != mesh.vertex_fields.end()) {
            return from_field(it->second);
        }
        return std::vector<float>(n, 0.0f);
    }
    if (const auto it = mesh.vertex_fields.find(spec); it != mesh.vertex_fields.end()) {
        return from_field(it->second);
    }
    std::ifstream in(spec);
    if (!in) {
        throw std::invalid_argument("--scalar: '" + spec +
                                    "' is neither a vertex field of the mesh nor a readable file");
    }
    std::vector<float> out;
    double x = 0.0;
    while (out.size() <= n && in >> x) {
        if (!std::isfinite(x)) {
            throw std::invalid_argument("--scalar: " + spec + " holds a non-finite value");
        }
        out.push_back(static_cast<float>(x));
    }
    if (!in.eof() && out.size() <= n) {
        throw std::invalid_argument("--scalar: " + spec + " holds a value that is not a number");
    }
    if (out.size() != n) {
        throw std::invalid_argument("--scalar: " + spec + " must hold one value per vertex (" +
                                    std::to_string(n) + ")");
    }
    return out;
}

RenderedFrame FrameRenderer::render_styled(const engine::GpuMesh& mesh,
                                           std::span<const float> scalar,
                                           const FrameOptions& options, const StyleOptions& style,
                                           const std::filesystem::path& dump) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    if (options.width == 0 || options.height == 0) {
        throw engine::Error("frame size must be non-zero");
    }
    if (scalar.size() != mesh.vertex_count()) {
        throw engine::Error("the scalar needs one value per vertex");
    }
    if (!texture_loaded_ || texture_path_ != style.texture) {
        const engine::Rgba8Image tex =
            style.texture.empty() ? make_brick_texture() : engine::read_png_rgba(style.texture);
        composite_.set_texture(tex.width, tex.height, tex.pixels);
        texture_path_ = style.texture;
        texture_loaded_ = true;
    }
    const VkDeviceSize bytes = VkDeviceSize{options.width} * options.height * 4;
    ensure_readback_buffer(context_, readback_, bytes);
    const VkExtent2D extent{options.width, options.height};
    const float aspect = float(options.width) / float(options.height);
    const engine::CameraMatrices camera =
        engine::orbit_camera(options.camera, mesh.bounds(), aspect);
    const float radius = mesh.bounds().radius();
    const float pixel_world =
        2.0f * camera.tan_half_fov_y * camera.center_depth / float(options.height);

    // Auto keys from the frame: world lengths from r̄, glow radius from r̄ at the reference depth.
    const double vessel_radius =
        options.vessel_radius > 0.0 ? options.vessel_radius : measure(mesh).radius;
    StyleOptions scaled = style;
    apply_length_defaults(scaled, vessel_radius);
    passes::CompositeParams params = scaled.params;
    if (!style.is_set("glow-radius")) {
        params.glow_radius = default_glow_radius_px(vessel_radius, pixel_world, options.height);
    }
    const auto [smin, smax] = std::minmax_element(scalar.begin(), scalar.end());
    if (!style.is_set("u-max")) {
        params.u_max = std::max(mesh.attribute_max(), 1e-6f);
    }
    if (!style.is_set("contour-near")) {
        params.contour.near_depth = std::max(camera.center_depth - 0.6f * radius, 1e-3f);
    }
    if (!style.is_set("contour-far")) {
        params.contour.far_depth = camera.center_depth + 0.6f * radius;
    }
    if (!style.is_set("scalar-min")) {
        params.scalar_min = *smin;
    }
    if (!style.is_set("scalar-max")) {
        params.scalar_max = *smax;
    }
    const float extrusion =
        style.contour_extrusion > 0.0f ? style.contour_extrusion : 1.2f * pixel_world;

    engine::Buffer scalar_buffer = passes::upload_vertex_scalar(context_, scalar);
    engine::RenderGraph& graph = *graph_;
    graph.reset();
    const passes::MaskDepthInputs mi = passes::import_mesh(graph, mesh);
    const passes::MaskDepthOutputs md =
        passes::add_mask_depth_pass(graph, mask_depth_, {camera}, mi);
    passes::ContourParams cp;
    cp.extent = extent;
    cp.view = camera.view;
    cp.projection = camera.projection;
    cp.eye = camera.eye;
    cp.extrusion = extrusion;
    // Auto: 1.2 px at every depth, not only at the camera distance (farther parts would get
    // sub-pixel quads that cover no pixel centre and lose their contour).
    const passes::PixelScale contour_scale =
        passes::perspective_pixel_scale(2.0f * std::atan(camera.tan_half_fov_y), options.height);
    cp.min_extrusion_px = style.contour_extrusion > 0.0f ? 0.0f : 1.2f;
    cp.pixel_scale = contour_scale.scale;
    cp.pixel_offset = contour_scale.offset;
    cp.triangle_count = mesh.index_count() / 3;
    const passes::ContourOutputs co = passes::add_contour_pass(
        graph, contour_, cp, {mi.vertices, mi.indices, md.depth, md.depth_buffer});
    passes::JfaParams jp;
    jp.extent = extent;
    jp.depth_ref = camera.center_depth;
    const passes::JfaOutputs jo = passes::add_jfa_pass(graph, jfa_, jp, {co.mask, co.v_depth});
    const passes::PixelScale scale =
        passes::perspective_pixel_scale(2.0f * std::atan(camera.tan_half_fov_y), options.height);
    const passes::VResolveOutputs vo = passes::add_v_resolve_pass(
        graph, v_resolve_, {extent, scale, jo.key_depth_ref, jo.key_exponent}, {jo.seeds, jo.keys});
    engine::ImportedBuffer sb{};
    sb.buffer = scalar_buffer.handle();
    sb.size = scalar_buffer.size();
    const engine::BufferHandle scalar_handle = graph.import_buffer("scalar", sb);
    const passes::CompositeAttributesOutputs attrs = passes::add_composite_attributes_pass(
        graph, composite_, {camera.view, camera.projection, mesh.index_count()},
        {mi.vertices, mi.indices, scalar_handle, co.quads, co.args});
    params.tan_half_fov_x = camera.tan_half_fov_x;
    params.tan_half_fov_y = camera.tan_half_fov_y;
    params.pixel_scale = scale.scale;
    params.pixel_offset = scale.offset;
    params.key_depth_ref = jo.key_depth_ref;
    params.key_exponent = jo.key_exponent;
    const engine::ImageHandle image =
        passes::add_composite_pass(graph, composite_, params,
                                   {md.normal, md.depth, md.attribute, co.v_depth, vo.v, jo.seeds,
                                    jo.keys, attrs.scalar, attrs.contour_uv});

    add_readback_pass(graph, image, readback_);
    // --dump: mask (R8), depth, seeds, V, U read back beside the colour image.
    const std::size_t n = std::size_t(options.width) * options.height;
    std::vector<engine::Buffer> dumps;
    if (!dump.empty()) {
        const std::array<std::pair<engine::ImageHandle, VkDeviceSize>, 5> sources = {
            std::pair{co.mask, VkDeviceSize(n)}, std::pair{md.depth, VkDeviceSize(4 * n)},
            std::pair{jo.seeds, VkDeviceSize(4 * n)}, std::pair{vo.v, VkDeviceSize(4 * n)},
            std::pair{md.attribute, VkDeviceSize(4 * n)}};
        std::vector<engine::BufferHandle> handles;
        for (std::size_t i = 0; i < sources.size(); ++i) {
            dumps.emplace_back(context_, sources[i].second, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               engine::MemoryUsage::Readback);
            engine::ImportedBuffer ib{};
            ib.buffer = dumps.back().handle();
            ib.size = dumps.back().size();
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
                        ctx.command_buffer(), ctx.image(sources[i].first),
                        VK_IMAGE_ASPECT_COLOR_BIT, ctx.image_extent(sources[i].first),
                        ctx.buffer(handles[i]));
                }
            });
    }
    RenderedFrame frame = execute_frame(options, start);
    if (!dump.empty()) {
        std::error_code ec;
        std::filesystem::create_directories(dump, ec);
        if (ec) {
            throw engine::Error("cannot create directory " + dump.string() + ": " + ec.message());
        }
        const int w = int(options.width), h = int(options.height);
        std::vector<std::uint8_t> mask(n);
        std::memcpy(mask.data(), dumps[0].mapped(), n);
        // mask.png: 0 background, 128 surface, 255 contour.
        for (std::uint8_t& m : mask) {
            m = m >= 192 ? 255 : (m >= 64 ? 128 : 0);
        }
        engine::write_png(dump / "mask.png", options.width, options.height, 1, mask);
        std::vector<float> f(n);
        std::memcpy(f.data(), dumps[1].mapped(), 4 * n);
        engine::image::write_pfm(dump / "depth.pfm", w, h, f,
                                 "ramus depth: linear view depth, background = 0");
        std::vector<std::uint32_t> seeds(n);
        std::memcpy(seeds.data(), dumps[2].mapped(), 4 * n);
        for (std::size_t i = 0; i < n; ++i) {
            const std::uint32_t s = seeds[i];
            const float dx = float(s & 0xffffu) - float(i % options.width);
            const float dy = float(s >> 16) - float(i / options.width);
            f[i] = s == 0xffffffffu ? std::numeric_limits<float>::infinity()
                                    : std::sqrt(dx * dx + dy * dy);
        }
        engine::image::write_pfm(dump / "seed.pfm", w, h, f,
                                 "ramus seed: pixel distance to the chosen JFA seed, +inf none");
        std::memcpy(f.data(), dumps[3].mapped(), 4 * n);
        engine::image::write_pfm(dump / "v.pfm", w, h, f,
                                 "ramus v: V (world units), 0 on contour pixels, +inf no seed");
        std::memcpy(f.data(), dumps[4].mapped(), 4 * n);
        engine::image::write_pfm(dump / "u.pfm", w, h, f, "ramus u: U, background = 0");
    }
    return frame;
}

MeshScale FrameRenderer::measure(const engine::GpuMesh& mesh) {
    const engine::Bounds& b = mesh.bounds();
    MeasuredMesh key;
    key.vertices = mesh.vertex_buffer().handle();
    key.indices = mesh.index_buffer().handle();
    key.vertex_count = mesh.vertex_count();
    key.index_count = mesh.index_count();
    key.min = b.min;
    key.max = b.max;
    if (key.vertices == measured_.vertices && key.indices == measured_.indices &&
        key.vertex_count == measured_.vertex_count && key.index_count == measured_.index_count &&
        key.min == measured_.min && key.max == measured_.max) {
        return measured_.scale;
    }
    constexpr std::uint32_t kFloats = sizeof(engine::MeshVertex) / 4;
    const std::vector<std::uint32_t> vw =
        read_storage_words(context_, key.vertices, key.vertex_count * kFloats);
    const std::vector<std::uint32_t> iw =
        read_storage_words(context_, key.indices, key.index_count);
    Eigen::MatrixX3d V(key.vertex_count, 3);
    for (std::uint32_t v = 0; v < key.vertex_count; ++v) {
        for (int k = 0; k < 3; ++k) {
            float x = 0.0f;
            std::memcpy(&x, &vw[std::size_t(v) * kFloats + k], 4);
            V(v, k) = x;
        }
    }
    Eigen::MatrixX3i F(key.index_count / 3, 3);
    for (std::uint32_t f = 0; f < key.index_count / 3; ++f) {
        for (int k = 0; k < 3; ++k) {
            F(f, k) = int(iw[3 * std::size_t(f) + k]);
        }
    }
    key.scale = measure_mesh(V, F);
    measured_ = key;
    return key.scale;
}

std::string FrameRenderer::graphviz() const {
    return graph_->to_graphviz();
}

void print_repeat_timings(const std::vector<RenderedFrame>& frames) {
    if (frames.empty()) {
        return;
    }
    const auto report = [&](const char* what, std::vector<double> values) {
        std::sort(values.begin(), values.end());
        std::fprintf(stderr, "ramus: %-18s median %9.2f ms  min %9.2f ms  (n=%zu)\n", what,
                     values[values.size() / 2], values.front(), values.size());
    };
    std::vector<double> wall;
    for (const RenderedFrame& f : frames) {
        wall.push_back(f.wall_ms);
    }
    report("frame wall", wall);
    for (std::size_t p = 0; p < frames.front().gpu_timings.size(); ++p) {
        std::vector<double> gpu;
        for (const RenderedFrame& f : frames) {
            if (p < f.gpu_timings.size()) {
                gpu.push_back(f.gpu_timings[p].gpu_ms);
            }
        }
        report(("gpu " + frames.front().gpu_timings[p].name).c_str(), gpu);
    }
    std::vector<double> total;
    for (const RenderedFrame& f : frames) {
        double t = 0.0;
        for (const engine::ScopeTiming& s : f.gpu_timings) {
            t += s.gpu_ms;
        }
        total.push_back(t);
    }
    report("gpu total", total);
}

void write_frame_png(const std::filesystem::path& path, const RenderedFrame& frame) {
    if (path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
        if (ec) {
            throw engine::Error("cannot create directory " + path.parent_path().string() + ": " +
                                ec.message());
        }
    }
    engine::write_png(path, frame.width, frame.height, 4, frame.rgba);
}

} // namespace ramus::app
