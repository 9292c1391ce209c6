<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,-0.00" convBoundary="0.00,0.00,1817.58,1350.19" origBoundary="0.00,0.00,1817.58,1350.19" projParameter="!"/>

    <edge id=":0_0" function="internal">
        <lane id=":0_0_0" index="0" speed="13.89" length="10.58" shape="410.63,813.06 407.55,812.58 405.47,811.70 403.40,811.04 400.37,811.17"/>
        <lane id=":0_0_1" index="1" speed="13.89" length="12.01" shape="410.56,816.26 407.03,815.81 404.63,815.03 402.24,814.48 398.77,814.74"/>
    </edge>
    <edge id=":0_2" function="internal">
        <lane id=":0_2_0" index="0" speed="13.89" length="11.96" shape="410.56,816.26 406.90,816.34 404.42,816.79 401.98,817.59 398.46,818.71"/>
        <lane id=":0_2_1" index="1" speed="13.89" length="11.96" shape="410.48,819.46 407.11,819.55 404.83,819.98 402.59,820.74 399.34,821.79"/>
    </edge>
    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" speed="8.04" length="2.15" shape="324.77,842.85 322.92,843.95"/>
        <lane id=":1_0_1" index="1" speed="6.53" length="2.89" shape="326.02,845.80 324.20,846.88 323.72,847.49"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" speed="8.04" length="10.30" shape="322.92,843.95 321.91,844.56 320.11,846.81 319.36,849.60 319.67,852.93"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" speed="6.53" length="5.02" shape="323.72,847.49 323.06,848.31 322.59,850.09 322.79,852.21"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" speed="13.89" length="13.15" shape="313.78,840.88 316.56,853.66"/>
        <lane id=":1_2_1" index="1" speed="13.89" length="13.15" shape="316.87,840.08 319.67,852.93"/>
        <lane id=":1_2_2" index="2" speed="13.89" length="13.15" shape="319.97,839.28 322.79,852.21"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" speed="13.89" length="8.53" shape="1205.43,933.15 1206.86,931.08 1208.48,930.09 1210.09,929.10 1211.50,927.02"/>
        <lane id=":10_0_1" index="1" speed="13.89" length="8.53" shape="1205.43,933.15 1208.55,925.79"/>
        <lane id=":10_0_2" index="2" speed="13.89" length="8.53" shape="1205.43,933.15 1205.94,930.70 1205.53,928.86 1205.11,927.02 1205.59,924.56"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" speed="13.89" length="17.36" shape="1517.08,164.13 1515.51,167.36 1513.64,170.56 1511.49,174.39 1509.10,179.51"/>
        <lane id=":11_0_1" index="1" speed="13.89" length="17.36" shape="1517.08,164.13 1515.97,167.55 1515.12,171.17 1513.99,175.42 1512.06,180.75"/>
    </edge>
    <edge id=":114-end_0" function="internal">
        <lane id=":114-end_0_0" index="0" allow="bus" speed="3.65" length="4.67" shape="1036.22,1351.67 1037.63,1351.39 1038.31,1350.80 1038.24,1349.91 1037.44,1348.71"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" speed="11.20" length="17.09" shape="1494.54,214.43 1491.99,219.78 1489.41,223.72 1486.81,226.22 1484.17,227.30"/>
    </edge>
    <edge id=":12_1" function="internal">
        <lane id=":12_1_0" index="0" speed="13.89" length="22.21" shape="1494.54,214.43 1492.28,221.01 1490.91,226.86 1489.89,231.83 1488.69,235.82"/>
    </edge>
    <edge id=":12_2" function="internal">
        <lane id=":12_2_0" index="0" speed="8.88" length="8.96" shape="1497.49,215.67 1495.79,222.16 1496.31,224.36"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" speed="3.91" length="2.40" shape="1497.49,215.67 1497.82,217.40 1498.23,217.89"/>
    </edge>
    <edge id=":12_12" function="internal">
        <lane id=":12_12_0" index="0" speed="8.88" length="14.06" shape="1496.31,224.36 1496.88,226.81 1500.77,229.61 1507.45,230.57"/>
    </edge>
    <edge id=":12_13" function="internal">
        <lane id=":12_13_0" index="0" speed="3.91" length="3.29" shape="1498.23,217.89 1498.52,218.23 1499.61,218.16 1501.08,217.19"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" speed="10.05" length="16.00" shape="1494.58,238.33 1496.63,234.92 1499.46,232.49 1503.07,231.04 1507.45,230.57"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" speed="13.89" length="22.13" shape="1494.58,238.33 1496.98,231.79 1498.57,226.04 1499.79,221.14 1501.08,217.19"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" speed="7.40" length="6.28" shape="1491.64,237.07 1493.01,232.16 1492.73,231.01"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" speed="3.65" length="1.44" shape="1491.64,237.07 1491.37,235.65"/>
    </edge>
    <edge id=":12_14" function="internal">
        <lane id=":12_14_0" index="0" speed="7.40" length="10.64" shape="1492.73,231.01 1492.22,228.89 1489.27,227.27 1484.17,227.30"/>
    </edge>
    <edge id=":12_15" function="internal">
        <lane id=":12_15_0" index="0" speed="3.65" length="3.23" shape="1491.37,235.65 1490.79,234.97 1489.90,235.03 1488.69,235.82"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" speed="5.65" length="9.26" shape="1484.61,230.47 1487.40,230.45 1489.01,231.34 1489.44,233.13 1488.69,235.82"/>
    </edge>
    <edge id=":12_9" function="internal">
        <lane id=":12_9_0" index="0" speed="13.89" length="22.85" shape="1484.61,230.47 1489.57,230.19 1496.01,230.26 1502.47,230.45 1507.45,230.57"/>
    </edge>
    <edge id=":12_10" function="internal">
        <lane id=":12_10_0" index="0" speed="12.74" length="22.18" shape="1484.61,230.47 1489.96,229.04 1494.49,226.36 1498.20,222.41 1501.08,217.19"/>
    </edge>
    <edge id=":12_11" function="internal">
        <lane id=":12_11_0" index="0" speed="3.65" length="1.44" shape="1484.61,230.47 1485.69,229.51"/>
    </edge>
    <edge id=":12_16" function="internal">
        <lane id=":12_16_0" index="0" speed="3.65" length="3.23" shape="1485.69,229.51 1485.98,228.67 1485.47,227.93 1484.17,227.30"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" speed="5.77" length="9.16" shape="1393.60,239.75 1390.90,239.75 1389.24,238.86 1388.62,237.08 1389.05,234.42"/>
    </edge>
    <edge id=":13_1" function="internal">
        <lane id=":13_1_0" index="0" speed="13.89" length="14.25" shape="1393.60,239.75 1379.47,241.64"/>
    </edge>
    <edge id=":13_2" function="internal">
        <lane id=":13_2_0" index="0" speed="9.58" length="3.31" shape="1393.60,239.75 1390.59,240.74 1390.47,240.83"/>
    </edge>
    <edge id=":13_3" function="internal">
        <lane id=":13_3_0" index="0" speed="3.65" length="1.44" shape="1393.60,239.75 1392.52,240.70"/>
    </edge>
    <edge id=":13_8" function="internal">
        <lane id=":13_8_0" index="0" speed="9.58" length="11.29" shape="1390.47,240.83 1388.09,242.80 1386.09,245.94 1384.61,250.16"/>
    </edge>
    <edge id=":13_9" function="internal">
        <lane id=":13_9_0" index="0" speed="3.65" length="3.23" shape="1392.52,240.70 1392.23,241.55 1392.73,242.29 1394.03,242.92"/>
    </edge>
    <edge id=":13_4" function="internal">
        <lane id=":13_4_0" index="0" speed="5.84" length="9.13" shape="1379.89,244.82 1382.55,244.84 1384.23,245.74 1384.91,247.51 1384.61,250.16"/>
    </edge>
    <edge id=":13_5" function="internal">
        <lane id=":13_5_0" index="0" speed="13.89" length="14.27" shape="1379.89,244.82 1394.03,242.92"/>
    </edge>
    <edge id=":13_6" function="internal">
        <lane id=":13_6_0" index="0" speed="9.78" length="3.25" shape="1379.89,244.82 1382.80,243.86 1382.94,243.74"/>
    </edge>
    <edge id=":13_7" function="internal">
        <lane id=":13_7_0" index="0" speed="3.65" length="1.44" shape="1379.89,244.82 1380.98,243.87"/>
    </edge>
    <edge id=":13_10" function="internal">
        <lane id=":13_10_0" index="0" speed="9.78" length="11.38" shape="1382.94,243.74 1385.30,241.81 1387.38,238.66 1389.05,234.42"/>
    </edge>
    <edge id=":13_11" function="internal">
        <lane id=":13_11_0" index="0" speed="3.65" length="3.23" shape="1380.98,243.87 1381.27,243.02 1380.77,242.28 1379.47,241.64"/>
    </edge>
    <edge id=":133-begin_0" function="internal">
        <lane id=":133-begin_0_0" index="0" speed="3.65" length="4.67" shape="58.54,528.77 57.18,529.24 56.59,529.92 56.78,530.79 57.74,531.87"/>
    </edge>
    <edge id=":135-begin_0" function="internal">
        <lane id=":135-begin_0_0" index="0" speed="3.65" length="4.67" shape="888.23,1098.12 888.49,1099.54 889.07,1100.22 889.97,1100.17 891.17,1099.38"/>
    </edge>
    <edge id=":137-begin_0" function="internal">
        <lane id=":137-begin_0_0" index="0" speed="3.65" length="4.67" shape="1360.16,1074.92 1361.58,1074.64 1362.25,1074.05 1362.18,1073.16 1361.38,1071.96"/>
    </edge>
    <edge id=":15_0" function="internal">
        <lane id=":15_0_0" index="0" speed="13.89" length="34.59" shape="1016.09,788.67 1013.89,791.34 1007.92,794.42 998.17,797.89 984.65,801.76"/>
    </edge>
    <edge id=":15_1" function="internal">
        <lane id=":15_1_0" index="0" speed="12.76" length="30.44" shape="1016.09,788.67 1015.66,798.54 1017.09,806.26 1020.38,811.86 1025.54,815.33"/>
    </edge>
    <edge id=":15_2" function="internal">
        <lane id=":15_2_0" index="0" speed="13.89" length="44.24" shape="1028.99,806.58 1019.51,803.89 1006.97,801.81 994.35,800.91 984.65,801.76"/>
        <lane id=":15_2_1" index="1" speed="13.89" length="44.24" shape="1027.82,809.55 1018.56,806.91 1006.51,804.92 994.39,804.11 984.91,805.00"/>
    </edge>
    <edge id=":15_4" function="internal">
        <lane id=":15_4_0" index="0" speed="4.67" length="5.79" shape="1027.82,809.55 1025.08,810.14 1023.79,811.30 1023.90,812.55"/>
    </edge>
    <edge id=":15_8" function="internal">
        <lane id=":15_8_0" index="0" speed="4.67" length="3.28" shape="1023.90,812.55 1023.94,813.03 1025.54,815.33"/>
    </edge>
    <edge id=":15_5" function="internal">
        <lane id=":15_5_0" index="0" speed="8.27" length="14.82" shape="1011.24,820.46 1013.08,817.98 1015.88,816.79 1019.64,816.90 1024.36,818.31"/>
        <lane id=":15_5_1" index="1" speed="9.48" length="19.81" shape="1008.30,819.18 1010.86,815.53 1014.59,813.67 1019.48,813.61 1025.54,815.33"/>
    </edge>
    <edge id=":15_7" function="internal">
        <lane id=":15_7_0" index="0" speed="10.16" length="35.53" shape="1008.30,819.18 1009.27,810.54 1004.39,805.41 995.61,803.62 984.91,805.00"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" speed="13.89" length="8.59" shape="1151.91,854.73 1154.34,855.56 1155.74,856.94 1157.15,858.28 1159.58,859.01"/>
        <lane id=":16_0_1" index="1" speed="13.89" length="8.59" shape="1152.26,851.55 1154.65,852.37 1156.03,853.75 1157.41,855.09 1159.81,855.82"/>
        <lane id=":16_0_2" index="2" speed="13.89" length="8.59" shape="1152.26,851.55 1160.03,852.63"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" speed="13.89" length="3.49" shape="999.23,847.59 1000.80,844.46"/>
        <lane id=":17_0_1" index="1" speed="13.89" length="3.49" shape="996.31,846.29 997.86,843.18"/>
    </edge>
    <edge id=":18_0" function="internal">
        <lane id=":18_0_0" index="0" speed="7.84" length="9.91" shape="1353.35,370.67 1352.40,372.86 1350.86,374.52 1348.70,375.64 1345.94,376.21"/>
    </edge>
    <edge id=":18_1" function="internal">
        <lane id=":18_1_0" index="0" speed="6.32" length="10.77" shape="1353.35,370.67 1352.80,374.23 1353.31,376.68 1354.86,378.02 1357.47,378.25"/>
    </edge>
    <edge id=":18_2" function="internal">
        <lane id=":18_2_0" index="0" speed="13.89" length="11.25" shape="1357.13,375.07 1345.94,376.21"/>
    </edge>
    <edge id=":18_3" function="internal">
        <lane id=":18_3_0" index="0" speed="3.65" length="1.44" shape="1357.13,375.07 1356.02,375.99"/>
    </edge>
    <edge id=":18_8" function="internal">
        <lane id=":18_8_0" index="0" speed="3.65" length="3.23" shape="1356.02,375.99 1355.71,376.83 1356.19,377.58 1357.47,378.25"/>
    </edge>
    <edge id=":18_4" function="internal">
        <lane id=":18_4_0" index="0" speed="10.28" length="14.78" shape="1347.64,388.44 1349.79,384.21 1352.14,381.10 1354.70,379.11 1357.47,378.25"/>
    </edge>
    <edge id=":18_5" function="internal">
        <lane id=":18_5_0" index="0" speed="7.12" length="15.25" shape="1347.64,388.44 1349.60,382.82 1349.97,378.91 1348.75,376.71 1345.94,376.21"/>
    </edge>
    <edge id=":18_6" function="internal">
        <lane id=":18_6_0" index="0" speed="13.89" length="11.27" shape="1346.26,379.40 1357.47,378.25"/>
    </edge>
    <edge id=":18_7" function="internal">
        <lane id=":18_7_0" index="0" speed="3.65" length="1.44" shape="1346.26,379.40 1347.37,378.48"/>
    </edge>
    <edge id=":18_9" function="internal">
        <lane id=":18_9_0" index="0" speed="3.65" length="3.23" shape="1347.37,378.48 1347.69,377.65 1347.21,376.89 1345.94,376.21"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" speed="8.79" length="10.64" shape="1434.61,362.65 1433.34,364.68 1431.47,366.24 1429.00,367.31 1425.94,367.90"/>
    </edge>
    <edge id=":19_1" function="internal">
        <lane id=":19_1_0" index="0" speed="13.89" length="14.60" shape="1434.61,362.65 1433.38,366.12 1432.45,369.62 1431.50,373.11 1430.23,376.56"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" speed="3.65" length="2.34" shape="1434.61,362.65 1434.87,364.07 1435.45,364.75"/>
    </edge>
    <edge id=":19_9" function="internal">
        <lane id=":19_9_0" index="0" speed="3.65" length="2.34" shape="1435.45,364.75 1436.34,364.70 1437.55,363.91"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" speed="13.89" length="14.68" shape="1435.75,379.04 1436.95,375.90 1437.81,372.92 1438.83,369.54 1440.49,365.16"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" speed="8.06" length="10.16" shape="1435.75,379.04 1437.29,373.56 1436.17,369.87 1435.62,369.60"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" speed="4.61" length="5.52" shape="1435.75,379.04 1435.30,376.35 1434.23,375.04 1433.12,375.09"/>
    </edge>
    <edge id=":19_10" function="internal">
        <lane id=":19_10_0" index="0" speed="8.06" length="10.06" shape="1435.62,369.60 1432.39,367.99 1425.94,367.90"/>
    </edge>
    <edge id=":19_11" function="internal">
        <lane id=":19_11_0" index="0" speed="4.61" length="3.31" shape="1433.12,375.09 1432.54,375.11 1430.23,376.56"/>
    </edge>
    <edge id=":19_6" function="internal">
        <lane id=":19_6_0" index="0" speed="5.67" length="9.24" shape="1426.27,371.08 1429.04,371.16 1430.63,372.10 1431.03,373.90 1430.23,376.56"/>
    </edge>
    <edge id=":19_7" function="internal">
        <lane id=":19_7_0" index="0" speed="10.04" length="14.05" shape="1426.27,371.08 1430.20,370.30 1433.39,368.84 1435.84,366.71 1437.55,363.91"/>
    </edge>
    <edge id=":19_8" function="internal">
        <lane id=":19_8_0" index="0" speed="3.65" length="4.67" shape="1426.27,371.08 1427.38,370.16 1427.69,369.32 1427.21,368.57 1425.94,367.90"/>
    </edge>
    <edge id=":1b_0" function="internal">
        <lane id=":1b_0_0" index="0" speed="6.20" length="8.26" shape="340.41,835.41 337.86,835.86 335.89,835.57 334.48,834.55 333.65,832.79"/>
    </edge>
    <edge id=":1b_1" function="internal">
        <lane id=":1b_1_0" index="0" speed="13.89" length="16.97" shape="340.41,835.41 335.63,837.09 332.55,838.72 329.53,840.54 324.95,842.77"/>
        <lane id=":1b_1_1" index="1" speed="13.89" length="16.97" shape="341.29,838.49 336.62,840.13 333.62,841.74 330.68,843.53 326.20,845.72"/>
    </edge>
    <edge id=":1b_3" function="internal">
        <lane id=":1b_3_0" index="0" speed="13.89" length="16.00" shape="337.88,848.32 333.65,832.79"/>
        <lane id=":1b_3_1" index="1" speed="13.89" length="16.00" shape="334.76,849.03 330.55,833.59"/>
        <lane id=":1b_3_2" index="2" speed="13.89" length="16.00" shape="331.64,849.73 327.45,834.39"/>
    </edge>
    <edge id=":1b_6" function="internal">
        <lane id=":1b_6_0" index="0" speed="5.83" length="8.00" shape="331.64,849.73 330.81,847.32 329.62,845.85 328.09,845.31 326.20,845.72"/>
    </edge>
    <edge id=":1c_0" function="internal">
        <lane id=":1c_0_0" index="0" speed="13.89" length="20.87" shape="321.02,825.55 316.35,825.64 310.59,826.00 304.85,826.62 300.27,827.44"/>
    </edge>
    <edge id=":1c_1" function="internal">
        <lane id=":1c_1_0" index="0" speed="6.56" length="2.69" shape="321.02,825.55 318.35,825.84"/>
        <lane id=":1c_1_1" index="1" speed="5.68" length="2.94" shape="321.02,825.55 319.09,825.89 318.37,826.55"/>
    </edge>
    <edge id=":1c_7" function="internal">
        <lane id=":1c_7_0" index="0" speed="6.56" length="8.43" shape="318.35,825.84 317.65,825.91 315.50,827.14 314.55,829.22 314.82,832.17"/>
    </edge>
    <edge id=":1c_8" function="internal">
        <lane id=":1c_8_0" index="0" speed="5.68" length="5.08" shape="318.37,826.55 317.93,826.97 317.54,828.79 317.92,831.37"/>
    </edge>
    <edge id=":1c_3" function="internal">
        <lane id=":1c_3_0" index="0" speed="9.62" length="20.95" shape="306.10,809.72 307.16,816.56 306.55,821.79 304.25,825.42 300.27,827.44"/>
    </edge>
    <edge id=":1c_4" function="internal">
        <lane id=":1c_4_0" index="0" speed="13.89" length="23.90" shape="306.10,809.72 311.73,832.98"/>
        <lane id=":1c_4_1" index="1" speed="13.89" length="23.90" shape="309.20,808.94 314.82,832.17"/>
        <lane id=":1c_4_2" index="2" speed="13.89" length="23.90" shape="312.30,808.16 317.92,831.37"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" speed="13.89" length="8.14" shape="383.97,814.31 381.59,814.49 379.92,814.22 378.26,813.93 375.87,814.10"/>
        <lane id=":2_0_1" index="1" speed="13.89" length="8.14" shape="383.97,814.31 381.68,814.99 380.21,815.79 378.74,816.59 376.45,817.25"/>
        <lane id=":2_0_2" index="2" speed="13.89" length="8.14" shape="384.57,817.45 382.27,818.13 380.80,818.94 379.33,819.74 377.03,820.40"/>
    </edge>
    <edge id=":204c_0" function="internal">
        <lane id=":204c_0_0" index="0" speed="13.89" length="16.28" shape="358.69,1037.40 357.41,1041.77 356.14,1044.63 354.52,1047.35 352.19,1051.30"/>
        <lane id=":204c_0_1" index="1" speed="13.89" length="16.28" shape="361.79,1038.18 360.45,1042.79 359.12,1045.81 357.43,1048.69 354.98,1052.86"/>
        <lane id=":204c_0_2" index="2" speed="13.89" length="16.28" shape="364.90,1038.97 363.49,1043.82 362.11,1047.00 360.34,1050.03 357.78,1054.42"/>
    </edge>
    <edge id=":204c_3" function="internal">
        <lane id=":204c_3_0" index="0" speed="12.06" length="17.05" shape="364.90,1038.97 363.53,1045.15 362.90,1050.00 363.01,1053.50 363.85,1055.66"/>
        <lane id=":204c_3_1" index="1" speed="11.44" length="15.26" shape="364.90,1038.97 364.06,1043.57 364.02,1047.55 364.78,1050.91 366.34,1053.65"/>
    </edge>
    <edge id=":20a_0" function="internal">
        <lane id=":20a_0_0" index="0" speed="7.11" length="7.16" shape="1381.48,541.34 1381.78,539.40 1382.48,537.79 1383.58,536.53 1385.09,535.61"/>
    </edge>
    <edge id=":20a_1" function="internal">
        <lane id=":20a_1_0" index="0" speed="11.84" length="7.02" shape="1381.48,541.34 1381.53,539.00 1381.31,537.38 1380.69,535.86 1379.52,533.83"/>
        <lane id=":20a_1_1" index="1" speed="10.39" length="7.02" shape="1378.29,541.20 1378.32,539.41 1378.15,538.18 1377.67,537.02 1376.77,535.47"/>
    </edge>
    <edge id=":20b_0" function="internal">
        <lane id=":20b_0_0" index="0" speed="8.22" length="7.16" shape="1379.61,525.58 1377.44,526.27 1375.55,526.56 1373.96,526.48 1372.67,526.00"/>
        <lane id=":20b_0_1" index="1" speed="9.62" length="9.99" shape="1380.74,528.58 1377.86,529.45 1375.29,529.77 1373.02,529.55 1371.06,528.77"/>
    </edge>
    <edge id=":20b_2" function="internal">
        <lane id=":20b_2_0" index="0" speed="13.89" length="9.05" shape="1379.13,533.19 1377.66,530.66 1376.54,528.95 1375.09,527.57 1372.67,526.00"/>
        <lane id=":20b_2_1" index="1" speed="13.76" length="9.05" shape="1376.39,534.84 1375.17,532.71 1374.26,531.26 1373.08,530.09 1371.06,528.77"/>
    </edge>
    <edge id=":20c_0" function="internal">
        <lane id=":20c_0_0" index="0" speed="6.74" length="9.95" shape="1371.86,525.54 1369.94,523.94 1369.08,521.97 1369.27,519.64 1370.52,516.94"/>
    </edge>
    <edge id=":20c_1" function="internal">
        <lane id=":20c_1_0" index="0" speed="13.89" length="8.07" shape="1371.86,525.54 1369.72,524.29 1368.23,523.46 1366.68,522.77 1364.36,521.90"/>
        <lane id=":20c_1_1" index="1" speed="13.89" length="8.07" shape="1370.25,528.31 1368.26,527.14 1366.87,526.37 1365.43,525.72 1363.27,524.91"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" speed="13.89" length="8.13" shape="1398.70,446.71 1397.51,448.76 1396.35,449.96 1395.16,451.14 1393.88,453.15"/>
        <lane id=":21_0_1" index="1" speed="13.89" length="8.13" shape="1398.70,446.71 1397.95,448.99 1397.78,450.67 1397.58,452.34 1396.75,454.58"/>
    </edge>
    <edge id=":21m_0" function="internal">
        <lane id=":21m_0_0" index="0" speed="7.40" length="7.19" shape="1385.89,500.21 1384.74,498.40 1384.10,496.68 1383.97,495.06 1384.34,493.52"/>
    </edge>
    <edge id=":21m_1" function="internal">
        <lane id=":21m_1_0" index="0" speed="13.89" length="7.89" shape="1380.64,500.47 1381.87,498.48 1382.69,497.09 1383.41,495.66 1384.34,493.52"/>
    </edge>
    <edge id=":23_0" function="internal">
        <lane id=":23_0_0" index="0" speed="13.89" length="24.76" shape="1293.49,703.08 1290.07,709.72 1286.16,714.80 1281.78,718.33 1276.90,720.30"/>
    </edge>
    <edge id=":23_1" function="internal">
        <lane id=":23_1_0" index="0" speed="13.89" length="32.86" shape="1293.49,703.08 1278.29,732.21"/>
    </edge>
    <edge id=":23_2" function="internal">
        <lane id=":23_2_0" index="0" speed="8.57" length="9.27" shape="1293.49,703.08 1292.16,709.76 1293.00,712.08"/>
    </edge>
    <edge id=":23_3" function="internal">
        <lane id=":23_3_0" index="0" speed="4.32" length="4.15" shape="1293.49,703.08 1293.92,705.35 1294.85,706.43 1295.27,706.40"/>
    </edge>
    <edge id=":23_12" function="internal">
        <lane id=":23_12_0" index="0" speed="8.57" length="15.09" shape="1293.00,712.08 1294.01,714.90 1298.55,717.81 1305.25,717.75"/>
    </edge>
    <edge id=":23_13" function="internal">
        <lane id=":23_13_0" index="0" speed="4.32" length="3.31" shape="1295.27,706.40 1296.28,706.34 1298.20,705.07"/>
    </edge>
    <edge id=":23_4" function="internal">
        <lane id=":23_4_0" index="0" speed="7.16" length="16.50" shape="1304.53,714.63 1299.82,715.04 1297.20,713.58 1296.66,710.26 1298.20,705.07"/>
    </edge>
    <edge id=":23_5" function="internal">
        <lane id=":23_5_0" index="0" speed="13.89" length="28.20" shape="1304.53,714.63 1276.90,720.30"/>
    </edge>
    <edge id=":23_6" function="internal">
        <lane id=":23_6_0" index="0" speed="13.89" length="31.12" shape="1304.53,714.63 1296.61,717.31 1290.09,721.34 1284.97,726.71 1281.25,733.43"/>
    </edge>
    <edge id=":23_7" function="internal">
        <lane id=":23_7_0" index="0" speed="3.65" length="4.67" shape="1304.53,714.63 1303.54,715.68 1303.33,716.55 1303.90,717.24 1305.25,717.75"/>
    </edge>
    <edge id=":23_8" function="internal">
        <lane id=":23_8_0" index="0" speed="13.89" length="26.45" shape="1287.46,735.96 1290.91,729.00 1295.03,723.65 1299.81,719.90 1305.25,717.75"/>
    </edge>
    <edge id=":23_9" function="internal">
        <lane id=":23_9_0" index="0" speed="13.89" length="32.71" shape="1287.46,735.96 1298.20,705.07"/>
    </edge>
    <edge id=":23_10" function="internal">
        <lane id=":23_10_0" index="0" speed="8.37" length="12.39" shape="1284.50,734.75 1286.72,727.14 1286.25,722.70"/>
    </edge>
    <edge id=":23_11" function="internal">
        <lane id=":23_11_0" index="0" speed="3.77" length="2.56" shape="1284.50,734.75 1284.19,733.20 1283.54,732.46"/>
    </edge>
    <edge id=":23_14" function="internal">
        <lane id=":23_14_0" index="0" speed="8.37" length="10.53" shape="1286.25,722.70 1286.19,722.19 1282.92,719.91 1276.90,720.30"/>
    </edge>
    <edge id=":23_15" function="internal">
        <lane id=":23_15_0" index="0" speed="3.77" length="2.56" shape="1283.54,732.46 1282.56,732.54 1281.25,733.43"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" speed="13.89" length="12.60" shape="1127.20,59.29 1131.24,47.35"/>
    </edge>
    <edge id=":24_1" function="internal">
        <lane id=":24_1_0" index="0" speed="6.49" length="14.85" shape="1127.20,59.29 1127.57,56.34 1125.95,55.31 1122.35,56.19 1116.77,59.00"/>
    </edge>
    <edge id=":25_0" function="internal">
        <lane id=":25_0_0" index="0" speed="6.41" length="9.04" shape="1178.53,92.55 1176.22,91.62 1174.80,90.17 1174.28,88.21 1174.64,85.75"/>
    </edge>
    <edge id=":25_1" function="internal">
        <lane id=":25_1_0" index="0" speed="6.82" length="9.22" shape="1178.53,92.55 1176.00,92.28 1173.94,92.81 1172.33,94.15 1171.17,96.31"/>
    </edge>
    <edge id=":25-begin_0" function="internal">
        <lane id=":25-begin_0_0" index="0" speed="3.65" length="4.67" shape="1638.03,670.21 1639.11,669.26 1639.40,668.41 1638.89,667.67 1637.60,667.04"/>
    </edge>
    <edge id=":26_0" function="internal">
        <lane id=":26_0_0" index="0" speed="13.89" length="18.15" shape="228.41,572.13 210.70,568.13"/>
    </edge>
    <edge id=":26_1" function="internal">
        <lane id=":26_1_0" index="0" speed="8.92" length="3.65" shape="228.41,572.13 224.76,572.04"/>
    </edge>
    <edge id=":26_2" function="internal">
        <lane id=":26_2_0" index="0" speed="3.66" length="1.44" shape="228.41,572.13 227.07,572.66"/>
    </edge>
    <edge id=":26_10" function="internal">
        <lane id=":26_10_0" index="0" speed="8.92" length="19.96" shape="224.76,572.04 222.35,571.99 218.61,574.46 217.17,579.56 218.03,587.27"/>
    </edge>
    <edge id=":26_11" function="internal">
        <lane id=":26_11_0" index="0" speed="3.66" length="3.23" shape="227.07,572.66 226.51,573.36 226.73,574.23 227.74,575.26"/>
    </edge>
    <edge id=":26_3" function="internal">
        <lane id=":26_3_0" index="0" speed="5.77" length="9.16" shape="221.48,586.50 221.25,583.81 222.00,582.09 223.72,581.32 226.41,581.52"/>
    </edge>
    <edge id=":26_4" function="internal">
        <lane id=":26_4_0" index="0" speed="12.26" length="22.16" shape="221.48,586.50 219.41,579.15 216.92,573.64 214.02,569.96 210.70,568.13"/>
    </edge>
    <edge id=":26_5" function="internal">
        <lane id=":26_5_0" index="0" speed="3.77" length="5.15" shape="221.48,586.50 220.33,585.40 219.37,585.17 218.60,585.79 218.03,587.27"/>
    </edge>
    <edge id=":26_6" function="internal">
        <lane id=":26_6_0" index="0" speed="11.25" length="18.57" shape="209.90,571.23 212.22,572.70 214.34,575.86 216.28,580.72 218.03,587.27"/>
    </edge>
    <edge id=":26_7" function="internal">
        <lane id=":26_7_0" index="0" allow="bus" speed="13.89" length="18.48" shape="209.90,571.23 213.35,572.60 216.89,574.55 221.23,576.63 227.07,578.39"/>
        <lane id=":26_7_1" index="1" speed="13.89" length="18.48" shape="209.90,571.23 227.74,575.26"/>
    </edge>
    <edge id=":26_9" function="internal">
        <lane id=":26_9_0" index="0" speed="3.65" length="1.44" shape="209.90,571.23 211.26,570.75"/>
    </edge>
    <edge id=":26_12" function="internal">
        <lane id=":26_12_0" index="0" speed="3.65" length="3.23" shape="211.26,570.75 211.85,570.08 211.66,569.21 210.70,568.13"/>
    </edge>
    <edge id=":27_0" function="internal">
        <lane id=":27_0_0" index="0" speed="9.37" length="13.72" shape="276.45,566.21 271.97,565.18 268.59,563.75 266.32,561.90 265.16,559.65"/>
    </edge>
    <edge id=":27_1" function="internal">
        <lane id=":27_1_0" index="0" speed="13.89" length="36.97" shape="275.92,569.36 264.67,569.26 253.99,571.33 245.17,573.66 239.49,574.36"/>
    </edge>
    <edge id=":27_2" function="internal">
        <lane id=":27_2_0" index="0" speed="10.31" length="11.21" shape="275.39,572.52 268.43,574.20 265.38,576.86"/>
    </edge>
    <edge id=":27_3" function="internal">
        <lane id=":27_3_0" index="0" allow="bus" speed="3.71" length="4.34" shape="275.39,572.52 274.02,573.14 273.47,573.89 273.74,574.78 274.44,575.45"/>
    </edge>
    <edge id=":27_22" function="internal">
        <lane id=":27_22_0" index="0" speed="10.31" length="20.88" shape="265.38,576.86 261.85,579.93 257.35,587.55 256.61,594.87"/>
    </edge>
    <edge id=":27_23" function="internal">
        <lane id=":27_23_0" index="0" allow="bus" speed="3.71" length="0.54" shape="274.44,575.45 274.84,575.82"/>
    </edge>
    <edge id=":27_4" function="internal">
        <lane id=":27_4_0" index="0" allow="bus" speed="7.71" length="17.27" shape="272.57,590.62 271.17,583.74 271.08,578.98 272.30,576.34 274.84,575.82"/>
    </edge>
    <edge id=":27_5" function="internal">
        <lane id=":27_5_0" index="0" speed="13.89" length="31.89" shape="272.57,590.62 265.16,559.65"/>
        <lane id=":27_5_1" index="1" speed="13.89" length="31.89" shape="269.47,591.44 262.05,560.42"/>
        <lane id=":27_5_2" index="2" speed="13.89" length="31.89" shape="266.38,592.26 258.95,561.19"/>
    </edge>
    <edge id=":27_8" function="internal">
        <lane id=":27_8_0" index="0" speed="13.89" length="16.31" shape="266.38,592.26 263.42,586.21 257.96,581.21 256.02,580.25"/>
    </edge>
    <edge id=":27_9" function="internal">
        <lane id=":27_9_0" index="0" speed="5.72" length="11.31" shape="266.38,592.26 262.96,589.25 260.20,588.68 258.08,590.55 257.72,591.60"/>
    </edge>
    <edge id=":27_24" function="internal">
        <lane id=":27_24_0" index="0" speed="13.89" length="17.62" shape="256.02,580.25 249.98,577.26 239.49,574.36"/>
    </edge>
    <edge id=":27_25" function="internal">
        <lane id=":27_25_0" index="0" speed="5.72" length="3.45" shape="257.72,591.60 256.61,594.87"/>
    </edge>
    <edge id=":27_10" function="internal">
        <lane id=":27_10_0" index="0" speed="11.37" length="19.02" shape="237.57,583.90 242.15,585.50 245.82,588.13 248.58,591.80 250.43,596.51"/>
    </edge>
    <edge id=":27_11" function="internal">
        <lane id=":27_11_0" index="0" allow="bus" speed="13.89" length="38.53" shape="237.57,583.90 248.89,583.84 259.86,580.72 269.00,577.17 274.84,575.82"/>
    </edge>
    <edge id=":27_12" function="internal">
        <lane id=":27_12_0" index="0" allow="bus" speed="12.35" length="2.06" shape="238.20,580.77 240.15,581.44"/>
    </edge>
    <edge id=":27_13" function="internal">
        <lane id=":27_13_0" index="0" allow="bus" speed="10.54" length="6.82" shape="238.20,580.77 244.94,579.73"/>
        <lane id=":27_13_1" index="1" speed="9.75" length="5.49" shape="238.83,577.63 244.30,577.14"/>
    </edge>
    <edge id=":27_15" function="internal">
        <lane id=":27_15_0" index="0" speed="3.71" length="1.68" shape="238.83,577.63 240.22,577.06 240.33,576.92"/>
    </edge>
    <edge id=":27_26" function="internal">
        <lane id=":27_26_0" index="0" allow="bus" speed="12.35" length="20.53" shape="240.15,581.44 243.67,582.66 248.04,585.78 251.33,590.12 253.52,595.69"/>
    </edge>
    <edge id=":27_27" function="internal">
        <lane id=":27_27_0" index="0" allow="bus" speed="10.54" length="27.34" shape="244.94,579.73 245.90,579.58 254.19,574.53 260.45,567.50 262.05,560.42"/>
    </edge>
    <edge id=":27_28" function="internal">
        <lane id=":27_28_0" index="0" speed="9.75" length="23.54" shape="244.30,577.14 245.84,577.00 252.84,573.24 257.87,567.56 258.95,561.19"/>
    </edge>
    <edge id=":27_29" function="internal">
        <lane id=":27_29_0" index="0" speed="3.71" length="3.18" shape="240.33,576.92 240.80,576.32 240.55,575.43 239.49,574.36"/>
    </edge>
    <edge id=":27_16" function="internal">
        <lane id=":27_16_0" index="0" speed="6.63" length="12.54" shape="243.34,565.05 244.05,569.61 243.64,572.68 242.12,574.26 239.49,574.36"/>
    </edge>
    <edge id=":27_17" function="internal">
        <lane id=":27_17_0" index="0" speed="13.89" length="32.19" shape="243.34,565.05 250.43,596.51"/>
        <lane id=":27_17_1" index="1" speed="13.89" length="32.19" shape="246.45,564.28 253.52,595.69"/>
        <lane id=":27_17_2" index="2" speed="13.89" length="32.19" shape="249.56,563.51 256.61,594.87"/>
    </edge>
    <edge id=":27_20" function="internal">
        <lane id=":27_20_0" index="0" allow="bus" speed="13.47" length="12.53" shape="249.56,563.51 251.88,567.43 256.87,570.79 258.71,571.46"/>
    </edge>
    <edge id=":27_21" function="internal">
        <lane id=":27_21_0" index="0" speed="5.61" length="10.73" shape="249.56,563.51 252.77,566.45 255.41,567.05 257.47,565.29 257.79,564.39"/>
    </edge>
    <edge id=":27_30" function="internal">
        <lane id=":27_30_0" index="0" allow="bus" speed="13.47" length="16.74" shape="258.71,571.46 264.53,573.58 274.84,575.82"/>
    </edge>
    <edge id=":27_31" function="internal">
        <lane id=":27_31_0" index="0" speed="5.61" length="3.40" shape="257.79,564.39 258.95,561.19"/>
    </edge>
    <edge id=":28_0" function="internal">
        <lane id=":28_0_0" index="0" speed="6.66" length="9.36" shape="1122.18,232.06 1120.95,234.44 1119.34,235.88 1117.33,236.40 1114.92,235.99"/>
    </edge>
    <edge id=":28_1" function="internal">
        <lane id=":28_1_0" index="0" speed="8.64" length="17.08" shape="1122.18,232.06 1121.61,235.91 1122.90,239.22 1126.03,241.99 1131.02,244.21"/>
    </edge>
    <edge id=":28_2" function="internal">
        <lane id=":28_2_0" index="0" speed="13.89" length="17.87" shape="1132.02,241.17 1114.92,235.99"/>
    </edge>
    <edge id=":28_3" function="internal">
        <lane id=":28_3_0" index="0" speed="3.65" length="1.44" shape="1132.02,241.17 1130.63,241.55"/>
    </edge>
    <edge id=":28_6" function="internal">
        <lane id=":28_6_0" index="0" speed="3.65" length="3.23" shape="1130.63,241.55 1130.00,242.19 1130.13,243.07 1131.02,244.21"/>
    </edge>
    <edge id=":28_4" function="internal">
        <lane id=":28_4_0" index="0" speed="13.89" length="17.89" shape="1113.90,239.02 1131.02,244.21"/>
    </edge>
    <edge id=":28_5" function="internal">
        <lane id=":28_5_0" index="0" speed="3.65" length="1.44" shape="1113.90,239.02 1115.29,238.64"/>
    </edge>
    <edge id=":28_7" function="internal">
        <lane id=":28_7_0" index="0" speed="3.65" length="3.23" shape="1115.29,238.64 1115.93,238.01 1115.81,237.13 1114.92,235.99"/>
    </edge>
    <edge id=":29_0" function="internal">
        <lane id=":29_0_0" index="0" speed="13.89" length="8.29" shape="289.14,654.97 287.12,646.89"/>
        <lane id=":29_0_1" index="1" speed="13.89" length="8.29" shape="286.04,655.73 284.02,647.69"/>
        <lane id=":29_0_2" index="2" speed="13.89" length="8.29" shape="282.93,656.50 280.92,648.49"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" speed="8.79" length="16.29" shape="342.50,820.23 337.47,820.63 333.57,819.76 330.81,817.64 329.17,814.25"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" speed="13.89" length="22.00" shape="343.08,823.38 335.81,824.57 329.97,825.25 325.23,825.53 321.22,825.56"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" speed="13.89" length="18.85" shape="333.60,832.60 329.17,814.25"/>
        <lane id=":3_2_1" index="1" speed="13.89" length="18.85" shape="330.50,833.40 326.08,815.07"/>
        <lane id=":3_2_2" index="2" speed="13.89" length="18.85" shape="327.40,834.20 322.99,815.89"/>
    </edge>
    <edge id=":3_5" function="internal">
        <lane id=":3_5_0" index="0" speed="8.01" length="11.27" shape="327.40,834.20 326.19,830.44 324.75,827.75 323.10,826.12 321.22,825.56"/>
    </edge>
    <edge id=":30_0" function="internal">
        <lane id=":30_0_0" index="0" speed="6.51" length="8.76" shape="1246.84,252.58 1246.42,254.93 1245.35,256.62 1243.63,257.63 1241.27,257.97"/>
    </edge>
    <edge id=":30_1" function="internal">
        <lane id=":30_1_0" index="0" speed="7.11" length="8.90" shape="1246.84,252.58 1247.07,256.76 1248.13,259.63 1249.40,260.69"/>
    </edge>
    <edge id=":30_8" function="internal">
        <lane id=":30_8_0" index="0" speed="7.11" length="3.49" shape="1249.40,260.69 1250.00,261.19 1252.70,261.44"/>
    </edge>
    <edge id=":30_2" function="internal">
        <lane id=":30_2_0" index="0" speed="13.89" length="11.04" shape="1252.28,258.27 1249.17,258.49 1246.79,258.36 1244.40,258.10 1241.27,257.97"/>
    </edge>
    <edge id=":30_3" function="internal">
        <lane id=":30_3_0" index="0" speed="3.65" length="4.67" shape="1252.28,258.27 1251.20,259.21 1250.91,260.06 1251.41,260.80 1252.70,261.44"/>
    </edge>
    <edge id=":30_4" function="internal">
        <lane id=":30_4_0" index="0" speed="6.67" length="8.98" shape="1247.44,267.47 1247.66,265.10 1248.61,263.31 1250.29,262.09 1252.70,261.44"/>
    </edge>
    <edge id=":30_5" function="internal">
        <lane id=":30_5_0" index="0" speed="7.70" length="9.38" shape="1247.44,267.47 1246.87,263.31 1245.65,260.34 1244.22,258.98"/>
    </edge>
    <edge id=":30_9" function="internal">
        <lane id=":30_9_0" index="0" speed="7.70" length="3.19" shape="1244.22,258.98 1243.78,258.56 1241.27,257.97"/>
    </edge>
    <edge id=":30_6" function="internal">
        <lane id=":30_6_0" index="0" speed="13.89" length="11.44" shape="1241.28,261.17 1244.48,261.30 1247.01,261.54 1249.53,261.67 1252.70,261.44"/>
    </edge>
    <edge id=":30_7" function="internal">
        <lane id=":30_7_0" index="0" speed="3.65" length="4.67" shape="1241.28,261.17 1242.48,260.37 1242.87,259.57 1242.47,258.77 1241.27,257.97"/>
    </edge>
    <edge id=":31_0" function="internal">
        <lane id=":31_0_0" index="0" speed="6.49" length="9.03" shape="1076.12,222.86 1073.90,221.74 1072.59,220.18 1072.17,218.19 1072.65,215.76"/>
    </edge>
    <edge id=":31_1" function="internal">
        <lane id=":31_1_0" index="0" speed="13.89" length="11.47" shape="1076.12,222.86 1065.21,219.31"/>
    </edge>
    <edge id=":31_2" function="internal">
        <lane id=":31_2_0" index="0" speed="8.29" length="2.44" shape="1076.12,222.86 1073.68,222.82"/>
    </edge>
    <edge id=":31_3" function="internal">
        <lane id=":31_3_0" index="0" speed="3.65" length="1.44" shape="1076.12,222.86 1074.72,223.23"/>
    </edge>
    <edge id=":31_8" function="internal">
        <lane id=":31_8_0" index="0" speed="8.29" length="13.22" shape="1073.68,222.82 1073.43,222.81 1070.97,224.57 1068.72,228.13 1066.70,233.50"/>
    </edge>
    <edge id=":31_9" function="internal">
        <lane id=":31_9_0" index="0" speed="3.65" length="3.23" shape="1074.72,223.23 1074.09,223.86 1074.21,224.75 1075.09,225.89"/>
    </edge>
    <edge id=":31_4" function="internal">
        <lane id=":31_4_0" index="0" speed="7.62" length="12.70" shape="1064.25,222.37 1066.41,223.69 1067.53,225.98 1067.63,229.25 1066.70,233.50"/>
    </edge>
    <edge id=":31_5" function="internal">
        <lane id=":31_5_0" index="0" speed="13.89" length="11.40" shape="1064.25,222.37 1075.09,225.89"/>
    </edge>
    <edge id=":31_6" function="internal">
        <lane id=":31_6_0" index="0" speed="7.48" length="2.59" shape="1064.25,222.37 1066.84,222.60"/>
    </edge>
    <edge id=":31_7" function="internal">
        <lane id=":31_7_0" index="0" speed="3.65" length="1.44" shape="1064.25,222.37 1065.64,221.96"/>
    </edge>
    <edge id=":31_10" function="internal">
        <lane id=":31_10_0" index="0" speed="7.48" length="9.36" shape="1066.84,222.60 1069.10,221.57 1071.03,219.29 1072.65,215.76"/>
    </edge>
    <edge id=":31_11" function="internal">
        <lane id=":31_11_0" index="0" speed="3.65" length="3.23" shape="1065.64,221.96 1066.26,221.32 1066.12,220.43 1065.21,219.31"/>
    </edge>
    <edge id=":32_0" function="internal">
        <lane id=":32_0_0" index="0" speed="8.10" length="14.90" shape="1027.58,194.50 1025.69,199.61 1023.58,203.01 1021.23,204.69 1018.67,204.66"/>
    </edge>
    <edge id=":32_1" function="internal">
        <lane id=":32_1_0" index="0" speed="9.02" length="18.13" shape="1027.58,194.50 1025.98,201.17 1025.63,206.19 1026.54,209.55 1028.71,211.25"/>
    </edge>
    <edge id=":32_2" function="internal">
        <lane id=":32_2_0" index="0" speed="13.89" length="11.55" shape="1029.66,208.20 1018.67,204.66"/>
    </edge>
    <edge id=":32_3" function="internal">
        <lane id=":32_3_0" index="0" speed="3.65" length="1.44" shape="1029.66,208.20 1028.28,208.60"/>
    </edge>
    <edge id=":32_8" function="internal">
        <lane id=":32_8_0" index="0" speed="3.65" length="3.23" shape="1028.28,208.60 1027.66,209.25 1027.80,210.13 1028.71,211.25"/>
    </edge>
    <edge id=":32_4" function="internal">
        <lane id=":32_4_0" index="0" speed="6.55" length="9.05" shape="1021.63,214.91 1022.73,212.68 1024.28,211.33 1026.27,210.86 1028.71,211.25"/>
    </edge>
    <edge id=":32_5" function="internal">
        <lane id=":32_5_0" index="0" speed="7.41" length="12.04" shape="1021.63,214.91 1022.48,211.13 1022.27,208.17 1021.00,206.01 1018.67,204.66"/>
    </edge>
    <edge id=":32_6" function="internal">
        <lane id=":32_6_0" index="0" speed="13.89" length="11.60" shape="1017.66,207.70 1028.71,211.25"/>
    </edge>
    <edge id=":32_7" function="internal">
        <lane id=":32_7_0" index="0" speed="3.65" length="1.44" shape="1017.66,207.70 1019.05,207.32"/>
    </edge>
    <edge id=":32_9" function="internal">
        <lane id=":32_9_0" index="0" speed="3.65" length="3.23" shape="1019.05,207.32 1019.69,206.68 1019.56,205.80 1018.67,204.66"/>
    </edge>
    <edge id=":33_0" function="internal">
        <lane id=":33_0_0" index="0" speed="13.89" length="10.23" shape="212.35,438.73 215.11,448.58"/>
        <lane id=":33_0_1" index="1" speed="13.89" length="10.23" shape="215.45,437.94 218.21,447.79"/>
        <lane id=":33_0_2" index="2" speed="13.89" length="10.23" shape="218.55,437.15 221.31,447.00"/>
    </edge>
    <edge id=":34_0" function="internal">
        <lane id=":34_0_0" index="0" speed="6.69" length="9.88" shape="248.31,468.58 245.83,468.87 243.82,468.14 242.29,466.41 241.24,463.66"/>
    </edge>
    <edge id=":34_1" function="internal">
        <lane id=":34_1_0" index="0" speed="11.51" length="3.95" shape="248.31,468.58 244.60,469.93"/>
        <lane id=":34_1_1" index="1" speed="10.96" length="3.94" shape="248.31,468.58 244.62,469.97"/>
    </edge>
    <edge id=":34_3" function="internal">
        <lane id=":34_3_0" index="0" speed="3.65" length="1.44" shape="248.31,468.58 247.38,469.68"/>
    </edge>
    <edge id=":34_14" function="internal">
        <lane id=":34_14_0" index="0" speed="11.51" length="25.36" shape="244.60,469.93 238.39,472.18 231.67,476.28 228.14,480.87 227.81,485.95"/>
    </edge>
    <edge id=":34_15" function="internal">
        <lane id=":34_15_0" index="0" speed="10.96" length="22.58" shape="244.62,469.97 239.74,471.80 233.98,475.64 231.04,480.11 230.92,485.21"/>
    </edge>
    <edge id=":34_16" function="internal">
        <lane id=":34_16_0" index="0" speed="3.65" length="3.23" shape="247.38,469.68 247.22,470.56 247.82,471.22 249.20,471.65"/>
    </edge>
    <edge id=":34_4" function="internal">
        <lane id=":34_4_0" index="0" speed="7.45" length="11.77" shape="245.87,481.65 245.30,477.87 245.66,474.94 246.96,472.87 249.20,471.65"/>
    </edge>
    <edge id=":34_5" function="internal">
        <lane id=":34_5_0" index="0" speed="13.89" length="18.54" shape="245.87,481.65 241.24,463.66"/>
        <lane id=":34_5_1" index="1" speed="13.89" length="18.54" shape="242.76,482.40 238.14,464.44"/>
        <lane id=":34_5_2" index="2" speed="13.89" length="18.54" shape="239.64,483.14 235.04,465.22"/>
    </edge>
    <edge id=":34_8" function="internal">
        <lane id=":34_8_0" index="0" speed="5.43" length="9.71" shape="239.64,483.14 236.68,480.39 234.25,479.81 232.33,481.42 232.10,482.04"/>
    </edge>
    <edge id=":34_17" function="internal">
        <lane id=":34_17_0" index="0" speed="5.43" length="3.38" shape="232.10,482.04 230.92,485.21"/>
    </edge>
    <edge id=":34_9" function="internal">
        <lane id=":34_9_0" index="0" speed="13.89" length="18.37" shape="220.28,468.90 224.70,486.69"/>
        <lane id=":34_9_1" index="1" speed="13.89" length="18.37" shape="223.39,468.13 227.81,485.95"/>
        <lane id=":34_9_2" index="2" speed="13.89" length="18.37" shape="226.49,467.35 230.92,485.21"/>
    </edge>
    <edge id=":34_12" function="internal">
        <lane id=":34_12_0" index="0" speed="10.47" length="10.62" shape="226.49,467.35 228.88,471.43 233.46,473.51 234.33,473.52"/>
    </edge>
    <edge id=":34_13" function="internal">
        <lane id=":34_13_0" index="0" speed="5.38" length="9.48" shape="226.49,467.35 229.43,470.02 231.83,470.55 233.70,468.95 233.90,468.40"/>
    </edge>
    <edge id=":34_18" function="internal">
        <lane id=":34_18_0" index="0" speed="10.47" length="15.08" shape="234.33,473.52 240.24,473.58 249.20,471.65"/>
    </edge>
    <edge id=":34_19" function="internal">
        <lane id=":34_19_0" index="0" speed="5.38" length="3.38" shape="233.90,468.40 235.04,465.22"/>
    </edge>
    <edge id=":35_0" function="internal">
        <lane id=":35_0_0" index="0" speed="6.59" length="8.73" shape="1278.08,111.85 1277.03,113.91 1275.53,115.20 1273.58,115.71 1271.17,115.45"/>
    </edge>
    <edge id=":35_1" function="internal">
        <lane id=":35_1_0" index="0" speed="13.89" length="10.59" shape="1278.08,111.85 1274.72,121.89"/>
    </edge>
    <edge id=":36_0" function="internal">
        <lane id=":36_0_0" index="0" speed="9.04" length="18.16" shape="1302.70,73.63 1297.80,72.82 1293.79,73.75 1290.68,76.44 1288.45,80.88"/>
    </edge>
    <edge id=":37_0" function="internal">
        <lane id=":37_0_0" index="0" speed="13.89" length="9.21" shape="349.21,584.60 346.77,583.16 345.84,580.77 344.88,578.38 342.37,576.96"/>
        <lane id=":37_0_1" index="1" speed="13.89" length="9.21" shape="349.21,584.60 346.87,583.69 345.53,582.35 344.20,581.01 341.86,580.12"/>
        <lane id=":37_0_2" index="2" speed="13.89" length="9.21" shape="349.21,584.60 341.34,583.28"/>
    </edge>
    <edge id=":38_0" function="internal">
        <lane id=":38_0_0" index="0" speed="8.93" length="15.89" shape="1305.45,471.32 1302.24,467.08 1300.57,463.31 1300.43,460.01 1301.83,457.19"/>
    </edge>
    <edge id=":38_1" function="internal">
        <lane id=":38_1_0" index="0" speed="9.04" length="19.83" shape="1305.45,471.32 1301.02,467.42 1296.72,465.87 1292.55,466.67 1288.52,469.82"/>
    </edge>
    <edge id=":39_0" function="internal">
        <lane id=":39_0_0" index="0" speed="8.24" length="10.78" shape="1355.81,522.72 1353.90,522.91 1351.76,522.17 1349.38,520.49 1346.77,517.88"/>
    </edge>
    <edge id=":39_1" function="internal">
        <lane id=":39_1_0" index="0" speed="13.89" length="10.10" shape="1355.81,522.72 1352.81,523.75 1350.75,524.50 1348.86,525.55 1346.38,527.47"/>
        <lane id=":39_1_1" index="1" speed="13.89" length="10.10" shape="1356.91,525.73 1354.22,526.64 1352.37,527.29 1350.67,528.21 1348.45,529.92"/>
    </edge>
    <edge id=":39a_0" function="internal">
        <lane id=":39a_0_0" index="0" speed="8.83" length="7.87" shape="1362.06,517.10 1361.24,518.90 1360.59,520.18 1359.64,521.13 1357.94,521.94"/>
        <lane id=":39a_0_1" index="1" speed="10.25" length="7.87" shape="1364.93,518.53 1363.76,520.96 1362.79,522.64 1361.41,523.86 1359.03,524.95"/>
    </edge>
    <edge id=":39a_2" function="internal">
        <lane id=":39a_2_0" index="0" speed="9.29" length="5.33" shape="1364.17,521.83 1362.37,521.26 1361.05,521.09 1359.73,521.33 1357.94,521.94"/>
        <lane id=":39a_2_1" index="1" speed="7.59" length="5.33" shape="1363.09,524.85 1361.92,524.47 1361.06,524.38 1360.20,524.54 1359.03,524.95"/>
    </edge>
    <edge id=":40_0" function="internal">
        <lane id=":40_0_0" index="0" speed="9.60" length="7.68" shape="1341.58,532.79 1340.62,534.75 1339.53,535.85 1338.06,536.61 1335.98,537.57"/>
    </edge>
    <edge id=":40_1" function="internal">
        <lane id=":40_1_0" index="0" speed="12.74" length="20.22" shape="1341.58,532.79 1339.99,538.61 1339.82,544.01 1341.06,548.99 1343.72,553.56"/>
        <lane id=":40_1_1" index="1" speed="11.78" length="20.22" shape="1344.57,533.93 1343.19,538.92 1343.01,543.54 1344.03,547.76 1346.25,551.60"/>
    </edge>
    <edge id=":40_3" function="internal">
        <lane id=":40_3_0" index="0" allow="bus" speed="8.18" length="7.55" shape="1336.72,551.42 1339.14,551.53 1341.12,551.92 1342.64,552.59 1343.72,553.56"/>
    </edge>
    <edge id=":41_0" function="internal">
        <lane id=":41_0_0" index="0" speed="8.92" length="5.63" shape="1346.93,557.71 1347.82,559.06 1348.17,560.14 1348.20,561.33 1348.13,563.01"/>
    </edge>
    <edge id=":41_1" function="internal">
        <lane id=":41_1_0" index="0" speed="13.89" length="5.10" shape="1346.93,557.71 1348.02,558.83 1348.98,559.37 1350.01,559.84 1351.31,560.77"/>
        <lane id=":41_1_1" index="1" speed="13.89" length="5.10" shape="1349.46,555.75 1350.44,556.73 1351.32,557.18 1352.26,557.56 1353.43,558.37"/>
    </edge>
    <edge id=":42_0" function="internal">
        <lane id=":42_0_0" index="0" speed="8.20" length="8.53" shape="1356.70,568.21 1357.86,565.66 1359.12,563.75 1360.49,562.49 1361.96,561.88"/>
        <lane id=":42_0_1" index="1" speed="9.53" length="11.75" shape="1353.72,567.05 1355.26,563.76 1357.05,561.28 1359.08,559.60 1361.34,558.73"/>
    </edge>
    <edge id=":42_2" function="internal">
        <lane id=":42_2_0" index="0" speed="9.78" length="9.40" shape="1351.46,560.90 1353.17,561.89 1355.49,562.38 1358.42,562.38 1361.96,561.88"/>
        <lane id=":42_2_1" index="1" speed="8.44" length="9.40" shape="1353.58,558.50 1354.67,559.05 1356.33,559.28 1358.55,559.17 1361.34,558.73"/>
    </edge>
    <edge id=":43_0" function="internal">
        <lane id=":43_0_0" index="0" speed="6.87" length="9.42" shape="352.09,1051.48 350.46,1053.75 348.63,1055.09 346.60,1055.49 344.38,1054.95"/>
    </edge>
    <edge id=":43_1" function="internal">
        <lane id=":43_1_0" index="0" speed="13.89" length="14.04" shape="354.88,1053.04 352.62,1056.65 350.85,1059.02 349.33,1061.50 347.78,1065.42"/>
        <lane id=":43_1_1" index="1" speed="13.89" length="14.04" shape="357.68,1054.59 355.50,1058.04 353.79,1060.30 352.32,1062.66 350.82,1066.41"/>
    </edge>
    <edge id=":43_3" function="internal">
        <lane id=":43_3_0" index="0" allow="bus" speed="13.89" length="18.29" shape="361.14,1059.49 357.52,1058.98 353.49,1059.36 348.77,1059.40 343.10,1057.89"/>
    </edge>
    <edge id=":43_4" function="internal">
        <lane id=":43_4_0" index="0" allow="bus" speed="7.86" length="14.26" shape="361.14,1059.49 357.81,1058.88 354.98,1059.82 352.65,1062.33 350.82,1066.41"/>
    </edge>
    <edge id=":44_0" function="internal">
        <lane id=":44_0_0" index="0" speed="13.89" length="21.45" shape="347.61,1065.94 346.45,1071.81 346.87,1076.27 347.81,1080.97 348.20,1087.58"/>
        <lane id=":44_0_1" index="1" speed="13.89" length="21.45" shape="350.66,1066.92 349.52,1072.72 349.99,1076.98 350.98,1081.39 351.40,1087.68"/>
    </edge>
    <edge id=":44_2" function="internal">
        <lane id=":44_2_0" index="0" speed="9.97" length="20.47" shape="350.66,1066.92 349.98,1071.78 351.27,1076.08 354.52,1079.82 359.75,1083.00"/>
    </edge>
    <edge id=":44_3" function="internal">
        <lane id=":44_3_0" index="0" allow="bus" speed="10.10" length="15.51" shape="339.44,1073.88 341.99,1075.83 343.77,1078.75 344.77,1082.64 345.00,1087.49"/>
    </edge>
    <edge id=":44_4" function="internal">
        <lane id=":44_4_0" index="0" allow="bus" speed="13.89" length="21.58" shape="340.87,1071.02 346.12,1074.65 349.03,1078.30 351.86,1081.85 356.84,1085.17"/>
    </edge>
    <edge id=":44_5" function="internal">
        <lane id=":44_5_0" index="0" speed="11.74" length="4.04" shape="342.31,1068.16 345.07,1070.57 345.23,1070.91"/>
    </edge>
    <edge id=":44_6" function="internal">
        <lane id=":44_6_0" index="0" speed="13.89" length="23.11" shape="342.31,1068.16 348.08,1072.05 351.47,1075.92 354.64,1079.62 359.75,1083.00"/>
    </edge>
    <edge id=":44_7" function="internal">
        <lane id=":44_7_0" index="0" speed="11.74" length="17.16" shape="345.23,1070.91 346.97,1074.61 348.01,1080.28 348.20,1087.58"/>
    </edge>
    <edge id=":45_0" function="internal">
        <lane id=":45_0_0" index="0" speed="13.89" length="8.16" shape="1428.29,509.57 1425.99,510.19 1424.31,510.23 1422.63,510.25 1420.30,510.80"/>
        <lane id=":45_0_1" index="1" speed="13.89" length="8.16" shape="1428.29,509.57 1426.14,510.66 1424.84,511.74 1423.52,512.80 1421.36,513.82"/>
    </edge>
    <edge id=":46_0" function="internal">
        <lane id=":46_0_0" index="0" speed="7.35" length="12.37" shape="491.74,395.29 489.22,395.46 487.08,394.24 485.32,391.63 483.95,387.63"/>
    </edge>
    <edge id=":46_1" function="internal">
        <lane id=":46_1_0" index="0" speed="13.89" length="12.52" shape="491.74,395.29 479.80,399.04"/>
    </edge>
    <edge id=":46_2" function="internal">
        <lane id=":46_2_0" index="0" speed="8.05" length="3.01" shape="491.74,395.29 489.12,396.78"/>
    </edge>
    <edge id=":46_3" function="internal">
        <lane id=":46_3_0" index="0" speed="3.65" length="1.44" shape="491.74,395.29 490.84,396.41"/>
    </edge>
    <edge id=":46_8" function="internal">
        <lane id=":46_8_0" index="0" speed="8.05" length="10.68" shape="489.12,396.78 487.60,399.21 487.17,402.60 487.83,406.94"/>
    </edge>
    <edge id=":46_9" function="internal">
        <lane id=":46_9_0" index="0" speed="3.65" length="3.23" shape="490.84,396.41 490.71,397.30 491.33,397.94 492.72,398.33"/>
    </edge>
    <edge id=":46_4" function="internal">
        <lane id=":46_4_0" index="0" speed="6.65" length="9.89" shape="480.75,402.10 483.23,401.76 485.24,402.46 486.77,404.18 487.83,406.94"/>
    </edge>
    <edge id=":46_5" function="internal">
        <lane id=":46_5_0" index="0" speed="13.89" length="12.55" shape="480.75,402.10 492.72,398.33"/>
    </edge>
    <edge id=":46_6" function="internal">
        <lane id=":46_6_0" index="0" speed="8.71" length="2.80" shape="480.75,402.10 483.11,400.59"/>
    </edge>
    <edge id=":46_7" function="internal">
        <lane id=":46_7_0" index="0" speed="3.65" length="1.44" shape="480.75,402.10 481.66,400.98"/>
    </edge>
    <edge id=":46_10" function="internal">
        <lane id=":46_10_0" index="0" speed="8.71" length="13.48" shape="483.11,400.59 483.33,400.45 484.72,397.49 484.93,393.22 483.95,387.63"/>
    </edge>
    <edge id=":46_11" function="internal">
        <lane id=":46_11_0" index="0" speed="3.65" length="3.23" shape="481.66,400.98 481.80,400.09 481.18,399.45 479.80,399.04"/>
    </edge>
    <edge id=":47_0" function="internal">
        <lane id=":47_0_0" index="0" speed="13.89" length="2.86" shape="666.56,342.63 667.37,342.36 667.91,342.14 668.46,341.96 669.28,341.76"/>
    </edge>
    <edge id=":47_1" function="internal">
        <lane id=":47_1_0" index="0" speed="3.65" length="2.34" shape="666.56,342.63 667.46,341.51 667.60,340.62"/>
    </edge>
    <edge id=":47_4" function="internal">
        <lane id=":47_4_0" index="0" speed="3.65" length="2.34" shape="667.60,340.62 666.97,339.98 665.59,339.59"/>
    </edge>
    <edge id=":47_2" function="internal">
        <lane id=":47_2_0" index="0" speed="3.86" length="2.39" shape="667.40,340.59 667.15,339.98 666.76,339.61 666.24,339.48 665.59,339.59"/>
    </edge>
    <edge id=":47_3" function="internal">
        <lane id=":47_3_0" index="0" speed="3.91" length="2.50" shape="667.40,340.59 667.66,341.22 668.06,341.62 668.60,341.80 669.28,341.76"/>
    </edge>
    <edge id=":48_0" function="internal">
        <lane id=":48_0_0" index="0" speed="7.72" length="13.01" shape="716.47,328.64 714.98,330.66 712.55,331.59 709.17,331.41 704.84,330.13"/>
    </edge>
    <edge id=":48_1" function="internal">
        <lane id=":48_1_0" index="0" speed="3.65" length="1.44" shape="716.47,328.64 716.78,330.05"/>
    </edge>
    <edge id=":48_6" function="internal">
        <lane id=":48_6_0" index="0" speed="3.65" length="3.23" shape="716.78,330.05 717.37,330.72 718.26,330.64 719.45,329.82"/>
    </edge>
    <edge id=":48_2" function="internal">
        <lane id=":48_2_0" index="0" speed="13.89" length="34.15" shape="704.79,360.66 719.45,329.82"/>
    </edge>
    <edge id=":48_3" function="internal">
        <lane id=":48_3_0" index="0" speed="11.89" length="28.91" shape="704.79,360.66 708.89,348.85 710.26,339.83 708.91,333.59 708.22,333.01"/>
    </edge>
    <edge id=":48_7" function="internal">
        <lane id=":48_7_0" index="0" speed="11.89" length="4.44" shape="708.22,333.01 704.84,330.13"/>
    </edge>
    <edge id=":48_4" function="internal">
        <lane id=":48_4_0" index="0" speed="11.95" length="34.27" shape="696.90,351.02 702.82,351.75 708.54,348.46 714.09,341.15 719.45,329.82"/>
    </edge>
    <edge id=":48_5" function="internal">
        <lane id=":48_5_0" index="0" speed="8.26" length="32.63" shape="696.90,351.02 706.72,348.77 711.31,344.54 710.69,338.33 704.84,330.13"/>
    </edge>
    <edge id=":49_0" function="internal">
        <lane id=":49_0_0" index="0" speed="13.89" length="10.16" shape="463.74,307.14 461.70,297.19"/>
    </edge>
    <edge id=":50_0" function="internal">
        <lane id=":50_0_0" index="0" speed="13.89" length="21.18" shape="796.89,122.75 789.88,142.74"/>
    </edge>
    <edge id=":50_1" function="internal">
        <lane id=":50_1_0" index="0" speed="8.54" length="13.42" shape="796.89,122.75 795.77,127.72 796.17,131.67 798.07,134.58 798.83,135.01"/>
    </edge>
    <edge id=":50_6" function="internal">
        <lane id=":50_6_0" index="0" speed="8.54" length="3.02" shape="798.83,135.01 801.47,136.47"/>
    </edge>
    <edge id=":50_2" function="internal">
        <lane id=":50_2_0" index="0" speed="9.00" length="17.43" shape="802.47,133.43 798.73,133.03 795.38,134.45 792.43,137.69 789.88,142.74"/>
    </edge>
    <edge id=":50_3" function="internal">
        <lane id=":50_3_0" index="0" speed="3.65" length="4.67" shape="802.47,133.43 801.08,133.81 800.45,134.45 800.58,135.33 801.47,136.47"/>
    </edge>
    <edge id=":50_4" function="internal">
        <lane id=":50_4_0" index="0" speed="7.72" length="12.54" shape="792.86,143.91 794.75,140.03 796.81,137.50 799.05,136.31 801.47,136.47"/>
    </edge>
    <edge id=":50_5" function="internal">
        <lane id=":50_5_0" index="0" speed="3.65" length="1.44" shape="792.86,143.91 792.56,142.50"/>
    </edge>
    <edge id=":50_7" function="internal">
        <lane id=":50_7_0" index="0" speed="3.65" length="3.23" shape="792.56,142.50 791.96,141.84 791.07,141.91 789.88,142.74"/>
    </edge>
    <edge id=":51_0" function="internal">
        <lane id=":51_0_0" index="0" speed="13.89" length="14.31" shape="385.42,428.52 371.72,432.65"/>
    </edge>
    <edge id=":51_1" function="internal">
        <lane id=":51_1_0" index="0" speed="8.00" length="4.00" shape="385.42,428.52 381.90,430.19 381.83,430.27"/>
    </edge>
    <edge id=":51_2" function="internal">
        <lane id=":51_2_0" index="0" speed="3.65" length="1.44" shape="385.42,428.52 384.51,429.64"/>
    </edge>
    <edge id=":51_12" function="internal">
        <lane id=":51_12_0" index="0" speed="8.00" length="10.20" shape="381.83,430.27 379.77,432.58 379.02,435.70 379.64,439.54"/>
    </edge>
    <edge id=":51_13" function="internal">
        <lane id=":51_13_0" index="0" speed="3.65" length="3.23" shape="384.51,429.64 384.37,430.52 384.99,431.17 386.37,431.57"/>
    </edge>
    <edge id=":51_3" function="internal">
        <lane id=":51_3_0" index="0" speed="6.51" length="9.03" shape="382.69,438.59 382.30,436.14 382.78,434.16 384.14,432.64 386.37,431.57"/>
    </edge>
    <edge id=":51_4" function="internal">
        <lane id=":51_4_0" index="0" speed="8.05" length="14.17" shape="382.69,438.59 381.03,435.08 378.64,432.92 375.54,432.11 371.72,432.65"/>
    </edge>
    <edge id=":51_5" function="internal">
        <lane id=":51_5_0" index="0" speed="3.65" length="4.67" shape="382.69,438.59 381.57,437.68 380.69,437.54 380.04,438.16 379.64,439.54"/>
    </edge>
    <edge id=":51_6" function="internal">
        <lane id=":51_6_0" index="0" speed="6.57" length="9.08" shape="372.61,435.72 375.06,435.38 377.04,435.90 378.57,437.29 379.64,439.54"/>
    </edge>
    <edge id=":51_7" function="internal">
        <lane id=":51_7_0" index="0" speed="13.89" length="14.37" shape="372.61,435.72 386.37,431.57"/>
    </edge>
    <edge id=":51_8" function="internal">
        <lane id=":51_8_0" index="0" speed="3.65" length="1.44" shape="372.61,435.72 373.54,434.62"/>
    </edge>
    <edge id=":51_14" function="internal">
        <lane id=":51_14_0" index="0" speed="3.65" length="3.23" shape="373.54,434.62 373.70,433.74 373.09,433.08 371.72,432.65"/>
    </edge>
    <edge id=":51_9" function="internal">
        <lane id=":51_9_0" index="0" speed="7.56" length="12.32" shape="375.89,422.57 376.45,426.29 375.94,429.20 374.36,431.33 371.72,432.65"/>
    </edge>
    <edge id=":51_10" function="internal">
        <lane id=":51_10_0" index="0" speed="13.89" length="17.38" shape="375.89,422.57 379.64,439.54"/>
    </edge>
    <edge id=":51_11" function="internal">
        <lane id=":51_11_0" index="0" speed="8.26" length="15.71" shape="375.89,422.57 377.67,427.38 380.02,430.49 382.91,431.88 386.37,431.57"/>
    </edge>
    <edge id=":52_0" function="internal">
        <lane id=":52_0_0" index="0" speed="7.26" length="11.04" shape="842.06,823.24 841.43,825.56 839.83,827.22 837.25,828.22 833.70,828.55"/>
    </edge>
    <edge id=":52_1" function="internal">
        <lane id=":52_1_0" index="0" speed="13.89" length="19.07" shape="852.70,830.15 833.70,831.75"/>
        <lane id=":52_1_1" index="1" speed="13.89" length="19.07" shape="852.70,833.35 833.70,834.95"/>
    </edge>
    <edge id=":53_0" function="internal">
        <lane id=":53_0_0" index="0" speed="8.04" length="9.44" shape="1055.36,810.49 1052.93,812.44 1050.72,813.65 1048.74,814.11 1046.99,813.83"/>
    </edge>
    <edge id=":53_1" function="internal">
        <lane id=":53_1_0" index="0" speed="13.89" length="9.63" shape="1056.35,815.76 1053.63,814.99 1051.66,814.82 1049.70,814.64 1046.99,813.83"/>
        <lane id=":53_1_1" index="1" speed="13.89" length="9.63" shape="1055.20,818.75 1052.47,817.97 1050.49,817.80 1048.52,817.61 1045.80,816.80"/>
    </edge>
    <edge id=":54_0" function="internal">
        <lane id=":54_0_0" index="0" speed="13.89" length="10.06" shape="1270.56,562.13 1267.74,563.11 1265.79,563.74 1263.81,564.25 1260.89,564.87"/>
    </edge>
    <edge id=":54_1" function="internal">
        <lane id=":54_1_0" index="0" allow="bus" speed="3.96" length="2.27" shape="1270.56,562.13 1269.35,563.40 1269.23,563.91"/>
    </edge>
    <edge id=":54_6" function="internal">
        <lane id=":54_6_0" index="0" allow="bus" speed="3.96" length="3.39" shape="1269.23,563.91 1269.09,564.45 1269.78,565.29 1271.41,565.91"/>
    </edge>
    <edge id=":54_2" function="internal">
        <lane id=":54_2_0" index="0" allow="bus" speed="13.89" length="10.11" shape="1261.53,568.05 1271.41,565.91"/>
    </edge>
    <edge id=":54_3" function="internal">
        <lane id=":54_3_0" index="0" allow="bus" speed="3.67" length="1.46" shape="1261.53,568.05 1262.57,567.01"/>
    </edge>
    <edge id=":54_7" function="internal">
        <lane id=":54_7_0" index="0" allow="bus" speed="3.67" length="3.28" shape="1262.57,567.01 1262.81,566.14 1262.25,565.42 1260.89,564.87"/>
    </edge>
    <edge id=":54_4" function="internal">
        <lane id=":54_4_0" index="0" speed="6.83" length="8.70" shape="1265.37,558.34 1265.14,560.85 1264.31,562.77 1262.90,564.11 1260.89,564.87"/>
    </edge>
    <edge id=":54_5" function="internal">
        <lane id=":54_5_0" index="0" allow="bus" speed="6.79" length="11.42" shape="1265.37,558.34 1265.82,562.14 1266.97,564.66 1268.84,565.92 1271.41,565.91"/>
    </edge>
    <edge id=":55m_0" function="internal">
        <lane id=":55m_0_0" index="0" allow="bus" speed="13.89" length="8.49" shape="317.10,1059.24 319.09,1060.70 319.99,1062.34 320.87,1064.00 322.83,1065.54"/>
        <lane id=":55m_0_1" index="1" allow="bus" speed="13.89" length="8.49" shape="317.10,1059.24 324.26,1062.68"/>
        <lane id=":55m_0_2" index="2" allow="bus" speed="13.89" length="8.49" shape="317.10,1059.24 319.55,1059.82 321.42,1059.48 323.28,1059.17 325.70,1059.82"/>
    </edge>
    <edge id=":56_0" function="internal">
        <lane id=":56_0_0" index="0" speed="13.89" length="8.18" shape="1346.57,589.64 1347.72,587.53 1348.84,586.25 1349.94,584.97 1351.04,582.83"/>
        <lane id=":56_0_1" index="1" speed="13.89" length="8.18" shape="1346.57,589.64 1347.25,587.35 1347.34,585.67 1347.42,583.99 1348.06,581.68"/>
    </edge>
    <edge id=":56m_0" function="internal">
        <lane id=":56m_0_0" index="0" speed="6.95" length="7.96" shape="1403.27,516.75 1401.39,517.09 1399.62,516.76 1397.95,515.75 1396.37,514.08"/>
    </edge>
    <edge id=":56m_1" function="internal">
        <lane id=":56m_1_0" index="0" speed="13.89" length="9.09" shape="1403.27,516.75 1394.69,519.89"/>
        <lane id=":56m_1_1" index="1" speed="13.89" length="9.09" shape="1404.32,519.77 1395.82,522.89"/>
    </edge>
    <edge id=":57_0" function="internal">
        <lane id=":57_0_0" index="0" speed="7.07" length="10.48" shape="1174.59,987.38 1173.04,990.18 1171.18,991.92 1169.03,992.57 1166.59,992.16"/>
    </edge>
    <edge id=":57_1" function="internal">
        <lane id=":57_1_0" index="0" speed="9.00" length="18.34" shape="1174.59,987.38 1173.55,991.86 1174.43,995.73 1177.26,999.00 1182.02,1001.66"/>
    </edge>
    <edge id=":57_2" function="internal">
        <lane id=":57_2_0" index="0" speed="4.84" length="9.92" shape="1174.59,987.38 1175.14,990.39 1176.37,991.84 1178.26,991.73 1180.83,990.07"/>
    </edge>
    <edge id=":57_3" function="internal">
        <lane id=":57_3_0" index="0" speed="6.84" length="10.21" shape="1183.23,998.70 1181.13,997.35 1180.03,995.47 1179.93,993.04 1180.83,990.07"/>
    </edge>
    <edge id=":57_4" function="internal">
        <lane id=":57_4_0" index="0" speed="13.89" length="17.88" shape="1183.23,998.70 1166.59,992.16"/>
    </edge>
    <edge id=":57_5" function="internal">
        <lane id=":57_5_0" index="0" speed="3.65" length="1.44" shape="1183.23,998.70 1181.82,998.98"/>
    </edge>
    <edge id=":57_9" function="internal">
        <lane id=":57_9_0" index="0" speed="3.65" length="3.23" shape="1181.82,998.98 1181.15,999.57 1181.21,1000.46 1182.02,1001.66"/>
    </edge>
    <edge id=":57_6" function="internal">
        <lane id=":57_6_0" index="0" allow="bus" speed="13.89" length="17.76" shape="1165.48,995.16 1182.02,1001.66"/>
    </edge>
    <edge id=":57_7" function="internal">
        <lane id=":57_7_0" index="0" allow="bus" speed="9.17" length="5.09" shape="1165.48,995.16 1170.43,996.34"/>
    </edge>
    <edge id=":57_8" function="internal">
        <lane id=":57_8_0" index="0" allow="bus" speed="3.65" length="1.44" shape="1165.48,995.16 1166.89,994.82"/>
    </edge>
    <edge id=":57_10" function="internal">
        <lane id=":57_10_0" index="0" allow="bus" speed="9.17" length="13.09" shape="1170.43,996.34 1170.70,996.41 1174.99,995.97 1178.37,993.86 1180.83,990.07"/>
    </edge>
    <edge id=":57_11" function="internal">
        <lane id=":57_11_0" index="0" allow="bus" speed="3.65" length="3.23" shape="1166.89,994.82 1167.54,994.21 1167.44,993.32 1166.59,992.16"/>
    </edge>
    <edge id=":59_0" function="internal">
        <lane id=":59_0_0" index="0" allow="bus" speed="13.89" length="8.40" shape="935.19,625.29 932.68,625.20 930.97,624.38 929.27,623.56 926.76,623.49"/>
        <lane id=":59_0_1" index="1" speed="13.89" length="8.40" shape="935.19,625.29 927.31,626.64"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" speed="13.29" length="23.94" shape="1540.58,122.19 1537.80,126.64 1533.63,130.14 1528.07,132.68 1521.11,134.27"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" speed="13.89" length="25.39" shape="1540.58,122.19 1537.70,126.69 1533.14,132.46 1528.58,138.23 1525.74,142.75"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" speed="8.11" length="7.81" shape="1531.55,145.10 1532.98,139.49 1532.33,137.58"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" speed="4.69" length="5.35" shape="1531.55,145.10 1530.98,142.34 1529.82,141.02 1529.04,141.09"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" speed="8.11" length="12.84" shape="1532.33,137.58 1531.72,135.81 1527.76,134.07 1521.11,134.27"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" speed="4.69" length="3.79" shape="1529.04,141.09 1528.08,141.16 1525.74,142.75"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" speed="5.66" length="9.25" shape="1521.58,137.43 1524.36,137.40 1525.98,138.27 1526.44,140.06 1525.74,142.75"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" speed="3.65" length="4.67" shape="1521.58,137.43 1522.65,136.47 1522.93,135.62 1522.42,134.89 1521.11,134.27"/>
    </edge>
    <edge id=":60_0" function="internal">
        <lane id=":60_0_0" index="0" speed="13.89" length="7.99" shape="898.30,631.68 890.43,633.08"/>
    </edge>
    <edge id=":61_0" function="internal">
        <lane id=":61_0_0" index="0" speed="5.69" length="9.21" shape="889.33,633.28 886.58,633.40 884.92,632.58 884.35,630.82 884.86,628.11"/>
    </edge>
    <edge id=":61_1" function="internal">
        <lane id=":61_1_0" index="0" speed="13.89" length="11.66" shape="889.33,633.28 877.88,635.48"/>
    </edge>
    <edge id=":61_2" function="internal">
        <lane id=":61_2_0" index="0" allow="bus" speed="3.67" length="1.47" shape="889.33,633.28 888.27,634.29"/>
    </edge>
    <edge id=":61_6" function="internal">
        <lane id=":61_6_0" index="0" allow="bus" speed="3.67" length="3.28" shape="888.27,634.29 888.01,635.16 888.55,635.89 889.89,636.48"/>
    </edge>
    <edge id=":61_3" function="internal">
        <lane id=":61_3_0" index="0" allow="bus" speed="13.89" length="11.54" shape="878.54,638.61 889.89,636.48"/>
    </edge>
    <edge id=":61_4" function="internal">
        <lane id=":61_4_0" index="0" allow="bus" speed="9.65" length="1.93" shape="878.54,638.61 880.08,637.71 880.17,637.59"/>
    </edge>
    <edge id=":61_5" function="internal">
        <lane id=":61_5_0" index="0" allow="bus" speed="3.65" length="1.44" shape="878.54,638.61 879.55,637.58"/>
    </edge>
    <edge id=":61_7" function="internal">
        <lane id=":61_7_0" index="0" allow="bus" speed="9.65" length="10.64" shape="880.17,637.59 881.65,635.66 883.24,632.46 884.86,628.11"/>
    </edge>
    <edge id=":61_8" function="internal">
        <lane id=":61_8_0" index="0" allow="bus" speed="3.65" length="3.23" shape="879.55,637.58 879.77,636.71 879.22,636.01 877.88,635.48"/>
    </edge>
    <edge id=":62_0" function="internal">
        <lane id=":62_0_0" index="0" speed="13.89" length="9.07" shape="854.96,640.35 852.32,640.88 850.49,641.10 848.64,641.06 845.96,640.83"/>
    </edge>
    <edge id=":62_1" function="internal">
        <lane id=":62_1_0" index="0" speed="7.69" length="2.19" shape="854.96,640.35 853.13,641.27 853.04,641.39"/>
    </edge>
    <edge id=":62_2" function="internal">
        <lane id=":62_2_0" index="0" allow="bus" speed="3.65" length="1.44" shape="854.96,640.35 853.95,641.39"/>
    </edge>
    <edge id=":62_6" function="internal">
        <lane id=":62_6_0" index="0" speed="7.69" length="8.74" shape="853.04,641.39 851.82,643.12 851.03,645.90 850.77,649.62"/>
    </edge>
    <edge id=":62_7" function="internal">
        <lane id=":62_7_0" index="0" allow="bus" speed="3.65" length="3.23" shape="853.95,641.39 853.72,642.25 854.28,642.95 855.62,643.48"/>
    </edge>
    <edge id=":62_3" function="internal">
        <lane id=":62_3_0" index="0" allow="bus" speed="6.52" length="8.47" shape="845.67,644.04 847.90,644.56 849.49,645.66 850.45,647.34 850.77,649.62"/>
    </edge>
    <edge id=":62_4" function="internal">
        <lane id=":62_4_0" index="0" allow="bus" speed="13.89" length="10.04" shape="845.67,644.04 848.63,644.28 850.68,644.31 852.71,644.07 855.62,643.48"/>
    </edge>
    <edge id=":62_5" function="internal">
        <lane id=":62_5_0" index="0" allow="bus" speed="3.66" length="1.45" shape="845.67,644.04 846.94,643.35"/>
    </edge>
    <edge id=":62_8" function="internal">
        <lane id=":62_8_0" index="0" allow="bus" speed="3.66" length="3.26" shape="846.94,643.35 847.42,642.58 847.09,641.74 845.96,640.83"/>
    </edge>
    <edge id=":63_0" function="internal">
        <lane id=":63_0_0" index="0" speed="10.50" length="15.85" shape="947.02,611.07 944.95,616.77 943.00,620.91 941.16,623.52 939.43,624.57"/>
    </edge>
    <edge id=":63_1" function="internal">
        <lane id=":63_1_0" index="0" allow="bus" speed="7.77" length="11.03" shape="947.02,611.07 945.08,618.15 944.73,621.82"/>
    </edge>
    <edge id=":63_6" function="internal">
        <lane id=":63_6_0" index="0" allow="bus" speed="7.77" length="6.80" shape="944.73,621.82 944.60,623.08 945.60,625.89 948.07,626.55"/>
    </edge>
    <edge id=":63_2" function="internal">
        <lane id=":63_2_0" index="0" speed="13.89" length="8.33" shape="947.67,623.38 939.43,624.57"/>
    </edge>
    <edge id=":63_3" function="internal">
        <lane id=":63_3_0" index="0" allow="bus" speed="3.65" length="1.44" shape="947.67,623.38 946.58,624.32"/>
    </edge>
    <edge id=":63_7" function="internal">
        <lane id=":63_7_0" index="0" allow="bus" speed="3.65" length="3.23" shape="946.58,624.32 946.29,625.16 946.78,625.91 948.07,626.55"/>
    </edge>
    <edge id=":63_4" function="internal">
        <lane id=":63_4_0" index="0" allow="bus" speed="13.89" length="8.19" shape="939.97,627.74 948.07,626.55"/>
    </edge>
    <edge id=":63_5" function="internal">
        <lane id=":63_5_0" index="0" allow="bus" speed="3.66" length="1.45" shape="939.97,627.74 941.03,626.75"/>
    </edge>
    <edge id=":63_8" function="internal">
        <lane id=":63_8_0" index="0" allow="bus" speed="3.66" length="3.25" shape="941.03,626.75 941.29,625.89 940.76,625.16 939.43,624.57"/>
    </edge>
    <edge id=":64_0" function="internal">
        <lane id=":64_0_0" index="0" allow="bus" speed="13.89" length="8.40" shape="731.38,630.21 728.97,629.49 727.53,628.26 726.10,627.03 723.68,626.33"/>
        <lane id=":64_0_1" index="1" speed="13.89" length="8.40" shape="731.38,630.21 723.42,629.52"/>
    </edge>
    <edge id=":65_0" function="internal">
        <lane id=":65_0_0" index="0" speed="13.89" length="8.00" shape="699.88,627.61 691.91,626.98"/>
    </edge>
    <edge id=":66_0" function="internal">
        <lane id=":66_0_0" index="0" speed="13.89" length="17.04" shape="667.64,625.12 650.66,623.71"/>
    </edge>
    <edge id=":66_1" function="internal">
        <lane id=":66_1_0" index="0" allow="bus" speed="3.71" length="1.51" shape="667.64,625.12 666.32,625.84"/>
    </edge>
    <edge id=":66_6" function="internal">
        <lane id=":66_6_0" index="0" allow="bus" speed="3.71" length="3.38" shape="666.32,625.84 665.83,626.64 666.17,627.51 667.35,628.45"/>
    </edge>
    <edge id=":66_2" function="internal">
        <lane id=":66_2_0" index="0" allow="bus" speed="8.65" length="15.50" shape="659.89,640.82 661.26,635.24 662.95,631.32 664.99,629.06 667.35,628.45"/>
    </edge>
    <edge id=":66_3" function="internal">
        <lane id=":66_3_0" index="0" speed="9.66" length="22.45" shape="659.89,640.82 660.42,633.82 659.06,628.64 655.81,625.27 650.66,623.71"/>
    </edge>
    <edge id=":66_4" function="internal">
        <lane id=":66_4_0" index="0" allow="bus" speed="13.89" length="17.10" shape="650.32,626.89 667.35,628.45"/>
    </edge>
    <edge id=":66_5" function="internal">
        <lane id=":66_5_0" index="0" allow="bus" speed="3.65" length="1.44" shape="650.32,626.89 651.60,626.22"/>
    </edge>
    <edge id=":66_7" function="internal">
        <lane id=":66_7_0" index="0" allow="bus" speed="3.65" length="3.23" shape="651.60,626.22 652.08,625.47 651.77,624.63 650.66,623.71"/>
    </edge>
    <edge id=":68_0" function="internal">
        <lane id=":68_0_0" index="0" speed="6.04" length="9.07" shape="609.93,619.38 607.43,618.74 605.94,617.48 605.46,615.58 606.00,613.06"/>
    </edge>
    <edge id=":68_1" function="internal">
        <lane id=":68_1_0" index="0" speed="13.89" length="11.30" shape="609.93,619.38 598.70,618.16"/>
    </edge>
    <edge id=":68_2" function="internal">
        <lane id=":68_2_0" index="0" allow="bus" speed="3.65" length="1.44" shape="609.93,619.38 608.65,620.05"/>
    </edge>
    <edge id=":68_6" function="internal">
        <lane id=":68_6_0" index="0" allow="bus" speed="3.65" length="3.23" shape="608.65,620.05 608.17,620.80 608.48,621.64 609.59,622.56"/>
    </edge>
    <edge id=":68_3" function="internal">
        <lane id=":68_3_0" index="0" allow="bus" speed="13.89" length="11.30" shape="598.35,621.34 609.59,622.56"/>
    </edge>
    <edge id=":68_4" function="internal">
        <lane id=":68_4_0" index="0" allow="bus" speed="8.16" length="2.26" shape="598.35,621.34 600.49,621.00 600.57,620.94"/>
    </edge>
    <edge id=":68_5" function="internal">
        <lane id=":68_5_0" index="0" allow="bus" speed="3.65" length="1.44" shape="598.35,621.34 599.63,620.67"/>
    </edge>
    <edge id=":68_7" function="internal">
        <lane id=":68_7_0" index="0" allow="bus" speed="8.16" length="9.77" shape="600.57,620.94 602.48,619.51 604.31,616.86 606.00,613.06"/>
    </edge>
    <edge id=":68_8" function="internal">
        <lane id=":68_8_0" index="0" allow="bus" speed="3.65" length="3.23" shape="599.63,620.67 600.12,619.92 599.80,619.08 598.70,618.16"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" speed="13.89" length="19.10" shape="1436.63,117.92 1432.54,116.31 1427.85,114.14 1423.16,111.98 1419.08,110.38"/>
    </edge>
    <edge id=":7_1" function="internal">
        <lane id=":7_1_0" index="0" speed="3.65" length="1.44" shape="1436.63,117.92 1435.24,118.31"/>
    </edge>
    <edge id=":7_6" function="internal">
        <lane id=":7_6_0" index="0" speed="3.65" length="3.23" shape="1435.24,118.31 1434.62,118.95 1434.75,119.84 1435.65,120.96"/>
    </edge>
    <edge id=":7_2" function="internal">
        <lane id=":7_2_0" index="0" speed="7.93" length="14.06" shape="1423.09,122.86 1424.49,120.73 1427.05,119.70 1430.77,119.78 1435.65,120.96"/>
    </edge>
    <edge id=":7_3" function="internal">
        <lane id=":7_3_0" index="0" speed="8.18" length="14.78" shape="1423.09,122.86 1424.01,118.24 1423.65,114.63 1422.00,112.00 1419.08,110.38"/>
    </edge>
    <edge id=":7_4" function="internal">
        <lane id=":7_4_0" index="0" speed="13.89" length="19.02" shape="1418.08,113.69 1435.65,120.96"/>
    </edge>
    <edge id=":7_5" function="internal">
        <lane id=":7_5_0" index="0" speed="3.75" length="1.67" shape="1418.08,113.69 1419.57,113.24 1419.65,113.15"/>
    </edge>
    <edge id=":7_7" function="internal">
        <lane id=":7_7_0" index="0" speed="3.75" length="3.38" shape="1419.65,113.15 1420.23,112.53 1420.07,111.58 1419.08,110.38"/>
    </edge>
    <edge id=":70_0" function="internal">
        <lane id=":70_0_0" index="0" speed="13.89" length="11.40" shape="541.22,611.96 529.89,610.67"/>
    </edge>
    <edge id=":70_1" function="internal">
        <lane id=":70_1_0" index="0" allow="bus" speed="3.65" length="1.44" shape="541.22,611.96 539.94,612.63"/>
    </edge>
    <edge id=":70_6" function="internal">
        <lane id=":70_6_0" index="0" allow="bus" speed="3.65" length="3.23" shape="539.94,612.63 539.46,613.38 539.77,614.22 540.88,615.14"/>
    </edge>
    <edge id=":70_2" function="internal">
        <lane id=":70_2_0" index="0" allow="bus" speed="13.89" length="11.48" shape="529.47,613.88 540.88,615.14"/>
    </edge>
    <edge id=":70_3" function="internal">
        <lane id=":70_3_0" index="0" allow="bus" speed="3.67" length="1.46" shape="529.47,613.88 530.78,613.23"/>
    </edge>
    <edge id=":70_7" function="internal">
        <lane id=":70_7_0" index="0" allow="bus" speed="3.67" length="3.26" shape="530.78,613.23 531.28,612.48 530.99,611.63 529.89,610.67"/>
    </edge>
    <edge id=":70_4" function="internal">
        <lane id=":70_4_0" index="0" speed="5.89" length="9.11" shape="534.78,605.36 534.98,607.99 534.23,609.75 532.53,610.65 529.89,610.67"/>
    </edge>
    <edge id=":70_5" function="internal">
        <lane id=":70_5_0" index="0" allow="bus" speed="8.49" length="12.15" shape="534.78,605.36 535.92,609.47 537.32,612.48 538.97,614.36 540.88,615.14"/>
    </edge>
    <edge id=":71_0" function="internal">
        <lane id=":71_0_0" index="0" allow="bus" speed="13.89" length="8.39" shape="505.29,607.43 502.91,606.61 501.52,605.33 500.13,604.05 497.74,603.27"/>
        <lane id=":71_0_1" index="1" speed="13.89" length="8.39" shape="505.29,607.43 497.37,606.45"/>
    </edge>
    <edge id=":72_0" function="internal">
        <lane id=":72_0_0" index="0" speed="13.89" length="8.00" shape="470.68,603.32 462.73,602.40"/>
    </edge>
    <edge id=":73_0" function="internal">
        <lane id=":73_0_0" index="0" speed="8.79" length="11.85" shape="437.80,599.59 435.46,598.86 433.44,597.21 431.73,594.66 430.35,591.20"/>
    </edge>
    <edge id=":73_1" function="internal">
        <lane id=":73_1_0" index="0" speed="13.89" length="15.21" shape="437.80,599.59 422.75,597.35"/>
    </edge>
    <edge id=":73_2" function="internal">
        <lane id=":73_2_0" index="0" allow="bus" speed="3.67" length="1.46" shape="437.80,599.59 436.49,600.25"/>
    </edge>
    <edge id=":73_9" function="internal">
        <lane id=":73_9_0" index="0" allow="bus" speed="3.67" length="3.28" shape="436.49,600.25 435.99,601.01 436.30,601.86 437.41,602.81"/>
    </edge>
    <edge id=":73_3" function="internal">
        <lane id=":73_3_0" index="0" allow="bus" speed="13.89" length="15.38" shape="422.19,600.55 437.41,602.81"/>
    </edge>
    <edge id=":73_4" function="internal">
        <lane id=":73_4_0" index="0" allow="bus" speed="7.44" length="5.03" shape="422.19,600.55 427.09,600.70 427.21,600.64"/>
    </edge>
    <edge id=":73_5" function="internal">
        <lane id=":73_5_0" index="0" allow="bus" speed="3.67" length="1.46" shape="422.19,600.55 423.53,599.95"/>
    </edge>
    <edge id=":73_10" function="internal">
        <lane id=":73_10_0" index="0" allow="bus" speed="7.44" length="11.45" shape="427.21,600.64 430.08,599.19 431.17,596.03 430.35,591.20"/>
    </edge>
    <edge id=":73_11" function="internal">
        <lane id=":73_11_0" index="0" allow="bus" speed="3.67" length="3.28" shape="423.53,599.95 424.07,599.22 423.81,598.35 422.75,597.35"/>
    </edge>
    <edge id=":73_6" function="internal">
        <lane id=":73_6_0" index="0" speed="5.72" length="9.19" shape="427.30,592.16 427.75,594.85 427.15,596.61 425.48,597.45 422.75,597.35"/>
    </edge>
    <edge id=":73_7" function="internal">
        <lane id=":73_7_0" index="0" allow="bus" speed="10.04" length="15.55" shape="427.30,592.16 429.08,596.50 431.36,599.72 434.13,601.83 437.41,602.81"/>
    </edge>
    <edge id=":73_8" function="internal">
        <lane id=":73_8_0" index="0" speed="3.65" length="4.67" shape="427.30,592.16 428.42,593.06 429.30,593.21 429.95,592.59 430.35,591.20"/>
    </edge>
    <edge id=":78_0" function="internal">
        <lane id=":78_0_0" index="0" allow="bus" speed="8.97" length="12.72" shape="396.61,1083.11 395.26,1081.89 394.31,1079.50 393.75,1075.94 393.57,1071.22"/>
    </edge>
    <edge id=":78_1" function="internal">
        <lane id=":78_1_0" index="0" allow="bus" speed="13.89" length="17.36" shape="396.61,1083.11 392.70,1081.66 388.35,1080.06 384.26,1078.12 381.09,1075.63"/>
    </edge>
    <edge id=":78_2" function="internal">
        <lane id=":78_2_0" index="0" allow="bus" speed="3.65" length="1.44" shape="396.61,1083.11 395.19,1083.39"/>
    </edge>
    <edge id=":78_15" function="internal">
        <lane id=":78_15_0" index="0" allow="bus" speed="3.65" length="3.23" shape="395.19,1083.39 394.52,1083.97 394.58,1084.87 395.38,1086.07"/>
    </edge>
    <edge id=":78_3" function="internal">
        <lane id=":78_3_0" index="0" speed="12.27" length="20.36" shape="374.69,1099.70 380.80,1095.55 385.88,1092.88 389.92,1091.69 392.93,1091.98"/>
        <lane id=":78_3_1" index="1" speed="13.18" length="23.60" shape="372.79,1097.12 379.64,1092.55 385.49,1089.67 390.33,1088.49 394.16,1089.02"/>
    </edge>
    <edge id=":78_5" function="internal">
        <lane id=":78_5_0" index="0" speed="13.89" length="31.86" shape="372.79,1097.12 380.46,1090.69 385.95,1084.33 389.25,1078.03 390.37,1071.80"/>
    </edge>
    <edge id=":78_6" function="internal">
        <lane id=":78_6_0" index="0" allow="bus" speed="9.94" length="23.90" shape="370.89,1094.55 377.63,1088.87 381.57,1083.82 382.73,1079.41 381.09,1075.63"/>
    </edge>
    <edge id=":78_7" function="internal">
        <lane id=":78_7_0" index="0" speed="13.89" length="25.69" shape="369.55,1090.26 376.01,1089.52 381.33,1087.98 386.91,1087.26 394.16,1089.02"/>
        <lane id=":78_7_1" index="1" speed="13.89" length="25.69" shape="369.64,1087.06 376.20,1086.33 381.80,1084.82 387.74,1084.18 395.38,1086.07"/>
    </edge>
    <edge id=":78_9" function="internal">
        <lane id=":78_9_0" index="0" speed="11.20" length="18.16" shape="369.64,1087.06 378.68,1086.33 385.15,1083.54 386.43,1081.95"/>
    </edge>
    <edge id=":78_10" function="internal">
        <lane id=":78_10_0" index="0" allow="bus" speed="7.82" length="17.77" shape="369.64,1087.06 376.05,1086.33 380.96,1083.98 383.07,1080.31 382.43,1078.79"/>
    </edge>
    <edge id=":78_16" function="internal">
        <lane id=":78_16_0" index="0" speed="11.20" length="11.20" shape="386.43,1081.95 389.05,1078.70 390.37,1071.80"/>
    </edge>
    <edge id=":78_17" function="internal">
        <lane id=":78_17_0" index="0" allow="bus" speed="7.82" length="3.43" shape="382.43,1078.79 381.09,1075.63"/>
    </edge>
    <edge id=":78_11" function="internal">
        <lane id=":78_11_0" index="0" speed="13.89" length="18.40" shape="380.40,1076.19 383.82,1080.77 386.24,1084.00 389.17,1086.53 394.16,1089.02"/>
        <lane id=":78_11_1" index="1" speed="13.89" length="18.40" shape="382.89,1074.18 386.01,1078.40 388.18,1081.40 390.83,1083.76 395.38,1086.07"/>
    </edge>
    <edge id=":78_13" function="internal">
        <lane id=":78_13_0" index="0" speed="5.00" length="8.23" shape="382.89,1074.18 384.75,1076.04 386.08,1076.36 386.89,1075.14 387.17,1072.38"/>
    </edge>
    <edge id=":78_14" function="internal">
        <lane id=":78_14_0" index="0" allow="bus" speed="3.31" length="3.38" shape="382.89,1074.18 381.90,1073.87 381.27,1074.00 381.00,1074.59 381.09,1075.63"/>
    </edge>
    <edge id=":79_0" function="internal">
        <lane id=":79_0_0" index="0" speed="8.35" length="16.43" shape="641.31,824.05 636.33,823.31 632.91,821.47 631.06,818.53 630.77,814.50"/>
    </edge>
    <edge id=":79_1" function="internal">
        <lane id=":79_1_0" index="0" speed="13.89" length="19.01" shape="641.31,824.05 622.35,823.30"/>
        <lane id=":79_1_1" index="1" speed="13.89" length="19.01" shape="641.20,827.25 622.20,826.50"/>
        <lane id=":79_1_2" index="2" speed="13.89" length="19.01" shape="641.09,830.45 622.05,829.70"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" speed="13.89" length="8.30" shape="1252.33,796.58 1251.11,798.69 1249.79,799.85 1248.46,801.01 1247.22,803.10"/>
        <lane id=":8_0_1" index="1" speed="13.89" length="8.30" shape="1255.31,797.75 1254.08,799.87 1252.76,801.04 1251.43,802.21 1250.18,804.31"/>
        <lane id=":8_0_2" index="2" speed="13.89" length="8.30" shape="1255.31,797.75 1254.56,800.03 1254.24,801.65 1253.91,803.27 1253.14,805.53"/>
    </edge>
    <edge id=":81_0" function="internal">
        <lane id=":81_0_0" index="0" speed="8.11" length="15.37" shape="972.75,920.87 970.71,919.26 970.02,916.40 970.67,912.31 972.66,906.97"/>
    </edge>
    <edge id=":81_1" function="internal">
        <lane id=":81_1_0" index="0" speed="8.10" length="3.26" shape="972.75,920.87 969.56,920.19"/>
    </edge>
    <edge id=":81_2" function="internal">
        <lane id=":81_2_0" index="0" allow="bus" speed="3.65" length="1.44" shape="972.75,920.87 971.34,921.21"/>
    </edge>
    <edge id=":81_9" function="internal">
        <lane id=":81_9_0" index="0" speed="8.10" length="10.75" shape="969.56,920.19 969.02,920.07 965.88,920.62 963.32,922.54 961.35,925.80"/>
    </edge>
    <edge id=":81_10" function="internal">
        <lane id=":81_10_0" index="0" allow="bus" speed="3.65" length="3.23" shape="971.34,921.21 970.69,921.82 970.79,922.71 971.64,923.87"/>
    </edge>
    <edge id=":81_3" function="internal">
        <lane id=":81_3_0" index="0" allow="bus" speed="6.62" length="9.03" shape="964.30,927.05 965.57,924.95 967.21,923.72 969.24,923.36 971.64,923.87"/>
    </edge>
    <edge id=":81_4" function="internal">
        <lane id=":81_4_0" index="0" speed="13.89" length="22.12" shape="964.30,927.05 965.40,923.05 966.22,918.06 967.44,912.21 969.74,905.67"/>
    </edge>
    <edge id=":81_5" function="internal">
        <lane id=":81_5_0" index="0" speed="3.65" length="4.67" shape="964.30,927.05 964.03,925.64 963.45,924.95 962.56,925.01 961.35,925.80"/>
    </edge>
    <edge id=":81_6" function="internal">
        <lane id=":81_6_0" index="0" speed="6.95" length="10.59" shape="958.63,916.93 960.88,918.33 962.08,920.27 962.24,922.76 961.35,925.80"/>
    </edge>
    <edge id=":81_7" function="internal">
        <lane id=":81_7_0" index="0" allow="bus" speed="13.89" length="14.76" shape="958.63,916.93 961.96,918.56 965.11,920.46 968.28,922.32 971.64,923.87"/>
    </edge>
    <edge id=":81_8" function="internal">
        <lane id=":81_8_0" index="0" speed="8.84" length="17.06" shape="958.63,916.93 961.25,917.01 963.98,915.15 966.81,911.37 969.74,905.67"/>
    </edge>
    <edge id=":82_0" function="internal">
        <lane id=":82_0_0" index="0" speed="13.89" length="12.11" shape="1043.29,611.02 1031.33,612.86"/>
    </edge>
    <edge id=":82_1" function="internal">
        <lane id=":82_1_0" index="0" speed="8.76" length="2.56" shape="1043.29,611.02 1040.96,612.07"/>
    </edge>
    <edge id=":82_2" function="internal">
        <lane id=":82_2_0" index="0" allow="bus" speed="3.65" length="1.44" shape="1043.29,611.02 1042.28,612.05"/>
    </edge>
    <edge id=":82_6" function="internal">
        <lane id=":82_6_0" index="0" speed="8.76" length="10.27" shape="1040.96,612.07 1039.14,614.13 1037.81,617.21 1036.99,621.30"/>
    </edge>
    <edge id=":82_7" function="internal">
        <lane id=":82_7_0" index="0" allow="bus" speed="3.65" length="3.23" shape="1042.28,612.05 1042.06,612.91 1042.62,613.61 1043.96,614.15"/>
    </edge>
    <edge id=":82_3" function="internal">
        <lane id=":82_3_0" index="0" allow="bus" speed="6.04" length="9.07" shape="1031.73,616.04 1034.31,616.08 1036.05,616.98 1036.94,618.71 1036.99,621.30"/>
    </edge>
    <edge id=":82_4" function="internal">
        <lane id=":82_4_0" index="0" allow="bus" speed="13.89" length="12.37" shape="1031.73,616.04 1043.96,614.15"/>
    </edge>
    <edge id=":82_5" function="internal">
        <lane id=":82_5_0" index="0" allow="bus" speed="3.65" length="1.44" shape="1031.73,616.04 1032.82,615.10"/>
    </edge>
    <edge id=":82_8" function="internal">
        <lane id=":82_8_0" index="0" allow="bus" speed="3.65" length="3.23" shape="1032.82,615.10 1033.11,614.25 1032.62,613.51 1031.33,612.86"/>
    </edge>
    <edge id=":84_0" function="internal">
        <lane id=":84_0_0" index="0" allow="bus" speed="13.89" length="8.39" shape="1255.28,565.99 1252.77,565.98 1251.03,565.22 1249.31,564.46 1246.80,564.48"/>
        <lane id=":84_0_1" index="1" speed="13.89" length="8.39" shape="1255.28,565.99 1247.47,567.61"/>
    </edge>
    <edge id=":85_0" function="internal">
        <lane id=":85_0_0" index="0" speed="13.89" length="8.00" shape="1218.97,573.74 1211.14,575.41"/>
    </edge>
    <edge id=":86_0" function="internal">
        <lane id=":86_0_0" index="0" speed="6.40" length="9.04" shape="1259.15,384.91 1256.66,384.81 1254.84,383.92 1253.69,382.25 1253.21,379.81"/>
    </edge>
    <edge id=":86_1" function="internal">
        <lane id=":86_1_0" index="0" speed="3.65" length="1.44" shape="1259.15,384.91 1258.03,385.83"/>
    </edge>
    <edge id=":86_4" function="internal">
        <lane id=":86_4_0" index="0" speed="3.65" length="3.23" shape="1258.03,385.83 1257.72,386.67 1258.19,387.42 1259.47,388.10"/>
    </edge>
    <edge id=":86_2" function="internal">
        <lane id=":86_2_0" index="0" speed="13.89" length="10.95" shape="1248.77,390.20 1251.73,389.23 1254.02,388.70 1256.36,388.40 1259.47,388.10"/>
    </edge>
    <edge id=":86_3" function="internal">
        <lane id=":86_3_0" index="0" speed="8.37" length="7.74" shape="1248.77,390.20 1250.88,388.89 1252.32,386.72 1252.98,384.16"/>
    </edge>
    <edge id=":86_5" function="internal">
        <lane id=":86_5_0" index="0" speed="8.37" length="4.37" shape="1252.98,384.16 1253.10,383.69 1253.21,379.81"/>
    </edge>
    <edge id=":87_0" function="internal">
        <lane id=":87_0_0" index="0" speed="13.89" length="30.97" shape="826.57,899.03 829.73,886.86 832.54,878.02 835.00,872.49 837.13,870.28"/>
    </edge>
    <edge id=":87_1" function="internal">
        <lane id=":87_1_0" index="0" speed="13.89" length="39.35" shape="826.57,899.03 834.27,860.44"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" speed="10.31" length="18.11" shape="1234.35,834.48 1231.75,839.59 1228.78,843.17 1225.42,845.23 1221.68,845.77"/>
    </edge>
    <edge id=":9_1" function="internal">
        <lane id=":9_1_0" index="0" speed="13.89" length="35.60" shape="1237.31,835.70 1224.52,868.92"/>
    </edge>
    <edge id=":9_2" function="internal">
        <lane id=":9_2_0" index="0" speed="10.15" length="1.11" shape="1240.27,836.92 1239.93,837.98"/>
    </edge>
    <edge id=":9_3" function="internal">
        <lane id=":9_3_0" index="0" speed="3.38" length="2.55" shape="1240.27,836.92 1240.49,838.04 1240.95,838.57 1241.66,838.52"/>
    </edge>
    <edge id=":9_21" function="internal">
        <lane id=":9_21_0" index="0" speed="10.15" length="28.25" shape="1239.93,837.98 1237.56,845.42 1237.43,852.33 1240.70,857.10 1248.16,859.20"/>
    </edge>
    <edge id=":9_22" function="internal">
        <lane id=":9_22_0" index="0" speed="3.38" length="1.14" shape="1241.66,838.52 1242.60,837.89"/>
    </edge>
    <edge id=":9_4" function="internal">
        <lane id=":9_4_0" index="0" speed="6.18" length="10.07" shape="1248.91,846.45 1246.37,845.85 1244.96,844.43 1244.69,842.18 1245.56,839.11"/>
    </edge>
    <edge id=":9_5" function="internal">
        <lane id=":9_5_0" index="0" speed="13.89" length="27.24" shape="1248.91,846.45 1221.68,845.77"/>
        <lane id=":9_5_1" index="1" speed="13.89" length="27.24" shape="1248.73,849.65 1221.50,848.96"/>
        <lane id=":9_5_2" index="2" speed="13.89" length="27.24" shape="1248.54,852.84 1221.31,852.16"/>
    </edge>
    <edge id=":9_8" function="internal">
        <lane id=":9_8_0" index="0" speed="13.42" length="12.73" shape="1248.54,852.84 1240.73,853.46 1236.24,855.43"/>
    </edge>
    <edge id=":9_9" function="internal">
        <lane id=":9_9_0" index="0" speed="4.71" length="5.84" shape="1248.54,852.84 1246.06,854.29 1245.17,855.83 1245.64,856.93"/>
    </edge>
    <edge id=":9_23" function="internal">
        <lane id=":9_23_0" index="0" speed="13.42" length="18.30" shape="1236.24,855.43 1234.13,856.35 1228.73,861.50 1224.52,868.92"/>
    </edge>
    <edge id=":9_24" function="internal">
        <lane id=":9_24_0" index="0" speed="4.71" length="3.46" shape="1245.64,856.93 1245.87,857.47 1248.16,859.20"/>
    </edge>
    <edge id=":9_10" function="internal">
        <lane id=":9_10_0" index="0" speed="9.95" length="16.74" shape="1234.01,872.92 1236.12,869.48 1239.11,867.11 1243.00,865.81 1247.79,865.59"/>
    </edge>
    <edge id=":9_11" function="internal">
        <lane id=":9_11_0" index="0" speed="13.89" length="35.72" shape="1234.01,872.92 1245.56,839.11"/>
        <lane id=":9_11_1" index="1" speed="13.89" length="35.72" shape="1231.06,871.68 1242.60,837.89"/>
    </edge>
    <edge id=":9_13" function="internal">
        <lane id=":9_13_0" index="0" speed="9.23" length="9.77" shape="1228.12,870.43 1230.42,862.74 1230.30,861.01"/>
    </edge>
    <edge id=":9_14" function="internal">
        <lane id=":9_14_0" index="0" speed="3.91" length="2.35" shape="1228.12,870.43 1227.79,868.71 1227.40,868.26"/>
    </edge>
    <edge id=":9_25" function="internal">
        <lane id=":9_25_0" index="0" speed="9.23" length="14.42" shape="1230.30,861.01 1230.05,857.13 1227.02,853.60 1221.31,852.16"/>
    </edge>
    <edge id=":9_26" function="internal">
        <lane id=":9_26_0" index="0" speed="3.91" length="3.35" shape="1227.40,868.26 1227.08,867.88 1225.99,867.95 1224.52,868.92"/>
    </edge>
    <edge id=":9_15" function="internal">
        <lane id=":9_15_0" index="0" speed="5.89" length="9.10" shape="1220.70,862.80 1223.29,863.31 1224.78,864.50 1225.20,866.37 1224.52,868.92"/>
    </edge>
    <edge id=":9_16" function="internal">
        <lane id=":9_16_0" index="0" speed="13.89" length="27.23" shape="1220.70,862.80 1247.79,865.59"/>
        <lane id=":9_16_1" index="1" speed="13.89" length="27.23" shape="1220.88,859.60 1247.97,862.39"/>
        <lane id=":9_16_2" index="2" speed="13.89" length="27.23" shape="1221.07,856.41 1248.16,859.20"/>
    </edge>
    <edge id=":9_19" function="internal">
        <lane id=":9_19_0" index="0" speed="13.27" length="7.74" shape="1221.07,856.41 1227.50,855.53 1228.57,854.90"/>
    </edge>
    <edge id=":9_20" function="internal">
        <lane id=":9_20_0" index="0" speed="4.04" length="2.87" shape="1221.07,856.41 1222.72,855.44 1223.20,854.61"/>
    </edge>
    <edge id=":9_27" function="internal">
        <lane id=":9_27_0" index="0" speed="13.27" length="22.58" shape="1228.57,854.90 1233.24,852.15 1238.27,846.27 1242.60,837.89"/>
    </edge>
    <edge id=":9_28" function="internal">
        <lane id=":9_28_0" index="0" speed="4.04" length="3.35" shape="1223.20,854.61 1223.32,854.41 1222.85,853.31 1221.31,852.16"/>
    </edge>

    <edge id="1" from="1b" to="1" priority="-1" spreadType="center">
        <lane id="1_0" index="0" speed="13.89" length="0.20" shape="324.95,842.77 324.77,842.85"/>
        <lane id="1_1" index="1" speed="13.89" length="0.20" shape="326.20,845.72 326.02,845.80"/>
    </edge>
    <edge id="10" from="7" to="6" priority="-1" shape="1436.14,119.44 1490.89,136.88 1509.52,137.57 1529.33,134.69">
        <lane id="10_0" index="0" speed="13.89" length="88.78" shape="1435.65,120.96 1490.61,138.47 1509.61,139.17 1521.58,137.43"/>
    </edge>
    <edge id="103" from="19" to="12" priority="-1">
        <lane id="103_0" index="0" speed="13.89" length="137.89" shape="1440.49,365.16 1494.58,238.33"/>
        <lane id="103_1" index="1" speed="13.89" length="137.89" shape="1437.55,363.91 1491.64,237.07"/>
    </edge>
    <edge id="104" from="11" to="12" priority="-1" spreadType="center" shape="1510.58,180.13 1493.58,220.88">
        <lane id="104_0" index="0" speed="13.89" length="37.84" shape="1509.10,179.51 1494.54,214.43"/>
        <lane id="104_1" index="1" speed="13.89" length="37.84" shape="1512.06,180.75 1497.49,215.67"/>
    </edge>
    <edge id="109[0]" from="70" to="71" priority="-1">
        <lane id="109[0]_0" index="0" speed="13.89" length="24.82" shape="529.89,610.67 505.29,607.43"/>
    </edge>
    <edge id="109[1][0]+20003" from="71" to="72" priority="-1">
        <lane id="109[1][0]+20003_0" index="0" allow="bus" speed="13.89" length="26.88" shape="497.74,603.27 471.05,600.14"/>
        <lane id="109[1][0]+20003_1" index="1" speed="13.89" length="26.88" shape="497.37,606.45 470.68,603.32"/>
    </edge>
    <edge id="109[1][1]" from="72" to="73" priority="-1">
        <lane id="109[1][1]_0" index="0" speed="13.89" length="25.09" shape="462.73,602.40 437.80,599.59"/>
    </edge>
    <edge id="11" from="8" to="9" priority="-1" spreadType="center" shape="1251.33,801.50 1235.39,840.38">
        <lane id="11_0" index="0" speed="13.89" length="33.92" shape="1247.22,803.10 1234.35,834.48"/>
        <lane id="11_1" index="1" speed="13.89" length="33.92" shape="1250.18,804.31 1237.31,835.70"/>
        <lane id="11_2" index="2" speed="13.89" length="33.92" shape="1253.14,805.53 1240.27,836.92"/>
    </edge>
    <edge id="110" from="73" to="70" priority="-1">
        <lane id="110_0" index="0" allow="bus" speed="13.89" length="92.72" shape="437.41,602.81 529.47,613.88"/>
    </edge>
    <edge id="113" from="27" to="34" priority="-1" shape="258.52,566.13 235.89,474.63">
        <lane id="113_0" index="0" speed="13.89" length="80.38" shape="265.16,559.65 245.87,481.65"/>
        <lane id="113_1" index="1" speed="13.89" length="80.38" shape="262.05,560.42 242.76,482.40"/>
        <lane id="113_2" index="2" speed="13.89" length="80.38" shape="258.95,561.19 239.64,483.14"/>
    </edge>
    <edge id="114" from="78" to="114-end" priority="-1">
        <lane id="114_0" index="0" speed="13.89" length="693.70" shape="392.93,1091.98 1033.77,1357.58"/>
        <lane id="114_1" index="1" speed="13.89" length="693.70" shape="394.16,1089.02 1034.99,1354.62"/>
        <lane id="114_2" index="2" speed="13.89" length="693.70" shape="395.38,1086.07 1036.22,1351.67"/>
    </edge>
    <edge id="115" from="27" to="73" priority="-1">
        <lane id="115_0" index="0" allow="bus" speed="13.89" length="149.42" shape="274.84,575.82 422.19,600.55"/>
    </edge>
    <edge id="116" from="73" to="37" priority="-1">
        <lane id="116_0" index="0" speed="13.89" length="74.64" shape="422.75,597.35 349.21,584.60"/>
    </edge>
    <edge id="117" from="51" to="34" priority="-1">
        <lane id="117_0" index="0" speed="13.89" length="128.54" shape="371.72,432.65 248.31,468.58"/>
    </edge>
    <edge id="118" from="34" to="51" priority="-1">
        <lane id="118_0" index="0" speed="13.89" length="128.54" shape="249.20,471.65 372.61,435.72"/>
    </edge>
    <edge id="119" from="51" to="73" priority="-1">
        <lane id="119_0" index="0" speed="13.89" length="159.89" shape="379.64,439.54 427.30,592.16"/>
    </edge>
    <edge id="12" from="10" to="9" priority="-1" spreadType="center" shape="1207.01,929.48 1231.58,870.44">
        <lane id="12_0" index="0" speed="13.89" length="58.61" shape="1211.50,927.02 1234.01,872.92"/>
        <lane id="12_1" index="1" speed="13.89" length="58.61" shape="1208.55,925.79 1231.06,871.68"/>
        <lane id="12_2" index="2" speed="13.89" length="58.61" shape="1205.59,924.56 1228.12,870.43"/>
    </edge>
    <edge id="120" from="73" to="51" priority="-1">
        <lane id="120_0" index="0" speed="13.89" length="159.89" shape="430.35,591.20 382.69,438.59"/>
    </edge>
    <edge id="121" from="114-end" to="78" priority="-1">
        <lane id="121_0" index="0" allow="bus" speed="13.89" length="693.70" shape="1037.44,1348.71 396.61,1083.11"/>
    </edge>
    <edge id="122" from="79" to="0" priority="-1" spreadType="center" shape="622.20,826.50 527.77,822.19 460.20,817.69 452.27,817.25 410.08,816.25">
        <lane id="122_0" index="0" speed="13.89" length="211.92" shape="622.35,823.30 527.95,818.99 460.41,814.50 452.40,814.05 410.63,813.06"/>
        <lane id="122_1" index="1" speed="13.89" length="211.92" shape="622.20,826.50 527.77,822.19 460.20,817.69 452.27,817.25 410.56,816.26"/>
        <lane id="122_2" index="2" speed="13.89" length="211.92" shape="622.05,829.70 527.59,825.39 459.99,820.88 452.14,820.45 410.48,819.46"/>
    </edge>
    <edge id="124" from="204c" to="78" priority="-1">
        <lane id="124_0" index="0" speed="13.89" length="26.37" shape="363.85,1055.66 380.40,1076.19"/>
        <lane id="124_1" index="1" speed="13.89" length="26.37" shape="366.34,1053.65 382.89,1074.18"/>
    </edge>
    <edge id="125" from="44" to="78" priority="-1" spreadType="center" shape="351.12,1077.74 354.22,1082.18 367.98,1088.61 383.28,1089.05">
        <lane id="125_0" index="0" speed="13.89" length="12.30" shape="356.84,1085.17 367.60,1090.20 369.55,1090.26"/>
        <lane id="125_1" index="1" speed="13.89" length="12.30" shape="359.75,1083.00 368.36,1087.02 369.64,1087.06"/>
    </edge>
    <edge id="127" from="56" to="42" priority="-1" spreadType="center">
        <lane id="127_0" index="0" speed="13.89" length="15.68" shape="1351.04,582.83 1356.70,568.21"/>
        <lane id="127_1" index="1" speed="13.89" length="15.68" shape="1348.06,581.68 1353.72,567.05"/>
    </edge>
    <edge id="13" from="6" to="11" priority="-1" spreadType="center" shape="1526.02,142.07 1517.08,164.13">
        <lane id="13_0" index="0" speed="13.89" length="23.07" shape="1525.74,142.75 1517.08,164.13"/>
    </edge>
    <edge id="131" from="131-begin" to="51" priority="-1" spreadType="center" shape="299.20,105.50 305.89,168.13 309.58,182.25 334.70,267.50 375.89,422.57">
        <lane id="131_0" index="0" speed="13.89" length="326.90" shape="299.20,105.50 305.89,168.13 309.58,182.25 334.70,267.50 375.89,422.57"/>
    </edge>
    <edge id="133" from="133-begin" to="26" priority="-1">
        <lane id="133_0" index="0" speed="13.89" length="157.17" shape="57.74,531.87 209.90,571.23"/>
    </edge>
    <edge id="134" from="27" to="26" priority="-1" shape="244.18,576.94 220.32,572.13">
        <lane id="134_0" index="0" speed="13.89" length="11.30" shape="239.49,574.36 228.41,572.13"/>
    </edge>
    <edge id="134b" from="26" to="133-begin" priority="-1">
        <lane id="134b_0" index="0" speed="13.89" length="157.17" shape="210.70,568.13 58.54,528.77"/>
    </edge>
    <edge id="135" from="135-begin" to="81" priority="-1">
        <lane id="135_0" index="0" speed="13.89" length="187.20" shape="891.17,1099.38 964.30,927.05"/>
    </edge>
    <edge id="136" from="81" to="135-begin" priority="-1">
        <lane id="136_0" index="0" speed="13.89" length="187.20" shape="961.35,925.80 888.23,1098.12"/>
    </edge>
    <edge id="137" from="137-begin" to="57" priority="-1">
        <lane id="137_0" index="0" speed="13.89" length="192.62" shape="1361.38,1071.96 1183.23,998.70"/>
    </edge>
    <edge id="138" from="57" to="137-begin" priority="-1">
        <lane id="138_0" index="0" speed="13.89" length="192.62" shape="1182.02,1001.66 1360.16,1074.92"/>
    </edge>
    <edge id="14" from="12" to="6" priority="-1" spreadType="center" shape="1501.08,217.19 1532.33,143.25">
        <lane id="14_0" index="0" speed="13.89" length="78.26" shape="1501.08,217.19 1531.55,145.10"/>
    </edge>
    <edge id="15" from="13" to="12" priority="-1">
        <lane id="15_0" index="0" speed="13.89" length="91.43" shape="1394.03,242.92 1484.61,230.47"/>
    </edge>
    <edge id="153" from="31" to="63" priority="-1" spreadType="center" shape="1066.70,233.50 1009.27,421.75 1009.20,422.00 947.02,611.07">
        <lane id="153_0" index="0" speed="13.89" length="396.11" shape="1066.70,233.50 1009.27,421.75 1009.20,422.00 947.02,611.07"/>
    </edge>
    <edge id="159" from="50" to="32" priority="-1">
        <lane id="159_0" index="0" speed="13.89" length="227.63" shape="801.47,136.47 1017.66,207.70"/>
    </edge>
    <edge id="16" from="12" to="13" priority="-1">
        <lane id="16_0" index="0" speed="13.89" length="91.43" shape="1484.17,227.30 1393.60,239.75"/>
    </edge>
    <edge id="160" from="32" to="50" priority="-1">
        <lane id="160_0" index="0" speed="13.89" length="227.63" shape="1018.67,204.66 802.47,133.43"/>
    </edge>
    <edge id="161" from="52" to="79" priority="-1" spreadType="center" shape="833.70,831.75 781.14,831.75 752.89,831.07 641.20,827.25">
        <lane id="161_0" index="0" speed="13.89" length="192.57" shape="833.70,828.55 781.18,828.55 752.98,827.87 641.31,824.05"/>
        <lane id="161_1" index="1" speed="13.89" length="192.57" shape="833.70,831.75 781.14,831.75 752.89,831.07 641.20,827.25"/>
        <lane id="161_2" index="2" speed="13.89" length="192.57" shape="833.70,834.95 781.10,834.95 752.80,834.27 641.09,830.45"/>
    </edge>
    <edge id="165" from="165-begin" to="26" priority="-1" spreadType="center" shape="53.39,672.44 223.58,661.13 229.83,658.00 232.83,651.32 228.33,617.00 219.02,575.57">
        <lane id="165_0" index="0" speed="13.89" length="250.75" shape="53.39,672.44 223.58,661.13 229.83,658.00 232.83,651.32 228.33,617.00 221.48,586.50"/>
    </edge>
    <edge id="166" from="26" to="166-end" priority="-1" spreadType="center" shape="215.58,576.32 224.83,617.63 228.83,651.13 226.77,655.19 220.83,657.82 53.14,668.94">
        <lane id="166_0" index="0" speed="13.89" length="243.95" shape="218.03,587.27 224.83,617.63 228.83,651.13 226.77,655.19 220.83,657.82 53.14,668.94"/>
    </edge>
    <edge id="17" from="15" to="16" priority="-1" spreadType="center" shape="1024.95,816.82 1095.08,844.50 1116.70,849.32 1153.08,853.25">
        <lane id="17_0" index="0" speed="13.89" length="133.14" shape="1024.36,818.31 1094.61,846.03 1116.44,850.90 1151.91,854.73"/>
        <lane id="17_1" index="1" speed="13.89" length="133.14" shape="1025.54,815.33 1095.55,842.97 1116.96,847.74 1152.26,851.55"/>
    </edge>
    <edge id="171" from="62" to="52" priority="-1" spreadType="center" shape="850.77,642.88 850.77,654.25 842.02,823.94">
        <lane id="171_0" index="0" speed="13.89" length="173.84" shape="850.77,649.62 850.77,654.25 842.06,823.24"/>
    </edge>
    <edge id="173" from="68" to="48" priority="-1" spreadType="center" shape="605.70,613.88 620.52,573.69 644.52,512.82 673.58,436.88 678.45,424.57 681.64,416.57 708.27,352.25">
        <lane id="173_0" index="0" speed="13.89" length="271.06" shape="606.00,613.06 620.52,573.69 644.52,512.82 673.58,436.88 678.45,424.57 681.64,416.57 704.79,360.66"/>
    </edge>
    <edge id="179" from="81" to="57" priority="-1">
        <lane id="179_0" index="0" allow="bus" speed="13.89" length="206.53" shape="971.64,923.87 1165.48,995.16"/>
    </edge>
    <edge id="18" from="17" to="15" priority="-1" spreadType="center" shape="999.33,843.82 1009.77,819.82">
        <lane id="18_0" index="0" speed="13.89" length="26.17" shape="1000.80,844.46 1011.24,820.46"/>
        <lane id="18_1" index="1" speed="13.89" length="26.17" shape="997.86,843.18 1008.30,819.18"/>
    </edge>
    <edge id="180" from="57" to="81" priority="-1">
        <lane id="180_0" index="0" speed="13.89" length="206.53" shape="1166.59,992.16 972.75,920.87"/>
    </edge>
    <edge id="181" from="81" to="17" priority="-1" spreadType="center" shape="971.20,906.32 997.77,846.94">
        <lane id="181_0" index="0" speed="13.89" length="65.05" shape="972.66,906.97 999.23,847.59"/>
        <lane id="181_1" index="1" speed="13.89" length="65.05" shape="969.74,905.67 996.31,846.29"/>
    </edge>
    <edge id="185" from="70" to="68" priority="-1">
        <lane id="185_0" index="0" allow="bus" speed="13.89" length="57.81" shape="540.88,615.14 598.35,621.34"/>
    </edge>
    <edge id="186" from="68" to="70" priority="-1">
        <lane id="186_0" index="0" speed="13.89" length="57.81" shape="598.70,618.16 541.22,611.96"/>
    </edge>
    <edge id="187" from="63" to="82" priority="-1">
        <lane id="187_0" index="0" allow="bus" speed="13.89" length="84.31" shape="948.07,626.55 1031.73,616.04"/>
    </edge>
    <edge id="188" from="82" to="63" priority="-1">
        <lane id="188_0" index="0" speed="13.89" length="84.31" shape="1031.33,612.86 947.67,623.38"/>
    </edge>
    <edge id="189[0]" from="54" to="84" priority="-1">
        <lane id="189[0]_0" index="0" speed="13.89" length="5.72" shape="1260.89,564.87 1255.28,565.99"/>
    </edge>
    <edge id="189[1][0]+20000" from="84" to="85" priority="-1">
        <lane id="189[1][0]+20000_0" index="0" allow="bus" speed="13.89" length="29.15" shape="1246.80,564.48 1218.29,570.61"/>
        <lane id="189[1][0]+20000_1" index="1" speed="13.89" length="29.15" shape="1247.47,567.61 1218.97,573.74"/>
    </edge>
    <edge id="189[1][1]" from="85" to="82" priority="-1">
        <lane id="189[1][1]_0" index="0" speed="13.89" length="171.59" shape="1211.14,575.41 1043.29,611.02"/>
    </edge>
    <edge id="19" from="18" to="19" priority="-1">
        <lane id="19_0" index="0" speed="13.89" length="69.17" shape="1357.47,378.25 1426.27,371.08"/>
    </edge>
    <edge id="190" from="82" to="54" priority="-1">
        <lane id="190_0" index="0" allow="bus" speed="13.89" length="222.41" shape="1043.96,614.15 1261.53,568.05"/>
    </edge>
    <edge id="191" from="82" to="15" priority="-1">
        <lane id="191_0" index="0" speed="13.89" length="168.68" shape="1036.99,621.30 1016.09,788.67"/>
    </edge>
    <edge id="194" from="79" to="66" priority="-1" spreadType="center" shape="630.77,814.50 635.39,771.57 659.89,640.82">
        <lane id="194_0" index="0" speed="13.89" length="176.20" shape="630.77,814.50 635.39,771.57 659.89,640.82"/>
    </edge>
    <edge id="195" from="195-begin" to="50" priority="-1" spreadType="center" shape="832.02,0.00 829.77,12.69 823.39,38.38 819.70,50.50 809.08,87.00 796.89,122.75">
        <lane id="195_0" index="0" speed="13.89" length="126.94" shape="831.87,0.86 829.77,12.69 823.39,38.38 819.70,50.50 809.08,87.00 796.89,122.75"/>
    </edge>
    <edge id="197" from="46" to="70" priority="-1" spreadType="center" shape="487.83,406.94 493.08,427.82 494.95,434.07 500.52,458.38 502.58,470.32 509.52,489.00 535.33,607.88">
        <lane id="197_0" index="0" speed="13.89" length="204.11" shape="487.83,406.94 493.08,427.82 494.95,434.07 500.52,458.38 502.58,470.32 509.52,489.00 534.78,605.36"/>
    </edge>
    <edge id="1b" from="0" to="1b" priority="-1" spreadType="center" shape="404.63,818.60 327.11,840.90">
        <lane id="1b_0" index="0" speed="13.89" length="60.41" shape="398.46,818.71 340.41,835.41"/>
        <lane id="1b_1" index="1" speed="13.89" length="60.41" shape="399.34,821.79 341.29,838.49"/>
    </edge>
    <edge id="2" from="2" to="3" priority="-1" spreadType="center" shape="376.45,817.25 343.08,823.38">
        <lane id="2_0" index="0" speed="13.89" length="33.93" shape="375.87,814.10 342.50,820.23"/>
        <lane id="2_1" index="1" speed="13.89" length="33.93" shape="376.45,817.25 343.08,823.38"/>
        <lane id="2_2" index="2" speed="13.89" length="33.93" shape="377.03,820.40 343.66,826.53"/>
    </edge>
    <edge id="20" from="19" to="18" priority="-1">
        <lane id="20_0" index="0" speed="13.89" length="69.17" shape="1425.94,367.90 1357.13,375.07"/>
    </edge>
    <edge id="200" from="46" to="49" priority="-1" spreadType="center" shape="483.95,387.63 466.14,316.69">
        <lane id="200_0" index="0" speed="13.89" length="82.99" shape="483.95,387.63 463.74,307.14"/>
    </edge>
    <edge id="20001+87[1][0]" from="59" to="60" priority="-1">
        <lane id="20001+87[1][0]_0" index="0" allow="bus" speed="13.89" length="29.44" shape="926.76,623.49 897.75,628.53"/>
        <lane id="20001+87[1][0]_1" index="1" speed="13.89" length="29.44" shape="927.31,626.64 898.30,631.68"/>
    </edge>
    <edge id="20002+89[1][0]" from="64" to="65" priority="-1">
        <lane id="20002+89[1][0]_0" index="0" allow="bus" speed="13.89" length="23.62" shape="723.68,626.33 700.14,624.42"/>
        <lane id="20002+89[1][0]_1" index="1" speed="13.89" length="23.62" shape="723.42,629.52 699.88,627.61"/>
    </edge>
    <edge id="201" from="27" to="1c" priority="-1" spreadType="center" shape="253.52,595.69 292.39,741.63 309.20,808.94">
        <lane id="201_0" index="0" speed="13.89" length="220.40" shape="250.43,596.51 289.29,742.43 306.10,809.72"/>
        <lane id="201_1" index="1" speed="13.89" length="220.40" shape="253.52,595.69 292.39,741.63 309.20,808.94"/>
        <lane id="201_2" index="2" speed="13.89" length="220.40" shape="256.61,594.87 295.49,740.83 312.30,808.16"/>
    </edge>
    <edge id="201c" from="1c" to="1" priority="-1" spreadType="center">
        <lane id="201c_0" index="0" speed="13.89" length="8.17" shape="311.73,832.98 313.78,840.88"/>
        <lane id="201c_1" index="1" speed="13.89" length="8.17" shape="314.82,832.17 316.87,840.08"/>
        <lane id="201c_2" index="2" speed="13.89" length="8.17" shape="317.92,831.37 319.97,839.28"/>
    </edge>
    <edge id="202" from="3" to="29" priority="-1" spreadType="center" shape="326.08,815.07 319.64,790.82 306.39,738.32 287.95,663.50">
        <lane id="202_0" index="0" speed="13.89" length="164.29" shape="329.17,814.25 322.74,790.02 309.49,737.55 289.14,654.97"/>
        <lane id="202_1" index="1" speed="13.89" length="164.29" shape="326.08,815.07 319.64,790.82 306.39,738.32 286.04,655.73"/>
        <lane id="202_2" index="2" speed="13.89" length="164.29" shape="322.99,815.89 316.54,791.62 303.29,739.09 282.93,656.50"/>
    </edge>
    <edge id="203[0]" from="203-begin" to="78" priority="-1" spreadType="center">
        <lane id="203[0]_0" index="0" speed="13.89" length="401.19" shape="51.82,1337.84 374.69,1099.70"/>
        <lane id="203[0]_1" index="1" speed="13.89" length="401.19" shape="49.92,1335.26 372.79,1097.12"/>
        <lane id="203[0]_2" index="2" speed="13.89" length="401.19" shape="48.02,1332.68 370.89,1094.55"/>
    </edge>
    <edge id="203[1]" from="78" to="1b" priority="-1" spreadType="center" shape="392.02,1100.82 390.27,1094.57 390.39,1067.75 343.52,887.69 334.27,846.88">
        <lane id="203[1]_0" index="0" speed="13.89" length="229.75" shape="393.57,1071.22 393.59,1067.35 346.63,886.93 337.88,848.32"/>
        <lane id="203[1]_1" index="1" speed="13.89" length="229.75" shape="390.37,1071.80 390.39,1067.75 343.52,887.69 334.76,849.03"/>
        <lane id="203[1]_2" index="2" speed="13.89" length="229.75" shape="387.17,1072.38 387.19,1068.15 340.41,888.45 331.64,849.73"/>
    </edge>
    <edge id="203[1]b" from="1b" to="3" priority="-1" spreadType="center">
        <lane id="203[1]b_0" index="0" speed="13.89" length="0.20" shape="333.65,832.79 333.60,832.60"/>
        <lane id="203[1]b_1" index="1" speed="13.89" length="0.20" shape="330.55,833.59 330.50,833.40"/>
        <lane id="203[1]b_2" index="2" speed="13.89" length="0.20" shape="327.45,834.39 327.40,834.20"/>
    </edge>
    <edge id="204[1][0]" from="43" to="44" priority="-1" spreadType="center">
        <lane id="204[1][0]_0" index="0" speed="13.89" length="0.54" shape="347.78,1065.42 347.61,1065.94"/>
        <lane id="204[1][0]_1" index="1" speed="13.89" length="0.54" shape="350.82,1066.41 350.66,1066.92"/>
    </edge>
    <edge id="204[1][1]" from="44" to="204-end" priority="-1" spreadType="center" shape="348.45,1079.18 348.16,1088.94 342.95,1099.17 0.00,1347.94">
        <lane id="204[1][1]_0" index="0" speed="13.89" length="436.51" shape="345.00,1087.49 344.98,1088.13 340.45,1097.03 -1.88,1345.35"/>
        <lane id="204[1][1]_1" index="1" speed="13.89" length="436.51" shape="348.20,1087.58 348.16,1088.94 342.95,1099.17 0.00,1347.94"/>
        <lane id="204[1][1]_2" index="2" speed="13.89" length="436.51" shape="351.40,1087.68 351.34,1089.75 345.45,1101.31 1.88,1350.53"/>
    </edge>
    <edge id="204a[0]" from="1" to="204c" priority="-1" spreadType="center" shape="318.45,847.69 327.77,887.69 360.89,1026.13 361.64,1029.13 362.39,1035.82 360.20,1044.50">
        <lane id="204a[0]_0" index="0" speed="13.89" length="190.30" shape="316.56,853.66 324.66,888.43 357.78,1026.88 358.48,1029.70 359.15,1035.60 358.69,1037.40"/>
        <lane id="204a[0]_1" index="1" speed="13.89" length="190.30" shape="319.67,852.93 327.77,887.69 360.89,1026.13 361.64,1029.13 362.39,1035.82 361.79,1038.18"/>
        <lane id="204a[0]_2" index="2" speed="13.89" length="190.30" shape="322.79,852.21 330.88,886.95 364.00,1025.38 364.80,1028.56 365.63,1036.04 364.90,1038.97"/>
    </edge>
    <edge id="204b[0]" from="204c" to="43" priority="-1" spreadType="center">
        <lane id="204b[0]_0" index="0" speed="13.89" length="0.20" shape="352.19,1051.30 352.09,1051.48"/>
        <lane id="204b[0]_1" index="1" speed="13.89" length="0.20" shape="354.98,1052.86 354.88,1053.04"/>
        <lane id="204b[0]_2" index="2" speed="13.89" length="0.20" shape="357.78,1054.42 357.68,1054.59"/>
    </edge>
    <edge id="206" from="35" to="25" priority="-1" spreadType="center">
        <lane id="206_0" index="0" speed="13.89" length="95.43" shape="1271.17,115.45 1178.53,92.55"/>
    </edge>
    <edge id="209" from="34" to="209-end" priority="-1" spreadType="center" shape="238.14,464.44 142.20,80.38">
        <lane id="209_0" index="0" speed="13.89" length="396.59" shape="241.24,463.66 145.13,78.90"/>
        <lane id="209_1" index="1" speed="13.89" length="396.59" shape="238.14,464.44 142.02,79.67"/>
        <lane id="209_2" index="2" speed="13.89" length="396.59" shape="235.04,465.22 138.92,80.45"/>
    </edge>
    <edge id="210" from="210-begin" to="33" priority="-1" spreadType="center" shape="125.64,85.07 134.52,126.82 137.83,143.25 142.02,160.19 147.83,190.82 179.45,296.82 215.45,437.94">
        <lane id="210_0" index="0" speed="13.89" length="364.33" shape="122.51,85.74 131.39,127.47 134.71,143.95 138.89,160.87 144.72,191.58 176.37,297.67 212.35,438.73"/>
        <lane id="210_1" index="1" speed="13.89" length="364.33" shape="125.64,85.07 134.52,126.82 137.83,143.25 142.02,160.19 147.83,190.82 179.45,296.82 215.45,437.94"/>
        <lane id="210_2" index="2" speed="13.89" length="364.33" shape="128.77,84.40 137.65,126.17 140.95,142.55 145.15,159.51 150.94,190.06 182.53,295.97 218.55,437.15"/>
    </edge>
    <edge id="211" from="7" to="36" priority="-1" spreadType="center" shape="1419.08,110.38 1302.70,73.63">
        <lane id="211_0" index="0" speed="13.89" length="122.04" shape="1419.08,110.38 1302.70,73.63"/>
    </edge>
    <edge id="212" from="212-begin" to="7" priority="-1" spreadType="center" shape="1292.64,74.13 1418.08,113.69">
        <lane id="212_0" index="0" speed="13.89" length="131.53" shape="1292.64,74.13 1418.08,113.69"/>
    </edge>
    <edge id="218" from="86" to="30" priority="-1" spreadType="center">
        <lane id="218_0" index="0" speed="13.89" length="112.48" shape="1253.21,379.81 1247.44,267.47"/>
    </edge>
    <edge id="219" from="18" to="86" priority="-1">
        <lane id="219_0" index="0" speed="13.89" length="87.23" shape="1345.94,376.21 1259.15,384.91"/>
    </edge>
    <edge id="21a" from="20c" to="21m" priority="-1" spreadType="center" shape="1370.52,516.94 1383.08,496.50">
        <lane id="21a_0" index="0" speed="13.89" length="19.34" shape="1370.52,516.94 1380.64,500.47"/>
    </edge>
    <edge id="21b" from="21m" to="19" priority="-1" spreadType="center" shape="1383.08,496.50 1387.45,486.19 1434.27,382.32">
        <lane id="21b_0" index="0" speed="13.89" length="125.49" shape="1384.34,493.52 1387.45,486.19 1435.75,379.04"/>
    </edge>
    <edge id="22" from="19" to="21" priority="-1" spreadType="center">
        <lane id="22_0" index="0" speed="13.89" length="76.90" shape="1430.23,376.56 1398.70,446.71"/>
    </edge>
    <edge id="220" from="86" to="18" priority="-1">
        <lane id="220_0" index="0" speed="13.89" length="87.23" shape="1259.47,388.10 1346.26,379.40"/>
    </edge>
    <edge id="220b" from="220-begin" to="86" priority="-1" spreadType="center" shape="1200.58,413.94 1216.89,406.07 1237.77,394.19 1253.78,388.39">
        <lane id="220b_0" index="0" speed="13.89" length="53.83" shape="1200.58,413.94 1216.89,406.07 1237.77,394.19 1248.77,390.20"/>
    </edge>
    <edge id="222" from="87" to="222-end" priority="-1" spreadType="center" shape="834.27,860.44 838.20,840.57">
        <lane id="222_0" index="0" speed="13.89" length="20.25" shape="834.27,860.44 838.20,840.57"/>
    </edge>
    <edge id="224[0]" from="224-begin" to="87" priority="-1" spreadType="center">
        <lane id="224[0]_0" index="0" speed="13.89" length="302.86" shape="755.77,1193.50 826.57,899.03"/>
    </edge>
    <edge id="224[1]" from="87" to="81" priority="-1" spreadType="center" shape="832.02,876.38 832.14,875.94 832.89,873.25 835.89,870.63 839.02,869.75 844.14,870.63 959.89,917.44">
        <lane id="224[1]_0" index="0" speed="13.89" length="130.66" shape="837.13,870.28 839.02,869.75 844.14,870.63 958.63,916.93"/>
    </edge>
    <edge id="24" from="12" to="19" priority="-1">
        <lane id="24_0" index="0" speed="13.89" length="137.89" shape="1488.69,235.82 1434.61,362.65"/>
    </edge>
    <edge id="25" from="25-begin" to="23" priority="-1" shape="1637.77,668.63 1367.14,705.07 1328.77,710.63 1304.89,716.19">
        <lane id="25_0" index="0" speed="13.89" length="336.56" shape="1637.60,667.04 1366.92,703.49 1328.47,709.06 1304.53,714.63"/>
    </edge>
    <edge id="26" from="23" to="25-begin" priority="-1" shape="1304.89,716.19 1328.77,710.63 1367.14,705.07 1637.77,668.63">
        <lane id="26_0" index="0" speed="13.89" length="336.25" shape="1305.25,717.75 1329.07,712.20 1367.36,706.65 1638.03,670.21"/>
    </edge>
    <edge id="28" from="24" to="28-end" priority="-1" spreadType="center" shape="1131.02,47.94 1138.39,28.32 1177.27,38.57">
        <lane id="28_0" index="0" speed="13.89" length="60.54" shape="1131.24,47.35 1138.39,28.32 1177.27,38.57"/>
    </edge>
    <edge id="3" from="0" to="2" priority="-1" spreadType="center" shape="408.85,816.13 401.95,812.50 384.27,815.88">
        <lane id="3_0" index="0" speed="13.89" length="15.58" shape="400.37,811.17 383.97,814.31"/>
        <lane id="3_1" index="1" speed="13.89" length="15.58" shape="398.77,814.74 384.57,817.45"/>
    </edge>
    <edge id="30" from="25" to="30-end" priority="-1" spreadType="center">
        <lane id="30_0" index="0" speed="13.89" length="38.53" shape="1174.64,85.75 1185.64,48.82"/>
    </edge>
    <edge id="31" from="26" to="27" priority="-1" shape="215.25,570.96 232.45,574.63">
        <lane id="31_0" index="0" speed="13.89" length="11.38" shape="226.41,581.52 237.57,583.90"/>
        <lane id="31_1" index="1" allow="bus" speed="13.89" length="11.38" shape="227.07,578.39 238.20,580.77"/>
        <lane id="31_2" index="2" speed="13.89" length="11.38" shape="227.74,575.26 238.83,577.63"/>
    </edge>
    <edge id="32" from="25" to="28" priority="-1" spreadType="center">
        <lane id="32_0" index="0" speed="13.89" length="144.32" shape="1171.17,96.31 1122.18,232.06"/>
    </edge>
    <edge id="33" from="13" to="7" priority="-1" spreadType="center">
        <lane id="33_0" index="0" speed="13.89" length="116.63" shape="1389.05,234.42 1423.09,122.86"/>
    </edge>
    <edge id="34" from="29" to="27" priority="-1" spreadType="center" shape="284.02,647.69 266.58,580.25">
        <lane id="34_0" index="0" speed="13.89" length="58.10" shape="287.12,646.89 272.57,590.62"/>
        <lane id="34_1" index="1" speed="13.89" length="58.10" shape="284.02,647.69 269.47,591.44"/>
        <lane id="34_2" index="2" speed="13.89" length="58.10" shape="280.92,648.49 266.38,592.26"/>
    </edge>
    <edge id="35" from="28" to="30" priority="-1" shape="1131.52,242.69 1172.77,256.32 1188.58,258.25 1226.95,259.63 1242.20,259.57">
        <lane id="35_0" index="0" speed="13.89" length="112.61" shape="1131.02,244.21 1172.42,257.89 1188.45,259.85 1226.92,261.23 1241.28,261.17"/>
    </edge>
    <edge id="36" from="30" to="28" priority="-1" shape="1242.20,259.57 1226.95,259.63 1188.58,258.25 1172.77,256.32 1131.52,242.69">
        <lane id="36_0" index="0" speed="13.89" length="111.57" shape="1241.27,257.97 1226.98,258.03 1188.71,256.65 1173.12,254.75 1132.02,241.17"/>
    </edge>
    <edge id="37" from="13" to="30" priority="-1">
        <lane id="37_0" index="0" speed="13.89" length="128.27" shape="1379.47,241.64 1252.28,258.27"/>
    </edge>
    <edge id="38" from="30" to="13" priority="-1">
        <lane id="38_0" index="0" speed="13.89" length="128.27" shape="1252.70,261.44 1379.89,244.82"/>
    </edge>
    <edge id="39" from="31" to="28" priority="-1">
        <lane id="39_0" index="0" speed="13.89" length="40.97" shape="1075.09,225.89 1113.90,239.02"/>
    </edge>
    <edge id="4" from="3" to="1c" priority="-1" spreadType="center">
        <lane id="4_0" index="0" speed="13.89" length="0.20" shape="321.22,825.56 321.02,825.55"/>
    </edge>
    <edge id="40" from="28" to="31" priority="-1">
        <lane id="40_0" index="0" speed="13.89" length="40.97" shape="1114.92,235.99 1076.12,222.86"/>
    </edge>
    <edge id="41" from="31" to="32" priority="-1">
        <lane id="41_0" index="0" speed="13.89" length="37.24" shape="1065.21,219.31 1029.66,208.20"/>
    </edge>
    <edge id="42" from="32" to="31" priority="-1">
        <lane id="42_0" index="0" speed="13.89" length="37.24" shape="1028.71,211.25 1064.25,222.37"/>
    </edge>
    <edge id="43[0]" from="33" to="34" priority="-1" spreadType="center" shape="218.21,447.79 220.40,456.39">
        <lane id="43[0]_0" index="0" speed="13.89" length="20.98" shape="215.11,448.58 220.28,468.90"/>
        <lane id="43[0]_1" index="1" speed="13.89" length="20.98" shape="218.21,447.79 223.39,468.13"/>
        <lane id="43[0]_2" index="2" speed="13.89" length="20.98" shape="221.31,447.00 226.49,467.35"/>
    </edge>
    <edge id="43[1]" from="34" to="27" priority="-1" shape="232.48,484.84 250.35,559.94">
        <lane id="43[1]_0" index="0" speed="13.89" length="80.52" shape="224.70,486.69 243.34,565.05"/>
        <lane id="43[1]_1" index="1" speed="13.89" length="80.52" shape="227.81,485.95 246.45,564.28"/>
        <lane id="43[1]_2" index="2" speed="13.89" length="80.52" shape="230.92,485.21 249.56,563.51"/>
    </edge>
    <edge id="44" from="35" to="30" priority="-1" spreadType="center" shape="1276.27,117.25 1265.77,148.69 1251.27,195.50 1248.52,207.75 1246.70,256.38">
        <lane id="44_0" index="0" speed="13.89" length="134.68" shape="1274.72,121.89 1265.77,148.69 1251.27,195.50 1248.52,207.75 1246.84,252.58"/>
    </edge>
    <edge id="45" from="36" to="35" priority="-1" spreadType="center" shape="1288.45,80.88 1276.27,117.25">
        <lane id="45_0" index="0" speed="13.89" length="32.66" shape="1288.45,80.88 1278.08,111.85"/>
    </edge>
    <edge id="46" from="37" to="27" priority="-1">
        <lane id="46_0" index="0" speed="13.89" length="66.81" shape="342.37,576.96 276.45,566.21"/>
        <lane id="46_1" index="1" speed="13.89" length="66.81" shape="341.86,580.12 275.92,569.36"/>
        <lane id="46_2" index="2" speed="13.89" length="66.81" shape="341.34,583.28 275.39,572.52"/>
    </edge>
    <edge id="48" from="24" to="32" priority="-1" spreadType="center" shape="1116.77,59.00 1058.70,92.25 1038.83,156.69 1027.58,194.50">
        <lane id="48_0" index="0" speed="13.89" length="173.80" shape="1116.77,59.00 1058.70,92.25 1038.83,156.69 1027.58,194.50"/>
    </edge>
    <edge id="49" from="12" to="49-end" priority="-1" spreadType="center" shape="1507.45,230.57 1659.83,231.25">
        <lane id="49_0" index="0" speed="13.89" length="152.38" shape="1507.45,230.57 1659.83,231.25"/>
    </edge>
    <edge id="4c" from="1c" to="4-end" priority="-1" spreadType="center" shape="300.27,827.44 289.39,830.19 281.89,837.32 281.52,845.82 282.89,855.69 281.52,862.13 176.77,890.75">
        <lane id="4c_0" index="0" speed="13.89" length="155.22" shape="300.27,827.44 289.39,830.19 281.89,837.32 281.52,845.82 282.89,855.69 281.52,862.13 176.77,890.75"/>
    </edge>
    <edge id="50" from="13" to="18" priority="-1" spreadType="center">
        <lane id="50_0" index="0" speed="13.89" length="124.50" shape="1384.61,250.16 1353.35,370.67"/>
    </edge>
    <edge id="51" from="38" to="18" priority="-1" spreadType="center" shape="1301.83,457.19 1308.77,448.88 1322.02,434.25 1338.83,409.13 1347.64,388.44">
        <lane id="51_0" index="0" speed="13.89" length="83.28" shape="1301.83,457.19 1308.77,448.88 1322.02,434.25 1338.83,409.13 1347.64,388.44"/>
    </edge>
    <edge id="53[0]" from="39" to="40" priority="-1" spreadType="center" shape="1349.27,527.13 1343.64,531.88 1340.89,539.09">
        <lane id="53[0]_0" index="0" speed="13.89" length="6.52" shape="1346.38,527.47 1342.29,530.92 1341.58,532.79"/>
        <lane id="53[0]_1" index="1" speed="13.89" length="6.52" shape="1348.45,529.92 1344.99,532.84 1344.57,533.93"/>
    </edge>
    <edge id="53[1][0]" from="40" to="41" priority="-1" spreadType="center">
        <lane id="53[1][0]_0" index="0" speed="13.89" length="5.24" shape="1343.72,553.56 1346.93,557.71"/>
        <lane id="53[1][0]_1" index="1" speed="13.89" length="5.24" shape="1346.25,551.60 1349.46,555.75"/>
    </edge>
    <edge id="53[1][1][0]" from="41" to="42" priority="-1" spreadType="center">
        <lane id="53[1][1][0]_0" index="0" speed="13.89" length="0.20" shape="1351.31,560.77 1351.46,560.90"/>
        <lane id="53[1][1][0]_1" index="1" speed="13.89" length="0.20" shape="1353.43,558.37 1353.58,558.50"/>
    </edge>
    <edge id="53cd" from="39a" to="39" priority="-1" spreadType="center">
        <lane id="53cd_0" index="0" speed="13.89" length="2.26" shape="1357.94,521.94 1355.81,522.72"/>
        <lane id="53cd_1" index="1" speed="13.89" length="2.26" shape="1359.03,524.95 1356.91,525.73"/>
    </edge>
    <edge id="54" from="43" to="54-end" priority="-1" spreadType="center" shape="346.90,1057.79 67.33,936.57">
        <lane id="54_0" index="0" speed="13.89" length="301.28" shape="344.38,1054.95 67.97,935.10"/>
        <lane id="54_1" index="1" speed="13.89" length="301.28" shape="343.10,1057.89 66.69,938.04"/>
    </edge>
    <edge id="55" from="55-begin" to="55m" priority="-1" spreadType="center">
        <lane id="55_0" index="0" allow="bus" speed="13.89" length="279.35" shape="63.45,942.19 317.10,1059.24"/>
    </edge>
    <edge id="55b" from="55m" to="44" priority="-1" spreadType="center">
        <lane id="55b_0" index="0" allow="bus" speed="13.89" length="18.58" shape="322.83,1065.54 339.44,1073.88"/>
        <lane id="55b_1" index="1" allow="bus" speed="13.89" length="18.58" shape="324.26,1062.68 340.87,1071.02"/>
        <lane id="55b_2" index="2" speed="13.89" length="18.58" shape="325.70,1059.82 342.31,1068.16"/>
    </edge>
    <edge id="56a" from="45" to="56m" priority="-1" spreadType="center">
        <lane id="56a_0" index="0" speed="13.89" length="18.04" shape="1420.30,510.80 1403.27,516.75"/>
        <lane id="56a_1" index="1" speed="13.89" length="18.04" shape="1421.36,513.82 1404.32,519.77"/>
    </edge>
    <edge id="56b" from="56m" to="20b" priority="1" spreadType="center">
        <lane id="56b_0" index="0" speed="13.89" length="16.12" shape="1394.69,519.89 1379.61,525.58"/>
        <lane id="56b_1" index="1" speed="13.89" length="16.12" shape="1395.82,522.89 1380.74,528.58"/>
    </edge>
    <edge id="57[0]" from="46" to="47" priority="-1">
        <lane id="57[0]_0" index="0" speed="13.89" length="182.55" shape="492.72,398.33 666.56,342.63"/>
    </edge>
    <edge id="57[1]" from="47" to="48" priority="-1" shape="668.95,340.19 672.77,339.38 685.95,344.25 700.45,350.88">
        <lane id="57[1]_0" index="0" speed="13.89" length="29.69" shape="669.28,341.76 672.65,341.04 685.34,345.73 696.90,351.02"/>
    </edge>
    <edge id="58[0]" from="48" to="47" priority="-1" shape="704.27,331.63 689.95,326.19 679.08,323.07 670.45,322.75 665.27,325.88 668.95,340.19">
        <lane id="58[0]_0" index="0" speed="13.89" length="59.95" shape="704.84,330.13 690.46,324.67 679.33,321.48 670.03,321.13 663.42,325.13 667.40,340.59"/>
    </edge>
    <edge id="58[1]" from="47" to="46" priority="-1">
        <lane id="58[1]_0" index="0" speed="13.89" length="182.55" shape="665.59,339.59 491.74,395.29"/>
    </edge>
    <edge id="59" from="21" to="39a" priority="-1" spreadType="center">
        <lane id="59_0" index="0" speed="13.89" length="71.43" shape="1393.88,453.15 1362.06,517.10"/>
        <lane id="59_1" index="1" speed="13.89" length="71.43" shape="1396.75,454.58 1364.93,518.53"/>
    </edge>
    <edge id="60" from="49" to="60-end" priority="-1" spreadType="center" shape="461.70,297.19 445.20,232.19 439.95,211.82 433.95,185.38 427.95,164.75 423.52,122.38 419.83,92.00">
        <lane id="60_0" index="0" speed="13.89" length="209.90" shape="461.70,297.19 445.20,232.19 439.95,211.82 433.95,185.38 427.95,164.75 423.52,122.38 419.83,92.00"/>
    </edge>
    <edge id="61" from="50" to="48" priority="-1">
        <lane id="61_0" index="0" speed="13.89" length="199.87" shape="789.88,142.74 716.47,328.64"/>
    </edge>
    <edge id="62" from="48" to="50" priority="-1">
        <lane id="62_0" index="0" speed="13.89" length="199.87" shape="719.45,329.82 792.86,143.91"/>
    </edge>
    <edge id="65" from="51" to="46" priority="-1">
        <lane id="65_0" index="0" speed="13.89" length="98.88" shape="386.37,431.57 480.75,402.10"/>
    </edge>
    <edge id="66" from="46" to="51" priority="-1">
        <lane id="66_0" index="0" speed="13.89" length="98.88" shape="479.80,399.04 385.42,428.52"/>
    </edge>
    <edge id="67" from="9" to="23" priority="-1" spreadType="center" shape="1244.08,838.50 1261.14,797.25 1285.95,735.44">
        <lane id="67_0" index="0" speed="13.89" length="111.33" shape="1245.56,839.11 1262.62,797.85 1287.46,735.96"/>
        <lane id="67_1" index="1" speed="13.89" length="111.33" shape="1242.60,837.89 1259.66,796.65 1284.50,734.75"/>
    </edge>
    <edge id="68" from="23" to="8" priority="-1" spreadType="center" shape="1279.77,732.82 1263.02,773.82 1252.70,800.00">
        <lane id="68_0" index="0" speed="13.89" length="69.38" shape="1278.29,732.21 1261.54,773.22 1252.33,796.58"/>
        <lane id="68_1" index="1" speed="13.89" length="69.38" shape="1281.25,733.43 1264.50,774.42 1255.31,797.75"/>
    </edge>
    <edge id="69" from="15" to="52" priority="-1" spreadType="center" shape="1030.58,804.94 992.88,801.24 978.39,805.07 919.77,824.50 873.83,831.75 852.70,831.75">
        <lane id="69_0" index="0" speed="13.89" length="136.00" shape="984.65,801.76 977.93,803.54 919.39,822.94 873.70,830.15 852.70,830.15"/>
        <lane id="69_1" index="1" speed="13.89" length="136.00" shape="984.91,805.00 978.85,806.60 920.15,826.06 873.96,833.35 852.70,833.35"/>
    </edge>
    <edge id="71" from="16" to="9" priority="-1" spreadType="center" shape="1158.77,855.75 1190.33,857.94 1208.70,858.94">
        <lane id="71_0" index="0" speed="13.89" length="61.20" shape="1159.58,859.01 1190.13,861.13 1220.70,862.80"/>
        <lane id="71_1" index="1" speed="13.89" length="61.20" shape="1159.81,855.82 1190.33,857.94 1220.88,859.60"/>
        <lane id="71_2" index="2" speed="13.89" length="61.20" shape="1160.03,852.63 1190.53,854.75 1221.07,856.41"/>
    </edge>
    <edge id="72[0]" from="9" to="53" priority="-1" spreadType="center" shape="1224.39,849.13 1169.14,845.94 1121.08,840.07 1099.52,835.82 1048.95,816.34">
        <lane id="72[0]_0" index="0" speed="13.89" length="170.33" shape="1221.68,845.77 1169.43,842.75 1121.58,836.91 1100.41,832.73 1056.35,815.76"/>
        <lane id="72[0]_1" index="1" speed="13.89" length="170.33" shape="1221.50,848.96 1169.14,845.94 1121.08,840.07 1099.52,835.82 1055.20,818.75"/>
        <lane id="72[0]_2" index="2" speed="13.89" length="170.33" shape="1221.31,852.16 1168.85,849.13 1120.58,843.23 1098.63,838.91 1054.05,821.74"/>
    </edge>
    <edge id="72[1]" from="53" to="15" priority="-1" spreadType="center" shape="1048.95,816.34 1030.58,808.94">
        <lane id="72[1]_0" index="0" speed="13.89" length="19.40" shape="1046.99,813.83 1028.99,806.58"/>
        <lane id="72[1]_1" index="1" speed="13.89" length="19.40" shape="1045.80,816.80 1027.82,809.55"/>
    </edge>
    <edge id="74" from="23" to="53" priority="-1" spreadType="center" shape="1280.33,719.50 1250.77,726.38 1178.33,743.07 1115.95,761.57 1070.33,774.75 1061.64,782.13 1058.64,793.88 1059.02,804.07 1057.33,808.69 1048.95,816.34">
        <lane id="74_0" index="0" speed="13.89" length="255.03" shape="1276.90,720.30 1250.77,726.38 1178.33,743.07 1115.95,761.57 1070.33,774.75 1061.64,782.13 1058.64,793.88 1059.02,804.07 1057.33,808.69 1055.36,810.49"/>
    </edge>
    <edge id="75" from="38" to="54" priority="-1" spreadType="center" shape="1288.52,469.82 1281.70,477.25 1275.58,486.69 1269.08,497.69 1264.20,516.44 1263.89,527.44 1264.89,537.50 1265.20,549.82 1265.52,565.57">
        <lane id="75_0" index="0" speed="13.89" length="95.45" shape="1288.52,469.82 1281.70,477.25 1275.58,486.69 1269.08,497.69 1264.20,516.44 1263.89,527.44 1264.89,537.50 1265.20,549.82 1265.37,558.34"/>
    </edge>
    <edge id="77[0]" from="54" to="40" priority="-1" shape="1265.52,565.57 1301.02,557.75 1309.45,555.00 1328.20,549.94 1336.70,549.82">
        <lane id="77[0]_0" index="0" allow="bus" speed="13.89" length="67.13" shape="1271.41,565.91 1301.44,559.30 1309.91,556.53 1328.42,551.54 1336.72,551.42"/>
    </edge>
    <edge id="77[1][0]" from="42" to="20a" priority="-1" spreadType="center" shape="1358.70,560.88 1366.70,559.32 1371.70,556.82 1376.89,552.88 1379.58,548.00 1380.04,537.82">
        <lane id="77[1][0]_0" index="0" speed="13.89" length="29.56" shape="1361.96,561.88 1367.22,560.85 1372.55,558.18 1378.13,553.95 1381.16,548.45 1381.48,541.34"/>
        <lane id="77[1][0]_1" index="1" speed="13.89" length="29.56" shape="1361.34,558.73 1366.18,557.79 1370.85,555.46 1375.65,551.81 1378.00,547.55 1378.29,541.20"/>
    </edge>
    <edge id="77[1][1]" from="20a" to="77-end" priority="-1" spreadType="center" shape="1380.04,537.82 1426.27,517.63 1499.70,488.69 1817.58,364.94">
        <lane id="77[1][1]_0" index="0" speed="13.89" length="464.98" shape="1385.09,535.61 1426.27,517.63 1499.70,488.69 1817.58,364.94"/>
    </edge>
    <edge id="77ab" from="20a" to="20b" priority="2" spreadType="center">
        <lane id="77ab_0" index="0" speed="13.89" length="0.74" shape="1379.52,533.83 1379.13,533.19"/>
        <lane id="77ab_1" index="1" speed="13.89" length="0.74" shape="1376.77,535.47 1376.39,534.84"/>
    </edge>
    <edge id="77bc" from="20b" to="20c" priority="-1" spreadType="center">
        <lane id="77bc_0" index="0" speed="13.89" length="0.93" shape="1372.67,526.00 1371.86,525.54"/>
        <lane id="77bc_1" index="1" speed="13.89" length="0.93" shape="1371.06,528.77 1370.25,528.31"/>
    </edge>
    <edge id="77cd" from="20c" to="39a" priority="-1" spreadType="center">
        <lane id="77cd_0" index="0" speed="13.89" length="0.20" shape="1364.36,521.90 1364.17,521.83"/>
        <lane id="77cd_1" index="1" speed="13.89" length="0.20" shape="1363.27,524.91 1363.09,524.85"/>
    </edge>
    <edge id="78[0]" from="78-begin" to="45" priority="-1" spreadType="center">
        <lane id="78[0]_0" index="0" speed="13.89" length="413.70" shape="1814.27,360.69 1428.29,509.57"/>
    </edge>
    <edge id="78[1][1]" from="40" to="54" priority="-1" shape="1336.70,539.00 1324.45,545.13 1265.52,565.57">
        <lane id="78[1][1]_0" index="0" speed="13.89" length="69.98" shape="1335.98,537.57 1323.83,543.65 1270.56,562.13"/>
    </edge>
    <edge id="79" from="41" to="23" priority="-1" spreadType="center" shape="1348.14,562.63 1348.02,570.63 1346.52,575.75 1321.52,637.75 1292.64,705.07">
        <lane id="79_0" index="0" speed="13.89" length="150.90" shape="1348.13,563.01 1348.02,570.63 1346.52,575.75 1321.52,637.75 1293.49,703.08"/>
    </edge>
    <edge id="8" from="5" to="6" priority="-1" spreadType="center" shape="1566.14,68.44 1562.02,71.50 1540.58,122.19">
        <lane id="8_0" index="0" speed="13.89" length="74.61" shape="1577.73,59.83 1562.02,71.50 1540.58,122.19"/>
    </edge>
    <edge id="80" from="23" to="56" priority="-1" spreadType="center" shape="1298.20,705.07 1326.58,637.82 1348.39,585.25">
        <lane id="80_0" index="0" speed="13.89" length="125.15" shape="1298.20,705.07 1326.58,637.82 1346.57,589.64"/>
    </edge>
    <edge id="82" from="39" to="38" priority="-1" spreadType="center" shape="1346.77,517.88 1305.45,471.32">
        <lane id="82_0" index="0" speed="13.89" length="62.25" shape="1346.77,517.88 1305.45,471.32"/>
    </edge>
    <edge id="83" from="57" to="10" priority="-1" spreadType="center" shape="1180.83,990.07 1207.01,929.48">
        <lane id="83_0" index="0" speed="13.89" length="62.01" shape="1180.83,990.07 1205.43,933.15"/>
    </edge>
    <edge id="84" from="9" to="57" priority="-1" spreadType="center" shape="1224.83,868.19 1173.83,989.19">
        <lane id="84_0" index="0" speed="13.89" length="128.55" shape="1224.52,868.92 1174.59,987.38"/>
    </edge>
    <edge id="85" from="85-begin" to="9" priority="-1" spreadType="center" shape="1576.45,906.38 1362.89,861.19 1301.70,852.44 1259.70,850.32 1257.58,850.19">
        <lane id="85_0" index="0" speed="13.89" length="333.15" shape="1577.11,903.25 1363.45,858.04 1302.01,849.25 1259.86,847.12 1248.91,846.45"/>
        <lane id="85_1" index="1" speed="13.89" length="333.15" shape="1576.45,906.38 1362.89,861.19 1301.70,852.44 1259.70,850.32 1248.73,849.65"/>
        <lane id="85_2" index="2" speed="13.89" length="333.15" shape="1575.79,909.51 1362.33,864.34 1301.39,855.63 1259.54,853.52 1248.54,852.84"/>
    </edge>
    <edge id="86" from="9" to="86-end" priority="-1" spreadType="center" shape="1239.27,861.88 1308.14,865.94 1350.27,870.88 1564.33,919.44">
        <lane id="86_0" index="0" speed="13.89" length="322.19" shape="1247.79,865.59 1307.86,869.13 1349.73,874.04 1563.62,922.56"/>
        <lane id="86_1" index="1" speed="13.89" length="322.19" shape="1247.97,862.39 1308.14,865.94 1350.27,870.88 1564.33,919.44"/>
        <lane id="86_2" index="2" speed="13.89" length="322.19" shape="1248.16,859.20 1308.42,862.75 1350.81,867.72 1565.04,916.32"/>
    </edge>
    <edge id="87[0]" from="63" to="59" priority="-1">
        <lane id="87[0]_0" index="0" speed="13.89" length="4.30" shape="939.43,624.57 935.19,625.29"/>
    </edge>
    <edge id="87[1][1]" from="60" to="61" priority="-1">
        <lane id="87[1][1]_0" index="0" speed="13.89" length="1.12" shape="890.43,633.08 889.33,633.28"/>
    </edge>
    <edge id="88" from="61" to="63" priority="-1">
        <lane id="88_0" index="0" allow="bus" speed="13.89" length="50.84" shape="889.89,636.48 939.97,627.74"/>
    </edge>
    <edge id="89[0]" from="62" to="64" priority="-1">
        <lane id="89[0]_0" index="0" speed="13.89" length="115.07" shape="845.96,640.83 731.38,630.21"/>
    </edge>
    <edge id="89[1][1]" from="65" to="66" priority="-1">
        <lane id="89[1][1]_0" index="0" speed="13.89" length="24.34" shape="691.91,626.98 667.64,625.12"/>
    </edge>
    <edge id="9" from="6" to="7" priority="-1" shape="1529.33,134.69 1509.52,137.57 1490.89,136.88 1436.14,119.44">
        <lane id="9_0" index="0" speed="13.89" length="87.32" shape="1521.11,134.27 1509.43,135.97 1491.17,135.29 1436.63,117.92"/>
    </edge>
    <edge id="90" from="66" to="62" priority="-1">
        <lane id="90_0" index="0" allow="bus" speed="13.89" length="179.00" shape="667.35,628.45 845.67,644.04"/>
    </edge>
    <edge id="91" from="66" to="68" priority="-1">
        <lane id="91_0" index="0" speed="13.89" length="40.96" shape="650.66,623.71 609.93,619.38"/>
    </edge>
    <edge id="92" from="68" to="66" priority="-1">
        <lane id="92_0" index="0" allow="bus" speed="13.89" length="40.96" shape="609.59,622.56 650.32,626.89"/>
    </edge>
    <edge id="93" from="31" to="24" priority="-1" spreadType="center">
        <lane id="93_0" index="0" speed="13.89" length="165.71" shape="1072.65,215.76 1127.20,59.29"/>
    </edge>
    <edge id="97" from="61" to="32" priority="-1" spreadType="center">
        <lane id="97_0" index="0" speed="13.89" length="435.25" shape="884.86,628.11 1021.63,214.91"/>
    </edge>
    <edge id="m1" from="56m" to="21m" priority="-1" spreadType="center">
        <lane id="m1_0" index="0" speed="13.89" length="17.38" shape="1396.37,514.08 1385.89,500.21"/>
    </edge>
    <edge id="m2" from="78" to="43" priority="-1" spreadType="center" shape="381.61,1076.22 369.98,1062.94 357.93,1058.24">
        <lane id="m2_0" index="0" allow="bus" speed="13.89" length="26.36" shape="381.09,1075.63 369.98,1062.94 361.14,1059.49"/>
    </edge>
    <edge id="m90" from="61" to="62" priority="-1">
        <lane id="m90_0" index="0" speed="13.89" length="23.43" shape="877.88,635.48 854.96,640.35"/>
    </edge>
    <edge id="m91" from="62" to="61" priority="-1">
        <lane id="m91_0" index="0" allow="bus" speed="13.89" length="23.43" shape="855.62,643.48 878.54,638.61"/>
    </edge>

    <tlLogic id="209" type="static" programID="0" offset="0">
        <phase duration="42" state="rrGgGgGggGGg"/>
        <phase duration="3"  state="rryyyyyyyyyy"/>
        <phase duration="42" state="ggGgrrrrrGGG"/>
        <phase duration="3"  state="yyyyrrrrryyy"/>
    </tlLogic>
    <tlLogic id="210" type="static" programID="0" offset="0">
        <phase duration="24" state="rrrrGGGGggrrrrrrGGGGggrrrrGGGGgGGGgg"/>
        <phase duration="3"  state="rrrryyyyyyrrrrrryyyyyyrrrryyyyyyyyyy"/>
        <phase duration="24" state="GgggrrrrrrggggggGGGGGgrrrrGGGGGrrrrr"/>
        <phase duration="3"  state="ygggrrrrrrggygggyyyyyyrrrryyyyyrrrrr"/>
        <phase duration="6"  state="rgggrrrrrrggrgggGGGGGgrrrrGGGGGrrrrr"/>
        <phase duration="3"  state="ryyyrrrrrryyryyyyyyyyyrrrryyyyyrrrrr"/>
        <phase duration="24" state="rrrrrrrrrrrrrrrrGGGGGGggggGGGGgrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrryyyyyyyyyyyyyyyrrrrr"/>
    </tlLogic>
    <tlLogic id="219" type="static" programID="0" offset="0">
        <phase duration="38" state="GGggrrrrrrGGGggrrrrrr"/>
        <phase duration="3"  state="yyggrrrrrryyyggrrrrrr"/>
        <phase duration="6"  state="rrGGrrrrrrrrrGGrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrrrrryyrrrrrr"/>
        <phase duration="37" state="rrrrGGGGggrrrrrGGGGgg"/>
        <phase duration="3"  state="rrrryyyyyyrrrrryyyyyy"/>
    </tlLogic>
    <tlLogic id="220" type="static" programID="0" offset="0">
        <phase duration="12" state="GGrrrrrrrGGrrr"/>
        <phase duration="3"  state="yyrrrrrrryyrrr"/>
        <phase duration="15" state="rrrrrGGGrGGrrr"/>
        <phase duration="3"  state="rrrrryyyryyrrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrGrrrrr"/>
        <phase duration="3"  state="rrrrrrrryrrrrr"/>
        <phase duration="15" state="rrGGGrrrrGGGrr"/>
        <phase duration="3"  state="rryyyrrrryyyrr"/>
        <phase duration="1"  state="rrrrrrrrrrrrrr"/>
        <phase duration="15" state="rrGGGrrrrGGrGG"/>
        <phase duration="3"  state="rryyyrrrryyryy"/>
        <phase duration="1"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="221" type="static" programID="0" offset="0">
        <phase duration="18" state="ggGGGGGGrrrrGGGrrrrrrGGGG"/>
        <phase duration="3"  state="yyyyyyyyrrrryyyrrrrrryyyy"/>
        <phase duration="20" state="ggGGGrrrGGGGGGGrrrrrrGGGG"/>
        <phase duration="3"  state="yyyyyrrryyyyyyyrrrrrryyyy"/>
        <phase duration="20" state="rrGGGrrrrrrrrrrGGGGrrrrrr"/>
        <phase duration="3"  state="rryyyrrrrrrrrrryyyyrrrrrr"/>
        <phase duration="20" state="rrGGGrrrrrrrGGGrrrrGGrrrr"/>
        <phase duration="3"  state="rryyyrrrrrrryyyrrrryyrrrr"/>
    </tlLogic>
    <tlLogic id="235" type="static" programID="0" offset="0">
        <phase duration="15" state="GGGGGrrrrrrrrrrrrrrrrrrGGGG"/>
        <phase duration="3"  state="yyyyyrrrrrrrrrrrrrrrrrryyyy"/>
        <phase duration="15" state="rrrrrGGGrrrrrrrrrrrGGGGrrrr"/>
        <phase duration="3"  state="rrrrryyyrrrrrrrrrrryyyyrrrr"/>
        <phase duration="15" state="rrrrrrrrGGgGrrrrrrrGGGGrrrr"/>
        <phase duration="3"  state="rrrrrrrryyyyrrrrrrryyyyrrrr"/>
        <phase duration="15" state="rrrrrrrrrrrrGGGrrrrrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrryyyrrrrrrrrrrrr"/>
        <phase duration="15" state="rrrrrrrrrrrrrrrGGGGrrrrrrrr"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrryyyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="273" type="static" programID="0" offset="0">
        <phase duration="38" state="GGggGGggrrrr"/>
        <phase duration="3"  state="yyggyyggrrrr"/>
        <phase duration="6"  state="rrGGrrGGrrrr"/>
        <phase duration="3"  state="rryyrryyrrrr"/>
        <phase duration="37" state="GrrrrrrrGGGg"/>
        <phase duration="3"  state="yrrrrrrryyyy"/>
    </tlLogic>

    <junction id="0" type="priority" x="400.98" y="817.04" incLanes="122_0 122_1 122_2" intLanes=":0_0_0 :0_0_1 :0_2_0 :0_2_1" shape="410.67,811.46 410.44,821.06 408.13,821.08 406.42,821.25 405.03,821.58 403.66,822.04 402.01,822.62 399.78,823.32 398.01,817.17 397.97,816.52 401.17,809.39 403.20,809.22 404.68,809.50 405.89,810.04 407.11,810.67 408.61,811.21">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="1" type="traffic_light" x="318.71" y="847.16" incLanes="1_0 1_1 201c_0 201c_1 201c_2" intLanes=":1_5_0 :1_6_0 :1_2_0 :1_2_1 :1_2_2" shape="325.46,840.82 327.96,846.71 325.61,848.11 324.87,848.92 324.41,849.82 324.23,850.79 324.35,851.84 315.00,854.02 312.23,841.29 321.52,838.88 322.33,840.54 322.93,840.99 323.65,841.19 324.49,841.13">
        <request index="0" response="11100" foes="11100" cont="1"/>
        <request index="1" response="11100" foes="11100" cont="1"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00011" cont="0"/>
    </junction>
    <junction id="10" type="priority" x="1206.01" y="929.48" incLanes="83_0" intLanes=":10_0_0 :10_0_1 :10_0_2" shape="1204.11,923.95 1212.98,927.64 1211.04,930.12 1209.96,930.72 1208.86,931.31 1207.82,932.23 1206.89,933.78 1203.96,932.51 1204.39,929.42 1204.05,928.24 1203.72,927.05 1203.65,925.68">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="11" type="priority" x="1516.08" y="164.07" incLanes="13_0" intLanes=":11_0_0 :11_0_1" shape="1515.60,163.53 1518.56,164.73 1517.29,168.20 1516.55,170.84 1516.08,173.06 1515.60,175.28 1514.84,177.91 1513.53,181.36 1507.63,178.90">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="114-end" type="priority" x="1036.83" y="1350.19" incLanes="114_0 114_1 114_2" intLanes=":114-end_0_0" shape="1036.83,1350.19 1033.15,1359.06 1036.83,1350.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="12" type="traffic_light" x="1493.95" y="227.57" incLanes="104_0 104_1 103_0 103_1 15_0" intLanes=":12_0_0 :12_1_0 :12_12_0 :12_13_0 :12_4_0 :12_5_0 :12_14_0 :12_15_0 :12_8_0 :12_9_0 :12_10_0 :12_16_0" shape="1493.07,213.80 1502.55,217.81 1501.39,221.21 1501.01,223.99 1501.43,226.16 1502.65,227.71 1504.65,228.65 1507.46,228.97 1507.44,232.17 1504.77,232.35 1502.41,232.91 1500.35,233.85 1498.61,235.17 1497.18,236.87 1496.05,238.95 1487.22,235.19 1487.65,233.20 1487.41,232.57 1486.86,232.16 1486.00,231.99 1484.83,232.05 1483.96,225.71 1486.92,224.12 1488.43,222.43 1489.96,220.15 1491.50,217.27">
        <request index="0"  response="000000000000" foes="100001000000" cont="0"/>
        <request index="1"  response="000000000000" foes="011111000000" cont="0"/>
        <request index="2"  response="000000110000" foes="011000110000" cont="1"/>
        <request index="3"  response="010000100000" foes="010000100000" cont="1"/>
        <request index="4"  response="000000000000" foes="001000000100" cont="0"/>
        <request index="5"  response="000000000000" foes="011000001100" cont="0"/>
        <request index="6"  response="000000000011" foes="111000000011" cont="1"/>
        <request index="7"  response="000100000010" foes="000100000010" cont="1"/>
        <request index="8"  response="000000000010" foes="000010000010" cont="0"/>
        <request index="9"  response="000001110110" foes="000001110110" cont="0"/>
        <request index="10" response="000001100110" foes="000001101110" cont="0"/>
        <request index="11" response="000001000001" foes="000001000001" cont="1"/>
    </junction>
    <junction id="13" type="priority" x="1386.64" y="242.32" incLanes="16_0 38_0" intLanes=":13_0_0 :13_1_0 :13_8_0 :13_9_0 :13_4_0 :13_5_0 :13_10_0 :13_11_0" shape="1387.52,233.95 1390.58,234.88 1390.37,236.95 1390.70,237.62 1391.31,238.04 1392.20,238.22 1393.38,238.16 1394.25,244.50 1392.15,244.93 1390.34,245.59 1388.84,246.48 1387.65,247.61 1386.75,248.97 1386.16,250.56 1383.06,249.76 1383.18,247.66 1382.82,246.98 1382.19,246.54 1381.28,246.35 1380.10,246.40 1379.27,240.06 1381.35,239.65 1383.14,238.99 1384.66,238.09 1385.89,236.96 1386.85,235.57">
        <request index="0" response="00000000" foes="01000000" cont="0"/>
        <request index="1" response="00000000" foes="11000000" cont="0"/>
        <request index="2" response="00110000" foes="00110000" cont="1"/>
        <request index="3" response="00100000" foes="00100000" cont="1"/>
        <request index="4" response="00000000" foes="00000100" cont="0"/>
        <request index="5" response="00000000" foes="00001100" cont="0"/>
        <request index="6" response="00000011" foes="00000011" cont="1"/>
        <request index="7" response="00000010" foes="00000010" cont="1"/>
    </junction>
    <junction id="131-begin" type="dead_end" x="299.20" y="105.50" incLanes="" intLanes="" shape="300.79,105.33 297.61,105.67"/>
    <junction id="133-begin" type="priority" x="58.14" y="530.32" incLanes="134b_0" intLanes=":133-begin_0_0" shape="58.14,530.32 58.94,527.22 58.14,530.32">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="135-begin" type="priority" x="889.70" y="1098.75" incLanes="136_0" intLanes=":135-begin_0_0" shape="889.70,1098.75 886.75,1097.50 889.70,1098.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="137-begin" type="priority" x="1360.77" y="1073.44" incLanes="138_0" intLanes=":137-begin_0_0" shape="1360.77,1073.44 1359.55,1076.40 1360.77,1073.44">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="15" type="traffic_light" x="1018.95" y="778.69" incLanes="191_0 72[1]_0 72[1]_1 18_0 18_1" intLanes=":15_0_0 :15_1_0 :15_2_0 :15_2_1 :15_8_0 :15_5_0 :15_5_1 :15_7_0" shape="1014.50,788.48 1017.68,788.87 1017.63,792.34 1018.40,795.51 1019.98,798.36 1022.37,800.91 1025.57,803.15 1029.58,805.09 1023.78,819.80 1020.98,818.85 1018.56,818.37 1016.52,818.35 1014.87,818.80 1013.60,819.72 1012.70,821.10 1006.84,818.54 1008.06,813.02 1006.60,809.04 1003.01,806.51 997.84,805.33 991.67,805.40 985.04,806.62 984.52,800.14 993.55,797.65 1000.96,795.38 1006.77,793.33 1010.96,791.49 1013.54,789.87">
        <request index="0" response="00000000" foes="00001100" cont="0"/>
        <request index="1" response="01100000" foes="01111100" cont="0"/>
        <request index="2" response="10000011" foes="10000011" cont="0"/>
        <request index="3" response="10000011" foes="10000011" cont="0"/>
        <request index="4" response="01100010" foes="01100010" cont="1"/>
        <request index="5" response="00000000" foes="00010010" cont="0"/>
        <request index="6" response="00000000" foes="00010010" cont="0"/>
        <request index="7" response="00000000" foes="00001100" cont="0"/>
    </junction>
    <junction id="16" type="priority" x="1150.95" y="853.07" incLanes="17_0 17_1" intLanes=":16_0_0 :16_0_1 :16_0_2" shape="1160.14,851.03 1159.47,860.61 1156.49,859.47 1155.60,858.53 1154.72,857.58 1153.53,856.79 1151.74,856.32 1152.43,849.96">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="165-begin" type="dead_end" x="53.39" y="672.44" incLanes="" intLanes="" shape="53.28,670.84 53.50,674.04"/>
    <junction id="166-end" type="dead_end" x="53.14" y="668.94" incLanes="166_0" intLanes="" shape="53.03,667.34 53.25,670.54"/>
    <junction id="17" type="priority" x="996.70" y="849.19" incLanes="181_0 181_1" intLanes=":17_0_0 :17_0_1" shape="996.40,842.54 1002.26,845.10 1000.69,848.25 994.85,845.63">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="18" type="priority" x="1351.64" y="377.25" incLanes="50_0 20_0 51_0 220_0" intLanes=":18_0_0 :18_1_0 :18_2_0 :18_8_0 :18_4_0 :18_5_0 :18_6_0 :18_9_0" shape="1351.80,370.27 1354.90,371.07 1354.82,372.54 1355.06,373.02 1355.51,373.34 1356.14,373.49 1356.97,373.48 1357.63,379.84 1354.55,381.09 1353.10,382.40 1351.71,384.16 1350.38,386.39 1349.11,389.07 1346.17,387.81 1347.01,385.65 1347.54,383.90 1347.74,382.56 1347.62,381.62 1347.18,381.10 1346.42,380.99 1345.78,374.62 1348.68,373.91 1349.79,373.28 1350.69,372.46 1351.35,371.46">
        <request index="0" response="00000100" foes="10100100" cont="0"/>
        <request index="1" response="01010100" foes="01011100" cont="0"/>
        <request index="2" response="00000000" foes="10100011" cont="0"/>
        <request index="3" response="01010010" foes="01010010" cont="1"/>
        <request index="4" response="01000000" foes="01001010" cont="0"/>
        <request index="5" response="01000101" foes="11000101" cont="0"/>
        <request index="6" response="00000000" foes="00111010" cont="0"/>
        <request index="7" response="00100101" foes="00100101" cont="1"/>
    </junction>
    <junction id="19" type="priority" x="1433.77" y="368.69" incLanes="24_0 21b_0 19_0" intLanes=":19_0_0 :19_1_0 :19_9_0 :19_3_0 :19_10_0 :19_11_0 :19_6_0 :19_7_0 :19_8_0" shape="1433.13,362.02 1441.96,365.79 1437.21,379.70 1428.77,375.91 1429.24,373.92 1429.01,373.27 1428.46,372.85 1427.60,372.65 1426.43,372.67 1425.77,366.31 1429.16,365.56 1430.51,364.93 1431.62,364.13 1432.49,363.16">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010000000" foes="010000000" cont="1"/>
        <request index="3" response="000000000" foes="000000000" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000010010" foes="000010110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="195-begin" type="dead_end" x="827.02" y="0.00" incLanes="" intLanes="" shape="833.44,1.14 830.29,0.58"/>
    <junction id="1b" type="traffic_light" x="332.54" y="841.29" incLanes="1b_0 1b_1 203[1]_0 203[1]_1 203[1]_2" intLanes=":1b_0_0 :1b_1_0 :1b_1_1 :1b_3_0 :1b_3_1 :1b_3_2 :1b_6_0" shape="339.96,833.87 341.73,840.02 339.77,841.40 339.24,842.56 339.00,844.05 339.07,845.85 339.44,847.97 330.08,850.09 329.18,848.10 328.49,847.55 327.65,847.32 326.66,847.38 325.51,847.75 323.01,841.86 325.19,840.14 325.78,838.89 326.05,837.37 325.98,835.60 325.59,833.57 334.88,831.17 335.89,833.19 336.65,833.78 337.59,834.09 338.69,834.12">
        <request index="0" response="0111000" foes="0111000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1111000" foes="1111000" cont="0"/>
        <request index="3" response="0000000" foes="0000111" cont="0"/>
        <request index="4" response="0000000" foes="0000111" cont="0"/>
        <request index="5" response="0000000" foes="0000111" cont="0"/>
        <request index="6" response="0000000" foes="0000110" cont="0"/>
    </junction>
    <junction id="1c" type="traffic_light" x="313.07" y="825.41" incLanes="4_0 201_0 201_1 201_2" intLanes=":1c_0_0 :1c_7_0 :1c_8_0 :1c_3_0 :1c_4_0 :1c_4_1 :1c_4_2" shape="322.52,823.98 322.46,827.18 320.35,827.57 319.72,828.09 319.36,828.83 319.28,829.79 319.47,830.97 310.18,833.38 309.45,831.49 308.39,830.06 306.97,829.09 305.21,828.60 303.11,828.56 300.66,828.99 299.88,825.89 302.26,824.88 303.99,823.23 305.09,820.92 305.55,817.96 305.37,814.36 304.54,810.10 313.86,807.78 315.22,812.70 316.61,816.74 318.03,819.89 319.49,822.14 320.99,823.51">
        <request index="0" response="1111000" foes="1111000" cont="0"/>
        <request index="1" response="1110000" foes="1110000" cont="1"/>
        <request index="2" response="1110000" foes="1110000" cont="1"/>
        <request index="3" response="0000000" foes="0000001" cont="0"/>
        <request index="4" response="0000000" foes="0000111" cont="0"/>
        <request index="5" response="0000000" foes="0000111" cont="0"/>
        <request index="6" response="0000000" foes="0000111" cont="0"/>
    </junction>
    <junction id="2" type="priority" x="386.58" y="815.44" incLanes="3_0 3_1" intLanes=":2_0_0 :2_0_1 :2_0_2" shape="383.70,812.73 384.90,819.02 382.04,819.96 381.10,820.51 380.16,821.05 378.97,821.55 377.29,821.98 375.55,812.53 378.56,812.43 379.63,812.64 380.70,812.86 381.98,812.93">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="203-begin" type="dead_end" x="49.92" y="1335.26" incLanes="" intLanes="" shape="47.07,1331.40 52.77,1339.12"/>
    <junction id="204-end" type="dead_end" x="0.00" y="1347.94" incLanes="204[1][1]_0 204[1][1]_1 204[1][1]_2" intLanes="" shape="-2.82,1344.05 2.82,1351.83"/>
    <junction id="204c" type="traffic_light" x="360.20" y="1043.50" incLanes="204a[0]_0 204a[0]_1 204a[0]_2" intLanes=":204c_0_0 :204c_0_1 :204c_0_2 :204c_3_0 :204c_3_1" shape="357.14,1037.01 366.45,1039.36 365.84,1042.24 365.56,1044.86 365.59,1047.21 365.94,1049.29 366.60,1051.10 367.58,1052.65 362.60,1056.67 360.99,1055.33 360.23,1055.21 359.50,1055.45 358.81,1056.07 358.14,1057.05 349.76,1052.37 351.60,1049.23 353.05,1046.92 354.22,1045.00 355.22,1043.01 356.16,1040.50">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="00000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00000" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="209-end" type="dead_end" x="139.20" y="80.38" incLanes="209_0 209_1 209_2" intLanes="" shape="146.68,78.51 137.37,80.84"/>
    <junction id="20a" type="priority" x="1380.04" y="537.82" incLanes="77[1][0]_0 77[1][0]_1" intLanes=":20a_0_0 :20a_1_0 :20a_1_1" shape="1384.45,534.15 1385.73,537.08 1384.32,538.05 1383.82,538.71 1383.44,539.49 1383.20,540.39 1383.08,541.41 1376.69,541.13 1376.69,539.24 1376.57,538.58 1376.33,537.95 1375.95,537.22 1375.40,536.29 1380.89,533.01 1381.85,534.08 1382.42,534.36 1383.04,534.46 1383.72,534.39">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="20b" type="priority" x="1374.82" y="529.10" incLanes="56b_0 56b_1 77ab_0 77ab_1" intLanes=":20b_0_0 :20b_0_1 :20b_2_0 :20b_2_1" shape="1379.05,524.08 1381.31,530.07 1380.43,530.63 1380.22,530.98 1380.16,531.39 1380.26,531.85 1380.51,532.37 1375.02,535.66 1373.65,533.25 1373.12,532.42 1372.48,531.70 1371.58,530.98 1370.26,530.16 1373.47,524.62 1374.82,524.98 1375.68,524.96 1376.68,524.80 1377.80,524.51">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="20c" type="priority" x="1366.91" y="524.52" incLanes="77bc_0 77bc_1" intLanes=":20c_0_0 :20c_1_0 :20c_1_1" shape="1369.16,516.10 1371.88,517.78 1370.78,520.43 1370.73,521.56 1371.04,522.55 1371.68,523.42 1372.66,524.15 1369.45,529.69 1367.59,528.63 1366.20,527.87 1365.02,527.31 1363.81,526.81 1362.31,526.27 1360.30,525.54 1362.46,519.52 1364.88,519.74 1366.02,519.34 1367.11,518.60 1368.16,517.52">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="21" type="priority" x="1397.08" y="450.32" incLanes="22_0" intLanes=":21_0_0 :21_0_1" shape="1397.24,446.05 1400.16,447.36 1399.31,450.26 1399.23,451.35 1399.13,452.44 1398.84,453.69 1398.18,455.29 1392.45,452.44 1394.12,450.00 1394.90,449.27 1395.67,448.53 1396.44,447.54">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="210-begin" type="dead_end" x="125.64" y="85.07" incLanes="" intLanes="" shape="130.33,84.07 120.95,86.07"/>
    <junction id="212-begin" type="dead_end" x="1292.64" y="74.13" incLanes="" intLanes="" shape="1293.12,72.60 1292.16,75.66"/>
    <junction id="21m" type="priority" x="1383.08" y="496.50" incLanes="m1_0 21a_0" intLanes=":21m_0_0 :21m_1_0" shape="1382.87,492.89 1385.82,494.14 1385.57,495.66 1385.70,496.48 1386.01,497.36 1386.50,498.28 1387.16,499.25 1384.61,501.18 1383.70,500.37 1383.26,500.29 1382.83,500.41 1382.41,500.75 1382.01,501.30 1379.28,499.63 1380.77,497.22 1381.27,496.36 1381.72,495.48 1382.23,494.39">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="220-begin" type="dead_end" x="1200.58" y="413.94" incLanes="" intLanes="" shape="1199.88,412.50 1201.28,415.38"/>
    <junction id="222-end" type="dead_end" x="838.20" y="840.57" incLanes="222_0" intLanes="" shape="839.77,840.88 836.63,840.26"/>
    <junction id="224-begin" type="dead_end" x="755.77" y="1193.50" incLanes="" intLanes="" shape="754.21,1193.13 757.33,1193.87"/>
    <junction id="23" type="priority" x="1295.52" y="713.69" incLanes="79_0 25_0 67_0 67_1" intLanes=":23_0_0 :23_1_0 :23_12_0 :23_13_0 :23_4_0 :23_5_0 :23_6_0 :23_7_0 :23_8_0 :23_9_0 :23_14_0 :23_15_0" shape="1292.02,702.46 1299.67,705.69 1298.70,708.49 1298.42,710.67 1298.82,712.21 1299.92,713.13 1301.70,713.41 1304.16,713.07 1305.62,719.31 1302.17,720.48 1298.99,722.34 1296.08,724.87 1293.43,728.09 1291.05,731.99 1288.95,736.57 1276.81,731.61 1278.03,728.38 1278.79,725.79 1279.10,723.84 1278.95,722.54 1278.34,721.87 1277.27,721.86 1276.54,718.74 1279.59,717.68 1282.45,715.95 1285.13,713.57 1287.61,710.53 1289.91,706.82">
        <request index="0"  response="000000000000" foes="010000100000" cont="0"/>
        <request index="1"  response="000000000000" foes="010000100000" cont="0"/>
        <request index="2"  response="001100000000" foes="001111100000" cont="1"/>
        <request index="3"  response="001000010000" foes="001000010000" cont="1"/>
        <request index="4"  response="001000000000" foes="001000001000" cont="0"/>
        <request index="5"  response="011000000111" foes="011000000111" cont="0"/>
        <request index="6"  response="011000000100" foes="111000000100" cont="0"/>
        <request index="7"  response="000100000100" foes="000100000100" cont="0"/>
        <request index="8"  response="000000000000" foes="000010000100" cont="0"/>
        <request index="9"  response="000000000000" foes="000001111100" cont="0"/>
        <request index="10" response="000000000011" foes="000001100011" cont="1"/>
        <request index="11" response="000001000000" foes="000001000000" cont="1"/>
    </junction>
    <junction id="24" type="priority" x="1124.77" y="66.25" incLanes="93_0" intLanes=":24_0_0 :24_1_0" shape="1129.74,46.79 1132.74,47.91 1128.71,59.81 1125.69,58.76 1125.37,57.26 1124.31,57.28 1122.66,57.81 1120.41,58.84 1117.57,60.39 1115.97,57.61 1119.42,55.87 1122.24,54.69 1124.55,53.64 1126.49,52.27 1128.18,50.13">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="25" type="priority" x="1173.02" y="91.19" incLanes="206_0" intLanes=":25_0_0 :25_1_0" shape="1173.11,85.29 1176.17,86.21 1175.97,88.44 1176.29,89.32 1176.88,90.04 1177.76,90.60 1178.92,91.00 1178.15,94.11 1175.71,93.96 1174.72,94.28 1173.89,94.87 1173.21,95.73 1172.68,96.85 1169.67,95.77">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="25-begin" type="priority" x="1637.14" y="663.63" incLanes="26_0" intLanes=":25-begin_0_0" shape="1637.81,668.62 1638.24,671.80 1637.81,668.62">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26" type="priority" x="215.25" y="570.96" incLanes="134_0 165_0 133_0" intLanes=":26_0_0 :26_10_0 :26_11_0 :26_3_0 :26_4_0 :26_5_0 :26_6_0 :26_7_0 :26_7_1 :26_12_0" shape="228.74,570.56 226.07,583.09 224.00,583.06 223.36,583.44 222.99,584.08 222.88,584.98 223.04,586.15 216.47,587.62 215.42,583.37 214.32,579.82 213.18,576.99 211.99,574.87 210.77,573.47 209.50,572.78 211.10,566.58">
        <request index="0" response="0000000000" foes="1000010000" cont="0"/>
        <request index="1" response="0111000000" foes="0111110000" cont="1"/>
        <request index="2" response="0110000000" foes="0110000000" cont="1"/>
        <request index="3" response="0000000000" foes="0000000000" cont="0"/>
        <request index="4" response="0110000011" foes="1110000011" cont="0"/>
        <request index="5" response="0001000010" foes="0001000010" cont="0"/>
        <request index="6" response="0000000000" foes="0000100010" cont="0"/>
        <request index="7" response="0000000000" foes="0000010110" cont="0"/>
        <request index="8" response="0000000000" foes="0000010110" cont="0"/>
        <request index="9" response="0000010001" foes="0000010001" cont="1"/>
    </junction>
    <junction id="27" type="traffic_light" x="243.89" y="569.00" incLanes="46_0 46_1 46_2 34_0 34_1 34_2 31_0 31_1 31_2 43[1]_0 43[1]_1 43[1]_2" intLanes=":27_0_0 :27_1_0 :27_22_0 :27_23_0 :27_4_0 :27_5_0 :27_5_1 :27_5_2 :27_24_0 :27_25_0 :27_10_0 :27_11_0 :27_26_0 :27_27_0 :27_28_0 :27_29_0 :27_16_0 :27_17_0 :27_17_1 :27_17_2 :27_30_0 :27_31_0" shape="276.72,564.63 274.57,577.39 272.77,578.52 272.49,580.27 272.62,582.79 273.16,586.11 274.11,590.21 248.88,596.93 247.85,593.96 246.46,591.42 244.71,589.30 242.59,587.61 240.10,586.33 237.25,585.47 239.81,572.79 241.77,572.33 242.26,571.35 242.43,569.87 242.27,567.90 241.79,565.43 266.71,559.27 268.25,561.59 269.69,562.55 271.59,563.38 273.93,564.07">
        <request index="0"  response="0000000000000011100000" foes="0000000000000011100000" cont="0"/>
        <request index="1"  response="0111110000000111100000" foes="0111111110000111100000" cont="0"/>
        <request index="2"  response="0111100000100111100000" foes="0111100000101111100000" cont="1"/>
        <request index="3"  response="0100000000100000010000" foes="0100000000100000010000" cont="1"/>
        <request index="4"  response="0000000000000000000000" foes="0100000000100000001000" cont="0"/>
        <request index="5"  response="0000000110000000000100" foes="1100000110100000000111" cont="0"/>
        <request index="6"  response="0000000110000000000100" foes="1100000110100000000111" cont="0"/>
        <request index="7"  response="0000000110000000000100" foes="1100000110100000000111" cont="0"/>
        <request index="8"  response="0011110110000000000100" foes="0011111110100000000110" cont="1"/>
        <request index="9"  response="0011100000000000000100" foes="0011100000000000000100" cont="1"/>
        <request index="10" response="0011100000000000000000" foes="0011100000000000000000" cont="0"/>
        <request index="11" response="0111100000000111110000" foes="0111100001000111111100" cont="0"/>
        <request index="12" response="0011100000100000000000" foes="0011100000100000000000" cont="1"/>
        <request index="13" response="0111100000000111100010" foes="1111100000000111100010" cont="1"/>
        <request index="14" response="0111100000000111100010" foes="1111100000000111100010" cont="1"/>
        <request index="15" response="0000010000000100000010" foes="0000010000000100000010" cont="1"/>
        <request index="16" response="0000000000000000000000" foes="0000001000000100000010" cont="0"/>
        <request index="17" response="0000000001000000000000" foes="0000000111111100000110" cont="0"/>
        <request index="18" response="0000000001000000000000" foes="0000000111111100000110" cont="0"/>
        <request index="19" response="0000000001000000000000" foes="0000000111111100000110" cont="0"/>
        <request index="20" response="0000000110000011110100" foes="0000000110100011111110" cont="1"/>
        <request index="21" response="0000000110000011100000" foes="0000000110000011100000" cont="1"/>
    </junction>
    <junction id="28" type="priority" x="1119.58" y="239.25" incLanes="32_0 36_0 39_0" intLanes=":28_0_0 :28_1_0 :28_2_0 :28_6_0 :28_4_0 :28_7_0" shape="1120.67,231.52 1123.68,232.60 1124.07,235.02 1125.23,236.21 1127.02,237.37 1129.45,238.52 1132.52,239.65 1130.52,245.73 1113.39,240.53 1115.44,234.47 1117.67,234.70 1118.60,234.36 1119.41,233.72 1120.10,232.77">
        <request index="0" response="000100" foes="100100" cont="0"/>
        <request index="1" response="010100" foes="011100" cont="0"/>
        <request index="2" response="000000" foes="100011" cont="0"/>
        <request index="3" response="010010" foes="010010" cont="1"/>
        <request index="4" response="000000" foes="001010" cont="0"/>
        <request index="5" response="000101" foes="000101" cont="1"/>
    </junction>
    <junction id="28-end" type="dead_end" x="1177.27" y="38.57" incLanes="28_0" intLanes="" shape="1176.86,40.12 1177.68,37.02"/>
    <junction id="29" type="priority" x="287.95" y="663.50" incLanes="202_0 202_1 202_2" intLanes=":29_0_0 :29_0_1 :29_0_2" shape="290.70,654.58 281.38,656.88 279.37,648.89 288.67,646.49">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="3" type="traffic_light" x="328.51" y="825.69" incLanes="2_0 2_1 2_2 203[1]b_0 203[1]b_1 203[1]b_2" intLanes=":3_0_0 :3_1_0 :3_2_0 :3_2_1 :3_2_2 :3_5_0" shape="342.21,818.66 343.95,828.10 341.10,828.73 338.82,829.46 337.12,830.29 335.99,831.23 335.44,832.27 335.46,833.41 326.17,835.81 325.37,833.18 324.46,831.02 323.45,829.34 322.32,828.13 321.08,827.39 319.73,827.13 319.79,823.93 321.61,823.11 322.05,822.06 322.17,820.57 321.96,818.65 321.44,816.30 330.72,813.84 331.53,815.81 332.78,817.31 334.47,818.35 336.61,818.92 339.19,819.02">
        <request index="0" response="000000" foes="011100" cont="0"/>
        <request index="1" response="000000" foes="111100" cont="0"/>
        <request index="2" response="000011" foes="000011" cont="0"/>
        <request index="3" response="000011" foes="000011" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000010" foes="000010" cont="0"/>
    </junction>
    <junction id="30" type="priority" x="1247.08" y="260.56" incLanes="44_0 37_0 218_0 35_0" intLanes=":30_0_0 :30_8_0 :30_2_0 :30_3_0 :30_4_0 :30_9_0 :30_6_0 :30_7_0" shape="1245.24,252.52 1248.44,252.64 1248.77,255.11 1249.27,255.92 1249.98,256.45 1250.92,256.71 1252.08,256.68 1252.91,263.03 1250.67,263.75 1249.90,264.38 1249.38,265.20 1249.09,266.20 1249.03,267.39 1245.84,267.55 1245.22,264.89 1244.58,263.96 1243.71,263.30 1242.61,262.90 1241.29,262.77 1241.26,256.37 1243.41,255.94 1244.18,255.40 1244.74,254.66 1245.09,253.70">
        <request index="0" response="00000000" foes="10100100" cont="0"/>
        <request index="1" response="00010000" foes="01011100" cont="1"/>
        <request index="2" response="00100011" foes="10100011" cont="0"/>
        <request index="3" response="01010010" foes="01010010" cont="0"/>
        <request index="4" response="00000000" foes="01001010" cont="0"/>
        <request index="5" response="00000001" foes="11000101" cont="1"/>
        <request index="6" response="00110010" foes="00111010" cont="0"/>
        <request index="7" response="00100101" foes="00100101" cont="0"/>
    </junction>
    <junction id="30-end" type="dead_end" x="1185.64" y="48.82" incLanes="30_0" intLanes="" shape="1187.17,49.28 1184.11,48.36"/>
    <junction id="31" type="priority" x="1070.27" y="222.57" incLanes="40_0 42_0" intLanes=":31_0_0 :31_1_0 :31_8_0 :31_9_0 :31_4_0 :31_5_0 :31_10_0 :31_11_0" shape="1071.13,215.23 1074.16,216.28 1073.85,218.52 1074.12,219.44 1074.67,220.21 1075.51,220.85 1076.63,221.34 1074.58,227.41 1072.12,227.54 1071.02,228.38 1070.01,229.73 1069.08,231.59 1068.23,233.97 1065.17,233.03 1065.80,230.57 1066.09,228.49 1066.03,226.77 1065.63,225.44 1064.88,224.48 1063.78,223.89 1065.69,217.78 1068.12,218.07 1069.10,217.79 1069.93,217.22 1070.61,216.37">
        <request index="0" response="00000000" foes="01000000" cont="0"/>
        <request index="1" response="00000000" foes="11000000" cont="0"/>
        <request index="2" response="00110000" foes="00110000" cont="1"/>
        <request index="3" response="00100000" foes="00100000" cont="1"/>
        <request index="4" response="00000000" foes="00000100" cont="0"/>
        <request index="5" response="00000000" foes="00001100" cont="0"/>
        <request index="6" response="00000011" foes="00000011" cont="1"/>
        <request index="7" response="00000010" foes="00000010" cont="1"/>
    </junction>
    <junction id="32" type="priority" x="1023.89" y="208.07" incLanes="48_0 41_0 97_0 159_0" intLanes=":32_0_0 :32_1_0 :32_2_0 :32_8_0 :32_4_0 :32_5_0 :32_6_0 :32_9_0" shape="1026.05,194.04 1029.11,194.96 1028.28,198.18 1027.85,200.89 1027.82,203.10 1028.19,204.80 1028.96,205.99 1030.14,206.67 1028.23,212.78 1025.97,212.54 1025.05,212.84 1024.27,213.42 1023.64,214.27 1023.15,215.41 1020.11,214.40 1020.34,212.14 1020.00,211.21 1019.36,210.41 1018.41,209.75 1017.16,209.22 1019.17,203.14 1021.62,202.69 1022.79,201.50 1023.91,199.66 1025.00,197.17">
        <request index="0" response="00000100" foes="10100100" cont="0"/>
        <request index="1" response="01010100" foes="01011100" cont="0"/>
        <request index="2" response="00000000" foes="10100011" cont="0"/>
        <request index="3" response="01010010" foes="01010010" cont="1"/>
        <request index="4" response="01000000" foes="01001010" cont="0"/>
        <request index="5" response="01000101" foes="11000101" cont="0"/>
        <request index="6" response="00000000" foes="00111010" cont="0"/>
        <request index="7" response="00100101" foes="00100101" cont="1"/>
    </junction>
    <junction id="33" type="priority" x="208.89" y="435.69" incLanes="210_0 210_1 210_2" intLanes=":33_0_0 :33_0_1 :33_0_2" shape="222.86,446.61 213.56,448.97 210.80,439.13 220.10,436.75">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="34" type="traffic_light" x="238.20" y="473.19" incLanes="117_0 113_0 113_1 113_2 43[0]_0 43[0]_1 43[0]_2" intLanes=":34_0_0 :34_14_0 :34_15_0 :34_16_0 :34_4_0 :34_5_0 :34_5_1 :34_5_2 :34_17_0 :34_9_0 :34_9_1 :34_9_2 :34_18_0 :34_19_0" shape="247.86,467.05 249.65,473.19 247.65,474.60 247.12,475.79 246.91,477.30 247.01,479.13 247.42,481.28 223.14,487.06 218.73,469.29 242.80,463.28 243.90,465.87 244.67,466.66 245.59,467.12 246.65,467.25">
        <request index="0"  response="00000011100000" foes="00000011100000" cont="0"/>
        <request index="1"  response="01111011100000" foes="01111111100000" cont="1"/>
        <request index="2"  response="01111011100000" foes="01111111100000" cont="1"/>
        <request index="3"  response="01000000010000" foes="01000000010000" cont="1"/>
        <request index="4"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="5"  response="00000000000000" foes="11000000000111" cont="0"/>
        <request index="6"  response="00000000000000" foes="11000000000111" cont="0"/>
        <request index="7"  response="00000000000000" foes="11000000000111" cont="0"/>
        <request index="8"  response="00111000000110" foes="00111000000110" cont="1"/>
        <request index="9"  response="00000000000110" foes="00000100000110" cont="0"/>
        <request index="10" response="00000000000110" foes="00000100000110" cont="0"/>
        <request index="11" response="00000000000110" foes="00000100000110" cont="0"/>
        <request index="12" response="00000011110110" foes="00000011111110" cont="1"/>
        <request index="13" response="00000011100000" foes="00000011100000" cont="1"/>
    </junction>
    <junction id="35" type="priority" x="1276.45" y="116.75" incLanes="45_0" intLanes=":35_0_0 :35_1_0" shape="1276.56,111.34 1279.60,112.36 1276.24,122.40 1273.20,121.38 1273.45,119.34 1273.18,118.54 1272.65,117.88 1271.85,117.37 1270.79,117.00 1271.56,113.89 1273.82,114.03 1274.72,113.73 1275.48,113.18 1276.10,112.38">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="36" type="priority" x="1303.20" y="73.75" incLanes="211_0" intLanes=":36_0_0" shape="1303.18,72.10 1302.22,75.16 1299.32,74.52 1296.77,74.56 1294.56,75.26 1292.69,76.64 1291.16,78.68 1289.97,81.39 1286.93,80.37 1288.51,76.78 1290.54,74.07 1293.02,72.25 1295.96,71.31 1299.34,71.26">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="37" type="priority" x="345.02" y="585.50" incLanes="116_0" intLanes=":37_0_0 :37_0_1 :37_0_2" shape="349.48,583.03 348.94,586.18 341.08,584.86 342.63,575.38 344.54,576.18 345.53,577.54 346.58,580.84 347.57,582.21">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="38" type="priority" x="1305.77" y="471.69" incLanes="82_0" intLanes=":38_0_0 :38_1_0" shape="1300.60,456.16 1303.06,458.22 1301.93,461.39 1302.23,463.29 1303.12,465.40 1304.59,467.72 1306.65,470.26 1304.25,472.38 1301.68,469.89 1299.16,468.30 1296.70,467.60 1294.31,467.81 1291.97,468.91 1289.70,470.90 1287.34,468.74">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="39" type="priority" x="1348.08" y="527.25" incLanes="53cd_0 53cd_1" intLanes=":39_0_0 :39_1_0 :39_1_1" shape="1355.26,521.22 1357.46,527.23 1354.29,528.28 1353.18,528.68 1352.13,529.19 1350.96,529.96 1349.48,531.14 1345.35,526.25 1347.08,524.00 1347.32,522.80 1347.15,521.56 1346.57,520.28 1345.57,518.94 1347.97,516.82 1349.48,518.42 1350.88,519.68 1352.16,520.59 1353.31,521.14 1354.35,521.36">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="39a" type="priority" x="1361.18" y="522.46" incLanes="59_0 59_1 77cd_0 77cd_1" intLanes=":39a_0_0 :39a_0_1 :39a_2_0 :39a_2_1" shape="1360.63,516.39 1366.36,519.24 1366.13,520.09 1366.20,520.44 1366.39,520.75 1366.71,521.00 1367.15,521.20 1364.98,527.23 1363.01,526.41 1362.28,526.14 1361.55,526.03 1360.69,526.12 1359.58,526.45 1357.39,520.44 1359.05,519.51 1359.49,518.95 1359.82,518.27 1360.16,517.43">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="4-end" type="dead_end" x="176.77" y="890.75" incLanes="4c_0" intLanes="" shape="176.35,889.21 177.19,892.29"/>
    <junction id="40" type="priority" x="1339.08" y="544.94" incLanes="53[0]_0 53[0]_1 77[0]_0" intLanes=":40_0_0 :40_1_0 :40_1_1 :40_3_0" shape="1340.09,532.22 1346.07,534.50 1345.10,537.60 1344.61,540.53 1344.61,543.30 1345.09,545.90 1346.06,548.35 1347.52,550.62 1342.46,554.54 1341.28,553.67 1340.42,553.37 1339.37,553.16 1338.15,553.04 1336.75,553.02 1336.70,549.82 1336.70,539.00 1335.27,536.14 1337.51,535.15 1338.30,534.74 1338.96,534.21 1339.54,533.42">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="41" type="priority" x="1346.14" y="554.07" incLanes="53[1][0]_0 53[1][0]_1" intLanes=":41_0_0 :41_1_0 :41_1_1" shape="1355.12,557.73 1350.88,562.52 1350.25,562.14 1350.03,562.15 1349.87,562.31 1349.77,562.60 1349.73,563.03 1346.53,562.98 1346.62,561.28 1346.61,560.66 1346.49,560.08 1346.20,559.45 1345.66,558.69 1350.73,554.77 1352.14,556.08 1352.78,556.38 1353.46,556.65 1354.22,557.04">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="42" type="priority" x="1356.81" y="563.49" incLanes="127_0 127_1 53[1][1][0]_0 53[1][1][0]_1" intLanes=":42_0_0 :42_0_1 :42_2_0 :42_2_1" shape="1361.04,557.16 1362.26,563.45 1360.85,564.23 1360.16,564.99 1359.49,566.01 1358.83,567.27 1358.19,568.78 1352.22,566.47 1352.31,565.01 1352.01,564.21 1351.49,563.37 1350.74,562.48 1349.77,561.55 1354.01,556.75 1355.53,557.45 1356.59,557.58 1357.87,557.58 1359.35,557.44">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="43" type="priority" x="351.52" y="1059.07" incLanes="204b[0]_0 204b[0]_1 204b[0]_2 m2_0" intLanes=":43_0_0 :43_1_0 :43_1_1 :43_3_0 :43_4_0" shape="351.72,1048.85 360.11,1053.52 359.50,1055.43 359.63,1056.22 360.04,1056.92 360.74,1057.51 361.72,1058.00 360.56,1060.98 357.16,1060.67 355.71,1061.37 354.42,1062.64 353.30,1064.49 352.35,1066.90 346.26,1064.93 346.33,1062.78 345.87,1061.81 345.07,1060.92 343.94,1060.10 342.47,1059.36 345.01,1053.48 347.24,1053.61 348.35,1053.05 349.47,1052.06 350.60,1050.66">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="11000" cont="0"/>
        <request index="3" response="00110" foes="00110" cont="0"/>
        <request index="4" response="00110" foes="00110" cont="0"/>
    </junction>
    <junction id="44" type="traffic_light" x="346.70" y="1073.94" incLanes="204[1][0]_0 204[1][0]_1 55b_0 55b_1 55b_2" intLanes=":44_0_0 :44_0_1 :44_2_0 :44_3_0 :44_4_0 :44_7_0 :44_6_0" shape="346.09,1065.44 352.18,1067.42 351.63,1070.30 351.90,1072.99 352.99,1075.50 354.90,1077.83 357.64,1079.96 361.21,1081.91 355.39,1086.26 354.09,1085.94 353.63,1086.08 353.30,1086.43 353.09,1086.98 353.00,1087.73 343.40,1087.44 343.35,1084.43 343.01,1081.81 342.37,1079.59 341.45,1077.76 340.23,1076.34 338.72,1075.31 343.02,1066.73 344.38,1067.09 344.93,1066.98 345.40,1066.66 345.79,1066.15">
        <request index="0" response="1111000" foes="1111000" cont="0"/>
        <request index="1" response="1111000" foes="1111000" cont="0"/>
        <request index="2" response="1010000" foes="1010000" cont="0"/>
        <request index="3" response="0000000" foes="0000011" cont="0"/>
        <request index="4" response="0000000" foes="0100111" cont="0"/>
        <request index="5" response="0010000" foes="0010011" cont="1"/>
        <request index="6" response="0000000" foes="0000111" cont="0"/>
    </junction>
    <junction id="45" type="priority" x="1424.58" y="511.00" incLanes="78[0]_0" intLanes=":45_0_0 :45_0_1" shape="1427.71,508.08 1428.86,511.06 1426.22,512.52 1425.39,513.24 1424.56,513.95 1423.48,514.65 1421.88,515.33 1419.77,509.29 1422.68,508.71 1423.76,508.73 1424.83,508.74 1426.09,508.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="46" type="priority" x="489.08" y="397.82" incLanes="58[1]_0 65_0" intLanes=":46_0_0 :46_1_0 :46_8_0 :46_9_0 :46_4_0 :46_5_0 :46_10_0 :46_11_0" shape="491.26,393.76 493.21,399.86 490.52,401.33 489.70,402.35 489.24,403.56 489.13,404.96 489.38,406.55 486.28,407.33 485.17,404.74 484.40,403.95 483.49,403.51 482.43,403.40 481.23,403.62 479.32,397.52 481.91,395.76 482.62,394.35 482.94,392.59 482.86,390.48 482.40,388.02 485.50,387.24 486.20,389.57 487.01,391.41 487.91,392.74 488.92,393.58 490.04,393.92">
        <request index="0" response="00000000" foes="01000000" cont="0"/>
        <request index="1" response="00000000" foes="11000000" cont="0"/>
        <request index="2" response="00110000" foes="00110000" cont="1"/>
        <request index="3" response="00100000" foes="00100000" cont="1"/>
        <request index="4" response="00000000" foes="00000100" cont="0"/>
        <request index="5" response="00000000" foes="00001100" cont="0"/>
        <request index="6" response="00000011" foes="00000011" cont="1"/>
        <request index="7" response="00000010" foes="00000010" cont="1"/>
    </junction>
    <junction id="47" type="priority" x="668.95" y="340.19" incLanes="57[0]_0 58[0]_0" intLanes=":47_0_0 :47_4_0 :47_2_0 :47_3_0" shape="668.95,340.19 669.61,343.32 668.65,343.57 668.32,343.69 667.99,343.82 667.60,343.97 667.05,344.16 665.10,338.06 665.77,338.90 665.93,339.77 665.98,340.59 665.95,341.09 665.85,340.99">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="48" type="priority" x="710.20" y="348.88" incLanes="61_0 173_0 57[1]_0" intLanes=":48_0_0 :48_6_0 :48_2_0 :48_7_0 :48_4_0 :48_5_0" shape="714.98,328.05 720.94,330.40 706.27,361.27 703.31,360.05 703.21,357.59 702.32,356.34 700.88,355.08 698.89,353.80 696.34,352.52 705.41,328.64 707.93,329.48 710.08,329.95 711.86,330.04 713.27,329.75 714.31,329.09">
        <request index="0" response="000000" foes="101000" cont="0"/>
        <request index="1" response="010100" foes="010100" cont="1"/>
        <request index="2" response="000000" foes="010010" cont="0"/>
        <request index="3" response="000001" foes="110001" cont="1"/>
        <request index="4" response="001100" foes="001110" cont="0"/>
        <request index="5" response="001001" foes="001001" cont="0"/>
    </junction>
    <junction id="49" type="priority" x="466.14" y="316.69" incLanes="200_0" intLanes=":49_0_0" shape="465.29,306.75 462.19,307.53 460.15,297.58 463.25,296.80">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="49-end" type="dead_end" x="1659.83" y="231.25" incLanes="49_0" intLanes="" shape="1659.82,232.85 1659.84,229.65"/>
    <junction id="5" type="dead_end" x="1573.45" y="54.07" incLanes="" intLanes="" shape="1578.68,61.12 1576.78,58.55"/>
    <junction id="50" type="priority" x="795.52" y="132.82" incLanes="195_0 160_0 62_0" intLanes=":50_0_0 :50_6_0 :50_2_0 :50_3_0 :50_4_0 :50_7_0" shape="795.38,122.23 798.40,123.27 797.92,125.29 797.94,127.08 798.45,128.63 799.46,129.96 800.97,131.05 802.98,131.91 800.97,137.99 798.64,138.18 797.52,139.02 796.43,140.36 795.38,142.18 794.35,144.50 788.40,142.15">
        <request index="0" response="000000" foes="100100" cont="0"/>
        <request index="1" response="010000" foes="011100" cont="1"/>
        <request index="2" response="000011" foes="100011" cont="0"/>
        <request index="3" response="010010" foes="010010" cont="0"/>
        <request index="4" response="000000" foes="001010" cont="0"/>
        <request index="5" response="000101" foes="000101" cont="1"/>
    </junction>
    <junction id="51" type="priority" x="379.02" y="432.19" incLanes="66_0 120_0 118_0 131_0" intLanes=":51_0_0 :51_12_0 :51_13_0 :51_3_0 :51_4_0 :51_5_0 :51_6_0 :51_7_0 :51_14_0 :51_9_0 :51_10_0 :51_11_0" shape="384.94,426.99 386.85,433.10 384.86,434.18 384.28,434.95 383.98,435.86 383.96,436.91 384.22,438.11 378.11,440.02 377.01,437.99 376.24,437.39 375.33,437.07 374.27,437.02 373.06,437.26 371.27,431.11 373.77,429.58 374.47,428.37 374.80,426.87 374.75,425.07 374.34,422.98 377.44,422.16 378.13,424.13 379.05,425.64 380.19,426.68 381.55,427.25 383.14,427.35">
        <request index="0"  response="000000000000" foes="111100010000" cont="0"/>
        <request index="1"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="2"  response="100010001000" foes="100010001000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000100" cont="0"/>
        <request index="4"  response="011010000011" foes="011110000011" cont="0"/>
        <request index="5"  response="010001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="000000000000" foes="010000100010" cont="0"/>
        <request index="7"  response="000000000000" foes="110000011110" cont="0"/>
        <request index="8"  response="001000010001" foes="001000010001" cont="1"/>
        <request index="9"  response="000000000001" foes="000100010001" cont="0"/>
        <request index="10" response="000011000011" foes="000011110011" cont="0"/>
        <request index="11" response="000010001011" foes="000010001111" cont="0"/>
    </junction>
    <junction id="52" type="traffic_light" x="839.83" y="829.69" incLanes="171_0 69_0 69_1" intLanes=":52_0_0 :52_1_0 :52_1_1" shape="840.46,823.16 843.65,823.32 844.54,826.23 845.78,827.24 847.55,827.97 849.86,828.40 852.70,828.55 852.70,834.95 833.70,836.55 833.70,826.95 835.71,826.84 837.37,826.53 838.67,826.00 839.62,825.26 840.22,824.32">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="53" type="traffic_light" x="1048.95" y="816.34" incLanes="74_0 72[0]_0 72[0]_1 72[0]_2" intLanes=":53_0_0 :53_1_0 :53_1_1" shape="1054.28,809.31 1056.44,811.67 1055.67,812.71 1055.63,813.17 1055.83,813.58 1056.26,813.95 1056.93,814.27 1053.48,823.23 1051.61,822.38 1050.33,821.58 1049.33,820.78 1048.33,819.98 1047.05,819.15 1045.20,818.28 1047.59,812.34 1049.37,812.42 1050.43,812.05 1051.60,811.41 1052.89,810.50">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="54" type="priority" x="1265.52" y="565.57" incLanes="78[1][1]_0 190_0 75_0" intLanes=":54_0_0 :54_6_0 :54_2_0 :54_7_0 :54_4_0 :54_5_0" shape="1270.20,560.56 1271.76,567.47 1261.85,569.62 1260.58,563.30 1262.39,562.46 1263.02,561.74 1263.46,560.82 1263.71,559.70 1263.77,558.37 1266.97,558.31 1267.36,560.05 1267.81,560.54 1268.44,560.80 1269.23,560.80">
        <request index="0" response="000000" foes="111000" cont="0"/>
        <request index="1" response="100100" foes="100100" cont="1"/>
        <request index="2" response="000000" foes="100010" cont="0"/>
        <request index="3" response="010001" foes="010001" cont="1"/>
        <request index="4" response="000001" foes="001001" cont="0"/>
        <request index="5" response="000101" foes="000111" cont="0"/>
    </junction>
    <junction id="54-end" type="dead_end" x="67.33" y="936.57" incLanes="54_0 54_1" intLanes="" shape="68.60,933.63 66.06,939.51"/>
    <junction id="55-begin" type="dead_end" x="63.45" y="942.19" incLanes="" intLanes="" shape="64.12,940.74 62.78,943.64"/>
    <junction id="55m" type="priority" x="320.71" y="1060.90" incLanes="55_0" intLanes=":55m_0_0 :55m_0_1 :55m_0_2" shape="326.41,1058.39 322.11,1066.97 319.81,1064.89 319.29,1063.78 318.77,1062.68 317.92,1061.64 316.43,1060.69 317.77,1057.78 320.90,1058.32 322.12,1058.04 323.33,1057.77 324.70,1057.80">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="56" type="priority" x="1347.83" y="586.69" incLanes="80_0" intLanes=":56_0_0 :56_0_1" shape="1346.56,581.10 1352.53,583.41 1351.06,586.04 1350.32,586.85 1349.58,587.65 1348.82,588.70 1348.04,590.26 1345.09,589.03 1345.83,586.15 1345.86,585.08 1345.88,584.00 1346.06,582.73">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="56m" type="priority" x="1400.43" y="519.44" incLanes="56a_0 56a_1" intLanes=":56m_0_0 :56m_1_0 :56m_1_1" shape="1402.74,515.24 1404.85,521.28 1396.39,524.38 1394.13,518.40 1395.45,517.57 1395.74,517.04 1395.77,516.45 1395.56,515.78 1395.10,515.04 1397.65,513.11 1399.26,514.72 1400.09,515.19 1400.95,515.43 1401.83,515.45">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="57" type="priority" x="1173.08" y="996.25" incLanes="84_0 137_0 179_0" intLanes=":57_0_0 :57_1_0 :57_2_0 :57_3_0 :57_4_0 :57_9_0 :57_6_0 :57_10_0 :57_11_0" shape="1173.13,986.74 1182.30,990.70 1181.51,993.65 1181.61,994.83 1182.03,995.82 1182.77,996.61 1183.84,997.22 1181.41,1003.13 1164.93,996.66 1167.14,990.66 1169.47,990.83 1170.51,990.37 1171.47,989.53 1172.34,988.32">
        <request index="0" response="000010000" foes="100010000" cont="0"/>
        <request index="1" response="011010000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000000" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000011000" foes="000011110" cont="1"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="59" type="priority" x="931.52" y="627.53" incLanes="87[0]_0" intLanes=":59_0_0 :59_0_1" shape="934.92,623.71 935.46,626.87 927.58,628.21 926.49,621.91 929.62,622.21 931.79,623.40 933.12,623.77">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="6" type="priority" x="1532.95" y="131.75" incLanes="8_0 14_0 10_0" intLanes=":6_0_0 :6_1_0 :6_6_0 :6_7_0 :6_4_0 :6_5_0" shape="1539.11,121.57 1542.05,122.81 1533.03,145.70 1524.26,142.15 1524.66,140.15 1524.40,139.51 1523.84,139.11 1522.97,138.94 1521.81,139.02 1520.88,132.68 1525.39,131.79 1529.31,130.52 1532.64,128.86 1535.39,126.81 1537.54,124.38">
        <request index="0" response="000000" foes="100100" cont="0"/>
        <request index="1" response="000000" foes="011100" cont="0"/>
        <request index="2" response="000011" foes="100011" cont="1"/>
        <request index="3" response="010010" foes="010010" cont="1"/>
        <request index="4" response="000010" foes="001010" cont="0"/>
        <request index="5" response="000101" foes="000101" cont="0"/>
    </junction>
    <junction id="60" type="priority" x="894.64" y="633.94" incLanes="20001+87[1][0]_0 20001+87[1][0]_1" intLanes=":60_0_0" shape="897.48,626.95 898.57,633.26 890.72,634.65 890.15,631.50 892.99,630.14 893.81,629.22 894.63,628.29 895.75,627.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="60-end" type="dead_end" x="419.83" y="92.00" incLanes="60_0" intLanes="" shape="421.42,91.81 418.24,92.19"/>
    <junction id="61" type="priority" x="882.18" y="636.20" incLanes="87[1][1]_0 m91_0" intLanes=":61_0_0 :61_1_0 :61_6_0 :61_3_0 :61_7_0 :61_8_0" shape="883.34,627.61 886.38,628.62 886.11,630.65 886.42,631.29 887.01,631.68 887.89,631.81 889.05,631.70 890.16,638.06 878.88,640.17 877.54,633.91 879.96,632.84 880.99,631.91 881.89,630.74 882.67,629.30">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="1"/>
        <request index="5" response="000010" foes="000010" cont="1"/>
    </junction>
    <junction id="62" type="priority" x="850.77" y="642.88" incLanes="m90_0 90_0" intLanes=":62_0_0 :62_6_0 :62_7_0 :62_3_0 :62_4_0 :62_8_0" shape="854.62,638.79 855.96,645.05 853.96,645.90 853.27,646.57 852.77,647.42 852.47,648.43 852.37,649.62 849.17,649.62 848.76,647.55 848.26,646.79 847.55,646.22 846.63,645.83 845.52,645.63 846.11,639.23 849.28,639.49 850.40,639.49 851.51,639.39 852.84,639.16">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="011000" foes="011000" cont="1"/>
        <request index="2" response="010000" foes="010000" cont="1"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000110" cont="0"/>
        <request index="5" response="000001" foes="000001" cont="1"/>
    </junction>
    <junction id="63" type="traffic_light" x="943.30" y="625.54" incLanes="153_0 188_0 88_0" intLanes=":63_0_0 :63_6_0 :63_2_0 :63_7_0 :63_4_0 :63_8_0" shape="945.50,610.57 948.54,611.57 947.55,614.78 946.88,617.38 946.54,619.39 946.53,620.79 946.84,621.59 947.47,621.79 948.27,628.14 940.24,629.32 939.17,622.99 940.93,621.43 941.94,619.69 943.04,617.29 944.23,614.25">
        <request index="0" response="000100" foes="100100" cont="0"/>
        <request index="1" response="010100" foes="011100" cont="1"/>
        <request index="2" response="000000" foes="100011" cont="0"/>
        <request index="3" response="010010" foes="010010" cont="1"/>
        <request index="4" response="000010" foes="001010" cont="0"/>
        <request index="5" response="000101" foes="000101" cont="1"/>
    </junction>
    <junction id="64" type="priority" x="727.27" y="631.44" incLanes="89[0]_0" intLanes=":64_0_0 :64_0_1" shape="731.53,628.62 731.23,631.81 723.30,631.12 723.81,624.74 726.77,625.81 727.67,626.66 728.57,627.51 729.76,628.22">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="65" type="priority" x="695.77" y="628.88" incLanes="20002+89[1][0]_0 20002+89[1][0]_1" intLanes=":65_0_0" shape="700.27,622.82 699.75,629.20 691.79,628.57 692.03,625.38 695.13,624.79 697.18,623.41 698.47,622.92">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="66" type="priority" x="654.14" y="625.69" incLanes="89[1][1]_0 194_0 92_0" intLanes=":66_0_0 :66_6_0 :66_2_0 :66_3_0 :66_4_0 :66_7_0" shape="667.78,623.53 667.21,630.04 664.96,631.13 663.97,632.65 663.05,634.82 662.21,637.64 661.46,641.11 658.32,640.53 658.66,637.15 658.32,634.32 657.30,632.04 655.60,630.30 653.21,629.12 650.15,628.48 650.83,622.12">
        <request index="0" response="000000" foes="101000" cont="0"/>
        <request index="1" response="010100" foes="010100" cont="1"/>
        <request index="2" response="010000" foes="010010" cont="0"/>
        <request index="3" response="010001" foes="110001" cont="0"/>
        <request index="4" response="000000" foes="001110" cont="0"/>
        <request index="5" response="001001" foes="001001" cont="1"/>
    </junction>
    <junction id="68" type="priority" x="614.20" y="621.44" incLanes="91_0 185_0" intLanes=":68_0_0 :68_1_0 :68_6_0 :68_3_0 :68_7_0 :68_8_0" shape="604.50,612.50 607.51,613.61 607.18,615.74 607.46,616.53 608.04,617.13 608.92,617.55 610.10,617.79 609.42,624.15 598.18,622.93 598.87,616.57 601.26,616.31 602.27,615.77 603.14,614.95 603.89,613.86">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="1"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="1"/>
        <request index="5" response="000010" foes="000010" cont="1"/>
    </junction>
    <junction id="7" type="priority" x="1425.20" y="115.94" incLanes="9_0 33_0 212_0" intLanes=":7_0_0 :7_6_0 :7_2_0 :7_3_0 :7_4_0 :7_7_0" shape="1437.11,116.39 1435.17,122.49 1432.27,121.68 1429.83,121.25 1427.84,121.20 1426.31,121.53 1425.24,122.24 1424.62,123.33 1421.56,122.39 1421.85,119.19 1421.38,117.89 1420.51,116.79 1419.24,115.90 1417.56,115.20 1419.56,108.85 1423.39,110.21 1426.14,111.44 1430.54,113.79 1433.28,115.03">
        <request index="0" response="000000" foes="101000" cont="0"/>
        <request index="1" response="010100" foes="010100" cont="1"/>
        <request index="2" response="010000" foes="010010" cont="0"/>
        <request index="3" response="010001" foes="110001" cont="0"/>
        <request index="4" response="000000" foes="001110" cont="0"/>
        <request index="5" response="001001" foes="001001" cont="1"/>
    </junction>
    <junction id="70" type="priority" x="532.52" y="612.63" incLanes="186_0 110_0 197_0" intLanes=":70_0_0 :70_6_0 :70_2_0 :70_7_0 :70_4_0 :70_5_0" shape="541.39,610.37 540.70,616.73 529.26,615.46 530.10,609.08 532.21,608.94 532.86,608.50 533.25,607.81 533.37,606.88 533.22,605.70 536.35,605.02 537.38,607.80 538.14,608.82 539.06,609.58 540.15,610.10">
        <request index="0" response="000000" foes="111000" cont="0"/>
        <request index="1" response="100100" foes="100100" cont="1"/>
        <request index="2" response="000000" foes="100010" cont="0"/>
        <request index="3" response="010001" foes="010001" cont="1"/>
        <request index="4" response="000001" foes="001001" cont="0"/>
        <request index="5" response="000101" foes="000111" cont="0"/>
    </junction>
    <junction id="71" type="priority" x="501.14" y="608.50" incLanes="109[0]_0" intLanes=":71_0_0 :71_0_1" shape="505.50,605.85 505.08,609.02 497.18,608.04 497.93,601.68 500.85,602.86 501.72,603.74 502.58,604.63 503.75,605.38">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="72" type="priority" x="466.52" y="604.44" incLanes="109[1][0]+20003_0 109[1][0]+20003_1" intLanes=":72_0_0" shape="471.23,598.55 470.49,604.91 462.55,603.99 462.91,600.81 466.02,600.33 468.13,599.02 469.43,598.58">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="73" type="priority" x="431.58" y="600.50" incLanes="109[1][1]_0 115_0 119_0" intLanes=":73_0_0 :73_1_0 :73_9_0 :73_3_0 :73_10_0 :73_11_0 :73_6_0 :73_7_0 :73_8_0" shape="437.99,598.00 437.22,604.40 421.92,602.12 423.02,595.77 425.08,595.72 425.68,595.33 426.00,594.68 426.03,593.78 425.77,592.63 431.88,590.73 432.64,592.83 433.51,594.57 434.47,595.96 435.54,596.99 436.71,597.68">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="1"/>
        <request index="5" response="001000010" foes="001000010" cont="1"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="77-end" type="dead_end" x="1817.58" y="364.94" incLanes="77[1][1]_0" intLanes="" shape="1818.16,366.43 1817.00,363.45"/>
    <junction id="78" type="traffic_light" x="392.02" y="1082.94" incLanes="121_0 203[0]_0 203[0]_1 203[0]_2 125_0 125_1 124_0 124_1" intLanes=":78_0_0 :78_1_0 :78_15_0 :78_3_0 :78_3_1 :78_5_0 :78_6_0 :78_7_0 :78_7_1 :78_16_0 :78_17_0 :78_11_0 :78_11_1 :78_13_0 :78_14_0" shape="397.22,1081.63 392.32,1093.46 388.62,1093.53 386.08,1094.48 383.06,1096.04 379.58,1098.21 375.64,1100.99 369.94,1093.26 370.70,1092.51 370.74,1092.24 370.55,1092.04 370.14,1091.91 369.50,1091.86 369.68,1085.46 375.06,1085.36 378.97,1084.71 381.40,1083.52 382.36,1081.77 381.84,1079.48 379.85,1076.64 384.14,1073.17 384.93,1073.90 385.21,1073.93 385.40,1073.73 385.53,1073.31 385.57,1072.67 395.18,1070.93 395.22,1073.96 395.38,1076.49 395.66,1078.52 396.06,1080.06 396.58,1081.09">
        <request index="0"  response="000000000000000" foes="000000000000000" cont="0"/>
        <request index="1"  response="000000000000000" foes="101111001100000" cont="0"/>
        <request index="2"  response="001100110000000" foes="001100110000000" cont="1"/>
        <request index="3"  response="001100110000000" foes="001100110000000" cont="0"/>
        <request index="4"  response="001100110000000" foes="001100110000000" cont="0"/>
        <request index="5"  response="001101110000010" foes="001101110000010" cont="0"/>
        <request index="6"  response="000011110000010" foes="100011110000010" cont="0"/>
        <request index="7"  response="000000000000000" foes="001100001111100" cont="0"/>
        <request index="8"  response="000000000000000" foes="001100001111100" cont="0"/>
        <request index="9"  response="000000000000010" foes="001100001100010" cont="1"/>
        <request index="10" response="000000000000010" foes="100000001000010" cont="1"/>
        <request index="11" response="000001110000010" foes="000001110111110" cont="0"/>
        <request index="12" response="000001110000010" foes="000001110111110" cont="0"/>
        <request index="13" response="000010001000000" foes="000010001000000" cont="0"/>
        <request index="14" response="000010001000010" foes="000010001000010" cont="0"/>
    </junction>
    <junction id="78-begin" type="dead_end" x="1814.27" y="360.69" incLanes="" intLanes="" shape="1814.85,362.18 1813.69,359.20"/>
    <junction id="79" type="priority" x="643.27" y="827.32" incLanes="161_0 161_1 161_2" intLanes=":79_0_0 :79_1_0 :79_1_1 :79_1_2" shape="629.18,814.33 632.36,814.67 632.39,816.96 633.01,818.85 634.21,820.34 636.01,821.44 638.39,822.14 641.36,822.45 641.04,832.05 621.98,831.30 622.42,821.70 625.81,821.01 627.08,820.00 628.06,818.55 628.76,816.66">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="8" type="priority" x="1253.08" y="799.07" incLanes="68_0 68_1" intLanes=":8_0_0 :8_0_1 :8_0_2" shape="1250.84,795.99 1256.79,798.34 1255.91,801.20 1255.72,802.24 1255.53,803.29 1255.21,804.52 1254.62,806.14 1245.73,802.49 1247.42,799.96 1248.31,799.25 1249.19,798.54 1250.04,797.54">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="81" type="priority" x="965.58" y="919.94" incLanes="180_0 135_0 224[1]_0" intLanes=":81_0_0 :81_9_0 :81_10_0 :81_3_0 :81_4_0 :81_5_0 :81_6_0 :81_7_0 :81_8_0" shape="968.28,905.01 974.12,907.63 972.81,910.83 971.97,913.53 971.60,915.73 971.70,917.44 972.26,918.65 973.30,919.37 971.09,925.38 968.83,925.02 967.88,925.26 967.06,925.79 966.35,926.59 965.77,927.68 959.88,925.18 960.64,922.14 960.51,920.92 960.03,919.89 959.20,919.05 958.03,918.41 959.23,915.45 961.88,914.95 963.35,913.59 964.90,911.48 966.54,908.62">
        <request index="0" response="000000000" foes="000000000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000010000" cont="0"/>
    </junction>
    <junction id="82" type="traffic_light" x="1039.58" y="613.44" incLanes="189[1][1]_0 187_0" intLanes=":82_0_0 :82_6_0 :82_7_0 :82_3_0 :82_4_0 :82_8_0" shape="1042.96,609.45 1044.29,615.71 1041.37,616.84 1040.30,617.70 1039.47,618.77 1038.90,620.03 1038.57,621.49 1035.40,621.10 1035.23,618.95 1034.78,618.25 1034.08,617.79 1033.12,617.58 1031.93,617.63 1031.13,611.28">
        <request index="0" response="000000" foes="100000" cont="0"/>
        <request index="1" response="011000" foes="011000" cont="1"/>
        <request index="2" response="010000" foes="010000" cont="1"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000110" cont="0"/>
        <request index="5" response="000001" foes="000001" cont="1"/>
    </junction>
    <junction id="84" type="priority" x="1251.70" y="568.34" incLanes="189[0]_0" intLanes=":84_0_0 :84_0_1" shape="1254.97,564.42 1255.60,567.56 1247.80,569.18 1246.46,562.92 1249.60,563.09 1250.71,563.65 1251.82,564.21 1253.16,564.54">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="85" type="priority" x="1215.39" y="576.14" incLanes="189[1][0]+20000_0 189[1][0]+20000_1" intLanes=":85_0_0" shape="1217.96,569.04 1219.30,575.30 1211.47,576.97 1210.81,573.84 1213.60,572.40 1215.17,570.49 1216.26,569.65">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="85-begin" type="dead_end" x="1576.45" y="906.38" incLanes="" intLanes="" shape="1575.46,911.08 1577.44,901.68"/>
    <junction id="86" type="priority" x="1253.58" y="387.08" incLanes="219_0 220b_0" intLanes=":86_0_0 :86_4_0 :86_2_0 :86_5_0" shape="1258.99,383.32 1259.63,389.69 1257.39,389.90 1255.73,390.05 1254.36,390.22 1253.02,390.51 1251.43,390.97 1249.32,391.71 1248.23,388.70 1250.28,387.12 1250.95,385.82 1251.40,384.18 1251.62,382.20 1251.61,379.89 1254.80,379.73 1255.36,381.90 1255.95,382.62 1256.76,383.10 1257.77,383.33">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="86-end" type="dead_end" x="1564.33" y="919.44" incLanes="86_0 86_1 86_2" intLanes="" shape="1563.27,924.12 1565.39,914.76"/>
    <junction id="87" type="priority" x="832.02" y="876.38" incLanes="224[0]_0" intLanes=":87_0_0 :87_1_0" shape="832.70,860.13 835.84,860.75 835.34,863.41 834.99,865.56 834.80,867.22 834.75,868.37 834.85,869.03 835.10,869.19 839.22,871.41 836.13,874.20 834.35,878.05 832.43,883.53 830.36,890.65 828.13,899.40 825.02,898.66">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="9" type="traffic_light" x="1233.89" y="854.50" incLanes="11_0 11_1 11_2 85_0 85_1 85_2 12_0 12_1 12_2 71_0 71_1 71_2" intLanes=":9_0_0 :9_1_0 :9_21_0 :9_22_0 :9_4_0 :9_5_0 :9_5_1 :9_5_2 :9_23_0 :9_24_0 :9_10_0 :9_11_0 :9_11_1 :9_25_0 :9_26_0 :9_15_0 :9_16_0 :9_16_1 :9_16_2 :9_27_0 :9_28_0" shape="1232.87,833.87 1247.04,839.72 1246.36,842.46 1246.52,843.45 1247.02,844.18 1247.84,844.64 1249.01,844.85 1247.69,867.18 1244.76,867.21 1242.19,867.65 1239.98,868.50 1238.12,869.77 1236.63,871.45 1235.49,873.54 1223.05,868.30 1223.47,866.23 1223.21,865.48 1222.65,864.93 1221.78,864.56 1220.61,864.40 1221.78,844.17 1223.95,843.99 1225.99,843.20 1227.91,841.79 1229.69,839.76 1231.35,837.12">
        <request index="0"  response="000000000000000000000" foes="000000000000011100000" cont="0"/>
        <request index="1"  response="010000000000100000000" foes="011111110000111100000" cont="0"/>
        <request index="2"  response="010000001100100000000" foes="011110001101111100000" cont="1"/>
        <request index="3"  response="010000001100000000000" foes="010000001100000000000" cont="1"/>
        <request index="4"  response="000000001100000000000" foes="000000001100000000000" cont="0"/>
        <request index="5"  response="000000011100000000111" foes="110000011100000000111" cont="0"/>
        <request index="6"  response="000000011100000000111" foes="110000011100000000111" cont="0"/>
        <request index="7"  response="000000011100000000111" foes="110000011100000000111" cont="0"/>
        <request index="8"  response="001111011100000000110" foes="001111111100000000110" cont="1"/>
        <request index="9"  response="001110000000000000100" foes="001110000000000000100" cont="1"/>
        <request index="10" response="000000000000000000000" foes="001110000000000000000" cont="0"/>
        <request index="11" response="010000000000100000000" foes="011110000000111111100" cont="0"/>
        <request index="12" response="010000000000100000000" foes="011110000000111111100" cont="0"/>
        <request index="13" response="010000000000100000010" foes="111110000000111100010" cont="1"/>
        <request index="14" response="000001000000100000010" foes="000001000000100000010" cont="1"/>
        <request index="15" response="000000000000000000010" foes="000000100000100000010" cont="0"/>
        <request index="16" response="000000011110000000110" foes="000000011111100000110" cont="0"/>
        <request index="17" response="000000011110000000110" foes="000000011111100000110" cont="0"/>
        <request index="18" response="000000011110000000110" foes="000000011111100000110" cont="0"/>
        <request index="19" response="000000011100011100110" foes="000000011100011101110" cont="1"/>
        <request index="20" response="000000010000011100000" foes="000000010000011100000" cont="1"/>
    </junction>

    <junction id=":1_5_0" type="internal" x="322.92" y="843.95" incLanes=":1_0_0 201c_0 201c_1 201c_2" intLanes=":1_2_0 :1_2_1 :1_2_2"/>
    <junction id=":1_6_0" type="internal" x="323.72" y="847.49" incLanes=":1_0_1 201c_0 201c_1 201c_2" intLanes=":1_2_0 :1_2_1 :1_2_2"/>
    <junction id=":12_12_0" type="internal" x="1496.31" y="224.36" incLanes=":12_2_0 103_0" intLanes=":12_4_0 :12_5_0 :12_9_0 :12_10_0"/>
    <junction id=":12_13_0" type="internal" x="1498.23" y="217.89" incLanes=":12_3_0 103_0 15_0" intLanes=":12_5_0 :12_10_0"/>
    <junction id=":12_14_0" type="internal" x="1492.73" y="231.01" incLanes=":12_6_0 104_0" intLanes=":12_0_0 :12_1_0 :12_9_0 :12_10_0 :12_11_0"/>
    <junction id=":12_15_0" type="internal" x="1491.37" y="235.65" incLanes=":12_7_0 104_0 15_0" intLanes=":12_1_0 :12_8_0"/>
    <junction id=":12_16_0" type="internal" x="1485.69" y="229.51" incLanes=":12_11_0 103_1 104_0" intLanes=":12_0_0 :12_6_0"/>
    <junction id=":13_8_0" type="internal" x="1390.47" y="240.83" incLanes=":13_2_0 38_0" intLanes=":13_4_0 :13_5_0"/>
    <junction id=":13_9_0" type="internal" x="1392.52" y="240.70" incLanes=":13_3_0 38_0" intLanes=":13_5_0"/>
    <junction id=":13_10_0" type="internal" x="1382.94" y="243.74" incLanes=":13_6_0 16_0" intLanes=":13_0_0 :13_1_0"/>
    <junction id=":13_11_0" type="internal" x="1380.98" y="243.87" incLanes=":13_7_0 16_0" intLanes=":13_1_0"/>
    <junction id=":15_8_0" type="internal" x="1023.90" y="812.55" incLanes=":15_4_0 18_0 18_1 191_0" intLanes=":15_1_0 :15_5_0 :15_5_1"/>
    <junction id=":18_8_0" type="internal" x="1356.02" y="375.99" incLanes=":18_3_0 220_0 50_0 51_0" intLanes=":18_1_0 :18_4_0 :18_6_0"/>
    <junction id=":18_9_0" type="internal" x="1347.37" y="378.48" incLanes=":18_7_0 20_0 50_0 51_0" intLanes=":18_0_0 :18_2_0 :18_5_0"/>
    <junction id=":19_9_0" type="internal" x="1435.45" y="364.75" incLanes=":19_2_0 19_0 21b_0" intLanes=":19_3_0 :19_7_0"/>
    <junction id=":19_10_0" type="internal" x="1435.62" y="369.60" incLanes=":19_4_0 24_0" intLanes=":19_0_0 :19_1_0 :19_7_0 :19_8_0"/>
    <junction id=":19_11_0" type="internal" x="1433.12" y="375.09" incLanes=":19_5_0 19_0 24_0" intLanes=":19_1_0 :19_6_0"/>
    <junction id=":1c_7_0" type="internal" x="318.35" y="825.84" incLanes=":1c_1_0 201_0 201_1 201_2" intLanes=":1c_4_0 :1c_4_1 :1c_4_2"/>
    <junction id=":1c_8_0" type="internal" x="318.37" y="826.55" incLanes=":1c_1_1 201_0 201_1 201_2" intLanes=":1c_4_0 :1c_4_1 :1c_4_2"/>
    <junction id=":23_12_0" type="internal" x="1293.00" y="712.08" incLanes=":23_2_0 67_0" intLanes=":23_5_0 :23_6_0 :23_7_0 :23_8_0 :23_9_0"/>
    <junction id=":23_13_0" type="internal" x="1295.27" y="706.40" incLanes=":23_3_0 25_0 67_0" intLanes=":23_4_0 :23_9_0"/>
    <junction id=":23_14_0" type="internal" x="1286.25" y="722.70" incLanes=":23_10_0 79_0" intLanes=":23_0_0 :23_1_0 :23_5_0 :23_6_0"/>
    <junction id=":23_15_0" type="internal" x="1283.54" y="732.46" incLanes=":23_11_0 25_0 79_0" intLanes=":23_1_0 :23_6_0"/>
    <junction id=":26_10_0" type="internal" x="224.76" y="572.04" incLanes=":26_1_0 133_0" intLanes=":26_4_0 :26_5_0 :26_6_0 :26_7_0 :26_7_1"/>
    <junction id=":26_11_0" type="internal" x="227.07" y="572.66" incLanes=":26_2_0 133_0 165_0" intLanes=":26_3_0 :26_7_0 :26_7_1"/>
    <junction id=":26_12_0" type="internal" x="211.26" y="570.75" incLanes=":26_9_0 134_0 165_0" intLanes=":26_0_0 :26_4_0"/>
    <junction id=":27_22_0" type="internal" x="265.38" y="576.86" incLanes=":27_2_0 31_0 31_1 43[1]_0 43[1]_1 43[1]_2" intLanes=":27_5_0 :27_5_1 :27_5_2 :27_8_0 :27_9_0 :27_10_0 :27_11_0 :27_12_0 :27_17_0 :27_17_1 :27_17_2 :27_20_0"/>
    <junction id=":27_23_0" type="internal" x="274.44" y="575.45" incLanes=":27_3_0 31_0 34_0 43[1]_2" intLanes=":27_4_0 :27_11_0 :27_20_0"/>
    <junction id=":27_24_0" type="internal" x="256.02" y="580.25" incLanes=":27_8_0 43[1]_0 43[1]_1 43[1]_2" intLanes=":27_1_0 :27_2_0 :27_11_0 :27_13_0 :27_13_1 :27_15_0 :27_16_0 :27_17_0 :27_17_1 :27_17_2"/>
    <junction id=":27_25_0" type="internal" x="257.72" y="591.60" incLanes=":27_9_0 31_0 31_1 43[1]_0 43[1]_1 43[1]_2 46_2" intLanes=":27_2_0 :27_10_0 :27_12_0 :27_17_0 :27_17_1 :27_17_2"/>
    <junction id=":27_26_0" type="internal" x="240.15" y="581.44" incLanes=":27_12_0 31_0" intLanes=":27_2_0 :27_9_0 :27_11_0 :27_17_0 :27_17_1 :27_17_2"/>
    <junction id=":27_27_0" type="internal" x="244.94" y="579.73" incLanes=":27_13_0 43[1]_0 43[1]_1 43[1]_2 46_0 46_1" intLanes=":27_0_0 :27_1_0 :27_5_0 :27_5_1 :27_5_2 :27_8_0 :27_17_0 :27_17_1 :27_17_2 :27_20_0 :27_21_0"/>
    <junction id=":27_28_0" type="internal" x="244.30" y="577.14" incLanes=":27_13_1 43[1]_0 43[1]_1 43[1]_2 46_0 46_1" intLanes=":27_0_0 :27_1_0 :27_5_0 :27_5_1 :27_5_2 :27_8_0 :27_17_0 :27_17_1 :27_17_2 :27_20_0 :27_21_0"/>
    <junction id=":27_29_0" type="internal" x="240.33" y="576.92" incLanes=":27_15_0 34_2 43[1]_0 46_1" intLanes=":27_1_0 :27_8_0 :27_16_0"/>
    <junction id=":27_30_0" type="internal" x="258.71" y="571.46" incLanes=":27_20_0 34_0 34_1 34_2" intLanes=":27_1_0 :27_2_0 :27_3_0 :27_4_0 :27_5_0 :27_5_1 :27_5_2 :27_11_0 :27_13_0 :27_13_1"/>
    <junction id=":27_31_0" type="internal" x="257.79" y="564.39" incLanes=":27_21_0 31_1 31_2 34_0 34_1 34_2 46_0" intLanes=":27_0_0 :27_5_0 :27_5_1 :27_5_2 :27_13_0 :27_13_1"/>
    <junction id=":28_6_0" type="internal" x="1130.63" y="241.55" incLanes=":28_3_0 32_0 39_0" intLanes=":28_1_0 :28_4_0"/>
    <junction id=":28_7_0" type="internal" x="1115.29" y="238.64" incLanes=":28_5_0 32_0 36_0" intLanes=":28_0_0 :28_2_0"/>
    <junction id=":30_8_0" type="internal" x="1249.40" y="260.69" incLanes=":30_1_0 218_0" intLanes=":30_2_0 :30_3_0 :30_4_0 :30_6_0"/>
    <junction id=":30_9_0" type="internal" x="1244.22" y="258.98" incLanes=":30_5_0 44_0" intLanes=":30_0_0 :30_2_0 :30_6_0 :30_7_0"/>
    <junction id=":31_8_0" type="internal" x="1073.68" y="222.82" incLanes=":31_2_0 42_0" intLanes=":31_4_0 :31_5_0"/>
    <junction id=":31_9_0" type="internal" x="1074.72" y="223.23" incLanes=":31_3_0 42_0" intLanes=":31_5_0"/>
    <junction id=":31_10_0" type="internal" x="1066.84" y="222.60" incLanes=":31_6_0 40_0" intLanes=":31_0_0 :31_1_0"/>
    <junction id=":31_11_0" type="internal" x="1065.64" y="221.96" incLanes=":31_7_0 40_0" intLanes=":31_1_0"/>
    <junction id=":32_8_0" type="internal" x="1028.28" y="208.60" incLanes=":32_3_0 159_0 48_0 97_0" intLanes=":32_1_0 :32_4_0 :32_6_0"/>
    <junction id=":32_9_0" type="internal" x="1019.05" y="207.32" incLanes=":32_7_0 41_0 48_0 97_0" intLanes=":32_0_0 :32_2_0 :32_5_0"/>
    <junction id=":34_14_0" type="internal" x="244.60" y="469.93" incLanes=":34_1_0 113_0 113_1 113_2" intLanes=":34_5_0 :34_5_1 :34_5_2 :34_8_0 :34_9_0 :34_9_1 :34_9_2 :34_12_0"/>
    <junction id=":34_15_0" type="internal" x="244.62" y="469.97" incLanes=":34_1_1 113_0 113_1 113_2" intLanes=":34_5_0 :34_5_1 :34_5_2 :34_8_0 :34_9_0 :34_9_1 :34_9_2 :34_12_0"/>
    <junction id=":34_16_0" type="internal" x="247.38" y="469.68" incLanes=":34_3_0 113_0 43[0]_2" intLanes=":34_4_0 :34_12_0"/>
    <junction id=":34_17_0" type="internal" x="232.10" y="482.04" incLanes=":34_8_0 117_0 43[0]_0 43[0]_1 43[0]_2" intLanes=":34_1_0 :34_1_1 :34_9_0 :34_9_1 :34_9_2"/>
    <junction id=":34_18_0" type="internal" x="234.33" y="473.52" incLanes=":34_12_0 113_0 113_1 113_2" intLanes=":34_1_0 :34_1_1 :34_3_0 :34_4_0 :34_5_0 :34_5_1 :34_5_2"/>
    <junction id=":34_19_0" type="internal" x="233.90" y="468.40" incLanes=":34_13_0 113_0 113_1 113_2 117_0" intLanes=":34_0_0 :34_5_0 :34_5_1 :34_5_2"/>
    <junction id=":44_7_0" type="internal" x="345.23" y="1070.91" incLanes=":44_5_0 55b_1" intLanes=":44_0_0 :44_0_1 :44_4_0"/>
    <junction id=":46_8_0" type="internal" x="489.12" y="396.78" incLanes=":46_2_0 65_0" intLanes=":46_4_0 :46_5_0"/>
    <junction id=":46_9_0" type="internal" x="490.84" y="396.41" incLanes=":46_3_0 65_0" intLanes=":46_5_0"/>
    <junction id=":46_10_0" type="internal" x="483.11" y="400.59" incLanes=":46_6_0 58[1]_0" intLanes=":46_0_0 :46_1_0"/>
    <junction id=":46_11_0" type="internal" x="481.66" y="400.98" incLanes=":46_7_0 58[1]_0" intLanes=":46_1_0"/>
    <junction id=":47_4_0" type="internal" x="667.60" y="340.62" incLanes=":47_1_0 58[0]_0" intLanes=":47_2_0"/>
    <junction id=":48_6_0" type="internal" x="716.78" y="330.05" incLanes=":48_1_0 173_0 57[1]_0" intLanes=":48_2_0 :48_4_0"/>
    <junction id=":48_7_0" type="internal" x="708.22" y="333.01" incLanes=":48_3_0 61_0" intLanes=":48_0_0 :48_4_0 :48_5_0"/>
    <junction id=":50_6_0" type="internal" x="798.83" y="135.01" incLanes=":50_1_0 62_0" intLanes=":50_2_0 :50_3_0 :50_4_0"/>
    <junction id=":50_7_0" type="internal" x="792.56" y="142.50" incLanes=":50_5_0 160_0 195_0" intLanes=":50_0_0 :50_2_0"/>
    <junction id=":51_12_0" type="internal" x="381.83" y="430.27" incLanes=":51_1_0 118_0" intLanes=":51_4_0 :51_5_0 :51_6_0 :51_7_0 :51_10_0 :51_11_0"/>
    <junction id=":51_13_0" type="internal" x="384.51" y="429.64" incLanes=":51_2_0 118_0 120_0 131_0" intLanes=":51_3_0 :51_7_0 :51_11_0"/>
    <junction id=":51_14_0" type="internal" x="373.54" y="434.62" incLanes=":51_8_0 120_0 131_0 66_0" intLanes=":51_0_0 :51_4_0 :51_9_0"/>
    <junction id=":54_6_0" type="internal" x="1269.23" y="563.91" incLanes=":54_1_0 190_0 75_0" intLanes=":54_2_0 :54_5_0"/>
    <junction id=":54_7_0" type="internal" x="1262.57" y="567.01" incLanes=":54_3_0 75_0 78[1][1]_0" intLanes=":54_0_0 :54_4_0"/>
    <junction id=":57_9_0" type="internal" x="1181.82" y="998.98" incLanes=":57_5_0 179_0 84_0" intLanes=":57_1_0 :57_6_0"/>
    <junction id=":57_10_0" type="internal" x="1170.43" y="996.34" incLanes=":57_7_0 137_0" intLanes=":57_1_0 :57_2_0 :57_3_0 :57_4_0"/>
    <junction id=":57_11_0" type="internal" x="1166.89" y="994.82" incLanes=":57_8_0 137_0 84_0" intLanes=":57_0_0 :57_4_0"/>
    <junction id=":6_6_0" type="internal" x="1532.33" y="137.58" incLanes=":6_2_0 8_0" intLanes=":6_0_0 :6_1_0 :6_5_0"/>
    <junction id=":6_7_0" type="internal" x="1529.04" y="141.09" incLanes=":6_3_0 10_0 8_0" intLanes=":6_1_0 :6_4_0"/>
    <junction id=":61_6_0" type="internal" x="888.27" y="634.29" incLanes=":61_2_0 m91_0" intLanes=":61_3_0"/>
    <junction id=":61_7_0" type="internal" x="880.17" y="637.59" incLanes=":61_4_0 87[1][1]_0" intLanes=":61_0_0 :61_1_0"/>
    <junction id=":61_8_0" type="internal" x="879.55" y="637.58" incLanes=":61_5_0 87[1][1]_0" intLanes=":61_1_0"/>
    <junction id=":62_6_0" type="internal" x="853.04" y="641.39" incLanes=":62_1_0 90_0" intLanes=":62_3_0 :62_4_0"/>
    <junction id=":62_7_0" type="internal" x="853.95" y="641.39" incLanes=":62_2_0 90_0" intLanes=":62_4_0"/>
    <junction id=":62_8_0" type="internal" x="846.94" y="643.35" incLanes=":62_5_0 m90_0" intLanes=":62_0_0"/>
    <junction id=":63_6_0" type="internal" x="944.73" y="621.82" incLanes=":63_1_0 188_0" intLanes=":63_2_0 :63_3_0 :63_4_0"/>
    <junction id=":63_7_0" type="internal" x="946.58" y="624.32" incLanes=":63_3_0 153_0 88_0" intLanes=":63_1_0 :63_4_0"/>
    <junction id=":63_8_0" type="internal" x="941.03" y="626.75" incLanes=":63_5_0 153_0 188_0" intLanes=":63_0_0 :63_2_0"/>
    <junction id=":66_6_0" type="internal" x="666.32" y="625.84" incLanes=":66_1_0 194_0 92_0" intLanes=":66_2_0 :66_4_0"/>
    <junction id=":66_7_0" type="internal" x="651.60" y="626.22" incLanes=":66_5_0 194_0 89[1][1]_0" intLanes=":66_0_0 :66_3_0"/>
    <junction id=":68_6_0" type="internal" x="608.65" y="620.05" incLanes=":68_2_0 185_0" intLanes=":68_3_0"/>
    <junction id=":68_7_0" type="internal" x="600.57" y="620.94" incLanes=":68_4_0 91_0" intLanes=":68_0_0 :68_1_0"/>
    <junction id=":68_8_0" type="internal" x="599.63" y="620.67" incLanes=":68_5_0 91_0" intLanes=":68_1_0"/>
    <junction id=":7_6_0" type="internal" x="1435.24" y="118.31" incLanes=":7_1_0 212_0 33_0" intLanes=":7_2_0 :7_4_0"/>
    <junction id=":7_7_0" type="internal" x="1419.65" y="113.15" incLanes=":7_5_0 33_0 9_0" intLanes=":7_0_0 :7_3_0"/>
    <junction id=":70_6_0" type="internal" x="539.94" y="612.63" incLanes=":70_1_0 110_0 197_0" intLanes=":70_2_0 :70_5_0"/>
    <junction id=":70_7_0" type="internal" x="530.78" y="613.23" incLanes=":70_3_0 186_0 197_0" intLanes=":70_0_0 :70_4_0"/>
    <junction id=":73_9_0" type="internal" x="436.49" y="600.25" incLanes=":73_2_0 115_0 119_0" intLanes=":73_3_0 :73_7_0"/>
    <junction id=":73_10_0" type="internal" x="427.21" y="600.64" incLanes=":73_4_0 109[1][1]_0" intLanes=":73_0_0 :73_1_0 :73_7_0 :73_8_0"/>
    <junction id=":73_11_0" type="internal" x="423.53" y="599.95" incLanes=":73_5_0 109[1][1]_0 119_0" intLanes=":73_1_0 :73_6_0"/>
    <junction id=":78_15_0" type="internal" x="395.19" y="1083.39" incLanes=":78_2_0 124_0 124_1 125_0 125_1 203[0]_0 203[0]_1" intLanes=":78_3_0 :78_3_1 :78_7_0 :78_7_1 :78_11_0 :78_11_1"/>
    <junction id=":78_16_0" type="internal" x="386.43" y="1081.95" incLanes=":78_9_0 121_0" intLanes=":78_0_0 :78_1_0 :78_5_0 :78_6_0 :78_11_0 :78_11_1 :78_13_0"/>
    <junction id=":78_17_0" type="internal" x="382.43" y="1078.79" incLanes=":78_10_0 121_0" intLanes=":78_1_0 :78_6_0 :78_14_0"/>
    <junction id=":81_9_0" type="internal" x="969.56" y="920.19" incLanes=":81_1_0 224[1]_0" intLanes=":81_4_0 :81_5_0 :81_6_0 :81_7_0"/>
    <junction id=":81_10_0" type="internal" x="971.34" y="921.21" incLanes=":81_2_0 135_0 224[1]_0" intLanes=":81_3_0 :81_7_0"/>
    <junction id=":82_6_0" type="internal" x="1040.96" y="612.07" incLanes=":82_1_0 187_0" intLanes=":82_3_0 :82_4_0"/>
    <junction id=":82_7_0" type="internal" x="1042.28" y="612.05" incLanes=":82_2_0 187_0" intLanes=":82_4_0"/>
    <junction id=":82_8_0" type="internal" x="1032.82" y="615.10" incLanes=":82_5_0 189[1][1]_0" intLanes=":82_0_0"/>
    <junction id=":86_4_0" type="internal" x="1258.03" y="385.83" incLanes=":86_1_0 220b_0" intLanes=":86_2_0"/>
    <junction id=":86_5_0" type="internal" x="1252.98" y="384.16" incLanes=":86_3_0 219_0" intLanes=":86_0_0"/>
    <junction id=":9_21_0" type="internal" x="1239.93" y="837.98" incLanes=":9_2_0 12_0 12_1" intLanes=":9_5_0 :9_5_1 :9_5_2 :9_8_0 :9_9_0 :9_10_0 :9_11_0 :9_11_1 :9_16_0 :9_16_1 :9_16_2 :9_19_0"/>
    <junction id=":9_22_0" type="internal" x="1241.66" y="838.52" incLanes=":9_3_0 12_0 12_1 71_2 85_0" intLanes=":9_4_0 :9_11_0 :9_11_1 :9_19_0"/>
    <junction id=":9_23_0" type="internal" x="1236.24" y="855.43" incLanes=":9_8_0 71_0 71_1 71_2" intLanes=":9_1_0 :9_2_0 :9_11_0 :9_11_1 :9_13_0 :9_14_0 :9_15_0 :9_16_0 :9_16_1 :9_16_2"/>
    <junction id=":9_24_0" type="internal" x="1245.64" y="856.93" incLanes=":9_9_0 11_2 12_0 71_0 71_1 71_2" intLanes=":9_2_0 :9_10_0 :9_16_0 :9_16_1 :9_16_2"/>
    <junction id=":9_25_0" type="internal" x="1230.30" y="861.01" incLanes=":9_13_0 11_0 11_1" intLanes=":9_0_0 :9_1_0 :9_5_0 :9_5_1 :9_5_2 :9_8_0 :9_16_0 :9_16_1 :9_16_2 :9_19_0 :9_20_0"/>
    <junction id=":9_26_0" type="internal" x="1227.40" y="868.26" incLanes=":9_14_0 11_1 71_0 85_2" intLanes=":9_1_0 :9_8_0 :9_15_0"/>
    <junction id=":9_27_0" type="internal" x="1228.57" y="854.90" incLanes=":9_19_0 85_0 85_1 85_2" intLanes=":9_1_0 :9_2_0 :9_3_0 :9_4_0 :9_5_0 :9_5_1 :9_5_2 :9_11_0 :9_11_1 :9_13_0"/>
    <junction id=":9_28_0" type="internal" x="1223.20" y="854.61" incLanes=":9_20_0 11_0 12_2 85_0 85_1 85_2" intLanes=":9_0_0 :9_5_0 :9_5_1 :9_5_2 :9_13_0"/>

    <connection from="1" to="204a[0]" fromLane="0" toLane="1" via=":1_0_0" tl="221" linkIndex="0" dir="r" state="o"/>
    <connection from="1" to="204a[0]" fromLane="1" toLane="2" via=":1_0_1" tl="221" linkIndex="1" dir="r" state="o"/>
    <connection from="10" to="13" fromLane="0" toLane="0" via=":6_4_0" dir="l" state="m"/>
    <connection from="10" to="9" fromLane="0" toLane="0" via=":6_5_0" dir="T" state="m"/>
    <connection from="103" to="49" fromLane="0" toLane="0" via=":12_4_0" tl="273" linkIndex="4" dir="l" state="O"/>
    <connection from="103" to="14" fromLane="0" toLane="0" via=":12_5_0" tl="273" linkIndex="5" dir="s" state="O"/>
    <connection from="103" to="16" fromLane="1" toLane="0" via=":12_6_0" tl="273" linkIndex="6" dir="r" state="o"/>
    <connection from="103" to="24" fromLane="1" toLane="0" via=":12_7_0" tl="273" linkIndex="7" dir="T" state="o"/>
    <connection from="104" to="16" fromLane="0" toLane="0" via=":12_0_0" tl="273" linkIndex="0" dir="l" state="O"/>
    <connection from="104" to="24" fromLane="0" toLane="0" via=":12_1_0" tl="273" linkIndex="1" dir="s" state="O"/>
    <connection from="104" to="49" fromLane="1" toLane="0" via=":12_2_0" tl="273" linkIndex="2" dir="r" state="o"/>
    <connection from="104" to="14" fromLane="1" toLane="0" via=":12_3_0" tl="273" linkIndex="3" dir="T" state="o"/>
    <connection from="109[0]" to="109[1][0]+20003" fromLane="0" toLane="0" via=":71_0_0" dir="s" state="M"/>
    <connection from="109[0]" to="109[1][0]+20003" fromLane="0" toLane="1" via=":71_0_1" dir="s" state="M"/>
    <connection from="109[1][0]+20003" to="109[1][1]" fromLane="1" toLane="0" via=":72_0_0" dir="s" state="M"/>
    <connection from="109[1][1]" to="120" fromLane="0" toLane="0" via=":73_0_0" dir="l" state="M"/>
    <connection from="109[1][1]" to="116" fromLane="0" toLane="0" via=":73_1_0" dir="s" state="M"/>
    <connection from="109[1][1]" to="110" fromLane="0" toLane="0" via=":73_2_0" dir="T" state="m"/>
    <connection from="11" to="72[0]" fromLane="0" toLane="0" via=":9_0_0" tl="219" linkIndex="0" dir="l" state="O"/>
    <connection from="11" to="84" fromLane="1" toLane="0" via=":9_1_0" tl="219" linkIndex="1" dir="s" state="O"/>
    <connection from="11" to="86" fromLane="2" toLane="2" via=":9_2_0" tl="219" linkIndex="2" dir="r" state="o"/>
    <connection from="11" to="67" fromLane="2" toLane="1" via=":9_3_0" tl="219" linkIndex="3" dir="T" state="o"/>
    <connection from="110" to="185" fromLane="0" toLane="0" via=":70_2_0" dir="s" state="M"/>
    <connection from="110" to="109[0]" fromLane="0" toLane="0" via=":70_3_0" dir="T" state="m"/>
    <connection from="113" to="118" fromLane="0" toLane="0" via=":34_4_0" tl="210" linkIndex="26" dir="l" state="O"/>
    <connection from="113" to="209" fromLane="0" toLane="0" via=":34_5_0" tl="210" linkIndex="27" dir="s" state="O"/>
    <connection from="113" to="209" fromLane="1" toLane="1" via=":34_5_1" tl="210" linkIndex="28" dir="s" state="O"/>
    <connection from="113" to="209" fromLane="2" toLane="2" via=":34_5_2" tl="210" linkIndex="29" dir="s" state="O"/>
    <connection from="113" to="43[1]" fromLane="2" toLane="2" via=":34_8_0" tl="210" linkIndex="30" dir="T" state="o"/>
    <connection from="114" to="121" fromLane="2" toLane="0" via=":114-end_0_0" dir="T" state="M"/>
    <connection from="115" to="110" fromLane="0" toLane="0" via=":73_3_0" dir="s" state="M"/>
    <connection from="115" to="120" fromLane="0" toLane="0" via=":73_4_0" dir="r" state="m"/>
    <connection from="115" to="116" fromLane="0" toLane="0" via=":73_5_0" dir="T" state="m"/>
    <connection from="116" to="46" fromLane="0" toLane="0" via=":37_0_0" dir="s" state="M"/>
    <connection from="116" to="46" fromLane="0" toLane="1" via=":37_0_1" dir="s" state="M"/>
    <connection from="116" to="46" fromLane="0" toLane="2" via=":37_0_2" dir="s" state="M"/>
    <connection from="117" to="209" fromLane="0" toLane="0" via=":34_0_0" tl="210" linkIndex="22" dir="l" state="o"/>
    <connection from="117" to="43[1]" fromLane="0" toLane="1" via=":34_1_0" tl="210" linkIndex="23" dir="r" state="o"/>
    <connection from="117" to="43[1]" fromLane="0" toLane="2" via=":34_1_1" tl="210" linkIndex="24" dir="r" state="o"/>
    <connection from="117" to="118" fromLane="0" toLane="0" via=":34_3_0" tl="210" linkIndex="25" dir="T" state="o"/>
    <connection from="118" to="119" fromLane="0" toLane="0" via=":51_6_0" dir="l" state="M"/>
    <connection from="118" to="65" fromLane="0" toLane="0" via=":51_7_0" dir="s" state="M"/>
    <connection from="118" to="117" fromLane="0" toLane="0" via=":51_8_0" dir="T" state="m"/>
    <connection from="119" to="116" fromLane="0" toLane="0" via=":73_6_0" dir="l" state="m"/>
    <connection from="119" to="110" fromLane="0" toLane="0" via=":73_7_0" dir="r" state="m"/>
    <connection from="119" to="120" fromLane="0" toLane="0" via=":73_8_0" dir="T" state="m"/>
    <connection from="12" to="86" fromLane="0" toLane="0" via=":9_10_0" tl="219" linkIndex="10" dir="l" state="O"/>
    <connection from="12" to="67" fromLane="0" toLane="0" via=":9_11_0" tl="219" linkIndex="11" dir="s" state="O"/>
    <connection from="12" to="67" fromLane="1" toLane="1" via=":9_11_1" tl="219" linkIndex="12" dir="s" state="O"/>
    <connection from="12" to="72[0]" fromLane="2" toLane="2" via=":9_13_0" tl="219" linkIndex="13" dir="r" state="o"/>
    <connection from="12" to="84" fromLane="2" toLane="0" via=":9_14_0" tl="219" linkIndex="14" dir="T" state="o"/>
    <connection from="120" to="65" fromLane="0" toLane="0" via=":51_3_0" dir="l" state="m"/>
    <connection from="120" to="117" fromLane="0" toLane="0" via=":51_4_0" dir="r" state="m"/>
    <connection from="120" to="119" fromLane="0" toLane="0" via=":51_5_0" dir="T" state="m"/>
    <connection from="121" to="203[1]" fromLane="0" toLane="0" via=":78_0_0" tl="235" linkIndex="12" dir="l" state="O"/>
    <connection from="121" to="m2" fromLane="0" toLane="0" via=":78_1_0" tl="235" linkIndex="13" dir="s" state="O"/>
    <connection from="121" to="114" fromLane="0" toLane="2" via=":78_2_0" tl="235" linkIndex="14" dir="T" state="o"/>
    <connection from="122" to="3" fromLane="0" toLane="0" via=":0_0_0" dir="L" state="M"/>
    <connection from="122" to="3" fromLane="1" toLane="1" via=":0_0_1" dir="L" state="M"/>
    <connection from="122" to="1b" fromLane="1" toLane="0" via=":0_2_0" dir="s" state="M"/>
    <connection from="122" to="1b" fromLane="2" toLane="1" via=":0_2_1" dir="s" state="M"/>
    <connection from="124" to="114" fromLane="0" toLane="1" via=":78_11_0" tl="235" linkIndex="23" dir="s" state="o"/>
    <connection from="124" to="114" fromLane="1" toLane="2" via=":78_11_1" tl="235" linkIndex="24" dir="s" state="o"/>
    <connection from="124" to="203[1]" fromLane="1" toLane="2" via=":78_13_0" tl="235" linkIndex="25" dir="r" state="o"/>
    <connection from="124" to="m2" fromLane="1" toLane="0" via=":78_14_0" tl="235" linkIndex="26" dir="T" state="o"/>
    <connection from="125" to="114" fromLane="0" toLane="1" via=":78_7_0" tl="235" linkIndex="19" dir="s" state="O"/>
    <connection from="125" to="114" fromLane="1" toLane="2" via=":78_7_1" tl="235" linkIndex="20" dir="s" state="O"/>
    <connection from="125" to="203[1]" fromLane="1" toLane="1" via=":78_9_0" tl="235" linkIndex="21" dir="r" state="o"/>
    <connection from="125" to="m2" fromLane="1" toLane="0" via=":78_10_0" tl="235" linkIndex="22" dir="r" state="o"/>
    <connection from="127" to="77[1][0]" fromLane="0" toLane="0" via=":42_0_0" dir="l" state="m" visibility="9.00"/>
    <connection from="127" to="77[1][0]" fromLane="1" toLane="1" via=":42_0_1" dir="l" state="m" visibility="9.00"/>
    <connection from="13" to="104" fromLane="0" toLane="0" via=":11_0_0" dir="s" state="M"/>
    <connection from="13" to="104" fromLane="0" toLane="1" via=":11_0_1" dir="s" state="M"/>
    <connection from="131" to="117" fromLane="0" toLane="0" via=":51_9_0" dir="l" state="m"/>
    <connection from="131" to="119" fromLane="0" toLane="0" via=":51_10_0" dir="s" state="m"/>
    <connection from="131" to="65" fromLane="0" toLane="0" via=":51_11_0" dir="r" state="m"/>
    <connection from="133" to="166" fromLane="0" toLane="0" via=":26_6_0" dir="l" state="M"/>
    <connection from="133" to="31" fromLane="0" toLane="1" via=":26_7_0" dir="s" state="M"/>
    <connection from="133" to="31" fromLane="0" toLane="2" via=":26_7_1" dir="s" state="M"/>
    <connection from="133" to="134b" fromLane="0" toLane="0" via=":26_9_0" dir="T" state="m"/>
    <connection from="134" to="134b" fromLane="0" toLane="0" via=":26_0_0" dir="s" state="M"/>
    <connection from="134" to="166" fromLane="0" toLane="0" via=":26_1_0" dir="r" state="m"/>
    <connection from="134" to="31" fromLane="0" toLane="2" via=":26_2_0" dir="T" state="m"/>
    <connection from="134b" to="133" fromLane="0" toLane="0" via=":133-begin_0_0" dir="T" state="M"/>
    <connection from="135" to="179" fromLane="0" toLane="0" via=":81_3_0" dir="l" state="m"/>
    <connection from="135" to="181" fromLane="0" toLane="1" via=":81_4_0" dir="s" state="m"/>
    <connection from="135" to="136" fromLane="0" toLane="0" via=":81_5_0" dir="T" state="m"/>
    <connection from="136" to="135" fromLane="0" toLane="0" via=":135-begin_0_0" dir="T" state="M"/>
    <connection from="137" to="83" fromLane="0" toLane="0" via=":57_3_0" dir="l" state="M"/>
    <connection from="137" to="180" fromLane="0" toLane="0" via=":57_4_0" dir="s" state="M"/>
    <connection from="137" to="138" fromLane="0" toLane="0" via=":57_5_0" dir="T" state="m"/>
    <connection from="138" to="137" fromLane="0" toLane="0" via=":137-begin_0_0" dir="T" state="M"/>
    <connection from="14" to="9" fromLane="0" toLane="0" via=":6_2_0" dir="r" state="m"/>
    <connection from="14" to="13" fromLane="0" toLane="0" via=":6_3_0" dir="T" state="m"/>
    <connection from="15" to="24" fromLane="0" toLane="0" via=":12_8_0" tl="273" linkIndex="8" dir="l" state="o"/>
    <connection from="15" to="49" fromLane="0" toLane="0" via=":12_9_0" tl="273" linkIndex="9" dir="s" state="o"/>
    <connection from="15" to="14" fromLane="0" toLane="0" via=":12_10_0" tl="273" linkIndex="10" dir="r" state="o"/>
    <connection from="15" to="16" fromLane="0" toLane="0" via=":12_11_0" tl="273" linkIndex="11" dir="T" state="o"/>
    <connection from="153" to="87[0]" fromLane="0" toLane="0" via=":63_0_0" tl="209" linkIndex="0" dir="l" state="o"/>
    <connection from="153" to="187" fromLane="0" toLane="0" via=":63_1_0" tl="209" linkIndex="1" dir="r" state="o"/>
    <connection from="159" to="42" fromLane="0" toLane="0" via=":32_6_0" dir="s" state="M"/>
    <connection from="159" to="160" fromLane="0" toLane="0" via=":32_7_0" dir="T" state="m"/>
    <connection from="16" to="33" fromLane="0" toLane="0" via=":13_0_0" dir="l" state="M"/>
    <connection from="16" to="37" fromLane="0" toLane="0" via=":13_1_0" dir="s" state="M"/>
    <connection from="16" to="50" fromLane="0" toLane="0" via=":13_2_0" dir="r" state="m"/>
    <connection from="16" to="15" fromLane="0" toLane="0" via=":13_3_0" dir="T" state="m"/>
    <connection from="160" to="61" fromLane="0" toLane="0" via=":50_2_0" dir="r" state="m"/>
    <connection from="160" to="159" fromLane="0" toLane="0" via=":50_3_0" dir="T" state="m"/>
    <connection from="161" to="194" fromLane="0" toLane="0" via=":79_0_0" dir="l" state="M"/>
    <connection from="161" to="122" fromLane="0" toLane="0" via=":79_1_0" dir="s" state="M"/>
    <connection from="161" to="122" fromLane="1" toLane="1" via=":79_1_1" dir="s" state="M"/>
    <connection from="161" to="122" fromLane="2" toLane="2" via=":79_1_2" dir="s" state="M"/>
    <connection from="165" to="31" fromLane="0" toLane="0" via=":26_3_0" dir="l" state="M"/>
    <connection from="165" to="134b" fromLane="0" toLane="0" via=":26_4_0" dir="r" state="m"/>
    <connection from="165" to="166" fromLane="0" toLane="0" via=":26_5_0" dir="T" state="m"/>
    <connection from="17" to="71" fromLane="0" toLane="0" via=":16_0_0" dir="s" state="M"/>
    <connection from="17" to="71" fromLane="1" toLane="1" via=":16_0_1" dir="s" state="M"/>
    <connection from="17" to="71" fromLane="1" toLane="2" via=":16_0_2" dir="s" state="M"/>
    <connection from="171" to="161" fromLane="0" toLane="0" via=":52_0_0" tl="220" linkIndex="8" dir="l" state="O"/>
    <connection from="173" to="62" fromLane="0" toLane="0" via=":48_2_0" dir="s" state="M"/>
    <connection from="173" to="58[0]" fromLane="0" toLane="0" via=":48_3_0" dir="r" state="m"/>
    <connection from="179" to="138" fromLane="0" toLane="0" via=":57_6_0" dir="s" state="M"/>
    <connection from="179" to="83" fromLane="0" toLane="0" via=":57_7_0" dir="r" state="m"/>
    <connection from="179" to="180" fromLane="0" toLane="0" via=":57_8_0" dir="T" state="m"/>
    <connection from="18" to="17" fromLane="0" toLane="0" via=":15_5_0" tl="220" linkIndex="5" dir="l" state="O"/>
    <connection from="18" to="17" fromLane="1" toLane="1" via=":15_5_1" tl="220" linkIndex="6" dir="l" state="O"/>
    <connection from="18" to="69" fromLane="1" toLane="1" via=":15_7_0" tl="220" linkIndex="7" dir="r" state="O"/>
    <connection from="180" to="181" fromLane="0" toLane="0" via=":81_0_0" dir="l" state="M"/>
    <connection from="180" to="136" fromLane="0" toLane="0" via=":81_1_0" dir="r" state="m"/>
    <connection from="180" to="179" fromLane="0" toLane="0" via=":81_2_0" dir="T" state="m"/>
    <connection from="181" to="18" fromLane="0" toLane="0" via=":17_0_0" dir="s" state="M"/>
    <connection from="181" to="18" fromLane="1" toLane="1" via=":17_0_1" dir="s" state="M"/>
    <connection from="185" to="92" fromLane="0" toLane="0" via=":68_3_0" dir="s" state="M"/>
    <connection from="185" to="173" fromLane="0" toLane="0" via=":68_4_0" dir="r" state="m"/>
    <connection from="185" to="186" fromLane="0" toLane="0" via=":68_5_0" dir="T" state="m"/>
    <connection from="186" to="109[0]" fromLane="0" toLane="0" via=":70_0_0" dir="s" state="M"/>
    <connection from="186" to="185" fromLane="0" toLane="0" via=":70_1_0" dir="T" state="m"/>
    <connection from="187" to="191" fromLane="0" toLane="0" via=":82_3_0" tl="209" linkIndex="9" dir="l" state="O"/>
    <connection from="187" to="190" fromLane="0" toLane="0" via=":82_4_0" tl="209" linkIndex="10" dir="s" state="O"/>
    <connection from="187" to="188" fromLane="0" toLane="0" via=":82_5_0" tl="209" linkIndex="11" dir="T" state="o"/>
    <connection from="188" to="87[0]" fromLane="0" toLane="0" via=":63_2_0" tl="209" linkIndex="2" dir="s" state="O"/>
    <connection from="188" to="187" fromLane="0" toLane="0" via=":63_3_0" tl="209" linkIndex="3" dir="T" state="o"/>
    <connection from="189[0]" to="189[1][0]+20000" fromLane="0" toLane="0" via=":84_0_0" dir="s" state="M"/>
    <connection from="189[0]" to="189[1][0]+20000" fromLane="0" toLane="1" via=":84_0_1" dir="s" state="M"/>
    <connection from="189[1][0]+20000" to="189[1][1]" fromLane="1" toLane="0" via=":85_0_0" dir="s" state="M"/>
    <connection from="189[1][1]" to="188" fromLane="0" toLane="0" via=":82_0_0" tl="209" linkIndex="6" dir="s" state="O"/>
    <connection from="189[1][1]" to="191" fromLane="0" toLane="0" via=":82_1_0" tl="209" linkIndex="7" dir="r" state="o"/>
    <connection from="189[1][1]" to="190" fromLane="0" toLane="0" via=":82_2_0" tl="209" linkIndex="8" dir="T" state="o"/>
    <connection from="19" to="22" fromLane="0" toLane="0" via=":19_6_0" dir="l" state="m"/>
    <connection from="19" to="103" fromLane="0" toLane="1" via=":19_7_0" dir="r" state="m"/>
    <connection from="19" to="20" fromLane="0" toLane="0" via=":19_8_0" dir="T" state="m"/>
    <connection from="190" to="77[0]" fromLane="0" toLane="0" via=":54_2_0" dir="s" state="M"/>
    <connection from="190" to="189[0]" fromLane="0" toLane="0" via=":54_3_0" dir="T" state="m"/>
    <connection from="191" to="69" fromLane="0" toLane="0" via=":15_0_0" tl="220" linkIndex="0" dir="l" state="O"/>
    <connection from="191" to="17" fromLane="0" toLane="1" via=":15_1_0" tl="220" linkIndex="1" dir="r" state="o"/>
    <connection from="194" to="90" fromLane="0" toLane="0" via=":66_2_0" dir="l" state="m"/>
    <connection from="194" to="91" fromLane="0" toLane="0" via=":66_3_0" dir="r" state="m"/>
    <connection from="195" to="61" fromLane="0" toLane="0" via=":50_0_0" dir="s" state="M"/>
    <connection from="195" to="159" fromLane="0" toLane="0" via=":50_1_0" dir="r" state="m"/>
    <connection from="197" to="109[0]" fromLane="0" toLane="0" via=":70_4_0" dir="l" state="m"/>
    <connection from="197" to="185" fromLane="0" toLane="0" via=":70_5_0" dir="r" state="m"/>
    <connection from="1b" to="203[1]b" fromLane="0" toLane="0" via=":1b_0_0" tl="221" linkIndex="5" dir="l" state="o"/>
    <connection from="1b" to="1" fromLane="0" toLane="0" via=":1b_1_0" tl="221" linkIndex="6" dir="s" state="o"/>
    <connection from="1b" to="1" fromLane="1" toLane="1" via=":1b_1_1" tl="221" linkIndex="7" dir="s" state="o"/>
    <connection from="2" to="202" fromLane="0" toLane="0" via=":3_0_0" tl="221" linkIndex="19" dir="l" state="O"/>
    <connection from="2" to="4" fromLane="1" toLane="0" via=":3_1_0" tl="221" linkIndex="20" dir="s" state="O"/>
    <connection from="20" to="219" fromLane="0" toLane="0" via=":18_2_0" dir="s" state="M"/>
    <connection from="20" to="19" fromLane="0" toLane="0" via=":18_3_0" dir="T" state="m"/>
    <connection from="200" to="60" fromLane="0" toLane="0" via=":49_0_0" dir="s" state="M"/>
    <connection from="20001+87[1][0]" to="87[1][1]" fromLane="1" toLane="0" via=":60_0_0" dir="s" state="M"/>
    <connection from="20002+89[1][0]" to="89[1][1]" fromLane="1" toLane="0" via=":65_0_0" dir="s" state="M"/>
    <connection from="201" to="4c" fromLane="0" toLane="0" via=":1c_3_0" tl="221" linkIndex="15" dir="l" state="O"/>
    <connection from="201" to="201c" fromLane="0" toLane="0" via=":1c_4_0" tl="221" linkIndex="16" dir="s" state="O"/>
    <connection from="201" to="201c" fromLane="1" toLane="1" via=":1c_4_1" tl="221" linkIndex="17" dir="s" state="O"/>
    <connection from="201" to="201c" fromLane="2" toLane="2" via=":1c_4_2" tl="221" linkIndex="18" dir="s" state="O"/>
    <connection from="201c" to="204a[0]" fromLane="0" toLane="0" via=":1_2_0" tl="221" linkIndex="2" dir="s" state="O"/>
    <connection from="201c" to="204a[0]" fromLane="1" toLane="1" via=":1_2_1" tl="221" linkIndex="3" dir="s" state="O"/>
    <connection from="201c" to="204a[0]" fromLane="2" toLane="2" via=":1_2_2" tl="221" linkIndex="4" dir="s" state="O"/>
    <connection from="202" to="34" fromLane="0" toLane="0" via=":29_0_0" dir="s" state="M"/>
    <connection from="202" to="34" fromLane="1" toLane="1" via=":29_0_1" dir="s" state="M"/>
    <connection from="202" to="34" fromLane="2" toLane="2" via=":29_0_2" dir="s" state="M"/>
    <connection from="203[0]" to="114" fromLane="0" toLane="0" via=":78_3_0" tl="235" linkIndex="15" dir="l" state="o"/>
    <connection from="203[0]" to="114" fromLane="1" toLane="1" via=":78_3_1" tl="235" linkIndex="16" dir="l" state="o"/>
    <connection from="203[0]" to="203[1]" fromLane="1" toLane="1" via=":78_5_0" tl="235" linkIndex="17" dir="R" state="o"/>
    <connection from="203[0]" to="m2" fromLane="2" toLane="0" via=":78_6_0" tl="235" linkIndex="18" dir="r" state="o"/>
    <connection from="203[1]" to="203[1]b" fromLane="0" toLane="0" via=":1b_3_0" tl="221" linkIndex="8" dir="s" state="O"/>
    <connection from="203[1]" to="203[1]b" fromLane="1" toLane="1" via=":1b_3_1" tl="221" linkIndex="9" dir="s" state="O"/>
    <connection from="203[1]" to="203[1]b" fromLane="2" toLane="2" via=":1b_3_2" tl="221" linkIndex="10" dir="s" state="O"/>
    <connection from="203[1]" to="1" fromLane="2" toLane="1" via=":1b_6_0" tl="221" linkIndex="11" dir="r" state="O"/>
    <connection from="203[1]b" to="202" fromLane="0" toLane="0" via=":3_2_0" tl="221" linkIndex="21" dir="s" state="o"/>
    <connection from="203[1]b" to="202" fromLane="1" toLane="1" via=":3_2_1" tl="221" linkIndex="22" dir="s" state="o"/>
    <connection from="203[1]b" to="202" fromLane="2" toLane="2" via=":3_2_2" tl="221" linkIndex="23" dir="s" state="o"/>
    <connection from="203[1]b" to="4" fromLane="2" toLane="0" via=":3_5_0" tl="221" linkIndex="24" dir="r" state="o"/>
    <connection from="204[1][0]" to="204[1][1]" fromLane="0" toLane="1" via=":44_0_0" tl="235" linkIndex="5" dir="s" state="o"/>
    <connection from="204[1][0]" to="204[1][1]" fromLane="1" toLane="2" via=":44_0_1" tl="235" linkIndex="6" dir="s" state="o"/>
    <connection from="204[1][0]" to="125" fromLane="1" toLane="1" via=":44_2_0" tl="235" linkIndex="7" dir="r" state="o"/>
    <connection from="204a[0]" to="204b[0]" fromLane="0" toLane="0" via=":204c_0_0" tl="235" linkIndex="0" dir="s" state="O"/>
    <connection from="204a[0]" to="204b[0]" fromLane="1" toLane="1" via=":204c_0_1" tl="235" linkIndex="1" dir="s" state="O"/>
    <connection from="204a[0]" to="204b[0]" fromLane="2" toLane="2" via=":204c_0_2" tl="235" linkIndex="2" dir="s" state="O"/>
    <connection from="204a[0]" to="124" fromLane="2" toLane="0" via=":204c_3_0" tl="235" linkIndex="3" dir="r" state="O"/>
    <connection from="204a[0]" to="124" fromLane="2" toLane="1" via=":204c_3_1" tl="235" linkIndex="4" dir="r" state="O"/>
    <connection from="204b[0]" to="54" fromLane="0" toLane="0" via=":43_0_0" dir="l" state="M"/>
    <connection from="204b[0]" to="204[1][0]" fromLane="1" toLane="0" via=":43_1_0" dir="s" state="M"/>
    <connection from="204b[0]" to="204[1][0]" fromLane="2" toLane="1" via=":43_1_1" dir="s" state="M"/>
    <connection from="206" to="30" fromLane="0" toLane="0" via=":25_0_0" dir="l" state="M"/>
    <connection from="206" to="32" fromLane="0" toLane="0" via=":25_1_0" dir="r" state="M"/>
    <connection from="210" to="43[0]" fromLane="0" toLane="0" via=":33_0_0" dir="s" state="M"/>
    <connection from="210" to="43[0]" fromLane="1" toLane="1" via=":33_0_1" dir="s" state="M"/>
    <connection from="210" to="43[0]" fromLane="2" toLane="2" via=":33_0_2" dir="s" state="M"/>
    <connection from="211" to="45" fromLane="0" toLane="0" via=":36_0_0" dir="r" state="M"/>
    <connection from="212" to="10" fromLane="0" toLane="0" via=":7_4_0" dir="s" state="M"/>
    <connection from="212" to="211" fromLane="0" toLane="0" via=":7_5_0" dir="T" state="m"/>
    <connection from="218" to="38" fromLane="0" toLane="0" via=":30_4_0" dir="l" state="M"/>
    <connection from="218" to="36" fromLane="0" toLane="0" via=":30_5_0" dir="r" state="m"/>
    <connection from="219" to="218" fromLane="0" toLane="0" via=":86_0_0" dir="l" state="M"/>
    <connection from="219" to="220" fromLane="0" toLane="0" via=":86_1_0" dir="T" state="m"/>
    <connection from="21a" to="21b" fromLane="0" toLane="0" via=":21m_1_0" dir="s" state="m"/>
    <connection from="21b" to="103" fromLane="0" toLane="0" via=":19_3_0" dir="s" state="M"/>
    <connection from="21b" to="20" fromLane="0" toLane="0" via=":19_4_0" dir="r" state="m"/>
    <connection from="21b" to="22" fromLane="0" toLane="0" via=":19_5_0" dir="T" state="m"/>
    <connection from="22" to="59" fromLane="0" toLane="0" via=":21_0_0" dir="s" state="M"/>
    <connection from="22" to="59" fromLane="0" toLane="1" via=":21_0_1" dir="s" state="M"/>
    <connection from="220" to="19" fromLane="0" toLane="0" via=":18_6_0" dir="s" state="M"/>
    <connection from="220" to="219" fromLane="0" toLane="0" via=":18_7_0" dir="T" state="m"/>
    <connection from="220b" to="220" fromLane="0" toLane="0" via=":86_2_0" dir="s" state="M"/>
    <connection from="220b" to="218" fromLane="0" toLane="0" via=":86_3_0" dir="r" state="m"/>
    <connection from="224[0]" to="224[1]" fromLane="0" toLane="0" via=":87_0_0" dir="s" state="M"/>
    <connection from="224[0]" to="222" fromLane="0" toLane="0" via=":87_1_0" dir="s" state="M"/>
    <connection from="224[1]" to="136" fromLane="0" toLane="0" via=":81_6_0" dir="l" state="M"/>
    <connection from="224[1]" to="179" fromLane="0" toLane="0" via=":81_7_0" dir="s" state="M"/>
    <connection from="224[1]" to="181" fromLane="0" toLane="1" via=":81_8_0" dir="r" state="M"/>
    <connection from="24" to="20" fromLane="0" toLane="0" via=":19_0_0" dir="l" state="M"/>
    <connection from="24" to="22" fromLane="0" toLane="0" via=":19_1_0" dir="s" state="M"/>
    <connection from="24" to="103" fromLane="0" toLane="1" via=":19_2_0" dir="T" state="m"/>
    <connection from="25" to="80" fromLane="0" toLane="0" via=":23_4_0" dir="l" state="m"/>
    <connection from="25" to="74" fromLane="0" toLane="0" via=":23_5_0" dir="s" state="m"/>
    <connection from="25" to="68" fromLane="0" toLane="1" via=":23_6_0" dir="r" state="m"/>
    <connection from="25" to="26" fromLane="0" toLane="0" via=":23_7_0" dir="T" state="m"/>
    <connection from="26" to="25" fromLane="0" toLane="0" via=":25-begin_0_0" dir="T" state="M"/>
    <connection from="3" to="2" fromLane="0" toLane="0" via=":2_0_0" dir="s" state="M"/>
    <connection from="3" to="2" fromLane="0" toLane="1" via=":2_0_1" dir="s" state="M"/>
    <connection from="3" to="2" fromLane="1" toLane="2" via=":2_0_2" dir="s" state="M"/>
    <connection from="31" to="201" fromLane="0" toLane="0" via=":27_10_0" tl="210" linkIndex="10" dir="l" state="o"/>
    <connection from="31" to="115" fromLane="0" toLane="0" via=":27_11_0" tl="210" linkIndex="11" dir="s" state="o"/>
    <connection from="31" to="201" fromLane="1" toLane="1" via=":27_12_0" tl="210" linkIndex="12" dir="l" state="o"/>
    <connection from="31" to="113" fromLane="1" toLane="1" via=":27_13_0" tl="210" linkIndex="13" dir="r" state="o"/>
    <connection from="31" to="113" fromLane="2" toLane="2" via=":27_13_1" tl="210" linkIndex="14" dir="r" state="o"/>
    <connection from="31" to="134" fromLane="2" toLane="0" via=":27_15_0" tl="210" linkIndex="15" dir="T" state="o"/>
    <connection from="32" to="40" fromLane="0" toLane="0" via=":28_0_0" dir="l" state="m"/>
    <connection from="32" to="35" fromLane="0" toLane="0" via=":28_1_0" dir="r" state="m"/>
    <connection from="33" to="10" fromLane="0" toLane="0" via=":7_2_0" dir="l" state="m"/>
    <connection from="33" to="211" fromLane="0" toLane="0" via=":7_3_0" dir="r" state="m"/>
    <connection from="34" to="115" fromLane="0" toLane="0" via=":27_4_0" tl="210" linkIndex="4" dir="l" state="O"/>
    <connection from="34" to="113" fromLane="0" toLane="0" via=":27_5_0" tl="210" linkIndex="5" dir="s" state="O"/>
    <connection from="34" to="113" fromLane="1" toLane="1" via=":27_5_1" tl="210" linkIndex="6" dir="s" state="O"/>
    <connection from="34" to="113" fromLane="2" toLane="2" via=":27_5_2" tl="210" linkIndex="7" dir="s" state="O"/>
    <connection from="34" to="134" fromLane="2" toLane="0" via=":27_8_0" tl="210" linkIndex="8" dir="r" state="o"/>
    <connection from="34" to="201" fromLane="2" toLane="2" via=":27_9_0" tl="210" linkIndex="9" dir="T" state="o"/>
    <connection from="35" to="38" fromLane="0" toLane="0" via=":30_6_0" dir="s" state="m"/>
    <connection from="35" to="36" fromLane="0" toLane="0" via=":30_7_0" dir="T" state="m"/>
    <connection from="36" to="40" fromLane="0" toLane="0" via=":28_2_0" dir="s" state="M"/>
    <connection from="36" to="35" fromLane="0" toLane="0" via=":28_3_0" dir="T" state="m"/>
    <connection from="37" to="36" fromLane="0" toLane="0" via=":30_2_0" dir="s" state="m"/>
    <connection from="37" to="38" fromLane="0" toLane="0" via=":30_3_0" dir="T" state="m"/>
    <connection from="38" to="50" fromLane="0" toLane="0" via=":13_4_0" dir="l" state="M"/>
    <connection from="38" to="15" fromLane="0" toLane="0" via=":13_5_0" dir="s" state="M"/>
    <connection from="38" to="33" fromLane="0" toLane="0" via=":13_6_0" dir="r" state="m"/>
    <connection from="38" to="37" fromLane="0" toLane="0" via=":13_7_0" dir="T" state="m"/>
    <connection from="39" to="35" fromLane="0" toLane="0" via=":28_4_0" dir="s" state="M"/>
    <connection from="39" to="40" fromLane="0" toLane="0" via=":28_5_0" dir="T" state="m"/>
    <connection from="4" to="4c" fromLane="0" toLane="0" via=":1c_0_0" tl="221" linkIndex="12" dir="s" state="o"/>
    <connection from="4" to="201c" fromLane="0" toLane="1" via=":1c_1_0" tl="221" linkIndex="13" dir="r" state="o"/>
    <connection from="4" to="201c" fromLane="0" toLane="2" via=":1c_1_1" tl="221" linkIndex="14" dir="r" state="o"/>
    <connection from="40" to="93" fromLane="0" toLane="0" via=":31_0_0" dir="l" state="M"/>
    <connection from="40" to="41" fromLane="0" toLane="0" via=":31_1_0" dir="s" state="M"/>
    <connection from="40" to="153" fromLane="0" toLane="0" via=":31_2_0" dir="r" state="m"/>
    <connection from="40" to="39" fromLane="0" toLane="0" via=":31_3_0" dir="T" state="m"/>
    <connection from="41" to="160" fromLane="0" toLane="0" via=":32_2_0" dir="s" state="M"/>
    <connection from="41" to="42" fromLane="0" toLane="0" via=":32_3_0" dir="T" state="m"/>
    <connection from="42" to="153" fromLane="0" toLane="0" via=":31_4_0" dir="l" state="M"/>
    <connection from="42" to="39" fromLane="0" toLane="0" via=":31_5_0" dir="s" state="M"/>
    <connection from="42" to="93" fromLane="0" toLane="0" via=":31_6_0" dir="r" state="m"/>
    <connection from="42" to="41" fromLane="0" toLane="0" via=":31_7_0" dir="T" state="m"/>
    <connection from="43[0]" to="43[1]" fromLane="0" toLane="0" via=":34_9_0" tl="210" linkIndex="31" dir="s" state="O"/>
    <connection from="43[0]" to="43[1]" fromLane="1" toLane="1" via=":34_9_1" tl="210" linkIndex="32" dir="s" state="O"/>
    <connection from="43[0]" to="43[1]" fromLane="2" toLane="2" via=":34_9_2" tl="210" linkIndex="33" dir="s" state="O"/>
    <connection from="43[0]" to="118" fromLane="2" toLane="0" via=":34_12_0" tl="210" linkIndex="34" dir="r" state="o"/>
    <connection from="43[0]" to="209" fromLane="2" toLane="2" via=":34_13_0" tl="210" linkIndex="35" dir="T" state="o"/>
    <connection from="43[1]" to="134" fromLane="0" toLane="0" via=":27_16_0" tl="210" linkIndex="16" dir="l" state="O"/>
    <connection from="43[1]" to="201" fromLane="0" toLane="0" via=":27_17_0" tl="210" linkIndex="17" dir="s" state="O"/>
    <connection from="43[1]" to="201" fromLane="1" toLane="1" via=":27_17_1" tl="210" linkIndex="18" dir="s" state="O"/>
    <connection from="43[1]" to="201" fromLane="2" toLane="2" via=":27_17_2" tl="210" linkIndex="19" dir="s" state="O"/>
    <connection from="43[1]" to="115" fromLane="2" toLane="0" via=":27_20_0" tl="210" linkIndex="20" dir="r" state="o"/>
    <connection from="43[1]" to="113" fromLane="2" toLane="2" via=":27_21_0" tl="210" linkIndex="21" dir="T" state="o"/>
    <connection from="44" to="36" fromLane="0" toLane="0" via=":30_0_0" dir="l" state="M"/>
    <connection from="44" to="38" fromLane="0" toLane="0" via=":30_1_0" dir="r" state="m"/>
    <connection from="45" to="206" fromLane="0" toLane="0" via=":35_0_0" dir="l" state="M"/>
    <connection from="45" to="44" fromLane="0" toLane="0" via=":35_1_0" dir="s" state="M"/>
    <connection from="46" to="113" fromLane="0" toLane="0" via=":27_0_0" tl="210" linkIndex="0" dir="l" state="o"/>
    <connection from="46" to="134" fromLane="1" toLane="0" via=":27_1_0" tl="210" linkIndex="1" dir="s" state="o"/>
    <connection from="46" to="201" fromLane="2" toLane="2" via=":27_2_0" tl="210" linkIndex="2" dir="r" state="o"/>
    <connection from="46" to="115" fromLane="2" toLane="0" via=":27_3_0" tl="210" linkIndex="3" dir="T" state="o"/>
    <connection from="48" to="160" fromLane="0" toLane="0" via=":32_0_0" dir="l" state="m"/>
    <connection from="48" to="42" fromLane="0" toLane="0" via=":32_1_0" dir="r" state="m"/>
    <connection from="50" to="219" fromLane="0" toLane="0" via=":18_0_0" dir="l" state="m"/>
    <connection from="50" to="19" fromLane="0" toLane="0" via=":18_1_0" dir="r" state="m"/>
    <connection from="51" to="19" fromLane="0" toLane="0" via=":18_4_0" dir="l" state="m"/>
    <connection from="51" to="219" fromLane="0" toLane="0" via=":18_5_0" dir="r" state="m"/>
    <connection from="53[0]" to="78[1][1]" fromLane="0" toLane="0" via=":40_0_0" dir="s" state="M"/>
    <connection from="53[0]" to="53[1][0]" fromLane="0" toLane="0" via=":40_1_0" dir="s" state="M"/>
    <connection from="53[0]" to="53[1][0]" fromLane="1" toLane="1" via=":40_1_1" dir="s" state="M"/>
    <connection from="53[1][0]" to="79" fromLane="0" toLane="0" via=":41_0_0" dir="L" state="M"/>
    <connection from="53[1][0]" to="53[1][1][0]" fromLane="0" toLane="0" via=":41_1_0" dir="s" state="M"/>
    <connection from="53[1][0]" to="53[1][1][0]" fromLane="1" toLane="1" via=":41_1_1" dir="s" state="M"/>
    <connection from="53[1][1][0]" to="77[1][0]" fromLane="0" toLane="0" via=":42_2_0" dir="s" state="M"/>
    <connection from="53[1][1][0]" to="77[1][0]" fromLane="1" toLane="1" via=":42_2_1" dir="s" state="M"/>
    <connection from="53cd" to="82" fromLane="0" toLane="0" via=":39_0_0" dir="l" state="M"/>
    <connection from="53cd" to="53[0]" fromLane="0" toLane="0" via=":39_1_0" dir="s" state="M"/>
    <connection from="53cd" to="53[0]" fromLane="1" toLane="1" via=":39_1_1" dir="s" state="M"/>
    <connection from="55" to="55b" fromLane="0" toLane="0" via=":55m_0_0" dir="s" state="M"/>
    <connection from="55" to="55b" fromLane="0" toLane="1" via=":55m_0_1" dir="s" state="M"/>
    <connection from="55" to="55b" fromLane="0" toLane="2" via=":55m_0_2" dir="s" state="M"/>
    <connection from="55b" to="204[1][1]" fromLane="0" toLane="0" via=":44_3_0" tl="235" linkIndex="8" dir="l" state="O"/>
    <connection from="55b" to="125" fromLane="1" toLane="0" via=":44_4_0" tl="235" linkIndex="9" dir="s" state="O"/>
    <connection from="55b" to="204[1][1]" fromLane="2" toLane="1" via=":44_5_0" tl="235" linkIndex="10" dir="l" state="O"/>
    <connection from="55b" to="125" fromLane="2" toLane="1" via=":44_6_0" tl="235" linkIndex="11" dir="s" state="O"/>
    <connection from="56a" to="m1" fromLane="0" toLane="0" via=":56m_0_0" dir="l" state="M"/>
    <connection from="56a" to="56b" fromLane="0" toLane="0" via=":56m_1_0" dir="s" state="M"/>
    <connection from="56a" to="56b" fromLane="1" toLane="1" via=":56m_1_1" dir="s" state="M"/>
    <connection from="56b" to="77bc" fromLane="0" toLane="0" via=":20b_0_0" dir="l" state="m" visibility="9.00"/>
    <connection from="56b" to="77bc" fromLane="1" toLane="1" via=":20b_0_1" dir="l" state="m" visibility="9.00"/>
    <connection from="57[0]" to="57[1]" fromLane="0" toLane="0" via=":47_0_0" dir="s" state="M"/>
    <connection from="57[0]" to="58[1]" fromLane="0" toLane="0" via=":47_1_0" dir="T" state="m"/>
    <connection from="57[1]" to="62" fromLane="0" toLane="0" via=":48_4_0" dir="r" state="m"/>
    <connection from="57[1]" to="58[0]" fromLane="0" toLane="0" via=":48_5_0" dir="T" state="m"/>
    <connection from="58[0]" to="58[1]" fromLane="0" toLane="0" via=":47_2_0" dir="l" state="M"/>
    <connection from="58[0]" to="57[1]" fromLane="0" toLane="0" via=":47_3_0" dir="r" state="m"/>
    <connection from="58[1]" to="200" fromLane="0" toLane="0" via=":46_0_0" dir="l" state="M"/>
    <connection from="58[1]" to="66" fromLane="0" toLane="0" via=":46_1_0" dir="s" state="M"/>
    <connection from="58[1]" to="197" fromLane="0" toLane="0" via=":46_2_0" dir="r" state="m"/>
    <connection from="58[1]" to="57[0]" fromLane="0" toLane="0" via=":46_3_0" dir="T" state="m"/>
    <connection from="59" to="53cd" fromLane="0" toLane="0" via=":39a_0_0" dir="s" state="m" visibility="9.00"/>
    <connection from="59" to="53cd" fromLane="1" toLane="1" via=":39a_0_1" dir="s" state="m" visibility="9.00"/>
    <connection from="61" to="58[0]" fromLane="0" toLane="0" via=":48_0_0" dir="l" state="M"/>
    <connection from="61" to="62" fromLane="0" toLane="0" via=":48_1_0" dir="T" state="m"/>
    <connection from="62" to="159" fromLane="0" toLane="0" via=":50_4_0" dir="l" state="M"/>
    <connection from="62" to="61" fromLane="0" toLane="0" via=":50_5_0" dir="T" state="m"/>
    <connection from="65" to="197" fromLane="0" toLane="0" via=":46_4_0" dir="l" state="M"/>
    <connection from="65" to="57[0]" fromLane="0" toLane="0" via=":46_5_0" dir="s" state="M"/>
    <connection from="65" to="200" fromLane="0" toLane="0" via=":46_6_0" dir="r" state="m"/>
    <connection from="65" to="66" fromLane="0" toLane="0" via=":46_7_0" dir="T" state="m"/>
    <connection from="66" to="117" fromLane="0" toLane="0" via=":51_0_0" dir="s" state="M"/>
    <connection from="66" to="119" fromLane="0" toLane="0" via=":51_1_0" dir="r" state="m"/>
    <connection from="66" to="65" fromLane="0" toLane="0" via=":51_2_0" dir="T" state="m"/>
    <connection from="67" to="26" fromLane="0" toLane="0" via=":23_8_0" dir="l" state="M"/>
    <connection from="67" to="80" fromLane="0" toLane="0" via=":23_9_0" dir="s" state="M"/>
    <connection from="67" to="74" fromLane="1" toLane="0" via=":23_10_0" dir="r" state="m"/>
    <connection from="67" to="68" fromLane="1" toLane="1" via=":23_11_0" dir="T" state="m"/>
    <connection from="68" to="11" fromLane="0" toLane="0" via=":8_0_0" dir="s" state="M"/>
    <connection from="68" to="11" fromLane="1" toLane="1" via=":8_0_1" dir="s" state="M"/>
    <connection from="68" to="11" fromLane="1" toLane="2" via=":8_0_2" dir="s" state="M"/>
    <connection from="69" to="161" fromLane="0" toLane="1" via=":52_1_0" tl="220" linkIndex="9" dir="s" state="O"/>
    <connection from="69" to="161" fromLane="1" toLane="2" via=":52_1_1" tl="220" linkIndex="10" dir="s" state="O"/>
    <connection from="71" to="84" fromLane="0" toLane="0" via=":9_15_0" tl="219" linkIndex="15" dir="l" state="o"/>
    <connection from="71" to="86" fromLane="0" toLane="0" via=":9_16_0" tl="219" linkIndex="16" dir="s" state="o"/>
    <connection from="71" to="86" fromLane="1" toLane="1" via=":9_16_1" tl="219" linkIndex="17" dir="s" state="o"/>
    <connection from="71" to="86" fromLane="2" toLane="2" via=":9_16_2" tl="219" linkIndex="18" dir="s" state="o"/>
    <connection from="71" to="67" fromLane="2" toLane="1" via=":9_19_0" tl="219" linkIndex="19" dir="r" state="o"/>
    <connection from="71" to="72[0]" fromLane="2" toLane="2" via=":9_20_0" tl="219" linkIndex="20" dir="T" state="o"/>
    <connection from="72[0]" to="72[1]" fromLane="0" toLane="0" via=":53_1_0" tl="220" linkIndex="12" dir="s" state="O"/>
    <connection from="72[0]" to="72[1]" fromLane="1" toLane="1" via=":53_1_1" tl="220" linkIndex="13" dir="s" state="O"/>
    <connection from="72[1]" to="69" fromLane="0" toLane="0" via=":15_2_0" tl="220" linkIndex="2" dir="s" state="o"/>
    <connection from="72[1]" to="69" fromLane="1" toLane="1" via=":15_2_1" tl="220" linkIndex="3" dir="s" state="o"/>
    <connection from="72[1]" to="17" fromLane="1" toLane="1" via=":15_4_0" tl="220" linkIndex="4" dir="T" state="o"/>
    <connection from="74" to="72[1]" fromLane="0" toLane="0" via=":53_0_0" tl="220" linkIndex="11" dir="l" state="o"/>
    <connection from="75" to="189[0]" fromLane="0" toLane="0" via=":54_4_0" dir="l" state="m"/>
    <connection from="75" to="77[0]" fromLane="0" toLane="0" via=":54_5_0" dir="r" state="m"/>
    <connection from="77[0]" to="53[1][0]" fromLane="0" toLane="0" via=":40_3_0" dir="l" state="m" visibility="9.00"/>
    <connection from="77[1][0]" to="77[1][1]" fromLane="0" toLane="0" via=":20a_0_0" dir="l" state="M"/>
    <connection from="77[1][0]" to="77ab" fromLane="0" toLane="0" via=":20a_1_0" dir="s" state="M"/>
    <connection from="77[1][0]" to="77ab" fromLane="1" toLane="1" via=":20a_1_1" dir="s" state="M"/>
    <connection from="77ab" to="77bc" fromLane="0" toLane="0" via=":20b_2_0" dir="s" state="M"/>
    <connection from="77ab" to="77bc" fromLane="1" toLane="1" via=":20b_2_1" dir="s" state="M"/>
    <connection from="77bc" to="21a" fromLane="0" toLane="0" via=":20c_0_0" dir="l" state="M"/>
    <connection from="77bc" to="77cd" fromLane="0" toLane="0" via=":20c_1_0" dir="s" state="M"/>
    <connection from="77bc" to="77cd" fromLane="1" toLane="1" via=":20c_1_1" dir="s" state="M"/>
    <connection from="77cd" to="53cd" fromLane="0" toLane="0" via=":39a_2_0" dir="s" state="M"/>
    <connection from="77cd" to="53cd" fromLane="1" toLane="1" via=":39a_2_1" dir="s" state="M"/>
    <connection from="78[0]" to="56a" fromLane="0" toLane="0" via=":45_0_0" dir="s" state="M"/>
    <connection from="78[0]" to="56a" fromLane="0" toLane="1" via=":45_0_1" dir="s" state="M"/>
    <connection from="78[1][1]" to="189[0]" fromLane="0" toLane="0" via=":54_0_0" dir="s" state="M"/>
    <connection from="78[1][1]" to="77[0]" fromLane="0" toLane="0" via=":54_1_0" dir="T" state="m"/>
    <connection from="79" to="74" fromLane="0" toLane="0" via=":23_0_0" dir="l" state="M"/>
    <connection from="79" to="68" fromLane="0" toLane="0" via=":23_1_0" dir="s" state="M"/>
    <connection from="79" to="26" fromLane="0" toLane="0" via=":23_2_0" dir="r" state="m"/>
    <connection from="79" to="80" fromLane="0" toLane="0" via=":23_3_0" dir="T" state="m"/>
    <connection from="8" to="9" fromLane="0" toLane="0" via=":6_0_0" dir="l" state="M"/>
    <connection from="8" to="13" fromLane="0" toLane="0" via=":6_1_0" dir="s" state="M"/>
    <connection from="80" to="127" fromLane="0" toLane="0" via=":56_0_0" dir="s" state="M"/>
    <connection from="80" to="127" fromLane="0" toLane="1" via=":56_0_1" dir="s" state="M"/>
    <connection from="82" to="51" fromLane="0" toLane="0" via=":38_0_0" dir="l" state="M"/>
    <connection from="82" to="75" fromLane="0" toLane="0" via=":38_1_0" dir="r" state="M"/>
    <connection from="83" to="12" fromLane="0" toLane="0" via=":10_0_0" dir="s" state="M"/>
    <connection from="83" to="12" fromLane="0" toLane="1" via=":10_0_1" dir="s" state="M"/>
    <connection from="83" to="12" fromLane="0" toLane="2" via=":10_0_2" dir="s" state="M"/>
    <connection from="84" to="180" fromLane="0" toLane="0" via=":57_0_0" dir="l" state="m"/>
    <connection from="84" to="138" fromLane="0" toLane="0" via=":57_1_0" dir="r" state="m"/>
    <connection from="84" to="83" fromLane="0" toLane="0" via=":57_2_0" dir="T" state="m"/>
    <connection from="85" to="67" fromLane="0" toLane="0" via=":9_4_0" tl="219" linkIndex="4" dir="l" state="o"/>
    <connection from="85" to="72[0]" fromLane="0" toLane="0" via=":9_5_0" tl="219" linkIndex="5" dir="s" state="o"/>
    <connection from="85" to="72[0]" fromLane="1" toLane="1" via=":9_5_1" tl="219" linkIndex="6" dir="s" state="o"/>
    <connection from="85" to="72[0]" fromLane="2" toLane="2" via=":9_5_2" tl="219" linkIndex="7" dir="s" state="o"/>
    <connection from="85" to="84" fromLane="2" toLane="0" via=":9_8_0" tl="219" linkIndex="8" dir="r" state="o"/>
    <connection from="85" to="86" fromLane="2" toLane="2" via=":9_9_0" tl="219" linkIndex="9" dir="T" state="o"/>
    <connection from="87[0]" to="20001+87[1][0]" fromLane="0" toLane="0" via=":59_0_0" dir="s" state="M"/>
    <connection from="87[0]" to="20001+87[1][0]" fromLane="0" toLane="1" via=":59_0_1" dir="s" state="M"/>
    <connection from="87[1][1]" to="97" fromLane="0" toLane="0" via=":61_0_0" dir="l" state="M"/>
    <connection from="87[1][1]" to="m90" fromLane="0" toLane="0" via=":61_1_0" dir="s" state="M"/>
    <connection from="87[1][1]" to="88" fromLane="0" toLane="0" via=":61_2_0" dir="T" state="m"/>
    <connection from="88" to="187" fromLane="0" toLane="0" via=":63_4_0" tl="209" linkIndex="4" dir="s" state="O"/>
    <connection from="88" to="87[0]" fromLane="0" toLane="0" via=":63_5_0" tl="209" linkIndex="5" dir="T" state="o"/>
    <connection from="89[0]" to="20002+89[1][0]" fromLane="0" toLane="0" via=":64_0_0" dir="s" state="M"/>
    <connection from="89[0]" to="20002+89[1][0]" fromLane="0" toLane="1" via=":64_0_1" dir="s" state="M"/>
    <connection from="89[1][1]" to="91" fromLane="0" toLane="0" via=":66_0_0" dir="s" state="M"/>
    <connection from="89[1][1]" to="90" fromLane="0" toLane="0" via=":66_1_0" dir="T" state="m"/>
    <connection from="9" to="211" fromLane="0" toLane="0" via=":7_0_0" dir="s" state="M"/>
    <connection from="9" to="10" fromLane="0" toLane="0" via=":7_1_0" dir="T" state="m"/>
    <connection from="90" to="171" fromLane="0" toLane="0" via=":62_3_0" dir="l" state="M"/>
    <connection from="90" to="m91" fromLane="0" toLane="0" via=":62_4_0" dir="s" state="M"/>
    <connection from="90" to="89[0]" fromLane="0" toLane="0" via=":62_5_0" dir="T" state="m"/>
    <connection from="91" to="173" fromLane="0" toLane="0" via=":68_0_0" dir="l" state="M"/>
    <connection from="91" to="186" fromLane="0" toLane="0" via=":68_1_0" dir="s" state="M"/>
    <connection from="91" to="92" fromLane="0" toLane="0" via=":68_2_0" dir="T" state="m"/>
    <connection from="92" to="90" fromLane="0" toLane="0" via=":66_4_0" dir="s" state="M"/>
    <connection from="92" to="91" fromLane="0" toLane="0" via=":66_5_0" dir="T" state="m"/>
    <connection from="93" to="28" fromLane="0" toLane="0" via=":24_0_0" dir="s" state="M"/>
    <connection from="93" to="48" fromLane="0" toLane="0" via=":24_1_0" dir="r" state="M"/>
    <connection from="97" to="42" fromLane="0" toLane="0" via=":32_4_0" dir="l" state="m"/>
    <connection from="97" to="160" fromLane="0" toLane="0" via=":32_5_0" dir="r" state="m"/>
    <connection from="m1" to="21b" fromLane="0" toLane="0" via=":21m_0_0" dir="l" state="M"/>
    <connection from="m2" to="54" fromLane="0" toLane="1" via=":43_3_0" dir="s" state="m"/>
    <connection from="m2" to="204[1][0]" fromLane="0" toLane="1" via=":43_4_0" dir="r" state="m"/>
    <connection from="m90" to="89[0]" fromLane="0" toLane="0" via=":62_0_0" dir="s" state="M"/>
    <connection from="m90" to="171" fromLane="0" toLane="0" via=":62_1_0" dir="r" state="m"/>
    <connection from="m90" to="m91" fromLane="0" toLane="0" via=":62_2_0" dir="T" state="m"/>
    <connection from="m91" to="88" fromLane="0" toLane="0" via=":61_3_0" dir="s" state="M"/>
    <connection from="m91" to="97" fromLane="0" toLane="0" via=":61_4_0" dir="r" state="m"/>
    <connection from="m91" to="m90" fromLane="0" toLane="0" via=":61_5_0" dir="T" state="m"/>

    <connection from=":0_0" to="3" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":0_0" to="3" fromLane="1" toLane="1" dir="L" state="M"/>
    <connection from=":0_2" to="1b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":0_2" to="1b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_0" to="204a[0]" fromLane="0" toLane="1" via=":1_5_0" dir="r" state="m"/>
    <connection from=":1_5" to="204a[0]" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_0" to="204a[0]" fromLane="1" toLane="2" via=":1_6_0" dir="r" state="m"/>
    <connection from=":1_6" to="204a[0]" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":1_2" to="204a[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_2" to="204a[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1_2" to="204a[0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":10_0" to="12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_0" to="12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":10_0" to="12" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":11_0" to="104" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_0" to="104" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":114-end_0" to="121" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":12_0" to="16" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_1" to="24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_2" to="49" fromLane="0" toLane="0" via=":12_12_0" dir="r" state="m"/>
    <connection from=":12_12" to="49" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_3" to="14" fromLane="0" toLane="0" via=":12_13_0" dir="T" state="m"/>
    <connection from=":12_13" to="14" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":12_4" to="49" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_5" to="14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_6" to="16" fromLane="0" toLane="0" via=":12_14_0" dir="r" state="m"/>
    <connection from=":12_14" to="16" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_7" to="24" fromLane="0" toLane="0" via=":12_15_0" dir="T" state="m"/>
    <connection from=":12_15" to="24" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":12_8" to="24" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":12_9" to="49" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_10" to="14" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":12_11" to="16" fromLane="0" toLane="0" via=":12_16_0" dir="T" state="m"/>
    <connection from=":12_16" to="16" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":13_0" to="33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_1" to="37" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_2" to="50" fromLane="0" toLane="0" via=":13_8_0" dir="r" state="m"/>
    <connection from=":13_8" to="50" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_3" to="15" fromLane="0" toLane="0" via=":13_9_0" dir="T" state="m"/>
    <connection from=":13_9" to="15" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":13_4" to="50" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":13_5" to="15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_6" to="33" fromLane="0" toLane="0" via=":13_10_0" dir="r" state="m"/>
    <connection from=":13_10" to="33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":13_7" to="37" fromLane="0" toLane="0" via=":13_11_0" dir="T" state="m"/>
    <connection from=":13_11" to="37" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":133-begin_0" to="133" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":135-begin_0" to="135" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":137-begin_0" to="137" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":15_0" to="69" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_1" to="17" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":15_2" to="69" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_2" to="69" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":15_4" to="17" fromLane="0" toLane="1" via=":15_8_0" dir="T" state="m"/>
    <connection from=":15_8" to="17" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":15_5" to="17" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":15_5" to="17" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":15_7" to="69" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_0" to="71" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_0" to="71" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":16_0" to="71" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":17_0" to="18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_0" to="18" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":18_0" to="219" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_1" to="19" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_2" to="219" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_3" to="19" fromLane="0" toLane="0" via=":18_8_0" dir="T" state="m"/>
    <connection from=":18_8" to="19" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":18_4" to="19" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":18_5" to="219" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":18_6" to="19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_7" to="219" fromLane="0" toLane="0" via=":18_9_0" dir="T" state="m"/>
    <connection from=":18_9" to="219" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":19_0" to="20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_1" to="22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_2" to="103" fromLane="0" toLane="1" via=":19_9_0" dir="T" state="m"/>
    <connection from=":19_9" to="103" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":19_3" to="103" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_4" to="20" fromLane="0" toLane="0" via=":19_10_0" dir="r" state="m"/>
    <connection from=":19_10" to="20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":19_5" to="22" fromLane="0" toLane="0" via=":19_11_0" dir="T" state="m"/>
    <connection from=":19_11" to="22" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":19_6" to="22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":19_7" to="103" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":19_8" to="20" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1b_0" to="203[1]b" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1b_1" to="1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1b_1" to="1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1b_3" to="203[1]b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1b_3" to="203[1]b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1b_3" to="203[1]b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":1b_6" to="1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1c_0" to="4c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1c_1" to="201c" fromLane="0" toLane="1" via=":1c_7_0" dir="r" state="m"/>
    <connection from=":1c_7" to="201c" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1c_1" to="201c" fromLane="1" toLane="2" via=":1c_8_0" dir="r" state="m"/>
    <connection from=":1c_8" to="201c" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":1c_3" to="4c" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1c_4" to="201c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1c_4" to="201c" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1c_4" to="201c" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":2_0" to="2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_0" to="2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_0" to="2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":204c_0" to="204b[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":204c_0" to="204b[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":204c_0" to="204b[0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":204c_3" to="124" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":204c_3" to="124" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":20a_0" to="77[1][1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20a_1" to="77ab" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20a_1" to="77ab" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20b_0" to="77bc" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20b_0" to="77bc" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":20b_2" to="77bc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20b_2" to="77bc" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":20c_0" to="21a" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":20c_1" to="77cd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20c_1" to="77cd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":21_0" to="59" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_0" to="59" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":21m_0" to="21b" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":21m_1" to="21b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_0" to="74" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23_1" to="68" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_2" to="26" fromLane="0" toLane="0" via=":23_12_0" dir="r" state="m"/>
    <connection from=":23_12" to="26" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_3" to="80" fromLane="0" toLane="0" via=":23_13_0" dir="T" state="m"/>
    <connection from=":23_13" to="80" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":23_4" to="80" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23_5" to="74" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_6" to="68" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":23_7" to="26" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":23_8" to="26" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":23_9" to="80" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_10" to="74" fromLane="0" toLane="0" via=":23_14_0" dir="r" state="m"/>
    <connection from=":23_14" to="74" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":23_11" to="68" fromLane="0" toLane="1" via=":23_15_0" dir="T" state="m"/>
    <connection from=":23_15" to="68" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":24_0" to="28" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_1" to="48" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25_0" to="30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":25_1" to="32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":25-begin_0" to="25" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":26_0" to="134b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_1" to="166" fromLane="0" toLane="0" via=":26_10_0" dir="r" state="m"/>
    <connection from=":26_10" to="166" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26_2" to="31" fromLane="0" toLane="2" via=":26_11_0" dir="T" state="m"/>
    <connection from=":26_11" to="31" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":26_3" to="31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26_4" to="134b" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26_5" to="166" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":26_6" to="166" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26_7" to="31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26_7" to="31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26_9" to="134b" fromLane="0" toLane="0" via=":26_12_0" dir="T" state="m"/>
    <connection from=":26_12" to="134b" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":27_0" to="113" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_1" to="134" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_2" to="201" fromLane="0" toLane="2" via=":27_22_0" dir="r" state="m"/>
    <connection from=":27_22" to="201" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":27_3" to="115" fromLane="0" toLane="0" via=":27_23_0" dir="T" state="m"/>
    <connection from=":27_23" to="115" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":27_4" to="115" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_5" to="113" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_5" to="113" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":27_5" to="113" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":27_8" to="134" fromLane="0" toLane="0" via=":27_24_0" dir="r" state="m"/>
    <connection from=":27_24" to="134" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":27_9" to="201" fromLane="0" toLane="2" via=":27_25_0" dir="T" state="m"/>
    <connection from=":27_25" to="201" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":27_10" to="201" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_11" to="115" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_12" to="201" fromLane="0" toLane="1" via=":27_26_0" dir="l" state="m"/>
    <connection from=":27_26" to="201" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":27_13" to="113" fromLane="0" toLane="1" via=":27_27_0" dir="r" state="m"/>
    <connection from=":27_27" to="113" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":27_13" to="113" fromLane="1" toLane="2" via=":27_28_0" dir="r" state="m"/>
    <connection from=":27_28" to="113" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":27_15" to="134" fromLane="0" toLane="0" via=":27_29_0" dir="T" state="m"/>
    <connection from=":27_29" to="134" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":27_16" to="134" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":27_17" to="201" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_17" to="201" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":27_17" to="201" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":27_20" to="115" fromLane="0" toLane="0" via=":27_30_0" dir="r" state="m"/>
    <connection from=":27_30" to="115" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":27_21" to="113" fromLane="0" toLane="2" via=":27_31_0" dir="T" state="m"/>
    <connection from=":27_31" to="113" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":28_0" to="40" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":28_1" to="35" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":28_2" to="40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28_3" to="35" fromLane="0" toLane="0" via=":28_6_0" dir="T" state="m"/>
    <connection from=":28_6" to="35" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":28_4" to="35" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28_5" to="40" fromLane="0" toLane="0" via=":28_7_0" dir="T" state="m"/>
    <connection from=":28_7" to="40" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":29_0" to="34" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":29_0" to="34" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":29_0" to="34" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":3_0" to="202" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3_1" to="4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_2" to="202" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_2" to="202" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_2" to="202" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":3_5" to="4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":30_0" to="36" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":30_1" to="38" fromLane="0" toLane="0" via=":30_8_0" dir="r" state="m"/>
    <connection from=":30_8" to="38" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":30_2" to="36" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_3" to="38" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":30_4" to="38" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":30_5" to="36" fromLane="0" toLane="0" via=":30_9_0" dir="r" state="m"/>
    <connection from=":30_9" to="36" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":30_6" to="38" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":30_7" to="36" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":31_0" to="93" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":31_1" to="41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_2" to="153" fromLane="0" toLane="0" via=":31_8_0" dir="r" state="m"/>
    <connection from=":31_8" to="153" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_3" to="39" fromLane="0" toLane="0" via=":31_9_0" dir="T" state="m"/>
    <connection from=":31_9" to="39" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":31_4" to="153" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":31_5" to="39" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_6" to="93" fromLane="0" toLane="0" via=":31_10_0" dir="r" state="m"/>
    <connection from=":31_10" to="93" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":31_7" to="41" fromLane="0" toLane="0" via=":31_11_0" dir="T" state="m"/>
    <connection from=":31_11" to="41" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":32_0" to="160" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32_1" to="42" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32_2" to="160" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32_3" to="42" fromLane="0" toLane="0" via=":32_8_0" dir="T" state="m"/>
    <connection from=":32_8" to="42" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":32_4" to="42" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":32_5" to="160" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":32_6" to="42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":32_7" to="160" fromLane="0" toLane="0" via=":32_9_0" dir="T" state="m"/>
    <connection from=":32_9" to="160" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":33_0" to="43[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":33_0" to="43[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":33_0" to="43[0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":34_0" to="209" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":34_1" to="43[1]" fromLane="0" toLane="1" via=":34_14_0" dir="r" state="m"/>
    <connection from=":34_14" to="43[1]" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34_1" to="43[1]" fromLane="1" toLane="2" via=":34_15_0" dir="r" state="m"/>
    <connection from=":34_15" to="43[1]" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":34_3" to="118" fromLane="0" toLane="0" via=":34_16_0" dir="T" state="m"/>
    <connection from=":34_16" to="118" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":34_4" to="118" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":34_5" to="209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_5" to="209" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":34_5" to="209" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":34_8" to="43[1]" fromLane="0" toLane="2" via=":34_17_0" dir="T" state="m"/>
    <connection from=":34_17" to="43[1]" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":34_9" to="43[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34_9" to="43[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":34_9" to="43[1]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":34_12" to="118" fromLane="0" toLane="0" via=":34_18_0" dir="r" state="m"/>
    <connection from=":34_18" to="118" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":34_13" to="209" fromLane="0" toLane="2" via=":34_19_0" dir="T" state="m"/>
    <connection from=":34_19" to="209" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":35_0" to="206" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":35_1" to="44" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36_0" to="45" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":37_0" to="46" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":37_0" to="46" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":37_0" to="46" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":38_0" to="51" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":38_1" to="75" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":39_0" to="82" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":39_1" to="53[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39_1" to="53[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":39a_0" to="53cd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39a_0" to="53cd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":39a_2" to="53cd" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":39a_2" to="53cd" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":40_0" to="78[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_1" to="53[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":40_1" to="53[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":40_3" to="53[1][0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":41_0" to="79" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":41_1" to="53[1][1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":41_1" to="53[1][1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":42_0" to="77[1][0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":42_0" to="77[1][0]" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":42_2" to="77[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":42_2" to="77[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":43_0" to="54" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":43_1" to="204[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43_1" to="204[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":43_3" to="54" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43_4" to="204[1][0]" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":44_0" to="204[1][1]" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":44_0" to="204[1][1]" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":44_2" to="125" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":44_3" to="204[1][1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":44_4" to="125" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":44_5" to="204[1][1]" fromLane="0" toLane="1" via=":44_7_0" dir="l" state="m"/>
    <connection from=":44_7" to="204[1][1]" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":44_6" to="125" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":45_0" to="56a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":45_0" to="56a" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":46_0" to="200" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":46_1" to="66" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":46_2" to="197" fromLane="0" toLane="0" via=":46_8_0" dir="r" state="m"/>
    <connection from=":46_8" to="197" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":46_3" to="57[0]" fromLane="0" toLane="0" via=":46_9_0" dir="T" state="m"/>
    <connection from=":46_9" to="57[0]" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":46_4" to="197" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":46_5" to="57[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":46_6" to="200" fromLane="0" toLane="0" via=":46_10_0" dir="r" state="m"/>
    <connection from=":46_10" to="200" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":46_7" to="66" fromLane="0" toLane="0" via=":46_11_0" dir="T" state="m"/>
    <connection from=":46_11" to="66" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":47_0" to="57[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":47_1" to="58[1]" fromLane="0" toLane="0" via=":47_4_0" dir="T" state="m"/>
    <connection from=":47_4" to="58[1]" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":47_2" to="58[1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":47_3" to="57[1]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":48_0" to="58[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":48_1" to="62" fromLane="0" toLane="0" via=":48_6_0" dir="T" state="m"/>
    <connection from=":48_6" to="62" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":48_2" to="62" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":48_3" to="58[0]" fromLane="0" toLane="0" via=":48_7_0" dir="r" state="m"/>
    <connection from=":48_7" to="58[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":48_4" to="62" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":48_5" to="58[0]" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":49_0" to="60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_0" to="61" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":50_1" to="159" fromLane="0" toLane="0" via=":50_6_0" dir="r" state="m"/>
    <connection from=":50_6" to="159" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":50_2" to="61" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":50_3" to="159" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":50_4" to="159" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":50_5" to="61" fromLane="0" toLane="0" via=":50_7_0" dir="T" state="m"/>
    <connection from=":50_7" to="61" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":51_0" to="117" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_1" to="119" fromLane="0" toLane="0" via=":51_12_0" dir="r" state="m"/>
    <connection from=":51_12" to="119" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_2" to="65" fromLane="0" toLane="0" via=":51_13_0" dir="T" state="m"/>
    <connection from=":51_13" to="65" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":51_3" to="65" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":51_4" to="117" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":51_5" to="119" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":51_6" to="119" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":51_7" to="65" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_8" to="117" fromLane="0" toLane="0" via=":51_14_0" dir="T" state="m"/>
    <connection from=":51_14" to="117" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":51_9" to="117" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":51_10" to="119" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":51_11" to="65" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":52_0" to="161" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":52_1" to="161" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":52_1" to="161" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":53_0" to="72[1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":53_1" to="72[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53_1" to="72[1]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":54_0" to="189[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_1" to="77[0]" fromLane="0" toLane="0" via=":54_6_0" dir="T" state="m"/>
    <connection from=":54_6" to="77[0]" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":54_2" to="77[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":54_3" to="189[0]" fromLane="0" toLane="0" via=":54_7_0" dir="T" state="m"/>
    <connection from=":54_7" to="189[0]" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":54_4" to="189[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":54_5" to="77[0]" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":55m_0" to="55b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":55m_0" to="55b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":55m_0" to="55b" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":56_0" to="127" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56_0" to="127" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":56m_0" to="m1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":56m_1" to="56b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":56m_1" to="56b" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":57_0" to="180" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":57_1" to="138" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":57_2" to="83" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":57_3" to="83" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":57_4" to="180" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_5" to="138" fromLane="0" toLane="0" via=":57_9_0" dir="T" state="m"/>
    <connection from=":57_9" to="138" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":57_6" to="138" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":57_7" to="83" fromLane="0" toLane="0" via=":57_10_0" dir="r" state="m"/>
    <connection from=":57_10" to="83" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":57_8" to="180" fromLane="0" toLane="0" via=":57_11_0" dir="T" state="m"/>
    <connection from=":57_11" to="180" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":59_0" to="20001+87[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59_0" to="20001+87[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":6_0" to="9" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_1" to="13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_2" to="9" fromLane="0" toLane="0" via=":6_6_0" dir="r" state="m"/>
    <connection from=":6_6" to="9" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":6_3" to="13" fromLane="0" toLane="0" via=":6_7_0" dir="T" state="m"/>
    <connection from=":6_7" to="13" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":6_4" to="13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":6_5" to="9" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":60_0" to="87[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_0" to="97" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":61_1" to="m90" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_2" to="88" fromLane="0" toLane="0" via=":61_6_0" dir="T" state="m"/>
    <connection from=":61_6" to="88" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":61_3" to="88" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":61_4" to="97" fromLane="0" toLane="0" via=":61_7_0" dir="r" state="m"/>
    <connection from=":61_7" to="97" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":61_5" to="m90" fromLane="0" toLane="0" via=":61_8_0" dir="T" state="m"/>
    <connection from=":61_8" to="m90" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":62_0" to="89[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_1" to="171" fromLane="0" toLane="0" via=":62_6_0" dir="r" state="m"/>
    <connection from=":62_6" to="171" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":62_2" to="m91" fromLane="0" toLane="0" via=":62_7_0" dir="T" state="m"/>
    <connection from=":62_7" to="m91" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":62_3" to="171" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":62_4" to="m91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62_5" to="89[0]" fromLane="0" toLane="0" via=":62_8_0" dir="T" state="m"/>
    <connection from=":62_8" to="89[0]" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":63_0" to="87[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":63_1" to="187" fromLane="0" toLane="0" via=":63_6_0" dir="r" state="m"/>
    <connection from=":63_6" to="187" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":63_2" to="87[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_3" to="187" fromLane="0" toLane="0" via=":63_7_0" dir="T" state="m"/>
    <connection from=":63_7" to="187" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":63_4" to="187" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63_5" to="87[0]" fromLane="0" toLane="0" via=":63_8_0" dir="T" state="m"/>
    <connection from=":63_8" to="87[0]" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":64_0" to="20002+89[1][0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":64_0" to="20002+89[1][0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":65_0" to="89[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_0" to="91" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_1" to="90" fromLane="0" toLane="0" via=":66_6_0" dir="T" state="m"/>
    <connection from=":66_6" to="90" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":66_2" to="90" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":66_3" to="91" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":66_4" to="90" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":66_5" to="91" fromLane="0" toLane="0" via=":66_7_0" dir="T" state="m"/>
    <connection from=":66_7" to="91" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":68_0" to="173" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":68_1" to="186" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_2" to="92" fromLane="0" toLane="0" via=":68_6_0" dir="T" state="m"/>
    <connection from=":68_6" to="92" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":68_3" to="92" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":68_4" to="173" fromLane="0" toLane="0" via=":68_7_0" dir="r" state="m"/>
    <connection from=":68_7" to="173" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":68_5" to="186" fromLane="0" toLane="0" via=":68_8_0" dir="T" state="m"/>
    <connection from=":68_8" to="186" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":7_0" to="211" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_1" to="10" fromLane="0" toLane="0" via=":7_6_0" dir="T" state="m"/>
    <connection from=":7_6" to="10" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":7_2" to="10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":7_3" to="211" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":7_4" to="10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_5" to="211" fromLane="0" toLane="0" via=":7_7_0" dir="T" state="m"/>
    <connection from=":7_7" to="211" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":70_0" to="109[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_1" to="185" fromLane="0" toLane="0" via=":70_6_0" dir="T" state="m"/>
    <connection from=":70_6" to="185" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":70_2" to="185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70_3" to="109[0]" fromLane="0" toLane="0" via=":70_7_0" dir="T" state="m"/>
    <connection from=":70_7" to="109[0]" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":70_4" to="109[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":70_5" to="185" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":71_0" to="109[1][0]+20003" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":71_0" to="109[1][0]+20003" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":72_0" to="109[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":73_0" to="120" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":73_1" to="116" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":73_2" to="110" fromLane="0" toLane="0" via=":73_9_0" dir="T" state="m"/>
    <connection from=":73_9" to="110" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":73_3" to="110" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":73_4" to="120" fromLane="0" toLane="0" via=":73_10_0" dir="r" state="m"/>
    <connection from=":73_10" to="120" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":73_5" to="116" fromLane="0" toLane="0" via=":73_11_0" dir="T" state="m"/>
    <connection from=":73_11" to="116" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":73_6" to="116" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":73_7" to="110" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":73_8" to="120" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":78_0" to="203[1]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":78_1" to="m2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":78_2" to="114" fromLane="0" toLane="2" via=":78_15_0" dir="T" state="m"/>
    <connection from=":78_15" to="114" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":78_3" to="114" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":78_3" to="114" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":78_5" to="203[1]" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":78_6" to="m2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":78_7" to="114" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":78_7" to="114" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":78_9" to="203[1]" fromLane="0" toLane="1" via=":78_16_0" dir="r" state="m"/>
    <connection from=":78_16" to="203[1]" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":78_10" to="m2" fromLane="0" toLane="0" via=":78_17_0" dir="r" state="m"/>
    <connection from=":78_17" to="m2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":78_11" to="114" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":78_11" to="114" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":78_13" to="203[1]" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":78_14" to="m2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":79_0" to="194" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":79_1" to="122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":79_1" to="122" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":79_1" to="122" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":8_0" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_0" to="11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":8_0" to="11" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":81_0" to="181" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":81_1" to="136" fromLane="0" toLane="0" via=":81_9_0" dir="r" state="m"/>
    <connection from=":81_9" to="136" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":81_2" to="179" fromLane="0" toLane="0" via=":81_10_0" dir="T" state="m"/>
    <connection from=":81_10" to="179" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":81_3" to="179" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":81_4" to="181" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":81_5" to="136" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":81_6" to="136" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":81_7" to="179" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":81_8" to="181" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":82_0" to="188" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_1" to="191" fromLane="0" toLane="0" via=":82_6_0" dir="r" state="m"/>
    <connection from=":82_6" to="191" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":82_2" to="190" fromLane="0" toLane="0" via=":82_7_0" dir="T" state="m"/>
    <connection from=":82_7" to="190" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":82_3" to="191" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":82_4" to="190" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":82_5" to="188" fromLane="0" toLane="0" via=":82_8_0" dir="T" state="m"/>
    <connection from=":82_8" to="188" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":84_0" to="189[1][0]+20000" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":84_0" to="189[1][0]+20000" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":85_0" to="189[1][1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_0" to="218" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":86_1" to="220" fromLane="0" toLane="0" via=":86_4_0" dir="T" state="m"/>
    <connection from=":86_4" to="220" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":86_2" to="220" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":86_3" to="218" fromLane="0" toLane="0" via=":86_5_0" dir="r" state="m"/>
    <connection from=":86_5" to="218" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":87_0" to="224[1]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":87_1" to="222" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_0" to="72[0]" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_1" to="84" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_2" to="86" fromLane="0" toLane="2" via=":9_21_0" dir="r" state="m"/>
    <connection from=":9_21" to="86" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":9_3" to="67" fromLane="0" toLane="1" via=":9_22_0" dir="T" state="m"/>
    <connection from=":9_22" to="67" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":9_4" to="67" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_5" to="72[0]" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_5" to="72[0]" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_5" to="72[0]" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":9_8" to="84" fromLane="0" toLane="0" via=":9_23_0" dir="r" state="m"/>
    <connection from=":9_23" to="84" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":9_9" to="86" fromLane="0" toLane="2" via=":9_24_0" dir="T" state="m"/>
    <connection from=":9_24" to="86" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":9_10" to="86" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_11" to="67" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_11" to="67" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_13" to="72[0]" fromLane="0" toLane="2" via=":9_25_0" dir="r" state="m"/>
    <connection from=":9_25" to="72[0]" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":9_14" to="84" fromLane="0" toLane="0" via=":9_26_0" dir="T" state="m"/>
    <connection from=":9_26" to="84" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":9_15" to="84" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":9_16" to="86" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_16" to="86" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":9_16" to="86" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":9_19" to="67" fromLane="0" toLane="1" via=":9_27_0" dir="r" state="m"/>
    <connection from=":9_27" to="67" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":9_20" to="72[0]" fromLane="0" toLane="2" via=":9_28_0" dir="T" state="m"/>
    <connection from=":9_28" to="72[0]" fromLane="0" toLane="2" dir="T" state="M"/>

    <roundabout nodes="20a 20b 20c 39 39a 40 41 42" edges="53[0] 53[1][0] 53[1][1][0] 53cd 77[1][0] 77ab 77bc 77cd"/>

</net>
