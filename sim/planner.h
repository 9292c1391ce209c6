#pragma once
// The harness's planner (the paper leaves it outside the controller): from the road model,
// the ego's route and the tracked objects, the per-stage reference, speed and tube of the MPC.
//
//  - reference: centreline of the ego's route lanes (junction-internal lanes included),
//    sampled per stage at the predicted speeds; moved around static obstacles intruding into
//    the lane (collision-free, smooth);
//  - tube: the ego lane's edges, a configurable reach across the centre line into the oncoming
//    lane where it is free, never onto a sidewalk or over a kerb; cut at objects' predicted
//    footprints plus a margin; shrinking smoothly toward the reference before junctions;
//  - speed: target speed, slowing behind a leader, yielding to pedestrians on a crossing ahead.
//
// Nothing assumes a traffic side: RoadModel::lefthand decides where the kerb is.

#include <string>
#include <vector>

#include "mpc_problem.h"
#include "object_geometry.h"
#include "road_model.h"
#include "tracked_object.h"

namespace clearance::sim {

struct PlannerSettings {
  double target_speed = 8.0;         ///< [m/s]
  double max_accel = 1.5;            ///< [m/s²] speed profile limits
  double max_decel = 3.0;            ///< [m/s²]
  double oncoming_reach = 0.5;       ///< how far the tube may cross the centre line [m]
  double object_margin = 0.3;        ///< tube clearance kept from predicted footprints [m]
  double junction_tube = 0.3;        ///< tube half-width inside junctions [m]
  double junction_taper = 15.0;      ///< distance over which the tube shrinks before a junction [m]
  double static_obstacle_clearance = 0.5;  ///< reference keeps this from intruding static objects [m]
  double time_gap = 1.5;             ///< following time gap to a leader [s]
  double standstill_gap = 4.0;       ///< gap kept to a stopped leader [m]
  void Validate(const std::string& where) const;
};

struct PlannerInput {
  double time = 0.0;
  State ego = State::Zero();   ///< rear-axle state of the ego
  double speed = 0.0;          ///< current ego speed [m/s]
  std::vector<TrackedObject> objects;
};

struct PlannerOutput {
  /// N+1 stages: v, ref and tube filled; left/right (the selected objects) left empty.
  std::vector<Stage> stages;
  double speed_command = 0.0;  ///< speed the ego should drive over the next step [m/s]
  std::string lane;            ///< route lane the ego is on now
  double route_remaining = 0.0;  ///< distance left along the route [m]; ≤ 0 at the end
};

class Planner {
 public:
  /// `route` are SUMO edge ids; InputError if a route edge is missing or not drivable.
  Planner(const RoadModel& road, std::vector<std::string> route, const PlannerSettings& settings,
          const EgoFootprint& ego, const Horizon& horizon);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  PlannerOutput Plan(const PlannerInput& input);

  /// The route centreline (for figures).
  const Polyline& route_centreline() const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace clearance::sim
