// The generated ego route (ego.random_route): long enough, drivable (its lane plan fits),
// the same for the same seed, an InputError naming ego.random_route when none exists.

#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "errors.h"
#include "planner_fixtures.h"
#include "random_route.h"

using namespace clearance;
using namespace clearance::sim;
using clearance::testing::LJunction;
using clearance::testing::TwoLaneApproach;

TEST_CASE("random route: a drivable walk of the requested length, the same for the same seed", "[unit]") {
  // E1 (50 m, its kerb lane does not connect: a lane change is needed) then E2 (50 m).
  const RoadModel road = TwoLaneApproach();
  RandomRouteRequest request;
  request.length = 80.0;
  request.seed = 7;
  const std::vector<std::string> route = RandomRoute(road, request);
  CHECK(route == std::vector<std::string>{"E1", "E2"});
  CHECK(RandomRoute(road, request) == route);
  CHECK_NOTHROW(PlanLanes(road, route, request.lanes));
}

TEST_CASE("random route: none long enough is an input error naming ego.random_route", "[unit]") {
  const RoadModel road = TwoLaneApproach();
  RandomRouteRequest request;
  request.length = 500.0;
  request.attempts = 20;
  CHECK_THROWS_WITH(RandomRoute(road, request), Catch::Contains("ego.random_route: no route of at least 500 m"));
  request.length = 80.0;
  request.min_first_edge = 60.0;  // no edge long enough to start on
  CHECK_THROWS_WITH(RandomRoute(road, request), Catch::Contains("ego.random_route: no edge of at least 60 m"));
}

TEST_CASE("random route: no edge shorter than min_edge is driven", "[unit]") {
  const RoadModel road = TwoLaneApproach();  // E1 then E2, 50 m each
  RandomRouteRequest request;
  request.length = 80.0;
  request.attempts = 20;
  request.min_edge = 49.0;
  CHECK(RandomRoute(road, request) == std::vector<std::string>{"E1", "E2"});
  request.min_edge = 51.0;  // E2 too short to drive onto, E1 too short to start on
  CHECK_THROWS_WITH(RandomRoute(road, request), Catch::Contains("ego.random_route: no "));
}

TEST_CASE("random route: no turn through a junction tighter than min_turn_radius", "[unit]") {
  // An L: 50 m, a quarter-circle junction lane of the given radius, 80 m.
  RandomRouteRequest request;
  request.length = 100.0;
  request.min_turn_radius = 6.25;
  request.attempts = 20;
  const std::vector<std::string> wide = RandomRoute(LJunction(true, +1.0, 20.0), request);
  CHECK(wide == std::vector<std::string>{"AJ", "JB"});
  // Its only turn refused, the L has nowhere to go.
  CHECK_THROWS_WITH(RandomRoute(LJunction(true, +1.0, 4.0), request), Catch::Contains("ego.random_route: no "));
  request.min_turn_radius = 0.0;  // any turn
  CHECK(RandomRoute(LJunction(true, +1.0, 4.0), request) == wide);
}

TEST_CASE("random route: a turn SUMO splits at an internal junction is judged as a whole", "[unit]") {
  // The 4 m turn split at an internal junction (e.g. where a turning car waits for oncoming
  // traffic) after its first segment: the first piece alone looks straight.
  RoadModel road = LJunction(true, +1.0, 4.0);
  LaneGeometry& turn = road.lanes.at(":J_0_0");
  LaneGeometry stub;
  stub.id = ":J_1_0";
  stub.edge = ":J_1";
  stub.internal = true;
  stub.shape = {turn.shape[0], turn.shape[1]};
  turn.shape.erase(turn.shape.begin());
  stub.via = {":J_0_0"};
  for (auto& [id, lane] : road.lanes) {
    if (lane.via == std::vector<std::string>{":J_0_0"}) {  // the car lane of AJ
      stub.successors = lane.successors;
      lane.via = {stub.id};
    }
  }
  REQUIRE(stub.successors.size() == 1);
  road.lanes[stub.id] = stub;
  RandomRouteRequest request;
  request.length = 100.0;
  request.min_turn_radius = 6.25;
  request.attempts = 20;
  CHECK_THROWS_WITH(RandomRoute(road, request), Catch::Contains("ego.random_route: no "));
  request.min_turn_radius = 3.5;
  CHECK(RandomRoute(road, request) == std::vector<std::string>{"AJ", "JB"});
}

TEST_CASE("random route: a junction path with a corner is refused though its mean radius is wide", "[unit]") {
  // The 20 m quarter circle drawn with 3 points: mean radius 19.5 m, but a 45° corner at its
  // middle (and 22.5° where it meets the lanes, 15 m away): 4 m / 0.785 = 5.1 m as a 4 m
  // smoothing window sees it.
  RandomRouteRequest request;
  request.length = 100.0;
  request.min_turn_radius = 6.25;
  request.attempts = 20;
  const RoadModel road = LJunction(true, +1.0, 20.0, 3);
  CHECK_THROWS_WITH(RandomRoute(road, request), Catch::Contains("ego.random_route: no "));
  request.min_turn_radius = 5.0;
  CHECK(RandomRoute(road, request) == std::vector<std::string>{"AJ", "JB"});
  request.min_turn_radius = 6.25;
  request.turn_window = 8.0;  // a path smoothed over 8 m: 10.2 m
  CHECK(RandomRoute(road, request) == std::vector<std::string>{"AJ", "JB"});
}
