#pragma once
// The ego in SUMO: inserted on the first edge of its route at the scenario's start position,
// offset and speed, under external control (speed mode and lane-change mode 0), then placed
// every step with moveToXY at the pose the closed loop commands, so that the other agents see
// it and react to it. SUMO's position is the front-bumper centre, ours the rear-axle centre.

#include <string>

#include "object_geometry.h"
#include "scenario_placement.h"
#include "vehicle_model.h"

namespace clearance::sim {

inline constexpr const char* kEgoId = "ego";

/// An additional file for SUMO defining the ego's base vehicle type: a passenger car that SUMO
/// never teleports, whatever `--time-to-teleport` says for the traffic (vType attribute
/// timeToTeleport, SUMO ≥ 1.15): the ego standing at a long red light is the controller's
/// decision, not a jam. Load it before AddEgo.
void WriteEgoType(const std::string& path);

struct EgoStart {
  State state = State::Zero();  ///< rear axle, κ = κ_des = 0
  double speed = 0.0;           ///< [m/s]
};

/// Checks ego.route and ego.start_pos against the network, computes the start pose and adds
/// the ego to SUMO (it appears with the next step). InputError naming the field otherwise.
EgoStart AddEgo(const ScenarioPlacement& placement, const EgoFootprint& footprint);

/// Whether SUMO has inserted the ego (it is in the simulation).
bool EgoInserted();

/// After the insertion step: InputError naming ego.start_pos / ego.start_speed when SUMO did
/// not insert the ego (e.g. too fast for a junction ahead, or no room at the start).
/// `sumo_said`: what SUMO printed during the insertion step (its reason), appended to the message;
/// `waited`: how long the caller let SUMO retry [s].
void CheckEgoInserted(const ScenarioPlacement& placement, const std::string& sumo_said = "", double waited = 0.0);

/// Places the ego's rear axle at `pose` with speed `speed` for the next step; `lane` (optional)
/// is the planner's route lane, given to SUMO as the edge and lane hint of its map matching.
void MoveEgo(const State& pose, double speed, const EgoFootprint& footprint, double match_range,
             const LaneGeometry* lane = nullptr);

}  // namespace clearance::sim
