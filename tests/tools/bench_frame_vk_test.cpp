// `ramus bench frame` end to end on the Vulkan device (lavapipe on CI, with validation): the real
// binary on the built-in tree at a small size, its CSV read back with Python's csv module (strict
// dialect), its SVG parsed by xml.dom.minidom. Kept small: 2 styles x (1 warm-up + 2) frames at
// 160x120.
#include "tests/support/shared_data.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

int run(const std::string& cmd) {
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string quoted(const fs::path& p) {
    // (Appended piecewise: GCC 12 warns -Wrestrict on "'" + std::string&&.)
    std::string s(1, '\'');
    s += p.string();
    s += '\'';
    return s;
}

// argv: CSV, SVG, stderr of ramus. Prints what is wrong and exits 1; exits 0 when all holds.
constexpr const char* kChecker = R"PY(
import csv, sys, xml.dom.minidom

csv_path, svg_path, err_path = sys.argv[1:4]
err = open(err_path, encoding="utf-8").read()
fixed = ["mesh", "triangles", "size", "width", "height", "style", "frames", "wall_ms_median",
         "gpu_ms_median", "cpu_ms_median", "passes_sum_ms", "device", "in_flight"]
problems = []
with open(csv_path, newline="", encoding="utf-8") as f:
    rows = list(csv.reader(f, strict=True))
header, body = rows[0], rows[1:]
if header[:len(fixed)] != fixed:
    problems.append("header starts %r" % header[:len(fixed)])
passes = header[len(fixed):]
if not passes or not all(p.startswith("gpu_ms:") for p in passes):
    problems.append("pass columns %r" % passes)
for name in ("gpu_ms:mask_depth", "gpu_ms:composite"):
    if name not in passes:
        problems.append("no column " + name)
if len(set(header)) != len(header):
    problems.append("duplicate columns")
if len(body) != 2:
    problems.append("%d rows" % len(body))
for i, r in enumerate(body):
    if len(r) != len(header):
        problems.append("row %d has %d fields, header %d" % (i, len(r), len(header)))
        continue
    d = dict(zip(header, r))
    expect = {"mesh": "demo", "size": "160x120", "width": "160", "height": "120", "frames": "2", "in_flight": "2",
              "style": ["hatching", "contour"][i] if i < 2 else "?"}
    for k, v in expect.items():
        if d[k] != v:
            problems.append("row %d: %s = %r, expected %r" % (i, k, d[k], v))
    if int(d["triangles"]) <= 0 or not d["device"]:
        problems.append("row %d: triangles %r device %r" % (i, d["triangles"], d["device"]))
    gpu, wall, total = float(d["gpu_ms_median"]), float(d["wall_ms_median"]), float(d["passes_sum_ms"])
    if not (gpu > 0 and wall > 0 and float(d["cpu_ms_median"]) >= 0):
        problems.append("row %d: gpu %r wall %r" % (i, gpu, wall))
    values = [float(d[p]) for p in passes if d[p] != ""]
    if not values or any(v < 0 for v in values):
        problems.append("row %d: pass values %r" % (i, values))
    if abs(sum(values) - total) > 0.001 * len(values) + 1e-6:
        problems.append("row %d: passes_sum_ms %r but the pass columns add to %r" % (i, total, sum(values)))
    if abs(total - gpu) > 0.1 * gpu:
        warned = any(l.startswith("ramus: warning: ") and d["style"] in l for l in err.splitlines())
        if not warned:
            problems.append("row %d: passes sum %r vs GPU %r and no warning" % (i, total, gpu))
doc = xml.dom.minidom.parse(svg_path)
root = doc.documentElement
if root.tagName != "svg":
    problems.append("SVG root <%s>" % root.tagName)
texts = [t.firstChild.data for t in doc.getElementsByTagName("text") if t.firstChild]
for label in ("hatching", "contour", "wall median"):
    if label not in texts:
        problems.append("SVG has no label " + label)
bars = [e for e in doc.getElementsByTagName("rect") if e.getElementsByTagName("title")]
if len(bars) < 2:
    problems.append("SVG has %d bar segments" % len(bars))
for p in problems:
    print(p)
sys.exit(1 if problems else 0)
)PY";

} // namespace

TEST(BenchFrame, DemoCsvAndPlotParse) {
    if (run("command -v python3 > /dev/null 2>&1") != 0) {
        GTEST_SKIP() << "python3 not found";
    }
    const fs::path dir = ramus::test::binary_dir() / "bench-frame-test";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path csv = dir / "frame.csv", svg = dir / "frame.svg", err = dir / "err.txt",
                   out = dir / "out.txt", checker = dir / "check.py", report = dir / "check.txt";
    const std::string cmd = quoted(ramus::test::binary_dir() / "ramus") +
                            " bench frame demo --sizes 160x120 --styles 'hatching;contour' "
                            "--frames 2 --validate --csv " +
                            quoted(csv) + " --plot " + quoted(svg) + " > " + quoted(out) + " 2> " +
                            quoted(err);
    const int code = run(cmd);
    const std::string err_text = slurp(err);
    if (code == 1 && err_text.find("no Vulkan device") != std::string::npos) {
        GTEST_SKIP() << err_text;
    }
    ASSERT_EQ(code, 0) << err_text;
    EXPECT_EQ(err_text.find("alidation"), std::string::npos) << err_text;
    // The table: the device line, the header and one line per row.
    const std::string table = slurp(out);
    EXPECT_EQ(table.rfind("device: ", 0), 0u) << table;
    EXPECT_NE(table.find("hatching"), std::string::npos) << table;
    EXPECT_NE(table.find("contour"), std::string::npos) << table;
    {
        std::ofstream py(checker);
        py << kChecker;
    }
    const int checked = run("python3 " + quoted(checker) + " " + quoted(csv) + " " + quoted(svg) +
                            " " + quoted(err) + " > " + quoted(report) + " 2>&1");
    EXPECT_EQ(checked, 0) << slurp(report) << "\nCSV:\n" << slurp(csv) << "\nstderr:\n" << err_text;
}
