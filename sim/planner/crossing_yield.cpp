#include "crossing_yield.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "path_extent.h"
#include "traffic_light.h"

namespace clearance::sim {
namespace {

constexpr double kLookStep = 0.25;  // prediction step [s]
constexpr double kStopTolerance = 0.5;  // [m]

// Is pedestrian `o` on crossing `c` within `half_width` of the path's centre line now or at
// some step within kCrossingLookTime (constant velocity)?
bool OnCrossingInPath(const RouteCrossing& c, const RoutePath& path, const ObservedObject& o, double half_width) {
  const double r = 0.5 * std::hypot(o.box.length, o.box.width);
  const double reach = 0.5 * std::hypot(c.area.length, c.area.width) + r + o.velocity.norm() * kCrossingLookTime;
  if (std::hypot(o.box.x - c.area.x, o.box.y - c.area.y) > reach) return false;
  const double ch = std::cos(c.area.heading), sh = std::sin(c.area.heading);
  const int steps = static_cast<int>(std::lround(kCrossingLookTime / kLookStep));
  for (int i = 0; i <= steps; ++i) {
    const Point p = Point(o.box.x, o.box.y) + (i * kLookStep) * o.velocity;
    const double dx = p.x() - c.area.x, dy = p.y() - c.area.y;
    if (std::abs(dx * ch + dy * sh) > 0.5 * c.area.length + r) continue;   // beyond its ends
    if (std::abs(-dx * sh + dy * ch) > 0.5 * c.area.width + r) continue;   // beside it
    const double s = path.Project(p, c.s_lo - 1.0, c.s_hi + 1.0);
    if (std::abs(path.Lateral(p, s)) < half_width + r) return true;
  }
  return false;
}

}  // namespace

std::vector<RouteCrossing> RouteCrossings(const RoadModel& road, const RoutePath& path) {
  std::vector<RouteCrossing> out;
  for (const auto& [id, lane] : road.lanes) {
    if (!lane.crossing || lane.shape.size() < 2) continue;
    const Point a = lane.shape.front(), b = lane.shape.back();
    const Point d = b - a;
    if (!(d.norm() > 1e-6)) continue;
    RouteCrossing c;
    c.lane = id;
    c.area = OrientedBox{0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y()), std::atan2(d.y(), d.x()), d.norm(), lane.width};
    const PathExtent x = FootprintExtent(path, c.area, 0.0, path.length());
    // The centre line runs through it (corners on both sides) beside its centre.
    if (!x.valid || !(x.e_lo < 0.0 && x.e_hi > 0.0) || x.s_hi > path.length()) continue;
    const ReferencePose at = path.At(x.s_mid());
    if (std::hypot(c.area.x - at.x, c.area.y - at.y) > 0.5 * c.area.length + 1.0) continue;
    c.s_lo = x.s_lo;
    c.s_hi = x.s_hi;
    out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const RouteCrossing& p, const RouteCrossing& q) { return p.s_lo < q.s_lo; });
  return out;
}

double CrossingYieldStop(const std::vector<RouteCrossing>& crossings, const RoutePath& path,
                         const std::vector<ObservedObject>& objects, double s0, double front, double half_width,
                         double speed, double decel, double lookahead) {
  for (const RouteCrossing& c : crossings) {
    const double stop = c.s_lo - kStopLineGap - front;  // rear axle
    if (s0 > stop + kStopTolerance) continue;  // at or on it already
    if (stop - s0 > lookahead) break;
    if (speed * speed / (2.0 * decel) > stop - s0 + kStopTolerance) continue;  // too late to stop
    for (const ObservedObject& o : objects) {
      if (o.object_class == ObjectClass::kPedestrian && OnCrossingInPath(c, path, o, half_width)) return stop;
    }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace clearance::sim
