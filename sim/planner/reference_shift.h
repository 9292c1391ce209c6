#pragma once
// The lateral shift of the reference away from static objects that intrude into the lane
// (parked cars, standing people), over the path samples the horizon can reach.
//
// Each intruding static object contributes A·r(s): A the shift that keeps
// static_obstacle_clearance between the ego body and the object (toward the side away from it,
// clamped to max_reference_shift and to where the body stays on the road over the object),
// r(s) a plateau over the arc lengths where the ego overlaps the object longitudinally, with
// half-cosine ramps of length max(min_shift_ramp, target_speed · shift_ramp_time) on both
// sides. Shifts to the left and to the right are combined as the largest of each sign.
// The shifted reference is p(s) + o(s) n(s) with its own heading and curvature.

#include <vector>

#include "object_geometry.h"
#include "observed_object.h"
#include "overtake.h"
#include "path_extent.h"
#include "planner_settings.h"
#include "route_path.h"

namespace clearance::sim {

class ReferenceShift {
 public:
  /// `extents[i][0]` is object i's extent now; `s0` the ego's arc length, `reach` how far the
  /// horizon can get beyond it [m]; `overtake` (optional) adds its shift like one more request.
  ReferenceShift(const RoutePath& path, const PlannerSettings& settings, const EgoFootprint& ego,
                 const std::vector<ObservedObject>& objects, const std::vector<std::vector<PathExtent>>& extents,
                 double s0, double reach, const OvertakeManoeuvre* overtake = nullptr);

  /// o(s), the shift at arc length s (+ left) [m].
  double Offset(double s) const { return Interpolate(offset_, s); }
  /// The shifted reference pose at s; its curvature is clipped to ±max_curvature.
  ReferencePose Pose(double s, double max_curvature) const;

 private:
  double Interpolate(const std::vector<double>& a, double s) const;

  const RoutePath& path_;
  int i_lo_ = 0, i_hi_ = 0;  // sample range
  std::vector<double> offset_, slope_, second_, kappa_slope_;  // o, o', o'', κ' per sample
};

/// Length of the half-cosine ramps on both sides of a static object's shift plateau [m].
double ShiftRampLength(const PlannerSettings& settings);

/// Where the ego body may go for a shift of the reference at a sample (e, + left): as far as the
/// tube could ever reach there (lane edge, + oncoming_reach into a car lane, over a bike lane if
/// allowed). {right limit, left limit}.
std::pair<double, double> ShiftLimits(const PathSample& p, const PlannerSettings& settings);

}  // namespace clearance::sim
