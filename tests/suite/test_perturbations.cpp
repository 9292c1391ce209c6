// Suite perturbations (docs/suites.md, "Perturbations"): read strictly, applied to every
// scenario, recorded in the manifests, and summarized in the robustness table.

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "robustness_table.h"
#include "shards.h"
#include "suite_file.h"
#include "suite_report.h"
#include "text_format.h"
#include "variations.h"

using namespace clearance;
using namespace clearance::sim;

namespace {

const std::string kSource = std::string(CLEARANCE_SOURCE_DIR) + "/scenarios/test_suite.yaml";

const char* kSuite = R"(
version: 1
name: robust
scenarios: [two_pedestrians.yaml, parked_cars.yaml]
perturbations:
  - {name: ideal}
  - {name: delay_0.15, plant: {actuator: {steer_delay: 0.15}}, controller: {delay_compensation: 0.15}}
  - name: dyn_13.9
    ego: {start_speed: 13.9, target_speed: 13.9}
    plant: {model: dynamic_bicycle, longitudinal: {enabled: true}}
    sensing: {position_noise: 0.02}
)";

RunResult Run(const std::string& perturbation, Variant v, double clearance, double e_changes) {
  RunResult r;
  r.entry.name = "x_" + perturbation;
  r.entry.variant = v;
  r.entry.ok = true;
  r.entry.perturbation = perturbation;
  Pass p;
  p.clearance = clearance;
  r.summary.metrics.passes.push_back(p);
  r.summary.metrics.oscillation.e_sign_changes_per_10s = e_changes;
  r.summary.metrics.max_abs_longitudinal_jerk = 3.0;
  return r;
}

}  // namespace

TEST_CASE("perturbations: every scenario runs under each, with only the given keys changed") {
  const SuiteConfig suite = ParseSuite(kSuite, kSource);
  REQUIRE(suite.perturbations.size() == 3);
  const std::vector<SuiteUnit> units = ExpandSuite(suite);
  REQUIRE(units.size() == 6);
  CHECK(units[0].name == "two_pedestrians_ideal");
  CHECK(units[1].name == "parked_cars_ideal");
  CHECK(units[3].name == "parked_cars_delay_0.15");
  CHECK(units[4].perturbation == "dyn_13.9");
  CHECK(units[0].scenario.plant.IsDefault());
  const Scenario& delayed = units[2].scenario;
  CHECK(delayed.plant.actuator.steer_delay == 0.15);
  CHECK(delayed.controller.delay_compensation == 0.15);
  CHECK(delayed.controller.biasing.alpha == 5.0);  // the base's settings stay
  CHECK(delayed.agents.size() == 2);
  const Scenario& dyn = units[5].scenario;
  CHECK(dyn.name == "parked_cars_dyn_13.9");
  CHECK(dyn.plant.model == PlantModel::kDynamicBicycle);
  CHECK(dyn.plant.longitudinal.enabled);
  CHECK(dyn.planner.target_speed == 13.9);
  CHECK(dyn.ego.start_speed == 13.9);
  CHECK(dyn.ego.route == units[1].scenario.ego.route);
  CHECK(dyn.sensing.position_noise == 0.02);

  auto fails = [](const std::string& yaml, const std::string& what) {
    CAPTURE(yaml);
    CHECK_THROWS_WITH(ParseSuite(yaml, kSource), Catch::Contains(what));
  };
  const std::string head = "version: 1\nscenarios: [two_pedestrians.yaml]\nperturbations:\n";
  fails(head + "  - {plant: {}}\n", "perturbations[0].name: required key is missing");
  fails(head + "  - {name: a, plant: {actuator: {steer_delay: -1}}}\n",
        "test_suite.yaml: perturbations[0].plant.actuator.steer_delay: must be in [0, 1], got -1");
  fails(head + "  - {name: a, plant: {actuatr: {}}}\n", "perturbations[0].plant.actuatr: unknown key");
  fails(head + "  - {name: a, agents: []}\n", "perturbations[0].agents: unknown key");
  fails(head + "  - {name: 'a b'}\n", "perturbations[0].name: may hold only letters");
  fails(head + "  - {name: a}\n  - {name: a}\n", "perturbations[1].name: duplicate perturbation 'a'");
  fails("version: 1\nscenarios: [two_pedestrians.yaml]\nperturbations: []\n", "perturbations: expected a non-empty list");
}

TEST_CASE("perturbations: manifests carry them and the report has the robustness table") {
  ShardManifest m;
  m.units = 1;
  m.runs.push_back({0, "x", Variant::kNominal, "runs/x/nominal", true, "", "", "delay"});
  m.runs.push_back({0, "y", Variant::kNominal, "runs/y/nominal", true, "", "", ""});
  const nlohmann::ordered_json j = ManifestJson(m);
  CHECK(j["runs"][0]["perturbation"] == "delay");
  CHECK_FALSE(j["runs"][1].contains("perturbation"));  // manifests of plain suites are unchanged
  const ShardManifest back = ManifestFromJson(nlohmann::json::parse(DumpJson(j)), "m.json");
  CHECK(back.runs[0].perturbation == "delay");
  CHECK(back.runs[1].perturbation.empty());

  std::vector<RunResult> runs = {Run("ideal", Variant::kNominal, 1.0, 0.0), Run("ideal", Variant::kBiasing, 1.6, 1.0),
                                 Run("delay", Variant::kNominal, 0.9, 12.0), Run("delay", Variant::kNominal, 0.8, 6.0),
                                 Run("delay", Variant::kBiasing, 1.5, 8.0)};
  runs[3].entry.unit = 1;
  const SuiteReport report = BuildSuiteReport("robust", runs);
  REQUIRE(report.robustness.size() == 4);
  const RobustnessRow& d = report.robustness[2];
  CHECK(d.perturbation == "delay");
  CHECK(d.variant == Variant::kNominal);
  CHECK(d.runs == 2);
  CHECK(d.clearance.min == 0.8);
  CHECK(d.max_e_sign_changes == 12.0);
  CHECK(d.mean_e_sign_changes == 9.0);
  CHECK(d.max_abs_longitudinal_jerk == 3.0);
  const nlohmann::ordered_json summary = SuiteSummaryJson(report);
  REQUIRE(summary.contains("robustness"));
  CHECK(summary["robustness"][3]["variant"] == "biasing");
  CHECK_THAT(RobustnessMarkdown(report.robustness), Catch::Contains("| delay | nominal | 2 (0) | 0 | 0.800 |"));

  // A suite without perturbations has no table and no key.
  for (RunResult& r : runs) r.entry.perturbation.clear();
  const SuiteReport plain = BuildSuiteReport("plain", runs);
  CHECK(plain.robustness.empty());
  CHECK_FALSE(SuiteSummaryJson(plain).contains("robustness"));
}

TEST_CASE("perturbations: the committed robustness and delay-sweep suites read and expand as documented") {
  const std::string dir = std::string(CLEARANCE_SOURCE_DIR) + "/scenarios/";
  const std::vector<SuiteUnit> robust = ExpandSuite(LoadSuiteFile(dir + "robustness_suite.yaml"));
  REQUIRE(robust.size() == 3 * 16);  // 96 runs with both variants, as its header says
  for (const SuiteUnit& u : robust) {
    CAPTURE(u.name);
    if (u.perturbation == "delay_0.2_comp") {
      CHECK(u.scenario.plant.actuator.steer_delay == 0.2);
      CHECK(u.scenario.controller.delay_compensation == 0.2);
    }
    if (u.perturbation == "car") {
      CHECK(u.scenario.plant.model == PlantModel::kDynamicBicycle);
      CHECK(u.scenario.plant.longitudinal.enabled);
      CHECK(u.scenario.ego.start_speed == 13.9);
      CHECK(u.scenario.sensing.position_noise == 0.02);
    }
    if (u.perturbation == "car_matched") {
      CHECK(u.scenario.plant.actuator.understeer_gradient == 0.00416);
      CHECK(u.scenario.controller.vehicle.tau == 0.38);
      CHECK(u.scenario.controller.delay_compensation == 0.1);
    }
    if (u.perturbation == "ideal") CHECK(u.scenario.plant.IsDefault());
  }

  const std::vector<SuiteUnit> sweep = ExpandSuite(LoadSuiteFile(dir + "delay_sweep_suite.yaml"));
  REQUIRE(sweep.size() == 27);
  int compensated = 0;
  for (const SuiteUnit& u : sweep) {
    CAPTURE(u.name);
    const Scenario& s = u.scenario;
    // "_comp" rows compensate exactly the car's delay, "_plain" rows not at all.
    if (u.perturbation.find("_comp") != std::string::npos) {
      CHECK(s.controller.delay_compensation == s.plant.actuator.steer_delay);
      ++compensated;
    } else {
      CHECK(s.controller.delay_compensation == 0.0);
    }
    // At 13.9 m/s the run ends on the straight (it starts at 10 m; the bend begins at x = 230 m).
    CHECK(10.0 + s.ego.start_speed * s.duration < 230.0);
  }
  CHECK(compensated == 12);
}

namespace fs = std::filesystem;

TEST_CASE("city suite: the committed file expands to distinct generated drives on the four city maps") {
  const std::string dir = std::string(CLEARANCE_SOURCE_DIR) + "/scenarios/";
  const std::vector<SuiteUnit> city = ExpandSuite(LoadSuiteFile(dir + "city_suite.yaml"));
  REQUIRE(city.size() == 48);  // 96 runs with both variants, as its header says
  std::set<unsigned> seeds;
  std::map<std::string, int> maps;
  for (const SuiteUnit& u : city) {
    CAPTURE(u.name);
    const Scenario& s = u.scenario;
    CHECK(s.ego.route.empty());
    CHECK(s.ego.random_route.length >= 1000.0);  // the issue's long drives
    CHECK_FALSE(s.traffic.random_trips.empty());
    CHECK(s.agents.empty());
    seeds.insert(s.seed);
    ++maps[fs::path(s.map).filename().string()];
  }
  CHECK(seeds.size() == city.size());  // every drive its own route and demand
  CHECK(maps == std::map<std::string, int>{{"acosta.net.xml", 12},
                                           {"acosta_lefthand.net.xml", 12},
                                           {"braunschweig.net.xml", 12},
                                           {"braunschweig_lefthand.net.xml", 12}});
}
