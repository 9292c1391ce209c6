#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include "errors.h"
#include "planner_fixtures.h"
#include "route_path.h"

using namespace clearance;
using namespace clearance::sim;
using namespace clearance::testing;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST_CASE("route path: a straight street follows the kerb-most car lane") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand);
  const double k = road.kerb_sign();
  const RoutePath path(road, {"AB"}, RoutePathSettings{});
  REQUIRE(path.pieces().size() == 1);
  CHECK(path.pieces()[0].lane == "AB_2");
  CHECK(path.length() == Approx(100.0).margin(1e-6));
  for (const PathSample& s : path.samples()) {
    CHECK(s.position.y() == Approx(k * 1.6).margin(1e-9));
    CHECK(s.theta == Approx(0.0).margin(1e-9));
    CHECK(s.kappa == Approx(0.0).margin(1e-9));
  }
  // Beyond the kerb-side edge the bike lane, beyond the centre-side edge the oncoming lane.
  const PathSample& m = path.SampleAt(50.0);
  CHECK(m.left_edge == Approx(1.6).margin(1e-9));
  CHECK(m.right_edge == Approx(-1.6).margin(1e-9));
  const Beyond kerb = lefthand ? m.left_beyond : m.right_beyond;
  const Beyond centre = lefthand ? m.right_beyond : m.left_beyond;
  const double kerb_far = lefthand ? m.left_far : m.right_far;
  const double centre_far = lefthand ? m.right_far : m.left_far;
  CHECK(kerb == Beyond::kBikeLane);
  CHECK(centre == Beyond::kDrivable);
  CHECK(kerb_far == Approx(k * (1.6 + kBikeWidth)).margin(1e-9));
  CHECK(centre_far == Approx(-k * (1.6 + kCarWidth)).margin(1e-9));
  CHECK(m.junction_distance > 1e6);  // no junction on this route
}

TEST_CASE("route path: without a bike lane the kerb side is a sidewalk") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 100.0, /*bike=*/false);
  const RoutePath path(road, {"BA"}, RoutePathSettings{});
  const PathSample& m = path.SampleAt(50.0);
  CHECK((lefthand ? m.left_beyond : m.right_beyond) == Beyond::kSidewalk);
  CHECK((lefthand ? m.right_beyond : m.left_beyond) == Beyond::kDrivable);
  // BA runs toward −x.
  CHECK(std::cos(m.theta) == Approx(-1.0).margin(1e-9));
}

TEST_CASE("route path: an L-junction chains through the internal lane with continuous curvature") {
  const bool lefthand = GENERATE(true, false);
  const double turn = GENERATE(1.0, -1.0);
  CAPTURE(lefthand, turn);
  const double R = 20.0;
  const RoadModel road = LJunction(lefthand, turn, R);
  const RoutePath path(road, {"AJ", "JB"}, RoutePathSettings{});
  REQUIRE(path.pieces().size() == 3);
  CHECK(path.pieces()[0].lane == "AJ_2");
  CHECK(path.pieces()[1].lane == ":J_0_0");
  CHECK(path.pieces()[1].internal);
  CHECK(path.pieces()[2].lane == "JB_2");
  // Length: 50 + a polyline quarter circle (slightly shorter than πR/2) + 80.
  CHECK(path.length() == Approx(50.0 + kPi * R / 2 + 80.0).margin(0.2));

  const RoutePiece& arc = path.pieces()[1];
  const double s_mid = 0.5 * (arc.s_begin + arc.s_end);
  CHECK(path.At(s_mid).kappa == Approx(turn / R).epsilon(0.10));
  CHECK(path.At(path.length()).theta == Approx(turn * kPi / 2).margin(1e-3));

  const Point centre(50, turn * R);
  double max_dk = 0.0;
  const auto& smp = path.samples();
  for (size_t i = 0; i < smp.size(); ++i) {
    CHECK(std::abs(smp[i].kappa) <= 0.2 + 1e-12);
    if (i > 0) max_dk = std::max(max_dk, std::abs(smp[i].kappa - smp[i - 1].kappa));
    if (smp[i].beyond_end) continue;
    if (path.pieces()[smp[i].piece].internal) {
      // On the circle within 10 cm: the 10° chords of the lane shape sag by R(1 − cos 5°) = 7.6 cm,
      // the smoothing window adds ≈ L²/(24R) = 3 cm at most.
      CHECK(std::abs((smp[i].position - centre).norm() - R) < 0.10);
      CHECK(smp[i].junction_distance == 0.0);
    }
  }
  CHECK(max_dk < 0.01);  // per 0.5 m sample: no jump of the curvature at the lane joints
  CHECK(path.SampleAt(40.0).junction_distance == Approx(10.0).margin(0.6));
}

TEST_CASE("route path: curvature is clipped to the vehicle's bound in a tight corner") {
  const RoadModel road = LJunction(true, 1.0, /*radius=*/3.0, /*arc_points=*/6);
  const RoutePath path(road, {"AJ", "JB"}, RoutePathSettings{});
  double max_k = 0.0;
  for (const PathSample& s : path.samples()) max_k = std::max(max_k, std::abs(s.kappa));
  CHECK(max_k == Approx(0.2).margin(1e-12));
}

TEST_CASE("route path: projection is the arc length of the nearest point, lateral + left") {
  const RoadModel road = StraightStreet(true);
  const RoutePath path(road, {"AB"}, RoutePathSettings{});
  const double s = path.Project(Point(30.0, 1.6 + 0.7));
  CHECK(s == Approx(30.0).margin(1e-9));
  CHECK(path.Lateral(Point(30.0, 1.6 + 0.7), s) == Approx(0.7).margin(1e-9));
  CHECK(path.Project(Point(30.0, 1.6), 40.0, 60.0) == Approx(39.5).margin(0.6));  // stays in its window
}

TEST_CASE("route path: the pruned and four-point projections are exactly the scan of every segment") {
  // The reference: every segment of the window in order, the first of equally near ones.
  const RoadModel road = LJunction(true, 1.0, 20.0);
  const RoutePath path(road, {"AJ", "JB"}, RoutePathSettings{});
  const auto& smp = path.samples();
  auto scan = [&](const Point& p, double s_lo, double s_hi) {
    const int last = static_cast<int>(smp.size()) - 1;
    const int i0 = std::clamp(path.SampleIndex(s_lo) - 1, 0, last - 1);
    const int i1 = std::clamp(path.SampleIndex(s_hi) + 1, i0 + 1, last);
    double best_d = INFINITY, best_s = smp[i0].s;
    for (int i = i0; i < i1; ++i) {
      const Point a = smp[i].position, d = smp[i + 1].position - a;
      const double len2 = d.squaredNorm();
      const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
      const double dist = (p - (a + t * d)).squaredNorm();
      if (dist < best_d) {
        best_d = dist;
        best_s = smp[i].s + t * (smp[i + 1].s - smp[i].s);
      }
    }
    return best_s;
  };
  // Near and far points, on both sides, and the arc's centre, equally near to every arc segment.
  std::vector<Point> points = {Point(50.0, 20.0), Point(50.0, 20.0 + 1e-9)};
  for (double x = -20.0; x <= 120.0; x += 3.7) {
    for (double y = -60.0; y <= 120.0; y += 4.3) points.emplace_back(x, y);
  }
  int pruned_windows = 0;
  for (const Point& p : points) {
    for (const auto& [lo, hi] : {std::pair{0.0, path.total_length()}, std::pair{20.0, 90.0}, std::pair{45.0, 60.0},
                                 std::pair{60.0, 62.0}}) {
      CAPTURE(p.x(), p.y(), lo, hi);
      REQUIRE(path.Project(p, lo, hi) == scan(p, lo, hi));
      pruned_windows += hi - lo > 12.0;
    }
    const std::array<Point, 4> four = {p, p + Point(1.0, 0.5), p - Point(2.0, 1.0), p + Point(-0.3, 3.0)};
    const std::array<double, 4> s4 = path.Project(four, 30.0, 80.0);
    for (int j = 0; j < 4; ++j) REQUIRE(s4[j] == scan(four[j], 30.0, 80.0));
  }
  CHECK(pruned_windows > 1000);  // the long windows go through the pruned search
}

TEST_CASE("route path: starts in the kerb-most car lane and changes lane for a turn that needs it") {
  const RoadModel road = TwoLaneApproach();
  const RoutePath alone(road, {"E1"}, RoutePathSettings{});
  CHECK(alone.pieces()[0].lane == "E1_1");
  CHECK(alone.lane_changes().empty());

  const RoutePath on(road, {"E1", "E2"}, RoutePathSettings{});
  REQUIRE(on.pieces().size() == 3);
  CHECK(on.pieces()[0].lane == "E1_1");
  CHECK(on.pieces()[1].lane == "E1_2");
  CHECK(on.pieces()[2].lane == "E2_0");
  REQUIRE(on.lane_changes().size() == 1);
  const PathLaneChange& c = on.lane_changes()[0];
  CHECK(c.from_lane == "E1_1");
  CHECK(c.to_lane == "E1_2");
  CHECK(c.offset == Approx(-3.2).margin(1e-9));  // the target lane is 3.2 m to the right
  // Length at 8 m/s for 3.2 m and 1 m/s²: 8·sqrt(5.7735·3.2) = 34.4 m, from 5 m past the 1 m start margin.
  const double L = 8.0 * std::sqrt(kLaneChangePeakBlendCurvature * 3.2 / 1.0);
  CHECK(c.s_begin == Approx(6.0).margin(0.05));
  CHECK(c.s_end - c.s_begin == Approx(L).margin(0.3));  // arc length of the blend
  double max_k = 0.0, max_dk = 0.0;
  for (size_t i = 0; i < on.samples().size(); ++i) {
    const PathSample& p = on.samples()[i];
    if (p.s < c.s_begin - 2.0) CHECK(p.position.y() == Approx(4.8).margin(1e-6));
    if (p.s > c.s_end + 2.0) CHECK(p.position.y() == Approx(1.6).margin(1e-6));
    if (p.s >= c.s_begin && p.s <= c.s_end) {
      // The path is the blend; the lane edges are those of a lane centred on it, both sides drivable.
      const double w = LaneChangeBlend((p.s - c.s_begin) / (c.s_end - c.s_begin));
      CHECK(p.position.y() == Approx(4.8 - 3.2 * w).margin(0.03));
      CHECK(p.left_edge - p.right_edge == Approx(3.2).margin(1e-6));
      if (w > 0.1 && w < 0.9) CHECK(p.right_beyond == Beyond::kDrivable);  // the target lane
      if (w > 0.35 && w < 0.9) CHECK(p.left_beyond == Beyond::kDrivable);  // the lane being left
      CHECK(c.TargetOffset(p.s) == Approx(-3.2 * (1.0 - w)).margin(1e-9));
    }
    max_k = std::max(max_k, std::abs(p.kappa));
    if (i > 0) max_dk = std::max(max_dk, std::abs(p.kappa - on.samples()[i - 1].kappa));
  }
  // Peak curvature (10/√3)·D/L², continuous: lateral acceleration 1 m/s² at 8 m/s.
  CHECK(max_k == Approx(kLaneChangePeakBlendCurvature * 3.2 / (L * L)).epsilon(0.1));
  CHECK(max_k * 64.0 < 1.1);
  CHECK(max_dk < 0.002);
  CHECK(on.NextLaneChange(0.0) == &c);
  CHECK(on.NextLaneChange(c.s_end + 0.1) == nullptr);
}

TEST_CASE("route path: a lane change is shortened to the room left, refused below its minimum") {
  const RoadModel road = TwoLaneApproach();
  LanePlanOptions late;
  late.start_pos = 20.0;  // 29 m left: shorter than the 34.4 m asked for, longer than 12 m
  const RoutePath path(road, {"E1", "E2"}, RoutePathSettings{}, late);
  REQUIRE(path.lane_changes().size() == 1);
  CHECK(path.lane_changes()[0].s_begin == Approx(21.0).margin(0.05));
  CHECK(path.lane_changes()[0].s_end == Approx(50.0).margin(0.5));  // the blend is a little longer
  late.start_pos = 40.0;
  REQUIRE_THROWS_WITH(RoutePath(road, {"E1", "E2"}, RoutePathSettings{}, late),
                      Catch::Contains("route[0]") && Catch::Contains("E1_1") && Catch::Contains("E1_2") &&
                          Catch::Contains("ego.start_pos") && Catch::Contains("route[1] 'E2'"));
  // A lane closed to cars between the two (a bus lane): no lane change across it.
  RoadModel bus = road;
  LaneGeometry far = bus.lanes["E1_2"];
  far.id = "E1_3";
  far.index = 3;
  far.shape = {Point(0, -1.6), Point(50, -1.6)};
  far.successors = {"E2_0"};
  bus.lanes[far.id] = far;
  bus.lanes["E1_2"].allows_cars = false;
  bus.lanes["E1_2"].successors.clear();
  bus.lanes["E1_2"].via.clear();
  bus.edge_lanes["E1"].push_back("E1_3");
  REQUIRE_THROWS_WITH(RoutePath(bus, {"E1", "E2"}, RoutePathSettings{}),
                      Catch::Contains("route[0]") && Catch::Contains("not all open to cars"));
}

TEST_CASE("route path: bad routes and settings are input errors naming the field") {
  const RoadModel street = StraightStreet(true);
  const RoadModel l = LJunction(true, 1.0);
  const RoutePathSettings ok;
  REQUIRE_THROWS_AS(RoutePath(street, {}, ok), InputError);
  REQUIRE_THROWS_WITH(RoutePath(street, {"AB", "XX"}, ok), Catch::Contains("route[1]") && Catch::Contains("'XX'"));
  REQUIRE_THROWS_WITH(RoutePath(street, {"AB", "BA"}, ok),
                      Catch::Contains("route[1]: edge 'BA' does not follow route[0] 'AB'"));
  REQUIRE_THROWS_WITH(RoutePath(l, {"JB", "AJ"}, ok), Catch::Contains("route[1]: edge 'AJ' does not follow"));

  RoadModel walk = street;
  walk.lanes["AB_2"].allows_cars = false;
  REQUIRE_THROWS_WITH(RoutePath(walk, {"AB"}, ok), Catch::Contains("route[0]") && Catch::Contains("no lane open to cars"));

  RoadModel broken = street;
  broken.lanes["AB_2"].shape.resize(1);
  REQUIRE_THROWS_WITH(RoutePath(broken, {"AB"}, ok), Catch::Contains("AB_2") && Catch::Contains("shape"));

  RoutePathSettings bad;
  bad.spacing = 0.0;
  REQUIRE_THROWS_WITH(RoutePath(street, {"AB"}, bad), Catch::Contains("route_path.spacing"));
  bad = ok;
  bad.max_curvature = -0.1;
  REQUIRE_THROWS_WITH(RoutePath(street, {"AB"}, bad), Catch::Contains("max_curvature"));
}
