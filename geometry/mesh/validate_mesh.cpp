#include "geometry/mesh/validate_mesh.h"

#include "geometry/error.h"

#include <Eigen/Geometry>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

namespace ramus::geometry {

namespace {

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}

} // namespace

void validate_mesh(const Mesh& mesh, std::string_view name) {
    const std::string prefix = std::string(name) + ": ";
    if (mesh.V.rows() == 0) {
        throw InvalidInput(prefix + "no vertices");
    }
    if (mesh.F.rows() == 0) {
        throw InvalidInput(prefix + "no triangles");
    }
    for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) {
        for (int k = 0; k < 3; ++k) {
            const double x = mesh.V(i, k);
            if (!std::isfinite(x)) {
                throw InvalidInput(prefix + "vertex " + std::to_string(i) + " has a non-finite " +
                                   "xyz"[k] + " coordinate (" + (std::isnan(x) ? "nan" : "inf") +
                                   ")");
            }
            // Positions go to the GPU and into the outputs as float32.
            if (std::abs(x) > double(FLT_MAX)) {
                throw InvalidInput(prefix + "vertex " + std::to_string(i) + " has " + "xyz"[k] +
                                   " = " + number(x) + ", outside the float32 range (|x| <= " +
                                   number(double(FLT_MAX)) + "): rescale the mesh");
            }
        }
    }
    if ((mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).norm() == 0.0) {
        throw InvalidInput(prefix + "all " + std::to_string(mesh.V.rows()) +
                           " vertices coincide (the mesh has no extent)");
    }
    const Eigen::Index nv = mesh.V.rows();
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            const int v = mesh.F(f, k);
            if (v < 0 || v >= nv) {
                throw InvalidInput(prefix + "triangle " + std::to_string(f) +
                                   " references vertex " + std::to_string(v) + " but there are " +
                                   std::to_string(nv) + " vertices");
            }
        }
    }
    // Some triangle must have area: a mesh of only degenerate triangles draws nothing.
    bool any_area = false;
    for (Eigen::Index f = 0; f < mesh.F.rows() && !any_area; ++f) {
        const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose();
        const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose();
        const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose();
        any_area = (b - a).cross(c - a).squaredNorm() > 0.0;
    }
    if (!any_area) {
        throw InvalidInput(prefix + "all " + std::to_string(mesh.F.rows()) +
                           " triangles are degenerate (zero area): there is no surface");
    }
    for (const auto& [field, values] : mesh.vertex_fields) {
        if (values.size() != nv) {
            throw InvalidInput(prefix + "vertex field '" + field + "' has " +
                               std::to_string(values.size()) + " values for " + std::to_string(nv) +
                               " vertices");
        }
        for (Eigen::Index i = 0; i < nv; ++i) {
            if (!std::isfinite(values[i])) {
                throw InvalidInput(prefix + "vertex field '" + field + "' is " +
                                   (std::isnan(values[i]) ? "nan" : "inf") + " at vertex " +
                                   std::to_string(i) + " (the first non-finite value)");
            }
        }
    }
}

} // namespace ramus::geometry
