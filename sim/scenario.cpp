#include "scenario.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "input_error.h"
#include "solvers/solver.h"

namespace clearance::sim {
namespace {

namespace fs = std::filesystem;

constexpr int kFormatVersion = 1;

void RequireFinite(double v, const std::string& where) {
  if (!std::isfinite(v)) throw InputError(fmt::format("{}: must be finite, got {}", where, v));
}
void RequirePositive(double v, const std::string& where) {
  RequireFinite(v, where);
  if (v <= 0.0) throw InputError(fmt::format("{}: must be > 0, got {}", where, v));
}
void RequireNonNegative(double v, const std::string& where) {
  RequireFinite(v, where);
  if (v < 0.0) throw InputError(fmt::format("{}: must be >= 0, got {}", where, v));
}

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// Reads one YAML mapping strictly: every key must be consumed, or Finish() reports it.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, const std::string& file)
      : node_(node), path_(std::move(path)), file_(file) {
    if (!node_.IsMap()) Fail(path_.empty() ? "(top level)" : path_, "expected a mapping");
  }

  bool Has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  YAML::Node Take(const std::string& key) {
    used_.insert(key);
    return node_[key];
  }

  template <class T>
  void Get(const std::string& key, T* value) {
    const YAML::Node n = Take(key);
    if (n) *value = Convert<T>(n, Join(path_, key));
  }

  template <class T>
  void Require(const std::string& key, T* value) {
    if (!Has(key)) Fail(Join(path_, key), "required key is missing");
    Get(key, value);
  }

  void GetStrings(const std::string& key, std::vector<std::string>* value) {
    const YAML::Node n = Take(key);
    if (!n) return;
    const std::string where = Join(path_, key);
    if (!n.IsSequence()) Fail(where, "expected a list of strings", n);
    value->clear();
    for (size_t i = 0; i < n.size(); ++i) {
      value->push_back(Convert<std::string>(n[i], fmt::format("{}[{}]", where, i)));
    }
  }

  void Finish() const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.as<std::string>();
      if (!used_.count(key)) Fail(Join(path_, key), "unknown key", kv.first);
    }
  }

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  [[noreturn]] void Fail(const std::string& where, const std::string& what,
                         const YAML::Node& at = YAML::Node()) const {
    std::string line;
    if (at.IsDefined() && at.Mark().line >= 0) line = fmt::format(" (line {})", at.Mark().line + 1);
    throw InputError(fmt::format("{}: {}: {}{}", file_, where, what, line));
  }

 private:
  template <class T>
  T Convert(const YAML::Node& n, const std::string& where) const {
    if (!n.IsScalar()) Fail(where, "expected a scalar", n);
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      const char* type = std::is_same_v<T, bool>             ? "true or false"
                         : std::is_same_v<T, std::string>    ? "a string"
                         : std::is_floating_point_v<T>       ? "a number"
                                                             : "an integer";
      Fail(where, fmt::format("expected {}, got '{}'", type, n.Scalar()), n);
    }
  }

  YAML::Node node_;
  std::string path_;
  const std::string& file_;
  std::set<std::string> used_;
};

AgentKind AgentKindFromString(const std::string& s, const MapReader& r, const std::string& where) {
  for (AgentKind k : {AgentKind::kStandingPedestrian, AgentKind::kWalkingPedestrian, AgentKind::kCyclist,
                      AgentKind::kCar, AgentKind::kParkedCar}) {
    if (s == ToString(k)) return k;
  }
  r.Fail(where, fmt::format("unknown agent type '{}' (standing_pedestrian, walking_pedestrian, "
                            "cyclist, car, parked_car)", s));
}

bool IsMoving(AgentKind k) {
  return k == AgentKind::kWalkingPedestrian || k == AgentKind::kCyclist || k == AgentKind::kCar;
}

void ReadLanePosition(const YAML::Node& n, const std::string& path, const std::string& file, LanePosition* p) {
  MapReader r(n, path, file);
  r.Require("lane", &p->lane);
  r.Require("pos", &p->pos);
  r.Get("offset", &p->offset);
  r.Finish();
}

void ReadAgent(const YAML::Node& n, const std::string& path, const std::string& file, AgentConfig* a) {
  MapReader r(n, path, file);
  r.Require("id", &a->id);
  std::string type;
  r.Require("type", &type);
  a->kind = AgentKindFromString(type, r, Join(path, "type"));
  if (IsMoving(a->kind)) {
    if (!r.Has("route")) r.Fail(Join(path, "route"), "required key is missing");
    r.GetStrings("route", &a->route);
    r.Get("depart", &a->depart);
    r.Get("depart_pos", &a->depart_pos);
    r.Get("speed", &a->speed);
    if (a->kind == AgentKind::kWalkingPedestrian) r.Get("arrival_pos", &a->arrival_pos);
  } else {
    if (!r.Has("at")) r.Fail(Join(path, "at"), "required key is missing");
    ReadLanePosition(r.Take("at"), Join(path, "at"), file, &a->at);
    if (a->kind == AgentKind::kParkedCar) r.Get("heading_offset_deg", &a->heading_offset_deg);
  }
  r.Get("length", &a->length);
  r.Get("width", &a->width);
  r.Finish();
}

void ReadEgo(const YAML::Node& n, const std::string& file, EgoConfig* e) {
  MapReader r(n, "ego", file);
  if (!r.Has("route")) r.Fail("ego.route", "required key is missing");
  r.GetStrings("route", &e->route);
  r.Get("start_pos", &e->start_pos);
  r.Get("start_offset", &e->start_offset);
  r.Get("start_speed", &e->start_speed);
  r.Get("target_speed", &e->target_speed);
  r.Finish();
}

// Every numeric planner setting, by its scenario key (read and written from this one table).
const std::pair<const char*, double PlannerSettings::*> kPlannerFields[] = {
    {"max_accel", &PlannerSettings::max_accel},
    {"max_decel", &PlannerSettings::max_decel},
    {"emergency_decel", &PlannerSettings::emergency_decel},
    {"max_lateral_accel", &PlannerSettings::max_lateral_accel},
    {"oncoming_reach", &PlannerSettings::oncoming_reach},
    {"object_margin", &PlannerSettings::object_margin},
    {"reach_free_distance", &PlannerSettings::reach_free_distance},
    {"junction_tube", &PlannerSettings::junction_tube},
    {"junction_taper", &PlannerSettings::junction_taper},
    {"static_obstacle_clearance", &PlannerSettings::static_obstacle_clearance},
    {"max_reference_shift", &PlannerSettings::max_reference_shift},
    {"shift_ramp_time", &PlannerSettings::shift_ramp_time},
    {"min_shift_ramp", &PlannerSettings::min_shift_ramp},
    {"static_lookahead", &PlannerSettings::static_lookahead},
    {"time_gap", &PlannerSettings::time_gap},
    {"standstill_gap", &PlannerSettings::standstill_gap},
    {"pedestrian_gap", &PlannerSettings::pedestrian_gap},
    {"corridor_margin", &PlannerSettings::corridor_margin},
};
const std::pair<const char*, double RoutePathSettings::*> kPathFields[] = {
    {"spacing", &RoutePathSettings::spacing},
    {"smoothing_length", &RoutePathSettings::smoothing_length},
    {"max_curvature", &RoutePathSettings::max_curvature},
    {"extension", &RoutePathSettings::extension},
    {"probe", &RoutePathSettings::probe},
};

void ReadPlanner(const YAML::Node& n, const std::string& file, PlannerSettings* p) {
  MapReader r(n, "planner", file);
  for (const auto& [key, member] : kPlannerFields) r.Get(key, &(p->*member));
  r.Get("allow_bike_lane", &p->allow_bike_lane);
  if (r.Has("path")) {
    MapReader q(r.Take("path"), "planner.path", file);
    for (const auto& [key, member] : kPathFields) q.Get(key, &(p->path.*member));
    q.Finish();
  }
  r.Finish();
}

void ReadController(const YAML::Node& n, const std::string& file, ControllerConfig* c) {
  MapReader r(n, "controller", file);
  r.Get("solver", &c->solver);
  r.Get("max_iterations", &c->max_iterations);
  if (r.Has("biasing")) {
    MapReader b(r.Take("biasing"), "controller.biasing", file);
    b.Get("enabled", &c->biasing.enabled);
    b.Get("alpha", &c->biasing.alpha);
    b.Get("s_target", &c->biasing.s_target);
    b.Finish();
  }
  if (r.Has("weights")) {
    MapReader w(r.Take("weights"), "controller.weights", file);
    Weights& W = c->weights;
    w.Get("q_lat", &W.q_lat);
    w.Get("q_heading", &W.q_heading);
    w.Get("q_curvature", &W.q_curvature);
    w.Get("r_input", &W.r_input);
    w.Get("p_lat", &W.p_lat);
    w.Get("p_heading", &W.p_heading);
    w.Get("p_curvature", &W.p_curvature);
    w.Get("slack_linear", &W.slack_linear);
    w.Get("slack_quadratic", &W.slack_quadratic);
    w.Finish();
  }
  if (r.Has("vehicle")) {
    MapReader v(r.Take("vehicle"), "controller.vehicle", file);
    VehicleLimits& V = c->vehicle;
    v.Get("tau", &V.tau);
    v.Get("kappa_min", &V.kappa_min);
    v.Get("kappa_max", &V.kappa_max);
    v.Get("u_min", &V.u_min);
    v.Get("u_max", &V.u_max);
    v.Finish();
  }
  if (r.Has("safety")) {
    MapReader s(r.Take("safety"), "controller.safety", file);
    for (ObjectClass oc : kObjectClasses) {
      const std::string key = ToString(oc);
      if (!s.Has(key)) continue;
      MapReader f(s.Take(key), "controller.safety." + key, file);
      f.Get("a", &c->safety.For(oc).a);
      f.Get("b", &c->safety.For(oc).b);
      f.Finish();
    }
    if (s.Has("longitudinal")) {
      MapReader f(s.Take("longitudinal"), "controller.safety.longitudinal", file);
      f.Get("a", &c->safety.longitudinal.a);
      f.Get("b", &c->safety.longitudinal.b);
      f.Finish();
    }
    s.Finish();
  }
  r.Finish();
}

// Shortest text that reads back to the same double.
std::string Num(double v) { return fmt::format("{}", v); }

void EmitLanePosition(YAML::Emitter& out, const LanePosition& p) {
  out << YAML::Key << "at" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "lane" << YAML::Value << p.lane;
  out << YAML::Key << "pos" << YAML::Value << Num(p.pos);
  out << YAML::Key << "offset" << YAML::Value << Num(p.offset);
  out << YAML::EndMap;
}

void EmitStrings(YAML::Emitter& out, const std::vector<std::string>& v) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const std::string& s : v) out << s;
  out << YAML::EndSeq;
}

}  // namespace

const char* ToString(AgentKind kind) {
  switch (kind) {
    case AgentKind::kStandingPedestrian: return "standing_pedestrian";
    case AgentKind::kWalkingPedestrian: return "walking_pedestrian";
    case AgentKind::kCyclist: return "cyclist";
    case AgentKind::kCar: return "car";
    case AgentKind::kParkedCar: return "parked_car";
  }
  return "?";
}

void LanePosition::Validate(const std::string& where) const {
  if (lane.empty()) throw InputError(where + ".lane: must not be empty");
  RequireNonNegative(pos, where + ".pos");
  RequireFinite(offset, where + ".offset");
}

void AgentConfig::Validate(const std::string& where) const {
  if (id.empty()) throw InputError(where + ".id: must not be empty");
  if (id == "ego") throw InputError(where + ".id: 'ego' is reserved for the ego vehicle");
  if (IsMoving(kind)) {
    if (route.empty()) throw InputError(where + ".route: must name at least one edge");
    RequireNonNegative(depart, where + ".depart");
    RequireNonNegative(depart_pos, where + ".depart_pos");
    RequireNonNegative(speed, where + ".speed");
    RequireFinite(arrival_pos, where + ".arrival_pos");
  } else {
    at.Validate(where + ".at");
    RequireFinite(heading_offset_deg, where + ".heading_offset_deg");
  }
  RequireNonNegative(length, where + ".length");
  RequireNonNegative(width, where + ".width");
}

void EgoConfig::Validate(const std::string& where) const {
  if (route.empty()) throw InputError(where + ".route: must name at least one edge");
  for (size_t i = 0; i < route.size(); ++i) {
    if (route[i].empty()) throw InputError(fmt::format("{}.route[{}]: empty edge id", where, i));
  }
  RequireNonNegative(start_pos, where + ".start_pos");
  RequireFinite(start_offset, where + ".start_offset");
  RequireNonNegative(start_speed, where + ".start_speed");
  RequirePositive(target_speed, where + ".target_speed");
}

void ControllerConfig::Validate(const std::string& where) const {
  if (solver.empty()) throw InputError(where + ".solver: must not be empty");
  bool known = false;
  for (const std::string& s : SolverNames()) known = known || s == solver;
  if (!known) {
    std::string names;
    for (const std::string& s : SolverNames()) names += (names.empty() ? "" : ", ") + s;
    throw InputError(fmt::format("{}.solver: unknown solver '{}' (known: {})", where, solver, names));
  }
  if (max_iterations < 1) {
    throw InputError(fmt::format("{}.max_iterations: must be >= 1, got {}", where, max_iterations));
  }
  // The problem's own checks name weights/vehicle/biasing fields; run them on a one-stage problem.
  MpcProblem probe;
  probe.horizon.N = 1;
  probe.vehicle = vehicle;
  probe.weights = weights;
  probe.biasing = biasing;
  probe.stages.resize(2);
  try {
    probe.Validate();
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}.{}", where, e.what()));
  }
  safety.Validate(where + ".safety");
}

void Scenario::Validate() const {
  const std::string file = source.empty() ? std::string("scenario") : source;
  try {
    if (version != kFormatVersion) {
      throw InputError(fmt::format("version: unsupported format version {} (this program reads {})",
                                   version, kFormatVersion));
    }
    if (map.empty()) throw InputError("map: must name a SUMO .net.xml file");
    RequirePositive(duration, "duration");
    ego.Validate("ego");
    PlannerSettings p = planner;
    p.target_speed = ego.target_speed;
    p.Validate("planner");
    controller.Validate("controller");
    std::set<std::string> ids;
    for (size_t i = 0; i < agents.size(); ++i) {
      const std::string where = fmt::format("agents[{}]", i);
      agents[i].Validate(where);
      if (!ids.insert(agents[i].id).second) {
        throw InputError(fmt::format("{}.id: duplicate agent id '{}'", where, agents[i].id));
      }
    }
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: {}", file, e.what()));
  }
}

Scenario ParseScenario(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(fmt::format("{}: not valid YAML: {}", source, e.what()));
  }
  Scenario s;
  s.source = source;
  MapReader r(root, "", source);
  r.Require("version", &s.version);
  if (s.version != kFormatVersion) {
    r.Fail("version", fmt::format("unsupported format version {} (this program reads {})", s.version,
                                  kFormatVersion));
  }
  s.name = fs::path(source).stem().string();
  r.Get("name", &s.name);
  r.Get("description", &s.description);
  r.Require("map", &s.map);
  r.Get("duration", &s.duration);
  r.Get("seed", &s.seed);
  if (!r.Has("ego")) r.Fail("ego", "required key is missing");
  ReadEgo(r.Take("ego"), source, &s.ego);
  if (r.Has("planner")) ReadPlanner(r.Take("planner"), source, &s.planner);
  s.planner.target_speed = s.ego.target_speed;
  if (r.Has("controller")) ReadController(r.Take("controller"), source, &s.controller);
  if (r.Has("agents")) {
    const YAML::Node agents = r.Take("agents");
    if (!agents.IsSequence()) r.Fail("agents", "expected a list of agents", agents);
    s.agents.resize(agents.size());
    for (size_t i = 0; i < agents.size(); ++i) {
      ReadAgent(agents[i], fmt::format("agents[{}]", i), source, &s.agents[i]);
    }
  }
  r.Finish();

  fs::path map(s.map);
  if (map.is_relative()) map = fs::path(source).parent_path() / map;
  map = fs::absolute(map).lexically_normal();
  if (!fs::is_regular_file(map)) {
    throw InputError(fmt::format("{}: map: no such file '{}'", source, map.string()));
  }
  s.map = map.string();
  s.Validate();
  return s;
}

Scenario LoadScenarioFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("{}: cannot open scenario file", path));
  std::stringstream text;
  text << in.rdbuf();
  return ParseScenario(text.str(), path);
}

std::string ScenarioToYaml(const Scenario& s) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "version" << YAML::Value << s.version;
  out << YAML::Key << "name" << YAML::Value << s.name;
  out << YAML::Key << "description" << YAML::Value << s.description;
  out << YAML::Key << "map" << YAML::Value << s.map;
  out << YAML::Key << "duration" << YAML::Value << Num(s.duration);
  out << YAML::Key << "seed" << YAML::Value << s.seed;

  out << YAML::Key << "ego" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "route" << YAML::Value;
  EmitStrings(out, s.ego.route);
  out << YAML::Key << "start_pos" << YAML::Value << Num(s.ego.start_pos);
  out << YAML::Key << "start_offset" << YAML::Value << Num(s.ego.start_offset);
  out << YAML::Key << "start_speed" << YAML::Value << Num(s.ego.start_speed);
  out << YAML::Key << "target_speed" << YAML::Value << Num(s.ego.target_speed);
  out << YAML::EndMap;

  const PlannerSettings& p = s.planner;
  out << YAML::Key << "planner" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, member] : kPlannerFields) out << YAML::Key << key << YAML::Value << Num(p.*member);
  out << YAML::Key << "allow_bike_lane" << YAML::Value << p.allow_bike_lane;
  out << YAML::Key << "path" << YAML::Value << YAML::BeginMap;
  for (const auto& [key, member] : kPathFields) out << YAML::Key << key << YAML::Value << Num(p.path.*member);
  out << YAML::EndMap;
  out << YAML::EndMap;

  const ControllerConfig& c = s.controller;
  out << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "solver" << YAML::Value << c.solver;
  out << YAML::Key << "max_iterations" << YAML::Value << c.max_iterations;
  out << YAML::Key << "biasing" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "enabled" << YAML::Value << c.biasing.enabled;
  out << YAML::Key << "alpha" << YAML::Value << Num(c.biasing.alpha);
  out << YAML::Key << "s_target" << YAML::Value << Num(c.biasing.s_target);
  out << YAML::EndMap;
  const Weights& w = c.weights;
  out << YAML::Key << "weights" << YAML::Value << YAML::BeginMap;
  const std::pair<const char*, double> weight_fields[] = {
      {"q_lat", w.q_lat},         {"q_heading", w.q_heading},     {"q_curvature", w.q_curvature},
      {"r_input", w.r_input},     {"p_lat", w.p_lat},             {"p_heading", w.p_heading},
      {"p_curvature", w.p_curvature}, {"slack_linear", w.slack_linear},
      {"slack_quadratic", w.slack_quadratic}};
  for (const auto& [k, v] : weight_fields) out << YAML::Key << k << YAML::Value << Num(v);
  out << YAML::EndMap;
  const VehicleLimits& v = c.vehicle;
  out << YAML::Key << "vehicle" << YAML::Value << YAML::BeginMap;
  const std::pair<const char*, double> vehicle_fields[] = {{"tau", v.tau},
                                                           {"kappa_min", v.kappa_min},
                                                           {"kappa_max", v.kappa_max},
                                                           {"u_min", v.u_min},
                                                           {"u_max", v.u_max}};
  for (const auto& [k, x] : vehicle_fields) out << YAML::Key << k << YAML::Value << Num(x);
  out << YAML::EndMap;
  out << YAML::Key << "safety" << YAML::Value << YAML::BeginMap;
  for (ObjectClass oc : kObjectClasses) {
    out << YAML::Key << ToString(oc) << YAML::Value << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "a" << YAML::Value << Num(c.safety.For(oc).a);
    out << YAML::Key << "b" << YAML::Value << Num(c.safety.For(oc).b);
    out << YAML::EndMap;
  }
  out << YAML::Key << "longitudinal" << YAML::Value << YAML::Flow << YAML::BeginMap;
  out << YAML::Key << "a" << YAML::Value << Num(c.safety.longitudinal.a);
  out << YAML::Key << "b" << YAML::Value << Num(c.safety.longitudinal.b);
  out << YAML::EndMap;
  out << YAML::EndMap;  // safety
  out << YAML::EndMap;  // controller

  out << YAML::Key << "agents" << YAML::Value << YAML::BeginSeq;
  for (const AgentConfig& a : s.agents) {
    out << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << a.id;
    out << YAML::Key << "type" << YAML::Value << ToString(a.kind);
    if (IsMoving(a.kind)) {
      out << YAML::Key << "route" << YAML::Value;
      EmitStrings(out, a.route);
      out << YAML::Key << "depart" << YAML::Value << Num(a.depart);
      out << YAML::Key << "depart_pos" << YAML::Value << Num(a.depart_pos);
      if (a.kind == AgentKind::kWalkingPedestrian) {
        out << YAML::Key << "arrival_pos" << YAML::Value << Num(a.arrival_pos);
      }
      out << YAML::Key << "speed" << YAML::Value << Num(a.speed);
    } else {
      EmitLanePosition(out, a.at);
      if (a.kind == AgentKind::kParkedCar) {
        out << YAML::Key << "heading_offset_deg" << YAML::Value << Num(a.heading_offset_deg);
      }
    }
    out << YAML::Key << "length" << YAML::Value << Num(a.length);
    out << YAML::Key << "width" << YAML::Value << Num(a.width);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace clearance::sim
