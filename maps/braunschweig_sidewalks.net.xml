<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604099.60,-5792153.74" convBoundary="0.00,0.00,1593.78,2141.25" origBoundary="10.525796,52.269679,10.549189,52.288860" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":1192507866_0" function="internal">
        <lane id=":1192507866_0_0" index="0" allow="delivery" speed="5.56" length="0.30" shape="526.39,788.36 526.36,788.44 526.34,788.50 526.33,788.56 526.32,788.65"/>
    </edge>
    <edge id=":1192507866_1" function="internal">
        <lane id=":1192507866_1_0" index="0" allow="delivery" speed="5.56" length="1.44" shape="526.39,788.36 525.24,789.23"/>
    </edge>
    <edge id=":1192507866_4" function="internal">
        <lane id=":1192507866_4_0" index="0" allow="delivery" speed="5.56" length="3.23" shape="525.24,789.23 524.35,789.34 523.73,788.70 523.37,787.31"/>
    </edge>
    <edge id=":1192507866_2" function="internal">
        <lane id=":1192507866_2_0" index="0" allow="delivery" speed="5.56" length="0.91" shape="523.15,788.19 523.19,787.92 523.23,787.74 523.28,787.56 523.37,787.31"/>
    </edge>
    <edge id=":1192507866_3" function="internal">
        <lane id=":1192507866_3_0" index="0" allow="delivery" speed="5.56" length="2.34" shape="523.15,788.19 524.12,787.12 524.97,786.84"/>
    </edge>
    <edge id=":1192507866_5" function="internal">
        <lane id=":1192507866_5_0" index="0" allow="delivery" speed="5.56" length="2.34" shape="524.97,786.84 525.70,787.35 526.32,788.65"/>
    </edge>
    <edge id=":1356130726_0" function="internal">
        <lane id=":1356130726_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="653.16,490.88 652.07,489.95 651.76,489.10 652.25,488.36 653.54,487.70"/>
    </edge>
    <edge id=":1356130728_0" function="internal">
        <lane id=":1356130728_0_0" index="0" allow="delivery" speed="9.72" length="6.72" shape="590.17,615.44 590.30,617.71 590.81,619.37 591.71,620.41 592.98,620.82"/>
    </edge>
    <edge id=":1356130728_1" function="internal">
        <lane id=":1356130728_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="590.17,615.44 589.35,616.62 588.54,617.00 587.75,616.58 586.97,615.36"/>
    </edge>
    <edge id=":1356130728_2" function="internal">
        <lane id=":1356130728_2_0" index="0" allow="delivery" speed="9.72" length="6.69" shape="583.76,620.39 585.12,620.10 586.11,619.17 586.73,617.59 586.97,615.36"/>
    </edge>
    <edge id=":1356130728_3" function="internal">
        <lane id=":1356130728_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.15" shape="583.76,620.39 592.98,620.82"/>
        <lane id=":1356130728_3_1" index="1" disallow="pedestrian" speed="13.89" length="9.15" shape="583.68,623.59 592.75,624.01"/>
    </edge>
    <edge id=":1356130740_0" function="internal">
        <lane id=":1356130740_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.42" shape="664.42,485.93 662.74,495.20"/>
    </edge>
    <edge id=":1356130740_1" function="internal">
        <lane id=":1356130740_1_0" index="0" disallow="all" speed="8.33" length="7.88" shape="664.42,485.93 663.74,488.58 662.79,490.42 661.58,491.45 660.11,491.68"/>
    </edge>
    <edge id=":1356130740_2" function="internal">
        <lane id=":1356130740_2_0" index="0" disallow="all" speed="8.33" length="7.96" shape="660.46,488.50 661.88,489.06 662.74,490.36 663.03,492.41 662.74,495.20"/>
    </edge>
    <edge id=":1356130740_3" function="internal">
        <lane id=":1356130740_3_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="660.46,488.50 661.56,489.43 661.88,490.26 661.39,491.02 660.11,491.68"/>
    </edge>
    <edge id=":1356130749_0" function="internal">
        <lane id=":1356130749_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="590.71,579.41 591.57,578.25 592.39,577.89 593.17,578.33 593.91,579.57"/>
    </edge>
    <edge id=":1356130757_0" function="internal">
        <lane id=":1356130757_0_0" index="0" disallow="all" speed="8.33" length="6.74" shape="546.00,571.87 545.64,570.49 544.66,569.55 543.04,569.02 540.79,568.93"/>
    </edge>
    <edge id=":1356130757_1" function="internal">
        <lane id=":1356130757_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.44" shape="546.00,571.87 545.72,562.44"/>
    </edge>
    <edge id=":1356130757_2" function="internal">
        <lane id=":1356130757_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="546.00,571.87 546.77,570.65"/>
    </edge>
    <edge id=":1356130757_9" function="internal">
        <lane id=":1356130757_9_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="546.77,570.65 547.56,570.23 548.37,570.61 549.20,571.79"/>
    </edge>
    <edge id=":1356130757_3" function="internal">
        <lane id=":1356130757_3_0" index="0" disallow="pedestrian" speed="8.33" length="9.47" shape="548.92,562.33 549.20,571.79"/>
    </edge>
    <edge id=":1356130757_4" function="internal">
        <lane id=":1356130757_4_0" index="0" disallow="all" speed="8.33" length="2.96" shape="548.92,562.33 548.49,565.07 548.39,565.21"/>
    </edge>
    <edge id=":1356130757_5" function="internal">
        <lane id=":1356130757_5_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="548.92,562.33 548.16,563.55"/>
    </edge>
    <edge id=":1356130757_10" function="internal">
        <lane id=":1356130757_10_0" index="0" disallow="all" speed="8.33" length="8.88" shape="548.39,565.21 546.99,567.09 544.43,568.37 540.79,568.93"/>
    </edge>
    <edge id=":1356130757_11" function="internal">
        <lane id=":1356130757_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="548.16,563.55 547.38,563.98 546.56,563.61 545.72,562.44"/>
    </edge>
    <edge id=":1356130757_6" function="internal">
        <lane id=":1356130757_6_0" index="0" disallow="all" speed="8.33" length="6.76" shape="540.64,565.73 542.91,565.44 544.51,564.79 545.44,563.79 545.72,562.44"/>
    </edge>
    <edge id=":1356130757_7" function="internal">
        <lane id=":1356130757_7_0" index="0" disallow="all" speed="8.33" length="11.95" shape="540.64,565.73 544.33,565.97 546.98,567.05 548.60,569.00 549.20,571.79"/>
    </edge>
    <edge id=":1356130757_8" function="internal">
        <lane id=":1356130757_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="540.64,565.73 541.88,566.47 542.32,567.26 541.95,568.07 540.79,568.93"/>
    </edge>
    <edge id=":1356130762_0" function="internal">
        <lane id=":1356130762_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="529.49,569.53 528.25,568.80 527.80,568.02 528.16,567.20 529.31,566.33"/>
    </edge>
    <edge id=":1356130767_0" function="internal">
        <lane id=":1356130767_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="650.75,563.76 649.85,562.63 649.70,561.75 650.32,561.11 651.71,560.70"/>
    </edge>
    <edge id=":1356130769_0" function="internal">
        <lane id=":1356130769_0_0" index="0" allow="delivery" speed="9.72" length="6.85" shape="682.40,570.31 684.68,570.83 686.46,570.81 687.72,570.23 688.47,569.10"/>
    </edge>
    <edge id=":1356130769_1" function="internal">
        <lane id=":1356130769_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="682.40,570.31 683.31,571.44 683.45,572.32 682.83,572.96 681.44,573.37"/>
    </edge>
    <edge id=":1356130769_2" function="internal">
        <lane id=":1356130769_2_0" index="0" allow="delivery" speed="9.72" length="6.80" shape="685.26,577.99 685.45,576.55 684.87,575.30 683.54,574.24 681.44,573.37"/>
    </edge>
    <edge id=":1356130769_3" function="internal">
        <lane id=":1356130769_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.47" shape="685.26,577.99 688.47,569.10"/>
        <lane id=":1356130769_3_1" index="1" disallow="pedestrian" speed="13.89" length="9.47" shape="688.26,579.09 691.48,570.17"/>
    </edge>
    <edge id=":1356135510_0" function="internal">
        <lane id=":1356135510_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="482.34,787.45 483.34,786.41 484.20,786.15 484.92,786.69 485.50,788.01"/>
    </edge>
    <edge id=":1356135514_0" function="internal">
        <lane id=":1356135514_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="494.87,848.23 485.59,846.73"/>
    </edge>
    <edge id=":1356135514_1" function="internal">
        <lane id=":1356135514_1_0" index="0" disallow="all" speed="8.33" length="3.00" shape="494.87,848.23 492.18,847.26 492.08,847.15"/>
    </edge>
    <edge id=":1356135514_2" function="internal">
        <lane id=":1356135514_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="494.87,848.23 493.81,847.25"/>
    </edge>
    <edge id=":1356135514_9" function="internal">
        <lane id=":1356135514_9_0" index="0" disallow="all" speed="8.33" length="8.94" shape="492.08,847.15 490.48,845.39 489.76,842.62 490.02,838.94"/>
    </edge>
    <edge id=":1356135514_10" function="internal">
        <lane id=":1356135514_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="493.81,847.25 493.55,846.39 494.07,845.67 495.38,845.07"/>
    </edge>
    <edge id=":1356135514_3" function="internal">
        <lane id=":1356135514_3_0" index="0" disallow="all" speed="8.33" length="6.74" shape="493.17,839.51 492.96,841.75 493.26,843.43 494.07,844.53 495.38,845.07"/>
    </edge>
    <edge id=":1356135514_4" function="internal">
        <lane id=":1356135514_4_0" index="0" disallow="all" speed="8.33" length="11.81" shape="493.17,839.51 492.14,843.04 490.53,845.41 488.35,846.64 485.59,846.73"/>
    </edge>
    <edge id=":1356135514_5" function="internal">
        <lane id=":1356135514_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="493.17,839.51 492.17,840.55 491.31,840.80 490.59,840.26 490.02,838.94"/>
    </edge>
    <edge id=":1356135514_6" function="internal">
        <lane id=":1356135514_6_0" index="0" disallow="all" speed="8.33" length="6.76" shape="486.10,843.57 487.47,843.46 488.58,842.65 489.43,841.14 490.02,838.94"/>
    </edge>
    <edge id=":1356135514_7" function="internal">
        <lane id=":1356135514_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="486.10,843.57 495.38,845.07"/>
    </edge>
    <edge id=":1356135514_8" function="internal">
        <lane id=":1356135514_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="486.10,843.57 487.16,844.55"/>
    </edge>
    <edge id=":1356135514_11" function="internal">
        <lane id=":1356135514_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="487.16,844.55 487.43,845.40 486.90,846.13 485.59,846.73"/>
    </edge>
    <edge id=":1356135515_0" function="internal">
        <lane id=":1356135515_0_0" index="0" allow="delivery" speed="5.56" length="9.40" shape="520.28,829.93 518.92,839.22"/>
    </edge>
    <edge id=":1356135515_1" function="internal">
        <lane id=":1356135515_1_0" index="0" allow="delivery" speed="5.56" length="10.16" shape="520.28,829.93 519.49,832.59 518.04,834.36 515.92,835.25 513.13,835.25"/>
    </edge>
    <edge id=":1356135515_2" function="internal">
        <lane id=":1356135515_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="520.28,829.93 519.32,831.00 518.47,831.28 517.73,830.77 517.12,829.46"/>
    </edge>
    <edge id=":1356135515_3" function="internal">
        <lane id=":1356135515_3_0" index="0" allow="delivery" speed="5.56" length="5.02" shape="513.58,832.09 514.96,832.09 516.01,831.65 516.73,830.77 517.12,829.46"/>
    </edge>
    <edge id=":1356135515_4" function="internal">
        <lane id=":1356135515_4_0" index="0" allow="delivery" speed="5.56" length="10.18" shape="513.58,832.09 516.26,832.86 518.04,834.31 518.93,836.43 518.92,839.22"/>
    </edge>
    <edge id=":1356135515_5" function="internal">
        <lane id=":1356135515_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="513.58,832.09 514.65,833.05 514.94,833.89 514.43,834.63 513.13,835.25"/>
    </edge>
    <edge id=":1356135515_6" function="internal">
        <lane id=":1356135515_6_0" index="0" allow="delivery" speed="5.56" length="5.00" shape="515.76,838.76 515.76,837.39 515.32,836.35 514.45,835.64 513.13,835.25"/>
    </edge>
    <edge id=":1356135515_7" function="internal">
        <lane id=":1356135515_7_0" index="0" allow="delivery" speed="5.56" length="9.40" shape="515.76,838.76 517.12,829.46"/>
    </edge>
    <edge id=":1356135515_8" function="internal">
        <lane id=":1356135515_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="515.76,838.76 516.72,837.69 517.57,837.41 518.31,837.92 518.92,839.22"/>
    </edge>
    <edge id=":1356135516_0" function="internal">
        <lane id=":1356135516_0_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="497.54,833.05 488.22,831.73"/>
    </edge>
    <edge id=":1356135516_1" function="internal">
        <lane id=":1356135516_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="497.54,833.05 496.47,832.09 496.18,831.24 496.69,830.50 497.99,829.88"/>
    </edge>
    <edge id=":1356135516_2" function="internal">
        <lane id=":1356135516_2_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="488.67,828.56 497.99,829.88"/>
    </edge>
    <edge id=":1356135516_3" function="internal">
        <lane id=":1356135516_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="488.67,828.56 489.75,829.52 490.03,830.37 489.52,831.10 488.22,831.73"/>
    </edge>
    <edge id=":1356135516_4" function="internal">
        <lane id=":1356135516_4_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="490.75,835.31 491.78,834.30 492.64,834.06 493.35,834.62 493.89,835.95"/>
    </edge>
    <edge id=":1367507446_0" function="internal">
        <lane id=":1367507446_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="588.24,674.17 589.47,674.92 589.90,675.71 589.53,676.52 588.36,677.37"/>
    </edge>
    <edge id=":1367507447_0" function="internal">
        <lane id=":1367507447_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="549.28,681.97 548.91,672.57"/>
    </edge>
    <edge id=":1367507447_1" function="internal">
        <lane id=":1367507447_1_0" index="0" allow="delivery" speed="6.95" length="2.97" shape="549.28,681.97 549.69,679.19 549.78,679.06"/>
    </edge>
    <edge id=":1367507447_2" function="internal">
        <lane id=":1367507447_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="549.28,681.97 550.03,680.74"/>
    </edge>
    <edge id=":1367507447_9" function="internal">
        <lane id=":1367507447_9_0" index="0" allow="delivery" speed="6.95" length="8.86" shape="549.78,679.06 551.17,677.16 553.71,675.88 557.33,675.35"/>
    </edge>
    <edge id=":1367507447_10" function="internal">
        <lane id=":1367507447_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="550.03,680.74 550.81,680.31 551.63,680.67 552.47,681.84"/>
    </edge>
    <edge id=":1367507447_3" function="internal">
        <lane id=":1367507447_3_0" index="0" allow="delivery" speed="6.95" length="6.69" shape="557.45,678.54 555.23,678.82 553.66,679.47 552.74,680.47 552.47,681.84"/>
    </edge>
    <edge id=":1367507447_4" function="internal">
        <lane id=":1367507447_4_0" index="0" allow="delivery" speed="6.95" length="11.82" shape="557.45,678.54 553.81,678.29 551.17,677.21 549.53,675.30 548.91,672.57"/>
    </edge>
    <edge id=":1367507447_5" function="internal">
        <lane id=":1367507447_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="557.45,678.54 556.22,677.79 555.79,677.01 556.16,676.19 557.33,675.35"/>
    </edge>
    <edge id=":1367507447_6" function="internal">
        <lane id=":1367507447_6_0" index="0" allow="delivery" speed="6.95" length="6.70" shape="552.10,672.45 552.48,673.79 553.47,674.72 555.09,675.24 557.33,675.35"/>
    </edge>
    <edge id=":1367507447_7" function="internal">
        <lane id=":1367507447_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="552.10,672.45 552.47,681.84"/>
    </edge>
    <edge id=":1367507447_8" function="internal">
        <lane id=":1367507447_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="552.10,672.45 551.35,673.68"/>
    </edge>
    <edge id=":1367507447_11" function="internal">
        <lane id=":1367507447_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="551.35,673.68 550.57,674.11 549.75,673.74 548.91,672.57"/>
    </edge>
    <edge id=":1424270250_0" function="internal">
        <lane id=":1424270250_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.55" shape="797.39,928.70 794.29,937.73"/>
    </edge>
    <edge id=":1424270250_1" function="internal">
        <lane id=":1424270250_1_0" index="0" disallow="all" speed="11.11" length="2.95" shape="797.39,928.70 796.04,931.10 795.88,931.21"/>
    </edge>
    <edge id=":1424270250_2" function="internal">
        <lane id=":1424270250_2_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="797.39,928.70 796.25,929.59"/>
    </edge>
    <edge id=":1424270250_9" function="internal">
        <lane id=":1424270250_9_0" index="0" disallow="all" speed="11.11" length="8.92" shape="795.88,931.21 793.93,932.46 791.05,932.79 787.41,932.08"/>
    </edge>
    <edge id=":1424270250_10" function="internal">
        <lane id=":1424270250_10_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="796.25,929.59 795.37,929.72 794.73,929.09 794.35,927.70"/>
    </edge>
    <edge id=":1424270250_3" function="internal">
        <lane id=":1424270250_3_0" index="0" disallow="all" speed="11.11" length="6.83" shape="788.35,929.02 790.62,929.52 792.37,929.46 793.62,928.85 794.35,927.70"/>
    </edge>
    <edge id=":1424270250_4" function="internal">
        <lane id=":1424270250_4_0" index="0" disallow="all" speed="11.11" length="12.09" shape="788.35,929.02 791.78,930.50 793.91,932.44 794.75,934.85 794.29,937.73"/>
    </edge>
    <edge id=":1424270250_5" function="internal">
        <lane id=":1424270250_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="788.35,929.02 789.26,930.14 789.41,931.02 788.80,931.67 787.41,932.08"/>
    </edge>
    <edge id=":1424270250_6" function="internal">
        <lane id=":1424270250_6_0" index="0" disallow="all" speed="11.11" length="6.79" shape="791.27,936.67 791.44,935.23 790.85,933.98 789.51,932.93 787.41,932.08"/>
    </edge>
    <edge id=":1424270250_7" function="internal">
        <lane id=":1424270250_7_0" index="0" disallow="pedestrian" speed="13.89" length="9.48" shape="791.27,936.67 794.35,927.70"/>
    </edge>
    <edge id=":1424270250_8" function="internal">
        <lane id=":1424270250_8_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="791.27,936.67 792.43,935.80"/>
    </edge>
    <edge id=":1424270250_11" function="internal">
        <lane id=":1424270250_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="792.43,935.80 793.32,935.69 793.94,936.34 794.29,937.73"/>
    </edge>
    <edge id=":1424270251_0" function="internal">
        <lane id=":1424270251_0_0" index="0" allow="delivery" speed="5.56" length="13.50" shape="728.31,920.61 720.91,909.31"/>
    </edge>
    <edge id=":1424270251_1" function="internal">
        <lane id=":1424270251_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="728.31,920.61 728.29,919.16 728.73,918.38 729.62,918.26 730.95,918.81"/>
    </edge>
    <edge id=":1424270251_2" function="internal">
        <lane id=":1424270251_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="733.33,915.57 732.42,914.46 732.27,913.58 732.89,912.93 734.27,912.51"/>
    </edge>
    <edge id=":1424270251_3" function="internal">
        <lane id=":1424270251_3_0" index="0" allow="delivery" speed="5.56" length="13.23" shape="723.70,907.74 730.95,918.81"/>
    </edge>
    <edge id=":1424270251_4" function="internal">
        <lane id=":1424270251_4_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="723.70,907.74 723.59,909.18 723.09,909.92 722.20,909.96 720.91,909.31"/>
    </edge>
    <edge id=":1424274807_0" function="internal">
        <lane id=":1424274807_0_0" index="0" allow="delivery" speed="9.72" length="5.59" shape="849.81,786.44 847.66,785.78 846.06,785.50 845.02,785.60 844.53,786.06"/>
    </edge>
    <edge id=":1424274807_1" function="internal">
        <lane id=":1424274807_1_0" index="0" allow="delivery" speed="9.72" length="11.80" shape="849.81,786.44 846.48,784.88 844.38,782.93 843.49,780.58 843.83,777.85"/>
    </edge>
    <edge id=":1424274807_2" function="internal">
        <lane id=":1424274807_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="849.81,786.44 848.94,785.29 848.82,784.40 849.46,783.78 850.86,783.41"/>
    </edge>
    <edge id=":1424274807_3" function="internal">
        <lane id=":1424274807_3_0" index="0" allow="delivery" speed="9.72" length="6.76" shape="846.87,778.83 846.77,780.20 847.40,781.42 848.76,782.49 850.86,783.41"/>
    </edge>
    <edge id=":1424274807_4" function="internal">
        <lane id=":1424274807_4_0" index="0" disallow="pedestrian" speed="13.89" length="7.60" shape="846.87,778.83 844.53,786.06"/>
    </edge>
    <edge id=":1424274807_5" function="internal">
        <lane id=":1424274807_5_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="846.87,778.83 845.74,779.73"/>
    </edge>
    <edge id=":1424274807_9" function="internal">
        <lane id=":1424274807_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="845.74,779.73 844.86,779.86 844.22,779.24 843.83,777.85"/>
    </edge>
    <edge id=":1424274807_6" function="internal">
        <lane id=":1424274807_6_0" index="0" disallow="pedestrian" speed="13.89" length="7.60" shape="841.49,785.08 843.83,777.85"/>
    </edge>
    <edge id=":1424274807_7" function="internal">
        <lane id=":1424274807_7_0" index="0" allow="delivery" speed="9.72" length="2.09" shape="841.49,785.08 842.61,783.32"/>
    </edge>
    <edge id=":1424274807_8" function="internal">
        <lane id=":1424274807_8_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="841.49,785.08 842.62,784.18"/>
    </edge>
    <edge id=":1424274807_10" function="internal">
        <lane id=":1424274807_10_0" index="0" allow="delivery" speed="9.72" length="8.55" shape="842.61,783.32 844.55,782.45 847.29,782.49 850.86,783.41"/>
    </edge>
    <edge id=":1424274807_11" function="internal">
        <lane id=":1424274807_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="842.62,784.18 843.51,784.05 844.14,784.67 844.53,786.06"/>
    </edge>
    <edge id=":1424274808_0" function="internal">
        <lane id=":1424274808_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="889.34,768.29 890.47,767.38 891.35,767.24 892.00,767.87 892.40,769.25"/>
    </edge>
    <edge id=":1476473555_0" function="internal">
        <lane id=":1476473555_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="598.31,826.95 599.50,827.78 599.88,828.58 599.46,829.38 598.25,830.15"/>
    </edge>
    <edge id=":1476473559_0" function="internal">
        <lane id=":1476473559_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.67" shape="568.24,817.67 564.99,808.56"/>
    </edge>
    <edge id=":1476473559_1" function="internal">
        <lane id=":1476473559_1_0" index="0" allow="delivery" speed="6.95" length="3.94" shape="568.24,817.67 567.47,813.81"/>
    </edge>
    <edge id=":1476473559_2" function="internal">
        <lane id=":1476473559_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="568.24,817.67 568.57,816.27"/>
    </edge>
    <edge id=":1476473559_9" function="internal">
        <lane id=":1476473559_9_0" index="0" allow="delivery" speed="6.95" length="10.59" shape="567.47,813.81 568.47,811.10 571.22,809.55 575.75,809.15"/>
    </edge>
    <edge id=":1476473559_10" function="internal">
        <lane id=":1476473559_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="568.57,816.27 569.18,815.61 570.07,815.71 571.24,816.55"/>
    </edge>
    <edge id=":1476473559_3" function="internal">
        <lane id=":1476473559_3_0" index="0" allow="delivery" speed="6.95" length="7.73" shape="575.64,812.34 573.10,812.53 571.52,813.30 570.90,814.64 571.24,816.55"/>
    </edge>
    <edge id=":1476473559_4" function="internal">
        <lane id=":1476473559_4_0" index="0" allow="delivery" speed="6.95" length="11.84" shape="575.64,812.34 571.39,811.99 568.20,811.24 566.06,810.10 564.99,808.56"/>
    </edge>
    <edge id=":1476473559_5" function="internal">
        <lane id=":1476473559_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="575.64,812.34 574.47,811.51 574.09,810.69 574.52,809.91 575.75,809.15"/>
    </edge>
    <edge id=":1476473559_6" function="internal">
        <lane id=":1476473559_6_0" index="0" allow="delivery" speed="6.95" length="8.04" shape="568.04,807.59 568.67,808.18 570.17,808.64 572.53,808.96 575.75,809.15"/>
    </edge>
    <edge id=":1476473559_7" function="internal">
        <lane id=":1476473559_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.52" shape="568.04,807.59 571.24,816.55"/>
    </edge>
    <edge id=":1476473559_8" function="internal">
        <lane id=":1476473559_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="568.04,807.59 567.64,808.98"/>
    </edge>
    <edge id=":1476473559_11" function="internal">
        <lane id=":1476473559_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="567.64,808.98 566.99,809.60 566.11,809.46 564.99,808.56"/>
    </edge>
    <edge id=":1476473561_0" function="internal">
        <lane id=":1476473561_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="599.17,809.91 600.35,810.75 600.72,811.56 600.29,812.35 599.07,813.11"/>
    </edge>
    <edge id=":1476473564_0" function="internal">
        <lane id=":1476473564_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.81" shape="574.65,835.09 571.29,825.88"/>
    </edge>
    <edge id=":1476473564_1" function="internal">
        <lane id=":1476473564_1_0" index="0" allow="delivery" speed="6.95" length="3.87" shape="574.65,835.09 573.93,831.29"/>
    </edge>
    <edge id=":1476473564_2" function="internal">
        <lane id=":1476473564_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="574.65,835.09 574.99,833.69"/>
    </edge>
    <edge id=":1476473564_9" function="internal">
        <lane id=":1476473564_9_0" index="0" allow="delivery" speed="6.95" length="10.50" shape="573.93,831.29 574.94,828.61 577.68,827.04 582.14,826.60"/>
    </edge>
    <edge id=":1476473564_10" function="internal">
        <lane id=":1476473564_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="574.99,833.69 575.61,833.04 576.50,833.15 577.66,834.00"/>
    </edge>
    <edge id=":1476473564_3" function="internal">
        <lane id=":1476473564_3_0" index="0" allow="delivery" speed="6.95" length="7.66" shape="582.07,829.80 579.55,830.01 577.98,830.79 577.35,832.12 577.66,834.00"/>
    </edge>
    <edge id=":1476473564_4" function="internal">
        <lane id=":1476473564_4_0" index="0" allow="delivery" speed="6.95" length="12.02" shape="582.07,829.80 577.87,829.48 574.67,828.72 572.48,827.52 571.29,825.88"/>
    </edge>
    <edge id=":1476473564_5" function="internal">
        <lane id=":1476473564_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="582.07,829.80 580.89,828.97 580.50,828.17 580.92,827.37 582.14,826.60"/>
    </edge>
    <edge id=":1476473564_6" function="internal">
        <lane id=":1476473564_6_0" index="0" allow="delivery" speed="6.95" length="8.29" shape="574.29,824.76 575.01,825.51 576.56,826.06 578.94,826.43 582.14,826.60"/>
    </edge>
    <edge id=":1476473564_7" function="internal">
        <lane id=":1476473564_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.84" shape="574.29,824.76 577.66,834.00"/>
    </edge>
    <edge id=":1476473564_8" function="internal">
        <lane id=":1476473564_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="574.29,824.76 573.95,826.17"/>
    </edge>
    <edge id=":1476473564_11" function="internal">
        <lane id=":1476473564_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="573.95,826.17 573.34,826.82 572.45,826.72 571.29,825.88"/>
    </edge>
    <edge id=":1497216949_0" function="internal">
        <lane id=":1497216949_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="1018.54,459.75 1019.18,461.04 1019.13,461.94 1018.38,462.43 1016.94,462.53"/>
    </edge>
    <edge id=":1497216952_0" function="internal">
        <lane id=":1497216952_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="1010.83,483.86 1011.44,485.17 1011.37,486.06 1010.61,486.54 1009.17,486.60"/>
    </edge>
    <edge id=":1713349266_0" function="internal">
        <lane id=":1713349266_0_0" index="0" allow="rail_urban" speed="27.78" length="0.10" shape="762.09,329.80 762.09,329.80"/>
        <lane id=":1713349266_0_1" index="1" allow="rail_urban" speed="27.78" length="0.10" shape="760.21,332.40 760.21,332.40"/>
    </edge>
    <edge id=":1757034233_0" function="internal">
        <lane id=":1757034233_0_0" index="0" speed="22.22" length="4.67" shape="576.64,1047.42 576.52,1048.86 576.01,1049.59 575.12,1049.63 573.84,1048.96"/>
    </edge>
    <edge id=":1771199559_0" function="internal">
        <lane id=":1771199559_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.27" shape="942.05,476.44 931.12,467.26"/>
    </edge>
    <edge id=":1771199559_1" function="internal">
        <lane id=":1771199559_1_0" index="0" disallow="pedestrian" speed="11.11" length="3.52" shape="942.05,476.44 939.82,473.72"/>
    </edge>
    <edge id=":1771199559_2" function="internal">
        <lane id=":1771199559_2_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="942.05,476.44 941.67,475.05"/>
    </edge>
    <edge id=":1771199559_3" function="internal">
        <lane id=":1771199559_3_0" index="0" allow="rail_urban" speed="20.84" length="3.20" shape="942.05,476.44 944.16,474.03"/>
    </edge>
    <edge id=":1771199559_16" function="internal">
        <lane id=":1771199559_16_0" index="0" disallow="pedestrian" speed="11.11" length="10.87" shape="939.82,473.72 938.91,470.64 939.33,467.20 941.07,463.39"/>
    </edge>
    <edge id=":1771199559_17" function="internal">
        <lane id=":1771199559_17_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="941.67,475.05 941.90,474.18 942.73,473.84 944.16,474.03"/>
    </edge>
    <edge id=":1771199559_4" function="internal">
        <lane id=":1771199559_4_0" index="0" disallow="pedestrian" speed="11.11" length="9.87" shape="943.81,465.04 942.55,467.74 942.18,470.13 942.72,472.23 944.16,474.03"/>
    </edge>
    <edge id=":1771199559_5" function="internal">
        <lane id=":1771199559_5_0" index="0" allow="rail_urban" speed="18.05" length="9.87" shape="943.81,465.04 942.55,467.74 942.18,470.13 942.72,472.23 944.16,474.03"/>
    </edge>
    <edge id=":1771199559_6" function="internal">
        <lane id=":1771199559_6_0" index="0" disallow="pedestrian" speed="11.11" length="15.21" shape="943.81,465.04 941.12,468.33 938.10,469.80 934.77,469.45 931.12,467.26"/>
    </edge>
    <edge id=":1771199559_7" function="internal">
        <lane id=":1771199559_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="943.81,465.04 942.51,465.66 941.61,465.59 941.13,464.83 941.07,463.39"/>
    </edge>
    <edge id=":1771199559_8" function="internal">
        <lane id=":1771199559_8_0" index="0" disallow="pedestrian" speed="11.11" length="9.51" shape="933.13,464.78 935.42,466.14 937.50,466.37 939.38,465.45 941.07,463.39"/>
    </edge>
    <edge id=":1771199559_9" function="internal">
        <lane id=":1771199559_9_0" index="0" disallow="pedestrian" speed="13.89" length="14.39" shape="933.13,464.78 944.16,474.03"/>
    </edge>
    <edge id=":1771199559_10" function="internal">
        <lane id=":1771199559_10_0" index="0" allow="rail_urban" speed="20.84" length="14.79" shape="933.13,464.78 936.15,467.87 937.66,470.53 939.13,473.23 942.05,476.44"/>
    </edge>
    <edge id=":1771199559_11" function="internal">
        <lane id=":1771199559_11_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="933.13,464.78 933.56,466.16 933.37,467.03 932.55,467.40 931.12,467.26"/>
    </edge>
    <edge id=":1771199559_12" function="internal">
        <lane id=":1771199559_12_0" index="0" allow="rail_urban" speed="18.05" length="9.51" shape="933.13,464.78 935.42,466.14 937.50,466.37 939.38,465.45 941.07,463.39"/>
    </edge>
    <edge id=":1771199559_13" function="internal">
        <lane id=":1771199559_13_0" index="0" allow="rail_urban" speed="20.84" length="14.39" shape="933.13,464.78 944.16,474.03"/>
    </edge>
    <edge id=":1771199559_14" function="internal">
        <lane id=":1771199559_14_0" index="0" allow="rail_urban" speed="27.78" length="14.27" shape="931.12,467.26 942.05,476.44"/>
    </edge>
    <edge id=":1771199559_15" function="internal">
        <lane id=":1771199559_15_0" index="0" allow="rail_urban" speed="0.01" length="0.10" shape="931.12,467.26 931.12,467.26"/>
    </edge>
    <edge id=":1778997184_0" function="internal">
        <lane id=":1778997184_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.27" shape="698.96,584.05 698.87,584.34"/>
        <lane id=":1778997184_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.27" shape="695.92,583.07 695.84,583.30"/>
    </edge>
    <edge id=":1778997188_0" function="internal">
        <lane id=":1778997188_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.31" shape="752.51,676.28 752.26,676.19"/>
        <lane id=":1778997188_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.31" shape="753.62,673.28 753.29,673.17"/>
    </edge>
    <edge id=":1835408176_0" function="internal">
        <lane id=":1835408176_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.13" shape="564.92,808.37 562.16,799.67"/>
    </edge>
    <edge id=":1835408176_1" function="internal">
        <lane id=":1835408176_1_0" index="0" disallow="all" speed="8.33" length="3.36" shape="564.92,808.37 564.50,805.04"/>
    </edge>
    <edge id=":1835408176_2" function="internal">
        <lane id=":1835408176_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="564.92,808.37 565.32,806.98"/>
    </edge>
    <edge id=":1835408176_9" function="internal">
        <lane id=":1835408176_9_0" index="0" disallow="all" speed="8.33" length="9.98" shape="564.50,805.04 565.62,802.63 568.29,801.14 572.51,800.57"/>
    </edge>
    <edge id=":1835408176_10" function="internal">
        <lane id=":1835408176_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="565.32,806.98 565.97,806.36 566.85,806.50 567.97,807.40"/>
    </edge>
    <edge id=":1835408176_3" function="internal">
        <lane id=":1835408176_3_0" index="0" disallow="all" speed="8.33" length="7.06" shape="572.58,803.77 570.15,804.04 568.57,804.74 567.85,805.86 567.97,807.40"/>
    </edge>
    <edge id=":1835408176_4" function="internal">
        <lane id=":1835408176_4_0" index="0" disallow="all" speed="8.33" length="11.92" shape="572.58,803.77 568.53,803.59 565.45,802.84 563.33,801.54 562.16,799.67"/>
    </edge>
    <edge id=":1835408176_5" function="internal">
        <lane id=":1835408176_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="572.58,803.77 571.36,802.99 570.95,802.20 571.33,801.39 572.51,800.57"/>
    </edge>
    <edge id=":1835408176_6" function="internal">
        <lane id=":1835408176_6_0" index="0" disallow="all" speed="8.33" length="7.86" shape="565.21,798.70 565.91,799.57 567.36,800.17 569.56,800.51 572.51,800.57"/>
    </edge>
    <edge id=":1835408176_7" function="internal">
        <lane id=":1835408176_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.13" shape="565.21,798.70 567.97,807.40"/>
    </edge>
    <edge id=":1835408176_8" function="internal">
        <lane id=":1835408176_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="565.21,798.70 564.81,800.09"/>
    </edge>
    <edge id=":1835408176_11" function="internal">
        <lane id=":1835408176_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="564.81,800.09 564.17,800.71 563.29,800.57 562.16,799.67"/>
    </edge>
    <edge id=":1881108785_0" function="internal">
        <lane id=":1881108785_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="671.58,340.12 672.93,340.61 673.51,341.29 673.32,342.16 672.34,343.22"/>
    </edge>
    <edge id=":1881838954_0" function="internal">
        <lane id=":1881838954_0_0" index="0" allow="rail_electric" speed="83.33" length="0.28" shape="306.08,936.20 305.80,936.17"/>
    </edge>
    <edge id=":1894312954_0" function="internal">
        <lane id=":1894312954_0_0" index="0" allow="delivery" speed="5.56" length="5.41" shape="360.14,516.06 358.85,510.81"/>
    </edge>
    <edge id=":1894312954_1" function="internal">
        <lane id=":1894312954_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="360.14,516.06 360.66,514.72 361.35,514.15 362.22,514.37 363.27,515.36"/>
    </edge>
    <edge id=":1894312954_2" function="internal">
        <lane id=":1894312954_2_0" index="0" allow="delivery" speed="5.56" length="5.67" shape="361.90,509.85 363.27,515.36"/>
    </edge>
    <edge id=":1894312954_3" function="internal">
        <lane id=":1894312954_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="361.90,509.85 361.50,511.24 360.85,511.86 359.97,511.71 358.85,510.81"/>
    </edge>
    <edge id=":1894312954_4" function="internal">
        <lane id=":1894312954_4_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="355.05,510.27 356.28,511.03 356.71,511.81 356.35,512.62 355.18,513.47"/>
    </edge>
    <edge id=":21613360_0" function="internal">
        <lane id=":21613360_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.29" shape="185.66,633.82 185.36,633.79"/>
        <lane id=":21613360_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.29" shape="185.93,630.63 185.65,630.60"/>
    </edge>
    <edge id=":247378375_0" function="internal">
        <lane id=":247378375_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="551.89,1085.68 551.09,1086.88 550.29,1087.28 549.49,1086.88 548.69,1085.68"/>
    </edge>
    <edge id=":247378385_0" function="internal">
        <lane id=":247378385_0_0" index="0" disallow="pedestrian" speed="15.27" length="8.33" shape="560.25,865.29 559.83,862.33 559.14,860.15 558.18,858.76 556.95,858.15"/>
    </edge>
    <edge id=":247378385_1" function="internal">
        <lane id=":247378385_1_0" index="0" disallow="pedestrian" speed="15.27" length="13.90" shape="560.25,865.29 560.39,861.01 561.68,858.10 564.10,856.56 567.66,856.38"/>
    </edge>
    <edge id=":247378385_2" function="internal">
        <lane id=":247378385_2_0" index="0" speed="22.22" length="4.67" shape="560.25,865.29 560.94,864.03 561.70,863.56 562.54,863.89 563.43,865.02"/>
    </edge>
    <edge id=":247378385_3" function="internal">
        <lane id=":247378385_3_0" index="0" disallow="pedestrian" speed="15.27" length="7.95" shape="567.28,859.56 565.40,859.70 564.14,860.66 563.48,862.43 563.43,865.02"/>
    </edge>
    <edge id=":247378385_4" function="internal">
        <lane id=":247378385_4_0" index="0" disallow="pedestrian" speed="8.33" length="10.42" shape="567.28,859.56 556.95,858.15"/>
    </edge>
    <edge id=":247378385_5" function="internal">
        <lane id=":247378385_5_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="567.28,859.56 566.18,858.62 565.88,857.77 566.38,857.03 567.66,856.38"/>
    </edge>
    <edge id=":247378385_6" function="internal">
        <lane id=":247378385_6_0" index="0" disallow="pedestrian" speed="8.33" length="10.31" shape="557.45,854.99 567.66,856.38"/>
    </edge>
    <edge id=":247378385_7" function="internal">
        <lane id=":247378385_7_0" index="0" disallow="pedestrian" speed="15.27" length="12.56" shape="557.45,854.99 559.77,855.93 561.55,857.91 562.77,860.94 563.43,865.02"/>
    </edge>
    <edge id=":247378385_8" function="internal">
        <lane id=":247378385_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="557.45,854.99 558.51,855.97 558.78,856.82 558.26,857.55 556.95,858.15"/>
    </edge>
    <edge id=":260700116_0" function="internal">
        <lane id=":260700116_0_0" index="0" allow="pedestrian" speed="8.33" length="5.58" shape="640.95,372.61 639.86,373.04 638.93,373.86 638.14,375.07 637.50,376.68"/>
    </edge>
    <edge id=":260700116_1" function="internal">
        <lane id=":260700116_1_0" index="0" allow="pedestrian" speed="8.33" length="14.41" shape="640.95,372.61 637.36,372.85 633.89,372.31 630.43,371.31 626.91,370.19"/>
    </edge>
    <edge id=":260700116_2" function="internal">
        <lane id=":260700116_2_0" index="0" allow="pedestrian" speed="8.33" length="17.08" shape="640.95,372.61 636.01,372.88 632.90,371.36 631.59,368.06 632.11,362.97"/>
    </edge>
    <edge id=":260700116_3" function="internal">
        <lane id=":260700116_3_0" index="0" allow="pedestrian" speed="8.33" length="4.68" shape="640.95,372.61 639.59,372.13 639.01,371.45 639.20,370.57 640.17,369.50"/>
    </edge>
    <edge id=":260700116_4" function="internal">
        <lane id=":260700116_4_0" index="0" allow="pedestrian" speed="8.33" length="12.57" shape="636.02,360.38 635.34,364.87 635.81,367.88 637.42,369.43 640.17,369.50"/>
    </edge>
    <edge id=":260700116_5" function="internal">
        <lane id=":260700116_5_0" index="0" allow="pedestrian" speed="8.33" length="16.48" shape="636.02,360.38 635.97,364.31 636.88,368.56 637.74,372.80 637.50,376.68"/>
    </edge>
    <edge id=":260700116_6" function="internal">
        <lane id=":260700116_6_0" index="0" allow="pedestrian" speed="8.33" length="15.06" shape="636.02,360.38 634.40,365.39 632.34,368.69 629.85,370.29 626.91,370.19"/>
    </edge>
    <edge id=":260700116_7" function="internal">
        <lane id=":260700116_7_0" index="0" allow="pedestrian" speed="8.33" length="6.84" shape="636.02,360.38 636.01,362.49 635.36,363.63 634.06,363.79 632.11,362.97"/>
    </edge>
    <edge id=":260700116_8" function="internal">
        <lane id=":260700116_8_0" index="0" allow="pedestrian" speed="8.33" length="6.77" shape="627.84,367.12 629.25,367.21 630.44,366.55 631.39,365.13 632.11,362.97"/>
    </edge>
    <edge id=":260700116_9" function="internal">
        <lane id=":260700116_9_0" index="0" allow="pedestrian" speed="8.33" length="12.74" shape="627.84,367.12 631.09,368.25 633.96,369.22 636.85,369.75 640.17,369.50"/>
    </edge>
    <edge id=":260700116_10" function="internal">
        <lane id=":260700116_10_0" index="0" allow="pedestrian" speed="8.33" length="15.10" shape="627.84,367.12 632.77,369.03 636.03,371.26 637.61,373.81 637.50,376.68"/>
    </edge>
    <edge id=":260700116_11" function="internal">
        <lane id=":260700116_11_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="627.84,367.12 628.75,368.24 628.90,369.12 628.29,369.77 626.91,370.19"/>
    </edge>
    <edge id=":260700116_12" function="internal">
        <lane id=":260700116_12_0" index="0" allow="pedestrian" speed="8.33" length="10.08" shape="634.45,375.72 634.32,374.26 633.03,372.85 630.55,371.50 626.91,370.19"/>
    </edge>
    <edge id=":260700116_13" function="internal">
        <lane id=":260700116_13_0" index="0" allow="pedestrian" speed="8.33" length="13.20" shape="634.45,375.72 634.55,372.40 633.40,369.38 632.20,366.34 632.11,362.97"/>
    </edge>
    <edge id=":260700116_14" function="internal">
        <lane id=":260700116_14_0" index="0" allow="pedestrian" speed="8.33" length="8.88" shape="634.45,375.72 635.44,373.30 636.72,371.46 638.30,370.19 640.17,369.50"/>
    </edge>
    <edge id=":260700116_15" function="internal">
        <lane id=":260700116_15_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="634.45,375.72 635.57,374.82 636.45,374.67 637.10,375.29 637.50,376.68"/>
    </edge>
    <edge id=":260700545_0" function="internal">
        <lane id=":260700545_0_0" index="0" allow="delivery" speed="5.56" length="6.07" shape="530.60,781.28 529.62,781.90 528.72,782.91 527.91,784.31 527.17,786.10"/>
    </edge>
    <edge id=":260700545_1" function="internal">
        <lane id=":260700545_1_0" index="0" allow="delivery" speed="5.56" length="8.78" shape="530.60,781.28 528.20,782.11 526.42,782.26 524.61,781.89 522.11,781.17"/>
    </edge>
    <edge id=":260700545_2" function="internal">
        <lane id=":260700545_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="530.60,781.28 529.19,781.00 528.51,780.42 528.57,779.53 529.38,778.33"/>
    </edge>
    <edge id=":260700545_3" function="internal">
        <lane id=":260700545_3_0" index="0" allow="delivery" speed="5.56" length="6.64" shape="522.96,778.09 524.85,778.65 526.21,778.99 527.56,778.93 529.38,778.33"/>
    </edge>
    <edge id=":260700545_4" function="internal">
        <lane id=":260700545_4_0" index="0" allow="delivery" speed="5.56" length="10.50" shape="522.96,778.09 525.62,779.24 527.21,780.97 527.73,783.25 527.17,786.10"/>
    </edge>
    <edge id=":260700545_5" function="internal">
        <lane id=":260700545_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="522.96,778.09 523.90,779.17 524.08,780.05 523.48,780.72 522.11,781.17"/>
    </edge>
    <edge id=":260700545_6" function="internal">
        <lane id=":260700545_6_0" index="0" allow="delivery" speed="5.56" length="5.08" shape="524.15,785.05 524.42,783.67 524.17,782.57 523.40,781.73 522.11,781.17"/>
    </edge>
    <edge id=":260700545_7" function="internal">
        <lane id=":260700545_7_0" index="0" allow="delivery" speed="5.56" length="8.76" shape="524.15,785.05 525.17,782.64 526.38,780.71 527.78,779.27 529.38,778.33"/>
    </edge>
    <edge id=":260700545_8" function="internal">
        <lane id=":260700545_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="524.15,785.05 525.30,784.18 526.19,784.07 526.81,784.71 527.17,786.10"/>
    </edge>
    <edge id=":260700546_0" function="internal">
        <lane id=":260700546_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.42" shape="520.06,852.29 510.76,850.80"/>
    </edge>
    <edge id=":260700546_1" function="internal">
        <lane id=":260700546_1_0" index="0" allow="delivery" speed="6.95" length="2.94" shape="520.06,852.29 517.46,851.35 517.34,851.22"/>
    </edge>
    <edge id=":260700546_2" function="internal">
        <lane id=":260700546_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="520.06,852.29 519.00,851.31"/>
    </edge>
    <edge id=":260700546_9" function="internal">
        <lane id=":260700546_9_0" index="0" allow="delivery" speed="6.95" length="8.88" shape="517.34,851.22 515.76,849.50 514.99,846.74 515.13,843.07"/>
    </edge>
    <edge id=":260700546_10" function="internal">
        <lane id=":260700546_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="519.00,851.31 518.74,850.46 519.26,849.73 520.57,849.13"/>
    </edge>
    <edge id=":260700546_3" function="internal">
        <lane id=":260700546_3_0" index="0" allow="delivery" speed="6.95" length="6.74" shape="518.30,843.53 518.16,845.80 518.49,847.49 519.29,848.60 520.57,849.13"/>
    </edge>
    <edge id=":260700546_4" function="internal">
        <lane id=":260700546_4_0" index="0" allow="delivery" speed="6.95" length="11.91" shape="518.30,843.53 517.37,847.09 515.81,849.49 513.61,850.73 510.76,850.80"/>
    </edge>
    <edge id=":260700546_5" function="internal">
        <lane id=":260700546_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="518.30,843.53 517.33,844.60 516.48,844.88 515.75,844.37 515.13,843.07"/>
    </edge>
    <edge id=":260700546_6" function="internal">
        <lane id=":260700546_6_0" index="0" allow="delivery" speed="6.95" length="6.73" shape="511.28,847.64 512.68,847.54 513.80,846.75 514.61,845.26 515.13,843.07"/>
    </edge>
    <edge id=":260700546_7" function="internal">
        <lane id=":260700546_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.41" shape="511.28,847.64 520.57,849.13"/>
    </edge>
    <edge id=":260700546_8" function="internal">
        <lane id=":260700546_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="511.28,847.64 512.33,848.62"/>
    </edge>
    <edge id=":260700546_11" function="internal">
        <lane id=":260700546_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="512.33,848.62 512.60,849.47 512.08,850.20 510.76,850.80"/>
    </edge>
    <edge id=":26153672_0" function="internal">
        <lane id=":26153672_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.10" shape="1334.66,890.04 1334.57,890.03"/>
        <lane id=":26153672_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.10" shape="1335.14,886.88 1335.23,886.89"/>
    </edge>
    <edge id=":26153898_0" function="internal">
        <lane id=":26153898_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="170.08,795.77 169.03,794.79 168.76,793.93 169.28,793.21 170.60,792.61"/>
    </edge>
    <edge id=":26154191_0" function="internal">
        <lane id=":26154191_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="540.18,186.76 541.55,186.31 542.43,186.49 542.81,187.30 542.70,188.74"/>
    </edge>
    <edge id=":26154200_0" function="internal">
        <lane id=":26154200_0_0" index="0" disallow="pedestrian" speed="11.11" length="9.37" shape="700.06,536.75 700.59,534.20 700.15,532.17 698.72,530.65 696.31,529.66"/>
    </edge>
    <edge id=":26154200_1" function="internal">
        <lane id=":26154200_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.26" shape="700.06,536.75 703.20,528.04"/>
        <lane id=":26154200_1_1" index="1" disallow="pedestrian" speed="13.89" length="9.26" shape="703.07,537.84 706.21,529.11"/>
    </edge>
    <edge id=":26155586_0" function="internal">
        <lane id=":26155586_0_0" index="0" disallow="pedestrian" speed="13.89" length="8.55" shape="618.51,921.58 617.54,919.33 616.19,918.05 614.89,916.77 614.08,914.50"/>
    </edge>
    <edge id=":26155586_1" function="internal">
        <lane id=":26155586_1_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="618.51,921.58 619.05,920.24"/>
    </edge>
    <edge id=":26155586_4" function="internal">
        <lane id=":26155586_4_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="619.05,920.24 619.75,919.68 620.62,919.91 621.64,920.92"/>
    </edge>
    <edge id=":26155586_2" function="internal">
        <lane id=":26155586_2_0" index="0" disallow="pedestrian" speed="13.89" length="8.46" shape="624.20,913.10 623.66,915.49 622.59,917.05 621.68,918.58 621.64,920.92"/>
    </edge>
    <edge id=":26155586_3" function="internal">
        <lane id=":26155586_3_0" index="0" disallow="pedestrian" speed="13.89" length="5.53" shape="621.00,913.54 620.25,915.08 619.38,915.68 618.38,915.34 617.25,914.06"/>
    </edge>
    <edge id=":26189946_0" function="internal">
        <lane id=":26189946_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="1156.55,1077.77 1157.44,1078.91 1157.57,1079.79 1156.94,1080.43 1155.55,1080.81"/>
    </edge>
    <edge id=":26189950_0" function="internal">
        <lane id=":26189950_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.48" shape="756.93,954.88 747.69,957.03"/>
    </edge>
    <edge id=":26189950_1" function="internal">
        <lane id=":26189950_1_0" index="0" allow="delivery" speed="6.95" length="1.84" shape="756.93,954.88 755.09,954.67"/>
    </edge>
    <edge id=":26189950_2" function="internal">
        <lane id=":26189950_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="756.93,954.88 755.61,954.30"/>
    </edge>
    <edge id=":26189950_9" function="internal">
        <lane id=":26189950_9_0" index="0" allow="delivery" speed="6.95" length="10.00" shape="755.09,954.67 752.97,953.44 750.56,951.18 747.86,947.91"/>
    </edge>
    <edge id=":26189950_10" function="internal">
        <lane id=":26189950_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="755.61,954.30 755.07,953.58 755.33,952.73 756.37,951.73"/>
    </edge>
    <edge id=":26189950_3" function="internal">
        <lane id=":26189950_3_0" index="0" allow="delivery" speed="6.95" length="8.42" shape="750.42,945.99 752.48,948.59 754.16,950.42 755.46,951.47 756.37,951.73"/>
    </edge>
    <edge id=":26189950_4" function="internal">
        <lane id=":26189950_4_0" index="0" allow="delivery" speed="6.95" length="14.61" shape="750.42,945.99 752.70,949.94 753.01,953.10 751.34,955.46 747.69,957.03"/>
    </edge>
    <edge id=":26189950_5" function="internal">
        <lane id=":26189950_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="750.42,945.99 750.50,947.43 750.10,948.23 749.22,948.39 747.86,947.91"/>
    </edge>
    <edge id=":26189950_6" function="internal">
        <lane id=":26189950_6_0" index="0" allow="delivery" speed="6.95" length="7.76" shape="746.91,953.93 748.69,953.12 749.45,951.84 749.17,950.11 747.86,947.91"/>
    </edge>
    <edge id=":26189950_7" function="internal">
        <lane id=":26189950_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.72" shape="746.91,953.93 756.37,951.73"/>
    </edge>
    <edge id=":26189950_8" function="internal">
        <lane id=":26189950_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="746.91,953.93 748.27,954.41"/>
    </edge>
    <edge id=":26189950_11" function="internal">
        <lane id=":26189950_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="748.27,954.41 748.85,955.09 748.66,955.96 747.69,957.03"/>
    </edge>
    <edge id=":26193288_0" function="internal">
        <lane id=":26193288_0_0" index="0" allow="rail_urban" speed="27.78" length="11.74" shape="767.00,333.36 776.53,340.19"/>
        <lane id=":26193288_0_1" index="1" allow="rail_urban" speed="27.78" length="11.74" shape="765.13,335.95 774.67,342.80"/>
    </edge>
    <edge id=":26193288_2" function="internal">
        <lane id=":26193288_2_0" index="0" allow="rail_urban" speed="20.84" length="11.71" shape="767.50,343.08 769.03,340.09 771.04,338.62 773.54,338.65 776.53,340.19"/>
        <lane id=":26193288_2_1" index="1" allow="rail_urban" speed="20.84" length="5.38" shape="770.53,344.13 771.23,342.76 772.15,342.08 773.30,342.09 774.67,342.80"/>
    </edge>
    <edge id=":264778809_0" function="internal">
        <lane id=":264778809_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.43" shape="541.39,476.77 540.75,467.36"/>
    </edge>
    <edge id=":264778809_1" function="internal">
        <lane id=":264778809_1_0" index="0" allow="delivery" speed="6.95" length="3.16" shape="541.39,476.77 541.73,473.74 541.79,473.66"/>
    </edge>
    <edge id=":264778809_2" function="internal">
        <lane id=":264778809_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="541.39,476.77 542.10,475.52"/>
    </edge>
    <edge id=":264778809_9" function="internal">
        <lane id=":264778809_9_0" index="0" allow="delivery" speed="6.95" length="9.27" shape="541.79,473.66 543.23,471.61 545.89,470.38 549.72,470.07"/>
    </edge>
    <edge id=":264778809_10" function="internal">
        <lane id=":264778809_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="542.10,475.52 542.88,475.07 543.70,475.41 544.58,476.56"/>
    </edge>
    <edge id=":264778809_3" function="internal">
        <lane id=":264778809_3_0" index="0" allow="delivery" speed="6.95" length="6.92" shape="549.62,473.26 547.33,473.41 545.72,474.01 544.81,475.06 544.58,476.56"/>
    </edge>
    <edge id=":264778809_4" function="internal">
        <lane id=":264778809_4_0" index="0" allow="delivery" speed="6.95" length="11.79" shape="549.62,473.26 545.88,472.80 543.16,471.66 541.45,469.85 540.75,467.36"/>
    </edge>
    <edge id=":264778809_5" function="internal">
        <lane id=":264778809_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="549.62,473.26 548.44,472.43 548.07,471.62 548.49,470.83 549.72,470.07"/>
    </edge>
    <edge id=":264778809_6" function="internal">
        <lane id=":264778809_6_0" index="0" allow="delivery" speed="6.95" length="7.04" shape="543.94,467.15 544.37,468.36 545.48,469.25 547.26,469.82 549.72,470.07"/>
    </edge>
    <edge id=":264778809_7" function="internal">
        <lane id=":264778809_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.43" shape="543.94,467.15 544.58,476.56"/>
    </edge>
    <edge id=":264778809_8" function="internal">
        <lane id=":264778809_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="543.94,467.15 543.23,468.40"/>
    </edge>
    <edge id=":264778809_11" function="internal">
        <lane id=":264778809_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="543.23,468.40 542.45,468.85 541.63,468.51 540.75,467.36"/>
    </edge>
    <edge id=":264778811_0" function="internal">
        <lane id=":264778811_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.34" shape="590.48,520.14 581.15,519.76"/>
    </edge>
    <edge id=":264778811_1" function="internal">
        <lane id=":264778811_1_0" index="0" allow="delivery" speed="6.95" length="7.75" shape="590.48,520.14 587.74,519.78 585.81,519.09 584.69,518.05 584.38,516.67"/>
    </edge>
    <edge id=":264778811_2" function="internal">
        <lane id=":264778811_2_0" index="0" allow="delivery" speed="6.95" length="7.73" shape="587.57,516.86 587.10,518.18 585.88,519.10 583.89,519.63 581.15,519.76"/>
    </edge>
    <edge id=":264778811_3" function="internal">
        <lane id=":264778811_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="587.57,516.86 586.70,518.01 585.88,518.36 585.11,517.92 584.38,516.67"/>
    </edge>
    <edge id=":266777507_0" function="internal">
        <lane id=":266777507_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="1135.39,610.95 1132.87,609.32"/>
    </edge>
    <edge id=":266777507_1" function="internal">
        <lane id=":266777507_1_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="1135.39,610.95 1134.82,609.62"/>
    </edge>
    <edge id=":266777507_2" function="internal">
        <lane id=":266777507_2_0" index="0" allow="rail_urban" speed="20.84" length="3.20" shape="1135.39,610.95 1137.13,608.26"/>
    </edge>
    <edge id=":266777507_9" function="internal">
        <lane id=":266777507_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="1134.82,609.62 1134.92,608.74 1135.69,608.28 1137.13,608.26"/>
    </edge>
    <edge id=":266777507_3" function="internal">
        <lane id=":266777507_3_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="1134.61,606.63 1137.13,608.26"/>
    </edge>
    <edge id=":266777507_4" function="internal">
        <lane id=":266777507_4_0" index="0" allow="rail_urban" speed="20.84" length="4.39" shape="1134.61,606.63 1135.39,610.95"/>
    </edge>
    <edge id=":266777507_5" function="internal">
        <lane id=":266777507_5_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="1134.61,606.63 1135.18,607.96 1135.08,608.84 1134.31,609.30 1132.87,609.32"/>
    </edge>
    <edge id=":266777507_6" function="internal">
        <lane id=":266777507_6_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="1134.61,606.63 1137.13,608.26"/>
    </edge>
    <edge id=":266777507_7" function="internal">
        <lane id=":266777507_7_0" index="0" allow="rail_urban" speed="27.78" length="3.00" shape="1132.87,609.32 1135.39,610.95"/>
    </edge>
    <edge id=":266777507_8" function="internal">
        <lane id=":266777507_8_0" index="0" allow="rail_urban" speed="0.01" length="0.10" shape="1132.87,609.32 1132.87,609.32"/>
    </edge>
    <edge id=":269964106_0" function="internal">
        <lane id=":269964106_0_0" index="0" disallow="pedestrian" speed="8.33" length="13.15" shape="796.07,954.81 792.83,954.33 790.15,955.21 788.01,957.46 786.44,961.08"/>
    </edge>
    <edge id=":269964106_1" function="internal">
        <lane id=":269964106_1_0" index="0" disallow="pedestrian" speed="8.33" length="17.40" shape="796.07,954.81 791.13,953.55 787.61,953.39 784.01,953.59 778.84,953.43"/>
    </edge>
    <edge id=":269964106_2" function="internal">
        <lane id=":269964106_2_0" index="0" disallow="pedestrian" speed="11.11" length="15.16" shape="796.07,954.81 791.85,952.86 789.23,950.36 788.21,947.30 788.79,943.69"/>
    </edge>
    <edge id=":269964106_3" function="internal">
        <lane id=":269964106_3_0" index="0" disallow="pedestrian" speed="8.33" length="4.75" shape="796.07,954.81 794.90,953.92 794.55,953.08 795.01,952.30 796.28,951.56"/>
    </edge>
    <edge id=":269964106_4" function="internal">
        <lane id=":269964106_4_0" index="0" disallow="pedestrian" speed="11.11" length="10.03" shape="791.80,944.76 791.24,947.57 791.79,949.64 793.48,950.98 796.28,951.56"/>
    </edge>
    <edge id=":269964106_5" function="internal">
        <lane id=":269964106_5_0" index="0" disallow="pedestrian" speed="11.11" length="17.18" shape="791.80,944.76 786.44,961.08"/>
    </edge>
    <edge id=":269964106_6" function="internal">
        <lane id=":269964106_6_0" index="0" disallow="pedestrian" speed="11.11" length="4.61" shape="791.80,944.76 789.73,948.88"/>
    </edge>
    <edge id=":269964106_7" function="internal">
        <lane id=":269964106_7_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="791.80,944.76 790.65,945.62"/>
    </edge>
    <edge id=":269964106_16" function="internal">
        <lane id=":269964106_16_0" index="0" disallow="pedestrian" speed="11.11" length="12.35" shape="789.73,948.88 786.87,951.69 783.24,953.21 778.84,953.43"/>
    </edge>
    <edge id=":269964106_17" function="internal">
        <lane id=":269964106_17_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="790.65,945.62 789.76,945.73 789.14,945.09 788.79,943.69"/>
    </edge>
    <edge id=":269964106_8" function="internal">
        <lane id=":269964106_8_0" index="0" disallow="pedestrian" speed="11.11" length="12.70" shape="779.13,950.24 782.40,950.07 785.10,948.92 787.23,946.80 788.79,943.69"/>
    </edge>
    <edge id=":269964106_9" function="internal">
        <lane id=":269964106_9_0" index="0" disallow="pedestrian" speed="8.33" length="17.21" shape="779.13,950.24 796.28,951.56"/>
    </edge>
    <edge id=":269964106_10" function="internal">
        <lane id=":269964106_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.72" shape="779.13,950.24 783.45,951.27 786.11,953.42 787.10,956.68 786.44,961.08"/>
    </edge>
    <edge id=":269964106_11" function="internal">
        <lane id=":269964106_11_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="779.13,950.24 780.25,951.15 780.58,951.98 780.11,952.74 778.84,953.43"/>
    </edge>
    <edge id=":269964106_12" function="internal">
        <lane id=":269964106_12_0" index="0" disallow="pedestrian" speed="8.33" length="9.75" shape="783.37,960.15 783.79,957.43 783.17,955.40 781.52,954.06 778.84,953.43"/>
    </edge>
    <edge id=":269964106_13" function="internal">
        <lane id=":269964106_13_0" index="0" disallow="pedestrian" speed="11.11" length="17.33" shape="783.37,960.15 788.79,943.69"/>
    </edge>
    <edge id=":269964106_14" function="internal">
        <lane id=":269964106_14_0" index="0" disallow="pedestrian" speed="8.33" length="4.72" shape="783.37,960.15 785.23,956.15 785.45,955.93"/>
    </edge>
    <edge id=":269964106_15" function="internal">
        <lane id=":269964106_15_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="783.37,960.15 784.49,959.23"/>
    </edge>
    <edge id=":269964106_18" function="internal">
        <lane id=":269964106_18_0" index="0" disallow="pedestrian" speed="8.33" length="12.20" shape="785.45,955.93 788.00,953.38 791.68,951.86 796.28,951.56"/>
    </edge>
    <edge id=":269964106_19" function="internal">
        <lane id=":269964106_19_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="784.49,959.23 785.37,959.08 786.02,959.70 786.44,961.08"/>
    </edge>
    <edge id=":269964108_0" function="internal">
        <lane id=":269964108_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="743.44,1087.42 742.26,1088.26 741.37,1088.35 740.77,1087.69 740.44,1086.28"/>
    </edge>
    <edge id=":269964113_0" function="internal">
        <lane id=":269964113_0_0" index="0" disallow="pedestrian" speed="11.11" length="9.87" shape="955.72,487.65 953.27,486.28 951.14,486.16 949.33,487.29 947.84,489.66"/>
    </edge>
    <edge id=":269964113_1" function="internal">
        <lane id=":269964113_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.52" shape="955.72,487.65 944.43,478.52"/>
    </edge>
    <edge id=":269964113_2" function="internal">
        <lane id=":269964113_2_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="955.72,487.65 955.25,486.29"/>
    </edge>
    <edge id=":269964113_3" function="internal">
        <lane id=":269964113_3_0" index="0" allow="rail_urban" speed="20.84" length="3.20" shape="955.72,487.65 957.67,485.11"/>
    </edge>
    <edge id=":269964113_17" function="internal">
        <lane id=":269964113_17_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="955.25,486.29 955.42,485.41 956.23,485.02 957.67,485.11"/>
    </edge>
    <edge id=":269964113_4" function="internal">
        <lane id=":269964113_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.31" shape="946.54,476.12 957.67,485.11"/>
    </edge>
    <edge id=":269964113_5" function="internal">
        <lane id=":269964113_5_0" index="0" allow="rail_urban" speed="20.84" length="14.31" shape="946.54,476.12 957.67,485.11"/>
    </edge>
    <edge id=":269964113_6" function="internal">
        <lane id=":269964113_6_0" index="0" disallow="pedestrian" speed="11.11" length="14.63" shape="946.54,476.12 948.60,478.69 949.50,481.81 949.25,485.47 947.84,489.66"/>
    </edge>
    <edge id=":269964113_7" function="internal">
        <lane id=":269964113_7_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="946.54,476.12 946.91,477.51 946.69,478.37 945.86,478.71 944.43,478.52"/>
    </edge>
    <edge id=":269964113_8" function="internal">
        <lane id=":269964113_8_0" index="0" allow="rail_urban" speed="20.84" length="14.31" shape="946.54,476.12 957.67,485.11"/>
    </edge>
    <edge id=":269964113_9" function="internal">
        <lane id=":269964113_9_0" index="0" allow="rail_urban" speed="27.78" length="14.42" shape="946.54,476.12 957.67,485.11"/>
        <lane id=":269964113_9_1" index="1" allow="rail_urban" speed="27.78" length="14.42" shape="944.43,478.52 955.72,487.65"/>
    </edge>
    <edge id=":269964113_11" function="internal">
        <lane id=":269964113_11_0" index="0" allow="rail_urban" speed="18.05" length="12.56" shape="944.43,478.52 946.90,481.20 948.29,483.94 948.61,486.77 947.84,489.66"/>
    </edge>
    <edge id=":269964113_12" function="internal">
        <lane id=":269964113_12_0" index="0" allow="rail_urban" speed="0.01" length="0.10" shape="944.43,478.52 944.43,478.52"/>
    </edge>
    <edge id=":269964113_13" function="internal">
        <lane id=":269964113_13_0" index="0" disallow="pedestrian" speed="11.11" length="10.55" shape="944.92,488.36 946.02,485.21 946.30,482.51 945.77,480.29 944.43,478.52"/>
    </edge>
    <edge id=":269964113_14" function="internal">
        <lane id=":269964113_14_0" index="0" disallow="pedestrian" speed="11.11" length="15.98" shape="944.92,488.36 947.33,484.52 950.26,482.70 953.71,482.89 957.67,485.11"/>
    </edge>
    <edge id=":269964113_15" function="internal">
        <lane id=":269964113_15_0" index="0" allow="rail_urban" speed="18.05" length="13.00" shape="944.92,488.36 946.71,485.81 949.11,484.84 952.11,485.45 955.72,487.65"/>
    </edge>
    <edge id=":269964113_16" function="internal">
        <lane id=":269964113_16_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="944.92,488.36 946.14,487.59 947.03,487.55 947.60,488.24 947.84,489.66"/>
    </edge>
    <edge id=":270703391_0" function="internal">
        <lane id=":270703391_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.37" shape="437.48,505.87 428.12,506.13"/>
    </edge>
    <edge id=":270703391_1" function="internal">
        <lane id=":270703391_1_0" index="0" allow="delivery" speed="6.95" length="7.81" shape="437.48,505.87 434.75,505.72 432.77,505.16 431.52,504.21 431.03,502.85"/>
    </edge>
    <edge id=":270703391_2" function="internal">
        <lane id=":270703391_2_0" index="0" allow="delivery" speed="6.95" length="7.87" shape="434.22,502.60 433.93,504.05 432.82,505.12 430.89,505.82 428.12,506.13"/>
    </edge>
    <edge id=":270703391_3" function="internal">
        <lane id=":270703391_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="434.22,502.60 433.52,503.86 432.75,504.32 431.92,503.98 431.03,502.85"/>
    </edge>
    <edge id=":270703437_0" function="internal">
        <lane id=":270703437_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.45" shape="450.49,505.62 441.04,505.82"/>
    </edge>
    <edge id=":270703437_1" function="internal">
        <lane id=":270703437_1_0" index="0" allow="delivery" speed="6.95" length="7.93" shape="450.49,505.62 447.76,505.49 445.76,504.94 444.49,503.95 443.95,502.53"/>
    </edge>
    <edge id=":270703437_2" function="internal">
        <lane id=":270703437_2_0" index="0" allow="delivery" speed="6.95" length="8.03" shape="447.13,502.18 446.89,503.74 445.80,504.86 443.85,505.56 441.04,505.82"/>
    </edge>
    <edge id=":270703437_3" function="internal">
        <lane id=":270703437_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="447.13,502.18 446.46,503.46 445.71,503.95 444.87,503.64 443.95,502.53"/>
    </edge>
    <edge id=":271359580_0" function="internal">
        <lane id=":271359580_0_0" index="0" allow="delivery" speed="9.72" length="6.79" shape="419.78,641.35 419.48,639.07 418.83,637.45 417.84,636.50 416.50,636.21"/>
    </edge>
    <edge id=":271359580_1" function="internal">
        <lane id=":271359580_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="419.78,641.35 420.52,640.11 421.30,639.67 422.12,640.03 422.98,641.19"/>
    </edge>
    <edge id=":271359580_2" function="internal">
        <lane id=":271359580_2_0" index="0" allow="delivery" speed="9.72" length="6.76" shape="425.93,635.98 424.54,636.33 423.59,637.32 423.07,638.94 422.98,641.19"/>
    </edge>
    <edge id=":271359580_3" function="internal">
        <lane id=":271359580_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.45" shape="425.93,635.98 416.50,636.21"/>
        <lane id=":271359580_3_1" index="1" disallow="pedestrian" speed="13.89" length="9.45" shape="425.87,632.78 416.40,633.02"/>
    </edge>
    <edge id=":27557122_0" function="internal">
        <lane id=":27557122_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="1594.34,746.75 1595.18,747.92 1595.28,748.81 1594.62,749.42 1593.22,749.75"/>
    </edge>
    <edge id=":27557127_0" function="internal">
        <lane id=":27557127_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.96" shape="787.97,352.32 785.45,351.00 783.31,350.95 781.55,352.16 780.18,354.65"/>
    </edge>
    <edge id=":27557127_1" function="internal">
        <lane id=":27557127_1_0" index="0" disallow="pedestrian" speed="13.89" length="1.31" shape="787.97,352.32 787.51,351.09"/>
    </edge>
    <edge id=":27557127_2" function="internal">
        <lane id=":27557127_2_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="787.97,352.32 787.97,352.32"/>
    </edge>
    <edge id=":27557127_6" function="internal">
        <lane id=":27557127_6_0" index="0" disallow="pedestrian" speed="13.89" length="3.36" shape="787.51,351.09 787.46,350.97 787.61,350.08 788.40,349.67 789.84,349.72"/>
    </edge>
    <edge id=":27557127_3" function="internal">
        <lane id=":27557127_3_0" index="0" allow="rail_urban" speed="20.84" length="12.74" shape="779.48,342.30 789.84,349.72"/>
    </edge>
    <edge id=":27557127_4" function="internal">
        <lane id=":27557127_4_0" index="0" allow="rail_urban" speed="27.78" length="13.25" shape="777.63,344.90 781.04,346.72 783.74,347.30 786.43,347.88 789.84,349.72"/>
    </edge>
    <edge id=":27557127_5" function="internal">
        <lane id=":27557127_5_0" index="0" allow="rail_urban" speed="20.84" length="9.06" shape="777.63,344.90 778.43,346.03 778.63,347.84 778.22,350.33 777.19,353.50"/>
    </edge>
    <edge id=":276419026_0" function="internal">
        <lane id=":276419026_0_0" index="0" disallow="pedestrian" speed="8.33" length="8.99" shape="544.44,524.96 544.03,515.98"/>
    </edge>
    <edge id=":276419026_1" function="internal">
        <lane id=":276419026_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="544.44,524.96 545.20,523.74 545.99,523.31 546.80,523.68 547.64,524.85"/>
    </edge>
    <edge id=":276419026_2" function="internal">
        <lane id=":276419026_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.22" shape="553.25,519.18 550.72,519.48 548.94,520.53 547.92,522.32 547.64,524.85"/>
    </edge>
    <edge id=":276419026_3" function="internal">
        <lane id=":276419026_3_0" index="0" disallow="pedestrian" speed="8.33" length="10.37" shape="553.25,519.18 549.29,518.91 546.44,518.28 544.68,517.31 544.03,515.98"/>
    </edge>
    <edge id=":276419026_4" function="internal">
        <lane id=":276419026_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.09" shape="547.23,515.77 547.64,524.85"/>
    </edge>
    <edge id=":276419026_5" function="internal">
        <lane id=":276419026_5_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="547.23,515.77 546.51,517.02 545.74,517.47 544.91,517.13 544.03,515.98"/>
    </edge>
    <edge id=":277310879_0" function="internal">
        <lane id=":277310879_0_0" index="0" allow="pedestrian" speed="8.33" length="5.06" shape="636.93,389.23 635.56,388.94 634.45,389.17 633.59,389.92 633.00,391.18"/>
    </edge>
    <edge id=":277310879_1" function="internal">
        <lane id=":277310879_1_0" index="0" allow="pedestrian" speed="8.33" length="10.18" shape="636.93,389.23 634.42,387.91 632.88,386.14 632.32,383.92 632.73,381.24"/>
    </edge>
    <edge id=":277310879_2" function="internal">
        <lane id=":277310879_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="636.93,389.23 636.07,388.07 635.97,387.18 636.62,386.57 638.03,386.23"/>
    </edge>
    <edge id=":277310879_3" function="internal">
        <lane id=":277310879_3_0" index="0" allow="pedestrian" speed="8.33" length="5.20" shape="635.79,382.19 635.59,383.53 635.90,384.65 636.71,385.55 638.03,386.23"/>
    </edge>
    <edge id=":277310879_4" function="internal">
        <lane id=":277310879_4_0" index="0" allow="pedestrian" speed="8.33" length="9.41" shape="635.79,382.19 633.00,391.18"/>
    </edge>
    <edge id=":277310879_5" function="internal">
        <lane id=":277310879_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="635.79,382.19 634.67,383.10 633.79,383.25 633.14,382.63 632.73,381.24"/>
    </edge>
    <edge id=":277310879_6" function="internal">
        <lane id=":277310879_6_0" index="0" allow="pedestrian" speed="8.33" length="9.41" shape="629.94,390.23 632.73,381.24"/>
    </edge>
    <edge id=":277310879_7" function="internal">
        <lane id=":277310879_7_0" index="0" allow="pedestrian" speed="8.33" length="10.41" shape="629.94,390.23 631.17,387.64 632.93,386.10 635.22,385.63 638.03,386.23"/>
    </edge>
    <edge id=":277310879_8" function="internal">
        <lane id=":277310879_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="629.94,390.23 631.06,389.32 631.94,389.18 632.59,389.79 633.00,391.18"/>
    </edge>
    <edge id=":277310886_0" function="internal">
        <lane id=":277310886_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="702.08,409.66 702.93,410.82 703.03,411.71 702.38,412.32 700.98,412.66"/>
    </edge>
    <edge id=":277697623_0" function="internal">
        <lane id=":277697623_0_0" index="0" allow="delivery" speed="5.56" length="7.50" shape="354.06,457.01 353.40,455.73 352.24,454.53 350.59,453.40 348.44,452.36"/>
    </edge>
    <edge id=":277697623_1" function="internal">
        <lane id=":277697623_1_0" index="0" allow="delivery" speed="5.56" length="9.67" shape="354.06,457.01 353.33,453.94 353.23,451.39 353.75,449.37 354.89,447.88"/>
    </edge>
    <edge id=":277697623_2" function="internal">
        <lane id=":277697623_2_0" index="0" allow="delivery" speed="5.56" length="5.12" shape="354.06,457.01 353.84,455.44 354.20,454.53 355.15,454.28 356.68,454.68"/>
    </edge>
    <edge id=":277697623_3" function="internal">
        <lane id=":277697623_3_0" index="0" allow="delivery" speed="5.56" length="4.60" shape="356.97,450.32 356.46,451.01 356.24,451.96 356.31,453.18 356.68,454.68"/>
    </edge>
    <edge id=":277697623_4" function="internal">
        <lane id=":277697623_4_0" index="0" allow="delivery" speed="5.56" length="9.24" shape="356.97,450.32 354.77,451.85 352.62,452.71 350.51,452.88 348.44,452.36"/>
    </edge>
    <edge id=":277697623_5" function="internal">
        <lane id=":277697623_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="356.97,450.32 355.53,450.48 354.71,450.13 354.50,449.26 354.89,447.88"/>
    </edge>
    <edge id=":277697623_6" function="internal">
        <lane id=":277697623_6_0" index="0" allow="delivery" speed="5.56" length="5.72" shape="349.67,449.41 350.86,449.67 352.12,449.50 353.47,448.91 354.89,447.88"/>
    </edge>
    <edge id=":277697623_7" function="internal">
        <lane id=":277697623_7_0" index="0" allow="delivery" speed="5.56" length="8.97" shape="349.67,449.41 352.42,450.70 354.50,452.01 355.92,453.34 356.68,454.68"/>
    </edge>
    <edge id=":277697623_8" function="internal">
        <lane id=":277697623_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="349.67,449.41 350.47,450.61 350.53,451.50 349.85,452.09 348.44,452.36"/>
    </edge>
    <edge id=":277697625_0" function="internal">
        <lane id=":277697625_0_0" index="0" allow="delivery" speed="5.56" length="7.26" shape="342.76,452.65 340.89,453.67 339.73,454.59 338.78,455.75 337.53,457.50"/>
    </edge>
    <edge id=":277697625_1" function="internal">
        <lane id=":277697625_1_0" index="0" allow="delivery" speed="5.56" length="1.44" shape="342.76,452.65 341.33,452.47"/>
    </edge>
    <edge id=":277697625_5" function="internal">
        <lane id=":277697625_5_0" index="0" allow="delivery" speed="5.56" length="3.23" shape="341.33,452.47 340.61,451.93 340.62,451.03 341.34,449.78"/>
    </edge>
    <edge id=":277697625_2" function="internal">
        <lane id=":277697625_2_0" index="0" allow="pedestrian" speed="1.39" length="4.67" shape="336.04,448.70 336.56,450.04 336.43,450.93 335.64,451.35 334.20,451.32"/>
    </edge>
    <edge id=":277697625_3" function="internal">
        <lane id=":277697625_3_0" index="0" allow="delivery" speed="5.56" length="8.83" shape="334.93,455.64 336.46,453.51 337.63,452.11 339.05,451.02 341.34,449.78"/>
    </edge>
    <edge id=":277697625_4" function="internal">
        <lane id=":277697625_4_0" index="0" allow="delivery" speed="5.56" length="1.44" shape="334.93,455.64 336.28,455.13"/>
    </edge>
    <edge id=":277697625_6" function="internal">
        <lane id=":277697625_6_0" index="0" allow="delivery" speed="5.56" length="3.23" shape="336.28,455.13 337.16,455.27 337.58,456.06 337.53,457.50"/>
    </edge>
    <edge id=":277697630_0" function="internal">
        <lane id=":277697630_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="357.93,470.68 357.71,469.26 358.03,468.42 358.89,468.18 360.29,468.53"/>
    </edge>
    <edge id=":277697630_1" function="internal">
        <lane id=":277697630_1_0" index="0" allow="delivery" speed="5.56" length="8.96" shape="357.83,463.06 357.20,465.61 356.44,467.26 355.31,468.74 353.56,470.74"/>
    </edge>
    <edge id=":277697630_2" function="internal">
        <lane id=":277697630_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="357.83,463.06 356.81,464.09 355.94,464.32 355.24,463.78 354.69,462.44"/>
    </edge>
    <edge id=":277697630_3" function="internal">
        <lane id=":277697630_3_0" index="0" allow="delivery" speed="5.56" length="7.38" shape="351.03,468.53 352.25,467.78 353.27,466.52 354.08,464.74 354.69,462.44"/>
    </edge>
    <edge id=":277697630_4" function="internal">
        <lane id=":277697630_4_0" index="0" allow="delivery" speed="5.56" length="4.91" shape="351.03,468.53 352.49,468.13 353.40,468.37 353.76,469.24 353.56,470.74"/>
    </edge>
    <edge id=":277697633_0" function="internal">
        <lane id=":277697633_0_0" index="0" allow="delivery" speed="6.95" length="6.74" shape="363.09,407.88 362.75,405.65 362.06,404.10 361.02,403.21 359.62,403.01"/>
    </edge>
    <edge id=":277697633_1" function="internal">
        <lane id=":277697633_1_0" index="0" allow="delivery" speed="6.95" length="11.62" shape="363.09,407.88 363.22,404.23 364.14,401.50 365.83,399.70 368.29,398.83"/>
    </edge>
    <edge id=":277697633_2" function="internal">
        <lane id=":277697633_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="363.09,407.88 363.82,406.64 364.60,406.20 365.42,406.55 366.28,407.71"/>
    </edge>
    <edge id=":277697633_3" function="internal">
        <lane id=":277697633_3_0" index="0" allow="delivery" speed="6.95" length="6.82" shape="368.75,402.00 367.55,402.50 366.74,403.63 366.31,405.36 366.28,407.71"/>
    </edge>
    <edge id=":277697633_4" function="internal">
        <lane id=":277697633_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.18" shape="368.75,402.00 359.62,403.01"/>
    </edge>
    <edge id=":277697633_5" function="internal">
        <lane id=":277697633_5_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="368.75,402.00 367.45,401.38"/>
    </edge>
    <edge id=":277697633_9" function="internal">
        <lane id=":277697633_9_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="367.45,401.38 366.94,400.64 367.22,399.79 368.29,398.83"/>
    </edge>
    <edge id=":277697633_6" function="internal">
        <lane id=":277697633_6_0" index="0" disallow="pedestrian" speed="8.33" length="8.99" shape="359.36,399.82 368.29,398.83"/>
    </edge>
    <edge id=":277697633_7" function="internal">
        <lane id=":277697633_7_0" index="0" allow="delivery" speed="6.95" length="2.85" shape="359.36,399.82 362.20,400.11"/>
    </edge>
    <edge id=":277697633_8" function="internal">
        <lane id=":277697633_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="359.36,399.82 360.62,400.52"/>
    </edge>
    <edge id=":277697633_10" function="internal">
        <lane id=":277697633_10_0" index="0" allow="delivery" speed="6.95" length="9.10" shape="362.20,400.11 364.29,401.53 365.66,404.06 366.28,407.71"/>
    </edge>
    <edge id=":277697633_11" function="internal">
        <lane id=":277697633_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="360.62,400.52 361.09,401.28 360.75,402.11 359.62,403.01"/>
    </edge>
    <edge id=":278878848_0" function="internal">
        <lane id=":278878848_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.39" shape="624.97,426.85 616.08,423.85"/>
    </edge>
    <edge id=":278878848_1" function="internal">
        <lane id=":278878848_1_0" index="0" disallow="all" speed="8.33" length="2.90" shape="624.97,426.85 622.59,425.49 622.50,425.36"/>
    </edge>
    <edge id=":278878848_2" function="internal">
        <lane id=":278878848_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="624.97,426.85 624.09,425.71"/>
    </edge>
    <edge id=":278878848_9" function="internal">
        <lane id=":278878848_9_0" index="0" disallow="all" speed="8.33" length="8.90" shape="622.50,425.36 621.24,423.39 620.92,420.53 621.64,416.92"/>
    </edge>
    <edge id=":278878848_10" function="internal">
        <lane id=":278878848_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="624.09,425.71 623.97,424.82 624.60,424.19 626.00,423.82"/>
    </edge>
    <edge id=":278878848_3" function="internal">
        <lane id=":278878848_3_0" index="0" disallow="all" speed="8.33" length="6.77" shape="624.70,417.87 624.20,420.11 624.25,421.85 624.85,423.09 626.00,423.82"/>
    </edge>
    <edge id=":278878848_4" function="internal">
        <lane id=":278878848_4_0" index="0" disallow="all" speed="8.33" length="11.96" shape="624.70,417.87 623.22,421.26 621.29,423.38 618.91,424.25 616.08,423.85"/>
    </edge>
    <edge id=":278878848_5" function="internal">
        <lane id=":278878848_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="624.70,417.87 623.58,418.78 622.70,418.93 622.05,418.31 621.64,416.92"/>
    </edge>
    <edge id=":278878848_6" function="internal">
        <lane id=":278878848_6_0" index="0" disallow="all" speed="8.33" length="6.74" shape="617.10,420.81 618.52,420.95 619.74,420.35 620.79,419.01 621.64,416.92"/>
    </edge>
    <edge id=":278878848_7" function="internal">
        <lane id=":278878848_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.39" shape="617.10,420.81 626.00,423.82"/>
    </edge>
    <edge id=":278878848_8" function="internal">
        <lane id=":278878848_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="617.10,420.81 617.98,421.95"/>
    </edge>
    <edge id=":278878848_11" function="internal">
        <lane id=":278878848_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="617.98,421.95 618.10,422.84 617.47,423.47 616.08,423.85"/>
    </edge>
    <edge id=":28142772_0" function="internal">
        <lane id=":28142772_0_0" index="0" disallow="pedestrian" speed="11.11" length="9.11" shape="719.42,539.39 716.97,538.91 714.96,539.33 713.40,540.67 712.30,542.92"/>
    </edge>
    <edge id=":28142772_1" function="internal">
        <lane id=":28142772_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="719.42,539.39 718.56,538.24 718.45,537.35 719.09,536.73 720.49,536.38"/>
    </edge>
    <edge id=":28142772_2" function="internal">
        <lane id=":28142772_2_0" index="0" disallow="pedestrian" speed="11.11" length="9.15" shape="716.83,529.20 716.40,531.63 716.86,533.63 718.22,535.21 720.49,536.38"/>
    </edge>
    <edge id=":28142772_3" function="internal">
        <lane id=":28142772_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.46" shape="716.83,529.20 712.30,542.92"/>
        <lane id=":28142772_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.46" shape="713.80,528.18 709.26,541.93"/>
    </edge>
    <edge id=":289047459_0" function="internal">
        <lane id=":289047459_0_0" index="0" allow="delivery" speed="9.72" length="6.78" shape="284.77,622.69 284.93,624.95 285.51,626.55 286.50,627.50 287.91,627.79"/>
    </edge>
    <edge id=":289047459_1" function="internal">
        <lane id=":289047459_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="284.77,622.69 283.95,623.88 283.14,624.27 282.35,623.85 281.57,622.64"/>
    </edge>
    <edge id=":289047459_2" function="internal">
        <lane id=":289047459_2_0" index="0" allow="delivery" speed="9.72" length="6.80" shape="278.37,627.79 279.73,627.50 280.72,626.54 281.33,624.92 281.57,622.64"/>
    </edge>
    <edge id=":289047459_3" function="internal">
        <lane id=":289047459_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.61" shape="278.37,627.79 287.91,627.79"/>
        <lane id=":289047459_3_1" index="1" disallow="pedestrian" speed="13.89" length="9.61" shape="278.30,630.99 287.98,630.99"/>
    </edge>
    <edge id=":289047549_0" function="internal">
        <lane id=":289047549_0_0" index="0" allow="delivery" speed="5.56" length="5.01" shape="288.31,597.54 286.94,597.75 285.96,598.34 285.36,599.30 285.14,600.64"/>
    </edge>
    <edge id=":289047549_1" function="internal">
        <lane id=":289047549_1_0" index="0" allow="delivery" speed="5.56" length="10.11" shape="288.31,597.54 285.56,597.19 283.58,596.04 282.37,594.10 281.92,591.37"/>
    </edge>
    <edge id=":289047549_2" function="internal">
        <lane id=":289047549_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="288.31,597.54 287.10,596.76 286.69,595.96 287.08,595.16 288.27,594.34"/>
    </edge>
    <edge id=":289047549_3" function="internal">
        <lane id=":289047549_3_0" index="0" allow="delivery" speed="5.56" length="4.99" shape="285.12,591.30 285.34,592.65 285.94,593.60 286.91,594.17 288.27,594.34"/>
    </edge>
    <edge id=":289047549_4" function="internal">
        <lane id=":289047549_4_0" index="0" allow="delivery" speed="5.56" length="9.34" shape="285.12,591.30 285.14,600.64"/>
    </edge>
    <edge id=":289047549_5" function="internal">
        <lane id=":289047549_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="285.12,591.30 284.34,592.52 283.55,592.93 282.74,592.55 281.92,591.37"/>
    </edge>
    <edge id=":289047549_6" function="internal">
        <lane id=":289047549_6_0" index="0" allow="delivery" speed="5.56" length="9.21" shape="281.94,600.58 281.92,591.37"/>
    </edge>
    <edge id=":289047549_7" function="internal">
        <lane id=":289047549_7_0" index="0" allow="delivery" speed="5.56" length="10.07" shape="281.94,600.58 282.38,597.88 283.58,595.94 285.54,594.76 288.27,594.34"/>
    </edge>
    <edge id=":289047549_8" function="internal">
        <lane id=":289047549_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="281.94,600.58 282.76,599.39 283.57,599.01 284.36,599.42 285.14,600.64"/>
    </edge>
    <edge id=":289047648_0" function="internal">
        <lane id=":289047648_0_0" index="0" allow="delivery" speed="6.95" length="3.92" shape="358.79,510.61 358.34,509.63 357.72,508.94 356.90,508.53 355.91,508.43"/>
    </edge>
    <edge id=":289047648_1" function="internal">
        <lane id=":289047648_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="358.79,510.61 359.20,509.23 359.84,508.61 360.72,508.75 361.84,509.66"/>
    </edge>
    <edge id=":289047648_2" function="internal">
        <lane id=":289047648_2_0" index="0" allow="delivery" speed="6.95" length="4.53" shape="365.67,508.24 363.84,508.34 362.59,508.61 361.92,509.05 361.84,509.66"/>
    </edge>
    <edge id=":289047648_3" function="internal">
        <lane id=":289047648_3_0" index="0" disallow="pedestrian" speed="8.33" length="9.76" shape="365.67,508.24 355.91,508.43"/>
    </edge>
    <edge id=":289047670_0" function="internal">
        <lane id=":289047670_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="366.82,564.83 366.05,566.06 365.27,566.48 364.46,566.10 363.62,564.93"/>
    </edge>
    <edge id=":291185143_0" function="internal">
        <lane id=":291185143_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.34" shape="841.97,793.87 839.07,802.75"/>
    </edge>
    <edge id=":291185143_1" function="internal">
        <lane id=":291185143_1_0" index="0" allow="delivery" speed="9.72" length="2.98" shape="841.97,793.87 840.60,796.36 840.48,796.43"/>
    </edge>
    <edge id=":291185143_2" function="internal">
        <lane id=":291185143_2_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="841.97,793.87 840.83,794.76"/>
    </edge>
    <edge id=":291185143_9" function="internal">
        <lane id=":291185143_9_0" index="0" allow="delivery" speed="9.72" length="8.94" shape="840.48,796.43 838.48,797.75 835.63,798.03 832.05,797.20"/>
    </edge>
    <edge id=":291185143_10" function="internal">
        <lane id=":291185143_10_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="840.83,794.76 839.95,794.89 839.32,794.26 838.93,792.87"/>
    </edge>
    <edge id=":291185143_3" function="internal">
        <lane id=":291185143_3_0" index="0" allow="delivery" speed="9.72" length="6.73" shape="833.10,794.18 835.28,794.73 836.98,794.69 838.20,794.07 838.93,792.87"/>
    </edge>
    <edge id=":291185143_4" function="internal">
        <lane id=":291185143_4_0" index="0" allow="delivery" speed="9.72" length="11.78" shape="833.10,794.18 836.42,795.74 838.52,797.69 839.40,800.03 839.07,802.75"/>
    </edge>
    <edge id=":291185143_5" function="internal">
        <lane id=":291185143_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="833.10,794.18 833.97,795.33 834.08,796.22 833.44,796.84 832.05,797.20"/>
    </edge>
    <edge id=":291185143_6" function="internal">
        <lane id=":291185143_6_0" index="0" allow="delivery" speed="9.72" length="6.75" shape="836.03,801.78 836.12,800.41 835.49,799.20 834.13,798.13 832.05,797.20"/>
    </edge>
    <edge id=":291185143_7" function="internal">
        <lane id=":291185143_7_0" index="0" disallow="pedestrian" speed="13.89" length="9.37" shape="836.03,801.78 838.93,792.87"/>
    </edge>
    <edge id=":291185143_8" function="internal">
        <lane id=":291185143_8_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="836.03,801.78 837.16,800.88"/>
    </edge>
    <edge id=":291185143_11" function="internal">
        <lane id=":291185143_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="837.16,800.88 838.04,800.74 838.68,801.37 839.07,802.75"/>
    </edge>
    <edge id=":291185148_0" function="internal">
        <lane id=":291185148_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="753.15,825.35 754.52,824.90 755.40,825.08 755.78,825.89 755.67,827.33"/>
    </edge>
    <edge id=":291185192_0" function="internal">
        <lane id=":291185192_0_0" index="0" allow="delivery" speed="5.56" length="4.99" shape="719.12,843.44 717.78,843.19 716.67,843.43 715.81,844.16 715.19,845.38"/>
    </edge>
    <edge id=":291185192_1" function="internal">
        <lane id=":291185192_1_0" index="0" allow="delivery" speed="5.56" length="9.99" shape="719.12,843.44 716.66,842.22 715.12,840.52 714.50,838.34 714.81,835.68"/>
    </edge>
    <edge id=":291185192_2" function="internal">
        <lane id=":291185192_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="719.12,843.44 718.24,842.30 718.11,841.42 718.74,840.78 720.14,840.41"/>
    </edge>
    <edge id=":291185192_3" function="internal">
        <lane id=":291185192_3_0" index="0" allow="delivery" speed="5.56" length="5.06" shape="717.90,836.50 717.75,837.83 718.08,838.93 718.87,839.79 720.14,840.41"/>
    </edge>
    <edge id=":291185192_4" function="internal">
        <lane id=":291185192_4_0" index="0" allow="delivery" speed="5.56" length="9.28" shape="717.90,836.50 715.19,845.38"/>
    </edge>
    <edge id=":291185192_5" function="internal">
        <lane id=":291185192_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="717.90,836.50 716.82,837.45 715.95,837.63 715.28,837.04 714.81,835.68"/>
    </edge>
    <edge id=":291185192_6" function="internal">
        <lane id=":291185192_6_0" index="0" allow="delivery" speed="5.56" length="9.05" shape="712.16,844.33 714.81,835.68"/>
    </edge>
    <edge id=":291185192_7" function="internal">
        <lane id=":291185192_7_0" index="0" allow="delivery" speed="5.56" length="10.11" shape="712.16,844.33 713.43,841.87 715.18,840.39 717.41,839.91 720.14,840.41"/>
    </edge>
    <edge id=":291185192_8" function="internal">
        <lane id=":291185192_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="712.16,844.33 713.31,843.46 714.20,843.34 714.82,843.98 715.19,845.38"/>
    </edge>
    <edge id=":291185194_0" function="internal">
        <lane id=":291185194_0_0" index="0" allow="delivery" speed="5.56" length="7.97" shape="740.55,846.52 739.12,848.40 738.26,849.77 737.60,851.26 736.77,853.48"/>
    </edge>
    <edge id=":291185194_1" function="internal">
        <lane id=":291185194_1_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="740.55,846.52 738.83,848.14 736.83,848.98 734.56,849.05 732.00,848.36"/>
    </edge>
    <edge id=":291185194_2" function="internal">
        <lane id=":291185194_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="740.55,846.52 739.18,846.97 738.30,846.79 737.92,845.98 738.03,844.54"/>
    </edge>
    <edge id=":291185194_3" function="internal">
        <lane id=":291185194_3_0" index="0" allow="delivery" speed="5.56" length="5.31" shape="733.19,845.39 734.68,845.81 735.99,845.81 737.10,845.39 738.03,844.54"/>
    </edge>
    <edge id=":291185194_4" function="internal">
        <lane id=":291185194_4_0" index="0" allow="delivery" speed="5.56" length="10.03" shape="733.19,845.39 735.56,846.75 736.95,848.56 737.36,850.80 736.77,853.48"/>
    </edge>
    <edge id=":291185194_5" function="internal">
        <lane id=":291185194_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="733.19,845.39 734.01,846.58 734.08,847.47 733.41,848.06 732.00,848.36"/>
    </edge>
    <edge id=":291185194_6" function="internal">
        <lane id=":291185194_6_0" index="0" allow="delivery" speed="5.56" length="4.97" shape="733.77,852.36 734.06,851.04 733.86,849.93 733.17,849.03 732.00,848.36"/>
    </edge>
    <edge id=":291185194_7" function="internal">
        <lane id=":291185194_7_0" index="0" allow="delivery" speed="5.56" length="8.97" shape="733.77,852.36 734.71,849.87 735.45,848.20 736.42,846.65 738.03,844.54"/>
    </edge>
    <edge id=":291185194_8" function="internal">
        <lane id=":291185194_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="733.77,852.36 734.94,851.52 735.83,851.42 736.44,852.07 736.77,853.48"/>
    </edge>
    <edge id=":291185195_0" function="internal">
        <lane id=":291185195_0_0" index="0" allow="delivery" speed="5.56" length="12.21" shape="718.92,905.76 713.20,894.97"/>
    </edge>
    <edge id=":291185195_1" function="internal">
        <lane id=":291185195_1_0" index="0" allow="delivery" speed="5.56" length="12.93" shape="718.92,905.76 718.34,903.81 718.34,901.05 718.94,897.49 720.13,893.13"/>
    </edge>
    <edge id=":291185195_2" function="internal">
        <lane id=":291185195_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="718.92,905.76 719.03,904.33 719.53,903.58 720.42,903.54 721.71,904.19"/>
    </edge>
    <edge id=":291185195_3" function="internal">
        <lane id=":291185195_3_0" index="0" allow="delivery" speed="5.56" length="10.36" shape="723.18,894.08 722.13,897.79 721.54,900.71 721.40,902.85 721.71,904.19"/>
    </edge>
    <edge id=":291185195_4" function="internal">
        <lane id=":291185195_4_0" index="0" allow="delivery" speed="5.56" length="16.29" shape="723.18,894.08 721.09,898.85 718.73,900.59 716.10,899.30 713.20,894.97"/>
    </edge>
    <edge id=":291185195_5" function="internal">
        <lane id=":291185195_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="723.18,894.08 722.06,894.99 721.18,895.13 720.53,894.51 720.13,893.13"/>
    </edge>
    <edge id=":291185195_6" function="internal">
        <lane id=":291185195_6_0" index="0" allow="delivery" speed="5.56" length="6.66" shape="716.04,893.49 717.23,895.26 718.30,895.79 719.27,895.08 720.13,893.13"/>
    </edge>
    <edge id=":291185195_7" function="internal">
        <lane id=":291185195_7_0" index="0" allow="delivery" speed="5.56" length="12.11" shape="716.04,893.49 721.71,904.19"/>
    </edge>
    <edge id=":291185195_8" function="internal">
        <lane id=":291185195_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="716.04,893.49 715.88,894.93 715.36,895.65 714.46,895.66 713.20,894.97"/>
    </edge>
    <edge id=":291185409_0" function="internal">
        <lane id=":291185409_0_0" index="0" allow="delivery" speed="5.56" length="9.43" shape="783.62,780.33 774.72,777.20"/>
    </edge>
    <edge id=":291185409_1" function="internal">
        <lane id=":291185409_1_0" index="0" allow="delivery" speed="5.56" length="10.18" shape="783.62,780.33 781.17,779.06 779.71,777.29 779.23,775.02 779.73,772.25"/>
    </edge>
    <edge id=":291185409_2" function="internal">
        <lane id=":291185409_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="783.62,780.33 782.75,779.18 782.63,778.29 783.27,777.67 784.67,777.31"/>
    </edge>
    <edge id=":291185409_3" function="internal">
        <lane id=":291185409_3_0" index="0" allow="delivery" speed="5.56" length="5.09" shape="782.77,773.25 782.51,774.65 782.74,775.79 783.46,776.67 784.67,777.31"/>
    </edge>
    <edge id=":291185409_4" function="internal">
        <lane id=":291185409_4_0" index="0" allow="delivery" speed="5.56" length="10.28" shape="782.77,773.25 781.52,775.78 779.76,777.29 777.49,777.76 774.72,777.20"/>
    </edge>
    <edge id=":291185409_5" function="internal">
        <lane id=":291185409_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="782.77,773.25 781.63,774.14 780.75,774.27 780.11,773.64 779.73,772.25"/>
    </edge>
    <edge id=":291185409_6" function="internal">
        <lane id=":291185409_6_0" index="0" allow="delivery" speed="5.56" length="5.03" shape="775.79,774.19 777.15,774.46 778.25,774.23 779.12,773.49 779.73,772.25"/>
    </edge>
    <edge id=":291185409_7" function="internal">
        <lane id=":291185409_7_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="775.79,774.19 784.67,777.31"/>
    </edge>
    <edge id=":291185409_8" function="internal">
        <lane id=":291185409_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="775.79,774.19 776.66,775.34 776.77,776.23 776.12,776.85 774.72,777.20"/>
    </edge>
    <edge id=":291185412_0" function="internal">
        <lane id=":291185412_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.22" shape="852.88,760.65 849.93,769.39"/>
    </edge>
    <edge id=":291185412_1" function="internal">
        <lane id=":291185412_1_0" index="0" allow="delivery" speed="9.72" length="2.92" shape="852.88,760.65 851.47,763.09 851.38,763.15"/>
    </edge>
    <edge id=":291185412_2" function="internal">
        <lane id=":291185412_2_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="852.88,760.65 851.73,761.52"/>
    </edge>
    <edge id=":291185412_9" function="internal">
        <lane id=":291185412_9_0" index="0" allow="delivery" speed="9.72" length="8.93" shape="851.38,763.15 849.34,764.43 846.50,764.67 842.94,763.82"/>
    </edge>
    <edge id=":291185412_10" function="internal">
        <lane id=":291185412_10_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="851.73,761.52 850.84,761.63 850.22,760.99 849.86,759.59"/>
    </edge>
    <edge id=":291185412_3" function="internal">
        <lane id=":291185412_3_0" index="0" allow="delivery" speed="9.72" length="6.70" shape="844.02,760.80 846.19,761.38 847.88,761.36 849.11,760.77 849.86,759.59"/>
    </edge>
    <edge id=":291185412_4" function="internal">
        <lane id=":291185412_4_0" index="0" allow="delivery" speed="9.72" length="11.73" shape="844.02,760.80 847.31,762.39 849.39,764.35 850.26,766.68 849.93,769.39"/>
    </edge>
    <edge id=":291185412_5" function="internal">
        <lane id=":291185412_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="844.02,760.80 844.88,761.96 844.98,762.85 844.34,763.47 842.94,763.82"/>
    </edge>
    <edge id=":291185412_6" function="internal">
        <lane id=":291185412_6_0" index="0" allow="delivery" speed="9.72" length="6.72" shape="846.88,768.40 846.98,767.05 846.36,765.84 845.01,764.76 842.94,763.82"/>
    </edge>
    <edge id=":291185412_7" function="internal">
        <lane id=":291185412_7_0" index="0" disallow="pedestrian" speed="13.89" length="9.30" shape="846.88,768.40 849.86,759.59"/>
    </edge>
    <edge id=":291185412_8" function="internal">
        <lane id=":291185412_8_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="846.88,768.40 848.01,767.51"/>
    </edge>
    <edge id=":291185412_11" function="internal">
        <lane id=":291185412_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="848.01,767.51 848.90,767.37 849.54,768.00 849.93,769.39"/>
    </edge>
    <edge id=":293667015_0" function="internal">
        <lane id=":293667015_0_0" index="0" allow="delivery" speed="9.72" length="6.89" shape="944.73,738.66 946.20,738.96 947.50,738.48 948.63,737.19 949.59,735.11"/>
    </edge>
    <edge id=":293667015_1" function="internal">
        <lane id=":293667015_1_0" index="0" disallow="pedestrian" speed="13.89" length="6.36" shape="944.73,738.66 950.51,741.19"/>
        <lane id=":293667015_1_1" index="1" disallow="pedestrian" speed="13.89" length="6.36" shape="943.41,741.57 949.28,744.14"/>
    </edge>
    <edge id=":293695864_0" function="internal">
        <lane id=":293695864_0_0" index="0" allow="delivery" speed="9.72" length="6.76" shape="847.95,792.18 845.77,791.60 844.07,791.62 842.85,792.24 842.11,793.46"/>
    </edge>
    <edge id=":293695864_1" function="internal">
        <lane id=":293695864_1_0" index="0" allow="delivery" speed="9.72" length="10.47" shape="847.95,792.18 844.60,790.68 842.40,789.02 841.34,787.22 841.43,785.27"/>
    </edge>
    <edge id=":293695864_2" function="internal">
        <lane id=":293695864_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="847.95,792.18 847.10,791.01 846.99,790.13 847.64,789.51 849.04,789.17"/>
    </edge>
    <edge id=":293695864_3" function="internal">
        <lane id=":293695864_3_0" index="0" allow="delivery" speed="9.72" length="5.65" shape="844.47,786.25 844.62,786.86 845.43,787.54 846.91,788.31 849.04,789.17"/>
    </edge>
    <edge id=":293695864_4" function="internal">
        <lane id=":293695864_4_0" index="0" disallow="pedestrian" speed="13.89" length="7.59" shape="844.47,786.25 842.11,793.46"/>
    </edge>
    <edge id=":293695864_5" function="internal">
        <lane id=":293695864_5_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="844.47,786.25 843.34,787.15"/>
    </edge>
    <edge id=":293695864_9" function="internal">
        <lane id=":293695864_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="843.34,787.15 842.46,787.28 841.82,786.65 841.43,785.27"/>
    </edge>
    <edge id=":293695864_6" function="internal">
        <lane id=":293695864_6_0" index="0" disallow="pedestrian" speed="13.89" length="7.57" shape="839.07,792.46 841.43,785.27"/>
    </edge>
    <edge id=":293695864_7" function="internal">
        <lane id=":293695864_7_0" index="0" allow="delivery" speed="9.72" length="3.01" shape="839.07,792.46 840.46,789.94 840.57,789.86"/>
    </edge>
    <edge id=":293695864_8" function="internal">
        <lane id=":293695864_8_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="839.07,792.46 840.20,791.57"/>
    </edge>
    <edge id=":293695864_10" function="internal">
        <lane id=":293695864_10_0" index="0" allow="delivery" speed="9.72" length="8.98" shape="840.57,789.86 842.58,788.55 845.44,788.29 849.04,789.17"/>
    </edge>
    <edge id=":293695864_11" function="internal">
        <lane id=":293695864_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="840.20,791.57 841.09,791.44 841.72,792.07 842.11,793.46"/>
    </edge>
    <edge id=":293695883_0" function="internal">
        <lane id=":293695883_0_0" index="0" allow="pedestrian" speed="8.33" length="12.08" shape="1007.43,852.98 1006.37,849.65 1006.78,847.14 1008.69,845.46 1012.08,844.60"/>
    </edge>
    <edge id=":293695883_1" function="internal">
        <lane id=":293695883_1_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="1007.43,852.98 1007.63,851.55"/>
    </edge>
    <edge id=":293695883_5" function="internal">
        <lane id=":293695883_5_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="1007.63,851.55 1008.18,850.84 1009.07,850.85 1010.31,851.58"/>
    </edge>
    <edge id=":293695883_2" function="internal">
        <lane id=":293695883_2_0" index="0" allow="pedestrian" speed="8.33" length="5.48" shape="1012.42,847.78 1010.88,848.17 1010.02,848.94 1009.83,850.07 1010.31,851.58"/>
    </edge>
    <edge id=":293695883_3" function="internal">
        <lane id=":293695883_3_0" index="0" allow="pedestrian" speed="8.33" length="1.30" shape="1012.42,847.78 1011.26,847.18"/>
    </edge>
    <edge id=":293695883_6" function="internal">
        <lane id=":293695883_6_0" index="0" allow="pedestrian" speed="8.33" length="3.37" shape="1011.26,847.18 1011.14,847.12 1010.66,846.36 1010.97,845.53 1012.08,844.60"/>
    </edge>
    <edge id=":293695883_4" function="internal">
        <lane id=":293695883_4_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="1004.05,844.42 1004.94,845.56 1005.06,846.44 1004.43,847.07 1003.03,847.45"/>
    </edge>
    <edge id=":293696006_0" function="internal">
        <lane id=":293696006_0_0" index="0" allow="delivery" speed="5.56" length="5.06" shape="870.64,800.47 869.28,800.17 868.17,800.39 867.30,801.13 866.69,802.38"/>
    </edge>
    <edge id=":293696006_1" function="internal">
        <lane id=":293696006_1_0" index="0" allow="delivery" speed="5.56" length="9.42" shape="870.64,800.47 861.80,797.21"/>
    </edge>
    <edge id=":293696006_2" function="internal">
        <lane id=":293696006_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="870.64,800.47 869.80,799.30 869.70,798.41 870.36,797.80 871.76,797.47"/>
    </edge>
    <edge id=":293696006_3" function="internal">
        <lane id=":293696006_3_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="862.89,794.20 871.76,797.47"/>
    </edge>
    <edge id=":293696006_4" function="internal">
        <lane id=":293696006_4_0" index="0" allow="delivery" speed="5.56" length="10.20" shape="862.89,794.20 865.29,795.50 866.72,797.29 867.19,799.59 866.69,802.38"/>
    </edge>
    <edge id=":293696006_5" function="internal">
        <lane id=":293696006_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="862.89,794.20 863.75,795.36 863.85,796.25 863.20,796.87 861.80,797.21"/>
    </edge>
    <edge id=":293696006_6" function="internal">
        <lane id=":293696006_6_0" index="0" allow="delivery" speed="5.56" length="5.18" shape="863.65,801.41 863.91,799.96 863.69,798.78 862.99,797.86 861.80,797.21"/>
    </edge>
    <edge id=":293696006_7" function="internal">
        <lane id=":293696006_7_0" index="0" allow="delivery" speed="5.56" length="10.40" shape="863.65,801.41 864.90,798.83 866.67,797.31 868.96,796.86 871.76,797.47"/>
    </edge>
    <edge id=":293696006_8" function="internal">
        <lane id=":293696006_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="863.65,801.41 864.77,800.51 865.66,800.37 866.30,801.00 866.69,802.38"/>
    </edge>
    <edge id=":293696007_0" function="internal">
        <lane id=":293696007_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="855.09,838.68 853.96,839.58 853.08,839.72 852.44,839.09 852.04,837.71"/>
    </edge>
    <edge id=":293696007_1" function="internal">
        <lane id=":293696007_1_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="851.96,837.95 853.10,837.07 853.99,836.95 854.62,837.58 854.99,838.98"/>
    </edge>
    <edge id=":293696234_0" function="internal">
        <lane id=":293696234_0_0" index="0" allow="delivery" speed="5.56" length="5.01" shape="962.01,833.66 960.66,833.41 959.56,833.66 958.70,834.40 958.10,835.63"/>
    </edge>
    <edge id=":293696234_1" function="internal">
        <lane id=":293696234_1_0" index="0" allow="delivery" speed="5.56" length="9.40" shape="962.01,833.66 953.10,830.68"/>
    </edge>
    <edge id=":293696234_2" function="internal">
        <lane id=":293696234_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="962.01,833.66 961.13,832.52 961.01,831.64 961.64,831.01 963.03,830.63"/>
    </edge>
    <edge id=":293696234_3" function="internal">
        <lane id=":293696234_3_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="954.11,827.64 963.03,830.63"/>
    </edge>
    <edge id=":293696234_4" function="internal">
        <lane id=":293696234_4_0" index="0" allow="delivery" speed="5.56" length="10.17" shape="954.11,827.64 956.59,828.88 958.08,830.63 958.58,832.88 958.10,835.63"/>
    </edge>
    <edge id=":293696234_5" function="internal">
        <lane id=":293696234_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="954.11,827.64 955.00,828.78 955.12,829.67 954.49,830.30 953.10,830.68"/>
    </edge>
    <edge id=":293696234_6" function="internal">
        <lane id=":293696234_6_0" index="0" allow="delivery" speed="5.56" length="5.04" shape="955.05,834.64 955.30,833.27 955.05,832.16 954.32,831.29 953.10,830.68"/>
    </edge>
    <edge id=":293696234_7" function="internal">
        <lane id=":293696234_7_0" index="0" allow="delivery" speed="5.56" length="10.21" shape="955.05,834.64 956.29,832.13 958.03,830.62 960.28,830.12 963.03,830.63"/>
    </edge>
    <edge id=":293696234_8" function="internal">
        <lane id=":293696234_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="955.05,834.64 956.19,833.75 957.07,833.62 957.71,834.25 958.10,835.63"/>
    </edge>
    <edge id=":293696352_0" function="internal">
        <lane id=":293696352_0_0" index="0" allow="delivery" speed="5.56" length="5.09" shape="938.11,907.62 936.74,907.32 935.62,907.55 934.77,908.30 934.19,909.59"/>
    </edge>
    <edge id=":293696352_1" function="internal">
        <lane id=":293696352_1_0" index="0" allow="delivery" speed="5.56" length="10.26" shape="938.11,907.62 935.58,906.26 934.03,904.46 933.48,902.23 933.93,899.55"/>
    </edge>
    <edge id=":293696352_2" function="internal">
        <lane id=":293696352_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="938.11,907.62 937.27,906.45 937.18,905.56 937.84,904.96 939.24,904.63"/>
    </edge>
    <edge id=":293696352_3" function="internal">
        <lane id=":293696352_3_0" index="0" allow="delivery" speed="5.56" length="5.27" shape="936.97,900.54 936.76,901.88 937.07,903.00 937.90,903.92 939.24,904.63"/>
    </edge>
    <edge id=":293696352_4" function="internal">
        <lane id=":293696352_4_0" index="0" allow="delivery" speed="5.56" length="9.46" shape="936.97,900.54 934.19,909.59"/>
    </edge>
    <edge id=":293696352_5" function="internal">
        <lane id=":293696352_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="936.97,900.54 935.84,901.44 934.96,901.57 934.32,900.94 933.93,899.55"/>
    </edge>
    <edge id=":293696352_6" function="internal">
        <lane id=":293696352_6_0" index="0" allow="delivery" speed="5.56" length="9.56" shape="931.12,908.69 933.93,899.55"/>
    </edge>
    <edge id=":293696352_7" function="internal">
        <lane id=":293696352_7_0" index="0" allow="delivery" speed="5.56" length="10.55" shape="931.12,908.69 932.33,906.03 934.08,904.47 936.39,904.00 939.24,904.63"/>
    </edge>
    <edge id=":293696352_8" function="internal">
        <lane id=":293696352_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="931.12,908.69 932.22,907.76 933.10,907.60 933.76,908.21 934.19,909.59"/>
    </edge>
    <edge id=":293696354_0" function="internal">
        <lane id=":293696354_0_0" index="0" allow="delivery" speed="5.56" length="9.55" shape="970.10,912.83 966.80,921.79"/>
    </edge>
    <edge id=":293696354_1" function="internal">
        <lane id=":293696354_1_0" index="0" allow="delivery" speed="5.56" length="10.27" shape="970.10,912.83 968.80,915.33 967.01,916.80 964.74,917.23 961.98,916.61"/>
    </edge>
    <edge id=":293696354_2" function="internal">
        <lane id=":293696354_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="970.10,912.83 968.95,913.69 968.06,913.81 967.44,913.16 967.08,911.77"/>
    </edge>
    <edge id=":293696354_3" function="internal">
        <lane id=":293696354_3_0" index="0" allow="delivery" speed="5.56" length="5.03" shape="963.11,913.62 964.46,913.92 965.57,913.71 966.44,912.99 967.08,911.77"/>
    </edge>
    <edge id=":293696354_4" function="internal">
        <lane id=":293696354_4_0" index="0" allow="delivery" speed="5.56" length="10.24" shape="963.11,913.62 965.58,914.97 967.02,916.79 967.42,919.06 966.80,921.79"/>
    </edge>
    <edge id=":293696354_5" function="internal">
        <lane id=":293696354_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="963.11,913.62 963.95,914.79 964.04,915.68 963.38,916.29 961.98,916.61"/>
    </edge>
    <edge id=":293696354_6" function="internal">
        <lane id=":293696354_6_0" index="0" allow="delivery" speed="5.56" length="5.05" shape="963.81,920.63 964.12,919.29 963.92,918.18 963.20,917.28 961.98,916.61"/>
    </edge>
    <edge id=":293696354_7" function="internal">
        <lane id=":293696354_7_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="963.81,920.63 967.08,911.77"/>
    </edge>
    <edge id=":293696354_8" function="internal">
        <lane id=":293696354_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="963.81,920.63 964.99,919.80 965.88,919.72 966.48,920.38 966.80,921.79"/>
    </edge>
    <edge id=":293696356_0" function="internal">
        <lane id=":293696356_0_0" index="0" allow="delivery" speed="5.56" length="5.06" shape="946.74,941.67 945.36,941.42 944.26,941.67 943.42,942.44 942.85,943.71"/>
    </edge>
    <edge id=":293696356_1" function="internal">
        <lane id=":293696356_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="946.74,941.67 945.86,940.53 945.73,939.64 946.37,939.01 947.76,938.64"/>
    </edge>
    <edge id=":293696356_2" function="internal">
        <lane id=":293696356_2_0" index="0" allow="pedestrian" speed="2.78" length="5.16" shape="942.08,935.70 941.99,937.29 941.45,938.12 940.46,938.18 939.03,937.49"/>
    </edge>
    <edge id=":293696356_3" function="internal">
        <lane id=":293696356_3_0" index="0" allow="delivery" speed="5.56" length="10.40" shape="939.77,942.83 940.95,940.21 942.67,938.64 944.94,938.12 947.76,938.64"/>
    </edge>
    <edge id=":293696356_4" function="internal">
        <lane id=":293696356_4_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="939.77,942.83 940.87,941.89 941.75,941.73 942.41,942.33 942.85,943.71"/>
    </edge>
    <edge id=":293696357_0" function="internal">
        <lane id=":293696357_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.10" shape="927.44,999.28 918.98,995.95"/>
    </edge>
    <edge id=":293696357_1" function="internal">
        <lane id=":293696357_1_0" index="0" allow="delivery" speed="6.95" length="2.68" shape="927.44,999.28 925.22,997.79"/>
    </edge>
    <edge id=":293696357_2" function="internal">
        <lane id=":293696357_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="927.44,999.28 926.65,998.08"/>
    </edge>
    <edge id=":293696357_9" function="internal">
        <lane id=":293696357_9_0" index="0" allow="delivery" speed="6.95" length="8.98" shape="925.22,997.79 924.03,995.61 923.87,992.76 924.74,989.22"/>
    </edge>
    <edge id=":293696357_10" function="internal">
        <lane id=":293696357_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="926.65,998.08 926.59,997.18 927.27,996.60 928.68,996.33"/>
    </edge>
    <edge id=":293696357_3" function="internal">
        <lane id=":293696357_3_0" index="0" allow="delivery" speed="6.95" length="6.74" shape="927.76,990.30 927.16,992.51 927.11,994.26 927.62,995.53 928.68,996.33"/>
    </edge>
    <edge id=":293696357_4" function="internal">
        <lane id=":293696357_4_0" index="0" allow="delivery" speed="6.95" length="11.87" shape="927.76,990.30 926.15,993.60 924.15,995.64 921.76,996.42 918.98,995.95"/>
    </edge>
    <edge id=":293696357_5" function="internal">
        <lane id=":293696357_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="927.76,990.30 926.60,991.16 925.71,991.26 925.09,990.62 924.74,989.22"/>
    </edge>
    <edge id=":293696357_6" function="internal">
        <lane id=":293696357_6_0" index="0" allow="delivery" speed="6.95" length="6.71" shape="920.08,992.95 921.47,993.12 922.72,992.56 923.81,991.26 924.74,989.22"/>
    </edge>
    <edge id=":293696357_7" function="internal">
        <lane id=":293696357_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.24" shape="920.08,992.95 928.68,996.33"/>
    </edge>
    <edge id=":293696357_8" function="internal">
        <lane id=":293696357_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="920.08,992.95 920.93,994.12"/>
    </edge>
    <edge id=":293696357_11" function="internal">
        <lane id=":293696357_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="920.93,994.12 921.03,995.01 920.38,995.62 918.98,995.95"/>
    </edge>
    <edge id=":293696530_0" function="internal">
        <lane id=":293696530_0_0" index="0" allow="delivery" speed="9.72" length="6.75" shape="816.47,887.45 814.25,886.94 812.53,887.00 811.30,887.61 810.57,888.79"/>
    </edge>
    <edge id=":293696530_1" function="internal">
        <lane id=":293696530_1_0" index="0" allow="delivery" speed="9.72" length="11.94" shape="816.47,887.45 813.10,885.95 810.99,884.01 810.14,881.63 810.55,878.81"/>
    </edge>
    <edge id=":293696530_2" function="internal">
        <lane id=":293696530_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="816.47,887.45 815.57,886.33 815.43,885.44 816.05,884.80 817.44,884.40"/>
    </edge>
    <edge id=":293696530_3" function="internal">
        <lane id=":293696530_3_0" index="0" allow="delivery" speed="9.72" length="6.74" shape="813.58,879.84 813.43,881.25 814.03,882.48 815.37,883.53 817.44,884.40"/>
    </edge>
    <edge id=":293696530_4" function="internal">
        <lane id=":293696530_4_0" index="0" disallow="pedestrian" speed="13.89" length="9.44" shape="813.58,879.84 810.57,888.79"/>
    </edge>
    <edge id=":293696530_5" function="internal">
        <lane id=":293696530_5_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="813.58,879.84 812.43,880.72"/>
    </edge>
    <edge id=":293696530_9" function="internal">
        <lane id=":293696530_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="812.43,880.72 811.55,880.84 810.92,880.20 810.55,878.81"/>
    </edge>
    <edge id=":293696530_6" function="internal">
        <lane id=":293696530_6_0" index="0" disallow="pedestrian" speed="13.89" length="9.47" shape="807.53,887.78 810.55,878.81"/>
    </edge>
    <edge id=":293696530_7" function="internal">
        <lane id=":293696530_7_0" index="0" allow="delivery" speed="9.72" length="2.96" shape="807.53,887.78 808.88,885.35 809.03,885.25"/>
    </edge>
    <edge id=":293696530_8" function="internal">
        <lane id=":293696530_8_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="807.53,887.78 808.67,886.89"/>
    </edge>
    <edge id=":293696530_10" function="internal">
        <lane id=":293696530_10_0" index="0" allow="delivery" speed="9.72" length="8.88" shape="809.03,885.25 810.99,883.98 813.84,883.66 817.44,884.40"/>
    </edge>
    <edge id=":293696530_11" function="internal">
        <lane id=":293696530_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="808.67,886.89 809.55,886.77 810.19,887.40 810.57,888.79"/>
    </edge>
    <edge id=":293696556_0" function="internal">
        <lane id=":293696556_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="852.90,899.44 852.03,898.29 851.91,897.40 852.55,896.78 853.95,896.42"/>
    </edge>
    <edge id=":293696556_1" function="internal">
        <lane id=":293696556_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="853.96,896.42 854.85,897.56 854.97,898.44 854.34,899.08 852.95,899.46"/>
    </edge>
    <edge id=":293696558_0" function="internal">
        <lane id=":293696558_0_0" index="0" allow="delivery" speed="5.56" length="9.34" shape="830.83,892.10 821.95,889.20"/>
    </edge>
    <edge id=":293696558_1" function="internal">
        <lane id=":293696558_1_0" index="0" allow="delivery" speed="5.56" length="10.16" shape="830.83,892.10 828.34,890.86 826.85,889.12 826.35,886.88 826.84,884.14"/>
    </edge>
    <edge id=":293696558_2" function="internal">
        <lane id=":293696558_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="830.83,892.10 829.95,890.96 829.82,890.08 830.45,889.45 831.84,889.06"/>
    </edge>
    <edge id=":293696558_3" function="internal">
        <lane id=":293696558_3_0" index="0" allow="delivery" speed="5.56" length="5.00" shape="829.88,885.15 829.64,886.49 829.88,887.60 830.62,888.45 831.84,889.06"/>
    </edge>
    <edge id=":293696558_4" function="internal">
        <lane id=":293696558_4_0" index="0" allow="delivery" speed="5.56" length="10.13" shape="829.88,885.15 828.64,887.63 826.91,889.14 824.68,889.66 821.95,889.20"/>
    </edge>
    <edge id=":293696558_5" function="internal">
        <lane id=":293696558_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="829.88,885.15 828.74,886.03 827.86,886.16 827.22,885.53 826.84,884.14"/>
    </edge>
    <edge id=":293696558_6" function="internal">
        <lane id=":293696558_6_0" index="0" allow="delivery" speed="5.56" length="5.01" shape="822.92,886.16 824.27,886.38 825.37,886.12 826.23,885.37 826.84,884.14"/>
    </edge>
    <edge id=":293696558_7" function="internal">
        <lane id=":293696558_7_0" index="0" allow="delivery" speed="5.56" length="9.38" shape="822.92,886.16 831.84,889.06"/>
    </edge>
    <edge id=":293696558_8" function="internal">
        <lane id=":293696558_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="822.92,886.16 823.82,887.28 823.96,888.17 823.34,888.81 821.95,889.20"/>
    </edge>
    <edge id=":293696602_0" function="internal">
        <lane id=":293696602_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="858.93,881.91 859.82,883.04 859.95,883.93 859.32,884.56 857.93,884.95"/>
    </edge>
    <edge id=":296893556_0" function="internal">
        <lane id=":296893556_0_0" index="0" allow="delivery" speed="6.95" length="7.71" shape="376.63,514.39 375.73,511.66 374.78,509.72 373.77,508.56 372.70,508.17"/>
    </edge>
    <edge id=":296893556_1" function="internal">
        <lane id=":296893556_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="376.63,514.39 377.08,513.02 377.74,512.42 378.62,512.59 379.71,513.53"/>
    </edge>
    <edge id=":296893556_2" function="internal">
        <lane id=":296893556_2_0" index="0" allow="delivery" speed="6.95" length="5.73" shape="379.37,508.09 378.95,508.44 378.87,509.46 379.12,511.16 379.71,513.53"/>
    </edge>
    <edge id=":296893556_3" function="internal">
        <lane id=":296893556_3_0" index="0" disallow="pedestrian" speed="8.33" length="6.66" shape="379.37,508.09 372.70,508.17"/>
    </edge>
    <edge id=":296924344_0" function="internal">
        <lane id=":296924344_0_0" index="0" disallow="all" speed="11.11" length="15.52" shape="612.37,773.33 615.27,771.19 618.39,769.43 621.16,766.97 623.00,762.72"/>
    </edge>
    <edge id=":296924344_1" function="internal">
        <lane id=":296924344_1_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="612.37,773.33 613.78,773.03 614.63,773.30 614.93,774.14 614.66,775.56"/>
    </edge>
    <edge id=":296924344_2" function="internal">
        <lane id=":296924344_2_0" index="0" disallow="all" speed="11.11" length="11.71" shape="620.11,777.75 620.47,773.96 619.68,772.34 617.75,772.87 614.66,775.56"/>
    </edge>
    <edge id=":296924344_3" function="internal">
        <lane id=":296924344_3_0" index="0" disallow="pedestrian" speed="13.89" length="15.26" shape="620.11,777.75 623.00,762.72"/>
        <lane id=":296924344_3_1" index="1" disallow="pedestrian" speed="13.89" length="15.26" shape="623.25,778.35 626.12,763.40"/>
    </edge>
    <edge id=":307961022_0" function="internal">
        <lane id=":307961022_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="850.11,917.02 849.06,918.01 848.19,918.22 847.50,917.65 846.99,916.30"/>
    </edge>
    <edge id=":307961027_0" function="internal">
        <lane id=":307961027_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="816.36,730.16 815.55,728.97 815.48,728.08 816.15,727.49 817.56,727.20"/>
    </edge>
    <edge id=":339975562_0" function="internal">
        <lane id=":339975562_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="964.02,565.16 964.55,566.50 964.43,567.39 963.65,567.82 962.20,567.80"/>
    </edge>
    <edge id=":34673586_0" function="internal">
        <lane id=":34673586_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.29" shape="186.49,621.80 186.79,621.83"/>
        <lane id=":34673586_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.29" shape="186.23,624.99 186.50,625.02"/>
    </edge>
    <edge id=":34677652_0" function="internal">
        <lane id=":34677652_0_0" index="0" disallow="pedestrian" speed="8.33" length="15.67" shape="590.41,862.35 574.85,860.48"/>
    </edge>
    <edge id=":34677652_1" function="internal">
        <lane id=":34677652_1_0" index="0" disallow="pedestrian" speed="8.33" length="15.99" shape="590.41,862.35 587.48,861.36 584.82,859.11 582.45,855.61 580.36,850.86"/>
    </edge>
    <edge id=":34677652_2" function="internal">
        <lane id=":34677652_2_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="590.41,862.35 589.31,861.42 589.01,860.57 589.50,859.83 590.79,859.17"/>
    </edge>
    <edge id=":34677652_3" function="internal">
        <lane id=":34677652_3_0" index="0" disallow="pedestrian" speed="8.33" length="12.48" shape="583.37,849.77 585.05,853.70 586.84,856.57 588.75,858.40 590.79,859.17"/>
    </edge>
    <edge id=":34677652_4" function="internal">
        <lane id=":34677652_4_0" index="0" disallow="pedestrian" speed="8.33" length="18.18" shape="583.37,849.77 584.51,855.05 583.47,858.59 580.25,860.40 574.85,860.48"/>
    </edge>
    <edge id=":34677652_5" function="internal">
        <lane id=":34677652_5_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="583.37,849.77 583.03,851.17 582.41,851.82 581.52,851.72 580.36,850.86"/>
    </edge>
    <edge id=":34677652_6" function="internal">
        <lane id=":34677652_6_0" index="0" disallow="pedestrian" speed="8.33" length="10.93" shape="575.24,857.30 578.48,857.25 580.42,856.16 581.05,854.03 580.36,850.86"/>
    </edge>
    <edge id=":34677652_7" function="internal">
        <lane id=":34677652_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.66" shape="575.24,857.30 590.79,859.17"/>
    </edge>
    <edge id=":34677652_8" function="internal">
        <lane id=":34677652_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="575.24,857.30 576.33,858.24 576.63,859.08 576.14,859.83 574.85,860.48"/>
    </edge>
    <edge id=":34677659_0" function="internal">
        <lane id=":34677659_0_0" index="0" allow="delivery" speed="6.95" length="6.89" shape="554.38,775.10 553.62,773.80 552.39,773.16 550.68,773.17 548.49,773.85"/>
    </edge>
    <edge id=":34677659_1" function="internal">
        <lane id=":34677659_1_0" index="0" disallow="pedestrian" speed="8.33" length="8.56" shape="554.38,775.10 553.58,772.68 553.08,771.00 552.79,769.29 552.62,766.77"/>
    </edge>
    <edge id=":34677659_2" function="internal">
        <lane id=":34677659_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="554.38,775.10 554.78,773.71"/>
    </edge>
    <edge id=":34677659_9" function="internal">
        <lane id=":34677659_9_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="554.78,773.71 555.42,773.09 556.30,773.23 557.43,774.13"/>
    </edge>
    <edge id=":34677659_3" function="internal">
        <lane id=":34677659_3_0" index="0" disallow="pedestrian" speed="8.33" length="7.70" shape="555.82,766.64 555.97,768.91 556.25,770.45 556.71,771.96 557.43,774.13"/>
    </edge>
    <edge id=":34677659_4" function="internal">
        <lane id=":34677659_4_0" index="0" allow="delivery" speed="6.95" length="2.23" shape="555.82,766.64 555.42,768.63 555.30,768.79"/>
    </edge>
    <edge id=":34677659_5" function="internal">
        <lane id=":34677659_5_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="555.82,766.64 555.07,767.87"/>
    </edge>
    <edge id=":34677659_10" function="internal">
        <lane id=":34677659_10_0" index="0" allow="delivery" speed="6.95" length="8.64" shape="555.30,768.79 554.07,770.49 551.76,772.23 548.49,773.85"/>
    </edge>
    <edge id=":34677659_11" function="internal">
        <lane id=":34677659_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="555.07,767.87 554.29,768.30 553.47,767.93 552.62,766.77"/>
    </edge>
    <edge id=":34677659_6" function="internal">
        <lane id=":34677659_6_0" index="0" allow="delivery" speed="6.95" length="7.03" shape="547.26,770.90 549.64,769.79 551.32,768.74 552.32,767.73 552.62,766.77"/>
    </edge>
    <edge id=":34677659_7" function="internal">
        <lane id=":34677659_7_0" index="0" allow="delivery" speed="6.95" length="12.35" shape="547.26,770.90 550.93,769.84 553.84,770.03 556.01,771.46 557.43,774.13"/>
    </edge>
    <edge id=":34677659_8" function="internal">
        <lane id=":34677659_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="547.26,770.90 548.68,771.18 549.36,771.76 549.29,772.65 548.49,773.85"/>
    </edge>
    <edge id=":34677711_0" function="internal">
        <lane id=":34677711_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.97" shape="531.76,352.03 531.09,349.27 529.72,347.63 527.64,347.10 524.86,347.70"/>
    </edge>
    <edge id=":34677711_1" function="internal">
        <lane id=":34677711_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.63" shape="531.76,352.03 530.65,337.44"/>
    </edge>
    <edge id=":34677711_2" function="internal">
        <lane id=":34677711_2_0" index="0" disallow="all" speed="8.33" length="4.69" shape="531.76,352.03 531.96,347.35"/>
    </edge>
    <edge id=":34677711_3" function="internal">
        <lane id=":34677711_3_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="531.76,352.03 532.44,350.76"/>
    </edge>
    <edge id=":34677711_16" function="internal">
        <lane id=":34677711_16_0" index="0" disallow="all" speed="8.33" length="11.30" shape="531.96,347.35 533.66,344.63 536.84,343.90 541.51,345.14"/>
    </edge>
    <edge id=":34677711_17" function="internal">
        <lane id=":34677711_17_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="532.44,350.76 533.20,350.29 534.03,350.61 534.94,351.73"/>
    </edge>
    <edge id=":34677711_4" function="internal">
        <lane id=":34677711_4_0" index="0" disallow="all" speed="8.33" length="8.66" shape="540.30,348.10 537.74,347.41 535.99,347.79 535.06,349.23 534.94,351.73"/>
    </edge>
    <edge id=":34677711_5" function="internal">
        <lane id=":34677711_5_0" index="0" disallow="all" speed="8.33" length="15.91" shape="540.30,348.10 536.95,346.86 533.56,346.19 529.68,346.37 524.86,347.70"/>
    </edge>
    <edge id=":34677711_6" function="internal">
        <lane id=":34677711_6_0" index="0" disallow="all" speed="8.33" length="15.18" shape="540.30,348.10 536.20,346.00 533.22,343.52 531.37,340.67 530.65,337.44"/>
    </edge>
    <edge id=":34677711_7" function="internal">
        <lane id=":34677711_7_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="540.30,348.10 539.49,346.91 539.43,346.01 540.10,345.43 541.51,345.14"/>
    </edge>
    <edge id=":34677711_8" function="internal">
        <lane id=":34677711_8_0" index="0" disallow="all" speed="8.33" length="11.56" shape="533.85,337.29 534.41,339.58 535.88,341.65 538.24,343.50 541.51,345.14"/>
    </edge>
    <edge id=":34677711_9" function="internal">
        <lane id=":34677711_9_0" index="0" disallow="pedestrian" speed="8.33" length="14.48" shape="533.85,337.29 534.94,351.73"/>
    </edge>
    <edge id=":34677711_10" function="internal">
        <lane id=":34677711_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.29" shape="533.85,337.29 533.41,340.56"/>
    </edge>
    <edge id=":34677711_11" function="internal">
        <lane id=":34677711_11_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="533.85,337.29 533.10,338.53"/>
    </edge>
    <edge id=":34677711_18" function="internal">
        <lane id=":34677711_18_0" index="0" disallow="pedestrian" speed="8.33" length="11.47" shape="533.41,340.56 531.76,343.38 528.91,345.76 524.86,347.70"/>
    </edge>
    <edge id=":34677711_19" function="internal">
        <lane id=":34677711_19_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="533.10,338.53 532.32,338.97 531.50,338.60 530.65,337.44"/>
    </edge>
    <edge id=":34677711_12" function="internal">
        <lane id=":34677711_12_0" index="0" disallow="pedestrian" speed="8.33" length="10.71" shape="523.75,344.70 526.85,343.26 529.03,341.57 530.30,339.63 530.65,337.44"/>
    </edge>
    <edge id=":34677711_13" function="internal">
        <lane id=":34677711_13_0" index="0" disallow="all" speed="8.33" length="18.27" shape="523.75,344.70 529.40,343.20 534.03,343.05 537.96,343.84 541.51,345.14"/>
    </edge>
    <edge id=":34677711_14" function="internal">
        <lane id=":34677711_14_0" index="0" disallow="pedestrian" speed="8.33" length="16.17" shape="523.75,344.70 528.26,343.73 531.63,344.58 533.86,347.25 534.94,351.73"/>
    </edge>
    <edge id=":34677711_15" function="internal">
        <lane id=":34677711_15_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="523.75,344.70 525.16,345.03 525.81,345.64 525.71,346.53 524.86,347.70"/>
    </edge>
    <edge id=":34677731_0" function="internal">
        <lane id=":34677731_0_0" index="0" disallow="all" speed="8.33" length="7.66" shape="382.72,405.00 381.97,402.91 380.83,401.51 379.29,400.79 377.36,400.76"/>
    </edge>
    <edge id=":34677731_1" function="internal">
        <lane id=":34677731_1_0" index="0" disallow="all" speed="8.33" length="17.91" shape="382.72,405.00 382.11,401.40 381.95,397.57 382.29,393.01 383.15,387.22"/>
    </edge>
    <edge id=":34677731_2" function="internal">
        <lane id=":34677731_2_0" index="0" disallow="all" speed="8.33" length="17.07" shape="382.72,405.00 382.69,401.38 384.33,398.18 387.64,395.40 392.63,393.04"/>
    </edge>
    <edge id=":34677731_3" function="internal">
        <lane id=":34677731_3_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="382.72,405.00 383.24,403.65 383.93,403.09 384.80,403.30 385.84,404.29"/>
    </edge>
    <edge id=":34677731_4" function="internal">
        <lane id=":34677731_4_0" index="0" disallow="all" speed="8.33" length="12.43" shape="393.74,396.04 389.87,397.80 387.26,399.77 385.92,401.93 385.84,404.29"/>
    </edge>
    <edge id=":34677731_5" function="internal">
        <lane id=":34677731_5_0" index="0" disallow="pedestrian" speed="8.33" length="17.11" shape="393.74,396.04 388.99,397.85 385.71,399.05 382.35,399.92 377.36,400.76"/>
    </edge>
    <edge id=":34677731_6" function="internal">
        <lane id=":34677731_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.94" shape="393.74,396.04 388.92,397.12"/>
    </edge>
    <edge id=":34677731_7" function="internal">
        <lane id=":34677731_7_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="393.74,396.04 392.34,395.70"/>
    </edge>
    <edge id=":34677731_16" function="internal">
        <lane id=":34677731_16_0" index="0" disallow="pedestrian" speed="8.33" length="13.88" shape="388.92,397.12 388.23,397.28 384.62,396.22 382.93,392.87 383.15,387.22"/>
    </edge>
    <edge id=":34677731_17" function="internal">
        <lane id=":34677731_17_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="392.34,395.70 391.69,395.09 391.78,394.20 392.63,393.04"/>
    </edge>
    <edge id=":34677731_8" function="internal">
        <lane id=":34677731_8_0" index="0" disallow="pedestrian" speed="8.33" length="11.24" shape="386.31,387.77 386.17,391.14 387.18,393.15 389.34,393.78 392.63,393.04"/>
    </edge>
    <edge id=":34677731_9" function="internal">
        <lane id=":34677731_9_0" index="0" disallow="all" speed="8.33" length="16.65" shape="386.31,387.77 385.48,393.10 385.13,397.25 385.25,400.80 385.84,404.29"/>
    </edge>
    <edge id=":34677731_10" function="internal">
        <lane id=":34677731_10_0" index="0" disallow="pedestrian" speed="8.33" length="16.82" shape="386.31,387.77 384.97,393.08 383.03,397.02 380.49,399.57 377.36,400.76"/>
    </edge>
    <edge id=":34677731_11" function="internal">
        <lane id=":34677731_11_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="386.31,387.77 385.31,388.81 384.46,389.07 383.74,388.54 383.15,387.22"/>
    </edge>
    <edge id=":34677731_12" function="internal">
        <lane id=":34677731_12_0" index="0" disallow="pedestrian" speed="8.33" length="12.81" shape="376.90,397.59 379.01,396.70 380.75,394.67 382.13,391.51 383.15,387.22"/>
    </edge>
    <edge id=":34677731_13" function="internal">
        <lane id=":34677731_13_0" index="0" disallow="pedestrian" speed="8.33" length="16.43" shape="376.90,397.59 381.70,396.78 384.93,395.94 388.07,394.78 392.63,393.04"/>
    </edge>
    <edge id=":34677731_14" function="internal">
        <lane id=":34677731_14_0" index="0" disallow="all" speed="8.33" length="3.39" shape="376.90,397.59 380.15,397.62 380.28,397.68"/>
    </edge>
    <edge id=":34677731_15" function="internal">
        <lane id=":34677731_15_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="376.90,397.59 378.21,398.21"/>
    </edge>
    <edge id=":34677731_18" function="internal">
        <lane id=":34677731_18_0" index="0" disallow="all" speed="8.33" length="9.13" shape="380.28,397.68 382.73,398.75 384.63,400.97 385.84,404.29"/>
    </edge>
    <edge id=":34677731_19" function="internal">
        <lane id=":34677731_19_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="378.21,398.21 378.72,398.95 378.43,399.79 377.36,400.76"/>
    </edge>
    <edge id=":34677738_0" function="internal">
        <lane id=":34677738_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="393.07,329.90 394.07,328.85 394.92,328.59 395.64,329.12 396.23,330.44"/>
    </edge>
    <edge id=":348042902_0" function="internal">
        <lane id=":348042902_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="994.86,898.57 993.68,899.40 992.79,899.49 992.18,898.82 991.87,897.42"/>
    </edge>
    <edge id=":348042902_1" function="internal">
        <lane id=":348042902_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="989.93,898.37 990.85,899.48 991.01,900.36 990.40,901.02 989.02,901.44"/>
    </edge>
    <edge id=":34814866_0" function="internal">
        <lane id=":34814866_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.36" shape="985.46,405.48 983.07,404.45 981.00,404.47 979.22,405.55 977.75,407.70"/>
    </edge>
    <edge id=":34814866_1" function="internal">
        <lane id=":34814866_1_0" index="0" disallow="pedestrian" speed="8.33" length="16.34" shape="985.46,405.48 971.56,396.88"/>
    </edge>
    <edge id=":34814866_2" function="internal">
        <lane id=":34814866_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.16" shape="985.46,405.48 982.31,402.83 980.50,399.59 980.02,395.77 980.89,391.37"/>
    </edge>
    <edge id=":34814866_3" function="internal">
        <lane id=":34814866_3_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="985.46,405.48 984.86,404.17 984.94,403.28 985.70,402.81 987.14,402.76"/>
    </edge>
    <edge id=":34814866_4" function="internal">
        <lane id=":34814866_4_0" index="0" disallow="pedestrian" speed="8.33" length="11.85" shape="983.93,392.37 983.27,395.64 983.59,398.46 984.88,400.84 987.14,402.76"/>
    </edge>
    <edge id=":34814866_5" function="internal">
        <lane id=":34814866_5_0" index="0" disallow="pedestrian" speed="8.33" length="16.55" shape="983.93,392.37 982.40,397.03 981.25,400.20 979.90,403.28 977.75,407.70"/>
    </edge>
    <edge id=":34814866_6" function="internal">
        <lane id=":34814866_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.01" shape="983.93,392.37 981.92,396.45 979.18,398.56 975.73,398.70 971.56,396.88"/>
    </edge>
    <edge id=":34814866_7" function="internal">
        <lane id=":34814866_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="983.93,392.37 982.80,393.26 981.91,393.39 981.28,392.76 980.89,391.37"/>
    </edge>
    <edge id=":34814866_8" function="internal">
        <lane id=":34814866_8_0" index="0" disallow="pedestrian" speed="8.33" length="9.89" shape="973.25,394.16 975.83,395.28 977.96,395.20 979.65,393.89 980.89,391.37"/>
    </edge>
    <edge id=":34814866_9" function="internal">
        <lane id=":34814866_9_0" index="0" disallow="pedestrian" speed="8.33" length="16.34" shape="973.25,394.16 987.14,402.76"/>
    </edge>
    <edge id=":34814866_10" function="internal">
        <lane id=":34814866_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.93" shape="973.25,394.16 976.74,396.99 978.65,400.20 978.99,403.76 977.75,407.70"/>
    </edge>
    <edge id=":34814866_11" function="internal">
        <lane id=":34814866_11_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="973.25,394.16 973.85,395.47 973.77,396.36 973.01,396.83 971.56,396.88"/>
    </edge>
    <edge id=":34814866_12" function="internal">
        <lane id=":34814866_12_0" index="0" disallow="pedestrian" speed="8.33" length="11.13" shape="974.88,406.28 975.71,403.58 975.44,401.12 974.05,398.88 971.56,396.88"/>
    </edge>
    <edge id=":34814866_13" function="internal">
        <lane id=":34814866_13_0" index="0" disallow="pedestrian" speed="8.33" length="16.10" shape="974.88,406.28 976.97,401.98 978.28,398.99 979.40,395.91 980.89,391.37"/>
    </edge>
    <edge id=":34814866_14" function="internal">
        <lane id=":34814866_14_0" index="0" disallow="pedestrian" speed="8.33" length="14.89" shape="974.88,406.28 977.22,402.87 980.04,401.15 983.35,401.11 987.14,402.76"/>
    </edge>
    <edge id=":34814866_15" function="internal">
        <lane id=":34814866_15_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="974.88,406.28 976.13,405.56 977.02,405.55 977.56,406.27 977.75,407.70"/>
    </edge>
    <edge id=":34814874_0" function="internal">
        <lane id=":34814874_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="802.33,292.25 801.72,290.94 801.79,290.05 802.55,289.57 803.99,289.51"/>
    </edge>
    <edge id=":35510535_0" function="internal">
        <lane id=":35510535_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="307.59,407.22 306.33,406.52 305.87,405.76 306.20,404.93 307.33,404.04"/>
    </edge>
    <edge id=":35651461_0" function="internal">
        <lane id=":35651461_0_0" index="0" disallow="pedestrian" speed="8.33" length="8.76" shape="543.54,508.51 543.04,506.24 541.90,504.63 540.12,503.68 537.70,503.39"/>
    </edge>
    <edge id=":35651461_1" function="internal">
        <lane id=":35651461_1_0" index="0" disallow="pedestrian" speed="8.33" length="8.81" shape="543.54,508.51 542.94,499.72"/>
    </edge>
    <edge id=":35651461_2" function="internal">
        <lane id=":35651461_2_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="543.54,508.51 544.25,507.26 545.03,506.81 545.85,507.15 546.73,508.30"/>
    </edge>
    <edge id=":35651461_3" function="internal">
        <lane id=":35651461_3_0" index="0" disallow="pedestrian" speed="8.33" length="8.81" shape="546.14,499.50 546.73,508.30"/>
    </edge>
    <edge id=":35651461_4" function="internal">
        <lane id=":35651461_4_0" index="0" disallow="pedestrian" speed="8.33" length="10.23" shape="546.14,499.50 545.71,501.15 544.16,502.35 541.49,503.09 537.70,503.39"/>
    </edge>
    <edge id=":35651461_5" function="internal">
        <lane id=":35651461_5_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="546.14,499.50 545.42,500.76 544.65,501.21 543.82,500.86 542.94,499.72"/>
    </edge>
    <edge id=":363611097_0" function="internal">
        <lane id=":363611097_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="317.03,517.14 315.59,517.16 314.81,516.72 314.69,515.84 315.23,514.50"/>
    </edge>
    <edge id=":36745051_0" function="internal">
        <lane id=":36745051_0_0" index="0" allow="rail_urban" speed="20.84" length="3.01" shape="1138.92,609.43 1141.43,611.09"/>
    </edge>
    <edge id=":36745051_1" function="internal">
        <lane id=":36745051_1_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="1138.92,609.43 1139.49,610.75 1139.39,611.64 1138.62,612.09 1137.18,612.11"/>
    </edge>
    <edge id=":36745051_2" function="internal">
        <lane id=":36745051_2_0" index="0" allow="rail_urban" speed="27.78" length="2.98" shape="1138.92,609.43 1141.43,611.09"/>
        <lane id=":36745051_2_1" index="1" allow="rail_urban" speed="27.78" length="2.98" shape="1137.18,612.11 1139.64,613.74"/>
    </edge>
    <edge id=":36745051_4" function="internal">
        <lane id=":36745051_4_0" index="0" allow="rail_urban" speed="0.01" length="0.10" shape="1137.18,612.11 1137.18,612.11"/>
    </edge>
    <edge id=":36854115_0" function="internal">
        <lane id=":36854115_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.34" shape="882.35,673.85 879.37,682.71"/>
    </edge>
    <edge id=":36854115_1" function="internal">
        <lane id=":36854115_1_0" index="0" allow="delivery" speed="6.95" length="2.85" shape="882.35,673.85 881.00,676.20 880.88,676.27"/>
    </edge>
    <edge id=":36854115_2" function="internal">
        <lane id=":36854115_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="882.35,673.85 881.21,674.73"/>
    </edge>
    <edge id=":36854115_9" function="internal">
        <lane id=":36854115_9_0" index="0" allow="delivery" speed="6.95" length="8.93" shape="880.88,676.27 878.89,677.53 876.03,677.86 872.41,677.19"/>
    </edge>
    <edge id=":36854115_10" function="internal">
        <lane id=":36854115_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="881.21,674.73 880.32,674.85 879.69,674.21 879.33,672.82"/>
    </edge>
    <edge id=":36854115_3" function="internal">
        <lane id=":36854115_3_0" index="0" allow="delivery" speed="6.95" length="6.81" shape="873.31,674.12 875.59,674.60 877.35,674.54 878.59,673.95 879.33,672.82"/>
    </edge>
    <edge id=":36854115_4" function="internal">
        <lane id=":36854115_4_0" index="0" allow="delivery" speed="6.95" length="12.02" shape="873.31,674.12 876.74,675.55 878.89,677.46 879.77,679.85 879.37,682.71"/>
    </edge>
    <edge id=":36854115_5" function="internal">
        <lane id=":36854115_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="873.31,674.12 874.24,675.22 874.39,676.11 873.78,676.76 872.41,677.19"/>
    </edge>
    <edge id=":36854115_6" function="internal">
        <lane id=":36854115_6_0" index="0" allow="delivery" speed="6.95" length="6.77" shape="876.34,681.70 876.47,680.27 875.86,679.05 874.51,678.02 872.41,677.19"/>
    </edge>
    <edge id=":36854115_7" function="internal">
        <lane id=":36854115_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.37" shape="876.34,681.70 879.33,672.82"/>
    </edge>
    <edge id=":36854115_8" function="internal">
        <lane id=":36854115_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="876.34,681.70 877.47,680.82"/>
    </edge>
    <edge id=":36854115_11" function="internal">
        <lane id=":36854115_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="877.47,680.82 878.36,680.69 878.99,681.32 879.37,682.71"/>
    </edge>
    <edge id=":36854116_0" function="internal">
        <lane id=":36854116_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.19" shape="907.67,596.35 903.17,609.80"/>
    </edge>
    <edge id=":36854116_1" function="internal">
        <lane id=":36854116_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.19" shape="907.67,596.35 905.87,599.80 903.40,601.84 900.26,602.49 896.45,601.73"/>
    </edge>
    <edge id=":36854116_2" function="internal">
        <lane id=":36854116_2_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="907.67,596.35 906.52,597.22 905.63,597.33 905.01,596.68 904.65,595.29"/>
    </edge>
    <edge id=":36854116_3" function="internal">
        <lane id=":36854116_3_0" index="0" disallow="pedestrian" speed="8.33" length="9.03" shape="897.51,598.71 899.94,599.19 901.94,598.78 903.51,597.48 904.65,595.29"/>
    </edge>
    <edge id=":36854116_4" function="internal">
        <lane id=":36854116_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" shape="897.51,598.71 900.96,600.49 903.05,602.94 903.79,606.04 903.17,609.80"/>
    </edge>
    <edge id=":36854116_5" function="internal">
        <lane id=":36854116_5_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="897.51,598.71 898.38,599.86 898.49,600.75 897.84,601.37 896.45,601.73"/>
    </edge>
    <edge id=":36854116_6" function="internal">
        <lane id=":36854116_6_0" index="0" disallow="pedestrian" speed="8.33" length="9.06" shape="900.12,608.84 900.51,606.43 900.03,604.44 898.67,602.88 896.45,601.73"/>
    </edge>
    <edge id=":36854116_7" function="internal">
        <lane id=":36854116_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.29" shape="900.12,608.84 904.65,595.29"/>
    </edge>
    <edge id=":36854116_8" function="internal">
        <lane id=":36854116_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="900.12,608.84 901.24,607.93 902.13,607.79 902.77,608.42 903.17,609.80"/>
    </edge>
    <edge id=":36854120_0" function="internal">
        <lane id=":36854120_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="837.36,666.84 836.44,665.74 836.28,664.85 836.89,664.20 838.27,663.77"/>
    </edge>
    <edge id=":36854120_1" function="internal">
        <lane id=":36854120_1_0" index="0" allow="pedestrian" speed="2.78" length="4.67" shape="832.24,667.27 833.29,666.29 834.16,666.08 834.85,666.66 835.35,668.01"/>
    </edge>
    <edge id=":378917495_0" function="internal">
        <lane id=":378917495_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.74" shape="801.83,362.38 799.66,360.71"/>
    </edge>
    <edge id=":378917495_1" function="internal">
        <lane id=":378917495_1_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="801.83,362.38 801.41,361.00"/>
    </edge>
    <edge id=":378917495_2" function="internal">
        <lane id=":378917495_2_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="801.83,362.38 801.83,362.38"/>
    </edge>
    <edge id=":378917495_9" function="internal">
        <lane id=":378917495_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="801.41,361.00 801.60,360.12 802.41,359.76 803.85,359.89"/>
    </edge>
    <edge id=":378917495_3" function="internal">
        <lane id=":378917495_3_0" index="0" disallow="pedestrian" speed="13.89" length="2.93" shape="801.52,358.11 803.85,359.89"/>
    </edge>
    <edge id=":378917495_4" function="internal">
        <lane id=":378917495_4_0" index="0" allow="rail_urban" speed="20.84" length="2.93" shape="801.52,358.11 803.85,359.89"/>
    </edge>
    <edge id=":378917495_5" function="internal">
        <lane id=":378917495_5_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="801.52,358.11 802.03,359.46 801.89,360.35 801.10,360.76 799.66,360.71"/>
    </edge>
    <edge id=":378917495_6" function="internal">
        <lane id=":378917495_6_0" index="0" allow="rail_urban" speed="20.84" length="2.93" shape="801.52,358.11 803.85,359.89"/>
    </edge>
    <edge id=":378917495_7" function="internal">
        <lane id=":378917495_7_0" index="0" allow="rail_urban" speed="27.78" length="2.74" shape="799.66,360.71 801.83,362.38"/>
    </edge>
    <edge id=":378917495_8" function="internal">
        <lane id=":378917495_8_0" index="0" allow="rail_urban" speed="0.01" length="0.10" shape="799.66,360.71 799.66,360.71"/>
    </edge>
    <edge id=":381910193_0" function="internal">
        <lane id=":381910193_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="1080.78,858.41 1081.67,859.55 1081.80,860.43 1081.17,861.07 1079.78,861.45"/>
    </edge>
    <edge id=":429587898_0" function="internal">
        <lane id=":429587898_0_0" index="0" allow="delivery" speed="5.56" length="9.71" shape="937.77,961.43 934.79,970.68"/>
    </edge>
    <edge id=":429587898_1" function="internal">
        <lane id=":429587898_1_0" index="0" allow="delivery" speed="5.56" length="10.33" shape="937.77,961.43 936.61,964.01 934.90,965.58 932.64,966.13 929.83,965.67"/>
    </edge>
    <edge id=":429587898_2" function="internal">
        <lane id=":429587898_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="937.77,961.43 936.68,962.37 935.80,962.53 935.14,961.93 934.70,960.55"/>
    </edge>
    <edge id=":429587898_3" function="internal">
        <lane id=":429587898_3_0" index="0" allow="delivery" speed="5.56" length="5.07" shape="930.79,962.62 932.17,962.85 933.29,962.58 934.13,961.81 934.70,960.55"/>
    </edge>
    <edge id=":429587898_4" function="internal">
        <lane id=":429587898_4_0" index="0" allow="delivery" speed="5.56" length="10.36" shape="930.79,962.62 933.36,963.85 934.89,965.60 935.37,967.88 934.79,970.68"/>
    </edge>
    <edge id=":429587898_5" function="internal">
        <lane id=":429587898_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="930.79,962.62 931.69,963.74 931.84,964.62 931.21,965.27 929.83,965.67"/>
    </edge>
    <edge id=":429587898_6" function="internal">
        <lane id=":429587898_6_0" index="0" allow="delivery" speed="5.56" length="5.05" shape="931.78,969.60 932.06,968.24 931.83,967.13 931.09,966.27 929.83,965.67"/>
    </edge>
    <edge id=":429587898_7" function="internal">
        <lane id=":429587898_7_0" index="0" allow="delivery" speed="5.56" length="9.50" shape="931.78,969.60 934.70,960.55"/>
    </edge>
    <edge id=":429587898_8" function="internal">
        <lane id=":429587898_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="931.78,969.60 932.94,968.74 933.83,968.63 934.45,969.28 934.79,970.68"/>
    </edge>
    <edge id=":429587899_0" function="internal">
        <lane id=":429587899_0_0" index="0" allow="delivery" speed="5.56" length="4.99" shape="942.40,827.10 941.06,826.85 939.95,827.09 939.09,827.82 938.47,829.03"/>
    </edge>
    <edge id=":429587899_1" function="internal">
        <lane id=":429587899_1_0" index="0" allow="delivery" speed="5.56" length="9.34" shape="942.40,827.10 933.59,823.98"/>
    </edge>
    <edge id=":429587899_2" function="internal">
        <lane id=":429587899_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="942.40,827.10 941.52,825.96 941.39,825.07 942.02,824.44 943.41,824.06"/>
    </edge>
    <edge id=":429587899_3" function="internal">
        <lane id=":429587899_3_0" index="0" allow="delivery" speed="5.56" length="9.23" shape="934.71,820.98 943.41,824.06"/>
    </edge>
    <edge id=":429587899_4" function="internal">
        <lane id=":429587899_4_0" index="0" allow="delivery" speed="5.56" length="10.08" shape="934.71,820.98 937.12,822.30 938.55,824.08 939.00,826.32 938.47,829.03"/>
    </edge>
    <edge id=":429587899_5" function="internal">
        <lane id=":429587899_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="934.71,820.98 935.55,822.15 935.65,823.04 935.00,823.65 933.59,823.98"/>
    </edge>
    <edge id=":429587899_6" function="internal">
        <lane id=":429587899_6_0" index="0" allow="delivery" speed="5.56" length="5.01" shape="935.44,827.99 935.71,826.64 935.49,825.52 934.78,824.63 933.59,823.98"/>
    </edge>
    <edge id=":429587899_7" function="internal">
        <lane id=":429587899_7_0" index="0" allow="delivery" speed="5.56" length="10.11" shape="935.44,827.99 936.71,825.53 938.46,824.05 940.69,823.56 943.41,824.06"/>
    </edge>
    <edge id=":429587899_8" function="internal">
        <lane id=":429587899_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="935.44,827.99 936.59,827.12 937.48,827.00 938.10,827.64 938.47,829.03"/>
    </edge>
    <edge id=":429587900_0" function="internal">
        <lane id=":429587900_0_0" index="0" allow="delivery" speed="5.56" length="5.07" shape="914.38,960.46 913.00,960.19 911.89,960.43 911.04,961.19 910.46,962.46"/>
    </edge>
    <edge id=":429587900_1" function="internal">
        <lane id=":429587900_1_0" index="0" allow="delivery" speed="5.56" length="10.43" shape="914.38,960.46 911.82,959.13 910.35,957.32 909.97,955.01 910.68,952.22"/>
    </edge>
    <edge id=":429587900_2" function="internal">
        <lane id=":429587900_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="914.38,960.46 913.51,959.31 913.40,958.42 914.04,957.80 915.43,957.44"/>
    </edge>
    <edge id=":429587900_3" function="internal">
        <lane id=":429587900_3_0" index="0" allow="delivery" speed="5.56" length="5.07" shape="913.64,953.44 913.30,954.79 913.48,955.91 914.19,956.80 915.43,957.44"/>
    </edge>
    <edge id=":429587900_4" function="internal">
        <lane id=":429587900_4_0" index="0" allow="delivery" speed="5.56" length="9.57" shape="913.64,953.44 912.56,956.07 911.87,957.89 911.27,959.74 910.46,962.46"/>
    </edge>
    <edge id=":429587900_5" function="internal">
        <lane id=":429587900_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="913.64,953.44 912.44,954.24 911.55,954.31 910.96,953.63 910.68,952.22"/>
    </edge>
    <edge id=":429587900_6" function="internal">
        <lane id=":429587900_6_0" index="0" allow="delivery" speed="5.56" length="9.91" shape="907.39,961.56 908.23,958.74 908.85,956.82 909.57,954.94 910.68,952.22"/>
    </edge>
    <edge id=":429587900_7" function="internal">
        <lane id=":429587900_7_0" index="0" allow="delivery" speed="5.56" length="10.42" shape="907.39,961.56 908.59,958.94 910.33,957.39 912.61,956.89 915.43,957.44"/>
    </edge>
    <edge id=":429587900_8" function="internal">
        <lane id=":429587900_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="907.39,961.56 908.50,960.63 909.38,960.47 910.03,961.08 910.46,962.46"/>
    </edge>
    <edge id=":429587901_0" function="internal">
        <lane id=":429587901_0_0" index="0" allow="pedestrian" speed="4.86" length="1.41" shape="915.14,932.96 915.13,933.38 915.10,933.66 915.03,933.94 914.91,934.34"/>
    </edge>
    <edge id=":429587901_1" function="internal">
        <lane id=":429587901_1_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="915.14,932.96 914.31,934.15"/>
    </edge>
    <edge id=":429587901_4" function="internal">
        <lane id=":429587901_4_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="914.31,934.15 913.51,934.53 912.71,934.11 911.94,932.90"/>
    </edge>
    <edge id=":429587901_2" function="internal">
        <lane id=":429587901_2_0" index="0" allow="pedestrian" speed="4.86" length="0.47" shape="911.86,933.35 911.90,933.22 911.93,933.13 911.94,933.03 911.94,932.90"/>
    </edge>
    <edge id=":429587901_3" function="internal">
        <lane id=":429587901_3_0" index="0" allow="pedestrian" speed="1.39" length="1.44" shape="911.86,933.35 912.99,932.46"/>
    </edge>
    <edge id=":429587901_5" function="internal">
        <lane id=":429587901_5_0" index="0" allow="pedestrian" speed="1.39" length="3.23" shape="912.99,932.46 913.88,932.33 914.52,932.95 914.91,934.34"/>
    </edge>
    <edge id=":429587902_0" function="internal">
        <lane id=":429587902_0_0" index="0" allow="pedestrian" speed="8.33" length="5.44" shape="918.75,929.32 917.21,929.01 916.10,929.32 915.42,930.24 915.16,931.79"/>
    </edge>
    <edge id=":429587902_1" function="internal">
        <lane id=":429587902_1_0" index="0" allow="pedestrian" speed="8.33" length="9.78" shape="918.75,929.32 909.49,926.18"/>
    </edge>
    <edge id=":429587902_2" function="internal">
        <lane id=":429587902_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="918.75,929.32 917.88,928.17 917.78,927.28 918.42,926.66 919.82,926.31"/>
    </edge>
    <edge id=":429587902_3" function="internal">
        <lane id=":429587902_3_0" index="0" allow="pedestrian" speed="8.33" length="9.90" shape="910.45,923.12 919.82,926.31"/>
    </edge>
    <edge id=":429587902_4" function="internal">
        <lane id=":429587902_4_0" index="0" allow="pedestrian" speed="8.33" length="10.64" shape="910.45,923.12 912.57,924.24 914.06,926.06 914.93,928.57 915.16,931.79"/>
    </edge>
    <edge id=":429587902_5" function="internal">
        <lane id=":429587902_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="910.45,923.12 911.35,924.25 911.49,925.13 910.87,925.77 909.49,926.18"/>
    </edge>
    <edge id=":429587902_6" function="internal">
        <lane id=":429587902_6_0" index="0" allow="pedestrian" speed="8.33" length="6.50" shape="911.97,931.72 911.85,929.60 911.40,927.97 910.61,926.83 909.49,926.18"/>
    </edge>
    <edge id=":429587902_7" function="internal">
        <lane id=":429587902_7_0" index="0" allow="pedestrian" speed="8.33" length="11.94" shape="911.97,931.72 912.52,928.33 914.02,926.29 916.45,925.62 919.82,926.31"/>
    </edge>
    <edge id=":429587902_8" function="internal">
        <lane id=":429587902_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="911.97,931.72 912.79,930.54 913.60,930.16 914.39,930.58 915.16,931.79"/>
    </edge>
    <edge id=":429587903_0" function="internal">
        <lane id=":429587903_0_0" index="0" allow="pedestrian" speed="8.33" length="6.77" shape="853.89,908.50 847.52,906.21"/>
    </edge>
    <edge id=":429587903_1" function="internal">
        <lane id=":429587903_1_0" index="0" allow="pedestrian" speed="8.33" length="8.39" shape="853.89,908.50 852.43,907.49 851.73,905.93 851.80,903.82 852.62,901.16"/>
    </edge>
    <edge id=":429587903_2" function="internal">
        <lane id=":429587903_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="853.89,908.50 853.07,907.32 852.99,906.43 853.66,905.83 855.07,905.53"/>
    </edge>
    <edge id=":429587903_3" function="internal">
        <lane id=":429587903_3_0" index="0" allow="pedestrian" speed="8.33" length="3.43" shape="855.58,902.38 855.21,903.21 854.84,904.16 854.70,905.01 855.07,905.53"/>
    </edge>
    <edge id=":429587903_4" function="internal">
        <lane id=":429587903_4_0" index="0" allow="pedestrian" speed="8.33" length="10.05" shape="855.58,902.38 854.19,904.78 852.38,906.22 850.15,906.70 847.52,906.21"/>
    </edge>
    <edge id=":429587903_5" function="internal">
        <lane id=":429587903_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="855.58,902.38 854.39,903.18 853.49,903.25 852.91,902.57 852.62,901.16"/>
    </edge>
    <edge id=":429587903_6" function="internal">
        <lane id=":429587903_6_0" index="0" allow="pedestrian" speed="8.33" length="5.12" shape="848.55,903.18 849.87,903.42 850.99,903.16 851.91,902.41 852.62,901.16"/>
    </edge>
    <edge id=":429587903_7" function="internal">
        <lane id=":429587903_7_0" index="0" allow="pedestrian" speed="8.33" length="6.93" shape="848.55,903.18 855.07,905.53"/>
    </edge>
    <edge id=":429587903_8" function="internal">
        <lane id=":429587903_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="848.55,903.18 849.43,904.32 849.55,905.21 848.91,905.84 847.52,906.21"/>
    </edge>
    <edge id=":429587906_0" function="internal">
        <lane id=":429587906_0_0" index="0" allow="pedestrian" speed="4.86" length="4.21" shape="911.10,941.32 910.62,940.36 910.37,939.36 910.36,938.33 910.59,937.28"/>
    </edge>
    <edge id=":429587906_1" function="internal">
        <lane id=":429587906_1_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="911.10,941.32 911.13,939.88 911.60,939.12 912.49,939.03 913.80,939.61"/>
    </edge>
    <edge id=":429587906_2" function="internal">
        <lane id=":429587906_2_0" index="0" allow="pedestrian" speed="4.86" length="1.40" shape="913.63,938.27 913.56,938.62 913.56,938.96 913.64,939.29 913.80,939.61"/>
    </edge>
    <edge id=":429587906_3" function="internal">
        <lane id=":429587906_3_0" index="0" allow="pedestrian" speed="1.39" length="4.67" shape="913.63,938.27 912.50,939.16 911.62,939.29 910.98,938.67 910.59,937.28"/>
    </edge>
    <edge id=":429587907_0" function="internal">
        <lane id=":429587907_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="908.80,968.14 907.69,969.07 906.81,969.23 906.15,968.62 905.72,967.24"/>
    </edge>
    <edge id=":429587908_0" function="internal">
        <lane id=":429587908_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="915.83,942.82 915.79,944.26 915.33,945.02 914.44,945.11 913.12,944.53"/>
    </edge>
    <edge id=":429587908_1" function="internal">
        <lane id=":429587908_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="913.25,945.99 914.45,945.19 915.34,945.12 915.93,945.80 916.21,947.21"/>
    </edge>
    <edge id=":429587921_0" function="internal">
        <lane id=":429587921_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="928.56,927.68 927.41,928.55 926.52,928.67 925.90,928.03 925.53,926.63"/>
    </edge>
    <edge id=":429587921_1" function="internal">
        <lane id=":429587921_1_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="923.48,927.62 924.34,928.77 924.45,929.66 923.81,930.28 922.41,930.63"/>
    </edge>
    <edge id=":429587940_0" function="internal">
        <lane id=":429587940_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="924.07,870.71 922.92,871.59 922.04,871.70 921.41,871.06 921.05,869.67"/>
    </edge>
    <edge id=":43242031_0" function="internal">
        <lane id=":43242031_0_0" index="0" disallow="pedestrian" speed="8.33" length="15.11" shape="536.58,405.55 535.42,390.48"/>
    </edge>
    <edge id=":43242031_1" function="internal">
        <lane id=":43242031_1_0" index="0" disallow="pedestrian" speed="8.33" length="17.39" shape="536.58,405.55 536.94,400.47 538.85,397.41 542.30,396.35 547.30,397.29"/>
    </edge>
    <edge id=":43242031_2" function="internal">
        <lane id=":43242031_2_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="536.58,405.55 537.30,404.29 538.07,403.84 538.90,404.19 539.77,405.33"/>
    </edge>
    <edge id=":43242031_3" function="internal">
        <lane id=":43242031_3_0" index="0" disallow="pedestrian" speed="8.33" length="10.55" shape="546.28,400.32 543.25,399.75 541.15,400.39 539.99,402.25 539.77,405.33"/>
    </edge>
    <edge id=":43242031_4" function="internal">
        <lane id=":43242031_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.46" shape="546.28,400.32 541.75,398.41 538.44,396.13 536.32,393.49 535.42,390.48"/>
    </edge>
    <edge id=":43242031_5" function="internal">
        <lane id=":43242031_5_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="546.28,400.32 545.40,399.18 545.27,398.29 545.91,397.66 547.30,397.29"/>
    </edge>
    <edge id=":43242031_6" function="internal">
        <lane id=":43242031_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.79" shape="538.60,390.18 539.30,392.24 540.98,394.11 543.65,395.80 547.30,397.29"/>
    </edge>
    <edge id=":43242031_7" function="internal">
        <lane id=":43242031_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.20" shape="538.60,390.18 539.77,405.33"/>
    </edge>
    <edge id=":43242031_8" function="internal">
        <lane id=":43242031_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="538.60,390.18 537.92,391.45 537.16,391.92 536.33,391.60 535.42,390.48"/>
    </edge>
    <edge id=":43242035_0" function="internal">
        <lane id=":43242035_0_0" index="0" disallow="pedestrian" speed="11.11" length="9.05" shape="722.38,457.09 724.82,457.57 726.82,457.15 728.39,455.84 729.52,453.63"/>
    </edge>
    <edge id=":43242035_1" function="internal">
        <lane id=":43242035_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="722.38,457.09 723.25,458.24 723.36,459.13 722.72,459.75 721.33,460.11"/>
    </edge>
    <edge id=":43242035_2" function="internal">
        <lane id=":43242035_2_0" index="0" disallow="pedestrian" speed="11.11" length="9.05" shape="724.76,467.26 725.25,464.83 724.84,462.83 723.53,461.25 721.33,460.11"/>
    </edge>
    <edge id=":43242035_3" function="internal">
        <lane id=":43242035_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.45" shape="724.76,467.26 729.52,453.63"/>
        <lane id=":43242035_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.45" shape="727.77,468.33 732.54,454.67"/>
    </edge>
    <edge id=":43242043_0" function="internal">
        <lane id=":43242043_0_0" index="0" disallow="pedestrian" speed="11.11" length="9.31" shape="743.97,467.17 741.41,466.67 739.33,467.07 737.72,468.39 736.58,470.62"/>
    </edge>
    <edge id=":43242043_1" function="internal">
        <lane id=":43242043_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="743.97,467.17 743.07,466.04 742.93,465.16 743.56,464.52 744.94,464.12"/>
    </edge>
    <edge id=":43242043_2" function="internal">
        <lane id=":43242043_2_0" index="0" disallow="pedestrian" speed="11.11" length="9.16" shape="741.48,456.94 740.94,459.37 741.34,461.38 742.68,462.97 744.94,464.12"/>
    </edge>
    <edge id=":43242043_3" function="internal">
        <lane id=":43242043_3_0" index="0" disallow="pedestrian" speed="13.89" length="14.59" shape="741.48,456.94 736.58,470.62"/>
        <lane id=":43242043_3_1" index="1" disallow="pedestrian" speed="13.89" length="14.59" shape="738.49,455.80 733.55,469.60"/>
    </edge>
    <edge id=":436828486_0" function="internal">
        <lane id=":436828486_0_0" index="0" allow="pedestrian" speed="4.86" length="3.89" shape="860.61,910.83 859.34,910.54 858.34,910.56 857.60,910.88 857.12,911.50"/>
    </edge>
    <edge id=":436828486_1" function="internal">
        <lane id=":436828486_1_0" index="0" allow="pedestrian" speed="8.33" length="6.91" shape="860.61,910.83 854.07,908.58"/>
    </edge>
    <edge id=":436828486_2" function="internal">
        <lane id=":436828486_2_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="860.61,910.83 859.70,909.70"/>
    </edge>
    <edge id=":436828486_9" function="internal">
        <lane id=":436828486_9_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="859.70,909.70 859.56,908.82 860.18,908.18 861.56,907.77"/>
    </edge>
    <edge id=":436828486_3" function="internal">
        <lane id=":436828486_3_0" index="0" allow="pedestrian" speed="8.33" length="6.67" shape="855.26,905.60 861.56,907.77"/>
    </edge>
    <edge id=":436828486_4" function="internal">
        <lane id=":436828486_4_0" index="0" allow="pedestrian" speed="4.86" length="2.22" shape="855.26,905.60 856.81,906.55 857.03,906.88"/>
    </edge>
    <edge id=":436828486_5" function="internal">
        <lane id=":436828486_5_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="855.26,905.60 856.08,906.79"/>
    </edge>
    <edge id=":436828486_10" function="internal">
        <lane id=":436828486_10_0" index="0" allow="pedestrian" speed="4.86" length="4.90" shape="857.03,906.88 857.64,907.84 857.75,909.50 857.12,911.50"/>
    </edge>
    <edge id=":436828486_11" function="internal">
        <lane id=":436828486_11_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="856.08,906.79 856.15,907.68 855.48,908.28 854.07,908.58"/>
    </edge>
    <edge id=":436828486_6" function="internal">
        <lane id=":436828486_6_0" index="0" allow="pedestrian" speed="4.86" length="1.87" shape="854.20,910.18 854.43,909.66 854.54,909.22 854.46,908.85 854.07,908.58"/>
    </edge>
    <edge id=":436828486_7" function="internal">
        <lane id=":436828486_7_0" index="0" allow="pedestrian" speed="4.86" length="8.59" shape="854.20,910.18 855.37,908.48 856.98,907.51 859.05,907.28 861.56,907.77"/>
    </edge>
    <edge id=":436828486_8" function="internal">
        <lane id=":436828486_8_0" index="0" allow="pedestrian" speed="1.39" length="4.67" shape="854.20,910.18 855.43,909.42 856.32,909.39 856.89,910.08 857.12,911.50"/>
    </edge>
    <edge id=":436828502_0" function="internal">
        <lane id=":436828502_0_0" index="0" disallow="all" speed="11.11" length="6.71" shape="812.37,899.64 810.19,899.10 808.50,899.14 807.28,899.76 806.55,900.96"/>
    </edge>
    <edge id=":436828502_1" function="internal">
        <lane id=":436828502_1_0" index="0" disallow="all" speed="11.11" length="11.81" shape="812.37,899.64 809.05,898.09 806.96,896.14 806.10,893.79 806.46,891.03"/>
    </edge>
    <edge id=":436828502_2" function="internal">
        <lane id=":436828502_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="812.37,899.64 811.50,898.49 811.38,897.60 812.01,896.98 813.41,896.61"/>
    </edge>
    <edge id=":436828502_3" function="internal">
        <lane id=":436828502_3_0" index="0" disallow="all" speed="11.11" length="6.72" shape="809.50,892.04 809.38,893.41 809.99,894.63 811.34,895.70 813.41,896.61"/>
    </edge>
    <edge id=":436828502_4" function="internal">
        <lane id=":436828502_4_0" index="0" disallow="pedestrian" speed="13.89" length="9.40" shape="809.50,892.04 806.55,900.96"/>
    </edge>
    <edge id=":436828502_5" function="internal">
        <lane id=":436828502_5_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="809.50,892.04 808.36,892.92"/>
    </edge>
    <edge id=":436828502_9" function="internal">
        <lane id=":436828502_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="808.36,892.92 807.48,893.05 806.84,892.42 806.46,891.03"/>
    </edge>
    <edge id=":436828502_6" function="internal">
        <lane id=":436828502_6_0" index="0" disallow="pedestrian" speed="13.89" length="9.40" shape="803.51,899.96 806.46,891.03"/>
    </edge>
    <edge id=":436828502_7" function="internal">
        <lane id=":436828502_7_0" index="0" disallow="all" speed="11.11" length="2.98" shape="803.51,899.96 804.88,897.48 805.01,897.40"/>
    </edge>
    <edge id=":436828502_8" function="internal">
        <lane id=":436828502_8_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="803.51,899.96 804.65,899.07"/>
    </edge>
    <edge id=":436828502_10" function="internal">
        <lane id=":436828502_10_0" index="0" disallow="all" speed="11.11" length="8.89" shape="805.01,897.40 806.98,896.10 809.83,895.81 813.41,896.61"/>
    </edge>
    <edge id=":436828502_11" function="internal">
        <lane id=":436828502_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="804.65,899.07 805.53,898.94 806.17,899.57 806.55,900.96"/>
    </edge>
    <edge id=":436828505_0" function="internal">
        <lane id=":436828505_0_0" index="0" allow="pedestrian" speed="8.33" length="6.14" shape="824.13,903.62 818.31,901.66"/>
    </edge>
    <edge id=":436828505_1" function="internal">
        <lane id=":436828505_1_0" index="0" allow="pedestrian" speed="8.33" length="7.30" shape="824.13,903.62 822.95,902.85 822.39,901.52 822.46,899.62 823.14,897.17"/>
    </edge>
    <edge id=":436828505_2" function="internal">
        <lane id=":436828505_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="824.13,903.62 823.24,902.49 823.11,901.60 823.73,900.97 825.12,900.58"/>
    </edge>
    <edge id=":436828505_3" function="internal">
        <lane id=":436828505_3_0" index="0" allow="pedestrian" speed="8.33" length="1.91" shape="825.84,899.12 825.50,899.63 825.09,900.04 824.87,900.35 825.12,900.58"/>
    </edge>
    <edge id=":436828505_4" function="internal">
        <lane id=":436828505_4_0" index="0" allow="pedestrian" speed="8.33" length="8.98" shape="825.84,899.12 824.75,900.98 823.13,902.02 820.99,902.25 818.31,901.66"/>
    </edge>
    <edge id=":436828505_5" function="internal">
        <lane id=":436828505_5_0" index="0" allow="pedestrian" speed="8.33" length="4.86" shape="825.84,899.12 824.43,899.64 823.51,899.49 823.08,898.66 823.14,897.17"/>
    </edge>
    <edge id=":436828505_6" function="internal">
        <lane id=":436828505_6_0" index="0" allow="pedestrian" speed="8.33" length="4.61" shape="819.34,898.63 820.67,898.91 821.75,898.76 822.57,898.18 823.14,897.17"/>
    </edge>
    <edge id=":436828505_7" function="internal">
        <lane id=":436828505_7_0" index="0" allow="pedestrian" speed="8.33" length="6.10" shape="819.34,898.63 825.12,900.58"/>
    </edge>
    <edge id=":436828505_8" function="internal">
        <lane id=":436828505_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="819.34,898.63 820.22,899.77 820.34,900.66 819.71,901.29 818.31,901.66"/>
    </edge>
    <edge id=":436828507_0" function="internal">
        <lane id=":436828507_0_0" index="0" allow="pedestrian" speed="4.86" length="4.60" shape="857.04,911.69 856.40,912.65 855.54,913.21 854.46,913.36 853.16,913.10"/>
    </edge>
    <edge id=":436828507_1" function="internal">
        <lane id=":436828507_1_0" index="0" allow="pedestrian" speed="1.39" length="4.67" shape="857.04,911.69 855.81,912.45 854.92,912.48 854.36,911.79 854.12,910.36"/>
    </edge>
    <edge id=":436828507_2" function="internal">
        <lane id=":436828507_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="854.16,910.06 855.05,911.20 855.18,912.08 854.55,912.72 853.16,913.10"/>
    </edge>
    <edge id=":436828507_3" function="internal">
        <lane id=":436828507_3_0" index="0" allow="pedestrian" speed="4.86" length="0.30" shape="854.16,910.06 854.12,910.36"/>
    </edge>
    <edge id=":437327480_0" function="internal">
        <lane id=":437327480_0_0" index="0" allow="pedestrian" speed="8.33" length="4.12" shape="852.97,913.04 852.13,912.98 851.42,913.39 850.86,914.27 850.43,915.62"/>
    </edge>
    <edge id=":437327480_1" function="internal">
        <lane id=":437327480_1_0" index="0" allow="pedestrian" speed="8.33" length="8.09" shape="852.97,913.04 845.28,910.53"/>
    </edge>
    <edge id=":437327480_2" function="internal">
        <lane id=":437327480_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="852.97,913.04 852.08,911.91 851.95,911.02 852.58,910.39 853.97,910.00"/>
    </edge>
    <edge id=":437327480_3" function="internal">
        <lane id=":437327480_3_0" index="0" allow="pedestrian" speed="8.33" length="8.09" shape="846.28,907.49 853.97,910.00"/>
    </edge>
    <edge id=":437327480_4" function="internal">
        <lane id=":437327480_4_0" index="0" allow="pedestrian" speed="8.33" length="10.21" shape="846.28,907.49 848.63,908.68 850.11,910.43 850.71,912.75 850.43,915.62"/>
    </edge>
    <edge id=":437327480_5" function="internal">
        <lane id=":437327480_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="846.28,907.49 847.17,908.62 847.30,909.50 846.67,910.14 845.28,910.53"/>
    </edge>
    <edge id=":437327480_6" function="internal">
        <lane id=":437327480_6_0" index="0" allow="pedestrian" speed="8.33" length="5.39" shape="847.31,914.91 847.48,913.34 847.20,912.08 846.46,911.15 845.28,910.53"/>
    </edge>
    <edge id=":437327480_7" function="internal">
        <lane id=":437327480_7_0" index="0" allow="pedestrian" speed="8.33" length="9.60" shape="847.31,914.91 848.29,912.13 849.72,910.38 851.62,909.68 853.97,910.00"/>
    </edge>
    <edge id=":437327480_8" function="internal">
        <lane id=":437327480_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="847.31,914.91 848.35,913.92 849.22,913.71 849.91,914.27 850.43,915.62"/>
    </edge>
    <edge id=":440696681_0" function="internal">
        <lane id=":440696681_0_0" index="0" allow="pedestrian" speed="1.39" length="4.67" shape="864.88,853.50 865.78,854.63 865.91,855.51 865.29,856.15 863.90,856.54"/>
    </edge>
    <edge id=":440696682_0" function="internal">
        <lane id=":440696682_0_0" index="0" disallow="all" speed="11.11" length="6.79" shape="830.53,846.44 828.26,845.97 826.51,846.03 825.27,846.63 824.54,847.75"/>
    </edge>
    <edge id=":440696682_1" function="internal">
        <lane id=":440696682_1_0" index="0" disallow="all" speed="11.11" length="11.97" shape="830.53,846.44 827.12,845.02 824.96,843.12 824.06,840.75 824.42,837.91"/>
    </edge>
    <edge id=":440696682_2" function="internal">
        <lane id=":440696682_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="830.53,846.44 829.60,845.34 829.44,844.46 830.05,843.80 831.43,843.37"/>
    </edge>
    <edge id=":440696682_3" function="internal">
        <lane id=":440696682_3_0" index="0" disallow="all" speed="11.11" length="6.75" shape="827.47,838.89 827.35,840.31 827.97,841.53 829.33,842.55 831.43,843.37"/>
    </edge>
    <edge id=":440696682_4" function="internal">
        <lane id=":440696682_4_0" index="0" disallow="pedestrian" speed="13.89" length="9.34" shape="827.47,838.89 824.54,847.75"/>
    </edge>
    <edge id=":440696682_5" function="internal">
        <lane id=":440696682_5_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="827.47,838.89 826.34,839.78"/>
    </edge>
    <edge id=":440696682_9" function="internal">
        <lane id=":440696682_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="826.34,839.78 825.46,839.92 824.82,839.30 824.42,837.91"/>
    </edge>
    <edge id=":440696682_6" function="internal">
        <lane id=":440696682_6_0" index="0" disallow="pedestrian" speed="13.89" length="9.28" shape="821.51,846.72 824.42,837.91"/>
    </edge>
    <edge id=":440696682_7" function="internal">
        <lane id=":440696682_7_0" index="0" disallow="all" speed="11.11" length="2.82" shape="821.51,846.72 822.86,844.38 822.96,844.31"/>
    </edge>
    <edge id=":440696682_8" function="internal">
        <lane id=":440696682_8_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="821.51,846.72 822.65,845.84"/>
    </edge>
    <edge id=":440696682_10" function="internal">
        <lane id=":440696682_10_0" index="0" disallow="all" speed="11.11" length="8.92" shape="822.96,844.31 824.96,843.04 827.82,842.70 831.43,843.37"/>
    </edge>
    <edge id=":440696682_11" function="internal">
        <lane id=":440696682_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="822.65,845.84 823.54,845.72 824.17,846.36 824.54,847.75"/>
    </edge>
    <edge id=":440696683_0" function="internal">
        <lane id=":440696683_0_0" index="0" disallow="all" speed="11.11" length="6.93" shape="834.25,707.44 832.74,707.18 831.46,707.73 830.39,709.07 829.55,711.21"/>
    </edge>
    <edge id=":440696683_1" function="internal">
        <lane id=":440696683_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.51" shape="834.25,707.44 825.43,703.93"/>
        <lane id=":440696683_1_1" index="1" disallow="pedestrian" speed="13.89" length="9.51" shape="835.45,704.47 826.59,700.95"/>
    </edge>
    <edge id=":440696683_3" function="internal">
        <lane id=":440696683_3_0" index="0" disallow="all" speed="11.11" length="7.06" shape="826.47,710.32 826.99,707.91 826.99,706.04 826.47,704.71 825.43,703.93"/>
    </edge>
    <edge id=":440696683_4" function="internal">
        <lane id=":440696683_4_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="826.47,710.32 827.58,709.39 828.46,709.23 829.11,709.84 829.55,711.21"/>
    </edge>
    <edge id=":440765481_0" function="internal">
        <lane id=":440765481_0_0" index="0" allow="delivery" speed="5.56" length="9.80" shape="741.17,939.02 735.43,931.07"/>
    </edge>
    <edge id=":440765481_1" function="internal">
        <lane id=":440765481_1_0" index="0" allow="delivery" speed="5.56" length="11.50" shape="741.17,939.02 739.59,936.15 739.48,933.68 740.83,931.61 743.64,929.93"/>
    </edge>
    <edge id=":440765481_2" function="internal">
        <lane id=":440765481_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="741.17,939.02 741.09,937.58 741.49,936.78 742.37,936.62 743.73,937.10"/>
    </edge>
    <edge id=":440765481_3" function="internal">
        <lane id=":440765481_3_0" index="0" allow="delivery" speed="5.56" length="5.33" shape="744.87,932.88 743.57,933.66 742.94,934.62 743.00,935.77 743.73,937.10"/>
    </edge>
    <edge id=":440765481_4" function="internal">
        <lane id=":440765481_4_0" index="0" allow="delivery" speed="5.56" length="10.51" shape="744.87,932.88 741.89,933.77 739.32,933.76 737.17,932.86 735.43,931.07"/>
    </edge>
    <edge id=":440765481_5" function="internal">
        <lane id=":440765481_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="744.87,932.88 743.46,932.61 742.78,932.02 742.84,931.13 743.64,929.93"/>
    </edge>
    <edge id=":440765481_6" function="internal">
        <lane id=":440765481_6_0" index="0" allow="delivery" speed="5.56" length="6.09" shape="738.08,929.27 739.02,930.18 740.26,930.60 741.80,930.51 743.64,929.93"/>
    </edge>
    <edge id=":440765481_7" function="internal">
        <lane id=":440765481_7_0" index="0" allow="delivery" speed="5.56" length="9.65" shape="738.08,929.27 743.73,937.10"/>
    </edge>
    <edge id=":440765481_8" function="internal">
        <lane id=":440765481_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="738.08,929.27 738.09,930.71 737.66,931.50 736.77,931.61 735.43,931.07"/>
    </edge>
    <edge id=":440765482_0" function="internal">
        <lane id=":440765482_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="771.43,933.82 772.45,934.84 772.69,935.70 772.14,936.41 770.81,936.96"/>
    </edge>
    <edge id=":442839521_0" function="internal">
        <lane id=":442839521_0_0" index="0" allow="pedestrian" speed="8.33" length="3.37" shape="823.35,732.14 826.09,734.11"/>
    </edge>
    <edge id=":442839521_1" function="internal">
        <lane id=":442839521_1_0" index="0" allow="pedestrian" speed="8.33" length="4.69" shape="823.35,732.14 822.64,730.89 822.64,729.99 823.36,729.45 824.80,729.28"/>
    </edge>
    <edge id=":442839521_2" function="internal">
        <lane id=":442839521_2_0" index="0" allow="pedestrian" speed="8.33" length="5.83" shape="823.35,732.14 822.23,731.21 821.58,730.05 821.38,728.66 821.65,727.05"/>
    </edge>
    <edge id=":442839521_3" function="internal">
        <lane id=":442839521_3_0" index="0" allow="pedestrian" speed="8.33" length="6.95" shape="824.72,727.93 824.26,730.21 824.34,732.00 824.95,733.30 826.09,734.11"/>
    </edge>
    <edge id=":442839521_4" function="internal">
        <lane id=":442839521_4_0" index="0" allow="pedestrian" speed="8.33" length="1.50" shape="824.72,727.93 824.58,728.37 824.48,728.72 824.52,729.01 824.80,729.28"/>
    </edge>
    <edge id=":442839521_5" function="internal">
        <lane id=":442839521_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="824.72,727.93 823.62,728.87 822.74,729.03 822.09,728.42 821.65,727.05"/>
    </edge>
    <edge id=":442839521_6" function="internal">
        <lane id=":442839521_6_0" index="0" allow="pedestrian" speed="8.33" length="3.12" shape="827.29,731.15 824.80,729.28"/>
    </edge>
    <edge id=":442839521_7" function="internal">
        <lane id=":442839521_7_0" index="0" allow="pedestrian" speed="8.33" length="7.29" shape="827.29,731.15 824.65,729.96 822.83,728.88 821.83,727.91 821.65,727.05"/>
    </edge>
    <edge id=":442839521_8" function="internal">
        <lane id=":442839521_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="827.29,731.15 828.10,732.34 828.17,733.23 827.50,733.82 826.09,734.11"/>
    </edge>
    <edge id=":442839527_0" function="internal">
        <lane id=":442839527_0_0" index="0" allow="delivery" speed="5.56" length="9.25" shape="823.56,756.46 814.92,753.17"/>
    </edge>
    <edge id=":442839527_1" function="internal">
        <lane id=":442839527_1_0" index="0" allow="delivery" speed="5.56" length="10.09" shape="823.56,756.46 821.17,755.09 819.77,753.27 819.38,751.02 819.99,748.33"/>
    </edge>
    <edge id=":442839527_2" function="internal">
        <lane id=":442839527_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="823.56,756.46 822.74,755.27 822.67,754.38 823.33,753.78 824.74,753.48"/>
    </edge>
    <edge id=":442839527_3" function="internal">
        <lane id=":442839527_3_0" index="0" allow="delivery" speed="5.56" length="4.98" shape="822.98,749.47 822.68,750.80 822.87,751.91 823.56,752.81 824.74,753.48"/>
    </edge>
    <edge id=":442839527_4" function="internal">
        <lane id=":442839527_4_0" index="0" allow="delivery" speed="5.56" length="10.08" shape="822.98,749.47 821.65,751.88 819.86,753.31 817.61,753.74 814.92,753.17"/>
    </edge>
    <edge id=":442839527_5" function="internal">
        <lane id=":442839527_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="822.98,749.47 821.81,750.31 820.92,750.40 820.31,749.74 819.99,748.33"/>
    </edge>
    <edge id=":442839527_6" function="internal">
        <lane id=":442839527_6_0" index="0" allow="delivery" speed="5.56" length="4.98" shape="816.00,750.16 817.34,750.44 818.45,750.23 819.33,749.53 819.99,748.33"/>
    </edge>
    <edge id=":442839527_7" function="internal">
        <lane id=":442839527_7_0" index="0" allow="delivery" speed="5.56" length="9.35" shape="816.00,750.16 824.74,753.48"/>
    </edge>
    <edge id=":442839527_8" function="internal">
        <lane id=":442839527_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="816.00,750.16 816.86,751.33 816.96,752.21 816.32,752.83 814.92,753.17"/>
    </edge>
    <edge id=":442839529_0" function="internal">
        <lane id=":442839529_0_0" index="0" allow="delivery" speed="5.56" length="9.56" shape="838.43,762.20 829.49,758.81"/>
    </edge>
    <edge id=":442839529_1" function="internal">
        <lane id=":442839529_1_0" index="0" allow="delivery" speed="5.56" length="10.25" shape="838.43,762.20 835.95,760.88 834.50,759.09 834.08,756.82 834.68,754.06"/>
    </edge>
    <edge id=":442839529_2" function="internal">
        <lane id=":442839529_2_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="838.43,762.20 837.57,761.04 837.47,760.15 838.11,759.53 839.51,759.19"/>
    </edge>
    <edge id=":442839529_3" function="internal">
        <lane id=":442839529_3_0" index="0" allow="delivery" speed="5.56" length="5.04" shape="837.68,755.18 837.38,756.54 837.59,757.66 838.30,758.54 839.51,759.19"/>
    </edge>
    <edge id=":442839529_4" function="internal">
        <lane id=":442839529_4_0" index="0" allow="delivery" speed="5.56" length="10.26" shape="837.68,755.18 836.33,757.66 834.51,759.09 832.23,759.47 829.49,758.81"/>
    </edge>
    <edge id=":442839529_5" function="internal">
        <lane id=":442839529_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="837.68,755.18 836.51,756.03 835.62,756.12 835.01,755.47 834.68,754.06"/>
    </edge>
    <edge id=":442839529_6" function="internal">
        <lane id=":442839529_6_0" index="0" allow="delivery" speed="5.56" length="5.02" shape="830.67,755.84 832.01,756.16 833.13,755.98 834.02,755.28 834.68,754.06"/>
    </edge>
    <edge id=":442839529_7" function="internal">
        <lane id=":442839529_7_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="830.67,755.84 839.51,759.19"/>
    </edge>
    <edge id=":442839529_8" function="internal">
        <lane id=":442839529_8_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="830.67,755.84 831.49,757.03 831.57,757.92 830.90,758.51 829.49,758.81"/>
    </edge>
    <edge id=":442839558_0" function="internal">
        <lane id=":442839558_0_0" index="0" allow="delivery" speed="5.56" length="11.75" shape="830.99,729.01 826.62,739.91"/>
    </edge>
    <edge id=":442839558_1" function="internal">
        <lane id=":442839558_1_0" index="0" allow="delivery" speed="5.56" length="4.68" shape="830.99,729.01 829.73,729.72 828.84,729.71 828.31,728.99 828.14,727.55"/>
    </edge>
    <edge id=":442839558_2" function="internal">
        <lane id=":442839558_2_0" index="0" allow="pedestrian" speed="8.33" length="11.23" shape="824.97,729.38 827.51,731.40 827.87,733.06 826.07,734.35 822.10,735.27"/>
    </edge>
    <edge id=":442839558_3" function="internal">
        <lane id=":442839558_3_0" index="0" allow="pedestrian" speed="8.33" length="2.34" shape="824.97,729.38 825.68,730.64 825.68,731.54"/>
    </edge>
    <edge id=":442839558_8" function="internal">
        <lane id=":442839558_8_0" index="0" allow="pedestrian" speed="8.33" length="2.34" shape="825.68,731.54 824.96,732.07 823.52,732.25"/>
    </edge>
    <edge id=":442839558_4" function="internal">
        <lane id=":442839558_4_0" index="0" allow="pedestrian" speed="8.33" length="1.89" shape="821.64,732.10 823.52,732.25"/>
    </edge>
    <edge id=":442839558_5" function="internal">
        <lane id=":442839558_5_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="821.64,732.10 822.94,732.72"/>
    </edge>
    <edge id=":442839558_9" function="internal">
        <lane id=":442839558_9_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="822.94,732.72 823.45,733.45 823.17,734.30 822.10,735.27"/>
    </edge>
    <edge id=":442839558_6" function="internal">
        <lane id=":442839558_6_0" index="0" allow="delivery" speed="5.56" length="12.09" shape="823.62,738.77 828.14,727.55"/>
    </edge>
    <edge id=":442839558_7" function="internal">
        <lane id=":442839558_7_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="823.62,738.77 824.80,737.94 825.69,737.85 826.29,738.51 826.62,739.91"/>
    </edge>
    <edge id=":442839576_0" function="internal">
        <lane id=":442839576_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="821.90,735.30 820.60,734.68 820.09,733.95 820.37,733.10 821.44,732.13"/>
    </edge>
    <edge id=":445067630_0" function="internal">
        <lane id=":445067630_0_0" index="0" allow="pedestrian" speed="2.78" length="4.67" shape="172.18,894.33 170.92,893.61 170.46,892.85 170.81,892.02 171.94,891.13"/>
    </edge>
    <edge id=":445100348_0" function="internal">
        <lane id=":445100348_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="310.36,970.24 309.30,971.22 308.43,971.41 307.74,970.83 307.26,969.48"/>
    </edge>
    <edge id=":450519041_0" function="internal">
        <lane id=":450519041_0_0" index="0" allow="pedestrian" speed="4.86" length="0.28" shape="860.87,855.57 860.60,855.48"/>
    </edge>
    <edge id=":450519041_1" function="internal">
        <lane id=":450519041_1_0" index="0" allow="pedestrian" speed="1.39" length="2.34" shape="860.87,855.57 859.97,854.44 859.84,853.56"/>
    </edge>
    <edge id=":450519041_4" function="internal">
        <lane id=":450519041_4_0" index="0" allow="pedestrian" speed="1.39" length="2.34" shape="859.84,853.56 860.46,852.92 861.85,852.52"/>
    </edge>
    <edge id=":450519041_2" function="internal">
        <lane id=":450519041_2_0" index="0" allow="pedestrian" speed="4.86" length="0.31" shape="861.56,852.43 861.85,852.52"/>
    </edge>
    <edge id=":450519041_3" function="internal">
        <lane id=":450519041_3_0" index="0" allow="pedestrian" speed="8.33" length="2.34" shape="861.56,852.43 862.46,853.55 862.61,854.43"/>
    </edge>
    <edge id=":450519041_5" function="internal">
        <lane id=":450519041_5_0" index="0" allow="pedestrian" speed="8.33" length="2.34" shape="862.61,854.43 861.99,855.08 860.60,855.48"/>
    </edge>
    <edge id=":467011002_0" function="internal">
        <lane id=":467011002_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.46" shape="548.67,666.71 548.33,657.25"/>
    </edge>
    <edge id=":467011002_1" function="internal">
        <lane id=":467011002_1_0" index="0" disallow="all" speed="8.33" length="3.14" shape="548.67,666.71 549.10,663.72 549.17,663.62"/>
    </edge>
    <edge id=":467011002_2" function="internal">
        <lane id=":467011002_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="548.67,666.71 549.43,665.48"/>
    </edge>
    <edge id=":467011002_9" function="internal">
        <lane id=":467011002_9_0" index="0" disallow="all" speed="8.33" length="9.20" shape="549.17,663.62 550.65,661.64 553.32,660.47 557.12,660.21"/>
    </edge>
    <edge id=":467011002_10" function="internal">
        <lane id=":467011002_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="549.43,665.48 550.21,665.05 551.03,665.42 551.87,666.58"/>
    </edge>
    <edge id=":467011002_3" function="internal">
        <lane id=":467011002_3_0" index="0" disallow="all" speed="8.33" length="6.89" shape="556.98,663.41 554.69,663.52 553.08,664.09 552.14,665.11 551.87,666.58"/>
    </edge>
    <edge id=":467011002_4" function="internal">
        <lane id=":467011002_4_0" index="0" disallow="all" speed="8.33" length="11.81" shape="556.98,663.41 553.27,662.88 550.59,661.68 548.94,659.81 548.33,657.25"/>
    </edge>
    <edge id=":467011002_5" function="internal">
        <lane id=":467011002_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="556.98,663.41 555.82,662.56 555.45,661.74 555.89,660.96 557.12,660.21"/>
    </edge>
    <edge id=":467011002_6" function="internal">
        <lane id=":467011002_6_0" index="0" disallow="all" speed="8.33" length="6.99" shape="551.53,657.15 551.91,658.40 552.97,659.32 554.71,659.93 557.12,660.21"/>
    </edge>
    <edge id=":467011002_7" function="internal">
        <lane id=":467011002_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.44" shape="551.53,657.15 551.87,666.58"/>
    </edge>
    <edge id=":467011002_8" function="internal">
        <lane id=":467011002_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="551.53,657.15 550.77,658.37"/>
    </edge>
    <edge id=":467011002_11" function="internal">
        <lane id=":467011002_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="550.77,658.37 549.98,658.80 549.17,658.43 548.33,657.25"/>
    </edge>
    <edge id=":467011004_0" function="internal">
        <lane id=":467011004_0_0" index="0" disallow="all" speed="11.11" length="7.41" shape="645.70,667.86 648.39,668.08 650.43,667.92 651.81,667.37 652.54,666.44"/>
    </edge>
    <edge id=":467011004_1" function="internal">
        <lane id=":467011004_1_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="645.70,667.86 646.78,668.81 647.07,669.66 646.56,670.40 645.26,671.03"/>
    </edge>
    <edge id=":467011004_2" function="internal">
        <lane id=":467011004_2_0" index="0" disallow="all" speed="11.11" length="7.14" shape="649.46,675.39 649.65,673.76 649.02,672.49 647.56,671.58 645.26,671.03"/>
    </edge>
    <edge id=":467011004_3" function="internal">
        <lane id=":467011004_3_0" index="0" disallow="pedestrian" speed="13.89" length="9.44" shape="649.46,675.39 652.54,666.44"/>
        <lane id=":467011004_3_1" index="1" disallow="pedestrian" speed="13.89" length="9.44" shape="652.49,676.41 655.55,667.50"/>
    </edge>
    <edge id=":467106195_0" function="internal">
        <lane id=":467106195_0_0" index="0" allow="delivery" speed="5.56" length="8.81" shape="429.42,465.92 429.33,457.11"/>
    </edge>
    <edge id=":467106195_1" function="internal">
        <lane id=":467106195_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="429.42,465.92 430.17,464.69 430.95,464.26 431.76,464.62 432.61,465.79"/>
    </edge>
    <edge id=":467106195_2" function="internal">
        <lane id=":467106195_2_0" index="0" allow="delivery" speed="5.56" length="7.65" shape="432.78,458.24 432.32,459.30 432.30,461.65 432.48,464.19 432.61,465.79"/>
    </edge>
    <edge id=":467106195_3" function="internal">
        <lane id=":467106195_3_0" index="0" allow="delivery" speed="5.56" length="5.30" shape="432.78,458.24 431.49,459.25 430.49,459.40 429.77,458.69 429.33,457.11"/>
    </edge>
    <edge id=":467106195_4" function="internal">
        <lane id=":467106195_4_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="426.21,459.70 427.42,460.49 427.83,461.29 427.43,462.09 426.24,462.90"/>
    </edge>
    <edge id=":480440288_0" function="internal">
        <lane id=":480440288_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.01" shape="997.92,519.92 995.51,518.11"/>
    </edge>
    <edge id=":480440288_1" function="internal">
        <lane id=":480440288_1_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="997.92,519.92 997.43,518.57"/>
    </edge>
    <edge id=":480440288_2" function="internal">
        <lane id=":480440288_2_0" index="0" allow="rail_urban" speed="20.84" length="3.20" shape="997.92,519.92 999.82,517.35"/>
    </edge>
    <edge id=":480440288_9" function="internal">
        <lane id=":480440288_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="997.43,518.57 997.58,517.69 998.38,517.28 999.82,517.35"/>
    </edge>
    <edge id=":480440288_3" function="internal">
        <lane id=":480440288_3_0" index="0" disallow="pedestrian" speed="13.89" length="2.95" shape="997.46,515.57 999.82,517.35"/>
    </edge>
    <edge id=":480440288_4" function="internal">
        <lane id=":480440288_4_0" index="0" allow="rail_urban" speed="20.84" length="4.37" shape="997.46,515.57 997.92,519.92"/>
    </edge>
    <edge id=":480440288_5" function="internal">
        <lane id=":480440288_5_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="997.46,515.57 997.92,516.94 997.76,517.82 996.95,518.21 995.51,518.11"/>
    </edge>
    <edge id=":480440288_6" function="internal">
        <lane id=":480440288_6_0" index="0" allow="rail_urban" speed="20.84" length="2.95" shape="997.46,515.57 999.82,517.35"/>
    </edge>
    <edge id=":480440288_7" function="internal">
        <lane id=":480440288_7_0" index="0" allow="rail_urban" speed="27.78" length="3.01" shape="995.51,518.11 997.92,519.92"/>
    </edge>
    <edge id=":480440288_8" function="internal">
        <lane id=":480440288_8_0" index="0" allow="rail_urban" speed="0.01" length="0.10" shape="995.51,518.11 995.51,518.11"/>
    </edge>
    <edge id=":48999923_0" function="internal">
        <lane id=":48999923_0_0" index="0" allow="rail_electric" speed="83.33" length="2.91" shape="388.10,955.86 385.34,954.92"/>
    </edge>
    <edge id=":48999923_1" function="internal">
        <lane id=":48999923_1_0" index="0" allow="rail_electric" speed="0.01" length="0.10" shape="388.10,955.86 388.11,955.80"/>
    </edge>
    <edge id=":513585702_0" function="internal">
        <lane id=":513585702_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="250.00,554.96 248.70,554.34 248.20,553.60 248.48,552.75 249.56,551.80"/>
    </edge>
    <edge id=":53251264_0" function="internal">
        <lane id=":53251264_0_0" index="0" disallow="pedestrian" speed="11.11" length="11.22" shape="654.15,996.73 651.17,997.53 648.68,997.17 646.67,995.64 645.15,992.95"/>
    </edge>
    <edge id=":53251264_1" function="internal">
        <lane id=":53251264_1_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="654.15,996.73 652.74,996.47 652.05,995.89 652.11,995.00 652.90,993.79"/>
    </edge>
    <edge id=":53251264_2" function="internal">
        <lane id=":53251264_2_0" index="0" disallow="pedestrian" speed="11.11" length="5.94" shape="648.13,991.79 648.93,993.21 650.00,994.02 651.32,994.21 652.90,993.79"/>
    </edge>
    <edge id=":53251264_3" function="internal">
        <lane id=":53251264_3_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="648.13,991.79 647.82,993.20 647.22,993.86 646.33,993.78 645.15,992.95"/>
    </edge>
    <edge id=":560140373_0" function="internal">
        <lane id=":560140373_0_0" index="0" allow="delivery" speed="9.72" length="6.88" shape="389.61,637.00 388.34,637.37 387.41,638.41 386.81,640.10 386.55,642.46"/>
    </edge>
    <edge id=":560140373_1" function="internal">
        <lane id=":560140373_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.36" shape="389.61,637.00 380.24,637.23"/>
        <lane id=":560140373_1_1" index="1" disallow="pedestrian" speed="13.89" length="9.36" shape="389.51,633.80 380.18,634.03"/>
    </edge>
    <edge id=":560140373_3" function="internal">
        <lane id=":560140373_3_0" index="0" allow="delivery" speed="9.72" length="6.81" shape="383.35,642.35 383.23,640.08 382.66,638.48 381.67,637.52 380.24,637.23"/>
    </edge>
    <edge id=":560140373_4" function="internal">
        <lane id=":560140373_4_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="383.35,642.35 384.19,641.18 385.01,640.81 385.79,641.23 386.55,642.46"/>
    </edge>
    <edge id=":560140375_0" function="internal">
        <lane id=":560140375_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="419.77,764.54 420.81,765.54 421.06,766.39 420.53,767.11 419.21,767.68"/>
    </edge>
    <edge id=":564631546_0" function="internal">
        <lane id=":564631546_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.35" shape="635.80,969.04 632.37,960.35"/>
    </edge>
    <edge id=":564631546_1" function="internal">
        <lane id=":564631546_1_0" index="0" allow="delivery" speed="9.72" length="2.97" shape="635.80,969.04 635.27,966.26 635.32,966.13"/>
    </edge>
    <edge id=":564631546_2" function="internal">
        <lane id=":564631546_2_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="635.80,969.04 636.11,967.64"/>
    </edge>
    <edge id=":564631546_9" function="internal">
        <lane id=":564631546_9_0" index="0" allow="delivery" speed="9.72" length="8.91" shape="635.32,966.13 636.01,963.85 638.02,961.82 641.30,960.15"/>
    </edge>
    <edge id=":564631546_10" function="internal">
        <lane id=":564631546_10_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="636.11,967.64 636.71,966.97 637.60,967.05 638.78,967.88"/>
    </edge>
    <edge id=":564631546_3" function="internal">
        <lane id=":564631546_3_0" index="0" allow="delivery" speed="9.72" length="6.72" shape="642.43,963.15 640.40,964.12 639.12,965.23 638.58,966.49 638.78,967.88"/>
    </edge>
    <edge id=":564631546_4" function="internal">
        <lane id=":564631546_4_0" index="0" allow="delivery" speed="9.72" length="11.79" shape="642.43,963.15 638.88,964.07 636.03,963.91 633.85,962.67 632.37,960.35"/>
    </edge>
    <edge id=":564631546_5" function="internal">
        <lane id=":564631546_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="642.43,963.15 641.02,962.82 640.36,962.21 640.46,961.32 641.30,960.15"/>
    </edge>
    <edge id=":564631546_6" function="internal">
        <lane id=":564631546_6_0" index="0" allow="delivery" speed="9.72" length="6.73" shape="635.34,959.16 636.13,960.28 637.39,960.82 639.11,960.77 641.30,960.15"/>
    </edge>
    <edge id=":564631546_7" function="internal">
        <lane id=":564631546_7_0" index="0" disallow="pedestrian" speed="13.89" length="9.37" shape="635.34,959.16 638.78,967.88"/>
    </edge>
    <edge id=":564631546_8" function="internal">
        <lane id=":564631546_8_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="635.34,959.16 635.04,960.57"/>
    </edge>
    <edge id=":564631546_11" function="internal">
        <lane id=":564631546_11_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="635.04,960.57 634.45,961.24 633.55,961.17 632.37,960.35"/>
    </edge>
    <edge id=":564631547_0" function="internal">
        <lane id=":564631547_0_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="699.82,938.03 701.23,938.36 701.89,938.96 701.80,939.85 700.96,941.03"/>
    </edge>
    <edge id=":59824154_0" function="internal">
        <lane id=":59824154_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="816.41,374.18 814.08,372.29"/>
    </edge>
    <edge id=":59824154_1" function="internal">
        <lane id=":59824154_1_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="816.41,374.18 815.98,372.80"/>
    </edge>
    <edge id=":59824154_2" function="internal">
        <lane id=":59824154_2_0" index="0" allow="rail_urban" speed="20.84" length="3.20" shape="816.41,374.18 818.42,371.69"/>
    </edge>
    <edge id=":59824154_9" function="internal">
        <lane id=":59824154_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="815.98,372.80 816.17,371.93 816.99,371.56 818.42,371.69"/>
    </edge>
    <edge id=":59824154_3" function="internal">
        <lane id=":59824154_3_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="816.09,369.80 818.42,371.69"/>
    </edge>
    <edge id=":59824154_4" function="internal">
        <lane id=":59824154_4_0" index="0" allow="rail_urban" speed="20.84" length="4.39" shape="816.09,369.80 816.41,374.18"/>
    </edge>
    <edge id=":59824154_5" function="internal">
        <lane id=":59824154_5_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="816.09,369.80 816.52,371.18 816.33,372.05 815.51,372.42 814.08,372.29"/>
    </edge>
    <edge id=":59824154_6" function="internal">
        <lane id=":59824154_6_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="816.09,369.80 818.42,371.69"/>
    </edge>
    <edge id=":59824154_7" function="internal">
        <lane id=":59824154_7_0" index="0" allow="rail_urban" speed="27.78" length="3.00" shape="814.08,372.29 816.41,374.18"/>
    </edge>
    <edge id=":59824154_8" function="internal">
        <lane id=":59824154_8_0" index="0" allow="rail_urban" speed="0.01" length="0.10" shape="814.08,372.29 814.08,372.29"/>
    </edge>
    <edge id=":59824195_0" function="internal">
        <lane id=":59824195_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.90" shape="1025.01,539.77 1022.62,538.13"/>
    </edge>
    <edge id=":59824195_1" function="internal">
        <lane id=":59824195_1_0" index="0" disallow="pedestrian" speed="13.89" length="1.44" shape="1025.01,539.77 1024.44,538.45"/>
    </edge>
    <edge id=":59824195_2" function="internal">
        <lane id=":59824195_2_0" index="0" allow="rail_urban" speed="20.84" length="3.20" shape="1025.01,539.77 1026.75,537.09"/>
    </edge>
    <edge id=":59824195_9" function="internal">
        <lane id=":59824195_9_0" index="0" disallow="pedestrian" speed="13.89" length="3.23" shape="1024.44,538.45 1024.53,537.56 1025.30,537.11 1026.75,537.09"/>
    </edge>
    <edge id=":59824195_3" function="internal">
        <lane id=":59824195_3_0" index="0" disallow="pedestrian" speed="13.89" length="2.70" shape="1024.52,535.55 1026.75,537.09"/>
    </edge>
    <edge id=":59824195_4" function="internal">
        <lane id=":59824195_4_0" index="0" allow="rail_urban" speed="20.84" length="4.25" shape="1024.52,535.55 1025.01,539.77"/>
    </edge>
    <edge id=":59824195_5" function="internal">
        <lane id=":59824195_5_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="1024.52,535.55 1025.01,536.91 1024.86,537.79 1024.06,538.19 1022.62,538.13"/>
    </edge>
    <edge id=":59824195_6" function="internal">
        <lane id=":59824195_6_0" index="0" allow="rail_urban" speed="20.84" length="2.70" shape="1024.52,535.55 1026.75,537.09"/>
    </edge>
    <edge id=":59824195_7" function="internal">
        <lane id=":59824195_7_0" index="0" allow="rail_urban" speed="27.78" length="2.90" shape="1022.62,538.13 1025.01,539.77"/>
    </edge>
    <edge id=":59824195_8" function="internal">
        <lane id=":59824195_8_0" index="0" allow="rail_urban" speed="0.01" length="0.10" shape="1022.62,538.13 1022.62,538.13"/>
    </edge>
    <edge id=":602783338_0" function="internal">
        <lane id=":602783338_0_0" index="0" allow="pedestrian" speed="2.78" length="4.67" shape="832.17,681.51 831.11,682.49 830.24,682.70 829.56,682.12 829.05,680.77"/>
    </edge>
    <edge id=":62004677_0" function="internal">
        <lane id=":62004677_0_0" index="0" disallow="pedestrian" speed="8.33" length="12.20" shape="664.66,525.13 652.53,523.90"/>
    </edge>
    <edge id=":62004677_1" function="internal">
        <lane id=":62004677_1_0" index="0" disallow="pedestrian" speed="8.33" length="8.58" shape="658.44,518.95 657.71,521.23 656.49,522.81 654.76,523.70 652.53,523.90"/>
    </edge>
    <edge id=":622336943_0" function="internal">
        <lane id=":622336943_0_0" index="0" allow="pedestrian" speed="4.86" length="1.80" shape="333.81,451.05 333.38,450.74 333.11,450.50 332.87,450.21 332.57,449.77"/>
    </edge>
    <edge id=":622336943_1" function="internal">
        <lane id=":622336943_1_0" index="0" allow="pedestrian" speed="1.39" length="1.44" shape="333.81,451.05 333.29,449.70"/>
    </edge>
    <edge id=":622336943_4" function="internal">
        <lane id=":622336943_4_0" index="0" allow="pedestrian" speed="1.39" length="3.23" shape="333.29,449.70 333.42,448.82 334.21,448.39 335.65,448.43"/>
    </edge>
    <edge id=":622336943_2" function="internal">
        <lane id=":622336943_2_0" index="0" allow="pedestrian" speed="4.86" length="0.60" shape="335.24,448.00 335.34,448.15 335.42,448.24 335.51,448.32 335.65,448.43"/>
    </edge>
    <edge id=":622336943_3" function="internal">
        <lane id=":622336943_3_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="335.24,448.00 335.24,449.44"/>
    </edge>
    <edge id=":622336943_5" function="internal">
        <lane id=":622336943_5_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="335.24,449.44 334.79,450.22 333.90,450.33 332.57,449.77"/>
    </edge>
    <edge id=":622336955_0" function="internal">
        <lane id=":622336955_0_0" index="0" allow="pedestrian" speed="8.33" length="9.40" shape="345.88,431.71 336.50,432.22"/>
    </edge>
    <edge id=":622336955_1" function="internal">
        <lane id=":622336955_1_0" index="0" allow="pedestrian" speed="4.86" length="4.49" shape="345.88,431.71 343.11,431.67 341.44,431.28"/>
    </edge>
    <edge id=":622336955_2" function="internal">
        <lane id=":622336955_2_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="345.88,431.71 344.64,430.97"/>
    </edge>
    <edge id=":622336955_9" function="internal">
        <lane id=":622336955_9_0" index="0" allow="pedestrian" speed="4.86" length="3.24" shape="341.44,431.28 341.11,431.21 339.88,430.32 339.42,429.01"/>
    </edge>
    <edge id=":622336955_10" function="internal">
        <lane id=":622336955_10_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="344.64,430.97 344.20,430.20 344.55,429.38 345.71,428.51"/>
    </edge>
    <edge id=":622336955_3" function="internal">
        <lane id=":622336955_3_0" index="0" allow="pedestrian" speed="4.86" length="3.35" shape="342.61,428.84 342.98,429.22 343.80,429.07 344.81,428.73 345.71,428.51"/>
    </edge>
    <edge id=":622336955_4" function="internal">
        <lane id=":622336955_4_0" index="0" allow="pedestrian" speed="4.86" length="7.71" shape="342.61,428.84 342.29,430.19 341.16,431.21 339.23,431.88 336.50,432.22"/>
    </edge>
    <edge id=":622336955_5" function="internal">
        <lane id=":622336955_5_0" index="0" allow="pedestrian" speed="1.39" length="4.67" shape="342.61,428.84 341.88,430.08 341.10,430.52 340.28,430.17 339.42,429.01"/>
    </edge>
    <edge id=":622336955_6" function="internal">
        <lane id=":622336955_6_0" index="0" allow="pedestrian" speed="4.86" length="3.34" shape="336.32,429.03 337.23,429.14 338.26,429.37 339.10,429.43 339.42,429.01"/>
    </edge>
    <edge id=":622336955_7" function="internal">
        <lane id=":622336955_7_0" index="0" allow="pedestrian" speed="8.33" length="9.40" shape="336.32,429.03 345.71,428.51"/>
    </edge>
    <edge id=":622336955_8" function="internal">
        <lane id=":622336955_8_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="336.32,429.03 337.56,429.76"/>
    </edge>
    <edge id=":622336955_11" function="internal">
        <lane id=":622336955_11_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="337.56,429.76 338.01,430.54 337.65,431.36 336.50,432.22"/>
    </edge>
    <edge id=":622336960_0" function="internal">
        <lane id=":622336960_0_0" index="0" allow="delivery" speed="5.56" length="6.24" shape="364.53,433.82 364.29,427.58"/>
    </edge>
    <edge id=":622336960_1" function="internal">
        <lane id=":622336960_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="364.53,433.82 365.29,432.59 366.08,432.17 366.89,432.54 367.73,433.72"/>
    </edge>
    <edge id=":622336960_2" function="internal">
        <lane id=":622336960_2_0" index="0" allow="delivery" speed="5.56" length="6.33" shape="367.49,427.39 367.73,433.72"/>
    </edge>
    <edge id=":622336960_3" function="internal">
        <lane id=":622336960_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="367.49,427.39 366.76,428.63 365.99,429.08 365.16,428.73 364.29,427.58"/>
    </edge>
    <edge id=":622336960_4" function="internal">
        <lane id=":622336960_4_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="361.12,427.66 362.36,428.39 362.81,429.17 362.45,429.99 361.30,430.85"/>
    </edge>
    <edge id=":622336968_0" function="internal">
        <lane id=":622336968_0_0" index="0" allow="delivery" speed="5.56" length="6.20" shape="364.28,427.38 363.90,421.19"/>
    </edge>
    <edge id=":622336968_1" function="internal">
        <lane id=":622336968_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="364.28,427.38 365.01,426.13 365.78,425.69 366.61,426.04 367.48,427.19"/>
    </edge>
    <edge id=":622336968_2" function="internal">
        <lane id=":622336968_2_0" index="0" allow="delivery" speed="5.56" length="6.21" shape="367.10,420.99 367.48,427.19"/>
    </edge>
    <edge id=":622336968_3" function="internal">
        <lane id=":622336968_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="367.10,420.99 366.37,422.24 365.60,422.69 364.78,422.34 363.90,421.19"/>
    </edge>
    <edge id=":622336968_4" function="internal">
        <lane id=":622336968_4_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="361.00,424.47 362.24,425.20 362.69,425.97 362.34,426.80 361.19,427.67"/>
    </edge>
    <edge id=":622336972_0" function="internal">
        <lane id=":622336972_0_0" index="0" allow="pedestrian" speed="8.33" length="5.91" shape="348.32,428.43 342.42,428.78"/>
    </edge>
    <edge id=":622336972_1" function="internal">
        <lane id=":622336972_1_0" index="0" allow="pedestrian" speed="8.33" length="10.24" shape="348.32,428.43 345.51,428.19 343.47,427.12 342.19,425.20 341.67,422.43"/>
    </edge>
    <edge id=":622336972_2" function="internal">
        <lane id=":622336972_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="348.32,428.43 347.07,427.70 346.62,426.92 346.98,426.10 348.13,425.23"/>
    </edge>
    <edge id=":622336972_3" function="internal">
        <lane id=":622336972_3_0" index="0" allow="pedestrian" speed="8.33" length="5.02" shape="344.87,422.29 345.13,423.65 345.75,424.59 346.75,425.12 348.13,425.23"/>
    </edge>
    <edge id=":622336972_4" function="internal">
        <lane id=":622336972_4_0" index="0" allow="pedestrian" speed="8.33" length="7.56" shape="344.87,422.29 344.82,425.07 344.40,427.07 343.59,428.31 342.42,428.78"/>
    </edge>
    <edge id=":622336972_5" function="internal">
        <lane id=":622336972_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="344.87,422.29 344.12,423.53 343.34,423.96 342.53,423.60 341.67,422.43"/>
    </edge>
    <edge id=":622336972_6" function="internal">
        <lane id=":622336972_6_0" index="0" allow="pedestrian" speed="8.33" length="3.20" shape="342.22,425.59 341.67,422.43"/>
    </edge>
    <edge id=":622336972_7" function="internal">
        <lane id=":622336972_7_0" index="0" allow="pedestrian" speed="8.33" length="5.92" shape="342.22,425.59 348.13,425.23"/>
    </edge>
    <edge id=":622336972_8" function="internal">
        <lane id=":622336972_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="342.22,425.59 343.46,426.31 343.91,427.08 343.57,427.91 342.42,428.78"/>
    </edge>
    <edge id=":622336980_0" function="internal">
        <lane id=":622336980_0_0" index="0" allow="pedestrian" speed="4.86" length="3.36" shape="339.41,428.81 339.04,428.43 338.21,428.58 337.21,428.93 336.31,429.15"/>
    </edge>
    <edge id=":622336980_1" function="internal">
        <lane id=":622336980_1_0" index="0" allow="pedestrian" speed="4.86" length="4.70" shape="339.41,428.81 339.51,427.47 339.98,426.49 340.82,425.86 342.02,425.60"/>
    </edge>
    <edge id=":622336980_2" function="internal">
        <lane id=":622336980_2_0" index="0" allow="pedestrian" speed="1.39" length="4.67" shape="339.41,428.81 340.14,427.57 340.92,427.13 341.74,427.49 342.60,428.64"/>
    </edge>
    <edge id=":622336980_3" function="internal">
        <lane id=":622336980_3_0" index="0" allow="pedestrian" speed="8.33" length="5.92" shape="342.22,428.79 336.31,429.15"/>
    </edge>
    <edge id=":622336980_4" function="internal">
        <lane id=":622336980_4_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="342.22,428.79 340.97,428.07"/>
    </edge>
    <edge id=":622336980_5" function="internal">
        <lane id=":622336980_5_0" index="0" allow="pedestrian" speed="4.86" length="0.41" shape="342.22,428.79 342.60,428.64"/>
    </edge>
    <edge id=":622336980_9" function="internal">
        <lane id=":622336980_9_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="340.97,428.07 340.52,427.30 340.87,426.47 342.02,425.60"/>
    </edge>
    <edge id=":622336980_6" function="internal">
        <lane id=":622336980_6_0" index="0" allow="pedestrian" speed="8.33" length="5.91" shape="336.12,425.95 342.02,425.60"/>
    </edge>
    <edge id=":622336980_7" function="internal">
        <lane id=":622336980_7_0" index="0" allow="pedestrian" speed="4.86" length="4.49" shape="336.12,425.95 338.90,425.98 340.56,426.36"/>
    </edge>
    <edge id=":622336980_8" function="internal">
        <lane id=":622336980_8_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="336.12,425.95 337.36,426.68"/>
    </edge>
    <edge id=":622336980_10" function="internal">
        <lane id=":622336980_10_0" index="0" allow="pedestrian" speed="4.86" length="3.27" shape="340.56,426.36 340.90,426.44 342.14,427.33 342.60,428.64"/>
    </edge>
    <edge id=":622336980_11" function="internal">
        <lane id=":622336980_11_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="337.36,426.68 337.81,427.45 337.46,428.28 336.31,429.15"/>
    </edge>
    <edge id=":622336990_0" function="internal">
        <lane id=":622336990_0_0" index="0" disallow="all" speed="8.33" length="6.70" shape="323.96,411.02 323.58,408.81 322.87,407.26 321.83,406.38 320.45,406.18"/>
    </edge>
    <edge id=":622336990_1" function="internal">
        <lane id=":622336990_1_0" index="0" disallow="all" speed="8.33" length="11.83" shape="323.96,411.02 324.05,407.36 325.02,404.68 326.86,402.97 329.57,402.23"/>
    </edge>
    <edge id=":622336990_2" function="internal">
        <lane id=":622336990_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="323.96,411.02 324.66,409.76 325.42,409.29 326.25,409.62 327.15,410.75"/>
    </edge>
    <edge id=":622336990_3" function="internal">
        <lane id=":622336990_3_0" index="0" disallow="all" speed="8.33" length="6.70" shape="329.83,405.42 328.50,405.84 327.61,406.88 327.16,408.51 327.15,410.75"/>
    </edge>
    <edge id=":622336990_4" function="internal">
        <lane id=":622336990_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="329.83,405.42 320.45,406.18"/>
    </edge>
    <edge id=":622336990_5" function="internal">
        <lane id=":622336990_5_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="329.83,405.42 328.57,404.72"/>
    </edge>
    <edge id=":622336990_9" function="internal">
        <lane id=":622336990_9_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="328.57,404.72 328.10,403.95 328.44,403.12 329.57,402.23"/>
    </edge>
    <edge id=":622336990_6" function="internal">
        <lane id=":622336990_6_0" index="0" disallow="pedestrian" speed="8.33" length="9.41" shape="320.19,402.99 329.57,402.23"/>
    </edge>
    <edge id=":622336990_7" function="internal">
        <lane id=":622336990_7_0" index="0" disallow="all" speed="8.33" length="2.96" shape="320.19,402.99 322.98,403.28 323.12,403.37"/>
    </edge>
    <edge id=":622336990_8" function="internal">
        <lane id=":622336990_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="320.19,402.99 321.46,403.69"/>
    </edge>
    <edge id=":622336990_10" function="internal">
        <lane id=":622336990_10_0" index="0" disallow="all" speed="8.33" length="8.85" shape="323.12,403.37 325.07,404.67 326.46,407.16 327.15,410.75"/>
    </edge>
    <edge id=":622336990_11" function="internal">
        <lane id=":622336990_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="321.46,403.69 321.92,404.45 321.59,405.28 320.45,406.18"/>
    </edge>
    <edge id=":622336999_0" function="internal">
        <lane id=":622336999_0_0" index="0" disallow="all" speed="8.33" length="6.73" shape="340.87,409.67 340.53,407.45 339.83,405.90 338.79,405.02 337.39,404.81"/>
    </edge>
    <edge id=":622336999_1" function="internal">
        <lane id=":622336999_1_0" index="0" disallow="all" speed="8.33" length="11.81" shape="340.87,409.67 341.02,406.00 342.01,403.31 343.84,401.60 346.50,400.86"/>
    </edge>
    <edge id=":622336999_2" function="internal">
        <lane id=":622336999_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="340.87,409.67 341.59,408.42 342.36,407.97 343.19,408.32 344.06,409.46"/>
    </edge>
    <edge id=":622336999_3" function="internal">
        <lane id=":622336999_3_0" index="0" disallow="all" speed="8.33" length="6.74" shape="346.76,404.05 345.45,404.48 344.57,405.53 344.11,407.19 344.06,409.46"/>
    </edge>
    <edge id=":622336999_4" function="internal">
        <lane id=":622336999_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="346.76,404.05 337.39,404.81"/>
    </edge>
    <edge id=":622336999_5" function="internal">
        <lane id=":622336999_5_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="346.76,404.05 345.50,403.35"/>
    </edge>
    <edge id=":622336999_9" function="internal">
        <lane id=":622336999_9_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="345.50,403.35 345.04,402.59 345.37,401.76 346.50,400.86"/>
    </edge>
    <edge id=":622336999_6" function="internal">
        <lane id=":622336999_6_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="337.14,401.62 346.50,400.86"/>
    </edge>
    <edge id=":622336999_7" function="internal">
        <lane id=":622336999_7_0" index="0" disallow="all" speed="8.33" length="2.99" shape="337.14,401.62 339.96,401.92 340.09,402.00"/>
    </edge>
    <edge id=":622336999_8" function="internal">
        <lane id=":622336999_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="337.14,401.62 338.40,402.32"/>
    </edge>
    <edge id=":622336999_10" function="internal">
        <lane id=":622336999_10_0" index="0" disallow="all" speed="8.33" length="8.92" shape="340.09,402.00 342.06,403.32 343.43,405.84 344.06,409.46"/>
    </edge>
    <edge id=":622336999_11" function="internal">
        <lane id=":622336999_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="338.40,402.32 338.86,403.09 338.52,403.91 337.39,404.81"/>
    </edge>
    <edge id=":633292230_0" function="internal">
        <lane id=":633292230_0_0" index="0" allow="pedestrian" speed="8.33" length="9.32" shape="853.55,853.28 844.63,850.58"/>
    </edge>
    <edge id=":633292230_1" function="internal">
        <lane id=":633292230_1_0" index="0" allow="pedestrian" speed="8.33" length="10.27" shape="853.55,853.28 851.00,852.06 849.47,850.33 848.97,848.07 849.48,845.30"/>
    </edge>
    <edge id=":633292230_2" function="internal">
        <lane id=":633292230_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="853.55,853.28 852.64,852.16 852.50,851.28 853.12,850.63 854.50,850.23"/>
    </edge>
    <edge id=":633292230_3" function="internal">
        <lane id=":633292230_3_0" index="0" allow="pedestrian" speed="8.33" length="5.03" shape="852.51,846.32 852.26,847.68 852.51,848.78 853.26,849.63 854.50,850.23"/>
    </edge>
    <edge id=":633292230_4" function="internal">
        <lane id=":633292230_4_0" index="0" allow="pedestrian" speed="8.33" length="10.13" shape="852.51,846.32 851.26,848.83 849.53,850.37 847.32,850.96 844.63,850.58"/>
    </edge>
    <edge id=":633292230_5" function="internal">
        <lane id=":633292230_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="852.51,846.32 851.37,847.20 850.48,847.32 849.85,846.69 849.48,845.30"/>
    </edge>
    <edge id=":633292230_6" function="internal">
        <lane id=":633292230_6_0" index="0" allow="pedestrian" speed="8.33" length="5.12" shape="845.53,847.51 846.87,847.69 847.98,847.38 848.85,846.58 849.48,845.30"/>
    </edge>
    <edge id=":633292230_7" function="internal">
        <lane id=":633292230_7_0" index="0" allow="pedestrian" speed="8.33" length="9.37" shape="845.53,847.51 854.50,850.23"/>
    </edge>
    <edge id=":633292230_8" function="internal">
        <lane id=":633292230_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="845.53,847.51 846.46,848.61 846.62,849.49 846.01,850.15 844.63,850.58"/>
    </edge>
    <edge id=":63357043_0" function="internal">
        <lane id=":63357043_0_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="1136.09,-0.58 1137.27,-1.41 1138.16,-1.49 1138.76,-0.82 1139.07,0.58"/>
    </edge>
    <edge id=":634580663_0" function="internal">
        <lane id=":634580663_0_0" index="0" disallow="pedestrian" speed="8.33" length="6.52" shape="386.08,507.85 379.57,508.08"/>
    </edge>
    <edge id=":634580663_1" function="internal">
        <lane id=":634580663_1_0" index="0" disallow="all" speed="8.33" length="7.88" shape="386.08,507.85 383.29,507.76 381.30,507.22 380.11,506.24 379.72,504.81"/>
    </edge>
    <edge id=":634580663_2" function="internal">
        <lane id=":634580663_2_0" index="0" disallow="all" speed="8.33" length="5.31" shape="382.92,504.81 382.70,506.22 382.08,507.23 381.03,507.85 379.57,508.08"/>
    </edge>
    <edge id=":634580663_3" function="internal">
        <lane id=":634580663_3_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="382.92,504.81 382.11,506.01 381.31,506.41 380.51,506.01 379.72,504.81"/>
    </edge>
    <edge id=":634580664_0" function="internal">
        <lane id=":634580664_0_0" index="0" allow="delivery" speed="6.95" length="7.11" shape="524.37,503.59 523.14,503.96 522.19,505.03 521.52,506.80 521.13,509.28"/>
    </edge>
    <edge id=":634580664_1" function="internal">
        <lane id=":634580664_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.49" shape="524.37,503.59 514.88,503.80"/>
    </edge>
    <edge id=":634580664_2" function="internal">
        <lane id=":634580664_2_0" index="0" allow="delivery" speed="6.95" length="6.97" shape="517.94,508.99 517.93,506.68 517.42,505.04 516.40,504.08 514.88,503.80"/>
    </edge>
    <edge id=":634580664_3" function="internal">
        <lane id=":634580664_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="517.94,508.99 518.85,507.87 519.68,507.54 520.44,508.01 521.13,509.28"/>
    </edge>
    <edge id=":667901703_0" function="internal">
        <lane id=":667901703_0_0" index="0" allow="delivery" speed="5.56" length="9.59" shape="929.12,965.45 920.02,962.43"/>
    </edge>
    <edge id=":667901703_1" function="internal">
        <lane id=":667901703_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="929.12,965.45 928.21,964.32 928.07,963.44 928.69,962.80 930.08,962.39"/>
    </edge>
    <edge id=":667901703_2" function="internal">
        <lane id=":667901703_2_0" index="0" allow="pedestrian" speed="8.33" length="9.69" shape="928.09,958.45 925.17,967.69"/>
    </edge>
    <edge id=":667901703_3" function="internal">
        <lane id=":667901703_3_0" index="0" allow="pedestrian" speed="8.33" length="1.45" shape="928.09,958.45 926.93,959.30"/>
    </edge>
    <edge id=":667901703_8" function="internal">
        <lane id=":667901703_8_0" index="0" allow="pedestrian" speed="8.33" length="3.24" shape="926.93,959.30 926.04,959.40 925.42,958.75 925.08,957.34"/>
    </edge>
    <edge id=":667901703_4" function="internal">
        <lane id=":667901703_4_0" index="0" allow="delivery" speed="5.56" length="9.48" shape="921.08,959.41 930.08,962.39"/>
    </edge>
    <edge id=":667901703_5" function="internal">
        <lane id=":667901703_5_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="921.08,959.41 921.94,960.56 922.06,961.45 921.42,962.08 920.02,962.43"/>
    </edge>
    <edge id=":667901703_6" function="internal">
        <lane id=":667901703_6_0" index="0" allow="pedestrian" speed="8.33" length="10.29" shape="921.98,967.15 925.08,957.34"/>
    </edge>
    <edge id=":667901703_7" function="internal">
        <lane id=":667901703_7_0" index="0" allow="pedestrian" speed="8.33" length="1.46" shape="921.98,967.15 922.98,966.09"/>
    </edge>
    <edge id=":667901703_9" function="internal">
        <lane id=":667901703_9_0" index="0" allow="pedestrian" speed="8.33" length="3.26" shape="922.98,966.09 923.84,965.83 924.57,966.36 925.17,967.69"/>
    </edge>
    <edge id=":667901706_0" function="internal">
        <lane id=":667901706_0_0" index="0" allow="pedestrian" speed="5.55" length="6.51" shape="938.45,937.13 936.38,936.10 934.82,935.84 933.76,936.38 933.22,937.69"/>
    </edge>
    <edge id=":667901706_1" function="internal">
        <lane id=":667901706_1_0" index="0" allow="pedestrian" speed="2.78" length="14.02" shape="938.45,937.13 936.17,934.59 935.02,931.30 933.97,927.88 931.97,924.95"/>
    </edge>
    <edge id=":667901706_2" function="internal">
        <lane id=":667901706_2_0" index="0" allow="pedestrian" speed="2.78" length="5.59" shape="938.45,937.13 938.73,935.43 939.40,934.60 940.47,934.64 941.94,935.55"/>
    </edge>
    <edge id=":667901706_3" function="internal">
        <lane id=":667901706_3_0" index="0" allow="pedestrian" speed="2.78" length="14.63" shape="934.55,922.98 936.22,926.30 937.83,929.57 939.65,932.69 941.94,935.55"/>
    </edge>
    <edge id=":667901706_4" function="internal">
        <lane id=":667901706_4_0" index="0" allow="pedestrian" speed="5.55" length="15.07" shape="934.55,922.98 935.46,926.45 935.09,930.14 934.11,933.94 933.22,937.69"/>
    </edge>
    <edge id=":667901706_5" function="internal">
        <lane id=":667901706_5_0" index="0" allow="pedestrian" speed="2.78" length="4.74" shape="934.55,922.98 934.64,924.45 934.24,925.26 933.35,925.43 931.97,924.95"/>
    </edge>
    <edge id=":667901706_6" function="internal">
        <lane id=":667901706_6_0" index="0" allow="pedestrian" speed="5.55" length="11.60" shape="930.20,936.37 930.65,934.27 931.43,930.54 932.03,926.88 931.97,924.95"/>
    </edge>
    <edge id=":667901706_7" function="internal">
        <lane id=":667901706_7_0" index="0" allow="pedestrian" speed="5.55" length="16.77" shape="930.20,936.37 931.63,932.17 934.07,930.63 937.50,931.76 941.94,935.55"/>
    </edge>
    <edge id=":667901706_8" function="internal">
        <lane id=":667901706_8_0" index="0" allow="pedestrian" speed="8.33" length="4.82" shape="930.20,936.37 931.45,935.57 932.37,935.52 932.96,936.23 933.22,937.69"/>
    </edge>
    <edge id=":667901708_0" function="internal">
        <lane id=":667901708_0_0" index="0" allow="pedestrian" speed="2.78" length="4.85" shape="931.82,924.82 931.72,923.33 932.13,922.50 933.04,922.32 934.46,922.81"/>
    </edge>
    <edge id=":667901708_1" function="internal">
        <lane id=":667901708_1_0" index="0" allow="delivery" speed="5.56" length="9.94" shape="931.86,917.56 928.79,927.01"/>
    </edge>
    <edge id=":667901708_2" function="internal">
        <lane id=":667901708_2_0" index="0" allow="delivery" speed="5.56" length="1.44" shape="931.86,917.56 930.76,918.49"/>
    </edge>
    <edge id=":667901708_5" function="internal">
        <lane id=":667901708_5_0" index="0" allow="delivery" speed="5.56" length="3.23" shape="930.76,918.49 929.88,918.65 929.23,918.04 928.79,916.67"/>
    </edge>
    <edge id=":667901708_3" function="internal">
        <lane id=":667901708_3_0" index="0" allow="delivery" speed="5.56" length="9.78" shape="925.76,925.97 928.79,916.67"/>
    </edge>
    <edge id=":667901708_4" function="internal">
        <lane id=":667901708_4_0" index="0" allow="delivery" speed="5.56" length="1.44" shape="925.76,925.97 926.91,925.10"/>
    </edge>
    <edge id=":667901708_6" function="internal">
        <lane id=":667901708_6_0" index="0" allow="delivery" speed="5.56" length="3.23" shape="926.91,925.10 927.80,924.98 928.42,925.62 928.79,927.01"/>
    </edge>
    <edge id=":667901709_0" function="internal">
        <lane id=":667901709_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.19" shape="918.67,995.84 909.99,992.79"/>
    </edge>
    <edge id=":667901709_1" function="internal">
        <lane id=":667901709_1_0" index="0" disallow="all" speed="8.33" length="2.86" shape="918.67,995.84 916.22,994.38"/>
    </edge>
    <edge id=":667901709_2" function="internal">
        <lane id=":667901709_2_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="918.67,995.84 917.82,994.68"/>
    </edge>
    <edge id=":667901709_9" function="internal">
        <lane id=":667901709_9_0" index="0" disallow="all" speed="8.33" length="9.09" shape="916.22,994.38 914.90,992.22 914.72,989.36 915.69,985.80"/>
    </edge>
    <edge id=":667901709_10" function="internal">
        <lane id=":667901709_10_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="917.82,994.68 917.72,993.79 918.37,993.17 919.77,992.84"/>
    </edge>
    <edge id=":667901709_3" function="internal">
        <lane id=":667901709_3_0" index="0" disallow="all" speed="8.33" length="6.74" shape="918.67,986.96 918.03,989.12 918.01,990.82 918.59,992.06 919.77,992.84"/>
    </edge>
    <edge id=":667901709_4" function="internal">
        <lane id=":667901709_4_0" index="0" disallow="all" speed="8.33" length="11.70" shape="918.67,986.96 916.99,990.22 914.99,992.28 912.66,993.14 909.99,992.79"/>
    </edge>
    <edge id=":667901709_5" function="internal">
        <lane id=":667901709_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="918.67,986.96 917.48,987.79 916.59,987.87 915.99,987.20 915.69,985.80"/>
    </edge>
    <edge id=":667901709_6" function="internal">
        <lane id=":667901709_6_0" index="0" disallow="all" speed="8.33" length="6.78" shape="911.01,989.76 912.34,989.86 913.56,989.23 914.68,987.88 915.69,985.80"/>
    </edge>
    <edge id=":667901709_7" function="internal">
        <lane id=":667901709_7_0" index="0" disallow="pedestrian" speed="8.33" length="9.29" shape="911.01,989.76 919.77,992.84"/>
    </edge>
    <edge id=":667901709_8" function="internal">
        <lane id=":667901709_8_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="911.01,989.76 911.89,990.90"/>
    </edge>
    <edge id=":667901709_11" function="internal">
        <lane id=":667901709_11_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="911.89,990.90 912.02,991.78 911.38,992.41 909.99,992.79"/>
    </edge>
    <edge id=":70936994_0" function="internal">
        <lane id=":70936994_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.58" shape="678.08,444.95 675.44,444.43 673.40,444.94 671.95,446.46 671.10,449.01"/>
    </edge>
    <edge id=":70936994_1" function="internal">
        <lane id=":70936994_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.30" shape="678.08,444.95 669.29,441.90"/>
    </edge>
    <edge id=":70936994_2" function="internal">
        <lane id=":70936994_2_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="678.08,444.95 677.21,443.80 677.10,442.91 677.74,442.29 679.14,441.93"/>
    </edge>
    <edge id=":70936994_3" function="internal">
        <lane id=":70936994_3_0" index="0" disallow="pedestrian" speed="8.33" length="9.33" shape="670.32,438.87 679.14,441.93"/>
    </edge>
    <edge id=":70936994_4" function="internal">
        <lane id=":70936994_4_0" index="0" disallow="pedestrian" speed="8.33" length="10.65" shape="670.32,438.87 671.30,439.82 671.75,441.83 671.69,444.89 671.10,449.01"/>
    </edge>
    <edge id=":70936994_5" function="internal">
        <lane id=":70936994_5_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="670.32,438.87 671.20,440.01 671.32,440.90 670.69,441.53 669.29,441.90"/>
    </edge>
    <edge id=":721437426_0" function="internal">
        <lane id=":721437426_0_0" index="0" allow="pedestrian" speed="2.78" length="12.69" shape="277.07,898.74 273.99,897.25 271.33,895.90 268.59,894.84 265.29,894.25"/>
    </edge>
    <edge id=":721437426_1" function="internal">
        <lane id=":721437426_1_0" index="0" allow="pedestrian" speed="2.78" length="18.78" shape="277.07,898.74 271.61,895.72 269.94,893.05 272.06,890.71 277.97,888.72"/>
    </edge>
    <edge id=":721437426_2" function="internal">
        <lane id=":721437426_2_0" index="0" allow="pedestrian" speed="2.78" length="4.67" shape="277.07,898.74 276.28,897.53 276.23,896.63 276.92,896.06 278.34,895.80"/>
    </edge>
    <edge id=":721437426_3" function="internal">
        <lane id=":721437426_3_0" index="0" allow="pedestrian" speed="2.78" length="7.43" shape="278.70,891.84 276.36,892.63 275.52,893.55 276.18,894.61 278.34,895.80"/>
    </edge>
    <edge id=":721437426_4" function="internal">
        <lane id=":721437426_4_0" index="0" allow="pedestrian" speed="2.78" length="13.70" shape="278.70,891.84 275.25,892.75 272.03,893.62 268.80,894.20 265.29,894.25"/>
    </edge>
    <edge id=":721437426_5" function="internal">
        <lane id=":721437426_5_0" index="0" allow="pedestrian" speed="2.78" length="4.67" shape="278.70,891.84 277.35,891.33 276.77,890.64 276.98,889.77 277.97,888.72"/>
    </edge>
    <edge id=":721437426_6" function="internal">
        <lane id=":721437426_6_0" index="0" allow="pedestrian" speed="2.78" length="12.72" shape="265.55,891.06 268.91,891.03 271.80,890.47 274.68,889.62 277.97,888.72"/>
    </edge>
    <edge id=":721437426_7" function="internal">
        <lane id=":721437426_7_0" index="0" allow="pedestrian" speed="2.78" length="13.72" shape="265.55,891.06 269.01,891.69 272.09,892.84 275.11,894.28 278.34,895.80"/>
    </edge>
    <edge id=":721437426_8" function="internal">
        <lane id=":721437426_8_0" index="0" allow="pedestrian" speed="2.78" length="4.67" shape="265.55,891.06 266.68,891.95 267.01,892.78 266.55,893.55 265.29,894.25"/>
    </edge>
    <edge id=":765703076_0" function="internal">
        <lane id=":765703076_0_0" index="0" allow="rail_electric" speed="83.33" length="3.00" shape="732.72,1400.83 731.09,1398.32"/>
    </edge>
    <edge id=":765703076_1" function="internal">
        <lane id=":765703076_1_0" index="0" allow="rail_electric" speed="0.01" length="0.10" shape="731.12,1398.29 731.09,1398.32"/>
    </edge>
    <edge id=":765703090_0" function="internal">
        <lane id=":765703090_0_0" index="0" allow="pedestrian" speed="2.78" length="7.48" shape="550.19,997.49 548.54,998.68 546.88,999.07 545.22,998.68 543.57,997.49"/>
    </edge>
    <edge id=":765703090_1" function="internal">
        <lane id=":765703090_1_0" index="0" allow="pedestrian" speed="2.78" length="1.44" shape="550.19,997.49 548.77,997.74"/>
    </edge>
    <edge id=":765703090_4" function="internal">
        <lane id=":765703090_4_0" index="0" allow="pedestrian" speed="2.78" length="3.23" shape="548.77,997.74 547.93,997.44 547.67,996.58 547.98,995.18"/>
    </edge>
    <edge id=":765703090_2" function="internal">
        <lane id=":765703090_2_0" index="0" allow="pedestrian" speed="2.78" length="2.49" shape="545.77,995.18 546.33,995.57 546.88,995.70 547.43,995.57 547.98,995.18"/>
    </edge>
    <edge id=":765703090_3" function="internal">
        <lane id=":765703090_3_0" index="0" allow="pedestrian" speed="2.78" length="1.30" shape="545.77,995.18 546.06,996.45"/>
    </edge>
    <edge id=":765703090_5" function="internal">
        <lane id=":765703090_5_0" index="0" allow="pedestrian" speed="2.78" length="3.37" shape="546.06,996.45 546.09,996.58 545.83,997.44 544.99,997.74 543.57,997.49"/>
    </edge>
    <edge id=":806386164_0" function="internal">
        <lane id=":806386164_0_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="338.11,527.35 338.88,526.12 339.66,525.70 340.47,526.08 341.31,527.25"/>
    </edge>
    <edge id=":806390749_0" function="internal">
        <lane id=":806390749_0_0" index="0" allow="delivery" speed="5.56" length="0.10" shape="302.26,597.38 302.26,597.38"/>
    </edge>
    <edge id=":806390749_1" function="internal">
        <lane id=":806390749_1_0" index="0" allow="delivery" speed="5.56" length="2.34" shape="302.26,597.38 301.05,596.59 300.64,595.80"/>
    </edge>
    <edge id=":806390749_4" function="internal">
        <lane id=":806390749_4_0" index="0" allow="delivery" speed="5.56" length="2.34" shape="300.64,595.80 301.03,594.99 302.22,594.18"/>
    </edge>
    <edge id=":806390749_2" function="internal">
        <lane id=":806390749_2_0" index="0" allow="delivery" speed="5.56" length="0.10" shape="302.22,594.18 302.22,594.18"/>
    </edge>
    <edge id=":806390749_3" function="internal">
        <lane id=":806390749_3_0" index="0" allow="delivery" speed="5.56" length="2.34" shape="302.22,594.18 303.43,594.97 303.84,595.76"/>
    </edge>
    <edge id=":806390749_5" function="internal">
        <lane id=":806390749_5_0" index="0" allow="delivery" speed="5.56" length="2.34" shape="303.84,595.76 303.45,596.57 302.26,597.38"/>
    </edge>
    <edge id=":853135507_0" function="internal">
        <lane id=":853135507_0_0" index="0" allow="pedestrian" speed="8.33" length="0.46" shape="344.81,534.83 344.67,534.85 344.58,534.89 344.49,534.91 344.35,534.90"/>
    </edge>
    <edge id=":853135507_1" function="internal">
        <lane id=":853135507_1_0" index="0" allow="pedestrian" speed="8.33" length="1.44" shape="344.81,534.83 343.55,534.11"/>
    </edge>
    <edge id=":853135507_4" function="internal">
        <lane id=":853135507_4_0" index="0" allow="pedestrian" speed="8.33" length="3.23" shape="343.55,534.11 343.09,533.35 343.43,532.52 344.57,531.63"/>
    </edge>
    <edge id=":853135507_2" function="internal">
        <lane id=":853135507_2_0" index="0" allow="pedestrian" speed="8.33" length="0.40" shape="344.95,531.76 344.57,531.63"/>
    </edge>
    <edge id=":853135507_3" function="internal">
        <lane id=":853135507_3_0" index="0" allow="pedestrian" speed="8.33" length="2.34" shape="344.95,531.76 345.98,532.77 346.23,533.63"/>
    </edge>
    <edge id=":853135507_5" function="internal">
        <lane id=":853135507_5_0" index="0" allow="pedestrian" speed="8.33" length="2.34" shape="346.23,533.63 345.68,534.34 344.35,534.90"/>
    </edge>
    <edge id=":853135513_0" function="internal">
        <lane id=":853135513_0_0" index="0" allow="pedestrian" speed="8.33" length="9.56" shape="338.43,537.96 338.14,528.40"/>
    </edge>
    <edge id=":853135513_1" function="internal">
        <lane id=":853135513_1_0" index="0" allow="pedestrian" speed="8.33" length="10.72" shape="338.43,537.96 338.74,534.76 339.90,532.66 341.90,531.65 344.76,531.72"/>
    </edge>
    <edge id=":853135513_2" function="internal">
        <lane id=":853135513_2_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="338.43,537.96 339.19,536.73 339.98,536.31 340.79,536.68 341.63,537.86"/>
    </edge>
    <edge id=":853135513_3" function="internal">
        <lane id=":853135513_3_0" index="0" allow="pedestrian" speed="8.33" length="4.69" shape="344.16,534.87 343.01,534.87 342.21,535.36 341.75,536.36 341.63,537.86"/>
    </edge>
    <edge id=":853135513_4" function="internal">
        <lane id=":853135513_4_0" index="0" allow="pedestrian" speed="8.33" length="9.66" shape="344.16,534.87 341.58,534.04 339.72,532.69 338.58,530.81 338.14,528.40"/>
    </edge>
    <edge id=":853135513_5" function="internal">
        <lane id=":853135513_5_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="344.16,534.87 343.13,533.86 342.89,533.00 343.43,532.29 344.76,531.72"/>
    </edge>
    <edge id=":853135513_6" function="internal">
        <lane id=":853135513_6_0" index="0" allow="pedestrian" speed="8.33" length="5.28" shape="341.34,528.30 341.58,529.56 342.24,530.55 343.29,531.27 344.76,531.72"/>
    </edge>
    <edge id=":853135513_7" function="internal">
        <lane id=":853135513_7_0" index="0" allow="pedestrian" speed="8.33" length="9.56" shape="341.34,528.30 341.63,537.86"/>
    </edge>
    <edge id=":853135513_8" function="internal">
        <lane id=":853135513_8_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="341.34,528.30 340.58,529.53 339.79,529.95 338.98,529.57 338.14,528.40"/>
    </edge>
    <edge id=":853135516_0" function="internal">
        <lane id=":853135516_0_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="362.83,536.69 362.54,527.28"/>
    </edge>
    <edge id=":853135516_1" function="internal">
        <lane id=":853135516_1_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="362.83,536.69 363.59,535.47 364.38,535.05 365.19,535.42 366.02,536.60"/>
    </edge>
    <edge id=":853135516_2" function="internal">
        <lane id=":853135516_2_0" index="0" allow="delivery" speed="5.56" length="9.43" shape="365.74,527.17 366.02,536.60"/>
    </edge>
    <edge id=":853135516_3" function="internal">
        <lane id=":853135516_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="365.74,527.17 364.98,528.40 364.19,528.83 363.38,528.45 362.54,527.28"/>
    </edge>
    <edge id=":853135516_4" function="internal">
        <lane id=":853135516_4_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="359.34,530.56 360.59,531.27 361.05,532.04 360.71,532.86 359.57,533.75"/>
    </edge>
    <edge id=":979119480_0" function="internal">
        <lane id=":979119480_0_0" index="0" allow="pedestrian" speed="8.33" length="4.77" shape="632.80,360.07 633.66,358.88 634.49,358.50 635.29,358.94 636.06,360.19"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_0" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.39" shape="681.04,651.62 678.25,651.23 675.79,652.12 673.63,654.29 671.78,657.73"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_1" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_1_0" index="0" disallow="pedestrian" speed="13.89" length="28.61" shape="681.04,651.62 673.09,648.91 667.56,647.32 661.93,646.16 653.65,644.74"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_1_1" index="1" disallow="pedestrian" speed="13.89" length="28.61" shape="682.17,648.62 674.05,645.86 668.41,644.23 662.65,643.03 654.19,641.58"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_3" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_3_0" index="0" disallow="pedestrian" speed="13.89" length="17.55" shape="682.17,648.62 676.62,644.60 672.82,637.96 672.18,634.99"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_4" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_4_0" index="0" disallow="pedestrian" speed="13.89" length="13.41" shape="682.17,648.62 679.16,644.40 678.83,641.19 681.20,639.01 682.93,638.61"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_20" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_20_0" index="0" disallow="pedestrian" speed="13.89" length="11.91" shape="672.18,634.99 671.17,630.31 672.06,623.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_21" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_21_0" index="0" disallow="pedestrian" speed="13.89" length="3.42" shape="682.93,638.61 686.27,637.85"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_5" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_5_0" index="0" disallow="pedestrian" speed="13.89" length="8.99" shape="684.08,627.65 683.61,630.07 684.01,632.08 685.28,633.68 687.41,634.86"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_6" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_6_0" index="0" disallow="pedestrian" speed="13.89" length="32.43" shape="684.08,627.65 671.78,657.73"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_6_1" index="1" disallow="pedestrian" speed="13.89" length="32.43" shape="681.08,626.55 668.83,656.51"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_8" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_8_0" index="0" disallow="pedestrian" speed="13.89" length="18.04" shape="681.08,626.55 676.95,632.49 669.89,637.63 667.97,638.42"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_9" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_9_0" index="0" disallow="pedestrian" speed="13.89" length="10.65" shape="681.08,626.55 677.58,629.10 674.91,629.40 673.07,627.45 672.85,626.52"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_22" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_22_0" index="0" disallow="pedestrian" speed="13.89" length="14.31" shape="667.97,638.42 661.70,640.99 654.19,641.58"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_23" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_23_0" index="0" disallow="pedestrian" speed="13.89" length="3.37" shape="672.85,626.52 672.06,623.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_10" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.03" shape="656.51,627.98 661.04,628.04 664.64,627.09 667.31,625.12 669.06,622.14"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_11" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_11_0" index="0" disallow="pedestrian" speed="13.89" length="31.48" shape="656.51,627.98 665.65,629.03 672.29,630.06 678.76,631.78 687.41,634.86"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_11_1" index="1" disallow="pedestrian" speed="13.89" length="31.48" shape="655.97,631.14 665.02,632.16 671.45,633.14 677.71,634.80 686.27,637.85"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_13" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_13_0" index="0" disallow="pedestrian" speed="13.89" length="16.61" shape="655.97,631.14 662.18,634.37 666.99,641.12 667.38,642.38"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_14" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_14_0" index="0" disallow="pedestrian" speed="13.89" length="12.08" shape="655.97,631.14 659.44,634.42 660.30,637.25 658.55,639.64 657.28,640.20"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_24" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_24_0" index="0" disallow="pedestrian" speed="13.89" length="14.48" shape="667.38,642.38 669.49,649.22 668.83,656.51"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_25" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_25_0" index="0" disallow="pedestrian" speed="13.89" length="3.39" shape="657.28,640.20 654.19,641.58"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_15" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_15_0" index="0" disallow="pedestrian" speed="13.89" length="9.78" shape="657.68,651.89 658.24,649.15 657.75,647.05 656.22,645.58 653.65,644.74"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_16" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_16_0" index="0" disallow="pedestrian" speed="13.89" length="31.92" shape="657.68,651.89 669.06,622.14"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_16_1" index="1" disallow="pedestrian" speed="13.89" length="31.92" shape="660.64,653.11 672.06,623.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_18" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_18_0" index="0" disallow="pedestrian" speed="13.89" length="18.74" shape="660.64,653.11 664.78,646.77 671.58,641.20 673.75,640.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_19" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_19_0" index="0" disallow="pedestrian" speed="13.89" length="9.54" shape="660.64,653.11 663.96,650.89 666.43,650.72 668.05,652.59 668.17,653.17"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_26" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_26_0" index="0" disallow="pedestrian" speed="13.89" length="13.04" shape="673.75,640.24 679.32,637.78 686.27,637.85"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_27" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_27_0" index="0" disallow="pedestrian" speed="13.89" length="3.40" shape="668.17,653.17 668.83,656.51"/>
    </edge>
    <edge id=":cluster_26153648_34043448_0" function="internal">
        <lane id=":cluster_26153648_34043448_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.94" shape="625.99,856.07 625.12,871.04"/>
        <lane id=":cluster_26153648_34043448_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.94" shape="622.79,856.00 621.92,870.86"/>
    </edge>
    <edge id=":cluster_26153648_34043448_2" function="internal">
        <lane id=":cluster_26153648_34043448_2_0" index="0" disallow="pedestrian" speed="11.11" length="8.73" shape="622.79,856.00 621.52,860.31 618.34,863.12"/>
    </edge>
    <edge id=":cluster_26153648_34043448_3" function="internal">
        <lane id=":cluster_26153648_34043448_3_0" index="0" disallow="pedestrian" speed="13.89" length="6.75" shape="622.79,856.00 621.00,858.57 619.25,859.40 617.76,858.61"/>
    </edge>
    <edge id=":cluster_26153648_34043448_11" function="internal">
        <lane id=":cluster_26153648_34043448_11_0" index="0" disallow="pedestrian" speed="11.11" length="12.28" shape="618.34,863.12 613.24,864.42 606.22,864.23"/>
    </edge>
    <edge id=":cluster_26153648_34043448_12" function="internal">
        <lane id=":cluster_26153648_34043448_12_0" index="0" disallow="pedestrian" speed="13.89" length="3.38" shape="617.76,858.61 617.53,858.49 615.85,855.86"/>
    </edge>
    <edge id=":cluster_26153648_34043448_4" function="internal">
        <lane id=":cluster_26153648_34043448_4_0" index="0" disallow="pedestrian" speed="11.11" length="9.36" shape="606.60,861.05 609.20,860.99 611.08,860.09 612.23,858.35 612.65,855.79"/>
    </edge>
    <edge id=":cluster_26153648_34043448_5" function="internal">
        <lane id=":cluster_26153648_34043448_5_0" index="0" disallow="pedestrian" speed="11.11" length="19.93" shape="606.60,861.05 613.46,862.36 618.31,864.44 621.13,867.27 621.92,870.86"/>
    </edge>
    <edge id=":cluster_26153648_34043448_6" function="internal">
        <lane id=":cluster_26153648_34043448_6_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="606.60,861.05 607.70,861.99 608.00,862.83 607.51,863.57 606.22,864.23"/>
    </edge>
    <edge id=":cluster_26153648_34043448_7" function="internal">
        <lane id=":cluster_26153648_34043448_7_0" index="0" disallow="pedestrian" speed="11.11" length="9.62" shape="612.27,870.34 611.96,867.94 610.84,866.13 608.93,864.89 606.22,864.23"/>
    </edge>
    <edge id=":cluster_26153648_34043448_8" function="internal">
        <lane id=":cluster_26153648_34043448_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.61" shape="612.27,870.34 612.65,855.79"/>
        <lane id=":cluster_26153648_34043448_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.61" shape="615.46,870.52 615.85,855.86"/>
    </edge>
    <edge id=":cluster_26153648_34043448_10" function="internal">
        <lane id=":cluster_26153648_34043448_10_0" index="0" disallow="pedestrian" speed="13.89" length="6.06" shape="615.46,870.52 617.21,868.18 618.87,867.46 620.03,868.12"/>
    </edge>
    <edge id=":cluster_26153648_34043448_13" function="internal">
        <lane id=":cluster_26153648_34043448_13_0" index="0" disallow="pedestrian" speed="13.89" length="3.38" shape="620.03,868.12 620.44,868.35 621.92,870.86"/>
    </edge>
    <edge id=":cluster_26153656_34673725_0" function="internal">
        <lane id=":cluster_26153656_34673725_0_0" index="0" disallow="pedestrian" speed="11.11" length="9.66" shape="547.74,639.80 547.29,637.18 546.12,635.31 544.24,634.21 541.65,633.86"/>
    </edge>
    <edge id=":cluster_26153656_34673725_1" function="internal">
        <lane id=":cluster_26153656_34673725_1_0" index="0" disallow="pedestrian" speed="8.33" length="25.67" shape="547.74,639.80 547.02,614.15"/>
    </edge>
    <edge id=":cluster_26153656_34673725_2" function="internal">
        <lane id=":cluster_26153656_34673725_2_0" index="0" disallow="pedestrian" speed="11.11" length="20.33" shape="547.74,639.80 548.39,634.47 550.39,628.95 553.34,624.65 556.82,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_3" function="internal">
        <lane id=":cluster_26153656_34673725_3_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="547.74,639.80 548.50,638.58 549.29,638.15 550.10,638.52 550.94,639.70"/>
    </edge>
    <edge id=":cluster_26153656_34673725_4" function="internal">
        <lane id=":cluster_26153656_34673725_4_0" index="0" disallow="pedestrian" speed="11.11" length="9.23" shape="556.56,634.05 554.03,634.32 552.25,635.36 551.22,637.15 550.94,639.70"/>
    </edge>
    <edge id=":cluster_26153656_34673725_5" function="internal">
        <lane id=":cluster_26153656_34673725_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.96" shape="556.56,634.05 541.65,633.86"/>
        <lane id=":cluster_26153656_34673725_5_1" index="1" disallow="pedestrian" speed="13.89" length="14.96" shape="556.63,630.85 541.62,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_7" function="internal">
        <lane id=":cluster_26153656_34673725_7_0" index="0" disallow="pedestrian" speed="11.11" length="9.30" shape="556.63,630.85 553.21,629.07 550.16,624.84 550.07,624.64"/>
    </edge>
    <edge id=":cluster_26153656_34673725_8" function="internal">
        <lane id=":cluster_26153656_34673725_8_0" index="0" disallow="pedestrian" speed="13.89" length="8.08" shape="556.63,630.85 553.72,628.81 552.78,626.81 553.81,624.86 553.91,624.80"/>
    </edge>
    <edge id=":cluster_26153656_34673725_18" function="internal">
        <lane id=":cluster_26153656_34673725_18_0" index="0" disallow="pedestrian" speed="11.11" length="10.99" shape="550.07,624.64 547.94,619.44 547.02,614.15"/>
    </edge>
    <edge id=":cluster_26153656_34673725_19" function="internal">
        <lane id=":cluster_26153656_34673725_19_0" index="0" disallow="pedestrian" speed="13.89" length="3.44" shape="553.91,624.80 556.82,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_9" function="internal">
        <lane id=":cluster_26153656_34673725_9_0" index="0" disallow="pedestrian" speed="11.11" length="9.88" shape="550.22,614.07 550.69,616.50 551.95,618.26 554.02,619.35 556.89,619.76"/>
    </edge>
    <edge id=":cluster_26153656_34673725_10" function="internal">
        <lane id=":cluster_26153656_34673725_10_0" index="0" disallow="pedestrian" speed="8.33" length="25.64" shape="550.22,614.07 550.94,639.70"/>
    </edge>
    <edge id=":cluster_26153656_34673725_11" function="internal">
        <lane id=":cluster_26153656_34673725_11_0" index="0" disallow="pedestrian" speed="11.11" length="19.75" shape="550.22,614.07 549.57,619.28 547.66,624.68 544.88,628.92 541.62,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_12" function="internal">
        <lane id=":cluster_26153656_34673725_12_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="550.22,614.07 549.45,615.29 548.66,615.71 547.85,615.33 547.02,614.15"/>
    </edge>
    <edge id=":cluster_26153656_34673725_13" function="internal">
        <lane id=":cluster_26153656_34673725_13_0" index="0" disallow="pedestrian" speed="11.11" length="9.06" shape="541.51,619.94 543.97,619.47 545.71,618.35 546.73,616.57 547.02,614.15"/>
    </edge>
    <edge id=":cluster_26153656_34673725_14" function="internal">
        <lane id=":cluster_26153656_34673725_14_0" index="0" disallow="pedestrian" speed="13.89" length="15.33" shape="541.51,619.94 556.89,619.76"/>
        <lane id=":cluster_26153656_34673725_14_1" index="1" disallow="pedestrian" speed="13.89" length="15.33" shape="541.54,623.14 556.82,622.96"/>
    </edge>
    <edge id=":cluster_26153656_34673725_16" function="internal">
        <lane id=":cluster_26153656_34673725_16_0" index="0" disallow="pedestrian" speed="11.11" length="9.03" shape="541.54,623.14 544.84,624.74 547.82,628.96 547.89,629.14"/>
    </edge>
    <edge id=":cluster_26153656_34673725_17" function="internal">
        <lane id=":cluster_26153656_34673725_17_0" index="0" disallow="pedestrian" speed="13.89" length="7.59" shape="541.54,623.14 544.38,624.99 545.34,626.86 544.42,628.75"/>
    </edge>
    <edge id=":cluster_26153656_34673725_20" function="internal">
        <lane id=":cluster_26153656_34673725_20_0" index="0" disallow="pedestrian" speed="11.11" length="11.05" shape="547.89,629.14 550.00,634.40 550.94,639.70"/>
    </edge>
    <edge id=":cluster_26153656_34673725_21" function="internal">
        <lane id=":cluster_26153656_34673725_21_0" index="0" disallow="pedestrian" speed="13.89" length="3.39" shape="544.42,628.75 541.62,630.66"/>
    </edge>
    <edge id=":cluster_269964112_269964114_0" function="internal">
        <lane id=":cluster_269964112_269964114_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.24" shape="872.40,722.89 869.91,722.28 867.86,722.61 866.24,723.90 865.06,726.14"/>
    </edge>
    <edge id=":cluster_269964112_269964114_1" function="internal">
        <lane id=":cluster_269964112_269964114_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.09" shape="872.40,722.89 857.51,716.87"/>
        <lane id=":cluster_269964112_269964114_1_1" index="1" disallow="pedestrian" speed="13.89" length="16.09" shape="873.65,719.95 858.71,713.91"/>
    </edge>
    <edge id=":cluster_269964112_269964114_3" function="internal">
        <lane id=":cluster_269964112_269964114_3_0" index="0" disallow="pedestrian" speed="11.11" length="10.25" shape="873.65,719.95 870.98,716.95 869.55,711.59 869.53,710.91"/>
    </edge>
    <edge id=":cluster_269964112_269964114_4" function="internal">
        <lane id=":cluster_269964112_269964114_4_0" index="0" disallow="pedestrian" speed="13.89" length="8.81" shape="873.65,719.95 871.59,716.79 871.45,714.46 873.24,712.94 873.60,712.88"/>
    </edge>
    <edge id=":cluster_269964112_269964114_18" function="internal">
        <lane id=":cluster_269964112_269964114_18_0" index="0" disallow="pedestrian" speed="11.11" length="11.31" shape="869.53,710.91 869.36,705.34 870.37,699.69"/>
    </edge>
    <edge id=":cluster_269964112_269964114_19" function="internal">
        <lane id=":cluster_269964112_269964114_19_0" index="0" disallow="pedestrian" speed="13.89" length="3.41" shape="873.60,712.88 876.95,712.26"/>
    </edge>
    <edge id=":cluster_269964112_269964114_5" function="internal">
        <lane id=":cluster_269964112_269964114_5_0" index="0" disallow="pedestrian" speed="11.11" length="11.02" shape="873.41,700.70 872.99,703.39 873.65,705.73 875.39,707.70 878.20,709.31"/>
    </edge>
    <edge id=":cluster_269964112_269964114_6" function="internal">
        <lane id=":cluster_269964112_269964114_6_0" index="0" disallow="pedestrian" speed="11.11" length="26.78" shape="873.41,700.70 865.06,726.14"/>
    </edge>
    <edge id=":cluster_269964112_269964114_7" function="internal">
        <lane id=":cluster_269964112_269964114_7_0" index="0" disallow="pedestrian" speed="11.11" length="22.26" shape="873.41,700.70 870.39,707.86 866.93,712.45 863.04,714.46 858.71,713.91"/>
    </edge>
    <edge id=":cluster_269964112_269964114_8" function="internal">
        <lane id=":cluster_269964112_269964114_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="873.41,700.70 872.27,701.58 871.39,701.71 870.75,701.08 870.37,699.69"/>
    </edge>
    <edge id=":cluster_269964112_269964114_9" function="internal">
        <lane id=":cluster_269964112_269964114_9_0" index="0" disallow="pedestrian" speed="11.11" length="9.25" shape="863.12,703.05 865.60,703.65 867.64,703.29 869.23,701.97 870.37,699.69"/>
    </edge>
    <edge id=":cluster_269964112_269964114_10" function="internal">
        <lane id=":cluster_269964112_269964114_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.31" shape="863.12,703.05 878.20,709.31"/>
        <lane id=":cluster_269964112_269964114_10_1" index="1" disallow="pedestrian" speed="13.89" length="16.31" shape="861.91,706.01 876.95,712.26"/>
    </edge>
    <edge id=":cluster_269964112_269964114_12" function="internal">
        <lane id=":cluster_269964112_269964114_12_0" index="0" disallow="pedestrian" speed="13.89" length="10.35" shape="861.91,706.01 864.62,709.02 866.02,714.35 866.04,715.14"/>
    </edge>
    <edge id=":cluster_269964112_269964114_13" function="internal">
        <lane id=":cluster_269964112_269964114_13_0" index="0" disallow="pedestrian" speed="13.89" length="9.05" shape="861.91,706.01 864.07,709.19 864.26,711.56 862.47,713.13 862.04,713.22"/>
    </edge>
    <edge id=":cluster_269964112_269964114_20" function="internal">
        <lane id=":cluster_269964112_269964114_20_0" index="0" disallow="pedestrian" speed="13.89" length="11.11" shape="866.04,715.14 866.16,720.55 865.06,726.14"/>
    </edge>
    <edge id=":cluster_269964112_269964114_21" function="internal">
        <lane id=":cluster_269964112_269964114_21_0" index="0" disallow="pedestrian" speed="13.89" length="3.39" shape="862.04,713.22 858.71,713.91"/>
    </edge>
    <edge id=":cluster_269964112_269964114_14" function="internal">
        <lane id=":cluster_269964112_269964114_14_0" index="0" disallow="pedestrian" speed="13.89" length="10.56" shape="862.05,725.08 862.50,722.48 861.90,720.24 860.23,718.37 857.51,716.87"/>
    </edge>
    <edge id=":cluster_269964112_269964114_15" function="internal">
        <lane id=":cluster_269964112_269964114_15_0" index="0" disallow="pedestrian" speed="11.11" length="26.72" shape="862.05,725.08 870.37,699.69"/>
    </edge>
    <edge id=":cluster_269964112_269964114_16" function="internal">
        <lane id=":cluster_269964112_269964114_16_0" index="0" disallow="pedestrian" speed="13.89" length="22.15" shape="862.05,725.08 865.19,718.02 868.71,713.53 872.63,711.61 876.95,712.26"/>
    </edge>
    <edge id=":cluster_269964112_269964114_17" function="internal">
        <lane id=":cluster_269964112_269964114_17_0" index="0" disallow="pedestrian" speed="13.89" length="4.67" shape="862.05,725.08 863.20,724.21 864.09,724.10 864.71,724.74 865.06,726.14"/>
    </edge>
    <edge id=":cluster_270703615_622360014_0" function="internal">
        <lane id=":cluster_270703615_622360014_0_0" index="0" allow="pedestrian" speed="8.33" length="19.51" shape="387.20,463.08 385.36,464.22 384.04,467.63 383.24,473.31 382.96,481.26"/>
    </edge>
    <edge id=":cluster_270703615_622360014_1" function="internal">
        <lane id=":cluster_270703615_622360014_1_0" index="0" allow="pedestrian" speed="8.33" length="18.98" shape="387.20,463.08 384.14,465.45 381.91,470.65 379.67,475.82 376.62,478.12"/>
    </edge>
    <edge id=":cluster_270703615_622360014_2" function="internal">
        <lane id=":cluster_270703615_622360014_2_0" index="0" allow="pedestrian" speed="8.33" length="10.51" shape="387.20,463.08 384.32,462.68 382.32,461.44 381.21,459.37 380.99,456.47"/>
    </edge>
    <edge id=":cluster_270703615_622360014_3" function="internal">
        <lane id=":cluster_270703615_622360014_3_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="387.20,463.08 386.00,462.29 385.59,461.49 385.99,460.69 387.19,459.88"/>
    </edge>
    <edge id=":cluster_270703615_622360014_4" function="internal">
        <lane id=":cluster_270703615_622360014_4_0" index="0" allow="pedestrian" speed="8.33" length="5.09" shape="384.18,456.68 384.29,458.09 384.83,459.09 385.79,459.69 387.19,459.88"/>
    </edge>
    <edge id=":cluster_270703615_622360014_5" function="internal">
        <lane id=":cluster_270703615_622360014_5_0" index="0" allow="pedestrian" speed="8.33" length="24.61" shape="384.18,456.68 382.96,481.26"/>
    </edge>
    <edge id=":cluster_270703615_622360014_6" function="internal">
        <lane id=":cluster_270703615_622360014_6_0" index="0" allow="pedestrian" speed="8.33" length="24.00" shape="384.18,456.68 383.17,466.11 381.57,472.83 379.39,476.83 376.62,478.12"/>
    </edge>
    <edge id=":cluster_270703615_622360014_7" function="internal">
        <lane id=":cluster_270703615_622360014_7_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="384.18,456.68 383.31,457.83 382.48,458.17 381.71,457.72 380.99,456.47"/>
    </edge>
    <edge id=":cluster_270703615_622360014_8" function="internal">
        <lane id=":cluster_270703615_622360014_8_0" index="0" allow="pedestrian" speed="8.33" length="19.43" shape="376.71,474.92 378.12,473.79 379.31,470.34 380.26,464.57 380.99,456.47"/>
    </edge>
    <edge id=":cluster_270703615_622360014_9" function="internal">
        <lane id=":cluster_270703615_622360014_9_0" index="0" allow="pedestrian" speed="8.33" length="18.93" shape="376.71,474.92 379.76,472.62 381.95,467.45 384.14,462.25 387.19,459.88"/>
    </edge>
    <edge id=":cluster_270703615_622360014_10" function="internal">
        <lane id=":cluster_270703615_622360014_10_0" index="0" allow="pedestrian" speed="8.33" length="10.11" shape="376.71,474.92 379.45,475.37 381.41,476.57 382.58,478.54 382.96,481.26"/>
    </edge>
    <edge id=":cluster_270703615_622360014_11" function="internal">
        <lane id=":cluster_270703615_622360014_11_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="376.71,474.92 377.89,475.75 378.26,476.57 377.84,477.35 376.62,478.12"/>
    </edge>
    <edge id=":cluster_270703615_622360014_12" function="internal">
        <lane id=":cluster_270703615_622360014_12_0" index="0" allow="pedestrian" speed="8.33" length="5.04" shape="379.76,481.25 379.57,479.91 378.98,478.94 377.99,478.34 376.62,478.12"/>
    </edge>
    <edge id=":cluster_270703615_622360014_13" function="internal">
        <lane id=":cluster_270703615_622360014_13_0" index="0" allow="pedestrian" speed="8.33" length="24.81" shape="379.76,481.25 380.99,456.47"/>
    </edge>
    <edge id=":cluster_270703615_622360014_14" function="internal">
        <lane id=":cluster_270703615_622360014_14_0" index="0" allow="pedestrian" speed="8.33" length="24.31" shape="379.76,481.25 380.24,471.91 381.64,465.24 383.95,461.23 387.19,459.88"/>
    </edge>
    <edge id=":cluster_270703615_622360014_15" function="internal">
        <lane id=":cluster_270703615_622360014_15_0" index="0" allow="pedestrian" speed="8.33" length="4.67" shape="379.76,481.25 380.56,480.06 381.36,479.66 382.16,480.06 382.96,481.26"/>
    </edge>
    <edge id=":cluster_339975567_43242046_0" function="internal">
        <lane id=":cluster_339975567_43242046_0_0" index="0" allow="delivery" speed="6.95" length="10.84" shape="935.76,531.20 933.50,530.56 931.50,531.25 929.75,533.28 928.26,536.66"/>
    </edge>
    <edge id=":cluster_339975567_43242046_1" function="internal">
        <lane id=":cluster_339975567_43242046_1_0" index="0" allow="delivery" speed="6.95" length="14.48" shape="935.76,531.20 932.66,530.09 929.60,529.83 926.08,529.58 921.62,528.51"/>
    </edge>
    <edge id=":cluster_339975567_43242046_2" function="internal">
        <lane id=":cluster_339975567_43242046_2_0" index="0" allow="delivery" speed="6.95" length="12.32" shape="935.76,531.20 932.43,528.96 930.39,526.61 929.63,524.15 930.15,521.58"/>
    </edge>
    <edge id=":cluster_339975567_43242046_3" function="internal">
        <lane id=":cluster_339975567_43242046_3_0" index="0" allow="delivery" speed="5.56" length="4.67" shape="935.76,531.20 935.10,529.92 935.13,529.03 935.87,528.52 937.31,528.40"/>
    </edge>
    <edge id=":cluster_339975567_43242046_4" function="internal">
        <lane id=":cluster_339975567_43242046_4_0" index="0" allow="delivery" speed="6.95" length="7.55" shape="933.07,522.88 932.91,524.19 933.56,525.54 935.03,526.95 937.31,528.40"/>
    </edge>
    <edge id=":cluster_339975567_43242046_5" function="internal">
        <lane id=":cluster_339975567_43242046_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.60" shape="933.07,522.88 931.40,526.88 930.43,529.68 929.58,532.53 928.26,536.66"/>
    </edge>
    <edge id=":cluster_339975567_43242046_6" function="internal">
        <lane id=":cluster_339975567_43242046_6_0" index="0" disallow="pedestrian" speed="8.33" length="2.87" shape="933.07,522.88 931.59,525.34"/>
    </edge>
    <edge id=":cluster_339975567_43242046_7" function="internal">
        <lane id=":cluster_339975567_43242046_7_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="933.07,522.88 931.86,523.66"/>
    </edge>
    <edge id=":cluster_339975567_43242046_16" function="internal">
        <lane id=":cluster_339975567_43242046_16_0" index="0" disallow="pedestrian" speed="8.33" length="11.42" shape="931.59,525.34 930.97,526.35 928.36,528.45 925.24,529.17 921.62,528.51"/>
    </edge>
    <edge id=":cluster_339975567_43242046_17" function="internal">
        <lane id=":cluster_339975567_43242046_17_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="931.86,523.66 930.96,523.70 930.39,523.01 930.15,521.58"/>
    </edge>
    <edge id=":cluster_339975567_43242046_8" function="internal">
        <lane id=":cluster_339975567_43242046_8_0" index="0" disallow="pedestrian" speed="8.33" length="9.45" shape="922.66,525.49 925.00,525.89 927.03,525.37 928.74,523.94 930.15,521.58"/>
    </edge>
    <edge id=":cluster_339975567_43242046_9" function="internal">
        <lane id=":cluster_339975567_43242046_9_0" index="0" allow="delivery" speed="6.95" length="15.01" shape="922.66,525.49 927.31,526.63 930.99,526.95 934.16,527.27 937.31,528.40"/>
    </edge>
    <edge id=":cluster_339975567_43242046_10" function="internal">
        <lane id=":cluster_339975567_43242046_10_0" index="0" disallow="pedestrian" speed="8.33" length="14.23" shape="922.66,525.49 926.16,527.27 928.26,529.73 928.96,532.86 928.26,536.66"/>
    </edge>
    <edge id=":cluster_339975567_43242046_11" function="internal">
        <lane id=":cluster_339975567_43242046_11_0" index="0" disallow="pedestrian" speed="8.33" length="4.67" shape="922.66,525.49 923.53,526.64 923.65,527.52 923.01,528.15 921.62,528.51"/>
    </edge>
    <edge id=":cluster_339975567_43242046_12" function="internal">
        <lane id=":cluster_339975567_43242046_12_0" index="0" disallow="pedestrian" speed="8.33" length="9.09" shape="925.23,535.63 925.67,533.21 925.21,531.22 923.86,529.66 921.62,528.51"/>
    </edge>
    <edge id=":cluster_339975567_43242046_13" function="internal">
        <lane id=":cluster_339975567_43242046_13_0" index="0" disallow="pedestrian" speed="8.33" length="14.90" shape="925.23,535.63 926.58,531.42 927.45,528.51 928.44,525.66 930.15,521.58"/>
    </edge>
    <edge id=":cluster_339975567_43242046_14" function="internal">
        <lane id=":cluster_339975567_43242046_14_0" index="0" allow="delivery" speed="6.95" length="5.30" shape="925.23,535.63 927.18,532.31 928.26,531.35"/>
    </edge>
    <edge id=":cluster_339975567_43242046_15" function="internal">
        <lane id=":cluster_339975567_43242046_15_0" index="0" disallow="pedestrian" speed="8.33" length="1.44" shape="925.23,535.63 926.37,534.75"/>
    </edge>
    <edge id=":cluster_339975567_43242046_18" function="internal">
        <lane id=":cluster_339975567_43242046_18_0" index="0" allow="delivery" speed="6.95" length="10.10" shape="928.26,531.35 930.31,529.51 933.92,527.96 937.31,528.40"/>
    </edge>
    <edge id=":cluster_339975567_43242046_19" function="internal">
        <lane id=":cluster_339975567_43242046_19_0" index="0" disallow="pedestrian" speed="8.33" length="3.23" shape="926.37,534.75 927.26,534.63 927.89,535.26 928.26,536.66"/>
    </edge>

    <edge id="-103268088#0" from="1356135515" to="1192507866" priority="-1" type="highway.service">
        <lane id="-103268088#0_0" index="0" allow="delivery" speed="5.56" length="41.71" shape="517.12,829.46 523.15,788.19"/>
    </edge>
    <edge id="-103268088#1" from="260700546" to="1356135515" priority="-1" type="highway.service">
        <lane id="-103268088#1_0" index="0" allow="delivery" speed="5.56" length="4.35" shape="515.13,843.07 515.76,838.76"/>
    </edge>
    <edge id="-108892340#0" from="564631546" to="53251264" priority="-1" type="highway.tertiary">
        <lane id="-108892340#0_0" index="0" allow="pedestrian" speed="13.89" length="25.67" width="2.00" shape="641.20,966.93 650.55,990.84"/>
        <lane id="-108892340#0_1" index="1" disallow="pedestrian" speed="13.89" length="25.67" shape="638.78,967.88 648.13,991.79"/>
    </edge>
    <edge id="-108892340#1" from="26155586" to="564631546" priority="-1" type="highway.tertiary" shape="619.35,917.75 621.82,929.64 635.56,964.03">
        <lane id="-108892340#1_0" index="0" allow="pedestrian" speed="13.89" length="40.49" width="2.00" shape="624.19,920.40 625.86,928.42 637.75,958.20"/>
        <lane id="-108892340#1_1" index="1" disallow="pedestrian" speed="13.89" length="40.49" shape="621.64,920.92 623.36,929.18 635.34,959.16"/>
    </edge>
    <edge id="-121068757" from="1356130762" to="1356130757" priority="-1" type="highway.footway" shape="529.40,567.93 536.29,567.53 547.48,567.02">
        <lane id="-121068757_0" index="0" allow="pedestrian" speed="8.33" length="11.35" shape="529.31,566.33 536.21,565.93 540.64,565.73"/>
    </edge>
    <edge id="-121068763" from="1356130769" to="1356130767" priority="-1" type="highway.service">
        <lane id="-121068763_0" index="0" allow="delivery" speed="5.56" length="32.16" shape="681.44,573.37 650.75,563.76"/>
    </edge>
    <edge id="-121068764" from="1356130749" to="1356130728" priority="-1" type="highway.service" shape="592.31,579.49 592.00,585.50 589.16,590.01 588.42,622.10">
        <lane id="-121068764_0" index="0" allow="delivery" speed="5.56" length="36.70" shape="593.91,579.57 593.58,586.00 590.75,590.49 590.17,615.44"/>
    </edge>
    <edge id="-121068765" from="1356130726" to="1356130740" priority="-1" type="highway.footway" shape="653.35,489.29 659.51,490.01 663.60,490.45">
        <lane id="-121068765_0" index="0" allow="pedestrian" speed="8.33" length="6.97" shape="653.54,487.70 659.69,488.42 660.46,488.50"/>
    </edge>
    <edge id="-121069898#0" from="1356135516" to="1356135515" priority="-1" type="highway.service">
        <lane id="-121069898#0_0" index="0" allow="delivery" speed="5.56" length="15.74" shape="497.99,829.88 513.58,832.09"/>
    </edge>
    <edge id="-121069898#1" from="1356135510" to="1356135516" priority="-1" type="highway.service" shape="483.92,787.73 476.65,828.48 493.30,830.83">
        <lane id="-121069898#1_0" index="0" allow="delivery" speed="5.56" length="49.99" shape="485.50,788.01 478.52,827.13 488.67,828.56"/>
    </edge>
    <edge id="-121069900" from="1356135516" to="1356135514" priority="-1" type="highway.footway" shape="493.30,830.83 491.66,838.88 490.38,845.88">
        <lane id="-121069900_0" index="0" allow="pedestrian" speed="8.33" length="3.63" shape="493.89,835.95 493.23,839.18 493.17,839.51"/>
    </edge>
    <edge id="-122351619" from="1367507446" to="1367507447" priority="-1" type="highway.service">
        <lane id="-122351619_0" index="0" allow="delivery" speed="5.56" length="30.93" shape="588.36,677.37 557.45,678.54"/>
    </edge>
    <edge id="-129013950" from="1424270250" to="1424270251" priority="-1" type="highway.footway">
        <lane id="-129013950_0" index="0" allow="pedestrian" speed="8.33" length="56.54" shape="787.41,932.08 733.33,915.57"/>
    </edge>
    <edge id="-129014453" from="1424274808" to="1424274807" priority="-1" type="highway.service" shape="890.87,768.77 882.24,795.98 843.94,782.71">
        <lane id="-129014453_0" index="0" allow="delivery" speed="5.56" length="65.60" shape="892.40,769.25 883.27,798.03 849.81,786.44"/>
    </edge>
    <edge id="-134220300" from="1476473561" to="1476473559" priority="-1" type="highway.service">
        <lane id="-134220300_0" index="0" allow="delivery" speed="5.56" length="23.44" shape="599.07,813.11 575.64,812.34"/>
    </edge>
    <edge id="-134220302" from="1476473555" to="1476473564" priority="-1" type="highway.service">
        <lane id="-134220302_0" index="0" allow="delivery" speed="5.56" length="16.18" shape="598.25,830.15 582.07,829.80"/>
    </edge>
    <edge id="-136492644" from="1497216949" to="1497216952" priority="-1" type="highway.service" shape="1017.74,461.14 1001.08,451.59 989.84,472.98 1010.00,485.23">
        <lane id="-136492644_0" index="0" allow="delivery" speed="5.56" length="60.63" shape="1016.94,462.53 1001.72,453.80 991.96,472.39 1010.83,483.86"/>
    </edge>
    <edge id="-159243113" from="63357043" to="34814866" priority="-1" type="highway.residential" shape="1137.58,0.00 1086.65,129.82 1061.04,197.70 1034.20,264.19 1002.99,329.05 979.73,400.06">
        <lane id="-159243113_0" index="0" allow="pedestrian" speed="8.33" length="421.62" width="2.00" shape="1141.49,1.53 1090.57,131.33 1064.95,199.23 1038.04,265.89 1006.89,330.62 986.40,393.18"/>
        <lane id="-159243113_1" index="1" disallow="pedestrian" speed="8.33" length="421.62" shape="1139.07,0.58 1088.14,130.39 1062.53,198.28 1035.66,264.84 1004.48,329.65 983.93,392.37"/>
    </edge>
    <edge id="-165574143" from="34814866" to="1771199559" priority="-1" type="highway.residential" shape="979.73,400.06 973.52,412.66 938.32,471.05">
        <lane id="-165574143_0" index="0" allow="pedestrian" speed="8.33" length="66.77" width="2.00" shape="980.08,408.84 977.21,414.68 946.04,466.38"/>
        <lane id="-165574143_1" index="1" disallow="pedestrian" speed="8.33" length="66.77" shape="977.75,407.70 974.93,413.43 943.81,465.04"/>
    </edge>
    <edge id="-177688392" from="979119480" to="260700116" priority="-1" type="highway.footway" shape="634.36,360.44 632.59,367.86 637.38,371.69">
        <lane id="-177688392_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="636.06,360.19 636.02,360.38"/>
    </edge>
    <edge id="-177688397" from="260700116" to="1881108785" priority="-1" type="highway.footway" shape="637.38,371.69 641.87,370.80 642.84,367.89 643.30,363.34 643.97,357.69 644.61,353.32 646.16,349.52 648.89,348.19 653.34,347.66 660.36,344.53 671.96,341.67">
        <lane id="-177688397_0" index="0" allow="pedestrian" speed="8.33" length="50.22" shape="640.17,369.50 640.65,369.41 641.27,367.55 641.71,363.16 642.38,357.48 643.06,352.90 644.91,348.35 648.43,346.63 652.91,346.10 659.84,343.01 671.58,340.12"/>
    </edge>
    <edge id="-179093197" from="1894312954" to="363611097" priority="-1" type="highway.footway" shape="360.79,511.65 319.89,513.25 316.13,515.82">
        <lane id="-179093197_0" index="0" allow="pedestrian" speed="8.33" length="38.89" shape="355.18,513.47 320.41,514.83 317.03,517.14"/>
    </edge>
    <edge id="-206498911#0" from="247378385" to="34677652" priority="-1" type="highway.residential">
        <lane id="-206498911#0_0" index="0" allow="pedestrian" speed="8.33" length="7.63" width="2.00" shape="567.98,853.80 575.55,854.72"/>
        <lane id="-206498911#0_1" index="1" disallow="pedestrian" speed="8.33" length="7.63" shape="567.66,856.38 575.24,857.30"/>
    </edge>
    <edge id="-206498911#1" from="260700546" to="247378385" priority="-1" type="highway.residential">
        <lane id="-206498911#1_0" index="0" allow="pedestrian" speed="8.33" length="37.35" width="2.00" shape="520.97,846.56 557.86,852.42"/>
        <lane id="-206498911#1_1" index="1" disallow="pedestrian" speed="8.33" length="37.35" shape="520.57,849.13 557.45,854.99"/>
    </edge>
    <edge id="-206498911#2" from="1356135514" to="260700546" priority="-1" type="highway.residential">
        <lane id="-206498911#2_0" index="0" allow="pedestrian" speed="8.33" length="16.10" width="2.00" shape="495.80,842.50 511.69,845.07"/>
        <lane id="-206498911#2_1" index="1" disallow="pedestrian" speed="8.33" length="16.10" shape="495.38,845.07 511.28,847.64"/>
    </edge>
    <edge id="-206498911#3" from="26153898" to="1356135514" priority="-1" type="highway.residential" shape="170.34,794.19 173.56,794.71 490.38,845.88">
        <lane id="-206498911#3_0" index="0" allow="pedestrian" speed="8.33" length="319.59" width="2.00" shape="171.01,790.04 174.23,790.56 486.52,841.00"/>
        <lane id="-206498911#3_1" index="1" disallow="pedestrian" speed="8.33" length="319.59" shape="170.60,792.61 173.82,793.13 486.10,843.57"/>
    </edge>
    <edge id="-22959383" from="247378385" to="1757034233" priority="-1" type="highway.unclassified" shape="561.16,857.20 567.39,929.99 567.35,990.31 565.62,1030.67 575.24,1048.19">
        <lane id="-22959383_0" index="0" speed="22.22" length="185.09" shape="563.43,865.02 568.99,929.92 568.95,990.34 567.24,1030.29 576.64,1047.42"/>
    </edge>
    <edge id="-24038475#0" from="260700116" to="34677711" priority="-1" type="highway.footway" shape="637.38,371.69 587.12,356.45 581.59,354.78 565.93,346.79 563.39,345.47 542.04,347.09 532.52,343.17">
        <lane id="-24038475#0_0" index="0" allow="pedestrian" speed="8.33" length="91.07" shape="626.91,370.19 586.66,357.98 580.99,356.27 565.20,348.21 563.06,347.10 541.78,348.71 540.30,348.10"/>
    </edge>
    <edge id="-24038475#1" from="277310879" to="260700116" priority="-1" type="highway.footway">
        <lane id="-24038475#1_0" index="0" allow="pedestrian" speed="8.33" length="5.78" shape="632.73,381.24 634.45,375.72"/>
    </edge>
    <edge id="-24038475#2" from="278878848" to="277310879" priority="-1" type="highway.footway">
        <lane id="-24038475#2_0" index="0" allow="pedestrian" speed="8.33" length="27.95" shape="621.64,416.92 629.94,390.23"/>
    </edge>
    <edge id="-24038534#0" from="260700545" to="34677659" priority="-1" type="highway.service">
        <lane id="-24038534#0_0" index="0" allow="delivery" speed="5.56" length="19.37" shape="529.38,778.33 547.26,770.90"/>
    </edge>
    <edge id="-24038534#1" from="271359580" to="260700545" priority="-1" type="highway.service" shape="421.04,634.48 423.47,683.13 440.06,701.59 467.55,703.92 467.62,728.47 482.24,729.37 482.51,768.66 527.28,780.93">
        <lane id="-24038534#1_0" index="0" allow="delivery" speed="5.56" length="212.40" shape="422.98,641.19 425.04,682.48 440.83,700.05 469.15,702.45 469.22,726.97 483.83,727.86 484.10,767.44 522.96,778.09"/>
    </edge>
    <edge id="-24396404" from="264778811" to="264778809" priority="-1" type="highway.service" shape="585.79,519.86 588.61,472.85 542.63,471.45">
        <lane id="-24396404_0" index="0" allow="delivery" speed="5.56" length="79.66" shape="584.38,516.67 586.91,474.40 549.62,473.26"/>
    </edge>
    <edge id="-25068137" from="269964106" to="269964108" priority="-1" type="highway.residential" shape="787.33,952.59 783.77,964.37 767.81,1011.46 755.69,1050.44 741.94,1086.85">
        <lane id="-25068137_0" index="0" allow="pedestrian" speed="8.33" length="133.58" width="2.00" shape="788.93,961.83 787.77,965.65 771.80,1012.76 759.66,1051.81 745.87,1088.33"/>
        <lane id="-25068137_1" index="1" disallow="pedestrian" speed="8.33" length="133.58" shape="786.44,961.08 785.29,964.86 769.33,1011.95 757.20,1050.96 743.44,1087.42"/>
    </edge>
    <edge id="-25068700" from="445100348" to="247378375" priority="-1" type="highway.unclassified" shape="308.81,969.86 309.39,967.52 356.14,970.13 371.60,971.83 382.68,974.47 392.67,976.95 400.93,980.23 418.09,988.27 465.32,1014.37 492.03,1029.94 512.32,1041.88 521.34,1047.86 543.89,1067.37 550.29,1080.00 550.29,1085.68">
        <lane id="-25068700_0" index="0" allow="pedestrian" speed="8.33" length="292.45" width="2.00" shape="304.73,968.85 306.15,963.13 356.49,965.94 372.32,967.68 383.67,970.39 393.96,972.94 402.60,976.37 420.00,984.53 467.39,1010.72 494.15,1026.32 514.55,1038.32 523.88,1044.51 547.26,1064.73 554.49,1079.00 554.49,1085.68"/>
        <lane id="-25068700_1" index="1" disallow="pedestrian" speed="8.33" length="292.45" shape="307.26,969.48 308.16,965.85 356.27,968.53 371.87,970.25 383.06,972.92 393.16,975.42 401.57,978.76 418.82,986.84 466.11,1012.98 492.84,1028.56 513.17,1040.52 522.31,1046.58 545.17,1066.37 551.89,1079.62 551.89,1085.68"/>
    </edge>
    <edge id="-25363135#0" from="276419026" to="35651461" priority="-1" type="highway.residential">
        <lane id="-25363135#0_0" index="0" allow="pedestrian" speed="8.33" length="7.49" width="2.00" shape="541.44,516.16 540.94,508.68"/>
        <lane id="-25363135#0_1" index="1" disallow="pedestrian" speed="8.33" length="7.49" shape="544.03,515.98 543.54,508.51"/>
    </edge>
    <edge id="-25363135#1" from="1356130757" to="276419026" priority="-1" type="highway.residential">
        <lane id="-25363135#1_0" index="0" allow="pedestrian" speed="8.33" length="37.49" width="2.00" shape="543.12,562.53 541.84,525.05"/>
        <lane id="-25363135#1_1" index="1" disallow="pedestrian" speed="8.33" length="37.49" shape="545.72,562.44 544.44,524.96"/>
    </edge>
    <edge id="-25363135#2" from="cluster_26153656_34673725" to="1356130757" priority="-1" type="highway.residential" shape="548.79,621.17 547.48,567.02">
        <lane id="-25363135#2_0" index="0" allow="pedestrian" speed="8.33" length="42.29" width="2.00" shape="544.42,614.21 543.40,571.93"/>
        <lane id="-25363135#2_1" index="1" disallow="pedestrian" speed="8.33" length="42.29" shape="547.02,614.15 546.00,571.87"/>
    </edge>
    <edge id="-25363167" from="467106195" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="430.82,461.27 415.49,461.38 382.26,461.50">
        <lane id="-25363167_0" index="0" allow="pedestrian" speed="8.33" length="39.04" shape="426.24,462.90 415.50,462.98 387.20,463.08"/>
    </edge>
    <edge id="-25446022" from="277310886" to="277310879" priority="-1" type="highway.footway">
        <lane id="-25446022_0" index="0" allow="pedestrian" speed="8.33" length="68.20" shape="700.98,412.66 636.93,389.23"/>
    </edge>
    <edge id="-25485133#0" from="277697625" to="277697623" priority="-1" type="highway.service" shape="339.00,452.73 343.53,450.48 347.85,450.38 352.25,452.22">
        <lane id="-25485133#0_0" index="0" allow="delivery" speed="5.56" length="8.68" shape="341.34,449.78 343.14,448.89 348.15,448.77 349.67,449.41"/>
    </edge>
    <edge id="-25485133#1" from="277697630" to="277697625" priority="-1" type="highway.service" shape="355.65,465.81 352.29,469.77 346.86,471.77 341.07,470.64 337.05,467.17 335.16,461.82 335.87,457.07 339.00,452.73">
        <lane id="-25485133#1_0" index="0" allow="delivery" speed="5.56" length="33.18" shape="353.56,470.74 353.24,471.13 346.99,473.43 340.35,472.13 335.68,468.10 333.52,461.98 334.35,456.45 334.93,455.64"/>
    </edge>
    <edge id="-25485133#2" from="277697623" to="277697630" priority="-1" type="highway.service" shape="352.25,452.22 355.27,455.51 356.75,460.26 355.65,465.81">
        <lane id="-25485133#2_0" index="0" allow="delivery" speed="5.56" length="8.71" shape="356.68,454.68 358.40,460.17 357.83,463.06"/>
    </edge>
    <edge id="-25952467" from="296924344" to="1835408176" priority="-1" type="highway.footway" shape="624.56,763.06 604.45,783.79 590.81,801.77 564.69,802.34">
        <lane id="-25952467_0" index="0" allow="pedestrian" speed="8.33" length="55.21" shape="614.66,775.56 605.67,784.83 591.62,803.35 572.58,803.77"/>
    </edge>
    <edge id="-26384237#0" from="289047549" to="289047459" priority="-1" type="highway.service">
        <lane id="-26384237#0_0" index="0" allow="delivery" speed="5.56" length="22.06" shape="285.14,600.64 284.77,622.69"/>
    </edge>
    <edge id="-26384237#1" from="806390749" to="289047549" priority="-1" type="highway.service" shape="302.24,595.78 330.35,595.44 329.21,561.03 309.28,561.39 282.86,561.87 283.62,596.00">
        <lane id="-26384237#1_0" index="0" allow="delivery" speed="5.56" length="128.74" shape="302.22,594.18 328.70,593.86 327.66,562.66 309.31,562.99 284.50,563.44 285.12,591.30"/>
    </edge>
    <edge id="-26384237#2" from="289047549" to="806390749" priority="-1" type="highway.service">
        <lane id="-26384237#2_0" index="0" allow="delivery" speed="5.56" length="13.95" shape="288.27,594.34 302.22,594.18"/>
    </edge>
    <edge id="-26384275#0" from="1894312954" to="289047648" priority="-1" type="highway.service">
        <lane id="-26384275#0_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="358.85,510.81 358.79,510.61"/>
    </edge>
    <edge id="-26384275#1" from="853135516" to="1894312954" priority="-1" type="highway.service" shape="364.29,531.80 364.11,526.39 360.79,511.65">
        <lane id="-26384275#1_0" index="0" allow="delivery" speed="5.56" length="11.48" shape="362.54,527.28 362.52,526.59 360.14,516.06"/>
    </edge>
    <edge id="-26384275#2" from="289047670" to="853135516" priority="-1" type="highway.service" shape="365.22,564.88 364.99,556.97 364.29,531.80">
        <lane id="-26384275#2_0" index="0" allow="delivery" speed="5.56" length="28.25" shape="363.62,564.93 363.39,557.01 362.83,536.69"/>
    </edge>
    <edge id="-26384298" from="1192507866" to="260700545" priority="-1" type="highway.service">
        <lane id="-26384298_0" index="0" allow="delivery" speed="5.56" length="2.39" shape="523.37,787.31 524.15,785.05"/>
    </edge>
    <edge id="-26562389#0" from="440765481" to="26189950" priority="-1" type="highway.service">
        <lane id="-26562389#0_0" index="0" allow="delivery" speed="5.56" length="11.12" shape="743.73,937.10 750.42,945.99"/>
    </edge>
    <edge id="-26562389#1" from="1424270251" to="440765481" priority="-1" type="highway.service">
        <lane id="-26562389#1_0" index="0" allow="delivery" speed="5.56" length="12.66" shape="730.95,918.81 738.08,929.27"/>
    </edge>
    <edge id="-26562389#2" from="291185195" to="1424270251" priority="-1" type="highway.service">
        <lane id="-26562389#2_0" index="0" allow="delivery" speed="5.56" length="4.07" shape="721.71,904.19 723.70,907.74"/>
    </edge>
    <edge id="-26562389#3" from="291185192" to="291185195" priority="-1" type="highway.service" shape="715.20,840.44 704.92,870.15 705.04,875.78 718.90,902.47">
        <lane id="-26562389#3_0" index="0" allow="delivery" speed="5.56" length="51.87" shape="715.19,845.38 706.53,870.40 706.63,875.37 716.04,893.49"/>
    </edge>
    <edge id="-26562389#4" from="291185409" to="291185192" priority="-1" type="highway.service" shape="779.76,777.29 732.21,760.46 724.64,762.24 714.46,795.70 717.21,832.89 715.20,840.44">
        <lane id="-26562389#4_0" index="0" allow="delivery" speed="5.56" length="126.18" shape="774.72,777.20 732.12,762.13 725.90,763.59 716.08,795.88 718.83,833.04 717.90,836.50"/>
    </edge>
    <edge id="-26562389#5" from="291185143" to="291185409" priority="-1" type="highway.service">
        <lane id="-26562389#5_0" index="0" allow="delivery" speed="5.56" length="51.29" shape="832.05,797.20 783.62,780.33"/>
    </edge>
    <edge id="-26562391#0" from="291185194" to="291185195" priority="-1" type="highway.service" shape="736.88,848.59 733.06,858.89 727.48,874.84 718.90,902.47">
        <lane id="-26562391#0_0" index="0" allow="delivery" speed="5.56" length="42.83" shape="736.77,853.48 734.57,859.43 729.00,875.34 723.18,894.08"/>
    </edge>
    <edge id="-26562391#1" from="291185148" to="291185194" priority="-1" type="highway.service">
        <lane id="-26562391#1_0" index="0" allow="delivery" speed="5.56" length="24.43" shape="755.67,827.33 740.55,846.52"/>
    </edge>
    <edge id="-26562396" from="291185194" to="291185192" priority="-1" type="highway.service" shape="736.88,848.59 723.46,843.21 715.20,840.44">
        <lane id="-26562396_0" index="0" allow="delivery" speed="5.56" length="13.79" shape="732.00,848.36 722.91,844.71 719.12,843.44"/>
    </edge>
    <edge id="-26562404#0" from="442839527" to="291185409" priority="-1" type="highway.service" shape="819.83,753.25 801.58,746.65 786.83,755.73 779.76,777.29">
        <lane id="-26562404#0_0" index="0" allow="delivery" speed="5.56" length="47.28" shape="814.92,753.17 801.76,748.42 788.17,756.79 782.77,773.25"/>
    </edge>
    <edge id="-26562404#1" from="442839529" to="442839527" priority="-1" type="highway.service">
        <lane id="-26562404#1_0" index="0" allow="delivery" speed="5.56" length="6.38" shape="829.49,758.81 823.56,756.46"/>
    </edge>
    <edge id="-26562404#2" from="291185412" to="442839529" priority="-1" type="highway.service">
        <lane id="-26562404#2_0" index="0" allow="delivery" speed="5.56" length="4.79" shape="842.94,763.82 838.43,762.20"/>
    </edge>
    <edge id="-26775981#0" from="293696006" to="293695864" priority="-1" type="highway.service">
        <lane id="-26775981#0_0" index="0" allow="delivery" speed="5.56" length="14.74" shape="861.80,797.21 847.95,792.18"/>
    </edge>
    <edge id="-26775981#1" from="429587899" to="293696006" priority="-1" type="highway.service">
        <lane id="-26775981#1_0" index="0" allow="delivery" speed="5.56" length="67.20" shape="933.59,823.98 870.64,800.47"/>
    </edge>
    <edge id="-26775981#2" from="293696234" to="429587899" priority="-1" type="highway.service">
        <lane id="-26775981#2_0" index="0" allow="delivery" speed="5.56" length="11.28" shape="953.10,830.68 942.40,827.10"/>
    </edge>
    <edge id="-26775981#3" from="293695883" to="293696234" priority="-1" type="highway.service" shape="1006.24,846.84 1000.94,845.06 958.04,830.64">
        <lane id="-26775981#3_0" index="0" allow="delivery" speed="5.56" length="43.27" shape="1003.03,847.45 1000.43,846.58 962.01,833.66"/>
    </edge>
    <edge id="-26775984" from="293696007" to="293696006" priority="-1" type="highway.service">
        <lane id="-26775984_0" index="0" allow="delivery" speed="5.56" length="38.11" shape="852.04,837.71 863.65,801.41"/>
    </edge>
    <edge id="-26776014#0" from="293696352" to="293696234" priority="-1" type="highway.service">
        <lane id="-26776014#0_0" index="0" allow="delivery" speed="5.56" length="68.26" shape="933.93,899.55 955.05,834.64"/>
    </edge>
    <edge id="-26776014#1" from="293696354" to="293696352" priority="-1" type="highway.service">
        <lane id="-26776014#1_0" index="0" allow="delivery" speed="5.56" length="25.50" shape="961.98,916.61 938.11,907.62"/>
    </edge>
    <edge id="-26776014#2" from="293696356" to="293696354" priority="-1" type="highway.service" shape="942.65,938.60 956.74,943.37 967.01,916.80">
        <lane id="-26776014#2_0" index="0" allow="delivery" speed="5.56" length="30.71" shape="947.76,938.64 955.80,941.36 963.81,920.63"/>
    </edge>
    <edge id="-26776014#3" from="429587898" to="293696356" priority="-1" type="highway.service">
        <lane id="-26776014#3_0" index="0" allow="delivery" speed="5.56" length="18.44" shape="934.70,960.55 939.77,942.83"/>
    </edge>
    <edge id="-26776014#4" from="293696357" to="429587898" priority="-1" type="highway.service">
        <lane id="-26776014#4_0" index="0" allow="delivery" speed="5.56" length="20.84" shape="924.74,989.22 931.78,969.60"/>
    </edge>
    <edge id="-26776026#0" from="293696558" to="293696530" priority="-1" type="highway.service">
        <lane id="-26776026#0_0" index="0" allow="delivery" speed="5.56" length="5.76" shape="821.95,889.20 816.47,887.45"/>
    </edge>
    <edge id="-26776026#1" from="293696556" to="293696558" priority="-1" type="highway.service">
        <lane id="-26776026#1_0" index="0" allow="delivery" speed="5.56" length="23.31" shape="852.95,899.46 830.83,892.10"/>
    </edge>
    <edge id="-26776032" from="293696602" to="293696558" priority="-1" type="highway.service" shape="858.43,883.43 831.67,874.68 826.88,889.10">
        <lane id="-26776032_0" index="0" allow="delivery" speed="5.56" length="35.47" shape="857.93,884.95 832.69,876.70 829.88,885.15"/>
    </edge>
    <edge id="-27059094" from="296893556" to="634580664" priority="-1" type="highway.service" shape="376.55,508.14 380.05,520.73 518.77,517.67 520.03,503.65">
        <lane id="-27059094_0" index="0" allow="delivery" speed="5.56" length="149.00" shape="379.71,513.53 381.26,519.10 517.30,516.10 517.94,508.99"/>
    </edge>
    <edge id="-27059110#0" from="467106195" to="270703391" priority="-1" type="highway.service" shape="430.82,461.27 432.56,501.95 432.88,505.94">
        <lane id="-27059110#0_0" index="0" allow="delivery" speed="5.56" length="36.85" shape="432.61,465.79 434.16,501.85 434.22,502.60"/>
    </edge>
    <edge id="-27059110#1" from="270703437" to="467106195" priority="-1" type="highway.service" shape="445.91,505.75 445.46,501.65 442.92,456.18 430.94,456.72 430.82,461.27">
        <lane id="-27059110#1_0" index="0" allow="delivery" speed="5.56" length="53.40" shape="443.95,502.53 443.86,501.78 441.41,457.85 432.78,458.24"/>
    </edge>
    <edge id="-30738461" from="cluster_339975567_43242046" to="339975562" priority="-1" type="highway.service" shape="929.88,526.13 960.43,542.99 952.47,559.18 963.11,566.48">
        <lane id="-30738461_0" index="0" allow="delivery" speed="5.56" length="58.52" shape="937.31,528.40 962.54,542.33 954.52,558.64 964.02,565.16"/>
    </edge>
    <edge id="-31281702#0" from="293695883" to="348042902" priority="-1" type="highway.footway" shape="1006.24,846.84 1010.09,854.79 992.30,900.74">
        <lane id="-31281702#0_0" index="0" allow="pedestrian" speed="8.33" length="50.51" shape="1010.31,851.58 1011.83,854.72 994.86,898.57"/>
    </edge>
    <edge id="-31281702#1" from="381910193" to="293695883" priority="-1" type="highway.footway" shape="1080.28,859.93 1040.14,846.66 1027.90,843.63 1013.20,846.09 1006.24,846.84">
        <lane id="-31281702#1_0" index="0" allow="pedestrian" speed="8.33" length="70.06" shape="1079.78,861.45 1039.70,848.20 1027.84,845.26 1013.42,847.68 1012.42,847.78"/>
    </edge>
    <edge id="-31288488" from="293696354" to="348042902" priority="-1" type="highway.service" shape="967.01,916.80 974.49,895.50 992.30,900.74">
        <lane id="-31288488_0" index="0" allow="delivery" speed="5.56" length="36.46" shape="967.08,911.77 973.48,893.54 989.93,898.37"/>
    </edge>
    <edge id="-33049407#0" from="378917495" to="27557127" priority="-1" type="highway.tertiary">
        <lane id="-33049407#0_0" index="0" allow="pedestrian" speed="13.89" length="14.39" width="2.00" shape="798.14,362.82 786.45,354.43"/>
        <lane id="-33049407#0_1" index="1" disallow="pedestrian" speed="13.89" length="14.39" shape="799.66,360.71 787.97,352.32"/>
    </edge>
    <edge id="-33049407#1" from="59824154" to="378917495" priority="-1" type="highway.tertiary">
        <lane id="-33049407#1_0" index="0" allow="pedestrian" speed="13.89" length="15.75" width="2.00" shape="812.44,374.31 800.20,364.40"/>
        <lane id="-33049407#1_1" index="1" disallow="pedestrian" speed="13.89" length="15.75" shape="814.08,372.29 801.83,362.38"/>
    </edge>
    <edge id="-33049407#2" from="1771199559" to="59824154" priority="-1" type="highway.tertiary">
        <lane id="-33049407#2_0" index="0" allow="pedestrian" speed="13.89" length="147.73" width="2.00" shape="929.48,469.28 814.77,376.20"/>
        <lane id="-33049407#2_1" index="1" disallow="pedestrian" speed="13.89" length="147.73" shape="931.12,467.26 816.41,374.18"/>
    </edge>
    <edge id="-33049407#3" from="269964113" to="1771199559" priority="-1" type="highway.tertiary">
        <lane id="-33049407#3_0" index="0" allow="pedestrian" speed="13.89" length="3.16" width="2.00" shape="942.72,480.48 940.34,478.40"/>
        <lane id="-33049407#3_1" index="1" disallow="pedestrian" speed="13.89" length="3.16" shape="944.43,478.52 942.05,476.44"/>
    </edge>
    <edge id="-33049407#4" from="480440288" to="269964113" priority="-1" type="highway.tertiary">
        <lane id="-33049407#4_0" index="0" allow="pedestrian" speed="13.89" length="50.11" width="2.00" shape="993.93,520.18 954.14,489.72"/>
        <lane id="-33049407#4_1" index="1" disallow="pedestrian" speed="13.89" length="50.11" shape="995.51,518.11 955.72,487.65"/>
    </edge>
    <edge id="-33049407#5" from="59824195" to="480440288" priority="-1" type="highway.tertiary">
        <lane id="-33049407#5_0" index="0" allow="pedestrian" speed="13.89" length="30.68" width="2.00" shape="1021.08,540.22 996.38,522.02"/>
        <lane id="-33049407#5_1" index="1" disallow="pedestrian" speed="13.89" length="30.68" shape="1022.62,538.13 997.92,519.92"/>
    </edge>
    <edge id="-33049407#6" from="266777507" to="59824195" priority="-1" type="highway.tertiary">
        <lane id="-33049407#6_0" index="0" allow="pedestrian" speed="13.89" length="128.34" width="2.00" shape="1131.46,611.51 1023.60,541.96"/>
        <lane id="-33049407#6_1" index="1" disallow="pedestrian" speed="13.89" length="128.34" shape="1132.87,609.32 1025.01,539.77"/>
    </edge>
    <edge id="-33049407#7" from="36745051" to="266777507" priority="-1" type="highway.tertiary">
        <lane id="-33049407#7_0" index="0" allow="pedestrian" speed="13.89" length="2.13" width="2.00" shape="1135.76,614.29 1133.97,613.13"/>
        <lane id="-33049407#7_1" index="1" disallow="pedestrian" speed="13.89" length="2.13" shape="1137.18,612.11 1135.39,610.95"/>
    </edge>
    <edge id="-33070760#0" from="34677711" to="26154191" priority="-1" type="highway.residential" shape="532.52,343.17 531.99,331.89 530.06,300.00 526.51,244.92 526.52,229.65 527.97,214.20 531.02,204.38 535.46,195.39 541.44,187.75">
        <lane id="-33070760#0_0" index="0" allow="pedestrian" speed="8.33" length="155.49" width="2.00" shape="528.05,337.56 527.80,332.12 525.87,300.26 522.31,245.05 522.32,229.45 523.83,213.37 527.11,202.82 531.89,193.14 538.13,185.16"/>
        <lane id="-33070760#0_1" index="1" disallow="pedestrian" speed="8.33" length="155.49" shape="530.65,337.44 530.39,331.98 528.46,300.10 524.91,244.97 524.92,229.57 526.39,213.88 529.53,203.78 534.10,194.53 540.18,186.76"/>
    </edge>
    <edge id="-33070760#1" from="43242031" to="34677711" priority="-1" type="highway.residential">
        <lane id="-33070760#1_0" index="0" allow="pedestrian" speed="8.33" length="38.62" width="2.00" shape="532.83,390.73 529.17,352.28"/>
        <lane id="-33070760#1_1" index="1" disallow="pedestrian" speed="8.33" length="38.62" shape="535.42,390.48 531.76,352.03"/>
    </edge>
    <edge id="-33070760#2" from="264778809" to="43242031" priority="-1" type="highway.residential">
        <lane id="-33070760#2_0" index="0" allow="pedestrian" speed="8.33" length="61.96" width="2.00" shape="538.16,467.54 533.99,405.72"/>
        <lane id="-33070760#2_1" index="1" disallow="pedestrian" speed="8.33" length="61.96" shape="540.75,467.36 536.58,405.55"/>
    </edge>
    <edge id="-33070760#3" from="35651461" to="264778809" priority="-1" type="highway.residential">
        <lane id="-33070760#3_0" index="0" allow="pedestrian" speed="8.33" length="23.00" width="2.00" shape="540.35,499.90 538.79,476.95"/>
        <lane id="-33070760#3_1" index="1" disallow="pedestrian" speed="8.33" length="23.00" shape="542.94,499.72 541.39,476.77"/>
    </edge>
    <edge id="-36943288#0" from="667901703" to="429587898" priority="-1" type="highway.service">
        <lane id="-36943288#0_0" index="0" allow="delivery" speed="5.56" length="0.75" shape="930.08,962.39 930.79,962.62"/>
    </edge>
    <edge id="-36943288#1" from="429587900" to="667901703" priority="-1" type="highway.service">
        <lane id="-36943288#1_0" index="0" allow="delivery" speed="5.56" length="5.98" shape="915.43,957.44 921.08,959.41"/>
    </edge>
    <edge id="-36943289#0" from="429587902" to="429587901" priority="-1" type="highway.footway">
        <lane id="-36943289#0_0" index="0" allow="pedestrian" speed="8.33" length="1.17" shape="915.16,931.79 915.14,932.96"/>
    </edge>
    <edge id="-36943289#1" from="436828486" to="429587902" priority="-1" type="highway.footway">
        <lane id="-36943289#1_0" index="0" allow="pedestrian" speed="8.33" length="51.24" shape="861.56,907.77 910.45,923.12"/>
    </edge>
    <edge id="-36943289#2" from="429587903" to="436828486" priority="-1" type="highway.footway">
        <lane id="-36943289#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="855.07,905.53 855.26,905.60"/>
    </edge>
    <edge id="-36943289#3" from="293696556" to="429587903" priority="-1" type="highway.footway" shape="853.43,897.93 855.40,898.62 852.30,906.15">
        <lane id="-36943289#3_0" index="0" allow="pedestrian" speed="8.33" length="8.88" shape="853.95,896.42 857.52,897.67 855.58,902.38"/>
    </edge>
    <edge id="-36943290" from="429587906" to="429587908" priority="-1" type="highway.footway">
        <lane id="-36943290_0" index="0" allow="pedestrian" speed="8.33" length="3.79" shape="913.80,939.61 915.83,942.82"/>
    </edge>
    <edge id="-36943292#0" from="429587900" to="429587907" priority="-1" type="highway.service">
        <lane id="-36943292#0_0" index="0" allow="delivery" speed="5.56" length="5.92" shape="910.46,962.46 908.80,968.14"/>
    </edge>
    <edge id="-36943292#1" from="429587908" to="429587900" priority="-1" type="highway.service">
        <lane id="-36943292#1_0" index="0" allow="delivery" speed="5.56" length="6.74" shape="916.21,947.21 913.64,953.44"/>
    </edge>
    <edge id="-36943296#0" from="667901708" to="293696352" priority="-1" type="highway.service">
        <lane id="-36943296#0_0" index="0" allow="delivery" speed="5.56" length="8.31" shape="928.79,916.67 931.12,908.69"/>
    </edge>
    <edge id="-36943296#1" from="429587921" to="667901708" priority="-1" type="highway.service">
        <lane id="-36943296#1_0" index="0" allow="delivery" speed="5.56" length="0.70" shape="925.53,926.63 925.76,925.97"/>
    </edge>
    <edge id="-36943301" from="429587899" to="429587940" priority="-1" type="highway.service">
        <lane id="-36943301_0" index="0" allow="delivery" speed="5.56" length="44.09" shape="938.47,829.03 924.07,870.71"/>
    </edge>
    <edge id="-37399604#0" from="436828505" to="436828502" priority="-1" type="highway.footway">
        <lane id="-37399604#0_0" index="0" allow="pedestrian" speed="8.33" length="6.27" shape="818.31,901.66 812.37,899.64"/>
    </edge>
    <edge id="-37399604#1" from="437327480" to="436828505" priority="-1" type="highway.footway">
        <lane id="-37399604#1_0" index="0" allow="pedestrian" speed="8.33" length="22.25" shape="845.28,910.53 824.13,903.62"/>
    </edge>
    <edge id="-37399604#2" from="436828507" to="437327480" priority="-1" type="highway.footway">
        <lane id="-37399604#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="853.16,913.10 852.97,913.04"/>
    </edge>
    <edge id="-37399605" from="436828507" to="436828486" priority="-1" type="highway.steps">
        <lane id="-37399605_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="854.12,910.36 854.20,910.18"/>
    </edge>
    <edge id="-37399606" from="436828505" to="429587903" priority="-1" type="highway.footway" shape="823.22,901.64 824.97,896.81 852.30,906.15">
        <lane id="-37399606_0" index="0" allow="pedestrian" speed="8.33" length="28.47" shape="823.14,897.17 824.00,894.79 848.55,903.18"/>
    </edge>
    <edge id="-37415994" from="437327480" to="307961022" priority="-1" type="highway.footway">
        <lane id="-37415994_0" index="0" allow="pedestrian" speed="8.33" length="1.43" shape="850.43,915.62 850.11,917.02"/>
    </edge>
    <edge id="-37593790#0" from="633292230" to="440696682" priority="-1" type="highway.footway">
        <lane id="-37593790#0_0" index="0" allow="pedestrian" speed="8.33" length="14.70" shape="844.63,850.58 830.53,846.44"/>
    </edge>
    <edge id="-37593790#1" from="450519041" to="633292230" priority="-1" type="highway.footway">
        <lane id="-37593790#1_0" index="0" allow="pedestrian" speed="8.33" length="7.39" shape="860.60,855.48 853.55,853.28"/>
    </edge>
    <edge id="-37593791#0" from="442839521" to="440696683" priority="-1" type="highway.footway">
        <lane id="-37593791#0_0" index="0" allow="pedestrian" speed="8.33" length="17.41" shape="821.65,727.05 826.47,710.32"/>
    </edge>
    <edge id="-37593791#1" from="307961027" to="442839521" priority="-1" type="highway.footway" shape="816.96,728.68 822.18,730.80 822.53,729.77">
        <lane id="-37593791#1_0" index="0" allow="pedestrian" speed="8.33" length="10.50" shape="817.56,727.20 827.29,731.15"/>
    </edge>
    <edge id="-37601917" from="429587921" to="429587902" priority="-1" type="highway.footway">
        <lane id="-37601917_0" index="0" allow="pedestrian" speed="8.33" length="3.89" shape="922.41,930.63 918.75,929.32"/>
    </edge>
    <edge id="-37601918" from="440765482" to="440765481" priority="-1" type="highway.service" shape="771.12,935.39 746.50,930.47 739.07,933.57">
        <lane id="-37601918_0" index="0" allow="delivery" speed="5.56" length="26.56" shape="770.81,936.96 746.67,932.13 744.87,932.88"/>
    </edge>
    <edge id="-37752125#0" from="442839558" to="442839529" priority="-1" type="highway.service" shape="827.59,732.85 830.68,725.70 845.08,731.17 839.06,746.92 834.51,759.09">
        <lane id="-37752125#0_0" index="0" allow="delivery" speed="5.56" length="49.46" shape="828.14,727.55 829.82,723.66 847.15,730.24 840.56,747.49 837.68,755.18"/>
    </edge>
    <edge id="-37752125#1" from="442839527" to="442839558" priority="-1" type="highway.service">
        <lane id="-37752125#1_0" index="0" allow="delivery" speed="5.56" length="10.23" shape="819.99,748.33 823.62,738.77"/>
    </edge>
    <edge id="-37752126#0" from="442839558" to="442839576" priority="-1" type="highway.footway">
        <lane id="-37752126#0_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="822.10,735.27 821.90,735.30"/>
    </edge>
    <edge id="-37752126#1" from="442839521" to="442839558" priority="-1" type="highway.footway">
        <lane id="-37752126#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="824.80,729.28 824.97,729.38"/>
    </edge>
    <edge id="-38167738#0" from="1424270250" to="269964106" priority="-1" type="highway.residential">
        <lane id="-38167738#0_0" index="0" allow="pedestrian" speed="13.89" length="7.45" width="2.00" shape="796.74,938.60 794.25,945.62"/>
        <lane id="-38167738#0_1" index="1" disallow="pedestrian" speed="13.89" length="7.45" shape="794.29,937.73 791.80,944.76"/>
    </edge>
    <edge id="-38167738#1" from="436828502" to="1424270250" priority="-1" type="highway.residential">
        <lane id="-38167738#1_0" index="0" allow="pedestrian" speed="13.89" length="29.21" width="2.00" shape="809.02,901.78 799.86,929.52"/>
        <lane id="-38167738#1_1" index="1" disallow="pedestrian" speed="13.89" length="29.21" shape="806.55,900.96 797.39,928.70"/>
    </edge>
    <edge id="-38167738#2" from="293696530" to="436828502" priority="-1" type="highway.residential">
        <lane id="-38167738#2_0" index="0" allow="pedestrian" speed="13.89" length="3.42" width="2.00" shape="813.04,889.60 811.97,892.85"/>
        <lane id="-38167738#2_1" index="1" disallow="pedestrian" speed="13.89" length="3.42" shape="810.57,888.79 809.50,892.04"/>
    </edge>
    <edge id="-38167738#3" from="440696682" to="293696530" priority="-1" type="highway.residential">
        <lane id="-38167738#3_0" index="0" allow="pedestrian" speed="13.89" length="33.91" width="2.00" shape="827.00,848.59 816.04,880.68"/>
        <lane id="-38167738#3_1" index="1" disallow="pedestrian" speed="13.89" length="33.91" shape="824.54,847.75 813.58,879.84"/>
    </edge>
    <edge id="-38167738#4" from="291185143" to="440696682" priority="-1" type="highway.residential">
        <lane id="-38167738#4_0" index="0" allow="pedestrian" speed="13.89" length="37.95" width="2.00" shape="841.55,803.55 829.95,839.68"/>
        <lane id="-38167738#4_1" index="1" disallow="pedestrian" speed="13.89" length="37.95" shape="839.07,802.75 827.47,838.89"/>
    </edge>
    <edge id="-38167738#5" from="293695864" to="291185143" priority="-1" type="highway.residential">
        <lane id="-38167738#5_0" index="0" allow="pedestrian" speed="13.89" length="0.43" width="2.00" shape="844.57,794.28 844.44,794.69"/>
        <lane id="-38167738#5_1" index="1" disallow="pedestrian" speed="13.89" length="0.43" shape="842.11,793.46 841.97,793.87"/>
    </edge>
    <edge id="-38167738#6" from="1424274807" to="293695864" priority="-1" type="highway.residential">
        <lane id="-38167738#6_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.00" shape="847.01,786.87 846.95,787.06"/>
        <lane id="-38167738#6_1" index="1" disallow="pedestrian" speed="13.89" length="0.20" shape="844.53,786.06 844.47,786.25"/>
    </edge>
    <edge id="-38167738#7" from="291185412" to="1424274807" priority="-1" type="highway.residential">
        <lane id="-38167738#7_0" index="0" allow="pedestrian" speed="13.89" length="9.93" width="2.00" shape="852.40,770.19 849.35,779.63"/>
        <lane id="-38167738#7_1" index="1" disallow="pedestrian" speed="13.89" length="9.93" shape="849.93,769.39 846.87,778.83"/>
    </edge>
    <edge id="-38167738#8" from="cluster_269964112_269964114" to="291185412" priority="-1" type="highway.residential" shape="866.03,718.60 849.80,764.58">
        <lane id="-38167738#8_0" index="0" allow="pedestrian" speed="13.89" length="36.60" width="2.00" shape="867.52,727.01 855.33,761.52"/>
        <lane id="-38167738#8_1" index="1" disallow="pedestrian" speed="13.89" length="36.60" shape="865.06,726.14 852.88,760.65"/>
    </edge>
    <edge id="-38167741#1" from="36854115" to="cluster_269964112_269964114" priority="-1" type="highway.residential" shape="879.39,677.58 869.52,707.34">
        <lane id="-38167741#1_0" index="0" allow="pedestrian" speed="8.33" length="18.95" width="2.00" shape="881.84,683.53 875.88,701.52"/>
        <lane id="-38167741#1_1" index="1" disallow="pedestrian" speed="8.33" length="18.95" shape="879.37,682.71 873.41,700.70"/>
    </edge>
    <edge id="-38167741#2" from="36854116" to="36854115" priority="-1" type="highway.residential" shape="903.77,602.61 887.71,653.23 879.39,677.58">
        <lane id="-38167741#2_0" index="0" allow="pedestrian" speed="8.33" length="67.38" width="2.00" shape="905.64,610.59 891.70,654.54 884.81,674.70"/>
        <lane id="-38167741#2_1" index="1" disallow="pedestrian" speed="8.33" length="67.38" shape="903.17,609.80 889.23,653.73 882.35,673.85"/>
    </edge>
    <edge id="-38167741#3" from="cluster_339975567_43242046" to="36854116" priority="-1" type="highway.residential" shape="929.03,529.38 916.61,566.13 903.77,602.61">
        <lane id="-38167741#3_0" index="0" allow="pedestrian" speed="8.33" length="63.16" width="2.00" shape="930.72,537.49 920.58,567.50 910.12,597.21"/>
        <lane id="-38167741#3_1" index="1" disallow="pedestrian" speed="8.33" length="63.16" shape="928.26,536.66 918.12,566.65 907.67,596.35"/>
    </edge>
    <edge id="-38167741#5" from="269964113" to="cluster_339975567_43242046" priority="-1" type="highway.residential" shape="949.87,481.16 929.88,526.13">
        <lane id="-38167741#5_0" index="0" allow="pedestrian" speed="8.33" length="36.36" width="2.00" shape="950.22,490.72 935.45,523.94"/>
        <lane id="-38167741#5_1" index="1" disallow="pedestrian" speed="8.33" length="36.36" shape="947.84,489.66 933.07,522.88"/>
    </edge>
    <edge id="-38227185" from="440696681" to="450519041" priority="-1" type="highway.steps">
        <lane id="-38227185_0" index="0" allow="pedestrian" speed="1.39" length="3.18" shape="863.90,856.54 860.87,855.57"/>
    </edge>
    <edge id="-38306209" from="429587901" to="429587906" priority="-1" type="highway.steps">
        <lane id="-38306209_0" index="0" allow="pedestrian" speed="1.39" length="4.13" shape="914.91,934.34 913.63,938.27"/>
    </edge>
    <edge id="-39085064" from="467011004" to="467011002" priority="-1" type="highway.footway" shape="652.81,670.46 606.60,664.03 550.07,661.50">
        <lane id="-39085064_0" index="0" allow="pedestrian" speed="8.33" length="88.71" shape="645.26,671.03 606.45,665.63 556.98,663.41"/>
    </edge>
    <edge id="-4304448#1" from="34677652" to="cluster_26153648_34043448" priority="-1" type="highway.residential" shape="585.43,860.15 614.09,863.55">
        <lane id="-4304448#1_0" index="0" allow="pedestrian" speed="8.33" length="15.92" width="2.00" shape="591.10,856.59 606.91,858.47"/>
        <lane id="-4304448#1_1" index="1" disallow="pedestrian" speed="8.33" length="15.92" shape="590.79,859.17 606.60,861.05"/>
    </edge>
    <edge id="-44068783" from="560140375" to="560140373" priority="-1" type="highway.service" shape="419.49,766.11 380.90,759.16 385.19,635.53">
        <lane id="-44068783_0" index="0" allow="delivery" speed="5.56" length="158.81" shape="419.21,767.68 379.25,760.49 383.35,642.35"/>
    </edge>
    <edge id="-44419041" from="564631547" to="564631546" priority="-1" type="highway.service">
        <lane id="-44419041_0" index="0" allow="delivery" speed="5.56" length="62.57" shape="700.96,941.03 642.43,963.15"/>
    </edge>
    <edge id="-47328513" from="602783338" to="36854120" priority="-1" type="highway.path">
        <lane id="-47328513_0" index="0" allow="pedestrian" speed="2.78" length="13.87" shape="829.05,680.77 832.24,667.27"/>
    </edge>
    <edge id="-49042723#0" from="622336955" to="622336943" priority="-1" type="highway.footway" shape="341.09,430.37 332.53,430.84 326.09,437.13 334.24,449.39">
        <lane id="-49042723#0_0" index="0" allow="pedestrian" speed="8.33" length="23.15" shape="336.50,432.22 333.22,432.40 328.16,437.35 335.24,448.00"/>
    </edge>
    <edge id="-49042723#1" from="622336960" to="622336955" priority="-1" type="highway.footway">
        <lane id="-49042723#1_0" index="0" allow="pedestrian" speed="8.33" length="15.44" shape="361.30,430.85 345.88,431.71"/>
    </edge>
    <edge id="-49042724" from="622336943" to="277697625" priority="-1" type="highway.steps">
        <lane id="-49042724_0" index="0" allow="pedestrian" speed="1.39" length="0.47" shape="335.65,448.43 336.04,448.70"/>
    </edge>
    <edge id="-49042726#0" from="622336972" to="622336968" priority="-1" type="highway.footway">
        <lane id="-49042726#0_0" index="0" allow="pedestrian" speed="8.33" length="12.89" shape="348.13,425.23 361.00,424.47"/>
    </edge>
    <edge id="-49042726#1" from="622336980" to="622336972" priority="-1" type="highway.footway">
        <lane id="-49042726#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="342.02,425.60 342.22,425.59"/>
    </edge>
    <edge id="-49042726#2" from="622336990" to="622336980" priority="-1" type="highway.footway" shape="325.00,404.20 326.45,421.63 326.89,428.10 340.93,427.27">
        <lane id="-49042726#2_0" index="0" allow="pedestrian" speed="8.33" length="23.46" shape="327.15,410.75 328.05,421.50 328.38,426.41 336.12,425.95"/>
    </edge>
    <edge id="-49042727" from="622336999" to="622336972" priority="-1" type="highway.footway" shape="342.03,402.83 343.23,421.37 343.48,427.11">
        <lane id="-49042727_0" index="0" allow="pedestrian" speed="8.33" length="12.86" shape="344.06,409.46 344.83,421.28 344.87,422.29"/>
    </edge>
    <edge id="-49042728" from="622336955" to="622336980" priority="-1" type="highway.steps">
        <lane id="-49042728_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="339.42,429.01 339.41,428.81"/>
    </edge>
    <edge id="-49047248" from="277697630" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="355.65,465.81 361.16,471.85 366.29,475.02 371.39,476.40 378.15,476.55 381.37,476.65">
        <lane id="-49047248_0" index="0" allow="pedestrian" speed="8.33" length="18.34" shape="360.29,468.53 362.19,470.61 366.93,473.54 371.62,474.80 376.71,474.92"/>
    </edge>
    <edge id="-49844607" from="633292230" to="293696007" priority="-1" type="highway.footway">
        <lane id="-49844607_0" index="0" allow="pedestrian" speed="8.33" length="7.75" shape="849.48,845.30 851.96,837.95"/>
    </edge>
    <edge id="-50005239#0" from="622336960" to="277697623" priority="-1" type="highway.service" shape="365.98,428.99 366.22,436.76 362.43,443.58 352.25,452.22">
        <lane id="-50005239#0_0" index="0" allow="delivery" speed="5.56" length="20.79" shape="367.73,433.72 367.83,437.15 363.69,444.61 356.97,450.32"/>
    </edge>
    <edge id="-50005239#1" from="622336968" to="622336960" priority="-1" type="highway.service">
        <lane id="-50005239#1_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="367.48,427.19 367.49,427.39"/>
    </edge>
    <edge id="-50005239#2" from="277697633" to="622336968" priority="-1" type="highway.service" shape="364.31,401.02 364.69,407.88 365.79,425.79">
        <lane id="-50005239#2_0" index="0" allow="delivery" speed="5.56" length="13.31" shape="366.28,407.71 367.10,420.99"/>
    </edge>
    <edge id="-5088373#0" from="34677731" to="34677711" priority="-1" type="highway.residential">
        <lane id="-5088373#0_0" index="0" allow="pedestrian" speed="8.33" length="139.75" width="2.00" shape="391.73,390.60 522.86,342.26"/>
        <lane id="-5088373#0_1" index="1" disallow="pedestrian" speed="8.33" length="139.75" shape="392.63,393.04 523.75,344.70"/>
    </edge>
    <edge id="-5088373#1" from="277697633" to="34677731" priority="-1" type="highway.residential">
        <lane id="-5088373#1_0" index="0" allow="pedestrian" speed="8.33" length="8.70" width="2.00" shape="367.92,396.26 376.53,395.02"/>
        <lane id="-5088373#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.70" shape="368.29,398.83 376.90,397.59"/>
    </edge>
    <edge id="-5088373#2" from="622336999" to="277697633" priority="-1" type="highway.residential">
        <lane id="-5088373#2_0" index="0" allow="pedestrian" speed="8.33" length="12.90" width="2.00" shape="346.29,398.27 359.15,397.23"/>
        <lane id="-5088373#2_1" index="1" disallow="pedestrian" speed="8.33" length="12.90" shape="346.50,400.86 359.36,399.82"/>
    </edge>
    <edge id="-5088373#3" from="622336990" to="622336999" priority="-1" type="highway.residential">
        <lane id="-5088373#3_0" index="0" allow="pedestrian" speed="8.33" length="7.59" width="2.00" shape="329.36,399.64 336.93,399.03"/>
        <lane id="-5088373#3_1" index="1" disallow="pedestrian" speed="8.33" length="7.59" shape="329.57,402.23 337.14,401.62"/>
    </edge>
    <edge id="-5088373#4" from="35510535" to="622336990" priority="-1" type="highway.residential">
        <lane id="-5088373#4_0" index="0" allow="pedestrian" speed="8.33" length="12.91" width="2.00" shape="307.12,401.44 319.98,400.40"/>
        <lane id="-5088373#4_1" index="1" disallow="pedestrian" speed="8.33" length="12.91" shape="307.33,404.04 320.19,402.99"/>
    </edge>
    <edge id="-5229164#0" from="34814866" to="34814874" priority="-1" type="highway.residential" shape="979.73,400.06 837.74,311.95 803.16,290.88">
        <lane id="-5229164#0_0" index="0" allow="pedestrian" speed="8.33" length="198.96" width="2.00" shape="970.19,399.08 835.54,315.53 800.97,294.47"/>
        <lane id="-5229164#0_1" index="1" disallow="pedestrian" speed="8.33" length="198.96" shape="971.56,396.88 836.90,313.31 802.33,292.25"/>
    </edge>
    <edge id="-5229164#1" from="27557122" to="34814866" priority="-1" type="highway.residential" shape="1593.78,748.25 1506.54,715.46 1455.13,690.58 1321.22,610.52 1266.64,577.07 1253.76,569.19 1184.74,526.90 1153.07,507.26 1033.98,433.60 979.73,400.06">
        <lane id="-5229164#1_0" index="0" allow="pedestrian" speed="8.33" length="700.31" width="2.00" shape="1592.30,752.18 1504.88,719.32 1453.13,694.28 1319.04,614.11 1264.45,580.65 1251.57,572.77 1182.54,530.48 1150.86,510.83 1031.77,437.17 984.09,407.69"/>
        <lane id="-5229164#1_1" index="1" disallow="pedestrian" speed="8.33" length="700.31" shape="1593.22,749.75 1505.91,716.93 1454.37,691.99 1320.39,611.89 1265.80,578.43 1252.92,570.55 1183.90,528.26 1152.23,508.62 1033.14,434.96 985.46,405.48"/>
    </edge>
    <edge id="-5237595" from="36854116" to="28142772" priority="-1" type="highway.residential">
        <lane id="-5237595_0" index="0" allow="pedestrian" speed="8.33" length="187.68" width="2.00" shape="895.58,604.18 718.56,541.85"/>
        <lane id="-5237595_1" index="1" disallow="pedestrian" speed="8.33" length="187.68" shape="896.45,601.73 719.42,539.39"/>
    </edge>
    <edge id="-5237597" from="36854120" to="36854115" priority="-1" type="highway.service">
        <lane id="-5237597_0" index="0" allow="delivery" speed="5.56" length="36.54" shape="838.27,663.77 873.31,674.12"/>
    </edge>
    <edge id="-52572950#0" from="667901706" to="293696356" priority="-1" type="highway.path" shape="934.08,925.48 935.29,933.31 940.85,936.73 942.65,938.60">
        <lane id="-52572950#0_0" index="0" allow="pedestrian" speed="2.78" length="0.20" shape="941.94,935.55 942.08,935.70"/>
    </edge>
    <edge id="-52572950#1" from="667901708" to="667901706" priority="-1" type="highway.path" shape="929.34,920.51 933.26,923.96 934.08,925.48">
        <lane id="-52572950#1_0" index="0" allow="pedestrian" speed="2.78" length="0.20" shape="934.46,922.81 934.55,922.98"/>
    </edge>
    <edge id="-52572951#0" from="667901703" to="667901709" priority="-1" type="highway.footway" shape="924.94,962.46 924.72,963.77 919.42,980.64 914.71,992.68">
        <lane id="-52572951#0_0" index="0" allow="pedestrian" speed="8.33" length="20.35" shape="925.17,967.69 920.93,981.17 918.67,986.96"/>
    </edge>
    <edge id="-52572951#1" from="667901706" to="667901703" priority="-1" type="highway.footway" shape="934.08,925.48 932.28,929.65 932.53,932.17 930.44,944.54 926.50,958.20 924.94,962.46">
        <lane id="-52572951#1_0" index="0" allow="pedestrian" speed="8.33" length="21.41" shape="933.22,937.69 932.00,944.90 928.09,958.45"/>
    </edge>
    <edge id="-5563258#0" from="cluster_270703615_622360014" to="34677731" priority="-1" type="highway.footway" shape="382.26,461.50 384.82,423.05 387.11,417.04 382.85,398.35">
        <lane id="-5563258#0_0" index="0" allow="pedestrian" speed="8.33" length="52.26" shape="380.99,456.47 383.24,422.70 385.44,416.92 382.72,405.00"/>
    </edge>
    <edge id="-5563258#2" from="634580663" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="381.31,508.05 381.37,476.65">
        <lane id="-5563258#2_0" index="0" allow="pedestrian" speed="8.33" length="23.55" shape="379.72,504.81 379.76,481.25"/>
    </edge>
    <edge id="-5724307" from="cluster_339975567_43242046" to="43242043" priority="-1" type="highway.residential" shape="929.03,529.38 744.14,465.54 737.34,463.36">
        <lane id="-5724307_0" index="0" allow="pedestrian" speed="8.33" length="187.91" width="2.00" shape="920.77,530.97 743.17,469.65"/>
        <lane id="-5724307_1" index="1" disallow="pedestrian" speed="8.33" length="187.91" shape="921.62,528.51 743.97,467.17"/>
    </edge>
    <edge id="-5724308#0" from="278878848" to="43242031" priority="-1" type="highway.residential">
        <lane id="-5724308#0_0" index="0" allow="pedestrian" speed="8.33" length="73.66" width="2.00" shape="615.25,426.31 545.45,402.78"/>
        <lane id="-5724308#0_1" index="1" disallow="pedestrian" speed="8.33" length="73.66" shape="616.08,423.85 546.28,400.32"/>
    </edge>
    <edge id="-5724308#1" from="70936994" to="278878848" priority="-1" type="highway.residential">
        <lane id="-5724308#1_0" index="0" allow="pedestrian" speed="8.33" length="46.81" width="2.00" shape="668.46,444.36 624.13,429.31"/>
        <lane id="-5724308#1_1" index="1" disallow="pedestrian" speed="8.33" length="46.81" shape="669.29,441.90 624.97,426.85"/>
    </edge>
    <edge id="-5724308#2" from="43242035" to="70936994" priority="-1" type="highway.residential">
        <lane id="-5724308#2_0" index="0" allow="pedestrian" speed="8.33" length="45.82" width="2.00" shape="720.47,462.56 677.22,447.40"/>
        <lane id="-5724308#2_1" index="1" disallow="pedestrian" speed="8.33" length="45.82" shape="721.33,460.11 678.08,444.95"/>
    </edge>
    <edge id="-58149866#0" from="721437426" to="445067630" priority="-1" type="highway.path" shape="267.44,892.82 222.22,889.10 172.06,892.73">
        <lane id="-58149866#0_0" index="0" allow="pedestrian" speed="2.78" length="93.39" shape="265.29,894.25 222.21,890.70 172.18,894.33"/>
    </edge>
    <edge id="-58149866#1" from="765703090" to="721437426" priority="-1" type="highway.path" shape="546.88,998.44 513.42,966.58 492.14,955.35 414.53,933.99 379.59,930.04 318.03,914.75 267.44,892.82">
        <lane id="-58149866#1_0" index="0" allow="pedestrian" speed="2.78" length="289.69" shape="543.57,997.49 512.48,967.89 491.55,956.85 414.23,935.57 379.31,931.62 317.52,916.27 277.07,898.74"/>
    </edge>
    <edge id="-61284122" from="721437426" to="765703090" priority="-1" type="highway.path" shape="267.44,892.82 287.63,888.11 318.30,893.45 355.32,900.70 385.60,903.53 415.12,903.72 447.78,908.66 492.02,915.18 497.44,926.89 512.07,929.25 524.40,925.10 539.59,926.31 555.35,929.73 560.64,985.30 546.88,998.44">
        <lane id="-61284122_0" index="0" allow="pedestrian" speed="2.78" length="364.59" shape="277.97,888.72 287.58,886.48 318.59,891.88 355.55,899.11 385.68,901.93 415.25,902.12 448.02,907.08 493.11,913.72 498.53,925.45 511.93,927.61 524.20,923.48 539.82,924.72 556.83,928.41 562.31,985.92 550.19,997.49"/>
    </edge>
    <edge id="-66654719#0" from="853135513" to="806386164" priority="-1" type="highway.footway">
        <lane id="-66654719#0_0" index="0" allow="pedestrian" speed="8.33" length="1.05" shape="338.14,528.40 338.11,527.35"/>
    </edge>
    <edge id="-66654719#1" from="513585702" to="853135513" priority="-1" type="highway.footway" shape="249.78,553.38 271.84,550.32 309.18,549.17 340.35,548.22 339.86,532.42">
        <lane id="-66654719#1_0" index="0" allow="pedestrian" speed="8.33" length="98.10" shape="249.56,551.80 271.71,548.72 309.13,547.57 338.70,546.67 338.43,537.96"/>
    </edge>
    <edge id="-71763552" from="853135516" to="853135507" priority="-1" type="highway.footway">
        <lane id="-71763552_0" index="0" allow="pedestrian" speed="8.33" length="14.81" shape="359.57,533.75 344.81,534.83"/>
    </edge>
    <edge id="-71763553" from="853135507" to="853135513" priority="-1" type="highway.footway">
        <lane id="-71763553_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="344.35,534.90 344.16,534.87"/>
    </edge>
    <edge id="-7782975#0" from="293696357" to="26189946" priority="-1" type="highway.residential" shape="923.98,996.09 978.17,1018.85 1023.57,1035.41 1156.05,1079.29">
        <lane id="-7782975#0_0" index="0" allow="pedestrian" speed="8.33" length="242.01" width="2.00" shape="929.69,993.93 979.70,1014.94 1024.95,1031.44 1157.37,1075.30"/>
        <lane id="-7782975#0_1" index="1" disallow="pedestrian" speed="8.33" length="242.01" shape="928.68,996.33 978.75,1017.36 1024.10,1033.90 1156.55,1077.77"/>
    </edge>
    <edge id="-7782975#1" from="667901709" to="293696357" priority="-1" type="highway.residential">
        <lane id="-7782975#1_0" index="0" allow="pedestrian" speed="8.33" length="0.33" width="2.00" shape="920.67,990.40 920.98,990.51"/>
        <lane id="-7782975#1_1" index="1" disallow="pedestrian" speed="8.33" length="0.33" shape="919.77,992.84 920.08,992.95"/>
    </edge>
    <edge id="-7782975#2" from="269964106" to="667901709" priority="-1" type="highway.residential" shape="787.33,952.59 796.17,953.16 914.71,992.68">
        <lane id="-7782975#2_0" index="0" allow="pedestrian" speed="8.33" length="121.25" width="2.00" shape="796.46,948.97 796.98,949.00 911.83,987.29"/>
        <lane id="-7782975#2_1" index="1" disallow="pedestrian" speed="8.33" length="121.25" shape="796.28,951.56 796.48,951.58 911.01,989.76"/>
    </edge>
    <edge id="-7782975#3" from="26189950" to="269964106" priority="-1" type="highway.residential" shape="754.24,953.73 760.19,952.68 768.89,951.39 777.83,951.73 787.33,952.59">
        <lane id="-7782975#3_0" index="0" allow="pedestrian" speed="8.33" length="23.27" width="2.00" shape="755.92,949.17 759.52,948.53 768.66,947.18 778.10,947.54 779.36,947.65"/>
        <lane id="-7782975#3_1" index="1" disallow="pedestrian" speed="8.33" length="23.27" shape="756.37,951.73 759.93,951.10 768.80,949.79 777.93,950.13 779.13,950.24"/>
    </edge>
    <edge id="-7782975#4" from="53251264" to="26189950" priority="-1" type="highway.residential" shape="648.59,997.37 740.22,958.18 747.06,955.54 754.24,953.73">
        <lane id="-7782975#4_0" index="0" allow="pedestrian" speed="8.33" length="102.33" width="2.00" shape="651.87,991.40 738.64,954.29 745.79,951.53 746.27,951.41"/>
        <lane id="-7782975#4_1" index="1" disallow="pedestrian" speed="8.33" length="102.33" shape="652.90,993.79 739.62,956.70 746.57,954.01 746.91,953.93"/>
    </edge>
    <edge id="-8013387" from="34677738" to="34677731" priority="-1" type="highway.residential">
        <lane id="-8013387_0" index="0" allow="pedestrian" speed="8.33" length="58.18" width="2.00" shape="398.79,330.89 388.87,388.21"/>
        <lane id="-8013387_1" index="1" disallow="pedestrian" speed="8.33" length="58.18" shape="396.23,330.44 386.31,387.77"/>
    </edge>
    <edge id="-8034799#0" from="1476473564" to="34677652" priority="-1" type="highway.residential">
        <lane id="-8034799#0_0" index="0" allow="pedestrian" speed="8.33" length="16.77" width="2.00" shape="580.10,833.12 585.82,848.89"/>
        <lane id="-8034799#0_1" index="1" disallow="pedestrian" speed="8.33" length="16.77" shape="577.66,834.00 583.37,849.77"/>
    </edge>
    <edge id="-8034799#1" from="1476473559" to="1476473564" priority="-1" type="highway.residential">
        <lane id="-8034799#1_0" index="0" allow="pedestrian" speed="8.33" length="8.76" width="2.00" shape="573.67,815.65 576.72,823.86"/>
        <lane id="-8034799#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.76" shape="571.24,816.55 574.29,824.76"/>
    </edge>
    <edge id="-8034799#2" from="1835408176" to="1476473559" priority="-1" type="highway.residential">
        <lane id="-8034799#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="570.45,806.61 570.51,806.81"/>
        <lane id="-8034799#2_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" shape="567.97,807.40 568.04,807.59"/>
    </edge>
    <edge id="-8034799#3" from="34677659" to="1835408176" priority="-1" type="highway.residential">
        <lane id="-8034799#3_0" index="0" allow="pedestrian" speed="8.33" length="25.78" width="2.00" shape="559.90,773.34 567.69,797.92"/>
        <lane id="-8034799#3_1" index="1" disallow="pedestrian" speed="8.33" length="25.78" shape="557.43,774.13 565.21,798.70"/>
    </edge>
    <edge id="-8034799#4" from="1367507447" to="34677659" priority="-1" type="highway.residential">
        <lane id="-8034799#4_0" index="0" allow="pedestrian" speed="8.33" length="84.87" width="2.00" shape="555.07,681.74 558.42,766.54"/>
        <lane id="-8034799#4_1" index="1" disallow="pedestrian" speed="8.33" length="84.87" shape="552.47,681.84 555.82,766.64"/>
    </edge>
    <edge id="-8034799#5" from="467011002" to="1367507447" priority="-1" type="highway.residential">
        <lane id="-8034799#5_0" index="0" allow="pedestrian" speed="8.33" length="5.87" width="2.00" shape="554.47,666.48 554.70,672.35"/>
        <lane id="-8034799#5_1" index="1" disallow="pedestrian" speed="8.33" length="5.87" shape="551.87,666.58 552.10,672.45"/>
    </edge>
    <edge id="-8034799#6" from="cluster_26153656_34673725" to="467011002" priority="-1" type="highway.residential" shape="549.09,632.18 550.07,661.50">
        <lane id="-8034799#6_0" index="0" allow="pedestrian" speed="8.33" length="17.46" width="2.00" shape="553.54,639.61 554.12,657.06"/>
        <lane id="-8034799#6_1" index="1" disallow="pedestrian" speed="8.33" length="17.46" shape="550.94,639.70 551.53,657.15"/>
    </edge>
    <edge id="103268088#0" from="1192507866" to="1356135515" priority="-1" type="highway.service">
        <lane id="103268088#0_0" index="0" allow="delivery" speed="5.56" length="41.71" shape="526.32,788.65 520.28,829.93"/>
    </edge>
    <edge id="103268088#1" from="1356135515" to="260700546" priority="-1" type="highway.service">
        <lane id="103268088#1_0" index="0" allow="delivery" speed="5.56" length="4.35" shape="518.92,839.22 518.30,843.53"/>
    </edge>
    <edge id="108892340#0" from="53251264" to="564631546" priority="-1" type="highway.tertiary">
        <lane id="108892340#0_0" index="0" allow="pedestrian" speed="13.89" length="25.67" width="2.00" shape="642.72,993.90 633.38,969.99"/>
        <lane id="108892340#0_1" index="1" disallow="pedestrian" speed="13.89" length="25.67" shape="645.15,992.95 635.80,969.04"/>
    </edge>
    <edge id="108892340#1" from="564631546" to="26155586" priority="-1" type="highway.tertiary" shape="635.56,964.03 621.82,929.64 619.35,917.75">
        <lane id="108892340#1_0" index="0" allow="pedestrian" speed="13.89" length="41.51" width="2.00" shape="629.95,961.31 617.78,930.86 615.96,922.10"/>
        <lane id="108892340#1_1" index="1" disallow="pedestrian" speed="13.89" length="41.51" shape="632.37,960.35 620.28,930.10 618.51,921.58"/>
    </edge>
    <edge id="121068757" from="1356130757" to="1356130762" priority="-1" type="highway.footway" shape="547.48,567.02 536.29,567.53 529.40,567.93">
        <lane id="121068757_0" index="0" allow="pedestrian" speed="8.33" length="11.31" shape="540.79,568.93 536.37,569.13 529.49,569.53"/>
    </edge>
    <edge id="121068763" from="1356130767" to="1356130769" priority="-1" type="highway.service">
        <lane id="121068763_0" index="0" allow="delivery" speed="5.56" length="32.16" shape="651.71,560.70 682.40,570.31"/>
    </edge>
    <edge id="121068764" from="1356130728" to="1356130749" priority="-1" type="highway.service" shape="588.42,622.10 589.16,590.01 592.00,585.50 592.31,579.49">
        <lane id="121068764_0" index="0" allow="delivery" speed="5.56" length="36.79" shape="586.97,615.36 587.57,589.53 590.42,585.00 590.71,579.41"/>
    </edge>
    <edge id="121068765" from="1356130740" to="1356130726" priority="-1" type="highway.footway" shape="663.60,490.45 659.51,490.01 653.35,489.29">
        <lane id="121068765_0" index="0" allow="pedestrian" speed="8.33" length="7.00" shape="660.11,491.68 659.33,491.60 653.16,490.88"/>
    </edge>
    <edge id="121069898#0" from="1356135515" to="1356135516" priority="-1" type="highway.service">
        <lane id="121069898#0_0" index="0" allow="delivery" speed="5.56" length="15.74" shape="513.13,835.25 497.54,833.05"/>
    </edge>
    <edge id="121069898#1" from="1356135516" to="1356135510" priority="-1" type="highway.service" shape="493.30,830.83 476.65,828.48 483.92,787.73">
        <lane id="121069898#1_0" index="0" allow="delivery" speed="5.56" length="56.63" shape="488.22,831.73 474.78,829.83 482.34,787.45"/>
    </edge>
    <edge id="121069900" from="1356135514" to="1356135516" priority="-1" type="highway.footway" shape="490.38,845.88 491.66,838.88 493.30,830.83">
        <lane id="121069900_0" index="0" allow="pedestrian" speed="8.33" length="3.70" shape="490.02,838.94 490.09,838.58 490.75,835.31"/>
    </edge>
    <edge id="122351619" from="1367507447" to="1367507446" priority="-1" type="highway.service">
        <lane id="122351619_0" index="0" allow="delivery" speed="5.56" length="30.93" shape="557.33,675.35 588.24,674.17"/>
    </edge>
    <edge id="129013950" from="1424270251" to="1424270250" priority="-1" type="highway.footway">
        <lane id="129013950_0" index="0" allow="pedestrian" speed="8.33" length="56.54" shape="734.27,912.51 788.35,929.02"/>
    </edge>
    <edge id="129014453" from="1424274807" to="1424274808" priority="-1" type="highway.service" shape="843.94,782.71 882.24,795.98 890.87,768.77">
        <lane id="129014453_0" index="0" allow="delivery" speed="5.56" length="59.03" shape="850.86,783.41 881.21,793.93 889.34,768.29"/>
    </edge>
    <edge id="134220300" from="1476473559" to="1476473561" priority="-1" type="highway.service">
        <lane id="134220300_0" index="0" allow="delivery" speed="5.56" length="23.44" shape="575.75,809.15 599.17,809.91"/>
    </edge>
    <edge id="134220302" from="1476473564" to="1476473555" priority="-1" type="highway.service">
        <lane id="134220302_0" index="0" allow="delivery" speed="5.56" length="16.18" shape="582.14,826.60 598.31,826.95"/>
    </edge>
    <edge id="136492644" from="1497216952" to="1497216949" priority="-1" type="highway.service" shape="1010.00,485.23 989.84,472.98 1001.08,451.59 1017.74,461.14">
        <lane id="136492644_0" index="0" allow="delivery" speed="5.56" length="73.28" shape="1009.17,486.60 987.72,473.57 1000.44,449.38 1018.54,459.75"/>
    </edge>
    <edge id="159243113" from="34814866" to="63357043" priority="-1" type="highway.residential" shape="979.73,400.06 1002.99,329.05 1034.20,264.19 1061.04,197.70 1086.65,129.82 1137.58,0.00">
        <lane id="159243113_0" index="0" allow="pedestrian" speed="8.33" length="421.96" width="2.00" shape="978.42,390.56 999.09,327.48 1030.36,262.49 1057.13,196.17 1082.73,128.31 1133.67,-1.53"/>
        <lane id="159243113_1" index="1" disallow="pedestrian" speed="8.33" length="421.96" shape="980.89,391.37 1001.50,328.45 1032.74,263.54 1059.55,197.12 1085.16,129.25 1136.09,-0.58"/>
    </edge>
    <edge id="165574143" from="1771199559" to="34814866" priority="-1" type="highway.residential" shape="938.32,471.05 973.52,412.66 979.73,400.06">
        <lane id="165574143_0" index="0" allow="pedestrian" speed="8.33" length="66.28" width="2.00" shape="938.84,462.05 969.83,410.64 972.55,405.13"/>
        <lane id="165574143_1" index="1" disallow="pedestrian" speed="8.33" length="66.28" shape="941.07,463.39 972.11,411.89 974.88,406.28"/>
    </edge>
    <edge id="166445405" from="1778997184" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="698.35,584.01 681.22,634.18">
        <lane id="166445405_0" index="0" allow="pedestrian" speed="13.89" length="45.77" width="2.00" shape="701.33,585.18 686.52,628.55"/>
        <lane id="166445405_1" index="1" disallow="pedestrian" speed="13.89" length="45.77" shape="698.87,584.34 684.08,627.65"/>
        <lane id="166445405_2" index="2" disallow="pedestrian" speed="13.89" length="45.77" shape="695.84,583.30 681.08,626.55"/>
    </edge>
    <edge id="166445406" from="28142772" to="1778997184" priority="-1" type="highway.primary" spreadType="center" shape="713.99,535.76 698.35,584.00">
        <lane id="166445406_0" index="0" allow="pedestrian" speed="13.89" length="43.24" width="2.00" shape="714.77,543.72 701.44,584.86"/>
        <lane id="166445406_1" index="1" disallow="pedestrian" speed="13.89" length="43.24" shape="712.30,542.92 698.96,584.05"/>
        <lane id="166445406_2" index="2" disallow="pedestrian" speed="13.89" length="43.24" shape="709.26,541.93 695.92,583.07"/>
    </edge>
    <edge id="166445407" from="1778997188" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.secondary" spreadType="center" shape="752.60,675.68 713.59,662.34 673.93,648.50">
        <lane id="166445407_0" index="0" allow="pedestrian" speed="13.89" length="75.34" width="2.00" shape="751.42,678.65 712.55,665.36 680.11,654.05"/>
        <lane id="166445407_1" index="1" disallow="pedestrian" speed="13.89" length="75.34" shape="752.26,676.19 713.40,662.90 681.04,651.62"/>
        <lane id="166445407_2" index="2" disallow="pedestrian" speed="13.89" length="75.34" shape="753.29,673.17 714.44,659.88 682.17,648.62"/>
    </edge>
    <edge id="166445412" from="1356130728" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="588.49,621.10 609.60,622.61 628.30,625.34 667.67,629.87">
        <lane id="166445412_0" index="0" allow="pedestrian" speed="13.89" length="63.94" width="2.00" shape="593.16,618.23 609.94,619.42 628.71,622.16 656.95,625.41"/>
        <lane id="166445412_1" index="1" disallow="pedestrian" speed="13.89" length="63.94" shape="592.98,620.82 609.66,622.01 628.38,624.74 656.51,627.98"/>
        <lane id="166445412_2" index="2" disallow="pedestrian" speed="13.89" length="63.94" shape="592.75,624.01 609.32,625.19 627.96,627.92 655.97,631.14"/>
    </edge>
    <edge id="177688392" from="260700116" to="979119480" priority="-1" type="highway.footway" shape="637.38,371.69 632.59,367.86 634.36,360.44">
        <lane id="177688392_0" index="0" allow="pedestrian" speed="8.33" length="2.98" shape="632.11,362.97 632.80,360.07"/>
    </edge>
    <edge id="177688397" from="1881108785" to="260700116" priority="-1" type="highway.footway" shape="671.96,341.67 660.36,344.53 653.34,347.66 648.89,348.19 646.16,349.52 644.61,353.32 643.97,357.69 643.30,363.34 642.84,367.89 641.87,370.80 637.38,371.69">
        <lane id="177688397_0" index="0" allow="pedestrian" speed="8.33" length="50.45" shape="672.34,343.22 660.88,346.05 653.77,349.22 649.35,349.75 647.41,350.69 646.16,353.74 645.56,357.90 644.89,363.52 644.41,368.23 643.09,372.19 640.95,372.61"/>
    </edge>
    <edge id="179093197" from="363611097" to="1894312954" priority="-1" type="highway.footway" shape="316.13,515.82 319.89,513.25 360.79,511.65">
        <lane id="179093197_0" index="0" allow="pedestrian" speed="8.33" length="40.73" shape="315.23,514.50 319.37,511.67 355.05,510.27"/>
    </edge>
    <edge id="206498903" from="cluster_26153648_34043448" to="26155586" priority="-1" type="highway.tertiary" spreadType="center" shape="624.84,865.08 624.05,879.74 623.53,918.07">
        <lane id="206498903_0" index="0" allow="pedestrian" speed="13.89" length="42.12" width="2.00" shape="627.72,871.18 627.25,879.85 626.81,912.74"/>
        <lane id="206498903_1" index="1" disallow="pedestrian" speed="13.89" length="42.12" shape="625.12,871.04 624.65,879.76 624.20,913.10"/>
        <lane id="206498903_2" index="2" disallow="pedestrian" speed="13.89" length="42.12" shape="621.92,870.86 621.45,879.66 621.00,913.54"/>
    </edge>
    <edge id="206498911#0" from="34677652" to="247378385" priority="-1" type="highway.residential">
        <lane id="206498911#0_0" index="0" allow="pedestrian" speed="8.33" length="7.63" width="2.00" shape="574.54,863.06 566.96,862.14"/>
        <lane id="206498911#0_1" index="1" disallow="pedestrian" speed="8.33" length="7.63" shape="574.85,860.48 567.28,859.56"/>
    </edge>
    <edge id="206498911#1" from="247378385" to="260700546" priority="-1" type="highway.residential">
        <lane id="206498911#1_0" index="0" allow="pedestrian" speed="8.33" length="37.35" width="2.00" shape="556.54,860.72 519.66,854.86"/>
        <lane id="206498911#1_1" index="1" disallow="pedestrian" speed="8.33" length="37.35" shape="556.95,858.15 520.06,852.29"/>
    </edge>
    <edge id="206498911#2" from="260700546" to="1356135514" priority="-1" type="highway.residential">
        <lane id="206498911#2_0" index="0" allow="pedestrian" speed="8.33" length="16.10" width="2.00" shape="510.35,853.36 494.46,850.79"/>
        <lane id="206498911#2_1" index="1" disallow="pedestrian" speed="8.33" length="16.10" shape="510.76,850.80 494.87,848.23"/>
    </edge>
    <edge id="206498911#3" from="1356135514" to="26153898" priority="-1" type="highway.residential" shape="490.38,845.88 173.56,794.71 170.34,794.19">
        <lane id="206498911#3_0" index="0" allow="pedestrian" speed="8.33" length="319.59" width="2.00" shape="485.18,849.29 172.89,798.86 169.67,798.34"/>
        <lane id="206498911#3_1" index="1" disallow="pedestrian" speed="8.33" length="319.59" shape="485.59,846.73 173.30,796.29 170.08,795.77"/>
    </edge>
    <edge id="22959383" from="1757034233" to="247378385" priority="-1" type="highway.unclassified" shape="575.24,1048.19 565.62,1030.67 567.35,990.31 567.39,929.99 561.16,857.20">
        <lane id="22959383_0" index="0" speed="22.22" length="186.47" shape="573.84,1048.96 564.00,1031.05 565.75,990.28 565.79,930.06 560.25,865.29"/>
    </edge>
    <edge id="23204862" from="cluster_104171179_28142770_28298581_28298587" to="cluster_26153648_34043448" priority="-1" type="highway.tertiary" spreadType="center" shape="675.18,647.94 663.65,675.82 652.84,705.92 642.46,738.89 635.86,765.05 630.76,793.16 627.81,816.41 624.84,865.09">
        <lane id="23204862_0" index="0" allow="pedestrian" speed="13.89" length="204.93" width="2.00" shape="674.19,658.73 666.64,676.97 655.87,706.94 645.54,739.77 638.99,765.73 633.92,793.65 630.99,816.71 628.59,856.13"/>
        <lane id="23204862_1" index="1" disallow="pedestrian" speed="13.89" length="204.93" shape="671.78,657.73 664.21,676.04 653.41,706.11 643.04,739.06 636.44,765.18 631.35,793.25 628.40,816.47 625.99,856.07"/>
        <lane id="23204862_2" index="2" disallow="pedestrian" speed="13.89" length="204.93" shape="668.83,656.51 661.23,674.88 650.37,705.09 639.96,738.18 633.32,764.50 628.19,792.77 625.22,816.17 622.79,856.00"/>
    </edge>
    <edge id="23207363#0" from="cluster_104171179_28142770_28298581_28298587" to="cluster_269964112_269964114" priority="-1" type="highway.secondary" spreadType="center" shape="680.63,632.93 796.28,676.88 869.89,706.41">
        <lane id="23207363#0_0" index="0" allow="pedestrian" speed="13.89" length="188.48" width="2.00" shape="688.33,632.43 797.45,673.90 864.09,700.64"/>
        <lane id="23207363#0_1" index="1" disallow="pedestrian" speed="13.89" length="188.48" shape="687.41,634.86 796.50,676.32 863.12,703.05"/>
        <lane id="23207363#0_2" index="2" disallow="pedestrian" speed="13.89" length="188.48" shape="686.27,637.85 795.34,679.30 861.91,706.01"/>
    </edge>
    <edge id="23207363#1" from="cluster_269964112_269964114" to="293667015" priority="-1" type="highway.secondary" spreadType="center" shape="869.91,706.42 908.18,722.78 947.72,740.67">
        <lane id="23207363#1_0" index="0" allow="pedestrian" speed="13.89" length="72.71" width="2.00" shape="879.23,706.92 909.47,719.86 945.80,736.29"/>
        <lane id="23207363#1_1" index="1" disallow="pedestrian" speed="13.89" length="72.71" shape="878.20,709.31 908.42,722.24 944.73,738.66"/>
        <lane id="23207363#1_2" index="2" disallow="pedestrian" speed="13.89" length="72.71" shape="876.95,712.26 907.14,725.16 943.41,741.57"/>
    </edge>
    <edge id="23207363#2" from="293667015" to="377939393" priority="-1" type="highway.secondary" spreadType="center" shape="947.70,740.66 997.40,761.45 1047.80,780.01 1060.22,784.36">
        <lane id="23207363#2_0" index="0" allow="pedestrian" speed="13.89" length="117.92" width="2.00" shape="951.52,738.79 998.57,758.47 1048.88,777.00 1061.28,781.34"/>
        <lane id="23207363#2_1" index="1" disallow="pedestrian" speed="13.89" length="117.92" shape="950.51,741.19 997.62,760.89 1048.00,779.44 1060.42,783.79"/>
        <lane id="23207363#2_2" index="2" disallow="pedestrian" speed="13.89" length="117.92" shape="949.28,744.14 996.44,763.87 1046.92,782.46 1059.36,786.81"/>
    </edge>
    <edge id="23209601#0" from="1797730557" to="34673586" priority="-1" type="highway.primary" spreadType="center" shape="66.97,611.94 124.59,617.15 154.60,619.80 186.58,622.41">
        <lane id="23209601#0_0" index="0" allow="pedestrian" speed="13.89" length="119.92" width="2.00" shape="67.26,608.76 124.88,613.97 154.88,616.62 186.70,619.21"/>
        <lane id="23209601#0_1" index="1" disallow="pedestrian" speed="13.89" length="119.92" shape="67.02,611.35 124.64,616.56 154.66,619.21 186.49,621.80"/>
        <lane id="23209601#0_2" index="2" disallow="pedestrian" speed="13.89" length="119.92" shape="66.74,614.53 124.36,619.74 154.38,622.39 186.23,624.99"/>
    </edge>
    <edge id="23209601#1" from="34673586" to="289047459" priority="-1" type="highway.primary" spreadType="center" shape="186.59,622.41 206.48,624.18 226.22,626.05 230.97,626.21 257.47,627.97 283.07,628.49">
        <lane id="23209601#1_0" index="0" allow="pedestrian" speed="13.89" length="91.83" width="2.00" shape="187.02,619.24 206.77,621.00 226.43,622.86 231.13,623.01 257.61,624.77 278.42,625.20"/>
        <lane id="23209601#1_1" index="1" disallow="pedestrian" speed="13.89" length="91.83" shape="186.79,621.83 206.54,623.59 226.26,625.45 231.00,625.61 257.50,627.37 278.37,627.79"/>
        <lane id="23209601#1_2" index="2" disallow="pedestrian" speed="13.89" length="91.83" shape="186.50,625.02 206.24,626.77 226.06,628.65 230.84,628.81 257.36,630.57 278.30,630.99"/>
    </edge>
    <edge id="23209601#2" from="289047459" to="cluster_26153656_34673725" priority="-1" type="highway.primary" spreadType="center" shape="283.03,628.49 415.31,625.76 482.58,623.52 548.74,620.17">
        <lane id="23209601#2_0" index="0" allow="pedestrian" speed="13.89" length="253.73" width="2.00" shape="287.86,625.19 415.23,622.56 482.44,620.32 541.48,617.33"/>
        <lane id="23209601#2_1" index="1" disallow="pedestrian" speed="13.89" length="253.73" shape="287.91,627.79 415.30,625.16 482.55,622.92 541.51,619.94"/>
        <lane id="23209601#2_2" index="2" disallow="pedestrian" speed="13.89" length="253.73" shape="287.98,630.99 415.38,628.36 482.69,626.12 541.54,623.14"/>
    </edge>
    <edge id="23209601#3" from="cluster_26153656_34673725" to="1356130728" priority="-1" type="highway.primary" spreadType="center" shape="548.81,620.17 588.44,621.10">
        <lane id="23209601#3_0" index="0" allow="pedestrian" speed="13.89" length="26.87" width="2.00" shape="556.95,617.16 583.82,617.79"/>
        <lane id="23209601#3_1" index="1" disallow="pedestrian" speed="13.89" length="26.87" shape="556.89,619.76 583.76,620.39"/>
        <lane id="23209601#3_2" index="2" disallow="pedestrian" speed="13.89" length="26.87" shape="556.82,622.96 583.68,623.59"/>
    </edge>
    <edge id="23335805#0" from="48999821" to="765703076" priority="-1" type="railway.rail" spreadType="center" shape="1467.14,2141.25 1470.42,2132.33 1472.62,2125.24 1474.47,2118.98 1476.16,2111.96 1480.62,2093.36 1486.72,2062.98 1489.17,2052.40 1491.00,2045.38 1502.46,2002.80 1506.33,1986.06 1509.87,1969.32 1516.07,1935.61 1521.80,1899.39 1524.51,1880.70 1526.75,1862.07 1527.27,1855.18 1527.58,1847.83 1527.53,1836.81 1527.34,1831.72 1526.92,1827.13 1524.91,1805.22 1521.92,1785.33 1519.31,1771.64 1518.10,1766.33 1515.09,1755.57 1511.22,1743.38 1506.69,1730.68 1500.52,1716.03 1493.38,1701.92 1485.91,1688.52 1477.68,1675.29 1471.82,1666.78 1456.08,1646.54 1449.83,1638.96 1439.03,1627.72 1429.58,1618.59 1420.35,1610.80 1409.94,1602.70 1398.22,1594.22 1388.46,1587.79 1376.14,1580.35 1367.27,1575.25 1355.66,1569.39 1343.65,1563.98 1330.26,1558.70 1316.59,1554.09 1303.71,1550.40 1288.23,1546.85 1275.73,1544.43 1262.54,1542.55 1240.17,1540.45 1231.34,1539.72 1226.29,1539.31 1223.33,1538.95 1101.60,1527.85 1079.81,1525.96 1058.13,1524.78 1042.00,1524.59 1002.05,1525.28 975.42,1525.64 956.79,1525.25 945.03,1524.49 933.15,1523.23 923.62,1521.69 908.56,1518.88 895.62,1515.98 883.80,1512.76 872.52,1509.06 859.02,1504.01 848.19,1499.24 837.20,1493.89 822.03,1485.80 808.31,1477.25 802.10,1472.91 795.67,1468.36 786.92,1461.92 780.07,1456.54 769.55,1447.39 760.52,1438.09 753.45,1430.14 746.76,1421.77 740.59,1413.03 731.91,1399.58">
        <lane id="23335805#0_0" index="0" allow="rail_electric" speed="83.33" length="1316.32" shape="1467.14,2141.25 1470.42,2132.33 1472.62,2125.24 1474.47,2118.98 1476.16,2111.96 1480.62,2093.36 1486.72,2062.98 1489.17,2052.40 1491.00,2045.38 1502.46,2002.80 1506.33,1986.06 1509.87,1969.32 1516.07,1935.61 1521.80,1899.39 1524.51,1880.70 1526.75,1862.07 1527.27,1855.18 1527.58,1847.83 1527.53,1836.81 1527.34,1831.72 1526.92,1827.13 1524.91,1805.22 1521.92,1785.33 1519.31,1771.64 1518.10,1766.33 1515.09,1755.57 1511.22,1743.38 1506.69,1730.68 1500.52,1716.03 1493.38,1701.92 1485.91,1688.52 1477.68,1675.29 1471.82,1666.78 1456.08,1646.54 1449.83,1638.96 1439.03,1627.72 1429.58,1618.59 1420.35,1610.80 1409.94,1602.70 1398.22,1594.22 1388.46,1587.79 1376.14,1580.35 1367.27,1575.25 1355.66,1569.39 1343.65,1563.98 1330.26,1558.70 1316.59,1554.09 1303.71,1550.40 1288.23,1546.85 1275.73,1544.43 1262.54,1542.55 1240.17,1540.45 1231.34,1539.72 1226.29,1539.31 1223.33,1538.95 1101.60,1527.85 1079.81,1525.96 1058.13,1524.78 1042.00,1524.59 1002.05,1525.28 975.42,1525.64 956.79,1525.25 945.03,1524.49 933.15,1523.23 923.62,1521.69 908.56,1518.88 895.62,1515.98 883.80,1512.76 872.52,1509.06 859.02,1504.01 848.19,1499.24 837.20,1493.89 822.03,1485.80 808.31,1477.25 802.10,1472.91 795.67,1468.36 786.92,1461.92 780.07,1456.54 769.55,1447.39 760.52,1438.09 753.45,1430.14 746.76,1421.77 740.59,1413.03 732.72,1400.83"/>
    </edge>
    <edge id="23335805#1" from="765703076" to="48999923" priority="-1" type="railway.rail" spreadType="center" shape="731.91,1399.58 724.99,1388.94 717.38,1378.54 708.87,1367.80 701.04,1356.93 693.78,1345.74 689.94,1339.15 686.35,1332.44 679.81,1319.33 673.41,1305.58 649.09,1252.71 606.22,1160.80 584.41,1113.84 573.56,1090.72 567.44,1079.78 561.07,1069.24 550.15,1054.37 544.58,1047.27 538.76,1040.54 530.50,1032.13 522.29,1024.10 507.81,1011.82 498.43,1004.78 488.75,998.19 474.70,989.74 461.45,982.95 447.96,977.25 424.90,968.32 412.27,963.92 386.72,955.40">
        <lane id="23335805#1_0" index="0" allow="rail_electric" speed="83.33" length="582.92" shape="731.09,1398.32 724.99,1388.94 717.38,1378.54 708.87,1367.80 701.04,1356.93 693.78,1345.74 689.94,1339.15 686.35,1332.44 679.81,1319.33 673.41,1305.58 649.09,1252.71 606.22,1160.80 584.41,1113.84 573.56,1090.72 567.44,1079.78 561.07,1069.24 550.15,1054.37 544.58,1047.27 538.76,1040.54 530.50,1032.13 522.29,1024.10 507.81,1011.82 498.43,1004.78 488.75,998.19 474.70,989.74 461.45,982.95 447.96,977.25 424.90,968.32 412.27,963.92 388.10,955.86"/>
    </edge>
    <edge id="23335805#2" from="48999923" to="1881838954" priority="-1" type="railway.rail" spreadType="center" shape="386.72,955.40 368.41,949.01 354.46,945.03 345.87,942.99 336.60,941.15 327.62,939.24 318.29,937.73 305.94,936.18">
        <lane id="23335805#2_0" index="0" allow="rail_electric" speed="83.33" length="81.66" shape="385.34,954.92 368.41,949.01 354.46,945.03 345.87,942.99 336.60,941.15 327.62,939.24 318.29,937.73 306.08,936.20"/>
    </edge>
    <edge id="23335805#3" from="1881838954" to="1881881963" priority="-1" type="railway.rail" spreadType="center" shape="305.94,936.18 294.02,934.93 283.03,933.76 159.94,919.25 158.77,919.12 157.58,919.01 23.09,906.23 16.05,905.57">
        <lane id="23335805#3_0" index="0" allow="rail_electric" speed="83.33" length="291.38" shape="305.80,936.17 294.02,934.93 283.03,933.76 159.94,919.25 158.77,919.12 157.58,919.01 23.09,906.23 16.05,905.57"/>
    </edge>
    <edge id="24038475#0" from="34677711" to="260700116" priority="-1" type="highway.footway" shape="532.52,343.17 542.04,347.09 563.39,345.47 565.93,346.79 581.59,354.78 587.12,356.45 637.38,371.69">
        <lane id="24038475#0_0" index="0" allow="pedestrian" speed="8.33" length="90.78" shape="541.51,345.14 542.30,345.47 563.72,343.84 566.66,345.37 582.19,353.29 587.58,354.92 627.84,367.12"/>
    </edge>
    <edge id="24038475#1" from="260700116" to="277310879" priority="-1" type="highway.footway">
        <lane id="24038475#1_0" index="0" allow="pedestrian" speed="8.33" length="5.78" shape="637.50,376.68 635.79,382.19"/>
    </edge>
    <edge id="24038475#2" from="277310879" to="278878848" priority="-1" type="highway.footway">
        <lane id="24038475#2_0" index="0" allow="pedestrian" speed="8.33" length="27.95" shape="633.00,391.18 624.70,417.87"/>
    </edge>
    <edge id="24038534#0" from="34677659" to="260700545" priority="-1" type="highway.service">
        <lane id="24038534#0_0" index="0" allow="delivery" speed="5.56" length="19.37" shape="548.49,773.85 530.60,781.28"/>
    </edge>
    <edge id="24038534#1" from="260700545" to="271359580" priority="-1" type="highway.service" shape="527.28,780.93 482.51,768.66 482.24,729.37 467.62,728.47 467.55,703.92 440.06,701.59 423.47,683.13 421.04,634.48">
        <lane id="24038534#1_0" index="0" allow="delivery" speed="5.56" length="216.21" shape="522.11,781.17 480.92,769.88 480.65,730.88 466.02,729.97 465.95,705.39 439.29,703.13 421.90,683.78 419.78,641.35"/>
    </edge>
    <edge id="24396404" from="264778809" to="264778811" priority="-1" type="highway.service" shape="542.63,471.45 588.61,472.85 585.79,519.86">
        <lane id="24396404_0" index="0" allow="delivery" speed="5.56" length="86.25" shape="549.72,470.07 590.31,471.30 587.57,516.86"/>
    </edge>
    <edge id="25068137" from="269964108" to="269964106" priority="-1" type="highway.residential" shape="741.94,1086.85 755.69,1050.44 767.81,1011.46 783.77,964.37 787.33,952.59">
        <lane id="25068137_0" index="0" allow="pedestrian" speed="8.33" length="133.19" width="2.00" shape="738.01,1085.37 751.72,1049.07 763.82,1010.16 779.77,963.09 780.89,959.40"/>
        <lane id="25068137_1" index="1" disallow="pedestrian" speed="8.33" length="133.19" shape="740.44,1086.28 754.18,1049.92 766.29,1010.97 782.25,963.88 783.37,960.15"/>
    </edge>
    <edge id="25068700" from="247378375" to="445100348" priority="-1" type="highway.unclassified" shape="550.29,1085.68 550.29,1080.00 543.89,1067.37 521.34,1047.86 512.32,1041.88 492.03,1029.94 465.32,1014.37 418.09,988.27 400.93,980.23 392.67,976.95 382.68,974.47 371.60,971.83 356.14,970.13 309.39,967.52 308.81,969.86">
        <lane id="25068700_0" index="0" allow="pedestrian" speed="8.33" length="275.04" width="2.00" shape="546.09,1085.68 546.09,1081.00 540.52,1070.01 518.80,1051.21 510.09,1045.44 489.91,1033.56 463.25,1018.02 416.18,992.01 399.26,984.09 391.38,980.96 381.69,978.55 370.88,975.98 355.79,974.32 312.63,971.91 312.89,970.87"/>
        <lane id="25068700_1" index="1" disallow="pedestrian" speed="8.33" length="275.04" shape="548.69,1085.68 548.69,1080.38 542.61,1068.37 520.37,1049.14 511.47,1043.24 491.22,1031.32 464.53,1015.76 417.36,989.70 400.29,981.70 392.18,978.48 382.30,976.02 371.33,973.41 356.01,971.73 310.62,969.19 310.36,970.24"/>
    </edge>
    <edge id="25363135#0" from="35651461" to="276419026" priority="-1" type="highway.residential">
        <lane id="25363135#0_0" index="0" allow="pedestrian" speed="8.33" length="7.49" width="2.00" shape="549.32,508.12 549.82,515.60"/>
        <lane id="25363135#0_1" index="1" disallow="pedestrian" speed="8.33" length="7.49" shape="546.73,508.30 547.23,515.77"/>
    </edge>
    <edge id="25363135#1" from="276419026" to="1356130757" priority="-1" type="highway.residential">
        <lane id="25363135#1_0" index="0" allow="pedestrian" speed="8.33" length="37.49" width="2.00" shape="550.24,524.77 551.52,562.24"/>
        <lane id="25363135#1_1" index="1" disallow="pedestrian" speed="8.33" length="37.49" shape="547.64,524.85 548.92,562.33"/>
    </edge>
    <edge id="25363135#2" from="1356130757" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="547.48,567.02 548.79,621.17">
        <lane id="25363135#2_0" index="0" allow="pedestrian" speed="8.33" length="42.29" width="2.00" shape="551.80,571.73 552.82,614.01"/>
        <lane id="25363135#2_1" index="1" disallow="pedestrian" speed="8.33" length="42.29" shape="549.20,571.79 550.22,614.07"/>
    </edge>
    <edge id="25363167" from="cluster_270703615_622360014" to="467106195" priority="-1" type="highway.footway" shape="382.26,461.50 415.49,461.38 430.82,461.27">
        <lane id="25363167_0" index="0" allow="pedestrian" speed="8.33" length="39.03" shape="387.19,459.88 415.48,459.78 426.21,459.70"/>
    </edge>
    <edge id="25446022" from="277310879" to="277310886" priority="-1" type="highway.footway">
        <lane id="25446022_0" index="0" allow="pedestrian" speed="8.33" length="68.20" shape="638.03,386.23 702.08,409.66"/>
    </edge>
    <edge id="25485133#0" from="277697623" to="277697625" priority="-1" type="highway.service" shape="352.25,452.22 347.85,450.38 343.53,450.48 339.00,452.73">
        <lane id="25485133#0_0" index="0" allow="delivery" speed="5.56" length="5.89" shape="348.44,452.36 347.55,451.99 343.92,452.07 342.76,452.65"/>
    </edge>
    <edge id="25485133#1" from="277697625" to="277697630" priority="-1" type="highway.service" shape="339.00,452.73 335.87,457.07 335.16,461.82 337.05,467.17 341.07,470.64 346.86,471.77 352.29,469.77 355.65,465.81">
        <lane id="25485133#1_0" index="0" allow="delivery" speed="5.56" length="23.17" shape="337.53,457.50 337.39,457.69 336.80,461.66 338.42,466.24 341.79,469.15 346.73,470.11 351.03,468.53"/>
    </edge>
    <edge id="25485133#2" from="277697630" to="277697623" priority="-1" type="highway.service" shape="355.65,465.81 356.75,460.26 355.27,455.51 352.25,452.22">
        <lane id="25485133#2_0" index="0" allow="delivery" speed="5.56" length="5.64" shape="354.69,462.44 355.10,460.35 354.06,457.01"/>
    </edge>
    <edge id="25952467" from="1835408176" to="296924344" priority="-1" type="highway.footway" shape="564.69,802.34 590.81,801.77 604.45,783.79 624.56,763.06">
        <lane id="25952467_0" index="0" allow="pedestrian" speed="8.33" length="52.50" shape="572.51,800.57 590.00,800.19 603.23,782.75 612.37,773.33"/>
    </edge>
    <edge id="26384237#0" from="289047459" to="289047549" priority="-1" type="highway.service">
        <lane id="26384237#0_0" index="0" allow="delivery" speed="5.56" length="22.06" shape="281.57,622.64 281.94,600.58"/>
    </edge>
    <edge id="26384237#1" from="289047549" to="806390749" priority="-1" type="highway.service" shape="283.62,596.00 282.86,561.87 309.28,561.39 329.21,561.03 330.35,595.44 302.24,595.78">
        <lane id="26384237#1_0" index="0" allow="delivery" speed="5.56" length="148.00" shape="281.92,591.37 281.22,560.30 309.25,559.79 330.76,559.40 332.00,597.02 302.26,597.38"/>
    </edge>
    <edge id="26384237#2" from="806390749" to="289047549" priority="-1" type="highway.service">
        <lane id="26384237#2_0" index="0" allow="delivery" speed="5.56" length="13.95" shape="302.26,597.38 288.31,597.54"/>
    </edge>
    <edge id="26384275#0" from="289047648" to="1894312954" priority="-1" type="highway.service">
        <lane id="26384275#0_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="361.84,509.66 361.90,509.85"/>
    </edge>
    <edge id="26384275#1" from="1894312954" to="853135516" priority="-1" type="highway.service" shape="360.79,511.65 364.11,526.39 364.29,531.80">
        <lane id="26384275#1_0" index="0" allow="delivery" speed="5.56" length="12.08" shape="363.27,515.36 365.70,526.19 365.74,527.17"/>
    </edge>
    <edge id="26384275#2" from="853135516" to="289047670" priority="-1" type="highway.service" shape="364.29,531.80 364.99,556.97 365.22,564.88">
        <lane id="26384275#2_0" index="0" allow="delivery" speed="5.56" length="28.24" shape="366.02,536.60 366.59,556.93 366.82,564.83"/>
    </edge>
    <edge id="26384298" from="260700545" to="1192507866" priority="-1" type="highway.service">
        <lane id="26384298_0" index="0" allow="delivery" speed="5.56" length="2.39" shape="527.17,786.10 526.39,788.36"/>
    </edge>
    <edge id="26562389#0" from="26189950" to="440765481" priority="-1" type="highway.service">
        <lane id="26562389#0_0" index="0" allow="delivery" speed="5.56" length="11.12" shape="747.86,947.91 741.17,939.02"/>
    </edge>
    <edge id="26562389#1" from="440765481" to="1424270251" priority="-1" type="highway.service">
        <lane id="26562389#1_0" index="0" allow="delivery" speed="5.56" length="12.66" shape="735.43,931.07 728.31,920.61"/>
    </edge>
    <edge id="26562389#2" from="1424270251" to="291185195" priority="-1" type="highway.service">
        <lane id="26562389#2_0" index="0" allow="delivery" speed="5.56" length="4.07" shape="720.91,909.31 718.92,905.76"/>
    </edge>
    <edge id="26562389#3" from="291185195" to="291185192" priority="-1" type="highway.service" shape="718.90,902.47 705.04,875.78 704.92,870.15 715.20,840.44">
        <lane id="26562389#3_0" index="0" allow="delivery" speed="5.56" length="54.51" shape="713.20,894.97 703.45,876.19 703.31,869.90 712.16,844.33"/>
    </edge>
    <edge id="26562389#4" from="291185192" to="291185409" priority="-1" type="highway.service" shape="715.20,840.44 717.21,832.89 714.46,795.70 724.64,762.24 732.21,760.46 779.76,777.29">
        <lane id="26562389#4_0" index="0" allow="delivery" speed="5.56" length="131.86" shape="714.81,835.68 715.59,832.74 712.84,795.52 723.38,760.89 732.30,758.79 775.79,774.19"/>
    </edge>
    <edge id="26562389#5" from="291185409" to="291185143" priority="-1" type="highway.service">
        <lane id="26562389#5_0" index="0" allow="delivery" speed="5.56" length="51.29" shape="784.67,777.31 833.10,794.18"/>
    </edge>
    <edge id="26562391#0" from="291185195" to="291185194" priority="-1" type="highway.service" shape="718.90,902.47 727.48,874.84 733.06,858.89 736.88,848.59">
        <lane id="26562391#0_0" index="0" allow="delivery" speed="5.56" length="43.00" shape="720.13,893.13 725.96,874.34 731.55,858.35 733.77,852.36"/>
    </edge>
    <edge id="26562391#1" from="291185194" to="291185148" priority="-1" type="highway.service">
        <lane id="26562391#1_0" index="0" allow="delivery" speed="5.56" length="24.43" shape="738.03,844.54 753.15,825.35"/>
    </edge>
    <edge id="26562396" from="291185192" to="291185194" priority="-1" type="highway.service" shape="715.20,840.44 723.46,843.21 736.88,848.59">
        <lane id="26562396_0" index="0" allow="delivery" speed="5.56" length="13.98" shape="720.14,840.41 724.01,841.71 733.19,845.39"/>
    </edge>
    <edge id="26562404#0" from="291185409" to="442839527" priority="-1" type="highway.service" shape="779.76,777.29 786.83,755.73 801.58,746.65 819.83,753.25">
        <lane id="26562404#0_0" index="0" allow="delivery" speed="5.56" length="52.71" shape="779.73,772.25 785.49,754.67 801.40,744.88 816.00,750.16"/>
    </edge>
    <edge id="26562404#1" from="442839527" to="442839529" priority="-1" type="highway.service">
        <lane id="26562404#1_0" index="0" allow="delivery" speed="5.56" length="6.38" shape="824.74,753.48 830.67,755.84"/>
    </edge>
    <edge id="26562404#2" from="442839529" to="291185412" priority="-1" type="highway.service">
        <lane id="26562404#2_0" index="0" allow="delivery" speed="5.56" length="4.79" shape="839.51,759.19 844.02,760.80"/>
    </edge>
    <edge id="26773163" from="293667015" to="293620408" priority="-1" type="highway.service" spreadType="center" shape="947.31,741.58 968.78,680.67 996.66,691.78 1010.88,657.02 1085.52,688.07">
        <lane id="26773163_0" index="0" allow="delivery" speed="5.56" length="206.14" shape="949.59,735.11 968.78,680.67 996.66,691.78 1010.88,657.02 1085.52,688.07"/>
    </edge>
    <edge id="26775981#0" from="293695864" to="293696006" priority="-1" type="highway.service">
        <lane id="26775981#0_0" index="0" allow="delivery" speed="5.56" length="14.74" shape="849.04,789.17 862.89,794.20"/>
    </edge>
    <edge id="26775981#1" from="293696006" to="429587899" priority="-1" type="highway.service">
        <lane id="26775981#1_0" index="0" allow="delivery" speed="5.56" length="67.20" shape="871.76,797.47 934.71,820.98"/>
    </edge>
    <edge id="26775981#2" from="429587899" to="293696234" priority="-1" type="highway.service">
        <lane id="26775981#2_0" index="0" allow="delivery" speed="5.56" length="11.28" shape="943.41,824.06 954.11,827.64"/>
    </edge>
    <edge id="26775981#3" from="293696234" to="293695883" priority="-1" type="highway.service" shape="958.04,830.64 1000.94,845.06 1006.24,846.84">
        <lane id="26775981#3_0" index="0" allow="delivery" speed="5.56" length="43.27" shape="963.03,830.63 1001.45,843.54 1004.05,844.42"/>
    </edge>
    <edge id="26775984" from="293696006" to="293696007" priority="-1" type="highway.service">
        <lane id="26775984_0" index="0" allow="delivery" speed="5.56" length="38.11" shape="866.69,802.38 855.09,838.68"/>
    </edge>
    <edge id="26776014#0" from="293696234" to="293696352" priority="-1" type="highway.service">
        <lane id="26776014#0_0" index="0" allow="delivery" speed="5.56" length="68.26" shape="958.10,835.63 936.97,900.54"/>
    </edge>
    <edge id="26776014#1" from="293696352" to="293696354" priority="-1" type="highway.service">
        <lane id="26776014#1_0" index="0" allow="delivery" speed="5.56" length="25.50" shape="939.24,904.63 963.11,913.62"/>
    </edge>
    <edge id="26776014#2" from="293696354" to="293696356" priority="-1" type="highway.service" shape="967.01,916.80 956.74,943.37 942.65,938.60">
        <lane id="26776014#2_0" index="0" allow="delivery" speed="5.56" length="36.85" shape="966.80,921.79 957.68,945.38 946.74,941.67"/>
    </edge>
    <edge id="26776014#3" from="293696356" to="429587898" priority="-1" type="highway.service">
        <lane id="26776014#3_0" index="0" allow="delivery" speed="5.56" length="18.44" shape="942.85,943.71 937.77,961.43"/>
    </edge>
    <edge id="26776014#4" from="429587898" to="293696357" priority="-1" type="highway.service">
        <lane id="26776014#4_0" index="0" allow="delivery" speed="5.56" length="20.84" shape="934.79,970.68 927.76,990.30"/>
    </edge>
    <edge id="26776026#0" from="293696530" to="293696558" priority="-1" type="highway.service">
        <lane id="26776026#0_0" index="0" allow="delivery" speed="5.56" length="5.76" shape="817.44,884.40 822.92,886.16"/>
    </edge>
    <edge id="26776026#1" from="293696558" to="293696556" priority="-1" type="highway.service">
        <lane id="26776026#1_0" index="0" allow="delivery" speed="5.56" length="23.31" shape="831.84,889.06 853.96,896.42"/>
    </edge>
    <edge id="26776032" from="293696558" to="293696602" priority="-1" type="highway.service" shape="826.88,889.10 831.67,874.68 858.43,883.43">
        <lane id="26776032_0" index="0" allow="delivery" speed="5.56" length="41.84" shape="826.84,884.14 830.65,872.66 858.93,881.91"/>
    </edge>
    <edge id="27059094" from="634580664" to="296893556" priority="-1" type="highway.service" shape="520.03,503.65 518.77,517.67 380.05,520.73 376.55,508.14">
        <lane id="27059094_0" index="0" allow="delivery" speed="5.56" length="159.70" shape="521.13,509.28 520.24,519.24 378.84,522.36 376.63,514.39"/>
    </edge>
    <edge id="27059110#0" from="270703391" to="467106195" priority="-1" type="highway.service" shape="432.88,505.94 432.56,501.95 430.82,461.27">
        <lane id="27059110#0_0" index="0" allow="delivery" speed="5.56" length="36.96" shape="431.03,502.85 430.96,502.05 429.42,465.92"/>
    </edge>
    <edge id="27059110#1" from="467106195" to="270703437" priority="-1" type="highway.service" shape="430.82,461.27 430.94,456.72 442.92,456.18 445.46,501.65 445.91,505.75">
        <lane id="27059110#1_0" index="0" allow="delivery" speed="5.56" length="64.74" shape="429.33,457.11 429.38,455.19 444.43,454.51 447.06,501.52 447.13,502.18"/>
    </edge>
    <edge id="29136063#0" from="cluster_104171179_28142770_28298581_28298587" to="1356130769" priority="-1" type="highway.primary" spreadType="center" shape="666.62,630.52 687.53,573.55">
        <lane id="29136063#0_0" index="0" allow="pedestrian" speed="13.89" length="47.02" width="2.00" shape="666.62,621.24 682.82,577.09"/>
        <lane id="29136063#0_1" index="1" disallow="pedestrian" speed="13.89" length="47.02" shape="669.06,622.14 685.26,577.99"/>
        <lane id="29136063#0_2" index="2" disallow="pedestrian" speed="13.89" length="47.02" shape="672.06,623.24 688.26,579.09"/>
    </edge>
    <edge id="29136063#1" from="1356130769" to="26154200" priority="-1" type="highway.primary" spreadType="center" shape="687.53,573.56 694.84,552.90 702.72,531.19">
        <lane id="29136063#1_0" index="0" allow="pedestrian" speed="13.89" length="34.37" width="2.00" shape="686.02,568.24 691.83,551.82 697.62,535.86"/>
        <lane id="29136063#1_1" index="1" disallow="pedestrian" speed="13.89" length="34.37" shape="688.47,569.10 694.27,552.70 700.06,536.75"/>
        <lane id="29136063#1_2" index="2" disallow="pedestrian" speed="13.89" length="34.37" shape="691.48,570.17 697.29,553.78 703.07,537.84"/>
    </edge>
    <edge id="29136063#2" from="26154200" to="43242035" priority="-1" type="highway.primary" spreadType="center" shape="702.72,531.20 727.74,460.66">
        <lane id="29136063#2_0" index="0" allow="pedestrian" speed="13.89" length="64.50" width="2.00" shape="700.75,527.17 722.31,466.39"/>
        <lane id="29136063#2_1" index="1" disallow="pedestrian" speed="13.89" length="64.50" shape="703.20,528.04 724.76,467.26"/>
        <lane id="29136063#2_2" index="2" disallow="pedestrian" speed="13.89" length="64.50" shape="706.21,529.11 727.77,468.33"/>
    </edge>
    <edge id="29136063#3" from="43242035" to="26193288" priority="-1" type="highway.primary" spreadType="center" shape="727.73,460.67 768.67,341.51 769.96,337.82">
        <lane id="29136063#3_0" index="0" allow="pedestrian" speed="13.89" length="116.89" width="2.00" shape="727.06,452.79 765.05,342.23"/>
        <lane id="29136063#3_1" index="1" disallow="pedestrian" speed="13.89" length="116.89" shape="729.52,453.63 767.50,343.08"/>
        <lane id="29136063#3_2" index="2" disallow="pedestrian" speed="13.89" length="116.89" shape="732.54,454.67 770.53,344.13"/>
    </edge>
    <edge id="30425847#0" from="cluster_104171179_28142770_28298581_28298587" to="cluster_26153656_34673725" priority="-1" type="highway.primary" spreadType="center" shape="661.81,645.52 632.18,640.48 603.84,636.33 576.00,634.15 549.05,633.18">
        <lane id="30425847#0_0" index="0" allow="pedestrian" speed="13.89" length="97.83" width="2.00" shape="653.21,647.30 631.68,643.64 603.48,639.52 575.82,637.34 556.50,636.65"/>
        <lane id="30425847#0_1" index="1" disallow="pedestrian" speed="13.89" length="97.83" shape="653.65,644.74 632.09,641.07 603.77,636.93 575.97,634.75 556.56,634.05"/>
        <lane id="30425847#0_2" index="2" disallow="pedestrian" speed="13.89" length="97.83" shape="654.19,641.58 632.59,637.91 604.13,633.75 576.15,631.55 556.63,630.85"/>
    </edge>
    <edge id="30425847#1" from="cluster_26153656_34673725" to="271359580" priority="-1" type="highway.primary" spreadType="center" shape="549.10,633.18 525.27,633.43 421.06,635.48">
        <lane id="30425847#1_0" index="0" allow="pedestrian" speed="13.89" length="115.74" width="2.00" shape="541.68,636.46 525.31,636.63 425.98,638.58"/>
        <lane id="30425847#1_1" index="1" disallow="pedestrian" speed="13.89" length="115.74" shape="541.65,633.86 525.27,634.03 425.93,635.98"/>
        <lane id="30425847#1_2" index="2" disallow="pedestrian" speed="13.89" length="115.74" shape="541.62,630.66 525.23,630.83 425.87,632.78"/>
    </edge>
    <edge id="30425847#2" from="271359580" to="560140373" priority="-1" type="highway.primary" spreadType="center" shape="421.07,635.48 385.22,636.53">
        <lane id="30425847#2_0" index="0" allow="pedestrian" speed="13.89" length="26.90" width="2.00" shape="416.57,638.81 389.68,639.60"/>
        <lane id="30425847#2_1" index="1" disallow="pedestrian" speed="13.89" length="26.90" shape="416.50,636.21 389.61,637.00"/>
        <lane id="30425847#2_2" index="2" disallow="pedestrian" speed="13.89" length="26.90" shape="416.40,633.02 389.51,633.80"/>
    </edge>
    <edge id="30425847#3" from="560140373" to="21613360" priority="-1" type="highway.primary" spreadType="center" shape="385.21,636.53 329.44,637.60 292.22,638.36 255.35,638.14 236.40,637.40 218.93,636.05 185.57,633.21">
        <lane id="30425847#3_0" index="0" allow="pedestrian" speed="13.89" length="194.76" width="2.00" shape="380.29,639.82 329.50,640.80 292.24,641.56 255.28,641.34 236.22,640.59 218.67,639.24 185.44,636.41"/>
        <lane id="30425847#3_1" index="1" disallow="pedestrian" speed="13.89" length="194.76" shape="380.24,637.23 329.45,638.20 292.22,638.96 255.33,638.74 236.37,638.00 218.88,636.64 185.66,633.82"/>
        <lane id="30425847#3_2" index="2" disallow="pedestrian" speed="13.89" length="194.76" shape="380.18,634.03 329.39,635.00 292.20,635.76 255.41,635.54 236.55,634.80 219.14,633.46 185.93,630.63"/>
    </edge>
    <edge id="30425847#4" from="21613360" to="41240318" priority="-1" type="highway.primary" spreadType="center" shape="185.56,633.21 154.64,630.43 132.58,628.56 93.35,624.41 -0.09,615.68">
        <lane id="30425847#4_0" index="0" allow="pedestrian" speed="13.89" length="186.34" width="2.00" shape="185.13,636.38 154.36,633.61 132.27,631.74 93.03,627.59 -0.39,618.86"/>
        <lane id="30425847#4_1" index="1" disallow="pedestrian" speed="13.89" length="186.34" shape="185.36,633.79 154.59,631.02 132.52,629.15 93.29,625.00 -0.15,616.27"/>
        <lane id="30425847#4_2" index="2" disallow="pedestrian" speed="13.89" length="186.34" shape="185.65,630.60 154.87,627.84 132.82,625.97 93.61,621.82 0.15,613.09"/>
    </edge>
    <edge id="30738461" from="339975562" to="cluster_339975567_43242046" priority="-1" type="highway.service" shape="963.11,566.48 952.47,559.18 960.43,542.99 929.88,526.13">
        <lane id="30738461_0" index="0" allow="delivery" speed="5.56" length="57.95" shape="962.20,567.80 950.42,559.72 958.32,543.65 935.76,531.20"/>
    </edge>
    <edge id="31281702#0" from="348042902" to="293695883" priority="-1" type="highway.footway" shape="992.30,900.74 1010.09,854.79 1006.24,846.84">
        <lane id="31281702#0_0" index="0" allow="pedestrian" speed="8.33" length="47.73" shape="991.87,897.42 1008.35,854.86 1007.43,852.98"/>
    </edge>
    <edge id="31281702#1" from="293695883" to="381910193" priority="-1" type="highway.footway" shape="1006.24,846.84 1013.20,846.09 1027.90,843.63 1040.14,846.66 1080.28,859.93">
        <lane id="31281702#1_0" index="0" allow="pedestrian" speed="8.33" length="71.44" shape="1012.08,844.60 1012.98,844.50 1027.96,842.00 1040.58,845.12 1080.78,858.41"/>
    </edge>
    <edge id="31288488" from="348042902" to="293696354" priority="-1" type="highway.service" shape="992.30,900.74 974.49,895.50 967.01,916.80">
        <lane id="31288488_0" index="0" allow="delivery" speed="5.56" length="30.38" shape="989.02,901.44 975.50,897.46 970.10,912.83"/>
    </edge>
    <edge id="33049407#0" from="27557127" to="378917495" priority="-1" type="highway.tertiary">
        <lane id="33049407#0_0" index="0" allow="pedestrian" speed="13.89" length="14.39" width="2.00" shape="791.36,347.61 803.04,356.00"/>
        <lane id="33049407#0_1" index="1" disallow="pedestrian" speed="13.89" length="14.39" shape="789.84,349.72 801.52,358.11"/>
    </edge>
    <edge id="33049407#1" from="378917495" to="59824154" priority="-1" type="highway.tertiary">
        <lane id="33049407#1_0" index="0" allow="pedestrian" speed="13.89" length="15.75" width="2.00" shape="805.48,357.87 817.73,367.78"/>
        <lane id="33049407#1_1" index="1" disallow="pedestrian" speed="13.89" length="15.75" shape="803.85,359.89 816.09,369.80"/>
    </edge>
    <edge id="33049407#2" from="59824154" to="1771199559" priority="-1" type="highway.tertiary">
        <lane id="33049407#2_0" index="0" allow="pedestrian" speed="13.89" length="147.73" width="2.00" shape="820.06,369.67 934.77,462.76"/>
        <lane id="33049407#2_1" index="1" disallow="pedestrian" speed="13.89" length="147.73" shape="818.42,371.69 933.13,464.78"/>
    </edge>
    <edge id="33049407#3" from="1771199559" to="269964113" priority="-1" type="highway.tertiary">
        <lane id="33049407#3_0" index="0" allow="pedestrian" speed="13.89" length="3.16" width="2.00" shape="945.87,472.08 948.25,474.16"/>
        <lane id="33049407#3_1" index="1" disallow="pedestrian" speed="13.89" length="3.16" shape="944.16,474.03 946.54,476.12"/>
    </edge>
    <edge id="33049407#4" from="269964113" to="480440288" priority="-1" type="highway.tertiary">
        <lane id="33049407#4_0" index="0" allow="pedestrian" speed="13.89" length="50.11" width="2.00" shape="959.25,483.05 999.04,513.51"/>
        <lane id="33049407#4_1" index="1" disallow="pedestrian" speed="13.89" length="50.11" shape="957.67,485.11 997.46,515.57"/>
    </edge>
    <edge id="33049407#5" from="480440288" to="59824195" priority="-1" type="highway.tertiary">
        <lane id="33049407#5_0" index="0" allow="pedestrian" speed="13.89" length="30.68" width="2.00" shape="1001.36,515.25 1026.06,533.46"/>
        <lane id="33049407#5_1" index="1" disallow="pedestrian" speed="13.89" length="30.68" shape="999.82,517.35 1024.52,535.55"/>
    </edge>
    <edge id="33049407#6" from="59824195" to="266777507" priority="-1" type="highway.tertiary">
        <lane id="33049407#6_0" index="0" allow="pedestrian" speed="13.89" length="128.34" width="2.00" shape="1028.15,534.90 1136.02,604.45"/>
        <lane id="33049407#6_1" index="1" disallow="pedestrian" speed="13.89" length="128.34" shape="1026.75,537.09 1134.61,606.63"/>
    </edge>
    <edge id="33049407#7" from="266777507" to="36745051" priority="-1" type="highway.tertiary">
        <lane id="33049407#7_0" index="0" allow="pedestrian" speed="13.89" length="2.13" width="2.00" shape="1138.54,606.08 1140.33,607.24"/>
        <lane id="33049407#7_1" index="1" disallow="pedestrian" speed="13.89" length="2.13" shape="1137.13,608.26 1138.92,609.43"/>
    </edge>
    <edge id="33049438#0" from="27557127" to="43242043" priority="-1" type="highway.primary" spreadType="center" shape="782.73,346.27 781.55,349.33 769.22,381.86 738.28,463.71">
        <lane id="33049438#0_0" index="0" allow="pedestrian" speed="13.89" length="109.37" width="2.00" shape="782.60,355.58 772.21,383.00 743.91,457.85"/>
        <lane id="33049438#0_1" index="1" disallow="pedestrian" speed="13.89" length="109.37" shape="780.18,354.65 769.78,382.08 741.48,456.94"/>
        <lane id="33049438#0_2" index="2" disallow="pedestrian" speed="13.89" length="109.37" shape="777.19,353.50 766.78,380.94 738.49,455.80"/>
    </edge>
    <edge id="33049438#1" from="43242043" to="28142772" priority="-1" type="highway.primary" spreadType="center" shape="738.29,463.68 713.99,535.77">
        <lane id="33049438#1_0" index="0" allow="pedestrian" speed="13.89" length="61.82" width="2.00" shape="739.04,471.45 719.30,530.03"/>
        <lane id="33049438#1_1" index="1" disallow="pedestrian" speed="13.89" length="61.82" shape="736.58,470.62 716.83,529.20"/>
        <lane id="33049438#1_2" index="2" disallow="pedestrian" speed="13.89" length="61.82" shape="733.55,469.60 713.80,528.18"/>
    </edge>
    <edge id="33070760#0" from="26154191" to="34677711" priority="-1" type="highway.residential" shape="541.44,187.75 535.46,195.39 531.02,204.38 527.97,214.20 526.52,229.65 526.51,244.92 530.06,300.00 531.99,331.89 532.52,343.17">
        <lane id="33070760#0_0" index="0" allow="pedestrian" speed="8.33" length="151.36" width="2.00" shape="544.75,190.34 539.03,197.64 534.93,205.94 532.11,215.03 530.72,229.85 530.71,244.79 534.25,299.74 536.18,331.66 536.44,337.17"/>
        <lane id="33070760#0_1" index="1" disallow="pedestrian" speed="8.33" length="151.36" shape="542.70,188.74 536.82,196.25 532.51,204.98 529.55,214.52 528.12,229.73 528.11,244.87 531.66,299.90 533.59,331.80 533.85,337.29"/>
    </edge>
    <edge id="33070760#1" from="34677711" to="43242031" priority="-1" type="highway.residential">
        <lane id="33070760#1_0" index="0" allow="pedestrian" speed="8.33" length="38.62" width="2.00" shape="537.53,351.48 541.19,389.93"/>
        <lane id="33070760#1_1" index="1" disallow="pedestrian" speed="8.33" length="38.62" shape="534.94,351.73 538.60,390.18"/>
    </edge>
    <edge id="33070760#2" from="43242031" to="264778809" priority="-1" type="highway.residential">
        <lane id="33070760#2_0" index="0" allow="pedestrian" speed="8.33" length="61.96" width="2.00" shape="542.37,405.16 546.54,466.97"/>
        <lane id="33070760#2_1" index="1" disallow="pedestrian" speed="8.33" length="61.96" shape="539.77,405.33 543.94,467.15"/>
    </edge>
    <edge id="33070760#3" from="264778809" to="35651461" priority="-1" type="highway.residential">
        <lane id="33070760#3_0" index="0" allow="pedestrian" speed="8.33" length="23.00" width="2.00" shape="547.17,476.38 548.73,499.33"/>
        <lane id="33070760#3_1" index="1" disallow="pedestrian" speed="8.33" length="23.00" shape="544.58,476.56 546.14,499.50"/>
    </edge>
    <edge id="36943288#0" from="429587898" to="667901703" priority="-1" type="highway.service">
        <lane id="36943288#0_0" index="0" allow="delivery" speed="5.56" length="0.75" shape="929.83,965.67 929.12,965.45"/>
    </edge>
    <edge id="36943288#1" from="667901703" to="429587900" priority="-1" type="highway.service">
        <lane id="36943288#1_0" index="0" allow="delivery" speed="5.56" length="5.98" shape="920.02,962.43 914.38,960.46"/>
    </edge>
    <edge id="36943289#0" from="429587901" to="429587902" priority="-1" type="highway.footway">
        <lane id="36943289#0_0" index="0" allow="pedestrian" speed="8.33" length="1.17" shape="911.94,932.90 911.97,931.72"/>
    </edge>
    <edge id="36943289#1" from="429587902" to="436828486" priority="-1" type="highway.footway">
        <lane id="36943289#1_0" index="0" allow="pedestrian" speed="8.33" length="51.24" shape="909.49,926.18 860.61,910.83"/>
    </edge>
    <edge id="36943289#2" from="436828486" to="429587903" priority="-1" type="highway.footway">
        <lane id="36943289#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="854.07,908.58 853.89,908.50"/>
    </edge>
    <edge id="36943289#3" from="429587903" to="293696556" priority="-1" type="highway.footway" shape="852.30,906.15 855.40,898.62 853.43,897.93">
        <lane id="36943289#3_0" index="0" allow="pedestrian" speed="8.33" length="2.12" shape="852.62,901.16 853.28,899.57 852.90,899.44"/>
    </edge>
    <edge id="36943290" from="429587908" to="429587906" priority="-1" type="highway.footway">
        <lane id="36943290_0" index="0" allow="pedestrian" speed="8.33" length="3.79" shape="913.12,944.53 911.10,941.32"/>
    </edge>
    <edge id="36943292#0" from="429587907" to="429587900" priority="-1" type="highway.service">
        <lane id="36943292#0_0" index="0" allow="delivery" speed="5.56" length="5.92" shape="905.72,967.24 907.39,961.56"/>
    </edge>
    <edge id="36943292#1" from="429587900" to="429587908" priority="-1" type="highway.service">
        <lane id="36943292#1_0" index="0" allow="delivery" speed="5.56" length="6.74" shape="910.68,952.22 913.25,945.99"/>
    </edge>
    <edge id="36943296#0" from="293696352" to="667901708" priority="-1" type="highway.service">
        <lane id="36943296#0_0" index="0" allow="delivery" speed="5.56" length="8.31" shape="934.19,909.59 931.86,917.56"/>
    </edge>
    <edge id="36943296#1" from="667901708" to="429587921" priority="-1" type="highway.service">
        <lane id="36943296#1_0" index="0" allow="delivery" speed="5.56" length="0.70" shape="928.79,927.01 928.56,927.68"/>
    </edge>
    <edge id="36943301" from="429587940" to="429587899" priority="-1" type="highway.service">
        <lane id="36943301_0" index="0" allow="delivery" speed="5.56" length="44.09" shape="921.05,869.67 935.44,827.99"/>
    </edge>
    <edge id="37399604#0" from="436828502" to="436828505" priority="-1" type="highway.footway">
        <lane id="37399604#0_0" index="0" allow="pedestrian" speed="8.33" length="6.27" shape="813.41,896.61 819.34,898.63"/>
    </edge>
    <edge id="37399604#1" from="436828505" to="437327480" priority="-1" type="highway.footway">
        <lane id="37399604#1_0" index="0" allow="pedestrian" speed="8.33" length="22.25" shape="825.12,900.58 846.28,907.49"/>
    </edge>
    <edge id="37399604#2" from="437327480" to="436828507" priority="-1" type="highway.footway">
        <lane id="37399604#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="853.97,910.00 854.16,910.06"/>
    </edge>
    <edge id="37399605" from="436828486" to="436828507" priority="-1" type="highway.steps">
        <lane id="37399605_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="857.12,911.50 857.04,911.69"/>
    </edge>
    <edge id="37399606" from="429587903" to="436828505" priority="-1" type="highway.footway" shape="852.30,906.15 824.97,896.81 823.22,901.64">
        <lane id="37399606_0" index="0" allow="pedestrian" speed="8.33" length="23.11" shape="847.52,906.21 825.94,898.83 825.84,899.12"/>
    </edge>
    <edge id="37415994" from="307961022" to="437327480" priority="-1" type="highway.footway">
        <lane id="37415994_0" index="0" allow="pedestrian" speed="8.33" length="1.43" shape="846.99,916.30 847.31,914.91"/>
    </edge>
    <edge id="37593790#0" from="440696682" to="633292230" priority="-1" type="highway.footway">
        <lane id="37593790#0_0" index="0" allow="pedestrian" speed="8.33" length="14.70" shape="831.43,843.37 845.53,847.51"/>
    </edge>
    <edge id="37593790#1" from="633292230" to="450519041" priority="-1" type="highway.footway">
        <lane id="37593790#1_0" index="0" allow="pedestrian" speed="8.33" length="7.39" shape="854.50,850.23 861.56,852.43"/>
    </edge>
    <edge id="37593791#0" from="440696683" to="442839521" priority="-1" type="highway.footway">
        <lane id="37593791#0_0" index="0" allow="pedestrian" speed="8.33" length="17.41" shape="829.55,711.21 824.72,727.93"/>
    </edge>
    <edge id="37593791#1" from="442839521" to="307961027" priority="-1" type="highway.footway" shape="822.53,729.77 822.18,730.80 816.96,728.68">
        <lane id="37593791#1_0" index="0" allow="pedestrian" speed="8.33" length="10.50" shape="826.09,734.11 816.36,730.16"/>
    </edge>
    <edge id="37601917" from="429587902" to="429587921" priority="-1" type="highway.footway">
        <lane id="37601917_0" index="0" allow="pedestrian" speed="8.33" length="3.89" shape="919.82,926.31 923.48,927.62"/>
    </edge>
    <edge id="37601918" from="440765481" to="440765482" priority="-1" type="highway.service" shape="739.07,933.57 746.50,930.47 771.12,935.39">
        <lane id="37601918_0" index="0" allow="delivery" speed="5.56" length="28.52" shape="743.64,929.93 746.33,928.81 771.43,933.82"/>
    </edge>
    <edge id="37752125#0" from="442839529" to="442839558" priority="-1" type="highway.service" shape="834.51,759.09 839.06,746.92 845.08,731.17 830.68,725.70 827.59,732.85">
        <lane id="37752125#0_0" index="0" allow="delivery" speed="5.56" length="37.15" shape="834.68,754.06 837.56,746.35 843.01,732.10 831.54,727.74 830.99,729.01"/>
    </edge>
    <edge id="37752125#1" from="442839558" to="442839527" priority="-1" type="highway.service">
        <lane id="37752125#1_0" index="0" allow="delivery" speed="5.56" length="10.23" shape="826.62,739.91 822.98,749.47"/>
    </edge>
    <edge id="37752126#0" from="442839576" to="442839558" priority="-1" type="highway.footway">
        <lane id="37752126#0_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="821.44,732.13 821.64,732.10"/>
    </edge>
    <edge id="37752126#1" from="442839558" to="442839521" priority="-1" type="highway.footway">
        <lane id="37752126#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="823.52,732.25 823.35,732.14"/>
    </edge>
    <edge id="38167738#0" from="269964106" to="1424270250" priority="-1" type="highway.residential">
        <lane id="38167738#0_0" index="0" allow="pedestrian" speed="13.89" length="7.45" width="2.00" shape="786.34,942.82 788.82,935.80"/>
        <lane id="38167738#0_1" index="1" disallow="pedestrian" speed="13.89" length="7.45" shape="788.79,943.69 791.27,936.67"/>
    </edge>
    <edge id="38167738#1" from="1424270250" to="436828502" priority="-1" type="highway.residential">
        <lane id="38167738#1_0" index="0" allow="pedestrian" speed="13.89" length="29.21" width="2.00" shape="791.88,926.88 801.04,899.14"/>
        <lane id="38167738#1_1" index="1" disallow="pedestrian" speed="13.89" length="29.21" shape="794.35,927.70 803.51,899.96"/>
    </edge>
    <edge id="38167738#2" from="436828502" to="293696530" priority="-1" type="highway.residential">
        <lane id="38167738#2_0" index="0" allow="pedestrian" speed="13.89" length="3.42" width="2.00" shape="803.99,890.22 805.06,886.97"/>
        <lane id="38167738#2_1" index="1" disallow="pedestrian" speed="13.89" length="3.42" shape="806.46,891.03 807.53,887.78"/>
    </edge>
    <edge id="38167738#3" from="293696530" to="440696682" priority="-1" type="highway.residential">
        <lane id="38167738#3_0" index="0" allow="pedestrian" speed="13.89" length="33.91" width="2.00" shape="808.09,877.97 819.05,845.88"/>
        <lane id="38167738#3_1" index="1" disallow="pedestrian" speed="13.89" length="33.91" shape="810.55,878.81 821.51,846.72"/>
    </edge>
    <edge id="38167738#4" from="440696682" to="291185143" priority="-1" type="highway.residential">
        <lane id="38167738#4_0" index="0" allow="pedestrian" speed="13.89" length="37.95" width="2.00" shape="821.95,837.11 833.55,800.98"/>
        <lane id="38167738#4_1" index="1" disallow="pedestrian" speed="13.89" length="37.95" shape="824.42,837.91 836.03,801.78"/>
    </edge>
    <edge id="38167738#5" from="291185143" to="293695864" priority="-1" type="highway.residential">
        <lane id="38167738#5_0" index="0" allow="pedestrian" speed="13.89" length="0.43" width="2.00" shape="836.46,792.05 836.60,791.64"/>
        <lane id="38167738#5_1" index="1" disallow="pedestrian" speed="13.89" length="0.43" shape="838.93,792.87 839.07,792.46"/>
    </edge>
    <edge id="38167738#6" from="293695864" to="1424274807" priority="-1" type="highway.residential">
        <lane id="38167738#6_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.00" shape="838.96,784.46 839.02,784.27"/>
        <lane id="38167738#6_1" index="1" disallow="pedestrian" speed="13.89" length="0.20" shape="841.43,785.27 841.49,785.08"/>
    </edge>
    <edge id="38167738#7" from="1424274807" to="291185412" priority="-1" type="highway.residential">
        <lane id="38167738#7_0" index="0" allow="pedestrian" speed="13.89" length="9.93" width="2.00" shape="841.36,777.05 844.41,767.60"/>
        <lane id="38167738#7_1" index="1" disallow="pedestrian" speed="13.89" length="9.93" shape="843.83,777.85 846.88,768.40"/>
    </edge>
    <edge id="38167738#8" from="291185412" to="cluster_269964112_269964114" priority="-1" type="highway.residential" shape="849.80,764.58 866.03,718.60">
        <lane id="38167738#8_0" index="0" allow="pedestrian" speed="13.89" length="36.60" width="2.00" shape="847.41,758.72 859.60,724.21"/>
        <lane id="38167738#8_1" index="1" disallow="pedestrian" speed="13.89" length="36.60" shape="849.86,759.59 862.05,725.08"/>
    </edge>
    <edge id="38167741#1" from="cluster_269964112_269964114" to="36854115" priority="-1" type="highway.residential" shape="869.52,707.34 879.39,677.58">
        <lane id="38167741#1_0" index="0" allow="pedestrian" speed="8.33" length="18.95" width="2.00" shape="867.90,698.87 873.87,680.88"/>
        <lane id="38167741#1_1" index="1" disallow="pedestrian" speed="8.33" length="18.95" shape="870.37,699.69 876.34,681.70"/>
    </edge>
    <edge id="38167741#2" from="36854115" to="36854116" priority="-1" type="highway.residential" shape="879.39,677.58 887.71,653.23 903.77,602.61">
        <lane id="38167741#2_0" index="0" allow="pedestrian" speed="8.33" length="67.25" width="2.00" shape="876.87,671.98 883.72,651.92 897.64,608.05"/>
        <lane id="38167741#2_1" index="1" disallow="pedestrian" speed="8.33" length="67.25" shape="879.33,672.82 886.19,652.73 900.12,608.84"/>
    </edge>
    <edge id="38167741#3" from="36854116" to="cluster_339975567_43242046" priority="-1" type="highway.residential" shape="903.77,602.61 916.61,566.13 929.03,529.38">
        <lane id="38167741#3_0" index="0" allow="pedestrian" speed="8.33" length="63.09" width="2.00" shape="902.20,594.42 912.64,564.76 922.77,534.80"/>
        <lane id="38167741#3_1" index="1" disallow="pedestrian" speed="8.33" length="63.09" shape="904.65,595.29 915.10,565.61 925.23,535.63"/>
    </edge>
    <edge id="38167741#5" from="cluster_339975567_43242046" to="269964113" priority="-1" type="highway.residential" shape="929.88,526.13 949.87,481.16">
        <lane id="38167741#5_0" index="0" allow="pedestrian" speed="8.33" length="36.36" width="2.00" shape="927.77,520.53 942.54,487.31"/>
        <lane id="38167741#5_1" index="1" disallow="pedestrian" speed="8.33" length="36.36" shape="930.15,521.58 944.92,488.36"/>
    </edge>
    <edge id="38227185" from="450519041" to="440696681" priority="-1" type="highway.steps">
        <lane id="38227185_0" index="0" allow="pedestrian" speed="1.39" length="3.18" shape="861.85,852.52 864.88,853.50"/>
    </edge>
    <edge id="38306209" from="429587906" to="429587901" priority="-1" type="highway.steps">
        <lane id="38306209_0" index="0" allow="pedestrian" speed="1.39" length="4.13" shape="910.59,937.28 911.86,933.35"/>
    </edge>
    <edge id="39085064" from="467011002" to="467011004" priority="-1" type="highway.footway" shape="550.07,661.50 606.60,664.03 652.81,670.46">
        <lane id="39085064_0" index="0" allow="pedestrian" speed="8.33" length="89.01" shape="557.12,660.21 606.75,662.43 645.70,667.86"/>
    </edge>
    <edge id="4304448#1" from="cluster_26153648_34043448" to="34677652" priority="-1" type="highway.residential" shape="614.09,863.55 585.43,860.15">
        <lane id="4304448#1_0" index="0" allow="pedestrian" speed="8.33" length="15.92" width="2.00" shape="605.92,866.81 590.11,864.93"/>
        <lane id="4304448#1_1" index="1" disallow="pedestrian" speed="8.33" length="15.92" shape="606.22,864.23 590.41,862.35"/>
    </edge>
    <edge id="4314834#0" from="26155586" to="cluster_26153648_34043448" priority="-1" type="highway.tertiary" spreadType="center" shape="615.28,918.77 612.04,895.70 613.09,863.52">
        <lane id="4314834#0_0" index="0" allow="pedestrian" speed="13.89" length="44.31" width="2.00" shape="611.50,914.85 608.83,895.88 609.67,870.20"/>
        <lane id="4314834#0_1" index="1" disallow="pedestrian" speed="13.89" length="44.31" shape="614.08,914.50 611.44,895.74 612.27,870.34"/>
        <lane id="4314834#0_2" index="2" disallow="pedestrian" speed="13.89" length="44.31" shape="617.25,914.06 614.64,895.56 615.46,870.52"/>
    </edge>
    <edge id="4314834#1" from="cluster_26153648_34043448" to="296924344" priority="-1" type="highway.tertiary" spreadType="center" shape="613.09,863.53 613.80,829.58 616.58,799.31 623.58,762.87">
        <lane id="4314834#1_0" index="0" allow="pedestrian" speed="13.89" length="78.53" width="2.00" shape="610.05,855.73 610.60,829.40 613.41,798.86 617.56,777.26"/>
        <lane id="4314834#1_1" index="1" disallow="pedestrian" speed="13.89" length="78.53" shape="612.65,855.79 613.20,829.55 615.98,799.23 620.11,777.75"/>
        <lane id="4314834#1_2" index="2" disallow="pedestrian" speed="13.89" length="78.53" shape="615.85,855.86 616.40,829.73 619.16,799.67 623.25,778.35"/>
    </edge>
    <edge id="4314834#2" from="296924344" to="467011004" priority="-1" type="highway.tertiary" spreadType="center" shape="623.58,762.85 625.43,754.27 628.51,741.16 636.91,714.26 641.61,700.56 651.86,670.14">
        <lane id="4314834#2_0" index="0" allow="pedestrian" speed="13.89" length="91.31" width="2.00" shape="620.45,762.17 622.31,753.57 625.43,740.31 633.87,713.26 638.58,699.53 647.00,674.56"/>
        <lane id="4314834#2_1" index="1" disallow="pedestrian" speed="13.89" length="91.31" shape="623.00,762.72 624.85,754.14 627.94,741.00 636.34,714.07 641.05,700.36 649.46,675.39"/>
        <lane id="4314834#2_2" index="2" disallow="pedestrian" speed="13.89" length="91.31" shape="626.12,763.40 627.97,754.84 631.02,741.84 639.38,715.07 644.07,701.40 652.49,676.41"/>
    </edge>
    <edge id="4314834#3" from="467011004" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.tertiary" spreadType="center" shape="651.87,670.13 661.04,644.20">
        <lane id="4314834#3_0" index="0" allow="pedestrian" speed="13.89" length="15.42" width="2.00" shape="650.08,665.57 655.28,650.89"/>
        <lane id="4314834#3_1" index="1" disallow="pedestrian" speed="13.89" length="15.42" shape="652.54,666.44 657.68,651.89"/>
        <lane id="4314834#3_2" index="2" disallow="pedestrian" speed="13.89" length="15.42" shape="655.55,667.50 660.64,653.11"/>
    </edge>
    <edge id="44068783" from="560140373" to="560140375" priority="-1" type="highway.service" shape="385.19,635.53 380.90,759.16 419.49,766.11">
        <lane id="44068783_0" index="0" allow="delivery" speed="5.56" length="153.26" shape="386.55,642.46 382.55,757.83 419.77,764.54"/>
    </edge>
    <edge id="44419041" from="564631546" to="564631547" priority="-1" type="highway.service">
        <lane id="44419041_0" index="0" allow="delivery" speed="5.56" length="62.57" shape="641.30,960.15 699.82,938.03"/>
    </edge>
    <edge id="47328513" from="36854120" to="602783338" priority="-1" type="highway.path">
        <lane id="47328513_0" index="0" allow="pedestrian" speed="2.78" length="13.87" shape="835.35,668.01 832.17,681.51"/>
    </edge>
    <edge id="49042723#0" from="622336943" to="622336955" priority="-1" type="highway.footway" shape="334.24,449.39 326.09,437.13 332.53,430.84 341.09,430.37">
        <lane id="49042723#0_0" index="0" allow="pedestrian" speed="8.33" length="30.86" shape="332.57,449.77 324.02,436.91 331.84,429.28 336.32,429.03"/>
    </edge>
    <edge id="49042723#1" from="622336955" to="622336960" priority="-1" type="highway.footway">
        <lane id="49042723#1_0" index="0" allow="pedestrian" speed="8.33" length="15.44" shape="345.71,428.51 361.12,427.66"/>
    </edge>
    <edge id="49042724" from="277697625" to="622336943" priority="-1" type="highway.steps">
        <lane id="49042724_0" index="0" allow="pedestrian" speed="1.39" length="0.47" shape="334.20,451.32 333.81,451.05"/>
    </edge>
    <edge id="49042726#0" from="622336968" to="622336972" priority="-1" type="highway.footway">
        <lane id="49042726#0_0" index="0" allow="pedestrian" speed="8.33" length="12.89" shape="361.19,427.67 348.32,428.43"/>
    </edge>
    <edge id="49042726#1" from="622336972" to="622336980" priority="-1" type="highway.footway">
        <lane id="49042726#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="342.42,428.78 342.22,428.79"/>
    </edge>
    <edge id="49042726#2" from="622336980" to="622336990" priority="-1" type="highway.footway" shape="340.93,427.27 326.89,428.10 326.45,421.63 325.00,404.20">
        <lane id="49042726#2_0" index="0" allow="pedestrian" speed="8.33" length="29.75" shape="336.31,429.15 325.40,429.79 324.85,421.75 323.96,411.02"/>
    </edge>
    <edge id="49042727" from="622336972" to="622336999" priority="-1" type="highway.footway" shape="343.48,427.11 343.23,421.37 342.03,402.83">
        <lane id="49042727_0" index="0" allow="pedestrian" speed="8.33" length="12.79" shape="341.67,422.43 341.63,421.46 340.87,409.67"/>
    </edge>
    <edge id="49042728" from="622336980" to="622336955" priority="-1" type="highway.steps">
        <lane id="49042728_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="342.60,428.64 342.61,428.84"/>
    </edge>
    <edge id="49047248" from="cluster_270703615_622360014" to="277697630" priority="-1" type="highway.footway" shape="381.37,476.65 378.15,476.55 371.39,476.40 366.29,475.02 361.16,471.85 355.65,465.81">
        <lane id="49047248_0" index="0" allow="pedestrian" speed="8.33" length="20.92" shape="376.62,478.12 371.16,478.00 365.65,476.50 360.13,473.09 357.93,470.68"/>
    </edge>
    <edge id="49844607" from="293696007" to="633292230" priority="-1" type="highway.footway">
        <lane id="49844607_0" index="0" allow="pedestrian" speed="8.33" length="7.75" shape="854.99,838.98 852.51,846.32"/>
    </edge>
    <edge id="50005239#0" from="277697623" to="622336960" priority="-1" type="highway.service" shape="352.25,452.22 362.43,443.58 366.22,436.76 365.98,428.99">
        <lane id="50005239#0_0" index="0" allow="delivery" speed="5.56" length="17.86" shape="354.89,447.88 361.17,442.55 364.61,436.37 364.53,433.82"/>
    </edge>
    <edge id="50005239#1" from="622336960" to="622336968" priority="-1" type="highway.service">
        <lane id="50005239#1_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="364.29,427.58 364.28,427.38"/>
    </edge>
    <edge id="50005239#2" from="622336968" to="277697633" priority="-1" type="highway.service" shape="365.79,425.79 364.69,407.88 364.31,401.02">
        <lane id="50005239#2_0" index="0" allow="delivery" speed="5.56" length="13.33" shape="363.90,421.19 363.09,407.88"/>
    </edge>
    <edge id="5088373#0" from="34677711" to="34677731" priority="-1" type="highway.residential">
        <lane id="5088373#0_0" index="0" allow="pedestrian" speed="8.33" length="139.75" width="2.00" shape="525.76,350.14 394.64,398.48"/>
        <lane id="5088373#0_1" index="1" disallow="pedestrian" speed="8.33" length="139.75" shape="524.86,347.70 393.74,396.04"/>
    </edge>
    <edge id="5088373#1" from="34677731" to="277697633" priority="-1" type="highway.residential">
        <lane id="5088373#1_0" index="0" allow="pedestrian" speed="8.33" length="8.70" width="2.00" shape="377.73,403.33 369.12,404.57"/>
        <lane id="5088373#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.70" shape="377.36,400.76 368.75,402.00"/>
    </edge>
    <edge id="5088373#2" from="277697633" to="622336999" priority="-1" type="highway.residential">
        <lane id="5088373#2_0" index="0" allow="pedestrian" speed="8.33" length="12.90" width="2.00" shape="359.83,405.60 346.97,406.64"/>
        <lane id="5088373#2_1" index="1" disallow="pedestrian" speed="8.33" length="12.90" shape="359.62,403.01 346.76,404.05"/>
    </edge>
    <edge id="5088373#3" from="622336999" to="622336990" priority="-1" type="highway.residential">
        <lane id="5088373#3_0" index="0" allow="pedestrian" speed="8.33" length="7.59" width="2.00" shape="337.60,407.40 330.04,408.01"/>
        <lane id="5088373#3_1" index="1" disallow="pedestrian" speed="8.33" length="7.59" shape="337.39,404.81 329.83,405.42"/>
    </edge>
    <edge id="5088373#4" from="622336990" to="35510535" priority="-1" type="highway.residential">
        <lane id="5088373#4_0" index="0" allow="pedestrian" speed="8.33" length="12.91" width="2.00" shape="320.67,408.77 307.80,409.82"/>
        <lane id="5088373#4_1" index="1" disallow="pedestrian" speed="8.33" length="12.91" shape="320.45,406.18 307.59,407.22"/>
    </edge>
    <edge id="5229164#0" from="34814874" to="34814866" priority="-1" type="highway.residential" shape="803.16,290.88 837.74,311.95 979.73,400.06">
        <lane id="5229164#0_0" index="0" allow="pedestrian" speed="8.33" length="199.01" width="2.00" shape="805.35,287.29 839.94,308.37 974.62,391.95"/>
        <lane id="5229164#0_1" index="1" disallow="pedestrian" speed="8.33" length="199.01" shape="803.99,289.51 838.58,310.59 973.25,394.16"/>
    </edge>
    <edge id="5229164#1" from="34814866" to="27557122" priority="-1" type="highway.residential" shape="979.73,400.06 1033.98,433.60 1153.07,507.26 1184.74,526.90 1253.76,569.19 1266.64,577.07 1321.22,610.52 1455.13,690.58 1506.54,715.46 1593.78,748.25">
        <lane id="5229164#1_0" index="0" allow="pedestrian" speed="8.33" length="699.18" width="2.00" shape="988.51,400.55 1036.19,430.03 1155.28,503.69 1186.94,523.32 1255.95,565.61 1268.83,573.49 1323.40,606.93 1457.13,686.88 1508.20,711.60 1595.26,744.32"/>
        <lane id="5229164#1_1" index="1" disallow="pedestrian" speed="8.33" length="699.18" shape="987.14,402.76 1034.82,432.24 1153.91,505.90 1185.58,525.54 1254.60,567.83 1267.48,575.71 1322.05,609.15 1455.89,689.17 1507.17,713.99 1594.34,746.75"/>
    </edge>
    <edge id="5237595" from="28142772" to="36854116" priority="-1" type="highway.residential">
        <lane id="5237595_0" index="0" allow="pedestrian" speed="8.33" length="187.68" width="2.00" shape="721.35,533.92 898.37,596.26"/>
        <lane id="5237595_1" index="1" disallow="pedestrian" speed="8.33" length="187.68" shape="720.49,536.38 897.51,598.71"/>
    </edge>
    <edge id="5237597" from="36854115" to="36854120" priority="-1" type="highway.service">
        <lane id="5237597_0" index="0" allow="delivery" speed="5.56" length="36.54" shape="872.41,677.19 837.36,666.84"/>
    </edge>
    <edge id="52572950#0" from="293696356" to="667901706" priority="-1" type="highway.path" shape="942.65,938.60 940.85,936.73 935.29,933.31 934.08,925.48">
        <lane id="52572950#0_0" index="0" allow="pedestrian" speed="2.78" length="0.68" shape="939.03,937.49 938.45,937.13"/>
    </edge>
    <edge id="52572950#1" from="667901706" to="667901708" priority="-1" type="highway.path" shape="934.08,925.48 933.26,923.96 929.34,920.51">
        <lane id="52572950#1_0" index="0" allow="pedestrian" speed="2.78" length="0.20" shape="931.97,924.95 931.82,924.82"/>
    </edge>
    <edge id="52572951#0" from="667901709" to="667901703" priority="-1" type="highway.footway" shape="914.71,992.68 919.42,980.64 924.72,963.77 924.94,962.46">
        <lane id="52572951#0_0" index="0" allow="pedestrian" speed="8.33" length="19.69" shape="915.69,985.80 917.91,980.11 921.98,967.15"/>
    </edge>
    <edge id="52572951#1" from="667901703" to="667901706" priority="-1" type="highway.footway" shape="924.94,962.46 926.50,958.20 930.44,944.54 932.53,932.17 932.28,929.65 934.08,925.48">
        <lane id="52572951#1_0" index="0" allow="pedestrian" speed="8.33" length="21.62" shape="925.08,957.34 928.88,944.18 930.20,936.37"/>
    </edge>
    <edge id="5563258#0" from="34677731" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="382.85,398.35 387.11,417.04 384.82,423.05 382.26,461.50">
        <lane id="5563258#0_0" index="0" allow="pedestrian" speed="8.33" length="53.24" shape="385.84,404.29 388.78,417.16 386.40,423.40 384.18,456.68"/>
    </edge>
    <edge id="5563258#2" from="cluster_270703615_622360014" to="634580663" priority="-1" type="highway.footway" shape="381.37,476.65 381.31,508.05">
        <lane id="5563258#2_0" index="0" allow="pedestrian" speed="8.33" length="23.55" shape="382.96,481.26 382.92,504.81"/>
    </edge>
    <edge id="5724307" from="43242043" to="cluster_339975567_43242046" priority="-1" type="highway.residential" shape="737.34,463.36 744.14,465.54 929.03,529.38">
        <lane id="5724307_0" index="0" allow="pedestrian" speed="8.33" length="188.04" width="2.00" shape="745.74,461.65 923.51,523.03"/>
        <lane id="5724307_1" index="1" disallow="pedestrian" speed="8.33" length="188.04" shape="744.94,464.12 922.66,525.49"/>
    </edge>
    <edge id="5724308#0" from="43242031" to="278878848" priority="-1" type="highway.residential">
        <lane id="5724308#0_0" index="0" allow="pedestrian" speed="8.33" length="73.66" width="2.00" shape="548.13,394.82 617.93,418.35"/>
        <lane id="5724308#0_1" index="1" disallow="pedestrian" speed="8.33" length="73.66" shape="547.30,397.29 617.10,420.81"/>
    </edge>
    <edge id="5724308#1" from="278878848" to="70936994" priority="-1" type="highway.residential">
        <lane id="5724308#1_0" index="0" allow="pedestrian" speed="8.33" length="46.81" width="2.00" shape="626.83,421.36 671.16,436.41"/>
        <lane id="5724308#1_1" index="1" disallow="pedestrian" speed="8.33" length="46.81" shape="626.00,423.82 670.32,438.87"/>
    </edge>
    <edge id="5724308#2" from="70936994" to="43242035" priority="-1" type="highway.residential">
        <lane id="5724308#2_0" index="0" allow="pedestrian" speed="8.33" length="45.82" width="2.00" shape="680.00,439.48 723.24,454.63"/>
        <lane id="5724308#2_1" index="1" disallow="pedestrian" speed="8.33" length="45.82" shape="679.14,441.93 722.38,457.09"/>
    </edge>
    <edge id="58149866#0" from="445067630" to="721437426" priority="-1" type="highway.path" shape="172.06,892.73 222.22,889.10 267.44,892.82">
        <lane id="58149866#0_0" index="0" allow="pedestrian" speed="2.78" length="93.88" shape="171.94,891.13 222.23,887.50 265.55,891.06"/>
    </edge>
    <edge id="58149866#1" from="721437426" to="765703090" priority="-1" type="highway.path" shape="267.44,892.82 318.03,914.75 379.59,930.04 414.53,933.99 492.14,955.35 513.42,966.58 546.88,998.44">
        <lane id="58149866#1_0" index="0" allow="pedestrian" speed="2.78" length="290.82" shape="278.34,895.80 318.54,913.23 379.87,928.46 414.83,932.41 492.73,953.85 514.36,965.27 545.77,995.18"/>
    </edge>
    <edge id="61284120" from="48999923" to="765703076" priority="-1" type="railway.rail" spreadType="center" shape="386.72,955.40 394.77,957.72 402.98,959.90 415.95,962.73 424.86,964.99 432.90,967.29 440.21,969.65 449.23,973.00 462.73,978.75 476.25,985.47 483.95,989.88 491.65,994.58 502.97,1002.35 513.61,1010.35 525.49,1020.39 533.82,1028.63 542.22,1037.29 548.59,1044.73 554.64,1052.51 559.51,1059.13 564.79,1067.09 570.57,1076.59 577.38,1089.23 588.51,1112.94 607.74,1154.40 652.56,1250.56 666.88,1282.03 681.26,1312.83 687.14,1324.80 692.14,1334.01 699.30,1346.40 705.82,1357.03 714.32,1370.62 720.21,1380.52 731.91,1399.58">
        <lane id="61284120_0" index="0" allow="rail_electric" speed="83.33" length="586.05" shape="388.11,955.80 394.77,957.72 402.98,959.90 415.95,962.73 424.86,964.99 432.90,967.29 440.21,969.65 449.23,973.00 462.73,978.75 476.25,985.47 483.95,989.88 491.65,994.58 502.97,1002.35 513.61,1010.35 525.49,1020.39 533.82,1028.63 542.22,1037.29 548.59,1044.73 554.64,1052.51 559.51,1059.13 564.79,1067.09 570.57,1076.59 577.38,1089.23 588.51,1112.94 607.74,1154.40 652.56,1250.56 666.88,1282.03 681.26,1312.83 687.14,1324.80 692.14,1334.01 699.30,1346.40 705.82,1357.03 714.32,1370.62 720.21,1380.52 731.12,1398.29"/>
    </edge>
    <edge id="61284122" from="765703090" to="721437426" priority="-1" type="highway.path" shape="546.88,998.44 560.64,985.30 555.35,929.73 539.59,926.31 524.40,925.10 512.07,929.25 497.44,926.89 492.02,915.18 447.78,908.66 415.12,903.72 385.60,903.53 355.32,900.70 318.30,893.45 287.63,888.11 267.44,892.82">
        <lane id="61284122_0" index="0" allow="pedestrian" speed="2.78" length="355.37" shape="547.98,995.18 558.97,984.68 553.87,931.05 539.36,927.90 524.60,926.72 512.21,930.89 496.35,928.33 490.93,916.64 447.54,910.24 414.99,905.32 385.52,905.13 355.09,902.29 318.01,895.02 287.68,889.74 278.70,891.84"/>
    </edge>
    <edge id="61734682#0" from="769233907" to="26153672" priority="-1" type="highway.secondary" spreadType="center" shape="1391.60,896.47 1363.22,893.77 1334.75,889.45">
        <lane id="61734682#0_0" index="0" allow="pedestrian" speed="13.89" length="57.32" width="2.00" shape="1391.29,899.65 1362.83,896.95 1334.27,892.61"/>
        <lane id="61734682#0_1" index="1" disallow="pedestrian" speed="13.89" length="57.32" shape="1391.54,897.06 1363.14,894.37 1334.66,890.04"/>
        <lane id="61734682#0_2" index="2" disallow="pedestrian" speed="13.89" length="57.32" shape="1391.84,893.88 1363.54,891.19 1335.14,886.88"/>
    </edge>
    <edge id="61734682#1" from="26153672" to="cluster_269964112_269964114" priority="-1" type="highway.secondary" spreadType="center" shape="1334.69,889.44 1290.17,880.05 1268.25,874.65 1247.36,868.87 1216.85,859.65 1187.38,849.06 1131.16,826.78 1106.76,816.79 1096.20,812.54 1078.16,805.12 1023.19,783.01 865.66,719.53">
        <lane id="61734682#1_0" index="0" allow="pedestrian" speed="13.89" length="492.32" width="2.00" shape="1334.03,892.57 1289.45,883.17 1267.44,877.74 1246.47,871.94 1215.84,862.69 1186.25,852.05 1129.96,829.75 1105.56,819.75 1095.00,815.50 1076.96,808.08 1021.99,785.98 871.37,725.28"/>
        <lane id="61734682#1_1" index="1" disallow="pedestrian" speed="13.89" length="492.32" shape="1334.57,890.03 1290.03,880.63 1268.10,875.23 1247.20,869.45 1216.66,860.22 1187.16,849.62 1130.93,827.33 1106.54,817.34 1095.98,813.09 1077.94,805.67 1022.96,783.56 872.40,722.89"/>
        <lane id="61734682#1_2" index="2" disallow="pedestrian" speed="13.89" length="492.32" shape="1335.23,886.89 1290.75,877.51 1268.90,872.13 1248.08,866.37 1217.66,857.18 1188.30,846.62 1132.13,824.37 1107.74,814.38 1097.18,810.13 1079.14,802.71 1024.16,780.60 873.65,719.95"/>
    </edge>
    <edge id="61734682#2" from="cluster_269964112_269964114" to="440696683" priority="-1" type="highway.secondary" spreadType="center" shape="865.65,719.53 829.59,704.91">
        <lane id="61734682#2_0" index="0" allow="pedestrian" speed="13.89" length="25.10" width="2.00" shape="856.53,719.28 833.27,709.85"/>
        <lane id="61734682#2_1" index="1" disallow="pedestrian" speed="13.89" length="25.10" shape="857.51,716.87 834.25,707.44"/>
        <lane id="61734682#2_2" index="2" disallow="pedestrian" speed="13.89" length="25.10" shape="858.71,713.91 835.45,704.47"/>
    </edge>
    <edge id="61734682#3" from="440696683" to="1778997188" priority="-1" type="highway.secondary" spreadType="center" shape="829.61,704.91 792.26,690.41 752.57,675.67">
        <lane id="61734682#3_0" index="0" allow="pedestrian" speed="13.89" length="78.00" width="2.00" shape="824.49,706.36 791.13,693.41 751.60,678.72"/>
        <lane id="61734682#3_1" index="1" disallow="pedestrian" speed="13.89" length="78.00" shape="825.43,703.93 792.05,690.98 752.51,676.28"/>
        <lane id="61734682#3_2" index="2" disallow="pedestrian" speed="13.89" length="78.00" shape="826.59,700.95 793.19,687.98 753.62,673.28"/>
    </edge>
    <edge id="64797654#0" from="28201776" to="1713349266" priority="-1" type="railway.tram" spreadType="center" shape="661.26,258.89 741.93,317.21 761.15,331.10">
        <lane id="64797654#0_0" index="0" allow="rail_urban" speed="27.78" length="123.26" shape="662.20,257.59 742.87,315.91 762.09,329.80"/>
        <lane id="64797654#0_1" index="1" allow="rail_urban" speed="27.78" length="123.26" shape="660.32,260.19 740.99,318.51 760.21,332.40"/>
    </edge>
    <edge id="64797654#1" from="1713349266" to="26193288" priority="-1" type="railway.tram" spreadType="center" shape="761.15,331.10 767.46,335.66 770.90,338.15">
        <lane id="64797654#1_0" index="0" allow="rail_urban" speed="27.78" length="6.07" shape="762.09,329.80 767.00,333.36"/>
        <lane id="64797654#1_1" index="1" allow="rail_urban" speed="27.78" length="6.07" shape="760.21,332.40 765.13,335.95"/>
    </edge>
    <edge id="64797654#10" from="266777507" to="36745051" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#10_0" index="0" allow="rail_urban" speed="27.78" length="2.13" shape="1137.13,608.26 1138.92,609.43"/>
        <lane id="64797654#10_1" index="1" allow="rail_urban" speed="27.78" length="2.13" shape="1135.39,610.95 1137.18,612.11"/>
    </edge>
    <edge id="64797654#11" from="36745051" to="27557121" priority="-1" type="railway.tram" spreadType="center" shape="1139.30,611.58 1176.35,636.54 1225.13,665.73 1270.83,688.82 1274.21,690.68 1324.83,715.78 1361.88,730.99 1421.00,754.30 1485.54,777.72 1574.03,812.05">
        <lane id="64797654#11_0" index="0" allow="rail_urban" speed="27.78" length="478.76" shape="1141.43,611.09 1177.21,635.19 1225.90,664.33 1271.58,687.40 1274.95,689.26 1325.49,714.32 1362.48,729.51 1421.57,752.80 1486.10,776.22 1574.61,810.56"/>
        <lane id="64797654#11_1" index="1" allow="rail_urban" speed="27.78" length="478.76" shape="1139.64,613.74 1175.49,637.89 1224.36,667.13 1270.08,690.24 1273.47,692.10 1324.17,717.24 1361.28,732.47 1420.43,755.80 1484.98,779.22 1573.45,813.54"/>
    </edge>
    <edge id="64797654#2" from="26193288" to="27557127" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#2_0" index="0" allow="rail_urban" speed="27.78" length="3.62" shape="776.53,340.19 779.48,342.30"/>
        <lane id="64797654#2_1" index="1" allow="rail_urban" speed="27.78" length="3.62" shape="774.67,342.80 777.63,344.90"/>
    </edge>
    <edge id="64797654#3" from="27557127" to="378917495" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#3_0" index="0" allow="rail_urban" speed="27.78" length="14.39" shape="789.84,349.72 801.52,358.11"/>
        <lane id="64797654#3_1" index="1" allow="rail_urban" speed="27.78" length="14.39" shape="787.97,352.32 799.66,360.71"/>
    </edge>
    <edge id="64797654#4" from="378917495" to="59824154" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#4_0" index="0" allow="rail_urban" speed="27.78" length="15.75" shape="803.85,359.89 816.09,369.80"/>
        <lane id="64797654#4_1" index="1" allow="rail_urban" speed="27.78" length="15.75" shape="801.83,362.38 814.08,372.29"/>
    </edge>
    <edge id="64797654#5" from="59824154" to="1771199559" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#5_0" index="0" allow="rail_urban" speed="27.78" length="147.73" shape="818.42,371.69 933.13,464.78"/>
        <lane id="64797654#5_1" index="1" allow="rail_urban" speed="27.78" length="147.73" shape="816.41,374.18 931.12,467.26"/>
    </edge>
    <edge id="64797654#6" from="1771199559" to="269964113" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#6_0" index="0" allow="rail_urban" speed="27.78" length="3.16" shape="944.16,474.03 946.54,476.12"/>
        <lane id="64797654#6_1" index="1" allow="rail_urban" speed="27.78" length="3.16" shape="942.05,476.44 944.43,478.52"/>
    </edge>
    <edge id="64797654#7" from="269964113" to="480440288" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#7_0" index="0" allow="rail_urban" speed="27.78" length="50.11" shape="957.67,485.11 997.46,515.57"/>
        <lane id="64797654#7_1" index="1" allow="rail_urban" speed="27.78" length="50.11" shape="955.72,487.65 995.51,518.11"/>
    </edge>
    <edge id="64797654#8" from="480440288" to="59824195" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#8_0" index="0" allow="rail_urban" speed="27.78" length="30.68" shape="999.82,517.35 1024.52,535.55"/>
        <lane id="64797654#8_1" index="1" allow="rail_urban" speed="27.78" length="30.68" shape="997.92,519.92 1022.62,538.13"/>
    </edge>
    <edge id="64797654#9" from="59824195" to="266777507" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#9_0" index="0" allow="rail_urban" speed="27.78" length="128.34" shape="1026.75,537.09 1134.61,606.63"/>
        <lane id="64797654#9_1" index="1" allow="rail_urban" speed="27.78" length="128.34" shape="1025.01,539.77 1132.87,609.32"/>
    </edge>
    <edge id="66654719#0" from="806386164" to="853135513" priority="-1" type="highway.footway">
        <lane id="66654719#0_0" index="0" allow="pedestrian" speed="8.33" length="1.05" shape="341.31,527.25 341.34,528.30"/>
    </edge>
    <edge id="66654719#1" from="853135513" to="513585702" priority="-1" type="highway.footway" shape="339.86,532.42 340.35,548.22 309.18,549.17 271.84,550.32 249.78,553.38">
        <lane id="66654719#1_0" index="0" allow="pedestrian" speed="8.33" length="104.16" shape="341.63,537.86 342.00,549.77 309.23,550.77 271.97,551.92 250.00,554.96"/>
    </edge>
    <edge id="71763552" from="853135507" to="853135516" priority="-1" type="highway.footway">
        <lane id="71763552_0" index="0" allow="pedestrian" speed="8.33" length="14.81" shape="344.57,531.63 359.34,530.56"/>
    </edge>
    <edge id="71763553" from="853135513" to="853135507" priority="-1" type="highway.footway">
        <lane id="71763553_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="344.76,531.72 344.95,531.76"/>
    </edge>
    <edge id="7745711#0" from="26154200" to="62004677" priority="-1" type="highway.residential" spreadType="center" shape="703.41,532.50 692.92,529.82 657.36,525.19">
        <lane id="7745711#0_0" index="0" allow="pedestrian" speed="8.33" length="31.84" width="2.00" shape="695.67,532.18 692.62,531.40 664.33,527.71"/>
        <lane id="7745711#0_1" index="1" disallow="pedestrian" speed="8.33" length="31.84" shape="696.31,529.66 693.11,528.84 664.66,525.13"/>
    </edge>
    <edge id="7745711#1" from="62004677" to="264778811" priority="-1" type="highway.residential" spreadType="center" shape="657.43,525.20 585.73,520.86">
        <lane id="7745711#1_0" index="0" allow="pedestrian" speed="8.33" length="62.16" width="2.00" shape="652.37,526.49 590.32,522.74"/>
        <lane id="7745711#1_1" index="1" disallow="pedestrian" speed="8.33" length="62.16" shape="652.53,523.90 590.48,520.14"/>
    </edge>
    <edge id="7745711#2" from="264778811" to="276419026" priority="-1" type="highway.residential" spreadType="center" shape="585.77,520.86 545.82,520.02">
        <lane id="7745711#2_0" index="0" allow="pedestrian" speed="8.33" length="27.91" width="2.00" shape="581.10,522.36 553.19,521.78"/>
        <lane id="7745711#2_1" index="1" disallow="pedestrian" speed="8.33" length="27.91" shape="581.15,519.76 553.25,519.18"/>
    </edge>
    <edge id="7745716#0" from="35651461" to="634580664" priority="-1" type="highway.residential" spreadType="center" shape="544.80,504.28 520.04,504.65">
        <lane id="7745716#0_0" index="0" allow="pedestrian" speed="8.33" length="13.33" width="2.00" shape="537.74,505.99 524.41,506.18"/>
        <lane id="7745716#0_1" index="1" disallow="pedestrian" speed="8.33" length="13.33" shape="537.70,503.39 524.37,503.59"/>
    </edge>
    <edge id="7745716#1" from="634580664" to="270703437" priority="-1" type="highway.residential" spreadType="center" shape="520.06,504.65 486.88,505.59 445.94,506.75">
        <lane id="7745716#1_0" index="0" allow="pedestrian" speed="8.33" length="64.42" width="2.00" shape="514.96,506.39 486.92,507.19 450.56,508.22"/>
        <lane id="7745716#1_1" index="1" disallow="pedestrian" speed="8.33" length="64.42" shape="514.88,503.80 486.85,504.59 450.49,505.62"/>
    </edge>
    <edge id="7745716#2" from="270703437" to="270703391" priority="-1" type="highway.residential" spreadType="center" shape="445.92,506.75 432.89,506.94">
        <lane id="7745716#2_0" index="0" allow="pedestrian" speed="8.33" length="3.56" width="2.00" shape="441.08,508.42 437.52,508.47"/>
        <lane id="7745716#2_1" index="1" disallow="pedestrian" speed="8.33" length="3.56" shape="441.04,505.82 437.48,505.87"/>
    </edge>
    <edge id="7745716#3" from="270703391" to="634580663" priority="-1" type="highway.residential" spreadType="center" shape="432.92,506.94 381.35,509.05">
        <lane id="7745716#3_0" index="0" allow="pedestrian" speed="8.33" length="42.08" width="2.00" shape="428.23,508.73 386.18,510.45"/>
        <lane id="7745716#3_1" index="1" disallow="pedestrian" speed="8.33" length="42.08" shape="428.12,506.13 386.08,507.85"/>
    </edge>
    <edge id="7745716#4" from="634580663" to="296893556" priority="-1" type="highway.residential" spreadType="center" shape="381.33,509.05 376.57,509.14">
        <lane id="7745716#4_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="379.62,510.68 379.42,510.69"/>
        <lane id="7745716#4_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" shape="379.57,508.08 379.37,508.09"/>
    </edge>
    <edge id="7745716#5" from="296893556" to="289047648" priority="-1" type="highway.residential" spreadType="center" shape="376.56,509.14 359.75,509.29">
        <lane id="7745716#5_0" index="0" allow="pedestrian" speed="8.33" length="7.03" width="2.00" shape="372.73,510.77 365.70,510.84"/>
        <lane id="7745716#5_1" index="1" disallow="pedestrian" speed="8.33" length="7.03" shape="372.70,508.17 365.67,508.24"/>
    </edge>
    <edge id="7745716#6" from="289047648" to="59612368" priority="-1" type="highway.residential" spreadType="center" shape="359.78,509.29 307.18,511.17 302.78,511.06 281.88,511.99 240.77,513.15 194.34,514.08">
        <lane id="7745716#6_0" index="0" allow="pedestrian" speed="8.33" length="161.69" width="2.00" shape="356.00,511.03 307.18,512.77 302.80,512.66 281.93,513.59 240.81,514.75 194.37,515.68"/>
        <lane id="7745716#6_1" index="1" disallow="pedestrian" speed="8.33" length="161.69" shape="355.91,508.43 307.17,510.17 302.77,510.06 281.84,510.99 240.75,512.15 194.32,513.08"/>
    </edge>
    <edge id="7782975#0" from="26189946" to="293696357" priority="-1" type="highway.residential" shape="1156.05,1079.29 1023.57,1035.41 978.17,1018.85 923.98,996.09">
        <lane id="7782975#0_0" index="0" allow="pedestrian" speed="8.33" length="242.46" width="2.00" shape="1154.73,1083.28 1022.19,1039.38 976.64,1022.76 926.44,1001.68"/>
        <lane id="7782975#0_1" index="1" disallow="pedestrian" speed="8.33" length="242.46" shape="1155.55,1080.81 1023.04,1036.92 977.59,1020.34 927.44,999.28"/>
    </edge>
    <edge id="7782975#1" from="293696357" to="667901709" priority="-1" type="highway.residential">
        <lane id="7782975#1_0" index="0" allow="pedestrian" speed="8.33" length="0.33" width="2.00" shape="918.08,998.39 917.77,998.28"/>
        <lane id="7782975#1_1" index="1" disallow="pedestrian" speed="8.33" length="0.33" shape="918.98,995.95 918.67,995.84"/>
    </edge>
    <edge id="7782975#2" from="667901709" to="269964106" priority="-1" type="highway.residential" shape="914.71,992.68 796.17,953.16 787.33,952.59">
        <lane id="7782975#2_0" index="0" allow="pedestrian" speed="8.33" length="119.75" width="2.00" shape="909.17,995.26 795.89,957.49"/>
        <lane id="7782975#2_1" index="1" disallow="pedestrian" speed="8.33" length="119.75" shape="909.99,992.79 796.07,954.81"/>
    </edge>
    <edge id="7782975#3" from="269964106" to="26189950" priority="-1" type="highway.residential" shape="787.33,952.59 777.83,951.73 768.89,951.39 760.19,952.68 754.24,953.73">
        <lane id="7782975#3_0" index="0" allow="pedestrian" speed="8.33" length="21.73" width="2.00" shape="778.60,956.02 777.56,955.92 769.12,955.60 760.86,956.83 757.38,957.44"/>
        <lane id="7782975#3_1" index="1" disallow="pedestrian" speed="8.33" length="21.73" shape="778.84,953.43 777.73,953.33 768.98,952.99 760.45,954.26 756.93,954.88"/>
    </edge>
    <edge id="7782975#4" from="26189950" to="53251264" priority="-1" type="highway.residential" shape="754.24,953.73 747.06,955.54 740.22,958.18 648.59,997.37">
        <lane id="7782975#4_0" index="0" allow="pedestrian" speed="8.33" length="101.41" width="2.00" shape="748.33,959.55 741.80,962.07 655.18,999.12"/>
        <lane id="7782975#4_1" index="1" disallow="pedestrian" speed="8.33" length="101.41" shape="747.69,957.03 747.55,957.07 740.82,959.66 654.15,996.73"/>
    </edge>
    <edge id="8013387" from="34677731" to="34677738" priority="-1" type="highway.residential">
        <lane id="8013387_0" index="0" allow="pedestrian" speed="8.33" length="58.18" width="2.00" shape="380.59,386.78 390.51,329.45"/>
        <lane id="8013387_1" index="1" disallow="pedestrian" speed="8.33" length="58.18" shape="383.15,387.22 393.07,329.90"/>
    </edge>
    <edge id="8034799#0" from="34677652" to="1476473564" priority="-1" type="highway.residential">
        <lane id="8034799#0_0" index="0" allow="pedestrian" speed="8.33" length="16.77" width="2.00" shape="577.92,851.75 572.21,835.98"/>
        <lane id="8034799#0_1" index="1" disallow="pedestrian" speed="8.33" length="16.77" shape="580.36,850.86 574.65,835.09"/>
    </edge>
    <edge id="8034799#1" from="1476473564" to="1476473559" priority="-1" type="highway.residential">
        <lane id="8034799#1_0" index="0" allow="pedestrian" speed="8.33" length="8.76" width="2.00" shape="568.85,826.78 565.80,818.57"/>
        <lane id="8034799#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.76" shape="571.29,825.88 568.24,817.67"/>
    </edge>
    <edge id="8034799#2" from="1476473559" to="1835408176" priority="-1" type="highway.residential">
        <lane id="8034799#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="562.51,809.35 562.45,809.16"/>
        <lane id="8034799#2_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" shape="564.99,808.56 564.92,808.37"/>
    </edge>
    <edge id="8034799#3" from="1835408176" to="34677659" priority="-1" type="highway.residential">
        <lane id="8034799#3_0" index="0" allow="pedestrian" speed="8.33" length="25.78" width="2.00" shape="559.69,800.45 551.90,775.88"/>
        <lane id="8034799#3_1" index="1" disallow="pedestrian" speed="8.33" length="25.78" shape="562.16,799.67 554.38,775.10"/>
    </edge>
    <edge id="8034799#4" from="34677659" to="1367507447" priority="-1" type="highway.residential">
        <lane id="8034799#4_0" index="0" allow="pedestrian" speed="8.33" length="84.87" width="2.00" shape="550.03,766.87 546.68,682.07"/>
        <lane id="8034799#4_1" index="1" disallow="pedestrian" speed="8.33" length="84.87" shape="552.62,766.77 549.28,681.97"/>
    </edge>
    <edge id="8034799#5" from="1367507447" to="467011002" priority="-1" type="highway.residential">
        <lane id="8034799#5_0" index="0" allow="pedestrian" speed="8.33" length="5.87" width="2.00" shape="546.31,672.68 546.08,666.81"/>
        <lane id="8034799#5_1" index="1" disallow="pedestrian" speed="8.33" length="5.87" shape="548.91,672.57 548.67,666.71"/>
    </edge>
    <edge id="8034799#6" from="467011002" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="550.07,661.50 549.09,632.18">
        <lane id="8034799#6_0" index="0" allow="pedestrian" speed="8.33" length="17.46" width="2.00" shape="545.73,657.34 545.15,639.89"/>
        <lane id="8034799#6_1" index="1" disallow="pedestrian" speed="8.33" length="17.46" shape="548.33,657.25 547.74,639.80"/>
    </edge>
    <edge id="9363503#0" from="70936994" to="1356130740" priority="-1" type="highway.residential" spreadType="center" shape="673.48,441.48 664.58,490.63">
        <lane id="9363503#0_0" index="0" allow="pedestrian" speed="8.33" length="37.52" width="2.00" shape="673.66,449.48 666.98,486.39"/>
        <lane id="9363503#0_1" index="1" disallow="pedestrian" speed="8.33" length="37.52" shape="671.10,449.01 664.42,485.93"/>
    </edge>
    <edge id="9363503#1" from="1356130740" to="62004677" priority="-1" type="highway.residential" spreadType="center" shape="664.58,490.63 658.47,524.38">
        <lane id="9363503#1_0" index="0" allow="pedestrian" speed="8.33" length="24.14" width="2.00" shape="665.30,495.66 661.00,519.42"/>
        <lane id="9363503#1_1" index="1" disallow="pedestrian" speed="8.33" length="24.14" shape="662.74,495.20 658.44,518.95"/>
    </edge>

    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="0" offset="0">
        <phase duration="4"  state="rrryyuuuuurrryyuuuuu"/>
        <phase duration="2"  state="rrrrruuuuurrrrruuuuu"/>
        <phase duration="1000" state="rrrrrGGGggrrrrrGGGgg"/>
    </tlLogic>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="1" offset="0">
        <phase duration="4"  state="rrrrryyyuurrrrryyyuu"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="1000" state="rrrrrrrrGGrrrrrrrrGG"/>
    </tlLogic>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="2" offset="0">
        <phase duration="4"  state="uuuuurrryyuuuuurrryy"/>
        <phase duration="2"  state="uuuuurrrrruuuuurrrrr"/>
        <phase duration="1000" state="GGGggrrrrrGGGggrrrrr"/>
    </tlLogic>
    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="3" offset="0">
        <phase duration="4"  state="yyyuurrrrryyyuurrrrr"/>
        <phase duration="2"  state="rrruurrrrrrrruurrrrr"/>
        <phase duration="1000" state="rrrGGrrrrrrrrGGrrrrr"/>
    </tlLogic>

    <junction id="1192507866" type="priority" x="524.78" y="788.12" incLanes="26384298_0 -103268088#0_0" intLanes=":1192507866_0_0 :1192507866_4_0 :1192507866_2_0 :1192507866_5_0" shape="527.90,788.88 521.86,786.78 521.57,787.96">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="1356130726" type="priority" x="653.35" y="489.29" incLanes="121068765_0" intLanes=":1356130726_0_0" shape="653.35,489.29 652.98,492.47 653.35,489.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130728" type="priority" x="588.42" y="622.10" incLanes="-121068764_0 23209601#3_0 23209601#3_1 23209601#3_2" intLanes=":1356130728_0_0 :1356130728_1_0 :1356130728_2_0 :1356130728_3_0 :1356130728_3_1" shape="592.64,625.61 593.23,617.23 591.77,615.47 585.38,615.33 583.84,616.79 583.64,625.19">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="1356130740" type="priority" x="663.60" y="490.45" incLanes="9363503#0_0 9363503#0_1 -121068765_0" intLanes=":1356130740_0_0 :1356130740_1_0 :1356130740_2_0 :1356130740_3_0" shape="667.96,486.57 662.84,485.65 660.63,486.91 659.94,493.27 661.17,494.91 666.28,495.84">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="1356130749" type="priority" x="592.31" y="579.49" incLanes="121068764_0" intLanes=":1356130749_0_0" shape="592.31,579.49 589.11,579.33 592.31,579.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130757" type="priority" x="547.48" y="567.02" incLanes="-25363135#2_0 -25363135#2_1 25363135#1_0 25363135#1_1 -121068757_0" intLanes=":1356130757_0_0 :1356130757_1_0 :1356130757_9_0 :1356130757_3_0 :1356130757_10_0 :1356130757_11_0 :1356130757_6_0 :1356130757_7_0 :1356130757_8_0" shape="542.40,571.96 552.79,571.70 552.52,562.20 542.12,562.56 540.57,564.13 540.86,570.52">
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
    <junction id="1356130762" type="priority" x="529.40" y="567.93" incLanes="121068757_0" intLanes=":1356130762_0_0" shape="529.40,567.93 529.59,571.12 529.40,567.93">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130767" type="priority" x="651.23" y="562.23" incLanes="-121068763_0" intLanes=":1356130767_0_0" shape="651.23,562.23 650.27,565.28 651.23,562.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130769" type="priority" x="688.47" y="573.89" incLanes="121068763_0 29136063#0_0 29136063#0_1 29136063#0_2" intLanes=":1356130769_0_0 :1356130769_1_0 :1356130769_2_0 :1356130769_3_0 :1356130769_3_1" shape="692.99,570.71 685.07,567.90 682.88,568.79 680.97,574.89 681.88,576.75 689.77,579.64">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="1356135510" type="priority" x="483.92" y="787.73" incLanes="121069898#1_0" intLanes=":1356135510_0_0" shape="483.92,787.73 480.77,787.17 483.92,787.73">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356135514" type="priority" x="490.38" y="845.88" incLanes="206498911#2_0 206498911#2_1 -121069900_0 -206498911#3_0 -206498911#3_1" intLanes=":1356135514_0_0 :1356135514_9_0 :1356135514_10_0 :1356135514_3_0 :1356135514_4_0 :1356135514_5_0 :1356135514_6_0 :1356135514_7_0 :1356135514_11_0" shape="494.30,851.78 495.96,841.51 494.75,839.80 488.45,838.65 486.67,840.01 485.02,850.28">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1356135515" type="right_before_left" x="518.02" y="834.33" incLanes="103268088#0_0 -121069898#0_0 -103268088#1_0" intLanes=":1356135515_0_0 :1356135515_1_0 :1356135515_2_0 :1356135515_3_0 :1356135515_4_0 :1356135515_5_0 :1356135515_6_0 :1356135515_7_0 :1356135515_8_0" shape="521.86,830.16 515.53,829.23 513.80,830.50 512.91,836.84 514.17,838.53 520.51,839.45">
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
    <junction id="1356135516" type="priority" x="493.30" y="830.83" incLanes="121069898#0_0 -121069898#1_0 121069900_0" intLanes=":1356135516_0_0 :1356135516_1_0 :1356135516_2_0 :1356135516_3_0 :1356135516_4_0" shape="497.32,834.63 498.22,828.29 488.89,826.98 488.00,833.31 489.19,834.99 495.46,836.27">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="1367507446" type="priority" x="588.30" y="675.77" incLanes="122351619_0" intLanes=":1367507446_0_0" shape="588.30,675.77 588.18,672.57 588.30,675.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1367507447" type="priority" x="550.69" y="677.20" incLanes="8034799#4_0 8034799#4_1 -122351619_0 -8034799#5_0 -8034799#5_1" intLanes=":1367507447_0_0 :1367507447_9_0 :1367507447_10_0 :1367507447_3_0 :1367507447_4_0 :1367507447_5_0 :1367507447_6_0 :1367507447_7_0 :1367507447_11_0" shape="545.68,682.11 556.07,681.70 557.51,680.14 557.27,673.75 555.70,672.31 545.31,672.72">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1424270250" type="priority" x="794.43" y="932.55" incLanes="-38167738#1_0 -38167738#1_1 129013950_0 38167738#0_0 38167738#0_1" intLanes=":1424270250_0_0 :1424270250_9_0 :1424270250_10_0 :1424270250_3_0 :1424270250_4_0 :1424270250_5_0 :1424270250_6_0 :1424270250_7_0 :1424270250_11_0" shape="800.80,929.83 790.93,926.57 788.82,927.49 786.95,933.61 787.88,935.46 797.68,938.94">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1424270251" type="priority" x="723.67" y="910.95" incLanes="26562389#1_0 -129013950_0 -26562389#2_0" intLanes=":1424270251_0_0 :1424270251_1_0 :1424270251_2_0 :1424270251_3_0 :1424270251_4_0" shape="726.99,921.51 732.28,917.91 732.87,917.10 734.74,910.98 725.10,906.96 719.52,910.09">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="01000" foes="01000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="0"/>
    </junction>
    <junction id="1424274807" type="priority" x="843.94" y="782.71" incLanes="-129014453_0 -38167738#7_0 -38167738#7_1 38167738#6_0 38167738#6_1" intLanes=":1424274807_0_0 :1424274807_1_0 :1424274807_2_0 :1424274807_3_0 :1424274807_4_0 :1424274807_9_0 :1424274807_6_0 :1424274807_10_0 :1424274807_11_0" shape="849.28,787.95 851.38,781.90 850.30,779.94 840.40,776.74 837.51,785.67 847.40,788.88">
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
    <junction id="1424274808" type="priority" x="890.87" y="768.77" incLanes="129014453_0" intLanes=":1424274808_0_0" shape="890.87,768.77 887.82,767.80 890.87,768.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1476473555" type="priority" x="598.28" y="828.55" incLanes="134220302_0" intLanes=":1476473555_0_0" shape="598.28,828.55 598.35,825.35 598.28,828.55">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1476473559" type="priority" x="567.27" y="810.47" incLanes="8034799#1_0 8034799#1_1 -134220300_0 -8034799#2_0 -8034799#2_1" intLanes=":1476473559_0_0 :1476473559_9_0 :1476473559_10_0 :1476473559_3_0 :1476473559_4_0 :1476473559_5_0 :1476473559_6_0 :1476473559_7_0 :1476473559_11_0" shape="564.86,818.92 574.61,815.30 575.59,813.94 575.80,807.55 571.30,805.99 561.39,809.13">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1476473561" type="priority" x="599.12" y="811.51" incLanes="134220300_0" intLanes=":1476473561_0_0" shape="599.12,811.51 599.22,808.31 599.12,811.51">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1476473564" type="priority" x="573.79" y="828.02" incLanes="8034799#0_0 8034799#0_1 -134220302_0 -8034799#1_0 -8034799#1_1" intLanes=":1476473564_0_0 :1476473564_9_0 :1476473564_10_0 :1476473564_3_0 :1476473564_4_0 :1476473564_5_0 :1476473564_6_0 :1476473564_7_0 :1476473564_11_0" shape="571.27,836.32 581.04,832.78 582.03,831.40 582.17,825.00 577.66,823.51 567.91,827.13">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1497216949" type="priority" x="1017.74" y="461.14" incLanes="136492644_0" intLanes=":1497216949_0_0" shape="1017.74,461.14 1019.33,458.36 1017.74,461.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1497216952" type="priority" x="1010.00" y="485.23" incLanes="-136492644_0" intLanes=":1497216952_0_0" shape="1010.00,485.23 1011.66,482.50 1010.00,485.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1713349266" type="priority" x="761.15" y="331.10" incLanes="64797654#0_0 64797654#0_1" intLanes=":1713349266_0_0 :1713349266_0_1" shape="759.28,333.69 763.02,328.51 759.28,333.69">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1757034233" type="priority" x="575.24" y="1048.19" incLanes="-22959383_0" intLanes=":1757034233_0_0" shape="575.24,1048.19 578.04,1046.65 575.24,1048.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1771199559" type="priority" x="938.32" y="471.05" incLanes="-33049407#3_0 -33049407#3_1 -165574143_0 -165574143_1 33049407#2_0 33049407#2_1 64797654#5_0 64797654#5_1" intLanes=":1771199559_0_0 :1771199559_16_0 :1771199559_17_0 :1771199559_3_0 :1771199559_4_0 :1771199559_5_0 :1771199559_6_0 :1771199559_7_0 :1771199559_8_0 :1771199559_9_0 :1771199559_10_0 :1771199559_11_0 :1771199559_12_0 :1771199559_13_0 :1771199559_14_0 :1771199559_15_0" shape="939.68,479.15 946.53,471.32 946.89,466.90 937.99,461.53 935.40,461.98 928.85,470.06">
        <request index="0"  response="0000000000000000" foes="1000100001000000" cont="0"/>
        <request index="1"  response="0111000000000000" foes="0111011111000000" cont="1"/>
        <request index="2"  response="0110011000110000" foes="0110011000110000" cont="1"/>
        <request index="3"  response="0100000000000000" foes="0100010000100000" cont="0"/>
        <request index="4"  response="0010001000000000" foes="0010001000000100" cont="0"/>
        <request index="5"  response="0010001000001000" foes="0010001000001100" cont="0"/>
        <request index="6"  response="1110011000000011" foes="1110111000000011" cont="0"/>
        <request index="7"  response="0001000100000010" foes="0001000100000010" cont="0"/>
        <request index="8"  response="0001000000000010" foes="0001000010000010" cont="0"/>
        <request index="9"  response="0011000000000010" foes="0011000001110110" cont="0"/>
        <request index="10" response="0111000000001010" foes="0111000001001110" cont="0"/>
        <request index="11" response="1111000001000001" foes="1111000001000001" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000111110000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000111001110110" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000110001001110" cont="0"/>
        <request index="15" response="0000000000000001" foes="0000100001000001" cont="0"/>
    </junction>
    <junction id="1778997184" type="priority" x="697.40" y="583.69" incLanes="166445406_0 166445406_1 166445406_2" intLanes=":1778997184_0_0 :1778997184_0_1" shape="702.39,585.16 694.40,582.57 694.33,582.78 702.28,585.50">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1778997188" type="priority" x="752.92" y="674.73" incLanes="61734682#3_0 61734682#3_1 61734682#3_2" intLanes=":1778997188_0_0 :1778997188_0_1" shape="751.25,679.66 754.18,671.78 753.81,671.65 751.09,679.60">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1797730557" type="dead_end" x="66.88" y="612.94" incLanes="" intLanes="" shape="66.59,616.13 67.35,607.76"/>
    <junction id="1835408176" type="priority" x="564.69" y="802.34" incLanes="8034799#2_0 8034799#2_1 -25952467_0 -8034799#3_0 -8034799#3_1" intLanes=":1835408176_0_0 :1835408176_9_0 :1835408176_10_0 :1835408176_3_0 :1835408176_4_0 :1835408176_5_0 :1835408176_6_0 :1835408176_7_0 :1835408176_11_0" shape="561.66,809.98 571.57,806.83 572.62,805.37 572.48,798.97 568.65,797.61 558.73,800.76">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="1881108785" type="priority" x="671.96" y="341.67" incLanes="-177688397_0" intLanes=":1881108785_0_0" shape="671.96,341.67 671.19,338.56 671.96,341.67">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1881838954" type="priority" x="305.94" y="936.18" incLanes="23335805#2_0" intLanes=":1881838954_0_0" shape="305.88,937.78 306.28,934.61 305.97,934.57 305.63,937.76">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1881881963" type="dead_end" x="16.05" y="905.57" incLanes="23335805#3_0" intLanes="" shape="15.90,907.16 16.20,903.98"/>
    <junction id="1894312954" type="priority" x="360.79" y="511.65" incLanes="-26384275#1_0 26384275#0_0 179093197_0" intLanes=":1894312954_0_0 :1894312954_1_0 :1894312954_2_0 :1894312954_3_0 :1894312954_4_0" shape="358.58,516.42 364.83,515.01 362.15,505.28 356.04,507.18 354.99,508.67 355.24,515.07">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="21613360" type="priority" x="185.65" y="632.21" incLanes="30425847#3_0 30425847#3_1 30425847#3_2" intLanes=":21613360_0_0 :21613360_0_1" shape="185.36,637.40 186.07,629.03 185.79,629.01 185.04,637.38">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="247378375" type="priority" x="550.29" y="1085.68" incLanes="-25068700_0 -25068700_1" intLanes=":247378375_0_0" shape="550.29,1085.68 555.49,1085.68 550.29,1085.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="247378385" type="priority" x="561.16" y="857.20" incLanes="22959383_0 206498911#0_0 206498911#0_1 -206498911#1_0 -206498911#1_1" intLanes=":247378385_0_0 :247378385_1_0 :247378385_2_0 :247378385_3_0 :247378385_4_0 :247378385_5_0 :247378385_6_0 :247378385_7_0 :247378385_8_0" shape="558.65,865.43 565.03,864.88 566.84,863.13 568.10,852.81 558.02,851.44 556.39,861.71">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="000000000" foes="010000100" cont="0"/>
        <request index="4" response="000000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000010" foes="000100010" cont="0"/>
        <request index="7" response="000011010" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="260700116" type="right_before_left" x="637.38" y="371.69" incLanes="177688397_0 -177688392_0 24038475#0_0 -24038475#1_0" intLanes=":260700116_0_0 :260700116_1_0 :260700116_2_0 :260700116_3_0 :260700116_4_0 :260700116_5_0 :260700116_6_0 :260700116_7_0 :260700116_8_0 :260700116_9_0 :260700116_10_0 :260700116_11_0 :260700116_12_0 :260700116_13_0 :260700116_14_0 :260700116_15_0" shape="641.34,374.17 639.64,367.37 638.19,358.16 630.09,364.57 628.30,365.59 626.44,371.72 632.92,375.25 639.03,377.15">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011100000000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000110" foes="0011111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110000" foes="0000011000111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="260700545" type="right_before_left" x="527.28" y="780.93" incLanes="24038534#0_0 -24038534#1_0 -26384298_0" intLanes=":260700545_0_0 :260700545_1_0 :260700545_2_0 :260700545_3_0 :260700545_4_0 :260700545_5_0 :260700545_6_0 :260700545_7_0 :260700545_8_0" shape="531.22,782.76 528.76,776.85 523.38,776.54 521.69,782.72 522.64,784.53 528.69,786.63">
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
    <junction id="260700546" type="priority" x="515.74" y="849.98" incLanes="206498911#1_0 206498911#1_1 103268088#1_0 -206498911#2_0 -206498911#2_1" intLanes=":260700546_0_0 :260700546_9_0 :260700546_10_0 :260700546_3_0 :260700546_4_0 :260700546_5_0 :260700546_6_0 :260700546_7_0 :260700546_11_0" shape="519.50,855.84 521.13,845.57 519.88,843.76 513.55,842.84 511.85,844.08 510.19,854.35">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="26153672" type="priority" x="1334.90" y="888.46" incLanes="61734682#0_0 61734682#0_1 61734682#0_2" intLanes=":26153672_0_0 :26153672_0_1" shape="1334.21,893.61 1335.47,885.31 1333.74,893.53">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="26153898" type="priority" x="170.34" y="794.19" incLanes="206498911#3_0 206498911#3_1" intLanes=":26153898_0_0" shape="170.34,794.19 169.51,799.32 170.34,794.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26154191" type="priority" x="541.44" y="187.75" incLanes="-33070760#0_0 -33070760#0_1" intLanes=":26154191_0_0" shape="541.44,187.75 537.35,184.54 541.44,187.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26154200" type="priority" x="703.66" y="531.53" incLanes="29136063#1_0 29136063#1_1 29136063#1_2" intLanes=":26154200_0_0 :26154200_1_0 :26154200_1_1" shape="707.72,529.65 699.81,526.84 696.71,528.11 695.42,533.15 696.68,535.52 704.58,538.39">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="26155586" type="priority" x="619.35" y="917.75" incLanes="108892340#1_0 108892340#1_1 206498903_0 206498903_1 206498903_2" intLanes=":26155586_0_0 :26155586_4_0 :26155586_2_0 :26155586_3_0" shape="614.99,922.31 625.17,920.19 627.81,912.61 610.51,914.99">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="26189946" type="priority" x="1156.05" y="1079.29" incLanes="-7782975#0_0 -7782975#0_1" intLanes=":26189946_0_0" shape="1156.05,1079.29 1157.68,1074.35 1156.05,1079.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26189950" type="priority" x="754.24" y="953.73" incLanes="7782975#3_0 7782975#3_1 -26562389#0_0 -7782975#4_0 -7782975#4_1" intLanes=":26189950_0_0 :26189950_9_0 :26189950_10_0 :26189950_3_0 :26189950_4_0 :26189950_5_0 :26189950_6_0 :26189950_7_0 :26189950_11_0" shape="757.55,958.43 755.74,948.18 751.69,945.02 746.58,948.87 746.03,950.44 748.57,960.53">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="26193288" type="priority" x="770.90" y="338.15" incLanes="64797654#1_0 64797654#1_1 29136063#3_0 29136063#3_1 29136063#3_2" intLanes=":26193288_0_0 :26193288_0_1 :26193288_2_0 :26193288_2_1" shape="773.75,344.10 777.46,338.89 767.94,332.06 764.19,337.24 764.10,341.90 772.04,344.65">
        <request index="0" response="0000" foes="1100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="264778809" type="priority" x="542.63" y="471.45" incLanes="-33070760#3_0 -33070760#3_1 -24396404_0 33070760#2_0 33070760#2_1" intLanes=":264778809_0_0 :264778809_9_0 :264778809_10_0 :264778809_3_0 :264778809_4_0 :264778809_5_0 :264778809_6_0 :264778809_7_0 :264778809_11_0" shape="537.80,477.02 548.17,476.31 549.57,474.86 549.76,468.47 547.54,466.90 537.16,467.60">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="264778811" type="priority" x="585.79" y="519.86" incLanes="7745711#1_0 7745711#1_1 24396404_0" intLanes=":264778811_0_0 :264778811_1_0 :264778811_2_0 :264778811_3_0" shape="590.26,523.74 590.58,518.55 589.17,516.96 582.78,516.58 581.18,518.16 581.08,523.36">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="266777507" type="priority" x="1135.00" y="608.79" incLanes="-33049407#7_0 -33049407#7_1 33049407#6_0 33049407#6_1 64797654#9_0 64797654#9_1" intLanes=":266777507_0_0 :266777507_9_0 :266777507_2_0 :266777507_3_0 :266777507_4_0 :266777507_5_0 :266777507_6_0 :266777507_7_0 :266777507_8_0" shape="1133.43,613.97 1139.09,605.24 1136.56,603.61 1130.92,612.35">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="011011000" foes="011011000" cont="1"/>
        <request index="2" response="010000000" foes="010010000" cont="0"/>
        <request index="3" response="001000000" foes="001000010" cont="0"/>
        <request index="4" response="011000100" foes="011000110" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111010" cont="0"/>
        <request index="7" response="000000000" foes="000110110" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="269964106" type="priority" x="787.33" y="952.59" incLanes="7782975#2_0 7782975#2_1 -38167738#0_0 -38167738#0_1 -7782975#3_0 -7782975#3_1 25068137_0 25068137_1" intLanes=":269964106_0_0 :269964106_1_0 :269964106_2_0 :269964106_3_0 :269964106_4_0 :269964106_5_0 :269964106_16_0 :269964106_17_0 :269964106_8_0 :269964106_9_0 :269964106_10_0 :269964106_11_0 :269964106_12_0 :269964106_13_0 :269964106_18_0 :269964106_19_0" shape="795.82,958.53 796.52,947.97 795.20,945.96 785.39,942.49 779.45,946.66 778.51,957.01 779.93,959.11 789.88,962.12">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110001101100000" foes="0110001111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0111000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100011" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000000110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="269964108" type="priority" x="741.94" y="1086.85" incLanes="-25068137_0 -25068137_1" intLanes=":269964108_0_0" shape="741.94,1086.85 746.80,1088.69 741.94,1086.85">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="269964113" type="priority" x="949.87" y="481.16" incLanes="-33049407#4_0 -33049407#4_1 33049407#3_0 33049407#3_1 64797654#6_0 64797654#6_1 38167741#5_0 38167741#5_1" intLanes=":269964113_0_0 :269964113_1_0 :269964113_17_0 :269964113_3_0 :269964113_4_0 :269964113_5_0 :269964113_6_0 :269964113_7_0 :269964113_8_0 :269964113_9_0 :269964113_9_1 :269964113_11_0 :269964113_12_0 :269964113_13_0 :269964113_14_0 :269964113_15_0 :269964113_16_0" shape="953.53,490.51 959.85,482.25 948.91,473.41 942.06,481.23 941.63,486.90 951.13,491.12">
        <request index="0"  response="00000000000000000" foes="10000100001000000" cont="0"/>
        <request index="1"  response="00000000000000000" foes="01111100011000000" cont="0"/>
        <request index="2"  response="01100011100110000" foes="01100011100110000" cont="1"/>
        <request index="3"  response="00000011000000000" foes="01000011000100000" cont="0"/>
        <request index="4"  response="00000000100000000" foes="00100000100000100" cont="0"/>
        <request index="5"  response="00000011100001000" foes="00100011100001100" cont="0"/>
        <request index="6"  response="00000111100000011" foes="11100111100000011" cont="0"/>
        <request index="7"  response="00011111100000010" foes="00011111100000010" cont="0"/>
        <request index="8"  response="00000000000000000" foes="00100000011110100" cont="0"/>
        <request index="9"  response="00000000000000000" foes="01100000011101100" cont="0"/>
        <request index="10" response="00000000000000000" foes="01100000011101100" cont="0"/>
        <request index="11" response="00000000000000011" foes="11100000011000011" cont="0"/>
        <request index="12" response="00000000000000010" foes="00010000010000010" cont="0"/>
        <request index="13" response="00001000000000010" foes="00001000010000010" cont="0"/>
        <request index="14" response="00000111101110010" foes="00000111101110110" cont="0"/>
        <request index="15" response="00000111001001010" foes="00000111001001110" cont="0"/>
        <request index="16" response="00000100001000001" foes="00000100001000001" cont="0"/>
    </junction>
    <junction id="270703391" type="priority" x="432.88" y="505.94" incLanes="7745716#2_0 7745716#2_1 -27059110#0_0" intLanes=":270703391_0_0 :270703391_1_0 :270703391_2_0 :270703391_3_0" shape="437.53,509.47 437.46,504.27 435.81,502.47 429.43,502.98 428.05,504.54 428.27,509.73">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="270703437" type="priority" x="445.91" y="505.75" incLanes="7745716#1_0 7745716#1_1 27059110#1_0" intLanes=":270703437_0_0 :270703437_1_0 :270703437_2_0 :270703437_3_0" shape="450.59,509.22 450.44,504.02 448.72,502.01 442.36,502.71 441.02,504.22 441.10,509.42">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="271359580" type="priority" x="421.04" y="634.48" incLanes="24038534#1_0 30425847#1_0 30425847#1_1 30425847#1_2" intLanes=":271359580_0_0 :271359580_1_0 :271359580_2_0 :271359580_3_0 :271359580_3_1" shape="418.18,641.43 424.58,641.11 426.00,639.58 425.83,631.19 416.35,631.42 416.60,639.81">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="27557121" type="dead_end" x="1574.03" y="812.05" incLanes="64797654#11_0 64797654#11_1" intLanes="" shape="1575.19,809.07 1572.87,815.03"/>
    <junction id="27557122" type="priority" x="1593.78" y="748.25" incLanes="5229164#1_0 5229164#1_1" intLanes=":27557122_0_0" shape="1593.78,748.25 1595.61,743.38 1593.78,748.25">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="27557127" type="priority" x="781.80" y="345.91" incLanes="-33049407#0_0 -33049407#0_1 64797654#2_0 64797654#2_1" intLanes=":27557127_0_0 :27557127_6_0 :27557127_2_0 :27557127_3_0 :27557127_4_0 :27557127_5_0" shape="785.87,355.24 791.94,346.79 780.41,340.99 776.70,346.21 775.70,352.92 783.54,355.94">
        <request index="0" response="000000" foes="000000" cont="0"/>
        <request index="1" response="011000" foes="011000" cont="1"/>
        <request index="2" response="000000" foes="000000" cont="0"/>
        <request index="3" response="000000" foes="000010" cont="0"/>
        <request index="4" response="000000" foes="000010" cont="0"/>
        <request index="5" response="000000" foes="000000" cont="0"/>
    </junction>
    <junction id="276419026" type="right_before_left" x="545.84" y="519.02" incLanes="-25363135#1_0 -25363135#1_1 7745711#2_0 7745711#2_1 25363135#0_0 25363135#0_1" intLanes=":276419026_0_0 :276419026_1_0 :276419026_2_0 :276419026_3_0 :276419026_4_0 :276419026_5_0" shape="540.84,525.09 551.24,524.73 553.17,522.77 553.28,517.58 550.82,515.53 540.44,516.22">
        <request index="0" response="000000" foes="101000" cont="0"/>
        <request index="1" response="010100" foes="010100" cont="0"/>
        <request index="2" response="000000" foes="010010" cont="0"/>
        <request index="3" response="000001" foes="110001" cont="0"/>
        <request index="4" response="001100" foes="001110" cont="0"/>
        <request index="5" response="001001" foes="001001" cont="0"/>
    </junction>
    <junction id="277310879" type="right_before_left" x="632.91" y="386.06" incLanes="-25446022_0 24038475#1_0 -24038475#2_0" intLanes=":277310879_0_0 :277310879_1_0 :277310879_2_0 :277310879_3_0 :277310879_4_0 :277310879_5_0 :277310879_6_0 :277310879_7_0 :277310879_8_0" shape="636.38,390.74 638.58,384.72 637.32,382.67 631.20,380.77 628.41,389.75 634.52,391.65">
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
    <junction id="277310886" type="priority" x="701.53" y="411.16" incLanes="25446022_0" intLanes=":277310886_0_0" shape="701.53,411.16 702.63,408.15 701.53,411.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="277697623" type="right_before_left" x="352.25" y="452.22" incLanes="25485133#2_0 -50005239#0_0 -25485133#0_0" intLanes=":277697623_0_0 :277697623_1_0 :277697623_2_0 :277697623_3_0 :277697623_4_0 :277697623_5_0 :277697623_6_0 :277697623_7_0 :277697623_8_0" shape="352.75,458.17 357.87,453.61 358.00,451.54 353.86,446.66 350.29,447.93 347.82,453.84">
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
    <junction id="277697625" type="priority" x="339.00" y="452.73" incLanes="25485133#0_0 -49042724_0 -25485133#1_0" intLanes=":277697625_0_0 :277697625_5_0 :277697625_2_0 :277697625_3_0 :277697625_6_0" shape="343.47,454.08 340.62,448.35 336.96,447.39 333.28,452.63 333.63,454.70 338.90,458.48">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="01000" foes="01000" cont="1"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="1"/>
    </junction>
    <junction id="277697630" type="priority" x="355.65" y="465.81" incLanes="49047248_0 -25485133#2_0 25485133#1_0" intLanes=":277697630_0_0 :277697630_1_0 :277697630_2_0 :277697630_3_0 :277697630_4_0" shape="356.75,471.76 361.48,467.45 359.39,463.38 353.12,462.13 349.66,467.33 354.77,471.80">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="01000" foes="01000" cont="0"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00010" foes="00010" cont="0"/>
    </junction>
    <junction id="277697633" type="priority" x="364.31" y="401.02" incLanes="50005239#2_0 5088373#1_0 5088373#1_1 -5088373#2_0 -5088373#2_1" intLanes=":277697633_0_0 :277697633_1_0 :277697633_2_0 :277697633_3_0 :277697633_4_0 :277697633_9_0 :277697633_6_0 :277697633_10_0 :277697633_11_0" shape="361.49,407.97 367.88,407.62 369.26,405.56 367.78,395.27 359.07,396.23 359.91,406.59">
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
    <junction id="278878848" type="priority" x="621.16" y="423.87" incLanes="-5724308#1_0 -5724308#1_1 24038475#2_0 5724308#0_0 5724308#0_1" intLanes=":278878848_0_0 :278878848_9_0 :278878848_10_0 :278878848_3_0 :278878848_4_0 :278878848_5_0 :278878848_6_0 :278878848_7_0 :278878848_11_0" shape="623.81,430.26 627.16,420.41 626.23,418.35 620.12,416.45 618.25,417.40 614.93,427.26">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="28142772" type="priority" x="713.04" y="535.45" incLanes="-5237595_0 -5237595_1 33049438#1_0 33049438#1_1 33049438#1_2" intLanes=":28142772_0_0 :28142772_1_0 :28142772_2_0 :28142772_3_0 :28142772_3_1" shape="718.23,542.79 721.68,532.98 720.25,530.35 712.29,527.67 707.73,541.44 715.73,544.03">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="28201776" type="dead_end" x="661.26" y="258.89" incLanes="" intLanes="" shape="659.39,261.48 663.13,256.30"/>
    <junction id="289047459" type="priority" x="283.05" y="629.49" incLanes="-26384237#0_0 23209601#1_0 23209601#1_1 23209601#1_2" intLanes=":289047459_0_0 :289047459_1_0 :289047459_2_0 :289047459_3_0 :289047459_3_1" shape="288.01,632.59 287.84,624.19 286.37,622.72 279.97,622.61 278.44,624.20 278.27,632.59">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="289047549" type="right_before_left" x="283.62" y="596.00" incLanes="26384237#2_0 -26384237#1_0 26384237#0_0" intLanes=":289047549_0_0 :289047549_1_0 :289047549_2_0 :289047549_3_0 :289047549_4_0 :289047549_5_0 :289047549_6_0 :289047549_7_0 :289047549_8_0" shape="288.32,599.14 288.25,592.75 286.72,591.26 280.32,591.41 280.34,600.55 286.74,600.66">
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
    <junction id="289047648" type="priority" x="359.74" y="508.29" incLanes="-26384275#0_0 7745716#5_0 7745716#5_1" intLanes=":289047648_0_0 :289047648_1_0 :289047648_2_0 :289047648_3_0" shape="358.54,515.19 364.65,513.28 365.71,511.84 365.66,506.64 355.85,506.83 356.04,512.02">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="289047670" type="priority" x="365.22" y="564.88" incLanes="26384275#2_0" intLanes=":289047670_0_0" shape="365.22,564.88 368.42,564.79 365.22,564.88">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="291185143" type="priority" x="838.95" y="797.91" incLanes="-38167738#5_0 -38167738#5_1 26562389#5_0 38167738#4_0 38167738#4_1" intLanes=":291185143_0_0 :291185143_9_0 :291185143_10_0 :291185143_3_0 :291185143_4_0 :291185143_5_0 :291185143_6_0 :291185143_7_0 :291185143_11_0" shape="845.39,795.00 835.51,791.74 833.63,792.67 831.52,798.71 832.60,800.67 842.50,803.85">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="291185148" type="priority" x="754.41" y="826.34" incLanes="26562391#1_0" intLanes=":291185148_0_0" shape="754.41,826.34 751.90,824.36 754.41,826.34">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="291185192" type="right_before_left" x="715.20" y="840.44" incLanes="-26562396_0 -26562389#4_0 26562389#3_0" intLanes=":291185192_0_0 :291185192_1_0 :291185192_2_0 :291185192_3_0 :291185192_4_0 :291185192_5_0 :291185192_6_0 :291185192_7_0 :291185192_8_0" shape="718.61,844.96 720.64,838.89 719.45,836.91 713.27,835.26 710.65,843.81 716.70,845.90">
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
    <junction id="291185194" type="right_before_left" x="736.88" y="848.59" incLanes="-26562391#1_0 26562396_0 26562391#0_0" intLanes=":291185194_0_0 :291185194_1_0 :291185194_2_0 :291185194_3_0 :291185194_4_0 :291185194_5_0 :291185194_6_0 :291185194_7_0 :291185194_8_0" shape="741.80,847.51 736.78,843.55 733.78,843.90 731.40,849.84 732.27,851.81 738.27,854.03">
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
    <junction id="291185195" type="right_before_left" x="718.90" y="902.47" incLanes="26562389#2_0 -26562391#0_0 -26562389#3_0" intLanes=":291185195_0_0 :291185195_1_0 :291185195_2_0 :291185195_3_0 :291185195_4_0 :291185195_5_0 :291185195_6_0 :291185195_7_0 :291185195_8_0" shape="717.52,906.55 723.10,903.41 724.71,894.55 718.60,892.65 717.46,892.76 711.78,895.71">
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
    <junction id="291185409" type="right_before_left" x="779.76" y="777.29" incLanes="-26562389#5_0 -26562404#0_0 26562389#4_0" intLanes=":291185409_0_0 :291185409_1_0 :291185409_2_0 :291185409_3_0 :291185409_4_0 :291185409_5_0 :291185409_6_0 :291185409_7_0 :291185409_8_0" shape="783.09,781.84 785.20,775.80 784.29,773.75 778.21,771.76 776.33,772.68 774.19,778.71">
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
    <junction id="291185412" type="priority" x="849.80" y="764.58" incLanes="-38167738#8_0 -38167738#8_1 26562404#2_0 38167738#7_0 38167738#7_1" intLanes=":291185412_0_0 :291185412_9_0 :291185412_10_0 :291185412_3_0 :291185412_4_0 :291185412_5_0 :291185412_6_0 :291185412_7_0 :291185412_11_0" shape="856.28,761.85 846.47,758.39 844.56,759.30 842.40,765.32 843.46,767.30 853.35,770.49">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="293620408" type="dead_end" x="1085.52" y="688.07" incLanes="26773163_0" intLanes="" shape="1086.13,686.59 1084.91,689.55"/>
    <junction id="293667015" type="priority" x="947.31" y="741.58" incLanes="23207363#1_0 23207363#1_1 23207363#1_2" intLanes=":293667015_0_0 :293667015_1_0 :293667015_1_1" shape="948.66,745.61 951.90,737.87 951.10,735.64 948.08,734.58 946.22,735.38 942.75,743.03">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="293695864" type="priority" x="842.11" y="788.35" incLanes="-26775981#0_0 -38167738#6_0 -38167738#6_1 38167738#5_0 38167738#5_1" intLanes=":293695864_0_0 :293695864_1_0 :293695864_2_0 :293695864_3_0 :293695864_4_0 :293695864_9_0 :293695864_6_0 :293695864_10_0 :293695864_11_0" shape="847.40,793.68 849.59,787.66 848.45,785.66 838.56,782.45 835.65,791.33 845.52,794.59">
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
    <junction id="293695883" type="priority" x="1006.24" y="846.84" incLanes="31281702#0_0 -31281702#1_0 26775981#3_0" intLanes=":293695883_0_0 :293695883_5_0 :293695883_2_0 :293695883_6_0 :293695883_4_0" shape="1005.99,853.67 1011.75,850.88 1012.59,849.37 1011.91,843.01 1004.56,842.90 1002.52,848.97">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="1"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="1"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="293696006" type="right_before_left" x="866.65" y="797.27" incLanes="-26775981#1_0 26775981#0_0 -26775984_0" intLanes=":293696006_0_0 :293696006_1_0 :293696006_2_0 :293696006_3_0 :293696006_4_0 :293696006_5_0 :293696006_6_0 :293696006_7_0 :293696006_8_0" shape="870.08,801.97 872.32,795.97 863.44,792.70 861.26,798.71 862.12,800.92 868.22,802.87">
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
    <junction id="293696007" type="priority" x="853.52" y="838.33" incLanes="26775984_0 -49844607_0" intLanes=":293696007_0_0 :293696007_1_0" shape="856.61,839.17 850.52,837.22 850.44,837.44 856.51,839.49">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="293696234" type="right_before_left" x="958.04" y="830.64" incLanes="-26775981#3_0 26775981#2_0 -26776014#0_0" intLanes=":293696234_0_0 :293696234_1_0 :293696234_2_0 :293696234_3_0 :293696234_4_0 :293696234_5_0 :293696234_6_0 :293696234_7_0 :293696234_8_0" shape="961.50,835.18 963.54,829.11 954.62,826.12 952.59,832.19 953.53,834.15 959.62,836.13">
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
    <junction id="293696352" type="right_before_left" x="934.04" y="904.38" incLanes="-26776014#1_0 26776014#0_0 -36943296#0_0" intLanes=":293696352_0_0 :293696352_1_0 :293696352_2_0 :293696352_3_0 :293696352_4_0 :293696352_5_0 :293696352_6_0 :293696352_7_0 :293696352_8_0" shape="937.55,909.12 939.81,903.13 938.49,901.04 932.41,899.06 929.58,908.24 935.73,910.03">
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
    <junction id="293696354" type="right_before_left" x="967.01" y="916.80" incLanes="31288488_0 26776014#1_0 -26776014#2_0" intLanes=":293696354_0_0 :293696354_1_0 :293696354_2_0 :293696354_3_0 :293696354_4_0 :293696354_5_0 :293696354_6_0 :293696354_7_0 :293696354_8_0" shape="971.61,913.36 965.57,911.24 963.67,912.12 961.42,918.11 962.32,920.06 968.29,922.36">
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
    <junction id="293696356" type="right_before_left" x="942.65" y="938.60" incLanes="26776014#2_0 -52572950#0_0 -26776014#3_0" intLanes=":293696356_0_0 :293696356_1_0 :293696356_2_0 :293696356_3_0 :293696356_4_0" shape="946.22,943.19 948.28,937.13 942.58,934.04 937.84,938.64 938.24,942.39 944.39,944.15">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="01000" foes="01000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00000" foes="00010" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="0"/>
    </junction>
    <junction id="293696357" type="priority" x="923.98" y="996.09" incLanes="7782975#0_0 7782975#0_1 26776014#4_0 -7782975#1_0 -7782975#1_1" intLanes=":293696357_0_0 :293696357_9_0 :293696357_10_0 :293696357_3_0 :293696357_4_0 :293696357_5_0 :293696357_6_0 :293696357_7_0 :293696357_11_0" shape="926.05,1002.60 930.08,993.01 929.26,990.84 923.24,988.68 921.32,989.57 917.73,999.33">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="293696530" type="priority" x="810.51" y="883.87" incLanes="-26776026#0_0 -38167738#3_0 -38167738#3_1 38167738#2_0 38167738#2_1" intLanes=":293696530_0_0 :293696530_1_0 :293696530_2_0 :293696530_3_0 :293696530_4_0 :293696530_9_0 :293696530_6_0 :293696530_10_0 :293696530_11_0" shape="815.98,888.98 817.93,882.88 816.98,881.00 807.14,877.64 804.11,886.65 813.99,889.92">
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
    <junction id="293696556" type="priority" x="853.43" y="897.93" incLanes="36943289#3_0 26776026#1_0" intLanes=":293696556_0_0 :293696556_1_0" shape="852.40,900.96 854.46,894.90 852.44,900.97">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="293696558" type="right_before_left" x="826.88" y="889.10" incLanes="-26776026#1_0 -26776032_0 26776026#0_0" intLanes=":293696558_0_0 :293696558_1_0 :293696558_2_0 :293696558_3_0 :293696558_4_0 :293696558_5_0 :293696558_6_0 :293696558_7_0 :293696558_8_0" shape="830.33,893.62 832.35,887.55 831.40,885.65 825.32,883.63 823.41,884.63 821.46,890.73">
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
    <junction id="293696602" type="priority" x="858.43" y="883.43" incLanes="26776032_0" intLanes=":293696602_0_0" shape="858.43,883.43 859.42,880.39 858.43,883.43">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="296893556" type="priority" x="376.55" y="508.14" incLanes="27059094_0 7745716#4_0 7745716#4_1" intLanes=":296893556_0_0 :296893556_1_0 :296893556_2_0 :296893556_3_0" shape="375.09,514.82 381.25,513.10 382.35,511.63 382.25,506.43 372.69,506.57 372.74,511.77">
        <request index="0" response="1000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0000" foes="0001" cont="0"/>
    </junction>
    <junction id="296924344" type="priority" x="624.56" y="763.06" incLanes="25952467_0 4314834#1_0 4314834#1_1 4314834#1_2" intLanes=":296924344_0_0 :296924344_1_0 :296924344_2_0 :296924344_3_0 :296924344_3_1" shape="627.69,763.74 619.48,761.96 611.22,772.22 615.81,776.67 616.57,777.07 624.82,778.65">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="307961022" type="priority" x="848.55" y="916.66" incLanes="-37415994_0" intLanes=":307961022_0_0" shape="848.55,916.66 851.67,917.37 848.55,916.66">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="307961027" type="priority" x="816.96" y="728.68" incLanes="37593791#1_0" intLanes=":307961027_0_0" shape="816.96,728.68 815.76,731.64 816.96,728.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="339975562" type="priority" x="963.11" y="566.48" incLanes="-30738461_0" intLanes=":339975562_0_0" shape="963.11,566.48 964.92,563.84 963.11,566.48">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="34673586" type="priority" x="186.50" y="623.41" incLanes="23209601#0_0 23209601#0_1 23209601#0_2" intLanes=":34673586_0_0 :34673586_0_1" shape="186.36,626.61 187.11,618.24 186.78,618.22 186.10,626.59">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="34677652" type="right_before_left" x="585.43" y="860.15" incLanes="4304448#1_0 4304448#1_1 -8034799#0_0 -8034799#0_1 -206498911#0_0 -206498911#0_1" intLanes=":34677652_0_0 :34677652_1_0 :34677652_2_0 :34677652_3_0 :34677652_4_0 :34677652_5_0 :34677652_6_0 :34677652_7_0 :34677652_8_0" shape="589.99,865.93 591.21,855.60 586.76,848.54 576.98,852.09 575.67,853.73 574.42,864.05">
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
    <junction id="34677659" type="priority" x="554.34" y="769.69" incLanes="8034799#3_0 8034799#3_1 -8034799#4_0 -8034799#4_1 -24038534#0_0" intLanes=":34677659_0_0 :34677659_1_0 :34677659_9_0 :34677659_3_0 :34677659_10_0 :34677659_11_0 :34677659_6_0 :34677659_7_0 :34677659_8_0" shape="550.94,776.18 560.86,773.04 559.42,766.50 549.03,766.91 546.65,769.42 549.11,775.33">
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
    <junction id="34677711" type="priority" x="532.52" y="343.17" incLanes="-33070760#1_0 -33070760#1_1 -24038475#0_0 33070760#0_0 33070760#0_1 -5088373#0_0 -5088373#0_1" intLanes=":34677711_0_0 :34677711_1_0 :34677711_16_0 :34677711_17_0 :34677711_4_0 :34677711_5_0 :34677711_6_0 :34677711_7_0 :34677711_8_0 :34677711_9_0 :34677711_18_0 :34677711_19_0 :34677711_12_0 :34677711_13_0 :34677711_14_0 :34677711_15_0" shape="528.17,352.38 538.53,351.39 539.69,349.58 542.12,343.66 537.44,337.12 527.05,337.61 522.51,341.32 526.11,351.08">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0000011100000000" foes="0110011111100000" cont="1"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="1"/>
        <request index="4"  response="0000001000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000011000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0111011000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000000000000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000000000011" foes="1110000001100111" cont="1"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="1"/>
        <request index="12" response="0000000000000010" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000110" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110110" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="34677731" type="priority" x="382.85" y="398.35" incLanes="-5563258#0_0 5088373#0_0 5088373#0_1 -8013387_0 -8013387_1 -5088373#1_0 -5088373#1_1" intLanes=":34677731_0_0 :34677731_1_0 :34677731_2_0 :34677731_3_0 :34677731_4_0 :34677731_5_0 :34677731_16_0 :34677731_17_0 :34677731_8_0 :34677731_9_0 :34677731_10_0 :34677731_11_0 :34677731_12_0 :34677731_13_0 :34677731_18_0 :34677731_19_0" shape="381.16,405.36 387.40,403.93 394.99,399.42 391.39,389.66 389.85,388.38 379.60,386.61 376.39,394.03 377.87,404.32">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011101100000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000000" foes="0011111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000000110000" foes="0000011000111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>
    <junction id="34677738" type="priority" x="394.65" y="330.17" incLanes="8013387_0 8013387_1" intLanes=":34677738_0_0" shape="394.65,330.17 389.53,329.28 394.65,330.17">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="348042902" type="priority" x="992.30" y="900.74" incLanes="-31281702#0_0 -31288488_0" intLanes=":348042902_0_0 :348042902_1_0" shape="996.35,899.15 990.38,896.84 988.57,902.98">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="34814866" type="right_before_left" x="979.73" y="400.06" incLanes="-5229164#1_0 -5229164#1_1 -159243113_0 -159243113_1 5229164#0_0 5229164#0_1 165574143_0 165574143_1" intLanes=":34814866_0_0 :34814866_1_0 :34814866_2_0 :34814866_3_0 :34814866_4_0 :34814866_5_0 :34814866_6_0 :34814866_7_0 :34814866_8_0 :34814866_9_0 :34814866_10_0 :34814866_11_0 :34814866_12_0 :34814866_13_0 :34814866_14_0 :34814866_15_0" shape="983.57,408.54 989.03,399.70 987.35,393.49 977.47,390.25 975.15,391.10 969.67,399.93 971.65,404.69 980.98,409.29">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110011100000000" foes="0110011111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000110" foes="0011111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000001100011" foes="1110000001100111" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011000110000" foes="0000011000111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="34814874" type="priority" x="803.16" y="290.88" incLanes="-5229164#0_0 -5229164#0_1" intLanes=":34814874_0_0" shape="803.16,290.88 800.45,295.32 803.16,290.88">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="35510535" type="priority" x="307.46" y="405.63" incLanes="5088373#4_0 5088373#4_1" intLanes=":35510535_0_0" shape="307.46,405.63 307.88,410.81 307.46,405.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="35651461" type="right_before_left" x="544.79" y="503.28" incLanes="-25363135#0_0 -25363135#0_1 33070760#3_0 33070760#3_1" intLanes=":35651461_0_0 :35651461_1_0 :35651461_2_0 :35651461_3_0 :35651461_4_0 :35651461_5_0" shape="539.94,508.75 550.32,508.06 549.73,499.26 539.35,499.96 537.68,501.79 537.75,506.99">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="0"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000010" foes="000010" cont="0"/>
    </junction>
    <junction id="363611097" type="priority" x="316.13" y="515.82" incLanes="-179093197_0" intLanes=":363611097_0_0" shape="316.13,515.82 317.94,518.46 316.13,515.82">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="36745051" type="priority" x="1139.30" y="611.58" incLanes="33049407#7_0 33049407#7_1 64797654#10_0 64797654#10_1" intLanes=":36745051_0_0 :36745051_1_0 :36745051_2_0 :36745051_2_1 :36745051_4_0" shape="1138.75,615.07 1142.33,609.76 1140.88,606.41 1135.22,615.13">
        <request index="0" response="01100" foes="01100" cont="0"/>
        <request index="1" response="11100" foes="11100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="36854115" type="priority" x="879.39" y="677.58" incLanes="-38167741#2_0 -38167741#2_1 -5237597_0 38167741#1_0 38167741#1_1" intLanes=":36854115_0_0 :36854115_9_0 :36854115_10_0 :36854115_3_0 :36854115_4_0 :36854115_5_0 :36854115_6_0 :36854115_7_0 :36854115_11_0" shape="885.76,675.02 875.92,671.66 873.77,672.58 871.95,678.72 872.92,680.57 882.79,683.84">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="36854116" type="right_before_left" x="903.77" y="602.61" incLanes="-38167741#3_0 -38167741#3_1 5237595_0 5237595_1 38167741#2_0 38167741#2_1" intLanes=":36854116_0_0 :36854116_1_0 :36854116_2_0 :36854116_3_0 :36854116_4_0 :36854116_5_0 :36854116_6_0 :36854116_7_0 :36854116_8_0" shape="911.07,597.54 901.26,594.09 898.71,595.31 895.25,605.12 896.68,607.75 906.60,610.89">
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
    <junction id="36854120" type="priority" x="834.57" y="664.35" incLanes="5237597_0 -47328513_0" intLanes=":36854120_0_0 :36854120_1_0" shape="836.91,668.38 838.72,662.24 830.68,666.91">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="377939393" type="dead_end" x="1059.89" y="785.30" incLanes="23207363#2_0 23207363#2_1 23207363#2_2" intLanes="" shape="1061.61,780.39 1058.83,788.32"/>
    <junction id="378917495" type="priority" x="801.74" y="360.24" incLanes="-33049407#1_0 -33049407#1_1 33049407#0_0 33049407#0_1 64797654#3_0 64797654#3_1" intLanes=":378917495_0_0 :378917495_9_0 :378917495_2_0 :378917495_3_0 :378917495_4_0 :378917495_5_0 :378917495_6_0 :378917495_7_0 :378917495_8_0" shape="799.57,365.17 806.11,357.09 803.62,355.19 797.55,363.64">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="011011000" foes="011011000" cont="1"/>
        <request index="2" response="010000000" foes="010000000" cont="0"/>
        <request index="3" response="001000000" foes="001000010" cont="0"/>
        <request index="4" response="011000000" foes="011000010" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111010" cont="0"/>
        <request index="7" response="000000000" foes="000100110" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="381910193" type="priority" x="1080.28" y="859.93" incLanes="31281702#1_0" intLanes=":381910193_0_0" shape="1080.28,859.93 1081.28,856.89 1080.28,859.93">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="41240318" type="dead_end" x="0.00" y="614.68" incLanes="30425847#4_0 30425847#4_1 30425847#4_2" intLanes="" shape="-0.48,619.86 0.30,611.49"/>
    <junction id="429587898" type="right_before_left" x="934.92" y="965.59" incLanes="26776014#3_0 -36943288#0_0 -26776014#4_0" intLanes=":429587898_0_0 :429587898_1_0 :429587898_2_0 :429587898_3_0 :429587898_4_0 :429587898_5_0 :429587898_6_0 :429587898_7_0 :429587898_8_0" shape="939.31,961.87 933.16,960.11 931.27,961.09 929.35,967.20 930.28,969.06 936.30,971.22">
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
    <junction id="429587899" type="right_before_left" x="938.48" y="824.10" incLanes="-26775981#2_0 26775981#1_0 36943301_0" intLanes=":429587899_0_0 :429587899_1_0 :429587899_2_0 :429587899_3_0 :429587899_4_0 :429587899_5_0 :429587899_6_0 :429587899_7_0 :429587899_8_0" shape="941.89,828.62 943.92,822.55 935.27,819.49 933.03,825.48 933.93,827.47 939.98,829.56">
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
    <junction id="429587900" type="right_before_left" x="910.30" y="957.34" incLanes="36943288#1_0 -36943292#1_0 36943292#0_0" intLanes=":429587900_0_0 :429587900_1_0 :429587900_2_0 :429587900_3_0 :429587900_4_0 :429587900_5_0 :429587900_6_0 :429587900_7_0 :429587900_8_0" shape="913.85,961.97 915.96,955.93 915.12,954.05 909.20,951.61 905.86,961.11 912.00,962.91">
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
    <junction id="429587901" type="priority" x="913.53" y="933.40" incLanes="-36943289#0_0 38306209_0" intLanes=":429587901_0_0 :429587901_4_0 :429587901_2_0 :429587901_5_0" shape="916.74,933.00 910.34,932.86 916.43,934.83">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="429587902" type="right_before_left" x="913.69" y="925.82" incLanes="-37601917_0 -36943289#1_0 36943289#0_0" intLanes=":429587902_0_0 :429587902_1_0 :429587902_2_0 :429587902_3_0 :429587902_4_0 :429587902_5_0 :429587902_6_0 :429587902_7_0 :429587902_8_0" shape="918.21,930.83 920.36,924.80 910.93,921.60 909.01,927.70 910.37,931.69 916.76,931.83">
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
    <junction id="429587903" type="right_before_left" x="852.30" y="906.15" incLanes="36943289#2_0 -36943289#3_0 -37399606_0" intLanes=":429587903_0_0 :429587903_1_0 :429587903_2_0 :429587903_3_0 :429587903_4_0 :429587903_5_0 :429587903_6_0 :429587903_7_0 :429587903_8_0" shape="855.52,910.87 857.89,904.93 857.06,902.99 851.14,900.55 849.07,901.66 847.00,907.72">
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
    <junction id="429587906" type="priority" x="911.65" y="939.20" incLanes="36943290_0 -38306209_0" intLanes=":429587906_0_0 :429587906_1_0 :429587906_2_0 :429587906_3_0" shape="909.75,942.18 915.16,938.76 909.07,936.79">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="429587907" type="priority" x="907.26" y="967.69" incLanes="-36943292#0_0" intLanes=":429587907_0_0" shape="907.26,967.69 910.33,968.59 907.26,967.69">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="429587908" type="priority" x="915.36" y="945.07" incLanes="-36943290_0 36943292#1_0" intLanes=":429587908_0_0 :429587908_1_0" shape="917.18,941.96 911.77,945.38 917.69,947.82">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="429587921" type="priority" x="925.99" y="930.21" incLanes="36943296#1_0 37601917_0" intLanes=":429587921_0_0 :429587921_1_0" shape="930.07,928.20 924.02,926.11 921.87,932.14">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="429587940" type="priority" x="922.56" y="870.19" incLanes="-36943301_0" intLanes=":429587940_0_0" shape="922.56,870.19 925.58,871.23 922.56,870.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="43242031" type="right_before_left" x="537.52" y="395.68" incLanes="-33070760#2_0 -33070760#2_1 -5724308#0_0 -5724308#0_1 33070760#1_0 33070760#1_1" intLanes=":43242031_0_0 :43242031_1_0 :43242031_2_0 :43242031_3_0 :43242031_4_0 :43242031_5_0 :43242031_6_0 :43242031_7_0 :43242031_8_0" shape="532.99,405.79 543.37,405.09 545.13,403.73 548.45,393.88 542.19,389.84 531.83,390.82">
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
    <junction id="43242035" type="priority" x="728.68" y="460.99" incLanes="5724308#2_0 5724308#2_1 29136063#2_0 29136063#2_1 29136063#2_2" intLanes=":43242035_0_0 :43242035_1_0 :43242035_2_0 :43242035_3_0 :43242035_3_1" shape="734.06,455.19 726.11,452.46 723.57,453.69 720.14,463.51 721.37,466.06 729.28,468.86">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="43242043" type="priority" x="737.34" y="463.36" incLanes="-5724307_0 -5724307_1 33049438#0_0 33049438#0_1 33049438#0_2" intLanes=":43242043_0_0 :43242043_1_0 :43242043_2_0 :43242043_3_0 :43242043_3_1" shape="742.87,470.60 746.04,460.70 744.85,458.21 736.99,455.24 732.03,469.09 739.99,471.77">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00001" cont="0"/>
    </junction>
    <junction id="436828486" type="priority" x="856.95" y="908.00" incLanes="36943289#1_0 -36943289#2_0 -37399605_0" intLanes=":436828486_0_0 :436828486_1_0 :436828486_9_0 :436828486_3_0 :436828486_10_0 :436828486_11_0 :436828486_6_0 :436828486_7_0 :436828486_8_0" shape="860.13,912.35 862.04,906.25 853.62,903.23 851.26,909.18 852.03,911.10 857.86,913.74">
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
    <junction id="436828502" type="priority" x="806.52" y="895.95" incLanes="-37399604#0_0 -38167738#2_0 -38167738#2_1 38167738#1_0 38167738#1_1" intLanes=":436828502_0_0 :436828502_1_0 :436828502_2_0 :436828502_3_0 :436828502_4_0 :436828502_9_0 :436828502_6_0 :436828502_10_0 :436828502_11_0" shape="811.86,901.15 813.92,895.09 812.92,893.16 803.04,889.90 800.09,898.83 809.97,902.09">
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
    <junction id="436828505" type="right_before_left" x="823.22" y="901.64" incLanes="-37399604#1_0 37399606_0 37399604#0_0" intLanes=":436828505_0_0 :436828505_1_0 :436828505_2_0 :436828505_3_0 :436828505_4_0 :436828505_5_0 :436828505_6_0 :436828505_7_0 :436828505_8_0" shape="823.63,905.14 825.62,899.06 829.41,901.71 821.79,896.19 819.86,897.11 817.80,903.17">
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
    <junction id="436828507" type="priority" x="855.11" y="912.06" incLanes="37399605_0 37399604#2_0" intLanes=":436828507_0_0 :436828507_1_0 :436828507_2_0 :436828507_3_0" shape="859.21,910.77 853.38,908.13 851.39,914.21">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="1000" foes="1000" cont="0"/>
        <request index="2" response="0001" foes="0001" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="437327480" type="right_before_left" x="849.98" y="910.38" incLanes="-37399604#2_0 37399604#1_0 37415994_0" intLanes=":437327480_0_0 :437327480_1_0 :437327480_2_0 :437327480_3_0 :437327480_4_0 :437327480_5_0 :437327480_6_0 :437327480_7_0 :437327480_8_0" shape="853.75,914.98 855.74,908.90 846.77,905.97 844.79,912.05 845.75,914.56 851.99,915.98">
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
    <junction id="440696681" type="priority" x="864.39" y="855.02" incLanes="38227185_0" intLanes=":440696681_0_0" shape="864.39,855.02 865.37,851.97 864.39,855.02">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="440696682" type="priority" x="824.47" y="843.00" incLanes="-37593790#0_0 -38167738#4_0 -38167738#4_1 38167738#3_0 38167738#3_1" intLanes=":440696682_0_0 :440696682_1_0 :440696682_2_0 :440696682_3_0 :440696682_4_0 :440696682_9_0 :440696682_6_0 :440696682_10_0 :440696682_11_0" shape="830.08,847.98 831.88,841.84 830.90,839.99 821.00,836.81 818.10,845.55 827.94,848.92">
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
    <junction id="440696683" type="priority" x="829.97" y="703.98" incLanes="61734682#2_0 61734682#2_1 61734682#2_2 -37593791#0_0" intLanes=":440696683_0_0 :440696683_1_0 :440696683_1_1 :440696683_3_0 :440696683_4_0" shape="832.89,710.78 836.05,702.99 827.17,699.46 824.13,707.29 824.94,709.88 831.09,711.65">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="01000" cont="0"/>
        <request index="2" response="00000" foes="00000" cont="0"/>
        <request index="3" response="00110" foes="00110" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="0"/>
    </junction>
    <junction id="440765481" type="right_before_left" x="739.07" y="933.57" incLanes="26562389#0_0 -37601918_0 -26562389#1_0" intLanes=":440765481_0_0 :440765481_1_0 :440765481_2_0 :440765481_3_0 :440765481_4_0 :440765481_5_0 :440765481_6_0 :440765481_7_0 :440765481_8_0" shape="739.89,939.98 745.01,936.14 745.49,934.36 743.02,928.45 739.40,928.37 734.11,931.97">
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
    <junction id="440765482" type="priority" x="771.12" y="935.39" incLanes="37601918_0" intLanes=":440765482_0_0" shape="771.12,935.39 771.75,932.25 771.12,935.39">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="442839521" type="right_before_left" x="822.53" y="729.77" incLanes="37752126#1_0 37593791#0_0 -37593791#1_0" intLanes=":442839521_0_0 :442839521_1_0 :442839521_2_0 :442839521_3_0 :442839521_4_0 :442839521_5_0 :442839521_6_0 :442839521_7_0 :442839521_8_0" shape="828.15,736.94 829.82,734.21 826.26,728.38 820.11,726.60 829.38,733.94 831.04,731.20 827.89,729.67 825.48,735.60">
        <request index="0" response="000000000" foes="100001000" cont="0"/>
        <request index="1" response="011011000" foes="011011000" cont="0"/>
        <request index="2" response="010000000" foes="010111000" cont="0"/>
        <request index="3" response="000000101" foes="100000111" cont="0"/>
        <request index="4" response="011000100" foes="011000110" cont="0"/>
        <request index="5" response="010000100" foes="010000100" cont="0"/>
        <request index="6" response="000000000" foes="000010010" cont="0"/>
        <request index="7" response="000000000" foes="000110110" cont="0"/>
        <request index="8" response="000001001" foes="000001001" cont="0"/>
    </junction>
    <junction id="442839527" type="right_before_left" x="819.83" y="753.25" incLanes="-26562404#1_0 37752125#1_0 26562404#0_0" intLanes=":442839527_0_0 :442839527_1_0 :442839527_2_0 :442839527_3_0 :442839527_4_0 :442839527_5_0 :442839527_6_0 :442839527_7_0 :442839527_8_0" shape="822.97,757.94 825.34,752.00 824.47,750.04 818.49,747.76 816.55,748.66 814.37,754.68">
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
    <junction id="442839529" type="right_before_left" x="834.51" y="759.09" incLanes="-26562404#2_0 -37752125#0_0 26562404#1_0" intLanes=":442839529_0_0 :442839529_1_0 :442839529_2_0 :442839529_3_0 :442839529_4_0 :442839529_5_0 :442839529_6_0 :442839529_7_0 :442839529_8_0" shape="837.89,763.70 840.05,757.68 839.18,755.75 833.18,753.50 831.26,754.35 828.90,760.30">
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
    <junction id="442839558" type="priority" x="827.59" y="732.85" incLanes="37752125#0_0 -37752126#1_0 37752126#0_0 -37752125#1_0" intLanes=":442839558_0_0 :442839558_1_0 :442839558_2_0 :442839558_8_0 :442839558_4_0 :442839558_9_0 :442839558_6_0 :442839558_7_0" shape="832.82,729.94 826.71,726.83 820.39,724.72 817.06,730.19 816.86,731.18 817.78,737.52 822.13,738.21 828.11,740.48">
        <request index="0" response="00000000" foes="10000000" cont="0"/>
        <request index="1" response="01000000" foes="01000000" cont="0"/>
        <request index="2" response="00000000" foes="00100000" cont="0"/>
        <request index="3" response="00010000" foes="00010000" cont="1"/>
        <request index="4" response="00000000" foes="00001000" cont="0"/>
        <request index="5" response="00000100" foes="00000100" cont="1"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00000001" foes="00000001" cont="0"/>
    </junction>
    <junction id="442839576" type="priority" x="826.22" y="733.05" incLanes="-37752126#0_0" intLanes=":442839576_0_0" shape="826.22,733.05 826.68,736.22 826.22,733.05">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="445067630" type="priority" x="172.06" y="892.73" incLanes="-58149866#0_0" intLanes=":445067630_0_0" shape="172.06,892.73 172.29,895.92 172.06,892.73">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="445100348" type="priority" x="308.81" y="969.86" incLanes="25068700_0 25068700_1" intLanes=":445100348_0_0" shape="308.81,969.86 311.92,970.63 308.81,969.86">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="450519041" type="priority" x="861.22" y="854.00" incLanes="-38227185_0 37593790#1_0" intLanes=":450519041_0_0 :450519041_4_0 :450519041_2_0 :450519041_5_0" shape="860.38,857.09 862.34,851.00 862.03,850.90 860.12,857.01">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="467011002" type="priority" x="550.07" y="661.50" incLanes="8034799#5_0 8034799#5_1 -39085064_0 -8034799#6_0 -8034799#6_1" intLanes=":467011002_0_0 :467011002_9_0 :467011002_10_0 :467011002_3_0 :467011002_4_0 :467011002_5_0 :467011002_6_0 :467011002_7_0 :467011002_11_0" shape="545.08,666.85 555.47,666.44 556.91,665.01 557.19,658.62 555.12,657.03 544.73,657.37">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="467011004" type="priority" x="652.81" y="670.46" incLanes="39085064_0 4314834#2_0 4314834#2_1 4314834#2_2" intLanes=":467011004_0_0 :467011004_1_0 :467011004_2_0 :467011004_3_0 :467011004_3_1" shape="657.06,668.04 649.14,665.24 645.92,666.27 645.04,672.61 646.05,674.24 654.01,676.92">
        <request index="0" response="11000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="467106195" type="priority" x="430.82" y="461.27" incLanes="27059110#0_0 -27059110#1_0 25363167_0" intLanes=":467106195_0_0 :467106195_1_0 :467106195_2_0 :467106195_3_0 :467106195_4_0" shape="427.82,465.99 434.21,465.72 437.08,459.65 427.74,456.59 426.20,458.10 426.25,464.50">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="480440288" type="priority" x="997.67" y="517.75" incLanes="-33049407#5_0 -33049407#5_1 33049407#4_0 33049407#4_1 64797654#7_0 64797654#7_1" intLanes=":480440288_0_0 :480440288_9_0 :480440288_2_0 :480440288_3_0 :480440288_4_0 :480440288_5_0 :480440288_6_0 :480440288_7_0 :480440288_8_0" shape="995.79,522.82 1001.96,514.45 999.65,512.71 993.32,520.97">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="011011000" foes="011011000" cont="1"/>
        <request index="2" response="010000000" foes="010010000" cont="0"/>
        <request index="3" response="001000000" foes="001000010" cont="0"/>
        <request index="4" response="011000100" foes="011000110" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111010" cont="0"/>
        <request index="7" response="000000000" foes="000110110" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="48999821" type="dead_end" x="1467.14" y="2141.25" incLanes="" intLanes="" shape="1468.64,2141.80 1465.64,2140.70"/>
    <junction id="48999923" type="priority" x="386.72" y="955.40" incLanes="23335805#1_0" intLanes=":48999923_0_0 :48999923_1_0" shape="387.65,957.40 388.56,954.26 385.87,953.41 384.81,956.43">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="513585702" type="priority" x="249.78" y="553.38" incLanes="66654719#1_0" intLanes=":513585702_0_0" shape="249.78,553.38 250.22,556.55 249.78,553.38">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="53251264" type="priority" x="648.59" y="997.37" incLanes="7782975#4_0 7782975#4_1 -108892340#0_0 -108892340#0_1" intLanes=":53251264_0_0 :53251264_1_0 :53251264_2_0 :53251264_3_0" shape="655.57,1000.04 651.48,990.48 641.79,994.26">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="560140373" type="priority" x="385.19" y="635.53" incLanes="30425847#2_0 30425847#2_1 30425847#2_2 -44068783_0" intLanes=":560140373_0_0 :560140373_1_0 :560140373_1_1 :560140373_3_0 :560140373_4_0" shape="389.71,640.60 389.47,632.20 380.14,632.43 380.31,640.82 381.75,642.29 388.15,642.52">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="01000" cont="0"/>
        <request index="2" response="00000" foes="01000" cont="0"/>
        <request index="3" response="00110" foes="00110" cont="0"/>
        <request index="4" response="00001" foes="00001" cont="0"/>
    </junction>
    <junction id="560140375" type="priority" x="419.49" y="766.11" incLanes="44068783_0" intLanes=":560140375_0_0" shape="419.49,766.11 420.06,762.96 419.49,766.11">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="564631546" type="priority" x="635.56" y="964.03" incLanes="108892340#0_0 108892340#0_1 -44419041_0 -108892340#1_0 -108892340#1_1" intLanes=":564631546_0_0 :564631546_9_0 :564631546_10_0 :564631546_3_0 :564631546_4_0 :564631546_5_0 :564631546_6_0 :564631546_7_0 :564631546_11_0" shape="632.45,970.36 642.14,966.57 642.99,964.64 640.73,958.66 638.68,957.83 629.02,961.68">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="564631547" type="priority" x="700.39" y="939.53" incLanes="44419041_0" intLanes=":564631547_0_0" shape="700.39,939.53 699.26,936.54 700.39,939.53">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="59612368" type="dead_end" x="194.32" y="513.08" incLanes="7745716#6_0 7745716#6_1" intLanes="" shape="194.39,516.68 194.29,511.48"/>
    <junction id="59824154" type="priority" x="816.25" y="371.99" incLanes="-33049407#2_0 -33049407#2_1 33049407#1_0 33049407#1_1 64797654#4_0 64797654#4_1" intLanes=":59824154_0_0 :59824154_9_0 :59824154_2_0 :59824154_3_0 :59824154_4_0 :59824154_5_0 :59824154_6_0 :59824154_7_0 :59824154_8_0" shape="814.14,376.97 820.69,368.90 818.36,367.00 811.81,375.09">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="011011000" foes="011011000" cont="1"/>
        <request index="2" response="010000000" foes="010010000" cont="0"/>
        <request index="3" response="001000000" foes="001000010" cont="0"/>
        <request index="4" response="011000100" foes="011000110" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111010" cont="0"/>
        <request index="7" response="000000000" foes="000110110" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="59824195" type="priority" x="1024.70" y="537.67" incLanes="-33049407#6_0 -33049407#6_1 33049407#5_0 33049407#5_1 64797654#8_0 64797654#8_1" intLanes=":59824195_0_0 :59824195_9_0 :59824195_2_0 :59824195_3_0 :59824195_4_0 :59824195_5_0 :59824195_6_0 :59824195_7_0 :59824195_8_0" shape="1023.06,542.80 1028.70,534.06 1026.66,532.65 1020.49,541.02">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="011011000" foes="011011000" cont="1"/>
        <request index="2" response="000000000" foes="000000000" cont="0"/>
        <request index="3" response="001000000" foes="001000010" cont="0"/>
        <request index="4" response="011000000" foes="011000010" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111010" cont="0"/>
        <request index="7" response="000000000" foes="000110010" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="602783338" type="priority" x="830.61" y="681.14" incLanes="47328513_0" intLanes=":602783338_0_0" shape="830.61,681.14 833.72,681.87 830.61,681.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="62004677" type="right_before_left" x="657.49" y="524.20" incLanes="7745711#0_0 7745711#0_1 9363503#1_0 9363503#1_1" intLanes=":62004677_0_0 :62004677_1_0" shape="664.20,528.70 664.87,523.55 661.98,519.59 656.87,518.67 652.62,522.30 652.31,527.49">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="622336943" type="priority" x="334.24" y="449.39" incLanes="49042724_0 -49042723#0_0" intLanes=":622336943_0_0 :622336943_4_0 :622336943_2_0 :622336943_5_0" shape="332.90,452.36 336.57,447.12 331.24,450.66">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="622336955" type="priority" x="341.09" y="430.37" incLanes="-49042723#1_0 49042728_0 49042723#0_0" intLanes=":622336955_0_0 :622336955_9_0 :622336955_10_0 :622336955_3_0 :622336955_4_0 :622336955_5_0 :622336955_6_0 :622336955_7_0 :622336955_11_0" shape="345.97,433.30 345.62,426.91 344.04,425.50 337.65,425.83 336.23,427.43 336.58,433.82">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="622336960" type="priority" x="365.98" y="428.99" incLanes="50005239#0_0 -50005239#1_0 49042723#1_0" intLanes=":622336960_0_0 :622336960_1_0 :622336960_2_0 :622336960_3_0 :622336960_4_0" shape="362.93,433.87 369.33,433.67 368.90,424.10 362.51,424.48 361.03,426.06 361.39,432.45">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="622336968" type="priority" x="365.79" y="425.79" incLanes="50005239#1_0 -50005239#2_0 -49042726#0_0" intLanes=":622336968_0_0 :622336968_1_0 :622336968_2_0 :622336968_3_0 :622336968_4_0" shape="362.87,430.67 369.26,430.29 368.70,420.90 362.31,421.29 360.90,422.87 361.28,429.26">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="622336972" type="right_before_left" x="343.48" y="427.11" incLanes="49042726#0_0 -49042727_0 -49042726#1_0" intLanes=":622336972_0_0 :622336972_1_0 :622336972_2_0 :622336972_3_0 :622336972_4_0 :622336972_5_0 :622336972_6_0 :622336972_7_0 :622336972_8_0" shape="348.41,430.02 348.03,423.64 346.47,422.23 340.08,422.50 338.65,424.21 339.05,430.59">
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
    <junction id="622336980" type="priority" x="340.93" y="427.27" incLanes="-49042728_0 49042726#1_0 -49042726#2_0" intLanes=":622336980_0_0 :622336980_1_0 :622336980_2_0 :622336980_3_0 :622336980_9_0 :622336980_5_0 :622336980_6_0 :622336980_10_0 :622336980_11_0" shape="337.98,432.15 344.37,431.82 345.79,430.17 345.39,423.78 336.03,424.35 336.40,430.74">
        <request index="0" response="000001000" foes="100001000" cont="0"/>
        <request index="1" response="011001000" foes="011011000" cont="0"/>
        <request index="2" response="010100000" foes="010100000" cont="0"/>
        <request index="3" response="000000000" foes="110000011" cont="0"/>
        <request index="4" response="001000010" foes="001000010" cont="1"/>
        <request index="5" response="000000000" foes="010000100" cont="0"/>
        <request index="6" response="000000000" foes="000010010" cont="0"/>
        <request index="7" response="000101000" foes="000101110" cont="1"/>
        <request index="8" response="000001001" foes="000001001" cont="1"/>
    </junction>
    <junction id="622336990" type="priority" x="325.00" y="404.20" incLanes="49042726#2_0 5088373#3_0 5088373#3_1 -5088373#4_0 -5088373#4_1" intLanes=":622336990_0_0 :622336990_1_0 :622336990_2_0 :622336990_3_0 :622336990_4_0 :622336990_9_0 :622336990_6_0 :622336990_10_0 :622336990_11_0" shape="322.37,411.15 328.75,410.62 330.12,409.01 329.28,398.64 319.90,399.40 320.75,409.76">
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
    <junction id="622336999" type="priority" x="342.03" y="402.83" incLanes="49042727_0 5088373#2_0 5088373#2_1 -5088373#3_0 -5088373#3_1" intLanes=":622336999_0_0 :622336999_1_0 :622336999_2_0 :622336999_3_0 :622336999_4_0 :622336999_9_0 :622336999_6_0 :622336999_10_0 :622336999_11_0" shape="339.27,409.77 345.66,409.36 347.05,407.64 346.21,397.27 336.85,398.03 337.68,408.40">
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
    <junction id="633292230" type="right_before_left" x="849.47" y="850.33" incLanes="-37593790#1_0 49844607_0 37593790#0_0" intLanes=":633292230_0_0 :633292230_1_0 :633292230_2_0 :633292230_3_0 :633292230_4_0 :633292230_5_0 :633292230_6_0 :633292230_7_0 :633292230_8_0" shape="853.07,854.81 854.98,848.70 854.03,846.83 847.96,844.78 845.98,845.97 844.18,852.11">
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
    <junction id="63357043" type="priority" x="1137.58" y="0.00" incLanes="159243113_0 159243113_1" intLanes=":63357043_0_0" shape="1137.58,0.00 1132.74,-1.90 1137.58,-0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="634580663" type="priority" x="381.31" y="508.05" incLanes="7745716#3_0 7745716#3_1 5563258#2_0" intLanes=":634580663_0_0 :634580663_1_0 :634580663_2_0 :634580663_3_0" shape="386.22,511.45 386.01,506.26 384.52,504.82 378.12,504.81 376.61,506.54 376.71,511.74">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="634580664" type="priority" x="520.03" y="503.65" incLanes="7745716#0_0 7745716#0_1 -27059094_0" intLanes=":634580664_0_0 :634580664_1_0 :634580664_2_0 :634580664_3_0" shape="524.42,507.18 524.35,501.99 514.84,502.20 514.99,507.39 516.35,508.85 522.72,509.42">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="0100" cont="0"/>
        <request index="2" response="0010" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="667901703" type="priority" x="924.94" y="962.46" incLanes="36943288#0_0 -52572951#1_0 -36943288#1_0 52572951#0_0" intLanes=":667901703_0_0 :667901703_1_0 :667901703_2_0 :667901703_8_0 :667901703_4_0 :667901703_5_0 :667901703_6_0 :667901703_9_0" shape="928.64,966.97 930.56,960.87 929.60,959.00 923.58,956.79 921.60,957.90 919.49,963.94 920.39,966.88 926.76,967.96">
        <request index="0" response="01000100" foes="01100100" cont="0"/>
        <request index="1" response="00010000" foes="00010000" cont="0"/>
        <request index="2" response="00000000" foes="10010001" cont="0"/>
        <request index="3" response="01000000" foes="01000000" cont="1"/>
        <request index="4" response="01000100" foes="01000110" cont="0"/>
        <request index="5" response="00000001" foes="00000001" cont="0"/>
        <request index="6" response="00000000" foes="00011001" cont="0"/>
        <request index="7" response="00000100" foes="00000100" cont="1"/>
    </junction>
    <junction id="667901706" type="priority" x="934.08" y="925.48" incLanes="52572950#0_0 -52572950#1_0 52572951#1_0" intLanes=":667901706_0_0 :667901706_1_0 :667901706_2_0 :667901706_3_0 :667901706_4_0 :667901706_5_0 :667901706_6_0 :667901706_7_0 :667901706_8_0" shape="936.26,937.66 944.32,935.72 935.29,921.49 929.34,924.78 928.69,935.71 934.73,938.36">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="0"/>
        <request index="2" response="010001000" foes="010001000" cont="0"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="0"/>
    </junction>
    <junction id="667901708" type="priority" x="929.34" y="920.51" incLanes="52572950#1_0 36943296#0_0 -36943296#1_0" intLanes=":667901708_0_0 :667901708_1_0 :667901708_5_0 :667901708_3_0 :667901708_6_0" shape="931.50,927.44 936.05,922.38 933.40,918.01 927.26,916.22 924.25,925.45 930.30,927.54">
        <request index="0" response="00000" foes="00000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="01000" foes="01000" cont="1"/>
        <request index="3" response="00000" foes="00100" cont="0"/>
        <request index="4" response="00010" foes="00010" cont="1"/>
    </junction>
    <junction id="667901709" type="priority" x="914.71" y="992.68" incLanes="7782975#1_0 7782975#1_1 -52572951#0_0 -7782975#2_0 -7782975#2_1" intLanes=":667901709_0_0 :667901709_9_0 :667901709_10_0 :667901709_3_0 :667901709_4_0 :667901709_5_0 :667901709_6_0 :667901709_7_0 :667901709_11_0" shape="917.43,999.22 921.02,989.46 920.16,987.54 914.19,985.21 912.14,986.34 908.85,996.21">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="011000000" foes="011110000" cont="1"/>
        <request index="2" response="010001000" foes="010001000" cont="1"/>
        <request index="3" response="010000000" foes="010000100" cont="0"/>
        <request index="4" response="010000011" foes="110000011" cont="0"/>
        <request index="5" response="001000010" foes="001000010" cont="0"/>
        <request index="6" response="000000000" foes="000100010" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000010001" foes="000010001" cont="1"/>
    </junction>
    <junction id="70936994" type="right_before_left" x="672.50" y="441.30" incLanes="-5724308#2_0 -5724308#2_1 5724308#1_0 5724308#1_1" intLanes=":70936994_0_0 :70936994_1_0 :70936994_2_0 :70936994_3_0 :70936994_4_0 :70936994_5_0" shape="676.89,448.35 680.33,438.53 671.48,435.46 668.14,445.31 669.53,448.73 674.65,449.66">
        <request index="0" response="000000" foes="010000" cont="0"/>
        <request index="1" response="000000" foes="110000" cont="0"/>
        <request index="2" response="001000" foes="001000" cont="0"/>
        <request index="3" response="000000" foes="000100" cont="0"/>
        <request index="4" response="000011" foes="000011" cont="0"/>
        <request index="5" response="000010" foes="000010" cont="0"/>
    </junction>
    <junction id="721437426" type="right_before_left" x="267.44" y="892.82" incLanes="-58149866#1_0 61284122_0 58149866#0_0" intLanes=":721437426_0_0 :721437426_1_0 :721437426_2_0 :721437426_3_0 :721437426_4_0 :721437426_5_0 :721437426_6_0 :721437426_7_0 :721437426_8_0" shape="276.43,900.20 278.98,894.33 279.06,893.40 277.61,887.16 265.68,889.46 265.16,895.84">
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
    <junction id="765703076" type="priority" x="731.91" y="1399.58" incLanes="23335805#0_0 61284120_0" intLanes=":765703076_0_0 :765703076_1_0" shape="731.38,1401.70 734.06,1399.97 732.46,1397.42 729.75,1399.19">
        <request index="0" response="00" foes="10" cont="0"/>
        <request index="1" response="01" foes="01" cont="0"/>
    </junction>
    <junction id="765703090" type="priority" x="546.88" y="998.44" incLanes="-61284122_0 58149866#1_0" intLanes=":765703090_0_0 :765703090_4_0 :765703090_2_0 :765703090_5_0" shape="551.30,998.65 546.88,994.02 542.46,998.65">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="769233907" type="dead_end" x="1391.69" y="895.47" incLanes="" intLanes="" shape="1391.99,892.28 1391.20,900.65"/>
    <junction id="806386164" type="priority" x="339.71" y="527.30" incLanes="-66654719#0_0" intLanes=":806386164_0_0" shape="339.71,527.30 336.51,527.39 339.71,527.30">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="806390749" type="priority" x="302.24" y="595.78" incLanes="26384237#1_0 -26384237#2_0" intLanes=":806390749_0_0 :806390749_4_0 :806390749_2_0 :806390749_5_0" shape="302.28,598.98 302.20,592.58 302.28,598.98">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="853135507" type="priority" x="344.27" y="533.26" incLanes="-71763552_0 71763553_0" intLanes=":853135507_0_0 :853135507_4_0 :853135507_2_0 :853135507_5_0" shape="344.92,536.42 344.46,530.04 343.26,536.32">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="853135513" type="right_before_left" x="339.86" y="532.42" incLanes="-66654719#1_0 -71763553_0 66654719#0_0" intLanes=":853135513_0_0 :853135513_1_0 :853135513_2_0 :853135513_3_0 :853135513_4_0 :853135513_5_0 :853135513_6_0 :853135513_7_0 :853135513_8_0" shape="336.83,538.01 343.23,537.81 344.66,536.59 345.85,530.30 342.94,528.26 336.54,528.45">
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
    <junction id="853135516" type="priority" x="364.29" y="531.80" incLanes="-26384275#2_0 26384275#1_0 71763552_0" intLanes=":853135516_0_0 :853135516_1_0 :853135516_2_0 :853135516_3_0 :853135516_4_0" shape="361.23,536.73 367.62,536.56 367.34,527.12 360.94,527.33 359.22,528.96 359.69,535.34">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00100" foes="00100" cont="0"/>
        <request index="2" response="00000" foes="00010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00000" cont="0"/>
    </junction>
    <junction id="979119480" type="priority" x="634.36" y="360.44" incLanes="177688392_0" intLanes=":979119480_0_0" shape="634.36,360.44 631.25,359.70 634.36,360.44">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_104171179_28142770_28298581_28298587" type="traffic_light" x="671.02" y="639.20" incLanes="166445407_0 166445407_1 166445407_2 166445405_0 166445405_1 166445405_2 166445412_0 166445412_1 166445412_2 4314834#3_0 4314834#3_1 4314834#3_2" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_20_0 :cluster_104171179_28142770_28298581_28298587_21_0 :cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_22_0 :cluster_104171179_28142770_28298581_28298587_23_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_24_0 :cluster_104171179_28142770_28298581_28298587_25_0 :cluster_104171179_28142770_28298581_28298587_15_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_26_0 :cluster_104171179_28142770_28298581_28298587_27_0" shape="679.76,654.98 688.68,631.49 687.46,628.89 665.68,620.89 657.12,624.42 653.05,648.29 654.35,650.51 675.11,659.11">
        <request index="0"  response="00000000000011000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="01111000000111000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="01110001100111000000" foes="01110001101111000000" cont="1"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000010000000001000" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110010000000001000" foes="00110111100000001110" cont="1"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00110000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="01110000000111100000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="01110000000111000110" foes="11110000000111000110" cont="1"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000000" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000010000000001000" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000010000011001000" foes="00000011100011011110" cont="1"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cluster_26153648_34043448" type="priority" x="618.97" y="864.29" incLanes="23204862_0 23204862_1 23204862_2 -4304448#1_0 -4304448#1_1 4314834#0_0 4314834#0_1 4314834#0_2" intLanes=":cluster_26153648_34043448_0_0 :cluster_26153648_34043448_0_1 :cluster_26153648_34043448_11_0 :cluster_26153648_34043448_12_0 :cluster_26153648_34043448_4_0 :cluster_26153648_34043448_5_0 :cluster_26153648_34043448_6_0 :cluster_26153648_34043448_7_0 :cluster_26153648_34043448_8_0 :cluster_26153648_34043448_8_1 :cluster_26153648_34043448_13_0" shape="629.59,856.15 609.05,855.71 607.03,857.48 605.80,867.80 608.67,870.15 628.71,871.23">
        <request index="0"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="1"  response="00000000000" foes="10000100000" cont="0"/>
        <request index="2"  response="01110000000" foes="01111100000" cont="1"/>
        <request index="3"  response="01100000000" foes="01100000000" cont="1"/>
        <request index="4"  response="01100000000" foes="01100000000" cont="0"/>
        <request index="5"  response="01100000111" foes="11100000111" cont="0"/>
        <request index="6"  response="00010000100" foes="00010000100" cont="0"/>
        <request index="7"  response="00000000000" foes="00001000100" cont="0"/>
        <request index="8"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="9"  response="00000000000" foes="00000111100" cont="0"/>
        <request index="10" response="00000100011" foes="00000100011" cont="1"/>
    </junction>
    <junction id="cluster_26153656_34673725" type="priority" x="548.94" y="626.67" incLanes="8034799#6_0 8034799#6_1 30425847#0_0 30425847#0_1 30425847#0_2 25363135#2_0 25363135#2_1 23209601#2_0 23209601#2_1 23209601#2_2" intLanes=":cluster_26153656_34673725_0_0 :cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_3_0 :cluster_26153656_34673725_4_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_18_0 :cluster_26153656_34673725_19_0 :cluster_26153656_34673725_9_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0 :cluster_26153656_34673725_12_0 :cluster_26153656_34673725_13_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_14_1 :cluster_26153656_34673725_20_0 :cluster_26153656_34673725_21_0" shape="544.15,639.92 554.54,639.58 556.47,637.65 556.98,616.16 553.82,613.98 543.42,614.23 541.47,616.33 541.69,637.46">
        <request index="0"  response="000000000001100000" foes="000000000001100000" cont="0"/>
        <request index="1"  response="011110000011100000" foes="011111100011100000" cont="0"/>
        <request index="2"  response="011100010011100000" foes="011100010111100000" cont="0"/>
        <request index="3"  response="010000010000010000" foes="010000010000010000" cont="0"/>
        <request index="4"  response="000000000000000000" foes="010000010000001000" cont="0"/>
        <request index="5"  response="000000000000000000" foes="110000110000000111" cont="0"/>
        <request index="6"  response="000000000000000000" foes="110000110000000111" cont="0"/>
        <request index="7"  response="001110000000000000" foes="001111110000000110" cont="1"/>
        <request index="8"  response="001100000000000100" foes="001100000000000100" cont="1"/>
        <request index="9"  response="001100000000000000" foes="001100000000000000" cont="0"/>
        <request index="10" response="011100000011110000" foes="011100000011111100" cont="0"/>
        <request index="11" response="011100000011100010" foes="111100000011100010" cont="0"/>
        <request index="12" response="000010000010000010" foes="000010000010000010" cont="0"/>
        <request index="13" response="000000000000000000" foes="000001000010000010" cont="0"/>
        <request index="14" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="15" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="16" response="000000000001110000" foes="000000110001111110" cont="1"/>
        <request index="17" response="000000100001100000" foes="000000100001100000" cont="1"/>
    </junction>
    <junction id="cluster_269964112_269964114" type="priority" x="867.78" y="712.97" incLanes="61734682#1_0 61734682#1_1 61734682#1_2 -38167741#1_0 -38167741#1_1 23207363#0_0 23207363#0_1 23207363#0_2 38167738#8_0 38167738#8_1" intLanes=":cluster_269964112_269964114_0_0 :cluster_269964112_269964114_1_0 :cluster_269964112_269964114_1_1 :cluster_269964112_269964114_18_0 :cluster_269964112_269964114_19_0 :cluster_269964112_269964114_5_0 :cluster_269964112_269964114_6_0 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_8_0 :cluster_269964112_269964114_9_0 :cluster_269964112_269964114_10_0 :cluster_269964112_269964114_10_1 :cluster_269964112_269964114_20_0 :cluster_269964112_269964114_21_0 :cluster_269964112_269964114_14_0 :cluster_269964112_269964114_15_0 :cluster_269964112_269964114_16_0 :cluster_269964112_269964114_17_0" shape="870.98,726.20 879.62,706.00 876.83,701.83 866.95,698.56 864.47,699.71 856.16,720.21 858.65,723.88 868.46,727.34">
        <request index="0"  response="000000000000000000" foes="100001000001000000" cont="0"/>
        <request index="1"  response="000000000000000000" foes="011111000011000000" cont="0"/>
        <request index="2"  response="000000000000000000" foes="011111000011000000" cont="0"/>
        <request index="3"  response="000000111000000000" foes="011000111111000000" cont="1"/>
        <request index="4"  response="010000110000000000" foes="010000110000000000" cont="1"/>
        <request index="5"  response="000000110000000000" foes="000000110000000000" cont="0"/>
        <request index="6"  response="000001110000001111" foes="110001110000001111" cont="0"/>
        <request index="7"  response="011001110000001110" foes="011011110000001110" cont="0"/>
        <request index="8"  response="001000001000001000" foes="001000001000001000" cont="0"/>
        <request index="9"  response="000000000000000000" foes="001000000100001000" cont="0"/>
        <request index="10" response="000000000000000000" foes="011000000011111000" cont="0"/>
        <request index="11" response="000000000000000000" foes="011000000011111000" cont="0"/>
        <request index="12" response="000000000000000111" foes="111000000011000111" cont="1"/>
        <request index="13" response="000000000010000110" foes="000000000010000110" cont="1"/>
        <request index="14" response="000000000000000110" foes="000000000000000110" cont="0"/>
        <request index="15" response="000001111000001110" foes="000001111110001110" cont="0"/>
        <request index="16" response="000001110001001110" foes="000001110011011110" cont="0"/>
        <request index="17" response="000001000001000001" foes="000001000001000001" cont="0"/>
    </junction>
    <junction id="cluster_270703615_622360014" type="right_before_left" x="381.82" y="469.08" incLanes="-25363167_0 5563258#0_0 -49047248_0 -5563258#2_0" intLanes=":cluster_270703615_622360014_0_0 :cluster_270703615_622360014_1_0 :cluster_270703615_622360014_2_0 :cluster_270703615_622360014_3_0 :cluster_270703615_622360014_4_0 :cluster_270703615_622360014_5_0 :cluster_270703615_622360014_6_0 :cluster_270703615_622360014_7_0 :cluster_270703615_622360014_8_0 :cluster_270703615_622360014_9_0 :cluster_270703615_622360014_10_0 :cluster_270703615_622360014_11_0 :cluster_270703615_622360014_12_0 :cluster_270703615_622360014_13_0 :cluster_270703615_622360014_14_0 :cluster_270703615_622360014_15_0" shape="387.20,464.68 387.18,458.28 385.78,456.79 379.39,456.37 376.76,473.32 376.57,479.72 378.16,481.25 384.56,481.26">
        <request index="0"  response="0000000000000000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000000000000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110001100000000" foes="0110001111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000111" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0011000000000110" foes="0111111000000110" cont="0"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0000000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0000000001100011" foes="1110000001100011" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000011100000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000011001110000" foes="0000011001111110" cont="0"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="0"/>
    </junction>
    <junction id="cluster_339975567_43242046" type="priority" x="929.45" y="527.76" incLanes="30738461_0 -38167741#5_0 -38167741#5_1 5724307_0 5724307_1 38167741#3_0 38167741#3_1" intLanes=":cluster_339975567_43242046_0_0 :cluster_339975567_43242046_1_0 :cluster_339975567_43242046_2_0 :cluster_339975567_43242046_3_0 :cluster_339975567_43242046_4_0 :cluster_339975567_43242046_5_0 :cluster_339975567_43242046_16_0 :cluster_339975567_43242046_17_0 :cluster_339975567_43242046_8_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_10_0 :cluster_339975567_43242046_11_0 :cluster_339975567_43242046_12_0 :cluster_339975567_43242046_13_0 :cluster_339975567_43242046_18_0 :cluster_339975567_43242046_19_0" shape="934.99,532.60 938.08,527.00 936.36,524.35 926.86,520.12 923.84,522.09 920.44,531.92 921.82,534.48 931.67,537.81">
        <request index="0"  response="0000000000100000" foes="1000010000100000" cont="0"/>
        <request index="1"  response="0111000001100000" foes="0111110001100000" cont="0"/>
        <request index="2"  response="0110001101100000" foes="0110001111100000" cont="0"/>
        <request index="3"  response="0100001000010000" foes="0100001000010000" cont="0"/>
        <request index="4"  response="0000000000000000" foes="0100001000001000" cont="0"/>
        <request index="5"  response="0000000000000000" foes="1100011000000111" cont="0"/>
        <request index="6"  response="0111000000000000" foes="0111111000000110" cont="1"/>
        <request index="7"  response="0010000100000100" foes="0010000100000100" cont="1"/>
        <request index="8"  response="0010000000000000" foes="0010000010000100" cont="0"/>
        <request index="9"  response="0110000001110000" foes="0110000001111100" cont="0"/>
        <request index="10" response="0110000001100011" foes="1110000001100011" cont="0"/>
        <request index="11" response="0001000001000010" foes="0001000001000010" cont="0"/>
        <request index="12" response="0000000000000000" foes="0000100001000010" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000011111000110" cont="0"/>
        <request index="14" response="0000000000110000" foes="0000011001111110" cont="1"/>
        <request index="15" response="0000010000100001" foes="0000010000100001" cont="1"/>
    </junction>

    <junction id=":1192507866_4_0" type="internal" x="525.24" y="789.23" incLanes=":1192507866_1_0 -103268088#0_0" intLanes=":1192507866_2_0"/>
    <junction id=":1192507866_5_0" type="internal" x="524.97" y="786.84" incLanes=":1192507866_3_0 26384298_0" intLanes=":1192507866_0_0"/>
    <junction id=":1356130757_9_0" type="internal" x="546.77" y="570.65" incLanes=":1356130757_2_0 -121068757_0 25363135#1_1" intLanes=":1356130757_3_0 :1356130757_7_0"/>
    <junction id=":1356130757_10_0" type="internal" x="548.39" y="565.21" incLanes=":1356130757_4_0 -25363135#2_1" intLanes=":1356130757_0_0 :1356130757_1_0 :1356130757_7_0 :1356130757_8_0"/>
    <junction id=":1356130757_11_0" type="internal" x="548.16" y="563.55" incLanes=":1356130757_5_0 -121068757_0 -25363135#2_1" intLanes=":1356130757_1_0 :1356130757_6_0"/>
    <junction id=":1356135514_9_0" type="internal" x="492.08" y="847.15" incLanes=":1356135514_1_0 -206498911#3_1" intLanes=":1356135514_4_0 :1356135514_5_0 :1356135514_6_0 :1356135514_7_0"/>
    <junction id=":1356135514_10_0" type="internal" x="493.81" y="847.25" incLanes=":1356135514_2_0 -121069900_0 -206498911#3_1" intLanes=":1356135514_3_0 :1356135514_7_0"/>
    <junction id=":1356135514_11_0" type="internal" x="487.16" y="844.55" incLanes=":1356135514_8_0 -121069900_0 206498911#2_1" intLanes=":1356135514_0_0 :1356135514_4_0"/>
    <junction id=":1367507447_9_0" type="internal" x="549.78" y="679.06" incLanes=":1367507447_1_0 -8034799#5_1" intLanes=":1367507447_4_0 :1367507447_5_0 :1367507447_6_0 :1367507447_7_0"/>
    <junction id=":1367507447_10_0" type="internal" x="550.03" y="680.74" incLanes=":1367507447_2_0 -122351619_0 -8034799#5_1" intLanes=":1367507447_3_0 :1367507447_7_0"/>
    <junction id=":1367507447_11_0" type="internal" x="551.35" y="673.68" incLanes=":1367507447_8_0 -122351619_0 8034799#4_1" intLanes=":1367507447_0_0 :1367507447_4_0"/>
    <junction id=":1424270250_9_0" type="internal" x="795.88" y="931.21" incLanes=":1424270250_1_0 38167738#0_1" intLanes=":1424270250_4_0 :1424270250_5_0 :1424270250_6_0 :1424270250_7_0"/>
    <junction id=":1424270250_10_0" type="internal" x="796.25" y="929.59" incLanes=":1424270250_2_0 129013950_0 38167738#0_1" intLanes=":1424270250_3_0 :1424270250_7_0"/>
    <junction id=":1424270250_11_0" type="internal" x="792.43" y="935.80" incLanes=":1424270250_8_0 -38167738#1_1 129013950_0" intLanes=":1424270250_0_0 :1424270250_4_0"/>
    <junction id=":1424274807_9_0" type="internal" x="845.74" y="779.73" incLanes=":1424274807_5_0 -129014453_0 38167738#6_1" intLanes=":1424274807_1_0 :1424274807_6_0"/>
    <junction id=":1424274807_10_0" type="internal" x="842.61" y="783.32" incLanes=":1424274807_7_0 -38167738#7_1" intLanes=":1424274807_1_0 :1424274807_2_0 :1424274807_3_0 :1424274807_4_0"/>
    <junction id=":1424274807_11_0" type="internal" x="842.62" y="784.18" incLanes=":1424274807_8_0 -129014453_0 -38167738#7_1" intLanes=":1424274807_0_0 :1424274807_4_0"/>
    <junction id=":1476473559_9_0" type="internal" x="567.47" y="813.81" incLanes=":1476473559_1_0 -8034799#2_1" intLanes=":1476473559_4_0 :1476473559_5_0 :1476473559_6_0 :1476473559_7_0"/>
    <junction id=":1476473559_10_0" type="internal" x="568.57" y="816.27" incLanes=":1476473559_2_0 -134220300_0 -8034799#2_1" intLanes=":1476473559_3_0 :1476473559_7_0"/>
    <junction id=":1476473559_11_0" type="internal" x="567.64" y="808.98" incLanes=":1476473559_8_0 -134220300_0 8034799#1_1" intLanes=":1476473559_0_0 :1476473559_4_0"/>
    <junction id=":1476473564_9_0" type="internal" x="573.93" y="831.29" incLanes=":1476473564_1_0 -8034799#1_1" intLanes=":1476473564_4_0 :1476473564_5_0 :1476473564_6_0 :1476473564_7_0"/>
    <junction id=":1476473564_10_0" type="internal" x="574.99" y="833.69" incLanes=":1476473564_2_0 -134220302_0 -8034799#1_1" intLanes=":1476473564_3_0 :1476473564_7_0"/>
    <junction id=":1476473564_11_0" type="internal" x="573.95" y="826.17" incLanes=":1476473564_8_0 -134220302_0 8034799#0_1" intLanes=":1476473564_0_0 :1476473564_4_0"/>
    <junction id=":1771199559_16_0" type="internal" x="939.82" y="473.72" incLanes=":1771199559_1_0 64797654#5_0 64797654#5_1" intLanes=":1771199559_6_0 :1771199559_7_0 :1771199559_8_0 :1771199559_9_0 :1771199559_10_0 :1771199559_12_0 :1771199559_13_0 :1771199559_14_0"/>
    <junction id=":1771199559_17_0" type="internal" x="941.67" y="475.05" incLanes=":1771199559_2_0 -165574143_1 33049407#2_1 64797654#5_0 64797654#5_1" intLanes=":1771199559_4_0 :1771199559_5_0 :1771199559_9_0 :1771199559_10_0 :1771199559_13_0 :1771199559_14_0"/>
    <junction id=":1835408176_9_0" type="internal" x="564.50" y="805.04" incLanes=":1835408176_1_0 -8034799#3_1" intLanes=":1835408176_4_0 :1835408176_5_0 :1835408176_6_0 :1835408176_7_0"/>
    <junction id=":1835408176_10_0" type="internal" x="565.32" y="806.98" incLanes=":1835408176_2_0 -25952467_0 -8034799#3_1" intLanes=":1835408176_3_0 :1835408176_7_0"/>
    <junction id=":1835408176_11_0" type="internal" x="564.81" y="800.09" incLanes=":1835408176_8_0 -25952467_0 8034799#2_1" intLanes=":1835408176_0_0 :1835408176_4_0"/>
    <junction id=":260700546_9_0" type="internal" x="517.34" y="851.22" incLanes=":260700546_1_0 -206498911#2_1" intLanes=":260700546_4_0 :260700546_5_0 :260700546_6_0 :260700546_7_0"/>
    <junction id=":260700546_10_0" type="internal" x="519.00" y="851.31" incLanes=":260700546_2_0 -206498911#2_1 103268088#1_0" intLanes=":260700546_3_0 :260700546_7_0"/>
    <junction id=":260700546_11_0" type="internal" x="512.33" y="848.62" incLanes=":260700546_8_0 103268088#1_0 206498911#1_1" intLanes=":260700546_0_0 :260700546_4_0"/>
    <junction id=":26155586_4_0" type="internal" x="619.05" y="920.24" incLanes=":26155586_1_0 206498903_1" intLanes=":26155586_2_0"/>
    <junction id=":26189950_9_0" type="internal" x="755.09" y="954.67" incLanes=":26189950_1_0 -7782975#4_1" intLanes=":26189950_4_0 :26189950_5_0 :26189950_6_0 :26189950_7_0"/>
    <junction id=":26189950_10_0" type="internal" x="755.61" y="954.30" incLanes=":26189950_2_0 -26562389#0_0 -7782975#4_1" intLanes=":26189950_3_0 :26189950_7_0"/>
    <junction id=":26189950_11_0" type="internal" x="748.27" y="954.41" incLanes=":26189950_8_0 -26562389#0_0 7782975#3_1" intLanes=":26189950_0_0 :26189950_4_0"/>
    <junction id=":264778809_9_0" type="internal" x="541.79" y="473.66" incLanes=":264778809_1_0 33070760#2_1" intLanes=":264778809_4_0 :264778809_5_0 :264778809_6_0 :264778809_7_0"/>
    <junction id=":264778809_10_0" type="internal" x="542.10" y="475.52" incLanes=":264778809_2_0 -24396404_0 33070760#2_1" intLanes=":264778809_3_0 :264778809_7_0"/>
    <junction id=":264778809_11_0" type="internal" x="543.23" y="468.40" incLanes=":264778809_8_0 -24396404_0 -33070760#3_1" intLanes=":264778809_0_0 :264778809_4_0"/>
    <junction id=":266777507_9_0" type="internal" x="1134.82" y="609.62" incLanes=":266777507_1_0 33049407#6_1 64797654#9_0 64797654#9_1" intLanes=":266777507_3_0 :266777507_4_0 :266777507_6_0 :266777507_7_0"/>
    <junction id=":269964106_16_0" type="internal" x="789.73" y="948.88" incLanes=":269964106_6_0 25068137_1" intLanes=":269964106_1_0 :269964106_2_0 :269964106_9_0 :269964106_10_0 :269964106_11_0 :269964106_12_0 :269964106_13_0"/>
    <junction id=":269964106_17_0" type="internal" x="790.65" y="945.62" incLanes=":269964106_7_0 -7782975#3_1 25068137_1 7782975#2_1" intLanes=":269964106_2_0 :269964106_8_0 :269964106_13_0"/>
    <junction id=":269964106_18_0" type="internal" x="785.45" y="955.93" incLanes=":269964106_14_0 -38167738#0_1" intLanes=":269964106_1_0 :269964106_2_0 :269964106_3_0 :269964106_4_0 :269964106_5_0 :269964106_9_0 :269964106_10_0"/>
    <junction id=":269964106_19_0" type="internal" x="784.49" y="959.23" incLanes=":269964106_15_0 -38167738#0_1 -7782975#3_1 7782975#2_1" intLanes=":269964106_0_0 :269964106_5_0 :269964106_10_0"/>
    <junction id=":269964113_17_0" type="internal" x="955.25" y="486.29" incLanes=":269964113_2_0 33049407#3_1 38167741#5_1 64797654#6_0 64797654#6_1" intLanes=":269964113_4_0 :269964113_5_0 :269964113_8_0 :269964113_9_0 :269964113_9_1 :269964113_14_0 :269964113_15_0"/>
    <junction id=":27557127_6_0" type="internal" x="787.51" y="351.09" incLanes=":27557127_1_0 64797654#2_0 64797654#2_1" intLanes=":27557127_3_0 :27557127_4_0"/>
    <junction id=":277697625_5_0" type="internal" x="341.33" y="452.47" incLanes=":277697625_1_0 -25485133#1_0" intLanes=":277697625_3_0"/>
    <junction id=":277697625_6_0" type="internal" x="336.28" y="455.13" incLanes=":277697625_4_0 25485133#0_0" intLanes=":277697625_0_0"/>
    <junction id=":277697633_9_0" type="internal" x="367.45" y="401.38" incLanes=":277697633_5_0 -5088373#2_1 50005239#2_0" intLanes=":277697633_1_0 :277697633_6_0"/>
    <junction id=":277697633_10_0" type="internal" x="362.20" y="400.11" incLanes=":277697633_7_0 5088373#1_1" intLanes=":277697633_1_0 :277697633_2_0 :277697633_3_0 :277697633_4_0"/>
    <junction id=":277697633_11_0" type="internal" x="360.62" y="400.52" incLanes=":277697633_8_0 50005239#2_0 5088373#1_1" intLanes=":277697633_0_0 :277697633_4_0"/>
    <junction id=":278878848_9_0" type="internal" x="622.50" y="425.36" incLanes=":278878848_1_0 5724308#0_1" intLanes=":278878848_4_0 :278878848_5_0 :278878848_6_0 :278878848_7_0"/>
    <junction id=":278878848_10_0" type="internal" x="624.09" y="425.71" incLanes=":278878848_2_0 24038475#2_0 5724308#0_1" intLanes=":278878848_3_0 :278878848_7_0"/>
    <junction id=":278878848_11_0" type="internal" x="617.98" y="421.95" incLanes=":278878848_8_0 -5724308#1_1 24038475#2_0" intLanes=":278878848_0_0 :278878848_4_0"/>
    <junction id=":291185143_9_0" type="internal" x="840.48" y="796.43" incLanes=":291185143_1_0 38167738#4_1" intLanes=":291185143_4_0 :291185143_5_0 :291185143_6_0 :291185143_7_0"/>
    <junction id=":291185143_10_0" type="internal" x="840.83" y="794.76" incLanes=":291185143_2_0 26562389#5_0 38167738#4_1" intLanes=":291185143_3_0 :291185143_7_0"/>
    <junction id=":291185143_11_0" type="internal" x="837.16" y="800.88" incLanes=":291185143_8_0 -38167738#5_1 26562389#5_0" intLanes=":291185143_0_0 :291185143_4_0"/>
    <junction id=":291185412_9_0" type="internal" x="851.38" y="763.15" incLanes=":291185412_1_0 38167738#7_1" intLanes=":291185412_4_0 :291185412_5_0 :291185412_6_0 :291185412_7_0"/>
    <junction id=":291185412_10_0" type="internal" x="851.73" y="761.52" incLanes=":291185412_2_0 26562404#2_0 38167738#7_1" intLanes=":291185412_3_0 :291185412_7_0"/>
    <junction id=":291185412_11_0" type="internal" x="848.01" y="767.51" incLanes=":291185412_8_0 -38167738#8_1 26562404#2_0" intLanes=":291185412_0_0 :291185412_4_0"/>
    <junction id=":293695864_9_0" type="internal" x="843.34" y="787.15" incLanes=":293695864_5_0 -26775981#0_0 38167738#5_1" intLanes=":293695864_1_0 :293695864_6_0"/>
    <junction id=":293695864_10_0" type="internal" x="840.57" y="789.86" incLanes=":293695864_7_0 -38167738#6_1" intLanes=":293695864_1_0 :293695864_2_0 :293695864_3_0 :293695864_4_0"/>
    <junction id=":293695864_11_0" type="internal" x="840.20" y="791.57" incLanes=":293695864_8_0 -26775981#0_0 -38167738#6_1" intLanes=":293695864_0_0 :293695864_4_0"/>
    <junction id=":293695883_5_0" type="internal" x="1007.63" y="851.55" incLanes=":293695883_1_0 -31281702#1_0" intLanes=":293695883_2_0"/>
    <junction id=":293695883_6_0" type="internal" x="1011.26" y="847.18" incLanes=":293695883_3_0 31281702#0_0" intLanes=":293695883_0_0"/>
    <junction id=":293696357_9_0" type="internal" x="925.22" y="997.79" incLanes=":293696357_1_0 -7782975#1_1" intLanes=":293696357_4_0 :293696357_5_0 :293696357_6_0 :293696357_7_0"/>
    <junction id=":293696357_10_0" type="internal" x="926.65" y="998.08" incLanes=":293696357_2_0 -7782975#1_1 26776014#4_0" intLanes=":293696357_3_0 :293696357_7_0"/>
    <junction id=":293696357_11_0" type="internal" x="920.93" y="994.12" incLanes=":293696357_8_0 26776014#4_0 7782975#0_1" intLanes=":293696357_0_0 :293696357_4_0"/>
    <junction id=":293696530_9_0" type="internal" x="812.43" y="880.72" incLanes=":293696530_5_0 -26776026#0_0 38167738#2_1" intLanes=":293696530_1_0 :293696530_6_0"/>
    <junction id=":293696530_10_0" type="internal" x="809.03" y="885.25" incLanes=":293696530_7_0 -38167738#3_1" intLanes=":293696530_1_0 :293696530_2_0 :293696530_3_0 :293696530_4_0"/>
    <junction id=":293696530_11_0" type="internal" x="808.67" y="886.89" incLanes=":293696530_8_0 -26776026#0_0 -38167738#3_1" intLanes=":293696530_0_0 :293696530_4_0"/>
    <junction id=":34677659_9_0" type="internal" x="554.78" y="773.71" incLanes=":34677659_2_0 -24038534#0_0 -8034799#4_1" intLanes=":34677659_3_0 :34677659_7_0"/>
    <junction id=":34677659_10_0" type="internal" x="555.30" y="768.79" incLanes=":34677659_4_0 8034799#3_1" intLanes=":34677659_0_0 :34677659_1_0 :34677659_7_0 :34677659_8_0"/>
    <junction id=":34677659_11_0" type="internal" x="555.07" y="767.87" incLanes=":34677659_5_0 -24038534#0_0 8034799#3_1" intLanes=":34677659_1_0 :34677659_6_0"/>
    <junction id=":34677711_16_0" type="internal" x="531.96" y="347.35" incLanes=":34677711_2_0 33070760#0_1" intLanes=":34677711_5_0 :34677711_6_0 :34677711_7_0 :34677711_8_0 :34677711_9_0 :34677711_13_0 :34677711_14_0"/>
    <junction id=":34677711_17_0" type="internal" x="532.44" y="350.76" incLanes=":34677711_3_0 -24038475#0_0 -5088373#0_1 33070760#0_1" intLanes=":34677711_4_0 :34677711_9_0 :34677711_14_0"/>
    <junction id=":34677711_18_0" type="internal" x="533.41" y="340.56" incLanes=":34677711_10_0 -33070760#1_1" intLanes=":34677711_0_0 :34677711_1_0 :34677711_5_0 :34677711_6_0 :34677711_13_0 :34677711_14_0 :34677711_15_0"/>
    <junction id=":34677711_19_0" type="internal" x="533.10" y="338.53" incLanes=":34677711_11_0 -24038475#0_0 -33070760#1_1 -5088373#0_1" intLanes=":34677711_1_0 :34677711_6_0 :34677711_12_0"/>
    <junction id=":34677731_16_0" type="internal" x="388.92" y="397.12" incLanes=":34677731_6_0 -5088373#1_1" intLanes=":34677731_1_0 :34677731_2_0 :34677731_9_0 :34677731_10_0 :34677731_11_0 :34677731_12_0 :34677731_13_0"/>
    <junction id=":34677731_17_0" type="internal" x="392.34" y="395.70" incLanes=":34677731_7_0 -5088373#1_1 -5563258#0_0 -8013387_1" intLanes=":34677731_2_0 :34677731_8_0 :34677731_13_0"/>
    <junction id=":34677731_18_0" type="internal" x="380.28" y="397.68" incLanes=":34677731_14_0 5088373#0_1" intLanes=":34677731_1_0 :34677731_2_0 :34677731_3_0 :34677731_4_0 :34677731_5_0 :34677731_9_0 :34677731_10_0"/>
    <junction id=":34677731_19_0" type="internal" x="378.21" y="398.21" incLanes=":34677731_15_0 -5563258#0_0 -8013387_1 5088373#0_1" intLanes=":34677731_0_0 :34677731_5_0 :34677731_10_0"/>
    <junction id=":36854115_9_0" type="internal" x="880.88" y="676.27" incLanes=":36854115_1_0 38167741#1_1" intLanes=":36854115_4_0 :36854115_5_0 :36854115_6_0 :36854115_7_0"/>
    <junction id=":36854115_10_0" type="internal" x="881.21" y="674.73" incLanes=":36854115_2_0 -5237597_0 38167741#1_1" intLanes=":36854115_3_0 :36854115_7_0"/>
    <junction id=":36854115_11_0" type="internal" x="877.47" y="680.82" incLanes=":36854115_8_0 -38167741#2_1 -5237597_0" intLanes=":36854115_0_0 :36854115_4_0"/>
    <junction id=":378917495_9_0" type="internal" x="801.41" y="361.00" incLanes=":378917495_1_0 33049407#0_1 64797654#3_0 64797654#3_1" intLanes=":378917495_3_0 :378917495_4_0 :378917495_6_0 :378917495_7_0"/>
    <junction id=":429587901_4_0" type="internal" x="914.31" y="934.15" incLanes=":429587901_1_0 38306209_0" intLanes=":429587901_2_0"/>
    <junction id=":429587901_5_0" type="internal" x="912.99" y="932.46" incLanes=":429587901_3_0 -36943289#0_0" intLanes=":429587901_0_0"/>
    <junction id=":436828486_9_0" type="internal" x="859.70" y="909.70" incLanes=":436828486_2_0 -36943289#2_0 -37399605_0" intLanes=":436828486_3_0 :436828486_7_0"/>
    <junction id=":436828486_10_0" type="internal" x="857.03" y="906.88" incLanes=":436828486_4_0 36943289#1_0" intLanes=":436828486_0_0 :436828486_1_0 :436828486_7_0 :436828486_8_0"/>
    <junction id=":436828486_11_0" type="internal" x="856.08" y="906.79" incLanes=":436828486_5_0 -37399605_0 36943289#1_0" intLanes=":436828486_1_0 :436828486_6_0"/>
    <junction id=":436828502_9_0" type="internal" x="808.36" y="892.92" incLanes=":436828502_5_0 -37399604#0_0 38167738#1_1" intLanes=":436828502_1_0 :436828502_6_0"/>
    <junction id=":436828502_10_0" type="internal" x="805.01" y="897.40" incLanes=":436828502_7_0 -38167738#2_1" intLanes=":436828502_1_0 :436828502_2_0 :436828502_3_0 :436828502_4_0"/>
    <junction id=":436828502_11_0" type="internal" x="804.65" y="899.07" incLanes=":436828502_8_0 -37399604#0_0 -38167738#2_1" intLanes=":436828502_0_0 :436828502_4_0"/>
    <junction id=":440696682_9_0" type="internal" x="826.34" y="839.78" incLanes=":440696682_5_0 -37593790#0_0 38167738#3_1" intLanes=":440696682_1_0 :440696682_6_0"/>
    <junction id=":440696682_10_0" type="internal" x="822.96" y="844.31" incLanes=":440696682_7_0 -38167738#4_1" intLanes=":440696682_1_0 :440696682_2_0 :440696682_3_0 :440696682_4_0"/>
    <junction id=":440696682_11_0" type="internal" x="822.65" y="845.84" incLanes=":440696682_8_0 -37593790#0_0 -38167738#4_1" intLanes=":440696682_0_0 :440696682_4_0"/>
    <junction id=":442839558_8_0" type="internal" x="825.68" y="731.54" incLanes=":442839558_3_0 37752126#0_0" intLanes=":442839558_4_0"/>
    <junction id=":442839558_9_0" type="internal" x="822.94" y="732.72" incLanes=":442839558_5_0 -37752126#1_0" intLanes=":442839558_2_0"/>
    <junction id=":450519041_4_0" type="internal" x="859.84" y="853.56" incLanes=":450519041_1_0 37593790#1_0" intLanes=":450519041_2_0"/>
    <junction id=":450519041_5_0" type="internal" x="862.61" y="854.43" incLanes=":450519041_3_0 -38227185_0" intLanes=":450519041_0_0"/>
    <junction id=":467011002_9_0" type="internal" x="549.17" y="663.62" incLanes=":467011002_1_0 -8034799#6_1" intLanes=":467011002_4_0 :467011002_5_0 :467011002_6_0 :467011002_7_0"/>
    <junction id=":467011002_10_0" type="internal" x="549.43" y="665.48" incLanes=":467011002_2_0 -39085064_0 -8034799#6_1" intLanes=":467011002_3_0 :467011002_7_0"/>
    <junction id=":467011002_11_0" type="internal" x="550.77" y="658.37" incLanes=":467011002_8_0 -39085064_0 8034799#5_1" intLanes=":467011002_0_0 :467011002_4_0"/>
    <junction id=":480440288_9_0" type="internal" x="997.43" y="518.57" incLanes=":480440288_1_0 33049407#4_1 64797654#7_0 64797654#7_1" intLanes=":480440288_3_0 :480440288_4_0 :480440288_6_0 :480440288_7_0"/>
    <junction id=":564631546_9_0" type="internal" x="635.32" y="966.13" incLanes=":564631546_1_0 -108892340#1_1" intLanes=":564631546_4_0 :564631546_5_0 :564631546_6_0 :564631546_7_0"/>
    <junction id=":564631546_10_0" type="internal" x="636.11" y="967.64" incLanes=":564631546_2_0 -108892340#1_1 -44419041_0" intLanes=":564631546_3_0 :564631546_7_0"/>
    <junction id=":564631546_11_0" type="internal" x="635.04" y="960.57" incLanes=":564631546_8_0 -44419041_0 108892340#0_1" intLanes=":564631546_0_0 :564631546_4_0"/>
    <junction id=":59824154_9_0" type="internal" x="815.98" y="372.80" incLanes=":59824154_1_0 33049407#1_1 64797654#4_0 64797654#4_1" intLanes=":59824154_3_0 :59824154_4_0 :59824154_6_0 :59824154_7_0"/>
    <junction id=":59824195_9_0" type="internal" x="1024.44" y="538.45" incLanes=":59824195_1_0 33049407#5_1 64797654#8_0 64797654#8_1" intLanes=":59824195_3_0 :59824195_4_0 :59824195_6_0 :59824195_7_0"/>
    <junction id=":622336943_4_0" type="internal" x="333.29" y="449.70" incLanes=":622336943_1_0 -49042723#0_0" intLanes=":622336943_2_0"/>
    <junction id=":622336943_5_0" type="internal" x="335.24" y="449.44" incLanes=":622336943_3_0 49042724_0" intLanes=":622336943_0_0"/>
    <junction id=":622336955_9_0" type="internal" x="341.44" y="431.28" incLanes=":622336955_1_0 49042723#0_0" intLanes=":622336955_4_0 :622336955_5_0 :622336955_6_0 :622336955_7_0"/>
    <junction id=":622336955_10_0" type="internal" x="344.64" y="430.97" incLanes=":622336955_2_0 49042723#0_0 49042728_0" intLanes=":622336955_3_0 :622336955_7_0"/>
    <junction id=":622336955_11_0" type="internal" x="337.56" y="429.76" incLanes=":622336955_8_0 -49042723#1_0 49042728_0" intLanes=":622336955_0_0 :622336955_4_0"/>
    <junction id=":622336980_9_0" type="internal" x="340.97" y="428.07" incLanes=":622336980_4_0 -49042726#2_0 -49042728_0" intLanes=":622336980_1_0 :622336980_6_0"/>
    <junction id=":622336980_10_0" type="internal" x="340.56" y="426.36" incLanes=":622336980_7_0 49042726#1_0" intLanes=":622336980_1_0 :622336980_2_0 :622336980_3_0 :622336980_5_0"/>
    <junction id=":622336980_11_0" type="internal" x="337.36" y="426.68" incLanes=":622336980_8_0 -49042728_0 49042726#1_0" intLanes=":622336980_0_0 :622336980_3_0"/>
    <junction id=":622336990_9_0" type="internal" x="328.57" y="404.72" incLanes=":622336990_5_0 -5088373#4_1 49042726#2_0" intLanes=":622336990_1_0 :622336990_6_0"/>
    <junction id=":622336990_10_0" type="internal" x="323.12" y="403.37" incLanes=":622336990_7_0 5088373#3_1" intLanes=":622336990_1_0 :622336990_2_0 :622336990_3_0 :622336990_4_0"/>
    <junction id=":622336990_11_0" type="internal" x="321.46" y="403.69" incLanes=":622336990_8_0 49042726#2_0 5088373#3_1" intLanes=":622336990_0_0 :622336990_4_0"/>
    <junction id=":622336999_9_0" type="internal" x="345.50" y="403.35" incLanes=":622336999_5_0 -5088373#3_1 49042727_0" intLanes=":622336999_1_0 :622336999_6_0"/>
    <junction id=":622336999_10_0" type="internal" x="340.09" y="402.00" incLanes=":622336999_7_0 5088373#2_1" intLanes=":622336999_1_0 :622336999_2_0 :622336999_3_0 :622336999_4_0"/>
    <junction id=":622336999_11_0" type="internal" x="338.40" y="402.32" incLanes=":622336999_8_0 49042727_0 5088373#2_1" intLanes=":622336999_0_0 :622336999_4_0"/>
    <junction id=":667901703_8_0" type="internal" x="926.93" y="959.30" incLanes=":667901703_3_0 52572951#0_0" intLanes=":667901703_6_0"/>
    <junction id=":667901703_9_0" type="internal" x="922.98" y="966.09" incLanes=":667901703_7_0 -52572951#1_0" intLanes=":667901703_2_0"/>
    <junction id=":667901708_5_0" type="internal" x="930.76" y="918.49" incLanes=":667901708_2_0 -36943296#1_0" intLanes=":667901708_3_0"/>
    <junction id=":667901708_6_0" type="internal" x="926.91" y="925.10" incLanes=":667901708_4_0 36943296#0_0" intLanes=":667901708_1_0"/>
    <junction id=":667901709_9_0" type="internal" x="916.22" y="994.38" incLanes=":667901709_1_0 -7782975#2_1" intLanes=":667901709_4_0 :667901709_5_0 :667901709_6_0 :667901709_7_0"/>
    <junction id=":667901709_10_0" type="internal" x="917.82" y="994.68" incLanes=":667901709_2_0 -52572951#0_0 -7782975#2_1" intLanes=":667901709_3_0 :667901709_7_0"/>
    <junction id=":667901709_11_0" type="internal" x="911.89" y="990.90" incLanes=":667901709_8_0 -52572951#0_0 7782975#1_1" intLanes=":667901709_0_0 :667901709_4_0"/>
    <junction id=":765703090_4_0" type="internal" x="548.77" y="997.74" incLanes=":765703090_1_0 58149866#1_0" intLanes=":765703090_2_0"/>
    <junction id=":765703090_5_0" type="internal" x="546.06" y="996.45" incLanes=":765703090_3_0 -61284122_0" intLanes=":765703090_0_0"/>
    <junction id=":806390749_4_0" type="internal" x="300.64" y="595.80" incLanes=":806390749_1_0 -26384237#2_0" intLanes=":806390749_2_0"/>
    <junction id=":806390749_5_0" type="internal" x="303.84" y="595.76" incLanes=":806390749_3_0 26384237#1_0" intLanes=":806390749_0_0"/>
    <junction id=":853135507_4_0" type="internal" x="343.55" y="534.11" incLanes=":853135507_1_0 71763553_0" intLanes=":853135507_2_0"/>
    <junction id=":853135507_5_0" type="internal" x="346.23" y="533.63" incLanes=":853135507_3_0 -71763552_0" intLanes=":853135507_0_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_20_0" type="internal" x="672.18" y="634.99" incLanes=":cluster_104171179_28142770_28298581_28298587_3_0 166445412_1 166445412_2" intLanes=":cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_9_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_18_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_21_0" type="internal" x="682.93" y="638.61" incLanes=":cluster_104171179_28142770_28298581_28298587_4_0 166445405_1 166445412_1 166445412_2 4314834#3_2" intLanes=":cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_18_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_22_0" type="internal" x="667.97" y="638.42" incLanes=":cluster_104171179_28142770_28298581_28298587_8_0 4314834#3_1 4314834#3_2" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_13_0 :cluster_104171179_28142770_28298581_28298587_14_0 :cluster_104171179_28142770_28298581_28298587_15_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_23_0" type="internal" x="672.85" y="626.52" incLanes=":cluster_104171179_28142770_28298581_28298587_9_0 166445407_2 166445412_1 4314834#3_1 4314834#3_2" intLanes=":cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_24_0" type="internal" x="667.38" y="642.38" incLanes=":cluster_104171179_28142770_28298581_28298587_13_0 166445407_1 166445407_2" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_18_0 :cluster_104171179_28142770_28298581_28298587_19_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_25_0" type="internal" x="657.28" y="640.20" incLanes=":cluster_104171179_28142770_28298581_28298587_14_0 166445405_2 166445407_1 166445407_2 4314834#3_1" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_15_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_26_0" type="internal" x="673.75" y="640.24" incLanes=":cluster_104171179_28142770_28298581_28298587_18_0 166445405_1 166445405_2" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_4_0 :cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_13_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_27_0" type="internal" x="668.17" y="653.17" incLanes=":cluster_104171179_28142770_28298581_28298587_19_0 166445405_1 166445405_2 166445407_1 166445412_2" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_13_0"/>
    <junction id=":cluster_26153648_34043448_11_0" type="internal" x="618.34" y="863.12" incLanes=":cluster_26153648_34043448_2_0 4314834#0_1 4314834#0_2" intLanes=":cluster_26153648_34043448_5_0 :cluster_26153648_34043448_6_0 :cluster_26153648_34043448_7_0 :cluster_26153648_34043448_8_0 :cluster_26153648_34043448_8_1"/>
    <junction id=":cluster_26153648_34043448_12_0" type="internal" x="617.76" y="858.61" incLanes=":cluster_26153648_34043448_3_0 -4304448#1_1 4314834#0_1 4314834#0_2" intLanes=":cluster_26153648_34043448_4_0 :cluster_26153648_34043448_8_0 :cluster_26153648_34043448_8_1"/>
    <junction id=":cluster_26153648_34043448_13_0" type="internal" x="620.03" y="868.12" incLanes=":cluster_26153648_34043448_10_0 -4304448#1_1 23204862_1 23204862_2" intLanes=":cluster_26153648_34043448_0_0 :cluster_26153648_34043448_0_1 :cluster_26153648_34043448_5_0"/>
    <junction id=":cluster_26153656_34673725_18_0" type="internal" x="550.07" y="624.64" incLanes=":cluster_26153656_34673725_7_0 23209601#2_1 23209601#2_2" intLanes=":cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0 :cluster_26153656_34673725_12_0 :cluster_26153656_34673725_13_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_14_1"/>
    <junction id=":cluster_26153656_34673725_19_0" type="internal" x="553.91" y="624.80" incLanes=":cluster_26153656_34673725_8_0 23209601#2_1 23209601#2_2 25363135#2_1 8034799#6_1" intLanes=":cluster_26153656_34673725_2_0 :cluster_26153656_34673725_9_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_14_1"/>
    <junction id=":cluster_26153656_34673725_20_0" type="internal" x="547.89" y="629.14" incLanes=":cluster_26153656_34673725_16_0 30425847#0_1 30425847#0_2" intLanes=":cluster_26153656_34673725_1_0 :cluster_26153656_34673725_2_0 :cluster_26153656_34673725_3_0 :cluster_26153656_34673725_4_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_11_0"/>
    <junction id=":cluster_26153656_34673725_21_0" type="internal" x="544.42" y="628.75" incLanes=":cluster_26153656_34673725_17_0 25363135#2_1 30425847#0_1 30425847#0_2 8034799#6_1" intLanes=":cluster_26153656_34673725_0_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_5_1 :cluster_26153656_34673725_11_0"/>
    <junction id=":cluster_269964112_269964114_18_0" type="internal" x="869.53" y="710.91" incLanes=":cluster_269964112_269964114_3_0 23207363#0_1 23207363#0_2" intLanes=":cluster_269964112_269964114_6_0 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_8_0 :cluster_269964112_269964114_9_0 :cluster_269964112_269964114_10_0 :cluster_269964112_269964114_10_1 :cluster_269964112_269964114_15_0 :cluster_269964112_269964114_16_0"/>
    <junction id=":cluster_269964112_269964114_19_0" type="internal" x="873.60" y="712.88" incLanes=":cluster_269964112_269964114_4_0 -38167741#1_1 23207363#0_1 23207363#0_2 38167738#8_1" intLanes=":cluster_269964112_269964114_5_0 :cluster_269964112_269964114_10_0 :cluster_269964112_269964114_10_1 :cluster_269964112_269964114_16_0"/>
    <junction id=":cluster_269964112_269964114_20_0" type="internal" x="866.04" y="715.14" incLanes=":cluster_269964112_269964114_12_0 61734682#1_1 61734682#1_2" intLanes=":cluster_269964112_269964114_0_0 :cluster_269964112_269964114_1_0 :cluster_269964112_269964114_1_1 :cluster_269964112_269964114_6_0 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_15_0 :cluster_269964112_269964114_16_0 :cluster_269964112_269964114_17_0"/>
    <junction id=":cluster_269964112_269964114_21_0" type="internal" x="862.04" y="713.22" incLanes=":cluster_269964112_269964114_13_0 -38167741#1_1 38167738#8_1 61734682#1_1 61734682#1_2" intLanes=":cluster_269964112_269964114_1_0 :cluster_269964112_269964114_1_1 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_14_0"/>
    <junction id=":cluster_339975567_43242046_16_0" type="internal" x="931.59" y="525.34" incLanes=":cluster_339975567_43242046_6_0 38167741#3_1 :cluster_339975567_43242046_14_0" intLanes=":cluster_339975567_43242046_18_0 :cluster_339975567_43242046_1_0 :cluster_339975567_43242046_2_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_10_0 :cluster_339975567_43242046_11_0 :cluster_339975567_43242046_12_0 :cluster_339975567_43242046_13_0 :cluster_339975567_43242046_14_0"/>
    <junction id=":cluster_339975567_43242046_17_0" type="internal" x="931.86" y="523.66" incLanes=":cluster_339975567_43242046_7_0 30738461_0 38167741#3_1 5724307_1" intLanes=":cluster_339975567_43242046_2_0 :cluster_339975567_43242046_8_0 :cluster_339975567_43242046_13_0"/>
    <junction id=":cluster_339975567_43242046_18_0" type="internal" x="928.26" y="531.35" incLanes=":cluster_339975567_43242046_14_0 -38167741#5_1" intLanes=":cluster_339975567_43242046_1_0 :cluster_339975567_43242046_2_0 :cluster_339975567_43242046_3_0 :cluster_339975567_43242046_4_0 :cluster_339975567_43242046_5_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_10_0"/>
    <junction id=":cluster_339975567_43242046_19_0" type="internal" x="926.37" y="534.75" incLanes=":cluster_339975567_43242046_15_0 -38167741#5_1 30738461_0 5724307_1" intLanes=":cluster_339975567_43242046_0_0 :cluster_339975567_43242046_5_0 :cluster_339975567_43242046_10_0"/>

    <connection from="-103268088#0" to="-26384298" fromLane="0" toLane="0" via=":1192507866_2_0" dir="s" state="M"/>
    <connection from="-103268088#0" to="103268088#0" fromLane="0" toLane="0" via=":1192507866_3_0" dir="t" state="m"/>
    <connection from="-103268088#1" to="121069898#0" fromLane="0" toLane="0" via=":1356135515_6_0" dir="r" state="M"/>
    <connection from="-103268088#1" to="-103268088#0" fromLane="0" toLane="0" via=":1356135515_7_0" dir="s" state="="/>
    <connection from="-103268088#1" to="103268088#1" fromLane="0" toLane="0" via=":1356135515_8_0" dir="t" state="="/>
    <connection from="-108892340#0" to="-7782975#4" fromLane="1" toLane="1" via=":53251264_2_0" dir="r" state="M"/>
    <connection from="-108892340#0" to="108892340#0" fromLane="1" toLane="1" via=":53251264_3_0" dir="t" state="m"/>
    <connection from="-108892340#1" to="44419041" fromLane="1" toLane="0" via=":564631546_6_0" dir="r" state="M"/>
    <connection from="-108892340#1" to="-108892340#0" fromLane="1" toLane="1" via=":564631546_7_0" dir="s" state="M"/>
    <connection from="-108892340#1" to="108892340#1" fromLane="1" toLane="1" via=":564631546_8_0" dir="t" state="m"/>
    <connection from="-121068757" to="-25363135#1" fromLane="0" toLane="1" via=":1356130757_6_0" dir="r" state="m"/>
    <connection from="-121068757" to="25363135#2" fromLane="0" toLane="1" via=":1356130757_7_0" dir="l" state="m"/>
    <connection from="-121068757" to="121068757" fromLane="0" toLane="0" via=":1356130757_8_0" dir="t" state="m"/>
    <connection from="-121068763" to="121068763" fromLane="0" toLane="0" via=":1356130767_0_0" dir="t" state="M"/>
    <connection from="-121068764" to="166445412" fromLane="0" toLane="1" via=":1356130728_0_0" dir="r" state="m"/>
    <connection from="-121068764" to="121068764" fromLane="0" toLane="0" via=":1356130728_1_0" dir="t" state="m"/>
    <connection from="-121068765" to="9363503#1" fromLane="0" toLane="1" via=":1356130740_2_0" dir="l" state="m"/>
    <connection from="-121068765" to="121068765" fromLane="0" toLane="0" via=":1356130740_3_0" dir="t" state="m"/>
    <connection from="-121069898#0" to="-103268088#0" fromLane="0" toLane="0" via=":1356135515_3_0" dir="r" state="M"/>
    <connection from="-121069898#0" to="103268088#1" fromLane="0" toLane="0" via=":1356135515_4_0" dir="l" state="="/>
    <connection from="-121069898#0" to="121069898#0" fromLane="0" toLane="0" via=":1356135515_5_0" dir="t" state="="/>
    <connection from="-121069898#1" to="-121069898#0" fromLane="0" toLane="0" via=":1356135516_2_0" dir="s" state="M"/>
    <connection from="-121069898#1" to="121069898#1" fromLane="0" toLane="0" via=":1356135516_3_0" dir="t" state="m"/>
    <connection from="-121069900" to="-206498911#2" fromLane="0" toLane="1" via=":1356135514_3_0" dir="r" state="m"/>
    <connection from="-121069900" to="206498911#3" fromLane="0" toLane="1" via=":1356135514_4_0" dir="l" state="m"/>
    <connection from="-121069900" to="121069900" fromLane="0" toLane="0" via=":1356135514_5_0" dir="t" state="m"/>
    <connection from="-122351619" to="-8034799#4" fromLane="0" toLane="1" via=":1367507447_3_0" dir="r" state="m"/>
    <connection from="-122351619" to="8034799#5" fromLane="0" toLane="1" via=":1367507447_4_0" dir="l" state="m"/>
    <connection from="-122351619" to="122351619" fromLane="0" toLane="0" via=":1367507447_5_0" dir="t" state="m"/>
    <connection from="-129013950" to="129013950" fromLane="0" toLane="0" via=":1424270251_2_0" dir="t" state="M"/>
    <connection from="-129014453" to="-38167738#6" fromLane="0" toLane="1" via=":1424274807_0_0" dir="r" state="m"/>
    <connection from="-129014453" to="38167738#7" fromLane="0" toLane="1" via=":1424274807_1_0" dir="l" state="m"/>
    <connection from="-129014453" to="129014453" fromLane="0" toLane="0" via=":1424274807_2_0" dir="t" state="m"/>
    <connection from="-134220300" to="-8034799#1" fromLane="0" toLane="1" via=":1476473559_3_0" dir="r" state="m"/>
    <connection from="-134220300" to="8034799#2" fromLane="0" toLane="1" via=":1476473559_4_0" dir="l" state="m"/>
    <connection from="-134220300" to="134220300" fromLane="0" toLane="0" via=":1476473559_5_0" dir="t" state="m"/>
    <connection from="-134220302" to="-8034799#0" fromLane="0" toLane="1" via=":1476473564_3_0" dir="r" state="m"/>
    <connection from="-134220302" to="8034799#1" fromLane="0" toLane="1" via=":1476473564_4_0" dir="l" state="m"/>
    <connection from="-134220302" to="134220302" fromLane="0" toLane="0" via=":1476473564_5_0" dir="t" state="m"/>
    <connection from="-136492644" to="136492644" fromLane="0" toLane="0" via=":1497216952_0_0" dir="t" state="M"/>
    <connection from="-159243113" to="5229164#1" fromLane="1" toLane="1" via=":34814866_4_0" dir="r" state="M"/>
    <connection from="-159243113" to="-165574143" fromLane="1" toLane="1" via=":34814866_5_0" dir="s" state="="/>
    <connection from="-159243113" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_6_0" dir="l" state="="/>
    <connection from="-159243113" to="159243113" fromLane="1" toLane="1" via=":34814866_7_0" dir="t" state="="/>
    <connection from="-165574143" to="33049407#3" fromLane="1" toLane="1" via=":1771199559_4_0" dir="r" state="m"/>
    <connection from="-165574143" to="64797654#6" fromLane="1" toLane="0" via=":1771199559_5_0" dir="R" state="m"/>
    <connection from="-165574143" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_6_0" dir="l" state="m"/>
    <connection from="-165574143" to="165574143" fromLane="1" toLane="1" via=":1771199559_7_0" dir="t" state="m"/>
    <connection from="-177688392" to="-177688397" fromLane="0" toLane="0" via=":260700116_4_0" dir="r" state="M"/>
    <connection from="-177688392" to="24038475#1" fromLane="0" toLane="0" via=":260700116_5_0" dir="L" state="="/>
    <connection from="-177688392" to="-24038475#0" fromLane="0" toLane="0" via=":260700116_6_0" dir="l" state="="/>
    <connection from="-177688392" to="177688392" fromLane="0" toLane="0" via=":260700116_7_0" dir="t" state="="/>
    <connection from="-177688397" to="177688397" fromLane="0" toLane="0" via=":1881108785_0_0" dir="t" state="M"/>
    <connection from="-179093197" to="179093197" fromLane="0" toLane="0" via=":363611097_0_0" dir="t" state="M"/>
    <connection from="-206498911#0" to="8034799#0" fromLane="1" toLane="1" via=":34677652_6_0" dir="r" state="M"/>
    <connection from="-206498911#0" to="-4304448#1" fromLane="1" toLane="1" via=":34677652_7_0" dir="s" state="="/>
    <connection from="-206498911#0" to="206498911#0" fromLane="1" toLane="1" via=":34677652_8_0" dir="t" state="="/>
    <connection from="-206498911#1" to="-206498911#0" fromLane="1" toLane="1" via=":247378385_6_0" dir="s" state="m"/>
    <connection from="-206498911#1" to="-22959383" fromLane="1" toLane="0" via=":247378385_7_0" dir="l" state="m"/>
    <connection from="-206498911#1" to="206498911#1" fromLane="1" toLane="1" via=":247378385_8_0" dir="t" state="m"/>
    <connection from="-206498911#2" to="-103268088#1" fromLane="1" toLane="0" via=":260700546_6_0" dir="r" state="M"/>
    <connection from="-206498911#2" to="-206498911#1" fromLane="1" toLane="1" via=":260700546_7_0" dir="s" state="M"/>
    <connection from="-206498911#2" to="206498911#2" fromLane="1" toLane="1" via=":260700546_8_0" dir="t" state="m"/>
    <connection from="-206498911#3" to="121069900" fromLane="1" toLane="0" via=":1356135514_6_0" dir="r" state="M"/>
    <connection from="-206498911#3" to="-206498911#2" fromLane="1" toLane="1" via=":1356135514_7_0" dir="s" state="M"/>
    <connection from="-206498911#3" to="206498911#3" fromLane="1" toLane="1" via=":1356135514_8_0" dir="t" state="m"/>
    <connection from="-22959383" to="22959383" fromLane="0" toLane="0" via=":1757034233_0_0" dir="t" state="M"/>
    <connection from="-24038475#0" to="33070760#1" fromLane="0" toLane="1" via=":34677711_4_0" dir="r" state="m"/>
    <connection from="-24038475#0" to="5088373#0" fromLane="0" toLane="1" via=":34677711_5_0" dir="s" state="m"/>
    <connection from="-24038475#0" to="-33070760#0" fromLane="0" toLane="1" via=":34677711_6_0" dir="l" state="m"/>
    <connection from="-24038475#0" to="24038475#0" fromLane="0" toLane="0" via=":34677711_7_0" dir="t" state="m"/>
    <connection from="-24038475#1" to="-24038475#0" fromLane="0" toLane="0" via=":260700116_12_0" dir="r" state="M"/>
    <connection from="-24038475#1" to="177688392" fromLane="0" toLane="0" via=":260700116_13_0" dir="R" state="="/>
    <connection from="-24038475#1" to="-177688397" fromLane="0" toLane="0" via=":260700116_14_0" dir="l" state="="/>
    <connection from="-24038475#1" to="24038475#1" fromLane="0" toLane="0" via=":260700116_15_0" dir="t" state="="/>
    <connection from="-24038475#2" to="-24038475#1" fromLane="0" toLane="0" via=":277310879_6_0" dir="s" state="M"/>
    <connection from="-24038475#2" to="25446022" fromLane="0" toLane="0" via=":277310879_7_0" dir="l" state="="/>
    <connection from="-24038475#2" to="24038475#2" fromLane="0" toLane="0" via=":277310879_8_0" dir="t" state="="/>
    <connection from="-24038534#0" to="8034799#4" fromLane="0" toLane="1" via=":34677659_6_0" dir="r" state="m"/>
    <connection from="-24038534#0" to="-8034799#3" fromLane="0" toLane="1" via=":34677659_7_0" dir="l" state="m"/>
    <connection from="-24038534#0" to="24038534#0" fromLane="0" toLane="0" via=":34677659_8_0" dir="t" state="m"/>
    <connection from="-24038534#1" to="-24038534#0" fromLane="0" toLane="0" via=":260700545_3_0" dir="s" state="M"/>
    <connection from="-24038534#1" to="26384298" fromLane="0" toLane="0" via=":260700545_4_0" dir="l" state="="/>
    <connection from="-24038534#1" to="24038534#1" fromLane="0" toLane="0" via=":260700545_5_0" dir="t" state="="/>
    <connection from="-24396404" to="33070760#3" fromLane="0" toLane="1" via=":264778809_3_0" dir="r" state="m"/>
    <connection from="-24396404" to="-33070760#2" fromLane="0" toLane="1" via=":264778809_4_0" dir="l" state="m"/>
    <connection from="-24396404" to="24396404" fromLane="0" toLane="0" via=":264778809_5_0" dir="t" state="m"/>
    <connection from="-25068137" to="25068137" fromLane="1" toLane="1" via=":269964108_0_0" dir="t" state="M"/>
    <connection from="-25068700" to="25068700" fromLane="1" toLane="1" via=":247378375_0_0" dir="t" state="M"/>
    <connection from="-25363135#0" to="7745716#0" fromLane="1" toLane="1" via=":35651461_0_0" dir="r" state="M"/>
    <connection from="-25363135#0" to="-33070760#3" fromLane="1" toLane="1" via=":35651461_1_0" dir="s" state="M"/>
    <connection from="-25363135#0" to="25363135#0" fromLane="1" toLane="1" via=":35651461_2_0" dir="t" state="="/>
    <connection from="-25363135#1" to="-25363135#0" fromLane="1" toLane="1" via=":276419026_0_0" dir="s" state="M"/>
    <connection from="-25363135#1" to="25363135#1" fromLane="1" toLane="1" via=":276419026_1_0" dir="t" state="="/>
    <connection from="-25363135#2" to="121068757" fromLane="1" toLane="0" via=":1356130757_0_0" dir="r" state="M"/>
    <connection from="-25363135#2" to="-25363135#1" fromLane="1" toLane="1" via=":1356130757_1_0" dir="s" state="M"/>
    <connection from="-25363135#2" to="25363135#2" fromLane="1" toLane="1" via=":1356130757_2_0" dir="t" state="m"/>
    <connection from="-25363167" to="5563258#2" fromLane="0" toLane="0" via=":cluster_270703615_622360014_0_0" dir="r" state="M"/>
    <connection from="-25363167" to="49047248" fromLane="0" toLane="0" via=":cluster_270703615_622360014_1_0" dir="s" state="="/>
    <connection from="-25363167" to="-5563258#0" fromLane="0" toLane="0" via=":cluster_270703615_622360014_2_0" dir="l" state="="/>
    <connection from="-25363167" to="25363167" fromLane="0" toLane="0" via=":cluster_270703615_622360014_3_0" dir="t" state="="/>
    <connection from="-25446022" to="24038475#2" fromLane="0" toLane="0" via=":277310879_0_0" dir="r" state="M"/>
    <connection from="-25446022" to="-24038475#1" fromLane="0" toLane="0" via=":277310879_1_0" dir="l" state="="/>
    <connection from="-25446022" to="25446022" fromLane="0" toLane="0" via=":277310879_2_0" dir="t" state="="/>
    <connection from="-25485133#0" to="50005239#0" fromLane="0" toLane="0" via=":277697623_6_0" dir="r" state="M"/>
    <connection from="-25485133#0" to="-25485133#2" fromLane="0" toLane="0" via=":277697623_7_0" dir="s" state="="/>
    <connection from="-25485133#0" to="25485133#0" fromLane="0" toLane="0" via=":277697623_8_0" dir="t" state="="/>
    <connection from="-25485133#1" to="-25485133#0" fromLane="0" toLane="0" via=":277697625_3_0" dir="s" state="M"/>
    <connection from="-25485133#1" to="25485133#1" fromLane="0" toLane="0" via=":277697625_4_0" dir="t" state="m"/>
    <connection from="-25485133#2" to="-25485133#1" fromLane="0" toLane="0" via=":277697630_1_0" dir="s" state="M"/>
    <connection from="-25485133#2" to="25485133#2" fromLane="0" toLane="0" via=":277697630_2_0" dir="t" state="m"/>
    <connection from="-25952467" to="-8034799#2" fromLane="0" toLane="1" via=":1835408176_3_0" dir="r" state="m"/>
    <connection from="-25952467" to="8034799#3" fromLane="0" toLane="1" via=":1835408176_4_0" dir="l" state="m"/>
    <connection from="-25952467" to="25952467" fromLane="0" toLane="0" via=":1835408176_5_0" dir="t" state="m"/>
    <connection from="-26384237#0" to="23209601#2" fromLane="0" toLane="1" via=":289047459_0_0" dir="r" state="m"/>
    <connection from="-26384237#0" to="26384237#0" fromLane="0" toLane="0" via=":289047459_1_0" dir="t" state="m"/>
    <connection from="-26384237#1" to="-26384237#2" fromLane="0" toLane="0" via=":289047549_3_0" dir="r" state="M"/>
    <connection from="-26384237#1" to="-26384237#0" fromLane="0" toLane="0" via=":289047549_4_0" dir="s" state="="/>
    <connection from="-26384237#1" to="26384237#1" fromLane="0" toLane="0" via=":289047549_5_0" dir="t" state="="/>
    <connection from="-26384237#2" to="-26384237#1" fromLane="0" toLane="0" via=":806390749_2_0" dir="s" state="M"/>
    <connection from="-26384237#2" to="26384237#2" fromLane="0" toLane="0" via=":806390749_3_0" dir="t" state="m"/>
    <connection from="-26384275#0" to="7745716#6" fromLane="0" toLane="1" via=":289047648_0_0" dir="r" state="m"/>
    <connection from="-26384275#0" to="26384275#0" fromLane="0" toLane="0" via=":289047648_1_0" dir="t" state="m"/>
    <connection from="-26384275#1" to="-26384275#0" fromLane="0" toLane="0" via=":1894312954_0_0" dir="s" state="M"/>
    <connection from="-26384275#1" to="26384275#1" fromLane="0" toLane="0" via=":1894312954_1_0" dir="t" state="m"/>
    <connection from="-26384275#2" to="-26384275#1" fromLane="0" toLane="0" via=":853135516_0_0" dir="s" state="M"/>
    <connection from="-26384275#2" to="26384275#2" fromLane="0" toLane="0" via=":853135516_1_0" dir="t" state="m"/>
    <connection from="-26384298" to="24038534#1" fromLane="0" toLane="0" via=":260700545_6_0" dir="r" state="M"/>
    <connection from="-26384298" to="-24038534#0" fromLane="0" toLane="0" via=":260700545_7_0" dir="l" state="="/>
    <connection from="-26384298" to="26384298" fromLane="0" toLane="0" via=":260700545_8_0" dir="t" state="="/>
    <connection from="-26562389#0" to="-7782975#3" fromLane="0" toLane="1" via=":26189950_3_0" dir="r" state="m"/>
    <connection from="-26562389#0" to="7782975#4" fromLane="0" toLane="1" via=":26189950_4_0" dir="l" state="m"/>
    <connection from="-26562389#0" to="26562389#0" fromLane="0" toLane="0" via=":26189950_5_0" dir="t" state="m"/>
    <connection from="-26562389#1" to="37601918" fromLane="0" toLane="0" via=":440765481_6_0" dir="r" state="M"/>
    <connection from="-26562389#1" to="-26562389#0" fromLane="0" toLane="0" via=":440765481_7_0" dir="s" state="="/>
    <connection from="-26562389#1" to="26562389#1" fromLane="0" toLane="0" via=":440765481_8_0" dir="t" state="="/>
    <connection from="-26562389#2" to="-26562389#1" fromLane="0" toLane="0" via=":1424270251_3_0" dir="s" state="M"/>
    <connection from="-26562389#2" to="26562389#2" fromLane="0" toLane="0" via=":1424270251_4_0" dir="t" state="m"/>
    <connection from="-26562389#3" to="26562391#0" fromLane="0" toLane="0" via=":291185195_6_0" dir="r" state="M"/>
    <connection from="-26562389#3" to="-26562389#2" fromLane="0" toLane="0" via=":291185195_7_0" dir="s" state="="/>
    <connection from="-26562389#3" to="26562389#3" fromLane="0" toLane="0" via=":291185195_8_0" dir="t" state="="/>
    <connection from="-26562389#4" to="26562396" fromLane="0" toLane="0" via=":291185192_3_0" dir="r" state="M"/>
    <connection from="-26562389#4" to="-26562389#3" fromLane="0" toLane="0" via=":291185192_4_0" dir="s" state="="/>
    <connection from="-26562389#4" to="26562389#4" fromLane="0" toLane="0" via=":291185192_5_0" dir="t" state="="/>
    <connection from="-26562389#5" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_0_0" dir="s" state="M"/>
    <connection from="-26562389#5" to="26562404#0" fromLane="0" toLane="0" via=":291185409_1_0" dir="l" state="="/>
    <connection from="-26562389#5" to="26562389#5" fromLane="0" toLane="0" via=":291185409_2_0" dir="t" state="="/>
    <connection from="-26562391#0" to="-26562389#2" fromLane="0" toLane="0" via=":291185195_3_0" dir="r" state="M"/>
    <connection from="-26562391#0" to="26562389#3" fromLane="0" toLane="0" via=":291185195_4_0" dir="l" state="="/>
    <connection from="-26562391#0" to="26562391#0" fromLane="0" toLane="0" via=":291185195_5_0" dir="t" state="="/>
    <connection from="-26562391#1" to="-26562391#0" fromLane="0" toLane="0" via=":291185194_0_0" dir="s" state="M"/>
    <connection from="-26562391#1" to="-26562396" fromLane="0" toLane="0" via=":291185194_1_0" dir="l" state="="/>
    <connection from="-26562391#1" to="26562391#1" fromLane="0" toLane="0" via=":291185194_2_0" dir="t" state="="/>
    <connection from="-26562396" to="-26562389#3" fromLane="0" toLane="0" via=":291185192_0_0" dir="r" state="M"/>
    <connection from="-26562396" to="26562389#4" fromLane="0" toLane="0" via=":291185192_1_0" dir="l" state="="/>
    <connection from="-26562396" to="26562396" fromLane="0" toLane="0" via=":291185192_2_0" dir="t" state="="/>
    <connection from="-26562404#0" to="26562389#5" fromLane="0" toLane="0" via=":291185409_3_0" dir="r" state="M"/>
    <connection from="-26562404#0" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_4_0" dir="l" state="="/>
    <connection from="-26562404#0" to="26562404#0" fromLane="0" toLane="0" via=":291185409_5_0" dir="t" state="="/>
    <connection from="-26562404#1" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_0_0" dir="s" state="M"/>
    <connection from="-26562404#1" to="-37752125#1" fromLane="0" toLane="0" via=":442839527_1_0" dir="l" state="="/>
    <connection from="-26562404#1" to="26562404#1" fromLane="0" toLane="0" via=":442839527_2_0" dir="t" state="="/>
    <connection from="-26562404#2" to="-26562404#1" fromLane="0" toLane="0" via=":442839529_0_0" dir="s" state="M"/>
    <connection from="-26562404#2" to="37752125#0" fromLane="0" toLane="0" via=":442839529_1_0" dir="l" state="="/>
    <connection from="-26562404#2" to="26562404#2" fromLane="0" toLane="0" via=":442839529_2_0" dir="t" state="="/>
    <connection from="-26775981#0" to="-38167738#5" fromLane="0" toLane="1" via=":293695864_0_0" dir="r" state="m"/>
    <connection from="-26775981#0" to="38167738#6" fromLane="0" toLane="1" via=":293695864_1_0" dir="l" state="m"/>
    <connection from="-26775981#0" to="26775981#0" fromLane="0" toLane="0" via=":293695864_2_0" dir="t" state="m"/>
    <connection from="-26775981#1" to="26775984" fromLane="0" toLane="0" via=":293696006_0_0" dir="r" state="M"/>
    <connection from="-26775981#1" to="-26775981#0" fromLane="0" toLane="0" via=":293696006_1_0" dir="s" state="="/>
    <connection from="-26775981#1" to="26775981#1" fromLane="0" toLane="0" via=":293696006_2_0" dir="t" state="="/>
    <connection from="-26775981#2" to="-36943301" fromLane="0" toLane="0" via=":429587899_0_0" dir="r" state="M"/>
    <connection from="-26775981#2" to="-26775981#1" fromLane="0" toLane="0" via=":429587899_1_0" dir="s" state="="/>
    <connection from="-26775981#2" to="26775981#2" fromLane="0" toLane="0" via=":429587899_2_0" dir="t" state="="/>
    <connection from="-26775981#3" to="26776014#0" fromLane="0" toLane="0" via=":293696234_0_0" dir="r" state="M"/>
    <connection from="-26775981#3" to="-26775981#2" fromLane="0" toLane="0" via=":293696234_1_0" dir="s" state="="/>
    <connection from="-26775981#3" to="26775981#3" fromLane="0" toLane="0" via=":293696234_2_0" dir="t" state="="/>
    <connection from="-26775984" to="-26775981#0" fromLane="0" toLane="0" via=":293696006_6_0" dir="r" state="M"/>
    <connection from="-26775984" to="26775981#1" fromLane="0" toLane="0" via=":293696006_7_0" dir="l" state="="/>
    <connection from="-26775984" to="26775984" fromLane="0" toLane="0" via=":293696006_8_0" dir="t" state="="/>
    <connection from="-26776014#0" to="-26775981#2" fromLane="0" toLane="0" via=":293696234_6_0" dir="r" state="M"/>
    <connection from="-26776014#0" to="26775981#3" fromLane="0" toLane="0" via=":293696234_7_0" dir="l" state="="/>
    <connection from="-26776014#0" to="26776014#0" fromLane="0" toLane="0" via=":293696234_8_0" dir="t" state="="/>
    <connection from="-26776014#1" to="36943296#0" fromLane="0" toLane="0" via=":293696352_0_0" dir="r" state="M"/>
    <connection from="-26776014#1" to="-26776014#0" fromLane="0" toLane="0" via=":293696352_1_0" dir="l" state="="/>
    <connection from="-26776014#1" to="26776014#1" fromLane="0" toLane="0" via=":293696352_2_0" dir="t" state="="/>
    <connection from="-26776014#2" to="-26776014#1" fromLane="0" toLane="0" via=":293696354_6_0" dir="r" state="M"/>
    <connection from="-26776014#2" to="-31288488" fromLane="0" toLane="0" via=":293696354_7_0" dir="s" state="="/>
    <connection from="-26776014#2" to="26776014#2" fromLane="0" toLane="0" via=":293696354_8_0" dir="t" state="="/>
    <connection from="-26776014#3" to="-26776014#2" fromLane="0" toLane="0" via=":293696356_3_0" dir="l" state="M"/>
    <connection from="-26776014#3" to="26776014#3" fromLane="0" toLane="0" via=":293696356_4_0" dir="t" state="="/>
    <connection from="-26776014#4" to="36943288#0" fromLane="0" toLane="0" via=":429587898_6_0" dir="r" state="M"/>
    <connection from="-26776014#4" to="-26776014#3" fromLane="0" toLane="0" via=":429587898_7_0" dir="s" state="="/>
    <connection from="-26776014#4" to="26776014#4" fromLane="0" toLane="0" via=":429587898_8_0" dir="t" state="="/>
    <connection from="-26776026#0" to="-38167738#2" fromLane="0" toLane="1" via=":293696530_0_0" dir="r" state="m"/>
    <connection from="-26776026#0" to="38167738#3" fromLane="0" toLane="1" via=":293696530_1_0" dir="l" state="m"/>
    <connection from="-26776026#0" to="26776026#0" fromLane="0" toLane="0" via=":293696530_2_0" dir="t" state="m"/>
    <connection from="-26776026#1" to="-26776026#0" fromLane="0" toLane="0" via=":293696558_0_0" dir="s" state="M"/>
    <connection from="-26776026#1" to="26776032" fromLane="0" toLane="0" via=":293696558_1_0" dir="l" state="="/>
    <connection from="-26776026#1" to="26776026#1" fromLane="0" toLane="0" via=":293696558_2_0" dir="t" state="="/>
    <connection from="-26776032" to="26776026#1" fromLane="0" toLane="0" via=":293696558_3_0" dir="r" state="M"/>
    <connection from="-26776032" to="-26776026#0" fromLane="0" toLane="0" via=":293696558_4_0" dir="l" state="="/>
    <connection from="-26776032" to="26776032" fromLane="0" toLane="0" via=":293696558_5_0" dir="t" state="="/>
    <connection from="-27059094" to="7745716#1" fromLane="0" toLane="1" via=":634580664_2_0" dir="r" state="m"/>
    <connection from="-27059094" to="27059094" fromLane="0" toLane="0" via=":634580664_3_0" dir="t" state="m"/>
    <connection from="-27059110#0" to="7745716#3" fromLane="0" toLane="1" via=":270703391_2_0" dir="l" state="m"/>
    <connection from="-27059110#0" to="27059110#0" fromLane="0" toLane="0" via=":270703391_3_0" dir="t" state="m"/>
    <connection from="-27059110#1" to="-27059110#0" fromLane="0" toLane="0" via=":467106195_2_0" dir="s" state="M"/>
    <connection from="-27059110#1" to="27059110#1" fromLane="0" toLane="0" via=":467106195_3_0" dir="t" state="m"/>
    <connection from="-30738461" to="30738461" fromLane="0" toLane="0" via=":339975562_0_0" dir="t" state="M"/>
    <connection from="-31281702#0" to="31281702#0" fromLane="0" toLane="0" via=":348042902_0_0" dir="t" state="M"/>
    <connection from="-31281702#1" to="-31281702#0" fromLane="0" toLane="0" via=":293695883_2_0" dir="r" state="M"/>
    <connection from="-31281702#1" to="31281702#1" fromLane="0" toLane="0" via=":293695883_3_0" dir="t" state="m"/>
    <connection from="-31288488" to="31288488" fromLane="0" toLane="0" via=":348042902_1_0" dir="t" state="M"/>
    <connection from="-33049407#0" to="33049438#0" fromLane="1" toLane="1" via=":27557127_0_0" dir="r" state="M"/>
    <connection from="-33049407#0" to="33049407#0" fromLane="1" toLane="1" via=":27557127_1_0" dir="t" state="m"/>
    <connection from="-33049407#0" to="64797654#3" fromLane="1" toLane="1" via=":27557127_2_0" dir="t" state="M"/>
    <connection from="-33049407#1" to="-33049407#0" fromLane="1" toLane="1" via=":378917495_0_0" dir="s" state="M"/>
    <connection from="-33049407#1" to="33049407#1" fromLane="1" toLane="1" via=":378917495_1_0" dir="t" state="m"/>
    <connection from="-33049407#1" to="64797654#4" fromLane="1" toLane="1" via=":378917495_2_0" dir="t" state="m"/>
    <connection from="-33049407#2" to="-33049407#1" fromLane="1" toLane="1" via=":59824154_0_0" dir="s" state="M"/>
    <connection from="-33049407#2" to="33049407#2" fromLane="1" toLane="1" via=":59824154_1_0" dir="t" state="m"/>
    <connection from="-33049407#2" to="64797654#5" fromLane="1" toLane="0" via=":59824154_2_0" dir="t" state="m"/>
    <connection from="-33049407#3" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_0_0" dir="s" state="M"/>
    <connection from="-33049407#3" to="165574143" fromLane="1" toLane="1" via=":1771199559_1_0" dir="l" state="m"/>
    <connection from="-33049407#3" to="33049407#3" fromLane="1" toLane="1" via=":1771199559_2_0" dir="t" state="m"/>
    <connection from="-33049407#3" to="64797654#6" fromLane="1" toLane="0" via=":1771199559_3_0" dir="t" state="m"/>
    <connection from="-33049407#4" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_0_0" dir="r" state="M"/>
    <connection from="-33049407#4" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_1_0" dir="s" state="M"/>
    <connection from="-33049407#4" to="33049407#4" fromLane="1" toLane="1" via=":269964113_2_0" dir="t" state="m"/>
    <connection from="-33049407#4" to="64797654#7" fromLane="1" toLane="0" via=":269964113_3_0" dir="t" state="m"/>
    <connection from="-33049407#5" to="-33049407#4" fromLane="1" toLane="1" via=":480440288_0_0" dir="s" state="M"/>
    <connection from="-33049407#5" to="33049407#5" fromLane="1" toLane="1" via=":480440288_1_0" dir="t" state="m"/>
    <connection from="-33049407#5" to="64797654#8" fromLane="1" toLane="0" via=":480440288_2_0" dir="t" state="m"/>
    <connection from="-33049407#6" to="-33049407#5" fromLane="1" toLane="1" via=":59824195_0_0" dir="s" state="M"/>
    <connection from="-33049407#6" to="33049407#6" fromLane="1" toLane="1" via=":59824195_1_0" dir="t" state="m"/>
    <connection from="-33049407#6" to="64797654#9" fromLane="1" toLane="0" via=":59824195_2_0" dir="t" state="M"/>
    <connection from="-33049407#7" to="-33049407#6" fromLane="1" toLane="1" via=":266777507_0_0" dir="s" state="M"/>
    <connection from="-33049407#7" to="33049407#7" fromLane="1" toLane="1" via=":266777507_1_0" dir="t" state="m"/>
    <connection from="-33049407#7" to="64797654#10" fromLane="1" toLane="0" via=":266777507_2_0" dir="t" state="m"/>
    <connection from="-33070760#0" to="33070760#0" fromLane="1" toLane="1" via=":26154191_0_0" dir="t" state="M"/>
    <connection from="-33070760#1" to="5088373#0" fromLane="1" toLane="1" via=":34677711_0_0" dir="r" state="M"/>
    <connection from="-33070760#1" to="-33070760#0" fromLane="1" toLane="1" via=":34677711_1_0" dir="s" state="M"/>
    <connection from="-33070760#1" to="24038475#0" fromLane="1" toLane="0" via=":34677711_2_0" dir="l" state="m"/>
    <connection from="-33070760#1" to="33070760#1" fromLane="1" toLane="1" via=":34677711_3_0" dir="t" state="m"/>
    <connection from="-33070760#2" to="-33070760#1" fromLane="1" toLane="1" via=":43242031_0_0" dir="s" state="M"/>
    <connection from="-33070760#2" to="5724308#0" fromLane="1" toLane="1" via=":43242031_1_0" dir="l" state="="/>
    <connection from="-33070760#2" to="33070760#2" fromLane="1" toLane="1" via=":43242031_2_0" dir="t" state="="/>
    <connection from="-33070760#3" to="-33070760#2" fromLane="1" toLane="1" via=":264778809_0_0" dir="s" state="M"/>
    <connection from="-33070760#3" to="24396404" fromLane="1" toLane="0" via=":264778809_1_0" dir="l" state="m"/>
    <connection from="-33070760#3" to="33070760#3" fromLane="1" toLane="1" via=":264778809_2_0" dir="t" state="m"/>
    <connection from="-36943288#0" to="-26776014#3" fromLane="0" toLane="0" via=":429587898_3_0" dir="r" state="M"/>
    <connection from="-36943288#0" to="26776014#4" fromLane="0" toLane="0" via=":429587898_4_0" dir="l" state="="/>
    <connection from="-36943288#0" to="36943288#0" fromLane="0" toLane="0" via=":429587898_5_0" dir="t" state="="/>
    <connection from="-36943288#1" to="-36943288#0" fromLane="0" toLane="0" via=":667901703_4_0" dir="s" state="m"/>
    <connection from="-36943288#1" to="36943288#1" fromLane="0" toLane="0" via=":667901703_5_0" dir="t" state="m"/>
    <connection from="-36943289#0" to="-38306209" fromLane="0" toLane="0" via=":429587901_0_0" dir="s" state="M"/>
    <connection from="-36943289#0" to="36943289#0" fromLane="0" toLane="0" via=":429587901_1_0" dir="t" state="m"/>
    <connection from="-36943289#1" to="37601917" fromLane="0" toLane="0" via=":429587902_3_0" dir="s" state="M"/>
    <connection from="-36943289#1" to="-36943289#0" fromLane="0" toLane="0" via=":429587902_4_0" dir="l" state="="/>
    <connection from="-36943289#1" to="36943289#1" fromLane="0" toLane="0" via=":429587902_5_0" dir="t" state="="/>
    <connection from="-36943289#2" to="-36943289#1" fromLane="0" toLane="0" via=":436828486_3_0" dir="s" state="M"/>
    <connection from="-36943289#2" to="37399605" fromLane="0" toLane="0" via=":436828486_4_0" dir="l" state="m"/>
    <connection from="-36943289#2" to="36943289#2" fromLane="0" toLane="0" via=":436828486_5_0" dir="t" state="m"/>
    <connection from="-36943289#3" to="-36943289#2" fromLane="0" toLane="0" via=":429587903_3_0" dir="r" state="M"/>
    <connection from="-36943289#3" to="37399606" fromLane="0" toLane="0" via=":429587903_4_0" dir="l" state="="/>
    <connection from="-36943289#3" to="36943289#3" fromLane="0" toLane="0" via=":429587903_5_0" dir="t" state="="/>
    <connection from="-36943290" to="36943290" fromLane="0" toLane="0" via=":429587908_0_0" dir="t" state="M"/>
    <connection from="-36943292#0" to="36943292#0" fromLane="0" toLane="0" via=":429587907_0_0" dir="t" state="M"/>
    <connection from="-36943292#1" to="-36943288#1" fromLane="0" toLane="0" via=":429587900_3_0" dir="r" state="M"/>
    <connection from="-36943292#1" to="-36943292#0" fromLane="0" toLane="0" via=":429587900_4_0" dir="s" state="="/>
    <connection from="-36943292#1" to="36943292#1" fromLane="0" toLane="0" via=":429587900_5_0" dir="t" state="="/>
    <connection from="-36943296#0" to="-26776014#0" fromLane="0" toLane="0" via=":293696352_6_0" dir="s" state="M"/>
    <connection from="-36943296#0" to="26776014#1" fromLane="0" toLane="0" via=":293696352_7_0" dir="l" state="="/>
    <connection from="-36943296#0" to="36943296#0" fromLane="0" toLane="0" via=":293696352_8_0" dir="t" state="="/>
    <connection from="-36943296#1" to="-36943296#0" fromLane="0" toLane="0" via=":667901708_3_0" dir="s" state="M"/>
    <connection from="-36943296#1" to="36943296#1" fromLane="0" toLane="0" via=":667901708_4_0" dir="t" state="m"/>
    <connection from="-36943301" to="36943301" fromLane="0" toLane="0" via=":429587940_0_0" dir="t" state="M"/>
    <connection from="-37399604#0" to="-38167738#1" fromLane="0" toLane="1" via=":436828502_0_0" dir="r" state="m"/>
    <connection from="-37399604#0" to="38167738#2" fromLane="0" toLane="1" via=":436828502_1_0" dir="l" state="m"/>
    <connection from="-37399604#0" to="37399604#0" fromLane="0" toLane="0" via=":436828502_2_0" dir="t" state="m"/>
    <connection from="-37399604#1" to="-37399604#0" fromLane="0" toLane="0" via=":436828505_0_0" dir="s" state="M"/>
    <connection from="-37399604#1" to="-37399606" fromLane="0" toLane="0" via=":436828505_1_0" dir="l" state="="/>
    <connection from="-37399604#1" to="37399604#1" fromLane="0" toLane="0" via=":436828505_2_0" dir="t" state="="/>
    <connection from="-37399604#2" to="-37415994" fromLane="0" toLane="0" via=":437327480_0_0" dir="r" state="M"/>
    <connection from="-37399604#2" to="-37399604#1" fromLane="0" toLane="0" via=":437327480_1_0" dir="s" state="="/>
    <connection from="-37399604#2" to="37399604#2" fromLane="0" toLane="0" via=":437327480_2_0" dir="t" state="="/>
    <connection from="-37399605" to="36943289#2" fromLane="0" toLane="0" via=":436828486_6_0" dir="r" state="m"/>
    <connection from="-37399605" to="-36943289#1" fromLane="0" toLane="0" via=":436828486_7_0" dir="l" state="m"/>
    <connection from="-37399605" to="37399605" fromLane="0" toLane="0" via=":436828486_8_0" dir="t" state="m"/>
    <connection from="-37399606" to="36943289#3" fromLane="0" toLane="0" via=":429587903_6_0" dir="r" state="M"/>
    <connection from="-37399606" to="-36943289#2" fromLane="0" toLane="0" via=":429587903_7_0" dir="s" state="="/>
    <connection from="-37399606" to="37399606" fromLane="0" toLane="0" via=":429587903_8_0" dir="t" state="="/>
    <connection from="-37415994" to="37415994" fromLane="0" toLane="0" via=":307961022_0_0" dir="t" state="M"/>
    <connection from="-37593790#0" to="-38167738#3" fromLane="0" toLane="1" via=":440696682_0_0" dir="r" state="m"/>
    <connection from="-37593790#0" to="38167738#4" fromLane="0" toLane="1" via=":440696682_1_0" dir="l" state="m"/>
    <connection from="-37593790#0" to="37593790#0" fromLane="0" toLane="0" via=":440696682_2_0" dir="t" state="m"/>
    <connection from="-37593790#1" to="-37593790#0" fromLane="0" toLane="0" via=":633292230_0_0" dir="s" state="M"/>
    <connection from="-37593790#1" to="-49844607" fromLane="0" toLane="0" via=":633292230_1_0" dir="l" state="="/>
    <connection from="-37593790#1" to="37593790#1" fromLane="0" toLane="0" via=":633292230_2_0" dir="t" state="="/>
    <connection from="-37593791#0" to="61734682#3" fromLane="0" toLane="1" via=":440696683_3_0" dir="r" state="m"/>
    <connection from="-37593791#0" to="37593791#0" fromLane="0" toLane="0" via=":440696683_4_0" dir="t" state="m"/>
    <connection from="-37593791#1" to="-37752126#1" fromLane="0" toLane="0" via=":442839521_6_0" dir="l" state="M"/>
    <connection from="-37593791#1" to="-37593791#0" fromLane="0" toLane="0" via=":442839521_7_0" dir="s" state="M"/>
    <connection from="-37593791#1" to="37593791#1" fromLane="0" toLane="0" via=":442839521_8_0" dir="t" state="="/>
    <connection from="-37601917" to="-36943289#0" fromLane="0" toLane="0" via=":429587902_0_0" dir="r" state="M"/>
    <connection from="-37601917" to="36943289#1" fromLane="0" toLane="0" via=":429587902_1_0" dir="s" state="="/>
    <connection from="-37601917" to="37601917" fromLane="0" toLane="0" via=":429587902_2_0" dir="t" state="="/>
    <connection from="-37601918" to="-26562389#0" fromLane="0" toLane="0" via=":440765481_3_0" dir="r" state="M"/>
    <connection from="-37601918" to="26562389#1" fromLane="0" toLane="0" via=":440765481_4_0" dir="l" state="="/>
    <connection from="-37601918" to="37601918" fromLane="0" toLane="0" via=":440765481_5_0" dir="t" state="="/>
    <connection from="-37752125#0" to="26562404#2" fromLane="0" toLane="0" via=":442839529_3_0" dir="r" state="M"/>
    <connection from="-37752125#0" to="-26562404#1" fromLane="0" toLane="0" via=":442839529_4_0" dir="l" state="="/>
    <connection from="-37752125#0" to="37752125#0" fromLane="0" toLane="0" via=":442839529_5_0" dir="t" state="="/>
    <connection from="-37752125#1" to="-37752125#0" fromLane="0" toLane="0" via=":442839558_6_0" dir="s" state="M"/>
    <connection from="-37752125#1" to="37752125#1" fromLane="0" toLane="0" via=":442839558_7_0" dir="t" state="m"/>
    <connection from="-37752126#0" to="37752126#0" fromLane="0" toLane="0" via=":442839576_0_0" dir="t" state="M"/>
    <connection from="-37752126#1" to="-37752126#0" fromLane="0" toLane="0" via=":442839558_2_0" dir="l" state="M"/>
    <connection from="-37752126#1" to="37752126#1" fromLane="0" toLane="0" via=":442839558_3_0" dir="t" state="m"/>
    <connection from="-38167738#0" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_4_0" dir="r" state="M"/>
    <connection from="-38167738#0" to="-25068137" fromLane="1" toLane="1" via=":269964106_5_0" dir="s" state="M"/>
    <connection from="-38167738#0" to="7782975#3" fromLane="1" toLane="1" via=":269964106_6_0" dir="l" state="m"/>
    <connection from="-38167738#0" to="38167738#0" fromLane="1" toLane="1" via=":269964106_7_0" dir="t" state="m"/>
    <connection from="-38167738#1" to="-38167738#0" fromLane="1" toLane="1" via=":1424270250_0_0" dir="s" state="M"/>
    <connection from="-38167738#1" to="-129013950" fromLane="1" toLane="0" via=":1424270250_1_0" dir="l" state="m"/>
    <connection from="-38167738#1" to="38167738#1" fromLane="1" toLane="1" via=":1424270250_2_0" dir="t" state="m"/>
    <connection from="-38167738#2" to="37399604#0" fromLane="1" toLane="0" via=":436828502_3_0" dir="r" state="M"/>
    <connection from="-38167738#2" to="-38167738#1" fromLane="1" toLane="1" via=":436828502_4_0" dir="s" state="M"/>
    <connection from="-38167738#2" to="38167738#2" fromLane="1" toLane="1" via=":436828502_5_0" dir="t" state="m"/>
    <connection from="-38167738#3" to="26776026#0" fromLane="1" toLane="0" via=":293696530_3_0" dir="r" state="M"/>
    <connection from="-38167738#3" to="-38167738#2" fromLane="1" toLane="1" via=":293696530_4_0" dir="s" state="M"/>
    <connection from="-38167738#3" to="38167738#3" fromLane="1" toLane="1" via=":293696530_5_0" dir="t" state="m"/>
    <connection from="-38167738#4" to="37593790#0" fromLane="1" toLane="0" via=":440696682_3_0" dir="r" state="M"/>
    <connection from="-38167738#4" to="-38167738#3" fromLane="1" toLane="1" via=":440696682_4_0" dir="s" state="M"/>
    <connection from="-38167738#4" to="38167738#4" fromLane="1" toLane="1" via=":440696682_5_0" dir="t" state="m"/>
    <connection from="-38167738#5" to="-38167738#4" fromLane="1" toLane="1" via=":291185143_0_0" dir="s" state="M"/>
    <connection from="-38167738#5" to="-26562389#5" fromLane="1" toLane="0" via=":291185143_1_0" dir="l" state="m"/>
    <connection from="-38167738#5" to="38167738#5" fromLane="1" toLane="1" via=":291185143_2_0" dir="t" state="m"/>
    <connection from="-38167738#6" to="26775981#0" fromLane="1" toLane="0" via=":293695864_3_0" dir="r" state="M"/>
    <connection from="-38167738#6" to="-38167738#5" fromLane="1" toLane="1" via=":293695864_4_0" dir="s" state="M"/>
    <connection from="-38167738#6" to="38167738#6" fromLane="1" toLane="1" via=":293695864_5_0" dir="t" state="m"/>
    <connection from="-38167738#7" to="129014453" fromLane="1" toLane="0" via=":1424274807_3_0" dir="r" state="M"/>
    <connection from="-38167738#7" to="-38167738#6" fromLane="1" toLane="1" via=":1424274807_4_0" dir="s" state="M"/>
    <connection from="-38167738#7" to="38167738#7" fromLane="1" toLane="1" via=":1424274807_5_0" dir="t" state="m"/>
    <connection from="-38167738#8" to="-38167738#7" fromLane="1" toLane="1" via=":291185412_0_0" dir="s" state="M"/>
    <connection from="-38167738#8" to="-26562404#2" fromLane="1" toLane="0" via=":291185412_1_0" dir="l" state="m"/>
    <connection from="-38167738#8" to="38167738#8" fromLane="1" toLane="1" via=":291185412_2_0" dir="t" state="m"/>
    <connection from="-38167741#1" to="23207363#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_5_0" dir="r" state="m"/>
    <connection from="-38167741#1" to="-38167738#8" fromLane="1" toLane="1" via=":cluster_269964112_269964114_6_0" dir="s" state="m"/>
    <connection from="-38167741#1" to="61734682#2" fromLane="1" toLane="2" via=":cluster_269964112_269964114_7_0" dir="l" state="m"/>
    <connection from="-38167741#1" to="38167741#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_8_0" dir="t" state="m"/>
    <connection from="-38167741#2" to="-38167741#1" fromLane="1" toLane="1" via=":36854115_0_0" dir="s" state="M"/>
    <connection from="-38167741#2" to="5237597" fromLane="1" toLane="0" via=":36854115_1_0" dir="l" state="m"/>
    <connection from="-38167741#2" to="38167741#2" fromLane="1" toLane="1" via=":36854115_2_0" dir="t" state="m"/>
    <connection from="-38167741#3" to="-38167741#2" fromLane="1" toLane="1" via=":36854116_0_0" dir="s" state="M"/>
    <connection from="-38167741#3" to="-5237595" fromLane="1" toLane="1" via=":36854116_1_0" dir="l" state="="/>
    <connection from="-38167741#3" to="38167741#3" fromLane="1" toLane="1" via=":36854116_2_0" dir="t" state="="/>
    <connection from="-38167741#5" to="-30738461" fromLane="1" toLane="0" via=":cluster_339975567_43242046_4_0" dir="r" state="M"/>
    <connection from="-38167741#5" to="-38167741#3" fromLane="1" toLane="1" via=":cluster_339975567_43242046_5_0" dir="s" state="M"/>
    <connection from="-38167741#5" to="-5724307" fromLane="1" toLane="1" via=":cluster_339975567_43242046_6_0" dir="l" state="m"/>
    <connection from="-38167741#5" to="38167741#5" fromLane="1" toLane="1" via=":cluster_339975567_43242046_7_0" dir="t" state="m"/>
    <connection from="-38227185" to="-37593790#1" fromLane="0" toLane="0" via=":450519041_0_0" dir="s" state="M"/>
    <connection from="-38227185" to="38227185" fromLane="0" toLane="0" via=":450519041_1_0" dir="t" state="m"/>
    <connection from="-38306209" to="-36943290" fromLane="0" toLane="0" via=":429587906_2_0" dir="r" state="M"/>
    <connection from="-38306209" to="38306209" fromLane="0" toLane="0" via=":429587906_3_0" dir="t" state="m"/>
    <connection from="-39085064" to="-8034799#5" fromLane="0" toLane="1" via=":467011002_3_0" dir="r" state="m"/>
    <connection from="-39085064" to="8034799#6" fromLane="0" toLane="1" via=":467011002_4_0" dir="l" state="m"/>
    <connection from="-39085064" to="39085064" fromLane="0" toLane="0" via=":467011002_5_0" dir="t" state="m"/>
    <connection from="-4304448#1" to="4314834#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_4_0" dir="r" state="m"/>
    <connection from="-4304448#1" to="206498903" fromLane="1" toLane="2" via=":cluster_26153648_34043448_5_0" dir="l" state="m"/>
    <connection from="-4304448#1" to="4304448#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_6_0" dir="t" state="m"/>
    <connection from="-44068783" to="30425847#3" fromLane="0" toLane="1" via=":560140373_3_0" dir="r" state="m"/>
    <connection from="-44068783" to="44068783" fromLane="0" toLane="0" via=":560140373_4_0" dir="t" state="m"/>
    <connection from="-44419041" to="-108892340#0" fromLane="0" toLane="1" via=":564631546_3_0" dir="r" state="m"/>
    <connection from="-44419041" to="108892340#1" fromLane="0" toLane="1" via=":564631546_4_0" dir="l" state="m"/>
    <connection from="-44419041" to="44419041" fromLane="0" toLane="0" via=":564631546_5_0" dir="t" state="m"/>
    <connection from="-47328513" to="47328513" fromLane="0" toLane="0" via=":36854120_1_0" dir="t" state="M"/>
    <connection from="-49042723#0" to="-49042724" fromLane="0" toLane="0" via=":622336943_2_0" dir="s" state="M"/>
    <connection from="-49042723#0" to="49042723#0" fromLane="0" toLane="0" via=":622336943_3_0" dir="t" state="m"/>
    <connection from="-49042723#1" to="-49042723#0" fromLane="0" toLane="0" via=":622336955_0_0" dir="s" state="M"/>
    <connection from="-49042723#1" to="-49042728" fromLane="0" toLane="0" via=":622336955_1_0" dir="l" state="m"/>
    <connection from="-49042723#1" to="49042723#1" fromLane="0" toLane="0" via=":622336955_2_0" dir="t" state="m"/>
    <connection from="-49042724" to="49042724" fromLane="0" toLane="0" via=":277697625_2_0" dir="t" state="M"/>
    <connection from="-49042726#0" to="49042726#0" fromLane="0" toLane="0" via=":622336968_4_0" dir="t" state="M"/>
    <connection from="-49042726#1" to="49042727" fromLane="0" toLane="0" via=":622336972_6_0" dir="r" state="M"/>
    <connection from="-49042726#1" to="-49042726#0" fromLane="0" toLane="0" via=":622336972_7_0" dir="s" state="="/>
    <connection from="-49042726#1" to="49042726#1" fromLane="0" toLane="0" via=":622336972_8_0" dir="t" state="="/>
    <connection from="-49042726#2" to="-49042726#1" fromLane="0" toLane="0" via=":622336980_6_0" dir="s" state="M"/>
    <connection from="-49042726#2" to="49042728" fromLane="0" toLane="0" via=":622336980_7_0" dir="l" state="m"/>
    <connection from="-49042726#2" to="49042726#2" fromLane="0" toLane="0" via=":622336980_8_0" dir="t" state="m"/>
    <connection from="-49042727" to="-49042726#0" fromLane="0" toLane="0" via=":622336972_3_0" dir="r" state="M"/>
    <connection from="-49042727" to="49042726#1" fromLane="0" toLane="0" via=":622336972_4_0" dir="l" state="="/>
    <connection from="-49042727" to="49042727" fromLane="0" toLane="0" via=":622336972_5_0" dir="t" state="="/>
    <connection from="-49042728" to="49042726#2" fromLane="0" toLane="0" via=":622336980_0_0" dir="r" state="m"/>
    <connection from="-49042728" to="-49042726#1" fromLane="0" toLane="0" via=":622336980_1_0" dir="l" state="m"/>
    <connection from="-49042728" to="49042728" fromLane="0" toLane="0" via=":622336980_2_0" dir="t" state="m"/>
    <connection from="-49047248" to="-5563258#0" fromLane="0" toLane="0" via=":cluster_270703615_622360014_8_0" dir="r" state="M"/>
    <connection from="-49047248" to="25363167" fromLane="0" toLane="0" via=":cluster_270703615_622360014_9_0" dir="s" state="="/>
    <connection from="-49047248" to="5563258#2" fromLane="0" toLane="0" via=":cluster_270703615_622360014_10_0" dir="l" state="="/>
    <connection from="-49047248" to="49047248" fromLane="0" toLane="0" via=":cluster_270703615_622360014_11_0" dir="t" state="="/>
    <connection from="-49844607" to="49844607" fromLane="0" toLane="0" via=":293696007_1_0" dir="t" state="M"/>
    <connection from="-50005239#0" to="-25485133#2" fromLane="0" toLane="0" via=":277697623_3_0" dir="r" state="M"/>
    <connection from="-50005239#0" to="25485133#0" fromLane="0" toLane="0" via=":277697623_4_0" dir="l" state="="/>
    <connection from="-50005239#0" to="50005239#0" fromLane="0" toLane="0" via=":277697623_5_0" dir="t" state="="/>
    <connection from="-50005239#1" to="-50005239#0" fromLane="0" toLane="0" via=":622336960_2_0" dir="s" state="M"/>
    <connection from="-50005239#1" to="50005239#1" fromLane="0" toLane="0" via=":622336960_3_0" dir="t" state="m"/>
    <connection from="-50005239#2" to="-50005239#1" fromLane="0" toLane="0" via=":622336968_2_0" dir="s" state="M"/>
    <connection from="-50005239#2" to="50005239#2" fromLane="0" toLane="0" via=":622336968_3_0" dir="t" state="m"/>
    <connection from="-5088373#0" to="-33070760#0" fromLane="1" toLane="1" via=":34677711_12_0" dir="r" state="m"/>
    <connection from="-5088373#0" to="24038475#0" fromLane="1" toLane="0" via=":34677711_13_0" dir="s" state="m"/>
    <connection from="-5088373#0" to="33070760#1" fromLane="1" toLane="1" via=":34677711_14_0" dir="l" state="m"/>
    <connection from="-5088373#0" to="5088373#0" fromLane="1" toLane="1" via=":34677711_15_0" dir="t" state="m"/>
    <connection from="-5088373#1" to="8013387" fromLane="1" toLane="1" via=":34677731_12_0" dir="r" state="M"/>
    <connection from="-5088373#1" to="-5088373#0" fromLane="1" toLane="1" via=":34677731_13_0" dir="s" state="M"/>
    <connection from="-5088373#1" to="5563258#0" fromLane="1" toLane="0" via=":34677731_14_0" dir="l" state="m"/>
    <connection from="-5088373#1" to="5088373#1" fromLane="1" toLane="1" via=":34677731_15_0" dir="t" state="m"/>
    <connection from="-5088373#2" to="-5088373#1" fromLane="1" toLane="1" via=":277697633_6_0" dir="s" state="M"/>
    <connection from="-5088373#2" to="-50005239#2" fromLane="1" toLane="0" via=":277697633_7_0" dir="l" state="m"/>
    <connection from="-5088373#2" to="5088373#2" fromLane="1" toLane="1" via=":277697633_8_0" dir="t" state="m"/>
    <connection from="-5088373#3" to="-5088373#2" fromLane="1" toLane="1" via=":622336999_6_0" dir="s" state="M"/>
    <connection from="-5088373#3" to="-49042727" fromLane="1" toLane="0" via=":622336999_7_0" dir="l" state="m"/>
    <connection from="-5088373#3" to="5088373#3" fromLane="1" toLane="1" via=":622336999_8_0" dir="t" state="m"/>
    <connection from="-5088373#4" to="-5088373#3" fromLane="1" toLane="1" via=":622336990_6_0" dir="s" state="M"/>
    <connection from="-5088373#4" to="-49042726#2" fromLane="1" toLane="0" via=":622336990_7_0" dir="l" state="m"/>
    <connection from="-5088373#4" to="5088373#4" fromLane="1" toLane="1" via=":622336990_8_0" dir="t" state="m"/>
    <connection from="-5229164#0" to="5229164#0" fromLane="1" toLane="1" via=":34814874_0_0" dir="t" state="M"/>
    <connection from="-5229164#1" to="-165574143" fromLane="1" toLane="1" via=":34814866_0_0" dir="r" state="M"/>
    <connection from="-5229164#1" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_1_0" dir="s" state="="/>
    <connection from="-5229164#1" to="159243113" fromLane="1" toLane="1" via=":34814866_2_0" dir="l" state="="/>
    <connection from="-5229164#1" to="5229164#1" fromLane="1" toLane="1" via=":34814866_3_0" dir="t" state="="/>
    <connection from="-5237595" to="166445406" fromLane="1" toLane="1" via=":28142772_0_0" dir="r" state="m"/>
    <connection from="-5237595" to="5237595" fromLane="1" toLane="1" via=":28142772_1_0" dir="t" state="m"/>
    <connection from="-5237597" to="38167741#2" fromLane="0" toLane="1" via=":36854115_3_0" dir="r" state="m"/>
    <connection from="-5237597" to="-38167741#1" fromLane="0" toLane="1" via=":36854115_4_0" dir="l" state="m"/>
    <connection from="-5237597" to="5237597" fromLane="0" toLane="0" via=":36854115_5_0" dir="t" state="m"/>
    <connection from="-52572950#0" to="52572950#0" fromLane="0" toLane="0" via=":293696356_2_0" dir="t" state="M"/>
    <connection from="-52572950#1" to="-52572950#0" fromLane="0" toLane="0" via=":667901706_3_0" dir="s" state="m"/>
    <connection from="-52572950#1" to="-52572951#1" fromLane="0" toLane="0" via=":667901706_4_0" dir="l" state="m"/>
    <connection from="-52572950#1" to="52572950#1" fromLane="0" toLane="0" via=":667901706_5_0" dir="t" state="m"/>
    <connection from="-52572951#0" to="-7782975#1" fromLane="0" toLane="1" via=":667901709_3_0" dir="r" state="m"/>
    <connection from="-52572951#0" to="7782975#2" fromLane="0" toLane="1" via=":667901709_4_0" dir="l" state="m"/>
    <connection from="-52572951#0" to="52572951#0" fromLane="0" toLane="0" via=":667901709_5_0" dir="t" state="m"/>
    <connection from="-52572951#1" to="-52572951#0" fromLane="0" toLane="0" via=":667901703_2_0" dir="s" state="M"/>
    <connection from="-52572951#1" to="52572951#1" fromLane="0" toLane="0" via=":667901703_3_0" dir="t" state="m"/>
    <connection from="-5563258#0" to="5088373#1" fromLane="0" toLane="1" via=":34677731_0_0" dir="r" state="m"/>
    <connection from="-5563258#0" to="8013387" fromLane="0" toLane="1" via=":34677731_1_0" dir="s" state="m"/>
    <connection from="-5563258#0" to="-5088373#0" fromLane="0" toLane="1" via=":34677731_2_0" dir="l" state="m"/>
    <connection from="-5563258#0" to="5563258#0" fromLane="0" toLane="0" via=":34677731_3_0" dir="t" state="m"/>
    <connection from="-5563258#2" to="49047248" fromLane="0" toLane="0" via=":cluster_270703615_622360014_12_0" dir="r" state="M"/>
    <connection from="-5563258#2" to="-5563258#0" fromLane="0" toLane="0" via=":cluster_270703615_622360014_13_0" dir="s" state="="/>
    <connection from="-5563258#2" to="25363167" fromLane="0" toLane="0" via=":cluster_270703615_622360014_14_0" dir="l" state="="/>
    <connection from="-5563258#2" to="5563258#2" fromLane="0" toLane="0" via=":cluster_270703615_622360014_15_0" dir="t" state="="/>
    <connection from="-5724307" to="33049438#1" fromLane="1" toLane="1" via=":43242043_0_0" dir="r" state="m"/>
    <connection from="-5724307" to="5724307" fromLane="1" toLane="1" via=":43242043_1_0" dir="t" state="m"/>
    <connection from="-5724308#0" to="33070760#2" fromLane="1" toLane="1" via=":43242031_3_0" dir="r" state="M"/>
    <connection from="-5724308#0" to="-33070760#1" fromLane="1" toLane="1" via=":43242031_4_0" dir="l" state="="/>
    <connection from="-5724308#0" to="5724308#0" fromLane="1" toLane="1" via=":43242031_5_0" dir="t" state="="/>
    <connection from="-5724308#1" to="-5724308#0" fromLane="1" toLane="1" via=":278878848_0_0" dir="s" state="M"/>
    <connection from="-5724308#1" to="-24038475#2" fromLane="1" toLane="0" via=":278878848_1_0" dir="l" state="m"/>
    <connection from="-5724308#1" to="5724308#1" fromLane="1" toLane="1" via=":278878848_2_0" dir="t" state="m"/>
    <connection from="-5724308#2" to="9363503#0" fromLane="1" toLane="1" via=":70936994_0_0" dir="r" state="M"/>
    <connection from="-5724308#2" to="-5724308#1" fromLane="1" toLane="1" via=":70936994_1_0" dir="s" state="M"/>
    <connection from="-5724308#2" to="5724308#2" fromLane="1" toLane="1" via=":70936994_2_0" dir="t" state="="/>
    <connection from="-58149866#0" to="58149866#0" fromLane="0" toLane="0" via=":445067630_0_0" dir="t" state="M"/>
    <connection from="-58149866#1" to="-58149866#0" fromLane="0" toLane="0" via=":721437426_0_0" dir="s" state="M"/>
    <connection from="-58149866#1" to="-61284122" fromLane="0" toLane="0" via=":721437426_1_0" dir="l" state="="/>
    <connection from="-58149866#1" to="58149866#1" fromLane="0" toLane="0" via=":721437426_2_0" dir="t" state="="/>
    <connection from="-61284122" to="-58149866#1" fromLane="0" toLane="0" via=":765703090_0_0" dir="l" state="M"/>
    <connection from="-61284122" to="61284122" fromLane="0" toLane="0" via=":765703090_1_0" dir="t" state="m"/>
    <connection from="-66654719#0" to="66654719#0" fromLane="0" toLane="0" via=":806386164_0_0" dir="t" state="M"/>
    <connection from="-66654719#1" to="-66654719#0" fromLane="0" toLane="0" via=":853135513_0_0" dir="s" state="M"/>
    <connection from="-66654719#1" to="71763553" fromLane="0" toLane="0" via=":853135513_1_0" dir="l" state="="/>
    <connection from="-66654719#1" to="66654719#1" fromLane="0" toLane="0" via=":853135513_2_0" dir="t" state="="/>
    <connection from="-71763552" to="-71763553" fromLane="0" toLane="0" via=":853135507_0_0" dir="s" state="M"/>
    <connection from="-71763552" to="71763552" fromLane="0" toLane="0" via=":853135507_1_0" dir="t" state="m"/>
    <connection from="-71763553" to="66654719#1" fromLane="0" toLane="0" via=":853135513_3_0" dir="r" state="M"/>
    <connection from="-71763553" to="-66654719#0" fromLane="0" toLane="0" via=":853135513_4_0" dir="l" state="="/>
    <connection from="-71763553" to="71763553" fromLane="0" toLane="0" via=":853135513_5_0" dir="t" state="="/>
    <connection from="-7782975#0" to="7782975#0" fromLane="1" toLane="1" via=":26189946_0_0" dir="t" state="M"/>
    <connection from="-7782975#1" to="-26776014#4" fromLane="1" toLane="0" via=":293696357_6_0" dir="r" state="M"/>
    <connection from="-7782975#1" to="-7782975#0" fromLane="1" toLane="1" via=":293696357_7_0" dir="s" state="M"/>
    <connection from="-7782975#1" to="7782975#1" fromLane="1" toLane="1" via=":293696357_8_0" dir="t" state="m"/>
    <connection from="-7782975#2" to="52572951#0" fromLane="1" toLane="0" via=":667901709_6_0" dir="r" state="M"/>
    <connection from="-7782975#2" to="-7782975#1" fromLane="1" toLane="1" via=":667901709_7_0" dir="s" state="M"/>
    <connection from="-7782975#2" to="7782975#2" fromLane="1" toLane="1" via=":667901709_8_0" dir="t" state="m"/>
    <connection from="-7782975#3" to="38167738#0" fromLane="1" toLane="1" via=":269964106_8_0" dir="r" state="m"/>
    <connection from="-7782975#3" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_9_0" dir="s" state="m"/>
    <connection from="-7782975#3" to="-25068137" fromLane="1" toLane="1" via=":269964106_10_0" dir="l" state="m"/>
    <connection from="-7782975#3" to="7782975#3" fromLane="1" toLane="1" via=":269964106_11_0" dir="t" state="m"/>
    <connection from="-7782975#4" to="26562389#0" fromLane="1" toLane="0" via=":26189950_6_0" dir="r" state="M"/>
    <connection from="-7782975#4" to="-7782975#3" fromLane="1" toLane="1" via=":26189950_7_0" dir="s" state="M"/>
    <connection from="-7782975#4" to="7782975#4" fromLane="1" toLane="1" via=":26189950_8_0" dir="t" state="m"/>
    <connection from="-8013387" to="-5088373#0" fromLane="1" toLane="1" via=":34677731_8_0" dir="r" state="m"/>
    <connection from="-8013387" to="5563258#0" fromLane="1" toLane="0" via=":34677731_9_0" dir="s" state="m"/>
    <connection from="-8013387" to="5088373#1" fromLane="1" toLane="1" via=":34677731_10_0" dir="l" state="m"/>
    <connection from="-8013387" to="8013387" fromLane="1" toLane="1" via=":34677731_11_0" dir="t" state="m"/>
    <connection from="-8034799#0" to="-4304448#1" fromLane="1" toLane="1" via=":34677652_3_0" dir="r" state="M"/>
    <connection from="-8034799#0" to="206498911#0" fromLane="1" toLane="1" via=":34677652_4_0" dir="l" state="="/>
    <connection from="-8034799#0" to="8034799#0" fromLane="1" toLane="1" via=":34677652_5_0" dir="t" state="="/>
    <connection from="-8034799#1" to="134220302" fromLane="1" toLane="0" via=":1476473564_6_0" dir="r" state="M"/>
    <connection from="-8034799#1" to="-8034799#0" fromLane="1" toLane="1" via=":1476473564_7_0" dir="s" state="M"/>
    <connection from="-8034799#1" to="8034799#1" fromLane="1" toLane="1" via=":1476473564_8_0" dir="t" state="m"/>
    <connection from="-8034799#2" to="134220300" fromLane="1" toLane="0" via=":1476473559_6_0" dir="r" state="M"/>
    <connection from="-8034799#2" to="-8034799#1" fromLane="1" toLane="1" via=":1476473559_7_0" dir="s" state="M"/>
    <connection from="-8034799#2" to="8034799#2" fromLane="1" toLane="1" via=":1476473559_8_0" dir="t" state="m"/>
    <connection from="-8034799#3" to="25952467" fromLane="1" toLane="0" via=":1835408176_6_0" dir="r" state="M"/>
    <connection from="-8034799#3" to="-8034799#2" fromLane="1" toLane="1" via=":1835408176_7_0" dir="s" state="M"/>
    <connection from="-8034799#3" to="8034799#3" fromLane="1" toLane="1" via=":1835408176_8_0" dir="t" state="m"/>
    <connection from="-8034799#4" to="-8034799#3" fromLane="1" toLane="1" via=":34677659_3_0" dir="s" state="M"/>
    <connection from="-8034799#4" to="24038534#0" fromLane="1" toLane="0" via=":34677659_4_0" dir="l" state="m"/>
    <connection from="-8034799#4" to="8034799#4" fromLane="1" toLane="1" via=":34677659_5_0" dir="t" state="m"/>
    <connection from="-8034799#5" to="122351619" fromLane="1" toLane="0" via=":1367507447_6_0" dir="r" state="M"/>
    <connection from="-8034799#5" to="-8034799#4" fromLane="1" toLane="1" via=":1367507447_7_0" dir="s" state="M"/>
    <connection from="-8034799#5" to="8034799#5" fromLane="1" toLane="1" via=":1367507447_8_0" dir="t" state="m"/>
    <connection from="-8034799#6" to="39085064" fromLane="1" toLane="0" via=":467011002_6_0" dir="r" state="M"/>
    <connection from="-8034799#6" to="-8034799#5" fromLane="1" toLane="1" via=":467011002_7_0" dir="s" state="M"/>
    <connection from="-8034799#6" to="8034799#6" fromLane="1" toLane="1" via=":467011002_8_0" dir="t" state="m"/>
    <connection from="103268088#0" to="103268088#1" fromLane="0" toLane="0" via=":1356135515_0_0" dir="s" state="M"/>
    <connection from="103268088#0" to="121069898#0" fromLane="0" toLane="0" via=":1356135515_1_0" dir="l" state="="/>
    <connection from="103268088#0" to="-103268088#0" fromLane="0" toLane="0" via=":1356135515_2_0" dir="t" state="="/>
    <connection from="103268088#1" to="-206498911#1" fromLane="0" toLane="1" via=":260700546_3_0" dir="r" state="m"/>
    <connection from="103268088#1" to="206498911#2" fromLane="0" toLane="1" via=":260700546_4_0" dir="l" state="m"/>
    <connection from="103268088#1" to="-103268088#1" fromLane="0" toLane="0" via=":260700546_5_0" dir="t" state="m"/>
    <connection from="108892340#0" to="108892340#1" fromLane="1" toLane="1" via=":564631546_0_0" dir="s" state="M"/>
    <connection from="108892340#0" to="44419041" fromLane="1" toLane="0" via=":564631546_1_0" dir="l" state="m"/>
    <connection from="108892340#0" to="-108892340#0" fromLane="1" toLane="1" via=":564631546_2_0" dir="t" state="m"/>
    <connection from="108892340#1" to="4314834#0" fromLane="1" toLane="1" via=":26155586_0_0" dir="s" state="M"/>
    <connection from="108892340#1" to="-108892340#1" fromLane="1" toLane="1" via=":26155586_1_0" dir="t" state="m"/>
    <connection from="121068757" to="-121068757" fromLane="0" toLane="0" via=":1356130762_0_0" dir="t" state="M"/>
    <connection from="121068763" to="29136063#1" fromLane="0" toLane="1" via=":1356130769_0_0" dir="r" state="m"/>
    <connection from="121068763" to="-121068763" fromLane="0" toLane="0" via=":1356130769_1_0" dir="t" state="m"/>
    <connection from="121068764" to="-121068764" fromLane="0" toLane="0" via=":1356130749_0_0" dir="t" state="M"/>
    <connection from="121068765" to="-121068765" fromLane="0" toLane="0" via=":1356130726_0_0" dir="t" state="M"/>
    <connection from="121069898#0" to="121069898#1" fromLane="0" toLane="0" via=":1356135516_0_0" dir="s" state="M"/>
    <connection from="121069898#0" to="-121069898#0" fromLane="0" toLane="0" via=":1356135516_1_0" dir="t" state="m"/>
    <connection from="121069898#1" to="-121069898#1" fromLane="0" toLane="0" via=":1356135510_0_0" dir="t" state="M"/>
    <connection from="121069900" to="-121069900" fromLane="0" toLane="0" via=":1356135516_4_0" dir="t" state="M"/>
    <connection from="122351619" to="-122351619" fromLane="0" toLane="0" via=":1367507446_0_0" dir="t" state="M"/>
    <connection from="129013950" to="38167738#1" fromLane="0" toLane="1" via=":1424270250_3_0" dir="r" state="m"/>
    <connection from="129013950" to="-38167738#0" fromLane="0" toLane="1" via=":1424270250_4_0" dir="l" state="m"/>
    <connection from="129013950" to="-129013950" fromLane="0" toLane="0" via=":1424270250_5_0" dir="t" state="m"/>
    <connection from="129014453" to="-129014453" fromLane="0" toLane="0" via=":1424274808_0_0" dir="t" state="M"/>
    <connection from="134220300" to="-134220300" fromLane="0" toLane="0" via=":1476473561_0_0" dir="t" state="M"/>
    <connection from="134220302" to="-134220302" fromLane="0" toLane="0" via=":1476473555_0_0" dir="t" state="M"/>
    <connection from="136492644" to="-136492644" fromLane="0" toLane="0" via=":1497216949_0_0" dir="t" state="M"/>
    <connection from="159243113" to="-159243113" fromLane="1" toLane="1" via=":63357043_0_0" dir="t" state="M"/>
    <connection from="165574143" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_12_0" dir="r" state="M"/>
    <connection from="165574143" to="159243113" fromLane="1" toLane="1" via=":34814866_13_0" dir="s" state="="/>
    <connection from="165574143" to="5229164#1" fromLane="1" toLane="1" via=":34814866_14_0" dir="l" state="="/>
    <connection from="165574143" to="-165574143" fromLane="1" toLane="1" via=":34814866_15_0" dir="t" state="="/>
    <connection from="166445405" to="23207363#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_5_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="5" dir="r" state="O"/>
    <connection from="166445405" to="23204862" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_6_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="6" dir="s" state="O"/>
    <connection from="166445405" to="23204862" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_6_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="7" dir="s" state="O"/>
    <connection from="166445405" to="30425847#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_8_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="8" dir="l" state="o"/>
    <connection from="166445405" to="29136063#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_9_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="9" dir="t" state="o"/>
    <connection from="166445406" to="166445405" fromLane="1" toLane="1" via=":1778997184_0_0" dir="s" state="M"/>
    <connection from="166445406" to="166445405" fromLane="2" toLane="2" via=":1778997184_0_1" dir="s" state="M"/>
    <connection from="166445407" to="23204862" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_0_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="0" dir="r" state="o"/>
    <connection from="166445407" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_1_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="1" dir="s" state="o"/>
    <connection from="166445407" to="30425847#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_1_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="2" dir="s" state="o"/>
    <connection from="166445407" to="29136063#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_3_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="3" dir="l" state="o"/>
    <connection from="166445407" to="23207363#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_4_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="4" dir="t" state="o"/>
    <connection from="166445412" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_10_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="10" dir="r" state="o"/>
    <connection from="166445412" to="23207363#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_11_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="11" dir="s" state="o"/>
    <connection from="166445412" to="23207363#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_11_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="12" dir="s" state="o"/>
    <connection from="166445412" to="23204862" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_13_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="13" dir="l" state="o"/>
    <connection from="166445412" to="30425847#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_14_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="14" dir="t" state="o"/>
    <connection from="177688392" to="-177688392" fromLane="0" toLane="0" via=":979119480_0_0" dir="t" state="M"/>
    <connection from="177688397" to="24038475#1" fromLane="0" toLane="0" via=":260700116_0_0" dir="r" state="M"/>
    <connection from="177688397" to="-24038475#0" fromLane="0" toLane="0" via=":260700116_1_0" dir="s" state="="/>
    <connection from="177688397" to="177688392" fromLane="0" toLane="0" via=":260700116_2_0" dir="l" state="="/>
    <connection from="177688397" to="-177688397" fromLane="0" toLane="0" via=":260700116_3_0" dir="t" state="="/>
    <connection from="179093197" to="-179093197" fromLane="0" toLane="0" via=":1894312954_4_0" dir="t" state="M"/>
    <connection from="206498903" to="-108892340#1" fromLane="1" toLane="1" via=":26155586_2_0" dir="s" state="M"/>
    <connection from="206498903" to="4314834#0" fromLane="2" toLane="2" via=":26155586_3_0" dir="t" state="M"/>
    <connection from="206498911#0" to="-22959383" fromLane="1" toLane="0" via=":247378385_3_0" dir="r" state="M"/>
    <connection from="206498911#0" to="206498911#1" fromLane="1" toLane="1" via=":247378385_4_0" dir="s" state="m"/>
    <connection from="206498911#0" to="-206498911#0" fromLane="1" toLane="1" via=":247378385_5_0" dir="t" state="m"/>
    <connection from="206498911#1" to="206498911#2" fromLane="1" toLane="1" via=":260700546_0_0" dir="s" state="M"/>
    <connection from="206498911#1" to="-103268088#1" fromLane="1" toLane="0" via=":260700546_1_0" dir="l" state="m"/>
    <connection from="206498911#1" to="-206498911#1" fromLane="1" toLane="1" via=":260700546_2_0" dir="t" state="m"/>
    <connection from="206498911#2" to="206498911#3" fromLane="1" toLane="1" via=":1356135514_0_0" dir="s" state="M"/>
    <connection from="206498911#2" to="121069900" fromLane="1" toLane="0" via=":1356135514_1_0" dir="l" state="m"/>
    <connection from="206498911#2" to="-206498911#2" fromLane="1" toLane="1" via=":1356135514_2_0" dir="t" state="m"/>
    <connection from="206498911#3" to="-206498911#3" fromLane="1" toLane="1" via=":26153898_0_0" dir="t" state="M"/>
    <connection from="22959383" to="206498911#1" fromLane="0" toLane="1" via=":247378385_0_0" dir="r" state="M"/>
    <connection from="22959383" to="-206498911#0" fromLane="0" toLane="1" via=":247378385_1_0" dir="l" state="M"/>
    <connection from="22959383" to="-22959383" fromLane="0" toLane="0" via=":247378385_2_0" dir="t" state="m"/>
    <connection from="23204862" to="206498903" fromLane="1" toLane="1" via=":cluster_26153648_34043448_0_0" dir="s" state="M"/>
    <connection from="23204862" to="206498903" fromLane="2" toLane="2" via=":cluster_26153648_34043448_0_1" dir="s" state="M"/>
    <connection from="23204862" to="4304448#1" fromLane="2" toLane="1" via=":cluster_26153648_34043448_2_0" dir="l" state="m"/>
    <connection from="23204862" to="4314834#1" fromLane="2" toLane="2" via=":cluster_26153648_34043448_3_0" dir="t" state="m"/>
    <connection from="23207363#0" to="38167741#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_9_0" dir="r" state="M"/>
    <connection from="23207363#0" to="23207363#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_10_0" dir="s" state="M"/>
    <connection from="23207363#0" to="23207363#1" fromLane="2" toLane="2" via=":cluster_269964112_269964114_10_1" dir="s" state="M"/>
    <connection from="23207363#0" to="-38167738#8" fromLane="2" toLane="1" via=":cluster_269964112_269964114_12_0" dir="l" state="m"/>
    <connection from="23207363#0" to="61734682#2" fromLane="2" toLane="2" via=":cluster_269964112_269964114_13_0" dir="t" state="m"/>
    <connection from="23207363#1" to="26773163" fromLane="1" toLane="0" via=":293667015_0_0" dir="r" state="M"/>
    <connection from="23207363#1" to="23207363#2" fromLane="1" toLane="1" via=":293667015_1_0" dir="s" state="M"/>
    <connection from="23207363#1" to="23207363#2" fromLane="2" toLane="2" via=":293667015_1_1" dir="s" state="M"/>
    <connection from="23209601#0" to="23209601#1" fromLane="1" toLane="1" via=":34673586_0_0" dir="s" state="M"/>
    <connection from="23209601#0" to="23209601#1" fromLane="2" toLane="2" via=":34673586_0_1" dir="s" state="M"/>
    <connection from="23209601#1" to="26384237#0" fromLane="1" toLane="0" via=":289047459_2_0" dir="r" state="M"/>
    <connection from="23209601#1" to="23209601#2" fromLane="1" toLane="1" via=":289047459_3_0" dir="s" state="M"/>
    <connection from="23209601#1" to="23209601#2" fromLane="2" toLane="2" via=":289047459_3_1" dir="s" state="M"/>
    <connection from="23209601#2" to="-25363135#2" fromLane="1" toLane="1" via=":cluster_26153656_34673725_13_0" dir="r" state="M"/>
    <connection from="23209601#2" to="23209601#3" fromLane="1" toLane="1" via=":cluster_26153656_34673725_14_0" dir="s" state="M"/>
    <connection from="23209601#2" to="23209601#3" fromLane="2" toLane="2" via=":cluster_26153656_34673725_14_1" dir="s" state="M"/>
    <connection from="23209601#2" to="-8034799#6" fromLane="2" toLane="1" via=":cluster_26153656_34673725_16_0" dir="l" state="m"/>
    <connection from="23209601#2" to="30425847#1" fromLane="2" toLane="2" via=":cluster_26153656_34673725_17_0" dir="t" state="m"/>
    <connection from="23209601#3" to="121068764" fromLane="1" toLane="0" via=":1356130728_2_0" dir="r" state="M"/>
    <connection from="23209601#3" to="166445412" fromLane="1" toLane="1" via=":1356130728_3_0" dir="s" state="M"/>
    <connection from="23209601#3" to="166445412" fromLane="2" toLane="2" via=":1356130728_3_1" dir="s" state="M"/>
    <connection from="23335805#0" to="23335805#1" fromLane="0" toLane="0" via=":765703076_0_0" dir="s" state="M"/>
    <connection from="23335805#1" to="23335805#2" fromLane="0" toLane="0" via=":48999923_0_0" dir="s" state="M"/>
    <connection from="23335805#1" to="61284120" fromLane="0" toLane="0" via=":48999923_1_0" dir="t" state="M"/>
    <connection from="23335805#2" to="23335805#3" fromLane="0" toLane="0" via=":1881838954_0_0" dir="s" state="M"/>
    <connection from="24038475#0" to="177688392" fromLane="0" toLane="0" via=":260700116_8_0" dir="r" state="M"/>
    <connection from="24038475#0" to="-177688397" fromLane="0" toLane="0" via=":260700116_9_0" dir="s" state="="/>
    <connection from="24038475#0" to="24038475#1" fromLane="0" toLane="0" via=":260700116_10_0" dir="l" state="="/>
    <connection from="24038475#0" to="-24038475#0" fromLane="0" toLane="0" via=":260700116_11_0" dir="t" state="="/>
    <connection from="24038475#1" to="25446022" fromLane="0" toLane="0" via=":277310879_3_0" dir="r" state="M"/>
    <connection from="24038475#1" to="24038475#2" fromLane="0" toLane="0" via=":277310879_4_0" dir="s" state="="/>
    <connection from="24038475#1" to="-24038475#1" fromLane="0" toLane="0" via=":277310879_5_0" dir="t" state="="/>
    <connection from="24038475#2" to="5724308#1" fromLane="0" toLane="1" via=":278878848_3_0" dir="r" state="m"/>
    <connection from="24038475#2" to="-5724308#0" fromLane="0" toLane="1" via=":278878848_4_0" dir="l" state="m"/>
    <connection from="24038475#2" to="-24038475#2" fromLane="0" toLane="0" via=":278878848_5_0" dir="t" state="m"/>
    <connection from="24038534#0" to="26384298" fromLane="0" toLane="0" via=":260700545_0_0" dir="r" state="M"/>
    <connection from="24038534#0" to="24038534#1" fromLane="0" toLane="0" via=":260700545_1_0" dir="s" state="="/>
    <connection from="24038534#0" to="-24038534#0" fromLane="0" toLane="0" via=":260700545_2_0" dir="t" state="="/>
    <connection from="24038534#1" to="30425847#2" fromLane="0" toLane="1" via=":271359580_0_0" dir="r" state="m"/>
    <connection from="24038534#1" to="-24038534#1" fromLane="0" toLane="0" via=":271359580_1_0" dir="t" state="m"/>
    <connection from="24396404" to="7745711#2" fromLane="0" toLane="1" via=":264778811_2_0" dir="l" state="m"/>
    <connection from="24396404" to="-24396404" fromLane="0" toLane="0" via=":264778811_3_0" dir="t" state="m"/>
    <connection from="25068137" to="7782975#3" fromLane="1" toLane="1" via=":269964106_12_0" dir="r" state="M"/>
    <connection from="25068137" to="38167738#0" fromLane="1" toLane="1" via=":269964106_13_0" dir="s" state="M"/>
    <connection from="25068137" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_14_0" dir="l" state="m"/>
    <connection from="25068137" to="-25068137" fromLane="1" toLane="1" via=":269964106_15_0" dir="t" state="m"/>
    <connection from="25068700" to="-25068700" fromLane="1" toLane="1" via=":445100348_0_0" dir="t" state="M"/>
    <connection from="25363135#0" to="25363135#1" fromLane="1" toLane="1" via=":276419026_4_0" dir="s" state="="/>
    <connection from="25363135#0" to="-25363135#0" fromLane="1" toLane="1" via=":276419026_5_0" dir="t" state="="/>
    <connection from="25363135#1" to="25363135#2" fromLane="1" toLane="1" via=":1356130757_3_0" dir="s" state="M"/>
    <connection from="25363135#1" to="121068757" fromLane="1" toLane="0" via=":1356130757_4_0" dir="l" state="m"/>
    <connection from="25363135#1" to="-25363135#1" fromLane="1" toLane="1" via=":1356130757_5_0" dir="t" state="m"/>
    <connection from="25363135#2" to="23209601#3" fromLane="1" toLane="1" via=":cluster_26153656_34673725_9_0" dir="r" state="m"/>
    <connection from="25363135#2" to="-8034799#6" fromLane="1" toLane="1" via=":cluster_26153656_34673725_10_0" dir="s" state="m"/>
    <connection from="25363135#2" to="30425847#1" fromLane="1" toLane="2" via=":cluster_26153656_34673725_11_0" dir="l" state="m"/>
    <connection from="25363135#2" to="-25363135#2" fromLane="1" toLane="1" via=":cluster_26153656_34673725_12_0" dir="t" state="m"/>
    <connection from="25363167" to="-25363167" fromLane="0" toLane="0" via=":467106195_4_0" dir="t" state="M"/>
    <connection from="25446022" to="-25446022" fromLane="0" toLane="0" via=":277310886_0_0" dir="t" state="M"/>
    <connection from="25485133#0" to="25485133#1" fromLane="0" toLane="0" via=":277697625_0_0" dir="s" state="M"/>
    <connection from="25485133#0" to="-25485133#0" fromLane="0" toLane="0" via=":277697625_1_0" dir="t" state="m"/>
    <connection from="25485133#1" to="25485133#2" fromLane="0" toLane="0" via=":277697630_3_0" dir="s" state="M"/>
    <connection from="25485133#1" to="-25485133#1" fromLane="0" toLane="0" via=":277697630_4_0" dir="t" state="m"/>
    <connection from="25485133#2" to="25485133#0" fromLane="0" toLane="0" via=":277697623_0_0" dir="s" state="M"/>
    <connection from="25485133#2" to="50005239#0" fromLane="0" toLane="0" via=":277697623_1_0" dir="l" state="="/>
    <connection from="25485133#2" to="-25485133#2" fromLane="0" toLane="0" via=":277697623_2_0" dir="t" state="="/>
    <connection from="25952467" to="4314834#2" fromLane="0" toLane="1" via=":296924344_0_0" dir="s" state="m"/>
    <connection from="25952467" to="-25952467" fromLane="0" toLane="0" via=":296924344_1_0" dir="t" state="m"/>
    <connection from="26384237#0" to="26384237#1" fromLane="0" toLane="0" via=":289047549_6_0" dir="s" state="M"/>
    <connection from="26384237#0" to="-26384237#2" fromLane="0" toLane="0" via=":289047549_7_0" dir="l" state="="/>
    <connection from="26384237#0" to="-26384237#0" fromLane="0" toLane="0" via=":289047549_8_0" dir="t" state="="/>
    <connection from="26384237#1" to="26384237#2" fromLane="0" toLane="0" via=":806390749_0_0" dir="s" state="M"/>
    <connection from="26384237#1" to="-26384237#1" fromLane="0" toLane="0" via=":806390749_1_0" dir="t" state="m"/>
    <connection from="26384237#2" to="-26384237#0" fromLane="0" toLane="0" via=":289047549_0_0" dir="r" state="M"/>
    <connection from="26384237#2" to="26384237#1" fromLane="0" toLane="0" via=":289047549_1_0" dir="l" state="="/>
    <connection from="26384237#2" to="-26384237#2" fromLane="0" toLane="0" via=":289047549_2_0" dir="t" state="="/>
    <connection from="26384275#0" to="26384275#1" fromLane="0" toLane="0" via=":1894312954_2_0" dir="s" state="M"/>
    <connection from="26384275#0" to="-26384275#0" fromLane="0" toLane="0" via=":1894312954_3_0" dir="t" state="m"/>
    <connection from="26384275#1" to="26384275#2" fromLane="0" toLane="0" via=":853135516_2_0" dir="s" state="M"/>
    <connection from="26384275#1" to="-26384275#1" fromLane="0" toLane="0" via=":853135516_3_0" dir="t" state="m"/>
    <connection from="26384275#2" to="-26384275#2" fromLane="0" toLane="0" via=":289047670_0_0" dir="t" state="M"/>
    <connection from="26384298" to="103268088#0" fromLane="0" toLane="0" via=":1192507866_0_0" dir="s" state="M"/>
    <connection from="26384298" to="-26384298" fromLane="0" toLane="0" via=":1192507866_1_0" dir="t" state="m"/>
    <connection from="26562389#0" to="26562389#1" fromLane="0" toLane="0" via=":440765481_0_0" dir="s" state="M"/>
    <connection from="26562389#0" to="37601918" fromLane="0" toLane="0" via=":440765481_1_0" dir="l" state="="/>
    <connection from="26562389#0" to="-26562389#0" fromLane="0" toLane="0" via=":440765481_2_0" dir="t" state="="/>
    <connection from="26562389#1" to="26562389#2" fromLane="0" toLane="0" via=":1424270251_0_0" dir="s" state="M"/>
    <connection from="26562389#1" to="-26562389#1" fromLane="0" toLane="0" via=":1424270251_1_0" dir="t" state="m"/>
    <connection from="26562389#2" to="26562389#3" fromLane="0" toLane="0" via=":291185195_0_0" dir="s" state="M"/>
    <connection from="26562389#2" to="26562391#0" fromLane="0" toLane="0" via=":291185195_1_0" dir="l" state="="/>
    <connection from="26562389#2" to="-26562389#2" fromLane="0" toLane="0" via=":291185195_2_0" dir="t" state="="/>
    <connection from="26562389#3" to="26562389#4" fromLane="0" toLane="0" via=":291185192_6_0" dir="s" state="M"/>
    <connection from="26562389#3" to="26562396" fromLane="0" toLane="0" via=":291185192_7_0" dir="l" state="="/>
    <connection from="26562389#3" to="-26562389#3" fromLane="0" toLane="0" via=":291185192_8_0" dir="t" state="="/>
    <connection from="26562389#4" to="26562404#0" fromLane="0" toLane="0" via=":291185409_6_0" dir="r" state="M"/>
    <connection from="26562389#4" to="26562389#5" fromLane="0" toLane="0" via=":291185409_7_0" dir="s" state="="/>
    <connection from="26562389#4" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_8_0" dir="t" state="="/>
    <connection from="26562389#5" to="38167738#5" fromLane="0" toLane="1" via=":291185143_3_0" dir="r" state="m"/>
    <connection from="26562389#5" to="-38167738#4" fromLane="0" toLane="1" via=":291185143_4_0" dir="l" state="m"/>
    <connection from="26562389#5" to="-26562389#5" fromLane="0" toLane="0" via=":291185143_5_0" dir="t" state="m"/>
    <connection from="26562391#0" to="-26562396" fromLane="0" toLane="0" via=":291185194_6_0" dir="r" state="M"/>
    <connection from="26562391#0" to="26562391#1" fromLane="0" toLane="0" via=":291185194_7_0" dir="s" state="="/>
    <connection from="26562391#0" to="-26562391#0" fromLane="0" toLane="0" via=":291185194_8_0" dir="t" state="="/>
    <connection from="26562391#1" to="-26562391#1" fromLane="0" toLane="0" via=":291185148_0_0" dir="t" state="M"/>
    <connection from="26562396" to="26562391#1" fromLane="0" toLane="0" via=":291185194_3_0" dir="r" state="M"/>
    <connection from="26562396" to="-26562391#0" fromLane="0" toLane="0" via=":291185194_4_0" dir="l" state="="/>
    <connection from="26562396" to="-26562396" fromLane="0" toLane="0" via=":291185194_5_0" dir="t" state="="/>
    <connection from="26562404#0" to="-37752125#1" fromLane="0" toLane="0" via=":442839527_6_0" dir="r" state="M"/>
    <connection from="26562404#0" to="26562404#1" fromLane="0" toLane="0" via=":442839527_7_0" dir="s" state="="/>
    <connection from="26562404#0" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_8_0" dir="t" state="="/>
    <connection from="26562404#1" to="37752125#0" fromLane="0" toLane="0" via=":442839529_6_0" dir="r" state="M"/>
    <connection from="26562404#1" to="26562404#2" fromLane="0" toLane="0" via=":442839529_7_0" dir="s" state="="/>
    <connection from="26562404#1" to="-26562404#1" fromLane="0" toLane="0" via=":442839529_8_0" dir="t" state="="/>
    <connection from="26562404#2" to="38167738#8" fromLane="0" toLane="1" via=":291185412_3_0" dir="r" state="m"/>
    <connection from="26562404#2" to="-38167738#7" fromLane="0" toLane="1" via=":291185412_4_0" dir="l" state="m"/>
    <connection from="26562404#2" to="-26562404#2" fromLane="0" toLane="0" via=":291185412_5_0" dir="t" state="m"/>
    <connection from="26775981#0" to="26775981#1" fromLane="0" toLane="0" via=":293696006_3_0" dir="s" state="M"/>
    <connection from="26775981#0" to="26775984" fromLane="0" toLane="0" via=":293696006_4_0" dir="l" state="="/>
    <connection from="26775981#0" to="-26775981#0" fromLane="0" toLane="0" via=":293696006_5_0" dir="t" state="="/>
    <connection from="26775981#1" to="26775981#2" fromLane="0" toLane="0" via=":429587899_3_0" dir="s" state="M"/>
    <connection from="26775981#1" to="-36943301" fromLane="0" toLane="0" via=":429587899_4_0" dir="l" state="="/>
    <connection from="26775981#1" to="-26775981#1" fromLane="0" toLane="0" via=":429587899_5_0" dir="t" state="="/>
    <connection from="26775981#2" to="26775981#3" fromLane="0" toLane="0" via=":293696234_3_0" dir="s" state="M"/>
    <connection from="26775981#2" to="26776014#0" fromLane="0" toLane="0" via=":293696234_4_0" dir="l" state="="/>
    <connection from="26775981#2" to="-26775981#2" fromLane="0" toLane="0" via=":293696234_5_0" dir="t" state="="/>
    <connection from="26775981#3" to="-26775981#3" fromLane="0" toLane="0" via=":293695883_4_0" dir="t" state="M"/>
    <connection from="26775984" to="-26775984" fromLane="0" toLane="0" via=":293696007_0_0" dir="t" state="M"/>
    <connection from="26776014#0" to="26776014#1" fromLane="0" toLane="0" via=":293696352_3_0" dir="r" state="M"/>
    <connection from="26776014#0" to="36943296#0" fromLane="0" toLane="0" via=":293696352_4_0" dir="s" state="="/>
    <connection from="26776014#0" to="-26776014#0" fromLane="0" toLane="0" via=":293696352_5_0" dir="t" state="="/>
    <connection from="26776014#1" to="-31288488" fromLane="0" toLane="0" via=":293696354_3_0" dir="r" state="M"/>
    <connection from="26776014#1" to="26776014#2" fromLane="0" toLane="0" via=":293696354_4_0" dir="l" state="="/>
    <connection from="26776014#1" to="-26776014#1" fromLane="0" toLane="0" via=":293696354_5_0" dir="t" state="="/>
    <connection from="26776014#2" to="26776014#3" fromLane="0" toLane="0" via=":293696356_0_0" dir="r" state="M"/>
    <connection from="26776014#2" to="-26776014#2" fromLane="0" toLane="0" via=":293696356_1_0" dir="t" state="="/>
    <connection from="26776014#3" to="26776014#4" fromLane="0" toLane="0" via=":429587898_0_0" dir="s" state="M"/>
    <connection from="26776014#3" to="36943288#0" fromLane="0" toLane="0" via=":429587898_1_0" dir="l" state="="/>
    <connection from="26776014#3" to="-26776014#3" fromLane="0" toLane="0" via=":429587898_2_0" dir="t" state="="/>
    <connection from="26776014#4" to="-7782975#0" fromLane="0" toLane="1" via=":293696357_3_0" dir="r" state="m"/>
    <connection from="26776014#4" to="7782975#1" fromLane="0" toLane="1" via=":293696357_4_0" dir="l" state="m"/>
    <connection from="26776014#4" to="-26776014#4" fromLane="0" toLane="0" via=":293696357_5_0" dir="t" state="m"/>
    <connection from="26776026#0" to="26776032" fromLane="0" toLane="0" via=":293696558_6_0" dir="r" state="M"/>
    <connection from="26776026#0" to="26776026#1" fromLane="0" toLane="0" via=":293696558_7_0" dir="s" state="="/>
    <connection from="26776026#0" to="-26776026#0" fromLane="0" toLane="0" via=":293696558_8_0" dir="t" state="="/>
    <connection from="26776026#1" to="-26776026#1" fromLane="0" toLane="0" via=":293696556_1_0" dir="t" state="M"/>
    <connection from="26776032" to="-26776032" fromLane="0" toLane="0" via=":293696602_0_0" dir="t" state="M"/>
    <connection from="27059094" to="7745716#5" fromLane="0" toLane="1" via=":296893556_0_0" dir="r" state="m"/>
    <connection from="27059094" to="-27059094" fromLane="0" toLane="0" via=":296893556_1_0" dir="t" state="m"/>
    <connection from="27059110#0" to="27059110#1" fromLane="0" toLane="0" via=":467106195_0_0" dir="s" state="M"/>
    <connection from="27059110#0" to="-27059110#0" fromLane="0" toLane="0" via=":467106195_1_0" dir="t" state="m"/>
    <connection from="27059110#1" to="7745716#2" fromLane="0" toLane="1" via=":270703437_2_0" dir="l" state="m"/>
    <connection from="27059110#1" to="-27059110#1" fromLane="0" toLane="0" via=":270703437_3_0" dir="t" state="m"/>
    <connection from="29136063#0" to="-121068763" fromLane="1" toLane="0" via=":1356130769_2_0" dir="r" state="M"/>
    <connection from="29136063#0" to="29136063#1" fromLane="1" toLane="1" via=":1356130769_3_0" dir="s" state="M"/>
    <connection from="29136063#0" to="29136063#1" fromLane="2" toLane="2" via=":1356130769_3_1" dir="s" state="M"/>
    <connection from="29136063#1" to="7745711#0" fromLane="1" toLane="1" via=":26154200_0_0" dir="r" state="M"/>
    <connection from="29136063#1" to="29136063#2" fromLane="1" toLane="1" via=":26154200_1_0" dir="s" state="M"/>
    <connection from="29136063#1" to="29136063#2" fromLane="2" toLane="2" via=":26154200_1_1" dir="s" state="M"/>
    <connection from="29136063#2" to="-5724308#2" fromLane="1" toLane="1" via=":43242035_2_0" dir="r" state="M"/>
    <connection from="29136063#2" to="29136063#3" fromLane="1" toLane="1" via=":43242035_3_0" dir="s" state="M"/>
    <connection from="29136063#2" to="29136063#3" fromLane="2" toLane="2" via=":43242035_3_1" dir="s" state="M"/>
    <connection from="29136063#3" to="64797654#2" fromLane="1" toLane="0" via=":26193288_2_0" dir="l" state="m"/>
    <connection from="29136063#3" to="64797654#2" fromLane="2" toLane="1" via=":26193288_2_1" dir="l" state="m"/>
    <connection from="30425847#0" to="-8034799#6" fromLane="1" toLane="1" via=":cluster_26153656_34673725_4_0" dir="r" state="M"/>
    <connection from="30425847#0" to="30425847#1" fromLane="1" toLane="1" via=":cluster_26153656_34673725_5_0" dir="s" state="M"/>
    <connection from="30425847#0" to="30425847#1" fromLane="2" toLane="2" via=":cluster_26153656_34673725_5_1" dir="s" state="M"/>
    <connection from="30425847#0" to="-25363135#2" fromLane="2" toLane="1" via=":cluster_26153656_34673725_7_0" dir="l" state="m"/>
    <connection from="30425847#0" to="23209601#3" fromLane="2" toLane="2" via=":cluster_26153656_34673725_8_0" dir="t" state="m"/>
    <connection from="30425847#1" to="-24038534#1" fromLane="1" toLane="0" via=":271359580_2_0" dir="r" state="M"/>
    <connection from="30425847#1" to="30425847#2" fromLane="1" toLane="1" via=":271359580_3_0" dir="s" state="M"/>
    <connection from="30425847#1" to="30425847#2" fromLane="2" toLane="2" via=":271359580_3_1" dir="s" state="M"/>
    <connection from="30425847#2" to="44068783" fromLane="1" toLane="0" via=":560140373_0_0" dir="r" state="M"/>
    <connection from="30425847#2" to="30425847#3" fromLane="1" toLane="1" via=":560140373_1_0" dir="s" state="M"/>
    <connection from="30425847#2" to="30425847#3" fromLane="2" toLane="2" via=":560140373_1_1" dir="s" state="M"/>
    <connection from="30425847#3" to="30425847#4" fromLane="1" toLane="1" via=":21613360_0_0" dir="s" state="M"/>
    <connection from="30425847#3" to="30425847#4" fromLane="2" toLane="2" via=":21613360_0_1" dir="s" state="M"/>
    <connection from="30738461" to="-38167741#3" fromLane="0" toLane="1" via=":cluster_339975567_43242046_0_0" dir="r" state="m"/>
    <connection from="30738461" to="-5724307" fromLane="0" toLane="1" via=":cluster_339975567_43242046_1_0" dir="s" state="m"/>
    <connection from="30738461" to="38167741#5" fromLane="0" toLane="1" via=":cluster_339975567_43242046_2_0" dir="l" state="m"/>
    <connection from="30738461" to="-30738461" fromLane="0" toLane="0" via=":cluster_339975567_43242046_3_0" dir="t" state="m"/>
    <connection from="31281702#0" to="31281702#1" fromLane="0" toLane="0" via=":293695883_0_0" dir="l" state="M"/>
    <connection from="31281702#0" to="-31281702#0" fromLane="0" toLane="0" via=":293695883_1_0" dir="t" state="m"/>
    <connection from="31281702#1" to="-31281702#1" fromLane="0" toLane="0" via=":381910193_0_0" dir="t" state="M"/>
    <connection from="31288488" to="26776014#2" fromLane="0" toLane="0" via=":293696354_0_0" dir="s" state="M"/>
    <connection from="31288488" to="-26776014#1" fromLane="0" toLane="0" via=":293696354_1_0" dir="l" state="="/>
    <connection from="31288488" to="-31288488" fromLane="0" toLane="0" via=":293696354_2_0" dir="t" state="="/>
    <connection from="33049407#0" to="33049407#1" fromLane="1" toLane="1" via=":378917495_3_0" dir="s" state="m"/>
    <connection from="33049407#0" to="64797654#4" fromLane="1" toLane="0" via=":378917495_4_0" dir="s" state="m"/>
    <connection from="33049407#0" to="-33049407#0" fromLane="1" toLane="1" via=":378917495_5_0" dir="t" state="m"/>
    <connection from="33049407#1" to="33049407#2" fromLane="1" toLane="1" via=":59824154_3_0" dir="s" state="m"/>
    <connection from="33049407#1" to="64797654#5" fromLane="1" toLane="1" via=":59824154_4_0" dir="s" state="m"/>
    <connection from="33049407#1" to="-33049407#1" fromLane="1" toLane="1" via=":59824154_5_0" dir="t" state="m"/>
    <connection from="33049407#2" to="165574143" fromLane="1" toLane="1" via=":1771199559_8_0" dir="r" state="m"/>
    <connection from="33049407#2" to="33049407#3" fromLane="1" toLane="1" via=":1771199559_9_0" dir="s" state="m"/>
    <connection from="33049407#2" to="64797654#6" fromLane="1" toLane="1" via=":1771199559_10_0" dir="s" state="m"/>
    <connection from="33049407#2" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_11_0" dir="t" state="m"/>
    <connection from="33049407#3" to="33049407#4" fromLane="1" toLane="1" via=":269964113_4_0" dir="s" state="m"/>
    <connection from="33049407#3" to="64797654#7" fromLane="1" toLane="0" via=":269964113_5_0" dir="s" state="m"/>
    <connection from="33049407#3" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_6_0" dir="l" state="m"/>
    <connection from="33049407#3" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_7_0" dir="t" state="m"/>
    <connection from="33049407#4" to="33049407#5" fromLane="1" toLane="1" via=":480440288_3_0" dir="s" state="m"/>
    <connection from="33049407#4" to="64797654#8" fromLane="1" toLane="1" via=":480440288_4_0" dir="s" state="m"/>
    <connection from="33049407#4" to="-33049407#4" fromLane="1" toLane="1" via=":480440288_5_0" dir="t" state="m"/>
    <connection from="33049407#5" to="33049407#6" fromLane="1" toLane="1" via=":59824195_3_0" dir="s" state="m"/>
    <connection from="33049407#5" to="64797654#9" fromLane="1" toLane="1" via=":59824195_4_0" dir="s" state="m"/>
    <connection from="33049407#5" to="-33049407#5" fromLane="1" toLane="1" via=":59824195_5_0" dir="t" state="m"/>
    <connection from="33049407#6" to="33049407#7" fromLane="1" toLane="1" via=":266777507_3_0" dir="s" state="m"/>
    <connection from="33049407#6" to="64797654#10" fromLane="1" toLane="1" via=":266777507_4_0" dir="s" state="m"/>
    <connection from="33049407#6" to="-33049407#6" fromLane="1" toLane="1" via=":266777507_5_0" dir="t" state="m"/>
    <connection from="33049407#7" to="64797654#11" fromLane="1" toLane="0" via=":36745051_0_0" dir="s" state="m"/>
    <connection from="33049407#7" to="-33049407#7" fromLane="1" toLane="1" via=":36745051_1_0" dir="t" state="m"/>
    <connection from="33049438#0" to="5724307" fromLane="1" toLane="1" via=":43242043_2_0" dir="r" state="M"/>
    <connection from="33049438#0" to="33049438#1" fromLane="1" toLane="1" via=":43242043_3_0" dir="s" state="M"/>
    <connection from="33049438#0" to="33049438#1" fromLane="2" toLane="2" via=":43242043_3_1" dir="s" state="M"/>
    <connection from="33049438#1" to="5237595" fromLane="1" toLane="1" via=":28142772_2_0" dir="r" state="M"/>
    <connection from="33049438#1" to="166445406" fromLane="1" toLane="1" via=":28142772_3_0" dir="s" state="M"/>
    <connection from="33049438#1" to="166445406" fromLane="2" toLane="2" via=":28142772_3_1" dir="s" state="M"/>
    <connection from="33070760#0" to="24038475#0" fromLane="1" toLane="0" via=":34677711_8_0" dir="r" state="M"/>
    <connection from="33070760#0" to="33070760#1" fromLane="1" toLane="1" via=":34677711_9_0" dir="s" state="M"/>
    <connection from="33070760#0" to="5088373#0" fromLane="1" toLane="1" via=":34677711_10_0" dir="l" state="m"/>
    <connection from="33070760#0" to="-33070760#0" fromLane="1" toLane="1" via=":34677711_11_0" dir="t" state="m"/>
    <connection from="33070760#1" to="5724308#0" fromLane="1" toLane="1" via=":43242031_6_0" dir="r" state="M"/>
    <connection from="33070760#1" to="33070760#2" fromLane="1" toLane="1" via=":43242031_7_0" dir="s" state="="/>
    <connection from="33070760#1" to="-33070760#1" fromLane="1" toLane="1" via=":43242031_8_0" dir="t" state="="/>
    <connection from="33070760#2" to="24396404" fromLane="1" toLane="0" via=":264778809_6_0" dir="r" state="M"/>
    <connection from="33070760#2" to="33070760#3" fromLane="1" toLane="1" via=":264778809_7_0" dir="s" state="M"/>
    <connection from="33070760#2" to="-33070760#2" fromLane="1" toLane="1" via=":264778809_8_0" dir="t" state="m"/>
    <connection from="33070760#3" to="25363135#0" fromLane="1" toLane="1" via=":35651461_3_0" dir="s" state="M"/>
    <connection from="33070760#3" to="7745716#0" fromLane="1" toLane="1" via=":35651461_4_0" dir="l" state="="/>
    <connection from="33070760#3" to="-33070760#3" fromLane="1" toLane="1" via=":35651461_5_0" dir="t" state="="/>
    <connection from="36943288#0" to="36943288#1" fromLane="0" toLane="0" via=":667901703_0_0" dir="s" state="m"/>
    <connection from="36943288#0" to="-36943288#0" fromLane="0" toLane="0" via=":667901703_1_0" dir="t" state="m"/>
    <connection from="36943288#1" to="-36943292#0" fromLane="0" toLane="0" via=":429587900_0_0" dir="r" state="M"/>
    <connection from="36943288#1" to="36943292#1" fromLane="0" toLane="0" via=":429587900_1_0" dir="l" state="="/>
    <connection from="36943288#1" to="-36943288#1" fromLane="0" toLane="0" via=":429587900_2_0" dir="t" state="="/>
    <connection from="36943289#0" to="36943289#1" fromLane="0" toLane="0" via=":429587902_6_0" dir="r" state="M"/>
    <connection from="36943289#0" to="37601917" fromLane="0" toLane="0" via=":429587902_7_0" dir="l" state="="/>
    <connection from="36943289#0" to="-36943289#0" fromLane="0" toLane="0" via=":429587902_8_0" dir="t" state="="/>
    <connection from="36943289#1" to="37399605" fromLane="0" toLane="0" via=":436828486_0_0" dir="r" state="M"/>
    <connection from="36943289#1" to="36943289#2" fromLane="0" toLane="0" via=":436828486_1_0" dir="s" state="M"/>
    <connection from="36943289#1" to="-36943289#1" fromLane="0" toLane="0" via=":436828486_2_0" dir="t" state="m"/>
    <connection from="36943289#2" to="37399606" fromLane="0" toLane="0" via=":429587903_0_0" dir="s" state="M"/>
    <connection from="36943289#2" to="36943289#3" fromLane="0" toLane="0" via=":429587903_1_0" dir="l" state="="/>
    <connection from="36943289#2" to="-36943289#2" fromLane="0" toLane="0" via=":429587903_2_0" dir="t" state="="/>
    <connection from="36943289#3" to="-36943289#3" fromLane="0" toLane="0" via=":293696556_0_0" dir="t" state="M"/>
    <connection from="36943290" to="38306209" fromLane="0" toLane="0" via=":429587906_0_0" dir="l" state="M"/>
    <connection from="36943290" to="-36943290" fromLane="0" toLane="0" via=":429587906_1_0" dir="t" state="m"/>
    <connection from="36943292#0" to="36943292#1" fromLane="0" toLane="0" via=":429587900_6_0" dir="s" state="M"/>
    <connection from="36943292#0" to="-36943288#1" fromLane="0" toLane="0" via=":429587900_7_0" dir="l" state="="/>
    <connection from="36943292#0" to="-36943292#0" fromLane="0" toLane="0" via=":429587900_8_0" dir="t" state="="/>
    <connection from="36943292#1" to="-36943292#1" fromLane="0" toLane="0" via=":429587908_1_0" dir="t" state="M"/>
    <connection from="36943296#0" to="36943296#1" fromLane="0" toLane="0" via=":667901708_1_0" dir="s" state="M"/>
    <connection from="36943296#0" to="-36943296#0" fromLane="0" toLane="0" via=":667901708_2_0" dir="t" state="m"/>
    <connection from="36943296#1" to="-36943296#1" fromLane="0" toLane="0" via=":429587921_0_0" dir="t" state="M"/>
    <connection from="36943301" to="-26775981#1" fromLane="0" toLane="0" via=":429587899_6_0" dir="r" state="M"/>
    <connection from="36943301" to="26775981#2" fromLane="0" toLane="0" via=":429587899_7_0" dir="l" state="="/>
    <connection from="36943301" to="-36943301" fromLane="0" toLane="0" via=":429587899_8_0" dir="t" state="="/>
    <connection from="37399604#0" to="-37399606" fromLane="0" toLane="0" via=":436828505_6_0" dir="r" state="M"/>
    <connection from="37399604#0" to="37399604#1" fromLane="0" toLane="0" via=":436828505_7_0" dir="s" state="="/>
    <connection from="37399604#0" to="-37399604#0" fromLane="0" toLane="0" via=":436828505_8_0" dir="t" state="="/>
    <connection from="37399604#1" to="37399604#2" fromLane="0" toLane="0" via=":437327480_3_0" dir="s" state="M"/>
    <connection from="37399604#1" to="-37415994" fromLane="0" toLane="0" via=":437327480_4_0" dir="l" state="="/>
    <connection from="37399604#1" to="-37399604#1" fromLane="0" toLane="0" via=":437327480_5_0" dir="t" state="="/>
    <connection from="37399604#2" to="-37399604#2" fromLane="0" toLane="0" via=":436828507_2_0" dir="t" state="m"/>
    <connection from="37399604#2" to="-37399605" fromLane="0" toLane="0" via=":436828507_3_0" dir="r" state="M"/>
    <connection from="37399605" to="-37399604#2" fromLane="0" toLane="0" via=":436828507_0_0" dir="l" state="M"/>
    <connection from="37399605" to="-37399605" fromLane="0" toLane="0" via=":436828507_1_0" dir="t" state="m"/>
    <connection from="37399606" to="37399604#1" fromLane="0" toLane="0" via=":436828505_3_0" dir="r" state="M"/>
    <connection from="37399606" to="-37399604#0" fromLane="0" toLane="0" via=":436828505_4_0" dir="l" state="="/>
    <connection from="37399606" to="-37399606" fromLane="0" toLane="0" via=":436828505_5_0" dir="t" state="="/>
    <connection from="37415994" to="-37399604#1" fromLane="0" toLane="0" via=":437327480_6_0" dir="r" state="M"/>
    <connection from="37415994" to="37399604#2" fromLane="0" toLane="0" via=":437327480_7_0" dir="l" state="="/>
    <connection from="37415994" to="-37415994" fromLane="0" toLane="0" via=":437327480_8_0" dir="t" state="="/>
    <connection from="37593790#0" to="-49844607" fromLane="0" toLane="0" via=":633292230_6_0" dir="r" state="M"/>
    <connection from="37593790#0" to="37593790#1" fromLane="0" toLane="0" via=":633292230_7_0" dir="s" state="="/>
    <connection from="37593790#0" to="-37593790#0" fromLane="0" toLane="0" via=":633292230_8_0" dir="t" state="="/>
    <connection from="37593790#1" to="38227185" fromLane="0" toLane="0" via=":450519041_2_0" dir="s" state="M"/>
    <connection from="37593790#1" to="-37593790#1" fromLane="0" toLane="0" via=":450519041_3_0" dir="t" state="m"/>
    <connection from="37593791#0" to="37593791#1" fromLane="0" toLane="0" via=":442839521_3_0" dir="s" state="="/>
    <connection from="37593791#0" to="-37752126#1" fromLane="0" toLane="0" via=":442839521_4_0" dir="R" state="="/>
    <connection from="37593791#0" to="-37593791#0" fromLane="0" toLane="0" via=":442839521_5_0" dir="t" state="="/>
    <connection from="37593791#1" to="-37593791#1" fromLane="0" toLane="0" via=":307961027_0_0" dir="t" state="M"/>
    <connection from="37601917" to="-37601917" fromLane="0" toLane="0" via=":429587921_1_0" dir="t" state="M"/>
    <connection from="37601918" to="-37601918" fromLane="0" toLane="0" via=":440765482_0_0" dir="t" state="M"/>
    <connection from="37752125#0" to="37752125#1" fromLane="0" toLane="0" via=":442839558_0_0" dir="s" state="M"/>
    <connection from="37752125#0" to="-37752125#0" fromLane="0" toLane="0" via=":442839558_1_0" dir="t" state="m"/>
    <connection from="37752125#1" to="26562404#1" fromLane="0" toLane="0" via=":442839527_3_0" dir="r" state="M"/>
    <connection from="37752125#1" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_4_0" dir="l" state="="/>
    <connection from="37752125#1" to="-37752125#1" fromLane="0" toLane="0" via=":442839527_5_0" dir="t" state="="/>
    <connection from="37752126#0" to="37752126#1" fromLane="0" toLane="0" via=":442839558_4_0" dir="r" state="M"/>
    <connection from="37752126#0" to="-37752126#0" fromLane="0" toLane="0" via=":442839558_5_0" dir="t" state="m"/>
    <connection from="37752126#1" to="37593791#1" fromLane="0" toLane="0" via=":442839521_0_0" dir="r" state="M"/>
    <connection from="37752126#1" to="-37752126#1" fromLane="0" toLane="0" via=":442839521_1_0" dir="t" state="="/>
    <connection from="37752126#1" to="-37593791#0" fromLane="0" toLane="0" via=":442839521_2_0" dir="l" state="="/>
    <connection from="38167738#0" to="-129013950" fromLane="1" toLane="0" via=":1424270250_6_0" dir="r" state="M"/>
    <connection from="38167738#0" to="38167738#1" fromLane="1" toLane="1" via=":1424270250_7_0" dir="s" state="M"/>
    <connection from="38167738#0" to="-38167738#0" fromLane="1" toLane="1" via=":1424270250_8_0" dir="t" state="m"/>
    <connection from="38167738#1" to="38167738#2" fromLane="1" toLane="1" via=":436828502_6_0" dir="s" state="M"/>
    <connection from="38167738#1" to="37399604#0" fromLane="1" toLane="0" via=":436828502_7_0" dir="l" state="m"/>
    <connection from="38167738#1" to="-38167738#1" fromLane="1" toLane="1" via=":436828502_8_0" dir="t" state="m"/>
    <connection from="38167738#2" to="38167738#3" fromLane="1" toLane="1" via=":293696530_6_0" dir="s" state="M"/>
    <connection from="38167738#2" to="26776026#0" fromLane="1" toLane="0" via=":293696530_7_0" dir="l" state="m"/>
    <connection from="38167738#2" to="-38167738#2" fromLane="1" toLane="1" via=":293696530_8_0" dir="t" state="m"/>
    <connection from="38167738#3" to="38167738#4" fromLane="1" toLane="1" via=":440696682_6_0" dir="s" state="M"/>
    <connection from="38167738#3" to="37593790#0" fromLane="1" toLane="0" via=":440696682_7_0" dir="l" state="m"/>
    <connection from="38167738#3" to="-38167738#3" fromLane="1" toLane="1" via=":440696682_8_0" dir="t" state="m"/>
    <connection from="38167738#4" to="-26562389#5" fromLane="1" toLane="0" via=":291185143_6_0" dir="r" state="M"/>
    <connection from="38167738#4" to="38167738#5" fromLane="1" toLane="1" via=":291185143_7_0" dir="s" state="M"/>
    <connection from="38167738#4" to="-38167738#4" fromLane="1" toLane="1" via=":291185143_8_0" dir="t" state="m"/>
    <connection from="38167738#5" to="38167738#6" fromLane="1" toLane="1" via=":293695864_6_0" dir="s" state="M"/>
    <connection from="38167738#5" to="26775981#0" fromLane="1" toLane="0" via=":293695864_7_0" dir="l" state="m"/>
    <connection from="38167738#5" to="-38167738#5" fromLane="1" toLane="1" via=":293695864_8_0" dir="t" state="m"/>
    <connection from="38167738#6" to="38167738#7" fromLane="1" toLane="1" via=":1424274807_6_0" dir="s" state="M"/>
    <connection from="38167738#6" to="129014453" fromLane="1" toLane="0" via=":1424274807_7_0" dir="l" state="m"/>
    <connection from="38167738#6" to="-38167738#6" fromLane="1" toLane="1" via=":1424274807_8_0" dir="t" state="m"/>
    <connection from="38167738#7" to="-26562404#2" fromLane="1" toLane="0" via=":291185412_6_0" dir="r" state="M"/>
    <connection from="38167738#7" to="38167738#8" fromLane="1" toLane="1" via=":291185412_7_0" dir="s" state="M"/>
    <connection from="38167738#7" to="-38167738#7" fromLane="1" toLane="1" via=":291185412_8_0" dir="t" state="m"/>
    <connection from="38167738#8" to="61734682#2" fromLane="1" toLane="1" via=":cluster_269964112_269964114_14_0" dir="r" state="m"/>
    <connection from="38167738#8" to="38167741#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_15_0" dir="s" state="m"/>
    <connection from="38167738#8" to="23207363#1" fromLane="1" toLane="2" via=":cluster_269964112_269964114_16_0" dir="l" state="m"/>
    <connection from="38167738#8" to="-38167738#8" fromLane="1" toLane="1" via=":cluster_269964112_269964114_17_0" dir="t" state="m"/>
    <connection from="38167741#1" to="5237597" fromLane="1" toLane="0" via=":36854115_6_0" dir="r" state="M"/>
    <connection from="38167741#1" to="38167741#2" fromLane="1" toLane="1" via=":36854115_7_0" dir="s" state="M"/>
    <connection from="38167741#1" to="-38167741#1" fromLane="1" toLane="1" via=":36854115_8_0" dir="t" state="m"/>
    <connection from="38167741#2" to="-5237595" fromLane="1" toLane="1" via=":36854116_6_0" dir="r" state="M"/>
    <connection from="38167741#2" to="38167741#3" fromLane="1" toLane="1" via=":36854116_7_0" dir="s" state="="/>
    <connection from="38167741#2" to="-38167741#2" fromLane="1" toLane="1" via=":36854116_8_0" dir="t" state="="/>
    <connection from="38167741#3" to="-5724307" fromLane="1" toLane="1" via=":cluster_339975567_43242046_12_0" dir="r" state="M"/>
    <connection from="38167741#3" to="38167741#5" fromLane="1" toLane="1" via=":cluster_339975567_43242046_13_0" dir="s" state="M"/>
    <connection from="38167741#3" to="-30738461" fromLane="1" toLane="0" via=":cluster_339975567_43242046_14_0" dir="l" state="m"/>
    <connection from="38167741#3" to="-38167741#3" fromLane="1" toLane="1" via=":cluster_339975567_43242046_15_0" dir="t" state="m"/>
    <connection from="38167741#5" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_13_0" dir="r" state="m"/>
    <connection from="38167741#5" to="33049407#4" fromLane="1" toLane="1" via=":269964113_14_0" dir="l" state="m"/>
    <connection from="38167741#5" to="64797654#7" fromLane="1" toLane="1" via=":269964113_15_0" dir="l" state="m"/>
    <connection from="38167741#5" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_16_0" dir="t" state="m"/>
    <connection from="38227185" to="-38227185" fromLane="0" toLane="0" via=":440696681_0_0" dir="t" state="M"/>
    <connection from="38306209" to="36943289#0" fromLane="0" toLane="0" via=":429587901_2_0" dir="s" state="M"/>
    <connection from="38306209" to="-38306209" fromLane="0" toLane="0" via=":429587901_3_0" dir="t" state="m"/>
    <connection from="39085064" to="4314834#3" fromLane="0" toLane="1" via=":467011004_0_0" dir="r" state="m"/>
    <connection from="39085064" to="-39085064" fromLane="0" toLane="0" via=":467011004_1_0" dir="t" state="m"/>
    <connection from="4304448#1" to="206498911#0" fromLane="1" toLane="1" via=":34677652_0_0" dir="s" state="M"/>
    <connection from="4304448#1" to="8034799#0" fromLane="1" toLane="1" via=":34677652_1_0" dir="l" state="="/>
    <connection from="4304448#1" to="-4304448#1" fromLane="1" toLane="1" via=":34677652_2_0" dir="t" state="="/>
    <connection from="4314834#0" to="4304448#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_7_0" dir="r" state="M"/>
    <connection from="4314834#0" to="4314834#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_8_0" dir="s" state="M"/>
    <connection from="4314834#0" to="4314834#1" fromLane="2" toLane="2" via=":cluster_26153648_34043448_8_1" dir="s" state="M"/>
    <connection from="4314834#0" to="206498903" fromLane="2" toLane="2" via=":cluster_26153648_34043448_10_0" dir="t" state="m"/>
    <connection from="4314834#1" to="-25952467" fromLane="1" toLane="0" via=":296924344_2_0" dir="r" state="M"/>
    <connection from="4314834#1" to="4314834#2" fromLane="1" toLane="1" via=":296924344_3_0" dir="s" state="M"/>
    <connection from="4314834#1" to="4314834#2" fromLane="2" toLane="2" via=":296924344_3_1" dir="s" state="M"/>
    <connection from="4314834#2" to="-39085064" fromLane="1" toLane="0" via=":467011004_2_0" dir="r" state="M"/>
    <connection from="4314834#2" to="4314834#3" fromLane="1" toLane="1" via=":467011004_3_0" dir="s" state="M"/>
    <connection from="4314834#2" to="4314834#3" fromLane="2" toLane="2" via=":467011004_3_1" dir="s" state="M"/>
    <connection from="4314834#3" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_15_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="15" dir="r" state="O"/>
    <connection from="4314834#3" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_16_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="16" dir="s" state="O"/>
    <connection from="4314834#3" to="29136063#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_16_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="17" dir="s" state="O"/>
    <connection from="4314834#3" to="23207363#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_18_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="18" dir="l" state="o"/>
    <connection from="4314834#3" to="23204862" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_19_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="19" dir="t" state="o"/>
    <connection from="44068783" to="-44068783" fromLane="0" toLane="0" via=":560140375_0_0" dir="t" state="M"/>
    <connection from="44419041" to="-44419041" fromLane="0" toLane="0" via=":564631547_0_0" dir="t" state="M"/>
    <connection from="47328513" to="-47328513" fromLane="0" toLane="0" via=":602783338_0_0" dir="t" state="M"/>
    <connection from="49042723#0" to="-49042728" fromLane="0" toLane="0" via=":622336955_6_0" dir="r" state="M"/>
    <connection from="49042723#0" to="49042723#1" fromLane="0" toLane="0" via=":622336955_7_0" dir="s" state="M"/>
    <connection from="49042723#0" to="-49042723#0" fromLane="0" toLane="0" via=":622336955_8_0" dir="t" state="m"/>
    <connection from="49042723#1" to="-49042723#1" fromLane="0" toLane="0" via=":622336960_4_0" dir="t" state="M"/>
    <connection from="49042724" to="49042723#0" fromLane="0" toLane="0" via=":622336943_0_0" dir="s" state="M"/>
    <connection from="49042724" to="-49042724" fromLane="0" toLane="0" via=":622336943_1_0" dir="t" state="m"/>
    <connection from="49042726#0" to="49042726#1" fromLane="0" toLane="0" via=":622336972_0_0" dir="s" state="M"/>
    <connection from="49042726#0" to="49042727" fromLane="0" toLane="0" via=":622336972_1_0" dir="l" state="="/>
    <connection from="49042726#0" to="-49042726#0" fromLane="0" toLane="0" via=":622336972_2_0" dir="t" state="="/>
    <connection from="49042726#1" to="49042726#2" fromLane="0" toLane="0" via=":622336980_3_0" dir="s" state="M"/>
    <connection from="49042726#1" to="-49042726#1" fromLane="0" toLane="0" via=":622336980_4_0" dir="t" state="m"/>
    <connection from="49042726#1" to="49042728" fromLane="0" toLane="0" via=":622336980_5_0" dir="r" state="M"/>
    <connection from="49042726#2" to="5088373#4" fromLane="0" toLane="1" via=":622336990_0_0" dir="r" state="m"/>
    <connection from="49042726#2" to="-5088373#3" fromLane="0" toLane="1" via=":622336990_1_0" dir="l" state="m"/>
    <connection from="49042726#2" to="-49042726#2" fromLane="0" toLane="0" via=":622336990_2_0" dir="t" state="m"/>
    <connection from="49042727" to="5088373#3" fromLane="0" toLane="1" via=":622336999_0_0" dir="r" state="m"/>
    <connection from="49042727" to="-5088373#2" fromLane="0" toLane="1" via=":622336999_1_0" dir="l" state="m"/>
    <connection from="49042727" to="-49042727" fromLane="0" toLane="0" via=":622336999_2_0" dir="t" state="m"/>
    <connection from="49042728" to="49042723#1" fromLane="0" toLane="0" via=":622336955_3_0" dir="r" state="m"/>
    <connection from="49042728" to="-49042723#0" fromLane="0" toLane="0" via=":622336955_4_0" dir="l" state="m"/>
    <connection from="49042728" to="-49042728" fromLane="0" toLane="0" via=":622336955_5_0" dir="t" state="m"/>
    <connection from="49047248" to="-49047248" fromLane="0" toLane="0" via=":277697630_0_0" dir="t" state="M"/>
    <connection from="49844607" to="37593790#1" fromLane="0" toLane="0" via=":633292230_3_0" dir="r" state="M"/>
    <connection from="49844607" to="-37593790#0" fromLane="0" toLane="0" via=":633292230_4_0" dir="l" state="="/>
    <connection from="49844607" to="-49844607" fromLane="0" toLane="0" via=":633292230_5_0" dir="t" state="="/>
    <connection from="50005239#0" to="50005239#1" fromLane="0" toLane="0" via=":622336960_0_0" dir="s" state="M"/>
    <connection from="50005239#0" to="-50005239#0" fromLane="0" toLane="0" via=":622336960_1_0" dir="t" state="m"/>
    <connection from="50005239#1" to="50005239#2" fromLane="0" toLane="0" via=":622336968_0_0" dir="s" state="M"/>
    <connection from="50005239#1" to="-50005239#1" fromLane="0" toLane="0" via=":622336968_1_0" dir="t" state="m"/>
    <connection from="50005239#2" to="5088373#2" fromLane="0" toLane="1" via=":277697633_0_0" dir="r" state="m"/>
    <connection from="50005239#2" to="-5088373#1" fromLane="0" toLane="1" via=":277697633_1_0" dir="l" state="m"/>
    <connection from="50005239#2" to="-50005239#2" fromLane="0" toLane="0" via=":277697633_2_0" dir="t" state="m"/>
    <connection from="5088373#0" to="5563258#0" fromLane="1" toLane="0" via=":34677731_4_0" dir="r" state="M"/>
    <connection from="5088373#0" to="5088373#1" fromLane="1" toLane="1" via=":34677731_5_0" dir="s" state="M"/>
    <connection from="5088373#0" to="8013387" fromLane="1" toLane="1" via=":34677731_6_0" dir="l" state="m"/>
    <connection from="5088373#0" to="-5088373#0" fromLane="1" toLane="1" via=":34677731_7_0" dir="t" state="m"/>
    <connection from="5088373#1" to="-50005239#2" fromLane="1" toLane="0" via=":277697633_3_0" dir="r" state="M"/>
    <connection from="5088373#1" to="5088373#2" fromLane="1" toLane="1" via=":277697633_4_0" dir="s" state="M"/>
    <connection from="5088373#1" to="-5088373#1" fromLane="1" toLane="1" via=":277697633_5_0" dir="t" state="m"/>
    <connection from="5088373#2" to="-49042727" fromLane="1" toLane="0" via=":622336999_3_0" dir="r" state="M"/>
    <connection from="5088373#2" to="5088373#3" fromLane="1" toLane="1" via=":622336999_4_0" dir="s" state="M"/>
    <connection from="5088373#2" to="-5088373#2" fromLane="1" toLane="1" via=":622336999_5_0" dir="t" state="m"/>
    <connection from="5088373#3" to="-49042726#2" fromLane="1" toLane="0" via=":622336990_3_0" dir="r" state="M"/>
    <connection from="5088373#3" to="5088373#4" fromLane="1" toLane="1" via=":622336990_4_0" dir="s" state="M"/>
    <connection from="5088373#3" to="-5088373#3" fromLane="1" toLane="1" via=":622336990_5_0" dir="t" state="m"/>
    <connection from="5088373#4" to="-5088373#4" fromLane="1" toLane="1" via=":35510535_0_0" dir="t" state="M"/>
    <connection from="5229164#0" to="159243113" fromLane="1" toLane="1" via=":34814866_8_0" dir="r" state="M"/>
    <connection from="5229164#0" to="5229164#1" fromLane="1" toLane="1" via=":34814866_9_0" dir="s" state="="/>
    <connection from="5229164#0" to="-165574143" fromLane="1" toLane="1" via=":34814866_10_0" dir="l" state="="/>
    <connection from="5229164#0" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_11_0" dir="t" state="="/>
    <connection from="5229164#1" to="-5229164#1" fromLane="1" toLane="1" via=":27557122_0_0" dir="t" state="M"/>
    <connection from="5237595" to="38167741#3" fromLane="1" toLane="1" via=":36854116_3_0" dir="r" state="M"/>
    <connection from="5237595" to="-38167741#2" fromLane="1" toLane="1" via=":36854116_4_0" dir="l" state="="/>
    <connection from="5237595" to="-5237595" fromLane="1" toLane="1" via=":36854116_5_0" dir="t" state="="/>
    <connection from="5237597" to="-5237597" fromLane="0" toLane="0" via=":36854120_0_0" dir="t" state="M"/>
    <connection from="52572950#0" to="-52572951#1" fromLane="0" toLane="0" via=":667901706_0_0" dir="r" state="M"/>
    <connection from="52572950#0" to="52572950#1" fromLane="0" toLane="0" via=":667901706_1_0" dir="s" state="m"/>
    <connection from="52572950#0" to="-52572950#0" fromLane="0" toLane="0" via=":667901706_2_0" dir="t" state="m"/>
    <connection from="52572950#1" to="-52572950#1" fromLane="0" toLane="0" via=":667901708_0_0" dir="t" state="M"/>
    <connection from="52572951#0" to="52572951#1" fromLane="0" toLane="0" via=":667901703_6_0" dir="s" state="M"/>
    <connection from="52572951#0" to="-52572951#0" fromLane="0" toLane="0" via=":667901703_7_0" dir="t" state="m"/>
    <connection from="52572951#1" to="52572950#1" fromLane="0" toLane="0" via=":667901706_6_0" dir="r" state="M"/>
    <connection from="52572951#1" to="-52572950#0" fromLane="0" toLane="0" via=":667901706_7_0" dir="l" state="M"/>
    <connection from="52572951#1" to="-52572951#1" fromLane="0" toLane="0" via=":667901706_8_0" dir="t" state="m"/>
    <connection from="5563258#0" to="25363167" fromLane="0" toLane="0" via=":cluster_270703615_622360014_4_0" dir="r" state="M"/>
    <connection from="5563258#0" to="5563258#2" fromLane="0" toLane="0" via=":cluster_270703615_622360014_5_0" dir="s" state="="/>
    <connection from="5563258#0" to="49047248" fromLane="0" toLane="0" via=":cluster_270703615_622360014_6_0" dir="l" state="="/>
    <connection from="5563258#0" to="-5563258#0" fromLane="0" toLane="0" via=":cluster_270703615_622360014_7_0" dir="t" state="="/>
    <connection from="5563258#2" to="7745716#4" fromLane="0" toLane="1" via=":634580663_2_0" dir="l" state="m"/>
    <connection from="5563258#2" to="-5563258#2" fromLane="0" toLane="0" via=":634580663_3_0" dir="t" state="m"/>
    <connection from="5724307" to="38167741#5" fromLane="1" toLane="1" via=":cluster_339975567_43242046_8_0" dir="r" state="m"/>
    <connection from="5724307" to="-30738461" fromLane="1" toLane="0" via=":cluster_339975567_43242046_9_0" dir="s" state="m"/>
    <connection from="5724307" to="-38167741#3" fromLane="1" toLane="1" via=":cluster_339975567_43242046_10_0" dir="l" state="m"/>
    <connection from="5724307" to="-5724307" fromLane="1" toLane="1" via=":cluster_339975567_43242046_11_0" dir="t" state="m"/>
    <connection from="5724308#0" to="-24038475#2" fromLane="1" toLane="0" via=":278878848_6_0" dir="r" state="M"/>
    <connection from="5724308#0" to="5724308#1" fromLane="1" toLane="1" via=":278878848_7_0" dir="s" state="M"/>
    <connection from="5724308#0" to="-5724308#0" fromLane="1" toLane="1" via=":278878848_8_0" dir="t" state="m"/>
    <connection from="5724308#1" to="5724308#2" fromLane="1" toLane="1" via=":70936994_3_0" dir="s" state="M"/>
    <connection from="5724308#1" to="9363503#0" fromLane="1" toLane="1" via=":70936994_4_0" dir="l" state="="/>
    <connection from="5724308#1" to="-5724308#1" fromLane="1" toLane="1" via=":70936994_5_0" dir="t" state="="/>
    <connection from="5724308#2" to="29136063#3" fromLane="1" toLane="1" via=":43242035_0_0" dir="r" state="m"/>
    <connection from="5724308#2" to="-5724308#2" fromLane="1" toLane="1" via=":43242035_1_0" dir="t" state="m"/>
    <connection from="58149866#0" to="-61284122" fromLane="0" toLane="0" via=":721437426_6_0" dir="R" state="M"/>
    <connection from="58149866#0" to="58149866#1" fromLane="0" toLane="0" via=":721437426_7_0" dir="s" state="="/>
    <connection from="58149866#0" to="-58149866#0" fromLane="0" toLane="0" via=":721437426_8_0" dir="t" state="="/>
    <connection from="58149866#1" to="61284122" fromLane="0" toLane="0" via=":765703090_2_0" dir="r" state="M"/>
    <connection from="58149866#1" to="-58149866#1" fromLane="0" toLane="0" via=":765703090_3_0" dir="t" state="m"/>
    <connection from="61284120" to="23335805#1" fromLane="0" toLane="0" via=":765703076_1_0" dir="t" state="M"/>
    <connection from="61284122" to="58149866#1" fromLane="0" toLane="0" via=":721437426_3_0" dir="r" state="M"/>
    <connection from="61284122" to="-58149866#0" fromLane="0" toLane="0" via=":721437426_4_0" dir="s" state="="/>
    <connection from="61284122" to="-61284122" fromLane="0" toLane="0" via=":721437426_5_0" dir="t" state="="/>
    <connection from="61734682#0" to="61734682#1" fromLane="1" toLane="1" via=":26153672_0_0" dir="s" state="M"/>
    <connection from="61734682#0" to="61734682#1" fromLane="2" toLane="2" via=":26153672_0_1" dir="s" state="M"/>
    <connection from="61734682#1" to="-38167738#8" fromLane="1" toLane="1" via=":cluster_269964112_269964114_0_0" dir="r" state="M"/>
    <connection from="61734682#1" to="61734682#2" fromLane="1" toLane="1" via=":cluster_269964112_269964114_1_0" dir="s" state="M"/>
    <connection from="61734682#1" to="61734682#2" fromLane="2" toLane="2" via=":cluster_269964112_269964114_1_1" dir="s" state="M"/>
    <connection from="61734682#1" to="38167741#1" fromLane="2" toLane="1" via=":cluster_269964112_269964114_3_0" dir="l" state="m"/>
    <connection from="61734682#1" to="23207363#1" fromLane="2" toLane="2" via=":cluster_269964112_269964114_4_0" dir="t" state="m"/>
    <connection from="61734682#2" to="37593791#0" fromLane="1" toLane="0" via=":440696683_0_0" dir="r" state="M"/>
    <connection from="61734682#2" to="61734682#3" fromLane="1" toLane="1" via=":440696683_1_0" dir="s" state="M"/>
    <connection from="61734682#2" to="61734682#3" fromLane="2" toLane="2" via=":440696683_1_1" dir="s" state="M"/>
    <connection from="61734682#3" to="166445407" fromLane="1" toLane="1" via=":1778997188_0_0" dir="s" state="M"/>
    <connection from="61734682#3" to="166445407" fromLane="2" toLane="2" via=":1778997188_0_1" dir="s" state="M"/>
    <connection from="64797654#0" to="64797654#1" fromLane="0" toLane="0" via=":1713349266_0_0" dir="s" state="M"/>
    <connection from="64797654#0" to="64797654#1" fromLane="1" toLane="1" via=":1713349266_0_1" dir="s" state="M"/>
    <connection from="64797654#1" to="64797654#2" fromLane="0" toLane="0" via=":26193288_0_0" dir="s" state="M"/>
    <connection from="64797654#1" to="64797654#2" fromLane="1" toLane="1" via=":26193288_0_1" dir="s" state="M"/>
    <connection from="64797654#10" to="64797654#11" fromLane="0" toLane="0" via=":36745051_2_0" dir="s" state="M"/>
    <connection from="64797654#10" to="64797654#11" fromLane="1" toLane="1" via=":36745051_2_1" dir="s" state="M"/>
    <connection from="64797654#10" to="-33049407#7" fromLane="1" toLane="1" via=":36745051_4_0" dir="t" state="M"/>
    <connection from="64797654#2" to="33049407#0" fromLane="0" toLane="1" via=":27557127_3_0" dir="s" state="M"/>
    <connection from="64797654#2" to="64797654#3" fromLane="1" toLane="0" via=":27557127_4_0" dir="s" state="M"/>
    <connection from="64797654#2" to="33049438#0" fromLane="1" toLane="2" via=":27557127_5_0" dir="l" state="M"/>
    <connection from="64797654#3" to="33049407#1" fromLane="0" toLane="1" via=":378917495_6_0" dir="s" state="M"/>
    <connection from="64797654#3" to="64797654#4" fromLane="1" toLane="1" via=":378917495_7_0" dir="s" state="M"/>
    <connection from="64797654#3" to="-33049407#0" fromLane="1" toLane="1" via=":378917495_8_0" dir="t" state="m"/>
    <connection from="64797654#4" to="33049407#2" fromLane="0" toLane="1" via=":59824154_6_0" dir="s" state="M"/>
    <connection from="64797654#4" to="64797654#5" fromLane="1" toLane="1" via=":59824154_7_0" dir="s" state="M"/>
    <connection from="64797654#4" to="-33049407#1" fromLane="1" toLane="1" via=":59824154_8_0" dir="t" state="m"/>
    <connection from="64797654#5" to="165574143" fromLane="0" toLane="1" via=":1771199559_12_0" dir="r" state="M"/>
    <connection from="64797654#5" to="33049407#3" fromLane="0" toLane="1" via=":1771199559_13_0" dir="s" state="M"/>
    <connection from="64797654#5" to="64797654#6" fromLane="1" toLane="1" via=":1771199559_14_0" dir="s" state="M"/>
    <connection from="64797654#5" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_15_0" dir="t" state="m"/>
    <connection from="64797654#6" to="33049407#4" fromLane="0" toLane="1" via=":269964113_8_0" dir="s" state="M"/>
    <connection from="64797654#6" to="64797654#7" fromLane="0" toLane="0" via=":269964113_9_0" dir="s" state="M"/>
    <connection from="64797654#6" to="64797654#7" fromLane="1" toLane="1" via=":269964113_9_1" dir="s" state="M"/>
    <connection from="64797654#6" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_11_0" dir="L" state="m"/>
    <connection from="64797654#6" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_12_0" dir="t" state="m"/>
    <connection from="64797654#7" to="33049407#5" fromLane="0" toLane="1" via=":480440288_6_0" dir="s" state="M"/>
    <connection from="64797654#7" to="64797654#8" fromLane="1" toLane="1" via=":480440288_7_0" dir="s" state="M"/>
    <connection from="64797654#7" to="-33049407#4" fromLane="1" toLane="1" via=":480440288_8_0" dir="t" state="m"/>
    <connection from="64797654#8" to="33049407#6" fromLane="0" toLane="1" via=":59824195_6_0" dir="s" state="M"/>
    <connection from="64797654#8" to="64797654#9" fromLane="1" toLane="1" via=":59824195_7_0" dir="s" state="M"/>
    <connection from="64797654#8" to="-33049407#5" fromLane="1" toLane="1" via=":59824195_8_0" dir="t" state="m"/>
    <connection from="64797654#9" to="33049407#7" fromLane="0" toLane="1" via=":266777507_6_0" dir="s" state="M"/>
    <connection from="64797654#9" to="64797654#10" fromLane="1" toLane="1" via=":266777507_7_0" dir="s" state="M"/>
    <connection from="64797654#9" to="-33049407#6" fromLane="1" toLane="1" via=":266777507_8_0" dir="t" state="m"/>
    <connection from="66654719#0" to="71763553" fromLane="0" toLane="0" via=":853135513_6_0" dir="r" state="M"/>
    <connection from="66654719#0" to="66654719#1" fromLane="0" toLane="0" via=":853135513_7_0" dir="s" state="="/>
    <connection from="66654719#0" to="-66654719#0" fromLane="0" toLane="0" via=":853135513_8_0" dir="t" state="="/>
    <connection from="66654719#1" to="-66654719#1" fromLane="0" toLane="0" via=":513585702_0_0" dir="t" state="M"/>
    <connection from="71763552" to="-71763552" fromLane="0" toLane="0" via=":853135516_4_0" dir="t" state="M"/>
    <connection from="71763553" to="71763552" fromLane="0" toLane="0" via=":853135507_2_0" dir="s" state="M"/>
    <connection from="71763553" to="-71763553" fromLane="0" toLane="0" via=":853135507_3_0" dir="t" state="m"/>
    <connection from="7745711#0" to="7745711#1" fromLane="1" toLane="1" via=":62004677_0_0" dir="s" state="M"/>
    <connection from="7745711#1" to="7745711#2" fromLane="1" toLane="1" via=":264778811_0_0" dir="s" state="M"/>
    <connection from="7745711#1" to="-24396404" fromLane="1" toLane="0" via=":264778811_1_0" dir="l" state="M"/>
    <connection from="7745711#2" to="25363135#1" fromLane="1" toLane="1" via=":276419026_2_0" dir="r" state="M"/>
    <connection from="7745711#2" to="-25363135#0" fromLane="1" toLane="1" via=":276419026_3_0" dir="l" state="="/>
    <connection from="7745716#0" to="27059094" fromLane="1" toLane="0" via=":634580664_0_0" dir="r" state="M"/>
    <connection from="7745716#0" to="7745716#1" fromLane="1" toLane="1" via=":634580664_1_0" dir="s" state="M"/>
    <connection from="7745716#1" to="7745716#2" fromLane="1" toLane="1" via=":270703437_0_0" dir="s" state="M"/>
    <connection from="7745716#1" to="-27059110#1" fromLane="1" toLane="0" via=":270703437_1_0" dir="l" state="M"/>
    <connection from="7745716#2" to="7745716#3" fromLane="1" toLane="1" via=":270703391_0_0" dir="s" state="M"/>
    <connection from="7745716#2" to="27059110#0" fromLane="1" toLane="0" via=":270703391_1_0" dir="l" state="M"/>
    <connection from="7745716#3" to="7745716#4" fromLane="1" toLane="1" via=":634580663_0_0" dir="s" state="M"/>
    <connection from="7745716#3" to="-5563258#2" fromLane="1" toLane="0" via=":634580663_1_0" dir="l" state="M"/>
    <connection from="7745716#4" to="-27059094" fromLane="1" toLane="0" via=":296893556_2_0" dir="r" state="M"/>
    <connection from="7745716#4" to="7745716#5" fromLane="1" toLane="1" via=":296893556_3_0" dir="s" state="M"/>
    <connection from="7745716#5" to="26384275#0" fromLane="1" toLane="0" via=":289047648_2_0" dir="r" state="M"/>
    <connection from="7745716#5" to="7745716#6" fromLane="1" toLane="1" via=":289047648_3_0" dir="s" state="M"/>
    <connection from="7782975#0" to="7782975#1" fromLane="1" toLane="1" via=":293696357_0_0" dir="s" state="M"/>
    <connection from="7782975#0" to="-26776014#4" fromLane="1" toLane="0" via=":293696357_1_0" dir="l" state="m"/>
    <connection from="7782975#0" to="-7782975#0" fromLane="1" toLane="1" via=":293696357_2_0" dir="t" state="m"/>
    <connection from="7782975#1" to="7782975#2" fromLane="1" toLane="1" via=":667901709_0_0" dir="s" state="M"/>
    <connection from="7782975#1" to="52572951#0" fromLane="1" toLane="0" via=":667901709_1_0" dir="l" state="m"/>
    <connection from="7782975#1" to="-7782975#1" fromLane="1" toLane="1" via=":667901709_2_0" dir="t" state="m"/>
    <connection from="7782975#2" to="-25068137" fromLane="1" toLane="1" via=":269964106_0_0" dir="r" state="m"/>
    <connection from="7782975#2" to="7782975#3" fromLane="1" toLane="1" via=":269964106_1_0" dir="s" state="m"/>
    <connection from="7782975#2" to="38167738#0" fromLane="1" toLane="1" via=":269964106_2_0" dir="l" state="m"/>
    <connection from="7782975#2" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_3_0" dir="t" state="m"/>
    <connection from="7782975#3" to="7782975#4" fromLane="1" toLane="1" via=":26189950_0_0" dir="s" state="M"/>
    <connection from="7782975#3" to="26562389#0" fromLane="1" toLane="0" via=":26189950_1_0" dir="l" state="m"/>
    <connection from="7782975#3" to="-7782975#3" fromLane="1" toLane="1" via=":26189950_2_0" dir="t" state="m"/>
    <connection from="7782975#4" to="108892340#0" fromLane="1" toLane="1" via=":53251264_0_0" dir="l" state="M"/>
    <connection from="7782975#4" to="-7782975#4" fromLane="1" toLane="1" via=":53251264_1_0" dir="t" state="m"/>
    <connection from="8013387" to="-8013387" fromLane="1" toLane="1" via=":34677738_0_0" dir="t" state="M"/>
    <connection from="8034799#0" to="8034799#1" fromLane="1" toLane="1" via=":1476473564_0_0" dir="s" state="M"/>
    <connection from="8034799#0" to="134220302" fromLane="1" toLane="0" via=":1476473564_1_0" dir="l" state="m"/>
    <connection from="8034799#0" to="-8034799#0" fromLane="1" toLane="1" via=":1476473564_2_0" dir="t" state="m"/>
    <connection from="8034799#1" to="8034799#2" fromLane="1" toLane="1" via=":1476473559_0_0" dir="s" state="M"/>
    <connection from="8034799#1" to="134220300" fromLane="1" toLane="0" via=":1476473559_1_0" dir="l" state="m"/>
    <connection from="8034799#1" to="-8034799#1" fromLane="1" toLane="1" via=":1476473559_2_0" dir="t" state="m"/>
    <connection from="8034799#2" to="8034799#3" fromLane="1" toLane="1" via=":1835408176_0_0" dir="s" state="M"/>
    <connection from="8034799#2" to="25952467" fromLane="1" toLane="0" via=":1835408176_1_0" dir="l" state="m"/>
    <connection from="8034799#2" to="-8034799#2" fromLane="1" toLane="1" via=":1835408176_2_0" dir="t" state="m"/>
    <connection from="8034799#3" to="24038534#0" fromLane="1" toLane="0" via=":34677659_0_0" dir="r" state="M"/>
    <connection from="8034799#3" to="8034799#4" fromLane="1" toLane="1" via=":34677659_1_0" dir="s" state="M"/>
    <connection from="8034799#3" to="-8034799#3" fromLane="1" toLane="1" via=":34677659_2_0" dir="t" state="m"/>
    <connection from="8034799#4" to="8034799#5" fromLane="1" toLane="1" via=":1367507447_0_0" dir="s" state="M"/>
    <connection from="8034799#4" to="122351619" fromLane="1" toLane="0" via=":1367507447_1_0" dir="l" state="m"/>
    <connection from="8034799#4" to="-8034799#4" fromLane="1" toLane="1" via=":1367507447_2_0" dir="t" state="m"/>
    <connection from="8034799#5" to="8034799#6" fromLane="1" toLane="1" via=":467011002_0_0" dir="s" state="M"/>
    <connection from="8034799#5" to="39085064" fromLane="1" toLane="0" via=":467011002_1_0" dir="l" state="m"/>
    <connection from="8034799#5" to="-8034799#5" fromLane="1" toLane="1" via=":467011002_2_0" dir="t" state="m"/>
    <connection from="8034799#6" to="30425847#1" fromLane="1" toLane="1" via=":cluster_26153656_34673725_0_0" dir="r" state="m"/>
    <connection from="8034799#6" to="-25363135#2" fromLane="1" toLane="1" via=":cluster_26153656_34673725_1_0" dir="s" state="m"/>
    <connection from="8034799#6" to="23209601#3" fromLane="1" toLane="2" via=":cluster_26153656_34673725_2_0" dir="l" state="m"/>
    <connection from="8034799#6" to="-8034799#6" fromLane="1" toLane="1" via=":cluster_26153656_34673725_3_0" dir="t" state="m"/>
    <connection from="9363503#0" to="9363503#1" fromLane="1" toLane="1" via=":1356130740_0_0" dir="s" state="M"/>
    <connection from="9363503#0" to="121068765" fromLane="1" toLane="0" via=":1356130740_1_0" dir="l" state="M"/>
    <connection from="9363503#1" to="7745711#1" fromLane="1" toLane="1" via=":62004677_1_0" dir="l" state="="/>

    <connection from=":1192507866_0" to="103268088#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1192507866_1" to="-26384298" fromLane="0" toLane="0" via=":1192507866_4_0" dir="t" state="m"/>
    <connection from=":1192507866_4" to="-26384298" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1192507866_2" to="-26384298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1192507866_3" to="103268088#0" fromLane="0" toLane="0" via=":1192507866_5_0" dir="t" state="m"/>
    <connection from=":1192507866_5" to="103268088#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130726_0" to="-121068765" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130728_0" to="166445412" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1356130728_1" to="121068764" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130728_2" to="121068764" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130728_3" to="166445412" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130728_3" to="166445412" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1356130740_0" to="9363503#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130740_1" to="121068765" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356130740_2" to="9363503#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1356130740_3" to="121068765" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130749_0" to="-121068764" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130757_0" to="121068757" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130757_1" to="-25363135#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130757_2" to="25363135#2" fromLane="0" toLane="1" via=":1356130757_9_0" dir="t" state="m"/>
    <connection from=":1356130757_9" to="25363135#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1356130757_3" to="25363135#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130757_4" to="121068757" fromLane="0" toLane="0" via=":1356130757_10_0" dir="l" state="m"/>
    <connection from=":1356130757_10" to="121068757" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356130757_5" to="-25363135#1" fromLane="0" toLane="1" via=":1356130757_11_0" dir="t" state="m"/>
    <connection from=":1356130757_11" to="-25363135#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1356130757_6" to="-25363135#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1356130757_7" to="25363135#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1356130757_8" to="121068757" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130762_0" to="-121068757" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130767_0" to="121068763" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130769_0" to="29136063#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1356130769_1" to="-121068763" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356130769_2" to="-121068763" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130769_3" to="29136063#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130769_3" to="29136063#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1356135510_0" to="-121069898#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356135514_0" to="206498911#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356135514_1" to="121069900" fromLane="0" toLane="0" via=":1356135514_9_0" dir="l" state="m"/>
    <connection from=":1356135514_9" to="121069900" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356135514_2" to="-206498911#2" fromLane="0" toLane="1" via=":1356135514_10_0" dir="t" state="m"/>
    <connection from=":1356135514_10" to="-206498911#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1356135514_3" to="-206498911#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1356135514_4" to="206498911#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1356135514_5" to="121069900" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356135514_6" to="121069900" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356135514_7" to="-206498911#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356135514_8" to="206498911#3" fromLane="0" toLane="1" via=":1356135514_11_0" dir="t" state="m"/>
    <connection from=":1356135514_11" to="206498911#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1356135515_0" to="103268088#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135515_1" to="121069898#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356135515_2" to="-103268088#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356135515_3" to="-103268088#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356135515_4" to="103268088#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356135515_5" to="121069898#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356135515_6" to="121069898#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356135515_7" to="-103268088#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135515_8" to="103268088#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356135516_0" to="121069898#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135516_1" to="-121069898#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356135516_2" to="-121069898#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135516_3" to="121069898#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1356135516_4" to="-121069900" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1367507446_0" to="-122351619" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1367507447_0" to="8034799#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1367507447_1" to="122351619" fromLane="0" toLane="0" via=":1367507447_9_0" dir="l" state="m"/>
    <connection from=":1367507447_9" to="122351619" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1367507447_2" to="-8034799#4" fromLane="0" toLane="1" via=":1367507447_10_0" dir="t" state="m"/>
    <connection from=":1367507447_10" to="-8034799#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1367507447_3" to="-8034799#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1367507447_4" to="8034799#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1367507447_5" to="122351619" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1367507447_6" to="122351619" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1367507447_7" to="-8034799#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1367507447_8" to="8034799#5" fromLane="0" toLane="1" via=":1367507447_11_0" dir="t" state="m"/>
    <connection from=":1367507447_11" to="8034799#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1424270250_0" to="-38167738#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424270250_1" to="-129013950" fromLane="0" toLane="0" via=":1424270250_9_0" dir="l" state="m"/>
    <connection from=":1424270250_9" to="-129013950" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1424270250_2" to="38167738#1" fromLane="0" toLane="1" via=":1424270250_10_0" dir="t" state="m"/>
    <connection from=":1424270250_10" to="38167738#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1424270250_3" to="38167738#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1424270250_4" to="-38167738#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1424270250_5" to="-129013950" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1424270250_6" to="-129013950" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1424270250_7" to="38167738#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424270250_8" to="-38167738#0" fromLane="0" toLane="1" via=":1424270250_11_0" dir="t" state="m"/>
    <connection from=":1424270250_11" to="-38167738#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1424270251_0" to="26562389#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270251_1" to="-26562389#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1424270251_2" to="129013950" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1424270251_3" to="-26562389#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270251_4" to="26562389#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1424274807_0" to="-38167738#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1424274807_1" to="38167738#7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1424274807_2" to="129014453" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1424274807_3" to="129014453" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1424274807_4" to="-38167738#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424274807_5" to="38167738#7" fromLane="0" toLane="1" via=":1424274807_9_0" dir="t" state="m"/>
    <connection from=":1424274807_9" to="38167738#7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1424274807_6" to="38167738#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424274807_7" to="129014453" fromLane="0" toLane="0" via=":1424274807_10_0" dir="l" state="m"/>
    <connection from=":1424274807_10" to="129014453" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1424274807_8" to="-38167738#6" fromLane="0" toLane="1" via=":1424274807_11_0" dir="t" state="m"/>
    <connection from=":1424274807_11" to="-38167738#6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1424274808_0" to="-129014453" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1476473555_0" to="-134220302" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1476473559_0" to="8034799#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473559_1" to="134220300" fromLane="0" toLane="0" via=":1476473559_9_0" dir="l" state="m"/>
    <connection from=":1476473559_9" to="134220300" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1476473559_2" to="-8034799#1" fromLane="0" toLane="1" via=":1476473559_10_0" dir="t" state="m"/>
    <connection from=":1476473559_10" to="-8034799#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1476473559_3" to="-8034799#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1476473559_4" to="8034799#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1476473559_5" to="134220300" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1476473559_6" to="134220300" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1476473559_7" to="-8034799#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473559_8" to="8034799#2" fromLane="0" toLane="1" via=":1476473559_11_0" dir="t" state="m"/>
    <connection from=":1476473559_11" to="8034799#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1476473561_0" to="-134220300" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1476473564_0" to="8034799#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473564_1" to="134220302" fromLane="0" toLane="0" via=":1476473564_9_0" dir="l" state="m"/>
    <connection from=":1476473564_9" to="134220302" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1476473564_2" to="-8034799#0" fromLane="0" toLane="1" via=":1476473564_10_0" dir="t" state="m"/>
    <connection from=":1476473564_10" to="-8034799#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1476473564_3" to="-8034799#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1476473564_4" to="8034799#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1476473564_5" to="134220302" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1476473564_6" to="134220302" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1476473564_7" to="-8034799#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473564_8" to="8034799#1" fromLane="0" toLane="1" via=":1476473564_11_0" dir="t" state="m"/>
    <connection from=":1476473564_11" to="8034799#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1497216949_0" to="-136492644" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1497216952_0" to="136492644" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1713349266_0" to="64797654#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1713349266_0" to="64797654#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1757034233_0" to="22959383" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1771199559_0" to="-33049407#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_1" to="165574143" fromLane="0" toLane="1" via=":1771199559_16_0" dir="l" state="m"/>
    <connection from=":1771199559_16" to="165574143" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1771199559_2" to="33049407#3" fromLane="0" toLane="1" via=":1771199559_17_0" dir="t" state="m"/>
    <connection from=":1771199559_17" to="33049407#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1771199559_3" to="64797654#6" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1771199559_4" to="33049407#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1771199559_5" to="64797654#6" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":1771199559_6" to="-33049407#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1771199559_7" to="165574143" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1771199559_8" to="165574143" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1771199559_9" to="33049407#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_10" to="64797654#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_11" to="-33049407#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1771199559_12" to="165574143" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1771199559_13" to="33049407#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_14" to="64797654#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_15" to="-33049407#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1835408176_0" to="8034799#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1835408176_1" to="25952467" fromLane="0" toLane="0" via=":1835408176_9_0" dir="l" state="m"/>
    <connection from=":1835408176_9" to="25952467" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1835408176_2" to="-8034799#2" fromLane="0" toLane="1" via=":1835408176_10_0" dir="t" state="m"/>
    <connection from=":1835408176_10" to="-8034799#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1835408176_3" to="-8034799#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1835408176_4" to="8034799#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1835408176_5" to="25952467" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1835408176_6" to="25952467" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1835408176_7" to="-8034799#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1835408176_8" to="8034799#3" fromLane="0" toLane="1" via=":1835408176_11_0" dir="t" state="m"/>
    <connection from=":1835408176_11" to="8034799#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1881108785_0" to="177688397" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1881838954_0" to="23335805#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_0" to="-26384275#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_1" to="26384275#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1894312954_2" to="26384275#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_3" to="-26384275#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":1894312954_4" to="-179093197" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":21613360_0" to="30425847#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":21613360_0" to="30425847#4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":247378375_0" to="25068700" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":247378385_0" to="206498911#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":247378385_1" to="-206498911#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":247378385_2" to="-22959383" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":247378385_3" to="-22959383" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":247378385_4" to="206498911#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247378385_5" to="-206498911#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":247378385_6" to="-206498911#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247378385_7" to="-22959383" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":247378385_8" to="206498911#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":260700116_0" to="24038475#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700116_1" to="-24038475#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_2" to="177688392" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700116_3" to="-177688397" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":260700116_4" to="-177688397" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700116_5" to="24038475#1" fromLane="0" toLane="0" dir="L" state="M"/>
    <connection from=":260700116_6" to="-24038475#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700116_7" to="177688392" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":260700116_8" to="177688392" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700116_9" to="-177688397" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_10" to="24038475#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700116_11" to="-24038475#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":260700116_12" to="-24038475#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700116_13" to="177688392" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":260700116_14" to="-177688397" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700116_15" to="24038475#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":260700545_0" to="26384298" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700545_1" to="24038534#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700545_2" to="-24038534#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":260700545_3" to="-24038534#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700545_4" to="26384298" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700545_5" to="24038534#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":260700545_6" to="24038534#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700545_7" to="-24038534#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700545_8" to="26384298" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":260700546_0" to="206498911#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260700546_1" to="-103268088#1" fromLane="0" toLane="0" via=":260700546_9_0" dir="l" state="m"/>
    <connection from=":260700546_9" to="-103268088#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700546_2" to="-206498911#1" fromLane="0" toLane="1" via=":260700546_10_0" dir="t" state="m"/>
    <connection from=":260700546_10" to="-206498911#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":260700546_3" to="-206498911#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260700546_4" to="206498911#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":260700546_5" to="-103268088#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":260700546_6" to="-103268088#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700546_7" to="-206498911#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260700546_8" to="206498911#2" fromLane="0" toLane="1" via=":260700546_11_0" dir="t" state="m"/>
    <connection from=":260700546_11" to="206498911#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26153672_0" to="61734682#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26153672_0" to="61734682#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26153898_0" to="-206498911#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26154191_0" to="33070760#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26154200_0" to="7745711#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":26154200_1" to="29136063#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26154200_1" to="29136063#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26155586_0" to="4314834#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26155586_1" to="-108892340#1" fromLane="0" toLane="1" via=":26155586_4_0" dir="t" state="m"/>
    <connection from=":26155586_4" to="-108892340#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26155586_2" to="-108892340#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26155586_3" to="4314834#0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":26189946_0" to="7782975#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26189950_0" to="7782975#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26189950_1" to="26562389#0" fromLane="0" toLane="0" via=":26189950_9_0" dir="l" state="m"/>
    <connection from=":26189950_9" to="26562389#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26189950_2" to="-7782975#3" fromLane="0" toLane="1" via=":26189950_10_0" dir="t" state="m"/>
    <connection from=":26189950_10" to="-7782975#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26189950_3" to="-7782975#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":26189950_4" to="7782975#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":26189950_5" to="26562389#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":26189950_6" to="26562389#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":26189950_7" to="-7782975#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26189950_8" to="7782975#4" fromLane="0" toLane="1" via=":26189950_11_0" dir="t" state="m"/>
    <connection from=":26189950_11" to="7782975#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26193288_0" to="64797654#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26193288_0" to="64797654#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":26193288_2" to="64797654#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26193288_2" to="64797654#2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":264778809_0" to="-33070760#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":264778809_1" to="24396404" fromLane="0" toLane="0" via=":264778809_9_0" dir="l" state="m"/>
    <connection from=":264778809_9" to="24396404" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":264778809_2" to="33070760#3" fromLane="0" toLane="1" via=":264778809_10_0" dir="t" state="m"/>
    <connection from=":264778809_10" to="33070760#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":264778809_3" to="33070760#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":264778809_4" to="-33070760#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":264778809_5" to="24396404" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":264778809_6" to="24396404" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":264778809_7" to="33070760#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":264778809_8" to="-33070760#2" fromLane="0" toLane="1" via=":264778809_11_0" dir="t" state="m"/>
    <connection from=":264778809_11" to="-33070760#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":264778811_0" to="7745711#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":264778811_1" to="-24396404" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":264778811_2" to="7745711#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":264778811_3" to="-24396404" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":266777507_0" to="-33049407#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_1" to="33049407#7" fromLane="0" toLane="1" via=":266777507_9_0" dir="t" state="m"/>
    <connection from=":266777507_9" to="33049407#7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":266777507_2" to="64797654#10" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":266777507_3" to="33049407#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_4" to="64797654#10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_5" to="-33049407#6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":266777507_6" to="33049407#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_7" to="64797654#10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_8" to="-33049407#6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":269964106_0" to="-25068137" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964106_1" to="7782975#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_2" to="38167738#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964106_3" to="-7782975#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":269964106_4" to="-7782975#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964106_5" to="-25068137" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_6" to="7782975#3" fromLane="0" toLane="1" via=":269964106_16_0" dir="l" state="m"/>
    <connection from=":269964106_16" to="7782975#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964106_7" to="38167738#0" fromLane="0" toLane="1" via=":269964106_17_0" dir="t" state="m"/>
    <connection from=":269964106_17" to="38167738#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":269964106_8" to="38167738#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964106_9" to="-7782975#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_10" to="-25068137" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964106_11" to="7782975#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":269964106_12" to="7782975#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964106_13" to="38167738#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_14" to="-7782975#2" fromLane="0" toLane="1" via=":269964106_18_0" dir="l" state="m"/>
    <connection from=":269964106_18" to="-7782975#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964106_15" to="-25068137" fromLane="0" toLane="1" via=":269964106_19_0" dir="t" state="m"/>
    <connection from=":269964106_19" to="-25068137" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":269964108_0" to="25068137" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":269964113_0" to="-38167741#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964113_1" to="-33049407#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_2" to="33049407#4" fromLane="0" toLane="1" via=":269964113_17_0" dir="t" state="m"/>
    <connection from=":269964113_17" to="33049407#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":269964113_3" to="64797654#7" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":269964113_4" to="33049407#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_5" to="64797654#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_6" to="-38167741#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964113_7" to="-33049407#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":269964113_8" to="33049407#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_9" to="64797654#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_9" to="64797654#7" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_11" to="-38167741#5" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":269964113_12" to="-33049407#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":269964113_13" to="-33049407#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964113_14" to="33049407#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964113_15" to="64797654#7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964113_16" to="-38167741#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":270703391_0" to="7745716#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270703391_1" to="27059110#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":270703391_2" to="7745716#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":270703391_3" to="27059110#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":270703437_0" to="7745716#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270703437_1" to="-27059110#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":270703437_2" to="7745716#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":270703437_3" to="-27059110#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":271359580_0" to="30425847#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":271359580_1" to="-24038534#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":271359580_2" to="-24038534#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":271359580_3" to="30425847#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":271359580_3" to="30425847#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":27557122_0" to="-5229164#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":27557127_0" to="33049438#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":27557127_1" to="33049407#0" fromLane="0" toLane="1" via=":27557127_6_0" dir="t" state="m"/>
    <connection from=":27557127_6" to="33049407#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":27557127_2" to="64797654#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":27557127_3" to="33049407#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":27557127_4" to="64797654#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27557127_5" to="33049438#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":276419026_0" to="-25363135#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":276419026_1" to="25363135#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":276419026_2" to="25363135#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":276419026_3" to="-25363135#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":276419026_4" to="25363135#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":276419026_5" to="-25363135#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":277310879_0" to="24038475#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":277310879_1" to="-24038475#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":277310879_2" to="25446022" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277310879_3" to="25446022" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":277310879_4" to="24038475#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310879_5" to="-24038475#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277310879_6" to="-24038475#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310879_7" to="25446022" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":277310879_8" to="24038475#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277310886_0" to="-25446022" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697623_0" to="25485133#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697623_1" to="50005239#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":277697623_2" to="-25485133#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697623_3" to="-25485133#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":277697623_4" to="25485133#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":277697623_5" to="50005239#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697623_6" to="50005239#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":277697623_7" to="-25485133#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697623_8" to="25485133#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697625_0" to="25485133#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697625_1" to="-25485133#0" fromLane="0" toLane="0" via=":277697625_5_0" dir="t" state="m"/>
    <connection from=":277697625_5" to="-25485133#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697625_2" to="49042724" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697625_3" to="-25485133#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697625_4" to="25485133#1" fromLane="0" toLane="0" via=":277697625_6_0" dir="t" state="m"/>
    <connection from=":277697625_6" to="25485133#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697630_0" to="-49047248" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697630_1" to="-25485133#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697630_2" to="25485133#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697630_3" to="25485133#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697630_4" to="-25485133#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697633_0" to="5088373#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":277697633_1" to="-5088373#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":277697633_2" to="-50005239#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":277697633_3" to="-50005239#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":277697633_4" to="5088373#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":277697633_5" to="-5088373#1" fromLane="0" toLane="1" via=":277697633_9_0" dir="t" state="m"/>
    <connection from=":277697633_9" to="-5088373#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":277697633_6" to="-5088373#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":277697633_7" to="-50005239#2" fromLane="0" toLane="0" via=":277697633_10_0" dir="l" state="m"/>
    <connection from=":277697633_10" to="-50005239#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":277697633_8" to="5088373#2" fromLane="0" toLane="1" via=":277697633_11_0" dir="t" state="m"/>
    <connection from=":277697633_11" to="5088373#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":278878848_0" to="-5724308#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":278878848_1" to="-24038475#2" fromLane="0" toLane="0" via=":278878848_9_0" dir="l" state="m"/>
    <connection from=":278878848_9" to="-24038475#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":278878848_2" to="5724308#1" fromLane="0" toLane="1" via=":278878848_10_0" dir="t" state="m"/>
    <connection from=":278878848_10" to="5724308#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":278878848_3" to="5724308#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":278878848_4" to="-5724308#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":278878848_5" to="-24038475#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":278878848_6" to="-24038475#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":278878848_7" to="5724308#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":278878848_8" to="-5724308#0" fromLane="0" toLane="1" via=":278878848_11_0" dir="t" state="m"/>
    <connection from=":278878848_11" to="-5724308#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":28142772_0" to="166445406" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":28142772_1" to="5237595" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":28142772_2" to="5237595" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":28142772_3" to="166445406" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":28142772_3" to="166445406" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":289047459_0" to="23209601#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":289047459_1" to="26384237#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":289047459_2" to="26384237#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047459_3" to="23209601#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":289047459_3" to="23209601#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":289047549_0" to="-26384237#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047549_1" to="26384237#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":289047549_2" to="-26384237#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":289047549_3" to="-26384237#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047549_4" to="-26384237#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047549_5" to="26384237#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":289047549_6" to="26384237#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047549_7" to="-26384237#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":289047549_8" to="-26384237#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":289047648_0" to="7745716#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":289047648_1" to="26384275#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":289047648_2" to="26384275#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047648_3" to="7745716#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":289047670_0" to="-26384275#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185143_0" to="-38167738#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185143_1" to="-26562389#5" fromLane="0" toLane="0" via=":291185143_9_0" dir="l" state="m"/>
    <connection from=":291185143_9" to="-26562389#5" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185143_2" to="38167738#5" fromLane="0" toLane="1" via=":291185143_10_0" dir="t" state="m"/>
    <connection from=":291185143_10" to="38167738#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":291185143_3" to="38167738#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":291185143_4" to="-38167738#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":291185143_5" to="-26562389#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185143_6" to="-26562389#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185143_7" to="38167738#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185143_8" to="-38167738#4" fromLane="0" toLane="1" via=":291185143_11_0" dir="t" state="m"/>
    <connection from=":291185143_11" to="-38167738#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":291185148_0" to="-26562391#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185192_0" to="-26562389#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185192_1" to="26562389#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185192_2" to="26562396" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185192_3" to="26562396" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185192_4" to="-26562389#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185192_5" to="26562389#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185192_6" to="26562389#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185192_7" to="26562396" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185192_8" to="-26562389#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185194_0" to="-26562391#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185194_1" to="-26562396" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185194_2" to="26562391#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185194_3" to="26562391#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185194_4" to="-26562391#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185194_5" to="-26562396" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185194_6" to="-26562396" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185194_7" to="26562391#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185194_8" to="-26562391#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185195_0" to="26562389#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185195_1" to="26562391#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185195_2" to="-26562389#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185195_3" to="-26562389#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185195_4" to="26562389#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185195_5" to="26562391#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185195_6" to="26562391#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185195_7" to="-26562389#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185195_8" to="26562389#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185409_0" to="-26562389#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185409_1" to="26562404#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185409_2" to="26562389#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185409_3" to="26562389#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185409_4" to="-26562389#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185409_5" to="26562404#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185409_6" to="26562404#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185409_7" to="26562389#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185409_8" to="-26562389#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185412_0" to="-38167738#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185412_1" to="-26562404#2" fromLane="0" toLane="0" via=":291185412_9_0" dir="l" state="m"/>
    <connection from=":291185412_9" to="-26562404#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185412_2" to="38167738#8" fromLane="0" toLane="1" via=":291185412_10_0" dir="t" state="m"/>
    <connection from=":291185412_10" to="38167738#8" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":291185412_3" to="38167738#8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":291185412_4" to="-38167738#7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":291185412_5" to="-26562404#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":291185412_6" to="-26562404#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185412_7" to="38167738#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185412_8" to="-38167738#7" fromLane="0" toLane="1" via=":291185412_11_0" dir="t" state="m"/>
    <connection from=":291185412_11" to="-38167738#7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":293667015_0" to="26773163" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293667015_1" to="23207363#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293667015_1" to="23207363#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":293695864_0" to="-38167738#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":293695864_1" to="38167738#6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":293695864_2" to="26775981#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293695864_3" to="26775981#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293695864_4" to="-38167738#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293695864_5" to="38167738#6" fromLane="0" toLane="1" via=":293695864_9_0" dir="t" state="m"/>
    <connection from=":293695864_9" to="38167738#6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":293695864_6" to="38167738#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293695864_7" to="26775981#0" fromLane="0" toLane="0" via=":293695864_10_0" dir="l" state="m"/>
    <connection from=":293695864_10" to="26775981#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293695864_8" to="-38167738#5" fromLane="0" toLane="1" via=":293695864_11_0" dir="t" state="m"/>
    <connection from=":293695864_11" to="-38167738#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":293695883_0" to="31281702#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293695883_1" to="-31281702#0" fromLane="0" toLane="0" via=":293695883_5_0" dir="t" state="m"/>
    <connection from=":293695883_5" to="-31281702#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293695883_2" to="-31281702#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293695883_3" to="31281702#1" fromLane="0" toLane="0" via=":293695883_6_0" dir="t" state="m"/>
    <connection from=":293695883_6" to="31281702#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293695883_4" to="-26775981#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696006_0" to="26775984" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696006_1" to="-26775981#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696006_2" to="26775981#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696006_3" to="26775981#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696006_4" to="26775984" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696006_5" to="-26775981#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696006_6" to="-26775981#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696006_7" to="26775981#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696006_8" to="26775984" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696007_0" to="-26775984" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696007_1" to="49844607" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696234_0" to="26776014#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696234_1" to="-26775981#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696234_2" to="26775981#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696234_3" to="26775981#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696234_4" to="26776014#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696234_5" to="-26775981#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696234_6" to="-26775981#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696234_7" to="26775981#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696234_8" to="26776014#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696352_0" to="36943296#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696352_1" to="-26776014#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696352_2" to="26776014#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696352_3" to="26776014#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696352_4" to="36943296#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696352_5" to="-26776014#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696352_6" to="-26776014#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696352_7" to="26776014#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696352_8" to="36943296#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696354_0" to="26776014#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696354_1" to="-26776014#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696354_2" to="-31288488" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696354_3" to="-31288488" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696354_4" to="26776014#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696354_5" to="-26776014#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696354_6" to="-26776014#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696354_7" to="-31288488" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696354_8" to="26776014#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696356_0" to="26776014#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696356_1" to="-26776014#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696356_2" to="52572950#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696356_3" to="-26776014#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696356_4" to="26776014#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696357_0" to="7782975#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696357_1" to="-26776014#4" fromLane="0" toLane="0" via=":293696357_9_0" dir="l" state="m"/>
    <connection from=":293696357_9" to="-26776014#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696357_2" to="-7782975#0" fromLane="0" toLane="1" via=":293696357_10_0" dir="t" state="m"/>
    <connection from=":293696357_10" to="-7782975#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":293696357_3" to="-7782975#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":293696357_4" to="7782975#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":293696357_5" to="-26776014#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696357_6" to="-26776014#4" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696357_7" to="-7782975#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696357_8" to="7782975#1" fromLane="0" toLane="1" via=":293696357_11_0" dir="t" state="m"/>
    <connection from=":293696357_11" to="7782975#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":293696530_0" to="-38167738#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":293696530_1" to="38167738#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":293696530_2" to="26776026#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696530_3" to="26776026#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696530_4" to="-38167738#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696530_5" to="38167738#3" fromLane="0" toLane="1" via=":293696530_9_0" dir="t" state="m"/>
    <connection from=":293696530_9" to="38167738#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":293696530_6" to="38167738#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696530_7" to="26776026#0" fromLane="0" toLane="0" via=":293696530_10_0" dir="l" state="m"/>
    <connection from=":293696530_10" to="26776026#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696530_8" to="-38167738#2" fromLane="0" toLane="1" via=":293696530_11_0" dir="t" state="m"/>
    <connection from=":293696530_11" to="-38167738#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":293696556_0" to="-36943289#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696556_1" to="-26776026#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696558_0" to="-26776026#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696558_1" to="26776032" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696558_2" to="26776026#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696558_3" to="26776026#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696558_4" to="-26776026#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696558_5" to="26776032" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696558_6" to="26776032" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696558_7" to="26776026#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696558_8" to="-26776026#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":293696602_0" to="-26776032" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":296893556_0" to="7745716#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":296893556_1" to="-27059094" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":296893556_2" to="-27059094" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":296893556_3" to="7745716#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":296924344_0" to="4314834#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":296924344_1" to="-25952467" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":296924344_2" to="-25952467" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":296924344_3" to="4314834#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":296924344_3" to="4314834#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":307961022_0" to="37415994" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":307961027_0" to="-37593791#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":339975562_0" to="30738461" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":34673586_0" to="23209601#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34673586_0" to="23209601#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":34677652_0" to="206498911#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677652_1" to="8034799#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677652_2" to="-4304448#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677652_3" to="-4304448#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677652_4" to="206498911#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677652_5" to="8034799#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677652_6" to="8034799#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677652_7" to="-4304448#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677652_8" to="206498911#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677659_0" to="24038534#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":34677659_1" to="8034799#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677659_2" to="-8034799#3" fromLane="0" toLane="1" via=":34677659_9_0" dir="t" state="m"/>
    <connection from=":34677659_9" to="-8034799#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677659_3" to="-8034799#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677659_4" to="24038534#0" fromLane="0" toLane="0" via=":34677659_10_0" dir="l" state="m"/>
    <connection from=":34677659_10" to="24038534#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":34677659_5" to="8034799#4" fromLane="0" toLane="1" via=":34677659_11_0" dir="t" state="m"/>
    <connection from=":34677659_11" to="8034799#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677659_6" to="8034799#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677659_7" to="-8034799#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677659_8" to="24038534#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":34677711_0" to="5088373#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677711_1" to="-33070760#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677711_2" to="24038475#0" fromLane="0" toLane="0" via=":34677711_16_0" dir="l" state="m"/>
    <connection from=":34677711_16" to="24038475#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":34677711_3" to="33070760#1" fromLane="0" toLane="1" via=":34677711_17_0" dir="t" state="m"/>
    <connection from=":34677711_17" to="33070760#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677711_4" to="33070760#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677711_5" to="5088373#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677711_6" to="-33070760#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677711_7" to="24038475#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":34677711_8" to="24038475#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":34677711_9" to="33070760#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677711_10" to="5088373#0" fromLane="0" toLane="1" via=":34677711_18_0" dir="l" state="m"/>
    <connection from=":34677711_18" to="5088373#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677711_11" to="-33070760#0" fromLane="0" toLane="1" via=":34677711_19_0" dir="t" state="m"/>
    <connection from=":34677711_19" to="-33070760#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677711_12" to="-33070760#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677711_13" to="24038475#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_14" to="33070760#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677711_15" to="5088373#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677731_0" to="5088373#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677731_1" to="8013387" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677731_2" to="-5088373#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677731_3" to="5563258#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":34677731_4" to="5563258#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":34677731_5" to="5088373#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677731_6" to="8013387" fromLane="0" toLane="1" via=":34677731_16_0" dir="l" state="m"/>
    <connection from=":34677731_16" to="8013387" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677731_7" to="-5088373#0" fromLane="0" toLane="1" via=":34677731_17_0" dir="t" state="m"/>
    <connection from=":34677731_17" to="-5088373#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677731_8" to="-5088373#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677731_9" to="5563258#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_10" to="5088373#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677731_11" to="8013387" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677731_12" to="8013387" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677731_13" to="-5088373#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677731_14" to="5563258#0" fromLane="0" toLane="0" via=":34677731_18_0" dir="l" state="m"/>
    <connection from=":34677731_18" to="5563258#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":34677731_15" to="5088373#1" fromLane="0" toLane="1" via=":34677731_19_0" dir="t" state="m"/>
    <connection from=":34677731_19" to="5088373#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34677738_0" to="-8013387" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":348042902_0" to="31281702#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":348042902_1" to="31288488" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":34814866_0" to="-165574143" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_1" to="-5229164#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_2" to="159243113" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_3" to="5229164#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34814866_4" to="5229164#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_5" to="-165574143" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_6" to="-5229164#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_7" to="159243113" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34814866_8" to="159243113" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_9" to="5229164#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_10" to="-165574143" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_11" to="-5229164#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34814866_12" to="-5229164#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_13" to="159243113" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_14" to="5229164#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_15" to="-165574143" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":34814874_0" to="5229164#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":35510535_0" to="-5088373#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":35651461_0" to="7745716#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":35651461_1" to="-33070760#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":35651461_2" to="25363135#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":35651461_3" to="25363135#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":35651461_4" to="7745716#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":35651461_5" to="-33070760#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":363611097_0" to="179093197" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":36745051_0" to="64797654#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36745051_1" to="-33049407#7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":36745051_2" to="64797654#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36745051_2" to="64797654#11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":36745051_4" to="-33049407#7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":36854115_0" to="-38167741#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854115_1" to="5237597" fromLane="0" toLane="0" via=":36854115_9_0" dir="l" state="m"/>
    <connection from=":36854115_9" to="5237597" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":36854115_2" to="38167741#2" fromLane="0" toLane="1" via=":36854115_10_0" dir="t" state="m"/>
    <connection from=":36854115_10" to="38167741#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":36854115_3" to="38167741#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":36854115_4" to="-38167741#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36854115_5" to="5237597" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":36854115_6" to="5237597" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":36854115_7" to="38167741#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854115_8" to="-38167741#1" fromLane="0" toLane="1" via=":36854115_11_0" dir="t" state="m"/>
    <connection from=":36854115_11" to="-38167741#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":36854116_0" to="-38167741#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854116_1" to="-5237595" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36854116_2" to="38167741#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":36854116_3" to="38167741#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":36854116_4" to="-38167741#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36854116_5" to="-5237595" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":36854116_6" to="-5237595" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":36854116_7" to="38167741#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854116_8" to="-38167741#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":36854120_0" to="-5237597" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":36854120_1" to="47328513" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":378917495_0" to="-33049407#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_1" to="33049407#1" fromLane="0" toLane="1" via=":378917495_9_0" dir="t" state="m"/>
    <connection from=":378917495_9" to="33049407#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":378917495_2" to="64797654#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":378917495_3" to="33049407#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_4" to="64797654#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378917495_5" to="-33049407#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":378917495_6" to="33049407#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_7" to="64797654#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_8" to="-33049407#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":381910193_0" to="-31281702#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587898_0" to="26776014#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587898_1" to="36943288#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587898_2" to="-26776014#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587898_3" to="-26776014#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587898_4" to="26776014#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587898_5" to="36943288#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587898_6" to="36943288#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587898_7" to="-26776014#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587898_8" to="26776014#4" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587899_0" to="-36943301" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587899_1" to="-26775981#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587899_2" to="26775981#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587899_3" to="26775981#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587899_4" to="-36943301" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587899_5" to="-26775981#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587899_6" to="-26775981#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587899_7" to="26775981#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587899_8" to="-36943301" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587900_0" to="-36943292#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587900_1" to="36943292#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587900_2" to="-36943288#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587900_3" to="-36943288#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587900_4" to="-36943292#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587900_5" to="36943292#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587900_6" to="36943292#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587900_7" to="-36943288#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587900_8" to="-36943292#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587901_0" to="-38306209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587901_1" to="36943289#0" fromLane="0" toLane="0" via=":429587901_4_0" dir="t" state="m"/>
    <connection from=":429587901_4" to="36943289#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587901_2" to="36943289#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587901_3" to="-38306209" fromLane="0" toLane="0" via=":429587901_5_0" dir="t" state="m"/>
    <connection from=":429587901_5" to="-38306209" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587902_0" to="-36943289#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587902_1" to="36943289#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587902_2" to="37601917" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587902_3" to="37601917" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587902_4" to="-36943289#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587902_5" to="36943289#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587902_6" to="36943289#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587902_7" to="37601917" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587902_8" to="-36943289#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587903_0" to="37399606" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587903_1" to="36943289#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587903_2" to="-36943289#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587903_3" to="-36943289#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587903_4" to="37399606" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587903_5" to="36943289#3" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587903_6" to="36943289#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587903_7" to="-36943289#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587903_8" to="37399606" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587906_0" to="38306209" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587906_1" to="-36943290" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587906_2" to="-36943290" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587906_3" to="38306209" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587907_0" to="36943292#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587908_0" to="36943290" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587908_1" to="-36943292#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587921_0" to="-36943296#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587921_1" to="-37601917" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":429587940_0" to="36943301" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":43242031_0" to="-33070760#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242031_1" to="5724308#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":43242031_2" to="33070760#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":43242031_3" to="33070760#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242031_4" to="-33070760#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":43242031_5" to="5724308#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":43242031_6" to="5724308#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242031_7" to="33070760#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242031_8" to="-33070760#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":43242035_0" to="29136063#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242035_1" to="-5724308#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":43242035_2" to="-5724308#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242035_3" to="29136063#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242035_3" to="29136063#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":43242043_0" to="33049438#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242043_1" to="5724307" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":43242043_2" to="5724307" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242043_3" to="33049438#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242043_3" to="33049438#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":436828486_0" to="37399605" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":436828486_1" to="36943289#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828486_2" to="-36943289#1" fromLane="0" toLane="0" via=":436828486_9_0" dir="t" state="m"/>
    <connection from=":436828486_9" to="-36943289#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":436828486_3" to="-36943289#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828486_4" to="37399605" fromLane="0" toLane="0" via=":436828486_10_0" dir="l" state="m"/>
    <connection from=":436828486_10" to="37399605" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":436828486_5" to="36943289#2" fromLane="0" toLane="0" via=":436828486_11_0" dir="t" state="m"/>
    <connection from=":436828486_11" to="36943289#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":436828486_6" to="36943289#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":436828486_7" to="-36943289#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":436828486_8" to="37399605" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":436828502_0" to="-38167738#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":436828502_1" to="38167738#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":436828502_2" to="37399604#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":436828502_3" to="37399604#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":436828502_4" to="-38167738#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":436828502_5" to="38167738#2" fromLane="0" toLane="1" via=":436828502_9_0" dir="t" state="m"/>
    <connection from=":436828502_9" to="38167738#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":436828502_6" to="38167738#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":436828502_7" to="37399604#0" fromLane="0" toLane="0" via=":436828502_10_0" dir="l" state="m"/>
    <connection from=":436828502_10" to="37399604#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":436828502_8" to="-38167738#1" fromLane="0" toLane="1" via=":436828502_11_0" dir="t" state="m"/>
    <connection from=":436828502_11" to="-38167738#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":436828505_0" to="-37399604#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828505_1" to="-37399606" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":436828505_2" to="37399604#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":436828505_3" to="37399604#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":436828505_4" to="-37399604#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":436828505_5" to="-37399606" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":436828505_6" to="-37399606" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":436828505_7" to="37399604#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828505_8" to="-37399604#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":436828507_0" to="-37399604#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":436828507_1" to="-37399605" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":436828507_2" to="-37399604#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":436828507_3" to="-37399605" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":437327480_0" to="-37415994" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":437327480_1" to="-37399604#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437327480_2" to="37399604#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":437327480_3" to="37399604#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437327480_4" to="-37415994" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":437327480_5" to="-37399604#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":437327480_6" to="-37399604#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":437327480_7" to="37399604#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":437327480_8" to="-37415994" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":440696681_0" to="-38227185" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":440696682_0" to="-38167738#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":440696682_1" to="38167738#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":440696682_2" to="37593790#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":440696682_3" to="37593790#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":440696682_4" to="-38167738#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696682_5" to="38167738#4" fromLane="0" toLane="1" via=":440696682_9_0" dir="t" state="m"/>
    <connection from=":440696682_9" to="38167738#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":440696682_6" to="38167738#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696682_7" to="37593790#0" fromLane="0" toLane="0" via=":440696682_10_0" dir="l" state="m"/>
    <connection from=":440696682_10" to="37593790#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":440696682_8" to="-38167738#3" fromLane="0" toLane="1" via=":440696682_11_0" dir="t" state="m"/>
    <connection from=":440696682_11" to="-38167738#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":440696683_0" to="37593791#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":440696683_1" to="61734682#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696683_1" to="61734682#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":440696683_3" to="61734682#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":440696683_4" to="37593791#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":440765481_0" to="26562389#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440765481_1" to="37601918" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":440765481_2" to="-26562389#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":440765481_3" to="-26562389#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":440765481_4" to="26562389#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":440765481_5" to="37601918" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":440765481_6" to="37601918" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":440765481_7" to="-26562389#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440765481_8" to="26562389#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":440765482_0" to="-37601918" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839521_0" to="37593791#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839521_1" to="-37752126#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839521_2" to="-37593791#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839521_3" to="37593791#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839521_4" to="-37752126#1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":442839521_5" to="-37593791#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839521_6" to="-37752126#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839521_7" to="-37593791#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839521_8" to="37593791#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839527_0" to="-26562404#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839527_1" to="-37752125#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839527_2" to="26562404#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839527_3" to="26562404#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839527_4" to="-26562404#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839527_5" to="-37752125#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839527_6" to="-37752125#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839527_7" to="26562404#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839527_8" to="-26562404#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839529_0" to="-26562404#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839529_1" to="37752125#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839529_2" to="26562404#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839529_3" to="26562404#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839529_4" to="-26562404#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839529_5" to="37752125#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839529_6" to="37752125#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839529_7" to="26562404#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839529_8" to="-26562404#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839558_0" to="37752125#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839558_1" to="-37752125#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839558_2" to="-37752126#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839558_3" to="37752126#1" fromLane="0" toLane="0" via=":442839558_8_0" dir="t" state="m"/>
    <connection from=":442839558_8" to="37752126#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839558_4" to="37752126#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839558_5" to="-37752126#0" fromLane="0" toLane="0" via=":442839558_9_0" dir="t" state="m"/>
    <connection from=":442839558_9" to="-37752126#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839558_6" to="-37752125#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839558_7" to="37752125#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":442839576_0" to="37752126#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":445067630_0" to="58149866#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":445100348_0" to="-25068700" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":450519041_0" to="-37593790#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":450519041_1" to="38227185" fromLane="0" toLane="0" via=":450519041_4_0" dir="t" state="m"/>
    <connection from=":450519041_4" to="38227185" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":450519041_2" to="38227185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":450519041_3" to="-37593790#1" fromLane="0" toLane="0" via=":450519041_5_0" dir="t" state="m"/>
    <connection from=":450519041_5" to="-37593790#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011002_0" to="8034799#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":467011002_1" to="39085064" fromLane="0" toLane="0" via=":467011002_9_0" dir="l" state="m"/>
    <connection from=":467011002_9" to="39085064" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":467011002_2" to="-8034799#5" fromLane="0" toLane="1" via=":467011002_10_0" dir="t" state="m"/>
    <connection from=":467011002_10" to="-8034799#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":467011002_3" to="-8034799#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":467011002_4" to="8034799#6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":467011002_5" to="39085064" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011002_6" to="39085064" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":467011002_7" to="-8034799#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":467011002_8" to="8034799#6" fromLane="0" toLane="1" via=":467011002_11_0" dir="t" state="m"/>
    <connection from=":467011002_11" to="8034799#6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":467011004_0" to="4314834#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":467011004_1" to="-39085064" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467011004_2" to="-39085064" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":467011004_3" to="4314834#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":467011004_3" to="4314834#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":467106195_0" to="27059110#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467106195_1" to="-27059110#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467106195_2" to="-27059110#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467106195_3" to="27059110#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":467106195_4" to="-25363167" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":480440288_0" to="-33049407#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_1" to="33049407#5" fromLane="0" toLane="1" via=":480440288_9_0" dir="t" state="m"/>
    <connection from=":480440288_9" to="33049407#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":480440288_2" to="64797654#8" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":480440288_3" to="33049407#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_4" to="64797654#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_5" to="-33049407#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":480440288_6" to="33049407#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_7" to="64797654#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_8" to="-33049407#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":48999923_0" to="23335805#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":48999923_1" to="61284120" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":513585702_0" to="-66654719#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":53251264_0" to="108892340#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53251264_1" to="-7782975#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":53251264_2" to="-7782975#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":53251264_3" to="108892340#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":560140373_0" to="44068783" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":560140373_1" to="30425847#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":560140373_1" to="30425847#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":560140373_3" to="30425847#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":560140373_4" to="44068783" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":560140375_0" to="-44068783" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":564631546_0" to="108892340#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":564631546_1" to="44419041" fromLane="0" toLane="0" via=":564631546_9_0" dir="l" state="m"/>
    <connection from=":564631546_9" to="44419041" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":564631546_2" to="-108892340#0" fromLane="0" toLane="1" via=":564631546_10_0" dir="t" state="m"/>
    <connection from=":564631546_10" to="-108892340#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":564631546_3" to="-108892340#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":564631546_4" to="108892340#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":564631546_5" to="44419041" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":564631546_6" to="44419041" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":564631546_7" to="-108892340#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":564631546_8" to="108892340#1" fromLane="0" toLane="1" via=":564631546_11_0" dir="t" state="m"/>
    <connection from=":564631546_11" to="108892340#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":564631547_0" to="-44419041" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":59824154_0" to="-33049407#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_1" to="33049407#2" fromLane="0" toLane="1" via=":59824154_9_0" dir="t" state="m"/>
    <connection from=":59824154_9" to="33049407#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":59824154_2" to="64797654#5" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":59824154_3" to="33049407#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_4" to="64797654#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_5" to="-33049407#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":59824154_6" to="33049407#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_7" to="64797654#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_8" to="-33049407#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":59824195_0" to="-33049407#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_1" to="33049407#6" fromLane="0" toLane="1" via=":59824195_9_0" dir="t" state="m"/>
    <connection from=":59824195_9" to="33049407#6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":59824195_2" to="64797654#9" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":59824195_3" to="33049407#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_4" to="64797654#9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_5" to="-33049407#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":59824195_6" to="33049407#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_7" to="64797654#9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_8" to="-33049407#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":602783338_0" to="-47328513" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":62004677_0" to="7745711#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":62004677_1" to="7745711#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":622336943_0" to="49042723#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336943_1" to="-49042724" fromLane="0" toLane="0" via=":622336943_4_0" dir="t" state="m"/>
    <connection from=":622336943_4" to="-49042724" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336943_2" to="-49042724" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336943_3" to="49042723#0" fromLane="0" toLane="0" via=":622336943_5_0" dir="t" state="m"/>
    <connection from=":622336943_5" to="49042723#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336955_0" to="-49042723#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336955_1" to="-49042728" fromLane="0" toLane="0" via=":622336955_9_0" dir="l" state="m"/>
    <connection from=":622336955_9" to="-49042728" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":622336955_2" to="49042723#1" fromLane="0" toLane="0" via=":622336955_10_0" dir="t" state="m"/>
    <connection from=":622336955_10" to="49042723#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336955_3" to="49042723#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622336955_4" to="-49042723#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":622336955_5" to="-49042728" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336955_6" to="-49042728" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622336955_7" to="49042723#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336955_8" to="-49042723#0" fromLane="0" toLane="0" via=":622336955_11_0" dir="t" state="m"/>
    <connection from=":622336955_11" to="-49042723#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336960_0" to="50005239#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336960_1" to="-50005239#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336960_2" to="-50005239#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336960_3" to="50005239#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336960_4" to="-49042723#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336968_0" to="50005239#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336968_1" to="-50005239#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336968_2" to="-50005239#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336968_3" to="50005239#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336968_4" to="49042726#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336972_0" to="49042726#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336972_1" to="49042727" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":622336972_2" to="-49042726#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336972_3" to="-49042726#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622336972_4" to="49042726#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":622336972_5" to="49042727" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336972_6" to="49042727" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622336972_7" to="-49042726#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336972_8" to="49042726#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336980_0" to="49042726#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622336980_1" to="-49042726#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":622336980_2" to="49042728" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336980_3" to="49042726#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336980_4" to="-49042726#1" fromLane="0" toLane="0" via=":622336980_9_0" dir="t" state="m"/>
    <connection from=":622336980_9" to="-49042726#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336980_5" to="49042728" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622336980_6" to="-49042726#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336980_7" to="49042728" fromLane="0" toLane="0" via=":622336980_10_0" dir="l" state="m"/>
    <connection from=":622336980_10" to="49042728" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":622336980_8" to="49042726#2" fromLane="0" toLane="0" via=":622336980_11_0" dir="t" state="m"/>
    <connection from=":622336980_11" to="49042726#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336990_0" to="5088373#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":622336990_1" to="-5088373#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":622336990_2" to="-49042726#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336990_3" to="-49042726#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622336990_4" to="5088373#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336990_5" to="-5088373#3" fromLane="0" toLane="1" via=":622336990_9_0" dir="t" state="m"/>
    <connection from=":622336990_9" to="-5088373#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":622336990_6" to="-5088373#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336990_7" to="-49042726#2" fromLane="0" toLane="0" via=":622336990_10_0" dir="l" state="m"/>
    <connection from=":622336990_10" to="-49042726#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":622336990_8" to="5088373#4" fromLane="0" toLane="1" via=":622336990_11_0" dir="t" state="m"/>
    <connection from=":622336990_11" to="5088373#4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":622336999_0" to="5088373#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":622336999_1" to="-5088373#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":622336999_2" to="-49042727" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":622336999_3" to="-49042727" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":622336999_4" to="5088373#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336999_5" to="-5088373#2" fromLane="0" toLane="1" via=":622336999_9_0" dir="t" state="m"/>
    <connection from=":622336999_9" to="-5088373#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":622336999_6" to="-5088373#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336999_7" to="-49042727" fromLane="0" toLane="0" via=":622336999_10_0" dir="l" state="m"/>
    <connection from=":622336999_10" to="-49042727" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":622336999_8" to="5088373#3" fromLane="0" toLane="1" via=":622336999_11_0" dir="t" state="m"/>
    <connection from=":622336999_11" to="5088373#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":633292230_0" to="-37593790#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":633292230_1" to="-49844607" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":633292230_2" to="37593790#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":633292230_3" to="37593790#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":633292230_4" to="-37593790#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":633292230_5" to="-49844607" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":633292230_6" to="-49844607" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":633292230_7" to="37593790#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":633292230_8" to="-37593790#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":63357043_0" to="-159243113" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":634580663_0" to="7745716#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":634580663_1" to="-5563258#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":634580663_2" to="7745716#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":634580663_3" to="-5563258#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":634580664_0" to="27059094" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":634580664_1" to="7745716#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":634580664_2" to="7745716#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":634580664_3" to="27059094" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901703_0" to="36943288#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_1" to="-36943288#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901703_2" to="-52572951#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_3" to="52572951#1" fromLane="0" toLane="0" via=":667901703_8_0" dir="t" state="m"/>
    <connection from=":667901703_8" to="52572951#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901703_4" to="-36943288#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_5" to="36943288#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901703_6" to="52572951#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_7" to="-52572951#0" fromLane="0" toLane="0" via=":667901703_9_0" dir="t" state="m"/>
    <connection from=":667901703_9" to="-52572951#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901706_0" to="-52572951#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":667901706_1" to="52572950#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901706_2" to="-52572950#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901706_3" to="-52572950#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901706_4" to="-52572951#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":667901706_5" to="52572950#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901706_6" to="52572950#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":667901706_7" to="-52572950#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":667901706_8" to="-52572951#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901708_0" to="-52572950#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901708_1" to="36943296#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901708_2" to="-36943296#0" fromLane="0" toLane="0" via=":667901708_5_0" dir="t" state="m"/>
    <connection from=":667901708_5" to="-36943296#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901708_3" to="-36943296#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901708_4" to="36943296#1" fromLane="0" toLane="0" via=":667901708_6_0" dir="t" state="m"/>
    <connection from=":667901708_6" to="36943296#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901709_0" to="7782975#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":667901709_1" to="52572951#0" fromLane="0" toLane="0" via=":667901709_9_0" dir="l" state="m"/>
    <connection from=":667901709_9" to="52572951#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":667901709_2" to="-7782975#1" fromLane="0" toLane="1" via=":667901709_10_0" dir="t" state="m"/>
    <connection from=":667901709_10" to="-7782975#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":667901709_3" to="-7782975#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":667901709_4" to="7782975#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":667901709_5" to="52572951#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":667901709_6" to="52572951#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":667901709_7" to="-7782975#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":667901709_8" to="7782975#2" fromLane="0" toLane="1" via=":667901709_11_0" dir="t" state="m"/>
    <connection from=":667901709_11" to="7782975#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":70936994_0" to="9363503#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":70936994_1" to="-5724308#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70936994_2" to="5724308#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":70936994_3" to="5724308#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70936994_4" to="9363503#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":70936994_5" to="-5724308#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":721437426_0" to="-58149866#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721437426_1" to="-61284122" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":721437426_2" to="58149866#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":721437426_3" to="58149866#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":721437426_4" to="-58149866#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721437426_5" to="-61284122" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":721437426_6" to="-61284122" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":721437426_7" to="58149866#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721437426_8" to="-58149866#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":765703076_0" to="23335805#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":765703076_1" to="23335805#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":765703090_0" to="-58149866#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":765703090_1" to="61284122" fromLane="0" toLane="0" via=":765703090_4_0" dir="t" state="m"/>
    <connection from=":765703090_4" to="61284122" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":765703090_2" to="61284122" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":765703090_3" to="-58149866#1" fromLane="0" toLane="0" via=":765703090_5_0" dir="t" state="m"/>
    <connection from=":765703090_5" to="-58149866#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":806386164_0" to="66654719#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":806390749_0" to="26384237#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":806390749_1" to="-26384237#1" fromLane="0" toLane="0" via=":806390749_4_0" dir="t" state="m"/>
    <connection from=":806390749_4" to="-26384237#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":806390749_2" to="-26384237#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":806390749_3" to="26384237#2" fromLane="0" toLane="0" via=":806390749_5_0" dir="t" state="m"/>
    <connection from=":806390749_5" to="26384237#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":853135507_0" to="-71763553" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135507_1" to="71763552" fromLane="0" toLane="0" via=":853135507_4_0" dir="t" state="m"/>
    <connection from=":853135507_4" to="71763552" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":853135507_2" to="71763552" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135507_3" to="-71763553" fromLane="0" toLane="0" via=":853135507_5_0" dir="t" state="m"/>
    <connection from=":853135507_5" to="-71763553" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":853135513_0" to="-66654719#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135513_1" to="71763553" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":853135513_2" to="66654719#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":853135513_3" to="66654719#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":853135513_4" to="-66654719#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":853135513_5" to="71763553" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":853135513_6" to="71763553" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":853135513_7" to="66654719#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135513_8" to="-66654719#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":853135516_0" to="-26384275#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135516_1" to="26384275#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":853135516_2" to="26384275#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135516_3" to="-26384275#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":853135516_4" to="-71763552" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":979119480_0" to="-177688392" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_0" to="23204862" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_1" to="30425847#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_1" to="30425847#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_3" to="29136063#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_20_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_20" to="29136063#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_4" to="23207363#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_21_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_21" to="23207363#0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_5" to="23207363#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_6" to="23204862" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_6" to="23204862" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_8" to="30425847#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_22_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_22" to="30425847#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_9" to="29136063#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_23_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_23" to="29136063#0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_10" to="29136063#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_11" to="23207363#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_11" to="23207363#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_13" to="23204862" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_24_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_24" to="23204862" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_14" to="30425847#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_25_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_25" to="30425847#0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_15" to="30425847#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_16" to="29136063#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_16" to="29136063#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_18" to="23207363#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_26_0" dir="l" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_26" to="23207363#0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_19" to="23204862" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_27_0" dir="t" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_27" to="23204862" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_26153648_34043448_0" to="206498903" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_0" to="206498903" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_2" to="4304448#1" fromLane="0" toLane="1" via=":cluster_26153648_34043448_11_0" dir="l" state="m"/>
    <connection from=":cluster_26153648_34043448_11" to="4304448#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153648_34043448_3" to="4314834#1" fromLane="0" toLane="2" via=":cluster_26153648_34043448_12_0" dir="t" state="m"/>
    <connection from=":cluster_26153648_34043448_12" to="4314834#1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_26153648_34043448_4" to="4314834#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_26153648_34043448_5" to="206498903" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_26153648_34043448_6" to="4304448#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_26153648_34043448_7" to="4304448#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_26153648_34043448_8" to="4314834#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_8" to="4314834#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_10" to="206498903" fromLane="0" toLane="2" via=":cluster_26153648_34043448_13_0" dir="t" state="m"/>
    <connection from=":cluster_26153648_34043448_13" to="206498903" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_0" to="30425847#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_1" to="-25363135#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_2" to="23209601#3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_3" to="-8034799#6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_4" to="-8034799#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_5" to="30425847#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_5" to="30425847#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_7" to="-25363135#2" fromLane="0" toLane="1" via=":cluster_26153656_34673725_18_0" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_18" to="-25363135#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_8" to="23209601#3" fromLane="0" toLane="2" via=":cluster_26153656_34673725_19_0" dir="t" state="m"/>
    <connection from=":cluster_26153656_34673725_19" to="23209601#3" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_9" to="23209601#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_10" to="-8034799#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_11" to="30425847#1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_12" to="-25363135#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_26153656_34673725_13" to="-25363135#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_14" to="23209601#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_14" to="23209601#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_16" to="-8034799#6" fromLane="0" toLane="1" via=":cluster_26153656_34673725_20_0" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_20" to="-8034799#6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_17" to="30425847#1" fromLane="0" toLane="2" via=":cluster_26153656_34673725_21_0" dir="t" state="m"/>
    <connection from=":cluster_26153656_34673725_21" to="30425847#1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_269964112_269964114_0" to="-38167738#8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_1" to="61734682#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_1" to="61734682#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_3" to="38167741#1" fromLane="0" toLane="1" via=":cluster_269964112_269964114_18_0" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_18" to="38167741#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_269964112_269964114_4" to="23207363#1" fromLane="0" toLane="2" via=":cluster_269964112_269964114_19_0" dir="t" state="m"/>
    <connection from=":cluster_269964112_269964114_19" to="23207363#1" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_269964112_269964114_5" to="23207363#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_6" to="-38167738#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_7" to="61734682#2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_269964112_269964114_8" to="38167741#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_269964112_269964114_9" to="38167741#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_10" to="23207363#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_10" to="23207363#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_12" to="-38167738#8" fromLane="0" toLane="1" via=":cluster_269964112_269964114_20_0" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_20" to="-38167738#8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_269964112_269964114_13" to="61734682#2" fromLane="0" toLane="2" via=":cluster_269964112_269964114_21_0" dir="t" state="m"/>
    <connection from=":cluster_269964112_269964114_21" to="61734682#2" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":cluster_269964112_269964114_14" to="61734682#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_15" to="38167741#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_16" to="23207363#1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":cluster_269964112_269964114_17" to="-38167738#8" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_270703615_622360014_0" to="5563258#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_270703615_622360014_1" to="49047248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_2" to="-5563258#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_270703615_622360014_3" to="25363167" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_270703615_622360014_4" to="25363167" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_270703615_622360014_5" to="5563258#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_6" to="49047248" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_270703615_622360014_7" to="-5563258#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_270703615_622360014_8" to="-5563258#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_270703615_622360014_9" to="25363167" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_10" to="5563258#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_270703615_622360014_11" to="49047248" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_270703615_622360014_12" to="49047248" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_270703615_622360014_13" to="-5563258#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_14" to="25363167" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_270703615_622360014_15" to="5563258#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_339975567_43242046_0" to="-38167741#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_339975567_43242046_1" to="-5724307" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_2" to="38167741#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_339975567_43242046_3" to="-30738461" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":cluster_339975567_43242046_4" to="-30738461" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":cluster_339975567_43242046_5" to="-38167741#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_6" to="-5724307" fromLane="0" toLane="1" via=":cluster_339975567_43242046_16_0" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_16" to="-5724307" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_339975567_43242046_7" to="38167741#5" fromLane="0" toLane="1" via=":cluster_339975567_43242046_17_0" dir="t" state="m"/>
    <connection from=":cluster_339975567_43242046_17" to="38167741#5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_339975567_43242046_8" to="38167741#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_339975567_43242046_9" to="-30738461" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_10" to="-38167741#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_339975567_43242046_11" to="-5724307" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_339975567_43242046_12" to="-5724307" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_339975567_43242046_13" to="38167741#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_14" to="-30738461" fromLane="0" toLane="0" via=":cluster_339975567_43242046_18_0" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_18" to="-30738461" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":cluster_339975567_43242046_15" to="-38167741#3" fromLane="0" toLane="1" via=":cluster_339975567_43242046_19_0" dir="t" state="m"/>
    <connection from=":cluster_339975567_43242046_19" to="-38167741#3" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
