#pragma once
// Who ran into whom: every collision of a run (metrics.h counts them) classified at its first
// step of contact the way nuPlan's `no_ego_at_fault_collisions` metric does, so a user can tell
// the collisions the planner could have prevented from the agents that drove into the ego.
// docs/outputs.md, "Collisions and fault".
//
//   ego_stopped    the ego's speed ≤ stopped_speed                        not at fault
//   agent_stopped  else the agent's speed ≤ stopped_speed                 at fault
//   rear           else the agent is behind: seen from the agent's centre, the ego's rear
//                  axle lies within behind_angle of the ego's heading      not at fault
//   front          else the agent's footprint touches the ego's front bumper line   at fault
//   lateral        else                                                     at fault
//   unplaced       SUMO reported it and its footprint was not recorded at that step  at fault
//
// nuPlan counts a lateral contact as at fault only while the ego touches more than one lane or
// leaves the drivable area; the record does not hold the lanes the footprint touches, so every
// lateral contact counts (the stricter reading). SUMO's junction-collision reports (footprints
// apart) are classified like the others, from the footprints at the reported step.

#include <string>
#include <vector>

#include "angles.h"
#include "run_record.h"

namespace clearance::sim {

enum class CollisionKind { kEgoStopped, kAgentStopped, kRear, kFront, kLateral, kUnplaced };

const char* ToString(CollisionKind kind);
/// Inverse of ToString; InputError otherwise.
CollisionKind CollisionKindFromName(const std::string& name);
/// Whether nuPlan's rule (above) puts a collision of this kind on the ego.
bool AtFault(CollisionKind kind);

struct CollisionSettings {
  double stopped_speed = 5e-2;    ///< [m/s], nuPlan's stopped_speed_threshold
  double behind_angle = kPi / 6;  ///< [rad] (30°, nuPlan's is_agent_behind tolerance)
  void Validate(const std::string& where) const;
};

/// One agent's collision, at the first step the ego touched it or SUMO reported it.
struct CollisionEvent {
  std::string agent;
  ObjectClass object_class = ObjectClass::kCar;
  double time = 0.0;         ///< [s]
  CollisionKind kind = CollisionKind::kUnplaced;
  bool at_fault = true;
  double ego_speed = 0.0;    ///< [m/s]
  double agent_speed = 0.0;  ///< [m/s] (0 when unplaced)
  /// Whether the footprints intersect at some step of the run: false for a SUMO report alone
  /// (SUMO's junction check can report vehicles whose footprints stay apart).
  bool footprints_touch = false;
};

/// The kind of a contact between the ego (rear-axle pose `ego` of footprint `footprint`, speed
/// `ego_speed`) and agent sample `a`.
CollisionKind ClassifyCollision(const State& ego, double ego_speed, const EgoFootprint& footprint, const AgentSample& a,
                                const CollisionSettings& settings = {});

}  // namespace clearance::sim
