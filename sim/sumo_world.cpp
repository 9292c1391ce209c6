#include "sumo_world.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <libsumo/libsumo.h>

#include "input_error.h"
#include "metrics.h"

namespace clearance::sim {
namespace {

namespace fs = std::filesystem;

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kEgo = "ego";

// Class defaults for agents whose length/width the scenario leaves at 0 [m].
struct Size {
  double length, width;
};
Size DefaultSize(AgentKind kind) {
  switch (kind) {
    case AgentKind::kStandingPedestrian:
    case AgentKind::kWalkingPedestrian: return {0.5, 0.6};
    case AgentKind::kCyclist: return {1.6, 0.65};
    case AgentKind::kCar:
    case AgentKind::kParkedCar: return {4.5, 1.8};
  }
  return {1.0, 1.0};
}

// The `lefthand` attribute of the net's root element (libsumo has no getter).
bool ReadLefthand(const std::string& net_file) {
  std::ifstream in(net_file);
  std::string chunk, text;
  while (std::getline(in, chunk)) {
    text += chunk + '\n';
    const size_t open = text.find("<net ");
    if (open == std::string::npos) continue;
    const size_t close = text.find('>', open);
    if (close == std::string::npos) continue;
    const std::string tag = text.substr(open, close - open);
    return tag.find("lefthand=\"true\"") != std::string::npos ||
           tag.find("lefthand=\"1\"") != std::string::npos;
  }
  return false;
}

Polyline ToPolyline(const libsumo::TraCIPositionVector& v) {
  Polyline out;
  for (const libsumo::TraCIPosition& p : v.value) out.emplace_back(p.x, p.y);
  return out;
}

int LaneIndexFromId(const std::string& lane) {
  const size_t u = lane.rfind('_');
  return u == std::string::npos ? 0 : std::atoi(lane.c_str() + u + 1);
}

// Reads all of SUMO's message text from the error log written by --error-log.
std::string ReadLog(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  for (char& c : text) {
    if (c == '\n') c = ';';
  }
  return text;
}

std::vector<std::string> CommonOptions(const std::string& map, unsigned seed, const SumoWorldSettings& st,
                                       const fs::path& error_log) {
  return {"sumo",
          "--net-file", map,
          "--step-length", fmt::format("{}", st.step_length),
          "--seed", std::to_string(seed),
          "--no-step-log", "true",
          "--no-warnings", "true",
          "--error-log", error_log.string(),
          "--pedestrian.model", st.pedestrian_model,
          "--collision.action", "warn",
          "--collision.check-junctions", "true",
          "--time-to-teleport", "-1"};
}

}  // namespace

void SumoWorldSettings::Validate(const std::string& where) const {
  if (!(step_length > 0.0) || !std::isfinite(step_length)) {
    throw InputError(fmt::format("{}.step_length: must be > 0, got {}", where, step_length));
  }
  if (!(perception_range > 0.0) || !std::isfinite(perception_range)) {
    throw InputError(fmt::format("{}.perception_range: must be > 0, got {}", where, perception_range));
  }
  if (warmup_steps < 1) throw InputError(fmt::format("{}.warmup_steps: must be >= 1", where));
  if (pedestrian_model != "striping" && pedestrian_model != "nonInteracting") {
    throw InputError(fmt::format("{}.pedestrian_model: 'striping' or 'nonInteracting', got '{}'", where,
                                 pedestrian_model));
  }
}

double PolylineLength(const Polyline& line) {
  double s = 0.0;
  for (size_t i = 1; i < line.size(); ++i) s += (line[i] - line[i - 1]).norm();
  return s;
}

PolylinePoint PointAlong(const Polyline& line, double s) {
  PolylinePoint out;
  if (line.empty()) return out;
  if (line.size() == 1) {
    out.point = line[0];
    return out;
  }
  s = std::max(0.0, s);
  for (size_t i = 1; i < line.size(); ++i) {
    const Point d = line[i] - line[i - 1];
    const double len = d.norm();
    if (len <= 0.0) continue;
    out.heading = std::atan2(d.y(), d.x());
    if (s <= len || i + 1 == line.size()) {
      out.point = line[i - 1] + d * (std::min(s, len) / len);
      return out;
    }
    s -= len;
  }
  out.point = line.back();
  return out;
}

double HeadingFromSumoAngle(double angle_deg) { return kPi / 2.0 - angle_deg * kPi / 180.0; }

double SumoAngleFromHeading(double heading) {
  double a = 90.0 - heading * 180.0 / kPi;
  a = std::fmod(a, 360.0);
  if (a < 0.0) a += 360.0;
  return a;
}

struct SumoWorld::Impl {
  const Scenario& scenario;
  SumoWorldSettings settings;
  EgoFootprint ego;
  std::string file;  // scenario source, for messages
  fs::path tmp;
  RoadModel road;
  std::map<std::string, std::set<std::string>> allowed;  // lane → vClasses ("all" if unrestricted)
  std::map<std::string, double> lane_length;             // lane → SUMO's length [m]
  State ego_start = State::Zero();
  double ego_start_speed = 0.0;
  State commanded = State::Zero();
  double commanded_speed = 0.0;
  bool have_command = false;
  double t0 = 0.0;
  bool running = false;
  bool ego_gone = false;

  struct Standing {
    std::string id, edge;
    Point centre;
    double heading;
  };
  std::vector<Standing> standing;
  std::set<std::string> static_ids;
  mutable std::map<std::string, Size> person_size;
  std::vector<std::string> collisions;

  Impl(const Scenario& s, const SumoWorldSettings& st, const EgoFootprint& e)
      : scenario(s), settings(st), ego(e), file(s.source.empty() ? "scenario" : s.source) {}

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
    throw InputError(fmt::format("{}: {}: {}", file, where, what));
  }

  void Start(std::vector<std::string> args) {
    const fs::path log = tmp / "sumo_errors.log";
    try {
      libsumo::Simulation::start(args);
      running = true;
    } catch (const std::exception& e) {
      const std::string detail = ReadLog(log);
      throw InputError(fmt::format("{}: map '{}': SUMO refused the configuration: {}", file, scenario.map,
                                   detail.empty() ? std::string(e.what()) : detail));
    }
  }

  void Close() {
    if (running) {
      try {
        libsumo::Simulation::close();
      } catch (...) {
      }
      running = false;
    }
  }

  void BuildRoadModel() {
    road = RoadModel{};
    road.lefthand = ReadLefthand(scenario.map);
    for (const std::string& id : libsumo::Lane::getIDList()) {
      LaneGeometry g;
      g.id = id;
      g.edge = libsumo::Lane::getEdgeID(id);
      g.index = LaneIndexFromId(id);
      g.shape = ToPolyline(libsumo::Lane::getShape(id));
      g.width = libsumo::Lane::getWidth(id);
      g.speed_limit = libsumo::Lane::getMaxSpeed(id);
      g.internal = !id.empty() && id[0] == ':';
      std::set<std::string> classes;
      for (const std::string& c : libsumo::Lane::getAllowed(id)) classes.insert(c);
      if (classes.empty()) classes.insert("all");
      g.sidewalk = classes == std::set<std::string>{"pedestrian"};
      g.bike_lane = classes == std::set<std::string>{"bicycle"};
      g.allows_cars = classes.count("all") > 0 || classes.count("passenger") > 0;
      for (const libsumo::TraCIConnection& c : libsumo::Lane::getLinks(id)) {
        g.successors.push_back(c.approachedLane);
        g.via.push_back(c.approachedInternal);
      }
      allowed[id] = classes;
      lane_length[id] = libsumo::Lane::getLength(id);
      road.lanes[id] = std::move(g);
    }
    for (const std::string& edge : libsumo::Edge::getIDList()) {
      const int n = libsumo::Edge::getLaneNumber(edge);
      std::vector<std::string>& lanes = road.edge_lanes[edge];
      for (int i = 0; i < n; ++i) lanes.push_back(fmt::format("{}_{}", edge, i));
    }
    for (const std::string& j : libsumo::Junction::getIDList()) {
      road.junctions[j] = ToPolyline(libsumo::Junction::getShape(j));
    }
  }

  bool Allows(const std::string& lane, const std::string& vclass) const {
    const auto it = allowed.find(lane);
    if (it == allowed.end()) return false;
    return it->second.count("all") > 0 || it->second.count(vclass) > 0;
  }

  // The lowest-index lane of `edge` open to `vclass`, "" if none.
  std::string LaneFor(const std::string& edge, const std::string& vclass) const {
    const auto it = road.edge_lanes.find(edge);
    if (it == road.edge_lanes.end()) return "";
    for (const std::string& l : it->second) {
      if (Allows(l, vclass)) return l;
    }
    return "";
  }

  void CheckEdge(const std::string& edge, const std::string& where, const std::string& vclass) const {
    if (!road.edge_lanes.count(edge) || (!edge.empty() && edge[0] == ':')) {
      Fail(where, fmt::format("edge '{}' is not in map '{}'", edge, scenario.map));
    }
    if (LaneFor(edge, vclass).empty()) Fail(where, fmt::format("edge '{}' has no lane open to {}", edge, vclass));
  }

  void CheckRoute(const std::vector<std::string>& route, const std::string& where, const std::string& vclass) const {
    for (size_t i = 0; i < route.size(); ++i) {
      CheckEdge(route[i], fmt::format("{}[{}]", where, i), vclass);
      if (i == 0 || vclass == "pedestrian") continue;
      bool connected = false;
      for (const std::string& l : road.edge_lanes.at(route[i - 1])) {
        if (!Allows(l, vclass)) continue;
        for (const std::string& next : road.lanes.at(l).successors) {
          const auto it = road.lanes.find(next);
          connected = connected || (it != road.lanes.end() && it->second.edge == route[i] && Allows(next, vclass));
        }
      }
      if (!connected) {
        Fail(fmt::format("{}[{}]", where, i),
             fmt::format("edge '{}' does not follow '{}' in map '{}' (no connection for {})", route[i],
                         route[i - 1], scenario.map, vclass));
      }
    }
  }

  const LaneGeometry& CheckLanePosition(const LanePosition& at, const std::string& where) const {
    const auto it = road.lanes.find(at.lane);
    if (it == road.lanes.end()) Fail(where + ".lane", fmt::format("lane '{}' is not in map '{}'", at.lane, scenario.map));
    const double len = lane_length.at(at.lane);
    if (at.pos > len) Fail(where + ".pos", fmt::format("{} m is beyond the end of lane '{}' ({} m long)", at.pos, at.lane, len));
    return it->second;
  }

  // Centre and heading of a spot given as lane, position and offset (+ left).
  PolylinePoint Spot(const LanePosition& at, const LaneGeometry& lane) const {
    PolylinePoint p = PointAlong(lane.shape, at.pos);
    p.point += at.offset * Point(-std::sin(p.heading), std::cos(p.heading));
    return p;
  }

  // Parking areas with one explicit space per parked car, the cars and their types. A parked
  // car's navigation angle comes out as 180° minus its space's `angle` (SUMO 1.15, checked on
  // east-, west- and northbound lanes of both traffic sides), its position as the space's x, y.
  void WriteParkedCars(const fs::path& path) const {
    std::ofstream out(path);
    out << "<additional>\n";
    for (size_t i = 0; i < scenario.agents.size(); ++i) {
      const AgentConfig& a = scenario.agents[i];
      if (a.kind != AgentKind::kParkedCar) continue;
      const std::string where = fmt::format("agents[{}].at", i);
      const LaneGeometry& lane = CheckLanePosition(a.at, where);
      const std::string park_lane = LaneFor(lane.edge, "passenger");
      if (park_lane.empty() || lane.internal) {
        Fail(where + ".lane", fmt::format("edge '{}' has no car lane to park from", lane.edge));
      }
      const Size sz = DefaultSize(a.kind);
      const double L = a.length > 0 ? a.length : sz.length, W = a.width > 0 ? a.width : sz.width;
      const PolylinePoint spot = Spot(a.at, lane);
      const double heading = spot.heading + a.heading_offset_deg * kPi / 180.0;
      const Point front = spot.point + 0.5 * L * Point(std::cos(heading), std::sin(heading));
      const double len = lane_length.at(park_lane);
      const double p = std::clamp(a.at.pos, 1.0, std::max(1.0, len - 1.0));
      out << fmt::format("  <vType id=\"type_{0}\" vClass=\"passenger\" length=\"{1}\" width=\"{2}\"/>\n", a.id, L, W);
      out << fmt::format("  <parkingArea id=\"park_{0}\" lane=\"{1}\" startPos=\"{2}\" endPos=\"{3}\" roadsideCapacity=\"0\">\n",
                         a.id, park_lane, p - 0.5, p + 0.5);
      out << fmt::format("    <space x=\"{:.6f}\" y=\"{:.6f}\" angle=\"{:.6f}\" length=\"{}\" width=\"{}\"/>\n",
                         front.x(), front.y(), std::fmod(540.0 - SumoAngleFromHeading(heading), 360.0), L, W);
      out << "  </parkingArea>\n";
      out << fmt::format("  <vehicle id=\"{0}\" type=\"type_{0}\" depart=\"0\" departLane=\"{1}\" departPos=\"{2}\">\n",
                         a.id, LaneIndexFromId(park_lane), p + 0.5);
      out << fmt::format("    <route edges=\"{}\"/>\n", lane.edge);
      out << fmt::format("    <stop parkingArea=\"park_{}\" parking=\"true\" duration=\"1000000\"/>\n", a.id);
      out << "  </vehicle>\n";
    }
    out << "</additional>\n";
    if (!out) throw std::runtime_error(fmt::format("cannot write {}", path.string()));
  }

  std::string NewType(const std::string& base, const std::string& id, double length, double width, double speed) {
    const std::string type = "type_" + id;
    libsumo::VehicleType::copy(base, type);
    libsumo::VehicleType::setLength(type, length);
    libsumo::VehicleType::setWidth(type, width);
    if (speed > 0.0) libsumo::VehicleType::setMaxSpeed(type, speed);
    return type;
  }

  void CheckDepartPos(const AgentConfig& a, const std::string& where, const std::string& vclass) const {
    const double len = lane_length.at(LaneFor(a.route.front(), vclass));
    if (a.depart_pos > len) {
      Fail(where + ".depart_pos", fmt::format("{} m is beyond the end of edge '{}' ({} m long)", a.depart_pos,
                                              a.route.front(), len));
    }
  }

  void AddAgents(double depart_offset) {
    for (size_t i = 0; i < scenario.agents.size(); ++i) {
      const AgentConfig& a = scenario.agents[i];
      const std::string where = fmt::format("agents[{}]", i);
      const Size sz = DefaultSize(a.kind);
      const double L = a.length > 0 ? a.length : sz.length, W = a.width > 0 ? a.width : sz.width;
      try {
        switch (a.kind) {
          case AgentKind::kParkedCar:
            static_ids.insert(a.id);
            break;
          case AgentKind::kStandingPedestrian: {
            const LaneGeometry& lane = CheckLanePosition(a.at, where + ".at");
            const std::string walk = LaneFor(lane.edge, "pedestrian");
            if (walk.empty()) Fail(where + ".at.lane", fmt::format("edge '{}' has no sidewalk to start from", lane.edge));
            const PolylinePoint spot = Spot(a.at, lane);
            const std::string type = NewType("DEFAULT_PEDTYPE", a.id, L, W, 0.0);
            const double len = lane_length.at(walk);
            libsumo::Person::add(a.id, lane.edge, std::clamp(a.at.pos, 0.0, len), libsumo::DEPARTFLAG_NOW, type);
            libsumo::Person::appendWaitingStage(a.id, 1e7, "standing");
            standing.push_back({a.id, lane.edge, spot.point, spot.heading});
            static_ids.insert(a.id);
            person_size[a.id] = {L, W};
            break;
          }
          case AgentKind::kWalkingPedestrian: {
            CheckRoute(a.route, where + ".route", "pedestrian");
            CheckDepartPos(a, where, "pedestrian");
            const std::string type = NewType("DEFAULT_PEDTYPE", a.id, L, W, a.speed);
            const std::string last = LaneFor(a.route.back(), "pedestrian");
            const double arrival = a.arrival_pos >= 0 ? a.arrival_pos : lane_length.at(last);
            libsumo::Person::add(a.id, a.route.front(), a.depart_pos, a.depart + depart_offset, type);
            libsumo::Person::appendWalkingStage(a.id, a.route, arrival, -1, a.speed > 0 ? a.speed : -1);
            person_size[a.id] = {L, W};
            break;
          }
          case AgentKind::kCyclist:
          case AgentKind::kCar: {
            const bool bike = a.kind == AgentKind::kCyclist;
            CheckRoute(a.route, where + ".route", bike ? "bicycle" : "passenger");
            CheckDepartPos(a, where, bike ? "bicycle" : "passenger");
            const std::string type = NewType(bike ? "DEFAULT_BIKETYPE" : "DEFAULT_VEHTYPE", a.id, L, W, a.speed);
            libsumo::Route::add("route_" + a.id, a.route);
            libsumo::Vehicle::add(a.id, "route_" + a.id, type, fmt::format("{}", a.depart + depart_offset), "best",
                                  fmt::format("{}", a.depart_pos), "max");
            break;
          }
        }
      } catch (const libsumo::TraCIException& e) {
        Fail(where, fmt::format("SUMO refused agent '{}': {}", a.id, e.what()));
      }
    }
  }

  void PlaceStanding() {
    for (const Standing& s : standing) {
      libsumo::Person::moveToXY(s.id, s.edge, s.centre.x(), s.centre.y(), SumoAngleFromHeading(s.heading), 2);
    }
  }

  void MoveEgo() {
    const Point front = commanded.head<2>() + ego.front() * Point(std::cos(commanded(kTheta)), std::sin(commanded(kTheta)));
    libsumo::Vehicle::moveToXY(kEgo, "", -1, front.x(), front.y(), SumoAngleFromHeading(commanded(kTheta)), 2,
                               settings.perception_range);
    libsumo::Vehicle::setSpeed(kEgo, commanded_speed);
  }

  void StepSumo() {
    PlaceStanding();
    libsumo::Simulation::step();
  }

  void StartEgo() {
    const EgoConfig& e = scenario.ego;
    CheckRoute(e.route, "ego.route", "passenger");
    const std::string lane_id = LaneFor(e.route.front(), "passenger");
    const LaneGeometry& lane = road.lanes.at(lane_id);
    const double len = lane_length.at(lane_id);
    if (e.start_pos + ego.front() > len) {
      Fail("ego.start_pos", fmt::format("{} m plus the ego's front ({} m) is beyond the end of lane '{}' ({} m)",
                                        e.start_pos, ego.front(), lane_id, len));
    }
    const PolylinePoint p = Spot(LanePosition{lane_id, e.start_pos, e.start_offset}, lane);
    ego_start << p.point.x(), p.point.y(), p.heading, 0.0, 0.0;
    ego_start_speed = e.start_speed;

    libsumo::VehicleType::copy("DEFAULT_VEHTYPE", "ego_type");
    libsumo::VehicleType::setLength("ego_type", ego.length);
    libsumo::VehicleType::setWidth("ego_type", ego.width);
    libsumo::VehicleType::setVehicleClass("ego_type", "passenger");
    libsumo::VehicleType::setMaxSpeed("ego_type", 50.0);
    try {
      libsumo::Route::add("ego_route", e.route);
      libsumo::Vehicle::add(kEgo, "ego_route", "ego_type", "now", std::to_string(lane.index),
                            fmt::format("{}", e.start_pos + ego.front()), fmt::format("{}", e.start_speed));
      libsumo::Vehicle::setSpeedMode(kEgo, 0);
      libsumo::Vehicle::setLaneChangeMode(kEgo, 0);
    } catch (const libsumo::TraCIException& ex) {
      Fail("ego", fmt::format("SUMO refused the ego: {}", ex.what()));
    }
    commanded = ego_start;
    commanded_speed = e.start_speed;
    // The insertion step, then the first placement at the exact start pose.
    StepSumo();
    MoveEgo();
    StepSumo();
    if (libsumo::Vehicle::getLaneID(kEgo).empty()) {
      Fail("ego.start_offset", fmt::format("the ego starts off the network at ({:.2f}, {:.2f})", ego_start(kX),
                                           ego_start(kY)));
    }
    t0 = libsumo::Simulation::getTime();
  }
};

SumoWorld::SumoWorld(const Scenario& scenario, unsigned seed, const EgoFootprint& ego,
                     const SumoWorldSettings& settings)
    : impl_(std::make_unique<Impl>(scenario, settings, ego)) {
  settings.Validate("sumo_world");
  if (!std::getenv("SUMO_HOME")) setenv("SUMO_HOME", "/usr/share/sumo", 0);
  Impl& m = *impl_;
  std::string tmpl = (fs::temp_directory_path() / "clearance-sumo-XXXXXX").string();
  if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary directory for SUMO");
  m.tmp = tmpl;
  try {
    // First pass: the net alone, to read the road model and place parked cars exactly.
    m.Start(CommonOptions(scenario.map, seed, settings, m.tmp / "sumo_errors.log"));
    m.BuildRoadModel();
    m.Close();
    const fs::path parked = m.tmp / "parked_cars.add.xml";
    m.WriteParkedCars(parked);
    std::vector<std::string> args = CommonOptions(scenario.map, seed, settings, m.tmp / "sumo_errors.log");
    args.insert(args.end(), {"--additional-files", parked.string()});
    m.Start(args);
    const double depart_offset = (settings.warmup_steps + 2) * settings.step_length;
    m.AddAgents(depart_offset);
    for (int i = 0; i < settings.warmup_steps; ++i) m.StepSumo();
    m.StartEgo();
  } catch (...) {
    m.Close();
    std::error_code ec;
    fs::remove_all(m.tmp, ec);
    throw;
  }
}

SumoWorld::~SumoWorld() {
  impl_->Close();
  std::error_code ec;
  fs::remove_all(impl_->tmp, ec);
}

const RoadModel& SumoWorld::road() const { return impl_->road; }
double SumoWorld::time() const { return libsumo::Simulation::getTime() - impl_->t0; }
const State& SumoWorld::ego_start() const { return impl_->ego_start; }
double SumoWorld::ego_start_speed() const { return impl_->ego_start_speed; }

void SumoWorld::CommandEgo(const State& next, double speed) {
  impl_->commanded = next;
  impl_->commanded_speed = speed;
  impl_->have_command = true;
}

void SumoWorld::Step() {
  Impl& m = *impl_;
  if (m.ego_gone) throw std::runtime_error("SumoWorld::Step: the ego has left the simulation");
  if (m.have_command) m.MoveEgo();
  m.StepSumo();
  for (const std::string& id : libsumo::Simulation::getArrivedIDList()) m.ego_gone = m.ego_gone || id == kEgo;

  std::set<std::string> hits;
  for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions()) {
    if (c.collider == kEgo) hits.insert(c.victim);
    if (c.victim == kEgo) hits.insert(c.collider);
  }
  const OrientedBox ego_box = m.ego.At(m.commanded(kX), m.commanded(kY), m.commanded(kTheta));
  for (const TrackedObject& o : Perceive(m.commanded, Horizon{0, m.settings.step_length})) {
    if (BoxesIntersect(ego_box, o.box)) hits.insert(o.id);
  }
  m.collisions.assign(hits.begin(), hits.end());
}

std::vector<TrackedObject> SumoWorld::Perceive(const State& ego, const Horizon& horizon) const {
  const Impl& m = *impl_;
  const Point ego_xy = ego.head<2>();
  std::vector<TrackedObject> out;

  auto finish = [&](TrackedObject o) {
    if ((Point(o.box.x, o.box.y) - ego_xy).norm() > m.settings.perception_range) return;
    o.prediction.resize(horizon.N + 1);
    for (int k = 0; k <= horizon.N; ++k) {
      OrientedBox b = o.box;
      b.x += o.velocity.x() * k * horizon.Ts;
      b.y += o.velocity.y() * k * horizon.Ts;
      o.prediction[k] = b;
    }
    out.push_back(std::move(o));
  };

  for (const std::string& id : libsumo::Vehicle::getIDList()) {
    if (id == kEgo) continue;
    TrackedObject o;
    o.id = id;
    const libsumo::TraCIPosition front = libsumo::Vehicle::getPosition(id);
    const double heading = HeadingFromSumoAngle(libsumo::Vehicle::getAngle(id));
    const Point dir(std::cos(heading), std::sin(heading));
    o.box.length = libsumo::Vehicle::getLength(id);
    o.box.width = libsumo::Vehicle::getWidth(id);
    o.box.heading = heading;
    const Point centre = Point(front.x, front.y) - 0.5 * o.box.length * dir;
    o.box.x = centre.x();
    o.box.y = centre.y();
    const bool parked = (libsumo::Vehicle::getStopState(id) & 2) != 0 || m.static_ids.count(id) > 0;
    o.is_static = parked;
    o.object_class = parked ? ObjectClass::kStatic
                     : libsumo::Vehicle::getVehicleClass(id) == "bicycle" ? ObjectClass::kCyclist
                                                                         : ObjectClass::kCar;
    o.velocity = parked ? Point::Zero() : Point(libsumo::Vehicle::getSpeed(id) * dir);
    o.lane = libsumo::Vehicle::getLaneID(id);
    finish(std::move(o));
  }
  for (const std::string& id : libsumo::Person::getIDList()) {
    TrackedObject o;
    o.id = id;
    o.object_class = ObjectClass::kPedestrian;
    const libsumo::TraCIPosition p = libsumo::Person::getPosition(id);
    const double heading = HeadingFromSumoAngle(libsumo::Person::getAngle(id));
    auto size = m.person_size.find(id);
    if (size == m.person_size.end()) {
      size = m.person_size.emplace(id, Size{libsumo::Person::getLength(id), libsumo::Person::getWidth(id)}).first;
    }
    o.box = {p.x, p.y, heading, size->second.length, size->second.width};
    o.is_static = m.static_ids.count(id) > 0;
    o.velocity = o.is_static ? Point::Zero()
                             : Point(libsumo::Person::getSpeed(id) * Point(std::cos(heading), std::sin(heading)));
    o.lane = libsumo::Person::getLaneID(id);
    finish(std::move(o));
  }
  std::sort(out.begin(), out.end(), [](const TrackedObject& a, const TrackedObject& b) { return a.id < b.id; });
  return out;
}

std::vector<std::string> SumoWorld::EgoCollisions() const { return impl_->collisions; }

std::string SumoWorld::EgoLane() const {
  if (impl_->ego_gone) return "";
  return libsumo::Vehicle::getLaneID(kEgo);
}

}  // namespace clearance::sim
