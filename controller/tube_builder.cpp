#include "tube_builder.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "angles.h"
#include "errors.h"
#include "validation.h"

namespace clearance {
namespace {

// Extent of `box` in the frame of `ref` (longitudinal along θ̄, lateral to its left).
BoxExtent ExtentIn(const OrientedBox& box, const ReferencePose& ref) {
  return ExtentInFrame(box, ref.x, ref.y, ref.theta);
}

bool LateralOverlap(const BoxExtent& e, double lo, double hi) { return e.lat_max > lo && e.lat_min < hi; }

}  // namespace

void TubeSettings::Validate(const std::string& where) const {
  RequireNonNegative(object_margin, where + ".object_margin");
  RequireNonNegative(junction_tube, where + ".junction_tube");
  RequireNonNegative(reach_free_distance, where + ".reach_free_distance");
}

double JunctionWeight(double distance, double taper) {
  if (distance <= 0.0) return 1.0;
  if (distance >= taper) return 0.0;
  return 0.5 * (1.0 + std::cos(kPi * distance / taper));
}

std::vector<TubeBounds> BuildTube(const std::vector<ReferencePose>& refs, const std::vector<StageRoad>& roads,
                                  const EgoFootprint& ego, const std::vector<PredictedObject>& objects,
                                  const TubeSettings& settings) {
  settings.Validate("tube");
  if (roads.size() != refs.size()) {
    throw InputError(fmt::format("tube roads: {} entries for {} reference poses", roads.size(), refs.size()));
  }
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].footprints.size() != refs.size()) {
      throw InputError(fmt::format("objects[{}] ('{}').footprints: {} entries, expected {}", i, objects[i].id,
                                   objects[i].footprints.size(), refs.size()));
    }
  }
  const double hw = 0.5 * ego.width;
  const double m = settings.object_margin;
  std::vector<TubeBounds> out(refs.size());
  std::vector<BoxExtent> extents(objects.size());
  bool left_open = true, right_open = true;  // no stage so far found the strip taken
  for (size_t k = 0; k < refs.size(); ++k) {
    const StageRoad& r = roads[k];
    auto where = [k] { return fmt::format("tube roads[{}]", k); };  // formatted for errors only
    for (const auto& [name, v] : {std::pair<const char*, double>{"left_edge", r.left_edge},
                                  {"right_edge", r.right_edge}, {"left_reach", r.left_reach},
                                  {"right_reach", r.right_reach}, {"left_strip", r.left_strip},
                                  {"right_strip", r.right_strip}, {"junction_weight", r.junction_weight}}) {
      if (!std::isfinite(v)) RequireFinite(v, where() + "." + name);
    }
    if (r.right_edge > r.left_edge) {
      throw InputError(fmt::format("{}: right_edge {} is left of left_edge {}", where(), r.right_edge, r.left_edge));
    }
    if (r.left_reach < r.left_edge || r.right_reach > r.right_edge) {
      throw InputError(fmt::format("{}: reach edges must lie beyond the edges (left_reach {} < left_edge {} or "
                                   "right_reach {} > right_edge {})",
                                   where(), r.left_reach, r.left_edge, r.right_reach, r.right_edge));
    }
    if (r.junction_weight < 0.0 || r.junction_weight > 1.0) {
      FailField(where() + ".junction_weight", "must be in [0, 1]", r.junction_weight);
    }
    for (size_t i = 0; i < objects.size(); ++i) extents[i] = ExtentIn(objects[i].footprints[k], refs[k]);

    // Which reach strips are free of objects near the ego at this stage and every earlier one:
    // once taken, a strip stays closed for the rest of the horizon, so the ego never plans to
    // move into it behind a road user predicted to clear it.
    const double lon_lo = -ego.rear_overhang - settings.reach_free_distance;
    const double lon_hi = ego.front() + settings.reach_free_distance;
    for (const BoxExtent& e : extents) {
      if (e.lon_max < lon_lo || e.lon_min > lon_hi) continue;
      if (r.left_strip > r.left_edge && LateralOverlap(e, r.left_edge, r.left_strip)) left_open = false;
      if (r.right_strip < r.right_edge && LateralOverlap(e, r.right_strip, r.right_edge)) right_open = false;
    }
    const double left = left_open ? r.left_reach : r.left_edge;
    const double right = right_open ? r.right_reach : r.right_edge;

    // 1. map, 2. junction.
    double e_max = left - hw, e_min = right + hw;
    bool collapsed = false;
    if (e_min > e_max) {
      e_min = e_max = 0.5 * (e_min + e_max);
      collapsed = true;
    }
    const double lam = r.junction_weight;
    const double J = settings.junction_tube;
    e_max = (1.0 - lam) * e_max + lam * std::min(e_max, J);
    e_min = (1.0 - lam) * e_min + lam * std::max(e_min, -J);
    if (e_min > e_max) {  // only when the map tube lies entirely beyond ±J: keep it a point
      e_min = e_max = 0.5 * (e_min + e_max);
      collapsed = true;
    }
    const double map_min = e_min, map_max = e_max;

    // 3. objects.
    for (size_t i = 0; i < objects.size(); ++i) {
      const BoxExtent& e = extents[i];
      if (!objects[i].cuts_tube) continue;
      if (e.lon_max < -ego.rear_overhang - m || e.lon_min > ego.front() + m) continue;
      if (0.5 * (e.lat_min + e.lat_max) >= 0.0) {
        e_max = std::min(e_max, e.lat_min - m - hw);
      } else {
        e_min = std::max(e_min, e.lat_max + m + hw);
      }
    }
    // 4. never inverted.
    if (e_min > e_max) {
      const double mid = std::clamp(0.5 * (e_min + e_max), map_min, map_max);
      e_min = e_max = mid;
      collapsed = true;
    }
    out[k] = {e_min, e_max, collapsed};
  }
  return out;
}

}  // namespace clearance
