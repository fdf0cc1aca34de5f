// `ramus param MESH [--root VERTEX|auto] [--out FILE.(ply|vtk|glb|obj)] [--report FILE.json]
//  [--tree FILE.json] [--centerlines FILE.vtk] [--ascii] [--component largest|all] [--verbose]`:
// the object-space half of the paper — G, U, features and the vessel tree's branch and branch_u
// per vertex of the cleaned mesh, written with the JSON report, the tree and its centre lines as
// DESIGN.md states them.
#include "tools/app/commands.h"

#include "geometry/error.h"
#include "geometry/io/write_mesh.h"
#include "geometry/memory/process_heap.h"
#include "tools/app/output_files.h"
#include "tools/app/param_report.h"
#include "tools/app/progress_line.h"
#include "tools/app/tree_outputs.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace ramus::app {
namespace {

struct ParamArgs {
    std::string mesh;
    std::string root = "auto";
    std::string out;
    std::string report;
    std::string tree, centerlines;
    std::string component = "largest";
    int smoothing = geometry::kDefaultFieldSmoothingIterations;
    int threads = 0;
    bool ascii = false;
    bool verbose = false;
};

int run_param_command(const ParamArgs& args) {
    ParamRequest request;
    request.mesh = args.mesh;
    if (args.root != "auto") {
        std::size_t used = 0;
        long value = -1;
        try {
            value = std::stol(args.root, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != args.root.size()) {
            throw std::invalid_argument("--root must be a vertex index or 'auto', not '" +
                                        args.root + "'");
        }
        request.root = value;
    }
    if (args.component == "all") {
        request.components = geometry::ComponentSelection::all;
    } else if (args.component != "largest") {
        throw std::invalid_argument("--component must be 'largest' or 'all'");
    }
    request.options.smoothing_iterations = args.smoothing;
    if (args.threads < 0 || args.threads > 1024) {
        throw std::invalid_argument("--threads must be within 0..1024");
    }
    request.threads = args.threads;
    request.reusable = false; // one solve per component: no reroot
    geometry::prepare_process_heap(geometry::mesh_file_heap_bytes(args.mesh));
    ProgressLine progress("param");
    const ParamResult result = run_param(
        request, [&](std::string_view stage, float fraction) { progress.update(stage, fraction); });
    progress.finish();
    if (args.verbose) {
        std::fprintf(stderr, "%s\n", result.clean.to_string().c_str());
        const geometry::ParameterizeTimings& t = result.param.timings;
        std::fprintf(stderr,
                     "ramus: %ld vertices, %ld triangles, root %d (%s); ms: load %.1f geodesic "
                     "%.1f curvature %.1f field %.1f poisson %.1f total %.1f\n",
                     static_cast<long>(result.mesh.V.rows()),
                     static_cast<long>(result.mesh.F.rows()), result.param.root,
                     result.param.root_source.c_str(), result.load_ms, t.geodesic, t.curvature,
                     t.field, t.poisson, result.total_ms);
        if (result.param.root_proxy_triangles > 0) {
            std::fprintf(stderr,
                         "ramus: root detection on a %ld-triangle proxy (%.1f ms to simplify, "
                         "contraction %.1f ms)\n",
                         result.param.root_proxy_triangles, t.root_proxy, t.contraction);
        }
        const geometry::UCriticalPoints& c = result.param.critical;
        std::fprintf(stderr, "ramus: U critical points: %d minima, %d maxima, %d saddles\n",
                     c.minima, c.maxima, c.saddles);
    }
    // All outputs or none: a failing report leaves no PLY behind.
    OutputFiles outputs;
    if (!args.out.empty()) {
        const std::filesystem::path out = outputs.stage(args.out);
        geometry::WriteOptions options;
        options.ascii = args.ascii;
        geometry::write_param_mesh(out, result.mesh,
                                   geometry::param_fields(result.param, result.tree), options);
    }
    if (!args.tree.empty()) {
        std::ofstream out(outputs.stage(args.tree));
        out << vessel_tree_json(result.tree).dump(2) << "\n";
        if (!(out.flush())) {
            throw geometry::IoError("cannot write tree '" + args.tree + "'");
        }
    }
    if (!args.centerlines.empty()) {
        geometry::write_polylines_vtk(outputs.stage(args.centerlines),
                                      geometry::centerline_polylines(result.tree));
    }
    if (!args.report.empty()) {
        std::ofstream out(outputs.stage(args.report));
        out << param_report_json(result).dump(2) << "\n";
        if (!(out.flush())) {
            throw geometry::IoError("cannot write report '" + args.report + "'");
        }
    }
    outputs.commit();
    if (args.out.empty() && args.report.empty() && args.tree.empty() && args.centerlines.empty()) {
        std::printf("%s\n", param_report_json(result).dump(2).c_str());
    }
    return 0;
}

} // namespace

void add_param_command(CLI::App& root, CommandRun& run) {
    auto args = std::make_shared<ParamArgs>();
    CLI::App* sub = root.add_subcommand(
        "param", "compute the U coordinate (and G) of a mesh: PLY/VTK/GLB/OBJ + JSON report");
    sub->add_option("mesh", args->mesh, "input mesh (.obj .ply .stl .off .gltf .glb .vtk)")
        ->required();
    sub->add_option("--root", args->root,
                    "source vertex: an index into the input file's vertices, or 'auto'")
        ->capture_default_str();
    sub->add_option("--out", args->out, "output mesh with G and U (.ply .vtk .glb .obj)");
    sub->add_option("--report", args->report, "JSON report (counts, root, features, timings)");
    sub->add_option("--tree", args->tree,
                    "the vessel tree from U as JSON (nodes, branches: length, radii, tortuosity)");
    sub->add_option("--centerlines", args->centerlines,
                    "the branches' centre lines as VTK polydata (point data radius, cell data "
                    "branch)");
    sub->add_flag("--ascii", args->ascii, "text PLY/VTK instead of binary");
    sub->add_option("--component", args->component, "largest | all")->capture_default_str();
    sub->add_option("--smoothing", args->smoothing,
                    "Laplacian smoothing iterations of the field Z (rings)")
        ->capture_default_str()
        ->check(CLI::Range(0, 10000));
    sub->add_option("--threads", args->threads,
                    "threads: 0 the defaults, N the sphere test on N, 1 everything on one (ramus "
                    "batch runs its jobs so when they fill the cores)");
    sub->add_flag("--verbose", args->verbose, "print cleaning counts and timings to stderr");
    sub->callback([&run, args] {
        run = [args] {
            return run_param_command(*args);
        };
    });
}

} // namespace ramus::app
