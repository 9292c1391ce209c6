#include "sumo_network.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>
#include <libsumo/libsumo.h>

namespace clearance::sim {
namespace {

// The `lefthand` attribute of the net's root element (libsumo has no getter).
bool ReadLefthand(const std::string& net_file) {
  std::ifstream in(net_file);
  std::string chunk, text;
  while (std::getline(in, chunk)) {
    text += chunk + '\n';
    const size_t open = text.find("<net ");
    if (open == std::string::npos) continue;
    const size_t close = text.find('>', open);
    if (close == std::string::npos) continue;
    const std::string tag = text.substr(open, close - open);
    return tag.find("lefthand=\"true\"") != std::string::npos || tag.find("lefthand=\"1\"") != std::string::npos;
  }
  return false;
}

Polyline ToPolyline(const libsumo::TraCIPositionVector& v) {
  Polyline out;
  for (const libsumo::TraCIPosition& p : v.value) out.emplace_back(p.x, p.y);
  return out;
}

// netconvert names a crossing's lane ":<junction>_c<k>_0" (a walking area's ":<junction>_w<k>_0");
// libsumo 1.15 has no getter for an edge's function.
bool IsCrossingLane(const std::string& id) {
  const size_t lane = id.rfind('_');
  if (lane == std::string::npos || lane == 0) return false;
  const size_t edge = id.rfind('_', lane - 1);
  if (edge == std::string::npos || edge + 2 >= lane || id[edge + 1] != 'c') return false;
  return std::all_of(id.begin() + edge + 2, id.begin() + lane, [](char ch) { return ch >= '0' && ch <= '9'; });
}

}  // namespace

int LaneIndexFromId(const std::string& lane) {
  const size_t u = lane.rfind('_');
  return u == std::string::npos ? 0 : std::atoi(lane.c_str() + u + 1);
}

bool SumoNetwork::Allows(const std::string& lane, const std::string& vclass) const {
  const auto it = allowed.find(lane);
  if (it == allowed.end()) return false;
  return it->second.count("all") > 0 || it->second.count(vclass) > 0;
}

std::string SumoNetwork::LaneFor(const std::string& edge, const std::string& vclass) const {
  const auto it = road.edge_lanes.find(edge);
  if (it == road.edge_lanes.end()) return "";
  for (const std::string& l : it->second) {
    if (Allows(l, vclass)) return l;
  }
  return "";
}

SumoNetwork ReadSumoNetwork(const std::string& net_file) {
  SumoNetwork net;
  RoadModel& road = net.road;
  road.lefthand = ReadLefthand(net_file);
  for (const std::string& id : libsumo::Lane::getIDList()) {
    LaneGeometry g;
    g.id = id;
    g.edge = libsumo::Lane::getEdgeID(id);
    g.index = LaneIndexFromId(id);
    g.shape = ToPolyline(libsumo::Lane::getShape(id));
    g.width = libsumo::Lane::getWidth(id);
    g.speed_limit = libsumo::Lane::getMaxSpeed(id);
    g.internal = !id.empty() && id[0] == ':';
    std::set<std::string> classes;
    for (const std::string& c : libsumo::Lane::getAllowed(id)) classes.insert(c);
    if (classes.empty()) classes.insert("all");
    g.sidewalk = classes == std::set<std::string>{"pedestrian"};
    g.bike_lane = classes == std::set<std::string>{"bicycle"};
    g.crossing = g.internal && g.sidewalk && IsCrossingLane(id);
    g.allows_cars = classes.count("all") > 0 || classes.count("passenger") > 0;
    for (const libsumo::TraCIConnection& c : libsumo::Lane::getLinks(id)) {
      g.successors.push_back(c.approachedLane);
      g.via.push_back(c.approachedInternal);
    }
    net.allowed[id] = classes;
    net.lane_length[id] = libsumo::Lane::getLength(id);
    road.lanes[id] = std::move(g);
  }
  for (const std::string& edge : libsumo::Edge::getIDList()) {
    const int n = libsumo::Edge::getLaneNumber(edge);
    std::vector<std::string>& lanes = road.edge_lanes[edge];
    for (int i = 0; i < n; ++i) lanes.push_back(fmt::format("{}_{}", edge, i));
  }
  for (const std::string& j : libsumo::Junction::getIDList()) {
    road.junctions[j] = ToPolyline(libsumo::Junction::getShape(j));
  }
  return net;
}

}  // namespace clearance::sim
