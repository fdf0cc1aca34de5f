#include "geometry/io/write_mesh.h"

#include "geometry/error.h"
#include "geometry/io/detail/file_bytes.h"

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <string>

namespace ramus::geometry {

namespace {

/// PLY, VTK, GLB and STL store float32: a value beyond its range would be written as inf.
void require_float32(const std::filesystem::path& path, const Mesh& mesh) {
    const auto fail = [&](const std::string& what, Eigen::Index v, double x) {
        char value[32];
        std::snprintf(value, sizeof value, "%.6g", x);
        throw InvalidInput(io_detail::display_name(path) + ": cannot write " + what +
                           " of vertex " + std::to_string(v) + " (" + value +
                           ") as float32 (|x| <= 3.4e38): rescale the mesh");
    };
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
        for (int k = 0; k < 3; ++k) {
            if (!(std::abs(mesh.V(v, k)) <= double(FLT_MAX))) {
                fail(std::string("coordinate ") + "xyz"[k], v, mesh.V(v, k));
            }
        }
    }
    for (const auto& [name, values] : mesh.vertex_fields) {
        for (Eigen::Index v = 0; v < values.size(); ++v) {
            if (!(std::abs(values[v]) <= double(FLT_MAX))) {
                fail("'" + name + "'", v, values[v]);
            }
        }
    }
}

} // namespace

Mesh with_param_fields(Mesh mesh, const ParamFields& fields) {
    const Eigen::Index nv = mesh.V.rows();
    auto check = [nv](Eigen::Index size, const char* what) {
        if (size != nv) {
            throw InvalidInput(std::string("param output '") + what + "' has " +
                               std::to_string(size) + " values for " + std::to_string(nv) +
                               " vertices");
        }
    };
    if (fields.geodesic.size() > 0) {
        check(fields.geodesic.size(), kGeodesicField);
        mesh.vertex_fields[kGeodesicField] = fields.geodesic;
    }
    if (fields.u.size() > 0) {
        check(fields.u.size(), kUField);
        mesh.vertex_fields[kUField] = fields.u;
    }
    if (!fields.feature.empty()) {
        check(static_cast<Eigen::Index>(fields.feature.size()), kFeatureField);
        Eigen::VectorXd feature(nv);
        for (Eigen::Index i = 0; i < nv; ++i) {
            feature[i] = fields.feature[static_cast<std::size_t>(i)];
        }
        mesh.vertex_fields[kFeatureField] = std::move(feature);
    }
    if (fields.branch.size() > 0) {
        check(fields.branch.size(), kBranchField);
        mesh.vertex_fields[kBranchField] = fields.branch.cast<double>();
    }
    if (fields.branch_u.size() > 0) {
        check(fields.branch_u.size(), kBranchUField);
        mesh.vertex_fields[kBranchUField] = fields.branch_u;
    }
    return mesh;
}

void write_mesh(const std::filesystem::path& path, const Mesh& mesh, const WriteOptions& options) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext == ".ply" || ext == ".vtk" || ext == ".glb" || ext == ".stl") {
        require_float32(path, mesh);
    }
    if (ext == ".ply") {
        write_ply(path, mesh, options);
    } else if (ext == ".vtk") {
        write_vtk(path, mesh, options);
    } else if (ext == ".glb") {
        write_glb(path, mesh, options);
    } else if (ext == ".obj") {
        write_obj(path, mesh);
    } else if (ext == ".off") {
        write_off(path, mesh);
    } else if (ext == ".stl") {
        write_stl(path, mesh);
    } else {
        throw IoError(io_detail::display_name(path) +
                      ": unknown output format (expected .ply .vtk .glb .obj .off .stl)");
    }
}

void write_param_mesh(const std::filesystem::path& path, const Mesh& mesh,
                      const ParamFields& fields, const WriteOptions& options) {
    write_mesh(path, with_param_fields(mesh, fields), options);
}

} // namespace ramus::geometry
