# Network scaling (issue 12): street_straight.yaml's drive and agents on the Braunschweig
# network (about 120 times street.net.xml's file size): a straight one-lane street of 900 m
# (edges 5229164#0/#1, heading change under 0.1 rad). Same route shape, so the difference
# between the two is the size of the network, not the road.
version: 1
description: Network scaling - 20 s on a straight one-lane street of Braunschweig, a cyclist ahead, an oncoming car
map: ../../maps/braunschweig.net.xml
duration: 20
ego:
  route: ["5229164#0", "5229164#1"]
  start_pos: 10
  start_speed: 8
  target_speed: 8
agents:
  - {id: cyclist_1, type: cyclist, route: ["5229164#0", "5229164#1"], depart: 0, depart_pos: 60, speed: 4}
  - {id: oncoming_1, type: car, route: ["-5229164#1"], depart: 0, depart_pos: 300, speed: 8}
