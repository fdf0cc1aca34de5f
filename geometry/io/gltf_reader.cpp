#include "geometry/io/gltf_reader.h"

#include "geometry/error.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/input_limits.h"
#include "geometry/mesh/validate_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <limits>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace ramus::geometry {

namespace {

// Images are not needed for geometry: skip decoding them.
bool ignore_image(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                  const unsigned char*, int, void*) {
    return true;
}

std::string first_line(const std::string& s) {
    std::string line = s.substr(0, s.find('\n'));
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '.')) {
        line.pop_back();
    }
    return line;
}

class AccessorReader {
public:
    AccessorReader(const tinygltf::Model& model, std::string name)
        : model_(model), name_(std::move(name)) {}

    // Returns all values of accessor `index` as doubles, `components` per element.
    std::vector<double> read(int index, int& components, const char* what) const {
        if (index < 0 || index >= static_cast<int>(model_.accessors.size())) {
            throw IoError(name_ + ": glTF " + what + " accessor " + std::to_string(index) +
                          " does not exist");
        }
        const tinygltf::Accessor& accessor = model_.accessors[static_cast<std::size_t>(index)];
        if (accessor.sparse.isSparse) {
            throw IoError(name_ + ": glTF sparse accessors are not supported");
        }
        components = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(accessor.type));
        const int size =
            tinygltf::GetComponentSizeInBytes(static_cast<std::uint32_t>(accessor.componentType));
        if (components <= 0 || size <= 0) {
            throw IoError(name_ + ": glTF " + what + " accessor has an invalid type");
        }
        const auto count = static_cast<std::size_t>(accessor.count);
        std::vector<double> values;
        if (accessor.bufferView < 0) {
            // Only meaningful with sparse data (unsupported); its count is not bounded by any
            // buffer, so it is refused rather than allocated.
            throw IoError(name_ + ": glTF " + what + " accessor has no buffer view");
        }
        if (accessor.bufferView >= static_cast<int>(model_.bufferViews.size())) {
            throw IoError(name_ + ": glTF accessor references a missing buffer view");
        }
        const tinygltf::BufferView& view =
            model_.bufferViews[static_cast<std::size_t>(accessor.bufferView)];
        if (view.buffer < 0 || view.buffer >= static_cast<int>(model_.buffers.size())) {
            throw IoError(name_ + ": glTF buffer view references a missing buffer");
        }
        const std::vector<unsigned char>& data =
            model_.buffers[static_cast<std::size_t>(view.buffer)].data;
        const std::size_t element = static_cast<std::size_t>(components * size);
        const std::size_t stride = view.byteStride != 0 ? view.byteStride : element;
        // The whole accessor must lie inside its view and the view inside its buffer.
        if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
            throw IoError(name_ + ": glTF buffer view lies outside its buffer (truncated file?)");
        }
        if (count > 0 && (accessor.byteOffset > view.byteLength ||
                          (count - 1) > (view.byteLength - accessor.byteOffset) / stride ||
                          accessor.byteOffset + (count - 1) * stride + element > view.byteLength)) {
            throw IoError(name_ + ": glTF " + what + " accessor lies outside its buffer view");
        }
        values.resize(count * static_cast<std::size_t>(components));
        const unsigned char* base = data.data() + view.byteOffset + accessor.byteOffset;
        for (std::size_t i = 0; i < count; ++i) {
            const unsigned char* p = base + i * stride;
            for (int c = 0; c < components; ++c) {
                values[i * static_cast<std::size_t>(components) + static_cast<std::size_t>(c)] =
                    component(p + c * size, accessor.componentType, accessor.normalized);
            }
        }
        return values;
    }

private:
    static double component(const unsigned char* p, int type, bool normalized) {
        auto get = [p](auto tag) {
            decltype(tag) v;
            std::memcpy(&v, p, sizeof v);
            return v;
        };
        switch (type) {
        case TINYGLTF_COMPONENT_TYPE_BYTE: {
            const double v = get(std::int8_t{});
            return normalized ? std::max(v / 127.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
            const double v = get(std::uint8_t{});
            return normalized ? v / 255.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_SHORT: {
            const double v = get(std::int16_t{});
            return normalized ? std::max(v / 32767.0, -1.0) : v;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            const double v = get(std::uint16_t{});
            return normalized ? v / 65535.0 : v;
        }
        case TINYGLTF_COMPONENT_TYPE_INT:
            return get(std::int32_t{});
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
            return get(std::uint32_t{});
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
            return get(float{});
        case TINYGLTF_COMPONENT_TYPE_DOUBLE:
            return get(double{});
        default:
            return 0.0;
        }
    }

    const tinygltf::Model& model_;
    std::string name_;
};

Eigen::Matrix4d local_transform(const tinygltf::Node& node) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
    if (node.matrix.size() == 16) {
        for (int c = 0; c < 4; ++c) {
            for (int r = 0; r < 4; ++r) {
                m(r, c) = node.matrix[static_cast<std::size_t>(4 * c + r)]; // column-major
            }
        }
        return m;
    }
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    if (node.translation.size() == 3) {
        t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
    }
    if (node.rotation.size() == 4) {
        const Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1],
                                   node.rotation[2]); // glTF stores x, y, z, w
        t.rotate(q.normalized());
    }
    if (node.scale.size() == 3) {
        t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
    }
    return t.matrix();
}

struct Collector {
    const tinygltf::Model& model;
    AccessorReader reader;
    std::string name;
    std::vector<double> positions;
    std::vector<int> triangles;
    std::map<std::string, std::vector<double>> fields;
    std::map<std::string, int> field_primitives; // how many appended primitives had each field
    int primitives = 0;
    std::int64_t node_visits = 0;

    void add_mesh(int mesh_index, const Eigen::Matrix4d& transform) {
        if (mesh_index < 0 || mesh_index >= static_cast<int>(model.meshes.size())) {
            throw IoError(name + ": glTF node references a missing mesh");
        }
        const bool flip = transform.topLeftCorner<3, 3>().determinant() < 0.0;
        for (const tinygltf::Primitive& primitive :
             model.meshes[static_cast<std::size_t>(mesh_index)].primitives) {
            if (primitive.mode != TINYGLTF_MODE_TRIANGLES && primitive.mode != -1) {
                continue;
            }
            const auto position = primitive.attributes.find("POSITION");
            if (position == primitive.attributes.end()) {
                continue;
            }
            int components = 0;
            const std::vector<double> p = reader.read(position->second, components, "POSITION");
            if (components != 3) {
                throw IoError(name + ": glTF POSITION accessor is not VEC3");
            }
            const std::size_t count = p.size() / 3;
            const std::size_t base = positions.size() / 3;
            if (base + count > static_cast<std::size_t>(io_detail::kMaxVertices)) {
                throw InvalidInput(name + ": the scene instantiates more than " +
                                   std::to_string(io_detail::kMaxVertices) +
                                   " vertices (the reader's limit)");
            }
            for (std::size_t i = 0; i < count; ++i) {
                const Eigen::Vector4d w =
                    transform * Eigen::Vector4d(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1.0);
                positions.insert(positions.end(), {w[0], w[1], w[2]});
            }
            std::vector<double> index_values;
            if (primitive.indices >= 0) {
                if (primitive.indices >= static_cast<int>(model.accessors.size())) {
                    throw IoError(name + ": glTF primitive references a missing index accessor");
                }
                const int type =
                    model.accessors[static_cast<std::size_t>(primitive.indices)].componentType;
                if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                    type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                    type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
                    throw InvalidInput(name + ": glTF index accessor has component type " +
                                       std::to_string(type) +
                                       " (indices must be unsigned byte, short or int)");
                }
                int index_components = 0;
                index_values = reader.read(primitive.indices, index_components, "indices");
                if (index_components != 1) {
                    throw IoError(name + ": glTF index accessor is not SCALAR");
                }
            } else {
                index_values.resize(count);
                for (std::size_t i = 0; i < count; ++i) {
                    index_values[i] = static_cast<double>(i);
                }
            }
            if (triangles.size() / 3 + index_values.size() / 3 >
                static_cast<std::size_t>(io_detail::kMaxTriangles)) {
                throw InvalidInput(name + ": the scene instantiates more than " +
                                   std::to_string(io_detail::kMaxTriangles) +
                                   " triangles (the reader's limit)");
            }
            for (std::size_t t = 0; t + 2 < index_values.size(); t += 3) {
                int corner[3];
                for (int c = 0; c < 3; ++c) {
                    const double v = index_values[t + static_cast<std::size_t>(c)];
                    if (!(v >= 0.0) || v >= static_cast<double>(count)) {
                        throw InvalidInput(name + ": glTF index " + std::to_string(v) +
                                           " out of range (" + std::to_string(count) +
                                           " vertices in the primitive)");
                    }
                    corner[c] = static_cast<int>(base + static_cast<std::size_t>(v));
                }
                if (flip) {
                    std::swap(corner[1], corner[2]);
                }
                triangles.insert(triangles.end(), {corner[0], corner[1], corner[2]});
            }
            // Custom scalar attributes become fields; missing ones are padded and dropped later.
            for (const auto& [attribute, accessor] : primitive.attributes) {
                if (attribute.size() < 2 || attribute[0] != '_') {
                    continue;
                }
                int field_components = 0;
                const std::vector<double> values =
                    reader.read(accessor, field_components, attribute.c_str());
                if (field_components != 1 || values.size() != count) {
                    continue;
                }
                std::string field = attribute.substr(1);
                std::transform(field.begin(), field.end(), field.begin(),
                               [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
                std::vector<double>& column = fields[field];
                column.resize(base, 0.0);
                column.insert(column.end(), values.begin(), values.end());
                ++field_primitives[field];
            }
            ++primitives;
        }
    }

    void add_node(int node_index, const Eigen::Matrix4d& parent, int depth) {
        if (node_index < 0 || node_index >= static_cast<int>(model.nodes.size()) || depth > 64) {
            throw IoError(name + ": glTF node hierarchy is invalid (missing node or cycle)");
        }
        if (++node_visits > io_detail::kMaxGltfNodeVisits) {
            throw InvalidInput(name + ": the glTF scene visits more than " +
                               std::to_string(io_detail::kMaxGltfNodeVisits) +
                               " nodes (shared children multiply; the reader's limit)");
        }
        const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(node_index)];
        const Eigen::Matrix4d world = parent * local_transform(node);
        if (node.mesh >= 0) {
            add_mesh(node.mesh, world);
        }
        for (int child : node.children) {
            add_node(child, world, depth + 1);
        }
    }
};

} // namespace

namespace {

Mesh collect(const tinygltf::Model& model, const std::string& name);

} // namespace

namespace {

std::uint32_t le32(std::string_view b, std::size_t at) {
    return std::uint32_t(std::uint8_t(b[at])) | std::uint32_t(std::uint8_t(b[at + 1])) << 8 |
           std::uint32_t(std::uint8_t(b[at + 2])) << 16 |
           std::uint32_t(std::uint8_t(b[at + 3])) << 24;
}

/// The GLB container checked before tinygltf sees it (its own checks let an unaligned JSON chunk
/// through to an out-of-bounds copy, found by fuzzing): the 12-byte header (magic, version 2, a
/// length within the bytes), a JSON chunk that fits and is 4-byte aligned, and an optional BIN
/// chunk that fits.
void check_glb_container(std::string_view b, const std::string& name) {
    const auto fail = [&](const std::string& what) {
        return IoError(name + ": GLB " + what);
    };
    if (b.size() < 20 || b.substr(0, 4) != "glTF") {
        throw fail("header is missing or too short");
    }
    if (le32(b, 4) != 2) {
        throw fail("version " + std::to_string(le32(b, 4)) + " (only 2 is supported)");
    }
    const std::size_t length = le32(b, 8);
    if (length < 20 || length > b.size()) {
        throw fail("length " + std::to_string(length) + " does not match the file (" +
                   std::to_string(b.size()) + " bytes)");
    }
    const std::size_t json = le32(b, 12);
    if (b.substr(16, 4) != "JSON" || json > length - 20 || json % 4 != 0) {
        throw fail("JSON chunk is missing, too long or not 4-byte aligned");
    }
    const std::size_t bin_at = 20 + json;
    if (bin_at < length) {
        if (length - bin_at < 8) {
            throw fail("chunk header is truncated");
        }
        const std::size_t bin = le32(b, bin_at);
        if (bin > length - bin_at - 8 || b.substr(bin_at + 4, 4) != std::string_view("BIN\0", 4)) {
            throw fail("BIN chunk is too long or of an unknown type");
        }
    }
}

Mesh parse_model(std::string_view bytes, bool binary, const std::string& name,
                 const std::string& base_dir) {
    if (binary) {
        check_glb_container(bytes, name);
    }
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(&ignore_image, nullptr);
    tinygltf::Model model;
    std::string err;
    std::string warn;
    bool ok = false;
    try { // tinygltf lets some JSON exceptions escape
        ok = binary
                 ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                               reinterpret_cast<const unsigned char*>(bytes.data()),
                                               static_cast<unsigned int>(bytes.size()), base_dir)
                 : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                              static_cast<unsigned int>(bytes.size()), base_dir);
    } catch (const std::exception& e) {
        throw IoError(name + ": cannot parse glTF: " + first_line(e.what()));
    }
    if (!ok) {
        throw IoError(name + ": cannot parse glTF" +
                      (err.empty() ? std::string() : ": " + first_line(err)));
    }
    return collect(model, name);
}

} // namespace

Mesh read_gltf(const std::filesystem::path& path, bool binary) {
    const std::string name = io_detail::display_name(path);
    // read_file_bytes gives the clear messages for a missing, empty or unreadable file.
    const io_detail::FileBytes bytes = io_detail::read_file_bytes(path);
    // External buffers are found relative to the file's folder.
    return parse_model(bytes.view(), binary, name, path.parent_path().string());
}

Mesh parse_gltf(std::string_view bytes, bool binary, std::string_view display) {
    return parse_model(bytes, binary, std::string(display), "");
}

namespace {

Mesh collect(const tinygltf::Model& model, const std::string& name) {
    Collector collector{model, AccessorReader(model, name), name, {}, {}, {}, {}, 0, 0};
    const Eigen::Matrix4d identity = Eigen::Matrix4d::Identity();
    if (!model.scenes.empty()) {
        const int scene =
            model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size())
                ? model.defaultScene
                : 0;
        for (int node : model.scenes[static_cast<std::size_t>(scene)].nodes) {
            collector.add_node(node, identity, 0);
        }
    } else {
        for (std::size_t m = 0; m < model.meshes.size(); ++m) {
            collector.add_mesh(static_cast<int>(m), identity);
        }
    }

    Mesh mesh;
    const auto nv = static_cast<Eigen::Index>(collector.positions.size() / 3);
    mesh.V = Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>>(
        collector.positions.data(), nv, 3);
    mesh.F = Eigen::Map<const Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>>(
        collector.triangles.data(), static_cast<Eigen::Index>(collector.triangles.size() / 3), 3);
    for (auto& [field, values] : collector.fields) {
        if (collector.field_primitives[field] == collector.primitives &&
            static_cast<Eigen::Index>(values.size()) == nv) {
            mesh.vertex_fields[field] = Eigen::Map<const Eigen::VectorXd>(values.data(), nv);
        }
    }
    validate_mesh(mesh, name);
    return mesh;
}

} // namespace

} // namespace ramus::geometry
