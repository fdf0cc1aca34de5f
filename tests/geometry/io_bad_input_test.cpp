// Bad input: every case must end in one clear one-line IoError/InvalidInput naming the file —
// never a crash, a hang or an allocation sized by a lying header (the ASan CI run would catch
// one as allocation-size-too-big).
#include "geometry/error.h"
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"
#include "io_test_support.h"

#include <cmath>
#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <sstream>

namespace ramus::geometry {
namespace {

using test::TempDir;

template <typename E>
void expect_error(const std::filesystem::path& path, const char* hint = "") {
    try {
        (void)read_mesh(path);
        ADD_FAILURE() << path << ": no error thrown " << hint;
    } catch (const E& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find(path.filename().string()), std::string::npos)
            << "message does not name the file: " << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << "message is not one line: " << what;
        EXPECT_FALSE(what.empty());
        EXPECT_NE(what.back(), '.') << what;
    } catch (const std::exception& e) {
        ADD_FAILURE() << path << ": wrong exception type: " << e.what() << " " << hint;
    }
}

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A legacy-VTK polydata of three points whose POLYGONS section is `polygons` (e.g. "1 4\n3 0 1 2").
std::string vtk_three_points(const std::string& polygons) {
    return "# vtk DataFile Version 3.0\nt\nASCII\nDATASET POLYDATA\nPOINTS 3 float\n"
           "0 0 0 1 0 0 0 1 0\nPOLYGONS " +
           polygons + "\n";
}

/// The JSON chunk's length in a GLB (bytes 12..15, little endian).
std::uint32_t glb_json_length(const std::string& glb) {
    return io_detail::load<std::uint32_t>(reinterpret_cast<const unsigned char*>(glb.data()) + 12,
                                          false);
}

const char* kExtensions[] = {".ply", ".obj", ".stl", ".off", ".glb", ".gltf", ".vtk"};

TEST(IoBadInput, MissingEmptyAndDirectory) {
    TempDir dir;
    for (const char* ext : kExtensions) {
        expect_error<IoError>(dir.file(std::string("missing") + ext), ext);
        expect_error<IoError>(dir.write(std::string("empty") + ext, ""), ext);
        std::filesystem::create_directory(dir.file(std::string("folder") + ext));
        expect_error<IoError>(dir.file(std::string("folder") + ext), ext);
    }
    expect_error<IoError>(dir.write("noise.xyz", "hello world\n"));
}

TEST(IoBadInput, TruncatedFilesOfEveryWrittenFormat) {
    TempDir dir;
    for (const char* ext : {".ply", ".stl", ".glb", ".vtk", ".obj", ".off"}) {
        const auto full = dir.file(std::string("full") + ext);
        write_mesh(full, test::octahedron());
        const std::string bytes = slurp(full);
        // Cut mid-way: binary formats lose data, text formats end inside a line/element.
        const std::string cut = bytes.substr(0, bytes.size() * 2 / 3);
        const auto path = dir.write(std::string("cut") + ext, cut);
        try {
            (void)read_mesh(path);
            // A text file cut at a line end can still be a valid smaller mesh only for OBJ.
            EXPECT_STREQ(ext, ".obj") << "truncated " << ext << " was accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find(path.filename().string()), std::string::npos);
            EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
        }
    }
    expect_error<IoError>(dir.write("header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"));
}

TEST(IoBadInput, HeadersClaimingTwoToThe31Elements) {
    TempDir dir;
    expect_error<Error>(dir.write("v.ply", "ply\nformat binary_little_endian 1.0\n"
                                           "element vertex 2147483648\nproperty float x\n"
                                           "property float y\nproperty float z\n"
                                           "element face 1\n"
                                           "property list uchar int vertex_indices\n"
                                           "end_header\n0123456789"));
    expect_error<IoError>(dir.write("f.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                                             "property float x\nproperty float y\n"
                                             "property float z\nelement face 2147483648\n"
                                             "property list uchar int vertex_indices\n"
                                             "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
    expect_error<IoError>(dir.write("list.ply", "ply\nformat binary_little_endian 1.0\n"
                                                "element vertex 0\n"
                                                "property float x\nproperty float y\n"
                                                "property float z\nelement face 1\n"
                                                "property list uint int vertex_indices\n"
                                                "end_header\n\xff\xff\xff\x7f"));
    std::string stl(80, ' ');
    io_detail::store(stl, std::uint32_t{0x80000000u}, false);
    expect_error<IoError>(dir.write("big.stl", stl));
    expect_error<IoError>(dir.write("big.off", "OFF\n2147483648 2147483648 0\n0 0 0\n"));
    expect_error<IoError>(dir.write("big.vtk", "# vtk DataFile Version 3.0\nt\nBINARY\n"
                                               "DATASET POLYDATA\nPOINTS 2147483647 float\n"));
    expect_error<IoError>(dir.write("cells.vtk",
                                    "# vtk DataFile Version 3.0\nt\nASCII\n"
                                    "DATASET POLYDATA\nPOINTS 3 float\n0 0 0 1 0 0 0 1 0\n"
                                    "POLYGONS 1 2147483647\n3 0 1 2\n"));
}

TEST(IoBadInput, NonFiniteCoordinates) {
    TempDir dir;
    expect_error<InvalidInput>(dir.write("nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"));
    expect_error<InvalidInput>(dir.write("inf.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n"
                                                    "3 0 1 2\n"));
    expect_error<InvalidInput>(dir.write("nan.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                                                    "property float x\nproperty float y\n"
                                                    "property float z\nelement face 1\n"
                                                    "property list uchar int vertex_indices\n"
                                                    "end_header\n0 0 0\n1 0 -inf\n0 1 0\n"
                                                    "3 0 1 2\n"));
    expect_error<InvalidInput>(dir.write("nan.stl", "solid s\nfacet normal 0 0 1\nouter loop\n"
                                                    "vertex 0 0 0\nvertex NaN 0 0\n"
                                                    "vertex 0 1 0\nendloop\nendfacet\n"
                                                    "endsolid s\n"));
    // A binary PLY holding an inf coordinate (the writer refuses to write one: patch the bytes).
    Mesh m = test::octahedron();
    m.V(3, 2) = 12345.0;
    write_mesh(dir.file("finite.ply"), m);
    std::string bytes = slurp(dir.file("finite.ply"));
    std::string finite, inf;
    io_detail::store(finite, 12345.0f, false);
    io_detail::store(inf, std::numeric_limits<float>::infinity(), false);
    const std::size_t at = bytes.find(finite);
    ASSERT_NE(at, std::string::npos);
    bytes.replace(at, 4, inf);
    expect_error<InvalidInput>(dir.write("inf.ply", bytes));
}

TEST(IoBadInput, IndicesOutOfRange) {
    TempDir dir;
    expect_error<InvalidInput>(dir.write("big.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n"));
    expect_error<InvalidInput>(dir.write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n"));
    expect_error<InvalidInput>(dir.write("neg.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n"));
    expect_error<InvalidInput>(dir.write("big.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n"
                                                    "3 0 1 3\n"));
    expect_error<InvalidInput>(dir.write("big.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                                                    "property float x\nproperty float y\n"
                                                    "property float z\nelement face 1\n"
                                                    "property list uchar int vertex_indices\n"
                                                    "end_header\n0 0 0\n1 0 0\n0 1 0\n"
                                                    "3 0 1 -5\n"));
    expect_error<InvalidInput>(dir.write("big.vtk", vtk_three_points("1 4\n3 0 1 9")));
    // A GLB whose index data points past the vertices.
    write_mesh(dir.file("ok.glb"), test::octahedron());
    std::string glb = slurp(dir.file("ok.glb"));
    const std::size_t json_length = glb_json_length(glb);
    const std::size_t bin = 12 + 8 + json_length + 8;
    const std::size_t first_index = bin + 6 * 12; // after 6 float3 positions
    glb.replace(first_index, 4, std::string("\x40\x00\x00\x00", 4));
    expect_error<InvalidInput>(dir.write("bad_index.glb", glb));
}

// The message must also carry `needle` (what is wrong, the limit or the vertex).
template <typename E>
void expect_error_saying(const std::filesystem::path& path, const std::string& needle) {
    expect_error<E>(path);
    try {
        (void)read_mesh(path);
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
            << "expected '" << needle << "' in: " << e.what();
    }
}

// Float overflow: coordinates beyond float32 (the GPU's and the outputs' type) are rejected at
// reading, in every text format that can spell them.
TEST(IoBadInput, CoordinatesBeyondFloat32) {
    TempDir dir;
    expect_error_saying<InvalidInput>(dir.write("big.obj", "v 0 0 0\nv 1e39 0 0\nv 0 1 0\n"
                                                           "f 1 2 3\n"),
                                      "float32");
    expect_error_saying<InvalidInput>(dir.write("big.off", "OFF\n3 1 0\n0 0 0\n1 -4e38 0\n"
                                                           "0 1 0\n3 0 1 2\n"),
                                      "vertex 1");
    expect_error_saying<InvalidInput>(dir.write("big.vtk", "# vtk DataFile Version 3.0\nt\n"
                                                           "ASCII\nDATASET POLYDATA\n"
                                                           "POINTS 3 double\n0 0 0 1 0 0 0 0 "
                                                           "5e300\nPOLYGONS 1 4\n3 0 1 2\n"),
                                      "float32");
}

// Non-finite attributes: a field holding NaN or inf names itself and the first bad vertex.
TEST(IoBadInput, NonFiniteVertexFields) {
    TempDir dir;
    const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                               "property float y\nproperty float z\nproperty float u\n"
                               "element face 1\nproperty list uchar int vertex_indices\n"
                               "end_header\n";
    expect_error_saying<InvalidInput>(
        dir.write("nan_u.ply", header + "0 0 0 0\n1 0 0 1\n0 1 0 nan\n3 0 1 2\n"),
        "'u' is nan at vertex 2");
    expect_error_saying<InvalidInput>(
        dir.write("inf_u.ply", header + "0 0 0 0\n1 0 0 inf\n0 1 0 1\n3 0 1 2\n"),
        "'u' is inf at vertex 1");
}

// Degenerate scenes: every vertex at one point is an error, not a blank picture.
TEST(IoBadInput, AllVerticesCoincide) {
    TempDir dir;
    expect_error_saying<InvalidInput>(dir.write("point.obj", "v 2 2 2\nv 2 2 2\nv 2 2 2\n"
                                                             "v 2 2 2\nf 1 2 3\nf 1 3 4\n"),
                                      "coincide");
    // Collinear vertices: triangles without area draw nothing either.
    expect_error_saying<InvalidInput>(dir.write("line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\n"
                                                            "v 3 0 0\nf 1 2 3\nf 2 3 4\n"),
                                      "zero area");
}

// Wrong numbers: fractional VTK indices are rejected, not truncated.
TEST(IoBadInput, NonIntegralIndices) {
    TempDir dir;
    expect_error_saying<InvalidInput>(dir.write("frac.vtk", vtk_three_points("1 4\n3 0 1 1.5")),
                                      "non-integral");
}

// Resource blow-up: one polygon with more corners than the limit (its fan would give one vertex
// that valence) is an error naming the limit, in every polygon format.
TEST(IoBadInput, PolygonsAboveTheCornerLimit) {
    TempDir dir;
    const int n = 5000;
    std::ostringstream obj, off, face;
    off << "OFF\n" << n << " 1 0\n";
    face << n;
    obj << std::fixed;
    off << std::fixed;
    for (int i = 0; i < n; ++i) {
        const double x = std::cos(0.001 * i), y = std::sin(0.001 * i);
        obj << "v " << x << " " << y << " 0\n";
        off << x << " " << y << " 0\n";
        face << " " << i;
    }
    obj << "f";
    for (int i = 1; i <= n; ++i) {
        obj << " " << i;
    }
    obj << "\n";
    off << face.str() << "\n";
    expect_error_saying<InvalidInput>(dir.write("fan.obj", obj.str()), "limit of 4096");
    expect_error_saying<InvalidInput>(dir.write("fan.off", off.str()), "limit of 4096");
}

// Float overflow at writing: a field beyond float32 is an error, and nothing is written.
TEST(IoBadInput, WritingValuesBeyondFloat32) {
    TempDir dir;
    Mesh m = test::octahedron();
    m.vertex_fields["geodesic"] = Eigen::VectorXd::Constant(m.V.rows(), 1.0);
    m.vertex_fields["geodesic"][4] = 1e39;
    for (const char* ext : {".ply", ".vtk", ".glb", ".stl"}) {
        const auto path = dir.file(std::string("big") + ext);
        if (std::string(ext) == ".stl") {
            m.vertex_fields.clear();
            m.V(2, 0) = -5e38;
        }
        try {
            write_mesh(path, m);
            ADD_FAILURE() << ext << ": no error";
        } catch (const InvalidInput& e) {
            EXPECT_NE(std::string(e.what()).find("float32"), std::string::npos) << e.what();
        }
        EXPECT_FALSE(std::filesystem::exists(path)) << ext;
    }
}

// Inputs libFuzzer found (tests/fuzz/corpus/*/regression-*): each was a crash before its fix.
TEST(IoBadInput, FuzzFindings) {
    TempDir dir;
    // A header whose last line has no newline: the body offset ran past the end (out_of_range
    // escaped from string_view::substr).
    const std::string xyz = "element vertex 1\nproperty float x\nproperty float y\n"
                            "property float z\nend_header";
    expect_error<IoError>(dir.write("nonl.ply", "ply\nformat binary_little_endian 1.0\n" + xyz));
    expect_error<IoError>(dir.write("nonl_ascii.ply", "ply\nformat ascii 1.0\n" + xyz));
    // A vertex index beyond any integer: its error message cast it (undefined behaviour).
    expect_error<InvalidInput>(dir.write("huge.vtk", vtk_three_points("1 4\n3 0 1 5e66")));
    // A GLB whose JSON chunk is not 4-byte aligned: tinygltf copied past the buffer.
    write_mesh(dir.file("ok.glb"), test::octahedron());
    std::string glb = slurp(dir.file("ok.glb"));
    const std::uint32_t json = glb_json_length(glb);
    std::string odd;
    io_detail::store(odd, json - 3, false);
    std::string bad = glb;
    bad.replace(12, 4, odd);
    expect_error<IoError>(dir.write("unaligned.glb", bad));
    // A last keyword line without a newline: the VTK cursor ran past the end (out_of_range).
    expect_error<InvalidInput>(dir.write("eof.vtk", "# vtk DataFile Version 3.0\nt\nASCII\n"
                                                    "DATASET POLYDATA\nPOINTS 0 float"));
    // A negative corner count: cast to size_t it was undefined behaviour.
    expect_error<IoError>(dir.write("negative.vtk", vtk_three_points("1 4\n-909522000 0 1 2")));
}

TEST(IoBadInput, NoTriangles) {
    TempDir dir;
    expect_error<InvalidInput>(dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"));
    expect_error<InvalidInput>(dir.write("lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n"));
    expect_error<InvalidInput>(dir.write("none.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n"));
    expect_error<InvalidInput>(dir.write("none.ply", "ply\nformat ascii 1.0\nelement vertex 3\n"
                                                     "property float x\nproperty float y\n"
                                                     "property float z\nelement face 0\n"
                                                     "property list uchar int vertex_indices\n"
                                                     "end_header\n0 0 0\n1 0 0\n0 1 0\n"));
    expect_error<InvalidInput>(dir.write("noface.ply", "ply\nformat ascii 1.0\n"
                                                       "element vertex 1\nproperty float x\n"
                                                       "property float y\nproperty float z\n"
                                                       "end_header\n0 0 0\n"));
    expect_error<InvalidInput>(dir.write("empty.stl", "solid s\nendsolid s\n"));
    std::string stl(80, ' ');
    io_detail::store(stl, std::uint32_t{0}, false);
    expect_error<InvalidInput>(dir.write("zero.stl", stl));
}

TEST(IoBadInput, MalformedContent) {
    TempDir dir;
    expect_error<IoError>(dir.write("word.obj", "v 0 zero 0\nf 1 2 3\n"));
    expect_error<IoError>(dir.write("two.obj", "v 0 0 0\nv 1 0 0\nf 1 2\n"));
    expect_error<IoError>(dir.write("magic.ply", "plx\nformat ascii 1.0\nend_header\n"));
    expect_error<IoError>(dir.write("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                                                "property quad x\nend_header\n0\n"));
    expect_error<IoError>(dir.write("noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"
                                                 "property float x\nelement face 0\n"
                                                 "property list uchar int vertex_indices\n"
                                                 "end_header\n0\n"));
    expect_error<IoError>(dir.write("facet.stl", "solid s\nfacet normal 0 0 1\nouter loop\n"
                                                 "vertex 0 0 0\nvertex 1 0 0\nendloop\n"
                                                 "endfacet\nendsolid s\n"));
    expect_error<IoError>(dir.write("short.stl", std::string("\x01\x02\x03", 3)));
    expect_error<IoError>(dir.write("magic.off", "FOO\n3 1 0\n"));
    expect_error<IoError>(dir.write("garbage.glb", std::string(200, '\x07')));
    expect_error<IoError>(dir.write("garbage.gltf", "{ not json"));
    expect_error<IoError>(dir.write("grid.vtk", "# vtk DataFile Version 3.0\nt\nASCII\n"
                                                "DATASET STRUCTURED_GRID\n"));
}

} // namespace
} // namespace ramus::geometry
