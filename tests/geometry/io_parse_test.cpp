// Format details of the readers, on small hand-written files.
#include "geometry/error.h"
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"
#include "io_test_support.h"

#include <gtest/gtest.h>

namespace ramus::geometry {
namespace {

using test::TempDir;

TEST(IoObj, PolygonsNegativeIndicesAndCornerForms) {
    TempDir dir;
    const auto path = dir.write("m.obj", "# a quad and a triangle\n"
                                         "o thing\n"
                                         "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0 1.0\n"
                                         "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
                                         "vn 0 0 1\n"
                                         "usemtl none\ns off\n"
                                         "f 1/1/1 2/2/1 3/3/1 4/4/1\n"
                                         "v 0.5 0.5 1e0\r\n"
                                         "f -4//1 -3//1 -1//1\n"
                                         "l 1 2\n");
    const Mesh m = read_mesh(path);
    ASSERT_EQ(m.V.rows(), 5);
    ASSERT_EQ(m.F.rows(), 3);
    Eigen::MatrixX3i expected(3, 3);
    expected << 0, 1, 2, 0, 2, 3, 1, 2, 4;
    EXPECT_EQ(m.F, expected);
    EXPECT_EQ(m.V(4, 2), 1.0);
    // Vertex 4 has no vt, so the texture coordinates are not per vertex: no fields.
    EXPECT_TRUE(m.vertex_fields.empty());
}

TEST(IoObj, PerVertexTexcoordsBecomeFields) {
    TempDir dir;
    const auto path = dir.write("m.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                         "vt 0.25 0.5\nvt 0.75 0.5\nvt 0.5 1\n"
                                         "f 1/1 2/2 3/3\n");
    const Mesh m = read_mesh(path);
    ASSERT_EQ(m.vertex_fields.count("tex_u"), 1u);
    EXPECT_EQ(m.vertex_fields.at("tex_u"), Eigen::Vector3d(0.25, 0.75, 0.5));
    EXPECT_EQ(m.vertex_fields.at("tex_v"), Eigen::Vector3d(0.5, 0.5, 1.0));
}

TEST(IoOff, CommentsCountsOnTheirOwnLineColoursAndQuads) {
    TempDir dir;
    const auto path = dir.write("m.off", "COFF # with colours\n"
                                         "# vertices faces edges\n"
                                         "\n"
                                         "4 1 0\n"
                                         "0 0 0 255 0 0 255\n"
                                         "1 0 0 255 0 0 255\n"
                                         "1 1 0 255 0 0 255\n"
                                         "0 1 0 255 0 0 255 # last\n"
                                         "4 0 1 2 3 0.5 0.5 0.5\n");
    const Mesh m = read_mesh(path);
    ASSERT_EQ(m.V.rows(), 4);
    ASSERT_EQ(m.F.rows(), 2);
    EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
    const auto same_line = dir.write("s.off", "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
    EXPECT_EQ(read_mesh(same_line).F.rows(), 1);
}

TEST(IoStl, AsciiAndBinaryWithSolidHeader) {
    TempDir dir;
    const auto ascii = dir.write("a.stl", "solid thing\n"
                                          "  facet normal 0 0 1\n    outer loop\n"
                                          "      vertex 0 0 0\n      vertex 1 0 0\n"
                                          "      vertex 0 1 0\n    endloop\n  endfacet\n"
                                          "  facet normal 0 0 1\n    outer loop\n"
                                          "      vertex 1 0 0\n      vertex 1 1 0\n"
                                          "      vertex 0 1 0\n    endloop\n  endfacet\n"
                                          "endsolid thing\n");
    const Mesh a = read_mesh(ascii);
    EXPECT_EQ(a.V.rows(), 4); // shared corners welded
    EXPECT_EQ(a.F.rows(), 2);
    EXPECT_EQ(a.F.row(1), Eigen::RowVector3i(1, 3, 2));

    // A binary STL whose 80-byte header starts with "solid": size decides, not the prefix.
    std::string bytes = "solid but binary";
    bytes.resize(80, ' ');
    io_detail::store(bytes, std::uint32_t{1}, false);
    for (const float x : {0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 2.f, 0.f, 0.f, 0.f, 3.f, 0.f}) {
        io_detail::store(bytes, x, false);
    }
    bytes += std::string(2, '\0');
    const Mesh b = read_mesh(dir.write("b.stl", bytes));
    ASSERT_EQ(b.F.rows(), 1);
    EXPECT_EQ(b.V.row(1), Eigen::RowVector3d(2, 0, 0));
    EXPECT_EQ(b.V.row(2), Eigen::RowVector3d(0, 3, 0));
}

TEST(IoPly, BigEndianWithMixedTypesExtraElementsAndQuads) {
    TempDir dir;
    std::string bytes = "ply\r\nformat binary_big_endian 1.0\r\n"
                        "comment mixed types\r\n"
                        "element material 1\r\nproperty list uchar float rgb\r\n"
                        "element vertex 4\r\nproperty double x\r\nproperty float y\r\n"
                        "property list uchar int skipped\r\nproperty int16 z\r\n"
                        "property uint8 label\r\n"
                        "element face 1\r\nproperty uint16 flags\r\n"
                        "property list uint ushort vertex_index\r\nend_header\r\n";
    using io_detail::store;
    store(bytes, std::uint8_t{3}, true);
    for (int i = 0; i < 3; ++i) {
        store(bytes, 0.5f, true);
    }
    const double xs[4] = {0.0, 1.0, 1.0, 0.0};
    const float ys[4] = {0.f, 0.f, 1.f, 1.f};
    for (int i = 0; i < 4; ++i) {
        store(bytes, xs[i], true);
        store(bytes, ys[i], true);
        store(bytes, std::uint8_t{2}, true);
        store(bytes, std::int32_t{7}, true);
        store(bytes, std::int32_t{8}, true);
        store(bytes, static_cast<std::int16_t>(-i), true);
        store(bytes, static_cast<std::uint8_t>(10 + i), true);
    }
    store(bytes, std::uint16_t{9}, true);
    store(bytes, std::uint32_t{4}, true);
    for (const std::uint16_t v : {0, 1, 2, 3}) {
        store(bytes, v, true);
    }
    const Mesh m = read_mesh(dir.write("be.ply", bytes));
    ASSERT_EQ(m.V.rows(), 4);
    ASSERT_EQ(m.F.rows(), 2);
    EXPECT_EQ(m.V.row(2), Eigen::RowVector3d(1, 1, -2));
    EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(0, 2, 3));
    ASSERT_EQ(m.vertex_fields.size(), 1u);
    EXPECT_EQ(m.vertex_fields.at("label"), Eigen::Vector4d(10, 11, 12, 13));
}

TEST(IoPly, LittleEndianAndAsciiDecodeTheSameValues) {
    TempDir dir;
    const std::string header = "element vertex 3\nproperty float32 x\nproperty float32 y\n"
                               "property float32 z\nproperty char c\nproperty uint u\n"
                               "element face 1\nproperty list int8 int32 vertex_indices\n"
                               "end_header\n";
    std::string le = "ply\nformat binary_little_endian 1.0\n" + header;
    std::string text = "ply\nformat ascii 1.0\n" + header;
    const float p[3][3] = {{0.1f, 0.f, 0.f}, {1.f, 0.f, 0.f}, {0.f, 1.f, -0.25f}};
    for (int i = 0; i < 3; ++i) {
        for (const float x : p[i]) {
            io_detail::store(le, x, false);
        }
        io_detail::store(le, static_cast<std::int8_t>(-1 - i), false);
        io_detail::store(le, static_cast<std::uint32_t>(4000000000u), false);
    }
    io_detail::store(le, std::int8_t{3}, false);
    for (const std::int32_t v : {0, 1, 2}) {
        io_detail::store(le, v, false);
    }
    text += "0.1 0 0 -1 4000000000\n1 0 0 -2 4000000000\n0 1 -0.25 -3 4000000000\n3 0 1 2\n";
    const Mesh a = read_mesh(dir.write("le.ply", le));
    const Mesh b = read_mesh(dir.write("ascii.ply", text));
    EXPECT_EQ(a.V, b.V);
    EXPECT_EQ(a.F, b.F);
    EXPECT_EQ(a.V(0, 0), static_cast<double>(0.1f));
    EXPECT_EQ(a.vertex_fields.at("c"), Eigen::Vector3d(-1, -2, -3));
    EXPECT_EQ(a.vertex_fields.at("u"), b.vertex_fields.at("u"));
    EXPECT_EQ(a.vertex_fields.at("u")[0], 4000000000.0);
}

// The binary reader's fast paths (a vertex element of scalars only, a face element of one
// integer list) against its general loop (an extra list on the vertices, an extra scalar on the
// faces), big-endian, uint32 indices with a uint16 count, a quad and a pentagon: the same mesh
// and fields; an index above 2^31 - 1 is out of range on both.
TEST(IoPly, BinaryFastPathsMatchTheGeneralReader) {
    TempDir dir;
    using io_detail::store;
    const auto write = [&](bool general, std::uint32_t bad_index) {
        std::string bytes = "ply\nformat binary_big_endian 1.0\nelement vertex 6\n"
                            "property float x\nproperty float y\nproperty double z\n"
                            "property uint16 w\n";
        bytes += general ? "property list uchar int skip\n" : "";
        bytes += "element face 2\n";
        bytes += general ? "property uchar flags\n" : "";
        bytes += "property list uint16 uint32 vertex_indices\nend_header\n";
        for (int i = 0; i < 6; ++i) {
            store(bytes, 0.5f * float(i), true);
            store(bytes, float(i % 2), true);
            store(bytes, -0.25 * i, true);
            store(bytes, static_cast<std::uint16_t>(100 + i), true);
            if (general) {
                store(bytes, std::uint8_t{1}, true);
                store(bytes, std::int32_t{-5}, true);
            }
        }
        const std::vector<std::vector<std::uint32_t>> faces = {{0, 1, 2, 3},
                                                               {1, 2, 3, 4, bad_index}};
        for (const auto& f : faces) {
            if (general) {
                store(bytes, std::uint8_t{7}, true);
            }
            store(bytes, static_cast<std::uint16_t>(f.size()), true);
            for (const std::uint32_t v : f) {
                store(bytes, v, true);
            }
        }
        return dir.write(general ? "general.ply" : "fast.ply", bytes);
    };
    const Mesh fast = read_mesh(write(false, 5));
    const Mesh general = read_mesh(write(true, 5));
    ASSERT_EQ(fast.F.rows(), 5); // 2 + 3 triangles
    EXPECT_EQ(fast.V, general.V);
    EXPECT_EQ(fast.F, general.F);
    EXPECT_EQ(fast.F.row(4), Eigen::RowVector3i(1, 4, 5));
    EXPECT_EQ(fast.V.row(5), Eigen::RowVector3d(2.5, 1.0, -1.25));
    EXPECT_EQ(fast.vertex_fields.at("w"), general.vertex_fields.at("w"));
    EXPECT_EQ(fast.vertex_fields.at("w")[5], 105.0);
    for (const bool general_path : {false, true}) {
        try {
            (void)read_mesh(write(general_path, 3000000000u));
            ADD_FAILURE() << "an index above 2^31 - 1 was accepted";
        } catch (const InvalidInput& e) {
            EXPECT_NE(std::string(e.what()).find("has vertex index 3000000000 out of range"),
                      std::string::npos)
                << e.what();
        }
    }
}

TEST(IoFormat, DetectionByExtensionThenContent) {
    TempDir dir;
    write_mesh(dir.file("m.ply"), test::octahedron());
    std::filesystem::copy_file(dir.file("m.ply"), dir.file("noext"));
    EXPECT_EQ(detect_mesh_format(dir.file("noext")), MeshFormat::ply);
    EXPECT_EQ(read_mesh(dir.file("noext")).F.rows(), 8);
    write_mesh(dir.file("m.glb"), test::octahedron());
    std::filesystem::copy_file(dir.file("m.glb"), dir.file("glb_noext"));
    EXPECT_EQ(detect_mesh_format(dir.file("glb_noext")), MeshFormat::glb);
    EXPECT_EQ(detect_mesh_format("x.OBJ"), MeshFormat::obj);
    EXPECT_EQ(detect_mesh_format("x.Stl"), MeshFormat::stl);
}

} // namespace
} // namespace ramus::geometry
