#include "geometry/mesh/clean.h"

#include "geometry/error.h"
#include "geometry/mesh/split_non_manifold.h"
#include "geometry/mesh/topology.h"
#include "geometry/mesh/validate_mesh.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstring>
#include <memory>
#include <numeric>
#include <sstream>
#include <vector>

namespace ramus::geometry {

namespace {

// Row-major copies: each triangle's or point's three values in one cache line.
using RowPoints = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct Key3 {
    std::array<std::int64_t, 3> v;
    bool operator==(const Key3&) const = default;
};

std::uint64_t hash_key(const Key3& k) {
    std::uint64_t h = 0x9e3779b97f4a7c15ull;
    for (const std::int64_t x : k.v) {
        h ^= static_cast<std::uint64_t>(x);
        h *= 0xff51afd7ed558ccdull;
        h ^= h >> 33;
    }
    return h;
}

// Open-addressing hash table Key3 -> int (no per-entry allocation; the weld runs once per
// vertex with one or a few probes each).
class CellTable {
public:
    explicit CellTable(std::size_t expected) {
        std::size_t capacity = 16;
        while (capacity < 2 * expected) {
            capacity *= 2;
        }
        keys_.resize(capacity);
        values_.assign(capacity, -1);
        mask_ = capacity - 1;
    }
    /// The value slot for `key`, or nullptr when absent.
    int* find(const Key3& key) {
        for (std::size_t i = hash_key(key) & mask_;; i = (i + 1) & mask_) {
            if (values_[i] < 0) {
                return nullptr;
            }
            if (keys_[i] == key) {
                return &values_[i];
            }
        }
    }
    /// The value slot for `key`, inserting `value` when absent; `inserted` tells which.
    int* emplace(const Key3& key, int value, bool& inserted) {
        for (std::size_t i = hash_key(key) & mask_;; i = (i + 1) & mask_) {
            if (values_[i] < 0) {
                keys_[i] = key;
                values_[i] = value;
                inserted = true;
                return &values_[i];
            }
            if (keys_[i] == key) {
                inserted = false;
                return &values_[i];
            }
        }
    }

private:
    std::vector<Key3> keys_;
    std::vector<int> values_;
    std::size_t mask_ = 0;
};

// Maps every vertex to the lowest-index earlier vertex within `distance` (greedy, in index
// order), or to itself. Grid cells are 16·distance wide, so a neighbour cell is probed only
// along axes where the point lies within `distance` of the cell's face (about 1.4 probes per
// vertex on average).
std::vector<int> weld_map(const RowPoints& V, double distance) {
    const auto nv = static_cast<std::size_t>(V.rows());
    std::vector<int> target(nv);
    for (std::size_t i = 0; i < nv; ++i) {
        target[i] = static_cast<int>(i);
    }
    if (distance < 0.0) {
        return target;
    }
    CellTable table(nv);
    if (distance == 0.0) {
        for (std::size_t i = 0; i < nv; ++i) {
            Key3 key{};
            for (int k = 0; k < 3; ++k) {
                const double x = V(static_cast<Eigen::Index>(i), k) + 0.0; // -0 -> +0
                std::memcpy(&key.v[static_cast<std::size_t>(k)], &x, sizeof x);
            }
            bool inserted = false;
            target[i] = *table.emplace(key, static_cast<int>(i), inserted);
        }
        return target;
    }
    std::vector<int> next(nv, -1); // chain of representatives in the same cell
    const double cell = 16.0 * distance;
    const double d2 = distance * distance;
    // Cells counted from the bounding-box corner, so indices stay small wherever the mesh sits.
    const Eigen::RowVector3d low = V.colwise().minCoeff();
    for (std::size_t i = 0; i < nv; ++i) {
        const Eigen::RowVector3d p = V.row(static_cast<Eigen::Index>(i));
        Key3 base{};
        std::array<int, 3> side{};
        for (int k = 0; k < 3; ++k) {
            const double f = std::min(std::floor((p[k] - low[k]) / cell), 1e18);
            base.v[static_cast<std::size_t>(k)] = static_cast<std::int64_t>(f);
            const double offset = (p[k] - low[k]) - f * cell;
            side[static_cast<std::size_t>(k)] =
                offset <= distance ? -1 : (offset >= cell - distance ? 1 : 0);
        }
        int best = -1;
        for (int corner = 0; corner < 8; ++corner) {
            Key3 key = base;
            bool valid = true;
            for (int k = 0; k < 3; ++k) {
                if (corner & (1 << k)) {
                    valid = valid && side[static_cast<std::size_t>(k)] != 0;
                    key.v[static_cast<std::size_t>(k)] += side[static_cast<std::size_t>(k)];
                }
            }
            if (!valid) {
                continue;
            }
            const int* head = table.find(key);
            for (int j = head != nullptr ? *head : -1; j >= 0;
                 j = next[static_cast<std::size_t>(j)]) {
                if ((V.row(j) - p).squaredNorm() <= d2 && (best < 0 || j < best)) {
                    best = j;
                }
            }
        }
        if (best >= 0) {
            target[i] = best;
        } else {
            bool inserted = false;
            int* head = table.emplace(base, static_cast<int>(i), inserted);
            if (!inserted) {
                next[i] = *head;
                *head = static_cast<int>(i);
            }
        }
    }
    return target;
}

// Marks faces whose vertex set repeats an earlier face's (any order), bucketing the sorted
// triples by their smallest vertex: O(#F) for bounded valence.
long mark_duplicates(const FaceMatrix& F, Eigen::Index nv, std::vector<char>& keep) {
    std::vector<int> offsets(static_cast<std::size_t>(nv) + 1, 0);
    std::vector<std::array<int, 3>> sorted(static_cast<std::size_t>(F.rows()));
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        if (!keep[static_cast<std::size_t>(f)]) {
            continue;
        }
        std::array<int, 3> t{F(f, 0), F(f, 1), F(f, 2)};
        std::sort(t.begin(), t.end());
        sorted[static_cast<std::size_t>(f)] = t;
        ++offsets[static_cast<std::size_t>(t[0]) + 1];
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<int> bucket(static_cast<std::size_t>(offsets.back()));
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        if (keep[static_cast<std::size_t>(f)]) {
            const auto a = static_cast<std::size_t>(sorted[static_cast<std::size_t>(f)][0]);
            bucket[static_cast<std::size_t>(fill[a]++)] = static_cast<int>(f);
        }
    }
    long removed = 0;
    for (Eigen::Index v = 0; v < nv; ++v) {
        const auto b = bucket.begin() + offsets[static_cast<std::size_t>(v)];
        const auto e = bucket.begin() + offsets[static_cast<std::size_t>(v) + 1];
        auto same = [&](int x, int y) {
            return sorted[static_cast<std::size_t>(x)] == sorted[static_cast<std::size_t>(y)];
        };
        if (e - b <= 16) {
            for (auto i = b; i != e; ++i) {
                for (auto j = b; j != i; ++j) {
                    if (keep[static_cast<std::size_t>(*j)] && same(*i, *j)) {
                        keep[static_cast<std::size_t>(*i)] = 0;
                        ++removed;
                        break;
                    }
                }
            }
        } else {
            std::sort(b, e, [&](int x, int y) {
                const auto& sx = sorted[static_cast<std::size_t>(x)];
                const auto& sy = sorted[static_cast<std::size_t>(y)];
                return sx != sy ? sx < sy : x < y;
            });
            for (auto i = b + 1; i != e; ++i) {
                if (same(*i, *(i - 1))) {
                    keep[static_cast<std::size_t>(*i)] = 0;
                    ++removed;
                }
            }
        }
    }
    return removed;
}

FaceMatrix select_rows(const FaceMatrix& F, const std::vector<char>& keep) {
    Eigen::Index count = 0;
    for (const char k : keep) {
        count += k ? 1 : 0;
    }
    FaceMatrix out(count, 3);
    Eigen::Index r = 0;
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        if (keep[static_cast<std::size_t>(f)]) {
            out.row(r++) = F.row(f);
        }
    }
    return out;
}

// Half-edge direction of edge e in face f: true when f runs edges(e,0) -> edges(e,1). Reads F
// itself, so it stays right after faces were flipped.
bool runs_forward(const Topology& t, const FaceMatrix& F, int f, int e) {
    const int a = t.edges()(e, 0);
    for (int k = 0; k < 3; ++k) {
        if (F(f, k) == a) {
            return F(f, (k + 1) % 3) == t.edges()(e, 1);
        }
    }
    return true;
}

// Signed volume per orientation patch, boundary loops closed by fans to their centroids.
std::vector<double> patch_volumes(const RowPoints& V, const FaceMatrix& F, const Topology& t,
                                  const std::vector<int>& patch, int patches,
                                  const Eigen::RowVector3d& origin) {
    std::vector<double> volume(static_cast<std::size_t>(patches), 0.0);
    auto det = [&](const Eigen::RowVector3d& a, const Eigen::RowVector3d& b,
                   const Eigen::RowVector3d& c) {
        return (a - origin).dot((b - origin).cross(c - origin)) / 6.0;
    };
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        volume[static_cast<std::size_t>(patch[static_cast<std::size_t>(f)])] +=
            det(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2)));
    }
    for (const std::vector<int>& loop : t.boundary_loops()) {
        Eigen::RowVector3d c = Eigen::RowVector3d::Zero();
        for (const int v : loop) {
            c += V.row(v);
        }
        c /= static_cast<double>(loop.size());
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const int a = loop[i];
            const int b = loop[(i + 1) % loop.size()];
            const int e = t.find_edge(a, b);
            if (e < 0 || !t.is_boundary_edge(e)) {
                continue;
            }
            const int f = t.edge_faces(e)[0];
            const bool forward = runs_forward(t, F, f, e);
            const int tail = forward ? t.edges()(e, 0) : t.edges()(e, 1);
            const int head = forward ? t.edges()(e, 1) : t.edges()(e, 0);
            // The cap runs the edge the other way: (c, head, tail).
            volume[static_cast<std::size_t>(patch[static_cast<std::size_t>(f)])] +=
                det(c, V.row(head), V.row(tail));
        }
    }
    return volume;
}

} // namespace

int cleaned_vertex_index(const CleanReport& report, long input_vertices, long v,
                         const std::string& what) {
    if (v < 0 || v >= input_vertices) {
        throw InvalidInput(what + " " + std::to_string(v) + " is out of range (the mesh has " +
                           std::to_string(input_vertices) + " vertices)");
    }
    const int cleaned = report.vertex_map.size() == input_vertices
                            ? report.vertex_map[static_cast<Eigen::Index>(v)]
                            : static_cast<int>(v);
    if (cleaned < 0) {
        throw InvalidInput(what + " " + std::to_string(v) +
                           " was removed by cleaning (unreferenced vertex or a dropped component; "
                           "keep every component)");
    }
    return cleaned;
}

CleanReport clean_mesh(Mesh& mesh, const CleanOptions& options) {
    validate_mesh(mesh, "mesh");
    CleanReport report;
    Eigen::Index nv = mesh.V.rows();
    report.vertices_in = nv;
    report.faces_in = mesh.F.rows();

    // 1. Weld.
    RowPoints P = mesh.V;
    const double diagonal = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm();
    report.weld_distance =
        options.weld_tolerance > 0.0 ? options.weld_tolerance * diagonal : options.weld_tolerance;
    const std::vector<int> target = weld_map(P, report.weld_distance);
    for (Eigen::Index i = 0; i < nv; ++i) {
        report.vertices_welded += target[static_cast<std::size_t>(i)] != i ? 1 : 0;
    }
    FaceMatrix F = mesh.F;
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            F(f, k) = target[static_cast<std::size_t>(F(f, k))];
        }
    }

    // 2. Degenerate and duplicate triangles.
    std::vector<char> keep(static_cast<std::size_t>(F.rows()), 1);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const int a = F(f, 0);
        const int b = F(f, 1);
        const int c = F(f, 2);
        bool degenerate = a == b || b == c || a == c;
        if (!degenerate) {
            const Eigen::RowVector3d pa = P.row(a);
            const Eigen::RowVector3d pb = P.row(b);
            const Eigen::RowVector3d pc = P.row(c);
            const double longest = std::max(
                {(pb - pa).squaredNorm(), (pc - pb).squaredNorm(), (pa - pc).squaredNorm()});
            const double twice_area = (pb - pa).cross(pc - pa).norm();
            degenerate = longest == 0.0 || twice_area <= options.degenerate_tolerance * longest;
        }
        if (degenerate) {
            keep[static_cast<std::size_t>(f)] = 0;
            ++report.faces_removed_degenerate;
        }
    }
    report.faces_removed_duplicate = mark_duplicates(F, nv, keep);
    if (report.faces_removed_degenerate + report.faces_removed_duplicate > 0) {
        F = select_rows(F, keep);
    }
    if (F.rows() == 0) {
        throw TopologyError("mesh has no usable triangles after cleaning (all " +
                            std::to_string(report.faces_in) + " were degenerate or duplicates)");
    }

    // 3. Non-manifold elements (split: one vertex copy per fan) and components.
    auto topology = std::make_unique<Topology>(F, nv);
    report.non_manifold_edges = topology->non_manifold_edge_count();
    report.non_manifold_vertices = topology->non_manifold_vertex_count();
    std::vector<int> copy_of(static_cast<std::size_t>(nv));
    std::iota(copy_of.begin(), copy_of.end(), 0);
    if (options.split_non_manifold &&
        (report.non_manifold_edges > 0 || report.non_manifold_vertices > 0)) {
        ManifoldSplit split = split_non_manifold(F, nv);
        if (split.non_manifold_edges_left > 0) {
            throw TopologyError("mesh has " + std::to_string(split.non_manifold_edges_left) +
                                " non-manifold edges that splitting its vertices cannot resolve");
        }
        report.vertices_split = split.vertices_split;
        report.vertices_added = split.vertices_added;
        F = std::move(split.F);
        copy_of = std::move(split.origin);
        const auto n_out = static_cast<Eigen::Index>(copy_of.size());
        // Copies carry their vertex's position and fields.
        Eigen::MatrixX3d V(n_out, 3);
        RowPoints Q(n_out, 3);
        for (Eigen::Index i = 0; i < n_out; ++i) {
            V.row(i) = mesh.V.row(copy_of[static_cast<std::size_t>(i)]);
            Q.row(i) = P.row(copy_of[static_cast<std::size_t>(i)]);
        }
        for (auto& [name, values] : mesh.vertex_fields) {
            Eigen::VectorXd grown(n_out);
            for (Eigen::Index i = 0; i < n_out; ++i) {
                grown[i] = values[copy_of[static_cast<std::size_t>(i)]];
            }
            values = std::move(grown);
        }
        mesh.V = std::move(V);
        P = std::move(Q);
        nv = n_out;
        topology = std::make_unique<Topology>(F, nv);
    }
    report.components = topology->component_count();
    report.components_kept = report.components;
    if (options.components == ComponentSelection::largest && report.components > 1) {
        std::vector<long> size(static_cast<std::size_t>(report.components), 0);
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
            ++size[static_cast<std::size_t>(topology->face_components()[f])];
        }
        const auto largest =
            static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
        keep.assign(static_cast<std::size_t>(F.rows()), 0);
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
            keep[static_cast<std::size_t>(f)] = topology->face_components()[f] == largest;
        }
        report.faces_removed_components = F.rows() - size[static_cast<std::size_t>(largest)];
        report.components_kept = 1;
        F = select_rows(F, keep);
        topology = std::make_unique<Topology>(F, nv);
    }
    // Flipping faces changes no edge, edge-face incidence or loop vertex set, so this topology
    // serves the orientation steps below (directions are read from F itself).
    const Topology& t = *topology;

    // 4. Consistent orientation: breadth-first over manifold edges, one patch per seed.
    std::vector<int> patch(static_cast<std::size_t>(F.rows()), 0);
    int patches = 1;
    if (options.orient) {
        patch.assign(static_cast<std::size_t>(F.rows()), -1);
        patches = 0;
        std::vector<char> flip(static_cast<std::size_t>(F.rows()), 0);
        std::vector<int> queue;
        queue.reserve(static_cast<std::size_t>(F.rows()));
        for (Eigen::Index seed = 0; seed < F.rows(); ++seed) {
            if (patch[static_cast<std::size_t>(seed)] >= 0) {
                continue;
            }
            patch[static_cast<std::size_t>(seed)] = patches;
            queue.clear();
            queue.push_back(static_cast<int>(seed));
            for (std::size_t head = 0; head < queue.size(); ++head) {
                const int f = queue[head];
                for (int k = 0; k < 3; ++k) {
                    const int e = t.face_edges()(f, k);
                    if (e < 0 || t.edge_faces(e).size() != 2) {
                        continue;
                    }
                    const auto faces = t.edge_faces(e);
                    const int g = faces[0] == f ? faces[1] : faces[0];
                    const bool f_forward =
                        runs_forward(t, F, f, e) != (flip[static_cast<std::size_t>(f)] != 0);
                    const bool g_forward_raw = runs_forward(t, F, g, e);
                    if (patch[static_cast<std::size_t>(g)] < 0) {
                        // Consistent neighbours run their shared edge in opposite directions.
                        flip[static_cast<std::size_t>(g)] = g_forward_raw == f_forward ? 1 : 0;
                        patch[static_cast<std::size_t>(g)] = patches;
                        queue.push_back(g);
                    } else if (f < g && (g_forward_raw !=
                                         (flip[static_cast<std::size_t>(g)] != 0)) == f_forward) {
                        ++report.orientation_conflicts;
                    }
                }
            }
            ++patches;
        }
        // The seed's winding is arbitrary: keep each patch's majority winding so that
        // faces_flipped counts the faces that disagreed with most of their neighbours.
        std::vector<long> patch_size(static_cast<std::size_t>(patches), 0);
        std::vector<long> patch_flips(static_cast<std::size_t>(patches), 0);
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
            const auto p = static_cast<std::size_t>(patch[static_cast<std::size_t>(f)]);
            ++patch_size[p];
            patch_flips[p] += flip[static_cast<std::size_t>(f)];
        }
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
            const auto p = static_cast<std::size_t>(patch[static_cast<std::size_t>(f)]);
            const bool invert = 2 * patch_flips[p] > patch_size[p];
            if ((flip[static_cast<std::size_t>(f)] != 0) != invert) {
                std::swap(F(f, 1), F(f, 2));
                ++report.faces_flipped;
            }
        }
    }

    // 5. Outward: positive enclosed volume per patch.
    const Eigen::RowVector3d origin =
        0.5 * (mesh.V.colwise().maxCoeff() + mesh.V.colwise().minCoeff());
    const std::vector<double> volume = patch_volumes(P, F, t, patch, patches, origin);
    for (int p = 0; p < patches; ++p) {
        const double v = volume[static_cast<std::size_t>(p)];
        if (options.orient && v < 0.0) {
            ++report.flipped_to_outward;
        }
        report.signed_volume += options.orient ? std::fabs(v) : v;
    }
    if (report.flipped_to_outward > 0) {
        for (Eigen::Index f = 0; f < F.rows(); ++f) {
            if (volume[static_cast<std::size_t>(patch[static_cast<std::size_t>(f)])] < 0.0) {
                std::swap(F(f, 1), F(f, 2));
                ++report.faces_flipped_to_outward;
            }
        }
    }
    report.boundary_loops = static_cast<long>(t.boundary_loops().size());
    report.boundary_edges = t.boundary_edge_count();

    // 6. Drop unreferenced vertices, keeping the order of the rest; carry the fields.
    std::vector<int> new_index(static_cast<std::size_t>(nv), -1);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            new_index[static_cast<std::size_t>(F(f, k))] = 0;
        }
    }
    int count = 0;
    for (auto& index : new_index) {
        if (index == 0) {
            index = count++;
        }
    }
    report.vertices_removed_unreferenced =
        report.vertices_in + report.vertices_added - report.vertices_welded - count;
    Eigen::MatrixX3d V(count, 3);
    for (Eigen::Index i = 0; i < nv; ++i) {
        if (new_index[static_cast<std::size_t>(i)] >= 0) {
            V.row(new_index[static_cast<std::size_t>(i)]) = mesh.V.row(i);
        }
    }
    for (auto& [name, values] : mesh.vertex_fields) {
        Eigen::VectorXd kept(count);
        for (Eigen::Index i = 0; i < nv; ++i) {
            if (new_index[static_cast<std::size_t>(i)] >= 0) {
                kept[new_index[static_cast<std::size_t>(i)]] = values[i];
            }
        }
        values = std::move(kept);
    }
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            F(f, k) = new_index[static_cast<std::size_t>(F(f, k))];
        }
    }
    report.vertex_map.resize(report.vertices_in);
    for (Eigen::Index i = 0; i < report.vertices_in; ++i) {
        report.vertex_map[i] =
            new_index[static_cast<std::size_t>(target[static_cast<std::size_t>(i)])];
    }
    // A weld target is the lowest-numbered vertex of its cluster, so it names its own input.
    report.input_vertex.resize(count);
    for (Eigen::Index i = 0; i < nv; ++i) {
        if (new_index[static_cast<std::size_t>(i)] >= 0) {
            report.input_vertex[new_index[static_cast<std::size_t>(i)]] =
                copy_of[static_cast<std::size_t>(i)];
        }
    }
    mesh.V = std::move(V);
    mesh.F = F;
    report.vertices_out = mesh.V.rows();
    report.faces_out = mesh.F.rows();
    if (options.keep_topology && count == nv && report.faces_flipped == 0 &&
        report.faces_flipped_to_outward == 0) {
        // Built on F before the orientation steps, which changed nothing, over the same
        // vertices: the output's.
        report.topology = std::move(topology);
    }
    return report;
}

std::string CleanReport::to_string() const {
    std::ostringstream s;
    s << "input: " << vertices_in << " vertices, " << faces_in << " triangles\n";
    s << "welded " << vertices_welded << " vertices (distance " << weld_distance << "), removed "
      << vertices_removed_unreferenced << " unreferenced\n";
    s << "removed triangles: " << faces_removed_degenerate << " degenerate, "
      << faces_removed_duplicate << " duplicate, " << faces_removed_components
      << " in dropped components\n";
    s << "non-manifold: " << non_manifold_edges << " edges, " << non_manifold_vertices
      << " vertices; " << vertices_split << " vertices split into "
      << vertices_split + vertices_added << " copies\n";
    s << "components: " << components << " found, " << components_kept << " kept\n";
    s << "orientation: " << faces_flipped << " triangles flipped for consistency, "
      << orientation_conflicts << " conflicts, " << flipped_to_outward << " patches ("
      << faces_flipped_to_outward << " triangles) reversed to face outward\n";
    s << "output: " << vertices_out << " vertices, " << faces_out << " triangles, "
      << boundary_loops << " boundary loops, signed volume " << signed_volume;
    return s.str();
}

} // namespace ramus::geometry
