#pragma once
// The paper's "most constraining object" rule (docs/formulation.md, "Object selection"): at each
// stage and side, among the objects on that side, the one minimizing f_s(d_ref) + s_lon;
// objects whose value is ≥ s_target are too far to matter and dropped (up to drop_tolerance).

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
  /// then skips it; the selection for biasing still sees it).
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

  const LateralSafety& For(ObjectClass c) const { return lateral[static_cast<int>(c)]; }
  LateralSafety& For(ObjectClass c) { return lateral[static_cast<int>(c)]; }
  void Validate(const std::string& where) const;
};

struct StageSelection {
  std::optional<SideObject> left, right;
  int left_object = -1;   ///< index into the object list, −1 when none
  int right_object = -1;
};

/// Selection for every stage of `refs` (N+1 reference poses).
std::vector<StageSelection> SelectObjects(const std::vector<ReferencePose>& refs, const EgoFootprint& ego,
                                          const std::vector<PredictedObject>& objects,
                                          const SafetySettings& safety, double s_target);

/// Copies the selection into the problem's stages.
void ApplySelection(const std::vector<StageSelection>& selection, MpcProblem* problem);

}  // namespace clearance
