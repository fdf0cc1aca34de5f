// `ramus bench frame` bad input: one `ramus: error:` line on stderr and exit code 1 (2 for bad
// usage). Every argument and every mesh is checked before the Vulkan device is opened, so none of
// these cases needs a device.
#include "tests/support/run_ramus.h"

#include <algorithm>
#include <gtest/gtest.h>
#include <string>

namespace {
using ramus::test::expect_one_error_line;
using ramus::test::run_ramus;
} // namespace

TEST(BenchFrameErrors, BadSizes) {
    expect_one_error_line(run_ramus("bench frame demo --sizes 0x0"), "0x0", 2);
    expect_one_error_line(run_ramus("bench frame demo --sizes 160x120,12x"), "12x", 2);
    expect_one_error_line(run_ramus("bench frame --sizes 100000x100000"), "too large", 2);
}

TEST(BenchFrameErrors, BadStyles) {
    expect_one_error_line(run_ramus("bench frame demo --styles sparkles"), "sparkles", 2);
    expect_one_error_line(run_ramus("bench frame demo --styles 'hatching;contour,sparkles'"),
                          "sparkles", 2);
    expect_one_error_line(run_ramus("bench frame demo --styles 'hatching;;contour'"), "empty", 2);
}

TEST(BenchFrameErrors, MissingMesh) {
    // Checked before the demo tree is parameterized and before the device is opened.
    expect_one_error_line(run_ramus("bench frame demo /nonexistent/tree.ply"),
                          "/nonexistent/tree.ply");
}

TEST(BenchFrameErrors, BadFramesUpAndCamera) {
    expect_one_error_line(run_ramus("bench frame demo --frames 0"), "--frames", 2);
    expect_one_error_line(run_ramus("bench frame demo --up x"), "x", 2);
    expect_one_error_line(run_ramus("bench frame demo --camera 1,2,-3"), "distance", 2);
}

TEST(BenchFrameErrors, UsageErrorsExitTwo) {
    EXPECT_EQ(run_ramus("bench frame demo --no-such-flag").exit_code, 2);
    EXPECT_EQ(run_ramus("bench frame demo --frames many").exit_code, 2);
}
