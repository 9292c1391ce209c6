#include "safety_speed.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "validation.h"

namespace clearance::sim {

void SafetySpeedMap::Validate(const std::string& where) const {
  RequireNonNegative(s_slow, where + ".s_slow");
  RequireFinite(s_free, where + ".s_free");
  if (!(s_free > s_slow)) {
    FailField(where + ".s_free", fmt::format("must be > {}.s_slow ({})", where, s_slow), s_free);
  }
  RequireNonNegative(min_speed, where + ".min_speed");
}

double SafetySpeedMap::Speed(double s, double target_speed) const {
  const double r = std::clamp((s - s_slow) / (s_free - s_slow), 0.0, 1.0);
  return min_speed + (target_speed - min_speed) * r;
}

void SafetySpeedSettings::Validate(const std::string& where) const {
  for (const ObjectClass c : kObjectClasses) For(c).Validate(where + "." + ToString(c));
}

SafetySpeedCap::SafetySpeedCap(const SafetySpeedSettings& settings, double target_speed, double s_target,
                               const std::vector<PlannedStageSafety>& stages, const std::vector<double>& e_lat) {
  for (size_t k = 0; k < stages.size(); ++k) {
    const PlannedStageSafety& st = stages[k];
    const double e = k < e_lat.size() ? e_lat[k] : 0.0;
    // Each side's safety; between objects on both sides their shortfalls add up.
    auto safety = [&](const std::optional<SideObject>& o, double gap_change) {
      return o ? std::min(s_target, o->safety.Value(o->d_ref + gap_change, s_target) + o->s_lon) : s_target;
    };
    const double s_left = safety(st.left, -e), s_right = safety(st.right, e);
    const double s = std::max(0.0, s_left + s_right - s_target);
    // A side's speed, never so low that the ego would ride beside an object moving along.
    auto side_speed = [&](ObjectClass c, double v_object) {
      const double v = settings.For(c).Speed(s, target_speed);
      return v_object > 0.0 ? std::max(v, std::min(target_speed, v_object + kPassSpeedMargin)) : v;
    };
    double v = INFINITY;
    if (st.left) v = std::min(v, side_speed(st.left_class, st.left_speed));
    if (st.right) v = std::min(v, side_speed(st.right_class, st.right_speed));
    if (v < target_speed) points_.push_back({st.s, v});
  }
}

double SafetySpeedCap::At(double s, double decel) const {
  double cap = INFINITY;
  for (const Point& p : points_) {
    if (p.s < s) continue;
    cap = std::min(cap, std::sqrt(p.v * p.v + 2.0 * decel * (p.s - s)));
  }
  return cap;
}

double SafetySpeedCap::Lowest() const {
  double v = INFINITY;
  for (const Point& p : points_) v = std::min(v, p.v);
  return v;
}

}  // namespace clearance::sim
