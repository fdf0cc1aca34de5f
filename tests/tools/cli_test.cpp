// The command line's contract: usage errors exit 2, bad input exits 1 with one `ramus: error:`
// line.
#include "tests/support/shared_data.h"

#include <array>
#include <cstdio>
#include <gtest/gtest.h>
#include <string>

namespace {
struct Outcome {
    int exit_code;
    std::string stderr_text;
};

Outcome run_ramus(const std::string& args) {
    const std::string cmd =
        (ramus::test::binary_dir() / "ramus").string() + " " + args + " 2>&1 1>/dev/null";
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    while (pipe && fgets(buf.data(), buf.size(), pipe)) {
        out += buf.data();
    }
    const int status = pipe ? pclose(pipe) : -1;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}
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
