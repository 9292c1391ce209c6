// Collisions classified at first contact as nuPlan's at-fault metric does (collision_events.h),
// on hand-placed footprints whose answer is clear from the geometry.

#include <catch2/catch.hpp>

#include "collision_events.h"
#include "errors.h"
#include "metrics.h"

using namespace clearance;
using namespace clearance::sim;

namespace {

// Ego rear axle at the origin heading +x; default footprint: x ∈ [−0.658, 3.426], |y| ≤ 0.865.
State EgoAtOrigin() { return State::Zero(); }

AgentSample Car(double x, double y, double vx, double vy, double heading = 0.0) {
  AgentSample a;
  a.id = "car";
  a.box = {x, y, heading, 4.5, 1.8};
  a.velocity = Point(vx, vy);
  return a;
}

}  // namespace

TEST_CASE("collision kinds: stopped ego, stopped agent, rear, front, lateral") {
  const EgoFootprint fp;
  // A car running into the ego's rear (its centre 3 m behind the rear axle).
  const AgentSample behind = Car(-3.0, 0.0, 5.0, 0.0);
  CHECK(ClassifyCollision(EgoAtOrigin(), 0.0, fp, behind) == CollisionKind::kEgoStopped);
  CHECK(ClassifyCollision(EgoAtOrigin(), 0.04, fp, behind) == CollisionKind::kEgoStopped);
  CHECK(ClassifyCollision(EgoAtOrigin(), 2.0, fp, behind) == CollisionKind::kRear);
  // The same car standing still while the ego moves.
  CHECK(ClassifyCollision(EgoAtOrigin(), 2.0, fp, Car(-3.0, 0.0, 0.0, 0.0)) == CollisionKind::kAgentStopped);
  // A car crossing in front, across the ego's front bumper line (x = 3.426).
  const AgentSample crossing = Car(4.0, 0.0, 0.0, 3.0, 1.5707963267948966);
  CHECK(ClassifyCollision(EgoAtOrigin(), 2.0, fp, crossing) == CollisionKind::kFront);
  // A cyclist beside the ego's middle, 0.1 m into its left side, moving alongside; and a car
  // as close beside whose front reaches past the ego's front bumper (a front contact).
  AgentSample beside = Car(1.384, 0.865 + 0.3 - 0.1, 2.5, 0.0);
  beside.box.length = 1.8;
  beside.box.width = 0.6;
  CHECK(ClassifyCollision(EgoAtOrigin(), 2.0, fp, Car(1.384, 0.865 + 0.9 - 0.1, 2.5, 0.0)) == CollisionKind::kFront);
  CHECK(ClassifyCollision(EgoAtOrigin(), 2.0, fp, beside) == CollisionKind::kLateral);
  // Beside, but its centre 31° off the ego's axis behind the rear axle: lateral, not rear.
  CHECK(ClassifyCollision(EgoAtOrigin(), 2.0, fp, Car(-3.0, 3.0 * std::tan(0.541), 5.0, 0.0)) ==
        CollisionKind::kLateral);
  CHECK(ClassifyCollision(EgoAtOrigin(), 2.0, fp, Car(-3.0, 3.0 * std::tan(0.5), 5.0, 0.0)) == CollisionKind::kRear);
}

TEST_CASE("collision kinds: fault, names, and a bad name is an input error") {
  CHECK_FALSE(AtFault(CollisionKind::kEgoStopped));
  CHECK_FALSE(AtFault(CollisionKind::kRear));
  CHECK(AtFault(CollisionKind::kAgentStopped));
  CHECK(AtFault(CollisionKind::kFront));
  CHECK(AtFault(CollisionKind::kLateral));
  CHECK(AtFault(CollisionKind::kUnplaced));
  for (const CollisionKind k : {CollisionKind::kEgoStopped, CollisionKind::kAgentStopped, CollisionKind::kRear,
                                CollisionKind::kFront, CollisionKind::kLateral, CollisionKind::kUnplaced}) {
    CHECK(CollisionKindFromName(ToString(k)) == k);
  }
  CHECK_THROWS_AS(CollisionKindFromName("sideways"), InputError);
  CollisionSettings bad;
  bad.stopped_speed = -1.0;
  CHECK_THROWS_WITH(bad.Validate("collisions"), Catch::Contains("collisions.stopped_speed"));
}

TEST_CASE("metrics: each collision classified once, at its first contact, and the at-fault count") {
  // The ego stands at the origin for steps 0..9, then drives on at 2 m/s. A car from behind
  // touches its rear at step 5 (not at fault) and stays in contact as the ego moves off.
  // At step 12 the moving ego touches a standing pedestrian (at fault). SUMO reports a third
  // agent at step 14 that is in the world's traffic list but not near (classified from there).
  RunRecord r;
  r.scenario = "synthetic";
  r.Ts = 0.05;
  double x = 0.0;
  for (int k = 0; k < 20; ++k) {
    StepRecord s;
    s.time = k * r.Ts;
    s.speed = k < 10 ? 0.0 : 2.0;
    x += s.speed * r.Ts;
    s.ego << x, 0.0, 0.0, 0.0, 0.0;
    s.e_lat_min = -1.0;
    s.e_lat_max = 1.0;
    if (k >= 5) s.agents.push_back(Car(x - 0.658 - 2.25 + 0.05, 0.0, s.speed + 1.0, 0.0));
    if (k >= 12) {
      AgentSample p;
      p.id = "ped";
      p.object_class = ObjectClass::kPedestrian;
      p.box = {x + 3.426 + 0.2, 0.0, 0.0, 0.5, 0.5};
      s.agents.push_back(p);
    }
    if (k == 14) {
      s.collisions = {"bike"};
      AgentSample b = Car(x + 1.384, -2.0, 3.0, 0.0);
      b.id = "bike";
      b.object_class = ObjectClass::kCyclist;
      s.traffic.push_back(b);
    }
    r.steps.push_back(s);
  }
  const RunMetrics m = ComputeMetrics(r);
  CHECK(m.collisions == 3);
  REQUIRE(m.collision_events.size() == 3);
  const CollisionEvent& car = m.collision_events[0];
  CHECK(car.agent == "car");
  CHECK(car.kind == CollisionKind::kEgoStopped);
  CHECK_FALSE(car.at_fault);
  CHECK(car.time == Approx(0.25));
  CHECK(car.agent_speed == Approx(1.0));
  CHECK(car.footprints_touch);
  const CollisionEvent& ped = m.collision_events[1];
  CHECK(ped.agent == "ped");
  CHECK(ped.object_class == ObjectClass::kPedestrian);
  CHECK(ped.kind == CollisionKind::kAgentStopped);
  CHECK(ped.at_fault);
  CHECK(ped.ego_speed == 2.0);
  const CollisionEvent& bike = m.collision_events[2];
  CHECK(bike.agent == "bike");
  CHECK(bike.object_class == ObjectClass::kCyclist);
  CHECK(bike.kind == CollisionKind::kLateral);
  CHECK_FALSE(bike.footprints_touch);  // 0.235 m apart: SUMO's report alone
  CHECK(m.at_fault_collisions == 2);

  // Reported by SUMO with no footprint anywhere in the record: unplaced, at fault.
  r.steps[14].traffic.clear();
  const RunMetrics u = ComputeMetrics(r);
  REQUIRE(u.collision_events.size() == 3);
  CHECK(u.collision_events[2].kind == CollisionKind::kUnplaced);
  CHECK(u.collision_events[2].agent_speed == 0.0);
  CHECK(u.at_fault_collisions == 2);
}
