// The command line's contract: usage errors exit 2, bad input exits 1 with one `ramus: error:`
// line.
#include "tests/support/run_ramus.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>

namespace {
using ramus::test::run_ramus;
} // namespace

TEST(Cli, NoSubcommandIsUsageError) {
    EXPECT_EQ(run_ramus("").exit_code, 2);
}

TEST(Cli, UnknownSubcommandIsUsageError) {
    EXPECT_EQ(run_ramus("frobnicate").exit_code, 2);
}

TEST(Cli, HelpExitsZero) {
    EXPECT_EQ(run_ramus("--help").exit_code, 0);
}

TEST(Cli, BenchGeometryRejectsUnknownSolverNames) {
    for (const char* args : {"bench geometry torus:20x10 --ordering metis",
                             "bench geometry torus:20x10 --backend dense"}) {
        const auto r = run_ramus(args);
        EXPECT_EQ(r.exit_code, 1) << args;
        EXPECT_EQ(r.stderr_text.rfind("ramus: error: ", 0), 0u) << r.stderr_text;
        EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1);
    }
}

TEST(Cli, BenchGeometryRunsEveryOrderingOnGeneratedMeshes) {
    for (const char* ordering : {"automatic", "amd", "nested-dissection"}) {
        const auto r = run_ramus(std::string("bench geometry torus:40x16 cylinder:40x10 "
                                             "--repeats 1 --root-detection off --backend "
                                             "supernodal --ordering ") +
                                 ordering);
        EXPECT_EQ(r.exit_code, 0) << ordering << ": " << r.stderr_text;
    }
}
