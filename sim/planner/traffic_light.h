#pragma once
// Traffic lights: where the planner stops for one (docs/planner.md "Traffic lights"). The
// world tells the signal of the link by which the route enters a junction, named by the link's
// first internal lane (SumoWorld: SUMO's controlled links and their red-yellow-green state);
// the planner stops before the junction while that signal says stop.

#include <functional>
#include <string>

#include "route_path.h"

namespace clearance::sim {

/// SUMO's signal character for entering a junction by `internal_lane` (r red, y yellow, u
/// red-yellow, G/g green, s green after stopping, o/O off), '\0' where no light controls it.
using SignalQuery = std::function<char(const std::string& internal_lane)>;

/// Gap kept between the front bumper and the stop line [m].
constexpr double kStopLineGap = 1.0;

/// The rear-axle arc length at which to be stopped for a traffic light, +∞ for none: the first
/// junction ahead of the front bumper (within `lookahead` of it) whose entering link shows red,
/// yellow or red-yellow, if the ego, at `speed` and braking at `decel`, can still stop before it
/// comfortably (to within 0.5 m, as for a lane change's gap). A light it can no longer stop for
/// it drives through, like a driver past the point of no return at yellow. `s0`: the ego's
/// rear-axle arc length, `front`: rear axle to front bumper.
double TrafficLightStop(const RoutePath& path, const SignalQuery& signal, double s0, double front, double speed,
                        double decel, double lookahead);

}  // namespace clearance::sim
