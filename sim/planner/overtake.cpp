#include "overtake.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lane_change.h"
#include "planner_settings.h"
#include "validation.h"

namespace clearance::sim {
namespace {

// The shift aims this much beyond the clearance: the MPC tracks its reference to a few
// centimetres, and the clearance is a minimum.
constexpr double kTrackingAllowance = 0.05;

// The extent of `o` searched in [lo, hi], kept only if it lies beside the path there (outside
// the window the projection sticks to the window's end).
PathExtent BesideExtent(const RoutePath& path, const ObservedObject& o, double lo, double hi) {
  PathExtent x = FootprintExtent(path, o.box, lo, hi);
  if (!x.valid) return x;
  const ReferencePose at = path.At(x.s_mid());
  const double along = (o.box.x - at.x) * std::cos(at.theta) + (o.box.y - at.y) * std::sin(at.theta);
  if (std::abs(along) > 0.5 * o.box.length + 1.0) x.valid = false;
  return x;
}

}  // namespace

void OvertakeSettings::Validate(const std::string& where) const {
  RequireNonNegative(cyclist_clearance, where + ".cyclist_clearance");
  RequireNonNegative(vehicle_clearance, where + ".vehicle_clearance");
  RequirePositive(min_speed_gain, where + ".min_speed_gain");
  RequireNonNegative(min_object_speed, where + ".min_object_speed");
  RequirePositive(lookahead, where + ".lookahead");
  RequireNonNegative(longitudinal_gap, where + ".longitudinal_gap");
  RequirePositive(lateral_accel, where + ".lateral_accel");
  RequireNonNegative(oncoming_time_margin, where + ".oncoming_time_margin");
  RequirePositive(sight_distance, where + ".sight_distance");
}

double OvertakeManoeuvre::Offset(double s) const {
  if (!active || s <= ramp_in || s >= full_to + ramp_out) return 0.0;
  if (s < full_from) return shift * LaneChangeBlend((s - ramp_in) / (full_from - ramp_in));
  if (s <= full_to) return shift;
  return shift * (1.0 - LaneChangeBlend((s - full_to) / ramp_out));
}

struct OvertakeDecision::Candidate {
  std::string id;
  PathExtent x;
  double speed = 0.0;      ///< along the path [m/s]
  double clearance = 0.0;  ///< the class's least lateral gap [m]
};

// The manoeuvre past candidate c, if the road allows it there.
bool OvertakeDecision::Plan(const RoutePath& path, const PlannerSettings& settings, const EgoFootprint& ego,
                            double side, const Candidate& c, double s0, double cruise, OvertakeManoeuvre* m) const {
  const OvertakeSettings& o = settings.overtake;
  const double hw = 0.5 * ego.width;
  const double gap = c.clearance + kTrackingAllowance;
  const double A = side < 0 ? std::min(0.0, c.x.e_lo - gap - hw) : std::max(0.0, c.x.e_hi + gap + hw);
  if (std::abs(A) < 0.05) return false;
  LaneChangeSettings shape = settings.lane_change;
  shape.lateral_accel = o.lateral_accel;
  const double ramp = LaneChangeLength(A, cruise, shape);
  const double start = id_.empty() ? s0 : start_;
  OvertakeManoeuvre r;
  r.active = true;
  r.id = c.id;
  r.shift = A;
  r.clearance = c.clearance;
  // The ramp in is never shorter than at the cruise speed (the ego accelerates on it from
  // behind the road user); while the shift is not yet enough there, the road user is still in
  // the ego's corridor and the speed rule keeps the ego behind it.
  r.full_from = c.x.s_lo - ego.front() - o.longitudinal_gap;
  r.ramp_in = std::max(start, r.full_from - ramp);
  r.full_from = std::max(r.full_from, r.ramp_in + ramp);
  const double dv = std::max(0.5, cruise - c.speed);
  const double t_passed = std::max(0.0, (c.x.s_hi + o.longitudinal_gap - (s0 - ego.rear_overhang)) / dv);
  r.full_to = std::max(r.full_from, s0 + cruise * t_passed);
  r.ramp_out = ramp;
  // The road: a car lane on that side wide enough for the body, no junction, no lane change.
  const double end = r.full_to + r.ramp_out + ego.front();
  if (end > path.length()) return false;
  for (int i = path.SampleIndex(s0); i <= path.SampleIndex(end); ++i) {
    const PathSample& p = path.samples()[i];
    const Beyond b = side > 0 ? p.left_beyond : p.right_beyond;
    if (b != Beyond::kDrivable || p.junction_distance < 5.0) return false;
    const double off = r.Offset(p.s);
    if (side > 0 ? off + hw > p.left_far : off - hw < p.right_far) return false;
  }
  for (const PathLaneChange& lc : path.lane_changes()) {
    if (lc.s_end > r.ramp_in && lc.s_begin < end) return false;
  }
  *m = r;
  return true;
}

// The neighbouring lane is free for manoeuvre m (see overtake.h).
bool OvertakeDecision::Free(const RoutePath& path, const PlannerSettings& settings, const EgoFootprint& ego,
                            double side, const std::vector<ObservedObject>& objects, const std::string& except,
                            const OvertakeManoeuvre& m, double s0, double cruise) const {
  const OvertakeSettings& o = settings.overtake;
  // The ego's body leaves the neighbouring lane when the shift has fallen to (lane edge − half
  // width): from there on the manoeuvre no longer needs that lane.
  const PathSample& beside = path.SampleAt(0.5 * (m.full_from + m.full_to));
  const double edge = m.shift > 0.0 ? beside.left_edge : -beside.right_edge;
  const double r_out = std::clamp((edge - 0.5 * ego.width) / std::abs(m.shift), 0.0, 1.0);
  double lo = 0.0, hi = 1.0;  // 1 − w(τ) = r_out
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (1.0 - LaneChangeBlend(mid) > r_out ? lo : hi) = mid;
  }
  const double back = m.full_to + hi * m.ramp_out;          // rear axle when the body is back
  const double end = back + ego.front();                    // ... and its front then
  const double t_end = std::max(0.0, (back - s0) / std::max(cruise, 0.5));
  const double horizon_t = t_end + o.oncoming_time_margin;
  const double seen_to = s0 + ego.front() + o.sight_distance;
  // An unseen oncoming vehicle just beyond sight, at the limit of the lane.
  double v_limit = 0.0;
  for (int i = path.SampleIndex(s0); i <= path.SampleIndex(std::min(end, path.total_length())); ++i) {
    v_limit = std::max(v_limit, path.pieces()[path.samples()[i].piece].speed_limit);
  }
  if (seen_to - v_limit * horizon_t < end) return false;
  const double ego_rear = s0 - ego.rear_overhang;
  for (const ObservedObject& ob : objects) {
    if (ob.id == except) continue;
    const PathExtent x = BesideExtent(path, ob, std::max(0.0, s0 - 60.0), std::min(path.total_length(), seen_to));
    if (!x.valid) continue;
    const PathSample& p = path.SampleAt(x.s_mid());
    const double lo = side > 0 ? p.left_edge : p.right_far, hi = side > 0 ? p.left_far : p.right_edge;
    if (!(x.e_hi > lo && x.e_lo < hi)) continue;  // not in the neighbouring lane
    const double v = ob.is_static ? 0.0 : path.Along(x.s_mid(), ob.velocity);
    // Anything still beside or just behind the ego keeps the tube out of that lane (tube_builder.h).
    if (x.s_hi >= ego_rear - settings.tube.reach_free_distance && x.s_lo <= s0 + ego.front() +
                                                                            settings.tube.reach_free_distance) {
      return false;
    }
    if (v < -0.5) {  // oncoming: still beyond the manoeuvre's end when it is over, plus the margin
      if (x.s_hi < ego_rear) continue;  // gone by
      if (x.s_lo + v * horizon_t < end) return false;
    } else if (x.s_hi < ego_rear) {  // same direction, behind: the lane change gap rule
      if (ego_rear - x.s_hi < LaneChangeRequiredGap(v, cruise, settings.max_decel, settings.lane_change)) return false;
    } else if (x.s_lo < end + 10.0) {  // same direction or parked, beside or ahead within the manoeuvre
      return false;
    }
  }
  return true;
}

OvertakeManoeuvre OvertakeDecision::Update(const RoutePath& path, const PlannerSettings& settings,
                                           const EgoFootprint& ego, double kerb_sign,
                                           const std::vector<ObservedObject>& objects,
                                           const std::vector<std::vector<PathExtent>>& extents, double s0,
                                           double cruise) {
  const OvertakeSettings& o = settings.overtake;
  auto reset = [&] {
    id_.clear();
    committed_ = returning_ = false;
    last_ = OvertakeManoeuvre{};
    return last_;
  };
  if (!o.enabled) return reset();
  const double side = -kerb_sign;  // pass on the centre side
  auto describe = [&](size_t i, Candidate* c) {
    const ObservedObject& ob = objects[i];
    if (ob.is_static || ob.object_class == ObjectClass::kPedestrian || ob.object_class == ObjectClass::kStatic) {
      return false;
    }
    const PathExtent& x = extents[i][0];
    if (!x.valid) return false;
    c->id = ob.id;
    c->x = x;
    c->speed = path.Along(x.s_mid(), ob.velocity);
    c->clearance = ob.object_class == ObjectClass::kCyclist ? o.cyclist_clearance : o.vehicle_clearance;
    return true;
  };

  // A manoeuvre under way.
  if (!id_.empty()) {
    if (returning_) {
      if (s0 > last_.full_to + last_.ramp_out) return reset();
      return last_;
    }
    Candidate c;
    bool found = false;
    for (size_t i = 0; i < objects.size() && !found; ++i) {
      if (objects[i].id == id_) found = describe(i, &c);
    }
    OvertakeManoeuvre m;
    const bool passed = !found || s0 - ego.rear_overhang >= c.x.s_hi + o.longitudinal_gap;
    if (!passed && !committed_ && s0 + ego.front() >= c.x.s_lo) committed_ = true;
    const bool planned = !passed && Plan(path, settings, ego, side, c, s0, cruise, &m);
    const bool go_on = planned && (committed_ || Free(path, settings, ego, side, objects, id_, m, s0, cruise));
    if (go_on) {
      last_ = m;
      return last_;
    }
    // Passed, lost, or (before it is alongside) no longer free: return from where the ego is.
    const double now = last_.Offset(s0);
    if (std::abs(now) < 1e-3 && s0 <= last_.ramp_in) return reset();
    returning_ = true;
    if (passed) {
      last_.full_to = std::max(last_.full_to, s0);  // keep the planned return if it is still ahead
      if (last_.full_from > last_.full_to) last_.full_from = last_.full_to;
    } else {  // abort: hold the present shift and return over a ramp from here
      last_.shift = now;
      last_.ramp_in = last_.full_from = s0 - 1e-3;
      last_.full_to = s0;
    }
    return last_;
  }

  // A new one: the nearest slow road user ahead in the ego's lane.
  const Candidate* best = nullptr;
  std::vector<Candidate> cands(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    Candidate& c = cands[i];
    if (!describe(i, &c)) continue;
    const double ahead = c.x.s_lo - (s0 + ego.front());
    if (ahead < 0.0 || ahead > o.lookahead) continue;
    if (c.speed < o.min_object_speed || c.speed > cruise - o.min_speed_gain) continue;
    const PathSample& p = path.SampleAt(c.x.s_mid());
    const double e_c = 0.5 * (c.x.e_lo + c.x.e_hi);
    if (e_c < p.right_edge || e_c > p.left_edge) continue;  // not in the ego's lane
    if (best == nullptr || c.x.s_lo < best->x.s_lo) best = &c;
  }
  if (best == nullptr) return reset();
  OvertakeManoeuvre m;
  if (!Plan(path, settings, ego, side, *best, s0, cruise, &m)) return reset();
  if (!Free(path, settings, ego, side, objects, best->id, m, s0, cruise)) return reset();
  id_ = best->id;
  start_ = s0;
  committed_ = returning_ = false;
  last_ = m;
  return last_;
}

}  // namespace clearance::sim
