#include "closed_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "delay_compensation.h"
#include "ego_sensor.h"
#include "errors.h"
#include "files.h"
#include "interrupt.h"
#include "object_sensor.h"
#include "plant_config.h"
#include "planner.h"
#include "problem_json.h"
#include "receding_horizon_controller.h"

namespace clearance::sim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// min(s_target, f_s(gap from the ego's actual lateral position) + s_lon) for one side.
double SideBound(const std::optional<SideObject>& o, double gap_change, double s_target) {
  if (!o) return s_target;
  return std::min(s_target, o->safety.Value(o->d_ref + gap_change, s_target) + o->s_lon);
}

// The step's record from what was planned and solved (before the plant moves the ego).
StepRecord Record(const State& state, const Stage& st0, const StageSelection& sel0,
                  const std::vector<ObservedObject>& objects, const ControlOutput& control,
                  const BiasingSettings& biasing) {
  StepRecord sr;
  sr.e_lat = ComputeTrackingError(state, st0.ref).lateral;
  sr.e_lat_min = st0.e_lat_min;
  sr.e_lat_max = st0.e_lat_max;
  sr.reference = st0.ref;
  if (sel0.left_object >= 0) sr.left_object = objects[sel0.left_object].id;
  if (sel0.right_object >= 0) sr.right_object = objects[sel0.right_object].id;
  sr.s_left = SideBound(sel0.left, -sr.e_lat, biasing.s_target);
  sr.s_right = SideBound(sel0.right, sr.e_lat, biasing.s_target);
  sr.s = biasing.enabled && !control.fallback && control.result.z.s.size() > 0 ? control.result.z.s(0)
                                                                              : biasing.s_target;
  sr.u = control.u;
  sr.solve_time = control.result.solve_time;
  sr.iterations = control.result.iterations;
  sr.solver_fallback = control.fallback;
  return sr;
}

}  // namespace

ClosedLoopResult RunClosedLoop(const Scenario& scenario, World& world, const ClosedLoopOptions& options) {
  const Clock::time_point setup_start = Clock::now();
  ClosedLoopResult result;
  result.route = scenario.ego.route;
  RunRecord& rec = result.record;
  const Horizon horizon{60, options.step_length};
  const ControllerConfig& cc = scenario.controller;

  if (!options.record_problems_dir.empty()) CreateDirectories(options.record_problems_dir, "--record-problems directory");

  std::unique_ptr<Planner> planner_ptr;
  try {
    planner_ptr = std::make_unique<Planner>(world.road(), scenario.ego.route, scenario.planner, options.ego, horizon,
                                            ObjectSelection{cc.safety, cc.biasing}, scenario.ego.start_pos,
                                            SteeringLimitsOf(cc), cc.vehicle);
  } catch (const InputError& e) {
    // The planner names route[i] (the route is the scenario's ego.route).
    const std::string what = e.what();
    throw InputError(fmt::format("{}: {}{}", scenario.source.empty() ? "scenario" : scenario.source,
                                 what.rfind("route", 0) == 0 ? "ego." : "", what));
  }
  Planner& planner = *planner_ptr;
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
  rec.target_speed = scenario.planner.target_speed;

  MpcProblem problem;
  problem.horizon = horizon;
  problem.vehicle = cc.vehicle;
  problem.weights = cc.weights;
  problem.biasing = cc.biasing;
  problem.comfort = cc.comfort;
  std::vector<double> predicted_e_lat;  // the last solve's e_0..e_N, for speed_from_safety

  // The car (sim/plant), what the controller sees of it and of the agents (sim/sensing), and
  // the controller's delay compensation. By default: the MPC's own model, the truth, none.
  const std::unique_ptr<Plant> plant = MakePlant(scenario.plant, cc.vehicle.tau, world.ego_start(), world.ego_start_speed());
  EgoSensor ego_sensor(scenario.sensing, scenario.seed, horizon.Ts);
  ObjectSensor object_sensor(scenario.sensing, scenario.seed, horizon.Ts);
  DelayCompensation delay_compensation(cc.delay_compensation, horizon.Ts);
  const bool speed_is_state = scenario.plant.longitudinal.enabled;
  State state = plant->state();  // the truth
  double speed = plant->speed();
  double speed_reference = speed;  // the planner's last speed command
  const int steps = static_cast<int>(std::lround(scenario.duration / horizon.Ts));
  if (steps < 1) {
    throw InputError(fmt::format("{}: duration: must be at least one control step ({} s), got {}",
                                 scenario.source.empty() ? "scenario" : scenario.source, horizon.Ts,
                                 scenario.duration));
  }
  ClosedLoopTiming& timing = result.timing;
  timing.setup = Seconds(setup_start, Clock::now());
  result.end_reason = "duration";

  // Where and when the ego last went off the world's lanes, while it is off them.
  struct OffNetwork {
    double time, x, y;
  };
  std::optional<OffNetwork> off_network_since;

  Clock::time_point t = Clock::now();
  std::vector<ObservedObject> truth = world.Perceive(state);
  std::vector<ObservedObject> objects = object_sensor.Sense(truth, state);
  timing.perception_planning += Seconds(t, Clock::now());

  for (int step = 0; step < steps; ++step) {
    ThrowIfInterrupted();
    t = Clock::now();
    const EgoMeasurement measured = ego_sensor.Measure(state, speed);
    PlannerInput in;
    in.time = world.time();
    in.ego = measured.state;
    in.signal = [&world](const std::string& lane) { return world.LinkSignal(lane); };
    // With longitudinal dynamics the planner continues its previous speed plan while the car
    // follows it (longitudinal_dynamics.h), else it plans from the measured speed.
    in.speed = speed_is_state && std::abs(measured.speed - speed_reference) <= scenario.plant.longitudinal.replan_threshold
                   ? speed_reference
                   : measured.speed;
    in.objects = objects;
    in.predicted_e_lat = predicted_e_lat;
    PlannerOutput plan = planner.Plan(in);
    if (plan.route_remaining <= 0.0) {
      result.end_reason = "route_end";
      break;
    }
    problem.x0 = measured.state;
    problem.stages = std::move(plan.stages);
    const Stage stage0 = problem.stages[0];  // now, before any compensation: for the record
    delay_compensation.Apply(&problem);
    const Clock::time_point t_solve = Clock::now();
    timing.perception_planning += Seconds(t, t_solve);

    if (!options.record_problems_dir.empty()) {
      WriteJsonFile(fmt::format("{}/step_{:06d}.json", options.record_problems_dir, step), ProblemToJson(problem));
    }
    const ControlOutput control = controller.Step(problem);
    delay_compensation.Sent(control.u);
    predicted_e_lat.assign(control.result.e_lat.data(), control.result.e_lat.data() + control.result.e_lat.size());
    if (control.fallback) predicted_e_lat.clear();
    const Clock::time_point t_plant = Clock::now();
    timing.solving += Seconds(t_solve, t_plant);
    world.ShowPlan(problem.stages, control.fallback ? std::vector<State>{} : control.result.x);

    StepRecord sr = Record(state, stage0, plan.selection[0], objects, control, cc.biasing);
    sr.measured = measured.state;
    sr.measured_speed = measured.speed;
    speed_reference = plan.speed_command;
    plant->Step(control.u, SpeedCommand{in.speed, plan.speed_command}, horizon.Ts);
    state = plant->state();
    speed = plant->speed();
    const Clock::time_point t_world = Clock::now();
    timing.plant += Seconds(t_plant, t_world);
    world.HintEgoLane(plan.lane);
    world.CommandEgo(state, speed);
    world.Step();
    for (const ObservedObject& o : world.AllAgents()) {
      sr.traffic.push_back({o.id, o.object_class, o.box, o.velocity});
    }
    const Clock::time_point t_perceive = Clock::now();
    timing.world += Seconds(t_world, t_perceive);

    if (world.EgoOnNetwork()) {
      off_network_since.reset();
    } else if (!off_network_since) {
      off_network_since = OffNetwork{world.time(), state(kX), state(kY)};
    } else if (world.time() - off_network_since->time > kOffNetworkGrace - 1e-9) {
      throw std::runtime_error(fmt::format(
          "{}: the ego left the network at t = {:.2f} s, rear axle at ({:.2f}, {:.2f}), and stayed off it for {} s; "
          "check ego.route",
          scenario.source, off_network_since->time, off_network_since->x, off_network_since->y, kOffNetworkGrace));
    }
    truth = world.Perceive(state);
    objects = object_sensor.Sense(truth, state);
    timing.perception_planning += Seconds(t_perceive, Clock::now());

    sr.time = world.time();
    sr.ego = state;
    sr.speed = speed;
    sr.collisions = world.EgoCollisions();
    for (const ObservedObject& o : truth) sr.agents.push_back({o.id, o.object_class, o.box, o.velocity});
    rec.steps.push_back(std::move(sr));
    ++timing.steps;
  }
  rec.end_reason = result.end_reason;
  timing.simulated = timing.steps * horizon.Ts;
  result.solver_failures = controller.failures();
  return result;
}

}  // namespace clearance::sim
