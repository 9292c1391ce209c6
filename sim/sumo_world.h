#pragma once
// The SUMO side of the closed loop, and the only place that includes libsumo.
//
// SumoWorld starts SUMO in-process with a scenario's map and seed (0.05 s steps), inserts the
// scenario's agents (standing and walking pedestrians, cyclists, cars, parked cars at exact
// spots) and the ego, which it moves every step with moveToXY so that the other agents see it
// and react to it. It reads every vehicle and person as a TrackedObject (class, oriented
// footprint, velocity, constant-velocity prediction over the horizon), reports collisions with
// the ego, and builds the RoadModel from the loaded net.
//
// Conventions at this boundary (FORMULATION.md): SUMO's vehicle position is the centre of the
// front bumper and its angle is degrees clockwise from north; our ego state is the rear-axle
// centre with θ counter-clockwise from +x: θ = π/2 − rad(angle). A person's SUMO position is
// taken as the centre of its footprint (persons are under 0.5 m long).
//
// libsumo is global: only one SumoWorld may exist at a time in a process.

#include <memory>
#include <string>
#include <vector>

#include "mpc_problem.h"
#include "object_geometry.h"
#include "road_model.h"
#include "scenario.h"
#include "tracked_object.h"

namespace clearance::sim {

struct SumoWorldSettings {
  double step_length = 0.05;        ///< SUMO step and control period [s]
  double perception_range = 80.0;   ///< objects farther from the ego's rear axle are not reported [m]
  int warmup_steps = 2;             ///< SUMO steps before the ego appears (parked cars settle) [-]
  std::string pedestrian_model = "striping";  ///< SUMO --pedestrian.model
  void Validate(const std::string& where) const;
};

/// A point of a polyline at arc length `s` (clamped to the polyline) and its direction [rad].
struct PolylinePoint {
  Point point = Point::Zero();
  double heading = 0.0;
};
PolylinePoint PointAlong(const Polyline& line, double s);

/// Length of a polyline [m].
double PolylineLength(const Polyline& line);

/// SUMO navigation angle [deg, clockwise from north] ↔ our heading [rad, CCW from +x].
double HeadingFromSumoAngle(double angle_deg);
double SumoAngleFromHeading(double heading);

class SumoWorld {
 public:
  /// Starts SUMO with `scenario` (its map, agents and ego) and `seed`. InputError naming the
  /// scenario file and field for a route or lane that is not in the map, a route that is not
  /// connected, an ego that starts off the network, or SUMO refusing its configuration.
  SumoWorld(const Scenario& scenario, unsigned seed, const EgoFootprint& ego,
            const SumoWorldSettings& settings = {});
  ~SumoWorld();  ///< closes SUMO and removes the generated files
  SumoWorld(const SumoWorld&) = delete;
  SumoWorld& operator=(const SumoWorld&) = delete;

  const RoadModel& road() const;
  /// Time since the ego was inserted [s]; 0 at construction.
  double time() const;
  /// The ego's rear-axle state at time 0 (κ = κ_des = 0) and its speed [m/s].
  const State& ego_start() const;
  double ego_start_speed() const;

  /// The ego's rear-axle pose and speed for the next step (t + Ts): applied by Step().
  void CommandEgo(const State& next, double speed);
  /// Advances SUMO by one step, placing the ego at the commanded pose.
  void Step();

  /// Every vehicle and person within perception range of `ego` (rear-axle state), sorted by id,
  /// with N+1 constant-velocity footprints at t + k·Ts (parked and standing agents stay put).
  std::vector<TrackedObject> Perceive(const State& ego, const Horizon& horizon) const;

  /// Agents in collision with the ego after the last step: reported by SUMO, or whose
  /// footprint intersects the ego's footprint at the commanded pose. Sorted, unique.
  std::vector<std::string> EgoCollisions() const;

  /// SUMO lane the ego is on, "" when it is off the network.
  std::string EgoLane() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace clearance::sim
