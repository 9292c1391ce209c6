#include "metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "errors.h"
#include "validation.h"

// Lateral jerk: the backward difference j_k = (a_k − a_{k−1}) / Ts of a = v² κ at the recorded
// steps. κ follows κ_des through a first-order lag and κ_des is the integral of the bounded input
// u, so κ is C¹ and the difference is a first-order estimate with error ≤ Ts/2 · max|da/dt'|
// (it is the exact mean jerk over the step). There is no sensor noise (the record holds the plant
// state); what it does pick up are speed steps: a speed change Δv within one step adds
// 2 v κ Δv / Ts, which is physical (v̇ κ terms) but makes the metric rough when the planner's
// speed profile changes abruptly on a curve.

namespace clearance::sim {
namespace {

struct OpenInterval {
  int first_step = 0;
  int last_step = 0;
  Pass best;
};

bool Finite(const State& x) { return x.allFinite(); }

}  // namespace

void PassSettings::Validate(const std::string& where) const {
  RequireNonNegative(max_lateral_gap, where + ".max_lateral_gap");
  RequireNonNegative(window_extension, where + ".window_extension");
}

const char* SideName(Side side) { return side == Side::kLeft ? "left" : "right"; }

Side SideFromName(const std::string& name) {
  if (name == "left") return Side::kLeft;
  if (name == "right") return Side::kRight;
  throw InputError(fmt::format("unknown side '{}' (known: left, right)", name));
}

RunMetrics ComputeMetrics(const RunRecord& record, const PassSettings& settings) {
  settings.Validate("pass settings");
  if (!(record.Ts > 0.0) || !std::isfinite(record.Ts)) {
    FailField(fmt::format("run record '{}': Ts", record.scenario), "must be > 0", record.Ts);
  }
  RunMetrics m;
  m.steps = static_cast<int>(record.steps.size());
  std::set<std::string> collided, touched;
  std::map<std::string, OpenInterval> open;
  std::vector<Pass> passes;
  auto close = [&](const OpenInterval& iv) {
    if (iv.best.clearance <= settings.max_lateral_gap) {
      Pass p = iv.best;
      p.first_step = iv.first_step;
      p.last_step = iv.last_step;
      passes.push_back(p);
    }
  };

  double sum_e2 = 0.0, sum_iterations = 0.0;
  double prev_accel = 0.0;
  for (int k = 0; k < m.steps; ++k) {
    const StepRecord& st = record.steps[k];
    const std::string where = fmt::format("run record '{}', step {}", record.scenario, k);
    if (!Finite(st.ego) || !std::isfinite(st.speed) || !std::isfinite(st.e_lat) ||
        !std::isfinite(st.e_lat_min) || !std::isfinite(st.e_lat_max) || !std::isfinite(st.time)) {
      throw InputError(where + ": non-finite ego state, speed, time or lateral error");
    }
    if (k > 0 && !(st.time > record.steps[k - 1].time)) {
      throw InputError(fmt::format("{}: time {} does not increase (previous {})", where, st.time,
                                   record.steps[k - 1].time));
    }
    // Tube, comfort, tracking.
    m.max_tube_violation = std::max({m.max_tube_violation, st.e_lat - st.e_lat_max, st.e_lat_min - st.e_lat});
    const double kappa = st.ego(kKappa);
    const double accel = st.speed * st.speed * kappa;
    m.max_abs_yaw_rate = std::max(m.max_abs_yaw_rate, std::abs(st.speed * kappa));
    m.max_abs_lateral_accel = std::max(m.max_abs_lateral_accel, std::abs(accel));
    if (k > 0) m.max_abs_lateral_jerk = std::max(m.max_abs_lateral_jerk, std::abs(accel - prev_accel) / record.Ts);
    prev_accel = accel;
    if (k > 0) {
      const double dv = st.speed - record.steps[k - 1].speed;
      m.max_abs_longitudinal_accel = std::max(m.max_abs_longitudinal_accel, std::abs(dv) / record.Ts);
      if (k > 1) {
        const double ddv = dv - (record.steps[k - 1].speed - record.steps[k - 2].speed);
        m.max_abs_longitudinal_jerk = std::max(m.max_abs_longitudinal_jerk, std::abs(ddv) / (record.Ts * record.Ts));
      }
    }
    sum_e2 += st.e_lat * st.e_lat;
    m.distance += st.speed * record.Ts;
    m.final_speed = st.speed;
    sum_iterations += st.iterations;
    if (st.solver_fallback) ++m.solver_failures;

    // Agents: collisions (classified at their first step) and longitudinal-overlap intervals.
    auto collide = [&](const std::string& id, const AgentSample* a) {
      if (!collided.insert(id).second) return;
      CollisionEvent ev;
      ev.agent = id;
      ev.time = st.time;
      ev.ego_speed = st.speed;
      if (a != nullptr) {
        ev.object_class = a->object_class;
        ev.agent_speed = a->velocity.norm();
        ev.kind = ClassifyCollision(st.ego, st.speed, record.ego_footprint, *a);
      }
      ev.at_fault = AtFault(ev.kind);
      m.collision_events.push_back(ev);
    };
    auto find = [](const std::vector<AgentSample>& list, const std::string& id) -> const AgentSample* {
      const auto it = std::find_if(list.begin(), list.end(), [&](const AgentSample& x) { return x.id == id; });
      return it == list.end() ? nullptr : &*it;
    };
    for (const std::string& id : st.collisions) {
      const AgentSample* a = find(st.agents, id);
      collide(id, a != nullptr ? a : find(st.traffic, id));  // SUMO's report: the sample near, or anywhere
    }
    const OrientedBox ego = record.ego_footprint.At(st.ego(kX), st.ego(kY), st.ego(kTheta));
    const double c = std::cos(ego.heading), s = std::sin(ego.heading);
    std::set<std::string> seen;
    for (const AgentSample& a : st.agents) {
      if (!seen.insert(a.id).second) {
        throw InputError(fmt::format("{}: agent '{}' recorded twice", where, a.id));
      }
      if (!std::isfinite(a.box.x) || !std::isfinite(a.box.y) || !std::isfinite(a.box.heading) ||
          !(a.box.length >= 0.0) || !(a.box.width >= 0.0)) {
        throw InputError(fmt::format("{}: agent '{}' has a non-finite or negative footprint", where, a.id));
      }
      if (BoxesIntersect(ego, a.box)) {
        collide(a.id, &a);
        touched.insert(a.id);
      }
      const BoxSeparation sep = Separation(ego, a.box);
      if (!sep.longitudinal_overlap) continue;
      auto it = open.find(a.id);
      if (it != open.end() && it->second.last_step != k - 1) {
        close(it->second);
        open.erase(it);
        it = open.end();
      }
      if (it == open.end()) {
        OpenInterval iv;
        iv.first_step = k;
        iv.best.clearance = INFINITY;
        it = open.emplace(a.id, iv).first;
      }
      OpenInterval& iv = it->second;
      iv.last_step = k;
      if (sep.lateral < iv.best.clearance) {
        const double lat = -(a.box.x - ego.x) * s + (a.box.y - ego.y) * c;
        iv.best.agent = a.id;
        iv.best.object_class = a.object_class;
        iv.best.side = lat >= 0.0 ? Side::kLeft : Side::kRight;
        iv.best.clearance = sep.lateral;
        iv.best.time = st.time;
        iv.best.step = k;
        iv.best.agent_box = a.box;
      }
    }
    // Intervals not extended at this step are over.
    for (auto it = open.begin(); it != open.end();) {
      if (it->second.last_step != k) {
        close(it->second);
        it = open.erase(it);
      } else {
        ++it;
      }
    }
  }
  for (const auto& [id, iv] : open) close(iv);

  std::sort(passes.begin(), passes.end(), [](const Pass& a, const Pass& b) {
    return a.time != b.time ? a.time < b.time : a.agent < b.agent;
  });
  m.passes = std::move(passes);
  for (const Pass& p : m.passes) m.min_clearance = std::min(m.min_clearance, p.clearance);
  m.collision_agents.assign(collided.begin(), collided.end());
  for (CollisionEvent& e : m.collision_events) e.footprints_touch = touched.count(e.agent) > 0;
  std::sort(m.collision_events.begin(), m.collision_events.end(), [](const CollisionEvent& a, const CollisionEvent& b) {
    return a.time != b.time ? a.time < b.time : a.agent < b.agent;
  });
  m.at_fault_collisions = static_cast<int>(std::count_if(m.collision_events.begin(), m.collision_events.end(),
                                                         [](const CollisionEvent& e) { return e.at_fault; }));

  // Comfort over the run and the pass windows; road compliance, time to collision, progress.
  const ComfortSeries comfort(record);
  m.comfort_run = comfort.Over(0, m.steps - 1);
  std::vector<bool> in_windows(m.steps, false);
  for (Pass& p : m.passes) {
    const StepRange w = PassWindow(p.first_step, p.last_step, record.Ts, m.steps, settings.window_extension);
    for (int k = w.first; k <= w.last; ++k) in_windows[k] = true;
    const ComfortMaxima c = comfort.Over(w.first, w.last);
    p.ego_speed = record.steps[p.step].speed;
    p.max_abs_lateral_accel = c.max_abs_lateral_accel;
    p.max_abs_lateral_jerk = c.max_abs_lateral_jerk;
    p.max_abs_yaw_rate = c.max_abs_yaw_rate;
    p.max_abs_yaw_accel = c.max_abs_yaw_accel;
  }
  m.comfort_passes = comfort.Over(in_windows);
  m.road = ComputeRoadCompliance(record);
  m.time_to_collision = ComputeTimeToCollision(record);
  m.progress = ComputeProgress(record);
  m.collisions = static_cast<int>(m.collision_agents.size());
  m.oscillation = ComputeOscillation(record);
  m.duration = m.steps * record.Ts;
  if (m.steps > 0) {
    m.rms_lateral_error = std::sqrt(sum_e2 / m.steps);
    m.mean_iterations = sum_iterations / m.steps;
  }
  return m;
}

std::vector<double> SolveTimes(const RunRecord& record) {
  std::vector<double> t;
  t.reserve(record.steps.size());
  for (const StepRecord& s : record.steps) t.push_back(s.solve_time);
  return t;
}

}  // namespace clearance::sim
