#include "geometry/mesh/mesh_scale.h"

#include "geometry/mesh/topology.h"

#include <Eigen/Geometry>
#include <cmath>

namespace ramus::geometry {
namespace {

double det3(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    return a.dot(b.cross(c));
}

} // namespace

MeshScale measure_mesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    if (V.rows() == 0 || F.rows() == 0) {
        return {};
    }
    return measure_mesh(V, F, Topology(F, V.rows()));
}

MeshScale measure_mesh(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                       const Topology& topology) {
    MeshScale m;
    if (V.rows() == 0 || F.rows() == 0) {
        return m;
    }
    const Eigen::Vector3d o = V.colwise().mean().transpose();
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const Eigen::Vector3d a = V.row(F(f, 0)).transpose() - o;
        const Eigen::Vector3d b = V.row(F(f, 1)).transpose() - o;
        const Eigen::Vector3d c = V.row(F(f, 2)).transpose() - o;
        m.area += 0.5 * (b - a).cross(c - a).norm();
        m.open_volume += det3(a, b, c) / 6.0;
    }
    m.volume = m.open_volume;
    for (const std::vector<int>& loop : topology.boundary_loops()) {
        if (loop.size() < 3) {
            continue;
        }
        ++m.boundary_loops;
        Eigen::Vector3d c = Eigen::Vector3d::Zero();
        for (int v : loop) {
            c += V.row(v).transpose();
        }
        c = c / double(loop.size()) - o;
        // The loop follows its faces' half-edges a -> b; the cap triangle (b, a, c) continues the
        // orientation across the boundary.
        for (std::size_t i = 0; i < loop.size(); ++i) {
            const Eigen::Vector3d a = V.row(loop[i]).transpose() - o;
            const Eigen::Vector3d b = V.row(loop[(i + 1) % loop.size()]).transpose() - o;
            m.volume += det3(b, a, c) / 6.0;
        }
    }
    const double diagonal = (V.colwise().maxCoeff() - V.colwise().minCoeff()).norm();
    m.radius = m.area > 0.0 && m.volume != 0.0 ? 2.0 * std::abs(m.volume) / m.area : 0.0;
    if (!(m.radius > 0.0) || !std::isfinite(m.radius)) {
        m.radius = diagonal > 0.0 ? 0.05 * diagonal : 1.0;
    }
    return m;
}

} // namespace ramus::geometry
