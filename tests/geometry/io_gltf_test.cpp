// glTF reading: default scene, node transforms (a mirror reverses winding), several primitives,
// indexed and not, non-triangle primitives skipped, scenes other than the default ignored.
#include "geometry/error.h"
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/read_mesh.h"
#include "io_test_support.h"

#include <gtest/gtest.h>

namespace ramus::geometry {
namespace {

std::string base64(const std::string& in) {
    static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    std::size_t i = 0;
    for (; i + 2 < in.size(); i += 3) {
        const auto n = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8) |
                       static_cast<unsigned char>(in[i + 2]);
        for (int s = 18; s >= 0; s -= 6) {
            out += table[(n >> s) & 63];
        }
    }
    if (i + 1 == in.size()) {
        const auto n = static_cast<unsigned char>(in[i]) << 16;
        out += table[(n >> 18) & 63];
        out += table[(n >> 12) & 63];
        out += "==";
    } else if (i + 2 == in.size()) {
        const auto n = (static_cast<unsigned char>(in[i]) << 16) |
                       (static_cast<unsigned char>(in[i + 1]) << 8);
        out += table[(n >> 18) & 63];
        out += table[(n >> 12) & 63];
        out += table[(n >> 6) & 63];
        out += '=';
    }
    return out;
}

std::string gltf_document(int index_value) {
    std::string buffer;
    for (const float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) {
        io_detail::store(buffer, x, false);
    }
    for (const int v : {0, 1, index_value, 0}) { // three indices and padding
        io_detail::store(buffer, static_cast<std::uint16_t>(v), false);
    }
    return R"({
  "asset": {"version": "2.0"},
  "scene": 0,
  "scenes": [{"nodes": [0, 1]}, {"nodes": [3]}],
  "nodes": [
    {"mesh": 0, "translation": [10, 0, 0]},
    {"scale": [-1, 1, 1], "children": [2]},
    {"mesh": 0},
    {"mesh": 0, "translation": [100, 0, 0]}
  ],
  "meshes": [{"primitives": [
    {"attributes": {"POSITION": 0}, "indices": 1},
    {"attributes": {"POSITION": 0}, "mode": 4},
    {"attributes": {"POSITION": 0}, "mode": 1}
  ]}],
  "buffers": [{"byteLength": 44, "uri": "data:application/octet-stream;base64,)" +
           base64(buffer) + R"("}],
  "bufferViews": [
    {"buffer": 0, "byteOffset": 0, "byteLength": 36},
    {"buffer": 0, "byteOffset": 36, "byteLength": 6}
  ],
  "accessors": [
    {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
     "min": [0, 0, 0], "max": [1, 1, 0]},
    {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}
  ]
})";
}

TEST(IoGltf, DefaultSceneWithTransformsAndPrimitives) {
    test::TempDir dir;
    const Mesh m = read_mesh(dir.write("m.gltf", gltf_document(2)));
    ASSERT_EQ(m.V.rows(), 12); // 2 nodes × 2 triangle primitives × 3 vertices
    ASSERT_EQ(m.F.rows(), 4);
    EXPECT_EQ(m.V.row(1), Eigen::RowVector3d(11, 0, 0)); // translated
    EXPECT_EQ(m.V.row(7), Eigen::RowVector3d(-1, 0, 0)); // mirrored
    EXPECT_EQ(m.F.row(0), Eigen::RowVector3i(0, 1, 2));
    EXPECT_EQ(m.F.row(1), Eigen::RowVector3i(3, 4, 5));
    EXPECT_EQ(m.F.row(2), Eigen::RowVector3i(6, 8, 7)); // winding reversed by the mirror
    EXPECT_LT(m.V.col(0).maxCoeff(), 50.0);             // scene 1 is not the default
}

// One triangle mesh under a chain of `depth` nodes, each with two children that are the same
// next node: a DAG of 2^depth paths from a file of a few hundred bytes.
std::string shared_children_document(int depth, bool float_indices) {
    std::string buffer;
    for (const float x : {0.f, 0.f, 0.f, 1.f, 0.f, 0.f, 0.f, 1.f, 0.f}) {
        io_detail::store(buffer, x, false);
    }
    if (float_indices) {
        for (const float v : {0.f, 1.f, 2.f}) {
            io_detail::store(buffer, v, false);
        }
    } else {
        for (const int v : {0, 1, 2, 0}) {
            io_detail::store(buffer, static_cast<std::uint16_t>(v), false);
        }
    }
    std::string nodes;
    for (int i = 0; i < depth; ++i) {
        nodes += "{\"children\": [" + std::to_string(i + 1) + ", " + std::to_string(i + 1) + "]},";
    }
    nodes += "{\"mesh\": 0}";
    const int index_bytes = float_indices ? 12 : 6;
    return R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
  "nodes": [)" +
           nodes +
           R"(], "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
  "buffers": [{"byteLength": )" +
           std::to_string(buffer.size()) + R"(, "uri": "data:application/octet-stream;base64,)" +
           base64(buffer) + R"("}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                  {"buffer": 0, "byteOffset": 36, "byteLength": )" +
           std::to_string(index_bytes) + R"(}],
  "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                 "min": [0, 0, 0], "max": [1, 1, 0]},
                {"bufferView": 1, "componentType": )" +
           std::string(float_indices ? "5126" : "5123") + R"(, "count": 3, "type": "SCALAR"}]})";
}

// Resource blow-up: shared children are walked per path, so the walk is capped (and the error
// names the limit) instead of growing to gigabytes; a modest DAG still reads.
TEST(IoGltf, SharedChildrenAreCappedByNodeVisits) {
    test::TempDir dir;
    const Mesh small = read_mesh(dir.write("dag8.gltf", shared_children_document(8, false)));
    EXPECT_EQ(small.F.rows(), 256); // 2^8 instances
    try {
        (void)read_mesh(dir.write("dag40.gltf", shared_children_document(40, false)));
        ADD_FAILURE() << "no error";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("1048576"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("dag40.gltf"), std::string::npos) << e.what();
    }
}

// Wrong numbers: float indices are rejected, not truncated.
TEST(IoGltf, FloatIndicesAreInvalidInput) {
    test::TempDir dir;
    try {
        (void)read_mesh(dir.write("float.gltf", shared_children_document(0, true)));
        ADD_FAILURE() << "no error";
    } catch (const InvalidInput& e) {
        EXPECT_NE(std::string(e.what()).find("component type 5126"), std::string::npos) << e.what();
    }
}

TEST(IoGltf, IndexOutOfRangeIsInvalidInput) {
    test::TempDir dir;
    const auto path = dir.write("bad.gltf", gltf_document(7));
    EXPECT_THROW(read_mesh(path), InvalidInput);
}

} // namespace
} // namespace ramus::geometry
