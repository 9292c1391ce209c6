# Two pedestrians crossing at the mid-block zebra (x = 198 .. 202 m) from the kerb side ahead
# of the ego, which yields to them; one more pedestrian stands at the kerb before the zebra.
version: 1
description: Pedestrians crossing at the zebra ahead of the ego
map: ../maps/street.net.xml
duration: 35
seed: 1
ego:
  route: [WM, ME]
  start_pos: 100
  start_speed: 8
  target_speed: 8
# A mid-block zebra is no intersection: let the tube stay wider there than the default 0.3 m, so
# that a car stopped (off-centre) for the pedestrians stays inside it.
planner:
  junction_tube: 0.7
controller:
  biasing: {enabled: true, alpha: 5}
agents:
  # North sidewalk → zebra → south sidewalk (the only way from WM's sidewalk to EM's).
  - {id: crossing_1, type: walking_pedestrian, route: [WM, EM], depart: 4, depart_pos: 192, speed: 1.3}
  # A second one just behind the first, slower.
  - {id: crossing_2, type: walking_pedestrian, route: [WM, EM], depart: 4, depart_pos: 189, speed: 1.1}
  - {id: ped_kerb, type: standing_pedestrian, at: {lane: WM_1, pos: 160, offset: -0.2}}
