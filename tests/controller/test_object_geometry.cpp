// Footprint geometry: corners, intersection, gaps to the reference footprint, passing separation.

#include <catch2/catch.hpp>

#include <cmath>

#include "object_geometry.h"

using namespace clearance;

namespace {

// A 4 m × 2 m ego whose rear axle is 1 m from its rear bumper: front bumper 3 m ahead.
const EgoFootprint kEgo{4.0, 2.0, 1.0};
const ReferencePose kOrigin{0.0, 0.0, 0.0, 0.0};

OrientedBox Box(double x, double y, double heading, double length, double width) {
  return {x, y, heading, length, width};
}

}  // namespace

TEST_CASE("box corners go round the box: rear right, front right, front left, rear left") {
  const auto c = BoxCorners({10.0, 5.0, M_PI / 2, 4.0, 2.0});  // heading north: front at y = 7
  CHECK(c[0].x() == Approx(11.0));
  CHECK(c[0].y() == Approx(3.0));
  CHECK(c[1].x() == Approx(11.0));
  CHECK(c[1].y() == Approx(7.0));
  CHECK(c[2].x() == Approx(9.0));
  CHECK(c[2].y() == Approx(7.0));
  CHECK(c[3].x() == Approx(9.0));
  CHECK(c[3].y() == Approx(3.0));
}

TEST_CASE("the ego footprint is placed from its rear axle") {
  const OrientedBox b = kEgo.At(0.0, 0.0, 0.0);
  CHECK(b.x == Approx(1.0));  // centre 2 m ahead of the rear bumper at x = −1
  CHECK(kEgo.front() == Approx(3.0));
}

TEST_CASE("rectangle intersection is exact for rotated boxes") {
  const OrientedBox square{0.0, 0.0, 0.0, 1.0, 1.0};
  // A unit square turned 45° has its own half-side 0.5 along the diagonal, the fixed square
  // 0.7071. Centred at (0.88, 0.88) (1.2445 along the diagonal) the axis-aligned bounds overlap
  // but the shapes do not (1.2445 − 0.5 > 0.7071); at (0.8, 0.8) they do (1.1314 − 0.5 < 0.7071).
  CHECK_FALSE(BoxesIntersect(square, {0.88, 0.88, M_PI / 4, 1.0, 1.0}));
  CHECK(BoxesIntersect(square, {0.8, 0.8, M_PI / 4, 1.0, 1.0}));
  CHECK(BoxesIntersect(square, {1.0, 0.0, 0.0, 1.0, 1.0}));  // touching
  CHECK_FALSE(BoxesIntersect(square, {1.01, 0.0, 0.0, 1.0, 1.0}));
}

TEST_CASE("Gap to an object beside the ego on the left") {
  const ObjectGap g = ComputeGap(kOrigin, kEgo, Box(1.0, 2.5, 0.0, 1.0, 1.0));
  CHECK(g.side == Side::kLeft);
  CHECK(g.d_ref == Approx(1.0));  // object from y = 2, ego edge at y = 1
  CHECK(g.d_lon == 0.0);
}

TEST_CASE("Gap to an object on the right - ahead and behind") {
  const ObjectGap right = ComputeGap(kOrigin, kEgo, Box(0.0, -2.0, 0.0, 1.0, 1.0));
  CHECK(right.side == Side::kRight);
  CHECK(right.d_ref == Approx(0.5));  // object up to y = −1.5, ego edge at −1
  const ObjectGap ahead = ComputeGap(kOrigin, kEgo, Box(10.0, 2.0, 0.0, 1.0, 1.0));
  CHECK(ahead.d_lon == Approx(6.5));  // 9.5 − 3
  const ObjectGap behind = ComputeGap(kOrigin, kEgo, Box(-5.0, 2.0, 0.0, 1.0, 1.0));
  CHECK(behind.d_lon == Approx(-3.5));  // −4.5 − (−1)
}

TEST_CASE("Gap accounts for the object's orientation and the reference heading") {
  // A 2 m × 1 m box turned 90°: its length now spans y ∈ [2, 4].
  CHECK(ComputeGap(kOrigin, kEgo, Box(0.0, 3.0, M_PI / 2, 2.0, 1.0)).d_ref == Approx(1.0));
  // Reference heading north at (5, 5): a box 3 m to the east is on its right.
  const ReferencePose north{5.0, 5.0, M_PI / 2, 0.0};
  const ObjectGap g = ComputeGap(north, kEgo, Box(8.0, 5.0, 0.0, 1.0, 1.0));
  CHECK(g.side == Side::kRight);
  CHECK(g.d_ref == Approx(1.5));  // lateral −3 ± 0.5, ego edge at −1
  CHECK(g.d_lon == 0.0);
}

TEST_CASE("Passing separation between two boxes") {
  const OrientedBox ego = kEgo.At(0.0, 0.0, 0.0);  // centre at x = 1
  const BoxSeparation beside = Separation(ego, Box(1.0, 2.5, 0.0, 1.0, 1.0));
  CHECK(beside.longitudinal_overlap);
  CHECK(beside.lateral == Approx(1.0));
  CHECK_FALSE(Separation(ego, Box(10.0, 2.5, 0.0, 1.0, 1.0)).longitudinal_overlap);
  CHECK(Separation(ego, Box(1.0, 0.5, 0.0, 1.0, 1.0)).lateral == 0.0);  // overlapping
  // A 1 m square turned 45° off the ego's front-left corner (3, 1), its centre 0.6 m
  // further along both axes: its extents overlap the ego's both ways (half-diagonal 0.707), but
  // it does not touch: the gap is the distance, 0.6·√2 − 0.5 (corner to the square's near edge).
  const OrientedBox turned = Box(3.0 + 0.6, 1.0 + 0.6, M_PI / 4, 1.0, 1.0);
  const BoxSeparation corner = Separation(ego, turned);
  CHECK(corner.longitudinal_overlap);
  CHECK(corner.lateral == Approx(0.6 * std::sqrt(2.0) - 0.5).margin(1e-9));
  CHECK(BoxDistance(ego, turned) == Approx(0.6 * std::sqrt(2.0) - 0.5).margin(1e-9));
  CHECK(BoxDistance(ego, Box(1.0, 0.5, 0.0, 1.0, 1.0)) == 0.0);
  CHECK(BoxDistance(ego, Box(1.0, 2.5, 0.0, 1.0, 1.0)) == Approx(1.0));
}

