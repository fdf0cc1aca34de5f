// `ramus render` / `ramus demo` bad input: one `ramus: error:` line on stderr and exit code 1
// (2 for a bad option value), never a crash, hang or huge allocation. None of these cases needs a
// Vulkan device.
#include "tests/support/run_ramus.h"

#include <array>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <string>

namespace {
using ramus::test::expect_one_error_line;
using ramus::test::run_ramus;

std::string out_png() {
    return (ramus::test::binary_dir() / "render_errors_test.png").string();
}
} // namespace

TEST(RenderErrors, MissingFile) {
    expect_one_error_line(run_ramus("render /nonexistent/mesh.obj --out " + out_png()),
                          "/nonexistent/mesh.obj");
}

TEST(RenderErrors, ZeroSize) {
    expect_one_error_line(run_ramus("render /nonexistent/mesh.obj --size 0x0 --out " + out_png()),
                          "0x0", 2);
}

TEST(RenderErrors, AbsurdSize) {
    expect_one_error_line(
        run_ramus("render /nonexistent/mesh.obj --size 100000x100000 --out " + out_png()),
        "too large", 2);
    // Within the per-side limit but above 2^28 pixels.
    expect_one_error_line(
        run_ramus("render /nonexistent/mesh.obj --size 16384x16385 --out " + out_png()),
        "too large", 2);
}

TEST(RenderErrors, MalformedSizeAndCamera) {
    expect_one_error_line(run_ramus("render x.obj --size 12x --out " + out_png()), "12x", 2);
    expect_one_error_line(run_ramus("render x.obj --camera 1,nan --out " + out_png()), "camera", 2);
    expect_one_error_line(run_ramus("render x.obj --camera 1,2,-3 --out " + out_png()), "distance",
                          2);
    expect_one_error_line(run_ramus("demo --size -5x10 --out " + out_png()), "-5x10", 2);
}

TEST(RenderErrors, UnreadableMesh) {
    const auto path = ramus::test::binary_dir() / "render_errors_test_garbage.obj";
    {
        std::ofstream f(path);
        f << "this is not a mesh\n";
    }
    expect_one_error_line(run_ramus("render " + path.string() + " --out " + out_png()),
                          path.string());
}

TEST(RenderErrors, NoVulkanDevice) {
    // A loader pointed at a missing driver manifest sees no device at all.
    // (Leak detection off: under the sanitizer build the loader's own allocations would add
    // report lines.)
    const std::string env = "VK_DRIVER_FILES=/nonexistent/icd.json "
                            "VK_ICD_FILENAMES=/nonexistent/icd.json ASAN_OPTIONS=detect_leaks=0";
    expect_one_error_line(
        run_ramus("demo --out " + (ramus::test::binary_dir() / "x").string(), env),
        "no Vulkan device found");
}
