<?xml version="1.0" encoding="UTF-8"?>
<!-- Applied to SUMO's acosta_buslanes.net.xml by build_maps.sh (netconvert -s NET -e THIS).
     Edge m2 (78 -> 43) carries buses against the traffic of edge 124 and is drawn on top of its
     lane 124_0 (centre lines under 1 m apart for 20 m): cars or bicycles departing or driving on
     it ran into vehicles on 124. Only SUMO's own bus lines (acosta_busses.add.xml) use it; here it
     is for buses only. CTest maps_geometry (its opposing-lanes check) checks that no such overlap is left. -->
<edges>
    <edge id="m2" allow="bus"/>
</edges>
