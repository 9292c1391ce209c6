// summary.json: one type, written and read back by run_summary.h.

#include <catch2/catch.hpp>

#include <cmath>

#include "errors.h"
#include "run_summary.h"
#include "text_format.h"

using namespace clearance;
using namespace clearance::sim;

namespace {

RunSummary Example() {
  RunSummary s;
  s.scenario = "two_pedestrians";
  s.biasing = true;
  s.seed = 4294967295u;
  s.solver = "sqp";
  RunMetrics& m = s.metrics;
  m.steps = 600;
  m.collisions = 1;
  m.collision_agents = {"car_1"};
  m.collision_events = {{"car_1", ObjectClass::kCar, 3.25, CollisionKind::kRear, false, 1.5, 4.0, true}};
  m.min_clearance = 0.25;
  Pass p;
  p.agent = "ped_0";
  p.object_class = ObjectClass::kPedestrian;
  p.side = Side::kLeft;
  p.clearance = 1.5;
  p.time = 4.25;
  m.passes = {p};
  m.duration = 30.0;
  m.distance = 231.5;
  m.final_speed = 8.0;
  m.max_tube_violation = 0.002;
  m.max_abs_yaw_rate = 0.17;
  m.max_abs_lateral_accel = 1.39;
  m.max_abs_lateral_jerk = 3.4;
  m.rms_lateral_error = 0.12;
  m.solver_failures = 2;
  m.mean_iterations = 1.5;
  m.passes[0].ego_speed = 7.5;
  m.passes[0].max_abs_lateral_accel = 0.93;
  m.passes[0].max_abs_yaw_accel = 0.42;
  m.comfort_run.max_abs_lateral_accel = 1.39;
  m.comfort_run.min_longitudinal_accel = -6.0;
  m.comfort_passes.max_abs_lateral_accel = 0.93;
  m.road.centre_line_time = 9.7;
  m.road.centre_line_max_distance = 0.3;
  m.road.min_road_edge_distance = 0.19;
  m.time_to_collision.min = INFINITY;
  m.time_to_collision.agents = {{"car_1", 2.5, 3.0}};
  m.progress.route_length = 387.6;
  m.progress.ratio = 0.99;
  m.progress.route_completed = true;
  s.checks = EvaluateChecks(m);
  return s;
}

std::string ErrorOf(const nlohmann::json& j) {
  try {
    RunSummaryFromJson(j, "dir/summary.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("run summary: written and read back to the same values and the same bytes") {
  const RunSummary s = Example();
  const std::string text = DumpJson(RunSummaryToJson(s));
  const RunSummary back = RunSummaryFromJson(nlohmann::json::parse(text), "summary.json");
  CHECK(DumpJson(RunSummaryToJson(back)) == text);
  CHECK(back.scenario == "two_pedestrians");
  CHECK(back.seed == 4294967295u);
  CHECK(back.solver == "sqp");
  CHECK(back.metrics.collision_agents == std::vector<std::string>{"car_1"});
  REQUIRE(back.metrics.collision_events.size() == 1);
  CHECK(back.metrics.collision_events[0].kind == CollisionKind::kRear);
  CHECK_FALSE(back.metrics.collision_events[0].at_fault);
  CHECK(back.metrics.collision_events[0].agent_speed == 4.0);
  CHECK(back.metrics.collision_events[0].footprints_touch);
  CHECK(back.metrics.at_fault_collisions == 0);
  REQUIRE(back.metrics.passes.size() == 1);
  CHECK(back.metrics.passes[0].object_class == ObjectClass::kPedestrian);
  CHECK(back.metrics.passes[0].clearance == 1.5);
  CHECK(back.metrics.solver_failures == 2);
  CHECK(back.metrics.passes[0].ego_speed == 7.5);
  CHECK(back.metrics.passes[0].max_abs_yaw_accel == 0.42);
  CHECK(back.metrics.comfort_run.min_longitudinal_accel == -6.0);
  CHECK(back.metrics.comfort_passes.max_abs_lateral_accel == 0.93);
  CHECK(back.metrics.road.centre_line_max_distance == 0.3);
  CHECK(std::isinf(back.metrics.time_to_collision.min));
  REQUIRE(back.metrics.time_to_collision.agents.size() == 1);
  CHECK(back.metrics.time_to_collision.agents[0].min == 2.5);
  CHECK(back.metrics.progress.route_completed);
  REQUIRE(back.checks.size() == s.checks.size());
  CHECK(back.checks[0].name == "collisions");
  CHECK_FALSE(back.checks[0].ok);
  const nlohmann::json j = nlohmann::json::parse(text);
  CHECK(j["comfort"]["passes"]["max_abs_lateral_accel"] == 0.93);
  CHECK(j["checks"]["centre_line"]["ok"] == false);
  CHECK(j["checks"]["time_to_collision"]["value"].is_null());
}

TEST_CASE("run summary: no passes is a null minimum, read back as infinity") {
  RunSummary s = Example();
  s.metrics.passes.clear();
  s.metrics.min_clearance = INFINITY;
  const nlohmann::ordered_json j = RunSummaryToJson(s);
  CHECK(j["min_clearance"].is_null());
  CHECK(std::isinf(RunSummaryFromJson(nlohmann::json::parse(j.dump()), "s").metrics.min_clearance));
}

TEST_CASE("run summary: a malformed file is an input error naming the file and the field") {
  nlohmann::json j = nlohmann::json::parse(RunSummaryToJson(Example()).dump());
  CHECK_THAT(ErrorOf(j), Catch::Equals("(no error)"));
  j["extra_key_from_a_newer_version"] = 1;  // ignored
  CHECK_THAT(ErrorOf(j), Catch::Equals("(no error)"));
  nlohmann::json bad = j;
  bad.erase("steps");
  CHECK_THAT(ErrorOf(bad), Catch::Contains("dir/summary.json: steps: missing"));
  bad = j;
  bad["passes"][0]["class"] = "tractor";
  CHECK_THAT(ErrorOf(bad), Catch::Contains("passes[0]") && Catch::Contains("tractor"));
  bad = j;
  bad["solver"]["failures"] = "many";
  CHECK_THAT(ErrorOf(bad), Catch::Contains("solver.failures: must be an integer"));
  bad = j;
  bad["seed"] = -1;
  CHECK_THAT(ErrorOf(bad), Catch::Contains("seed: must be in [0, 4294967295]"));
  CHECK_THAT(ErrorOf(nlohmann::json::array()), Catch::Contains("must be an object"));
}

TEST_CASE("run summary: classified collisions, absent in older files, an unknown kind named") {
  nlohmann::json j = nlohmann::json::parse(DumpJson(RunSummaryToJson(Example())));
  CHECK(j["collision_events"][0]["kind"] == "rear");
  CHECK(j["at_fault_collisions"] == 0);
  nlohmann::json old = j;
  old.erase("collision_events");
  old.erase("at_fault_collisions");
  const RunSummary o = RunSummaryFromJson(old, "old/summary.json");
  CHECK(o.metrics.collisions == 1);
  CHECK(o.metrics.collision_events.empty());
  j["collision_events"][0]["kind"] = "sideways";
  const std::string error = ErrorOf(j);
  CHECK_THAT(error, Catch::Contains("dir/summary.json") && Catch::Contains("collision_events[0]") &&
                        Catch::Contains("sideways"));
}

TEST_CASE("run summary: distance, duration and final speed, absent in older files") {
  const RunSummary s = Example();
  const RunSummary back = RunSummaryFromJson(nlohmann::json::parse(DumpJson(RunSummaryToJson(s))), "summary.json");
  CHECK(back.metrics.duration == 30.0);
  CHECK(back.metrics.distance == 231.5);
  CHECK(back.metrics.final_speed == 8.0);
  nlohmann::json old = nlohmann::json::parse(DumpJson(RunSummaryToJson(s)));
  old.erase("distance");
  old.erase("duration");
  old.erase("final_speed");
  const RunSummary o = RunSummaryFromJson(old, "old/summary.json");
  CHECK(std::isnan(o.metrics.distance));
  CHECK(std::isnan(o.metrics.final_speed));
  CHECK(o.metrics.duration == Approx(600 * 0.05));  // steps · Ts
}

TEST_CASE("run summary: a generated route is written, read back, and absent otherwise") {
  RunSummary s = Example();
  CHECK_FALSE(RunSummaryToJson(s).contains("generated_route"));  // a scenario with its own route
  s.generated_route = {"-1234#2", "5678#0", "5678#1"};
  const nlohmann::ordered_json j = RunSummaryToJson(s);
  REQUIRE(j.contains("generated_route"));
  CHECK(j["generated_route"].size() == 3);
  const RunSummary back = RunSummaryFromJson(nlohmann::json::parse(j.dump()), "summary.json");
  CHECK(back.generated_route == s.generated_route);
  nlohmann::json bad = nlohmann::json::parse(j.dump());
  bad["generated_route"][1] = 7;
  CHECK_THAT(ErrorOf(bad), Catch::Contains("dir/summary.json") && Catch::Contains("generated_route[1]: must be a string"));
}
