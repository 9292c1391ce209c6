#pragma once
// An agent of the simulation as perception and prediction hand it to the planner and the
// object selector: class, footprint now, velocity and predicted footprints over the horizon.

#include <string>
#include <vector>

#include "object_geometry.h"
#include "road_model.h"

namespace clearance::sim {

struct TrackedObject {
  std::string id;
  ObjectClass object_class = ObjectClass::kCar;
  OrientedBox box;            ///< now, world frame; centre of the footprint
  Point velocity = Point::Zero();  ///< [m/s]
  bool is_static = false;     ///< parked or standing still for good (parked cars, standing people)
  std::string lane;           ///< SUMO lane id, "" when off the network (parked)
  std::vector<OrientedBox> prediction;  ///< N+1 footprints at t + k·Ts (k = 0 is `box`)
};

}  // namespace clearance::sim
