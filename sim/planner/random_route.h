#pragma once
// A random route for the ego (scenario key ego.random_route): from a seed, a walk over the car
// network that starts on a long enough edge, takes at each junction one of the edges a car lane
// leads to (uniformly, never back the way it came — no U-turns — and never onto an edge it has
// already driven, nor onto an edge shorter than `min_edge`, nor through a junction whose path
// turns tighter than `min_turn_radius` anywhere), and stops once it is at least `length` long;
// a walk that runs into a dead end, or whose lane changes the lane plan cannot fit
// (lane_chain.h), is thrown away and the next one drawn. Deterministic: edges in id order,
// draws from DeterministicRng.

#include <cstdint>
#include <string>
#include <vector>

#include "lane_chain.h"
#include "road_model.h"

namespace clearance::sim {

struct RandomRouteRequest {
  double length = 1000.0;          ///< at least this long, along the route's car lanes [m]
  double min_first_edge = 40.0;    ///< the first edge is at least this long (the ego's start) [m]
  std::uint32_t seed = 1;
  LanePlanOptions lanes;           ///< how the lane plan will drive it
  int attempts = 5000;             ///< walks drawn before giving up (on Braunschweig, 4 of 41 seeds
                                   ///< found no 1000 m walk in 500; with 5000 each does, in ~2 s)
  /// Turns are taken only through a junction path (its internal lane, or the two SUMO splits it
  /// into at an internal junction) whose tightest radius is at least this [m]: the largest
  /// heading change within `turn_window` of arc length (corners where the path meets the two
  /// lanes included), over `turn_window`. 0: any turn.
  double min_turn_radius = 0.0;
  double turn_window = 4.0;  ///< [m]; the planner's smoothing_length
  /// Edges whose car lanes are shorter than this are not driven [m] (0: any).
  double min_edge = 0.0;
};

/// The route's edges. InputError "ego.random_route: no route of at least L m found ..." when
/// no walk of the requested length exists within `attempts` draws.
std::vector<std::string> RandomRoute(const RoadModel& road, const RandomRouteRequest& request);

}  // namespace clearance::sim
