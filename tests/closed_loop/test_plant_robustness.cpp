// The controller on a car that is not its own model (label closed_loop, real SUMO, the street
// network), issue 10:
//   - steering dead time 0.15 s on the straight at 8 m/s from a 5 cm offset: without
//     compensation a sustained zig-zag (≥ 6 sign changes of e per 10 s after the first 5 s);
//     with controller.delay_compensation 0.15 it decays (≤ 2 sign changes, max |e| < 1 cm);
//   - two_pedestrians (paper Fig. 5) on the dynamic single-track car at 8 and 13.9 m/s, the
//     controller matched to it (understeer feedforward, measured lag): no collision, tube
//     violation ≤ 0.05 m, biasing still gains ≥ 0.4 m of minimum clearance; parked_cars and
//     crossing_pedestrian the same way at 13.9 m/s: inside the tube, biasing gains ≥ 0.3 m;
//   - crossing_pedestrian with longitudinal dynamics: the recorded longitudinal jerk stays
//     within the configured limit, the ego still yields and drives on, no collision (the
//     ideal car's speed steps: ~130 m/s³);
//   - sensing noise: the same scenario and seed see the same noise (identical outputs).

#include <algorithm>
#include <string>
#include <utility>

#include <catch2/catch.hpp>

#include "closed_loop_fixtures.h"
#include "curvature_step.h"
#include "metrics.h"
#include "run_outputs.h"
#include "run_summary.h"
#include "scenario_yaml.h"
#include "sumo_run.h"
#include "text_format.h"

using namespace clearance;
using namespace clearance::sim;

using testing::LoadNamed;
using testing::Run;
using testing::RunConfigured;

TEST_CASE("closed loop: 0.15 s steering delay zig-zags without compensation and decays with it", "[closed_loop]") {
  Scenario s = LoadNamed("steering_delay");
  REQUIRE(s.plant.actuator.steer_delay == 0.15);
  const Run plain = RunConfigured(s);
  s.controller.delay_compensation = 0.15;
  const Run compensated = RunConfigured(s);
  for (const Run* r : {&plain, &compensated}) {
    CHECK(r->metrics.steps == 400);
    CHECK(r->result.solver_failures == 0);
  }
  const Oscillation& a = plain.metrics.oscillation;
  const Oscillation& b = compensated.metrics.oscillation;
  CAPTURE(a.e_sign_changes_per_10s, a.u_sign_changes_per_10s, a.max_abs_e);
  CAPTURE(b.e_sign_changes_per_10s, b.u_sign_changes_per_10s, b.max_abs_e);
  CHECK(a.e_sign_changes_per_10s >= 6.0);
  CHECK(a.max_abs_e > 0.005);  // the zig-zag is not a rounding effect: several mm
  CHECK(b.e_sign_changes_per_10s <= 2.0);
  CHECK(b.max_abs_e < 0.01);
}

namespace {

// The dynamic bicycle at `speed`, with the controller matched to it as docs/scenario_format.md
// ("Matching the controller to the car") describes: the steering adds the car's understeer
// feedforward, and the MPC's curvature lag is the car's measured 63 % rise time (0.35 s at
// 8 m/s, 0.38 s at 13.9 m/s, against the actuator's own 0.25 s). Comfort rows on (the default).
void DriveMatchedDynamicBicycle(Scenario* s, double speed) {
  s->ego.start_speed = speed;
  s->planner.target_speed = speed;
  s->plant.model = PlantModel::kDynamicBicycle;
  const ControllerMatch m = MatchController(s->plant, s->controller.vehicle.tau, speed);
  s->plant.actuator.tau = m.actuator_tau;
  s->plant.actuator.understeer_gradient = m.understeer_gradient;
  s->controller.vehicle.tau = m.controller_tau;
  REQUIRE(s->controller.comfort.enabled);
}

// `s` nominal and with biasing; both without collision and inside the tube (≤ 0.05 m).
std::pair<Run, Run> RunBothInTube(Scenario s) {
  s.controller.biasing.enabled = false;
  std::pair<Run, Run> runs{RunConfigured(s), {}};
  s.controller.biasing.enabled = true;
  runs.second = RunConfigured(s);
  for (const Run* r : {&runs.first, &runs.second}) {
    CHECK(r->metrics.collisions == 0);
    CHECK(r->metrics.max_tube_violation <= 0.05);
  }
  return runs;
}

}  // namespace

TEST_CASE("closed loop: two_pedestrians on the dynamic bicycle at 8 and 13.9 m/s", "[closed_loop]") {
  const double speed = GENERATE(8.0, 13.9);
  CAPTURE(speed);
  Scenario s = LoadNamed("two_pedestrians");
  // Unmatched (τ 0.25 s, no feedforward) the loop oscillates at 13.9 m/s and leaves the tube by
  // 0.9 m (README).
  DriveMatchedDynamicBicycle(&s, speed);
  const auto [off, on] = RunBothInTube(s);
  for (const Run* r : {&off, &on}) {
    CHECK(r->metrics.passes.size() >= 2);
    CHECK(r->result.solver_failures <= r->metrics.steps / 20);
  }
  CAPTURE(off.metrics.min_clearance, on.metrics.min_clearance);
  CHECK(on.metrics.min_clearance >= off.metrics.min_clearance + 0.4);
  // The car did run at the speed asked for (the street's limit is 13.89 m/s).
  double max_speed = 0.0;
  for (const StepRecord& st : on.result.record.steps) max_speed = std::max(max_speed, st.speed);
  CHECK(max_speed >= std::min(speed, 13.89) - 0.01);
}

TEST_CASE("closed loop: parked_cars and crossing_pedestrian on the matched dynamic bicycle at 13.9 m/s keep the tube",
          "[closed_loop]") {
  // Unmatched, with biasing, parked_cars leaves the tube by 0.64 m and passes a parked car at
  // 0.054 m, crossing_pedestrian leaves it by 0.39 m (README, the robustness suite).
  const std::string name = GENERATE(std::string("parked_cars"), std::string("crossing_pedestrian"));
  CAPTURE(name);
  Scenario s = LoadNamed(name);
  DriveMatchedDynamicBicycle(&s, 13.9);
  const auto [off, on] = RunBothInTube(s);
  CAPTURE(off.metrics.min_clearance, on.metrics.min_clearance);
  CHECK(on.metrics.min_clearance >= off.metrics.min_clearance + 0.3);
}

TEST_CASE("closed loop: crossing_pedestrian with longitudinal dynamics keeps the jerk limit", "[closed_loop]") {
  Scenario s = LoadNamed("crossing_pedestrian");
  s.plant.longitudinal.enabled = true;
  const double limit = s.plant.longitudinal.max_jerk;
  for (const bool biasing : {false, true}) {
    CAPTURE(biasing);
    s.controller.biasing.enabled = biasing;
    const Run r = RunConfigured(s);
    CHECK(r.metrics.collisions == 0);
    // Nominal: inside the tube. Biasing: the MPC moves the car toward the centre line, to the
    // tube's edge, while it brakes for the pedestrians; stopping 1 m later than the ideal car
    // (jerk-limited braking), it leaves the zebra's narrower tube by 0.083 m when it drives off
    // (README, issue 10 measurements; 0.14 m before the comfort rows). Bounded so that it cannot
    // get much worse unseen.
    CHECK(r.metrics.max_tube_violation <= (biasing ? 0.12 : 0.05));
    CAPTURE(r.metrics.max_abs_longitudinal_jerk, r.metrics.max_abs_longitudinal_accel);
    // The recorded jerk is a weighted mean of the car's: within its limit (to rounding).
    CHECK(r.metrics.max_abs_longitudinal_jerk <= limit * (1 + 1e-9));
    CHECK(r.metrics.max_abs_longitudinal_jerk > 0.5 * limit);  // it did brake hard
    CHECK(r.metrics.max_abs_longitudinal_accel <= s.plant.longitudinal.max_decel * (1 + 1e-9));
    double min_speed = 1e9;
    for (const StepRecord& st : r.result.record.steps) min_speed = std::min(min_speed, st.speed);
    CHECK(min_speed < 0.1);                                 // it yields
    CHECK(r.result.record.steps.back().ego(kX) > 205.0);   // and drives on
  }
}

TEST_CASE("closed loop: sensing noise is the same for the same seed, and recorded apart from the truth",
          "[closed_loop]") {
  Scenario s = LoadNamed("parked_cars");
  s.duration = 10.0;
  s.sensing.position_noise = 0.02;
  s.sensing.heading_noise = 0.0035;
  s.sensing.agent_position_noise = 0.05;
  const Run a = RunConfigured(s), b = RunConfigured(s);
  CHECK(TimeseriesCsv(a.result.record) == TimeseriesCsv(b.result.record));
  CHECK(MeasuredCsv(a.result.record) == MeasuredCsv(b.result.record));
  // The measured pose is the truth plus noise of about the configured size.
  double sum2 = 0.0;
  const std::vector<StepRecord>& st = a.result.record.steps;
  for (size_t k = 1; k < st.size(); ++k) {
    const double d = st[k].measured(kY) - st[k - 1].ego(kY);  // measured at step k = truth after step k − 1
    sum2 += d * d;
  }
  CHECK(std::sqrt(sum2 / (st.size() - 1)) == Approx(0.02).epsilon(0.2));
  s.seed = 2;
  const Run c = RunConfigured(s);
  CHECK(MeasuredCsv(c.result.record) != MeasuredCsv(a.result.record));
}
