#pragma once
// Hand-built road models for the route-path and planner tests, for either traffic side.
// Lane layout as netconvert's guesses make it: index 0 sidewalk, 1 bike lane, 2 car lane, the
// kerb on the left of travel when lefthand (RoadModel::kerb_sign), on the right otherwise.

#include <cmath>
#include <string>
#include <vector>

#include "mpc_problem.h"
#include "object_geometry.h"
#include "road_model.h"
#include "observed_object.h"

namespace clearance::testing {

using sim::LaneGeometry;
using sim::Point;
using sim::Polyline;
using sim::RoadModel;

constexpr double kCarWidth = 3.2, kBikeWidth = 1.5, kWalkWidth = 2.0;

/// Adds a straight edge whose car lane runs along `car` (two points); bike lane and sidewalk
/// (optional) are offset toward the kerb. Returns the car lane id.
inline std::string AddEdge(RoadModel* road, const std::string& edge, const Polyline& car, bool bike = true,
                           bool sidewalk = true) {
  const Point d = (car.back() - car.front()).normalized();
  const Point kerb = road->kerb_sign() * Point(-d.y(), d.x());  // toward the kerb
  std::vector<LaneGeometry> lanes;
  auto offset = [&](double o) {
    Polyline p;
    for (const Point& q : car) p.push_back(q + o * kerb);
    return p;
  };
  if (sidewalk) {
    LaneGeometry w;
    w.sidewalk = true;
    w.allows_cars = false;
    w.width = kWalkWidth;
    w.shape = offset(0.5 * kCarWidth + (bike ? kBikeWidth : 0.0) + 0.5 * kWalkWidth);
    lanes.push_back(w);
  }
  if (bike) {
    LaneGeometry b;
    b.bike_lane = true;
    b.allows_cars = false;
    b.width = kBikeWidth;
    b.shape = offset(0.5 * kCarWidth + 0.5 * kBikeWidth);
    lanes.push_back(b);
  }
  LaneGeometry c;
  c.width = kCarWidth;
  c.shape = car;
  lanes.push_back(c);
  for (size_t i = 0; i < lanes.size(); ++i) {
    lanes[i].index = static_cast<int>(i);
    lanes[i].edge = edge;
    lanes[i].id = edge + "_" + std::to_string(i);
    road->edge_lanes[edge].push_back(lanes[i].id);
    road->lanes[lanes[i].id] = lanes[i];
  }
  return lanes.back().id;
}

/// A 100 m (by default) two-way street along x with the centre line at y = 0: edge "AB" toward
/// +x, "BA" back; car lanes AB_2 at y = kerb_sign·1.6, BA_2 at −kerb_sign·1.6.
inline RoadModel StraightStreet(bool lefthand, double length = 100.0, bool bike = true) {
  RoadModel road;
  road.lefthand = lefthand;
  const double k = road.kerb_sign();
  AddEdge(&road, "AB", {Point(0, k * 1.6), Point(length, k * 1.6)}, bike);
  AddEdge(&road, "BA", {Point(length, -k * 1.6), Point(0, -k * 1.6)}, bike);
  return road;
}

/// An L: edge "AJ" along +x from (0,0) to (50,0), a junction-internal lane ":J_0_0" turning by
/// a quarter circle of `radius` (left when turn = +1, right when −1) given as a coarse polyline
/// (`arc_points` points), then edge "JB" straight on for 80 m. Only the car lanes are connected.
inline RoadModel LJunction(bool lefthand, double turn, double radius = 20.0, int arc_points = 10) {
  RoadModel road;
  road.lefthand = lefthand;
  const std::string a = AddEdge(&road, "AJ", {Point(0, 0), Point(50, 0)});
  const Point end(50 + radius, turn * radius);
  const std::string b = AddEdge(&road, "JB", {end, end + Point(0, turn * 80.0)});
  LaneGeometry j;
  j.id = ":J_0_0";
  j.edge = ":J_0";
  j.internal = true;
  j.width = kCarWidth;
  const Point c(50, turn * radius);
  for (int i = 0; i < arc_points; ++i) {
    const double phi = 0.5 * 3.14159265358979323846 * i / (arc_points - 1);
    j.shape.push_back(c + radius * Point(std::sin(phi), -turn * std::cos(phi)));
  }
  j.successors = {b};
  j.via = {""};
  road.lanes[j.id] = j;
  road.lanes[a].successors = {b};
  road.lanes[a].via = {j.id};
  return road;
}

// Left-hand: edge E1 with a sidewalk and two car lanes (index 1 kerb-side at y = 4.8, index 2 at
// y = 1.6, along +x, `length` m); only lane 2 connects to E2 (straight on along y = 1.6).
inline RoadModel TwoLaneApproach(double length = 50.0) {
  RoadModel road;
  road.lefthand = true;
  auto lane = [&](const std::string& id, const std::string& edge, int index, double y, bool car) {
    LaneGeometry l;
    l.id = id;
    l.edge = edge;
    l.index = index;
    l.shape = {Point(0, y), Point(length, y)};
    l.sidewalk = !car;
    l.allows_cars = car;
    road.lanes[id] = l;
    road.edge_lanes[edge].push_back(id);
  };
  lane("E1_0", "E1", 0, 7.3, false);
  lane("E1_1", "E1", 1, 4.8, true);
  lane("E1_2", "E1", 2, 1.6, true);
  LaneGeometry e2;
  e2.id = "E2_0";
  e2.edge = "E2";
  e2.shape = {Point(length, 1.6), Point(length + 50, 1.6)};
  road.lanes[e2.id] = e2;
  road.edge_lanes["E2"] = {"E2_0"};
  road.lanes["E1_2"].successors = {"E2_0"};
  road.lanes["E1_2"].via = {""};
  return road;
}

/// A zebra crossing lane `id` from `a` to `b` (its centre line), `width` wide, as netconvert
/// builds one: junction-internal, pedestrians only.
inline void AddCrossing(RoadModel* road, const std::string& id, const Point& a, const Point& b, double width = 4.0) {
  LaneGeometry c;
  c.id = id;
  c.edge = id.substr(0, id.rfind('_'));
  c.internal = c.sidewalk = c.crossing = true;
  c.allows_cars = false;
  c.width = width;
  c.shape = {a, b};
  road->lanes[id] = c;
}

/// The tube bound on the kerb side and on the centre side, as magnitudes (positive toward that side).
inline double KerbBound(const Stage& st, double kerb_sign) { return kerb_sign > 0 ? st.e_lat_max : -st.e_lat_min; }
inline double CentreBound(const Stage& st, double kerb_sign) { return kerb_sign > 0 ? -st.e_lat_min : st.e_lat_max; }

/// An object as perception reports it: now at `box`, moving at `velocity`.
inline sim::ObservedObject MovingObject(const std::string& id, ObjectClass c, const OrientedBox& box,
                                        const Point& velocity, bool is_static = false) {
  sim::ObservedObject o;
  o.id = id;
  o.object_class = c;
  o.box = box;
  o.velocity = velocity;
  o.is_static = is_static;
  return o;
}

/// The same object advanced by time t at its velocity.
inline sim::ObservedObject Advance(const sim::ObservedObject& o, double t) {
  sim::ObservedObject a = o;
  a.box.x += o.velocity.x() * t;
  a.box.y += o.velocity.y() * t;
  return a;
}

}  // namespace clearance::testing
