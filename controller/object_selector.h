#pragma once
// The paper's "most constraining object" rule (docs/formulation.md, "Object selection"): at each
// stage and side, among the objects on that side, the one minimizing f_s(d_ref) + s_lon;
// objects whose value is ≥ s_target are too far to matter and dropped (up to drop_tolerance).
// Given what the ego can do at each stage (StageRoom), road users in line with it are left out
// (docs/formulation.md, "Objects in line"), and so is what lies ahead of it where it stands
// ("Objects ahead of a standing ego").

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "mpc_problem.h"
#include "object_geometry.h"

namespace clearance {

/// An object as perception/prediction hands it over: class and one footprint per stage.
struct PredictedObject {
  std::string id;
  ObjectClass object_class = ObjectClass::kCar;
  std::vector<OrientedBox> footprints;  ///< N+1 entries, stage k at time k·Ts
  /// False for a road user that follows the ego in its lane: keeping clear is the follower's job,
  /// and no lateral move gets the ego out of the way of one driving up behind it (BuildTube
  /// then skips it; the selection for biasing leaves it out only as any road user in line).
  bool cuts_tube = true;
};

/// f_s parameters per class and the longitudinal safety function.
struct SafetySettings {
  std::array<LateralSafety, 4> lateral = {LateralSafety{3.0, 1.2}, LateralSafety{3.0, 1.2},
                                          LateralSafety{3.0, 0.9}, LateralSafety{3.0, 0.7}};
  LongitudinalSafety longitudinal;
  /// Objects with f_s(d_ref) + s_lon ≥ (1 − drop_tolerance)·s_target are dropped. The sigmoid
  /// only approaches s_target asymptotically, so the literal rule (≥ s_target) would keep every
  /// object on the map; the bound such an object imposes costs at most α·(drop_tolerance·s_target)².
  double drop_tolerance = 1e-3;
  /// At a stage planned at least this fast [m/s], an object that overlaps the ego's footprint
  /// laterally wherever in the tube the ego is (in line with it: a leader or follower) is not
  /// selected (SelectObjects with StageRoom). Slower, it still is: there its s_lon holds s, and
  /// freed from it biasing moved a crawling ego toward a free oncoming lane, where it could not
  /// get back in time for the next oncoming car (README, "Why biasing gains so little here").
  double in_line_min_speed = 3.0;
  /// A stage planned slower than this [m/s] has the ego standing: an object ahead of it there is
  /// not selected (SelectObjects with StageRoom). The ego passes nothing while it stands and
  /// cannot move sideways, so such stages would only pull the place where it stops sideways —
  /// braking for a zebra, biasing steered away from the pedestrians about to cross in front.
  double standing_speed = 0.1;

  const LateralSafety& For(ObjectClass c) const { return lateral[static_cast<int>(c)]; }
  LateralSafety& For(ObjectClass c) { return lateral[static_cast<int>(c)]; }
  void Validate(const std::string& where) const;
};

struct StageSelection {
  std::optional<SideObject> left, right;
  int left_object = -1;   ///< index into the object list, −1 when none
  int right_object = -1;
};

/// What the ego can do at one stage: its tube and its planned speed.
struct StageRoom {
  double e_min = 0.0, e_max = 0.0;  ///< [m]
  double v = 0.0;                   ///< [m/s]
};

/// Selection for every stage of `refs` (N+1 reference poses). With `room` (N+1 entries), an
/// object in line with the ego at a stage planned at least `safety.in_line_min_speed` fast is
/// not selected there: it overlaps the ego's footprint laterally at every e in [e_min, e_max],
/// so f_s of it is ~0 whatever the ego does, and its bound s ≤ s_lon would hold the one safety
/// variable below every object beside the ego, leaving no lateral reason to keep clear of them.
/// At a stage planned slower than `safety.standing_speed`, an object ahead (d_lon > 0) is not
/// selected either; one beside the standing ego still is.
std::vector<StageSelection> SelectObjects(const std::vector<ReferencePose>& refs, const EgoFootprint& ego,
                                          const std::vector<PredictedObject>& objects,
                                          const SafetySettings& safety, double s_target,
                                          const std::vector<StageRoom>* room = nullptr);

/// Copies the selection into the problem's stages.
void ApplySelection(const std::vector<StageSelection>& selection, MpcProblem* problem);

}  // namespace clearance
