#pragma once
// Polylines with a radius per point and an id per line as legacy VTK POLYDATA (ASCII): POINTS,
// LINES (one cell per polyline), POINT_DATA SCALARS radius float, CELL_DATA SCALARS <id name>
// int — the centre lines of `ramus param --centerlines` (../shared/DESIGN.md), read by ParaView,
// VTK's vtkPolyDataReader and VMTK.
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace ramus::geometry {

struct RadiusPolyline {
    std::vector<Eigen::Vector3d> points; ///< at least 2
    std::vector<double> radius;          ///< one per point
    int id = 0;                          ///< the cell's id value
};

/// Throws InvalidInput for a line with fewer than 2 points, a radius count that differs from the
/// point count or a non-finite value; IoError when the file cannot be written.
void write_polylines_vtk(const std::filesystem::path& path,
                         const std::vector<RadiusPolyline>& lines,
                         const std::string& id_name = "branch");

} // namespace ramus::geometry
