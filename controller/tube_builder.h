#pragma once
// The MPC's tube e_min,k ≤ e_k ≤ e_max,k (docs/formulation.md, "The tube") from map-independent
// inputs: per stage, where the usable road ends on each side of the reference, how far the
// ego may reach into a neighbouring drivable lane if that lane is free, how deep the stage is
// in a junction, and the objects' predicted footprints. Knows nothing of SUMO or of lanes.
//
// All lateral quantities are in the stage's reference frame: e positive to the LEFT of the
// reference heading θ̄_k, measured from the reference point (x̄_k, ȳ_k). Road edges are where the
// ego's *body* may go; the tube bounds the ego's reference point, so half the ego width comes off.
//
// Per stage k (w = ego width, m = object_margin, J = junction_tube, λ_k = junction weight):
//   1. map:       e_max = L_k − w/2,  e_min = R_k + w/2, where L_k (R_k) is the left (right) edge,
//                 or the reach edge when the strip beyond the edge is free of objects at this
//                 stage and at every earlier one (a strip once taken stays closed: the ego does
//                 not plan to move into a neighbouring lane behind a road user predicted to
//                 clear it — that road user may slow down);
//   2. junction:  e_max ← (1−λ) e_max + λ min(e_max, J),  e_min ← (1−λ) e_min + λ max(e_min, −J);
//   3. objects:   every footprint at stage k that overlaps the ego footprint on the reference
//                 longitudinally (lon. extent within [−rear_overhang − m, front + m]) cuts its
//                 side: left object e_max ← min(e_max, lat_min − m − w/2), right object
//                 e_min ← max(e_min, lat_max + m + w/2) (side = side of the footprint's centre);
//   4. never inverted: if a cut leaves e_min > e_max the tube collapses to the single point
//                 midway between the two bounds, clamped into the map tube of step 2. If the
//                 road itself is narrower than the ego (L − R < w) the map tube collapses to its
//                 midpoint. The speed rule, not the tube, must then keep the ego out of trouble.

#include <string>
#include <vector>

#include "mpc_problem.h"
#include "object_geometry.h"
#include "object_selector.h"
#include "tracking_error.h"

namespace clearance {

struct TubeSettings {
  double object_margin = 0.3;        ///< gap kept between the ego body and predicted footprints [m]
  double junction_tube = 0.3;        ///< tube half-width J deep inside a junction [m]
  double reach_free_distance = 10.0; ///< the reach strip must be free this far ahead/behind the ego [m]
  /// InputError naming `where`.field if a value is negative or not finite.
  void Validate(const std::string& where) const;
};

/// The road at one stage, in the stage's reference frame (e, + left) [m].
struct StageRoad {
  double left_edge = 1.6;    ///< the ego body may go up to here on the left
  double right_edge = -1.6;  ///< ... and down to here on the right (right_edge < left_edge)
  /// Beyond left_edge: the body may go up to left_reach (≥ left_edge) while no object occupies
  /// the strip [left_edge, left_strip] (the neighbouring lane) near the ego at this stage.
  double left_reach = 1.6;
  double left_strip = 1.6;
  double right_reach = -1.6;  ///< mirror image: right_reach ≤ right_edge, right_strip ≤ right_edge
  double right_strip = -1.6;
  double junction_weight = 0.0;  ///< λ in [0, 1]: 0 open road, 1 fully inside a junction
};

struct TubeBounds {
  double e_min = 0.0;  ///< right bound [m]
  double e_max = 0.0;  ///< left bound [m]
  bool collapsed = false;  ///< the objects (or the road) left no room: the tube is a point
};

/// The smooth junction weight for a distance d [m] to the nearest junction (0 inside):
/// λ = 1 for d ≤ 0, ½(1 + cos(π d / taper)) for 0 < d < taper, 0 beyond; taper ≥ 0.
double JunctionWeight(double distance, double taper);

/// The tube for every stage. refs, roads have N+1 entries; each object has N+1 footprints.
/// InputError if the sizes disagree, a road is inverted or not finite, or λ is outside [0, 1].
/// Guarantees e_min ≤ e_max at every stage.
std::vector<TubeBounds> BuildTube(const std::vector<ReferencePose>& refs, const std::vector<StageRoad>& roads,
                                  const EgoFootprint& ego, const std::vector<PredictedObject>& objects,
                                  const TubeSettings& settings);

}  // namespace clearance
