#include "planner.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "crossing_yield.h"
#include "errors.h"
#include "lateral_reach.h"
#include "path_extent.h"
#include "prediction.h"
#include "reference_shift.h"
#include "speed_profile.h"
#include "validation.h"

namespace clearance::sim {
namespace {

void ValidateInput(const PlannerInput& in) {
  for (int i = 0; i < kStateSize; ++i) RequireFinite(in.ego(i), fmt::format("planner input ego[{}]", i));
  RequireNonNegative(in.speed, "planner input speed");
  for (size_t i = 0; i < in.objects.size(); ++i) {
    const OrientedBox& b = in.objects[i].box;
    const std::string where = fmt::format("objects[{}] ('{}')", i, in.objects[i].id);
    if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.heading)) {
      FailField(where + ".box", "non-finite footprint");
    }
    RequireNonNegative(b.length, where + ".box.length");
    RequireNonNegative(b.width, where + ".box.width");
    RequireFinite(in.objects[i].velocity.x(), where + ".velocity[0]");
    RequireFinite(in.objects[i].velocity.y(), where + ".velocity[1]");
  }
}

// Road users behind the ego's rear, in line with its body and moving its way, do not cut the
// tube (PredictedObject::cuts_tube): at constant velocity a follower is predicted into the ego
// whenever the ego brakes, and the cut then collapses the tube to one side of the lane or the
// other from step to step (the ego, braking to a stop, swung 0.26 m off its lane and 21° round).
void MarkFollowers(const RoutePath& path, const std::vector<std::vector<PathExtent>>& extents,
                   const std::vector<ObservedObject>& objects, const EgoFootprint& ego, double s0, double e0,
                   std::vector<PredictedObject>& predicted) {
  const double hw = 0.5 * ego.width;
  for (size_t i = 0; i < predicted.size(); ++i) {
    const PathExtent& x = extents[i][0];
    predicted[i].cuts_tube = !(x.valid && x.s_hi < s0 - ego.rear_overhang && x.e_lo < e0 + hw &&
                               x.e_hi > e0 - hw && path.Along(x.s_mid(), objects[i].velocity) > 0.0);
  }
}

}  // namespace

void PlannerSettings::Validate(const std::string& where) const {
  RequirePositive(target_speed, where + ".target_speed");
  RequirePositive(max_accel, where + ".max_accel");
  RequirePositive(max_decel, where + ".max_decel");
  RequirePositive(emergency_decel, where + ".emergency_decel");
  if (emergency_decel < max_decel) {
    FailField(where + ".emergency_decel", fmt::format("must be >= {}.max_decel ({}) (inverted)", where, max_decel),
              emergency_decel);
  }
  RequirePositive(max_lateral_accel, where + ".max_lateral_accel");
  RequirePositive(min_shift_ramp, where + ".min_shift_ramp");
  RequirePositive(steering_margin, where + ".steering_margin");
  RequireInRange(steering_margin, 0.0, 1.0, where + ".steering_margin");
  speed_from_safety.Validate(where + ".speed_from_safety");
  for (const PlannerField& f : kPlannerFields) RequireNonNegative(f.value(*this), where + "." + f.name);
  tube.Validate(where);
  path.Validate(where + ".path");
  lane_change.Validate(where + ".lane_change");
  overtake.Validate(where + ".overtake");
}

struct Planner::Impl {
  PlannerSettings settings;
  EgoFootprint ego;
  Horizon horizon;
  ObjectSelection selection;
  VehicleLimits vehicle;
  RoutePath path;
  Polyline centreline;
  PathSpeedLimit speed_limit;
  std::vector<RouteCrossing> crossings;
  double kerb_sign = 1.0;
  OvertakeDecision overtake;
  bool have_s = false;
  double last_s = 0.0;

  std::vector<PlannedStageSafety> last_stages;  // the previous plan's selection, for speed_from_safety

  Impl(const RoadModel& r, const std::vector<std::string>& route, const PlannerSettings& s, const EgoFootprint& e,
       const Horizon& h, const ObjectSelection& sel, double start_pos, const SteeringLimits& steering,
       const VehicleLimits& veh)
      : settings(s), ego(e), horizon(h), selection(sel), vehicle(veh),
        path(r, route, s.path, LanePlanOptions{start_pos, s.target_speed, s.lane_change}),
        centreline(path.Centreline()), speed_limit(path, settings, steering), crossings(RouteCrossings(r, path)),
        kerb_sign(r.kerb_sign()) {}

  // The ego's arc length, searched near the last one (everywhere after a jump).
  double ProjectEgo(const Point& p, double speed) {
    double s;
    if (have_s) {
      s = path.Project(p, last_s - 10.0, last_s + 10.0 + 2.0 * speed);
      if (std::abs(path.Lateral(p, s)) > 5.0) s = path.Project(p);
    } else {
      s = path.Project(p);
    }
    have_s = true;
    last_s = s;
    return s;
  }

  PlannerOutput Plan(const PlannerInput& in) {
    ValidateInput(in);
    const int N = horizon.N;
    const double Ts = horizon.Ts;
    const double s0 = ProjectEgo(Point(in.ego(kX), in.ego(kY)), in.speed);
    const double v_max = std::max({settings.target_speed, in.speed}) + settings.max_accel * N * Ts;
    const double horizon_reach = v_max * N * Ts;

    std::vector<PredictedObject> predicted = PredictConstantVelocity(in.objects, horizon);
    const Point ego_point(in.ego(kX), in.ego(kY));
    const double win_lo = s0 - 30.0;
    const double win_hi = s0 + std::max(horizon_reach, settings.static_lookahead) + 30.0;
    const auto extents = ObjectExtents(path, predicted, ego_point, win_hi - s0 + 50.0, win_lo, win_hi);
    MarkFollowers(path, extents, in.objects, ego, s0, path.Lateral(ego_point, s0), predicted);
    const double cruise = std::min(settings.target_speed, path.PieceAt(s0).speed_limit);
    const OvertakeManoeuvre passing =
        overtake.Update(path, settings, ego, kerb_sign, in.objects, extents, s0, cruise);
    const ReferenceShift shift(path, settings, ego, in.objects, extents, s0, horizon_reach, &passing);
    const LateralReach reach(path, speed_limit, settings, vehicle, in.ego, s0, in.speed,
                             settings.static_lookahead + ego.length);
    SafetySpeedCap safety_cap;
    if (settings.speed_from_safety.enabled) {
      safety_cap = SafetySpeedCap(settings.speed_from_safety, settings.target_speed, selection.biasing.s_target,
                                  last_stages, in.predicted_e_lat);
    }
    const double corridor = 0.5 * ego.width + settings.CorridorMargin();
    const double stop = std::min(
        TrafficLightStop(path, in.signal, s0, ego.front(), in.speed, settings.max_decel, settings.static_lookahead),
        CrossingYieldStop(crossings, path, in.objects, s0, ego.front(), corridor, in.speed, settings.max_decel,
                          settings.static_lookahead));
    const SpeedPlan speed = PlanSpeed(path, speed_limit, settings, ego, horizon, in.objects, extents, shift, reach,
                                      s0, in.speed, in.ego(kKappa), &passing,
                                      settings.speed_from_safety.enabled ? &safety_cap : nullptr, stop);
    StagePlan stages = BuildStages(path, shift, settings, ego, speed, predicted, selection, &passing);
    if (settings.speed_from_safety.enabled) RememberSelection(speed, stages, in.objects);

    PlannerOutput out;
    out.stages = std::move(stages.stages);
    out.selection = std::move(stages.selection);
    out.shift = std::move(stages.shift);
    out.tube_collapsed = stages.tube_collapsed;
    out.s = s0;
    out.stage_s = speed.s;
    out.speed_command = speed.v[0];
    const double front_next = s0 + ego.front() + speed.v[0] * Ts;
    out.lane = path.PieceAt(std::min(front_next, path.length())).lane;
    out.route_remaining = path.length() - front_next;
    out.overtaking = passing.active ? passing.id : std::string();
    out.safety_speed_cap = safety_cap.Lowest();
    return out;
  }

  void RememberSelection(const SpeedPlan& speed, const StagePlan& stages, const std::vector<ObservedObject>& objects) {
    last_stages.assign(stages.selection.size(), PlannedStageSafety{});
    for (size_t k = 0; k < stages.selection.size(); ++k) {
      const StageSelection& sel = stages.selection[k];
      PlannedStageSafety& st = last_stages[k];
      st.s = speed.s[k];
      st.left = sel.left;
      st.right = sel.right;
      if (sel.left_object >= 0) {
        st.left_class = objects[sel.left_object].object_class;
        st.left_speed = path.Along(speed.s[k], objects[sel.left_object].velocity);
      }
      if (sel.right_object >= 0) {
        st.right_class = objects[sel.right_object].object_class;
        st.right_speed = path.Along(speed.s[k], objects[sel.right_object].velocity);
      }
    }
  }
};

Planner::Planner(const RoadModel& road, std::vector<std::string> route, const PlannerSettings& settings,
                 const EgoFootprint& ego, const Horizon& horizon, const ObjectSelection& selection,
                 double start_pos, const SteeringLimits& steering, const VehicleLimits& vehicle) {
  settings.Validate("planner");
  if (horizon.N < 1 || horizon.N > kMaxHorizonStages) {
    FailField("horizon.N", fmt::format("must be in [1, {}]", kMaxHorizonStages), horizon.N);
  }
  RequirePositive(horizon.Ts, "horizon.Ts");
  RequirePositive(ego.length, "ego.length");
  RequirePositive(ego.width, "ego.width");
  RequireNonNegative(ego.rear_overhang, "ego.rear_overhang");
  if (ego.rear_overhang >= ego.length) {
    FailField("ego.rear_overhang", fmt::format("must be shorter than ego.length ({})", ego.length),
              ego.rear_overhang);
  }
  selection.safety.Validate("controller.safety");
  RequireNonNegative(start_pos, "ego.start_pos");
  if (!(steering.max_rate > 0.0) || !(steering.kappa_min <= steering.kappa_max) ||
      !(steering.max_lateral_accel > 0.0) || !(steering.max_lateral_jerk > 0.0)) {
    FailField("planner steering limits", "need max_rate, max_lateral_accel, max_lateral_jerk > 0 and "
              "kappa_min <= kappa_max");
  }
  RequirePositive(vehicle.tau, "controller.vehicle.tau");
  RequireOrdered(vehicle.kappa_min, vehicle.kappa_max, "controller.vehicle.kappa_min", "controller.vehicle.kappa_max",
                 "inverted curvature bounds");
  RequireOrdered(vehicle.u_min, vehicle.u_max, "controller.vehicle.u_min", "controller.vehicle.u_max",
                 "inverted input bounds");
  impl_ = std::make_unique<Impl>(road, route, settings, ego, horizon, selection, start_pos, steering, vehicle);
}

Planner::~Planner() = default;

const Polyline& Planner::route_centreline() const { return impl_->centreline; }
const RoutePath& Planner::path() const { return impl_->path; }

PlannerOutput Planner::Plan(const PlannerInput& input) { return impl_->Plan(input); }

}  // namespace clearance::sim
