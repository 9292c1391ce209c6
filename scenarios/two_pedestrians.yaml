# The paper's public-road experiment (Seccamonte et al., Fig. 5): a straight street and two
# pedestrians standing at the two edges of the ego's lane, staggered by 30 m, before a left bend. One stands in the
# kerb-side bike lane just beside the lane edge, the other on the centre line (waiting to cross,
# as on a median refuge). Nominally the car drives the lane centre, about 1.0 m from each; with
# biasing it drives an S-shaped path around them.
version: 1
description: Two standing pedestrians at the two edges of the ego's lane (paper Fig. 5)
map: ../maps/street.net.xml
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
  # Kerb side (left in LHT): centre 0.35 m right of the bike lane's centre, i.e. y = 3.9 m;
  # its footprint starts 0.1 m beyond the car lane's left edge (y = 3.5 m).
  - {id: ped_kerb, type: standing_pedestrian, at: {lane: WM_1, pos: 100, offset: -0.35}}
  # Centre line: lane MW_2 runs west, so its right is north; 1.35 m right of its centre is
  # y = -0.4 m, the footprint reaching 0.1 m short of the centre line (y = 0).
  - {id: ped_centre, type: standing_pedestrian, at: {lane: MW_2, pos: 68, offset: -1.35}}
