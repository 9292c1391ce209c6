#pragma once
// The ego in SUMO: inserted on the first edge of its route at the scenario's start position,
// offset and speed, under external control (speed mode and lane-change mode 0), then placed
// every step with moveToXY at the pose the closed loop commands, so that the other agents see
// it and react to it. SUMO's position is the front-bumper centre, ours the rear-axle centre.

#include <string>
#include <vector>

#include "object_geometry.h"
#include "scenario_placement.h"
#include "vehicle_model.h"

namespace clearance::sim {

inline constexpr const char* kEgoId = "ego";

/// An additional file for SUMO defining the ego's base vehicle type: a passenger car that SUMO
/// never teleports, whatever `--time-to-teleport` says for the traffic (vType attribute
/// timeToTeleport, SUMO ≥ 1.15): the ego standing at a long red light is the controller's
/// decision, not a jam. Load it before AddEgo.
void WriteEgoType(const std::string& path);

struct EgoStart {
  State state = State::Zero();  ///< rear axle, κ = κ_des = 0
  double speed = 0.0;           ///< [m/s]
};

/// The ego's route in SUMO and how its pose is mapped onto SUMO's lanes.
///
/// Route: a window of the planned route (ego.route), the edge the ego is on with the one before
/// and the one after, moved on when the ego enters the next edge. With it SUMO's foes at the next
/// junction see where the ego goes (and yield to it by the link's priority). The whole route is
/// not given: along a route that passes a junction twice, SUMO 1.15's route-bound matching may
/// put the ego onto that junction's lane of the later pass while keeping the earlier route
/// position, and libsumo then aborts on an assertion (MSVehicle::updateBestLanes; seen on
/// generated Braunschweig routes). Three edges cannot hold a junction twice.
///
/// Matching: while the ego's front is on the planner's lane, SUMO maps it only onto the route
/// (moveToXY keepRoute 3, exact pose). Mapped onto any lane (keepRoute 2) near and in junctions,
/// where the lanes of different connections overlap and the distance counts more than the lane
/// hint, SUMO put it on other connections' lanes and replaced its route by those two edges, so
/// that at every later junction its foes no longer saw it coming. With the front off the planner's
/// lane (overtaking through the oncoming lane) any lane is allowed, the planner's lane as the hint,
/// so that the ego is on the oncoming lane in SUMO; SUMO then replaces its route by that edge, and
/// the window is given again once the ego is back on its route (also when SUMO replaced it while
/// the ego stayed on a route edge or in a junction: SUMO's route is compared with the window after
/// every step). SUMO keeps a vehicle on a lane only while its front is within half the lane's
/// width plus half its own of the centreline; after a step that left the ego off the network that
/// way (its nose past the kerb at a tight corner), its front is held at that limit off the
/// planner's lane.
class SumoEgo {
 public:
  explicit SumoEgo(std::vector<std::string> planned) : planned_(std::move(planned)) {}
  /// The edges SUMO is given as the ego's route now.
  std::vector<std::string> Window() const;
  /// Places the ego's rear axle at `pose` with speed `speed` for the next step; `lane` (optional)
  /// is the planner's route lane at the ego's front, SUMO's edge and lane hint.
  void Move(const State& pose, double speed, const EgoFootprint& footprint, double match_range,
            const LaneGeometry* lane = nullptr) const;
  /// After a SUMO step: follows where SUMO has the ego (moves the window on at the next edge, gives
  /// it again after SUMO replaced it, notes a step off the network).
  void Follow();
  /// The last step (Follow) left the ego off the network (no lane in SUMO).
  bool off_network() const { return off_; }

 private:
  std::vector<std::string> planned_;
  std::size_t index_ = 0;  ///< planned_[index_]: the edge the ego is on, or the last it was on
  bool replaced_ = false;  ///< SUMO replaced the ego's route (matched it onto an edge off the route)
  bool off_ = false;       ///< the last step left the ego off the network
  int routes_ = 0;         ///< routes given to SUMO after the first (for their ids)
};

/// Checks ego.route and ego.start_pos against the network, computes the start pose and adds
/// the ego to SUMO (it appears with the next step) with `sumo_ego`'s window as its route.
/// InputError naming the field otherwise.
EgoStart AddEgo(const ScenarioPlacement& placement, const EgoFootprint& footprint, const SumoEgo& sumo_ego);

/// Whether SUMO has inserted the ego (it is in the simulation).
bool EgoInserted();

/// After the insertion step: InputError naming ego.start_pos / ego.start_speed when SUMO did
/// not insert the ego (e.g. too fast for a junction ahead, or no room at the start).
/// `sumo_said`: what SUMO printed during the insertion step (its reason), appended to the message;
/// `waited`: how long the caller let SUMO retry [s].
void CheckEgoInserted(const ScenarioPlacement& placement, const std::string& sumo_said = "", double waited = 0.0);

}  // namespace clearance::sim
