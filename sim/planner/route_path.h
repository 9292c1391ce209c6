#pragma once
// The ego's route as one smooth path: the centrelines of the route's car lanes chained through
// the junction-internal lanes, resampled at a fine spacing, smoothed so heading and curvature
// are continuous, and annotated per sample with the road around it (lane edges, what lies beyond
// each edge, distance to the nearest junction).
//
// Lane choice and lane changes: lane_chain.h; a lane change is part of the path's geometry (the
// blend of lane_change.h between the two lanes' centrelines), and along it the lane edges are
// those of a lane of the blended width centred on the blended line. What lies beyond an edge is found geometrically (a probe point just outside the lane, tested
// against every lane's centreline and width), so it works on any network and either traffic
// side: nothing here assumes where the kerb is.
//
// Smoothing: positions are averaged over a window of `smoothing_length` (symmetric, shrinking
// at the ends so the end points stay put), heading θ = atan2 of the central difference,
// κ = dθ/ds averaged over the same window and clipped to ±max_curvature. On a circle of
// radius R a window L moves the path inward by ≈ L²/(24 R) (1.7 cm for L = 4 m, R = 20 m).

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "lane_chain.h"
#include "road_model.h"
#include "tracking_error.h"

namespace clearance::sim {

struct RoutePathSettings {
  double spacing = 0.5;           ///< resampling step [m]
  double smoothing_length = 4.0;  ///< averaging window for positions and curvature [m]
  double max_curvature = 0.2;     ///< |κ| of the path is clipped here [1/m] (vehicle limit)
  double extension = 60.0;        ///< straight continuation past the route's end [m]
  double probe = 0.25;            ///< how far outside a lane edge the neighbour probe sits [m]
  void Validate(const std::string& where) const;
};

/// What the body of the ego would drive onto beyond a lane edge.
enum class Beyond {
  kNothing,   ///< off the network, or a lane closed to cars that is no bike lane: a hard edge
  kSidewalk,  ///< a kerb: hard edge
  kBikeLane,  ///< a painted bike lane
  kDrivable,  ///< another car lane (same direction or oncoming)
};

/// One route lane (or internal lane) along the path.
struct RoutePiece {
  std::string lane;
  std::string edge;
  bool internal = false;
  double width = 0.0;        ///< [m]
  double speed_limit = 0.0;  ///< [m/s]
  double s_begin = 0.0;      ///< [m] along the path
  double s_end = 0.0;
};

/// A lane change along the path: the reference moves from `from_lane` to `to_lane` between
/// s_begin and s_end (the blend w of lane_change.h).
struct PathLaneChange {
  std::string from_lane, to_lane;
  double s_begin = 0.0, s_end = 0.0;  ///< [m] along the path
  double offset = 0.0;  ///< the target lane's centre from the source lane's, at s_begin (+ left) [m]
  double from_width = 0.0, to_width = 0.0;
  /// w at arc length s: 0 before the transition, 1 after it.
  double Blend(double s) const;
  /// Lateral position (+ left) of the target lane's centre relative to the path at s: offset
  /// before the transition, 0 after it.
  double TargetOffset(double s) const { return offset * (1.0 - Blend(s)); }
};

/// A sample of the path. Lateral quantities are e (+ left of travel) relative to this sample.
struct PathSample {
  Point position = Point::Zero();
  double s = 0.0;      ///< arc length from the route start [m]
  double theta = 0.0;  ///< heading [rad], unwrapped along the path
  double kappa = 0.0;  ///< curvature [1/m]
  int piece = 0;       ///< index into pieces(); the last piece on the extension
  bool beyond_end = false;  ///< on the straight extension past the route end
  double left_edge = 0.0;   ///< lane edges (the raw centreline ± width/2)
  double right_edge = 0.0;
  Beyond left_beyond = Beyond::kNothing, right_beyond = Beyond::kNothing;
  double left_far = 0.0;    ///< far edge of the lane beyond the left edge (= left_edge if none)
  double right_far = 0.0;
  double junction_distance = 0.0;  ///< along the path to the nearest internal lane [m], 0 inside
};

class RoutePath {
 public:
  /// InputError (naming route[i] and the edge) if the route is empty, an edge is missing or has
  /// no lane open to cars, consecutive edges are not connected, a lane change does not fit
  /// (lane_chain.h), or a lane shape is degenerate.
  RoutePath(const RoadModel& road, const std::vector<std::string>& route, const RoutePathSettings& settings,
            const LanePlanOptions& lanes = {});

  /// Length of the route (without the extension) [m].
  double length() const { return length_; }
  /// Length including the extension [m].
  double total_length() const { return samples_.back().s; }
  const std::vector<PathSample>& samples() const { return samples_; }
  const std::vector<RoutePiece>& pieces() const { return pieces_; }
  /// The lane changes, in driving order.
  const std::vector<PathLaneChange>& lane_changes() const { return lane_changes_; }
  /// The first lane change that ends after arc length s, nullptr if none.
  const PathLaneChange* NextLaneChange(double s) const;

  /// Pose on the path at arc length s (clamped to [0, total_length]), linearly interpolated.
  ReferencePose At(double s) const;
  /// The component of velocity v along the path's heading at s (+ along the route) [m/s].
  double Along(double s, const Point& v) const;
  /// The sample nearest to arc length s.
  const PathSample& SampleAt(double s) const;
  int SampleIndex(double s) const;
  const RoutePiece& PieceAt(double s) const { return pieces_[SampleAt(s).piece]; }

  /// Arc length of the point of the path nearest to p, searching s in [s_lo, s_hi].
  double Project(const Point& p, double s_lo, double s_hi) const;
  /// Over the whole path.
  double Project(const Point& p) const { return Project(p, 0.0, total_length()); }
  /// The same for four points (a footprint's corners) over one window, in one pass.
  std::array<double, 4> Project(const std::array<Point, 4>& p, double s_lo, double s_hi) const;
  /// Signed lateral offset of p from the path point at s (+ left).
  double Lateral(const Point& p, double s) const;

  /// The smoothed path as a polyline (route part only).
  Polyline Centreline() const;

 private:
  // The steps of the constructor, in order.
  struct Raw;
  Raw ChainCentrelines(const RoadModel& road, const LanePlan& plan, double extension);
  Polyline Resample(const Raw& raw, double spacing);
  void Smooth(const Polyline& resampled, const RoutePathSettings& settings);
  void SetLengths(const Raw& raw);
  void AnnotateRoad(const RoadModel& road, const Polyline& resampled, double probe);
  void AnnotateJunctionDistances();
  int UpperIndex(double s) const;
  std::pair<int, int> SegmentWindow(double s_lo, double s_hi) const;
  struct Nearest {
    double distance2;  // squared distance [m²]
    int segment;
    double s;  // arc length of the nearest point [m]
  };
  template <size_t n>
  void NearestOnSegments(const std::array<Point, n>& p, int first, int end, std::array<Nearest, n>* best) const;

  std::vector<RoutePiece> pieces_;
  std::vector<PathSample> samples_;
  std::vector<PathLaneChange> lane_changes_;
  double length_ = 0.0;
  double spacing_ = 0.5;
  double mean_spacing_ = 0.0;  // total arc length / segments: UpperIndex's first guess
  // Segments kBlock·b .. kBlock·b + kBlock − 1 lie in the circle blocks_[b]: Project's pruning.
  static constexpr int kBlock = 8;
  struct Block {
    Point centre;
    double radius;
  };
  std::vector<Block> blocks_;
};

}  // namespace clearance::sim
