#include <catch2/catch.hpp>

#include "object_selector.h"

using namespace clearance;

namespace {

// A 4 m × 2 m ego whose rear axle is 1 m from its rear bumper: front bumper 3 m ahead.
const EgoFootprint kEgo{4.0, 2.0, 1.0};
const ReferencePose kOrigin{0.0, 0.0, 0.0, 0.0};

OrientedBox Box(double x, double y, double heading, double length, double width) {
  return {x, y, heading, length, width};
}

// An object standing at `b` for `stages` stages.
PredictedObject Standing(const char* id, ObjectClass c, OrientedBox b, size_t stages) {
  return PredictedObject{id, c, std::vector<OrientedBox>(stages, b)};
}

// The selection at stage 0 of two stages on kOrigin, given each stage's tube and planned speed.
StageSelection SelectWithRoom(const std::vector<PredictedObject>& objects, const SafetySettings& safety,
                              double e_min, double e_max, double v) {
  const std::vector<ReferencePose> refs(2, kOrigin);
  const std::vector<StageRoom> room(2, StageRoom{e_min, e_max, v});
  return SelectObjects(refs, kEgo, objects, safety, 1.0, &room)[0];
}

}  // namespace

TEST_CASE("The most constraining object per side is selected - far ones dropped") {
  SafetySettings safety;
  safety.For(ObjectClass::kPedestrian) = LateralSafety{3.0, 1.2};
  safety.For(ObjectClass::kStatic) = LateralSafety{3.0, 0.5};
  const std::vector<ReferencePose> refs(3, kOrigin);
  auto object = [](const char* id, ObjectClass c, OrientedBox b) { return Standing(id, c, b, 3); };
  const std::vector<PredictedObject> objects = {
      // Pedestrian 1.0 m left: f_s = 1/(1+e^{0.6}) = 0.354.
      object("ped", ObjectClass::kPedestrian, Box(0.0, 2.5, 0.0, 1.0, 1.0)),
      // Static object 0.8 m left, milder function: f_s = 1/(1+e^{-0.9}) = 0.711 (less constraining).
      object("cone", ObjectClass::kStatic, Box(0.0, 2.3, 0.0, 1.0, 1.0)),
      // Far right (10 m): value ≈ 1, dropped.
      object("far", ObjectClass::kPedestrian, Box(0.0, -11.5, 0.0, 1.0, 1.0)),
  };
  const std::vector<StageSelection> sel = SelectObjects(refs, kEgo, objects, safety, 1.0);
  REQUIRE(sel.size() == 3);
  CHECK(sel[0].left_object == 0);
  REQUIRE(sel[0].left);
  CHECK(sel[0].left->d_ref == Approx(1.0));
  CHECK(sel[0].left->s_lon == Approx(0.0).margin(1e-12));
  CHECK(sel[0].left->safety.b == 1.2);
  CHECK(sel[0].right_object == -1);
  CHECK_FALSE(sel[0].right);

  MpcProblem p;
  p.horizon.N = 2;
  p.stages.resize(3);
  ApplySelection(sel, &p);
  CHECK(p.stages[2].left);
  CHECK_FALSE(p.stages[2].right);
}

TEST_CASE("Selection changes with the predicted motion from stage to stage") {
  SafetySettings safety;
  const std::vector<ReferencePose> refs = {kOrigin, {4.0, 0.0, 0.0, 0.0}};
  // A cyclist ahead-left that the reference reaches at stage 1; a pedestrian beside at stage 0 only.
  const PredictedObject cyclist{"bike", ObjectClass::kCyclist, {Box(30.0, 2.0, 0.0, 1.8, 0.6), Box(5.0, 2.0, 0.0, 1.8, 0.6)}};
  const PredictedObject ped{"ped", ObjectClass::kPedestrian, {Box(1.0, 2.2, 0.0, 0.5, 0.5), Box(-30.0, 2.2, 0.0, 0.5, 0.5)}};
  const auto sel = SelectObjects(refs, kEgo, {cyclist, ped}, safety, 1.0);
  CHECK(sel[0].left_object == 1);
  CHECK(sel[1].left_object == 0);
}

TEST_CASE("At speed, a road user the ego cannot get beside within its tube is not selected") {
  // A car 3 m ahead in the ego's lane, 0.3 m left of the reference (lateral overlap 1.6 m):
  // f_s(-1.6) ≈ 0, so it would cap s at its s_lon. An oncoming car 1.4 m to the right.
  SafetySettings safety;
  const std::vector<ReferencePose> refs(2, kOrigin);
  const std::vector<PredictedObject> objects = {
      Standing("leader", ObjectClass::kCar, Box(8.25, 0.3, 0.0, 4.5, 1.8), 2),
      Standing("oncoming", ObjectClass::kCar, Box(0.0, -3.3, 3.14159265, 4.5, 1.8), 2)};
  auto select = [&](double e_min, double e_max, double v) { return SelectWithRoom(objects, safety, e_min, e_max, v); };
  // Without room (the paper's rule) the leader is the left side's object.
  const StageSelection plain = SelectObjects(refs, kEgo, objects, safety, 1.0)[0];
  CHECK(plain.left_object == 0);
  CHECK(plain.right_object == 1);
  REQUIRE(plain.left);
  CHECK(plain.left->d_ref == Approx(-1.6));
  // At 8 m/s a ±0.7 m tube cannot take the ego beside it: not selected; the oncoming car still is.
  const StageSelection fast = select(-0.7, 0.7, 8.0);
  CHECK(fast.left_object == -1);
  CHECK_FALSE(fast.left);
  CHECK(fast.right_object == 1);
  // A tube reaching 1.8 m to the right (a free lane beside) could: selected again.
  CHECK(select(-1.8, 0.7, 8.0).left_object == 0);
  // Crawling (below in_line_min_speed, 3 m/s) it is selected as in the paper's rule.
  CHECK(select(-0.7, 0.7, 2.9).left_object == 0);
  CHECK(select(-0.7, 0.7, 3.0).left_object == -1);
}

TEST_CASE("Where the ego is planned to stand, what is ahead of it is not selected; what is beside it is") {
  // A pedestrian 1.75 m ahead, 0.25 m left of the footprint (about to cross in front), and one
  // beside it on the right (gap 0.35 m).
  SafetySettings safety;
  const std::vector<ReferencePose> refs(2, kOrigin);
  const std::vector<PredictedObject> objects = {
      Standing("ahead", ObjectClass::kPedestrian, Box(5.0, 1.5, 0.0, 0.5, 0.5), 2),
      Standing("beside", ObjectClass::kPedestrian, Box(1.0, -1.6, 0.0, 0.5, 0.5), 2)};
  auto select = [&](double v) { return SelectWithRoom(objects, safety, -0.7, 0.7, v); };
  const StageSelection standing = select(0.0);
  CHECK(standing.left_object == -1);
  CHECK(standing.right_object == 1);
  REQUIRE(standing.right);
  CHECK(standing.right->d_ref == Approx(0.35));
  // Moving, however slowly, the ego will pass it: selected, as without room (the paper's rule).
  const StageSelection creeping = select(safety.standing_speed);
  CHECK(creeping.left_object == 0);
  REQUIRE(creeping.left);
  CHECK(creeping.left->d_ref == Approx(0.25));
  CHECK(SelectObjects(refs, kEgo, objects, safety, 1.0)[0].left_object == 0);
}

TEST_CASE("Object class names round-trip and unknown classes are refused") {
  for (ObjectClass c : kObjectClasses) CHECK(ObjectClassFromString(ToString(c)) == c);
  CHECK_THROWS_WITH(ObjectClassFromString("dragon"), Catch::Contains("dragon"));
}
