#include "sumo_ego.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <libsumo/libsumo.h>

#include "files.h"
#include "lane_chain.h"
#include "sumo_angles.h"

namespace clearance::sim {

namespace {
constexpr const char* kEgoBaseType = "ego_base";
constexpr double kOnLaneMargin = 0.05;  ///< inside SUMO's limit of a vehicle on its lane [m]
}  // namespace

void WriteEgoType(const std::string& path) {
  WriteFileAtomic(path, fmt::format("<additional>\n  <vType id=\"{}\" vClass=\"passenger\" timeToTeleport=\"-1\"/>\n"
                                    "</additional>\n",
                                    kEgoBaseType));
}

std::vector<std::string> SumoEgo::Window() const {
  const auto at = [&](std::size_t i) { return planned_.begin() + static_cast<std::ptrdiff_t>(i); };
  return {at(index_ > 0 ? index_ - 1 : 0), at(std::min(planned_.size(), index_ + 2))};
}

void SumoEgo::Follow() {
  off_ = libsumo::Vehicle::getLaneID(kEgoId).empty();  // off the network (the road id stays the last edge's)
  if (off_) return;
  const std::string road = libsumo::Vehicle::getRoadID(kEgoId);
  // Mapped onto any lane (keepRoute 2), SUMO replaces the route by the connection of the lane it
  // took, also inside a junction or while the ego stays on a route edge (another turn, the
  // turnaround): route-bound matching along that route would leave the ego off the network.
  if (libsumo::Vehicle::getRoute(kEgoId) != Window()) replaced_ = true;
  if (road[0] == ':') return;  // the window is given again on the next normal edge
  if (index_ + 1 < planned_.size() && road == planned_[index_ + 1]) {
    ++index_;
  } else if (road == planned_[index_] || (index_ > 0 && road == planned_[index_ - 1])) {
    if (!replaced_) return;
  } else {
    return;  // on an edge off the route (the oncoming lane): SUMO's route is that edge now
  }
  replaced_ = false;
  // A route of its own, not setRoute: setRoute keeps every edge passed in front of the new ones.
  const std::string id = fmt::format("ego_route_{}", ++routes_);
  libsumo::Route::add(id, Window());
  libsumo::Vehicle::setRouteID(kEgoId, id);
}

EgoStart AddEgo(const ScenarioPlacement& placement, const EgoFootprint& footprint, const SumoEgo& sumo_ego) {
  const EgoConfig& e = placement.scenario().ego;
  const SumoNetwork& net = placement.network();
  placement.CheckRoute(e.route, "ego.route", "passenger");
  // The planner's start lane (lane_chain.h): the kerb-most car lane; lane changes come later.
  const std::string lane_id = StartLane(net.road, e.route).id;
  const LaneGeometry& lane = net.road.lanes.at(lane_id);
  const double len = net.lane_length.at(lane_id);
  if (e.start_pos + footprint.front() > len) {
    placement.Fail("ego.start_pos",
                   fmt::format("{} m plus the ego's front ({} m) is beyond the end of lane '{}' ({} m)", e.start_pos,
                               footprint.front(), lane_id, len));
  }
  const PolylinePoint p = placement.Spot(LanePosition{lane_id, e.start_pos, e.start_offset}, lane);
  EgoStart start;
  start.state << p.point.x(), p.point.y(), p.heading, 0.0, 0.0;
  start.speed = e.start_speed;

  libsumo::VehicleType::copy(kEgoBaseType, "ego_type");
  libsumo::VehicleType::setLength("ego_type", footprint.length);
  libsumo::VehicleType::setWidth("ego_type", footprint.width);
  libsumo::VehicleType::setVehicleClass("ego_type", "passenger");
  libsumo::VehicleType::setMaxSpeed("ego_type", 50.0);
  try {
    libsumo::Route::add("ego_route", sumo_ego.Window());
    libsumo::Vehicle::add(kEgoId, "ego_route", "ego_type", "now", std::to_string(lane.index),
                          fmt::format("{}", e.start_pos + footprint.front()), fmt::format("{}", e.start_speed));
    libsumo::Vehicle::setSpeedMode(kEgoId, 0);
    libsumo::Vehicle::setLaneChangeMode(kEgoId, 0);
  } catch (const libsumo::TraCIException& ex) {
    placement.Fail("ego", fmt::format("SUMO refused the ego: {}", ex.what()));
  }
  return start;
}

bool EgoInserted() {
  const std::vector<std::string> ids = libsumo::Vehicle::getIDList();
  return std::find(ids.begin(), ids.end(), kEgoId) != ids.end();
}

void CheckEgoInserted(const ScenarioPlacement& placement, const std::string& sumo_said, double waited) {
  if (EgoInserted()) return;
  const EgoConfig& e = placement.scenario().ego;
  placement.Fail("ego.start_pos",
                 fmt::format("SUMO could not insert the ego at start_pos {} m of edge '{}' with ego.start_speed {} m/s "
                             "(too fast to stop before a junction ahead, or no room there){}{}{}",
                             e.start_pos, e.route.front(), e.start_speed,
                             waited > 0.0 ? fmt::format(", retrying for {:.1f} s", waited) : "",
                             sumo_said.empty() ? "" : "; SUMO: ", sumo_said));
}

void SumoEgo::Move(const State& pose, double speed, const EgoFootprint& footprint, double match_range,
                   const LaneGeometry* lane) const {
  Point front = pose.head<2>() + footprint.front() * Point(std::cos(pose(kTheta)), std::sin(pose(kTheta)));
  int keep_route = 2;  // any lane
  if (lane) {
    const ClosestPoint c = ClosestOnPolyline(lane->shape, front);
    const double limit = 0.5 * (lane->width + footprint.width) - kOnLaneMargin;
    if (off_ && c.distance > limit) front = c.point + (front - c.point) * (limit / c.distance);
    if (!replaced_ && (off_ || c.distance <= 0.5 * lane->width)) keep_route = 3;  // only the route
  }
  libsumo::Vehicle::moveToXY(kEgoId, lane ? lane->edge : "", lane ? lane->index : -1, front.x(), front.y(),
                             SumoAngleFromHeading(pose(kTheta)), keep_route, match_range);
  libsumo::Vehicle::setSpeed(kEgoId, speed);
}

}  // namespace clearance::sim
