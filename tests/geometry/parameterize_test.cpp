// geometry::parameterize (the one parameterization every tool uses) and the critical points of U:
// analytic height functions, generated trees with known tips, the user root, the fallback rule,
// several components, and reroot on the kept factorizations.
#include "geometry/error.h"
#include "geometry/features/u_critical_points.h"
#include "geometry/mesh/clean.h"
#include "geometry/mesh/topology.h"
#include "geometry/param/parameterize.h"
#include "geometry/shapes/primitives.h"
#include "geometry/shapes/tube_tree.h"

#include <Eigen/Core>
#include <cmath>
#include <gtest/gtest.h>

namespace {

using namespace ramus::geometry;

TEST(CriticalPoints, HeightOnASphereHasOneMinimumAndOneMaximum) {
    const Mesh sphere = make_icosphere(1.0, 3);
    const UCriticalPoints c = count_critical_points(sphere.F, sphere.V.col(2));
    EXPECT_EQ(c.minima, 1);
    EXPECT_EQ(c.maxima, 1);
    EXPECT_EQ(c.saddles, 0);
}

TEST(CriticalPoints, HeightAcrossAnUprightTorusHasTwoSaddles) {
    const Mesh torus = make_torus(2.0, 0.6, 48, 24);
    // The height along x, the torus lying in z = 0 seen from the side: one minimum, one
    // maximum and a saddle on each side of the hole (tilted slightly: no two heights equal).
    const Eigen::VectorXd f = torus.V.col(0) + 1e-3 * torus.V.col(1);
    const UCriticalPoints c = count_critical_points(torus.F, f);
    EXPECT_EQ(c.minima, 1);
    EXPECT_EQ(c.maxima, 1);
    EXPECT_EQ(c.saddles, 2);
}

TEST(CriticalPoints, APlateauCountsOnceAndAConstantNone) {
    const Mesh plane = make_plane_patch(1.0, 1.0, 8, 8);
    // f = max(0, |p - centre| - 0.2): a flat minimum disc of several vertices.
    Eigen::VectorXd f(plane.V.rows());
    for (Eigen::Index v = 0; v < f.size(); ++v) {
        const double r = std::hypot(plane.V(v, 0) - 0.5, plane.V(v, 1) - 0.5);
        f[v] = std::max(0.0, r - 0.2);
    }
    EXPECT_EQ(count_critical_points(plane.F, f).minima, 1);
    EXPECT_EQ(count_critical_points(plane.F, Eigen::VectorXd::Ones(f.size())).minima, 0);
    EXPECT_EQ(count_critical_points(plane.F, Eigen::VectorXd::Ones(f.size())).maxima, 0);
    // Non-finite values (other components) are ignored.
    f[0] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(count_critical_points(plane.F, f).minima, 1);
    EXPECT_THROW((void)count_critical_points(plane.F, Eigen::VectorXd::Ones(3)), InvalidInput);
}

TEST(Parameterize, GeneratedTreeHasItsRootAndOneMaximumPerTip) {
    TubeTreeOptions options;
    options.target_triangles = 12000;
    const TubeTree tree = make_tube_tree(TubeShape::binary3, options);
    const Parameterization p = parameterize(tree.mesh);
    ASSERT_EQ(p.roots.size(), 1u);
    EXPECT_EQ(p.root_source, "auto");
    EXPECT_TRUE(p.fallback_roots.empty());
    const Eigen::Vector3d root = tree.mesh.V.row(p.roots[0]).transpose();
    EXPECT_LT((root - tree.root.position).norm(), 2.0 * tree.root.radius);
    EXPECT_EQ(p.U[p.roots[0]], 0.0);
    EXPECT_EQ(p.critical.minima, 1);
    EXPECT_EQ(p.critical.maxima, int(tree.tips.size()));
    EXPECT_EQ(p.feature_endpoints.size(), tree.tips.size());
    EXPECT_EQ(p.feature[std::size_t(p.roots[0])], std::uint8_t(Feature::root));
    EXPECT_GT(p.timings.total, 0.0);
}

TEST(Parameterize, UserRootAndRerootEqualAFreshParameterization) {
    TubeTreeOptions options;
    options.target_triangles = 8000;
    const TubeTree tree = make_tube_tree(TubeShape::y, options);
    ParameterizeOptions user;
    user.root = 17;
    const Parameterization p = parameterize(tree.mesh, user);
    EXPECT_EQ(p.root_source, "user");
    EXPECT_EQ(p.roots[0], 17);
    EXPECT_EQ(p.U[17], 0.0);
    const Parameterization moved = p.reroot(300);
    ParameterizeOptions fresh_options;
    fresh_options.root = 300;
    const Parameterization fresh = parameterize(tree.mesh, fresh_options);
    EXPECT_EQ(moved.roots[0], 300);
    EXPECT_LT((moved.U - fresh.U).cwiseAbs().maxCoeff(), 1e-9 * fresh.U.maxCoeff());
    EXPECT_LT((moved.G - fresh.G).cwiseAbs().maxCoeff(), 1e-9 * fresh.G.maxCoeff());
    EXPECT_EQ(moved.feature_endpoints, fresh.feature_endpoints);
    EXPECT_EQ(moved.critical.minima, fresh.critical.minima);
    EXPECT_THROW((void)p.reroot(-1), InvalidInput);
    EXPECT_THROW((void)p.reroot(int(tree.mesh.V.rows())), InvalidInput);
    ParameterizeOptions bad;
    bad.root = int(tree.mesh.V.rows());
    EXPECT_THROW((void)parameterize(tree.mesh, bad), InvalidInput);
    EXPECT_THROW((void)parameterize(Mesh{}), InvalidInput);
}

TEST(Parameterize, OneUseAndOneThreadGiveTheSameParameterization) {
    // Three ways through parameterize: the default (the solver's mesh-only part built beside
    // root detection, the source's Poisson matrix at the first solve), one use (the heat
    // factorization released after its solve) and one thread (all in turn, the source set
    // known before the factorizations). A capped and an open root (a cap's and a loop's
    // Dirichlet variants).
    for (const bool open : {false, true}) {
        TubeTreeOptions options;
        options.target_triangles = 8000;
        if (open) {
            options.open_end_indices = {0};
        }
        const TubeTree tree = make_tube_tree(TubeShape::binary3, options);
        const Parameterization reference = parameterize(tree.mesh);
        ParameterizeOptions once;
        once.reusable = false;
        ParameterizeOptions serial;
        serial.use_threads(1);
        for (const ParameterizeOptions& o : {once, serial}) {
            const Parameterization p = parameterize(tree.mesh, o);
            EXPECT_EQ(p.roots, reference.roots);
            EXPECT_EQ(p.source_set, reference.source_set);
            EXPECT_LE((p.G - reference.G).cwiseAbs().maxCoeff(), 1e-12 * reference.G.maxCoeff());
            EXPECT_LE((p.U - reference.U).cwiseAbs().maxCoeff(), 1e-12 * reference.U.maxCoeff());
            EXPECT_EQ(p.feature_endpoints, reference.feature_endpoints);
        }
        const Parameterization used = parameterize(tree.mesh, once);
        EXPECT_THROW((void)used.reroot(3), InvalidInput);
        EXPECT_NO_THROW((void)reference.reroot(3));
        // One use frees every factorization after U: the solver refuses another solve, and
        // what needs no factor (the tree, the curvature) still works.
        EXPECT_THROW((void)used.solver(0).geodesic().distance(3), SolverError);
        EXPECT_THROW((void)used.solver(0).geodesic().solve_poisson(
                         Eigen::VectorXd::Zero(tree.mesh.V.rows())),
                     SolverError);
        EXPECT_EQ(used.vessel_tree(tree.mesh).nodes.size(),
                  reference.vessel_tree(tree.mesh).nodes.size());
    }
}

// clean_mesh's Topology handed to parameterize (as `ramus param` does) changes nothing, and one
// that describes another mesh is not used.
TEST(Parameterize, CleaningsTopologyGivesTheSameParameterization) {
    TubeTreeOptions options;
    options.target_triangles = 8000;
    options.open_end_indices = {0};
    Mesh mesh = make_tube_tree(TubeShape::binary3, options).mesh;
    CleanOptions keep;
    keep.keep_topology = true;
    CleanReport cleaned = clean_mesh(mesh, keep);
    ASSERT_NE(cleaned.topology, nullptr);
    const Parameterization reference = parameterize(mesh);
    const Parameterization given = parameterize(mesh, cleaned.topology);
    const Parameterization other =
        parameterize(mesh, std::make_shared<const Topology>(make_icosphere(1.0, 2).F));
    for (const Parameterization* p : {&given, &other}) {
        EXPECT_EQ(p->roots, reference.roots);
        EXPECT_EQ(p->source_set, reference.source_set);
        EXPECT_EQ(p->G, reference.G);
        EXPECT_EQ(p->U, reference.U);
        EXPECT_EQ(p->feature, reference.feature);
    }
}

TEST(Parameterize, ABlobGetsTheFallbackRootAndEachComponentItsOwn) {
    // A tree and a sphere (no end-points: the fallback rule) in one mesh.
    TubeTreeOptions options;
    options.target_triangles = 6000;
    const TubeTree tree = make_tube_tree(TubeShape::y, options);
    Mesh sphere = make_icosphere(1.0, 2);
    sphere.V.col(0).array() += 50.0;
    Mesh both;
    both.V.resize(tree.mesh.V.rows() + sphere.V.rows(), 3);
    both.V << tree.mesh.V, sphere.V;
    both.F.resize(tree.mesh.F.rows() + sphere.F.rows(), 3);
    both.F << tree.mesh.F, (sphere.F.array() + int(tree.mesh.V.rows())).matrix();
    const Parameterization p = parameterize(both);
    ASSERT_EQ(p.roots.size(), 2u);
    ASSERT_EQ(p.fallback_roots.size(), 1u);
    EXPECT_EQ(p.roots[1], p.fallback_roots[0]);
    EXPECT_EQ(p.component_of(p.roots[1]), 1);
    // The fallback is the vertex farthest from the sphere's centroid: on the sphere, distance 1.
    const Eigen::Vector3d centre(50.0, 0.0, 0.0);
    EXPECT_NEAR((both.V.row(p.roots[1]).transpose() - centre).norm(), 1.0, 1e-9);
    EXPECT_EQ(p.U[p.roots[1]], 0.0);
    EXPECT_TRUE(std::isfinite(p.U.maxCoeff()));
    // A new source in the sphere leaves the tree's U alone.
    const Parameterization q = p.reroot(int(tree.mesh.V.rows()) + 5);
    EXPECT_EQ(q.U.head(tree.mesh.V.rows()), p.U.head(tree.mesh.V.rows()));
    EXPECT_EQ(q.roots[0], p.roots[0]);
}

} // namespace

namespace ramus::geometry {
namespace {

// The source as a set (issue 13): an automatic root on a boundary loop is that whole loop — U
// and G are 0 on all of it (constant on the inlet), U has one minimum region and is ≥ 0; a
// source inside a vessel stays one vertex with one minimum.
TEST(Parameterize, OpenRootIsItsWholeLoopAndInteriorSourcesOneMinimum) {
    for (const TubeShape shape : {TubeShape::y, TubeShape::binary3}) {
        TubeTreeOptions options;
        options.target_triangles = 10000;
        options.open_end_indices = {0}; // the root's end is clipped open
        const TubeTree tree = make_tube_tree(shape, options);
        const Parameterization p = parameterize(tree.mesh);
        ASSERT_EQ(p.source_kind, "loop");
        ASSERT_GT(p.source_vertices(), 8);
        ASSERT_EQ(int(p.source_set.size()), p.source_vertices());
        for (const int v : p.source_set) {
            EXPECT_EQ(p.U[v], 0.0);
            EXPECT_EQ(p.G[v], 0.0);
        }
        EXPECT_GE(p.U.minCoeff(), 0.0);
        EXPECT_EQ(p.critical.minima, 1);
        EXPECT_EQ(p.critical.maxima, int(tree.tips.size()));
        EXPECT_EQ(p.feature_endpoints.size(), tree.tips.size());
        // A source half-way along the tree: one vertex, U = 0 there only, one minimum.
        Eigen::Index mid = 0;
        (p.G.array() - 0.4 * p.G.maxCoeff()).abs().minCoeff(&mid);
        const Parameterization q = p.reroot(int(mid));
        EXPECT_EQ(q.source_kind, "vertex");
        EXPECT_TRUE(q.source_set.empty());
        EXPECT_EQ(q.U[mid], 0.0);
        EXPECT_GE(q.U.minCoeff(), 0.0);
        EXPECT_EQ(q.critical.minima, 1) << "interior source " << mid;
    }
}

} // namespace
} // namespace ramus::geometry
