# The CI suite: small enough for a test (3 scenarios × nominal/biasing, ~12–20 s simulated each),
# varied enough to exercise every generator path the report sees: standing pedestrians at the
# kerb and on the sidewalk, parked cars protruding by varying amounts, oncoming traffic and the
# target speed. Scenario files are relative to this file. docs/suites.md describes the format.
version: 1
name: ci
description: CI suite on the LHT street (paper Fig. 5 scenario and two generated variations)
seed: 2024
scenarios:
  - two_pedestrians.yaml
variations:
  - name: ci_street
    base: two_pedestrians.yaml
    count: 2
    duration: 12
    target_speed: [6, 9]
    agents:
      # Kerb side: the bike lane (WM_1) and the sidewalk (WM_0), ±0.4 m about the lane centre.
      - {type: standing_pedestrian, count: [1, 2], lanes: [WM_0, WM_1], pos: [50, 100], offset: [-0.4, 0.4]}
      # Parked over the bike lane, protruding up to 0.35 m into the car lane, slightly askew.
      - {type: parked_car, count: [0, 1], lanes: [WM_1], pos: [50, 100], offset: [-0.35, 0.35], heading_offset_deg: [-3, 3]}
      - {type: car, count: [0, 1], routes: [[EM, MW]], depart: 0, depart_pos: [40, 120], speed: [8, 11]}
