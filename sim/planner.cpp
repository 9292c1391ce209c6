#include "planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "input_error.h"
#include "object_selector.h"
#include "tube_builder.h"

namespace clearance::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

void RequireFinite(double v, const std::string& name) {
  if (!std::isfinite(v)) throw InputError(fmt::format("{}: must be finite, got {}", name, v));
}
void RequirePositive(double v, const std::string& name) {
  if (!std::isfinite(v) || v <= 0.0) throw InputError(fmt::format("{}: must be > 0, got {}", name, v));
}
void RequireNonNegative(double v, const std::string& name) {
  if (!std::isfinite(v) || v < 0.0) throw InputError(fmt::format("{}: must be >= 0, got {}", name, v));
}

/// An object's footprint in path coordinates: arc length and lateral offset (+ left) ranges.
struct PathExtent {
  bool valid = false;
  double s_lo = 0.0, s_hi = 0.0, e_lo = 0.0, e_hi = 0.0;
  double s_mid() const { return 0.5 * (s_lo + s_hi); }
};

/// Half-cosine ramp 0 → 1 over [a, b].
double Ramp(double s, double a, double b) {
  if (s <= a) return 0.0;
  if (s >= b) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * (s - a) / (b - a)));
}

}  // namespace

void PlannerSettings::Validate(const std::string& where) const {
  RequirePositive(target_speed, where + ".target_speed");
  RequirePositive(max_accel, where + ".max_accel");
  RequirePositive(max_decel, where + ".max_decel");
  RequirePositive(emergency_decel, where + ".emergency_decel");
  if (emergency_decel < max_decel) {
    throw InputError(fmt::format("{}.emergency_decel: {} is below {}.max_decel {} (inverted)", where,
                                 emergency_decel, where, max_decel));
  }
  RequirePositive(max_lateral_accel, where + ".max_lateral_accel");
  RequireNonNegative(oncoming_reach, where + ".oncoming_reach");
  RequireNonNegative(object_margin, where + ".object_margin");
  RequireNonNegative(reach_free_distance, where + ".reach_free_distance");
  RequireNonNegative(junction_tube, where + ".junction_tube");
  RequireNonNegative(junction_taper, where + ".junction_taper");
  RequireNonNegative(static_obstacle_clearance, where + ".static_obstacle_clearance");
  RequireNonNegative(max_reference_shift, where + ".max_reference_shift");
  RequireNonNegative(shift_ramp_time, where + ".shift_ramp_time");
  RequirePositive(min_shift_ramp, where + ".min_shift_ramp");
  RequireNonNegative(static_lookahead, where + ".static_lookahead");
  RequireNonNegative(time_gap, where + ".time_gap");
  RequireNonNegative(standstill_gap, where + ".standstill_gap");
  RequireNonNegative(pedestrian_gap, where + ".pedestrian_gap");
  RequireNonNegative(corridor_margin, where + ".corridor_margin");
  path.Validate(where + ".path");
}

struct Planner::Impl {
  PlannerSettings settings;
  EgoFootprint ego;
  Horizon horizon;
  RoutePath path;
  Polyline centreline;
  std::vector<double> v_path;  ///< per sample: allowed speed incl. braking for curves ahead
  bool have_s = false;
  double last_s = 0.0;

  Impl(const RoadModel& r, const std::vector<std::string>& route, const PlannerSettings& s,
       const EgoFootprint& e, const Horizon& h)
      : settings(s), ego(e), horizon(h), path(r, route, s.path), centreline(path.Centreline()) {
    const auto& smp = path.samples();
    const int n = static_cast<int>(smp.size());
    v_path.resize(n);
    for (int i = 0; i < n; ++i) {
      double v = std::min(settings.target_speed, path.pieces()[smp[i].piece].speed_limit);
      if (std::abs(smp[i].kappa) > 1e-9) v = std::min(v, std::sqrt(settings.max_lateral_accel / std::abs(smp[i].kappa)));
      v_path[i] = v;
    }
    for (int i = n - 2; i >= 0; --i) {
      const double ds = smp[i + 1].s - smp[i].s;
      v_path[i] = std::min(v_path[i], std::sqrt(v_path[i + 1] * v_path[i + 1] + 2.0 * settings.max_decel * ds));
    }
  }

  double VPath(double s) const {
    const auto& smp = path.samples();
    const int i = path.SampleIndex(s);
    // Interpolate toward the neighbour on the other side of s (monotone enough for a limit).
    const int j = (smp[i].s <= s) ? std::min(i + 1, static_cast<int>(smp.size()) - 1) : std::max(i - 1, 0);
    if (i == j || smp[j].s == smp[i].s) return v_path[i];
    const double t = std::clamp((s - smp[i].s) / (smp[j].s - smp[i].s), 0.0, 1.0);
    return v_path[i] + t * (v_path[j] - v_path[i]);
  }

  double ProjectEgo(const Point& p, double speed) {
    double s;
    if (have_s) {
      s = path.Project(p, last_s - 10.0, last_s + 10.0 + 2.0 * speed);
      if (std::abs(path.Lateral(p, s)) > 5.0) s = path.Project(p);  // jumped: search everywhere
    } else {
      s = path.Project(p);
    }
    have_s = true;
    last_s = s;
    return s;
  }

  PathExtent Extent(const OrientedBox& b, double s_lo, double s_hi) const {
    PathExtent out;
    const Point c(b.x, b.y);
    const double sc = path.Project(c, s_lo, s_hi);
    const double reach = 0.5 * std::hypot(b.length, b.width) + 1.0;
    if (std::abs(path.Lateral(c, sc)) > 15.0 + reach) return out;  // far off the path
    const double ch = std::cos(b.heading), sh = std::sin(b.heading);
    out.s_lo = out.e_lo = std::numeric_limits<double>::infinity();
    out.s_hi = out.e_hi = -std::numeric_limits<double>::infinity();
    for (const double fl : {-0.5, 0.5}) {
      for (const double fw : {-0.5, 0.5}) {
        const Point q(b.x + fl * b.length * ch - fw * b.width * sh, b.y + fl * b.length * sh + fw * b.width * ch);
        const double s = path.Project(q, sc - reach, sc + reach);
        const double e = path.Lateral(q, s);
        out.s_lo = std::min(out.s_lo, s);
        out.s_hi = std::max(out.s_hi, s);
        out.e_lo = std::min(out.e_lo, e);
        out.e_hi = std::max(out.e_hi, e);
      }
    }
    // A footprint beyond either end of the path projects onto the end point: not on the path.
    out.valid = out.s_hi > 1e-6 && out.s_lo < path.total_length() - 1e-6;
    return out;
  }

  /// Where the ego body may go for a shift of the reference at a sample (e, + left): as far as
  /// the tube could ever reach there (lane edge, + oncoming_reach into a car lane, over a bike
  /// lane if allowed), so that a shifted reference is inside the tube while the reach is free.
  std::pair<double, double> ShiftLimits(const PathSample& p) const {
    auto limit = [&](Beyond b, double edge, double far, double side) {
      if (b == Beyond::kBikeLane && settings.allow_bike_lane) return far;
      if (b == Beyond::kDrivable) return side > 0 ? std::min(far, edge + settings.oncoming_reach)
                                                  : std::max(far, edge - settings.oncoming_reach);
      return edge;
    };
    return {limit(p.right_beyond, p.right_edge, p.right_far, -1.0),
            limit(p.left_beyond, p.left_edge, p.left_far, 1.0)};
  }

  PlannerOutput Plan(const PlannerInput& in);
};

Planner::Planner(const RoadModel& road, std::vector<std::string> route, const PlannerSettings& settings,
                 const EgoFootprint& ego, const Horizon& horizon)
    : impl_(nullptr) {
  settings.Validate("planner");
  if (horizon.N < 1) throw InputError(fmt::format("horizon.N: must be >= 1, got {}", horizon.N));
  RequirePositive(horizon.Ts, "horizon.Ts");
  RequirePositive(ego.length, "ego.length");
  RequirePositive(ego.width, "ego.width");
  RequireNonNegative(ego.rear_overhang, "ego.rear_overhang");
  if (ego.rear_overhang >= ego.length) {
    throw InputError(fmt::format("ego.rear_overhang: {} must be shorter than ego.length {}", ego.rear_overhang,
                                 ego.length));
  }
  impl_ = new Impl(road, route, settings, ego, horizon);
}

Planner::~Planner() { delete impl_; }

const Polyline& Planner::route_centreline() const { return impl_->centreline; }
const RoutePath& Planner::path() const { return impl_->path; }

PlannerOutput Planner::Plan(const PlannerInput& input) { return impl_->Plan(input); }

PlannerOutput Planner::Impl::Plan(const PlannerInput& in) {
  const int N = horizon.N;
  const double Ts = horizon.Ts;
  for (int i = 0; i < kStateSize; ++i) RequireFinite(in.ego(i), fmt::format("planner input ego[{}]", i));
  RequireNonNegative(in.speed, "planner input speed");
  for (size_t i = 0; i < in.objects.size(); ++i) {
    const TrackedObject& o = in.objects[i];
    if (static_cast<int>(o.prediction.size()) != N + 1) {
      throw InputError(fmt::format("objects[{}] ('{}').prediction: needs N+1 = {} footprints, has {}", i, o.id,
                                   N + 1, o.prediction.size()));
    }
    for (size_t k = 0; k < o.prediction.size(); ++k) {
      const OrientedBox& b = o.prediction[k];
      if (!std::isfinite(b.x) || !std::isfinite(b.y) || !std::isfinite(b.heading) || !(b.length >= 0.0) ||
          !(b.width >= 0.0) || !std::isfinite(b.length) || !std::isfinite(b.width)) {
        throw InputError(fmt::format("objects[{}] ('{}').prediction[{}]: non-finite or negative footprint", i,
                                     o.id, k));
      }
    }
  }

  const double hw = 0.5 * ego.width;
  const double front = ego.front();
  const double b = settings.max_decel;
  const double s0 = ProjectEgo(Point(in.ego(kX), in.ego(kY)), in.speed);
  const double v_max = std::max({settings.target_speed, in.speed}) + settings.max_accel * N * Ts;
  const double horizon_reach = v_max * N * Ts;
  const double ramp = std::max(settings.min_shift_ramp, settings.target_speed * settings.shift_ramp_time);

  // Every object's footprints in path coordinates, stage by stage.
  const double win_lo = s0 - 30.0;
  const double win_hi = s0 + std::max(horizon_reach, settings.static_lookahead) + 30.0;
  std::vector<std::vector<PathExtent>> ext(in.objects.size());
  for (size_t i = 0; i < in.objects.size(); ++i) {
    const TrackedObject& o = in.objects[i];
    ext[i].resize(N + 1);
    if (std::hypot(o.box.x - in.ego(kX), o.box.y - in.ego(kY)) > win_hi - s0 + 50.0) continue;  // far away
    for (int k = 0; k <= N; ++k) {
      // Footprints move little from stage to stage: search near the previous one when it was found.
      const PathExtent& prev = k > 0 ? ext[i][k - 1] : PathExtent{};
      ext[i][k] = prev.valid ? Extent(o.prediction[k], std::max(win_lo, prev.s_mid() - 15.0),
                                      std::min(win_hi, prev.s_mid() + 15.0))
                             : Extent(o.prediction[k], win_lo, win_hi);
    }
  }

  // Lateral shift of the reference around intruding static objects, on the samples the
  // horizon can reach. Each object contributes A·r(s): r a plateau over the arc lengths where
  // the ego overlaps it longitudinally, with cosine ramps of length `ramp` on both sides.
  const auto& smp = path.samples();
  const int i_lo = std::max(0, path.SampleIndex(s0 - 5.0) - 2);
  const int i_hi = std::min(static_cast<int>(smp.size()) - 1, path.SampleIndex(s0 + horizon_reach + 5.0) + 2);
  const int m = i_hi - i_lo + 1;
  std::vector<double> neg(m, 0.0), pos(m, 0.0);
  for (size_t i = 0; i < in.objects.size(); ++i) {
    const PathExtent& x = ext[i][0];
    if (!in.objects[i].is_static || !x.valid) continue;
    if (x.s_hi < s0 - 50.0 || x.s_lo > s0 + settings.static_lookahead) continue;
    const double c = settings.static_obstacle_clearance;
    const bool left = x.e_lo + x.e_hi >= 0.0;
    double A = left ? std::min(0.0, x.e_lo - c - hw) : std::max(0.0, x.e_hi + c + hw);
    if (A == 0.0) continue;
    const double p0 = x.s_lo - front, p1 = x.s_hi + ego.rear_overhang;
    // Keep the ego body on the road over the plateau.
    double lo = -settings.max_reference_shift, hi = settings.max_reference_shift;
    for (int j = path.SampleIndex(p0); j <= path.SampleIndex(p1); ++j) {
      const auto [r, l] = ShiftLimits(smp[j]);
      lo = std::max(lo, r + hw);
      hi = std::min(hi, l - hw);
    }
    if (lo > hi) continue;  // no room at all: the speed rule stops behind it
    const double clamped = std::clamp(A, lo, hi);
    if (clamped * A <= 0.0) continue;  // the road forbids any shift this way
    A = clamped;
    for (int j = 0; j < m; ++j) {
      const double s = smp[i_lo + j].s;
      const double r = std::min(Ramp(s, p0 - ramp, p0), 1.0 - Ramp(s, p1, p1 + ramp));
      if (A < 0.0) neg[j] = std::min(neg[j], A * r);
      if (A > 0.0) pos[j] = std::max(pos[j], A * r);
    }
  }
  std::vector<double> off(m), d1(m, 0.0), d2(m, 0.0), dk(m, 0.0);
  for (int j = 0; j < m; ++j) off[j] = neg[j] + pos[j];
  for (int j = 1; j + 1 < m; ++j) {
    const double h1 = smp[i_lo + j].s - smp[i_lo + j - 1].s, h2 = smp[i_lo + j + 1].s - smp[i_lo + j].s;
    d1[j] = (off[j + 1] - off[j - 1]) / (h1 + h2);
    d2[j] = 2.0 * ((off[j + 1] - off[j]) / h2 - (off[j] - off[j - 1]) / h1) / (h1 + h2);
    dk[j] = (smp[i_lo + j + 1].kappa - smp[i_lo + j - 1].kappa) / (h1 + h2);
  }
  auto interp = [&](const std::vector<double>& a, double s) {
    if (m == 1) return a[0];
    const auto it = std::upper_bound(smp.begin() + i_lo, smp.begin() + i_hi + 1, s,
                                     [](double v, const PathSample& p) { return v < p.s; });
    const int j = std::clamp(static_cast<int>(it - (smp.begin() + i_lo)) - 1, 0, m - 2);
    const double len = smp[i_lo + j + 1].s - smp[i_lo + j].s;
    const double t = len > 0.0 ? std::clamp((s - smp[i_lo + j].s) / len, 0.0, 1.0) : 0.0;
    return a[j] + t * (a[j + 1] - a[j]);
  };

  // Speed rule: stop point before pedestrians whose predicted footprints enter the ego's
  // swept corridor ahead.
  const double corridor = hw + settings.corridor_margin;
  auto in_corridor = [&](const PathExtent& x) {
    if (!x.valid) return false;
    const double o = interp(off, x.s_mid());
    return x.e_hi - o > -corridor && x.e_lo - o < corridor;
  };
  double s_stop = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < in.objects.size(); ++i) {
    if (in.objects[i].object_class != ObjectClass::kPedestrian) continue;
    for (int k = 0; k <= N; ++k) {
      const PathExtent& x = ext[i][k];
      if (!in_corridor(x) || x.s_hi < s0 || x.s_lo > s0 + settings.static_lookahead) continue;
      s_stop = std::min(s_stop, x.s_lo - settings.pedestrian_gap - front);
    }
  }
  // Leaders: any other object in the corridor ahead at stage k, Gipps-type safe speed
  //   v ≤ −bT + sqrt(b²T² + 2b·max(0, gap − standstill_gap + v_l²/(2b))).
  auto leader_limit = [&](int k, double s_k) {
    double limit = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < in.objects.size(); ++i) {
      const TrackedObject& o = in.objects[i];
      if (o.object_class == ObjectClass::kPedestrian) continue;
      const PathExtent& x = ext[i][k];
      if (!in_corridor(x) || x.s_hi <= s_k || x.s_lo > s_k + settings.static_lookahead) continue;
      double v_l = 0.0;
      if (!o.is_static) {
        const double th = path.At(x.s_mid()).theta;
        v_l = std::max(0.0, o.velocity.x() * std::cos(th) + o.velocity.y() * std::sin(th));
      }
      const double gap = x.s_lo - (s_k + front);
      const double D = std::max(0.0, gap - settings.standstill_gap + v_l * v_l / (2.0 * b));
      const double bT = b * settings.time_gap;
      limit = std::min(limit, -bT + std::sqrt(bT * bT + 2.0 * b * D));
    }
    return limit;
  };

  // Speed profile and stage arc lengths.
  PlannerOutput out;
  out.s = s0;
  out.stage_s.resize(N + 1);
  std::vector<double> v(N + 1);
  double s = s0, v_prev = in.speed;
  for (int k = 0; k <= N; ++k) {
    out.stage_s[k] = s;
    double allow = std::min(VPath(s), leader_limit(k, s));
    if (std::isfinite(s_stop)) allow = std::min(allow, std::sqrt(2.0 * b * std::max(0.0, s_stop - s)));
    double vk = std::min(v_prev + settings.max_accel * Ts, allow);
    vk = std::max({vk, v_prev - settings.emergency_decel * Ts, 0.0});
    v[k] = vk;
    v_prev = vk;
    s += vk * Ts;
  }

  // References (the shifted path) and the road per stage.
  std::vector<ReferencePose> refs(N + 1);
  std::vector<StageRoad> roads(N + 1);
  out.shift.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    const double sk = out.stage_s[k];
    const ReferencePose base = path.At(sk);
    const double o = interp(off, sk), o1 = interp(d1, sk), o2 = interp(d2, sk), k1 = interp(dk, sk);
    const double kap = base.kappa;
    const double a = 1.0 - kap * o;
    ReferencePose r;
    r.x = base.x - o * std::sin(base.theta);
    r.y = base.y + o * std::cos(base.theta);
    r.theta = WrapAngle(base.theta + std::atan2(o1, a));
    // Curvature of p(s) + o(s) n(s):  (κ a² + a o'' + o'(κ' o + 2 κ o')) / (a² + o'²)^{3/2}.
    const double num = kap * a * a + a * o2 + o1 * (k1 * o + 2.0 * kap * o1);
    r.kappa = std::clamp(num / std::pow(a * a + o1 * o1, 1.5), -settings.path.max_curvature,
                         settings.path.max_curvature);
    refs[k] = r;
    out.shift[k] = o;

    const PathSample& p = path.SampleAt(sk);
    StageRoad rd;
    rd.left_edge = p.left_edge - o;
    rd.right_edge = p.right_edge - o;
    rd.left_reach = rd.left_strip = rd.left_edge;
    rd.right_reach = rd.right_strip = rd.right_edge;
    if (p.left_beyond == Beyond::kBikeLane && settings.allow_bike_lane) {
      rd.left_edge = rd.left_reach = rd.left_strip = p.left_far - o;
    } else if (p.left_beyond == Beyond::kDrivable) {
      rd.left_strip = p.left_far - o;
      rd.left_reach = std::min(rd.left_strip, rd.left_edge + settings.oncoming_reach);
    }
    if (p.right_beyond == Beyond::kBikeLane && settings.allow_bike_lane) {
      rd.right_edge = rd.right_reach = rd.right_strip = p.right_far - o;
    } else if (p.right_beyond == Beyond::kDrivable) {
      rd.right_strip = p.right_far - o;
      rd.right_reach = std::max(rd.right_strip, rd.right_edge - settings.oncoming_reach);
    }
    rd.junction_weight = JunctionWeight(p.junction_distance, settings.junction_taper);
    roads[k] = rd;
  }

  std::vector<PredictedObject> predicted;
  predicted.reserve(in.objects.size());
  for (const TrackedObject& o : in.objects) predicted.push_back({o.id, o.object_class, o.prediction});
  TubeSettings ts;
  ts.object_margin = settings.object_margin;
  ts.junction_tube = settings.junction_tube;
  ts.reach_free_distance = settings.reach_free_distance;
  const std::vector<TubeBounds> tube = BuildTube(refs, roads, ego, predicted, ts);

  out.stages.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    Stage& st = out.stages[k];
    st.v = v[k];
    st.ref = refs[k];
    st.e_lat_min = tube[k].e_min;
    st.e_lat_max = tube[k].e_max;
    if (tube[k].e_min > tube[k].e_max) {  // BuildTube guarantees this never happens
      throw std::logic_error(fmt::format("planner: inverted tube at stage {}", k));
    }
    out.tube_collapsed = out.tube_collapsed || tube[k].collapsed;
  }
  out.speed_command = v[0];
  out.lane = path.PieceAt(s0).lane;
  out.route_remaining = path.length() - (s0 + front + v[0] * Ts);
  return out;
}

}  // namespace clearance::sim
