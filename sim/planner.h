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
#include "route_path.h"
#include "tracked_object.h"

namespace clearance::sim {

/// Every length in metres, speed in m/s, acceleration in m/s², time in s.
struct PlannerSettings {
  double target_speed = 8.0;         ///< cruise speed, capped by the lane's speed limit [m/s]
  double max_accel = 1.5;            ///< [m/s²] speed profile limits
  double max_decel = 3.0;            ///< comfortable braking the speed rule plans with [m/s²]
  double emergency_decel = 6.0;      ///< hardest braking the profile may use (≥ max_decel) [m/s²]
  double max_lateral_accel = 2.0;    ///< v ≤ sqrt(a_lat / |κ|) on the path ahead [m/s²]
  /// How far the tube may reach over the centre-side lane edge into a neighbouring car lane
  /// (oncoming or same direction) where that lane is free; never used toward a sidewalk [m].
  double oncoming_reach = 0.5;
  bool allow_bike_lane = false;      ///< the tube may extend over a painted bike lane
  double object_margin = 0.3;        ///< tube clearance kept from predicted footprints [m]
  double reach_free_distance = 10.0; ///< the reach lane must be free this far around the ego [m]
  double junction_tube = 0.3;        ///< tube half-width inside junctions [m]
  double junction_taper = 15.0;      ///< distance over which the tube shrinks before a junction [m]
  double static_obstacle_clearance = 0.5;  ///< reference keeps this from intruding static objects [m]
  double max_reference_shift = 2.0;  ///< largest lateral shift of the reference [m]
  double shift_ramp_time = 2.0;      ///< shift ramps last target_speed · this [s] ...
  double min_shift_ramp = 5.0;       ///< ... but at least this long [m]
  double static_lookahead = 80.0;    ///< static objects this far ahead shape the reference [m]
  double time_gap = 1.5;             ///< following time gap to a leader [s]
  double standstill_gap = 4.0;       ///< gap kept to a stopped leader [m]
  double pedestrian_gap = 2.0;       ///< the ego's front stops this far before a pedestrian [m]
  double corridor_margin = 0.3;      ///< objects this close to the ego's swept path are "in the path" [m]
  RoutePathSettings path;            ///< resampling and smoothing of the route centreline
  /// InputError naming `where`.field: negative/non-finite values, target_speed ≤ 0,
  /// emergency_decel < max_decel (inverted), path settings.
  void Validate(const std::string& where) const;
};

struct PlannerInput {
  double time = 0.0;
  State ego = State::Zero();   ///< rear-axle state of the ego
  double speed = 0.0;          ///< current ego speed [m/s]
  std::vector<TrackedObject> objects;  ///< each with N+1 predicted footprints
};

struct PlannerOutput {
  /// N+1 stages: v, ref and tube filled; left/right (the selected objects) left empty.
  /// Stage k's v is the speed over [k·Ts, (k+1)·Ts]; v_0 = speed_command.
  std::vector<Stage> stages;
  double speed_command = 0.0;  ///< speed the ego should drive over the next step [m/s]
  std::string lane;            ///< route lane the ego is on now
  /// Distance along the path from where the ego's FRONT bumper (rear axle + EgoFootprint::front())
  /// will be after this step (speed_command·Ts further) to the end of the route [m]. ≤ 0 means
  /// this step would carry the front past the end of the last lane (off the network at a dead
  /// end): stop the run instead of stepping.
  double route_remaining = 0.0;
  double s = 0.0;                ///< the ego's arc length along the route path [m]
  std::vector<double> stage_s;   ///< N+1 arc lengths of the stages' reference points [m]
  std::vector<double> shift;     ///< N+1 lateral shifts of the reference from the centreline [m]
  bool tube_collapsed = false;   ///< some stage's tube had no room and is a single point
};

class Planner {
 public:
  /// `route` are SUMO edge ids. The road model is read here only (the planner keeps its own
  /// copy of what it needs). InputError if a route edge is missing or not drivable, the
  /// settings are invalid or the horizon/footprint are degenerate.
  Planner(const RoadModel& road, std::vector<std::string> route, const PlannerSettings& settings,
          const EgoFootprint& ego, const Horizon& horizon);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// One planning step. InputError if the ego state is not finite, the speed negative, or an
  /// object's prediction does not hold N+1 footprints. The tube is never inverted.
  PlannerOutput Plan(const PlannerInput& input);

  /// The route centreline (for figures): the smoothed path the reference follows.
  const Polyline& route_centreline() const;
  /// The route path (lanes, samples, road annotations).
  const RoutePath& path() const;

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace clearance::sim
