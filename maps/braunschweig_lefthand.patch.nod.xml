<?xml version="1.0" encoding="UTF-8"?>
<!-- Node patch for the left-hand rebuild of Braunschweig (maps/build_maps.sh): the attributes are
     the plain output's for this node, plus a corner radius. -->
<nodes>
    <node id="cluster_104171179_28142770_28298581_28298587" x="671.02" y="639.20" type="traffic_light" tl="cluster_104171179_28142770_28298581_28298587" radius="15"/>
</nodes>
