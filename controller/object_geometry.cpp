#include "object_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "angles.h"
#include "errors.h"

namespace clearance {

std::array<Eigen::Vector2d, 4> BoxCorners(const OrientedBox& b) {
  const double c = std::cos(b.heading), s = std::sin(b.heading);
  auto at = [&](double fl, double fw) {
    return Eigen::Vector2d(b.x + fl * b.length * c - fw * b.width * s, b.y + fl * b.length * s + fw * b.width * c);
  };
  return {at(-0.5, -0.5), at(0.5, -0.5), at(0.5, 0.5), at(-0.5, 0.5)};
}

bool BoxesIntersect(const OrientedBox& a, const OrientedBox& b) {
  const auto ca = BoxCorners(a), cb = BoxCorners(b);
  for (const double h : {a.heading, a.heading + kPi / 2, b.heading, b.heading + kPi / 2}) {
    const double ux = std::cos(h), uy = std::sin(h);
    double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
    for (const Eigen::Vector2d& p : ca) {
      const double d = p.x() * ux + p.y() * uy;
      amin = std::min(amin, d);
      amax = std::max(amax, d);
    }
    for (const Eigen::Vector2d& p : cb) {
      const double d = p.x() * ux + p.y() * uy;
      bmin = std::min(bmin, d);
      bmax = std::max(bmax, d);
    }
    if (amax < bmin || bmax < amin) return false;
  }
  return true;
}

BoxExtent ExtentInFrame(const OrientedBox& box, double ox, double oy, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  BoxExtent e{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (const Eigen::Vector2d& corner : BoxCorners(box)) {
    const double px = corner.x() - ox;
    const double py = corner.y() - oy;
    const double lon = px * c + py * s;
    const double lat = -px * s + py * c;
    e.lon_min = std::min(e.lon_min, lon);
    e.lon_max = std::max(e.lon_max, lon);
    e.lat_min = std::min(e.lat_min, lat);
    e.lat_max = std::max(e.lat_max, lat);
  }
  return e;
}

const char* ToString(ObjectClass c) {
  switch (c) {
    case ObjectClass::kPedestrian: return "pedestrian";
    case ObjectClass::kCyclist: return "cyclist";
    case ObjectClass::kCar: return "car";
    case ObjectClass::kStatic: return "static";
  }
  return "unknown";
}

ObjectClass ObjectClassFromString(const std::string& name) {
  for (ObjectClass c : kObjectClasses) {
    if (name == ToString(c)) return c;
  }
  throw InputError(fmt::format("unknown object class '{}' (known: pedestrian, cyclist, car, static)", name));
}

OrientedBox EgoFootprint::At(double x, double y, double heading) const {
  const double offset = 0.5 * length - rear_overhang;  // rear axle → box centre
  return {x + offset * std::cos(heading), y + offset * std::sin(heading), heading, length, width};
}

ObjectGap ComputeGap(const ReferencePose& ref, const EgoFootprint& ego, const OrientedBox& object) {
  const BoxExtent e = ExtentInFrame(object, ref.x, ref.y, ref.theta);
  ObjectGap gap;
  const double lat_centre = 0.5 * (e.lat_min + e.lat_max);
  gap.side = lat_centre >= 0.0 ? Side::kLeft : Side::kRight;
  const double half_width = 0.5 * ego.width;
  gap.d_ref = gap.side == Side::kLeft ? e.lat_min - half_width : -half_width - e.lat_max;
  if (e.lon_min > ego.front()) {
    gap.d_lon = e.lon_min - ego.front();
  } else if (e.lon_max < -ego.rear_overhang) {
    gap.d_lon = e.lon_max + ego.rear_overhang;
  } else {
    gap.d_lon = 0.0;
  }
  return gap;
}

double BoxDistance(const OrientedBox& a, const OrientedBox& b) {
  if (BoxesIntersect(a, b)) return 0.0;
  // Disjoint convex polygons: the nearest points include a corner of one of them.
  const auto ca = BoxCorners(a), cb = BoxCorners(b);
  auto to_edges = [](const Eigen::Vector2d& p, const std::array<Eigen::Vector2d, 4>& poly) {
    double d = INFINITY;
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector2d q = poly[i], e = poly[(i + 1) % 4] - q;
      const double len2 = e.squaredNorm();
      const double t = len2 > 0.0 ? std::clamp((p - q).dot(e) / len2, 0.0, 1.0) : 0.0;
      d = std::min(d, (p - q - t * e).norm());
    }
    return d;
  };
  double d = INFINITY;
  for (const Eigen::Vector2d& p : ca) d = std::min(d, to_edges(p, cb));
  for (const Eigen::Vector2d& p : cb) d = std::min(d, to_edges(p, ca));
  return d;
}

BoxSeparation Separation(const OrientedBox& a, const OrientedBox& b) {
  const BoxExtent e = ExtentInFrame(b, a.x, a.y, a.heading);
  BoxSeparation out;
  const double hl = 0.5 * a.length, hw = 0.5 * a.width;
  out.longitudinal_overlap = e.lon_max >= -hl && e.lon_min <= hl;
  out.lateral = std::max({0.0, e.lat_min - hw, -hw - e.lat_max});
  if (out.lateral == 0.0 && out.longitudinal_overlap) out.lateral = BoxDistance(a, b);
  return out;
}

}  // namespace clearance
