#pragma once
// A closed-loop scenario (docs/scenario_format.md, format version 1): the map, the agents, the
// ego, the controller and planner settings, duration and seed. One struct of sub-configs with
// in-class defaults, loaded strictly from YAML (unknown keys are errors) and written back fully
// resolved, so that a result can be reproduced after defaults change.

#include <string>
#include <vector>

#include "mpc_problem.h"
#include "object_selector.h"
#include "planner.h"
#include "solvers/solver.h"

namespace clearance::sim {

/// A spot on the network: `pos` metres along lane `lane` (from its start), `offset` metres
/// perpendicular to the lane centre, positive to the LEFT of the lane's direction.
struct LanePosition {
  std::string lane;
  double pos = 0.0;
  double offset = 0.0;
  void Validate(const std::string& where) const;
};

enum class AgentKind {
  kStandingPedestrian,  ///< stands still at `at` for the whole run
  kWalkingPedestrian,   ///< walks `route` (sidewalks, walking areas, crossings) from `depart_pos`
  kCyclist,             ///< rides `route` (bike lanes where there are some)
  kCar,                 ///< drives `route`; an oncoming car is a car on the opposite edges
  kParkedCar,           ///< parked at `at` for the whole run, may protrude into a lane
};

/// "standing_pedestrian", "walking_pedestrian", "cyclist", "car", "parked_car".
const char* ToString(AgentKind kind);

/// One agent of the scenario. Which fields apply depends on `kind` (see the format doc);
/// the loader refuses keys that do not apply.
struct AgentConfig {
  std::string id;
  AgentKind kind = AgentKind::kCar;
  LanePosition at;                  ///< standing pedestrians, parked cars
  double heading_offset_deg = 0.0;  ///< parked cars: yaw relative to the lane direction [deg]
  std::vector<std::string> route;   ///< moving agents: SUMO edge ids
  double depart = 0.0;              ///< moving agents: insertion time [s]
  double depart_pos = 0.0;          ///< moving agents: position on the first edge [m]
  double arrival_pos = -1.0;        ///< walking pedestrians: position on the last edge, < 0: its end [m]
  double speed = 0.0;               ///< moving agents: desired (max) speed [m/s]; 0 = class default
  double length = 0.0;              ///< [m]; 0 = class default
  double width = 0.0;               ///< [m]; 0 = class default
  void Validate(const std::string& where) const;
};

struct EgoConfig {
  std::vector<std::string> route;  ///< SUMO edge ids, the first holds the start
  double start_pos = 10.0;         ///< rear axle, metres along the first edge's car lane
  double start_offset = 0.0;       ///< lateral offset from that lane's centre, + left [m]
  double start_speed = 8.0;        ///< [m/s]
  double target_speed = 8.0;       ///< [m/s]
  void Validate(const std::string& where) const;
};

struct ControllerConfig {
  /// MakeSolver() name, by default the program's default backend (SolverNames().front());
  /// `clearance run --solver` overrides.
  std::string solver = SolverNames().front();
  int max_iterations = 200;      ///< backend iteration budget per solve
  Weights weights;
  VehicleLimits vehicle;
  BiasingSettings biasing;       ///< biasing.enabled; `clearance run --biasing` overrides
  SafetySettings safety;
  void Validate(const std::string& where) const;
};

struct Scenario {
  int version = 1;
  std::string name;           ///< defaults to the file's stem
  std::string description;
  std::string map;            ///< SUMO .net.xml; relative paths are resolved against the file
  double duration = 30.0;     ///< simulated time [s]
  unsigned seed = 1;
  EgoConfig ego;
  PlannerSettings planner;    ///< planner.target_speed is taken from ego.target_speed
  ControllerConfig controller;
  std::vector<AgentConfig> agents;
  std::string source;         ///< file it was loaded from ("" if built in code); not written

  /// Throws InputError naming `source` and the field.
  void Validate() const;
};

/// Reads, checks and validates a scenario file. InputError naming the file and the key path
/// for a missing file, bad YAML, unknown keys, wrong types and invalid values.
Scenario LoadScenarioFile(const std::string& path);

/// Parses scenario YAML text; `source` names it in messages and resolves a relative map path.
Scenario ParseScenario(const std::string& yaml_text, const std::string& source);

/// The fully resolved scenario (every key, defaults included) as YAML that LoadScenarioFile
/// reads back to the same Scenario.
std::string ScenarioToYaml(const Scenario& scenario);

}  // namespace clearance::sim
