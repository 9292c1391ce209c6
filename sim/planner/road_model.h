#pragma once
// The road network as the planner sees it: lane centrelines, widths, permissions and
// connections, plus the traffic side. Plain data, filled from SUMO by the world adapter
// (sim/world) and buildable by hand in tests; nothing here includes libsumo.

#include <map>
#include <string>
#include <vector>

#include "polyline.h"

namespace clearance::sim {

struct LaneGeometry {
  std::string id;        ///< SUMO lane id, e.g. "AB_2" or ":J1_0_0" (internal)
  std::string edge;      ///< SUMO edge id
  int index = 0;         ///< 0 is the kerb-side lane (left in LHT, right in RHT)
  Polyline shape;        ///< centreline, world frame [m], in driving direction
  double width = 3.2;    ///< [m]
  double speed_limit = 13.89;  ///< [m/s]
  bool internal = false;       ///< junction-internal lane
  bool sidewalk = false;       ///< pedestrians only
  bool crossing = false;       ///< a pedestrian crossing over the carriageway (internal, pedestrians only)
  bool bike_lane = false;      ///< bicycles only
  bool allows_cars = true;     ///< passenger vehicles allowed
  std::vector<std::string> successors;  ///< lanes reachable next (internal lanes included)
  std::vector<std::string> via;         ///< parallel to successors: internal lane used, "" if none
};

struct RoadModel {
  bool lefthand = true;  ///< the net's `lefthand` flag: kerb on the left of travel
  std::map<std::string, LaneGeometry> lanes;            ///< by lane id
  std::map<std::string, std::vector<std::string>> edge_lanes;  ///< edge id → lane ids by index
  std::map<std::string, Polyline> junctions;            ///< junction id → polygon

  /// +1 when the kerb is on the LEFT of travel (LHT), −1 when on the right. Multiply a lateral
  /// offset "toward the kerb" by this to get a signed e (positive left).
  double kerb_sign() const { return lefthand ? 1.0 : -1.0; }
};

}  // namespace clearance::sim
