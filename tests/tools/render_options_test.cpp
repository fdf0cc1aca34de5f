// tools/app/cli_options and the mesh conversion of tools/app/frame_renderer (no device).
#include "passes/frame/scene_mesh.h"
#include "tools/app/cli_options.h"

#include <cmath>
#include <gtest/gtest.h>
#include <stdexcept>

using ramus::app::parse_camera;
using ramus::app::parse_image_size;

TEST(RenderOptions, ParsesSizes) {
    const auto s = parse_image_size("1920x1080");
    EXPECT_EQ(s.width, 1920u);
    EXPECT_EQ(s.height, 1080u);
    EXPECT_EQ(parse_image_size("1X1").width, 1u);
    EXPECT_EQ(parse_image_size("16384x16384").height, 16384u); // exactly 2^28 pixels
    for (const char* bad :
         {"", "x", "0x0", "0x10", "10x0", "16385x1", "100000x100000", "16384x16385", "-1x5", "5x-1",
          "1.5x2", "12x", "x12", "1e3x2", "99999999999999999999x1", " 10x10"}) {
        EXPECT_THROW(parse_image_size(bad), std::invalid_argument) << bad;
    }
}

TEST(RenderOptions, ParsesCamera) {
    const auto c = parse_camera("45,-10.5");
    EXPECT_FLOAT_EQ(c.azimuth_deg, 45.0f);
    EXPECT_FLOAT_EQ(c.elevation_deg, -10.5f);
    EXPECT_EQ(c.distance, 0.0f);
    EXPECT_FLOAT_EQ(parse_camera("0,0,12.5").distance, 12.5f);
    for (const char* bad :
         {"", "1", "1,2,3,4", "a,b", "1,inf", "1,nan", "1,90", "1,2,0", "1,2,-1", "1,,2"}) {
        EXPECT_THROW(parse_camera(bad), std::invalid_argument) << bad;
    }
}

TEST(RenderOptions, AreaWeightedNormalsOfATetrahedronCorner) {
    // Corner of the unit cube's tetrahedron: three right triangles meeting at the origin, each
    // of area 1/2, with outward normals -x, -y, -z; the slanted face has area sqrt(3)/2 and
    // normal (1,1,1)/sqrt(3). At the origin the area-weighted sum is -(1,1,1)/2 -> -(1,1,1)/sqrt3.
    Eigen::MatrixX3d V(4, 3);
    V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1;
    Eigen::MatrixX3i F(4, 3);
    F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3;
    const Eigen::MatrixX3d N = ramus::frame::area_weighted_normals(V, F);
    const double k = 1.0 / std::sqrt(3.0);
    EXPECT_NEAR(N(0, 0), -k, 1e-12);
    EXPECT_NEAR(N(0, 1), -k, 1e-12);
    EXPECT_NEAR(N(0, 2), -k, 1e-12);
    // Vertex 1 = (1,0,0): faces -y (area 1/2), -z (area 1/2) and the slanted one (sqrt3/2):
    // sum of (b-a)x(c-a) = (0,-1,0) + (0,0,-1) + (1,1,1) = (1,0,0).
    EXPECT_NEAR(N(1, 0), 1.0, 1e-12);
    EXPECT_NEAR(N(1, 1), 0.0, 1e-12);
    EXPECT_NEAR(N(1, 2), 0.0, 1e-12);
    for (int v = 0; v < 4; ++v) {
        EXPECT_NEAR(N.row(v).norm(), 1.0, 1e-12);
    }
}

TEST(RenderOptions, MeshVerticesCarryTheAttribute) {
    ramus::geometry::Mesh mesh;
    mesh.V.resize(3, 3);
    mesh.V << 0, 0, 0, 1, 0, 0, 0, 1, 0;
    mesh.F.resize(1, 3);
    mesh.F << 0, 1, 2;
    mesh.vertex_fields["u"] = Eigen::Vector3d(0.25, 0.5, 0.75);
    mesh.vertex_fields["g"] = Eigen::Vector3d(1, 2, 3);
    const auto by_default = ramus::frame::mesh_vertices(mesh);
    EXPECT_FLOAT_EQ(by_default[1].attribute, 0.5f);
    EXPECT_FLOAT_EQ(by_default[2].normal[2], 1.0f);
    EXPECT_FLOAT_EQ(ramus::frame::mesh_vertices(mesh, "g")[2].attribute, 3.0f);
    EXPECT_THROW(ramus::frame::mesh_vertices(mesh, "missing"), std::invalid_argument);
    EXPECT_EQ(ramus::frame::mesh_indices(mesh), (std::vector<std::uint32_t>{0, 1, 2}));
}
