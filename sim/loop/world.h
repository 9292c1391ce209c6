#pragma once
// What the closed loop needs from the simulated world, and all it may know of it: the road, the
// ego's start, commanding the ego's next pose, stepping, perceiving the other agents and the
// traffic lights, collisions and whether the ego is still on the network. SumoWorld (sim/world) implements it
// with SUMO; tests implement it with scripted agents, without SUMO. Two optional parts: every
// agent as it truly is (recorded for trajectories.csv and replays) and a view of the plan (drawn
// by sumo-gui); neither may change what the world simulates.

#include <string>
#include <vector>

#include "mpc_problem.h"
#include "observed_object.h"
#include "road_model.h"
#include "vehicle_model.h"

namespace clearance::sim {

class World {
 public:
  virtual ~World() = default;

  virtual const RoadModel& road() const = 0;
  /// Simulated time since the ego appeared [s]; 0 at the start.
  virtual double time() const = 0;
  /// The ego's rear-axle state at time 0 (κ = κ_des = 0) and its speed [m/s].
  virtual const State& ego_start() const = 0;
  virtual double ego_start_speed() const = 0;

  /// The ego's rear-axle pose and speed for the next step (t + Ts), applied by Step().
  virtual void CommandEgo(const State& next, double speed) = 0;
  /// The route lane the planner has the ego on (changes with the route and with lane changes): a
  /// hint for the world's matching of the commanded pose to a lane. Worlds without lanes ignore it.
  virtual void HintEgoLane(const std::string& lane) { (void)lane; }
  /// Advances the world by one control period.
  virtual void Step() = 0;

  /// Every other agent near `ego` (rear-axle state) as measured now, sorted by id.
  virtual std::vector<ObservedObject> Perceive(const State& ego) const = 0;
  /// Agents in collision with the ego after the last step, sorted and unique.
  virtual std::vector<std::string> EgoCollisions() const = 0;
  /// False once the ego has left the drivable network (or the simulation).
  virtual bool EgoOnNetwork() const = 0;
  /// The traffic-light signal for entering a junction by `internal_lane` (traffic_light.h's
  /// SignalQuery), '\0' where no light controls it: always, by default.
  virtual char LinkSignal(const std::string& internal_lane) const {
    (void)internal_lane;
    return '\0';
  }

  /// Every agent in the world now, at any distance and as it truly is (not as perceived),
  /// sorted by id: what trajectories.csv records. None by default.
  virtual std::vector<ObservedObject> AllAgents() const { return {}; }
  /// This step's plan, before the ego is commanded: the MPC's stages (reference and tube) and
  /// its predicted states (empty when the controller fell back). For a world that shows it
  /// (sumo-gui); it must not change the simulation. Nothing by default.
  virtual void ShowPlan(const std::vector<Stage>& stages, const std::vector<State>& predicted) {
    (void)stages;
    (void)predicted;
  }
};

}  // namespace clearance::sim
