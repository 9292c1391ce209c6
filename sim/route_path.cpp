#include "route_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "input_error.h"

namespace clearance::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

bool IsCarLane(const LaneGeometry& l) { return l.allows_cars && !l.sidewalk && !l.bike_lane; }

const LaneGeometry* FindLane(const RoadModel& road, const std::string& id) {
  const auto it = road.lanes.find(id);
  return it == road.lanes.end() ? nullptr : &it->second;
}

struct Connection {
  std::string target;                  ///< non-internal lane on the next edge
  std::vector<std::string> internals;  ///< internal lanes in driving order
};

// Depth-first walk from `id` through internal lanes to a non-internal lane of `edge`.
// An internal lane without successors continues to `fallback` (the link's target).
bool Walk(const RoadModel& road, const std::string& id, const std::string& edge, const std::string& fallback,
          int depth, Connection* c) {
  if (depth > 16) return false;
  const LaneGeometry* l = FindLane(road, id);
  if (l == nullptr) return false;
  if (!l->internal) {
    if (l->edge != edge || !IsCarLane(*l)) return false;
    c->target = id;
    return true;
  }
  c->internals.push_back(id);
  // An internal lane's link may itself pass through a further internal lane (`via`, e.g. the
  // second half of a left turn behind an internal junction): follow it before the target.
  for (size_t j = 0; j < l->successors.size(); ++j) {
    const std::string via = j < l->via.size() ? l->via[j] : std::string();
    const bool ok = via.empty() ? Walk(road, l->successors[j], edge, fallback, depth + 1, c)
                                : Walk(road, via, edge, l->successors[j], depth + 1, c);
    if (ok) return true;
  }
  if (l->successors.empty() && !fallback.empty() && Walk(road, fallback, edge, "", depth + 1, c)) return true;
  c->internals.pop_back();
  return false;
}

// Every way from normal lane `from` onto a car lane of `edge`, one per target lane.
std::vector<Connection> Connections(const RoadModel& road, const LaneGeometry& from, const std::string& edge) {
  std::vector<Connection> out;
  for (size_t j = 0; j < from.successors.size(); ++j) {
    const std::string& succ = from.successors[j];
    const std::string via = j < from.via.size() ? from.via[j] : std::string();
    Connection c;
    const bool ok = via.empty() ? Walk(road, succ, edge, "", 0, &c) : Walk(road, via, edge, succ, 0, &c);
    if (!ok) continue;
    const bool seen = std::any_of(out.begin(), out.end(), [&](const Connection& o) { return o.target == c.target; });
    if (!seen) out.push_back(c);
  }
  return out;
}

const LaneGeometry& CheckedLane(const RoadModel& road, const std::string& id, const std::string& where) {
  const LaneGeometry* l = FindLane(road, id);
  if (l == nullptr) throw InputError(fmt::format("{}: lane '{}' is not in the road model", where, id));
  if (l->shape.size() < 2) {
    throw InputError(fmt::format("road.lanes['{}'].shape: needs at least 2 points, has {}", id, l->shape.size()));
  }
  for (const Point& p : l->shape) {
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) {
      throw InputError(fmt::format("road.lanes['{}'].shape: non-finite point", id));
    }
  }
  if (!std::isfinite(l->width) || l->width <= 0.0) {
    throw InputError(fmt::format("road.lanes['{}'].width: must be > 0, got {}", id, l->width));
  }
  return *l;
}

// Car lanes of a route edge, kerb-most (lowest index) first.
std::vector<const LaneGeometry*> CarLanes(const RoadModel& road, const std::vector<std::string>& route, size_t i) {
  const std::string& edge = route[i];
  const auto it = road.edge_lanes.find(edge);
  if (it == road.edge_lanes.end()) {
    throw InputError(fmt::format("route[{}]: edge '{}' is not in the road model", i, edge));
  }
  std::vector<const LaneGeometry*> out;
  for (const std::string& id : it->second) {
    const LaneGeometry& l = CheckedLane(road, id, fmt::format("road.edge_lanes['{}']", edge));
    if (IsCarLane(l) && !l.internal) out.push_back(&l);
  }
  if (out.empty()) throw InputError(fmt::format("route[{}]: edge '{}' has no lane open to cars", i, edge));
  std::stable_sort(out.begin(), out.end(),
                   [](const LaneGeometry* a, const LaneGeometry* b) { return a->index < b->index; });
  return out;
}

struct Closest {
  double distance;
  Point point;
};

Closest ClosestOnPolyline(const Polyline& line, const Point& q) {
  Closest best{std::numeric_limits<double>::infinity(), line.front()};
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Point a = line[i], d = line[i + 1] - line[i];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((q - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const Point c = a + t * d;
    const double dist = (q - c).norm();
    if (dist < best.distance) best = {dist, c};
  }
  return best;
}

struct Box {
  double x0, y0, x1, y1;
};

Box BoundingBox(const Polyline& line, double pad) {
  Box b{INFINITY, INFINITY, -INFINITY, -INFINITY};
  for (const Point& p : line) {
    b.x0 = std::min(b.x0, p.x());
    b.y0 = std::min(b.y0, p.y());
    b.x1 = std::max(b.x1, p.x());
    b.y1 = std::max(b.y1, p.y());
  }
  b.x0 -= pad;
  b.y0 -= pad;
  b.x1 += pad;
  b.y1 += pad;
  return b;
}

bool Intersects(const Box& a, const Box& b) { return a.x0 <= b.x1 && b.x0 <= a.x1 && a.y0 <= b.y1 && b.y0 <= a.y1; }

int Rank(Beyond b) {  // the most restrictive finding wins
  switch (b) {
    case Beyond::kSidewalk: return 3;
    case Beyond::kBikeLane: return 2;
    case Beyond::kDrivable: return 1;
    case Beyond::kNothing: return 0;
  }
  return 0;
}

}  // namespace

void RoutePathSettings::Validate(const std::string& where) const {
  auto positive = [&](double v, const char* name) {
    if (!std::isfinite(v) || v <= 0.0) throw InputError(fmt::format("{}.{}: must be > 0, got {}", where, name, v));
  };
  auto non_negative = [&](double v, const char* name) {
    if (!std::isfinite(v) || v < 0.0) throw InputError(fmt::format("{}.{}: must be >= 0, got {}", where, name, v));
  };
  positive(spacing, "spacing");
  non_negative(smoothing_length, "smoothing_length");
  positive(max_curvature, "max_curvature");
  non_negative(extension, "extension");
  positive(probe, "probe");
}

RoutePath::RoutePath(const RoadModel& road, const std::vector<std::string>& route,
                     const RoutePathSettings& settings) {
  settings.Validate("route_path");
  if (route.empty()) throw InputError("route: must name at least one edge");

  // Lanes from which the rest of the route is drivable, edge by edge from the end.
  const size_t n_edges = route.size();
  std::vector<std::vector<const LaneGeometry*>> feasible(n_edges);
  feasible[n_edges - 1] = CarLanes(road, route, n_edges - 1);
  for (size_t i = n_edges - 1; i-- > 0;) {
    for (const LaneGeometry* l : CarLanes(road, route, i)) {
      for (const Connection& c : Connections(road, *l, route[i + 1])) {
        const bool ok = std::any_of(feasible[i + 1].begin(), feasible[i + 1].end(),
                                    [&](const LaneGeometry* f) { return f->id == c.target; });
        if (ok) {
          feasible[i].push_back(l);
          break;
        }
      }
    }
    if (feasible[i].empty()) {
      throw InputError(fmt::format("route[{}] -> route[{}]: no car lane of edge '{}' connects to edge '{}'", i,
                                   i + 1, route[i], route[i + 1]));
    }
  }

  // Forward: the kerb-most feasible lane, then the kerb-most feasible target of each link.
  std::vector<std::string> chain;  // lane ids in driving order, internals included
  const LaneGeometry* cur = feasible[0].front();
  chain.push_back(cur->id);
  for (size_t i = 0; i + 1 < n_edges; ++i) {
    const Connection* best = nullptr;
    int best_index = std::numeric_limits<int>::max();
    const std::vector<Connection> cons = Connections(road, *cur, route[i + 1]);
    for (const Connection& c : cons) {
      const auto f = std::find_if(feasible[i + 1].begin(), feasible[i + 1].end(),
                                  [&](const LaneGeometry* l) { return l->id == c.target; });
      if (f != feasible[i + 1].end() && (*f)->index < best_index) {
        best = &c;
        best_index = (*f)->index;
      }
    }
    // feasible[i] guarantees a connection exists.
    for (const std::string& id : best->internals) chain.push_back(id);
    chain.push_back(best->target);
    cur = &road.lanes.at(best->target);
  }

  // Concatenate the centrelines; remember which piece every raw point starts.
  Polyline raw;
  std::vector<double> raw_s;        // arc length of raw points
  std::vector<double> piece_start;  // raw arc length where each piece begins
  for (const std::string& id : chain) {
    const LaneGeometry& l = CheckedLane(road, id, "route lanes");
    RoutePiece piece;
    piece.lane = l.id;
    piece.edge = l.edge;
    piece.internal = l.internal;
    piece.width = l.width;
    piece.speed_limit = l.speed_limit;
    pieces_.push_back(piece);
    piece_start.push_back(raw.empty() ? 0.0 : raw_s.back());
    for (const Point& p : l.shape) {
      if (!raw.empty() && (p - raw.back()).norm() < 1e-3) continue;
      raw_s.push_back(raw.empty() ? 0.0 : raw_s.back() + (p - raw.back()).norm());
      raw.push_back(p);
    }
  }
  if (raw.size() < 2) throw InputError("route: the route's lanes have zero length");
  const double raw_route_length = raw_s.back();
  if (settings.extension > 0.0) {
    const Point dir = (raw.back() - raw[raw.size() - 2]).normalized();
    raw.push_back(raw.back() + settings.extension * dir);
    raw_s.push_back(raw_s[raw_s.size() - 1] + settings.extension);
  }

  // Resample.
  const double raw_total = raw_s.back();
  const int n = std::max(2, static_cast<int>(std::ceil(raw_total / settings.spacing)));
  const double ds = raw_total / n;
  spacing_ = ds;
  Polyline rs(n + 1);
  std::vector<int> piece_of(n + 1);
  std::vector<bool> beyond(n + 1);
  {
    size_t seg = 0, piece = 0;
    for (int i = 0; i <= n; ++i) {
      const double s = std::min(i * ds, raw_total);
      while (seg + 2 < raw.size() && raw_s[seg + 1] < s) ++seg;
      const double len = raw_s[seg + 1] - raw_s[seg];
      const double t = len > 0.0 ? std::clamp((s - raw_s[seg]) / len, 0.0, 1.0) : 0.0;
      rs[i] = raw[seg] + t * (raw[seg + 1] - raw[seg]);
      while (piece + 1 < pieces_.size() && piece_start[piece + 1] <= s) ++piece;
      piece_of[i] = static_cast<int>(piece);
      beyond[i] = s > raw_route_length + 1e-9;
    }
  }

  // Smooth positions, then heading and curvature.
  const int h = std::max(1, static_cast<int>(std::lround(0.5 * settings.smoothing_length / ds)));
  auto window = [&](int i) { return std::min({h, i, n - i}); };
  Polyline ps(n + 1);
  for (int i = 0; i <= n; ++i) {
    const int m = settings.smoothing_length > 0.0 ? window(i) : 0;
    Point acc = Point::Zero();
    for (int j = i - m; j <= i + m; ++j) acc += rs[j];
    ps[i] = acc / (2 * m + 1);
  }
  samples_.resize(n + 1);
  double s_acc = 0.0;
  for (int i = 0; i <= n; ++i) {
    if (i > 0) s_acc += (ps[i] - ps[i - 1]).norm();
    samples_[i].position = ps[i];
    samples_[i].s = s_acc;
    samples_[i].piece = piece_of[i];
    samples_[i].beyond_end = beyond[i];
  }
  for (int i = 0; i <= n; ++i) {
    const int a = std::max(0, i - 1), b = std::min(n, i + 1);
    const Point d = ps[b] - ps[a];
    samples_[i].theta = std::atan2(d.y(), d.x());
    if (i > 0) {  // unwrap
      double th = samples_[i].theta;
      while (th - samples_[i - 1].theta > kPi) th -= 2 * kPi;
      while (th - samples_[i - 1].theta < -kPi) th += 2 * kPi;
      samples_[i].theta = th;
    }
  }
  std::vector<double> k_raw(n + 1);
  for (int i = 0; i <= n; ++i) {
    const int a = std::max(0, i - 1), b = std::min(n, i + 1);
    const double dsab = samples_[b].s - samples_[a].s;
    k_raw[i] = dsab > 0.0 ? (samples_[b].theta - samples_[a].theta) / dsab : 0.0;
  }
  for (int i = 0; i <= n; ++i) {
    const int m = settings.smoothing_length > 0.0 ? window(i) : 0;
    double acc = 0.0;
    for (int j = i - m; j <= i + m; ++j) acc += k_raw[j];
    samples_[i].kappa = std::clamp(acc / (2 * m + 1), -settings.max_curvature, settings.max_curvature);
  }

  // Route length in smoothed arc length; piece ranges.
  {
    const double f = raw_route_length / ds;
    const int i = std::min(n - 1, static_cast<int>(std::floor(f)));
    const double t = std::clamp(f - i, 0.0, 1.0);
    length_ = samples_[i].s + t * (samples_[i + 1].s - samples_[i].s);
  }
  for (auto& p : pieces_) p.s_begin = p.s_end = -1.0;
  for (const PathSample& smp : samples_) {
    if (smp.beyond_end) continue;
    RoutePiece& p = pieces_[smp.piece];
    if (p.s_begin < 0.0) p.s_begin = smp.s;
    p.s_end = smp.s;
  }
  for (size_t i = 0; i < pieces_.size(); ++i) {  // pieces shorter than a sample
    if (pieces_[i].s_begin < 0.0) pieces_[i].s_begin = pieces_[i].s_end = i > 0 ? pieces_[i - 1].s_end : 0.0;
  }
  pieces_.back().s_end = length_;

  // The road around every sample.
  std::vector<std::pair<const LaneGeometry*, Box>> boxes;  // std::map order: deterministic
  for (const auto& [id, lane] : road.lanes) {
    if (!lane.internal && lane.shape.size() >= 2) boxes.emplace_back(&lane, BoundingBox(lane.shape, 0.0));
  }
  std::vector<std::vector<const LaneGeometry*>> candidates(pieces_.size());
  for (size_t pi = 0; pi < pieces_.size(); ++pi) {
    if (pieces_[pi].internal) continue;
    const Box pb = BoundingBox(road.lanes.at(pieces_[pi].lane).shape, 15.0);
    for (const auto& [lane, box] : boxes) {
      if (lane->id != pieces_[pi].lane && Intersects(pb, box)) candidates[pi].push_back(lane);
    }
  }
  int last_route_sample = 0;
  for (int i = 0; i <= n; ++i) {
    PathSample& smp = samples_[i];
    if (smp.beyond_end) {
      const PathSample& last = samples_[last_route_sample];
      smp.left_edge = last.left_edge;
      smp.right_edge = last.right_edge;
      smp.left_beyond = last.left_beyond;
      smp.right_beyond = last.right_beyond;
      smp.left_far = last.left_far;
      smp.right_far = last.right_far;
      continue;
    }
    last_route_sample = i;
    const RoutePiece& piece = pieces_[smp.piece];
    const Point nrm(-std::sin(smp.theta), std::cos(smp.theta));
    const double d = (rs[i] - smp.position).dot(nrm);
    smp.left_edge = d + 0.5 * piece.width;
    smp.right_edge = d - 0.5 * piece.width;
    smp.left_far = smp.left_edge;
    smp.right_far = smp.right_edge;
    if (piece.internal) continue;
    for (const double side : {1.0, -1.0}) {
      const Point q = rs[i] + side * (0.5 * piece.width + settings.probe) * nrm;
      Beyond found = Beyond::kNothing;
      double far = side > 0 ? smp.left_edge : smp.right_edge;
      for (const LaneGeometry* l : candidates[smp.piece]) {
        const Closest c = ClosestOnPolyline(l->shape, q);
        if (c.distance > 0.5 * l->width) continue;
        const Beyond kind = l->sidewalk    ? Beyond::kSidewalk
                            : l->bike_lane ? Beyond::kBikeLane
                            : l->allows_cars ? Beyond::kDrivable
                                             : Beyond::kNothing;
        const double lane_far = (c.point - smp.position).dot(nrm) + side * 0.5 * l->width;
        if (Rank(kind) > Rank(found)) {
          found = kind;
          far = lane_far;
        } else if (kind == found && side * (lane_far - far) < 0.0) {
          far = lane_far;  // the nearer far edge of two overlapping candidates
        }
      }
      if (side > 0) {
        smp.left_beyond = found;
        smp.left_far = std::max(far, smp.left_edge);
      } else {
        smp.right_beyond = found;
        smp.right_far = std::min(far, smp.right_edge);
      }
    }
  }

  // Distance to the nearest internal lane, along the path.
  const double kFar = 1e9;
  std::vector<double> behind(n + 1, kFar), ahead(n + 1, kFar);
  for (int i = 0; i <= n; ++i) {
    if (!samples_[i].beyond_end && pieces_[samples_[i].piece].internal) {
      behind[i] = 0.0;
    } else if (i > 0) {
      behind[i] = behind[i - 1] + (samples_[i].s - samples_[i - 1].s);
    }
  }
  for (int i = n; i >= 0; --i) {
    if (!samples_[i].beyond_end && pieces_[samples_[i].piece].internal) {
      ahead[i] = 0.0;
    } else if (i < n) {
      ahead[i] = ahead[i + 1] + (samples_[i + 1].s - samples_[i].s);
    }
  }
  for (int i = 0; i <= n; ++i) samples_[i].junction_distance = std::min({behind[i], ahead[i], kFar});
}

int RoutePath::SampleIndex(double s) const {
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), s,
                                   [](double v, const PathSample& p) { return v < p.s; });
  int i = static_cast<int>(it - samples_.begin()) - 1;
  i = std::clamp(i, 0, static_cast<int>(samples_.size()) - 1);
  if (i + 1 < static_cast<int>(samples_.size()) && (samples_[i + 1].s - s) < (s - samples_[i].s)) ++i;
  return i;
}

const PathSample& RoutePath::SampleAt(double s) const { return samples_[SampleIndex(s)]; }

ReferencePose RoutePath::At(double s) const {
  s = std::clamp(s, 0.0, total_length());
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), s,
                                   [](double v, const PathSample& p) { return v < p.s; });
  const int i = std::clamp(static_cast<int>(it - samples_.begin()) - 1, 0, static_cast<int>(samples_.size()) - 2);
  const PathSample& a = samples_[i];
  const PathSample& b = samples_[i + 1];
  const double len = b.s - a.s;
  const double t = len > 0.0 ? std::clamp((s - a.s) / len, 0.0, 1.0) : 0.0;
  ReferencePose r;
  r.x = a.position.x() + t * (b.position.x() - a.position.x());
  r.y = a.position.y() + t * (b.position.y() - a.position.y());
  r.theta = WrapAngle(a.theta + t * (b.theta - a.theta));
  r.kappa = a.kappa + t * (b.kappa - a.kappa);
  return r;
}

double RoutePath::Project(const Point& p, double s_lo, double s_hi) const {
  const int last = static_cast<int>(samples_.size()) - 1;
  const int i0 = std::clamp(SampleIndex(s_lo) - 1, 0, last - 1);
  const int i1 = std::clamp(SampleIndex(s_hi) + 1, i0 + 1, last);
  double best_d = std::numeric_limits<double>::infinity(), best_s = samples_[i0].s;
  for (int i = i0; i < i1; ++i) {
    const Point a = samples_[i].position, d = samples_[i + 1].position - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    const double dist = (p - (a + t * d)).squaredNorm();
    if (dist < best_d) {
      best_d = dist;
      best_s = samples_[i].s + t * (samples_[i + 1].s - samples_[i].s);
    }
  }
  return best_s;
}

double RoutePath::Lateral(const Point& p, double s) const {
  const ReferencePose r = At(s);
  return -(p.x() - r.x) * std::sin(r.theta) + (p.y() - r.y) * std::cos(r.theta);
}

Polyline RoutePath::Centreline() const {
  Polyline out;
  for (const PathSample& s : samples_) {
    if (!s.beyond_end) out.push_back(s.position);
  }
  return out;
}

}  // namespace clearance::sim
