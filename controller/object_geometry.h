#pragma once
// Gaps between the ego footprint placed on the reference and an object's footprint
// (docs/formulation.md, "Safety functions": d_ref and d_lon, both net of both footprints).

#include <array>
#include <string>

#include <Eigen/Core>

#include "tracking_error.h"

namespace clearance {

enum class ObjectClass { kPedestrian, kCyclist, kCar, kStatic };
constexpr ObjectClass kObjectClasses[] = {ObjectClass::kPedestrian, ObjectClass::kCyclist,
                                          ObjectClass::kCar, ObjectClass::kStatic};

/// "pedestrian", "cyclist", "car", "static".
const char* ToString(ObjectClass c);
/// Inverse of ToString; InputError for an unknown name.
ObjectClass ObjectClassFromString(const std::string& name);

/// A rectangle: centre [m], heading [rad, CCW from +x], length along the heading, width [m].
struct OrientedBox {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
  double length = 0.0;
  double width = 0.0;
};

/// The four corners of a box in polygon order: rear right, front right, front left, rear left.
std::array<Eigen::Vector2d, 4> BoxCorners(const OrientedBox& box);

/// True when the two rectangles intersect (separating-axis test; touching counts).
bool BoxesIntersect(const OrientedBox& a, const OrientedBox& b);

/// The ego's rectangle relative to its reference point (the rear-axle centre).
struct EgoFootprint {
  double length = 4.084;        ///< [m] (Renault Zoe)
  double width = 1.730;         ///< [m]
  double rear_overhang = 0.658; ///< rear-axle centre to rear bumper [m]

  double front() const { return length - rear_overhang; }  ///< rear axle to front bumper [m]
  /// The rectangle with the rear-axle centre at pose (x, y, heading).
  OrientedBox At(double x, double y, double heading) const;
};

/// Extent of a box's corners in the frame with origin (x, y) and longitudinal axis at angle
/// `theta` (lateral to its left) [m].
struct BoxExtent {
  double lon_min, lon_max, lat_min, lat_max;
};
BoxExtent ExtentInFrame(const OrientedBox& box, double x, double y, double theta);

enum class Side { kLeft, kRight };

struct ObjectGap {
  Side side = Side::kLeft;  ///< side of the object's centre relative to the reference
  double d_ref = 0.0;       ///< lateral gap to the ego footprint on the reference [m]; < 0 overlaps
  double d_lon = 0.0;       ///< longitudinal gap [m]: > 0 ahead, < 0 behind, 0 while overlapping
};

/// Gaps from the ego footprint at `ref` to `object`, measured in the reference's axes
/// (longitudinal along θ̄, lateral to its left) over the object's corners.
ObjectGap ComputeGap(const ReferencePose& ref, const EgoFootprint& ego, const OrientedBox& object);

/// The distance between two rectangles [m]: 0 when they intersect (touching counts).
double BoxDistance(const OrientedBox& a, const OrientedBox& b);

/// Lateral gap between two boxes in the axes of `a`, and whether they overlap longitudinally in
/// those axes. Used to measure passing clearance. Where their lateral extents overlap but the
/// boxes do not touch (b turned across a corner of a), the gap is BoxDistance instead, so that
/// 0 means touching.
struct BoxSeparation {
  double lateral = 0.0;
  bool longitudinal_overlap = false;
};
BoxSeparation Separation(const OrientedBox& a, const OrientedBox& b);

}  // namespace clearance
