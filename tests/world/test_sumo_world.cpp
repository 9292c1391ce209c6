// The SUMO world adapter (sim/world) against real SUMO: road model, exact placement of standing
// pedestrians and parked cars, footprint conversion (front bumper → centre, navigation angle →
// heading) cross-checked with libsumo, velocities, ego pose round trip, collisions, and the
// errors for bad scenarios. One SUMO at a time: every test builds and drops its world.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>
#include <libsumo/libsumo.h>

#include "errors.h"
#include "angles.h"
#include "scenario_yaml.h"
#include "scratch_files.h"
#include "sumo_angles.h"
#include "sumo_world.h"

using namespace clearance;
using namespace clearance::sim;
using Catch::Detail::Approx;

namespace {

const std::string kDir = CLEARANCE_SOURCE_DIR "/scenarios";

Scenario Street(const std::string& agents, const std::string& map = "street") {
  return ParseScenario("version: 1\nmap: ../maps/" + map + ".net.xml\nduration: 5\n"
                       "ego: {route: [WM, ME], start_pos: 20, start_speed: 5}\n" + agents,
                       kDir + "/test_world.yaml");
}

const ObservedObject* Find(const std::vector<ObservedObject>& objects, const std::string& id) {
  for (const ObservedObject& o : objects) {
    if (o.id == id) return &o;
  }
  return nullptr;
}

std::string Error(const Scenario& s) {
  try {
    SumoWorld world(s, 1, EgoFootprint{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("sumo_world: the road model of the left-hand street") {
  SumoWorld world(Street(""), 1, EgoFootprint{});
  const RoadModel& road = world.road();
  CHECK(road.lefthand);
  REQUIRE(road.lanes.count("WM_0"));
  REQUIRE(road.lanes.count("WM_1"));
  REQUIRE(road.lanes.count("WM_2"));
  CHECK(road.lanes.at("WM_0").sidewalk);
  CHECK_FALSE(road.lanes.at("WM_0").allows_cars);
  CHECK(road.lanes.at("WM_1").bike_lane);
  CHECK_FALSE(road.lanes.at("WM_1").allows_cars);
  const LaneGeometry& car = road.lanes.at("WM_2");
  CHECK(car.allows_cars);
  CHECK_FALSE(car.sidewalk);
  CHECK_FALSE(car.bike_lane);
  CHECK_FALSE(car.internal);
  CHECK(car.edge == "WM");
  CHECK(car.index == 2);
  CHECK(car.width == Approx(3.5));
  CHECK(car.speed_limit == Approx(13.89));
  REQUIRE(car.shape.size() == 2);
  CHECK(car.shape.front().x() == Approx(0.0).margin(1e-9));
  CHECK(car.shape.front().y() == Approx(1.75));
  CHECK(car.shape.back().x() == Approx(198.0));
  // The car lane continues through the zebra's internal lane onto ME.
  REQUIRE(car.successors.size() == 1);
  CHECK(car.successors[0] == "ME_2");
  CHECK(car.via[0] == ":M_2_1");
  REQUIRE(road.lanes.count(":M_2_1"));
  CHECK(road.lanes.at(":M_2_1").internal);
  CHECK(road.edge_lanes.at("WM") == std::vector<std::string>{"WM_0", "WM_1", "WM_2"});
  REQUIRE(road.junctions.count("M"));
  CHECK(road.junctions.at("M").size() >= 4);
  CHECK(road.kerb_sign() == 1.0);
  // The zebra at M is a crossing; its walking areas and the car lanes through M are not.
  REQUIRE(road.lanes.count(":M_c0_0"));
  CHECK(road.lanes.at(":M_c0_0").crossing);
  REQUIRE(road.lanes.count(":M_w0_0"));
  CHECK_FALSE(road.lanes.at(":M_w0_0").crossing);
  CHECK_FALSE(road.lanes.at(":M_2_1").crossing);
  CHECK_FALSE(car.crossing);
}

TEST_CASE("sumo_world: the right-hand street puts the kerb on the right") {
  SumoWorld world(Street("", "street_righthand"), 1, EgoFootprint{});
  CHECK_FALSE(world.road().lefthand);
  CHECK(world.road().lanes.at("WM_2").shape.front().y() == Approx(-1.75));
  CHECK(world.road().lanes.at("WM_0").shape.front().y() == Approx(-6.0));
  // The ego starts on its car lane, rear axle at start_pos, heading east.
  CHECK(world.ego_start()(kX) == Approx(20.0));
  CHECK(world.ego_start()(kY) == Approx(-1.75));
}

TEST_CASE("sumo_world: standing pedestrians and parked cars sit exactly where the scenario says") {
  SumoWorld world(Street(R"(agents:
  - {id: ped, type: standing_pedestrian, at: {lane: WM_1, pos: 100, offset: -0.35}}
  - {id: mid, type: standing_pedestrian, at: {lane: MW_2, pos: 68, offset: -1.35}}
  - {id: parked, type: parked_car, at: {lane: WM_1, pos: 60, offset: 0.1}, heading_offset_deg: 10}
)"),
                  1, EgoFootprint{});
  for (int i = 0; i < 40; ++i) world.Step();  // the ego drives itself; the agents must stay put
  State probe = world.ego_start();
  probe(kX) = 90.0;
  const std::vector<ObservedObject> objects = world.Perceive(probe);

  const ObservedObject* ped = Find(objects, "ped");
  REQUIRE(ped);
  CHECK(ped->object_class == ObjectClass::kPedestrian);
  CHECK(ped->is_static);
  CHECK(ped->box.x == Approx(100.0).margin(1e-6));
  CHECK(ped->box.y == Approx(3.9).margin(1e-6));
  CHECK(ped->box.length == Approx(0.5));
  CHECK(ped->box.width == Approx(0.6));
  CHECK(ped->velocity.norm() == 0.0);
  CHECK(ped->velocity.norm() == 0.0);

  const ObservedObject* mid = Find(objects, "mid");
  REQUIRE(mid);
  CHECK(mid->box.x == Approx(130.0).margin(1e-6));
  CHECK(mid->box.y == Approx(-0.4).margin(1e-6));

  const ObservedObject* car = Find(objects, "parked");
  REQUIRE(car);
  CHECK(car->object_class == ObjectClass::kStatic);
  CHECK(car->is_static);
  CHECK(car->lane.empty());
  CHECK(car->box.x == Approx(60.0).margin(1e-4));
  CHECK(car->box.y == Approx(4.35).margin(1e-4));
  CHECK(car->box.heading == Approx(10.0 * kPi / 180.0).margin(1e-6));
  CHECK(car->box.length == Approx(4.5));
  CHECK(car->box.width == Approx(1.8));
}

TEST_CASE("sumo_world: moving vehicles: centre from the front bumper, heading, velocity") {
  SumoWorld world(Street(R"(agents:
  - {id: oncoming, type: car, route: [EM, MW], depart_pos: 150, speed: 10}
  - {id: bike, type: cyclist, route: [WM, ME], depart_pos: 120, speed: 4}
)"),
                  1, EgoFootprint{});
  for (int i = 0; i < 60; ++i) world.Step();
  State probe = world.ego_start();
  probe(kX) = 150.0;
  probe(kY) = 10.0;
  const std::vector<ObservedObject> objects = world.Perceive(probe);

  const ObservedObject* car = Find(objects, "oncoming");
  REQUIRE(car);
  CHECK(car->object_class == ObjectClass::kCar);
  CHECK_FALSE(car->is_static);
  CHECK(car->lane.rfind("EM_", 0) == 0);
  const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition("oncoming");
  const double angle = libsumo::Vehicle::getAngle("oncoming");
  CHECK(std::cos(car->box.heading) == Approx(std::cos(HeadingFromSumoAngle(angle))).margin(1e-12));
  CHECK(car->box.x + 0.5 * car->box.length * std::cos(car->box.heading) == Approx(front.x).margin(1e-9));
  CHECK(car->box.y + 0.5 * car->box.length * std::sin(car->box.heading) == Approx(front.y).margin(1e-9));
  const double v = libsumo::Vehicle::getSpeed("oncoming");
  CHECK(v > 1.0);
  CHECK(car->velocity.norm() == Approx(v).margin(1e-9));

  const ObservedObject* bike = Find(objects, "bike");
  REQUIRE(bike);
  CHECK(bike->object_class == ObjectClass::kCyclist);
  CHECK(bike->lane == "WM_1");                  // on the bike lane
  CHECK(bike->box.y == Approx(4.25).margin(0.3));
  CHECK(bike->velocity.x() > 0.5);              // riding east
}

TEST_CASE("sumo_world: the ego is placed exactly where commanded, as a front bumper in SUMO") {
  SumoWorld world(Street(""), 1, EgoFootprint{});
  const EgoFootprint ego;
  State s = world.ego_start();
  CHECK(world.EgoLane() == "WM_2");
  CHECK(world.time() == Approx(0.0).margin(1e-12));
  s(kX) += 0.4;
  s(kY) -= 0.3;  // off-centre: keepRoute=2 must keep it
  s(kTheta) = 0.05;
  world.CommandEgo(s, 8.0);
  world.Step();
  CHECK(world.time() == Approx(0.05));
  const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition("ego");
  CHECK(p.x == Approx(s(kX) + ego.front() * std::cos(0.05)).margin(1e-6));
  CHECK(p.y == Approx(s(kY) + ego.front() * std::sin(0.05)).margin(1e-6));
  CHECK(libsumo::Vehicle::getAngle("ego") == Approx(90.0 - 0.05 * 180.0 / kPi).margin(1e-6));
  CHECK(libsumo::Vehicle::getLength("ego") == Approx(ego.length));
  CHECK(libsumo::Vehicle::getWidth("ego") == Approx(ego.width));
  CHECK(world.EgoLane() == "WM_2");
}

TEST_CASE("sumo_world: a front past SUMO's limit of its lane is placed at that limit, on the lane") {
  // SUMO drops a vehicle off the network when its front is more than half the lane's width plus
  // half its own from the centreline (the ego's nose past the kerb at a tight corner); after such
  // a step the world gives SUMO the nearest front position it can hold, on the planner's lane.
  SumoWorld world(Street(""), 1, EgoFootprint{});
  const EgoFootprint ego;
  const LaneGeometry& lane = world.road().lanes.at("WM_2");
  const double limit = 0.5 * (lane.width + ego.width);
  State s = world.ego_start();
  const Point centre = ClosestOnPolyline(lane.shape, s.head<2>() + Point(ego.front(), 0.0)).point;
  s(kY) = centre.y() + limit + 0.3;  // toward the bike lane and sidewalk (cars not allowed there)
  world.HintEgoLane("WM_2");
  world.CommandEgo(s, 0.0);
  world.Step();
  CHECK_FALSE(world.EgoOnNetwork());  // SUMO's own limit
  world.CommandEgo(s, 0.0);
  world.Step();
  CHECK(world.EgoLane() == "WM_2");
  CHECK(world.EgoOnNetwork());
  const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition("ego");
  CHECK(p.x == Approx(s(kX) + ego.front()).margin(1e-6));
  CHECK(p.y - centre.y() == Approx(limit - 0.05).margin(1e-6));
}

TEST_CASE("sumo_world: SUMO gets the ego's route back after mapping it onto another turn") {
  // Far off its lane in a junction the ego is mapped onto any lane (moveToXY keepRoute 2); SUMO
  // then takes the nearest connection's lane and replaces the route by that turn. Back on a route
  // edge, SUMO must get the planned route again: route-bound matching along the turn would leave
  // the ego off the network at the junction (city suite, braunschweig_lefthand_005 with biasing).
  const Scenario s = ParseScenario("version: 1\nmap: ../maps/grid.net.xml\nduration: 5\n"
                                   "ego: {route: [A1B1, B1C1], start_pos: 80, start_speed: 0}\n",
                                   kDir + "/test_world.yaml");
  SumoWorld world(s, 1, EgoFootprint{});
  const EgoFootprint ego;
  const std::vector<std::string> planned = {"A1B1", "B1C1"};
  State on_lane = world.ego_start();
  world.CommandEgo(on_lane, 0.0);
  world.Step();
  REQUIRE(libsumo::Vehicle::getRoute("ego") == planned);
  // Front 3 m into junction B1 and 2.2 m right of the straight lane, toward the right turn.
  State off = on_lane;
  off(kX) = 116.0 - ego.front();
  off(kY) = on_lane(kY) - 2.2;
  off(kTheta) = -0.3;
  world.HintEgoLane("A1B1_2");
  world.CommandEgo(off, 0.0);
  world.Step();
  CHECK(libsumo::Vehicle::getRoute("ego") != planned);  // SUMO's turn, not the ego's
  world.CommandEgo(on_lane, 0.0);
  world.Step();
  CHECK(world.EgoLane() == "A1B1_2");
  CHECK(libsumo::Vehicle::getRoute("ego") == planned);
}

TEST_CASE("sumo_world: other agents see the ego: a follower stops behind it") {
  SumoWorld world(Street("agents: [{id: follower, type: car, route: [WM, ME], depart_pos: 0, speed: 10}]\n"),
                  1, EgoFootprint{});
  const EgoFootprint ego;
  const State s = world.ego_start();  // held at its start, standing
  for (int i = 0; i < 300; ++i) {
    world.CommandEgo(s, 0.0);
    world.Step();
    REQUIRE(world.EgoCollisions().empty());
  }
  const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition("follower");
  CHECK(front.x < s(kX) - ego.rear_overhang);  // behind the ego's rear bumper
  CHECK(front.x > s(kX) - ego.rear_overhang - 10.0);  // and queued up to it, not stuck at its start
  CHECK(libsumo::Vehicle::getSpeed("follower") < 0.1);
}

TEST_CASE("sumo_world: an ego across two lanes is seen by the followers in both") {
  // SUMO keeps a vehicle on one lane; only with lateral dynamics (--lanechange.duration) does
  // one reaching over its lane's edge also occupy the lane beside it. Without them a car in that
  // lane drove into the ego standing across the two halfway through a lane change (city suite,
  // braunschweig 001, 002, 010 on edge 166445412).
  const std::filesystem::path dir = testing::ScratchDir("world", "two_lanes");
  std::ofstream(dir / "n.nod.xml") << R"(<nodes><node id="A" x="0" y="0"/><node id="B" x="200" y="0"/></nodes>)";
  std::ofstream(dir / "n.edg.xml")
      << R"(<edges><edge id="AB" from="A" to="B" numLanes="2" width="3.2" speed="13.89"/></edges>)";
  const std::string net = (dir / "n.net.xml").string();
  const std::string cmd = "cd " + dir.string() +
                          " && SUMO_HOME=/usr/share/sumo netconvert --node-files n.nod.xml --edge-files n.edg.xml "
                          "--offset.disable-normalization --no-warnings -o " + net + " > /dev/null 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  const Scenario scenario = ParseScenario("version: 1\nmap: " + net + "\nduration: 20\n"
                                          "ego: {route: [AB], start_pos: 80, start_speed: 0}\n",
                                          (dir / "s.yaml").string());
  SumoWorld world(scenario, 1, EgoFootprint{});
  const EgoFootprint ego;
  // Standing on lane 1 in SUMO, 1.5 m off its centre toward lane 0: the body's right side
  // 0.065 m into the path of a car driving lane 0's centre.
  const LaneGeometry& lane1 = world.road().lanes.at("AB_1");
  State s = world.ego_start();
  s(kY) = lane1.shape.front().y() - 1.5;
  libsumo::Route::add("follower_route", {"AB"});
  libsumo::Vehicle::add("follower", "follower_route", "DEFAULT_VEHTYPE", "now", "0", "0", "10");
  libsumo::Vehicle::setLaneChangeMode("follower", 0);  // stays on lane 0
  for (int i = 0; i < 400; ++i) {
    world.HintEgoLane("AB_1");
    world.CommandEgo(s, 0.0);
    world.Step();
  }
  REQUIRE(world.EgoLane() == "AB_1");
  const std::vector<std::string> ids = libsumo::Vehicle::getIDList();
  REQUIRE(std::find(ids.begin(), ids.end(), "follower") != ids.end());  // not driven through and off the end
  const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition("follower");
  CHECK(libsumo::Vehicle::getLaneID("follower") == "AB_0");
  CHECK(front.x < s(kX) - ego.rear_overhang);         // behind the ego's rear bumper
  CHECK(front.x > s(kX) - ego.rear_overhang - 10.0);  // queued up to it
  CHECK(libsumo::Vehicle::getSpeed("follower") < 0.1);
}

TEST_CASE("sumo_world: SUMO reports contact with the ego, not a gap under its minGap") {
  // SUMO by default registers a follower closer than its minGap (2.5 m) to its leader as a
  // collision (city suite, braunschweig_002: the ego 2 m behind a cyclist, footprints 1.8 m
  // apart, counted as an at-fault collision).
  SumoWorld world(Street(""), 1, EgoFootprint{});
  const EgoFootprint ego;
  libsumo::Route::add("leader_route", {"WM", "ME"});
  libsumo::Vehicle::add("leader", "leader_route", "DEFAULT_VEHTYPE", "now", "2", "60", "0");
  libsumo::Vehicle::setSpeedMode("leader", 0);
  libsumo::Vehicle::setSpeed("leader", 0.0);
  State s = world.ego_start();
  world.CommandEgo(s, 0.0);
  world.Step();
  const double rear = 60.0 - libsumo::Vehicle::getLength("leader");
  for (const double gap : {1.0, 0.3}) {
    CAPTURE(gap);
    s(kX) = rear - gap - ego.front();
    world.CommandEgo(s, 0.0);
    world.Step();
    CHECK(world.EgoCollisions().empty());
  }
  s(kX) = rear + 0.2 - ego.front();  // 0.2 m into its rear
  world.CommandEgo(s, 0.0);
  world.Step();
  CHECK(world.EgoCollisions() == std::vector<std::string>{"leader"});
}

TEST_CASE("sumo_world: driving into a pedestrian is a collision") {
  SumoWorld world(Street("agents: [{id: ped, type: standing_pedestrian, at: {lane: WM_2, pos: 30}}]\n"),
                  1, EgoFootprint{});
  State s = world.ego_start();
  world.CommandEgo(s, 0.0);
  world.Step();
  CHECK(world.EgoCollisions().empty());
  s(kX) = 30.0 - 1.0;  // the pedestrian is 1 m ahead of the rear axle: inside the car
  world.CommandEgo(s, 0.0);
  world.Step();
  CHECK(world.EgoCollisions() == std::vector<std::string>{"ped"});
}

TEST_CASE("sumo_world: equal seeds give equal worlds") {
  const Scenario s = Street("agents: [{id: w, type: walking_pedestrian, route: [WM], depart_pos: 10, speed: 1.3}]\n");
  auto run = [&] {
    SumoWorld world(s, 3, EgoFootprint{});
    for (int i = 0; i < 100; ++i) world.Step();
    return world.Perceive(world.ego_start());
  };
  const std::vector<ObservedObject> a = run(), b = run();
  REQUIRE(a.size() == 1);
  REQUIRE(b.size() == 1);
  CHECK(a[0].box.x == b[0].box.x);
  CHECK(a[0].box.y == b[0].box.y);
  CHECK(a[0].box.x > 10.0);
}

TEST_CASE("sumo_world: bad scenarios are refused with the file and the field") {
  const std::string file = kDir + "/test_world.yaml";
  auto ego = [&](const std::string& e) {
    return ParseScenario("version: 1\nmap: ../maps/street.net.xml\nego: " + e + "\n", file);
  };
  CHECK_THAT(Error(ego("{route: [WM, XX]}")),
             Catch::Contains(file) && Catch::Contains("ego.route[1]: edge 'XX' is not in map"));
  CHECK_THAT(Error(ego("{route: [WM, EM]}")),
             Catch::Contains("ego.route[1]: edge 'EM' does not follow 'WM'"));
  CHECK_THAT(Error(ego("{route: [WM], start_offset: 40}")),
             Catch::Contains("ego.start_offset") && Catch::Contains("off the network"));
  CHECK_THAT(Error(ego("{route: [WM], start_pos: 500}")), Catch::Contains("ego.start_pos"));
  CHECK_THAT(Error(Street("agents: [{id: a, type: standing_pedestrian, at: {lane: QQ_1, pos: 5}}]\n")),
             Catch::Contains("agents[0].at.lane: lane 'QQ_1' is not in map"));
  CHECK_THAT(Error(Street("agents: [{id: a, type: parked_car, at: {lane: WM_1, pos: 900}}]\n")),
             Catch::Contains("agents[0].at.pos") && Catch::Contains("beyond the end of lane 'WM_1'"));
  CHECK_THAT(Error(Street("agents: [{id: a, type: car, route: [WM, MW]}]\n")),
             Catch::Contains("agents[0].route[1]: edge 'MW' does not follow 'WM'"));
  CHECK_THAT(Error(Street("agents: [{id: a, type: cyclist, route: [WM], depart_pos: 300}]\n")),
             Catch::Contains("agents[0].depart_pos"));

  // A map SUMO cannot load.
  const std::filesystem::path bad = std::filesystem::temp_directory_path() / "clearance_bad_map.net.xml";
  std::ofstream(bad) << "<net version=\"1.9\"><edge id=\"x\"><lane id=\"x_0\" shape=\"nonsense\"/></edge></net>\n";
  Scenario s = ego("{route: [WM]}");
  s.map = bad.string();
  CHECK_THAT(Error(s), Catch::Contains(file) && Catch::Contains("SUMO refused the configuration"));
  std::filesystem::remove(bad);
}
