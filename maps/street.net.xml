<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,-0.00" convBoundary="0.00,0.00,400.00,0.00" origBoundary="0.00,0.00,400.00,0.00" projParameter="!"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="1.00" length="12.00" width="2.00" shape="400.00,-5.00 400.00,-7.00 400.00,7.00 400.00,5.00"/>
    </edge>
    <edge id=":M_0" function="internal">
        <lane id=":M_0_0" index="0" allow="bicycle" speed="13.89" length="4.00" width="1.50" shape="202.00,-4.25 198.00,-4.25"/>
        <lane id=":M_0_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="4.00" width="3.50" shape="202.00,-1.75 198.00,-1.75"/>
    </edge>
    <edge id=":M_2" function="internal">
        <lane id=":M_2_0" index="0" allow="bicycle" speed="13.89" length="4.00" width="1.50" shape="198.00,4.25 202.00,4.25"/>
        <lane id=":M_2_1" index="1" disallow="pedestrian bicycle" speed="13.89" length="4.00" width="3.50" shape="198.00,1.75 202.00,1.75"/>
    </edge>
    <edge id=":M_c0" function="crossing" crossingEdges="MW WM">
        <lane id=":M_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="200.00,-5.00 200.00,5.00"/>
    </edge>
    <edge id=":M_w0" function="walkingarea">
        <lane id=":M_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.82" width="4.00" shape="202.00,-5.00 198.00,-5.00 198.00,-7.00 202.00,-7.00 202.00,-5.00"/>
    </edge>
    <edge id=":M_w1" function="walkingarea">
        <lane id=":M_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.82" width="4.00" shape="202.00,5.00 202.00,7.00 198.00,7.00 198.00,5.00 202.00,5.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="1.00" length="12.00" width="2.00" shape="0.00,5.00 0.00,7.00 0.00,-7.00 0.00,-5.00"/>
    </edge>

    <edge id="EM" from="E" to="M" priority="2">
        <lane id="EM_0" index="0" allow="pedestrian" speed="13.89" length="198.00" width="2.00" shape="400.00,-6.00 202.00,-6.00"/>
        <lane id="EM_1" index="1" allow="bicycle" speed="13.89" length="198.00" width="1.50" shape="400.00,-4.25 202.00,-4.25"/>
        <lane id="EM_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="198.00" width="3.50" shape="400.00,-1.75 202.00,-1.75"/>
    </edge>
    <edge id="ME" from="M" to="E" priority="2">
        <lane id="ME_0" index="0" allow="pedestrian" speed="13.89" length="198.00" width="2.00" shape="202.00,6.00 400.00,6.00"/>
        <lane id="ME_1" index="1" allow="bicycle" speed="13.89" length="198.00" width="1.50" shape="202.00,4.25 400.00,4.25"/>
        <lane id="ME_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="198.00" width="3.50" shape="202.00,1.75 400.00,1.75"/>
    </edge>
    <edge id="MW" from="M" to="W" priority="2">
        <lane id="MW_0" index="0" allow="pedestrian" speed="13.89" length="198.00" width="2.00" shape="198.00,-6.00 0.00,-6.00"/>
        <lane id="MW_1" index="1" allow="bicycle" speed="13.89" length="198.00" width="1.50" shape="198.00,-4.25 0.00,-4.25"/>
        <lane id="MW_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="198.00" width="3.50" shape="198.00,-1.75 0.00,-1.75"/>
    </edge>
    <edge id="WM" from="W" to="M" priority="2">
        <lane id="WM_0" index="0" allow="pedestrian" speed="13.89" length="198.00" width="2.00" shape="0.00,6.00 198.00,6.00"/>
        <lane id="WM_1" index="1" allow="bicycle" speed="13.89" length="198.00" width="1.50" shape="0.00,4.25 198.00,4.25"/>
        <lane id="WM_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="198.00" width="3.50" shape="0.00,1.75 198.00,1.75"/>
    </edge>

    <junction id="E" type="dead_end" x="400.00" y="0.00" incLanes="ME_0 ME_1 ME_2" intLanes="" shape="400.00,-0.00 400.00,7.00 400.00,-0.00"/>
    <junction id="M" type="priority" x="200.00" y="0.00" incLanes="EM_0 EM_1 EM_2 WM_0 WM_1 WM_2 :M_w0_0" intLanes=":M_0_0 :M_0_1 :M_2_0 :M_2_1 :M_c0_0" shape="202.00,-7.00 202.00,7.00 198.00,7.00 198.00,-7.00">
        <request index="0" response="10000" foes="10000" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00000" foes="01111" cont="0"/>
    </junction>
    <junction id="W" type="dead_end" x="0.00" y="0.00" incLanes="MW_0 MW_1 MW_2" intLanes="" shape="0.00,-0.00 0.00,-7.00 0.00,-0.00"/>

    <connection from="EM" to="MW" fromLane="1" toLane="1" via=":M_0_0" dir="s" state="m"/>
    <connection from="EM" to="MW" fromLane="2" toLane="2" via=":M_0_1" dir="s" state="m"/>
    <connection from="WM" to="ME" fromLane="1" toLane="1" via=":M_2_0" dir="s" state="m"/>
    <connection from="WM" to="ME" fromLane="2" toLane="2" via=":M_2_1" dir="s" state="m"/>

    <connection from=":M_0" to="MW" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_0" to="MW" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":M_2" to="ME" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":M_2" to="ME" fromLane="1" toLane="2" dir="s" state="M"/>

    <connection from=":E_w0" to="EM" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="ME" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_c0" to=":M_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_w0" to=":M_c0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_w0" to="MW" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="EM" to=":M_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":M_w1" to="ME" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="WM" to=":M_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="WM" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="MW" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
