# Overtaking a cyclist riding in the kerb-side bike lane while an oncoming car passes.
version: 1
description: Overtaking a cyclist in the kerb-side bike lane with oncoming traffic
map: ../maps/street.net.xml
duration: 25
seed: 1
ego:
  route: [WM, ME]
  start_pos: 10
  start_speed: 8
  target_speed: 8
controller:
  biasing: {enabled: true, alpha: 5}
agents:
  - {id: cyclist_1, type: cyclist, route: [WM, ME], depart: 0, depart_pos: 60, speed: 4}
  # Meets the ego around x = 120 m, about when it draws level with the cyclist.
  - {id: oncoming_1, type: car, route: [EM, MW], depart: 0, depart_pos: 150, speed: 10}
