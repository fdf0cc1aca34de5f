#include "tools/app/viewer/viewer_app.h"

#if defined(RAMUS_HAVE_VIEWER)

#include "engine/core/error.h"
#include "engine/core/png_io.h"
#include "engine/vulkan/context.h"
#include "geometry/io/read_mesh.h"
#include "geometry/shapes/tube_tree.h"
#include "passes/frame/feature_markers.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "tools/app/viewer/camera_control.h"
#include "tools/app/viewer/param_worker.h"
#include "tools/app/viewer/picking.h"
#include "tools/app/viewer/presenter.h"
#include "tools/app/viewer/style_panel.h"
#include "tools/app/viewer/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

namespace ramus::app::viewer {
namespace {

using Clock = std::chrono::steady_clock;
using namespace ramus::frame;

// The one marker colour table (frame::marker_colour), as ImGui colours.
ImU32 glyph_colour(MarkerKind kind, int alpha) {
    const std::array<std::uint8_t, 3> c = marker_colour(kind);
    return IM_COL32(c[0], c[1], c[2], alpha);
}

double ms_between(Clock::time_point a, Clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
}

void check_imgui_vk(VkResult r) {
    RAMUS_VK_CHECK(r);
}

/// Dear ImGui context + GLFW/Vulkan backends for one window and render pass.
class Gui {
public:
    Gui(engine::Context& context, Window& window, const Presenter& presenter)
        : device_(context.device()) {
        VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
        VkDescriptorPoolCreateInfo pool{};
        pool.sType = VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO;
        pool.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
        pool.maxSets = 8;
        pool.poolSizeCount = 1;
        pool.pPoolSizes = &size;
        VkDescriptorPool p = VK_NULL_HANDLE;
        RAMUS_VK_CHECK(vkCreateDescriptorPool(device_, &pool, nullptr, &p));
        pool_ = engine::UniqueDescriptorPool(device_, p);
        IMGUI_CHECKVERSION();
        ImGui::CreateContext();
        ImGui::GetIO().IniFilename = nullptr; // no imgui.ini beside the user's files
        ImGui::StyleColorsDark();
        ImGui_ImplGlfw_InitForVulkan(window.handle(), true);
        ImGui_ImplVulkan_InitInfo info{};
        info.Instance = context.instance();
        info.PhysicalDevice = context.physical_device();
        info.Device = device_;
        info.QueueFamily = context.queue_family();
        info.Queue = context.queue();
        info.DescriptorPool = p;
        info.MinImageCount = std::max(2u, presenter.swapchain().min_image_count());
        info.ImageCount = std::max(info.MinImageCount, presenter.swapchain().image_count());
        info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
        info.CheckVkResultFn = check_imgui_vk;
        ImGui_ImplVulkan_Init(&info, presenter.ui_render_pass());
        context.submit_once([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
        ImGui_ImplVulkan_DestroyFontUploadObjects();
    }
    ~Gui() {
        vkDeviceWaitIdle(device_);
        ImGui_ImplVulkan_Shutdown();
        ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
    }
    Gui(const Gui&) = delete;
    Gui& operator=(const Gui&) = delete;

    void new_frame() {
        ImGui_ImplVulkan_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
    }

private:
    VkDevice device_;
    engine::UniqueDescriptorPool pool_;
};

glm::vec3 row3(const geometry::Mesh& m, int v) {
    return {static_cast<float>(m.V(v, 0)), static_cast<float>(m.V(v, 1)),
            static_cast<float>(m.V(v, 2))};
}

struct FrameStats {
    double cpu_ms = 0.0, gpu_ms = 0.0, jfa_ms = -1.0, render_wall_ms = 0.0;
    void update(const RenderedFrame& f, double frame_ms) {
        const double k = cpu_ms == 0.0 ? 1.0 : 0.1; // exponential smoothing for the readout
        cpu_ms += k * (frame_ms - cpu_ms);
        double gpu = 0.0, jfa = 0.0;
        bool has_jfa = false;
        for (const engine::ScopeTiming& t : f.gpu_timings) {
            gpu += t.gpu_ms;
            if (t.name.find("jfa") != std::string::npos) {
                jfa += t.gpu_ms;
                has_jfa = true;
            }
        }
        gpu_ms += k * (gpu - gpu_ms);
        jfa_ms = has_jfa ? (jfa_ms < 0 ? jfa : jfa_ms + k * (jfa - jfa_ms)) : -1.0;
        render_wall_ms += k * (f.wall_ms - render_wall_ms);
    }
};

class Viewer final : public InputSink {
public:
    explicit Viewer(const ViewerOptions& options)
        : options_(options), camera_(options.camera), style_(options.style),
          styled_(options.styled) {}

    int run();

    void on_mouse_button(int button, bool pressed, double x, double y, int mods) override {
        if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_MIDDLE) {
            return;
        }
        if (pressed) {
            if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) {
                return;
            }
            const bool pan = button == GLFW_MOUSE_BUTTON_MIDDLE || (mods & GLFW_MOD_SHIFT) != 0;
            drag_ = pan ? Drag::pan : Drag::orbit;
            moved_ = 0.0;
            last_x_ = x;
            last_y_ = y;
        } else if (drag_ != Drag::none) {
            const bool was_orbit = drag_ == Drag::orbit;
            drag_ = Drag::none;
            if (was_orbit && moved_ < 3.0) {
                click(x, y);
            }
        }
    }
    void on_cursor(double x, double y) override {
        if (drag_ == Drag::none) {
            return;
        }
        const double dx = x - last_x_, dy = y - last_y_;
        moved_ += std::abs(dx) + std::abs(dy);
        if (drag_ == Drag::pan) {
            pan(dx, dy);
        } else {
            camera_.drag(dx, dy);
        }
        last_x_ = x;
        last_y_ = y;
    }
    void on_scroll(double dy) override {
        if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse) {
            return;
        }
        camera_.zoom(dy);
    }
    void on_key(int key, bool pressed, bool repeat, int mods) override {
        if (!pressed || (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard)) {
            return;
        }
        const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
        const float step = kKeyPanPixels;
        switch (key) { // navigation: auto-repeat moves on
        case GLFW_KEY_LEFT:
            shift ? pan(-step, 0.0) : camera_.orbit(-kKeyStepDeg);
            return;
        case GLFW_KEY_RIGHT:
            shift ? pan(step, 0.0) : camera_.orbit(kKeyStepDeg);
            return;
        case GLFW_KEY_UP:
            shift ? pan(0.0, -step) : camera_.orbit(0.0f, kKeyStepDeg);
            return;
        case GLFW_KEY_DOWN:
            shift ? pan(0.0, step) : camera_.orbit(0.0f, -kKeyStepDeg);
            return;
        case GLFW_KEY_EQUAL:
        case GLFW_KEY_KP_ADD:
            camera_.zoom(1.0);
            return;
        case GLFW_KEY_MINUS:
        case GLFW_KEY_KP_SUBTRACT:
            camera_.zoom(-1.0);
            return;
        default:
            break;
        }
        if (repeat) {
            return; // toggles and actions: once per press
        }
        switch (key) {
        case GLFW_KEY_R:
        case GLFW_KEY_HOME:
            camera_.reset();
            break;
        case GLFW_KEY_S:
            save_requested_ = true;
            break;
        case GLFW_KEY_V:
            vsync_ = !vsync_;
            break;
        case GLFW_KEY_H:
            show_ui_ = !show_ui_;
            break;
        case GLFW_KEY_J:
            save_style();
            break;
        case GLFW_KEY_T: // the vessel tree: centre lines and node glyphs together
            show_centerlines_ = show_tree_nodes_ = !(show_centerlines_ || show_tree_nodes_);
            break;
        case GLFW_KEY_ESCAPE:
        case GLFW_KEY_Q:
            window_->request_close();
            break;
        default:
            break;
        }
    }

private:
    void load_mesh();
    void upload(std::shared_ptr<const geometry::Mesh> mesh);
    void click(double x, double y);
    bool apply_script(std::uint64_t frame);
    void take_param_result();
    void build_ui();
    void draw_glyphs();
    void save_style();
    void save_png(const std::filesystem::path& path, const Screenshot& shot);
    void pan(double dx, double dy) { camera_.pan(dx, dy, last_camera_, last_extent_.height); }
    bool mesh_has_u() const { return mesh_ && mesh_->vertex_fields.count("u") != 0; }
    bool styled_frame() const { return styled_ || (illustrate_ && mesh_has_u()); }
    const std::vector<float>& scalar();
    passes::ShadeParams shade_params() const;
    float model_radius() const {
        return gpu_mesh_ ? std::max(gpu_mesh_->bounds().radius(), 1e-6f) : 1.0f;
    }

    ViewerOptions options_;
    CameraControl camera_;
    StyleState style_;
    StylePanel panel_;
    bool styled_ = false;       // the illustrative frame from the start (style flags given)
    bool illustrate_ = true;    // UI: the illustrative frame once U exists
    bool colour_by_u_ = false;  // shaded frame: colour by U
    std::vector<float> scalar_; // the scalar style's values for mesh_
    const geometry::Mesh* scalar_mesh_ = nullptr;
    std::string scalar_spec_;
    std::unique_ptr<Window> window_;
    std::unique_ptr<engine::Context> context_;
    std::unique_ptr<FrameRenderer> renderer_;
    std::uint64_t in_flight_ = 0; ///< the submitted frame whose timings are not read yet
    std::unique_ptr<Presenter> presenter_;
    std::unique_ptr<Gui> gui_;
    std::unique_ptr<ParamWorker> worker_;
    std::shared_ptr<const geometry::Mesh> mesh_; // the mesh on screen
    std::unique_ptr<engine::GpuMesh> gpu_mesh_;
    std::vector<engine::MeshVertex> vertices_; // of mesh_ (kept for attribute-only updates)
    std::vector<std::uint32_t> indices_;
    bool mesh_parameterized_ = false; // mesh_ is the worker's (cleaned) mesh
    engine::CameraMatrices last_camera_;
    VkExtent2D last_extent_{0, 0};
    std::vector<int> endpoints_, branch_points_;
    int root_ = -1, source_ = -1;
    std::shared_ptr<const geometry::VesselTree> tree_; // of the U on screen
    bool show_endpoints_ = true, show_branch_points_ = true, show_root_ = true;
    bool show_centerlines_ = false, show_tree_nodes_ = false;
    bool show_ui_ = true, vsync_ = true, save_requested_ = false;
    enum class Drag { none, orbit, pan };
    Drag drag_ = Drag::none;
    double moved_ = 0.0, last_x_ = 0.0, last_y_ = 0.0;
    std::size_t script_next_ = 0;
    Clock::time_point pick_time_{};
    bool pick_pending_ = false;
    bool cpu_device_ = false; ///< lavapipe: rendering competes with the solver for the cores
    double last_solve_ms_ = -1.0, last_pick_latency_ms_ = -1.0, last_upload_ms_ = 0.0;
    FrameStats stats_;
    std::vector<double> frame_ms_, gpu_ms_; // per frame with --frames (the first 3 are warm-up)
    int screenshots_saved_ = 0;
    std::string status_;
};

void Viewer::load_mesh() {
    geometry::Mesh mesh;
    if (options_.mesh.empty()) {
        mesh = geometry::make_demo_vessel_tree().mesh;
    } else {
        mesh = geometry::read_mesh(options_.mesh);
    }
    if (mesh.F.rows() == 0) {
        throw engine::Error("the mesh has no triangles");
    }
    if (mesh.vertex_fields.count("u")) {
        colour_by_u_ = true;
    }
    if (auto it = mesh.vertex_fields.find("feature"); it != mesh.vertex_fields.end()) {
        for (Eigen::Index v = 0; v < it->second.size(); ++v) {
            const int code = static_cast<int>(it->second(v));
            if (code == 1)
                endpoints_.push_back(static_cast<int>(v));
            if (code == 2)
                branch_points_.push_back(static_cast<int>(v));
            if (code == 3)
                root_ = static_cast<int>(v);
        }
    }
    auto shared = std::make_shared<const geometry::Mesh>(std::move(mesh));
    if (options_.parameterize) {
        worker_ = std::make_unique<ParamWorker>(*shared);
    }
    upload(std::move(shared));
}

void Viewer::upload(std::shared_ptr<const geometry::Mesh> mesh) {
    const auto t0 = Clock::now();
    // A new source changes only U: keep the vertices (normals are the costly part) and the
    // indices of the same geometry and replace the attribute (upload_mesh's: "u", else 0).
    const bool same_geometry =
        mesh_ && !vertices_.empty() && mesh_->V.rows() == mesh->V.rows() &&
        mesh_->F.rows() == mesh->F.rows() && (mesh_->V.array() == mesh->V.array()).all() &&
        (mesh_->F.array() == mesh->F.array()).all() &&
        (!mesh->vertex_fields.count("u") || mesh->vertex_fields.at("u").size() == mesh->V.rows());
    if (!same_geometry) {
        vertices_ = mesh_vertices(*mesh);
        indices_ = mesh_indices(*mesh);
    } else {
        const auto u = mesh->vertex_fields.find("u");
        for (std::size_t v = 0; v < vertices_.size(); ++v) {
            vertices_[v].attribute = u == mesh->vertex_fields.end()
                                         ? 0.0f
                                         : static_cast<float>(u->second(Eigen::Index(v)));
        }
    }
    auto gpu = std::make_unique<engine::GpuMesh>(*context_, vertices_, indices_);
    context_->wait_idle(); // the previous mesh may still be read by a frame in flight
    gpu_mesh_ = std::move(gpu);
    mesh_ = std::move(mesh);
    last_upload_ms_ = ms_between(t0, Clock::now());
}

void Viewer::click(double x, double y) {
    if (!worker_ || !worker_->ready() || !mesh_parameterized_) {
        status_ = "picking needs the parameterization to finish";
        if (options_.verbose) {
            std::fprintf(stderr, "ramus: click at %.0f,%.0f: %s\n", x, y, status_.c_str());
        }
        return;
    }
    const std::optional<int> v =
        pick_vertex(*mesh_, last_camera_, x, y, last_extent_.width, last_extent_.height);
    if (!v) {
        status_ = "no surface under the cursor";
        if (options_.verbose) {
            std::fprintf(stderr, "ramus: click at %.0f,%.0f: %s\n", x, y, status_.c_str());
        }
        return;
    }
    pick_time_ = Clock::now();
    pick_pending_ = true;
    status_ = "new source " + std::to_string(*v);
    worker_->request_source(*v);
}

bool Viewer::apply_script(std::uint64_t frame) {
    while (script_next_ < options_.script.size() && options_.script[script_next_].frame <= frame) {
        const ScriptEvent& e = options_.script[script_next_];
        switch (e.kind) {
        case ScriptEvent::Kind::resize: {
            const auto w = static_cast<std::uint32_t>(e.a), h = static_cast<std::uint32_t>(e.b);
            window_->request_size(w, h);
            // The window system answers asynchronously: wait (bounded) for the new size.
            const auto t0 = Clock::now();
            while (ms_between(t0, Clock::now()) < 3000.0) {
                window_->poll();
                const VkExtent2D fb = window_->framebuffer_size();
                if (fb.width == w && fb.height == h) {
                    break;
                }
            }
            break;
        }
        case ScriptEvent::Kind::drag:
            camera_.drag(e.a, e.b);
            break;
        case ScriptEvent::Kind::pan:
            pan(e.a, e.b);
            break;
        case ScriptEvent::Kind::style:
            try {
                style_.set(e.key, e.value);
            } catch (const std::invalid_argument& err) {
                throw engine::Error(std::string("script: ") + err.what());
            }
            break;
        case ScriptEvent::Kind::scroll:
            camera_.zoom(e.a);
            break;
        case ScriptEvent::Kind::click:
            click(e.a, e.b);
            break;
        case ScriptEvent::Kind::key: {
            static const std::pair<const char*, int> named[] = {
                {"left", GLFW_KEY_LEFT}, {"right", GLFW_KEY_RIGHT}, {"up", GLFW_KEY_UP},
                {"down", GLFW_KEY_DOWN}, {"plus", GLFW_KEY_EQUAL},  {"minus", GLFW_KEY_MINUS}};
            const bool shift = e.key.rfind("shift+", 0) == 0;
            const std::string name_only = shift ? e.key.substr(6) : e.key;
            int key = GLFW_KEY_UNKNOWN;
            for (const auto& [name, code] : named) {
                if (name_only == name)
                    key = code;
            }
            if (key == GLFW_KEY_UNKNOWN && name_only.size() == 1) {
                key = std::toupper(static_cast<unsigned char>(name_only[0])); // GLFW: ASCII
            }
            on_key(key, true, false, shift ? GLFW_MOD_SHIFT : 0);
            break;
        }
        case ScriptEvent::Kind::wait:
            if (worker_ && !worker_->failed() && (worker_->busy() || pick_pending_)) {
                return false; // hold this frame number until the worker is done
            }
            break;
        }
        ++script_next_;
    }
    return true;
}

void Viewer::take_param_result() {
    if (!worker_) {
        return;
    }
    std::optional<ParamSnapshot> snap = worker_->take_result();
    if (!snap) {
        return;
    }
    if (!mesh_ || snap->mesh != mesh_ || !mesh_parameterized_) {
        upload(snap->mesh);
    }
    mesh_parameterized_ = true;
    if (snap->features) {
        endpoints_ = snap->endpoints;
        branch_points_ = snap->branch_points;
        if (!snap->first && !pick_pending_) {
            return; // the features of a source already shown
        }
    } else {
        endpoints_.clear();
        branch_points_.clear();
    }
    root_ = snap->root;
    source_ = snap->source;
    tree_ = snap->tree;
    last_solve_ms_ = snap->solve_ms;
    if (snap->first) {
        colour_by_u_ = true;
        if (options_.verbose) {
            std::fprintf(stderr, "ramus: parameterized in %.0f ms (setup) + %.1f ms (U)\n",
                         worker_->setup_ms(), snap->solve_ms);
        }
    } else if (pick_pending_) {
        pick_pending_ = false;
        last_pick_latency_ms_ = ms_between(pick_time_, Clock::now());
        std::fprintf(stderr,
                     "ramus: new source %d: solve %.1f ms (geodesic %.1f, field %.1f, poisson "
                     "%.1f), upload %.1f ms, click to display %.1f ms (%ld triangles)\n",
                     snap->source, snap->solve_ms, snap->solve_timings.geodesic,
                     snap->solve_timings.field, snap->solve_timings.poisson, last_upload_ms_,
                     last_pick_latency_ms_, static_cast<long>(snap->mesh->F.rows()));
    }
}

void Viewer::draw_glyphs() {
    if (!mesh_parameterized_ && endpoints_.empty() && root_ < 0) {
        return;
    }
    ImDrawList* list = ImGui::GetBackgroundDrawList();
    const auto glyph = [&](int v, ImU32 colour, float radius) {
        if (v < 0 || v >= mesh_->V.rows())
            return;
        const auto p =
            project_point(last_camera_, row3(*mesh_, v), last_extent_.width, last_extent_.height);
        if (p) {
            list->AddCircleFilled({p->x, p->y}, radius, colour);
            list->AddCircle({p->x, p->y}, radius, IM_COL32(0, 0, 0, 255), 0, 1.5f);
        }
    };
    if (show_endpoints_) {
        for (int v : endpoints_)
            glyph(v, glyph_colour(MarkerKind::end_point, 230), 5.0f);
    }
    if (show_branch_points_) {
        for (int v : branch_points_)
            glyph(v, glyph_colour(MarkerKind::branch_point, 230), 5.0f);
    }
    if (show_root_) {
        glyph(root_, glyph_colour(MarkerKind::root, 255), 7.0f);
        if (source_ != root_)
            glyph(source_, IM_COL32(255, 255, 255, 255), 6.0f);
    }
    if (tree_ && (show_centerlines_ || show_tree_nodes_)) {
        const auto project = [&](const Eigen::Vector3d& x) {
            return project_point(last_camera_, glm::vec3(x.x(), x.y(), x.z()), last_extent_.width,
                                 last_extent_.height);
        };
        if (show_centerlines_) {
            // Over the surface (the lines run inside the vessels): dark with a light halo.
            for (const geometry::VesselBranch& b : tree_->branches) {
                for (std::size_t i = 1; i < b.centerline.size(); ++i) {
                    const auto a = project(b.centerline[i - 1]), c = project(b.centerline[i]);
                    if (a && c) {
                        list->AddLine({a->x, a->y}, {c->x, c->y}, IM_COL32(255, 255, 255, 200),
                                      4.0f);
                        list->AddLine({a->x, a->y}, {c->x, c->y}, IM_COL32(20, 20, 20, 255), 2.0f);
                    }
                }
            }
        }
        if (show_tree_nodes_) {
            for (const geometry::VesselNode& n : tree_->nodes) {
                const auto p = project(n.position);
                if (!p) {
                    continue;
                }
                const MarkerKind kind = n.kind == geometry::VesselNodeKind::root ? MarkerKind::root
                                        : n.kind == geometry::VesselNodeKind::junction
                                            ? MarkerKind::branch_point
                                            : MarkerKind::end_point;
                list->AddRectFilled({p->x - 4.0f, p->y - 4.0f}, {p->x + 4.0f, p->y + 4.0f},
                                    glyph_colour(kind, 255));
                list->AddRect({p->x - 4.0f, p->y - 4.0f}, {p->x + 4.0f, p->y + 4.0f},
                              IM_COL32(0, 0, 0, 255), 0.0f, 0, 1.5f);
            }
        }
    }
}

void Viewer::build_ui() {
    ImGui::SetNextWindowPos({8, 8}, ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowBgAlpha(0.8f);
    // Never taller than the window: the style controls scroll.
    ImGui::SetNextWindowSizeConstraints(
        {0.0f, 0.0f}, {1e6f, std::max(64.0f, static_cast<float>(last_extent_.height) - 16.0f)});
    ImGui::Begin("ramus view", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    ImGui::Text("%ux%u  %.1f fps  frame %.1f ms", last_extent_.width, last_extent_.height,
                stats_.cpu_ms > 0 ? 1000.0 / stats_.cpu_ms : 0.0, stats_.cpu_ms);
    ImGui::Text("GPU frame %.2f ms   JFA %s", stats_.gpu_ms,
                stats_.jfa_ms < 0 ? "n/a (no JFA pass in the frame)"
                                  : (std::to_string(stats_.jfa_ms).substr(0, 6) + " ms").c_str());
    ImGui::Text("present %s",
                engine::Swapchain::present_mode_name(presenter_->swapchain().present_mode()));
    ImGui::Checkbox("vsync (V)", &vsync_);
    if (worker_) {
        if (!worker_->ready() || worker_->failed()) {
            ImGui::ProgressBar(worker_->progress(), {220, 0}, worker_->stage().c_str());
        } else {
            ImGui::Text("source %d   U solve %.1f ms", source_, last_solve_ms_);
            if (last_pick_latency_ms_ >= 0.0) {
                ImGui::SameLine();
                ImGui::Text("  click->shown %.1f ms", last_pick_latency_ms_);
            }
            ImGui::TextUnformatted("click the surface: new source");
        }
    }
    {
        const glm::vec3 t = camera_.angles().target_offset;
        ImGui::Text("camera %.1f,%.1f  zoom %.2f  pan %.3g,%.3g,%.3g", camera_.angles().azimuth_deg,
                    camera_.angles().elevation_deg, camera_.zoom_factor(), t.x, t.y, t.z);
        ImGui::TextUnformatted("drag: orbit  shift/middle drag: pan  wheel: zoom  R: reset");
    }
    if (ImGui::CollapsingHeader("style", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Checkbox("illustrative frame", &illustrate_);
        ImGui::SameLine();
        ImGui::TextDisabled(styled_frame() ? "(composite)"
                            : mesh_has_u() ? "(shaded)"
                                           : "(shaded: no U yet)");
        if (!styled_frame()) {
            ImGui::Checkbox("colour by U", &colour_by_u_);
        }
        if (ImGui::Button("save style (J)")) {
            save_style();
        }
        ImGui::SameLine();
        if (ImGui::Button("screenshot (S)")) {
            save_requested_ = true;
        }
        ImGui::SameLine();
        if (ImGui::Button("reset all")) {
            style_ = StyleState();
        }
        std::string message;
        panel_.draw(style_, model_radius(), message);
        if (!message.empty()) {
            status_ = message;
        }
    }
    if (ImGui::CollapsingHeader("glyphs", ImGuiTreeNodeFlags_DefaultOpen)) {
        ImGui::Checkbox("end-points", &show_endpoints_);
        ImGui::SameLine();
        ImGui::Checkbox("branch points", &show_branch_points_);
        ImGui::SameLine();
        ImGui::Checkbox("root", &show_root_);
        // The vessel tree from U (geometry/features/vessel_tree.h): squares at its nodes.
        ImGui::Checkbox("centre lines (T)", &show_centerlines_);
        ImGui::SameLine();
        ImGui::Checkbox("tree nodes", &show_tree_nodes_);
        if (tree_) {
            ImGui::SameLine();
            ImGui::TextDisabled("(%zu branches)", tree_->branches.size());
        }
    }
    if (!status_.empty()) {
        ImGui::TextUnformatted(status_.c_str());
    }
    ImGui::End();
}

void Viewer::save_style() {
    try {
        style_.save(options_.style_out);
        status_ = "style saved to " + options_.style_out.string();
    } catch (const std::invalid_argument& e) {
        status_ = e.what();
    }
    if (options_.verbose) {
        std::fprintf(stderr, "ramus: %s\n", status_.c_str());
    }
}

const std::vector<float>& Viewer::scalar() {
    const std::string spec = style_scalar_spec(style_.options());
    if (scalar_mesh_ != mesh_.get() || scalar_spec_ != spec) {
        scalar_mesh_ = mesh_.get();
        scalar_spec_ = spec;
        try {
            scalar_ = resolve_vertex_scalar(*mesh_, spec);
        } catch (const std::invalid_argument& e) {
            status_ = e.what();
            scalar_.assign(static_cast<std::size_t>(mesh_->V.rows()), 0.0f);
        }
    }
    return scalar_;
}

passes::ShadeParams Viewer::shade_params() const {
    // The shaded frame uses the style's surface keys.
    const passes::CompositeParams& p = style_.options().params;
    passes::ShadeParams shade;
    shade.base_colour = p.base_colour;
    shade.background = p.background;
    shade.ambient = p.ambient;
    shade.specular = p.specular;
    shade.colour_by_attribute = colour_by_u_;
    return shade;
}

void Viewer::save_png(const std::filesystem::path& path, const Screenshot& shot) {
    if (path.has_parent_path()) {
        std::filesystem::create_directories(path.parent_path());
    }
    engine::write_png(path, shot.width, shot.height, 4, shot.rgba);
}

int Viewer::run() {
    vsync_ = options_.vsync;
    show_ui_ = options_.show_ui;
    window_ = std::make_unique<Window>(options_.width, options_.height, "ramus view");
    window_->set_input(this);
    engine::ContextConfig config;
    config.validation(options_.validate).print_devices(options_.verbose);
    for (const std::string& e : window_->required_instance_extensions()) {
        config.instance_extension(e);
    }
    config.device_extension(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    Window* window = window_.get();
    config.surface([window](VkInstance instance) { return window->create_surface(instance); });
    context_ = std::make_unique<engine::Context>(config);
    int status = 0;
    {
        load_mesh();
        renderer_ = std::make_unique<FrameRenderer>(*context_);
        cpu_device_ = context_->properties().deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU;
        presenter_ = std::make_unique<Presenter>(*context_, *window_, vsync_, renderer_->loop());
        gui_ = std::make_unique<Gui>(*context_, *window_, *presenter_);

        std::uint64_t frame = 0;
        auto last = Clock::now();
        const auto wait_start = Clock::now();
        while (!window_->should_close()) {
            window_->poll();
            const bool advance = apply_script(frame);
            if (!advance) {
                if (ms_between(wait_start, Clock::now()) > 600000.0) {
                    throw engine::Error("script 'wait' timed out after 10 minutes");
                }
            }
            if (worker_ && worker_->failed() && status_.empty()) {
                status_ = worker_->stage();
                std::fprintf(stderr, "ramus: parameterization %s\n", status_.c_str());
            }
            take_param_result();
            // On a CPU device (lavapipe) a frame takes the cores the new-source solve runs on:
            // hold the frame, still polling events, until U arrives (at most 1 s). A GPU keeps
            // rendering.
            if (pick_pending_ && cpu_device_ && worker_ && !worker_->failed() &&
                ms_between(pick_time_, Clock::now()) < 1000.0) {
                std::this_thread::sleep_for(std::chrono::milliseconds(1));
                continue;
            }
            if (vsync_ != presenter_->swapchain().vsync()) {
                presenter_->set_vsync(vsync_);
            }
            if (presenter_->sync_size()) {
                ImGui_ImplVulkan_SetMinImageCount(
                    std::max(2u, presenter_->swapchain().min_image_count()));
            }
            const VkExtent2D extent = presenter_->extent();
            if (extent.width == 0 || extent.height == 0) {
                window_->wait(); // minimized
                continue;
            }
            const bool last_frame = options_.frames > 0 && advance && frame + 1 >= options_.frames;
            if (options_.frames > 0 && advance && options_.orbit_deg != 0.0f) {
                camera_.orbit(options_.orbit_deg / static_cast<float>(options_.frames));
            }

            FrameOptions fo;
            fo.width = extent.width;
            fo.height = extent.height;
            fo.shade = shade_params();
            const float aspect = float(extent.width) / float(extent.height);
            engine::OrbitCameraSpec framing = camera_.angles();
            framing.distance = 0.0f;
            const float framed =
                engine::orbit_camera(framing, gpu_mesh_->bounds(), aspect).distance;
            fo.camera = camera_.spec(framed);
            last_camera_ = engine::orbit_camera(fo.camera, gpu_mesh_->bounds(), aspect);
            last_extent_ = extent;

            gui_->new_frame();
            if (show_ui_) {
                build_ui();
                draw_glyphs();
            }
            ImGui::Render();
            ImDrawData* draw = ImGui::GetDrawData();
            ScreenshotPoint point = ScreenshotPoint::none;
            if (last_frame || save_requested_) {
                point = (last_frame ? options_.screenshot_ui : false) ? ScreenshotPoint::after_ui
                                                                      : ScreenshotPoint::before_ui;
            }
            const std::optional<AcquiredImage> image = presenter_->acquire();
            if (!image) {
                presenter_->sync_size(true);
                continue; // out of date: render again at the new size
            }
            // The graph blits its final image into the swapchain image; the UI is drawn over it
            // in the same command buffer.
            renderer_->set_submit_hooks(
                [&](VkCommandBuffer cmd) {
                    presenter_->record_ui(
                        cmd, *image,
                        [draw](VkCommandBuffer c) { ImGui_ImplVulkan_RenderDrawData(draw, c); },
                        point);
                },
                image->sync);
            const std::uint64_t submitted =
                styled_frame() ? renderer_->submit_styled(*gpu_mesh_, scalar(), fo,
                                                          style_.options(), &image->target)
                               : renderer_->submit_shaded(*gpu_mesh_, fo, &image->target);
            renderer_->set_submit_hooks({}, {});
            Screenshot shot;
            presenter_->present(*image, submitted, point, &shot);
            // Frames in flight: the previous frame's timings are read now, this one's next time.
            std::optional<RenderedFrame> rendered;
            if (in_flight_ != 0) {
                rendered = renderer_->take(in_flight_);
            }
            in_flight_ = submitted;
            if (!rendered) {
                rendered = RenderedFrame{};
            }
            const auto now = Clock::now();
            stats_.update(*rendered, ms_between(last, now));
            if (options_.frames > 0 && advance) {
                frame_ms_.push_back(ms_between(last, now));
                gpu_ms_.push_back(rendered->gpu_ms);
            }
            last = now;
            if (save_requested_ && !last_frame) {
                save_requested_ = false;
                const std::filesystem::path path =
                    options_.screenshot.empty()
                        ? std::filesystem::path("ramus-view-" +
                                                std::to_string(++screenshots_saved_) + ".png")
                        : options_.screenshot;
                save_png(path, shot);
                status_ = "saved " + path.string();
            }
            if (!advance) {
                continue;
            }
            ++frame;
            if (last_frame) {
                if (!options_.screenshot.empty()) {
                    save_png(options_.screenshot, shot);
                }
                const engine::OrbitCameraSpec& a = camera_.angles();
                std::printf("camera %.6g,%.6g size %ux%u frames %llu offset %.9g,%.9g,%.9g "
                            "distance %.9g frame %s\n",
                            a.azimuth_deg, a.elevation_deg, extent.width, extent.height,
                            static_cast<unsigned long long>(frame), a.target_offset.x,
                            a.target_offset.y, a.target_offset.z, fo.camera.distance,
                            styled_frame() ? "styled" : "shaded");
                if (options_.verbose && frame_ms_.size() > 3) {
                    const auto median = [](std::vector<double> v) {
                        v.erase(v.begin(), v.begin() + 3); // pipeline compilation, first uploads
                        std::sort(v.begin(), v.end());
                        return v[v.size() / 2];
                    };
                    const double ms = median(frame_ms_);
                    std::fprintf(stderr,
                                 "ramus: %ux%u frame median %.1f ms (%.1f fps), GPU median %.2f "
                                 "ms over %zu frames, present %s\n",
                                 extent.width, extent.height, ms, 1000.0 / ms, median(gpu_ms_),
                                 frame_ms_.size() - 3,
                                 engine::Swapchain::present_mode_name(
                                     presenter_->swapchain().present_mode()));
                }
                break;
            }
        }
        if (in_flight_ != 0) {
            renderer_->take(in_flight_);
            in_flight_ = 0;
        }
        presenter_->wait_idle();
        gui_.reset();
        worker_.reset();
        presenter_.reset();
        renderer_.reset();
        gpu_mesh_.reset();
    }
    window_->set_input(nullptr);
    if (options_.validate && context_->validation_message_count() > 0) {
        throw engine::VulkanError(std::to_string(context_->validation_message_count()) +
                                  " Vulkan validation messages");
    }
    return status;
}

} // namespace

int run_viewer(const ViewerOptions& options) {
    Viewer viewer(options);
    return viewer.run();
}

} // namespace ramus::app::viewer
#endif // RAMUS_HAVE_VIEWER
