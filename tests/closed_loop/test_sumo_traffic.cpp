// Traffic from SUMO demand in closed loop (label closed_loop, issue 12): Bologna's Acosta with
// its own route, vehicle-type, bus and signal files from $SUMO_HOME unchanged, and demand and an
// ego route generated from seeds on Braunschweig. Checked: road users of those files (ids from
// them) are perceived around the ego and move, no collision, tube violation ≤ 0.05 m. And the
// ego stops at a traffic light for longer than SUMO's time-to-teleport without being teleported.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include <catch2/catch.hpp>

#include "closed_loop_fixtures.h"
#include "scratch_files.h"

using namespace clearance;
using namespace clearance::sim;

namespace {

// SumoWorld, recording every road user it reports and whether it was seen moving.
class RecordingWorld final : public sim::testing::ObservedSumoWorld {
 public:
  using ObservedSumoWorld::ObservedSumoWorld;
  std::vector<ObservedObject> Perceive(const State& ego) const override {
    std::vector<ObservedObject> out = ObservedSumoWorld::Perceive(ego);
    for (const ObservedObject& o : out) {
      seen.insert(o.id);
      if (o.velocity.norm() > 1.0) moving.insert(o.id);
    }
    return out;
  }

  mutable std::set<std::string> seen, moving;
};


}  // namespace

TEST_CASE("closed loop: Acosta's own traffic from its route files runs around the ego", "[closed_loop]") {
  Scenario s = LoadScenarioFile(CLEARANCE_SOURCE_DIR "/scenarios/acosta_traffic.yaml");
  s.duration = 20.0;
  REQUIRE(s.traffic.route_files.size() == 1);
  const std::string routes = clearance::testing::ReadFile(s.traffic.route_files.front());
  const ClosedLoopOptions options;
  RecordingWorld world(s, options.ego);
  const ClosedLoopResult r = RunClosedLoop(s, world, options);
  const RunMetrics m = ComputeMetrics(r.record);
  size_t from_file = 0, moving = 0;
  for (const std::string& id : world.seen) {
    if (routes.find("id=\"" + id + "\"") == std::string::npos) continue;
    ++from_file;
    moving += world.moving.count(id);
  }
  CAPTURE(world.seen.size(), from_file, moving, m.max_tube_violation, m.min_clearance);
  CHECK(from_file >= 10);
  CHECK(moving >= 5);
  CHECK(m.collisions == 0);
  CHECK(m.max_tube_violation <= 0.05);
}

TEST_CASE("closed loop: generated demand and a generated ego route on Braunschweig", "[closed_loop]") {
  // The generated files go to the tests' own cache, not the user's.
  const std::string cache = (std::filesystem::temp_directory_path() / "clearance-test-cache").string();
  setenv("CLEARANCE_CACHE_DIR", cache.c_str(), 1);
  Scenario s = LoadScenarioFile(CLEARANCE_SOURCE_DIR "/scenarios/city_braunschweig.yaml");
  s.seed = 3;
  s.duration = 15.0;
  s.ego.random_route.length = 300.0;
  s.traffic.begin = 30.0;
  const ClosedLoopOptions options;
  RecordingWorld world(s, options.ego);
  const std::vector<std::string>& route = world.scenario().ego.route;
  double length = 0.0;
  for (const std::string& e : route) {
    const auto lanes = world.road().edge_lanes.find(e);
    REQUIRE(lanes != world.road().edge_lanes.end());
    length += PolylineLength(world.road().lanes.at(lanes->second.back()).shape);
  }
  CAPTURE(route.size(), length);
  CHECK(length >= 300.0);
  const ClosedLoopResult r = RunClosedLoop(world.scenario(), world, options);
  CHECK(r.route == route);  // what `clearance run` writes as summary.json's generated_route
  const RunMetrics m = ComputeMetrics(r.record);
  std::set<char> classes;  // randomTrips prefixes rt<i>_: 0 cars, 1 bicycles, 2 pedestrians
  for (const std::string& id : world.seen) {
    if (id.rfind("rt", 0) == 0 && id.size() > 3 && id[3] == '_') classes.insert(id[2]);
  }
  CAPTURE(world.seen.size(), classes.size(), m.max_tube_violation);
  CHECK(classes.size() >= 2);
  CHECK(m.collisions == 0);
  CHECK(m.max_tube_violation <= 0.05);
}

TEST_CASE("closed loop: with SUMO traffic the ego departs once its taken start is free", "[closed_loop]") {
  // A car of the route file stands where the ego starts and pulls away: SUMO cannot insert the
  // ego at first (without the retry: "ego.start_pos: SUMO could not insert the ego").
  const std::filesystem::path dir = clearance::testing::ScratchDir("sumo_traffic", "departure");
  const std::string routes = (dir / "blocker.rou.xml").string();
  std::ofstream(routes) << "<routes>\n  <vehicle id=\"blocker\" depart=\"0\" departLane=\"2\" departPos=\"16\" "
                           "departSpeed=\"0\">\n    <route edges=\"WM ME\"/>\n  </vehicle>\n</routes>\n";
  const std::string file = (dir / "scenario.yaml").string();
  std::ofstream(file) << "version: 1\nmap: " CLEARANCE_SOURCE_DIR "/maps/street.net.xml\nduration: 6\n"
                      << "ego: {route: [WM, ME], start_pos: 10, start_speed: 0}\n"
                      << "traffic: {route_files: [" << routes << "]}\n";
  const Scenario s = LoadScenarioFile(file);
  const ClosedLoopOptions options;
  RecordingWorld world(s, options.ego);
  const ClosedLoopResult r = RunClosedLoop(world.scenario(), world, options);
  CHECK(world.seen.count("blocker") == 1);
  const RunMetrics m = ComputeMetrics(r.record);
  CHECK(m.collisions == 0);
  CHECK(m.max_tube_violation <= 0.05);
  CHECK(r.record.steps.back().speed > 1.0);  // it drives off behind the car
}

TEST_CASE("closed loop: the ego waits out a long red light, and SUMO does not teleport it", "[closed_loop]") {
  // A city-suite drive (acosta_005): the ego reaches light 210 just after its link turned red (a
  // 160 s cycle, 115 s red for that link) and stops at the line. The city bases let SUMO
  // teleport vehicles stuck for 60 s; the ego's vehicle type opts out (sumo_ego.h), so the run
  // goes on instead of ending in "the ego has left the simulation".
  const std::string cache = (std::filesystem::temp_directory_path() / "clearance-test-cache").string();
  setenv("CLEARANCE_CACHE_DIR", cache.c_str(), 1);
  Scenario s = LoadScenarioFile(CLEARANCE_SOURCE_DIR "/scenarios/city_acosta.yaml");
  s.seed = 679049;  // `clearance suite scenarios/city_suite.yaml --list`: acosta_005's demand
  // The route acosta_005 drew before generated routes skipped sub-metre edges (kMinRouteEdge).
  s.ego.random_route.length = 0.0;
  s.ego.route = {"194", "91", "186", "109[0]", "109[1][0]+20003", "109[1][1]", "116",
                 "46", "201", "201c", "204a[0]", "124", "114"};
  s.controller.biasing.enabled = false;
  REQUIRE(s.traffic.time_to_teleport == 60.0);
  const ClosedLoopOptions options;
  RecordingWorld world(s, options.ego);
  const ClosedLoopResult r = RunClosedLoop(world.scenario(), world, options);
  const RunMetrics m = ComputeMetrics(r.record);
  double longest = 0.0, since = -1.0;
  for (const StepRecord& st : r.record.steps) {
    if (st.speed < 0.05) {
      if (since < 0.0) since = st.time;
      longest = std::max(longest, st.time - since);
    } else {
      since = -1.0;
    }
  }
  CAPTURE(longest, r.record.steps.size());
  CHECK(r.record.steps.size() == 3600);  // the whole 180 s
  CHECK(longest > s.traffic.time_to_teleport);
  CHECK(m.collisions == 0);
}
