<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" walkingareas="true" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,-0.00" convBoundary="0.00,0.00,240.00,240.00" origBoundary="0.00,0.00,240.00,240.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" allow="bicycle" speed="8.85" length="18.14" width="1.50" shape="7.00,-4.25 2.08,-3.55 -1.44,-1.44 -3.55,2.08 -4.25,7.00"/>
        <lane id=":A0_0_1" index="1" disallow="pedestrian bicycle" speed="8.01" length="14.11" width="3.50" shape="7.00,-1.75 3.17,-1.20 0.44,0.44 -1.20,3.17 -1.75,7.00"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" allow="bicycle" speed="4.55" length="4.44" width="1.50" shape="4.25,7.00 4.42,5.80 4.94,4.94 5.80,4.42 7.00,4.25"/>
        <lane id=":A0_2_1" index="1" disallow="pedestrian bicycle" speed="6.36" length="8.47" width="3.50" shape="1.75,7.00 2.08,4.70 3.06,3.06 4.70,2.08 7.00,1.75"/>
    </edge>
    <edge id=":A0_c0" function="crossing" crossingEdges="A0B0 B0A0">
        <lane id=":A0_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="5.00,5.00 5.00,-5.00"/>
    </edge>
    <edge id=":A0_w0" function="walkingarea">
        <lane id=":A0_w0_0" index="0" allow="pedestrian" speed="1.00" length="12.30" width="4.00" shape="-5.00,7.00 -7.00,7.00 -6.65,2.53 -5.57,-1.03 -3.71,-3.71 -1.03,-5.57 2.53,-6.65 7.00,-7.00 7.00,-5.00 3.33,-4.67 0.33,-3.67 -2.00,-2.00 -3.67,0.33 -4.67,3.33"/>
    </edge>
    <edge id=":A0_w1" function="walkingarea">
        <lane id=":A0_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="7.00,5.00 7.00,7.00 5.00,7.00 5.06,6.39 5.22,5.89 5.50,5.50 5.89,5.22 6.39,5.06"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="-4.25,111.50 -4.25,128.50"/>
    </edge>
    <edge id=":A1_1" function="internal">
        <lane id=":A1_1_0" index="0" allow="bicycle" speed="9.41" length="20.56" width="1.50" shape="-4.25,111.50 -3.45,117.08 -1.06,121.06 2.92,123.45 8.50,124.25"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="-1.75,111.50 -1.75,128.50"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="16.53" width="3.50" shape="-1.75,111.50 -1.11,115.98 0.81,119.19 4.02,121.11 8.50,121.75"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="8.50,115.75 6.75,115.50"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" allow="bicycle" speed="9.41" length="20.56" width="1.50" shape="8.50,115.75 2.92,116.55 -1.06,118.94 -3.45,122.92 -4.25,128.50"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="6.68" width="3.50" shape="8.50,118.25 5.55,117.83 3.44,116.56 2.80,115.50"/>
    </edge>
    <edge id=":A1_7" function="internal">
        <lane id=":A1_7_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="16.53" width="3.50" shape="8.50,118.25 4.02,118.89 0.81,120.81 -1.11,124.02 -1.75,128.50"/>
    </edge>
    <edge id=":A1_12" function="internal">
        <lane id=":A1_12_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="6.75,115.50 6.64,115.48 5.31,114.69 4.52,113.36 4.25,111.50"/>
    </edge>
    <edge id=":A1_13" function="internal">
        <lane id=":A1_13_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="4.20" width="3.50" shape="2.80,115.50 2.17,114.45 1.75,111.50"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" allow="bicycle" speed="5.56" length="6.85" width="1.50" shape="4.25,128.50 4.52,126.64 5.31,125.31 6.64,124.52 8.50,124.25"/>
    </edge>
    <edge id=":A1_9" function="internal">
        <lane id=":A1_9_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="4.25,128.50 4.25,111.50"/>
    </edge>
    <edge id=":A1_10" function="internal">
        <lane id=":A1_10_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.89" width="3.50" shape="1.75,128.50 2.17,125.55 3.44,123.44 5.55,122.17 8.50,121.75"/>
    </edge>
    <edge id=":A1_11" function="internal">
        <lane id=":A1_11_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="1.75,128.50 1.75,111.50"/>
    </edge>
    <edge id=":A1_c0" function="crossing" crossingEdges="A1A0 A0A1">
        <lane id=":A1_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="5.00,113.50 -5.00,113.50"/>
    </edge>
    <edge id=":A1_c1" function="crossing" crossingEdges="A1B1 B1A1">
        <lane id=":A1_c1_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="6.50,125.00 6.50,115.00"/>
    </edge>
    <edge id=":A1_c2" function="crossing" crossingEdges="A1A2 A2A1">
        <lane id=":A1_c2_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="-5.00,126.50 5.00,126.50"/>
    </edge>
    <edge id=":A1_w0" function="walkingarea">
        <lane id=":A1_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.76" width="4.00" shape="-5.00,124.50 -5.00,128.50 -7.00,128.50 -7.00,111.50 -5.00,111.50 -5.00,115.50"/>
    </edge>
    <edge id=":A1_w1" function="walkingarea">
        <lane id=":A1_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="5.00,111.50 7.00,111.50 8.50,113.00 8.50,115.00 7.43,114.90 6.56,114.61 5.88,114.12 5.39,113.44 5.10,112.57"/>
    </edge>
    <edge id=":A1_w2" function="walkingarea">
        <lane id=":A1_w2_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="8.50,125.00 8.50,127.00 7.00,128.50 5.00,128.50 5.10,127.43 5.39,126.56 5.88,125.88 6.56,125.39 7.43,125.10"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" allow="bicycle" speed="8.85" length="18.14" width="1.50" shape="-4.25,233.00 -3.55,237.92 -1.44,241.44 2.08,243.55 7.00,244.25"/>
        <lane id=":A2_0_1" index="1" disallow="pedestrian bicycle" speed="8.01" length="14.11" width="3.50" shape="-1.75,233.00 -1.20,236.83 0.44,239.56 3.17,241.20 7.00,241.75"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" allow="bicycle" speed="4.55" length="4.44" width="1.50" shape="7.00,235.75 5.80,235.58 4.94,235.06 4.42,234.20 4.25,233.00"/>
        <lane id=":A2_2_1" index="1" disallow="pedestrian bicycle" speed="6.36" length="4.11" width="3.50" shape="7.00,238.25 4.70,237.92 3.17,237.00"/>
    </edge>
    <edge id=":A2_4" function="internal">
        <lane id=":A2_4_0" index="0" disallow="pedestrian bicycle" speed="6.36" length="4.35" width="3.50" shape="3.17,237.00 3.06,236.94 2.08,235.30 1.75,233.00"/>
    </edge>
    <edge id=":A2_c0" function="crossing" crossingEdges="A2A1 A1A2">
        <lane id=":A2_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="5.00,235.00 -5.00,235.00"/>
    </edge>
    <edge id=":A2_w0" function="walkingarea">
        <lane id=":A2_w0_0" index="0" allow="pedestrian" speed="1.00" length="12.30" width="4.00" shape="7.00,245.00 7.00,247.00 2.53,246.65 -1.03,245.57 -3.71,243.71 -5.57,241.03 -6.65,237.47 -7.00,233.00 -5.00,233.00 -4.67,236.67 -3.67,239.67 -2.00,242.00 0.33,243.67 3.33,244.67"/>
    </edge>
    <edge id=":A2_w1" function="walkingarea">
        <lane id=":A2_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="5.00,233.00 7.00,233.00 7.00,235.00 6.39,234.94 5.89,234.78 5.50,234.50 5.22,234.11 5.06,233.61"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="128.50,-4.25 111.50,-4.25"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" allow="bicycle" speed="9.41" length="10.39" width="1.50" shape="128.50,-4.25 122.92,-3.45 118.94,-1.06 118.88,-0.97"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="128.50,-1.75 111.50,-1.75"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="4.82" width="3.50" shape="128.50,-1.75 124.02,-1.11 123.76,-0.96"/>
    </edge>
    <edge id=":B0_12" function="internal">
        <lane id=":B0_12_0" index="0" allow="bicycle" speed="9.41" length="10.17" width="1.50" shape="118.88,-0.97 116.55,2.92 115.75,8.50"/>
    </edge>
    <edge id=":B0_13" function="internal">
        <lane id=":B0_13_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="11.71" width="3.50" shape="123.76,-0.96 120.81,0.81 118.89,4.02 118.25,8.50"/>
    </edge>
    <edge id=":B0_4" function="internal">
        <lane id=":B0_4_0" index="0" allow="bicycle" speed="5.56" length="6.85" width="1.50" shape="124.25,8.50 124.52,6.64 125.31,5.31 126.64,4.52 128.50,4.25"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" allow="bicycle" speed="9.41" length="20.56" width="1.50" shape="124.25,8.50 123.45,2.92 121.06,-1.06 117.08,-3.45 111.50,-4.25"/>
    </edge>
    <edge id=":B0_6" function="internal">
        <lane id=":B0_6_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.89" width="3.50" shape="121.75,8.50 122.17,5.55 123.44,3.44 125.55,2.17 128.50,1.75"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="16.53" width="3.50" shape="121.75,8.50 121.11,4.02 119.19,0.81 115.98,-1.11 111.50,-1.75"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="111.50,4.25 113.25,4.50"/>
    </edge>
    <edge id=":B0_9" function="internal">
        <lane id=":B0_9_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="111.50,4.25 128.50,4.25"/>
    </edge>
    <edge id=":B0_10" function="internal">
        <lane id=":B0_10_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="0.77" width="3.50" shape="111.50,1.75 112.26,1.86"/>
    </edge>
    <edge id=":B0_11" function="internal">
        <lane id=":B0_11_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="111.50,1.75 128.50,1.75"/>
    </edge>
    <edge id=":B0_14" function="internal">
        <lane id=":B0_14_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="113.25,4.50 113.36,4.52 114.69,5.31 115.48,6.64 115.75,8.50"/>
    </edge>
    <edge id=":B0_15" function="internal">
        <lane id=":B0_15_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.12" width="3.50" shape="112.26,1.86 114.45,2.17 116.56,3.44 117.83,5.55 118.25,8.50"/>
    </edge>
    <edge id=":B0_c0" function="crossing" crossingEdges="B0C0 C0B0">
        <lane id=":B0_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="126.50,5.00 126.50,-5.00"/>
    </edge>
    <edge id=":B0_c1" function="crossing" crossingEdges="B0B1 B1B0">
        <lane id=":B0_c1_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="115.00,6.50 125.00,6.50"/>
    </edge>
    <edge id=":B0_c2" function="crossing" crossingEdges="B0A0 A0B0">
        <lane id=":B0_c2_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="113.50,-5.00 113.50,5.00"/>
    </edge>
    <edge id=":B0_w0" function="walkingarea">
        <lane id=":B0_w0_0" index="0" allow="pedestrian" speed="1.00" length="10.76" width="4.00" shape="115.50,-5.00 111.50,-5.00 111.50,-7.00 128.50,-7.00 128.50,-5.00 124.50,-5.00"/>
    </edge>
    <edge id=":B0_w1" function="walkingarea">
        <lane id=":B0_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="128.50,5.00 128.50,7.00 127.00,8.50 125.00,8.50 125.10,7.43 125.39,6.56 125.88,5.88 126.56,5.39 127.43,5.10"/>
    </edge>
    <edge id=":B0_w2" function="walkingarea">
        <lane id=":B0_w2_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="115.00,8.50 113.00,8.50 111.50,7.00 111.50,5.00 112.57,5.10 113.44,5.39 114.12,5.88 114.61,6.56 114.90,7.43"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" allow="bicycle" speed="5.56" length="6.85" width="1.50" shape="115.75,111.50 115.48,113.36 114.69,114.69 113.36,115.48 111.50,115.75"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="115.75,111.50 115.75,128.50"/>
    </edge>
    <edge id=":B1_2" function="internal">
        <lane id=":B1_2_0" index="0" allow="bicycle" speed="9.16" length="19.47" width="1.50" shape="115.75,111.50 116.90,116.03 119.87,120.13 123.97,123.10 128.50,124.25"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.89" width="3.50" shape="118.25,111.50 117.83,114.45 116.56,116.56 114.45,117.83 111.50,118.25"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="118.25,111.50 118.25,128.50"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" disallow="pedestrian bicycle" speed="8.40" length="15.66" width="3.50" shape="118.25,111.50 119.17,115.14 121.56,118.44 124.86,120.83 128.50,121.75"/>
    </edge>
    <edge id=":B1_6" function="internal">
        <lane id=":B1_6_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="128.50,115.75 126.75,115.50"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="128.50,115.75 111.50,115.75"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" allow="bicycle" speed="9.16" length="9.90" width="1.50" shape="128.50,115.75 123.97,116.90 119.87,119.87 119.78,120.00"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="0.77" width="3.50" shape="128.50,118.25 127.74,118.14"/>
    </edge>
    <edge id=":B1_10" function="internal">
        <lane id=":B1_10_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="128.50,118.25 111.50,118.25"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" disallow="pedestrian bicycle" speed="8.40" length="4.82" width="3.50" shape="128.50,118.25 124.86,119.17 124.00,119.80"/>
    </edge>
    <edge id=":B1_24" function="internal">
        <lane id=":B1_24_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="126.75,115.50 126.64,115.48 125.31,114.69 124.52,113.36 124.25,111.50"/>
    </edge>
    <edge id=":B1_25" function="internal">
        <lane id=":B1_25_0" index="0" allow="bicycle" speed="9.16" length="9.58" width="1.50" shape="119.78,120.00 116.90,123.97 115.75,128.50"/>
    </edge>
    <edge id=":B1_26" function="internal">
        <lane id=":B1_26_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.12" width="3.50" shape="127.74,118.14 125.55,117.83 123.44,116.56 122.17,114.45 121.75,111.50"/>
    </edge>
    <edge id=":B1_27" function="internal">
        <lane id=":B1_27_0" index="0" disallow="pedestrian bicycle" speed="8.40" length="10.83" width="3.50" shape="124.00,119.80 121.56,121.56 119.17,124.86 118.25,128.50"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" allow="bicycle" speed="5.56" length="6.85" width="1.50" shape="124.25,128.50 124.52,126.64 125.31,125.31 126.64,124.52 128.50,124.25"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="124.25,128.50 124.25,111.50"/>
    </edge>
    <edge id=":B1_14" function="internal">
        <lane id=":B1_14_0" index="0" allow="bicycle" speed="9.16" length="19.47" width="1.50" shape="124.25,128.50 123.10,123.97 120.13,119.87 116.03,116.90 111.50,115.75"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.89" width="3.50" shape="121.75,128.50 122.17,125.55 123.44,123.44 125.55,122.17 128.50,121.75"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="121.75,128.50 121.75,111.50"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" disallow="pedestrian bicycle" speed="8.40" length="15.66" width="3.50" shape="121.75,128.50 120.83,124.86 118.44,121.56 115.14,119.17 111.50,118.25"/>
    </edge>
    <edge id=":B1_18" function="internal">
        <lane id=":B1_18_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="111.50,124.25 113.25,124.50"/>
    </edge>
    <edge id=":B1_19" function="internal">
        <lane id=":B1_19_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="111.50,124.25 128.50,124.25"/>
    </edge>
    <edge id=":B1_20" function="internal">
        <lane id=":B1_20_0" index="0" allow="bicycle" speed="9.16" length="9.90" width="1.50" shape="111.50,124.25 116.03,123.10 120.13,120.13 120.22,120.00"/>
    </edge>
    <edge id=":B1_21" function="internal">
        <lane id=":B1_21_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="0.77" width="3.50" shape="111.50,121.75 112.26,121.86"/>
    </edge>
    <edge id=":B1_22" function="internal">
        <lane id=":B1_22_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="111.50,121.75 128.50,121.75"/>
    </edge>
    <edge id=":B1_23" function="internal">
        <lane id=":B1_23_0" index="0" disallow="pedestrian bicycle" speed="8.40" length="4.82" width="3.50" shape="111.50,121.75 115.14,120.83 116.00,120.20"/>
    </edge>
    <edge id=":B1_28" function="internal">
        <lane id=":B1_28_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="113.25,124.50 113.36,124.52 114.69,125.31 115.48,126.64 115.75,128.50"/>
    </edge>
    <edge id=":B1_29" function="internal">
        <lane id=":B1_29_0" index="0" allow="bicycle" speed="9.16" length="9.58" width="1.50" shape="120.22,120.00 123.10,116.03 124.25,111.50"/>
    </edge>
    <edge id=":B1_30" function="internal">
        <lane id=":B1_30_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.12" width="3.50" shape="112.26,121.86 114.45,122.17 116.56,123.44 117.83,125.55 118.25,128.50"/>
    </edge>
    <edge id=":B1_31" function="internal">
        <lane id=":B1_31_0" index="0" disallow="pedestrian bicycle" speed="8.40" length="10.83" width="3.50" shape="116.00,120.20 118.44,118.44 120.83,115.14 121.75,111.50"/>
    </edge>
    <edge id=":B1_c0" function="crossing" crossingEdges="B1B0 B0B1">
        <lane id=":B1_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="125.00,113.50 115.00,113.50"/>
    </edge>
    <edge id=":B1_c1" function="crossing" crossingEdges="B1C1 C1B1">
        <lane id=":B1_c1_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="126.50,125.00 126.50,115.00"/>
    </edge>
    <edge id=":B1_c2" function="crossing" crossingEdges="B1B2 B2B1">
        <lane id=":B1_c2_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="115.00,126.50 125.00,126.50"/>
    </edge>
    <edge id=":B1_c3" function="crossing" crossingEdges="B1A1 A1B1">
        <lane id=":B1_c3_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="113.50,115.00 113.50,125.00"/>
    </edge>
    <edge id=":B1_w0" function="walkingarea">
        <lane id=":B1_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="111.50,115.00 111.50,113.00 113.00,111.50 115.00,111.50 114.90,112.57 114.61,113.44 114.12,114.12 113.44,114.61 112.57,114.90"/>
    </edge>
    <edge id=":B1_w1" function="walkingarea">
        <lane id=":B1_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="125.00,111.50 127.00,111.50 128.50,113.00 128.50,115.00 127.43,114.90 126.56,114.61 125.88,114.12 125.39,113.44 125.10,112.57"/>
    </edge>
    <edge id=":B1_w2" function="walkingarea">
        <lane id=":B1_w2_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="128.50,125.00 128.50,127.00 127.00,128.50 125.00,128.50 125.10,127.43 125.39,126.56 125.88,125.88 126.56,125.39 127.43,125.10"/>
    </edge>
    <edge id=":B1_w3" function="walkingarea">
        <lane id=":B1_w3_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="115.00,128.50 113.00,128.50 111.50,127.00 111.50,125.00 112.57,125.10 113.44,125.39 114.12,125.88 114.61,126.56 114.90,127.43"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" allow="bicycle" speed="5.56" length="6.85" width="1.50" shape="115.75,231.50 115.48,233.36 114.69,234.69 113.36,235.48 111.50,235.75"/>
    </edge>
    <edge id=":B2_1" function="internal">
        <lane id=":B2_1_0" index="0" allow="bicycle" speed="9.41" length="20.56" width="1.50" shape="115.75,231.50 116.55,237.08 118.94,241.06 122.92,243.45 128.50,244.25"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.89" width="3.50" shape="118.25,231.50 117.83,234.45 116.56,236.56 114.45,237.83 111.50,238.25"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="16.53" width="3.50" shape="118.25,231.50 118.89,235.98 120.81,239.19 124.02,241.11 128.50,241.75"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="128.50,235.75 126.75,235.50"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="128.50,235.75 111.50,235.75"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="0.77" width="3.50" shape="128.50,238.25 127.74,238.14"/>
    </edge>
    <edge id=":B2_7" function="internal">
        <lane id=":B2_7_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="128.50,238.25 111.50,238.25"/>
    </edge>
    <edge id=":B2_12" function="internal">
        <lane id=":B2_12_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="126.75,235.50 126.64,235.48 125.31,234.69 124.52,233.36 124.25,231.50"/>
    </edge>
    <edge id=":B2_13" function="internal">
        <lane id=":B2_13_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.12" width="3.50" shape="127.74,238.14 125.55,237.83 123.44,236.56 122.17,234.45 121.75,231.50"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="111.50,244.25 128.50,244.25"/>
    </edge>
    <edge id=":B2_9" function="internal">
        <lane id=":B2_9_0" index="0" allow="bicycle" speed="9.41" length="10.39" width="1.50" shape="111.50,244.25 117.08,243.45 121.06,241.06 121.12,240.97"/>
    </edge>
    <edge id=":B2_10" function="internal">
        <lane id=":B2_10_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="111.50,241.75 128.50,241.75"/>
    </edge>
    <edge id=":B2_11" function="internal">
        <lane id=":B2_11_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="4.82" width="3.50" shape="111.50,241.75 115.98,241.11 116.24,240.96"/>
    </edge>
    <edge id=":B2_14" function="internal">
        <lane id=":B2_14_0" index="0" allow="bicycle" speed="9.41" length="10.17" width="1.50" shape="121.12,240.97 123.45,237.08 124.25,231.50"/>
    </edge>
    <edge id=":B2_15" function="internal">
        <lane id=":B2_15_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="11.71" width="3.50" shape="116.24,240.96 119.19,239.19 121.11,235.98 121.75,231.50"/>
    </edge>
    <edge id=":B2_c0" function="crossing" crossingEdges="B2B1 B1B2">
        <lane id=":B2_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="125.00,233.50 115.00,233.50"/>
    </edge>
    <edge id=":B2_c1" function="crossing" crossingEdges="B2C2 C2B2">
        <lane id=":B2_c1_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="126.50,245.00 126.50,235.00"/>
    </edge>
    <edge id=":B2_c2" function="crossing" crossingEdges="B2A2 A2B2">
        <lane id=":B2_c2_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="113.50,235.00 113.50,245.00"/>
    </edge>
    <edge id=":B2_w0" function="walkingarea">
        <lane id=":B2_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="111.50,235.00 111.50,233.00 113.00,231.50 115.00,231.50 114.90,232.57 114.61,233.44 114.12,234.12 113.44,234.61 112.57,234.90"/>
    </edge>
    <edge id=":B2_w1" function="walkingarea">
        <lane id=":B2_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="125.00,231.50 127.00,231.50 128.50,233.00 128.50,235.00 127.43,234.90 126.56,234.61 125.88,234.12 125.39,233.44 125.10,232.57"/>
    </edge>
    <edge id=":B2_w2" function="walkingarea">
        <lane id=":B2_w2_0" index="0" allow="pedestrian" speed="1.00" length="10.76" width="4.00" shape="124.50,245.00 128.50,245.00 128.50,247.00 111.50,247.00 111.50,245.00 115.50,245.00"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" allow="bicycle" speed="8.85" length="18.14" width="1.50" shape="244.25,7.00 243.55,2.08 241.44,-1.44 237.92,-3.55 233.00,-4.25"/>
        <lane id=":C0_0_1" index="1" disallow="pedestrian bicycle" speed="8.01" length="14.11" width="3.50" shape="241.75,7.00 241.20,3.17 239.56,0.44 236.83,-1.20 233.00,-1.75"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" allow="bicycle" speed="4.55" length="4.44" width="1.50" shape="233.00,4.25 234.20,4.42 235.06,4.94 235.58,5.80 235.75,7.00"/>
        <lane id=":C0_2_1" index="1" disallow="pedestrian bicycle" speed="6.36" length="4.11" width="3.50" shape="233.00,1.75 235.30,2.08 236.83,3.00"/>
    </edge>
    <edge id=":C0_4" function="internal">
        <lane id=":C0_4_0" index="0" disallow="pedestrian bicycle" speed="6.36" length="4.35" width="3.50" shape="236.83,3.00 236.94,3.06 237.92,4.70 238.25,7.00"/>
    </edge>
    <edge id=":C0_c0" function="crossing" crossingEdges="C0C1 C1C0">
        <lane id=":C0_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="235.00,5.00 245.00,5.00"/>
    </edge>
    <edge id=":C0_w0" function="walkingarea">
        <lane id=":C0_w0_0" index="0" allow="pedestrian" speed="1.00" length="12.30" width="4.00" shape="233.00,-5.00 233.00,-7.00 237.47,-6.65 241.03,-5.57 243.71,-3.71 245.57,-1.03 246.65,2.53 247.00,7.00 245.00,7.00 244.67,3.33 243.67,0.33 242.00,-2.00 239.67,-3.67 236.67,-4.67"/>
    </edge>
    <edge id=":C0_w1" function="walkingarea">
        <lane id=":C0_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="235.00,7.00 233.00,7.00 233.00,5.00 233.61,5.06 234.11,5.22 234.50,5.50 234.78,5.89 234.94,6.39"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" allow="bicycle" speed="5.56" length="6.85" width="1.50" shape="235.75,111.50 235.48,113.36 234.69,114.69 233.36,115.48 231.50,115.75"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="235.75,111.50 235.75,128.50"/>
    </edge>
    <edge id=":C1_2" function="internal">
        <lane id=":C1_2_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="10.89" width="3.50" shape="238.25,111.50 237.83,114.45 236.56,116.56 234.45,117.83 231.50,118.25"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="238.25,111.50 238.25,128.50"/>
    </edge>
    <edge id=":C1_4" function="internal">
        <lane id=":C1_4_0" index="0" allow="bicycle" speed="13.89" length="17.00" width="1.50" shape="244.25,128.50 244.25,111.50"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" allow="bicycle" speed="9.41" length="20.56" width="1.50" shape="244.25,128.50 243.45,122.92 241.06,118.94 237.08,116.55 231.50,115.75"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" disallow="pedestrian bicycle" speed="13.89" length="17.00" width="3.50" shape="241.75,128.50 241.75,111.50"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="16.53" width="3.50" shape="241.75,128.50 241.11,124.02 239.19,120.81 235.98,118.89 231.50,118.25"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" allow="bicycle" speed="5.56" length="1.77" width="1.50" shape="231.50,124.25 233.25,124.50"/>
    </edge>
    <edge id=":C1_9" function="internal">
        <lane id=":C1_9_0" index="0" allow="bicycle" speed="9.41" length="20.56" width="1.50" shape="231.50,124.25 237.08,123.45 241.06,121.06 243.45,117.08 244.25,111.50"/>
    </edge>
    <edge id=":C1_10" function="internal">
        <lane id=":C1_10_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="6.68" width="3.50" shape="231.50,121.75 234.45,122.17 236.56,123.44 237.20,124.50"/>
    </edge>
    <edge id=":C1_11" function="internal">
        <lane id=":C1_11_0" index="0" disallow="pedestrian bicycle" speed="8.62" length="16.53" width="3.50" shape="231.50,121.75 235.98,121.11 239.19,119.19 241.11,115.98 241.75,111.50"/>
    </edge>
    <edge id=":C1_12" function="internal">
        <lane id=":C1_12_0" index="0" allow="bicycle" speed="5.56" length="5.09" width="1.50" shape="233.25,124.50 233.36,124.52 234.69,125.31 235.48,126.64 235.75,128.50"/>
    </edge>
    <edge id=":C1_13" function="internal">
        <lane id=":C1_13_0" index="0" disallow="pedestrian bicycle" speed="7.11" length="4.20" width="3.50" shape="237.20,124.50 237.83,125.55 238.25,128.50"/>
    </edge>
    <edge id=":C1_c0" function="crossing" crossingEdges="C1C0 C0C1">
        <lane id=":C1_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="245.00,113.50 235.00,113.50"/>
    </edge>
    <edge id=":C1_c1" function="crossing" crossingEdges="C1C2 C2C1">
        <lane id=":C1_c1_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="235.00,126.50 245.00,126.50"/>
    </edge>
    <edge id=":C1_c2" function="crossing" crossingEdges="C1B1 B1C1">
        <lane id=":C1_c2_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="233.50,115.00 233.50,125.00"/>
    </edge>
    <edge id=":C1_w0" function="walkingarea">
        <lane id=":C1_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="231.50,115.00 231.50,113.00 233.00,111.50 235.00,111.50 234.90,112.57 234.61,113.44 234.12,114.12 233.44,114.61 232.57,114.90"/>
    </edge>
    <edge id=":C1_w1" function="walkingarea">
        <lane id=":C1_w1_0" index="0" allow="pedestrian" speed="1.00" length="10.76" width="4.00" shape="245.00,115.50 245.00,111.50 247.00,111.50 247.00,128.50 245.00,128.50 245.00,124.50"/>
    </edge>
    <edge id=":C1_w2" function="walkingarea">
        <lane id=":C1_w2_0" index="0" allow="pedestrian" speed="1.00" length="2.87" width="4.00" shape="235.00,128.50 233.00,128.50 231.50,127.00 231.50,125.00 232.57,125.10 233.44,125.39 234.12,125.88 234.61,126.56 234.90,127.43"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" allow="bicycle" speed="4.55" length="4.44" width="1.50" shape="235.75,233.00 235.58,234.20 235.06,235.06 234.20,235.58 233.00,235.75"/>
        <lane id=":C2_0_1" index="1" disallow="pedestrian bicycle" speed="6.36" length="8.47" width="3.50" shape="238.25,233.00 237.92,235.30 236.94,236.94 235.30,237.92 233.00,238.25"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" allow="bicycle" speed="8.85" length="18.14" width="1.50" shape="233.00,244.25 237.92,243.55 241.44,241.44 243.55,237.92 244.25,233.00"/>
        <lane id=":C2_2_1" index="1" disallow="pedestrian bicycle" speed="8.01" length="14.11" width="3.50" shape="233.00,241.75 236.83,241.20 239.56,239.56 241.20,236.83 241.75,233.00"/>
    </edge>
    <edge id=":C2_c0" function="crossing" crossingEdges="C2C1 C1C2">
        <lane id=":C2_c0_0" index="0" allow="pedestrian" speed="1.00" length="10.00" width="4.00" shape="245.00,235.00 235.00,235.00"/>
    </edge>
    <edge id=":C2_w0" function="walkingarea">
        <lane id=":C2_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="233.00,235.00 233.00,233.00 235.00,233.00 234.94,233.61 234.78,234.11 234.50,234.50 234.11,234.78 233.61,234.94"/>
    </edge>
    <edge id=":C2_w1" function="walkingarea">
        <lane id=":C2_w1_0" index="0" allow="pedestrian" speed="1.00" length="12.30" width="4.00" shape="245.00,233.00 247.00,233.00 246.65,237.47 245.57,241.03 243.71,243.71 241.03,245.57 237.47,246.65 233.00,247.00 233.00,245.00 236.67,244.67 239.67,243.67 242.00,242.00 243.67,239.67 244.67,236.67"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="2">
        <lane id="A0A1_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="-6.00,7.00 -6.00,111.50"/>
        <lane id="A0A1_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="-4.25,7.00 -4.25,111.50"/>
        <lane id="A0A1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="-1.75,7.00 -1.75,111.50"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="3">
        <lane id="A0B0_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="7.00,6.00 111.50,6.00"/>
        <lane id="A0B0_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="7.00,4.25 111.50,4.25"/>
        <lane id="A0B0_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="7.00,1.75 111.50,1.75"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="2">
        <lane id="A1A0_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="6.00,111.50 6.00,7.00"/>
        <lane id="A1A0_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="4.25,111.50 4.25,7.00"/>
        <lane id="A1A0_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="1.75,111.50 1.75,7.00"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="2">
        <lane id="A1A2_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="-6.00,128.50 -6.00,233.00"/>
        <lane id="A1A2_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="-4.25,128.50 -4.25,233.00"/>
        <lane id="A1A2_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="-1.75,128.50 -1.75,233.00"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="3">
        <lane id="A1B1_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="8.50,126.00 111.50,126.00"/>
        <lane id="A1B1_1" index="1" allow="bicycle" speed="13.89" length="103.00" width="1.50" shape="8.50,124.25 111.50,124.25"/>
        <lane id="A1B1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="103.00" width="3.50" shape="8.50,121.75 111.50,121.75"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="2">
        <lane id="A2A1_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="6.00,233.00 6.00,128.50"/>
        <lane id="A2A1_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="4.25,233.00 4.25,128.50"/>
        <lane id="A2A1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="1.75,233.00 1.75,128.50"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="3">
        <lane id="A2B2_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="7.00,246.00 111.50,246.00"/>
        <lane id="A2B2_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="7.00,244.25 111.50,244.25"/>
        <lane id="A2B2_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="7.00,241.75 111.50,241.75"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="3">
        <lane id="B0A0_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="111.50,-6.00 7.00,-6.00"/>
        <lane id="B0A0_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="111.50,-4.25 7.00,-4.25"/>
        <lane id="B0A0_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="111.50,-1.75 7.00,-1.75"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="2">
        <lane id="B0B1_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="114.00,8.50 114.00,111.50"/>
        <lane id="B0B1_1" index="1" allow="bicycle" speed="13.89" length="103.00" width="1.50" shape="115.75,8.50 115.75,111.50"/>
        <lane id="B0B1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="103.00" width="3.50" shape="118.25,8.50 118.25,111.50"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="3">
        <lane id="B0C0_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="128.50,6.00 233.00,6.00"/>
        <lane id="B0C0_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="128.50,4.25 233.00,4.25"/>
        <lane id="B0C0_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="128.50,1.75 233.00,1.75"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="3">
        <lane id="B1A1_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="111.50,114.00 8.50,114.00"/>
        <lane id="B1A1_1" index="1" allow="bicycle" speed="13.89" length="103.00" width="1.50" shape="111.50,115.75 8.50,115.75"/>
        <lane id="B1A1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="103.00" width="3.50" shape="111.50,118.25 8.50,118.25"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="2">
        <lane id="B1B0_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="126.00,111.50 126.00,8.50"/>
        <lane id="B1B0_1" index="1" allow="bicycle" speed="13.89" length="103.00" width="1.50" shape="124.25,111.50 124.25,8.50"/>
        <lane id="B1B0_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="103.00" width="3.50" shape="121.75,111.50 121.75,8.50"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="2">
        <lane id="B1B2_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="114.00,128.50 114.00,231.50"/>
        <lane id="B1B2_1" index="1" allow="bicycle" speed="13.89" length="103.00" width="1.50" shape="115.75,128.50 115.75,231.50"/>
        <lane id="B1B2_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="103.00" width="3.50" shape="118.25,128.50 118.25,231.50"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="3">
        <lane id="B1C1_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="128.50,126.00 231.50,126.00"/>
        <lane id="B1C1_1" index="1" allow="bicycle" speed="13.89" length="103.00" width="1.50" shape="128.50,124.25 231.50,124.25"/>
        <lane id="B1C1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="103.00" width="3.50" shape="128.50,121.75 231.50,121.75"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="3">
        <lane id="B2A2_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="111.50,234.00 7.00,234.00"/>
        <lane id="B2A2_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="111.50,235.75 7.00,235.75"/>
        <lane id="B2A2_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="111.50,238.25 7.00,238.25"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="2">
        <lane id="B2B1_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="126.00,231.50 126.00,128.50"/>
        <lane id="B2B1_1" index="1" allow="bicycle" speed="13.89" length="103.00" width="1.50" shape="124.25,231.50 124.25,128.50"/>
        <lane id="B2B1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="103.00" width="3.50" shape="121.75,231.50 121.75,128.50"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="3">
        <lane id="B2C2_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="128.50,246.00 233.00,246.00"/>
        <lane id="B2C2_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="128.50,244.25 233.00,244.25"/>
        <lane id="B2C2_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="128.50,241.75 233.00,241.75"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="3">
        <lane id="C0B0_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="233.00,-6.00 128.50,-6.00"/>
        <lane id="C0B0_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="233.00,-4.25 128.50,-4.25"/>
        <lane id="C0B0_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="233.00,-1.75 128.50,-1.75"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="2">
        <lane id="C0C1_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="234.00,7.00 234.00,111.50"/>
        <lane id="C0C1_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="235.75,7.00 235.75,111.50"/>
        <lane id="C0C1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="238.25,7.00 238.25,111.50"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="3">
        <lane id="C1B1_0" index="0" allow="pedestrian" speed="13.89" length="103.00" width="2.00" shape="231.50,114.00 128.50,114.00"/>
        <lane id="C1B1_1" index="1" allow="bicycle" speed="13.89" length="103.00" width="1.50" shape="231.50,115.75 128.50,115.75"/>
        <lane id="C1B1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="103.00" width="3.50" shape="231.50,118.25 128.50,118.25"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="2">
        <lane id="C1C0_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="246.00,111.50 246.00,7.00"/>
        <lane id="C1C0_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="244.25,111.50 244.25,7.00"/>
        <lane id="C1C0_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="241.75,111.50 241.75,7.00"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="2">
        <lane id="C1C2_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="234.00,128.50 234.00,233.00"/>
        <lane id="C1C2_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="235.75,128.50 235.75,233.00"/>
        <lane id="C1C2_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="238.25,128.50 238.25,233.00"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="3">
        <lane id="C2B2_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="233.00,234.00 128.50,234.00"/>
        <lane id="C2B2_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="233.00,235.75 128.50,235.75"/>
        <lane id="C2B2_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="233.00,238.25 128.50,238.25"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="2">
        <lane id="C2C1_0" index="0" allow="pedestrian" speed="13.89" length="104.50" width="2.00" shape="246.00,233.00 246.00,128.50"/>
        <lane id="C2C1_1" index="1" allow="bicycle" speed="13.89" length="104.50" width="1.50" shape="244.25,233.00 244.25,128.50"/>
        <lane id="C2C1_2" index="2" disallow="pedestrian bicycle" speed="13.89" length="104.50" width="3.50" shape="241.75,233.00 241.75,128.50"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="B0A0_0 B0A0_1 B0A0_2 A1A0_0 A1A0_1 A1A0_2 :A0_w1_0" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1 :A0_c0_0" shape="7.00,-7.00 7.00,7.00 -7.00,7.00 -6.61,2.72 -5.44,-0.78 -3.50,-3.50 -0.78,-5.44 2.72,-6.61">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="120.00" incLanes="A0A1_0 A0A1_1 A0A1_2 B1A1_0 B1A1_1 B1A1_2 A2A1_0 A2A1_1 A2A1_2 :A1_w1_0 :A1_w2_0 :A1_w0_0" intLanes=":A1_0_0 :A1_1_0 :A1_2_0 :A1_3_0 :A1_12_0 :A1_5_0 :A1_13_0 :A1_7_0 :A1_8_0 :A1_9_0 :A1_10_0 :A1_11_0 :A1_c0_0 :A1_c1_0 :A1_c2_0" shape="-7.00,111.50 7.00,111.50 7.17,112.33 7.38,112.62 7.67,112.83 8.04,112.96 8.50,113.00 8.50,127.00 7.67,127.17 7.38,127.38 7.17,127.67 7.04,128.04 7.00,128.50 -7.00,128.50">
        <request index="0"  response="000000000100000" foes="101000000100000" cont="0"/>
        <request index="1"  response="010111110100100" foes="011111110100100" cont="0"/>
        <request index="2"  response="000000010100000" foes="101000010100010" cont="0"/>
        <request index="3"  response="010111010100000" foes="011111010100000" cont="0"/>
        <request index="4"  response="001000000000000" foes="011001000000000" cont="1"/>
        <request index="5"  response="100000000000000" foes="110101001001111" cont="0"/>
        <request index="6"  response="001000000100000" foes="011101000100000" cont="1"/>
        <request index="7"  response="100000000000000" foes="110101000001110" cont="0"/>
        <request index="8"  response="010000000000000" foes="110000000000010" cont="0"/>
        <request index="9"  response="000000011110000" foes="101010011111010" cont="0"/>
        <request index="10" response="010001000000000" foes="110001000001010" cont="0"/>
        <request index="11" response="000000011100000" foes="101000011101010" cont="0"/>
        <request index="12" response="000101000001111" foes="000101001011111" cont="0"/>
        <request index="13" response="000000011110000" foes="000010111111010" cont="0"/>
        <request index="14" response="000111100000101" foes="000111110100101" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="240.00" incLanes="A1A2_0 A1A2_1 A1A2_2 B2A2_0 B2A2_1 B2A2_2 :A2_w1_0" intLanes=":A2_0_0 :A2_0_1 :A2_2_0 :A2_4_0 :A2_c0_0" shape="-7.00,233.00 7.00,233.00 7.00,247.00 2.72,246.61 -0.78,245.44 -3.50,243.50 -5.44,240.78 -6.61,237.28">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="120.00" y="0.00" incLanes="C0B0_0 C0B0_1 C0B0_2 B1B0_0 B1B0_1 B1B0_2 A0B0_0 A0B0_1 A0B0_2 :B0_w1_0 :B0_w2_0 :B0_w0_0" intLanes=":B0_0_0 :B0_12_0 :B0_2_0 :B0_13_0 :B0_4_0 :B0_5_0 :B0_6_0 :B0_7_0 :B0_14_0 :B0_9_0 :B0_15_0 :B0_11_0 :B0_c0_0 :B0_c1_0 :B0_c2_0" shape="128.50,-7.00 128.50,7.00 127.67,7.17 127.38,7.38 127.17,7.67 127.04,8.04 127.00,8.50 113.00,8.50 112.83,7.67 112.62,7.38 112.33,7.17 111.96,7.04 111.50,7.00 111.50,-7.00">
        <request index="0"  response="000000000000000" foes="101000000100000" cont="0"/>
        <request index="1"  response="010111100000100" foes="011111110100100" cont="1"/>
        <request index="2"  response="000000000000000" foes="101000010100010" cont="0"/>
        <request index="3"  response="010111000000000" foes="011111010100000" cont="1"/>
        <request index="4"  response="001001000000000" foes="011001000000000" cont="0"/>
        <request index="5"  response="100101000001111" foes="110101001001111" cont="0"/>
        <request index="6"  response="001101000100000" foes="011101000100000" cont="0"/>
        <request index="7"  response="100101000001110" foes="110101000001110" cont="0"/>
        <request index="8"  response="010000000000000" foes="110000000000010" cont="1"/>
        <request index="9"  response="000000000000000" foes="101010011111010" cont="0"/>
        <request index="10" response="010001000000000" foes="110001000001010" cont="1"/>
        <request index="11" response="000000000000000" foes="101000011101010" cont="0"/>
        <request index="12" response="000101000001111" foes="000101001011111" cont="0"/>
        <request index="13" response="000000011110000" foes="000010111111010" cont="0"/>
        <request index="14" response="000111100000101" foes="000111110100101" cont="0"/>
    </junction>
    <junction id="B1" type="priority" x="120.00" y="120.00" incLanes="B0B1_0 B0B1_1 B0B1_2 C1B1_0 C1B1_1 C1B1_2 B2B1_0 B2B1_1 B2B1_2 A1B1_0 A1B1_1 A1B1_2 :B1_w1_0 :B1_w2_0 :B1_w3_0 :B1_w0_0" intLanes=":B1_0_0 :B1_1_0 :B1_2_0 :B1_3_0 :B1_4_0 :B1_5_0 :B1_24_0 :B1_7_0 :B1_25_0 :B1_26_0 :B1_10_0 :B1_27_0 :B1_12_0 :B1_13_0 :B1_14_0 :B1_15_0 :B1_16_0 :B1_17_0 :B1_28_0 :B1_19_0 :B1_29_0 :B1_30_0 :B1_22_0 :B1_31_0 :B1_c0_0 :B1_c1_0 :B1_c2_0 :B1_c3_0" shape="113.00,111.50 127.00,111.50 127.17,112.33 127.38,112.62 127.67,112.83 128.04,112.96 128.50,113.00 128.50,127.00 127.67,127.17 127.38,127.38 127.17,127.67 127.04,128.04 127.00,128.50 113.00,128.50 112.83,127.67 112.62,127.38 112.33,127.17 111.96,127.04 111.50,127.00 111.50,113.00 112.33,112.83 112.62,112.62 112.83,112.33 112.96,111.96">
        <request index="0"  response="1000000000000000000010000000" foes="1001000000000100000010000000" cont="0"/>
        <request index="1"  response="0000111111000000010110000000" foes="0101111111100100010110001000" cont="0"/>
        <request index="2"  response="0010110110111111110110010000" foes="0011110110111111110110011000" cont="0"/>
        <request index="3"  response="1000000000000000010010000110" foes="1001000000100100010010000110" cont="0"/>
        <request index="4"  response="0000111110000000110110000000" foes="0101111110100100110110000100" cont="0"/>
        <request index="5"  response="0010110100011010110110000000" foes="0011110100011010110110000000" cont="0"/>
        <request index="6"  response="0001000000000000000000000000" foes="0011000100000010000000000000" cont="1"/>
        <request index="7"  response="0000000000000000000000000000" foes="1010100100010110001000111111" cont="0"/>
        <request index="8"  response="0100011011000000010000000000" foes="0110111111110110011000110110" cont="1"/>
        <request index="9"  response="0001000000000000000110000000" foes="0011100100010010000110000000" cont="1"/>
        <request index="10" response="0000000000000000000000000000" foes="1010100100110110000100111110" cont="0"/>
        <request index="11" response="0100011010000000000000000000" foes="0110011010110110000000110100" cont="1"/>
        <request index="12" response="0010000010000000000000000000" foes="0110000010000000000000000100" cont="0"/>
        <request index="13" response="0000010110000000111111000000" foes="0101010110001000111111100100" cont="0"/>
        <request index="14" response="1000110110010000110110011011" foes="1100110110011000110110111111" cont="0"/>
        <request index="15" response="0010010010000110000000000000" foes="0110010010000110000000100100" cont="0"/>
        <request index="16" response="0000110110000000111110000000" foes="0101110110000100111110100100" cont="0"/>
        <request index="17" response="1000110110000000110100011010" foes="1100110110000000110100011010" cont="0"/>
        <request index="18" response="0100000000000000000000000000" foes="1100000000000000000100000010" cont="1"/>
        <request index="19" response="0000000000000000000000000000" foes="1010001000111111100100010110" cont="0"/>
        <request index="20" response="0001010000000000111111000000" foes="1001011000110110111111110110" cont="1"/>
        <request index="21" response="0100000110000000000000000000" foes="1100000110000000100100010010" cont="1"/>
        <request index="22" response="0000000000000000000000000000" foes="1010000100111110100100110110" cont="0"/>
        <request index="23" response="0001000000000000011010000000" foes="1001000000110100011010110110" cont="1"/>
        <request index="24" response="0000000000010010000000111111" foes="0000100100010010001001111111" cont="0"/>
        <request index="25" response="0000010010000000111111000000" foes="0000010010001001111111100100" cont="0"/>
        <request index="26" response="0000000000111111000000010010" foes="0000001001111111100100010010" cont="0"/>
        <request index="27" response="0000111111000000010010000000" foes="0000111111100100010010001001" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="120.00" y="240.00" incLanes="B1B2_0 B1B2_1 B1B2_2 C2B2_0 C2B2_1 C2B2_2 A2B2_0 A2B2_1 A2B2_2 :B2_w1_0 :B2_w2_0 :B2_w0_0" intLanes=":B2_0_0 :B2_1_0 :B2_2_0 :B2_3_0 :B2_12_0 :B2_5_0 :B2_13_0 :B2_7_0 :B2_8_0 :B2_14_0 :B2_10_0 :B2_15_0 :B2_c0_0 :B2_c1_0 :B2_c2_0" shape="113.00,231.50 127.00,231.50 127.17,232.33 127.38,232.62 127.67,232.83 128.04,232.96 128.50,233.00 128.50,247.00 111.50,247.00 111.50,233.00 112.33,232.83 112.62,232.62 112.83,232.33 112.96,231.96">
        <request index="0"  response="100000000100000" foes="101000000100000" cont="0"/>
        <request index="1"  response="010111110100000" foes="011111110100100" cont="0"/>
        <request index="2"  response="100000010100010" foes="101000010100010" cont="0"/>
        <request index="3"  response="010111010100000" foes="011111010100000" cont="0"/>
        <request index="4"  response="001000000000000" foes="011001000000000" cont="1"/>
        <request index="5"  response="000000000000000" foes="110101001001111" cont="0"/>
        <request index="6"  response="001000000100000" foes="011101000100000" cont="1"/>
        <request index="7"  response="000000000000000" foes="110101000001110" cont="0"/>
        <request index="8"  response="000000000000000" foes="110000000000010" cont="0"/>
        <request index="9"  response="001010011110000" foes="101010011111010" cont="1"/>
        <request index="10" response="000000000000000" foes="110001000001010" cont="0"/>
        <request index="11" response="001000011100000" foes="101000011101010" cont="1"/>
        <request index="12" response="000000000001111" foes="000101001011111" cont="0"/>
        <request index="13" response="000010111110000" foes="000010111111010" cont="0"/>
        <request index="14" response="000111110100000" foes="000111110100101" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="240.00" y="0.00" incLanes="C1C0_0 C1C0_1 C1C0_2 B0C0_0 B0C0_1 B0C0_2 :C0_w1_0" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_4_0 :C0_c0_0" shape="247.00,7.00 233.00,7.00 233.00,-7.00 237.28,-6.61 240.78,-5.44 243.50,-3.50 245.44,-0.78 246.61,2.72">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="1"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="240.00" y="120.00" incLanes="C0C1_0 C0C1_1 C0C1_2 C2C1_0 C2C1_1 C2C1_2 B1C1_0 B1C1_1 B1C1_2 :C1_w1_0 :C1_w2_0 :C1_w0_0" intLanes=":C1_0_0 :C1_1_0 :C1_2_0 :C1_3_0 :C1_4_0 :C1_5_0 :C1_6_0 :C1_7_0 :C1_12_0 :C1_9_0 :C1_13_0 :C1_11_0 :C1_c0_0 :C1_c1_0 :C1_c2_0" shape="233.00,111.50 247.00,111.50 247.00,128.50 233.00,128.50 232.83,127.67 232.62,127.38 232.33,127.17 231.96,127.04 231.50,127.00 231.50,113.00 232.33,112.83 232.62,112.62 232.83,112.33 232.96,111.96">
        <request index="0"  response="100000000000000" foes="101000000100000" cont="0"/>
        <request index="1"  response="000111100000000" foes="011111110100100" cont="0"/>
        <request index="2"  response="100000000000010" foes="101000010100010" cont="0"/>
        <request index="3"  response="000111000000000" foes="011111010100000" cont="0"/>
        <request index="4"  response="000001000000000" foes="011001000000000" cont="0"/>
        <request index="5"  response="100101001001111" foes="110101001001111" cont="0"/>
        <request index="6"  response="000101000000000" foes="011101000100000" cont="0"/>
        <request index="7"  response="100101000001110" foes="110101000001110" cont="0"/>
        <request index="8"  response="010000000000000" foes="110000000000010" cont="1"/>
        <request index="9"  response="001000000000000" foes="101010011111010" cont="0"/>
        <request index="10" response="010001000000000" foes="110001000001010" cont="1"/>
        <request index="11" response="001000000000000" foes="101000011101010" cont="0"/>
        <request index="12" response="000000001011111" foes="000101001011111" cont="0"/>
        <request index="13" response="000000011111010" foes="000010111111010" cont="0"/>
        <request index="14" response="000111100000000" foes="000111110100101" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="240.00" y="240.00" incLanes="C1C2_0 C1C2_1 C1C2_2 B2C2_0 B2C2_1 B2C2_2 :C2_w1_0" intLanes=":C2_0_0 :C2_0_1 :C2_2_0 :C2_2_1 :C2_c0_0" shape="233.00,233.00 247.00,233.00 246.61,237.28 245.44,240.78 243.50,243.50 240.78,245.44 237.28,246.61 233.00,247.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="10000" foes="10000" cont="0"/>
        <request index="3" response="10000" foes="10000" cont="0"/>
        <request index="4" response="00011" foes="01111" cont="0"/>
    </junction>

    <junction id=":A1_12_0" type="internal" x="6.75" y="115.50" incLanes=":A1_4_0" intLanes=":A1_9_0 :A1_11_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A1_13_0" type="internal" x="2.80" y="115.50" incLanes=":A1_6_0" intLanes=":A1_5_0 :A1_9_0 :A1_11_0 :A1_c0_0 :A1_c1_0"/>
    <junction id=":A2_4_0" type="internal" x="3.17" y="237.00" incLanes=":A2_2_1" intLanes=":A2_c0_0"/>
    <junction id=":B0_12_0" type="internal" x="118.88" y="-0.97" incLanes=":B0_1_0 A0B0_1 A0B0_2" intLanes=":B0_2_0 :B0_5_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0 :B0_11_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_13_0" type="internal" x="123.76" y="-0.96" incLanes=":B0_3_0 A0B0_1 A0B0_2" intLanes=":B0_5_0 :B0_7_0 :B0_8_0 :B0_9_0 :B0_10_0 :B0_11_0 :B0_c0_0 :B0_c1_0"/>
    <junction id=":B0_14_0" type="internal" x="113.25" y="4.50" incLanes=":B0_8_0" intLanes=":B0_1_0 :B0_3_0 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B0_15_0" type="internal" x="112.26" y="1.86" incLanes=":B0_10_0 A0B0_1" intLanes=":B0_1_0 :B0_3_0 :B0_9_0 :B0_c1_0 :B0_c2_0"/>
    <junction id=":B1_24_0" type="internal" x="126.75" y="115.50" incLanes=":B1_6_0" intLanes=":B1_13_0 :B1_16_0 :B1_20_0 :B1_23_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_25_0" type="internal" x="119.78" y="120.00" incLanes=":B1_8_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_2_0 :B1_4_0 :B1_5_0 :B1_10_0 :B1_13_0 :B1_14_0 :B1_16_0 :B1_17_0 :B1_18_0 :B1_19_0 :B1_20_0 :B1_21_0 :B1_22_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_26_0" type="internal" x="127.74" y="118.14" incLanes=":B1_9_0 C1B1_1" intLanes=":B1_7_0 :B1_8_0 :B1_13_0 :B1_16_0 :B1_20_0 :B1_23_0 :B1_c0_0 :B1_c1_0"/>
    <junction id=":B1_27_0" type="internal" x="124.00" y="119.80" incLanes=":B1_11_0 A1B1_1 A1B1_2" intLanes=":B1_1_0 :B1_2_0 :B1_4_0 :B1_5_0 :B1_13_0 :B1_14_0 :B1_16_0 :B1_17_0 :B1_18_0 :B1_19_0 :B1_20_0 :B1_21_0 :B1_22_0 :B1_c1_0 :B1_c2_0"/>
    <junction id=":B1_28_0" type="internal" x="113.25" y="124.50" incLanes=":B1_18_0" intLanes=":B1_1_0 :B1_4_0 :B1_8_0 :B1_11_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_29_0" type="internal" x="120.22" y="120.00" incLanes=":B1_20_0 :B1_8_0 C1B1_1 C1B1_2" intLanes=":B1_25_0 :B1_1_0 :B1_2_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_13_0 :B1_14_0 :B1_16_0 :B1_17_0 :B1_22_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B1_30_0" type="internal" x="112.26" y="121.86" incLanes=":B1_21_0 A1B1_1" intLanes=":B1_1_0 :B1_4_0 :B1_8_0 :B1_11_0 :B1_19_0 :B1_20_0 :B1_c2_0 :B1_c3_0"/>
    <junction id=":B1_31_0" type="internal" x="116.00" y="120.20" incLanes=":B1_23_0 :B1_8_0 C1B1_1 C1B1_2" intLanes=":B1_25_0 :B1_1_0 :B1_2_0 :B1_4_0 :B1_5_0 :B1_6_0 :B1_7_0 :B1_8_0 :B1_9_0 :B1_10_0 :B1_13_0 :B1_14_0 :B1_16_0 :B1_17_0 :B1_c0_0 :B1_c3_0"/>
    <junction id=":B2_12_0" type="internal" x="126.75" y="235.50" incLanes=":B2_4_0" intLanes=":B2_9_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_13_0" type="internal" x="127.74" y="238.14" incLanes=":B2_6_0 C2B2_1" intLanes=":B2_5_0 :B2_9_0 :B2_11_0 :B2_c0_0 :B2_c1_0"/>
    <junction id=":B2_14_0" type="internal" x="121.12" y="240.97" incLanes=":B2_9_0 C2B2_1 C2B2_2" intLanes=":B2_1_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_10_0 :B2_c0_0 :B2_c2_0"/>
    <junction id=":B2_15_0" type="internal" x="116.24" y="240.96" incLanes=":B2_11_0 C2B2_1 C2B2_2" intLanes=":B2_1_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_7_0 :B2_c0_0 :B2_c2_0"/>
    <junction id=":C0_4_0" type="internal" x="236.83" y="3.00" incLanes=":C0_2_1" intLanes=":C0_c0_0"/>
    <junction id=":C1_12_0" type="internal" x="233.25" y="124.50" incLanes=":C1_8_0" intLanes=":C1_1_0 :C1_3_0 :C1_c1_0 :C1_c2_0"/>
    <junction id=":C1_13_0" type="internal" x="237.20" y="124.50" incLanes=":C1_10_0" intLanes=":C1_1_0 :C1_3_0 :C1_9_0 :C1_c1_0 :C1_c2_0"/>

    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_0_0" dir="s" state="m"/>
    <connection from="A0A1" to="A1B1" fromLane="1" toLane="1" via=":A1_1_0" dir="r" state="m"/>
    <connection from="A0A1" to="A1A2" fromLane="2" toLane="2" via=":A1_2_0" dir="s" state="m"/>
    <connection from="A0A1" to="A1B1" fromLane="2" toLane="2" via=":A1_3_0" dir="r" state="m"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_8_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_9_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_10_0" dir="l" state="m"/>
    <connection from="A0B0" to="B0C0" fromLane="2" toLane="2" via=":B0_11_0" dir="s" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_2_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="2" toLane="2" via=":A0_2_1" dir="l" state="m"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_0_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="2" toLane="2" via=":A2_0_1" dir="r" state="M"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_18_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_19_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_20_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_21_0" dir="l" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="2" toLane="2" via=":B1_22_0" dir="s" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_23_0" dir="r" state="m"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_8_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_9_0" dir="s" state="m"/>
    <connection from="A2A1" to="A1B1" fromLane="2" toLane="2" via=":A1_10_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="2" toLane="2" via=":A1_11_0" dir="s" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_8_0" dir="s" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_9_0" dir="r" state="m"/>
    <connection from="A2B2" to="B2C2" fromLane="2" toLane="2" via=":B2_10_0" dir="s" state="M"/>
    <connection from="A2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_11_0" dir="r" state="m"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_0_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="2" toLane="2" via=":A0_0_1" dir="r" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_0_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_1_0" dir="s" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="1" toLane="1" via=":B1_2_0" dir="r" state="m"/>
    <connection from="B0B1" to="B1A1" fromLane="2" toLane="2" via=":B1_3_0" dir="l" state="m"/>
    <connection from="B0B1" to="B1B2" fromLane="2" toLane="2" via=":B1_4_0" dir="s" state="m"/>
    <connection from="B0B1" to="B1C1" fromLane="2" toLane="2" via=":B1_5_0" dir="r" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="2" toLane="2" via=":C0_2_1" dir="l" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_4_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="1" toLane="1" via=":A1_5_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="2" toLane="2" via=":A1_6_0" dir="l" state="m"/>
    <connection from="B1A1" to="A1A2" fromLane="2" toLane="2" via=":A1_7_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_4_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="1" toLane="1" via=":B0_5_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="2" toLane="2" via=":B0_6_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="2" toLane="2" via=":B0_7_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="1" toLane="1" via=":B2_1_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="2" toLane="2" via=":B2_2_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="2" toLane="2" via=":B2_3_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_8_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="1" toLane="1" via=":C1_9_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="2" toLane="2" via=":C1_10_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="2" toLane="2" via=":C1_11_0" dir="r" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_2_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="2" toLane="2" via=":A2_2_1" dir="l" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_12_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_13_0" dir="s" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="1" toLane="1" via=":B1_14_0" dir="r" state="m"/>
    <connection from="B2B1" to="B1C1" fromLane="2" toLane="2" via=":B1_15_0" dir="l" state="m"/>
    <connection from="B2B1" to="B1B0" fromLane="2" toLane="2" via=":B1_16_0" dir="s" state="m"/>
    <connection from="B2B1" to="B1A1" fromLane="2" toLane="2" via=":B1_17_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_0" dir="r" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="2" toLane="2" via=":C2_2_1" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_0_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_1_0" dir="r" state="m"/>
    <connection from="C0B0" to="B0A0" fromLane="2" toLane="2" via=":B0_2_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="2" toLane="2" via=":B0_3_0" dir="r" state="m"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_0_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_1_0" dir="s" state="m"/>
    <connection from="C0C1" to="C1B1" fromLane="2" toLane="2" via=":C1_2_0" dir="l" state="m"/>
    <connection from="C0C1" to="C1C2" fromLane="2" toLane="2" via=":C1_3_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_6_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_7_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_8_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="2" toLane="2" via=":B1_9_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="2" toLane="2" via=":B1_10_0" dir="s" state="M"/>
    <connection from="C1B1" to="B1B2" fromLane="2" toLane="2" via=":B1_11_0" dir="r" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="2" toLane="2" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_0" dir="l" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="2" toLane="2" via=":C2_0_1" dir="l" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_5_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="2" toLane="2" via=":B2_6_0" dir="l" state="m"/>
    <connection from="C2B2" to="B2A2" fromLane="2" toLane="2" via=":B2_7_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_4_0" dir="s" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" dir="r" state="m"/>
    <connection from="C2C1" to="C1C0" fromLane="2" toLane="2" via=":C1_6_0" dir="s" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="2" toLane="2" via=":C1_7_0" dir="r" state="m"/>

    <connection from=":A0_0" to="A0A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A0_0" to="A0A1" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":A0_2" to="A0B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0B0" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":A1_0" to="A1A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_1" to="A1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_2" to="A1A2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A1_3" to="A1B1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A0" fromLane="0" toLane="1" via=":A1_12_0" dir="l" state="m"/>
    <connection from=":A1_12" to="A1A0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":A1_5" to="A1A2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A1_6" to="A1A0" fromLane="0" toLane="2" via=":A1_13_0" dir="l" state="m"/>
    <connection from=":A1_13" to="A1A0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":A1_7" to="A1A2" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_9" to="A1A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":A1_10" to="A1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":A1_11" to="A1A0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":A2_0" to="A2B2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":A2_0" to="A2B2" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":A2_2" to="A2A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A2_2" to="A2A1" fromLane="1" toLane="2" via=":A2_4_0" dir="l" state="m"/>
    <connection from=":A2_4" to="A2A1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_1" to="B0B1" fromLane="0" toLane="1" via=":B0_12_0" dir="r" state="m"/>
    <connection from=":B0_12" to="B0B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B0_2" to="B0A0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":B0_3" to="B0B1" fromLane="0" toLane="2" via=":B0_13_0" dir="r" state="m"/>
    <connection from=":B0_13" to="B0B1" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":B0_4" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_5" to="B0A0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B0_6" to="B0C0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B0_7" to="B0A0" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" via=":B0_14_0" dir="l" state="m"/>
    <connection from=":B0_14" to="B0B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B0_9" to="B0C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B0_10" to="B0B1" fromLane="0" toLane="2" via=":B0_15_0" dir="l" state="m"/>
    <connection from=":B0_15" to="B0B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B0_11" to="B0C0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_1" to="B1B2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_2" to="B1C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_3" to="B1A1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":B1_5" to="B1C1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":B1_6" to="B1B0" fromLane="0" toLane="1" via=":B1_24_0" dir="l" state="m"/>
    <connection from=":B1_24" to="B1B0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_7" to="B1A1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_8" to="B1B2" fromLane="0" toLane="1" via=":B1_25_0" dir="r" state="m"/>
    <connection from=":B1_25" to="B1B2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_9" to="B1B0" fromLane="0" toLane="2" via=":B1_26_0" dir="l" state="m"/>
    <connection from=":B1_26" to="B1B0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_10" to="B1A1" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":B1_11" to="B1B2" fromLane="0" toLane="2" via=":B1_27_0" dir="r" state="m"/>
    <connection from=":B1_27" to="B1B2" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":B1_12" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_13" to="B1B0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_14" to="B1A1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B1_15" to="B1C1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B1_16" to="B1B0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":B1_18" to="B1B2" fromLane="0" toLane="1" via=":B1_28_0" dir="l" state="m"/>
    <connection from=":B1_28" to="B1B2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B1_19" to="B1C1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B1_20" to="B1B0" fromLane="0" toLane="1" via=":B1_29_0" dir="r" state="m"/>
    <connection from=":B1_29" to="B1B0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B1_21" to="B1B2" fromLane="0" toLane="2" via=":B1_30_0" dir="l" state="m"/>
    <connection from=":B1_30" to="B1B2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B1_22" to="B1C1" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":B1_23" to="B1B0" fromLane="0" toLane="2" via=":B1_31_0" dir="r" state="m"/>
    <connection from=":B1_31" to="B1B0" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_1" to="B2C2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":B2_2" to="B2A2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":B2_4" to="B2B1" fromLane="0" toLane="1" via=":B2_12_0" dir="l" state="m"/>
    <connection from=":B2_12" to="B2B1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":B2_5" to="B2A2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_6" to="B2B1" fromLane="0" toLane="2" via=":B2_13_0" dir="l" state="m"/>
    <connection from=":B2_13" to="B2B1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":B2_7" to="B2A2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":B2_8" to="B2C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":B2_9" to="B2B1" fromLane="0" toLane="1" via=":B2_14_0" dir="r" state="m"/>
    <connection from=":B2_14" to="B2B1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":B2_10" to="B2C2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":B2_11" to="B2B1" fromLane="0" toLane="2" via=":B2_15_0" dir="r" state="m"/>
    <connection from=":B2_15" to="B2B1" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="2" dir="r" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="1" toLane="2" via=":C0_4_0" dir="l" state="m"/>
    <connection from=":C0_4" to="C0C1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_1" to="C1C2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_2" to="C1B1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C1_4" to="C1C0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":C1_7" to="C1B1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":C1_8" to="C1C2" fromLane="0" toLane="1" via=":C1_12_0" dir="l" state="m"/>
    <connection from=":C1_12" to="C1C2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":C1_9" to="C1C0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C1_10" to="C1C2" fromLane="0" toLane="2" via=":C1_13_0" dir="l" state="m"/>
    <connection from=":C1_13" to="C1C2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C1_11" to="C1C0" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="1" toLane="2" dir="r" state="M"/>

    <connection from=":A0_c0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w0" to="A0A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0A0" to=":A0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A0_w1" to=":A0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A0_w1" to="A0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A0" to=":A0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c0" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_c2" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w0" to=":A1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w0" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0A1" to=":A1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w1" to=":A1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w1" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1A1" to=":A1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_w2" to=":A1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A1_w2" to="A1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2A1" to=":A1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_c0" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w0" to="A2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1A2" to=":A2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A2_w1" to=":A2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":A2_w1" to="A2A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2A2" to=":A2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c1" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_c2" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w0" to=":B0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w0" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0B0" to=":B0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w1" to=":B0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w1" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B0" to=":B0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_w2" to=":B0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B0_w2" to="B0B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A0B0" to=":B0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c0" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c2" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_c3" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w0" to=":B1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w0" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0B1" to=":B1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w1" to=":B1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1B1" to=":B1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w2" to=":B1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w2" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2B1" to=":B1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_w3" to=":B1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B1_w3" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A1B1" to=":B1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c0" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c1" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_c2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w0" to=":B2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1B2" to=":B2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w1" to=":B2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w1" to="B2B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2B2" to=":B2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_w2" to=":B2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":B2_w2" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2B2" to=":B2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_c0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w0" to="C0B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C0" to=":C0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C0_w1" to=":C0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C0_w1" to="C0C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B0C0" to=":C0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c0" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_c2" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w0" to=":C1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w0" to="C1B1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C0C1" to=":C1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w1" to=":C1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2C1" to=":C1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_w2" to=":C1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C1_w2" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B1C1" to=":C1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_c0" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w0" to="C2B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C1C2" to=":C2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C2_w1" to=":C2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":C2_w1" to="C2C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2C2" to=":C2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
