// `ramus bench geometry --scale MESH`: the scale curve of `ramus param` (issue 15) — one row per
// subdivision level with 4× the triangles each, every stage timed, the CSV read back column by
// column, the log-log SVG written; and its usage errors.
#include "geometry/io/write_mesh.h"
#include "geometry/shapes/tube_tree.h"
#include "tests/support/run_ramus.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

using ramus::test::expect_one_error_line;
using ramus::test::run_ramus;

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) {
        out.push_back(cell);
    }
    return out;
}

TEST(BenchGeometryScale, OneRowPerLevelWithEveryStage) {
    const auto dir =
        std::filesystem::temp_directory_path() / ("ramus_bench_scale_" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    ramus::geometry::TubeTreeOptions options;
    options.target_triangles = 3000;
    const auto tree = ramus::geometry::make_tube_tree(ramus::geometry::TubeShape::y, options);
    ramus::geometry::write_mesh(dir / "tree.ply", tree.mesh);
    const auto csv = dir / "scale.csv", svg = dir / "scale.svg";
    const ramus::test::RamusOutcome o =
        run_ramus("bench geometry --scale " + (dir / "tree.ply").string() + " --levels 1,0 " +
                  "--repeats 1 --csv " + csv.string() + " --plot " + svg.string());
    ASSERT_EQ(o.exit_code, 0) << o.stderr_text;
    std::ifstream in(csv);
    std::string line;
    ASSERT_TRUE(std::getline(in, line));
    const std::vector<std::string> header = split(line);
    const std::vector<std::string> expected = {
        "mesh",          "level",          "vertices",       "triangles",   "load_ms",
        "root_proxy_ms", "contraction_ms", "sphere_test_ms", "geodesic_ms", "curvature_ms",
        "field_ms",      "poisson_ms",     "features_ms",    "tree_ms",     "total_ms",
        "new_source_ms", "peak_rss_mib"};
    ASSERT_EQ(header, expected);
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line)) {
        rows.push_back(split(line));
        ASSERT_EQ(rows.back().size(), header.size()) << line;
    }
    ASSERT_EQ(rows.size(), 2u); // levels sorted: 0, 1
    EXPECT_EQ(rows[0][1], "0");
    EXPECT_EQ(rows[1][1], "1");
    EXPECT_EQ(std::stol(rows[0][3]), tree.mesh.F.rows());
    EXPECT_EQ(std::stol(rows[1][3]), 4 * tree.mesh.F.rows());
    for (const auto& row : rows) {
        for (std::size_t c = 4; c < row.size(); ++c) {
            EXPECT_GE(std::stod(row[c]), 0.0) << header[c];
        }
        EXPECT_GT(std::stod(row[8]), 0.0);  // geodesic
        EXPECT_GT(std::stod(row[16]), 0.0); // memory
        // The total covers the stages that run one after the other.
        EXPECT_GE(std::stod(row[14]), std::stod(row[4]) + std::stod(row[8]) + std::stod(row[13]));
    }
    std::ifstream plot(svg);
    const std::string text((std::istreambuf_iterator<char>(plot)), {});
    EXPECT_EQ(text.rfind("<svg", 0), 0u);
    EXPECT_NE(text.find("geodesic"), std::string::npos);
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
}

TEST(BenchGeometryScale, UsageErrors) {
    expect_one_error_line(run_ramus("bench geometry --csv out.csv"), "--scale", 2);
    expect_one_error_line(run_ramus("bench geometry --scale a.ply b.ply"), "--scale", 2);
    expect_one_error_line(run_ramus("bench geometry --scale a.ply --levels 7"), "levels", 2);
    expect_one_error_line(run_ramus("bench geometry --scale /nonexistent/tree.ply"),
                          "/nonexistent/tree.ply");
}

} // namespace
