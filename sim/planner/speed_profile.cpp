#include "speed_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lateral_reach.h"

namespace clearance::sim {
namespace {

// Gap acceptance for lane change `lc` (lane_change.h): true when a vehicle in the target lane
// would be too close, at the time the ego reaches the transition's start at its current speed
// (at most the horizon ahead), for the ego to enter in front of it or behind it.
// Vehicles are looked for from kGapLookBehind before the transition to kGapLookAhead after it.
constexpr double kGapLookBehind = 100.0, kGapLookAhead = 50.0;
// A pedestrian moving along the path at least this fast, in the corridor at every stage, is
// followed like a leader [m/s].
constexpr double kWalkingAlong = 0.3;
// A walking pedestrian still counts as passed beside when the ego is this much closer to it than
// the corridor's half-width: the ego rides the tube's soft bound, which lies on the corridor's edge [m].
constexpr double kPassSlack = 0.05;

bool LaneChangeRefused(const RoutePath& path, const PathLaneChange& lc, const PlannerSettings& settings,
                       const EgoFootprint& ego, const Horizon& horizon, const std::vector<ObservedObject>& objects,
                       double s0, double speed) {
  const double b = settings.max_decel;
  const double t_e = std::min(horizon.N * horizon.Ts, (lc.s_begin - s0) / std::max(speed, 1.0));
  const double ego_front = lc.s_begin + ego.front(), ego_rear = lc.s_begin - ego.rear_overhang;
  const double lo_s = std::max(0.0, lc.s_begin - kGapLookBehind), hi_s = lc.s_end + kGapLookAhead;
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObservedObject& o = objects[i];
    if (o.object_class == ObjectClass::kPedestrian || o.is_static) continue;
    const PathExtent x = FootprintExtent(path, o.box, lo_s, hi_s);
    if (!x.valid) continue;
    // Outside the window the projection sticks to its end: keep only footprints beside the path.
    const ReferencePose at = path.At(x.s_mid());
    const double along = (o.box.x - at.x) * std::cos(at.theta) + (o.box.y - at.y) * std::sin(at.theta);
    if (std::abs(along) > 0.5 * o.box.length + 1.0) continue;
    const double e_c = 0.5 * (x.e_lo + x.e_hi);
    if (std::abs(e_c - lc.TargetOffset(x.s_mid())) > 0.5 * lc.to_width) continue;  // not in the target lane
    const double v_o = std::max(0.0, path.Along(x.s_mid(), o.velocity));
    const double lo = x.s_lo + v_o * t_e, hi = x.s_hi + v_o * t_e;
    if (lo >= ego_front) {
      if (lo - ego_front < LaneChangeRequiredGap(speed, v_o, b, settings.lane_change)) return true;
    } else if (hi <= ego_rear) {
      if (ego_rear - hi < LaneChangeRequiredGap(v_o, speed, b, settings.lane_change)) return true;
    } else {
      return true;  // alongside
    }
  }
  return false;
}

// Time [s] to cover distance d starting at v0, accelerating at `accel` up to v_max (0 for d ≤ 0).
double TravelTime(double d, double v0, double accel, double v_max) {
  if (d <= 0.0) return 0.0;
  v0 = std::min(v0, v_max);
  const double d_acc = (v_max * v_max - v0 * v0) / (2.0 * accel);  // distance to reach v_max
  if (d <= d_acc) return (std::sqrt(v0 * v0 + 2.0 * accel * d) - v0) / accel;
  return (v_max - v0) / accel + (d - d_acc) / std::max(v_max, 1e-3);
}

// Yielding at a pinch (speed from safety; docs/planner.md "Yield at a pinch"): an intruding
// static object the reference shifts around and a vehicle coming the other way on the side the
// ego shifts to make a pinch when the lateral gap between them leaves the ego less than
// kPinchClearance on each side. The ego then waits at the start of the shift's ramp while, going
// now at cruise speed, it would be in the shifted stretch when that vehicle is abreast of it
// (constant velocity, kPinchTimeMargin of slack): they meet where the ego is still in its lane,
// as drivers let the oncoming car go first. The stop point, or +∞.
constexpr double kPinchTimeMargin = 1.0;  // [s]
constexpr double kPinchClearance = 1.0;   // [m]
constexpr double kMinShift = 0.05;        // smaller shifts are no pinch [m]
constexpr double kStopTolerance = 0.5;    // [m]

double PinchYieldStop(const RoutePath& path, const PlannerSettings& settings, const EgoFootprint& ego,
                      const std::vector<ObservedObject>& objects, const std::vector<std::vector<PathExtent>>& ext,
                      const ReferenceShift& shift, double s0, double speed, double cruise) {
  const double b = settings.max_decel;
  const double ramp = ShiftRampLength(settings);
  double s_stop = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < objects.size(); ++i) {
    const PathExtent& x = ext[i][0];
    if (!objects[i].is_static || !x.valid || x.s_lo > s0 + settings.static_lookahead) continue;
    const double o = shift.Offset(x.s_mid());
    if (std::abs(o) < kMinShift) continue;
    const double q0 = x.s_lo - ego.front() - ramp;   // rear axle where the ramp begins
    const double q1 = x.s_hi + ego.rear_overhang;    // ... and where the plateau ends
    // Past the stop point (standing at it still counts as before), or committed.
    if (s0 > q0 + kStopTolerance || speed * speed / (2.0 * b) > q0 - s0 + kStopTolerance) continue;
    const double t_in = TravelTime(q0 - s0, speed, settings.max_accel, cruise);
    const double t_out = TravelTime(q1 - s0, speed, settings.max_accel, cruise);
    const double body_lo = q0 - ego.rear_overhang, body_hi = q1 + ego.front();
    for (size_t j = 0; j < objects.size(); ++j) {
      const ObservedObject& v = objects[j];
      const PathExtent& y = ext[j][0];
      if (v.is_static || v.object_class == ObjectClass::kPedestrian || !y.valid) continue;
      const double v_along = path.Along(y.s_mid(), v.velocity);
      if (v_along > -0.5 || y.s_hi < body_lo) continue;  // not coming, or already past
      // Beside the object on the side the ego shifts to, too close to it to pass both.
      const double gap = o < 0.0 ? x.e_lo - y.e_hi : y.e_lo - x.e_hi;
      if (gap <= 0.0 || gap - ego.width >= 2.0 * kPinchClearance) continue;
      const double u_in = std::max(0.0, (y.s_lo - body_hi) / -v_along);
      const double u_out = (y.s_hi - body_lo) / -v_along;
      if (u_in <= t_out + kPinchTimeMargin && u_out >= t_in - kPinchTimeMargin) s_stop = std::min(s_stop, q0);
    }
  }
  return s_stop;
}

}  // namespace

PathSpeedLimit::PathSpeedLimit(const RoutePath& path, const PlannerSettings& settings, const SteeringLimits& steering)
    : path_(path), steering_(steering), eta_(settings.steering_margin) {
  const auto& smp = path.samples();
  const int n = static_cast<int>(smp.size());
  v_.resize(n);
  // The curvature the car can steer (clipped to the vehicle's bounds) and its rate over a
  // window of the path's smoothing length (the resampled κ wiggles at the chord scale of SUMO's
  // shapes; the MPC's preview follows the window's mean rate).
  const double half_window = 0.25 * std::max(settings.path.smoothing_length, 2.0 * settings.path.spacing);
  auto steerable = [&](double s) {
    return std::clamp(path.SampleAt(s).kappa, steering.kappa_min, steering.kappa_max);
  };
  const double eta = settings.steering_margin;
  const double a_lat = std::min(settings.max_lateral_accel, steering.max_lateral_accel);
  for (int i = 0; i < n; ++i) {
    double v = std::min(settings.target_speed, path.pieces()[smp[i].piece].speed_limit);
    if (std::abs(smp[i].kappa) > 1e-9) v = std::min(v, std::sqrt(a_lat / std::abs(smp[i].kappa)));
    const double lo = std::max(smp[i].s - half_window, 0.0), hi = std::min(smp[i].s + half_window, smp[n - 1].s);
    const double rate = hi > lo ? std::abs(steerable(hi) - steerable(lo)) / (hi - lo) : 0.0;
    if (rate > 1e-9) {
      v = std::min(v, eta * steering.max_rate / rate);
      v = std::min(v, std::cbrt(steering.max_lateral_jerk / rate));
    }
    v_[i] = v;
  }
  for (int i = n - 2; i >= 0; --i) {
    const double ds = smp[i + 1].s - smp[i].s;
    v_[i] = std::min(v_[i], std::sqrt(v_[i + 1] * v_[i + 1] + 2.0 * settings.max_decel * ds));
  }
}

double PathSpeedLimit::At(double s) const {
  const auto& smp = path_.samples();
  const int i = path_.SampleIndex(s);
  // Interpolate toward the neighbour on the other side of s (monotone enough for a limit).
  const int j = (smp[i].s <= s) ? std::min(i + 1, static_cast<int>(smp.size()) - 1) : std::max(i - 1, 0);
  if (i == j || smp[j].s == smp[i].s) return v_[i];
  const double t = std::clamp((s - smp[i].s) / (smp[j].s - smp[i].s), 0.0, 1.0);
  return v_[i] + t * (v_[j] - v_[i]);
}

double PathSpeedLimit::CurvatureMismatch(double s, double kappa) const {
  return std::abs(std::clamp(path_.SampleAt(s).kappa, steering_.kappa_min, steering_.kappa_max) - kappa);
}

double PathSpeedLimit::CatchUp(double delta_kappa) const {
  if (!(delta_kappa > 1e-9) || !std::isfinite(steering_.max_rate)) return INFINITY;
  return catch_up_rate() * std::sqrt(6.0 * kCatchUpDrift / (delta_kappa * delta_kappa * delta_kappa));
}

SpeedPlan PlanSpeed(const RoutePath& path, const PathSpeedLimit& limit, const PlannerSettings& settings,
                    const EgoFootprint& ego, const Horizon& horizon, const std::vector<ObservedObject>& objects,
                    const std::vector<std::vector<PathExtent>>& ext, const ReferenceShift& shift,
                    const LateralReach& reach, double s0, double speed, double ego_kappa,
                    const OvertakeManoeuvre* overtake, const SafetySpeedCap* safety_cap, double stop_at) {
  const int N = horizon.N;
  const double Ts = horizon.Ts;
  const double front = ego.front();
  const double b = settings.max_decel;
  const double hw = 0.5 * ego.width;
  const double margin = settings.CorridorMargin();
  const double corridor = hw + margin;
  // Is the footprint `x` in the swept path (± half_width) of the ego (rear axle at s_ego then)?
  // The path's centre beside it is the shifted reference, or, where the car cannot get there in
  // time, the nearest to it the rear axle can be (lateral_reach.h): evaluated where the front arrives at
  // the object while it is ahead of the front, at its near end while the body passes it (when
  // the body beside it now is also checked), and at the rear axle once that is beside it. A
  // pass that only leaving the road would allow (the nearest reachable position beyond where
  // the body may go, ShiftLimits, by more than the margin) is no pass: the object stays in the
  // path.
  auto in_corridor = [&](const PathExtent& x, double s_ego, double half_width) {
    if (!x.valid) return false;
    const double o = shift.Offset(x.s_mid());
    auto near = [&](double c) { return x.e_hi - c > -half_width && x.e_lo - c < half_width; };
    auto near_at = [&](double s) {
      const auto [lo, hi] = reach.At(s);
      if (o >= lo && o <= hi) return near(o);
      const double c = std::clamp(o, lo, hi);
      const auto [road_right, road_left] = ShiftLimits(path.SampleAt(x.s_mid()), settings);
      // Where the body may go: the road (ShiftLimits), widened to the reference's own shift
      // (an overtaking manoeuvre takes the reference into the neighbouring lane).
      const double right = std::min(road_right + hw, o), left = std::max(road_left - hw, o);
      return near(c) || c < right - margin || c > left + margin;
    };
    if (x.s_lo - front > s_ego) return near_at(x.s_lo - front);
    if (x.s_lo > s_ego) return near_at(x.s_lo) || (s_ego <= s0 && near(reach.BodyNow(x.s_lo)));
    return near(reach.Clamp(s_ego, o));
  };
  auto corridor_of = [&](const ObservedObject& o) {
    const bool passing = overtake != nullptr && overtake->active && o.id == overtake->id;
    return passing ? hw + overtake->clearance : corridor;
  };

  // A pedestrian walking ahead along the ego's corridor (in it at every stage, moving along the
  // path) is followed like a leader: a stop where it is now would be predicted anew each step
  // while the ego creeps on behind it, and the MPC, told the car stops, would not correct its
  // heading. Any other pedestrian whose predicted footprint enters the corridor ahead sets a
  // stop point before it.
  //
  // Neither holds for a pedestrian walking toward the ego (against the path, within 45° of it)
  // that it can pass beside: its predicted footprints, over the whole horizon, stay on one side
  // of a lateral position that the rear axle can reach where the front gets to them
  // (LateralReach) and the body may take there (ShiftLimits), with the corridor's half-width to
  // spare. The tube (object selector) keeps the ego clear of it, and the ego passes it at no
  // more than pedestrian_pass_speed. SUMO's pedestrians on a carriageway without sidewalk walk
  // along the lane edge and ignore cars: stopping for one coming head-on only had it walk into
  // the standing ego (city suite, braunschweig_011).
  auto passable = [&](size_t i) {
    // Toward the ego along the path: against it at ≥ kWalkingAlong and within 45° of it.
    const double along = path.Along(ext[i][0].s_mid(), objects[i].velocity);
    if (along > -kWalkingAlong || objects[i].velocity.squaredNorm() > 2.0 * along * along) return false;
    double e_lo = std::numeric_limits<double>::infinity(), e_hi = -e_lo, s_near = e_lo;
    for (const PathExtent& x : ext[i]) {
      if (!x.valid) continue;
      e_lo = std::min(e_lo, x.e_lo);
      e_hi = std::max(e_hi, x.e_hi);
      s_near = std::min(s_near, x.s_lo);
    }
    if (!(e_lo <= e_hi)) return false;
    const double s_meet = std::max(s0, s_near - front);
    const auto [band_lo, band_hi] = reach.At(s_meet);
    const auto [road_right, road_left] = ShiftLimits(path.SampleAt(s_meet + front), settings);
    const double lo = std::max(band_lo, road_right + hw), hi = std::min(band_hi, road_left - hw);
    return std::max(lo, e_hi + corridor) <= hi + kPassSlack || lo - kPassSlack <= std::min(hi, e_lo - corridor);
  };
  std::vector<bool> walks_ahead(objects.size(), false), passed_beside(objects.size(), false);
  for (size_t i = 0; i < objects.size(); ++i) {
    const ObservedObject& o = objects[i];
    if (o.object_class != ObjectClass::kPedestrian || o.is_static) continue;
    passed_beside[i] = ext[i][0].valid && passable(i);
    if (passed_beside[i]) continue;
    bool along = true;
    for (int k = 0; k <= N && along; ++k) {
      const PathExtent& x = ext[i][k];
      along = in_corridor(x, s0, corridor) && x.s_lo - front > s0 &&
              path.Along(x.s_mid(), o.velocity) > kWalkingAlong;
    }
    walks_ahead[i] = along;
  }
  double s_stop = stop_at;
  double s_pass = std::numeric_limits<double>::infinity();  // where the front reaches a pedestrian passed beside
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].object_class != ObjectClass::kPedestrian || walks_ahead[i]) continue;
    for (int k = 0; k <= N; ++k) {
      const PathExtent& x = ext[i][k];
      if (!x.valid || x.s_lo > s0 + settings.static_lookahead) continue;
      if (!passed_beside[i]) {
        if (in_corridor(x, s0, corridor) && x.s_hi >= s0) {
          s_stop = std::min(s_stop, x.s_lo - settings.pedestrian_gap - front);
        }
        continue;
      }
      // Passed beside: slow from where the front reaches it till the body is past, while it is
      // in the corridor about the reference (the ego's own swerve round it does not count).
      const double o = shift.Offset(x.s_mid());
      if (x.s_hi >= s0 - ego.rear_overhang && x.e_hi - o > -corridor && x.e_lo - o < corridor) {
        s_pass = std::min(s_pass, x.s_lo - front);
      }
    }
  }
  // Lane changes: the ego waits before the next transition it has not begun while the target
  // lane has no acceptable gap, if it can still stop there comfortably (else it is committed).
  if (const PathLaneChange* lc = path.NextLaneChange(s0); lc != nullptr && s0 < lc->s_begin) {
    const bool can_stop = speed * speed / (2.0 * b) <= lc->s_begin - s0 + 0.5;
    if (can_stop && LaneChangeRefused(path, *lc, settings, ego, horizon, objects, s0, speed)) {
      s_stop = std::min(s_stop, lc->s_begin);
    }
  }
  if (safety_cap != nullptr) {
    const double cruise = std::min(settings.target_speed, path.PieceAt(s0).speed_limit);
    s_stop = std::min(s_stop, PinchYieldStop(path, settings, ego, objects, ext, shift, s0, speed, cruise));
  }
  // Leaders: any other object in the corridor ahead at stage k.
  auto leader_limit = [&](int k, double s_k) {
    double v_max = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < objects.size(); ++i) {
      const ObservedObject& o = objects[i];
      if (o.object_class == ObjectClass::kPedestrian && !walks_ahead[i]) continue;
      const PathExtent& x = ext[i][k];
      if (!in_corridor(x, s_k, corridor_of(o)) || x.s_hi <= s_k || x.s_lo > s_k + settings.static_lookahead) continue;
      double v_l = 0.0;
      if (!o.is_static) v_l = std::max(0.0, path.Along(x.s_mid(), o.velocity));
      const double gap = x.s_lo - (s_k + front);
      const double D = std::max(0.0, gap - settings.standstill_gap + v_l * v_l / (2.0 * b));
      const double bT = b * settings.time_gap;
      v_max = std::min(v_max, -bT + std::sqrt(bT * bT + 2.0 * b * D));
    }
    return v_max;
  };

  SpeedPlan plan;
  plan.s.resize(N + 1);
  plan.v.resize(N + 1);
  double s = s0, v_prev = speed;
  double mismatch = limit.CurvatureMismatch(s0, ego_kappa);  // closes at η u_max per second
  for (int k = 0; k <= N; ++k) {
    plan.s[k] = s;
    double allow = std::min({limit.At(s), leader_limit(k, s), limit.CatchUp(mismatch)});
    mismatch = std::max(0.0, mismatch - limit.catch_up_rate() * Ts);
    if (std::isfinite(s_stop)) allow = std::min(allow, std::sqrt(2.0 * b * std::max(0.0, s_stop - s)));
    if (std::isfinite(s_pass)) {
      const double v_pass = settings.pedestrian_pass_speed;
      allow = std::min(allow, std::sqrt(v_pass * v_pass + 2.0 * b * std::max(0.0, s_pass - s)));
    }
    if (safety_cap != nullptr) allow = std::min(allow, safety_cap->At(s, b));
    double vk = std::min(v_prev + settings.max_accel * Ts, allow);
    vk = std::max({vk, v_prev - settings.emergency_decel * Ts, 0.0});
    plan.v[k] = vk;
    v_prev = vk;
    s += vk * Ts;
  }
  return plan;
}

}  // namespace clearance::sim
