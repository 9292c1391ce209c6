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
//  - speed: target speed, slowing behind a leader, yielding to pedestrians in the path ahead and
//    at zebra crossings (crossing_yield.h), stopping at red lights, waiting for a gap before a
//    lane change; within what the steering can track; optionally slower where the predicted
//    safety is small;
//  - overtaking: a slow cyclist or vehicle ahead in the lane is passed through the neighbouring
//    lane when it is free long enough (overtake.h), else followed;
//  - the most constraining object per side and stage, for the MPC's safety rows (road users in
//    line with the ego left out at speed: object_selector.h, StageRoom).
//
// One planning step, in order: project the ego onto the path → predict the objects (constant
// velocity, prediction.h) → their path extents (path_extent.h) → the reference shift
// (reference_shift.h) → the speed profile (speed_profile.h) → the stages (stage_builder.h).
// Nothing assumes a traffic side: RoadModel::lefthand decides where the kerb is.

#include <memory>
#include <string>
#include <vector>

#include "mpc_problem.h"
#include "object_geometry.h"
#include "observed_object.h"
#include "planner_settings.h"
#include "road_model.h"
#include "route_path.h"
#include "speed_profile.h"
#include "stage_builder.h"
#include "traffic_light.h"

namespace clearance::sim {

struct PlannerInput {
  double time = 0.0;
  State ego = State::Zero();   ///< rear-axle state of the ego
  double speed = 0.0;          ///< current ego speed [m/s]
  std::vector<ObservedObject> objects;  ///< as perceived now; the planner predicts them
  SignalQuery signal;  ///< traffic-light signals of the junctions ahead; empty: no lights
  /// The MPC's predicted lateral errors e_0..e_N of the last solve, against the previous plan's
  /// stages (for speed_from_safety); empty when there is none (first step, solver fallback).
  std::vector<double> predicted_e_lat;
};

struct PlannerOutput {
  /// N+1 stages: v, ref, tube and, with biasing enabled, the selected objects (left/right).
  /// Stage k's v is the speed over [k·Ts, (k+1)·Ts]; v_0 = speed_command.
  std::vector<Stage> stages;
  std::vector<StageSelection> selection;  ///< N+1; object indices refer to PlannerInput::objects
  double speed_command = 0.0;  ///< speed the ego should drive over the next step [m/s]
  /// Route lane under the ego's FRONT bumper after this step: SUMO's reference point of the ego,
  /// the lane its map matching is told (inside junctions too).
  std::string lane;
  /// Distance along the path from where the ego's FRONT bumper (rear axle + EgoFootprint::front())
  /// will be after this step (speed_command·Ts further) to the end of the route [m]. ≤ 0 means
  /// this step would carry the front past the end of the last lane (off the network at a dead
  /// end): stop the run instead of stepping.
  double route_remaining = 0.0;
  double s = 0.0;                ///< the ego's arc length along the route path [m]
  std::vector<double> stage_s;   ///< N+1 arc lengths of the stages' reference points [m]
  std::vector<double> shift;     ///< N+1 lateral shifts of the reference from the centreline [m]
  bool tube_collapsed = false;   ///< some stage's tube had no room and is a single point
  std::string overtaking;        ///< id of the road user being overtaken, "" if none (overtake.h)
  /// speed_from_safety: the lowest speed cap from the predicted safety [m/s]; +∞ when none.
  double safety_speed_cap = INFINITY;
};

class Planner {
 public:
  /// `route` are SUMO edge ids; the ego starts at `start_pos` (rear axle, metres along the first
  /// edge's kerb-most car lane: lane changes begin after it). The road model is read here only
  /// (the planner keeps its own copy of what it needs). InputError (naming `route[i]`) if a route
  /// edge is missing or not drivable, a needed lane change does not fit, the settings are invalid
  /// or the horizon/footprint are degenerate.
  /// `steering`: what the controller can track (input and curvature bounds, comfort limits), for
  /// the path's speed limit; the default limits nothing. `vehicle`: the controller's curvature
  /// and curvature-rate bounds and lag, which bound where the car can swerve to (lateral_reach.h).
  Planner(const RoadModel& road, std::vector<std::string> route, const PlannerSettings& settings,
          const EgoFootprint& ego, const Horizon& horizon, const ObjectSelection& selection = {},
          double start_pos = 0.0, const SteeringLimits& steering = {}, const VehicleLimits& vehicle = {});
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// One planning step. InputError if the ego state is not finite, the speed negative, or an
  /// object's footprint is not finite. The tube is never inverted.
  PlannerOutput Plan(const PlannerInput& input);

  /// The route centreline (for figures): the smoothed path the reference follows.
  const Polyline& route_centreline() const;
  /// The route path (lanes, samples, road annotations).
  const RoutePath& path() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clearance::sim
