// Robustness: thousands of corrupted variants of valid files (truncations, random bytes, huge
// counts written over the data). Each read must either give a valid mesh or throw a
// geometry::Error — never crash, hang, or throw anything else (bad_alloc would mean an
// allocation sized by a corrupt header). Deterministic: fixed seeds.
#include "geometry/error.h"
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"
#include "geometry/mesh/validate_mesh.h"
#include "io_test_support.h"

#include <fstream>
#include <gtest/gtest.h>
#include <iterator>
#include <random>

namespace ramus::geometry {
namespace {

struct Variant {
    const char* file;
    WriteOptions options;
};

TEST(IoMutation, CorruptFilesNeverCrash) {
    test::TempDir dir;
    Mesh mesh = test::octahedron();
    ParamFields fields;
    fields.geodesic = Eigen::VectorXd::LinSpaced(6, 0.0, 1.0);
    fields.u = fields.geodesic;
    fields.feature = {3, 0, 0, 1, 2, 0};
    mesh = with_param_fields(mesh, fields);
    const Variant variants[] = {
        {"m.ply", {}}, {"a.ply", {.ascii = true}}, {"m.stl", {}}, {"m.obj", {}}, {"m.off", {}},
        {"m.vtk", {}}, {"a.vtk", {.ascii = true}}, {"m.glb", {}}};
    std::mt19937 rng(12345);
    int accepted = 0;
    int rejected = 0;
    for (const Variant& v : variants) {
        const auto original = dir.file(v.file);
        write_mesh(original, mesh, v.options);
        std::ifstream in(original, std::ios::binary);
        const std::string bytes{std::istreambuf_iterator<char>(in),
                                std::istreambuf_iterator<char>()};
        const auto path = dir.file(std::string("x_") + v.file);
        for (int trial = 0; trial < 300; ++trial) {
            std::string data = bytes;
            std::uniform_int_distribution<std::size_t> pos(0, data.size() - 1);
            switch (trial % 4) {
            case 0:
                data.resize(pos(rng));
                break;
            case 1:
                for (int k = 0; k < 3; ++k) {
                    data[pos(rng)] = static_cast<char>(rng() & 0xff);
                }
                break;
            case 2: { // a huge number over the bytes (counts, indices, lengths)
                const std::size_t at = pos(rng);
                const char* huge = (trial / 4) % 2 ? "\xff\xff\xff\x7f" : "2147483648";
                data.replace(at, std::min<std::size_t>(4, data.size() - at), huge, 4);
                break;
            }
            default: { // a digit changed in text, or a byte in binary
                const std::size_t at = pos(rng);
                data[at] = static_cast<char>('0' + rng() % 10);
                break;
            }
            }
            std::ofstream(path, std::ios::binary) << data;
            try {
                const Mesh m = read_mesh(path);
                validate_mesh(m, "mutated"); // whatever is returned must be usable
                ++accepted;
            } catch (const Error&) {
                ++rejected;
            } catch (const std::exception& e) {
                ADD_FAILURE() << v.file << " trial " << trial << ": non-geometry exception "
                              << e.what();
            }
        }
    }
    EXPECT_GT(rejected, 0);
    EXPECT_GT(accepted, 0);
}

} // namespace
} // namespace ramus::geometry
