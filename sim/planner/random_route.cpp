#include "random_route.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "angles.h"
#include "deterministic_rng.h"
#include "errors.h"

namespace clearance::sim {
namespace {

struct EdgeInfo {
  double length = 0.0;     ///< its kerb-most car lane [m]
  Point start, end;        ///< that lane's first and last points
  double heading_in = 0.0, heading_out = 0.0;  ///< direction at its start and end [rad]
  std::vector<std::string> next;
};

double Turn(double from, double to) {
  double d = to - from;
  while (d > kPi) d -= 2 * kPi;
  while (d < -kPi) d += 2 * kPi;
  return std::abs(d);
}

// The junction path that starts with internal lane `via`: SUMO splits a turn that waits inside
// the junction (an internal junction) into two internal lanes, the second being the first's `via`.
Polyline JunctionShape(const RoadModel& road, const std::string& via) {
  Polyline shape;
  std::string lane = via;
  for (int piece = 0; piece < 4 && !lane.empty(); ++piece) {  // no SUMO junction chains more
    const auto it = road.lanes.find(lane);
    if (it == road.lanes.end()) break;
    const Polyline& part = it->second.shape;
    shape.insert(shape.end(), part.begin() + (shape.empty() || part.empty() ? 0 : 1), part.end());
    lane.clear();
    for (const std::string& next : it->second.via) {
      const auto n = road.lanes.find(next);
      if (n != road.lanes.end() && n->second.internal) lane = next;
    }
  }
  return shape;
}

// Mean radius of a lane's turn: its length over its heading change (+∞ for a straight one).
double MeanTurnRadius(const Polyline& shape) {
  if (shape.size() < 3) return INFINITY;
  const Point a = shape[1] - shape[0], b = shape[shape.size() - 1] - shape[shape.size() - 2];
  const double turn = Turn(std::atan2(a.y(), a.x()), std::atan2(b.y(), b.x()));
  return turn > 1e-6 ? PolylineLength(shape) / turn : INFINITY;
}

// The widest turn by which a car lane of `from` reaches edge `to` (+∞ without an internal lane).
double WidestTurn(const RoadModel& road, const std::string& from, const std::string& to) {
  double best = 0.0;
  for (const std::string& l : road.edge_lanes.at(from)) {
    const LaneGeometry& lane = road.lanes.at(l);
    if (!IsCarLane(lane)) continue;
    for (size_t i = 0; i < lane.successors.size(); ++i) {
      const auto next = road.lanes.find(lane.successors[i]);
      if (next == road.lanes.end() || next->second.edge != to || !IsCarLane(next->second)) continue;
      const auto via = i < lane.via.size() ? road.lanes.find(lane.via[i]) : road.lanes.end();
      best = std::max(best, via == road.lanes.end() ? INFINITY : MeanTurnRadius(JunctionShape(road, via->first)));
    }
  }
  return best;
}

}  // namespace

std::vector<std::string> RandomRoute(const RoadModel& road, const RandomRouteRequest& req) {
  std::map<std::string, EdgeInfo> edges;  // normal edges with a car lane, in id order
  for (const auto& [id, lanes] : road.edge_lanes) {
    if (id.empty() || id[0] == ':') continue;
    for (const std::string& l : lanes) {
      const auto it = road.lanes.find(l);
      if (it == road.lanes.end() || !IsCarLane(it->second) || it->second.shape.size() < 2) continue;
      const Polyline& sh = it->second.shape;
      EdgeInfo e;
      e.length = PolylineLength(sh);
      e.start = sh.front();
      e.end = sh.back();
      const Point a = sh[1] - sh[0], b = sh[sh.size() - 1] - sh[sh.size() - 2];
      e.heading_in = std::atan2(a.y(), a.x());
      e.heading_out = std::atan2(b.y(), b.x());
      edges[id] = e;
      break;
    }
  }
  for (auto& [id, e] : edges) {
    for (const std::string& n : NextEdges(road, id)) {
      const auto it = edges.find(n);
      if (it == edges.end()) continue;
      // Not back the way it came: a U-turn ends near where this edge started, heading back.
      const bool back = (it->second.end - e.start).norm() < 20.0 && Turn(e.heading_out, it->second.heading_in) > 2.5;
      if (back) continue;
      // Not a turn the car cannot steer (req.min_turn_radius).
      if (req.min_turn_radius > 0.0 && WidestTurn(road, id, n) < req.min_turn_radius) continue;
      e.next.push_back(n);
    }
  }
  std::vector<std::string> starts;
  for (const auto& [id, e] : edges) {
    if (e.length >= req.min_first_edge && !e.next.empty()) starts.push_back(id);
  }
  if (starts.empty()) {
    throw InputError(fmt::format("ego.random_route: no edge of at least {} m with a car lane to start on",
                                 req.min_first_edge));
  }
  DeterministicRng rng(req.seed);
  for (int attempt = 0; attempt < req.attempts; ++attempt) {
    std::vector<std::string> route = {starts[rng.Integer(0, static_cast<int>(starts.size()) - 1)]};
    std::set<std::string> used = {route.front()};
    double length = edges.at(route.front()).length - req.lanes.start_pos;
    while (length < req.length) {
      std::vector<std::string> options;
      for (const std::string& n : edges.at(route.back()).next) {
        if (!used.count(n)) options.push_back(n);
      }
      if (options.empty()) break;
      const std::string& n = options[rng.Integer(0, static_cast<int>(options.size()) - 1)];
      route.push_back(n);
      used.insert(n);
      length += edges.at(n).length;
    }
    if (length < req.length) continue;
    try {
      PlanLanes(road, route, req.lanes);
    } catch (const InputError&) {
      continue;  // a lane change that does not fit: draw another
    }
    return route;
  }
  throw InputError(fmt::format("ego.random_route: no route of at least {} m found in {} draws from seed {}",
                               req.length, req.attempts, req.seed));
}

}  // namespace clearance::sim
