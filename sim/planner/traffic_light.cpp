#include "traffic_light.h"

#include <limits>

namespace clearance::sim {

double TrafficLightStop(const RoutePath& path, const SignalQuery& signal, double s0, double front, double speed,
                        double decel, double lookahead) {
  const double none = std::numeric_limits<double>::infinity();
  if (!signal) return none;
  const std::vector<RoutePiece>& pieces = path.pieces();
  for (size_t i = 1; i < pieces.size(); ++i) {
    const RoutePiece& p = pieces[i];
    if (!p.internal || pieces[i - 1].internal) continue;  // the first internal lane of a junction
    const double room = p.s_begin - (s0 + front) - kStopLineGap;  // rear-axle travel to the stop point
    if (p.s_begin < s0 + front) continue;  // the front is in (or past) this junction already
    if (room > lookahead) break;
    const char c = signal(p.lane);
    if (c != 'r' && c != 'y' && c != 'u') continue;
    if (speed * speed / (2.0 * decel) <= room + 0.5) return s0 + room;
  }
  return none;
}

}  // namespace clearance::sim
