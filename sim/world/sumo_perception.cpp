#include "sumo_perception.h"

#include <algorithm>
#include <cmath>

#include <libsumo/libsumo.h>

#include "sumo_angles.h"
#include "sumo_ego.h"

namespace clearance::sim {

SumoPerception::SumoPerception(std::set<std::string> static_ids,
                               std::map<std::string, std::pair<double, double>> person_size)
    : static_ids_(std::move(static_ids)), person_size_(std::move(person_size)) {}

std::vector<ObservedObject> SumoPerception::Perceive() const {
  std::vector<ObservedObject> out;
  for (const std::string& id : libsumo::Vehicle::getIDList()) {
    if (id == kEgoId) continue;
    ObservedObject o;
    o.id = id;
    const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition(id);
    const double heading = HeadingFromSumoAngle(libsumo::Vehicle::getAngle(id));
    const Point dir(std::cos(heading), std::sin(heading));
    o.box.length = libsumo::Vehicle::getLength(id);
    const Point centre = Point(front.x, front.y) - 0.5 * o.box.length * dir;
    o.box.width = libsumo::Vehicle::getWidth(id);
    o.box.heading = heading;
    o.box.x = centre.x();
    o.box.y = centre.y();
    const bool parked = (libsumo::Vehicle::getStopState(id) & 2) != 0 || static_ids_.count(id) > 0;
    o.is_static = parked;
    o.object_class = parked ? ObjectClass::kStatic
                     : libsumo::Vehicle::getVehicleClass(id) == "bicycle" ? ObjectClass::kCyclist
                                                                         : ObjectClass::kCar;
    o.velocity = parked ? Point::Zero() : Point(libsumo::Vehicle::getSpeed(id) * dir);
    o.lane = libsumo::Vehicle::getLaneID(id);
    out.push_back(std::move(o));
  }
  for (const std::string& id : libsumo::Person::getIDList()) {
    ObservedObject o;
    o.id = id;
    o.object_class = ObjectClass::kPedestrian;
    const libsumo::TraCIPosition p = libsumo::Person::getPosition(id);
    const double heading = HeadingFromSumoAngle(libsumo::Person::getAngle(id));
    auto size = person_size_.find(id);
    if (size == person_size_.end()) {
      size = person_size_.emplace(id, std::make_pair(libsumo::Person::getLength(id), libsumo::Person::getWidth(id))).first;
    }
    o.box = {p.x, p.y, heading, size->second.first, size->second.second};
    o.is_static = static_ids_.count(id) > 0;
    o.velocity = o.is_static ? Point::Zero()
                             : Point(libsumo::Person::getSpeed(id) * Point(std::cos(heading), std::sin(heading)));
    o.lane = libsumo::Person::getLaneID(id);
    out.push_back(std::move(o));
  }
  std::sort(out.begin(), out.end(), [](const ObservedObject& a, const ObservedObject& b) { return a.id < b.id; });
  return out;
}

}  // namespace clearance::sim
