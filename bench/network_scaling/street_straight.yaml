# Network scaling (issue 12): the same drive and the same agents as braunschweig_straight.yaml
# on the 400 m synthetic street, to compare the cost of a step on a small and a city network.
#   build/bench/closed_loop_bench --scenarios bench/network_scaling --repeat 9 \
#     street_straight braunschweig_straight
version: 1
description: Network scaling - 20 s on a straight street of street.net.xml, a cyclist ahead, an oncoming car
map: ../../maps/street.net.xml
duration: 20
ego:
  route: [WM, ME]
  start_pos: 10
  start_speed: 8
  target_speed: 8
agents:
  - {id: cyclist_1, type: cyclist, route: [WM, ME], depart: 0, depart_pos: 60, speed: 4}
  - {id: oncoming_1, type: car, route: [EM, MW], depart: 0, depart_pos: 20, speed: 8}
