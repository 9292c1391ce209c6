#include "reference_shift.h"

#include <algorithm>
#include <cmath>

#include "angles.h"

namespace clearance::sim {
namespace {

/// Half-cosine ramp 0 → 1 over [a, b].
double Ramp(double s, double a, double b) {
  if (s <= a) return 0.0;
  if (s >= b) return 1.0;
  return 0.5 * (1.0 - std::cos(kPi * (s - a) / (b - a)));
}

}  // namespace

double ShiftRampLength(const PlannerSettings& settings) {
  return std::max(settings.min_shift_ramp, settings.target_speed * settings.shift_ramp_time);
}

std::pair<double, double> ShiftLimits(const PathSample& p, const PlannerSettings& settings) {
  auto limit = [&](Beyond b, double edge, double far, double side) {
    if (b == Beyond::kBikeLane && settings.allow_bike_lane) return far;
    if (b == Beyond::kDrivable) return side > 0 ? std::min(far, edge + settings.oncoming_reach)
                                                : std::max(far, edge - settings.oncoming_reach);
    return edge;
  };
  return {limit(p.right_beyond, p.right_edge, p.right_far, -1.0), limit(p.left_beyond, p.left_edge, p.left_far, 1.0)};
}

ReferenceShift::ReferenceShift(const RoutePath& path, const PlannerSettings& settings, const EgoFootprint& ego,
                               const std::vector<ObservedObject>& objects,
                               const std::vector<std::vector<PathExtent>>& extents, double s0, double reach,
                               const OvertakeManoeuvre* overtake)
    : path_(path) {
  const double hw = 0.5 * ego.width;
  const double front = ego.front();
  const double ramp = ShiftRampLength(settings);
  const auto& smp = path.samples();
  i_lo_ = std::max(0, path.SampleIndex(s0 - 5.0) - 2);
  i_hi_ = std::min(static_cast<int>(smp.size()) - 1, path.SampleIndex(s0 + reach + 5.0) + 2);
  const int m = i_hi_ - i_lo_ + 1;
  std::vector<double> neg(m, 0.0), pos(m, 0.0);
  for (size_t i = 0; i < objects.size(); ++i) {
    const PathExtent& x = extents[i][0];
    if (!objects[i].is_static || !x.valid) continue;
    if (x.s_hi < s0 - 50.0 || x.s_lo > s0 + settings.static_lookahead) continue;
    const double c = settings.static_obstacle_clearance;
    const bool left = x.e_lo + x.e_hi >= 0.0;
    double A = left ? std::min(0.0, x.e_lo - c - hw) : std::max(0.0, x.e_hi + c + hw);
    if (A == 0.0) continue;
    const double p0 = x.s_lo - front, p1 = x.s_hi + ego.rear_overhang;
    // Keep the ego body on the road over the plateau.
    double lo = -settings.max_reference_shift, hi = settings.max_reference_shift;
    for (int j = path.SampleIndex(p0); j <= path.SampleIndex(p1); ++j) {
      const auto [r, l] = ShiftLimits(smp[j], settings);
      lo = std::max(lo, r + hw);
      hi = std::min(hi, l - hw);
    }
    if (lo > hi) continue;  // no room at all: the speed rule stops behind it
    const double clamped = std::clamp(A, lo, hi);
    if (clamped * A <= 0.0) continue;  // the road forbids any shift this way
    A = clamped;
    for (int j = 0; j < m; ++j) {
      const double s = smp[i_lo_ + j].s;
      const double r = std::min(Ramp(s, p0 - ramp, p0), 1.0 - Ramp(s, p1, p1 + ramp));
      if (A < 0.0) neg[j] = std::min(neg[j], A * r);
      if (A > 0.0) pos[j] = std::max(pos[j], A * r);
    }
  }
  if (overtake != nullptr && overtake->active) {
    for (int j = 0; j < m; ++j) {
      const double o = overtake->Offset(smp[i_lo_ + j].s);
      if (o < 0.0) neg[j] = std::min(neg[j], o);
      if (o > 0.0) pos[j] = std::max(pos[j], o);
    }
  }
  offset_.resize(m);
  slope_.assign(m, 0.0);
  second_.assign(m, 0.0);
  kappa_slope_.assign(m, 0.0);
  for (int j = 0; j < m; ++j) offset_[j] = neg[j] + pos[j];
  for (int j = 1; j + 1 < m; ++j) {
    const double h1 = smp[i_lo_ + j].s - smp[i_lo_ + j - 1].s, h2 = smp[i_lo_ + j + 1].s - smp[i_lo_ + j].s;
    slope_[j] = (offset_[j + 1] - offset_[j - 1]) / (h1 + h2);
    second_[j] = 2.0 * ((offset_[j + 1] - offset_[j]) / h2 - (offset_[j] - offset_[j - 1]) / h1) / (h1 + h2);
    kappa_slope_[j] = (smp[i_lo_ + j + 1].kappa - smp[i_lo_ + j - 1].kappa) / (h1 + h2);
  }
}

double ReferenceShift::Interpolate(const std::vector<double>& a, double s) const {
  const int m = static_cast<int>(a.size());
  if (m == 1) return a[0];
  const auto& smp = path_.samples();
  const auto it = std::upper_bound(smp.begin() + i_lo_, smp.begin() + i_hi_ + 1, s,
                                   [](double v, const PathSample& p) { return v < p.s; });
  const int j = std::clamp(static_cast<int>(it - (smp.begin() + i_lo_)) - 1, 0, m - 2);
  const double len = smp[i_lo_ + j + 1].s - smp[i_lo_ + j].s;
  const double t = len > 0.0 ? std::clamp((s - smp[i_lo_ + j].s) / len, 0.0, 1.0) : 0.0;
  return a[j] + t * (a[j + 1] - a[j]);
}

ReferencePose ReferenceShift::Pose(double s, double max_curvature) const {
  const ReferencePose base = path_.At(s);
  const double o = Interpolate(offset_, s), o1 = Interpolate(slope_, s), o2 = Interpolate(second_, s),
               k1 = Interpolate(kappa_slope_, s);
  const double kap = base.kappa;
  const double a = 1.0 - kap * o;
  ReferencePose r;
  r.x = base.x - o * std::sin(base.theta);
  r.y = base.y + o * std::cos(base.theta);
  r.theta = WrapAngle(base.theta + std::atan2(o1, a));
  // Curvature of p(s) + o(s) n(s):  (κ a² + a o'' + o'(κ' o + 2 κ o')) / (a² + o'²)^{3/2}.
  const double num = kap * a * a + a * o2 + o1 * (k1 * o + 2.0 * kap * o1);
  r.kappa = std::clamp(num / std::pow(a * a + o1 * o1, 1.5), -max_curvature, max_curvature);
  return r;
}

}  // namespace clearance::sim
