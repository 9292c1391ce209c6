#include "path_extent.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace clearance::sim {

PathExtent FootprintExtent(const RoutePath& path, const OrientedBox& b, double s_lo, double s_hi) {
  PathExtent out;
  const Point c(b.x, b.y);
  const double sc = path.Project(c, s_lo, s_hi);
  const double reach = 0.5 * std::hypot(b.length, b.width) + 1.0;
  if (std::abs(path.Lateral(c, sc)) > 15.0 + reach) return out;  // far off the path
  out.s_lo = out.e_lo = std::numeric_limits<double>::infinity();
  out.s_hi = out.e_hi = -std::numeric_limits<double>::infinity();
  const std::array<Point, 4> corners = BoxCorners(b);
  const std::array<double, 4> corner_s = path.Project(corners, sc - reach, sc + reach);
  for (int i = 0; i < 4; ++i) {
    const double s = corner_s[i];
    const double e = path.Lateral(corners[i], s);
    out.s_lo = std::min(out.s_lo, s);
    out.s_hi = std::max(out.s_hi, s);
    out.e_lo = std::min(out.e_lo, e);
    out.e_hi = std::max(out.e_hi, e);
  }
  // A footprint beyond either end of the path projects onto the end point: not on the path.
  out.valid = out.s_hi > 1e-6 && out.s_lo < path.total_length() - 1e-6;
  return out;
}

std::vector<std::vector<PathExtent>> ObjectExtents(const RoutePath& path, const std::vector<PredictedObject>& objects,
                                                   const Point& ego, double reach, double win_lo, double win_hi) {
  std::vector<std::vector<PathExtent>> ext(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    const PredictedObject& o = objects[i];
    ext[i].resize(o.footprints.size());
    if (std::hypot(o.footprints[0].x - ego.x(), o.footprints[0].y - ego.y()) > reach) continue;  // far away
    for (size_t k = 0; k < o.footprints.size(); ++k) {
      // Footprints move little from stage to stage: search near the previous one when it was found.
      const PathExtent& prev = k > 0 ? ext[i][k - 1] : PathExtent{};
      ext[i][k] = prev.valid ? FootprintExtent(path, o.footprints[k], std::max(win_lo, prev.s_mid() - 15.0),
                                               std::min(win_hi, prev.s_mid() + 15.0))
                             : FootprintExtent(path, o.footprints[k], win_lo, win_hi);
    }
  }
  return ext;
}

}  // namespace clearance::sim
