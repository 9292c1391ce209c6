// Speed from safety (safety_speed.h): the map V(s), each side's safety of the predicted motion,
// the shortfalls of two sides adding up, the braking curves to the cap points, validation.

#include <cmath>

#include <catch2/catch.hpp>

#include "errors.h"
#include "safety_speed.h"

using namespace clearance;
using namespace clearance::sim;

namespace {

PlannedStageSafety Planned(double s, std::optional<SideObject> left, std::optional<SideObject> right,
                         ObjectClass lc = ObjectClass::kStatic, ObjectClass rc = ObjectClass::kCar) {
  PlannedStageSafety st;
  st.s = s;
  st.left = left;
  st.right = right;
  st.left_class = lc;
  st.right_class = rc;
  return st;
}

SideObject Object(double d_ref, double s_lon = 0.0, double a = 3.0, double b = 0.7) {
  return SideObject{d_ref, s_lon, LateralSafety{a, b}};
}

}  // namespace

TEST_CASE("speed from safety: the map is min_speed below s_slow, the target above s_free, linear between") {
  const SafetySpeedMap m{0.3, 0.8, 4.0};
  CHECK(m.Speed(0.0, 8.0) == 4.0);
  CHECK(m.Speed(0.3, 8.0) == 4.0);
  CHECK(m.Speed(0.55, 8.0) == Approx(6.0));
  CHECK(m.Speed(0.8, 8.0) == Approx(8.0));
  CHECK(m.Speed(1.0, 8.0) == Approx(8.0));
  const SafetySpeedSettings defaults;
  CHECK_FALSE(defaults.enabled);
  CHECK(defaults.For(ObjectClass::kPedestrian).min_speed < defaults.For(ObjectClass::kCar).min_speed);
}

TEST_CASE("speed from safety: caps from the predicted motion, one side and two") {
  SafetySpeedSettings set;
  set.enabled = true;
  const double target = 8.0, st = 1.0;
  const LateralSafety f{3.0, 0.7};
  // One side: s = f_s(d_ref − e) on the left; the ego predicted 0.2 m right of its reference
  // (e = −0.2) has 0.2 m more.
  const std::vector<PlannedStageSafety> one = {Planned(10.0, Object(0.5), std::nullopt)};
  const SafetySpeedCap at_ref(set, target, st, one, {});
  const SafetySpeedCap moved(set, target, st, one, {-0.2});
  const double s_ref = f.Value(0.5, st), s_moved = f.Value(0.7, st);
  CHECK(at_ref.Lowest() == Approx(set.For(ObjectClass::kStatic).Speed(s_ref, target)));
  CHECK(moved.Lowest() == Approx(set.For(ObjectClass::kStatic).Speed(s_moved, target)));
  CHECK(moved.Lowest() > at_ref.Lowest());  // more clearance, more speed
  // Longitudinal safety raises s: an object still far ahead does not slow the car.
  const SafetySpeedCap ahead(set, target, st, {Planned(10.0, Object(0.5, 0.6), std::nullopt)}, {});
  CHECK(ahead.Lowest() == INFINITY);
  // Two sides: the shortfalls add up, s = s_left + s_right − s_target, each class's map.
  const std::vector<PlannedStageSafety> both = {Planned(10.0, Object(0.9), Object(1.2, 0.0, 3.0, 0.9))};
  const SafetySpeedCap pinch(set, target, st, both, {0.0});
  const double sl = f.Value(0.9, st), sr = LateralSafety{3.0, 0.9}.Value(1.2, st);
  const double s = sl + sr - st;
  CHECK(pinch.Lowest() == Approx(std::min(set.For(ObjectClass::kStatic).Speed(s, target),
                                          set.For(ObjectClass::kCar).Speed(s, target))));
  CHECK(pinch.Lowest() < std::min(set.For(ObjectClass::kStatic).Speed(sl, target),
                                  set.For(ObjectClass::kCar).Speed(sr, target)));
  // No object, or ample safety: no point.
  const SafetySpeedCap none(set, target, st, {Planned(5.0, std::nullopt, std::nullopt), Planned(6.0, Object(3.0), std::nullopt)}, {});
  CHECK(none.Lowest() == INFINITY);
  CHECK(none.At(0.0, 3.0) == INFINITY);
}

TEST_CASE("speed from safety: an object moving along the path leaves the ego a speed to pass it") {
  SafetySpeedSettings set;
  set.enabled = true;
  const double target = 8.0, st = 1.0;
  // A cyclist 0.3 m beside the reference: safety below s_slow, so at rest it caps at min_speed.
  PlannedStageSafety beside = Planned(10.0, Object(0.3), std::nullopt, ObjectClass::kCyclist);
  const double v_map = set.For(ObjectClass::kCyclist).Speed(LateralSafety{3.0, 0.7}.Value(0.3, st), target);
  REQUIRE(v_map == Approx(set.For(ObjectClass::kCyclist).min_speed));
  CHECK(SafetySpeedCap(set, target, st, {beside}, {}).Lowest() == Approx(v_map));
  // Riding at 4.5 m/s: never below 4.5 + kPassSpeedMargin, so the ego passes instead of riding along.
  beside.left_speed = 4.5;
  CHECK(SafetySpeedCap(set, target, st, {beside}, {}).Lowest() == Approx(4.5 + kPassSpeedMargin));
  // Fast enough that the margin would reach the target: no cap.
  beside.left_speed = 7.0;
  CHECK(SafetySpeedCap(set, target, st, {beside}, {}).Lowest() == INFINITY);
  // Coming the other way (negative along the path): the map alone.
  beside.left_speed = -8.0;
  CHECK(SafetySpeedCap(set, target, st, {beside}, {}).Lowest() == Approx(v_map));
}

TEST_CASE("speed from safety: the cap at s is the tightest braking curve to the points ahead") {
  SafetySpeedSettings set;
  set.enabled = true;
  const std::vector<PlannedStageSafety> stages = {Planned(20.0, Object(0.0), std::nullopt),
                                                  Planned(30.0, Object(0.3), std::nullopt)};
  const SafetySpeedCap cap(set, 8.0, 1.0, stages, {});
  const double v20 = set.For(ObjectClass::kStatic).Speed(LateralSafety{3.0, 0.7}.Value(0.0, 1.0), 8.0);
  const double b = 3.0;
  CHECK(cap.At(20.0, b) == Approx(v20));
  CHECK(cap.At(10.0, b) == Approx(std::sqrt(v20 * v20 + 2.0 * b * 10.0)));
  CHECK(cap.At(25.0, b) < 8.0);      // the second point is still ahead
  CHECK(cap.At(30.5, b) == INFINITY);  // both behind
}

TEST_CASE("speed from safety: settings are validated with the key path") {
  SafetySpeedSettings set;
  set.For(ObjectClass::kCyclist).s_free = 0.2;
  CHECK_THROWS_WITH(set.Validate("planner.speed_from_safety"),
                    Catch::Contains("planner.speed_from_safety.cyclist.s_free: must be > planner.speed_from_safety."
                                    "cyclist.s_slow (0.3)"));
  set = SafetySpeedSettings{};
  set.For(ObjectClass::kStatic).min_speed = -1.0;
  CHECK_THROWS_AS(set.Validate("p"), InputError);
}
