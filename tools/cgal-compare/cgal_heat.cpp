// CGAL Heat_method_3 on one mesh, timed: build (operators and both factorizations, the
// constructor) and one solve from a source vertex, Direct or on the intrinsic Delaunay
// triangulation. Prints one JSON line; with --out, the distances (one per line, PLY vertex order).
//   cgal_heat MESH [--idt] [--source V] [--repeats N] [--out FILE]
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

using Kernel = CGAL::Simple_cartesian<double>;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Vertex = Mesh::Vertex_index;
using Clock = std::chrono::steady_clock;

namespace {

double ms_since(Clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

template <typename Method>
int run(Mesh& mesh, const char* method, int source, int repeats, const std::string& out) {
    std::vector<double> build, solve;
    auto distance = mesh.add_property_map<Vertex, double>("v:ramus_distance", 0.0).first;
    for (int r = 0; r < repeats; ++r) {
        auto t0 = Clock::now();
        CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, Method> heat(mesh);
        build.push_back(ms_since(t0));
        t0 = Clock::now();
        heat.add_source(Vertex(static_cast<Mesh::size_type>(source)));
        heat.estimate_geodesic_distances(distance);
        solve.push_back(ms_since(t0));
    }
    std::printf("{\"method\": \"%s\", \"vertices\": %zu, \"faces\": %zu, \"build_ms\": %.2f, "
                "\"solve_ms\": %.2f, \"total_ms\": %.2f, \"repeats\": %d}\n",
                method, static_cast<size_t>(mesh.number_of_vertices()),
                static_cast<size_t>(mesh.number_of_faces()), median(build), median(solve),
                median(build) + median(solve), repeats);
    if (!out.empty()) {
        std::ofstream file(out);
        file.precision(17);
        for (Vertex v : mesh.vertices()) {
            file << distance[v] << '\n';
        }
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::cerr << "usage: cgal_heat MESH [--idt] [--source V] [--repeats N] [--out FILE]\n";
        return 2;
    }
    bool idt = false;
    int source = 0, repeats = 1;
    std::string out;
    for (int i = 2; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--idt") {
            idt = true;
        } else if (a == "--source" && i + 1 < argc) {
            source = std::atoi(argv[++i]);
        } else if (a == "--repeats" && i + 1 < argc) {
            repeats = std::max(1, std::atoi(argv[++i]));
        } else if (a == "--out" && i + 1 < argc) {
            out = argv[++i];
        } else {
            std::cerr << "cgal_heat: error: unknown argument " << a << '\n';
            return 2;
        }
    }
    Mesh mesh;
    if (!CGAL::IO::read_polygon_mesh(argv[1], mesh) || mesh.is_empty() ||
        !CGAL::is_triangle_mesh(mesh)) {
        std::cerr << "cgal_heat: error: cannot read a triangle mesh from " << argv[1] << '\n';
        return 1;
    }
    if (source < 0 || static_cast<size_t>(source) >= mesh.number_of_vertices()) {
        std::cerr << "cgal_heat: error: source out of range\n";
        return 1;
    }
    return idt ? run<CGAL::Heat_method_3::Intrinsic_Delaunay>(mesh, "intrinsic_delaunay", source,
                                                              repeats, out)
               : run<CGAL::Heat_method_3::Direct>(mesh, "direct", source, repeats, out);
}
