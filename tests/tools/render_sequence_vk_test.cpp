// `ramus render --frames N --orbit DEG [--v-mode coherent] --dump DIR` and `ramus bench
// coherence` end to end (the real binary on lavapipe with validation): the frames and one dump
// folder per frame as ../shared/DESIGN.md states a dump, the cameras one orbit step apart, the
// benchmark's CSV one row per V mode; the usage errors of the sequence flags.
#include "engine/core/png_io.h"
#include "engine/image/pfm.h"
#include "geometry/io/write_mesh.h"
#include "geometry/shapes/primitives.h"
#include "tests/support/run_ramus.h"

#include <glm/glm.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using ramus::test::run_ramus;

fs::path temp_dir(const char* name) {
    const fs::path d = fs::temp_directory_path() / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

// The eye's offset from the look-at target.
glm::vec3 view_offset(const fs::path& dump_json) {
    std::ifstream in(dump_json);
    const nlohmann::json j = nlohmann::json::parse(in);
    const auto vec = [](const nlohmann::json& v) {
        return glm::vec3(v[0].get<float>(), v[1].get<float>(), v[2].get<float>());
    };
    return vec(j.at("camera").at("eye")) - vec(j.at("camera").at("target"));
}

TEST(RenderSequence, FramesAndADumpPerFrame) {
    const fs::path dir = temp_dir("ramus_render_sequence_test");
    const fs::path mesh = dir / "tube.ply";
    ramus::geometry::write_mesh(mesh, ramus::geometry::make_cylinder(1.0, 6.0, 32, 12, true));
    const auto r = run_ramus("render " + mesh.string() + " --out " + (dir / "seq").string() +
                             " --frames 3 --orbit 30 --size 96x64 --style hatching --v-mode "
                             "coherent --validate --dump " +
                             (dir / "dump").string());
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    std::vector<glm::vec3> eyes;
    for (const char* name : {"frame_000", "frame_001", "frame_002"}) {
        const auto png = ramus::engine::read_png_rgba(dir / "seq" / (std::string(name) + ".png"));
        EXPECT_EQ(png.width, 96u);
        EXPECT_EQ(png.height, 64u);
        const fs::path d = dir / "dump" / name;
        for (const char* file : {"mask.png", "depth.pfm", "contour_depth.pfm", "seed.pfm", "v.pfm",
                                 "u.pfm", "position.pfm", "dump.json"}) {
            EXPECT_TRUE(fs::is_regular_file(d / file)) << d / file;
        }
        const auto position = ramus::engine::image::read_pfm(d / "position.pfm");
        EXPECT_EQ(position.channels, 3);
        std::ifstream in(d / "dump.json");
        EXPECT_EQ(nlohmann::json::parse(in).at("style").at("v_mode"), "coherent");
        eyes.push_back(view_offset(d / "dump.json"));
    }
    EXPECT_FALSE(fs::exists(dir / "seq" / "frame_003.png"));
    // One orbit step (30° / 3) of azimuth about the vertical (y) axis between consecutive
    // cameras, at one elevation and one distance.
    for (int i = 0; i + 1 < 3; ++i) {
        const glm::vec2 a{eyes[i].x, eyes[i].z}, b{eyes[i + 1].x, eyes[i + 1].z};
        const float angle = std::acos(glm::dot(a, b) / (glm::length(a) * glm::length(b)));
        EXPECT_NEAR(glm::degrees(angle), 10.0f, 0.05f);
        EXPECT_NEAR(eyes[i].y, eyes[i + 1].y, 1e-4f * glm::length(eyes[i]));
        EXPECT_NEAR(glm::length(eyes[i]), glm::length(eyes[i + 1]), 1e-4f * glm::length(eyes[i]));
    }
}

TEST(RenderSequence, SequenceFlagsAreCheckedBeforeRendering) {
    for (const char* args :
         {"render x.ply --out y.png --orbit 10", "render x.ply --out y --frames 3 --repeat 2",
          "render x.ply --out y --frames -1",
          "render x.ply --out y --frames 2 --v-mode sometimes"}) {
        const auto r = run_ramus(args);
        EXPECT_EQ(r.exit_code, 2) << args << ": " << r.stderr_text;
        EXPECT_EQ(r.stderr_text.rfind("ramus: error: ", 0), 0u) << r.stderr_text;
    }
}

TEST(BenchCoherence, OneCsvRowPerMode) {
    const fs::path dir = temp_dir("ramus_bench_coherence_test");
    const auto r = run_ramus("bench coherence --frames 4 --orbit 2 --size 96x64 --validate --csv " +
                             (dir / "c.csv").string());
    ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
    std::ifstream in(dir / "c.csv");
    std::string header, line;
    std::getline(in, header);
    EXPECT_EQ(
        header.rfind("mesh,mode,frames,orbit_deg,width,height,pairs,matched_pixels,mean_dv", 0),
        0u);
    std::vector<std::string> modes;
    while (std::getline(in, line)) {
        std::stringstream row(line);
        std::vector<std::string> cells;
        for (std::string cell; std::getline(row, cell, ',');) {
            cells.push_back(cell);
        }
        ASSERT_EQ(cells.size(), 13u) << line;
        EXPECT_EQ(cells[0], "demo");
        modes.push_back(cells[1]);
        EXPECT_EQ(cells[6], "3"); // frame pairs
        EXPECT_GT(std::stoll(cells[7]), 0);
        EXPECT_TRUE(std::isfinite(std::stod(cells[8])));
    }
    EXPECT_EQ(modes, (std::vector<std::string>{"frame", "coherent"}));
}

} // namespace
