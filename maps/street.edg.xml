<?xml version="1.0" encoding="UTF-8"?>
<!-- One 3.5 m car lane each way, a 1.5 m kerb-side bike lane and a 2.0 m sidewalk on each side. -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="WM" from="W" to="M" priority="2" numLanes="1" speed="13.89" width="3.5" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="MW" from="M" to="W" priority="2" numLanes="1" speed="13.89" width="3.5" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="ME" from="M" to="E" priority="2" shape="200.00,0.00 230.00,0.00 234.36,0.19 238.68,0.76 242.94,1.70 247.10,3.02 251.13,4.68 255.00,6.70 258.68,9.04 262.14,11.70 265.36,14.64 350.36,99.64" numLanes="1" speed="13.89" width="3.5" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
    <edge id="EM" from="E" to="M" priority="2" shape="350.36,99.64 265.36,14.64 262.14,11.70 258.68,9.04 255.00,6.70 251.13,4.68 247.10,3.02 242.94,1.70 238.68,0.76 234.36,0.19 230.00,0.00 200.00,0.00" numLanes="1" speed="13.89" width="3.5" sidewalkWidth="2.0" bikeLaneWidth="1.5"/>
</edges>
