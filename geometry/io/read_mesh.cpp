#include "geometry/io/read_mesh.h"

#include "geometry/error.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/gltf_reader.h"
#include "geometry/io/obj_reader.h"
#include "geometry/io/off_reader.h"
#include "geometry/io/ply_reader.h"
#include "geometry/io/stl_reader.h"
#include "geometry/io/vtk_reader.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

namespace ramus::geometry {

namespace {

std::string lower_extension(const std::filesystem::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

MeshFormat sniff(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    char head[512] = {};
    in.read(head, sizeof head);
    const std::string_view s(head, static_cast<std::size_t>(in.gcount()));
    if (s.size() >= 4 && s.substr(0, 3) == "ply" && (s[3] == '\n' || s[3] == '\r')) {
        return MeshFormat::ply;
    }
    if (s.size() >= 4 && s.substr(0, 4) == "glTF") {
        return MeshFormat::glb;
    }
    if (s.find("# vtk DataFile") == 0) {
        return MeshFormat::vtk;
    }
    std::size_t i = 0;
    while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i]))) {
        ++i;
    }
    const std::string_view t = s.substr(i);
    if (t.substr(0, 1) == "{") {
        return MeshFormat::gltf;
    }
    if (t.find("OFF") != std::string_view::npos && t.find("OFF") < 6) {
        return MeshFormat::off;
    }
    if (t.substr(0, 5) == "solid" || s.size() >= 84) {
        // Text that starts with "solid", or binary data: STL decides by size consistency.
        if (t.substr(0, 5) == "solid" || s.find('\0') != std::string_view::npos) {
            return MeshFormat::stl;
        }
    }
    if (t.substr(0, 2) == "v " || t.substr(0, 1) == "#" || t.substr(0, 2) == "o " ||
        t.substr(0, 2) == "g " || t.substr(0, 7) == "mtllib ") {
        return MeshFormat::obj;
    }
    return MeshFormat::unknown;
}

} // namespace

MeshFormat detect_mesh_format(const std::filesystem::path& path) {
    const std::string ext = lower_extension(path);
    if (ext == ".obj")
        return MeshFormat::obj;
    if (ext == ".ply")
        return MeshFormat::ply;
    if (ext == ".stl")
        return MeshFormat::stl;
    if (ext == ".off")
        return MeshFormat::off;
    if (ext == ".gltf")
        return MeshFormat::gltf;
    if (ext == ".glb")
        return MeshFormat::glb;
    if (ext == ".vtk")
        return MeshFormat::vtk;
    return sniff(path);
}

Mesh read_mesh(const std::filesystem::path& path) {
    const std::string name = io_detail::display_name(path);
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) {
        throw IoError(name + ": no such file");
    }
    switch (detect_mesh_format(path)) {
    case MeshFormat::obj:
        return read_obj(path);
    case MeshFormat::ply:
        return read_ply(path);
    case MeshFormat::stl:
        return read_stl(path);
    case MeshFormat::off:
        return read_off(path);
    case MeshFormat::gltf:
        return read_gltf(path, false);
    case MeshFormat::glb:
        return read_gltf(path, true);
    case MeshFormat::vtk:
        return read_vtk(path);
    default:
        break;
    }
    throw IoError(name + ": unsupported or unrecognised mesh format (expected .obj .ply .stl " +
                  ".off .gltf .glb .vtk)");
}

} // namespace ramus::geometry
