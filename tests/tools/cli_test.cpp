// The command line's contract: usage errors exit 2, bad input exits 1 with one `ramus: error:`
// line.
#include "tests/support/run_ramus.h"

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
