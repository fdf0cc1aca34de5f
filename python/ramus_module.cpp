// The Python module `ramus` (../shared/DESIGN.md, Library): the same geometry::parameterize, the
// same vessel tree and the same frame as the command line, numpy arrays in and out, the GIL
// released while the work runs. Errors carry the command line's one-line messages: a missing file
// raises FileNotFoundError, bad data ValueError, a device or solver failure RuntimeError.
#include "engine/core/error.h"
#include "engine/vulkan/context.h"
#include "geometry/error.h"
#include "geometry/io/polyline_writer.h"
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"
#include "geometry/memory/process_heap.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/mesh_scale.h"
#include "geometry/param/parameterize.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/scene_mesh.h"
#include "passes/frame/style_settings.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

namespace py = pybind11;
using namespace ramus;

namespace {

using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
using IntArray = py::array_t<std::int32_t, py::array::c_style | py::array::forcecast>;

py::array_t<double> to_numpy(const Eigen::MatrixX3d& V) {
    py::array_t<double> out({V.rows(), Eigen::Index(3)});
    auto a = out.mutable_unchecked<2>();
    for (Eigen::Index i = 0; i < V.rows(); ++i) {
        for (int k = 0; k < 3; ++k) {
            a(i, k) = V(i, k);
        }
    }
    return out;
}

py::array_t<std::int32_t> to_numpy(const Eigen::MatrixX3i& F) {
    py::array_t<std::int32_t> out({F.rows(), Eigen::Index(3)});
    auto a = out.mutable_unchecked<2>();
    for (Eigen::Index i = 0; i < F.rows(); ++i) {
        for (int k = 0; k < 3; ++k) {
            a(i, k) = F(i, k);
        }
    }
    return out;
}

py::array_t<double> to_numpy(const Eigen::VectorXd& x) {
    py::array_t<double> out(x.size());
    std::copy(x.data(), x.data() + x.size(), out.mutable_data());
    return out;
}

template <typename T>
py::array_t<T> to_numpy(const std::vector<T>& x) {
    py::array_t<T> out(static_cast<py::ssize_t>(x.size()));
    std::copy(x.begin(), x.end(), out.mutable_data());
    return out;
}

geometry::Mesh mesh_from(const DoubleArray& V, const IntArray& F) {
    if (V.ndim() != 2 || V.shape(1) != 3 || F.ndim() != 2 || F.shape(1) != 3) {
        throw geometry::InvalidInput("V must be an (n, 3) array and F an (m, 3) array");
    }
    geometry::Mesh m;
    m.V.resize(V.shape(0), 3);
    m.F.resize(F.shape(0), 3);
    const auto v = V.unchecked<2>();
    const auto f = F.unchecked<2>();
    for (py::ssize_t i = 0; i < V.shape(0); ++i) {
        for (int k = 0; k < 3; ++k) {
            m.V(i, k) = v(i, k);
        }
    }
    for (py::ssize_t i = 0; i < F.shape(0); ++i) {
        for (int k = 0; k < 3; ++k) {
            m.F(i, k) = f(i, k);
        }
    }
    return m;
}

/// What `parameterize` returns: the cleaned mesh and its parameterization (with the kept
/// factorizations, for reroot) and the vessel tree of its U.
struct PyParameterization {
    std::shared_ptr<const geometry::Mesh> mesh;
    geometry::Parameterization param;
    geometry::VesselTree tree;
};

py::dict tree_dict(const geometry::VesselTree& tree) {
    py::list nodes, branches, centerlines;
    for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
        const geometry::VesselNode& n = tree.nodes[k];
        py::dict d;
        d["id"] = k;
        d["kind"] = geometry::to_string(n.kind);
        d["vertex"] = n.vertex;
        d["position"] = py::make_tuple(n.position.x(), n.position.y(), n.position.z());
        nodes.append(d);
    }
    for (std::size_t b = 0; b < tree.branches.size(); ++b) {
        const geometry::VesselBranch& br = tree.branches[b];
        py::dict d;
        d["id"] = b;
        d["from"] = br.from;
        d["to"] = br.to;
        d["length"] = br.length;
        d["radius_mean"] = br.radius_mean;
        d["radius_min"] = br.radius_min;
        d["radius_max"] = br.radius_max;
        d["tortuosity"] = br.tortuosity;
        branches.append(d);
        Eigen::MatrixX3d points(static_cast<Eigen::Index>(br.centerline.size()), 3);
        for (std::size_t i = 0; i < br.centerline.size(); ++i) {
            points.row(static_cast<Eigen::Index>(i)) = br.centerline[i].transpose();
        }
        centerlines.append(py::make_tuple(to_numpy(points), to_numpy(br.centerline_radius)));
    }
    py::dict out;
    out["nodes"] = nodes;
    out["branches"] = branches;
    out["centerlines"] = centerlines;
    py::array_t<std::int32_t> branch(tree.branch.size());
    std::copy(tree.branch.data(), tree.branch.data() + tree.branch.size(), branch.mutable_data());
    out["branch"] = branch;
    out["branch_u"] = to_numpy(tree.branch_u);
    return out;
}

// One device and renderer for the module's renders (creating a Vulkan device costs ~0.1-1 s).
struct RenderDevice {
    std::mutex mutex;
    std::unique_ptr<engine::Context> context;
    std::unique_ptr<frame::FrameRenderer> renderer;
};
RenderDevice& render_device() {
    static RenderDevice device;
    return device;
}

} // namespace

PYBIND11_MODULE(ramus, m) {
    m.doc() = "Ramus: parameterization and illustrative rendering of vessel trees (the U "
              "coordinate, root and feature detection, the vessel tree, the illustrative frame).";

    // One line, as the command line prints after `ramus: error: `.
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) {
                std::rethrow_exception(p);
            }
        } catch (const geometry::SolverError& e) {
            PyErr_SetString(PyExc_RuntimeError, e.what());
        } catch (const geometry::Error& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const std::invalid_argument& e) {
            PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const engine::Error& e) {
            PyErr_SetString(PyExc_RuntimeError, e.what());
        }
    });

    m.def(
        "read_mesh",
        [](const std::string& path) {
            if (!std::filesystem::exists(path)) {
                PyErr_SetString(PyExc_FileNotFoundError, (path + ": no such file").c_str());
                throw py::error_already_set();
            }
            geometry::Mesh mesh;
            {
                py::gil_scoped_release release;
                // As `ramus param` does before it reads (parameterize, the docstring).
                geometry::prepare_process_heap(geometry::mesh_file_heap_bytes(path));
                mesh = geometry::read_mesh(path);
            }
            return py::make_tuple(to_numpy(mesh.V), to_numpy(mesh.F));
        },
        py::arg("path"),
        "Reads a mesh (.obj .ply .stl .off .gltf .glb .vtk) as (V, F): float64 (n, 3) positions "
        "and int32 (m, 3) triangles, as the file has them (not cleaned). Tunes the process's "
        "malloc as parameterize does.");

    py::class_<PyParameterization>(m, "Parameterization",
                                   "G, U, the root, the source, features and the vessel tree of "
                                   "a cleaned mesh; reroot() reuses its factorizations.")
        .def_property_readonly(
            "vertices", [](const PyParameterization& p) { return to_numpy(p.mesh->V); },
            "float64 (n, 3): the cleaned mesh the fields belong to")
        .def_property_readonly(
            "faces", [](const PyParameterization& p) { return to_numpy(p.mesh->F); },
            "int32 (m, 3): its triangles")
        .def_property_readonly(
            "g", [](const PyParameterization& p) { return to_numpy(p.param.G); },
            "float64 (n,): G, the heat-method geodesic distance from the source")
        .def_property_readonly(
            "u", [](const PyParameterization& p) { return to_numpy(p.param.U); },
            "float64 (n,): U, the paper's longitudinal coordinate (0 at the source)")
        .def_property_readonly(
            "feature", [](const PyParameterization& p) { return to_numpy(p.param.feature); },
            "uint8 (n,): 0 none, 1 end-point, 2 branch point, 3 root")
        .def_property_readonly(
            "root", [](const PyParameterization& p) { return p.param.root; },
            "the primary root vertex")
        .def_property_readonly(
            "roots", [](const PyParameterization& p) { return p.param.roots; },
            "one root per component")
        .def_property_readonly(
            "root_source", [](const PyParameterization& p) { return p.param.root_source; },
            "'auto', 'user' or 'fallback'")
        .def_property_readonly(
            "source",
            [](const PyParameterization& p) {
                py::dict d;
                d["kind"] = p.param.source_kind;
                d["vertices"] = p.param.source_set.empty() ? std::vector<int>{p.param.root}
                                                           : p.param.source_set;
                return d;
            },
            "{'kind': 'loop'|'cap'|'vertex', 'vertices': [...]}: the heat source used")
        .def_property_readonly(
            "endpoints", [](const PyParameterization& p) { return to_numpy(p.param.endpoints); },
            "root detection's end-points (vertex indices)")
        .def_property_readonly(
            "feature_endpoints",
            [](const PyParameterization& p) { return to_numpy(p.param.feature_endpoints); },
            "end-points from U (paper Sec. 4.1)")
        .def_property_readonly(
            "branch_points",
            [](const PyParameterization& p) { return to_numpy(p.param.branch_points); },
            "branch points from U (paper Sec. 4.1)")
        .def_property_readonly(
            "critical",
            [](const PyParameterization& p) {
                py::dict d;
                d["minima"] = p.param.critical.minima;
                d["maxima"] = p.param.critical.maxima;
                d["saddles"] = p.param.critical.saddles;
                return d;
            },
            "U's critical points on vertex one-rings")
        .def_property_readonly(
            "timings",
            [](const PyParameterization& p) {
                const geometry::ParameterizeTimings& t = p.param.timings;
                py::dict d;
                d["geodesic"] = t.geodesic;
                d["curvature"] = t.curvature;
                d["field"] = t.field;
                d["poisson"] = t.poisson;
                d["contraction"] = t.contraction;
                d["sphere_test"] = t.sphere_test;
                d["root_proxy"] = t.root_proxy;
                d["features"] = t.features;
                d["total"] = t.total;
                return d;
            },
            "milliseconds per stage")
        .def(
            "tree", [](const PyParameterization& p) { return tree_dict(p.tree); },
            "The vessel tree from U: nodes, branches (length, radii, tortuosity), centre lines "
            "(points, radius per point), per-vertex branch and branch_u.")
        .def(
            "reroot",
            [](const PyParameterization& p, int vertex) {
                PyParameterization out;
                out.mesh = p.mesh;
                {
                    py::gil_scoped_release release;
                    out.param = p.param.reroot(vertex);
                    out.tree = out.param.vessel_tree(*out.mesh);
                }
                return out;
            },
            py::arg("vertex"),
            "U and G from a new source vertex (of the cleaned mesh) on the kept factorizations.");

    m.def(
        "write_mesh",
        [](const std::string& path, const DoubleArray& V, const IntArray& F, py::dict fields,
           bool ascii) {
            geometry::Mesh mesh = mesh_from(V, F);
            for (const auto& [key, value] : fields) {
                const DoubleArray a = py::cast<DoubleArray>(value);
                if (a.ndim() != 1 || a.shape(0) != mesh.V.rows()) {
                    throw geometry::InvalidInput("field '" + py::cast<std::string>(key) +
                                                 "' needs one value per vertex");
                }
                mesh.vertex_fields[py::cast<std::string>(key)] =
                    Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
            }
            geometry::WriteOptions options;
            options.ascii = ascii;
            options.extra_fields = true;
            py::gil_scoped_release release;
            geometry::write_mesh(path, mesh, options);
        },
        py::arg("path"), py::arg("V"), py::arg("F"), py::arg("fields") = py::dict(),
        py::arg("ascii") = false,
        "Writes a mesh by extension (.ply .vtk .glb .obj .off .stl) with per-vertex fields, as "
        "`ramus param --out` does (geodesic, u, feature, branch, branch_u typed as there).");

    m.def(
        "write_param",
        [](const std::string& path, const PyParameterization& p) {
            const geometry::ParamFields fields = geometry::param_fields(p.param, p.tree);
            py::gil_scoped_release release;
            geometry::write_param_mesh(path, *p.mesh, fields);
        },
        py::arg("path"), py::arg("parameterization"),
        "Writes the cleaned mesh with G, U, the features and the tree's branch fields: the "
        "same file as `ramus param --out`.");

    m.def(
        "write_centerlines",
        [](const std::string& path, const PyParameterization& p) {
            const std::vector<geometry::RadiusPolyline> lines =
                geometry::centerline_polylines(p.tree);
            py::gil_scoped_release release;
            geometry::write_polylines_vtk(path, lines);
        },
        py::arg("path"), py::arg("parameterization"),
        "Writes the vessel tree's centre lines as VTK polydata (as `ramus param --centerlines`).");

    m.def(
        "parameterize",
        [](const DoubleArray& V, const IntArray& F, std::optional<long> root,
           const std::string& components, int threads, bool reusable) {
            if (threads < 0) {
                throw std::invalid_argument("threads must be 0 (the defaults) or more");
            }
            geometry::Mesh mesh = mesh_from(V, F);
            geometry::CleanOptions clean;
            clean.keep_topology = true; // parameterize takes it, as `ramus param`
            if (components == "all") {
                clean.components = geometry::ComponentSelection::all;
            } else if (components != "largest") {
                throw std::invalid_argument("components must be 'largest' or 'all'");
            }
            PyParameterization out;
            {
                py::gil_scoped_release release;
                // As `ramus param` does: the solver's temporaries stay on the (huge-page) heap
                // instead of faulting in again (process-wide; the docstring says so).
                geometry::prepare_process_heap(
                    geometry::pipeline_heap_bytes(static_cast<std::size_t>(mesh.F.rows())));
                const long input_vertices = static_cast<long>(mesh.V.rows());
                geometry::CleanReport report = geometry::clean_mesh(mesh, clean);
                geometry::ParameterizeOptions options;
                options.use_threads(threads);
                options.reusable = reusable;
                if (root) {
                    options.root =
                        geometry::cleaned_vertex_index(report, input_vertices, *root, "root");
                }
                out.param = geometry::parameterize(mesh, std::move(report.topology), options);
                out.tree = out.param.vessel_tree(mesh);
                out.mesh = std::make_shared<const geometry::Mesh>(std::move(mesh));
            }
            return out;
        },
        py::arg("V"), py::arg("F"), py::arg("root") = py::none(), py::arg("components") = "largest",
        py::arg("threads") = 0, py::arg("reusable") = true,
        "Cleans the mesh (welding, orientation, the largest component unless components='all') "
        "and parameterizes it as `ramus param` does: root detection (or `root`, an index into "
        "V), G, U, features, the vessel tree. threads: 0 the defaults, 1 everything on the calling "
        "thread (when the caller's own threads or processes fill the cores), N the sphere test "
        "on N; the results are the same. reusable=False: one use, as `ramus param` (the heat "
        "factorization is released during the solve and every other once U is solved: less memory "
        "and time; reroot() then raises ValueError). Like the command line, it tunes this "
        "process's malloc (freed memory is kept for reuse, on huge pages): the process keeps its "
        "peak heap.");

    m.def(
        "render",
        [](const DoubleArray& V, const IntArray& F, const DoubleArray& u, const std::string& style,
           std::pair<int, int> size, std::optional<std::tuple<float, float, float>> camera,
           std::optional<IntArray> branch) {
            geometry::Mesh mesh = mesh_from(V, F);
            if (u.ndim() != 1 || u.shape(0) != mesh.V.rows()) {
                throw geometry::InvalidInput("u needs one value per vertex");
            }
            mesh.vertex_fields["u"] = Eigen::Map<const Eigen::VectorXd>(u.data(), u.shape(0));
            if (branch) {
                if (branch->ndim() != 1 || branch->shape(0) != mesh.V.rows()) {
                    throw geometry::InvalidInput("branch needs one id per vertex");
                }
                Eigen::VectorXd b(mesh.V.rows());
                for (Eigen::Index i = 0; i < b.size(); ++i) {
                    b[i] = branch->data()[i];
                }
                mesh.vertex_fields["branch"] = b;
            }
            const auto [w, h] = size;
            if (w < 1 || h < 1 || w > 16384 || h > 16384) {
                throw std::invalid_argument("size must be within 1..16384 pixels each way");
            }
            const frame::StyleSettings settings =
                frame::make_style_settings({}, {{"style", style}});
            frame::FrameOptions options;
            options.width = static_cast<std::uint32_t>(w);
            options.height = static_cast<std::uint32_t>(h);
            if (camera) {
                options.camera.azimuth_deg = std::get<0>(*camera);
                options.camera.elevation_deg = std::get<1>(*camera);
                options.camera.distance = std::get<2>(*camera);
            }
            frame::RenderedFrame frame;
            {
                py::gil_scoped_release release;
                const std::vector<float> scalar =
                    frame::resolve_vertex_scalar(mesh, frame::style_scalar_spec(settings));
                options.vessel_radius = geometry::measure_mesh(mesh.V, mesh.F).radius;
                RenderDevice& device = render_device();
                const std::lock_guard lock(device.mutex);
                if (!device.context) {
                    if (!engine::vulkan_device_available()) {
                        throw engine::Error("no Vulkan device (install mesa-vulkan-drivers for "
                                            "lavapipe)");
                    }
                    device.context = std::make_unique<engine::Context>(engine::ContextConfig{});
                    device.renderer = std::make_unique<frame::FrameRenderer>(*device.context);
                }
                const engine::GpuMesh gpu = frame::upload_mesh(*device.context, mesh, "u");
                frame = device.renderer->render_styled(gpu, scalar, options, settings);
            }
            py::array_t<std::uint8_t> out({static_cast<py::ssize_t>(frame.height),
                                           static_cast<py::ssize_t>(frame.width), py::ssize_t(4)});
            std::copy(frame.rgba.begin(), frame.rgba.end(), out.mutable_data());
            return out;
        },
        py::arg("V"), py::arg("F"), py::arg("u"), py::arg("style") = "hatching",
        py::arg("size") = std::make_pair(1024, 768), py::arg("camera") = py::none(),
        py::arg("branch") = py::none(),
        "Renders the illustrative frame headless (lavapipe or a GPU) as a (h, w, 4) uint8 RGBA "
        "array. style: as `ramus render --style` (e.g. 'hatching,contour'); camera: (azimuth, "
        "elevation, distance) in degrees and mesh units (distance 0 frames the mesh); branch: "
        "per-vertex branch ids for the 'branches' style (Parameterization.tree()['branch']).");
}
