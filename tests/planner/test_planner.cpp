#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <fmt/format.h>

#include "errors.h"
#include "planner.h"
#include "planner_fixtures.h"

using namespace clearance;
using namespace clearance::sim;
using namespace clearance::testing;

namespace {

const EgoFootprint kEgo;  // 4.084 × 1.73, rear overhang 0.658: front 3.426, half width 0.865
const Horizon kHorizon;   // N 60, Ts 0.05
constexpr double kHw = 0.865;

PlannerInput At(double x, double y, double theta, double speed, std::vector<ObservedObject> objects = {}) {
  PlannerInput in;
  in.ego << x, y, theta, 0.0, 0.0;
  in.speed = speed;
  in.objects = std::move(objects);
  return in;
}

void CheckTubeOrdered(const PlannerOutput& out) {
  REQUIRE(out.stages.size() == static_cast<size_t>(kHorizon.N + 1));
  for (const Stage& st : out.stages) REQUIRE(st.e_lat_min <= st.e_lat_max);
}

}  // namespace

TEST_CASE("planner: on a free street the reference is the lane centreline, sampled at the speeds") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  Planner planner(road, {"AB"}, PlannerSettings{}, kEgo, kHorizon);
  const PlannerOutput out = planner.Plan(At(5.0, k * 1.6 + 0.2, 0.05, 0.0));
  CheckTubeOrdered(out);
  CHECK(out.lane == "AB_2");
  CHECK(out.s == Approx(5.0).margin(1e-9));
  // From the front bumper after this step.
  CHECK(out.route_remaining == Approx(195.0 - kEgo.front() - out.speed_command * 0.05).margin(1e-6));
  double v_prev = 0.0;
  for (int i = 0; i <= kHorizon.N; ++i) {
    const Stage& st = out.stages[i];
    CAPTURE(i);
    CHECK(st.ref.y == Approx(k * 1.6).margin(1e-9));
    CHECK(st.ref.theta == Approx(0.0).margin(1e-9));
    CHECK(st.ref.kappa == Approx(0.0).margin(1e-9));
    CHECK(st.v - v_prev <= 1.5 * 0.05 + 1e-12);  // max_accel
    CHECK(st.v > v_prev);
    if (i > 0) CHECK(out.stage_s[i] - out.stage_s[i - 1] == Approx(out.stages[i - 1].v * 0.05).margin(1e-12));
    CHECK(st.ref.x == Approx(out.stage_s[i]).margin(1e-9));
    v_prev = st.v;
    // Kerb side: the car lane's edge; centre side: edge + oncoming_reach (0.5), minus half width.
    CHECK(KerbBound(st, k) == Approx(1.6 - kHw).margin(1e-9));
    CHECK(CentreBound(st, k) == Approx(1.6 + 0.5 - kHw).margin(1e-9));
  }
  CHECK(out.speed_command == Approx(1.5 * 0.05).margin(1e-12));
  // Cruising: the speed stays at the target.
  const PlannerOutput cruise = planner.Plan(At(20.0, k * 1.6, 0.0, 8.0));
  for (const Stage& st : cruise.stages) CHECK(st.v == Approx(8.0).margin(1e-12));
}

TEST_CASE("planner: the tube never reaches over the sidewalk, a bike lane only when allowed") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  PlannerSettings s;
  s.allow_bike_lane = true;
  const RoadModel with_bike = StraightStreet(lefthand);
  const double k = with_bike.kerb_sign();
  Planner p1(with_bike, {"AB"}, s, kEgo, kHorizon);
  const PlannerOutput o1 = p1.Plan(At(5.0, k * 1.6, 0.0, 8.0));
  // Over the bike lane (1.5 m) up to the sidewalk's edge, not beyond.
  for (const Stage& st : o1.stages) CHECK(KerbBound(st, k) == Approx(1.6 + kBikeWidth - kHw).margin(1e-9));

  const RoadModel walk_only = StraightStreet(lefthand, 100.0, /*bike=*/false);
  Planner p2(walk_only, {"AB"}, s, kEgo, kHorizon);
  const PlannerOutput o2 = p2.Plan(At(5.0, k * 1.6, 0.0, 8.0));
  for (const Stage& st : o2.stages) CHECK(KerbBound(st, k) == Approx(1.6 - kHw).margin(1e-9));
}

TEST_CASE("planner: an object on the kerb side cuts the kerb bound, on the correct side") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  // A cyclist riding on the line between car and bike lane, beside the ego, at the ego's speed:
  // its near edge is at the lane edge (1.6), so the kerb bound is 1.6 − 0.3 − 0.865 = 0.435.
  const ObservedObject cyclist = MovingObject("bike", ObjectClass::kCyclist, {11.0, k * (1.6 + 1.9), 0.0, 1.8, 0.6},
                                             Point(8.0, 0.0));
  Planner planner(road, {"AB"}, PlannerSettings{}, kEgo, kHorizon);
  const PlannerOutput out = planner.Plan(At(10.0, k * 1.6, 0.0, 8.0, {cyclist}));
  CheckTubeOrdered(out);
  for (const Stage& st : out.stages) {
    CHECK(KerbBound(st, k) == Approx(0.435).margin(1e-9));
    CHECK(CentreBound(st, k) == Approx(1.6 + 0.5 - kHw).margin(1e-9));
    CHECK(st.v == Approx(8.0).margin(1e-12));  // not in the path: no slowing
  }
  // The kerb is on the left in LHT: the left bound (e_max) is the one cut.
  if (lefthand) {
    CHECK(out.stages[0].e_lat_max == Approx(0.435).margin(1e-9));
  } else {
    CHECK(out.stages[0].e_lat_min == Approx(-0.435).margin(1e-9));
  }
}

TEST_CASE("planner: the reach into the oncoming lane is withdrawn while oncoming traffic is near") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  const ObservedObject oncoming = MovingObject("car", ObjectClass::kCar, {60.0, -k * 1.6, 3.14159265358979, 4.5, 1.8},
                                              Point(-8.0, 0.0));
  Planner planner(road, {"AB"}, PlannerSettings{}, kEgo, kHorizon);
  const PlannerOutput out = planner.Plan(At(10.0, k * 1.6, 0.0, 8.0, {oncoming}));
  CheckTubeOrdered(out);
  // Stage 0: the car's rear (57.75) is beyond the ego's front + 10 m (23.4): reach kept.
  CHECK(CentreBound(out.stages[0], k) == Approx(1.6 + 0.5 - kHw).margin(1e-9));
  // Stage 60 (3 s): ego front at 37.4, car at 33.75..38.25: the lane is occupied, no reach.
  CHECK(CentreBound(out.stages[60], k) == Approx(1.6 - kHw).margin(1e-9));
  for (const Stage& st : out.stages) CHECK(st.v == Approx(8.0).margin(1e-12));  // in its own lane
}

TEST_CASE("planner: L-junction reference, tube shrinking before and inside the junction") {
  const bool lefthand = GENERATE(true, false);
  const double turn = GENERATE(1.0, -1.0);
  CAPTURE(lefthand, turn);
  const RoadModel road = LJunction(lefthand, turn, 20.0);
  PlannerSettings s;
  Planner planner(road, {"AJ", "JB"}, s, kEgo, kHorizon);
  const RoutePath& path = planner.path();
  const RoutePiece& arc = path.pieces()[1];

  // Far from the junction the tube is the open-road tube.
  const PlannerOutput far = planner.Plan(At(2.0, 0.0, 0.0, 3.0));
  CHECK(far.stages[0].e_lat_max - far.stages[0].e_lat_min == Approx(2 * (1.6 - kHw)).margin(1e-9));

  // Approaching: the width shrinks monotonically, to 2·junction_tube inside.
  Planner p2(road, {"AJ", "JB"}, s, kEgo, kHorizon);
  const PlannerOutput out = p2.Plan(At(38.0, 0.0, 0.0, 7.0));
  CheckTubeOrdered(out);
  bool inside = false;
  for (int i = 0; i <= kHorizon.N; ++i) {
    CAPTURE(i, out.stage_s[i]);
    const Stage& st = out.stages[i];
    const double width = st.e_lat_max - st.e_lat_min;
    if (i > 0 && out.stage_s[i] < arc.s_begin) {
      CHECK(width <= out.stages[i - 1].e_lat_max - out.stages[i - 1].e_lat_min + 1e-12);
    }
    if (out.stage_s[i] > arc.s_begin + 0.5 && out.stage_s[i] < arc.s_end - 0.5) {
      inside = true;
      CHECK(st.e_lat_max == Approx(s.tube.junction_tube).margin(1e-9));
      CHECK(st.e_lat_min == Approx(-s.tube.junction_tube).margin(1e-9));
    }
  }
  CHECK(inside);
  CHECK(out.stages[0].e_lat_max - out.stages[0].e_lat_min < 2 * (1.6 - kHw) - 0.02);  // 12 m before: shrinking

  // In the turn: curvature 1/R within 10%, speed within the lateral-acceleration limit.
  Planner p3(road, {"AJ", "JB"}, s, kEgo, kHorizon);
  const double s_mid = 0.5 * (arc.s_begin + arc.s_end);
  const ReferencePose mid = path.At(s_mid - 5.0);
  const PlannerOutput turn_out = p3.Plan(At(mid.x, mid.y, mid.theta, 5.0));
  CHECK(turn_out.lane == ":J_0_0");
  bool checked = false;
  for (int i = 0; i <= kHorizon.N; ++i) {
    if (std::abs(turn_out.stage_s[i] - s_mid) < 3.0) {
      CHECK(turn_out.stages[i].ref.kappa == Approx(turn / 20.0).epsilon(0.10));
      checked = true;
    }
    // v ≤ sqrt(a_lat / |κ|) with a_lat = 2 m/s² (1% for interpolating between samples).
    const double kap = std::abs(path.At(turn_out.stage_s[i]).kappa);
    if (kap > 1e-3) CHECK(turn_out.stages[i].v <= 1.01 * std::sqrt(2.0 / kap));
  }
  CHECK(checked);
}

TEST_CASE("planner: closed loop stops behind a stopped leader with the standstill gap") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  const PlannerSettings s;
  const ObservedObject leader = MovingObject("leader", ObjectClass::kCar, {70.0, k * 1.6, 0.0, 4.5, 1.8},
                                            Point(0.0, 0.0));
  Planner planner(road, {"AB"}, s, kEgo, kHorizon);
  double x = 5.0, v = 8.0;
  for (int step = 0; step < 600; ++step) {
    const PlannerOutput out = planner.Plan(At(x, k * 1.6, 0.0, v, {leader}));
    CheckTubeOrdered(out);
    REQUIRE(out.speed_command >= 0.0);
    REQUIRE(v - out.speed_command <= s.emergency_decel * kHorizon.Ts + 1e-12);
    v = out.speed_command;
    x += v * kHorizon.Ts;
    REQUIRE(x + kEgo.front() < 70.0 - 2.25);  // never touches it
  }
  const double gap = 70.0 - 2.25 - (x + kEgo.front());
  CHECK(v < 0.05);
  CHECK(gap >= s.standstill_gap - 0.3);
  CHECK(gap <= s.standstill_gap + 1.0);
}

TEST_CASE("planner: yields to a pedestrian crossing in the path, not to one on the sidewalk") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  const PlannerSettings s;
  // Standing on the sidewalk beside the path: no effect.
  {
    const ObservedObject ped = MovingObject("p", ObjectClass::kPedestrian, {40.0, k * 5.5, 0.0, 0.5, 0.5},
                                           Point(0, 0), true);
    Planner planner(road, {"AB"}, s, kEgo, kHorizon);
    const PlannerOutput out = planner.Plan(At(20.0, k * 1.6, 0.0, 8.0, {ped}));
    for (const Stage& st : out.stages) CHECK(st.v == Approx(8.0).margin(1e-12));
  }
  // Crossing from the kerb toward the centre at 0.8 m/s, starting on the sidewalk edge: it is
  // in the ego's lane from about 2.5 s to 5.6 s, when the ego would be there.
  ObservedObject ped = MovingObject("p", ObjectClass::kPedestrian, {40.0, k * 4.7, 0.0, 0.5, 0.5},
                                   Point(0, -k * 0.8));
  Planner planner(road, {"AB"}, s, kEgo, kHorizon);
  double x = 10.0, v = 8.0, t = 0.0, min_v = 8.0;
  for (int step = 0; step < 400; ++step) {
    const ObservedObject now = Advance(ped, t);
    const PlannerOutput out = planner.Plan(At(x, k * 1.6, 0.0, v, {now}));
    v = out.speed_command;
    min_v = std::min(min_v, v);
    x += v * kHorizon.Ts;
    t += kHorizon.Ts;
    // While the pedestrian is within the ego's lane (± half width + its half size), the ego's
    // front stays behind it.
    const double lat = k * (now.box.y - k * 1.6);
    if (std::abs(lat) < kHw + 0.25) REQUIRE(x + kEgo.front() < 40.0 - 0.25);
  }
  CHECK(min_v < 0.1);  // it stopped
  CHECK(x > 60.0);     // and drove on once the pedestrian had crossed
}

TEST_CASE("planner: waits before a zebra while a pedestrian crosses it, not on it") {
  // A 4 m zebra over the street at x = 58..62. The pedestrian walks it from the kerb along its
  // far side (x = 61.5) at 1.0 m/s: the per-pedestrian stop, 2 m before it, would leave the
  // ego's front on the zebra (at 59.25 m). The crossing rule stops the front kStopLineGap before
  // the zebra, while the pedestrian is on the zebra in the ego's corridor or about to be.
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  AddCrossing(&road, ":Z_c0_0", Point(60.0, k * 4.7), Point(60.0, -k * 4.7));
  const ObservedObject ped = MovingObject("p", ObjectClass::kPedestrian, {61.5, k * 6.5, 0.0, 0.5, 0.5},
                                         Point(0, -k * 1.0));
  Planner planner(road, {"AB"}, PlannerSettings{}, kEgo, kHorizon);
  double x = 30.0, v = 8.0, t = 0.0, front_max_waiting = 0.0;
  bool waited = false;
  for (int step = 0; step < 500; ++step, t += kHorizon.Ts) {
    const ObservedObject now = Advance(ped, t);
    const PlannerOutput out = planner.Plan(At(x, k * 1.6, 0.0, v, {now}));
    v = out.speed_command;
    x += v * kHorizon.Ts;
    // While the pedestrian is in the lane (± half width + its half size) the front is off the zebra.
    if (std::abs(now.box.y - k * 1.6) < kHw + 0.35) {
      REQUIRE(x + kEgo.front() < 58.0);
      front_max_waiting = std::max(front_max_waiting, x + kEgo.front());
      waited = waited || v < 0.05;
    }
  }
  CHECK(waited);
  CHECK(58.0 - front_max_waiting == Approx(kStopLineGap).margin(0.3));
  CHECK(x > 100.0);  // and drove on once it had crossed
}

TEST_CASE("planner: a zebra is no stop for pedestrians beside it, walking away, or too late to stop for") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  AddCrossing(&road, ":Z_c0_0", Point(60.0, k * 4.7), Point(60.0, -k * 4.7));
  auto first_plan = [&](double x, const ObservedObject& p) {
    Planner planner(road, {"AB"}, PlannerSettings{}, kEgo, kHorizon);
    return planner.Plan(At(x, k * 1.6, 0.0, 8.0, {p}));
  };
  auto cruises = [](const PlannerOutput& out) {
    for (const Stage& st : out.stages) {
      if (st.v != Approx(8.0).margin(1e-12)) return false;
    }
    return true;
  };
  using O = ObjectClass;
  // Standing at the kerb end of the zebra; walking along the sidewalk past it; on the zebra,
  // across the ego's lane already and walking away from it.
  CHECK(cruises(first_plan(10.0, MovingObject("kerb", O::kPedestrian, {60.0, k * 5.4, 0.0, 0.5, 0.5}, Point(0, 0)))));
  CHECK(cruises(first_plan(10.0, MovingObject("along", O::kPedestrian, {52.0, k * 5.7, 0.0, 0.5, 0.5},
                                              Point(1.4, 0)))));
  CHECK(cruises(first_plan(10.0, MovingObject("away", O::kPedestrian, {60.0, -k * 1.0, 0.0, 0.5, 0.5},
                                              Point(0, -k * 1.2)))));
  // Stepping onto it, 3.8 s from the ego's corridor (beyond the 3 s horizon): braked for from
  // 20 m, not from 10 m (8 m/s needs 10.7 m at 3 m/s² to stop 1 m before it: too late; the ego
  // is over it 1.5 s before the pedestrian reaches its lane).
  const ObservedObject coming = MovingObject("coming", O::kPedestrian, {60.0, k * 7.7, 0.0, 0.5, 0.5},
                                             Point(0, -k * 1.2));
  CHECK_FALSE(cruises(first_plan(58.0 - 20.0 - kEgo.front(), coming)));
  CHECK(cruises(first_plan(58.0 - 10.0 - kEgo.front(), coming)));
}

TEST_CASE("planner: a pedestrian walking ahead in the lane is followed, with plans that say so") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 300.0);
  const double k = road.kerb_sign();
  const PlannerSettings s;
  // Walking along the lane centre at 1.2 m/s, 30 m ahead of the ego's front.
  const ObservedObject ped = MovingObject("p", ObjectClass::kPedestrian, {40.0, k * 1.6, 0.0, 0.5, 0.5},
                                         Point(1.2, 0.0));
  Planner planner(road, {"AB"}, s, kEgo, kHorizon);
  double x = 10.0 - kEgo.front(), v = 8.0, t = 0.0;
  double last_stage_speed = 0.0;
  for (int step = 0; step < 600; ++step) {  // 30 s
    const ObservedObject now = Advance(ped, t);
    const PlannerOutput out = planner.Plan(At(x, k * 1.6, 0.0, v, {now}));
    v = out.speed_command;
    x += v * kHorizon.Ts;
    t += kHorizon.Ts;
    REQUIRE(x + kEgo.front() < now.box.x - 0.25);  // never touches it
    last_stage_speed = out.stages.back().v;
  }
  // It ends up walking behind the pedestrian, and its plans say it goes on at about that pace
  // (a stop point where the pedestrian is now would make every plan end at standstill).
  CHECK(v == Approx(1.2).margin(0.15));
  CHECK(last_stage_speed > 0.9);
}

TEST_CASE("planner: a pedestrian walking toward the ego in the lane is passed beside where there is room") {
  const bool lefthand = GENERATE(true, false);
  // Its centre this far toward the kerb from the lane centre: 1.0 m (0.35 m inside the lane's
  // edge) or 0.5 m, and the body fits between it and the lane's centre-side limit (1.6 m +
  // oncoming_reach); on the lane centre it does not.
  const double offset = GENERATE(1.0, 0.5, 0.0);
  CAPTURE(lefthand, offset);
  const RoadModel road = StraightStreet(lefthand, 300.0);
  const double k = road.kerb_sign();
  const PlannerSettings s;
  const ObservedObject ped = MovingObject("p", ObjectClass::kPedestrian, {80.0, k * (1.6 + offset), 0.0, 0.5, 0.5},
                                         Point(-1.2, 0.0));
  Planner planner(road, {"AB"}, s, kEgo, kHorizon);
  // The ego moves sideways into the tube of its whole horizon at ≤ 0.4 m/s, as the MPC would.
  double x = 10.0, e = 0.0, v = 8.0, t = 0.0, min_v = v, min_gap = 1e9, max_v_beside = 0.0;
  for (int step = 0; step < 400; ++step) {
    const ObservedObject now = Advance(ped, t);
    if (x - kEgo.rear_overhang > now.box.x + 0.25) break;  // passed
    const PlannerOutput out = planner.Plan(At(x, k * 1.6 + e, 0.0, v, {now}));
    CheckTubeOrdered(out);
    double lo = -1e9, hi = 1e9;
    for (const Stage& st : out.stages) lo = std::max(lo, st.e_lat_min), hi = std::min(hi, st.e_lat_max);
    e += std::clamp(std::clamp(0.0, lo, hi) - e, -0.02, 0.02);
    v = out.speed_command;
    min_v = std::min(min_v, v);
    if (std::abs(now.box.x - (x + 0.5 * (kEgo.front() - kEgo.rear_overhang))) < 0.5 * kEgo.length + 0.25) {
      min_gap = std::min(min_gap, offset - 0.25 - (k * e + kHw));  // sideways, body to pedestrian
      max_v_beside = std::max(max_v_beside, v);
    }
    x += v * kHorizon.Ts;
    t += kHorizon.Ts;
  }
  if (offset > 0.0) {
    // No stop for it (standing, it would walk into the car): the ego slows to pass it.
    CHECK(min_v >= s.pedestrian_pass_speed - 0.1);
    CHECK(max_v_beside <= s.pedestrian_pass_speed + 1e-9);
    CHECK(min_gap >= s.tube.object_margin - 0.02);  // the tube took the body round it
  } else {
    CHECK(min_v < 0.1);  // no room: the ego stops, as before
  }
}

TEST_CASE("planner: the reference moves around a protruding parked car, smoothly and collision-free") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  const PlannerSettings s;  // clearance 0.5
  // Parked in the bike lane, protruding 0.6 m into the car lane (near edge 1.0 m from the lane centre).
  const OrientedBox car{60.0, k * (1.6 + 1.9), 0.0, 4.5, 1.8};
  const ObservedObject parked = MovingObject("parked", ObjectClass::kStatic, car, Point(0, 0), /*is_static=*/true);
  const double needed = kHw + s.static_obstacle_clearance - 1.0;  // 0.365 toward the centre
  Planner planner(road, {"AB"}, s, kEgo, kHorizon);
  ReferencePose pose{5.0, k * 1.6, 0.0, 0.0};
  double v = 8.0, max_shift = 0.0, min_gap = 1e9;
  PlannerOutput prev;
  for (int step = 0; step < 300; ++step) {
    const PlannerOutput out = planner.Plan(At(pose.x, pose.y, pose.theta, v, {parked}));
    CheckTubeOrdered(out);
    for (int i = 0; i <= kHorizon.N; ++i) {
      const double shift = out.shift[i];
      max_shift = std::max(max_shift, -k * shift);
      CHECK(-k * shift >= -1e-12);  // toward the centre only
      if (i > 0) CHECK(std::abs(shift - out.shift[i - 1]) < 0.02);  // smooth ramp
      // The reference itself is collision-free: the kerb bound never closes in on it.
      CHECK(KerbBound(out.stages[i], k) >= s.static_obstacle_clearance - s.tube.object_margin - 1e-6);
    }
    // Consistent from step to step: the shift depends on the arc length only.
    if (step > 0) {
      for (int i = 0; i + 1 <= kHorizon.N; ++i) {
        CHECK(out.stage_s[i] == Approx(prev.stage_s[i + 1]).margin(1e-6));
        CHECK(out.shift[i] == Approx(prev.shift[i + 1]).margin(1e-6));
      }
    }
    CHECK(out.speed_command == Approx(8.0).margin(1e-9));  // passes without slowing
    // Perfect tracking: the ego is where stage 1 said.
    pose = out.stages[1].ref;
    v = out.speed_command;
    const BoxSeparation sep = Separation(kEgo.At(pose.x, pose.y, pose.theta), car);
    if (sep.longitudinal_overlap) min_gap = std::min(min_gap, sep.lateral);
    prev = out;
  }
  CHECK(pose.x > 80.0);
  CHECK(max_shift == Approx(needed).margin(0.01));
  CHECK(min_gap >= s.static_obstacle_clearance - 0.02);
  CHECK(pose.y == Approx(k * 1.6).margin(1e-6));  // back on the centreline afterwards
}

TEST_CASE("planner: with speed from safety the ego lets an oncoming car through a pinch first") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  // The parked car of the test above (0.6 m into the lane: the reference shifts 0.365 m toward
  // the centre) and a car coming the other way that meets the ego beside it at 8 m/s. The gap
  // between them, 1.0 + 2.3 m, leaves the 1.73 m ego less than 1 m on each side: a pinch.
  const OrientedBox car{60.0, k * (1.6 + 1.9), 0.0, 4.5, 1.8};
  const ObservedObject parked = MovingObject("parked", ObjectClass::kStatic, car, Point(0, 0), /*is_static=*/true);
  const ObservedObject oncoming0 =
      MovingObject("oncoming", ObjectClass::kCar, {112.0, -k * 1.6, 3.14159265358979, 4.5, 1.8}, Point(-8.0, 0.0));
  auto drive = [&](bool speed_from_safety, double* meet_offset, double* min_speed_before) {
    PlannerSettings s;
    s.speed_from_safety.enabled = speed_from_safety;
    Planner planner(road, {"AB"}, s, kEgo, kHorizon);
    ReferencePose pose{5.0, k * 1.6, 0.0, 0.0};
    double v = 8.0;
    *meet_offset = NAN;
    *min_speed_before = v;
    for (int step = 0; step < 400; ++step) {
      const ObservedObject oncoming = Advance(oncoming0, step * kHorizon.Ts);
      const PlannerOutput out = planner.Plan(At(pose.x, pose.y, pose.theta, v, {parked, oncoming}));
      CheckTubeOrdered(out);
      pose = out.stages[1].ref;  // perfect tracking
      v = out.speed_command;
      // Where the ego is when the oncoming car's front is abreast of the ego's rear axle.
      if (std::isnan(*meet_offset) && oncoming.box.x - 2.25 <= pose.x) *meet_offset = k * (pose.y - k * 1.6);
      if (pose.x < car.x) *min_speed_before = std::min(*min_speed_before, v);
    }
    return pose;
  };
  double meet_plain = 0.0, meet_yield = 0.0, slowest_plain = 0.0, slowest_yield = 0.0;
  const ReferencePose end_plain = drive(false, &meet_plain, &slowest_plain);
  const ReferencePose end_yield = drive(true, &meet_yield, &slowest_yield);
  CAPTURE(meet_plain, meet_yield, slowest_plain, slowest_yield);
  // Without it the ego meets the car at full speed, shifted toward it by the parked car.
  CHECK(slowest_plain == Approx(8.0));
  CHECK(-meet_plain > 0.3);
  // With it the ego stops before the shift and meets the car in its own lane, then goes on.
  CHECK(slowest_yield < 0.1);
  CHECK(std::abs(meet_yield) < 0.01);
  CHECK(end_plain.x > 150.0);
  CHECK(end_yield.x > 80.0);
}

TEST_CASE("planner: no room beside an object gives a collapsed, never inverted, tube") {
  const RoadModel road = StraightStreet(true, 200.0);
  // Two cyclists squeezing the ego from both sides, riding along with it.
  const ObservedObject a = MovingObject("a", ObjectClass::kCyclist, {12.0, 1.6 + 0.9, 0.0, 1.8, 0.6}, Point(8, 0));
  const ObservedObject b = MovingObject("b", ObjectClass::kCyclist, {12.0, 1.6 - 0.9, 0.0, 1.8, 0.6}, Point(8, 0));
  Planner planner(road, {"AB"}, PlannerSettings{}, kEgo, kHorizon);
  const PlannerOutput out = planner.Plan(At(10.0, 1.6, 0.0, 8.0, {a, b}));
  CheckTubeOrdered(out);
  CHECK(out.tube_collapsed);
  CHECK(out.stages[0].e_lat_min == Approx(out.stages[0].e_lat_max).margin(1e-12));
}

TEST_CASE("planner: a car driving up behind the ego in its lane does not cut the tube; one passing beside does") {
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  // Ego at 8 m/s, rear bumper at 49.342; a car 9 m behind at 16 m/s, predicted into the ego's
  // body from stage 23 on. In line with the ego (0.05 m toward the kerb) it is the follower's
  // job to keep clear: without the rule its cut collapsed the tube to the lane's edge.
  const auto behind = [&](double y) {
    return MovingObject("car", ObjectClass::kCar, {38.0, k * (1.6 + y), 0.0, 4.5, 1.8}, Point(16.0, 0.0));
  };
  Planner planner(road, {"AB"}, PlannerSettings{}, kEgo, kHorizon);
  PlannerOutput out = planner.Plan(At(50.0, k * 1.6, 0.0, 8.0, {behind(0.05)}));
  CheckTubeOrdered(out);
  CHECK_FALSE(out.tube_collapsed);
  for (int i = 0; i <= kHorizon.N; ++i) {
    CAPTURE(i);
    CHECK(KerbBound(out.stages[i], k) == Approx(1.6 - kHw).margin(1e-9));
    CHECK(CentreBound(out.stages[i], k) == Approx(1.6 + 0.5 - kHw).margin(1e-9));
  }
  // 1.9 m toward the centre line its near edge passes 1.0 m from the ego's centre: that one
  // cuts once alongside (1.0 − 0.3 − 0.865), and not before (where it only withdraws the reach).
  Planner planner2(road, {"AB"}, PlannerSettings{}, kEgo, kHorizon);
  out = planner2.Plan(At(50.0, k * 1.6, 0.0, 8.0, {behind(-1.9)}));
  CheckTubeOrdered(out);
  CHECK(CentreBound(out.stages[0], k) == Approx(1.6 - kHw).margin(1e-9));
  CHECK(CentreBound(out.stages[40], k) == Approx(1.0 - 0.3 - kHw).margin(1e-9));
}

TEST_CASE("planner: bad input is an InputError naming the field") {
  const RoadModel road = StraightStreet(true);
  const PlannerSettings ok;
  REQUIRE_THROWS_WITH(Planner(road, {"AB", "nowhere"}, ok, kEgo, kHorizon),
                      Catch::Contains("route[1]") && Catch::Contains("nowhere"));
  RoadModel walk = road;
  walk.lanes["AB_2"].allows_cars = false;
  REQUIRE_THROWS_WITH(Planner(walk, {"AB"}, ok, kEgo, kHorizon), Catch::Contains("no lane open to cars"));

  PlannerSettings bad = ok;
  bad.emergency_decel = 2.0;  // below max_decel 3.0
  REQUIRE_THROWS_WITH(Planner(road, {"AB"}, bad, kEgo, kHorizon), Catch::Contains("planner.emergency_decel"));
  bad = ok;
  bad.target_speed = -1.0;
  REQUIRE_THROWS_WITH(Planner(road, {"AB"}, bad, kEgo, kHorizon), Catch::Contains("planner.target_speed"));
  bad = ok;
  bad.oncoming_reach = NAN;
  REQUIRE_THROWS_WITH(Planner(road, {"AB"}, bad, kEgo, kHorizon), Catch::Contains("planner.oncoming_reach"));
  bad = ok;
  bad.path.spacing = 0.0;
  REQUIRE_THROWS_WITH(Planner(road, {"AB"}, bad, kEgo, kHorizon), Catch::Contains("planner.path.spacing"));
  Horizon h;
  h.Ts = 0.0;
  REQUIRE_THROWS_WITH(Planner(road, {"AB"}, ok, kEgo, h), Catch::Contains("horizon.Ts"));

  Planner planner(road, {"AB"}, ok, kEgo, kHorizon);
  ObservedObject o = MovingObject("nan", ObjectClass::kCar, {30, NAN, 0, 4, 1.8}, Point(0, 0));
  REQUIRE_THROWS_WITH(planner.Plan(At(5.0, 1.6, 0.0, 8.0, {o})),
                      Catch::Contains("objects[0] ('nan').box") && Catch::Contains("non-finite"));
  o = MovingObject("neg", ObjectClass::kCar, {30, 1.6, 0, -4, 1.8}, Point(0, 0));
  REQUIRE_THROWS_WITH(planner.Plan(At(5.0, 1.6, 0.0, 8.0, {o})), Catch::Contains("objects[0] ('neg').box.length"));
  REQUIRE_THROWS_WITH(planner.Plan(At(5.0, 1.6, 0.0, -1.0)), Catch::Contains("speed"));
  REQUIRE_THROWS_WITH(planner.Plan(At(NAN, 1.6, 0.0, 1.0)), Catch::Contains("ego[0]"));
}

TEST_CASE("planner: closed loop through the L-junction to the route end") {
  const bool lefthand = GENERATE(true, false);
  const double turn = GENERATE(1.0, -1.0);
  CAPTURE(lefthand, turn);
  const RoadModel road = LJunction(lefthand, turn, 20.0);
  Planner planner(road, {"AJ", "JB"}, PlannerSettings{}, kEgo, kHorizon);
  ReferencePose pose{1.0, 0.0, 0.0, 0.0};
  double v = 0.0, remaining = 1e9;
  std::vector<std::string> lanes;
  int steps = 0;
  for (; steps < 2000; ++steps) {
    const PlannerOutput out = planner.Plan(At(pose.x, pose.y, pose.theta, v));
    CheckTubeOrdered(out);
    if (lanes.empty() || lanes.back() != out.lane) lanes.push_back(out.lane);
    REQUIRE(out.route_remaining < remaining);  // always progressing
    remaining = out.route_remaining;
    if (remaining <= 0.0) break;
    for (const Stage& st : out.stages) REQUIRE(std::abs(st.ref.kappa) <= 0.2 + 1e-12);
    // Curves are taken at v ≤ sqrt(a_lat/|κ|), braked for in advance at no more than max_decel.
    const double kap = std::abs(planner.path().At(out.s).kappa);
    if (kap > 1e-3) REQUIRE(out.speed_command <= 1.01 * std::sqrt(2.0 / kap));
    // (the profile v(s) = sqrt(v_c² + 2b·Δs) sampled in time overshoots b·Ts by ≈ (b·Ts)²/2v: 5%)
    REQUIRE(v - out.speed_command <= 1.05 * 3.0 * kHorizon.Ts);
    REQUIRE(out.speed_command <= 8.0 + 1e-12);
    // Perfect tracking: the next pose is stage 1; the reference moves by v·Ts without jumps.
    const ReferencePose next = out.stages[1].ref;
    REQUIRE(std::hypot(next.x - pose.x, next.y - pose.y) == Approx(out.speed_command * kHorizon.Ts).margin(0.01));
    REQUIRE(std::abs(WrapAngle(next.theta - pose.theta)) < 0.2 * out.speed_command * kHorizon.Ts + 0.005);
    pose = next;
    v = out.speed_command;
  }
  CHECK(remaining <= 0.0);
  CHECK(lanes == std::vector<std::string>{"AJ_2", ":J_0_0", "JB_2"});
  CHECK(pose.theta == Approx(turn * 3.14159265358979 / 2).margin(1e-3));
  CHECK(pose.x == Approx(70.0).margin(0.01));  // on JB's centreline
}

TEST_CASE("planner: stops before a junction while its light is red, drives on at green") {
  // The L-junction's entering link (internal lane :J_0_0) is signalised: red until t = 20 s,
  // then green. Following its own plan, the ego stops with its front kStopLineGap before the
  // junction, stays there while red, and drives through once green.
  const bool lefthand = GENERATE(true, false);
  CAPTURE(lefthand);
  const RoadModel road = LJunction(lefthand, 1.0, 20.0);
  Planner planner(road, {"AJ", "JB"}, PlannerSettings{}, kEgo, kHorizon);
  const double entry = planner.path().pieces()[1].s_begin;
  REQUIRE(planner.path().pieces()[1].lane == ":J_0_0");
  ReferencePose pose{1.0, 0.0, 0.0, 0.0};
  double v = 8.0, t = 0.0, s = 0.0, front_at_red = -1.0;
  int asked = 0;
  for (int step = 0; step < 1200; ++step, t += kHorizon.Ts) {
    PlannerInput in = At(pose.x, pose.y, pose.theta, v);
    in.signal = [&](const std::string& lane) {
      ++asked;
      return lane == ":J_0_0" ? (t < 20.0 ? 'r' : 'G') : '\0';
    };
    const PlannerOutput out = planner.Plan(in);
    s = out.s;
    if (t < 20.0) {
      REQUIRE(s + kEgo.front() < entry);  // never enters at red
      front_at_red = s + kEgo.front();
    }
    if (out.route_remaining <= 0.0) break;
    pose = out.stages[1].ref;
    v = out.speed_command;
  }
  CHECK(asked > 0);
  CHECK(entry - front_at_red == Approx(kStopLineGap).margin(0.3));  // stopped at the line
  CHECK(s > entry + 20.0);  // and through the junction after the light turned green
}

TEST_CASE("planner: a light that turns yellow too close to stop for is driven through") {
  const RoadModel road = LJunction(false, 1.0, 20.0);
  Planner planner(road, {"AJ", "JB"}, PlannerSettings{}, kEgo, kHorizon);
  const double entry = planner.path().pieces()[1].s_begin;
  // 8 m/s needs 10.7 m at 3 m/s²: yellow with the front 12 m before the line is stopped for,
  // 6 m before it is not.
  for (const double before : {12.0, 6.0}) {
    CAPTURE(before);
    const ReferencePose p = planner.path().At(entry - before - kEgo.front());
    PlannerInput in = At(p.x, p.y, p.theta, 8.0);
    in.signal = [](const std::string& lane) { return lane == ":J_0_0" ? 'y' : '\0'; };
    Planner fresh(road, {"AJ", "JB"}, PlannerSettings{}, kEgo, kHorizon);
    const PlannerOutput out = fresh.Plan(in);
    const bool stops = out.stages.back().v < 0.05;
    CHECK(stops == (before > 10.0));
  }
}

TEST_CASE("planner: a parked car blocking more than the tube can reach around is waited behind") {
  const bool lefthand = GENERATE(true, false);
  // Near edge of the parked car from the lane centre: 0.2 m → shift 1.165 m fits the lane plus the
  // 0.5 m reach (≤ 1.235 m) and the ego passes; −0.1 m → 1.465 m does not: it stops behind.
  const double near_edge = GENERATE(0.2, -0.1);
  CAPTURE(lefthand, near_edge);
  const RoadModel road = StraightStreet(lefthand, 200.0);
  const double k = road.kerb_sign();
  const PlannerSettings s;
  const OrientedBox car{60.0, k * (1.6 + near_edge + 0.9), 0.0, 4.5, 1.8};
  const ObservedObject parked = MovingObject("parked", ObjectClass::kStatic, car, Point(0, 0), /*is_static=*/true);
  Planner planner(road, {"AB"}, s, kEgo, kHorizon);
  ReferencePose pose{5.0, k * 1.6, 0.0, 0.0};
  double v = 8.0, min_gap = 1e9;
  for (int step = 0; step < 500; ++step) {
    const PlannerOutput out = planner.Plan(At(pose.x, pose.y, pose.theta, v, {parked}));
    CheckTubeOrdered(out);
    for (const Stage& st : out.stages) {  // the (shifted) reference stays inside its tube
      REQUIRE(st.e_lat_min <= 1e-9);
      REQUIRE(st.e_lat_max >= -1e-9);
    }
    pose = out.stages[1].ref;
    v = out.speed_command;
    const BoxSeparation sep = Separation(kEgo.At(pose.x, pose.y, pose.theta), car);
    if (sep.longitudinal_overlap) min_gap = std::min(min_gap, sep.lateral);
    REQUIRE((sep.longitudinal_overlap ? sep.lateral : 1.0) > 0.0);  // never touches it
  }
  if (near_edge > 0.0) {
    CHECK(pose.x > 100.0);
    CHECK(min_gap >= s.static_obstacle_clearance - 0.02);
  } else {
    CHECK(v < 0.05);
    CHECK(pose.x + kEgo.front() < 60.0 - 2.25);
    CHECK(pose.x + kEgo.front() > 60.0 - 2.25 - s.standstill_gap - 1.0);
  }
}

TEST_CASE("planner: a lane change waits for a gap in the target lane") {
  // E1 200 m, lanes E1_1 (y = 4.8) and E1_2 (y = 1.6); planned with start_pos 100 m, the change
  // to E1_2 begins at 106 m. The ego is planned from x = 80 m at 8 m/s: it reaches the transition
  // in 3.25 s (the check looks 3 s ahead, the horizon) and could still stop before it.
  const RoadModel road = TwoLaneApproach(200.0);
  const PlannerSettings s;
  auto plan = [&](std::vector<ObservedObject> objects, double x = 80.0, double y = 4.8) {
    Planner planner(road, {"E1", "E2"}, s, kEgo, kHorizon, {}, 100.0);
    REQUIRE(planner.path().lane_changes().size() == 1);
    REQUIRE(planner.path().lane_changes()[0].s_begin == Approx(106.0).margin(0.1));
    return planner.Plan(At(x, y, 0.0, 8.0, std::move(objects)));
  };
  auto car = [](double x, double v, double y = 1.6) {
    return MovingObject("car", ObjectClass::kCar, {x, y, 0.0, 4.5, 1.8}, Point(v, 0.0));
  };
  // Waiting: the plan brakes to stop at the transition's start (v² ≤ 2 b (106 − s) at its end).
  auto waits = [&](const PlannerOutput& out) {
    const double left = 106.0 - out.stage_s.back();
    return left >= -1e-6 && out.stages.back().v <= std::sqrt(2.0 * s.max_decel * std::max(0.0, left)) + 0.05;
  };
  // Free target lane: no slowing down.
  const PlannerOutput free = plan({});
  CHECK_FALSE(waits(free));
  CHECK(free.speed_command >= 8.0);
  // A car that will be alongside when the ego gets there: the ego stops before the transition.
  CHECK(waits(plan({car(82.0, 8.0)})));
  // A fast car close behind in the target lane: refused; far behind: accepted
  // (gap needed behind the ego at 8 m/s for 14 m/s: 2 + 14·1 + (14² − 8²)/(2·3) = 38 m).
  CHECK(waits(plan({car(50.0, 14.0)})));
  CHECK_FALSE(waits(plan({car(10.0, 14.0)})));
  // A car well ahead at the same speed: accepted (the speed rule follows it after the change).
  CHECK_FALSE(waits(plan({car(150.0, 8.0)})));
  // A car in the ego's own lane is not in the target lane.
  CHECK_FALSE(waits(plan({car(60.0, 14.0, 4.8)})));
  // Once the transition has begun the ego is committed.
  CHECK_FALSE(waits(plan({car(112.0, 8.0)}, 108.0, 4.7)));
}

TEST_CASE("planner: the path speed respects what the steering can track (rate bound, comfort jerk, catch-up)") {
  // L-junction of 12 m radius: κ ramps 0 → 1/12 over the smoothing window at the arc's ends.
  const RoadModel road = LJunction(true, 1.0, 12.0, 16);
  PlannerSettings s;
  SteeringLimits slow;
  slow.max_rate = 0.05;
  slow.kappa_min = -0.2;
  slow.kappa_max = 0.2;
  Planner free(road, {"AJ", "JB"}, s, kEgo, kHorizon);
  Planner limited(road, {"AJ", "JB"}, s, kEgo, kHorizon, {}, 0.0, slow);
  const RoutePath& path = limited.path();
  const PathSpeedLimit v_free(path, s), v_lim(path, s, slow);
  // The steerable curvature's rate over the window the limit uses (path.smoothing_length / 2).
  auto rate = [&](double x) {
    const double h = 0.25 * s.path.smoothing_length;
    return std::abs(path.SampleAt(x + h).kappa - path.SampleAt(x - h).kappa) / (2.0 * h);
  };
  double max_rate = 0.0, slowest = INFINITY;
  for (const PathSample& p : path.samples()) {
    if (p.beyond_end) break;
    const double r = rate(p.s);
    max_rate = std::max(max_rate, r);
    // v ≤ η u_max / r wherever the curvature changes (1 % for interpolating).
    if (r > 1e-3) CHECK(v_lim.At(p.s) <= 1.01 * s.steering_margin * slow.max_rate / r);
    CHECK(v_lim.At(p.s) <= v_free.At(p.s) + 1e-12);
    slowest = std::min(slowest, v_lim.At(p.s));
  }
  REQUIRE(max_rate > 0.01);
  CAPTURE(max_rate, slowest);
  CHECK(slowest < 0.5 * v_free.At(path.pieces()[1].s_begin));  // the ramps are taken slowly ...
  CHECK(slowest > 0.3);                                         // ... but taken
  // The comfort jerk: v³ r ≤ j_max along the path (no rate bound here).
  SteeringLimits comfort;
  comfort.max_lateral_jerk = 1.0;
  comfort.max_lateral_accel = 1.0;
  const PathSpeedLimit v_comf(path, s, comfort);
  for (const PathSample& p : path.samples()) {
    const double r = rate(p.s);
    if (r > 1e-3) CHECK(std::pow(v_comf.At(p.s), 3) * r <= 1.03 * comfort.max_lateral_jerk);
    if (std::abs(p.kappa) > 1e-3) CHECK(v_comf.At(p.s) * v_comf.At(p.s) * std::abs(p.kappa) <= 1.01);
  }
  // Catch-up: an ego whose curvature is far from the path's is held slow, more the farther.
  CHECK(v_lim.CatchUp(0.0) == INFINITY);
  CHECK(v_lim.CatchUp(0.1) == Approx(s.steering_margin * 0.05 * std::sqrt(6.0 * kCatchUpDrift / 1e-3)));
  CHECK(v_lim.CatchUp(0.05) > v_lim.CatchUp(0.1));
  CHECK(v_free.CatchUp(0.1) == INFINITY);  // no rate bound, no catch-up limit
  PlannerInput in = At(20.0, 0.0, 0.0, 8.0);
  in.ego(kKappa) = 0.15;  // steering hard left on a straight
  const PlannerOutput out = limited.Plan(in);
  CHECK(out.speed_command <= 8.0 - 6.0 * kHorizon.Ts + 1e-9);  // braking at the emergency rate
  // Bad limits are refused.
  SteeringLimits bad;
  bad.max_rate = 0.0;
  CHECK_THROWS_AS(Planner(road, {"AJ", "JB"}, s, kEgo, kHorizon, {}, 0.0, bad), InputError);
}

TEST_CASE("planner: following the plan through a tight junction never asks for more curvature rate than the steering has") {
  // Perfect tracking (the next pose is stage 1): the reference's curvature then changes at
  // v |dκ/ds| per second, which the planner keeps within η u_max (with the windowed rate and
  // the braking pass, a few percent above at the ramps' steepest samples). Without the
  // steering limits the same loop asks for twice what the steering has.
  const RoadModel road = LJunction(true, 1.0, 12.0, 16);
  SteeringLimits slow;
  slow.max_rate = 0.05;
  slow.kappa_min = -0.2;
  slow.kappa_max = 0.2;
  auto max_rate = [&](const SteeringLimits& limits) {
    Planner planner(road, {"AJ", "JB"}, PlannerSettings{}, kEgo, kHorizon, {}, 0.0, limits);
    ReferencePose pose{1.0, 0.0, 0.0, 0.0};
    double v = 8.0, worst = 0.0;
    for (int steps = 0; steps < 6000; ++steps) {
      PlannerInput in = At(pose.x, pose.y, pose.theta, v);
      in.ego(kKappa) = in.ego(kKappaDes) = pose.kappa;
      const PlannerOutput out = planner.Plan(in);
      if (out.route_remaining <= 0.0) return worst;
      const ReferencePose next = out.stages[1].ref;
      worst = std::max(worst, std::abs(next.kappa - pose.kappa) / kHorizon.Ts);
      pose = next;
      v = out.speed_command;
    }
    FAIL("the route was not completed");
    return worst;
  };
  const double limited = max_rate(slow), free = max_rate(SteeringLimits{});
  CAPTURE(limited, free);
  CHECK(limited <= slow.max_rate);                                     // what the steering has
  CHECK(limited <= 1.2 * PlannerSettings{}.steering_margin * slow.max_rate);  // and about what it plans with
  CHECK(free > 1.5 * slow.max_rate);
}
