version: 1
description: >-
  Braunschweig (OpenStreetMap import shipped with SUMO, sidewalks), converted to left-hand traffic (netconvert --lefthand): a
  generated 1 km route among generated traffic (randomTrips.py: cars, bicycles, pedestrians);
  base of the city suite
map: ../maps/braunschweig_lefthand.net.xml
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
controller:
  # City passes are wide: cars in the next lane at 1.4 m, cyclists and pedestrians at about 2 m,
  # where the default safety functions (a = 3, b = 0.7-1.2 m, shaped on the synthetic maps'
  # close passes) ask for almost nothing. The city's: the paper's Fig. 3 slope (a = 2 1/m) with
  # half safety at 1.7 m for every class (README, "Safety functions for the city").
  safety:
    pedestrian: {a: 2, b: 1.7}
    cyclist: {a: 2, b: 1.7}
    car: {a: 2, b: 1.7}
    static: {a: 2, b: 1.7}
