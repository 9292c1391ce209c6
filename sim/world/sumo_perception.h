#pragma once
// Perception of the running SUMO: every vehicle and person but the ego, as measured now
// (ObservedObject: class, oriented footprint, velocity, static flag, lane), sorted by id.
// Vehicles: SUMO's position is the front-bumper centre, converted to the footprint's centre;
// parked vehicles (stop state bit 2, or parked by the scenario) are static, bicycles cyclists.
// Persons: SUMO's position is taken as the footprint's centre (persons are under 0.5 m long);
// their sizes are read once (SUMO 1.15 reports them under the vType id).

#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "observed_object.h"

namespace clearance::sim {

class SumoPerception {
 public:
  /// `static_ids`: agents the scenario placed for good; `person_size`: known person sizes.
  SumoPerception(std::set<std::string> static_ids, std::map<std::string, std::pair<double, double>> person_size);

  /// Every agent now.
  std::vector<ObservedObject> Perceive() const;

 private:
  std::set<std::string> static_ids_;
  mutable std::map<std::string, std::pair<double, double>> person_size_;
};

}  // namespace clearance::sim
