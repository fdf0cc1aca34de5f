// Loading and cleaning the real meshes of ../shared/data/meshes: the counts must match
// SOURCES.md (components, boundary loops, manifoldness, winding), and the STL / OFF / OBJ
// originals must give the same mesh as their PLY conversions. Skipped where the data is absent.
#include "geometry/io/read_mesh.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/topology.h"
#include "tests/support/shared_data.h"

#include <gtest/gtest.h>

namespace ramus::geometry {
namespace {

struct RealMesh {
    const char* name;
    long triangles;
    long vertices;
    long boundary_loops;
    long components;
    bool inward;
    const char* original; // same model in another format, or nullptr
};

std::ostream& operator<<(std::ostream& os, const RealMesh& m) {
    return os << m.name;
}

// From the summary table of SOURCES.md.
const RealMesh kRealMeshes[] = {
    {"aorta_bifurcation_closed", 12932, 6468, 0, 1, true, "aorta_bifurcation_closed.stl"},
    {"aorta_bifurcation_open", 11887, 6068, 3, 1, true, "aorta_bifurcation_open.stl"},
    {"carotid_bifurcation_open", 11594, 5829, 3, 1, true, "carotid_bifurcation_open.stl"},
    {"cerebral_tree_open", 80979, 40571, 9, 1, false, "cerebral_tree_open.stl"},
    {"aortic_arch_open", 41176, 20730, 5, 1, true, "aortic_arch_open.stl"},
    {"coronary_tree_closed", 44110, 22057, 0, 1, false, "coronary_tree_closed.stl"},
    {"pulmonary_tree_capped", 219556, 109780, 0, 1, false, nullptr},
    {"coronary_aneurysms_capped", 137972, 68988, 0, 1, false, nullptr},
    {"fertility", 46388, 23188, 0, 1, false, "fertility.off"},
    {"octopus", 33872, 16944, 0, 4, false, "octopus.obj"},
};

class RealMeshTest : public ::testing::TestWithParam<RealMesh> {};

TEST_P(RealMeshTest, CleaningFindsTheDocumentedTopology) {
    const RealMesh& expected = GetParam();
    const auto path = test::shared_mesh(std::string(expected.name) + ".ply");
    RAMUS_REQUIRE_SHARED_FILE(path);
    Mesh mesh = read_mesh(path);
    ASSERT_EQ(mesh.F.rows(), expected.triangles);
    ASSERT_EQ(mesh.V.rows(), expected.vertices);

    Mesh all = mesh;
    const CleanReport r = clean_mesh(all, {.components = ComponentSelection::all});
    EXPECT_EQ(r.vertices_welded, 0);
    EXPECT_EQ(r.faces_removed_degenerate, 0);
    EXPECT_EQ(r.faces_removed_duplicate, 0);
    EXPECT_EQ(r.non_manifold_edges, 0);
    EXPECT_EQ(r.non_manifold_vertices, 0);
    EXPECT_EQ(r.components, expected.components);
    EXPECT_EQ(r.boundary_loops, expected.boundary_loops);
    EXPECT_EQ(r.faces_flipped, 0); // "every mesh here is consistently oriented"
    EXPECT_EQ(r.orientation_conflicts, 0);
    // Inward meshes are reversed as a whole; outward ones (every part of octopus) untouched.
    EXPECT_EQ(r.flipped_to_outward, expected.inward ? 1 : 0);
    EXPECT_EQ(r.faces_flipped_to_outward, expected.inward ? expected.triangles : 0);
    EXPECT_GT(r.signed_volume, 0.0);
    EXPECT_EQ(all.F.rows(), expected.triangles);

    // The output topology agrees with the report, and every vertex is manifold.
    const Topology t(all.F);
    EXPECT_EQ(static_cast<long>(t.boundary_loops().size()), expected.boundary_loops);
    EXPECT_EQ(t.component_count(), expected.components);
    int manifold = 0;
    long ring_errors = 0;
    for (int v = 0; v < t.vertex_count(); ++v) {
        manifold += t.is_manifold_vertex(v) ? 1 : 0;
        // Ordered fans: face k is (v, ring[k], ring[k+1]) in its own winding.
        const auto ring = t.one_ring(v);
        const auto faces = t.vertex_faces(v);
        const bool open = t.is_boundary_vertex(v);
        if (ring.size() != faces.size() + (open ? 1 : 0)) {
            ++ring_errors;
            continue;
        }
        for (std::size_t k = 0; k < faces.size(); ++k) {
            const int a = ring[k];
            const int b = ring[(k + 1) % ring.size()];
            bool found = false;
            for (int c = 0; c < 3; ++c) {
                found = found || (all.F(faces[k], c) == v && all.F(faces[k], (c + 1) % 3) == a &&
                                  all.F(faces[k], (c + 2) % 3) == b);
            }
            ring_errors += found ? 0 : 1;
        }
    }
    EXPECT_EQ(manifold, t.vertex_count());
    EXPECT_EQ(ring_errors, 0);

    // Default: only the largest component is kept (octopus: the body, 33,104 triangles).
    Mesh largest = mesh;
    const CleanReport rl = clean_mesh(largest);
    EXPECT_EQ(rl.components_kept, 1);
    if (expected.components == 4) {
        EXPECT_EQ(largest.F.rows(), 33104);
    } else {
        EXPECT_EQ(largest.F, all.F);
    }
}

TEST_P(RealMeshTest, OriginalFormatGivesTheSameMesh) {
    const RealMesh& expected = GetParam();
    if (expected.original == nullptr) {
        GTEST_SKIP() << "no original kept for " << expected.name;
    }
    const auto ply = test::shared_mesh(std::string(expected.name) + ".ply");
    const auto original = test::shared_mesh(expected.original);
    RAMUS_REQUIRE_SHARED_FILE(ply);
    RAMUS_REQUIRE_SHARED_FILE(original);
    const Mesh a = read_mesh(ply);
    const Mesh b = read_mesh(original);
    // The PLY stores float positions; the originals may be text with more digits.
    EXPECT_EQ(a.V, b.V.cast<float>().cast<double>());
    EXPECT_EQ(a.F, b.F);
    Mesh ca = a;
    Mesh cb = b;
    const CleanReport ra = clean_mesh(ca, {.components = ComponentSelection::all});
    const CleanReport rb = clean_mesh(cb, {.components = ComponentSelection::all});
    EXPECT_EQ(ra.components, rb.components);
    EXPECT_EQ(ra.boundary_loops, rb.boundary_loops);
    EXPECT_EQ(ra.flipped_to_outward, rb.flipped_to_outward);
    EXPECT_EQ(rb.vertices_welded, 0);
    EXPECT_EQ(ca.F, cb.F);
}

INSTANTIATE_TEST_SUITE_P(SharedMeshes, RealMeshTest, ::testing::ValuesIn(kRealMeshes),
                         [](const auto& info) { return std::string(info.param.name); });

} // namespace
} // namespace ramus::geometry
