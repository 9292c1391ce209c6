#pragma once
// The planner's speed over the horizon (docs/planner.md, "Speed"):
//   - the path's own limit: the target speed, capped by each lane's speed limit and by
//     v ≤ sqrt(max_lateral_accel / |κ|) in curves, with braking at max_decel before them;
//   - what the steering can track (SteeringLimits, from the controller): with κ clipped to the
//     vehicle's bounds and its rate r = |dκ/ds| taken over a window of path.smoothing_length,
//     v ≤ η u_max / r (the curvature rate v r the input bound allows, η = steering_margin),
//     v ≤ (j_max / r)^{1/3} (the lateral jerk v³ r of following the path) and
//     v ≤ sqrt(a_max / |κ|) with the comfort limit a_max — also with braking before them; and while the ego's own
//     curvature κ_e differs from the path's by Δκ, v ≤ η u_max sqrt(6 e_c / Δκ³): catching up at
//     the rate η u_max over a distance ∝ v drifts Δκ³ v² / (6 η² u_max²) sideways, kept ≤ e_c
//     (kCatchUpDrift); Δκ shrinks by η u_max Ts per stage;
//   - a cap from the predicted safety (safety_speed.h), when speed_from_safety is enabled, and
//     then also a stop at the start of the shift around an intruding static object while a
//     vehicle coming the other way would meet the ego beside it (docs/planner.md "Yield at a
//     pinch");
//   - a stop point pedestrian_gap before the first pedestrian whose predicted footprint enters
//     the ego's swept corridor ahead (one walking ahead along the corridor, in it at every stage,
//     is followed like a leader instead, one walking toward the ego that it can pass beside is
//     passed at ≤ pedestrian_pass_speed): ± half width + max(corridor_margin, object_margin) around
//     the shifted reference, or around the nearest the car can get to it before it arrives
//     (lateral_reach.h) when the shift comes too late to be driven;
//   - Gipps-type safe following of any other object in the corridor ahead:
//       v ≤ −bT + sqrt(b²T² + 2b·max(0, gap − standstill_gap + v_l²/(2b)))
//     (b = max_decel, T = time_gap, v_l the leader's speed along the path);
//   - before a lane change (route_path.h) that has not begun: a stop point at its start while
//     the target lane has no acceptable gap (lane_change.h), unless the ego could no longer stop
//     there at max_decel (then it is committed);
//   - acceleration up to max_accel, braking down to emergency_decel per stage.

#include <cmath>
#include <limits>
#include <vector>

#include "mpc_problem.h"
#include "object_geometry.h"
#include "observed_object.h"
#include "overtake.h"
#include "path_extent.h"
#include "planner_settings.h"
#include "reference_shift.h"
#include "route_path.h"
#include "safety_speed.h"

namespace clearance::sim {

/// What the controller can and will track, for the path's speed limit: the input (steering
/// rate) bound, the curvature bounds and the MPC's comfort limits. The defaults limit nothing.
struct SteeringLimits {
  double max_rate = INFINITY;           ///< min(|u_min|, u_max) [1/(m·s)]
  double kappa_min = -INFINITY;         ///< [1/m]
  double kappa_max = INFINITY;
  double max_lateral_accel = INFINITY;  ///< the MPC's comfort limit [m/s²]
  double max_lateral_jerk = INFINITY;   ///< [m/s³]
};

/// The speed the path itself allows at every sample (curves, lane limits and what the steering
/// can track, with braking).
class PathSpeedLimit {
 public:
  PathSpeedLimit(const RoutePath& path, const PlannerSettings& settings, const SteeringLimits& steering = {});
  /// Interpolated at arc length s [m/s].
  double At(double s) const;
  /// The catch-up limit for a curvature mismatch Δκ ≥ 0 [m/s] (+∞ without a rate bound).
  double CatchUp(double delta_kappa) const;
  /// Δκ between the path's steerable curvature at s and `kappa`, and the rate η u_max at which
  /// the steering closes it [1/(m·s)].
  double CurvatureMismatch(double s, double kappa) const;
  double catch_up_rate() const { return eta_ * steering_.max_rate; }

 private:
  const RoutePath& path_;
  SteeringLimits steering_;
  double eta_ = 1.0;
  std::vector<double> v_;
};

/// Lateral drift tolerated while the steering catches up with the path's curvature [m].
constexpr double kCatchUpDrift = 0.1;

struct SpeedPlan {
  std::vector<double> s;  ///< N+1 arc lengths of the stages [m]
  std::vector<double> v;  ///< N+1 speeds; v[k] holds over [k·Ts, (k+1)·Ts] [m/s]
};

class LateralReach;

/// `reach`: where the rear axle can be sideways at each arc length ahead (lateral_reach.h).
/// `ego_kappa`: the ego's curvature now (for the catch-up limit). `overtake` (optional): the road
/// user being overtaken counts as in the ego's corridor until the shifted reference leaves its
/// clearance (not just corridor_margin) to it. `safety_cap` (optional): the speed-from-safety cap
/// at arc length s (safety_speed.h). `stop_at`: the rear-axle arc length to be stopped at for
/// a traffic light (traffic_light.h) or a crossing (crossing_yield.h), +∞ for none.
SpeedPlan PlanSpeed(const RoutePath& path, const PathSpeedLimit& limit, const PlannerSettings& settings,
                    const EgoFootprint& ego, const Horizon& horizon, const std::vector<ObservedObject>& objects,
                    const std::vector<std::vector<PathExtent>>& extents, const ReferenceShift& shift,
                    const LateralReach& reach, double s0, double speed, double ego_kappa,
                    const OvertakeManoeuvre* overtake = nullptr, const SafetySpeedCap* safety_cap = nullptr,
                    double stop_at = std::numeric_limits<double>::infinity());

}  // namespace clearance::sim
