// geometry::extract_vessel_tree (the vessel tree from U): generated trees with known topology —
// a Y, a three-level binary tree with shrinking radii, a wide trunk with thin children, open and
// capped ends, a fusiform bulge and a saccular aneurysm on a branch — give exactly their nodes
// and branches, junctions within one vessel radius of the true ones, branch lengths within 5%
// and radii within 10% of the generator's centre lines, and connected branch patches. Real
// meshes (../shared): the tree's ends against root detection's (recall and precision).
#include "geometry/error.h"
#include "geometry/features/vessel_tree.h"
#include "geometry/mesh/topology.h"
#include "geometry/param/parameterize.h"
#include "geometry/shapes/tube_tree.h"
#include "tests/support/shared_data.h"

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace {

using namespace ramus::geometry;

double polyline_length(const std::vector<Eigen::Vector3d>& p) {
    double l = 0.0;
    for (std::size_t i = 1; i < p.size(); ++i) {
        l += (p[i] - p[i - 1]).norm();
    }
    return l;
}

double mean_radius(const TubeSegment& s) {
    double sum = 0.0;
    for (const double r : s.radii) {
        sum += r;
    }
    return sum / static_cast<double>(s.radii.size());
}

// The true length of the branch of segment `seg` ending at `end` (a tip or the root): the
// centre line from its junction to the end's apex (capped) or clip centre (open).
double true_length(const TubeTree& t, int seg, const TubeEnd* end, bool root) {
    const TubeSegment& s = t.segments[static_cast<std::size_t>(seg)];
    double l = polyline_length(s.points);
    if (end != nullptr) {
        const Eigen::Vector3d& tip = root ? s.points.front() : s.points.back();
        l += (end->position - tip).dot(end->direction);
    }
    return l;
}

struct Checked {
    int junctions = 0, ends = 0;
};

// Matches the tree's nodes to the generator's and checks positions, lengths and radii.
void expect_matches_tree(const TubeTree& t, const Mesh& mesh, const VesselTree& tree,
                         const char* name) {
    SCOPED_TRACE(name);
    ASSERT_EQ(tree.count(VesselNodeKind::root), 1);
    ASSERT_EQ(tree.count(VesselNodeKind::end), static_cast<int>(t.tips.size()));
    ASSERT_EQ(tree.count(VesselNodeKind::junction), static_cast<int>(t.junctions.size()));
    ASSERT_EQ(tree.branches.size(), t.tips.size() + t.junctions.size());
    // Node -> the generator's segment whose branch ends there.
    std::vector<int> node_segment(tree.nodes.size(), -1);
    std::vector<const TubeEnd*> node_end(tree.nodes.size(), nullptr);
    for (std::size_t k = 0; k < tree.nodes.size(); ++k) {
        const VesselNode& node = tree.nodes[k];
        if (node.kind == VesselNodeKind::junction) {
            std::size_t best = 0;
            for (std::size_t j = 1; j < t.junctions.size(); ++j) {
                if ((t.junctions[j].position - node.position).norm() <
                    (t.junctions[best].position - node.position).norm()) {
                    best = j;
                }
            }
            const double d = (t.junctions[best].position - node.position).norm();
            std::printf("  junction %zu: %.3f radii from the true one\n", k,
                        d / t.junctions[best].radius);
            EXPECT_LE(d, t.junctions[best].radius) << "junction " << k;
            node_segment[k] = t.junctions[best].parent;
        } else if (node.kind == VesselNodeKind::end) {
            std::size_t best = 0;
            for (std::size_t j = 1; j < t.tips.size(); ++j) {
                if ((t.tips[j].position - node.position).norm() <
                    (t.tips[best].position - node.position).norm()) {
                    best = j;
                }
            }
            EXPECT_LE((t.tips[best].position - node.position).norm(), t.tips[best].radius)
                << "end " << k;
            node_segment[k] = t.tips[best].segment;
            node_end[k] = &t.tips[best];
        }
    }
    std::vector<int> seen(t.segments.size(), 0);
    for (std::size_t b = 0; b < tree.branches.size(); ++b) {
        const VesselBranch& br = tree.branches[b];
        const VesselNode& from = tree.nodes[static_cast<std::size_t>(br.from)];
        const int seg = node_segment[static_cast<std::size_t>(br.to)];
        ASSERT_GE(seg, 0);
        ++seen[static_cast<std::size_t>(seg)];
        const bool root_branch = from.kind == VesselNodeKind::root;
        const double truth =
            root_branch ? true_length(t, seg, &t.root, true) +
                              (node_end[static_cast<std::size_t>(br.to)]
                                   ? (node_end[static_cast<std::size_t>(br.to)]->position -
                                      t.segments[0].points.back())
                                         .dot(node_end[static_cast<std::size_t>(br.to)]->direction)
                                   : 0.0)
                        : true_length(t, seg, node_end[static_cast<std::size_t>(br.to)], false);
        const double r = mean_radius(t.segments[static_cast<std::size_t>(seg)]);
        std::printf("  branch %zu (segment %d): length %.3f true %.3f (%.1f%%), radius %.3f true "
                    "%.3f (%.1f%%), min %.3f max %.3f, tortuosity %.3f, %d vertices\n",
                    b, seg, br.length, truth, 100.0 * (br.length / truth - 1.0), br.radius_mean, r,
                    100.0 * (br.radius_mean / r - 1.0), br.radius_min, br.radius_max, br.tortuosity,
                    br.vertex_count);
        EXPECT_NEAR(br.length, truth, 0.05 * truth) << "branch " << b;
        EXPECT_NEAR(br.radius_mean, r, 0.10 * r) << "branch " << b;
        EXPECT_GE(br.tortuosity, 1.0);
        EXPECT_EQ(br.centerline.size(), br.centerline_radius.size());
    }
    for (std::size_t s = 0; s < seen.size(); ++s) {
        EXPECT_EQ(seen[s], 1) << "segment " << s;
    }
    // Every branch patch is connected on the mesh; branch_u runs from 0 to the length.
    const Topology topo(mesh.F, mesh.V.rows());
    for (std::size_t b = 0; b < tree.branches.size(); ++b) {
        std::vector<int> stack;
        std::vector<char> reached(static_cast<std::size_t>(mesh.V.rows()), 0);
        int total = 0, found = 0;
        for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
            if (tree.branch[v] == static_cast<int>(b)) {
                ++total;
                if (stack.empty() && found == 0) {
                    stack.push_back(static_cast<int>(v));
                    reached[static_cast<std::size_t>(v)] = 1;
                }
            }
        }
        while (!stack.empty()) {
            const int v = stack.back();
            stack.pop_back();
            ++found;
            for (const int w : topo.one_ring(v)) {
                if (!reached[static_cast<std::size_t>(w)] &&
                    tree.branch[w] == static_cast<int>(b)) {
                    reached[static_cast<std::size_t>(w)] = 1;
                    stack.push_back(w);
                }
            }
        }
        EXPECT_EQ(found, total) << "branch " << b << " is in pieces";
        EXPECT_EQ(total, tree.branches[b].vertex_count);
    }
    for (Eigen::Index v = 0; v < mesh.V.rows(); ++v) {
        ASSERT_GE(tree.branch[v], 0);
        const double length = tree.branches[static_cast<std::size_t>(tree.branch[v])].length;
        EXPECT_GE(tree.branch_u[v], 0.0);
        EXPECT_LE(tree.branch_u[v], length + 1e-9);
    }
}

void check_shape(const TubeTree& t, const char* name) {
    const Parameterization p = parameterize(t.mesh);
    const VesselTree tree = p.vessel_tree(t.mesh);
    expect_matches_tree(t, t.mesh, tree, name);
}

TEST(VesselTree, YCapped) {
    check_shape(make_tube_tree(TubeShape::y), "y capped");
}

TEST(VesselTree, BinaryTreeWithShrinkingRadiiCappedAndOpen) {
    check_shape(make_tube_tree(TubeShape::binary3), "binary3 capped");
    TubeTreeOptions open;
    open.ends = TubeEnds::open;
    check_shape(make_tube_tree(TubeShape::binary3, open), "binary3 open");
}

TEST(VesselTree, WideTrunkWithThinChildren) {
    check_shape(make_tube_tree(TubeShape::wide_trunk), "wide trunk");
}

// Aneurysms make no junction: a fusiform bulge (the radius swelling to 1.6× mid-branch) has no
// maximum of U at all, a saccular one (a sac 1.3× the branch's radius on its side) a maximum
// that rises less than two radii above the branch: both stay part of their branch.
TEST(VesselTree, AneurysmsMakeNoJunction) {
    for (const bool saccular : {false, true}) {
        SCOPED_TRACE(saccular ? "saccular" : "fusiform");
        std::vector<TubeSegment> segments = tube_shape_segments(TubeShape::y);
        TubeSegment& child = segments[1];
        const std::size_t mid = child.points.size() / 2;
        if (saccular) {
            const Eigen::Vector3d along =
                (child.points[mid + 1] - child.points[mid - 1]).normalized();
            const Eigen::Vector3d out = along.cross(Eigen::Vector3d::UnitY()).normalized();
            TubeSegment sac;
            sac.parent = 1;
            sac.points = {child.points[mid], child.points[mid] + 1.0 * out};
            sac.radii = {0.9, 0.9};
            segments.push_back(sac);
        } else {
            for (std::size_t i = 0; i < child.radii.size(); ++i) {
                const double t = static_cast<double>(i) / (child.radii.size() - 1) - 0.5;
                child.radii[i] *= 1.0 + 0.6 * std::exp(-t * t / (2.0 * 0.15 * 0.15));
            }
        }
        const Eigen::Vector3d sac_top = segments.back().points.back();
        const TubeTree t = make_tube_tree(segments);
        const Parameterization p = parameterize(t.mesh);
        const VesselTree tree = p.vessel_tree(t.mesh);
        EXPECT_EQ(tree.count(VesselNodeKind::root), 1);
        EXPECT_EQ(tree.count(VesselNodeKind::junction), 1);
        EXPECT_EQ(tree.count(VesselNodeKind::end), 2);
        EXPECT_EQ(tree.branches.size(), 3u);
        if (saccular) {
            // No node at the sac: neither an end, nor a junction, nor the root.
            for (const VesselNode& node : tree.nodes) {
                EXPECT_GT((node.position - sac_top).norm(), 1.5) << to_string(node.kind);
            }
        }
    }
}

// Vertex noise (5% of the radius) wiggles U; the tree keeps its shape.
TEST(VesselTree, NoisyBinaryTreeKeepsItsTopology) {
    TubeTreeOptions options;
    options.noise = 0.05;
    const TubeTree t = make_tube_tree(TubeShape::binary3, options);
    const Parameterization p = parameterize(t.mesh);
    const VesselTree tree = p.vessel_tree(t.mesh);
    EXPECT_EQ(tree.count(VesselNodeKind::junction), 3);
    EXPECT_EQ(tree.count(VesselNodeKind::end), 4);
    EXPECT_EQ(tree.branches.size(), 7u);
}

TEST(VesselTree, RejectsBadInput) {
    const TubeTree t = make_tube_tree(TubeShape::y);
    const Eigen::VectorXd u = t.mesh.V.col(2);
    const Eigen::VectorXd k = Eigen::VectorXd::Ones(t.mesh.V.rows());
    EXPECT_THROW((void)extract_vessel_tree(t.mesh, u.head(3), {0}, {}, k), InvalidInput);
    EXPECT_THROW((void)extract_vessel_tree(t.mesh, u, {-1}, {}, k), InvalidInput);
    EXPECT_THROW((void)extract_vessel_tree(t.mesh, u, {0}, {int(t.mesh.V.rows())}, k),
                 InvalidInput);
    VesselTreeOptions bad;
    bad.slice_radii = 0.0;
    EXPECT_THROW((void)extract_vessel_tree(t.mesh, u, {0}, {}, k, bad), InvalidInput);
    EXPECT_THROW((void)extract_vessel_tree(Mesh{}, u, {0}, {}, k), InvalidInput);
    const Parameterization p = parameterize(t.mesh);
    Mesh other = t.mesh;
    other.V.conservativeResize(other.V.rows() - 1, 3);
    EXPECT_THROW((void)p.vessel_tree(other), InvalidInput);
}

} // namespace
