#include "object_selector.h"

#include <fmt/format.h>

#include "errors.h"
#include "validation.h"

namespace clearance {

void SafetySettings::Validate(const std::string& where) const {
  for (ObjectClass c : kObjectClasses) For(c).Validate(fmt::format("{}.{}", where, ToString(c)));
  longitudinal.Validate(where + ".longitudinal");
  if (!(drop_tolerance >= 0.0 && drop_tolerance < 1.0)) {
    FailField(where + ".drop_tolerance", "must be in [0, 1)", drop_tolerance);
  }
  RequireNonNegative(in_line_min_speed, where + ".in_line_min_speed");
  RequireNonNegative(standing_speed, where + ".standing_speed");
}

std::vector<StageSelection> SelectObjects(const std::vector<ReferencePose>& refs, const EgoFootprint& ego,
                                          const std::vector<PredictedObject>& objects,
                                          const SafetySettings& safety, double s_target,
                                          const std::vector<StageRoom>* room) {
  std::vector<StageSelection> out(refs.size());
  for (size_t k = 0; k < refs.size(); ++k) {
    const double threshold = (1.0 - safety.drop_tolerance) * s_target;
    double best_left = threshold, best_right = threshold;
    const StageRoom* r = room != nullptr && k < room->size() ? &(*room)[k] : nullptr;
    const bool skip_in_line = r != nullptr && r->v >= safety.in_line_min_speed;
    const bool standing = r != nullptr && r->v < safety.standing_speed;
    for (size_t i = 0; i < objects.size(); ++i) {
      const PredictedObject& o = objects[i];
      if (k >= o.footprints.size()) continue;
      const ObjectGap gap = ComputeGap(refs[k], ego, o.footprints[k]);
      // In line: the largest lateral gap the ego can have from it inside the tube is < 0.
      if (skip_in_line && (gap.side == Side::kLeft ? gap.d_ref - r->e_min : gap.d_ref + r->e_max) < 0.0) continue;
      if (standing && gap.d_lon > 0.0) continue;  // ahead of the standing ego
      const LateralSafety& f = safety.For(o.object_class);
      const double s_lon = safety.longitudinal.Value(gap.d_lon, s_target);
      const double value = f.Value(gap.d_ref, s_target) + s_lon;
      double& best = gap.side == Side::kLeft ? best_left : best_right;
      if (value >= best) continue;
      best = value;
      const SideObject chosen{gap.d_ref, s_lon, f};
      if (gap.side == Side::kLeft) {
        out[k].left = chosen;
        out[k].left_object = static_cast<int>(i);
      } else {
        out[k].right = chosen;
        out[k].right_object = static_cast<int>(i);
      }
    }
  }
  return out;
}

void ApplySelection(const std::vector<StageSelection>& selection, MpcProblem* problem) {
  for (size_t k = 0; k < selection.size() && k < problem->stages.size(); ++k) {
    problem->stages[k].left = selection[k].left;
    problem->stages[k].right = selection[k].right;
  }
}

}  // namespace clearance
