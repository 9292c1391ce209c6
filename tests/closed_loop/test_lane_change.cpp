// Lane changes in closed loop on real networks (label closed_loop): routes whose turns SUMO
// allows only from another lane than the kerb lane the ego starts in, on Braunschweig (one lane
// change, issue 12's example) and on Bologna's Acosta (two lanes at once, before a left turn).
// Checked: the ego ends in the lane the turn needs (SUMO's own lane of the ego, from its map
// matching of the commanded pose), no collision, tube violation ≤ 0.05 m, |lateral acceleration|
// ≤ 3 m/s², and the ego reaches the edge after the turn. And SUMO sees the ego where it drives:
// its route in SUMO is always a window of the planned route, moved on edge by edge (mapped onto
// another junction lane, SUMO would replace it by that lane's two edges and the ego's foes at every
// later junction would stop yielding to it), and every junction lane SUMO puts it on is one the
// planner's lane plan uses.

#include <algorithm>
#include <set>

#include <catch2/catch.hpp>

#include <libsumo/libsumo.h>

#include "closed_loop_fixtures.h"

using namespace clearance;
using namespace clearance::sim;

namespace {

// SumoWorld, recording SUMO's lane and route of the ego after every step, and the planner's lanes.
class LaneRecordingWorld final : public testing::ObservedSumoWorld {
 public:
  using ObservedSumoWorld::ObservedSumoWorld;
  void HintEgoLane(const std::string& lane) override {
    ObservedSumoWorld::HintEgoLane(lane);
    planned.insert(lane);
  }
  void Step() override {
    ObservedSumoWorld::Step();
    const std::string lane = world_.EgoLane();
    if (lanes.empty() || lanes.back() != lane) lanes.push_back(lane);
    if (routes.empty() || routes.back() != libsumo::Vehicle::getRoute("ego")) {
      routes.push_back(libsumo::Vehicle::getRoute("ego"));
    }
  }

  std::vector<std::string> lanes;  ///< SUMO's lanes of the ego, consecutive duplicates dropped
  std::vector<std::vector<std::string>> routes;  ///< SUMO's routes of the ego, likewise
  std::set<std::string> planned;   ///< the planner's lanes of the ego (HintEgoLane)
};

void CheckLaneChange(const std::string& name, const std::string& start_lane, const std::string& turn_lane,
                     const std::string& after_turn_edge) {
  const Scenario s = LoadScenarioFile(CLEARANCE_SOURCE_DIR "/scenarios/" + name + ".yaml");
  const ClosedLoopOptions options;
  LaneRecordingWorld world(s, options.ego);
  const ClosedLoopResult r = RunClosedLoop(s, world, options);
  const RunMetrics m = ComputeMetrics(r.record);
  CAPTURE(name, m.max_tube_violation, m.max_abs_lateral_accel);
  std::string lanes;
  for (const std::string& l : world.lanes) lanes += l + " ";
  CAPTURE(lanes);
  CHECK(m.collisions == 0);
  CHECK(m.max_tube_violation <= 0.05);
  CHECK(m.max_abs_lateral_accel <= 3.0);
  REQUIRE(!world.lanes.empty());
  CHECK(world.lanes.front() == start_lane);
  const auto turn = std::find(world.lanes.begin(), world.lanes.end(), turn_lane);
  CHECK(turn != world.lanes.end());
  const bool after = std::any_of(turn, world.lanes.end(), [&](const std::string& l) {
    return l.rfind(after_turn_edge + "_", 0) == 0;
  });
  CHECK(after);

  // The i-th route SUMO had is the planned route's window at edge i: edges i − 1 to i + 1.
  REQUIRE(world.routes.size() == s.ego.route.size());
  const auto at = [&](std::size_t i) { return s.ego.route.begin() + static_cast<std::ptrdiff_t>(i); };
  for (std::size_t i = 0; i < world.routes.size(); ++i) {
    CAPTURE(i);
    CHECK(world.routes[i] == std::vector<std::string>(at(i > 0 ? i - 1 : 0), at(std::min(s.ego.route.size(), i + 2))));
  }
  for (const std::string& l : world.lanes) {
    if (l.rfind(':', 0) != 0) continue;
    CAPTURE(l);
    CHECK(world.planned.count(l) == 1);
  }
}

}  // namespace

TEST_CASE("closed loop: a lane change for a turn on Braunschweig (one lane)", "[closed_loop]") {
  CheckLaneChange("braunschweig_lane_change", "23209601#1_1", "23209601#2_2", "-8034799#6");  // lane 0: sidewalk
}

TEST_CASE("closed loop: a lane change for a turn on Acosta (two lanes at once)", "[closed_loop]") {
  CheckLaneChange("acosta_lane_change", "34_0", "34_2", "134b");
}
