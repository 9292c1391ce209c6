#pragma once
// The World of the closed loop (sim/loop/world.h) in SUMO, and the only target that links
// libsumo. SumoWorld starts SUMO in-process with a scenario's map and seed (0.05 s steps),
// inserts the scenario's agents and the ego, moves the ego every step with moveToXY so that the
// other agents see it and react to it, perceives every vehicle and person, and reports
// collisions with the ego. The parts: sumo_session (start, options, temporary files),
// sumo_network (road model), scenario_placement (route and spot checks), parked_cars,
// sumo_agents, sumo_ego, sumo_perception, sumo_gui (with settings.gui: SUMO's GUI in-process,
// drawing only).
//
// libsumo is global: only one SumoWorld may exist at a time in a process.

#include <memory>
#include <string>
#include <vector>

#include "object_geometry.h"
#include "scenario.h"
#include "sumo_session.h"
#include "world.h"

namespace clearance::sim {

class SumoWorld final : public World {
 public:
  /// Starts SUMO with `scenario` (its map, agents and ego) and `seed`. InputError naming the
  /// scenario file and field for a route or lane that is not in the map, a route that is not
  /// connected, an ego that SUMO cannot insert or that starts off the network, or SUMO
  /// refusing its configuration.
  SumoWorld(const Scenario& scenario, unsigned seed, const EgoFootprint& ego, const SumoWorldSettings& settings = {});
  ~SumoWorld() override;  ///< closes SUMO and removes the generated files
  SumoWorld(const SumoWorld&) = delete;
  SumoWorld& operator=(const SumoWorld&) = delete;

  /// The scenario as run: `ego.route` is the generated route when `ego.random_route` asks for
  /// one (sim/planner/random_route.h), else the file's.
  const Scenario& scenario() const;
  const RoadModel& road() const override;
  double time() const override;
  const State& ego_start() const override;
  double ego_start_speed() const override;
  void CommandEgo(const State& next, double speed) override;
  void HintEgoLane(const std::string& lane) override;
  void Step() override;
  /// Collisions: reported by SUMO, or agents whose footprint intersects the ego's footprint at
  /// the commanded pose.
  std::vector<std::string> EgoCollisions() const override;
  std::vector<ObservedObject> Perceive(const State& ego) const override;
  bool EgoOnNetwork() const override;
  /// From SUMO's controlled links (by their via lane) and their red-yellow-green state now.
  char LinkSignal(const std::string& internal_lane) const override;
  /// Every vehicle and person but the ego, at any distance (the perception without its range).
  std::vector<ObservedObject> AllAgents() const override;
  /// With settings.gui.enabled: draws the tube, reference and predicted path in sumo-gui.
  void ShowPlan(const std::vector<Stage>& stages, const std::vector<State>& predicted) override;

  /// SUMO lane the ego is on, "" when it is off the network.
  std::string EgoLane() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clearance::sim
