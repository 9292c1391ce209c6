<?xml version="1.0" encoding="UTF-8"?>
<!-- The mid-block zebra: pedestrians have priority over the cars at M. -->
<connections xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/connections_file.xsd">
    <crossing node="M" edges="WM MW" priority="1" width="4.0"/>
</connections>
