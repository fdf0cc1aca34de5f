// glTF 2.0 binary writer (write_glb in write_mesh.h): one mesh, one triangle primitive.
// TEXCOORD_0 = (U, G) lets any viewer texture by the parameterization; the custom attributes
// (underscore-prefixed, as the specification requires) keep the exact fields.
#include "geometry/io/detail/byte_order.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/writer_support.h"
#include "geometry/io/write_mesh.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>

namespace ramus::geometry {

using namespace io_detail;

namespace {

constexpr int kFloat = 5126;
constexpr int kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962;
constexpr int kElementArrayBuffer = 34963;

struct GlbBuilder {
    std::string bin;
    nlohmann::json views = nlohmann::json::array();
    nlohmann::json accessors = nlohmann::json::array();

    // Appends a tightly packed view and an accessor over it; returns the accessor index.
    int add(const std::string& data, int component, const char* type, std::size_t count, int target,
            nlohmann::json extra = nlohmann::json::object()) {
        while (bin.size() % 4 != 0) {
            bin += '\0';
        }
        views.push_back({{"buffer", 0},
                         {"byteOffset", bin.size()},
                         {"byteLength", data.size()},
                         {"target", target}});
        bin += data;
        nlohmann::json accessor = {{"bufferView", views.size() - 1},
                                   {"componentType", component},
                                   {"count", count},
                                   {"type", type}};
        accessor.update(extra);
        accessors.push_back(accessor);
        return static_cast<int>(accessors.size() - 1);
    }
};

} // namespace

void write_glb(const std::filesystem::path& path, const Mesh& mesh, const WriteOptions& options) {
    const std::string name = display_name(path);
    check_writable(mesh, name);
    const std::vector<OutputField> fields = output_fields(mesh, options.extra_fields, name);
    const Eigen::Index nv = mesh.V.rows();
    const Eigen::Index nf = mesh.F.rows();
    GlbBuilder glb;

    std::string data;
    float lo[3] = {std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                   std::numeric_limits<float>::max()};
    float hi[3] = {-lo[0], -lo[1], -lo[2]};
    for (Eigen::Index i = 0; i < nv; ++i) {
        for (int k = 0; k < 3; ++k) {
            const auto x = static_cast<float>(mesh.V(i, k));
            lo[k] = std::min(lo[k], x);
            hi[k] = std::max(hi[k], x);
            store(data, x, false);
        }
    }
    nlohmann::json attributes;
    attributes["POSITION"] =
        glb.add(data, kFloat, "VEC3", static_cast<std::size_t>(nv), kArrayBuffer,
                {{"min", {lo[0], lo[1], lo[2]}}, {"max", {hi[0], hi[1], hi[2]}}});

    data.clear();
    for (Eigen::Index t = 0; t < nf; ++t) {
        for (int k = 0; k < 3; ++k) {
            store(data, static_cast<std::uint32_t>(mesh.F(t, k)), false);
        }
    }
    const int indices = glb.add(data, kUnsignedInt, "SCALAR", static_cast<std::size_t>(3 * nf),
                                kElementArrayBuffer);

    const Eigen::VectorXd* u = nullptr;
    const Eigen::VectorXd* g = nullptr;
    for (const OutputField& f : fields) {
        if (f.name == kUField)
            u = f.values;
        if (f.name == kGeodesicField)
            g = f.values;
    }
    if (u != nullptr || g != nullptr) {
        data.clear();
        for (Eigen::Index i = 0; i < nv; ++i) {
            store(data, u != nullptr ? static_cast<float>((*u)[i]) : 0.0f, false);
            store(data, g != nullptr ? static_cast<float>((*g)[i]) : 0.0f, false);
        }
        attributes["TEXCOORD_0"] =
            glb.add(data, kFloat, "VEC2", static_cast<std::size_t>(nv), kArrayBuffer);
    }
    for (const OutputField& f : fields) {
        data.clear();
        for (Eigen::Index i = 0; i < nv; ++i) {
            const double v = (*f.values)[i];
            store(data,
                  f.type == FieldType::uint8   ? static_cast<float>(feature_byte(v))
                  : f.type == FieldType::int32 ? static_cast<float>(id_int(v))
                                               : static_cast<float>(v),
                  false);
        }
        std::string attribute = "_" + f.name;
        std::transform(attribute.begin(), attribute.end(), attribute.begin(),
                       [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
        attributes[attribute] =
            glb.add(data, kFloat, "SCALAR", static_cast<std::size_t>(nv), kArrayBuffer);
    }
    while (glb.bin.size() % 4 != 0) {
        glb.bin += '\0';
    }

    const nlohmann::json document = {
        {"asset", {{"version", "2.0"}, {"generator", "ramus"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"meshes",
         {{{"primitives", {{{"attributes", attributes}, {"indices", indices}, {"mode", 4}}}}}}},
        {"buffers", {{{"byteLength", glb.bin.size()}}}},
        {"bufferViews", glb.views},
        {"accessors", glb.accessors}};
    std::string json = document.dump();
    while (json.size() % 4 != 0) {
        json += ' ';
    }

    std::string out;
    store(out, std::uint32_t{0x46546C67}, false); // "glTF"
    store(out, std::uint32_t{2}, false);
    store(out, static_cast<std::uint32_t>(12 + 8 + json.size() + 8 + glb.bin.size()), false);
    store(out, static_cast<std::uint32_t>(json.size()), false);
    store(out, std::uint32_t{0x4E4F534A}, false); // "JSON"
    out += json;
    store(out, static_cast<std::uint32_t>(glb.bin.size()), false);
    store(out, std::uint32_t{0x004E4942}, false); // "BIN\0"
    out += glb.bin;
    write_file_bytes(path, out);
}

} // namespace ramus::geometry
