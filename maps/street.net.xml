<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,-0.00" convBoundary="0.00,0.00,350.36,99.64" origBoundary="0.00,0.00,350.36,99.64" projParameter="!"/>

    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="1.00" length="12.00" width="2.00" shape="353.90,96.10 355.31,94.69 345.41,104.59 346.82,103.18"/>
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

    <edge id="EM" from="E" to="M" priority="2" shape="350.36,99.64 265.36,14.64 262.14,11.70 258.68,9.04 255.00,6.70 251.13,4.68 247.10,3.02 242.94,1.70 238.68,0.76 234.36,0.19 230.00,0.00 200.00,0.00">
        <lane id="EM_0" index="0" allow="pedestrian" speed="13.89" length="190.61" width="2.00" shape="354.60,95.40 269.51,10.30 266.00,7.10 262.13,4.12 258.00,1.50 253.67,-0.76 249.15,-2.62 244.50,-4.10 239.72,-5.15 234.88,-5.79 230.13,-6.00 202.00,-6.00"/>
        <lane id="EM_1" index="1" allow="bicycle" speed="13.89" length="190.61" width="1.50" shape="353.37,96.63 268.30,11.57 264.87,8.44 261.12,5.56 257.13,3.02 252.93,0.82 248.55,-0.98 244.04,-2.41 239.42,-3.43 234.73,-4.05 230.09,-4.25 202.00,-4.25"/>
        <lane id="EM_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="190.61" width="3.50" shape="351.60,98.40 266.57,13.37 263.27,10.36 259.68,7.61 255.88,5.18 251.87,3.09 247.70,1.37 243.39,0.01 238.98,-0.97 234.51,-1.56 230.04,-1.75 202.00,-1.75"/>
    </edge>
    <edge id="ME" from="M" to="E" priority="2" shape="200.00,0.00 230.00,0.00 234.36,0.19 238.68,0.76 242.94,1.70 247.10,3.02 251.13,4.68 255.00,6.70 258.68,9.04 262.14,11.70 265.36,14.64 350.36,99.64">
        <lane id="ME_0" index="0" allow="pedestrian" speed="13.89" length="184.32" width="2.00" shape="202.00,6.00 229.87,6.00 233.84,6.17 237.64,6.67 241.38,7.50 245.05,8.66 248.59,10.12 252.00,11.90 255.23,13.96 258.28,16.30 261.21,18.98 346.12,103.88"/>
        <lane id="ME_1" index="1" allow="bicycle" speed="13.89" length="184.32" width="1.50" shape="202.00,4.25 229.91,4.25 233.99,4.43 237.94,4.95 241.84,5.81 245.65,7.02 249.33,8.54 252.87,10.38 256.24,12.52 259.41,14.96 262.42,17.71 347.35,102.65"/>
        <lane id="ME_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="184.32" width="3.50" shape="202.00,1.75 229.96,1.75 234.21,1.94 238.38,2.49 242.49,3.39 246.50,4.67 250.39,6.27 254.12,8.22 257.68,10.47 261.01,13.04 264.15,15.91 349.12,100.88"/>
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

    <junction id="E" type="dead_end" x="350.36" y="99.64" incLanes="ME_0 ME_1 ME_2" intLanes="" shape="350.36,99.64 345.41,104.59 350.36,99.64"/>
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
