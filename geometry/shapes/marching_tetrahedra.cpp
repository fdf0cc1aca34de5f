#include "geometry/shapes/marching_tetrahedra.h"

#include <Eigen/Geometry>
#include <array>
#include <unordered_map>

namespace ramus::geometry {

double SparseBlockGrid::value(int i, int j, int k) const {
    const int b = block_index(i / block, j / block, k / block);
    const int s = state[static_cast<std::size_t>(b)];
    if (s == kOutside) {
        return 1.0;
    }
    if (s == kInside) {
        return -1.0;
    }
    const int li = i % block;
    const int lj = j % block;
    const int lk = k % block;
    return values[static_cast<std::size_t>(s) * block * block * block +
                  static_cast<std::size_t>(li + block * (lj + block * lk))];
}

namespace {

// Cube corner c (bit 0 = x, bit 1 = y, bit 2 = z). The Kuhn tetrahedra: corner 0, then one axis
// step after another in each of the 6 axis orders, ending at corner 7.
constexpr std::array<std::array<int, 4>, 6> kTets = {{
    {0, 1, 3, 7},
    {0, 1, 5, 7},
    {0, 2, 3, 7},
    {0, 2, 6, 7},
    {0, 4, 5, 7},
    {0, 4, 6, 7},
}};

struct Builder {
    const SparseBlockGrid& grid;
    std::unordered_map<std::int64_t, int> edge_vertex;
    std::vector<Eigen::Vector3d> vertices;
    std::vector<Eigen::Vector3i> faces;

    std::int64_t point_id(const Eigen::Vector3i& p) const {
        return static_cast<std::int64_t>(p.x()) +
               static_cast<std::int64_t>(grid.dims.x()) *
                   (static_cast<std::int64_t>(p.y()) +
                    static_cast<std::int64_t>(grid.dims.y()) * p.z());
    }

    // The surface vertex on the grid edge between points a and b (values va, vb of opposite sign).
    int vertex_on_edge(Eigen::Vector3i a, Eigen::Vector3i b, double va, double vb) {
        // Kuhn edges always go from a corner to one with coordinates ≥ it: key on the lower one.
        if (a.sum() > b.sum()) {
            std::swap(a, b);
            std::swap(va, vb);
        }
        const Eigen::Vector3i d = b - a;
        const int dir = d.x() | (d.y() << 1) | (d.z() << 2);
        const std::int64_t key = point_id(a) * 8 + dir;
        const auto [it, inserted] = edge_vertex.try_emplace(key, static_cast<int>(vertices.size()));
        if (inserted) {
            const double t = va / (va - vb);
            const Eigen::Vector3d pa = grid.position(a.x(), a.y(), a.z());
            const Eigen::Vector3d pb = grid.position(b.x(), b.y(), b.z());
            vertices.push_back(pa + t * (pb - pa));
        }
        return it->second;
    }

    void add_triangle(int a, int b, int c, const Eigen::Vector3d& outward) {
        const Eigen::Vector3d n =
            (vertices[static_cast<std::size_t>(b)] - vertices[static_cast<std::size_t>(a)])
                .cross(vertices[static_cast<std::size_t>(c)] -
                       vertices[static_cast<std::size_t>(a)]);
        if (n.dot(outward) < 0.0) {
            std::swap(b, c);
        }
        faces.emplace_back(a, b, c);
    }

    void tetrahedron(const std::array<Eigen::Vector3i, 4>& p, const std::array<double, 4>& v) {
        std::array<int, 4> in{};
        std::array<int, 4> out{};
        int n_in = 0;
        int n_out = 0;
        for (int c = 0; c < 4; ++c) {
            if (v[static_cast<std::size_t>(c)] < 0.0) {
                in[static_cast<std::size_t>(n_in++)] = c;
            } else {
                out[static_cast<std::size_t>(n_out++)] = c;
            }
        }
        if (n_in == 0 || n_out == 0) {
            return;
        }
        Eigen::Vector3d cin = Eigen::Vector3d::Zero();
        Eigen::Vector3d cout = Eigen::Vector3d::Zero();
        for (int c = 0; c < n_in; ++c) {
            cin += p[static_cast<std::size_t>(in[static_cast<std::size_t>(c)])].cast<double>();
        }
        for (int c = 0; c < n_out; ++c) {
            cout += p[static_cast<std::size_t>(out[static_cast<std::size_t>(c)])].cast<double>();
        }
        const Eigen::Vector3d outward = cout / n_out - cin / n_in;
        auto edge = [&](int a, int b) {
            return vertex_on_edge(p[static_cast<std::size_t>(a)], p[static_cast<std::size_t>(b)],
                                  v[static_cast<std::size_t>(a)], v[static_cast<std::size_t>(b)]);
        };
        if (n_in == 1 || n_out == 1) {
            const int lone = n_in == 1 ? in[0] : out[0];
            std::array<int, 3> others{};
            int m = 0;
            for (int c = 0; c < 4; ++c) {
                if (c != lone) {
                    others[static_cast<std::size_t>(m++)] = c;
                }
            }
            add_triangle(edge(lone, others[0]), edge(lone, others[1]), edge(lone, others[2]),
                         outward);
            return;
        }
        // Two in (a, b), two out (c, d): the quad ac–ad–bd–bc.
        const int a = in[0];
        const int b = in[1];
        const int c = out[0];
        const int d = out[1];
        const int ac = edge(a, c);
        const int ad = edge(a, d);
        const int bd = edge(b, d);
        const int bc = edge(b, c);
        add_triangle(ac, ad, bd, outward);
        add_triangle(ac, bd, bc, outward);
    }
};

} // namespace

Mesh marching_tetrahedra(const SparseBlockGrid& grid) {
    Builder builder{grid, {}, {}, {}};
    const int B = grid.block;
    for (int bz = 0; bz < grid.blocks.z(); ++bz) {
        for (int by = 0; by < grid.blocks.y(); ++by) {
            for (int bx = 0; bx < grid.blocks.x(); ++bx) {
                if (grid.state[static_cast<std::size_t>(grid.block_index(bx, by, bz))] < 0) {
                    continue; // no surface within a cell of an unsampled block
                }
                for (int k = bz * B; k < std::min((bz + 1) * B, grid.dims.z() - 1); ++k) {
                    for (int j = by * B; j < std::min((by + 1) * B, grid.dims.y() - 1); ++j) {
                        for (int i = bx * B; i < std::min((bx + 1) * B, grid.dims.x() - 1); ++i) {
                            std::array<double, 8> cv{};
                            std::array<Eigen::Vector3i, 8> cp{};
                            bool any_in = false;
                            bool any_out = false;
                            for (int c = 0; c < 8; ++c) {
                                cp[static_cast<std::size_t>(c)] = Eigen::Vector3i(
                                    i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
                                const double val = grid.value(cp[static_cast<std::size_t>(c)].x(),
                                                              cp[static_cast<std::size_t>(c)].y(),
                                                              cp[static_cast<std::size_t>(c)].z());
                                cv[static_cast<std::size_t>(c)] = val;
                                (val < 0.0 ? any_in : any_out) = true;
                            }
                            if (!(any_in && any_out)) {
                                continue;
                            }
                            for (const auto& tet : kTets) {
                                std::array<Eigen::Vector3i, 4> tp{};
                                std::array<double, 4> tv{};
                                for (std::size_t q = 0; q < 4; ++q) {
                                    tp[q] = cp[static_cast<std::size_t>(tet[q])];
                                    tv[q] = cv[static_cast<std::size_t>(tet[q])];
                                }
                                builder.tetrahedron(tp, tv);
                            }
                        }
                    }
                }
            }
        }
    }
    Mesh mesh;
    mesh.V.resize(static_cast<Eigen::Index>(builder.vertices.size()), 3);
    for (std::size_t i = 0; i < builder.vertices.size(); ++i) {
        mesh.V.row(static_cast<Eigen::Index>(i)) = builder.vertices[i].transpose();
    }
    mesh.F.resize(static_cast<Eigen::Index>(builder.faces.size()), 3);
    for (std::size_t i = 0; i < builder.faces.size(); ++i) {
        mesh.F.row(static_cast<Eigen::Index>(i)) = builder.faces[i].transpose();
    }
    return mesh;
}

} // namespace ramus::geometry
