#pragma once
// Metrics of one closed-loop run, computed from its RunRecord (run_record.h): collisions,
// passing clearances (the paper's Fig. 6 measure), tube violations, comfort and solver counts.
// Deterministic: the same record gives the same numbers bit for bit. Wall-clock solve times
// are summarized separately (SolveTimeStats) and never enter RunMetrics.

#include <limits>
#include <string>
#include <vector>

#include "collision_events.h"
#include "comfort.h"
#include "object_geometry.h"
#include "oscillation.h"
#include "progress.h"
#include "road_compliance.h"
#include "run_record.h"
#include "time_to_collision.h"
#include "solvers/solve_time_stats.h"

namespace clearance::sim {

/// What counts as a pass.
struct PassSettings {
  /// An overlap interval is a pass only if its minimum lateral gap is at most this [m]
  /// (agents farther to the side are not "passed", they are just somewhere else).
  double max_lateral_gap = 4.0;
  /// A pass's comfort window: its overlap interval extended by this on each side [s].
  double window_extension = 1.0;
  void Validate(const std::string& where) const;
};

/// One pass of the ego by an agent: a maximal run of consecutive steps in which the agent is
/// recorded and its footprint overlaps the ego's longitudinally, in the ego's axes
/// (Separation(ego box, agent box), ego box = EgoFootprint::At(rear-axle pose)).
struct Pass {
  std::string agent;
  ObjectClass object_class = ObjectClass::kCar;
  Side side = Side::kLeft;   ///< side of the agent's centre in the ego's axes at closest approach
  double clearance = 0.0;    ///< minimum lateral gap between the footprints over the interval [m]
  double time = 0.0;         ///< time of that minimum (first step attaining it) [s]
  int step = 0;              ///< index of that step in RunRecord::steps
  int first_step = 0;        ///< first and last step of the overlap interval
  int last_step = 0;
  OrientedBox agent_box;     ///< the agent's footprint at closest approach
  double ego_speed = 0.0;    ///< at closest approach [m/s]
  /// Lateral comfort over the pass window (comfort.h): overlap interval ± window_extension.
  double max_abs_lateral_accel = 0.0;
  double max_abs_lateral_jerk = 0.0;
  double max_abs_yaw_rate = 0.0;
  double max_abs_yaw_accel = 0.0;
};

struct RunMetrics {
  int steps = 0;
  /// Distinct agents in collision: reported by SUMO (StepRecord::collisions) or whose
  /// footprint intersects the ego's footprint at some step (exact rectangle test).
  int collisions = 0;
  std::vector<std::string> collision_agents;  ///< sorted
  /// Each of them classified at its first step of contact (collision_events.h), ordered by
  /// (time, agent); and how many of those were the ego's fault by nuPlan's rule.
  std::vector<CollisionEvent> collision_events;
  int at_fault_collisions = 0;
  /// Smallest Pass::clearance; +infinity when there is no pass.
  double min_clearance = std::numeric_limits<double>::infinity();
  std::vector<Pass> passes;  ///< ordered by (time of closest approach, agent id)
  double max_tube_violation = 0.0;     ///< max_k max(0, e − e_max, e_min − e) [m]
  double max_abs_yaw_rate = 0.0;       ///< max |v κ| [rad/s]
  double max_abs_lateral_accel = 0.0;  ///< max |v² κ| [m/s²]
  /// max |(a_k − a_{k−1}) / Ts| over k ≥ 1, a = v² κ: backward difference of the recorded
  /// lateral acceleration [m/s³]. See metrics.cpp for its accuracy.
  double max_abs_lateral_jerk = 0.0;
  double rms_lateral_error = 0.0;      ///< sqrt(mean e²) [m]
  /// max |(v_k − v_{k−1}) / Ts| and max |(v_k − 2 v_{k−1} + v_{k−2}) / Ts²| of the recorded
  /// (true) speed [m/s², m/s³]: the mean acceleration over a step and a weighted mean jerk over
  /// two, so neither exceeds a bound the car's acceleration or jerk keeps.
  double max_abs_longitudinal_accel = 0.0;
  double max_abs_longitudinal_jerk = 0.0;
  Oscillation oscillation;             ///< sign changes of e and u per 10 s (oscillation.h)
  double duration = 0.0;               ///< simulated time, steps·Ts [s]
  double distance = 0.0;               ///< Σ speed·Ts: how far the ego drove [m]
  double final_speed = 0.0;            ///< the ego's speed at the last step [m/s]
  int solver_failures = 0;             ///< steps where the controller fell back
  double mean_iterations = 0.0;        ///< mean solver iterations per step
  /// Comfort over the whole run and over the union of the pass windows (comfort.h).
  ComfortMaxima comfort_run;
  ComfortMaxima comfort_passes;
  RoadCompliance road;                 ///< road_compliance.h
  TimeToCollision time_to_collision;   ///< time_to_collision.h
  Progress progress;                   ///< progress.h
};

/// InputError (naming the step and field) for a record that cannot be measured: Ts ≤ 0,
/// non-finite states, decreasing time.
RunMetrics ComputeMetrics(const RunRecord& record, const PassSettings& settings = {});

/// The wall-clock solve times of every step of a run [s]. Not deterministic: timing files only.
std::vector<double> SolveTimes(const RunRecord& record);

/// "left" / "right".
const char* SideName(Side side);
/// Inverse of SideName; InputError otherwise.
Side SideFromName(const std::string& name);

}  // namespace clearance::sim
