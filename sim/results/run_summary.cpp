#include "run_summary.h"

#include <algorithm>
#include <climits>
#include <cmath>

#include <fmt/format.h>

#include "errors.h"
#include "files.h"
#include "text_format.h"
#include "json_reader.h"

namespace clearance::sim {
using ojson = nlohmann::ordered_json;

ojson ComfortToJson(const ComfortMaxima& c) {
  ojson j;
  for (const ComfortField& f : kComfortFields) j[f.name] = c.*f.value;
  return j;
}

ComfortMaxima ComfortFromJson(const JsonReader& r, const nlohmann::json& j, const std::string& path) {
  r.Object(j, path);
  ComfortMaxima c;
  for (const ComfortField& f : kComfortFields) c.*f.value = r.Number(j, f.name, path);
  return c;
}

ojson ChecksToJson(const std::vector<Check>& checks) {
  ojson j = ojson::object();
  for (const Check& c : checks) j[c.name] = {{"value", JsonReal(c.value)}, {"limit", c.limit}, {"ok", c.ok}};
  return j;
}

std::vector<Check> ChecksFromJson(const JsonReader& r, const nlohmann::json& j, const std::string& path) {
  r.Object(j, path);
  std::vector<Check> out;
  for (const auto& [name, entry] : j.items()) {
    const std::string where = JsonReader::Join(path, name.c_str());
    try {
      FindCheck(name);
    } catch (const InputError& e) {
      r.Fail(where, e.what());
    }
    r.Object(entry, where);
    Check c;
    c.name = name;
    c.value = r.NumberOrNull(entry, "value", where, INFINITY);
    c.limit = r.Number(entry, "limit", where);
    c.ok = r.Boolean(entry, "ok", where);
    out.push_back(c);
  }
  // nlohmann::json keeps keys sorted: back to the order of CheckDefinitions.
  auto rank = [](const Check& c) { return &FindCheck(c.name) - CheckDefinitions().data(); };
  std::sort(out.begin(), out.end(), [&](const Check& a, const Check& b) { return rank(a) < rank(b); });
  return out;
}

ojson RunSummaryToJson(const RunSummary& s) {
  const RunMetrics& m = s.metrics;
  ojson j;
  j["scenario"] = s.scenario;
  j["biasing"] = s.biasing;
  j["seed"] = s.seed;
  if (!s.generated_route.empty()) j["generated_route"] = s.generated_route;
  j["steps"] = m.steps;
  j["collisions"] = m.collisions;
  j["collision_agents"] = m.collision_agents;
  j["min_clearance"] = JsonReal(m.min_clearance);
  ojson passes = ojson::array();
  for (const Pass& p : m.passes) {
    ojson q;
    q["agent"] = p.agent;
    q["class"] = ToString(p.object_class);
    q["side"] = SideName(p.side);
    q["clearance"] = p.clearance;
    q["time"] = p.time;
    q["ego_speed"] = p.ego_speed;
    q["max_abs_lateral_accel"] = p.max_abs_lateral_accel;
    q["max_abs_lateral_jerk"] = p.max_abs_lateral_jerk;
    q["max_abs_yaw_rate"] = p.max_abs_yaw_rate;
    q["max_abs_yaw_accel"] = p.max_abs_yaw_accel;
    passes.push_back(q);
  }
  j["passes"] = passes;
  j["max_tube_violation"] = m.max_tube_violation;
  j["max_abs_yaw_rate"] = m.max_abs_yaw_rate;
  j["max_abs_lateral_accel"] = m.max_abs_lateral_accel;
  j["max_abs_lateral_jerk"] = m.max_abs_lateral_jerk;
  j["rms_lateral_error"] = m.rms_lateral_error;
  j["max_abs_longitudinal_accel"] = m.max_abs_longitudinal_accel;
  j["max_abs_longitudinal_jerk"] = m.max_abs_longitudinal_jerk;
  j["oscillation"] = {{"e_sign_changes_per_10s", m.oscillation.e_sign_changes_per_10s},
                      {"u_sign_changes_per_10s", m.oscillation.u_sign_changes_per_10s},
                      {"max_abs_e", m.oscillation.max_abs_e}};
  j["duration"] = m.duration;
  j["distance"] = m.distance;
  j["final_speed"] = m.final_speed;
  j["solver"] = {{"name", s.solver}, {"failures", m.solver_failures}, {"mean_iterations", m.mean_iterations}};
  // Issue 9: comfort over the run and the pass windows, road compliance, TTC, progress, checks.
  j["comfort"] = {{"run", ComfortToJson(m.comfort_run)}, {"passes", ComfortToJson(m.comfort_passes)}};
  const RoadCompliance& rc = m.road;
  j["road_compliance"] = {{"centre_line_time", rc.centre_line_time},
                          {"centre_line_max_distance", rc.centre_line_max_distance},
                          {"outside_drivable_time", rc.outside_drivable_time},
                          {"outside_drivable_max_distance", rc.outside_drivable_max_distance},
                          {"min_road_edge_distance", JsonReal(rc.min_road_edge_distance)},
                          {"max_speed_over_limit", rc.max_speed_over_limit},
                          {"time_over_speed_limit", rc.time_over_speed_limit}};
  const TimeToCollision& ttc = m.time_to_collision;
  ojson agents = ojson::array();
  for (const AgentTimeToCollision& a : ttc.agents) agents.push_back({{"agent", a.agent}, {"min", a.min}, {"time", a.time}});
  j["time_to_collision"] = {{"min", JsonReal(ttc.min)}, {"agent", ttc.agent}, {"time", ttc.time}, {"agents", agents}};
  const Progress& pr = m.progress;
  j["progress"] = {{"route_length", pr.route_length}, {"distance", pr.distance},     {"fraction", pr.fraction},
                   {"route_completed", pr.route_completed}, {"ratio", pr.ratio}, {"time_stopped", pr.time_stopped}};
  j["checks"] = ChecksToJson(s.checks);
  // Issue 12: who ran into whom (collision_events.h); last, so every key above keeps its place.
  j["at_fault_collisions"] = m.at_fault_collisions;
  ojson events = ojson::array();
  for (const CollisionEvent& e : m.collision_events) {
    events.push_back({{"agent", e.agent}, {"class", ToString(e.object_class)}, {"time", e.time},
                      {"kind", ToString(e.kind)}, {"at_fault", e.at_fault}, {"ego_speed", e.ego_speed},
                      {"agent_speed", e.agent_speed}, {"footprints_touch", e.footprints_touch}});
  }
  j["collision_events"] = events;
  return j;
}

RunSummary RunSummaryFromJson(const nlohmann::json& j, const std::string& source) {
  const JsonReader r(source, JsonReader::UnknownKeys::kIgnore);
  r.Object(j, "");
  RunSummary s;
  RunMetrics& m = s.metrics;
  s.scenario = r.String(j, "scenario", "");
  s.biasing = r.Boolean(j, "biasing", "");
  s.seed = static_cast<unsigned>(r.Integer(j, "seed", "", 0, UINT_MAX));
  if (r.Has(j, "generated_route")) {
    const nlohmann::json& route = r.Array(r.Member(j, "generated_route", ""), "generated_route");
    for (size_t i = 0; i < route.size(); ++i) {
      if (!route[i].is_string()) r.Fail(fmt::format("generated_route[{}]", i), "must be a string");
      s.generated_route.push_back(route[i].get<std::string>());
    }
  }
  m.steps = r.Int(j, "steps", "");
  m.collisions = r.Int(j, "collisions", "");
  const nlohmann::json& agents = r.Array(r.Member(j, "collision_agents", ""), "collision_agents");
  for (size_t i = 0; i < agents.size(); ++i) {
    if (!agents[i].is_string()) r.Fail(fmt::format("collision_agents[{}]", i), "must be a string");
    m.collision_agents.push_back(agents[i].get<std::string>());
  }
  // Summaries written before the collisions were classified have neither key.
  if (r.Has(j, "collision_events")) {
    m.at_fault_collisions = r.Int(j, "at_fault_collisions", "");
    const nlohmann::json& events = r.Array(r.Member(j, "collision_events", ""), "collision_events");
    for (size_t i = 0; i < events.size(); ++i) {
      const std::string path = fmt::format("collision_events[{}]", i);
      const nlohmann::json& e = r.Object(events[i], path);
      CollisionEvent ev;
      ev.agent = r.String(e, "agent", path);
      try {
        ev.object_class = ObjectClassFromString(r.String(e, "class", path));
        ev.kind = CollisionKindFromName(r.String(e, "kind", path));
      } catch (const InputError& err) {
        r.Fail(path, err.what());
      }
      ev.time = r.Number(e, "time", path);
      ev.at_fault = r.Boolean(e, "at_fault", path);
      ev.ego_speed = r.Number(e, "ego_speed", path);
      ev.agent_speed = r.Number(e, "agent_speed", path);
      ev.footprints_touch = r.Boolean(e, "footprints_touch", path);
      m.collision_events.push_back(ev);
    }
  }
  m.min_clearance = r.NumberOrNull(j, "min_clearance", "", INFINITY);
  const nlohmann::json& passes = r.Array(r.Member(j, "passes", ""), "passes");
  for (size_t i = 0; i < passes.size(); ++i) {
    const std::string path = fmt::format("passes[{}]", i);
    const nlohmann::json& p = r.Object(passes[i], path);
    Pass pass;
    pass.agent = r.String(p, "agent", path);
    try {
      pass.object_class = ObjectClassFromString(r.String(p, "class", path));
      pass.side = SideFromName(r.String(p, "side", path));
    } catch (const InputError& e) {
      r.Fail(path, e.what());
    }
    pass.clearance = r.Number(p, "clearance", path);
    pass.time = r.Number(p, "time", path);
    pass.ego_speed = r.Number(p, "ego_speed", path);
    pass.max_abs_lateral_accel = r.Number(p, "max_abs_lateral_accel", path);
    pass.max_abs_lateral_jerk = r.Number(p, "max_abs_lateral_jerk", path);
    pass.max_abs_yaw_rate = r.Number(p, "max_abs_yaw_rate", path);
    pass.max_abs_yaw_accel = r.Number(p, "max_abs_yaw_accel", path);
    m.passes.push_back(pass);
  }
  m.max_tube_violation = r.Number(j, "max_tube_violation", "");
  m.max_abs_yaw_rate = r.Number(j, "max_abs_yaw_rate", "");
  m.max_abs_lateral_accel = r.Number(j, "max_abs_lateral_accel", "");
  m.max_abs_lateral_jerk = r.Number(j, "max_abs_lateral_jerk", "");
  m.rms_lateral_error = r.Number(j, "rms_lateral_error", "");
  m.max_abs_longitudinal_accel = r.Number(j, "max_abs_longitudinal_accel", "");
  m.max_abs_longitudinal_jerk = r.Number(j, "max_abs_longitudinal_jerk", "");
  const nlohmann::json& osc = r.Object(r.Member(j, "oscillation", ""), "oscillation");
  m.oscillation.e_sign_changes_per_10s = r.Number(osc, "e_sign_changes_per_10s", "oscillation");
  m.oscillation.u_sign_changes_per_10s = r.Number(osc, "u_sign_changes_per_10s", "oscillation");
  m.oscillation.max_abs_e = r.Number(osc, "max_abs_e", "oscillation");
  m.duration = m.steps * 0.05;  // the control period (closed_loop.h) for summaries without it
  m.distance = NAN;
  m.final_speed = NAN;
  r.OptionalNumber(j, "duration", "", &m.duration);
  r.OptionalNumber(j, "distance", "", &m.distance);
  r.OptionalNumber(j, "final_speed", "", &m.final_speed);
  const nlohmann::json& solver = r.Object(r.Member(j, "solver", ""), "solver");
  s.solver = r.String(solver, "name", "solver");
  m.solver_failures = r.Int(solver, "failures", "solver");
  m.mean_iterations = r.Number(solver, "mean_iterations", "solver");

  const nlohmann::json& comfort = r.Object(r.Member(j, "comfort", ""), "comfort");
  m.comfort_run = ComfortFromJson(r, r.Member(comfort, "run", "comfort"), "comfort.run");
  m.comfort_passes = ComfortFromJson(r, r.Member(comfort, "passes", "comfort"), "comfort.passes");
  const nlohmann::json& rc = r.Object(r.Member(j, "road_compliance", ""), "road_compliance");
  m.road.centre_line_time = r.Number(rc, "centre_line_time", "road_compliance");
  m.road.centre_line_max_distance = r.Number(rc, "centre_line_max_distance", "road_compliance");
  m.road.outside_drivable_time = r.Number(rc, "outside_drivable_time", "road_compliance");
  m.road.outside_drivable_max_distance = r.Number(rc, "outside_drivable_max_distance", "road_compliance");
  m.road.min_road_edge_distance = r.NumberOrNull(rc, "min_road_edge_distance", "road_compliance", INFINITY);
  m.road.max_speed_over_limit = r.Number(rc, "max_speed_over_limit", "road_compliance");
  m.road.time_over_speed_limit = r.Number(rc, "time_over_speed_limit", "road_compliance");
  const nlohmann::json& ttc = r.Object(r.Member(j, "time_to_collision", ""), "time_to_collision");
  m.time_to_collision.min = r.NumberOrNull(ttc, "min", "time_to_collision", INFINITY);
  m.time_to_collision.agent = r.String(ttc, "agent", "time_to_collision");
  m.time_to_collision.time = r.Number(ttc, "time", "time_to_collision");
  const nlohmann::json& ttc_agents = r.Array(r.Member(ttc, "agents", "time_to_collision"), "time_to_collision.agents");
  for (size_t i = 0; i < ttc_agents.size(); ++i) {
    const std::string path = fmt::format("time_to_collision.agents[{}]", i);
    r.Object(ttc_agents[i], path);
    m.time_to_collision.agents.push_back({r.String(ttc_agents[i], "agent", path), r.Number(ttc_agents[i], "min", path),
                                          r.Number(ttc_agents[i], "time", path)});
  }
  const nlohmann::json& pr = r.Object(r.Member(j, "progress", ""), "progress");
  m.progress.route_length = r.Number(pr, "route_length", "progress");
  m.progress.distance = r.Number(pr, "distance", "progress");
  m.progress.fraction = r.Number(pr, "fraction", "progress");
  m.progress.route_completed = r.Boolean(pr, "route_completed", "progress");
  m.progress.ratio = r.Number(pr, "ratio", "progress");
  m.progress.time_stopped = r.Number(pr, "time_stopped", "progress");
  s.checks = ChecksFromJson(r, r.Member(j, "checks", ""), "checks");
  return s;
}

RunSummary LoadRunSummary(const std::string& path) {
  return RunSummaryFromJson(ParseJsonText(ReadTextFile(path, "run summary"), path), path);
}

}  // namespace clearance::sim
