#include "geometry/mesh/topology.h"

#include "geometry/error.h"
#include "geometry/mesh/union_find.h"

#include <algorithm>
#include <numeric>
#include <string>

namespace ramus::geometry {

namespace {

bool degenerate(const FaceMatrix& F, Eigen::Index f) {
    return F(f, 0) == F(f, 1) || F(f, 1) == F(f, 2) || F(f, 0) == F(f, 2);
}

} // namespace

Topology::Topology(const Eigen::MatrixX3i& F, Eigen::Index vertex_count)
    : F_(F), vertex_count_(static_cast<int>(vertex_count)) {
    build();
}

Topology::Topology(const FaceMatrix& F, Eigen::Index vertex_count)
    : F_(F), vertex_count_(static_cast<int>(vertex_count)) {
    build();
}

void Topology::build() {
    const Eigen::Index vertex_count = vertex_count_;
    int max_index = -1;
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            if (F_(f, k) < 0 || (vertex_count >= 0 && F_(f, k) >= vertex_count)) {
                throw InvalidInput("triangle " + std::to_string(f) + " has vertex index " +
                                   std::to_string(F_(f, k)) + " out of range");
            }
            max_index = std::max(max_index, F_(f, k));
        }
    }
    vertex_count_ = static_cast<int>(vertex_count >= 0 ? vertex_count : max_index + 1);
    build_vertex_faces();
    build_edges();
    build_rings();
    build_loops();
    build_components();
}

void Topology::build_vertex_faces() {
    const auto nv = static_cast<std::size_t>(vertex_count_);
    vertex_face_offsets_.assign(nv + 1, 0);
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            // A face with a repeated index is listed once per distinct vertex.
            if (k > 0 && F_(f, k) == F_(f, 0))
                continue;
            if (k > 1 && F_(f, k) == F_(f, 1))
                continue;
            ++vertex_face_offsets_[static_cast<std::size_t>(F_(f, k)) + 1];
        }
    }
    std::partial_sum(vertex_face_offsets_.begin(), vertex_face_offsets_.end(),
                     vertex_face_offsets_.begin());
    vertex_faces_.resize(static_cast<std::size_t>(vertex_face_offsets_.back()));
    std::vector<int> fill(vertex_face_offsets_.begin(), vertex_face_offsets_.end() - 1);
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            if (k > 0 && F_(f, k) == F_(f, 0))
                continue;
            if (k > 1 && F_(f, k) == F_(f, 1))
                continue;
            vertex_faces_[static_cast<std::size_t>(fill[static_cast<std::size_t>(F_(f, k))]++)] =
                static_cast<int>(f);
        }
    }
}

void Topology::build_edges() {
    // Edges are discovered from their smaller endpoint; `mark` remembers, per other endpoint,
    // the edge found while visiting the current vertex (O(#F) overall, no sorting or hashing).
    const auto nv = static_cast<std::size_t>(vertex_count_);
    face_edges_.setConstant(F_.rows(), 3, -1);
    std::vector<int> mark(nv, -1);
    std::vector<int> slot(nv, -1);
    std::vector<int> edge_list;
    edge_list.reserve(static_cast<std::size_t>(F_.rows()) * 3);
    for (int v = 0; v < vertex_count_; ++v) {
        for (const int f : vertex_faces(v)) {
            if (degenerate(F_, f)) {
                continue;
            }
            for (int k = 0; k < 3; ++k) {
                const int a = F_(f, k);
                const int b = F_(f, (k + 1) % 3);
                if (std::min(a, b) != v) {
                    continue;
                }
                const int w = std::max(a, b);
                if (mark[static_cast<std::size_t>(w)] != v) {
                    mark[static_cast<std::size_t>(w)] = v;
                    slot[static_cast<std::size_t>(w)] = static_cast<int>(edge_list.size() / 2);
                    edge_list.push_back(v);
                    edge_list.push_back(w);
                }
                face_edges_(f, k) = slot[static_cast<std::size_t>(w)];
            }
        }
    }
    const auto ne = static_cast<Eigen::Index>(edge_list.size() / 2);
    edges_.resize(ne, 2);
    for (Eigen::Index e = 0; e < ne; ++e) {
        edges_(e, 0) = edge_list[static_cast<std::size_t>(2 * e)];
        edges_(e, 1) = edge_list[static_cast<std::size_t>(2 * e + 1)];
    }
    edge_face_offsets_.assign(static_cast<std::size_t>(ne) + 1, 0);
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            if (face_edges_(f, k) >= 0) {
                ++edge_face_offsets_[static_cast<std::size_t>(face_edges_(f, k)) + 1];
            }
        }
    }
    std::partial_sum(edge_face_offsets_.begin(), edge_face_offsets_.end(),
                     edge_face_offsets_.begin());
    edge_faces_.resize(static_cast<std::size_t>(edge_face_offsets_.back()));
    std::vector<int> fill(edge_face_offsets_.begin(), edge_face_offsets_.end() - 1);
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int e = face_edges_(f, k);
            if (e >= 0) {
                edge_faces_[static_cast<std::size_t>(fill[static_cast<std::size_t>(e)]++)] =
                    static_cast<int>(f);
            }
        }
    }
    boundary_vertex_.assign(nv, 0);
    on_nm_edge_.assign(nv, 0);
    for (Eigen::Index e = 0; e < ne; ++e) {
        const std::size_t count = edge_faces(static_cast<int>(e)).size();
        if (count == 1) {
            ++boundary_edges_;
            boundary_vertex_[static_cast<std::size_t>(edges_(e, 0))] = 1;
            boundary_vertex_[static_cast<std::size_t>(edges_(e, 1))] = 1;
        } else if (count > 2) {
            ++non_manifold_edges_;
            on_nm_edge_[static_cast<std::size_t>(edges_(e, 0))] = 1;
            on_nm_edge_[static_cast<std::size_t>(edges_(e, 1))] = 1;
        }
    }
}

bool Topology::describes(const Eigen::MatrixX3i& F, Eigen::Index vertex_count) const {
    if (vertex_count != vertex_count_ || F.rows() != F_.rows()) {
        return false;
    }
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        if (F(f, 0) != F_(f, 0) || F(f, 1) != F_(f, 1) || F(f, 2) != F_(f, 2)) {
            return false;
        }
    }
    return true;
}

int Topology::find_edge(int a, int b) const {
    if (a < 0 || b < 0 || a >= vertex_count_ || b >= vertex_count_) {
        return -1;
    }
    for (const int f : vertex_faces(a)) {
        for (int k = 0; k < 3; ++k) {
            const int p = F_(f, k);
            const int q = F_(f, (k + 1) % 3);
            if ((p == a && q == b) || (p == b && q == a)) {
                return face_edges_(f, k);
            }
        }
    }
    return -1;
}

void Topology::build_rings() {
    const auto nv = static_cast<std::size_t>(vertex_count_);
    fans_.assign(nv, 0);
    ring_offsets_.assign(nv + 1, 0);
    ring_.reserve(vertex_faces_.size() + nv);
    std::vector<int> visited(static_cast<std::size_t>(F_.rows()), -1); // stamped with vertex
    std::vector<int> seen(nv, -1);
    std::vector<int> ordered_faces;
    std::vector<int> ring;

    // Corner of v in face f and the two edges of f at v: to F(f,k+1) and to F(f,k+2).
    auto corner = [this](int f, int v) {
        return F_(f, 0) == v ? 0 : (F_(f, 1) == v ? 1 : 2);
    };
    // The face across edge e from f, or -1 when e is not a manifold interior edge.
    auto across = [this](int e, int f) {
        if (e < 0) {
            return -1;
        }
        const auto faces = edge_faces(e);
        if (faces.size() != 2) {
            return -1;
        }
        return faces[0] == f ? faces[1] : faces[0];
    };

    for (int v = 0; v < vertex_count_; ++v) {
        const auto faces = vertex_faces(v);
        ordered_faces.clear();
        ring.clear();
        int fans = 0;
        // Walk each fan from an end (a face whose edge at v cannot be crossed) if it has one.
        auto walk = [&](int start, int entry_neighbor) {
            ++fans;
            int f = start;
            int w_in = entry_neighbor;
            ring.push_back(w_in);
            while (true) {
                visited[static_cast<std::size_t>(f)] = v;
                ordered_faces.push_back(f);
                const int k = corner(f, v);
                const int next = F_(f, (k + 1) % 3);
                const int prev = F_(f, (k + 2) % 3);
                const int w_out = w_in == next ? prev : next;
                const int e_out = w_out == next ? face_edges_(f, k) : face_edges_(f, (k + 2) % 3);
                const int g = across(e_out, f);
                if (g < 0) {
                    ring.push_back(w_out); // open end
                    return;
                }
                if (visited[static_cast<std::size_t>(g)] == v) {
                    if (w_out != ring.front()) {
                        ring.push_back(w_out);
                    }
                    return; // closed fan
                }
                ring.push_back(w_out);
                f = g;
                w_in = w_out;
            }
        };
        // Ends first: faces with an uncrossable edge at v.
        for (const int f : faces) {
            if (degenerate(F_, f) || visited[static_cast<std::size_t>(f)] == v) {
                continue;
            }
            const int k = corner(f, v);
            const int e_next = face_edges_(f, k);
            const int e_prev = face_edges_(f, (k + 2) % 3);
            if (across(e_next, f) < 0) {
                walk(f, F_(f, (k + 1) % 3));
            } else if (across(e_prev, f) < 0) {
                walk(f, F_(f, (k + 2) % 3));
            }
        }
        for (const int f : faces) {
            if (degenerate(F_, f) || visited[static_cast<std::size_t>(f)] == v) {
                continue;
            }
            walk(f, F_(f, (corner(f, v) + 1) % 3));
        }
        fans_[static_cast<std::size_t>(v)] = fans;
        const bool manifold = fans <= 1 && !on_nm_edge_[static_cast<std::size_t>(v)];
        if (fans > 1 && !on_nm_edge_[static_cast<std::size_t>(v)]) {
            ++non_manifold_vertices_;
        }
        if (manifold && fans == 1) {
            // Counter-clockwise in the first face's winding: (v, ring[0], ring[1]) must be a
            // corner order of ordered_faces[0].
            const int f0 = ordered_faces.front();
            const int k = corner(f0, v);
            if (F_(f0, (k + 1) % 3) != ring[0]) {
                const bool open = ring.size() > ordered_faces.size();
                std::reverse(ordered_faces.begin(), ordered_faces.end());
                if (open) {
                    std::reverse(ring.begin(), ring.end());
                } else {
                    // Closed: keep ring[0] first; face k still lies between ring[k], ring[k+1].
                    std::reverse(ring.begin() + 1, ring.end());
                }
            }
            std::copy(ordered_faces.begin(), ordered_faces.end(),
                      vertex_faces_.begin() + vertex_face_offsets_[static_cast<std::size_t>(v)]);
        } else if (!manifold) {
            ring.clear();
            for (const int f : faces) {
                for (int k = 0; k < 3; ++k) {
                    const int w = F_(f, k);
                    if (w != v && seen[static_cast<std::size_t>(w)] != v) {
                        seen[static_cast<std::size_t>(w)] = v;
                        ring.push_back(w);
                    }
                }
            }
        }
        ring_.insert(ring_.end(), ring.begin(), ring.end());
        ring_offsets_[static_cast<std::size_t>(v) + 1] = static_cast<int>(ring_.size());
    }
}

void Topology::build_loops() {
    // Boundary edges incident to each vertex (CSR), then chains that prefer the face winding.
    const auto nv = static_cast<std::size_t>(vertex_count_);
    std::vector<int> offsets(nv + 1, 0);
    std::vector<int> boundary;
    for (int e = 0; e < edge_count(); ++e) {
        if (is_boundary_edge(e)) {
            boundary.push_back(e);
            ++offsets[static_cast<std::size_t>(edges_(e, 0)) + 1];
            ++offsets[static_cast<std::size_t>(edges_(e, 1)) + 1];
        }
    }
    if (boundary.empty()) {
        return;
    }
    std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
    std::vector<int> incident(static_cast<std::size_t>(offsets.back()));
    std::vector<int> fill(offsets.begin(), offsets.end() - 1);
    for (const int e : boundary) {
        for (int s = 0; s < 2; ++s) {
            incident[static_cast<std::size_t>(fill[static_cast<std::size_t>(edges_(e, s))]++)] = e;
        }
    }
    // Tail of boundary edge e in its face's winding.
    auto tail = [this](int e) {
        const int f = edge_faces(e)[0];
        for (int k = 0; k < 3; ++k) {
            if (face_edges_(f, k) == e) {
                return F_(f, k);
            }
        }
        return edges_(e, 0);
    };
    std::vector<char> used(static_cast<std::size_t>(edge_count()), 0);
    for (const int e0 : boundary) {
        if (used[static_cast<std::size_t>(e0)]) {
            continue;
        }
        std::vector<int> loop;
        const int start = tail(e0);
        int current = edges_(e0, 0) == start ? edges_(e0, 1) : edges_(e0, 0);
        used[static_cast<std::size_t>(e0)] = 1;
        loop.push_back(start);
        while (current != start) {
            loop.push_back(current);
            int chosen = -1;
            for (int i = offsets[static_cast<std::size_t>(current)];
                 i < offsets[static_cast<std::size_t>(current) + 1]; ++i) {
                const int e = incident[static_cast<std::size_t>(i)];
                if (used[static_cast<std::size_t>(e)]) {
                    continue;
                }
                if (chosen < 0 || tail(e) == current) {
                    chosen = e;
                    if (tail(e) == current) {
                        break;
                    }
                }
            }
            if (chosen < 0) {
                break; // an open chain (only at non-manifold configurations)
            }
            used[static_cast<std::size_t>(chosen)] = 1;
            current = edges_(chosen, 0) == current ? edges_(chosen, 1) : edges_(chosen, 0);
        }
        loops_.push_back(std::move(loop));
    }
}

void Topology::build_components() {
    const auto nv = static_cast<std::size_t>(vertex_count_);
    std::vector<int> parent(nv);
    std::iota(parent.begin(), parent.end(), 0);
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        const int a = find_root(parent, F_(f, 0));
        for (int k = 1; k < 3; ++k) {
            const int b = find_root(parent, F_(f, k));
            if (a != b) {
                parent[static_cast<std::size_t>(b)] = a;
            }
        }
    }
    std::vector<int> label(nv, -1);
    face_component_.resize(F_.rows());
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        const int r = find_root(parent, F_(f, 0));
        if (label[static_cast<std::size_t>(r)] < 0) {
            label[static_cast<std::size_t>(r)] = components_++;
        }
        face_component_[f] = label[static_cast<std::size_t>(r)];
    }
    vertex_component_.setConstant(vertex_count_, -1);
    for (Eigen::Index f = 0; f < F_.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            vertex_component_[F_(f, k)] = face_component_[f];
        }
    }
}

} // namespace ramus::geometry
