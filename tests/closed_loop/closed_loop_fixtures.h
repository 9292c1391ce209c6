#pragma once
// Helpers of the closed-loop tests: a repository scenario by name, a run in SUMO with its
// metrics, and a SumoWorld to watch a run through.

#include <string>

#include "closed_loop.h"
#include "metrics.h"
#include "scenario_yaml.h"
#include "sumo_run.h"
#include "sumo_world.h"

namespace clearance::sim::testing {

struct Run {
  ClosedLoopResult result;
  RunMetrics metrics;
};

/// scenarios/<name>.yaml of this repository.
inline Scenario LoadNamed(const std::string& name) {
  return LoadScenarioFile(CLEARANCE_SOURCE_DIR "/scenarios/" + name + ".yaml");
}

/// `s` run in SUMO as configured, and its metrics.
inline Run RunConfigured(const Scenario& s) {
  Run r;
  r.result = RunInSumo(s);
  r.metrics = ComputeMetrics(r.result.record);
  return r;
}

/// A SumoWorld passed through unchanged: tests derive from it to record what they check
/// (override a method and call the base).
class ObservedSumoWorld : public World {
 public:
  ObservedSumoWorld(const Scenario& s, const EgoFootprint& ego) : world_(s, s.seed, ego) {}
  const Scenario& scenario() const { return world_.scenario(); }
  const RoadModel& road() const override { return world_.road(); }
  double time() const override { return world_.time(); }
  const State& ego_start() const override { return world_.ego_start(); }
  double ego_start_speed() const override { return world_.ego_start_speed(); }
  void CommandEgo(const State& next, double speed) override { world_.CommandEgo(next, speed); }
  void HintEgoLane(const std::string& lane) override { world_.HintEgoLane(lane); }
  void Step() override { world_.Step(); }
  std::vector<ObservedObject> Perceive(const State& ego) const override { return world_.Perceive(ego); }
  std::vector<std::string> EgoCollisions() const override { return world_.EgoCollisions(); }
  bool EgoOnNetwork() const override { return world_.EgoOnNetwork(); }
  char LinkSignal(const std::string& internal_lane) const override { return world_.LinkSignal(internal_lane); }

 protected:
  SumoWorld world_;
};

}  // namespace clearance::sim::testing
