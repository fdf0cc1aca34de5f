#pragma once
// The vessel tree JSON of `ramus param --tree FILE.json` (../shared/DESIGN.md): nodes, branches
// with length, radii, tortuosity (the centre lines: geometry::centerline_polylines).
#include "geometry/features/vessel_tree.h"

#include <nlohmann/json.hpp>
#include <vector>

namespace ramus::app {

nlohmann::json vessel_tree_json(const geometry::VesselTree& tree);

} // namespace ramus::app
