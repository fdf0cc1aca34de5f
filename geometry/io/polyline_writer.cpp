#include "geometry/io/polyline_writer.h"

#include "geometry/error.h"
#include "geometry/io/detail/file_bytes.h"
#include "geometry/io/detail/writer_support.h"

#include <cmath>

namespace ramus::geometry {

using namespace io_detail;

void write_polylines_vtk(const std::filesystem::path& path,
                         const std::vector<RadiusPolyline>& lines, const std::string& id_name) {
    const std::string name = display_name(path);
    std::size_t points = 0;
    for (const RadiusPolyline& line : lines) {
        if (line.points.size() < 2 || line.radius.size() != line.points.size()) {
            throw InvalidInput(name + ": a polyline needs 2 or more points and one radius each");
        }
        for (std::size_t i = 0; i < line.points.size(); ++i) {
            if (!line.points[i].allFinite() || !std::isfinite(line.radius[i])) {
                throw InvalidInput(name + ": polyline " + std::to_string(line.id) +
                                   " has a non-finite point or radius");
            }
        }
        points += line.points.size();
    }
    std::string out = "# vtk DataFile Version 3.0\nramus centre lines\nASCII\nDATASET POLYDATA\n";
    out += "POINTS " + std::to_string(points) + " float\n";
    for (const RadiusPolyline& line : lines) {
        for (const Eigen::Vector3d& p : line.points) {
            for (int k = 0; k < 3; ++k) {
                append_number(out, static_cast<float>(p[k]));
                out += k < 2 ? ' ' : '\n';
            }
        }
    }
    out += "LINES " + std::to_string(lines.size()) + " " + std::to_string(points + lines.size()) +
           "\n";
    std::size_t next = 0;
    for (const RadiusPolyline& line : lines) {
        append_number(out, line.points.size());
        for (std::size_t i = 0; i < line.points.size(); ++i) {
            out += ' ';
            append_number(out, next++);
        }
        out += '\n';
    }
    out +=
        "POINT_DATA " + std::to_string(points) + "\nSCALARS radius float 1\nLOOKUP_TABLE default\n";
    for (const RadiusPolyline& line : lines) {
        for (const double r : line.radius) {
            append_number(out, static_cast<float>(r));
            out += '\n';
        }
    }
    out += "CELL_DATA " + std::to_string(lines.size()) + "\nSCALARS " + id_name +
           " int 1\nLOOKUP_TABLE default\n";
    for (const RadiusPolyline& line : lines) {
        append_number(out, line.id);
        out += '\n';
    }
    write_file_bytes(path, out);
}

} // namespace ramus::geometry
