#include "geometry/curvature/curvature.h"

#include "geometry/error.h"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>

namespace ramus::geometry {
namespace {

using Vec3 = Eigen::Vector3d;

// Rotates the frame (u, v) (normal u × v) rigidly so that its normal becomes n (Rusinkiewicz's
// rot_coord_sys): the minimal rotation about u×v ∧ n.
void rotate_frame(const Vec3& u, const Vec3& v, const Vec3& n, Vec3& ru, Vec3& rv) {
    const Vec3 old_n = u.cross(v);
    const double d = old_n.dot(n);
    if (d <= -1.0 + 1e-12) {
        ru = -u;
        rv = -v;
        return;
    }
    const Vec3 perp = n - d * old_n;
    const Vec3 dperp = (old_n + n) / (1.0 + d);
    ru = u - dperp * perp.dot(u);
    rv = v - dperp * perp.dot(v);
}

// Re-expresses the tensor (a, b, c) given in frame (ou, ov) in the frame (nu, nv) (after rotating
// the new frame into the old tangent plane).
Vec3 project_tensor(const Vec3& ou, const Vec3& ov, const Vec3& abc, const Vec3& nu,
                    const Vec3& nv) {
    Vec3 ru, rv;
    rotate_frame(nu, nv, ou.cross(ov), ru, rv);
    const double u1 = ru.dot(ou), v1 = ru.dot(ov), u2 = rv.dot(ou), v2 = rv.dot(ov);
    const double a = abc[0], b = abc[1], c = abc[2];
    return {a * u1 * u1 + 2.0 * b * u1 * v1 + c * v1 * v1,
            a * u1 * u2 + b * (u1 * v2 + u2 * v1) + c * v1 * v2,
            a * u2 * u2 + 2.0 * b * u2 * v2 + c * v2 * v2};
}

// Eigen-decomposition of [a b; b c]: smaller eigenvalue first, with its unit eigenvector (x, y).
void eig2(const Vec3& abc, double& k1, double& k2, double& x, double& y) {
    const double a = abc[0], b = abc[1], c = abc[2];
    const double mid = 0.5 * (a + c), rad = std::hypot(0.5 * (a - c), b);
    k1 = mid - rad;
    k2 = mid + rad;
    // Eigenvector of k1: (b, k1 − a) or (k1 − c, b), the better conditioned one.
    const double x1 = b, y1 = k1 - a, x2 = k1 - c, y2 = b;
    if (x1 * x1 + y1 * y1 >= x2 * x2 + y2 * y2) {
        x = x1;
        y = y1;
    } else {
        x = x2;
        y = y2;
    }
    const double len = std::hypot(x, y);
    if (len > 0.0) {
        x /= len;
        y /= len;
    } else {
        x = 1.0;
        y = 0.0;
    }
}

} // namespace

Curvature compute_curvature(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    const Eigen::Index n = V.rows(), m = F.rows();
    if (n == 0 || m == 0) {
        throw InvalidInput("mesh has no triangles");
    }
    if (F.minCoeff() < 0 || F.maxCoeff() >= n) {
        throw InvalidInput("triangle vertex index out of range");
    }
    Curvature out;
    // Row-major per-vertex arrays: the face loops touch their corners at random.
    using RowField = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
    // Vertex normals, Max's weights: cross / (|e1|²|e2|²) at each corner.
    RowField N = RowField::Zero(n, 3);
    for (Eigen::Index f = 0; f < m; ++f) {
        const Vec3 p[3] = {V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2))};
        for (int k = 0; k < 3; ++k) {
            const Vec3 e1 = p[(k + 1) % 3] - p[k], e2 = p[(k + 2) % 3] - p[k];
            const double w = e1.squaredNorm() * e2.squaredNorm();
            if (w > 0.0) {
                N.row(F(f, k)) += e1.cross(e2) / w;
            }
        }
    }
    // Vertex frames: u along the first incident edge, projected.
    RowField U = RowField::Zero(n, 3);
    for (Eigen::Index f = 0; f < m; ++f) {
        for (int k = 0; k < 3; ++k) {
            const int v = F(f, k);
            if (U.row(v).squaredNorm() == 0.0) {
                U.row(v) = V.row(F(f, (k + 1) % 3)) - V.row(v);
            }
        }
    }
    for (Eigen::Index v = 0; v < n; ++v) {
        Vec3 nv = N.row(v);
        if (!(nv.norm() > 0.0)) {
            nv = Vec3::UnitZ();
        }
        nv.normalize();
        Vec3 u = U.row(v);
        u -= u.dot(nv) * nv;
        if (!(u.norm() > 1e-300)) {
            u = nv.unitOrthogonal();
        }
        N.row(v) = nv;
        U.row(v) = u.normalized();
    }
    RowField T = RowField::Zero(n, 3);
    Eigen::VectorXd wsum = Eigen::VectorXd::Zero(n);
    for (Eigen::Index f = 0; f < m; ++f) {
        const int idx[3] = {F(f, 0), F(f, 1), F(f, 2)};
        const Vec3 p[3] = {V.row(idx[0]), V.row(idx[1]), V.row(idx[2])};
        const Vec3 e[3] = {p[2] - p[1], p[0] - p[2], p[1] - p[0]};
        const Vec3 cross = e[2].cross(-e[1]);
        const double dbl = cross.norm();
        if (!(dbl > 1e-12 * (e[0].squaredNorm() + e[1].squaredNorm() + e[2].squaredNorm()))) {
            continue;
        }
        const Vec3 nf = cross / dbl;
        const Vec3 fu = e[0].normalized(), fv = nf.cross(fu);
        // Least squares for II = [a b; b c] from II·e = Δn along each edge (in the face frame).
        Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
        Vec3 Atb = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
            const Vec3 dn = Vec3(N.row(idx[(k + 2) % 3])) - Vec3(N.row(idx[(k + 1) % 3]));
            const double eu = e[k].dot(fu), ev = e[k].dot(fv);
            const double du = dn.dot(fu), dv = dn.dot(fv);
            const Eigen::RowVector3d r1(eu, ev, 0.0), r2(0.0, eu, ev);
            AtA += r1.transpose() * r1 + r2.transpose() * r2;
            Atb += r1.transpose() * du + r2.transpose() * dv;
        }
        const Vec3 abc = AtA.ldlt().solve(Atb);
        if (!abc.allFinite()) {
            continue;
        }
        // Mixed Voronoi areas of the corners (Meyer et al. 2003).
        const double area = 0.5 * dbl;
        const double l2[3] = {e[0].squaredNorm(), e[1].squaredNorm(), e[2].squaredNorm()};
        const double dots[3] = {-e[1].dot(e[2]), -e[2].dot(e[0]), -e[0].dot(e[1])}; // at corner k
        double w[3];
        if (dots[0] <= 0.0) {
            w[0] = 0.5 * area;
            w[1] = w[2] = 0.25 * area;
        } else if (dots[1] <= 0.0) {
            w[1] = 0.5 * area;
            w[0] = w[2] = 0.25 * area;
        } else if (dots[2] <= 0.0) {
            w[2] = 0.5 * area;
            w[0] = w[1] = 0.25 * area;
        } else {
            // cot at corner k = dot_k / (2A); corner k's area = (l_j² cot_j... ) / 8 over its two
            // adjacent edges: edge opposite j weighted by cot j.
            const double cot[3] = {dots[0] / dbl, dots[1] / dbl, dots[2] / dbl};
            for (int k = 0; k < 3; ++k) {
                const int j = (k + 1) % 3, i = (k + 2) % 3;
                w[k] = 0.125 * (l2[i] * cot[i] + l2[j] * cot[j]);
            }
        }
        for (int k = 0; k < 3; ++k) {
            const int v = idx[k];
            const Vec3 vu = U.row(v), vn = N.row(v);
            T.row(v) += w[k] * project_tensor(fu, fv, abc, vu, vn.cross(vu)).transpose();
            wsum[v] += w[k];
        }
    }
    out.k_min.resize(n);
    out.k_max.resize(n);
    out.mean.resize(n);
    out.dir_min.resize(n, 3);
    out.dir_max.resize(n, 3);
    for (Eigen::Index v = 0; v < n; ++v) {
        if (wsum[v] > 0.0) {
            T.row(v) /= wsum[v];
        }
        double k1, k2, x, y;
        eig2(T.row(v), k1, k2, x, y);
        const Vec3 u = U.row(v), w = Vec3(N.row(v)).cross(u);
        const Vec3 d1 = x * u + y * w;
        out.k_min[v] = k1;
        out.k_max[v] = k2;
        out.mean[v] = 0.5 * (k1 + k2);
        out.dir_min.row(v) = d1;
        out.dir_max.row(v) = Vec3(N.row(v)).cross(d1);
    }
    out.normals = N;
    out.tensor = T;
    out.frame_u = U;
    return out;
}

Eigen::MatrixX3d face_min_curvature_direction(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                                              const Curvature& curvature,
                                              Eigen::VectorXd* anisotropy) {
    if (curvature.tensor.rows() != V.rows()) {
        throw InvalidInput("curvature belongs to another mesh");
    }
    Eigen::MatrixX3d C(F.rows(), 3);
    if (anisotropy != nullptr) {
        anisotropy->setZero(F.rows());
    }
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const Vec3 p0 = V.row(F(f, 0)), p1 = V.row(F(f, 1)), p2 = V.row(F(f, 2));
        Vec3 fu = p1 - p0;
        Vec3 nf = fu.cross(p2 - p0);
        if (!(nf.norm() > 0.0) || !(fu.norm() > 0.0)) {
            C.row(f) = fu.norm() > 0.0 ? Vec3(fu.normalized()) : Vec3::UnitX();
            continue;
        }
        nf.normalize();
        fu.normalize();
        const Vec3 fv = nf.cross(fu);
        Vec3 sum = Vec3::Zero();
        for (int k = 0; k < 3; ++k) {
            const int v = F(f, k);
            const Vec3 vu = curvature.frame_u.row(v), vn = curvature.normals.row(v);
            sum += project_tensor(vu, vn.cross(vu), curvature.tensor.row(v), fu, fv);
        }
        double k1, k2, x, y;
        eig2(sum / 3.0, k1, k2, x, y);
        C.row(f) = x * fu + y * fv;
        if (anisotropy != nullptr) {
            const double denom = std::abs(k1) + std::abs(k2);
            (*anisotropy)[f] = denom > 0.0 ? (k2 - k1) / denom : 0.0;
        }
    }
    return C;
}

} // namespace ramus::geometry
