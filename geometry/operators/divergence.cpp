#include "geometry/operators/divergence.h"

#include "geometry/error.h"
#include "geometry/operators/gradient.h"
#include "geometry/operators/mass_matrix.h"

namespace ramus::geometry {

Eigen::VectorXd divergence_from_basis(const Eigen::MatrixX3d& basis, const Eigen::VectorXd& areas,
                                      const Eigen::MatrixX3i& F, const Eigen::MatrixX3d& X,
                                      Eigen::Index vertex_count) {
    Eigen::VectorXd div = Eigen::VectorXd::Zero(vertex_count);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const Eigen::RowVector3d x = areas[f] * X.row(f);
        for (int c = 0; c < 3; ++c) {
            div[F(f, c)] -= basis.row(3 * f + c).dot(x);
        }
    }
    return div;
}

Eigen::VectorXd divergence(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F,
                           const Eigen::MatrixX3d& X) {
    if (X.rows() != F.rows()) {
        throw InvalidInput("face vector field has the wrong length");
    }
    return divergence_from_basis(gradient_basis(V, F), face_areas(V, F), F, X, V.rows());
}

} // namespace ramus::geometry
