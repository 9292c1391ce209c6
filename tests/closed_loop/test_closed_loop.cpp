// Closed-loop regression (label closed_loop): every committed scenario runs end to end with
// biasing off and on, and its behaviour is checked with stated tolerances:
//   - no collision, tube violation ≤ 0.05 m, in both runs;
//   - kerb-side agents (passes on the kerb side of the ego): biasing lowers no agent's closest
//     pass by more than 0.05 m, and raises the mean over them;
//   - two_pedestrians (paper Fig. 5; also its right-hand twin): minimum clearance with biasing
//     ≥ 1.3 × without; the lateral error changes sign (the S), away from each pedestrian as it
//     is passed; peak |yaw rate| and |lateral acceleration| within 20 % of the nominal run's
//     (the route's bend sets the nominal peaks, so the S must be gentler than ordinary driving);
//     and over the pass windows, where the bend does not hide it, the honest cost: nominal
//     < 0.05 m/s² lateral acceleration, biasing > 0.5 m/s², within nuPlan's comfort limits;
//   - same scenario and seed: identical summary.json and time-series CSV content;
//   - real-time iteration (sqp-rti, one SQP step per control step): min clearance and comfort
//     maxima within 2 % of the converged sqp's;
//   - comfort rows (issue 11): two_pedestrians with biasing at 8 and 13.9 m/s keeps the lateral
//     acceleration of the pass window within the configured limit + 0.1 m/s² and at 8 m/s still
//     gains ≥ 0.4 m of minimum clearance; without the rows the same run exceeds the limit;
//   - speed from safety at the pinch point: the ego meets the oncoming car at ≤ 60 % of its
//     free-road speed, waiting in its lane, passes the parked car after it and gains clearance to
//     both; with it off the run is unchanged;
//   - grid_traffic with a steering-rate bound of ±0.05 1/(m·s): completes its route inside the
//     tube (≤ 0.05 m);
//   - followed closely by a car (follow_oncoming): biasing still moves the ego away from an
//     oncoming car; with in-line road users selected at every speed (the paper's rule) the
//     follower's longitudinal term holds s and it does not;
//   - crossing_pedestrian: both variants stop before the zebra and drive on; with biasing the
//     standing ego points along its lane (< 0.1 rad) within 0.4 m of the reference.

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <catch2/catch.hpp>

#include "checks.h"
#include "closed_loop_fixtures.h"
#include "metrics.h"
#include "run_outputs.h"
#include "run_summary.h"
#include "scenario_yaml.h"
#include "sumo_run.h"
#include "text_format.h"
#include "tracking_error.h"

using namespace clearance;
using namespace clearance::sim;

namespace {

using testing::LoadNamed;
using testing::Run;
using testing::RunConfigured;

Run RunScenario(const std::string& name, bool biasing, const std::string& solver = "") {
  Scenario s = LoadNamed(name);
  s.controller.biasing.enabled = biasing;
  if (!solver.empty()) s.controller.solver = solver;
  return RunConfigured(s);
}

// Closest pass per agent among the passes on the kerb side of the ego.
std::map<std::string, double> KerbSidePasses(const Run& r) {
  const Side kerb = r.result.record.road.lefthand ? Side::kLeft : Side::kRight;
  std::map<std::string, double> out;
  for (const Pass& p : r.metrics.passes) {
    if (p.side != kerb) continue;
    auto it = out.find(p.agent);
    if (it == out.end() || p.clearance < it->second) out[p.agent] = p.clearance;
  }
  return out;
}

void CheckSafeRun(const Run& r, const char* label) {
  CAPTURE(label);
  CHECK(r.metrics.collisions == 0);
  CHECK(r.metrics.max_tube_violation <= 0.05);
  CHECK(r.metrics.steps > 100);
  CHECK(r.result.solver_failures <= r.metrics.steps / 20);
}

void CheckKerbSide(const Run& off, const Run& on) {
  const std::map<std::string, double> a = KerbSidePasses(off), b = KerbSidePasses(on);
  double sum_off = 0.0, sum_on = 0.0;
  int n = 0;
  for (const auto& [agent, clearance_off] : a) {
    const auto it = b.find(agent);
    if (it == b.end()) continue;
    CAPTURE(agent, clearance_off, it->second);
    CHECK(it->second >= clearance_off - 0.05);
    sum_off += clearance_off;
    sum_on += it->second;
    ++n;
  }
  REQUIRE(n > 0);  // every scenario has agents at the kerb
  CAPTURE(sum_off / n, sum_on / n);
  CHECK(sum_on > sum_off);
}

void CheckScenario(const std::string& name) {
  const Run off = RunScenario(name, false);
  const Run on = RunScenario(name, true);
  CheckSafeRun(off, "biasing off");
  CheckSafeRun(on, "biasing on");
  CheckKerbSide(off, on);
}

const Pass& PassOf(const RunMetrics& m, const std::string& agent) {
  for (const Pass& p : m.passes) {
    if (p.agent == agent) return p;
  }
  FAIL("no pass of " << agent);
  throw;
}

// The paper's two-pedestrian experiment, for either traffic side (`kerb_sign` = +1 in LHT).
void CheckTwoPedestrians(const std::string& name, double kerb_sign) {
  const Run off = RunScenario(name, false);
  const Run on = RunScenario(name, true);
  CheckSafeRun(off, "biasing off");
  CheckSafeRun(on, "biasing on");
  CheckKerbSide(off, on);

  CAPTURE(off.metrics.min_clearance, on.metrics.min_clearance);
  CHECK(off.metrics.min_clearance > 0.5);
  CHECK(on.metrics.min_clearance >= 1.3 * off.metrics.min_clearance);

  // The S: away from the kerb-side pedestrian, then away from the centre-line one.
  const std::vector<StepRecord>& steps = on.result.record.steps;
  const double e_kerb = steps[PassOf(on.metrics, "ped_kerb").step].e_lat * kerb_sign;
  const double e_centre = steps[PassOf(on.metrics, "ped_centre").step].e_lat * kerb_sign;
  CAPTURE(e_kerb, e_centre);
  CHECK(e_kerb < -0.2);
  CHECK(e_centre > 0.2);
  // Without biasing the car stays on the reference.
  double max_e_off = 0.0;
  for (const StepRecord& s : off.result.record.steps) max_e_off = std::max(max_e_off, std::abs(s.e_lat));
  CHECK(max_e_off < 0.05);

  CAPTURE(off.metrics.max_abs_yaw_rate, on.metrics.max_abs_yaw_rate);
  CAPTURE(off.metrics.max_abs_lateral_accel, on.metrics.max_abs_lateral_accel);
  CHECK(off.metrics.max_abs_yaw_rate > 0.05);  // the bend is part of the run
  CHECK(on.metrics.max_abs_yaw_rate <= 1.2 * off.metrics.max_abs_yaw_rate);
  CHECK(on.metrics.max_abs_lateral_accel <= 1.2 * off.metrics.max_abs_lateral_accel);

  // Over the pass windows (overlap ± 1 s) the bend is out of view: the S's own cost.
  const ComfortMaxima& p_off = off.metrics.comfort_passes;
  const ComfortMaxima& p_on = on.metrics.comfort_passes;
  CAPTURE(p_off.max_abs_lateral_accel, p_on.max_abs_lateral_accel, p_on.max_abs_lateral_jerk);
  CHECK(p_off.max_abs_lateral_accel < 0.05);
  CHECK(p_on.max_abs_lateral_accel > 0.5);
  CHECK(p_on.max_abs_lateral_accel <= CheckLimits{}.lateral_accel);
  CHECK(p_on.max_abs_lateral_jerk <= CheckLimits{}.lateral_jerk);
  CHECK(p_on.max_abs_yaw_rate <= CheckLimits{}.yaw_rate);
}

}  // namespace

TEST_CASE("closed loop: two_pedestrians (paper Fig. 5)", "[closed_loop]") {
  CheckTwoPedestrians("two_pedestrians", 1.0);
}

TEST_CASE("closed loop: two_pedestrians_righthand", "[closed_loop]") {
  CheckTwoPedestrians("two_pedestrians_righthand", -1.0);
}

TEST_CASE("closed loop: parked_cars", "[closed_loop]") { CheckScenario("parked_cars"); }

TEST_CASE("closed loop: cyclist", "[closed_loop]") { CheckScenario("cyclist"); }

TEST_CASE("closed loop: crossing_pedestrian", "[closed_loop]") {
  const Run off = RunScenario("crossing_pedestrian", false);
  const Run on = RunScenario("crossing_pedestrian", true);
  CheckSafeRun(off, "biasing off");
  CheckSafeRun(on, "biasing on");
  CheckKerbSide(off, on);
  // The ego yields: it comes to a stop before the zebra while the pedestrians cross.
  for (const Run* r : {&off, &on}) {
    double min_speed = 1e9;
    for (const StepRecord& s : r->result.record.steps) min_speed = std::min(min_speed, s.speed);
    CHECK(min_speed < 0.1);
    CHECK(r->result.record.steps.back().ego(kX) > 205.0);  // and drives on afterwards
  }
  // Standing at the zebra, the ego points along its lane: biasing does not steer it away from
  // the pedestrians about to cross in front while it brakes (0.19 rad off and 0.52 m aside when
  // objects ahead of the standing ego were selected; 0.05 rad and 0.30 m now, 0 nominal).
  double worst_heading = 0.0, worst_offset = 0.0;
  for (const StepRecord& st : on.result.record.steps) {
    if (st.speed >= 0.1) continue;
    worst_heading = std::max(worst_heading, std::abs(WrapAngle(st.ego(kTheta) - st.reference.theta)));
    worst_offset = std::max(worst_offset, std::abs(st.e_lat));
  }
  CAPTURE(worst_heading, worst_offset);
  CHECK(worst_heading < 0.1);
  CHECK(worst_offset < 0.4);
}

TEST_CASE("closed loop: grid_traffic", "[closed_loop]") { CheckScenario("grid_traffic"); }

TEST_CASE("closed loop: same scenario and seed give identical outputs", "[closed_loop]") {
  const Run a = RunScenario("cyclist", true);
  const Run b = RunScenario("cyclist", true);
  auto summary = [](const Run& r) {
    return DumpJson(RunSummaryToJson({r.result.record.scenario, r.result.record.biasing, r.result.record.seed, {},
                                      r.result.solver, r.metrics, EvaluateChecks(r.metrics)}));
  };
  CHECK(summary(a) == summary(b));
  CHECK(TimeseriesCsv(a.result.record) == TimeseriesCsv(b.result.record));
}

TEST_CASE("closed loop: real-time iteration stays within 2 percent of converged SQP", "[closed_loop]") {
  const std::string name = GENERATE(as<std::string>{}, "two_pedestrians", "parked_cars");
  CAPTURE(name);
  const Run converged = RunScenario(name, true, "sqp");
  const Run rti = RunScenario(name, true, "sqp-rti");
  REQUIRE(converged.result.solver == "sqp");
  REQUIRE(rti.result.solver == "sqp-rti");
  CheckSafeRun(rti, "sqp-rti");
  auto within = [](double a, double b) { return std::abs(a - b) <= 0.02 * std::abs(b); };
  CAPTURE(rti.metrics.min_clearance, converged.metrics.min_clearance);
  CHECK(within(rti.metrics.min_clearance, converged.metrics.min_clearance));
  CAPTURE(rti.metrics.max_abs_yaw_rate, converged.metrics.max_abs_yaw_rate);
  CHECK(within(rti.metrics.max_abs_yaw_rate, converged.metrics.max_abs_yaw_rate));
  CAPTURE(rti.metrics.max_abs_lateral_accel, converged.metrics.max_abs_lateral_accel);
  CHECK(within(rti.metrics.max_abs_lateral_accel, converged.metrics.max_abs_lateral_accel));
}

namespace {

// Largest |v² κ| from 4 s before the first pass's overlap to 1 s after the last one's: the
// maneuver around the agents, not the route's bend later on.
double PassWindowLateralAccel(const Run& r) {
  REQUIRE_FALSE(r.metrics.passes.empty());
  const double Ts = r.result.record.Ts;
  int first = r.metrics.passes.front().first_step, last = 0;
  for (const Pass& p : r.metrics.passes) {
    first = std::min(first, p.first_step);
    last = std::max(last, p.last_step);
  }
  const auto& steps = r.result.record.steps;
  const int lo = std::max(0, first - static_cast<int>(4.0 / Ts));
  const int hi = std::min(static_cast<int>(steps.size()) - 1, last + static_cast<int>(1.0 / Ts));
  double a = 0.0;
  for (int k = lo; k <= hi; ++k) a = std::max(a, std::abs(steps[k].speed * steps[k].speed * steps[k].ego(kKappa)));
  return a;
}

Scenario TwoPedestriansAt(double speed, double a_max, bool comfort = true) {
  Scenario s = LoadNamed("two_pedestrians");
  s.ego.start_speed = speed;
  s.planner.target_speed = speed;
  s.controller.comfort.max_lateral_accel = a_max;
  s.controller.comfort.enabled = comfort;
  return s;
}

}  // namespace

TEST_CASE("closed loop: comfort rows bound the lateral acceleration of the biasing maneuver", "[closed_loop]") {
  // The default limit (2.5 m/s²) and a tighter one that the unconstrained maneuver exceeds at
  // 13.9 m/s (so the check can fail).
  for (const double speed : {8.0, 13.9}) {
    for (const double limit : {2.5, 1.2}) {
      CAPTURE(speed, limit);
      Scenario s = TwoPedestriansAt(speed, limit);
      const Run on = RunConfigured(s);
      CheckSafeRun(on, "biasing, comfort rows");
      const double a = PassWindowLateralAccel(on);
      CAPTURE(a, on.metrics.min_clearance, on.metrics.comfort_passes.max_abs_lateral_accel);
      CHECK(a <= limit + 0.1);
      // The suite's own pass-window metric (overlap ± 1 s, issue 9) and the whole run agree.
      CHECK(on.metrics.comfort_passes.max_abs_lateral_accel <= limit + 0.1);
      CHECK(on.metrics.max_abs_lateral_accel <= limit + 0.1);
      if (speed == 8.0) {
        s.controller.biasing.enabled = false;
        const Run off = RunConfigured(s);
        CAPTURE(off.metrics.min_clearance);
        CHECK(on.metrics.min_clearance >= off.metrics.min_clearance + 0.4);
      }
    }
  }
  // Without the rows the same 13.9 m/s pass exceeds the tighter limit.
  const Run free = RunConfigured(TwoPedestriansAt(13.9, 1.2, false));
  CAPTURE(PassWindowLateralAccel(free));
  CHECK(PassWindowLateralAccel(free) > 1.2 + 0.3);
}

TEST_CASE("closed loop: pinch point - with speed from safety the ego lets the oncoming car through first", "[closed_loop]") {
  Scenario s = LoadNamed("pinch_point");
  REQUIRE(s.controller.biasing.enabled);
  REQUIRE_FALSE(s.planner.speed_from_safety.enabled);
  const Run plain = RunConfigured(s);
  // Off, its parameters change nothing: the run is the same step for step.
  Scenario off = s;
  for (const ObjectClass c : kObjectClasses) off.planner.speed_from_safety.For(c).min_speed = 0.5;
  const Run off_run = RunConfigured(off);
  CHECK(TimeseriesCsv(off_run.result.record) == TimeseriesCsv(plain.result.record));
  s.planner.speed_from_safety.enabled = true;
  const Run slow = RunConfigured(s);
  CheckSafeRun(plain, "speed from safety off");
  CheckSafeRun(slow, "speed from safety on");
  const Pass& parked_plain = PassOf(plain.metrics, "parked_pinch");
  const Pass& parked_slow = PassOf(slow.metrics, "parked_pinch");
  const Pass& oncoming_plain = PassOf(plain.metrics, "oncoming_1");
  const Pass& oncoming_slow = PassOf(slow.metrics, "oncoming_1");
  CAPTURE(parked_plain.ego_speed, parked_plain.clearance, oncoming_plain.ego_speed, oncoming_plain.clearance);
  CAPTURE(parked_slow.ego_speed, parked_slow.clearance, oncoming_slow.ego_speed, oncoming_slow.clearance);
  // Without it the ego keeps its free-road speed through the pinch (the observation),
  // meeting the oncoming car beside the parked one.
  CHECK(parked_plain.ego_speed >= 0.99 * s.planner.target_speed);
  CHECK(oncoming_plain.ego_speed >= 0.99 * s.planner.target_speed);
  CHECK(std::abs(oncoming_plain.time - parked_plain.time) < 1.0);
  // With it the ego yields (planner "Yield at a pinch"): it meets the oncoming car at most at
  // 60 % of that speed (it waits in its lane before the shift), and passes the parked car only
  // after the oncoming one has gone, so the pinch never forms;
  CHECK(oncoming_slow.ego_speed <= 0.6 * oncoming_plain.ego_speed);
  CHECK(parked_slow.time > oncoming_slow.time + 1.0);
  // it gains clearance to both.
  CHECK(parked_slow.clearance >= parked_plain.clearance + 0.05);
  CHECK(oncoming_slow.clearance >= oncoming_plain.clearance + 0.05);
  // Once past, the ego returns to its target speed.
  CHECK(slow.result.record.steps.back().speed == Approx(s.planner.target_speed));
}

TEST_CASE("closed loop: grid_traffic with a steering-rate bound of 0.05 1/(m s) completes its route in the tube", "[closed_loop]") {
  Scenario s = LoadNamed("grid_traffic");
  s.controller.vehicle.u_min = -0.05;
  s.controller.vehicle.u_max = 0.05;
  s.duration = 90.0;  // the slow turns take longer than the scenario's 40 s
  const Run r = RunConfigured(s);
  CAPTURE(r.metrics.max_tube_violation, r.metrics.min_clearance, r.result.end_reason);
  CHECK(r.result.end_reason == "route_end");
  CHECK(r.metrics.max_tube_violation <= 0.05);
  // The slow left turn crosses the bike lane while cyclist_1 rides straight on: the footprints
  // keep apart (0.31 m), but SUMO reports a junction collision of its own shape of the ego (whose
  // back follows the route's junction lane, not the ego's heading). The check is on the footprints.
  CHECK(r.metrics.min_clearance > 0.1);
  for (const CollisionEvent& e : r.metrics.collision_events) CHECK_FALSE(e.footprints_touch);
  CHECK(r.result.solver_failures == 0);
}

TEST_CASE("closed loop: the city bases' safety functions keep further from a car passing at 1.7 m", "[closed_loop]") {
  // The city suite's drives pass most road users at 1.4-2.1 m, where the default f_s is nearly
  // s_target; the city bases shape it for that range (README, "Safety functions for the city").
  // On the street: the oncoming car passes at 1.735 m without biasing, 1.774 m with the default
  // safety functions.
  const Scenario city = LoadScenarioFile(CLEARANCE_SOURCE_DIR "/scenarios/city_braunschweig.yaml");
  for (const char* other : {"city_braunschweig_lefthand.yaml", "city_acosta.yaml", "city_acosta_lefthand.yaml"}) {
    CAPTURE(other);
    const Scenario o = LoadScenarioFile(std::string(CLEARANCE_SOURCE_DIR "/scenarios/") + other);
    for (ObjectClass c : kObjectClasses) {
      CHECK(o.controller.safety.For(c).a == city.controller.safety.For(c).a);
      CHECK(o.controller.safety.For(c).b == city.controller.safety.For(c).b);
    }
  }
  const Run on = RunScenario("follow_oncoming", true);
  Scenario shaped = LoadNamed("follow_oncoming");
  shaped.controller.safety.lateral = city.controller.safety.lateral;
  const Run with_city = RunConfigured(shaped);
  CheckSafeRun(with_city, "biasing on, the city's safety functions");
  const double c_on = PassOf(on.metrics, "oncoming").clearance;
  const double c_city = PassOf(with_city.metrics, "oncoming").clearance;
  CAPTURE(c_on, c_city);
  CHECK(c_city >= c_on + 0.25);  // measured 2.181 against 1.774 m
}

TEST_CASE("closed loop: followed closely, biasing still keeps clear of an oncoming car", "[closed_loop]") {
  const Run off = RunScenario("follow_oncoming", false);
  const Run on = RunScenario("follow_oncoming", true);
  Scenario paper = LoadNamed("follow_oncoming");
  paper.controller.safety.in_line_min_speed = 1e9;  // faster than any stage
  const Run held = RunConfigured(paper);
  CheckSafeRun(off, "biasing off");
  CheckSafeRun(on, "biasing on");
  CheckSafeRun(held, "biasing on, in-line road users always selected");
  const double c_off = PassOf(off.metrics, "oncoming").clearance;
  const double c_on = PassOf(on.metrics, "oncoming").clearance;
  const double c_held = PassOf(held.metrics, "oncoming").clearance;
  CAPTURE(c_off, c_on, c_held);
  CHECK(c_on >= c_off + 0.03);
  CHECK(c_held <= c_off + 0.01);
}
