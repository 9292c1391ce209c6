version: 1
description: >-
  Braunschweig (OpenStreetMap import shipped with SUMO, sidewalks), right-hand traffic: a
  generated 1 km route among generated traffic (randomTrips.py: cars, bicycles, pedestrians);
  base of the city suite
map: ../maps/braunschweig.net.xml
duration: 180
seed: 1
ego:
  random_route: {length: 1000}
  start_pos: 10
  # From standstill: SUMO refuses to insert at speed where a generated route's first edge
  # reaches a junction within the stopping distance (6 m/s failed on 6 of 64 city-suite runs).
  start_speed: 0
  target_speed: 8
traffic:
  random_trips:
    - {vclass: passenger, period: 1.5}
    - {vclass: bicycle, period: 2}
    - {vclass: pedestrian, period: 1}
  begin: 60
  # Generated demand gridlocks some of the city's junctions for good; SUMO then teleports a
  # vehicle stuck for 60 s (SUMO's default is 300 s; never teleporting is ours).
  time_to_teleport: 60
