#include "sumo_world.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>
#include <libsumo/libsumo.h>

#include "errors.h"
#include "parked_cars.h"
#include "random_route.h"
#include "scenario_placement.h"
#include "sumo_agents.h"
#include "sumo_demand.h"
#include "sumo_ego.h"
#include "sumo_gui.h"
#include "sumo_network.h"
#include "sumo_perception.h"

namespace clearance::sim {

// Generated routes turn only where the car's curvature bound leaves this margin (RandomRoute).
constexpr double kTurnRadiusMargin = 1.25;
constexpr double kMinRouteEdge = 1.0;  ///< shortest edge a generated ego route drives [m]
// With a traffic block, how long SUMO may retry inserting the ego when its start is taken [s].
constexpr double kEgoDepartureWait = 30.0;

struct SumoWorld::Impl {
  Scenario scenario;  ///< as run: ego.route generated when ego.random_route asks for it
  SumoWorldSettings settings;
  EgoFootprint ego;
  SumoSession session;
  SumoNetwork network;
  InsertedAgents agents;
  std::unique_ptr<SumoPerception> perception;
  // Every agent as SUMO has it after step `agents_step` (one query per step serves AllAgents,
  // Perceive and the collision check).
  mutable std::vector<ObservedObject> all_agents;
  mutable long agents_step = -1;
  long steps = 0;  ///< SUMO steps taken
  std::unique_ptr<SumoGui> gui;                  ///< with settings.gui.enabled
  EgoStart start;
  std::optional<SumoEgo> sumo_ego;  ///< the ego's route in SUMO and its placement
  State commanded = State::Zero();
  double commanded_speed = 0.0;
  bool have_command = false;
  std::string lane_hint;  ///< the planner's route lane for the ego ("" = none)
  double t0 = 0.0;
  bool ego_gone = false;
  std::vector<std::string> collisions;

  bool ego_started = false;
  // The traffic lights' controlled links by their via (first internal) lane: light id and link
  // index. Read on the first LinkSignal query; empty on networks without lights.
  mutable std::map<std::string, std::pair<std::string, int>> signal_links;
  mutable bool signal_links_read = false;

  // One SUMO step. What libsumo prints meanwhile is captured: part of the message if the step
  // fails, otherwise passed on after a "SUMO: " prefix.
  void StepSumo() {
    PlaceStanding(agents);
    const bool draw = gui && ego_started;
    if (draw) {
      gui->ColourAgents(kEgoId, agents.static_ids);
      gui->Follow(commanded.head<2>());
      gui->BeforeStep(libsumo::Simulation::getTime() - t0 + settings.step_length);
    }
    session.BeginCapture();
    try {
      libsumo::Simulation::step();
    } catch (const std::exception& e) {
      const std::string said = session.EndCapture();
      throw std::runtime_error(fmt::format("SUMO failed at t = {:.2f} s: {}{}{}", libsumo::Simulation::getTime(),
                                           e.what(), said.empty() ? "" : "; ", said));
    }
    ++steps;
    const std::string said = session.EndCapture();
    if (!said.empty()) std::cerr << "SUMO: " << said << '\n';
    if (draw) gui->AfterStep();
  }

  const std::vector<ObservedObject>& AllAgents() const {
    if (agents_step != steps) {
      all_agents = perception->Perceive();
      agents_step = steps;
    }
    return all_agents;
  }

  // The agents within perception range of the rear axle `ego`, sorted by id.
  std::vector<ObservedObject> Perceive(const State& ego) const {
    const Point ego_xy = ego.head<2>();
    std::vector<ObservedObject> out;
    for (const ObservedObject& o : AllAgents()) {
      if ((Point(o.box.x, o.box.y) - ego_xy).norm() <= settings.perception_range) out.push_back(o);
    }
    return out;
  }
};

SumoWorld::SumoWorld(const Scenario& scenario, unsigned seed, const EgoFootprint& ego,
                     const SumoWorldSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  settings.Validate("sumo_world");
  Impl& m = *impl_;
  m.settings = settings;
  m.ego = ego;
  m.scenario = scenario;
  const std::string file = scenario.source.empty() ? "scenario" : scenario.source;
  if (settings.gui.enabled) RequireDisplay("--gui");
  // First pass: the net alone (without the GUI), to read the road model and place parked cars exactly.
  SumoWorldSettings net_only = settings;
  net_only.gui.enabled = false;
  m.session.Start(m.session.Options(scenario.map, seed, net_only), file, scenario.map);
  m.network = ReadSumoNetwork(scenario.map);
  m.session.Close();
  if (scenario.ego.random_route.length > 0.0) {
    RandomRouteRequest request;
    request.length = scenario.ego.random_route.length;
    request.min_first_edge = scenario.ego.start_pos + 2.0 * ego.front();
    request.seed = scenario.seed;
    request.lanes = LanePlanOptions{scenario.ego.start_pos, scenario.planner.target_speed, scenario.planner.lane_change};
    // Junction turns the car can steer with some margin: nowhere tighter than 1.25 / κ_max over
    // the path's smoothing window (an internal lane of 5.2 m mean radius, and a 6.9 m one with a
    // 3.5 m corner, were not drivable at κ_max = 0.2 1/m).
    const double kappa = std::min(scenario.controller.vehicle.kappa_max, -scenario.controller.vehicle.kappa_min);
    if (kappa > 0.0) request.min_turn_radius = kTurnRadiusMargin / kappa;
    request.turn_window = std::max(scenario.planner.path.smoothing_length, 2.0 * scenario.planner.path.spacing);
    // Not through OSM's sub-metre edges between two junctions: with the ego's body across the
    // junction lanes on both sides of such an edge, SUMO 1.15 aborted on an assertion
    // (MSVehicle::getBackPositionOnLane) while planning an oncoming vehicle's move (city suite,
    // mirrored braunschweig_lefthand_002 at -38167738#6, 0.2 m).
    request.min_edge = kMinRouteEdge;
    try {
      m.scenario.ego.route = RandomRoute(m.network.road, request);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", file, e.what()));
    }
  }
  const ScenarioPlacement placement(m.scenario, m.network);
  const std::string parked = (std::filesystem::path(m.session.dir()) / "parked_cars.add.xml").string();
  WriteParkedCars(placement, parked);
  const std::string ego_type = (std::filesystem::path(m.session.dir()) / "ego_type.add.xml").string();
  WriteEgoType(ego_type);
  std::vector<std::string> extra = {"--additional-files", ego_type + "," + parked};
  const TrafficConfig& traffic = scenario.traffic;
  if (!traffic.empty()) {
    for (const std::string& f : traffic.additional_files) extra[1] += "," + f;
    std::vector<std::string> routes = traffic.route_files;
    // Departures of generated demand until the run's latest end (warm-up, a delayed departure).
    const double end =
        traffic.begin + scenario.duration + (settings.warmup_steps + 2) * settings.step_length + kEgoDepartureWait;
    for (const std::string& f : GeneratedDemand(m.scenario, scenario.map, end)) routes.push_back(f);
    if (!routes.empty()) {
      std::string list;
      for (const std::string& f : routes) list += (list.empty() ? "" : ",") + f;
      extra.insert(extra.end(), {"--route-files", list});
    }
    if (traffic.ignore_route_errors) extra.insert(extra.end(), {"--ignore-route-errors", "true"});
    extra.insert(extra.end(), {"--time-to-teleport", fmt::format("{}", traffic.time_to_teleport)});
  }
  m.session.Start(m.session.Options(scenario.map, seed, settings, extra), file, scenario.map);
  if (settings.gui.enabled) m.gui = std::make_unique<SumoGui>(settings.gui);
  // SUMO's own traffic runs from time 0; the scenario's agents and the ego come at traffic.begin.
  while (libsumo::Simulation::getTime() + 1e-9 < traffic.begin) m.StepSumo();
  m.agents = AddAgents(placement, libsumo::Simulation::getTime() + (settings.warmup_steps + 2) * settings.step_length);
  m.perception = std::make_unique<SumoPerception>(m.agents.static_ids, m.agents.person_size);
  for (int i = 0; i < settings.warmup_steps; ++i) m.StepSumo();

  m.sumo_ego.emplace(placement.scenario().ego.route);
  m.start = AddEgo(placement, ego, *m.sumo_ego);
  m.commanded = m.start.state;
  m.commanded_speed = m.start.speed;
  // The insertion step (what SUMO says about it goes into our message), then the first
  // placement at the exact start pose.
  m.session.BeginCapture();
  PlaceStanding(m.agents);
  libsumo::Simulation::step();
  const std::string sumo_said = m.session.EndCapture();
  // With SUMO's own traffic the start can be taken (a queue, a car parking): like SUMO's own
  // vehicles, the ego then departs once there is room, up to kEgoDepartureWait later.
  double waited = 0.0;
  if (!traffic.empty()) {
    for (; !EgoInserted() && waited < kEgoDepartureWait - 1e-9; waited += settings.step_length) m.StepSumo();
  }
  CheckEgoInserted(placement, sumo_said, waited);
  if (!sumo_said.empty()) std::cerr << "SUMO: " << sumo_said << '\n';
  m.sumo_ego->Move(m.commanded, m.commanded_speed, ego, settings.perception_range);
  m.StepSumo();
  m.sumo_ego->Follow();
  if (m.sumo_ego->off_network()) {
    placement.Fail("ego.start_offset", fmt::format("the ego starts off the network at ({:.2f}, {:.2f})",
                                                   m.start.state(kX), m.start.state(kY)));
  }
  m.t0 = libsumo::Simulation::getTime();
  m.ego_started = true;
  if (m.gui) {
    m.gui->ColourAgents(kEgoId, m.agents.static_ids);
    m.gui->Follow(m.commanded.head<2>());
  }
}

SumoWorld::~SumoWorld() = default;

const Scenario& SumoWorld::scenario() const { return impl_->scenario; }
const RoadModel& SumoWorld::road() const { return impl_->network.road; }
double SumoWorld::time() const { return libsumo::Simulation::getTime() - impl_->t0; }
const State& SumoWorld::ego_start() const { return impl_->start.state; }
double SumoWorld::ego_start_speed() const { return impl_->start.speed; }

void SumoWorld::CommandEgo(const State& next, double speed) {
  impl_->commanded = next;
  impl_->commanded_speed = speed;
  impl_->have_command = true;
}

void SumoWorld::HintEgoLane(const std::string& lane) { impl_->lane_hint = lane; }

void SumoWorld::Step() {
  Impl& m = *impl_;
  if (m.ego_gone) throw std::runtime_error("SumoWorld::Step: the ego has left the simulation");
  if (m.have_command) {
    const auto it = m.network.road.lanes.find(m.lane_hint);
    const LaneGeometry* hint = it == m.network.road.lanes.end() ? nullptr : &it->second;
    m.sumo_ego->Move(m.commanded, m.commanded_speed, m.ego, m.settings.perception_range, hint);
  }
  if (m.gui) {
    m.gui->Footprint("clearance.ego", m.ego.At(m.commanded(kX), m.commanded(kY), m.commanded(kTheta)),
                     {kGuiEgoColour.r, kGuiEgoColour.g, kGuiEgoColour.b, 90});
    std::vector<std::pair<std::string, ObjectClass>> ids;
    std::vector<OrientedBox> boxes;
    for (const ObservedObject& o : m.Perceive(m.commanded)) {
      ids.push_back({o.id, o.object_class});
      boxes.push_back(o.box);
    }
    m.gui->Agents("clearance.agent.", ids, boxes);
  }
  m.StepSumo();
  for (const std::string& id : libsumo::Simulation::getArrivedIDList()) m.ego_gone = m.ego_gone || id == kEgoId;
  if (!m.ego_gone) m.sumo_ego->Follow();

  std::set<std::string> hits;
  for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions()) {
    if (c.collider == kEgoId) hits.insert(c.victim);
    if (c.victim == kEgoId) hits.insert(c.collider);
  }
  const OrientedBox ego_box = m.ego.At(m.commanded(kX), m.commanded(kY), m.commanded(kTheta));
  for (const ObservedObject& o : m.AllAgents()) {
    if (BoxesIntersect(ego_box, o.box)) hits.insert(o.id);
  }
  m.collisions.assign(hits.begin(), hits.end());
}

std::vector<ObservedObject> SumoWorld::Perceive(const State& ego) const { return impl_->Perceive(ego); }

std::vector<ObservedObject> SumoWorld::AllAgents() const { return impl_->AllAgents(); }

void SumoWorld::ShowPlan(const std::vector<Stage>& stages, const std::vector<State>& predicted) {
  if (impl_->gui) impl_->gui->Plan(stages, predicted);
}

std::vector<std::string> SumoWorld::EgoCollisions() const { return impl_->collisions; }

std::string SumoWorld::EgoLane() const {
  if (impl_->ego_gone) return "";
  return libsumo::Vehicle::getLaneID(kEgoId);
}

bool SumoWorld::EgoOnNetwork() const { return !impl_->ego_gone && !impl_->sumo_ego->off_network(); }

char SumoWorld::LinkSignal(const std::string& internal_lane) const {
  Impl& m = *impl_;
  if (!m.signal_links_read) {
    for (const std::string& tls : libsumo::TrafficLight::getIDList()) {
      const std::vector<std::vector<libsumo::TraCILink>> links = libsumo::TrafficLight::getControlledLinks(tls);
      for (size_t i = 0; i < links.size(); ++i) {
        for (const libsumo::TraCILink& l : links[i]) m.signal_links.emplace(l.viaLane, std::make_pair(tls, int(i)));
      }
    }
    m.signal_links_read = true;
  }
  const auto it = m.signal_links.find(internal_lane);
  if (it == m.signal_links.end()) return '\0';
  const std::string state = libsumo::TrafficLight::getRedYellowGreenState(it->second.first);
  return it->second.second < static_cast<int>(state.size()) ? state[it->second.second] : '\0';
}

}  // namespace clearance::sim
