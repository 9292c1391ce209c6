#include "stage_builder.h"

#include <stdexcept>

#include <fmt/format.h>

#include "tube_builder.h"

namespace clearance::sim {

StageRoad RoadAt(const PathSample& p, double o, const PlannerSettings& settings, int open_side) {
  StageRoad rd;
  rd.left_edge = p.left_edge - o;
  rd.right_edge = p.right_edge - o;
  rd.left_reach = rd.left_strip = rd.left_edge;
  rd.right_reach = rd.right_strip = rd.right_edge;
  if (p.left_beyond == Beyond::kBikeLane && settings.allow_bike_lane) {
    rd.left_edge = rd.left_reach = rd.left_strip = p.left_far - o;
  } else if (p.left_beyond == Beyond::kDrivable) {
    rd.left_strip = p.left_far - o;
    rd.left_reach = std::min(rd.left_strip, rd.left_edge + settings.oncoming_reach);
  }
  if (p.right_beyond == Beyond::kBikeLane && settings.allow_bike_lane) {
    rd.right_edge = rd.right_reach = rd.right_strip = p.right_far - o;
  } else if (p.right_beyond == Beyond::kDrivable) {
    rd.right_strip = p.right_far - o;
    rd.right_reach = std::max(rd.right_strip, rd.right_edge - settings.oncoming_reach);
  }
  if (open_side > 0 && p.left_beyond == Beyond::kDrivable) rd.left_reach = rd.left_strip;
  if (open_side < 0 && p.right_beyond == Beyond::kDrivable) rd.right_reach = rd.right_strip;
  rd.junction_weight = JunctionWeight(p.junction_distance, settings.junction_taper);
  return rd;
}

StagePlan BuildStages(const RoutePath& path, const ReferenceShift& shift, const PlannerSettings& settings,
                      const EgoFootprint& ego, const SpeedPlan& speed, const std::vector<PredictedObject>& objects,
                      const ObjectSelection& selection, const OvertakeManoeuvre* overtake) {
  const size_t n = speed.s.size();
  std::vector<ReferencePose> refs(n);
  std::vector<StageRoad> roads(n);
  StagePlan out;
  out.shift.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const double sk = speed.s[k];
    refs[k] = shift.Pose(sk, settings.path.max_curvature);
    out.shift[k] = shift.Offset(sk);
    const int open = overtake != nullptr && overtake->Covers(sk) ? (overtake->shift > 0.0 ? 1 : -1) : 0;
    roads[k] = RoadAt(path.SampleAt(sk), out.shift[k], settings, open);
  }
  const std::vector<TubeBounds> tube = BuildTube(refs, roads, ego, objects, settings.tube);
  std::vector<StageRoom> room(n);
  for (size_t k = 0; k < n; ++k) room[k] = StageRoom{tube[k].e_min, tube[k].e_max, speed.v[k]};
  out.selection = SelectObjects(refs, ego, objects, selection.safety, selection.biasing.s_target, &room);

  out.stages.resize(n);
  for (size_t k = 0; k < n; ++k) {
    Stage& st = out.stages[k];
    st.v = speed.v[k];
    st.ref = refs[k];
    st.e_lat_min = tube[k].e_min;
    st.e_lat_max = tube[k].e_max;
    if (tube[k].e_min > tube[k].e_max) {  // BuildTube guarantees this never happens
      throw std::logic_error(fmt::format("planner: inverted tube at stage {}", k));
    }
    if (selection.biasing.enabled) {
      st.left = out.selection[k].left;
      st.right = out.selection[k].right;
    }
    out.tube_collapsed = out.tube_collapsed || tube[k].collapsed;
  }
  return out;
}

}  // namespace clearance::sim
