<?xml version="1.0" encoding="UTF-8"?>
<!-- Grid of 2 x 2 blocks: 3 x 3 junctions 120 m apart; columns A-C (west to east), rows 0-2 (south to north). -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="A0" x="0.0" y="0.0" type="priority"/>
    <node id="A1" x="0.0" y="120.0" type="priority"/>
    <node id="A2" x="0.0" y="240.0" type="priority"/>
    <node id="B0" x="120.0" y="0.0" type="priority"/>
    <node id="B1" x="120.0" y="120.0" type="priority"/>
    <node id="B2" x="120.0" y="240.0" type="priority"/>
    <node id="C0" x="240.0" y="0.0" type="priority"/>
    <node id="C1" x="240.0" y="120.0" type="priority"/>
    <node id="C2" x="240.0" y="240.0" type="priority"/>
</nodes>
