# two_pedestrians.yaml mirrored for right-hand traffic: the same street built without
# --lefthand. The kerb, the bike lane and the kerb-side pedestrian are on the ego's RIGHT;
# the other pedestrian stands on the centre line, on its left.
version: 1
description: Two standing pedestrians at the two edges of the ego's lane, right-hand traffic
map: ../maps/street_righthand.net.xml
duration: 30
seed: 1
ego:
  route: [WM, ME]
  start_pos: 30
  start_speed: 8
  target_speed: 8
controller:
  biasing: {enabled: true, alpha: 5}
agents:
  # Kerb side (right in RHT): bike lane WM_1 is centred on y = -4.25 m; 0.35 m to its left
  # is y = -3.9 m.
  - {id: ped_kerb, type: standing_pedestrian, at: {lane: WM_1, pos: 100, offset: 0.35}}
  # Centre line: MW_2 runs west centred on y = 1.75 m, its left is south; y = 0.4 m.
  - {id: ped_centre, type: standing_pedestrian, at: {lane: MW_2, pos: 68, offset: 1.35}}
