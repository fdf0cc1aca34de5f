#include "passes/frame/scene_mesh.h"
#include "engine/core/error.h"

#include "geometry/io/write_mesh.h"
#include "geometry/mesh/mesh_scale.h"
#include "passes/composite_pass.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <Eigen/Geometry>

namespace ramus::frame {

Eigen::MatrixX3d area_weighted_normals(const Eigen::MatrixX3d& V, const Eigen::MatrixX3i& F) {
    Eigen::MatrixX3d N = Eigen::MatrixX3d::Zero(V.rows(), 3);
    for (Eigen::Index f = 0; f < F.rows(); ++f) {
        const Eigen::Vector3d a = V.row(F(f, 0));
        const Eigen::Vector3d b = V.row(F(f, 1));
        const Eigen::Vector3d c = V.row(F(f, 2));
        // |(b-a)x(c-a)| is twice the area: the unnormalized face normal is area-weighted.
        const Eigen::RowVector3d n = (b - a).cross(c - a).transpose();
        for (int k = 0; k < 3; ++k) {
            N.row(F(f, k)) += n;
        }
    }
    for (Eigen::Index v = 0; v < N.rows(); ++v) {
        const double len = N.row(v).norm();
        if (len > 0.0) {
            N.row(v) /= len;
        }
    }
    return N;
}

std::vector<engine::MeshVertex> mesh_vertices(const geometry::Mesh& mesh,
                                              const std::string& attribute_field) {
    const Eigen::Index n = mesh.V.rows();
    const Eigen::VectorXd* attribute = nullptr;
    if (!attribute_field.empty()) {
        const auto it = mesh.vertex_fields.find(attribute_field);
        if (it == mesh.vertex_fields.end()) {
            throw std::invalid_argument("mesh has no vertex field '" + attribute_field + "'");
        }
        attribute = &it->second;
    } else if (const auto it = mesh.vertex_fields.find("u"); it != mesh.vertex_fields.end()) {
        attribute = &it->second;
    }
    if (attribute && attribute->size() != n) {
        throw engine::Error("vertex field length does not match the vertex count");
    }
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            if (mesh.F(f, k) < 0 || mesh.F(f, k) >= n) {
                throw engine::Error("mesh face index out of range");
            }
        }
    }
    Eigen::MatrixX3d N = area_weighted_normals(mesh.V, mesh.F);
    if (geometry::measure_mesh(mesh.V, mesh.F).inward()) {
        N = -N;
    }
    std::vector<engine::MeshVertex> out(static_cast<std::size_t>(n));
    for (Eigen::Index v = 0; v < n; ++v) {
        engine::MeshVertex& mv = out[static_cast<std::size_t>(v)];
        for (int k = 0; k < 3; ++k) {
            mv.position[k] = static_cast<float>(mesh.V(v, k));
            mv.normal[k] = static_cast<float>(N(v, k));
        }
        mv.attribute = attribute ? static_cast<float>((*attribute)(v)) : 0.0f;
    }
    return out;
}

std::vector<std::uint32_t> mesh_indices(const geometry::Mesh& mesh) {
    std::vector<std::uint32_t> out;
    out.reserve(static_cast<std::size_t>(mesh.F.rows()) * 3);
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        for (int k = 0; k < 3; ++k) {
            if (mesh.F(f, k) < 0) {
                throw engine::Error("mesh has a negative face index");
            }
            out.push_back(static_cast<std::uint32_t>(mesh.F(f, k)));
        }
    }
    return out;
}

engine::GpuMesh upload_mesh(engine::Context& context, const geometry::Mesh& mesh,
                            const std::string& attribute_field) {
    const std::vector<engine::MeshVertex> vertices = mesh_vertices(mesh, attribute_field);
    const std::vector<std::uint32_t> indices = mesh_indices(mesh);
    return engine::GpuMesh(context, vertices, indices);
}

std::string style_scalar_spec(const StyleSettings& settings) {
    return (settings.params.styles & passes::kStyleBranches) != 0 ? geometry::kBranchField
                                                                  : settings.scalar;
}

std::vector<float> resolve_vertex_scalar(const geometry::Mesh& mesh, const std::string& spec) {
    const auto n = static_cast<std::size_t>(mesh.V.rows());
    const auto from_field = [&](const Eigen::VectorXd& f) {
        if (static_cast<std::size_t>(f.size()) != n) {
            throw engine::Error("scalar field length does not match the vertex count");
        }
        std::vector<float> out(n);
        for (std::size_t i = 0; i < n; ++i) {
            out[i] = static_cast<float>(f(static_cast<Eigen::Index>(i)));
        }
        return out;
    };
    if (spec.empty()) {
        // "feature" (param's 0/1/2/3 point classes) and "branch" (tree ids) are categorical,
        // branch_u is the tree's own coordinate: none is the default scalar field.
        for (const auto& [name, field] : mesh.vertex_fields) {
            if (name != geometry::kUField && name != geometry::kFeatureField &&
                name != geometry::kBranchField && name != geometry::kBranchUField) {
                return from_field(field);
            }
        }
        if (const auto it = mesh.vertex_fields.find("u"); it != mesh.vertex_fields.end()) {
            return from_field(it->second);
        }
        return std::vector<float>(n, 0.0f);
    }
    if (const auto it = mesh.vertex_fields.find(spec); it != mesh.vertex_fields.end()) {
        return from_field(it->second);
    }
    if (spec == geometry::kBranchField) {
        throw engine::Error("the branches style needs the vessel tree's 'branch' vertex field: "
                            "render a PLY written by `ramus param`, or add --features auto");
    }
    std::ifstream in(spec);
    if (!in) {
        throw engine::Error("--scalar: '" + spec +
                            "' is neither a vertex field of the mesh nor a readable file");
    }
    std::vector<float> out;
    double x = 0.0;
    while (out.size() <= n && in >> x) {
        if (!std::isfinite(x)) {
            throw engine::Error("--scalar: " + spec + " holds a non-finite value");
        }
        out.push_back(static_cast<float>(x));
    }
    if (!in.eof() && out.size() <= n) {
        throw engine::Error("--scalar: " + spec + " holds a value that is not a number");
    }
    if (out.size() != n) {
        throw engine::Error("--scalar: " + spec + " must hold one value per vertex (" +
                            std::to_string(n) + ")");
    }
    return out;
}

} // namespace ramus::frame
