#include "geometry/param/direction_field.h"

#include "geometry/error.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <thread>
#include <vector>

namespace ramus::geometry {
namespace {

using Vec3 = Eigen::Vector3d;

// Runs body(begin, end) over [0, count) split in `threads` contiguous ranges (the last on this
// thread). Each index is written by one range only, so the result does not depend on `threads`.
template <typename Body>
void parallel_ranges(Eigen::Index count, int threads, const Body& body) {
    if (threads <= 1 || count < 4096) {
        body(Eigen::Index{0}, count);
        return;
    }
    std::vector<std::thread> workers;
    const Eigen::Index chunk = (count + threads - 1) / threads;
    for (int t = 0; t + 1 < threads; ++t) {
        workers.emplace_back(body, t * chunk, std::min(count, (t + 1) * chunk));
    }
    body((threads - 1) * chunk, count);
    for (std::thread& w : workers) {
        w.join();
    }
}

// z_f <- normalize(w·ĝ_f + (1 − w)·z_f) for w > 0; faces with a zero or non-finite g keep z_f.
void blend_towards_gradient(Eigen::MatrixX3d& Z, const Eigen::MatrixX3d& gradient_G, Eigen::Index f,
                            double w) {
    const Vec3 g = gradient_G.row(f);
    const double glen = g.norm();
    if (!(w > 0.0) || !(glen > 0.0) || !std::isfinite(glen)) {
        return;
    }
    const Vec3 blend = w * (g / glen) + (1.0 - w) * Vec3(Z.row(f));
    const double len = blend.norm();
    if (len > 1e-9) {
        Z.row(f) = blend / len;
    }
}

} // namespace

Eigen::MatrixX3d orient_field(const Eigen::MatrixX3d& C, const Eigen::MatrixX3d& gradient_G,
                              const Eigen::VectorXd* anisotropy, int threads) {
    if (C.rows() != gradient_G.rows() || (anisotropy && anisotropy->size() != C.rows())) {
        throw InvalidInput("direction field and gradient have different face counts");
    }
    Eigen::MatrixX3d Z(C.rows(), 3);
    // On the columns (the matrices are column-major): a row gathered into a Vec3 per face took
    // ~2.5× as long at 878k triangles.
    const double *c0 = C.col(0).data(), *c1 = C.col(1).data(), *c2 = C.col(2).data();
    const double *g0 = gradient_G.col(0).data(), *g1 = gradient_G.col(1).data(),
                 *g2 = gradient_G.col(2).data();
    double *z0 = Z.col(0).data(), *z1 = Z.col(1).data(), *z2 = Z.col(2).data();
    const double* an = anisotropy != nullptr ? anisotropy->data() : nullptr;
    parallel_ranges(C.rows(), threads, [&](Eigen::Index begin, Eigen::Index end) {
        for (Eigen::Index f = begin; f < end; ++f) {
            const double gx = g0[f], gy = g1[f], gz = g2[f];
            const double d = c0[f] * gx + c1[f] * gy + c2[f] * gz;
            const double s = std::isfinite(d) && d < 0.0 ? -1.0 : 1.0;
            double zx = s * c0[f], zy = s * c1[f], zz = s * c2[f];
            const double glen = std::sqrt(gx * gx + gy * gy + gz * gz);
            if (an != nullptr && glen > 0.0 && std::isfinite(glen)) {
                // Trust C where it is anisotropic and where its sign choice is clear: the sign is
                // ambiguous where c ⟂ g (the crotch of a junction), and there g decides. An
                // anisotropy of 1/2 is κ_max = 3κ_min: ordinary tubes and bends keep the pure C.
                const double a = std::clamp(2.0 * an[f], 0.0, 1.0) *
                                 std::clamp(std::abs(d) / (glen * kOrientationCosine), 0.0, 1.0);
                const double bx = a * zx + (1.0 - a) * (gx / glen);
                const double by = a * zy + (1.0 - a) * (gy / glen);
                const double bz = a * zz + (1.0 - a) * (gz / glen);
                const double len = std::sqrt(bx * bx + by * by + bz * bz);
                if (len > 1e-9) {
                    zx = bx / len;
                    zy = by / len;
                    zz = bz / len;
                }
            }
            z0[f] = zx;
            z1[f] = zy;
            z2[f] = zz;
        }
    });
    return Z;
}

void steer_to_source(Eigen::MatrixX3d& Z, const Eigen::MatrixX3d& gradient_G,
                     const Eigen::MatrixX3i& F, const Eigen::VectorXd& G, double radius,
                     int threads) {
    if (Z.rows() != F.rows() || gradient_G.rows() != F.rows()) {
        throw InvalidInput("field and gradient have different face counts");
    }
    if (!(radius > 0.0)) {
        return;
    }
    parallel_ranges(F.rows(), threads, [&](Eigen::Index begin, Eigen::Index end) {
        for (Eigen::Index f = begin; f < end; ++f) {
            const double gf = (G[F(f, 0)] + G[F(f, 1)] + G[F(f, 2)]) / 3.0;
            const double w = std::clamp(2.0 - gf / radius, 0.0, 1.0);
            blend_towards_gradient(Z, gradient_G, f, w);
        }
    });
}

std::vector<int> spurious_minima(const Eigen::SparseMatrix<double>& adjacency,
                                 const Eigen::VectorXd& U, const std::vector<int>& sources) {
    std::vector<char> is_source(static_cast<size_t>(U.size()), 0);
    for (const int v : sources) {
        is_source[static_cast<size_t>(v)] = 1;
    }
    std::vector<int> minima;
    for (Eigen::Index v = 0; v < adjacency.outerSize(); ++v) {
        if (is_source[static_cast<size_t>(v)] || !std::isfinite(U[v])) {
            continue;
        }
        bool lowest = true;
        int neighbours = 0;
        for (Eigen::SparseMatrix<double>::InnerIterator it(adjacency, v); it && lowest; ++it) {
            if (it.row() == v || !std::isfinite(U[it.row()])) {
                continue;
            }
            ++neighbours;
            lowest = U[v] < U[it.row()];
        }
        if (lowest && neighbours > 0) {
            minima.push_back(static_cast<int>(v));
        }
    }
    return minima;
}

void steer_near_vertices(Eigen::MatrixX3d& Z, const Eigen::MatrixX3d& gradient_G,
                         const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                         const Eigen::SparseMatrix<double>& adjacency,
                         const std::vector<int>& centers, const std::vector<double>& radii) {
    if (Z.rows() != F.rows() || gradient_G.rows() != F.rows()) {
        throw InvalidInput("field and gradient have different face counts");
    }
    if (centers.size() != radii.size()) {
        throw InvalidInput("steering needs one radius per centre");
    }
    // Each ball of 2·radius grown over one-rings from its centre (a neighbouring vessel that
    // passes close by is not in it), kept as a list per vertex: (centre index, distance).
    struct Reach {
        int centre;
        double distance;
        int next; // the vertex's next entry, −1 at the end
    };
    std::vector<Reach> reach;
    std::vector<int> first(static_cast<size_t>(V.rows()), -1);
    std::vector<int> queue;
    for (size_t i = 0; i < centers.size(); ++i) {
        const int center = centers[i];
        if (!(radii[i] > 0.0) || center < 0 || center >= V.rows()) {
            continue;
        }
        const double limit = 2.0 * radii[i];
        const auto mark = [&](int v, double d) {
            reach.push_back({static_cast<int>(i), d, first[static_cast<size_t>(v)]});
            first[static_cast<size_t>(v)] = static_cast<int>(reach.size()) - 1;
        };
        // Entries of this ball are the newest of their vertex: "reached" = the head is ours.
        const auto reached = [&](int v) {
            const int head = first[static_cast<size_t>(v)];
            return head >= 0 && reach[static_cast<size_t>(head)].centre == static_cast<int>(i);
        };
        queue.assign(1, center);
        mark(center, 0.0);
        const Vec3 c = V.row(center);
        for (size_t head = 0; head < queue.size(); ++head) {
            const int v = queue[head];
            for (Eigen::SparseMatrix<double>::InnerIterator it(adjacency, v); it; ++it) {
                const int u = static_cast<int>(it.row());
                if (reached(u)) {
                    continue;
                }
                const double d = (Vec3(V.row(u)) - c).norm();
                if (d <= limit) {
                    mark(u, d);
                    queue.push_back(u);
                }
            }
        }
    }
    if (reach.empty()) {
        return;
    }
    std::vector<std::pair<int, double>> near; // (centre, nearest corner's distance) of a face
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        near.clear();
        for (int k = 0; k < 3; ++k) {
            for (int e = first[static_cast<size_t>(F(f, k))]; e >= 0;
                 e = reach[static_cast<size_t>(e)].next) {
                const Reach& r = reach[static_cast<size_t>(e)];
                const auto same = std::find_if(near.begin(), near.end(),
                                               [&](const auto& p) { return p.first == r.centre; });
                if (same == near.end()) {
                    near.emplace_back(r.centre, r.distance);
                } else {
                    same->second = std::min(same->second, r.distance);
                }
            }
        }
        std::sort(near.begin(), near.end()); // the centres in their order
        for (const auto& [centre, d] : near) {
            const double w = std::clamp(2.0 - d / radii[static_cast<size_t>(centre)], 0.0, 1.0);
            blend_towards_gradient(Z, gradient_G, f, w);
        }
    }
}

namespace {

inline double dot3(const double* a, const double* b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// dst += x, or −x where x disagrees with ref.
inline void add_aligned(double* dst, const double* x, const double* ref) {
    if (dot3(x, ref) < 0.0) {
        dst[0] -= x[0];
        dst[1] -= x[1];
        dst[2] -= x[2];
    } else {
        dst[0] += x[0];
        dst[1] += x[1];
        dst[2] += x[2];
    }
}

// x minus its component along the unit n, normalized (zero stays zero).
inline void project_unit(double* x, const double* n) {
    const double d = dot3(x, n);
    x[0] -= d * n[0];
    x[1] -= d * n[1];
    x[2] -= d * n[2];
    const double len = std::sqrt(dot3(x, x));
    if (len > 0.0) {
        x[0] /= len;
        x[1] /= len;
        x[2] /= len;
    } else {
        x[0] = x[1] = x[2] = 0.0;
    }
}

} // namespace

Eigen::MatrixX3d smooth_field(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                              const Eigen::MatrixX3d& Z,
                              const Eigen::SparseMatrix<double>& adjacency,
                              const Eigen::MatrixX3d& vertex_normals,
                              const Eigen::VectorXd& face_areas, int iterations, int threads) {
    const Eigen::Index n = V.rows(), m = F.rows();
    if (Z.rows() != m || face_areas.size() != m || vertex_normals.rows() != n ||
        adjacency.rows() != n || adjacency.cols() != n) {
        throw InvalidInput("field smoothing inputs have inconsistent sizes");
    }
    if (iterations < 0) {
        throw InvalidInput("field smoothing iterations must be non-negative");
    }
    // Flat row-major copies: the one-ring loop reads neighbours at random, one cache line each.
    std::vector<double> zv(static_cast<size_t>(3 * n), 0.0), next(static_cast<size_t>(3 * n));
    std::vector<double> normals(static_cast<size_t>(3 * n));
    for (Eigen::Index v = 0; v < n; ++v) {
        for (int d = 0; d < 3; ++d) {
            normals[3 * v + d] = vertex_normals(v, d);
        }
    }
    // Face → vertex: sequential, each z aligned with the vertex's running sum.
    for (Eigen::Index f = 0; f < m; ++f) {
        const double z[3] = {face_areas[f] * Z(f, 0), face_areas[f] * Z(f, 1),
                             face_areas[f] * Z(f, 2)};
        for (int k = 0; k < 3; ++k) {
            double* dst = &zv[3 * static_cast<size_t>(F(f, k))];
            const double ref[3] = {dst[0], dst[1], dst[2]};
            add_aligned(dst, z, ref);
        }
    }
    for (Eigen::Index v = 0; v < n; ++v) {
        project_unit(&zv[3 * v], &normals[3 * v]);
    }
    const int* outer = adjacency.outerIndexPtr();
    const int* inner = adjacency.innerIndexPtr();
    for (int it = 0; it < iterations; ++it) {
        // Jacobi: reads zv, writes next — vertices are independent.
        parallel_ranges(n, threads, [&](Eigen::Index begin, Eigen::Index end) {
            for (Eigen::Index v = begin; v < end; ++v) {
                const double* self = &zv[3 * v];
                const bool self_zero = dot3(self, self) <= 0.0;
                double sum[3] = {self[0], self[1], self[2]};
                for (int k = outer[v]; k < outer[v + 1]; ++k) {
                    const int u = inner[k];
                    if (u != v) {
                        const double ref[3] = {sum[0], sum[1], sum[2]};
                        add_aligned(sum, &zv[3 * static_cast<size_t>(u)], self_zero ? ref : self);
                    }
                }
                project_unit(sum, &normals[3 * v]);
                next[3 * v] = sum[0];
                next[3 * v + 1] = sum[1];
                next[3 * v + 2] = sum[2];
            }
        });
        zv.swap(next);
    }
    // Vertex → face: mean of the corners aligned with Eq. (1)'s z_f, in the face plane.
    Eigen::MatrixX3d out(m, 3);
    parallel_ranges(m, threads, [&](Eigen::Index begin, Eigen::Index end) {
        for (Eigen::Index f = begin; f < end; ++f) {
            const Vec3 ref = Z.row(f);
            Vec3 sum = Vec3::Zero();
            for (int k = 0; k < 3; ++k) {
                add_aligned(sum.data(), &zv[3 * static_cast<size_t>(F(f, k))], ref.data());
            }
            const Vec3 p0 = V.row(F(f, 0));
            Vec3 nf = (Vec3(V.row(F(f, 1))) - p0).cross(Vec3(V.row(F(f, 2))) - p0);
            const double nlen = nf.norm();
            if (nlen > 0.0) {
                nf /= nlen;
                sum -= sum.dot(nf) * nf;
            }
            const double len = sum.norm();
            out.row(f) = len > 1e-6 ? Vec3(sum / len) : ref;
        }
    });
    return out;
}

} // namespace ramus::geometry
