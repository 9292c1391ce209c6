#include "closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "input_error.h"
#include "object_selector.h"
#include "planner.h"
#include "problem_json.h"
#include "receding_horizon_controller.h"

namespace clearance::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

std::vector<PredictedObject> ToPredicted(const std::vector<TrackedObject>& objects) {
  std::vector<PredictedObject> out;
  out.reserve(objects.size());
  for (const TrackedObject& o : objects) out.push_back({o.id, o.object_class, o.prediction});
  return out;
}

// min(s_target, f_s(gap from the ego's actual lateral position) + s_lon) for one side.
double SideBound(const std::optional<SideObject>& o, double gap_change, double s_target) {
  if (!o) return s_target;
  return std::min(s_target, o->safety.Value(o->d_ref + gap_change, s_target) + o->s_lon);
}

}  // namespace

ClosedLoopResult RunClosedLoop(const Scenario& scenario, const ClosedLoopOptions& options) {
  const Clock::time_point setup_start = Clock::now();
  ClosedLoopResult result;
  RunRecord& rec = result.record;
  const Horizon horizon{60, options.world.step_length};
  const ControllerConfig& cc = scenario.controller;

  if (!options.record_problems_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(options.record_problems_dir, ec);
    if (ec) {
      throw InputError(fmt::format("--record-problems {}: cannot create directory: {}", options.record_problems_dir,
                                   ec.message()));
    }
  }

  SumoWorld world(scenario, scenario.seed, options.ego, options.world);
  PlannerSettings planner_settings = scenario.planner;
  planner_settings.target_speed = scenario.ego.target_speed;
  Planner planner(world.road(), scenario.ego.route, planner_settings, options.ego, horizon);
  SolverOptions solver_options;
  solver_options.max_iterations = cc.max_iterations;
  RecedingHorizonController controller(MakeSolver(cc.solver, solver_options));
  result.solver = controller.solver().Name();

  rec.scenario = scenario.name;
  rec.biasing = cc.biasing.enabled;
  rec.seed = scenario.seed;
  rec.Ts = horizon.Ts;
  rec.ego_footprint = options.ego;
  rec.road = world.road();
  rec.route_centreline = planner.route_centreline();

  MpcProblem problem;
  problem.horizon = horizon;
  problem.vehicle = cc.vehicle;
  problem.weights = cc.weights;
  problem.biasing = cc.biasing;

  State state = world.ego_start();
  double speed = world.ego_start_speed();
  const int steps = static_cast<int>(std::lround(scenario.duration / horizon.Ts));
  ClosedLoopTiming& timing = result.timing;
  timing.setup = Seconds(setup_start, Clock::now());
  result.end_reason = "duration";

  Clock::time_point t = Clock::now();
  std::vector<TrackedObject> objects = world.Perceive(state, horizon);
  timing.perception_planning += Seconds(t, Clock::now());

  for (int step = 0; step < steps; ++step) {
    t = Clock::now();
    PlannerInput in;
    in.time = world.time();
    in.ego = state;
    in.speed = speed;
    in.objects = objects;
    const PlannerOutput plan = planner.Plan(in);
    if (plan.route_remaining <= 0.0) {
      result.end_reason = "route_end";
      break;
    }
    problem.x0 = state;
    problem.stages = plan.stages;
    std::vector<ReferencePose> refs;
    refs.reserve(plan.stages.size());
    for (const Stage& st : plan.stages) refs.push_back(st.ref);
    const std::vector<StageSelection> selection =
        SelectObjects(refs, options.ego, ToPredicted(objects), cc.safety, cc.biasing.s_target);
    if (cc.biasing.enabled) ApplySelection(selection, &problem);
    const Clock::time_point t_solve = Clock::now();
    timing.perception_planning += Seconds(t, t_solve);

    if (!options.record_problems_dir.empty()) {
      WriteJsonFile(fmt::format("{}/step_{:06d}.json", options.record_problems_dir, step), ProblemToJson(problem));
    }
    const ControlOutput control = controller.Step(problem);
    const Clock::time_point t_plant = Clock::now();
    timing.solving += Seconds(t_solve, t_plant);

    StepRecord sr;
    sr.e_lat = ComputeTrackingError(state, refs[0]).lateral;
    sr.e_lat_min = plan.stages[0].e_lat_min;
    sr.e_lat_max = plan.stages[0].e_lat_max;
    sr.reference = refs[0];
    const StageSelection& sel0 = selection[0];
    if (sel0.left_object >= 0) sr.left_object = objects[sel0.left_object].id;
    if (sel0.right_object >= 0) sr.right_object = objects[sel0.right_object].id;
    const double s_target = cc.biasing.s_target;
    sr.s_left = SideBound(sel0.left, -sr.e_lat, s_target);
    sr.s_right = SideBound(sel0.right, sr.e_lat, s_target);
    sr.s = cc.biasing.enabled && !control.fallback && control.result.z.s.size() > 0 ? control.result.z.s(0)
                                                                                   : s_target;
    sr.u = control.u;
    sr.solve_time = control.result.solve_time;
    sr.iterations = control.result.iterations;
    sr.solver_fallback = control.fallback;

    speed = plan.speed_command;
    state = IntegratePlant(state, control.u, speed, cc.vehicle.tau, horizon.Ts);
    world.CommandEgo(state, speed);
    world.Step();
    const Clock::time_point t_perceive = Clock::now();
    timing.sumo += Seconds(t_plant, t_perceive);

    if (world.EgoLane().empty()) {
      throw std::runtime_error(fmt::format(
          "{}: the ego left the network at t = {:.2f} s, rear axle at ({:.2f}, {:.2f}); check ego.route",
          scenario.source, world.time(), state(kX), state(kY)));
    }
    objects = world.Perceive(state, horizon);
    timing.perception_planning += Seconds(t_perceive, Clock::now());

    sr.time = world.time();
    sr.ego = state;
    sr.speed = speed;
    sr.collisions = world.EgoCollisions();
    for (const TrackedObject& o : objects) sr.agents.push_back({o.id, o.object_class, o.box});
    rec.steps.push_back(std::move(sr));
    ++timing.steps;
  }
  timing.simulated = timing.steps * horizon.Ts;
  result.solver_failures = controller.failures();
  return result;
}

}  // namespace clearance::sim
