// `ramus batch` (../shared/DESIGN.md): one folder per input with the param outputs, summary.csv
// with a row per input, a broken input recorded while the others go on (exit 1), resumable (a
// second run skips the finished inputs and keeps their rows), usage errors.
#include "geometry/io/write_mesh.h"
#include "geometry/shapes/tube_tree.h"
#include "tests/support/run_ramus.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ramus::test::expect_one_error_line;
using ramus::test::run_ramus;

std::vector<std::vector<std::string>> read_csv(const fs::path& path) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(path);
    for (std::string line; std::getline(in, line);) {
        std::vector<std::string> cells;
        std::string cell;
        bool quoted = false;
        for (const char c : line) {
            if (c == '"') {
                quoted = !quoted;
            } else if (c == ',' && !quoted) {
                cells.push_back(cell);
                cell.clear();
            } else {
                cell += c;
            }
        }
        cells.push_back(cell);
        rows.push_back(cells);
    }
    return rows;
}

class BatchCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("ramus_batch_cli_" + std::to_string(getpid()));
        fs::create_directories(dir_ / "in");
        using namespace ramus::geometry;
        TubeTreeOptions small;
        small.target_triangles = 4000;
        write_mesh(dir_ / "in" / "y.ply", make_tube_tree(TubeShape::y, small).mesh);
        TubeTreeOptions open = small;
        open.ends = TubeEnds::open;
        write_mesh(dir_ / "in" / "y_open.obj", make_tube_tree(TubeShape::y, open).mesh);
        write_mesh(dir_ / "in" / "bent.stl", make_tube_tree(TubeShape::bent, small).mesh);
        std::ofstream(dir_ / "in" / "broken.ply") << "ply\nformat nonsense\n";
    }
    void TearDown() override {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path dir_;
};

TEST_F(BatchCli, OneFolderPerMeshAndTheFailureRecorded) {
    const fs::path out = dir_ / "out";
    const ramus::test::RamusOutcome o =
        run_ramus("batch " + (dir_ / "in").string() + " --out " + out.string() + " --jobs 2");
    EXPECT_EQ(o.exit_code, 1) << o.stderr_text; // one input failed
    const auto rows = read_csv(out / "summary.csv");
    ASSERT_EQ(rows.size(), 5u);
    EXPECT_EQ(rows[0], (std::vector<std::string>{"name", "status", "vertices", "triangles", "ends",
                                                 "seconds", "error"}));
    std::map<std::string, std::vector<std::string>> by_name;
    for (std::size_t i = 1; i < rows.size(); ++i) {
        ASSERT_EQ(rows[i].size(), 7u);
        by_name[rows[i][0]] = rows[i];
    }
    ASSERT_EQ(by_name.count("broken"), 1u);
    EXPECT_EQ(by_name["broken"][1], "failed");
    EXPECT_NE(by_name["broken"][6].find("broken.ply"), std::string::npos) << by_name["broken"][6];
    for (const char* name : {"y", "y_open", "bent"}) {
        ASSERT_EQ(by_name.count(name), 1u) << name;
        const auto& r = by_name[name];
        EXPECT_EQ(r[1], "ok") << name << ": " << r[6];
        EXPECT_GT(std::stol(r[2]), 0);
        EXPECT_GT(std::stol(r[3]), 0);
        EXPECT_EQ(std::stol(r[4]), std::string(name) == "bent" ? 1 : 2) << name; // tree ends
        for (const char* file :
             {"param.ply", "report.json", "tree.json", "centerlines.vtk", "result.json"}) {
            EXPECT_TRUE(fs::exists(out / name / file)) << name << "/" << file;
        }
    }
    // Resumable: the finished inputs are skipped (their results untouched), the failed one runs
    // again and fails again.
    const auto stamp = fs::last_write_time(out / "y" / "result.json");
    const ramus::test::RamusOutcome again =
        run_ramus("batch " + (dir_ / "in").string() + " --out " + out.string());
    EXPECT_EQ(again.exit_code, 1);
    EXPECT_EQ(fs::last_write_time(out / "y" / "result.json"), stamp);
    EXPECT_EQ(read_csv(out / "summary.csv").size(), 5u);
    // Only good inputs: exit 0.
    const fs::path good = dir_ / "good";
    EXPECT_EQ(run_ramus("batch " + (dir_ / "in" / "y.ply").string() + " " +
                        (dir_ / "in" / "bent.stl").string() + " --out " + good.string())
                  .exit_code,
              0);
    EXPECT_EQ(read_csv(good / "summary.csv").size(), 3u);
}

TEST_F(BatchCli, UsageErrors) {
    expect_one_error_line(run_ramus("batch " + dir_.string()), "--out", 2);
    expect_one_error_line(
        run_ramus("batch " + dir_.string() + " --out " + (dir_ / "o").string() + " --jobs 999"),
        "--jobs", 2);
    expect_one_error_line(run_ramus("batch " + (dir_ / "empty_nothing").string() + "/ --out " +
                                    (dir_ / "o2").string() + " --render hatching --size 0x0"),
                          "0x0", 2);
}

} // namespace
