#pragma once
// The planner's settings (scenario key `planner`, docs/scenario_format.md). Every length in
// metres, speed in m/s, acceleration in m/s², time in s.

#include <algorithm>
#include <string>

#include "lane_change.h"
#include "overtake.h"
#include "route_path.h"
#include "safety_speed.h"
#include "tube_builder.h"
#include "validation.h"

namespace clearance::sim {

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
  /// The tube's object margin, junction half-width and free-reach distance (tube_builder.h);
  /// in the scenario file they are keys of `planner` like the others.
  TubeSettings tube;
  double junction_taper = 15.0;      ///< distance over which the tube shrinks before a junction [m]
  double static_obstacle_clearance = 0.5;  ///< reference keeps this from intruding static objects [m]
  double max_reference_shift = 2.0;  ///< largest lateral shift of the reference [m]
  double shift_ramp_time = 2.0;      ///< shift ramps last target_speed · this [s] ...
  double min_shift_ramp = 5.0;       ///< ... but at least this long [m]
  double static_lookahead = 80.0;    ///< static objects this far ahead shape the reference [m]
  double time_gap = 1.5;             ///< following time gap to a leader [s]
  double standstill_gap = 4.0;       ///< gap kept to a stopped leader [m]
  double pedestrian_gap = 2.0;       ///< the ego's front stops this far before a pedestrian [m]
  double pedestrian_pass_speed = 3.0;  ///< passing beside a pedestrian walking toward the ego in its path [m/s]
  double corridor_margin = 0.3;      ///< objects this close to the ego's swept path are "in the path" [m]
  /// Fraction of the steering-rate bound the path's speed limit plans with (speed_profile.h,
  /// SteeringLimits), in (0, 1]: the rest is left for corrections and the curvature lag.
  double steering_margin = 0.5;
  /// Speed that follows the predicted safety (safety_speed.h); off by default.
  SafetySpeedSettings speed_from_safety;
  RoutePathSettings path;            ///< resampling and smoothing of the route centreline
  LaneChangeSettings lane_change;    ///< length of lane changes and the gap accepted (lane_change.h)
  OvertakeSettings overtake;         ///< overtaking slow road users (overtake.h)
  /// InputError naming `where`.field: negative/non-finite values, target_speed ≤ 0,
  /// emergency_decel < max_decel (inverted), path settings.
  void Validate(const std::string& where) const;
  /// How far beyond the ego's half width its corridor reaches: max(corridor_margin,
  /// tube.object_margin) [m] (docs/planner.md, "Speed rule").
  double CorridorMargin() const { return std::max(corridor_margin, tube.object_margin); }
};

/// A numeric planner setting by its scenario key: where it lives in PlannerSettings.
struct PlannerField {
  const char* name;
  double* (*get)(PlannerSettings*);
  double value(const PlannerSettings& p) const { return *get(const_cast<PlannerSettings*>(&p)); }
};
#define CLEARANCE_PLANNER_FIELD(key, member) \
  PlannerField { key, [](PlannerSettings* p) { return &p->member; } }

/// The numeric fields of PlannerSettings by scenario key, in file order (target_speed, read as
/// `ego.target_speed`, and allow_bike_lane are handled beside them), and of RoutePathSettings.
inline constexpr PlannerField kPlannerFields[] = {
    CLEARANCE_PLANNER_FIELD("max_accel", max_accel),
    CLEARANCE_PLANNER_FIELD("max_decel", max_decel),
    CLEARANCE_PLANNER_FIELD("emergency_decel", emergency_decel),
    CLEARANCE_PLANNER_FIELD("max_lateral_accel", max_lateral_accel),
    CLEARANCE_PLANNER_FIELD("oncoming_reach", oncoming_reach),
    CLEARANCE_PLANNER_FIELD("object_margin", tube.object_margin),
    CLEARANCE_PLANNER_FIELD("reach_free_distance", tube.reach_free_distance),
    CLEARANCE_PLANNER_FIELD("junction_tube", tube.junction_tube),
    CLEARANCE_PLANNER_FIELD("junction_taper", junction_taper),
    CLEARANCE_PLANNER_FIELD("static_obstacle_clearance", static_obstacle_clearance),
    CLEARANCE_PLANNER_FIELD("max_reference_shift", max_reference_shift),
    CLEARANCE_PLANNER_FIELD("shift_ramp_time", shift_ramp_time),
    CLEARANCE_PLANNER_FIELD("min_shift_ramp", min_shift_ramp),
    CLEARANCE_PLANNER_FIELD("static_lookahead", static_lookahead),
    CLEARANCE_PLANNER_FIELD("time_gap", time_gap),
    CLEARANCE_PLANNER_FIELD("standstill_gap", standstill_gap),
    CLEARANCE_PLANNER_FIELD("pedestrian_gap", pedestrian_gap),
    CLEARANCE_PLANNER_FIELD("pedestrian_pass_speed", pedestrian_pass_speed),
    CLEARANCE_PLANNER_FIELD("corridor_margin", corridor_margin),
    CLEARANCE_PLANNER_FIELD("steering_margin", steering_margin),
};
#undef CLEARANCE_PLANNER_FIELD
inline constexpr DoubleField<LaneChangeSettings> kLaneChangeFields[] = {
    {"lateral_accel", &LaneChangeSettings::lateral_accel},
    {"min_length", &LaneChangeSettings::min_length},
    {"time_gap", &LaneChangeSettings::time_gap},
    {"min_gap", &LaneChangeSettings::min_gap},
};
inline constexpr DoubleField<OvertakeSettings> kOvertakeFields[] = {
    {"cyclist_clearance", &OvertakeSettings::cyclist_clearance},
    {"vehicle_clearance", &OvertakeSettings::vehicle_clearance},
    {"min_speed_gain", &OvertakeSettings::min_speed_gain},
    {"min_object_speed", &OvertakeSettings::min_object_speed},
    {"lookahead", &OvertakeSettings::lookahead},
    {"longitudinal_gap", &OvertakeSettings::longitudinal_gap},
    {"lateral_accel", &OvertakeSettings::lateral_accel},
    {"oncoming_time_margin", &OvertakeSettings::oncoming_time_margin},
    {"sight_distance", &OvertakeSettings::sight_distance},
};
inline constexpr DoubleField<RoutePathSettings> kPathFields[] = {
    {"spacing", &RoutePathSettings::spacing},
    {"smoothing_length", &RoutePathSettings::smoothing_length},
    {"max_curvature", &RoutePathSettings::max_curvature},
    {"extension", &RoutePathSettings::extension},
    {"probe", &RoutePathSettings::probe},
};

}  // namespace clearance::sim
