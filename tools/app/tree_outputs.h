#pragma once
// The vessel tree's outputs of `ramus param --tree FILE.json --centerlines FILE.vtk`
// (../shared/DESIGN.md): the tree JSON (nodes, branches with length, radii, tortuosity) and the
// centre lines as polylines for geometry::write_polylines_vtk (one per branch, radius per point,
// cell id = branch id).
#include "geometry/features/vessel_tree.h"
#include "geometry/io/polyline_writer.h"

#include <nlohmann/json.hpp>
#include <vector>

namespace ramus::app {

nlohmann::json vessel_tree_json(const geometry::VesselTree& tree);
std::vector<geometry::RadiusPolyline> centerline_polylines(const geometry::VesselTree& tree);

} // namespace ramus::app
