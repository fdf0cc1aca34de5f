#pragma once
// Runs the built `ramus` binary as a user would, for the command-line tests: stdout is
// discarded, stderr captured.
#include "tests/support/shared_data.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

#include <gtest/gtest.h>

namespace ramus::test {

struct RamusOutcome {
    int exit_code = -1; ///< -1 when the process did not exit normally
    std::string stderr_text;
};

/// `env` is prefixed to the command line (e.g. "VK_DRIVER_FILES=/nonexistent").
inline RamusOutcome run_ramus(const std::string& args, const std::string& env = {}) {
    const std::string cmd =
        env + " " + (binary_dir() / "ramus").string() + " " + args + " 2>&1 1>/dev/null";
    FILE* pipe = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf{};
    while (pipe && fgets(buf.data(), buf.size(), pipe)) {
        out += buf.data();
    }
    const int status = pipe ? pclose(pipe) : -1;
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

/// The command-line error contract: exit 1 and exactly one `ramus: error: ...` line on stderr,
/// naming `fragment`.
/// exit_code: 1 for bad input or failed work, 2 for bad usage (a bad option value included).
inline void expect_one_error_line(const RamusOutcome& o, const std::string& fragment,
                                  int exit_code = 1) {
    EXPECT_EQ(o.exit_code, exit_code) << o.stderr_text;
    EXPECT_EQ(o.stderr_text.rfind("ramus: error: ", 0), 0u) << o.stderr_text;
    EXPECT_EQ(std::count(o.stderr_text.begin(), o.stderr_text.end(), '\n'), 1) << o.stderr_text;
    EXPECT_NE(o.stderr_text.find(fragment), std::string::npos) << o.stderr_text;
}

} // namespace ramus::test
