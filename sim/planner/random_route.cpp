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

// Heading change from `from` to `to`, wrapped to [−π, π].
double SignedTurn(double from, double to) {
  double d = to - from;
  while (d > kPi) d -= 2 * kPi;
  while (d < -kPi) d += 2 * kPi;
  return d;
}

double Turn(double from, double to) { return std::abs(SignedTurn(from, to)); }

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

// The tightest radius along a junction path as the planner's smoothing sees it: the largest
// heading change within any stretch of `window` arc length, over `window` (∞ when straight).
// `shape` runs from the incoming lane's last segment to the outgoing lane's first, so the
// corners where the junction path meets them count too.
double TightestTurnRadius(const Polyline& shape, double window) {
  std::vector<double> s, turn;  // arc length and heading change at each interior vertex
  double arc = 0.0;
  for (size_t i = 1; i + 1 < shape.size(); ++i) {
    const Point a = shape[i] - shape[i - 1], b = shape[i + 1] - shape[i];
    arc += a.norm();
    if (a.norm() < 1e-9 || b.norm() < 1e-9) continue;
    s.push_back(arc);
    turn.push_back(SignedTurn(std::atan2(a.y(), a.x()), std::atan2(b.y(), b.x())));
  }
  double sharpest = 0.0;
  for (size_t i = 0; i < s.size(); ++i) {
    double sum = 0.0;
    for (size_t j = i; j < s.size() && s[j] <= s[i] + window; ++j) sum += turn[j];
    sharpest = std::max(sharpest, std::abs(sum));
  }
  return sharpest > 1e-9 ? window / sharpest : INFINITY;
}

// The widest turn by which a car lane of `from` reaches edge `to` (+∞ without an internal lane).
double WidestTurn(const RoadModel& road, const std::string& from, const std::string& to, double window) {
  double best = 0.0;
  for (const std::string& l : road.edge_lanes.at(from)) {
    const LaneGeometry& lane = road.lanes.at(l);
    if (!IsCarLane(lane) || lane.shape.size() < 2) continue;
    for (size_t i = 0; i < lane.successors.size(); ++i) {
      const auto next = road.lanes.find(lane.successors[i]);
      if (next == road.lanes.end() || next->second.edge != to || !IsCarLane(next->second)) continue;
      const auto via = i < lane.via.size() ? road.lanes.find(lane.via[i]) : road.lanes.end();
      if (via == road.lanes.end()) {
        best = INFINITY;
        continue;
      }
      Polyline shape = {lane.shape[lane.shape.size() - 2], lane.shape.back()};
      for (const Point& p : JunctionShape(road, via->first)) shape.push_back(p);
      if (next->second.shape.size() >= 2) shape.push_back(next->second.shape[1]);
      best = std::max(best, TightestTurnRadius(shape, window));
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
      if (e.length < req.min_edge) break;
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
      if (req.min_turn_radius > 0.0 && WidestTurn(road, id, n, req.turn_window) < req.min_turn_radius) continue;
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
