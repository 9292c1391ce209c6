#include "collision_events.h"

#include <array>
#include <cmath>

#include <fmt/format.h>

#include "angles.h"
#include "errors.h"
#include "validation.h"

namespace clearance::sim {
namespace {

struct KindName {
  CollisionKind kind;
  const char* name;
  bool at_fault;
};
constexpr std::array<KindName, 6> kKinds{{{CollisionKind::kEgoStopped, "ego_stopped", false},
                                          {CollisionKind::kAgentStopped, "agent_stopped", true},
                                          {CollisionKind::kRear, "rear", false},
                                          {CollisionKind::kFront, "front", true},
                                          {CollisionKind::kLateral, "lateral", true},
                                          {CollisionKind::kUnplaced, "unplaced", true}}};

const KindName& Find(CollisionKind kind) {
  for (const KindName& k : kKinds) {
    if (k.kind == kind) return k;
  }
  throw std::logic_error("unknown collision kind");
}

}  // namespace

const char* ToString(CollisionKind kind) { return Find(kind).name; }

bool AtFault(CollisionKind kind) { return Find(kind).at_fault; }

CollisionKind CollisionKindFromName(const std::string& name) {
  for (const KindName& k : kKinds) {
    if (name == k.name) return k.kind;
  }
  throw InputError(
      fmt::format("unknown collision kind '{}' (known: ego_stopped, agent_stopped, rear, front, "
                  "lateral, unplaced)",
                  name));
}

void CollisionSettings::Validate(const std::string& where) const {
  RequireNonNegative(stopped_speed, where + ".stopped_speed");
  RequireNonNegative(behind_angle, where + ".behind_angle");
}

CollisionKind ClassifyCollision(const State& ego, double ego_speed, const EgoFootprint& footprint, const AgentSample& a,
                                const CollisionSettings& settings) {
  if (ego_speed <= settings.stopped_speed) return CollisionKind::kEgoStopped;
  if (a.velocity.norm() <= settings.stopped_speed) return CollisionKind::kAgentStopped;
  const double heading = ego(kTheta);
  // The direction from the agent's centre to the ego's rear axle, against the ego's heading.
  const double to_ego = std::atan2(ego(kY) - a.box.y, ego(kX) - a.box.x);
  if (std::abs(std::remainder(to_ego - heading, 2.0 * kPi)) < settings.behind_angle) return CollisionKind::kRear;
  // The front bumper line: a box of no length across the footprint's front.
  OrientedBox bumper;
  bumper.x = ego(kX) + footprint.front() * std::cos(heading);
  bumper.y = ego(kY) + footprint.front() * std::sin(heading);
  bumper.heading = heading;
  bumper.width = footprint.width;
  return BoxesIntersect(bumper, a.box) ? CollisionKind::kFront : CollisionKind::kLateral;
}

}  // namespace clearance::sim
