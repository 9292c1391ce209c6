<?xml version="1.0" encoding="UTF-8"?>
<!-- One 3.5 m car lane each way, a 1.5 m kerb-side bike lane and a 2.0 m sidewalk on each side. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="WM" from="W" to="M" priority="2" numLanes="1" speed="13.89" width="3.5" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="MW" from="M" to="W" priority="2" numLanes="1" speed="13.89" width="3.5" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="ME" from="M" to="E" priority="2" numLanes="1" speed="13.89" width="3.5" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="EM" from="E" to="M" priority="2" numLanes="1" speed="13.89" width="3.5" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
</edges>
