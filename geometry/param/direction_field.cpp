#include "geometry/param/direction_field.h"

#include "geometry/error.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ramus::geometry {
namespace {

using Vec3 = Eigen::Vector3d;

inline Vec3 aligned(const Vec3& x, const Vec3& ref) {
    return x.dot(ref) < 0.0 ? Vec3(-x) : x;
}

} // namespace

Eigen::MatrixX3d orient_field(const Eigen::MatrixX3d& C, const Eigen::MatrixX3d& gradient_G,
                              const Eigen::VectorXd* anisotropy) {
    if (C.rows() != gradient_G.rows() || (anisotropy && anisotropy->size() != C.rows())) {
        throw InvalidInput("direction field and gradient have different face counts");
    }
    Eigen::MatrixX3d Z(C.rows(), 3);
    for (Eigen::Index f = 0; f < C.rows(); ++f) {
        const Vec3 g = gradient_G.row(f);
        const double d = C.row(f).dot(g);
        Vec3 z = std::isfinite(d) && d < 0.0 ? Vec3(-C.row(f)) : Vec3(C.row(f));
        const double glen = g.norm();
        if (anisotropy != nullptr && glen > 0.0 && std::isfinite(glen)) {
            // Trust C where it is anisotropic and where its sign choice is clear: the sign is
            // ambiguous where c ⟂ g (the crotch of a junction), and there g decides.
            // Both factors saturate at 1/2 (an anisotropy of 1/2 is κ_max = 3κ_min; |cos| of 1/2
            // is 60°), so ordinary tubes and bends keep the pure C.
            const double a = std::clamp(2.0 * (*anisotropy)[f], 0.0, 1.0) *
                             std::clamp(2.0 * std::abs(d) / glen, 0.0, 1.0);
            const Vec3 blend = a * z + (1.0 - a) * (g / glen);
            const double len = blend.norm();
            z = len > 1e-9 ? Vec3(blend / len) : z;
        }
        Z.row(f) = z;
    }
    return Z;
}

Eigen::MatrixX3d smooth_field(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                              const Eigen::MatrixX3d& Z,
                              const Eigen::SparseMatrix<double>& adjacency,
                              const Eigen::MatrixX3d& vertex_normals,
                              const Eigen::VectorXd& face_areas, int iterations) {
    const Eigen::Index n = V.rows(), m = F.rows();
    if (Z.rows() != m || face_areas.size() != m || vertex_normals.rows() != n ||
        adjacency.rows() != n || adjacency.cols() != n) {
        throw InvalidInput("field smoothing inputs have inconsistent sizes");
    }
    if (iterations < 0) {
        throw InvalidInput("field smoothing iterations must be non-negative");
    }
    // Row-major: the one-ring loop reads neighbours at random, one cache line per vector.
    using RowField = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
    RowField zv = RowField::Zero(n, 3);
    for (Eigen::Index f = 0; f < m; ++f) {
        const Vec3 z = face_areas[f] * Vec3(Z.row(f));
        for (int k = 0; k < 3; ++k) {
            const int v = F(f, k);
            zv.row(v) += aligned(z, zv.row(v)).transpose();
        }
    }
    auto project = [&](RowField& X) {
        for (Eigen::Index v = 0; v < n; ++v) {
            const Vec3 nv = vertex_normals.row(v);
            Vec3 x = X.row(v);
            x -= x.dot(nv) * nv;
            const double len = x.norm();
            X.row(v) = len > 0.0 ? Vec3(x / len) : Vec3::Zero();
        }
    };
    project(zv);
    RowField next(n, 3);
    const int* outer = adjacency.outerIndexPtr();
    const int* inner = adjacency.innerIndexPtr();
    for (int it = 0; it < iterations; ++it) {
        for (Eigen::Index v = 0; v < n; ++v) {
            const Vec3 self = zv.row(v);
            Vec3 sum = self;
            for (int k = outer[v]; k < outer[v + 1]; ++k) {
                const int u = inner[k];
                if (u != v) {
                    sum += aligned(zv.row(u), self.squaredNorm() > 0.0 ? self : sum);
                }
            }
            next.row(v) = sum;
        }
        project(next);
        zv.swap(next);
    }
    Eigen::MatrixX3d out(m, 3);
    for (Eigen::Index f = 0; f < m; ++f) {
        const Vec3 ref = Z.row(f);
        Vec3 sum = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
            sum += aligned(zv.row(F(f, k)), ref);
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
    return out;
}

} // namespace ramus::geometry
