<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" walkingareas="true" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,-0.00" convBoundary="0.00,0.00,1593.78,2141.25" origBoundary="0.00,0.00,1593.78,2141.25" projParameter="!"/>

    <edge id=":1192507866_0" function="internal">
        <lane id=":1192507866_0_0" index="0" allow="delivery" speed="5.56" length="0.91" shape="1070.63,788.19 1070.59,787.92 1070.55,787.74 1070.50,787.56 1070.41,787.31"/>
    </edge>
    <edge id=":1192507866_1" function="internal">
        <lane id=":1192507866_1_0" index="0" allow="delivery" speed="5.56" length="0.30" shape="1067.39,788.36 1067.42,788.44 1067.44,788.50 1067.45,788.56 1067.46,788.65"/>
    </edge>
    <edge id=":1356130726_w0" function="walkingarea">
        <lane id=":1356130726_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="940.80,492.47 940.43,489.29 940.06,486.11"/>
    </edge>
    <edge id=":1356130728_0" function="internal">
        <lane id=":1356130728_0_0" index="0" allow="delivery" speed="5.70" length="2.51" shape="1010.02,620.39 1008.66,620.10 1007.85,619.34"/>
    </edge>
    <edge id=":1356130728_1" function="internal">
        <lane id=":1356130728_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.15" shape="1010.02,620.39 1000.80,620.82"/>
        <lane id=":1356130728_1_1" index="1" disallow="pedestrian" speed="13.89" length="9.15" shape="1010.10,623.59 1001.03,624.01"/>
    </edge>
    <edge id=":1356130728_5" function="internal">
        <lane id=":1356130728_5_0" index="0" allow="delivery" speed="5.70" length="4.19" shape="1007.85,619.34 1007.67,619.17 1007.05,617.59 1006.81,615.36"/>
    </edge>
    <edge id=":1356130728_3" function="internal">
        <lane id=":1356130728_3_0" index="0" allow="delivery" speed="5.80" length="6.72" shape="1003.61,615.44 1003.48,617.71 1002.97,619.37 1002.07,620.41 1000.80,620.82"/>
    </edge>
    <edge id=":1356130728_4" function="internal">
        <lane id=":1356130728_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1003.61,615.44 1004.43,616.62 1005.24,617.00 1006.03,616.58 1006.81,615.36"/>
    </edge>
    <edge id=":1356130728_c0" function="crossing" crossingEdges="121068764 -121068764">
        <lane id=":1356130728_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1008.45,617.33 1002.05,617.47"/>
    </edge>
    <edge id=":1356130728_w0" function="walkingarea">
        <lane id=":1356130728_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.58" width="4.00" shape="1008.40,615.33 1009.94,616.79 1009.99,618.79 1009.53,618.70 1009.14,618.42 1008.84,617.94 1008.62,617.27 1008.47,616.39"/>
    </edge>
    <edge id=":1356130728_w1" function="walkingarea">
        <lane id=":1356130728_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.62" width="4.00" shape="1000.69,619.22 1000.55,617.23 1002.01,615.47 1001.99,616.59 1001.90,617.51 1001.72,618.24 1001.46,618.76 1001.12,619.09"/>
    </edge>
    <edge id=":1356130740_0" function="internal">
        <lane id=":1356130740_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.42" shape="929.36,485.93 931.04,495.20"/>
    </edge>
    <edge id=":1356130740_c0" function="crossing" crossingEdges="9363503#1">
        <lane id=":1356130740_c0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="929.11,493.51 932.26,492.94"/>
    </edge>
    <edge id=":1356130740_w1" function="walkingarea">
        <lane id=":1356130740_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.89" width="4.00" shape="933.50,490.09 933.84,493.27 932.61,494.91 932.36,493.74 932.11,492.65 931.98,491.70 932.09,490.92 932.55,490.37"/>
    </edge>
    <edge id=":1356130740_w2" function="walkingarea">
        <lane id=":1356130740_w2_0" index="0" allow="pedestrian" speed="1.00" length="6.38" width="4.00" shape="928.75,491.55 929.46,495.48 927.50,495.84 925.82,486.57 927.79,486.22"/>
    </edge>
    <edge id=":1356130749_0" function="internal">
        <lane id=":1356130749_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1003.07,579.41 1002.21,578.25 1001.39,577.89 1000.61,578.33 999.87,579.57"/>
    </edge>
    <edge id=":1356130757_0" function="internal">
        <lane id=":1356130757_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.47" shape="1044.86,562.33 1044.58,571.79"/>
    </edge>
    <edge id=":1356130757_1" function="internal">
        <lane id=":1356130757_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.44" shape="1047.78,571.87 1048.06,562.44"/>
    </edge>
    <edge id=":1356130757_c0" function="crossing" crossingEdges="-25363135#1 25363135#1">
        <lane id=":1356130757_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1049.59,564.49 1043.19,564.27"/>
    </edge>
    <edge id=":1356130757_w0" function="walkingarea">
        <lane id=":1356130757_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.43" width="4.00" shape="1042.98,571.75 1040.99,571.70 1041.26,562.20 1043.26,562.27 1043.12,566.27"/>
    </edge>
    <edge id=":1356130757_w1" function="walkingarea">
        <lane id=":1356130757_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.35" width="4.00" shape="1049.66,562.49 1051.66,562.56 1053.21,564.13 1053.06,567.33 1051.78,567.13 1050.84,566.67 1050.21,565.97 1049.84,565.03 1049.67,563.87"/>
    </edge>
    <edge id=":1356130757_w2" function="walkingarea">
        <lane id=":1356130757_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.98" width="3.20" shape="1053.06,567.33 1052.92,570.52 1051.38,571.96 1049.38,571.91 1049.48,570.54 1049.72,569.39 1050.15,568.47 1050.82,567.80 1051.78,567.42"/>
    </edge>
    <edge id=":1356130762_w0" function="walkingarea">
        <lane id=":1356130762_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1064.19,571.12 1064.38,567.93 1064.57,564.74"/>
    </edge>
    <edge id=":1356130767_0" function="internal">
        <lane id=":1356130767_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="943.03,563.76 943.93,562.63 944.08,561.75 943.46,561.11 942.07,560.70"/>
    </edge>
    <edge id=":1356130769_0" function="internal">
        <lane id=":1356130769_0_0" index="0" allow="delivery" speed="5.83" length="6.85" shape="911.38,570.31 909.10,570.83 907.32,570.81 906.06,570.23 905.31,569.10"/>
    </edge>
    <edge id=":1356130769_1" function="internal">
        <lane id=":1356130769_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="911.38,570.31 910.47,571.44 910.33,572.32 910.95,572.96 912.34,573.37"/>
    </edge>
    <edge id=":1356130769_2" function="internal">
        <lane id=":1356130769_2_0" index="0" allow="delivery" speed="5.65" length="2.60" shape="908.52,577.99 908.33,576.55 908.81,575.51"/>
    </edge>
    <edge id=":1356130769_3" function="internal">
        <lane id=":1356130769_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.47" shape="908.52,577.99 905.31,569.10"/>
        <lane id=":1356130769_3_1" index="1" disallow="pedestrian" speed="13.89" length="9.47" shape="905.52,579.09 902.30,570.17"/>
    </edge>
    <edge id=":1356130769_5" function="internal">
        <lane id=":1356130769_5_0" index="0" allow="delivery" speed="5.65" length="4.20" shape="908.81,575.51 908.91,575.30 910.24,574.24 912.34,573.37"/>
    </edge>
    <edge id=":1356130769_c0" function="crossing" crossingEdges="-121068763 121068763">
        <lane id=":1356130769_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="910.90,575.49 908.99,569.38"/>
    </edge>
    <edge id=":1356130769_w0" function="walkingarea">
        <lane id=":1356130769_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.60" width="4.00" shape="912.81,574.89 911.90,576.75 910.02,577.44 909.95,576.95 910.09,576.49 910.44,576.05 911.02,575.64 911.81,575.26"/>
    </edge>
    <edge id=":1356130769_w1" function="walkingarea">
        <lane id=":1356130769_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.68" width="4.00" shape="906.82,568.57 908.71,567.90 910.90,568.79 909.79,569.09 908.85,569.26 908.08,569.30 907.49,569.19 907.07,568.95"/>
    </edge>
    <edge id=":1356135510_0" function="internal">
        <lane id=":1356135510_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1111.44,787.45 1110.44,786.41 1109.58,786.15 1108.86,786.69 1108.28,788.01"/>
    </edge>
    <edge id=":1356135514_0" function="internal">
        <lane id=":1356135514_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="1107.68,843.57 1098.40,845.07"/>
    </edge>
    <edge id=":1356135514_1" function="internal">
        <lane id=":1356135514_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="1098.91,848.23 1108.19,846.73"/>
    </edge>
    <edge id=":1356135514_c0" function="crossing" crossingEdges="206498911#3 -206498911#3">
        <lane id=":1356135514_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1106.47,848.63 1105.45,842.31"/>
    </edge>
    <edge id=":1356135514_w0" function="walkingarea">
        <lane id=":1356135514_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="1102.18,839.22 1105.33,838.65 1107.11,840.01 1107.42,841.99 1106.06,842.15 1104.88,842.13 1103.91,841.88 1103.13,841.34 1102.55,840.47"/>
    </edge>
    <edge id=":1356135514_w1" function="walkingarea">
        <lane id=":1356135514_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.37" width="4.00" shape="1104.50,848.94 1108.44,848.31 1108.76,850.28 1099.48,851.78 1099.16,849.81"/>
    </edge>
    <edge id=":1356135514_w2" function="walkingarea">
        <lane id=":1356135514_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.98" width="3.20" shape="1098.14,843.49 1097.82,841.51 1099.03,839.80 1102.18,839.22 1102.27,840.51 1102.01,841.51 1101.45,842.26 1100.60,842.82 1099.49,843.21"/>
    </edge>
    <edge id=":1356135515_0" function="internal">
        <lane id=":1356135515_0_0" index="0" allow="delivery" speed="5.05" length="5.02" shape="1080.20,832.09 1078.82,832.09 1077.77,831.65 1077.05,830.77 1076.66,829.46"/>
    </edge>
    <edge id=":1356135515_1" function="internal">
        <lane id=":1356135515_1_0" index="0" allow="delivery" speed="5.56" length="10.18" shape="1080.20,832.09 1077.52,832.86 1075.74,834.31 1074.85,836.43 1074.86,839.22"/>
    </edge>
    <edge id=":1356135515_2" function="internal">
        <lane id=":1356135515_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1080.20,832.09 1079.13,833.05 1078.84,833.89 1079.35,834.63 1080.65,835.25"/>
    </edge>
    <edge id=":1356135515_3" function="internal">
        <lane id=":1356135515_3_0" index="0" allow="delivery" speed="5.04" length="5.00" shape="1078.02,838.76 1078.02,837.39 1078.46,836.35 1079.33,835.64 1080.65,835.25"/>
    </edge>
    <edge id=":1356135515_4" function="internal">
        <lane id=":1356135515_4_0" index="0" allow="delivery" speed="5.56" length="9.40" shape="1078.02,838.76 1076.66,829.46"/>
    </edge>
    <edge id=":1356135515_5" function="internal">
        <lane id=":1356135515_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1078.02,838.76 1077.06,837.69 1076.21,837.41 1075.47,837.92 1074.86,839.22"/>
    </edge>
    <edge id=":1356135515_6" function="internal">
        <lane id=":1356135515_6_0" index="0" allow="delivery" speed="5.56" length="9.40" shape="1073.50,829.93 1074.86,839.22"/>
    </edge>
    <edge id=":1356135515_7" function="internal">
        <lane id=":1356135515_7_0" index="0" allow="delivery" speed="5.56" length="10.16" shape="1073.50,829.93 1074.29,832.59 1075.74,834.36 1077.86,835.25 1080.65,835.25"/>
    </edge>
    <edge id=":1356135515_8" function="internal">
        <lane id=":1356135515_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1073.50,829.93 1074.46,831.00 1075.31,831.28 1076.05,830.77 1076.66,829.46"/>
    </edge>
    <edge id=":1356135516_0" function="internal">
        <lane id=":1356135516_0_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="1105.11,828.56 1095.79,829.88"/>
    </edge>
    <edge id=":1356135516_1" function="internal">
        <lane id=":1356135516_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1105.11,828.56 1104.03,829.52 1103.75,830.37 1104.26,831.10 1105.56,831.73"/>
    </edge>
    <edge id=":1356135516_2" function="internal">
        <lane id=":1356135516_2_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="1096.24,833.05 1105.56,831.73"/>
    </edge>
    <edge id=":1356135516_3" function="internal">
        <lane id=":1356135516_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1096.24,833.05 1097.31,832.09 1097.60,831.24 1097.09,830.50 1095.79,829.88"/>
    </edge>
    <edge id=":1367507446_0" function="internal">
        <lane id=":1367507446_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1005.54,674.17 1004.31,674.92 1003.88,675.71 1004.25,676.52 1005.42,677.37"/>
    </edge>
    <edge id=":1367507447_0" function="internal">
        <lane id=":1367507447_0_0" index="0" allow="delivery" speed="5.71" length="2.51" shape="1041.68,672.45 1041.30,673.79 1040.48,674.56"/>
    </edge>
    <edge id=":1367507447_1" function="internal">
        <lane id=":1367507447_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="1041.68,672.45 1041.31,681.84"/>
    </edge>
    <edge id=":1367507447_7" function="internal">
        <lane id=":1367507447_7_0" index="0" allow="delivery" speed="5.71" length="4.18" shape="1040.48,674.56 1040.31,674.72 1038.69,675.24 1036.45,675.35"/>
    </edge>
    <edge id=":1367507447_2" function="internal">
        <lane id=":1367507447_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="1044.50,681.97 1044.87,672.57"/>
    </edge>
    <edge id=":1367507447_3" function="internal">
        <lane id=":1367507447_3_0" index="0" allow="delivery" speed="6.95" length="2.97" shape="1044.50,681.97 1044.09,679.19 1044.00,679.06"/>
    </edge>
    <edge id=":1367507447_8" function="internal">
        <lane id=":1367507447_8_0" index="0" allow="delivery" speed="6.95" length="8.86" shape="1044.00,679.06 1042.61,677.16 1040.07,675.88 1036.45,675.35"/>
    </edge>
    <edge id=":1367507447_4" function="internal">
        <lane id=":1367507447_4_0" index="0" allow="delivery" speed="5.70" length="6.69" shape="1036.33,678.54 1038.55,678.82 1040.12,679.47 1041.04,680.47 1041.31,681.84"/>
    </edge>
    <edge id=":1367507447_5" function="internal">
        <lane id=":1367507447_5_0" index="0" allow="delivery" speed="6.95" length="11.82" shape="1036.33,678.54 1039.97,678.29 1042.61,677.21 1044.25,675.30 1044.87,672.57"/>
    </edge>
    <edge id=":1367507447_6" function="internal">
        <lane id=":1367507447_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1036.33,678.54 1037.56,677.79 1037.99,677.01 1037.62,676.19 1036.45,675.35"/>
    </edge>
    <edge id=":1367507447_c0" function="crossing" crossingEdges="8034799#5 -8034799#5">
        <lane id=":1367507447_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1046.39,674.64 1040.00,674.38"/>
    </edge>
    <edge id=":1367507447_c1" function="crossing" crossingEdges="-8034799#4 8034799#4">
        <lane id=":1367507447_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1039.79,679.78 1046.18,680.03"/>
    </edge>
    <edge id=":1367507447_c2" function="crossing" crossingEdges="122351619 -122351619">
        <lane id=":1367507447_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1038.51,673.82 1038.27,680.22"/>
    </edge>
    <edge id=":1367507447_w0" function="walkingarea">
        <lane id=":1367507447_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="1036.51,673.75 1038.08,672.31 1040.08,672.39 1039.96,672.84 1039.66,673.20 1039.16,673.47 1038.47,673.66 1037.58,673.75"/>
    </edge>
    <edge id=":1367507447_w1" function="walkingarea">
        <lane id=":1367507447_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.70" width="4.00" shape="1046.31,676.63 1046.47,672.64 1048.47,672.72 1048.10,682.11 1046.10,682.03 1046.26,678.03"/>
    </edge>
    <edge id=":1367507447_w2" function="walkingarea">
        <lane id=":1367507447_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="1039.71,681.78 1037.71,681.70 1036.27,680.14 1037.34,680.23 1038.21,680.38 1038.88,680.62 1039.35,680.93 1039.63,681.32"/>
    </edge>
    <edge id=":1424270250_0" function="internal">
        <lane id=":1424270250_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.48" shape="802.51,936.67 799.43,927.70"/>
    </edge>
    <edge id=":1424270250_1" function="internal">
        <lane id=":1424270250_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.55" shape="796.39,928.70 799.49,937.73"/>
    </edge>
    <edge id=":1424270250_c0" function="crossing" crossingEdges="-38167738#0 38167738#0">
        <lane id=":1424270250_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="797.31,936.38 803.35,934.25"/>
    </edge>
    <edge id=":1424270250_w0" function="walkingarea">
        <lane id=":1424270250_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.35" width="4.00" shape="800.95,927.20 802.85,926.57 804.96,927.49 805.90,930.55 806.83,933.61 805.90,935.46 804.01,936.13 802.68,932.36"/>
    </edge>
    <edge id=":1424270250_w1" function="walkingarea">
        <lane id=":1424270250_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.50" width="4.00" shape="796.65,934.50 797.98,938.27 796.10,938.94 792.98,929.83 794.87,929.20"/>
    </edge>
    <edge id=":1424270251_0" function="internal">
        <lane id=":1424270251_0_0" index="0" allow="delivery" speed="5.56" length="13.23" shape="870.08,907.74 862.83,918.81"/>
    </edge>
    <edge id=":1424270251_1" function="internal">
        <lane id=":1424270251_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="870.08,907.74 870.19,909.18 870.69,909.92 871.58,909.96 872.87,909.31"/>
    </edge>
    <edge id=":1424270251_2" function="internal">
        <lane id=":1424270251_2_0" index="0" allow="delivery" speed="5.56" length="13.50" shape="865.47,920.61 872.87,909.31"/>
    </edge>
    <edge id=":1424270251_3" function="internal">
        <lane id=":1424270251_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="865.47,920.61 865.49,919.16 865.05,918.38 864.16,918.26 862.83,918.81"/>
    </edge>
    <edge id=":1424270251_w0" function="walkingarea">
        <lane id=":1424270251_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="860.91,917.10 859.98,914.04 859.04,910.98"/>
    </edge>
    <edge id=":1424274807_0" function="internal">
        <lane id=":1424274807_0_0" index="0" disallow="pedestrian" speed="13.89" length="7.60" shape="752.29,785.08 749.95,777.85"/>
    </edge>
    <edge id=":1424274807_1" function="internal">
        <lane id=":1424274807_1_0" index="0" allow="delivery" speed="6.96" length="2.09" shape="752.29,785.08 751.17,783.32"/>
    </edge>
    <edge id=":1424274807_7" function="internal">
        <lane id=":1424274807_7_0" index="0" allow="delivery" speed="6.96" length="8.55" shape="751.17,783.32 749.23,782.45 746.49,782.49 742.92,783.41"/>
    </edge>
    <edge id=":1424274807_2" function="internal">
        <lane id=":1424274807_2_0" index="0" allow="delivery" speed="5.25" length="5.59" shape="743.97,786.44 746.12,785.78 747.72,785.50 748.76,785.60 749.25,786.06"/>
    </edge>
    <edge id=":1424274807_3" function="internal">
        <lane id=":1424274807_3_0" index="0" allow="delivery" speed="7.40" length="11.80" shape="743.97,786.44 747.30,784.88 749.40,782.93 750.29,780.58 749.95,777.85"/>
    </edge>
    <edge id=":1424274807_4" function="internal">
        <lane id=":1424274807_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="743.97,786.44 744.84,785.29 744.96,784.40 744.32,783.78 742.92,783.41"/>
    </edge>
    <edge id=":1424274807_5" function="internal">
        <lane id=":1424274807_5_0" index="0" allow="delivery" speed="5.77" length="2.62" shape="746.91,778.83 747.01,780.20 746.43,781.31"/>
    </edge>
    <edge id=":1424274807_6" function="internal">
        <lane id=":1424274807_6_0" index="0" disallow="pedestrian" speed="13.89" length="7.60" shape="746.91,778.83 749.25,786.06"/>
    </edge>
    <edge id=":1424274807_8" function="internal">
        <lane id=":1424274807_8_0" index="0" allow="delivery" speed="5.77" length="4.14" shape="746.43,781.31 746.38,781.42 745.02,782.49 742.92,783.41"/>
    </edge>
    <edge id=":1424274807_c0" function="crossing" crossingEdges="-38167738#6 38167738#6">
        <lane id=":1424274807_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="747.11,784.65 753.19,782.68"/>
    </edge>
    <edge id=":1424274807_c1" function="crossing" crossingEdges="129014453 -129014453">
        <lane id=":1424274807_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="744.29,781.25 746.39,787.29"/>
    </edge>
    <edge id=":1424274807_c2" function="crossing" crossingEdges="38167738#7 -38167738#7">
        <lane id=":1424274807_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="752.09,779.26 746.00,781.23"/>
    </edge>
    <edge id=":1424274807_w0" function="walkingarea">
        <lane id=":1424274807_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.50" width="4.00" shape="752.70,781.16 751.47,777.36 753.38,776.74 755.71,783.96 753.81,784.58 752.58,780.78"/>
    </edge>
    <edge id=":1424274807_w1" function="walkingarea">
        <lane id=":1424274807_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.85" width="4.00" shape="746.49,782.75 747.72,786.56 745.82,787.17 744.50,787.95 748.28,786.64"/>
    </edge>
    <edge id=":1424274807_w2" function="walkingarea">
        <lane id=":1424274807_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.85" width="4.00" shape="742.40,781.90 743.48,779.94 745.38,779.32 745.42,779.78 745.25,780.23 744.86,780.66 744.26,781.09 743.44,781.50"/>
    </edge>
    <edge id=":1424274808_0" function="internal">
        <lane id=":1424274808_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="704.44,768.29 703.31,767.38 702.43,767.24 701.78,767.87 701.38,769.25"/>
    </edge>
    <edge id=":1476473555_0" function="internal">
        <lane id=":1476473555_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="995.47,826.95 994.28,827.78 993.90,828.58 994.32,829.38 995.53,830.15"/>
    </edge>
    <edge id=":1476473559_0" function="internal">
        <lane id=":1476473559_0_0" index="0" allow="delivery" speed="6.95" length="4.03" shape="1025.74,807.59 1025.11,808.18 1023.61,808.64 1022.03,808.85"/>
    </edge>
    <edge id=":1476473559_1" function="internal">
        <lane id=":1476473559_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.52" shape="1025.74,807.59 1022.54,816.55"/>
    </edge>
    <edge id=":1476473559_7" function="internal">
        <lane id=":1476473559_7_0" index="0" allow="delivery" speed="6.95" length="4.01" shape="1022.03,808.85 1021.25,808.96 1018.03,809.15"/>
    </edge>
    <edge id=":1476473559_2" function="internal">
        <lane id=":1476473559_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.67" shape="1025.54,817.67 1028.79,808.56"/>
    </edge>
    <edge id=":1476473559_3" function="internal">
        <lane id=":1476473559_3_0" index="0" allow="delivery" speed="6.95" length="3.94" shape="1025.54,817.67 1026.31,813.81"/>
    </edge>
    <edge id=":1476473559_8" function="internal">
        <lane id=":1476473559_8_0" index="0" allow="delivery" speed="6.95" length="10.59" shape="1026.31,813.81 1025.31,811.10 1022.56,809.55 1018.03,809.15"/>
    </edge>
    <edge id=":1476473559_4" function="internal">
        <lane id=":1476473559_4_0" index="0" allow="delivery" speed="5.43" length="7.73" shape="1018.14,812.34 1020.68,812.53 1022.26,813.30 1022.88,814.64 1022.54,816.55"/>
    </edge>
    <edge id=":1476473559_5" function="internal">
        <lane id=":1476473559_5_0" index="0" allow="delivery" speed="6.95" length="11.84" shape="1018.14,812.34 1022.39,811.99 1025.58,811.24 1027.72,810.10 1028.79,808.56"/>
    </edge>
    <edge id=":1476473559_6" function="internal">
        <lane id=":1476473559_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1018.14,812.34 1019.31,811.51 1019.69,810.69 1019.26,809.91 1018.03,809.15"/>
    </edge>
    <edge id=":1476473559_c0" function="crossing" crossingEdges="8034799#2 -8034799#2">
        <lane id=":1476473559_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1029.71,810.95 1023.61,809.01"/>
    </edge>
    <edge id=":1476473559_c1" function="crossing" crossingEdges="-8034799#1 8034799#1">
        <lane id=":1476473559_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1021.74,814.12 1027.74,816.35"/>
    </edge>
    <edge id=":1476473559_c2" function="crossing" crossingEdges="134220300 -134220300">
        <lane id=":1476473559_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1019.98,807.48 1020.19,813.88"/>
    </edge>
    <edge id=":1476473559_w0" function="walkingarea">
        <lane id=":1476473559_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.18" width="4.00" shape="1017.98,807.55 1022.31,806.50 1024.22,807.11 1023.72,807.47 1022.69,807.64 1021.36,807.67 1019.98,807.63 1018.77,807.57"/>
    </edge>
    <edge id=":1476473559_w1" function="walkingarea">
        <lane id=":1476473559_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.95" width="4.00" shape="1029.11,812.86 1030.32,809.04 1032.23,809.65 1028.92,818.92 1027.04,818.23 1028.44,814.48"/>
    </edge>
    <edge id=":1476473559_w2" function="walkingarea">
        <lane id=":1476473559_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.86" width="4.00" shape="1021.04,816.00 1019.17,815.30 1018.19,813.94 1019.29,813.97 1020.13,814.12 1020.73,814.40 1021.08,814.80 1021.19,815.34"/>
    </edge>
    <edge id=":1476473561_0" function="internal">
        <lane id=":1476473561_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="994.61,809.91 993.43,810.75 993.06,811.56 993.49,812.35 994.71,813.11"/>
    </edge>
    <edge id=":1476473564_0" function="internal">
        <lane id=":1476473564_0_0" index="0" allow="delivery" speed="6.95" length="4.29" shape="1019.49,824.76 1018.77,825.51 1017.22,826.06 1015.64,826.30"/>
    </edge>
    <edge id=":1476473564_1" function="internal">
        <lane id=":1476473564_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.84" shape="1019.49,824.76 1016.12,834.00"/>
    </edge>
    <edge id=":1476473564_7" function="internal">
        <lane id=":1476473564_7_0" index="0" allow="delivery" speed="6.95" length="4.01" shape="1015.64,826.30 1014.84,826.43 1011.64,826.60"/>
    </edge>
    <edge id=":1476473564_2" function="internal">
        <lane id=":1476473564_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.81" shape="1019.13,835.09 1022.49,825.88"/>
    </edge>
    <edge id=":1476473564_3" function="internal">
        <lane id=":1476473564_3_0" index="0" allow="delivery" speed="6.95" length="3.87" shape="1019.13,835.09 1019.85,831.29"/>
    </edge>
    <edge id=":1476473564_8" function="internal">
        <lane id=":1476473564_8_0" index="0" allow="delivery" speed="6.95" length="10.50" shape="1019.85,831.29 1018.84,828.61 1016.10,827.04 1011.64,826.60"/>
    </edge>
    <edge id=":1476473564_4" function="internal">
        <lane id=":1476473564_4_0" index="0" allow="delivery" speed="5.43" length="7.66" shape="1011.71,829.80 1014.23,830.01 1015.80,830.79 1016.43,832.12 1016.12,834.00"/>
    </edge>
    <edge id=":1476473564_5" function="internal">
        <lane id=":1476473564_5_0" index="0" allow="delivery" speed="6.95" length="12.02" shape="1011.71,829.80 1015.91,829.48 1019.11,828.72 1021.30,827.52 1022.49,825.88"/>
    </edge>
    <edge id=":1476473564_6" function="internal">
        <lane id=":1476473564_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1011.71,829.80 1012.89,828.97 1013.28,828.17 1012.86,827.37 1011.64,826.60"/>
    </edge>
    <edge id=":1476473564_c0" function="crossing" crossingEdges="8034799#1 -8034799#1">
        <lane id=":1476473564_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1023.30,828.31 1017.30,826.08"/>
    </edge>
    <edge id=":1476473564_c1" function="crossing" crossingEdges="-8034799#0 8034799#0">
        <lane id=":1476473564_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1015.30,831.58 1021.31,833.76"/>
    </edge>
    <edge id=":1476473564_c2" function="crossing" crossingEdges="134220302 -134220302">
        <lane id=":1476473564_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1013.61,824.96 1013.75,831.36"/>
    </edge>
    <edge id=":1476473564_w0" function="walkingarea">
        <lane id=":1476473564_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.24" width="4.00" shape="1011.61,825.00 1016.12,823.51 1017.99,824.20 1017.47,824.59 1016.41,824.82 1015.05,824.95 1013.63,824.99 1012.40,825.00"/>
    </edge>
    <edge id=":1476473564_w1" function="walkingarea">
        <lane id=":1476473564_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.96" width="4.00" shape="1022.60,830.18 1023.99,826.43 1025.87,827.13 1022.51,836.32 1020.63,835.64 1022.00,831.88"/>
    </edge>
    <edge id=":1476473564_w2" function="walkingarea">
        <lane id=":1476473564_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.86" width="4.00" shape="1014.62,833.46 1012.74,832.78 1011.75,831.40 1012.84,831.43 1013.69,831.59 1014.29,831.87 1014.64,832.28 1014.75,832.81"/>
    </edge>
    <edge id=":1497216949_0" function="internal">
        <lane id=":1497216949_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="575.24,459.75 574.60,461.04 574.65,461.94 575.40,462.43 576.84,462.53"/>
    </edge>
    <edge id=":1497216952_0" function="internal">
        <lane id=":1497216952_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="582.95,483.86 582.34,485.17 582.41,486.06 583.17,486.54 584.61,486.60"/>
    </edge>
    <edge id=":1713349266_0" function="internal">
        <lane id=":1713349266_0_0" index="0" allow="rail_urban" speed="27.78" length="0.10" shape="831.69,329.80 831.69,329.80"/>
        <lane id=":1713349266_0_1" index="1" allow="rail_urban" speed="27.78" length="0.10" shape="833.57,332.40 833.57,332.40"/>
    </edge>
    <edge id=":1757034233_0" function="internal">
        <lane id=":1757034233_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1017.14,1047.42 1017.26,1048.86 1017.77,1049.59 1018.66,1049.63 1019.94,1048.96"/>
    </edge>
    <edge id=":1757034233_w0" function="walkingarea">
        <lane id=":1757034233_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1021.34,1049.73 1023.10,1050.69 1013.98,1045.69 1015.74,1046.65"/>
    </edge>
    <edge id=":1771199559_0" function="internal">
        <lane id=":1771199559_0_0" index="0" disallow="pedestrian" speed="6.37" length="9.51" shape="660.65,464.78 658.36,466.14 656.28,466.37 654.40,465.45 652.71,463.39"/>
    </edge>
    <edge id=":1771199559_1" function="internal">
        <lane id=":1771199559_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.39" shape="660.65,464.78 649.62,474.03"/>
    </edge>
    <edge id=":1771199559_2" function="internal">
        <lane id=":1771199559_2_0" index="0" allow="rail_urban" speed="20.84" length="14.39" shape="660.65,464.78 649.62,474.03"/>
    </edge>
    <edge id=":1771199559_3" function="internal">
        <lane id=":1771199559_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="660.65,464.78 660.22,466.16 660.41,467.03 661.23,467.40 662.66,467.26"/>
    </edge>
    <edge id=":1771199559_4" function="internal">
        <lane id=":1771199559_4_0" index="0" allow="rail_urban" speed="7.21" length="5.22" shape="660.65,464.78 658.36,466.14 656.28,466.37 655.86,466.16"/>
    </edge>
    <edge id=":1771199559_5" function="internal">
        <lane id=":1771199559_5_0" index="0" allow="rail_urban" speed="20.84" length="14.39" shape="660.65,464.78 649.62,474.03"/>
    </edge>
    <edge id=":1771199559_6" function="internal">
        <lane id=":1771199559_6_0" index="0" allow="rail_urban" speed="27.78" length="14.27" shape="662.66,467.26 651.73,476.44"/>
    </edge>
    <edge id=":1771199559_7" function="internal">
        <lane id=":1771199559_7_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="662.66,467.26 662.66,467.26"/>
    </edge>
    <edge id=":1771199559_16" function="internal">
        <lane id=":1771199559_16_0" index="0" allow="rail_urban" speed="7.21" length="4.29" shape="655.86,466.16 654.40,465.45 652.71,463.39"/>
    </edge>
    <edge id=":1771199559_8" function="internal">
        <lane id=":1771199559_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.27" shape="651.73,476.44 662.66,467.26"/>
    </edge>
    <edge id=":1771199559_9" function="internal">
        <lane id=":1771199559_9_0" index="0" disallow="pedestrian" speed="8.62" length="3.52" shape="651.73,476.44 653.96,473.72"/>
    </edge>
    <edge id=":1771199559_10" function="internal">
        <lane id=":1771199559_10_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="651.73,476.44 651.73,476.44"/>
    </edge>
    <edge id=":1771199559_11" function="internal">
        <lane id=":1771199559_11_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="651.73,476.44 652.11,475.05"/>
    </edge>
    <edge id=":1771199559_17" function="internal">
        <lane id=":1771199559_17_0" index="0" disallow="pedestrian" speed="8.62" length="10.87" shape="653.96,473.72 654.87,470.64 654.45,467.20 652.71,463.39"/>
    </edge>
    <edge id=":1771199559_18" function="internal">
        <lane id=":1771199559_18_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="652.11,475.05 651.88,474.18 651.05,473.84 649.62,474.03"/>
    </edge>
    <edge id=":1771199559_12" function="internal">
        <lane id=":1771199559_12_0" index="0" disallow="pedestrian" speed="7.23" length="9.87" shape="649.97,465.04 651.23,467.74 651.60,470.13 651.06,472.23 649.62,474.03"/>
    </edge>
    <edge id=":1771199559_13" function="internal">
        <lane id=":1771199559_13_0" index="0" allow="rail_urban" speed="7.23" length="9.87" shape="649.97,465.04 651.23,467.74 651.60,470.13 651.06,472.23 649.62,474.03"/>
    </edge>
    <edge id=":1771199559_14" function="internal">
        <lane id=":1771199559_14_0" index="0" disallow="pedestrian" speed="7.89" length="15.21" shape="649.97,465.04 652.66,468.33 655.68,469.80 659.01,469.45 662.66,467.26"/>
    </edge>
    <edge id=":1771199559_15" function="internal">
        <lane id=":1771199559_15_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="649.97,465.04 651.27,465.66 652.17,465.59 652.65,464.83 652.71,463.39"/>
    </edge>
    <edge id=":1771199559_c0" function="crossing" crossingEdges="165574143 -165574143">
        <lane id=":1771199559_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="655.11,464.28 649.63,467.58"/>
    </edge>
    <edge id=":1771199559_w0" function="walkingarea">
        <lane id=":1771199559_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.52" width="4.00" shape="654.08,462.56 655.79,461.53 658.38,461.98 659.64,463.54 658.56,464.26 657.54,464.63 656.58,464.65 655.69,464.31 654.85,463.61"/>
    </edge>
    <edge id=":1771199559_w1" function="walkingarea">
        <lane id=":1771199559_w1_0" index="0" allow="pedestrian" speed="1.00" length="14.17" width="2.00" shape="663.67,468.51 664.93,470.06 654.10,479.15 652.79,477.64"/>
    </edge>
    <edge id=":1771199559_w2" function="walkingarea">
        <lane id=":1771199559_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.25" width="4.00" shape="648.57,472.83 647.25,471.32 646.89,466.90 648.60,465.87 649.36,467.32 649.81,468.66 649.96,469.88 649.80,470.98 649.34,471.96"/>
    </edge>
    <edge id=":1778997184_0" function="internal">
        <lane id=":1778997184_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.27" shape="894.82,584.05 894.91,584.34"/>
        <lane id=":1778997184_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.27" shape="897.86,583.07 897.94,583.30"/>
    </edge>
    <edge id=":1778997184_w0" function="walkingarea">
        <lane id=":1778997184_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.34" width="2.00" shape="893.40,584.85 891.50,585.50 891.39,585.16 893.29,584.55"/>
    </edge>
    <edge id=":1778997188_0" function="internal">
        <lane id=":1778997188_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.31" shape="841.27,676.28 841.52,676.19"/>
        <lane id=":1778997188_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.31" shape="840.16,673.28 840.49,673.17"/>
    </edge>
    <edge id=":1778997188_w0" function="walkingarea">
        <lane id=":1778997188_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.20" width="2.00" shape="842.04,677.71 842.69,679.60 842.53,679.66 841.83,677.78"/>
    </edge>
    <edge id=":1835408176_0" function="internal">
        <lane id=":1835408176_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.13" shape="1028.57,798.70 1025.81,807.40"/>
    </edge>
    <edge id=":1835408176_1" function="internal">
        <lane id=":1835408176_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.13" shape="1028.86,808.37 1031.62,799.67"/>
    </edge>
    <edge id=":1835408176_c0" function="crossing" crossingEdges="8034799#3 -8034799#3">
        <lane id=":1835408176_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1032.54,802.06 1026.44,800.12"/>
    </edge>
    <edge id=":1835408176_w0" function="walkingarea">
        <lane id=":1835408176_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.64" width="4.00" shape="1024.28,806.92 1022.37,806.31 1021.16,805.37 1021.23,802.17 1021.30,798.97 1025.13,797.61 1027.04,798.22 1025.83,802.03"/>
    </edge>
    <edge id=":1835408176_w1" function="walkingarea">
        <lane id=":1835408176_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.19" width="4.00" shape="1031.93,803.96 1033.14,800.15 1035.05,800.76 1032.29,809.46 1030.38,808.85"/>
    </edge>
    <edge id=":1881108785_w0" function="walkingarea">
        <lane id=":1881108785_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="921.82,341.67 921.05,344.78 922.59,338.56 921.82,341.67"/>
    </edge>
    <edge id=":1881838954_0" function="internal">
        <lane id=":1881838954_0_0" index="0" allow="rail_electric" speed="83.33" length="0.28" shape="1287.70,936.20 1287.98,936.17"/>
    </edge>
    <edge id=":1894312954_0" function="internal">
        <lane id=":1894312954_0_0" index="0" allow="delivery" speed="5.56" length="5.67" shape="1231.88,509.85 1230.51,515.36"/>
    </edge>
    <edge id=":1894312954_1" function="internal">
        <lane id=":1894312954_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1231.88,509.85 1232.28,511.24 1232.93,511.86 1233.81,511.71 1234.93,510.81"/>
    </edge>
    <edge id=":1894312954_2" function="internal">
        <lane id=":1894312954_2_0" index="0" allow="delivery" speed="5.56" length="5.41" shape="1233.64,516.06 1234.93,510.81"/>
    </edge>
    <edge id=":1894312954_3" function="internal">
        <lane id=":1894312954_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1233.64,516.06 1233.12,514.72 1232.43,514.15 1231.56,514.37 1230.51,515.36"/>
    </edge>
    <edge id=":1894312954_w0" function="walkingarea">
        <lane id=":1894312954_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1238.79,508.67 1238.66,511.87 1238.54,515.07"/>
    </edge>
    <edge id=":21613360_0" function="internal">
        <lane id=":21613360_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.29" shape="1408.12,633.82 1408.42,633.79"/>
        <lane id=":21613360_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.29" shape="1407.85,630.63 1408.13,630.60"/>
    </edge>
    <edge id=":21613360_w0" function="walkingarea">
        <lane id=":21613360_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.31" width="2.00" shape="1408.56,635.38 1408.74,637.38 1408.42,637.40 1408.25,635.41"/>
    </edge>
    <edge id=":247378375_0" function="internal">
        <lane id=":247378375_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1041.89,1085.68 1042.69,1086.88 1043.49,1087.28 1044.29,1086.88 1045.09,1085.68"/>
    </edge>
    <edge id=":247378375_w0" function="walkingarea">
        <lane id=":247378375_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1046.69,1085.68 1048.69,1085.68 1038.29,1085.68 1040.29,1085.68"/>
    </edge>
    <edge id=":247378385_0" function="internal">
        <lane id=":247378385_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.41" shape="1038.36,854.67 1024.09,856.63"/>
    </edge>
    <edge id=":247378385_1" function="internal">
        <lane id=":247378385_1_0" index="0" disallow="pedestrian" speed="8.93" length="14.60" shape="1038.36,854.67 1035.15,855.77 1032.73,857.93 1031.12,861.15 1030.31,865.43"/>
    </edge>
    <edge id=":247378385_2" function="internal">
        <lane id=":247378385_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1038.36,854.67 1037.30,855.65 1037.03,856.50 1037.55,857.23 1038.86,857.83"/>
    </edge>
    <edge id=":247378385_3" function="internal">
        <lane id=":247378385_3_0" index="0" disallow="pedestrian" speed="7.59" length="5.82" shape="1033.50,865.71 1034.06,862.54 1035.14,860.18"/>
    </edge>
    <edge id=":247378385_4" function="internal">
        <lane id=":247378385_4_0" index="0" disallow="pedestrian" speed="7.84" length="15.74" shape="1033.50,865.71 1033.24,861.26 1031.59,858.27 1028.54,856.72 1024.09,856.63"/>
    </edge>
    <edge id=":247378385_5" function="internal">
        <lane id=":247378385_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1033.50,865.71 1032.80,864.44 1032.04,863.98 1031.21,864.31 1030.31,865.43"/>
    </edge>
    <edge id=":247378385_9" function="internal">
        <lane id=":247378385_9_0" index="0" disallow="pedestrian" speed="7.59" length="4.50" shape="1035.14,860.18 1036.74,858.60 1038.86,857.83"/>
    </edge>
    <edge id=":247378385_6" function="internal">
        <lane id=":247378385_6_0" index="0" disallow="pedestrian" speed="6.31" length="9.76" shape="1024.47,859.80 1027.23,859.86 1029.12,860.82 1030.15,862.68 1030.31,865.43"/>
    </edge>
    <edge id=":247378385_7" function="internal">
        <lane id=":247378385_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.53" shape="1024.47,859.80 1038.86,857.83"/>
    </edge>
    <edge id=":247378385_8" function="internal">
        <lane id=":247378385_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1024.47,859.80 1025.57,858.86 1025.87,858.02 1025.37,857.27 1024.09,856.63"/>
    </edge>
    <edge id=":247378385_c0" function="crossing" crossingEdges="206498911#1 -206498911#1">
        <lane id=":247378385_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1037.14,859.72 1036.14,853.40"/>
    </edge>
    <edge id=":247378385_c1" function="crossing" crossingEdges="-206498911#0 206498911#0">
        <lane id=":247378385_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1025.88,854.80 1026.65,861.15"/>
    </edge>
    <edge id=":247378385_w0" function="walkingarea">
        <lane id=":247378385_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.98" width="4.00" shape="1027.86,854.55 1023.89,855.04 1023.65,853.05 1037.80,851.11 1038.11,853.09 1034.16,853.71"/>
    </edge>
    <edge id=":247378385_w1" function="walkingarea">
        <lane id=":247378385_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.97" width="4.00" shape="1039.12,859.41 1039.43,861.38 1037.08,866.01 1035.09,865.84 1035.34,864.03 1035.76,862.52 1036.35,861.30 1037.10,860.37 1038.03,859.74"/>
    </edge>
    <edge id=":247378385_w2" function="walkingarea">
        <lane id=":247378385_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.50" width="4.00" shape="1028.72,865.30 1026.72,865.13 1024.91,863.38 1024.67,861.39 1026.01,861.35 1027.08,861.59 1027.89,862.10 1028.43,862.89 1028.71,863.95"/>
    </edge>
    <edge id=":260700116_w0" function="walkingarea">
        <lane id=":260700116_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.29" width="3.20" shape="957.80,376.20 954.75,377.15 952.52,374.18 953.14,371.04 953.29,371.07 953.92,367.94 956.21,360.75 959.32,360.01 960.33,366.06 959.76,368.11 958.80,369.81 957.88,371.50 957.41,373.52"/>
    </edge>
    <edge id=":260700116_w1" function="walkingarea">
        <lane id=":260700116_w1_0" index="0" allow="pedestrian" speed="1.00" length="8.54" width="3.20" shape="960.11,363.34 963.22,362.60 965.48,365.59 966.41,368.66 967.34,371.72 960.86,375.25 957.80,376.20 957.21,372.85 957.54,370.31 958.36,368.16 959.23,366.00 959.69,363.42"/>
    </edge>
    <edge id=":260700545_0" function="internal">
        <lane id=":260700545_0_0" index="0" allow="delivery" speed="5.56" length="6.64" shape="1070.82,778.09 1068.93,778.65 1067.57,778.99 1066.22,778.93 1064.40,778.33"/>
    </edge>
    <edge id=":260700545_1" function="internal">
        <lane id=":260700545_1_0" index="0" allow="delivery" speed="5.56" length="10.50" shape="1070.82,778.09 1068.16,779.24 1066.57,780.97 1066.05,783.25 1066.61,786.10"/>
    </edge>
    <edge id=":260700545_2" function="internal">
        <lane id=":260700545_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1070.82,778.09 1069.88,779.17 1069.70,780.05 1070.30,780.72 1071.67,781.17"/>
    </edge>
    <edge id=":260700545_3" function="internal">
        <lane id=":260700545_3_0" index="0" allow="delivery" speed="4.97" length="5.08" shape="1069.63,785.05 1069.36,783.67 1069.61,782.57 1070.38,781.73 1071.67,781.17"/>
    </edge>
    <edge id=":260700545_4" function="internal">
        <lane id=":260700545_4_0" index="0" allow="delivery" speed="5.56" length="8.76" shape="1069.63,785.05 1068.61,782.64 1067.40,780.71 1066.00,779.27 1064.40,778.33"/>
    </edge>
    <edge id=":260700545_5" function="internal">
        <lane id=":260700545_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1069.63,785.05 1068.48,784.18 1067.59,784.07 1066.97,784.71 1066.61,786.10"/>
    </edge>
    <edge id=":260700545_6" function="internal">
        <lane id=":260700545_6_0" index="0" allow="delivery" speed="5.56" length="6.07" shape="1063.18,781.28 1064.16,781.90 1065.06,782.91 1065.87,784.31 1066.61,786.10"/>
    </edge>
    <edge id=":260700545_7" function="internal">
        <lane id=":260700545_7_0" index="0" allow="delivery" speed="5.56" length="8.78" shape="1063.18,781.28 1065.58,782.11 1067.36,782.26 1069.17,781.89 1071.67,781.17"/>
    </edge>
    <edge id=":260700545_8" function="internal">
        <lane id=":260700545_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1063.18,781.28 1064.59,781.00 1065.27,780.42 1065.21,779.53 1064.40,778.33"/>
    </edge>
    <edge id=":260700546_0" function="internal">
        <lane id=":260700546_0_0" index="0" allow="delivery" speed="5.69" length="2.54" shape="1082.50,847.64 1081.10,847.54 1080.18,846.89"/>
    </edge>
    <edge id=":260700546_1" function="internal">
        <lane id=":260700546_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.41" shape="1082.50,847.64 1073.21,849.13"/>
    </edge>
    <edge id=":260700546_7" function="internal">
        <lane id=":260700546_7_0" index="0" allow="delivery" speed="5.69" length="4.19" shape="1080.18,846.89 1079.98,846.75 1079.17,845.26 1078.65,843.07"/>
    </edge>
    <edge id=":260700546_2" function="internal">
        <lane id=":260700546_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.42" shape="1073.72,852.29 1083.02,850.80"/>
    </edge>
    <edge id=":260700546_3" function="internal">
        <lane id=":260700546_3_0" index="0" allow="delivery" speed="6.95" length="2.94" shape="1073.72,852.29 1076.32,851.35 1076.44,851.22"/>
    </edge>
    <edge id=":260700546_8" function="internal">
        <lane id=":260700546_8_0" index="0" allow="delivery" speed="6.95" length="8.88" shape="1076.44,851.22 1078.02,849.50 1078.79,846.74 1078.65,843.07"/>
    </edge>
    <edge id=":260700546_4" function="internal">
        <lane id=":260700546_4_0" index="0" allow="delivery" speed="5.75" length="6.74" shape="1075.48,843.53 1075.62,845.80 1075.29,847.49 1074.49,848.60 1073.21,849.13"/>
    </edge>
    <edge id=":260700546_5" function="internal">
        <lane id=":260700546_5_0" index="0" allow="delivery" speed="6.95" length="11.91" shape="1075.48,843.53 1076.41,847.09 1077.97,849.49 1080.17,850.73 1083.02,850.80"/>
    </edge>
    <edge id=":260700546_6" function="internal">
        <lane id=":260700546_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1075.48,843.53 1076.45,844.60 1077.30,844.88 1078.03,844.37 1078.65,843.07"/>
    </edge>
    <edge id=":260700546_c0" function="crossing" crossingEdges="206498911#2 -206498911#2">
        <lane id=":260700546_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1081.30,852.70 1080.28,846.38"/>
    </edge>
    <edge id=":260700546_c1" function="crossing" crossingEdges="-206498911#1 206498911#1">
        <lane id=":260700546_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1074.94,847.23 1075.94,853.55"/>
    </edge>
    <edge id=":260700546_c2" function="crossing" crossingEdges="-103268088#1 103268088#1">
        <lane id=":260700546_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1080.52,844.82 1074.19,845.74"/>
    </edge>
    <edge id=":260700546_w0" function="walkingarea">
        <lane id=":260700546_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="1080.23,842.84 1081.93,844.08 1082.25,846.06 1081.77,846.04 1081.35,845.81 1080.99,845.38 1080.68,844.74 1080.43,843.89"/>
    </edge>
    <edge id=":260700546_w1" function="walkingarea">
        <lane id=":260700546_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.72" width="4.00" shape="1079.32,853.01 1083.27,852.38 1083.59,854.35 1074.28,855.84 1073.97,853.87 1077.92,853.24"/>
    </edge>
    <edge id=":260700546_w2" function="walkingarea">
        <lane id=":260700546_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.84" width="4.00" shape="1072.96,847.55 1072.65,845.57 1073.90,843.76 1074.02,844.85 1074.03,845.76 1073.92,846.48 1073.71,847.02 1073.39,847.38"/>
    </edge>
    <edge id=":26153672_0" function="internal">
        <lane id=":26153672_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" shape="259.12,890.04 259.21,890.03"/>
        <lane id=":26153672_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.10" shape="258.64,886.88 258.55,886.89"/>
    </edge>
    <edge id=":26153672_w0" function="walkingarea">
        <lane id=":26153672_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.24" width="2.00" shape="259.54,891.59 259.95,893.55 259.66,893.60 259.36,891.62"/>
    </edge>
    <edge id=":26153898_0" function="internal">
        <lane id=":26153898_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1423.70,795.77 1424.75,794.79 1425.02,793.93 1424.50,793.21 1423.18,792.61"/>
    </edge>
    <edge id=":26153898_w0" function="walkingarea">
        <lane id=":26153898_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1422.93,791.03 1422.61,789.06 1424.27,799.32 1423.95,797.35"/>
    </edge>
    <edge id=":26154191_0" function="internal">
        <lane id=":26154191_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1053.60,186.76 1052.23,186.31 1051.35,186.49 1050.97,187.30 1051.08,188.74"/>
    </edge>
    <edge id=":26154191_w0" function="walkingarea">
        <lane id=":26154191_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1049.82,189.72 1048.25,190.96 1056.43,184.54 1054.86,185.78"/>
    </edge>
    <edge id=":26154200_0" function="internal">
        <lane id=":26154200_0_0" index="0" disallow="pedestrian" speed="6.40" length="5.08" shape="893.72,536.75 893.19,534.20 893.63,532.17 893.91,531.88"/>
    </edge>
    <edge id=":26154200_1" function="internal">
        <lane id=":26154200_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.26" shape="893.72,536.75 890.58,528.04"/>
        <lane id=":26154200_1_1" index="1" disallow="pedestrian" speed="13.89" length="9.26" shape="890.71,537.84 887.57,529.11"/>
    </edge>
    <edge id=":26154200_3" function="internal">
        <lane id=":26154200_3_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="893.91,531.88 895.06,530.65 897.47,529.66"/>
    </edge>
    <edge id=":26154200_c0" function="crossing" crossingEdges="7745711#0">
        <lane id=":26154200_c0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="895.92,531.70 895.13,528.60"/>
    </edge>
    <edge id=":26154200_w0" function="walkingarea">
        <lane id=":26154200_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.52" width="4.00" shape="897.86,531.21 898.36,533.15 897.10,535.52 895.22,536.20 894.89,534.96 894.88,533.89 895.16,532.98 895.76,532.22 896.66,531.63"/>
    </edge>
    <edge id=":26154200_w1" function="walkingarea">
        <lane id=":26154200_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.54" width="4.00" shape="892.09,527.51 893.97,526.84 897.07,528.11 895.72,528.40 894.57,528.54 893.64,528.51 892.91,528.34 892.40,528.00"/>
    </edge>
    <edge id=":26155586_0" function="internal">
        <lane id=":26155586_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.08" shape="975.27,921.58 976.24,919.33 977.59,918.05 978.89,916.77 979.71,914.50"/>
        <lane id=":26155586_0_1" index="1" disallow="pedestrian" speed="13.89" length="8.08" shape="975.27,921.58 976.54,914.06"/>
    </edge>
    <edge id=":26155586_2" function="internal">
        <lane id=":26155586_2_0" index="0" disallow="pedestrian" speed="13.89" length="8.46" shape="969.58,913.11 970.12,915.50 971.19,917.05 972.10,918.58 972.14,920.93"/>
    </edge>
    <edge id=":26155586_c0" function="crossing" crossingEdges="4314834#0">
        <lane id=":26155586_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="981.01,916.70 974.67,915.82"/>
    </edge>
    <edge id=":26155586_c1" function="crossing" crossingEdges="206498903">
        <lane id=":26155586_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.42" width="4.00" shape="974.41,915.52 968.01,915.13"/>
    </edge>
    <edge id=":26155586_w0" function="walkingarea">
        <lane id=":26155586_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.68" width="4.00" shape="981.29,914.71 983.27,914.99 982.79,916.72 982.04,917.84 981.14,918.67 980.21,919.49 979.39,920.60 978.79,922.31 976.84,921.90 977.42,920.22 978.24,919.13 979.17,918.33 980.07,917.52 980.82,916.42"/>
    </edge>
    <edge id=":26155586_w1" function="walkingarea">
        <lane id=":26155586_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.39" width="4.00" shape="970.57,920.60 968.61,920.19 965.97,912.76 967.97,912.73 968.13,913.13 968.24,914.78 968.85,915.96 969.60,916.89 970.27,917.82 970.66,918.98"/>
    </edge>
    <edge id=":26155586_w2" function="walkingarea">
        <lane id=":26155586_w2_0" index="0" allow="pedestrian" speed="1.00" length="0.40" width="4.00" shape="974.40,917.80 974.95,913.84 974.54,913.53 974.29,917.52"/>
    </edge>
    <edge id=":26189946_0" function="internal">
        <lane id=":26189946_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="437.23,1077.77 436.34,1078.91 436.21,1079.79 436.84,1080.43 438.23,1080.81"/>
    </edge>
    <edge id=":26189946_w0" function="walkingarea">
        <lane id=":26189946_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="438.74,1082.33 439.36,1084.23 436.10,1074.35 436.72,1076.25"/>
    </edge>
    <edge id=":26189950_0" function="internal">
        <lane id=":26189950_0_0" index="0" allow="delivery" speed="6.95" length="8.42" shape="843.36,945.99 841.30,948.59 839.62,950.42 838.32,951.47 837.41,951.73"/>
    </edge>
    <edge id=":26189950_1" function="internal">
        <lane id=":26189950_1_0" index="0" allow="delivery" speed="6.95" length="14.61" shape="843.36,945.99 841.08,949.94 840.77,953.10 842.44,955.46 846.09,957.03"/>
    </edge>
    <edge id=":26189950_2" function="internal">
        <lane id=":26189950_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="843.36,945.99 843.28,947.43 843.68,948.23 844.56,948.39 845.92,947.91"/>
    </edge>
    <edge id=":26189950_3" function="internal">
        <lane id=":26189950_3_0" index="0" allow="delivery" speed="5.42" length="3.55" shape="846.87,953.93 845.09,953.12 844.33,951.84 844.35,951.73"/>
    </edge>
    <edge id=":26189950_4" function="internal">
        <lane id=":26189950_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.72" shape="846.87,953.93 837.41,951.73"/>
    </edge>
    <edge id=":26189950_7" function="internal">
        <lane id=":26189950_7_0" index="0" allow="delivery" speed="5.42" length="4.21" shape="844.35,951.73 844.61,950.11 845.92,947.91"/>
    </edge>
    <edge id=":26189950_5" function="internal">
        <lane id=":26189950_5_0" index="0" disallow="pedestrian" speed="8.33" length="9.48" shape="836.85,954.88 846.09,957.03"/>
    </edge>
    <edge id=":26189950_6" function="internal">
        <lane id=":26189950_6_0" index="0" allow="delivery" speed="6.95" length="1.84" shape="836.85,954.88 838.69,954.67"/>
    </edge>
    <edge id=":26189950_8" function="internal">
        <lane id=":26189950_8_0" index="0" allow="delivery" speed="6.95" length="10.00" shape="838.69,954.67 840.81,953.44 843.22,951.18 845.92,947.91"/>
    </edge>
    <edge id=":26189950_c0" function="crossing" crossingEdges="26562389#0 -26562389#0">
        <lane id=":26189950_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="846.00,950.47 840.88,946.62"/>
    </edge>
    <edge id=":26189950_c1" function="crossing" crossingEdges="7782975#4 -7782975#4">
        <lane id=":26189950_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.44" width="4.00" shape="843.76,958.09 845.33,951.85"/>
    </edge>
    <edge id=":26189950_c2" function="crossing" crossingEdges="-7782975#3 7782975#3">
        <lane id=":26189950_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="839.66,950.50 838.54,956.80"/>
    </edge>
    <edge id=":26189950_w0" function="walkingarea">
        <lane id=":26189950_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.84" width="4.00" shape="847.20,948.87 847.75,950.44 847.26,952.38 846.63,952.12 846.25,951.73 846.11,951.21 846.23,950.57 846.59,949.78"/>
    </edge>
    <edge id=":26189950_w1" function="walkingarea">
        <lane id=":26189950_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.66" width="4.00" shape="841.82,957.60 845.70,958.58 845.81,958.62 845.09,960.49 836.23,958.43 836.58,956.46 840.51,957.15"/>
    </edge>
    <edge id=":26189950_w2" function="walkingarea">
        <lane id=":26189950_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.42" width="4.00" shape="837.69,950.15 838.04,948.18 842.09,945.02 841.62,945.69 840.90,946.75 840.03,947.95 839.13,949.08 838.31,949.89"/>
    </edge>
    <edge id=":26193288_0" function="internal">
        <lane id=":26193288_0_0" index="0" allow="rail_urban" speed="27.78" length="11.74" shape="826.78,333.36 817.25,340.19"/>
        <lane id=":26193288_0_1" index="1" allow="rail_urban" speed="27.78" length="11.74" shape="828.65,335.95 819.11,342.80"/>
    </edge>
    <edge id=":26193288_2" function="internal">
        <lane id=":26193288_2_0" index="0" allow="rail_urban" speed="6.69" length="11.71" shape="826.28,343.08 824.75,340.09 822.74,338.62 820.24,338.65 817.25,340.19"/>
        <lane id=":26193288_2_1" index="1" allow="rail_urban" speed="4.79" length="5.38" shape="823.25,344.13 822.55,342.76 821.63,342.08 820.48,342.09 819.11,342.80"/>
    </edge>
    <edge id=":264778809_0" function="internal">
        <lane id=":264778809_0_0" index="0" allow="delivery" speed="6.03" length="2.98" shape="1049.84,467.15 1049.41,468.36 1048.30,469.25 1048.04,469.33"/>
    </edge>
    <edge id=":264778809_1" function="internal">
        <lane id=":264778809_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.43" shape="1049.84,467.15 1049.20,476.56"/>
    </edge>
    <edge id=":264778809_7" function="internal">
        <lane id=":264778809_7_0" index="0" allow="delivery" speed="6.03" length="4.07" shape="1048.04,469.33 1046.52,469.82 1044.06,470.07"/>
    </edge>
    <edge id=":264778809_2" function="internal">
        <lane id=":264778809_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.43" shape="1052.39,476.77 1053.03,467.36"/>
    </edge>
    <edge id=":264778809_3" function="internal">
        <lane id=":264778809_3_0" index="0" allow="delivery" speed="6.95" length="3.16" shape="1052.39,476.77 1052.05,473.74 1051.99,473.66"/>
    </edge>
    <edge id=":264778809_8" function="internal">
        <lane id=":264778809_8_0" index="0" allow="delivery" speed="6.95" length="9.27" shape="1051.99,473.66 1050.55,471.61 1047.89,470.38 1044.06,470.07"/>
    </edge>
    <edge id=":264778809_4" function="internal">
        <lane id=":264778809_4_0" index="0" allow="delivery" speed="5.61" length="6.92" shape="1044.16,473.26 1046.45,473.41 1048.06,474.01 1048.97,475.06 1049.20,476.56"/>
    </edge>
    <edge id=":264778809_5" function="internal">
        <lane id=":264778809_5_0" index="0" allow="delivery" speed="6.95" length="11.79" shape="1044.16,473.26 1047.90,472.80 1050.62,471.66 1052.33,469.85 1053.03,467.36"/>
    </edge>
    <edge id=":264778809_6" function="internal">
        <lane id=":264778809_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1044.16,473.26 1045.34,472.43 1045.71,471.62 1045.29,470.83 1044.06,470.07"/>
    </edge>
    <edge id=":264778809_c0" function="crossing" crossingEdges="-33070760#2 33070760#2">
        <lane id=":264778809_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1054.49,469.47 1048.11,469.03"/>
    </edge>
    <edge id=":264778809_c1" function="crossing" crossingEdges="33070760#3 -33070760#3">
        <lane id=":264778809_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1047.74,474.45 1054.12,474.89"/>
    </edge>
    <edge id=":264778809_c2" function="crossing" crossingEdges="24396404 -24396404">
        <lane id=":264778809_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1046.01,468.40 1046.21,474.80"/>
    </edge>
    <edge id=":264778809_w0" function="walkingarea">
        <lane id=":264778809_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.10" width="4.00" shape="1044.02,468.47 1046.24,466.90 1048.24,467.04 1048.10,467.44 1047.73,467.78 1047.14,468.05 1046.32,468.25 1045.28,468.39"/>
    </edge>
    <edge id=":264778809_w1" function="walkingarea">
        <lane id=":264778809_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.72" width="4.00" shape="1054.36,471.46 1054.63,467.47 1056.62,467.60 1055.98,477.02 1053.99,476.88 1054.26,472.89"/>
    </edge>
    <edge id=":264778809_w2" function="walkingarea">
        <lane id=":264778809_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.81" width="4.00" shape="1047.60,476.45 1045.61,476.31 1044.21,474.86 1045.28,474.88 1046.15,474.99 1046.81,475.21 1047.28,475.52 1047.54,475.93"/>
    </edge>
    <edge id=":264778811_0" function="internal">
        <lane id=":264778811_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.34" shape="1003.30,520.14 1012.63,519.76"/>
    </edge>
    <edge id=":264778811_1" function="internal">
        <lane id=":264778811_1_0" index="0" allow="delivery" speed="6.08" length="7.75" shape="1003.30,520.14 1006.04,519.78 1007.97,519.09 1009.09,518.05 1009.40,516.67"/>
    </edge>
    <edge id=":264778811_2" function="internal">
        <lane id=":264778811_2_0" index="0" allow="delivery" speed="6.15" length="7.73" shape="1006.21,516.86 1006.68,518.18 1007.90,519.10 1009.89,519.63 1012.63,519.76"/>
    </edge>
    <edge id=":264778811_3" function="internal">
        <lane id=":264778811_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1006.21,516.86 1007.08,518.01 1007.90,518.36 1008.67,517.92 1009.40,516.67"/>
    </edge>
    <edge id=":264778811_w0" function="walkingarea">
        <lane id=":264778811_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.23" width="2.00" shape="1012.66,521.36 1012.70,523.36 1003.52,523.74 1003.40,521.74"/>
    </edge>
    <edge id=":266777507_0" function="internal">
        <lane id=":266777507_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="459.17,606.63 456.65,608.26"/>
    </edge>
    <edge id=":266777507_1" function="internal">
        <lane id=":266777507_1_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="459.17,606.63 456.65,608.26"/>
    </edge>
    <edge id=":266777507_2" function="internal">
        <lane id=":266777507_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="459.17,606.63 458.60,607.96 458.70,608.84 459.47,609.30 460.91,609.32"/>
    </edge>
    <edge id=":266777507_3" function="internal">
        <lane id=":266777507_3_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="459.17,606.63 456.65,608.26"/>
    </edge>
    <edge id=":266777507_4" function="internal">
        <lane id=":266777507_4_0" index="0" allow="rail_urban" speed="27.78" length="3.00" shape="460.91,609.32 458.39,610.95"/>
    </edge>
    <edge id=":266777507_5" function="internal">
        <lane id=":266777507_5_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="460.91,609.32 460.91,609.32"/>
    </edge>
    <edge id=":266777507_6" function="internal">
        <lane id=":266777507_6_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="458.39,610.95 460.91,609.32"/>
    </edge>
    <edge id=":266777507_7" function="internal">
        <lane id=":266777507_7_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="458.39,610.95 458.39,610.95"/>
    </edge>
    <edge id=":266777507_8" function="internal">
        <lane id=":266777507_8_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="458.39,610.95 458.96,609.62"/>
    </edge>
    <edge id=":266777507_9" function="internal">
        <lane id=":266777507_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="458.96,609.62 458.86,608.74 458.09,608.28 456.65,608.26"/>
    </edge>
    <edge id=":266777507_w0" function="walkingarea">
        <lane id=":266777507_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.01" width="2.00" shape="455.78,606.92 454.69,605.24 457.22,603.61 458.31,605.29"/>
    </edge>
    <edge id=":266777507_w1" function="walkingarea">
        <lane id=":266777507_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.99" width="2.00" shape="461.77,610.67 462.86,612.35 460.35,613.97 459.26,612.29"/>
    </edge>
    <edge id=":269964106_0" function="internal">
        <lane id=":269964106_0_0" index="0" disallow="pedestrian" speed="8.39" length="12.70" shape="814.65,950.24 811.38,950.07 808.68,948.92 806.55,946.80 804.99,943.69"/>
    </edge>
    <edge id=":269964106_1" function="internal">
        <lane id=":269964106_1_0" index="0" disallow="pedestrian" speed="8.33" length="17.21" shape="814.65,950.24 797.50,951.56"/>
    </edge>
    <edge id=":269964106_2" function="internal">
        <lane id=":269964106_2_0" index="0" disallow="pedestrian" speed="7.85" length="15.72" shape="814.65,950.24 810.33,951.27 807.67,953.42 806.68,956.68 807.34,961.08"/>
    </edge>
    <edge id=":269964106_3" function="internal">
        <lane id=":269964106_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="814.65,950.24 813.53,951.15 813.20,951.98 813.67,952.74 814.94,953.43"/>
    </edge>
    <edge id=":269964106_4" function="internal">
        <lane id=":269964106_4_0" index="0" disallow="pedestrian" speed="6.31" length="5.46" shape="810.41,960.15 809.99,957.43 810.61,955.40 811.07,955.03"/>
    </edge>
    <edge id=":269964106_5" function="internal">
        <lane id=":269964106_5_0" index="0" disallow="pedestrian" speed="11.11" length="17.33" shape="810.41,960.15 804.99,943.69"/>
    </edge>
    <edge id=":269964106_6" function="internal">
        <lane id=":269964106_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.72" shape="810.41,960.15 808.55,956.15 808.33,955.93"/>
    </edge>
    <edge id=":269964106_7" function="internal">
        <lane id=":269964106_7_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="810.41,960.15 809.29,959.23"/>
    </edge>
    <edge id=":269964106_16" function="internal">
        <lane id=":269964106_16_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="811.07,955.03 812.26,954.06 814.94,953.43"/>
    </edge>
    <edge id=":269964106_17" function="internal">
        <lane id=":269964106_17_0" index="0" disallow="pedestrian" speed="8.33" length="12.20" shape="808.33,955.93 805.78,953.38 802.10,951.86 797.50,951.56"/>
    </edge>
    <edge id=":269964106_18" function="internal">
        <lane id=":269964106_18_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="809.29,959.23 808.41,959.08 807.76,959.70 807.34,961.08"/>
    </edge>
    <edge id=":269964106_8" function="internal">
        <lane id=":269964106_8_0" index="0" disallow="pedestrian" speed="7.65" length="13.15" shape="797.71,954.81 800.95,954.33 803.63,955.21 805.77,957.46 807.34,961.08"/>
    </edge>
    <edge id=":269964106_9" function="internal">
        <lane id=":269964106_9_0" index="0" disallow="pedestrian" speed="8.33" length="17.40" shape="797.71,954.81 802.65,953.55 806.17,953.39 809.77,953.59 814.94,953.43"/>
    </edge>
    <edge id=":269964106_10" function="internal">
        <lane id=":269964106_10_0" index="0" disallow="pedestrian" speed="8.20" length="15.16" shape="797.71,954.81 801.93,952.86 804.55,950.36 805.57,947.30 804.99,943.69"/>
    </edge>
    <edge id=":269964106_11" function="internal">
        <lane id=":269964106_11_0" index="0" disallow="pedestrian" speed="3.79" length="4.75" shape="797.71,954.81 798.88,953.92 799.23,953.08 798.77,952.30 797.50,951.56"/>
    </edge>
    <edge id=":269964106_12" function="internal">
        <lane id=":269964106_12_0" index="0" disallow="pedestrian" speed="6.26" length="5.72" shape="801.98,944.76 802.54,947.57 801.99,949.64 801.43,950.08"/>
    </edge>
    <edge id=":269964106_13" function="internal">
        <lane id=":269964106_13_0" index="0" disallow="pedestrian" speed="11.11" length="17.18" shape="801.98,944.76 807.34,961.08"/>
    </edge>
    <edge id=":269964106_14" function="internal">
        <lane id=":269964106_14_0" index="0" disallow="pedestrian" speed="9.62" length="4.61" shape="801.98,944.76 804.05,948.88"/>
    </edge>
    <edge id=":269964106_15" function="internal">
        <lane id=":269964106_15_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="801.98,944.76 803.13,945.62"/>
    </edge>
    <edge id=":269964106_19" function="internal">
        <lane id=":269964106_19_0" index="0" disallow="pedestrian" speed="6.26" length="4.31" shape="801.43,950.08 800.30,950.98 797.50,951.56"/>
    </edge>
    <edge id=":269964106_20" function="internal">
        <lane id=":269964106_20_0" index="0" disallow="pedestrian" speed="9.62" length="12.35" shape="804.05,948.88 806.91,951.69 810.54,953.21 814.94,953.43"/>
    </edge>
    <edge id=":269964106_21" function="internal">
        <lane id=":269964106_21_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="803.13,945.62 804.02,945.73 804.64,945.09 804.99,943.69"/>
    </edge>
    <edge id=":269964106_c0" function="crossing" crossingEdges="7782975#3 -7782975#3">
        <lane id=":269964106_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="813.09,955.20 812.52,948.83"/>
    </edge>
    <edge id=":269964106_c1" function="crossing" crossingEdges="-25068137 25068137">
        <lane id=":269964106_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="805.23,959.62 811.36,957.77"/>
    </edge>
    <edge id=":269964106_c2" function="crossing" crossingEdges="-7782975#2 7782975#2">
        <lane id=":269964106_c2_0" index="0" allow="pedestrian" speed="1.00" length="5.90" width="4.00" shape="799.39,949.84 800.12,955.70"/>
    </edge>
    <edge id=":269964106_c3" function="crossing" crossingEdges="38167738#0 -38167738#0">
        <lane id=":269964106_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="807.17,945.04 801.14,947.18"/>
    </edge>
    <edge id=":269964106_w0" function="walkingarea">
        <lane id=":269964106_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.85" width="4.00" shape="806.50,943.15 808.39,942.49 814.33,946.66 814.51,948.65 812.65,948.64 811.01,948.27 809.57,947.54 808.34,946.44 807.32,944.98"/>
    </edge>
    <edge id=":269964106_w1" function="walkingarea">
        <lane id=":269964106_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.34" width="4.00" shape="815.09,955.02 815.27,957.01 813.85,959.11 811.94,959.69 811.67,958.37 811.71,957.27 812.08,956.39 812.76,955.72 813.77,955.26"/>
    </edge>
    <edge id=":269964106_w2" function="walkingarea">
        <lane id=":269964106_w2_0" index="0" allow="pedestrian" speed="1.00" length="5.86" width="4.00" shape="805.81,961.54 803.90,962.12 798.21,958.44 797.57,956.55 798.13,955.94 799.95,955.97 801.49,956.10 802.85,956.72 804.02,957.83 805.01,959.44"/>
    </edge>
    <edge id=":269964106_w3" function="walkingarea">
        <lane id=":269964106_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.35" width="4.00" shape="797.40,950.08 797.39,949.97 797.26,947.97 798.58,945.96 800.47,945.29 800.81,946.64 800.82,947.76 800.48,948.65 799.79,949.32 798.76,949.75"/>
    </edge>
    <edge id=":269964108_0" function="internal">
        <lane id=":269964108_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="850.34,1087.42 851.52,1088.26 852.41,1088.35 853.01,1087.69 853.34,1086.28"/>
    </edge>
    <edge id=":269964108_w0" function="walkingarea">
        <lane id=":269964108_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="854.83,1085.72 856.70,1085.01 846.98,1088.69 848.85,1087.98"/>
    </edge>
    <edge id=":269964113_0" function="internal">
        <lane id=":269964113_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.31" shape="647.24,476.12 636.11,485.11"/>
    </edge>
    <edge id=":269964113_1" function="internal">
        <lane id=":269964113_1_0" index="0" allow="rail_urban" speed="20.84" length="14.31" shape="647.24,476.12 636.11,485.11"/>
    </edge>
    <edge id=":269964113_2" function="internal">
        <lane id=":269964113_2_0" index="0" disallow="pedestrian" speed="9.18" length="14.63" shape="647.24,476.12 645.18,478.69 644.28,481.81 644.53,485.47 645.94,489.66"/>
    </edge>
    <edge id=":269964113_3" function="internal">
        <lane id=":269964113_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="647.24,476.12 646.87,477.51 647.09,478.37 647.92,478.71 649.35,478.52"/>
    </edge>
    <edge id=":269964113_4" function="internal">
        <lane id=":269964113_4_0" index="0" allow="rail_urban" speed="20.84" length="14.31" shape="647.24,476.12 636.11,485.11"/>
    </edge>
    <edge id=":269964113_5" function="internal">
        <lane id=":269964113_5_0" index="0" allow="rail_urban" speed="27.78" length="14.42" shape="647.24,476.12 636.11,485.11"/>
        <lane id=":269964113_5_1" index="1" allow="rail_urban" speed="27.78" length="14.42" shape="649.35,478.52 638.06,487.65"/>
    </edge>
    <edge id=":269964113_7" function="internal">
        <lane id=":269964113_7_0" index="0" allow="rail_urban" speed="10.45" length="12.56" shape="649.35,478.52 646.88,481.20 645.49,483.94 645.17,486.77 645.94,489.66"/>
    </edge>
    <edge id=":269964113_8" function="internal">
        <lane id=":269964113_8_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="649.35,478.52 649.35,478.52"/>
    </edge>
    <edge id=":269964113_9" function="internal">
        <lane id=":269964113_9_0" index="0" disallow="pedestrian" speed="7.87" length="10.55" shape="648.86,488.36 647.76,485.21 647.48,482.51 648.01,480.29 649.35,478.52"/>
    </edge>
    <edge id=":269964113_10" function="internal">
        <lane id=":269964113_10_0" index="0" disallow="pedestrian" speed="7.83" length="15.98" shape="648.86,488.36 646.45,484.52 643.52,482.70 640.07,482.89 636.11,485.11"/>
    </edge>
    <edge id=":269964113_11" function="internal">
        <lane id=":269964113_11_0" index="0" allow="rail_urban" speed="7.12" length="13.00" shape="648.86,488.36 647.07,485.81 644.67,484.84 641.67,485.45 638.06,487.65"/>
    </edge>
    <edge id=":269964113_12" function="internal">
        <lane id=":269964113_12_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="648.86,488.36 647.64,487.59 646.75,487.55 646.18,488.24 645.94,489.66"/>
    </edge>
    <edge id=":269964113_13" function="internal">
        <lane id=":269964113_13_0" index="0" disallow="pedestrian" speed="6.29" length="5.59" shape="638.06,487.65 640.51,486.28 642.64,486.16 643.19,486.51"/>
    </edge>
    <edge id=":269964113_14" function="internal">
        <lane id=":269964113_14_0" index="0" disallow="pedestrian" speed="13.89" length="14.52" shape="638.06,487.65 649.35,478.52"/>
    </edge>
    <edge id=":269964113_15" function="internal">
        <lane id=":269964113_15_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="638.06,487.65 638.06,487.65"/>
    </edge>
    <edge id=":269964113_16" function="internal">
        <lane id=":269964113_16_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="638.06,487.65 638.53,486.29"/>
    </edge>
    <edge id=":269964113_17" function="internal">
        <lane id=":269964113_17_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="643.19,486.51 644.45,487.29 645.94,489.66"/>
    </edge>
    <edge id=":269964113_18" function="internal">
        <lane id=":269964113_18_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="638.53,486.29 638.36,485.41 637.55,485.02 636.11,485.11"/>
    </edge>
    <edge id=":269964113_c0" function="crossing" crossingEdges="-38167741#5 38167741#5">
        <lane id=":269964113_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="643.66,488.48 649.51,485.88"/>
    </edge>
    <edge id=":269964113_w0" function="walkingarea">
        <lane id=":269964113_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.14" width="2.00" shape="635.14,483.84 633.93,482.25 644.87,473.41 646.19,474.91"/>
    </edge>
    <edge id=":269964113_w1" function="walkingarea">
        <lane id=":269964113_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.90" width="4.00" shape="650.41,479.73 651.72,481.23 652.15,486.90 650.32,487.71 649.62,485.91 649.21,484.29 649.08,482.87 649.23,481.63 649.68,480.58"/>
    </edge>
    <edge id=":269964113_w2" function="walkingarea">
        <lane id=":269964113_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.50" width="4.00" shape="644.48,490.31 642.65,491.12 640.25,490.51 639.03,488.92 640.18,488.20 641.24,487.85 642.19,487.89 643.05,488.32 643.81,489.12"/>
    </edge>
    <edge id=":270703391_0" function="internal">
        <lane id=":270703391_0_0" index="0" allow="delivery" speed="6.04" length="7.87" shape="1159.56,502.60 1159.85,504.05 1160.96,505.12 1162.89,505.82 1165.66,506.13"/>
    </edge>
    <edge id=":270703391_1" function="internal">
        <lane id=":270703391_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1159.56,502.60 1160.26,503.86 1161.03,504.32 1161.86,503.98 1162.75,502.85"/>
    </edge>
    <edge id=":270703391_2" function="internal">
        <lane id=":270703391_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.37" shape="1156.30,505.87 1165.66,506.13"/>
    </edge>
    <edge id=":270703391_3" function="internal">
        <lane id=":270703391_3_0" index="0" allow="delivery" speed="6.24" length="7.81" shape="1156.30,505.87 1159.03,505.72 1161.01,505.16 1162.26,504.21 1162.75,502.85"/>
    </edge>
    <edge id=":270703391_w0" function="walkingarea">
        <lane id=":270703391_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.30" width="2.00" shape="1165.60,507.73 1165.51,509.73 1156.25,509.47 1156.28,507.47"/>
    </edge>
    <edge id=":270703437_0" function="internal">
        <lane id=":270703437_0_0" index="0" allow="delivery" speed="5.99" length="8.03" shape="1146.65,502.18 1146.89,503.74 1147.98,504.86 1149.93,505.56 1152.74,505.82"/>
    </edge>
    <edge id=":270703437_1" function="internal">
        <lane id=":270703437_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1146.65,502.18 1147.32,503.46 1148.07,503.95 1148.91,503.64 1149.83,502.53"/>
    </edge>
    <edge id=":270703437_2" function="internal">
        <lane id=":270703437_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.45" shape="1143.29,505.62 1152.74,505.82"/>
    </edge>
    <edge id=":270703437_3" function="internal">
        <lane id=":270703437_3_0" index="0" allow="delivery" speed="6.32" length="7.93" shape="1143.29,505.62 1146.02,505.49 1148.02,504.94 1149.29,503.95 1149.83,502.53"/>
    </edge>
    <edge id=":270703437_w0" function="walkingarea">
        <lane id=":270703437_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.48" width="2.00" shape="1152.71,507.42 1152.68,509.42 1143.19,509.22 1143.25,507.22"/>
    </edge>
    <edge id=":271359580_0" function="internal">
        <lane id=":271359580_0_0" index="0" allow="delivery" speed="5.78" length="6.79" shape="1174.00,641.35 1174.30,639.07 1174.95,637.45 1175.94,636.50 1177.28,636.21"/>
    </edge>
    <edge id=":271359580_1" function="internal">
        <lane id=":271359580_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1174.00,641.35 1173.26,640.11 1172.48,639.67 1171.66,640.03 1170.80,641.19"/>
    </edge>
    <edge id=":271359580_2" function="internal">
        <lane id=":271359580_2_0" index="0" allow="delivery" speed="5.67" length="2.57" shape="1167.85,635.98 1169.24,636.33 1170.03,637.15"/>
    </edge>
    <edge id=":271359580_3" function="internal">
        <lane id=":271359580_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.45" shape="1167.85,635.98 1177.28,636.21"/>
        <lane id=":271359580_3_1" index="1" disallow="pedestrian" speed="13.89" length="9.45" shape="1167.91,632.78 1177.38,633.02"/>
    </edge>
    <edge id=":271359580_5" function="internal">
        <lane id=":271359580_5_0" index="0" allow="delivery" speed="5.67" length="4.19" shape="1170.03,637.15 1170.19,637.32 1170.71,638.94 1170.80,641.19"/>
    </edge>
    <edge id=":271359580_c0" function="crossing" crossingEdges="-24038534#1 24038534#1">
        <lane id=":271359580_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1169.30,639.11 1175.70,639.43"/>
    </edge>
    <edge id=":271359580_w0" function="walkingarea">
        <lane id=":271359580_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.63" width="4.00" shape="1177.24,637.81 1177.18,639.81 1175.60,641.43 1175.69,640.31 1175.86,639.40 1176.10,638.70 1176.41,638.20 1176.79,637.90"/>
    </edge>
    <edge id=":271359580_w1" function="walkingarea">
        <lane id=":271359580_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.60" width="4.00" shape="1169.20,641.11 1167.78,639.58 1167.82,637.58 1168.29,637.69 1168.67,637.99 1168.95,638.48 1169.13,639.17 1169.21,640.04"/>
    </edge>
    <edge id=":27557122_0" function="internal">
        <lane id=":27557122_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="-0.56,746.75 -1.40,747.92 -1.50,748.81 -0.84,749.42 0.56,749.75"/>
    </edge>
    <edge id=":27557122_w0" function="walkingarea">
        <lane id=":27557122_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1.13,751.25 1.83,753.12 -1.83,743.38 -1.13,745.25"/>
    </edge>
    <edge id=":27557127_0" function="internal">
        <lane id=":27557127_0_0" index="0" allow="rail_urban" speed="20.84" length="12.74" shape="814.30,342.30 803.94,349.72"/>
    </edge>
    <edge id=":27557127_1" function="internal">
        <lane id=":27557127_1_0" index="0" allow="rail_urban" speed="27.78" length="13.25" shape="816.15,344.90 812.74,346.72 810.04,347.30 807.35,347.88 803.94,349.72"/>
    </edge>
    <edge id=":27557127_2" function="internal">
        <lane id=":27557127_2_0" index="0" allow="rail_urban" speed="8.67" length="9.06" shape="816.15,344.90 815.35,346.03 815.15,347.84 815.56,350.33 816.59,353.50"/>
    </edge>
    <edge id=":27557127_3" function="internal">
        <lane id=":27557127_3_0" index="0" disallow="pedestrian" speed="6.27" length="9.96" shape="805.81,352.32 808.33,351.00 810.47,350.95 812.23,352.16 813.60,354.65"/>
    </edge>
    <edge id=":27557127_4" function="internal">
        <lane id=":27557127_4_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="805.81,352.32 805.81,352.32"/>
    </edge>
    <edge id=":27557127_5" function="internal">
        <lane id=":27557127_5_0" index="0" disallow="pedestrian" speed="3.65" length="1.31" shape="805.81,352.32 806.27,351.09"/>
    </edge>
    <edge id=":27557127_6" function="internal">
        <lane id=":27557127_6_0" index="0" disallow="pedestrian" speed="3.65" length="3.36" shape="806.27,351.09 806.32,350.97 806.17,350.08 805.38,349.67 803.94,349.72"/>
    </edge>
    <edge id=":27557127_w0" function="walkingarea">
        <lane id=":27557127_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.02" width="2.00" shape="812.11,355.23 810.24,355.94 807.91,355.24 806.74,353.61 807.93,352.91 809.00,352.60 809.95,352.67 810.79,353.13 811.51,353.98"/>
    </edge>
    <edge id=":276419026_0" function="internal">
        <lane id=":276419026_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.09" shape="1046.55,515.77 1046.14,524.85"/>
    </edge>
    <edge id=":276419026_1" function="internal">
        <lane id=":276419026_1_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1046.55,515.77 1047.27,517.02 1048.04,517.47 1048.87,517.13 1049.75,515.98"/>
    </edge>
    <edge id=":276419026_2" function="internal">
        <lane id=":276419026_2_0" index="0" disallow="pedestrian" speed="8.33" length="8.99" shape="1049.34,524.96 1049.75,515.98"/>
    </edge>
    <edge id=":276419026_3" function="internal">
        <lane id=":276419026_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1049.34,524.96 1048.58,523.74 1047.79,523.31 1046.98,523.68 1046.14,524.85"/>
    </edge>
    <edge id=":276419026_4" function="internal">
        <lane id=":276419026_4_0" index="0" disallow="pedestrian" speed="6.45" length="9.22" shape="1040.53,519.18 1043.06,519.48 1044.84,520.53 1045.86,522.32 1046.14,524.85"/>
    </edge>
    <edge id=":276419026_5" function="internal">
        <lane id=":276419026_5_0" index="0" disallow="pedestrian" speed="7.15" length="10.37" shape="1040.53,519.18 1044.49,518.91 1047.34,518.28 1049.10,517.31 1049.75,515.98"/>
    </edge>
    <edge id=":276419026_c0" function="crossing" crossingEdges="-25363135#0 25363135#0">
        <lane id=":276419026_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1051.21,518.09 1044.82,517.66"/>
    </edge>
    <edge id=":276419026_c1" function="crossing" crossingEdges="25363135#1 -25363135#1">
        <lane id=":276419026_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1044.61,522.80 1051.01,523.02"/>
    </edge>
    <edge id=":276419026_c2" function="crossing" crossingEdges="7745711#2">
        <lane id=":276419026_c2_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="1042.50,517.53 1042.57,520.73"/>
    </edge>
    <edge id=":276419026_w0" function="walkingarea">
        <lane id=":276419026_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.33" width="4.00" shape="1040.50,517.58 1042.96,515.53 1044.96,515.66 1044.80,516.22 1044.41,516.69 1043.78,517.05 1042.92,517.32 1041.83,517.50"/>
    </edge>
    <edge id=":276419026_w1" function="walkingarea">
        <lane id=":276419026_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.38" width="4.00" shape="1051.08,520.08 1051.34,516.09 1053.34,516.22 1052.94,525.09 1050.94,525.02 1051.07,521.02"/>
    </edge>
    <edge id=":276419026_w2" function="walkingarea">
        <lane id=":276419026_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.31" width="4.00" shape="1044.54,524.80 1042.54,524.73 1040.61,522.77 1040.57,520.78 1041.82,520.86 1042.84,521.18 1043.62,521.74 1044.16,522.53 1044.47,523.55"/>
    </edge>
    <edge id=":277310879_w0" function="walkingarea">
        <lane id=":277310879_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.92" width="3.20" shape="959.52,381.72 962.58,380.77 965.37,389.75 962.31,390.70 959.26,391.65 957.40,390.74 956.30,387.73 955.20,384.72 956.46,382.67 959.52,381.72"/>
    </edge>
    <edge id=":277310886_w0" function="walkingarea">
        <lane id=":277310886_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="892.25,411.16 893.35,414.17 891.15,408.15 892.25,411.16"/>
    </edge>
    <edge id=":277697623_0" function="internal">
        <lane id=":277697623_0_0" index="0" allow="delivery" speed="5.56" length="5.72" shape="1244.11,449.41 1242.92,449.67 1241.66,449.50 1240.31,448.91 1238.89,447.88"/>
    </edge>
    <edge id=":277697623_1" function="internal">
        <lane id=":277697623_1_0" index="0" allow="delivery" speed="5.56" length="8.97" shape="1244.11,449.41 1241.36,450.70 1239.28,452.01 1237.86,453.34 1237.10,454.68"/>
    </edge>
    <edge id=":277697623_2" function="internal">
        <lane id=":277697623_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1244.11,449.41 1243.31,450.61 1243.25,451.50 1243.93,452.09 1245.34,452.36"/>
    </edge>
    <edge id=":277697623_3" function="internal">
        <lane id=":277697623_3_0" index="0" allow="delivery" speed="5.56" length="7.50" shape="1239.72,457.01 1240.38,455.73 1241.54,454.53 1243.19,453.40 1245.34,452.36"/>
    </edge>
    <edge id=":277697623_4" function="internal">
        <lane id=":277697623_4_0" index="0" allow="delivery" speed="5.56" length="9.67" shape="1239.72,457.01 1240.45,453.94 1240.55,451.39 1240.03,449.37 1238.89,447.88"/>
    </edge>
    <edge id=":277697623_5" function="internal">
        <lane id=":277697623_5_0" index="0" allow="delivery" speed="3.77" length="5.12" shape="1239.72,457.01 1239.94,455.44 1239.58,454.53 1238.63,454.28 1237.10,454.68"/>
    </edge>
    <edge id=":277697623_6" function="internal">
        <lane id=":277697623_6_0" index="0" allow="delivery" speed="5.56" length="4.60" shape="1236.81,450.32 1237.32,451.01 1237.54,451.96 1237.47,453.18 1237.10,454.68"/>
    </edge>
    <edge id=":277697623_7" function="internal">
        <lane id=":277697623_7_0" index="0" allow="delivery" speed="5.56" length="9.24" shape="1236.81,450.32 1239.01,451.85 1241.16,452.71 1243.27,452.88 1245.34,452.36"/>
    </edge>
    <edge id=":277697623_8" function="internal">
        <lane id=":277697623_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1236.81,450.32 1238.25,450.48 1239.07,450.13 1239.28,449.26 1238.89,447.88"/>
    </edge>
    <edge id=":277697625_0" function="internal">
        <lane id=":277697625_0_0" index="0" allow="delivery" speed="5.56" length="8.83" shape="1258.85,455.64 1257.32,453.51 1256.15,452.11 1254.73,451.02 1252.44,449.78"/>
    </edge>
    <edge id=":277697625_1" function="internal">
        <lane id=":277697625_1_0" index="0" allow="delivery" speed="3.65" length="1.44" shape="1258.85,455.64 1257.50,455.13"/>
    </edge>
    <edge id=":277697625_4" function="internal">
        <lane id=":277697625_4_0" index="0" allow="delivery" speed="3.65" length="3.23" shape="1257.50,455.13 1256.62,455.27 1256.20,456.06 1256.25,457.50"/>
    </edge>
    <edge id=":277697625_2" function="internal">
        <lane id=":277697625_2_0" index="0" allow="delivery" speed="5.56" length="7.26" shape="1251.02,452.65 1252.89,453.67 1254.05,454.59 1255.00,455.75 1256.25,457.50"/>
    </edge>
    <edge id=":277697625_3" function="internal">
        <lane id=":277697625_3_0" index="0" allow="delivery" speed="3.65" length="1.44" shape="1251.02,452.65 1252.45,452.47"/>
    </edge>
    <edge id=":277697625_5" function="internal">
        <lane id=":277697625_5_0" index="0" allow="delivery" speed="3.65" length="3.23" shape="1252.45,452.47 1253.17,451.93 1253.16,451.03 1252.44,449.78"/>
    </edge>
    <edge id=":277697630_0" function="internal">
        <lane id=":277697630_0_0" index="0" allow="delivery" speed="5.56" length="7.38" shape="1242.75,468.53 1241.53,467.78 1240.51,466.52 1239.70,464.74 1239.09,462.44"/>
    </edge>
    <edge id=":277697630_1" function="internal">
        <lane id=":277697630_1_0" index="0" allow="delivery" speed="3.98" length="4.91" shape="1242.75,468.53 1241.29,468.13 1240.38,468.37 1240.02,469.24 1240.22,470.74"/>
    </edge>
    <edge id=":277697630_2" function="internal">
        <lane id=":277697630_2_0" index="0" allow="delivery" speed="5.56" length="8.96" shape="1235.95,463.06 1236.58,465.61 1237.34,467.26 1238.47,468.74 1240.22,470.74"/>
    </edge>
    <edge id=":277697630_3" function="internal">
        <lane id=":277697630_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1235.95,463.06 1236.97,464.09 1237.84,464.32 1238.54,463.78 1239.09,462.44"/>
    </edge>
    <edge id=":277697630_w0" function="walkingarea">
        <lane id=":277697630_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1237.03,471.76 1234.67,469.61 1232.30,467.45 1234.84,465.38 1235.31,466.83 1235.88,467.97 1236.63,469.02 1237.64,470.21"/>
    </edge>
    <edge id=":277697633_0" function="internal">
        <lane id=":277697633_0_0" index="0" disallow="pedestrian" speed="8.33" length="8.99" shape="1234.42,399.82 1225.49,398.83"/>
    </edge>
    <edge id=":277697633_1" function="internal">
        <lane id=":277697633_1_0" index="0" allow="delivery" speed="6.95" length="2.85" shape="1234.42,399.82 1231.58,400.11"/>
    </edge>
    <edge id=":277697633_7" function="internal">
        <lane id=":277697633_7_0" index="0" allow="delivery" speed="6.95" length="9.10" shape="1231.58,400.11 1229.49,401.53 1228.12,404.06 1227.50,407.71"/>
    </edge>
    <edge id=":277697633_2" function="internal">
        <lane id=":277697633_2_0" index="0" allow="delivery" speed="5.68" length="6.74" shape="1230.69,407.88 1231.03,405.65 1231.72,404.10 1232.76,403.21 1234.16,403.01"/>
    </edge>
    <edge id=":277697633_3" function="internal">
        <lane id=":277697633_3_0" index="0" allow="delivery" speed="6.95" length="11.62" shape="1230.69,407.88 1230.56,404.23 1229.64,401.50 1227.95,399.70 1225.49,398.83"/>
    </edge>
    <edge id=":277697633_4" function="internal">
        <lane id=":277697633_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1230.69,407.88 1229.96,406.64 1229.18,406.20 1228.36,406.55 1227.50,407.71"/>
    </edge>
    <edge id=":277697633_5" function="internal">
        <lane id=":277697633_5_0" index="0" allow="delivery" speed="5.91" length="2.69" shape="1225.03,402.00 1226.23,402.50 1227.04,403.63"/>
    </edge>
    <edge id=":277697633_6" function="internal">
        <lane id=":277697633_6_0" index="0" disallow="pedestrian" speed="8.33" length="9.18" shape="1225.03,402.00 1234.16,403.01"/>
    </edge>
    <edge id=":277697633_8" function="internal">
        <lane id=":277697633_8_0" index="0" allow="delivery" speed="5.91" length="4.13" shape="1227.04,403.63 1227.47,405.36 1227.50,407.71"/>
    </edge>
    <edge id=":277697633_c0" function="crossing" crossingEdges="5088373#2 -5088373#2">
        <lane id=":277697633_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1232.04,404.44 1232.55,398.06"/>
    </edge>
    <edge id=":277697633_c1" function="crossing" crossingEdges="-50005239#2 50005239#2">
        <lane id=":277697633_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1226.02,405.61 1232.41,405.98"/>
    </edge>
    <edge id=":277697633_c2" function="crossing" crossingEdges="-5088373#1 5088373#1">
        <lane id=":277697633_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1227.69,397.53 1226.78,403.87"/>
    </edge>
    <edge id=":277697633_w0" function="walkingarea">
        <lane id=":277697633_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.34" width="4.00" shape="1229.67,397.82 1225.71,397.25 1226.00,395.27 1234.71,396.23 1234.55,398.22 1230.56,397.90"/>
    </edge>
    <edge id=":277697633_w1" function="walkingarea">
        <lane id=":277697633_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="1234.03,404.60 1233.87,406.59 1232.30,407.98 1232.40,406.91 1232.58,406.05 1232.83,405.38 1233.16,404.92 1233.56,404.66"/>
    </edge>
    <edge id=":277697633_w2" function="walkingarea">
        <lane id=":277697633_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.95" width="4.00" shape="1225.91,407.61 1224.52,405.56 1224.80,403.58 1225.20,403.75 1225.52,404.11 1225.74,404.68 1225.88,405.46 1225.94,406.43"/>
    </edge>
    <edge id=":278878848_0" function="internal">
        <lane id=":278878848_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.39" shape="976.68,420.81 967.78,423.82"/>
    </edge>
    <edge id=":278878848_1" function="internal">
        <lane id=":278878848_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.39" shape="968.81,426.85 977.70,423.85"/>
    </edge>
    <edge id=":278878848_c0" function="crossing" crossingEdges="-5724308#0 5724308#0">
        <lane id=":278878848_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="976.32,426.00 974.27,419.94"/>
    </edge>
    <edge id=":278878848_w0" function="walkingarea">
        <lane id=":278878848_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.33" width="4.00" shape="967.27,422.31 966.62,420.41 967.55,418.35 970.61,417.40 973.66,416.45 975.53,417.40 976.17,419.30 972.38,420.57"/>
    </edge>
    <edge id=":278878848_w1" function="walkingarea">
        <lane id=":278878848_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.36" width="4.00" shape="974.42,426.64 978.21,425.36 978.85,427.26 969.97,430.26 969.33,428.37"/>
    </edge>
    <edge id=":28142772_0" function="internal">
        <lane id=":28142772_0_0" index="0" disallow="pedestrian" speed="6.48" length="9.11" shape="874.36,539.39 876.81,538.91 878.82,539.33 880.38,540.67 881.48,542.92"/>
    </edge>
    <edge id=":28142772_1" function="internal">
        <lane id=":28142772_1_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="874.36,539.39 875.22,538.24 875.33,537.35 874.69,536.73 873.29,536.38"/>
    </edge>
    <edge id=":28142772_2" function="internal">
        <lane id=":28142772_2_0" index="0" disallow="pedestrian" speed="6.58" length="4.90" shape="876.95,529.20 877.38,531.63 876.92,533.63 876.67,533.92"/>
    </edge>
    <edge id=":28142772_3" function="internal">
        <lane id=":28142772_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.46" shape="876.95,529.20 881.48,542.92"/>
        <lane id=":28142772_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.46" shape="879.98,528.18 884.52,541.93"/>
    </edge>
    <edge id=":28142772_5" function="internal">
        <lane id=":28142772_5_0" index="0" disallow="pedestrian" speed="6.58" length="4.25" shape="876.67,533.92 875.56,535.21 873.29,536.38"/>
    </edge>
    <edge id=":28142772_c0" function="crossing" crossingEdges="5237595 -5237595">
        <lane id=":28142772_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="874.65,534.20 876.77,540.24"/>
    </edge>
    <edge id=":28142772_w0" function="walkingarea">
        <lane id=":28142772_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.53" width="4.00" shape="879.96,543.41 878.05,544.03 875.55,542.79 874.89,540.90 876.09,540.60 877.15,540.58 878.07,540.86 878.84,541.42 879.47,542.27"/>
    </edge>
    <edge id=":28142772_w1" function="walkingarea">
        <lane id=":28142772_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.60" width="4.00" shape="872.76,534.87 872.10,532.98 873.53,530.35 875.43,529.72 875.71,530.90 875.70,531.96 875.40,532.89 874.81,533.68 873.93,534.34"/>
    </edge>
    <edge id=":289047459_0" function="internal">
        <lane id=":289047459_0_0" index="0" allow="delivery" speed="5.73" length="2.65" shape="1315.41,627.79 1314.05,627.50 1313.15,626.62"/>
    </edge>
    <edge id=":289047459_1" function="internal">
        <lane id=":289047459_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.61" shape="1315.41,627.79 1305.87,627.79"/>
        <lane id=":289047459_1_1" index="1" disallow="pedestrian" speed="13.89" length="9.61" shape="1315.48,630.99 1305.80,630.99"/>
    </edge>
    <edge id=":289047459_5" function="internal">
        <lane id=":289047459_5_0" index="0" allow="delivery" speed="5.73" length="4.15" shape="1313.15,626.62 1313.06,626.54 1312.45,624.92 1312.21,622.64"/>
    </edge>
    <edge id=":289047459_3" function="internal">
        <lane id=":289047459_3_0" index="0" allow="delivery" speed="5.66" length="6.78" shape="1309.01,622.69 1308.85,624.95 1308.27,626.55 1307.28,627.50 1305.87,627.79"/>
    </edge>
    <edge id=":289047459_4" function="internal">
        <lane id=":289047459_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1309.01,622.69 1309.83,623.88 1310.64,624.27 1311.43,623.85 1312.21,622.64"/>
    </edge>
    <edge id=":289047459_c0" function="crossing" crossingEdges="26384237#0 -26384237#0">
        <lane id=":289047459_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1313.85,624.61 1307.45,624.72"/>
    </edge>
    <edge id=":289047459_w0" function="walkingarea">
        <lane id=":289047459_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.62" width="4.00" shape="1313.81,622.61 1315.34,624.20 1315.38,626.19 1314.92,626.10 1314.54,625.81 1314.24,625.31 1314.01,624.62 1313.87,623.72"/>
    </edge>
    <edge id=":289047459_w1" function="walkingarea">
        <lane id=":289047459_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.60" width="4.00" shape="1305.90,626.19 1305.94,624.19 1307.41,622.72 1307.39,623.79 1307.27,624.66 1307.07,625.34 1306.77,625.82 1306.38,626.10"/>
    </edge>
    <edge id=":289047549_0" function="internal">
        <lane id=":289047549_0_0" index="0" allow="delivery" speed="5.05" length="4.99" shape="1308.66,591.30 1308.44,592.65 1307.84,593.60 1306.87,594.17 1305.51,594.34"/>
    </edge>
    <edge id=":289047549_1" function="internal">
        <lane id=":289047549_1_0" index="0" allow="delivery" speed="5.56" length="9.34" shape="1308.66,591.30 1308.64,600.64"/>
    </edge>
    <edge id=":289047549_2" function="internal">
        <lane id=":289047549_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1308.66,591.30 1309.44,592.52 1310.23,592.93 1311.04,592.55 1311.86,591.37"/>
    </edge>
    <edge id=":289047549_3" function="internal">
        <lane id=":289047549_3_0" index="0" allow="delivery" speed="5.56" length="9.21" shape="1311.84,600.58 1311.86,591.37"/>
    </edge>
    <edge id=":289047549_4" function="internal">
        <lane id=":289047549_4_0" index="0" allow="delivery" speed="5.56" length="10.07" shape="1311.84,600.58 1311.40,597.88 1310.20,595.94 1308.24,594.76 1305.51,594.34"/>
    </edge>
    <edge id=":289047549_5" function="internal">
        <lane id=":289047549_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1311.84,600.58 1311.02,599.39 1310.21,599.01 1309.42,599.42 1308.64,600.64"/>
    </edge>
    <edge id=":289047549_6" function="internal">
        <lane id=":289047549_6_0" index="0" allow="delivery" speed="5.09" length="5.01" shape="1305.47,597.54 1306.84,597.75 1307.82,598.34 1308.42,599.30 1308.64,600.64"/>
    </edge>
    <edge id=":289047549_7" function="internal">
        <lane id=":289047549_7_0" index="0" allow="delivery" speed="5.56" length="10.11" shape="1305.47,597.54 1308.22,597.19 1310.20,596.04 1311.41,594.10 1311.86,591.37"/>
    </edge>
    <edge id=":289047549_8" function="internal">
        <lane id=":289047549_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1305.47,597.54 1306.68,596.76 1307.09,595.96 1306.70,595.16 1305.51,594.34"/>
    </edge>
    <edge id=":289047648_0" function="internal">
        <lane id=":289047648_0_0" index="0" allow="delivery" speed="5.01" length="3.92" shape="1234.99,510.61 1235.44,509.63 1236.06,508.94 1236.88,508.53 1237.87,508.43"/>
    </edge>
    <edge id=":289047648_1" function="internal">
        <lane id=":289047648_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1234.99,510.61 1234.58,509.23 1233.94,508.61 1233.06,508.75 1231.94,509.66"/>
    </edge>
    <edge id=":289047648_2" function="internal">
        <lane id=":289047648_2_0" index="0" allow="delivery" speed="4.47" length="4.53" shape="1228.11,508.24 1229.94,508.34 1231.19,508.61 1231.86,509.05 1231.94,509.66"/>
    </edge>
    <edge id=":289047648_3" function="internal">
        <lane id=":289047648_3_0" index="0" disallow="pedestrian" speed="8.33" length="9.76" shape="1228.11,508.24 1237.87,508.43"/>
    </edge>
    <edge id=":289047648_c0" function="crossing" crossingEdges="26384275#0 -26384275#0">
        <lane id=":289047648_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1231.00,507.27 1237.11,509.18"/>
    </edge>
    <edge id=":289047648_w0" function="walkingarea">
        <lane id=":289047648_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="1237.81,510.03 1237.74,512.02 1236.52,511.09 1236.65,510.76 1236.81,510.48 1237.01,510.28 1237.25,510.13 1237.51,510.05"/>
    </edge>
    <edge id=":289047648_w1" function="walkingarea">
        <lane id=":289047648_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.61" width="4.00" shape="1231.60,505.37 1230.41,509.18 1228.07,511.84 1228.09,509.84"/>
    </edge>
    <edge id=":289047670_0" function="internal">
        <lane id=":289047670_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1226.96,564.83 1227.73,566.06 1228.51,566.48 1229.32,566.10 1230.16,564.93"/>
    </edge>
    <edge id=":291185143_0" function="internal">
        <lane id=":291185143_0_0" index="0" allow="delivery" speed="5.69" length="6.73" shape="760.68,794.18 758.50,794.73 756.80,794.69 755.58,794.07 754.85,792.87"/>
    </edge>
    <edge id=":291185143_1" function="internal">
        <lane id=":291185143_1_0" index="0" allow="delivery" speed="7.41" length="11.78" shape="760.68,794.18 757.36,795.74 755.26,797.69 754.38,800.03 754.71,802.75"/>
    </edge>
    <edge id=":291185143_2" function="internal">
        <lane id=":291185143_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="760.68,794.18 759.81,795.33 759.70,796.22 760.34,796.84 761.73,797.20"/>
    </edge>
    <edge id=":291185143_3" function="internal">
        <lane id=":291185143_3_0" index="0" allow="delivery" speed="5.77" length="2.61" shape="757.75,801.78 757.66,800.41 758.23,799.31"/>
    </edge>
    <edge id=":291185143_4" function="internal">
        <lane id=":291185143_4_0" index="0" disallow="pedestrian" speed="13.89" length="9.37" shape="757.75,801.78 754.85,792.87"/>
    </edge>
    <edge id=":291185143_7" function="internal">
        <lane id=":291185143_7_0" index="0" allow="delivery" speed="5.77" length="4.14" shape="758.23,799.31 758.29,799.20 759.65,798.13 761.73,797.20"/>
    </edge>
    <edge id=":291185143_5" function="internal">
        <lane id=":291185143_5_0" index="0" disallow="pedestrian" speed="13.89" length="9.34" shape="751.81,793.87 754.71,802.75"/>
    </edge>
    <edge id=":291185143_6" function="internal">
        <lane id=":291185143_6_0" index="0" allow="delivery" speed="7.34" length="2.98" shape="751.81,793.87 753.18,796.36 753.30,796.43"/>
    </edge>
    <edge id=":291185143_8" function="internal">
        <lane id=":291185143_8_0" index="0" allow="delivery" speed="7.34" length="8.94" shape="753.30,796.43 755.30,797.75 758.15,798.03 761.73,797.20"/>
    </edge>
    <edge id=":291185143_c0" function="crossing" crossingEdges="-26562389#5 26562389#5">
        <lane id=":291185143_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="760.37,799.37 758.26,793.32"/>
    </edge>
    <edge id=":291185143_c1" function="crossing" crossingEdges="-38167738#4 38167738#4">
        <lane id=":291185143_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="752.57,801.34 758.66,799.38"/>
    </edge>
    <edge id=":291185143_c2" function="crossing" crossingEdges="38167738#5 -38167738#5">
        <lane id=":291185143_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="756.99,794.26 750.92,796.27"/>
    </edge>
    <edge id=":291185143_w0" function="walkingarea">
        <lane id=":291185143_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.85" width="4.00" shape="762.26,798.71 761.18,800.67 759.28,801.29 759.23,800.83 759.41,800.39 759.80,799.95 760.40,799.53 761.22,799.11"/>
    </edge>
    <edge id=":291185143_w1" function="walkingarea">
        <lane id=":291185143_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.65" width="4.00" shape="751.96,799.43 753.18,803.24 751.28,803.85 748.39,795.00 750.29,794.37 751.55,798.17"/>
    </edge>
    <edge id=":291185143_w2" function="walkingarea">
        <lane id=":291185143_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="756.37,792.36 758.27,791.74 760.15,792.67 759.13,792.98 758.26,793.15 757.55,793.17 757.00,793.04 756.61,792.78"/>
    </edge>
    <edge id=":291185148_0" function="internal">
        <lane id=":291185148_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="840.63,825.35 839.26,824.90 838.38,825.08 838.00,825.89 838.11,827.33"/>
    </edge>
    <edge id=":291185192_0" function="internal">
        <lane id=":291185192_0_0" index="0" allow="delivery" speed="5.56" length="9.05" shape="881.62,844.33 878.97,835.68"/>
    </edge>
    <edge id=":291185192_1" function="internal">
        <lane id=":291185192_1_0" index="0" allow="delivery" speed="5.56" length="10.11" shape="881.62,844.33 880.35,841.87 878.60,840.39 876.37,839.91 873.64,840.41"/>
    </edge>
    <edge id=":291185192_2" function="internal">
        <lane id=":291185192_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="881.62,844.33 880.47,843.46 879.58,843.34 878.96,843.98 878.59,845.38"/>
    </edge>
    <edge id=":291185192_3" function="internal">
        <lane id=":291185192_3_0" index="0" allow="delivery" speed="5.05" length="4.99" shape="874.66,843.44 876.00,843.19 877.11,843.43 877.97,844.16 878.59,845.38"/>
    </edge>
    <edge id=":291185192_4" function="internal">
        <lane id=":291185192_4_0" index="0" allow="delivery" speed="5.56" length="9.99" shape="874.66,843.44 877.12,842.22 878.66,840.52 879.28,838.34 878.97,835.68"/>
    </edge>
    <edge id=":291185192_5" function="internal">
        <lane id=":291185192_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="874.66,843.44 875.54,842.30 875.67,841.42 875.04,840.78 873.64,840.41"/>
    </edge>
    <edge id=":291185192_6" function="internal">
        <lane id=":291185192_6_0" index="0" allow="delivery" speed="5.17" length="5.06" shape="875.88,836.50 876.03,837.83 875.70,838.93 874.91,839.79 873.64,840.41"/>
    </edge>
    <edge id=":291185192_7" function="internal">
        <lane id=":291185192_7_0" index="0" allow="delivery" speed="5.56" length="9.28" shape="875.88,836.50 878.59,845.38"/>
    </edge>
    <edge id=":291185192_8" function="internal">
        <lane id=":291185192_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="875.88,836.50 876.96,837.45 877.83,837.63 878.50,837.04 878.97,835.68"/>
    </edge>
    <edge id=":291185194_0" function="internal">
        <lane id=":291185194_0_0" index="0" allow="delivery" speed="5.56" length="5.31" shape="860.59,845.39 859.10,845.81 857.79,845.81 856.68,845.39 855.75,844.54"/>
    </edge>
    <edge id=":291185194_1" function="internal">
        <lane id=":291185194_1_0" index="0" allow="delivery" speed="5.56" length="10.03" shape="860.59,845.39 858.22,846.75 856.83,848.56 856.42,850.80 857.01,853.48"/>
    </edge>
    <edge id=":291185194_2" function="internal">
        <lane id=":291185194_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="860.59,845.39 859.77,846.58 859.70,847.47 860.37,848.06 861.78,848.36"/>
    </edge>
    <edge id=":291185194_3" function="internal">
        <lane id=":291185194_3_0" index="0" allow="delivery" speed="5.07" length="4.97" shape="860.01,852.36 859.72,851.04 859.92,849.93 860.61,849.03 861.78,848.36"/>
    </edge>
    <edge id=":291185194_4" function="internal">
        <lane id=":291185194_4_0" index="0" allow="delivery" speed="5.56" length="8.97" shape="860.01,852.36 859.07,849.87 858.33,848.20 857.36,846.65 855.75,844.54"/>
    </edge>
    <edge id=":291185194_5" function="internal">
        <lane id=":291185194_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="860.01,852.36 858.84,851.52 857.95,851.42 857.34,852.07 857.01,853.48"/>
    </edge>
    <edge id=":291185194_6" function="internal">
        <lane id=":291185194_6_0" index="0" allow="delivery" speed="5.56" length="7.97" shape="853.23,846.52 854.66,848.40 855.52,849.77 856.18,851.26 857.01,853.48"/>
    </edge>
    <edge id=":291185194_7" function="internal">
        <lane id=":291185194_7_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="853.23,846.52 854.95,848.14 856.95,848.98 859.22,849.05 861.78,848.36"/>
    </edge>
    <edge id=":291185194_8" function="internal">
        <lane id=":291185194_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="853.23,846.52 854.60,846.97 855.48,846.79 855.86,845.98 855.75,844.54"/>
    </edge>
    <edge id=":291185195_0" function="internal">
        <lane id=":291185195_0_0" index="0" allow="delivery" speed="4.68" length="6.66" shape="877.74,893.49 876.55,895.26 875.48,895.79 874.51,895.08 873.65,893.13"/>
    </edge>
    <edge id=":291185195_1" function="internal">
        <lane id=":291185195_1_0" index="0" allow="delivery" speed="5.56" length="12.11" shape="877.74,893.49 872.07,904.19"/>
    </edge>
    <edge id=":291185195_2" function="internal">
        <lane id=":291185195_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="877.74,893.49 877.90,894.93 878.42,895.65 879.32,895.66 880.58,894.97"/>
    </edge>
    <edge id=":291185195_3" function="internal">
        <lane id=":291185195_3_0" index="0" allow="delivery" speed="5.56" length="12.21" shape="874.86,905.76 880.58,894.97"/>
    </edge>
    <edge id=":291185195_4" function="internal">
        <lane id=":291185195_4_0" index="0" allow="delivery" speed="5.56" length="12.93" shape="874.86,905.76 875.44,903.81 875.44,901.05 874.84,897.49 873.65,893.13"/>
    </edge>
    <edge id=":291185195_5" function="internal">
        <lane id=":291185195_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="874.86,905.76 874.75,904.33 874.25,903.58 873.36,903.54 872.07,904.19"/>
    </edge>
    <edge id=":291185195_6" function="internal">
        <lane id=":291185195_6_0" index="0" allow="delivery" speed="5.56" length="10.36" shape="870.60,894.08 871.65,897.79 872.24,900.71 872.38,902.85 872.07,904.19"/>
    </edge>
    <edge id=":291185195_7" function="internal">
        <lane id=":291185195_7_0" index="0" allow="delivery" speed="5.56" length="16.29" shape="870.60,894.08 872.69,898.85 875.05,900.59 877.68,899.30 880.58,894.97"/>
    </edge>
    <edge id=":291185195_8" function="internal">
        <lane id=":291185195_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="870.60,894.08 871.72,894.99 872.60,895.13 873.25,894.51 873.65,893.13"/>
    </edge>
    <edge id=":291185409_0" function="internal">
        <lane id=":291185409_0_0" index="0" allow="delivery" speed="5.02" length="5.03" shape="817.99,774.19 816.63,774.46 815.53,774.23 814.66,773.49 814.05,772.25"/>
    </edge>
    <edge id=":291185409_1" function="internal">
        <lane id=":291185409_1_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="817.99,774.19 809.11,777.31"/>
    </edge>
    <edge id=":291185409_2" function="internal">
        <lane id=":291185409_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="817.99,774.19 817.12,775.34 817.01,776.23 817.66,776.85 819.06,777.20"/>
    </edge>
    <edge id=":291185409_3" function="internal">
        <lane id=":291185409_3_0" index="0" allow="delivery" speed="5.56" length="9.43" shape="810.16,780.33 819.06,777.20"/>
    </edge>
    <edge id=":291185409_4" function="internal">
        <lane id=":291185409_4_0" index="0" allow="delivery" speed="5.56" length="10.18" shape="810.16,780.33 812.61,779.06 814.07,777.29 814.55,775.02 814.05,772.25"/>
    </edge>
    <edge id=":291185409_5" function="internal">
        <lane id=":291185409_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="810.16,780.33 811.03,779.18 811.15,778.29 810.51,777.67 809.11,777.31"/>
    </edge>
    <edge id=":291185409_6" function="internal">
        <lane id=":291185409_6_0" index="0" allow="delivery" speed="5.11" length="5.09" shape="811.01,773.25 811.27,774.65 811.04,775.79 810.32,776.67 809.11,777.31"/>
    </edge>
    <edge id=":291185409_7" function="internal">
        <lane id=":291185409_7_0" index="0" allow="delivery" speed="5.56" length="10.28" shape="811.01,773.25 812.26,775.78 814.02,777.29 816.29,777.76 819.06,777.20"/>
    </edge>
    <edge id=":291185409_8" function="internal">
        <lane id=":291185409_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="811.01,773.25 812.15,774.14 813.03,774.27 813.67,773.64 814.05,772.25"/>
    </edge>
    <edge id=":291185412_0" function="internal">
        <lane id=":291185412_0_0" index="0" allow="delivery" speed="5.70" length="6.70" shape="749.76,760.80 747.59,761.38 745.90,761.36 744.67,760.77 743.92,759.59"/>
    </edge>
    <edge id=":291185412_1" function="internal">
        <lane id=":291185412_1_0" index="0" allow="delivery" speed="7.41" length="11.73" shape="749.76,760.80 746.47,762.39 744.39,764.35 743.52,766.68 743.85,769.39"/>
    </edge>
    <edge id=":291185412_2" function="internal">
        <lane id=":291185412_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="749.76,760.80 748.90,761.96 748.80,762.85 749.44,763.47 750.84,763.82"/>
    </edge>
    <edge id=":291185412_3" function="internal">
        <lane id=":291185412_3_0" index="0" allow="delivery" speed="5.78" length="2.58" shape="746.90,768.40 746.80,767.05 747.36,765.96"/>
    </edge>
    <edge id=":291185412_4" function="internal">
        <lane id=":291185412_4_0" index="0" disallow="pedestrian" speed="13.89" length="9.30" shape="746.90,768.40 743.92,759.59"/>
    </edge>
    <edge id=":291185412_7" function="internal">
        <lane id=":291185412_7_0" index="0" allow="delivery" speed="5.78" length="4.14" shape="747.36,765.96 747.42,765.84 748.77,764.76 750.84,763.82"/>
    </edge>
    <edge id=":291185412_5" function="internal">
        <lane id=":291185412_5_0" index="0" disallow="pedestrian" speed="13.89" length="9.22" shape="740.90,760.65 743.85,769.39"/>
    </edge>
    <edge id=":291185412_6" function="internal">
        <lane id=":291185412_6_0" index="0" allow="delivery" speed="7.35" length="2.92" shape="740.90,760.65 742.31,763.09 742.40,763.15"/>
    </edge>
    <edge id=":291185412_8" function="internal">
        <lane id=":291185412_8_0" index="0" allow="delivery" speed="7.35" length="8.93" shape="742.40,763.15 744.44,764.43 747.28,764.67 750.84,763.82"/>
    </edge>
    <edge id=":291185412_c0" function="crossing" crossingEdges="-26562404#2 26562404#2">
        <lane id=":291185412_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="749.50,766.00 747.34,759.97"/>
    </edge>
    <edge id=":291185412_c1" function="crossing" crossingEdges="-38167738#7 38167738#7">
        <lane id=":291185412_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="741.71,767.98 747.80,766.01"/>
    </edge>
    <edge id=":291185412_c2" function="crossing" crossingEdges="38167738#8 -38167738#8">
        <lane id=":291185412_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="746.09,760.94 740.05,763.07"/>
    </edge>
    <edge id=":291185412_w0" function="walkingarea">
        <lane id=":291185412_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.85" width="4.00" shape="751.38,765.32 750.32,767.30 748.42,767.91 748.38,767.46 748.55,767.02 748.94,766.58 749.54,766.15 750.36,765.73"/>
    </edge>
    <edge id=":291185412_w1" function="walkingarea">
        <lane id=":291185412_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.55" width="4.00" shape="741.10,766.07 742.33,769.88 740.43,770.49 737.50,761.85 739.39,761.19 740.72,764.96"/>
    </edge>
    <edge id=":291185412_w2" function="walkingarea">
        <lane id=":291185412_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="745.42,759.06 747.31,758.39 749.22,759.30 748.20,759.62 747.33,759.80 746.62,759.83 746.07,759.72 745.67,759.46"/>
    </edge>
    <edge id=":293667015_0" function="internal">
        <lane id=":293667015_0_0" index="0" allow="delivery" speed="5.62" length="2.68" shape="649.05,738.66 647.58,738.96 646.47,738.55"/>
    </edge>
    <edge id=":293667015_1" function="internal">
        <lane id=":293667015_1_0" index="0" disallow="pedestrian" speed="13.89" length="6.36" shape="649.05,738.66 643.27,741.19"/>
        <lane id=":293667015_1_1" index="1" disallow="pedestrian" speed="13.89" length="6.36" shape="650.37,741.57 644.50,744.14"/>
    </edge>
    <edge id=":293667015_3" function="internal">
        <lane id=":293667015_3_0" index="0" allow="delivery" speed="5.62" length="4.21" shape="646.47,738.55 646.28,738.48 645.15,737.19 644.19,735.11"/>
    </edge>
    <edge id=":293667015_c0" function="crossing" crossingEdges="26773163">
        <lane id=":293667015_c0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="646.36,736.47 643.35,737.53"/>
    </edge>
    <edge id=":293667015_w0" function="walkingarea">
        <lane id=":293667015_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.62" width="4.00" shape="645.70,734.58 647.56,735.38 648.39,737.20 647.89,737.32 647.41,737.22 646.95,736.89 646.52,736.34 646.10,735.57"/>
    </edge>
    <edge id=":293667015_w1" function="walkingarea">
        <lane id=":293667015_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.66" width="4.00" shape="642.65,739.71 641.88,737.87 642.68,735.64 643.03,736.74 643.23,737.67 643.30,738.43 643.22,739.02 643.00,739.45"/>
    </edge>
    <edge id=":293695864_0" function="internal">
        <lane id=":293695864_0_0" index="0" disallow="pedestrian" speed="13.89" length="7.57" shape="754.71,792.46 752.35,785.27"/>
    </edge>
    <edge id=":293695864_1" function="internal">
        <lane id=":293695864_1_0" index="0" allow="delivery" speed="7.33" length="3.01" shape="754.71,792.46 753.32,789.94 753.21,789.86"/>
    </edge>
    <edge id=":293695864_7" function="internal">
        <lane id=":293695864_7_0" index="0" allow="delivery" speed="7.33" length="8.98" shape="753.21,789.86 751.20,788.55 748.34,788.29 744.74,789.17"/>
    </edge>
    <edge id=":293695864_2" function="internal">
        <lane id=":293695864_2_0" index="0" allow="delivery" speed="5.67" length="6.76" shape="745.83,792.18 748.01,791.60 749.71,791.62 750.93,792.24 751.67,793.46"/>
    </edge>
    <edge id=":293695864_3" function="internal">
        <lane id=":293695864_3_0" index="0" allow="delivery" speed="7.04" length="10.47" shape="745.83,792.18 749.18,790.68 751.38,789.02 752.44,787.22 752.35,785.27"/>
    </edge>
    <edge id=":293695864_4" function="internal">
        <lane id=":293695864_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="745.83,792.18 746.68,791.01 746.79,790.13 746.14,789.51 744.74,789.17"/>
    </edge>
    <edge id=":293695864_5" function="internal">
        <lane id=":293695864_5_0" index="0" allow="delivery" speed="5.36" length="1.68" shape="749.31,786.25 749.16,786.86 748.35,787.54"/>
    </edge>
    <edge id=":293695864_6" function="internal">
        <lane id=":293695864_6_0" index="0" disallow="pedestrian" speed="13.89" length="7.59" shape="749.31,786.25 751.67,793.46"/>
    </edge>
    <edge id=":293695864_8" function="internal">
        <lane id=":293695864_8_0" index="0" allow="delivery" speed="5.36" length="3.96" shape="748.35,787.54 746.87,788.31 744.74,789.17"/>
    </edge>
    <edge id=":293695864_c0" function="crossing" crossingEdges="-38167738#5 38167738#5">
        <lane id=":293695864_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="749.53,792.06 755.60,790.06"/>
    </edge>
    <edge id=":293695864_c1" function="crossing" crossingEdges="26775981#0 -26775981#0">
        <lane id=":293695864_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="746.07,786.98 748.26,793.00"/>
    </edge>
    <edge id=":293695864_c2" function="crossing" crossingEdges="38167738#6 -38167738#6">
        <lane id=":293695864_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="754.49,786.67 748.40,788.65"/>
    </edge>
    <edge id=":293695864_w0" function="walkingarea">
        <lane id=":293695864_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.48" width="4.00" shape="755.11,788.58 753.87,784.77 755.78,784.15 758.13,791.33 756.23,791.95 754.98,788.16"/>
    </edge>
    <edge id=":293695864_w1" function="walkingarea">
        <lane id=":293695864_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="750.16,793.96 748.26,794.59 746.38,793.68 747.39,793.35 748.26,793.18 748.97,793.15 749.52,793.27 749.91,793.54"/>
    </edge>
    <edge id=":293695864_w2" function="walkingarea">
        <lane id=":293695864_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="747.95,786.30 744.19,787.66 745.88,787.36 747.79,786.75 749.02,790.55"/>
    </edge>
    <edge id=":293695883_0" function="internal">
        <lane id=":293695883_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="589.73,844.42 588.84,845.56 588.72,846.44 589.35,847.07 590.75,847.45"/>
    </edge>
    <edge id=":293695883_w0" function="walkingarea">
        <lane id=":293695883_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.79" width="3.20" shape="587.79,853.67 584.91,852.28 582.03,850.88 581.19,849.37 581.53,846.19 581.87,843.01"/>
    </edge>
    <edge id=":293696006_0" function="internal">
        <lane id=":293696006_0_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="730.89,794.20 722.02,797.47"/>
    </edge>
    <edge id=":293696006_1" function="internal">
        <lane id=":293696006_1_0" index="0" allow="delivery" speed="5.56" length="10.20" shape="730.89,794.20 728.49,795.50 727.06,797.29 726.59,799.59 727.09,802.38"/>
    </edge>
    <edge id=":293696006_2" function="internal">
        <lane id=":293696006_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="730.89,794.20 730.03,795.36 729.93,796.25 730.58,796.87 731.98,797.21"/>
    </edge>
    <edge id=":293696006_3" function="internal">
        <lane id=":293696006_3_0" index="0" allow="delivery" speed="5.18" length="5.18" shape="730.13,801.41 729.87,799.96 730.09,798.78 730.79,797.86 731.98,797.21"/>
    </edge>
    <edge id=":293696006_4" function="internal">
        <lane id=":293696006_4_0" index="0" allow="delivery" speed="5.56" length="10.40" shape="730.13,801.41 728.88,798.83 727.11,797.31 724.82,796.86 722.02,797.47"/>
    </edge>
    <edge id=":293696006_5" function="internal">
        <lane id=":293696006_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="730.13,801.41 729.01,800.51 728.12,800.37 727.48,801.00 727.09,802.38"/>
    </edge>
    <edge id=":293696006_6" function="internal">
        <lane id=":293696006_6_0" index="0" allow="delivery" speed="4.99" length="5.06" shape="723.14,800.47 724.50,800.17 725.61,800.39 726.48,801.13 727.09,802.38"/>
    </edge>
    <edge id=":293696006_7" function="internal">
        <lane id=":293696006_7_0" index="0" allow="delivery" speed="5.56" length="9.42" shape="723.14,800.47 731.98,797.21"/>
    </edge>
    <edge id=":293696006_8" function="internal">
        <lane id=":293696006_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="723.14,800.47 723.98,799.30 724.08,798.41 723.42,797.80 722.02,797.47"/>
    </edge>
    <edge id=":293696007_0" function="internal">
        <lane id=":293696007_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="738.69,838.68 739.82,839.58 740.70,839.72 741.34,839.09 741.74,837.71"/>
    </edge>
    <edge id=":293696234_0" function="internal">
        <lane id=":293696234_0_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="639.67,827.64 630.75,830.63"/>
    </edge>
    <edge id=":293696234_1" function="internal">
        <lane id=":293696234_1_0" index="0" allow="delivery" speed="5.56" length="10.17" shape="639.67,827.64 637.19,828.88 635.70,830.63 635.20,832.88 635.68,835.63"/>
    </edge>
    <edge id=":293696234_2" function="internal">
        <lane id=":293696234_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="639.67,827.64 638.78,828.78 638.66,829.67 639.29,830.30 640.68,830.68"/>
    </edge>
    <edge id=":293696234_3" function="internal">
        <lane id=":293696234_3_0" index="0" allow="delivery" speed="5.07" length="5.04" shape="638.73,834.64 638.48,833.27 638.73,832.16 639.46,831.29 640.68,830.68"/>
    </edge>
    <edge id=":293696234_4" function="internal">
        <lane id=":293696234_4_0" index="0" allow="delivery" speed="5.56" length="10.21" shape="638.73,834.64 637.49,832.13 635.75,830.62 633.50,830.12 630.75,830.63"/>
    </edge>
    <edge id=":293696234_5" function="internal">
        <lane id=":293696234_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="638.73,834.64 637.59,833.75 636.71,833.62 636.07,834.25 635.68,835.63"/>
    </edge>
    <edge id=":293696234_6" function="internal">
        <lane id=":293696234_6_0" index="0" allow="delivery" speed="5.03" length="5.01" shape="631.77,833.66 633.12,833.41 634.22,833.66 635.08,834.40 635.68,835.63"/>
    </edge>
    <edge id=":293696234_7" function="internal">
        <lane id=":293696234_7_0" index="0" allow="delivery" speed="5.56" length="9.40" shape="631.77,833.66 640.68,830.68"/>
    </edge>
    <edge id=":293696234_8" function="internal">
        <lane id=":293696234_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="631.77,833.66 632.65,832.52 632.77,831.64 632.14,831.01 630.75,830.63"/>
    </edge>
    <edge id=":293696352_0" function="internal">
        <lane id=":293696352_0_0" index="0" allow="delivery" speed="5.56" length="9.56" shape="662.66,908.69 659.85,899.55"/>
    </edge>
    <edge id=":293696352_1" function="internal">
        <lane id=":293696352_1_0" index="0" allow="delivery" speed="5.56" length="10.55" shape="662.66,908.69 661.45,906.03 659.70,904.47 657.39,904.00 654.54,904.63"/>
    </edge>
    <edge id=":293696352_2" function="internal">
        <lane id=":293696352_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="662.66,908.69 661.56,907.76 660.68,907.60 660.02,908.21 659.59,909.59"/>
    </edge>
    <edge id=":293696352_3" function="internal">
        <lane id=":293696352_3_0" index="0" allow="delivery" speed="4.96" length="5.09" shape="655.67,907.62 657.04,907.32 658.16,907.55 659.01,908.30 659.59,909.59"/>
    </edge>
    <edge id=":293696352_4" function="internal">
        <lane id=":293696352_4_0" index="0" allow="delivery" speed="5.56" length="10.26" shape="655.67,907.62 658.20,906.26 659.75,904.46 660.30,902.23 659.85,899.55"/>
    </edge>
    <edge id=":293696352_5" function="internal">
        <lane id=":293696352_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="655.67,907.62 656.51,906.45 656.60,905.56 655.94,904.96 654.54,904.63"/>
    </edge>
    <edge id=":293696352_6" function="internal">
        <lane id=":293696352_6_0" index="0" allow="delivery" speed="5.23" length="5.27" shape="656.81,900.54 657.02,901.88 656.71,903.00 655.88,903.92 654.54,904.63"/>
    </edge>
    <edge id=":293696352_7" function="internal">
        <lane id=":293696352_7_0" index="0" allow="delivery" speed="5.56" length="9.46" shape="656.81,900.54 659.59,909.59"/>
    </edge>
    <edge id=":293696352_8" function="internal">
        <lane id=":293696352_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="656.81,900.54 657.94,901.44 658.82,901.57 659.46,900.94 659.85,899.55"/>
    </edge>
    <edge id=":293696354_0" function="internal">
        <lane id=":293696354_0_0" index="0" allow="delivery" speed="5.02" length="5.03" shape="630.67,913.62 629.32,913.92 628.21,913.71 627.34,912.99 626.70,911.77"/>
    </edge>
    <edge id=":293696354_1" function="internal">
        <lane id=":293696354_1_0" index="0" allow="delivery" speed="5.56" length="10.24" shape="630.67,913.62 628.20,914.97 626.76,916.79 626.36,919.06 626.98,921.79"/>
    </edge>
    <edge id=":293696354_2" function="internal">
        <lane id=":293696354_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="630.67,913.62 629.83,914.79 629.74,915.68 630.40,916.29 631.80,916.61"/>
    </edge>
    <edge id=":293696354_3" function="internal">
        <lane id=":293696354_3_0" index="0" allow="delivery" speed="5.05" length="5.05" shape="629.97,920.63 629.66,919.29 629.86,918.18 630.58,917.28 631.80,916.61"/>
    </edge>
    <edge id=":293696354_4" function="internal">
        <lane id=":293696354_4_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="629.97,920.63 626.70,911.77"/>
    </edge>
    <edge id=":293696354_5" function="internal">
        <lane id=":293696354_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="629.97,920.63 628.79,919.80 627.90,919.72 627.30,920.38 626.98,921.79"/>
    </edge>
    <edge id=":293696354_6" function="internal">
        <lane id=":293696354_6_0" index="0" allow="delivery" speed="5.56" length="9.55" shape="623.68,912.83 626.98,921.79"/>
    </edge>
    <edge id=":293696354_7" function="internal">
        <lane id=":293696354_7_0" index="0" allow="delivery" speed="5.56" length="10.27" shape="623.68,912.83 624.98,915.33 626.77,916.80 629.04,917.23 631.80,916.61"/>
    </edge>
    <edge id=":293696354_8" function="internal">
        <lane id=":293696354_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="623.68,912.83 624.83,913.69 625.72,913.81 626.34,913.16 626.70,911.77"/>
    </edge>
    <edge id=":293696356_0" function="internal">
        <lane id=":293696356_0_0" index="0" allow="delivery" speed="5.56" length="10.40" shape="654.01,942.83 652.83,940.21 651.11,938.64 648.84,938.12 646.02,938.64"/>
    </edge>
    <edge id=":293696356_1" function="internal">
        <lane id=":293696356_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="654.01,942.83 652.91,941.89 652.03,941.73 651.37,942.33 650.93,943.71"/>
    </edge>
    <edge id=":293696356_2" function="internal">
        <lane id=":293696356_2_0" index="0" allow="delivery" speed="4.99" length="5.06" shape="647.04,941.67 648.42,941.42 649.52,941.67 650.36,942.44 650.93,943.71"/>
    </edge>
    <edge id=":293696356_3" function="internal">
        <lane id=":293696356_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="647.04,941.67 647.92,940.53 648.05,939.64 647.41,939.01 646.02,938.64"/>
    </edge>
    <edge id=":293696357_0" function="internal">
        <lane id=":293696357_0_0" index="0" allow="delivery" speed="5.69" length="2.52" shape="673.70,992.95 672.31,993.12 671.29,992.66"/>
    </edge>
    <edge id=":293696357_1" function="internal">
        <lane id=":293696357_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.24" shape="673.70,992.95 665.10,996.33"/>
    </edge>
    <edge id=":293696357_7" function="internal">
        <lane id=":293696357_7_0" index="0" allow="delivery" speed="5.69" length="4.19" shape="671.29,992.66 671.06,992.56 669.97,991.26 669.04,989.22"/>
    </edge>
    <edge id=":293696357_2" function="internal">
        <lane id=":293696357_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.10" shape="666.34,999.28 674.80,995.95"/>
    </edge>
    <edge id=":293696357_3" function="internal">
        <lane id=":293696357_3_0" index="0" allow="delivery" speed="6.95" length="2.68" shape="666.34,999.28 668.56,997.79"/>
    </edge>
    <edge id=":293696357_8" function="internal">
        <lane id=":293696357_8_0" index="0" allow="delivery" speed="6.95" length="8.98" shape="668.56,997.79 669.75,995.61 669.91,992.76 669.04,989.22"/>
    </edge>
    <edge id=":293696357_4" function="internal">
        <lane id=":293696357_4_0" index="0" allow="delivery" speed="5.82" length="6.74" shape="666.02,990.30 666.62,992.51 666.67,994.26 666.16,995.53 665.10,996.33"/>
    </edge>
    <edge id=":293696357_5" function="internal">
        <lane id=":293696357_5_0" index="0" allow="delivery" speed="6.95" length="11.87" shape="666.02,990.30 667.63,993.60 669.63,995.64 672.02,996.42 674.80,995.95"/>
    </edge>
    <edge id=":293696357_6" function="internal">
        <lane id=":293696357_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="666.02,990.30 667.18,991.16 668.07,991.26 668.69,990.62 669.04,989.22"/>
    </edge>
    <edge id=":293696357_c0" function="crossing" crossingEdges="7782975#1 -7782975#1">
        <lane id=":293696357_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="673.48,998.15 671.27,992.14"/>
    </edge>
    <edge id=":293696357_c1" function="crossing" crossingEdges="-7782975#0 7782975#0">
        <lane id=":293696357_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="666.32,994.08 668.80,999.98"/>
    </edge>
    <edge id=":293696357_c2" function="crossing" crossingEdges="-26776014#4 26776014#4">
        <lane id=":293696357_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="671.22,990.56 665.19,992.72"/>
    </edge>
    <edge id=":293696357_w0" function="walkingarea">
        <lane id=":293696357_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="670.54,988.68 672.46,989.57 673.15,991.45 672.68,991.52 672.22,991.37 671.78,991.02 671.36,990.45 670.94,989.67"/>
    </edge>
    <edge id=":293696357_w1" function="walkingarea">
        <lane id=":293696357_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.44" width="4.00" shape="671.60,998.84 675.36,997.46 676.05,999.33 667.73,1002.60 666.96,1000.75 670.65,999.21"/>
    </edge>
    <edge id=":293696357_w2" function="walkingarea">
        <lane id=":293696357_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.88" width="4.00" shape="664.48,994.85 663.70,993.01 664.52,990.84 664.86,991.92 665.07,992.83 665.13,993.58 665.05,994.17 664.84,994.59"/>
    </edge>
    <edge id=":293696530_0" function="internal">
        <lane id=":293696530_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.47" shape="786.25,887.78 783.23,878.81"/>
    </edge>
    <edge id=":293696530_1" function="internal">
        <lane id=":293696530_1_0" index="0" allow="delivery" speed="7.38" length="2.96" shape="786.25,887.78 784.90,885.35 784.75,885.25"/>
    </edge>
    <edge id=":293696530_7" function="internal">
        <lane id=":293696530_7_0" index="0" allow="delivery" speed="7.38" length="8.88" shape="784.75,885.25 782.79,883.98 779.94,883.66 776.34,884.40"/>
    </edge>
    <edge id=":293696530_2" function="internal">
        <lane id=":293696530_2_0" index="0" allow="delivery" speed="5.74" length="6.75" shape="777.31,887.45 779.53,886.94 781.25,887.00 782.48,887.61 783.21,888.79"/>
    </edge>
    <edge id=":293696530_3" function="internal">
        <lane id=":293696530_3_0" index="0" allow="delivery" speed="7.34" length="11.94" shape="777.31,887.45 780.68,885.95 782.79,884.01 783.64,881.63 783.23,878.81"/>
    </edge>
    <edge id=":293696530_4" function="internal">
        <lane id=":293696530_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="777.31,887.45 778.21,886.33 778.35,885.44 777.73,884.80 776.34,884.40"/>
    </edge>
    <edge id=":293696530_5" function="internal">
        <lane id=":293696530_5_0" index="0" allow="delivery" speed="5.68" length="2.54" shape="780.20,879.84 780.35,881.25 779.85,882.27"/>
    </edge>
    <edge id=":293696530_6" function="internal">
        <lane id=":293696530_6_0" index="0" disallow="pedestrian" speed="13.89" length="9.44" shape="780.20,879.84 783.21,888.79"/>
    </edge>
    <edge id=":293696530_8" function="internal">
        <lane id=":293696530_8_0" index="0" allow="delivery" speed="5.68" length="4.19" shape="779.85,882.27 779.75,882.48 778.41,883.53 776.34,884.40"/>
    </edge>
    <edge id=":293696530_c0" function="crossing" crossingEdges="-38167738#2 38167738#2">
        <lane id=":293696530_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="781.06,887.39 787.14,885.38"/>
    </edge>
    <edge id=":293696530_c1" function="crossing" crossingEdges="26776026#0 -26776026#0">
        <lane id=":293696530_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="777.76,882.27 779.71,888.37"/>
    </edge>
    <edge id=":293696530_c2" function="crossing" crossingEdges="38167738#3 -38167738#3">
        <lane id=":293696530_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="785.39,880.18 779.34,882.25"/>
    </edge>
    <edge id=":293696530_w0" function="walkingarea">
        <lane id=":293696530_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.76" width="4.00" shape="786.04,882.07 784.75,878.29 786.64,877.64 789.67,886.65 787.77,887.28 786.51,883.48"/>
    </edge>
    <edge id=":293696530_w1" function="walkingarea">
        <lane id=":293696530_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.84" width="4.00" shape="781.69,889.29 779.79,889.92 777.80,888.98 778.86,888.68 779.75,888.53 780.49,888.51 781.05,888.63 781.45,888.89"/>
    </edge>
    <edge id=":293696530_w2" function="walkingarea">
        <lane id=":293696530_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="775.85,882.88 776.80,881.00 778.69,880.36 778.75,880.83 778.59,881.29 778.23,881.72 777.65,882.13 776.86,882.51"/>
    </edge>
    <edge id=":293696556_0" function="internal">
        <lane id=":293696556_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="739.82,896.42 738.93,897.56 738.81,898.44 739.44,899.08 740.83,899.46"/>
    </edge>
    <edge id=":293696558_0" function="internal">
        <lane id=":293696558_0_0" index="0" allow="delivery" speed="5.07" length="5.01" shape="770.86,886.16 769.51,886.38 768.41,886.12 767.55,885.37 766.94,884.14"/>
    </edge>
    <edge id=":293696558_1" function="internal">
        <lane id=":293696558_1_0" index="0" allow="delivery" speed="5.56" length="9.38" shape="770.86,886.16 761.94,889.06"/>
    </edge>
    <edge id=":293696558_2" function="internal">
        <lane id=":293696558_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="770.86,886.16 769.96,887.28 769.82,888.17 770.44,888.81 771.83,889.20"/>
    </edge>
    <edge id=":293696558_3" function="internal">
        <lane id=":293696558_3_0" index="0" allow="delivery" speed="5.56" length="9.34" shape="762.95,892.10 771.83,889.20"/>
    </edge>
    <edge id=":293696558_4" function="internal">
        <lane id=":293696558_4_0" index="0" allow="delivery" speed="5.56" length="10.16" shape="762.95,892.10 765.44,890.86 766.93,889.12 767.43,886.88 766.94,884.14"/>
    </edge>
    <edge id=":293696558_5" function="internal">
        <lane id=":293696558_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="762.95,892.10 763.83,890.96 763.96,890.08 763.33,889.45 761.94,889.06"/>
    </edge>
    <edge id=":293696558_6" function="internal">
        <lane id=":293696558_6_0" index="0" allow="delivery" speed="5.04" length="5.00" shape="763.90,885.15 764.14,886.49 763.90,887.60 763.16,888.45 761.94,889.06"/>
    </edge>
    <edge id=":293696558_7" function="internal">
        <lane id=":293696558_7_0" index="0" allow="delivery" speed="5.56" length="10.13" shape="763.90,885.15 765.14,887.63 766.87,889.14 769.10,889.66 771.83,889.20"/>
    </edge>
    <edge id=":293696558_8" function="internal">
        <lane id=":293696558_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="763.90,885.15 765.04,886.03 765.92,886.16 766.56,885.53 766.94,884.14"/>
    </edge>
    <edge id=":293696602_0" function="internal">
        <lane id=":293696602_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="734.85,881.91 733.96,883.04 733.83,883.93 734.46,884.56 735.85,884.95"/>
    </edge>
    <edge id=":296893556_0" function="internal">
        <lane id=":296893556_0_0" index="0" allow="delivery" speed="6.70" length="7.71" shape="1217.15,514.39 1218.05,511.66 1219.00,509.72 1220.01,508.56 1221.08,508.17"/>
    </edge>
    <edge id=":296893556_1" function="internal">
        <lane id=":296893556_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1217.15,514.39 1216.70,513.02 1216.04,512.42 1215.16,512.59 1214.07,513.53"/>
    </edge>
    <edge id=":296893556_2" function="internal">
        <lane id=":296893556_2_0" index="0" allow="delivery" speed="4.96" length="1.72" shape="1214.41,508.09 1214.83,508.44 1214.91,509.46 1214.89,509.61"/>
    </edge>
    <edge id=":296893556_3" function="internal">
        <lane id=":296893556_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.66" shape="1214.41,508.09 1221.08,508.17"/>
    </edge>
    <edge id=":296893556_4" function="internal">
        <lane id=":296893556_4_0" index="0" allow="delivery" speed="4.96" length="4.01" shape="1214.89,509.61 1214.66,511.16 1214.07,513.53"/>
    </edge>
    <edge id=":296893556_c0" function="crossing" crossingEdges="-27059094 27059094">
        <lane id=":296893556_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1213.06,511.18 1219.23,512.89"/>
    </edge>
    <edge id=":296893556_w0" function="walkingarea">
        <lane id=":296893556_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.79" width="4.00" shape="1221.06,509.77 1221.04,511.77 1218.69,514.82 1218.89,514.11 1219.21,513.08 1219.60,511.93 1220.06,510.86 1220.56,510.08"/>
    </edge>
    <edge id=":296893556_w1" function="walkingarea">
        <lane id=":296893556_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.39" width="4.00" shape="1213.60,509.25 1212.53,513.10 1214.35,511.69 1214.38,509.69"/>
    </edge>
    <edge id=":296924344_0" function="internal">
        <lane id=":296924344_0_0" index="0" disallow="pedestrian" speed="13.89" length="15.26" shape="973.67,777.75 970.78,762.72"/>
        <lane id=":296924344_0_1" index="1" disallow="pedestrian" speed="13.89" length="15.26" shape="970.53,778.35 967.66,763.40"/>
    </edge>
    <edge id=":296924344_w0" function="walkingarea">
        <lane id=":296924344_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.46" width="3.20" shape="972.35,762.38 974.30,761.96 982.56,772.22 980.26,774.44 977.97,776.67 977.21,777.07 975.24,777.45"/>
    </edge>
    <edge id=":307961022_w0" function="walkingarea">
        <lane id=":307961022_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="742.11,917.37 745.23,916.66 748.35,915.95"/>
    </edge>
    <edge id=":307961027_w0" function="walkingarea">
        <lane id=":307961027_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="778.02,731.64 776.82,728.68 775.62,725.72"/>
    </edge>
    <edge id=":339975562_0" function="internal">
        <lane id=":339975562_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="629.76,565.16 629.23,566.50 629.35,567.39 630.13,567.82 631.58,567.80"/>
    </edge>
    <edge id=":34673586_0" function="internal">
        <lane id=":34673586_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.29" shape="1407.29,621.80 1406.99,621.83"/>
        <lane id=":34673586_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.29" shape="1407.55,624.99 1407.28,625.02"/>
    </edge>
    <edge id=":34673586_w0" function="walkingarea">
        <lane id=":34673586_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.32" width="2.00" shape="1406.85,620.24 1406.67,618.24 1407.00,618.22 1407.16,620.21"/>
    </edge>
    <edge id=":34677652_0" function="internal">
        <lane id=":34677652_0_0" index="0" disallow="pedestrian" speed="8.33" length="12.48" shape="1010.41,849.77 1008.73,853.70 1006.94,856.57 1005.03,858.40 1002.99,859.17"/>
    </edge>
    <edge id=":34677652_1" function="internal">
        <lane id=":34677652_1_0" index="0" disallow="pedestrian" speed="7.79" length="18.18" shape="1010.41,849.77 1009.27,855.05 1010.31,858.59 1013.53,860.40 1018.93,860.48"/>
    </edge>
    <edge id=":34677652_2" function="internal">
        <lane id=":34677652_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1010.41,849.77 1010.75,851.17 1011.37,851.82 1012.26,851.72 1013.42,850.86"/>
    </edge>
    <edge id=":34677652_3" function="internal">
        <lane id=":34677652_3_0" index="0" disallow="pedestrian" speed="6.18" length="10.93" shape="1018.54,857.30 1015.30,857.25 1013.36,856.16 1012.73,854.03 1013.42,850.86"/>
    </edge>
    <edge id=":34677652_4" function="internal">
        <lane id=":34677652_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.66" shape="1018.54,857.30 1002.99,859.17"/>
    </edge>
    <edge id=":34677652_5" function="internal">
        <lane id=":34677652_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1018.54,857.30 1017.45,858.24 1017.15,859.08 1017.64,859.83 1018.93,860.48"/>
    </edge>
    <edge id=":34677652_6" function="internal">
        <lane id=":34677652_6_0" index="0" disallow="pedestrian" speed="8.33" length="15.67" shape="1003.37,862.35 1018.93,860.48"/>
    </edge>
    <edge id=":34677652_7" function="internal">
        <lane id=":34677652_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.99" shape="1003.37,862.35 1006.30,861.36 1008.96,859.11 1011.33,855.61 1013.42,850.86"/>
    </edge>
    <edge id=":34677652_8" function="internal">
        <lane id=":34677652_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1003.37,862.35 1004.47,861.42 1004.77,860.57 1004.28,859.83 1002.99,859.17"/>
    </edge>
    <edge id=":34677652_c0" function="crossing" crossingEdges="8034799#0 -8034799#0">
        <lane id=":34677652_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1014.24,853.29 1008.22,851.11"/>
    </edge>
    <edge id=":34677652_c1" function="crossing" crossingEdges="206498911#0 -206498911#0">
        <lane id=":34677652_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1017.13,862.31 1016.36,855.95"/>
    </edge>
    <edge id=":34677652_c2" function="crossing" crossingEdges="-4304448#1 4304448#1">
        <lane id=":34677652_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1004.79,857.35 1005.54,863.71"/>
    </edge>
    <edge id=":34677652_w0" function="walkingarea">
        <lane id=":34677652_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.30" width="4.00" shape="1002.80,857.59 1002.57,855.60 1007.02,848.54 1008.90,849.23 1007.93,851.67 1006.94,853.70 1005.93,855.31 1004.91,856.49 1003.86,857.25"/>
    </edge>
    <edge id=":34677652_w1" function="walkingarea">
        <lane id=":34677652_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="1014.92,851.41 1016.80,852.09 1018.11,853.73 1018.35,855.71 1016.80,855.77 1015.65,855.51 1014.88,854.95 1014.51,854.08 1014.52,852.90"/>
    </edge>
    <edge id=":34677652_w2" function="walkingarea">
        <lane id=":34677652_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.88" width="4.00" shape="1015.15,862.55 1019.12,862.06 1019.36,864.05 1003.79,865.93 1003.56,863.94 1007.53,863.47"/>
    </edge>
    <edge id=":34677659_0" function="internal">
        <lane id=":34677659_0_0" index="0" disallow="pedestrian" speed="8.33" length="7.70" shape="1037.96,766.64 1037.81,768.91 1037.53,770.45 1037.07,771.96 1036.35,774.13"/>
    </edge>
    <edge id=":34677659_1" function="internal">
        <lane id=":34677659_1_0" index="0" allow="delivery" speed="6.95" length="2.23" shape="1037.96,766.64 1038.36,768.63 1038.48,768.79"/>
    </edge>
    <edge id=":34677659_7" function="internal">
        <lane id=":34677659_7_0" index="0" allow="delivery" speed="6.95" length="8.64" shape="1038.48,768.79 1039.71,770.49 1042.02,772.23 1045.29,773.85"/>
    </edge>
    <edge id=":34677659_2" function="internal">
        <lane id=":34677659_2_0" index="0" allow="delivery" speed="6.70" length="7.03" shape="1046.52,770.90 1044.14,769.79 1042.46,768.74 1041.46,767.73 1041.16,766.77"/>
    </edge>
    <edge id=":34677659_3" function="internal">
        <lane id=":34677659_3_0" index="0" allow="delivery" speed="6.95" length="12.35" shape="1046.52,770.90 1042.85,769.84 1039.94,770.03 1037.77,771.46 1036.35,774.13"/>
    </edge>
    <edge id=":34677659_4" function="internal">
        <lane id=":34677659_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1046.52,770.90 1045.10,771.18 1044.42,771.76 1044.49,772.65 1045.29,773.85"/>
    </edge>
    <edge id=":34677659_5" function="internal">
        <lane id=":34677659_5_0" index="0" allow="delivery" speed="5.62" length="2.68" shape="1039.40,775.10 1040.16,773.80 1041.21,773.25"/>
    </edge>
    <edge id=":34677659_6" function="internal">
        <lane id=":34677659_6_0" index="0" disallow="pedestrian" speed="8.33" length="8.56" shape="1039.40,775.10 1040.20,772.68 1040.70,771.00 1040.99,769.29 1041.16,766.77"/>
    </edge>
    <edge id=":34677659_8" function="internal">
        <lane id=":34677659_8_0" index="0" allow="delivery" speed="5.62" length="4.21" shape="1041.21,773.25 1041.39,773.16 1043.10,773.17 1045.29,773.85"/>
    </edge>
    <edge id=":34677659_c0" function="crossing" crossingEdges="8034799#4 -8034799#4">
        <lane id=":34677659_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1042.68,768.83 1036.28,768.58"/>
    </edge>
    <edge id=":34677659_c1" function="crossing" crossingEdges="24038534#0 -24038534#0">
        <lane id=":34677659_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1042.83,774.56 1045.28,768.65"/>
    </edge>
    <edge id=":34677659_c2" function="crossing" crossingEdges="-8034799#3 8034799#3">
        <lane id=":34677659_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1035.43,771.74 1041.53,773.67"/>
    </edge>
    <edge id=":34677659_w0" function="walkingarea">
        <lane id=":34677659_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.21" width="4.00" shape="1034.83,773.65 1032.92,773.04 1034.36,766.50 1036.36,766.58 1036.27,768.12 1036.14,769.25 1035.95,770.17 1035.68,771.08 1035.31,772.18"/>
    </edge>
    <edge id=":34677659_w1" function="walkingarea">
        <lane id=":34677659_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.40" width="4.00" shape="1042.76,766.83 1044.75,766.91 1047.13,769.42 1046.48,769.16 1045.58,768.80 1044.58,768.36 1043.67,767.86 1043.00,767.34"/>
    </edge>
    <edge id=":34677659_w2" function="walkingarea">
        <lane id=":34677659_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.81" width="4.00" shape="1044.67,775.33 1042.84,776.18 1040.93,775.58 1041.17,775.13 1041.57,774.84 1042.12,774.72 1042.82,774.76 1043.67,774.96"/>
    </edge>
    <edge id=":34677711_0" function="internal">
        <lane id=":34677711_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.48" shape="1059.93,337.29 1058.84,351.73"/>
    </edge>
    <edge id=":34677711_1" function="internal">
        <lane id=":34677711_1_0" index="0" disallow="pedestrian" speed="8.33" length="3.29" shape="1059.93,337.29 1060.37,340.56"/>
    </edge>
    <edge id=":34677711_2" function="internal">
        <lane id=":34677711_2_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="1059.93,337.29 1060.68,338.53"/>
    </edge>
    <edge id=":34677711_9" function="internal">
        <lane id=":34677711_9_0" index="0" disallow="pedestrian" speed="8.33" length="11.47" shape="1060.37,340.56 1062.02,343.38 1064.87,345.76 1068.92,347.70"/>
    </edge>
    <edge id=":34677711_10" function="internal">
        <lane id=":34677711_10_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="1060.68,338.53 1061.46,338.97 1062.28,338.60 1063.13,337.44"/>
    </edge>
    <edge id=":34677711_3" function="internal">
        <lane id=":34677711_3_0" index="0" disallow="pedestrian" speed="7.95" length="10.71" shape="1070.03,344.70 1066.93,343.26 1064.75,341.57 1063.48,339.63 1063.13,337.44"/>
    </edge>
    <edge id=":34677711_4" function="internal">
        <lane id=":34677711_4_0" index="0" disallow="pedestrian" speed="7.82" length="16.17" shape="1070.03,344.70 1065.52,343.73 1062.15,344.58 1059.92,347.25 1058.84,351.73"/>
    </edge>
    <edge id=":34677711_5" function="internal">
        <lane id=":34677711_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1070.03,344.70 1068.62,345.03 1067.97,345.64 1068.07,346.53 1068.92,347.70"/>
    </edge>
    <edge id=":34677711_6" function="internal">
        <lane id=":34677711_6_0" index="0" disallow="pedestrian" speed="6.27" length="5.69" shape="1062.02,352.03 1062.69,349.27 1064.06,347.63 1064.74,347.46"/>
    </edge>
    <edge id=":34677711_7" function="internal">
        <lane id=":34677711_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.63" shape="1062.02,352.03 1063.13,337.44"/>
    </edge>
    <edge id=":34677711_8" function="internal">
        <lane id=":34677711_8_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="1062.02,352.03 1061.34,350.76"/>
    </edge>
    <edge id=":34677711_11" function="internal">
        <lane id=":34677711_11_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="1064.74,347.46 1066.14,347.10 1068.92,347.70"/>
    </edge>
    <edge id=":34677711_12" function="internal">
        <lane id=":34677711_12_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="1061.34,350.76 1060.58,350.29 1059.75,350.61 1058.84,351.73"/>
    </edge>
    <edge id=":34677711_c0" function="crossing" crossingEdges="-33070760#0 33070760#0">
        <lane id=":34677711_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1064.64,339.51 1058.24,339.21"/>
    </edge>
    <edge id=":34677711_c1" function="crossing" crossingEdges="5088373#0 -5088373#0">
        <lane id=":34677711_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1066.49,348.51 1068.70,342.50"/>
    </edge>
    <edge id=":34677711_c2" function="crossing" crossingEdges="33070760#1 -33070760#1">
        <lane id=":34677711_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1057.43,349.59 1063.81,350.20"/>
    </edge>
    <edge id=":34677711_w0" function="walkingarea">
        <lane id=":34677711_w0_0" index="0" allow="pedestrian" speed="1.00" length="7.98" width="4.00" shape="1057.62,347.60 1057.24,351.58 1055.25,351.39 1054.09,349.58 1052.87,346.62 1051.66,343.66 1056.34,337.12 1058.34,337.22 1058.15,341.21"/>
    </edge>
    <edge id=":34677711_w1" function="walkingarea">
        <lane id=":34677711_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.86" width="4.00" shape="1064.73,337.52 1066.73,337.61 1071.27,341.32 1070.58,343.20 1068.75,342.42 1067.26,341.58 1066.11,340.67 1065.31,339.69 1064.85,338.64"/>
    </edge>
    <edge id=":34677711_w2" function="walkingarea">
        <lane id=":34677711_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.35" width="4.00" shape="1068.36,349.20 1067.67,351.08 1065.61,352.38 1063.62,352.19 1063.87,350.83 1064.34,349.82 1065.02,349.15 1065.92,348.83 1067.03,348.84"/>
    </edge>
    <edge id=":34677731_0" function="internal">
        <lane id=":34677731_0_0" index="0" disallow="pedestrian" speed="8.33" length="8.81" shape="1216.88,397.59 1214.77,396.70 1213.03,394.67 1211.65,391.51 1211.56,391.12"/>
    </edge>
    <edge id=":34677731_1" function="internal">
        <lane id=":34677731_1_0" index="0" disallow="pedestrian" speed="8.33" length="16.43" shape="1216.88,397.59 1212.08,396.78 1208.85,395.94 1205.71,394.78 1201.15,393.04"/>
    </edge>
    <edge id=":34677731_2" function="internal">
        <lane id=":34677731_2_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="1216.88,397.59 1215.57,398.21"/>
    </edge>
    <edge id=":34677731_9" function="internal">
        <lane id=":34677731_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.01" shape="1211.56,391.12 1210.63,387.22"/>
    </edge>
    <edge id=":34677731_10" function="internal">
        <lane id=":34677731_10_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="1215.57,398.21 1215.06,398.95 1215.35,399.79 1216.42,400.76"/>
    </edge>
    <edge id=":34677731_3" function="internal">
        <lane id=":34677731_3_0" index="0" disallow="pedestrian" speed="8.33" length="17.11" shape="1200.04,396.04 1204.79,397.85 1208.07,399.05 1211.43,399.92 1216.42,400.76"/>
    </edge>
    <edge id=":34677731_4" function="internal">
        <lane id=":34677731_4_0" index="0" disallow="pedestrian" speed="7.80" length="4.94" shape="1200.04,396.04 1204.86,397.12"/>
    </edge>
    <edge id=":34677731_5" function="internal">
        <lane id=":34677731_5_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="1200.04,396.04 1201.44,395.70"/>
    </edge>
    <edge id=":34677731_11" function="internal">
        <lane id=":34677731_11_0" index="0" disallow="pedestrian" speed="7.80" length="13.88" shape="1204.86,397.12 1205.55,397.28 1209.16,396.22 1210.85,392.87 1210.63,387.22"/>
    </edge>
    <edge id=":34677731_12" function="internal">
        <lane id=":34677731_12_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="1201.44,395.70 1202.09,395.09 1202.00,394.20 1201.15,393.04"/>
    </edge>
    <edge id=":34677731_6" function="internal">
        <lane id=":34677731_6_0" index="0" disallow="pedestrian" speed="6.17" length="11.24" shape="1207.47,387.77 1207.61,391.14 1206.60,393.15 1204.44,393.78 1201.15,393.04"/>
    </edge>
    <edge id=":34677731_7" function="internal">
        <lane id=":34677731_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.82" shape="1207.47,387.77 1208.81,393.08 1210.75,397.02 1213.29,399.57 1216.42,400.76"/>
    </edge>
    <edge id=":34677731_8" function="internal">
        <lane id=":34677731_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1207.47,387.77 1208.47,388.81 1209.32,389.07 1210.04,388.54 1210.63,387.22"/>
    </edge>
    <edge id=":34677731_c0" function="crossing" crossingEdges="5088373#1 -5088373#1">
        <lane id=":34677731_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1214.21,402.06 1215.12,395.72"/>
    </edge>
    <edge id=":34677731_c1" function="crossing" crossingEdges="-5088373#0 5088373#0">
        <lane id=":34677731_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1203.58,392.23 1201.36,398.23"/>
    </edge>
    <edge id=":34677731_c2" function="crossing" crossingEdges="8013387 -8013387">
        <lane id=":34677731_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1212.55,388.92 1206.24,390.01"/>
    </edge>
    <edge id=":34677731_w0" function="walkingarea">
        <lane id=":34677731_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.30" width="4.00" shape="1212.20,386.95 1214.18,386.61 1217.39,394.03 1217.10,396.01 1216.02,395.62 1215.04,394.78 1214.17,393.50 1213.41,391.76 1212.75,389.58"/>
    </edge>
    <edge id=":34677731_w1" function="walkingarea">
        <lane id=":34677731_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.27" width="4.00" shape="1216.19,402.34 1215.91,404.32 1212.62,405.36 1209.50,404.65 1206.38,403.93 1198.79,399.42 1199.49,397.54 1202.96,398.85 1205.53,399.85 1207.67,400.60 1209.85,401.21 1212.53,401.76"/>
    </edge>
    <edge id=":34677731_w2" function="walkingarea">
        <lane id=":34677731_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="1201.70,391.54 1202.39,389.66 1203.93,388.38 1205.90,388.04 1206.04,389.63 1205.85,390.82 1205.31,391.61 1204.45,391.99 1203.24,391.96"/>
    </edge>
    <edge id=":34677738_0" function="internal">
        <lane id=":34677738_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1200.71,329.90 1199.71,328.85 1198.86,328.59 1198.14,329.12 1197.55,330.44"/>
    </edge>
    <edge id=":34677738_w0" function="walkingarea">
        <lane id=":34677738_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1195.98,330.72 1194.01,331.06 1204.25,329.28 1202.28,329.62"/>
    </edge>
    <edge id=":348042902_0" function="internal">
        <lane id=":348042902_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="603.85,898.37 602.93,899.48 602.77,900.36 603.38,901.02 604.76,901.44"/>
    </edge>
    <edge id=":348042902_w0" function="walkingarea">
        <lane id=":348042902_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="597.43,899.15 600.42,897.99 603.40,896.84"/>
    </edge>
    <edge id=":34814866_0" function="internal">
        <lane id=":34814866_0_0" index="0" disallow="pedestrian" speed="6.29" length="9.89" shape="620.53,394.16 617.95,395.28 615.82,395.20 614.13,393.89 612.89,391.37"/>
    </edge>
    <edge id=":34814866_1" function="internal">
        <lane id=":34814866_1_0" index="0" disallow="pedestrian" speed="8.33" length="16.34" shape="620.53,394.16 606.64,402.76"/>
    </edge>
    <edge id=":34814866_2" function="internal">
        <lane id=":34814866_2_0" index="0" disallow="pedestrian" speed="8.33" length="15.93" shape="620.53,394.16 617.04,396.99 615.13,400.20 614.79,403.76 616.03,407.70"/>
    </edge>
    <edge id=":34814866_3" function="internal">
        <lane id=":34814866_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="620.53,394.16 619.93,395.47 620.01,396.36 620.77,396.83 622.22,396.88"/>
    </edge>
    <edge id=":34814866_4" function="internal">
        <lane id=":34814866_4_0" index="0" disallow="pedestrian" speed="7.41" length="11.13" shape="618.90,406.28 618.07,403.58 618.34,401.12 619.73,398.88 622.22,396.88"/>
    </edge>
    <edge id=":34814866_5" function="internal">
        <lane id=":34814866_5_0" index="0" disallow="pedestrian" speed="8.33" length="16.10" shape="618.90,406.28 616.81,401.98 615.50,398.99 614.38,395.91 612.89,391.37"/>
    </edge>
    <edge id=":34814866_6" function="internal">
        <lane id=":34814866_6_0" index="0" disallow="pedestrian" speed="7.92" length="14.89" shape="618.90,406.28 616.56,402.87 613.74,401.15 610.43,401.11 606.64,402.76"/>
    </edge>
    <edge id=":34814866_7" function="internal">
        <lane id=":34814866_7_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="618.90,406.28 617.65,405.56 616.76,405.55 616.22,406.27 616.03,407.70"/>
    </edge>
    <edge id=":34814866_8" function="internal">
        <lane id=":34814866_8_0" index="0" disallow="pedestrian" speed="6.41" length="9.36" shape="608.32,405.48 610.71,404.45 612.78,404.47 614.56,405.55 616.03,407.70"/>
    </edge>
    <edge id=":34814866_9" function="internal">
        <lane id=":34814866_9_0" index="0" disallow="pedestrian" speed="8.33" length="16.34" shape="608.32,405.48 622.22,396.88"/>
    </edge>
    <edge id=":34814866_10" function="internal">
        <lane id=":34814866_10_0" index="0" disallow="pedestrian" speed="8.33" length="16.16" shape="608.32,405.48 611.47,402.83 613.28,399.59 613.76,395.77 612.89,391.37"/>
    </edge>
    <edge id=":34814866_11" function="internal">
        <lane id=":34814866_11_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="608.32,405.48 608.92,404.17 608.84,403.28 608.08,402.81 606.64,402.76"/>
    </edge>
    <edge id=":34814866_12" function="internal">
        <lane id=":34814866_12_0" index="0" disallow="pedestrian" speed="8.07" length="11.85" shape="609.85,392.37 610.51,395.64 610.19,398.46 608.90,400.84 606.64,402.76"/>
    </edge>
    <edge id=":34814866_13" function="internal">
        <lane id=":34814866_13_0" index="0" disallow="pedestrian" speed="8.33" length="16.55" shape="609.85,392.37 611.38,397.03 612.53,400.20 613.88,403.28 616.03,407.70"/>
    </edge>
    <edge id=":34814866_14" function="internal">
        <lane id=":34814866_14_0" index="0" disallow="pedestrian" speed="7.83" length="16.01" shape="609.85,392.37 611.86,396.45 614.60,398.56 618.05,398.70 622.22,396.88"/>
    </edge>
    <edge id=":34814866_15" function="internal">
        <lane id=":34814866_15_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="609.85,392.37 610.98,393.26 611.87,393.39 612.50,392.76 612.89,391.37"/>
    </edge>
    <edge id=":34814866_c0" function="crossing" crossingEdges="-5229164#0 5229164#0">
        <lane id=":34814866_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="621.36,399.29 617.99,393.85"/>
    </edge>
    <edge id=":34814866_c1" function="crossing" crossingEdges="-165574143 165574143">
        <lane id=":34814866_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="613.71,406.61 619.45,403.78"/>
    </edge>
    <edge id=":34814866_c2" function="crossing" crossingEdges="5229164#1 -5229164#1">
        <lane id=":34814866_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="607.50,400.35 610.86,405.79"/>
    </edge>
    <edge id=":34814866_c3" function="crossing" crossingEdges="159243113 -159243113">
        <lane id=":34814866_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="615.03,392.77 608.95,394.77"/>
    </edge>
    <edge id=":34814866_w0" function="walkingarea">
        <lane id=":34814866_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.35" width="4.00" shape="614.41,390.87 616.31,390.25 618.63,391.10 619.69,392.80 618.47,393.41 617.38,393.65 616.44,393.51 615.62,393.01 614.95,392.13"/>
    </edge>
    <edge id=":34814866_w1" function="walkingarea">
        <lane id=":34814866_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.66" width="4.00" shape="623.06,398.24 624.11,399.93 622.13,404.69 620.33,405.57 619.82,404.17 619.69,402.84 619.95,401.58 620.60,400.39 621.64,399.28"/>
    </edge>
    <edge id=":34814866_w2" function="walkingarea">
        <lane id=":34814866_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.32" width="4.00" shape="614.59,408.40 612.80,409.29 610.21,408.54 609.16,406.84 610.31,406.27 611.35,406.03 612.31,406.13 613.17,406.55 613.93,407.31"/>
    </edge>
    <edge id=":34814866_w3" function="walkingarea">
        <lane id=":34814866_w3_0" index="0" allow="pedestrian" speed="1.00" length="5.32" width="4.00" shape="605.80,401.40 604.75,399.70 606.43,393.49 608.33,392.87 608.78,394.71 608.89,396.39 608.64,397.90 608.05,399.24 607.10,400.40"/>
    </edge>
    <edge id=":34814874_0" function="internal">
        <lane id=":34814874_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="791.45,292.25 792.06,290.94 791.99,290.05 791.23,289.57 789.79,289.51"/>
    </edge>
    <edge id=":34814874_w0" function="walkingarea">
        <lane id=":34814874_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="788.95,288.15 787.91,286.44 793.33,295.32 792.29,293.61"/>
    </edge>
    <edge id=":35510535_0" function="internal">
        <lane id=":35510535_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1286.19,407.22 1287.45,406.52 1287.91,405.76 1287.58,404.93 1286.45,404.04"/>
    </edge>
    <edge id=":35510535_w0" function="walkingarea">
        <lane id=":35510535_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1286.58,402.44 1286.74,400.45 1285.90,410.81 1286.06,408.82"/>
    </edge>
    <edge id=":35651461_0" function="internal">
        <lane id=":35651461_0_0" index="0" disallow="pedestrian" speed="8.33" length="8.81" shape="1047.64,499.50 1047.05,508.30"/>
    </edge>
    <edge id=":35651461_1" function="internal">
        <lane id=":35651461_1_0" index="0" disallow="pedestrian" speed="6.76" length="10.23" shape="1047.64,499.50 1048.07,501.15 1049.62,502.35 1052.29,503.09 1056.08,503.39"/>
    </edge>
    <edge id=":35651461_2" function="internal">
        <lane id=":35651461_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1047.64,499.50 1048.36,500.76 1049.13,501.21 1049.96,500.86 1050.84,499.72"/>
    </edge>
    <edge id=":35651461_3" function="internal">
        <lane id=":35651461_3_0" index="0" disallow="pedestrian" speed="6.53" length="8.76" shape="1050.24,508.51 1050.74,506.24 1051.88,504.63 1053.66,503.68 1056.08,503.39"/>
    </edge>
    <edge id=":35651461_4" function="internal">
        <lane id=":35651461_4_0" index="0" disallow="pedestrian" speed="8.33" length="8.81" shape="1050.24,508.51 1050.84,499.72"/>
    </edge>
    <edge id=":35651461_5" function="internal">
        <lane id=":35651461_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1050.24,508.51 1049.53,507.26 1048.75,506.81 1047.93,507.15 1047.05,508.30"/>
    </edge>
    <edge id=":35651461_c0" function="crossing" crossingEdges="-33070760#3 33070760#3">
        <lane id=":35651461_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1052.30,501.82 1045.91,501.39"/>
    </edge>
    <edge id=":35651461_c1" function="crossing" crossingEdges="7745716#0">
        <lane id=":35651461_c1_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="1054.06,504.96 1054.10,501.76"/>
    </edge>
    <edge id=":35651461_c2" function="crossing" crossingEdges="25363135#0 -25363135#0">
        <lane id=":35651461_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1045.59,506.19 1051.97,506.62"/>
    </edge>
    <edge id=":35651461_w0" function="walkingarea">
        <lane id=":35651461_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.31" width="4.00" shape="1045.72,504.20 1045.46,508.19 1043.46,508.06 1044.05,499.26 1046.05,499.40 1045.78,503.39"/>
    </edge>
    <edge id=":35651461_w1" function="walkingarea">
        <lane id=":35651461_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.01" width="4.00" shape="1052.43,499.83 1054.43,499.96 1056.10,501.79 1054.95,501.72 1054.01,501.54 1053.29,501.27 1052.78,500.89 1052.50,500.41"/>
    </edge>
    <edge id=":35651461_w2" function="walkingarea">
        <lane id=":35651461_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.23" width="4.00" shape="1056.06,504.99 1056.03,506.99 1053.84,508.75 1051.84,508.62 1052.03,507.49 1052.42,506.57 1053.02,505.86 1053.82,505.36 1054.84,505.07"/>
    </edge>
    <edge id=":363611097_w0" function="walkingarea">
        <lane id=":363611097_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1277.65,515.82 1279.46,513.18 1275.84,518.46 1277.65,515.82"/>
    </edge>
    <edge id=":36745051_0" function="internal">
        <lane id=":36745051_0_0" index="0" allow="rail_urban" speed="20.84" length="3.01" shape="454.86,609.43 452.35,611.09"/>
    </edge>
    <edge id=":36745051_1" function="internal">
        <lane id=":36745051_1_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="454.86,609.43 454.29,610.75 454.39,611.64 455.16,612.09 456.60,612.11"/>
    </edge>
    <edge id=":36745051_2" function="internal">
        <lane id=":36745051_2_0" index="0" allow="rail_urban" speed="27.78" length="2.98" shape="454.86,609.43 452.35,611.09"/>
        <lane id=":36745051_2_1" index="1" allow="rail_urban" speed="27.78" length="2.98" shape="456.60,612.11 454.14,613.74"/>
    </edge>
    <edge id=":36745051_4" function="internal">
        <lane id=":36745051_4_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="456.60,612.11 456.60,612.11"/>
    </edge>
    <edge id=":36854115_0" function="internal">
        <lane id=":36854115_0_0" index="0" allow="delivery" speed="5.83" length="6.81" shape="720.47,674.12 718.19,674.60 716.43,674.54 715.19,673.95 714.45,672.82"/>
    </edge>
    <edge id=":36854115_1" function="internal">
        <lane id=":36854115_1_0" index="0" allow="delivery" speed="6.95" length="12.02" shape="720.47,674.12 717.04,675.55 714.89,677.46 714.01,679.85 714.41,682.71"/>
    </edge>
    <edge id=":36854115_2" function="internal">
        <lane id=":36854115_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="720.47,674.12 719.54,675.22 719.39,676.11 720.00,676.76 721.37,677.19"/>
    </edge>
    <edge id=":36854115_3" function="internal">
        <lane id=":36854115_3_0" index="0" allow="delivery" speed="5.67" length="2.57" shape="717.44,681.70 717.31,680.27 717.81,679.26"/>
    </edge>
    <edge id=":36854115_4" function="internal">
        <lane id=":36854115_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.37" shape="717.44,681.70 714.45,672.82"/>
    </edge>
    <edge id=":36854115_7" function="internal">
        <lane id=":36854115_7_0" index="0" allow="delivery" speed="5.67" length="4.20" shape="717.81,679.26 717.92,679.05 719.27,678.02 721.37,677.19"/>
    </edge>
    <edge id=":36854115_5" function="internal">
        <lane id=":36854115_5_0" index="0" disallow="pedestrian" speed="8.33" length="9.34" shape="711.43,673.85 714.41,682.71"/>
    </edge>
    <edge id=":36854115_6" function="internal">
        <lane id=":36854115_6_0" index="0" allow="delivery" speed="6.95" length="2.85" shape="711.43,673.85 712.78,676.20 712.90,676.27"/>
    </edge>
    <edge id=":36854115_8" function="internal">
        <lane id=":36854115_8_0" index="0" allow="delivery" speed="6.95" length="8.93" shape="712.90,676.27 714.89,677.53 717.75,677.86 721.37,677.19"/>
    </edge>
    <edge id=":36854115_c0" function="crossing" crossingEdges="5237597 -5237597">
        <lane id=":36854115_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="719.91,679.29 718.10,673.15"/>
    </edge>
    <edge id=":36854115_c1" function="crossing" crossingEdges="-38167741#1 38167741#1">
        <lane id=":36854115_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="712.26,681.32 718.33,679.30"/>
    </edge>
    <edge id=":36854115_c2" function="crossing" crossingEdges="38167741#2 -38167741#2">
        <lane id=":36854115_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="716.62,674.20 710.56,676.26"/>
    </edge>
    <edge id=":36854115_w0" function="walkingarea">
        <lane id=":36854115_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="721.83,678.72 720.86,680.57 718.96,681.20 718.90,680.72 719.06,680.26 719.43,679.84 720.02,679.44 720.81,679.07"/>
    </edge>
    <edge id=":36854115_w1" function="walkingarea">
        <lane id=":36854115_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.65" width="4.00" shape="711.63,679.42 712.89,683.21 710.99,683.84 708.02,675.02 709.91,674.37 711.21,678.16"/>
    </edge>
    <edge id=":36854115_w2" function="walkingarea">
        <lane id=":36854115_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.90" width="4.00" shape="715.97,672.30 717.86,671.66 720.01,672.58 718.91,672.87 717.97,673.02 717.21,673.04 716.62,672.93 716.21,672.68"/>
    </edge>
    <edge id=":36854116_0" function="internal">
        <lane id=":36854116_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="696.27,598.71 693.84,599.19 691.84,598.78 690.27,597.48 689.13,595.29"/>
    </edge>
    <edge id=":36854116_1" function="internal">
        <lane id=":36854116_1_0" index="0" disallow="pedestrian" speed="8.07" length="14.10" shape="696.27,598.71 692.82,600.49 690.73,602.94 689.99,606.04 690.61,609.80"/>
    </edge>
    <edge id=":36854116_2" function="internal">
        <lane id=":36854116_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="696.27,598.71 695.40,599.86 695.29,600.75 695.94,601.37 697.33,601.73"/>
    </edge>
    <edge id=":36854116_3" function="internal">
        <lane id=":36854116_3_0" index="0" disallow="pedestrian" speed="6.59" length="9.06" shape="693.66,608.84 693.27,606.43 693.75,604.44 695.11,602.88 697.33,601.73"/>
    </edge>
    <edge id=":36854116_4" function="internal">
        <lane id=":36854116_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.29" shape="693.66,608.84 689.13,595.29"/>
    </edge>
    <edge id=":36854116_5" function="internal">
        <lane id=":36854116_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="693.66,608.84 692.54,607.93 691.65,607.79 691.01,608.42 690.61,609.80"/>
    </edge>
    <edge id=":36854116_6" function="internal">
        <lane id=":36854116_6_0" index="0" disallow="pedestrian" speed="8.33" length="14.19" shape="686.11,596.35 690.61,609.80"/>
    </edge>
    <edge id=":36854116_7" function="internal">
        <lane id=":36854116_7_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="686.11,596.35 687.91,599.80 690.38,601.84 693.52,602.49 697.33,601.73"/>
    </edge>
    <edge id=":36854116_8" function="internal">
        <lane id=":36854116_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="686.11,596.35 687.26,597.22 688.15,597.33 688.77,596.68 689.13,595.29"/>
    </edge>
    <edge id=":36854116_c0" function="crossing" crossingEdges="-5237595 5237595">
        <lane id=":36854116_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="695.98,603.90 693.85,597.86"/>
    </edge>
    <edge id=":36854116_c1" function="crossing" crossingEdges="-38167741#2 38167741#2">
        <lane id=":36854116_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="688.48,608.38 694.58,606.45"/>
    </edge>
    <edge id=":36854116_c2" function="crossing" crossingEdges="38167741#3 -38167741#3">
        <lane id=":36854116_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="691.30,596.64 685.26,598.77"/>
    </edge>
    <edge id=":36854116_w0" function="walkingarea">
        <lane id=":36854116_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="690.64,594.76 692.52,594.09 695.07,595.31 695.74,597.20 694.55,597.50 693.50,597.52 692.58,597.25 691.79,596.70 691.15,595.87"/>
    </edge>
    <edge id=":36854116_w1" function="walkingarea">
        <lane id=":36854116_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="697.86,603.24 698.53,605.12 697.10,607.75 695.19,608.35 694.93,607.17 694.96,606.12 695.26,605.20 695.85,604.41 696.72,603.76"/>
    </edge>
    <edge id=":36854116_w2" function="walkingarea">
        <lane id=":36854116_w2_0" index="0" allow="pedestrian" speed="1.00" length="8.84" width="4.00" shape="687.88,606.47 689.09,610.29 687.18,610.89 682.71,597.54 684.60,596.88 685.93,600.65"/>
    </edge>
    <edge id=":36854120_0" function="internal">
        <lane id=":36854120_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="756.42,666.84 757.34,665.74 757.50,664.85 756.89,664.20 755.51,663.77"/>
    </edge>
    <edge id=":378917495_0" function="internal">
        <lane id=":378917495_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.93" shape="792.26,358.11 789.93,359.89"/>
    </edge>
    <edge id=":378917495_1" function="internal">
        <lane id=":378917495_1_0" index="0" allow="rail_urban" speed="20.84" length="2.93" shape="792.26,358.11 789.93,359.89"/>
    </edge>
    <edge id=":378917495_2" function="internal">
        <lane id=":378917495_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="792.26,358.11 791.75,359.46 791.89,360.35 792.68,360.76 794.12,360.71"/>
    </edge>
    <edge id=":378917495_3" function="internal">
        <lane id=":378917495_3_0" index="0" allow="rail_urban" speed="20.84" length="2.93" shape="792.26,358.11 789.93,359.89"/>
    </edge>
    <edge id=":378917495_4" function="internal">
        <lane id=":378917495_4_0" index="0" allow="rail_urban" speed="27.78" length="2.74" shape="794.12,360.71 791.95,362.38"/>
    </edge>
    <edge id=":378917495_5" function="internal">
        <lane id=":378917495_5_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="794.12,360.71 794.12,360.71"/>
    </edge>
    <edge id=":378917495_6" function="internal">
        <lane id=":378917495_6_0" index="0" disallow="pedestrian" speed="13.89" length="2.74" shape="791.95,362.38 794.12,360.71"/>
    </edge>
    <edge id=":378917495_7" function="internal">
        <lane id=":378917495_7_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="791.95,362.38 791.95,362.38"/>
    </edge>
    <edge id=":378917495_8" function="internal">
        <lane id=":378917495_8_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="791.95,362.38 792.37,361.00"/>
    </edge>
    <edge id=":378917495_9" function="internal">
        <lane id=":378917495_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="792.37,361.00 792.18,360.12 791.37,359.76 789.93,359.89"/>
    </edge>
    <edge id=":378917495_w0" function="walkingarea">
        <lane id=":378917495_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.07" width="2.00" shape="788.92,358.65 787.67,357.09 790.16,355.19 791.32,356.81"/>
    </edge>
    <edge id=":378917495_w1" function="walkingarea">
        <lane id=":378917495_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.59" width="2.00" shape="795.06,362.01 796.23,363.64 794.21,365.17 792.95,363.62"/>
    </edge>
    <edge id=":381910193_w0" function="walkingarea">
        <lane id=":381910193_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="513.50,859.93 514.50,862.97 512.50,856.89 513.50,859.93"/>
    </edge>
    <edge id=":429587898_0" function="internal">
        <lane id=":429587898_0_0" index="0" allow="delivery" speed="5.03" length="5.07" shape="662.99,962.62 661.61,962.85 660.49,962.58 659.65,961.81 659.08,960.55"/>
    </edge>
    <edge id=":429587898_1" function="internal">
        <lane id=":429587898_1_0" index="0" allow="delivery" speed="5.56" length="10.36" shape="662.99,962.62 660.42,963.85 658.89,965.60 658.41,967.88 658.99,970.68"/>
    </edge>
    <edge id=":429587898_2" function="internal">
        <lane id=":429587898_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="662.99,962.62 662.09,963.74 661.94,964.62 662.57,965.27 663.95,965.67"/>
    </edge>
    <edge id=":429587898_3" function="internal">
        <lane id=":429587898_3_0" index="0" allow="delivery" speed="5.00" length="5.05" shape="662.00,969.60 661.72,968.24 661.95,967.13 662.69,966.27 663.95,965.67"/>
    </edge>
    <edge id=":429587898_4" function="internal">
        <lane id=":429587898_4_0" index="0" allow="delivery" speed="5.56" length="9.50" shape="662.00,969.60 659.08,960.55"/>
    </edge>
    <edge id=":429587898_5" function="internal">
        <lane id=":429587898_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="662.00,969.60 660.84,968.74 659.95,968.63 659.33,969.28 658.99,970.68"/>
    </edge>
    <edge id=":429587898_6" function="internal">
        <lane id=":429587898_6_0" index="0" allow="delivery" speed="5.56" length="9.71" shape="656.01,961.43 658.99,970.68"/>
    </edge>
    <edge id=":429587898_7" function="internal">
        <lane id=":429587898_7_0" index="0" allow="delivery" speed="5.56" length="10.33" shape="656.01,961.43 657.17,964.01 658.88,965.58 661.14,966.13 663.95,965.67"/>
    </edge>
    <edge id=":429587898_8" function="internal">
        <lane id=":429587898_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="656.01,961.43 657.10,962.37 657.98,962.53 658.64,961.93 659.08,960.55"/>
    </edge>
    <edge id=":429587899_0" function="internal">
        <lane id=":429587899_0_0" index="0" allow="delivery" speed="5.56" length="9.23" shape="659.07,820.98 650.37,824.06"/>
    </edge>
    <edge id=":429587899_1" function="internal">
        <lane id=":429587899_1_0" index="0" allow="delivery" speed="5.56" length="10.08" shape="659.07,820.98 656.66,822.30 655.23,824.08 654.78,826.32 655.31,829.03"/>
    </edge>
    <edge id=":429587899_2" function="internal">
        <lane id=":429587899_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="659.07,820.98 658.23,822.15 658.13,823.04 658.78,823.65 660.19,823.98"/>
    </edge>
    <edge id=":429587899_3" function="internal">
        <lane id=":429587899_3_0" index="0" allow="delivery" speed="5.08" length="5.01" shape="658.34,827.99 658.07,826.64 658.29,825.52 659.00,824.63 660.19,823.98"/>
    </edge>
    <edge id=":429587899_4" function="internal">
        <lane id=":429587899_4_0" index="0" allow="delivery" speed="5.56" length="10.11" shape="658.34,827.99 657.07,825.53 655.32,824.05 653.09,823.56 650.37,824.06"/>
    </edge>
    <edge id=":429587899_5" function="internal">
        <lane id=":429587899_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="658.34,827.99 657.19,827.12 656.30,827.00 655.68,827.64 655.31,829.03"/>
    </edge>
    <edge id=":429587899_6" function="internal">
        <lane id=":429587899_6_0" index="0" allow="delivery" speed="5.05" length="4.99" shape="651.38,827.10 652.72,826.85 653.83,827.09 654.69,827.82 655.31,829.03"/>
    </edge>
    <edge id=":429587899_7" function="internal">
        <lane id=":429587899_7_0" index="0" allow="delivery" speed="5.56" length="9.34" shape="651.38,827.10 660.19,823.98"/>
    </edge>
    <edge id=":429587899_8" function="internal">
        <lane id=":429587899_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="651.38,827.10 652.26,825.96 652.39,825.07 651.76,824.44 650.37,824.06"/>
    </edge>
    <edge id=":429587900_0" function="internal">
        <lane id=":429587900_0_0" index="0" allow="delivery" speed="5.56" length="9.91" shape="686.39,961.56 685.55,958.74 684.93,956.82 684.21,954.94 683.10,952.22"/>
    </edge>
    <edge id=":429587900_1" function="internal">
        <lane id=":429587900_1_0" index="0" allow="delivery" speed="5.56" length="10.42" shape="686.39,961.56 685.19,958.94 683.45,957.39 681.17,956.89 678.35,957.44"/>
    </edge>
    <edge id=":429587900_2" function="internal">
        <lane id=":429587900_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="686.39,961.56 685.28,960.63 684.40,960.47 683.75,961.08 683.32,962.46"/>
    </edge>
    <edge id=":429587900_3" function="internal">
        <lane id=":429587900_3_0" index="0" allow="delivery" speed="4.99" length="5.07" shape="679.40,960.46 680.78,960.19 681.89,960.43 682.74,961.19 683.32,962.46"/>
    </edge>
    <edge id=":429587900_4" function="internal">
        <lane id=":429587900_4_0" index="0" allow="delivery" speed="5.56" length="10.43" shape="679.40,960.46 681.96,959.13 683.43,957.32 683.81,955.01 683.10,952.22"/>
    </edge>
    <edge id=":429587900_5" function="internal">
        <lane id=":429587900_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="679.40,960.46 680.27,959.31 680.38,958.42 679.74,957.80 678.35,957.44"/>
    </edge>
    <edge id=":429587900_6" function="internal">
        <lane id=":429587900_6_0" index="0" allow="delivery" speed="4.98" length="5.07" shape="680.14,953.44 680.48,954.79 680.30,955.91 679.59,956.80 678.35,957.44"/>
    </edge>
    <edge id=":429587900_7" function="internal">
        <lane id=":429587900_7_0" index="0" allow="delivery" speed="5.56" length="9.57" shape="680.14,953.44 681.22,956.07 681.91,957.89 682.51,959.74 683.32,962.46"/>
    </edge>
    <edge id=":429587900_8" function="internal">
        <lane id=":429587900_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="680.14,953.44 681.34,954.24 682.23,954.31 682.82,953.63 683.10,952.22"/>
    </edge>
    <edge id=":429587901_w0" function="walkingarea">
        <lane id=":429587901_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.47" width="3.20" shape="680.24,932.93 683.44,932.86 680.40,933.85 680.33,933.66 680.29,933.52 680.27,933.40 680.25,933.28 680.24,933.13"/>
    </edge>
    <edge id=":429587901_w1" function="walkingarea">
        <lane id=":429587901_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.40" width="3.20" shape="680.40,933.85 677.35,934.83 677.23,934.46 677.15,934.17 677.10,933.93 677.07,933.69 677.05,933.39 677.04,933.00 680.24,932.93 680.24,933.13 680.25,933.28 680.27,933.40 680.29,933.52 680.33,933.66"/>
    </edge>
    <edge id=":429587902_w0" function="walkingarea">
        <lane id=":429587902_w0_0" index="0" allow="pedestrian" speed="1.00" length="7.96" width="3.20" shape="674.50,927.82 673.42,924.80 682.85,921.60 683.81,924.65 684.77,927.70 683.41,931.69 680.22,931.76 679.99,930.18 679.43,928.93 678.55,928.05 677.42,927.55 676.05,927.46"/>
    </edge>
    <edge id=":429587902_w1" function="walkingarea">
        <lane id=":429587902_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.35" width="3.20" shape="680.22,931.76 677.02,931.83 675.57,930.83 674.50,927.82 676.05,927.46 677.42,927.55 678.55,928.05 679.43,928.93 679.99,930.18"/>
    </edge>
    <edge id=":429587903_w0" function="walkingarea">
        <lane id=":429587903_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.12" width="3.20" shape="739.68,901.77 742.64,900.55 744.71,901.66 745.75,904.69 746.78,907.72 740.48,909.99 739.30,907.02 740.25,906.46 740.71,905.76 740.78,904.94 740.57,903.99 740.17,902.93"/>
    </edge>
    <edge id=":429587903_w1" function="walkingarea">
        <lane id=":429587903_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.19" width="3.20" shape="739.30,907.02 738.12,904.04 736.72,902.99 739.68,901.77 740.17,902.93 740.57,903.99 740.78,904.94 740.71,905.76 740.25,906.46"/>
    </edge>
    <edge id=":429587906_w0" function="walkingarea">
        <lane id=":429587906_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.08" width="3.20" shape="681.67,937.77 684.71,936.79 685.05,937.92 685.23,938.82 685.23,939.59 685.04,940.33 684.65,941.16 684.03,942.18 681.33,940.47 681.63,939.96 681.83,939.55 681.93,939.17 681.93,938.79 681.84,938.34"/>
    </edge>
    <edge id=":429587906_w1" function="walkingarea">
        <lane id=":429587906_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.36" width="3.20" shape="681.33,940.47 678.62,938.76 681.67,937.77 681.84,938.34 681.93,938.79 681.93,939.17 681.83,939.55 681.63,939.96"/>
    </edge>
    <edge id=":429587907_0" function="internal">
        <lane id=":429587907_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="684.98,968.14 686.09,969.07 686.97,969.23 687.63,968.62 688.06,967.24"/>
    </edge>
    <edge id=":429587908_0" function="internal">
        <lane id=":429587908_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="680.53,945.99 679.33,945.19 678.44,945.12 677.85,945.80 677.57,947.21"/>
    </edge>
    <edge id=":429587921_0" function="internal">
        <lane id=":429587921_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="665.22,927.68 666.37,928.55 667.26,928.67 667.88,928.03 668.25,926.63"/>
    </edge>
    <edge id=":429587940_0" function="internal">
        <lane id=":429587940_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="669.71,870.71 670.86,871.59 671.74,871.70 672.37,871.06 672.73,869.67"/>
    </edge>
    <edge id=":43242031_0" function="internal">
        <lane id=":43242031_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.79" shape="1055.18,390.18 1054.48,392.24 1052.80,394.11 1050.13,395.80 1046.48,397.29"/>
    </edge>
    <edge id=":43242031_1" function="internal">
        <lane id=":43242031_1_0" index="0" disallow="pedestrian" speed="8.33" length="15.20" shape="1055.18,390.18 1054.01,405.33"/>
    </edge>
    <edge id=":43242031_2" function="internal">
        <lane id=":43242031_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1055.18,390.18 1055.86,391.45 1056.62,391.92 1057.45,391.60 1058.36,390.48"/>
    </edge>
    <edge id=":43242031_3" function="internal">
        <lane id=":43242031_3_0" index="0" disallow="pedestrian" speed="8.33" length="15.11" shape="1057.20,405.55 1058.36,390.48"/>
    </edge>
    <edge id=":43242031_4" function="internal">
        <lane id=":43242031_4_0" index="0" disallow="pedestrian" speed="7.79" length="17.39" shape="1057.20,405.55 1056.84,400.47 1054.93,397.41 1051.48,396.35 1046.48,397.29"/>
    </edge>
    <edge id=":43242031_5" function="internal">
        <lane id=":43242031_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1057.20,405.55 1056.48,404.29 1055.71,403.84 1054.88,404.19 1054.01,405.33"/>
    </edge>
    <edge id=":43242031_6" function="internal">
        <lane id=":43242031_6_0" index="0" disallow="pedestrian" speed="6.21" length="10.55" shape="1047.50,400.32 1050.53,399.75 1052.63,400.39 1053.79,402.25 1054.01,405.33"/>
    </edge>
    <edge id=":43242031_7" function="internal">
        <lane id=":43242031_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.46" shape="1047.50,400.32 1052.03,398.41 1055.34,396.13 1057.46,393.49 1058.36,390.48"/>
    </edge>
    <edge id=":43242031_8" function="internal">
        <lane id=":43242031_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1047.50,400.32 1048.38,399.18 1048.51,398.29 1047.87,397.66 1046.48,397.29"/>
    </edge>
    <edge id=":43242031_c0" function="crossing" crossingEdges="-33070760#1 33070760#1">
        <lane id=":43242031_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1059.77,392.63 1053.39,392.02"/>
    </edge>
    <edge id=":43242031_c1" function="crossing" crossingEdges="33070760#2 -33070760#2">
        <lane id=":43242031_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1052.54,403.23 1058.93,403.66"/>
    </edge>
    <edge id=":43242031_c2" function="crossing" crossingEdges="5724308#0 -5724308#0">
        <lane id=":43242031_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1047.87,395.13 1049.91,401.20"/>
    </edge>
    <edge id=":43242031_w0" function="walkingarea">
        <lane id=":43242031_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.76" width="4.00" shape="1045.97,395.77 1045.33,393.88 1051.59,389.84 1053.58,390.03 1053.29,391.10 1052.60,392.13 1051.52,393.11 1050.06,394.04 1048.21,394.93"/>
    </edge>
    <edge id=":43242031_w1" function="walkingarea">
        <lane id=":43242031_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.46" width="4.00" shape="1059.58,394.62 1059.95,390.63 1061.95,390.82 1060.79,405.79 1058.79,405.65 1059.06,401.66"/>
    </edge>
    <edge id=":43242031_w2" function="walkingarea">
        <lane id=":43242031_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="1052.41,405.22 1050.41,405.09 1048.65,403.73 1048.01,401.84 1049.45,401.49 1050.61,401.50 1051.48,401.89 1052.07,402.63 1052.38,403.74"/>
    </edge>
    <edge id=":43242035_0" function="internal">
        <lane id=":43242035_0_0" index="0" disallow="pedestrian" speed="6.50" length="9.05" shape="871.40,457.09 868.96,457.57 866.96,457.15 865.39,455.84 864.26,453.63"/>
    </edge>
    <edge id=":43242035_1" function="internal">
        <lane id=":43242035_1_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="871.40,457.09 870.53,458.24 870.42,459.13 871.06,459.75 872.45,460.11"/>
    </edge>
    <edge id=":43242035_2" function="internal">
        <lane id=":43242035_2_0" index="0" disallow="pedestrian" speed="6.51" length="4.77" shape="869.02,467.26 868.53,464.83 868.94,462.83 869.10,462.63"/>
    </edge>
    <edge id=":43242035_3" function="internal">
        <lane id=":43242035_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.45" shape="869.02,467.26 864.26,453.63"/>
        <lane id=":43242035_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.45" shape="866.01,468.33 861.24,454.67"/>
    </edge>
    <edge id=":43242035_5" function="internal">
        <lane id=":43242035_5_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="869.10,462.63 870.25,461.25 872.45,460.11"/>
    </edge>
    <edge id=":43242035_c0" function="crossing" crossingEdges="-5724308#2 5724308#2">
        <lane id=":43242035_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="871.10,462.28 868.98,456.24"/>
    </edge>
    <edge id=":43242035_w0" function="walkingarea">
        <lane id=":43242035_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.53" width="4.00" shape="865.78,453.11 867.67,452.46 870.21,453.69 870.87,455.58 869.67,455.88 868.62,455.89 867.70,455.62 866.92,455.07 866.28,454.23"/>
    </edge>
    <edge id=":43242035_w1" function="walkingarea">
        <lane id=":43242035_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.54" width="4.00" shape="872.98,461.62 873.64,463.51 872.41,466.06 870.53,466.72 870.23,465.53 870.21,464.48 870.47,463.56 871.02,462.78 871.86,462.13"/>
    </edge>
    <edge id=":43242043_0" function="internal">
        <lane id=":43242043_0_0" index="0" disallow="pedestrian" speed="6.58" length="9.31" shape="849.81,467.17 852.37,466.67 854.45,467.07 856.06,468.39 857.20,470.62"/>
    </edge>
    <edge id=":43242043_1" function="internal">
        <lane id=":43242043_1_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="849.81,467.17 850.71,466.04 850.85,465.16 850.22,464.52 848.84,464.12"/>
    </edge>
    <edge id=":43242043_2" function="internal">
        <lane id=":43242043_2_0" index="0" disallow="pedestrian" speed="6.49" length="4.90" shape="852.30,456.94 852.84,459.37 852.44,461.38 852.21,461.65"/>
    </edge>
    <edge id=":43242043_3" function="internal">
        <lane id=":43242043_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.59" shape="852.30,456.94 857.20,470.62"/>
        <lane id=":43242043_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.59" shape="855.29,455.80 860.23,469.60"/>
    </edge>
    <edge id=":43242043_5" function="internal">
        <lane id=":43242043_5_0" index="0" disallow="pedestrian" speed="6.49" length="4.26" shape="852.21,461.65 851.10,462.97 848.84,464.12"/>
    </edge>
    <edge id=":43242043_c0" function="crossing" crossingEdges="5724307 -5724307">
        <lane id=":43242043_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="850.21,461.96 852.23,468.03"/>
    </edge>
    <edge id=":43242043_w0" function="walkingarea">
        <lane id=":43242043_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.68" width="4.00" shape="855.68,471.13 853.79,471.77 850.93,470.59 850.28,468.70 851.61,468.36 852.73,468.34 853.70,468.60 854.51,469.15 855.17,470.00"/>
    </edge>
    <edge id=":43242043_w1" function="walkingarea">
        <lane id=":43242043_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.50" width="4.00" shape="848.37,462.59 847.72,460.70 848.93,458.21 850.80,457.50 851.13,458.69 851.16,459.74 850.89,460.66 850.33,461.44 849.47,462.10"/>
    </edge>
    <edge id=":436828486_w0" function="walkingarea">
        <lane id=":436828486_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.48" width="3.20" shape="738.12,910.84 735.20,912.16 733.65,912.35 732.70,909.30 731.74,906.25 737.93,904.12 739.12,907.09 738.36,907.49 737.88,907.99 737.64,908.57 737.62,909.24 737.79,910.00"/>
    </edge>
    <edge id=":436828486_w1" function="walkingarea">
        <lane id=":436828486_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.61" width="3.20" shape="739.12,907.09 740.30,910.06 741.03,909.52 738.12,910.84 737.79,910.00 737.62,909.24 737.64,908.57 737.88,907.99 738.36,907.49"/>
    </edge>
    <edge id=":436828502_0" function="internal">
        <lane id=":436828502_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.40" shape="790.27,899.96 787.32,891.03"/>
    </edge>
    <edge id=":436828502_1" function="internal">
        <lane id=":436828502_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.40" shape="784.28,892.04 787.23,900.96"/>
    </edge>
    <edge id=":436828502_c0" function="crossing" crossingEdges="-38167738#1 38167738#1">
        <lane id=":436828502_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="785.08,899.56 791.16,897.56"/>
    </edge>
    <edge id=":436828502_w0" function="walkingarea">
        <lane id=":436828502_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.37" width="4.00" shape="788.84,890.53 790.74,889.90 793.69,898.83 791.79,899.46 790.53,895.66"/>
    </edge>
    <edge id=":436828502_w1" function="walkingarea">
        <lane id=":436828502_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="785.71,901.46 783.81,902.09 781.92,901.15 780.89,898.12 782.15,897.85 783.17,897.95 784.00,898.39 784.67,899.15 785.23,900.18"/>
    </edge>
    <edge id=":436828502_w2" function="walkingarea">
        <lane id=":436828502_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.02" width="3.20" shape="780.89,898.12 779.86,895.09 780.86,893.16 782.76,892.54 783.14,893.86 783.31,895.02 783.22,896.02 782.82,896.87 782.06,897.57"/>
    </edge>
    <edge id=":436828505_w0" function="walkingarea">
        <lane id=":436828505_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.19" width="3.20" shape="774.95,900.14 775.98,903.17 770.15,905.14 769.15,902.10 768.16,899.06 766.44,899.66 769.45,898.57 769.14,897.71 772.14,896.62 773.92,897.11 774.95,900.14"/>
    </edge>
    <edge id=":436828507_w0" function="walkingarea">
        <lane id=":436828507_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.84" width="3.20" shape="739.13,908.54 740.12,911.58 738.20,911.02 741.12,909.70 740.12,911.58 741.12,914.63 735.29,912.35 738.20,911.02"/>
    </edge>
    <edge id=":437327480_w0" function="walkingarea">
        <lane id=":437327480_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.76" width="3.20" shape="740.31,911.52 739.32,908.48 747.01,905.97 748.00,909.01 748.99,912.05 748.03,914.56 744.91,915.27 744.54,913.92 744.05,912.81 743.42,911.96 742.61,911.44 741.59,911.28"/>
    </edge>
    <edge id=":437327480_w1" function="walkingarea">
        <lane id=":437327480_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.62" width="3.20" shape="744.91,915.27 741.79,915.98 741.31,914.56 740.31,911.52 741.59,911.28 742.61,911.44 743.42,911.96 744.05,912.81 744.54,913.92"/>
    </edge>
    <edge id=":440696681_w0" function="walkingarea">
        <lane id=":440696681_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="728.41,851.97 729.39,855.02 730.37,858.07"/>
    </edge>
    <edge id=":440696682_0" function="internal">
        <lane id=":440696682_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.28" shape="772.27,846.72 769.36,837.91"/>
    </edge>
    <edge id=":440696682_1" function="internal">
        <lane id=":440696682_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.34" shape="766.31,838.89 769.24,847.75"/>
    </edge>
    <edge id=":440696682_c0" function="crossing" crossingEdges="-38167738#3 38167738#3">
        <lane id=":440696682_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="767.08,846.38 773.14,844.31"/>
    </edge>
    <edge id=":440696682_w0" function="walkingarea">
        <lane id=":440696682_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.26" width="4.00" shape="770.88,837.42 772.78,836.81 775.68,845.55 773.78,846.20 772.49,842.41"/>
    </edge>
    <edge id=":440696682_w1" function="walkingarea">
        <lane id=":440696682_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.40" width="4.00" shape="767.73,848.27 765.84,848.92 763.70,847.98 762.80,844.91 764.09,844.67 765.14,844.78 765.98,845.22 766.66,845.96 767.23,846.98"/>
    </edge>
    <edge id=":440696682_w2" function="walkingarea">
        <lane id=":440696682_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.98" width="3.20" shape="762.80,844.91 761.90,841.84 762.88,839.99 764.79,839.38 765.15,840.70 765.30,841.87 765.19,842.88 764.77,843.73 763.99,844.41"/>
    </edge>
    <edge id=":440696683_0" function="internal">
        <lane id=":440696683_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.51" shape="759.53,707.44 768.35,703.93"/>
        <lane id=":440696683_0_1" index="1" disallow="pedestrian" speed="13.89" length="9.51" shape="758.33,704.47 767.19,700.95"/>
    </edge>
    <edge id=":440696683_w0" function="walkingarea">
        <lane id=":440696683_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.81" width="3.20" shape="768.93,705.43 769.65,707.29 768.84,709.88 765.77,710.77 762.69,711.65 760.89,710.78 760.14,708.92"/>
    </edge>
    <edge id=":440765481_0" function="internal">
        <lane id=":440765481_0_0" index="0" allow="delivery" speed="5.56" length="6.09" shape="855.70,929.27 854.76,930.18 853.52,930.60 851.98,930.51 850.14,929.93"/>
    </edge>
    <edge id=":440765481_1" function="internal">
        <lane id=":440765481_1_0" index="0" allow="delivery" speed="5.56" length="9.65" shape="855.70,929.27 850.05,937.10"/>
    </edge>
    <edge id=":440765481_2" function="internal">
        <lane id=":440765481_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="855.70,929.27 855.69,930.71 856.12,931.50 857.01,931.61 858.35,931.07"/>
    </edge>
    <edge id=":440765481_3" function="internal">
        <lane id=":440765481_3_0" index="0" allow="delivery" speed="5.56" length="9.80" shape="852.61,939.02 858.35,931.07"/>
    </edge>
    <edge id=":440765481_4" function="internal">
        <lane id=":440765481_4_0" index="0" allow="delivery" speed="5.56" length="11.50" shape="852.61,939.02 854.19,936.15 854.30,933.68 852.95,931.61 850.14,929.93"/>
    </edge>
    <edge id=":440765481_5" function="internal">
        <lane id=":440765481_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="852.61,939.02 852.69,937.58 852.29,936.78 851.41,936.62 850.05,937.10"/>
    </edge>
    <edge id=":440765481_6" function="internal">
        <lane id=":440765481_6_0" index="0" allow="delivery" speed="4.82" length="5.33" shape="848.91,932.88 850.21,933.66 850.84,934.62 850.78,935.77 850.05,937.10"/>
    </edge>
    <edge id=":440765481_7" function="internal">
        <lane id=":440765481_7_0" index="0" allow="delivery" speed="5.56" length="10.51" shape="848.91,932.88 851.89,933.77 854.46,933.76 856.61,932.86 858.35,931.07"/>
    </edge>
    <edge id=":440765481_8" function="internal">
        <lane id=":440765481_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="848.91,932.88 850.32,932.61 851.00,932.02 850.94,931.13 850.14,929.93"/>
    </edge>
    <edge id=":440765482_0" function="internal">
        <lane id=":440765482_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="822.35,933.82 821.33,934.84 821.09,935.70 821.64,936.41 822.97,936.96"/>
    </edge>
    <edge id=":442839521_w0" function="walkingarea">
        <lane id=":442839521_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.39" width="3.20" shape="767.09,732.63 768.30,735.60 771.26,733.51 769.59,730.78 767.52,728.38 770.59,727.49 773.67,726.60 769.82,730.64 768.15,727.91 765.89,729.67 767.09,732.63"/>
    </edge>
    <edge id=":442839527_0" function="internal">
        <lane id=":442839527_0_0" index="0" allow="delivery" speed="5.06" length="4.98" shape="777.78,750.16 776.44,750.44 775.33,750.23 774.45,749.53 773.79,748.33"/>
    </edge>
    <edge id=":442839527_1" function="internal">
        <lane id=":442839527_1_0" index="0" allow="delivery" speed="5.56" length="9.35" shape="777.78,750.16 769.04,753.48"/>
    </edge>
    <edge id=":442839527_2" function="internal">
        <lane id=":442839527_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="777.78,750.16 776.92,751.33 776.82,752.21 777.46,752.83 778.86,753.17"/>
    </edge>
    <edge id=":442839527_3" function="internal">
        <lane id=":442839527_3_0" index="0" allow="delivery" speed="5.56" length="9.25" shape="770.22,756.46 778.86,753.17"/>
    </edge>
    <edge id=":442839527_4" function="internal">
        <lane id=":442839527_4_0" index="0" allow="delivery" speed="5.56" length="10.09" shape="770.22,756.46 772.61,755.09 774.01,753.27 774.40,751.02 773.79,748.33"/>
    </edge>
    <edge id=":442839527_5" function="internal">
        <lane id=":442839527_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="770.22,756.46 771.04,755.27 771.11,754.38 770.45,753.78 769.04,753.48"/>
    </edge>
    <edge id=":442839527_6" function="internal">
        <lane id=":442839527_6_0" index="0" allow="delivery" speed="5.06" length="4.98" shape="770.80,749.47 771.10,750.80 770.91,751.91 770.22,752.81 769.04,753.48"/>
    </edge>
    <edge id=":442839527_7" function="internal">
        <lane id=":442839527_7_0" index="0" allow="delivery" speed="5.56" length="10.08" shape="770.80,749.47 772.13,751.88 773.92,753.31 776.17,753.74 778.86,753.17"/>
    </edge>
    <edge id=":442839527_8" function="internal">
        <lane id=":442839527_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="770.80,749.47 771.97,750.31 772.86,750.40 773.47,749.74 773.79,748.33"/>
    </edge>
    <edge id=":442839529_0" function="internal">
        <lane id=":442839529_0_0" index="0" allow="delivery" speed="5.02" length="5.02" shape="763.11,755.84 761.77,756.16 760.65,755.98 759.76,755.28 759.10,754.06"/>
    </edge>
    <edge id=":442839529_1" function="internal">
        <lane id=":442839529_1_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="763.11,755.84 754.27,759.19"/>
    </edge>
    <edge id=":442839529_2" function="internal">
        <lane id=":442839529_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="763.11,755.84 762.29,757.03 762.21,757.92 762.88,758.51 764.29,758.81"/>
    </edge>
    <edge id=":442839529_3" function="internal">
        <lane id=":442839529_3_0" index="0" allow="delivery" speed="5.56" length="9.56" shape="755.35,762.20 764.29,758.81"/>
    </edge>
    <edge id=":442839529_4" function="internal">
        <lane id=":442839529_4_0" index="0" allow="delivery" speed="5.56" length="10.25" shape="755.35,762.20 757.83,760.88 759.28,759.09 759.70,756.82 759.10,754.06"/>
    </edge>
    <edge id=":442839529_5" function="internal">
        <lane id=":442839529_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="755.35,762.20 756.21,761.04 756.31,760.15 755.67,759.53 754.27,759.19"/>
    </edge>
    <edge id=":442839529_6" function="internal">
        <lane id=":442839529_6_0" index="0" allow="delivery" speed="5.03" length="5.04" shape="756.10,755.18 756.40,756.54 756.19,757.66 755.48,758.54 754.27,759.19"/>
    </edge>
    <edge id=":442839529_7" function="internal">
        <lane id=":442839529_7_0" index="0" allow="delivery" speed="5.56" length="10.26" shape="756.10,755.18 757.45,757.66 759.27,759.09 761.55,759.47 764.29,758.81"/>
    </edge>
    <edge id=":442839529_8" function="internal">
        <lane id=":442839529_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="756.10,755.18 757.27,756.03 758.16,756.12 758.77,755.47 759.10,754.06"/>
    </edge>
    <edge id=":442839558_0" function="internal">
        <lane id=":442839558_0_0" index="0" allow="delivery" speed="5.56" length="12.09" shape="770.16,738.77 765.64,727.55"/>
    </edge>
    <edge id=":442839558_1" function="internal">
        <lane id=":442839558_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="770.16,738.77 768.98,737.94 768.09,737.85 767.49,738.51 767.16,739.91"/>
    </edge>
    <edge id=":442839558_2" function="internal">
        <lane id=":442839558_2_0" index="0" allow="delivery" speed="5.56" length="11.75" shape="762.79,729.01 767.16,739.91"/>
    </edge>
    <edge id=":442839558_3" function="internal">
        <lane id=":442839558_3_0" index="0" allow="delivery" speed="3.65" length="4.68" shape="762.79,729.01 764.05,729.72 764.94,729.71 765.47,728.99 765.64,727.55"/>
    </edge>
    <edge id=":442839558_w1" function="walkingarea">
        <lane id=":442839558_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.89" width="3.20" shape="769.42,730.88 771.09,733.62 772.37,730.52 771.91,733.69 771.00,733.44 770.16,733.02 769.50,732.48 769.12,731.88 769.13,731.28"/>
    </edge>
    <edge id=":442839576_w0" function="walkingarea">
        <lane id=":442839576_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="771.65,736.88 772.11,733.71 772.57,730.55"/>
    </edge>
    <edge id=":445067630_w0" function="walkingarea">
        <lane id=":445067630_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1421.72,892.73 1421.95,889.54 1421.49,895.92 1421.72,892.73"/>
    </edge>
    <edge id=":445100348_0" function="internal">
        <lane id=":445100348_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1283.42,970.24 1284.48,971.22 1285.35,971.41 1286.04,970.83 1286.52,969.48"/>
    </edge>
    <edge id=":445100348_w0" function="walkingarea">
        <lane id=":445100348_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1288.08,969.09 1290.02,968.61 1281.86,970.63 1279.92,971.11"/>
    </edge>
    <edge id=":450519041_w0" function="walkingarea">
        <lane id=":450519041_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.31" width="3.20" shape="732.42,854.05 731.44,851.00 731.75,850.90 732.70,853.96"/>
    </edge>
    <edge id=":450519041_w1" function="walkingarea">
        <lane id=":450519041_w1_0" index="0" allow="pedestrian" speed="1.00" length="0.28" width="3.20" shape="732.70,853.96 733.66,857.01 733.40,857.09 732.42,854.05"/>
    </edge>
    <edge id=":467011002_0" function="internal">
        <lane id=":467011002_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.44" shape="1042.25,657.15 1041.91,666.58"/>
    </edge>
    <edge id=":467011002_1" function="internal">
        <lane id=":467011002_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.46" shape="1045.11,666.71 1045.45,657.25"/>
    </edge>
    <edge id=":467011002_c0" function="crossing" crossingEdges="8034799#6 -8034799#6">
        <lane id=":467011002_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1046.99,659.31 1040.59,659.09"/>
    </edge>
    <edge id=":467011002_w0" function="walkingarea">
        <lane id=":467011002_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.43" width="4.00" shape="1040.31,666.52 1038.31,666.44 1036.87,665.01 1036.73,661.81 1036.59,658.62 1038.66,657.03 1040.66,657.09 1040.52,661.09"/>
    </edge>
    <edge id=":467011002_w1" function="walkingarea">
        <lane id=":467011002_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.42" width="4.00" shape="1046.92,661.30 1047.05,657.31 1049.05,657.37 1048.70,666.85 1046.70,666.77"/>
    </edge>
    <edge id=":467011004_0" function="internal">
        <lane id=":467011004_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.44" shape="944.32,675.39 941.24,666.44"/>
        <lane id=":467011004_0_1" index="1" disallow="pedestrian" speed="13.89" length="9.44" shape="941.29,676.41 938.23,667.50"/>
    </edge>
    <edge id=":467011004_w0" function="walkingarea">
        <lane id=":467011004_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.95" width="3.20" shape="942.75,665.90 944.64,665.24 947.86,666.27 948.30,669.44 948.74,672.61 947.73,674.24 945.84,674.88"/>
    </edge>
    <edge id=":467106195_0" function="internal">
        <lane id=":467106195_0_0" index="0" allow="delivery" speed="5.56" length="8.81" shape="1164.36,465.92 1164.45,457.11"/>
    </edge>
    <edge id=":467106195_1" function="internal">
        <lane id=":467106195_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1164.36,465.92 1163.61,464.69 1162.83,464.26 1162.02,464.62 1161.17,465.79"/>
    </edge>
    <edge id=":467106195_2" function="internal">
        <lane id=":467106195_2_0" index="0" allow="delivery" speed="5.56" length="7.65" shape="1161.00,458.24 1161.46,459.30 1161.48,461.65 1161.30,464.19 1161.17,465.79"/>
    </edge>
    <edge id=":467106195_3" function="internal">
        <lane id=":467106195_3_0" index="0" allow="delivery" speed="5.05" length="5.30" shape="1161.00,458.24 1162.29,459.25 1163.29,459.40 1164.01,458.69 1164.45,457.11"/>
    </edge>
    <edge id=":467106195_w0" function="walkingarea">
        <lane id=":467106195_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1167.58,458.10 1167.55,461.30 1167.53,464.50"/>
    </edge>
    <edge id=":480440288_0" function="internal">
        <lane id=":480440288_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.95" shape="596.32,515.57 593.96,517.35"/>
    </edge>
    <edge id=":480440288_1" function="internal">
        <lane id=":480440288_1_0" index="0" allow="rail_urban" speed="20.84" length="2.95" shape="596.32,515.57 593.96,517.35"/>
    </edge>
    <edge id=":480440288_2" function="internal">
        <lane id=":480440288_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="596.32,515.57 595.86,516.94 596.02,517.82 596.83,518.21 598.27,518.11"/>
    </edge>
    <edge id=":480440288_3" function="internal">
        <lane id=":480440288_3_0" index="0" allow="rail_urban" speed="20.84" length="2.95" shape="596.32,515.57 593.96,517.35"/>
    </edge>
    <edge id=":480440288_4" function="internal">
        <lane id=":480440288_4_0" index="0" allow="rail_urban" speed="27.78" length="3.01" shape="598.27,518.11 595.86,519.92"/>
    </edge>
    <edge id=":480440288_5" function="internal">
        <lane id=":480440288_5_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="598.27,518.11 598.27,518.11"/>
    </edge>
    <edge id=":480440288_6" function="internal">
        <lane id=":480440288_6_0" index="0" disallow="pedestrian" speed="13.89" length="3.01" shape="595.86,519.92 598.27,518.11"/>
    </edge>
    <edge id=":480440288_7" function="internal">
        <lane id=":480440288_7_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="595.86,519.92 595.86,519.92"/>
    </edge>
    <edge id=":480440288_8" function="internal">
        <lane id=":480440288_8_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="595.86,519.92 596.35,518.57"/>
    </edge>
    <edge id=":480440288_9" function="internal">
        <lane id=":480440288_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="596.35,518.57 596.20,517.69 595.40,517.28 593.96,517.35"/>
    </edge>
    <edge id=":480440288_w0" function="walkingarea">
        <lane id=":480440288_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.91" width="2.00" shape="593.01,516.06 591.82,514.45 594.13,512.71 595.35,514.30"/>
    </edge>
    <edge id=":480440288_w1" function="walkingarea">
        <lane id=":480440288_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.06" width="2.00" shape="599.24,519.38 600.46,520.97 597.99,522.82 596.81,521.21"/>
    </edge>
    <edge id=":48999923_0" function="internal">
        <lane id=":48999923_0_0" index="0" allow="rail_electric" speed="83.33" length="2.91" shape="1205.68,955.86 1208.44,954.92"/>
    </edge>
    <edge id=":513585702_w0" function="walkingarea">
        <lane id=":513585702_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1344.00,553.38 1344.44,550.21 1343.56,556.55 1344.00,553.38"/>
    </edge>
    <edge id=":53251264_0" function="internal">
        <lane id=":53251264_0_0" index="0" disallow="pedestrian" speed="5.36" length="5.94" shape="945.65,991.79 944.85,993.21 943.78,994.02 942.46,994.21 940.88,993.79"/>
    </edge>
    <edge id=":53251264_1" function="internal">
        <lane id=":53251264_1_0" index="0" disallow="pedestrian" speed="7.10" length="11.22" shape="939.63,996.73 942.61,997.53 945.10,997.17 947.11,995.64 948.63,992.95"/>
    </edge>
    <edge id=":53251264_c0" function="crossing" crossingEdges="108892340#0 -108892340#0">
        <lane id=":53251264_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="949.40,995.40 943.44,993.07"/>
    </edge>
    <edge id=":53251264_w0" function="walkingarea">
        <lane id=":53251264_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.98" width="4.00" shape="941.51,992.32 942.30,990.48 944.16,991.21 943.88,991.77 943.53,992.18 943.13,992.45 942.65,992.55 942.11,992.51"/>
    </edge>
    <edge id=":53251264_w1" function="walkingarea">
        <lane id=":53251264_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.05" width="4.00" shape="950.12,993.54 951.99,994.26 950.50,997.31 948.73,999.51 946.65,1000.86 944.23,1001.39 941.43,1001.12 938.21,1000.04 939.00,998.20 941.52,999.02 943.78,999.20 945.76,998.74 947.49,997.64 948.94,995.91"/>
    </edge>
    <edge id=":560140373_0" function="internal">
        <lane id=":560140373_0_0" index="0" allow="delivery" speed="5.65" length="6.81" shape="1210.43,642.35 1210.55,640.08 1211.12,638.48 1212.11,637.52 1213.54,637.23"/>
    </edge>
    <edge id=":560140373_1" function="internal">
        <lane id=":560140373_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1210.43,642.35 1209.59,641.18 1208.77,640.81 1207.99,641.23 1207.23,642.46"/>
    </edge>
    <edge id=":560140373_2" function="internal">
        <lane id=":560140373_2_0" index="0" allow="delivery" speed="5.90" length="2.71" shape="1204.17,637.00 1205.44,637.37 1206.37,638.41"/>
    </edge>
    <edge id=":560140373_3" function="internal">
        <lane id=":560140373_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.36" shape="1204.17,637.00 1213.54,637.23"/>
        <lane id=":560140373_3_1" index="1" disallow="pedestrian" speed="13.89" length="9.36" shape="1204.27,633.80 1213.60,634.03"/>
    </edge>
    <edge id=":560140373_5" function="internal">
        <lane id=":560140373_5_0" index="0" allow="delivery" speed="5.90" length="4.17" shape="1206.37,638.41 1206.97,640.10 1207.23,642.46"/>
    </edge>
    <edge id=":560140373_c0" function="crossing" crossingEdges="44068783 -44068783">
        <lane id=":560140373_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1205.56,640.52 1211.96,640.30"/>
    </edge>
    <edge id=":560140373_w0" function="walkingarea">
        <lane id=":560140373_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.61" width="4.00" shape="1213.51,638.83 1213.47,640.82 1212.03,642.29 1212.03,641.23 1212.14,640.35 1212.34,639.68 1212.63,639.20 1213.02,638.91"/>
    </edge>
    <edge id=":560140373_w1" function="walkingarea">
        <lane id=":560140373_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.73" width="4.00" shape="1205.63,642.52 1204.07,640.60 1204.12,638.60 1204.55,638.72 1204.90,639.05 1205.19,639.60 1205.40,640.36 1205.55,641.33"/>
    </edge>
    <edge id=":560140375_0" function="internal">
        <lane id=":560140375_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1174.01,764.54 1172.97,765.54 1172.72,766.39 1173.25,767.11 1174.57,767.68"/>
    </edge>
    <edge id=":564631546_0" function="internal">
        <lane id=":564631546_0_0" index="0" allow="delivery" speed="5.75" length="2.59" shape="958.44,959.16 957.65,960.28 956.53,960.76"/>
    </edge>
    <edge id=":564631546_1" function="internal">
        <lane id=":564631546_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.37" shape="958.44,959.16 955.00,967.88"/>
    </edge>
    <edge id=":564631546_7" function="internal">
        <lane id=":564631546_7_0" index="0" allow="delivery" speed="5.75" length="4.15" shape="956.53,960.76 956.39,960.82 954.67,960.77 952.48,960.15"/>
    </edge>
    <edge id=":564631546_2" function="internal">
        <lane id=":564631546_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.35" shape="957.98,969.04 961.41,960.35"/>
    </edge>
    <edge id=":564631546_3" function="internal">
        <lane id=":564631546_3_0" index="0" allow="delivery" speed="7.34" length="2.97" shape="957.98,969.04 958.51,966.26 958.46,966.13"/>
    </edge>
    <edge id=":564631546_8" function="internal">
        <lane id=":564631546_8_0" index="0" allow="delivery" speed="7.34" length="8.91" shape="958.46,966.13 957.77,963.85 955.76,961.82 952.48,960.15"/>
    </edge>
    <edge id=":564631546_4" function="internal">
        <lane id=":564631546_4_0" index="0" allow="delivery" speed="5.69" length="6.72" shape="951.35,963.15 953.38,964.12 954.66,965.23 955.20,966.49 955.00,967.88"/>
    </edge>
    <edge id=":564631546_5" function="internal">
        <lane id=":564631546_5_0" index="0" allow="delivery" speed="7.39" length="11.79" shape="951.35,963.15 954.90,964.07 957.75,963.91 959.93,962.67 961.41,960.35"/>
    </edge>
    <edge id=":564631546_6" function="internal">
        <lane id=":564631546_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="951.35,963.15 952.76,962.82 953.42,962.21 953.32,961.32 952.48,960.15"/>
    </edge>
    <edge id=":564631546_c0" function="crossing" crossingEdges="108892340#1 -108892340#1">
        <lane id=":564631546_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="962.16,962.80 956.21,960.43"/>
    </edge>
    <edge id=":564631546_c1" function="crossing" crossingEdges="-108892340#0 108892340#0">
        <lane id=":564631546_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="954.24,965.43 960.20,967.76"/>
    </edge>
    <edge id=":564631546_c2" function="crossing" crossingEdges="44419041 -44419041">
        <lane id=":564631546_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="954.92,959.36 952.66,965.35"/>
    </edge>
    <edge id=":564631546_w0" function="walkingarea">
        <lane id=":564631546_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.84" width="4.00" shape="953.05,958.66 955.10,957.83 956.96,958.57 956.70,958.95 956.28,959.18 955.71,959.27 954.98,959.21 954.09,959.01"/>
    </edge>
    <edge id=":564631546_w1" function="walkingarea">
        <lane id=":564631546_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.66" width="4.00" shape="961.42,964.66 962.90,960.94 964.76,961.68 961.33,970.36 959.47,969.63 960.92,965.90"/>
    </edge>
    <edge id=":564631546_w2" function="walkingarea">
        <lane id=":564631546_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="953.51,967.30 951.64,966.57 950.79,964.64 951.77,965.06 952.54,965.49 953.10,965.92 953.45,966.37 953.59,966.83"/>
    </edge>
    <edge id=":564631547_0" function="internal">
        <lane id=":564631547_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="893.96,938.03 892.55,938.36 891.89,938.96 891.98,939.85 892.82,941.03"/>
    </edge>
    <edge id=":59824154_0" function="internal">
        <lane id=":59824154_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="777.69,369.80 775.36,371.69"/>
    </edge>
    <edge id=":59824154_1" function="internal">
        <lane id=":59824154_1_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="777.69,369.80 775.36,371.69"/>
    </edge>
    <edge id=":59824154_2" function="internal">
        <lane id=":59824154_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="777.69,369.80 777.26,371.18 777.45,372.05 778.27,372.42 779.70,372.29"/>
    </edge>
    <edge id=":59824154_3" function="internal">
        <lane id=":59824154_3_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="777.69,369.80 775.36,371.69"/>
    </edge>
    <edge id=":59824154_4" function="internal">
        <lane id=":59824154_4_0" index="0" allow="rail_urban" speed="27.78" length="3.00" shape="779.70,372.29 777.37,374.18"/>
    </edge>
    <edge id=":59824154_5" function="internal">
        <lane id=":59824154_5_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="779.70,372.29 779.70,372.29"/>
    </edge>
    <edge id=":59824154_6" function="internal">
        <lane id=":59824154_6_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="777.37,374.18 779.70,372.29"/>
    </edge>
    <edge id=":59824154_7" function="internal">
        <lane id=":59824154_7_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="777.37,374.18 777.37,374.18"/>
    </edge>
    <edge id=":59824154_8" function="internal">
        <lane id=":59824154_8_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="777.37,374.18 777.80,372.80"/>
    </edge>
    <edge id=":59824154_9" function="internal">
        <lane id=":59824154_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="777.80,372.80 777.61,371.93 776.79,371.56 775.36,371.69"/>
    </edge>
    <edge id=":59824154_w0" function="walkingarea">
        <lane id=":59824154_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.00" width="2.00" shape="774.35,370.45 773.09,368.90 775.42,367.00 776.68,368.56"/>
    </edge>
    <edge id=":59824154_w1" function="walkingarea">
        <lane id=":59824154_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.00" width="2.00" shape="780.71,373.53 781.97,375.09 779.64,376.97 778.38,375.42"/>
    </edge>
    <edge id=":59824195_0" function="internal">
        <lane id=":59824195_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.70" shape="569.26,535.55 567.03,537.09"/>
    </edge>
    <edge id=":59824195_1" function="internal">
        <lane id=":59824195_1_0" index="0" allow="rail_urban" speed="20.84" length="2.70" shape="569.26,535.55 567.03,537.09"/>
    </edge>
    <edge id=":59824195_2" function="internal">
        <lane id=":59824195_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="569.26,535.55 568.77,536.91 568.92,537.79 569.72,538.19 571.16,538.13"/>
    </edge>
    <edge id=":59824195_3" function="internal">
        <lane id=":59824195_3_0" index="0" allow="rail_urban" speed="20.84" length="2.70" shape="569.26,535.55 567.03,537.09"/>
    </edge>
    <edge id=":59824195_4" function="internal">
        <lane id=":59824195_4_0" index="0" allow="rail_urban" speed="27.78" length="2.90" shape="571.16,538.13 568.77,539.77"/>
    </edge>
    <edge id=":59824195_5" function="internal">
        <lane id=":59824195_5_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="571.16,538.13 571.16,538.13"/>
    </edge>
    <edge id=":59824195_6" function="internal">
        <lane id=":59824195_6_0" index="0" disallow="pedestrian" speed="13.89" length="2.90" shape="568.77,539.77 571.16,538.13"/>
    </edge>
    <edge id=":59824195_7" function="internal">
        <lane id=":59824195_7_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="568.77,539.77 568.77,539.77"/>
    </edge>
    <edge id=":59824195_8" function="internal">
        <lane id=":59824195_8_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="568.77,539.77 569.34,538.45"/>
    </edge>
    <edge id=":59824195_9" function="internal">
        <lane id=":59824195_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="569.34,538.45 569.25,537.56 568.48,537.11 567.03,537.09"/>
    </edge>
    <edge id=":59824195_w0" function="walkingarea">
        <lane id=":59824195_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.54" width="2.00" shape="566.17,535.74 565.08,534.06 567.12,532.65 568.31,534.26"/>
    </edge>
    <edge id=":59824195_w1" function="walkingarea">
        <lane id=":59824195_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.07" width="2.00" shape="572.11,539.41 573.29,541.02 570.72,542.80 569.64,541.12"/>
    </edge>
    <edge id=":602783338_w0" function="walkingarea">
        <lane id=":602783338_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="760.06,681.87 763.17,681.14 766.28,680.41"/>
    </edge>
    <edge id=":62004677_0" function="internal">
        <lane id=":62004677_0_0" index="0" disallow="pedestrian" speed="8.33" length="12.20" shape="929.12,525.13 941.25,523.90"/>
    </edge>
    <edge id=":62004677_1" function="internal">
        <lane id=":62004677_1_0" index="0" disallow="pedestrian" speed="6.64" length="8.58" shape="935.34,518.95 936.07,521.23 937.29,522.81 939.02,523.70 941.25,523.90"/>
    </edge>
    <edge id=":62004677_c0" function="crossing" crossingEdges="7745711#0">
        <lane id=":62004677_c0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="930.89,523.29 931.31,526.46"/>
    </edge>
    <edge id=":62004677_w0" function="walkingarea">
        <lane id=":62004677_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.12" width="4.00" shape="941.35,525.50 941.47,527.49 929.58,528.70 929.32,526.72 933.29,526.20"/>
    </edge>
    <edge id=":62004677_w1" function="walkingarea">
        <lane id=":62004677_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.31" width="4.00" shape="928.91,523.55 931.80,519.59 933.77,519.24 933.81,520.36 933.52,521.31 932.88,522.11 931.90,522.75 930.57,523.23"/>
    </edge>
    <edge id=":622336943_w0" function="walkingarea">
        <lane id=":622336943_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.58" width="3.20" shape="1259.05,449.74 1257.21,447.12 1259.87,448.89 1262.54,450.66 1260.88,452.36 1259.05,449.74"/>
    </edge>
    <edge id=":622336955_w0" function="walkingarea">
        <lane id=":622336955_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.98" width="3.20" shape="1252.76,428.93 1255.96,429.09 1257.55,427.43 1257.37,430.63 1257.20,433.82 1247.81,433.30 1247.98,430.11 1248.16,426.91 1249.57,428.76 1252.76,428.93"/>
    </edge>
    <edge id=":622336960_0" function="internal">
        <lane id=":622336960_0_0" index="0" allow="delivery" speed="5.56" length="6.33" shape="1226.29,427.39 1226.05,433.72"/>
    </edge>
    <edge id=":622336960_1" function="internal">
        <lane id=":622336960_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1226.29,427.39 1227.02,428.63 1227.79,429.08 1228.62,428.73 1229.49,427.58"/>
    </edge>
    <edge id=":622336960_2" function="internal">
        <lane id=":622336960_2_0" index="0" allow="delivery" speed="5.56" length="6.24" shape="1229.25,433.82 1229.49,427.58"/>
    </edge>
    <edge id=":622336960_3" function="internal">
        <lane id=":622336960_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1229.25,433.82 1228.49,432.59 1227.70,432.17 1226.89,432.54 1226.05,433.72"/>
    </edge>
    <edge id=":622336960_w0" function="walkingarea">
        <lane id=":622336960_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1232.75,426.06 1232.57,429.25 1232.39,432.45"/>
    </edge>
    <edge id=":622336968_0" function="internal">
        <lane id=":622336968_0_0" index="0" allow="delivery" speed="5.56" length="6.21" shape="1226.68,420.99 1226.30,427.19"/>
    </edge>
    <edge id=":622336968_1" function="internal">
        <lane id=":622336968_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1226.68,420.99 1227.41,422.24 1228.18,422.69 1229.00,422.34 1229.88,421.19"/>
    </edge>
    <edge id=":622336968_2" function="internal">
        <lane id=":622336968_2_0" index="0" allow="delivery" speed="5.56" length="6.20" shape="1229.50,427.38 1229.88,421.19"/>
    </edge>
    <edge id=":622336968_3" function="internal">
        <lane id=":622336968_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1229.50,427.38 1228.77,426.13 1228.00,425.69 1227.17,426.04 1226.30,427.19"/>
    </edge>
    <edge id=":622336972_w0" function="walkingarea">
        <lane id=":622336972_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.39" width="3.20" shape="1245.56,426.83 1245.75,423.64 1247.31,422.23 1250.51,422.36 1250.32,423.86 1249.90,425.05 1249.23,425.92 1248.29,426.50 1247.07,426.80"/>
    </edge>
    <edge id=":622336972_w1" function="walkingarea">
        <lane id=":622336972_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1250.51,422.36 1253.70,422.50 1251.66,423.99 1251.46,427.18 1250.53,426.94 1250.10,426.41 1250.03,425.64 1250.16,424.67 1250.37,423.56"/>
    </edge>
    <edge id=":622336972_w2" function="walkingarea">
        <lane id=":622336972_w2_0" index="0" allow="pedestrian" speed="1.00" length="5.91" width="3.20" shape="1251.46,427.18 1251.26,430.38 1245.37,430.02 1245.56,426.83"/>
    </edge>
    <edge id=":622336980_w0" function="walkingarea">
        <lane id=":622336980_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.41" width="3.20" shape="1257.75,424.35 1257.57,427.55 1257.38,430.74 1255.97,428.89 1252.77,428.73 1251.46,430.39 1251.66,427.20 1252.77,428.73 1249.58,428.56 1251.66,427.20 1251.86,424.00"/>
    </edge>
    <edge id=":622336990_0" function="internal">
        <lane id=":622336990_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.41" shape="1273.59,402.99 1264.21,402.23"/>
    </edge>
    <edge id=":622336990_1" function="internal">
        <lane id=":622336990_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="1263.95,405.42 1273.33,406.18"/>
    </edge>
    <edge id=":622336990_c0" function="crossing" crossingEdges="5088373#4 -5088373#4">
        <lane id=":622336990_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1271.20,407.61 1271.72,401.23"/>
    </edge>
    <edge id=":622336990_w0" function="walkingarea">
        <lane id=":622336990_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.37" width="4.00" shape="1264.34,400.63 1264.50,398.64 1273.88,399.40 1273.72,401.39 1269.73,401.07"/>
    </edge>
    <edge id=":622336990_w1" function="walkingarea">
        <lane id=":622336990_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.31" width="4.00" shape="1269.21,407.45 1273.20,407.77 1273.03,409.76 1271.41,411.15 1268.22,410.89 1265.03,410.62 1263.66,409.01 1263.82,407.01"/>
    </edge>
    <edge id=":622336999_0" function="internal">
        <lane id=":622336999_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="1256.64,401.62 1247.28,400.86"/>
    </edge>
    <edge id=":622336999_1" function="internal">
        <lane id=":622336999_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="1247.02,404.05 1256.39,404.81"/>
    </edge>
    <edge id=":622336999_c0" function="crossing" crossingEdges="5088373#3 -5088373#3">
        <lane id=":622336999_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1254.27,406.24 1254.78,399.86"/>
    </edge>
    <edge id=":622336999_w0" function="walkingarea">
        <lane id=":622336999_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.36" width="4.00" shape="1247.41,399.27 1247.57,397.27 1256.93,398.03 1256.77,400.02 1252.79,399.70"/>
    </edge>
    <edge id=":622336999_w1" function="walkingarea">
        <lane id=":622336999_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="1256.26,406.40 1256.10,408.40 1254.51,409.77 1251.31,409.57 1251.54,408.30 1252.03,407.39 1252.76,406.80 1253.72,406.47 1254.89,406.35"/>
    </edge>
    <edge id=":622336999_w2" function="walkingarea">
        <lane id=":622336999_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.05" width="3.20" shape="1251.31,409.57 1248.12,409.36 1246.73,407.64 1246.89,405.65 1248.25,405.81 1249.39,406.11 1250.28,406.59 1250.91,407.29 1251.26,408.27"/>
    </edge>
    <edge id=":633292230_w0" function="walkingarea">
        <lane id=":633292230_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.53" width="3.20" shape="742.78,845.81 745.82,844.78 747.80,845.97 748.70,849.04 747.21,849.35 745.97,849.34 744.93,848.98 744.08,848.28 743.37,847.22"/>
    </edge>
    <edge id=":633292230_w1" function="walkingarea">
        <lane id=":633292230_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.32" width="3.20" shape="748.70,849.04 749.60,852.11 740.71,854.81 739.75,851.75"/>
    </edge>
    <edge id=":633292230_w2" function="walkingarea">
        <lane id=":633292230_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.39" width="3.20" shape="739.75,851.75 738.80,848.70 739.75,846.83 742.78,845.81 743.15,847.28 743.18,848.53 742.86,849.59 742.19,850.47 741.16,851.19"/>
    </edge>
    <edge id=":63357043_0" function="internal">
        <lane id=":63357043_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="457.69,-0.58 456.51,-1.41 455.62,-1.49 455.02,-0.82 454.71,0.58"/>
    </edge>
    <edge id=":63357043_w0" function="walkingarea">
        <lane id=":63357043_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="453.22,1.17 451.36,1.90 461.04,-1.90 459.18,-1.17"/>
    </edge>
    <edge id=":634580663_0" function="internal">
        <lane id=":634580663_0_0" index="0" disallow="pedestrian" speed="8.33" length="6.52" shape="1207.70,507.85 1214.21,508.08"/>
    </edge>
    <edge id=":634580663_c0" function="crossing" crossingEdges="7745716#3">
        <lane id=":634580663_c0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="1209.77,506.34 1209.64,509.54"/>
    </edge>
    <edge id=":634580663_w0" function="walkingarea">
        <lane id=":634580663_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.49" width="4.00" shape="1214.18,509.68 1214.15,511.68 1207.56,511.45 1207.64,509.45 1211.63,509.62"/>
    </edge>
    <edge id=":634580663_w1" function="walkingarea">
        <lane id=":634580663_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.21" width="4.00" shape="1211.76,506.42 1207.77,506.26 1209.26,504.82 1212.46,504.81 1215.66,504.81"/>
    </edge>
    <edge id=":634580664_0" function="internal">
        <lane id=":634580664_0_0" index="0" allow="delivery" speed="5.59" length="6.97" shape="1075.84,508.99 1075.85,506.68 1076.36,505.04 1077.38,504.08 1078.90,503.80"/>
    </edge>
    <edge id=":634580664_1" function="internal">
        <lane id=":634580664_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1075.84,508.99 1074.93,507.87 1074.10,507.54 1073.34,508.01 1072.65,509.28"/>
    </edge>
    <edge id=":634580664_2" function="internal">
        <lane id=":634580664_2_0" index="0" allow="delivery" speed="6.07" length="3.05" shape="1069.41,503.59 1070.64,503.96 1071.59,505.03 1071.71,505.34"/>
    </edge>
    <edge id=":634580664_3" function="internal">
        <lane id=":634580664_3_0" index="0" disallow="pedestrian" speed="8.33" length="9.49" shape="1069.41,503.59 1078.90,503.80"/>
    </edge>
    <edge id=":634580664_4" function="internal">
        <lane id=":634580664_4_0" index="0" allow="delivery" speed="6.07" length="4.06" shape="1071.71,505.34 1072.26,506.80 1072.65,509.28"/>
    </edge>
    <edge id=":634580664_c0" function="crossing" crossingEdges="27059094 -27059094">
        <lane id=":634580664_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1070.88,507.43 1077.25,506.85"/>
    </edge>
    <edge id=":634580664_w0" function="walkingarea">
        <lane id=":634580664_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.64" width="4.00" shape="1078.85,505.40 1078.79,507.39 1077.43,508.85 1077.38,507.78 1077.45,506.91 1077.63,506.23 1077.92,505.76 1078.33,505.48"/>
    </edge>
    <edge id=":634580664_w1" function="walkingarea">
        <lane id=":634580664_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.95" width="4.00" shape="1071.06,509.42 1069.36,507.18 1069.39,505.18 1069.79,505.31 1070.15,505.66 1070.45,506.25 1070.70,507.08 1070.90,508.13"/>
    </edge>
    <edge id=":667901703_0" function="internal">
        <lane id=":667901703_0_0" index="0" allow="delivery" speed="5.56" length="9.48" shape="672.70,959.41 663.70,962.39"/>
    </edge>
    <edge id=":667901703_1" function="internal">
        <lane id=":667901703_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="672.70,959.41 671.84,960.56 671.72,961.45 672.36,962.08 673.76,962.43"/>
    </edge>
    <edge id=":667901703_2" function="internal">
        <lane id=":667901703_2_0" index="0" allow="delivery" speed="5.56" length="9.59" shape="664.66,965.45 673.76,962.43"/>
    </edge>
    <edge id=":667901703_3" function="internal">
        <lane id=":667901703_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="664.66,965.45 665.57,964.32 665.71,963.44 665.09,962.80 663.70,962.39"/>
    </edge>
    <edge id=":667901703_c0" function="crossing" crossingEdges="-36943288#0 36943288#0">
        <lane id=":667901703_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="665.13,960.27 667.05,966.38"/>
    </edge>
    <edge id=":667901703_w0" function="walkingarea">
        <lane id=":667901703_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="673.33,966.67 670.27,967.63 670.14,967.21 667.09,968.17 665.14,966.97 668.96,965.78"/>
    </edge>
    <edge id=":667901703_w1" function="walkingarea">
        <lane id=":667901703_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.24" width="4.00" shape="667.04,959.67 663.22,960.87 664.15,958.89 667.22,958.00 667.16,957.79 670.24,956.90"/>
    </edge>
    <edge id=":667901706_w0" function="walkingarea">
        <lane id=":667901706_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.58" width="3.20" shape="653.00,936.66 650.69,934.44 652.69,932.20 653.97,930.39 654.84,928.76 655.57,927.03 656.47,924.94 657.82,922.23 660.64,923.74 658.93,925.95 658.15,928.07 657.88,930.11 657.55,932.07 656.60,933.96"/>
    </edge>
    <edge id=":667901706_w1" function="walkingarea">
        <lane id=":667901706_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.17" width="3.20" shape="660.76,923.75 662.87,926.16 665.16,936.11 662.01,936.64 662.14,937.43 658.98,937.96 656.17,938.50 654.49,935.77 655.12,934.29 656.50,932.38 657.43,930.65 658.23,928.83 659.19,926.62"/>
    </edge>
    <edge id=":667901708_0" function="internal">
        <lane id=":667901708_0_0" index="0" allow="delivery" speed="5.56" length="9.78" shape="668.02,925.97 664.99,916.67"/>
    </edge>
    <edge id=":667901708_1" function="internal">
        <lane id=":667901708_1_0" index="0" allow="delivery" speed="3.65" length="1.44" shape="668.02,925.97 666.87,925.10"/>
    </edge>
    <edge id=":667901708_4" function="internal">
        <lane id=":667901708_4_0" index="0" allow="delivery" speed="3.65" length="3.23" shape="666.87,925.10 665.98,924.98 665.36,925.62 664.99,927.01"/>
    </edge>
    <edge id=":667901708_2" function="internal">
        <lane id=":667901708_2_0" index="0" allow="delivery" speed="5.56" length="9.94" shape="661.92,917.56 664.99,927.01"/>
    </edge>
    <edge id=":667901708_3" function="internal">
        <lane id=":667901708_3_0" index="0" allow="delivery" speed="3.65" length="1.44" shape="661.92,917.56 663.02,918.49"/>
    </edge>
    <edge id=":667901708_5" function="internal">
        <lane id=":667901708_5_0" index="0" allow="delivery" speed="3.65" length="3.23" shape="663.02,918.49 663.90,918.65 664.55,918.04 664.99,916.67"/>
    </edge>
    <edge id=":667901709_0" function="internal">
        <lane id=":667901709_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.29" shape="682.77,989.76 674.01,992.84"/>
    </edge>
    <edge id=":667901709_1" function="internal">
        <lane id=":667901709_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.19" shape="675.11,995.84 683.79,992.79"/>
    </edge>
    <edge id=":667901709_c0" function="crossing" crossingEdges="7782975#2 -7782975#2">
        <lane id=":667901709_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="682.40,994.94 680.37,988.87"/>
    </edge>
    <edge id=":667901709_w0" function="walkingarea">
        <lane id=":667901709_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.34" width="4.00" shape="673.45,991.34 672.76,989.46 673.62,987.54 676.60,986.38 679.59,985.21 681.64,986.34 682.27,988.24 678.47,989.51"/>
    </edge>
    <edge id=":667901709_w1" function="walkingarea">
        <lane id=":667901709_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.19" width="4.00" shape="680.50,995.58 684.29,994.31 684.93,996.21 676.35,999.22 675.66,997.34"/>
    </edge>
    <edge id=":70936994_0" function="internal">
        <lane id=":70936994_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.33" shape="923.46,438.87 914.64,441.93"/>
    </edge>
    <edge id=":70936994_1" function="internal">
        <lane id=":70936994_1_0" index="0" disallow="pedestrian" speed="7.41" length="10.65" shape="923.46,438.87 922.48,439.82 922.03,441.83 922.09,444.89 922.68,449.01"/>
    </edge>
    <edge id=":70936994_2" function="internal">
        <lane id=":70936994_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="923.46,438.87 922.58,440.01 922.46,440.90 923.09,441.53 924.49,441.90"/>
    </edge>
    <edge id=":70936994_3" function="internal">
        <lane id=":70936994_3_0" index="0" disallow="pedestrian" speed="6.35" length="9.58" shape="915.70,444.95 918.34,444.43 920.38,444.94 921.83,446.46 922.68,449.01"/>
    </edge>
    <edge id=":70936994_4" function="internal">
        <lane id=":70936994_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.30" shape="915.70,444.95 924.49,441.90"/>
    </edge>
    <edge id=":70936994_5" function="internal">
        <lane id=":70936994_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="915.70,444.95 916.57,443.80 916.68,442.91 916.04,442.29 914.64,441.93"/>
    </edge>
    <edge id=":70936994_c0" function="crossing" crossingEdges="-5724308#1 5724308#1">
        <lane id=":70936994_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="923.11,444.06 921.05,438.00"/>
    </edge>
    <edge id=":70936994_c1" function="crossing" crossingEdges="9363503#0">
        <lane id=":70936994_c1_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="920.75,447.33 923.89,446.76"/>
    </edge>
    <edge id=":70936994_c2" function="crossing" crossingEdges="5724308#2 -5724308#2">
        <lane id=":70936994_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="916.00,439.76 918.12,445.80"/>
    </edge>
    <edge id=":70936994_w0" function="walkingarea">
        <lane id=":70936994_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.67" width="4.00" shape="917.89,439.10 914.11,440.42 913.45,438.53 922.30,435.46 922.94,437.36 919.15,438.64"/>
    </edge>
    <edge id=":70936994_w1" function="walkingarea">
        <lane id=":70936994_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.61" width="4.00" shape="925.00,443.42 925.64,445.31 924.25,448.73 924.03,447.26 923.95,446.02 924.01,445.02 924.20,444.25 924.53,443.72"/>
    </edge>
    <edge id=":70936994_w2" function="walkingarea">
        <lane id=":70936994_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.33" width="4.00" shape="921.10,449.30 919.13,449.66 916.89,448.35 916.23,446.46 917.50,446.14 918.59,446.14 919.50,446.45 920.22,447.08 920.75,448.03"/>
    </edge>
    <edge id=":721437426_w0" function="walkingarea">
        <lane id=":721437426_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.62" width="3.20" shape="1328.10,889.46 1328.36,892.65 1328.62,895.84 1317.35,900.20 1316.08,897.27 1314.80,894.33 1314.72,893.40 1315.45,890.28 1316.17,887.16"/>
    </edge>
    <edge id=":765703076_0" function="internal">
        <lane id=":765703076_0_0" index="0" allow="rail_electric" speed="83.33" length="3.00" shape="861.06,1400.83 862.69,1398.32"/>
    </edge>
    <edge id=":765703090_w0" function="walkingarea">
        <lane id=":765703090_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.20" width="3.20" shape="1046.90,994.02 1049.11,996.34 1051.32,998.65 1042.48,998.65 1044.69,996.33 1046.90,994.02"/>
    </edge>
    <edge id=":806386164_w0" function="walkingarea">
        <lane id=":806386164_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1257.27,527.39 1254.07,527.30 1250.87,527.21"/>
    </edge>
    <edge id=":806390749_0" function="internal">
        <lane id=":806390749_0_0" index="0" allow="delivery" speed="5.56" length="0.10" shape="1291.56,594.18 1291.56,594.18"/>
    </edge>
    <edge id=":806390749_1" function="internal">
        <lane id=":806390749_1_0" index="0" allow="delivery" speed="5.56" length="0.10" shape="1291.52,597.38 1291.52,597.38"/>
    </edge>
    <edge id=":853135507_w0" function="walkingarea">
        <lane id=":853135507_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.40" width="3.20" shape="1249.09,533.23 1249.32,530.04 1248.53,530.19 1249.13,533.33"/>
    </edge>
    <edge id=":853135507_w1" function="walkingarea">
        <lane id=":853135507_w1_0" index="0" allow="pedestrian" speed="1.00" length="0.46" width="3.20" shape="1249.13,533.33 1249.72,536.48 1248.86,536.42 1249.09,533.23"/>
    </edge>
    <edge id=":853135513_w0" function="walkingarea">
        <lane id=":853135513_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.83" width="3.20" shape="1249.32,533.30 1248.72,530.15 1250.84,528.26 1254.04,528.35 1253.89,529.86 1253.52,531.01 1252.90,531.86 1252.01,532.49 1250.83,532.94"/>
    </edge>
    <edge id=":853135513_w1" function="walkingarea">
        <lane id=":853135513_w1_0" index="0" allow="pedestrian" speed="1.00" length="7.02" width="3.20" shape="1254.04,528.35 1257.24,528.45 1256.95,538.01 1253.75,537.91 1250.55,537.81 1249.92,536.44 1249.32,533.30 1250.83,532.94 1252.01,532.49 1252.90,531.86 1253.52,531.01 1253.89,529.86"/>
    </edge>
    <edge id=":853135516_0" function="internal">
        <lane id=":853135516_0_0" index="0" allow="delivery" speed="5.56" length="9.43" shape="1228.04,527.17 1227.76,536.60"/>
    </edge>
    <edge id=":853135516_1" function="internal">
        <lane id=":853135516_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1228.04,527.17 1228.80,528.40 1229.59,528.83 1230.40,528.45 1231.24,527.28"/>
    </edge>
    <edge id=":853135516_2" function="internal">
        <lane id=":853135516_2_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="1230.95,536.69 1231.24,527.28"/>
    </edge>
    <edge id=":853135516_3" function="internal">
        <lane id=":853135516_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1230.95,536.69 1230.19,535.47 1229.40,535.05 1228.59,535.42 1227.76,536.60"/>
    </edge>
    <edge id=":979119480_w0" function="walkingarea">
        <lane id=":979119480_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.26" width="3.20" shape="962.53,359.70 959.42,360.44 959.27,359.82 956.16,360.56"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_0" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_0_0" index="0" disallow="pedestrian" speed="9.03" length="10.86" shape="937.27,627.98 932.74,628.04 929.14,627.09 927.04,625.54"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_1" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_1_0" index="0" disallow="pedestrian" speed="13.89" length="31.48" shape="937.27,627.98 928.13,629.03 921.49,630.06 915.02,631.78 906.37,634.86"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_1_1" index="1" disallow="pedestrian" speed="13.89" length="31.48" shape="937.81,631.14 928.76,632.16 922.33,633.14 916.07,634.80 907.51,637.85"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_3" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_3_0" index="0" disallow="pedestrian" speed="10.59" length="16.61" shape="937.81,631.14 931.60,634.37 926.79,641.12 926.40,642.38"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_4" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_4_0" index="0" disallow="pedestrian" speed="5.88" length="12.08" shape="937.81,631.14 934.34,634.42 933.48,637.25 935.23,639.64 936.50,640.20"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_20" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_20_0" index="0" disallow="pedestrian" speed="9.03" length="4.17" shape="927.04,625.54 926.47,625.12 924.72,622.14"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_21" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_21_0" index="0" disallow="pedestrian" speed="10.59" length="14.48" shape="926.40,642.38 924.29,649.22 924.95,656.51"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_22" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_22_0" index="0" disallow="pedestrian" speed="5.88" length="3.39" shape="936.50,640.20 939.59,641.58"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_5" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_5_0" index="0" disallow="pedestrian" speed="6.38" length="5.47" shape="936.10,651.89 935.54,649.15 936.03,647.05 936.40,646.69"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_6" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_6_0" index="0" disallow="pedestrian" speed="13.89" length="31.92" shape="936.10,651.89 924.72,622.14"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_6_1" index="1" disallow="pedestrian" speed="13.89" length="31.92" shape="933.14,653.11 921.72,623.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_8" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_8_0" index="0" disallow="pedestrian" speed="11.64" length="18.74" shape="933.14,653.11 929.00,646.77 922.20,641.20 920.03,640.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_9" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_9_0" index="0" disallow="pedestrian" speed="5.44" length="9.54" shape="933.14,653.11 929.82,650.89 927.35,650.72 925.73,652.59 925.61,653.17"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_23" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_23_0" index="0" disallow="pedestrian" speed="6.38" length="4.31" shape="936.40,646.69 937.56,645.58 940.13,644.74"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_24" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_24_0" index="0" disallow="pedestrian" speed="11.64" length="13.04" shape="920.03,640.24 914.46,637.78 907.51,637.85"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_25" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_25_0" index="0" disallow="pedestrian" speed="5.44" length="3.40" shape="925.61,653.17 924.95,656.51"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_10" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_10_0" index="0" disallow="pedestrian" speed="7.67" length="8.37" shape="912.74,651.62 915.53,651.23 917.99,652.12 920.06,654.20"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_11" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_11_0" index="0" disallow="pedestrian" speed="13.89" length="28.61" shape="912.74,651.62 920.69,648.91 926.22,647.32 931.85,646.16 940.13,644.74"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_11_1" index="1" disallow="pedestrian" speed="13.89" length="28.61" shape="911.61,648.62 919.73,645.86 925.37,644.23 931.13,643.03 939.59,641.58"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_13" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_13_0" index="0" disallow="pedestrian" speed="11.25" length="17.55" shape="911.61,648.62 917.16,644.60 920.96,637.96 921.60,634.99"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_14" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_14_0" index="0" disallow="pedestrian" speed="6.07" length="13.41" shape="911.61,648.62 914.62,644.40 914.95,641.19 912.58,639.01 910.85,638.61"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_26" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_26_0" index="0" disallow="pedestrian" speed="7.67" length="4.03" shape="920.06,654.20 920.15,654.29 922.00,657.73"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_27" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_27_0" index="0" disallow="pedestrian" speed="11.25" length="11.91" shape="921.60,634.99 922.61,630.31 921.72,623.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_28" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_28_0" index="0" disallow="pedestrian" speed="6.07" length="3.42" shape="910.85,638.61 907.51,637.85"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_15" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_15_0" index="0" disallow="pedestrian" speed="6.57" length="4.70" shape="909.70,627.65 910.17,630.07 909.77,632.08 909.65,632.23"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_16" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_16_0" index="0" disallow="pedestrian" speed="13.89" length="32.43" shape="909.70,627.65 922.00,657.73"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_16_1" index="1" disallow="pedestrian" speed="13.89" length="32.43" shape="912.70,626.55 924.95,656.51"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_18" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_18_0" index="0" disallow="pedestrian" speed="12.62" length="18.04" shape="912.70,626.55 916.83,632.49 923.89,637.63 925.81,638.42"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_19" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_19_0" index="0" disallow="pedestrian" speed="5.60" length="10.65" shape="912.70,626.55 916.20,629.10 918.87,629.40 920.71,627.45 920.93,626.52"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_29" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_29_0" index="0" disallow="pedestrian" speed="6.57" length="4.29" shape="909.65,632.23 908.50,633.68 906.37,634.86"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_30" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_30_0" index="0" disallow="pedestrian" speed="12.62" length="14.31" shape="925.81,638.42 932.08,640.99 939.59,641.58"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_31" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_31_0" index="0" disallow="pedestrian" speed="5.60" length="3.37" shape="920.93,626.52 921.72,623.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_c0" function="crossing" crossingEdges="166445412">
        <lane id=":cluster_104171179_28142770_28298581_28298587_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="936.01,632.96 935.10,626.62"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_c1" function="crossing" crossingEdges="30425847#0">
        <lane id=":cluster_104171179_28142770_28298581_28298587_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="938.43,646.65 937.35,640.34"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_c2" function="crossing" crossingEdges="4314834#3">
        <lane id=":cluster_104171179_28142770_28298581_28298587_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="930.96,651.76 936.94,649.47"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_c3" function="crossing" crossingEdges="23204862">
        <lane id=":cluster_104171179_28142770_28298581_28298587_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="919.75,656.49 925.67,654.05"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_c4" function="crossing" crossingEdges="166445407">
        <lane id=":cluster_104171179_28142770_28298581_28298587_c4_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="912.97,646.46 915.16,652.47"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_c5" function="crossing" crossingEdges="23207363#0">
        <lane id=":cluster_104171179_28142770_28298581_28298587_c5_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="907.68,632.65 909.95,638.64"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_c6" function="crossing" crossingEdges="166445405">
        <lane id=":cluster_104171179_28142770_28298581_28298587_c6_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="914.86,627.92 908.83,630.06"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_c7" function="crossing" crossingEdges="29136063#0">
        <lane id=":cluster_104171179_28142770_28298581_28298587_c7_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="926.91,623.46 920.91,625.67"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w0" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w0_0" index="0" allow="pedestrian" speed="1.00" length="7.23" width="4.00" shape="926.22,621.58 928.10,620.89 936.72,624.42 936.95,626.41 937.08,626.34 934.36,626.53 932.00,626.30 930.01,625.69 928.38,624.70 927.12,623.33"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w1" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="940.40,646.31 940.73,648.29 939.45,650.56 937.56,651.22 937.66,651.33 937.26,650.02 937.24,648.88 937.54,647.94 938.17,647.20 939.12,646.66"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w2" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w2_0" index="0" allow="pedestrian" speed="1.00" length="5.38" width="4.00" shape="920.52,658.34 918.67,659.11 914.00,654.99 913.34,653.10 914.71,652.84 916.05,653.02 917.31,653.66 918.47,654.76 919.54,656.32"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w3" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="905.81,633.36 905.10,631.49 906.31,628.87 908.20,628.22 908.48,629.37 908.50,630.43 908.24,631.37 907.70,632.17 906.89,632.83"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w4" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w4_0" index="0" allow="pedestrian" speed="1.00" length="7.51" width="4.00" shape="935.38,640.68 939.32,640.00 937.99,632.67 934.03,633.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w5" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w5_0" index="0" allow="pedestrian" speed="1.00" length="5.77" width="4.00" shape="924.90,652.20 926.43,655.89 931.68,653.63 930.25,649.89"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w6" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w6_0" index="0" allow="pedestrian" speed="1.00" length="8.38" width="4.00" shape="911.82,637.93 908.08,639.35 911.09,647.14 914.85,645.77"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w7" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w7_0" index="0" allow="pedestrian" speed="1.00" length="6.45" width="4.00" shape="921.59,627.54 920.22,623.79 914.20,626.04 915.53,629.81"/>
    </edge>
    <edge id=":cluster_26153648_34043448_0" function="internal">
        <lane id=":cluster_26153648_34043448_0_0" index="0" disallow="pedestrian" speed="6.40" length="9.36" shape="987.18,861.05 984.58,860.99 982.70,860.09 981.55,858.35 981.13,855.79"/>
    </edge>
    <edge id=":cluster_26153648_34043448_1" function="internal">
        <lane id=":cluster_26153648_34043448_1_0" index="0" disallow="pedestrian" speed="9.62" length="19.93" shape="987.18,861.05 980.32,862.36 975.47,864.44 972.65,867.27 971.86,870.86"/>
    </edge>
    <edge id=":cluster_26153648_34043448_2" function="internal">
        <lane id=":cluster_26153648_34043448_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="987.18,861.05 986.08,861.99 985.78,862.83 986.27,863.57 987.56,864.23"/>
    </edge>
    <edge id=":cluster_26153648_34043448_3" function="internal">
        <lane id=":cluster_26153648_34043448_3_0" index="0" disallow="pedestrian" speed="6.90" length="5.46" shape="981.51,870.34 981.82,867.94 982.94,866.13 983.69,865.63"/>
    </edge>
    <edge id=":cluster_26153648_34043448_4" function="internal">
        <lane id=":cluster_26153648_34043448_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.61" shape="981.51,870.34 981.13,855.79"/>
        <lane id=":cluster_26153648_34043448_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.61" shape="978.32,870.52 977.93,855.86"/>
    </edge>
    <edge id=":cluster_26153648_34043448_6" function="internal">
        <lane id=":cluster_26153648_34043448_6_0" index="0" disallow="pedestrian" speed="4.75" length="6.06" shape="978.32,870.52 976.57,868.18 974.91,867.46 973.75,868.12"/>
    </edge>
    <edge id=":cluster_26153648_34043448_11" function="internal">
        <lane id=":cluster_26153648_34043448_11_0" index="0" disallow="pedestrian" speed="6.90" length="4.16" shape="983.69,865.63 984.85,864.89 987.56,864.23"/>
    </edge>
    <edge id=":cluster_26153648_34043448_12" function="internal">
        <lane id=":cluster_26153648_34043448_12_0" index="0" disallow="pedestrian" speed="4.75" length="3.38" shape="973.75,868.12 973.34,868.35 971.86,870.86"/>
    </edge>
    <edge id=":cluster_26153648_34043448_7" function="internal">
        <lane id=":cluster_26153648_34043448_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.94" shape="967.79,856.07 968.66,871.04"/>
        <lane id=":cluster_26153648_34043448_7_1" index="1" disallow="pedestrian" speed="13.89" length="14.94" shape="970.99,856.00 971.86,870.86"/>
    </edge>
    <edge id=":cluster_26153648_34043448_9" function="internal">
        <lane id=":cluster_26153648_34043448_9_0" index="0" disallow="pedestrian" speed="9.43" length="8.73" shape="970.99,856.00 972.26,860.31 975.44,863.12"/>
    </edge>
    <edge id=":cluster_26153648_34043448_10" function="internal">
        <lane id=":cluster_26153648_34043448_10_0" index="0" disallow="pedestrian" speed="4.90" length="6.75" shape="970.99,856.00 972.78,858.57 974.53,859.40 976.02,858.61"/>
    </edge>
    <edge id=":cluster_26153648_34043448_13" function="internal">
        <lane id=":cluster_26153648_34043448_13_0" index="0" disallow="pedestrian" speed="9.43" length="12.28" shape="975.44,863.12 980.54,864.42 987.56,864.23"/>
    </edge>
    <edge id=":cluster_26153648_34043448_14" function="internal">
        <lane id=":cluster_26153648_34043448_14_0" index="0" disallow="pedestrian" speed="4.90" length="3.38" shape="976.02,858.61 976.25,858.49 977.93,855.86"/>
    </edge>
    <edge id=":cluster_26153648_34043448_c0" function="crossing" crossingEdges="4304448#1 -4304448#1">
        <lane id=":cluster_26153648_34043448_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="985.76,866.05 985.00,859.70"/>
    </edge>
    <edge id=":cluster_26153648_34043448_c1" function="crossing" crossingEdges="4314834#0">
        <lane id=":cluster_26153648_34043448_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="976.65,868.57 983.05,868.29"/>
    </edge>
    <edge id=":cluster_26153648_34043448_c2" function="crossing" crossingEdges="206498903">
        <lane id=":cluster_26153648_34043448_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="966.96,869.13 973.35,868.78"/>
    </edge>
    <edge id=":cluster_26153648_34043448_c3" function="crossing" crossingEdges="23204862">
        <lane id=":cluster_26153648_34043448_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="972.71,857.90 966.32,858.16"/>
    </edge>
    <edge id=":cluster_26153648_34043448_c4" function="crossing" crossingEdges="4314834#1">
        <lane id=":cluster_26153648_34043448_c4_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="982.77,857.75 976.37,857.89"/>
    </edge>
    <edge id=":cluster_26153648_34043448_w0" function="walkingarea">
        <lane id=":cluster_26153648_34043448_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.32" width="4.00" shape="982.73,855.75 984.73,855.71 986.75,857.48 986.99,859.46 985.71,859.50 984.66,859.27 983.84,858.78 983.24,858.03 982.87,857.02"/>
    </edge>
    <edge id=":cluster_26153648_34043448_w1" function="walkingarea">
        <lane id=":cluster_26153648_34043448_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.75" width="4.00" shape="987.74,865.82 987.98,867.80 985.11,870.17 983.11,870.24 983.21,869.08 983.57,868.06 984.21,867.22 985.11,866.57 986.29,866.10"/>
    </edge>
    <edge id=":cluster_26153648_34043448_w2" function="walkingarea">
        <lane id=":cluster_26153648_34043448_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.46" width="4.00" shape="966.85,867.13 967.06,871.12 965.07,871.23 964.19,856.19 966.19,856.07 966.23,856.17 966.40,860.16"/>
    </edge>
    <edge id=":cluster_26153648_34043448_w3" function="walkingarea">
        <lane id=":cluster_26153648_34043448_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.31" width="4.00" shape="973.24,866.78 973.45,870.78 976.74,870.57 976.57,866.57"/>
    </edge>
    <edge id=":cluster_26153648_34043448_w4" function="walkingarea">
        <lane id=":cluster_26153648_34043448_w4_0" index="0" allow="pedestrian" speed="1.00" length="3.66" width="4.00" shape="976.41,859.89 976.33,855.89 972.63,855.90 972.79,859.90"/>
    </edge>
    <edge id=":cluster_26153656_34673725_0" function="internal">
        <lane id=":cluster_26153656_34673725_0_0" index="0" disallow="pedestrian" speed="6.89" length="9.88" shape="1043.56,614.07 1043.09,616.50 1041.83,618.26 1039.76,619.35 1036.89,619.76"/>
    </edge>
    <edge id=":cluster_26153656_34673725_1" function="internal">
        <lane id=":cluster_26153656_34673725_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.64" shape="1043.56,614.07 1042.84,639.70"/>
    </edge>
    <edge id=":cluster_26153656_34673725_2" function="internal">
        <lane id=":cluster_26153656_34673725_2_0" index="0" disallow="pedestrian" speed="9.30" length="19.75" shape="1043.56,614.07 1044.21,619.28 1046.12,624.68 1048.90,628.92 1052.16,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_3" function="internal">
        <lane id=":cluster_26153656_34673725_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1043.56,614.07 1044.33,615.29 1045.12,615.71 1045.93,615.33 1046.76,614.15"/>
    </edge>
    <edge id=":cluster_26153656_34673725_4" function="internal">
        <lane id=":cluster_26153656_34673725_4_0" index="0" disallow="pedestrian" speed="6.58" length="4.77" shape="1052.27,619.94 1049.81,619.47 1048.07,618.35 1047.97,618.18"/>
    </edge>
    <edge id=":cluster_26153656_34673725_5" function="internal">
        <lane id=":cluster_26153656_34673725_5_0" index="0" disallow="pedestrian" speed="13.89" length="15.33" shape="1052.27,619.94 1036.89,619.76"/>
        <lane id=":cluster_26153656_34673725_5_1" index="1" disallow="pedestrian" speed="13.89" length="15.33" shape="1052.24,623.14 1036.96,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_7" function="internal">
        <lane id=":cluster_26153656_34673725_7_0" index="0" disallow="pedestrian" speed="9.36" length="9.03" shape="1052.24,623.14 1048.94,624.74 1045.96,628.96 1045.89,629.14"/>
    </edge>
    <edge id=":cluster_26153656_34673725_8" function="internal">
        <lane id=":cluster_26153656_34673725_8_0" index="0" disallow="pedestrian" speed="5.07" length="7.59" shape="1052.24,623.14 1049.40,624.99 1048.44,626.86 1049.36,628.75"/>
    </edge>
    <edge id=":cluster_26153656_34673725_18" function="internal">
        <lane id=":cluster_26153656_34673725_18_0" index="0" disallow="pedestrian" speed="6.58" length="4.29" shape="1047.97,618.18 1047.05,616.57 1046.76,614.15"/>
    </edge>
    <edge id=":cluster_26153656_34673725_19" function="internal">
        <lane id=":cluster_26153656_34673725_19_0" index="0" disallow="pedestrian" speed="9.36" length="11.05" shape="1045.89,629.14 1043.78,634.40 1042.84,639.70"/>
    </edge>
    <edge id=":cluster_26153656_34673725_20" function="internal">
        <lane id=":cluster_26153656_34673725_20_0" index="0" disallow="pedestrian" speed="5.07" length="3.39" shape="1049.36,628.75 1052.16,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_9" function="internal">
        <lane id=":cluster_26153656_34673725_9_0" index="0" disallow="pedestrian" speed="6.76" length="9.66" shape="1046.04,639.80 1046.49,637.18 1047.66,635.31 1049.54,634.21 1052.13,633.86"/>
    </edge>
    <edge id=":cluster_26153656_34673725_10" function="internal">
        <lane id=":cluster_26153656_34673725_10_0" index="0" disallow="pedestrian" speed="8.33" length="25.67" shape="1046.04,639.80 1046.76,614.15"/>
    </edge>
    <edge id=":cluster_26153656_34673725_11" function="internal">
        <lane id=":cluster_26153656_34673725_11_0" index="0" disallow="pedestrian" speed="9.29" length="20.33" shape="1046.04,639.80 1045.39,634.47 1043.39,628.95 1040.44,624.65 1036.96,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_12" function="internal">
        <lane id=":cluster_26153656_34673725_12_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1046.04,639.80 1045.28,638.58 1044.49,638.15 1043.68,638.52 1042.84,639.70"/>
    </edge>
    <edge id=":cluster_26153656_34673725_13" function="internal">
        <lane id=":cluster_26153656_34673725_13_0" index="0" disallow="pedestrian" speed="6.42" length="4.95" shape="1037.22,634.05 1039.75,634.32 1041.53,635.36 1041.70,635.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_14" function="internal">
        <lane id=":cluster_26153656_34673725_14_0" index="0" disallow="pedestrian" speed="13.89" length="14.96" shape="1037.22,634.05 1052.13,633.86"/>
        <lane id=":cluster_26153656_34673725_14_1" index="1" disallow="pedestrian" speed="13.89" length="14.96" shape="1037.15,630.85 1052.16,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_16" function="internal">
        <lane id=":cluster_26153656_34673725_16_0" index="0" disallow="pedestrian" speed="9.68" length="9.30" shape="1037.15,630.85 1040.57,629.07 1043.62,624.84 1043.71,624.64"/>
    </edge>
    <edge id=":cluster_26153656_34673725_17" function="internal">
        <lane id=":cluster_26153656_34673725_17_0" index="0" disallow="pedestrian" speed="5.15" length="8.08" shape="1037.15,630.85 1040.06,628.81 1041.00,626.81 1039.97,624.86 1039.87,624.80"/>
    </edge>
    <edge id=":cluster_26153656_34673725_21" function="internal">
        <lane id=":cluster_26153656_34673725_21_0" index="0" disallow="pedestrian" speed="6.42" length="4.28" shape="1041.70,635.66 1042.56,637.15 1042.84,639.70"/>
    </edge>
    <edge id=":cluster_26153656_34673725_22" function="internal">
        <lane id=":cluster_26153656_34673725_22_0" index="0" disallow="pedestrian" speed="9.68" length="10.99" shape="1043.71,624.64 1045.84,619.44 1046.76,614.15"/>
    </edge>
    <edge id=":cluster_26153656_34673725_23" function="internal">
        <lane id=":cluster_26153656_34673725_23_0" index="0" disallow="pedestrian" speed="5.15" length="3.44" shape="1039.87,624.80 1036.96,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c0" function="crossing" crossingEdges="-25363135#2 25363135#2">
        <lane id=":cluster_26153656_34673725_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1048.31,616.18 1041.91,616.03"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c1" function="crossing" crossingEdges="23209601#2">
        <lane id=":cluster_26153656_34673725_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1050.16,624.64 1050.36,618.24"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c2" function="crossing" crossingEdges="30425847#1">
        <lane id=":cluster_26153656_34673725_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1050.11,635.44 1050.18,629.04"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c3" function="crossing" crossingEdges="-8034799#6 8034799#6">
        <lane id=":cluster_26153656_34673725_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1041.31,637.64 1047.70,637.86"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c4" function="crossing" crossingEdges="30425847#0">
        <lane id=":cluster_26153656_34673725_c4_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1039.09,629.18 1039.28,635.58"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c5" function="crossing" crossingEdges="23209601#3">
        <lane id=":cluster_26153656_34673725_c5_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="1038.85,618.11 1039.00,624.51"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w0" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.87" width="4.00" shape="1036.85,618.16 1036.80,616.16 1039.96,613.98 1041.96,614.03 1041.79,615.26 1041.35,616.27 1040.64,617.07 1039.65,617.65 1038.39,618.01"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w1" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.31" width="4.00" shape="1048.36,614.18 1050.36,614.23 1052.35,616.34 1052.25,618.33 1052.35,618.30 1051.11,618.17 1050.09,617.79 1049.31,617.20 1048.76,616.40 1048.44,615.40"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w2" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.68" width="4.00" shape="1052.11,635.46 1052.09,637.46 1049.63,639.92 1047.64,639.86 1047.80,638.50 1048.20,637.39 1048.83,636.53 1049.69,635.93 1050.79,635.57"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w3" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.31" width="4.00" shape="1041.24,639.64 1039.24,639.58 1037.32,637.65 1037.25,635.65 1038.53,635.72 1039.54,636.03 1040.32,636.57 1040.86,637.36 1041.17,638.38"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w4" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w4_0" index="0" allow="pedestrian" speed="1.00" length="4.40" width="4.00" shape="1048.18,629.02 1052.18,629.06 1052.16,624.70 1048.16,624.58"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w5" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w5_0" index="0" allow="pedestrian" speed="1.00" length="4.67" width="4.00" shape="1041.00,624.46 1037.00,624.56 1037.09,629.24 1041.09,629.12"/>
    </edge>
    <edge id=":cluster_269964112_269964114_0" function="internal">
        <lane id=":cluster_269964112_269964114_0_0" index="0" disallow="pedestrian" speed="6.44" length="4.96" shape="730.66,703.05 728.18,703.65 726.14,703.29 725.88,703.08"/>
    </edge>
    <edge id=":cluster_269964112_269964114_1" function="internal">
        <lane id=":cluster_269964112_269964114_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.31" shape="730.66,703.05 715.58,709.31"/>
        <lane id=":cluster_269964112_269964114_1_1" index="1" disallow="pedestrian" speed="13.89" length="16.31" shape="731.87,706.01 716.83,712.26"/>
    </edge>
    <edge id=":cluster_269964112_269964114_3" function="internal">
        <lane id=":cluster_269964112_269964114_3_0" index="0" disallow="pedestrian" speed="9.88" length="10.35" shape="731.87,706.01 729.16,709.02 727.76,714.35 727.74,715.14"/>
    </edge>
    <edge id=":cluster_269964112_269964114_4" function="internal">
        <lane id=":cluster_269964112_269964114_4_0" index="0" disallow="pedestrian" speed="5.31" length="9.05" shape="731.87,706.01 729.71,709.19 729.52,711.56 731.31,713.13 731.74,713.22"/>
    </edge>
    <edge id=":cluster_269964112_269964114_18" function="internal">
        <lane id=":cluster_269964112_269964114_18_0" index="0" disallow="pedestrian" speed="6.44" length="4.29" shape="725.88,703.08 724.55,701.97 723.41,699.69"/>
    </edge>
    <edge id=":cluster_269964112_269964114_19" function="internal">
        <lane id=":cluster_269964112_269964114_19_0" index="0" disallow="pedestrian" speed="9.88" length="11.11" shape="727.74,715.14 727.62,720.55 728.72,726.14"/>
    </edge>
    <edge id=":cluster_269964112_269964114_20" function="internal">
        <lane id=":cluster_269964112_269964114_20_0" index="0" disallow="pedestrian" speed="5.31" length="3.39" shape="731.74,713.22 735.07,713.91"/>
    </edge>
    <edge id=":cluster_269964112_269964114_5" function="internal">
        <lane id=":cluster_269964112_269964114_5_0" index="0" disallow="pedestrian" speed="7.10" length="10.56" shape="731.73,725.08 731.28,722.48 731.88,720.24 733.55,718.37 736.27,716.87"/>
    </edge>
    <edge id=":cluster_269964112_269964114_6" function="internal">
        <lane id=":cluster_269964112_269964114_6_0" index="0" disallow="pedestrian" speed="11.11" length="26.72" shape="731.73,725.08 723.41,699.69"/>
    </edge>
    <edge id=":cluster_269964112_269964114_7" function="internal">
        <lane id=":cluster_269964112_269964114_7_0" index="0" disallow="pedestrian" speed="9.65" length="22.15" shape="731.73,725.08 728.59,718.02 725.07,713.53 721.15,711.61 716.83,712.26"/>
    </edge>
    <edge id=":cluster_269964112_269964114_8" function="internal">
        <lane id=":cluster_269964112_269964114_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="731.73,725.08 730.58,724.21 729.69,724.10 729.07,724.74 728.72,726.14"/>
    </edge>
    <edge id=":cluster_269964112_269964114_9" function="internal">
        <lane id=":cluster_269964112_269964114_9_0" index="0" disallow="pedestrian" speed="6.48" length="4.95" shape="721.38,722.89 723.87,722.28 725.92,722.61 726.16,722.80"/>
    </edge>
    <edge id=":cluster_269964112_269964114_10" function="internal">
        <lane id=":cluster_269964112_269964114_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.09" shape="721.38,722.89 736.27,716.87"/>
        <lane id=":cluster_269964112_269964114_10_1" index="1" disallow="pedestrian" speed="13.89" length="16.09" shape="720.13,719.95 735.07,713.91"/>
    </edge>
    <edge id=":cluster_269964112_269964114_12" function="internal">
        <lane id=":cluster_269964112_269964114_12_0" index="0" disallow="pedestrian" speed="9.98" length="10.25" shape="720.13,719.95 722.80,716.95 724.23,711.59 724.25,710.91"/>
    </edge>
    <edge id=":cluster_269964112_269964114_13" function="internal">
        <lane id=":cluster_269964112_269964114_13_0" index="0" disallow="pedestrian" speed="5.28" length="8.81" shape="720.13,719.95 722.19,716.79 722.33,714.46 720.54,712.94 720.18,712.88"/>
    </edge>
    <edge id=":cluster_269964112_269964114_21" function="internal">
        <lane id=":cluster_269964112_269964114_21_0" index="0" disallow="pedestrian" speed="6.48" length="4.29" shape="726.16,722.80 727.54,723.90 728.72,726.14"/>
    </edge>
    <edge id=":cluster_269964112_269964114_22" function="internal">
        <lane id=":cluster_269964112_269964114_22_0" index="0" disallow="pedestrian" speed="9.98" length="11.31" shape="724.25,710.91 724.42,705.34 723.41,699.69"/>
    </edge>
    <edge id=":cluster_269964112_269964114_23" function="internal">
        <lane id=":cluster_269964112_269964114_23_0" index="0" disallow="pedestrian" speed="5.28" length="3.41" shape="720.18,712.88 716.83,712.26"/>
    </edge>
    <edge id=":cluster_269964112_269964114_14" function="internal">
        <lane id=":cluster_269964112_269964114_14_0" index="0" disallow="pedestrian" speed="7.34" length="11.02" shape="720.37,700.70 720.79,703.39 720.13,705.73 718.39,707.70 715.58,709.31"/>
    </edge>
    <edge id=":cluster_269964112_269964114_15" function="internal">
        <lane id=":cluster_269964112_269964114_15_0" index="0" disallow="pedestrian" speed="11.11" length="26.78" shape="720.37,700.70 728.72,726.14"/>
    </edge>
    <edge id=":cluster_269964112_269964114_16" function="internal">
        <lane id=":cluster_269964112_269964114_16_0" index="0" disallow="pedestrian" speed="9.67" length="22.26" shape="720.37,700.70 723.39,707.86 726.85,712.45 730.74,714.46 735.07,713.91"/>
    </edge>
    <edge id=":cluster_269964112_269964114_17" function="internal">
        <lane id=":cluster_269964112_269964114_17_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="720.37,700.70 721.51,701.58 722.39,701.71 723.03,701.08 723.41,699.69"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c0" function="crossing" crossingEdges="23207363#0">
        <lane id=":cluster_269964112_269964114_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="730.61,708.24 728.21,702.31"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c1" function="crossing" crossingEdges="61734682#2">
        <lane id=":cluster_269964112_269964114_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="735.02,719.11 732.61,713.18"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c2" function="crossing" crossingEdges="-38167738#8 38167738#8">
        <lane id=":cluster_269964112_269964114_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="726.54,724.79 732.58,722.66"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c3" function="crossing" crossingEdges="61734682#1">
        <lane id=":cluster_269964112_269964114_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="721.38,717.72 723.84,723.63"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c4" function="crossing" crossingEdges="23207363#1">
        <lane id=":cluster_269964112_269964114_c4_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="716.79,707.06 719.30,712.94"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c5" function="crossing" crossingEdges="38167741#1 -38167741#1">
        <lane id=":cluster_269964112_269964114_c5_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="725.56,701.08 719.48,703.10"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w0" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.32" width="4.00" shape="724.93,699.19 726.83,698.56 729.31,699.71 730.06,701.57 728.86,701.92 727.79,701.98 726.86,701.74 726.08,701.19 725.43,700.34"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w1" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.25" width="4.00" shape="736.87,718.36 737.62,720.21 735.13,723.88 733.24,724.54 732.94,723.23 733.00,722.02 733.42,720.93 734.21,719.96 735.36,719.10"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w2" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.32" width="4.00" shape="727.21,726.67 725.32,727.34 722.78,726.21 722.03,724.35 723.20,724.01 724.28,723.94 725.22,724.17 726.02,724.70 726.68,725.54"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w3" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w3_0" index="0" allow="pedestrian" speed="1.00" length="4.58" width="4.00" shape="714.95,707.84 714.16,706.00 716.95,701.83 718.85,701.20 719.15,702.59 719.06,703.87 718.60,705.04 717.76,706.09 716.54,707.02"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w4" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w4_0" index="0" allow="pedestrian" speed="1.00" length="5.33" width="4.00" shape="730.76,713.93 734.47,712.42 732.46,707.49 728.75,708.99"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w5" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w5_0" index="0" allow="pedestrian" speed="1.00" length="5.21" width="4.00" shape="721.14,712.15 717.46,713.73 719.53,718.48 723.23,716.95"/>
    </edge>
    <edge id=":cluster_270703615_622360014_w0" function="walkingarea">
        <lane id=":cluster_270703615_622360014_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.53" width="3.20" shape="1217.03,473.32 1217.10,476.52 1217.20,479.72 1215.62,481.25 1212.42,481.26 1209.22,481.26 1206.58,464.68 1206.59,461.48 1206.60,458.28 1208.00,456.79 1211.19,456.58 1214.39,456.37"/>
    </edge>
    <edge id=":cluster_339975567_43242046_0" function="internal">
        <lane id=":cluster_339975567_43242046_0_0" index="0" disallow="pedestrian" speed="6.85" length="9.45" shape="671.12,525.49 668.78,525.89 666.75,525.37 665.04,523.94 663.63,521.58"/>
    </edge>
    <edge id=":cluster_339975567_43242046_1" function="internal">
        <lane id=":cluster_339975567_43242046_1_0" index="0" allow="delivery" speed="6.95" length="15.01" shape="671.12,525.49 666.47,526.63 662.79,526.95 659.62,527.27 656.47,528.40"/>
    </edge>
    <edge id=":cluster_339975567_43242046_2" function="internal">
        <lane id=":cluster_339975567_43242046_2_0" index="0" disallow="pedestrian" speed="8.03" length="14.23" shape="671.12,525.49 667.62,527.27 665.52,529.73 664.82,532.86 665.52,536.66"/>
    </edge>
    <edge id=":cluster_339975567_43242046_3" function="internal">
        <lane id=":cluster_339975567_43242046_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="671.12,525.49 670.25,526.64 670.13,527.52 670.77,528.15 672.16,528.51"/>
    </edge>
    <edge id=":cluster_339975567_43242046_4" function="internal">
        <lane id=":cluster_339975567_43242046_4_0" index="0" disallow="pedestrian" speed="6.54" length="4.83" shape="668.55,535.63 668.11,533.21 668.57,531.22 668.78,530.97"/>
    </edge>
    <edge id=":cluster_339975567_43242046_5" function="internal">
        <lane id=":cluster_339975567_43242046_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.90" shape="668.55,535.63 667.20,531.42 666.33,528.51 665.34,525.66 663.63,521.58"/>
    </edge>
    <edge id=":cluster_339975567_43242046_6" function="internal">
        <lane id=":cluster_339975567_43242046_6_0" index="0" allow="delivery" speed="6.95" length="5.30" shape="668.55,535.63 666.60,532.31 665.52,531.35"/>
    </edge>
    <edge id=":cluster_339975567_43242046_7" function="internal">
        <lane id=":cluster_339975567_43242046_7_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="668.55,535.63 667.41,534.75"/>
    </edge>
    <edge id=":cluster_339975567_43242046_16" function="internal">
        <lane id=":cluster_339975567_43242046_16_0" index="0" disallow="pedestrian" speed="6.54" length="4.26" shape="668.78,530.97 669.92,529.66 672.16,528.51"/>
    </edge>
    <edge id=":cluster_339975567_43242046_17" function="internal">
        <lane id=":cluster_339975567_43242046_17_0" index="0" allow="delivery" speed="6.95" length="10.10" shape="665.52,531.35 663.47,529.51 659.86,527.96 656.47,528.40"/>
    </edge>
    <edge id=":cluster_339975567_43242046_18" function="internal">
        <lane id=":cluster_339975567_43242046_18_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="667.41,534.75 666.52,534.63 665.89,535.26 665.52,536.66"/>
    </edge>
    <edge id=":cluster_339975567_43242046_8" function="internal">
        <lane id=":cluster_339975567_43242046_8_0" index="0" allow="delivery" speed="6.67" length="10.84" shape="658.02,531.20 660.28,530.56 662.28,531.25 664.03,533.28 665.52,536.66"/>
    </edge>
    <edge id=":cluster_339975567_43242046_9" function="internal">
        <lane id=":cluster_339975567_43242046_9_0" index="0" allow="delivery" speed="6.95" length="14.48" shape="658.02,531.20 661.12,530.09 664.18,529.83 667.70,529.58 672.16,528.51"/>
    </edge>
    <edge id=":cluster_339975567_43242046_10" function="internal">
        <lane id=":cluster_339975567_43242046_10_0" index="0" allow="delivery" speed="6.95" length="12.32" shape="658.02,531.20 661.35,528.96 663.39,526.61 664.15,524.15 663.63,521.58"/>
    </edge>
    <edge id=":cluster_339975567_43242046_11" function="internal">
        <lane id=":cluster_339975567_43242046_11_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="658.02,531.20 658.68,529.92 658.65,529.03 657.91,528.52 656.47,528.40"/>
    </edge>
    <edge id=":cluster_339975567_43242046_12" function="internal">
        <lane id=":cluster_339975567_43242046_12_0" index="0" allow="delivery" speed="6.19" length="3.50" shape="660.71,522.88 660.87,524.19 660.22,525.54 659.72,526.01"/>
    </edge>
    <edge id=":cluster_339975567_43242046_13" function="internal">
        <lane id=":cluster_339975567_43242046_13_0" index="0" disallow="pedestrian" speed="8.33" length="14.60" shape="660.71,522.88 662.38,526.88 663.35,529.68 664.20,532.53 665.52,536.66"/>
    </edge>
    <edge id=":cluster_339975567_43242046_14" function="internal">
        <lane id=":cluster_339975567_43242046_14_0" index="0" disallow="pedestrian" speed="8.29" length="2.87" shape="660.71,522.88 662.19,525.34"/>
    </edge>
    <edge id=":cluster_339975567_43242046_15" function="internal">
        <lane id=":cluster_339975567_43242046_15_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="660.71,522.88 661.92,523.66"/>
    </edge>
    <edge id=":cluster_339975567_43242046_19" function="internal">
        <lane id=":cluster_339975567_43242046_19_0" index="0" allow="delivery" speed="6.19" length="4.05" shape="659.72,526.01 658.75,526.95 656.47,528.40"/>
    </edge>
    <edge id=":cluster_339975567_43242046_20" function="internal">
        <lane id=":cluster_339975567_43242046_20_0" index="0" disallow="pedestrian" speed="8.29" length="11.42" shape="662.19,525.34 662.81,526.35 665.42,528.45 668.54,529.17 672.16,528.51"/>
    </edge>
    <edge id=":cluster_339975567_43242046_21" function="internal">
        <lane id=":cluster_339975567_43242046_21_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="661.92,523.66 662.82,523.70 663.39,523.01 663.63,521.58"/>
    </edge>
    <edge id=":cluster_339975567_43242046_c0" function="crossing" crossingEdges="-5724307 5724307">
        <lane id=":cluster_339975567_43242046_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="670.80,530.68 668.71,524.63"/>
    </edge>
    <edge id=":cluster_339975567_43242046_c1" function="crossing" crossingEdges="-38167741#3 38167741#3">
        <lane id=":cluster_339975567_43242046_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="663.36,535.27 669.43,533.22"/>
    </edge>
    <edge id=":cluster_339975567_43242046_c2" function="crossing" crossingEdges="-30738461 30738461">
        <lane id=":cluster_339975567_43242046_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="657.45,526.03 660.54,531.64"/>
    </edge>
    <edge id=":cluster_339975567_43242046_c3" function="crossing" crossingEdges="38167741#5 -38167741#5">
        <lane id=":cluster_339975567_43242046_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="665.90,522.76 660.06,525.36"/>
    </edge>
    <edge id=":cluster_339975567_43242046_w0" function="walkingarea">
        <lane id=":cluster_339975567_43242046_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.68" width="4.00" shape="665.09,520.93 666.92,520.12 669.94,522.09 670.60,523.98 669.44,524.24 668.39,524.19 667.42,523.84 666.55,523.18 665.77,522.21"/>
    </edge>
    <edge id=":cluster_339975567_43242046_w1" function="walkingarea">
        <lane id=":cluster_339975567_43242046_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.34" width="4.00" shape="672.69,530.03 673.34,531.92 671.96,534.48 670.07,535.12 669.79,533.94 669.79,532.89 670.09,531.97 670.67,531.19 671.53,530.54"/>
    </edge>
    <edge id=":cluster_339975567_43242046_w2" function="walkingarea">
        <lane id=":cluster_339975567_43242046_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.40" width="4.00" shape="664.00,537.17 662.11,537.81 658.79,532.60 659.80,532.26 660.75,532.35 661.64,532.89 662.48,533.87 663.27,535.30"/>
    </edge>
    <edge id=":cluster_339975567_43242046_w3" function="walkingarea">
        <lane id=":cluster_339975567_43242046_w3_0" index="0" allow="pedestrian" speed="1.00" length="2.40" width="4.00" shape="655.70,527.00 657.42,524.35 659.24,523.53 659.30,523.97 659.09,524.46 658.63,525.01 657.91,525.61 656.93,526.28"/>
    </edge>

    <edge id="-103268088#0" from="1356135515" to="1192507866" priority="-1" type="highway.service">
        <lane id="-103268088#0_0" index="0" allow="delivery" speed="5.56" length="41.71" shape="1076.66,829.46 1070.63,788.19"/>
    </edge>
    <edge id="-103268088#1" from="260700546" to="1356135515" priority="-1" type="highway.service">
        <lane id="-103268088#1_0" index="0" allow="delivery" speed="5.56" length="4.35" shape="1078.65,843.07 1078.02,838.76"/>
    </edge>
    <edge id="-108892340#0" from="564631546" to="53251264" priority="-1" type="highway.tertiary">
        <lane id="-108892340#0_0" index="0" allow="pedestrian" speed="13.89" length="25.67" width="2.00" shape="952.58,966.93 943.23,990.84"/>
        <lane id="-108892340#0_1" index="1" disallow="pedestrian" speed="13.89" length="25.67" shape="955.00,967.88 945.65,991.79"/>
    </edge>
    <edge id="-108892340#1" from="26155586" to="564631546" priority="-1" type="highway.tertiary" shape="974.43,917.75 971.96,929.64 958.22,964.03">
        <lane id="-108892340#1_0" index="0" allow="pedestrian" speed="13.89" length="40.49" width="2.00" shape="969.59,920.40 967.92,928.42 956.03,958.20"/>
        <lane id="-108892340#1_1" index="1" disallow="pedestrian" speed="13.89" length="40.49" shape="972.14,920.93 970.42,929.18 958.44,959.16"/>
    </edge>
    <edge id="-121068757" from="1356130762" to="1356130757" priority="-1" type="highway.footway" shape="1064.38,567.93 1057.49,567.53 1046.30,567.02">
        <lane id="-121068757_0" index="0" allow="pedestrian" speed="8.33" length="11.35" shape="1064.47,566.33 1057.57,565.93 1053.14,565.73"/>
    </edge>
    <edge id="-121068763" from="1356130769" to="1356130767" priority="-1" type="highway.service">
        <lane id="-121068763_0" index="0" allow="delivery" speed="5.56" length="32.16" shape="912.34,573.37 943.03,563.76"/>
    </edge>
    <edge id="-121068764" from="1356130749" to="1356130728" priority="-1" type="highway.service" shape="1001.47,579.49 1001.78,585.50 1004.62,590.01 1005.36,622.10">
        <lane id="-121068764_0" index="0" allow="delivery" speed="5.56" length="36.70" shape="999.87,579.57 1000.20,586.00 1003.03,590.49 1003.61,615.44"/>
    </edge>
    <edge id="-121068765" from="1356130726" to="1356130740" priority="-1" type="highway.footway" shape="940.43,489.29 934.27,490.01 930.18,490.45">
        <lane id="-121068765_0" index="0" allow="pedestrian" speed="8.33" length="6.97" shape="940.24,487.70 934.09,488.42 933.32,488.50"/>
    </edge>
    <edge id="-121069898#0" from="1356135516" to="1356135515" priority="-1" type="highway.service">
        <lane id="-121069898#0_0" index="0" allow="delivery" speed="5.56" length="15.74" shape="1095.79,829.88 1080.20,832.09"/>
    </edge>
    <edge id="-121069898#1" from="1356135510" to="1356135516" priority="-1" type="highway.service" shape="1109.86,787.73 1117.13,828.48 1100.48,830.83">
        <lane id="-121069898#1_0" index="0" allow="delivery" speed="5.56" length="49.99" shape="1108.28,788.01 1115.26,827.13 1105.11,828.56"/>
    </edge>
    <edge id="-121069900" from="1356135516" to="1356135514" priority="-1" type="highway.footway" shape="1100.48,830.83 1102.12,838.88 1103.40,845.88">
        <lane id="-121069900_0" index="0" allow="pedestrian" speed="8.33" length="3.63" shape="1099.89,835.95 1100.55,839.18 1100.61,839.51"/>
    </edge>
    <edge id="-122351619" from="1367507446" to="1367507447" priority="-1" type="highway.service">
        <lane id="-122351619_0" index="0" allow="delivery" speed="5.56" length="30.93" shape="1005.42,677.37 1036.33,678.54"/>
    </edge>
    <edge id="-129013950" from="1424270250" to="1424270251" priority="-1" type="highway.footway">
        <lane id="-129013950_0" index="0" allow="pedestrian" speed="8.33" length="56.54" shape="806.37,932.08 860.45,915.57"/>
    </edge>
    <edge id="-129014453" from="1424274808" to="1424274807" priority="-1" type="highway.service" shape="702.91,768.77 711.54,795.98 749.84,782.71">
        <lane id="-129014453_0" index="0" allow="delivery" speed="5.56" length="65.60" shape="701.38,769.25 710.51,798.03 743.97,786.44"/>
    </edge>
    <edge id="-134220300" from="1476473561" to="1476473559" priority="-1" type="highway.service">
        <lane id="-134220300_0" index="0" allow="delivery" speed="5.56" length="23.44" shape="994.71,813.11 1018.14,812.34"/>
    </edge>
    <edge id="-134220302" from="1476473555" to="1476473564" priority="-1" type="highway.service">
        <lane id="-134220302_0" index="0" allow="delivery" speed="5.56" length="16.18" shape="995.53,830.15 1011.71,829.80"/>
    </edge>
    <edge id="-136492644" from="1497216949" to="1497216952" priority="-1" type="highway.service" shape="576.04,461.14 592.70,451.59 603.94,472.98 583.78,485.23">
        <lane id="-136492644_0" index="0" allow="delivery" speed="5.56" length="60.63" shape="576.84,462.53 592.06,453.80 601.82,472.39 582.95,483.86"/>
    </edge>
    <edge id="-159243113" from="63357043" to="34814866" priority="-1" type="highway.residential" shape="456.20,0.00 507.13,129.82 532.74,197.70 559.58,264.19 590.79,329.05 614.05,400.06">
        <lane id="-159243113_0" index="0" allow="pedestrian" speed="8.33" length="421.62" width="2.00" shape="452.29,1.53 503.21,131.33 528.83,199.23 555.74,265.89 586.89,330.62 607.38,393.18"/>
        <lane id="-159243113_1" index="1" disallow="pedestrian" speed="8.33" length="421.62" shape="454.71,0.58 505.64,130.39 531.25,198.28 558.12,264.84 589.30,329.65 609.85,392.37"/>
    </edge>
    <edge id="-165574143" from="34814866" to="1771199559" priority="-1" type="highway.residential" shape="614.05,400.06 620.26,412.66 655.46,471.05">
        <lane id="-165574143_0" index="0" allow="pedestrian" speed="8.33" length="66.77" width="2.00" shape="613.70,408.84 616.57,414.68 647.74,466.38"/>
        <lane id="-165574143_1" index="1" disallow="pedestrian" speed="8.33" length="66.77" shape="616.03,407.70 618.85,413.43 649.97,465.04"/>
    </edge>
    <edge id="-177688392" from="979119480" to="260700116" priority="-1" type="highway.footway" shape="959.42,360.44 961.19,367.86 956.40,371.69">
        <lane id="-177688392_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="957.72,360.19 957.76,360.38"/>
    </edge>
    <edge id="-177688397" from="260700116" to="1881108785" priority="-1" type="highway.footway" shape="956.40,371.69 951.91,370.80 950.94,367.89 950.48,363.34 949.81,357.69 949.17,353.32 947.62,349.52 944.89,348.19 940.44,347.66 933.42,344.53 921.82,341.67">
        <lane id="-177688397_0" index="0" allow="pedestrian" speed="8.33" length="50.22" shape="953.61,369.50 953.13,369.41 952.51,367.55 952.07,363.16 951.40,357.48 950.72,352.90 948.87,348.35 945.35,346.63 940.87,346.10 933.94,343.01 922.20,340.12"/>
    </edge>
    <edge id="-179093197" from="1894312954" to="363611097" priority="-1" type="highway.footway" shape="1232.99,511.65 1273.89,513.25 1277.65,515.82">
        <lane id="-179093197_0" index="0" allow="pedestrian" speed="8.33" length="38.89" shape="1238.60,513.47 1273.37,514.83 1276.75,517.14"/>
    </edge>
    <edge id="-206498911#0" from="247378385" to="34677652" priority="-1" type="highway.residential">
        <lane id="-206498911#0_0" index="0" allow="pedestrian" speed="8.33" length="5.59" width="2.00" shape="1023.77,854.04 1018.23,854.72"/>
        <lane id="-206498911#0_1" index="1" disallow="pedestrian" speed="8.33" length="5.59" shape="1024.09,856.63 1018.54,857.30"/>
    </edge>
    <edge id="-206498911#1" from="260700546" to="247378385" priority="-1" type="highway.residential">
        <lane id="-206498911#1_0" index="0" allow="pedestrian" speed="8.33" length="35.29" width="2.00" shape="1072.81,846.56 1037.95,852.10"/>
        <lane id="-206498911#1_1" index="1" disallow="pedestrian" speed="8.33" length="35.29" shape="1073.21,849.13 1038.36,854.67"/>
    </edge>
    <edge id="-206498911#2" from="1356135514" to="260700546" priority="-1" type="highway.residential">
        <lane id="-206498911#2_0" index="0" allow="pedestrian" speed="8.33" length="16.10" width="2.00" shape="1097.98,842.50 1082.09,845.07"/>
        <lane id="-206498911#2_1" index="1" disallow="pedestrian" speed="8.33" length="16.10" shape="1098.40,845.07 1082.50,847.64"/>
    </edge>
    <edge id="-206498911#3" from="26153898" to="1356135514" priority="-1" type="highway.residential" shape="1423.44,794.19 1420.22,794.71 1103.40,845.88">
        <lane id="-206498911#3_0" index="0" allow="pedestrian" speed="8.33" length="319.59" width="2.00" shape="1422.77,790.04 1419.55,790.56 1107.26,841.00"/>
        <lane id="-206498911#3_1" index="1" disallow="pedestrian" speed="8.33" length="319.59" shape="1423.18,792.61 1419.96,793.13 1107.68,843.57"/>
    </edge>
    <edge id="-22959383" from="247378385" to="1757034233" priority="-1" type="highway.unclassified" shape="1032.62,857.20 1026.39,929.99 1026.43,990.31 1028.16,1030.67 1018.54,1048.19">
        <lane id="-22959383_0" index="0" allow="pedestrian" speed="22.22" length="184.11" width="2.00" shape="1027.72,865.21 1022.19,929.81 1022.23,990.40 1023.91,1029.68 1014.86,1046.17"/>
        <lane id="-22959383_1" index="1" disallow="pedestrian" speed="22.22" length="184.11" shape="1030.31,865.43 1024.79,929.92 1024.83,990.34 1026.54,1030.29 1017.14,1047.42"/>
    </edge>
    <edge id="-24038475#0" from="260700116" to="34677711" priority="-1" type="highway.footway" shape="956.40,371.69 1006.66,356.45 1012.19,354.78 1027.85,346.79 1030.39,345.47 1051.74,347.09 1061.26,343.17">
        <lane id="-24038475#0_0" index="0" allow="pedestrian" speed="8.33" length="91.07" shape="966.87,370.19 1007.12,357.98 1012.79,356.27 1028.58,348.21 1030.72,347.10 1052.00,348.71 1053.48,348.10"/>
    </edge>
    <edge id="-24038475#1" from="277310879" to="260700116" priority="-1" type="highway.footway">
        <lane id="-24038475#1_0" index="0" allow="pedestrian" speed="8.33" length="5.78" shape="961.05,381.24 959.33,375.72"/>
    </edge>
    <edge id="-24038475#2" from="278878848" to="277310879" priority="-1" type="highway.footway">
        <lane id="-24038475#2_0" index="0" allow="pedestrian" speed="8.33" length="27.95" shape="972.14,416.92 963.84,390.23"/>
    </edge>
    <edge id="-24038534#0" from="260700545" to="34677659" priority="-1" type="highway.service">
        <lane id="-24038534#0_0" index="0" allow="delivery" speed="5.56" length="19.37" shape="1064.40,778.33 1046.52,770.90"/>
    </edge>
    <edge id="-24038534#1" from="271359580" to="260700545" priority="-1" type="highway.service" shape="1172.74,634.48 1170.31,683.13 1153.72,701.59 1126.23,703.92 1126.16,728.47 1111.54,729.37 1111.27,768.66 1066.50,780.93">
        <lane id="-24038534#1_0" index="0" allow="delivery" speed="5.56" length="212.40" shape="1170.80,641.19 1168.74,682.48 1152.95,700.05 1124.63,702.45 1124.56,726.97 1109.95,727.86 1109.68,767.44 1070.82,778.09"/>
    </edge>
    <edge id="-24396404" from="264778811" to="264778809" priority="-1" type="highway.service" shape="1007.99,519.86 1005.17,472.85 1051.15,471.45">
        <lane id="-24396404_0" index="0" allow="delivery" speed="5.56" length="79.66" shape="1009.40,516.67 1006.87,474.40 1044.16,473.26"/>
    </edge>
    <edge id="-25068137" from="269964106" to="269964108" priority="-1" type="highway.residential" shape="806.45,952.59 810.01,964.37 825.97,1011.46 838.09,1050.44 851.84,1086.85">
        <lane id="-25068137_0" index="0" allow="pedestrian" speed="8.33" length="133.58" width="2.00" shape="804.85,961.83 806.01,965.65 821.98,1012.76 834.12,1051.81 847.91,1088.33"/>
        <lane id="-25068137_1" index="1" disallow="pedestrian" speed="8.33" length="133.58" shape="807.34,961.08 808.49,964.86 824.45,1011.95 836.58,1050.96 850.34,1087.42"/>
    </edge>
    <edge id="-25068700" from="445100348" to="247378375" priority="-1" type="highway.unclassified" shape="1284.97,969.86 1284.39,967.52 1237.64,970.13 1222.18,971.83 1211.10,974.47 1201.11,976.95 1192.85,980.23 1175.69,988.27 1128.46,1014.37 1101.75,1029.94 1081.46,1041.88 1072.44,1047.86 1049.89,1067.37 1043.49,1080.00 1043.49,1085.68">
        <lane id="-25068700_0" index="0" allow="pedestrian" speed="8.33" length="292.45" width="2.00" shape="1289.05,968.85 1287.63,963.13 1237.29,965.94 1221.46,967.68 1210.11,970.39 1199.82,972.94 1191.18,976.37 1173.78,984.53 1126.39,1010.72 1099.63,1026.32 1079.23,1038.32 1069.90,1044.51 1046.52,1064.73 1039.29,1079.00 1039.29,1085.68"/>
        <lane id="-25068700_1" index="1" disallow="pedestrian" speed="8.33" length="292.45" shape="1286.52,969.48 1285.62,965.85 1237.51,968.53 1221.91,970.25 1210.72,972.92 1200.62,975.42 1192.21,978.76 1174.96,986.84 1127.67,1012.98 1100.94,1028.56 1080.61,1040.52 1071.47,1046.58 1048.61,1066.37 1041.89,1079.62 1041.89,1085.68"/>
    </edge>
    <edge id="-25363135#0" from="276419026" to="35651461" priority="-1" type="highway.residential">
        <lane id="-25363135#0_0" index="0" allow="pedestrian" speed="8.33" length="7.49" width="2.00" shape="1052.34,516.16 1052.84,508.68"/>
        <lane id="-25363135#0_1" index="1" disallow="pedestrian" speed="8.33" length="7.49" shape="1049.75,515.98 1050.24,508.51"/>
    </edge>
    <edge id="-25363135#1" from="1356130757" to="276419026" priority="-1" type="highway.residential">
        <lane id="-25363135#1_0" index="0" allow="pedestrian" speed="8.33" length="37.49" width="2.00" shape="1050.66,562.53 1051.94,525.05"/>
        <lane id="-25363135#1_1" index="1" disallow="pedestrian" speed="8.33" length="37.49" shape="1048.06,562.44 1049.34,524.96"/>
    </edge>
    <edge id="-25363135#2" from="cluster_26153656_34673725" to="1356130757" priority="-1" type="highway.residential" shape="1044.99,621.17 1046.30,567.02">
        <lane id="-25363135#2_0" index="0" allow="pedestrian" speed="8.33" length="42.29" width="2.00" shape="1049.36,614.21 1050.38,571.93"/>
        <lane id="-25363135#2_1" index="1" disallow="pedestrian" speed="8.33" length="42.29" shape="1046.76,614.15 1047.78,571.87"/>
    </edge>
    <edge id="-25363167" from="467106195" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="1162.96,461.27 1178.29,461.38 1211.52,461.50">
        <lane id="-25363167_0" index="0" allow="pedestrian" speed="8.33" length="39.04" shape="1167.54,462.90 1178.28,462.98 1206.58,463.08"/>
    </edge>
    <edge id="-25446022" from="277310886" to="277310879" priority="-1" type="highway.footway">
        <lane id="-25446022_0" index="0" allow="pedestrian" speed="8.33" length="68.20" shape="892.80,412.66 956.85,389.23"/>
    </edge>
    <edge id="-25485133#0" from="277697625" to="277697623" priority="-1" type="highway.service" shape="1254.78,452.73 1250.25,450.48 1245.93,450.38 1241.53,452.22">
        <lane id="-25485133#0_0" index="0" allow="delivery" speed="5.56" length="8.68" shape="1252.44,449.78 1250.64,448.89 1245.63,448.77 1244.11,449.41"/>
    </edge>
    <edge id="-25485133#1" from="277697630" to="277697625" priority="-1" type="highway.service" shape="1238.13,465.81 1241.49,469.77 1246.92,471.77 1252.71,470.64 1256.73,467.17 1258.62,461.82 1257.91,457.07 1254.78,452.73">
        <lane id="-25485133#1_0" index="0" allow="delivery" speed="5.56" length="33.18" shape="1240.22,470.74 1240.54,471.13 1246.79,473.43 1253.43,472.13 1258.10,468.10 1260.26,461.98 1259.43,456.45 1258.85,455.64"/>
    </edge>
    <edge id="-25485133#2" from="277697623" to="277697630" priority="-1" type="highway.service" shape="1241.53,452.22 1238.51,455.51 1237.03,460.26 1238.13,465.81">
        <lane id="-25485133#2_0" index="0" allow="delivery" speed="5.56" length="8.71" shape="1237.10,454.68 1235.38,460.17 1235.95,463.06"/>
    </edge>
    <edge id="-25952467" from="296924344" to="1835408176" priority="-1" type="highway.footway" shape="969.22,763.06 989.33,783.79 1002.97,801.77 1029.09,802.34">
        <lane id="-25952467_0" index="0" allow="pedestrian" speed="8.33" length="55.21" shape="979.12,775.56 988.11,784.83 1002.16,803.35 1021.20,803.77"/>
    </edge>
    <edge id="-26384237#0" from="289047549" to="289047459" priority="-1" type="highway.service">
        <lane id="-26384237#0_0" index="0" allow="delivery" speed="5.56" length="22.06" shape="1308.64,600.64 1309.01,622.69"/>
    </edge>
    <edge id="-26384237#1" from="806390749" to="289047549" priority="-1" type="highway.service" shape="1291.54,595.78 1263.43,595.44 1264.57,561.03 1284.50,561.39 1310.92,561.87 1310.16,596.00">
        <lane id="-26384237#1_0" index="0" allow="delivery" speed="5.56" length="128.74" shape="1291.56,594.18 1265.08,593.86 1266.12,562.66 1284.47,562.99 1309.28,563.44 1308.66,591.30"/>
    </edge>
    <edge id="-26384237#2" from="289047549" to="806390749" priority="-1" type="highway.service">
        <lane id="-26384237#2_0" index="0" allow="delivery" speed="5.56" length="13.95" shape="1305.51,594.34 1291.56,594.18"/>
    </edge>
    <edge id="-26384275#0" from="1894312954" to="289047648" priority="-1" type="highway.service">
        <lane id="-26384275#0_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="1234.93,510.81 1234.99,510.61"/>
    </edge>
    <edge id="-26384275#1" from="853135516" to="1894312954" priority="-1" type="highway.service" shape="1229.49,531.80 1229.67,526.39 1232.99,511.65">
        <lane id="-26384275#1_0" index="0" allow="delivery" speed="5.56" length="11.48" shape="1231.24,527.28 1231.26,526.59 1233.64,516.06"/>
    </edge>
    <edge id="-26384275#2" from="289047670" to="853135516" priority="-1" type="highway.service" shape="1228.56,564.88 1228.79,556.97 1229.49,531.80">
        <lane id="-26384275#2_0" index="0" allow="delivery" speed="5.56" length="28.25" shape="1230.16,564.93 1230.39,557.01 1230.95,536.69"/>
    </edge>
    <edge id="-26384298" from="1192507866" to="260700545" priority="-1" type="highway.service">
        <lane id="-26384298_0" index="0" allow="delivery" speed="5.56" length="2.39" shape="1070.41,787.31 1069.63,785.05"/>
    </edge>
    <edge id="-26562389#0" from="440765481" to="26189950" priority="-1" type="highway.service">
        <lane id="-26562389#0_0" index="0" allow="delivery" speed="5.56" length="11.12" shape="850.05,937.10 843.36,945.99"/>
    </edge>
    <edge id="-26562389#1" from="1424270251" to="440765481" priority="-1" type="highway.service">
        <lane id="-26562389#1_0" index="0" allow="delivery" speed="5.56" length="12.66" shape="862.83,918.81 855.70,929.27"/>
    </edge>
    <edge id="-26562389#2" from="291185195" to="1424270251" priority="-1" type="highway.service">
        <lane id="-26562389#2_0" index="0" allow="delivery" speed="5.56" length="4.07" shape="872.07,904.19 870.08,907.74"/>
    </edge>
    <edge id="-26562389#3" from="291185192" to="291185195" priority="-1" type="highway.service" shape="878.58,840.44 888.86,870.15 888.74,875.78 874.88,902.47">
        <lane id="-26562389#3_0" index="0" allow="delivery" speed="5.56" length="51.87" shape="878.59,845.38 887.25,870.40 887.15,875.37 877.74,893.49"/>
    </edge>
    <edge id="-26562389#4" from="291185409" to="291185192" priority="-1" type="highway.service" shape="814.02,777.29 861.57,760.46 869.14,762.24 879.32,795.70 876.57,832.89 878.58,840.44">
        <lane id="-26562389#4_0" index="0" allow="delivery" speed="5.56" length="126.18" shape="819.06,777.20 861.66,762.13 867.88,763.59 877.70,795.88 874.95,833.04 875.88,836.50"/>
    </edge>
    <edge id="-26562389#5" from="291185143" to="291185409" priority="-1" type="highway.service">
        <lane id="-26562389#5_0" index="0" allow="delivery" speed="5.56" length="51.29" shape="761.73,797.20 810.16,780.33"/>
    </edge>
    <edge id="-26562391#0" from="291185194" to="291185195" priority="-1" type="highway.service" shape="856.90,848.59 860.72,858.89 866.30,874.84 874.88,902.47">
        <lane id="-26562391#0_0" index="0" allow="delivery" speed="5.56" length="42.83" shape="857.01,853.48 859.21,859.43 864.78,875.34 870.60,894.08"/>
    </edge>
    <edge id="-26562391#1" from="291185148" to="291185194" priority="-1" type="highway.service">
        <lane id="-26562391#1_0" index="0" allow="delivery" speed="5.56" length="24.43" shape="838.11,827.33 853.23,846.52"/>
    </edge>
    <edge id="-26562396" from="291185194" to="291185192" priority="-1" type="highway.service" shape="856.90,848.59 870.32,843.21 878.58,840.44">
        <lane id="-26562396_0" index="0" allow="delivery" speed="5.56" length="13.79" shape="861.78,848.36 870.87,844.71 874.66,843.44"/>
    </edge>
    <edge id="-26562404#0" from="442839527" to="291185409" priority="-1" type="highway.service" shape="773.95,753.25 792.20,746.65 806.95,755.73 814.02,777.29">
        <lane id="-26562404#0_0" index="0" allow="delivery" speed="5.56" length="47.28" shape="778.86,753.17 792.02,748.42 805.61,756.79 811.01,773.25"/>
    </edge>
    <edge id="-26562404#1" from="442839529" to="442839527" priority="-1" type="highway.service">
        <lane id="-26562404#1_0" index="0" allow="delivery" speed="5.56" length="6.38" shape="764.29,758.81 770.22,756.46"/>
    </edge>
    <edge id="-26562404#2" from="291185412" to="442839529" priority="-1" type="highway.service">
        <lane id="-26562404#2_0" index="0" allow="delivery" speed="5.56" length="4.79" shape="750.84,763.82 755.35,762.20"/>
    </edge>
    <edge id="-26775981#0" from="293696006" to="293695864" priority="-1" type="highway.service">
        <lane id="-26775981#0_0" index="0" allow="delivery" speed="5.56" length="14.74" shape="731.98,797.21 745.83,792.18"/>
    </edge>
    <edge id="-26775981#1" from="429587899" to="293696006" priority="-1" type="highway.service">
        <lane id="-26775981#1_0" index="0" allow="delivery" speed="5.56" length="67.20" shape="660.19,823.98 723.14,800.47"/>
    </edge>
    <edge id="-26775981#2" from="293696234" to="429587899" priority="-1" type="highway.service">
        <lane id="-26775981#2_0" index="0" allow="delivery" speed="5.56" length="11.28" shape="640.68,830.68 651.38,827.10"/>
    </edge>
    <edge id="-26775981#3" from="293695883" to="293696234" priority="-1" type="highway.service" shape="587.54,846.84 592.84,845.06 635.74,830.64">
        <lane id="-26775981#3_0" index="0" allow="delivery" speed="5.56" length="43.27" shape="590.75,847.45 593.35,846.58 631.77,833.66"/>
    </edge>
    <edge id="-26775984" from="293696007" to="293696006" priority="-1" type="highway.service">
        <lane id="-26775984_0" index="0" allow="delivery" speed="5.56" length="38.11" shape="741.74,837.71 730.13,801.41"/>
    </edge>
    <edge id="-26776014#0" from="293696352" to="293696234" priority="-1" type="highway.service">
        <lane id="-26776014#0_0" index="0" allow="delivery" speed="5.56" length="68.26" shape="659.85,899.55 638.73,834.64"/>
    </edge>
    <edge id="-26776014#1" from="293696354" to="293696352" priority="-1" type="highway.service">
        <lane id="-26776014#1_0" index="0" allow="delivery" speed="5.56" length="25.50" shape="631.80,916.61 655.67,907.62"/>
    </edge>
    <edge id="-26776014#2" from="293696356" to="293696354" priority="-1" type="highway.service" shape="651.13,938.60 637.04,943.37 626.77,916.80">
        <lane id="-26776014#2_0" index="0" allow="delivery" speed="5.56" length="30.71" shape="646.02,938.64 637.98,941.36 629.97,920.63"/>
    </edge>
    <edge id="-26776014#3" from="429587898" to="293696356" priority="-1" type="highway.service">
        <lane id="-26776014#3_0" index="0" allow="delivery" speed="5.56" length="18.44" shape="659.08,960.55 654.01,942.83"/>
    </edge>
    <edge id="-26776014#4" from="293696357" to="429587898" priority="-1" type="highway.service">
        <lane id="-26776014#4_0" index="0" allow="delivery" speed="5.56" length="20.84" shape="669.04,989.22 662.00,969.60"/>
    </edge>
    <edge id="-26776026#0" from="293696558" to="293696530" priority="-1" type="highway.service">
        <lane id="-26776026#0_0" index="0" allow="delivery" speed="5.56" length="5.76" shape="771.83,889.20 777.31,887.45"/>
    </edge>
    <edge id="-26776026#1" from="293696556" to="293696558" priority="-1" type="highway.service">
        <lane id="-26776026#1_0" index="0" allow="delivery" speed="5.56" length="23.31" shape="740.83,899.46 762.95,892.10"/>
    </edge>
    <edge id="-26776032" from="293696602" to="293696558" priority="-1" type="highway.service" shape="735.35,883.43 762.11,874.68 766.90,889.10">
        <lane id="-26776032_0" index="0" allow="delivery" speed="5.56" length="35.47" shape="735.85,884.95 761.09,876.70 763.90,885.15"/>
    </edge>
    <edge id="-27059094" from="296893556" to="634580664" priority="-1" type="highway.service" shape="1217.23,508.14 1213.73,520.73 1075.01,517.67 1073.75,503.65">
        <lane id="-27059094_0" index="0" allow="delivery" speed="5.56" length="149.00" shape="1214.07,513.53 1212.52,519.10 1076.48,516.10 1075.84,508.99"/>
    </edge>
    <edge id="-27059110#0" from="467106195" to="270703391" priority="-1" type="highway.service" shape="1162.96,461.27 1161.22,501.95 1160.90,505.94">
        <lane id="-27059110#0_0" index="0" allow="delivery" speed="5.56" length="36.85" shape="1161.17,465.79 1159.62,501.85 1159.56,502.60"/>
    </edge>
    <edge id="-27059110#1" from="270703437" to="467106195" priority="-1" type="highway.service" shape="1147.87,505.75 1148.32,501.65 1150.86,456.18 1162.84,456.72 1162.96,461.27">
        <lane id="-27059110#1_0" index="0" allow="delivery" speed="5.56" length="53.40" shape="1149.83,502.53 1149.92,501.78 1152.37,457.85 1161.00,458.24"/>
    </edge>
    <edge id="-30738461" from="cluster_339975567_43242046" to="339975562" priority="-1" type="highway.service" shape="663.90,526.13 633.35,542.99 641.31,559.18 630.67,566.48">
        <lane id="-30738461_0" index="0" allow="delivery" speed="5.56" length="58.52" shape="656.47,528.40 631.24,542.33 639.26,558.64 629.76,565.16"/>
    </edge>
    <edge id="-31281702#0" from="293695883" to="348042902" priority="-1" type="highway.footway" shape="587.54,846.84 583.69,854.79 601.48,900.74">
        <lane id="-31281702#0_0" index="0" allow="pedestrian" speed="8.33" length="50.51" shape="583.47,851.58 581.95,854.72 598.92,898.57"/>
    </edge>
    <edge id="-31281702#1" from="381910193" to="293695883" priority="-1" type="highway.footway" shape="513.50,859.93 553.64,846.66 565.88,843.63 580.58,846.09 587.54,846.84">
        <lane id="-31281702#1_0" index="0" allow="pedestrian" speed="8.33" length="70.06" shape="514.00,861.45 554.08,848.20 565.94,845.26 580.36,847.68 581.36,847.78"/>
    </edge>
    <edge id="-31288488" from="293696354" to="348042902" priority="-1" type="highway.service" shape="626.77,916.80 619.29,895.50 601.48,900.74">
        <lane id="-31288488_0" index="0" allow="delivery" speed="5.56" length="36.46" shape="626.70,911.77 620.30,893.54 603.85,898.37"/>
    </edge>
    <edge id="-33049407#0" from="378917495" to="27557127" priority="-1" type="highway.tertiary">
        <lane id="-33049407#0_0" index="0" allow="pedestrian" speed="13.89" length="14.39" width="2.00" shape="795.64,362.82 807.33,354.43"/>
        <lane id="-33049407#0_1" index="1" disallow="pedestrian" speed="13.89" length="14.39" shape="794.12,360.71 805.81,352.32"/>
    </edge>
    <edge id="-33049407#1" from="59824154" to="378917495" priority="-1" type="highway.tertiary">
        <lane id="-33049407#1_0" index="0" allow="pedestrian" speed="13.89" length="15.75" width="2.00" shape="781.34,374.31 793.58,364.40"/>
        <lane id="-33049407#1_1" index="1" disallow="pedestrian" speed="13.89" length="15.75" shape="779.70,372.29 791.95,362.38"/>
    </edge>
    <edge id="-33049407#2" from="1771199559" to="59824154" priority="-1" type="highway.tertiary">
        <lane id="-33049407#2_0" index="0" allow="pedestrian" speed="13.89" length="147.73" width="2.00" shape="664.30,469.28 779.01,376.20"/>
        <lane id="-33049407#2_1" index="1" disallow="pedestrian" speed="13.89" length="147.73" shape="662.66,467.26 777.37,374.18"/>
    </edge>
    <edge id="-33049407#3" from="269964113" to="1771199559" priority="-1" type="highway.tertiary">
        <lane id="-33049407#3_0" index="0" allow="pedestrian" speed="13.89" length="3.16" width="2.00" shape="651.06,480.48 653.44,478.40"/>
        <lane id="-33049407#3_1" index="1" disallow="pedestrian" speed="13.89" length="3.16" shape="649.35,478.52 651.73,476.44"/>
    </edge>
    <edge id="-33049407#4" from="480440288" to="269964113" priority="-1" type="highway.tertiary">
        <lane id="-33049407#4_0" index="0" allow="pedestrian" speed="13.89" length="50.11" width="2.00" shape="599.85,520.18 639.64,489.72"/>
        <lane id="-33049407#4_1" index="1" disallow="pedestrian" speed="13.89" length="50.11" shape="598.27,518.11 638.06,487.65"/>
    </edge>
    <edge id="-33049407#5" from="59824195" to="480440288" priority="-1" type="highway.tertiary">
        <lane id="-33049407#5_0" index="0" allow="pedestrian" speed="13.89" length="30.68" width="2.00" shape="572.70,540.22 597.40,522.02"/>
        <lane id="-33049407#5_1" index="1" disallow="pedestrian" speed="13.89" length="30.68" shape="571.16,538.13 595.86,519.92"/>
    </edge>
    <edge id="-33049407#6" from="266777507" to="59824195" priority="-1" type="highway.tertiary">
        <lane id="-33049407#6_0" index="0" allow="pedestrian" speed="13.89" length="128.34" width="2.00" shape="462.32,611.51 570.18,541.96"/>
        <lane id="-33049407#6_1" index="1" disallow="pedestrian" speed="13.89" length="128.34" shape="460.91,609.32 568.77,539.77"/>
    </edge>
    <edge id="-33049407#7" from="36745051" to="266777507" priority="-1" type="highway.tertiary">
        <lane id="-33049407#7_0" index="0" allow="pedestrian" speed="13.89" length="2.13" width="2.00" shape="458.02,614.29 459.81,613.13"/>
        <lane id="-33049407#7_1" index="1" disallow="pedestrian" speed="13.89" length="2.13" shape="456.60,612.11 458.39,610.95"/>
    </edge>
    <edge id="-33070760#0" from="34677711" to="26154191" priority="-1" type="highway.residential" shape="1061.26,343.17 1061.79,331.89 1063.72,300.00 1067.27,244.92 1067.26,229.65 1065.81,214.20 1062.76,204.38 1058.32,195.39 1052.34,187.75">
        <lane id="-33070760#0_0" index="0" allow="pedestrian" speed="8.33" length="155.49" width="2.00" shape="1065.73,337.56 1065.98,332.12 1067.91,300.26 1071.47,245.05 1071.46,229.45 1069.95,213.37 1066.67,202.82 1061.89,193.14 1055.65,185.16"/>
        <lane id="-33070760#0_1" index="1" disallow="pedestrian" speed="8.33" length="155.49" shape="1063.13,337.44 1063.39,331.98 1065.32,300.10 1068.87,244.97 1068.86,229.57 1067.39,213.88 1064.25,203.78 1059.68,194.53 1053.60,186.76"/>
    </edge>
    <edge id="-33070760#1" from="43242031" to="34677711" priority="-1" type="highway.residential">
        <lane id="-33070760#1_0" index="0" allow="pedestrian" speed="8.33" length="38.62" width="2.00" shape="1060.95,390.73 1064.61,352.28"/>
        <lane id="-33070760#1_1" index="1" disallow="pedestrian" speed="8.33" length="38.62" shape="1058.36,390.48 1062.02,352.03"/>
    </edge>
    <edge id="-33070760#2" from="264778809" to="43242031" priority="-1" type="highway.residential">
        <lane id="-33070760#2_0" index="0" allow="pedestrian" speed="8.33" length="61.96" width="2.00" shape="1055.62,467.54 1059.79,405.72"/>
        <lane id="-33070760#2_1" index="1" disallow="pedestrian" speed="8.33" length="61.96" shape="1053.03,467.36 1057.20,405.55"/>
    </edge>
    <edge id="-33070760#3" from="35651461" to="264778809" priority="-1" type="highway.residential">
        <lane id="-33070760#3_0" index="0" allow="pedestrian" speed="8.33" length="23.00" width="2.00" shape="1053.43,499.90 1054.99,476.95"/>
        <lane id="-33070760#3_1" index="1" disallow="pedestrian" speed="8.33" length="23.00" shape="1050.84,499.72 1052.39,476.77"/>
    </edge>
    <edge id="-36943288#0" from="667901703" to="429587898" priority="-1" type="highway.service">
        <lane id="-36943288#0_0" index="0" allow="delivery" speed="5.56" length="0.75" shape="663.70,962.39 662.99,962.62"/>
    </edge>
    <edge id="-36943288#1" from="429587900" to="667901703" priority="-1" type="highway.service">
        <lane id="-36943288#1_0" index="0" allow="delivery" speed="5.56" length="5.98" shape="678.35,957.44 672.70,959.41"/>
    </edge>
    <edge id="-36943289#0" from="429587902" to="429587901" priority="-1" type="highway.footway">
        <lane id="-36943289#0_0" index="0" allow="pedestrian" speed="8.33" length="1.17" shape="678.62,931.79 678.64,932.96"/>
    </edge>
    <edge id="-36943289#1" from="436828486" to="429587902" priority="-1" type="highway.footway">
        <lane id="-36943289#1_0" index="0" allow="pedestrian" speed="8.33" length="51.24" shape="732.22,907.77 683.33,923.12"/>
    </edge>
    <edge id="-36943289#2" from="429587903" to="436828486" priority="-1" type="highway.footway">
        <lane id="-36943289#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="738.71,905.53 738.52,905.60"/>
    </edge>
    <edge id="-36943289#3" from="293696556" to="429587903" priority="-1" type="highway.footway" shape="740.35,897.93 738.38,898.62 741.48,906.15">
        <lane id="-36943289#3_0" index="0" allow="pedestrian" speed="8.33" length="8.88" shape="739.83,896.42 736.26,897.67 738.20,902.38"/>
    </edge>
    <edge id="-36943290" from="429587906" to="429587908" priority="-1" type="highway.footway">
        <lane id="-36943290_0" index="0" allow="pedestrian" speed="8.33" length="3.79" shape="679.98,939.61 677.95,942.82"/>
    </edge>
    <edge id="-36943292#0" from="429587900" to="429587907" priority="-1" type="highway.service">
        <lane id="-36943292#0_0" index="0" allow="delivery" speed="5.56" length="5.92" shape="683.32,962.46 684.98,968.14"/>
    </edge>
    <edge id="-36943292#1" from="429587908" to="429587900" priority="-1" type="highway.service">
        <lane id="-36943292#1_0" index="0" allow="delivery" speed="5.56" length="6.74" shape="677.57,947.21 680.14,953.44"/>
    </edge>
    <edge id="-36943296#0" from="667901708" to="293696352" priority="-1" type="highway.service">
        <lane id="-36943296#0_0" index="0" allow="delivery" speed="5.56" length="8.31" shape="664.99,916.67 662.66,908.69"/>
    </edge>
    <edge id="-36943296#1" from="429587921" to="667901708" priority="-1" type="highway.service">
        <lane id="-36943296#1_0" index="0" allow="delivery" speed="5.56" length="0.70" shape="668.25,926.63 668.02,925.97"/>
    </edge>
    <edge id="-36943301" from="429587899" to="429587940" priority="-1" type="highway.service">
        <lane id="-36943301_0" index="0" allow="delivery" speed="5.56" length="44.09" shape="655.31,829.03 669.71,870.71"/>
    </edge>
    <edge id="-37399604#0" from="436828505" to="436828502" priority="-1" type="highway.footway">
        <lane id="-37399604#0_0" index="0" allow="pedestrian" speed="8.33" length="6.27" shape="775.47,901.66 781.41,899.64"/>
    </edge>
    <edge id="-37399604#1" from="437327480" to="436828505" priority="-1" type="highway.footway">
        <lane id="-37399604#1_0" index="0" allow="pedestrian" speed="8.33" length="22.25" shape="748.50,910.53 769.65,903.62"/>
    </edge>
    <edge id="-37399604#2" from="436828507" to="437327480" priority="-1" type="highway.footway">
        <lane id="-37399604#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="740.62,913.10 740.81,913.04"/>
    </edge>
    <edge id="-37399605" from="436828507" to="436828486" priority="-1" type="highway.steps">
        <lane id="-37399605_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="739.66,910.36 739.58,910.18"/>
    </edge>
    <edge id="-37399606" from="436828505" to="429587903" priority="-1" type="highway.footway" shape="770.56,901.64 768.81,896.81 741.48,906.15">
        <lane id="-37399606_0" index="0" allow="pedestrian" speed="8.33" length="28.47" shape="770.64,897.17 769.78,894.79 745.23,903.18"/>
    </edge>
    <edge id="-37415994" from="437327480" to="307961022" priority="-1" type="highway.footway">
        <lane id="-37415994_0" index="0" allow="pedestrian" speed="8.33" length="1.43" shape="743.35,915.62 743.67,917.02"/>
    </edge>
    <edge id="-37593790#0" from="633292230" to="440696682" priority="-1" type="highway.footway">
        <lane id="-37593790#0_0" index="0" allow="pedestrian" speed="8.33" length="14.70" shape="749.15,850.58 763.25,846.44"/>
    </edge>
    <edge id="-37593790#1" from="450519041" to="633292230" priority="-1" type="highway.footway">
        <lane id="-37593790#1_0" index="0" allow="pedestrian" speed="8.33" length="7.39" shape="733.18,855.48 740.23,853.28"/>
    </edge>
    <edge id="-37593791#0" from="442839521" to="440696683" priority="-1" type="highway.footway">
        <lane id="-37593791#0_0" index="0" allow="pedestrian" speed="8.33" length="17.41" shape="772.13,727.05 767.31,710.32"/>
    </edge>
    <edge id="-37593791#1" from="307961027" to="442839521" priority="-1" type="highway.footway" shape="776.82,728.68 771.60,730.80 771.25,729.77">
        <lane id="-37593791#1_0" index="0" allow="pedestrian" speed="8.33" length="10.50" shape="776.22,727.20 766.49,731.15"/>
    </edge>
    <edge id="-37601917" from="429587921" to="429587902" priority="-1" type="highway.footway">
        <lane id="-37601917_0" index="0" allow="pedestrian" speed="8.33" length="3.89" shape="671.37,930.63 675.03,929.32"/>
    </edge>
    <edge id="-37601918" from="440765482" to="440765481" priority="-1" type="highway.service" shape="822.66,935.39 847.28,930.47 854.71,933.57">
        <lane id="-37601918_0" index="0" allow="delivery" speed="5.56" length="26.56" shape="822.97,936.96 847.11,932.13 848.91,932.88"/>
    </edge>
    <edge id="-37752125#0" from="442839558" to="442839529" priority="-1" type="highway.service" shape="766.19,732.85 763.10,725.70 748.70,731.17 754.72,746.92 759.27,759.09">
        <lane id="-37752125#0_0" index="0" allow="delivery" speed="5.56" length="49.46" shape="765.64,727.55 763.96,723.66 746.63,730.24 753.22,747.49 756.10,755.18"/>
    </edge>
    <edge id="-37752125#1" from="442839527" to="442839558" priority="-1" type="highway.service">
        <lane id="-37752125#1_0" index="0" allow="delivery" speed="5.56" length="10.23" shape="773.79,748.33 770.16,738.77"/>
    </edge>
    <edge id="-37752126#0" from="442839558" to="442839576" priority="-1" type="highway.footway">
        <lane id="-37752126#0_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="771.68,735.27 771.88,735.30"/>
    </edge>
    <edge id="-37752126#1" from="442839521" to="442839558" priority="-1" type="highway.footway">
        <lane id="-37752126#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="768.98,729.28 768.81,729.38"/>
    </edge>
    <edge id="-38167738#0" from="1424270250" to="269964106" priority="-1" type="highway.residential">
        <lane id="-38167738#0_0" index="0" allow="pedestrian" speed="13.89" length="7.45" width="2.00" shape="797.04,938.60 799.53,945.62"/>
        <lane id="-38167738#0_1" index="1" disallow="pedestrian" speed="13.89" length="7.45" shape="799.49,937.73 801.98,944.76"/>
    </edge>
    <edge id="-38167738#1" from="436828502" to="1424270250" priority="-1" type="highway.residential">
        <lane id="-38167738#1_0" index="0" allow="pedestrian" speed="13.89" length="29.21" width="2.00" shape="784.76,901.78 793.92,929.52"/>
        <lane id="-38167738#1_1" index="1" disallow="pedestrian" speed="13.89" length="29.21" shape="787.23,900.96 796.39,928.70"/>
    </edge>
    <edge id="-38167738#2" from="293696530" to="436828502" priority="-1" type="highway.residential">
        <lane id="-38167738#2_0" index="0" allow="pedestrian" speed="13.89" length="3.42" width="2.00" shape="780.74,889.60 781.81,892.85"/>
        <lane id="-38167738#2_1" index="1" disallow="pedestrian" speed="13.89" length="3.42" shape="783.21,888.79 784.28,892.04"/>
    </edge>
    <edge id="-38167738#3" from="440696682" to="293696530" priority="-1" type="highway.residential">
        <lane id="-38167738#3_0" index="0" allow="pedestrian" speed="13.89" length="33.91" width="2.00" shape="766.78,848.59 777.74,880.68"/>
        <lane id="-38167738#3_1" index="1" disallow="pedestrian" speed="13.89" length="33.91" shape="769.24,847.75 780.20,879.84"/>
    </edge>
    <edge id="-38167738#4" from="291185143" to="440696682" priority="-1" type="highway.residential">
        <lane id="-38167738#4_0" index="0" allow="pedestrian" speed="13.89" length="37.95" width="2.00" shape="752.23,803.55 763.83,839.68"/>
        <lane id="-38167738#4_1" index="1" disallow="pedestrian" speed="13.89" length="37.95" shape="754.71,802.75 766.31,838.89"/>
    </edge>
    <edge id="-38167738#5" from="293695864" to="291185143" priority="-1" type="highway.residential">
        <lane id="-38167738#5_0" index="0" allow="pedestrian" speed="13.89" length="0.43" width="2.00" shape="749.21,794.28 749.34,794.69"/>
        <lane id="-38167738#5_1" index="1" disallow="pedestrian" speed="13.89" length="0.43" shape="751.67,793.46 751.81,793.87"/>
    </edge>
    <edge id="-38167738#6" from="1424274807" to="293695864" priority="-1" type="highway.residential">
        <lane id="-38167738#6_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.00" shape="746.77,786.87 746.83,787.06"/>
        <lane id="-38167738#6_1" index="1" disallow="pedestrian" speed="13.89" length="0.20" shape="749.25,786.06 749.31,786.25"/>
    </edge>
    <edge id="-38167738#7" from="291185412" to="1424274807" priority="-1" type="highway.residential">
        <lane id="-38167738#7_0" index="0" allow="pedestrian" speed="13.89" length="9.93" width="2.00" shape="741.38,770.19 744.43,779.63"/>
        <lane id="-38167738#7_1" index="1" disallow="pedestrian" speed="13.89" length="9.93" shape="743.85,769.39 746.91,778.83"/>
    </edge>
    <edge id="-38167738#8" from="cluster_269964112_269964114" to="291185412" priority="-1" type="highway.residential" shape="727.75,718.60 743.98,764.58">
        <lane id="-38167738#8_0" index="0" allow="pedestrian" speed="13.89" length="36.60" width="2.00" shape="726.26,727.01 738.45,761.52"/>
        <lane id="-38167738#8_1" index="1" disallow="pedestrian" speed="13.89" length="36.60" shape="728.72,726.14 740.90,760.65"/>
    </edge>
    <edge id="-38167741#1" from="36854115" to="cluster_269964112_269964114" priority="-1" type="highway.residential" shape="714.39,677.58 724.26,707.34">
        <lane id="-38167741#1_0" index="0" allow="pedestrian" speed="8.33" length="18.95" width="2.00" shape="711.94,683.53 717.90,701.52"/>
        <lane id="-38167741#1_1" index="1" disallow="pedestrian" speed="8.33" length="18.95" shape="714.41,682.71 720.37,700.70"/>
    </edge>
    <edge id="-38167741#2" from="36854116" to="36854115" priority="-1" type="highway.residential" shape="690.01,602.61 706.07,653.23 714.39,677.58">
        <lane id="-38167741#2_0" index="0" allow="pedestrian" speed="8.33" length="67.38" width="2.00" shape="688.14,610.59 702.08,654.54 708.97,674.70"/>
        <lane id="-38167741#2_1" index="1" disallow="pedestrian" speed="8.33" length="67.38" shape="690.61,609.80 704.55,653.73 711.43,673.85"/>
    </edge>
    <edge id="-38167741#3" from="cluster_339975567_43242046" to="36854116" priority="-1" type="highway.residential" shape="664.75,529.38 677.17,566.13 690.01,602.61">
        <lane id="-38167741#3_0" index="0" allow="pedestrian" speed="8.33" length="63.16" width="2.00" shape="663.06,537.49 673.20,567.50 683.66,597.21"/>
        <lane id="-38167741#3_1" index="1" disallow="pedestrian" speed="8.33" length="63.16" shape="665.52,536.66 675.66,566.65 686.11,596.35"/>
    </edge>
    <edge id="-38167741#5" from="269964113" to="cluster_339975567_43242046" priority="-1" type="highway.residential" shape="643.91,481.16 663.90,526.13">
        <lane id="-38167741#5_0" index="0" allow="pedestrian" speed="8.33" length="36.36" width="2.00" shape="643.56,490.72 658.33,523.94"/>
        <lane id="-38167741#5_1" index="1" disallow="pedestrian" speed="8.33" length="36.36" shape="645.94,489.66 660.71,522.88"/>
    </edge>
    <edge id="-38227185" from="440696681" to="450519041" priority="-1" type="highway.steps">
        <lane id="-38227185_0" index="0" allow="pedestrian" speed="1.39" length="3.18" shape="729.88,856.54 732.91,855.57"/>
    </edge>
    <edge id="-38306209" from="429587901" to="429587906" priority="-1" type="highway.steps">
        <lane id="-38306209_0" index="0" allow="pedestrian" speed="1.39" length="4.13" shape="678.87,934.34 680.15,938.27"/>
    </edge>
    <edge id="-39085064" from="467011004" to="467011002" priority="-1" type="highway.footway" shape="940.97,670.46 987.18,664.03 1043.71,661.50">
        <lane id="-39085064_0" index="0" allow="pedestrian" speed="8.33" length="88.71" shape="948.52,671.03 987.33,665.63 1036.80,663.41"/>
    </edge>
    <edge id="-4304448#1" from="34677652" to="cluster_26153648_34043448" priority="-1" type="highway.residential" shape="1008.35,860.15 979.69,863.55">
        <lane id="-4304448#1_0" index="0" allow="pedestrian" speed="8.33" length="15.92" width="2.00" shape="1002.68,856.59 986.87,858.47"/>
        <lane id="-4304448#1_1" index="1" disallow="pedestrian" speed="8.33" length="15.92" shape="1002.99,859.17 987.18,861.05"/>
    </edge>
    <edge id="-44068783" from="560140375" to="560140373" priority="-1" type="highway.service" shape="1174.29,766.11 1212.88,759.16 1208.59,635.53">
        <lane id="-44068783_0" index="0" allow="delivery" speed="5.56" length="158.81" shape="1174.57,767.68 1214.53,760.49 1210.43,642.35"/>
    </edge>
    <edge id="-44419041" from="564631547" to="564631546" priority="-1" type="highway.service">
        <lane id="-44419041_0" index="0" allow="delivery" speed="5.56" length="62.57" shape="892.82,941.03 951.35,963.15"/>
    </edge>
    <edge id="-47328513" from="602783338" to="36854120" priority="-1" type="highway.path">
        <lane id="-47328513_0" index="0" allow="pedestrian" speed="2.78" length="13.87" shape="764.73,680.77 761.54,667.27"/>
    </edge>
    <edge id="-49042723#0" from="622336955" to="622336943" priority="-1" type="highway.footway" shape="1252.69,430.37 1261.25,430.84 1267.69,437.13 1259.54,449.39">
        <lane id="-49042723#0_0" index="0" allow="pedestrian" speed="8.33" length="23.15" shape="1257.28,432.22 1260.56,432.40 1265.62,437.35 1258.54,448.00"/>
    </edge>
    <edge id="-49042723#1" from="622336960" to="622336955" priority="-1" type="highway.footway">
        <lane id="-49042723#1_0" index="0" allow="pedestrian" speed="8.33" length="15.44" shape="1232.48,430.85 1247.90,431.71"/>
    </edge>
    <edge id="-49042724" from="622336943" to="277697625" priority="-1" type="highway.steps">
        <lane id="-49042724_0" index="0" allow="pedestrian" speed="1.39" length="0.47" shape="1258.13,448.43 1257.74,448.70"/>
    </edge>
    <edge id="-49042726#0" from="622336972" to="622336968" priority="-1" type="highway.footway">
        <lane id="-49042726#0_0" index="0" allow="pedestrian" speed="8.33" length="12.89" shape="1245.65,425.23 1232.78,424.47"/>
    </edge>
    <edge id="-49042726#1" from="622336980" to="622336972" priority="-1" type="highway.footway">
        <lane id="-49042726#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="1251.76,425.60 1251.56,425.59"/>
    </edge>
    <edge id="-49042726#2" from="622336990" to="622336980" priority="-1" type="highway.footway" shape="1268.78,404.20 1267.33,421.63 1266.89,428.10 1252.85,427.27">
        <lane id="-49042726#2_0" index="0" allow="pedestrian" speed="8.33" length="23.46" shape="1266.63,410.75 1265.73,421.50 1265.40,426.41 1257.66,425.95"/>
    </edge>
    <edge id="-49042727" from="622336999" to="622336972" priority="-1" type="highway.footway" shape="1251.75,402.83 1250.55,421.37 1250.30,427.11">
        <lane id="-49042727_0" index="0" allow="pedestrian" speed="8.33" length="12.86" shape="1249.72,409.46 1248.95,421.28 1248.91,422.29"/>
    </edge>
    <edge id="-49042728" from="622336955" to="622336980" priority="-1" type="highway.steps">
        <lane id="-49042728_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="1254.36,429.01 1254.37,428.81"/>
    </edge>
    <edge id="-49047248" from="277697630" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="1238.13,465.81 1232.62,471.85 1227.49,475.02 1222.39,476.40 1215.63,476.55 1212.41,476.65">
        <lane id="-49047248_0" index="0" allow="pedestrian" speed="8.33" length="18.34" shape="1233.49,468.53 1231.59,470.61 1226.85,473.54 1222.16,474.80 1217.07,474.92"/>
    </edge>
    <edge id="-49844607" from="633292230" to="293696007" priority="-1" type="highway.footway">
        <lane id="-49844607_0" index="0" allow="pedestrian" speed="8.33" length="7.75" shape="744.30,845.30 741.82,837.95"/>
    </edge>
    <edge id="-50005239#0" from="622336960" to="277697623" priority="-1" type="highway.service" shape="1227.80,428.99 1227.56,436.76 1231.35,443.58 1241.53,452.22">
        <lane id="-50005239#0_0" index="0" allow="delivery" speed="5.56" length="20.79" shape="1226.05,433.72 1225.95,437.15 1230.09,444.61 1236.81,450.32"/>
    </edge>
    <edge id="-50005239#1" from="622336968" to="622336960" priority="-1" type="highway.service">
        <lane id="-50005239#1_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="1226.30,427.19 1226.29,427.39"/>
    </edge>
    <edge id="-50005239#2" from="277697633" to="622336968" priority="-1" type="highway.service" shape="1229.47,401.02 1229.09,407.88 1227.99,425.79">
        <lane id="-50005239#2_0" index="0" allow="delivery" speed="5.56" length="13.31" shape="1227.50,407.71 1226.68,420.99"/>
    </edge>
    <edge id="-5088373#0" from="34677731" to="34677711" priority="-1" type="highway.residential">
        <lane id="-5088373#0_0" index="0" allow="pedestrian" speed="8.33" length="139.75" width="2.00" shape="1202.05,390.60 1070.92,342.26"/>
        <lane id="-5088373#0_1" index="1" disallow="pedestrian" speed="8.33" length="139.75" shape="1201.15,393.04 1070.03,344.70"/>
    </edge>
    <edge id="-5088373#1" from="277697633" to="34677731" priority="-1" type="highway.residential">
        <lane id="-5088373#1_0" index="0" allow="pedestrian" speed="8.33" length="8.70" width="2.00" shape="1225.86,396.26 1217.25,395.02"/>
        <lane id="-5088373#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.70" shape="1225.49,398.83 1216.88,397.59"/>
    </edge>
    <edge id="-5088373#2" from="622336999" to="277697633" priority="-1" type="highway.residential">
        <lane id="-5088373#2_0" index="0" allow="pedestrian" speed="8.33" length="12.90" width="2.00" shape="1247.49,398.27 1234.63,397.23"/>
        <lane id="-5088373#2_1" index="1" disallow="pedestrian" speed="8.33" length="12.90" shape="1247.28,400.86 1234.42,399.82"/>
    </edge>
    <edge id="-5088373#3" from="622336990" to="622336999" priority="-1" type="highway.residential">
        <lane id="-5088373#3_0" index="0" allow="pedestrian" speed="8.33" length="7.59" width="2.00" shape="1264.42,399.64 1256.85,399.03"/>
        <lane id="-5088373#3_1" index="1" disallow="pedestrian" speed="8.33" length="7.59" shape="1264.21,402.23 1256.64,401.62"/>
    </edge>
    <edge id="-5088373#4" from="35510535" to="622336990" priority="-1" type="highway.residential">
        <lane id="-5088373#4_0" index="0" allow="pedestrian" speed="8.33" length="12.91" width="2.00" shape="1286.66,401.44 1273.80,400.40"/>
        <lane id="-5088373#4_1" index="1" disallow="pedestrian" speed="8.33" length="12.91" shape="1286.45,404.04 1273.59,402.99"/>
    </edge>
    <edge id="-5229164#0" from="34814866" to="34814874" priority="-1" type="highway.residential" shape="614.05,400.06 756.04,311.95 790.62,290.88">
        <lane id="-5229164#0_0" index="0" allow="pedestrian" speed="8.33" length="198.96" width="2.00" shape="623.59,399.08 758.24,315.53 792.81,294.47"/>
        <lane id="-5229164#0_1" index="1" disallow="pedestrian" speed="8.33" length="198.96" shape="622.22,396.88 756.88,313.31 791.45,292.25"/>
    </edge>
    <edge id="-5229164#1" from="27557122" to="34814866" priority="-1" type="highway.residential" shape="0.00,748.25 87.24,715.46 138.65,690.58 272.56,610.52 327.14,577.07 340.02,569.19 409.04,526.90 440.71,507.26 559.80,433.60 614.05,400.06">
        <lane id="-5229164#1_0" index="0" allow="pedestrian" speed="8.33" length="700.31" width="2.00" shape="1.48,752.18 88.90,719.32 140.65,694.28 274.74,614.11 329.33,580.65 342.21,572.77 411.24,530.48 442.92,510.83 562.01,437.17 609.69,407.69"/>
        <lane id="-5229164#1_1" index="1" disallow="pedestrian" speed="8.33" length="700.31" shape="0.56,749.75 87.87,716.93 139.41,691.99 273.39,611.89 327.98,578.43 340.86,570.55 409.88,528.26 441.55,508.62 560.64,434.96 608.32,405.48"/>
    </edge>
    <edge id="-5237595" from="36854116" to="28142772" priority="-1" type="highway.residential">
        <lane id="-5237595_0" index="0" allow="pedestrian" speed="8.33" length="187.68" width="2.00" shape="698.20,604.18 875.22,541.85"/>
        <lane id="-5237595_1" index="1" disallow="pedestrian" speed="8.33" length="187.68" shape="697.33,601.73 874.36,539.39"/>
    </edge>
    <edge id="-5237597" from="36854120" to="36854115" priority="-1" type="highway.service">
        <lane id="-5237597_0" index="0" allow="delivery" speed="5.56" length="36.54" shape="755.51,663.77 720.47,674.12"/>
    </edge>
    <edge id="-52572950#0" from="667901706" to="293696356" priority="-1" type="highway.path" shape="659.70,925.48 658.49,933.31 652.93,936.73 651.13,938.60">
        <lane id="-52572950#0_0" index="0" allow="pedestrian" speed="2.78" length="0.20" shape="651.84,935.55 651.70,935.70"/>
    </edge>
    <edge id="-52572950#1" from="667901708" to="667901706" priority="-1" type="highway.path" shape="664.44,920.51 660.52,923.96 659.70,925.48">
        <lane id="-52572950#1_0" index="0" allow="pedestrian" speed="2.78" length="0.20" shape="659.32,922.81 659.23,922.98"/>
    </edge>
    <edge id="-52572951#0" from="667901703" to="667901709" priority="-1" type="highway.footway" shape="668.84,962.46 669.06,963.77 674.36,980.64 679.07,992.68">
        <lane id="-52572951#0_0" index="0" allow="pedestrian" speed="8.33" length="20.35" shape="668.61,967.69 672.85,981.17 675.11,986.96"/>
    </edge>
    <edge id="-52572951#1" from="667901706" to="667901703" priority="-1" type="highway.footway" shape="659.70,925.48 661.50,929.65 661.25,932.17 663.34,944.54 667.28,958.20 668.84,962.46">
        <lane id="-52572951#1_0" index="0" allow="pedestrian" speed="8.33" length="21.41" shape="660.56,937.69 661.78,944.90 665.69,958.45"/>
    </edge>
    <edge id="-5563258#0" from="cluster_270703615_622360014" to="34677731" priority="-1" type="highway.footway" shape="1211.52,461.50 1208.96,423.05 1206.67,417.04 1210.93,398.35">
        <lane id="-5563258#0_0" index="0" allow="pedestrian" speed="8.33" length="52.26" shape="1212.79,456.47 1210.54,422.70 1208.34,416.92 1211.06,405.00"/>
    </edge>
    <edge id="-5563258#2" from="634580663" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="1212.47,508.05 1212.41,476.65">
        <lane id="-5563258#2_0" index="0" allow="pedestrian" speed="8.33" length="23.55" shape="1214.06,504.81 1214.02,481.25"/>
    </edge>
    <edge id="-5724307" from="cluster_339975567_43242046" to="43242043" priority="-1" type="highway.residential" shape="664.75,529.38 849.64,465.54 856.44,463.36">
        <lane id="-5724307_0" index="0" allow="pedestrian" speed="8.33" length="187.91" width="2.00" shape="673.01,530.97 850.61,469.65"/>
        <lane id="-5724307_1" index="1" disallow="pedestrian" speed="8.33" length="187.91" shape="672.16,528.51 849.81,467.17"/>
    </edge>
    <edge id="-5724308#0" from="278878848" to="43242031" priority="-1" type="highway.residential">
        <lane id="-5724308#0_0" index="0" allow="pedestrian" speed="8.33" length="73.66" width="2.00" shape="978.53,426.31 1048.33,402.78"/>
        <lane id="-5724308#0_1" index="1" disallow="pedestrian" speed="8.33" length="73.66" shape="977.70,423.85 1047.50,400.32"/>
    </edge>
    <edge id="-5724308#1" from="70936994" to="278878848" priority="-1" type="highway.residential">
        <lane id="-5724308#1_0" index="0" allow="pedestrian" speed="8.33" length="46.81" width="2.00" shape="925.32,444.36 969.65,429.31"/>
        <lane id="-5724308#1_1" index="1" disallow="pedestrian" speed="8.33" length="46.81" shape="924.49,441.90 968.81,426.85"/>
    </edge>
    <edge id="-5724308#2" from="43242035" to="70936994" priority="-1" type="highway.residential">
        <lane id="-5724308#2_0" index="0" allow="pedestrian" speed="8.33" length="45.82" width="2.00" shape="873.31,462.56 916.56,447.40"/>
        <lane id="-5724308#2_1" index="1" disallow="pedestrian" speed="8.33" length="45.82" shape="872.45,460.11 915.70,444.95"/>
    </edge>
    <edge id="-58149866#0" from="721437426" to="445067630" priority="-1" type="highway.path" shape="1326.34,892.82 1371.56,889.10 1421.72,892.73">
        <lane id="-58149866#0_0" index="0" allow="pedestrian" speed="2.78" length="93.39" shape="1328.49,894.25 1371.57,890.70 1421.60,894.33"/>
    </edge>
    <edge id="-58149866#1" from="765703090" to="721437426" priority="-1" type="highway.path" shape="1046.90,998.44 1080.36,966.58 1101.64,955.35 1179.25,933.99 1214.19,930.04 1275.75,914.75 1326.34,892.82">
        <lane id="-58149866#1_0" index="0" allow="pedestrian" speed="2.78" length="289.69" shape="1050.21,997.49 1081.30,967.89 1102.23,956.85 1179.55,935.57 1214.47,931.62 1276.26,916.27 1316.71,898.74"/>
    </edge>
    <edge id="-61284122" from="721437426" to="765703090" priority="-1" type="highway.path" shape="1326.34,892.82 1306.15,888.11 1275.48,893.45 1238.46,900.70 1208.18,903.53 1178.66,903.72 1146.00,908.66 1101.76,915.18 1096.34,926.89 1081.71,929.25 1069.38,925.10 1054.19,926.31 1038.43,929.73 1033.14,985.30 1046.90,998.44">
        <lane id="-61284122_0" index="0" allow="pedestrian" speed="2.78" length="364.59" shape="1315.81,888.72 1306.20,886.48 1275.19,891.88 1238.23,899.11 1208.10,901.93 1178.53,902.12 1145.76,907.08 1100.67,913.72 1095.25,925.45 1081.85,927.61 1069.58,923.48 1053.96,924.72 1036.95,928.41 1031.47,985.92 1043.59,997.49"/>
    </edge>
    <edge id="-66654719#0" from="853135513" to="806386164" priority="-1" type="highway.footway">
        <lane id="-66654719#0_0" index="0" allow="pedestrian" speed="8.33" length="1.05" shape="1255.64,528.40 1255.67,527.35"/>
    </edge>
    <edge id="-66654719#1" from="513585702" to="853135513" priority="-1" type="highway.footway" shape="1344.00,553.38 1321.94,550.32 1284.60,549.17 1253.43,548.22 1253.92,532.42">
        <lane id="-66654719#1_0" index="0" allow="pedestrian" speed="8.33" length="98.10" shape="1344.22,551.80 1322.07,548.72 1284.65,547.57 1255.08,546.67 1255.35,537.96"/>
    </edge>
    <edge id="-71763552" from="853135516" to="853135507" priority="-1" type="highway.footway">
        <lane id="-71763552_0" index="0" allow="pedestrian" speed="8.33" length="14.81" shape="1234.21,533.75 1248.97,534.83"/>
    </edge>
    <edge id="-71763553" from="853135507" to="853135513" priority="-1" type="highway.footway">
        <lane id="-71763553_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="1249.43,534.90 1249.62,534.87"/>
    </edge>
    <edge id="-7782975#0" from="293696357" to="26189946" priority="-1" type="highway.residential" shape="669.80,996.09 615.61,1018.85 570.21,1035.41 437.73,1079.29">
        <lane id="-7782975#0_0" index="0" allow="pedestrian" speed="8.33" length="242.01" width="2.00" shape="664.09,993.93 614.08,1014.94 568.83,1031.44 436.41,1075.30"/>
        <lane id="-7782975#0_1" index="1" disallow="pedestrian" speed="8.33" length="242.01" shape="665.10,996.33 615.03,1017.36 569.68,1033.90 437.23,1077.77"/>
    </edge>
    <edge id="-7782975#1" from="667901709" to="293696357" priority="-1" type="highway.residential">
        <lane id="-7782975#1_0" index="0" allow="pedestrian" speed="8.33" length="0.33" width="2.00" shape="673.11,990.40 672.80,990.51"/>
        <lane id="-7782975#1_1" index="1" disallow="pedestrian" speed="8.33" length="0.33" shape="674.01,992.84 673.70,992.95"/>
    </edge>
    <edge id="-7782975#2" from="269964106" to="667901709" priority="-1" type="highway.residential" shape="806.45,952.59 797.61,953.16 679.07,992.68">
        <lane id="-7782975#2_0" index="0" allow="pedestrian" speed="8.33" length="121.25" width="2.00" shape="797.32,948.97 796.80,949.00 681.95,987.29"/>
        <lane id="-7782975#2_1" index="1" disallow="pedestrian" speed="8.33" length="121.25" shape="797.50,951.56 797.30,951.58 682.77,989.76"/>
    </edge>
    <edge id="-7782975#3" from="26189950" to="269964106" priority="-1" type="highway.residential" shape="839.54,953.73 833.59,952.68 824.89,951.39 815.95,951.73 806.45,952.59">
        <lane id="-7782975#3_0" index="0" allow="pedestrian" speed="8.33" length="23.27" width="2.00" shape="837.86,949.17 834.26,948.53 825.12,947.18 815.68,947.54 814.42,947.65"/>
        <lane id="-7782975#3_1" index="1" disallow="pedestrian" speed="8.33" length="23.27" shape="837.41,951.73 833.85,951.10 824.98,949.79 815.85,950.13 814.65,950.24"/>
    </edge>
    <edge id="-7782975#4" from="53251264" to="26189950" priority="-1" type="highway.residential" shape="945.19,997.37 853.56,958.18 846.72,955.54 839.54,953.73">
        <lane id="-7782975#4_0" index="0" allow="pedestrian" speed="8.33" length="102.33" width="2.00" shape="941.91,991.40 855.14,954.29 847.99,951.53 847.51,951.41"/>
        <lane id="-7782975#4_1" index="1" disallow="pedestrian" speed="8.33" length="102.33" shape="940.88,993.79 854.16,956.70 847.21,954.01 846.87,953.93"/>
    </edge>
    <edge id="-8013387" from="34677738" to="34677731" priority="-1" type="highway.residential">
        <lane id="-8013387_0" index="0" allow="pedestrian" speed="8.33" length="58.18" width="2.00" shape="1194.99,330.89 1204.91,388.21"/>
        <lane id="-8013387_1" index="1" disallow="pedestrian" speed="8.33" length="58.18" shape="1197.55,330.44 1207.47,387.77"/>
    </edge>
    <edge id="-8034799#0" from="1476473564" to="34677652" priority="-1" type="highway.residential">
        <lane id="-8034799#0_0" index="0" allow="pedestrian" speed="8.33" length="16.77" width="2.00" shape="1013.68,833.12 1007.96,848.89"/>
        <lane id="-8034799#0_1" index="1" disallow="pedestrian" speed="8.33" length="16.77" shape="1016.12,834.00 1010.41,849.77"/>
    </edge>
    <edge id="-8034799#1" from="1476473559" to="1476473564" priority="-1" type="highway.residential">
        <lane id="-8034799#1_0" index="0" allow="pedestrian" speed="8.33" length="8.76" width="2.00" shape="1020.11,815.65 1017.06,823.86"/>
        <lane id="-8034799#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.76" shape="1022.54,816.55 1019.49,824.76"/>
    </edge>
    <edge id="-8034799#2" from="1835408176" to="1476473559" priority="-1" type="highway.residential">
        <lane id="-8034799#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="1023.33,806.61 1023.27,806.81"/>
        <lane id="-8034799#2_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" shape="1025.81,807.40 1025.74,807.59"/>
    </edge>
    <edge id="-8034799#3" from="34677659" to="1835408176" priority="-1" type="highway.residential">
        <lane id="-8034799#3_0" index="0" allow="pedestrian" speed="8.33" length="25.78" width="2.00" shape="1033.88,773.34 1026.09,797.92"/>
        <lane id="-8034799#3_1" index="1" disallow="pedestrian" speed="8.33" length="25.78" shape="1036.35,774.13 1028.57,798.70"/>
    </edge>
    <edge id="-8034799#4" from="1367507447" to="34677659" priority="-1" type="highway.residential">
        <lane id="-8034799#4_0" index="0" allow="pedestrian" speed="8.33" length="84.87" width="2.00" shape="1038.71,681.74 1035.36,766.54"/>
        <lane id="-8034799#4_1" index="1" disallow="pedestrian" speed="8.33" length="84.87" shape="1041.31,681.84 1037.96,766.64"/>
    </edge>
    <edge id="-8034799#5" from="467011002" to="1367507447" priority="-1" type="highway.residential">
        <lane id="-8034799#5_0" index="0" allow="pedestrian" speed="8.33" length="5.87" width="2.00" shape="1039.31,666.48 1039.08,672.35"/>
        <lane id="-8034799#5_1" index="1" disallow="pedestrian" speed="8.33" length="5.87" shape="1041.91,666.58 1041.68,672.45"/>
    </edge>
    <edge id="-8034799#6" from="cluster_26153656_34673725" to="467011002" priority="-1" type="highway.residential" shape="1044.69,632.18 1043.71,661.50">
        <lane id="-8034799#6_0" index="0" allow="pedestrian" speed="8.33" length="17.46" width="2.00" shape="1040.24,639.61 1039.66,657.06"/>
        <lane id="-8034799#6_1" index="1" disallow="pedestrian" speed="8.33" length="17.46" shape="1042.84,639.70 1042.25,657.15"/>
    </edge>
    <edge id="103268088#0" from="1192507866" to="1356135515" priority="-1" type="highway.service">
        <lane id="103268088#0_0" index="0" allow="delivery" speed="5.56" length="41.71" shape="1067.46,788.65 1073.50,829.93"/>
    </edge>
    <edge id="103268088#1" from="1356135515" to="260700546" priority="-1" type="highway.service">
        <lane id="103268088#1_0" index="0" allow="delivery" speed="5.56" length="4.35" shape="1074.86,839.22 1075.48,843.53"/>
    </edge>
    <edge id="108892340#0" from="53251264" to="564631546" priority="-1" type="highway.tertiary">
        <lane id="108892340#0_0" index="0" allow="pedestrian" speed="13.89" length="25.67" width="2.00" shape="951.06,993.90 960.40,969.99"/>
        <lane id="108892340#0_1" index="1" disallow="pedestrian" speed="13.89" length="25.67" shape="948.63,992.95 957.98,969.04"/>
    </edge>
    <edge id="108892340#1" from="564631546" to="26155586" priority="-1" type="highway.tertiary" shape="958.22,964.03 971.96,929.64 974.43,917.75">
        <lane id="108892340#1_0" index="0" allow="pedestrian" speed="13.89" length="41.51" width="2.00" shape="963.83,961.31 976.00,930.86 977.81,922.11"/>
        <lane id="108892340#1_1" index="1" disallow="pedestrian" speed="13.89" length="41.51" shape="961.41,960.35 973.50,930.10 975.27,921.58"/>
    </edge>
    <edge id="121068757" from="1356130757" to="1356130762" priority="-1" type="highway.footway" shape="1046.30,567.02 1057.49,567.53 1064.38,567.93">
        <lane id="121068757_0" index="0" allow="pedestrian" speed="8.33" length="11.31" shape="1052.99,568.93 1057.41,569.13 1064.29,569.53"/>
    </edge>
    <edge id="121068763" from="1356130767" to="1356130769" priority="-1" type="highway.service">
        <lane id="121068763_0" index="0" allow="delivery" speed="5.56" length="32.16" shape="942.07,560.70 911.38,570.31"/>
    </edge>
    <edge id="121068764" from="1356130728" to="1356130749" priority="-1" type="highway.service" shape="1005.36,622.10 1004.62,590.01 1001.78,585.50 1001.47,579.49">
        <lane id="121068764_0" index="0" allow="delivery" speed="5.56" length="36.79" shape="1006.81,615.36 1006.21,589.53 1003.36,585.00 1003.07,579.41"/>
    </edge>
    <edge id="121068765" from="1356130740" to="1356130726" priority="-1" type="highway.footway" shape="930.18,490.45 934.27,490.01 940.43,489.29">
        <lane id="121068765_0" index="0" allow="pedestrian" speed="8.33" length="7.00" shape="933.67,491.68 934.45,491.60 940.62,490.88"/>
    </edge>
    <edge id="121069898#0" from="1356135515" to="1356135516" priority="-1" type="highway.service">
        <lane id="121069898#0_0" index="0" allow="delivery" speed="5.56" length="15.74" shape="1080.65,835.25 1096.24,833.05"/>
    </edge>
    <edge id="121069898#1" from="1356135516" to="1356135510" priority="-1" type="highway.service" shape="1100.48,830.83 1117.13,828.48 1109.86,787.73">
        <lane id="121069898#1_0" index="0" allow="delivery" speed="5.56" length="56.63" shape="1105.56,831.73 1119.00,829.83 1111.44,787.45"/>
    </edge>
    <edge id="121069900" from="1356135514" to="1356135516" priority="-1" type="highway.footway" shape="1103.40,845.88 1102.12,838.88 1100.48,830.83">
        <lane id="121069900_0" index="0" allow="pedestrian" speed="8.33" length="3.70" shape="1103.76,838.94 1103.69,838.58 1103.03,835.31"/>
    </edge>
    <edge id="122351619" from="1367507447" to="1367507446" priority="-1" type="highway.service">
        <lane id="122351619_0" index="0" allow="delivery" speed="5.56" length="30.93" shape="1036.45,675.35 1005.54,674.17"/>
    </edge>
    <edge id="129013950" from="1424270251" to="1424270250" priority="-1" type="highway.footway">
        <lane id="129013950_0" index="0" allow="pedestrian" speed="8.33" length="56.54" shape="859.51,912.51 805.43,929.02"/>
    </edge>
    <edge id="129014453" from="1424274807" to="1424274808" priority="-1" type="highway.service" shape="749.84,782.71 711.54,795.98 702.91,768.77">
        <lane id="129014453_0" index="0" allow="delivery" speed="5.56" length="59.03" shape="742.92,783.41 712.57,793.93 704.44,768.29"/>
    </edge>
    <edge id="134220300" from="1476473559" to="1476473561" priority="-1" type="highway.service">
        <lane id="134220300_0" index="0" allow="delivery" speed="5.56" length="23.44" shape="1018.03,809.15 994.61,809.91"/>
    </edge>
    <edge id="134220302" from="1476473564" to="1476473555" priority="-1" type="highway.service">
        <lane id="134220302_0" index="0" allow="delivery" speed="5.56" length="16.18" shape="1011.64,826.60 995.47,826.95"/>
    </edge>
    <edge id="136492644" from="1497216952" to="1497216949" priority="-1" type="highway.service" shape="583.78,485.23 603.94,472.98 592.70,451.59 576.04,461.14">
        <lane id="136492644_0" index="0" allow="delivery" speed="5.56" length="73.28" shape="584.61,486.60 606.06,473.57 593.34,449.38 575.24,459.75"/>
    </edge>
    <edge id="159243113" from="34814866" to="63357043" priority="-1" type="highway.residential" shape="614.05,400.06 590.79,329.05 559.58,264.19 532.74,197.70 507.13,129.82 456.20,0.00">
        <lane id="159243113_0" index="0" allow="pedestrian" speed="8.33" length="421.96" width="2.00" shape="615.36,390.56 594.69,327.48 563.42,262.49 536.65,196.17 511.05,128.31 460.11,-1.53"/>
        <lane id="159243113_1" index="1" disallow="pedestrian" speed="8.33" length="421.96" shape="612.89,391.37 592.28,328.45 561.04,263.54 534.23,197.12 508.62,129.25 457.69,-0.58"/>
    </edge>
    <edge id="165574143" from="1771199559" to="34814866" priority="-1" type="highway.residential" shape="655.46,471.05 620.26,412.66 614.05,400.06">
        <lane id="165574143_0" index="0" allow="pedestrian" speed="8.33" length="66.28" width="2.00" shape="654.94,462.05 623.95,410.64 621.23,405.13"/>
        <lane id="165574143_1" index="1" disallow="pedestrian" speed="8.33" length="66.28" shape="652.71,463.39 621.67,411.89 618.90,406.28"/>
    </edge>
    <edge id="166445405" from="1778997184" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="895.43,584.01 912.56,634.18">
        <lane id="166445405_0" index="0" allow="pedestrian" speed="13.89" length="45.77" width="2.00" shape="892.45,585.18 907.26,628.55"/>
        <lane id="166445405_1" index="1" disallow="pedestrian" speed="13.89" length="45.77" shape="894.91,584.34 909.70,627.65"/>
        <lane id="166445405_2" index="2" disallow="pedestrian" speed="13.89" length="45.77" shape="897.94,583.30 912.70,626.55"/>
    </edge>
    <edge id="166445406" from="28142772" to="1778997184" priority="-1" type="highway.primary" spreadType="center" shape="879.79,535.76 895.43,584.00">
        <lane id="166445406_0" index="0" allow="pedestrian" speed="13.89" length="43.24" width="2.00" shape="879.01,543.72 892.34,584.86"/>
        <lane id="166445406_1" index="1" disallow="pedestrian" speed="13.89" length="43.24" shape="881.48,542.92 894.82,584.05"/>
        <lane id="166445406_2" index="2" disallow="pedestrian" speed="13.89" length="43.24" shape="884.52,541.93 897.86,583.07"/>
    </edge>
    <edge id="166445407" from="1778997188" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.secondary" spreadType="center" shape="841.18,675.68 880.19,662.34 919.85,648.50">
        <lane id="166445407_0" index="0" allow="pedestrian" speed="13.89" length="75.34" width="2.00" shape="842.36,678.65 881.23,665.36 913.67,654.05"/>
        <lane id="166445407_1" index="1" disallow="pedestrian" speed="13.89" length="75.34" shape="841.52,676.19 880.38,662.90 912.74,651.62"/>
        <lane id="166445407_2" index="2" disallow="pedestrian" speed="13.89" length="75.34" shape="840.49,673.17 879.34,659.88 911.61,648.62"/>
    </edge>
    <edge id="166445412" from="1356130728" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="1005.29,621.10 984.18,622.61 965.48,625.34 926.11,629.87">
        <lane id="166445412_0" index="0" allow="pedestrian" speed="13.89" length="63.94" width="2.00" shape="1000.62,618.23 983.84,619.42 965.07,622.16 936.83,625.41"/>
        <lane id="166445412_1" index="1" disallow="pedestrian" speed="13.89" length="63.94" shape="1000.80,620.82 984.12,622.01 965.40,624.74 937.27,627.98"/>
        <lane id="166445412_2" index="2" disallow="pedestrian" speed="13.89" length="63.94" shape="1001.03,624.01 984.46,625.19 965.82,627.92 937.81,631.14"/>
    </edge>
    <edge id="177688392" from="260700116" to="979119480" priority="-1" type="highway.footway" shape="956.40,371.69 961.19,367.86 959.42,360.44">
        <lane id="177688392_0" index="0" allow="pedestrian" speed="8.33" length="2.98" shape="961.67,362.97 960.98,360.07"/>
    </edge>
    <edge id="177688397" from="1881108785" to="260700116" priority="-1" type="highway.footway" shape="921.82,341.67 933.42,344.53 940.44,347.66 944.89,348.19 947.62,349.52 949.17,353.32 949.81,357.69 950.48,363.34 950.94,367.89 951.91,370.80 956.40,371.69">
        <lane id="177688397_0" index="0" allow="pedestrian" speed="8.33" length="50.45" shape="921.44,343.22 932.90,346.05 940.01,349.22 944.43,349.75 946.37,350.69 947.62,353.74 948.22,357.90 948.89,363.52 949.37,368.23 950.69,372.19 952.83,372.61"/>
    </edge>
    <edge id="179093197" from="363611097" to="1894312954" priority="-1" type="highway.footway" shape="1277.65,515.82 1273.89,513.25 1232.99,511.65">
        <lane id="179093197_0" index="0" allow="pedestrian" speed="8.33" length="40.73" shape="1278.55,514.50 1274.41,511.67 1238.73,510.27"/>
    </edge>
    <edge id="206498903" from="cluster_26153648_34043448" to="26155586" priority="-1" type="highway.tertiary" spreadType="center" shape="968.94,865.08 969.73,879.74 970.25,918.07">
        <lane id="206498903_0" index="0" allow="pedestrian" speed="13.89" length="42.12" width="2.00" shape="966.06,871.18 966.53,879.85 966.97,912.75"/>
        <lane id="206498903_1" index="1" disallow="pedestrian" speed="13.89" length="42.12" shape="968.66,871.04 969.13,879.76 969.58,913.11"/>
        <lane id="206498903_2" index="2" disallow="pedestrian" speed="13.89" length="42.12" shape="971.86,870.86 972.33,879.66 972.78,913.55"/>
    </edge>
    <edge id="206498911#0" from="34677652" to="247378385" priority="-1" type="highway.residential">
        <lane id="206498911#0_0" index="0" allow="pedestrian" speed="8.33" length="5.59" width="2.00" shape="1019.24,863.06 1024.79,862.38"/>
        <lane id="206498911#0_1" index="1" disallow="pedestrian" speed="8.33" length="5.59" shape="1018.93,860.48 1024.47,859.80"/>
    </edge>
    <edge id="206498911#1" from="247378385" to="260700546" priority="-1" type="highway.residential">
        <lane id="206498911#1_0" index="0" allow="pedestrian" speed="8.33" length="35.29" width="2.00" shape="1039.27,860.40 1074.12,854.86"/>
        <lane id="206498911#1_1" index="1" disallow="pedestrian" speed="8.33" length="35.29" shape="1038.86,857.83 1073.72,852.29"/>
    </edge>
    <edge id="206498911#2" from="260700546" to="1356135514" priority="-1" type="highway.residential">
        <lane id="206498911#2_0" index="0" allow="pedestrian" speed="8.33" length="16.10" width="2.00" shape="1083.43,853.36 1099.32,850.79"/>
        <lane id="206498911#2_1" index="1" disallow="pedestrian" speed="8.33" length="16.10" shape="1083.02,850.80 1098.91,848.23"/>
    </edge>
    <edge id="206498911#3" from="1356135514" to="26153898" priority="-1" type="highway.residential" shape="1103.40,845.88 1420.22,794.71 1423.44,794.19">
        <lane id="206498911#3_0" index="0" allow="pedestrian" speed="8.33" length="319.59" width="2.00" shape="1108.60,849.29 1420.89,798.86 1424.11,798.34"/>
        <lane id="206498911#3_1" index="1" disallow="pedestrian" speed="8.33" length="319.59" shape="1108.19,846.73 1420.48,796.29 1423.70,795.77"/>
    </edge>
    <edge id="22959383" from="1757034233" to="247378385" priority="-1" type="highway.unclassified" shape="1018.54,1048.19 1028.16,1030.67 1026.43,990.31 1026.39,929.99 1032.62,857.20">
        <lane id="22959383_0" index="0" allow="pedestrian" speed="22.22" length="186.61" width="2.00" shape="1022.22,1050.21 1032.41,1031.66 1030.63,990.22 1030.59,930.17 1036.09,865.93"/>
        <lane id="22959383_1" index="1" disallow="pedestrian" speed="22.22" length="186.61" shape="1019.94,1048.96 1029.78,1031.05 1028.03,990.28 1027.99,930.06 1033.50,865.71"/>
    </edge>
    <edge id="23204862" from="cluster_104171179_28142770_28298581_28298587" to="cluster_26153648_34043448" priority="-1" type="highway.tertiary" spreadType="center" shape="918.60,647.94 930.13,675.82 940.94,705.92 951.32,738.89 957.92,765.05 963.02,793.16 965.97,816.41 968.94,865.09">
        <lane id="23204862_0" index="0" allow="pedestrian" speed="13.89" length="204.93" width="2.00" shape="919.59,658.73 927.14,676.97 937.91,706.94 948.24,739.77 954.79,765.73 959.86,793.65 962.79,816.71 965.19,856.13"/>
        <lane id="23204862_1" index="1" disallow="pedestrian" speed="13.89" length="204.93" shape="922.00,657.73 929.57,676.04 940.37,706.11 950.74,739.06 957.34,765.18 962.43,793.25 965.38,816.47 967.79,856.07"/>
        <lane id="23204862_2" index="2" disallow="pedestrian" speed="13.89" length="204.93" shape="924.95,656.51 932.55,674.88 943.41,705.09 953.82,738.18 960.46,764.50 965.59,792.77 968.56,816.17 970.99,856.00"/>
    </edge>
    <edge id="23207363#0" from="cluster_104171179_28142770_28298581_28298587" to="cluster_269964112_269964114" priority="-1" type="highway.secondary" spreadType="center" shape="913.15,632.93 797.50,676.88 723.89,706.41">
        <lane id="23207363#0_0" index="0" allow="pedestrian" speed="13.89" length="188.48" width="2.00" shape="905.45,632.43 796.33,673.90 729.69,700.64"/>
        <lane id="23207363#0_1" index="1" disallow="pedestrian" speed="13.89" length="188.48" shape="906.37,634.86 797.28,676.32 730.66,703.05"/>
        <lane id="23207363#0_2" index="2" disallow="pedestrian" speed="13.89" length="188.48" shape="907.51,637.85 798.44,679.30 731.87,706.01"/>
    </edge>
    <edge id="23207363#1" from="cluster_269964112_269964114" to="293667015" priority="-1" type="highway.secondary" spreadType="center" shape="723.87,706.42 685.60,722.78 646.06,740.67">
        <lane id="23207363#1_0" index="0" allow="pedestrian" speed="13.89" length="72.71" width="2.00" shape="714.55,706.92 684.31,719.86 647.98,736.29"/>
        <lane id="23207363#1_1" index="1" disallow="pedestrian" speed="13.89" length="72.71" shape="715.58,709.31 685.36,722.24 649.05,738.66"/>
        <lane id="23207363#1_2" index="2" disallow="pedestrian" speed="13.89" length="72.71" shape="716.83,712.26 686.64,725.16 650.37,741.57"/>
    </edge>
    <edge id="23207363#2" from="293667015" to="377939393" priority="-1" type="highway.secondary" spreadType="center" shape="646.08,740.66 596.38,761.45 545.98,780.01 533.56,784.36">
        <lane id="23207363#2_0" index="0" allow="pedestrian" speed="13.89" length="117.92" width="2.00" shape="642.26,738.79 595.21,758.47 544.90,777.00 532.50,781.34"/>
        <lane id="23207363#2_1" index="1" disallow="pedestrian" speed="13.89" length="117.92" shape="643.27,741.19 596.16,760.89 545.78,779.44 533.36,783.79"/>
        <lane id="23207363#2_2" index="2" disallow="pedestrian" speed="13.89" length="117.92" shape="644.50,744.14 597.34,763.87 546.86,782.46 534.42,786.81"/>
    </edge>
    <edge id="23209601#0" from="1797730557" to="34673586" priority="-1" type="highway.primary" spreadType="center" shape="1526.81,611.94 1469.19,617.15 1439.18,619.80 1407.20,622.41">
        <lane id="23209601#0_0" index="0" allow="pedestrian" speed="13.89" length="119.92" width="2.00" shape="1526.52,608.76 1468.90,613.97 1438.90,616.62 1407.08,619.21"/>
        <lane id="23209601#0_1" index="1" disallow="pedestrian" speed="13.89" length="119.92" shape="1526.76,611.35 1469.14,616.56 1439.12,619.21 1407.29,621.80"/>
        <lane id="23209601#0_2" index="2" disallow="pedestrian" speed="13.89" length="119.92" shape="1527.04,614.53 1469.42,619.74 1439.40,622.39 1407.55,624.99"/>
    </edge>
    <edge id="23209601#1" from="34673586" to="289047459" priority="-1" type="highway.primary" spreadType="center" shape="1407.19,622.41 1387.30,624.18 1367.56,626.05 1362.81,626.21 1336.31,627.97 1310.71,628.49">
        <lane id="23209601#1_0" index="0" allow="pedestrian" speed="13.89" length="91.83" width="2.00" shape="1406.76,619.24 1387.01,621.00 1367.35,622.86 1362.65,623.01 1336.17,624.77 1315.36,625.20"/>
        <lane id="23209601#1_1" index="1" disallow="pedestrian" speed="13.89" length="91.83" shape="1406.99,621.83 1387.24,623.59 1367.52,625.45 1362.78,625.61 1336.28,627.37 1315.41,627.79"/>
        <lane id="23209601#1_2" index="2" disallow="pedestrian" speed="13.89" length="91.83" shape="1407.28,625.02 1387.54,626.77 1367.72,628.65 1362.94,628.81 1336.42,630.57 1315.48,630.99"/>
    </edge>
    <edge id="23209601#2" from="289047459" to="cluster_26153656_34673725" priority="-1" type="highway.primary" spreadType="center" shape="1310.75,628.49 1178.47,625.76 1111.20,623.52 1045.04,620.17">
        <lane id="23209601#2_0" index="0" allow="pedestrian" speed="13.89" length="253.73" width="2.00" shape="1305.92,625.19 1178.55,622.56 1111.34,620.32 1052.30,617.33"/>
        <lane id="23209601#2_1" index="1" disallow="pedestrian" speed="13.89" length="253.73" shape="1305.87,627.79 1178.48,625.16 1111.23,622.92 1052.27,619.94"/>
        <lane id="23209601#2_2" index="2" disallow="pedestrian" speed="13.89" length="253.73" shape="1305.80,630.99 1178.40,628.36 1111.09,626.12 1052.24,623.14"/>
    </edge>
    <edge id="23209601#3" from="cluster_26153656_34673725" to="1356130728" priority="-1" type="highway.primary" spreadType="center" shape="1044.97,620.17 1005.34,621.10">
        <lane id="23209601#3_0" index="0" allow="pedestrian" speed="13.89" length="26.87" width="2.00" shape="1036.83,617.16 1009.96,617.79"/>
        <lane id="23209601#3_1" index="1" disallow="pedestrian" speed="13.89" length="26.87" shape="1036.89,619.76 1010.02,620.39"/>
        <lane id="23209601#3_2" index="2" disallow="pedestrian" speed="13.89" length="26.87" shape="1036.96,622.96 1010.10,623.59"/>
    </edge>
    <edge id="23335805#0" from="48999821" to="765703076" priority="-1" type="railway.rail" spreadType="center" shape="126.64,2141.25 123.36,2132.33 121.16,2125.24 119.31,2118.98 117.62,2111.96 113.16,2093.36 107.06,2062.98 104.61,2052.40 102.78,2045.38 91.32,2002.80 87.45,1986.06 83.91,1969.32 77.71,1935.61 71.98,1899.39 69.27,1880.70 67.03,1862.07 66.51,1855.18 66.20,1847.83 66.25,1836.81 66.44,1831.72 66.86,1827.13 68.87,1805.22 71.86,1785.33 74.47,1771.64 75.68,1766.33 78.69,1755.57 82.56,1743.38 87.09,1730.68 93.26,1716.03 100.40,1701.92 107.87,1688.52 116.10,1675.29 121.96,1666.78 137.70,1646.54 143.95,1638.96 154.75,1627.72 164.20,1618.59 173.43,1610.80 183.84,1602.70 195.56,1594.22 205.32,1587.79 217.64,1580.35 226.51,1575.25 238.12,1569.39 250.13,1563.98 263.52,1558.70 277.19,1554.09 290.07,1550.40 305.55,1546.85 318.05,1544.43 331.24,1542.55 353.61,1540.45 362.44,1539.72 367.49,1539.31 370.45,1538.95 492.18,1527.85 513.97,1525.96 535.65,1524.78 551.78,1524.59 591.73,1525.28 618.36,1525.64 636.99,1525.25 648.75,1524.49 660.63,1523.23 670.16,1521.69 685.22,1518.88 698.16,1515.98 709.98,1512.76 721.26,1509.06 734.76,1504.01 745.59,1499.24 756.58,1493.89 771.75,1485.80 785.47,1477.25 791.68,1472.91 798.11,1468.36 806.86,1461.92 813.71,1456.54 824.23,1447.39 833.26,1438.09 840.33,1430.14 847.02,1421.77 853.19,1413.03 861.87,1399.58">
        <lane id="23335805#0_0" index="0" allow="rail_electric" speed="83.33" length="1316.32" shape="126.64,2141.25 123.36,2132.33 121.16,2125.24 119.31,2118.98 117.62,2111.96 113.16,2093.36 107.06,2062.98 104.61,2052.40 102.78,2045.38 91.32,2002.80 87.45,1986.06 83.91,1969.32 77.71,1935.61 71.98,1899.39 69.27,1880.70 67.03,1862.07 66.51,1855.18 66.20,1847.83 66.25,1836.81 66.44,1831.72 66.86,1827.13 68.87,1805.22 71.86,1785.33 74.47,1771.64 75.68,1766.33 78.69,1755.57 82.56,1743.38 87.09,1730.68 93.26,1716.03 100.40,1701.92 107.87,1688.52 116.10,1675.29 121.96,1666.78 137.70,1646.54 143.95,1638.96 154.75,1627.72 164.20,1618.59 173.43,1610.80 183.84,1602.70 195.56,1594.22 205.32,1587.79 217.64,1580.35 226.51,1575.25 238.12,1569.39 250.13,1563.98 263.52,1558.70 277.19,1554.09 290.07,1550.40 305.55,1546.85 318.05,1544.43 331.24,1542.55 353.61,1540.45 362.44,1539.72 367.49,1539.31 370.45,1538.95 492.18,1527.85 513.97,1525.96 535.65,1524.78 551.78,1524.59 591.73,1525.28 618.36,1525.64 636.99,1525.25 648.75,1524.49 660.63,1523.23 670.16,1521.69 685.22,1518.88 698.16,1515.98 709.98,1512.76 721.26,1509.06 734.76,1504.01 745.59,1499.24 756.58,1493.89 771.75,1485.80 785.47,1477.25 791.68,1472.91 798.11,1468.36 806.86,1461.92 813.71,1456.54 824.23,1447.39 833.26,1438.09 840.33,1430.14 847.02,1421.77 853.19,1413.03 861.06,1400.83"/>
    </edge>
    <edge id="23335805#1" from="765703076" to="48999923" priority="-1" type="railway.rail" spreadType="center" shape="861.87,1399.58 868.79,1388.94 876.40,1378.54 884.91,1367.80 892.74,1356.93 900.00,1345.74 903.84,1339.15 907.43,1332.44 913.97,1319.33 920.37,1305.58 944.69,1252.71 987.56,1160.80 1009.37,1113.84 1020.22,1090.72 1026.34,1079.78 1032.71,1069.24 1043.63,1054.37 1049.20,1047.27 1055.02,1040.54 1063.28,1032.13 1071.49,1024.10 1085.97,1011.82 1095.35,1004.78 1105.03,998.19 1119.08,989.74 1132.33,982.95 1145.82,977.25 1168.88,968.32 1181.51,963.92 1207.06,955.40">
        <lane id="23335805#1_0" index="0" allow="rail_electric" speed="83.33" length="582.92" shape="862.69,1398.32 868.79,1388.94 876.40,1378.54 884.91,1367.80 892.74,1356.93 900.00,1345.74 903.84,1339.15 907.43,1332.44 913.97,1319.33 920.37,1305.58 944.69,1252.71 987.56,1160.80 1009.37,1113.84 1020.22,1090.72 1026.34,1079.78 1032.71,1069.24 1043.63,1054.37 1049.20,1047.27 1055.02,1040.54 1063.28,1032.13 1071.49,1024.10 1085.97,1011.82 1095.35,1004.78 1105.03,998.19 1119.08,989.74 1132.33,982.95 1145.82,977.25 1168.88,968.32 1181.51,963.92 1205.68,955.86"/>
    </edge>
    <edge id="23335805#2" from="48999923" to="1881838954" priority="-1" type="railway.rail" spreadType="center" shape="1207.06,955.40 1225.37,949.01 1239.32,945.03 1247.91,942.99 1257.18,941.15 1266.16,939.24 1275.49,937.73 1287.84,936.18">
        <lane id="23335805#2_0" index="0" allow="rail_electric" speed="83.33" length="81.66" shape="1208.44,954.92 1225.37,949.01 1239.32,945.03 1247.91,942.99 1257.18,941.15 1266.16,939.24 1275.49,937.73 1287.70,936.20"/>
    </edge>
    <edge id="23335805#3" from="1881838954" to="1881881963" priority="-1" type="railway.rail" spreadType="center" shape="1287.84,936.18 1299.76,934.93 1310.75,933.76 1433.84,919.25 1435.01,919.12 1436.20,919.01 1570.69,906.23 1577.73,905.57">
        <lane id="23335805#3_0" index="0" allow="rail_electric" speed="83.33" length="291.38" shape="1287.98,936.17 1299.76,934.93 1310.75,933.76 1433.84,919.25 1435.01,919.12 1436.20,919.01 1570.69,906.23 1577.73,905.57"/>
    </edge>
    <edge id="24038475#0" from="34677711" to="260700116" priority="-1" type="highway.footway" shape="1061.26,343.17 1051.74,347.09 1030.39,345.47 1027.85,346.79 1012.19,354.78 1006.66,356.45 956.40,371.69">
        <lane id="24038475#0_0" index="0" allow="pedestrian" speed="8.33" length="90.78" shape="1052.27,345.14 1051.48,345.47 1030.06,343.84 1027.12,345.37 1011.59,353.29 1006.20,354.92 965.94,367.12"/>
    </edge>
    <edge id="24038475#1" from="260700116" to="277310879" priority="-1" type="highway.footway">
        <lane id="24038475#1_0" index="0" allow="pedestrian" speed="8.33" length="5.78" shape="956.28,376.68 957.99,382.19"/>
    </edge>
    <edge id="24038475#2" from="277310879" to="278878848" priority="-1" type="highway.footway">
        <lane id="24038475#2_0" index="0" allow="pedestrian" speed="8.33" length="27.95" shape="960.78,391.18 969.08,417.87"/>
    </edge>
    <edge id="24038534#0" from="34677659" to="260700545" priority="-1" type="highway.service">
        <lane id="24038534#0_0" index="0" allow="delivery" speed="5.56" length="19.37" shape="1045.29,773.85 1063.18,781.28"/>
    </edge>
    <edge id="24038534#1" from="260700545" to="271359580" priority="-1" type="highway.service" shape="1066.50,780.93 1111.27,768.66 1111.54,729.37 1126.16,728.47 1126.23,703.92 1153.72,701.59 1170.31,683.13 1172.74,634.48">
        <lane id="24038534#1_0" index="0" allow="delivery" speed="5.56" length="216.21" shape="1071.67,781.17 1112.86,769.88 1113.13,730.88 1127.76,729.97 1127.83,705.39 1154.49,703.13 1171.88,683.78 1174.00,641.35"/>
    </edge>
    <edge id="24396404" from="264778809" to="264778811" priority="-1" type="highway.service" shape="1051.15,471.45 1005.17,472.85 1007.99,519.86">
        <lane id="24396404_0" index="0" allow="delivery" speed="5.56" length="86.25" shape="1044.06,470.07 1003.47,471.30 1006.21,516.86"/>
    </edge>
    <edge id="25068137" from="269964108" to="269964106" priority="-1" type="highway.residential" shape="851.84,1086.85 838.09,1050.44 825.97,1011.46 810.01,964.37 806.45,952.59">
        <lane id="25068137_0" index="0" allow="pedestrian" speed="8.33" length="133.19" width="2.00" shape="855.77,1085.37 842.06,1049.07 829.96,1010.16 814.01,963.09 812.89,959.40"/>
        <lane id="25068137_1" index="1" disallow="pedestrian" speed="8.33" length="133.19" shape="853.34,1086.28 839.60,1049.92 827.49,1010.97 811.53,963.88 810.41,960.15"/>
    </edge>
    <edge id="25068700" from="247378375" to="445100348" priority="-1" type="highway.unclassified" shape="1043.49,1085.68 1043.49,1080.00 1049.89,1067.37 1072.44,1047.86 1081.46,1041.88 1101.75,1029.94 1128.46,1014.37 1175.69,988.27 1192.85,980.23 1201.11,976.95 1211.10,974.47 1222.18,971.83 1237.64,970.13 1284.39,967.52 1284.97,969.86">
        <lane id="25068700_0" index="0" allow="pedestrian" speed="8.33" length="275.04" width="2.00" shape="1047.69,1085.68 1047.69,1081.00 1053.26,1070.01 1074.98,1051.21 1083.69,1045.44 1103.87,1033.56 1130.53,1018.02 1177.60,992.01 1194.52,984.09 1202.40,980.96 1212.09,978.55 1222.90,975.98 1237.99,974.32 1281.15,971.91 1280.89,970.87"/>
        <lane id="25068700_1" index="1" disallow="pedestrian" speed="8.33" length="275.04" shape="1045.09,1085.68 1045.09,1080.38 1051.17,1068.37 1073.41,1049.14 1082.31,1043.24 1102.56,1031.32 1129.25,1015.76 1176.42,989.70 1193.49,981.70 1201.60,978.48 1211.48,976.02 1222.45,973.41 1237.77,971.73 1283.16,969.19 1283.42,970.24"/>
    </edge>
    <edge id="25363135#0" from="35651461" to="276419026" priority="-1" type="highway.residential">
        <lane id="25363135#0_0" index="0" allow="pedestrian" speed="8.33" length="7.49" width="2.00" shape="1044.46,508.12 1043.96,515.60"/>
        <lane id="25363135#0_1" index="1" disallow="pedestrian" speed="8.33" length="7.49" shape="1047.05,508.30 1046.55,515.77"/>
    </edge>
    <edge id="25363135#1" from="276419026" to="1356130757" priority="-1" type="highway.residential">
        <lane id="25363135#1_0" index="0" allow="pedestrian" speed="8.33" length="37.49" width="2.00" shape="1043.54,524.77 1042.26,562.24"/>
        <lane id="25363135#1_1" index="1" disallow="pedestrian" speed="8.33" length="37.49" shape="1046.14,524.85 1044.86,562.33"/>
    </edge>
    <edge id="25363135#2" from="1356130757" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="1046.30,567.02 1044.99,621.17">
        <lane id="25363135#2_0" index="0" allow="pedestrian" speed="8.33" length="42.29" width="2.00" shape="1041.98,571.73 1040.96,614.01"/>
        <lane id="25363135#2_1" index="1" disallow="pedestrian" speed="8.33" length="42.29" shape="1044.58,571.79 1043.56,614.07"/>
    </edge>
    <edge id="25363167" from="cluster_270703615_622360014" to="467106195" priority="-1" type="highway.footway" shape="1211.52,461.50 1178.29,461.38 1162.96,461.27">
        <lane id="25363167_0" index="0" allow="pedestrian" speed="8.33" length="39.03" shape="1206.59,459.88 1178.30,459.78 1167.57,459.70"/>
    </edge>
    <edge id="25446022" from="277310879" to="277310886" priority="-1" type="highway.footway">
        <lane id="25446022_0" index="0" allow="pedestrian" speed="8.33" length="68.20" shape="955.75,386.23 891.70,409.66"/>
    </edge>
    <edge id="25485133#0" from="277697623" to="277697625" priority="-1" type="highway.service" shape="1241.53,452.22 1245.93,450.38 1250.25,450.48 1254.78,452.73">
        <lane id="25485133#0_0" index="0" allow="delivery" speed="5.56" length="5.89" shape="1245.34,452.36 1246.23,451.99 1249.86,452.07 1251.02,452.65"/>
    </edge>
    <edge id="25485133#1" from="277697625" to="277697630" priority="-1" type="highway.service" shape="1254.78,452.73 1257.91,457.07 1258.62,461.82 1256.73,467.17 1252.71,470.64 1246.92,471.77 1241.49,469.77 1238.13,465.81">
        <lane id="25485133#1_0" index="0" allow="delivery" speed="5.56" length="23.17" shape="1256.25,457.50 1256.39,457.69 1256.98,461.66 1255.36,466.24 1251.99,469.15 1247.05,470.11 1242.75,468.53"/>
    </edge>
    <edge id="25485133#2" from="277697630" to="277697623" priority="-1" type="highway.service" shape="1238.13,465.81 1237.03,460.26 1238.51,455.51 1241.53,452.22">
        <lane id="25485133#2_0" index="0" allow="delivery" speed="5.56" length="5.64" shape="1239.09,462.44 1238.68,460.35 1239.72,457.01"/>
    </edge>
    <edge id="25952467" from="1835408176" to="296924344" priority="-1" type="highway.footway" shape="1029.09,802.34 1002.97,801.77 989.33,783.79 969.22,763.06">
        <lane id="25952467_0" index="0" allow="pedestrian" speed="8.33" length="52.50" shape="1021.27,800.57 1003.78,800.19 990.55,782.75 981.41,773.33"/>
    </edge>
    <edge id="26384237#0" from="289047459" to="289047549" priority="-1" type="highway.service">
        <lane id="26384237#0_0" index="0" allow="delivery" speed="5.56" length="22.06" shape="1312.21,622.64 1311.84,600.58"/>
    </edge>
    <edge id="26384237#1" from="289047549" to="806390749" priority="-1" type="highway.service" shape="1310.16,596.00 1310.92,561.87 1284.50,561.39 1264.57,561.03 1263.43,595.44 1291.54,595.78">
        <lane id="26384237#1_0" index="0" allow="delivery" speed="5.56" length="148.00" shape="1311.86,591.37 1312.56,560.30 1284.53,559.79 1263.02,559.40 1261.78,597.02 1291.52,597.38"/>
    </edge>
    <edge id="26384237#2" from="806390749" to="289047549" priority="-1" type="highway.service">
        <lane id="26384237#2_0" index="0" allow="delivery" speed="5.56" length="13.95" shape="1291.52,597.38 1305.47,597.54"/>
    </edge>
    <edge id="26384275#0" from="289047648" to="1894312954" priority="-1" type="highway.service">
        <lane id="26384275#0_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="1231.94,509.66 1231.88,509.85"/>
    </edge>
    <edge id="26384275#1" from="1894312954" to="853135516" priority="-1" type="highway.service" shape="1232.99,511.65 1229.67,526.39 1229.49,531.80">
        <lane id="26384275#1_0" index="0" allow="delivery" speed="5.56" length="12.08" shape="1230.51,515.36 1228.08,526.19 1228.04,527.17"/>
    </edge>
    <edge id="26384275#2" from="853135516" to="289047670" priority="-1" type="highway.service" shape="1229.49,531.80 1228.79,556.97 1228.56,564.88">
        <lane id="26384275#2_0" index="0" allow="delivery" speed="5.56" length="28.24" shape="1227.76,536.60 1227.19,556.93 1226.96,564.83"/>
    </edge>
    <edge id="26384298" from="260700545" to="1192507866" priority="-1" type="highway.service">
        <lane id="26384298_0" index="0" allow="delivery" speed="5.56" length="2.39" shape="1066.61,786.10 1067.39,788.36"/>
    </edge>
    <edge id="26562389#0" from="26189950" to="440765481" priority="-1" type="highway.service">
        <lane id="26562389#0_0" index="0" allow="delivery" speed="5.56" length="11.12" shape="845.92,947.91 852.61,939.02"/>
    </edge>
    <edge id="26562389#1" from="440765481" to="1424270251" priority="-1" type="highway.service">
        <lane id="26562389#1_0" index="0" allow="delivery" speed="5.56" length="12.66" shape="858.35,931.07 865.47,920.61"/>
    </edge>
    <edge id="26562389#2" from="1424270251" to="291185195" priority="-1" type="highway.service">
        <lane id="26562389#2_0" index="0" allow="delivery" speed="5.56" length="4.07" shape="872.87,909.31 874.86,905.76"/>
    </edge>
    <edge id="26562389#3" from="291185195" to="291185192" priority="-1" type="highway.service" shape="874.88,902.47 888.74,875.78 888.86,870.15 878.58,840.44">
        <lane id="26562389#3_0" index="0" allow="delivery" speed="5.56" length="54.51" shape="880.58,894.97 890.33,876.19 890.47,869.90 881.62,844.33"/>
    </edge>
    <edge id="26562389#4" from="291185192" to="291185409" priority="-1" type="highway.service" shape="878.58,840.44 876.57,832.89 879.32,795.70 869.14,762.24 861.57,760.46 814.02,777.29">
        <lane id="26562389#4_0" index="0" allow="delivery" speed="5.56" length="131.86" shape="878.97,835.68 878.19,832.74 880.94,795.52 870.40,760.89 861.48,758.79 817.99,774.19"/>
    </edge>
    <edge id="26562389#5" from="291185409" to="291185143" priority="-1" type="highway.service">
        <lane id="26562389#5_0" index="0" allow="delivery" speed="5.56" length="51.29" shape="809.11,777.31 760.68,794.18"/>
    </edge>
    <edge id="26562391#0" from="291185195" to="291185194" priority="-1" type="highway.service" shape="874.88,902.47 866.30,874.84 860.72,858.89 856.90,848.59">
        <lane id="26562391#0_0" index="0" allow="delivery" speed="5.56" length="43.00" shape="873.65,893.13 867.82,874.34 862.23,858.35 860.01,852.36"/>
    </edge>
    <edge id="26562391#1" from="291185194" to="291185148" priority="-1" type="highway.service">
        <lane id="26562391#1_0" index="0" allow="delivery" speed="5.56" length="24.43" shape="855.75,844.54 840.63,825.35"/>
    </edge>
    <edge id="26562396" from="291185192" to="291185194" priority="-1" type="highway.service" shape="878.58,840.44 870.32,843.21 856.90,848.59">
        <lane id="26562396_0" index="0" allow="delivery" speed="5.56" length="13.98" shape="873.64,840.41 869.77,841.71 860.59,845.39"/>
    </edge>
    <edge id="26562404#0" from="291185409" to="442839527" priority="-1" type="highway.service" shape="814.02,777.29 806.95,755.73 792.20,746.65 773.95,753.25">
        <lane id="26562404#0_0" index="0" allow="delivery" speed="5.56" length="52.71" shape="814.05,772.25 808.29,754.67 792.38,744.88 777.78,750.16"/>
    </edge>
    <edge id="26562404#1" from="442839527" to="442839529" priority="-1" type="highway.service">
        <lane id="26562404#1_0" index="0" allow="delivery" speed="5.56" length="6.38" shape="769.04,753.48 763.11,755.84"/>
    </edge>
    <edge id="26562404#2" from="442839529" to="291185412" priority="-1" type="highway.service">
        <lane id="26562404#2_0" index="0" allow="delivery" speed="5.56" length="4.79" shape="754.27,759.19 749.76,760.80"/>
    </edge>
    <edge id="26773163" from="293667015" to="293620408" priority="-1" type="highway.service" spreadType="center" shape="646.47,741.58 625.00,680.67 597.12,691.78 582.90,657.02 508.26,688.07">
        <lane id="26773163_0" index="0" allow="delivery" speed="5.56" length="206.14" shape="644.19,735.11 625.00,680.67 597.12,691.78 582.90,657.02 508.26,688.07"/>
    </edge>
    <edge id="26775981#0" from="293695864" to="293696006" priority="-1" type="highway.service">
        <lane id="26775981#0_0" index="0" allow="delivery" speed="5.56" length="14.74" shape="744.74,789.17 730.89,794.20"/>
    </edge>
    <edge id="26775981#1" from="293696006" to="429587899" priority="-1" type="highway.service">
        <lane id="26775981#1_0" index="0" allow="delivery" speed="5.56" length="67.20" shape="722.02,797.47 659.07,820.98"/>
    </edge>
    <edge id="26775981#2" from="429587899" to="293696234" priority="-1" type="highway.service">
        <lane id="26775981#2_0" index="0" allow="delivery" speed="5.56" length="11.28" shape="650.37,824.06 639.67,827.64"/>
    </edge>
    <edge id="26775981#3" from="293696234" to="293695883" priority="-1" type="highway.service" shape="635.74,830.64 592.84,845.06 587.54,846.84">
        <lane id="26775981#3_0" index="0" allow="delivery" speed="5.56" length="43.27" shape="630.75,830.63 592.33,843.54 589.73,844.42"/>
    </edge>
    <edge id="26775984" from="293696006" to="293696007" priority="-1" type="highway.service">
        <lane id="26775984_0" index="0" allow="delivery" speed="5.56" length="38.11" shape="727.09,802.38 738.69,838.68"/>
    </edge>
    <edge id="26776014#0" from="293696234" to="293696352" priority="-1" type="highway.service">
        <lane id="26776014#0_0" index="0" allow="delivery" speed="5.56" length="68.26" shape="635.68,835.63 656.81,900.54"/>
    </edge>
    <edge id="26776014#1" from="293696352" to="293696354" priority="-1" type="highway.service">
        <lane id="26776014#1_0" index="0" allow="delivery" speed="5.56" length="25.50" shape="654.54,904.63 630.67,913.62"/>
    </edge>
    <edge id="26776014#2" from="293696354" to="293696356" priority="-1" type="highway.service" shape="626.77,916.80 637.04,943.37 651.13,938.60">
        <lane id="26776014#2_0" index="0" allow="delivery" speed="5.56" length="36.85" shape="626.98,921.79 636.10,945.38 647.04,941.67"/>
    </edge>
    <edge id="26776014#3" from="293696356" to="429587898" priority="-1" type="highway.service">
        <lane id="26776014#3_0" index="0" allow="delivery" speed="5.56" length="18.44" shape="650.93,943.71 656.01,961.43"/>
    </edge>
    <edge id="26776014#4" from="429587898" to="293696357" priority="-1" type="highway.service">
        <lane id="26776014#4_0" index="0" allow="delivery" speed="5.56" length="20.84" shape="658.99,970.68 666.02,990.30"/>
    </edge>
    <edge id="26776026#0" from="293696530" to="293696558" priority="-1" type="highway.service">
        <lane id="26776026#0_0" index="0" allow="delivery" speed="5.56" length="5.76" shape="776.34,884.40 770.86,886.16"/>
    </edge>
    <edge id="26776026#1" from="293696558" to="293696556" priority="-1" type="highway.service">
        <lane id="26776026#1_0" index="0" allow="delivery" speed="5.56" length="23.31" shape="761.94,889.06 739.82,896.42"/>
    </edge>
    <edge id="26776032" from="293696558" to="293696602" priority="-1" type="highway.service" shape="766.90,889.10 762.11,874.68 735.35,883.43">
        <lane id="26776032_0" index="0" allow="delivery" speed="5.56" length="41.84" shape="766.94,884.14 763.13,872.66 734.85,881.91"/>
    </edge>
    <edge id="27059094" from="634580664" to="296893556" priority="-1" type="highway.service" shape="1073.75,503.65 1075.01,517.67 1213.73,520.73 1217.23,508.14">
        <lane id="27059094_0" index="0" allow="delivery" speed="5.56" length="159.70" shape="1072.65,509.28 1073.54,519.24 1214.94,522.36 1217.15,514.39"/>
    </edge>
    <edge id="27059110#0" from="270703391" to="467106195" priority="-1" type="highway.service" shape="1160.90,505.94 1161.22,501.95 1162.96,461.27">
        <lane id="27059110#0_0" index="0" allow="delivery" speed="5.56" length="36.96" shape="1162.75,502.85 1162.82,502.05 1164.36,465.92"/>
    </edge>
    <edge id="27059110#1" from="467106195" to="270703437" priority="-1" type="highway.service" shape="1162.96,461.27 1162.84,456.72 1150.86,456.18 1148.32,501.65 1147.87,505.75">
        <lane id="27059110#1_0" index="0" allow="delivery" speed="5.56" length="64.74" shape="1164.45,457.11 1164.40,455.19 1149.35,454.51 1146.72,501.52 1146.65,502.18"/>
    </edge>
    <edge id="29136063#0" from="cluster_104171179_28142770_28298581_28298587" to="1356130769" priority="-1" type="highway.primary" spreadType="center" shape="927.16,630.52 906.25,573.55">
        <lane id="29136063#0_0" index="0" allow="pedestrian" speed="13.89" length="47.02" width="2.00" shape="927.16,621.24 910.96,577.09"/>
        <lane id="29136063#0_1" index="1" disallow="pedestrian" speed="13.89" length="47.02" shape="924.72,622.14 908.52,577.99"/>
        <lane id="29136063#0_2" index="2" disallow="pedestrian" speed="13.89" length="47.02" shape="921.72,623.24 905.52,579.09"/>
    </edge>
    <edge id="29136063#1" from="1356130769" to="26154200" priority="-1" type="highway.primary" spreadType="center" shape="906.25,573.56 898.94,552.90 891.06,531.19">
        <lane id="29136063#1_0" index="0" allow="pedestrian" speed="13.89" length="34.37" width="2.00" shape="907.76,568.24 901.95,551.82 896.16,535.86"/>
        <lane id="29136063#1_1" index="1" disallow="pedestrian" speed="13.89" length="34.37" shape="905.31,569.10 899.51,552.70 893.72,536.75"/>
        <lane id="29136063#1_2" index="2" disallow="pedestrian" speed="13.89" length="34.37" shape="902.30,570.17 896.49,553.78 890.71,537.84"/>
    </edge>
    <edge id="29136063#2" from="26154200" to="43242035" priority="-1" type="highway.primary" spreadType="center" shape="891.06,531.20 866.04,460.66">
        <lane id="29136063#2_0" index="0" allow="pedestrian" speed="13.89" length="64.50" width="2.00" shape="893.03,527.17 871.47,466.39"/>
        <lane id="29136063#2_1" index="1" disallow="pedestrian" speed="13.89" length="64.50" shape="890.58,528.04 869.02,467.26"/>
        <lane id="29136063#2_2" index="2" disallow="pedestrian" speed="13.89" length="64.50" shape="887.57,529.11 866.01,468.33"/>
    </edge>
    <edge id="29136063#3" from="43242035" to="26193288" priority="-1" type="highway.primary" spreadType="center" shape="866.05,460.67 825.11,341.51 823.82,337.82">
        <lane id="29136063#3_0" index="0" allow="pedestrian" speed="13.89" length="116.89" width="2.00" shape="866.72,452.79 828.73,342.23"/>
        <lane id="29136063#3_1" index="1" disallow="pedestrian" speed="13.89" length="116.89" shape="864.26,453.63 826.28,343.08"/>
        <lane id="29136063#3_2" index="2" disallow="pedestrian" speed="13.89" length="116.89" shape="861.24,454.67 823.25,344.13"/>
    </edge>
    <edge id="30425847#0" from="cluster_104171179_28142770_28298581_28298587" to="cluster_26153656_34673725" priority="-1" type="highway.primary" spreadType="center" shape="931.97,645.52 961.60,640.48 989.94,636.33 1017.78,634.15 1044.73,633.18">
        <lane id="30425847#0_0" index="0" allow="pedestrian" speed="13.89" length="97.83" width="2.00" shape="940.57,647.30 962.10,643.64 990.30,639.52 1017.96,637.34 1037.28,636.65"/>
        <lane id="30425847#0_1" index="1" disallow="pedestrian" speed="13.89" length="97.83" shape="940.13,644.74 961.69,641.07 990.01,636.93 1017.81,634.75 1037.22,634.05"/>
        <lane id="30425847#0_2" index="2" disallow="pedestrian" speed="13.89" length="97.83" shape="939.59,641.58 961.19,637.91 989.65,633.75 1017.63,631.55 1037.15,630.85"/>
    </edge>
    <edge id="30425847#1" from="cluster_26153656_34673725" to="271359580" priority="-1" type="highway.primary" spreadType="center" shape="1044.68,633.18 1068.51,633.43 1172.72,635.48">
        <lane id="30425847#1_0" index="0" allow="pedestrian" speed="13.89" length="115.74" width="2.00" shape="1052.10,636.46 1068.47,636.63 1167.80,638.58"/>
        <lane id="30425847#1_1" index="1" disallow="pedestrian" speed="13.89" length="115.74" shape="1052.13,633.86 1068.51,634.03 1167.85,635.98"/>
        <lane id="30425847#1_2" index="2" disallow="pedestrian" speed="13.89" length="115.74" shape="1052.16,630.66 1068.55,630.83 1167.91,632.78"/>
    </edge>
    <edge id="30425847#2" from="271359580" to="560140373" priority="-1" type="highway.primary" spreadType="center" shape="1172.71,635.48 1208.56,636.53">
        <lane id="30425847#2_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="2.00" shape="1177.21,638.81 1204.10,639.60"/>
        <lane id="30425847#2_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" shape="1177.28,636.21 1204.17,637.00"/>
        <lane id="30425847#2_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" shape="1177.38,633.02 1204.27,633.80"/>
    </edge>
    <edge id="30425847#3" from="560140373" to="21613360" priority="-1" type="highway.primary" spreadType="center" shape="1208.57,636.53 1264.34,637.60 1301.56,638.36 1338.43,638.14 1357.38,637.40 1374.85,636.05 1408.21,633.21">
        <lane id="30425847#3_0" index="0" allow="pedestrian" speed="13.89" length="194.76" width="2.00" shape="1213.49,639.82 1264.28,640.80 1301.54,641.56 1338.50,641.34 1357.56,640.59 1375.11,639.24 1408.34,636.41"/>
        <lane id="30425847#3_1" index="1" disallow="pedestrian" speed="13.89" length="194.76" shape="1213.54,637.23 1264.33,638.20 1301.56,638.96 1338.45,638.74 1357.41,638.00 1374.90,636.64 1408.12,633.82"/>
        <lane id="30425847#3_2" index="2" disallow="pedestrian" speed="13.89" length="194.76" shape="1213.60,634.03 1264.39,635.00 1301.58,635.76 1338.37,635.54 1357.23,634.80 1374.64,633.46 1407.85,630.63"/>
    </edge>
    <edge id="30425847#4" from="21613360" to="41240318" priority="-1" type="highway.primary" spreadType="center" shape="1408.22,633.21 1439.14,630.43 1461.20,628.56 1500.43,624.41 1593.87,615.68">
        <lane id="30425847#4_0" index="0" allow="pedestrian" speed="13.89" length="186.34" width="2.00" shape="1408.65,636.38 1439.42,633.61 1461.51,631.74 1500.75,627.59 1594.17,618.86"/>
        <lane id="30425847#4_1" index="1" disallow="pedestrian" speed="13.89" length="186.34" shape="1408.42,633.79 1439.19,631.02 1461.26,629.15 1500.49,625.00 1593.93,616.27"/>
        <lane id="30425847#4_2" index="2" disallow="pedestrian" speed="13.89" length="186.34" shape="1408.13,630.60 1438.91,627.84 1460.96,625.97 1500.17,621.82 1593.63,613.09"/>
    </edge>
    <edge id="30738461" from="339975562" to="cluster_339975567_43242046" priority="-1" type="highway.service" shape="630.67,566.48 641.31,559.18 633.35,542.99 663.90,526.13">
        <lane id="30738461_0" index="0" allow="delivery" speed="5.56" length="57.95" shape="631.58,567.80 643.36,559.72 635.46,543.65 658.02,531.20"/>
    </edge>
    <edge id="31281702#0" from="348042902" to="293695883" priority="-1" type="highway.footway" shape="601.48,900.74 583.69,854.79 587.54,846.84">
        <lane id="31281702#0_0" index="0" allow="pedestrian" speed="8.33" length="47.73" shape="601.91,897.42 585.43,854.86 586.35,852.98"/>
    </edge>
    <edge id="31281702#1" from="293695883" to="381910193" priority="-1" type="highway.footway" shape="587.54,846.84 580.58,846.09 565.88,843.63 553.64,846.66 513.50,859.93">
        <lane id="31281702#1_0" index="0" allow="pedestrian" speed="8.33" length="71.44" shape="581.70,844.60 580.80,844.50 565.82,842.00 553.20,845.12 513.00,858.41"/>
    </edge>
    <edge id="31288488" from="348042902" to="293696354" priority="-1" type="highway.service" shape="601.48,900.74 619.29,895.50 626.77,916.80">
        <lane id="31288488_0" index="0" allow="delivery" speed="5.56" length="30.38" shape="604.76,901.44 618.28,897.46 623.68,912.83"/>
    </edge>
    <edge id="33049407#0" from="27557127" to="378917495" priority="-1" type="highway.tertiary">
        <lane id="33049407#0_0" index="0" allow="pedestrian" speed="13.89" length="14.39" width="2.00" shape="802.42,347.61 790.74,356.00"/>
        <lane id="33049407#0_1" index="1" disallow="pedestrian" speed="13.89" length="14.39" shape="803.94,349.72 792.26,358.11"/>
    </edge>
    <edge id="33049407#1" from="378917495" to="59824154" priority="-1" type="highway.tertiary">
        <lane id="33049407#1_0" index="0" allow="pedestrian" speed="13.89" length="15.75" width="2.00" shape="788.30,357.87 776.05,367.78"/>
        <lane id="33049407#1_1" index="1" disallow="pedestrian" speed="13.89" length="15.75" shape="789.93,359.89 777.69,369.80"/>
    </edge>
    <edge id="33049407#2" from="59824154" to="1771199559" priority="-1" type="highway.tertiary">
        <lane id="33049407#2_0" index="0" allow="pedestrian" speed="13.89" length="147.73" width="2.00" shape="773.72,369.67 659.01,462.76"/>
        <lane id="33049407#2_1" index="1" disallow="pedestrian" speed="13.89" length="147.73" shape="775.36,371.69 660.65,464.78"/>
    </edge>
    <edge id="33049407#3" from="1771199559" to="269964113" priority="-1" type="highway.tertiary">
        <lane id="33049407#3_0" index="0" allow="pedestrian" speed="13.89" length="3.16" width="2.00" shape="647.91,472.08 645.53,474.16"/>
        <lane id="33049407#3_1" index="1" disallow="pedestrian" speed="13.89" length="3.16" shape="649.62,474.03 647.24,476.12"/>
    </edge>
    <edge id="33049407#4" from="269964113" to="480440288" priority="-1" type="highway.tertiary">
        <lane id="33049407#4_0" index="0" allow="pedestrian" speed="13.89" length="50.11" width="2.00" shape="634.53,483.05 594.74,513.51"/>
        <lane id="33049407#4_1" index="1" disallow="pedestrian" speed="13.89" length="50.11" shape="636.11,485.11 596.32,515.57"/>
    </edge>
    <edge id="33049407#5" from="480440288" to="59824195" priority="-1" type="highway.tertiary">
        <lane id="33049407#5_0" index="0" allow="pedestrian" speed="13.89" length="30.68" width="2.00" shape="592.42,515.25 567.72,533.46"/>
        <lane id="33049407#5_1" index="1" disallow="pedestrian" speed="13.89" length="30.68" shape="593.96,517.35 569.26,535.55"/>
    </edge>
    <edge id="33049407#6" from="59824195" to="266777507" priority="-1" type="highway.tertiary">
        <lane id="33049407#6_0" index="0" allow="pedestrian" speed="13.89" length="128.34" width="2.00" shape="565.63,534.90 457.76,604.45"/>
        <lane id="33049407#6_1" index="1" disallow="pedestrian" speed="13.89" length="128.34" shape="567.03,537.09 459.17,606.63"/>
    </edge>
    <edge id="33049407#7" from="266777507" to="36745051" priority="-1" type="highway.tertiary">
        <lane id="33049407#7_0" index="0" allow="pedestrian" speed="13.89" length="2.13" width="2.00" shape="455.24,606.08 453.45,607.24"/>
        <lane id="33049407#7_1" index="1" disallow="pedestrian" speed="13.89" length="2.13" shape="456.65,608.26 454.86,609.43"/>
    </edge>
    <edge id="33049438#0" from="27557127" to="43242043" priority="-1" type="highway.primary" spreadType="center" shape="811.05,346.27 812.23,349.33 824.56,381.86 855.50,463.71">
        <lane id="33049438#0_0" index="0" allow="pedestrian" speed="13.89" length="109.37" width="2.00" shape="811.18,355.58 821.57,383.00 849.87,457.85"/>
        <lane id="33049438#0_1" index="1" disallow="pedestrian" speed="13.89" length="109.37" shape="813.60,354.65 824.00,382.08 852.30,456.94"/>
        <lane id="33049438#0_2" index="2" disallow="pedestrian" speed="13.89" length="109.37" shape="816.59,353.50 827.00,380.94 855.29,455.80"/>
    </edge>
    <edge id="33049438#1" from="43242043" to="28142772" priority="-1" type="highway.primary" spreadType="center" shape="855.49,463.68 879.79,535.77">
        <lane id="33049438#1_0" index="0" allow="pedestrian" speed="13.89" length="61.82" width="2.00" shape="854.74,471.45 874.48,530.03"/>
        <lane id="33049438#1_1" index="1" disallow="pedestrian" speed="13.89" length="61.82" shape="857.20,470.62 876.95,529.20"/>
        <lane id="33049438#1_2" index="2" disallow="pedestrian" speed="13.89" length="61.82" shape="860.23,469.60 879.98,528.18"/>
    </edge>
    <edge id="33070760#0" from="26154191" to="34677711" priority="-1" type="highway.residential" shape="1052.34,187.75 1058.32,195.39 1062.76,204.38 1065.81,214.20 1067.26,229.65 1067.27,244.92 1063.72,300.00 1061.79,331.89 1061.26,343.17">
        <lane id="33070760#0_0" index="0" allow="pedestrian" speed="8.33" length="151.36" width="2.00" shape="1049.03,190.34 1054.75,197.64 1058.85,205.94 1061.67,215.03 1063.06,229.85 1063.07,244.79 1059.53,299.74 1057.60,331.66 1057.34,337.17"/>
        <lane id="33070760#0_1" index="1" disallow="pedestrian" speed="8.33" length="151.36" shape="1051.08,188.74 1056.96,196.25 1061.27,204.98 1064.23,214.52 1065.66,229.73 1065.67,244.87 1062.12,299.90 1060.19,331.80 1059.93,337.29"/>
    </edge>
    <edge id="33070760#1" from="34677711" to="43242031" priority="-1" type="highway.residential">
        <lane id="33070760#1_0" index="0" allow="pedestrian" speed="8.33" length="38.62" width="2.00" shape="1056.25,351.48 1052.59,389.93"/>
        <lane id="33070760#1_1" index="1" disallow="pedestrian" speed="8.33" length="38.62" shape="1058.84,351.73 1055.18,390.18"/>
    </edge>
    <edge id="33070760#2" from="43242031" to="264778809" priority="-1" type="highway.residential">
        <lane id="33070760#2_0" index="0" allow="pedestrian" speed="8.33" length="61.96" width="2.00" shape="1051.41,405.16 1047.24,466.97"/>
        <lane id="33070760#2_1" index="1" disallow="pedestrian" speed="8.33" length="61.96" shape="1054.01,405.33 1049.84,467.15"/>
    </edge>
    <edge id="33070760#3" from="264778809" to="35651461" priority="-1" type="highway.residential">
        <lane id="33070760#3_0" index="0" allow="pedestrian" speed="8.33" length="23.00" width="2.00" shape="1046.61,476.38 1045.05,499.33"/>
        <lane id="33070760#3_1" index="1" disallow="pedestrian" speed="8.33" length="23.00" shape="1049.20,476.56 1047.64,499.50"/>
    </edge>
    <edge id="36943288#0" from="429587898" to="667901703" priority="-1" type="highway.service">
        <lane id="36943288#0_0" index="0" allow="delivery" speed="5.56" length="0.75" shape="663.95,965.67 664.66,965.45"/>
    </edge>
    <edge id="36943288#1" from="667901703" to="429587900" priority="-1" type="highway.service">
        <lane id="36943288#1_0" index="0" allow="delivery" speed="5.56" length="5.98" shape="673.76,962.43 679.40,960.46"/>
    </edge>
    <edge id="36943289#0" from="429587901" to="429587902" priority="-1" type="highway.footway">
        <lane id="36943289#0_0" index="0" allow="pedestrian" speed="8.33" length="1.17" shape="681.84,932.90 681.81,931.72"/>
    </edge>
    <edge id="36943289#1" from="429587902" to="436828486" priority="-1" type="highway.footway">
        <lane id="36943289#1_0" index="0" allow="pedestrian" speed="8.33" length="51.24" shape="684.29,926.18 733.17,910.83"/>
    </edge>
    <edge id="36943289#2" from="436828486" to="429587903" priority="-1" type="highway.footway">
        <lane id="36943289#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="739.71,908.58 739.89,908.50"/>
    </edge>
    <edge id="36943289#3" from="429587903" to="293696556" priority="-1" type="highway.footway" shape="741.48,906.15 738.38,898.62 740.35,897.93">
        <lane id="36943289#3_0" index="0" allow="pedestrian" speed="8.33" length="2.12" shape="741.16,901.16 740.50,899.57 740.88,899.44"/>
    </edge>
    <edge id="36943290" from="429587908" to="429587906" priority="-1" type="highway.footway">
        <lane id="36943290_0" index="0" allow="pedestrian" speed="8.33" length="3.79" shape="680.66,944.53 682.68,941.32"/>
    </edge>
    <edge id="36943292#0" from="429587907" to="429587900" priority="-1" type="highway.service">
        <lane id="36943292#0_0" index="0" allow="delivery" speed="5.56" length="5.92" shape="688.06,967.24 686.39,961.56"/>
    </edge>
    <edge id="36943292#1" from="429587900" to="429587908" priority="-1" type="highway.service">
        <lane id="36943292#1_0" index="0" allow="delivery" speed="5.56" length="6.74" shape="683.10,952.22 680.53,945.99"/>
    </edge>
    <edge id="36943296#0" from="293696352" to="667901708" priority="-1" type="highway.service">
        <lane id="36943296#0_0" index="0" allow="delivery" speed="5.56" length="8.31" shape="659.59,909.59 661.92,917.56"/>
    </edge>
    <edge id="36943296#1" from="667901708" to="429587921" priority="-1" type="highway.service">
        <lane id="36943296#1_0" index="0" allow="delivery" speed="5.56" length="0.70" shape="664.99,927.01 665.22,927.68"/>
    </edge>
    <edge id="36943301" from="429587940" to="429587899" priority="-1" type="highway.service">
        <lane id="36943301_0" index="0" allow="delivery" speed="5.56" length="44.09" shape="672.73,869.67 658.34,827.99"/>
    </edge>
    <edge id="37399604#0" from="436828502" to="436828505" priority="-1" type="highway.footway">
        <lane id="37399604#0_0" index="0" allow="pedestrian" speed="8.33" length="6.27" shape="780.37,896.61 774.44,898.63"/>
    </edge>
    <edge id="37399604#1" from="436828505" to="437327480" priority="-1" type="highway.footway">
        <lane id="37399604#1_0" index="0" allow="pedestrian" speed="8.33" length="22.25" shape="768.66,900.58 747.50,907.49"/>
    </edge>
    <edge id="37399604#2" from="437327480" to="436828507" priority="-1" type="highway.footway">
        <lane id="37399604#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="739.81,910.00 739.62,910.06"/>
    </edge>
    <edge id="37399605" from="436828486" to="436828507" priority="-1" type="highway.steps">
        <lane id="37399605_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="736.66,911.50 736.74,911.69"/>
    </edge>
    <edge id="37399606" from="429587903" to="436828505" priority="-1" type="highway.footway" shape="741.48,906.15 768.81,896.81 770.56,901.64">
        <lane id="37399606_0" index="0" allow="pedestrian" speed="8.33" length="23.11" shape="746.26,906.21 767.84,898.83 767.94,899.12"/>
    </edge>
    <edge id="37415994" from="307961022" to="437327480" priority="-1" type="highway.footway">
        <lane id="37415994_0" index="0" allow="pedestrian" speed="8.33" length="1.43" shape="746.79,916.30 746.47,914.91"/>
    </edge>
    <edge id="37593790#0" from="440696682" to="633292230" priority="-1" type="highway.footway">
        <lane id="37593790#0_0" index="0" allow="pedestrian" speed="8.33" length="14.70" shape="762.35,843.37 748.25,847.51"/>
    </edge>
    <edge id="37593790#1" from="633292230" to="450519041" priority="-1" type="highway.footway">
        <lane id="37593790#1_0" index="0" allow="pedestrian" speed="8.33" length="7.39" shape="739.28,850.23 732.22,852.43"/>
    </edge>
    <edge id="37593791#0" from="440696683" to="442839521" priority="-1" type="highway.footway">
        <lane id="37593791#0_0" index="0" allow="pedestrian" speed="8.33" length="17.41" shape="764.23,711.21 769.06,727.93"/>
    </edge>
    <edge id="37593791#1" from="442839521" to="307961027" priority="-1" type="highway.footway" shape="771.25,729.77 771.60,730.80 776.82,728.68">
        <lane id="37593791#1_0" index="0" allow="pedestrian" speed="8.33" length="10.50" shape="767.69,734.11 777.42,730.16"/>
    </edge>
    <edge id="37601917" from="429587902" to="429587921" priority="-1" type="highway.footway">
        <lane id="37601917_0" index="0" allow="pedestrian" speed="8.33" length="3.89" shape="673.96,926.31 670.30,927.62"/>
    </edge>
    <edge id="37601918" from="440765481" to="440765482" priority="-1" type="highway.service" shape="854.71,933.57 847.28,930.47 822.66,935.39">
        <lane id="37601918_0" index="0" allow="delivery" speed="5.56" length="28.52" shape="850.14,929.93 847.45,928.81 822.35,933.82"/>
    </edge>
    <edge id="37752125#0" from="442839529" to="442839558" priority="-1" type="highway.service" shape="759.27,759.09 754.72,746.92 748.70,731.17 763.10,725.70 766.19,732.85">
        <lane id="37752125#0_0" index="0" allow="delivery" speed="5.56" length="37.15" shape="759.10,754.06 756.22,746.35 750.77,732.10 762.24,727.74 762.79,729.01"/>
    </edge>
    <edge id="37752125#1" from="442839558" to="442839527" priority="-1" type="highway.service">
        <lane id="37752125#1_0" index="0" allow="delivery" speed="5.56" length="10.23" shape="767.16,739.91 770.80,749.47"/>
    </edge>
    <edge id="37752126#0" from="442839576" to="442839558" priority="-1" type="highway.footway">
        <lane id="37752126#0_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="772.34,732.13 772.14,732.10"/>
    </edge>
    <edge id="37752126#1" from="442839558" to="442839521" priority="-1" type="highway.footway">
        <lane id="37752126#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="770.26,732.25 770.43,732.14"/>
    </edge>
    <edge id="38167738#0" from="269964106" to="1424270250" priority="-1" type="highway.residential">
        <lane id="38167738#0_0" index="0" allow="pedestrian" speed="13.89" length="7.45" width="2.00" shape="807.44,942.82 804.96,935.80"/>
        <lane id="38167738#0_1" index="1" disallow="pedestrian" speed="13.89" length="7.45" shape="804.99,943.69 802.51,936.67"/>
    </edge>
    <edge id="38167738#1" from="1424270250" to="436828502" priority="-1" type="highway.residential">
        <lane id="38167738#1_0" index="0" allow="pedestrian" speed="13.89" length="29.21" width="2.00" shape="801.90,926.88 792.74,899.14"/>
        <lane id="38167738#1_1" index="1" disallow="pedestrian" speed="13.89" length="29.21" shape="799.43,927.70 790.27,899.96"/>
    </edge>
    <edge id="38167738#2" from="436828502" to="293696530" priority="-1" type="highway.residential">
        <lane id="38167738#2_0" index="0" allow="pedestrian" speed="13.89" length="3.42" width="2.00" shape="789.79,890.22 788.72,886.97"/>
        <lane id="38167738#2_1" index="1" disallow="pedestrian" speed="13.89" length="3.42" shape="787.32,891.03 786.25,887.78"/>
    </edge>
    <edge id="38167738#3" from="293696530" to="440696682" priority="-1" type="highway.residential">
        <lane id="38167738#3_0" index="0" allow="pedestrian" speed="13.89" length="33.91" width="2.00" shape="785.69,877.97 774.73,845.88"/>
        <lane id="38167738#3_1" index="1" disallow="pedestrian" speed="13.89" length="33.91" shape="783.23,878.81 772.27,846.72"/>
    </edge>
    <edge id="38167738#4" from="440696682" to="291185143" priority="-1" type="highway.residential">
        <lane id="38167738#4_0" index="0" allow="pedestrian" speed="13.89" length="37.95" width="2.00" shape="771.83,837.11 760.23,800.98"/>
        <lane id="38167738#4_1" index="1" disallow="pedestrian" speed="13.89" length="37.95" shape="769.36,837.91 757.75,801.78"/>
    </edge>
    <edge id="38167738#5" from="291185143" to="293695864" priority="-1" type="highway.residential">
        <lane id="38167738#5_0" index="0" allow="pedestrian" speed="13.89" length="0.43" width="2.00" shape="757.32,792.05 757.18,791.64"/>
        <lane id="38167738#5_1" index="1" disallow="pedestrian" speed="13.89" length="0.43" shape="754.85,792.87 754.71,792.46"/>
    </edge>
    <edge id="38167738#6" from="293695864" to="1424274807" priority="-1" type="highway.residential">
        <lane id="38167738#6_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.00" shape="754.82,784.46 754.76,784.27"/>
        <lane id="38167738#6_1" index="1" disallow="pedestrian" speed="13.89" length="0.20" shape="752.35,785.27 752.29,785.08"/>
    </edge>
    <edge id="38167738#7" from="1424274807" to="291185412" priority="-1" type="highway.residential">
        <lane id="38167738#7_0" index="0" allow="pedestrian" speed="13.89" length="9.93" width="2.00" shape="752.42,777.05 749.37,767.60"/>
        <lane id="38167738#7_1" index="1" disallow="pedestrian" speed="13.89" length="9.93" shape="749.95,777.85 746.90,768.40"/>
    </edge>
    <edge id="38167738#8" from="291185412" to="cluster_269964112_269964114" priority="-1" type="highway.residential" shape="743.98,764.58 727.75,718.60">
        <lane id="38167738#8_0" index="0" allow="pedestrian" speed="13.89" length="36.60" width="2.00" shape="746.37,758.72 734.18,724.21"/>
        <lane id="38167738#8_1" index="1" disallow="pedestrian" speed="13.89" length="36.60" shape="743.92,759.59 731.73,725.08"/>
    </edge>
    <edge id="38167741#1" from="cluster_269964112_269964114" to="36854115" priority="-1" type="highway.residential" shape="724.26,707.34 714.39,677.58">
        <lane id="38167741#1_0" index="0" allow="pedestrian" speed="8.33" length="18.95" width="2.00" shape="725.88,698.87 719.91,680.88"/>
        <lane id="38167741#1_1" index="1" disallow="pedestrian" speed="8.33" length="18.95" shape="723.41,699.69 717.44,681.70"/>
    </edge>
    <edge id="38167741#2" from="36854115" to="36854116" priority="-1" type="highway.residential" shape="714.39,677.58 706.07,653.23 690.01,602.61">
        <lane id="38167741#2_0" index="0" allow="pedestrian" speed="8.33" length="67.25" width="2.00" shape="716.91,671.98 710.06,651.92 696.14,608.05"/>
        <lane id="38167741#2_1" index="1" disallow="pedestrian" speed="8.33" length="67.25" shape="714.45,672.82 707.59,652.73 693.66,608.84"/>
    </edge>
    <edge id="38167741#3" from="36854116" to="cluster_339975567_43242046" priority="-1" type="highway.residential" shape="690.01,602.61 677.17,566.13 664.75,529.38">
        <lane id="38167741#3_0" index="0" allow="pedestrian" speed="8.33" length="63.09" width="2.00" shape="691.58,594.42 681.14,564.76 671.01,534.80"/>
        <lane id="38167741#3_1" index="1" disallow="pedestrian" speed="8.33" length="63.09" shape="689.13,595.29 678.68,565.61 668.55,535.63"/>
    </edge>
    <edge id="38167741#5" from="cluster_339975567_43242046" to="269964113" priority="-1" type="highway.residential" shape="663.90,526.13 643.91,481.16">
        <lane id="38167741#5_0" index="0" allow="pedestrian" speed="8.33" length="36.36" width="2.00" shape="666.01,520.53 651.24,487.31"/>
        <lane id="38167741#5_1" index="1" disallow="pedestrian" speed="8.33" length="36.36" shape="663.63,521.58 648.86,488.36"/>
    </edge>
    <edge id="38227185" from="450519041" to="440696681" priority="-1" type="highway.steps">
        <lane id="38227185_0" index="0" allow="pedestrian" speed="1.39" length="3.18" shape="731.93,852.52 728.90,853.50"/>
    </edge>
    <edge id="38306209" from="429587906" to="429587901" priority="-1" type="highway.steps">
        <lane id="38306209_0" index="0" allow="pedestrian" speed="1.39" length="4.13" shape="683.19,937.28 681.92,933.35"/>
    </edge>
    <edge id="39085064" from="467011002" to="467011004" priority="-1" type="highway.footway" shape="1043.71,661.50 987.18,664.03 940.97,670.46">
        <lane id="39085064_0" index="0" allow="pedestrian" speed="8.33" length="89.01" shape="1036.66,660.21 987.03,662.43 948.08,667.86"/>
    </edge>
    <edge id="4304448#1" from="cluster_26153648_34043448" to="34677652" priority="-1" type="highway.residential" shape="979.69,863.55 1008.35,860.15">
        <lane id="4304448#1_0" index="0" allow="pedestrian" speed="8.33" length="15.92" width="2.00" shape="987.86,866.81 1003.67,864.93"/>
        <lane id="4304448#1_1" index="1" disallow="pedestrian" speed="8.33" length="15.92" shape="987.56,864.23 1003.37,862.35"/>
    </edge>
    <edge id="4314834#0" from="26155586" to="cluster_26153648_34043448" priority="-1" type="highway.tertiary" spreadType="center" shape="978.50,918.77 981.74,895.70 980.69,863.52">
        <lane id="4314834#0_0" index="0" allow="pedestrian" speed="13.89" length="44.31" width="2.00" shape="982.28,914.85 984.95,895.88 984.11,870.20"/>
        <lane id="4314834#0_1" index="1" disallow="pedestrian" speed="13.89" length="44.31" shape="979.71,914.50 982.34,895.74 981.51,870.34"/>
        <lane id="4314834#0_2" index="2" disallow="pedestrian" speed="13.89" length="44.31" shape="976.54,914.06 979.14,895.56 978.32,870.52"/>
    </edge>
    <edge id="4314834#1" from="cluster_26153648_34043448" to="296924344" priority="-1" type="highway.tertiary" spreadType="center" shape="980.69,863.53 979.98,829.58 977.20,799.31 970.20,762.87">
        <lane id="4314834#1_0" index="0" allow="pedestrian" speed="13.89" length="78.53" width="2.00" shape="983.73,855.73 983.18,829.40 980.37,798.86 976.22,777.26"/>
        <lane id="4314834#1_1" index="1" disallow="pedestrian" speed="13.89" length="78.53" shape="981.13,855.79 980.58,829.55 977.80,799.23 973.67,777.75"/>
        <lane id="4314834#1_2" index="2" disallow="pedestrian" speed="13.89" length="78.53" shape="977.93,855.86 977.38,829.73 974.62,799.67 970.53,778.35"/>
    </edge>
    <edge id="4314834#2" from="296924344" to="467011004" priority="-1" type="highway.tertiary" spreadType="center" shape="970.20,762.85 968.35,754.27 965.27,741.16 956.87,714.26 952.17,700.56 941.92,670.14">
        <lane id="4314834#2_0" index="0" allow="pedestrian" speed="13.89" length="91.31" width="2.00" shape="973.33,762.17 971.47,753.57 968.35,740.31 959.91,713.26 955.20,699.53 946.78,674.56"/>
        <lane id="4314834#2_1" index="1" disallow="pedestrian" speed="13.89" length="91.31" shape="970.78,762.72 968.93,754.14 965.84,741.00 957.44,714.07 952.73,700.36 944.32,675.39"/>
        <lane id="4314834#2_2" index="2" disallow="pedestrian" speed="13.89" length="91.31" shape="967.66,763.40 965.81,754.84 962.76,741.84 954.40,715.07 949.71,701.40 941.29,676.41"/>
    </edge>
    <edge id="4314834#3" from="467011004" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.tertiary" spreadType="center" shape="941.91,670.13 932.74,644.20">
        <lane id="4314834#3_0" index="0" allow="pedestrian" speed="13.89" length="15.42" width="2.00" shape="943.70,665.57 938.50,650.89"/>
        <lane id="4314834#3_1" index="1" disallow="pedestrian" speed="13.89" length="15.42" shape="941.24,666.44 936.10,651.89"/>
        <lane id="4314834#3_2" index="2" disallow="pedestrian" speed="13.89" length="15.42" shape="938.23,667.50 933.14,653.11"/>
    </edge>
    <edge id="44068783" from="560140373" to="560140375" priority="-1" type="highway.service" shape="1208.59,635.53 1212.88,759.16 1174.29,766.11">
        <lane id="44068783_0" index="0" allow="delivery" speed="5.56" length="153.26" shape="1207.23,642.46 1211.23,757.83 1174.01,764.54"/>
    </edge>
    <edge id="44419041" from="564631546" to="564631547" priority="-1" type="highway.service">
        <lane id="44419041_0" index="0" allow="delivery" speed="5.56" length="62.57" shape="952.48,960.15 893.96,938.03"/>
    </edge>
    <edge id="47328513" from="36854120" to="602783338" priority="-1" type="highway.path">
        <lane id="47328513_0" index="0" allow="pedestrian" speed="2.78" length="13.87" shape="758.43,668.01 761.61,681.51"/>
    </edge>
    <edge id="49042723#0" from="622336943" to="622336955" priority="-1" type="highway.footway" shape="1259.54,449.39 1267.69,437.13 1261.25,430.84 1252.69,430.37">
        <lane id="49042723#0_0" index="0" allow="pedestrian" speed="8.33" length="30.86" shape="1261.21,449.77 1269.76,436.91 1261.94,429.28 1257.46,429.03"/>
    </edge>
    <edge id="49042723#1" from="622336955" to="622336960" priority="-1" type="highway.footway">
        <lane id="49042723#1_0" index="0" allow="pedestrian" speed="8.33" length="15.44" shape="1248.07,428.51 1232.66,427.66"/>
    </edge>
    <edge id="49042724" from="277697625" to="622336943" priority="-1" type="highway.steps">
        <lane id="49042724_0" index="0" allow="pedestrian" speed="1.39" length="0.47" shape="1259.58,451.32 1259.97,451.05"/>
    </edge>
    <edge id="49042726#0" from="622336968" to="622336972" priority="-1" type="highway.footway">
        <lane id="49042726#0_0" index="0" allow="pedestrian" speed="8.33" length="12.89" shape="1232.59,427.67 1245.46,428.43"/>
    </edge>
    <edge id="49042726#1" from="622336972" to="622336980" priority="-1" type="highway.footway">
        <lane id="49042726#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="1251.36,428.78 1251.56,428.79"/>
    </edge>
    <edge id="49042726#2" from="622336980" to="622336990" priority="-1" type="highway.footway" shape="1252.85,427.27 1266.89,428.10 1267.33,421.63 1268.78,404.20">
        <lane id="49042726#2_0" index="0" allow="pedestrian" speed="8.33" length="29.75" shape="1257.47,429.15 1268.38,429.79 1268.93,421.75 1269.82,411.02"/>
    </edge>
    <edge id="49042727" from="622336972" to="622336999" priority="-1" type="highway.footway" shape="1250.30,427.11 1250.55,421.37 1251.75,402.83">
        <lane id="49042727_0" index="0" allow="pedestrian" speed="8.33" length="12.79" shape="1252.11,422.43 1252.15,421.46 1252.91,409.67"/>
    </edge>
    <edge id="49042728" from="622336980" to="622336955" priority="-1" type="highway.steps">
        <lane id="49042728_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="1251.18,428.64 1251.17,428.84"/>
    </edge>
    <edge id="49047248" from="cluster_270703615_622360014" to="277697630" priority="-1" type="highway.footway" shape="1212.41,476.65 1215.63,476.55 1222.39,476.40 1227.49,475.02 1232.62,471.85 1238.13,465.81">
        <lane id="49047248_0" index="0" allow="pedestrian" speed="8.33" length="20.92" shape="1217.16,478.12 1222.62,478.00 1228.13,476.50 1233.65,473.09 1235.85,470.68"/>
    </edge>
    <edge id="49844607" from="293696007" to="633292230" priority="-1" type="highway.footway">
        <lane id="49844607_0" index="0" allow="pedestrian" speed="8.33" length="7.75" shape="738.79,838.98 741.27,846.32"/>
    </edge>
    <edge id="50005239#0" from="277697623" to="622336960" priority="-1" type="highway.service" shape="1241.53,452.22 1231.35,443.58 1227.56,436.76 1227.80,428.99">
        <lane id="50005239#0_0" index="0" allow="delivery" speed="5.56" length="17.86" shape="1238.89,447.88 1232.61,442.55 1229.17,436.37 1229.25,433.82"/>
    </edge>
    <edge id="50005239#1" from="622336960" to="622336968" priority="-1" type="highway.service">
        <lane id="50005239#1_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="1229.49,427.58 1229.50,427.38"/>
    </edge>
    <edge id="50005239#2" from="622336968" to="277697633" priority="-1" type="highway.service" shape="1227.99,425.79 1229.09,407.88 1229.47,401.02">
        <lane id="50005239#2_0" index="0" allow="delivery" speed="5.56" length="13.33" shape="1229.88,421.19 1230.69,407.88"/>
    </edge>
    <edge id="5088373#0" from="34677711" to="34677731" priority="-1" type="highway.residential">
        <lane id="5088373#0_0" index="0" allow="pedestrian" speed="8.33" length="139.75" width="2.00" shape="1068.02,350.14 1199.14,398.48"/>
        <lane id="5088373#0_1" index="1" disallow="pedestrian" speed="8.33" length="139.75" shape="1068.92,347.70 1200.04,396.04"/>
    </edge>
    <edge id="5088373#1" from="34677731" to="277697633" priority="-1" type="highway.residential">
        <lane id="5088373#1_0" index="0" allow="pedestrian" speed="8.33" length="8.70" width="2.00" shape="1216.05,403.33 1224.66,404.57"/>
        <lane id="5088373#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.70" shape="1216.42,400.76 1225.03,402.00"/>
    </edge>
    <edge id="5088373#2" from="277697633" to="622336999" priority="-1" type="highway.residential">
        <lane id="5088373#2_0" index="0" allow="pedestrian" speed="8.33" length="12.90" width="2.00" shape="1233.95,405.60 1246.81,406.64"/>
        <lane id="5088373#2_1" index="1" disallow="pedestrian" speed="8.33" length="12.90" shape="1234.16,403.01 1247.02,404.05"/>
    </edge>
    <edge id="5088373#3" from="622336999" to="622336990" priority="-1" type="highway.residential">
        <lane id="5088373#3_0" index="0" allow="pedestrian" speed="8.33" length="7.59" width="2.00" shape="1256.18,407.40 1263.74,408.01"/>
        <lane id="5088373#3_1" index="1" disallow="pedestrian" speed="8.33" length="7.59" shape="1256.39,404.81 1263.95,405.42"/>
    </edge>
    <edge id="5088373#4" from="622336990" to="35510535" priority="-1" type="highway.residential">
        <lane id="5088373#4_0" index="0" allow="pedestrian" speed="8.33" length="12.91" width="2.00" shape="1273.11,408.77 1285.98,409.82"/>
        <lane id="5088373#4_1" index="1" disallow="pedestrian" speed="8.33" length="12.91" shape="1273.33,406.18 1286.19,407.22"/>
    </edge>
    <edge id="5229164#0" from="34814874" to="34814866" priority="-1" type="highway.residential" shape="790.62,290.88 756.04,311.95 614.05,400.06">
        <lane id="5229164#0_0" index="0" allow="pedestrian" speed="8.33" length="199.01" width="2.00" shape="788.43,287.29 753.84,308.37 619.16,391.95"/>
        <lane id="5229164#0_1" index="1" disallow="pedestrian" speed="8.33" length="199.01" shape="789.79,289.51 755.20,310.59 620.53,394.16"/>
    </edge>
    <edge id="5229164#1" from="34814866" to="27557122" priority="-1" type="highway.residential" shape="614.05,400.06 559.80,433.60 440.71,507.26 409.04,526.90 340.02,569.19 327.14,577.07 272.56,610.52 138.65,690.58 87.24,715.46 0.00,748.25">
        <lane id="5229164#1_0" index="0" allow="pedestrian" speed="8.33" length="699.18" width="2.00" shape="605.27,400.55 557.59,430.03 438.50,503.69 406.84,523.32 337.83,565.61 324.95,573.49 270.38,606.93 136.65,686.88 85.58,711.60 -1.48,744.32"/>
        <lane id="5229164#1_1" index="1" disallow="pedestrian" speed="8.33" length="699.18" shape="606.64,402.76 558.96,432.24 439.87,505.90 408.20,525.54 339.18,567.83 326.30,575.71 271.73,609.15 137.89,689.17 86.61,713.99 -0.56,746.75"/>
    </edge>
    <edge id="5237595" from="28142772" to="36854116" priority="-1" type="highway.residential">
        <lane id="5237595_0" index="0" allow="pedestrian" speed="8.33" length="187.68" width="2.00" shape="872.43,533.92 695.41,596.26"/>
        <lane id="5237595_1" index="1" disallow="pedestrian" speed="8.33" length="187.68" shape="873.29,536.38 696.27,598.71"/>
    </edge>
    <edge id="5237597" from="36854115" to="36854120" priority="-1" type="highway.service">
        <lane id="5237597_0" index="0" allow="delivery" speed="5.56" length="36.54" shape="721.37,677.19 756.42,666.84"/>
    </edge>
    <edge id="52572950#0" from="293696356" to="667901706" priority="-1" type="highway.path" shape="651.13,938.60 652.93,936.73 658.49,933.31 659.70,925.48">
        <lane id="52572950#0_0" index="0" allow="pedestrian" speed="2.78" length="0.68" shape="654.75,937.49 655.33,937.13"/>
    </edge>
    <edge id="52572950#1" from="667901706" to="667901708" priority="-1" type="highway.path" shape="659.70,925.48 660.52,923.96 664.44,920.51">
        <lane id="52572950#1_0" index="0" allow="pedestrian" speed="2.78" length="0.20" shape="661.81,924.95 661.96,924.82"/>
    </edge>
    <edge id="52572951#0" from="667901709" to="667901703" priority="-1" type="highway.footway" shape="679.07,992.68 674.36,980.64 669.06,963.77 668.84,962.46">
        <lane id="52572951#0_0" index="0" allow="pedestrian" speed="8.33" length="19.69" shape="678.09,985.80 675.87,980.11 671.80,967.15"/>
    </edge>
    <edge id="52572951#1" from="667901703" to="667901706" priority="-1" type="highway.footway" shape="668.84,962.46 667.28,958.20 663.34,944.54 661.25,932.17 661.50,929.65 659.70,925.48">
        <lane id="52572951#1_0" index="0" allow="pedestrian" speed="8.33" length="21.62" shape="668.70,957.34 664.90,944.18 663.58,936.37"/>
    </edge>
    <edge id="5563258#0" from="34677731" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="1210.93,398.35 1206.67,417.04 1208.96,423.05 1211.52,461.50">
        <lane id="5563258#0_0" index="0" allow="pedestrian" speed="8.33" length="53.24" shape="1207.94,404.29 1205.00,417.16 1207.38,423.40 1209.60,456.68"/>
    </edge>
    <edge id="5563258#2" from="cluster_270703615_622360014" to="634580663" priority="-1" type="highway.footway" shape="1212.41,476.65 1212.47,508.05">
        <lane id="5563258#2_0" index="0" allow="pedestrian" speed="8.33" length="23.55" shape="1210.82,481.26 1210.86,504.81"/>
    </edge>
    <edge id="5724307" from="43242043" to="cluster_339975567_43242046" priority="-1" type="highway.residential" shape="856.44,463.36 849.64,465.54 664.75,529.38">
        <lane id="5724307_0" index="0" allow="pedestrian" speed="8.33" length="188.04" width="2.00" shape="848.04,461.65 670.27,523.03"/>
        <lane id="5724307_1" index="1" disallow="pedestrian" speed="8.33" length="188.04" shape="848.84,464.12 671.12,525.49"/>
    </edge>
    <edge id="5724308#0" from="43242031" to="278878848" priority="-1" type="highway.residential">
        <lane id="5724308#0_0" index="0" allow="pedestrian" speed="8.33" length="73.66" width="2.00" shape="1045.65,394.82 975.85,418.35"/>
        <lane id="5724308#0_1" index="1" disallow="pedestrian" speed="8.33" length="73.66" shape="1046.48,397.29 976.68,420.81"/>
    </edge>
    <edge id="5724308#1" from="278878848" to="70936994" priority="-1" type="highway.residential">
        <lane id="5724308#1_0" index="0" allow="pedestrian" speed="8.33" length="46.81" width="2.00" shape="966.95,421.36 922.62,436.41"/>
        <lane id="5724308#1_1" index="1" disallow="pedestrian" speed="8.33" length="46.81" shape="967.78,423.82 923.46,438.87"/>
    </edge>
    <edge id="5724308#2" from="70936994" to="43242035" priority="-1" type="highway.residential">
        <lane id="5724308#2_0" index="0" allow="pedestrian" speed="8.33" length="45.82" width="2.00" shape="913.78,439.48 870.54,454.63"/>
        <lane id="5724308#2_1" index="1" disallow="pedestrian" speed="8.33" length="45.82" shape="914.64,441.93 871.40,457.09"/>
    </edge>
    <edge id="58149866#0" from="445067630" to="721437426" priority="-1" type="highway.path" shape="1421.72,892.73 1371.56,889.10 1326.34,892.82">
        <lane id="58149866#0_0" index="0" allow="pedestrian" speed="2.78" length="93.88" shape="1421.84,891.13 1371.55,887.50 1328.23,891.06"/>
    </edge>
    <edge id="58149866#1" from="721437426" to="765703090" priority="-1" type="highway.path" shape="1326.34,892.82 1275.75,914.75 1214.19,930.04 1179.25,933.99 1101.64,955.35 1080.36,966.58 1046.90,998.44">
        <lane id="58149866#1_0" index="0" allow="pedestrian" speed="2.78" length="290.82" shape="1315.44,895.80 1275.24,913.23 1213.91,928.46 1178.95,932.41 1101.05,953.85 1079.42,965.27 1048.01,995.18"/>
    </edge>
    <edge id="61284120" from="48999923" to="765703076" priority="-1" type="railway.rail" spreadType="center" shape="1207.06,955.40 1199.01,957.72 1190.80,959.90 1177.83,962.73 1168.92,964.99 1160.88,967.29 1153.57,969.65 1144.55,973.00 1131.05,978.75 1117.53,985.47 1109.83,989.88 1102.13,994.58 1090.81,1002.35 1080.17,1010.35 1068.29,1020.39 1059.96,1028.63 1051.56,1037.29 1045.19,1044.73 1039.14,1052.51 1034.27,1059.13 1028.99,1067.09 1023.21,1076.59 1016.40,1089.23 1005.27,1112.94 986.04,1154.40 941.22,1250.56 926.90,1282.03 912.52,1312.83 906.64,1324.80 901.64,1334.01 894.48,1346.40 887.96,1357.03 879.46,1370.62 873.57,1380.52 861.87,1399.58">
        <lane id="61284120_0" index="0" allow="rail_electric" speed="83.33" length="586.05" shape="1205.67,955.80 1199.01,957.72 1190.80,959.90 1177.83,962.73 1168.92,964.99 1160.88,967.29 1153.57,969.65 1144.55,973.00 1131.05,978.75 1117.53,985.47 1109.83,989.88 1102.13,994.58 1090.81,1002.35 1080.17,1010.35 1068.29,1020.39 1059.96,1028.63 1051.56,1037.29 1045.19,1044.73 1039.14,1052.51 1034.27,1059.13 1028.99,1067.09 1023.21,1076.59 1016.40,1089.23 1005.27,1112.94 986.04,1154.40 941.22,1250.56 926.90,1282.03 912.52,1312.83 906.64,1324.80 901.64,1334.01 894.48,1346.40 887.96,1357.03 879.46,1370.62 873.57,1380.52 862.66,1398.29"/>
    </edge>
    <edge id="61284122" from="765703090" to="721437426" priority="-1" type="highway.path" shape="1046.90,998.44 1033.14,985.30 1038.43,929.73 1054.19,926.31 1069.38,925.10 1081.71,929.25 1096.34,926.89 1101.76,915.18 1146.00,908.66 1178.66,903.72 1208.18,903.53 1238.46,900.70 1275.48,893.45 1306.15,888.11 1326.34,892.82">
        <lane id="61284122_0" index="0" allow="pedestrian" speed="2.78" length="355.37" shape="1045.80,995.18 1034.81,984.68 1039.91,931.05 1054.42,927.90 1069.18,926.72 1081.57,930.89 1097.43,928.33 1102.85,916.64 1146.24,910.24 1178.79,905.32 1208.26,905.13 1238.69,902.29 1275.77,895.02 1306.10,889.74 1315.08,891.84"/>
    </edge>
    <edge id="61734682#0" from="769233907" to="26153672" priority="-1" type="highway.secondary" spreadType="center" shape="202.18,896.47 230.56,893.77 259.03,889.45">
        <lane id="61734682#0_0" index="0" allow="pedestrian" speed="13.89" length="57.32" width="2.00" shape="202.49,899.65 230.95,896.95 259.51,892.61"/>
        <lane id="61734682#0_1" index="1" disallow="pedestrian" speed="13.89" length="57.32" shape="202.24,897.06 230.64,894.37 259.12,890.04"/>
        <lane id="61734682#0_2" index="2" disallow="pedestrian" speed="13.89" length="57.32" shape="201.94,893.88 230.24,891.19 258.64,886.88"/>
    </edge>
    <edge id="61734682#1" from="26153672" to="cluster_269964112_269964114" priority="-1" type="highway.secondary" spreadType="center" shape="259.09,889.44 303.61,880.05 325.53,874.65 346.42,868.87 376.93,859.65 406.40,849.06 462.62,826.78 487.02,816.79 497.58,812.54 515.62,805.12 570.59,783.01 728.12,719.53">
        <lane id="61734682#1_0" index="0" allow="pedestrian" speed="13.89" length="492.32" width="2.00" shape="259.75,892.57 304.33,883.17 326.34,877.74 347.31,871.94 377.94,862.69 407.53,852.05 463.82,829.75 488.22,819.75 498.78,815.50 516.82,808.08 571.79,785.98 722.41,725.28"/>
        <lane id="61734682#1_1" index="1" disallow="pedestrian" speed="13.89" length="492.32" shape="259.21,890.03 303.75,880.63 325.68,875.23 346.58,869.45 377.12,860.22 406.62,849.62 462.85,827.33 487.24,817.34 497.80,813.09 515.84,805.67 570.82,783.56 721.38,722.89"/>
        <lane id="61734682#1_2" index="2" disallow="pedestrian" speed="13.89" length="492.32" shape="258.55,886.89 303.03,877.51 324.88,872.13 345.70,866.37 376.12,857.18 405.48,846.62 461.65,824.37 486.04,814.38 496.60,810.13 514.64,802.71 569.62,780.60 720.13,719.95"/>
    </edge>
    <edge id="61734682#2" from="cluster_269964112_269964114" to="440696683" priority="-1" type="highway.secondary" spreadType="center" shape="728.13,719.53 764.19,704.91">
        <lane id="61734682#2_0" index="0" allow="pedestrian" speed="13.89" length="25.10" width="2.00" shape="737.25,719.28 760.51,709.85"/>
        <lane id="61734682#2_1" index="1" disallow="pedestrian" speed="13.89" length="25.10" shape="736.27,716.87 759.53,707.44"/>
        <lane id="61734682#2_2" index="2" disallow="pedestrian" speed="13.89" length="25.10" shape="735.07,713.91 758.33,704.47"/>
    </edge>
    <edge id="61734682#3" from="440696683" to="1778997188" priority="-1" type="highway.secondary" spreadType="center" shape="764.17,704.91 801.52,690.41 841.21,675.67">
        <lane id="61734682#3_0" index="0" allow="pedestrian" speed="13.89" length="78.00" width="2.00" shape="769.29,706.36 802.65,693.41 842.18,678.72"/>
        <lane id="61734682#3_1" index="1" disallow="pedestrian" speed="13.89" length="78.00" shape="768.35,703.93 801.73,690.98 841.27,676.28"/>
        <lane id="61734682#3_2" index="2" disallow="pedestrian" speed="13.89" length="78.00" shape="767.19,700.95 800.59,687.98 840.16,673.28"/>
    </edge>
    <edge id="64797654#0" from="28201776" to="1713349266" priority="-1" type="railway.tram" spreadType="center" shape="932.52,258.89 851.85,317.21 832.63,331.10">
        <lane id="64797654#0_0" index="0" allow="rail_urban" speed="27.78" length="123.26" shape="931.58,257.59 850.91,315.91 831.69,329.80"/>
        <lane id="64797654#0_1" index="1" allow="rail_urban" speed="27.78" length="123.26" shape="933.46,260.19 852.79,318.51 833.57,332.40"/>
    </edge>
    <edge id="64797654#1" from="1713349266" to="26193288" priority="-1" type="railway.tram" spreadType="center" shape="832.63,331.10 826.32,335.66 822.88,338.15">
        <lane id="64797654#1_0" index="0" allow="rail_urban" speed="27.78" length="6.07" shape="831.69,329.80 826.78,333.36"/>
        <lane id="64797654#1_1" index="1" allow="rail_urban" speed="27.78" length="6.07" shape="833.57,332.40 828.65,335.95"/>
    </edge>
    <edge id="64797654#10" from="266777507" to="36745051" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#10_0" index="0" allow="rail_urban" speed="27.78" length="2.13" shape="456.65,608.26 454.86,609.43"/>
        <lane id="64797654#10_1" index="1" allow="rail_urban" speed="27.78" length="2.13" shape="458.39,610.95 456.60,612.11"/>
    </edge>
    <edge id="64797654#11" from="36745051" to="27557121" priority="-1" type="railway.tram" spreadType="center" shape="454.48,611.58 417.43,636.54 368.65,665.73 322.95,688.82 319.57,690.68 268.95,715.78 231.90,730.99 172.78,754.30 108.24,777.72 19.75,812.05">
        <lane id="64797654#11_0" index="0" allow="rail_urban" speed="27.78" length="478.76" shape="452.35,611.09 416.57,635.19 367.88,664.33 322.20,687.40 318.83,689.26 268.29,714.32 231.30,729.51 172.21,752.80 107.68,776.22 19.17,810.56"/>
        <lane id="64797654#11_1" index="1" allow="rail_urban" speed="27.78" length="478.76" shape="454.14,613.74 418.29,637.89 369.42,667.13 323.70,690.24 320.31,692.10 269.61,717.24 232.50,732.47 173.35,755.80 108.80,779.22 20.33,813.54"/>
    </edge>
    <edge id="64797654#2" from="26193288" to="27557127" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#2_0" index="0" allow="rail_urban" speed="27.78" length="3.62" shape="817.25,340.19 814.30,342.30"/>
        <lane id="64797654#2_1" index="1" allow="rail_urban" speed="27.78" length="3.62" shape="819.11,342.80 816.15,344.90"/>
    </edge>
    <edge id="64797654#3" from="27557127" to="378917495" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#3_0" index="0" allow="rail_urban" speed="27.78" length="14.39" shape="803.94,349.72 792.26,358.11"/>
        <lane id="64797654#3_1" index="1" allow="rail_urban" speed="27.78" length="14.39" shape="805.81,352.32 794.12,360.71"/>
    </edge>
    <edge id="64797654#4" from="378917495" to="59824154" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#4_0" index="0" allow="rail_urban" speed="27.78" length="15.75" shape="789.93,359.89 777.69,369.80"/>
        <lane id="64797654#4_1" index="1" allow="rail_urban" speed="27.78" length="15.75" shape="791.95,362.38 779.70,372.29"/>
    </edge>
    <edge id="64797654#5" from="59824154" to="1771199559" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#5_0" index="0" allow="rail_urban" speed="27.78" length="147.73" shape="775.36,371.69 660.65,464.78"/>
        <lane id="64797654#5_1" index="1" allow="rail_urban" speed="27.78" length="147.73" shape="777.37,374.18 662.66,467.26"/>
    </edge>
    <edge id="64797654#6" from="1771199559" to="269964113" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#6_0" index="0" allow="rail_urban" speed="27.78" length="3.16" shape="649.62,474.03 647.24,476.12"/>
        <lane id="64797654#6_1" index="1" allow="rail_urban" speed="27.78" length="3.16" shape="651.73,476.44 649.35,478.52"/>
    </edge>
    <edge id="64797654#7" from="269964113" to="480440288" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#7_0" index="0" allow="rail_urban" speed="27.78" length="50.11" shape="636.11,485.11 596.32,515.57"/>
        <lane id="64797654#7_1" index="1" allow="rail_urban" speed="27.78" length="50.11" shape="638.06,487.65 598.27,518.11"/>
    </edge>
    <edge id="64797654#8" from="480440288" to="59824195" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#8_0" index="0" allow="rail_urban" speed="27.78" length="30.68" shape="593.96,517.35 569.26,535.55"/>
        <lane id="64797654#8_1" index="1" allow="rail_urban" speed="27.78" length="30.68" shape="595.86,519.92 571.16,538.13"/>
    </edge>
    <edge id="64797654#9" from="59824195" to="266777507" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#9_0" index="0" allow="rail_urban" speed="27.78" length="128.34" shape="567.03,537.09 459.17,606.63"/>
        <lane id="64797654#9_1" index="1" allow="rail_urban" speed="27.78" length="128.34" shape="568.77,539.77 460.91,609.32"/>
    </edge>
    <edge id="66654719#0" from="806386164" to="853135513" priority="-1" type="highway.footway">
        <lane id="66654719#0_0" index="0" allow="pedestrian" speed="8.33" length="1.05" shape="1252.47,527.25 1252.44,528.30"/>
    </edge>
    <edge id="66654719#1" from="853135513" to="513585702" priority="-1" type="highway.footway" shape="1253.92,532.42 1253.43,548.22 1284.60,549.17 1321.94,550.32 1344.00,553.38">
        <lane id="66654719#1_0" index="0" allow="pedestrian" speed="8.33" length="104.16" shape="1252.15,537.86 1251.78,549.77 1284.55,550.77 1321.81,551.92 1343.78,554.96"/>
    </edge>
    <edge id="71763552" from="853135507" to="853135516" priority="-1" type="highway.footway">
        <lane id="71763552_0" index="0" allow="pedestrian" speed="8.33" length="14.81" shape="1249.21,531.63 1234.44,530.56"/>
    </edge>
    <edge id="71763553" from="853135513" to="853135507" priority="-1" type="highway.footway">
        <lane id="71763553_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="1249.02,531.72 1248.83,531.76"/>
    </edge>
    <edge id="7745711#0" from="26154200" to="62004677" priority="-1" type="highway.residential" spreadType="center" shape="890.37,532.50 900.86,529.82 936.42,525.19">
        <lane id="7745711#0_0" index="0" allow="pedestrian" speed="8.33" length="31.84" width="2.00" shape="898.11,532.18 901.16,531.40 929.45,527.71"/>
        <lane id="7745711#0_1" index="1" disallow="pedestrian" speed="8.33" length="31.84" shape="897.47,529.66 900.67,528.84 929.12,525.13"/>
    </edge>
    <edge id="7745711#1" from="62004677" to="264778811" priority="-1" type="highway.residential" spreadType="center" shape="936.35,525.20 1008.05,520.86">
        <lane id="7745711#1_0" index="0" allow="pedestrian" speed="8.33" length="62.16" width="2.00" shape="941.41,526.49 1003.46,522.74"/>
        <lane id="7745711#1_1" index="1" disallow="pedestrian" speed="8.33" length="62.16" shape="941.25,523.90 1003.30,520.14"/>
    </edge>
    <edge id="7745711#2" from="264778811" to="276419026" priority="-1" type="highway.residential" spreadType="center" shape="1008.01,520.86 1047.96,520.02">
        <lane id="7745711#2_0" index="0" allow="pedestrian" speed="8.33" length="27.91" width="2.00" shape="1012.68,522.36 1040.59,521.78"/>
        <lane id="7745711#2_1" index="1" disallow="pedestrian" speed="8.33" length="27.91" shape="1012.63,519.76 1040.53,519.18"/>
    </edge>
    <edge id="7745716#0" from="35651461" to="634580664" priority="-1" type="highway.residential" spreadType="center" shape="1048.98,504.28 1073.74,504.65">
        <lane id="7745716#0_0" index="0" allow="pedestrian" speed="8.33" length="13.33" width="2.00" shape="1056.04,505.99 1069.37,506.18"/>
        <lane id="7745716#0_1" index="1" disallow="pedestrian" speed="8.33" length="13.33" shape="1056.08,503.39 1069.41,503.59"/>
    </edge>
    <edge id="7745716#1" from="634580664" to="270703437" priority="-1" type="highway.residential" spreadType="center" shape="1073.72,504.65 1106.90,505.59 1147.84,506.75">
        <lane id="7745716#1_0" index="0" allow="pedestrian" speed="8.33" length="64.42" width="2.00" shape="1078.82,506.39 1106.86,507.19 1143.22,508.22"/>
        <lane id="7745716#1_1" index="1" disallow="pedestrian" speed="8.33" length="64.42" shape="1078.90,503.80 1106.93,504.59 1143.29,505.62"/>
    </edge>
    <edge id="7745716#2" from="270703437" to="270703391" priority="-1" type="highway.residential" spreadType="center" shape="1147.86,506.75 1160.89,506.94">
        <lane id="7745716#2_0" index="0" allow="pedestrian" speed="8.33" length="3.56" width="2.00" shape="1152.70,508.42 1156.26,508.47"/>
        <lane id="7745716#2_1" index="1" disallow="pedestrian" speed="8.33" length="3.56" shape="1152.74,505.82 1156.30,505.87"/>
    </edge>
    <edge id="7745716#3" from="270703391" to="634580663" priority="-1" type="highway.residential" spreadType="center" shape="1160.86,506.94 1212.43,509.05">
        <lane id="7745716#3_0" index="0" allow="pedestrian" speed="8.33" length="42.08" width="2.00" shape="1165.55,508.73 1207.60,510.45"/>
        <lane id="7745716#3_1" index="1" disallow="pedestrian" speed="8.33" length="42.08" shape="1165.66,506.13 1207.70,507.85"/>
    </edge>
    <edge id="7745716#4" from="634580663" to="296893556" priority="-1" type="highway.residential" spreadType="center" shape="1212.45,509.05 1217.21,509.14">
        <lane id="7745716#4_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="1214.16,510.68 1214.36,510.69"/>
        <lane id="7745716#4_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" shape="1214.21,508.08 1214.41,508.09"/>
    </edge>
    <edge id="7745716#5" from="296893556" to="289047648" priority="-1" type="highway.residential" spreadType="center" shape="1217.22,509.14 1234.03,509.29">
        <lane id="7745716#5_0" index="0" allow="pedestrian" speed="8.33" length="7.03" width="2.00" shape="1221.05,510.77 1228.08,510.84"/>
        <lane id="7745716#5_1" index="1" disallow="pedestrian" speed="8.33" length="7.03" shape="1221.08,508.17 1228.11,508.24"/>
    </edge>
    <edge id="7745716#6" from="289047648" to="59612368" priority="-1" type="highway.residential" spreadType="center" shape="1234.00,509.29 1286.60,511.17 1291.00,511.06 1311.90,511.99 1353.01,513.15 1399.44,514.08">
        <lane id="7745716#6_0" index="0" allow="pedestrian" speed="8.33" length="161.69" width="2.00" shape="1237.78,511.03 1286.60,512.77 1290.98,512.66 1311.85,513.59 1352.97,514.75 1399.41,515.68"/>
        <lane id="7745716#6_1" index="1" disallow="pedestrian" speed="8.33" length="161.69" shape="1237.87,508.43 1286.61,510.17 1291.01,510.06 1311.94,510.99 1353.03,512.15 1399.46,513.08"/>
    </edge>
    <edge id="7782975#0" from="26189946" to="293696357" priority="-1" type="highway.residential" shape="437.73,1079.29 570.21,1035.41 615.61,1018.85 669.80,996.09">
        <lane id="7782975#0_0" index="0" allow="pedestrian" speed="8.33" length="242.46" width="2.00" shape="439.05,1083.28 571.59,1039.38 617.14,1022.76 667.34,1001.68"/>
        <lane id="7782975#0_1" index="1" disallow="pedestrian" speed="8.33" length="242.46" shape="438.23,1080.81 570.74,1036.92 616.19,1020.34 666.34,999.28"/>
    </edge>
    <edge id="7782975#1" from="293696357" to="667901709" priority="-1" type="highway.residential">
        <lane id="7782975#1_0" index="0" allow="pedestrian" speed="8.33" length="0.33" width="2.00" shape="675.70,998.39 676.01,998.28"/>
        <lane id="7782975#1_1" index="1" disallow="pedestrian" speed="8.33" length="0.33" shape="674.80,995.95 675.11,995.84"/>
    </edge>
    <edge id="7782975#2" from="667901709" to="269964106" priority="-1" type="highway.residential" shape="679.07,992.68 797.61,953.16 806.45,952.59">
        <lane id="7782975#2_0" index="0" allow="pedestrian" speed="8.33" length="119.75" width="2.00" shape="684.61,995.26 797.89,957.49"/>
        <lane id="7782975#2_1" index="1" disallow="pedestrian" speed="8.33" length="119.75" shape="683.79,992.79 797.71,954.81"/>
    </edge>
    <edge id="7782975#3" from="269964106" to="26189950" priority="-1" type="highway.residential" shape="806.45,952.59 815.95,951.73 824.89,951.39 833.59,952.68 839.54,953.73">
        <lane id="7782975#3_0" index="0" allow="pedestrian" speed="8.33" length="21.73" width="2.00" shape="815.18,956.02 816.22,955.92 824.66,955.60 832.92,956.83 836.40,957.44"/>
        <lane id="7782975#3_1" index="1" disallow="pedestrian" speed="8.33" length="21.73" shape="814.94,953.43 816.05,953.33 824.80,952.99 833.33,954.26 836.85,954.88"/>
    </edge>
    <edge id="7782975#4" from="26189950" to="53251264" priority="-1" type="highway.residential" shape="839.54,953.73 846.72,955.54 853.56,958.18 945.19,997.37">
        <lane id="7782975#4_0" index="0" allow="pedestrian" speed="8.33" length="101.41" width="2.00" shape="845.45,959.55 851.98,962.07 938.60,999.12"/>
        <lane id="7782975#4_1" index="1" disallow="pedestrian" speed="8.33" length="101.41" shape="846.09,957.03 846.23,957.07 852.96,959.66 939.63,996.73"/>
    </edge>
    <edge id="8013387" from="34677731" to="34677738" priority="-1" type="highway.residential">
        <lane id="8013387_0" index="0" allow="pedestrian" speed="8.33" length="58.18" width="2.00" shape="1213.19,386.78 1203.27,329.45"/>
        <lane id="8013387_1" index="1" disallow="pedestrian" speed="8.33" length="58.18" shape="1210.63,387.22 1200.71,329.90"/>
    </edge>
    <edge id="8034799#0" from="34677652" to="1476473564" priority="-1" type="highway.residential">
        <lane id="8034799#0_0" index="0" allow="pedestrian" speed="8.33" length="16.77" width="2.00" shape="1015.86,851.75 1021.57,835.98"/>
        <lane id="8034799#0_1" index="1" disallow="pedestrian" speed="8.33" length="16.77" shape="1013.42,850.86 1019.13,835.09"/>
    </edge>
    <edge id="8034799#1" from="1476473564" to="1476473559" priority="-1" type="highway.residential">
        <lane id="8034799#1_0" index="0" allow="pedestrian" speed="8.33" length="8.76" width="2.00" shape="1024.93,826.78 1027.98,818.57"/>
        <lane id="8034799#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.76" shape="1022.49,825.88 1025.54,817.67"/>
    </edge>
    <edge id="8034799#2" from="1476473559" to="1835408176" priority="-1" type="highway.residential">
        <lane id="8034799#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="1031.27,809.35 1031.33,809.16"/>
        <lane id="8034799#2_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" shape="1028.79,808.56 1028.86,808.37"/>
    </edge>
    <edge id="8034799#3" from="1835408176" to="34677659" priority="-1" type="highway.residential">
        <lane id="8034799#3_0" index="0" allow="pedestrian" speed="8.33" length="25.78" width="2.00" shape="1034.09,800.45 1041.88,775.88"/>
        <lane id="8034799#3_1" index="1" disallow="pedestrian" speed="8.33" length="25.78" shape="1031.62,799.67 1039.40,775.10"/>
    </edge>
    <edge id="8034799#4" from="34677659" to="1367507447" priority="-1" type="highway.residential">
        <lane id="8034799#4_0" index="0" allow="pedestrian" speed="8.33" length="84.87" width="2.00" shape="1043.75,766.87 1047.10,682.07"/>
        <lane id="8034799#4_1" index="1" disallow="pedestrian" speed="8.33" length="84.87" shape="1041.16,766.77 1044.50,681.97"/>
    </edge>
    <edge id="8034799#5" from="1367507447" to="467011002" priority="-1" type="highway.residential">
        <lane id="8034799#5_0" index="0" allow="pedestrian" speed="8.33" length="5.87" width="2.00" shape="1047.47,672.68 1047.70,666.81"/>
        <lane id="8034799#5_1" index="1" disallow="pedestrian" speed="8.33" length="5.87" shape="1044.87,672.57 1045.11,666.71"/>
    </edge>
    <edge id="8034799#6" from="467011002" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="1043.71,661.50 1044.69,632.18">
        <lane id="8034799#6_0" index="0" allow="pedestrian" speed="8.33" length="17.46" width="2.00" shape="1048.05,657.34 1048.63,639.89"/>
        <lane id="8034799#6_1" index="1" disallow="pedestrian" speed="8.33" length="17.46" shape="1045.45,657.25 1046.04,639.80"/>
    </edge>
    <edge id="9363503#0" from="70936994" to="1356130740" priority="-1" type="highway.residential" spreadType="center" shape="920.30,441.48 929.20,490.63">
        <lane id="9363503#0_0" index="0" allow="pedestrian" speed="8.33" length="37.52" width="2.00" shape="920.12,449.48 926.80,486.39"/>
        <lane id="9363503#0_1" index="1" disallow="pedestrian" speed="8.33" length="37.52" shape="922.68,449.01 929.36,485.93"/>
    </edge>
    <edge id="9363503#1" from="1356130740" to="62004677" priority="-1" type="highway.residential" spreadType="center" shape="929.20,490.63 935.31,524.38">
        <lane id="9363503#1_0" index="0" allow="pedestrian" speed="8.33" length="24.14" width="2.00" shape="928.48,495.66 932.78,519.42"/>
        <lane id="9363503#1_1" index="1" disallow="pedestrian" speed="8.33" length="24.14" shape="931.04,495.20 935.34,518.95"/>
    </edge>

    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrrgGGggrrrrrgGGggGGrrGGrr"/>
        <phase duration="5"  state="rrrrrgGGggrrrrrgGGggrrrrrrrr"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyyrrrrrrrr"/>
        <phase duration="37" state="gGGggrrrrrgGGggrrrrrrrGGrrGG"/>
        <phase duration="5"  state="gGGggrrrrrgGGggrrrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="1192507866" type="priority" x="1069.00" y="788.12" incLanes="-103268088#0_0 26384298_0" intLanes=":1192507866_0_0 :1192507866_1_0" shape="1072.21,787.96 1065.88,788.88 1071.92,786.78 1072.07,787.21 1072.11,787.36 1072.14,787.51 1072.17,787.70">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1356130726" type="dead_end" x="940.43" y="489.29" incLanes="121068765_0" intLanes="" shape="940.43,489.29 940.80,492.47 940.43,489.29"/>
    <junction id="1356130728" type="priority" x="1005.36" y="622.10" incLanes="23209601#3_0 23209601#3_1 23209601#3_2 -121068764_0 :1356130728_w0_0" intLanes=":1356130728_5_0 :1356130728_1_0 :1356130728_1_1 :1356130728_3_0 :1356130728_4_0 :1356130728_c0_0" shape="1009.94,616.79 1010.14,625.19 1001.14,625.61 1000.55,617.23 1001.38,616.99 1001.66,616.74 1001.86,616.40 1001.98,615.98 1002.01,615.47 1008.40,615.33 1008.59,616.16 1008.81,616.44 1009.10,616.64 1009.48,616.76">
        <request index="0" response="100000" foes="110000" cont="1"/>
        <request index="1" response="000000" foes="001000" cont="0"/>
        <request index="2" response="000000" foes="001000" cont="0"/>
        <request index="3" response="000110" foes="100110" cont="0"/>
        <request index="4" response="000001" foes="100001" cont="0"/>
        <request index="5" response="011000" foes="011001" cont="0"/>
    </junction>
    <junction id="1356130740" type="priority" x="930.18" y="490.45" incLanes="-121068765_0 9363503#0_0 9363503#0_1 :1356130740_w2_0" intLanes=":1356130740_0_0 :1356130740_c0_0" shape="933.15,486.91 933.84,493.27 933.04,493.53 932.79,493.76 932.63,494.07 932.57,494.46 932.61,494.91 927.50,495.84 925.82,486.57 930.94,485.65 931.30,486.44 931.62,486.70 932.04,486.86 932.55,486.93">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="1356130749" type="priority" x="1001.47" y="579.49" incLanes="121068764_0" intLanes=":1356130749_0_0" shape="1001.47,579.49 1004.67,579.33 1001.47,579.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130757" type="priority" x="1046.30" y="567.02" incLanes="25363135#1_0 25363135#1_1 -121068757_0 -25363135#2_0 -25363135#2_1 :1356130757_w1_0" intLanes=":1356130757_0_0 :1356130757_1_0 :1356130757_c0_0" shape="1041.26,562.20 1051.66,562.56 1051.81,563.40 1052.02,563.70 1052.32,563.92 1052.72,564.07 1053.21,564.13 1052.92,570.52 1052.08,570.65 1051.78,570.85 1051.57,571.13 1051.43,571.50 1051.38,571.96 1040.99,571.70">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1356130762" type="dead_end" x="1064.38" y="567.93" incLanes="121068757_0" intLanes="" shape="1064.38,567.93 1064.19,571.12 1064.38,567.93"/>
    <junction id="1356130767" type="priority" x="942.55" y="562.23" incLanes="-121068763_0" intLanes=":1356130767_0_0" shape="942.55,562.23 943.51,565.28 942.55,562.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130769" type="priority" x="905.31" y="573.89" incLanes="121068763_0 29136063#0_0 29136063#0_1 29136063#0_2 :1356130769_w0_0" intLanes=":1356130769_0_0 :1356130769_1_0 :1356130769_5_0 :1356130769_3_0 :1356130769_3_1 :1356130769_c0_0" shape="910.90,568.79 912.81,574.89 912.08,575.30 911.87,575.58 911.77,575.92 911.78,576.31 911.90,576.75 904.01,579.64 900.79,570.71 908.71,567.90 909.17,568.63 909.51,568.83 909.90,568.92 910.37,568.91">
        <request index="0" response="011000" foes="111000" cont="0"/>
        <request index="1" response="000100" foes="100100" cont="0"/>
        <request index="2" response="100000" foes="100010" cont="1"/>
        <request index="3" response="000000" foes="000001" cont="0"/>
        <request index="4" response="000000" foes="000001" cont="0"/>
        <request index="5" response="000011" foes="000111" cont="0"/>
    </junction>
    <junction id="1356135510" type="priority" x="1109.86" y="787.73" incLanes="121069898#1_0" intLanes=":1356135510_0_0" shape="1109.86,787.73 1113.01,787.17 1109.86,787.73">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356135514" type="priority" x="1103.40" y="845.88" incLanes="-206498911#3_0 -206498911#3_1 206498911#2_0 206498911#2_1 -121069900_0 :1356135514_w1_0" intLanes=":1356135514_0_0 :1356135514_1_0 :1356135514_c0_0" shape="1107.11,840.01 1108.76,850.28 1099.48,851.78 1097.82,841.51 1098.62,841.22 1098.87,840.97 1099.02,840.65 1099.08,840.26 1099.03,839.80 1105.33,838.65 1105.66,839.51 1105.92,839.79 1106.25,839.97 1106.64,840.04">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1356135515" type="right_before_left" x="1075.76" y="834.33" incLanes="-121069898#0_0 -103268088#1_0 103268088#0_0" intLanes=":1356135515_0_0 :1356135515_1_0 :1356135515_2_0 :1356135515_3_0 :1356135515_4_0 :1356135515_5_0 :1356135515_6_0 :1356135515_7_0 :1356135515_8_0" shape="1079.98,830.50 1080.87,836.84 1080.07,837.12 1079.82,837.37 1079.65,837.68 1079.58,838.07 1079.61,838.53 1073.27,839.45 1071.92,830.16 1078.25,829.23 1078.54,830.03 1078.79,830.29 1079.11,830.45 1079.51,830.53">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="1356135516" type="priority" x="1100.48" y="830.83" incLanes="-121069898#1_0 121069900_0 121069898#0_0" intLanes=":1356135516_0_0 :1356135516_1_0 :1356135516_2_0 :1356135516_3_0" shape="1104.89,826.98 1105.78,833.31 1104.99,833.59 1104.74,833.84 1104.59,834.15 1104.54,834.54 1104.59,834.99 1098.32,836.27 1097.95,835.27 1097.67,834.94 1097.33,834.72 1096.92,834.62 1096.46,834.63 1095.56,828.29">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="1367507446" type="priority" x="1005.48" y="675.77" incLanes="122351619_0" intLanes=":1367507446_0_0" shape="1005.48,675.77 1005.60,672.57 1005.48,675.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1367507447" type="priority" x="1043.09" y="677.20" incLanes="-8034799#5_0 -8034799#5_1 8034799#4_0 8034799#4_1 -122351619_0 :1367507447_w1_0 :1367507447_w2_0 :1367507447_w0_0" intLanes=":1367507447_7_0 :1367507447_1_0 :1367507447_2_0 :1367507447_8_0 :1367507447_4_0 :1367507447_5_0 :1367507447_6_0 :1367507447_c0_0 :1367507447_c1_0 :1367507447_c2_0" shape="1038.08,672.31 1048.47,672.72 1048.10,682.11 1037.71,681.70 1037.57,680.86 1037.38,680.56 1037.09,680.34 1036.73,680.20 1036.27,680.14 1036.51,673.75 1037.36,673.61 1037.66,673.42 1037.88,673.13 1038.02,672.76">
        <request index="0" response="1000000000" foes="1011001000" cont="1"/>
        <request index="1" response="0000000000" foes="0110111000" cont="0"/>
        <request index="2" response="0000000000" foes="0110100000" cont="0"/>
        <request index="3" response="1000000011" foes="1101100011" cont="1"/>
        <request index="4" response="0100000010" foes="1100000010" cont="0"/>
        <request index="5" response="0010001110" foes="1010001110" cont="0"/>
        <request index="6" response="0000001001" foes="1000001001" cont="0"/>
        <request index="7" response="0000000111" foes="0000100111" cont="0"/>
        <request index="8" response="0000001110" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="1424270250" type="priority" x="799.35" y="932.55" incLanes="129013950_0 38167738#0_0 38167738#0_1 -38167738#1_0 -38167738#1_1 :1424270250_w1_0" intLanes=":1424270250_0_0 :1424270250_1_0 :1424270250_c0_0" shape="804.96,927.49 806.83,933.61 806.09,934.01 805.88,934.29 805.78,934.63 805.79,935.02 805.90,935.46 796.10,938.94 792.98,929.83 802.85,926.57 803.29,927.30 803.61,927.51 804.00,927.61 804.45,927.60">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1424270251" type="priority" x="870.11" y="910.95" incLanes="-26562389#2_0 26562389#1_0 -129013950_0" intLanes=":1424270251_0_0 :1424270251_1_0 :1424270251_2_0 :1424270251_3_0" shape="868.68,906.96 874.26,910.09 866.79,921.51 861.50,917.91 861.81,917.26 861.78,917.08 861.62,917.00 861.33,917.00 860.91,917.10 859.04,910.98 861.32,910.47 864.78,910.10 866.16,909.68 867.43,908.73">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="1424274807" type="priority" x="749.84" y="782.71" incLanes="38167738#6_0 38167738#6_1 -129014453_0 -38167738#7_0 -38167738#7_1 :1424274807_w1_0 :1424274807_w2_0 :1424274807_w0_0" intLanes=":1424274807_0_0 :1424274807_7_0 :1424274807_2_0 :1424274807_3_0 :1424274807_4_0 :1424274807_8_0 :1424274807_6_0 :1424274807_c0_0 :1424274807_c1_0 :1424274807_c2_0" shape="756.27,785.67 746.38,788.88 745.96,788.15 745.67,787.94 745.33,787.83 744.94,787.84 744.50,787.95 742.40,781.90 743.21,781.45 743.44,781.14 743.56,780.79 743.58,780.39 743.48,779.94 753.38,776.74">
        <request index="0" response="0000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101100000" foes="0111111000" cont="1"/>
        <request index="2" response="0011000000" foes="0111000000" cont="0"/>
        <request index="3" response="1001000011" foes="1101000011" cont="0"/>
        <request index="4" response="0000100010" foes="0100100010" cont="0"/>
        <request index="5" response="0100000000" foes="1100010010" cont="1"/>
        <request index="6" response="0000000000" foes="1010001110" cont="0"/>
        <request index="7" response="0001000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000011100" foes="0000111110" cont="0"/>
        <request index="9" response="0001100001" foes="0001101001" cont="0"/>
    </junction>
    <junction id="1424274808" type="priority" x="702.91" y="768.77" incLanes="129014453_0" intLanes=":1424274808_0_0" shape="702.91,768.77 705.96,767.80 702.91,768.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1476473555" type="priority" x="995.50" y="828.55" incLanes="134220302_0" intLanes=":1476473555_0_0" shape="995.50,828.55 995.43,825.35 995.50,828.55">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1476473559" type="priority" x="1026.51" y="810.47" incLanes="-8034799#2_0 -8034799#2_1 8034799#1_0 8034799#1_1 -134220300_0 :1476473559_w1_0 :1476473559_w2_0 :1476473559_w0_0" intLanes=":1476473559_7_0 :1476473559_1_0 :1476473559_2_0 :1476473559_8_0 :1476473559_4_0 :1476473559_5_0 :1476473559_6_0 :1476473559_c0_0 :1476473559_c1_0 :1476473559_c2_0" shape="1022.48,805.99 1032.39,809.13 1028.92,818.92 1019.17,815.30 1019.29,814.52 1019.19,814.26 1018.97,814.07 1018.63,813.97 1018.19,813.94 1017.98,807.55 1020.28,807.31 1021.13,807.09 1021.78,806.79 1022.23,806.43">
        <request index="0" response="1000000000" foes="1011001000" cont="1"/>
        <request index="1" response="0000000000" foes="0110111000" cont="0"/>
        <request index="2" response="0000000000" foes="0110100000" cont="0"/>
        <request index="3" response="1000000011" foes="1101100011" cont="1"/>
        <request index="4" response="0100000010" foes="1100000010" cont="0"/>
        <request index="5" response="0010001110" foes="1010001110" cont="0"/>
        <request index="6" response="0000001001" foes="1000001001" cont="0"/>
        <request index="7" response="0000000111" foes="0000100111" cont="0"/>
        <request index="8" response="0000001110" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="1476473561" type="priority" x="994.66" y="811.51" incLanes="134220300_0" intLanes=":1476473561_0_0" shape="994.66,811.51 994.56,808.31 994.66,811.51">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1476473564" type="priority" x="1019.99" y="828.02" incLanes="-8034799#1_0 -8034799#1_1 8034799#0_0 8034799#0_1 -134220302_0 :1476473564_w1_0 :1476473564_w2_0 :1476473564_w0_0" intLanes=":1476473564_7_0 :1476473564_1_0 :1476473564_2_0 :1476473564_8_0 :1476473564_4_0 :1476473564_5_0 :1476473564_6_0 :1476473564_c0_0 :1476473564_c1_0 :1476473564_c2_0" shape="1016.12,823.51 1025.87,827.13 1022.51,836.32 1012.74,832.78 1012.85,832.00 1012.74,831.73 1012.52,831.54 1012.19,831.43 1011.75,831.40 1011.61,825.00 1013.88,824.80 1014.73,824.58 1015.39,824.30 1015.85,823.94">
        <request index="0" response="1000000000" foes="1011001000" cont="1"/>
        <request index="1" response="0000000000" foes="0110111000" cont="0"/>
        <request index="2" response="0000000000" foes="0110100000" cont="0"/>
        <request index="3" response="1000000011" foes="1101100011" cont="1"/>
        <request index="4" response="0100000010" foes="1100000010" cont="0"/>
        <request index="5" response="0010001110" foes="1010001110" cont="0"/>
        <request index="6" response="0000001001" foes="1000001001" cont="0"/>
        <request index="7" response="0000000111" foes="0000100111" cont="0"/>
        <request index="8" response="0000001110" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="1497216949" type="priority" x="576.04" y="461.14" incLanes="136492644_0" intLanes=":1497216949_0_0" shape="576.04,461.14 574.45,458.36 576.04,461.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1497216952" type="priority" x="583.78" y="485.23" incLanes="-136492644_0" intLanes=":1497216952_0_0" shape="583.78,485.23 582.12,482.50 583.78,485.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1713349266" type="priority" x="832.63" y="331.10" incLanes="64797654#0_0 64797654#0_1" intLanes=":1713349266_0_0 :1713349266_0_1" shape="830.76,328.51 834.50,333.69 830.76,328.51">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1757034233" type="priority" x="1018.54" y="1048.19" incLanes="-22959383_0 -22959383_1" intLanes=":1757034233_0_0" shape="1018.54,1048.19 1013.98,1045.69 1018.54,1048.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1771199559" type="priority" x="655.46" y="471.05" incLanes="33049407#2_0 33049407#2_1 64797654#5_0 64797654#5_1 -33049407#3_0 -33049407#3_1 -165574143_0 -165574143_1 :1771199559_w0_0" intLanes=":1771199559_0_0 :1771199559_1_0 :1771199559_2_0 :1771199559_3_0 :1771199559_16_0 :1771199559_5_0 :1771199559_6_0 :1771199559_7_0 :1771199559_8_0 :1771199559_17_0 :1771199559_10_0 :1771199559_18_0 :1771199559_12_0 :1771199559_13_0 :1771199559_14_0 :1771199559_15_0 :1771199559_c0_0" shape="658.38,461.98 664.93,470.06 654.10,479.15 647.25,471.32 647.88,470.25 647.91,469.56 647.76,468.77 647.42,467.89 646.89,466.90 655.79,461.53 656.54,462.34 656.96,462.50 657.40,462.49 657.88,462.32">
        <request index="0"  response="10000001000010000" foes="11000001000010000" cont="0"/>
        <request index="1"  response="00000001000110000" foes="00111101000110000" cont="0"/>
        <request index="2"  response="00000011001110000" foes="00110111001110000" cont="0"/>
        <request index="3"  response="00100000111110000" foes="00100000111110000" cont="0"/>
        <request index="4"  response="10000000000000000" foes="11000001000001111" cont="1"/>
        <request index="5"  response="00000000000000000" foes="00111101000001110" cont="0"/>
        <request index="6"  response="00000000000000000" foes="00100111000001000" cont="0"/>
        <request index="7"  response="00000000100000000" foes="00100000100001000" cont="0"/>
        <request index="8"  response="00000000000000000" foes="00100000010001000" cont="0"/>
        <request index="9"  response="10000000001110000" foes="11100000001110111" cont="1"/>
        <request index="10" response="00000000001000000" foes="00000000001000000" cont="0"/>
        <request index="11" response="00011000001100110" foes="00011000001100110" cont="1"/>
        <request index="12" response="00000000000100010" foes="10000100000100010" cont="0"/>
        <request index="13" response="00000010000100110" foes="10000110000100110" cont="0"/>
        <request index="14" response="00000001111100110" foes="10000001111101110" cont="0"/>
        <request index="15" response="00000001000010001" foes="10000001000010001" cont="0"/>
        <request index="16" response="01111000000000000" foes="01111001000010001" cont="0"/>
    </junction>
    <junction id="1778997184" type="priority" x="896.38" y="583.69" incLanes="166445406_0 166445406_1 166445406_2" intLanes=":1778997184_0_0 :1778997184_0_1" shape="899.45,582.78 891.50,585.50 891.39,585.16 899.38,582.57">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1778997188" type="priority" x="840.86" y="674.73" incLanes="61734682#3_0 61734682#3_1 61734682#3_2" intLanes=":1778997188_0_0 :1778997188_0_1" shape="839.97,671.65 842.69,679.60 842.53,679.66 839.60,671.78">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1797730557" type="dead_end" x="1526.90" y="612.94" incLanes="" intLanes="" shape="1527.19,616.13 1526.43,607.76"/>
    <junction id="1835408176" type="priority" x="1029.09" y="802.34" incLanes="-8034799#3_0 -8034799#3_1 8034799#2_0 8034799#2_1 -25952467_0 :1835408176_w1_0" intLanes=":1835408176_0_0 :1835408176_1_0 :1835408176_c0_0" shape="1025.13,797.61 1035.05,800.76 1032.12,809.98 1022.21,806.83 1022.29,806.03 1022.17,805.75 1021.95,805.54 1021.61,805.42 1021.16,805.37 1021.30,798.97 1023.23,798.85 1023.95,798.67 1024.51,798.40 1024.90,798.05">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1881108785" type="dead_end" x="921.82" y="341.67" incLanes="-177688397_0" intLanes="" shape="921.82,341.67 922.59,338.56 921.82,341.67"/>
    <junction id="1881838954" type="priority" x="1287.84" y="936.18" incLanes="23335805#2_0" intLanes=":1881838954_0_0" shape="1287.81,934.57 1288.15,937.76 1287.90,937.78 1287.50,934.61">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1881881963" type="dead_end" x="1577.73" y="905.57" incLanes="23335805#3_0" intLanes="" shape="1577.88,907.16 1577.58,903.98"/>
    <junction id="1894312954" type="priority" x="1232.99" y="511.65" incLanes="26384275#0_0 179093197_0 -26384275#1_0" intLanes=":1894312954_0_0 :1894312954_1_0 :1894312954_2_0 :1894312954_3_0" shape="1231.63,505.28 1237.74,507.18 1238.79,508.67 1238.54,515.07 1236.83,515.17 1236.20,515.35 1235.71,515.62 1235.38,515.97 1235.20,516.42 1228.95,515.01">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="21613360" type="priority" x="1408.13" y="632.21" incLanes="30425847#3_0 30425847#3_1 30425847#3_2" intLanes=":21613360_0_0 :21613360_0_1" shape="1407.99,629.01 1408.74,637.38 1408.42,637.40 1407.71,629.03">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="247378375" type="priority" x="1043.49" y="1085.68" incLanes="-25068700_0 -25068700_1" intLanes=":247378375_0_0" shape="1043.49,1085.68 1038.29,1085.68 1043.49,1085.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="247378385" type="priority" x="1032.62" y="857.20" incLanes="-206498911#1_0 -206498911#1_1 22959383_0 22959383_1 206498911#0_0 206498911#0_1 :247378385_w1_0 :247378385_w0_0" intLanes=":247378385_0_0 :247378385_1_0 :247378385_2_0 :247378385_9_0 :247378385_4_0 :247378385_5_0 :247378385_6_0 :247378385_7_0 :247378385_8_0 :247378385_c0_0 :247378385_c1_0" shape="1037.80,851.11 1039.43,861.38 1038.29,862.04 1037.86,862.70 1037.51,863.58 1037.25,864.69 1037.08,866.01 1026.72,865.13 1026.60,864.05 1026.35,863.69 1025.99,863.46 1025.51,863.36 1024.91,863.38 1023.65,853.05">
        <request index="0"  response="00000010000" foes="11100010000" cont="0"/>
        <request index="1"  response="00011010000" foes="01011110000" cont="0"/>
        <request index="2"  response="00010001000" foes="01010001000" cont="0"/>
        <request index="3"  response="01000000000" foes="01010000100" cont="1"/>
        <request index="4"  response="10000000000" foes="10110000011" cont="0"/>
        <request index="5"  response="00001000010" foes="00001000010" cont="0"/>
        <request index="6"  response="00000000000" foes="10000100010" cont="0"/>
        <request index="7"  response="00000011000" foes="11000011110" cont="0"/>
        <request index="8"  response="00000010001" foes="10000010001" cont="0"/>
        <request index="9"  response="00010000111" foes="00010001111" cont="0"/>
        <request index="10" response="00111000001" foes="00111010001" cont="0"/>
    </junction>
    <junction id="260700116" type="dead_end" x="956.40" y="371.69" incLanes="-177688392_0 24038475#0_0 -24038475#1_0 177688397_0" intLanes="" shape="955.59,358.16 963.69,364.57 964.05,365.33 964.31,365.56 964.64,365.67 965.03,365.69 965.48,365.59 967.34,371.72 965.23,372.40 963.54,373.04 962.25,373.65 961.38,374.22 960.91,374.75 960.86,375.25 954.75,377.15 954.12,375.62 953.75,375.06 953.35,374.63 952.91,374.33 952.44,374.17 954.14,367.37"/>
    <junction id="260700545" type="right_before_left" x="1066.50" y="780.93" incLanes="-24038534#1_0 -26384298_0 24038534#0_0" intLanes=":260700545_0_0 :260700545_1_0 :260700545_2_0 :260700545_3_0 :260700545_4_0 :260700545_5_0 :260700545_6_0 :260700545_7_0 :260700545_8_0" shape="1070.40,776.54 1072.09,782.72 1071.34,783.09 1071.13,783.37 1071.03,783.70 1071.03,784.08 1071.14,784.53 1065.09,786.63 1064.30,784.74 1063.89,784.02 1063.46,783.45 1063.02,783.03 1062.56,782.76 1065.02,776.85 1066.94,777.39 1067.67,777.35 1068.40,777.17 1069.27,776.88">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="260700546" type="priority" x="1078.04" y="849.98" incLanes="-206498911#2_0 -206498911#2_1 206498911#1_0 206498911#1_1 103268088#1_0 :260700546_w1_0 :260700546_w2_0 :260700546_w0_0" intLanes=":260700546_7_0 :260700546_1_0 :260700546_2_0 :260700546_8_0 :260700546_4_0 :260700546_5_0 :260700546_6_0 :260700546_c0_0 :260700546_c1_0 :260700546_c2_0" shape="1081.93,844.08 1083.59,854.35 1074.28,855.84 1072.65,845.57 1073.45,845.27 1073.70,845.00 1073.86,844.66 1073.93,844.25 1073.90,843.76 1080.23,842.84 1080.52,843.64 1080.77,843.89 1081.08,844.05 1081.47,844.12">
        <request index="0" response="1000000000" foes="1011001000" cont="1"/>
        <request index="1" response="0000000000" foes="0110111000" cont="0"/>
        <request index="2" response="0000000000" foes="0110100000" cont="0"/>
        <request index="3" response="1000000011" foes="1101100011" cont="1"/>
        <request index="4" response="0100000010" foes="1100000010" cont="0"/>
        <request index="5" response="0010001110" foes="1010001110" cont="0"/>
        <request index="6" response="0000001001" foes="1000001001" cont="0"/>
        <request index="7" response="0000000111" foes="0000100111" cont="0"/>
        <request index="8" response="0000001110" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="26153672" type="priority" x="258.88" y="888.46" incLanes="61734682#0_0 61734682#0_1 61734682#0_2" intLanes=":26153672_0_0 :26153672_0_1" shape="258.31,885.31 260.04,893.53 259.57,893.61">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="26153898" type="priority" x="1423.44" y="794.19" incLanes="206498911#3_0 206498911#3_1" intLanes=":26153898_0_0" shape="1423.44,794.19 1424.27,799.32 1423.44,794.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26154191" type="priority" x="1052.34" y="187.75" incLanes="-33070760#0_0 -33070760#0_1" intLanes=":26154191_0_0" shape="1052.34,187.75 1056.43,184.54 1052.34,187.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26154200" type="priority" x="890.12" y="531.53" incLanes="29136063#1_0 29136063#1_1 29136063#1_2 :26154200_w0_0" intLanes=":26154200_3_0 :26154200_1_0 :26154200_1_1 :26154200_c0_0" shape="897.07,528.11 898.36,533.15 897.35,533.63 897.07,533.99 896.94,534.42 896.95,534.93 897.10,535.52 889.20,538.39 886.06,529.65 893.97,526.84 894.62,527.82 895.08,528.10 895.65,528.24 896.31,528.24">
        <request index="0" response="1000" foes="1000" cont="1"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="26155586" type="priority" x="974.43" y="917.75" incLanes="108892340#1_0 108892340#1_1 206498903_0 206498903_1 206498903_2 :26155586_w0_0 :26155586_w2_0" intLanes=":26155586_0_0 :26155586_0_1 :26155586_2_0 :26155586_c0_0 :26155586_c1_0" shape="965.97,912.61 983.27,914.99 982.04,917.84 981.14,918.67 980.21,919.49 979.39,920.60 978.79,922.31 968.61,920.19 968.30,917.37 967.62,916.43 966.86,915.49 966.24,914.29">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00000" foes="01000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00011" foes="00011" cont="0"/>
        <request index="4" response="00100" foes="00100" cont="0"/>
    </junction>
    <junction id="26189946" type="priority" x="437.73" y="1079.29" incLanes="-7782975#0_0 -7782975#0_1" intLanes=":26189946_0_0" shape="437.73,1079.29 436.10,1074.35 437.73,1079.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26189950" type="priority" x="839.54" y="953.73" incLanes="-26562389#0_0 -7782975#4_0 -7782975#4_1 7782975#3_0 7782975#3_1 :26189950_w0_0 :26189950_w1_0 :26189950_w2_0" intLanes=":26189950_0_0 :26189950_1_0 :26189950_2_0 :26189950_7_0 :26189950_4_0 :26189950_5_0 :26189950_8_0 :26189950_c0_0 :26189950_c1_0 :26189950_c2_0" shape="842.09,945.02 847.20,948.87 846.86,949.58 846.89,949.86 847.04,950.10 847.33,950.29 847.75,950.44 845.21,960.53 843.31,959.83 841.94,959.41 840.77,959.15 839.59,958.95 838.16,958.74 836.23,958.43 838.04,948.18 839.14,947.95 839.79,947.52 840.49,946.90 841.26,946.06">
        <request index="0" response="1000010000" foes="1010010000" cont="0"/>
        <request index="1" response="0101110000" foes="0111110000" cont="0"/>
        <request index="2" response="0001001000" foes="0011001000" cont="0"/>
        <request index="3" response="0010000000" foes="0111000100" cont="1"/>
        <request index="4" response="0000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010011000" foes="1010011110" cont="1"/>
        <request index="7" response="0000000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000111000" foes="0000111010" cont="0"/>
        <request index="9" response="0001110000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="26193288" type="priority" x="822.88" y="338.15" incLanes="64797654#1_0 64797654#1_1 29136063#3_0 29136063#3_1 29136063#3_2" intLanes=":26193288_0_0 :26193288_0_1 :26193288_2_0 :26193288_2_1" shape="825.84,332.06 829.59,337.24 829.06,338.15 829.01,338.85 829.09,339.70 829.32,340.72 829.68,341.90 821.74,344.65 821.34,343.96 821.07,343.81 820.77,343.78 820.42,343.88 820.03,344.10 816.32,338.89">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="264778809" type="priority" x="1051.15" y="471.45" incLanes="33070760#2_0 33070760#2_1 -33070760#3_0 -33070760#3_1 -24396404_0 :264778809_w1_0 :264778809_w2_0 :264778809_w0_0" intLanes=":264778809_7_0 :264778809_1_0 :264778809_2_0 :264778809_8_0 :264778809_4_0 :264778809_5_0 :264778809_6_0 :264778809_c0_0 :264778809_c1_0 :264778809_c2_0" shape="1046.24,466.90 1056.62,467.60 1055.98,477.02 1045.61,476.31 1045.50,475.49 1045.31,475.20 1045.03,475.00 1044.67,474.89 1044.21,474.86 1044.02,468.47 1045.21,468.26 1045.64,468.04 1045.95,467.74 1046.15,467.36">
        <request index="0" response="1000000000" foes="1011001000" cont="1"/>
        <request index="1" response="0000000000" foes="0110111000" cont="0"/>
        <request index="2" response="0000000000" foes="0110100000" cont="0"/>
        <request index="3" response="1000000011" foes="1101100011" cont="1"/>
        <request index="4" response="0100000010" foes="1100000010" cont="0"/>
        <request index="5" response="0010001110" foes="1010001110" cont="0"/>
        <request index="6" response="0000001001" foes="1000001001" cont="0"/>
        <request index="7" response="0000000111" foes="0000100111" cont="0"/>
        <request index="8" response="0000001110" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="264778811" type="priority" x="1007.99" y="519.86" incLanes="7745711#1_0 7745711#1_1 24396404_0" intLanes=":264778811_0_0 :264778811_1_0 :264778811_2_0 :264778811_3_0" shape="1012.60,518.16 1012.70,523.36 1003.52,523.74 1003.20,518.55 1004.02,518.33 1004.30,518.10 1004.49,517.80 1004.60,517.42 1004.61,516.96 1011.00,516.58 1011.22,517.47 1011.45,517.78 1011.75,518.00 1012.13,518.13">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="266777507" type="priority" x="458.78" y="608.79" incLanes="33049407#6_0 33049407#6_1 64797654#9_0 64797654#9_1 -33049407#7_0 -33049407#7_1" intLanes=":266777507_0_0 :266777507_1_0 :266777507_2_0 :266777507_3_0 :266777507_4_0 :266777507_5_0 :266777507_6_0 :266777507_7_0 :266777507_9_0" shape="457.22,603.61 462.86,612.35 460.35,613.97 454.69,605.24">
        <request index="0" response="000001000" foes="100001000" cont="0"/>
        <request index="1" response="010011000" foes="110011000" cont="0"/>
        <request index="2" response="001111000" foes="001111000" cont="0"/>
        <request index="3" response="000000000" foes="100000111" cont="0"/>
        <request index="4" response="000000000" foes="110000100" cont="0"/>
        <request index="5" response="001000000" foes="001000100" cont="0"/>
        <request index="6" response="000000000" foes="000100100" cont="0"/>
        <request index="7" response="000010000" foes="000010000" cont="0"/>
        <request index="8" response="000011011" foes="000011011" cont="1"/>
    </junction>
    <junction id="269964106" type="priority" x="806.45" y="952.59" incLanes="-7782975#3_0 -7782975#3_1 25068137_0 25068137_1 7782975#2_0 7782975#2_1 -38167738#0_0 -38167738#0_1 :269964106_w1_0 :269964106_w2_0 :269964106_w3_0 :269964106_w0_0" intLanes=":269964106_0_0 :269964106_1_0 :269964106_2_0 :269964106_3_0 :269964106_16_0 :269964106_5_0 :269964106_17_0 :269964106_18_0 :269964106_8_0 :269964106_9_0 :269964106_10_0 :269964106_11_0 :269964106_19_0 :269964106_13_0 :269964106_20_0 :269964106_21_0 :269964106_c0_0 :269964106_c1_0 :269964106_c2_0 :269964106_c3_0" shape="814.33,946.66 815.27,957.01 814.22,957.33 813.92,957.63 813.75,958.02 813.73,958.52 813.85,959.11 803.90,962.12 802.56,959.47 801.65,958.69 800.58,958.27 799.35,958.22 797.96,958.53 797.26,947.97 798.29,947.69 798.59,947.40 798.73,947.02 798.73,946.54 798.58,945.96 808.39,942.49 809.77,944.98 810.68,945.81 811.75,946.37 812.96,946.65">
        <request index="0"  response="10000000000000100000" foes="10011000010000100000" cont="0"/>
        <request index="1"  response="00000111000001100000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100110001101100000" foes="00110110001111100000" cont="0"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110100001000001000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011000000000000" foes="01100111111000000110" cont="1"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="1"/>
        <request index="8"  response="00100010000000000000" foes="01100010000010000100" cont="0"/>
        <request index="9"  response="00000110000001110000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000110000001100011" foes="11001110000001100011" cont="0"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000100001000010" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000000001110000" foes="10010000011001111110" cont="1"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="1"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="269964108" type="priority" x="851.84" y="1086.85" incLanes="-25068137_0 -25068137_1" intLanes=":269964108_0_0" shape="851.84,1086.85 846.98,1088.69 851.84,1086.85">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="269964113" type="priority" x="643.91" y="481.16" incLanes="33049407#3_0 33049407#3_1 64797654#6_0 64797654#6_1 38167741#5_0 38167741#5_1 -33049407#4_0 -33049407#4_1 :269964113_w2_0" intLanes=":269964113_0_0 :269964113_1_0 :269964113_2_0 :269964113_3_0 :269964113_4_0 :269964113_5_0 :269964113_5_1 :269964113_7_0 :269964113_8_0 :269964113_9_0 :269964113_10_0 :269964113_11_0 :269964113_12_0 :269964113_17_0 :269964113_14_0 :269964113_15_0 :269964113_18_0 :269964113_c0_0" shape="644.87,473.41 651.72,481.23 651.10,482.45 651.08,483.31 651.24,484.34 651.60,485.53 652.15,486.90 642.65,491.12 642.02,490.24 641.64,490.06 641.22,490.04 640.76,490.19 640.25,490.51 633.93,482.25">
        <request index="0"  response="000000000000010000" foes="010000010000010000" cont="0"/>
        <request index="1"  response="001000000001110000" foes="011000010001110000" cont="0"/>
        <request index="2"  response="100110000011110000" foes="100111110011110000" cont="0"/>
        <request index="3"  response="000100001111110000" foes="000100001111110000" cont="0"/>
        <request index="4"  response="000000000000000000" foes="010000010000001111" cont="0"/>
        <request index="5"  response="000000000000000000" foes="011000110000001110" cont="0"/>
        <request index="6"  response="000000000000000000" foes="011000110000001110" cont="0"/>
        <request index="7"  response="000110000000000000" foes="100111110000001100" cont="0"/>
        <request index="8"  response="000100000000000000" foes="000100001000001000" cont="0"/>
        <request index="9"  response="000100000100000000" foes="100100000100001000" cont="0"/>
        <request index="10" response="000100000011110111" foes="110100000011110111" cont="0"/>
        <request index="11" response="001100000011100100" foes="111100000011100100" cont="0"/>
        <request index="12" response="000010000010000100" foes="100010000010000100" cont="0"/>
        <request index="13" response="100000000000000000" foes="100001000010000100" cont="1"/>
        <request index="14" response="000000000000000000" foes="000000111110001100" cont="0"/>
        <request index="15" response="000000000001100000" foes="000000100001100000" cont="0"/>
        <request index="16" response="000000110001110011" foes="000000110001110011" cont="1"/>
        <request index="17" response="000001111010000000" foes="000011111010000100" cont="0"/>
    </junction>
    <junction id="270703391" type="priority" x="1160.90" y="505.94" incLanes="-27059110#0_0 7745716#2_0 7745716#2_1" intLanes=":270703391_0_0 :270703391_1_0 :270703391_2_0 :270703391_3_0" shape="1157.97,502.47 1164.35,502.98 1164.45,503.82 1164.63,504.12 1164.91,504.34 1165.27,504.48 1165.73,504.54 1165.51,509.73 1156.25,509.47 1156.32,504.27 1157.17,504.08 1157.48,503.83 1157.72,503.48 1157.88,503.03">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="270703437" type="priority" x="1147.87" y="505.75" incLanes="27059110#1_0 7745716#1_0 7745716#1_1" intLanes=":270703437_0_0 :270703437_1_0 :270703437_2_0 :270703437_3_0" shape="1145.06,502.01 1151.42,502.71 1151.50,503.54 1151.68,503.83 1151.94,504.04 1152.31,504.17 1152.76,504.22 1152.68,509.42 1143.19,509.22 1143.34,504.02 1144.19,503.82 1144.52,503.54 1144.77,503.15 1144.95,502.64">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="271359580" type="priority" x="1172.74" y="634.48" incLanes="24038534#1_0 30425847#1_0 30425847#1_1 30425847#1_2 :271359580_w1_0" intLanes=":271359580_0_0 :271359580_1_0 :271359580_5_0 :271359580_3_0 :271359580_3_1 :271359580_c0_0" shape="1177.43,631.42 1177.18,639.81 1176.34,639.97 1176.03,640.19 1175.81,640.51 1175.66,640.92 1175.60,641.43 1169.20,641.11 1169.08,640.28 1168.89,639.98 1168.60,639.77 1168.24,639.63 1167.78,639.58 1167.95,631.19">
        <request index="0" response="011000" foes="111000" cont="0"/>
        <request index="1" response="000100" foes="100100" cont="0"/>
        <request index="2" response="100000" foes="100010" cont="1"/>
        <request index="3" response="000000" foes="000001" cont="0"/>
        <request index="4" response="000000" foes="000001" cont="0"/>
        <request index="5" response="000011" foes="000111" cont="0"/>
    </junction>
    <junction id="27557121" type="dead_end" x="19.75" y="812.05" incLanes="64797654#11_0 64797654#11_1" intLanes="" shape="18.59,809.07 20.91,815.03"/>
    <junction id="27557122" type="priority" x="0.00" y="748.25" incLanes="5229164#1_0 5229164#1_1" intLanes=":27557122_0_0" shape="0.00,748.25 -1.83,743.38 0.00,748.25">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="27557127" type="priority" x="811.98" y="345.91" incLanes="64797654#2_0 64797654#2_1 -33049407#0_0 -33049407#0_1" intLanes=":27557127_0_0 :27557127_1_0 :27557127_2_0 :27557127_3_0 :27557127_4_0 :27557127_6_0" shape="813.37,340.99 817.08,346.21 816.65,347.34 816.72,348.32 816.98,349.58 817.44,351.11 818.08,352.92 810.24,355.94 809.67,355.03 809.30,354.83 808.89,354.80 808.43,354.93 807.91,355.24 801.84,346.79 804.15,345.32 805.99,344.45 807.60,343.88 809.21,343.32 811.05,342.46">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="000000" foes="100000" cont="0"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000000" cont="0"/>
        <request index="4" response="000000" foes="000000" cont="0"/>
        <request index="5" response="000011" foes="000011" cont="1"/>
    </junction>
    <junction id="276419026" type="right_before_left" x="1047.94" y="519.02" incLanes="25363135#0_0 25363135#0_1 -25363135#1_0 -25363135#1_1 7745711#2_0 7745711#2_1 :276419026_w1_0 :276419026_w2_0 :276419026_w0_0" intLanes=":276419026_0_0 :276419026_1_0 :276419026_2_0 :276419026_3_0 :276419026_4_0 :276419026_5_0 :276419026_c0_0 :276419026_c1_0 :276419026_c2_0" shape="1042.96,515.53 1053.34,516.22 1052.94,525.09 1042.54,524.73 1042.36,523.63 1042.09,523.24 1041.71,522.97 1041.22,522.82 1040.61,522.77 1040.50,517.58 1041.81,517.33 1042.28,517.04 1042.63,516.65 1042.86,516.14">
        <request index="0" response="000110000" foes="011111000" cont="0"/>
        <request index="1" response="000100100" foes="001100100" cont="0"/>
        <request index="2" response="000000000" foes="011100010" cont="0"/>
        <request index="3" response="000010001" foes="010010001" cont="0"/>
        <request index="4" response="010000000" foes="110001001" cont="0"/>
        <request index="5" response="001000100" foes="101000111" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001101" foes="000011101" cont="0"/>
        <request index="8" response="000110000" foes="000110000" cont="0"/>
    </junction>
    <junction id="277310879" type="dead_end" x="960.87" y="386.06" incLanes="-24038475#2_0 -25446022_0 24038475#1_0" intLanes="" shape="965.37,389.75 959.26,391.65 958.85,390.91 958.57,390.71 958.24,390.61 957.85,390.62 957.40,390.74 955.20,384.72 956.10,384.22 956.37,383.90 956.52,383.53 956.55,383.12 956.46,382.67 962.58,380.77"/>
    <junction id="277310886" type="dead_end" x="892.25" y="411.16" incLanes="25446022_0" intLanes="" shape="892.25,411.16 891.15,408.15 892.25,411.16"/>
    <junction id="277697623" type="right_before_left" x="1241.53" y="452.22" incLanes="-25485133#0_0 25485133#2_0 -50005239#0_0" intLanes=":277697623_0_0 :277697623_1_0 :277697623_2_0 :277697623_3_0 :277697623_4_0 :277697623_5_0 :277697623_6_0 :277697623_7_0 :277697623_8_0" shape="1243.49,447.93 1245.96,453.84 1243.58,455.08 1242.67,455.78 1241.94,456.53 1241.39,457.33 1241.03,458.17 1235.91,453.61 1236.34,452.89 1236.38,452.54 1236.30,452.20 1236.10,451.86 1235.78,451.54 1239.92,446.66 1241.29,447.62 1241.90,447.90 1242.48,448.05 1243.01,448.06">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="277697625" type="priority" x="1254.78" y="452.73" incLanes="-49042724_0 -25485133#1_0 25485133#0_0" intLanes=":277697625_0_0 :277697625_4_0 :277697625_2_0 :277697625_5_0" shape="1256.82,447.39 1260.50,452.63 1259.91,453.24 1259.80,453.58 1259.80,453.93 1259.92,454.31 1260.15,454.70 1254.88,458.48 1254.22,456.97 1253.57,456.23 1252.70,455.51 1251.61,454.79 1250.31,454.08 1253.16,448.35 1254.16,448.54 1254.74,448.44 1255.38,448.22 1256.08,447.87">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="277697630" type="priority" x="1238.13" y="465.81" incLanes="25485133#1_0 49047248_0 -25485133#2_0" intLanes=":277697630_0_0 :277697630_1_0 :277697630_2_0 :277697630_3_0" shape="1244.12,467.33 1239.01,471.80 1238.36,471.28 1238.03,471.22 1237.70,471.27 1237.37,471.45 1237.03,471.76 1232.30,467.45 1233.59,465.84 1234.01,465.13 1234.28,464.48 1234.41,463.90 1234.39,463.38 1240.66,462.13 1241.42,464.59 1241.95,465.55 1242.57,466.32 1243.30,466.92">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="277697633" type="priority" x="1229.47" y="401.02" incLanes="-5088373#2_0 -5088373#2_1 50005239#2_0 5088373#1_0 5088373#1_1 :277697633_w1_0 :277697633_w2_0 :277697633_w0_0" intLanes=":277697633_0_0 :277697633_7_0 :277697633_2_0 :277697633_3_0 :277697633_4_0 :277697633_8_0 :277697633_6_0 :277697633_c0_0 :277697633_c1_0 :277697633_c2_0" shape="1234.71,396.23 1233.87,406.59 1233.03,406.70 1232.73,406.90 1232.50,407.20 1232.36,407.58 1232.29,407.97 1225.90,407.62 1225.79,406.60 1225.61,406.20 1225.34,405.89 1224.97,405.68 1224.52,405.56 1226.00,395.27">
        <request index="0" response="0000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101100000" foes="0111111000" cont="1"/>
        <request index="2" response="0011000000" foes="0111000000" cont="0"/>
        <request index="3" response="1001000011" foes="1101000011" cont="0"/>
        <request index="4" response="0000100010" foes="0100100010" cont="0"/>
        <request index="5" response="0100000000" foes="1100010010" cont="1"/>
        <request index="6" response="0000000000" foes="1010001110" cont="0"/>
        <request index="7" response="0001000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000011100" foes="0000111110" cont="0"/>
        <request index="9" response="0001100001" foes="0001101001" cont="0"/>
    </junction>
    <junction id="278878848" type="priority" x="972.62" y="423.87" incLanes="5724308#0_0 5724308#0_1 -5724308#1_0 -5724308#1_1 24038475#2_0 :278878848_w1_0" intLanes=":278878848_0_0 :278878848_1_0 :278878848_c0_0" shape="975.53,417.40 978.85,427.26 969.97,430.26 966.62,420.41 967.36,419.97 967.57,419.66 967.67,419.28 967.66,418.84 967.55,418.35 973.66,416.45 974.07,417.19 974.35,417.40 974.69,417.51 975.08,417.51">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="28142772" type="priority" x="880.74" y="535.45" incLanes="-5237595_0 -5237595_1 33049438#1_0 33049438#1_1 33049438#1_2 :28142772_w1_0" intLanes=":28142772_0_0 :28142772_1_0 :28142772_5_0 :28142772_3_0 :28142772_3_1 :28142772_c0_0" shape="886.05,541.44 878.05,544.03 877.50,543.05 877.12,542.77 876.67,542.63 876.14,542.64 875.55,542.79 872.10,532.98 873.18,532.36 873.49,531.96 873.66,531.49 873.67,530.95 873.53,530.35 881.49,527.67">
        <request index="0" response="011000" foes="111000" cont="0"/>
        <request index="1" response="000100" foes="100100" cont="0"/>
        <request index="2" response="100000" foes="100010" cont="1"/>
        <request index="3" response="000000" foes="000001" cont="0"/>
        <request index="4" response="000000" foes="000001" cont="0"/>
        <request index="5" response="000011" foes="000111" cont="0"/>
    </junction>
    <junction id="28201776" type="dead_end" x="932.52" y="258.89" incLanes="" intLanes="" shape="934.39,261.48 930.65,256.30"/>
    <junction id="289047459" type="priority" x="1310.73" y="629.49" incLanes="23209601#1_0 23209601#1_1 23209601#1_2 -26384237#0_0 :289047459_w0_0" intLanes=":289047459_5_0 :289047459_1_0 :289047459_1_1 :289047459_3_0 :289047459_4_0 :289047459_c0_0" shape="1315.34,624.20 1315.51,632.59 1305.77,632.59 1305.94,624.19 1306.77,624.04 1307.06,623.84 1307.26,623.55 1307.38,623.18 1307.41,622.72 1313.81,622.61 1314.00,623.51 1314.21,623.81 1314.50,624.03 1314.88,624.16">
        <request index="0" response="100000" foes="110000" cont="1"/>
        <request index="1" response="000000" foes="001000" cont="0"/>
        <request index="2" response="000000" foes="001000" cont="0"/>
        <request index="3" response="000110" foes="100110" cont="0"/>
        <request index="4" response="000001" foes="100001" cont="0"/>
        <request index="5" response="011000" foes="011001" cont="0"/>
    </junction>
    <junction id="289047549" type="right_before_left" x="1310.16" y="596.00" incLanes="-26384237#1_0 26384237#0_0 26384237#2_0" intLanes=":289047549_0_0 :289047549_1_0 :289047549_2_0 :289047549_3_0 :289047549_4_0 :289047549_5_0 :289047549_6_0 :289047549_7_0 :289047549_8_0" shape="1307.06,591.26 1313.46,591.41 1313.44,600.55 1307.04,600.66 1306.85,599.83 1306.63,599.53 1306.32,599.32 1305.93,599.19 1305.46,599.14 1305.53,592.75 1306.37,592.59 1306.66,592.38 1306.88,592.09 1307.01,591.72">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="289047648" type="priority" x="1234.04" y="508.29" incLanes="-26384275#0_0 7745716#5_0 7745716#5_1 :289047648_w1_0" intLanes=":289047648_0_0 :289047648_1_0 :289047648_2_0 :289047648_3_0 :289047648_c0_0" shape="1237.93,506.83 1237.74,512.02 1235.24,515.19 1229.13,513.28 1228.07,511.84 1228.12,506.64">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="0"/>
        <request index="2" response="10000" foes="10010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00011" foes="00111" cont="0"/>
    </junction>
    <junction id="289047670" type="priority" x="1228.56" y="564.88" incLanes="26384275#2_0" intLanes=":289047670_0_0" shape="1228.56,564.88 1225.36,564.79 1228.56,564.88">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="291185143" type="priority" x="754.83" y="797.91" incLanes="26562389#5_0 38167738#4_0 38167738#4_1 -38167738#5_0 -38167738#5_1 :291185143_w0_0 :291185143_w1_0 :291185143_w2_0" intLanes=":291185143_0_0 :291185143_1_0 :291185143_2_0 :291185143_7_0 :291185143_4_0 :291185143_5_0 :291185143_8_0 :291185143_c0_0 :291185143_c1_0 :291185143_c2_0" shape="760.15,792.67 762.26,798.71 761.46,799.17 761.22,799.47 761.10,799.82 761.08,800.22 761.18,800.67 751.28,803.85 748.39,795.00 758.27,791.74 758.68,792.47 758.97,792.68 759.31,792.78 759.71,792.78">
        <request index="0" response="1000010000" foes="1010010000" cont="0"/>
        <request index="1" response="0101110000" foes="0111110000" cont="0"/>
        <request index="2" response="0001001000" foes="0011001000" cont="0"/>
        <request index="3" response="0010000000" foes="0111000100" cont="1"/>
        <request index="4" response="0000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010011000" foes="1010011110" cont="1"/>
        <request index="7" response="0000000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000111000" foes="0000111010" cont="0"/>
        <request index="9" response="0001110000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="291185148" type="priority" x="839.37" y="826.34" incLanes="26562391#1_0" intLanes=":291185148_0_0" shape="839.37,826.34 841.88,824.36 839.37,826.34">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="291185192" type="right_before_left" x="878.58" y="840.44" incLanes="26562389#3_0 -26562396_0 -26562389#4_0" intLanes=":291185192_0_0 :291185192_1_0 :291185192_2_0 :291185192_3_0 :291185192_4_0 :291185192_5_0 :291185192_6_0 :291185192_7_0 :291185192_8_0" shape="883.13,843.81 877.08,845.90 876.65,845.16 876.36,844.96 876.01,844.85 875.62,844.85 875.17,844.96 873.14,838.89 873.97,838.44 874.22,838.13 874.37,837.78 874.40,837.37 874.33,836.91 880.51,835.26">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="291185194" type="right_before_left" x="856.90" y="848.59" incLanes="26562396_0 26562391#0_0 -26562391#1_0" intLanes=":291185194_0_0 :291185194_1_0 :291185194_2_0 :291185194_3_0 :291185194_4_0 :291185194_5_0 :291185194_6_0 :291185194_7_0 :291185194_8_0" shape="860.00,843.90 862.38,849.84 861.66,850.31 861.46,850.61 861.37,850.96 861.39,851.36 861.51,851.81 855.51,854.03 854.53,851.44 854.12,850.56 853.62,849.72 852.94,848.76 851.98,847.51 857.00,843.55 857.75,844.11 858.22,844.23 858.75,844.23 859.34,844.12">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="291185195" type="right_before_left" x="874.88" y="902.47" incLanes="-26562389#3_0 26562389#2_0 -26562391#0_0" intLanes=":291185195_0_0 :291185195_1_0 :291185195_2_0 :291185195_3_0 :291185195_4_0 :291185195_5_0 :291185195_6_0 :291185195_7_0 :291185195_8_0" shape="876.32,892.76 882.00,895.71 876.26,906.55 870.68,903.41 870.83,901.84 870.65,900.54 870.29,898.89 869.77,896.90 869.07,894.55 875.18,892.65 875.51,893.30 875.69,893.40 875.89,893.34 876.10,893.12">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="291185409" type="right_before_left" x="814.02" y="777.29" incLanes="26562389#4_0 -26562389#5_0 -26562404#0_0" intLanes=":291185409_0_0 :291185409_1_0 :291185409_2_0 :291185409_3_0 :291185409_4_0 :291185409_5_0 :291185409_6_0 :291185409_7_0 :291185409_8_0" shape="817.45,772.68 819.59,778.71 810.69,781.84 808.58,775.80 809.31,775.35 809.52,775.04 809.62,774.67 809.61,774.24 809.49,773.75 815.57,771.76 815.99,772.49 816.28,772.70 816.62,772.80 817.01,772.79">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="291185412" type="priority" x="743.98" y="764.58" incLanes="26562404#2_0 38167738#7_0 38167738#7_1 -38167738#8_0 -38167738#8_1 :291185412_w0_0 :291185412_w1_0 :291185412_w2_0" intLanes=":291185412_0_0 :291185412_1_0 :291185412_2_0 :291185412_7_0 :291185412_4_0 :291185412_5_0 :291185412_8_0 :291185412_c0_0 :291185412_c1_0 :291185412_c2_0" shape="749.22,759.30 751.38,765.32 750.59,765.78 750.36,766.09 750.24,766.44 750.22,766.84 750.32,767.30 740.43,770.49 737.50,761.85 747.31,758.39 747.74,759.12 748.04,759.32 748.38,759.42 748.78,759.41">
        <request index="0" response="1000010000" foes="1010010000" cont="0"/>
        <request index="1" response="0101110000" foes="0111110000" cont="0"/>
        <request index="2" response="0001001000" foes="0011001000" cont="0"/>
        <request index="3" response="0010000000" foes="0111000100" cont="1"/>
        <request index="4" response="0000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010011000" foes="1010011110" cont="1"/>
        <request index="7" response="0000000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000111000" foes="0000111010" cont="0"/>
        <request index="9" response="0001110000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="293620408" type="dead_end" x="508.26" y="688.07" incLanes="26773163_0" intLanes="" shape="507.65,686.59 508.87,689.55"/>
    <junction id="293667015" type="priority" x="646.47" y="741.58" incLanes="23207363#1_0 23207363#1_1 23207363#1_2 :293667015_w0_0" intLanes=":293667015_3_0 :293667015_1_0 :293667015_1_1 :293667015_c0_0" shape="647.56,735.38 651.03,743.03 645.12,745.61 641.88,737.87 642.58,737.36 642.77,737.02 642.85,736.62 642.82,736.16 642.68,735.64 645.70,734.58 646.13,735.30 646.42,735.49 646.75,735.56 647.13,735.53">
        <request index="0" response="1000" foes="1000" cont="1"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="293695864" type="priority" x="751.67" y="788.35" incLanes="38167738#5_0 38167738#5_1 -26775981#0_0 -38167738#6_0 -38167738#6_1 :293695864_w1_0 :293695864_w2_0 :293695864_w0_0" intLanes=":293695864_0_0 :293695864_7_0 :293695864_2_0 :293695864_3_0 :293695864_4_0 :293695864_8_0 :293695864_6_0 :293695864_c0_0 :293695864_c1_0 :293695864_c2_0" shape="758.13,791.33 748.26,794.59 747.84,793.86 747.55,793.65 747.21,793.55 746.82,793.56 746.38,793.68 744.19,787.66 745.03,787.18 745.28,786.87 745.41,786.51 745.43,786.11 745.33,785.66 755.22,782.45">
        <request index="0" response="0000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101100000" foes="0111111000" cont="1"/>
        <request index="2" response="0011000000" foes="0111000000" cont="0"/>
        <request index="3" response="1001000011" foes="1101000011" cont="0"/>
        <request index="4" response="0000100010" foes="0100100010" cont="0"/>
        <request index="5" response="0100000000" foes="1100010010" cont="1"/>
        <request index="6" response="0000000000" foes="1010001110" cont="0"/>
        <request index="7" response="0001000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000011100" foes="0000111110" cont="0"/>
        <request index="9" response="0001100001" foes="0001101001" cont="0"/>
    </junction>
    <junction id="293695883" type="priority" x="587.54" y="846.84" incLanes="26775981#3_0 31281702#0_0 -31281702#1_0" intLanes=":293695883_0_0" shape="589.22,842.90 591.26,848.97 590.24,849.70 589.68,850.38 589.08,851.27 588.45,852.37 587.79,853.67 582.03,850.88 582.22,850.12 582.14,849.83 581.94,849.61 581.63,849.46 581.19,849.37 581.87,843.01 584.63,843.42 585.61,843.54 586.58,843.54 587.72,843.34">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="293696006" type="right_before_left" x="727.13" y="797.27" incLanes="26775981#0_0 -26775984_0 -26775981#1_0" intLanes=":293696006_0_0 :293696006_1_0 :293696006_2_0 :293696006_3_0 :293696006_4_0 :293696006_5_0 :293696006_6_0 :293696006_7_0 :293696006_8_0" shape="730.34,792.70 732.52,798.71 731.80,799.19 731.60,799.52 731.51,799.92 731.53,800.39 731.66,800.92 725.56,802.87 725.15,802.14 724.87,801.93 724.53,801.83 724.14,801.85 723.70,801.97 721.46,795.97">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="293696007" type="priority" x="740.26" y="838.33" incLanes="-49844607_0 26775984_0" intLanes=":293696007_0_0" shape="743.34,837.44 737.27,839.49 737.17,839.17 743.26,837.22">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="293696234" type="right_before_left" x="635.74" y="830.64" incLanes="26775981#2_0 -26776014#0_0 -26775981#3_0" intLanes=":293696234_0_0 :293696234_1_0 :293696234_2_0 :293696234_3_0 :293696234_4_0 :293696234_5_0 :293696234_6_0 :293696234_7_0 :293696234_8_0" shape="639.16,826.12 641.19,832.19 640.45,832.62 640.24,832.92 640.14,833.27 640.14,833.68 640.25,834.15 634.16,836.13 633.75,835.39 633.46,835.18 633.12,835.07 632.72,835.07 632.28,835.18 630.24,829.11">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="293696352" type="right_before_left" x="659.74" y="904.38" incLanes="-36943296#0_0 -26776014#1_0 26776014#0_0" intLanes=":293696352_0_0 :293696352_1_0 :293696352_2_0 :293696352_3_0 :293696352_4_0 :293696352_5_0 :293696352_6_0 :293696352_7_0 :293696352_8_0" shape="664.20,908.24 658.05,910.03 657.66,909.29 657.39,909.08 657.06,908.99 656.67,909.00 656.23,909.12 653.97,903.13 654.91,902.60 655.19,902.27 655.35,901.90 655.38,901.49 655.29,901.04 661.37,899.06">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="293696354" type="right_before_left" x="626.77" y="916.80" incLanes="26776014#1_0 -26776014#2_0 31288488_0" intLanes=":293696354_0_0 :293696354_1_0 :293696354_2_0 :293696354_3_0 :293696354_4_0 :293696354_5_0 :293696354_6_0 :293696354_7_0 :293696354_8_0" shape="630.11,912.12 632.36,918.11 631.62,918.57 631.42,918.87 631.32,919.22 631.33,919.61 631.46,920.06 625.49,922.36 622.17,913.36 628.21,911.24 628.64,911.96 628.93,912.17 629.27,912.26 629.67,912.25">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="293696356" type="right_before_left" x="651.13" y="938.60" incLanes="-52572950#0_0 -26776014#3_0 26776014#2_0" intLanes=":293696356_0_0 :293696356_1_0 :293696356_2_0 :293696356_3_0" shape="651.20,934.04 655.94,938.64 655.34,939.40 655.21,939.96 655.21,940.64 655.32,941.45 655.54,942.39 649.39,944.15 649.00,943.40 648.73,943.19 648.39,943.08 648.00,943.08 647.56,943.19 645.50,937.13 647.73,936.24 648.47,935.83 649.18,935.36 650.03,934.78">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="293696357" type="priority" x="669.80" y="996.09" incLanes="-7782975#1_0 -7782975#1_1 7782975#0_0 7782975#0_1 26776014#4_0 :293696357_w1_0 :293696357_w2_0 :293696357_w0_0" intLanes=":293696357_7_0 :293696357_1_0 :293696357_2_0 :293696357_8_0 :293696357_4_0 :293696357_5_0 :293696357_6_0 :293696357_c0_0 :293696357_c1_0 :293696357_c2_0" shape="672.46,989.57 676.05,999.33 667.73,1002.60 663.70,993.01 664.41,992.51 664.60,992.18 664.68,991.79 664.65,991.34 664.52,990.84 670.54,988.68 670.98,989.41 671.27,989.61 671.62,989.70 672.01,989.69">
        <request index="0" response="1000000000" foes="1011001000" cont="1"/>
        <request index="1" response="0000000000" foes="0110111000" cont="0"/>
        <request index="2" response="0000000000" foes="0110100000" cont="0"/>
        <request index="3" response="1000000011" foes="1101100011" cont="1"/>
        <request index="4" response="0100000010" foes="1100000010" cont="0"/>
        <request index="5" response="0010001110" foes="1010001110" cont="0"/>
        <request index="6" response="0000001001" foes="1000001001" cont="0"/>
        <request index="7" response="0000000111" foes="0000100111" cont="0"/>
        <request index="8" response="0000001110" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="293696530" type="priority" x="783.27" y="883.87" incLanes="38167738#2_0 38167738#2_1 -26776026#0_0 -38167738#3_0 -38167738#3_1 :293696530_w1_0 :293696530_w2_0 :293696530_w0_0" intLanes=":293696530_0_0 :293696530_7_0 :293696530_2_0 :293696530_3_0 :293696530_4_0 :293696530_8_0 :293696530_6_0 :293696530_c0_0 :293696530_c1_0 :293696530_c2_0" shape="789.67,886.65 779.79,889.92 779.36,889.18 779.06,888.97 778.70,888.87 778.28,888.87 777.80,888.98 775.85,882.88 776.59,882.47 776.80,882.18 776.91,881.84 776.90,881.45 776.80,881.00 786.64,877.64">
        <request index="0" response="0000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101100000" foes="0111111000" cont="1"/>
        <request index="2" response="0011000000" foes="0111000000" cont="0"/>
        <request index="3" response="1001000011" foes="1101000011" cont="0"/>
        <request index="4" response="0000100010" foes="0100100010" cont="0"/>
        <request index="5" response="0100000000" foes="1100010010" cont="1"/>
        <request index="6" response="0000000000" foes="1010001110" cont="0"/>
        <request index="7" response="0001000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000011100" foes="0000111110" cont="0"/>
        <request index="9" response="0001100001" foes="0001101001" cont="0"/>
    </junction>
    <junction id="293696556" type="priority" x="740.35" y="897.93" incLanes="26776026#1_0 36943289#3_0" intLanes=":293696556_0_0" shape="739.32,894.90 741.34,900.97 739.32,894.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="293696558" type="right_before_left" x="766.90" y="889.10" incLanes="26776026#0_0 -26776026#1_0 -26776032_0" intLanes=":293696558_0_0 :293696558_1_0 :293696558_2_0 :293696558_3_0 :293696558_4_0 :293696558_5_0 :293696558_6_0 :293696558_7_0 :293696558_8_0" shape="770.37,884.63 772.32,890.73 763.45,893.62 761.43,887.55 762.17,887.13 762.38,886.84 762.49,886.49 762.49,886.10 762.38,885.65 768.46,883.63 768.88,884.39 769.18,884.61 769.52,884.72 769.92,884.73">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="293696602" type="priority" x="735.35" y="883.43" incLanes="26776032_0" intLanes=":293696602_0_0" shape="735.35,883.43 734.36,880.39 735.35,883.43">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="296893556" type="priority" x="1217.23" y="508.14" incLanes="27059094_0 7745716#4_0 7745716#4_1 :296893556_w1_0" intLanes=":296893556_0_0 :296893556_1_0 :296893556_4_0 :296893556_3_0 :296893556_c0_0" shape="1221.09,506.57 1221.04,511.77 1220.12,512.11 1219.71,512.53 1219.33,513.12 1219.00,513.88 1218.69,514.82 1212.53,513.10 1211.43,511.63 1211.53,506.43">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="0"/>
        <request index="2" response="10000" foes="10010" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00011" foes="00111" cont="0"/>
    </junction>
    <junction id="296924344" type="priority" x="969.22" y="763.06" incLanes="25952467_0 4314834#1_0 4314834#1_1 4314834#1_2" intLanes=":296924344_0_0 :296924344_0_1" shape="982.56,772.22 977.97,776.67 977.21,777.07 968.96,778.65 966.09,763.74 974.30,761.96 975.08,764.63 976.04,766.43 977.23,767.73 978.69,768.89 980.45,770.26">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="307961022" type="dead_end" x="745.23" y="916.66" incLanes="-37415994_0" intLanes="" shape="745.23,916.66 742.11,917.37 745.23,916.66"/>
    <junction id="307961027" type="dead_end" x="776.82" y="728.68" incLanes="37593791#1_0" intLanes="" shape="776.82,728.68 778.02,731.64 776.82,728.68"/>
    <junction id="339975562" type="priority" x="630.67" y="566.48" incLanes="-30738461_0" intLanes=":339975562_0_0" shape="630.67,566.48 628.86,563.84 630.67,566.48">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="34673586" type="priority" x="1407.28" y="623.41" incLanes="23209601#0_0 23209601#0_1 23209601#0_2" intLanes=":34673586_0_0 :34673586_0_1" shape="1407.00,618.22 1407.68,626.59 1407.42,626.61 1406.67,618.24">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="34677652" type="right_before_left" x="1008.35" y="860.15" incLanes="-8034799#0_0 -8034799#0_1 -206498911#0_0 -206498911#0_1 4304448#1_0 4304448#1_1 :34677652_w1_0 :34677652_w2_0 :34677652_w0_0" intLanes=":34677652_0_0 :34677652_1_0 :34677652_2_0 :34677652_3_0 :34677652_4_0 :34677652_5_0 :34677652_6_0 :34677652_7_0 :34677652_8_0 :34677652_c0_0 :34677652_c1_0 :34677652_c2_0" shape="1007.02,848.54 1016.80,852.09 1016.64,853.10 1016.79,853.44 1017.08,853.65 1017.52,853.75 1018.11,853.73 1019.36,864.05 1003.79,865.93 1002.57,855.60 1003.94,854.71 1004.67,853.72 1005.43,852.36 1006.21,850.63">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="000000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="000000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000000111" foes="000010001111" cont="0"/>
        <request index="10" response="000001111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111010000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="34677659" type="priority" x="1039.44" y="769.69" incLanes="-8034799#4_0 -8034799#4_1 -24038534#0_0 8034799#3_0 8034799#3_1 :34677659_w1_0 :34677659_w2_0 :34677659_w0_0" intLanes=":34677659_0_0 :34677659_7_0 :34677659_2_0 :34677659_3_0 :34677659_4_0 :34677659_8_0 :34677659_6_0 :34677659_c0_0 :34677659_c1_0 :34677659_c2_0" shape="1034.36,766.50 1044.75,766.91 1044.99,767.85 1045.32,768.29 1045.78,768.69 1046.39,769.07 1047.13,769.42 1044.67,775.33 1043.85,775.17 1043.52,775.26 1043.24,775.45 1043.01,775.76 1042.84,776.18 1032.92,773.04 1033.72,770.67 1033.97,769.83 1034.15,768.97 1034.28,767.92">
        <request index="0" response="0000000000" foes="1010001000" cont="0"/>
        <request index="1" response="0101100000" foes="0111111000" cont="1"/>
        <request index="2" response="0011000000" foes="0111000000" cont="0"/>
        <request index="3" response="1001000011" foes="1101000011" cont="0"/>
        <request index="4" response="0000100010" foes="0100100010" cont="0"/>
        <request index="5" response="0100000000" foes="1100010010" cont="1"/>
        <request index="6" response="0000000000" foes="1010001110" cont="0"/>
        <request index="7" response="0001000011" foes="0001000111" cont="0"/>
        <request index="8" response="0000011100" foes="0000111110" cont="0"/>
        <request index="9" response="0001100001" foes="0001101001" cont="0"/>
    </junction>
    <junction id="34677711" type="priority" x="1061.26" y="343.17" incLanes="33070760#0_0 33070760#0_1 -5088373#0_0 -5088373#0_1 -33070760#1_0 -33070760#1_1 -24038475#0_0 :34677711_w1_0 :34677711_w2_0 :34677711_w0_0" intLanes=":34677711_0_0 :34677711_9_0 :34677711_10_0 :34677711_3_0 :34677711_4_0 :34677711_5_0 :34677711_11_0 :34677711_7_0 :34677711_12_0 :34677711_c0_0 :34677711_c1_0 :34677711_c2_0" shape="1056.34,337.12 1066.73,337.61 1067.19,338.91 1067.82,339.54 1068.70,340.15 1069.86,340.74 1071.27,341.32 1067.67,351.08 1066.61,350.91 1066.22,351.06 1065.92,351.35 1065.72,351.79 1065.61,352.38 1055.25,351.39 1055.23,350.13 1055.08,349.75 1054.84,349.53 1054.51,349.47 1054.09,349.58 1051.66,343.66 1054.16,342.12 1055.06,341.11 1055.72,339.94 1056.15,338.61">
        <request index="0"  response="000000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="1"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="001010000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100010000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="1"/>
        <request index="7"  response="000000000000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="1"/>
        <request index="9"  response="000010000111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111000001" foes="000111010001" cont="0"/>
    </junction>
    <junction id="34677731" type="priority" x="1210.93" y="398.35" incLanes="-5088373#1_0 -5088373#1_1 -5563258#0_0 5088373#0_0 5088373#0_1 -8013387_0 -8013387_1 :34677731_w1_0 :34677731_w2_0 :34677731_w0_0" intLanes=":34677731_9_0 :34677731_1_0 :34677731_10_0 :34677731_3_0 :34677731_11_0 :34677731_12_0 :34677731_6_0 :34677731_7_0 :34677731_8_0 :34677731_c0_0 :34677731_c1_0 :34677731_c2_0" shape="1217.39,394.03 1215.91,404.32 1214.23,404.25 1213.60,404.37 1213.13,404.59 1212.80,404.92 1212.62,405.36 1206.38,403.93 1205.69,402.73 1204.66,402.01 1203.17,401.22 1201.21,400.36 1198.79,399.42 1202.39,389.66 1203.40,389.83 1203.71,389.69 1203.91,389.40 1203.98,388.96 1203.93,388.38 1214.18,386.61 1214.61,388.80 1215.08,390.60 1215.60,392.03 1216.15,393.08 1216.75,393.74">
        <request index="0"  response="100000000000" foes="101100010000" cont="1"/>
        <request index="1"  response="000000000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="1"/>
        <request index="3"  response="000000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="1"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="1"/>
        <request index="6"  response="010000000010" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011010" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000001111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111010" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="34677738" type="priority" x="1199.13" y="330.17" incLanes="8013387_0 8013387_1" intLanes=":34677738_0_0" shape="1199.13,330.17 1204.25,329.28 1199.13,330.17">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="348042902" type="priority" x="601.48" y="900.74" incLanes="-31288488_0 -31281702#0_0" intLanes=":348042902_0_0" shape="603.40,896.84 605.21,902.98 601.83,903.29 600.44,902.85 599.24,902.02 598.24,900.78 597.43,899.15">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="34814866" type="right_before_left" x="614.05" y="400.06" incLanes="5229164#0_0 5229164#0_1 165574143_0 165574143_1 -5229164#1_0 -5229164#1_1 -159243113_0 -159243113_1 :34814866_w1_0 :34814866_w2_0 :34814866_w3_0 :34814866_w0_0" intLanes=":34814866_0_0 :34814866_1_0 :34814866_2_0 :34814866_3_0 :34814866_4_0 :34814866_5_0 :34814866_6_0 :34814866_7_0 :34814866_8_0 :34814866_9_0 :34814866_10_0 :34814866_11_0 :34814866_12_0 :34814866_13_0 :34814866_14_0 :34814866_15_0 :34814866_c0_0 :34814866_c1_0 :34814866_c2_0 :34814866_c3_0" shape="618.63,391.10 624.11,399.93 622.42,401.38 621.96,402.15 621.76,402.96 621.81,403.81 622.13,404.69 612.80,409.29 612.12,408.41 611.71,408.20 611.26,408.16 610.76,408.27 610.21,408.54 604.75,399.70 606.31,398.16 606.71,397.19 606.87,396.09 606.77,394.86 606.43,393.49 616.31,390.25 616.84,391.19 617.20,391.41 617.62,391.47 618.09,391.37">
        <request index="0"  response="10000000000000000000" foes="10011000010000100000" cont="0"/>
        <request index="1"  response="00000111000000000000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100110001100000000" foes="00110110011111100000" cont="0"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110100001000001000" cont="0"/>
        <request index="5"  response="00000000000000000111" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011000000000110" foes="01100011111000000110" cont="0"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100010000010000100" cont="0"/>
        <request index="9"  response="00000000000001110000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000000000001100111" foes="11001110000001100111" cont="0"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000100001000010" cont="0"/>
        <request index="13" response="00000000011100000000" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000011000110000" foes="10010000011000111110" cont="0"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="0"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="34814874" type="priority" x="790.62" y="290.88" incLanes="-5229164#0_0 -5229164#0_1" intLanes=":34814874_0_0" shape="790.62,290.88 793.33,295.32 790.62,290.88">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="35510535" type="priority" x="1286.32" y="405.63" incLanes="5088373#4_0 5088373#4_1" intLanes=":35510535_0_0" shape="1286.32,405.63 1285.90,410.81 1286.32,405.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="35651461" type="right_before_left" x="1048.99" y="503.28" incLanes="33070760#3_0 33070760#3_1 -25363135#0_0 -25363135#0_1 :35651461_w1_0 :35651461_w2_0 :35651461_w0_0" intLanes=":35651461_0_0 :35651461_1_0 :35651461_2_0 :35651461_3_0 :35651461_4_0 :35651461_5_0 :35651461_c0_0 :35651461_c1_0 :35651461_c2_0" shape="1044.05,499.26 1054.43,499.96 1054.56,500.96 1054.79,501.32 1055.12,501.57 1055.56,501.73 1056.10,501.79 1056.03,506.99 1054.86,507.17 1054.44,507.41 1054.13,507.76 1053.93,508.20 1053.84,508.75 1043.46,508.06">
        <request index="0" response="000000000" foes="101100000" cont="0"/>
        <request index="1" response="010011000" foes="011011000" cont="0"/>
        <request index="2" response="000010000" foes="001010000" cont="0"/>
        <request index="3" response="010000000" foes="110000010" cont="0"/>
        <request index="4" response="000000000" foes="101000110" cont="0"/>
        <request index="5" response="000000001" foes="100000001" cont="0"/>
        <request index="6" response="000010111" foes="000010111" cont="0"/>
        <request index="7" response="000000000" foes="000001010" cont="0"/>
        <request index="8" response="000111001" foes="000111001" cont="0"/>
    </junction>
    <junction id="363611097" type="dead_end" x="1277.65" y="515.82" incLanes="-179093197_0" intLanes="" shape="1277.65,515.82 1275.84,518.46 1277.65,515.82"/>
    <junction id="36745051" type="priority" x="454.48" y="611.58" incLanes="33049407#7_0 33049407#7_1 64797654#10_0 64797654#10_1" intLanes=":36745051_0_0 :36745051_1_0 :36745051_2_0 :36745051_2_1 :36745051_4_0" shape="452.90,606.41 458.56,615.13 455.03,615.07 451.45,609.76">
        <request index="0" response="01100" foes="01100" cont="0"/>
        <request index="1" response="11100" foes="11100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="36854115" type="priority" x="714.39" y="677.58" incLanes="-5237597_0 38167741#1_0 38167741#1_1 -38167741#2_0 -38167741#2_1 :36854115_w0_0 :36854115_w1_0 :36854115_w2_0" intLanes=":36854115_0_0 :36854115_1_0 :36854115_2_0 :36854115_7_0 :36854115_4_0 :36854115_5_0 :36854115_8_0 :36854115_c0_0 :36854115_c1_0 :36854115_c2_0" shape="720.01,672.58 721.83,678.72 721.08,679.12 720.87,679.40 720.76,679.73 720.76,680.12 720.86,680.57 710.99,683.84 708.02,675.02 717.86,671.66 718.32,672.39 718.64,672.60 719.03,672.70 719.49,672.69">
        <request index="0" response="1000010000" foes="1010010000" cont="0"/>
        <request index="1" response="0101110000" foes="0111110000" cont="0"/>
        <request index="2" response="0001001000" foes="0011001000" cont="0"/>
        <request index="3" response="0010000000" foes="0111000100" cont="1"/>
        <request index="4" response="0000000000" foes="1101000011" cont="0"/>
        <request index="5" response="0000000000" foes="1100000010" cont="0"/>
        <request index="6" response="0010011000" foes="1010011110" cont="1"/>
        <request index="7" response="0000000111" foes="0001001111" cont="0"/>
        <request index="8" response="0000111000" foes="0000111010" cont="0"/>
        <request index="9" response="0001110000" foes="0001110001" cont="0"/>
    </junction>
    <junction id="36854116" type="right_before_left" x="690.01" y="602.61" incLanes="5237595_0 5237595_1 38167741#2_0 38167741#2_1 -38167741#3_0 -38167741#3_1 :36854116_w1_0 :36854116_w2_0 :36854116_w0_0" intLanes=":36854116_0_0 :36854116_1_0 :36854116_2_0 :36854116_3_0 :36854116_4_0 :36854116_5_0 :36854116_6_0 :36854116_7_0 :36854116_8_0 :36854116_c0_0 :36854116_c1_0 :36854116_c2_0" shape="695.07,595.31 698.53,605.12 697.46,605.73 697.15,606.14 696.99,606.61 696.97,607.14 697.10,607.75 687.18,610.89 682.71,597.54 692.52,594.09 693.10,595.07 693.49,595.34 693.95,595.47 694.48,595.46">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="000000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="000000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000000111" foes="000010001111" cont="0"/>
        <request index="10" response="000001111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111010000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="36854120" type="priority" x="759.21" y="664.35" incLanes="-47328513_0 5237597_0" intLanes=":36854120_0_0" shape="763.10,666.91 756.87,668.38 755.06,662.24 757.09,661.84 758.84,661.91 760.31,662.45 761.52,663.46 762.45,664.95">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="377939393" type="dead_end" x="533.89" y="785.30" incLanes="23207363#2_0 23207363#2_1 23207363#2_2" intLanes="" shape="532.17,780.39 534.95,788.32"/>
    <junction id="378917495" type="priority" x="792.04" y="360.24" incLanes="33049407#0_0 33049407#0_1 64797654#3_0 64797654#3_1 -33049407#1_0 -33049407#1_1" intLanes=":378917495_0_0 :378917495_1_0 :378917495_2_0 :378917495_3_0 :378917495_4_0 :378917495_5_0 :378917495_6_0 :378917495_7_0 :378917495_9_0" shape="790.16,355.19 796.23,363.64 794.21,365.17 787.67,357.09">
        <request index="0" response="000001000" foes="100001000" cont="0"/>
        <request index="1" response="010011000" foes="110011000" cont="0"/>
        <request index="2" response="001111000" foes="001111000" cont="0"/>
        <request index="3" response="000000000" foes="100000111" cont="0"/>
        <request index="4" response="000000000" foes="110000100" cont="0"/>
        <request index="5" response="001000000" foes="001000100" cont="0"/>
        <request index="6" response="000000000" foes="000100100" cont="0"/>
        <request index="7" response="000010000" foes="000010000" cont="0"/>
        <request index="8" response="000011011" foes="000011011" cont="1"/>
    </junction>
    <junction id="381910193" type="dead_end" x="513.50" y="859.93" incLanes="31281702#1_0" intLanes="" shape="513.50,859.93 512.50,856.89 513.50,859.93"/>
    <junction id="41240318" type="dead_end" x="1593.78" y="614.68" incLanes="30425847#4_0 30425847#4_1 30425847#4_2" intLanes="" shape="1594.26,619.86 1593.48,611.49"/>
    <junction id="429587898" type="right_before_left" x="658.86" y="965.59" incLanes="-36943288#0_0 -26776014#4_0 26776014#3_0" intLanes=":429587898_0_0 :429587898_1_0 :429587898_2_0 :429587898_3_0 :429587898_4_0 :429587898_5_0 :429587898_6_0 :429587898_7_0 :429587898_8_0" shape="662.51,961.09 664.43,967.20 663.69,967.60 663.48,967.89 663.38,968.22 663.39,968.61 663.50,969.06 657.48,971.22 654.47,961.87 660.62,960.11 661.01,960.86 661.30,961.08 661.64,961.19 662.05,961.19">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="429587899" type="right_before_left" x="655.30" y="824.10" incLanes="26775981#1_0 36943301_0 -26775981#2_0" intLanes=":429587899_0_0 :429587899_1_0 :429587899_2_0 :429587899_3_0 :429587899_4_0 :429587899_5_0 :429587899_6_0 :429587899_7_0 :429587899_8_0" shape="658.51,819.49 660.75,825.48 660.02,825.93 659.82,826.24 659.72,826.60 659.73,827.01 659.85,827.47 653.80,829.56 653.37,828.82 653.08,828.61 652.73,828.51 652.34,828.51 651.89,828.62 649.86,822.55">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="429587900" type="right_before_left" x="683.48" y="957.34" incLanes="36943292#0_0 36943288#1_0 -36943292#1_0" intLanes=":429587900_0_0 :429587900_1_0 :429587900_2_0 :429587900_3_0 :429587900_4_0 :429587900_5_0 :429587900_6_0 :429587900_7_0 :429587900_8_0" shape="687.92,961.11 681.78,962.91 681.39,962.17 681.11,961.96 680.77,961.85 680.38,961.86 679.93,961.97 677.82,955.93 678.54,955.50 678.74,955.21 678.82,954.87 678.80,954.49 678.66,954.05 684.58,951.61 685.39,953.59 685.98,955.07 686.44,956.29 686.85,957.53 687.31,959.05">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="429587901" type="dead_end" x="680.25" y="933.40" incLanes="38306209_0 -36943289#0_0" intLanes="" shape="683.44,932.86 677.35,934.83 677.15,934.17 677.10,933.93 677.07,933.69 677.05,933.39 677.04,933.00"/>
    <junction id="429587902" type="dead_end" x="680.09" y="925.82" incLanes="-36943289#1_0 36943289#0_0 -37601917_0" intLanes="" shape="682.85,921.60 684.77,927.70 683.98,928.35 683.72,928.93 683.53,929.68 683.43,930.60 683.41,931.69 677.02,931.83 676.84,931.05 676.64,930.83 676.36,930.72 676.00,930.72 675.57,930.83 673.42,924.80"/>
    <junction id="429587903" type="dead_end" x="741.48" y="906.15" incLanes="-37399606_0 36943289#2_0 -36943289#3_0" intLanes="" shape="744.71,901.66 746.78,907.72 738.26,910.87 735.89,904.93 736.61,904.47 736.80,904.17 736.88,903.82 736.85,903.43 736.72,902.99 742.64,900.55"/>
    <junction id="429587906" type="dead_end" x="682.13" y="939.20" incLanes="36943290_0 -38306209_0" intLanes="" shape="684.03,942.18 678.62,938.76 684.71,936.79 685.05,938.65 685.00,939.56 684.82,940.45 684.50,941.32"/>
    <junction id="429587907" type="priority" x="686.52" y="967.69" incLanes="-36943292#0_0" intLanes=":429587907_0_0" shape="686.52,967.69 683.45,968.59 686.52,967.69">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="429587908" type="priority" x="678.42" y="945.07" incLanes="-36943290_0 36943292#1_0" intLanes=":429587908_0_0" shape="676.60,941.96 682.01,945.38 676.09,947.82 675.59,945.81 675.59,944.83 675.76,943.86 676.09,942.90">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="429587921" type="priority" x="667.79" y="930.21" incLanes="37601917_0 36943296#1_0" intLanes=":429587921_0_0" shape="669.76,926.11 671.91,932.14 668.29,932.67 666.82,932.24 665.56,931.35 664.52,930.01 663.71,928.20">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="429587940" type="priority" x="671.22" y="870.19" incLanes="-36943301_0" intLanes=":429587940_0_0" shape="671.22,870.19 668.20,871.23 671.22,870.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="43242031" type="right_before_left" x="1056.26" y="395.68" incLanes="33070760#1_0 33070760#1_1 -33070760#2_0 -33070760#2_1 -5724308#0_0 -5724308#0_1 :43242031_w1_0 :43242031_w2_0 :43242031_w0_0" intLanes=":43242031_0_0 :43242031_1_0 :43242031_2_0 :43242031_3_0 :43242031_4_0 :43242031_5_0 :43242031_6_0 :43242031_7_0 :43242031_8_0 :43242031_c0_0 :43242031_c1_0 :43242031_c2_0" shape="1051.59,389.84 1061.95,390.82 1060.79,405.79 1050.41,405.09 1050.28,404.05 1050.04,403.75 1049.69,403.60 1049.23,403.59 1048.65,403.73 1045.33,393.88 1048.73,392.52 1049.93,391.84 1050.81,391.17 1051.37,390.50">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="000011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="000000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000001111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111010" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="43242035" type="priority" x="865.10" y="460.99" incLanes="5724308#2_0 5724308#2_1 29136063#2_0 29136063#2_1 29136063#2_2 :43242035_w1_0" intLanes=":43242035_0_0 :43242035_1_0 :43242035_5_0 :43242035_3_0 :43242035_3_1 :43242035_c0_0" shape="870.21,453.69 873.64,463.51 872.66,464.08 872.39,464.48 872.25,464.93 872.26,465.46 872.41,466.06 864.50,468.86 859.72,455.19 867.67,452.46 868.24,453.44 868.63,453.71 869.08,453.85 869.61,453.84">
        <request index="0" response="011000" foes="111000" cont="0"/>
        <request index="1" response="000100" foes="100100" cont="0"/>
        <request index="2" response="100000" foes="100010" cont="1"/>
        <request index="3" response="000000" foes="000001" cont="0"/>
        <request index="4" response="000000" foes="000001" cont="0"/>
        <request index="5" response="000011" foes="000111" cont="0"/>
    </junction>
    <junction id="43242043" type="priority" x="856.44" y="463.36" incLanes="-5724307_0 -5724307_1 33049438#0_0 33049438#0_1 33049438#0_2 :43242043_w1_0" intLanes=":43242043_0_0 :43242043_1_0 :43242043_5_0 :43242043_3_0 :43242043_3_1 :43242043_c0_0" shape="861.75,469.09 853.79,471.77 853.18,470.78 852.74,470.51 852.22,470.39 851.61,470.42 850.91,470.60 847.74,460.70 848.71,460.13 848.98,459.75 849.11,459.30 849.09,458.79 848.93,458.21 856.79,455.24">
        <request index="0" response="011000" foes="111000" cont="0"/>
        <request index="1" response="000100" foes="100100" cont="0"/>
        <request index="2" response="100000" foes="100010" cont="1"/>
        <request index="3" response="000000" foes="000001" cont="0"/>
        <request index="4" response="000000" foes="000001" cont="0"/>
        <request index="5" response="000011" foes="000111" cont="0"/>
    </junction>
    <junction id="436828486" type="dead_end" x="736.83" y="908.00" incLanes="-36943289#2_0 -37399605_0 36943289#1_0" intLanes="" shape="740.16,903.23 742.52,909.18 741.75,911.10 735.92,913.74 733.65,912.35 731.74,906.25"/>
    <junction id="436828502" type="priority" x="787.26" y="895.95" incLanes="38167738#1_0 38167738#1_1 -37399604#0_0 -38167738#2_0 -38167738#2_1 :436828502_w1_0" intLanes=":436828502_0_0 :436828502_1_0 :436828502_c0_0" shape="793.69,898.83 783.81,902.09 783.39,901.35 783.10,901.14 782.76,901.04 782.37,901.04 781.92,901.15 779.86,895.09 780.63,894.65 780.85,894.36 780.96,894.01 780.97,893.61 780.86,893.16 790.74,889.90">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="436828505" type="dead_end" x="770.56" y="901.64" incLanes="37399604#0_0 -37399604#1_0 37399606_0" intLanes="" shape="773.92,897.11 775.98,903.17 770.15,905.14 768.16,899.06 792.94,891.00 807.55,886.35 812.00,885.09 806.29,887.23 790.41,892.77 764.37,901.71 771.99,896.19 772.43,896.92 772.73,897.13 773.07,897.23 773.47,897.22"/>
    <junction id="436828507" type="dead_end" x="738.67" y="912.06" incLanes="37399604#2_0 37399605_0" intLanes="" shape="740.40,908.13 742.39,914.21 739.10,914.62 737.71,914.24 736.49,913.47 735.45,912.32 734.57,910.77"/>
    <junction id="437327480" type="dead_end" x="743.80" y="910.38" incLanes="37399604#1_0 37415994_0 -37399604#2_0" intLanes="" shape="747.01,905.97 748.99,912.05 748.25,912.54 748.04,912.91 747.93,913.37 747.93,913.92 748.03,914.56 741.79,915.98 741.45,915.22 741.19,915.00 740.86,914.88 740.48,914.88 740.03,914.98 738.04,908.90"/>
    <junction id="440696681" type="dead_end" x="729.39" y="855.02" incLanes="38227185_0" intLanes="" shape="729.39,855.02 728.41,851.97 729.39,855.02"/>
    <junction id="440696682" type="priority" x="769.31" y="843.00" incLanes="38167738#3_0 38167738#3_1 -37593790#0_0 -38167738#4_0 -38167738#4_1 :440696682_w1_0" intLanes=":440696682_0_0 :440696682_1_0 :440696682_c0_0" shape="775.68,845.55 765.84,848.92 765.38,848.18 765.06,847.97 764.67,847.87 764.22,847.87 763.70,847.98 761.90,841.84 762.65,841.44 762.87,841.16 762.98,840.83 762.98,840.44 762.88,839.99 772.78,836.81">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="440696683" type="priority" x="763.81" y="703.98" incLanes="-37593791#0_0 61734682#2_0 61734682#2_1 61734682#2_2" intLanes=":440696683_0_0 :440696683_0_1" shape="766.61,699.46 769.65,707.29 768.94,707.82 768.75,708.21 768.67,708.68 768.70,709.24 768.84,709.88 762.69,711.65 762.31,710.92 762.03,710.71 761.71,710.62 761.32,710.64 760.89,710.78 757.73,702.99">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="440765481" type="right_before_left" x="854.71" y="933.57" incLanes="-26562389#1_0 26562389#0_0 -37601918_0" intLanes=":440765481_0_0 :440765481_1_0 :440765481_2_0 :440765481_3_0 :440765481_4_0 :440765481_5_0 :440765481_6_0 :440765481_7_0 :440765481_8_0" shape="854.38,928.37 859.67,931.97 853.89,939.98 848.77,936.14 849.12,935.41 849.10,935.09 848.96,934.81 848.69,934.57 848.29,934.36 850.76,928.45 852.39,928.96 853.05,929.01 853.60,928.93 854.04,928.72">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="440765482" type="priority" x="822.66" y="935.39" incLanes="37601918_0" intLanes=":440765482_0_0" shape="822.66,935.39 822.03,932.25 822.66,935.39">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="442839521" type="dead_end" x="771.25" y="729.77" incLanes="-37593791#1_0 37752126#1_0 37593791#0_0" intLanes="" shape="765.89,729.67 768.30,735.60 765.63,736.94 763.96,734.21 767.52,728.38 773.67,726.60 764.40,733.94 762.74,731.20"/>
    <junction id="442839527" type="right_before_left" x="773.95" y="753.25" incLanes="26562404#0_0 -26562404#1_0 37752125#1_0" intLanes=":442839527_0_0 :442839527_1_0 :442839527_2_0 :442839527_3_0 :442839527_4_0 :442839527_5_0 :442839527_6_0 :442839527_7_0 :442839527_8_0" shape="777.23,748.66 779.41,754.68 770.81,757.94 768.44,752.00 769.16,751.53 769.36,751.23 769.45,750.88 769.43,750.48 769.31,750.04 775.29,747.76 775.74,748.49 776.04,748.69 776.39,748.79 776.79,748.78">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="442839529" type="right_before_left" x="759.27" y="759.09" incLanes="26562404#1_0 -26562404#2_0 -37752125#0_0" intLanes=":442839529_0_0 :442839529_1_0 :442839529_2_0 :442839529_3_0 :442839529_4_0 :442839529_5_0 :442839529_6_0 :442839529_7_0 :442839529_8_0" shape="762.52,754.35 764.88,760.30 755.89,763.70 753.73,757.68 754.45,757.24 754.65,756.94 754.74,756.60 754.73,756.20 754.60,755.75 760.60,753.50 761.04,754.22 761.34,754.42 761.68,754.51 762.08,754.48">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="442839558" type="priority" x="766.19" y="732.85" incLanes="-37752126#1_0 37752126#0_0 -37752125#1_0 37752125#0_0" intLanes=":442839558_0_0 :442839558_1_0 :442839558_2_0 :442839558_3_0" shape="773.39,724.72 776.72,730.19 776.92,731.18 776.00,737.52 771.65,738.21 765.67,740.48 764.50,737.25 763.53,734.73 762.51,732.31 761.61,730.53 760.96,729.94 767.07,726.83">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="442839576" type="dead_end" x="767.56" y="733.05" incLanes="-37752126#0_0" intLanes="" shape="767.56,733.05 767.10,736.22 767.56,733.05"/>
    <junction id="445067630" type="dead_end" x="1421.72" y="892.73" incLanes="-58149866#0_0" intLanes="" shape="1421.72,892.73 1421.49,895.92 1421.72,892.73"/>
    <junction id="445100348" type="priority" x="1284.97" y="969.86" incLanes="25068700_0 25068700_1" intLanes=":445100348_0_0" shape="1284.97,969.86 1281.86,970.63 1284.97,969.86">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="450519041" type="dead_end" x="732.56" y="854.00" incLanes="37593790#1_0 -38227185_0" intLanes="" shape="731.75,850.90 733.66,857.01 733.40,857.09 731.44,851.00"/>
    <junction id="467011002" type="priority" x="1043.71" y="661.50" incLanes="-8034799#6_0 -8034799#6_1 8034799#5_0 8034799#5_1 -39085064_0 :467011002_w1_0" intLanes=":467011002_0_0 :467011002_1_0 :467011002_c0_0" shape="1038.66,657.03 1049.05,657.37 1048.70,666.85 1038.31,666.44 1038.18,665.62 1037.98,665.33 1037.70,665.14 1037.33,665.03 1036.87,665.01 1036.59,658.62 1037.71,658.40 1038.11,658.17 1038.40,657.87 1038.59,657.49">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="467011004" type="priority" x="940.97" y="670.46" incLanes="39085064_0 4314834#2_0 4314834#2_1 4314834#2_2" intLanes=":467011004_0_0 :467011004_0_1" shape="947.86,666.27 948.74,672.61 947.96,672.88 947.74,673.12 947.63,673.43 947.63,673.80 947.73,674.24 939.77,676.92 936.72,668.04 944.64,665.24 945.22,665.98 945.69,666.20 946.29,666.32 947.01,666.35">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="467106195" type="priority" x="1162.96" y="461.27" incLanes="25363167_0 27059110#0_0 -27059110#1_0" intLanes=":467106195_0_0 :467106195_1_0 :467106195_2_0 :467106195_3_0" shape="1167.58,458.10 1167.53,464.50 1166.69,464.66 1166.39,464.87 1166.16,465.16 1166.02,465.53 1165.96,465.99 1159.57,465.72 1159.36,462.41 1158.98,461.23 1158.41,460.38 1157.65,459.85 1156.70,459.65 1166.04,456.59 1166.23,457.43 1166.44,457.72 1166.74,457.93 1167.12,458.06">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="480440288" type="priority" x="596.11" y="517.75" incLanes="33049407#4_0 33049407#4_1 64797654#7_0 64797654#7_1 -33049407#5_0 -33049407#5_1" intLanes=":480440288_0_0 :480440288_1_0 :480440288_2_0 :480440288_3_0 :480440288_4_0 :480440288_5_0 :480440288_6_0 :480440288_7_0 :480440288_9_0" shape="594.13,512.71 600.46,520.97 597.99,522.82 591.82,514.45">
        <request index="0" response="000001000" foes="100001000" cont="0"/>
        <request index="1" response="010011000" foes="110011000" cont="0"/>
        <request index="2" response="001111000" foes="001111000" cont="0"/>
        <request index="3" response="000000000" foes="100000111" cont="0"/>
        <request index="4" response="000000000" foes="110000100" cont="0"/>
        <request index="5" response="001000000" foes="001000100" cont="0"/>
        <request index="6" response="000000000" foes="000100100" cont="0"/>
        <request index="7" response="000010000" foes="000010000" cont="0"/>
        <request index="8" response="000011011" foes="000011011" cont="1"/>
    </junction>
    <junction id="48999821" type="dead_end" x="126.64" y="2141.25" incLanes="" intLanes="" shape="125.14,2141.80 128.14,2140.70"/>
    <junction id="48999923" type="priority" x="1207.06" y="955.40" incLanes="23335805#1_0" intLanes=":48999923_0_0" shape="1207.91,953.41 1208.97,956.43 1206.13,957.40 1205.22,954.26">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="513585702" type="dead_end" x="1344.00" y="553.38" incLanes="66654719#1_0" intLanes="" shape="1344.00,553.38 1343.56,556.55 1344.00,553.38"/>
    <junction id="53251264" type="priority" x="945.19" y="997.37" incLanes="-108892340#0_0 -108892340#0_1 7782975#4_0 7782975#4_1 :53251264_w1_0" intLanes=":53251264_0_0 :53251264_1_0 :53251264_c0_0" shape="942.30,990.48 951.99,994.26 950.52,997.20 948.72,999.35 946.59,1000.71 944.13,1001.27 941.33,1001.05 938.21,1000.04">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="560140373" type="priority" x="1208.59" y="635.53" incLanes="-44068783_0 30425847#2_0 30425847#2_1 30425847#2_2 :560140373_w1_0" intLanes=":560140373_0_0 :560140373_1_0 :560140373_5_0 :560140373_3_0 :560140373_3_1 :560140373_c0_0" shape="1213.64,632.43 1213.47,640.82 1212.65,640.98 1212.36,641.18 1212.16,641.47 1212.05,641.84 1212.03,642.29 1205.63,642.52 1205.43,641.47 1205.21,641.10 1204.91,640.83 1204.53,640.67 1204.07,640.60 1204.31,632.20">
        <request index="0" response="011000" foes="111000" cont="0"/>
        <request index="1" response="000100" foes="100100" cont="0"/>
        <request index="2" response="100000" foes="100010" cont="1"/>
        <request index="3" response="000000" foes="000001" cont="0"/>
        <request index="4" response="000000" foes="000001" cont="0"/>
        <request index="5" response="000011" foes="000111" cont="0"/>
    </junction>
    <junction id="560140375" type="priority" x="1174.29" y="766.11" incLanes="44068783_0" intLanes=":560140375_0_0" shape="1174.29,766.11 1173.72,762.96 1174.29,766.11">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="564631546" type="priority" x="958.22" y="964.03" incLanes="-108892340#1_0 -108892340#1_1 108892340#0_0 108892340#0_1 -44419041_0 :564631546_w1_0 :564631546_w2_0 :564631546_w0_0" intLanes=":564631546_7_0 :564631546_1_0 :564631546_2_0 :564631546_8_0 :564631546_4_0 :564631546_5_0 :564631546_6_0 :564631546_c0_0 :564631546_c1_0 :564631546_c2_0" shape="955.10,957.83 964.76,961.68 961.33,970.36 951.64,966.57 951.79,965.73 951.70,965.39 951.51,965.09 951.20,964.84 950.79,964.64 953.05,958.66 953.94,958.81 954.31,958.73 954.62,958.54 954.89,958.24">
        <request index="0" response="1000000000" foes="1011001000" cont="1"/>
        <request index="1" response="0000000000" foes="0110111000" cont="0"/>
        <request index="2" response="0000000000" foes="0110100000" cont="0"/>
        <request index="3" response="1000000011" foes="1101100011" cont="1"/>
        <request index="4" response="0100000010" foes="1100000010" cont="0"/>
        <request index="5" response="0010001110" foes="1010001110" cont="0"/>
        <request index="6" response="0000001001" foes="1000001001" cont="0"/>
        <request index="7" response="0000000111" foes="0000100111" cont="0"/>
        <request index="8" response="0000001110" foes="0000011110" cont="0"/>
        <request index="9" response="0001110000" foes="0001111001" cont="0"/>
    </junction>
    <junction id="564631547" type="priority" x="893.39" y="939.53" incLanes="44419041_0" intLanes=":564631547_0_0" shape="893.39,939.53 894.52,936.54 893.39,939.53">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="59612368" type="dead_end" x="1399.46" y="513.08" incLanes="7745716#6_0 7745716#6_1" intLanes="" shape="1399.39,516.68 1399.49,511.48"/>
    <junction id="59824154" type="priority" x="777.53" y="371.99" incLanes="33049407#1_0 33049407#1_1 64797654#4_0 64797654#4_1 -33049407#2_0 -33049407#2_1" intLanes=":59824154_0_0 :59824154_1_0 :59824154_2_0 :59824154_3_0 :59824154_4_0 :59824154_5_0 :59824154_6_0 :59824154_7_0 :59824154_9_0" shape="775.42,367.00 781.97,375.09 779.64,376.97 773.09,368.90">
        <request index="0" response="000001000" foes="100001000" cont="0"/>
        <request index="1" response="010011000" foes="110011000" cont="0"/>
        <request index="2" response="001111000" foes="001111000" cont="0"/>
        <request index="3" response="000000000" foes="100000111" cont="0"/>
        <request index="4" response="000000000" foes="110000100" cont="0"/>
        <request index="5" response="001000000" foes="001000100" cont="0"/>
        <request index="6" response="000000000" foes="000100100" cont="0"/>
        <request index="7" response="000010000" foes="000010000" cont="0"/>
        <request index="8" response="000011011" foes="000011011" cont="1"/>
    </junction>
    <junction id="59824195" type="priority" x="569.08" y="537.67" incLanes="33049407#5_0 33049407#5_1 64797654#8_0 64797654#8_1 -33049407#6_0 -33049407#6_1" intLanes=":59824195_0_0 :59824195_1_0 :59824195_2_0 :59824195_3_0 :59824195_4_0 :59824195_5_0 :59824195_6_0 :59824195_7_0 :59824195_9_0" shape="567.12,532.65 573.29,541.02 570.72,542.80 565.08,534.06">
        <request index="0" response="000001000" foes="100001000" cont="0"/>
        <request index="1" response="010011000" foes="110011000" cont="0"/>
        <request index="2" response="001111000" foes="001111000" cont="0"/>
        <request index="3" response="000000000" foes="100000111" cont="0"/>
        <request index="4" response="000000000" foes="110000100" cont="0"/>
        <request index="5" response="001000000" foes="001000100" cont="0"/>
        <request index="6" response="000000000" foes="000100100" cont="0"/>
        <request index="7" response="000010000" foes="000010000" cont="0"/>
        <request index="8" response="000011011" foes="000011011" cont="1"/>
    </junction>
    <junction id="602783338" type="dead_end" x="763.17" y="681.14" incLanes="47328513_0" intLanes="" shape="763.17,681.14 760.06,681.87 763.17,681.14"/>
    <junction id="62004677" type="right_before_left" x="936.29" y="524.20" incLanes="7745711#0_0 7745711#0_1 9363503#1_0 9363503#1_1 :62004677_w1_0" intLanes=":62004677_0_0 :62004677_1_0 :62004677_c0_0" shape="941.16,522.30 941.47,527.49 929.58,528.70 928.91,523.55 930.79,522.90 931.39,522.33 931.76,521.59 931.89,520.68 931.80,519.59 936.91,518.67 937.70,520.78 938.32,521.50 939.11,521.99 940.05,522.26">
        <request index="0" response="000" foes="110" cont="0"/>
        <request index="1" response="001" foes="001" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>
    <junction id="622336943" type="dead_end" x="1259.54" y="449.39" incLanes="-49042723#0_0 49042724_0" intLanes="" shape="1257.21,447.12 1262.54,450.66 1262.03,451.39 1261.83,451.62 1261.60,451.83 1261.30,452.06 1260.88,452.36"/>
    <junction id="622336955" type="dead_end" x="1252.69" y="430.37" incLanes="49042728_0 49042723#0_0 -49042723#1_0" intLanes="" shape="1249.74,425.50 1256.13,425.83 1257.55,427.43 1257.20,433.82 1247.81,433.30 1248.16,426.91"/>
    <junction id="622336960" type="priority" x="1227.80" y="428.99" incLanes="-50005239#1_0 49042723#1_0 50005239#0_0" intLanes=":622336960_0_0 :622336960_1_0 :622336960_2_0 :622336960_3_0" shape="1224.88,424.10 1231.27,424.48 1232.75,426.06 1232.39,432.45 1231.56,432.57 1231.26,432.76 1231.04,433.04 1230.91,433.41 1230.85,433.87 1224.45,433.67">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="622336968" type="priority" x="1227.99" y="425.79" incLanes="-50005239#2_0 -49042726#0_0 50005239#1_0" intLanes=":622336968_0_0 :622336968_1_0 :622336968_2_0 :622336968_3_0" shape="1225.08,420.90 1231.47,421.29 1231.59,422.13 1231.78,422.43 1232.06,422.66 1232.42,422.80 1232.88,422.87 1232.50,429.26 1230.91,430.67 1224.52,430.29">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="622336972" type="dead_end" x="1250.30" y="427.11" incLanes="-49042727_0 -49042726#1_0 49042726#0_0" intLanes="" shape="1247.31,422.23 1253.70,422.50 1255.13,424.21 1254.73,430.59 1245.37,430.02 1245.75,423.64 1246.59,423.52 1246.89,423.33 1247.11,423.05 1247.25,422.68"/>
    <junction id="622336980" type="dead_end" x="1252.85" y="427.27" incLanes="-49042726#2_0 -49042728_0 49042726#1_0" intLanes="" shape="1257.75,424.35 1257.38,430.74 1255.80,432.15 1249.41,431.82 1247.99,430.17 1248.39,423.78"/>
    <junction id="622336990" type="priority" x="1268.78" y="404.20" incLanes="-5088373#4_0 -5088373#4_1 49042726#2_0 5088373#3_0 5088373#3_1 :622336990_w1_0" intLanes=":622336990_0_0 :622336990_1_0 :622336990_c0_0" shape="1273.88,399.40 1273.03,409.76 1272.19,409.86 1271.88,410.05 1271.65,410.33 1271.49,410.69 1271.41,411.15 1265.03,410.62 1264.94,409.78 1264.75,409.47 1264.48,409.24 1264.12,409.08 1263.66,409.01 1264.50,398.64">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="622336999" type="priority" x="1251.75" y="402.83" incLanes="-5088373#3_0 -5088373#3_1 49042727_0 5088373#2_0 5088373#2_1 :622336999_w1_0" intLanes=":622336999_0_0 :622336999_1_0 :622336999_c0_0" shape="1256.93,398.03 1256.10,408.40 1255.26,408.50 1254.95,408.68 1254.73,408.96 1254.58,409.32 1254.51,409.77 1248.12,409.36 1248.01,408.46 1247.82,408.13 1247.55,407.88 1247.18,407.72 1246.73,407.64 1247.57,397.27">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="633292230" type="dead_end" x="744.31" y="850.33" incLanes="37593790#0_0 -37593790#1_0 49844607_0" intLanes="" shape="747.80,845.97 749.60,852.11 740.71,854.81 738.80,848.70 739.54,848.29 739.75,848.01 739.86,847.67 739.86,847.28 739.75,846.83 745.82,844.78 746.28,845.63 746.58,845.89 746.94,846.03 747.34,846.06"/>
    <junction id="63357043" type="priority" x="456.20" y="0.00" incLanes="159243113_0 159243113_1" intLanes=":63357043_0_0" shape="456.20,-0.00 461.04,-1.90 456.20,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="634580663" type="priority" x="1212.47" y="508.05" incLanes="7745716#3_0 7745716#3_1 5563258#2_0 :634580663_w1_0" intLanes=":634580663_0_0 :634580663_c0_0" shape="1217.17,506.54 1217.07,511.74 1207.56,511.45 1207.77,506.26 1208.60,506.12 1208.89,505.93 1209.10,505.64 1209.22,505.27 1209.26,504.82 1215.66,504.81">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="634580664" type="priority" x="1073.75" y="503.65" incLanes="-27059094_0 7745716#0_0 7745716#0_1 :634580664_w1_0" intLanes=":634580664_0_0 :634580664_1_0 :634580664_4_0 :634580664_3_0 :634580664_c0_0" shape="1078.94,502.20 1078.79,507.39 1077.98,507.54 1077.70,507.74 1077.52,508.02 1077.43,508.39 1077.43,508.85 1071.06,509.42 1070.78,508.19 1070.53,507.75 1070.21,507.44 1069.82,507.25 1069.36,507.18 1069.43,501.99">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="0"/>
        <request index="2" response="10000" foes="10010" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00011" foes="00111" cont="0"/>
    </junction>
    <junction id="667901703" type="priority" x="668.84" y="962.46" incLanes="-36943288#1_0 52572951#0_0 36943288#0_0 -52572951#1_0 :667901703_w1_0" intLanes=":667901703_0_0 :667901703_1_0 :667901703_2_0 :667901703_3_0 :667901703_c0_0" shape="672.18,957.90 674.29,963.94 673.46,964.53 673.24,964.97 673.16,965.50 673.21,966.14 673.39,966.88 667.02,967.96 666.61,967.21 666.33,967.00 665.99,966.88 665.59,966.88 665.14,966.97 663.22,960.87 663.94,960.47 664.15,960.19 664.26,959.85 664.27,959.45 664.18,959.00 670.20,956.79 670.63,957.64 670.93,957.89 671.29,958.01 671.70,958.02">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="10001" cont="0"/>
        <request index="4" response="01101" foes="01101" cont="0"/>
    </junction>
    <junction id="667901706" type="dead_end" x="659.70" y="925.48" incLanes="-52572950#1_0 52572951#1_0 52572950#0_0" intLanes="" shape="658.49,921.49 664.44,924.78 664.05,926.40 664.08,927.97 664.27,930.04 664.61,932.63 665.09,935.71 659.05,938.36 658.77,937.62 658.54,937.44 658.26,937.39 657.92,937.46 657.52,937.66 649.46,935.72 651.72,932.95 652.99,930.57 653.79,928.41 654.63,926.30 656.03,924.05"/>
    <junction id="667901708" type="priority" x="664.44" y="920.51" incLanes="-36943296#1_0 52572950#1_0 36943296#0_0" intLanes=":667901708_0_0 :667901708_4_0 :667901708_2_0 :667901708_5_0" shape="669.53,925.45 663.48,927.54 662.28,927.44 657.73,922.38 660.38,918.01 666.52,916.22">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="667901709" type="priority" x="679.07" y="992.68" incLanes="-7782975#2_0 -7782975#2_1 7782975#1_0 7782975#1_1 -52572951#0_0 :667901709_w1_0" intLanes=":667901709_0_0 :667901709_1_0 :667901709_c0_0" shape="681.64,986.34 684.93,996.21 676.35,999.22 672.76,989.46 673.48,989.02 673.68,988.72 673.77,988.38 673.75,987.99 673.62,987.54 679.59,985.21 680.09,986.05 680.41,986.30 680.78,986.43 681.18,986.44">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="70936994" type="right_before_left" x="921.28" y="441.30" incLanes="5724308#1_0 5724308#1_1 -5724308#2_0 -5724308#2_1 :70936994_w1_0 :70936994_w2_0 :70936994_w0_0" intLanes=":70936994_0_0 :70936994_1_0 :70936994_2_0 :70936994_3_0 :70936994_4_0 :70936994_5_0 :70936994_c0_0 :70936994_c1_0 :70936994_c2_0" shape="922.30,435.46 925.64,445.31 924.65,445.98 924.35,446.49 924.18,447.12 924.15,447.86 924.25,448.73 919.13,449.66 918.73,448.64 918.40,448.34 917.98,448.20 917.48,448.20 916.89,448.35 913.45,438.53">
        <request index="0" response="000000000" foes="101100000" cont="0"/>
        <request index="1" response="010011000" foes="011011000" cont="0"/>
        <request index="2" response="000010000" foes="001010000" cont="0"/>
        <request index="3" response="010000000" foes="110000010" cont="0"/>
        <request index="4" response="000000000" foes="101000110" cont="0"/>
        <request index="5" response="000000001" foes="100000001" cont="0"/>
        <request index="6" response="000010111" foes="000010111" cont="0"/>
        <request index="7" response="000000000" foes="000001010" cont="0"/>
        <request index="8" response="000111001" foes="000111001" cont="0"/>
    </junction>
    <junction id="721437426" type="dead_end" x="1326.34" y="892.82" incLanes="58149866#0_0 -58149866#1_0 61284122_0" intLanes="" shape="1328.10,889.46 1328.62,895.84 1326.08,896.17 1324.26,896.66 1322.81,897.31 1321.40,898.12 1319.69,899.08 1317.35,900.20 1314.80,894.33 1315.41,893.96 1315.47,893.80 1315.38,893.65 1315.13,893.52 1314.72,893.40 1316.17,887.16 1318.69,887.85 1320.55,888.48 1322.08,889.02 1323.63,889.40 1325.52,889.56"/>
    <junction id="765703076" type="priority" x="861.87" y="1399.58" incLanes="61284120_0 23335805#0_0" intLanes=":765703076_0_0" shape="861.32,1397.42 864.03,1399.19 862.40,1401.70 859.72,1399.97">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="765703090" type="dead_end" x="1046.90" y="998.44" incLanes="58149866#1_0 -61284122_0" intLanes="" shape="1046.90,994.02 1051.32,998.65 1048.37,1000.52 1046.90,1000.76 1045.43,1000.52 1043.95,999.82 1042.48,998.65"/>
    <junction id="769233907" type="dead_end" x="202.09" y="895.47" incLanes="" intLanes="" shape="201.79,892.28 202.58,900.65"/>
    <junction id="806386164" type="dead_end" x="1254.07" y="527.30" incLanes="-66654719#0_0" intLanes="" shape="1254.07,527.30 1257.27,527.39 1254.07,527.30"/>
    <junction id="806390749" type="priority" x="1291.54" y="595.78" incLanes="-26384237#2_0 26384237#1_0" intLanes=":806390749_0_0 :806390749_1_0" shape="1291.58,592.58 1291.50,598.98 1291.58,592.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="853135507" type="dead_end" x="1249.51" y="533.26" incLanes="71763553_0 -71763552_0" intLanes="" shape="1249.32,530.04 1250.52,536.32 1249.91,536.43 1249.69,536.45 1249.48,536.46 1249.21,536.45 1248.86,536.42"/>
    <junction id="853135513" type="dead_end" x="1253.92" y="532.42" incLanes="66654719#0_0 -66654719#1_0 -71763553_0" intLanes="" shape="1250.84,528.26 1257.24,528.45 1256.95,538.01 1250.55,537.81 1249.12,536.59 1247.93,530.30"/>
    <junction id="853135516" type="priority" x="1229.49" y="531.80" incLanes="26384275#1_0 71763552_0 -26384275#2_0" intLanes=":853135516_0_0 :853135516_1_0 :853135516_2_0 :853135516_3_0" shape="1226.44,527.12 1232.84,527.33 1233.01,528.18 1233.24,528.49 1233.58,528.72 1234.02,528.88 1234.56,528.96 1234.09,535.34 1233.26,535.45 1232.96,535.64 1232.74,535.91 1232.61,536.28 1232.55,536.73 1226.16,536.56">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="979119480" type="dead_end" x="959.42" y="360.44" incLanes="177688392_0" intLanes="" shape="959.42,360.44 962.53,359.70 959.42,360.44"/>
    <junction id="cluster_104171179_28142770_28298581_28298587" type="traffic_light" x="922.76" y="639.20" incLanes="166445412_0 166445412_1 166445412_2 4314834#3_0 4314834#3_1 4314834#3_2 166445407_0 166445407_1 166445407_2 166445405_0 166445405_1 166445405_2 :cluster_104171179_28142770_28298581_28298587_w4_0 :cluster_104171179_28142770_28298581_28298587_w1_0 :cluster_104171179_28142770_28298581_28298587_w5_0 :cluster_104171179_28142770_28298581_28298587_w2_0 :cluster_104171179_28142770_28298581_28298587_w6_0 :cluster_104171179_28142770_28298581_28298587_w3_0 :cluster_104171179_28142770_28298581_28298587_w7_0 :cluster_104171179_28142770_28298581_28298587_w0_0" intLanes=":cluster_104171179_28142770_28298581_28298587_20_0 :cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_21_0 :cluster_104171179_28142770_28298581_28298587_22_0 :cluster_104171179_28142770_28298581_28298587_23_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_24_0 :cluster_104171179_28142770_28298581_28298587_25_0 :cluster_104171179_28142770_28298581_28298587_26_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_27_0 :cluster_104171179_28142770_28298581_28298587_28_0 :cluster_104171179_28142770_28298581_28298587_29_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_30_0 :cluster_104171179_28142770_28298581_28298587_31_0 :cluster_104171179_28142770_28298581_28298587_c0_0 :cluster_104171179_28142770_28298581_28298587_c1_0 :cluster_104171179_28142770_28298581_28298587_c2_0 :cluster_104171179_28142770_28298581_28298587_c3_0 :cluster_104171179_28142770_28298581_28298587_c4_0 :cluster_104171179_28142770_28298581_28298587_c5_0 :cluster_104171179_28142770_28298581_28298587_c6_0 :cluster_104171179_28142770_28298581_28298587_c7_0" shape="936.66,624.42 940.73,648.29 939.71,648.68 939.42,649.01 939.28,649.42 939.28,649.92 939.43,650.51 918.67,659.11 917.23,656.42 916.47,655.57 915.68,655.04 914.87,654.85 914.02,654.98 905.10,631.49 906.06,630.89 906.34,630.49 906.47,630.02 906.46,629.49 906.32,628.89 928.10,620.89 929.76,623.21 931.04,623.94 932.61,624.39 934.49,624.55">
        <request index="0"  response="1000000100000000000011000000" foes="1000000100000000000011000000" cont="1"/>
        <request index="1"  response="0010000101111000000111000000" foes="0010000101111110000111000000" cont="0"/>
        <request index="2"  response="0010000101111000000111000000" foes="0010000101111110000111000000" cont="0"/>
        <request index="3"  response="0000100101110001100111000000" foes="0000100101110001101111000000" cont="1"/>
        <request index="4"  response="0000001101000001100000000000" foes="0000001101000001100000000000" cont="1"/>
        <request index="5"  response="0000011000000000000000000000" foes="0000011000000001100000000000" cont="1"/>
        <request index="6"  response="1000010000000010000000001001" foes="1000010011000011100000001111" cont="0"/>
        <request index="7"  response="1000010000000010000000001001" foes="1000010011000011100000001111" cont="0"/>
        <request index="8"  response="0010010000110010000000001000" foes="0010010000110111100000001110" cont="1"/>
        <request index="9"  response="0000110000110000000000001000" foes="0000110000110000000000001000" cont="1"/>
        <request index="10" response="0001100000110000000000000000" foes="0001100000110000000000000000" cont="1"/>
        <request index="11" response="0001001001110000000111100000" foes="0001001001110000000111111000" cont="0"/>
        <request index="12" response="0001001001110000000111100000" foes="0001001001110000000111111000" cont="0"/>
        <request index="13" response="1001000001110000000111000110" foes="1001000011110000000111000110" cont="1"/>
        <request index="14" response="0011000000000000000100000110" foes="0011000000000000000100000110" cont="1"/>
        <request index="15" response="0110000000000000000000000000" foes="0110000000000000000000000110" cont="1"/>
        <request index="16" response="0100100000000010010000001000" foes="0100100000000011111100001110" cont="0"/>
        <request index="17" response="0100100000000010010000001000" foes="0100100000000011111100001110" cont="0"/>
        <request index="18" response="0100001000000010000011001000" foes="0100001000000011100011011110" cont="1"/>
        <request index="19" response="1100000000000010000011000000" foes="1100000000000010000011000000" cont="1"/>
        <request index="20" response="0000000000000000000000000000" foes="0000000000000000000000011111" cont="0"/>
        <request index="21" response="0000000000000000000000000000" foes="0000000001000001100000110000" cont="0"/>
        <request index="22" response="0000000000000000000000000000" foes="0000000000000000001111100000" cont="0"/>
        <request index="23" response="0000000000000000000000000000" foes="0000000000110000011000001000" cont="0"/>
        <request index="24" response="0000000000000000000000000000" foes="0000000000000111110000000000" cont="0"/>
        <request index="25" response="0000000000000000000000000000" foes="0000000000001100000100000110" cont="0"/>
        <request index="26" response="0000000000000000000000000000" foes="0000000011111000000000000000" cont="0"/>
        <request index="27" response="0000000000000000000000000000" foes="0000000010000010000011000001" cont="0"/>
    </junction>
    <junction id="cluster_26153648_34043448" type="priority" x="974.81" y="864.29" incLanes="-4304448#1_0 -4304448#1_1 4314834#0_0 4314834#0_1 4314834#0_2 23204862_0 23204862_1 23204862_2 :cluster_26153648_34043448_w1_0 :cluster_26153648_34043448_w3_0 :cluster_26153648_34043448_w2_0 :cluster_26153648_34043448_w4_0 :cluster_26153648_34043448_w0_0" intLanes=":cluster_26153648_34043448_0_0 :cluster_26153648_34043448_1_0 :cluster_26153648_34043448_2_0 :cluster_26153648_34043448_11_0 :cluster_26153648_34043448_4_0 :cluster_26153648_34043448_4_1 :cluster_26153648_34043448_12_0 :cluster_26153648_34043448_7_0 :cluster_26153648_34043448_7_1 :cluster_26153648_34043448_13_0 :cluster_26153648_34043448_14_0 :cluster_26153648_34043448_c0_0 :cluster_26153648_34043448_c1_0 :cluster_26153648_34043448_c2_0 :cluster_26153648_34043448_c3_0 :cluster_26153648_34043448_c4_0" shape="986.75,857.48 987.98,867.80 986.36,868.22 985.79,868.56 985.40,869.00 985.17,869.53 985.11,870.15 965.07,871.23 964.19,856.15 984.73,855.71 984.97,856.80 985.25,857.15 985.65,857.38 986.15,857.49">
        <request index="0"  response="1000000000110000" foes="1000100000110000" cont="0"/>
        <request index="1"  response="0010001110110000" foes="0010101111110000" cont="0"/>
        <request index="2"  response="0000001000001000" foes="0000101000001000" cont="0"/>
        <request index="3"  response="0000100000000000" foes="0001101000000100" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1001011000000011" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1001011000000011" cont="0"/>
        <request index="6"  response="0000000110000010" foes="0011000110000010" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0110000001000010" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000001000010" cont="0"/>
        <request index="9"  response="0000100000111000" foes="0100100000111110" cont="1"/>
        <request index="10" response="0000000000110000" foes="1100000000110000" cont="1"/>
        <request index="11" response="0000000000000111" foes="0000001000001111" cont="0"/>
        <request index="12" response="0000000001111000" foes="0000000001111000" cont="0"/>
        <request index="13" response="0000000111000000" foes="0000000111000010" cont="0"/>
        <request index="14" response="0000011110000000" foes="0000011110000000" cont="0"/>
        <request index="15" response="0000010000110000" foes="0000010000110001" cont="0"/>
    </junction>
    <junction id="cluster_26153656_34673725" type="priority" x="1044.84" y="626.67" incLanes="25363135#2_0 25363135#2_1 23209601#2_0 23209601#2_1 23209601#2_2 8034799#6_0 8034799#6_1 30425847#0_0 30425847#0_1 30425847#0_2 :cluster_26153656_34673725_w1_0 :cluster_26153656_34673725_w4_0 :cluster_26153656_34673725_w2_0 :cluster_26153656_34673725_w3_0 :cluster_26153656_34673725_w5_0 :cluster_26153656_34673725_w0_0" intLanes=":cluster_26153656_34673725_0_0 :cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_3_0 :cluster_26153656_34673725_18_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_19_0 :cluster_26153656_34673725_20_0 :cluster_26153656_34673725_9_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0 :cluster_26153656_34673725_12_0 :cluster_26153656_34673725_21_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_14_1 :cluster_26153656_34673725_22_0 :cluster_26153656_34673725_23_0 :cluster_26153656_34673725_c0_0 :cluster_26153656_34673725_c1_0 :cluster_26153656_34673725_c2_0 :cluster_26153656_34673725_c3_0 :cluster_26153656_34673725_c4_0 :cluster_26153656_34673725_c5_0" shape="1039.96,613.98 1050.36,614.23 1050.55,615.36 1050.82,615.76 1051.20,616.06 1051.70,616.25 1052.31,616.33 1052.09,637.46 1050.76,637.72 1050.29,638.06 1049.94,638.54 1049.73,639.16 1049.63,639.92 1039.24,639.58 1039.05,638.47 1038.79,638.09 1038.41,637.83 1037.92,637.68 1037.31,637.65 1036.80,616.16 1038.54,615.89 1039.15,615.58 1039.59,615.16 1039.86,614.63">
        <request index="0"  response="100000000000000001100000" foes="100001000000000001100000" cont="0"/>
        <request index="1"  response="000000011110000011100000" foes="001001011111100011100000" cont="0"/>
        <request index="2"  response="000100011100010011100000" foes="000101011100010111100000" cont="0"/>
        <request index="3"  response="000000010000010000010000" foes="000001010000010000010000" cont="0"/>
        <request index="4"  response="000001000000000000000000" foes="000011010000010000001000" cont="1"/>
        <request index="5"  response="000000000000000000000000" foes="100010110000110000000111" cont="0"/>
        <request index="6"  response="000000000000000000000000" foes="100010110000110000000111" cont="0"/>
        <request index="7"  response="001000001110000000000000" foes="001010001111110000000110" cont="1"/>
        <request index="8"  response="000000001100000000000100" foes="000110001100000000000100" cont="1"/>
        <request index="9"  response="000100001100000000000000" foes="001100001100000000000000" cont="0"/>
        <request index="10" response="000000011100000011110000" foes="001001011100000011111100" cont="0"/>
        <request index="11" response="100000011100000011100010" foes="101000111100000011100010" cont="0"/>
        <request index="12" response="000000000010000010000010" foes="001000000010000010000010" cont="0"/>
        <request index="13" response="001000000000000000000000" foes="011000000001000010000010" cont="1"/>
        <request index="14" response="000000000000000000000000" foes="010100000000111110000110" cont="0"/>
        <request index="15" response="000000000000000000000000" foes="010100000000111110000110" cont="0"/>
        <request index="16" response="000001000000000001110000" foes="010001000000110001111110" cont="1"/>
        <request index="17" response="000000000000100001100000" foes="110000000000100001100000" cont="1"/>
        <request index="18" response="000000000000010000001111" foes="000000010000010000011111" cont="0"/>
        <request index="19" response="000000000000000111110000" foes="000000000000000111110000" cont="0"/>
        <request index="20" response="000000001100000100000000" foes="000000001100001100000100" cont="0"/>
        <request index="21" response="000000000001111000000010" foes="000000000011111010000010" cont="0"/>
        <request index="22" response="000000111110000000000000" foes="000000111110000000000000" cont="0"/>
        <request index="23" response="000000100000000001100000" foes="000000100000100001100001" cont="0"/>
    </junction>
    <junction id="cluster_269964112_269964114" type="priority" x="726.00" y="712.97" incLanes="23207363#0_0 23207363#0_1 23207363#0_2 38167738#8_0 38167738#8_1 61734682#1_0 61734682#1_1 61734682#1_2 -38167741#1_0 -38167741#1_1 :cluster_269964112_269964114_w4_0 :cluster_269964112_269964114_w1_0 :cluster_269964112_269964114_w2_0 :cluster_269964112_269964114_w5_0 :cluster_269964112_269964114_w3_0 :cluster_269964112_269964114_w0_0" intLanes=":cluster_269964112_269964114_18_0 :cluster_269964112_269964114_1_0 :cluster_269964112_269964114_1_1 :cluster_269964112_269964114_19_0 :cluster_269964112_269964114_20_0 :cluster_269964112_269964114_5_0 :cluster_269964112_269964114_6_0 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_8_0 :cluster_269964112_269964114_21_0 :cluster_269964112_269964114_10_0 :cluster_269964112_269964114_10_1 :cluster_269964112_269964114_22_0 :cluster_269964112_269964114_23_0 :cluster_269964112_269964114_14_0 :cluster_269964112_269964114_15_0 :cluster_269964112_269964114_16_0 :cluster_269964112_269964114_17_0 :cluster_269964112_269964114_c0_0 :cluster_269964112_269964114_c1_0 :cluster_269964112_269964114_c2_0 :cluster_269964112_269964114_c3_0 :cluster_269964112_269964114_c4_0 :cluster_269964112_269964114_c5_0" shape="729.31,699.71 737.62,720.21 735.87,721.21 735.34,721.80 735.04,722.44 734.97,723.13 735.13,723.88 725.32,727.34 724.74,726.37 724.36,726.11 723.90,726.00 723.39,726.03 722.80,726.20 714.16,706.00 716.10,704.84 716.69,704.18 717.03,703.45 717.12,702.67 716.95,701.83 726.83,698.56 727.38,699.53 727.76,699.79 728.21,699.91 728.73,699.89">
        <request index="0"  response="100000000000000000000000" foes="100001100001000001000000" cont="1"/>
        <request index="1"  response="000000000000000000000000" foes="010001011111000011000000" cont="0"/>
        <request index="2"  response="000000000000000000000000" foes="010001011111000011000000" cont="0"/>
        <request index="3"  response="000100000000111000000000" foes="000101011000111111000000" cont="1"/>
        <request index="4"  response="000000010000110000000000" foes="000011010000110000000000" cont="1"/>
        <request index="5"  response="000010000000110000000000" foes="000110000000110000000000" cont="0"/>
        <request index="6"  response="000000000001110000001111" foes="100100110001110000001111" cont="0"/>
        <request index="7"  response="010000001001110000001110" foes="010100011011110000001110" cont="0"/>
        <request index="8"  response="000000001000001000001000" foes="000100001000001000001000" cont="0"/>
        <request index="9"  response="000100000000000000000000" foes="001100001000000100001000" cont="1"/>
        <request index="10" response="000000000000000000000000" foes="001010011000000011111000" cont="0"/>
        <request index="11" response="000000000000000000000000" foes="001010011000000011111000" cont="0"/>
        <request index="12" response="100000000000000000000111" foes="101000111000000011000111" cont="1"/>
        <request index="13" response="000000000000000010000110" foes="011000000000000010000110" cont="1"/>
        <request index="14" response="010000000000000000000110" foes="110000000000000000000110" cont="0"/>
        <request index="15" response="000000000001111000001110" foes="100100000001111110001110" cont="0"/>
        <request index="16" response="000010000001110011001110" foes="100010000001110011011110" cont="0"/>
        <request index="17" response="000000000001000001000001" foes="100000000001000001000001" cont="0"/>
        <request index="18" response="000000000000000000011111" foes="000000000000000000011111" cont="0"/>
        <request index="19" response="000000000000110000010000" foes="000000010000110000110000" cont="0"/>
        <request index="20" response="000000001000000111100000" foes="000000001000001111101000" cont="0"/>
        <request index="21" response="000000000011111000000000" foes="000000000011111000000000" cont="0"/>
        <request index="22" response="000000000010000000000110" foes="000000000110000010000110" cont="0"/>
        <request index="23" response="000000111100000001000000" foes="000000111101000001000001" cont="0"/>
    </junction>
    <junction id="cluster_270703615_622360014" type="dead_end" x="1211.96" y="469.08" incLanes="-49047248_0 -5563258#2_0 -25363167_0 5563258#0_0" intLanes="" shape="1217.02,473.32 1217.21,479.72 1216.33,479.90 1216.02,480.12 1215.79,480.41 1215.66,480.79 1215.62,481.25 1209.22,481.26 1209.14,476.20 1208.91,472.06 1208.54,468.83 1208.03,466.53 1207.37,465.15 1206.58,464.68 1206.60,458.28 1207.42,458.12 1207.70,457.91 1207.89,457.62 1207.99,457.25 1208.00,456.79 1214.39,456.37 1214.77,461.56 1215.18,465.80 1215.61,469.10 1216.06,471.45 1216.53,472.86"/>
    <junction id="cluster_339975567_43242046" type="priority" x="664.33" y="527.76" incLanes="5724307_0 5724307_1 38167741#3_0 38167741#3_1 30738461_0 -38167741#5_0 -38167741#5_1 :cluster_339975567_43242046_w1_0 :cluster_339975567_43242046_w2_0 :cluster_339975567_43242046_w3_0 :cluster_339975567_43242046_w0_0" intLanes=":cluster_339975567_43242046_0_0 :cluster_339975567_43242046_1_0 :cluster_339975567_43242046_2_0 :cluster_339975567_43242046_3_0 :cluster_339975567_43242046_16_0 :cluster_339975567_43242046_5_0 :cluster_339975567_43242046_17_0 :cluster_339975567_43242046_18_0 :cluster_339975567_43242046_8_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_10_0 :cluster_339975567_43242046_11_0 :cluster_339975567_43242046_19_0 :cluster_339975567_43242046_13_0 :cluster_339975567_43242046_20_0 :cluster_339975567_43242046_21_0 :cluster_339975567_43242046_c0_0 :cluster_339975567_43242046_c1_0 :cluster_339975567_43242046_c2_0 :cluster_339975567_43242046_c3_0" shape="669.94,522.09 673.34,531.92 672.29,532.51 671.99,532.90 671.83,533.36 671.82,533.89 671.96,534.48 662.11,537.81 660.85,534.60 660.28,533.54 659.74,532.86 659.25,532.55 658.79,532.60 655.70,527.00 656.92,526.14 657.29,525.70 657.50,525.25 657.54,524.80 657.42,524.35 666.92,520.12 667.77,521.50 668.26,521.92 668.78,522.15 669.34,522.21">
        <request index="0"  response="10000000000000100000" foes="10011000010000100000" cont="0"/>
        <request index="1"  response="00000111000001100000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100110001101100000" foes="00110110001111100000" cont="0"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110100001000001000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011000000000000" foes="01100111111000000110" cont="1"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="1"/>
        <request index="8"  response="00100010000000000000" foes="01100010000010000100" cont="0"/>
        <request index="9"  response="00000110000001110000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000110000001100011" foes="11001110000001100011" cont="0"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000100001000010" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000000001110000" foes="10010000011001111110" cont="1"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="1"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>

    <junction id=":1356130728_5_0" type="internal" x="1007.85" y="619.34" incLanes=":1356130728_0_0" intLanes=":1356130728_4_0 :1356130728_c0_0"/>
    <junction id=":1356130769_5_0" type="internal" x="908.81" y="575.51" incLanes=":1356130769_2_0" intLanes=":1356130769_1_0 :1356130769_c0_0"/>
    <junction id=":1367507447_7_0" type="internal" x="1040.48" y="674.56" incLanes=":1367507447_0_0" intLanes=":1367507447_3_0 :1367507447_6_0 :1367507447_c0_0 :1367507447_c2_0"/>
    <junction id=":1367507447_8_0" type="internal" x="1044.00" y="679.06" incLanes=":1367507447_3_0 -8034799#5_1" intLanes=":1367507447_0_0 :1367507447_1_0 :1367507447_5_0 :1367507447_6_0 :1367507447_c1_0 :1367507447_c2_0"/>
    <junction id=":1424274807_7_0" type="internal" x="751.17" y="783.32" incLanes=":1424274807_1_0 -38167738#7_1" intLanes=":1424274807_3_0 :1424274807_4_0 :1424274807_5_0 :1424274807_6_0 :1424274807_c0_0 :1424274807_c1_0"/>
    <junction id=":1424274807_8_0" type="internal" x="746.43" y="781.31" incLanes=":1424274807_5_0" intLanes=":1424274807_1_0 :1424274807_4_0 :1424274807_c1_0 :1424274807_c2_0"/>
    <junction id=":1476473559_7_0" type="internal" x="1022.03" y="808.85" incLanes=":1476473559_0_0" intLanes=":1476473559_3_0 :1476473559_6_0 :1476473559_c0_0 :1476473559_c2_0"/>
    <junction id=":1476473559_8_0" type="internal" x="1026.31" y="813.81" incLanes=":1476473559_3_0 -8034799#2_1" intLanes=":1476473559_0_0 :1476473559_1_0 :1476473559_5_0 :1476473559_6_0 :1476473559_c1_0 :1476473559_c2_0"/>
    <junction id=":1476473564_7_0" type="internal" x="1015.64" y="826.30" incLanes=":1476473564_0_0" intLanes=":1476473564_3_0 :1476473564_6_0 :1476473564_c0_0 :1476473564_c2_0"/>
    <junction id=":1476473564_8_0" type="internal" x="1019.85" y="831.29" incLanes=":1476473564_3_0 -8034799#1_1" intLanes=":1476473564_0_0 :1476473564_1_0 :1476473564_5_0 :1476473564_6_0 :1476473564_c1_0 :1476473564_c2_0"/>
    <junction id=":1771199559_16_0" type="internal" x="655.86" y="466.16" incLanes=":1771199559_4_0" intLanes=":1771199559_0_0 :1771199559_1_0 :1771199559_2_0 :1771199559_3_0 :1771199559_9_0 :1771199559_15_0 :1771199559_c0_0"/>
    <junction id=":1771199559_17_0" type="internal" x="653.96" y="473.72" incLanes=":1771199559_9_0 64797654#5_0 64797654#5_1" intLanes=":1771199559_0_0 :1771199559_1_0 :1771199559_2_0 :1771199559_4_0 :1771199559_5_0 :1771199559_6_0 :1771199559_14_0 :1771199559_15_0 :1771199559_c0_0"/>
    <junction id=":1771199559_18_0" type="internal" x="652.11" y="475.05" incLanes=":1771199559_11_0 -165574143_1 33049407#2_1 64797654#5_0 64797654#5_1" intLanes=":1771199559_1_0 :1771199559_2_0 :1771199559_5_0 :1771199559_6_0 :1771199559_12_0 :1771199559_13_0"/>
    <junction id=":247378385_9_0" type="internal" x="1035.14" y="860.18" incLanes=":247378385_3_0" intLanes=":247378385_2_0 :247378385_7_0 :247378385_c0_0"/>
    <junction id=":260700546_7_0" type="internal" x="1080.18" y="846.89" incLanes=":260700546_0_0" intLanes=":260700546_3_0 :260700546_6_0 :260700546_c0_0 :260700546_c2_0"/>
    <junction id=":260700546_8_0" type="internal" x="1076.44" y="851.22" incLanes=":260700546_3_0 -206498911#2_1" intLanes=":260700546_0_0 :260700546_1_0 :260700546_5_0 :260700546_6_0 :260700546_c1_0 :260700546_c2_0"/>
    <junction id=":26154200_3_0" type="internal" x="893.91" y="531.88" incLanes=":26154200_0_0" intLanes=":26154200_c0_0"/>
    <junction id=":26189950_7_0" type="internal" x="844.35" y="951.73" incLanes=":26189950_3_0" intLanes=":26189950_2_0 :26189950_6_0 :26189950_c0_0 :26189950_c1_0"/>
    <junction id=":26189950_8_0" type="internal" x="838.69" y="954.67" incLanes=":26189950_6_0 -7782975#4_1" intLanes=":26189950_1_0 :26189950_2_0 :26189950_3_0 :26189950_4_0 :26189950_c0_0 :26189950_c2_0"/>
    <junction id=":264778809_7_0" type="internal" x="1048.04" y="469.33" incLanes=":264778809_0_0" intLanes=":264778809_3_0 :264778809_6_0 :264778809_c0_0 :264778809_c2_0"/>
    <junction id=":264778809_8_0" type="internal" x="1051.99" y="473.66" incLanes=":264778809_3_0 33070760#2_1" intLanes=":264778809_0_0 :264778809_1_0 :264778809_5_0 :264778809_6_0 :264778809_c1_0 :264778809_c2_0"/>
    <junction id=":266777507_9_0" type="internal" x="458.96" y="609.62" incLanes=":266777507_8_0 33049407#6_1 64797654#9_0 64797654#9_1" intLanes=":266777507_0_0 :266777507_1_0 :266777507_3_0 :266777507_4_0"/>
    <junction id=":269964106_16_0" type="internal" x="811.07" y="955.03" incLanes=":269964106_4_0" intLanes=":269964106_3_0 :269964106_9_0 :269964106_14_0 :269964106_c0_0 :269964106_c1_0"/>
    <junction id=":269964106_17_0" type="internal" x="808.33" y="955.93" incLanes=":269964106_6_0 -38167738#0_1" intLanes=":269964106_1_0 :269964106_2_0 :269964106_9_0 :269964106_10_0 :269964106_11_0 :269964106_12_0 :269964106_13_0 :269964106_c1_0 :269964106_c2_0"/>
    <junction id=":269964106_18_0" type="internal" x="809.29" y="959.23" incLanes=":269964106_7_0 -38167738#0_1 -7782975#3_1 7782975#2_1" intLanes=":269964106_2_0 :269964106_8_0 :269964106_13_0 :269964106_c1_0 :269964106_c1_0"/>
    <junction id=":269964106_19_0" type="internal" x="801.43" y="950.08" incLanes=":269964106_12_0" intLanes=":269964106_1_0 :269964106_6_0 :269964106_11_0 :269964106_c2_0 :269964106_c3_0"/>
    <junction id=":269964106_20_0" type="internal" x="804.05" y="948.88" incLanes=":269964106_14_0 25068137_1" intLanes=":269964106_1_0 :269964106_2_0 :269964106_3_0 :269964106_4_0 :269964106_5_0 :269964106_9_0 :269964106_10_0 :269964106_c0_0 :269964106_c3_0"/>
    <junction id=":269964106_21_0" type="internal" x="803.13" y="945.62" incLanes=":269964106_15_0 -7782975#3_1 25068137_1 7782975#2_1" intLanes=":269964106_0_0 :269964106_5_0 :269964106_10_0 :269964106_c3_0 :269964106_c3_0"/>
    <junction id=":269964113_17_0" type="internal" x="643.19" y="486.51" incLanes=":269964113_13_0" intLanes=":269964113_2_0 :269964113_7_0 :269964113_12_0 :269964113_c0_0"/>
    <junction id=":269964113_18_0" type="internal" x="638.53" y="486.29" incLanes=":269964113_16_0 33049407#3_1 38167741#5_1 64797654#6_0 64797654#6_1" intLanes=":269964113_0_0 :269964113_1_0 :269964113_4_0 :269964113_5_0 :269964113_5_1 :269964113_10_0 :269964113_11_0"/>
    <junction id=":271359580_5_0" type="internal" x="1170.03" y="637.15" incLanes=":271359580_2_0" intLanes=":271359580_1_0 :271359580_c0_0"/>
    <junction id=":27557127_6_0" type="internal" x="806.27" y="351.09" incLanes=":27557127_5_0 64797654#2_0 64797654#2_1" intLanes=":27557127_0_0 :27557127_1_0"/>
    <junction id=":277697625_4_0" type="internal" x="1257.50" y="455.13" incLanes=":277697625_1_0 25485133#0_0" intLanes=":277697625_2_0"/>
    <junction id=":277697625_5_0" type="internal" x="1252.45" y="452.47" incLanes=":277697625_3_0 -25485133#1_0" intLanes=":277697625_0_0"/>
    <junction id=":277697633_7_0" type="internal" x="1231.58" y="400.11" incLanes=":277697633_1_0 5088373#1_1" intLanes=":277697633_3_0 :277697633_4_0 :277697633_5_0 :277697633_6_0 :277697633_c0_0 :277697633_c1_0"/>
    <junction id=":277697633_8_0" type="internal" x="1227.04" y="403.63" incLanes=":277697633_5_0" intLanes=":277697633_1_0 :277697633_4_0 :277697633_c1_0 :277697633_c2_0"/>
    <junction id=":28142772_5_0" type="internal" x="876.67" y="533.92" incLanes=":28142772_2_0" intLanes=":28142772_1_0 :28142772_c0_0"/>
    <junction id=":289047459_5_0" type="internal" x="1313.15" y="626.62" incLanes=":289047459_0_0" intLanes=":289047459_4_0 :289047459_c0_0"/>
    <junction id=":291185143_7_0" type="internal" x="758.23" y="799.31" incLanes=":291185143_3_0" intLanes=":291185143_2_0 :291185143_6_0 :291185143_c0_0 :291185143_c1_0"/>
    <junction id=":291185143_8_0" type="internal" x="753.30" y="796.43" incLanes=":291185143_6_0 38167738#4_1" intLanes=":291185143_1_0 :291185143_2_0 :291185143_3_0 :291185143_4_0 :291185143_c0_0 :291185143_c2_0"/>
    <junction id=":291185412_7_0" type="internal" x="747.36" y="765.96" incLanes=":291185412_3_0" intLanes=":291185412_2_0 :291185412_6_0 :291185412_c0_0 :291185412_c1_0"/>
    <junction id=":291185412_8_0" type="internal" x="742.40" y="763.15" incLanes=":291185412_6_0 38167738#7_1" intLanes=":291185412_1_0 :291185412_2_0 :291185412_3_0 :291185412_4_0 :291185412_c0_0 :291185412_c2_0"/>
    <junction id=":293667015_3_0" type="internal" x="646.47" y="738.55" incLanes=":293667015_0_0" intLanes=":293667015_c0_0"/>
    <junction id=":293695864_7_0" type="internal" x="753.21" y="789.86" incLanes=":293695864_1_0 -38167738#6_1" intLanes=":293695864_3_0 :293695864_4_0 :293695864_5_0 :293695864_6_0 :293695864_c0_0 :293695864_c1_0"/>
    <junction id=":293695864_8_0" type="internal" x="748.35" y="787.54" incLanes=":293695864_5_0" intLanes=":293695864_1_0 :293695864_4_0 :293695864_c1_0 :293695864_c2_0"/>
    <junction id=":293696357_7_0" type="internal" x="671.29" y="992.66" incLanes=":293696357_0_0" intLanes=":293696357_3_0 :293696357_6_0 :293696357_c0_0 :293696357_c2_0"/>
    <junction id=":293696357_8_0" type="internal" x="668.56" y="997.79" incLanes=":293696357_3_0 -7782975#1_1" intLanes=":293696357_0_0 :293696357_1_0 :293696357_5_0 :293696357_6_0 :293696357_c1_0 :293696357_c2_0"/>
    <junction id=":293696530_7_0" type="internal" x="784.75" y="885.25" incLanes=":293696530_1_0 -38167738#3_1" intLanes=":293696530_3_0 :293696530_4_0 :293696530_5_0 :293696530_6_0 :293696530_c0_0 :293696530_c1_0"/>
    <junction id=":293696530_8_0" type="internal" x="779.85" y="882.27" incLanes=":293696530_5_0" intLanes=":293696530_1_0 :293696530_4_0 :293696530_c1_0 :293696530_c2_0"/>
    <junction id=":296893556_4_0" type="internal" x="1214.89" y="509.61" incLanes=":296893556_2_0" intLanes=":296893556_1_0 :296893556_c0_0"/>
    <junction id=":34677659_7_0" type="internal" x="1038.48" y="768.79" incLanes=":34677659_1_0 8034799#3_1" intLanes=":34677659_3_0 :34677659_4_0 :34677659_5_0 :34677659_6_0 :34677659_c0_0 :34677659_c1_0"/>
    <junction id=":34677659_8_0" type="internal" x="1041.21" y="773.25" incLanes=":34677659_5_0" intLanes=":34677659_1_0 :34677659_4_0 :34677659_c1_0 :34677659_c2_0"/>
    <junction id=":34677711_9_0" type="internal" x="1060.37" y="340.56" incLanes=":34677711_1_0 -33070760#1_1" intLanes=":34677711_4_0 :34677711_5_0 :34677711_6_0 :34677711_7_0 :34677711_c0_0 :34677711_c1_0"/>
    <junction id=":34677711_10_0" type="internal" x="1060.68" y="338.53" incLanes=":34677711_2_0 -33070760#1_1 -5088373#0_1" intLanes=":34677711_3_0 :34677711_7_0 :34677711_c0_0 :34677711_c0_0"/>
    <junction id=":34677711_11_0" type="internal" x="1064.74" y="347.46" incLanes=":34677711_6_0" intLanes=":34677711_1_0 :34677711_5_0 :34677711_c1_0 :34677711_c2_0"/>
    <junction id=":34677711_12_0" type="internal" x="1061.34" y="350.76" incLanes=":34677711_8_0 -5088373#0_1 33070760#0_1" intLanes=":34677711_0_0 :34677711_4_0 :34677711_c2_0 :34677711_c2_0"/>
    <junction id=":34677731_9_0" type="internal" x="1211.56" y="391.12" incLanes=":34677731_0_0" intLanes=":34677731_4_0 :34677731_8_0 :34677731_c0_0 :34677731_c2_0"/>
    <junction id=":34677731_10_0" type="internal" x="1215.57" y="398.21" incLanes=":34677731_2_0 -8013387_1 5088373#0_1" intLanes=":34677731_3_0 :34677731_7_0 :34677731_c0_0 :34677731_c0_0"/>
    <junction id=":34677731_11_0" type="internal" x="1204.86" y="397.12" incLanes=":34677731_4_0 -5088373#1_1" intLanes=":34677731_0_0 :34677731_1_0 :34677731_7_0 :34677731_8_0 :34677731_c1_0 :34677731_c2_0"/>
    <junction id=":34677731_12_0" type="internal" x="1201.44" y="395.70" incLanes=":34677731_5_0 -5088373#1_1 -8013387_1" intLanes=":34677731_1_0 :34677731_6_0 :34677731_c1_0 :34677731_c1_0"/>
    <junction id=":36854115_7_0" type="internal" x="717.81" y="679.26" incLanes=":36854115_3_0" intLanes=":36854115_2_0 :36854115_6_0 :36854115_c0_0 :36854115_c1_0"/>
    <junction id=":36854115_8_0" type="internal" x="712.90" y="676.27" incLanes=":36854115_6_0 38167741#1_1" intLanes=":36854115_1_0 :36854115_2_0 :36854115_3_0 :36854115_4_0 :36854115_c0_0 :36854115_c2_0"/>
    <junction id=":378917495_9_0" type="internal" x="792.37" y="361.00" incLanes=":378917495_8_0 33049407#0_1 64797654#3_0 64797654#3_1" intLanes=":378917495_0_0 :378917495_1_0 :378917495_3_0 :378917495_4_0"/>
    <junction id=":43242035_5_0" type="internal" x="869.10" y="462.63" incLanes=":43242035_2_0" intLanes=":43242035_1_0 :43242035_c0_0"/>
    <junction id=":43242043_5_0" type="internal" x="852.21" y="461.65" incLanes=":43242043_2_0" intLanes=":43242043_1_0 :43242043_c0_0"/>
    <junction id=":480440288_9_0" type="internal" x="596.35" y="518.57" incLanes=":480440288_8_0 33049407#4_1 64797654#7_0 64797654#7_1" intLanes=":480440288_0_0 :480440288_1_0 :480440288_3_0 :480440288_4_0"/>
    <junction id=":560140373_5_0" type="internal" x="1206.37" y="638.41" incLanes=":560140373_2_0" intLanes=":560140373_1_0 :560140373_c0_0"/>
    <junction id=":564631546_7_0" type="internal" x="956.53" y="960.76" incLanes=":564631546_0_0" intLanes=":564631546_3_0 :564631546_6_0 :564631546_c0_0 :564631546_c2_0"/>
    <junction id=":564631546_8_0" type="internal" x="958.46" y="966.13" incLanes=":564631546_3_0 -108892340#1_1" intLanes=":564631546_0_0 :564631546_1_0 :564631546_5_0 :564631546_6_0 :564631546_c1_0 :564631546_c2_0"/>
    <junction id=":59824154_9_0" type="internal" x="777.80" y="372.80" incLanes=":59824154_8_0 33049407#1_1 64797654#4_0 64797654#4_1" intLanes=":59824154_0_0 :59824154_1_0 :59824154_3_0 :59824154_4_0"/>
    <junction id=":59824195_9_0" type="internal" x="569.34" y="538.45" incLanes=":59824195_8_0 33049407#5_1 64797654#8_0 64797654#8_1" intLanes=":59824195_0_0 :59824195_1_0 :59824195_3_0 :59824195_4_0"/>
    <junction id=":634580664_4_0" type="internal" x="1071.71" y="505.34" incLanes=":634580664_2_0" intLanes=":634580664_1_0 :634580664_c0_0"/>
    <junction id=":667901708_4_0" type="internal" x="666.87" y="925.10" incLanes=":667901708_1_0 36943296#0_0" intLanes=":667901708_2_0"/>
    <junction id=":667901708_5_0" type="internal" x="663.02" y="918.49" incLanes=":667901708_3_0 -36943296#1_0" intLanes=":667901708_0_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_20_0" type="internal" x="927.04" y="625.54" incLanes=":cluster_104171179_28142770_28298581_28298587_0_0" intLanes=":cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_13_0 :cluster_104171179_28142770_28298581_28298587_19_0 :cluster_104171179_28142770_28298581_28298587_c0_0 :cluster_104171179_28142770_28298581_28298587_c7_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_21_0" type="internal" x="926.40" y="642.38" incLanes=":cluster_104171179_28142770_28298581_28298587_3_0 166445407_1 166445407_2" intLanes=":cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_9_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_18_0 :cluster_104171179_28142770_28298581_28298587_c0_0 :cluster_104171179_28142770_28298581_28298587_c3_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_22_0" type="internal" x="936.50" y="640.20" incLanes=":cluster_104171179_28142770_28298581_28298587_4_0 166445405_2 166445407_1 166445407_2 4314834#3_1" intLanes=":cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_18_0 :cluster_104171179_28142770_28298581_28298587_c0_0 :cluster_104171179_28142770_28298581_28298587_c1_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_23_0" type="internal" x="936.40" y="646.69" incLanes=":cluster_104171179_28142770_28298581_28298587_5_0" intLanes=":cluster_104171179_28142770_28298581_28298587_4_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_18_0 :cluster_104171179_28142770_28298581_28298587_c1_0 :cluster_104171179_28142770_28298581_28298587_c2_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_24_0" type="internal" x="920.03" y="640.24" incLanes=":cluster_104171179_28142770_28298581_28298587_8_0 166445405_1 166445405_2" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_13_0 :cluster_104171179_28142770_28298581_28298587_14_0 :cluster_104171179_28142770_28298581_28298587_15_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_c2_0 :cluster_104171179_28142770_28298581_28298587_c5_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_25_0" type="internal" x="925.61" y="653.17" incLanes=":cluster_104171179_28142770_28298581_28298587_9_0 166445405_1 166445405_2 166445407_1 166445412_2" intLanes=":cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_c2_0 :cluster_104171179_28142770_28298581_28298587_c3_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_26_0" type="internal" x="920.06" y="654.20" incLanes=":cluster_104171179_28142770_28298581_28298587_10_0" intLanes=":cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_9_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_c3_0 :cluster_104171179_28142770_28298581_28298587_c4_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_27_0" type="internal" x="921.60" y="634.99" incLanes=":cluster_104171179_28142770_28298581_28298587_13_0 166445412_1 166445412_2" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_18_0 :cluster_104171179_28142770_28298581_28298587_19_0 :cluster_104171179_28142770_28298581_28298587_c4_0 :cluster_104171179_28142770_28298581_28298587_c7_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_28_0" type="internal" x="910.85" y="638.61" incLanes=":cluster_104171179_28142770_28298581_28298587_14_0 166445405_1 166445412_1 166445412_2 4314834#3_2" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_15_0 :cluster_104171179_28142770_28298581_28298587_c4_0 :cluster_104171179_28142770_28298581_28298587_c5_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_29_0" type="internal" x="909.65" y="632.23" incLanes=":cluster_104171179_28142770_28298581_28298587_15_0" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_14_0 :cluster_104171179_28142770_28298581_28298587_c5_0 :cluster_104171179_28142770_28298581_28298587_c6_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_30_0" type="internal" x="925.81" y="638.42" incLanes=":cluster_104171179_28142770_28298581_28298587_18_0 4314834#3_1 4314834#3_2" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_4_0 :cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_13_0 :cluster_104171179_28142770_28298581_28298587_c1_0 :cluster_104171179_28142770_28298581_28298587_c6_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_31_0" type="internal" x="920.93" y="626.52" incLanes=":cluster_104171179_28142770_28298581_28298587_19_0 166445407_2 166445412_1 4314834#3_1 4314834#3_2" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_13_0 :cluster_104171179_28142770_28298581_28298587_c6_0 :cluster_104171179_28142770_28298581_28298587_c7_0"/>
    <junction id=":cluster_26153648_34043448_11_0" type="internal" x="983.69" y="865.63" incLanes=":cluster_26153648_34043448_3_0" intLanes=":cluster_26153648_34043448_2_0 :cluster_26153648_34043448_9_0 :cluster_26153648_34043448_c0_0 :cluster_26153648_34043448_c1_0"/>
    <junction id=":cluster_26153648_34043448_12_0" type="internal" x="973.75" y="868.12" incLanes=":cluster_26153648_34043448_6_0 -4304448#1_1 23204862_1 23204862_2" intLanes=":cluster_26153648_34043448_1_0 :cluster_26153648_34043448_7_0 :cluster_26153648_34043448_7_1 :cluster_26153648_34043448_c1_0 :cluster_26153648_34043448_c2_0"/>
    <junction id=":cluster_26153648_34043448_13_0" type="internal" x="975.44" y="863.12" incLanes=":cluster_26153648_34043448_9_0 4314834#0_1 4314834#0_2" intLanes=":cluster_26153648_34043448_1_0 :cluster_26153648_34043448_2_0 :cluster_26153648_34043448_3_0 :cluster_26153648_34043448_4_0 :cluster_26153648_34043448_4_1 :cluster_26153648_34043448_c0_0 :cluster_26153648_34043448_c3_0"/>
    <junction id=":cluster_26153648_34043448_14_0" type="internal" x="976.02" y="858.61" incLanes=":cluster_26153648_34043448_10_0 -4304448#1_1 4314834#0_1 4314834#0_2" intLanes=":cluster_26153648_34043448_0_0 :cluster_26153648_34043448_4_0 :cluster_26153648_34043448_4_1 :cluster_26153648_34043448_c3_0 :cluster_26153648_34043448_c4_0"/>
    <junction id=":cluster_26153656_34673725_18_0" type="internal" x="1047.97" y="618.18" incLanes=":cluster_26153656_34673725_4_0" intLanes=":cluster_26153656_34673725_3_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_16_0 :cluster_26153656_34673725_c0_0 :cluster_26153656_34673725_c1_0"/>
    <junction id=":cluster_26153656_34673725_19_0" type="internal" x="1045.89" y="629.14" incLanes=":cluster_26153656_34673725_7_0 30425847#0_1 30425847#0_2" intLanes=":cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0 :cluster_26153656_34673725_12_0 :cluster_26153656_34673725_13_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_14_1 :cluster_26153656_34673725_c1_0 :cluster_26153656_34673725_c3_0"/>
    <junction id=":cluster_26153656_34673725_20_0" type="internal" x="1049.36" y="628.75" incLanes=":cluster_26153656_34673725_8_0 25363135#2_1 30425847#0_1 30425847#0_2 8034799#6_1" intLanes=":cluster_26153656_34673725_2_0 :cluster_26153656_34673725_9_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_14_1 :cluster_26153656_34673725_c1_0 :cluster_26153656_34673725_c2_0"/>
    <junction id=":cluster_26153656_34673725_21_0" type="internal" x="1041.70" y="635.66" incLanes=":cluster_26153656_34673725_13_0" intLanes=":cluster_26153656_34673725_1_0 :cluster_26153656_34673725_7_0 :cluster_26153656_34673725_12_0 :cluster_26153656_34673725_c3_0 :cluster_26153656_34673725_c4_0"/>
    <junction id=":cluster_26153656_34673725_22_0" type="internal" x="1043.71" y="624.64" incLanes=":cluster_26153656_34673725_16_0 23209601#2_1 23209601#2_2" intLanes=":cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_3_0 :cluster_26153656_34673725_4_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0 :cluster_26153656_34673725_c0_0 :cluster_26153656_34673725_c4_0"/>
    <junction id=":cluster_26153656_34673725_23_0" type="internal" x="1039.87" y="624.80" incLanes=":cluster_26153656_34673725_17_0 23209601#2_1 23209601#2_2 25363135#2_1 8034799#6_1" intLanes=":cluster_26153656_34673725_0_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_11_0 :cluster_26153656_34673725_c4_0 :cluster_26153656_34673725_c5_0"/>
    <junction id=":cluster_269964112_269964114_18_0" type="internal" x="725.88" y="703.08" incLanes=":cluster_269964112_269964114_0_0" intLanes=":cluster_269964112_269964114_6_0 :cluster_269964112_269964114_12_0 :cluster_269964112_269964114_17_0 :cluster_269964112_269964114_c0_0 :cluster_269964112_269964114_c5_0"/>
    <junction id=":cluster_269964112_269964114_19_0" type="internal" x="727.74" y="715.14" incLanes=":cluster_269964112_269964114_3_0 61734682#1_1 61734682#1_2" intLanes=":cluster_269964112_269964114_6_0 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_8_0 :cluster_269964112_269964114_9_0 :cluster_269964112_269964114_10_0 :cluster_269964112_269964114_10_1 :cluster_269964112_269964114_15_0 :cluster_269964112_269964114_16_0 :cluster_269964112_269964114_c0_0 :cluster_269964112_269964114_c2_0"/>
    <junction id=":cluster_269964112_269964114_20_0" type="internal" x="731.74" y="713.22" incLanes=":cluster_269964112_269964114_4_0 -38167741#1_1 38167738#8_1 61734682#1_1 61734682#1_2" intLanes=":cluster_269964112_269964114_5_0 :cluster_269964112_269964114_10_0 :cluster_269964112_269964114_10_1 :cluster_269964112_269964114_16_0 :cluster_269964112_269964114_c0_0 :cluster_269964112_269964114_c1_0"/>
    <junction id=":cluster_269964112_269964114_21_0" type="internal" x="726.16" y="722.80" incLanes=":cluster_269964112_269964114_9_0" intLanes=":cluster_269964112_269964114_3_0 :cluster_269964112_269964114_8_0 :cluster_269964112_269964114_15_0 :cluster_269964112_269964114_c2_0 :cluster_269964112_269964114_c3_0"/>
    <junction id=":cluster_269964112_269964114_22_0" type="internal" x="724.25" y="710.91" incLanes=":cluster_269964112_269964114_12_0 23207363#0_1 23207363#0_2" intLanes=":cluster_269964112_269964114_0_0 :cluster_269964112_269964114_1_0 :cluster_269964112_269964114_1_1 :cluster_269964112_269964114_6_0 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_15_0 :cluster_269964112_269964114_16_0 :cluster_269964112_269964114_17_0 :cluster_269964112_269964114_c3_0 :cluster_269964112_269964114_c5_0"/>
    <junction id=":cluster_269964112_269964114_23_0" type="internal" x="720.18" y="712.88" incLanes=":cluster_269964112_269964114_13_0 -38167741#1_1 23207363#0_1 23207363#0_2 38167738#8_1" intLanes=":cluster_269964112_269964114_1_0 :cluster_269964112_269964114_1_1 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_14_0 :cluster_269964112_269964114_c3_0 :cluster_269964112_269964114_c4_0"/>
    <junction id=":cluster_339975567_43242046_16_0" type="internal" x="668.78" y="530.97" incLanes=":cluster_339975567_43242046_4_0" intLanes=":cluster_339975567_43242046_3_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_14_0 :cluster_339975567_43242046_c0_0 :cluster_339975567_43242046_c1_0"/>
    <junction id=":cluster_339975567_43242046_17_0" type="internal" x="665.52" y="531.35" incLanes=":cluster_339975567_43242046_6_0 -38167741#5_1" intLanes=":cluster_339975567_43242046_1_0 :cluster_339975567_43242046_2_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_10_0 :cluster_339975567_43242046_11_0 :cluster_339975567_43242046_12_0 :cluster_339975567_43242046_13_0 :cluster_339975567_43242046_c1_0 :cluster_339975567_43242046_c2_0"/>
    <junction id=":cluster_339975567_43242046_18_0" type="internal" x="667.41" y="534.75" incLanes=":cluster_339975567_43242046_7_0 -38167741#5_1 30738461_0 5724307_1" intLanes=":cluster_339975567_43242046_2_0 :cluster_339975567_43242046_8_0 :cluster_339975567_43242046_13_0 :cluster_339975567_43242046_c1_0 :cluster_339975567_43242046_c1_0"/>
    <junction id=":cluster_339975567_43242046_19_0" type="internal" x="659.72" y="526.01" incLanes=":cluster_339975567_43242046_12_0" intLanes=":cluster_339975567_43242046_1_0 :cluster_339975567_43242046_6_0 :cluster_339975567_43242046_11_0 :cluster_339975567_43242046_c2_0 :cluster_339975567_43242046_c3_0"/>
    <junction id=":cluster_339975567_43242046_20_0" type="internal" x="662.19" y="525.34" incLanes=":cluster_339975567_43242046_14_0 38167741#3_1 :cluster_339975567_43242046_6_0" intLanes=":cluster_339975567_43242046_17_0 :cluster_339975567_43242046_1_0 :cluster_339975567_43242046_2_0 :cluster_339975567_43242046_3_0 :cluster_339975567_43242046_4_0 :cluster_339975567_43242046_5_0 :cluster_339975567_43242046_6_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_10_0 :cluster_339975567_43242046_c0_0 :cluster_339975567_43242046_c3_0"/>
    <junction id=":cluster_339975567_43242046_21_0" type="internal" x="661.92" y="523.66" incLanes=":cluster_339975567_43242046_15_0 30738461_0 38167741#3_1 5724307_1" intLanes=":cluster_339975567_43242046_0_0 :cluster_339975567_43242046_5_0 :cluster_339975567_43242046_10_0 :cluster_339975567_43242046_c3_0 :cluster_339975567_43242046_c3_0"/>

    <connection from="-103268088#0" to="-26384298" fromLane="0" toLane="0" via=":1192507866_0_0" dir="s" state="M"/>
    <connection from="-103268088#1" to="121069898#0" fromLane="0" toLane="0" via=":1356135515_3_0" dir="l" state="M"/>
    <connection from="-103268088#1" to="-103268088#0" fromLane="0" toLane="0" via=":1356135515_4_0" dir="s" state="="/>
    <connection from="-103268088#1" to="103268088#1" fromLane="0" toLane="0" via=":1356135515_5_0" dir="T" state="="/>
    <connection from="-108892340#0" to="-7782975#4" fromLane="1" toLane="1" via=":53251264_0_0" dir="l" state="M"/>
    <connection from="-108892340#1" to="44419041" fromLane="1" toLane="0" via=":564631546_0_0" dir="l" state="m"/>
    <connection from="-108892340#1" to="-108892340#0" fromLane="1" toLane="1" via=":564631546_1_0" dir="s" state="M"/>
    <connection from="-121068763" to="121068763" fromLane="0" toLane="0" via=":1356130767_0_0" dir="T" state="M"/>
    <connection from="-121068764" to="166445412" fromLane="0" toLane="1" via=":1356130728_3_0" dir="l" state="m"/>
    <connection from="-121068764" to="121068764" fromLane="0" toLane="0" via=":1356130728_4_0" dir="T" state="m"/>
    <connection from="-121069898#0" to="-103268088#0" fromLane="0" toLane="0" via=":1356135515_0_0" dir="l" state="M"/>
    <connection from="-121069898#0" to="103268088#1" fromLane="0" toLane="0" via=":1356135515_1_0" dir="r" state="="/>
    <connection from="-121069898#0" to="121069898#0" fromLane="0" toLane="0" via=":1356135515_2_0" dir="T" state="="/>
    <connection from="-121069898#1" to="-121069898#0" fromLane="0" toLane="0" via=":1356135516_0_0" dir="s" state="M"/>
    <connection from="-121069898#1" to="121069898#1" fromLane="0" toLane="0" via=":1356135516_1_0" dir="T" state="m"/>
    <connection from="-122351619" to="-8034799#4" fromLane="0" toLane="1" via=":1367507447_4_0" dir="l" state="m"/>
    <connection from="-122351619" to="8034799#5" fromLane="0" toLane="1" via=":1367507447_5_0" dir="r" state="m"/>
    <connection from="-122351619" to="122351619" fromLane="0" toLane="0" via=":1367507447_6_0" dir="T" state="m"/>
    <connection from="-129014453" to="-38167738#6" fromLane="0" toLane="1" via=":1424274807_2_0" dir="l" state="m"/>
    <connection from="-129014453" to="38167738#7" fromLane="0" toLane="1" via=":1424274807_3_0" dir="r" state="m"/>
    <connection from="-129014453" to="129014453" fromLane="0" toLane="0" via=":1424274807_4_0" dir="T" state="m"/>
    <connection from="-134220300" to="-8034799#1" fromLane="0" toLane="1" via=":1476473559_4_0" dir="l" state="m"/>
    <connection from="-134220300" to="8034799#2" fromLane="0" toLane="1" via=":1476473559_5_0" dir="r" state="m"/>
    <connection from="-134220300" to="134220300" fromLane="0" toLane="0" via=":1476473559_6_0" dir="T" state="m"/>
    <connection from="-134220302" to="-8034799#0" fromLane="0" toLane="1" via=":1476473564_4_0" dir="l" state="m"/>
    <connection from="-134220302" to="8034799#1" fromLane="0" toLane="1" via=":1476473564_5_0" dir="r" state="m"/>
    <connection from="-134220302" to="134220302" fromLane="0" toLane="0" via=":1476473564_6_0" dir="T" state="m"/>
    <connection from="-136492644" to="136492644" fromLane="0" toLane="0" via=":1497216952_0_0" dir="T" state="M"/>
    <connection from="-159243113" to="5229164#1" fromLane="1" toLane="1" via=":34814866_12_0" dir="l" state="="/>
    <connection from="-159243113" to="-165574143" fromLane="1" toLane="1" via=":34814866_13_0" dir="s" state="="/>
    <connection from="-159243113" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_14_0" dir="r" state="="/>
    <connection from="-159243113" to="159243113" fromLane="1" toLane="1" via=":34814866_15_0" dir="T" state="="/>
    <connection from="-165574143" to="33049407#3" fromLane="1" toLane="1" via=":1771199559_12_0" dir="l" state="m"/>
    <connection from="-165574143" to="64797654#6" fromLane="1" toLane="0" via=":1771199559_13_0" dir="L" state="m"/>
    <connection from="-165574143" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_14_0" dir="r" state="m"/>
    <connection from="-165574143" to="165574143" fromLane="1" toLane="1" via=":1771199559_15_0" dir="T" state="m"/>
    <connection from="-206498911#0" to="8034799#0" fromLane="1" toLane="1" via=":34677652_3_0" dir="l" state="="/>
    <connection from="-206498911#0" to="-4304448#1" fromLane="1" toLane="1" via=":34677652_4_0" dir="s" state="="/>
    <connection from="-206498911#0" to="206498911#0" fromLane="1" toLane="1" via=":34677652_5_0" dir="T" state="="/>
    <connection from="-206498911#1" to="-206498911#0" fromLane="1" toLane="1" via=":247378385_0_0" dir="s" state="m"/>
    <connection from="-206498911#1" to="-22959383" fromLane="1" toLane="1" via=":247378385_1_0" dir="r" state="m"/>
    <connection from="-206498911#1" to="206498911#1" fromLane="1" toLane="1" via=":247378385_2_0" dir="T" state="m"/>
    <connection from="-206498911#2" to="-103268088#1" fromLane="1" toLane="0" via=":260700546_0_0" dir="l" state="m"/>
    <connection from="-206498911#2" to="-206498911#1" fromLane="1" toLane="1" via=":260700546_1_0" dir="s" state="M"/>
    <connection from="-206498911#3" to="-206498911#2" fromLane="1" toLane="1" via=":1356135514_0_0" dir="s" state="M"/>
    <connection from="-22959383" to="22959383" fromLane="1" toLane="1" via=":1757034233_0_0" dir="T" state="M"/>
    <connection from="-24038534#0" to="8034799#4" fromLane="0" toLane="1" via=":34677659_2_0" dir="l" state="m"/>
    <connection from="-24038534#0" to="-8034799#3" fromLane="0" toLane="1" via=":34677659_3_0" dir="r" state="m"/>
    <connection from="-24038534#0" to="24038534#0" fromLane="0" toLane="0" via=":34677659_4_0" dir="T" state="m"/>
    <connection from="-24038534#1" to="-24038534#0" fromLane="0" toLane="0" via=":260700545_0_0" dir="s" state="M"/>
    <connection from="-24038534#1" to="26384298" fromLane="0" toLane="0" via=":260700545_1_0" dir="r" state="="/>
    <connection from="-24038534#1" to="24038534#1" fromLane="0" toLane="0" via=":260700545_2_0" dir="T" state="="/>
    <connection from="-24396404" to="33070760#3" fromLane="0" toLane="1" via=":264778809_4_0" dir="l" state="m"/>
    <connection from="-24396404" to="-33070760#2" fromLane="0" toLane="1" via=":264778809_5_0" dir="r" state="m"/>
    <connection from="-24396404" to="24396404" fromLane="0" toLane="0" via=":264778809_6_0" dir="T" state="m"/>
    <connection from="-25068137" to="25068137" fromLane="1" toLane="1" via=":269964108_0_0" dir="T" state="M"/>
    <connection from="-25068700" to="25068700" fromLane="1" toLane="1" via=":247378375_0_0" dir="T" state="M"/>
    <connection from="-25363135#0" to="7745716#0" fromLane="1" toLane="1" via=":35651461_3_0" dir="l" state="="/>
    <connection from="-25363135#0" to="-33070760#3" fromLane="1" toLane="1" via=":35651461_4_0" dir="s" state="M"/>
    <connection from="-25363135#0" to="25363135#0" fromLane="1" toLane="1" via=":35651461_5_0" dir="T" state="="/>
    <connection from="-25363135#1" to="-25363135#0" fromLane="1" toLane="1" via=":276419026_2_0" dir="s" state="M"/>
    <connection from="-25363135#1" to="25363135#1" fromLane="1" toLane="1" via=":276419026_3_0" dir="T" state="="/>
    <connection from="-25363135#2" to="-25363135#1" fromLane="1" toLane="1" via=":1356130757_1_0" dir="s" state="M"/>
    <connection from="-25485133#0" to="50005239#0" fromLane="0" toLane="0" via=":277697623_0_0" dir="l" state="M"/>
    <connection from="-25485133#0" to="-25485133#2" fromLane="0" toLane="0" via=":277697623_1_0" dir="s" state="="/>
    <connection from="-25485133#0" to="25485133#0" fromLane="0" toLane="0" via=":277697623_2_0" dir="T" state="="/>
    <connection from="-25485133#1" to="-25485133#0" fromLane="0" toLane="0" via=":277697625_0_0" dir="s" state="M"/>
    <connection from="-25485133#1" to="25485133#1" fromLane="0" toLane="0" via=":277697625_1_0" dir="T" state="m"/>
    <connection from="-25485133#2" to="-25485133#1" fromLane="0" toLane="0" via=":277697630_2_0" dir="s" state="M"/>
    <connection from="-25485133#2" to="25485133#2" fromLane="0" toLane="0" via=":277697630_3_0" dir="T" state="m"/>
    <connection from="-26384237#0" to="23209601#2" fromLane="0" toLane="1" via=":289047459_3_0" dir="l" state="m"/>
    <connection from="-26384237#0" to="26384237#0" fromLane="0" toLane="0" via=":289047459_4_0" dir="T" state="m"/>
    <connection from="-26384237#1" to="-26384237#2" fromLane="0" toLane="0" via=":289047549_0_0" dir="l" state="M"/>
    <connection from="-26384237#1" to="-26384237#0" fromLane="0" toLane="0" via=":289047549_1_0" dir="s" state="="/>
    <connection from="-26384237#1" to="26384237#1" fromLane="0" toLane="0" via=":289047549_2_0" dir="T" state="="/>
    <connection from="-26384237#2" to="-26384237#1" fromLane="0" toLane="0" via=":806390749_0_0" dir="s" state="M"/>
    <connection from="-26384275#0" to="7745716#6" fromLane="0" toLane="1" via=":289047648_0_0" dir="l" state="m"/>
    <connection from="-26384275#0" to="26384275#0" fromLane="0" toLane="0" via=":289047648_1_0" dir="T" state="m"/>
    <connection from="-26384275#1" to="-26384275#0" fromLane="0" toLane="0" via=":1894312954_2_0" dir="s" state="M"/>
    <connection from="-26384275#1" to="26384275#1" fromLane="0" toLane="0" via=":1894312954_3_0" dir="T" state="m"/>
    <connection from="-26384275#2" to="-26384275#1" fromLane="0" toLane="0" via=":853135516_2_0" dir="s" state="M"/>
    <connection from="-26384275#2" to="26384275#2" fromLane="0" toLane="0" via=":853135516_3_0" dir="T" state="m"/>
    <connection from="-26384298" to="24038534#1" fromLane="0" toLane="0" via=":260700545_3_0" dir="l" state="M"/>
    <connection from="-26384298" to="-24038534#0" fromLane="0" toLane="0" via=":260700545_4_0" dir="r" state="="/>
    <connection from="-26384298" to="26384298" fromLane="0" toLane="0" via=":260700545_5_0" dir="T" state="="/>
    <connection from="-26562389#0" to="-7782975#3" fromLane="0" toLane="1" via=":26189950_0_0" dir="l" state="m"/>
    <connection from="-26562389#0" to="7782975#4" fromLane="0" toLane="1" via=":26189950_1_0" dir="r" state="m"/>
    <connection from="-26562389#0" to="26562389#0" fromLane="0" toLane="0" via=":26189950_2_0" dir="T" state="m"/>
    <connection from="-26562389#1" to="37601918" fromLane="0" toLane="0" via=":440765481_0_0" dir="l" state="M"/>
    <connection from="-26562389#1" to="-26562389#0" fromLane="0" toLane="0" via=":440765481_1_0" dir="s" state="="/>
    <connection from="-26562389#1" to="26562389#1" fromLane="0" toLane="0" via=":440765481_2_0" dir="T" state="="/>
    <connection from="-26562389#2" to="-26562389#1" fromLane="0" toLane="0" via=":1424270251_0_0" dir="s" state="M"/>
    <connection from="-26562389#2" to="26562389#2" fromLane="0" toLane="0" via=":1424270251_1_0" dir="T" state="m"/>
    <connection from="-26562389#3" to="26562391#0" fromLane="0" toLane="0" via=":291185195_0_0" dir="l" state="M"/>
    <connection from="-26562389#3" to="-26562389#2" fromLane="0" toLane="0" via=":291185195_1_0" dir="s" state="="/>
    <connection from="-26562389#3" to="26562389#3" fromLane="0" toLane="0" via=":291185195_2_0" dir="T" state="="/>
    <connection from="-26562389#4" to="26562396" fromLane="0" toLane="0" via=":291185192_6_0" dir="l" state="M"/>
    <connection from="-26562389#4" to="-26562389#3" fromLane="0" toLane="0" via=":291185192_7_0" dir="s" state="="/>
    <connection from="-26562389#4" to="26562389#4" fromLane="0" toLane="0" via=":291185192_8_0" dir="T" state="="/>
    <connection from="-26562389#5" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_3_0" dir="s" state="M"/>
    <connection from="-26562389#5" to="26562404#0" fromLane="0" toLane="0" via=":291185409_4_0" dir="r" state="="/>
    <connection from="-26562389#5" to="26562389#5" fromLane="0" toLane="0" via=":291185409_5_0" dir="T" state="="/>
    <connection from="-26562391#0" to="-26562389#2" fromLane="0" toLane="0" via=":291185195_6_0" dir="l" state="M"/>
    <connection from="-26562391#0" to="26562389#3" fromLane="0" toLane="0" via=":291185195_7_0" dir="r" state="="/>
    <connection from="-26562391#0" to="26562391#0" fromLane="0" toLane="0" via=":291185195_8_0" dir="T" state="="/>
    <connection from="-26562391#1" to="-26562391#0" fromLane="0" toLane="0" via=":291185194_6_0" dir="s" state="M"/>
    <connection from="-26562391#1" to="-26562396" fromLane="0" toLane="0" via=":291185194_7_0" dir="r" state="="/>
    <connection from="-26562391#1" to="26562391#1" fromLane="0" toLane="0" via=":291185194_8_0" dir="T" state="="/>
    <connection from="-26562396" to="-26562389#3" fromLane="0" toLane="0" via=":291185192_3_0" dir="l" state="M"/>
    <connection from="-26562396" to="26562389#4" fromLane="0" toLane="0" via=":291185192_4_0" dir="r" state="="/>
    <connection from="-26562396" to="26562396" fromLane="0" toLane="0" via=":291185192_5_0" dir="T" state="="/>
    <connection from="-26562404#0" to="26562389#5" fromLane="0" toLane="0" via=":291185409_6_0" dir="l" state="M"/>
    <connection from="-26562404#0" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_7_0" dir="r" state="="/>
    <connection from="-26562404#0" to="26562404#0" fromLane="0" toLane="0" via=":291185409_8_0" dir="T" state="="/>
    <connection from="-26562404#1" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_3_0" dir="s" state="M"/>
    <connection from="-26562404#1" to="-37752125#1" fromLane="0" toLane="0" via=":442839527_4_0" dir="r" state="="/>
    <connection from="-26562404#1" to="26562404#1" fromLane="0" toLane="0" via=":442839527_5_0" dir="T" state="="/>
    <connection from="-26562404#2" to="-26562404#1" fromLane="0" toLane="0" via=":442839529_3_0" dir="s" state="M"/>
    <connection from="-26562404#2" to="37752125#0" fromLane="0" toLane="0" via=":442839529_4_0" dir="r" state="="/>
    <connection from="-26562404#2" to="26562404#2" fromLane="0" toLane="0" via=":442839529_5_0" dir="T" state="="/>
    <connection from="-26775981#0" to="-38167738#5" fromLane="0" toLane="1" via=":293695864_2_0" dir="l" state="m"/>
    <connection from="-26775981#0" to="38167738#6" fromLane="0" toLane="1" via=":293695864_3_0" dir="r" state="m"/>
    <connection from="-26775981#0" to="26775981#0" fromLane="0" toLane="0" via=":293695864_4_0" dir="T" state="m"/>
    <connection from="-26775981#1" to="26775984" fromLane="0" toLane="0" via=":293696006_6_0" dir="l" state="M"/>
    <connection from="-26775981#1" to="-26775981#0" fromLane="0" toLane="0" via=":293696006_7_0" dir="s" state="="/>
    <connection from="-26775981#1" to="26775981#1" fromLane="0" toLane="0" via=":293696006_8_0" dir="T" state="="/>
    <connection from="-26775981#2" to="-36943301" fromLane="0" toLane="0" via=":429587899_6_0" dir="l" state="M"/>
    <connection from="-26775981#2" to="-26775981#1" fromLane="0" toLane="0" via=":429587899_7_0" dir="s" state="="/>
    <connection from="-26775981#2" to="26775981#2" fromLane="0" toLane="0" via=":429587899_8_0" dir="T" state="="/>
    <connection from="-26775981#3" to="26776014#0" fromLane="0" toLane="0" via=":293696234_6_0" dir="l" state="M"/>
    <connection from="-26775981#3" to="-26775981#2" fromLane="0" toLane="0" via=":293696234_7_0" dir="s" state="="/>
    <connection from="-26775981#3" to="26775981#3" fromLane="0" toLane="0" via=":293696234_8_0" dir="T" state="="/>
    <connection from="-26775984" to="-26775981#0" fromLane="0" toLane="0" via=":293696006_3_0" dir="l" state="M"/>
    <connection from="-26775984" to="26775981#1" fromLane="0" toLane="0" via=":293696006_4_0" dir="r" state="="/>
    <connection from="-26775984" to="26775984" fromLane="0" toLane="0" via=":293696006_5_0" dir="T" state="="/>
    <connection from="-26776014#0" to="-26775981#2" fromLane="0" toLane="0" via=":293696234_3_0" dir="l" state="M"/>
    <connection from="-26776014#0" to="26775981#3" fromLane="0" toLane="0" via=":293696234_4_0" dir="r" state="="/>
    <connection from="-26776014#0" to="26776014#0" fromLane="0" toLane="0" via=":293696234_5_0" dir="T" state="="/>
    <connection from="-26776014#1" to="36943296#0" fromLane="0" toLane="0" via=":293696352_3_0" dir="l" state="M"/>
    <connection from="-26776014#1" to="-26776014#0" fromLane="0" toLane="0" via=":293696352_4_0" dir="r" state="="/>
    <connection from="-26776014#1" to="26776014#1" fromLane="0" toLane="0" via=":293696352_5_0" dir="T" state="="/>
    <connection from="-26776014#2" to="-26776014#1" fromLane="0" toLane="0" via=":293696354_3_0" dir="l" state="M"/>
    <connection from="-26776014#2" to="-31288488" fromLane="0" toLane="0" via=":293696354_4_0" dir="s" state="="/>
    <connection from="-26776014#2" to="26776014#2" fromLane="0" toLane="0" via=":293696354_5_0" dir="T" state="="/>
    <connection from="-26776014#3" to="-26776014#2" fromLane="0" toLane="0" via=":293696356_0_0" dir="r" state="M"/>
    <connection from="-26776014#3" to="26776014#3" fromLane="0" toLane="0" via=":293696356_1_0" dir="T" state="="/>
    <connection from="-26776014#4" to="36943288#0" fromLane="0" toLane="0" via=":429587898_3_0" dir="l" state="M"/>
    <connection from="-26776014#4" to="-26776014#3" fromLane="0" toLane="0" via=":429587898_4_0" dir="s" state="="/>
    <connection from="-26776014#4" to="26776014#4" fromLane="0" toLane="0" via=":429587898_5_0" dir="T" state="="/>
    <connection from="-26776026#0" to="-38167738#2" fromLane="0" toLane="1" via=":293696530_2_0" dir="l" state="m"/>
    <connection from="-26776026#0" to="38167738#3" fromLane="0" toLane="1" via=":293696530_3_0" dir="r" state="m"/>
    <connection from="-26776026#0" to="26776026#0" fromLane="0" toLane="0" via=":293696530_4_0" dir="T" state="m"/>
    <connection from="-26776026#1" to="-26776026#0" fromLane="0" toLane="0" via=":293696558_3_0" dir="s" state="M"/>
    <connection from="-26776026#1" to="26776032" fromLane="0" toLane="0" via=":293696558_4_0" dir="r" state="="/>
    <connection from="-26776026#1" to="26776026#1" fromLane="0" toLane="0" via=":293696558_5_0" dir="T" state="="/>
    <connection from="-26776032" to="26776026#1" fromLane="0" toLane="0" via=":293696558_6_0" dir="l" state="M"/>
    <connection from="-26776032" to="-26776026#0" fromLane="0" toLane="0" via=":293696558_7_0" dir="r" state="="/>
    <connection from="-26776032" to="26776032" fromLane="0" toLane="0" via=":293696558_8_0" dir="T" state="="/>
    <connection from="-27059094" to="7745716#1" fromLane="0" toLane="1" via=":634580664_0_0" dir="l" state="m"/>
    <connection from="-27059094" to="27059094" fromLane="0" toLane="0" via=":634580664_1_0" dir="T" state="m"/>
    <connection from="-27059110#0" to="7745716#3" fromLane="0" toLane="1" via=":270703391_0_0" dir="r" state="m"/>
    <connection from="-27059110#0" to="27059110#0" fromLane="0" toLane="0" via=":270703391_1_0" dir="T" state="m"/>
    <connection from="-27059110#1" to="-27059110#0" fromLane="0" toLane="0" via=":467106195_2_0" dir="s" state="M"/>
    <connection from="-27059110#1" to="27059110#1" fromLane="0" toLane="0" via=":467106195_3_0" dir="T" state="m"/>
    <connection from="-30738461" to="30738461" fromLane="0" toLane="0" via=":339975562_0_0" dir="T" state="M"/>
    <connection from="-31288488" to="31288488" fromLane="0" toLane="0" via=":348042902_0_0" dir="T" state="M"/>
    <connection from="-33049407#0" to="33049438#0" fromLane="1" toLane="1" via=":27557127_3_0" dir="l" state="M"/>
    <connection from="-33049407#0" to="64797654#3" fromLane="1" toLane="1" via=":27557127_4_0" dir="T" state="M"/>
    <connection from="-33049407#0" to="33049407#0" fromLane="1" toLane="1" via=":27557127_5_0" dir="T" state="m"/>
    <connection from="-33049407#1" to="-33049407#0" fromLane="1" toLane="1" via=":378917495_6_0" dir="s" state="M"/>
    <connection from="-33049407#1" to="64797654#4" fromLane="1" toLane="1" via=":378917495_7_0" dir="T" state="m"/>
    <connection from="-33049407#1" to="33049407#1" fromLane="1" toLane="1" via=":378917495_8_0" dir="T" state="m"/>
    <connection from="-33049407#2" to="-33049407#1" fromLane="1" toLane="1" via=":59824154_6_0" dir="s" state="M"/>
    <connection from="-33049407#2" to="64797654#5" fromLane="1" toLane="1" via=":59824154_7_0" dir="T" state="m"/>
    <connection from="-33049407#2" to="33049407#2" fromLane="1" toLane="1" via=":59824154_8_0" dir="T" state="m"/>
    <connection from="-33049407#3" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_8_0" dir="s" state="M"/>
    <connection from="-33049407#3" to="165574143" fromLane="1" toLane="1" via=":1771199559_9_0" dir="r" state="m"/>
    <connection from="-33049407#3" to="64797654#6" fromLane="1" toLane="1" via=":1771199559_10_0" dir="T" state="m"/>
    <connection from="-33049407#3" to="33049407#3" fromLane="1" toLane="1" via=":1771199559_11_0" dir="T" state="m"/>
    <connection from="-33049407#4" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_13_0" dir="l" state="m"/>
    <connection from="-33049407#4" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_14_0" dir="s" state="M"/>
    <connection from="-33049407#4" to="64797654#7" fromLane="1" toLane="1" via=":269964113_15_0" dir="T" state="m"/>
    <connection from="-33049407#4" to="33049407#4" fromLane="1" toLane="1" via=":269964113_16_0" dir="T" state="m"/>
    <connection from="-33049407#5" to="-33049407#4" fromLane="1" toLane="1" via=":480440288_6_0" dir="s" state="M"/>
    <connection from="-33049407#5" to="64797654#8" fromLane="1" toLane="1" via=":480440288_7_0" dir="T" state="m"/>
    <connection from="-33049407#5" to="33049407#5" fromLane="1" toLane="1" via=":480440288_8_0" dir="T" state="m"/>
    <connection from="-33049407#6" to="-33049407#5" fromLane="1" toLane="1" via=":59824195_6_0" dir="s" state="M"/>
    <connection from="-33049407#6" to="64797654#9" fromLane="1" toLane="1" via=":59824195_7_0" dir="T" state="m"/>
    <connection from="-33049407#6" to="33049407#6" fromLane="1" toLane="1" via=":59824195_8_0" dir="T" state="m"/>
    <connection from="-33049407#7" to="-33049407#6" fromLane="1" toLane="1" via=":266777507_6_0" dir="s" state="M"/>
    <connection from="-33049407#7" to="64797654#10" fromLane="1" toLane="1" via=":266777507_7_0" dir="T" state="m"/>
    <connection from="-33049407#7" to="33049407#7" fromLane="1" toLane="1" via=":266777507_8_0" dir="T" state="m"/>
    <connection from="-33070760#0" to="33070760#0" fromLane="1" toLane="1" via=":26154191_0_0" dir="T" state="M"/>
    <connection from="-33070760#1" to="5088373#0" fromLane="1" toLane="1" via=":34677711_6_0" dir="l" state="m"/>
    <connection from="-33070760#1" to="-33070760#0" fromLane="1" toLane="1" via=":34677711_7_0" dir="s" state="M"/>
    <connection from="-33070760#1" to="33070760#1" fromLane="1" toLane="1" via=":34677711_8_0" dir="T" state="m"/>
    <connection from="-33070760#2" to="-33070760#1" fromLane="1" toLane="1" via=":43242031_3_0" dir="s" state="M"/>
    <connection from="-33070760#2" to="5724308#0" fromLane="1" toLane="1" via=":43242031_4_0" dir="r" state="="/>
    <connection from="-33070760#2" to="33070760#2" fromLane="1" toLane="1" via=":43242031_5_0" dir="T" state="="/>
    <connection from="-33070760#3" to="-33070760#2" fromLane="1" toLane="1" via=":264778809_2_0" dir="s" state="M"/>
    <connection from="-33070760#3" to="24396404" fromLane="1" toLane="0" via=":264778809_3_0" dir="r" state="m"/>
    <connection from="-36943288#0" to="-26776014#3" fromLane="0" toLane="0" via=":429587898_0_0" dir="l" state="M"/>
    <connection from="-36943288#0" to="26776014#4" fromLane="0" toLane="0" via=":429587898_1_0" dir="r" state="="/>
    <connection from="-36943288#0" to="36943288#0" fromLane="0" toLane="0" via=":429587898_2_0" dir="T" state="="/>
    <connection from="-36943288#1" to="-36943288#0" fromLane="0" toLane="0" via=":667901703_0_0" dir="s" state="M"/>
    <connection from="-36943288#1" to="36943288#1" fromLane="0" toLane="0" via=":667901703_1_0" dir="T" state="m"/>
    <connection from="-36943292#0" to="36943292#0" fromLane="0" toLane="0" via=":429587907_0_0" dir="T" state="M"/>
    <connection from="-36943292#1" to="-36943288#1" fromLane="0" toLane="0" via=":429587900_6_0" dir="l" state="M"/>
    <connection from="-36943292#1" to="-36943292#0" fromLane="0" toLane="0" via=":429587900_7_0" dir="s" state="="/>
    <connection from="-36943292#1" to="36943292#1" fromLane="0" toLane="0" via=":429587900_8_0" dir="T" state="="/>
    <connection from="-36943296#0" to="-26776014#0" fromLane="0" toLane="0" via=":293696352_0_0" dir="s" state="M"/>
    <connection from="-36943296#0" to="26776014#1" fromLane="0" toLane="0" via=":293696352_1_0" dir="r" state="="/>
    <connection from="-36943296#0" to="36943296#0" fromLane="0" toLane="0" via=":293696352_2_0" dir="T" state="="/>
    <connection from="-36943296#1" to="-36943296#0" fromLane="0" toLane="0" via=":667901708_0_0" dir="s" state="M"/>
    <connection from="-36943296#1" to="36943296#1" fromLane="0" toLane="0" via=":667901708_1_0" dir="T" state="m"/>
    <connection from="-36943301" to="36943301" fromLane="0" toLane="0" via=":429587940_0_0" dir="T" state="M"/>
    <connection from="-37601918" to="-26562389#0" fromLane="0" toLane="0" via=":440765481_6_0" dir="l" state="M"/>
    <connection from="-37601918" to="26562389#1" fromLane="0" toLane="0" via=":440765481_7_0" dir="r" state="="/>
    <connection from="-37601918" to="37601918" fromLane="0" toLane="0" via=":440765481_8_0" dir="T" state="="/>
    <connection from="-37752125#0" to="26562404#2" fromLane="0" toLane="0" via=":442839529_6_0" dir="l" state="M"/>
    <connection from="-37752125#0" to="-26562404#1" fromLane="0" toLane="0" via=":442839529_7_0" dir="r" state="="/>
    <connection from="-37752125#0" to="37752125#0" fromLane="0" toLane="0" via=":442839529_8_0" dir="T" state="="/>
    <connection from="-37752125#1" to="-37752125#0" fromLane="0" toLane="0" via=":442839558_0_0" dir="s" state="M"/>
    <connection from="-37752125#1" to="37752125#1" fromLane="0" toLane="0" via=":442839558_1_0" dir="T" state="m"/>
    <connection from="-38167738#0" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_12_0" dir="l" state="m"/>
    <connection from="-38167738#0" to="-25068137" fromLane="1" toLane="1" via=":269964106_13_0" dir="s" state="M"/>
    <connection from="-38167738#0" to="7782975#3" fromLane="1" toLane="1" via=":269964106_14_0" dir="r" state="m"/>
    <connection from="-38167738#0" to="38167738#0" fromLane="1" toLane="1" via=":269964106_15_0" dir="T" state="m"/>
    <connection from="-38167738#1" to="-38167738#0" fromLane="1" toLane="1" via=":1424270250_1_0" dir="s" state="M"/>
    <connection from="-38167738#2" to="-38167738#1" fromLane="1" toLane="1" via=":436828502_1_0" dir="s" state="M"/>
    <connection from="-38167738#3" to="26776026#0" fromLane="1" toLane="0" via=":293696530_5_0" dir="l" state="m"/>
    <connection from="-38167738#3" to="-38167738#2" fromLane="1" toLane="1" via=":293696530_6_0" dir="s" state="M"/>
    <connection from="-38167738#4" to="-38167738#3" fromLane="1" toLane="1" via=":440696682_1_0" dir="s" state="M"/>
    <connection from="-38167738#5" to="-38167738#4" fromLane="1" toLane="1" via=":291185143_5_0" dir="s" state="M"/>
    <connection from="-38167738#5" to="-26562389#5" fromLane="1" toLane="0" via=":291185143_6_0" dir="r" state="m"/>
    <connection from="-38167738#6" to="26775981#0" fromLane="1" toLane="0" via=":293695864_5_0" dir="l" state="m"/>
    <connection from="-38167738#6" to="-38167738#5" fromLane="1" toLane="1" via=":293695864_6_0" dir="s" state="M"/>
    <connection from="-38167738#7" to="129014453" fromLane="1" toLane="0" via=":1424274807_5_0" dir="l" state="m"/>
    <connection from="-38167738#7" to="-38167738#6" fromLane="1" toLane="1" via=":1424274807_6_0" dir="s" state="M"/>
    <connection from="-38167738#8" to="-38167738#7" fromLane="1" toLane="1" via=":291185412_5_0" dir="s" state="M"/>
    <connection from="-38167738#8" to="-26562404#2" fromLane="1" toLane="0" via=":291185412_6_0" dir="r" state="m"/>
    <connection from="-38167741#1" to="23207363#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_14_0" dir="l" state="m"/>
    <connection from="-38167741#1" to="-38167738#8" fromLane="1" toLane="1" via=":cluster_269964112_269964114_15_0" dir="s" state="m"/>
    <connection from="-38167741#1" to="61734682#2" fromLane="1" toLane="2" via=":cluster_269964112_269964114_16_0" dir="r" state="m"/>
    <connection from="-38167741#1" to="38167741#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_17_0" dir="T" state="m"/>
    <connection from="-38167741#2" to="-38167741#1" fromLane="1" toLane="1" via=":36854115_5_0" dir="s" state="M"/>
    <connection from="-38167741#2" to="5237597" fromLane="1" toLane="0" via=":36854115_6_0" dir="r" state="m"/>
    <connection from="-38167741#3" to="-38167741#2" fromLane="1" toLane="1" via=":36854116_6_0" dir="s" state="M"/>
    <connection from="-38167741#3" to="-5237595" fromLane="1" toLane="1" via=":36854116_7_0" dir="r" state="="/>
    <connection from="-38167741#3" to="38167741#3" fromLane="1" toLane="1" via=":36854116_8_0" dir="T" state="="/>
    <connection from="-38167741#5" to="-30738461" fromLane="1" toLane="0" via=":cluster_339975567_43242046_12_0" dir="l" state="m"/>
    <connection from="-38167741#5" to="-38167741#3" fromLane="1" toLane="1" via=":cluster_339975567_43242046_13_0" dir="s" state="M"/>
    <connection from="-38167741#5" to="-5724307" fromLane="1" toLane="1" via=":cluster_339975567_43242046_14_0" dir="r" state="m"/>
    <connection from="-38167741#5" to="38167741#5" fromLane="1" toLane="1" via=":cluster_339975567_43242046_15_0" dir="T" state="m"/>
    <connection from="-4304448#1" to="4314834#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_0_0" dir="l" state="m"/>
    <connection from="-4304448#1" to="206498903" fromLane="1" toLane="2" via=":cluster_26153648_34043448_1_0" dir="r" state="m"/>
    <connection from="-4304448#1" to="4304448#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_2_0" dir="T" state="m"/>
    <connection from="-44068783" to="30425847#3" fromLane="0" toLane="1" via=":560140373_0_0" dir="l" state="m"/>
    <connection from="-44068783" to="44068783" fromLane="0" toLane="0" via=":560140373_1_0" dir="T" state="m"/>
    <connection from="-44419041" to="-108892340#0" fromLane="0" toLane="1" via=":564631546_4_0" dir="l" state="m"/>
    <connection from="-44419041" to="108892340#1" fromLane="0" toLane="1" via=":564631546_5_0" dir="r" state="m"/>
    <connection from="-44419041" to="44419041" fromLane="0" toLane="0" via=":564631546_6_0" dir="T" state="m"/>
    <connection from="-50005239#0" to="-25485133#2" fromLane="0" toLane="0" via=":277697623_6_0" dir="l" state="M"/>
    <connection from="-50005239#0" to="25485133#0" fromLane="0" toLane="0" via=":277697623_7_0" dir="r" state="="/>
    <connection from="-50005239#0" to="50005239#0" fromLane="0" toLane="0" via=":277697623_8_0" dir="T" state="="/>
    <connection from="-50005239#1" to="-50005239#0" fromLane="0" toLane="0" via=":622336960_0_0" dir="s" state="M"/>
    <connection from="-50005239#1" to="50005239#1" fromLane="0" toLane="0" via=":622336960_1_0" dir="T" state="m"/>
    <connection from="-50005239#2" to="-50005239#1" fromLane="0" toLane="0" via=":622336968_0_0" dir="s" state="M"/>
    <connection from="-50005239#2" to="50005239#2" fromLane="0" toLane="0" via=":622336968_1_0" dir="T" state="m"/>
    <connection from="-5088373#0" to="-33070760#0" fromLane="1" toLane="1" via=":34677711_3_0" dir="l" state="m"/>
    <connection from="-5088373#0" to="33070760#1" fromLane="1" toLane="1" via=":34677711_4_0" dir="r" state="m"/>
    <connection from="-5088373#0" to="5088373#0" fromLane="1" toLane="1" via=":34677711_5_0" dir="T" state="m"/>
    <connection from="-5088373#1" to="8013387" fromLane="1" toLane="1" via=":34677731_0_0" dir="l" state="m"/>
    <connection from="-5088373#1" to="-5088373#0" fromLane="1" toLane="1" via=":34677731_1_0" dir="s" state="M"/>
    <connection from="-5088373#1" to="5088373#1" fromLane="1" toLane="1" via=":34677731_2_0" dir="T" state="m"/>
    <connection from="-5088373#2" to="-5088373#1" fromLane="1" toLane="1" via=":277697633_0_0" dir="s" state="M"/>
    <connection from="-5088373#2" to="-50005239#2" fromLane="1" toLane="0" via=":277697633_1_0" dir="r" state="m"/>
    <connection from="-5088373#3" to="-5088373#2" fromLane="1" toLane="1" via=":622336999_0_0" dir="s" state="M"/>
    <connection from="-5088373#4" to="-5088373#3" fromLane="1" toLane="1" via=":622336990_0_0" dir="s" state="M"/>
    <connection from="-5229164#0" to="5229164#0" fromLane="1" toLane="1" via=":34814874_0_0" dir="T" state="M"/>
    <connection from="-5229164#1" to="-165574143" fromLane="1" toLane="1" via=":34814866_8_0" dir="l" state="="/>
    <connection from="-5229164#1" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_9_0" dir="s" state="="/>
    <connection from="-5229164#1" to="159243113" fromLane="1" toLane="1" via=":34814866_10_0" dir="r" state="="/>
    <connection from="-5229164#1" to="5229164#1" fromLane="1" toLane="1" via=":34814866_11_0" dir="T" state="="/>
    <connection from="-5237595" to="166445406" fromLane="1" toLane="1" via=":28142772_0_0" dir="l" state="m"/>
    <connection from="-5237595" to="5237595" fromLane="1" toLane="1" via=":28142772_1_0" dir="T" state="m"/>
    <connection from="-5237597" to="38167741#2" fromLane="0" toLane="1" via=":36854115_0_0" dir="l" state="m"/>
    <connection from="-5237597" to="-38167741#1" fromLane="0" toLane="1" via=":36854115_1_0" dir="r" state="m"/>
    <connection from="-5237597" to="5237597" fromLane="0" toLane="0" via=":36854115_2_0" dir="T" state="m"/>
    <connection from="-5724307" to="33049438#1" fromLane="1" toLane="1" via=":43242043_0_0" dir="l" state="m"/>
    <connection from="-5724307" to="5724307" fromLane="1" toLane="1" via=":43242043_1_0" dir="T" state="m"/>
    <connection from="-5724308#0" to="33070760#2" fromLane="1" toLane="1" via=":43242031_6_0" dir="l" state="="/>
    <connection from="-5724308#0" to="-33070760#1" fromLane="1" toLane="1" via=":43242031_7_0" dir="r" state="="/>
    <connection from="-5724308#0" to="5724308#0" fromLane="1" toLane="1" via=":43242031_8_0" dir="T" state="="/>
    <connection from="-5724308#1" to="-5724308#0" fromLane="1" toLane="1" via=":278878848_1_0" dir="s" state="M"/>
    <connection from="-5724308#2" to="9363503#0" fromLane="1" toLane="1" via=":70936994_3_0" dir="l" state="="/>
    <connection from="-5724308#2" to="-5724308#1" fromLane="1" toLane="1" via=":70936994_4_0" dir="s" state="M"/>
    <connection from="-5724308#2" to="5724308#2" fromLane="1" toLane="1" via=":70936994_5_0" dir="T" state="="/>
    <connection from="-7782975#0" to="7782975#0" fromLane="1" toLane="1" via=":26189946_0_0" dir="T" state="M"/>
    <connection from="-7782975#1" to="-26776014#4" fromLane="1" toLane="0" via=":293696357_0_0" dir="l" state="m"/>
    <connection from="-7782975#1" to="-7782975#0" fromLane="1" toLane="1" via=":293696357_1_0" dir="s" state="M"/>
    <connection from="-7782975#2" to="-7782975#1" fromLane="1" toLane="1" via=":667901709_0_0" dir="s" state="M"/>
    <connection from="-7782975#3" to="38167738#0" fromLane="1" toLane="1" via=":269964106_0_0" dir="l" state="m"/>
    <connection from="-7782975#3" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_1_0" dir="s" state="m"/>
    <connection from="-7782975#3" to="-25068137" fromLane="1" toLane="1" via=":269964106_2_0" dir="r" state="m"/>
    <connection from="-7782975#3" to="7782975#3" fromLane="1" toLane="1" via=":269964106_3_0" dir="T" state="m"/>
    <connection from="-7782975#4" to="26562389#0" fromLane="1" toLane="0" via=":26189950_3_0" dir="l" state="m"/>
    <connection from="-7782975#4" to="-7782975#3" fromLane="1" toLane="1" via=":26189950_4_0" dir="s" state="M"/>
    <connection from="-8013387" to="-5088373#0" fromLane="1" toLane="1" via=":34677731_6_0" dir="l" state="m"/>
    <connection from="-8013387" to="5088373#1" fromLane="1" toLane="1" via=":34677731_7_0" dir="r" state="m"/>
    <connection from="-8013387" to="8013387" fromLane="1" toLane="1" via=":34677731_8_0" dir="T" state="m"/>
    <connection from="-8034799#0" to="-4304448#1" fromLane="1" toLane="1" via=":34677652_0_0" dir="l" state="="/>
    <connection from="-8034799#0" to="206498911#0" fromLane="1" toLane="1" via=":34677652_1_0" dir="r" state="="/>
    <connection from="-8034799#0" to="8034799#0" fromLane="1" toLane="1" via=":34677652_2_0" dir="T" state="="/>
    <connection from="-8034799#1" to="134220302" fromLane="1" toLane="0" via=":1476473564_0_0" dir="l" state="m"/>
    <connection from="-8034799#1" to="-8034799#0" fromLane="1" toLane="1" via=":1476473564_1_0" dir="s" state="M"/>
    <connection from="-8034799#2" to="134220300" fromLane="1" toLane="0" via=":1476473559_0_0" dir="l" state="m"/>
    <connection from="-8034799#2" to="-8034799#1" fromLane="1" toLane="1" via=":1476473559_1_0" dir="s" state="M"/>
    <connection from="-8034799#3" to="-8034799#2" fromLane="1" toLane="1" via=":1835408176_0_0" dir="s" state="M"/>
    <connection from="-8034799#4" to="-8034799#3" fromLane="1" toLane="1" via=":34677659_0_0" dir="s" state="M"/>
    <connection from="-8034799#4" to="24038534#0" fromLane="1" toLane="0" via=":34677659_1_0" dir="r" state="m"/>
    <connection from="-8034799#5" to="122351619" fromLane="1" toLane="0" via=":1367507447_0_0" dir="l" state="m"/>
    <connection from="-8034799#5" to="-8034799#4" fromLane="1" toLane="1" via=":1367507447_1_0" dir="s" state="M"/>
    <connection from="-8034799#6" to="-8034799#5" fromLane="1" toLane="1" via=":467011002_0_0" dir="s" state="M"/>
    <connection from="103268088#0" to="103268088#1" fromLane="0" toLane="0" via=":1356135515_6_0" dir="s" state="M"/>
    <connection from="103268088#0" to="121069898#0" fromLane="0" toLane="0" via=":1356135515_7_0" dir="r" state="="/>
    <connection from="103268088#0" to="-103268088#0" fromLane="0" toLane="0" via=":1356135515_8_0" dir="T" state="="/>
    <connection from="103268088#1" to="-206498911#1" fromLane="0" toLane="1" via=":260700546_4_0" dir="l" state="m"/>
    <connection from="103268088#1" to="206498911#2" fromLane="0" toLane="1" via=":260700546_5_0" dir="r" state="m"/>
    <connection from="103268088#1" to="-103268088#1" fromLane="0" toLane="0" via=":260700546_6_0" dir="T" state="m"/>
    <connection from="108892340#0" to="108892340#1" fromLane="1" toLane="1" via=":564631546_2_0" dir="s" state="M"/>
    <connection from="108892340#0" to="44419041" fromLane="1" toLane="0" via=":564631546_3_0" dir="r" state="m"/>
    <connection from="108892340#1" to="4314834#0" fromLane="1" toLane="1" via=":26155586_0_0" dir="s" state="M"/>
    <connection from="108892340#1" to="4314834#0" fromLane="1" toLane="2" via=":26155586_0_1" dir="s" state="M"/>
    <connection from="121068763" to="29136063#1" fromLane="0" toLane="1" via=":1356130769_0_0" dir="l" state="m"/>
    <connection from="121068763" to="-121068763" fromLane="0" toLane="0" via=":1356130769_1_0" dir="T" state="m"/>
    <connection from="121068764" to="-121068764" fromLane="0" toLane="0" via=":1356130749_0_0" dir="T" state="M"/>
    <connection from="121069898#0" to="121069898#1" fromLane="0" toLane="0" via=":1356135516_2_0" dir="s" state="M"/>
    <connection from="121069898#0" to="-121069898#0" fromLane="0" toLane="0" via=":1356135516_3_0" dir="T" state="m"/>
    <connection from="121069898#1" to="-121069898#1" fromLane="0" toLane="0" via=":1356135510_0_0" dir="T" state="M"/>
    <connection from="122351619" to="-122351619" fromLane="0" toLane="0" via=":1367507446_0_0" dir="T" state="M"/>
    <connection from="129014453" to="-129014453" fromLane="0" toLane="0" via=":1424274808_0_0" dir="T" state="M"/>
    <connection from="134220300" to="-134220300" fromLane="0" toLane="0" via=":1476473561_0_0" dir="T" state="M"/>
    <connection from="134220302" to="-134220302" fromLane="0" toLane="0" via=":1476473555_0_0" dir="T" state="M"/>
    <connection from="136492644" to="-136492644" fromLane="0" toLane="0" via=":1497216949_0_0" dir="T" state="M"/>
    <connection from="159243113" to="-159243113" fromLane="1" toLane="1" via=":63357043_0_0" dir="T" state="M"/>
    <connection from="165574143" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_4_0" dir="l" state="="/>
    <connection from="165574143" to="159243113" fromLane="1" toLane="1" via=":34814866_5_0" dir="s" state="="/>
    <connection from="165574143" to="5229164#1" fromLane="1" toLane="1" via=":34814866_6_0" dir="r" state="="/>
    <connection from="165574143" to="-165574143" fromLane="1" toLane="1" via=":34814866_7_0" dir="T" state="="/>
    <connection from="166445405" to="23207363#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_15_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="15" dir="l" state="o"/>
    <connection from="166445405" to="23204862" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_16_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="16" dir="s" state="o"/>
    <connection from="166445405" to="23204862" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_16_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="17" dir="s" state="o"/>
    <connection from="166445405" to="30425847#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_18_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="18" dir="r" state="o"/>
    <connection from="166445405" to="29136063#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_19_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="19" dir="T" state="o"/>
    <connection from="166445406" to="166445405" fromLane="1" toLane="1" via=":1778997184_0_0" dir="s" state="M"/>
    <connection from="166445406" to="166445405" fromLane="2" toLane="2" via=":1778997184_0_1" dir="s" state="M"/>
    <connection from="166445407" to="23204862" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_10_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="10" dir="l" state="o"/>
    <connection from="166445407" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_11_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="11" dir="s" state="o"/>
    <connection from="166445407" to="30425847#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_11_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="12" dir="s" state="o"/>
    <connection from="166445407" to="29136063#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_13_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="13" dir="r" state="o"/>
    <connection from="166445407" to="23207363#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_14_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="14" dir="T" state="o"/>
    <connection from="166445412" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_0_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="0" dir="l" state="o"/>
    <connection from="166445412" to="23207363#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_1_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="1" dir="s" state="o"/>
    <connection from="166445412" to="23207363#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_1_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="2" dir="s" state="o"/>
    <connection from="166445412" to="23204862" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_3_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="3" dir="r" state="o"/>
    <connection from="166445412" to="30425847#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_4_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="4" dir="T" state="o"/>
    <connection from="206498903" to="-108892340#1" fromLane="1" toLane="1" via=":26155586_2_0" dir="s" state="M"/>
    <connection from="206498911#0" to="-22959383" fromLane="1" toLane="1" via=":247378385_6_0" dir="l" state="M"/>
    <connection from="206498911#0" to="206498911#1" fromLane="1" toLane="1" via=":247378385_7_0" dir="s" state="m"/>
    <connection from="206498911#0" to="-206498911#0" fromLane="1" toLane="1" via=":247378385_8_0" dir="T" state="m"/>
    <connection from="206498911#1" to="206498911#2" fromLane="1" toLane="1" via=":260700546_2_0" dir="s" state="M"/>
    <connection from="206498911#1" to="-103268088#1" fromLane="1" toLane="0" via=":260700546_3_0" dir="r" state="m"/>
    <connection from="206498911#2" to="206498911#3" fromLane="1" toLane="1" via=":1356135514_1_0" dir="s" state="M"/>
    <connection from="206498911#3" to="-206498911#3" fromLane="1" toLane="1" via=":26153898_0_0" dir="T" state="M"/>
    <connection from="22959383" to="206498911#1" fromLane="1" toLane="1" via=":247378385_3_0" dir="l" state="m"/>
    <connection from="22959383" to="-206498911#0" fromLane="1" toLane="1" via=":247378385_4_0" dir="r" state="m"/>
    <connection from="22959383" to="-22959383" fromLane="1" toLane="1" via=":247378385_5_0" dir="T" state="m"/>
    <connection from="23204862" to="206498903" fromLane="1" toLane="1" via=":cluster_26153648_34043448_7_0" dir="s" state="M"/>
    <connection from="23204862" to="206498903" fromLane="2" toLane="2" via=":cluster_26153648_34043448_7_1" dir="s" state="M"/>
    <connection from="23204862" to="4304448#1" fromLane="2" toLane="1" via=":cluster_26153648_34043448_9_0" dir="r" state="m"/>
    <connection from="23204862" to="4314834#1" fromLane="2" toLane="2" via=":cluster_26153648_34043448_10_0" dir="T" state="m"/>
    <connection from="23207363#0" to="38167741#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_0_0" dir="l" state="m"/>
    <connection from="23207363#0" to="23207363#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_1_0" dir="s" state="M"/>
    <connection from="23207363#0" to="23207363#1" fromLane="2" toLane="2" via=":cluster_269964112_269964114_1_1" dir="s" state="M"/>
    <connection from="23207363#0" to="-38167738#8" fromLane="2" toLane="1" via=":cluster_269964112_269964114_3_0" dir="r" state="m"/>
    <connection from="23207363#0" to="61734682#2" fromLane="2" toLane="2" via=":cluster_269964112_269964114_4_0" dir="T" state="m"/>
    <connection from="23207363#1" to="26773163" fromLane="1" toLane="0" via=":293667015_0_0" dir="l" state="m"/>
    <connection from="23207363#1" to="23207363#2" fromLane="1" toLane="1" via=":293667015_1_0" dir="s" state="M"/>
    <connection from="23207363#1" to="23207363#2" fromLane="2" toLane="2" via=":293667015_1_1" dir="s" state="M"/>
    <connection from="23209601#0" to="23209601#1" fromLane="1" toLane="1" via=":34673586_0_0" dir="s" state="M"/>
    <connection from="23209601#0" to="23209601#1" fromLane="2" toLane="2" via=":34673586_0_1" dir="s" state="M"/>
    <connection from="23209601#1" to="26384237#0" fromLane="1" toLane="0" via=":289047459_0_0" dir="l" state="m"/>
    <connection from="23209601#1" to="23209601#2" fromLane="1" toLane="1" via=":289047459_1_0" dir="s" state="M"/>
    <connection from="23209601#1" to="23209601#2" fromLane="2" toLane="2" via=":289047459_1_1" dir="s" state="M"/>
    <connection from="23209601#2" to="-25363135#2" fromLane="1" toLane="1" via=":cluster_26153656_34673725_4_0" dir="l" state="m"/>
    <connection from="23209601#2" to="23209601#3" fromLane="1" toLane="1" via=":cluster_26153656_34673725_5_0" dir="s" state="M"/>
    <connection from="23209601#2" to="23209601#3" fromLane="2" toLane="2" via=":cluster_26153656_34673725_5_1" dir="s" state="M"/>
    <connection from="23209601#2" to="-8034799#6" fromLane="2" toLane="1" via=":cluster_26153656_34673725_7_0" dir="r" state="m"/>
    <connection from="23209601#2" to="30425847#1" fromLane="2" toLane="2" via=":cluster_26153656_34673725_8_0" dir="T" state="m"/>
    <connection from="23209601#3" to="121068764" fromLane="1" toLane="0" via=":1356130728_0_0" dir="l" state="m"/>
    <connection from="23209601#3" to="166445412" fromLane="1" toLane="1" via=":1356130728_1_0" dir="s" state="M"/>
    <connection from="23209601#3" to="166445412" fromLane="2" toLane="2" via=":1356130728_1_1" dir="s" state="M"/>
    <connection from="23335805#0" to="23335805#1" fromLane="0" toLane="0" via=":765703076_0_0" dir="s" state="M"/>
    <connection from="23335805#1" to="23335805#2" fromLane="0" toLane="0" via=":48999923_0_0" dir="s" state="M"/>
    <connection from="23335805#2" to="23335805#3" fromLane="0" toLane="0" via=":1881838954_0_0" dir="s" state="M"/>
    <connection from="24038534#0" to="26384298" fromLane="0" toLane="0" via=":260700545_6_0" dir="l" state="M"/>
    <connection from="24038534#0" to="24038534#1" fromLane="0" toLane="0" via=":260700545_7_0" dir="s" state="="/>
    <connection from="24038534#0" to="-24038534#0" fromLane="0" toLane="0" via=":260700545_8_0" dir="T" state="="/>
    <connection from="24038534#1" to="30425847#2" fromLane="0" toLane="1" via=":271359580_0_0" dir="l" state="m"/>
    <connection from="24038534#1" to="-24038534#1" fromLane="0" toLane="0" via=":271359580_1_0" dir="T" state="m"/>
    <connection from="24396404" to="7745711#2" fromLane="0" toLane="1" via=":264778811_2_0" dir="r" state="m"/>
    <connection from="24396404" to="-24396404" fromLane="0" toLane="0" via=":264778811_3_0" dir="T" state="m"/>
    <connection from="25068137" to="7782975#3" fromLane="1" toLane="1" via=":269964106_4_0" dir="l" state="m"/>
    <connection from="25068137" to="38167738#0" fromLane="1" toLane="1" via=":269964106_5_0" dir="s" state="M"/>
    <connection from="25068137" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_6_0" dir="r" state="m"/>
    <connection from="25068137" to="-25068137" fromLane="1" toLane="1" via=":269964106_7_0" dir="T" state="m"/>
    <connection from="25068700" to="-25068700" fromLane="1" toLane="1" via=":445100348_0_0" dir="T" state="M"/>
    <connection from="25363135#0" to="25363135#1" fromLane="1" toLane="1" via=":276419026_0_0" dir="s" state="="/>
    <connection from="25363135#0" to="-25363135#0" fromLane="1" toLane="1" via=":276419026_1_0" dir="T" state="="/>
    <connection from="25363135#1" to="25363135#2" fromLane="1" toLane="1" via=":1356130757_0_0" dir="s" state="M"/>
    <connection from="25363135#2" to="23209601#3" fromLane="1" toLane="1" via=":cluster_26153656_34673725_0_0" dir="l" state="m"/>
    <connection from="25363135#2" to="-8034799#6" fromLane="1" toLane="1" via=":cluster_26153656_34673725_1_0" dir="s" state="m"/>
    <connection from="25363135#2" to="30425847#1" fromLane="1" toLane="2" via=":cluster_26153656_34673725_2_0" dir="r" state="m"/>
    <connection from="25363135#2" to="-25363135#2" fromLane="1" toLane="1" via=":cluster_26153656_34673725_3_0" dir="T" state="m"/>
    <connection from="25485133#0" to="25485133#1" fromLane="0" toLane="0" via=":277697625_2_0" dir="s" state="M"/>
    <connection from="25485133#0" to="-25485133#0" fromLane="0" toLane="0" via=":277697625_3_0" dir="T" state="m"/>
    <connection from="25485133#1" to="25485133#2" fromLane="0" toLane="0" via=":277697630_0_0" dir="s" state="M"/>
    <connection from="25485133#1" to="-25485133#1" fromLane="0" toLane="0" via=":277697630_1_0" dir="T" state="m"/>
    <connection from="25485133#2" to="25485133#0" fromLane="0" toLane="0" via=":277697623_3_0" dir="s" state="M"/>
    <connection from="25485133#2" to="50005239#0" fromLane="0" toLane="0" via=":277697623_4_0" dir="r" state="="/>
    <connection from="25485133#2" to="-25485133#2" fromLane="0" toLane="0" via=":277697623_5_0" dir="T" state="="/>
    <connection from="26384237#0" to="26384237#1" fromLane="0" toLane="0" via=":289047549_3_0" dir="s" state="M"/>
    <connection from="26384237#0" to="-26384237#2" fromLane="0" toLane="0" via=":289047549_4_0" dir="r" state="="/>
    <connection from="26384237#0" to="-26384237#0" fromLane="0" toLane="0" via=":289047549_5_0" dir="T" state="="/>
    <connection from="26384237#1" to="26384237#2" fromLane="0" toLane="0" via=":806390749_1_0" dir="s" state="M"/>
    <connection from="26384237#2" to="-26384237#0" fromLane="0" toLane="0" via=":289047549_6_0" dir="l" state="M"/>
    <connection from="26384237#2" to="26384237#1" fromLane="0" toLane="0" via=":289047549_7_0" dir="r" state="="/>
    <connection from="26384237#2" to="-26384237#2" fromLane="0" toLane="0" via=":289047549_8_0" dir="T" state="="/>
    <connection from="26384275#0" to="26384275#1" fromLane="0" toLane="0" via=":1894312954_0_0" dir="s" state="M"/>
    <connection from="26384275#0" to="-26384275#0" fromLane="0" toLane="0" via=":1894312954_1_0" dir="T" state="m"/>
    <connection from="26384275#1" to="26384275#2" fromLane="0" toLane="0" via=":853135516_0_0" dir="s" state="M"/>
    <connection from="26384275#1" to="-26384275#1" fromLane="0" toLane="0" via=":853135516_1_0" dir="T" state="m"/>
    <connection from="26384275#2" to="-26384275#2" fromLane="0" toLane="0" via=":289047670_0_0" dir="T" state="M"/>
    <connection from="26384298" to="103268088#0" fromLane="0" toLane="0" via=":1192507866_1_0" dir="s" state="M"/>
    <connection from="26562389#0" to="26562389#1" fromLane="0" toLane="0" via=":440765481_3_0" dir="s" state="M"/>
    <connection from="26562389#0" to="37601918" fromLane="0" toLane="0" via=":440765481_4_0" dir="r" state="="/>
    <connection from="26562389#0" to="-26562389#0" fromLane="0" toLane="0" via=":440765481_5_0" dir="T" state="="/>
    <connection from="26562389#1" to="26562389#2" fromLane="0" toLane="0" via=":1424270251_2_0" dir="s" state="M"/>
    <connection from="26562389#1" to="-26562389#1" fromLane="0" toLane="0" via=":1424270251_3_0" dir="T" state="m"/>
    <connection from="26562389#2" to="26562389#3" fromLane="0" toLane="0" via=":291185195_3_0" dir="s" state="M"/>
    <connection from="26562389#2" to="26562391#0" fromLane="0" toLane="0" via=":291185195_4_0" dir="r" state="="/>
    <connection from="26562389#2" to="-26562389#2" fromLane="0" toLane="0" via=":291185195_5_0" dir="T" state="="/>
    <connection from="26562389#3" to="26562389#4" fromLane="0" toLane="0" via=":291185192_0_0" dir="s" state="M"/>
    <connection from="26562389#3" to="26562396" fromLane="0" toLane="0" via=":291185192_1_0" dir="r" state="="/>
    <connection from="26562389#3" to="-26562389#3" fromLane="0" toLane="0" via=":291185192_2_0" dir="T" state="="/>
    <connection from="26562389#4" to="26562404#0" fromLane="0" toLane="0" via=":291185409_0_0" dir="l" state="M"/>
    <connection from="26562389#4" to="26562389#5" fromLane="0" toLane="0" via=":291185409_1_0" dir="s" state="="/>
    <connection from="26562389#4" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_2_0" dir="T" state="="/>
    <connection from="26562389#5" to="38167738#5" fromLane="0" toLane="1" via=":291185143_0_0" dir="l" state="m"/>
    <connection from="26562389#5" to="-38167738#4" fromLane="0" toLane="1" via=":291185143_1_0" dir="r" state="m"/>
    <connection from="26562389#5" to="-26562389#5" fromLane="0" toLane="0" via=":291185143_2_0" dir="T" state="m"/>
    <connection from="26562391#0" to="-26562396" fromLane="0" toLane="0" via=":291185194_3_0" dir="l" state="M"/>
    <connection from="26562391#0" to="26562391#1" fromLane="0" toLane="0" via=":291185194_4_0" dir="s" state="="/>
    <connection from="26562391#0" to="-26562391#0" fromLane="0" toLane="0" via=":291185194_5_0" dir="T" state="="/>
    <connection from="26562391#1" to="-26562391#1" fromLane="0" toLane="0" via=":291185148_0_0" dir="T" state="M"/>
    <connection from="26562396" to="26562391#1" fromLane="0" toLane="0" via=":291185194_0_0" dir="l" state="M"/>
    <connection from="26562396" to="-26562391#0" fromLane="0" toLane="0" via=":291185194_1_0" dir="r" state="="/>
    <connection from="26562396" to="-26562396" fromLane="0" toLane="0" via=":291185194_2_0" dir="T" state="="/>
    <connection from="26562404#0" to="-37752125#1" fromLane="0" toLane="0" via=":442839527_0_0" dir="l" state="M"/>
    <connection from="26562404#0" to="26562404#1" fromLane="0" toLane="0" via=":442839527_1_0" dir="s" state="="/>
    <connection from="26562404#0" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_2_0" dir="T" state="="/>
    <connection from="26562404#1" to="37752125#0" fromLane="0" toLane="0" via=":442839529_0_0" dir="l" state="M"/>
    <connection from="26562404#1" to="26562404#2" fromLane="0" toLane="0" via=":442839529_1_0" dir="s" state="="/>
    <connection from="26562404#1" to="-26562404#1" fromLane="0" toLane="0" via=":442839529_2_0" dir="T" state="="/>
    <connection from="26562404#2" to="38167738#8" fromLane="0" toLane="1" via=":291185412_0_0" dir="l" state="m"/>
    <connection from="26562404#2" to="-38167738#7" fromLane="0" toLane="1" via=":291185412_1_0" dir="r" state="m"/>
    <connection from="26562404#2" to="-26562404#2" fromLane="0" toLane="0" via=":291185412_2_0" dir="T" state="m"/>
    <connection from="26775981#0" to="26775981#1" fromLane="0" toLane="0" via=":293696006_0_0" dir="s" state="M"/>
    <connection from="26775981#0" to="26775984" fromLane="0" toLane="0" via=":293696006_1_0" dir="r" state="="/>
    <connection from="26775981#0" to="-26775981#0" fromLane="0" toLane="0" via=":293696006_2_0" dir="T" state="="/>
    <connection from="26775981#1" to="26775981#2" fromLane="0" toLane="0" via=":429587899_0_0" dir="s" state="M"/>
    <connection from="26775981#1" to="-36943301" fromLane="0" toLane="0" via=":429587899_1_0" dir="r" state="="/>
    <connection from="26775981#1" to="-26775981#1" fromLane="0" toLane="0" via=":429587899_2_0" dir="T" state="="/>
    <connection from="26775981#2" to="26775981#3" fromLane="0" toLane="0" via=":293696234_0_0" dir="s" state="M"/>
    <connection from="26775981#2" to="26776014#0" fromLane="0" toLane="0" via=":293696234_1_0" dir="r" state="="/>
    <connection from="26775981#2" to="-26775981#2" fromLane="0" toLane="0" via=":293696234_2_0" dir="T" state="="/>
    <connection from="26775981#3" to="-26775981#3" fromLane="0" toLane="0" via=":293695883_0_0" dir="T" state="M"/>
    <connection from="26775984" to="-26775984" fromLane="0" toLane="0" via=":293696007_0_0" dir="T" state="M"/>
    <connection from="26776014#0" to="26776014#1" fromLane="0" toLane="0" via=":293696352_6_0" dir="l" state="M"/>
    <connection from="26776014#0" to="36943296#0" fromLane="0" toLane="0" via=":293696352_7_0" dir="s" state="="/>
    <connection from="26776014#0" to="-26776014#0" fromLane="0" toLane="0" via=":293696352_8_0" dir="T" state="="/>
    <connection from="26776014#1" to="-31288488" fromLane="0" toLane="0" via=":293696354_0_0" dir="l" state="M"/>
    <connection from="26776014#1" to="26776014#2" fromLane="0" toLane="0" via=":293696354_1_0" dir="r" state="="/>
    <connection from="26776014#1" to="-26776014#1" fromLane="0" toLane="0" via=":293696354_2_0" dir="T" state="="/>
    <connection from="26776014#2" to="26776014#3" fromLane="0" toLane="0" via=":293696356_2_0" dir="l" state="M"/>
    <connection from="26776014#2" to="-26776014#2" fromLane="0" toLane="0" via=":293696356_3_0" dir="T" state="="/>
    <connection from="26776014#3" to="26776014#4" fromLane="0" toLane="0" via=":429587898_6_0" dir="s" state="M"/>
    <connection from="26776014#3" to="36943288#0" fromLane="0" toLane="0" via=":429587898_7_0" dir="r" state="="/>
    <connection from="26776014#3" to="-26776014#3" fromLane="0" toLane="0" via=":429587898_8_0" dir="T" state="="/>
    <connection from="26776014#4" to="-7782975#0" fromLane="0" toLane="1" via=":293696357_4_0" dir="l" state="m"/>
    <connection from="26776014#4" to="7782975#1" fromLane="0" toLane="1" via=":293696357_5_0" dir="r" state="m"/>
    <connection from="26776014#4" to="-26776014#4" fromLane="0" toLane="0" via=":293696357_6_0" dir="T" state="m"/>
    <connection from="26776026#0" to="26776032" fromLane="0" toLane="0" via=":293696558_0_0" dir="l" state="M"/>
    <connection from="26776026#0" to="26776026#1" fromLane="0" toLane="0" via=":293696558_1_0" dir="s" state="="/>
    <connection from="26776026#0" to="-26776026#0" fromLane="0" toLane="0" via=":293696558_2_0" dir="T" state="="/>
    <connection from="26776026#1" to="-26776026#1" fromLane="0" toLane="0" via=":293696556_0_0" dir="T" state="M"/>
    <connection from="26776032" to="-26776032" fromLane="0" toLane="0" via=":293696602_0_0" dir="T" state="M"/>
    <connection from="27059094" to="7745716#5" fromLane="0" toLane="1" via=":296893556_0_0" dir="l" state="m"/>
    <connection from="27059094" to="-27059094" fromLane="0" toLane="0" via=":296893556_1_0" dir="T" state="m"/>
    <connection from="27059110#0" to="27059110#1" fromLane="0" toLane="0" via=":467106195_0_0" dir="s" state="M"/>
    <connection from="27059110#0" to="-27059110#0" fromLane="0" toLane="0" via=":467106195_1_0" dir="T" state="m"/>
    <connection from="27059110#1" to="7745716#2" fromLane="0" toLane="1" via=":270703437_0_0" dir="r" state="m"/>
    <connection from="27059110#1" to="-27059110#1" fromLane="0" toLane="0" via=":270703437_1_0" dir="T" state="m"/>
    <connection from="29136063#0" to="-121068763" fromLane="1" toLane="0" via=":1356130769_2_0" dir="l" state="m"/>
    <connection from="29136063#0" to="29136063#1" fromLane="1" toLane="1" via=":1356130769_3_0" dir="s" state="M"/>
    <connection from="29136063#0" to="29136063#1" fromLane="2" toLane="2" via=":1356130769_3_1" dir="s" state="M"/>
    <connection from="29136063#1" to="7745711#0" fromLane="1" toLane="1" via=":26154200_0_0" dir="l" state="m"/>
    <connection from="29136063#1" to="29136063#2" fromLane="1" toLane="1" via=":26154200_1_0" dir="s" state="M"/>
    <connection from="29136063#1" to="29136063#2" fromLane="2" toLane="2" via=":26154200_1_1" dir="s" state="M"/>
    <connection from="29136063#2" to="-5724308#2" fromLane="1" toLane="1" via=":43242035_2_0" dir="l" state="m"/>
    <connection from="29136063#2" to="29136063#3" fromLane="1" toLane="1" via=":43242035_3_0" dir="s" state="M"/>
    <connection from="29136063#2" to="29136063#3" fromLane="2" toLane="2" via=":43242035_3_1" dir="s" state="M"/>
    <connection from="29136063#3" to="64797654#2" fromLane="1" toLane="0" via=":26193288_2_0" dir="r" state="m"/>
    <connection from="29136063#3" to="64797654#2" fromLane="2" toLane="1" via=":26193288_2_1" dir="r" state="m"/>
    <connection from="30425847#0" to="-8034799#6" fromLane="1" toLane="1" via=":cluster_26153656_34673725_13_0" dir="l" state="m"/>
    <connection from="30425847#0" to="30425847#1" fromLane="1" toLane="1" via=":cluster_26153656_34673725_14_0" dir="s" state="M"/>
    <connection from="30425847#0" to="30425847#1" fromLane="2" toLane="2" via=":cluster_26153656_34673725_14_1" dir="s" state="M"/>
    <connection from="30425847#0" to="-25363135#2" fromLane="2" toLane="1" via=":cluster_26153656_34673725_16_0" dir="r" state="m"/>
    <connection from="30425847#0" to="23209601#3" fromLane="2" toLane="2" via=":cluster_26153656_34673725_17_0" dir="T" state="m"/>
    <connection from="30425847#1" to="-24038534#1" fromLane="1" toLane="0" via=":271359580_2_0" dir="l" state="m"/>
    <connection from="30425847#1" to="30425847#2" fromLane="1" toLane="1" via=":271359580_3_0" dir="s" state="M"/>
    <connection from="30425847#1" to="30425847#2" fromLane="2" toLane="2" via=":271359580_3_1" dir="s" state="M"/>
    <connection from="30425847#2" to="44068783" fromLane="1" toLane="0" via=":560140373_2_0" dir="l" state="m"/>
    <connection from="30425847#2" to="30425847#3" fromLane="1" toLane="1" via=":560140373_3_0" dir="s" state="M"/>
    <connection from="30425847#2" to="30425847#3" fromLane="2" toLane="2" via=":560140373_3_1" dir="s" state="M"/>
    <connection from="30425847#3" to="30425847#4" fromLane="1" toLane="1" via=":21613360_0_0" dir="s" state="M"/>
    <connection from="30425847#3" to="30425847#4" fromLane="2" toLane="2" via=":21613360_0_1" dir="s" state="M"/>
    <connection from="30738461" to="-38167741#3" fromLane="0" toLane="1" via=":cluster_339975567_43242046_8_0" dir="l" state="m"/>
    <connection from="30738461" to="-5724307" fromLane="0" toLane="1" via=":cluster_339975567_43242046_9_0" dir="s" state="m"/>
    <connection from="30738461" to="38167741#5" fromLane="0" toLane="1" via=":cluster_339975567_43242046_10_0" dir="r" state="m"/>
    <connection from="30738461" to="-30738461" fromLane="0" toLane="0" via=":cluster_339975567_43242046_11_0" dir="T" state="m"/>
    <connection from="31288488" to="26776014#2" fromLane="0" toLane="0" via=":293696354_6_0" dir="s" state="M"/>
    <connection from="31288488" to="-26776014#1" fromLane="0" toLane="0" via=":293696354_7_0" dir="r" state="="/>
    <connection from="31288488" to="-31288488" fromLane="0" toLane="0" via=":293696354_8_0" dir="T" state="="/>
    <connection from="33049407#0" to="33049407#1" fromLane="1" toLane="1" via=":378917495_0_0" dir="s" state="m"/>
    <connection from="33049407#0" to="64797654#4" fromLane="1" toLane="0" via=":378917495_1_0" dir="s" state="m"/>
    <connection from="33049407#0" to="-33049407#0" fromLane="1" toLane="1" via=":378917495_2_0" dir="T" state="m"/>
    <connection from="33049407#1" to="33049407#2" fromLane="1" toLane="1" via=":59824154_0_0" dir="s" state="m"/>
    <connection from="33049407#1" to="64797654#5" fromLane="1" toLane="0" via=":59824154_1_0" dir="s" state="m"/>
    <connection from="33049407#1" to="-33049407#1" fromLane="1" toLane="1" via=":59824154_2_0" dir="T" state="m"/>
    <connection from="33049407#2" to="165574143" fromLane="1" toLane="1" via=":1771199559_0_0" dir="l" state="m"/>
    <connection from="33049407#2" to="33049407#3" fromLane="1" toLane="1" via=":1771199559_1_0" dir="s" state="m"/>
    <connection from="33049407#2" to="64797654#6" fromLane="1" toLane="0" via=":1771199559_2_0" dir="s" state="m"/>
    <connection from="33049407#2" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_3_0" dir="T" state="m"/>
    <connection from="33049407#3" to="33049407#4" fromLane="1" toLane="1" via=":269964113_0_0" dir="s" state="m"/>
    <connection from="33049407#3" to="64797654#7" fromLane="1" toLane="0" via=":269964113_1_0" dir="s" state="m"/>
    <connection from="33049407#3" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_2_0" dir="r" state="m"/>
    <connection from="33049407#3" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_3_0" dir="T" state="m"/>
    <connection from="33049407#4" to="33049407#5" fromLane="1" toLane="1" via=":480440288_0_0" dir="s" state="m"/>
    <connection from="33049407#4" to="64797654#8" fromLane="1" toLane="0" via=":480440288_1_0" dir="s" state="m"/>
    <connection from="33049407#4" to="-33049407#4" fromLane="1" toLane="1" via=":480440288_2_0" dir="T" state="m"/>
    <connection from="33049407#5" to="33049407#6" fromLane="1" toLane="1" via=":59824195_0_0" dir="s" state="m"/>
    <connection from="33049407#5" to="64797654#9" fromLane="1" toLane="0" via=":59824195_1_0" dir="s" state="m"/>
    <connection from="33049407#5" to="-33049407#5" fromLane="1" toLane="1" via=":59824195_2_0" dir="T" state="m"/>
    <connection from="33049407#6" to="33049407#7" fromLane="1" toLane="1" via=":266777507_0_0" dir="s" state="m"/>
    <connection from="33049407#6" to="64797654#10" fromLane="1" toLane="0" via=":266777507_1_0" dir="s" state="m"/>
    <connection from="33049407#6" to="-33049407#6" fromLane="1" toLane="1" via=":266777507_2_0" dir="T" state="m"/>
    <connection from="33049407#7" to="64797654#11" fromLane="1" toLane="0" via=":36745051_0_0" dir="s" state="m"/>
    <connection from="33049407#7" to="-33049407#7" fromLane="1" toLane="1" via=":36745051_1_0" dir="T" state="m"/>
    <connection from="33049438#0" to="5724307" fromLane="1" toLane="1" via=":43242043_2_0" dir="l" state="m"/>
    <connection from="33049438#0" to="33049438#1" fromLane="1" toLane="1" via=":43242043_3_0" dir="s" state="M"/>
    <connection from="33049438#0" to="33049438#1" fromLane="2" toLane="2" via=":43242043_3_1" dir="s" state="M"/>
    <connection from="33049438#1" to="5237595" fromLane="1" toLane="1" via=":28142772_2_0" dir="l" state="m"/>
    <connection from="33049438#1" to="166445406" fromLane="1" toLane="1" via=":28142772_3_0" dir="s" state="M"/>
    <connection from="33049438#1" to="166445406" fromLane="2" toLane="2" via=":28142772_3_1" dir="s" state="M"/>
    <connection from="33070760#0" to="33070760#1" fromLane="1" toLane="1" via=":34677711_0_0" dir="s" state="M"/>
    <connection from="33070760#0" to="5088373#0" fromLane="1" toLane="1" via=":34677711_1_0" dir="r" state="m"/>
    <connection from="33070760#0" to="-33070760#0" fromLane="1" toLane="1" via=":34677711_2_0" dir="T" state="m"/>
    <connection from="33070760#1" to="5724308#0" fromLane="1" toLane="1" via=":43242031_0_0" dir="l" state="="/>
    <connection from="33070760#1" to="33070760#2" fromLane="1" toLane="1" via=":43242031_1_0" dir="s" state="="/>
    <connection from="33070760#1" to="-33070760#1" fromLane="1" toLane="1" via=":43242031_2_0" dir="T" state="="/>
    <connection from="33070760#2" to="24396404" fromLane="1" toLane="0" via=":264778809_0_0" dir="l" state="m"/>
    <connection from="33070760#2" to="33070760#3" fromLane="1" toLane="1" via=":264778809_1_0" dir="s" state="M"/>
    <connection from="33070760#3" to="25363135#0" fromLane="1" toLane="1" via=":35651461_0_0" dir="s" state="M"/>
    <connection from="33070760#3" to="7745716#0" fromLane="1" toLane="1" via=":35651461_1_0" dir="r" state="="/>
    <connection from="33070760#3" to="-33070760#3" fromLane="1" toLane="1" via=":35651461_2_0" dir="T" state="="/>
    <connection from="36943288#0" to="36943288#1" fromLane="0" toLane="0" via=":667901703_2_0" dir="s" state="M"/>
    <connection from="36943288#0" to="-36943288#0" fromLane="0" toLane="0" via=":667901703_3_0" dir="T" state="m"/>
    <connection from="36943288#1" to="-36943292#0" fromLane="0" toLane="0" via=":429587900_3_0" dir="l" state="M"/>
    <connection from="36943288#1" to="36943292#1" fromLane="0" toLane="0" via=":429587900_4_0" dir="r" state="="/>
    <connection from="36943288#1" to="-36943288#1" fromLane="0" toLane="0" via=":429587900_5_0" dir="T" state="="/>
    <connection from="36943292#0" to="36943292#1" fromLane="0" toLane="0" via=":429587900_0_0" dir="s" state="M"/>
    <connection from="36943292#0" to="-36943288#1" fromLane="0" toLane="0" via=":429587900_1_0" dir="r" state="="/>
    <connection from="36943292#0" to="-36943292#0" fromLane="0" toLane="0" via=":429587900_2_0" dir="T" state="="/>
    <connection from="36943292#1" to="-36943292#1" fromLane="0" toLane="0" via=":429587908_0_0" dir="T" state="M"/>
    <connection from="36943296#0" to="36943296#1" fromLane="0" toLane="0" via=":667901708_2_0" dir="s" state="M"/>
    <connection from="36943296#0" to="-36943296#0" fromLane="0" toLane="0" via=":667901708_3_0" dir="T" state="m"/>
    <connection from="36943296#1" to="-36943296#1" fromLane="0" toLane="0" via=":429587921_0_0" dir="T" state="M"/>
    <connection from="36943301" to="-26775981#1" fromLane="0" toLane="0" via=":429587899_3_0" dir="l" state="M"/>
    <connection from="36943301" to="26775981#2" fromLane="0" toLane="0" via=":429587899_4_0" dir="r" state="="/>
    <connection from="36943301" to="-36943301" fromLane="0" toLane="0" via=":429587899_5_0" dir="T" state="="/>
    <connection from="37601918" to="-37601918" fromLane="0" toLane="0" via=":440765482_0_0" dir="T" state="M"/>
    <connection from="37752125#0" to="37752125#1" fromLane="0" toLane="0" via=":442839558_2_0" dir="s" state="M"/>
    <connection from="37752125#0" to="-37752125#0" fromLane="0" toLane="0" via=":442839558_3_0" dir="T" state="m"/>
    <connection from="37752125#1" to="26562404#1" fromLane="0" toLane="0" via=":442839527_6_0" dir="l" state="M"/>
    <connection from="37752125#1" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_7_0" dir="r" state="="/>
    <connection from="37752125#1" to="-37752125#1" fromLane="0" toLane="0" via=":442839527_8_0" dir="T" state="="/>
    <connection from="38167738#0" to="38167738#1" fromLane="1" toLane="1" via=":1424270250_0_0" dir="s" state="M"/>
    <connection from="38167738#1" to="38167738#2" fromLane="1" toLane="1" via=":436828502_0_0" dir="s" state="M"/>
    <connection from="38167738#2" to="38167738#3" fromLane="1" toLane="1" via=":293696530_0_0" dir="s" state="M"/>
    <connection from="38167738#2" to="26776026#0" fromLane="1" toLane="0" via=":293696530_1_0" dir="r" state="m"/>
    <connection from="38167738#3" to="38167738#4" fromLane="1" toLane="1" via=":440696682_0_0" dir="s" state="M"/>
    <connection from="38167738#4" to="-26562389#5" fromLane="1" toLane="0" via=":291185143_3_0" dir="l" state="m"/>
    <connection from="38167738#4" to="38167738#5" fromLane="1" toLane="1" via=":291185143_4_0" dir="s" state="M"/>
    <connection from="38167738#5" to="38167738#6" fromLane="1" toLane="1" via=":293695864_0_0" dir="s" state="M"/>
    <connection from="38167738#5" to="26775981#0" fromLane="1" toLane="0" via=":293695864_1_0" dir="r" state="m"/>
    <connection from="38167738#6" to="38167738#7" fromLane="1" toLane="1" via=":1424274807_0_0" dir="s" state="M"/>
    <connection from="38167738#6" to="129014453" fromLane="1" toLane="0" via=":1424274807_1_0" dir="r" state="m"/>
    <connection from="38167738#7" to="-26562404#2" fromLane="1" toLane="0" via=":291185412_3_0" dir="l" state="m"/>
    <connection from="38167738#7" to="38167738#8" fromLane="1" toLane="1" via=":291185412_4_0" dir="s" state="M"/>
    <connection from="38167738#8" to="61734682#2" fromLane="1" toLane="1" via=":cluster_269964112_269964114_5_0" dir="l" state="m"/>
    <connection from="38167738#8" to="38167741#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_6_0" dir="s" state="m"/>
    <connection from="38167738#8" to="23207363#1" fromLane="1" toLane="2" via=":cluster_269964112_269964114_7_0" dir="r" state="m"/>
    <connection from="38167738#8" to="-38167738#8" fromLane="1" toLane="1" via=":cluster_269964112_269964114_8_0" dir="T" state="m"/>
    <connection from="38167741#1" to="5237597" fromLane="1" toLane="0" via=":36854115_3_0" dir="l" state="m"/>
    <connection from="38167741#1" to="38167741#2" fromLane="1" toLane="1" via=":36854115_4_0" dir="s" state="M"/>
    <connection from="38167741#2" to="-5237595" fromLane="1" toLane="1" via=":36854116_3_0" dir="l" state="="/>
    <connection from="38167741#2" to="38167741#3" fromLane="1" toLane="1" via=":36854116_4_0" dir="s" state="="/>
    <connection from="38167741#2" to="-38167741#2" fromLane="1" toLane="1" via=":36854116_5_0" dir="T" state="="/>
    <connection from="38167741#3" to="-5724307" fromLane="1" toLane="1" via=":cluster_339975567_43242046_4_0" dir="l" state="m"/>
    <connection from="38167741#3" to="38167741#5" fromLane="1" toLane="1" via=":cluster_339975567_43242046_5_0" dir="s" state="M"/>
    <connection from="38167741#3" to="-30738461" fromLane="1" toLane="0" via=":cluster_339975567_43242046_6_0" dir="r" state="m"/>
    <connection from="38167741#3" to="-38167741#3" fromLane="1" toLane="1" via=":cluster_339975567_43242046_7_0" dir="T" state="m"/>
    <connection from="38167741#5" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_9_0" dir="l" state="m"/>
    <connection from="38167741#5" to="33049407#4" fromLane="1" toLane="1" via=":269964113_10_0" dir="r" state="m"/>
    <connection from="38167741#5" to="64797654#7" fromLane="1" toLane="1" via=":269964113_11_0" dir="r" state="m"/>
    <connection from="38167741#5" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_12_0" dir="T" state="m"/>
    <connection from="4304448#1" to="206498911#0" fromLane="1" toLane="1" via=":34677652_6_0" dir="s" state="M"/>
    <connection from="4304448#1" to="8034799#0" fromLane="1" toLane="1" via=":34677652_7_0" dir="r" state="="/>
    <connection from="4304448#1" to="-4304448#1" fromLane="1" toLane="1" via=":34677652_8_0" dir="T" state="="/>
    <connection from="4314834#0" to="4304448#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_3_0" dir="l" state="m"/>
    <connection from="4314834#0" to="4314834#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_4_0" dir="s" state="M"/>
    <connection from="4314834#0" to="4314834#1" fromLane="2" toLane="2" via=":cluster_26153648_34043448_4_1" dir="s" state="M"/>
    <connection from="4314834#0" to="206498903" fromLane="2" toLane="2" via=":cluster_26153648_34043448_6_0" dir="T" state="m"/>
    <connection from="4314834#1" to="4314834#2" fromLane="1" toLane="1" via=":296924344_0_0" dir="s" state="M"/>
    <connection from="4314834#1" to="4314834#2" fromLane="2" toLane="2" via=":296924344_0_1" dir="s" state="M"/>
    <connection from="4314834#2" to="4314834#3" fromLane="1" toLane="1" via=":467011004_0_0" dir="s" state="M"/>
    <connection from="4314834#2" to="4314834#3" fromLane="2" toLane="2" via=":467011004_0_1" dir="s" state="M"/>
    <connection from="4314834#3" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_5_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="5" dir="l" state="o"/>
    <connection from="4314834#3" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_6_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="6" dir="s" state="o"/>
    <connection from="4314834#3" to="29136063#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_6_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="7" dir="s" state="o"/>
    <connection from="4314834#3" to="23207363#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_8_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="8" dir="r" state="o"/>
    <connection from="4314834#3" to="23204862" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_9_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="9" dir="T" state="o"/>
    <connection from="44068783" to="-44068783" fromLane="0" toLane="0" via=":560140375_0_0" dir="T" state="M"/>
    <connection from="44419041" to="-44419041" fromLane="0" toLane="0" via=":564631547_0_0" dir="T" state="M"/>
    <connection from="50005239#0" to="50005239#1" fromLane="0" toLane="0" via=":622336960_2_0" dir="s" state="M"/>
    <connection from="50005239#0" to="-50005239#0" fromLane="0" toLane="0" via=":622336960_3_0" dir="T" state="m"/>
    <connection from="50005239#1" to="50005239#2" fromLane="0" toLane="0" via=":622336968_2_0" dir="s" state="M"/>
    <connection from="50005239#1" to="-50005239#1" fromLane="0" toLane="0" via=":622336968_3_0" dir="T" state="m"/>
    <connection from="50005239#2" to="5088373#2" fromLane="0" toLane="1" via=":277697633_2_0" dir="l" state="m"/>
    <connection from="50005239#2" to="-5088373#1" fromLane="0" toLane="1" via=":277697633_3_0" dir="r" state="m"/>
    <connection from="50005239#2" to="-50005239#2" fromLane="0" toLane="0" via=":277697633_4_0" dir="T" state="m"/>
    <connection from="5088373#0" to="5088373#1" fromLane="1" toLane="1" via=":34677731_3_0" dir="s" state="M"/>
    <connection from="5088373#0" to="8013387" fromLane="1" toLane="1" via=":34677731_4_0" dir="r" state="m"/>
    <connection from="5088373#0" to="-5088373#0" fromLane="1" toLane="1" via=":34677731_5_0" dir="T" state="m"/>
    <connection from="5088373#1" to="-50005239#2" fromLane="1" toLane="0" via=":277697633_5_0" dir="l" state="m"/>
    <connection from="5088373#1" to="5088373#2" fromLane="1" toLane="1" via=":277697633_6_0" dir="s" state="M"/>
    <connection from="5088373#2" to="5088373#3" fromLane="1" toLane="1" via=":622336999_1_0" dir="s" state="M"/>
    <connection from="5088373#3" to="5088373#4" fromLane="1" toLane="1" via=":622336990_1_0" dir="s" state="M"/>
    <connection from="5088373#4" to="-5088373#4" fromLane="1" toLane="1" via=":35510535_0_0" dir="T" state="M"/>
    <connection from="5229164#0" to="159243113" fromLane="1" toLane="1" via=":34814866_0_0" dir="l" state="="/>
    <connection from="5229164#0" to="5229164#1" fromLane="1" toLane="1" via=":34814866_1_0" dir="s" state="="/>
    <connection from="5229164#0" to="-165574143" fromLane="1" toLane="1" via=":34814866_2_0" dir="r" state="="/>
    <connection from="5229164#0" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_3_0" dir="T" state="="/>
    <connection from="5229164#1" to="-5229164#1" fromLane="1" toLane="1" via=":27557122_0_0" dir="T" state="M"/>
    <connection from="5237595" to="38167741#3" fromLane="1" toLane="1" via=":36854116_0_0" dir="l" state="="/>
    <connection from="5237595" to="-38167741#2" fromLane="1" toLane="1" via=":36854116_1_0" dir="r" state="="/>
    <connection from="5237595" to="-5237595" fromLane="1" toLane="1" via=":36854116_2_0" dir="T" state="="/>
    <connection from="5237597" to="-5237597" fromLane="0" toLane="0" via=":36854120_0_0" dir="T" state="M"/>
    <connection from="5724307" to="38167741#5" fromLane="1" toLane="1" via=":cluster_339975567_43242046_0_0" dir="l" state="m"/>
    <connection from="5724307" to="-30738461" fromLane="1" toLane="0" via=":cluster_339975567_43242046_1_0" dir="s" state="m"/>
    <connection from="5724307" to="-38167741#3" fromLane="1" toLane="1" via=":cluster_339975567_43242046_2_0" dir="r" state="m"/>
    <connection from="5724307" to="-5724307" fromLane="1" toLane="1" via=":cluster_339975567_43242046_3_0" dir="T" state="m"/>
    <connection from="5724308#0" to="5724308#1" fromLane="1" toLane="1" via=":278878848_0_0" dir="s" state="M"/>
    <connection from="5724308#1" to="5724308#2" fromLane="1" toLane="1" via=":70936994_0_0" dir="s" state="M"/>
    <connection from="5724308#1" to="9363503#0" fromLane="1" toLane="1" via=":70936994_1_0" dir="r" state="="/>
    <connection from="5724308#1" to="-5724308#1" fromLane="1" toLane="1" via=":70936994_2_0" dir="T" state="="/>
    <connection from="5724308#2" to="29136063#3" fromLane="1" toLane="1" via=":43242035_0_0" dir="l" state="m"/>
    <connection from="5724308#2" to="-5724308#2" fromLane="1" toLane="1" via=":43242035_1_0" dir="T" state="m"/>
    <connection from="61734682#0" to="61734682#1" fromLane="1" toLane="1" via=":26153672_0_0" dir="s" state="M"/>
    <connection from="61734682#0" to="61734682#1" fromLane="2" toLane="2" via=":26153672_0_1" dir="s" state="M"/>
    <connection from="61734682#1" to="-38167738#8" fromLane="1" toLane="1" via=":cluster_269964112_269964114_9_0" dir="l" state="m"/>
    <connection from="61734682#1" to="61734682#2" fromLane="1" toLane="1" via=":cluster_269964112_269964114_10_0" dir="s" state="M"/>
    <connection from="61734682#1" to="61734682#2" fromLane="2" toLane="2" via=":cluster_269964112_269964114_10_1" dir="s" state="M"/>
    <connection from="61734682#1" to="38167741#1" fromLane="2" toLane="1" via=":cluster_269964112_269964114_12_0" dir="r" state="m"/>
    <connection from="61734682#1" to="23207363#1" fromLane="2" toLane="2" via=":cluster_269964112_269964114_13_0" dir="T" state="m"/>
    <connection from="61734682#2" to="61734682#3" fromLane="1" toLane="1" via=":440696683_0_0" dir="s" state="M"/>
    <connection from="61734682#2" to="61734682#3" fromLane="2" toLane="2" via=":440696683_0_1" dir="s" state="M"/>
    <connection from="61734682#3" to="166445407" fromLane="1" toLane="1" via=":1778997188_0_0" dir="s" state="M"/>
    <connection from="61734682#3" to="166445407" fromLane="2" toLane="2" via=":1778997188_0_1" dir="s" state="M"/>
    <connection from="64797654#0" to="64797654#1" fromLane="0" toLane="0" via=":1713349266_0_0" dir="s" state="M"/>
    <connection from="64797654#0" to="64797654#1" fromLane="1" toLane="1" via=":1713349266_0_1" dir="s" state="M"/>
    <connection from="64797654#1" to="64797654#2" fromLane="0" toLane="0" via=":26193288_0_0" dir="s" state="M"/>
    <connection from="64797654#1" to="64797654#2" fromLane="1" toLane="1" via=":26193288_0_1" dir="s" state="M"/>
    <connection from="64797654#10" to="64797654#11" fromLane="0" toLane="0" keepClear="0" via=":36745051_2_0" dir="s" state="M"/>
    <connection from="64797654#10" to="64797654#11" fromLane="1" toLane="1" keepClear="0" via=":36745051_2_1" dir="s" state="M"/>
    <connection from="64797654#10" to="-33049407#7" fromLane="1" toLane="1" keepClear="0" via=":36745051_4_0" dir="T" state="M"/>
    <connection from="64797654#2" to="33049407#0" fromLane="0" toLane="1" via=":27557127_0_0" dir="s" state="M"/>
    <connection from="64797654#2" to="64797654#3" fromLane="1" toLane="0" via=":27557127_1_0" dir="s" state="M"/>
    <connection from="64797654#2" to="33049438#0" fromLane="1" toLane="2" via=":27557127_2_0" dir="r" state="M"/>
    <connection from="64797654#3" to="33049407#1" fromLane="0" toLane="1" via=":378917495_3_0" dir="s" state="M"/>
    <connection from="64797654#3" to="64797654#4" fromLane="1" toLane="1" via=":378917495_4_0" dir="s" state="M"/>
    <connection from="64797654#3" to="-33049407#0" fromLane="1" toLane="1" via=":378917495_5_0" dir="T" state="m"/>
    <connection from="64797654#4" to="33049407#2" fromLane="0" toLane="1" via=":59824154_3_0" dir="s" state="M"/>
    <connection from="64797654#4" to="64797654#5" fromLane="1" toLane="1" via=":59824154_4_0" dir="s" state="M"/>
    <connection from="64797654#4" to="-33049407#1" fromLane="1" toLane="1" via=":59824154_5_0" dir="T" state="m"/>
    <connection from="64797654#5" to="165574143" fromLane="0" toLane="1" via=":1771199559_4_0" dir="l" state="m"/>
    <connection from="64797654#5" to="33049407#3" fromLane="0" toLane="1" via=":1771199559_5_0" dir="s" state="M"/>
    <connection from="64797654#5" to="64797654#6" fromLane="1" toLane="1" via=":1771199559_6_0" dir="s" state="M"/>
    <connection from="64797654#5" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_7_0" dir="T" state="m"/>
    <connection from="64797654#6" to="33049407#4" fromLane="0" toLane="1" via=":269964113_4_0" dir="s" state="M"/>
    <connection from="64797654#6" to="64797654#7" fromLane="0" toLane="0" via=":269964113_5_0" dir="s" state="M"/>
    <connection from="64797654#6" to="64797654#7" fromLane="1" toLane="1" via=":269964113_5_1" dir="s" state="M"/>
    <connection from="64797654#6" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_7_0" dir="R" state="m"/>
    <connection from="64797654#6" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_8_0" dir="T" state="m"/>
    <connection from="64797654#7" to="33049407#5" fromLane="0" toLane="1" via=":480440288_3_0" dir="s" state="M"/>
    <connection from="64797654#7" to="64797654#8" fromLane="1" toLane="1" via=":480440288_4_0" dir="s" state="M"/>
    <connection from="64797654#7" to="-33049407#4" fromLane="1" toLane="1" via=":480440288_5_0" dir="T" state="m"/>
    <connection from="64797654#8" to="33049407#6" fromLane="0" toLane="1" via=":59824195_3_0" dir="s" state="M"/>
    <connection from="64797654#8" to="64797654#9" fromLane="1" toLane="1" via=":59824195_4_0" dir="s" state="M"/>
    <connection from="64797654#8" to="-33049407#5" fromLane="1" toLane="1" via=":59824195_5_0" dir="T" state="m"/>
    <connection from="64797654#9" to="33049407#7" fromLane="0" toLane="1" via=":266777507_3_0" dir="s" state="M"/>
    <connection from="64797654#9" to="64797654#10" fromLane="1" toLane="1" via=":266777507_4_0" dir="s" state="M"/>
    <connection from="64797654#9" to="-33049407#6" fromLane="1" toLane="1" via=":266777507_5_0" dir="T" state="m"/>
    <connection from="7745711#0" to="7745711#1" fromLane="1" toLane="1" via=":62004677_0_0" dir="s" state="M"/>
    <connection from="7745711#1" to="7745711#2" fromLane="1" toLane="1" via=":264778811_0_0" dir="s" state="M"/>
    <connection from="7745711#1" to="-24396404" fromLane="1" toLane="0" via=":264778811_1_0" dir="r" state="M"/>
    <connection from="7745711#2" to="25363135#1" fromLane="1" toLane="1" via=":276419026_4_0" dir="l" state="="/>
    <connection from="7745711#2" to="-25363135#0" fromLane="1" toLane="1" via=":276419026_5_0" dir="r" state="="/>
    <connection from="7745716#0" to="27059094" fromLane="1" toLane="0" via=":634580664_2_0" dir="l" state="m"/>
    <connection from="7745716#0" to="7745716#1" fromLane="1" toLane="1" via=":634580664_3_0" dir="s" state="M"/>
    <connection from="7745716#1" to="7745716#2" fromLane="1" toLane="1" via=":270703437_2_0" dir="s" state="M"/>
    <connection from="7745716#1" to="-27059110#1" fromLane="1" toLane="0" via=":270703437_3_0" dir="r" state="M"/>
    <connection from="7745716#2" to="7745716#3" fromLane="1" toLane="1" via=":270703391_2_0" dir="s" state="M"/>
    <connection from="7745716#2" to="27059110#0" fromLane="1" toLane="0" via=":270703391_3_0" dir="r" state="M"/>
    <connection from="7745716#3" to="7745716#4" fromLane="1" toLane="1" via=":634580663_0_0" dir="s" state="M"/>
    <connection from="7745716#4" to="-27059094" fromLane="1" toLane="0" via=":296893556_2_0" dir="l" state="m"/>
    <connection from="7745716#4" to="7745716#5" fromLane="1" toLane="1" via=":296893556_3_0" dir="s" state="M"/>
    <connection from="7745716#5" to="26384275#0" fromLane="1" toLane="0" via=":289047648_2_0" dir="l" state="m"/>
    <connection from="7745716#5" to="7745716#6" fromLane="1" toLane="1" via=":289047648_3_0" dir="s" state="M"/>
    <connection from="7782975#0" to="7782975#1" fromLane="1" toLane="1" via=":293696357_2_0" dir="s" state="M"/>
    <connection from="7782975#0" to="-26776014#4" fromLane="1" toLane="0" via=":293696357_3_0" dir="r" state="m"/>
    <connection from="7782975#1" to="7782975#2" fromLane="1" toLane="1" via=":667901709_1_0" dir="s" state="M"/>
    <connection from="7782975#2" to="-25068137" fromLane="1" toLane="1" via=":269964106_8_0" dir="l" state="m"/>
    <connection from="7782975#2" to="7782975#3" fromLane="1" toLane="1" via=":269964106_9_0" dir="s" state="m"/>
    <connection from="7782975#2" to="38167738#0" fromLane="1" toLane="1" via=":269964106_10_0" dir="r" state="m"/>
    <connection from="7782975#2" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_11_0" dir="T" state="m"/>
    <connection from="7782975#3" to="7782975#4" fromLane="1" toLane="1" via=":26189950_5_0" dir="s" state="M"/>
    <connection from="7782975#3" to="26562389#0" fromLane="1" toLane="0" via=":26189950_6_0" dir="r" state="m"/>
    <connection from="7782975#4" to="108892340#0" fromLane="1" toLane="1" via=":53251264_1_0" dir="r" state="m"/>
    <connection from="8013387" to="-8013387" fromLane="1" toLane="1" via=":34677738_0_0" dir="T" state="M"/>
    <connection from="8034799#0" to="8034799#1" fromLane="1" toLane="1" via=":1476473564_2_0" dir="s" state="M"/>
    <connection from="8034799#0" to="134220302" fromLane="1" toLane="0" via=":1476473564_3_0" dir="r" state="m"/>
    <connection from="8034799#1" to="8034799#2" fromLane="1" toLane="1" via=":1476473559_2_0" dir="s" state="M"/>
    <connection from="8034799#1" to="134220300" fromLane="1" toLane="0" via=":1476473559_3_0" dir="r" state="m"/>
    <connection from="8034799#2" to="8034799#3" fromLane="1" toLane="1" via=":1835408176_1_0" dir="s" state="M"/>
    <connection from="8034799#3" to="24038534#0" fromLane="1" toLane="0" via=":34677659_5_0" dir="l" state="m"/>
    <connection from="8034799#3" to="8034799#4" fromLane="1" toLane="1" via=":34677659_6_0" dir="s" state="M"/>
    <connection from="8034799#4" to="8034799#5" fromLane="1" toLane="1" via=":1367507447_2_0" dir="s" state="M"/>
    <connection from="8034799#4" to="122351619" fromLane="1" toLane="0" via=":1367507447_3_0" dir="r" state="m"/>
    <connection from="8034799#5" to="8034799#6" fromLane="1" toLane="1" via=":467011002_1_0" dir="s" state="M"/>
    <connection from="8034799#6" to="30425847#1" fromLane="1" toLane="1" via=":cluster_26153656_34673725_9_0" dir="l" state="m"/>
    <connection from="8034799#6" to="-25363135#2" fromLane="1" toLane="1" via=":cluster_26153656_34673725_10_0" dir="s" state="m"/>
    <connection from="8034799#6" to="23209601#3" fromLane="1" toLane="2" via=":cluster_26153656_34673725_11_0" dir="r" state="m"/>
    <connection from="8034799#6" to="-8034799#6" fromLane="1" toLane="1" via=":cluster_26153656_34673725_12_0" dir="T" state="m"/>
    <connection from="9363503#0" to="9363503#1" fromLane="1" toLane="1" via=":1356130740_0_0" dir="s" state="M"/>
    <connection from="9363503#1" to="7745711#1" fromLane="1" toLane="1" via=":62004677_1_0" dir="r" state="="/>

    <connection from=":1192507866_0" to="-26384298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1192507866_1" to="103268088#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130728_0" to="121068764" fromLane="0" toLane="0" via=":1356130728_5_0" dir="l" state="m"/>
    <connection from=":1356130728_5" to="121068764" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1356130728_1" to="166445412" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130728_1" to="166445412" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1356130728_3" to="166445412" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1356130728_4" to="121068764" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356130740_0" to="9363503#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130749_0" to="-121068764" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356130757_0" to="25363135#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130757_1" to="-25363135#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130767_0" to="121068763" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356130769_0" to="29136063#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1356130769_1" to="-121068763" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356130769_2" to="-121068763" fromLane="0" toLane="0" via=":1356130769_5_0" dir="l" state="m"/>
    <connection from=":1356130769_5" to="-121068763" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1356130769_3" to="29136063#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130769_3" to="29136063#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1356135510_0" to="-121069898#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135514_0" to="-206498911#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356135514_1" to="206498911#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356135515_0" to="-103268088#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356135515_1" to="103268088#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356135515_2" to="121069898#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135515_3" to="121069898#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356135515_4" to="-103268088#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135515_5" to="103268088#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135515_6" to="103268088#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135515_7" to="121069898#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356135515_8" to="-103268088#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135516_0" to="-121069898#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135516_1" to="121069898#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135516_2" to="121069898#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135516_3" to="-121069898#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1367507446_0" to="-122351619" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1367507447_0" to="122351619" fromLane="0" toLane="0" via=":1367507447_7_0" dir="l" state="m"/>
    <connection from=":1367507447_7" to="122351619" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1367507447_1" to="-8034799#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1367507447_2" to="8034799#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1367507447_3" to="122351619" fromLane="0" toLane="0" via=":1367507447_8_0" dir="r" state="m"/>
    <connection from=":1367507447_8" to="122351619" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":1367507447_4" to="-8034799#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1367507447_5" to="8034799#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1367507447_6" to="122351619" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1424270250_0" to="38167738#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424270250_1" to="-38167738#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424270251_0" to="-26562389#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270251_1" to="26562389#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1424270251_2" to="26562389#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270251_3" to="-26562389#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1424274807_0" to="38167738#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424274807_1" to="129014453" fromLane="0" toLane="0" via=":1424274807_7_0" dir="r" state="m"/>
    <connection from=":1424274807_7" to="129014453" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":1424274807_2" to="-38167738#6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1424274807_3" to="38167738#7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1424274807_4" to="129014453" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1424274807_5" to="129014453" fromLane="0" toLane="0" via=":1424274807_8_0" dir="l" state="m"/>
    <connection from=":1424274807_8" to="129014453" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1424274807_6" to="-38167738#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424274808_0" to="-129014453" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1476473555_0" to="-134220302" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1476473559_0" to="134220300" fromLane="0" toLane="0" via=":1476473559_7_0" dir="l" state="m"/>
    <connection from=":1476473559_7" to="134220300" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1476473559_1" to="-8034799#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473559_2" to="8034799#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473559_3" to="134220300" fromLane="0" toLane="0" via=":1476473559_8_0" dir="r" state="m"/>
    <connection from=":1476473559_8" to="134220300" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":1476473559_4" to="-8034799#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1476473559_5" to="8034799#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1476473559_6" to="134220300" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1476473561_0" to="-134220300" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1476473564_0" to="134220302" fromLane="0" toLane="0" via=":1476473564_7_0" dir="l" state="m"/>
    <connection from=":1476473564_7" to="134220302" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1476473564_1" to="-8034799#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473564_2" to="8034799#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473564_3" to="134220302" fromLane="0" toLane="0" via=":1476473564_8_0" dir="r" state="m"/>
    <connection from=":1476473564_8" to="134220302" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":1476473564_4" to="-8034799#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1476473564_5" to="8034799#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1476473564_6" to="134220302" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1497216949_0" to="-136492644" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1497216952_0" to="136492644" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1713349266_0" to="64797654#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1713349266_0" to="64797654#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1757034233_0" to="22959383" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_0" to="165574143" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1771199559_1" to="33049407#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_2" to="64797654#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_3" to="-33049407#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_4" to="165574143" fromLane="0" toLane="1" via=":1771199559_16_0" dir="l" state="m"/>
    <connection from=":1771199559_16" to="165574143" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1771199559_5" to="33049407#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_6" to="64797654#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_7" to="-33049407#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_8" to="-33049407#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_9" to="165574143" fromLane="0" toLane="1" via=":1771199559_17_0" dir="r" state="m"/>
    <connection from=":1771199559_17" to="165574143" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1771199559_10" to="64797654#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_11" to="33049407#3" fromLane="0" toLane="1" via=":1771199559_18_0" dir="T" state="m"/>
    <connection from=":1771199559_18" to="33049407#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_12" to="33049407#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1771199559_13" to="64797654#6" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":1771199559_14" to="-33049407#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1771199559_15" to="165574143" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1835408176_0" to="-8034799#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1835408176_1" to="8034799#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1881838954_0" to="23335805#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_0" to="26384275#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_1" to="-26384275#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1894312954_2" to="-26384275#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_3" to="26384275#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":21613360_0" to="30425847#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":21613360_0" to="30425847#4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":247378375_0" to="25068700" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":247378385_0" to="-206498911#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247378385_1" to="-22959383" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":247378385_2" to="206498911#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":247378385_3" to="206498911#1" fromLane="0" toLane="1" via=":247378385_9_0" dir="l" state="m"/>
    <connection from=":247378385_9" to="206498911#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":247378385_4" to="-206498911#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":247378385_5" to="-22959383" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":247378385_6" to="-22959383" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":247378385_7" to="206498911#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247378385_8" to="-206498911#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":260700545_0" to="-24038534#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700545_1" to="26384298" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700545_2" to="24038534#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":260700545_3" to="24038534#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700545_4" to="-24038534#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700545_5" to="26384298" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":260700545_6" to="26384298" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700545_7" to="24038534#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700545_8" to="-24038534#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":260700546_0" to="-103268088#1" fromLane="0" toLane="0" via=":260700546_7_0" dir="l" state="m"/>
    <connection from=":260700546_7" to="-103268088#1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":260700546_1" to="-206498911#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260700546_2" to="206498911#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260700546_3" to="-103268088#1" fromLane="0" toLane="0" via=":260700546_8_0" dir="r" state="m"/>
    <connection from=":260700546_8" to="-103268088#1" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":260700546_4" to="-206498911#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":260700546_5" to="206498911#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260700546_6" to="-103268088#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":26153672_0" to="61734682#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26153672_0" to="61734682#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26153898_0" to="-206498911#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":26154191_0" to="33070760#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":26154200_0" to="7745711#0" fromLane="0" toLane="1" via=":26154200_3_0" dir="l" state="m"/>
    <connection from=":26154200_3" to="7745711#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":26154200_1" to="29136063#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26154200_1" to="29136063#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26155586_0" to="4314834#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26155586_0" to="4314834#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26155586_2" to="-108892340#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26189946_0" to="7782975#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":26189950_0" to="-7782975#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":26189950_1" to="7782975#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":26189950_2" to="26562389#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":26189950_3" to="26562389#0" fromLane="0" toLane="0" via=":26189950_7_0" dir="l" state="m"/>
    <connection from=":26189950_7" to="26562389#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":26189950_4" to="-7782975#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26189950_5" to="7782975#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26189950_6" to="26562389#0" fromLane="0" toLane="0" via=":26189950_8_0" dir="r" state="m"/>
    <connection from=":26189950_8" to="26562389#0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":26193288_0" to="64797654#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26193288_0" to="64797654#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26193288_2" to="64797654#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26193288_2" to="64797654#2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":264778809_0" to="24396404" fromLane="0" toLane="0" via=":264778809_7_0" dir="l" state="m"/>
    <connection from=":264778809_7" to="24396404" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":264778809_1" to="33070760#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":264778809_2" to="-33070760#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":264778809_3" to="24396404" fromLane="0" toLane="0" via=":264778809_8_0" dir="r" state="m"/>
    <connection from=":264778809_8" to="24396404" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":264778809_4" to="33070760#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":264778809_5" to="-33070760#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":264778809_6" to="24396404" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":264778811_0" to="7745711#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":264778811_1" to="-24396404" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":264778811_2" to="7745711#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":264778811_3" to="-24396404" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":266777507_0" to="33049407#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_1" to="64797654#10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266777507_2" to="-33049407#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":266777507_3" to="33049407#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_4" to="64797654#10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_5" to="-33049407#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":266777507_6" to="-33049407#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_7" to="64797654#10" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":266777507_8" to="33049407#7" fromLane="0" toLane="1" via=":266777507_9_0" dir="T" state="m"/>
    <connection from=":266777507_9" to="33049407#7" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964106_0" to="38167738#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964106_1" to="-7782975#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_2" to="-25068137" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964106_3" to="7782975#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964106_4" to="7782975#3" fromLane="0" toLane="1" via=":269964106_16_0" dir="l" state="m"/>
    <connection from=":269964106_16" to="7782975#3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":269964106_5" to="38167738#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_6" to="-7782975#2" fromLane="0" toLane="1" via=":269964106_17_0" dir="r" state="m"/>
    <connection from=":269964106_17" to="-7782975#2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":269964106_7" to="-25068137" fromLane="0" toLane="1" via=":269964106_18_0" dir="T" state="m"/>
    <connection from=":269964106_18" to="-25068137" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":269964106_8" to="-25068137" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964106_9" to="7782975#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_10" to="38167738#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964106_11" to="-7782975#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964106_12" to="-7782975#2" fromLane="0" toLane="1" via=":269964106_19_0" dir="l" state="m"/>
    <connection from=":269964106_19" to="-7782975#2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":269964106_13" to="-25068137" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_14" to="7782975#3" fromLane="0" toLane="1" via=":269964106_20_0" dir="r" state="m"/>
    <connection from=":269964106_20" to="7782975#3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":269964106_15" to="38167738#0" fromLane="0" toLane="1" via=":269964106_21_0" dir="T" state="m"/>
    <connection from=":269964106_21" to="38167738#0" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":269964108_0" to="25068137" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_0" to="33049407#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_1" to="64797654#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_2" to="-38167741#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964113_3" to="-33049407#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_4" to="33049407#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_5" to="64797654#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_5" to="64797654#7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_7" to="-38167741#5" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":269964113_8" to="-33049407#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_9" to="-33049407#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964113_10" to="33049407#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964113_11" to="64797654#7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964113_12" to="-38167741#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_13" to="-38167741#5" fromLane="0" toLane="1" via=":269964113_17_0" dir="l" state="m"/>
    <connection from=":269964113_17" to="-38167741#5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":269964113_14" to="-33049407#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_15" to="64797654#7" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_16" to="33049407#4" fromLane="0" toLane="1" via=":269964113_18_0" dir="T" state="m"/>
    <connection from=":269964113_18" to="33049407#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":270703391_0" to="7745716#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":270703391_1" to="27059110#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":270703391_2" to="7745716#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270703391_3" to="27059110#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":270703437_0" to="7745716#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":270703437_1" to="-27059110#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":270703437_2" to="7745716#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270703437_3" to="-27059110#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":271359580_0" to="30425847#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":271359580_1" to="-24038534#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":271359580_2" to="-24038534#1" fromLane="0" toLane="0" via=":271359580_5_0" dir="l" state="m"/>
    <connection from=":271359580_5" to="-24038534#1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":271359580_3" to="30425847#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":271359580_3" to="30425847#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":27557122_0" to="-5229164#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":27557127_0" to="33049407#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":27557127_1" to="64797654#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27557127_2" to="33049438#0" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":27557127_3" to="33049438#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":27557127_4" to="64797654#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":27557127_5" to="33049407#0" fromLane="0" toLane="1" via=":27557127_6_0" dir="T" state="m"/>
    <connection from=":27557127_6" to="33049407#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":276419026_0" to="25363135#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":276419026_1" to="-25363135#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":276419026_2" to="-25363135#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":276419026_3" to="25363135#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":276419026_4" to="25363135#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":276419026_5" to="-25363135#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":277697623_0" to="50005239#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":277697623_1" to="-25485133#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697623_2" to="25485133#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697623_3" to="25485133#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697623_4" to="50005239#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":277697623_5" to="-25485133#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697623_6" to="-25485133#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":277697623_7" to="25485133#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":277697623_8" to="50005239#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697625_0" to="-25485133#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697625_1" to="25485133#1" fromLane="0" toLane="0" via=":277697625_4_0" dir="T" state="m"/>
    <connection from=":277697625_4" to="25485133#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697625_2" to="25485133#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697625_3" to="-25485133#0" fromLane="0" toLane="0" via=":277697625_5_0" dir="T" state="m"/>
    <connection from=":277697625_5" to="-25485133#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697630_0" to="25485133#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697630_1" to="-25485133#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697630_2" to="-25485133#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697630_3" to="25485133#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697633_0" to="-5088373#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":277697633_1" to="-50005239#2" fromLane="0" toLane="0" via=":277697633_7_0" dir="r" state="m"/>
    <connection from=":277697633_7" to="-50005239#2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":277697633_2" to="5088373#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":277697633_3" to="-5088373#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":277697633_4" to="-50005239#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697633_5" to="-50005239#2" fromLane="0" toLane="0" via=":277697633_8_0" dir="l" state="m"/>
    <connection from=":277697633_8" to="-50005239#2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":277697633_6" to="5088373#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":278878848_0" to="5724308#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":278878848_1" to="-5724308#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":28142772_0" to="166445406" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":28142772_1" to="5237595" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":28142772_2" to="5237595" fromLane="0" toLane="1" via=":28142772_5_0" dir="l" state="m"/>
    <connection from=":28142772_5" to="5237595" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":28142772_3" to="166445406" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":28142772_3" to="166445406" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":289047459_0" to="26384237#0" fromLane="0" toLane="0" via=":289047459_5_0" dir="l" state="m"/>
    <connection from=":289047459_5" to="26384237#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":289047459_1" to="23209601#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":289047459_1" to="23209601#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":289047459_3" to="23209601#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":289047459_4" to="26384237#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047549_0" to="-26384237#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":289047549_1" to="-26384237#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047549_2" to="26384237#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047549_3" to="26384237#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047549_4" to="-26384237#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047549_5" to="-26384237#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047549_6" to="-26384237#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":289047549_7" to="26384237#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047549_8" to="-26384237#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047648_0" to="7745716#6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":289047648_1" to="26384275#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047648_2" to="26384275#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":289047648_3" to="7745716#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":289047670_0" to="-26384275#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185143_0" to="38167738#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":291185143_1" to="-38167738#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":291185143_2" to="-26562389#5" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185143_3" to="-26562389#5" fromLane="0" toLane="0" via=":291185143_7_0" dir="l" state="m"/>
    <connection from=":291185143_7" to="-26562389#5" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":291185143_4" to="38167738#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185143_5" to="-38167738#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185143_6" to="-26562389#5" fromLane="0" toLane="0" via=":291185143_8_0" dir="r" state="m"/>
    <connection from=":291185143_8" to="-26562389#5" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":291185148_0" to="-26562391#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185192_0" to="26562389#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185192_1" to="26562396" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185192_2" to="-26562389#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185192_3" to="-26562389#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185192_4" to="26562389#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185192_5" to="26562396" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185192_6" to="26562396" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185192_7" to="-26562389#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185192_8" to="26562389#4" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185194_0" to="26562391#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185194_1" to="-26562391#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185194_2" to="-26562396" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185194_3" to="-26562396" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185194_4" to="26562391#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185194_5" to="-26562391#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185194_6" to="-26562391#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185194_7" to="-26562396" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185194_8" to="26562391#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185195_0" to="26562391#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185195_1" to="-26562389#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185195_2" to="26562389#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185195_3" to="26562389#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185195_4" to="26562391#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185195_5" to="-26562389#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185195_6" to="-26562389#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185195_7" to="26562389#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185195_8" to="26562391#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185409_0" to="26562404#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185409_1" to="26562389#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185409_2" to="-26562389#4" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185409_3" to="-26562389#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185409_4" to="26562404#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185409_5" to="26562389#5" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185409_6" to="26562389#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185409_7" to="-26562389#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185409_8" to="26562404#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185412_0" to="38167738#8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":291185412_1" to="-38167738#7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":291185412_2" to="-26562404#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185412_3" to="-26562404#2" fromLane="0" toLane="0" via=":291185412_7_0" dir="l" state="m"/>
    <connection from=":291185412_7" to="-26562404#2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":291185412_4" to="38167738#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185412_5" to="-38167738#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185412_6" to="-26562404#2" fromLane="0" toLane="0" via=":291185412_8_0" dir="r" state="m"/>
    <connection from=":291185412_8" to="-26562404#2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":293667015_0" to="26773163" fromLane="0" toLane="0" via=":293667015_3_0" dir="l" state="m"/>
    <connection from=":293667015_3" to="26773163" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":293667015_1" to="23207363#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293667015_1" to="23207363#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":293695864_0" to="38167738#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293695864_1" to="26775981#0" fromLane="0" toLane="0" via=":293695864_7_0" dir="r" state="m"/>
    <connection from=":293695864_7" to="26775981#0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":293695864_2" to="-38167738#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":293695864_3" to="38167738#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":293695864_4" to="26775981#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293695864_5" to="26775981#0" fromLane="0" toLane="0" via=":293695864_8_0" dir="l" state="m"/>
    <connection from=":293695864_8" to="26775981#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":293695864_6" to="-38167738#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293695883_0" to="-26775981#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696006_0" to="26775981#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696006_1" to="26775984" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696006_2" to="-26775981#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696006_3" to="-26775981#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696006_4" to="26775981#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696006_5" to="26775984" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696006_6" to="26775984" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696006_7" to="-26775981#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696006_8" to="26775981#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696007_0" to="-26775984" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696234_0" to="26775981#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696234_1" to="26776014#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696234_2" to="-26775981#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696234_3" to="-26775981#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696234_4" to="26775981#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696234_5" to="26776014#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696234_6" to="26776014#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696234_7" to="-26775981#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696234_8" to="26775981#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696352_0" to="-26776014#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696352_1" to="26776014#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696352_2" to="36943296#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696352_3" to="36943296#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696352_4" to="-26776014#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696352_5" to="26776014#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696352_6" to="26776014#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696352_7" to="36943296#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696352_8" to="-26776014#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696354_0" to="-31288488" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696354_1" to="26776014#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696354_2" to="-26776014#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696354_3" to="-26776014#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696354_4" to="-31288488" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696354_5" to="26776014#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696354_6" to="26776014#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696354_7" to="-26776014#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696354_8" to="-31288488" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696356_0" to="-26776014#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696356_1" to="26776014#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696356_2" to="26776014#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696356_3" to="-26776014#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696357_0" to="-26776014#4" fromLane="0" toLane="0" via=":293696357_7_0" dir="l" state="m"/>
    <connection from=":293696357_7" to="-26776014#4" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":293696357_1" to="-7782975#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696357_2" to="7782975#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696357_3" to="-26776014#4" fromLane="0" toLane="0" via=":293696357_8_0" dir="r" state="m"/>
    <connection from=":293696357_8" to="-26776014#4" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":293696357_4" to="-7782975#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":293696357_5" to="7782975#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":293696357_6" to="-26776014#4" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696530_0" to="38167738#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696530_1" to="26776026#0" fromLane="0" toLane="0" via=":293696530_7_0" dir="r" state="m"/>
    <connection from=":293696530_7" to="26776026#0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":293696530_2" to="-38167738#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":293696530_3" to="38167738#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":293696530_4" to="26776026#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696530_5" to="26776026#0" fromLane="0" toLane="0" via=":293696530_8_0" dir="l" state="m"/>
    <connection from=":293696530_8" to="26776026#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":293696530_6" to="-38167738#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696556_0" to="-26776026#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696558_0" to="26776032" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696558_1" to="26776026#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696558_2" to="-26776026#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696558_3" to="-26776026#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696558_4" to="26776032" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696558_5" to="26776026#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696558_6" to="26776026#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696558_7" to="-26776026#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696558_8" to="26776032" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696602_0" to="-26776032" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":296893556_0" to="7745716#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":296893556_1" to="-27059094" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":296893556_2" to="-27059094" fromLane="0" toLane="0" via=":296893556_4_0" dir="l" state="m"/>
    <connection from=":296893556_4" to="-27059094" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":296893556_3" to="7745716#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":296924344_0" to="4314834#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":296924344_0" to="4314834#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":339975562_0" to="30738461" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":34673586_0" to="23209601#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34673586_0" to="23209601#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":34677652_0" to="-4304448#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677652_1" to="206498911#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677652_2" to="8034799#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677652_3" to="8034799#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677652_4" to="-4304448#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677652_5" to="206498911#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677652_6" to="206498911#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677652_7" to="8034799#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677652_8" to="-4304448#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677659_0" to="-8034799#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677659_1" to="24038534#0" fromLane="0" toLane="0" via=":34677659_7_0" dir="r" state="m"/>
    <connection from=":34677659_7" to="24038534#0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":34677659_2" to="8034799#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677659_3" to="-8034799#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677659_4" to="24038534#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":34677659_5" to="24038534#0" fromLane="0" toLane="0" via=":34677659_8_0" dir="l" state="m"/>
    <connection from=":34677659_8" to="24038534#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":34677659_6" to="8034799#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677711_0" to="33070760#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677711_1" to="5088373#0" fromLane="0" toLane="1" via=":34677711_9_0" dir="r" state="m"/>
    <connection from=":34677711_9" to="5088373#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":34677711_2" to="-33070760#0" fromLane="0" toLane="1" via=":34677711_10_0" dir="T" state="m"/>
    <connection from=":34677711_10" to="-33070760#0" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":34677711_3" to="-33070760#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677711_4" to="33070760#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677711_5" to="5088373#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677711_6" to="5088373#0" fromLane="0" toLane="1" via=":34677711_11_0" dir="l" state="m"/>
    <connection from=":34677711_11" to="5088373#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":34677711_7" to="-33070760#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677711_8" to="33070760#1" fromLane="0" toLane="1" via=":34677711_12_0" dir="T" state="m"/>
    <connection from=":34677711_12" to="33070760#1" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":34677731_0" to="8013387" fromLane="0" toLane="1" via=":34677731_9_0" dir="l" state="m"/>
    <connection from=":34677731_9" to="8013387" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":34677731_1" to="-5088373#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677731_2" to="5088373#1" fromLane="0" toLane="1" via=":34677731_10_0" dir="T" state="m"/>
    <connection from=":34677731_10" to="5088373#1" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":34677731_3" to="5088373#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677731_4" to="8013387" fromLane="0" toLane="1" via=":34677731_11_0" dir="r" state="m"/>
    <connection from=":34677731_11" to="8013387" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":34677731_5" to="-5088373#0" fromLane="0" toLane="1" via=":34677731_12_0" dir="T" state="m"/>
    <connection from=":34677731_12" to="-5088373#0" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":34677731_6" to="-5088373#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677731_7" to="5088373#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677731_8" to="8013387" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677738_0" to="-8013387" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":348042902_0" to="31288488" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":34814866_0" to="159243113" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_1" to="5229164#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_2" to="-165574143" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_3" to="-5229164#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34814866_4" to="-5229164#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_5" to="159243113" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_6" to="5229164#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_7" to="-165574143" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34814866_8" to="-165574143" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_9" to="-5229164#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_10" to="159243113" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_11" to="5229164#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34814866_12" to="5229164#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_13" to="-165574143" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_14" to="-5229164#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_15" to="159243113" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34814874_0" to="5229164#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":35510535_0" to="-5088373#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":35651461_0" to="25363135#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":35651461_1" to="7745716#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":35651461_2" to="-33070760#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":35651461_3" to="7745716#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":35651461_4" to="-33070760#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":35651461_5" to="25363135#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36745051_0" to="64797654#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36745051_1" to="-33049407#7" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36745051_2" to="64797654#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36745051_2" to="64797654#11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":36745051_4" to="-33049407#7" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36854115_0" to="38167741#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36854115_1" to="-38167741#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":36854115_2" to="5237597" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":36854115_3" to="5237597" fromLane="0" toLane="0" via=":36854115_7_0" dir="l" state="m"/>
    <connection from=":36854115_7" to="5237597" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":36854115_4" to="38167741#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854115_5" to="-38167741#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854115_6" to="5237597" fromLane="0" toLane="0" via=":36854115_8_0" dir="r" state="m"/>
    <connection from=":36854115_8" to="5237597" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":36854116_0" to="38167741#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36854116_1" to="-38167741#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":36854116_2" to="-5237595" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36854116_3" to="-5237595" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36854116_4" to="38167741#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854116_5" to="-38167741#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36854116_6" to="-38167741#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854116_7" to="-5237595" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":36854116_8" to="38167741#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36854120_0" to="-5237597" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":378917495_0" to="33049407#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_1" to="64797654#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378917495_2" to="-33049407#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":378917495_3" to="33049407#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_4" to="64797654#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_5" to="-33049407#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":378917495_6" to="-33049407#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_7" to="64797654#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":378917495_8" to="33049407#1" fromLane="0" toLane="1" via=":378917495_9_0" dir="T" state="m"/>
    <connection from=":378917495_9" to="33049407#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":429587898_0" to="-26776014#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587898_1" to="26776014#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587898_2" to="36943288#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587898_3" to="36943288#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587898_4" to="-26776014#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587898_5" to="26776014#4" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587898_6" to="26776014#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587898_7" to="36943288#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587898_8" to="-26776014#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587899_0" to="26775981#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587899_1" to="-36943301" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587899_2" to="-26775981#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587899_3" to="-26775981#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587899_4" to="26775981#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587899_5" to="-36943301" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587899_6" to="-36943301" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587899_7" to="-26775981#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587899_8" to="26775981#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587900_0" to="36943292#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587900_1" to="-36943288#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587900_2" to="-36943292#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587900_3" to="-36943292#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587900_4" to="36943292#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587900_5" to="-36943288#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587900_6" to="-36943288#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587900_7" to="-36943292#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587900_8" to="36943292#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587907_0" to="36943292#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587908_0" to="-36943292#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587921_0" to="-36943296#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587940_0" to="36943301" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":43242031_0" to="5724308#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":43242031_1" to="33070760#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242031_2" to="-33070760#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":43242031_3" to="-33070760#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242031_4" to="5724308#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242031_5" to="33070760#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":43242031_6" to="33070760#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":43242031_7" to="-33070760#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242031_8" to="5724308#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":43242035_0" to="29136063#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":43242035_1" to="-5724308#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":43242035_2" to="-5724308#2" fromLane="0" toLane="1" via=":43242035_5_0" dir="l" state="m"/>
    <connection from=":43242035_5" to="-5724308#2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":43242035_3" to="29136063#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242035_3" to="29136063#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":43242043_0" to="33049438#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":43242043_1" to="5724307" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":43242043_2" to="5724307" fromLane="0" toLane="1" via=":43242043_5_0" dir="l" state="m"/>
    <connection from=":43242043_5" to="5724307" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":43242043_3" to="33049438#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242043_3" to="33049438#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":436828502_0" to="38167738#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":436828502_1" to="-38167738#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696682_0" to="38167738#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696682_1" to="-38167738#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696683_0" to="61734682#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696683_0" to="61734682#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":440765481_0" to="37601918" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":440765481_1" to="-26562389#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440765481_2" to="26562389#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":440765481_3" to="26562389#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440765481_4" to="37601918" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":440765481_5" to="-26562389#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":440765481_6" to="-26562389#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":440765481_7" to="26562389#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":440765481_8" to="37601918" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":440765482_0" to="-37601918" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839527_0" to="-37752125#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839527_1" to="26562404#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839527_2" to="-26562404#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839527_3" to="-26562404#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839527_4" to="-37752125#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839527_5" to="26562404#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839527_6" to="26562404#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839527_7" to="-26562404#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839527_8" to="-37752125#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839529_0" to="37752125#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839529_1" to="26562404#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839529_2" to="-26562404#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839529_3" to="-26562404#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839529_4" to="37752125#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839529_5" to="26562404#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839529_6" to="26562404#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839529_7" to="-26562404#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839529_8" to="37752125#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839558_0" to="-37752125#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839558_1" to="37752125#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839558_2" to="37752125#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839558_3" to="-37752125#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":445100348_0" to="-25068700" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":467011002_0" to="-8034799#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":467011002_1" to="8034799#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":467011004_0" to="4314834#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":467011004_0" to="4314834#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":467106195_0" to="27059110#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467106195_1" to="-27059110#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":467106195_2" to="-27059110#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467106195_3" to="27059110#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":480440288_0" to="33049407#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_1" to="64797654#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480440288_2" to="-33049407#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":480440288_3" to="33049407#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_4" to="64797654#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_5" to="-33049407#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":480440288_6" to="-33049407#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_7" to="64797654#8" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":480440288_8" to="33049407#5" fromLane="0" toLane="1" via=":480440288_9_0" dir="T" state="m"/>
    <connection from=":480440288_9" to="33049407#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":48999923_0" to="23335805#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53251264_0" to="-7782975#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53251264_1" to="108892340#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":560140373_0" to="30425847#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":560140373_1" to="44068783" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":560140373_2" to="44068783" fromLane="0" toLane="0" via=":560140373_5_0" dir="l" state="m"/>
    <connection from=":560140373_5" to="44068783" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":560140373_3" to="30425847#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":560140373_3" to="30425847#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":560140375_0" to="-44068783" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":564631546_0" to="44419041" fromLane="0" toLane="0" via=":564631546_7_0" dir="l" state="m"/>
    <connection from=":564631546_7" to="44419041" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":564631546_1" to="-108892340#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":564631546_2" to="108892340#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":564631546_3" to="44419041" fromLane="0" toLane="0" via=":564631546_8_0" dir="r" state="m"/>
    <connection from=":564631546_8" to="44419041" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":564631546_4" to="-108892340#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":564631546_5" to="108892340#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":564631546_6" to="44419041" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":564631547_0" to="-44419041" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":59824154_0" to="33049407#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_1" to="64797654#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824154_2" to="-33049407#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824154_3" to="33049407#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_4" to="64797654#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_5" to="-33049407#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824154_6" to="-33049407#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_7" to="64797654#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824154_8" to="33049407#2" fromLane="0" toLane="1" via=":59824154_9_0" dir="T" state="m"/>
    <connection from=":59824154_9" to="33049407#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824195_0" to="33049407#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_1" to="64797654#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824195_2" to="-33049407#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824195_3" to="33049407#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_4" to="64797654#9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_5" to="-33049407#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824195_6" to="-33049407#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_7" to="64797654#9" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824195_8" to="33049407#6" fromLane="0" toLane="1" via=":59824195_9_0" dir="T" state="m"/>
    <connection from=":59824195_9" to="33049407#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":62004677_0" to="7745711#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":62004677_1" to="7745711#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":622336960_0" to="-50005239#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336960_1" to="50005239#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":622336960_2" to="50005239#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336960_3" to="-50005239#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":622336968_0" to="-50005239#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336968_1" to="50005239#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":622336968_2" to="50005239#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336968_3" to="-50005239#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":622336990_0" to="-5088373#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336990_1" to="5088373#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336999_0" to="-5088373#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336999_1" to="5088373#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":63357043_0" to="-159243113" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":634580663_0" to="7745716#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":634580664_0" to="7745716#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":634580664_1" to="27059094" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":634580664_2" to="27059094" fromLane="0" toLane="0" via=":634580664_4_0" dir="l" state="m"/>
    <connection from=":634580664_4" to="27059094" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":634580664_3" to="7745716#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":667901703_0" to="-36943288#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_1" to="36943288#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":667901703_2" to="36943288#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_3" to="-36943288#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":667901708_0" to="-36943296#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901708_1" to="36943296#1" fromLane="0" toLane="0" via=":667901708_4_0" dir="T" state="m"/>
    <connection from=":667901708_4" to="36943296#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":667901708_2" to="36943296#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901708_3" to="-36943296#0" fromLane="0" toLane="0" via=":667901708_5_0" dir="T" state="m"/>
    <connection from=":667901708_5" to="-36943296#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":667901709_0" to="-7782975#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":667901709_1" to="7782975#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70936994_0" to="5724308#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70936994_1" to="9363503#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":70936994_2" to="-5724308#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":70936994_3" to="9363503#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":70936994_4" to="-5724308#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70936994_5" to="5724308#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":765703076_0" to="23335805#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":806390749_0" to="-26384237#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":806390749_1" to="26384237#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135516_0" to="26384275#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135516_1" to="-26384275#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":853135516_2" to="-26384275#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135516_3" to="26384275#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_0" to="29136063#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_20_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_20" to="29136063#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_1" to="23207363#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_1" to="23207363#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_3" to="23204862" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_21_0" dir="r" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_21" to="23204862" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_4" to="30425847#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_22_0" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_22" to="30425847#0" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_5" to="30425847#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_23_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_23" to="30425847#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_6" to="29136063#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_6" to="29136063#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_8" to="23207363#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_24_0" dir="r" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_24" to="23207363#0" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_9" to="23204862" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_25_0" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_25" to="23204862" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_10" to="23204862" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_26_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_26" to="23204862" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_11" to="30425847#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_11" to="30425847#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_13" to="29136063#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_27_0" dir="r" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_27" to="29136063#0" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_14" to="23207363#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_28_0" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_28" to="23207363#0" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_15" to="23207363#0" fromLane="0" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_29_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_29" to="23207363#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_16" to="23204862" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_16" to="23204862" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_18" to="30425847#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_30_0" dir="r" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_30" to="30425847#0" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_19" to="29136063#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_31_0" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_31" to="29136063#0" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_26153648_34043448_0" to="4314834#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153648_34043448_1" to="206498903" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_26153648_34043448_2" to="4304448#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_26153648_34043448_3" to="4304448#1" fromLane="0" toLane="1" via=":cluster_26153648_34043448_11_0" dir="l" state="m"/>
    <connection from=":cluster_26153648_34043448_11" to="4304448#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_26153648_34043448_4" to="4314834#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_4" to="4314834#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_6" to="206498903" fromLane="0" toLane="2" via=":cluster_26153648_34043448_12_0" dir="T" state="m"/>
    <connection from=":cluster_26153648_34043448_12" to="206498903" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_26153648_34043448_7" to="206498903" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_7" to="206498903" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_9" to="4304448#1" fromLane="0" toLane="1" via=":cluster_26153648_34043448_13_0" dir="r" state="m"/>
    <connection from=":cluster_26153648_34043448_13" to="4304448#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_26153648_34043448_10" to="4314834#1" fromLane="0" toLane="2" via=":cluster_26153648_34043448_14_0" dir="T" state="m"/>
    <connection from=":cluster_26153648_34043448_14" to="4314834#1" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_26153656_34673725_0" to="23209601#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_1" to="-8034799#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_2" to="30425847#1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_3" to="-25363135#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_26153656_34673725_4" to="-25363135#2" fromLane="0" toLane="1" via=":cluster_26153656_34673725_18_0" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_18" to="-25363135#2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_5" to="23209601#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_5" to="23209601#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_7" to="-8034799#6" fromLane="0" toLane="1" via=":cluster_26153656_34673725_19_0" dir="r" state="m"/>
    <connection from=":cluster_26153656_34673725_19" to="-8034799#6" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_26153656_34673725_8" to="30425847#1" fromLane="0" toLane="2" via=":cluster_26153656_34673725_20_0" dir="T" state="m"/>
    <connection from=":cluster_26153656_34673725_20" to="30425847#1" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_26153656_34673725_9" to="30425847#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_10" to="-25363135#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_11" to="23209601#3" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_12" to="-8034799#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_26153656_34673725_13" to="-8034799#6" fromLane="0" toLane="1" via=":cluster_26153656_34673725_21_0" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_21" to="-8034799#6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_14" to="30425847#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_14" to="30425847#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_16" to="-25363135#2" fromLane="0" toLane="1" via=":cluster_26153656_34673725_22_0" dir="r" state="m"/>
    <connection from=":cluster_26153656_34673725_22" to="-25363135#2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_26153656_34673725_17" to="23209601#3" fromLane="0" toLane="2" via=":cluster_26153656_34673725_23_0" dir="T" state="m"/>
    <connection from=":cluster_26153656_34673725_23" to="23209601#3" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_269964112_269964114_0" to="38167741#1" fromLane="0" toLane="1" via=":cluster_269964112_269964114_18_0" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_18" to="38167741#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_1" to="23207363#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_1" to="23207363#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_3" to="-38167738#8" fromLane="0" toLane="1" via=":cluster_269964112_269964114_19_0" dir="r" state="m"/>
    <connection from=":cluster_269964112_269964114_19" to="-38167738#8" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_269964112_269964114_4" to="61734682#2" fromLane="0" toLane="2" via=":cluster_269964112_269964114_20_0" dir="T" state="m"/>
    <connection from=":cluster_269964112_269964114_20" to="61734682#2" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_269964112_269964114_5" to="61734682#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_269964112_269964114_6" to="38167741#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_7" to="23207363#1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_8" to="-38167738#8" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_269964112_269964114_9" to="-38167738#8" fromLane="0" toLane="1" via=":cluster_269964112_269964114_21_0" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_21" to="-38167738#8" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_10" to="61734682#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_10" to="61734682#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_12" to="38167741#1" fromLane="0" toLane="1" via=":cluster_269964112_269964114_22_0" dir="r" state="m"/>
    <connection from=":cluster_269964112_269964114_22" to="38167741#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_269964112_269964114_13" to="23207363#1" fromLane="0" toLane="2" via=":cluster_269964112_269964114_23_0" dir="T" state="m"/>
    <connection from=":cluster_269964112_269964114_23" to="23207363#1" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_269964112_269964114_14" to="23207363#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_269964112_269964114_15" to="-38167738#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_16" to="61734682#2" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_17" to="38167741#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_339975567_43242046_0" to="38167741#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_339975567_43242046_1" to="-30738461" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_2" to="-38167741#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_339975567_43242046_3" to="-5724307" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_339975567_43242046_4" to="-5724307" fromLane="0" toLane="1" via=":cluster_339975567_43242046_16_0" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_16" to="-5724307" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_5" to="38167741#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_6" to="-30738461" fromLane="0" toLane="0" via=":cluster_339975567_43242046_17_0" dir="r" state="m"/>
    <connection from=":cluster_339975567_43242046_17" to="-30738461" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":cluster_339975567_43242046_7" to="-38167741#3" fromLane="0" toLane="1" via=":cluster_339975567_43242046_18_0" dir="T" state="m"/>
    <connection from=":cluster_339975567_43242046_18" to="-38167741#3" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":cluster_339975567_43242046_8" to="-38167741#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_339975567_43242046_9" to="-5724307" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_10" to="38167741#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_339975567_43242046_11" to="-30738461" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":cluster_339975567_43242046_12" to="-30738461" fromLane="0" toLane="0" via=":cluster_339975567_43242046_19_0" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_19" to="-30738461" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_13" to="-38167741#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_14" to="-5724307" fromLane="0" toLane="1" via=":cluster_339975567_43242046_20_0" dir="r" state="m"/>
    <connection from=":cluster_339975567_43242046_20" to="-5724307" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_339975567_43242046_15" to="38167741#5" fromLane="0" toLane="1" via=":cluster_339975567_43242046_21_0" dir="T" state="m"/>
    <connection from=":cluster_339975567_43242046_21" to="38167741#5" fromLane="0" toLane="1" dir="T" state="m"/>

    <connection from=":1356130726_w0" to="-121068765" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="121068765" to=":1356130726_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130728_c0" to=":1356130728_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130728_w0" to=":1356130728_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="23209601#3" to=":1356130728_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130728_w1" to="166445412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130740_c0" to=":1356130740_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130740_w1" to="121068765" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130740_w2" to=":1356130740_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1356130740_w2" to="9363503#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="9363503#0" to=":1356130740_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_c0" to=":1356130757_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_w0" to="25363135#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25363135#1" to=":1356130757_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_w1" to=":1356130757_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1356130757_w1" to="-25363135#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-121068757" to=":1356130757_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_w2" to="121068757" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25363135#2" to=":1356130757_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130762_w0" to="-121068757" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="121068757" to=":1356130762_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130769_c0" to=":1356130769_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130769_w0" to=":1356130769_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="29136063#0" to=":1356130769_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130769_w1" to="29136063#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135514_c0" to=":1356135514_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135514_w0" to="121069900" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-206498911#3" to=":1356135514_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135514_w1" to=":1356135514_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1356135514_w1" to="206498911#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="206498911#2" to=":1356135514_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135514_w2" to="-206498911#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-121069900" to=":1356135514_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_c0" to=":1367507447_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_c1" to=":1367507447_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_c2" to=":1367507447_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_w0" to=":1367507447_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-8034799#5" to=":1367507447_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_w1" to=":1367507447_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1367507447_w1" to="8034799#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8034799#4" to=":1367507447_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_w2" to=":1367507447_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1367507447_w2" to="-8034799#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270250_c0" to=":1424270250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270250_w0" to="38167738#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270250_w0" to="-129013950" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="129013950" to=":1424270250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#0" to=":1424270250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270250_w1" to=":1424270250_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1424270250_w1" to="-38167738#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#1" to=":1424270250_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270251_w0" to="129013950" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-129013950" to=":1424270251_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_c0" to=":1424274807_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_c1" to=":1424274807_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_c2" to=":1424274807_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_w0" to=":1424274807_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1424274807_w0" to="38167738#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#6" to=":1424274807_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_w1" to=":1424274807_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1424274807_w1" to="-38167738#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_w2" to=":1424274807_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-38167738#7" to=":1424274807_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_c0" to=":1476473559_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_c1" to=":1476473559_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_c2" to=":1476473559_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_w0" to=":1476473559_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-8034799#2" to=":1476473559_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_w1" to=":1476473559_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1476473559_w1" to="8034799#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8034799#1" to=":1476473559_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_w2" to=":1476473559_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1476473559_w2" to="-8034799#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_c0" to=":1476473564_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_c1" to=":1476473564_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_c2" to=":1476473564_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_w0" to=":1476473564_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-8034799#1" to=":1476473564_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_w1" to=":1476473564_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1476473564_w1" to="8034799#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8034799#0" to=":1476473564_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_w2" to=":1476473564_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1476473564_w2" to="-8034799#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1757034233_w0" to="22959383" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-22959383" to=":1757034233_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_c0" to=":1771199559_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_w0" to=":1771199559_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1771199559_w0" to="165574143" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#2" to=":1771199559_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_w1" to="-33049407#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#3" to=":1771199559_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_w2" to="33049407#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-165574143" to=":1771199559_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1778997184_w0" to="166445405" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="166445406" to=":1778997184_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1778997188_w0" to="166445407" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61734682#3" to=":1778997188_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1835408176_c0" to=":1835408176_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1835408176_w0" to="-8034799#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1835408176_w0" to="25952467" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25952467" to=":1835408176_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#3" to=":1835408176_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1835408176_w1" to=":1835408176_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1835408176_w1" to="8034799#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8034799#2" to=":1835408176_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1881108785_w0" to="177688397" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-177688397" to=":1881108785_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_w0" to="-179093197" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="179093197" to=":1894312954_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21613360_w0" to="30425847#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="30425847#3" to=":21613360_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247378375_w0" to="25068700" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25068700" to=":247378375_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247378385_c0" to=":247378385_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247378385_c1" to=":247378385_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247378385_w0" to=":247378385_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":247378385_w0" to="-206498911#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-206498911#1" to=":247378385_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247378385_w1" to=":247378385_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":247378385_w1" to="206498911#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="22959383" to=":247378385_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247378385_w2" to="-22959383" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="206498911#0" to=":247378385_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_w0" to="24038475#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_w0" to="-177688397" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="177688397" to=":260700116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-177688392" to=":260700116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_w1" to="177688392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_w1" to="-24038475#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24038475#0" to=":260700116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24038475#1" to=":260700116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_c0" to=":260700546_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_c1" to=":260700546_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_c2" to=":260700546_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_w0" to=":260700546_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-206498911#2" to=":260700546_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_w1" to=":260700546_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":260700546_w1" to="206498911#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="206498911#1" to=":260700546_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_w2" to=":260700546_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":260700546_w2" to="-206498911#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26153672_w0" to="61734682#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61734682#0" to=":26153672_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26153898_w0" to="-206498911#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="206498911#3" to=":26153898_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154191_w0" to="33070760#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33070760#0" to=":26154191_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154200_c0" to=":26154200_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154200_w0" to=":26154200_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26154200_w0" to="7745711#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="29136063#1" to=":26154200_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154200_w1" to="29136063#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_c0" to=":26155586_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_c1" to=":26155586_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_w0" to=":26155586_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26155586_w0" to="4314834#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="108892340#1" to=":26155586_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_w1" to="-108892340#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="206498903" to=":26155586_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_w2" to=":26155586_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26189946_w0" to="7782975#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7782975#0" to=":26189946_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_c0" to=":26189950_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_c1" to=":26189950_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_c2" to=":26189950_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_w0" to=":26189950_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-7782975#4" to=":26189950_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_w1" to=":26189950_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26189950_w1" to="7782975#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7782975#3" to=":26189950_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_w2" to=":26189950_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26189950_w2" to="-7782975#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_c0" to=":264778809_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_c1" to=":264778809_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_c2" to=":264778809_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_w0" to=":264778809_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="33070760#2" to=":264778809_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_w1" to=":264778809_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":264778809_w1" to="-33070760#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33070760#3" to=":264778809_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_w2" to=":264778809_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":264778809_w2" to="33070760#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778811_w0" to="7745711#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745711#1" to=":264778811_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266777507_w0" to="33049407#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#6" to=":266777507_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266777507_w1" to="-33049407#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#7" to=":266777507_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_c0" to=":269964106_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_c1" to=":269964106_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_c2" to=":269964106_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_c3" to=":269964106_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_w0" to=":269964106_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964106_w0" to="38167738#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7782975#3" to=":269964106_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_w1" to=":269964106_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964106_w1" to="7782975#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25068137" to=":269964106_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_w2" to=":269964106_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964106_w2" to="-25068137" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7782975#2" to=":269964106_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_w3" to=":269964106_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964106_w3" to="-7782975#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#0" to=":269964106_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964108_w0" to="25068137" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25068137" to=":269964108_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_c0" to=":269964113_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_w0" to="33049407#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#3" to=":269964113_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_w1" to="-33049407#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167741#5" to=":269964113_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_w2" to=":269964113_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964113_w2" to="-38167741#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#4" to=":269964113_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270703391_w0" to="7745716#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745716#2" to=":270703391_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270703437_w0" to="7745716#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745716#1" to=":270703437_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":271359580_c0" to=":271359580_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":271359580_w0" to="30425847#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":271359580_w1" to=":271359580_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="30425847#1" to=":271359580_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27557122_w0" to="-5229164#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5229164#1" to=":27557122_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27557127_w0" to="33049438#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#0" to=":27557127_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_c0" to=":276419026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_c1" to=":276419026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_c2" to=":276419026_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_w0" to=":276419026_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="25363135#0" to=":276419026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_w1" to=":276419026_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":276419026_w1" to="-25363135#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25363135#1" to=":276419026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_w2" to=":276419026_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":276419026_w2" to="25363135#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745711#2" to=":276419026_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310879_w0" to="-24038475#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310879_w0" to="24038475#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310879_w0" to="25446022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24038475#2" to=":277310879_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25446022" to=":277310879_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24038475#1" to=":277310879_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310886_w0" to="-25446022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25446022" to=":277310886_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697630_w0" to="-49047248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49047248" to=":277697630_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_c0" to=":277697633_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_c1" to=":277697633_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_c2" to=":277697633_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_w0" to=":277697633_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":277697633_w0" to="-5088373#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5088373#2" to=":277697633_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_w1" to=":277697633_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":277697633_w1" to="5088373#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_w2" to=":277697633_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="5088373#1" to=":277697633_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278878848_c0" to=":278878848_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278878848_w0" to="5724308#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278878848_w0" to="-24038475#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24038475#2" to=":278878848_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5724308#0" to=":278878848_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278878848_w1" to=":278878848_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":278878848_w1" to="-5724308#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5724308#1" to=":278878848_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_c0" to=":28142772_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_w0" to="166445406" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5237595" to=":28142772_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_w1" to=":28142772_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":28142772_w1" to="5237595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049438#1" to=":28142772_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047459_c0" to=":289047459_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047459_w0" to=":289047459_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="23209601#1" to=":289047459_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047459_w1" to="23209601#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047648_c0" to=":289047648_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047648_w0" to="7745716#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047648_w1" to=":289047648_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="7745716#5" to=":289047648_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_c0" to=":291185143_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_c1" to=":291185143_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_c2" to=":291185143_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_w0" to=":291185143_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="38167738#4" to=":291185143_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_w1" to=":291185143_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":291185143_w1" to="-38167738#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#5" to=":291185143_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_w2" to=":291185143_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":291185143_w2" to="38167738#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_c0" to=":291185412_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_c1" to=":291185412_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_c2" to=":291185412_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_w0" to=":291185412_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="38167738#7" to=":291185412_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_w1" to=":291185412_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":291185412_w1" to="-38167738#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#8" to=":291185412_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_w2" to=":291185412_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":291185412_w2" to="38167738#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293667015_c0" to=":293667015_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293667015_w0" to=":293667015_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="23207363#1" to=":293667015_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293667015_w1" to="23207363#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_c0" to=":293695864_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_c1" to=":293695864_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_c2" to=":293695864_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_w0" to=":293695864_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293695864_w0" to="38167738#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#5" to=":293695864_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_w1" to=":293695864_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293695864_w1" to="-38167738#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_w2" to=":293695864_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-38167738#6" to=":293695864_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695883_w0" to="-31281702#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695883_w0" to="31281702#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="31281702#0" to=":293695883_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-31281702#1" to=":293695883_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_c0" to=":293696357_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_c1" to=":293696357_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_c2" to=":293696357_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_w0" to=":293696357_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-7782975#1" to=":293696357_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_w1" to=":293696357_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293696357_w1" to="7782975#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7782975#0" to=":293696357_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_w2" to=":293696357_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293696357_w2" to="-7782975#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_c0" to=":293696530_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_c1" to=":293696530_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_c2" to=":293696530_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_w0" to=":293696530_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293696530_w0" to="38167738#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#2" to=":293696530_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_w1" to=":293696530_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293696530_w1" to="-38167738#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_w2" to=":293696530_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-38167738#3" to=":293696530_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296893556_c0" to=":296893556_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296893556_w0" to="7745716#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296893556_w1" to=":296893556_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="7745716#4" to=":296893556_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296924344_w0" to="4314834#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296924344_w0" to="-25952467" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25952467" to=":296924344_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4314834#1" to=":296924344_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":307961022_w0" to="37415994" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37415994" to=":307961022_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":307961027_w0" to="-37593791#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37593791#1" to=":307961027_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34673586_w0" to="23209601#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23209601#0" to=":34673586_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677652_c0" to=":34677652_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677652_c1" to=":34677652_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677652_c2" to=":34677652_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677652_w0" to=":34677652_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677652_w0" to="-4304448#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#0" to=":34677652_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677652_w1" to=":34677652_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677652_w1" to="8034799#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-206498911#0" to=":34677652_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677652_w2" to=":34677652_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677652_w2" to="206498911#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4304448#1" to=":34677652_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_c0" to=":34677659_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_c1" to=":34677659_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_c2" to=":34677659_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_w0" to=":34677659_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677659_w0" to="-8034799#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#4" to=":34677659_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_w1" to=":34677659_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677659_w1" to="8034799#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_w2" to=":34677659_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="8034799#3" to=":34677659_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_c0" to=":34677711_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_c1" to=":34677711_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_c2" to=":34677711_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_w0" to=":34677711_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677711_w0" to="33070760#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_w0" to="24038475#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24038475#0" to=":34677711_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33070760#0" to=":34677711_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_w1" to=":34677711_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677711_w1" to="-33070760#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5088373#0" to=":34677711_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_w2" to=":34677711_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677711_w2" to="5088373#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33070760#1" to=":34677711_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_c0" to=":34677731_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_c1" to=":34677731_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_c2" to=":34677731_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_w0" to=":34677731_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677731_w0" to="8013387" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5088373#1" to=":34677731_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_w1" to=":34677731_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677731_w1" to="5088373#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_w1" to="5563258#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5563258#0" to=":34677731_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5088373#0" to=":34677731_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_w2" to=":34677731_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677731_w2" to="-5088373#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8013387" to=":34677731_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677738_w0" to="-8013387" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8013387" to=":34677738_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":348042902_w0" to="31281702#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-31281702#0" to=":348042902_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_c0" to=":34814866_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_c1" to=":34814866_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_c2" to=":34814866_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_c3" to=":34814866_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_w0" to=":34814866_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34814866_w0" to="159243113" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5229164#0" to=":34814866_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_w1" to=":34814866_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34814866_w1" to="-5229164#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="165574143" to=":34814866_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_w2" to=":34814866_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34814866_w2" to="-165574143" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5229164#1" to=":34814866_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_w3" to=":34814866_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34814866_w3" to="5229164#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-159243113" to=":34814866_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814874_w0" to="5229164#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5229164#0" to=":34814874_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35510535_w0" to="-5088373#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5088373#4" to=":35510535_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_c0" to=":35651461_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_c1" to=":35651461_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_c2" to=":35651461_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_w0" to=":35651461_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":35651461_w0" to="25363135#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33070760#3" to=":35651461_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_w1" to=":35651461_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":35651461_w1" to="-33070760#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_w2" to=":35651461_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":35651461_w2" to="7745716#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25363135#0" to=":35651461_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":363611097_w0" to="179093197" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-179093197" to=":363611097_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_c0" to=":36854115_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_c1" to=":36854115_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_c2" to=":36854115_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_w0" to=":36854115_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="38167741#1" to=":36854115_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_w1" to=":36854115_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854115_w1" to="-38167741#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167741#2" to=":36854115_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_w2" to=":36854115_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854115_w2" to="38167741#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_c0" to=":36854116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_c1" to=":36854116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_c2" to=":36854116_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_w0" to=":36854116_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854116_w0" to="38167741#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5237595" to=":36854116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_w1" to=":36854116_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854116_w1" to="-5237595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167741#2" to=":36854116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_w2" to=":36854116_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854116_w2" to="-38167741#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167741#3" to=":36854116_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378917495_w0" to="33049407#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#0" to=":378917495_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378917495_w1" to="-33049407#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#1" to=":378917495_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":381910193_w0" to="-31281702#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="31281702#1" to=":381910193_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587901_w0" to="36943289#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38306209" to=":429587901_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587901_w1" to="-38306209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-36943289#0" to=":429587901_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587902_w0" to="37601917" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587902_w0" to="36943289#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-36943289#1" to=":429587902_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="36943289#0" to=":429587902_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587902_w1" to="-36943289#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37601917" to=":429587902_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587903_w0" to="36943289#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587903_w0" to="37399606" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399606" to=":429587903_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="36943289#2" to=":429587903_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587903_w1" to="-36943289#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-36943289#3" to=":429587903_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587906_w0" to="38306209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="36943290" to=":429587906_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587906_w1" to="-36943290" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38306209" to=":429587906_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_c0" to=":43242031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_c1" to=":43242031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_c2" to=":43242031_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_w0" to=":43242031_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242031_w0" to="5724308#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33070760#1" to=":43242031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_w1" to=":43242031_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242031_w1" to="-33070760#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33070760#2" to=":43242031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_w2" to=":43242031_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242031_w2" to="33070760#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5724308#0" to=":43242031_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_c0" to=":43242035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_w0" to="29136063#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5724308#2" to=":43242035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_w1" to=":43242035_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242035_w1" to="-5724308#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="29136063#2" to=":43242035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_c0" to=":43242043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_w0" to="33049438#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5724307" to=":43242043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_w1" to=":43242043_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242043_w1" to="5724307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049438#0" to=":43242043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828486_w0" to="37399605" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828486_w0" to="-36943289#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="36943289#1" to=":436828486_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-36943289#2" to=":436828486_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828486_w1" to="36943289#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399605" to=":436828486_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828502_c0" to=":436828502_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828502_w0" to="38167738#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#1" to=":436828502_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828502_w1" to=":436828502_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":436828502_w1" to="-38167738#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399604#0" to=":436828502_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828502_w2" to="37399604#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#2" to=":436828502_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828505_w0" to="-37399604#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828505_w0" to="37399604#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828505_w0" to="-37399606" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399604#1" to=":436828505_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399606" to=":436828505_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399604#0" to=":436828505_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828507_w0" to="-37399605" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828507_w0" to="-37399604#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399604#2" to=":436828507_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399605" to=":436828507_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437327480_w0" to="37399604#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437327480_w0" to="-37399604#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399604#1" to=":437327480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37415994" to=":437327480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437327480_w1" to="-37415994" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399604#2" to=":437327480_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696681_w0" to="-38227185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38227185" to=":440696681_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696682_c0" to=":440696682_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696682_w0" to="38167738#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#3" to=":440696682_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696682_w1" to=":440696682_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":440696682_w1" to="-38167738#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37593790#0" to=":440696682_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696682_w2" to="37593790#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#4" to=":440696682_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696683_w0" to="61734682#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696683_w0" to="37593791#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37593791#0" to=":440696683_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61734682#2" to=":440696683_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839521_w0" to="37593791#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839521_w0" to="-37593791#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839521_w0" to="-37752126#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37752126#1" to=":442839521_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37593791#0" to=":442839521_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37593791#1" to=":442839521_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839558_w1" to="37752126#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37752126#0" to=":442839558_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839576_w0" to="37752126#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37752126#0" to=":442839576_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":445067630_w0" to="58149866#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-58149866#0" to=":445067630_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":445100348_w0" to="-25068700" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25068700" to=":445100348_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":450519041_w0" to="38227185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37593790#1" to=":450519041_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":450519041_w1" to="-37593790#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38227185" to=":450519041_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_c0" to=":467011002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_w0" to="-8034799#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_w0" to="39085064" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-39085064" to=":467011002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#6" to=":467011002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_w1" to=":467011002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":467011002_w1" to="8034799#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8034799#5" to=":467011002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011004_w0" to="4314834#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011004_w0" to="-39085064" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="39085064" to=":467011004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4314834#2" to=":467011004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467106195_w0" to="-25363167" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25363167" to=":467106195_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480440288_w0" to="33049407#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#4" to=":480440288_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480440288_w1" to="-33049407#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#5" to=":480440288_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":513585702_w0" to="-66654719#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="66654719#1" to=":513585702_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53251264_c0" to=":53251264_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53251264_w0" to="-7782975#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-108892340#0" to=":53251264_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53251264_w1" to=":53251264_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53251264_w1" to="108892340#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7782975#4" to=":53251264_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":560140373_c0" to=":560140373_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":560140373_w0" to="30425847#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":560140373_w1" to=":560140373_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="30425847#2" to=":560140373_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_c0" to=":564631546_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_c1" to=":564631546_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_c2" to=":564631546_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_w0" to=":564631546_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-108892340#1" to=":564631546_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_w1" to=":564631546_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":564631546_w1" to="108892340#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="108892340#0" to=":564631546_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_w2" to=":564631546_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":564631546_w2" to="-108892340#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824154_w0" to="33049407#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#1" to=":59824154_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824154_w1" to="-33049407#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#2" to=":59824154_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824195_w0" to="33049407#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#5" to=":59824195_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824195_w1" to="-33049407#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#6" to=":59824195_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":602783338_w0" to="-47328513" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="47328513" to=":602783338_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62004677_c0" to=":62004677_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62004677_w0" to="7745711#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745711#0" to=":62004677_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62004677_w1" to=":62004677_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="9363503#1" to=":62004677_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336943_w0" to="-49042724" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336943_w0" to="49042723#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042723#0" to=":622336943_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042724" to=":622336943_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336955_w0" to="-49042728" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336955_w0" to="-49042723#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336955_w0" to="49042723#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042723#0" to=":622336955_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042723#1" to=":622336955_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042728" to=":622336955_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336960_w0" to="-49042723#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042723#1" to=":622336960_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336972_w0" to="-49042726#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042727" to=":622336972_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336972_w1" to="49042727" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042726#1" to=":622336972_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336972_w2" to="49042726#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042726#0" to=":622336972_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336980_w0" to="49042726#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336980_w0" to="49042728" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336980_w0" to="-49042726#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042726#2" to=":622336980_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042728" to=":622336980_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042726#1" to=":622336980_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336990_c0" to=":622336990_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336990_w0" to="-5088373#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5088373#4" to=":622336990_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336990_w1" to=":622336990_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":622336990_w1" to="5088373#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336990_w1" to="-49042726#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042726#2" to=":622336990_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5088373#3" to=":622336990_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336999_c0" to=":622336999_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336999_w0" to="-5088373#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5088373#3" to=":622336999_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336999_w1" to=":622336999_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":622336999_w1" to="5088373#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042727" to=":622336999_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336999_w2" to="-49042727" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5088373#2" to=":622336999_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":633292230_w0" to="-49844607" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37593790#0" to=":633292230_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":633292230_w1" to="-37593790#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37593790#1" to=":633292230_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":633292230_w2" to="37593790#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49844607" to=":633292230_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63357043_w0" to="-159243113" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="159243113" to=":63357043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":634580663_c0" to=":634580663_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":634580663_w0" to="7745716#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745716#3" to=":634580663_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":634580663_w1" to=":634580663_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":634580663_w1" to="-5563258#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5563258#2" to=":634580663_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":634580664_c0" to=":634580664_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":634580664_w0" to="7745716#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":634580664_w1" to=":634580664_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="7745716#0" to=":634580664_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_c0" to=":667901703_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_w0" to="-52572951#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52572951#0" to=":667901703_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_w1" to=":667901703_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":667901703_w1" to="52572951#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52572951#1" to=":667901703_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901706_w0" to="-52572950#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52572950#1" to=":667901706_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901706_w1" to="52572950#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901706_w1" to="-52572951#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52572951#1" to=":667901706_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52572950#0" to=":667901706_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901709_c0" to=":667901709_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901709_w0" to="-7782975#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901709_w0" to="52572951#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52572951#0" to=":667901709_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7782975#2" to=":667901709_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901709_w1" to=":667901709_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":667901709_w1" to="7782975#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7782975#1" to=":667901709_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_c0" to=":70936994_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_c1" to=":70936994_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_c2" to=":70936994_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_w0" to=":70936994_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":70936994_w0" to="5724308#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5724308#1" to=":70936994_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_w1" to=":70936994_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":70936994_w1" to="-5724308#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_w2" to=":70936994_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":70936994_w2" to="9363503#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5724308#2" to=":70936994_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721437426_w0" to="-58149866#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721437426_w0" to="58149866#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721437426_w0" to="-61284122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="58149866#0" to=":721437426_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-58149866#1" to=":721437426_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61284122" to=":721437426_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":765703090_w0" to="-58149866#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":765703090_w0" to="61284122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="58149866#1" to=":765703090_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-61284122" to=":765703090_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":806386164_w0" to="66654719#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-66654719#0" to=":806386164_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135507_w0" to="71763552" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="71763553" to=":853135507_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135507_w1" to="-71763553" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-71763552" to=":853135507_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135513_w0" to="71763553" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="66654719#0" to=":853135513_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135513_w1" to="-66654719#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135513_w1" to="66654719#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-66654719#1" to=":853135513_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-71763553" to=":853135513_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":979119480_w0" to="-177688392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="177688392" to=":979119480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_c0" to=":cluster_104171179_28142770_28298581_28298587_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_c1" to=":cluster_104171179_28142770_28298581_28298587_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_c2" to=":cluster_104171179_28142770_28298581_28298587_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_c3" to=":cluster_104171179_28142770_28298581_28298587_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_c4" to=":cluster_104171179_28142770_28298581_28298587_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_c5" to=":cluster_104171179_28142770_28298581_28298587_w6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_c6" to=":cluster_104171179_28142770_28298581_28298587_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_c7" to=":cluster_104171179_28142770_28298581_28298587_w7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w0" to=":cluster_104171179_28142770_28298581_28298587_c7" fromLane="0" toLane="0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="27" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w0" to="29136063#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="166445412" to=":cluster_104171179_28142770_28298581_28298587_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w1" to=":cluster_104171179_28142770_28298581_28298587_c1" fromLane="0" toLane="0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="21" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w1" to="30425847#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4314834#3" to=":cluster_104171179_28142770_28298581_28298587_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w2" to=":cluster_104171179_28142770_28298581_28298587_c3" fromLane="0" toLane="0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="23" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w2" to="23204862" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="166445407" to=":cluster_104171179_28142770_28298581_28298587_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w3" to=":cluster_104171179_28142770_28298581_28298587_c5" fromLane="0" toLane="0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="25" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w3" to="23207363#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="166445405" to=":cluster_104171179_28142770_28298581_28298587_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w4" to=":cluster_104171179_28142770_28298581_28298587_c0" fromLane="0" toLane="0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="20" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w5" to=":cluster_104171179_28142770_28298581_28298587_c2" fromLane="0" toLane="0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="22" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w6" to=":cluster_104171179_28142770_28298581_28298587_c4" fromLane="0" toLane="0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="24" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w7" to=":cluster_104171179_28142770_28298581_28298587_c6" fromLane="0" toLane="0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="26" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_c0" to=":cluster_26153648_34043448_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_c1" to=":cluster_26153648_34043448_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_c2" to=":cluster_26153648_34043448_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_c3" to=":cluster_26153648_34043448_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_c4" to=":cluster_26153648_34043448_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_w0" to=":cluster_26153648_34043448_c4" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153648_34043448_w0" to="4314834#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-4304448#1" to=":cluster_26153648_34043448_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_w1" to=":cluster_26153648_34043448_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153648_34043448_w1" to="4304448#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4314834#0" to=":cluster_26153648_34043448_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_w2" to=":cluster_26153648_34043448_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153648_34043448_w2" to="206498903" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23204862" to=":cluster_26153648_34043448_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_w3" to=":cluster_26153648_34043448_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153648_34043448_w4" to=":cluster_26153648_34043448_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_c0" to=":cluster_26153656_34673725_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c1" to=":cluster_26153656_34673725_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c2" to=":cluster_26153656_34673725_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c3" to=":cluster_26153656_34673725_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c4" to=":cluster_26153656_34673725_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c5" to=":cluster_26153656_34673725_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w0" to=":cluster_26153656_34673725_c5" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_w0" to="23209601#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25363135#2" to=":cluster_26153656_34673725_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w1" to=":cluster_26153656_34673725_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_w1" to="-25363135#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23209601#2" to=":cluster_26153656_34673725_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w2" to=":cluster_26153656_34673725_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_w2" to="30425847#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8034799#6" to=":cluster_26153656_34673725_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w3" to=":cluster_26153656_34673725_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_w3" to="-8034799#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="30425847#0" to=":cluster_26153656_34673725_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w4" to=":cluster_26153656_34673725_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_w5" to=":cluster_26153656_34673725_c4" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_c0" to=":cluster_269964112_269964114_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c1" to=":cluster_269964112_269964114_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c2" to=":cluster_269964112_269964114_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c3" to=":cluster_269964112_269964114_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c4" to=":cluster_269964112_269964114_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c5" to=":cluster_269964112_269964114_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w0" to=":cluster_269964112_269964114_c5" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_w0" to="38167741#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23207363#0" to=":cluster_269964112_269964114_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w1" to=":cluster_269964112_269964114_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_w1" to="61734682#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#8" to=":cluster_269964112_269964114_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w2" to=":cluster_269964112_269964114_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_w2" to="-38167738#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61734682#1" to=":cluster_269964112_269964114_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w3" to=":cluster_269964112_269964114_c4" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_w3" to="23207363#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167741#1" to=":cluster_269964112_269964114_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w4" to=":cluster_269964112_269964114_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_w5" to=":cluster_269964112_269964114_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_270703615_622360014_w0" to="49047248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_w0" to="5563258#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_w0" to="25363167" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_w0" to="-5563258#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49047248" to=":cluster_270703615_622360014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5563258#2" to=":cluster_270703615_622360014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25363167" to=":cluster_270703615_622360014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5563258#0" to=":cluster_270703615_622360014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_c0" to=":cluster_339975567_43242046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_c1" to=":cluster_339975567_43242046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_c2" to=":cluster_339975567_43242046_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_c3" to=":cluster_339975567_43242046_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_w0" to=":cluster_339975567_43242046_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_339975567_43242046_w0" to="38167741#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5724307" to=":cluster_339975567_43242046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_w1" to=":cluster_339975567_43242046_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_339975567_43242046_w1" to="-5724307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167741#3" to=":cluster_339975567_43242046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_w2" to=":cluster_339975567_43242046_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_339975567_43242046_w2" to="-38167741#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_w3" to=":cluster_339975567_43242046_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-38167741#5" to=":cluster_339975567_43242046_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
