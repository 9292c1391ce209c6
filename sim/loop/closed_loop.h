#pragma once
// The closed loop of one scenario run against a World (world.h; SUMO in `clearance run`).
// Every control step (Ts = 0.05 s):
//
//   sensing (the ego's measured state, the agents as seen: sim/sensing) → planner (prediction,
//   reference, speed, tube, object selection) → delay compensation (controller.delay_compensation)
//   → MPC (biasing on or off) → plant: the scenario's car (sim/plant; by default the MPC's own
//   kinematic model integrated over Ts at the planner's speed command) → its true pose for
//   t + Ts into the world → world step → the world's true perception
//
// and one StepRecord is appended to the RunRecord: the true state and the agents' true
// footprints (what the metrics use) beside the measured state the controller was given. Optionally every step's problem is written
// as a problem file (problem_json.h) so that solvers can be compared on real sequences.

#include <string>

#include "object_geometry.h"
#include "run_record.h"
#include "scenario.h"
#include "world.h"

namespace clearance::sim {

/// How long the ego may be off the world's lanes before the run ends with "the ego left the
/// network" [s]. SUMO's moveToXY finds no lane for a step or two at some junction boundaries
/// while the ego is on the road; meanwhile SUMO's agents do not see it.
constexpr double kOffNetworkGrace = 1.0;

struct ClosedLoopOptions {
  std::string record_problems_dir;  ///< "" = none; else step_000000.json, ... are written here
  double step_length = 0.05;        ///< control period Ts = the world's step [s]
  EgoFootprint ego;                 ///< Renault Zoe by default
};

/// Wall time spent per part of the loop [s]. Not deterministic: for benchmarks and timing.json.
struct ClosedLoopTiming {
  double world = 0.0;                ///< the world: stepping and collision checks (start-up excluded)
  double perception_planning = 0.0;  ///< perception, prediction, planner, object selection
  double solving = 0.0;              ///< the receding-horizon controller (MPC solve)
  double plant = 0.0;                ///< integrating the car (sim/plant) over each period
  double setup = 0.0;                ///< planner construction (the caller adds the world's start-up)
  double simulated = 0.0;            ///< simulated time [s]
  int steps = 0;
};

struct ClosedLoopResult {
  RunRecord record;
  std::string solver;       ///< backend name, e.g. "nlopt-slsqp"
  int solver_failures = 0;  ///< steps where the controller fell back to its previous plan
  std::string end_reason;   ///< "duration" or "route_end"
  ClosedLoopTiming timing;
  std::vector<std::string> route;  ///< the ego's route as driven (the scenario's ego.route)
};

/// Runs `scenario` as configured (its biasing flag and solver) in `world`, which was started
/// from the same scenario. InputError for bad scenario content; std::runtime_error when the
/// ego leaves the network (is off it for longer than kOffNetworkGrace).
ClosedLoopResult RunClosedLoop(const Scenario& scenario, World& world, const ClosedLoopOptions& options = {});

}  // namespace clearance::sim
