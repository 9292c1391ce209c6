#pragma once
// Speed that follows safety (the paper's future work; docs/planner.md "Speed from safety"):
// where the MPC predicts a small safety value the planner lowers the speed, as drivers do when
// they must pass close (Llorca et al. 2017 measured drivers overtaking cyclists); where it is
// ample the car keeps its target speed.
//
// From the previous step: per stage k the arc length p_k of its reference point, the object the
// planner selected on each side (d_ref, s_lon and f_s of its class) and the MPC's predicted
// lateral error e_k. Each side's safety of the predicted motion,
//
//   s_k = min(s_target, f_s(d_ref ∓ e_k) + s_lon)       (− left, + right; the MPC's s_k with biasing)
//
// with the shortfalls of two sides added, s_k = max(0, s_left + s_right − s_target) (a pinch
// between two objects is worse than either alone), maps to a speed through each side's class map
//
//   V(s) = v_min + (v_target − v_min) · clamp((s − s_slow) / (s_free − s_slow), 0, 1)
//
// and the cap at arc length s is the tightest braking curve to those points ahead,
// min_k sqrt(V_k² + 2 b max(0, p_k − s)) over p_k ≥ s (b = max_decel). Without a prediction
// (first step, solver fallback) e_k = 0: the ego on its reference.
//
// A side object moving along the path at v_o > 0 (a cyclist ridden beside) does not cap the
// ego below min(v_target, v_o + kPassSpeedMargin): a cap near v_o would have the ego ride beside
// it instead of passing (measured: the nominal ego kept 1.3 m beside a cyclist for 4 s into the
// next junction and touched it there).

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mpc_problem.h"
#include "object_geometry.h"

namespace clearance::sim {

/// One class's map from safety to speed.
struct SafetySpeedMap {
  double s_slow = 0.3;     ///< at or below this safety the speed is min_speed
  double s_free = 0.8;     ///< at or above it the target speed (linear in between)
  double min_speed = 3.0;  ///< [m/s]
  void Validate(const std::string& where) const;
  /// V(s) for a target speed.
  double Speed(double s, double target_speed) const;
};

/// Scenario key `planner.speed_from_safety`.
struct SafetySpeedSettings {
  bool enabled = false;
  /// Per ObjectClass (pedestrian, cyclist, car, static).
  std::array<SafetySpeedMap, 4> maps = {SafetySpeedMap{0.3, 0.8, 3.0}, SafetySpeedMap{0.3, 0.8, 3.5},
                                        SafetySpeedMap{0.3, 0.8, 4.5}, SafetySpeedMap{0.3, 0.8, 4.5}};
  const SafetySpeedMap& For(ObjectClass c) const { return maps[static_cast<int>(c)]; }
  SafetySpeedMap& For(ObjectClass c) { return maps[static_cast<int>(c)]; }
  void Validate(const std::string& where) const;
};

/// The numeric fields of SafetySpeedMap by scenario key.
inline constexpr DoubleField<SafetySpeedMap> kSafetySpeedMapFields[] = {
    {"s_slow", &SafetySpeedMap::s_slow}, {"s_free", &SafetySpeedMap::s_free}, {"min_speed", &SafetySpeedMap::min_speed}};

/// The least speed margin over a side object moving along the path that a cap leaves [m/s].
inline constexpr double kPassSpeedMargin = 2.0;

/// What the previous plan selected at one stage.
struct PlannedStageSafety {
  double s = 0.0;  ///< arc length of the stage's reference point [m]
  std::optional<SideObject> left, right;
  ObjectClass left_class = ObjectClass::kCar, right_class = ObjectClass::kCar;
  double left_speed = 0.0, right_speed = 0.0;  ///< the objects' velocity along the path [m/s]
};

/// Speed caps at points along the path.
class SafetySpeedCap {
 public:
  /// From the previous plan's stages and the MPC's predicted lateral errors against them
  /// (`e_lat` empty: zero). Points whose cap is the target speed or more are left out.
  SafetySpeedCap(const SafetySpeedSettings& settings, double target_speed, double s_target,
                 const std::vector<PlannedStageSafety>& stages, const std::vector<double>& e_lat);
  SafetySpeedCap() = default;

  /// The cap at arc length s when braking at `decel` toward every point ahead; +∞ if none.
  double At(double s, double decel) const;
  /// The lowest cap of any point (+∞ if none) [m/s].
  double Lowest() const;

 private:
  struct Point {
    double s, v;
  };
  std::vector<Point> points_;
};

}  // namespace clearance::sim
