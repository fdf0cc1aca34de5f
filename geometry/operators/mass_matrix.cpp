#include "geometry/operators/mass_matrix.h"

#include "geometry/error.h"
#include "geometry/operators/triangle_geometry.h"

namespace ramus::geometry {

Eigen::VectorXd face_areas(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    if (F.size() > 0 && (F.minCoeff() < 0 || F.maxCoeff() >= V.rows())) {
        throw InvalidInput("triangle vertex index out of range");
    }
    Eigen::VectorXd A(F.rows());
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        A[f] = 0.5 * detail::guarded_double_area(V.row(F(f, 0)), V.row(F(f, 1)), V.row(F(f, 2)));
    }
    return A;
}

Eigen::VectorXd lumped_mass(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    const Eigen::VectorXd A = face_areas(V, F);
    Eigen::VectorXd M = Eigen::VectorXd::Zero(V.rows());
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            M[F(f, k)] += A[f] / 3.0;
        }
    }
    return M;
}

} // namespace ramus::geometry
