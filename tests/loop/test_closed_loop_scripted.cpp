// The closed loop against a scripted world (no SUMO): agents that move as the test says, the
// ego wherever the loop commands it. Shows the loop needs nothing of SUMO but world.h.

#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <set>

#include "closed_loop.h"
#include "metrics.h"
#include "planner/planner_fixtures.h"
#include "world.h"

using namespace clearance;
using namespace clearance::sim;
using clearance::testing::StraightStreet;

namespace {

// An agent whose footprint at time t is given by a function.
struct ScriptedAgent {
  std::string id;
  ObjectClass object_class = ObjectClass::kPedestrian;
  std::function<OrientedBox(double)> box;
  Point velocity = Point::Zero();
  bool is_static = true;
};

class ScriptedWorld final : public World {
 public:
  ScriptedWorld(RoadModel road, const State& start, double speed, std::vector<ScriptedAgent> agents)
      : road_(std::move(road)), start_(start), speed_(speed), agents_(std::move(agents)), ego_(start) {}

  const RoadModel& road() const override { return road_; }
  double time() const override { return t_; }
  const State& ego_start() const override { return start_; }
  double ego_start_speed() const override { return speed_; }
  void CommandEgo(const State& next, double) override { ego_ = next; }
  void Step() override {
    t_ += 0.05;
    ++steps;
    collisions_.clear();
    const OrientedBox ego = EgoFootprint{}.At(ego_(kX), ego_(kY), ego_(kTheta));
    for (const ObservedObject& o : Perceive(ego_)) {
      if (BoxesIntersect(ego, o.box)) collisions_.push_back(o.id);
    }
  }
  std::vector<ObservedObject> Perceive(const State&) const override {
    std::vector<ObservedObject> out;
    for (const ScriptedAgent& a : agents_) {
      ObservedObject o;
      o.id = a.id;
      o.object_class = a.object_class;
      o.box = a.box(t_);
      o.velocity = a.velocity;
      o.is_static = a.is_static;
      out.push_back(o);
    }
    return out;
  }
  std::vector<std::string> EgoCollisions() const override { return collisions_; }
  bool EgoOnNetwork() const override {
    return std::abs(ego_(kY)) < off_network_y && !(t_ > off_network_from - 1e-9 && t_ < off_network_until - 1e-9);
  }
  // Every agent, plus one far away that perception does not report (beyond any range).
  std::vector<ObservedObject> AllAgents() const override {
    std::vector<ObservedObject> all = Perceive(ego_);
    ObservedObject far;
    far.id = "zz_far";
    far.box = {5000.0, 0.0, 0.0, 4.5, 1.8};
    far.velocity = Point(3.0, 4.0);
    all.push_back(far);
    return all;
  }
  void ShowPlan(const std::vector<Stage>& stages, const std::vector<State>& predicted) override {
    ++plans;
    plan_stages = static_cast<int>(stages.size());
    predicted_states = static_cast<int>(predicted.size());
  }

  int steps = 0;
  double off_network_from = 0.0, off_network_until = 0.0;  // off the network for t in [from, until)
  int plans = 0, plan_stages = 0, predicted_states = 0;
  double off_network_y = 10.0;

 private:
  RoadModel road_;
  State start_;
  double speed_;
  std::vector<ScriptedAgent> agents_;
  State ego_;
  double t_ = 0.0;
  std::vector<std::string> collisions_;
};

// LHT street along +x, ego lane AB_2 at y = 1.6 (kerb on the left, y > 0).
Scenario StreetScenario(bool biasing) {
  Scenario s;
  s.name = "scripted";
  s.source = "scripted.yaml";
  s.duration = 30.0;
  s.ego.route = {"AB"};
  s.controller.biasing.enabled = biasing;
  return s;
}

State StartAt(double x, double y) {
  State x0;
  x0 << x, y, 0.0, 0.0, 0.0;
  return x0;
}

// A pedestrian standing 0.4 m inside the kerb-side edge of the ego lane's bike lane.
ScriptedAgent KerbPedestrian(double x) {
  return {"ped", ObjectClass::kPedestrian, [x](double) { return OrientedBox{x, 3.7, 0.0, 0.5, 0.6}; }};
}

}  // namespace

TEST_CASE("scripted world: free street, the ego keeps the lane centre and stops at the route end") {
  ScriptedWorld world(StraightStreet(true, 200.0), StartAt(10.0, 1.6), 8.0, {});
  const ClosedLoopResult r = RunClosedLoop(StreetScenario(false), world);
  CHECK(r.end_reason == "route_end");
  REQUIRE_FALSE(r.record.steps.empty());
  CHECK(world.steps == static_cast<int>(r.record.steps.size()));
  double max_e = 0.0;
  for (const StepRecord& st : r.record.steps) max_e = std::max(max_e, std::abs(st.e_lat));
  CHECK(max_e < 0.01);
  // The run ends when the ego's front would pass the end of the 200 m route.
  const double x_end = r.record.steps.back().ego(kX);
  CHECK(x_end == Approx(200.0 - EgoFootprint{}.front()).margin(0.5));
  CHECK(r.solver_failures == 0);
}

TEST_CASE("scripted world: biasing moves away from a kerb-side pedestrian and gains clearance") {
  double clearance[2];
  double min_e[2];
  for (const bool biasing : {false, true}) {
    ScriptedWorld world(StraightStreet(true, 200.0), StartAt(10.0, 1.6), 8.0, {KerbPedestrian(80.0)});
    const ClosedLoopResult r = RunClosedLoop(StreetScenario(biasing), world);
    const RunMetrics m = ComputeMetrics(r.record);
    REQUIRE(m.passes.size() == 1);
    CHECK(m.collisions == 0);
    clearance[biasing] = m.passes[0].clearance;
    min_e[biasing] = 0.0;
    for (const StepRecord& st : r.record.steps) min_e[biasing] = std::min(min_e[biasing], st.e_lat);
  }
  CHECK(clearance[1] > clearance[0] + 0.2);
  CHECK(min_e[1] < -0.2);  // toward the road centre (negative e in LHT)
  CHECK(min_e[0] > -0.05);
}

TEST_CASE("scripted world: an ego that leaves the network ends the run with an error") {
  ScriptedWorld world(StraightStreet(true, 200.0), StartAt(10.0, 1.6), 8.0, {});
  world.off_network_y = 0.5;  // the lane centre (y = 1.6) is already "off the network"
  CHECK_THROWS_WITH(RunClosedLoop(StreetScenario(false), world), Catch::Contains("the ego left the network"));
}

TEST_CASE("scripted world: the ego may be off the network for up to kOffNetworkGrace, not longer") {
  for (const double off : {kOffNetworkGrace - 0.05, kOffNetworkGrace + 0.05}) {
    ScriptedWorld world(StraightStreet(true, 200.0), StartAt(10.0, 1.6), 8.0, {});
    world.off_network_from = 2.0;
    world.off_network_until = 2.0 + off;
    if (off < kOffNetworkGrace) {
      CHECK(RunClosedLoop(StreetScenario(false), world).end_reason == "route_end");
    } else {
      CHECK_THROWS_WITH(RunClosedLoop(StreetScenario(false), world),
                        Catch::Contains("the ego left the network at t = 2.00 s"));
    }
  }
}

TEST_CASE("scripted world: a collision reported by the world is recorded") {
  // A pedestrian standing in the lane centre far ahead and a car appearing on top of the ego.
  const ScriptedAgent ghost{"ghost", ObjectClass::kCar,
                            [](double t) { return OrientedBox{10.0 + 8.0 * t + 1.4, 1.6, 0.0, 4.0, 1.8}; },
                            Point(8.0, 0.0), false};
  ScriptedWorld world(StraightStreet(true, 200.0), StartAt(10.0, 1.6), 8.0, {ghost});
  Scenario s = StreetScenario(false);
  s.duration = 1.0;
  const RunMetrics m = ComputeMetrics(RunClosedLoop(s, world).record);
  CHECK(m.collisions == 1);
  CHECK(m.collision_agents == std::vector<std::string>{"ghost"});
}

TEST_CASE("scripted world: every step records the world's agents (AllAgents) and shows the plan to the world") {
  ScriptedWorld world(StraightStreet(true, 200.0), StartAt(10.0, 1.6), 8.0, {KerbPedestrian(80.0)});
  Scenario s = StreetScenario(true);
  s.duration = 2.0;
  const ClosedLoopResult r = RunClosedLoop(s, world);
  REQUIRE(r.record.steps.size() == 40);
  for (const StepRecord& st : r.record.steps) {
    REQUIRE(st.traffic.size() == 2);  // the pedestrian and the far car, sorted as the world gave them
    CHECK(st.traffic[0].id == "ped");
    CHECK(st.traffic[1].id == "zz_far");
    CHECK(st.traffic[1].velocity.norm() == Approx(5.0));
    CHECK(st.agents.size() == 1);  // what the controller perceived: not the far car
  }
  CHECK(world.plans == 40);
  CHECK(world.plan_stages == 61);        // N + 1 stages
  CHECK(world.predicted_states == 61);   // the MPC's predicted states
}

TEST_CASE("scripted world: the loop drives the scenario's plant and records truth and measurement apart") {
  // 0.15 s of steering delay from a 5 cm offset: the zig-zag without compensation, its decay with.
  double e_changes[2], max_e[2];
  for (const bool compensate : {false, true}) {
    ScriptedWorld world(StraightStreet(true, 400.0), StartAt(10.0, 1.65), 8.0, {});
    Scenario s = StreetScenario(false);
    s.duration = 20.0;
    s.plant.actuator.steer_delay = 0.15;
    s.controller.delay_compensation = compensate ? 0.15 : 0.0;
    const RunMetrics m = ComputeMetrics(RunClosedLoop(s, world).record);
    e_changes[compensate] = m.oscillation.e_sign_changes_per_10s;
    max_e[compensate] = m.oscillation.max_abs_e;
  }
  CAPTURE(e_changes[0], e_changes[1], max_e[0], max_e[1]);
  CHECK(e_changes[0] >= 6.0);
  CHECK(e_changes[1] <= 2.0);
  CHECK(max_e[1] < 0.01);

  // Perfect sensing: what the controller got is the truth of the step before; with noise it is not.
  ScriptedWorld perfect_world(StraightStreet(true, 200.0), StartAt(10.0, 1.6), 8.0, {});
  Scenario s = StreetScenario(false);
  s.duration = 2.0;
  const RunRecord perfect = RunClosedLoop(s, perfect_world).record;
  for (size_t k = 1; k < perfect.steps.size(); ++k) {
    REQUIRE(perfect.steps[k].measured == perfect.steps[k - 1].ego);
    REQUIRE(perfect.steps[k].measured_speed == perfect.steps[k - 1].speed);
  }
  s.sensing.position_noise = 0.02;
  ScriptedWorld noisy_world(StraightStreet(true, 200.0), StartAt(10.0, 1.6), 8.0, {});
  const RunRecord noisy = RunClosedLoop(s, noisy_world).record;
  int differ = 0;
  for (size_t k = 1; k < noisy.steps.size(); ++k) differ += !(noisy.steps[k].measured == noisy.steps[k - 1].ego);
  CHECK(differ == static_cast<int>(noisy.steps.size()) - 1);
}
