// `ramus batch INPUTS... --out DIR [--jobs N] [--render STYLE] [--size WxH]` (../shared/DESIGN.md):
// a whole dataset through the product's own commands. Each input runs as `ramus param` (and, with
// --render, `ramus render` of its result) in child processes of its own, so a mesh that fails —
// an error, a crash, memory exhausted — is recorded and the rest go on. Per input a folder
// DIR/<name>/ with param.ply, report.json, tree.json, centerlines.vtk (and render.png), the
// children's stderr in log.txt and, written last, result.json (its summary row); DIR/summary.csv
// has one row per input (name, status ok|failed, vertices, triangles, ends, seconds, error), is
// rewritten as inputs finish and is complete when the batch ends. Resumable: an input whose
// result.json says ok is skipped (its row kept); failed ones run again. Exit 1 when any input
// failed. --jobs defaults to what the cores and the free memory allow (each `param` reserves
// geometry::mesh_file_heap_bytes: ~108 bytes per byte of input file); a progress line on stderr
// when it is a terminal.
#include "tools/app/commands.h"

#include "geometry/error.h"
#include "geometry/memory/process_heap.h"
#include "tools/app/cli_options.h"
#include "tools/app/param_report.h"
#include "tools/app/progress_line.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace ramus::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct BatchArgs {
    std::vector<std::string> inputs;
    std::string out;
    int jobs = 0; // 0: from the cores and the memory
    std::string render;
    std::string size = "1024x768";
};

const std::set<std::string> kMeshExtensions = {".ply",  ".obj", ".stl", ".off",
                                               ".gltf", ".glb", ".vtk"};

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// The inputs as files: a folder gives its mesh files (by extension, sorted); a missing path
// stays, to fail as its own input.
std::vector<fs::path> expand_inputs(const std::vector<std::string>& inputs) {
    std::vector<fs::path> out;
    for (const std::string& in : inputs) {
        std::error_code ec;
        if (fs::is_directory(in, ec)) {
            std::vector<fs::path> found;
            for (const auto& e : fs::directory_iterator(in, ec)) {
                if (e.is_regular_file() && kMeshExtensions.count(lower(e.path().extension())) > 0) {
                    found.push_back(e.path());
                }
            }
            std::sort(found.begin(), found.end());
            out.insert(out.end(), found.begin(), found.end());
        } else {
            out.emplace_back(in);
        }
    }
    return out;
}

// Unique folder names: the file's stem, "_2", "_3" ... after repeats.
std::vector<std::string> folder_names(const std::vector<fs::path>& inputs) {
    std::vector<std::string> names;
    std::map<std::string, int> seen;
    for (const fs::path& p : inputs) {
        std::string stem = p.stem().string();
        if (stem.empty() || stem == "." || stem == "..") {
            stem = "mesh";
        }
        const int n = ++seen[stem];
        names.push_back(n == 1 ? stem : stem + "_" + std::to_string(n));
    }
    return names;
}

// Available memory (MemAvailable of /proc/meminfo), bytes; 0 when unknown.
std::uintmax_t available_memory() {
    std::ifstream in("/proc/meminfo");
    std::string key;
    std::uintmax_t kib = 0;
    std::string unit;
    while (in >> key >> kib >> unit) {
        if (key == "MemAvailable:") {
            return kib * 1024;
        }
    }
    return 0;
}

int default_jobs(const std::vector<fs::path>& inputs) {
    const int cores = std::max(1u, std::thread::hardware_concurrency());
    std::uintmax_t largest = 0;
    for (const fs::path& p : inputs) {
        largest = std::max<std::uintmax_t>(largest, geometry::mesh_file_heap_bytes(p));
    }
    const std::uintmax_t memory = available_memory();
    int by_memory = cores;
    if (memory > 0 && largest > 0) {
        by_memory = static_cast<int>(std::max<std::uintmax_t>(1, memory / largest));
    }
    return std::max(1, std::min(cores, by_memory));
}

struct Row {
    std::string name, status = "failed", error;
    long vertices = 0, triangles = 0, ends = 0;
    double seconds = 0.0;
};

nlohmann::json row_json(const Row& r) {
    return {{"name", r.name},           {"status", r.status}, {"vertices", r.vertices},
            {"triangles", r.triangles}, {"ends", r.ends},     {"seconds", r.seconds},
            {"error", r.error}};
}

Row row_from_json(const nlohmann::json& j) {
    Row r;
    r.name = j.value("name", "");
    r.status = j.value("status", "failed");
    r.vertices = j.value("vertices", 0L);
    r.triangles = j.value("triangles", 0L);
    r.ends = j.value("ends", 0L);
    r.seconds = j.value("seconds", 0.0);
    r.error = j.value("error", "");
    return r;
}

// CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n\r") == std::string::npos) {
        return s;
    }
    std::string out = "\"";
    for (const char c : s) {
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return out + "\"";
}

void write_summary(const fs::path& path, const std::vector<Row>& rows) {
    const fs::path temporary = path.parent_path() / ".summary.csv.ramus-tmp";
    {
        std::ofstream out(temporary);
        out << "name,status,vertices,triangles,ends,seconds,error\n";
        for (const Row& r : rows) {
            if (r.name.empty()) {
                continue; // not finished yet
            }
            char seconds[32];
            std::snprintf(seconds, sizeof seconds, "%.3f", r.seconds);
            out << csv_field(r.name) << ',' << r.status << ',' << r.vertices << ',' << r.triangles
                << ',' << r.ends << ',' << seconds << ',' << csv_field(r.error) << '\n';
        }
        if (!out.flush()) {
            throw geometry::IoError("cannot write " + path.string());
        }
    }
    fs::rename(temporary, path);
}

// The last `ramus: error: ...` line of a log (the child's one-line error), else its last line.
std::string error_of(const fs::path& log, int status) {
    std::ifstream in(log);
    std::string line, error, last;
    while (std::getline(in, line)) {
        if (line.rfind("ramus: error: ", 0) == 0) {
            error = line.substr(14);
        }
        if (!line.empty()) {
            last = line;
        }
    }
    if (!error.empty()) {
        return error;
    }
    if (WIFSIGNALED(status)) {
        return "killed by signal " + std::to_string(WTERMSIG(status));
    }
    return last.empty() ? "exit status " + std::to_string(WEXITSTATUS(status)) : last;
}

// One running child: `ramus <args>` with stdout to /dev/null and stderr appended to `log`.
pid_t spawn(const std::vector<std::string>& args, const fs::path& log) {
    const pid_t pid = fork();
    if (pid < 0) {
        throw std::runtime_error("batch: cannot fork");
    }
    if (pid == 0) {
        const int err = open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        const int null = open("/dev/null", O_WRONLY);
        if (err >= 0) {
            dup2(err, STDERR_FILENO);
        }
        if (null >= 0) {
            dup2(null, STDOUT_FILENO);
        }
        std::vector<char*> argv;
        argv.push_back(const_cast<char*>("ramus"));
        for (const std::string& a : args) {
            argv.push_back(const_cast<char*>(a.c_str()));
        }
        argv.push_back(nullptr);
        execv("/proc/self/exe", argv.data());
        _exit(127);
    }
    return pid;
}

std::size_t failed_count(const std::vector<Row>& rows) {
    return static_cast<std::size_t>(
        std::count_if(rows.begin(), rows.end(), [](const Row& r) { return r.status != "ok"; }));
}

struct Job {
    std::size_t index = 0;
    fs::path input, folder;
    bool rendering = false; // the second step (render) is running
    Clock::time_point start;
};

int run_batch(const BatchArgs& args) {
    if (args.out.empty()) {
        throw std::invalid_argument("--out DIR is required");
    }
    if (args.jobs < 0 || args.jobs > 256) {
        throw std::invalid_argument("--jobs must be within 1..256");
    }
    if (!args.render.empty()) {
        (void)parse_image_size(args.size); // bad usage before any mesh runs
    }
    const std::vector<fs::path> inputs = expand_inputs(args.inputs);
    if (inputs.empty()) {
        throw geometry::IoError("batch: no input meshes");
    }
    const std::vector<std::string> names = folder_names(inputs);
    const fs::path out(args.out);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (!fs::is_directory(out)) {
        throw geometry::IoError("batch: cannot create the output folder " + out.string());
    }
    const int jobs = args.jobs > 0 ? args.jobs : default_jobs(inputs);
    // Jobs that fill the cores are the parallelism: each child on one thread (the two-thread
    // stages of a lone `param` would only contend with the other jobs). Fewer jobs than cores
    // share the rest.
    const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
    const int child_threads = jobs >= cores ? 1 : std::max(2, cores / jobs);
    std::vector<Row> rows(inputs.size());
    std::vector<std::size_t> pending;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
        // Resumable: a finished, successful input keeps its row.
        std::ifstream done(out / names[i] / "result.json");
        if (done) {
            try {
                const Row r = row_from_json(nlohmann::json::parse(done));
                if (r.status == "ok") {
                    rows[i] = r;
                    continue;
                }
            } catch (const std::exception&) {
                // unreadable: run it again
            }
        }
        pending.push_back(i);
    }
    ProgressLine progress("batch");
    std::size_t finished = inputs.size() - pending.size(), failed = 0;
    const auto report_progress = [&] {
        progress.update(std::to_string(finished) + "/" + std::to_string(inputs.size()) +
                            " meshes (" + std::to_string(failed) + " failed)",
                        double(finished) / double(inputs.size()));
    };
    report_progress();
    std::map<pid_t, Job> running;
    std::size_t next = 0;
    const auto start_param = [&](std::size_t i) {
        Job job;
        job.index = i;
        job.input = inputs[i];
        job.folder = out / names[i];
        fs::create_directories(job.folder, ec);
        fs::remove(job.folder / "result.json", ec);
        fs::remove(job.folder / "log.txt", ec);
        job.start = Clock::now();
        const pid_t pid = spawn(
            {"param", job.input.string(), "--out", (job.folder / "param.ply").string(), "--report",
             (job.folder / "report.json").string(), "--tree", (job.folder / "tree.json").string(),
             "--centerlines", (job.folder / "centerlines.vtk").string(), "--threads",
             std::to_string(child_threads)},
            job.folder / "log.txt");
        running.emplace(pid, job);
    };
    const auto finish = [&](const Job& job, bool ok, const std::string& error) {
        Row r;
        r.name = names[job.index];
        r.status = ok ? "ok" : "failed";
        r.error = error;
        r.seconds = std::chrono::duration<double>(Clock::now() - job.start).count();
        try {
            std::ifstream in(job.folder / "report.json");
            if (in) {
                const nlohmann::json report = nlohmann::json::parse(in);
                r.vertices = report["mesh"].value("vertices", 0L);
                r.triangles = report["mesh"].value("triangles", 0L);
                r.ends = report.contains("tree") ? report["tree"].value("ends", 0L) : 0L;
            }
        } catch (const std::exception&) {
            // a failed input may leave no report
        }
        rows[job.index] = r;
        {
            std::ofstream result(job.folder / "result.json");
            result << row_json(r).dump(2) << "\n";
        }
        ++finished;
        failed += ok ? 0 : 1;
        write_summary(out / "summary.csv", rows);
        report_progress();
    };
    while (next < pending.size() || !running.empty()) {
        while (next < pending.size() && static_cast<int>(running.size()) < jobs) {
            start_param(pending[next++]);
        }
        int status = 0;
        const pid_t pid = waitpid(-1, &status, 0);
        if (pid < 0) {
            throw std::runtime_error("batch: waitpid failed");
        }
        auto it = running.find(pid);
        if (it == running.end()) {
            continue;
        }
        Job job = it->second;
        running.erase(it);
        const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
        if (!ok) {
            finish(job, false, error_of(job.folder / "log.txt", status));
            continue;
        }
        if (!args.render.empty() && !job.rendering) {
            job.rendering = true;
            const pid_t r =
                spawn({"render", (job.folder / "param.ply").string(), "--style", args.render,
                       "--size", args.size, "--out", (job.folder / "render.png").string()},
                      job.folder / "log.txt");
            running.emplace(r, job);
            continue;
        }
        finish(job, true, "");
    }
    progress.finish();
    write_summary(out / "summary.csv", rows);
    std::printf("ramus batch: %zu meshes, %zu ok, %zu failed; %s\n", inputs.size(),
                inputs.size() - failed_count(rows), failed_count(rows),
                (out / "summary.csv").string().c_str());
    return failed_count(rows) == 0 ? 0 : 1;
}

} // namespace

void add_batch_command(CLI::App& root, CommandRun& run) {
    auto args = std::make_shared<BatchArgs>();
    CLI::App* sub = root.add_subcommand(
        "batch", "parameterize a dataset: one folder per mesh, summary.csv, resumable, failures "
                 "isolated");
    sub->add_option("inputs", args->inputs, "mesh files or folders of them")->required();
    sub->add_option("--out", args->out, "output folder")->required();
    sub->add_option("--jobs", args->jobs,
                    "meshes at once (default: what the cores and the free memory allow)");
    sub->add_option("--render", args->render,
                    "also render each result with these styles (as render --style)");
    sub->add_option("--size", args->size, "render size WxH")->capture_default_str();
    sub->callback([&run, args] {
        run = [args] {
            return run_batch(*args);
        };
    });
}

} // namespace ramus::app
