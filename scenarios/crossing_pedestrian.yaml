# Pedestrians crossing at the mid-block zebra (x = 200 m) ahead of the ego, which yields; one
# more pedestrian stands at the kerb before the zebra.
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
controller:
  biasing: {enabled: true, alpha: 5}
agents:
  # North sidewalk → zebra → south sidewalk (the only way from WM's sidewalk to EM's).
  - {id: crossing_1, type: walking_pedestrian, route: [WM, EM], depart: 4, depart_pos: 192, speed: 1.3}
  # South → north, a few seconds later.
  - {id: crossing_2, type: walking_pedestrian, route: [EM, ME], depart: 7, depart_pos: 192, arrival_pos: 30, speed: 1.2}
  - {id: ped_kerb, type: standing_pedestrian, at: {lane: WM_1, pos: 160, offset: -0.2}}
