// `ramus bench geometry [MESH...] [--repeats N] [--backend B] [--ordering O]`: per-stage times of
// the U pipeline (load, geodesic, curvature, field, poisson) for each mesh, measured in a fresh
// child process per mesh (the first run, page faults included) and as the median of warm repeats in
// that process; a new source on an already factored mesh (UCoordinateSolver::solve); peak resident
// memory (getrusage); then, once, root detection (contraction, sphere test, clustering, curvature)
// and the U features (`--root-detection off` skips them).
// `ramus bench geometry --scale MESH [--levels 0,1,2] [--csv FILE] [--plot FILE.svg]`: the scale
// curve of `ramus param` — MESH midpoint-subdivided per level (4× the triangles each), each size
// written as a binary PLY and run through the param pipeline in a fresh process: per-stage times,
// a new source's cost and peak resident memory per size (table, CSV, log-log SVG).
// Besides files, MESH may be `torus:NUxNV` (a torus grid, 2·NU·NV triangles), `cylinder:NUxNV`
// (an open cylinder grid with square cells and two boundary loops, 2·NU·NV triangles) or `tree:T`
// (the generated Y tube tree with about T triangles). Without MESH: the real meshes in
// ../shared/data/meshes.
#include "tools/app/commands.h"

#include "geometry/error.h"
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"
#include "geometry/memory/process_heap.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/subdivide.h"
#include "geometry/param/parameterize.h"
#include "geometry/param/u_coordinate.h"
#include "geometry/shapes/primitives.h"
#include "geometry/shapes/tube_tree.h"
#include "tools/app/bench_root_detection.h"
#include "tools/app/param_report.h"
#include "tools/app/progress_line.h"
#include "tools/app/svg_plot.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace ramus::app {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

struct BenchArgs {
    std::vector<std::string> meshes;
    int repeats = 5;
    std::string backend = "automatic";
    std::string ordering = "automatic";
    bool root_detection = true;
    std::string scale; // --scale MESH: the scale curve of `ramus param`
    std::vector<int> levels{0, 1, 2};
    std::string csv, plot;        // --scale's outputs
    std::string child;            // internal: run one mesh and print a JSON line
    std::string child_kind = "u"; // internal: "u" (the U pipeline) or "param" (as `ramus param`)
};

// CPU time of the whole process (all threads), ms: on a shared, loaded machine this is the
// figure that stays comparable; wall = CPU on an idle machine for the serial parts.
double process_cpu_ms() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) * 1e-6;
}

double median(std::vector<double> v) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// NU and NV of a grid spec `PREFIX:NUxNV` ({0, 0} when they do not parse); false when `spec`
// does not start with `prefix`.
bool grid_size(const std::string& spec, const char* prefix, int& nu, int& nv) {
    const std::size_t length = std::strlen(prefix);
    if (spec.compare(0, length, prefix) != 0) {
        return false;
    }
    if (std::sscanf(spec.c_str() + length, "%dx%d", &nu, &nv) != 2) {
        nu = nv = 0;
    }
    return true;
}

geometry::Mesh load_bench_mesh(const std::string& spec) {
    int nu = 0, nv = 0;
    if (grid_size(spec, "torus:", nu, nv)) {
        if (nu < 3 || nv < 3 || nu > 20000 || nv > 20000) {
            throw std::invalid_argument("torus bench mesh must be torus:NUxNV with 3..20000 each");
        }
        return geometry::make_torus(3.0, 1.0, nu, nv);
    }
    if (grid_size(spec, "cylinder:", nu, nv)) {
        if (nu < 3 || nv < 1 || nu > 20000 || nv > 20000) {
            throw std::invalid_argument(
                "cylinder bench mesh must be cylinder:NUxNV with NU in 3..20000, NV in 1..20000");
        }
        const double pi = 3.14159265358979323846;
        return geometry::make_cylinder(1.0, 2.0 * pi * nv / nu, nu, nv, false);
    }
    if (spec.rfind("tree:", 0) == 0) {
        geometry::TubeTreeOptions opt;
        opt.target_triangles = std::stoi(spec.substr(5));
        if (opt.target_triangles < 1000 || opt.target_triangles > 4000000) {
            throw std::invalid_argument("tree bench mesh must be tree:T with 1000 <= T <= 4e6");
        }
        return geometry::make_tube_tree(geometry::TubeShape::binary3, opt).mesh;
    }
    geometry::Mesh m = geometry::read_mesh(spec);
    geometry::clean_mesh(m);
    return m;
}

// Heap to reserve on huge pages: geometry::pipeline_heap_bytes of the generated triangles, or a
// file's (geometry::mesh_file_heap_bytes).
std::size_t bench_heap_bytes(const std::string& spec) {
    int nu = 0, nv = 0;
    if (grid_size(spec, "torus:", nu, nv) || grid_size(spec, "cylinder:", nu, nv)) {
        return geometry::pipeline_heap_bytes(2 * static_cast<std::size_t>(std::max(nu, 0)) *
                                             static_cast<std::size_t>(std::max(nv, 0)));
    }
    if (spec.rfind("tree:", 0) == 0) {
        return geometry::pipeline_heap_bytes(std::strtoull(spec.c_str() + 5, nullptr, 10));
    }
    return geometry::mesh_file_heap_bytes(spec);
}

nlohmann::json stage_json(const geometry::ParameterizeTimings& t) {
    return {{"geodesic", t.geodesic},
            {"curvature", t.curvature},
            {"field", t.field},
            {"poisson", t.poisson},
            {"total", t.total}};
}

// One mesh, in this (fresh) process.
int run_child(const BenchArgs& args) {
    const auto t0 = Clock::now();
    geometry::prepare_process_heap(bench_heap_bytes(args.child));
    const geometry::Mesh mesh = load_bench_mesh(args.child);
    const double load = ms_since(t0);
    const int source = 0;
    geometry::UOptions options;
    options.heat.backend = geometry::parse_ldlt_backend(args.backend);
    options.heat.ordering = geometry::parse_fill_ordering(args.ordering);
    // The product's parameterization from a fixed source (no root detection, no features: those
    // are timed last, below).
    geometry::ParameterizeOptions param_options;
    param_options.root = source;
    param_options.u = options;
    param_options.features = false;
    double cpu0 = process_cpu_ms();
    const geometry::Parameterization first = geometry::parameterize(mesh, param_options);
    const double first_cpu = process_cpu_ms() - cpu0;
    rusage first_usage{};
    getrusage(RUSAGE_SELF, &first_usage); // what `ramus param` peaks at: one pipeline
    std::vector<double> g, c, f, p, total, cpu;
    for (int i = 0; i < args.repeats; ++i) {
        cpu0 = process_cpu_ms();
        const geometry::Parameterization r = geometry::parameterize(mesh, param_options);
        cpu.push_back(process_cpu_ms() - cpu0);
        g.push_back(r.timings.geodesic);
        c.push_back(r.timings.curvature);
        f.push_back(r.timings.field);
        p.push_back(r.timings.poisson);
        total.push_back(r.timings.total);
    }
    // New sources on the kept factorizations (Parameterization::reroot).
    const geometry::UCoordinateSolver& solver = first.solver(0);
    std::vector<double> again, heat, normalize, phi, field, poisson;
    for (int i = 0; i < std::max(3, args.repeats); ++i) {
        const int s = static_cast<int>((static_cast<long long>(i + 1) * 7919) % mesh.V.rows());
        const geometry::Parameterization r = first.reroot(s, false);
        const geometry::HeatGeodesicSolveTimings& h = solver.geodesic().last_solve_timings();
        again.push_back(r.timings.total);
        heat.push_back(h.heat);
        normalize.push_back(h.normalize);
        phi.push_back(h.poisson);
        field.push_back(r.timings.field);
        poisson.push_back(r.timings.poisson);
    }
    const geometry::HeatGeodesicSetupTimings& setup = solver.geodesic().setup_timings();
    // Root detection (paper Sec. 3) and U features (4.1) last, so the U figures above are those
    // of a process that has run nothing else. Meshes without tips (a torus) report why.
    nlohmann::json roots;
    if (args.root_detection) {
        try {
            roots = time_root_detection(mesh);
        } catch (const std::exception& e) {
            roots = {{"error", e.what()}};
        }
    }
    // The vessel tree from the first run's U (issue 16: <= 0.2 s extra on the pulmonary tree).
    const auto t_tree = Clock::now();
    const geometry::VesselTree tree = first.vessel_tree(mesh);
    const double tree_ms = ms_since(t_tree);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    nlohmann::json out = {
        {"mesh", args.child},
        {"vertices", mesh.V.rows()},
        {"triangles", mesh.F.rows()},
        {"load_ms", load},
        {"first", stage_json(first.timings)},
        {"warm",
         {{"geodesic", median(g)},
          {"curvature", median(c)},
          {"field", median(f)},
          {"poisson", median(p)},
          {"total", median(total)}}},
        {"first_cpu_ms", first_cpu},
        {"warm_cpu_ms", median(cpu)},
        {"new_source_ms", median(again)},
        {"new_source",
         {{"heat", median(heat)},
          {"normalize", median(normalize)},
          {"phi", median(phi)},
          {"field", median(field)},
          {"poisson", median(poisson)}}},
        {"backend", geometry::to_string(setup.backend)},
        {"ordering", setup.nested_dissection ? "nd" : "amd"},
        {"factor_nonzeros", setup.factor_nonzeros},
        {"setup",
         {{"operators", setup.operators},
          {"ordering", setup.ordering},
          {"factorize", setup.factorize}}},
        {"root_detection", roots},
        {"tree_ms", tree_ms},
        {"tree_branches", tree.branches.size()},
        {"first_peak_rss_mib", static_cast<double>(first_usage.ru_maxrss) / 1024.0},
        {"peak_rss_mib", static_cast<double>(usage.ru_maxrss) / 1024.0}};
    std::printf("%s\n", out.dump().c_str());
    return 0;
}

// One mesh file through `ramus param`'s pipeline (run_param: read, clean, automatic root, U,
// features; one use, as `ramus param` runs it) in this fresh process, its peak memory read, then
// new sources on the factorizations of a reusable solver of the same mesh.
int run_param_child(const BenchArgs& args) {
    geometry::prepare_process_heap(geometry::mesh_file_heap_bytes(args.child));
    ParamRequest request;
    request.mesh = args.child;
    request.options.heat.backend = geometry::parse_ldlt_backend(args.backend);
    request.options.heat.ordering = geometry::parse_fill_ordering(args.ordering);
    request.reusable = false;
    const ParamResult r = run_param(request);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    std::vector<double> again;
    const Eigen::Index n = r.mesh.V.rows();
    const geometry::UCoordinateSolver solver(r.mesh, request.options);
    for (int i = 0; i < std::max(3, args.repeats); ++i) {
        const int s = static_cast<int>((static_cast<long long>(i + 1) * 7919) % n);
        again.push_back(solver.solve(s).timings.total);
    }
    const geometry::ParameterizeTimings& t = r.param.timings;
    const nlohmann::json out = {{"mesh", args.child},
                                {"vertices", n},
                                {"triangles", r.mesh.F.rows()},
                                {"stages",
                                 {{"load", r.load_ms},
                                  {"root_proxy", t.root_proxy},
                                  {"contraction", t.contraction},
                                  {"sphere_test", t.sphere_test},
                                  {"geodesic", t.geodesic},
                                  {"curvature", t.curvature},
                                  {"field", t.field},
                                  {"poisson", t.poisson},
                                  {"features", t.features},
                                  {"tree", r.tree_ms},
                                  {"total", r.total_ms}}},
                                {"new_source_ms", median(again)},
                                {"peak_rss_mib", static_cast<double>(usage.ru_maxrss) / 1024.0}};
    std::printf("%s\n", out.dump().c_str());
    return 0;
}

// Runs `self bench geometry --child SPEC --repeats N`, returns its stdout.
std::string run_in_child(const std::string& spec, const BenchArgs& args) {
    int fds[2];
    if (pipe(fds) != 0) {
        throw std::runtime_error("bench: cannot create a pipe");
    }
    const pid_t pid = fork();
    if (pid < 0) {
        throw std::runtime_error("bench: cannot fork");
    }
    if (pid == 0) {
        dup2(fds[1], STDOUT_FILENO);
        close(fds[0]);
        close(fds[1]);
        const std::string reps = std::to_string(args.repeats);
        execl("/proc/self/exe", "ramus", "bench", "geometry", "--child", spec.c_str(), "--repeats",
              reps.c_str(), "--backend", args.backend.c_str(), "--ordering", args.ordering.c_str(),
              "--root-detection", args.root_detection ? "on" : "off", "--child-kind",
              args.child_kind.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    close(fds[1]);
    std::string text;
    char buf[4096];
    ssize_t n;
    while ((n = read(fds[0], buf, sizeof buf)) > 0) {
        text.append(buf, static_cast<size_t>(n));
    }
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        return {};
    }
    return text;
}

std::vector<std::string> default_meshes() {
    std::vector<std::filesystem::path> dirs;
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        dirs.push_back(exe.parent_path() / ".." / ".." / "shared" / "data" / "meshes");
    }
    dirs.push_back(std::filesystem::current_path() / ".." / "shared" / "data" / "meshes");
    for (const auto& d : dirs) {
        if (!std::filesystem::is_directory(d, ec)) {
            continue;
        }
        std::vector<std::string> out;
        for (const auto& e : std::filesystem::directory_iterator(d, ec)) {
            if (e.path().extension() == ".ply") {
                out.push_back(std::filesystem::weakly_canonical(e.path()).string());
            }
        }
        std::sort(out.begin(), out.end());
        if (!out.empty()) {
            return out;
        }
    }
    return {};
}

// The stages of the scale curve, as the report's timings_ms names them.
constexpr const char* kScaleStages[] = {"load",     "root_proxy", "contraction", "sphere_test",
                                        "geodesic", "curvature",  "field",       "poisson",
                                        "features", "tree",       "total"};

// `--scale MESH`: the mesh midpoint-subdivided per level (0 = as given), each written as a binary
// PLY and run through `ramus param`'s pipeline in a fresh process, so every size pays what a
// user's run pays (reading the file included).
int run_scale(const BenchArgs& args, ProgressLine& progress) {
    geometry::Mesh mesh = geometry::read_mesh(args.scale);
    geometry::clean_mesh(mesh);
    mesh.vertex_fields.clear();
    const auto dir = std::filesystem::temp_directory_path() /
                     ("ramus_scale_" + std::to_string(static_cast<long>(getpid())));
    std::filesystem::create_directories(dir);
    struct RemoveDir {
        std::filesystem::path path;
        ~RemoveDir() {
            std::error_code ec;
            std::filesystem::remove_all(path, ec);
        }
    } remove_dir{dir};
    const std::string name = std::filesystem::path(args.scale).stem().string();
    std::printf("scale curve of `ramus param` on %s, midpoint-subdivided (ms; MiB = peak resident "
                "memory; newsrc = a new source on the kept factorizations)\n",
                name.c_str());
    std::printf("%5s %9s |", "level", "tris");
    for (const char* stage : kScaleStages) {
        std::printf(" %8.8s", stage);
    }
    std::printf(" | %7s %6s\n", "newsrc", "MiB");
    std::vector<nlohmann::json> rows;
    int failures = 0, level = 0;
    BenchArgs child_args = args;
    child_args.child_kind = "param";
    for (std::size_t i = 0; i < args.levels.size(); ++i) {
        progress.update("level " + std::to_string(args.levels[i]) + " (" + std::to_string(i + 1) +
                            "/" + std::to_string(args.levels.size()) + ")",
                        double(i) / double(args.levels.size()));
        mesh = geometry::subdivide_midpoint(mesh, args.levels[i] - level);
        level = args.levels[i];
        const auto file = dir / ("level" + std::to_string(level) + ".ply");
        geometry::write_mesh(file, mesh);
        const std::string text = run_in_child(file.string(), child_args);
        std::filesystem::remove(file);
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(text);
        } catch (const std::exception&) {
            std::printf("%5d failed (see stderr)\n", level);
            ++failures;
            continue;
        }
        j["level"] = level;
        std::printf("%5d %9ld |", level, j["triangles"].get<long>());
        for (const char* stage : kScaleStages) {
            std::printf(" %8.1f", j["stages"][stage].get<double>());
        }
        std::printf(" | %7.1f %6.0f\n", j["new_source_ms"].get<double>(),
                    j["peak_rss_mib"].get<double>());
        std::fflush(stdout);
        rows.push_back(std::move(j));
    }
    if (!args.csv.empty()) {
        std::ofstream csv(args.csv);
        csv << "mesh,level,vertices,triangles";
        for (const char* stage : kScaleStages) {
            csv << "," << stage << "_ms";
        }
        csv << ",new_source_ms,peak_rss_mib\n";
        for (const nlohmann::json& j : rows) {
            csv << name << "," << j["level"].get<int>() << "," << j["vertices"].get<long>() << ","
                << j["triangles"].get<long>();
            for (const char* stage : kScaleStages) {
                csv << "," << j["stages"][stage].get<double>();
            }
            csv << "," << j["new_source_ms"].get<double>() << "," << j["peak_rss_mib"].get<double>()
                << "\n";
        }
        if (!csv) {
            throw geometry::IoError("cannot write " + args.csv);
        }
    }
    if (!args.plot.empty()) {
        SvgPlot plot;
        plot.title = "ramus param on " + name + " (midpoint-subdivided), per stage";
        plot.x_label = "triangles";
        plot.y_label = "ms";
        plot.log_x = plot.log_y = true;
        for (const char* stage : kScaleStages) {
            PlotSeries series{stage, {}};
            for (const nlohmann::json& j : rows) {
                series.points.push_back(
                    {j["triangles"].get<double>(), j["stages"][stage].get<double>()});
            }
            plot.series.push_back(std::move(series));
        }
        PlotSeries newsrc{"new source", {}};
        for (const nlohmann::json& j : rows) {
            newsrc.points.push_back(
                {j["triangles"].get<double>(), j["new_source_ms"].get<double>()});
        }
        plot.series.push_back(std::move(newsrc));
        write_svg(args.plot, plot);
    }
    return failures == 0 ? 0 : 1;
}

int run_bench(const BenchArgs& args) {
    if (!args.child.empty()) {
        return args.child_kind == "param" ? run_param_child(args) : run_child(args);
    }
    ProgressLine progress("bench geometry");
    if (!args.scale.empty()) {
        return run_scale(args, progress);
    }
    // A bad name fails before any child runs.
    (void)geometry::parse_ldlt_backend(args.backend);
    (void)geometry::parse_fill_ordering(args.ordering);
    std::vector<std::string> meshes = args.meshes.empty() ? default_meshes() : args.meshes;
    if (meshes.empty()) {
        throw geometry::IoError("no meshes given and none found in ../shared/data/meshes");
    }
    std::printf("U pipeline, ms (first = fresh process, warm = median of %d); source vertex 0\n",
                args.repeats);
    std::printf("%-26s %8s | %7s %7s %7s %7s %7s %7s | %7s %7s %7s %7s %7s %7s | %6s %5s %5s\n",
                "mesh", "tris", "geo1", "curv1", "field1", "pois1", "total1", "cpu1", "geo", "curv",
                "field", "pois", "total", "cpu", "newsrc", "MiB1", "MiB");
    std::vector<nlohmann::json> rows;
    int failures = 0;
    for (std::size_t i = 0; i < meshes.size(); ++i) {
        const std::string& spec = meshes[i];
        progress.update(std::filesystem::path(spec).filename().string() + " (" +
                            std::to_string(i + 1) + "/" + std::to_string(meshes.size()) + ")",
                        double(i) / double(meshes.size()));
        const std::string text = run_in_child(spec, args);
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(text);
        } catch (const std::exception&) {
            std::printf("%-28s failed (see stderr)\n", spec.c_str());
            ++failures;
            continue;
        }
        const auto& a = j["first"];
        const auto& w = j["warm"];
        std::string name = std::filesystem::path(spec).stem().string();
        if (name.empty() || spec.find(':') != std::string::npos) {
            name = spec;
        }
        std::printf("%-26s %8ld | %7.1f %7.1f %7.1f %7.1f %7.1f %7.1f | %7.1f %7.1f %7.1f %7.1f "
                    "%7.1f %7.1f | %6.1f %5.0f %5.0f\n",
                    name.substr(0, 26).c_str(), j["triangles"].get<long>(),
                    a["geodesic"].get<double>(), a["curvature"].get<double>(),
                    a["field"].get<double>(), a["poisson"].get<double>(), a["total"].get<double>(),
                    j["first_cpu_ms"].get<double>(), w["geodesic"].get<double>(),
                    w["curvature"].get<double>(), w["field"].get<double>(),
                    w["poisson"].get<double>(), w["total"].get<double>(),
                    j["warm_cpu_ms"].get<double>(), j["new_source_ms"].get<double>(),
                    j["first_peak_rss_mib"].get<double>(), j["peak_rss_mib"].get<double>());
        std::fflush(stdout);
        j["name"] = name.substr(0, 26);
        rows.push_back(j);
    }
    progress.finish();
    std::printf(
        "\nsetup and new source, ms (warm medians; newsrc = heat + normalize + phi + field + "
        "poisson)\n");
    std::printf("%-26s %8s | %-10s %-5s %7s | %7s %7s %7s | %7s %7s %7s %7s %7s | %7s | %7s %5s\n",
                "mesh", "vertices", "backend", "order", "nnzL/n", "ops", "order", "factor", "heat",
                "norm", "phi", "field", "pois", "newsrc", "tree", "brnch");
    for (const nlohmann::json& j : rows) {
        const auto& s = j["setup"];
        const auto& n = j["new_source"];
        const double verts = std::max(1.0, j["vertices"].get<double>());
        std::printf(
            "%-26s %8ld | %-10s %-5s %7.1f | %7.1f %7.1f %7.1f | %7.1f %7.1f %7.1f %7.1f %7.1f "
            "| %7.1f | %7.1f %5ld\n",
            j["name"].get<std::string>().c_str(), j["vertices"].get<long>(),
            j["backend"].get<std::string>().c_str(), j["ordering"].get<std::string>().c_str(),
            j["factor_nonzeros"].get<double>() / verts, s["operators"].get<double>(),
            s["ordering"].get<double>(), s["factorize"].get<double>(), n["heat"].get<double>(),
            n["normalize"].get<double>(), n["phi"].get<double>(), n["field"].get<double>(),
            n["poisson"].get<double>(), j["new_source_ms"].get<double>(),
            j["tree_ms"].get<double>(), j["tree_branches"].get<long>());
    }
    if (args.root_detection) {
        std::printf("\nroot detection and U features, ms (one run after the U runs; "
                    "end-points+root = contraction + sphere test + clustering + curvature + "
                    "setup)\n");
        std::printf("%-26s %8s | %7s %7s %7s %7s %7s | %9s %7s %7s | %5s %5s\n", "mesh", "vertices",
                    "setup", "contr", "sphere", "cluster", "curv", "ends+root", "ufeat", "total",
                    "ends", "iters");
        for (const nlohmann::json& j : rows) {
            const nlohmann::json& r = j["root_detection"];
            if (r.contains("error")) {
                std::printf("%-26s %8ld | n/a: %s\n", j["name"].get<std::string>().c_str(),
                            j["vertices"].get<long>(), r["error"].get<std::string>().c_str());
                continue;
            }
            const nlohmann::json& t = r["timings_ms"];
            std::printf("%-26s %8ld | %7.1f %7.1f %7.1f %7.1f %7.1f | %9.1f %7.1f %7.1f | %5ld "
                        "%5ld\n",
                        j["name"].get<std::string>().c_str(), j["vertices"].get<long>(),
                        t["setup"].get<double>(), t["contraction"].get<double>(),
                        t["sphere_test"].get<double>(), t["clustering"].get<double>(),
                        t["curvature"].get<double>(), t["endpoints_and_root"].get<double>(),
                        t["u_features"].get<double>(), t["total"].get<double>(),
                        r["endpoints"].get<long>(), r["contraction_iterations"].get<long>());
        }
    }
    std::printf("(ms wall; cpu = process CPU ms over all threads, comparable on a loaded machine; "
                "curvature and the Poisson factorization run on second threads, so total < sum "
                "of stages; newsrc = a new source on the factored mesh; order = fill-reducing "
                "ordering (amd, or nd = nested dissection); nnzL/n = factor entries per vertex; "
                "MiB1 = peak resident memory after the first run, as `ramus param` has "
                "it; MiB = "
                "after all runs; tree = the vessel tree from the first U, brnch = its "
                "branches)\n");
    return failures == 0 ? 0 : 1;
}

} // namespace

void add_bench_geometry_command(CLI::App& bench, CommandRun& run) {
    auto args = std::make_shared<BenchArgs>();
    CLI::App* sub = bench.add_subcommand(
        "geometry", "time the U pipeline per stage (fresh process and warm), new-source cost, "
                    "peak memory");
    sub->add_option(
        "meshes", args->meshes,
        "mesh files, torus:NUxNV, cylinder:NUxNV or tree:T (default: ../shared/data/meshes/*.ply)");
    sub->add_option("--repeats", args->repeats, "warm repeats per mesh")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    sub->add_option("--backend", args->backend,
                    "sparse factorization: automatic | simplicial (Eigen) | supernodal (CHOLMOD)")
        ->capture_default_str();
    sub->add_option("--ordering", args->ordering,
                    "fill-reducing ordering: automatic | amd | nested-dissection")
        ->capture_default_str();
    sub->add_option("--root-detection", args->root_detection,
                    "also time root detection (contraction, sphere test) and U features: on|off")
        ->capture_default_str();
    sub->add_option("--scale", args->scale,
                    "the scale curve of `ramus param` on MESH midpoint-subdivided per --levels: "
                    "per-stage times, peak memory, new-source cost (fresh process per size)");
    sub->add_option("--levels", args->levels, "subdivision levels for --scale")
        ->delimiter(',')
        ->capture_default_str()
        ->check(CLI::Range(0, 4));
    sub->add_option("--csv", args->csv, "--scale: write the curve as CSV");
    sub->add_option("--plot", args->plot, "--scale: write the curve as an SVG plot (log-log)");
    sub->add_option("--child", args->child, "internal: benchmark one mesh in this process")
        ->group("");
    sub->add_option("--child-kind", args->child_kind, "internal: u | param")->group("");
    sub->callback([&run, args] {
        run = [args] {
            if (!args->scale.empty() && !args->meshes.empty()) {
                throw std::invalid_argument("--scale takes the mesh itself; give no other meshes");
            }
            if (args->scale.empty() && (!args->csv.empty() || !args->plot.empty())) {
                throw std::invalid_argument("--csv and --plot are outputs of --scale");
            }
            std::sort(args->levels.begin(), args->levels.end());
            args->levels.erase(std::unique(args->levels.begin(), args->levels.end()),
                               args->levels.end());
            return run_bench(*args);
        };
    });
}

} // namespace ramus::app
