// `ramus param` end to end, as a user runs it (the built binary): the PLY and JSON outputs of
// ../shared/DESIGN.md ("param outputs") on a generated bent tube with a user root.
#include "geometry/io/read_mesh.h"
#include "geometry/io/write_mesh.h"
#include "geometry/shapes/primitives.h"
#include "geometry/shapes/tube_tree.h"
#include "tests/support/run_ramus.h"
#include "tests/support/shared_data.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace ramus {
namespace {

int run_ramus(const std::string& args) {
    return test::run_ramus(args).exit_code;
}

/// `a` and a copy of it moved by dx along x (one mesh, two components unless they touch).
geometry::Mesh with_shifted_copy(const geometry::Mesh& a, double dx) {
    geometry::Mesh both;
    both.V.resize(2 * a.V.rows(), 3);
    both.V << a.V, a.V;
    both.V.bottomRows(a.V.rows()).col(0).array() += dx;
    both.F.resize(2 * a.F.rows(), 3);
    both.F << a.F, a.F.array() + int(a.V.rows());
    return both;
}

class ParamCli : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("ramus_param_cli_" + std::to_string(getpid()));
        std::filesystem::create_directories(dir_);
        mesh_ = geometry::make_bent_tube(0.5, 3.0, 2.0, 1.5, 24, true);
        geometry::write_mesh(dir_ / "tube.ply", mesh_);
    }
    void TearDown() override {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    std::filesystem::path dir_;
    geometry::Mesh mesh_;
};

TEST_F(ParamCli, WritesThePlyAndTheReportOfTheDesign) {
    const auto out = dir_ / "out.ply", report = dir_ / "report.json";
    ASSERT_EQ(run_ramus("param " + (dir_ / "tube.ply").string() + " --root 0 --out " +
                        out.string() + " --report " + report.string()),
              0);

    // PLY: binary little endian, float x y z geodesic u, uchar feature, int branch, float
    // branch_u, list uchar int faces.
    std::ifstream ply(out, std::ios::binary);
    std::string header, line;
    while (std::getline(ply, line) && line != "end_header") {
        header += line + "\n";
    }
    EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos) << header;
    for (const char* p :
         {"property float x", "property float y", "property float z", "property float geodesic",
          "property float u", "property uchar feature", "property int branch",
          "property float branch_u", "property list uchar int vertex_indices"}) {
        EXPECT_NE(header.find(p), std::string::npos) << p << "\n" << header;
    }
    const geometry::Mesh written = geometry::read_mesh(out);
    ASSERT_EQ(written.V.rows(), mesh_.V.rows()); // a clean generated tube: nothing removed
    ASSERT_EQ(written.F.rows(), mesh_.F.rows());
    const Eigen::VectorXd& G = written.vertex_fields.at("geodesic");
    const Eigen::VectorXd& U = written.vertex_fields.at("u");
    const Eigen::VectorXd& feature = written.vertex_fields.at("feature");

    // JSON report.
    std::ifstream in(report);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["mesh"]["vertices"].get<long>(), written.V.rows());
    EXPECT_EQ(j["mesh"]["triangles"].get<long>(), written.F.rows());
    EXPECT_EQ(j["mesh"]["components"].get<int>(), 1);
    EXPECT_EQ(j["mesh"]["boundary_loops"].get<int>(), 0);
    const int root = j["root"]["vertex"].get<int>();
    EXPECT_EQ(j["root"]["source"].get<std::string>(), "user");
    ASSERT_GE(root, 0);
    ASSERT_LT(root, written.V.rows());
    for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(j["root"]["position"][k].get<double>(), written.V(root, k), 1e-6);
    }
    EXPECT_EQ(j["source"]["kind"].get<std::string>(), "vertex");
    EXPECT_EQ(j["source"]["vertices"].get<int>(), 1);
    // U from the source rises along the tube: one minimum (the source), at least one maximum.
    EXPECT_EQ(j["u_critical"]["minima"].get<int>(), 1);
    EXPECT_GE(j["u_critical"]["maxima"].get<int>(), 1);
    EXPECT_GE(j["u_critical"]["saddles"].get<int>(), 0);
    EXPECT_TRUE(j["endpoints"].is_array());
    EXPECT_TRUE(j["features"]["endpoints"].is_array());
    EXPECT_TRUE(j["features"]["branch_points"].is_array());
    for (const char* t : {"load", "geodesic", "curvature", "field", "poisson", "contraction",
                          "sphere_test", "total"}) {
        ASSERT_TRUE(j["timings_ms"].contains(t)) << t;
        EXPECT_GE(j["timings_ms"][t].get<double>(), 0.0) << t;
    }

    // Fields: G(root) = U(root) = 0, max U = max G (float precision), root flagged 3, an
    // end-point (1) at the far end of the tube.
    EXPECT_EQ(G[root], 0.0);
    EXPECT_EQ(U[root], 0.0);
    EXPECT_GT(G.maxCoeff(), 3.0);
    EXPECT_NEAR(U.maxCoeff(), G.maxCoeff(), 1e-5 * G.maxCoeff());
    EXPECT_EQ(feature[root], 3.0);
    EXPECT_GE((feature.array() == 1.0).count(), 1);
    for (int v : j["features"]["endpoints"]) {
        EXPECT_EQ(feature[v], 1.0);
    }
}

// An automatic root on a flat cap (the tube's fan caps are planar discs) is the whole cap: the
// report says so and U and G are 0 on exactly that many vertices.
TEST_F(ParamCli, AutomaticRootOnAFlatCapIsTheWholeCap) {
    const auto out = dir_ / "auto.ply", report = dir_ / "auto.json";
    ASSERT_EQ(run_ramus("param " + (dir_ / "tube.ply").string() + " --out " + out.string() +
                        " --report " + report.string()),
              0);
    std::ifstream in(report);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["root"]["source"].get<std::string>(), "auto");
    EXPECT_EQ(j["source"]["kind"].get<std::string>(), "cap");
    const int count = j["source"]["vertices"].get<int>();
    EXPECT_GT(count, 24); // the rim and the centre at least
    const geometry::Mesh written = geometry::read_mesh(out);
    const Eigen::VectorXd& U = written.vertex_fields.at("u");
    const Eigen::VectorXd& G = written.vertex_fields.at("geodesic");
    EXPECT_EQ((U.array() == 0.0).count(), count);
    EXPECT_EQ((G.array() == 0.0).count(), count);
    EXPECT_GE(U.minCoeff(), 0.0);
    EXPECT_EQ(j["u_critical"]["minima"].get<int>(), 1);
    EXPECT_EQ(j["u_critical"]["maxima"].get<int>(), 1);
    EXPECT_EQ(j["features"]["endpoints"].size(), 1u);
}

// Two closed tubes touching along a line (non-manifold edges after welding): `param
// --component all` splits the contact vertices, reports the copies with the input vertex each
// stands for, and G and U are non-negative with one minimum per tube.
TEST_F(ParamCli, TouchingTubesAreSplitAndReported) {
    const geometry::Mesh a = geometry::make_cylinder(1.0, 5.0, 32, 20, true);
    const geometry::Mesh both = with_shifted_copy(a, 2.0); // touching along x = 1
    geometry::write_mesh(dir_ / "touching.ply", both);
    const auto out = dir_ / "touching_out.ply", report = dir_ / "touching.json";
    ASSERT_EQ(run_ramus("param " + (dir_ / "touching.ply").string() + " --component all --out " +
                        out.string() + " --report " + report.string()),
              0);
    std::ifstream in(report);
    const nlohmann::json j = nlohmann::json::parse(in);
    const nlohmann::json& c = j["cleaning"];
    EXPECT_EQ(c["non_manifold_edges"].get<int>(), 20);
    EXPECT_EQ(c["vertices_split"].get<int>(), 21);
    EXPECT_EQ(c["vertices_added"].get<int>(), 21);
    EXPECT_EQ(j["mesh"]["components"].get<int>(), 2);
    EXPECT_EQ(j["mesh"]["vertices"].get<long>(), 2 * a.V.rows() - 21 + 21);
    const geometry::Mesh written = geometry::read_mesh(out);
    ASSERT_EQ(c["split_copies"].size(), 21u);
    for (const auto& pair : c["split_copies"]) {
        const int copy = pair[0].get<int>(), input = pair[1].get<int>();
        EXPECT_EQ((written.V.row(copy) - both.V.row(input)).norm(), 0.0);
    }
    EXPECT_GE(written.vertex_fields.at("geodesic").minCoeff(), 0.0);
    EXPECT_GE(written.vertex_fields.at("u").minCoeff(), 0.0);
    EXPECT_EQ(j["u_critical"]["minima"].get<int>(), 2);
}

// Half-written results: when a later output cannot be written, no output of the run stays (and
// no temporary either); a file from an earlier run is kept until a run succeeds.
TEST_F(ParamCli, AFailingOutputLeavesNothingBehind) {
    const auto out = dir_ / "all_or_nothing.ply";
    const std::string mesh = (dir_ / "tube.ply").string();
    EXPECT_EQ(run_ramus("param " + mesh + " --root 0 --out " + out.string() + " --report " +
                        (dir_ / "missing" / "r.json").string()),
              1);
    EXPECT_FALSE(std::filesystem::exists(out));
    for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
        EXPECT_EQ(entry.path().filename().string().find(".ramus-"), std::string::npos)
            << entry.path();
    }
    ASSERT_EQ(run_ramus("param " + mesh + " --root 0 --out " + out.string()), 0);
    const auto before = std::filesystem::file_size(out);
    EXPECT_EQ(run_ramus("param " + mesh + " --out " + out.string() + " --report " +
                        (dir_ / "missing" / "r.json").string()),
              1);
    EXPECT_EQ(std::filesystem::file_size(out), before);
}

// The report names the root actually used: with several components and a user root, the first
// listed root is the user's vertex (as cleaned), not another component's.
TEST_F(ParamCli, ReportNamesTheUserRootWithAllComponents) {
    const geometry::Mesh a = geometry::make_cylinder(0.5, 3.0, 16, 10, true);
    const geometry::Mesh both = with_shifted_copy(a, 5.0);
    geometry::write_mesh(dir_ / "two.ply", both);
    const int user = int(a.V.rows()) + 7; // on the second tube
    const auto report = dir_ / "two.json";
    ASSERT_EQ(run_ramus("param " + (dir_ / "two.ply").string() + " --component all --root " +
                        std::to_string(user) + " --report " + report.string()),
              0);
    std::ifstream in(report);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["root"]["source"].get<std::string>(), "user");
    const int root = j["root"]["vertex"].get<int>();
    const auto& p = j["root"]["position"];
    EXPECT_FLOAT_EQ(float(p[0].get<double>()), float(both.V(user, 0))); // the PLY holds floats
    EXPECT_FLOAT_EQ(float(p[1].get<double>()), float(both.V(user, 1))); // the PLY holds floats
    EXPECT_FLOAT_EQ(float(p[2].get<double>()), float(both.V(user, 2))); // the PLY holds floats
    EXPECT_GE(root, 0);
}

// DESIGN.md "param --tree FILE.json --centerlines FILE.vtk": the tree of a generated Y — one root,
// one junction, two ends, three branches directed away from the root, each with its length,
// radii and tortuosity — and the PLY's branch ids and branch_u (VTK reads the centre lines in
// real_clients_test.py).
TEST_F(ParamCli, WritesTheVesselTreeAndItsCentreLines) {
    const geometry::TubeTree y = geometry::make_tube_tree(geometry::TubeShape::y);
    geometry::write_mesh(dir_ / "y.ply", y.mesh);
    const auto tree = dir_ / "tree.json", lines = dir_ / "lines.vtk", out = dir_ / "y_out.ply";
    ASSERT_EQ(run_ramus("param " + (dir_ / "y.ply").string() + " --out " + out.string() +
                        " --tree " + tree.string() + " --centerlines " + lines.string()),
              0);
    std::ifstream in(tree);
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j["nodes"].size(), 4u);
    ASSERT_EQ(j["branches"].size(), 3u);
    std::map<std::string, int> kinds;
    for (const auto& n : j["nodes"]) {
        ++kinds[n["kind"].get<std::string>()];
        EXPECT_EQ(n["position"].size(), 3u);
        EXPECT_GE(n["vertex"].get<int>(), 0);
    }
    EXPECT_EQ(kinds["root"], 1);
    EXPECT_EQ(kinds["junction"], 1);
    EXPECT_EQ(kinds["end"], 2);
    EXPECT_EQ(j["nodes"][0]["kind"], "root");
    for (const auto& b : j["branches"]) {
        EXPECT_LT(b["from"].get<int>(), b["to"].get<int>()); // away from the root
        EXPECT_GT(b["length"].get<double>(), 0.0);
        EXPECT_LE(b["radius_min"].get<double>(), b["radius_mean"].get<double>());
        EXPECT_LE(b["radius_mean"].get<double>(), b["radius_max"].get<double>());
        EXPECT_GE(b["tortuosity"].get<double>(), 1.0);
    }
    const geometry::Mesh written = geometry::read_mesh(out);
    const Eigen::VectorXd& branch = written.vertex_fields.at("branch");
    const Eigen::VectorXd& branch_u = written.vertex_fields.at("branch_u");
    EXPECT_EQ(branch.minCoeff(), 0.0);
    EXPECT_EQ(branch.maxCoeff(), 2.0);
    EXPECT_GE(branch_u.minCoeff(), 0.0);
    std::ifstream vtk(lines);
    std::string first;
    std::getline(vtk, first);
    EXPECT_EQ(first, "# vtk DataFile Version 3.0");
}

// DESIGN.md: long work prints progress to stderr when it is a terminal, nothing extra when not.
TEST_F(ParamCli, ProgressLineOnlyOnATerminal) {
    const std::string args =
        "param " + (dir_ / "tube.ply").string() + " --root 0 --out " + (dir_ / "out.ply").string();
    const test::RamusOutcome piped = test::run_ramus(args);
    EXPECT_EQ(piped.exit_code, 0);
    EXPECT_EQ(piped.stderr_text, "");
    // script(1) runs the command on a pseudo-terminal and copies what it writes.
    const std::string cmd =
        "script -qec '" + (test::binary_dir() / "ramus").string() + " " + args + "' /dev/null";
    FILE* pipe = popen(cmd.c_str(), "r");
    ASSERT_NE(pipe, nullptr);
    std::string out;
    std::array<char, 4096> buf{};
    for (std::size_t n; (n = fread(buf.data(), 1, buf.size(), pipe)) > 0;) {
        out.append(buf.data(), n);
    }
    EXPECT_EQ(pclose(pipe), 0);
    // One line redrawn in place (carriage return, erase, stage, percent, elapsed) and erased at
    // the end: no newline, the stages in order.
    EXPECT_EQ(out.rfind("\r\033[Kramus: param: reading   0% ", 0), 0u) << out;
    const std::size_t factorizing = out.find("ramus: param: factorizing "),
                      features = out.find("ramus: param: features ");
    EXPECT_NE(factorizing, std::string::npos) << out;
    EXPECT_NE(features, std::string::npos) << out;
    EXPECT_LT(factorizing, features);
    EXPECT_EQ(out.find('\n'), std::string::npos) << out;
    ASSERT_GE(out.size(), 4u);
    EXPECT_EQ(out.substr(out.size() - 4), "\r\033[K") << out;
}

TEST_F(ParamCli, BadRootIsOneErrorLine) {
    EXPECT_EQ(run_ramus("param " + (dir_ / "tube.ply").string() + " --root 999999999"), 1);
    // A malformed option value is bad usage (2); a vertex the mesh lacks is bad input (1).
    EXPECT_EQ(run_ramus("param " + (dir_ / "tube.ply").string() + " --root abc"), 2);
    EXPECT_EQ(run_ramus("param " + (dir_ / "missing.ply").string() + " --root 0"), 1);
}

} // namespace
} // namespace ramus
