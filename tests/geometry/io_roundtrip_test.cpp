// Write-then-read round trips for every writer/reader pair, with the param fields.
#include "geometry/error.h"
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"
#include "io_test_support.h"

#include <gtest/gtest.h>

namespace ramus::geometry {
namespace {

using test::TempDir;

// An irregular mesh with coordinates that are not exactly representable as float, and fields.
Mesh sample_mesh() {
    Mesh m = test::octahedron();
    m.V *= 1.2345678901234;
    m.V(0, 1) = 0.1;
    m.V(3, 2) = -1e-3;
    ParamFields p;
    p.geodesic = Eigen::VectorXd::LinSpaced(6, 0.0, 2.5) + Eigen::VectorXd::Constant(6, 1.0 / 3.0);
    p.u = p.geodesic.array().sqrt();
    p.feature = {3, 0, 1, 1, 2, 0};
    Mesh out = with_param_fields(m, p);
    return out;
}

Eigen::MatrixX3d as_float(const Eigen::MatrixX3d& V) {
    return V.cast<float>().cast<double>();
}
Eigen::VectorXd as_float(const Eigen::VectorXd& x) {
    return x.cast<float>().cast<double>();
}

void expect_same(const Mesh& expected, const Mesh& got, bool float_precision,
                 const std::vector<std::string>& fields) {
    ASSERT_EQ(got.V.rows(), expected.V.rows());
    ASSERT_EQ(got.F.rows(), expected.F.rows());
    EXPECT_EQ(got.F, expected.F);
    if (float_precision) {
        EXPECT_EQ(got.V, as_float(expected.V));
    } else {
        EXPECT_EQ(got.V, expected.V);
    }
    for (const std::string& name : fields) {
        ASSERT_TRUE(got.vertex_fields.count(name)) << "missing field " << name;
        const Eigen::VectorXd& want = expected.vertex_fields.at(name);
        if (float_precision) {
            EXPECT_EQ(got.vertex_fields.at(name), as_float(want)) << name;
        } else {
            EXPECT_EQ(got.vertex_fields.at(name), want) << name;
        }
    }
}

TEST(IoRoundTrip, PlyBinaryKeepsMeshAndParamFields) {
    TempDir dir;
    const Mesh mesh = sample_mesh();
    write_mesh(dir.file("m.ply"), mesh);
    const Mesh back = read_mesh(dir.file("m.ply"));
    expect_same(mesh, back, true, {"geodesic", "u", "feature"});
    EXPECT_EQ(back.vertex_fields.size(), 3u);
}

TEST(IoRoundTrip, PlyAsciiKeepsMeshAndParamFields) {
    TempDir dir;
    const Mesh mesh = sample_mesh();
    write_mesh(dir.file("m.ply"), mesh, {.ascii = true});
    const Mesh back = read_mesh(dir.file("m.ply"));
    expect_same(mesh, back, true, {"geodesic", "u", "feature"});
}

TEST(IoRoundTrip, PlyHeaderFollowsTheContract) {
    TempDir dir;
    write_mesh(dir.file("m.ply"), sample_mesh());
    std::ifstream in(dir.file("m.ply"), std::ios::binary);
    std::string header;
    for (std::string line; std::getline(in, line) && line != "end_header";) {
        if (line.rfind("comment", 0) != 0) {
            header += line + "\n";
        }
    }
    EXPECT_EQ(header, "ply\nformat binary_little_endian 1.0\nelement vertex 6\n"
                      "property float x\nproperty float y\nproperty float z\n"
                      "property float geodesic\nproperty float u\nproperty uchar feature\n"
                      "element face 8\nproperty list uchar int vertex_indices\n");
}

TEST(IoRoundTrip, PlyExtraFieldsOnlyOnRequest) {
    TempDir dir;
    Mesh mesh = sample_mesh();
    mesh.vertex_fields["curvature"] = Eigen::VectorXd::LinSpaced(6, -1.0, 1.0);
    write_mesh(dir.file("plain.ply"), mesh);
    EXPECT_EQ(read_mesh(dir.file("plain.ply")).vertex_fields.count("curvature"), 0u);
    write_mesh(dir.file("extra.ply"), mesh, {.extra_fields = true});
    expect_same(mesh, read_mesh(dir.file("extra.ply")), true,
                {"geodesic", "u", "feature", "curvature"});
}

TEST(IoRoundTrip, VtkBinaryAndAscii) {
    TempDir dir;
    const Mesh mesh = sample_mesh();
    write_mesh(dir.file("b.vtk"), mesh);
    expect_same(mesh, read_mesh(dir.file("b.vtk")), true, {"geodesic", "u", "feature"});
    write_mesh(dir.file("a.vtk"), mesh, {.ascii = true});
    expect_same(mesh, read_mesh(dir.file("a.vtk")), true, {"geodesic", "u", "feature"});
}

TEST(IoRoundTrip, GlbKeepsFieldsAndTexcoords) {
    TempDir dir;
    const Mesh mesh = sample_mesh();
    write_mesh(dir.file("m.glb"), mesh);
    const Mesh back = read_mesh(dir.file("m.glb"));
    expect_same(mesh, back, true, {"geodesic", "u", "feature"});
}

TEST(IoRoundTrip, ObjKeepsUAndGeodesicInTexcoords) {
    TempDir dir;
    const Mesh mesh = sample_mesh();
    write_mesh(dir.file("m.obj"), mesh);
    const Mesh back = read_mesh(dir.file("m.obj"));
    expect_same(mesh, back, false, {"geodesic", "u"});
    EXPECT_EQ(back.vertex_fields.count("feature"), 0u);
}

TEST(IoRoundTrip, OffIsExact) {
    TempDir dir;
    const Mesh mesh = sample_mesh();
    write_mesh(dir.file("m.off"), mesh);
    expect_same(mesh, read_mesh(dir.file("m.off")), false, {});
}

TEST(IoRoundTrip, StlRewelsTheSoup) {
    TempDir dir;
    const Mesh mesh = sample_mesh();
    write_mesh(dir.file("m.stl"), mesh);
    const Mesh back = read_mesh(dir.file("m.stl"));
    // Vertices are numbered in order of first appearance in the face list: here 0,2,4,1,3,5.
    ASSERT_EQ(back.V.rows(), 6);
    ASSERT_EQ(back.F.rows(), 8);
    for (Eigen::Index t = 0; t < 8; ++t) {
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(Eigen::RowVector3d(back.V.row(back.F(t, k))),
                      Eigen::RowVector3d(as_float(mesh.V).row(mesh.F(t, k))));
        }
    }
}

TEST(IoRoundTrip, ParamFieldsOfWrongLengthAreRejected) {
    ParamFields p;
    p.u = Eigen::VectorXd::Zero(5);
    EXPECT_THROW(with_param_fields(test::octahedron(), p), InvalidInput);
    TempDir dir;
    EXPECT_THROW(write_mesh(dir.file("m.xyz"), test::octahedron()), IoError);
}

} // namespace
} // namespace ramus::geometry
