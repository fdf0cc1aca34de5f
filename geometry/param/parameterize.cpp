#include "geometry/param/parameterize.h"

#include "geometry/error.h"
#include "geometry/features/u_features.h"
#include "geometry/mesh/topology.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <limits>
#include <memory>
#include <mutex>

namespace ramus::geometry {

using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

} // namespace

struct Parameterization::Component {
    Mesh part;                // the component alone (the whole mesh when there is one)
    std::vector<int> to_mesh; // part vertex -> mesh vertex (empty: identity)
    std::unique_ptr<UCoordinateSolver> solver;
    int to_global(int v) const { return to_mesh.empty() ? v : to_mesh[std::size_t(v)]; }
};

struct Parameterization::Shared {
    Eigen::MatrixX3i F;
    Eigen::Index vertex_count = 0;
    Eigen::VectorXi vertex_component;
    std::vector<int> to_part; // mesh vertex -> its index in its component
    std::vector<Component> components;

    /// The mesh's Topology for the features, U's critical points and the vessel tree (one build
    /// instead of one per stage: ~0.1–0.3 s each at 878k triangles). Built on first use, after
    /// the factorizations, so it does not add to their peak memory.
    const Topology& topology() const {
        std::call_once(topology_once,
                       [this] { topology_ = std::make_unique<Topology>(F, vertex_count); });
        return *topology_;
    }

private:
    mutable std::once_flag topology_once;
    mutable std::unique_ptr<const Topology> topology_;
};

int Parameterization::component_of(int vertex) const {
    if (!shared_ || vertex < 0 || vertex >= shared_->vertex_count) {
        throw InvalidInput("vertex " + std::to_string(vertex) + " out of range (the mesh has " +
                           std::to_string(shared_ ? shared_->vertex_count : 0) + " vertices)");
    }
    return shared_->vertex_component[vertex];
}

const UCoordinateSolver& Parameterization::solver(int component) const {
    if (!shared_ || component < 0 || component >= int(shared_->components.size())) {
        throw InvalidInput("component " + std::to_string(component) + " out of range");
    }
    return *shared_->components[std::size_t(component)].solver;
}

void Parameterization::update_features() {
    const auto t0 = Clock::now();
    feature_endpoints.clear();
    branch_points.clear();
    for (const Component& c : shared_->components) {
        Eigen::VectorXd u(c.part.V.rows());
        for (Eigen::Index v = 0; v < u.size(); ++v) {
            u[v] = U[c.to_global(int(v))];
        }
        // One component: its part is the mesh, whose Topology the tree will use too.
        const UFeatures f = shared_->components.size() == 1
                                ? extract_u_features(c.part, shared_->topology(), u,
                                                     c.solver->principal_curvature())
                                : extract_u_features(c.part, u, c.solver->principal_curvature());
        for (int v : f.endpoints) {
            feature_endpoints.push_back(c.to_global(v));
        }
        for (int v : f.branch_points) {
            branch_points.push_back(c.to_global(v));
        }
    }
    std::sort(feature_endpoints.begin(), feature_endpoints.end());
    std::sort(branch_points.begin(), branch_points.end());
    critical = count_critical_points(shared_->topology(), U);
    feature.assign(std::size_t(shared_->vertex_count), std::uint8_t(Feature::none));
    for (int v : feature_endpoints) {
        feature[std::size_t(v)] = std::uint8_t(Feature::end_point);
    }
    for (int v : branch_points) {
        feature[std::size_t(v)] = std::uint8_t(Feature::branch_point);
    }
    for (int v : roots) {
        feature[std::size_t(v)] = std::uint8_t(Feature::root);
    }
    timings.features = ms_since(t0);
}

ParamFields param_fields(const Parameterization& p, const VesselTree& tree) {
    ParamFields fields;
    fields.geodesic = p.G;
    fields.u = p.U;
    fields.feature = p.feature;
    fields.branch = tree.branch;
    fields.branch_u = tree.branch_u;
    return fields;
}

VesselTree Parameterization::vessel_tree(const Mesh& mesh, const VesselTreeOptions& options) const {
    if (!shared_ || mesh.V.rows() != shared_->vertex_count || mesh.F.rows() != shared_->F.rows()) {
        throw InvalidInput("vessel tree: the mesh is not the one parameterized");
    }
    Eigen::VectorXd curvature(shared_->vertex_count);
    for (const Component& c : shared_->components) {
        const Eigen::VectorXd& k = c.solver->principal_curvature();
        for (Eigen::Index v = 0; v < k.size(); ++v) {
            curvature[c.to_global(int(v))] = k[v];
        }
    }
    return extract_vessel_tree(mesh, shared_->topology(), U, roots, source_set, curvature, options);
}

Parameterization Parameterization::reroot(int vertex, bool features) const {
    if (!reusable_) {
        throw InvalidInput("reroot: this parameterization was made for one use "
                           "(ParameterizeOptions::reusable = false)");
    }
    const auto t0 = Clock::now();
    const int c = component_of(vertex);
    Parameterization out = *this;
    const Component& comp = shared_->components[std::size_t(c)];
    const UResult u = comp.solver->solve(shared_->to_part[std::size_t(vertex)]);
    for (Eigen::Index v = 0; v < comp.part.V.rows(); ++v) {
        const int g = comp.to_global(int(v));
        out.G[g] = u.G[v];
        out.U[g] = u.U[v];
    }
    out.roots[std::size_t(c)] = vertex;
    out.root = vertex;
    out.root_source = "user";
    out.source_kind = "vertex";
    out.source_set.clear();
    out.timings = {};
    out.timings.geodesic = u.timings.geodesic;
    out.timings.curvature = u.timings.curvature;
    out.timings.field = u.timings.field;
    out.timings.poisson = u.timings.poisson;
    if (features) {
        out.update_features();
    }
    out.timings.total = ms_since(t0);
    return out;
}

Parameterization parameterize(const Mesh& mesh, const ParameterizeOptions& options,
                              const ParameterizeProgress& progress) {
    return parameterize(mesh, nullptr, options, progress);
}

Parameterization parameterize(const Mesh& mesh, std::shared_ptr<const Topology> given,
                              const ParameterizeOptions& options,
                              const ParameterizeProgress& progress) {
    const auto t_start = Clock::now();
    const Eigen::Index n = mesh.V.rows();
    if (n == 0 || mesh.F.rows() == 0) {
        throw InvalidInput("parameterize: the mesh is empty");
    }
    if (options.root && (*options.root < 0 || *options.root >= n)) {
        throw InvalidInput("root vertex " + std::to_string(*options.root) +
                           " is out of range (the mesh has " + std::to_string(n) + " vertices)");
    }
    const auto report = [&](std::string_view stage, float fraction) {
        if (progress) {
            progress(stage, fraction);
        }
    };
    auto shared = std::make_shared<Parameterization::Shared>();
    shared->F = mesh.F;
    shared->vertex_count = n;
    // Freed once the roots are found (~75 MB at 878k triangles); root detection on a
    // one-component mesh takes it instead of building its own.
    std::shared_ptr<const Topology> topology =
        given && given->describes(mesh.F, n)
            ? std::move(given)
            : std::make_shared<const Topology>(mesh.F, n); // throws for bad indices
    given.reset();
    const int count = topology->component_count();
    shared->vertex_component = topology->vertex_components();
    const Eigen::VectorXi& fcomp = topology->face_components();
    shared->to_part.assign(std::size_t(n), -1);
    shared->components.resize(std::size_t(count));
    if (count == 1) {
        shared->components[0].part.V = mesh.V;
        shared->components[0].part.F = mesh.F;
        for (Eigen::Index v = 0; v < n; ++v) {
            shared->to_part[std::size_t(v)] = int(v);
        }
    } else {
        std::vector<Eigen::Index> faces(std::size_t(count), 0);
        for (Eigen::Index v = 0; v < n; ++v) {
            auto& c = shared->components[std::size_t(shared->vertex_component[v])];
            shared->to_part[std::size_t(v)] = int(c.to_mesh.size());
            c.to_mesh.push_back(int(v));
        }
        for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
            ++faces[std::size_t(fcomp[f])];
        }
        std::vector<Eigen::Index> next(std::size_t(count), 0);
        for (int c = 0; c < count; ++c) {
            auto& comp = shared->components[std::size_t(c)];
            comp.part.V.resize(Eigen::Index(comp.to_mesh.size()), 3);
            for (std::size_t i = 0; i < comp.to_mesh.size(); ++i) {
                comp.part.V.row(Eigen::Index(i)) = mesh.V.row(comp.to_mesh[i]);
            }
            comp.part.F.resize(faces[std::size_t(c)], 3);
        }
        for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
            auto& comp = shared->components[std::size_t(fcomp[f])];
            comp.part.F.row(next[std::size_t(fcomp[f])]++)
                << shared->to_part[std::size_t(mesh.F(f, 0))],
                shared->to_part[std::size_t(mesh.F(f, 1))],
                shared->to_part[std::size_t(mesh.F(f, 2))];
        }
    }

    // Each component's boundary loops in its own indices: its solver's rims, without a Topology
    // of its own.
    std::vector<std::vector<std::vector<int>>> loops(static_cast<std::size_t>(count));
    for (const std::vector<int>& loop : topology->boundary_loops()) {
        if (loop.empty()) {
            continue;
        }
        auto& mine = loops[std::size_t(shared->vertex_component[loop.front()])];
        mine.emplace_back();
        for (const int v : loop) {
            mine.back().push_back(shared->to_part[std::size_t(v)]);
        }
    }

    Parameterization p;
    p.G = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
    p.U = p.G;
    const int user_component = options.root ? shared->vertex_component[*options.root] : -1;
    const int primary = user_component >= 0 ? user_component : 0;
    for (int c = 0; c < count; ++c) {
        Parameterization::Component& comp = shared->components[std::size_t(c)];
        const float base = float(c) / float(count), span = 1.0f / float(count);
        int root = -1;
        std::string source = "auto";
        std::vector<int> source_set;
        std::string set_kind = "vertex";
        // The operators, the ordering, the heat factorization and the curvature depend on the
        // mesh alone: they are built beside root detection (mostly one thread: the proxy's
        // simplification, the contraction), and the Poisson matrix the source needs is
        // factorized by the first solve.
        std::future<std::unique_ptr<UCoordinateSolver>> early_solver;
        if (c == user_component) {
            root = shared->to_part[std::size_t(*options.root)];
            source = "user";
        } else {
            if (options.u.parallel) {
                UOptions early = options.u;
                early.boundary_loops = loops[std::size_t(c)];
                early.heat.defer_source_factorizations = true;
                early.heat.keep_heat_factorization = options.reusable;
                early_solver = std::async(std::launch::async, [&part = comp.part, early] {
                    return std::make_unique<UCoordinateSolver>(part, early);
                });
            }
            report("root detection", base);
            const RootDetection detection =
                count == 1 ? detect_root(comp.part, *topology, options.root_detection)
                           : detect_root(comp.part, options.root_detection);
            p.timings.contraction += detection.timings.contraction_ms;
            p.timings.sphere_test += detection.timings.sphere_test_ms;
            p.timings.root_curvature += detection.timings.curvature_ms;
            p.timings.root_proxy += detection.timings.proxy_ms;
            p.root_proxy_triangles += detection.proxy_triangles;
            for (const Endpoint& e : detection.endpoints) {
                p.endpoints.push_back(comp.to_global(e.vertex));
            }
            root = detection.root_vertex;
            if (detection.root >= 0) {
                // A clipped root is its whole rim or cap (U's zero, G's source).
                const Endpoint& end = detection.endpoints[std::size_t(detection.root)];
                if ((end.kind == EndpointKind::loop || end.kind == EndpointKind::flat_cap) &&
                    end.vertices.size() > 1) {
                    source_set = end.vertices;
                    set_kind = end.kind == EndpointKind::loop ? "loop" : "cap";
                }
            }
            if (root < 0) {
                // The one fallback rule: the vertex farthest from the vertex centroid.
                Eigen::Index far = 0;
                (comp.part.V.rowwise() - comp.part.V.colwise().mean())
                    .rowwise()
                    .squaredNorm()
                    .maxCoeff(&far);
                root = int(far);
                p.fallback_roots.push_back(comp.to_global(root));
                source = "fallback";
            }
        }
        if (c == primary) {
            p.root = comp.to_global(root);
            p.root_source = source;
            p.source_kind = set_kind;
            for (const int v : source_set) {
                p.source_set.push_back(comp.to_global(v));
            }
        }
        topology.reset();
        report("factorizing", base + 0.45f * span);
        if (early_solver.valid()) {
            comp.solver = early_solver.get();
        } else {
            UOptions u_options = options.u;
            u_options.boundary_loops = std::move(loops[std::size_t(c)]);
            u_options.heat.source_set = source_set;
            u_options.heat.keep_heat_factorization = options.reusable;
            comp.solver = std::make_unique<UCoordinateSolver>(comp.part, u_options);
        }
        report("solving U", base + 0.85f * span);
        const UResult u =
            source_set.empty() ? comp.solver->solve(root) : comp.solver->solve(source_set);
        if (!options.reusable) {
            // One use: what the features, the tree and the caller's outputs allocate next can
            // take the factors' memory (~0.5 GB at 1.3M triangles) instead of growing the heap.
            comp.solver->release_factorizations();
        }
        for (Eigen::Index v = 0; v < comp.part.V.rows(); ++v) {
            const int g = comp.to_global(int(v));
            p.G[g] = u.G[v];
            p.U[g] = u.U[v];
        }
        p.roots.push_back(comp.to_global(root));
        p.timings.geodesic += u.timings.geodesic + comp.solver->setup_timings().geodesic;
        p.timings.curvature += u.timings.curvature + comp.solver->setup_timings().curvature;
        p.timings.field += u.timings.field;
        p.timings.poisson += u.timings.poisson;
    }
    p.shared_ = std::move(shared);
    p.reusable_ = options.reusable;
    if (options.features) {
        report("features", 0.95f);
        p.update_features();
    } else {
        p.feature.assign(std::size_t(n), std::uint8_t(Feature::none));
        for (int v : p.roots) {
            p.feature[std::size_t(v)] = std::uint8_t(Feature::root);
        }
    }
    p.timings.total = ms_since(t_start);
    report("ready", 1.0f);
    return p;
}

} // namespace ramus::geometry
