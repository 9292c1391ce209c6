# The urban suite: the hand-written scenarios plus generated variations on the street (LHT and
# RHT) and the block grid, for the Fig. 6 histograms and the Table I solver timing.
#   clearance suite scenarios/urban_suite.yaml --out results/suite_urban          (all cores)
#   clearance suite scenarios/urban_suite.yaml --out results/suite_urban --slurm --tasks 16
# 96 scenarios × nominal/biasing = 192 runs. Format: docs/suites.md. Street lanes: WM_0/ME_0
# sidewalks, WM_1/ME_1 bike lanes, WM_2/ME_2 car lanes eastbound; MW/EM westbound (their lane
# _2 borders the centre line). Kerb-side offsets: negative moves toward the car lane in LHT.
version: 1
name: urban
description: Hand-written urban scenarios and seeded variations of pedestrians, cyclists, parked cars and oncoming traffic
seed: 617006
scenarios:
  - two_pedestrians.yaml
  - two_pedestrians_righthand.yaml
  - parked_cars.yaml
  - cyclist.yaml
  - crossing_pedestrian.yaml
  - grid_traffic.yaml
variations:
  # Standing and walking pedestrians at the kerb, on the sidewalk and on the centre line.
  - name: street_pedestrians
    base: two_pedestrians.yaml
    count: 30
    duration: 20
    target_speed: [6, 10]
    agents:
      - {type: standing_pedestrian, count: [1, 3], lanes: [WM_1], pos: [60, 180], offset: [-0.6, 0.4]}
      - {type: standing_pedestrian, count: [0, 2], lanes: [WM_0], pos: [60, 180], offset: [-0.8, 0.8]}
      - {type: standing_pedestrian, count: [0, 1], lanes: [MW_2], pos: [20, 140], offset: [-1.5, -1.2]}
      - {type: walking_pedestrian, count: [0, 2], routes: [[WM], [MW]], depart: [0, 5], depart_pos: [20, 180], speed: [0.8, 1.5]}
  # Kerb-side parking with varying protrusion into the lane, and oncoming traffic.
  - name: street_parked
    base: parked_cars.yaml
    count: 20
    duration: 22
    target_speed: [6, 10]
    agents:
      - {type: parked_car, count: [1, 4], lanes: [WM_1], pos: [50, 190], offset: [-0.6, 0.4], heading_offset_deg: [-4, 4]}
      - {type: standing_pedestrian, count: [0, 1], lanes: [WM_0], pos: [50, 190], offset: [-0.5, 0.5]}
      - {type: car, count: [0, 2], routes: [[EM, MW]], depart: [0, 6], depart_pos: [20, 150], speed: [8, 12]}
  # Cyclists in the bike lane, overtaken with or without oncoming traffic.
  - name: street_cyclists
    base: cyclist.yaml
    count: 15
    duration: 25
    target_speed: [7, 10]
    agents:
      - {type: cyclist, count: [1, 2], routes: [[WM, ME]], depart: [0, 2], depart_pos: [40, 120], speed: [3, 6]}
      - {type: car, count: [0, 2], routes: [[EM, MW]], depart: [0, 6], depart_pos: [50, 180], speed: [8, 12]}
  # Right-hand traffic: the kerb is on the right, positive offsets move toward the car lane.
  - name: street_righthand
    base: two_pedestrians_righthand.yaml
    count: 10
    duration: 20
    target_speed: [6, 10]
    agents:
      - {type: standing_pedestrian, count: [1, 2], lanes: [WM_1], pos: [60, 180], offset: [-0.4, 0.6]}
      - {type: parked_car, count: [0, 2], lanes: [WM_1], pos: [50, 190], offset: [-0.4, 0.6], heading_offset_deg: [-3, 3]}
      - {type: car, count: [0, 1], routes: [[EM, MW]], depart: [0, 4], depart_pos: [40, 150], speed: [8, 11]}
  # The block grid: junctions, kerb-side pedestrians and parked cars, cyclists, oncoming cars.
  - name: grid_mixed
    base: grid_traffic.yaml
    count: 15
    duration: 40
    target_speed: [6, 9]
    keep_agents: false
    agents:
      - {type: standing_pedestrian, count: [1, 2], lanes: [B0B1_1, B1C1_1], pos: [20, 90], offset: [-0.5, 0.3]}
      - {type: parked_car, count: [0, 2], lanes: [B1C1_1], pos: [20, 90], offset: [-0.3, 0.4], heading_offset_deg: [-3, 3]}
      - {type: walking_pedestrian, count: [0, 2], routes: [[B0B1], [B1C1]], depart: [0, 5], depart_pos: [5, 90], speed: [1.0, 1.5]}
      - {type: cyclist, count: [0, 1], routes: [[A0B0, B0C0]], depart: 0, depart_pos: [30, 60], speed: [3.5, 5]}
      - {type: car, count: [0, 1], routes: [[B2B1, B1B0, B0A0]], depart: 0, depart_pos: [20, 60], speed: [8, 10]}
