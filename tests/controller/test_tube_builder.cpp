#include <catch2/catch.hpp>

#include <cmath>

#include "errors.h"
#include "tube_builder.h"

using namespace clearance;

namespace {

constexpr int kN = 20;
const EgoFootprint kEgo;  // width 1.73: half width 0.865

// A straight reference along +x at 8 m/s, and a 3.2 m lane around it with a free 3.2 m
// neighbouring lane on the right the tube may reach 0.5 m into.
std::vector<ReferencePose> Refs() {
  std::vector<ReferencePose> r(kN + 1);
  for (int k = 0; k <= kN; ++k) r[k] = {8.0 * 0.05 * k, 0.0, 0.0, 0.0};
  return r;
}
std::vector<StageRoad> Roads(double junction_weight = 0.0) {
  StageRoad r;
  r.left_edge = 1.6;
  r.right_edge = -1.6;
  r.left_reach = r.left_strip = 1.6;
  r.right_reach = -2.1;
  r.right_strip = -4.8;
  r.junction_weight = junction_weight;
  return std::vector<StageRoad>(kN + 1, r);
}
PredictedObject Still(const std::string& id, double x, double y, double length = 4.0, double width = 1.8) {
  PredictedObject o;
  o.id = id;
  o.object_class = ObjectClass::kCar;
  o.footprints.assign(kN + 1, OrientedBox{x, y, 0.0, length, width});
  return o;
}
// An object moving with the reference, beside the ego at every stage.
PredictedObject Alongside(double dx, double y, double width) {
  PredictedObject o;
  o.id = "alongside";
  o.object_class = ObjectClass::kCyclist;
  for (int k = 0; k <= kN; ++k) o.footprints.push_back({8.0 * 0.05 * k + dx, y, 0.0, 1.8, width});
  return o;
}

}  // namespace

TEST_CASE("tube: the map bounds are the lane edges minus half the ego width, plus a free reach") {
  const auto tube = BuildTube(Refs(), Roads(), kEgo, {}, TubeSettings{});
  REQUIRE(tube.size() == kN + 1);
  for (const TubeBounds& t : tube) {
    CHECK(t.e_max == Approx(1.6 - 0.865).margin(1e-12));
    CHECK(t.e_min == Approx(-2.1 + 0.865).margin(1e-12));
    CHECK_FALSE(t.collapsed);
  }
}

TEST_CASE("tube: an object alongside cuts its side at its edge minus margin and half width") {
  const TubeSettings s;  // margin 0.3
  // Left: near edge at 1.4 → e_max = 1.4 − 0.3 − 0.865 = 0.235.
  auto tube = BuildTube(Refs(), Roads(), kEgo, {Alongside(1.0, 1.7, 0.6)}, s);
  for (const TubeBounds& t : tube) {
    CHECK(t.e_max == Approx(0.235).margin(1e-9));
    CHECK(t.e_min == Approx(-1.235).margin(1e-9));
  }
  // Right, within the lane: near edge at −1.2 → e_min = −1.2 + 0.3 + 0.865 = −0.035, and the
  // reach strip is occupied, which changes nothing here since the cut is tighter.
  tube = BuildTube(Refs(), Roads(), kEgo, {Alongside(1.0, -1.5, 0.6)}, s);
  for (const TubeBounds& t : tube) {
    CHECK(t.e_min == Approx(-0.035).margin(1e-9));
    CHECK(t.e_max == Approx(0.735).margin(1e-9));
  }
}

TEST_CASE("tube: objects ahead or behind without longitudinal overlap do not cut") {
  // Ego spans [−0.658, 3.426] around the reference point; margin 0.3.
  auto tube = BuildTube(Refs(), Roads(), kEgo, {Alongside(3.426 + 0.3 + 0.9 + 0.01, 1.0, 0.6)}, TubeSettings{});
  CHECK(tube[5].e_max == Approx(0.735).margin(1e-12));
  tube = BuildTube(Refs(), Roads(), kEgo, {Alongside(3.426 + 0.3 + 0.9 - 0.01, 1.0, 0.6)}, TubeSettings{});
  CHECK(tube[5].e_max == Approx(1.0 - 0.3 - 0.3 - 0.865).margin(1e-9));
}

TEST_CASE("tube: the reach into the neighbouring lane is withdrawn while that lane is occupied") {
  // A car standing in the neighbouring lane. The strip counts as occupied at stage k when the
  // car's rear is within reach_free_distance (10 m) of the ego's front: 0.4 k + 3.426 + 10 ≥ rear.
  // Rear at 30 m: free at every stage of N = 20. Rear at 20 m: occupied from k = 17 on.
  auto tube = BuildTube(Refs(), Roads(), kEgo, {Still("far", 32.0, -3.2)}, TubeSettings{});
  for (const TubeBounds& t : tube) CHECK(t.e_min == Approx(-1.235).margin(1e-12));
  tube = BuildTube(Refs(), Roads(), kEgo, {Still("near", 22.0, -3.2)}, TubeSettings{});
  for (int k = 0; k <= kN; ++k) {
    CAPTURE(k);
    const double expected = (0.4 * k + 3.426 + 10.0 >= 20.0) ? -1.6 + 0.865 : -2.1 + 0.865;
    CHECK(tube[k].e_min == Approx(expected).margin(1e-12));
  }
}

TEST_CASE("tube: a reach strip once taken stays closed for the rest of the horizon") {
  // A car in the neighbouring lane beside the ego, predicted to pull ahead at 24 m/s (16 m/s
  // faster than the ego): from stage 12 on its rear is more than 10 m ahead of the ego's front,
  // so stage by stage the strip would be free again. The ego must not plan to move in behind
  // it (if it slows, the plan leaves the tube), so the reach stays withdrawn at every stage.
  PredictedObject car = Still("pulling_ahead", 0.0, -3.2);
  for (int k = 0; k <= kN; ++k) car.footprints[k].x = 6.0 + 24.0 * 0.05 * k;
  for (int k = 0; k <= kN; ++k) {
    const double rear = car.footprints[k].x - 2.0, ego_front = 0.4 * k + 3.426;
    if (k >= 12) REQUIRE(rear > ego_front + 10.0);  // free at this stage on its own
  }
  const auto tube = BuildTube(Refs(), Roads(), kEgo, {car}, TubeSettings{});
  for (int k = 0; k <= kN; ++k) {
    CAPTURE(k);
    CHECK(tube[k].e_min == Approx(-1.6 + 0.865).margin(1e-12));
  }
  // The same car arriving late (free until stage 10, taken after): open before, closed after.
  PredictedObject late = Still("arriving", 0.0, -3.2);
  for (int k = 0; k <= kN; ++k) late.footprints[k].x = 0.4 * k + 3.426 + 10.0 + 2.0 + 0.5 * (10 - k) - 0.25;
  const auto t2 = BuildTube(Refs(), Roads(), kEgo, {late}, TubeSettings{});
  for (int k = 0; k <= kN; ++k) {
    CAPTURE(k);
    CHECK(t2[k].e_min == Approx(k < 10 ? -2.1 + 0.865 : -1.6 + 0.865).margin(1e-12));
  }
}

TEST_CASE("tube: inside a junction it is ±junction_tube, with a smooth weight before") {
  TubeSettings s;
  s.junction_tube = 0.3;
  auto tube = BuildTube(Refs(), Roads(1.0), kEgo, {}, s);
  for (const TubeBounds& t : tube) {
    CHECK(t.e_max == Approx(0.3).margin(1e-12));
    CHECK(t.e_min == Approx(-0.3).margin(1e-12));
  }
  tube = BuildTube(Refs(), Roads(0.5), kEgo, {}, s);
  CHECK(tube[0].e_max == Approx(0.5 * 0.735 + 0.5 * 0.3).margin(1e-12));
  CHECK(JunctionWeight(0.0, 15.0) == 1.0);
  CHECK(JunctionWeight(15.0, 15.0) == 0.0);
  CHECK(JunctionWeight(7.5, 15.0) == Approx(0.5).margin(1e-12));
  double prev = 1.0;
  for (double d = 0.0; d <= 16.0; d += 0.25) {  // monotone
    CHECK(JunctionWeight(d, 15.0) <= prev + 1e-15);
    prev = JunctionWeight(d, 15.0);
  }
  CHECK(JunctionWeight(1.0, 0.0) == 0.0);
}

TEST_CASE("tube: never inverted when objects leave no room") {
  // Objects left and right of the reference, 1.0 m apart: no room for a 1.73 m car.
  const auto tube = BuildTube(Refs(), Roads(), kEgo, {Alongside(1.0, 0.9, 0.8), Alongside(1.0, -0.9, 0.8)},
                              TubeSettings{});
  for (const TubeBounds& t : tube) {
    CHECK(t.e_min <= t.e_max);
    CHECK(t.collapsed);
    CHECK(t.e_min == Approx(0.0).margin(1e-12));  // symmetric squeeze: the midpoint
  }
  // A road narrower than the ego collapses to its middle.
  auto narrow = Roads();
  for (auto& r : narrow) {
    r.left_edge = r.left_reach = r.left_strip = 1.0;
    r.right_edge = r.right_reach = r.right_strip = -0.4;
  }
  const auto t2 = BuildTube(Refs(), narrow, kEgo, {}, TubeSettings{});
  CHECK(t2[0].e_min == Approx(0.3).margin(1e-12));
  CHECK(t2[0].e_max == Approx(0.3).margin(1e-12));
  CHECK(t2[0].collapsed);
}

TEST_CASE("tube: an object marked cuts_tube = false cuts nothing, and is still seen in the reach strip") {
  // A car driving up behind the ego along the reference, predicted into its body from stage 11
  // on (its front, 4 m behind the reference point at stage 0, gains 6 m/s on the ego's rear
  // at −0.658 with the 0.3 m margin).
  PredictedObject follower;
  follower.id = "follower";
  for (int k = 0; k <= kN; ++k) follower.footprints.push_back({-6.0 + 14.0 * 0.05 * k, 0.05, 0.0, 4.0, 1.8});
  auto tube = BuildTube(Refs(), Roads(), kEgo, {follower}, TubeSettings{});
  CHECK_FALSE(tube[10].collapsed);
  CHECK(tube[20].collapsed);  // cut on its left (centre at +0.05): e_max far right of e_min
  CHECK(tube[20].e_max == Approx(-2.1 + 0.865).margin(1e-12));
  follower.cuts_tube = false;
  tube = BuildTube(Refs(), Roads(), kEgo, {follower}, TubeSettings{});
  for (const TubeBounds& t : tube) {
    CHECK_FALSE(t.collapsed);
    CHECK(t.e_max == Approx(0.735).margin(1e-12));
    CHECK(t.e_min == Approx(-1.235).margin(1e-12));
  }
  // In the neighbouring lane it still withdraws the reach there.
  PredictedObject beside = Still("beside", 2.0, -3.2);
  beside.cuts_tube = false;
  tube = BuildTube(Refs(), Roads(), kEgo, {beside}, TubeSettings{});
  CHECK(tube[0].e_min == Approx(-1.6 + 0.865).margin(1e-12));
}

TEST_CASE("tube: bad input is an InputError naming the field") {
  TubeSettings s;
  s.object_margin = -0.1;
  REQUIRE_THROWS_WITH(BuildTube(Refs(), Roads(), kEgo, {}, s), Catch::Contains("object_margin"));
  auto roads = Roads();
  roads[3].right_edge = 2.0;
  REQUIRE_THROWS_WITH(BuildTube(Refs(), roads, kEgo, {}, TubeSettings{}), Catch::Contains("roads[3]"));
  roads = Roads();
  roads[2].junction_weight = 1.5;
  REQUIRE_THROWS_WITH(BuildTube(Refs(), roads, kEgo, {}, TubeSettings{}), Catch::Contains("junction_weight"));
  roads = Roads();
  roads.pop_back();
  REQUIRE_THROWS_AS(BuildTube(Refs(), roads, kEgo, {}, TubeSettings{}), InputError);
  PredictedObject o = Still("short", 5.0, 1.0);
  o.footprints.pop_back();
  REQUIRE_THROWS_WITH(BuildTube(Refs(), Roads(), kEgo, {o}, TubeSettings{}), Catch::Contains("'short'"));
}
