#pragma once
// A mesh as the frame benchmarks render it (`bench frame`, `bench coherence`): `demo` (the
// built-in vessel tree, its own camera and scalar) or a mesh file parameterized as `ramus param`
// does it (U and the vessel tree's branch ids on the cleaned mesh).
#include "geometry/mesh/mesh.h"
#include "passes/frame/frame_renderer.h"

#include <string>
#include <vector>

namespace ramus::app {

struct BenchMesh {
    std::string name; ///< `demo` or the path as given
    std::string label;
    geometry::Mesh mesh;
    std::vector<float> scalar; ///< empty: resolve_vertex_scalar per style
    frame::FrameOptions options;
};

/// `up`: y or z (ignored for the demo); `camera`: az,el[,dist] or empty for the default.
BenchMesh load_bench_mesh(const std::string& spec, const std::string& up,
                          const std::string& camera);

} // namespace ramus::app
