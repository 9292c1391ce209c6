<?xml version="1.0" encoding="UTF-8"?>
<!-- Urban street: 400 m, two-way, a mid-block zebra at M (x = 200 m). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="W" x="0.0" y="0.0" type="dead_end"/>
    <node id="M" x="200.0" y="0.0" type="priority"/>
    <node id="E" x="400.0" y="0.0" type="dead_end"/>
</nodes>
