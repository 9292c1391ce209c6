# A car following the ego closely while an oncoming car passes (left-hand street). The follower,
# in line with the ego, would hold the safety variable by its longitudinal term and leave biasing
# no reason to keep clear of the oncoming car (docs/formulation.md, "Objects in line").
# CTest `closed loop: followed closely, biasing still keeps clear of an oncoming car`.
version: 1
description: A car close behind the ego and an oncoming car passing
map: ../maps/street.net.xml
duration: 20
seed: 1
ego:
  route: [WM, ME]
  start_pos: 20
  start_speed: 8
  target_speed: 8
controller:
  biasing: {enabled: true, alpha: 5}
agents:
  # Starts 4 m behind the ego's rear bumper, faster: SUMO closes to its own following gap.
  - {id: follower, type: car, route: [WM, ME], depart: 0, depart_pos: 15, speed: 10}
  # Meets the ego around x = 140 m.
  - {id: oncoming, type: car, route: [EM, MW], depart: 0, depart_pos: 120, speed: 10}
