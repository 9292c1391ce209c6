# Kerb-side parking on the urban street: cars parked over the bike lane, some protruding into
# the ego's lane (the car lane's left edge is y = 3.5 m), and an oncoming car.
version: 1
description: Kerb-side parked cars, some protruding into the lane, and an oncoming car
map: ../maps/street.net.xml
duration: 25
seed: 1
ego:
  route: [WM, ME]
  start_pos: 20
  start_speed: 8
  target_speed: 8
controller:
  biasing: {enabled: true, alpha: 5}
agents:
  # In the bike lane, 0.2 m clear of the car lane (footprint y = 3.7 .. 5.5 m).
  - {id: parked_1, type: parked_car, at: {lane: WM_1, pos: 70, offset: 0.35}}
  # Protruding 0.15 m into the lane (y = 3.35 .. 5.15 m).
  - {id: parked_2, type: parked_car, at: {lane: WM_1, pos: 100, offset: 0.0}}
  # Protruding 0.5 m, parked slightly askew (y = 3.0 .. 4.8 m at its centre).
  - {id: parked_3, type: parked_car, at: {lane: WM_1, pos: 130, offset: -0.35}, heading_offset_deg: 3}
  - {id: parked_4, type: parked_car, at: {lane: WM_1, pos: 160, offset: 0.2}}
  # Oncoming traffic on the other lane, meeting the ego after the parked cars.
  - {id: oncoming_1, type: car, route: [EM, MW], depart: 0, depart_pos: 20, speed: 10}
