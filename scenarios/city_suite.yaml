# The city suite (issue 12): long drives on real OpenStreetMap networks that ship with Debian's
# SUMO packages, each in right-hand traffic and converted to left-hand (maps/build_maps.sh):
# Braunschweig (sidewalks, pedestrians) and Bologna's Acosta. Every drive has its own generated
# 1 km ego route and generated demand (randomTrips.py cars, bicycles and, on Braunschweig,
# pedestrians), both from the run's seed; the base files set the map, route length and demand.
#   clearance suite scenarios/city_suite.yaml --out results/city_suite
# 4 × 12 drives × nominal/biasing = 96 runs. Format: docs/suites.md.
version: 1
name: city
description: Generated 1 km drives among generated traffic on Braunschweig and Acosta, RHT and LHT
seed: 12
variations:
  - {name: braunschweig, base: city_braunschweig.yaml, count: 12, keep_agents: true, agents: []}
  - {name: braunschweig_lefthand, base: city_braunschweig_lefthand.yaml, count: 12, keep_agents: true, agents: []}
  - {name: acosta, base: city_acosta.yaml, count: 12, keep_agents: true, agents: []}
  - {name: acosta_lefthand, base: city_acosta_lefthand.yaml, count: 12, keep_agents: true, agents: []}
