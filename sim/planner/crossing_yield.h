#pragma once
// Pedestrian crossings (zebras) on the route: where the planner stops for one (docs/planner.md
// "Yield at a crossing"). The ego waits before a crossing its route passes over while a
// pedestrian is on the part of it the ego's corridor covers, or is predicted (constant velocity)
// to step onto that part within kCrossingLookTime; the speed rule's per-pedestrian stop
// (speed_profile.h) sees a crossing pedestrian only once it is predicted in the corridor within
// the horizon, which at city speeds left the ego standing on the zebra.

#include <string>
#include <vector>

#include "object_geometry.h"
#include "observed_object.h"
#include "road_model.h"
#include "route_path.h"

namespace clearance::sim {

/// How far ahead a pedestrian's walk is predicted onto a crossing [s].
constexpr double kCrossingLookTime = 5.0;

/// A crossing the route path passes over.
struct RouteCrossing {
  std::string lane;   ///< the crossing's lane id (LaneGeometry::crossing)
  OrientedBox area;   ///< its rectangle: the lane's centre line (first to last point) by its width
  double s_lo = 0.0;  ///< arc lengths the rectangle spans on the path [m]
  double s_hi = 0.0;
};

/// The crossings of `road` whose rectangle the path's centre line runs through, by s_lo.
std::vector<RouteCrossing> RouteCrossings(const RoadModel& road, const RoutePath& path);

/// The rear-axle arc length at which to be stopped for a crossing, +∞ for none: the front bumper
/// kStopLineGap before the first crossing ahead (within `lookahead`) on which a pedestrian is, or
/// is predicted within kCrossingLookTime to be, within `half_width` of the path's centre line,
/// if the ego at `speed` can still stop there at `decel` (to within 0.5 m, as for a light). A
/// crossing it can no longer stop for it drives over (the per-pedestrian stop still applies).
/// `s0`: the ego's rear-axle arc length, `front`: rear axle to front bumper.
double CrossingYieldStop(const std::vector<RouteCrossing>& crossings, const RoutePath& path,
                         const std::vector<ObservedObject>& objects, double s0, double front, double half_width,
                         double speed, double decel, double lookahead);

}  // namespace clearance::sim
