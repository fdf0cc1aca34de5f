#include "geometry/features/flat_caps.h"

#include "geometry/error.h"
#include "geometry/features/edge_length.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace ramus::geometry {

namespace {

void validate(const FlatCapOptions& o) {
    if (!(o.plane_tolerance > 0.0 && o.plane_tolerance < 1.0) ||
        !(o.min_rim_angle_deg >= 0.0 && o.min_rim_angle_deg <= 90.0) ||
        !(o.min_disc_fill >= 0.0 && o.min_disc_fill <= 1.0) || o.min_rim_vertices < 3 ||
        o.min_faces < 1 || !(o.crease_reach >= 0.0 && o.crease_reach <= 100.0) ||
        !(o.crease_size >= 0.0 && o.crease_size <= 1.0)) {
        throw InvalidInput("flat caps: invalid options");
    }
}

// The rim of a face region as one ordered loop; empty when the rim is not a single closed loop
// or the region touches a mesh boundary / non-manifold edge.
std::vector<int> region_rim(const Topology& topo, const std::vector<int>& faces,
                            const std::vector<int>& region_of, int region,
                            std::vector<int>& rim_edges) {
    rim_edges.clear();
    const FaceMatrix& FE = topo.face_edges();
    for (const int f : faces) {
        for (int k = 0; k < 3; ++k) {
            const int e = FE(f, k);
            if (e < 0) {
                return {};
            }
            const auto ef = topo.edge_faces(e);
            if (ef.size() != 2) {
                return {};
            }
            const int other = ef[0] == f ? ef[1] : ef[0];
            if (region_of[static_cast<std::size_t>(other)] != region) {
                rim_edges.push_back(e);
            }
        }
    }
    if (rim_edges.size() < 3) {
        return {};
    }
    std::unordered_map<int, std::pair<int, int>> next; // vertex -> its two rim neighbours
    const Eigen::MatrixX2i& E = topo.edges();
    auto link = [&](int a, int b) {
        auto [it, fresh] = next.try_emplace(a, b, -1);
        if (fresh) {
            return true;
        }
        if (it->second.second >= 0) {
            return false; // a rim vertex on more than two rim edges: not a simple loop
        }
        it->second.second = b;
        return true;
    };
    for (const int e : rim_edges) {
        if (!link(E(e, 0), E(e, 1)) || !link(E(e, 1), E(e, 0))) {
            return {};
        }
    }
    std::vector<int> loop;
    const int start = E(rim_edges.front(), 0);
    int prev = -1;
    int cur = start;
    do {
        const auto it = next.find(cur);
        if (it == next.end() || it->second.second < 0) {
            return {};
        }
        loop.push_back(cur);
        const int step = it->second.first != prev ? it->second.first : it->second.second;
        prev = cur;
        cur = step;
    } while (cur != start && loop.size() <= rim_edges.size());
    if (loop.size() != rim_edges.size()) {
        return {}; // several loops (a region with a hole, or two discs touching)
    }
    return loop;
}

} // namespace

std::vector<FlatCap> find_flat_caps(const Mesh& mesh, const Topology& topo,
                                    const FlatCapOptions& options) {
    validate(options);
    const Eigen::Index nf = mesh.F.rows();
    if (topo.face_count() != nf || topo.vertex_count() != mesh.V.rows()) {
        throw InvalidInput("flat caps: topology does not belong to the mesh");
    }
    std::vector<FlatCap> caps;
    if (nf == 0) {
        return caps;
    }
    const double tol = options.plane_tolerance * features_detail::mean_edge_length(mesh.V, topo);

    std::vector<Eigen::Vector3d> vector_area(static_cast<std::size_t>(nf));
    std::vector<double> area(static_cast<std::size_t>(nf));
    std::vector<char> well_shaped(static_cast<std::size_t>(nf)); // a reliable plane to seed from
    for (Eigen::Index f = 0; f < nf; ++f) {
        const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
        const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose();
        const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose();
        vector_area[static_cast<std::size_t>(f)] = 0.5 * (b - a).cross(c - a);
        area[static_cast<std::size_t>(f)] = vector_area[static_cast<std::size_t>(f)].norm();
        // Shape quality 4·sqrt(3)·A / Σ|e|² (1 equilateral, → 0 for needles).
        const double q = 4.0 * std::sqrt(3.0) * area[static_cast<std::size_t>(f)] /
                         ((b - a).squaredNorm() + (c - b).squaredNorm() + (a - c).squaredNorm());
        well_shaped[static_cast<std::size_t>(f)] = q >= 0.3 ? 1 : 0;
    }
    // 1. Maximal coplanar regions grown from seeds in face order (memory order: a sort by area
    //    made this pass 3x slower through cache misses), the plane refitted as faces join.
    struct Plane {
        Eigen::Vector3d sum_n = Eigen::Vector3d::Zero(); // orientation-aligned vector area
        Eigen::Vector3d sum_c = Eigen::Vector3d::Zero(); // area-weighted centroid sum
        double sum_a = 0.0;
        void add(const Eigen::Vector3d& vector_area, double a, const Eigen::Vector3d& centroid) {
            sum_n += vector_area.dot(sum_n) >= 0.0 ? vector_area : Eigen::Vector3d(-vector_area);
            sum_a += a;
            sum_c += a * centroid;
        }
        [[nodiscard]] Eigen::Vector3d normal() const { return sum_n.normalized(); }
        [[nodiscard]] Eigen::Vector3d centre() const { return sum_c / sum_a; }
    };
    auto face_centroid = [&](int f) {
        return Eigen::Vector3d(
            (mesh.V.row(mesh.F(f, 0)) + mesh.V.row(mesh.F(f, 1)) + mesh.V.row(mesh.F(f, 2)))
                .transpose() /
            3.0);
    };
    std::vector<int> region_of(static_cast<std::size_t>(nf), -1);
    std::vector<int> tested(static_cast<std::size_t>(nf), -1); // last region that tested a face
    std::vector<Plane> planes;
    const FaceMatrix& FE = topo.face_edges();
    std::vector<int> grown;
    for (int pass = 0, seed = 0; pass < 2;
         seed = (seed + 1) % static_cast<int>(nf), pass += seed == 0 ? 1 : 0) {
        // Well-shaped seeds first (a needle's plane is tilted by rounding), then the rest.
        if (region_of[static_cast<std::size_t>(seed)] >= 0 ||
            !(area[static_cast<std::size_t>(seed)] > 0.0) ||
            (pass == 0 && well_shaped[static_cast<std::size_t>(seed)] == 0)) {
            continue;
        }
        const int region = static_cast<int>(planes.size());
        Plane plane;
        plane.add(vector_area[static_cast<std::size_t>(seed)], area[static_cast<std::size_t>(seed)],
                  face_centroid(seed));
        grown.assign(1, seed);
        region_of[static_cast<std::size_t>(seed)] = region;
        tested[static_cast<std::size_t>(seed)] = region;
        for (std::size_t q = 0; q < grown.size(); ++q) {
            const int f = grown[q];
            for (int k = 0; k < 3; ++k) {
                const int e = FE(f, k);
                if (e < 0 || topo.edge_faces(e).size() != 2) {
                    continue;
                }
                const auto ef = topo.edge_faces(e);
                const int g = ef[0] == f ? ef[1] : ef[0];
                if (region_of[static_cast<std::size_t>(g)] >= 0 ||
                    tested[static_cast<std::size_t>(g)] == region ||
                    !(area[static_cast<std::size_t>(g)] > 0.0)) {
                    continue;
                }
                tested[static_cast<std::size_t>(g)] = region;
                const Eigen::Vector3d n = plane.normal();
                const Eigen::Vector3d c = plane.centre();
                bool coplanar = true;
                for (int m = 0; coplanar && m < 3; ++m) {
                    coplanar = std::abs((mesh.V.row(mesh.F(g, m)).transpose() - c).dot(n)) <= tol;
                }
                if (coplanar) {
                    region_of[static_cast<std::size_t>(g)] = region;
                    grown.push_back(g);
                    plane.add(vector_area[static_cast<std::size_t>(g)],
                              area[static_cast<std::size_t>(g)], face_centroid(g));
                }
            }
        }
        planes.push_back(plane);
    }
    // 2. Growth order can split one plane (a fan of needles tilts the first fit): adjacent
    //    regions on the same plane are joined.
    std::vector<int> parent(planes.size());
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int x) {
        while (parent[static_cast<std::size_t>(x)] != x) {
            x = parent[static_cast<std::size_t>(x)] =
                parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
        }
        return x;
    };
    const double same_normal = std::cos(5.0 * M_PI / 180.0);
    for (int e = 0; e < topo.edge_count(); ++e) {
        const auto ef = topo.edge_faces(e);
        if (ef.size() != 2) {
            continue;
        }
        const int r1 = region_of[static_cast<std::size_t>(ef[0])];
        const int r2 = region_of[static_cast<std::size_t>(ef[1])];
        if (r1 < 0 || r2 < 0 || find(r1) == find(r2)) {
            continue;
        }
        const Plane& p1 = planes[static_cast<std::size_t>(r1)];
        const Plane& p2 = planes[static_cast<std::size_t>(r2)];
        const Eigen::Vector3d n1 = p1.normal();
        const Eigen::Vector3d n2 = p2.normal();
        if (std::abs(n1.dot(n2)) >= same_normal &&
            std::abs((p2.centre() - p1.centre()).dot(n1)) <= 5.0 * tol &&
            std::abs((p1.centre() - p2.centre()).dot(n2)) <= 5.0 * tol) {
            parent[static_cast<std::size_t>(std::max(find(r1), find(r2)))] =
                std::min(find(r1), find(r2));
        }
    }
    std::vector<std::vector<int>> groups(planes.size());
    for (Eigen::Index f = 0; f < nf; ++f) {
        const int r = region_of[static_cast<std::size_t>(f)];
        if (r >= 0) {
            const int root = find(r);
            region_of[static_cast<std::size_t>(f)] = root;
            groups[static_cast<std::size_t>(root)].push_back(static_cast<int>(f));
        }
    }
    // 3. The cap tests.
    std::vector<int> rim_edges;
    for (std::size_t g = 0; g < groups.size(); ++g) {
        const std::vector<int>& faces = groups[g];
        const int this_region = static_cast<int>(g);
        if (faces.empty() || static_cast<int>(faces.size()) < options.min_faces) {
            continue;
        }
        std::vector<int> rim = region_rim(topo, faces, region_of, this_region, rim_edges);
        if (static_cast<int>(rim.size()) < options.min_rim_vertices) {
            continue;
        }
        Plane sum;
        for (const int f : faces) {
            sum.add(vector_area[static_cast<std::size_t>(f)], area[static_cast<std::size_t>(f)],
                    face_centroid(f));
        }
        const Eigen::Vector3d sum_n = sum.sum_n;
        const double sum_a = sum.sum_a;
        FlatCap cap;
        cap.normal = sum_n.normalized();
        cap.area = sum_a;
        double length = 0.0;
        for (std::size_t i = 0; i < rim.size(); ++i) {
            const Eigen::Vector3d a = mesh.V.row(rim[i]).transpose();
            const Eigen::Vector3d b = mesh.V.row(rim[(i + 1) % rim.size()]).transpose();
            const double l = (b - a).norm();
            cap.centroid += 0.5 * l * (a + b);
            length += l;
        }
        if (!(length > 0.0)) {
            continue;
        }
        cap.centroid /= length;
        for (const int v : rim) {
            cap.radius += (mesh.V.row(v).transpose() - cap.centroid).norm();
        }
        cap.radius /= static_cast<double>(rim.size());
        if (!(cap.area >= options.min_disc_fill * M_PI * cap.radius * cap.radius)) {
            continue;
        }
        // Sharpness: the faces just outside the rim against the cap plane.
        std::vector<double> angles;
        angles.reserve(rim_edges.size());
        for (const int e : rim_edges) {
            const auto ef = topo.edge_faces(e);
            const int outside =
                region_of[static_cast<std::size_t>(ef[0])] == this_region ? ef[1] : ef[0];
            const double a = area[static_cast<std::size_t>(outside)];
            if (!(a > 0.0)) {
                continue;
            }
            const double cosine = std::min(
                1.0, std::abs(vector_area[static_cast<std::size_t>(outside)].dot(cap.normal)) / a);
            angles.push_back(std::acos(cosine) * 180.0 / M_PI);
        }
        if (angles.empty()) {
            continue;
        }
        std::nth_element(angles.begin(), angles.begin() + static_cast<long>(angles.size() / 2),
                         angles.end());
        cap.rim_angle_deg = angles[angles.size() / 2];
        if (cap.rim_angle_deg < options.min_rim_angle_deg) {
            continue;
        }
        cap.rim = std::move(rim);
        for (const int f : faces) {
            for (int k = 0; k < 3; ++k) {
                cap.vertices.push_back(mesh.F(f, k));
            }
        }
        std::sort(cap.vertices.begin(), cap.vertices.end());
        cap.vertices.erase(std::unique(cap.vertices.begin(), cap.vertices.end()),
                           cap.vertices.end());
        cap.faces = faces; // ascending: collected in face order
        caps.push_back(std::move(cap));
    }
    // 4. A small planar patch next to a much larger cap's rim is a crease at that end (e.g. where a
    //    side branch leaves right behind an inlet), not an end of its own: no vessel can leave
    //    through it within a few of its radii of the other end.
    std::stable_sort(caps.begin(), caps.end(),
                     [](const FlatCap& a, const FlatCap& b) { return a.radius > b.radius; });
    std::vector<FlatCap> kept;
    for (FlatCap& cap : caps) {
        bool crease = false;
        for (const FlatCap& big : kept) {
            if (!(cap.radius < options.crease_size * big.radius)) {
                continue;
            }
            for (std::size_t i = 0; !crease && i < big.rim.size(); ++i) {
                crease = (mesh.V.row(big.rim[i]).transpose() - cap.centroid).norm() <
                         options.crease_reach * cap.radius;
            }
        }
        if (!crease) {
            kept.push_back(std::move(cap));
        }
    }
    return kept;
}

} // namespace ramus::geometry
