#include "route_path.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "angles.h"
#include "errors.h"
#include "lane_chain.h"
#include "validation.h"

namespace clearance::sim {
namespace {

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

Beyond KindOf(const LaneGeometry& l) {
  return l.sidewalk ? Beyond::kSidewalk : l.bike_lane ? Beyond::kBikeLane : l.allows_cars ? Beyond::kDrivable
                                                                                          : Beyond::kNothing;
}

}  // namespace

void RoutePathSettings::Validate(const std::string& where) const {
  RequirePositive(spacing, where + ".spacing");
  RequireNonNegative(smoothing_length, where + ".smoothing_length");
  RequirePositive(max_curvature, where + ".max_curvature");
  RequireNonNegative(extension, where + ".extension");
  RequirePositive(probe, where + ".probe");
}

/// The chained lane centrelines before resampling.
struct RoutePath::Raw {
  Polyline points;
  std::vector<double> s;            ///< arc length of each point
  std::vector<double> piece_start;  ///< raw arc length where each piece begins
  double route_length = 0.0;        ///< without the extension
  /// Lane changes with s_begin/s_end in raw arc length (converted by SetLengths).
  std::vector<PathLaneChange> changes;

  void Append(const Point& p) {
    if (!points.empty() && (p - points.back()).norm() < 1e-3) return;
    s.push_back(points.empty() ? 0.0 : s.back() + (p - points.back()).norm());
    points.push_back(p);
  }
  double end() const { return points.empty() ? 0.0 : s.back(); }
};

double PathLaneChange::Blend(double s) const {
  if (s_end <= s_begin) return s < s_begin ? 0.0 : 1.0;
  return LaneChangeBlend((s - s_begin) / (s_end - s_begin));
}

const PathLaneChange* RoutePath::NextLaneChange(double s) const {
  for (const PathLaneChange& c : lane_changes_) {
    if (c.s_end > s) return &c;
  }
  return nullptr;
}

RoutePath::RoutePath(const RoadModel& road, const std::vector<std::string>& route,
                     const RoutePathSettings& settings, const LanePlanOptions& lanes) {
  settings.Validate("route_path");
  const Raw raw = ChainCentrelines(road, PlanLanes(road, route, lanes), settings.extension);
  const Polyline resampled = Resample(raw, settings.spacing);
  Smooth(resampled, settings);
  SetLengths(raw);
  AnnotateRoad(road, resampled, settings.probe);
  AnnotateJunctionDistances();
}

// Concatenates the centrelines (one piece per lane; a lane change blends the two lanes of its
// edge and the second lane's piece begins halfway through it) and adds the straight extension.
RoutePath::Raw RoutePath::ChainCentrelines(const RoadModel& road, const LanePlan& plan, double extension) {
  Raw raw;
  auto add_piece = [&](const LaneGeometry& l, double raw_start) {
    RoutePiece piece;
    piece.lane = l.id;
    piece.edge = l.edge;
    piece.internal = l.internal;
    piece.width = l.width;
    piece.speed_limit = l.speed_limit;
    pieces_.push_back(piece);
    raw.piece_start.push_back(raw_start);
  };
  size_t next_change = 0;
  for (size_t j = 0; j < plan.lanes.size(); ++j) {
    const LaneGeometry& l = CheckedLane(road, plan.lanes[j], "route lanes");
    if (next_change < plan.changes.size() && plan.changes[next_change].index == j) {
      const PlannedLaneChange& ch = plan.changes[next_change++];
      const LaneGeometry& b = CheckedLane(road, plan.lanes[j + 1], "route lanes");
      const double len_a = PolylineLength(l.shape), len_b = PolylineLength(b.shape);
      add_piece(l, raw.end());
      // Lane a up to the transition, the blend, lane b after it (same fraction of the edge).
      double acc = 0.0;
      for (size_t k = 0; k < l.shape.size(); ++k) {
        if (k > 0) acc += (l.shape[k] - l.shape[k - 1]).norm();
        if (acc < ch.begin - 1e-6) raw.Append(l.shape[k]);
      }
      const PolylinePoint a0 = PointAlong(l.shape, ch.begin);
      const PolylinePoint b0 = PointAlong(b.shape, ch.begin / len_a * len_b);
      PathLaneChange info;
      info.from_lane = l.id;
      info.to_lane = b.id;
      info.from_width = l.width;
      info.to_width = b.width;
      info.offset = (b0.point - a0.point).dot(Point(-std::sin(a0.heading), std::cos(a0.heading)));
      const int n = std::max(8, static_cast<int>(std::ceil((ch.end - ch.begin) / 0.25)));
      double raw_mid = 0.0;
      for (int k = 0; k <= n; ++k) {
        const double tau = static_cast<double>(k) / n;
        const double u = (ch.begin + tau * (ch.end - ch.begin)) / len_a;
        const double w = LaneChangeBlend(tau);
        raw.Append((1.0 - w) * PointAlong(l.shape, u * len_a).point + w * PointAlong(b.shape, u * len_b).point);
        if (k == 0) info.s_begin = raw.end();
        if (2 * k <= n) raw_mid = raw.end();
      }
      info.s_end = raw.end();
      raw.changes.push_back(info);
      add_piece(b, raw_mid);
      acc = 0.0;
      const double b_end = ch.end / len_a * len_b;
      for (size_t k = 0; k < b.shape.size(); ++k) {
        if (k > 0) acc += (b.shape[k] - b.shape[k - 1]).norm();
        if (acc > b_end + 1e-6) raw.Append(b.shape[k]);
      }
      ++j;
      continue;
    }
    add_piece(l, raw.points.empty() ? 0.0 : raw.s.back());
    for (const Point& p : l.shape) raw.Append(p);
  }
  if (raw.points.size() < 2) throw InputError("route: the route's lanes have zero length");
  raw.route_length = raw.s.back();
  if (extension > 0.0) {
    const Point dir = (raw.points.back() - raw.points[raw.points.size() - 2]).normalized();
    raw.points.push_back(raw.points.back() + extension * dir);
    raw.s.push_back(raw.s[raw.s.size() - 1] + extension);
  }
  return raw;
}

// Equal steps of about `spacing`; fills samples_ (piece, beyond_end) and returns the points.
Polyline RoutePath::Resample(const Raw& raw, double spacing) {
  const double raw_total = raw.s.back();
  const int n = std::max(2, static_cast<int>(std::ceil(raw_total / spacing)));
  const double ds = raw_total / n;
  spacing_ = ds;
  Polyline rs(n + 1);
  samples_.assign(n + 1, PathSample{});
  size_t seg = 0, piece = 0;
  for (int i = 0; i <= n; ++i) {
    const double s = std::min(i * ds, raw_total);
    while (seg + 2 < raw.points.size() && raw.s[seg + 1] < s) ++seg;
    const double len = raw.s[seg + 1] - raw.s[seg];
    const double t = len > 0.0 ? std::clamp((s - raw.s[seg]) / len, 0.0, 1.0) : 0.0;
    rs[i] = raw.points[seg] + t * (raw.points[seg + 1] - raw.points[seg]);
    while (piece + 1 < pieces_.size() && raw.piece_start[piece + 1] <= s) ++piece;
    samples_[i].piece = static_cast<int>(piece);
    samples_[i].beyond_end = s > raw.route_length + 1e-9;
  }
  return rs;
}

// Positions averaged over the window, then heading (unwrapped) and averaged curvature.
void RoutePath::Smooth(const Polyline& rs, const RoutePathSettings& settings) {
  const int n = static_cast<int>(rs.size()) - 1;
  const int h = std::max(1, static_cast<int>(std::lround(0.5 * settings.smoothing_length / spacing_)));
  auto window = [&](int i) { return settings.smoothing_length > 0.0 ? std::min({h, i, n - i}) : 0; };
  Polyline ps(n + 1);
  for (int i = 0; i <= n; ++i) {
    const int m = window(i);
    Point acc = Point::Zero();
    for (int j = i - m; j <= i + m; ++j) acc += rs[j];
    ps[i] = acc / (2 * m + 1);
  }
  double s_acc = 0.0;
  for (int i = 0; i <= n; ++i) {
    if (i > 0) s_acc += (ps[i] - ps[i - 1]).norm();
    samples_[i].position = ps[i];
    samples_[i].s = s_acc;
  }
  mean_spacing_ = n > 0 ? s_acc / n : 0.0;
  blocks_.clear();
  for (int first = 0; first < n; first += kBlock) {  // segments first .. first + kBlock - 1
    const int end = std::min(n, first + kBlock);
    Block b{0.5 * (ps[first] + ps[end]), 0.0};
    for (int i = first; i <= end; ++i) b.radius = std::max(b.radius, (ps[i] - b.centre).norm());
    b.radius *= 1.0 + 1e-12;
    blocks_.push_back(b);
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
    const int m = window(i);
    double acc = 0.0;
    for (int j = i - m; j <= i + m; ++j) acc += k_raw[j];
    samples_[i].kappa = std::clamp(acc / (2 * m + 1), -settings.max_curvature, settings.max_curvature);
  }
}

// The route length in smoothed arc length and each piece's range.
void RoutePath::SetLengths(const Raw& raw) {
  const int n = static_cast<int>(samples_.size()) - 1;
  const double f = raw.route_length / spacing_;
  const int i = std::min(n - 1, static_cast<int>(std::floor(f)));
  const double t = std::clamp(f - i, 0.0, 1.0);
  length_ = samples_[i].s + t * (samples_[i + 1].s - samples_[i].s);
  for (auto& p : pieces_) p.s_begin = p.s_end = -1.0;
  for (const PathSample& smp : samples_) {
    if (smp.beyond_end) continue;
    RoutePiece& p = pieces_[smp.piece];
    if (p.s_begin < 0.0) p.s_begin = smp.s;
    p.s_end = smp.s;
  }
  for (size_t k = 0; k < pieces_.size(); ++k) {  // pieces shorter than a sample
    if (pieces_[k].s_begin < 0.0) pieces_[k].s_begin = pieces_[k].s_end = k > 0 ? pieces_[k - 1].s_end : 0.0;
  }
  pieces_.back().s_end = length_;
  auto path_s = [&](double raw_s) {
    const double g = raw_s / spacing_;
    const int j = std::clamp(static_cast<int>(std::floor(g)), 0, n - 1);
    const double u = std::clamp(g - j, 0.0, 1.0);
    return samples_[j].s + u * (samples_[j + 1].s - samples_[j].s);
  };
  for (PathLaneChange c : raw.changes) {
    c.s_begin = path_s(c.s_begin);
    c.s_end = path_s(c.s_end);
    lane_changes_.push_back(c);
  }
}

// Lane edges at every sample and what lies beyond them, found by a probe point just outside
// each edge tested against the lanes near the piece.
void RoutePath::AnnotateRoad(const RoadModel& road, const Polyline& rs, double probe) {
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
  const int n = static_cast<int>(samples_.size()) - 1;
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
    // In a lane change: a lane of the blended width on the blended line, probed against both lanes.
    double width = piece.width;
    std::vector<const LaneGeometry*> changing;
    for (const PathLaneChange& c : lane_changes_) {
      if (smp.s < c.s_begin || smp.s > c.s_end) continue;
      const double w = c.Blend(smp.s);
      width = (1.0 - w) * c.from_width + w * c.to_width;
      changing = {&road.lanes.at(c.from_lane), &road.lanes.at(c.to_lane)};
    }
    smp.left_edge = d + 0.5 * width;
    smp.right_edge = d - 0.5 * width;
    smp.left_far = smp.left_edge;
    smp.right_far = smp.right_edge;
    if (piece.internal) continue;
    std::vector<const LaneGeometry*> probed = candidates[smp.piece];
    probed.insert(probed.end(), changing.begin(), changing.end());
    for (const double side : {1.0, -1.0}) {
      const Point q = rs[i] + side * (0.5 * width + probe) * nrm;
      Beyond found = Beyond::kNothing;
      double far = side > 0 ? smp.left_edge : smp.right_edge;
      for (const LaneGeometry* l : probed) {
        const ClosestPoint c = ClosestOnPolyline(l->shape, q);
        if (c.distance > 0.5 * l->width) continue;
        const Beyond kind = KindOf(*l);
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
}

// Distance along the path to the nearest internal lane (0 inside one).
void RoutePath::AnnotateJunctionDistances() {
  const int n = static_cast<int>(samples_.size()) - 1;
  const double kFar = 1e9;
  auto internal = [&](int i) { return !samples_[i].beyond_end && pieces_[samples_[i].piece].internal; };
  std::vector<double> behind(n + 1, kFar), ahead(n + 1, kFar);
  for (int i = 0; i <= n; ++i) {
    if (internal(i)) {
      behind[i] = 0.0;
    } else if (i > 0) {
      behind[i] = behind[i - 1] + (samples_[i].s - samples_[i - 1].s);
    }
  }
  for (int i = n; i >= 0; --i) {
    if (internal(i)) {
      ahead[i] = 0.0;
    } else if (i < n) {
      ahead[i] = ahead[i + 1] + (samples_[i + 1].s - samples_[i].s);
    }
  }
  for (int i = 0; i <= n; ++i) samples_[i].junction_distance = std::min({behind[i], ahead[i], kFar});
}

// The first sample with arc length > s (std::upper_bound's answer): a few steps from the sample
// the mean spacing predicts on the near-uniform samples, else the binary search.
int RoutePath::UpperIndex(double s) const {
  const int n = static_cast<int>(samples_.size());
  if (std::abs(s) < 1e12 && mean_spacing_ > 0.0) {  // not NaN or huge
    int g = static_cast<int>(std::clamp(std::floor(s / mean_spacing_) + 1.0, 0.0, static_cast<double>(n)));
    for (int step = 0; step < 8; ++step) {
      if (g < n && samples_[g].s <= s) {
        ++g;
      } else if (g > 0 && samples_[g - 1].s > s) {
        --g;
      } else {
        return g;
      }
    }
  }
  return static_cast<int>(std::upper_bound(samples_.begin(), samples_.end(), s,
                                           [](double v, const PathSample& q) { return v < q.s; }) -
                          samples_.begin());
}

int RoutePath::SampleIndex(double s) const {
  int i = UpperIndex(s) - 1;
  i = std::clamp(i, 0, static_cast<int>(samples_.size()) - 1);
  if (i + 1 < static_cast<int>(samples_.size()) && (samples_[i + 1].s - s) < (s - samples_[i].s)) ++i;
  return i;
}

const PathSample& RoutePath::SampleAt(double s) const { return samples_[SampleIndex(s)]; }

ReferencePose RoutePath::At(double s) const {
  s = std::clamp(s, 0.0, total_length());
  const int i = std::clamp(UpperIndex(s) - 1, 0, static_cast<int>(samples_.size()) - 2);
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

double RoutePath::Along(double s, const Point& v) const {
  const double th = At(s).theta;
  return v.x() * std::cos(th) + v.y() * std::sin(th);
}

// The segments i0 .. i1 − 1 that a search over [s_lo, s_hi] scans.
std::pair<int, int> RoutePath::SegmentWindow(double s_lo, double s_hi) const {
  const int last = static_cast<int>(samples_.size()) - 1;
  const int i0 = std::clamp(SampleIndex(s_lo) - 1, 0, last - 1);
  return {i0, std::clamp(SampleIndex(s_hi) + 1, i0 + 1, last)};
}

// For each point, the nearest point of segments first .. end − 1, where it is nearer than
// (*best)[j], or as near on an earlier segment: a scan in any order of the segments ends with
// the first of the nearest, as one in order does.
template <size_t n>
void RoutePath::NearestOnSegments(const std::array<Point, n>& p, int first, int end,
                                  std::array<Nearest, n>* best) const {
  for (int i = first; i < end; ++i) {
    const Point a = samples_[i].position, d = samples_[i + 1].position - a;
    const double len2 = d.squaredNorm();
    for (size_t j = 0; j < n; ++j) {
      const double t = len2 > 0.0 ? std::clamp((p[j] - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      const double dist = (p[j] - (a + t * d)).squaredNorm();
      Nearest& b = (*best)[j];
      if (dist < b.distance2 || (dist == b.distance2 && i < b.segment)) {
        b = {dist, i, samples_[i].s + t * (samples_[i + 1].s - samples_[i].s)};
      }
    }
  }
}

// Over a long window the block of segments at its middle first, then only the blocks whose
// bounding circle comes nearer than the best distance so far (with a rounding margin): every
// segment as near as the best is still visited, so the answer is the full scan's, and for a
// point far from the path most blocks are skipped.
double RoutePath::Project(const Point& p, double s_lo, double s_hi) const {
  const std::pair<int, int> window = SegmentWindow(s_lo, s_hi);
  const int i0 = window.first, i1 = window.second;  // not a structured binding: the lambda below uses them
  std::array<Nearest, 1> best{Nearest{std::numeric_limits<double>::infinity(), i1, samples_[i0].s}};
  if (i1 - i0 < 3 * kBlock || !p.allFinite()) {
    NearestOnSegments<1>({p}, i0, i1, &best);
    return best[0].s;
  }
  auto visit = [&](int block) {
    NearestOnSegments<1>({p}, std::max(i0, block * kBlock), std::min(i1, (block + 1) * kBlock), &best);
  };
  const int middle = (i0 + i1) / 2 / kBlock;
  visit(middle);
  const double margin = 1e-6 * (1.0 + std::abs(p.x()) + std::abs(p.y()));
  for (int b = i0 / kBlock; b * kBlock < i1; ++b) {
    if (b == middle) continue;
    if ((p - blocks_[b].centre).norm() - blocks_[b].radius <= std::sqrt(best[0].distance2) + margin) visit(b);
  }
  return best[0].s;
}

std::array<double, 4> RoutePath::Project(const std::array<Point, 4>& p, double s_lo, double s_hi) const {
  const std::pair<int, int> window = SegmentWindow(s_lo, s_hi);
  const int i0 = window.first, i1 = window.second;
  std::array<Nearest, 4> best;
  best.fill(Nearest{std::numeric_limits<double>::infinity(), i1, samples_[i0].s});
  NearestOnSegments<4>(p, i0, i1, &best);
  return {best[0].s, best[1].s, best[2].s, best[3].s};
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
