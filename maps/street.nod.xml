<?xml version="1.0" encoding="UTF-8"?>
<!-- Urban street, ~390 m, two-way: straight from W to M (a mid-block zebra at x = 200 m), then
     a 45-degree left bend of 50 m radius (x = 230 .. 265 m) and straight to E. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="W" x="0.0" y="0.0" type="dead_end"/>
    <node id="M" x="200.0" y="0.0" type="priority"/>
    <node id="E" x="350.36" y="99.64" type="dead_end"/>
</nodes>
