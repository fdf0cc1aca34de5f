// libFuzzer targets (issue 14): one executable per input parser, chosen by RAMUS_FUZZ_TARGET at
// compile time (tests/fuzz/CMakeLists.txt). The contract fuzzed: any byte string either parses
// or throws the parser's documented one-line error (geometry::Error for mesh readers,
// engine::Error for style files, std::invalid_argument for input scripts) — never a crash, a
// hang, a leak, undefined behaviour or another exception type (which escapes and aborts).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#if RAMUS_FUZZ_STYLE
#include "engine/core/error.h"
#include "passes/frame/style_settings.h"
#elif RAMUS_FUZZ_SCRIPT
#include "tools/app/viewer/input_script.h"

#include <stdexcept>
#else
#include "geometry/error.h"
#include "geometry/io/gltf_reader.h"
#include "geometry/io/obj_reader.h"
#include "geometry/io/off_reader.h"
#include "geometry/io/ply_reader.h"
#include "geometry/io/stl_reader.h"
#include "geometry/io/vtk_reader.h"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view bytes(reinterpret_cast<const char*>(data), size);
#if RAMUS_FUZZ_STYLE
    try {
        ramus::frame::StyleSettings settings;
        for (const auto& [key, text] : ramus::frame::parse_style_text(bytes, "fuzz.json")) {
            try {
                ramus::frame::set_style_parameter(settings, key, text);
            } catch (const std::invalid_argument&) {
                // a bad value for a known key: the documented error
            }
        }
    } catch (const ramus::engine::Error&) {
    }
#elif RAMUS_FUZZ_SCRIPT
    try {
        (void)ramus::app::viewer::parse_input_script(std::string(bytes));
    } catch (const std::invalid_argument&) {
    }
#else
    using namespace ramus::geometry;
    try {
#if RAMUS_FUZZ_PLY
        (void)parse_ply(bytes, "fuzz.ply");
#elif RAMUS_FUZZ_OBJ
        (void)parse_obj(bytes, "fuzz.obj");
#elif RAMUS_FUZZ_STL
        (void)parse_stl(bytes, "fuzz.stl");
#elif RAMUS_FUZZ_OFF
        (void)parse_off(bytes, "fuzz.off");
#elif RAMUS_FUZZ_VTK
        (void)parse_vtk(bytes, "fuzz.vtk");
#elif RAMUS_FUZZ_GLTF
        (void)parse_gltf(bytes, false, "fuzz.gltf");
#elif RAMUS_FUZZ_GLB
        (void)parse_gltf(bytes, true, "fuzz.glb");
#else
#error "RAMUS_FUZZ_<TARGET> not set"
#endif
    } catch (const Error&) {
    }
#endif
    return 0;
}
