#include "tools/app/viewer/picking.h"

#include <cmath>
#include <limits>

namespace ramus::app::viewer {

std::optional<int> pick_vertex(const geometry::Mesh& mesh, const engine::CameraMatrices& camera,
                               double x, double y, std::uint32_t width, std::uint32_t height) {
    if (width == 0 || height == 0 || mesh.F.rows() == 0) {
        return std::nullopt;
    }
    const glm::dmat4 inv = glm::inverse(glm::dmat4(camera.projection) * glm::dmat4(camera.view));
    const double nx = 2.0 * (x + 0.5) / width - 1.0; // Vulkan NDC: y down like the window
    const double ny = 2.0 * (y + 0.5) / height - 1.0;
    glm::dvec4 a = inv * glm::dvec4(nx, ny, 0.0, 1.0);
    glm::dvec4 b = inv * glm::dvec4(nx, ny, 1.0, 1.0);
    const glm::dvec3 origin = glm::dvec3(a) / a.w;
    const glm::dvec3 dir = glm::normalize(glm::dvec3(b) / b.w - origin);

    double best_t = std::numeric_limits<double>::infinity();
    Eigen::Index best_face = -1;
    glm::dvec3 best_hit{0.0};
    const auto vertex = [&](Eigen::Index f, int k) {
        const auto r = mesh.V.row(mesh.F(f, k));
        return glm::dvec3(r(0), r(1), r(2));
    };
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
        const glm::dvec3 p0 = vertex(f, 0), p1 = vertex(f, 1), p2 = vertex(f, 2);
        const glm::dvec3 e1 = p1 - p0, e2 = p2 - p0;
        const glm::dvec3 pv = glm::cross(dir, e2);
        const double det = glm::dot(e1, pv);
        if (std::abs(det) < 1e-300) {
            continue;
        }
        const double inv_det = 1.0 / det;
        const glm::dvec3 tv = origin - p0;
        const double u = glm::dot(tv, pv) * inv_det;
        if (u < 0.0 || u > 1.0) {
            continue;
        }
        const glm::dvec3 qv = glm::cross(tv, e1);
        const double v = glm::dot(dir, qv) * inv_det;
        if (v < 0.0 || u + v > 1.0) {
            continue;
        }
        const double t = glm::dot(e2, qv) * inv_det;
        if (t > 0.0 && t < best_t) {
            best_t = t;
            best_face = f;
            best_hit = origin + t * dir;
        }
    }
    if (best_face < 0) {
        return std::nullopt;
    }
    int best = mesh.F(best_face, 0);
    double best_d = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        const double d = glm::length(vertex(best_face, k) - best_hit);
        if (d < best_d) {
            best_d = d;
            best = mesh.F(best_face, k);
        }
    }
    return best;
}

std::optional<glm::vec2> project_point(const engine::CameraMatrices& camera, const glm::vec3& p,
                                       std::uint32_t width, std::uint32_t height) {
    const glm::vec4 clip = camera.projection * camera.view * glm::vec4(p, 1.0f);
    if (clip.w <= 1e-6f) {
        return std::nullopt;
    }
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return glm::vec2((ndc.x + 1.0f) * 0.5f * width, (ndc.y + 1.0f) * 0.5f * height);
}

} // namespace ramus::app::viewer
