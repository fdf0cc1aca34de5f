#include "geometry/features/u_features.h"

#include "geometry/curvature/curvature.h"
#include "geometry/error.h"
#include "geometry/features/edge_length.h"
#include "geometry/mesh/topology.h"
#include "geometry/mesh/union_find.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ramus::geometry {

namespace {

// Clusters of features closer than max(R_a, R_b); a sweep over x keeps the pair search
// near-linear. `same_group` (optional, per vertex, −1 = none): features with the same id always
// merge, features with different ids never end up in one cluster (two boundary loops are two
// ends, however close: vessels clipped side by side). Pairs are joined nearest first, so a
// feature between two groups joins the nearer one.
std::vector<std::vector<int>> cluster(const Mesh& mesh, const std::vector<int>& features,
                                      const std::vector<double>& reach,
                                      const std::vector<int>* same_group = nullptr) {
    const std::size_t k = features.size();
    std::vector<std::size_t> order(k);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return mesh.V(features[a], 0) < mesh.V(features[b], 0);
    });
    const double max_reach = k > 0 ? *std::max_element(reach.begin(), reach.end()) : 0.0;
    std::vector<int> parent(k);
    std::iota(parent.begin(), parent.end(), 0);
    // Group id of each union-find root (−1: none yet).
    std::vector<int> group(k, -1);
    if (same_group != nullptr) {
        for (std::size_t i = 0; i < k; ++i) {
            group[i] = (*same_group)[static_cast<std::size_t>(features[i])];
        }
    }
    auto unite = [&](std::size_t a, std::size_t b) {
        const int ra = find_root(parent, static_cast<int>(a));
        const int rb = find_root(parent, static_cast<int>(b));
        const int ga = group[static_cast<std::size_t>(ra)];
        const int gb = group[static_cast<std::size_t>(rb)];
        if (ra == rb || (ga >= 0 && gb >= 0 && ga != gb)) {
            return;
        }
        const int keep = std::min(ra, rb);
        parent[static_cast<std::size_t>(std::max(ra, rb))] = keep;
        group[static_cast<std::size_t>(keep)] = std::max(ga, gb);
    };
    if (same_group != nullptr) {
        std::vector<int> first(features.empty() ? 0 : mesh.V.rows(), -1);
        for (std::size_t i = 0; i < k; ++i) {
            const int g = (*same_group)[static_cast<std::size_t>(features[i])];
            if (g >= 0) {
                int& f = first[static_cast<std::size_t>(g)];
                if (f < 0) {
                    f = static_cast<int>(i);
                } else {
                    unite(static_cast<std::size_t>(f), i);
                }
            }
        }
    }
    struct Pair {
        double d;
        std::size_t a, b;
    };
    std::vector<Pair> pairs;
    for (std::size_t i = 0; i < k; ++i) {
        const std::size_t a = order[i];
        for (std::size_t j = i + 1; j < k; ++j) {
            const std::size_t b = order[j];
            if (mesh.V(features[b], 0) - mesh.V(features[a], 0) > max_reach) {
                break;
            }
            const double d = (mesh.V.row(features[a]) - mesh.V.row(features[b])).norm();
            if (d <= std::max(reach[a], reach[b])) {
                pairs.push_back({d, std::min(a, b), std::max(a, b)});
            }
        }
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
        return x.d < y.d || (x.d == y.d && (x.a < y.a || (x.a == y.a && x.b < y.b)));
    });
    for (const Pair& p : pairs) {
        unite(p.a, p.b);
    }
    std::vector<std::vector<int>> groups;
    std::vector<int> group_of(k, -1);
    for (std::size_t i = 0; i < k; ++i) {
        const int root = find_root(parent, static_cast<int>(i));
        if (group_of[static_cast<std::size_t>(root)] < 0) {
            group_of[static_cast<std::size_t>(root)] = static_cast<int>(groups.size());
            groups.emplace_back();
        }
        groups[static_cast<std::size_t>(group_of[static_cast<std::size_t>(root)])].push_back(
            features[i]);
    }
    return groups;
}

} // namespace

UFeatures extract_u_features(const Mesh& mesh, const Eigen::VectorXd& U,
                             const UFeatureOptions& options) {
    if (mesh.V.rows() == 0 || mesh.F.rows() == 0) {
        throw InvalidInput("u features: mesh has no vertices or no triangles");
    }
    const Curvature k = compute_curvature(mesh.V, mesh.F);
    return extract_u_features(mesh, U, k.k_min.cwiseAbs().cwiseMax(k.k_max.cwiseAbs()), options);
}

UFeatures extract_u_features(const Mesh& mesh, const Eigen::VectorXd& U,
                             const Eigen::VectorXd& principal_curvature,
                             const UFeatureOptions& options) {
    const Topology topo(mesh.F, mesh.V.rows()); // throws InvalidInput for bad indices
    return extract_u_features(mesh, topo, U, principal_curvature, options);
}

UFeatures extract_u_features(const Mesh& mesh, const Topology& topo, const Eigen::VectorXd& U,
                             const Eigen::VectorXd& principal_curvature,
                             const UFeatureOptions& options) {
    const Eigen::Index n = mesh.V.rows();
    if (topo.vertex_count() != n || topo.face_count() != mesh.F.rows()) {
        throw InvalidInput("u features: the topology is not the mesh's");
    }
    if (n == 0 || mesh.F.rows() == 0) {
        throw InvalidInput("u features: mesh has no vertices or no triangles");
    }
    if (U.size() != n) {
        throw InvalidInput("u features: U has " + std::to_string(U.size()) + " values for " +
                           std::to_string(n) + " vertices");
    }
    if (principal_curvature.size() != n) {
        throw InvalidInput("u features: " + std::to_string(principal_curvature.size()) +
                           " curvature values for " + std::to_string(n) + " vertices");
    }
    if (!(options.cluster_radius >= 0.0) || !(options.curvature_neighbourhood > 0.0) ||
        !(options.source_exclusion >= 0.0) || !(options.rim_exclusion >= 0.0)) {
        throw InvalidInput("u features: invalid options");
    }
    // A closed fan: an interior manifold vertex, whose one-ring is cyclically ordered.
    auto closed_fan = [&](int v) {
        return topo.is_manifold_vertex(v) && !topo.is_boundary_vertex(v);
    };
    auto higher = [&](int j, int i) {
        // Symbolic perturbation: ties broken by index; +inf (unreached) counts as higher.
        const double uj = U[j];
        const double ui = U[i];
        return uj > ui || (uj == ui && j > i);
    };
    UFeatures out;
    for (Eigen::Index v = 0; v < n; ++v) {
        const int vi = static_cast<int>(v);
        if (!std::isfinite(U[v])) {
            continue;
        }
        const auto ring = topo.one_ring(vi);
        if (ring.size() < 2) {
            continue;
        }
        const bool closed = closed_fan(vi);
        bool any_higher = false;
        int changes = 0;
        for (std::size_t k = 0; k < ring.size(); ++k) {
            const bool h = higher(ring[k], vi);
            any_higher = any_higher || h;
            if (k + 1 < ring.size() || closed) {
                changes += h != higher(ring[(k + 1) % ring.size()], vi) ? 1 : 0;
            }
        }
        if (!any_higher) {
            out.maxima.push_back(vi);
        } else if (closed && changes >= 4) {
            out.saddles.push_back(vi);
        }
    }

    // Local tube radius per feature from the averaged mean curvature.
    const double edge = features_detail::mean_edge_length(mesh.V, topo);
    const double diagonal = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
    auto reach_of = [&](const std::vector<int>& features) {
        // Tube radius ≈ 1 / (10th percentile of the larger absolute principal curvature nearby):
        // around a tube, also in a junction's crotch, that curvature is 1/ρ whatever the
        // orientation.
        std::vector<double> reach;
        reach.reserve(features.size());
        std::vector<int> region;
        std::vector<double> values;
        std::vector<char> seen(static_cast<std::size_t>(n), 0);
        // Planar vertices (a flat cap's disc, |k| below that of a tube a quarter of the mesh
        // wide) say nothing about the tube: they are skipped, and the neighbourhood doubles
        // (up to 16×) until enough wall vertices are in it — a wide flat cap's centre is many
        // edges from its wall.
        const double kappa_floor = kPlanarCurvature / diagonal;
        for (const int v : features) {
            double hood = options.curvature_neighbourhood * edge;
            for (int grow = 0;; ++grow, hood *= 2.0) {
                region.assign(1, v);
                seen[static_cast<std::size_t>(v)] = 1;
                for (std::size_t q = 0; q < region.size(); ++q) {
                    const int a = region[q];
                    for (const int u : topo.one_ring(a)) {
                        if (seen[static_cast<std::size_t>(u)] == 0 &&
                            (mesh.V.row(u) - mesh.V.row(v)).norm() <= hood) {
                            seen[static_cast<std::size_t>(u)] = 1;
                            region.push_back(u);
                        }
                    }
                }
                values.clear();
                for (const int u : region) {
                    seen[static_cast<std::size_t>(u)] = 0;
                    const double k = principal_curvature[u];
                    if (k > kappa_floor) {
                        values.push_back(k);
                    }
                }
                if (values.size() >= std::max<std::size_t>(3, region.size() / 4) || grow == 4) {
                    break;
                }
            }
            if (values.empty()) {
                reach.push_back(0.25 * diagonal);
                continue;
            }
            // A low percentile: at a junction the widest tube there (the parent) sets the size.
            const std::size_t q = values.size() / 10;
            std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(q),
                             values.end());
            const double kappa = values[q];
            const double radius =
                kappa > 0.0 ? std::min(1.0 / kappa, 0.25 * diagonal) : 0.25 * diagonal;
            reach.push_back(radius);
        }
        return reach;
    };
    // Next to the source U has not yet passed any junction or tip: a maximum/saddle pair that
    // appears there (the far side of an open root loop) is dropped.
    const double u_min = [&] {
        double m = std::numeric_limits<double>::infinity();
        for (Eigen::Index v = 0; v < n; ++v) {
            if (std::isfinite(U[v])) {
                m = std::min(m, U[v]);
            }
        }
        return m;
    }();
    auto keep_far = [&](std::vector<int>& features, std::vector<double>* radii = nullptr) {
        // At U's minimum (the source set's plateau, U = 0 on a whole cap: the index perturbation
        // makes thousands of maxima and saddles there) the test below fails for any radius > 0:
        // drop those before measuring their tube radius, the costly part.
        if (options.source_exclusion > 0.0) {
            std::erase_if(features, [&](int v) { return U[v] <= u_min; });
        }
        std::vector<double> radius = reach_of(features);
        std::vector<int> kept;
        std::vector<double> reach;
        for (std::size_t i = 0; i < features.size(); ++i) {
            if (U[features[i]] - u_min >= options.source_exclusion * radius[i]) {
                kept.push_back(features[i]);
                reach.push_back(options.cluster_radius * radius[i]);
                if (radii != nullptr) {
                    radii->push_back(radius[i]);
                }
            }
        }
        features = std::move(kept);
        return reach;
    };
    std::vector<int> saddles = out.saddles;
    std::vector<int> maxima = out.maxima;
    std::vector<double> saddle_radius;
    const std::vector<double> saddle_reach = keep_far(saddles, &saddle_radius);
    std::vector<double> maximum_radius;
    const std::vector<double> maximum_reach = keep_far(maxima, &maximum_radius);
    // A saddle right at an open rim is the rim's doing, not a junction's: an oblique clip bends
    // the isolines into one next to the rim's highest point, and noise on the rim makes more (a
    // real junction lies a tube radius or more from any clip). A saddle is at a rim when nearer
    // to a boundary vertex than rim_exclusion × the local tube radius; a cluster whose
    // representative is at a rim is no branch point. (Rim saddles still cluster: dropping them
    // first would split a junction's cluster where one of them bridges it.)
    std::vector<char> at_rim(static_cast<std::size_t>(n), 0); // per vertex
    if (options.rim_exclusion > 0.0 && topo.boundary_edge_count() > 0) {
        std::vector<int> rim;
        for (Eigen::Index v = 0; v < n; ++v) {
            if (topo.is_boundary_vertex(static_cast<int>(v))) {
                rim.push_back(static_cast<int>(v));
            }
        }
        for (std::size_t j = 0; j < saddles.size(); ++j) {
            const double limit = options.rim_exclusion * saddle_radius[j];
            char& flag = at_rim[static_cast<std::size_t>(saddles[j])];
            for (std::size_t b = 0; flag == 0 && b < rim.size(); ++b) {
                flag = (mesh.V.row(rim[b]) - mesh.V.row(saddles[j])).norm() < limit ? 1 : 0;
            }
        }
    }
    std::vector<double> maximum_reach_kept, saddle_reach_kept;
    // Maxima on one boundary loop are the same (open) end.
    std::vector<int> loop_of(static_cast<std::size_t>(n), -1);
    {
        const auto& loops = topo.boundary_loops();
        for (std::size_t l = 0; l < loops.size(); ++l) {
            for (const int v : loops[l]) {
                loop_of[static_cast<std::size_t>(v)] = static_cast<int>(l);
            }
        }
    }
    // The loop through the source (where U is lowest: U(source) = 0, and the least-squares U dips
    // a little below it nearby) is the root's open end, where U starts: U grows along its rim
    // away from the source, and noise makes local maxima on the far side of the rim, farther
    // from the source than source_exclusion reaches on a wide inlet. None of them is an end.
    const int source_loop = [&] {
        int best = -1;
        for (Eigen::Index v = 0; v < n; ++v) {
            if (loop_of[static_cast<std::size_t>(v)] >= 0 && std::isfinite(U[v]) &&
                (best < 0 || U[v] < U[best])) {
                best = static_cast<int>(v);
            }
        }
        return best >= 0 && U[best] - u_min <= 2.0 * edge ? loop_of[static_cast<std::size_t>(best)]
                                                          : -1;
    }();
    // A maximum next to a saddle is one of a cancelling pair U's noise creates (a real tip lies
    // a branch length from any junction; a split tip is two maxima and a saddle between them).
    // Pairs are cancelled as in persistence: candidate (maximum, saddle) pairs within reach whose
    // U difference is below pair_persistence local radii (a short real branch rises further),
    // the least persistent first, each maximum and saddle in one pair at most; both of a pair
    // are dropped. Not a maximum on a boundary loop: the loop is a clipped
    // end whatever U does next to it (an oblique clip bends the isolines into a spurious saddle
    // there).
    {
        struct Pair {
            double persistence;
            std::size_t maximum, saddle;
        };
        std::vector<Pair> pairs;
        std::vector<char> drop(maxima.size(), 0), saddle_paired(saddles.size(), 0);
        for (std::size_t i = 0; i < maxima.size(); ++i) {
            const int loop = loop_of[static_cast<std::size_t>(maxima[i])];
            if (loop >= 0) {
                drop[i] = loop == source_loop ? 1 : 0;
                continue;
            }
            for (std::size_t j = 0; j < saddles.size(); ++j) {
                const double persistence = std::abs(U[maxima[i]] - U[saddles[j]]);
                if ((mesh.V.row(maxima[i]) - mesh.V.row(saddles[j])).norm() <=
                        std::max(maximum_reach[i], saddle_reach[j]) &&
                    persistence < options.pair_persistence * maximum_radius[i]) {
                    pairs.push_back({persistence, i, j});
                }
            }
        }
        std::sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) {
            return x.persistence < y.persistence ||
                   (x.persistence == y.persistence &&
                    (x.maximum < y.maximum || (x.maximum == y.maximum && x.saddle < y.saddle)));
        });
        for (const Pair& pr : pairs) {
            if (!drop[pr.maximum] && !saddle_paired[pr.saddle]) {
                drop[pr.maximum] = 1;
                saddle_paired[pr.saddle] = 1;
            }
        }
        // The unpaired features and their reach.
        auto unpaired = [](std::vector<int>& features, const std::vector<double>& reach,
                           const std::vector<char>& paired, std::vector<double>& kept_reach) {
            std::vector<int> kept;
            for (std::size_t i = 0; i < features.size(); ++i) {
                if (!paired[i]) {
                    kept.push_back(features[i]);
                    kept_reach.push_back(reach[i]);
                }
            }
            features = std::move(kept);
        };
        unpaired(maxima, maximum_reach, drop, maximum_reach_kept);
        unpaired(saddles, saddle_reach, saddle_paired, saddle_reach_kept);
    }
    for (const auto& group : cluster(mesh, saddles, saddle_reach_kept)) {
        Eigen::RowVector3d centroid = Eigen::RowVector3d::Zero();
        for (const int v : group) {
            centroid += mesh.V.row(v);
        }
        centroid /= static_cast<double>(group.size());
        int best = group.front();
        for (const int v : group) {
            if ((mesh.V.row(v) - centroid).squaredNorm() <
                (mesh.V.row(best) - centroid).squaredNorm()) {
                best = v;
            }
        }
        if (at_rim[static_cast<std::size_t>(best)] == 0) {
            out.branch_points.push_back(best);
        }
    }
    for (const auto& group : cluster(mesh, maxima, maximum_reach_kept, &loop_of)) {
        int best = group.front();
        for (const int v : group) {
            if (U[v] > U[best]) {
                best = v;
            }
        }
        out.endpoints.push_back(best);
    }
    std::sort(out.branch_points.begin(), out.branch_points.end());
    std::sort(out.endpoints.begin(), out.endpoints.end());
    return out;
}

} // namespace ramus::geometry
