version: 1
description: >-
  Bologna (Acosta), a route whose first turn is allowed only from the third lane: the ego starts
  in the kerb lane and changes two lanes before the junction, waits there at the red light
  (about 7.5 to 35 s) and turns
map: ../maps/acosta.net.xml
duration: 60
ego:
  route: [34, 134, 134b]
  start_pos: 5
  start_speed: 8
  target_speed: 8
