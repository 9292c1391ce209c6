<?xml version="1.0" encoding="UTF-8"?>


<net version="1.9" junctionCornerDetail="5" walkingareas="true" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-604099.60,-5792153.74" convBoundary="0.00,0.00,1593.78,2141.25" origBoundary="10.525796,52.269679,10.549189,52.288860" projParameter="+proj=utm +zone=32 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <edge id=":1192507866_0" function="internal">
        <lane id=":1192507866_0_0" index="0" allow="delivery" speed="5.56" length="0.91" shape="523.37,787.31 523.28,787.56 523.23,787.74 523.19,787.92 523.15,788.19"/>
    </edge>
    <edge id=":1192507866_1" function="internal">
        <lane id=":1192507866_1_0" index="0" allow="delivery" speed="5.56" length="0.30" shape="526.32,788.65 526.33,788.56 526.34,788.50 526.36,788.44 526.39,788.36"/>
    </edge>
    <edge id=":1356130726_w0" function="walkingarea">
        <lane id=":1356130726_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="653.72,486.11 653.35,489.29 652.98,492.47"/>
    </edge>
    <edge id=":1356130728_0" function="internal">
        <lane id=":1356130728_0_0" index="0" allow="delivery" speed="6.17" length="7.73" shape="586.93,617.36 587.29,618.71 588.43,619.74 590.36,620.44 593.07,620.83"/>
    </edge>
    <edge id=":1356130728_1" function="internal">
        <lane id=":1356130728_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="586.93,617.36 587.70,618.58 588.49,619.00 589.30,618.62 590.13,617.44"/>
    </edge>
    <edge id=":1356130728_2" function="internal">
        <lane id=":1356130728_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.25" shape="583.68,623.59 592.84,624.02"/>
        <lane id=":1356130728_2_1" index="1" disallow="pedestrian" speed="13.89" length="9.25" shape="583.76,620.39 593.07,620.83"/>
    </edge>
    <edge id=":1356130728_4" function="internal">
        <lane id=":1356130728_4_0" index="0" allow="delivery" speed="6.08" length="7.76" shape="583.76,620.39 586.52,620.26 588.50,619.73 589.70,618.78 590.13,617.44"/>
    </edge>
    <edge id=":1356130728_w0" function="walkingarea">
        <lane id=":1356130728_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.05" width="2.00" shape="592.73,625.62 592.59,627.61 583.60,627.19 583.64,625.19"/>
    </edge>
    <edge id=":1356130740_0" function="internal">
        <lane id=":1356130740_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.42" shape="664.39,486.07 662.72,495.34"/>
    </edge>
    <edge id=":1356130740_w0" function="walkingarea">
        <lane id=":1356130740_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.30" width="3.20" shape="658.28,489.87 658.65,486.69 660.85,485.43 662.82,485.79 662.51,487.15 662.08,488.25 661.49,489.08 660.70,489.63 659.65,489.90"/>
    </edge>
    <edge id=":1356130740_w1" function="walkingarea">
        <lane id=":1356130740_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.98" width="3.20" shape="661.14,495.05 659.17,494.70 657.94,493.05 658.31,489.87 659.55,490.17 660.44,490.72 661.01,491.50 661.29,492.49 661.32,493.68"/>
    </edge>
    <edge id=":1356130749_0" function="internal">
        <lane id=":1356130749_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="593.91,579.57 593.17,578.33 592.39,577.89 591.57,578.25 590.71,579.41"/>
    </edge>
    <edge id=":1356130757_0" function="internal">
        <lane id=":1356130757_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.47" shape="549.20,571.79 548.92,562.33"/>
    </edge>
    <edge id=":1356130757_1" function="internal">
        <lane id=":1356130757_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.44" shape="545.72,562.44 546.00,571.87"/>
    </edge>
    <edge id=":1356130757_c0" function="crossing" crossingEdges="25363135#2 -25363135#2">
        <lane id=":1356130757_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="544.35,569.91 550.75,569.75"/>
    </edge>
    <edge id=":1356130757_w0" function="walkingarea">
        <lane id=":1356130757_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.43" width="4.00" shape="550.52,562.27 552.52,562.20 552.79,571.70 550.80,571.75 550.70,567.75"/>
    </edge>
    <edge id=":1356130757_w1" function="walkingarea">
        <lane id=":1356130757_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="544.40,571.91 542.40,571.96 540.86,570.52 540.72,567.33 542.00,567.42 542.96,567.80 543.63,568.47 544.06,569.39 544.30,570.54"/>
    </edge>
    <edge id=":1356130757_w2" function="walkingarea">
        <lane id=":1356130757_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.05" width="3.20" shape="540.72,567.33 540.57,564.13 542.12,562.56 544.12,562.49 544.11,563.87 543.94,565.03 543.57,565.97 542.94,566.67 542.00,567.13"/>
    </edge>
    <edge id=":1356130762_w0" function="walkingarea">
        <lane id=":1356130762_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="529.21,564.74 529.40,567.93 529.59,571.12"/>
    </edge>
    <edge id=":1356130767_0" function="internal">
        <lane id=":1356130767_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="651.71,560.70 650.32,561.11 649.70,561.75 649.85,562.63 650.75,563.76"/>
    </edge>
    <edge id=":1356130769_0" function="internal">
        <lane id=":1356130769_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.44" shape="688.30,579.00 691.51,570.10"/>
        <lane id=":1356130769_0_1" index="1" disallow="pedestrian" speed="13.89" length="9.44" shape="685.29,577.90 688.49,569.03"/>
    </edge>
    <edge id=":1356130769_2" function="internal">
        <lane id=":1356130769_2_0" index="0" allow="delivery" speed="6.03" length="7.89" shape="685.29,577.90 686.06,575.22 686.15,573.16 685.57,571.72 684.31,570.91"/>
    </edge>
    <edge id=":1356130769_3" function="internal">
        <lane id=":1356130769_3_0" index="0" allow="delivery" speed="6.19" length="7.84" shape="683.36,573.97 684.82,574.02 686.17,573.21 687.39,571.55 688.49,569.03"/>
    </edge>
    <edge id=":1356130769_4" function="internal">
        <lane id=":1356130769_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="683.36,573.97 684.74,573.56 685.36,572.92 685.22,572.03 684.31,570.91"/>
    </edge>
    <edge id=":1356130769_w0" function="walkingarea">
        <lane id=":1356130769_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.49" width="2.00" shape="693.02,570.64 694.90,571.30 691.68,580.24 689.80,579.55"/>
    </edge>
    <edge id=":1356135510_0" function="internal">
        <lane id=":1356135510_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="485.50,788.01 484.92,786.69 484.20,786.15 483.34,786.41 482.34,787.45"/>
    </edge>
    <edge id=":1356135514_0" function="internal">
        <lane id=":1356135514_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="495.38,845.07 486.10,843.57"/>
    </edge>
    <edge id=":1356135514_1" function="internal">
        <lane id=":1356135514_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="485.59,846.73 494.87,848.23"/>
    </edge>
    <edge id=":1356135514_c0" function="crossing" crossingEdges="-206498911#2 206498911#2">
        <lane id=":1356135514_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="492.64,849.49 493.66,843.17"/>
    </edge>
    <edge id=":1356135514_w0" function="walkingarea">
        <lane id=":1356135514_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.07" width="3.20" shape="486.36,841.99 486.67,840.01 488.45,838.65 491.60,839.22 491.23,840.47 490.65,841.34 489.87,841.88 488.90,842.13 487.72,842.15"/>
    </edge>
    <edge id=":1356135514_w1" function="walkingarea">
        <lane id=":1356135514_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="491.60,839.22 494.75,839.80 495.96,841.51 495.64,843.49 494.29,843.21 493.18,842.82 492.33,842.26 491.77,841.51 491.51,840.51"/>
    </edge>
    <edge id=":1356135514_w2" function="walkingarea">
        <lane id=":1356135514_w2_0" index="0" allow="pedestrian" speed="1.00" length="6.37" width="4.00" shape="490.67,849.17 494.62,849.81 494.30,851.78 485.02,850.28 485.34,848.31"/>
    </edge>
    <edge id=":1356135515_0" function="internal">
        <lane id=":1356135515_0_0" index="0" allow="delivery" speed="5.05" length="5.02" shape="517.12,829.46 516.73,830.77 516.01,831.65 514.96,832.09 513.58,832.09"/>
    </edge>
    <edge id=":1356135515_1" function="internal">
        <lane id=":1356135515_1_0" index="0" allow="delivery" speed="5.56" length="9.40" shape="517.12,829.46 515.76,838.76"/>
    </edge>
    <edge id=":1356135515_2" function="internal">
        <lane id=":1356135515_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="517.12,829.46 517.73,830.77 518.47,831.28 519.32,831.00 520.28,829.93"/>
    </edge>
    <edge id=":1356135515_3" function="internal">
        <lane id=":1356135515_3_0" index="0" allow="delivery" speed="5.56" length="9.40" shape="518.92,839.22 520.28,829.93"/>
    </edge>
    <edge id=":1356135515_4" function="internal">
        <lane id=":1356135515_4_0" index="0" allow="delivery" speed="5.56" length="10.18" shape="518.92,839.22 518.93,836.43 518.04,834.31 516.26,832.86 513.58,832.09"/>
    </edge>
    <edge id=":1356135515_5" function="internal">
        <lane id=":1356135515_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="518.92,839.22 518.31,837.92 517.57,837.41 516.72,837.69 515.76,838.76"/>
    </edge>
    <edge id=":1356135515_6" function="internal">
        <lane id=":1356135515_6_0" index="0" allow="delivery" speed="5.04" length="5.00" shape="513.13,835.25 514.45,835.64 515.32,836.35 515.76,837.39 515.76,838.76"/>
    </edge>
    <edge id=":1356135515_7" function="internal">
        <lane id=":1356135515_7_0" index="0" allow="delivery" speed="5.56" length="10.16" shape="513.13,835.25 515.92,835.25 518.04,834.36 519.49,832.59 520.28,829.93"/>
    </edge>
    <edge id=":1356135515_8" function="internal">
        <lane id=":1356135515_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="513.13,835.25 514.43,834.63 514.94,833.89 514.65,833.05 513.58,832.09"/>
    </edge>
    <edge id=":1356135516_0" function="internal">
        <lane id=":1356135516_0_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="497.99,829.88 488.67,828.56"/>
    </edge>
    <edge id=":1356135516_1" function="internal">
        <lane id=":1356135516_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="497.99,829.88 496.69,830.50 496.18,831.24 496.47,832.09 497.54,833.05"/>
    </edge>
    <edge id=":1356135516_2" function="internal">
        <lane id=":1356135516_2_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="488.22,831.73 497.54,833.05"/>
    </edge>
    <edge id=":1356135516_3" function="internal">
        <lane id=":1356135516_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="488.22,831.73 489.52,831.10 490.03,830.37 489.75,829.52 488.67,828.56"/>
    </edge>
    <edge id=":1367507446_0" function="internal">
        <lane id=":1367507446_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="588.36,677.37 589.53,676.52 589.90,675.71 589.47,674.92 588.24,674.17"/>
    </edge>
    <edge id=":1367507447_0" function="internal">
        <lane id=":1367507447_0_0" index="0" allow="delivery" speed="5.71" length="6.70" shape="557.33,675.35 555.09,675.24 553.47,674.72 552.48,673.79 552.10,672.45"/>
    </edge>
    <edge id=":1367507447_1" function="internal">
        <lane id=":1367507447_1_0" index="0" allow="delivery" speed="6.95" length="11.83" shape="557.33,675.35 553.71,675.88 551.17,677.16 549.69,679.19 549.28,681.97"/>
    </edge>
    <edge id=":1367507447_2" function="internal">
        <lane id=":1367507447_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="557.33,675.35 556.16,676.19 555.79,677.01 556.22,677.79 557.45,678.54"/>
    </edge>
    <edge id=":1367507447_3" function="internal">
        <lane id=":1367507447_3_0" index="0" allow="delivery" speed="5.70" length="2.51" shape="552.47,681.84 552.74,680.47 553.49,679.65"/>
    </edge>
    <edge id=":1367507447_4" function="internal">
        <lane id=":1367507447_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="552.47,681.84 552.10,672.45"/>
    </edge>
    <edge id=":1367507447_7" function="internal">
        <lane id=":1367507447_7_0" index="0" allow="delivery" speed="5.70" length="4.19" shape="553.49,679.65 553.66,679.47 555.23,678.82 557.45,678.54"/>
    </edge>
    <edge id=":1367507447_5" function="internal">
        <lane id=":1367507447_5_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="548.91,672.57 549.28,681.97"/>
    </edge>
    <edge id=":1367507447_6" function="internal">
        <lane id=":1367507447_6_0" index="0" allow="delivery" speed="6.95" length="2.96" shape="548.91,672.57 549.53,675.30 549.64,675.43"/>
    </edge>
    <edge id=":1367507447_8" function="internal">
        <lane id=":1367507447_8_0" index="0" allow="delivery" speed="6.95" length="8.85" shape="549.64,675.43 551.17,677.21 553.81,678.29 557.45,678.54"/>
    </edge>
    <edge id=":1367507447_c0" function="crossing" crossingEdges="122351619 -122351619">
        <lane id=":1367507447_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="555.51,680.22 555.27,673.82"/>
    </edge>
    <edge id=":1367507447_c1" function="crossing" crossingEdges="-8034799#4 8034799#4">
        <lane id=":1367507447_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="547.60,680.03 553.99,679.78"/>
    </edge>
    <edge id=":1367507447_c2" function="crossing" crossingEdges="8034799#5 -8034799#5">
        <lane id=":1367507447_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="553.78,674.38 547.39,674.64"/>
    </edge>
    <edge id=":1367507447_w0" function="walkingarea">
        <lane id=":1367507447_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="557.51,680.14 556.07,681.70 554.07,681.78 554.15,681.32 554.43,680.93 554.90,680.62 555.57,680.38 556.44,680.23"/>
    </edge>
    <edge id=":1367507447_w1" function="walkingarea">
        <lane id=":1367507447_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.70" width="4.00" shape="547.52,678.03 547.68,682.03 545.68,682.11 545.31,672.72 547.31,672.64 547.47,676.63"/>
    </edge>
    <edge id=":1367507447_w2" function="walkingarea">
        <lane id=":1367507447_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="553.70,672.39 555.70,672.31 557.27,673.75 556.20,673.75 555.31,673.66 554.62,673.47 554.12,673.20 553.82,672.84"/>
    </edge>
    <edge id=":1424270250_0" function="internal">
        <lane id=":1424270250_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.48" shape="794.35,927.70 791.27,936.67"/>
    </edge>
    <edge id=":1424270250_1" function="internal">
        <lane id=":1424270250_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.55" shape="794.29,937.73 797.39,928.70"/>
    </edge>
    <edge id=":1424270250_c0" function="crossing" crossingEdges="38167738#1 -38167738#1">
        <lane id=":1424270250_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="798.28,931.10 792.20,929.09"/>
    </edge>
    <edge id=":1424270250_w0" function="walkingarea">
        <lane id=":1424270250_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.36" width="4.00" shape="789.77,936.13 787.88,935.46 786.95,933.61 787.88,930.55 788.82,927.49 790.93,926.57 792.83,927.20 791.57,930.99"/>
    </edge>
    <edge id=":1424270250_w1" function="walkingarea">
        <lane id=":1424270250_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.50" width="4.00" shape="797.65,933.00 798.91,929.20 800.80,929.83 797.68,938.94 795.80,938.27"/>
    </edge>
    <edge id=":1424270251_0" function="internal">
        <lane id=":1424270251_0_0" index="0" allow="delivery" speed="5.56" length="13.23" shape="730.95,918.81 723.70,907.74"/>
    </edge>
    <edge id=":1424270251_1" function="internal">
        <lane id=":1424270251_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="730.95,918.81 729.62,918.26 728.73,918.38 728.29,919.16 728.31,920.61"/>
    </edge>
    <edge id=":1424270251_2" function="internal">
        <lane id=":1424270251_2_0" index="0" allow="delivery" speed="5.56" length="13.50" shape="720.91,909.31 728.31,920.61"/>
    </edge>
    <edge id=":1424270251_3" function="internal">
        <lane id=":1424270251_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="720.91,909.31 722.20,909.96 723.09,909.92 723.59,909.18 723.70,907.74"/>
    </edge>
    <edge id=":1424270251_w0" function="walkingarea">
        <lane id=":1424270251_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="734.74,910.98 733.80,914.04 732.87,917.10"/>
    </edge>
    <edge id=":1424274807_0" function="internal">
        <lane id=":1424274807_0_0" index="0" disallow="pedestrian" speed="13.89" length="7.60" shape="843.83,777.85 841.49,785.08"/>
    </edge>
    <edge id=":1424274807_1" function="internal">
        <lane id=":1424274807_1_0" index="0" allow="delivery" speed="7.40" length="2.91" shape="843.83,777.85 843.49,780.58 843.55,780.73"/>
    </edge>
    <edge id=":1424274807_7" function="internal">
        <lane id=":1424274807_7_0" index="0" allow="delivery" speed="7.40" length="8.89" shape="843.55,780.73 844.38,782.93 846.48,784.88 849.81,786.44"/>
    </edge>
    <edge id=":1424274807_2" function="internal">
        <lane id=":1424274807_2_0" index="0" allow="delivery" speed="5.77" length="6.76" shape="850.86,783.41 848.76,782.49 847.40,781.42 846.77,780.20 846.87,778.83"/>
    </edge>
    <edge id=":1424274807_3" function="internal">
        <lane id=":1424274807_3_0" index="0" allow="delivery" speed="6.96" length="10.63" shape="850.86,783.41 847.29,782.49 844.55,782.45 842.61,783.32 841.49,785.08"/>
    </edge>
    <edge id=":1424274807_4" function="internal">
        <lane id=":1424274807_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="850.86,783.41 849.46,783.78 848.82,784.40 848.94,785.29 849.81,786.44"/>
    </edge>
    <edge id=":1424274807_5" function="internal">
        <lane id=":1424274807_5_0" index="0" allow="delivery" speed="5.25" length="1.55" shape="844.53,786.06 845.02,785.60 845.89,785.52"/>
    </edge>
    <edge id=":1424274807_6" function="internal">
        <lane id=":1424274807_6_0" index="0" disallow="pedestrian" speed="13.89" length="7.60" shape="844.53,786.06 846.87,778.83"/>
    </edge>
    <edge id=":1424274807_8" function="internal">
        <lane id=":1424274807_8_0" index="0" allow="delivery" speed="5.25" length="4.04" shape="845.89,785.52 846.06,785.50 847.66,785.78 849.81,786.44"/>
    </edge>
    <edge id=":1424274807_c0" function="crossing" crossingEdges="38167738#7 -38167738#7">
        <lane id=":1424274807_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="847.78,781.23 841.69,779.26"/>
    </edge>
    <edge id=":1424274807_c1" function="crossing" crossingEdges="129014453 -129014453">
        <lane id=":1424274807_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="847.39,787.29 849.49,781.25"/>
    </edge>
    <edge id=":1424274807_c2" function="crossing" crossingEdges="-38167738#6 38167738#6">
        <lane id=":1424274807_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="840.59,782.68 846.67,784.65"/>
    </edge>
    <edge id=":1424274807_w0" function="walkingarea">
        <lane id=":1424274807_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.50" width="4.00" shape="841.20,780.78 839.97,784.58 838.07,783.96 840.40,776.74 842.31,777.36 841.08,781.16"/>
    </edge>
    <edge id=":1424274807_w1" function="walkingarea">
        <lane id=":1424274807_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.85" width="4.00" shape="848.40,779.32 850.30,779.94 851.38,781.90 850.34,781.50 849.52,781.09 848.92,780.66 848.53,780.23 848.36,779.78"/>
    </edge>
    <edge id=":1424274807_w2" function="walkingarea">
        <lane id=":1424274807_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.85" width="4.00" shape="845.50,786.64 849.28,787.95 847.96,787.17 846.06,786.56 847.29,782.75"/>
    </edge>
    <edge id=":1424274808_0" function="internal">
        <lane id=":1424274808_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="892.40,769.25 892.00,767.87 891.35,767.24 890.47,767.38 889.34,768.29"/>
    </edge>
    <edge id=":1476473555_0" function="internal">
        <lane id=":1476473555_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="598.25,830.15 599.46,829.38 599.88,828.58 599.50,827.78 598.31,826.95"/>
    </edge>
    <edge id=":1476473559_0" function="internal">
        <lane id=":1476473559_0_0" index="0" allow="delivery" speed="6.95" length="8.04" shape="575.75,809.15 572.53,808.96 570.17,808.64 568.67,808.18 568.04,807.59"/>
    </edge>
    <edge id=":1476473559_1" function="internal">
        <lane id=":1476473559_1_0" index="0" allow="delivery" speed="6.95" length="14.53" shape="575.75,809.15 571.22,809.55 568.47,811.10 567.47,813.81 568.24,817.67"/>
    </edge>
    <edge id=":1476473559_2" function="internal">
        <lane id=":1476473559_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="575.75,809.15 574.52,809.91 574.09,810.69 574.47,811.51 575.64,812.34"/>
    </edge>
    <edge id=":1476473559_3" function="internal">
        <lane id=":1476473559_3_0" index="0" allow="delivery" speed="5.43" length="3.42" shape="571.24,816.55 570.90,814.64 571.52,813.30"/>
    </edge>
    <edge id=":1476473559_4" function="internal">
        <lane id=":1476473559_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.52" shape="571.24,816.55 568.04,807.59"/>
    </edge>
    <edge id=":1476473559_7" function="internal">
        <lane id=":1476473559_7_0" index="0" allow="delivery" speed="5.43" length="4.30" shape="571.52,813.30 573.10,812.53 575.64,812.34"/>
    </edge>
    <edge id=":1476473559_5" function="internal">
        <lane id=":1476473559_5_0" index="0" disallow="pedestrian" speed="8.33" length="9.67" shape="564.99,808.56 568.24,817.67"/>
    </edge>
    <edge id=":1476473559_6" function="internal">
        <lane id=":1476473559_6_0" index="0" allow="delivery" speed="6.95" length="2.09" shape="564.99,808.56 566.06,810.10 566.25,810.20"/>
    </edge>
    <edge id=":1476473559_8" function="internal">
        <lane id=":1476473559_8_0" index="0" allow="delivery" speed="6.95" length="9.75" shape="566.25,810.20 568.20,811.24 571.39,811.99 575.64,812.34"/>
    </edge>
    <edge id=":1476473559_c0" function="crossing" crossingEdges="134220300 -134220300">
        <lane id=":1476473559_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="573.59,813.88 573.80,807.48"/>
    </edge>
    <edge id=":1476473559_c1" function="crossing" crossingEdges="-8034799#1 8034799#1">
        <lane id=":1476473559_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="566.04,816.35 572.04,814.12"/>
    </edge>
    <edge id=":1476473559_c2" function="crossing" crossingEdges="8034799#2 -8034799#2">
        <lane id=":1476473559_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="570.17,809.01 564.07,810.95"/>
    </edge>
    <edge id=":1476473559_w0" function="walkingarea">
        <lane id=":1476473559_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.86" width="4.00" shape="575.59,813.94 574.61,815.30 572.74,816.00 572.59,815.34 572.70,814.80 573.05,814.40 573.65,814.12 574.49,813.97"/>
    </edge>
    <edge id=":1476473559_w1" function="walkingarea">
        <lane id=":1476473559_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.95" width="4.00" shape="565.34,814.48 566.74,818.23 564.86,818.92 561.55,809.65 563.46,809.04 564.67,812.86"/>
    </edge>
    <edge id=":1476473559_w2" function="walkingarea">
        <lane id=":1476473559_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.18" width="4.00" shape="569.56,807.11 571.47,806.50 575.80,807.55 575.01,807.57 573.80,807.63 572.42,807.67 571.09,807.64 570.06,807.47"/>
    </edge>
    <edge id=":1476473561_0" function="internal">
        <lane id=":1476473561_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="599.07,813.11 600.29,812.35 600.72,811.56 600.35,810.75 599.17,809.91"/>
    </edge>
    <edge id=":1476473564_0" function="internal">
        <lane id=":1476473564_0_0" index="0" allow="delivery" speed="6.95" length="8.29" shape="582.14,826.60 578.94,826.43 576.56,826.06 575.01,825.51 574.29,824.76"/>
    </edge>
    <edge id=":1476473564_1" function="internal">
        <lane id=":1476473564_1_0" index="0" allow="delivery" speed="6.95" length="14.37" shape="582.14,826.60 577.68,827.04 574.94,828.61 573.93,831.29 574.65,835.09"/>
    </edge>
    <edge id=":1476473564_2" function="internal">
        <lane id=":1476473564_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="582.14,826.60 580.92,827.37 580.50,828.17 580.89,828.97 582.07,829.80"/>
    </edge>
    <edge id=":1476473564_3" function="internal">
        <lane id=":1476473564_3_0" index="0" allow="delivery" speed="5.43" length="3.39" shape="577.66,834.00 577.35,832.12 577.98,830.79"/>
    </edge>
    <edge id=":1476473564_4" function="internal">
        <lane id=":1476473564_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.84" shape="577.66,834.00 574.29,824.76"/>
    </edge>
    <edge id=":1476473564_7" function="internal">
        <lane id=":1476473564_7_0" index="0" allow="delivery" speed="5.43" length="4.28" shape="577.98,830.79 579.55,830.01 582.07,829.80"/>
    </edge>
    <edge id=":1476473564_5" function="internal">
        <lane id=":1476473564_5_0" index="0" disallow="pedestrian" speed="8.33" length="9.81" shape="571.29,825.88 574.65,835.09"/>
    </edge>
    <edge id=":1476473564_6" function="internal">
        <lane id=":1476473564_6_0" index="0" allow="delivery" speed="6.95" length="2.18" shape="571.29,825.88 572.48,827.52 572.61,827.59"/>
    </edge>
    <edge id=":1476473564_8" function="internal">
        <lane id=":1476473564_8_0" index="0" allow="delivery" speed="6.95" length="9.85" shape="572.61,827.59 574.67,828.72 577.87,829.48 582.07,829.80"/>
    </edge>
    <edge id=":1476473564_c0" function="crossing" crossingEdges="134220302 -134220302">
        <lane id=":1476473564_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="580.03,831.36 580.17,824.96"/>
    </edge>
    <edge id=":1476473564_c1" function="crossing" crossingEdges="-8034799#0 8034799#0">
        <lane id=":1476473564_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="572.47,833.76 578.48,831.58"/>
    </edge>
    <edge id=":1476473564_c2" function="crossing" crossingEdges="8034799#1 -8034799#1">
        <lane id=":1476473564_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="576.48,826.08 570.48,828.31"/>
    </edge>
    <edge id=":1476473564_w0" function="walkingarea">
        <lane id=":1476473564_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.86" width="4.00" shape="582.03,831.40 581.04,832.78 579.16,833.46 579.03,832.81 579.14,832.28 579.49,831.87 580.09,831.59 580.94,831.43"/>
    </edge>
    <edge id=":1476473564_w1" function="walkingarea">
        <lane id=":1476473564_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.96" width="4.00" shape="571.78,831.88 573.15,835.64 571.27,836.32 567.91,827.13 569.79,826.43 571.18,830.18"/>
    </edge>
    <edge id=":1476473564_w2" function="walkingarea">
        <lane id=":1476473564_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.24" width="4.00" shape="575.79,824.20 577.66,823.51 582.17,825.00 581.38,825.00 580.15,824.99 578.73,824.95 577.37,824.82 576.31,824.59"/>
    </edge>
    <edge id=":1497216949_0" function="internal">
        <lane id=":1497216949_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1016.94,462.53 1018.38,462.43 1019.13,461.94 1019.18,461.04 1018.54,459.75"/>
    </edge>
    <edge id=":1497216952_0" function="internal">
        <lane id=":1497216952_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1009.17,486.60 1010.61,486.54 1011.37,486.06 1011.44,485.17 1010.83,483.86"/>
    </edge>
    <edge id=":1713349266_0" function="internal">
        <lane id=":1713349266_0_0" index="0" allow="rail_urban" speed="27.78" length="0.10" shape="760.21,332.40 760.21,332.40"/>
        <lane id=":1713349266_0_1" index="1" allow="rail_urban" speed="27.78" length="0.10" shape="762.09,329.80 762.09,329.80"/>
    </edge>
    <edge id=":1757034233_0" function="internal">
        <lane id=":1757034233_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="573.84,1048.96 575.12,1049.63 576.01,1049.59 576.52,1048.86 576.64,1047.42"/>
    </edge>
    <edge id=":1757034233_w0" function="walkingarea">
        <lane id=":1757034233_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="578.04,1046.65 579.80,1045.69 570.68,1050.69 572.44,1049.73"/>
    </edge>
    <edge id=":1771199559_0" function="internal">
        <lane id=":1771199559_0_0" index="0" disallow="pedestrian" speed="6.37" length="9.51" shape="941.07,463.39 939.38,465.45 937.50,466.37 935.42,466.14 933.13,464.78"/>
    </edge>
    <edge id=":1771199559_1" function="internal">
        <lane id=":1771199559_1_0" index="0" disallow="pedestrian" speed="8.62" length="14.38" shape="941.07,463.39 939.33,467.20 938.91,470.64 939.82,473.72 942.05,476.44"/>
    </edge>
    <edge id=":1771199559_2" function="internal">
        <lane id=":1771199559_2_0" index="0" allow="rail_urban" speed="7.96" length="12.15" shape="941.07,463.39 940.09,466.00 940.27,468.65 941.63,471.32 944.16,474.03"/>
    </edge>
    <edge id=":1771199559_3" function="internal">
        <lane id=":1771199559_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="941.07,463.39 941.13,464.83 941.61,465.59 942.51,465.66 943.81,465.04"/>
    </edge>
    <edge id=":1771199559_4" function="internal">
        <lane id=":1771199559_4_0" index="0" disallow="pedestrian" speed="7.23" length="5.77" shape="944.16,474.03 942.72,472.23 942.18,470.13 942.38,468.85"/>
    </edge>
    <edge id=":1771199559_5" function="internal">
        <lane id=":1771199559_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.39" shape="944.16,474.03 933.13,464.78"/>
    </edge>
    <edge id=":1771199559_6" function="internal">
        <lane id=":1771199559_6_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="944.16,474.03 944.16,474.03"/>
    </edge>
    <edge id=":1771199559_7" function="internal">
        <lane id=":1771199559_7_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="944.16,474.03 942.73,473.84"/>
    </edge>
    <edge id=":1771199559_17" function="internal">
        <lane id=":1771199559_17_0" index="0" disallow="pedestrian" speed="7.23" length="4.10" shape="942.38,468.85 942.55,467.74 943.81,465.04"/>
    </edge>
    <edge id=":1771199559_18" function="internal">
        <lane id=":1771199559_18_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="942.73,473.84 941.90,474.18 941.67,475.05 942.05,476.44"/>
    </edge>
    <edge id=":1771199559_8" function="internal">
        <lane id=":1771199559_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.27" shape="931.12,467.26 942.05,476.44"/>
    </edge>
    <edge id=":1771199559_9" function="internal">
        <lane id=":1771199559_9_0" index="0" allow="rail_urban" speed="20.84" length="14.27" shape="931.12,467.26 942.05,476.44"/>
    </edge>
    <edge id=":1771199559_10" function="internal">
        <lane id=":1771199559_10_0" index="0" disallow="pedestrian" speed="7.89" length="15.21" shape="931.12,467.26 934.77,469.45 938.10,469.80 941.12,468.33 943.81,465.04"/>
    </edge>
    <edge id=":1771199559_11" function="internal">
        <lane id=":1771199559_11_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="931.12,467.26 932.55,467.40 933.37,467.03 933.56,466.16 933.13,464.78"/>
    </edge>
    <edge id=":1771199559_12" function="internal">
        <lane id=":1771199559_12_0" index="0" allow="rail_urban" speed="20.84" length="14.27" shape="931.12,467.26 942.05,476.44"/>
    </edge>
    <edge id=":1771199559_13" function="internal">
        <lane id=":1771199559_13_0" index="0" allow="rail_urban" speed="27.78" length="14.33" shape="931.12,467.26 942.05,476.44"/>
        <lane id=":1771199559_13_1" index="1" allow="rail_urban" speed="27.78" length="14.33" shape="933.13,464.78 944.16,474.03"/>
    </edge>
    <edge id=":1771199559_15" function="internal">
        <lane id=":1771199559_15_0" index="0" allow="rail_urban" speed="8.17" length="12.45" shape="933.13,464.78 936.53,467.01 939.44,467.80 941.87,467.14 943.81,465.04"/>
    </edge>
    <edge id=":1771199559_16" function="internal">
        <lane id=":1771199559_16_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="933.13,464.78 933.13,464.78"/>
    </edge>
    <edge id=":1771199559_c0" function="crossing" crossingEdges="165574143 -165574143">
        <lane id=":1771199559_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="944.15,467.58 938.67,464.28"/>
    </edge>
    <edge id=":1771199559_w0" function="walkingarea">
        <lane id=":1771199559_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.52" width="4.00" shape="934.14,463.54 935.40,461.98 937.99,461.53 939.70,462.56 938.93,463.61 938.09,464.31 937.20,464.65 936.24,464.63 935.22,464.26"/>
    </edge>
    <edge id=":1771199559_w1" function="walkingarea">
        <lane id=":1771199559_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.25" width="4.00" shape="945.18,465.87 946.89,466.90 946.53,471.32 945.21,472.83 944.44,471.96 943.98,470.98 943.82,469.88 943.97,468.66 944.42,467.32"/>
    </edge>
    <edge id=":1771199559_w2" function="walkingarea">
        <lane id=":1771199559_w2_0" index="0" allow="pedestrian" speed="1.00" length="14.17" width="2.00" shape="940.99,477.64 939.68,479.15 928.85,470.06 930.11,468.51"/>
    </edge>
    <edge id=":1778997184_0" function="internal">
        <lane id=":1778997184_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.30" shape="695.92,583.05 695.84,583.32"/>
        <lane id=":1778997184_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.30" shape="698.97,584.04 698.87,584.35"/>
    </edge>
    <edge id=":1778997184_w0" function="walkingarea">
        <lane id=":1778997184_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.24" width="2.00" shape="694.32,582.80 692.43,582.15 692.50,581.94 694.40,582.56"/>
    </edge>
    <edge id=":1778997188_0" function="internal">
        <lane id=":1778997188_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.25" shape="753.60,673.27 753.32,673.18"/>
        <lane id=":1778997188_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.25" shape="752.48,676.27 752.28,676.20"/>
    </edge>
    <edge id=":1778997188_w0" function="walkingarea">
        <lane id=":1778997188_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.36" width="2.00" shape="753.84,671.66 754.48,669.77 754.85,669.90 754.15,671.77"/>
    </edge>
    <edge id=":1835408176_0" function="internal">
        <lane id=":1835408176_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.13" shape="567.97,807.40 565.21,798.70"/>
    </edge>
    <edge id=":1835408176_1" function="internal">
        <lane id=":1835408176_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.13" shape="562.16,799.67 564.92,808.37"/>
    </edge>
    <edge id=":1835408176_c0" function="crossing" crossingEdges="-8034799#2 8034799#2">
        <lane id=":1835408176_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="562.79,806.95 568.89,805.01"/>
    </edge>
    <edge id=":1835408176_w0" function="walkingarea">
        <lane id=":1835408176_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.44" width="4.00" shape="566.74,798.22 568.65,797.61 572.48,798.97 572.55,802.17 572.62,805.37 571.41,806.31 569.50,806.92 568.29,803.10"/>
    </edge>
    <edge id=":1835408176_w1" function="walkingarea">
        <lane id=":1835408176_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.19" width="4.00" shape="562.19,805.04 563.40,808.85 561.49,809.46 558.73,800.76 560.64,800.15"/>
    </edge>
    <edge id=":1881108785_w0" function="walkingarea">
        <lane id=":1881108785_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="671.96,341.67 671.19,338.56 672.73,344.78 671.96,341.67"/>
    </edge>
    <edge id=":1881838954_0" function="internal">
        <lane id=":1881838954_0_0" index="0" allow="rail_electric" speed="83.33" length="0.28" shape="306.08,936.20 305.80,936.17"/>
    </edge>
    <edge id=":1894312954_0" function="internal">
        <lane id=":1894312954_0_0" index="0" allow="delivery" speed="5.56" length="6.72" shape="363.27,515.36 361.59,508.85"/>
    </edge>
    <edge id=":1894312954_1" function="internal">
        <lane id=":1894312954_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="363.27,515.36 362.22,514.37 361.35,514.15 360.66,514.72 360.14,516.06"/>
    </edge>
    <edge id=":1894312954_2" function="internal">
        <lane id=":1894312954_2_0" index="0" allow="delivery" speed="5.56" length="6.46" shape="358.54,509.81 360.14,516.06"/>
    </edge>
    <edge id=":1894312954_3" function="internal">
        <lane id=":1894312954_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="358.54,509.81 359.66,510.72 360.54,510.86 361.19,510.24 361.59,508.85"/>
    </edge>
    <edge id=":1894312954_w0" function="walkingarea">
        <lane id=":1894312954_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="355.24,515.07 355.12,511.87 354.99,508.67"/>
    </edge>
    <edge id=":21613360_0" function="internal">
        <lane id=":21613360_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.30" shape="185.94,630.63 185.64,630.60"/>
        <lane id=":21613360_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.30" shape="185.67,633.82 185.36,633.79"/>
    </edge>
    <edge id=":21613360_w0" function="walkingarea">
        <lane id=":21613360_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.28" width="2.00" shape="185.79,629.01 185.96,627.02 186.24,627.04 186.07,629.03"/>
    </edge>
    <edge id=":247378375_0" function="internal">
        <lane id=":247378375_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="548.69,1085.68 549.49,1086.88 550.29,1087.28 551.09,1086.88 551.89,1085.68"/>
    </edge>
    <edge id=":247378375_w0" function="walkingarea">
        <lane id=":247378375_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="553.49,1085.68 555.49,1085.68 545.09,1085.68 547.09,1085.68"/>
    </edge>
    <edge id=":247378385_0" function="internal">
        <lane id=":247378385_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.41" shape="569.69,856.63 555.42,854.67"/>
    </edge>
    <edge id=":247378385_1" function="internal">
        <lane id=":247378385_1_0" index="0" disallow="pedestrian" speed="7.84" length="15.74" shape="569.69,856.63 565.24,856.72 562.19,858.27 560.54,861.26 560.28,865.71"/>
    </edge>
    <edge id=":247378385_2" function="internal">
        <lane id=":247378385_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="569.69,856.63 568.41,857.27 567.91,858.02 568.21,858.86 569.31,859.80"/>
    </edge>
    <edge id=":247378385_3" function="internal">
        <lane id=":247378385_3_0" index="0" disallow="pedestrian" speed="6.31" length="5.48" shape="563.47,865.43 563.63,862.68 564.66,860.82 565.19,860.55"/>
    </edge>
    <edge id=":247378385_4" function="internal">
        <lane id=":247378385_4_0" index="0" disallow="pedestrian" speed="8.93" length="14.60" shape="563.47,865.43 562.66,861.15 561.05,857.93 558.63,855.77 555.42,854.67"/>
    </edge>
    <edge id=":247378385_5" function="internal">
        <lane id=":247378385_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="563.47,865.43 562.57,864.31 561.74,863.98 560.98,864.44 560.28,865.71"/>
    </edge>
    <edge id=":247378385_9" function="internal">
        <lane id=":247378385_9_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="565.19,860.55 566.55,859.86 569.31,859.80"/>
    </edge>
    <edge id=":247378385_6" function="internal">
        <lane id=":247378385_6_0" index="0" disallow="pedestrian" speed="7.59" length="10.32" shape="554.92,857.83 557.04,858.60 558.64,860.18 559.72,862.54 560.28,865.71"/>
    </edge>
    <edge id=":247378385_7" function="internal">
        <lane id=":247378385_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.53" shape="554.92,857.83 569.31,859.80"/>
    </edge>
    <edge id=":247378385_8" function="internal">
        <lane id=":247378385_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="554.92,857.83 556.23,857.23 556.75,856.50 556.48,855.65 555.42,854.67"/>
    </edge>
    <edge id=":247378385_c0" function="crossing" crossingEdges="-206498911#0 206498911#0">
        <lane id=":247378385_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="567.13,861.15 567.90,854.80"/>
    </edge>
    <edge id=":247378385_c1" function="crossing" crossingEdges="206498911#1 -206498911#1">
        <lane id=":247378385_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="557.64,853.40 556.64,859.72"/>
    </edge>
    <edge id=":247378385_w0" function="walkingarea">
        <lane id=":247378385_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.98" width="4.00" shape="559.62,853.71 555.67,853.09 555.98,851.11 570.13,853.05 569.89,855.04 565.92,854.55"/>
    </edge>
    <edge id=":247378385_w1" function="walkingarea">
        <lane id=":247378385_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.50" width="4.00" shape="569.11,861.39 568.87,863.38 567.06,865.13 565.06,865.30 565.07,863.95 565.35,862.89 565.89,862.10 566.70,861.59 567.77,861.35"/>
    </edge>
    <edge id=":247378385_w2" function="walkingarea">
        <lane id=":247378385_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.97" width="4.00" shape="558.69,865.84 556.70,866.01 554.35,861.38 554.66,859.41 555.75,859.74 556.68,860.37 557.43,861.30 558.02,862.52 558.44,864.03"/>
    </edge>
    <edge id=":260700116_w0" function="walkingarea">
        <lane id=":260700116_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.29" width="3.20" shape="634.46,360.01 637.57,360.75 639.86,367.94 640.49,371.07 640.64,371.04 641.26,374.18 639.03,377.15 635.98,376.20 636.37,373.52 635.90,371.50 634.98,369.81 634.02,368.11 633.45,366.06"/>
    </edge>
    <edge id=":260700116_w1" function="walkingarea">
        <lane id=":260700116_w1_0" index="0" allow="pedestrian" speed="1.00" length="8.54" width="3.20" shape="635.98,376.20 632.92,375.25 626.44,371.72 627.37,368.66 628.30,365.59 630.56,362.60 633.67,363.34 634.09,363.42 634.55,366.00 635.42,368.16 636.24,370.31 636.57,372.85"/>
    </edge>
    <edge id=":260700545_0" function="internal">
        <lane id=":260700545_0_0" index="0" allow="delivery" speed="5.56" length="6.64" shape="529.38,778.33 527.56,778.93 526.21,778.99 524.85,778.65 522.96,778.09"/>
    </edge>
    <edge id=":260700545_1" function="internal">
        <lane id=":260700545_1_0" index="0" allow="delivery" speed="5.56" length="8.76" shape="529.38,778.33 527.78,779.27 526.38,780.71 525.17,782.64 524.15,785.05"/>
    </edge>
    <edge id=":260700545_2" function="internal">
        <lane id=":260700545_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="529.38,778.33 528.57,779.53 528.51,780.42 529.19,781.00 530.60,781.28"/>
    </edge>
    <edge id=":260700545_3" function="internal">
        <lane id=":260700545_3_0" index="0" allow="delivery" speed="5.56" length="6.07" shape="527.17,786.10 527.91,784.31 528.72,782.91 529.62,781.90 530.60,781.28"/>
    </edge>
    <edge id=":260700545_4" function="internal">
        <lane id=":260700545_4_0" index="0" allow="delivery" speed="5.56" length="10.50" shape="527.17,786.10 527.73,783.25 527.21,780.97 525.62,779.24 522.96,778.09"/>
    </edge>
    <edge id=":260700545_5" function="internal">
        <lane id=":260700545_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="527.17,786.10 526.81,784.71 526.19,784.07 525.30,784.18 524.15,785.05"/>
    </edge>
    <edge id=":260700545_6" function="internal">
        <lane id=":260700545_6_0" index="0" allow="delivery" speed="4.97" length="5.08" shape="522.11,781.17 523.40,781.73 524.17,782.57 524.42,783.67 524.15,785.05"/>
    </edge>
    <edge id=":260700545_7" function="internal">
        <lane id=":260700545_7_0" index="0" allow="delivery" speed="5.56" length="8.78" shape="522.11,781.17 524.61,781.89 526.42,782.26 528.20,782.11 530.60,781.28"/>
    </edge>
    <edge id=":260700545_8" function="internal">
        <lane id=":260700545_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="522.11,781.17 523.48,780.72 524.08,780.05 523.90,779.17 522.96,778.09"/>
    </edge>
    <edge id=":260700546_0" function="internal">
        <lane id=":260700546_0_0" index="0" allow="delivery" speed="5.69" length="6.73" shape="515.13,843.07 514.61,845.26 513.80,846.75 512.68,847.54 511.28,847.64"/>
    </edge>
    <edge id=":260700546_1" function="internal">
        <lane id=":260700546_1_0" index="0" allow="delivery" speed="6.95" length="11.82" shape="515.13,843.07 514.99,846.74 515.76,849.50 517.46,851.35 520.06,852.29"/>
    </edge>
    <edge id=":260700546_2" function="internal">
        <lane id=":260700546_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="515.13,843.07 515.75,844.37 516.48,844.88 517.33,844.60 518.30,843.53"/>
    </edge>
    <edge id=":260700546_3" function="internal">
        <lane id=":260700546_3_0" index="0" allow="delivery" speed="5.75" length="2.59" shape="520.57,849.13 519.29,848.60 518.58,847.61"/>
    </edge>
    <edge id=":260700546_4" function="internal">
        <lane id=":260700546_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.41" shape="520.57,849.13 511.28,847.64"/>
    </edge>
    <edge id=":260700546_7" function="internal">
        <lane id=":260700546_7_0" index="0" allow="delivery" speed="5.75" length="4.15" shape="518.58,847.61 518.49,847.49 518.16,845.80 518.30,843.53"/>
    </edge>
    <edge id=":260700546_5" function="internal">
        <lane id=":260700546_5_0" index="0" disallow="pedestrian" speed="8.33" length="9.42" shape="510.76,850.80 520.06,852.29"/>
    </edge>
    <edge id=":260700546_6" function="internal">
        <lane id=":260700546_6_0" index="0" allow="delivery" speed="6.95" length="3.00" shape="510.76,850.80 513.61,850.73 513.74,850.65"/>
    </edge>
    <edge id=":260700546_8" function="internal">
        <lane id=":260700546_8_0" index="0" allow="delivery" speed="6.95" length="8.91" shape="513.74,850.65 515.81,849.49 517.37,847.09 518.30,843.53"/>
    </edge>
    <edge id=":260700546_c0" function="crossing" crossingEdges="-103268088#1 103268088#1">
        <lane id=":260700546_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="519.59,845.74 513.26,844.82"/>
    </edge>
    <edge id=":260700546_c1" function="crossing" crossingEdges="-206498911#1 206498911#1">
        <lane id=":260700546_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="517.84,853.55 518.84,847.23"/>
    </edge>
    <edge id=":260700546_c2" function="crossing" crossingEdges="206498911#2 -206498911#2">
        <lane id=":260700546_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="513.50,846.38 512.48,852.70"/>
    </edge>
    <edge id=":260700546_w0" function="walkingarea">
        <lane id=":260700546_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.84" width="4.00" shape="519.88,843.76 521.13,845.57 520.82,847.55 520.39,847.38 520.07,847.02 519.86,846.48 519.75,845.76 519.76,844.85"/>
    </edge>
    <edge id=":260700546_w1" function="walkingarea">
        <lane id=":260700546_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.72" width="4.00" shape="515.86,853.24 519.81,853.87 519.50,855.84 510.19,854.35 510.51,852.38 514.46,853.01"/>
    </edge>
    <edge id=":260700546_w2" function="walkingarea">
        <lane id=":260700546_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="511.53,846.06 511.85,844.08 513.55,842.84 513.35,843.89 513.10,844.74 512.79,845.38 512.43,845.81 512.01,846.04"/>
    </edge>
    <edge id=":26153672_0" function="internal">
        <lane id=":26153672_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.30" shape="1335.29,886.90 1335.08,886.86"/>
        <lane id=":26153672_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.30" shape="1334.81,890.06 1334.42,889.99"/>
    </edge>
    <edge id=":26153672_w0" function="walkingarea">
        <lane id=":26153672_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="2.00" shape="1335.42,885.30 1335.83,883.34 1335.53,885.32"/>
    </edge>
    <edge id=":26153898_0" function="internal">
        <lane id=":26153898_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="170.60,792.61 169.28,793.21 168.76,793.93 169.03,794.79 170.08,795.77"/>
    </edge>
    <edge id=":26153898_w0" function="walkingarea">
        <lane id=":26153898_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="169.83,797.35 169.51,799.32 171.17,789.06 170.85,791.03"/>
    </edge>
    <edge id=":26154191_0" function="internal">
        <lane id=":26154191_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="542.70,188.74 542.81,187.30 542.43,186.49 541.55,186.31 540.18,186.76"/>
    </edge>
    <edge id=":26154191_w0" function="walkingarea">
        <lane id=":26154191_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="538.92,185.78 537.35,184.54 545.53,190.96 543.96,189.72"/>
    </edge>
    <edge id=":26154200_0" function="internal">
        <lane id=":26154200_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.25" shape="703.14,537.64 707.62,525.16"/>
        <lane id=":26154200_0_1" index="1" disallow="pedestrian" speed="13.89" length="13.25" shape="700.13,536.55 704.60,524.09"/>
    </edge>
    <edge id=":26154200_2" function="internal">
        <lane id=":26154200_2_0" index="0" disallow="pedestrian" speed="6.30" length="9.04" shape="700.13,536.55 700.65,534.09 700.21,532.13 698.84,530.67 696.51,529.71"/>
    </edge>
    <edge id=":26154200_c0" function="crossing" crossingEdges="29136063#2">
        <lane id=":26154200_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="708.46,527.58 702.42,525.44"/>
    </edge>
    <edge id=":26154200_w0" function="walkingarea">
        <lane id=":26154200_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.94" width="4.00" shape="707.79,529.47 709.12,525.70 711.01,526.37 706.53,538.87 704.65,538.19"/>
    </edge>
    <edge id=":26154200_w1" function="walkingarea">
        <lane id=":26154200_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.55" width="4.00" shape="696.91,528.16 697.40,526.22 703.09,523.56 702.36,525.26 701.51,526.59 700.54,527.54 699.45,528.12 698.24,528.33"/>
    </edge>
    <edge id=":26155586_0" function="internal">
        <lane id=":26155586_0_0" index="0" disallow="pedestrian" speed="13.89" length="7.45" shape="620.97,914.71 620.46,916.79 619.44,918.13 618.56,919.44 618.49,921.48"/>
    </edge>
    <edge id=":26155586_1" function="internal">
        <lane id=":26155586_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.06" shape="621.62,920.83 620.70,918.84 619.39,917.77 618.11,916.69 617.33,914.67"/>
        <lane id=":26155586_1_1" index="1" disallow="pedestrian" speed="13.89" length="9.06" shape="621.62,920.83 620.12,918.53 617.74,917.76 615.42,916.97 614.09,914.64"/>
    </edge>
    <edge id=":26155586_c0" function="crossing" crossingEdges="4314834#0">
        <lane id=":26155586_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.42" width="4.00" shape="619.19,916.43 612.79,916.84"/>
    </edge>
    <edge id=":26155586_c1" function="crossing" crossingEdges="206498903">
        <lane id=":26155586_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="625.74,916.77 619.34,916.69"/>
    </edge>
    <edge id=":26155586_c2" function="crossing" crossingEdges="-108892340#1 108892340#1">
        <lane id=":26155586_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="616.52,919.85 622.78,918.55"/>
    </edge>
    <edge id=":26155586_w0" function="walkingarea">
        <lane id=":26155586_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.67" width="4.00" shape="619.06,914.43 620.95,914.56 617.37,914.67 617.37,914.67 619.37,914.70 619.35,915.45 619.30,915.88 619.24,916.00 619.15,915.80 619.04,915.29"/>
    </edge>
    <edge id=":26155586_w1" function="walkingarea">
        <lane id=":26155586_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.19" width="4.00" shape="625.77,914.77 625.15,920.10 623.19,920.51 623.16,919.23 623.57,918.35 624.22,917.66 624.94,916.97 625.52,916.07"/>
    </edge>
    <edge id=":26155586_w2" function="walkingarea">
        <lane id=":26155586_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.36" width="4.00" shape="616.92,921.81 614.97,922.22 612.66,914.84 612.98,916.51 613.72,917.58 614.62,918.35 615.54,919.12 616.35,920.18"/>
    </edge>
    <edge id=":26189946_0" function="internal">
        <lane id=":26189946_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1155.55,1080.81 1156.94,1080.43 1157.57,1079.79 1157.44,1078.91 1156.55,1077.77"/>
    </edge>
    <edge id=":26189946_w0" function="walkingarea">
        <lane id=":26189946_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1157.06,1076.25 1157.68,1074.35 1154.42,1084.23 1155.04,1082.33"/>
    </edge>
    <edge id=":26189950_0" function="internal">
        <lane id=":26189950_0_0" index="0" allow="delivery" speed="6.95" length="4.42" shape="756.37,951.73 755.46,951.47 754.16,950.42 752.94,949.09"/>
    </edge>
    <edge id=":26189950_1" function="internal">
        <lane id=":26189950_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.72" shape="756.37,951.73 746.91,953.93"/>
    </edge>
    <edge id=":26189950_7" function="internal">
        <lane id=":26189950_7_0" index="0" allow="delivery" speed="6.95" length="4.00" shape="752.94,949.09 752.48,948.59 750.42,945.99"/>
    </edge>
    <edge id=":26189950_2" function="internal">
        <lane id=":26189950_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.48" shape="747.69,957.03 756.93,954.88"/>
    </edge>
    <edge id=":26189950_3" function="internal">
        <lane id=":26189950_3_0" index="0" allow="delivery" speed="6.95" length="3.80" shape="747.69,957.03 751.19,955.53"/>
    </edge>
    <edge id=":26189950_8" function="internal">
        <lane id=":26189950_8_0" index="0" allow="delivery" speed="6.95" length="10.80" shape="751.19,955.53 751.34,955.46 753.01,953.10 752.70,949.94 750.42,945.99"/>
    </edge>
    <edge id=":26189950_4" function="internal">
        <lane id=":26189950_4_0" index="0" allow="delivery" speed="5.42" length="7.76" shape="747.86,947.91 749.17,950.11 749.45,951.84 748.69,953.12 746.91,953.93"/>
    </edge>
    <edge id=":26189950_5" function="internal">
        <lane id=":26189950_5_0" index="0" allow="delivery" speed="6.95" length="11.84" shape="747.86,947.91 750.56,951.18 752.97,953.44 755.09,954.67 756.93,954.88"/>
    </edge>
    <edge id=":26189950_6" function="internal">
        <lane id=":26189950_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="747.86,947.91 749.22,948.39 750.10,948.23 750.50,947.43 750.42,945.99"/>
    </edge>
    <edge id=":26189950_c0" function="crossing" crossingEdges="-7782975#3 7782975#3">
        <lane id=":26189950_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="755.24,956.80 754.12,950.50"/>
    </edge>
    <edge id=":26189950_c1" function="crossing" crossingEdges="7782975#4 -7782975#4">
        <lane id=":26189950_c1_0" index="0" allow="pedestrian" speed="1.00" length="7.97" width="4.00" shape="748.46,951.89 746.34,959.57"/>
    </edge>
    <edge id=":26189950_c2" function="crossing" crossingEdges="26562389#0 -26562389#0">
        <lane id=":26189950_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="752.90,946.62 747.78,950.47"/>
    </edge>
    <edge id=":26189950_w0" function="walkingarea">
        <lane id=":26189950_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.42" width="4.00" shape="751.69,945.02 755.74,948.18 756.09,950.15 755.47,949.89 754.65,949.08 753.75,947.95 752.88,946.75 752.16,945.69"/>
    </edge>
    <edge id=":26189950_w1" function="walkingarea">
        <lane id=":26189950_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.92" width="4.00" shape="753.27,957.15 757.20,956.46 757.55,958.43 748.69,960.49 747.97,958.62 744.41,959.04 748.27,960.10"/>
    </edge>
    <edge id=":26189950_w2" function="walkingarea">
        <lane id=":26189950_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.86" width="4.00" shape="746.53,951.36 746.52,952.38 746.03,950.44 746.58,948.87 747.19,949.78 747.55,950.57 747.67,951.21 747.53,951.73 747.15,952.12"/>
    </edge>
    <edge id=":26193288_0" function="internal">
        <lane id=":26193288_0_0" index="0" allow="rail_urban" speed="5.38" length="7.12" shape="770.33,344.68 771.21,343.13 772.46,342.47 774.08,342.69 776.08,343.80"/>
        <lane id=":26193288_0_1" index="1" allow="rail_urban" speed="7.12" length="13.44" shape="767.31,343.63 769.01,340.47 771.35,339.01 774.32,339.25 777.93,341.19"/>
    </edge>
    <edge id=":26193288_2" function="internal">
        <lane id=":26193288_2_0" index="0" allow="rail_urban" speed="27.78" length="11.37" shape="766.82,337.17 776.08,343.80"/>
        <lane id=":26193288_2_1" index="1" allow="rail_urban" speed="27.78" length="11.37" shape="768.70,334.58 777.93,341.19"/>
    </edge>
    <edge id=":264778809_0" function="internal">
        <lane id=":264778809_0_0" index="0" allow="delivery" speed="6.03" length="7.04" shape="549.72,470.07 547.26,469.82 545.48,469.25 544.37,468.36 543.94,467.15"/>
    </edge>
    <edge id=":264778809_1" function="internal">
        <lane id=":264778809_1_0" index="0" allow="delivery" speed="6.95" length="12.43" shape="549.72,470.07 545.89,470.38 543.23,471.61 541.73,473.74 541.39,476.77"/>
    </edge>
    <edge id=":264778809_2" function="internal">
        <lane id=":264778809_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="549.72,470.07 548.49,470.83 548.07,471.62 548.44,472.43 549.62,473.26"/>
    </edge>
    <edge id=":264778809_3" function="internal">
        <lane id=":264778809_3_0" index="0" allow="delivery" speed="5.61" length="2.71" shape="544.58,476.56 544.81,475.06 545.59,474.16"/>
    </edge>
    <edge id=":264778809_4" function="internal">
        <lane id=":264778809_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.43" shape="544.58,476.56 543.94,467.15"/>
    </edge>
    <edge id=":264778809_7" function="internal">
        <lane id=":264778809_7_0" index="0" allow="delivery" speed="5.61" length="4.21" shape="545.59,474.16 545.72,474.01 547.33,473.41 549.62,473.26"/>
    </edge>
    <edge id=":264778809_5" function="internal">
        <lane id=":264778809_5_0" index="0" disallow="pedestrian" speed="8.33" length="9.43" shape="540.75,467.36 541.39,476.77"/>
    </edge>
    <edge id=":264778809_6" function="internal">
        <lane id=":264778809_6_0" index="0" allow="delivery" speed="6.95" length="2.73" shape="540.75,467.36 541.45,469.85 541.55,469.96"/>
    </edge>
    <edge id=":264778809_8" function="internal">
        <lane id=":264778809_8_0" index="0" allow="delivery" speed="6.95" length="9.06" shape="541.55,469.96 543.16,471.66 545.88,472.80 549.62,473.26"/>
    </edge>
    <edge id=":264778809_c0" function="crossing" crossingEdges="24396404 -24396404">
        <lane id=":264778809_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="547.57,474.80 547.77,468.40"/>
    </edge>
    <edge id=":264778809_c1" function="crossing" crossingEdges="33070760#3 -33070760#3">
        <lane id=":264778809_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="539.66,474.89 546.04,474.45"/>
    </edge>
    <edge id=":264778809_c2" function="crossing" crossingEdges="-33070760#2 33070760#2">
        <lane id=":264778809_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="545.67,469.03 539.29,469.47"/>
    </edge>
    <edge id=":264778809_w0" function="walkingarea">
        <lane id=":264778809_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.81" width="4.00" shape="549.57,474.86 548.17,476.31 546.18,476.45 546.24,475.93 546.50,475.52 546.97,475.21 547.63,474.99 548.50,474.88"/>
    </edge>
    <edge id=":264778809_w1" function="walkingarea">
        <lane id=":264778809_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.72" width="4.00" shape="539.52,472.89 539.79,476.88 537.80,477.02 537.16,467.60 539.15,467.47 539.42,471.46"/>
    </edge>
    <edge id=":264778809_w2" function="walkingarea">
        <lane id=":264778809_w2_0" index="0" allow="pedestrian" speed="1.00" length="2.10" width="4.00" shape="545.54,467.04 547.54,466.90 549.76,468.47 548.50,468.39 547.46,468.25 546.64,468.05 546.05,467.78 545.68,467.44"/>
    </edge>
    <edge id=":264778811_0" function="internal">
        <lane id=":264778811_0_0" index="0" allow="delivery" speed="5.78" length="6.71" shape="584.50,514.68 584.18,516.92 583.53,518.52 582.54,519.47 581.23,519.76"/>
    </edge>
    <edge id=":264778811_1" function="internal">
        <lane id=":264778811_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="584.50,514.68 585.22,515.92 586.00,516.37 586.82,516.02 587.69,514.87"/>
    </edge>
    <edge id=":264778811_2" function="internal">
        <lane id=":264778811_2_0" index="0" allow="delivery" speed="5.70" length="2.50" shape="590.48,520.14 589.15,519.74 588.40,518.92"/>
    </edge>
    <edge id=":264778811_3" function="internal">
        <lane id=":264778811_3_0" index="0" disallow="pedestrian" speed="8.33" length="9.26" shape="590.48,520.14 581.23,519.76"/>
    </edge>
    <edge id=":264778811_4" function="internal">
        <lane id=":264778811_4_0" index="0" allow="delivery" speed="5.70" length="4.19" shape="588.40,518.92 588.24,518.73 587.75,517.11 587.69,514.87"/>
    </edge>
    <edge id=":264778811_c0" function="crossing" crossingEdges="-24396404 24396404">
        <lane id=":264778811_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="589.17,516.96 582.78,516.58"/>
    </edge>
    <edge id=":264778811_w0" function="walkingarea">
        <lane id=":264778811_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.58" width="4.00" shape="589.29,514.96 590.70,516.55 590.58,518.55 590.12,518.42 589.77,518.11 589.51,517.61 589.34,516.91 589.27,516.03"/>
    </edge>
    <edge id=":264778811_w1" function="walkingarea">
        <lane id=":264778811_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.61" width="4.00" shape="581.26,518.16 581.30,516.16 582.90,514.58 582.80,515.68 582.62,516.58 582.38,517.28 582.08,517.78 581.70,518.07"/>
    </edge>
    <edge id=":266777507_0" function="internal">
        <lane id=":266777507_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="1137.13,608.26 1134.61,606.63"/>
    </edge>
    <edge id=":266777507_1" function="internal">
        <lane id=":266777507_1_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="1137.13,608.26 1137.13,608.26"/>
    </edge>
    <edge id=":266777507_2" function="internal">
        <lane id=":266777507_2_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="1137.13,608.26 1135.69,608.28"/>
    </edge>
    <edge id=":266777507_9" function="internal">
        <lane id=":266777507_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="1135.69,608.28 1134.92,608.74 1134.82,609.62 1135.39,610.95"/>
    </edge>
    <edge id=":266777507_3" function="internal">
        <lane id=":266777507_3_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="1132.87,609.32 1135.39,610.95"/>
    </edge>
    <edge id=":266777507_4" function="internal">
        <lane id=":266777507_4_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="1132.87,609.32 1135.39,610.95"/>
    </edge>
    <edge id=":266777507_5" function="internal">
        <lane id=":266777507_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1132.87,609.32 1134.31,609.30 1135.08,608.84 1135.18,607.96 1134.61,606.63"/>
    </edge>
    <edge id=":266777507_6" function="internal">
        <lane id=":266777507_6_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="1132.87,609.32 1135.39,610.95"/>
    </edge>
    <edge id=":266777507_7" function="internal">
        <lane id=":266777507_7_0" index="0" allow="rail_urban" speed="27.78" length="3.00" shape="1134.61,606.63 1137.13,608.26"/>
    </edge>
    <edge id=":266777507_8" function="internal">
        <lane id=":266777507_8_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="1134.61,606.63 1134.61,606.63"/>
    </edge>
    <edge id=":266777507_w0" function="walkingarea">
        <lane id=":266777507_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.01" width="2.00" shape="1135.47,605.29 1136.56,603.61 1139.09,605.24 1138.00,606.92"/>
    </edge>
    <edge id=":266777507_w1" function="walkingarea">
        <lane id=":266777507_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.99" width="2.00" shape="1134.52,612.29 1133.43,613.97 1130.92,612.35 1132.01,610.67"/>
    </edge>
    <edge id=":269964106_0" function="internal">
        <lane id=":269964106_0_0" index="0" disallow="pedestrian" speed="8.39" length="8.56" shape="788.79,943.69 787.23,946.80 785.10,948.92 783.19,949.74"/>
    </edge>
    <edge id=":269964106_1" function="internal">
        <lane id=":269964106_1_0" index="0" disallow="pedestrian" speed="11.11" length="17.33" shape="788.79,943.69 783.37,960.15"/>
    </edge>
    <edge id=":269964106_2" function="internal">
        <lane id=":269964106_2_0" index="0" disallow="pedestrian" speed="8.20" length="3.66" shape="788.79,943.69 788.21,947.30"/>
    </edge>
    <edge id=":269964106_3" function="internal">
        <lane id=":269964106_3_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="788.79,943.69 789.14,945.09"/>
    </edge>
    <edge id=":269964106_16" function="internal">
        <lane id=":269964106_16_0" index="0" disallow="pedestrian" speed="8.39" length="4.14" shape="783.19,949.74 782.40,950.07 779.13,950.24"/>
    </edge>
    <edge id=":269964106_17" function="internal">
        <lane id=":269964106_17_0" index="0" disallow="pedestrian" speed="8.20" length="11.50" shape="788.21,947.30 789.23,950.36 791.85,952.86 796.07,954.81"/>
    </edge>
    <edge id=":269964106_18" function="internal">
        <lane id=":269964106_18_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="789.14,945.09 789.76,945.73 790.65,945.62 791.80,944.76"/>
    </edge>
    <edge id=":269964106_4" function="internal">
        <lane id=":269964106_4_0" index="0" disallow="pedestrian" speed="6.26" length="10.03" shape="796.28,951.56 793.48,950.98 791.79,949.64 791.24,947.57 791.80,944.76"/>
    </edge>
    <edge id=":269964106_5" function="internal">
        <lane id=":269964106_5_0" index="0" disallow="pedestrian" speed="8.33" length="17.21" shape="796.28,951.56 779.13,950.24"/>
    </edge>
    <edge id=":269964106_6" function="internal">
        <lane id=":269964106_6_0" index="0" disallow="pedestrian" speed="8.33" length="16.92" shape="796.28,951.56 791.68,951.86 788.00,953.38 785.23,956.15 783.37,960.15"/>
    </edge>
    <edge id=":269964106_7" function="internal">
        <lane id=":269964106_7_0" index="0" disallow="pedestrian" speed="3.79" length="4.75" shape="796.28,951.56 795.01,952.30 794.55,953.08 794.90,953.92 796.07,954.81"/>
    </edge>
    <edge id=":269964106_8" function="internal">
        <lane id=":269964106_8_0" index="0" disallow="pedestrian" speed="7.65" length="8.76" shape="786.44,961.08 788.01,957.46 790.15,955.21 791.78,954.67"/>
    </edge>
    <edge id=":269964106_9" function="internal">
        <lane id=":269964106_9_0" index="0" disallow="pedestrian" speed="11.11" length="17.18" shape="786.44,961.08 791.80,944.76"/>
    </edge>
    <edge id=":269964106_10" function="internal">
        <lane id=":269964106_10_0" index="0" disallow="pedestrian" speed="7.85" length="4.25" shape="786.44,961.08 787.07,956.88"/>
    </edge>
    <edge id=":269964106_11" function="internal">
        <lane id=":269964106_11_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="786.44,961.08 786.02,959.70"/>
    </edge>
    <edge id=":269964106_19" function="internal">
        <lane id=":269964106_19_0" index="0" disallow="pedestrian" speed="7.65" length="4.38" shape="791.78,954.67 792.83,954.33 796.07,954.81"/>
    </edge>
    <edge id=":269964106_20" function="internal">
        <lane id=":269964106_20_0" index="0" disallow="pedestrian" speed="7.85" length="11.47" shape="787.07,956.88 787.10,956.68 786.11,953.42 783.45,951.27 779.13,950.24"/>
    </edge>
    <edge id=":269964106_21" function="internal">
        <lane id=":269964106_21_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="786.02,959.70 785.37,959.08 784.49,959.23 783.37,960.15"/>
    </edge>
    <edge id=":269964106_12" function="internal">
        <lane id=":269964106_12_0" index="0" disallow="pedestrian" speed="6.31" length="9.75" shape="778.84,953.43 781.52,954.06 783.17,955.40 783.79,957.43 783.37,960.15"/>
    </edge>
    <edge id=":269964106_13" function="internal">
        <lane id=":269964106_13_0" index="0" disallow="pedestrian" speed="8.33" length="17.40" shape="778.84,953.43 784.01,953.59 787.61,953.39 791.13,953.55 796.07,954.81"/>
    </edge>
    <edge id=":269964106_14" function="internal">
        <lane id=":269964106_14_0" index="0" disallow="pedestrian" speed="9.62" length="16.97" shape="778.84,953.43 783.24,953.21 786.87,951.69 789.73,948.88 791.80,944.76"/>
    </edge>
    <edge id=":269964106_15" function="internal">
        <lane id=":269964106_15_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="778.84,953.43 780.11,952.74 780.58,951.98 780.25,951.15 779.13,950.24"/>
    </edge>
    <edge id=":269964106_c0" function="crossing" crossingEdges="38167738#0 -38167738#0">
        <lane id=":269964106_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="792.64,947.18 786.61,945.04"/>
    </edge>
    <edge id=":269964106_c1" function="crossing" crossingEdges="-7782975#2 7782975#2">
        <lane id=":269964106_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.08" width="4.00" shape="793.66,955.70 794.41,949.67"/>
    </edge>
    <edge id=":269964106_c2" function="crossing" crossingEdges="-25068137 25068137">
        <lane id=":269964106_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="782.42,957.77 788.55,959.62"/>
    </edge>
    <edge id=":269964106_c3" function="crossing" crossingEdges="7782975#3 -7782975#3">
        <lane id=":269964106_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="781.26,948.83 780.69,955.20"/>
    </edge>
    <edge id=":269964106_w0" function="walkingarea">
        <lane id=":269964106_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.85" width="4.00" shape="779.27,948.65 779.45,946.66 785.39,942.49 787.28,943.15 786.46,944.98 785.44,946.44 784.21,947.54 782.77,948.27 781.13,948.64"/>
    </edge>
    <edge id=":269964106_w1" function="walkingarea">
        <lane id=":269964106_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.29" width="4.00" shape="793.31,945.29 795.20,945.96 796.52,947.97 796.39,949.97 795.02,949.75 793.99,949.32 793.30,948.65 792.96,947.76 792.97,946.64"/>
    </edge>
    <edge id=":269964106_w2" function="walkingarea">
        <lane id=":269964106_w2_0" index="0" allow="pedestrian" speed="1.00" length="5.86" width="4.00" shape="795.65,955.94 796.21,956.55 795.57,958.44 789.88,962.12 787.97,961.54 788.77,959.44 789.76,957.83 790.93,956.72 792.29,956.10 793.83,955.97"/>
    </edge>
    <edge id=":269964106_w3" function="walkingarea">
        <lane id=":269964106_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.34" width="4.00" shape="781.84,959.69 779.93,959.11 778.51,957.01 778.69,955.02 780.01,955.26 781.02,955.72 781.70,956.39 782.07,957.27 782.11,958.37"/>
    </edge>
    <edge id=":269964108_0" function="internal">
        <lane id=":269964108_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="740.44,1086.28 740.77,1087.69 741.37,1088.35 742.26,1088.26 743.44,1087.42"/>
    </edge>
    <edge id=":269964108_w0" function="walkingarea">
        <lane id=":269964108_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="744.93,1087.98 746.80,1088.69 737.08,1085.01 738.95,1085.72"/>
    </edge>
    <edge id=":269964113_0" function="internal">
        <lane id=":269964113_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.31" shape="957.67,485.11 946.54,476.12"/>
    </edge>
    <edge id=":269964113_1" function="internal">
        <lane id=":269964113_1_0" index="0" disallow="pedestrian" speed="7.83" length="4.22" shape="957.67,485.11 953.98,483.05"/>
    </edge>
    <edge id=":269964113_2" function="internal">
        <lane id=":269964113_2_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="957.67,485.11 957.67,485.11"/>
    </edge>
    <edge id=":269964113_3" function="internal">
        <lane id=":269964113_3_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="957.67,485.11 956.23,485.02"/>
    </edge>
    <edge id=":269964113_16" function="internal">
        <lane id=":269964113_16_0" index="0" disallow="pedestrian" speed="7.83" length="11.75" shape="953.98,483.05 953.71,482.89 950.26,482.70 947.33,484.52 944.92,488.36"/>
    </edge>
    <edge id=":269964113_17" function="internal">
        <lane id=":269964113_17_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="956.23,485.02 955.42,485.41 955.25,486.29 955.72,487.65"/>
    </edge>
    <edge id=":269964113_4" function="internal">
        <lane id=":269964113_4_0" index="0" disallow="pedestrian" speed="6.29" length="9.87" shape="947.84,489.66 949.33,487.29 951.14,486.16 953.27,486.28 955.72,487.65"/>
    </edge>
    <edge id=":269964113_5" function="internal">
        <lane id=":269964113_5_0" index="0" allow="rail_urban" speed="6.29" length="9.87" shape="947.84,489.66 949.33,487.29 951.14,486.16 953.27,486.28 955.72,487.65"/>
    </edge>
    <edge id=":269964113_6" function="internal">
        <lane id=":269964113_6_0" index="0" disallow="pedestrian" speed="9.18" length="14.63" shape="947.84,489.66 949.25,485.47 949.50,481.81 948.60,478.69 946.54,476.12"/>
    </edge>
    <edge id=":269964113_7" function="internal">
        <lane id=":269964113_7_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="947.84,489.66 947.60,488.24 947.03,487.55 946.14,487.59 944.92,488.36"/>
    </edge>
    <edge id=":269964113_8" function="internal">
        <lane id=":269964113_8_0" index="0" disallow="pedestrian" speed="7.87" length="10.55" shape="944.43,478.52 945.77,480.29 946.30,482.51 946.02,485.21 944.92,488.36"/>
    </edge>
    <edge id=":269964113_9" function="internal">
        <lane id=":269964113_9_0" index="0" disallow="pedestrian" speed="13.89" length="14.52" shape="944.43,478.52 955.72,487.65"/>
    </edge>
    <edge id=":269964113_10" function="internal">
        <lane id=":269964113_10_0" index="0" allow="rail_urban" speed="20.84" length="14.52" shape="944.43,478.52 955.72,487.65"/>
    </edge>
    <edge id=":269964113_11" function="internal">
        <lane id=":269964113_11_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="944.43,478.52 945.86,478.71 946.69,478.37 946.91,477.51 946.54,476.12"/>
    </edge>
    <edge id=":269964113_12" function="internal">
        <lane id=":269964113_12_0" index="0" allow="rail_urban" speed="9.62" length="6.51" shape="944.43,478.52 945.77,480.29 946.30,482.51 946.09,484.51"/>
    </edge>
    <edge id=":269964113_13" function="internal">
        <lane id=":269964113_13_0" index="0" allow="rail_urban" speed="20.84" length="14.52" shape="944.43,478.52 955.72,487.65"/>
    </edge>
    <edge id=":269964113_14" function="internal">
        <lane id=":269964113_14_0" index="0" allow="rail_urban" speed="27.78" length="14.31" shape="946.54,476.12 957.67,485.11"/>
    </edge>
    <edge id=":269964113_15" function="internal">
        <lane id=":269964113_15_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="946.54,476.12 946.54,476.12"/>
    </edge>
    <edge id=":269964113_18" function="internal">
        <lane id=":269964113_18_0" index="0" allow="rail_urban" speed="9.62" length="4.05" shape="946.09,484.51 946.02,485.21 944.92,488.36"/>
    </edge>
    <edge id=":269964113_c0" function="crossing" crossingEdges="-38167741#5 38167741#5">
        <lane id=":269964113_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="944.27,485.88 950.12,488.48"/>
    </edge>
    <edge id=":269964113_w0" function="walkingarea">
        <lane id=":269964113_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.14" width="2.00" shape="947.59,474.91 948.91,473.41 959.85,482.25 958.64,483.84"/>
    </edge>
    <edge id=":269964113_w1" function="walkingarea">
        <lane id=":269964113_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.50" width="4.00" shape="954.75,488.92 953.53,490.51 951.13,491.12 949.30,490.31 949.97,489.12 950.73,488.32 951.59,487.89 952.54,487.85 953.60,488.20"/>
    </edge>
    <edge id=":269964113_w2" function="walkingarea">
        <lane id=":269964113_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.90" width="4.00" shape="943.46,487.71 941.63,486.90 942.06,481.23 943.37,479.73 944.10,480.58 944.55,481.63 944.70,482.87 944.57,484.29 944.16,485.91"/>
    </edge>
    <edge id=":270703391_0" function="internal">
        <lane id=":270703391_0_0" index="0" allow="delivery" speed="5.83" length="2.76" shape="437.35,505.87 436.02,505.56 435.03,504.58"/>
    </edge>
    <edge id=":270703391_1" function="internal">
        <lane id=":270703391_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.31" shape="437.35,505.87 428.04,506.14"/>
    </edge>
    <edge id=":270703391_4" function="internal">
        <lane id=":270703391_4_0" index="0" allow="delivery" speed="5.83" length="4.12" shape="435.03,504.58 434.39,502.92 434.10,500.60"/>
    </edge>
    <edge id=":270703391_2" function="internal">
        <lane id=":270703391_2_0" index="0" allow="delivery" speed="5.72" length="6.74" shape="430.91,500.85 430.81,503.12 430.30,504.75 429.38,505.76 428.04,506.14"/>
    </edge>
    <edge id=":270703391_3" function="internal">
        <lane id=":270703391_3_0" index="0" allow="delivery" speed="3.65" length="4.68" shape="430.91,500.85 431.81,501.99 432.64,502.32 433.40,501.86 434.10,500.60"/>
    </edge>
    <edge id=":270703391_c0" function="crossing" crossingEdges="27059110#0 -27059110#0">
        <lane id=":270703391_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="435.79,502.53 429.40,502.92"/>
    </edge>
    <edge id=":270703391_w0" function="walkingarea">
        <lane id=":270703391_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.70" width="4.00" shape="435.66,500.53 437.30,502.28 437.33,504.27 436.88,504.18 436.50,503.87 436.19,503.35 435.95,502.62 435.79,501.68"/>
    </edge>
    <edge id=":270703391_w1" function="walkingarea">
        <lane id=":270703391_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.59" width="4.00" shape="427.98,504.54 427.89,502.54 429.28,500.92 429.32,502.01 429.23,502.90 429.05,503.60 428.79,504.11 428.43,504.42"/>
    </edge>
    <edge id=":270703437_0" function="internal">
        <lane id=":270703437_0_0" index="0" allow="delivery" speed="5.90" length="2.97" shape="450.33,505.62 448.98,505.32 447.97,504.31 447.91,504.16"/>
    </edge>
    <edge id=":270703437_1" function="internal">
        <lane id=":270703437_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.47" shape="450.33,505.62 440.85,505.82"/>
    </edge>
    <edge id=":270703437_4" function="internal">
        <lane id=":270703437_4_0" index="0" allow="delivery" speed="5.90" length="4.11" shape="447.91,504.16 447.31,502.60 446.98,500.18"/>
    </edge>
    <edge id=":270703437_2" function="internal">
        <lane id=":270703437_2_0" index="0" allow="delivery" speed="5.68" length="6.85" shape="443.80,500.53 443.72,502.83 443.21,504.48 442.25,505.48 440.85,505.82"/>
    </edge>
    <edge id=":270703437_3" function="internal">
        <lane id=":270703437_3_0" index="0" allow="delivery" speed="3.65" length="4.68" shape="443.80,500.53 444.72,501.64 445.56,501.95 446.32,501.46 446.98,500.18"/>
    </edge>
    <edge id=":270703437_c0" function="crossing" crossingEdges="-27059110#1 27059110#1">
        <lane id=":270703437_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="448.69,502.09 442.31,502.62"/>
    </edge>
    <edge id=":270703437_w0" function="walkingarea">
        <lane id=":270703437_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.82" width="4.00" shape="448.52,500.10 450.22,502.03 450.28,504.03 449.82,503.93 449.43,503.61 449.11,503.06 448.87,502.30 448.69,501.31"/>
    </edge>
    <edge id=":270703437_w1" function="walkingarea">
        <lane id=":270703437_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.61" width="4.00" shape="440.83,504.22 440.80,502.22 442.14,500.62 442.22,501.72 442.13,502.61 441.96,503.31 441.68,503.81 441.30,504.12"/>
    </edge>
    <edge id=":271359580_0" function="internal">
        <lane id=":271359580_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.43" shape="425.81,632.79 416.36,633.02"/>
        <lane id=":271359580_0_1" index="1" disallow="pedestrian" speed="13.89" length="9.43" shape="425.87,635.99 416.45,636.21"/>
    </edge>
    <edge id=":271359580_2" function="internal">
        <lane id=":271359580_2_0" index="0" allow="delivery" speed="6.05" length="7.84" shape="425.87,635.99 423.10,636.24 421.15,636.89 420.01,637.93 419.68,639.35"/>
    </edge>
    <edge id=":271359580_3" function="internal">
        <lane id=":271359580_3_0" index="0" allow="delivery" speed="6.14" length="7.81" shape="422.88,639.19 422.42,637.82 421.19,636.87 419.21,636.33 416.45,636.21"/>
    </edge>
    <edge id=":271359580_4" function="internal">
        <lane id=":271359580_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="422.88,639.19 422.02,638.03 421.20,637.67 420.42,638.11 419.68,639.35"/>
    </edge>
    <edge id=":271359580_w0" function="walkingarea">
        <lane id=":271359580_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.47" width="2.00" shape="416.31,631.42 416.26,629.42 425.74,629.19 425.77,631.19"/>
    </edge>
    <edge id=":27557122_0" function="internal">
        <lane id=":27557122_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1593.22,749.75 1594.62,749.42 1595.28,748.81 1595.18,747.92 1594.34,746.75"/>
    </edge>
    <edge id=":27557122_w0" function="walkingarea">
        <lane id=":27557122_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1594.91,745.25 1595.61,743.38 1591.95,753.12 1592.65,751.25"/>
    </edge>
    <edge id=":27557127_0" function="internal">
        <lane id=":27557127_0_0" index="0" disallow="pedestrian" speed="6.45" length="1.83" shape="787.75,348.22 786.04,347.57"/>
    </edge>
    <edge id=":27557127_1" function="internal">
        <lane id=":27557127_1_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="787.75,348.22 787.75,348.22"/>
    </edge>
    <edge id=":27557127_2" function="internal">
        <lane id=":27557127_2_0" index="0" disallow="pedestrian" speed="3.65" length="1.31" shape="787.75,348.22 786.45,348.17"/>
    </edge>
    <edge id=":27557127_6" function="internal">
        <lane id=":27557127_6_0" index="0" disallow="pedestrian" speed="6.45" length="8.81" shape="786.04,347.57 785.79,347.47 783.93,348.14 782.18,350.21 780.54,353.69"/>
    </edge>
    <edge id=":27557127_7" function="internal">
        <lane id=":27557127_7_0" index="0" disallow="pedestrian" speed="3.65" length="3.37" shape="786.45,348.17 786.31,348.17 785.52,348.58 785.38,349.47 785.88,350.82"/>
    </edge>
    <edge id=":27557127_3" function="internal">
        <lane id=":27557127_3_0" index="0" allow="rail_urban" speed="8.84" length="5.35" shape="776.24,343.92 777.68,345.42 778.37,347.36 778.35,348.57"/>
    </edge>
    <edge id=":27557127_4" function="internal">
        <lane id=":27557127_4_0" index="0" allow="rail_urban" speed="20.84" length="11.86" shape="776.24,343.92 785.88,350.82"/>
    </edge>
    <edge id=":27557127_5" function="internal">
        <lane id=":27557127_5_0" index="0" allow="rail_urban" speed="27.78" length="12.42" shape="778.10,341.31 780.72,343.79 782.00,346.05 783.27,348.32 785.88,350.82"/>
    </edge>
    <edge id=":27557127_8" function="internal">
        <lane id=":27557127_8_0" index="0" allow="rail_urban" speed="8.84" length="4.08" shape="778.35,348.57 778.33,349.73 777.56,352.54"/>
    </edge>
    <edge id=":27557127_c0" function="crossing" crossingEdges="33049438#0">
        <lane id=":27557127_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="776.77,350.10 782.75,352.39"/>
    </edge>
    <edge id=":27557127_w1" function="walkingarea">
        <lane id=":27557127_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.71" width="4.00" shape="784.95,352.12 783.78,353.74 782.03,354.26 782.47,353.27 782.92,352.54 783.40,352.06 783.89,351.83 784.41,351.84"/>
    </edge>
    <edge id=":27557127_w2" function="walkingarea">
        <lane id=":27557127_w2_0" index="0" allow="pedestrian" speed="1.00" length="2.22" width="4.00" shape="776.06,351.96 774.19,351.25 776.41,346.18 777.00,347.14 777.18,348.14 777.02,349.25 776.61,350.51"/>
    </edge>
    <edge id=":276419026_0" function="internal">
        <lane id=":276419026_0_0" index="0" disallow="pedestrian" speed="6.54" length="8.52" shape="552.80,519.17 550.44,518.81 548.70,517.84 547.59,516.28 547.12,514.10"/>
    </edge>
    <edge id=":276419026_1" function="internal">
        <lane id=":276419026_1_0" index="0" disallow="pedestrian" speed="6.70" length="10.03" shape="552.80,519.17 549.06,519.32 546.41,519.94 544.84,521.04 544.36,522.63"/>
    </edge>
    <edge id=":276419026_2" function="internal">
        <lane id=":276419026_2_0" index="0" disallow="pedestrian" speed="8.33" length="8.43" shape="547.56,522.52 547.12,514.10"/>
    </edge>
    <edge id=":276419026_3" function="internal">
        <lane id=":276419026_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="547.56,522.52 546.72,521.34 545.91,520.97 545.12,521.40 544.36,522.63"/>
    </edge>
    <edge id=":276419026_4" function="internal">
        <lane id=":276419026_4_0" index="0" disallow="pedestrian" speed="8.33" length="8.32" shape="543.92,514.32 544.36,522.63"/>
    </edge>
    <edge id=":276419026_5" function="internal">
        <lane id=":276419026_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="543.92,514.32 544.80,515.46 545.63,515.81 546.40,515.35 547.12,514.10"/>
    </edge>
    <edge id=":276419026_c0" function="crossing" crossingEdges="7745711#2">
        <lane id=":276419026_c0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="550.77,520.72 550.83,517.52"/>
    </edge>
    <edge id=":276419026_c1" function="crossing" crossingEdges="25363135#1 -25363135#1">
        <lane id=":276419026_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="542.69,520.68 549.09,520.46"/>
    </edge>
    <edge id=":276419026_c2" function="crossing" crossingEdges="-25363135#0 25363135#0">
        <lane id=":276419026_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="548.85,515.99 542.46,516.42"/>
    </edge>
    <edge id=":276419026_w0" function="walkingarea">
        <lane id=":276419026_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.15" width="4.00" shape="548.71,514.00 550.71,513.86 552.87,515.57 552.83,517.57 551.64,517.44 550.65,517.13 549.86,516.63 549.27,515.94 548.89,515.06"/>
    </edge>
    <edge id=":276419026_w1" function="walkingarea">
        <lane id=":276419026_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.91" width="4.00" shape="552.77,520.77 551.16,522.39 549.16,522.46 549.24,521.92 549.53,521.49 550.03,521.15 550.74,520.92 551.65,520.79"/>
    </edge>
    <edge id=":276419026_w2" function="walkingarea">
        <lane id=":276419026_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.94" width="4.00" shape="542.63,518.68 542.76,522.68 540.76,522.75 540.33,514.56 542.33,514.42 542.59,518.41"/>
    </edge>
    <edge id=":277310879_w0" function="walkingarea">
        <lane id=":277310879_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.92" width="3.20" shape="634.26,381.72 637.32,382.67 638.58,384.72 637.48,387.73 636.38,390.74 634.52,391.65 631.47,390.70 628.41,389.75 631.20,380.77 634.26,381.72"/>
    </edge>
    <edge id=":277310886_w0" function="walkingarea">
        <lane id=":277310886_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="701.53,411.16 702.63,408.15 700.43,414.17 701.53,411.16"/>
    </edge>
    <edge id=":277697623_0" function="internal">
        <lane id=":277697623_0_0" index="0" allow="delivery" speed="5.56" length="5.72" shape="354.89,447.88 353.47,448.91 352.12,449.50 350.86,449.67 349.67,449.41"/>
    </edge>
    <edge id=":277697623_1" function="internal">
        <lane id=":277697623_1_0" index="0" allow="delivery" speed="5.56" length="9.67" shape="354.89,447.88 353.75,449.37 353.23,451.39 353.33,453.94 354.06,457.01"/>
    </edge>
    <edge id=":277697623_2" function="internal">
        <lane id=":277697623_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="354.89,447.88 354.50,449.26 354.71,450.13 355.53,450.48 356.97,450.32"/>
    </edge>
    <edge id=":277697623_3" function="internal">
        <lane id=":277697623_3_0" index="0" allow="delivery" speed="5.56" length="4.60" shape="356.68,454.68 356.31,453.18 356.24,451.96 356.46,451.01 356.97,450.32"/>
    </edge>
    <edge id=":277697623_4" function="internal">
        <lane id=":277697623_4_0" index="0" allow="delivery" speed="5.56" length="8.97" shape="356.68,454.68 355.92,453.34 354.50,452.01 352.42,450.70 349.67,449.41"/>
    </edge>
    <edge id=":277697623_5" function="internal">
        <lane id=":277697623_5_0" index="0" allow="delivery" speed="3.77" length="5.12" shape="356.68,454.68 355.15,454.28 354.20,454.53 353.84,455.44 354.06,457.01"/>
    </edge>
    <edge id=":277697623_6" function="internal">
        <lane id=":277697623_6_0" index="0" allow="delivery" speed="5.56" length="7.50" shape="348.44,452.36 350.59,453.40 352.24,454.53 353.40,455.73 354.06,457.01"/>
    </edge>
    <edge id=":277697623_7" function="internal">
        <lane id=":277697623_7_0" index="0" allow="delivery" speed="5.56" length="9.24" shape="348.44,452.36 350.51,452.88 352.62,452.71 354.77,451.85 356.97,450.32"/>
    </edge>
    <edge id=":277697623_8" function="internal">
        <lane id=":277697623_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="348.44,452.36 349.85,452.09 350.53,451.50 350.47,450.61 349.67,449.41"/>
    </edge>
    <edge id=":277697625_0" function="internal">
        <lane id=":277697625_0_0" index="0" allow="delivery" speed="5.56" length="8.83" shape="341.34,449.78 339.05,451.02 337.63,452.11 336.46,453.51 334.93,455.64"/>
    </edge>
    <edge id=":277697625_1" function="internal">
        <lane id=":277697625_1_0" index="0" allow="delivery" speed="3.65" length="1.44" shape="341.34,449.78 340.62,451.03"/>
    </edge>
    <edge id=":277697625_4" function="internal">
        <lane id=":277697625_4_0" index="0" allow="delivery" speed="3.65" length="3.23" shape="340.62,451.03 340.61,451.93 341.33,452.47 342.76,452.65"/>
    </edge>
    <edge id=":277697625_2" function="internal">
        <lane id=":277697625_2_0" index="0" allow="delivery" speed="5.56" length="7.26" shape="337.53,457.50 338.78,455.75 339.73,454.59 340.89,453.67 342.76,452.65"/>
    </edge>
    <edge id=":277697625_3" function="internal">
        <lane id=":277697625_3_0" index="0" allow="delivery" speed="3.65" length="1.44" shape="337.53,457.50 337.58,456.06"/>
    </edge>
    <edge id=":277697625_5" function="internal">
        <lane id=":277697625_5_0" index="0" allow="delivery" speed="3.65" length="3.23" shape="337.58,456.06 337.16,455.27 336.28,455.13 334.93,455.64"/>
    </edge>
    <edge id=":277697630_0" function="internal">
        <lane id=":277697630_0_0" index="0" allow="delivery" speed="5.56" length="7.38" shape="354.69,462.44 354.08,464.74 353.27,466.52 352.25,467.78 351.03,468.53"/>
    </edge>
    <edge id=":277697630_1" function="internal">
        <lane id=":277697630_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="354.69,462.44 355.24,463.78 355.94,464.32 356.81,464.09 357.83,463.06"/>
    </edge>
    <edge id=":277697630_2" function="internal">
        <lane id=":277697630_2_0" index="0" allow="delivery" speed="5.56" length="8.96" shape="353.56,470.74 355.31,468.74 356.44,467.26 357.20,465.61 357.83,463.06"/>
    </edge>
    <edge id=":277697630_3" function="internal">
        <lane id=":277697630_3_0" index="0" allow="delivery" speed="3.98" length="4.91" shape="353.56,470.74 353.76,469.24 353.40,468.37 352.49,468.13 351.03,468.53"/>
    </edge>
    <edge id=":277697630_w0" function="walkingarea">
        <lane id=":277697630_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="361.48,467.45 359.11,469.61 356.75,471.76 356.14,470.21 357.15,469.02 357.90,467.97 358.47,466.83 358.94,465.38"/>
    </edge>
    <edge id=":277697633_0" function="internal">
        <lane id=":277697633_0_0" index="0" disallow="pedestrian" speed="8.33" length="8.99" shape="368.29,398.83 359.36,399.82"/>
    </edge>
    <edge id=":277697633_1" function="internal">
        <lane id=":277697633_1_0" index="0" allow="delivery" speed="6.95" length="2.62" shape="368.29,398.83 365.83,399.70"/>
    </edge>
    <edge id=":277697633_7" function="internal">
        <lane id=":277697633_7_0" index="0" allow="delivery" speed="6.95" length="9.00" shape="365.83,399.70 364.14,401.50 363.22,404.23 363.09,407.88"/>
    </edge>
    <edge id=":277697633_2" function="internal">
        <lane id=":277697633_2_0" index="0" allow="delivery" speed="5.91" length="6.82" shape="366.28,407.71 366.31,405.36 366.74,403.63 367.55,402.50 368.75,402.00"/>
    </edge>
    <edge id=":277697633_3" function="internal">
        <lane id=":277697633_3_0" index="0" allow="delivery" speed="6.95" length="11.95" shape="366.28,407.71 365.66,404.06 364.29,401.53 362.20,400.11 359.36,399.82"/>
    </edge>
    <edge id=":277697633_4" function="internal">
        <lane id=":277697633_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="366.28,407.71 365.42,406.55 364.60,406.20 363.82,406.64 363.09,407.88"/>
    </edge>
    <edge id=":277697633_5" function="internal">
        <lane id=":277697633_5_0" index="0" allow="delivery" speed="5.68" length="2.55" shape="359.62,403.01 361.02,403.21 361.89,403.95"/>
    </edge>
    <edge id=":277697633_6" function="internal">
        <lane id=":277697633_6_0" index="0" disallow="pedestrian" speed="8.33" length="9.18" shape="359.62,403.01 368.75,402.00"/>
    </edge>
    <edge id=":277697633_8" function="internal">
        <lane id=":277697633_8_0" index="0" allow="delivery" speed="5.68" length="4.18" shape="361.89,403.95 362.06,404.10 362.75,405.65 363.09,407.88"/>
    </edge>
    <edge id=":277697633_c0" function="crossing" crossingEdges="-5088373#1 5088373#1">
        <lane id=":277697633_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="367.00,403.87 366.09,397.53"/>
    </edge>
    <edge id=":277697633_c1" function="crossing" crossingEdges="-50005239#2 50005239#2">
        <lane id=":277697633_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="361.37,405.98 367.76,405.61"/>
    </edge>
    <edge id=":277697633_c2" function="crossing" crossingEdges="5088373#2 -5088373#2">
        <lane id=":277697633_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="361.23,398.06 361.74,404.44"/>
    </edge>
    <edge id=":277697633_w0" function="walkingarea">
        <lane id=":277697633_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.34" width="4.00" shape="363.22,397.90 359.23,398.22 359.07,396.23 367.78,395.27 368.07,397.25 364.11,397.82"/>
    </edge>
    <edge id=":277697633_w1" function="walkingarea">
        <lane id=":277697633_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.95" width="4.00" shape="368.98,403.58 369.26,405.56 367.87,407.61 367.84,406.43 367.90,405.46 368.04,404.68 368.26,404.11 368.58,403.75"/>
    </edge>
    <edge id=":277697633_w2" function="walkingarea">
        <lane id=":277697633_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="361.48,407.98 359.91,406.59 359.75,404.60 360.22,404.66 360.62,404.92 360.95,405.38 361.20,406.05 361.38,406.91"/>
    </edge>
    <edge id=":278878848_0" function="internal">
        <lane id=":278878848_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.39" shape="626.00,423.82 617.10,420.81"/>
    </edge>
    <edge id=":278878848_1" function="internal">
        <lane id=":278878848_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.39" shape="616.08,423.85 624.97,426.85"/>
    </edge>
    <edge id=":278878848_c0" function="crossing" crossingEdges="5724308#1 -5724308#1">
        <lane id=":278878848_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="622.56,427.73 624.62,421.66"/>
    </edge>
    <edge id=":278878848_w0" function="walkingarea">
        <lane id=":278878848_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.34" width="4.00" shape="617.61,419.30 618.25,417.40 620.12,416.45 623.17,417.40 626.23,418.35 627.16,420.41 626.51,422.31 622.72,421.02"/>
    </edge>
    <edge id=":278878848_w1" function="walkingarea">
        <lane id=":278878848_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.36" width="4.00" shape="620.67,427.08 624.45,428.37 623.81,430.26 614.93,427.26 615.57,425.36"/>
    </edge>
    <edge id=":28142772_0" function="internal">
        <lane id=":28142772_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.44" shape="713.65,528.63 709.43,541.41"/>
        <lane id=":28142772_0_1" index="1" disallow="pedestrian" speed="13.89" length="13.44" shape="716.68,529.65 712.47,542.39"/>
    </edge>
    <edge id=":28142772_2" function="internal">
        <lane id=":28142772_2_0" index="0" disallow="pedestrian" speed="6.74" length="9.66" shape="716.68,529.65 715.71,533.15 715.46,535.80 715.91,537.61 717.07,538.56"/>
    </edge>
    <edge id=":28142772_3" function="internal">
        <lane id=":28142772_3_0" index="0" disallow="pedestrian" speed="6.65" length="9.67" shape="718.13,535.55 716.62,535.57 715.17,536.71 713.79,538.99 712.47,542.39"/>
    </edge>
    <edge id=":28142772_4" function="internal">
        <lane id=":28142772_4_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="718.13,535.55 716.73,535.90 716.09,536.52 716.20,537.41 717.07,538.56"/>
    </edge>
    <edge id=":28142772_c0" function="crossing" crossingEdges="33049438#1">
        <lane id=":28142772_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="717.56,532.06 711.50,530.01"/>
    </edge>
    <edge id=":28142772_c1" function="crossing" crossingEdges="5237595 -5237595">
        <lane id=":28142772_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="714.65,539.41 716.77,533.37"/>
    </edge>
    <edge id=":28142772_c2" function="crossing" crossingEdges="166445406">
        <lane id=":28142772_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="708.52,539.01 714.61,540.99"/>
    </edge>
    <edge id=":28142772_w0" function="walkingarea">
        <lane id=":28142772_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.41" width="4.00" shape="709.14,537.11 707.90,540.91 706.00,540.30 710.24,527.48 712.13,528.12 710.86,531.91"/>
    </edge>
    <edge id=":28142772_w1" function="walkingarea">
        <lane id=":28142772_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.84" width="4.00" shape="718.20,530.16 719.32,532.15 718.66,534.04 718.21,533.77 717.91,533.36 717.76,532.79 717.75,532.07 717.90,531.19"/>
    </edge>
    <edge id=":28142772_w2" function="walkingarea">
        <lane id=":28142772_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="716.53,540.07 715.87,541.96 713.99,542.89 714.36,541.88 714.75,541.10 715.17,540.52 715.60,540.16 716.06,540.01"/>
    </edge>
    <edge id=":289047459_0" function="internal">
        <lane id=":289047459_0_0" index="0" allow="delivery" speed="6.04" length="7.86" shape="281.53,624.64 281.91,626.07 283.08,627.07 285.06,627.64 287.84,627.79"/>
    </edge>
    <edge id=":289047459_1" function="internal">
        <lane id=":289047459_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="281.53,624.64 282.31,625.85 283.10,626.27 283.91,625.88 284.73,624.70"/>
    </edge>
    <edge id=":289047459_2" function="internal">
        <lane id=":289047459_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.53" shape="278.31,630.99 287.90,630.99"/>
        <lane id=":289047459_2_1" index="1" disallow="pedestrian" speed="13.89" length="9.53" shape="278.37,627.79 287.84,627.79"/>
    </edge>
    <edge id=":289047459_4" function="internal">
        <lane id=":289047459_4_0" index="0" allow="delivery" speed="6.10" length="7.84" shape="278.37,627.79 281.13,627.65 283.11,627.08 284.31,626.10 284.73,624.70"/>
    </edge>
    <edge id=":289047459_w0" function="walkingarea">
        <lane id=":289047459_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.70" width="2.00" shape="287.94,632.59 287.98,634.59 278.23,634.59 278.28,632.59"/>
    </edge>
    <edge id=":289047549_0" function="internal">
        <lane id=":289047549_0_0" index="0" allow="delivery" speed="5.05" length="4.99" shape="288.27,594.34 286.91,594.17 285.94,593.60 285.34,592.65 285.12,591.30"/>
    </edge>
    <edge id=":289047549_1" function="internal">
        <lane id=":289047549_1_0" index="0" allow="delivery" speed="5.56" length="10.07" shape="288.27,594.34 285.54,594.76 283.58,595.94 282.38,597.88 281.94,600.58"/>
    </edge>
    <edge id=":289047549_2" function="internal">
        <lane id=":289047549_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="288.27,594.34 287.08,595.16 286.69,595.96 287.10,596.76 288.31,597.54"/>
    </edge>
    <edge id=":289047549_3" function="internal">
        <lane id=":289047549_3_0" index="0" allow="delivery" speed="5.09" length="5.01" shape="285.14,600.64 285.36,599.30 285.96,598.34 286.94,597.75 288.31,597.54"/>
    </edge>
    <edge id=":289047549_4" function="internal">
        <lane id=":289047549_4_0" index="0" allow="delivery" speed="5.56" length="9.34" shape="285.14,600.64 285.12,591.30"/>
    </edge>
    <edge id=":289047549_5" function="internal">
        <lane id=":289047549_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="285.14,600.64 284.36,599.42 283.57,599.01 282.76,599.39 281.94,600.58"/>
    </edge>
    <edge id=":289047549_6" function="internal">
        <lane id=":289047549_6_0" index="0" allow="delivery" speed="5.56" length="9.21" shape="281.92,591.37 281.94,600.58"/>
    </edge>
    <edge id=":289047549_7" function="internal">
        <lane id=":289047549_7_0" index="0" allow="delivery" speed="5.56" length="10.11" shape="281.92,591.37 282.37,594.10 283.58,596.04 285.56,597.19 288.31,597.54"/>
    </edge>
    <edge id=":289047549_8" function="internal">
        <lane id=":289047549_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="281.92,591.37 282.74,592.55 283.55,592.93 284.34,592.52 285.12,591.30"/>
    </edge>
    <edge id=":289047648_0" function="internal">
        <lane id=":289047648_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.71" shape="365.07,508.24 355.36,508.45"/>
    </edge>
    <edge id=":289047648_1" function="internal">
        <lane id=":289047648_1_0" index="0" allow="delivery" speed="5.35" length="7.06" shape="365.07,508.24 362.03,508.35 359.92,508.62 358.74,509.04 358.48,509.62"/>
    </edge>
    <edge id=":289047648_2" function="internal">
        <lane id=":289047648_2_0" index="0" allow="delivery" speed="6.13" length="6.28" shape="361.53,508.66 360.58,508.22 358.71,508.18 356.71,508.33 355.36,508.45"/>
    </edge>
    <edge id=":289047648_3" function="internal">
        <lane id=":289047648_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="361.53,508.66 360.41,507.76 359.53,507.61 358.88,508.23 358.48,509.62"/>
    </edge>
    <edge id=":289047648_w0" function="walkingarea">
        <lane id=":289047648_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.78" width="2.00" shape="355.31,506.85 355.23,504.85 365.04,504.64 365.05,506.64"/>
    </edge>
    <edge id=":289047670_0" function="internal">
        <lane id=":289047670_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="363.62,564.93 364.46,566.10 365.27,566.48 366.05,566.06 366.82,564.83"/>
    </edge>
    <edge id=":291185143_0" function="internal">
        <lane id=":291185143_0_0" index="0" allow="delivery" speed="5.69" length="2.54" shape="838.93,792.87 838.20,794.07 837.20,794.58"/>
    </edge>
    <edge id=":291185143_1" function="internal">
        <lane id=":291185143_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.37" shape="838.93,792.87 836.03,801.78"/>
    </edge>
    <edge id=":291185143_7" function="internal">
        <lane id=":291185143_7_0" index="0" allow="delivery" speed="5.69" length="4.19" shape="837.20,794.58 836.98,794.69 835.28,794.73 833.10,794.18"/>
    </edge>
    <edge id=":291185143_2" function="internal">
        <lane id=":291185143_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.34" shape="839.07,802.75 841.97,793.87"/>
    </edge>
    <edge id=":291185143_3" function="internal">
        <lane id=":291185143_3_0" index="0" allow="delivery" speed="7.41" length="2.89" shape="839.07,802.75 839.40,800.03 839.35,799.89"/>
    </edge>
    <edge id=":291185143_8" function="internal">
        <lane id=":291185143_8_0" index="0" allow="delivery" speed="7.41" length="8.89" shape="839.35,799.89 838.52,797.69 836.42,795.74 833.10,794.18"/>
    </edge>
    <edge id=":291185143_4" function="internal">
        <lane id=":291185143_4_0" index="0" allow="delivery" speed="5.77" length="6.75" shape="832.05,797.20 834.13,798.13 835.49,799.20 836.12,800.41 836.03,801.78"/>
    </edge>
    <edge id=":291185143_5" function="internal">
        <lane id=":291185143_5_0" index="0" allow="delivery" speed="7.34" length="11.91" shape="832.05,797.20 835.63,798.03 838.48,797.75 840.60,796.36 841.97,793.87"/>
    </edge>
    <edge id=":291185143_6" function="internal">
        <lane id=":291185143_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="832.05,797.20 833.44,796.84 834.08,796.22 833.97,795.33 833.10,794.18"/>
    </edge>
    <edge id=":291185143_c0" function="crossing" crossingEdges="38167738#5 -38167738#5">
        <lane id=":291185143_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="842.86,796.27 836.79,794.26"/>
    </edge>
    <edge id=":291185143_c1" function="crossing" crossingEdges="-38167738#4 38167738#4">
        <lane id=":291185143_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="835.12,799.38 841.21,801.34"/>
    </edge>
    <edge id=":291185143_c2" function="crossing" crossingEdges="-26562389#5 26562389#5">
        <lane id=":291185143_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="835.52,793.32 833.41,799.37"/>
    </edge>
    <edge id=":291185143_w0" function="walkingarea">
        <lane id=":291185143_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="833.63,792.67 835.51,791.74 837.41,792.36 837.17,792.78 836.78,793.04 836.23,793.17 835.52,793.15 834.65,792.98"/>
    </edge>
    <edge id=":291185143_w1" function="walkingarea">
        <lane id=":291185143_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.65" width="4.00" shape="842.23,798.17 843.49,794.37 845.39,795.00 842.50,803.85 840.60,803.24 841.82,799.43"/>
    </edge>
    <edge id=":291185143_w2" function="walkingarea">
        <lane id=":291185143_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.85" width="4.00" shape="834.50,801.29 832.60,800.67 831.52,798.71 832.56,799.11 833.38,799.53 833.98,799.95 834.37,800.39 834.55,800.83"/>
    </edge>
    <edge id=":291185148_0" function="internal">
        <lane id=":291185148_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="755.67,827.33 755.78,825.89 755.40,825.08 754.52,824.90 753.15,825.35"/>
    </edge>
    <edge id=":291185192_0" function="internal">
        <lane id=":291185192_0_0" index="0" allow="delivery" speed="5.56" length="9.05" shape="714.81,835.68 712.16,844.33"/>
    </edge>
    <edge id=":291185192_1" function="internal">
        <lane id=":291185192_1_0" index="0" allow="delivery" speed="5.56" length="9.99" shape="714.81,835.68 714.50,838.34 715.12,840.52 716.66,842.22 719.12,843.44"/>
    </edge>
    <edge id=":291185192_2" function="internal">
        <lane id=":291185192_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="714.81,835.68 715.28,837.04 715.95,837.63 716.82,837.45 717.90,836.50"/>
    </edge>
    <edge id=":291185192_3" function="internal">
        <lane id=":291185192_3_0" index="0" allow="delivery" speed="5.17" length="5.06" shape="720.14,840.41 718.87,839.79 718.08,838.93 717.75,837.83 717.90,836.50"/>
    </edge>
    <edge id=":291185192_4" function="internal">
        <lane id=":291185192_4_0" index="0" allow="delivery" speed="5.56" length="10.11" shape="720.14,840.41 717.41,839.91 715.18,840.39 713.43,841.87 712.16,844.33"/>
    </edge>
    <edge id=":291185192_5" function="internal">
        <lane id=":291185192_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="720.14,840.41 718.74,840.78 718.11,841.42 718.24,842.30 719.12,843.44"/>
    </edge>
    <edge id=":291185192_6" function="internal">
        <lane id=":291185192_6_0" index="0" allow="delivery" speed="5.05" length="4.99" shape="715.19,845.38 715.81,844.16 716.67,843.43 717.78,843.19 719.12,843.44"/>
    </edge>
    <edge id=":291185192_7" function="internal">
        <lane id=":291185192_7_0" index="0" allow="delivery" speed="5.56" length="9.28" shape="715.19,845.38 717.90,836.50"/>
    </edge>
    <edge id=":291185192_8" function="internal">
        <lane id=":291185192_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="715.19,845.38 714.82,843.98 714.20,843.34 713.31,843.46 712.16,844.33"/>
    </edge>
    <edge id=":291185194_0" function="internal">
        <lane id=":291185194_0_0" index="0" allow="delivery" speed="5.56" length="5.31" shape="738.03,844.54 737.10,845.39 735.99,845.81 734.68,845.81 733.19,845.39"/>
    </edge>
    <edge id=":291185194_1" function="internal">
        <lane id=":291185194_1_0" index="0" allow="delivery" speed="5.56" length="8.97" shape="738.03,844.54 736.42,846.65 735.45,848.20 734.71,849.87 733.77,852.36"/>
    </edge>
    <edge id=":291185194_2" function="internal">
        <lane id=":291185194_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="738.03,844.54 737.92,845.98 738.30,846.79 739.18,846.97 740.55,846.52"/>
    </edge>
    <edge id=":291185194_3" function="internal">
        <lane id=":291185194_3_0" index="0" allow="delivery" speed="5.56" length="7.97" shape="736.77,853.48 737.60,851.26 738.26,849.77 739.12,848.40 740.55,846.52"/>
    </edge>
    <edge id=":291185194_4" function="internal">
        <lane id=":291185194_4_0" index="0" allow="delivery" speed="5.56" length="10.03" shape="736.77,853.48 737.36,850.80 736.95,848.56 735.56,846.75 733.19,845.39"/>
    </edge>
    <edge id=":291185194_5" function="internal">
        <lane id=":291185194_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="736.77,853.48 736.44,852.07 735.83,851.42 734.94,851.52 733.77,852.36"/>
    </edge>
    <edge id=":291185194_6" function="internal">
        <lane id=":291185194_6_0" index="0" allow="delivery" speed="5.07" length="4.97" shape="732.00,848.36 733.17,849.03 733.86,849.93 734.06,851.04 733.77,852.36"/>
    </edge>
    <edge id=":291185194_7" function="internal">
        <lane id=":291185194_7_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="732.00,848.36 734.56,849.05 736.83,848.98 738.83,848.14 740.55,846.52"/>
    </edge>
    <edge id=":291185194_8" function="internal">
        <lane id=":291185194_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="732.00,848.36 733.41,848.06 734.08,847.47 734.01,846.58 733.19,845.39"/>
    </edge>
    <edge id=":291185195_0" function="internal">
        <lane id=":291185195_0_0" index="0" allow="delivery" speed="4.68" length="6.66" shape="720.13,893.13 719.27,895.08 718.30,895.79 717.23,895.26 716.04,893.49"/>
    </edge>
    <edge id=":291185195_1" function="internal">
        <lane id=":291185195_1_0" index="0" allow="delivery" speed="5.56" length="12.93" shape="720.13,893.13 718.94,897.49 718.34,901.05 718.34,903.81 718.92,905.76"/>
    </edge>
    <edge id=":291185195_2" function="internal">
        <lane id=":291185195_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="720.13,893.13 720.53,894.51 721.18,895.13 722.06,894.99 723.18,894.08"/>
    </edge>
    <edge id=":291185195_3" function="internal">
        <lane id=":291185195_3_0" index="0" allow="delivery" speed="5.56" length="10.36" shape="721.71,904.19 721.40,902.85 721.54,900.71 722.13,897.79 723.18,894.08"/>
    </edge>
    <edge id=":291185195_4" function="internal">
        <lane id=":291185195_4_0" index="0" allow="delivery" speed="5.56" length="12.11" shape="721.71,904.19 716.04,893.49"/>
    </edge>
    <edge id=":291185195_5" function="internal">
        <lane id=":291185195_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="721.71,904.19 720.42,903.54 719.53,903.58 719.03,904.33 718.92,905.76"/>
    </edge>
    <edge id=":291185195_6" function="internal">
        <lane id=":291185195_6_0" index="0" allow="delivery" speed="5.56" length="12.21" shape="713.20,894.97 718.92,905.76"/>
    </edge>
    <edge id=":291185195_7" function="internal">
        <lane id=":291185195_7_0" index="0" allow="delivery" speed="5.56" length="16.29" shape="713.20,894.97 716.10,899.30 718.73,900.59 721.09,898.85 723.18,894.08"/>
    </edge>
    <edge id=":291185195_8" function="internal">
        <lane id=":291185195_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="713.20,894.97 714.46,895.66 715.36,895.65 715.88,894.93 716.04,893.49"/>
    </edge>
    <edge id=":291185409_0" function="internal">
        <lane id=":291185409_0_0" index="0" allow="delivery" speed="5.02" length="5.03" shape="779.73,772.25 779.12,773.49 778.25,774.23 777.15,774.46 775.79,774.19"/>
    </edge>
    <edge id=":291185409_1" function="internal">
        <lane id=":291185409_1_0" index="0" allow="delivery" speed="5.56" length="10.18" shape="779.73,772.25 779.23,775.02 779.71,777.29 781.17,779.06 783.62,780.33"/>
    </edge>
    <edge id=":291185409_2" function="internal">
        <lane id=":291185409_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="779.73,772.25 780.11,773.64 780.75,774.27 781.63,774.14 782.77,773.25"/>
    </edge>
    <edge id=":291185409_3" function="internal">
        <lane id=":291185409_3_0" index="0" allow="delivery" speed="5.11" length="5.09" shape="784.67,777.31 783.46,776.67 782.74,775.79 782.51,774.65 782.77,773.25"/>
    </edge>
    <edge id=":291185409_4" function="internal">
        <lane id=":291185409_4_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="784.67,777.31 775.79,774.19"/>
    </edge>
    <edge id=":291185409_5" function="internal">
        <lane id=":291185409_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="784.67,777.31 783.27,777.67 782.63,778.29 782.75,779.18 783.62,780.33"/>
    </edge>
    <edge id=":291185409_6" function="internal">
        <lane id=":291185409_6_0" index="0" allow="delivery" speed="5.56" length="9.43" shape="774.72,777.20 783.62,780.33"/>
    </edge>
    <edge id=":291185409_7" function="internal">
        <lane id=":291185409_7_0" index="0" allow="delivery" speed="5.56" length="10.28" shape="774.72,777.20 777.49,777.76 779.76,777.29 781.52,775.78 782.77,773.25"/>
    </edge>
    <edge id=":291185409_8" function="internal">
        <lane id=":291185409_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="774.72,777.20 776.12,776.85 776.77,776.23 776.66,775.34 775.79,774.19"/>
    </edge>
    <edge id=":291185412_0" function="internal">
        <lane id=":291185412_0_0" index="0" allow="delivery" speed="5.70" length="2.52" shape="849.86,759.59 849.11,760.77 848.11,761.26"/>
    </edge>
    <edge id=":291185412_1" function="internal">
        <lane id=":291185412_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.30" shape="849.86,759.59 846.88,768.40"/>
    </edge>
    <edge id=":291185412_7" function="internal">
        <lane id=":291185412_7_0" index="0" allow="delivery" speed="5.70" length="4.19" shape="848.11,761.26 847.88,761.36 846.19,761.38 844.02,760.80"/>
    </edge>
    <edge id=":291185412_2" function="internal">
        <lane id=":291185412_2_0" index="0" disallow="pedestrian" speed="13.89" length="9.22" shape="849.93,769.39 852.88,760.65"/>
    </edge>
    <edge id=":291185412_3" function="internal">
        <lane id=":291185412_3_0" index="0" allow="delivery" speed="7.41" length="2.84" shape="849.93,769.39 850.26,766.68 850.22,766.57"/>
    </edge>
    <edge id=":291185412_8" function="internal">
        <lane id=":291185412_8_0" index="0" allow="delivery" speed="7.41" length="8.89" shape="850.22,766.57 849.39,764.35 847.31,762.39 844.02,760.80"/>
    </edge>
    <edge id=":291185412_4" function="internal">
        <lane id=":291185412_4_0" index="0" allow="delivery" speed="5.78" length="6.72" shape="842.94,763.82 845.01,764.76 846.36,765.84 846.98,767.05 846.88,768.40"/>
    </edge>
    <edge id=":291185412_5" function="internal">
        <lane id=":291185412_5_0" index="0" allow="delivery" speed="7.35" length="11.85" shape="842.94,763.82 846.50,764.67 849.34,764.43 851.47,763.09 852.88,760.65"/>
    </edge>
    <edge id=":291185412_6" function="internal">
        <lane id=":291185412_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="842.94,763.82 844.34,763.47 844.98,762.85 844.88,761.96 844.02,760.80"/>
    </edge>
    <edge id=":291185412_c0" function="crossing" crossingEdges="38167738#8 -38167738#8">
        <lane id=":291185412_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="853.73,763.07 847.69,760.94"/>
    </edge>
    <edge id=":291185412_c1" function="crossing" crossingEdges="-38167738#7 38167738#7">
        <lane id=":291185412_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="845.98,766.01 852.07,767.98"/>
    </edge>
    <edge id=":291185412_c2" function="crossing" crossingEdges="-26562404#2 26562404#2">
        <lane id=":291185412_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="846.44,759.97 844.28,766.00"/>
    </edge>
    <edge id=":291185412_w0" function="walkingarea">
        <lane id=":291185412_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="844.56,759.30 846.47,758.39 848.36,759.06 848.11,759.46 847.71,759.72 847.16,759.83 846.45,759.80 845.58,759.62"/>
    </edge>
    <edge id=":291185412_w1" function="walkingarea">
        <lane id=":291185412_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.55" width="4.00" shape="853.06,764.96 854.39,761.19 856.28,761.85 853.35,770.49 851.45,769.88 852.68,766.07"/>
    </edge>
    <edge id=":291185412_w2" function="walkingarea">
        <lane id=":291185412_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.85" width="4.00" shape="845.36,767.91 843.46,767.30 842.40,765.32 843.42,765.73 844.24,766.15 844.84,766.58 845.23,767.02 845.40,767.46"/>
    </edge>
    <edge id=":293667015_0" function="internal">
        <lane id=":293667015_0_0" index="0" disallow="pedestrian" speed="13.89" length="6.30" shape="943.57,741.64 949.39,744.18"/>
        <lane id=":293667015_0_1" index="1" disallow="pedestrian" speed="13.89" length="6.30" shape="944.89,738.73 950.62,741.23"/>
    </edge>
    <edge id=":293667015_2" function="internal">
        <lane id=":293667015_2_0" index="0" allow="delivery" speed="4.95" length="5.11" shape="944.89,738.73 946.25,739.12 947.37,738.97 948.27,738.26 948.92,737.01"/>
    </edge>
    <edge id=":293667015_w0" function="walkingarea">
        <lane id=":293667015_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.42" width="2.00" shape="948.77,745.66 948.00,747.50 942.09,744.92 942.91,743.10"/>
    </edge>
    <edge id=":293695864_0" function="internal">
        <lane id=":293695864_0_0" index="0" disallow="pedestrian" speed="13.89" length="7.57" shape="841.43,785.27 839.07,792.46"/>
    </edge>
    <edge id=":293695864_1" function="internal">
        <lane id=":293695864_1_0" index="0" allow="delivery" speed="7.04" length="2.06" shape="841.43,785.27 841.34,787.22 841.39,787.31"/>
    </edge>
    <edge id=":293695864_7" function="internal">
        <lane id=":293695864_7_0" index="0" allow="delivery" speed="7.04" length="8.41" shape="841.39,787.31 842.40,789.02 844.60,790.68 847.95,792.18"/>
    </edge>
    <edge id=":293695864_2" function="internal">
        <lane id=":293695864_2_0" index="0" allow="delivery" speed="5.36" length="5.65" shape="849.04,789.17 846.91,788.31 845.43,787.54 844.62,786.86 844.47,786.25"/>
    </edge>
    <edge id=":293695864_3" function="internal">
        <lane id=":293695864_3_0" index="0" allow="delivery" speed="7.33" length="12.00" shape="849.04,789.17 845.44,788.29 842.58,788.55 840.46,789.94 839.07,792.46"/>
    </edge>
    <edge id=":293695864_4" function="internal">
        <lane id=":293695864_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="849.04,789.17 847.64,789.51 846.99,790.13 847.10,791.01 847.95,792.18"/>
    </edge>
    <edge id=":293695864_5" function="internal">
        <lane id=":293695864_5_0" index="0" allow="delivery" speed="5.67" length="2.56" shape="842.11,793.46 842.85,792.24 843.86,791.73"/>
    </edge>
    <edge id=":293695864_6" function="internal">
        <lane id=":293695864_6_0" index="0" disallow="pedestrian" speed="13.89" length="7.59" shape="842.11,793.46 844.47,786.25"/>
    </edge>
    <edge id=":293695864_8" function="internal">
        <lane id=":293695864_8_0" index="0" allow="delivery" speed="5.67" length="4.19" shape="843.86,791.73 844.07,791.62 845.77,791.60 847.95,792.18"/>
    </edge>
    <edge id=":293695864_c0" function="crossing" crossingEdges="38167738#6 -38167738#6">
        <lane id=":293695864_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="845.38,788.65 839.29,786.67"/>
    </edge>
    <edge id=":293695864_c1" function="crossing" crossingEdges="26775981#0 -26775981#0">
        <lane id=":293695864_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="845.52,793.00 847.71,786.98"/>
    </edge>
    <edge id=":293695864_c2" function="crossing" crossingEdges="-38167738#5 38167738#5">
        <lane id=":293695864_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="838.18,790.06 844.25,792.06"/>
    </edge>
    <edge id=":293695864_w0" function="walkingarea">
        <lane id=":293695864_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.48" width="4.00" shape="838.80,788.16 837.55,791.95 835.65,791.33 838.00,784.15 839.91,784.77 838.67,788.58"/>
    </edge>
    <edge id=":293695864_w1" function="walkingarea">
        <lane id=":293695864_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.96" width="4.00" shape="844.76,790.55 845.99,786.75 847.90,787.36 849.59,787.66 845.83,786.30"/>
    </edge>
    <edge id=":293695864_w2" function="walkingarea">
        <lane id=":293695864_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="847.40,793.68 845.52,794.59 843.62,793.96 843.87,793.54 844.26,793.27 844.81,793.15 845.52,793.18 846.39,793.35"/>
    </edge>
    <edge id=":293695883_0" function="internal">
        <lane id=":293695883_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="1003.03,847.45 1004.43,847.07 1005.06,846.44 1004.94,845.56 1004.05,844.42"/>
    </edge>
    <edge id=":293695883_w0" function="walkingarea">
        <lane id=":293695883_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.79" width="3.20" shape="1011.91,843.01 1012.25,846.19 1012.59,849.37 1011.75,850.88 1008.87,852.28 1005.99,853.67"/>
    </edge>
    <edge id=":293696006_0" function="internal">
        <lane id=":293696006_0_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="871.76,797.47 862.89,794.20"/>
    </edge>
    <edge id=":293696006_1" function="internal">
        <lane id=":293696006_1_0" index="0" allow="delivery" speed="5.56" length="10.40" shape="871.76,797.47 868.96,796.86 866.67,797.31 864.90,798.83 863.65,801.41"/>
    </edge>
    <edge id=":293696006_2" function="internal">
        <lane id=":293696006_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="871.76,797.47 870.36,797.80 869.70,798.41 869.80,799.30 870.64,800.47"/>
    </edge>
    <edge id=":293696006_3" function="internal">
        <lane id=":293696006_3_0" index="0" allow="delivery" speed="4.99" length="5.06" shape="866.69,802.38 867.30,801.13 868.17,800.39 869.28,800.17 870.64,800.47"/>
    </edge>
    <edge id=":293696006_4" function="internal">
        <lane id=":293696006_4_0" index="0" allow="delivery" speed="5.56" length="10.20" shape="866.69,802.38 867.19,799.59 866.72,797.29 865.29,795.50 862.89,794.20"/>
    </edge>
    <edge id=":293696006_5" function="internal">
        <lane id=":293696006_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="866.69,802.38 866.30,801.00 865.66,800.37 864.77,800.51 863.65,801.41"/>
    </edge>
    <edge id=":293696006_6" function="internal">
        <lane id=":293696006_6_0" index="0" allow="delivery" speed="5.18" length="5.18" shape="861.80,797.21 862.99,797.86 863.69,798.78 863.91,799.96 863.65,801.41"/>
    </edge>
    <edge id=":293696006_7" function="internal">
        <lane id=":293696006_7_0" index="0" allow="delivery" speed="5.56" length="9.42" shape="861.80,797.21 870.64,800.47"/>
    </edge>
    <edge id=":293696006_8" function="internal">
        <lane id=":293696006_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="861.80,797.21 863.20,796.87 863.85,796.25 863.75,795.36 862.89,794.20"/>
    </edge>
    <edge id=":293696007_0" function="internal">
        <lane id=":293696007_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="852.04,837.71 852.44,839.09 853.08,839.72 853.96,839.58 855.09,838.68"/>
    </edge>
    <edge id=":293696234_0" function="internal">
        <lane id=":293696234_0_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="963.03,830.63 954.11,827.64"/>
    </edge>
    <edge id=":293696234_1" function="internal">
        <lane id=":293696234_1_0" index="0" allow="delivery" speed="5.56" length="10.21" shape="963.03,830.63 960.28,830.12 958.03,830.62 956.29,832.13 955.05,834.64"/>
    </edge>
    <edge id=":293696234_2" function="internal">
        <lane id=":293696234_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="963.03,830.63 961.64,831.01 961.01,831.64 961.13,832.52 962.01,833.66"/>
    </edge>
    <edge id=":293696234_3" function="internal">
        <lane id=":293696234_3_0" index="0" allow="delivery" speed="5.03" length="5.01" shape="958.10,835.63 958.70,834.40 959.56,833.66 960.66,833.41 962.01,833.66"/>
    </edge>
    <edge id=":293696234_4" function="internal">
        <lane id=":293696234_4_0" index="0" allow="delivery" speed="5.56" length="10.17" shape="958.10,835.63 958.58,832.88 958.08,830.63 956.59,828.88 954.11,827.64"/>
    </edge>
    <edge id=":293696234_5" function="internal">
        <lane id=":293696234_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="958.10,835.63 957.71,834.25 957.07,833.62 956.19,833.75 955.05,834.64"/>
    </edge>
    <edge id=":293696234_6" function="internal">
        <lane id=":293696234_6_0" index="0" allow="delivery" speed="5.07" length="5.04" shape="953.10,830.68 954.32,831.29 955.05,832.16 955.30,833.27 955.05,834.64"/>
    </edge>
    <edge id=":293696234_7" function="internal">
        <lane id=":293696234_7_0" index="0" allow="delivery" speed="5.56" length="9.40" shape="953.10,830.68 962.01,833.66"/>
    </edge>
    <edge id=":293696234_8" function="internal">
        <lane id=":293696234_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="953.10,830.68 954.49,830.30 955.12,829.67 955.00,828.78 954.11,827.64"/>
    </edge>
    <edge id=":293696352_0" function="internal">
        <lane id=":293696352_0_0" index="0" allow="delivery" speed="5.56" length="9.56" shape="933.93,899.55 931.12,908.69"/>
    </edge>
    <edge id=":293696352_1" function="internal">
        <lane id=":293696352_1_0" index="0" allow="delivery" speed="5.56" length="10.26" shape="933.93,899.55 933.48,902.23 934.03,904.46 935.58,906.26 938.11,907.62"/>
    </edge>
    <edge id=":293696352_2" function="internal">
        <lane id=":293696352_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="933.93,899.55 934.32,900.94 934.96,901.57 935.84,901.44 936.97,900.54"/>
    </edge>
    <edge id=":293696352_3" function="internal">
        <lane id=":293696352_3_0" index="0" allow="delivery" speed="5.23" length="5.27" shape="939.24,904.63 937.90,903.92 937.07,903.00 936.76,901.88 936.97,900.54"/>
    </edge>
    <edge id=":293696352_4" function="internal">
        <lane id=":293696352_4_0" index="0" allow="delivery" speed="5.56" length="10.55" shape="939.24,904.63 936.39,904.00 934.08,904.47 932.33,906.03 931.12,908.69"/>
    </edge>
    <edge id=":293696352_5" function="internal">
        <lane id=":293696352_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="939.24,904.63 937.84,904.96 937.18,905.56 937.27,906.45 938.11,907.62"/>
    </edge>
    <edge id=":293696352_6" function="internal">
        <lane id=":293696352_6_0" index="0" allow="delivery" speed="4.96" length="5.09" shape="934.19,909.59 934.77,908.30 935.62,907.55 936.74,907.32 938.11,907.62"/>
    </edge>
    <edge id=":293696352_7" function="internal">
        <lane id=":293696352_7_0" index="0" allow="delivery" speed="5.56" length="9.46" shape="934.19,909.59 936.97,900.54"/>
    </edge>
    <edge id=":293696352_8" function="internal">
        <lane id=":293696352_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="934.19,909.59 933.76,908.21 933.10,907.60 932.22,907.76 931.12,908.69"/>
    </edge>
    <edge id=":293696354_0" function="internal">
        <lane id=":293696354_0_0" index="0" allow="delivery" speed="5.02" length="5.03" shape="967.08,911.77 966.44,912.99 965.57,913.71 964.46,913.92 963.11,913.62"/>
    </edge>
    <edge id=":293696354_1" function="internal">
        <lane id=":293696354_1_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="967.08,911.77 963.81,920.63"/>
    </edge>
    <edge id=":293696354_2" function="internal">
        <lane id=":293696354_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="967.08,911.77 967.44,913.16 968.06,913.81 968.95,913.69 970.10,912.83"/>
    </edge>
    <edge id=":293696354_3" function="internal">
        <lane id=":293696354_3_0" index="0" allow="delivery" speed="5.56" length="9.55" shape="966.80,921.79 970.10,912.83"/>
    </edge>
    <edge id=":293696354_4" function="internal">
        <lane id=":293696354_4_0" index="0" allow="delivery" speed="5.56" length="10.24" shape="966.80,921.79 967.42,919.06 967.02,916.79 965.58,914.97 963.11,913.62"/>
    </edge>
    <edge id=":293696354_5" function="internal">
        <lane id=":293696354_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="966.80,921.79 966.48,920.38 965.88,919.72 964.99,919.80 963.81,920.63"/>
    </edge>
    <edge id=":293696354_6" function="internal">
        <lane id=":293696354_6_0" index="0" allow="delivery" speed="5.05" length="5.05" shape="961.98,916.61 963.20,917.28 963.92,918.18 964.12,919.29 963.81,920.63"/>
    </edge>
    <edge id=":293696354_7" function="internal">
        <lane id=":293696354_7_0" index="0" allow="delivery" speed="5.56" length="10.27" shape="961.98,916.61 964.74,917.23 967.01,916.80 968.80,915.33 970.10,912.83"/>
    </edge>
    <edge id=":293696354_8" function="internal">
        <lane id=":293696354_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="961.98,916.61 963.38,916.29 964.04,915.68 963.95,914.79 963.11,913.62"/>
    </edge>
    <edge id=":293696356_0" function="internal">
        <lane id=":293696356_0_0" index="0" allow="delivery" speed="5.56" length="10.40" shape="947.76,938.64 944.94,938.12 942.67,938.64 940.95,940.21 939.77,942.83"/>
    </edge>
    <edge id=":293696356_1" function="internal">
        <lane id=":293696356_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="947.76,938.64 946.37,939.01 945.73,939.64 945.86,940.53 946.74,941.67"/>
    </edge>
    <edge id=":293696356_2" function="internal">
        <lane id=":293696356_2_0" index="0" allow="delivery" speed="4.99" length="5.06" shape="942.85,943.71 943.42,942.44 944.26,941.67 945.36,941.42 946.74,941.67"/>
    </edge>
    <edge id=":293696356_3" function="internal">
        <lane id=":293696356_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="942.85,943.71 942.41,942.33 941.75,941.73 940.87,941.89 939.77,942.83"/>
    </edge>
    <edge id=":293696357_0" function="internal">
        <lane id=":293696357_0_0" index="0" allow="delivery" speed="5.69" length="6.71" shape="924.74,989.22 923.81,991.26 922.72,992.56 921.47,993.12 920.08,992.95"/>
    </edge>
    <edge id=":293696357_1" function="internal">
        <lane id=":293696357_1_0" index="0" allow="delivery" speed="6.95" length="11.66" shape="924.74,989.22 923.87,992.76 924.03,995.61 925.22,997.79 927.44,999.28"/>
    </edge>
    <edge id=":293696357_2" function="internal">
        <lane id=":293696357_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="924.74,989.22 925.09,990.62 925.71,991.26 926.60,991.16 927.76,990.30"/>
    </edge>
    <edge id=":293696357_3" function="internal">
        <lane id=":293696357_3_0" index="0" allow="delivery" speed="5.82" length="2.70" shape="928.68,996.33 927.62,995.53 927.11,994.26"/>
    </edge>
    <edge id=":293696357_4" function="internal">
        <lane id=":293696357_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.24" shape="928.68,996.33 920.08,992.95"/>
    </edge>
    <edge id=":293696357_7" function="internal">
        <lane id=":293696357_7_0" index="0" allow="delivery" speed="5.82" length="4.04" shape="927.11,994.26 927.16,992.51 927.76,990.30"/>
    </edge>
    <edge id=":293696357_5" function="internal">
        <lane id=":293696357_5_0" index="0" disallow="pedestrian" speed="8.33" length="9.10" shape="918.98,995.95 927.44,999.28"/>
    </edge>
    <edge id=":293696357_6" function="internal">
        <lane id=":293696357_6_0" index="0" allow="delivery" speed="6.95" length="2.82" shape="918.98,995.95 921.76,996.42"/>
    </edge>
    <edge id=":293696357_8" function="internal">
        <lane id=":293696357_8_0" index="0" allow="delivery" speed="6.95" length="9.04" shape="921.76,996.42 924.15,995.64 926.15,993.60 927.76,990.30"/>
    </edge>
    <edge id=":293696357_c0" function="crossing" crossingEdges="-26776014#4 26776014#4">
        <lane id=":293696357_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="928.59,992.72 922.56,990.56"/>
    </edge>
    <edge id=":293696357_c1" function="crossing" crossingEdges="-7782975#0 7782975#0">
        <lane id=":293696357_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="924.98,999.98 927.46,994.08"/>
    </edge>
    <edge id=":293696357_c2" function="crossing" crossingEdges="7782975#1 -7782975#1">
        <lane id=":293696357_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="922.51,992.14 920.30,998.15"/>
    </edge>
    <edge id=":293696357_w0" function="walkingarea">
        <lane id=":293696357_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.88" width="4.00" shape="929.26,990.84 930.08,993.01 929.30,994.85 928.94,994.59 928.73,994.17 928.65,993.58 928.71,992.83 928.92,991.92"/>
    </edge>
    <edge id=":293696357_w1" function="walkingarea">
        <lane id=":293696357_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.44" width="4.00" shape="923.13,999.21 926.82,1000.75 926.05,1002.60 917.73,999.33 918.42,997.46 922.18,998.84"/>
    </edge>
    <edge id=":293696357_w2" function="walkingarea">
        <lane id=":293696357_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="920.63,991.45 921.32,989.57 923.24,988.68 922.84,989.67 922.42,990.45 922.00,991.02 921.56,991.37 921.10,991.52"/>
    </edge>
    <edge id=":293696530_0" function="internal">
        <lane id=":293696530_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.47" shape="810.55,878.81 807.53,887.78"/>
    </edge>
    <edge id=":293696530_1" function="internal">
        <lane id=":293696530_1_0" index="0" allow="delivery" speed="7.34" length="3.02" shape="810.55,878.81 810.14,881.63 810.20,881.79"/>
    </edge>
    <edge id=":293696530_7" function="internal">
        <lane id=":293696530_7_0" index="0" allow="delivery" speed="7.34" length="8.91" shape="810.20,881.79 810.99,884.01 813.10,885.95 816.47,887.45"/>
    </edge>
    <edge id=":293696530_2" function="internal">
        <lane id=":293696530_2_0" index="0" allow="delivery" speed="5.68" length="6.74" shape="817.44,884.40 815.37,883.53 814.03,882.48 813.43,881.25 813.58,879.84"/>
    </edge>
    <edge id=":293696530_3" function="internal">
        <lane id=":293696530_3_0" index="0" allow="delivery" speed="7.38" length="11.84" shape="817.44,884.40 813.84,883.66 810.99,883.98 808.88,885.35 807.53,887.78"/>
    </edge>
    <edge id=":293696530_4" function="internal">
        <lane id=":293696530_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="817.44,884.40 816.05,884.80 815.43,885.44 815.57,886.33 816.47,887.45"/>
    </edge>
    <edge id=":293696530_5" function="internal">
        <lane id=":293696530_5_0" index="0" allow="delivery" speed="5.74" length="2.60" shape="810.57,888.79 811.30,887.61 812.39,887.07"/>
    </edge>
    <edge id=":293696530_6" function="internal">
        <lane id=":293696530_6_0" index="0" disallow="pedestrian" speed="13.89" length="9.44" shape="810.57,888.79 813.58,879.84"/>
    </edge>
    <edge id=":293696530_8" function="internal">
        <lane id=":293696530_8_0" index="0" allow="delivery" speed="5.74" length="4.15" shape="812.39,887.07 812.53,887.00 814.25,886.94 816.47,887.45"/>
    </edge>
    <edge id=":293696530_c0" function="crossing" crossingEdges="38167738#3 -38167738#3">
        <lane id=":293696530_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="814.44,882.25 808.39,880.18"/>
    </edge>
    <edge id=":293696530_c1" function="crossing" crossingEdges="26776026#0 -26776026#0">
        <lane id=":293696530_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="814.07,888.37 816.02,882.27"/>
    </edge>
    <edge id=":293696530_c2" function="crossing" crossingEdges="-38167738#2 38167738#2">
        <lane id=":293696530_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="806.64,885.38 812.72,887.39"/>
    </edge>
    <edge id=":293696530_w0" function="walkingarea">
        <lane id=":293696530_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.76" width="4.00" shape="807.27,883.48 806.01,887.28 804.11,886.65 807.14,877.64 809.03,878.29 807.74,882.07"/>
    </edge>
    <edge id=":293696530_w1" function="walkingarea">
        <lane id=":293696530_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="815.09,880.36 816.98,881.00 817.93,882.88 816.92,882.51 816.13,882.13 815.55,881.72 815.19,881.29 815.03,880.83"/>
    </edge>
    <edge id=":293696530_w2" function="walkingarea">
        <lane id=":293696530_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.84" width="4.00" shape="815.98,888.98 813.99,889.92 812.09,889.29 812.33,888.89 812.73,888.63 813.29,888.51 814.03,888.53 814.92,888.68"/>
    </edge>
    <edge id=":293696556_0" function="internal">
        <lane id=":293696556_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="852.93,899.45 854.32,899.07 854.95,898.43 854.82,897.55 853.93,896.41"/>
    </edge>
    <edge id=":293696558_0" function="internal">
        <lane id=":293696558_0_0" index="0" allow="delivery" speed="5.07" length="5.01" shape="826.84,884.14 826.23,885.37 825.37,886.12 824.27,886.38 822.92,886.16"/>
    </edge>
    <edge id=":293696558_1" function="internal">
        <lane id=":293696558_1_0" index="0" allow="delivery" speed="5.56" length="10.16" shape="826.84,884.14 826.35,886.88 826.85,889.12 828.34,890.86 830.83,892.10"/>
    </edge>
    <edge id=":293696558_2" function="internal">
        <lane id=":293696558_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="826.84,884.14 827.22,885.53 827.86,886.16 828.74,886.03 829.88,885.15"/>
    </edge>
    <edge id=":293696558_3" function="internal">
        <lane id=":293696558_3_0" index="0" allow="delivery" speed="5.04" length="5.00" shape="831.84,889.06 830.62,888.45 829.88,887.60 829.64,886.49 829.88,885.15"/>
    </edge>
    <edge id=":293696558_4" function="internal">
        <lane id=":293696558_4_0" index="0" allow="delivery" speed="5.56" length="9.38" shape="831.84,889.06 822.92,886.16"/>
    </edge>
    <edge id=":293696558_5" function="internal">
        <lane id=":293696558_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="831.84,889.06 830.45,889.45 829.82,890.08 829.95,890.96 830.83,892.10"/>
    </edge>
    <edge id=":293696558_6" function="internal">
        <lane id=":293696558_6_0" index="0" allow="delivery" speed="5.56" length="9.34" shape="821.95,889.20 830.83,892.10"/>
    </edge>
    <edge id=":293696558_7" function="internal">
        <lane id=":293696558_7_0" index="0" allow="delivery" speed="5.56" length="10.13" shape="821.95,889.20 824.68,889.66 826.91,889.14 828.64,887.63 829.88,885.15"/>
    </edge>
    <edge id=":293696558_8" function="internal">
        <lane id=":293696558_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="821.95,889.20 823.34,888.81 823.96,888.17 823.82,887.28 822.92,886.16"/>
    </edge>
    <edge id=":293696602_0" function="internal">
        <lane id=":293696602_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="857.93,884.95 859.32,884.56 859.95,883.93 859.82,883.04 858.93,881.91"/>
    </edge>
    <edge id=":296893556_0" function="internal">
        <lane id=":296893556_0_0" index="0" disallow="pedestrian" speed="8.33" length="6.96" shape="379.13,508.09 372.17,508.18"/>
    </edge>
    <edge id=":296893556_1" function="internal">
        <lane id=":296893556_1_0" index="0" allow="delivery" speed="5.21" length="6.45" shape="379.13,508.09 377.35,508.39 376.25,509.21 375.82,510.55 376.07,512.40"/>
    </edge>
    <edge id=":296893556_2" function="internal">
        <lane id=":296893556_2_0" index="0" allow="delivery" speed="6.94" length="8.33" shape="379.16,511.54 378.36,510.05 376.93,508.99 374.87,508.37 372.17,508.18"/>
    </edge>
    <edge id=":296893556_3" function="internal">
        <lane id=":296893556_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="379.16,511.54 378.06,510.60 377.19,510.43 376.52,511.03 376.07,512.40"/>
    </edge>
    <edge id=":296893556_w0" function="walkingarea">
        <lane id=":296893556_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.93" width="2.00" shape="372.15,506.58 372.13,504.58 379.06,504.49 379.10,506.49"/>
    </edge>
    <edge id=":296924344_0" function="internal">
        <lane id=":296924344_0_0" index="0" disallow="pedestrian" speed="13.89" length="14.63" shape="623.83,775.36 626.63,761.04"/>
        <lane id=":296924344_0_1" index="1" disallow="pedestrian" speed="13.89" length="14.63" shape="620.68,774.75 623.51,760.36"/>
    </edge>
    <edge id=":296924344_c0" function="crossing" crossingEdges="4314834#1">
        <lane id=":296924344_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="619.49,772.49 625.78,773.69"/>
    </edge>
    <edge id=":296924344_w0" function="walkingarea">
        <lane id=":296924344_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.78" width="4.00" shape="628.20,761.37 630.15,761.80 627.36,776.04 625.40,775.66 626.15,771.73"/>
    </edge>
    <edge id=":296924344_w1" function="walkingarea">
        <lane id=":296924344_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.48" width="4.00" shape="619.87,770.52 619.11,774.45 618.35,774.06 616.05,771.83 613.76,769.60"/>
    </edge>
    <edge id=":307961022_w0" function="walkingarea">
        <lane id=":307961022_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="845.43,915.95 848.55,916.66 851.67,917.37"/>
    </edge>
    <edge id=":307961027_w0" function="walkingarea">
        <lane id=":307961027_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.85" width="3.20" shape="814.79,724.34 813.58,727.31 816.96,728.68 815.76,731.64"/>
    </edge>
    <edge id=":339975562_0" function="internal">
        <lane id=":339975562_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="962.20,567.80 963.65,567.82 964.43,567.39 964.55,566.50 964.02,565.16"/>
    </edge>
    <edge id=":34673586_0" function="internal">
        <lane id=":34673586_0_0" index="0" disallow="pedestrian" speed="13.89" length="0.30" shape="186.22,624.99 186.51,625.02"/>
        <lane id=":34673586_0_1" index="1" disallow="pedestrian" speed="13.89" length="0.30" shape="186.48,621.80 186.79,621.83"/>
    </edge>
    <edge id=":34673586_w0" function="walkingarea">
        <lane id=":34673586_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.27" width="2.00" shape="186.37,626.61 186.19,628.60 185.93,628.58 186.09,626.59"/>
    </edge>
    <edge id=":34677652_0" function="internal">
        <lane id=":34677652_0_0" index="0" disallow="pedestrian" speed="8.33" length="12.48" shape="590.79,859.17 588.75,858.40 586.84,856.57 585.05,853.70 583.37,849.77"/>
    </edge>
    <edge id=":34677652_1" function="internal">
        <lane id=":34677652_1_0" index="0" disallow="pedestrian" speed="8.33" length="15.66" shape="590.79,859.17 575.24,857.30"/>
    </edge>
    <edge id=":34677652_2" function="internal">
        <lane id=":34677652_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="590.79,859.17 589.50,859.83 589.01,860.57 589.31,861.42 590.41,862.35"/>
    </edge>
    <edge id=":34677652_3" function="internal">
        <lane id=":34677652_3_0" index="0" disallow="pedestrian" speed="8.33" length="15.67" shape="574.85,860.48 590.41,862.35"/>
    </edge>
    <edge id=":34677652_4" function="internal">
        <lane id=":34677652_4_0" index="0" disallow="pedestrian" speed="7.79" length="18.18" shape="574.85,860.48 580.25,860.40 583.47,858.59 584.51,855.05 583.37,849.77"/>
    </edge>
    <edge id=":34677652_5" function="internal">
        <lane id=":34677652_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="574.85,860.48 576.14,859.83 576.63,859.08 576.33,858.24 575.24,857.30"/>
    </edge>
    <edge id=":34677652_6" function="internal">
        <lane id=":34677652_6_0" index="0" disallow="pedestrian" speed="6.18" length="10.93" shape="580.36,850.86 581.05,854.03 580.42,856.16 578.48,857.25 575.24,857.30"/>
    </edge>
    <edge id=":34677652_7" function="internal">
        <lane id=":34677652_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.99" shape="580.36,850.86 582.45,855.61 584.82,859.11 587.48,861.36 590.41,862.35"/>
    </edge>
    <edge id=":34677652_8" function="internal">
        <lane id=":34677652_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="580.36,850.86 581.52,851.72 582.41,851.82 583.03,851.17 583.37,849.77"/>
    </edge>
    <edge id=":34677652_c0" function="crossing" crossingEdges="-4304448#1 4304448#1">
        <lane id=":34677652_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="588.24,863.71 588.99,857.35"/>
    </edge>
    <edge id=":34677652_c1" function="crossing" crossingEdges="206498911#0 -206498911#0">
        <lane id=":34677652_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="577.42,855.95 576.65,862.31"/>
    </edge>
    <edge id=":34677652_c2" function="crossing" crossingEdges="8034799#0 -8034799#0">
        <lane id=":34677652_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="585.56,851.11 579.54,853.29"/>
    </edge>
    <edge id=":34677652_w0" function="walkingarea">
        <lane id=":34677652_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.30" width="4.00" shape="584.88,849.23 586.76,848.54 591.21,855.60 590.98,857.59 589.92,857.25 588.87,856.49 587.85,855.31 586.84,853.70 585.85,851.67"/>
    </edge>
    <edge id=":34677652_w1" function="walkingarea">
        <lane id=":34677652_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.88" width="4.00" shape="586.25,863.47 590.22,863.94 589.99,865.93 574.42,864.05 574.66,862.06 578.63,862.55"/>
    </edge>
    <edge id=":34677652_w2" function="walkingarea">
        <lane id=":34677652_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="575.43,855.71 575.67,853.73 576.98,852.09 578.86,851.41 579.26,852.90 579.27,854.08 578.90,854.95 578.13,855.51 576.98,855.77"/>
    </edge>
    <edge id=":34677659_0" function="internal">
        <lane id=":34677659_0_0" index="0" disallow="pedestrian" speed="8.33" length="7.70" shape="557.43,774.13 556.71,771.96 556.25,770.45 555.97,768.91 555.82,766.64"/>
    </edge>
    <edge id=":34677659_1" function="internal">
        <lane id=":34677659_1_0" index="0" allow="delivery" speed="6.95" length="3.16" shape="557.43,774.13 556.01,771.46 555.89,771.38"/>
    </edge>
    <edge id=":34677659_7" function="internal">
        <lane id=":34677659_7_0" index="0" allow="delivery" speed="6.95" length="9.19" shape="555.89,771.38 553.84,770.03 550.93,769.84 547.26,770.90"/>
    </edge>
    <edge id=":34677659_2" function="internal">
        <lane id=":34677659_2_0" index="0" allow="delivery" speed="5.62" length="6.89" shape="548.49,773.85 550.68,773.17 552.39,773.16 553.62,773.80 554.38,775.10"/>
    </edge>
    <edge id=":34677659_3" function="internal">
        <lane id=":34677659_3_0" index="0" allow="delivery" speed="6.95" length="10.87" shape="548.49,773.85 551.76,772.23 554.07,770.49 555.42,768.63 555.82,766.64"/>
    </edge>
    <edge id=":34677659_4" function="internal">
        <lane id=":34677659_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="548.49,773.85 549.29,772.65 549.36,771.76 548.68,771.18 547.26,770.90"/>
    </edge>
    <edge id=":34677659_5" function="internal">
        <lane id=":34677659_5_0" index="0" allow="delivery" speed="6.70" length="3.01" shape="552.62,766.77 552.32,767.73 551.32,768.74 550.83,769.05"/>
    </edge>
    <edge id=":34677659_6" function="internal">
        <lane id=":34677659_6_0" index="0" disallow="pedestrian" speed="8.33" length="8.56" shape="552.62,766.77 552.79,769.29 553.08,771.00 553.58,772.68 554.38,775.10"/>
    </edge>
    <edge id=":34677659_8" function="internal">
        <lane id=":34677659_8_0" index="0" allow="delivery" speed="6.70" length="4.02" shape="550.83,769.05 549.64,769.79 547.26,770.90"/>
    </edge>
    <edge id=":34677659_c0" function="crossing" crossingEdges="-8034799#3 8034799#3">
        <lane id=":34677659_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="552.25,773.67 558.35,771.74"/>
    </edge>
    <edge id=":34677659_c1" function="crossing" crossingEdges="24038534#0 -24038534#0">
        <lane id=":34677659_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="548.50,768.65 550.95,774.56"/>
    </edge>
    <edge id=":34677659_c2" function="crossing" crossingEdges="8034799#4 -8034799#4">
        <lane id=":34677659_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="557.50,768.58 551.10,768.83"/>
    </edge>
    <edge id=":34677659_w0" function="walkingarea">
        <lane id=":34677659_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.21" width="4.00" shape="557.42,766.58 559.42,766.50 560.86,773.04 558.95,773.65 558.47,772.18 558.10,771.08 557.83,770.17 557.64,769.25 557.51,768.12"/>
    </edge>
    <edge id=":34677659_w1" function="walkingarea">
        <lane id=":34677659_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.81" width="4.00" shape="552.85,775.58 550.94,776.18 549.11,775.33 550.11,774.96 550.96,774.76 551.66,774.72 552.21,774.84 552.61,775.13"/>
    </edge>
    <edge id=":34677659_w2" function="walkingarea">
        <lane id=":34677659_w2_0" index="0" allow="pedestrian" speed="1.00" length="2.40" width="4.00" shape="546.65,769.42 549.03,766.91 551.02,766.83 550.78,767.34 550.11,767.86 549.20,768.36 548.20,768.80 547.30,769.16"/>
    </edge>
    <edge id=":34677711_0" function="internal">
        <lane id=":34677711_0_0" index="0" disallow="pedestrian" speed="8.33" length="14.48" shape="534.94,351.73 533.85,337.29"/>
    </edge>
    <edge id=":34677711_1" function="internal">
        <lane id=":34677711_1_0" index="0" disallow="pedestrian" speed="7.82" length="4.41" shape="534.94,351.73 533.91,347.45"/>
    </edge>
    <edge id=":34677711_2" function="internal">
        <lane id=":34677711_2_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="534.94,351.73 534.03,350.61"/>
    </edge>
    <edge id=":34677711_9" function="internal">
        <lane id=":34677711_9_0" index="0" disallow="pedestrian" speed="7.82" length="11.76" shape="533.91,347.45 533.86,347.25 531.63,344.58 528.26,343.73 523.75,344.70"/>
    </edge>
    <edge id=":34677711_10" function="internal">
        <lane id=":34677711_10_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="534.03,350.61 533.20,350.29 532.44,350.76 531.76,352.03"/>
    </edge>
    <edge id=":34677711_3" function="internal">
        <lane id=":34677711_3_0" index="0" disallow="pedestrian" speed="6.27" length="9.97" shape="524.86,347.70 527.64,347.10 529.72,347.63 531.09,349.27 531.76,352.03"/>
    </edge>
    <edge id=":34677711_4" function="internal">
        <lane id=":34677711_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.77" shape="524.86,347.70 528.91,345.76 531.76,343.38 533.41,340.56 533.85,337.29"/>
    </edge>
    <edge id=":34677711_5" function="internal">
        <lane id=":34677711_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="524.86,347.70 525.71,346.53 525.81,345.64 525.16,345.03 523.75,344.70"/>
    </edge>
    <edge id=":34677711_6" function="internal">
        <lane id=":34677711_6_0" index="0" disallow="pedestrian" speed="7.95" length="6.67" shape="530.65,337.44 530.30,339.63 529.03,341.57 527.35,342.88"/>
    </edge>
    <edge id=":34677711_7" function="internal">
        <lane id=":34677711_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.63" shape="530.65,337.44 531.76,352.03"/>
    </edge>
    <edge id=":34677711_8" function="internal">
        <lane id=":34677711_8_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="530.65,337.44 531.50,338.60"/>
    </edge>
    <edge id=":34677711_11" function="internal">
        <lane id=":34677711_11_0" index="0" disallow="pedestrian" speed="7.95" length="4.04" shape="527.35,342.88 526.85,343.26 523.75,344.70"/>
    </edge>
    <edge id=":34677711_12" function="internal">
        <lane id=":34677711_12_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="531.50,338.60 532.32,338.97 533.10,338.53 533.85,337.29"/>
    </edge>
    <edge id=":34677711_c0" function="crossing" crossingEdges="33070760#1 -33070760#1">
        <lane id=":34677711_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="529.97,350.20 536.35,349.59"/>
    </edge>
    <edge id=":34677711_c1" function="crossing" crossingEdges="5088373#0 -5088373#0">
        <lane id=":34677711_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="525.08,342.50 527.29,348.51"/>
    </edge>
    <edge id=":34677711_c2" function="crossing" crossingEdges="-33070760#0 33070760#0">
        <lane id=":34677711_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="535.54,339.21 529.14,339.51"/>
    </edge>
    <edge id=":34677711_w0" function="walkingarea">
        <lane id=":34677711_w0_0" index="0" allow="pedestrian" speed="1.00" length="7.98" width="4.00" shape="535.63,341.21 535.44,337.22 537.44,337.12 542.12,343.66 540.91,346.62 539.69,349.58 538.53,351.39 536.54,351.58 536.16,347.60"/>
    </edge>
    <edge id=":34677711_w1" function="walkingarea">
        <lane id=":34677711_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.35" width="4.00" shape="530.16,352.19 528.17,352.38 526.11,351.08 525.42,349.20 526.75,348.84 527.86,348.83 528.76,349.15 529.44,349.82 529.91,350.83"/>
    </edge>
    <edge id=":34677711_w2" function="walkingarea">
        <lane id=":34677711_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.86" width="4.00" shape="523.20,343.20 522.51,341.32 527.05,337.61 529.05,337.52 528.93,338.64 528.47,339.69 527.67,340.67 526.52,341.58 525.03,342.42"/>
    </edge>
    <edge id=":34677731_0" function="internal">
        <lane id=":34677731_0_0" index="0" disallow="pedestrian" speed="8.33" length="12.81" shape="383.15,387.22 382.13,391.51 380.75,394.67 379.01,396.70 376.90,397.59"/>
    </edge>
    <edge id=":34677731_1" function="internal">
        <lane id=":34677731_1_0" index="0" disallow="pedestrian" speed="7.80" length="18.81" shape="383.15,387.22 382.93,392.87 384.62,396.22 388.23,397.28 393.74,396.04"/>
    </edge>
    <edge id=":34677731_2" function="internal">
        <lane id=":34677731_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="383.15,387.22 383.74,388.54 384.46,389.07 385.31,388.81 386.31,387.77"/>
    </edge>
    <edge id=":34677731_3" function="internal">
        <lane id=":34677731_3_0" index="0" disallow="pedestrian" speed="6.17" length="7.05" shape="392.63,393.04 389.34,393.78 387.18,393.15 386.54,391.87"/>
    </edge>
    <edge id=":34677731_4" function="internal">
        <lane id=":34677731_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.43" shape="392.63,393.04 388.07,394.78 384.93,395.94 381.70,396.78 376.90,397.59"/>
    </edge>
    <edge id=":34677731_5" function="internal">
        <lane id=":34677731_5_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="392.63,393.04 391.78,394.20"/>
    </edge>
    <edge id=":34677731_9" function="internal">
        <lane id=":34677731_9_0" index="0" disallow="pedestrian" speed="6.17" length="4.19" shape="386.54,391.87 386.17,391.14 386.31,387.77"/>
    </edge>
    <edge id=":34677731_10" function="internal">
        <lane id=":34677731_10_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="391.78,394.20 391.69,395.09 392.34,395.70 393.74,396.04"/>
    </edge>
    <edge id=":34677731_6" function="internal">
        <lane id=":34677731_6_0" index="0" disallow="pedestrian" speed="8.33" length="17.11" shape="377.36,400.76 382.35,399.92 385.71,399.05 388.99,397.85 393.74,396.04"/>
    </edge>
    <edge id=":34677731_7" function="internal">
        <lane id=":34677731_7_0" index="0" disallow="pedestrian" speed="8.33" length="3.35" shape="377.36,400.76 380.49,399.57"/>
    </edge>
    <edge id=":34677731_8" function="internal">
        <lane id=":34677731_8_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="377.36,400.76 378.43,399.79"/>
    </edge>
    <edge id=":34677731_11" function="internal">
        <lane id=":34677731_11_0" index="0" disallow="pedestrian" speed="8.33" length="13.47" shape="380.49,399.57 383.03,397.02 384.97,393.08 386.31,387.77"/>
    </edge>
    <edge id=":34677731_12" function="internal">
        <lane id=":34677731_12_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="378.43,399.79 378.72,398.95 378.21,398.21 376.90,397.59"/>
    </edge>
    <edge id=":34677731_c0" function="crossing" crossingEdges="8013387 -8013387">
        <lane id=":34677731_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="387.54,390.01 381.23,388.92"/>
    </edge>
    <edge id=":34677731_c1" function="crossing" crossingEdges="-5088373#0 5088373#0">
        <lane id=":34677731_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="392.42,398.23 390.20,392.23"/>
    </edge>
    <edge id=":34677731_c2" function="crossing" crossingEdges="5088373#1 -5088373#1">
        <lane id=":34677731_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="378.66,395.72 379.57,402.06"/>
    </edge>
    <edge id=":34677731_w0" function="walkingarea">
        <lane id=":34677731_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.30" width="4.00" shape="376.68,396.01 376.39,394.03 379.60,386.61 381.58,386.95 381.03,389.58 380.37,391.76 379.61,393.50 378.74,394.78 377.76,395.62"/>
    </edge>
    <edge id=":34677731_w1" function="walkingarea">
        <lane id=":34677731_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="387.88,388.04 389.85,388.38 391.39,389.66 392.08,391.54 390.54,391.96 389.33,391.99 388.47,391.61 387.93,390.82 387.74,389.63"/>
    </edge>
    <edge id=":34677731_w2" function="walkingarea">
        <lane id=":34677731_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.27" width="4.00" shape="394.29,397.54 394.99,399.42 387.40,403.93 384.28,404.65 381.16,405.36 377.87,404.32 377.59,402.34 381.25,401.76 383.93,401.21 386.11,400.60 388.25,399.85 390.82,398.85"/>
    </edge>
    <edge id=":34677738_0" function="internal">
        <lane id=":34677738_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="396.23,330.44 395.64,329.12 394.92,328.59 394.07,328.85 393.07,329.90"/>
    </edge>
    <edge id=":34677738_w0" function="walkingarea">
        <lane id=":34677738_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="391.50,329.62 389.53,329.28 399.77,331.06 397.80,330.72"/>
    </edge>
    <edge id=":348042902_0" function="internal">
        <lane id=":348042902_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="989.02,901.44 990.40,901.02 991.01,900.36 990.85,899.48 989.93,898.37"/>
    </edge>
    <edge id=":348042902_w0" function="walkingarea">
        <lane id=":348042902_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="990.38,896.84 993.36,897.99 996.35,899.15"/>
    </edge>
    <edge id=":34814866_0" function="internal">
        <lane id=":34814866_0_0" index="0" disallow="pedestrian" speed="6.29" length="9.89" shape="980.89,391.37 979.65,393.89 977.96,395.20 975.83,395.28 973.25,394.16"/>
    </edge>
    <edge id=":34814866_1" function="internal">
        <lane id=":34814866_1_0" index="0" disallow="pedestrian" speed="8.33" length="16.10" shape="980.89,391.37 979.40,395.91 978.28,398.99 976.97,401.98 974.88,406.28"/>
    </edge>
    <edge id=":34814866_2" function="internal">
        <lane id=":34814866_2_0" index="0" disallow="pedestrian" speed="8.33" length="16.16" shape="980.89,391.37 980.02,395.77 980.50,399.59 982.31,402.83 985.46,405.48"/>
    </edge>
    <edge id=":34814866_3" function="internal">
        <lane id=":34814866_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="980.89,391.37 981.28,392.76 981.91,393.39 982.80,393.26 983.93,392.37"/>
    </edge>
    <edge id=":34814866_4" function="internal">
        <lane id=":34814866_4_0" index="0" disallow="pedestrian" speed="8.07" length="11.85" shape="987.14,402.76 984.88,400.84 983.59,398.46 983.27,395.64 983.93,392.37"/>
    </edge>
    <edge id=":34814866_5" function="internal">
        <lane id=":34814866_5_0" index="0" disallow="pedestrian" speed="8.33" length="16.34" shape="987.14,402.76 973.25,394.16"/>
    </edge>
    <edge id=":34814866_6" function="internal">
        <lane id=":34814866_6_0" index="0" disallow="pedestrian" speed="7.92" length="14.89" shape="987.14,402.76 983.35,401.11 980.04,401.15 977.22,402.87 974.88,406.28"/>
    </edge>
    <edge id=":34814866_7" function="internal">
        <lane id=":34814866_7_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="987.14,402.76 985.70,402.81 984.94,403.28 984.86,404.17 985.46,405.48"/>
    </edge>
    <edge id=":34814866_8" function="internal">
        <lane id=":34814866_8_0" index="0" disallow="pedestrian" speed="6.41" length="9.36" shape="977.75,407.70 979.22,405.55 981.00,404.47 983.07,404.45 985.46,405.48"/>
    </edge>
    <edge id=":34814866_9" function="internal">
        <lane id=":34814866_9_0" index="0" disallow="pedestrian" speed="8.33" length="16.55" shape="977.75,407.70 979.90,403.28 981.25,400.20 982.40,397.03 983.93,392.37"/>
    </edge>
    <edge id=":34814866_10" function="internal">
        <lane id=":34814866_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.93" shape="977.75,407.70 978.99,403.76 978.65,400.20 976.74,396.99 973.25,394.16"/>
    </edge>
    <edge id=":34814866_11" function="internal">
        <lane id=":34814866_11_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="977.75,407.70 977.56,406.27 977.02,405.55 976.13,405.56 974.88,406.28"/>
    </edge>
    <edge id=":34814866_12" function="internal">
        <lane id=":34814866_12_0" index="0" disallow="pedestrian" speed="7.41" length="11.13" shape="971.56,396.88 974.05,398.88 975.44,401.12 975.71,403.58 974.88,406.28"/>
    </edge>
    <edge id=":34814866_13" function="internal">
        <lane id=":34814866_13_0" index="0" disallow="pedestrian" speed="8.33" length="16.34" shape="971.56,396.88 985.46,405.48"/>
    </edge>
    <edge id=":34814866_14" function="internal">
        <lane id=":34814866_14_0" index="0" disallow="pedestrian" speed="7.83" length="16.01" shape="971.56,396.88 975.73,398.70 979.18,398.56 981.92,396.45 983.93,392.37"/>
    </edge>
    <edge id=":34814866_15" function="internal">
        <lane id=":34814866_15_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="971.56,396.88 973.01,396.83 973.77,396.36 973.85,395.47 973.25,394.16"/>
    </edge>
    <edge id=":34814866_c0" function="crossing" crossingEdges="159243113 -159243113">
        <lane id=":34814866_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="984.83,394.77 978.75,392.77"/>
    </edge>
    <edge id=":34814866_c1" function="crossing" crossingEdges="5229164#1 -5229164#1">
        <lane id=":34814866_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="982.92,405.79 986.28,400.35"/>
    </edge>
    <edge id=":34814866_c2" function="crossing" crossingEdges="-165574143 165574143">
        <lane id=":34814866_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="974.33,403.78 980.07,406.61"/>
    </edge>
    <edge id=":34814866_c3" function="crossing" crossingEdges="-5229164#0 5229164#0">
        <lane id=":34814866_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="975.79,393.85 972.42,399.29"/>
    </edge>
    <edge id=":34814866_w0" function="walkingarea">
        <lane id=":34814866_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.35" width="4.00" shape="974.09,392.80 975.15,391.10 977.47,390.25 979.37,390.87 978.83,392.13 978.16,393.01 977.34,393.51 976.40,393.65 975.31,393.41"/>
    </edge>
    <edge id=":34814866_w1" function="walkingarea">
        <lane id=":34814866_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.32" width="4.00" shape="985.45,392.87 987.35,393.49 989.03,399.70 987.98,401.40 986.68,400.40 985.73,399.24 985.14,397.90 984.89,396.39 985.00,394.71"/>
    </edge>
    <edge id=":34814866_w2" function="walkingarea">
        <lane id=":34814866_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.32" width="4.00" shape="984.62,406.84 983.57,408.54 980.98,409.29 979.19,408.40 979.85,407.31 980.61,406.55 981.47,406.13 982.43,406.03 983.47,406.27"/>
    </edge>
    <edge id=":34814866_w3" function="walkingarea">
        <lane id=":34814866_w3_0" index="0" allow="pedestrian" speed="1.00" length="4.66" width="4.00" shape="973.45,405.57 971.65,404.69 969.67,399.93 970.72,398.24 972.14,399.28 973.18,400.39 973.83,401.58 974.09,402.84 973.96,404.17"/>
    </edge>
    <edge id=":34814874_0" function="internal">
        <lane id=":34814874_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="803.99,289.51 802.55,289.57 801.79,290.05 801.72,290.94 802.33,292.25"/>
    </edge>
    <edge id=":34814874_w0" function="walkingarea">
        <lane id=":34814874_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="801.49,293.61 800.45,295.32 805.87,286.44 804.83,288.15"/>
    </edge>
    <edge id=":35510535_0" function="internal">
        <lane id=":35510535_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="307.33,404.04 306.20,404.93 305.87,405.76 306.33,406.52 307.59,407.22"/>
    </edge>
    <edge id=":35510535_w0" function="walkingarea">
        <lane id=":35510535_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="307.72,408.82 307.88,410.81 307.04,400.45 307.20,402.44"/>
    </edge>
    <edge id=":35651461_0" function="internal">
        <lane id=":35651461_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.21" shape="546.61,506.50 545.99,497.31"/>
    </edge>
    <edge id=":35651461_1" function="internal">
        <lane id=":35651461_1_0" index="0" disallow="pedestrian" speed="7.07" length="10.43" shape="546.61,506.50 545.95,505.09 544.20,504.10 541.34,503.53 537.39,503.39"/>
    </edge>
    <edge id=":35651461_2" function="internal">
        <lane id=":35651461_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="546.61,506.50 545.73,505.36 544.91,505.01 544.13,505.46 543.42,506.71"/>
    </edge>
    <edge id=":35651461_3" function="internal">
        <lane id=":35651461_3_0" index="0" disallow="pedestrian" speed="6.45" length="9.21" shape="542.80,497.52 542.61,500.06 541.64,501.88 539.90,502.99 537.39,503.39"/>
    </edge>
    <edge id=":35651461_4" function="internal">
        <lane id=":35651461_4_0" index="0" disallow="pedestrian" speed="8.33" length="9.21" shape="542.80,497.52 543.42,506.71"/>
    </edge>
    <edge id=":35651461_5" function="internal">
        <lane id=":35651461_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="542.80,497.52 543.67,498.66 544.50,499.01 545.27,498.56 545.99,497.31"/>
    </edge>
    <edge id=":35651461_c0" function="crossing" crossingEdges="25363135#0 -25363135#0">
        <lane id=":35651461_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="541.69,504.82 548.07,504.40"/>
    </edge>
    <edge id=":35651461_c1" function="crossing" crossingEdges="7745716#0">
        <lane id=":35651461_c1_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="539.37,501.76 539.42,504.96"/>
    </edge>
    <edge id=":35651461_c2" function="crossing" crossingEdges="-33070760#3 33070760#3">
        <lane id=":35651461_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="547.72,499.19 541.33,499.63"/>
    </edge>
    <edge id=":35651461_w0" function="walkingarea">
        <lane id=":35651461_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.58" width="4.00" shape="547.86,501.19 547.58,497.20 549.58,497.06 550.20,506.26 548.20,506.39 547.94,502.40"/>
    </edge>
    <edge id=":35651461_w1" function="walkingarea">
        <lane id=":35651461_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.30" width="4.00" shape="541.82,506.82 539.82,506.95 537.42,504.99 538.73,505.02 539.81,505.17 540.66,505.42 541.27,505.77 541.66,506.24"/>
    </edge>
    <edge id=":35651461_w2" function="walkingarea">
        <lane id=":35651461_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.31" width="4.00" shape="537.37,501.79 537.34,499.79 539.20,497.77 541.20,497.63 541.17,498.88 540.90,499.91 540.38,500.72 539.62,501.30 538.62,501.66"/>
    </edge>
    <edge id=":363611097_w0" function="walkingarea">
        <lane id=":363611097_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="316.13,515.82 317.94,518.46 314.32,513.18 316.13,515.82"/>
    </edge>
    <edge id=":36745051_0" function="internal">
        <lane id=":36745051_0_0" index="0" allow="rail_urban" speed="20.84" length="2.96" shape="1137.18,612.11 1139.64,613.74"/>
    </edge>
    <edge id=":36745051_1" function="internal">
        <lane id=":36745051_1_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1137.18,612.11 1138.62,612.09 1139.39,611.64 1139.49,610.75 1138.92,609.43"/>
    </edge>
    <edge id=":36745051_2" function="internal">
        <lane id=":36745051_2_0" index="0" allow="rail_urban" speed="27.78" length="2.98" shape="1137.18,612.11 1139.64,613.74"/>
        <lane id=":36745051_2_1" index="1" allow="rail_urban" speed="27.78" length="2.98" shape="1138.92,609.43 1141.43,611.09"/>
    </edge>
    <edge id=":36745051_4" function="internal">
        <lane id=":36745051_4_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="1138.92,609.43 1138.92,609.43"/>
    </edge>
    <edge id=":36854115_0" function="internal">
        <lane id=":36854115_0_0" index="0" allow="delivery" speed="5.83" length="2.73" shape="879.33,672.82 878.59,673.95 877.35,674.54"/>
    </edge>
    <edge id=":36854115_1" function="internal">
        <lane id=":36854115_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.37" shape="879.33,672.82 876.34,681.70"/>
    </edge>
    <edge id=":36854115_7" function="internal">
        <lane id=":36854115_7_0" index="0" allow="delivery" speed="5.83" length="4.08" shape="877.35,674.54 875.59,674.60 873.31,674.12"/>
    </edge>
    <edge id=":36854115_2" function="internal">
        <lane id=":36854115_2_0" index="0" disallow="pedestrian" speed="8.33" length="9.34" shape="879.37,682.71 882.35,673.85"/>
    </edge>
    <edge id=":36854115_3" function="internal">
        <lane id=":36854115_3_0" index="0" allow="delivery" speed="6.95" length="3.01" shape="879.37,682.71 879.77,679.85 879.72,679.74"/>
    </edge>
    <edge id=":36854115_8" function="internal">
        <lane id=":36854115_8_0" index="0" allow="delivery" speed="6.95" length="9.01" shape="879.72,679.74 878.89,677.46 876.74,675.55 873.31,674.12"/>
    </edge>
    <edge id=":36854115_4" function="internal">
        <lane id=":36854115_4_0" index="0" allow="delivery" speed="5.67" length="6.77" shape="872.41,677.19 874.51,678.02 875.86,679.05 876.47,680.27 876.34,681.70"/>
    </edge>
    <edge id=":36854115_5" function="internal">
        <lane id=":36854115_5_0" index="0" allow="delivery" speed="6.95" length="11.77" shape="872.41,677.19 876.03,677.86 878.89,677.53 881.00,676.20 882.35,673.85"/>
    </edge>
    <edge id=":36854115_6" function="internal">
        <lane id=":36854115_6_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="872.41,677.19 873.78,676.76 874.39,676.11 874.24,675.22 873.31,674.12"/>
    </edge>
    <edge id=":36854115_c0" function="crossing" crossingEdges="38167741#2 -38167741#2">
        <lane id=":36854115_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="883.22,676.26 877.16,674.20"/>
    </edge>
    <edge id=":36854115_c1" function="crossing" crossingEdges="-38167741#1 38167741#1">
        <lane id=":36854115_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="875.45,679.30 881.52,681.32"/>
    </edge>
    <edge id=":36854115_c2" function="crossing" crossingEdges="5237597 -5237597">
        <lane id=":36854115_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="875.68,673.15 873.87,679.29"/>
    </edge>
    <edge id=":36854115_w0" function="walkingarea">
        <lane id=":36854115_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.90" width="4.00" shape="873.77,672.58 875.92,671.66 877.81,672.30 877.57,672.68 877.16,672.93 876.57,673.04 875.81,673.02 874.87,672.87"/>
    </edge>
    <edge id=":36854115_w1" function="walkingarea">
        <lane id=":36854115_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.65" width="4.00" shape="882.57,678.16 883.87,674.37 885.76,675.02 882.79,683.84 880.89,683.21 882.15,679.42"/>
    </edge>
    <edge id=":36854115_w2" function="walkingarea">
        <lane id=":36854115_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="874.82,681.20 872.92,680.57 871.95,678.72 872.97,679.07 873.76,679.44 874.35,679.84 874.72,680.26 874.88,680.72"/>
    </edge>
    <edge id=":36854116_0" function="internal">
        <lane id=":36854116_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="904.65,595.29 903.51,597.48 901.94,598.78 899.94,599.19 897.51,598.71"/>
    </edge>
    <edge id=":36854116_1" function="internal">
        <lane id=":36854116_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.29" shape="904.65,595.29 900.12,608.84"/>
    </edge>
    <edge id=":36854116_2" function="internal">
        <lane id=":36854116_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="904.65,595.29 905.01,596.68 905.63,597.33 906.52,597.22 907.67,596.35"/>
    </edge>
    <edge id=":36854116_3" function="internal">
        <lane id=":36854116_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.19" shape="903.17,609.80 907.67,596.35"/>
    </edge>
    <edge id=":36854116_4" function="internal">
        <lane id=":36854116_4_0" index="0" disallow="pedestrian" speed="8.07" length="14.10" shape="903.17,609.80 903.79,606.04 903.05,602.94 900.96,600.49 897.51,598.71"/>
    </edge>
    <edge id=":36854116_5" function="internal">
        <lane id=":36854116_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="903.17,609.80 902.77,608.42 902.13,607.79 901.24,607.93 900.12,608.84"/>
    </edge>
    <edge id=":36854116_6" function="internal">
        <lane id=":36854116_6_0" index="0" disallow="pedestrian" speed="6.59" length="9.06" shape="896.45,601.73 898.67,602.88 900.03,604.44 900.51,606.43 900.12,608.84"/>
    </edge>
    <edge id=":36854116_7" function="internal">
        <lane id=":36854116_7_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="896.45,601.73 900.26,602.49 903.40,601.84 905.87,599.80 907.67,596.35"/>
    </edge>
    <edge id=":36854116_8" function="internal">
        <lane id=":36854116_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="896.45,601.73 897.84,601.37 898.49,600.75 898.38,599.86 897.51,598.71"/>
    </edge>
    <edge id=":36854116_c0" function="crossing" crossingEdges="38167741#3 -38167741#3">
        <lane id=":36854116_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="908.52,598.77 902.48,596.64"/>
    </edge>
    <edge id=":36854116_c1" function="crossing" crossingEdges="-38167741#2 38167741#2">
        <lane id=":36854116_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="899.20,606.45 905.30,608.38"/>
    </edge>
    <edge id=":36854116_c2" function="crossing" crossingEdges="-5237595 5237595">
        <lane id=":36854116_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="899.93,597.86 897.80,603.90"/>
    </edge>
    <edge id=":36854116_w0" function="walkingarea">
        <lane id=":36854116_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="898.04,597.20 898.71,595.31 901.26,594.09 903.14,594.76 902.63,595.87 901.99,596.70 901.20,597.25 900.28,597.52 899.23,597.50"/>
    </edge>
    <edge id=":36854116_w1" function="walkingarea">
        <lane id=":36854116_w1_0" index="0" allow="pedestrian" speed="1.00" length="8.84" width="4.00" shape="907.85,600.65 909.18,596.88 911.07,597.54 906.60,610.89 904.69,610.29 905.90,606.47"/>
    </edge>
    <edge id=":36854116_w2" function="walkingarea">
        <lane id=":36854116_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="898.59,608.35 896.68,607.75 895.25,605.12 895.92,603.24 897.06,603.76 897.93,604.41 898.52,605.20 898.82,606.12 898.85,607.17"/>
    </edge>
    <edge id=":36854120_0" function="internal">
        <lane id=":36854120_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="838.27,663.77 836.89,664.20 836.28,664.85 836.44,665.74 837.36,666.84"/>
    </edge>
    <edge id=":378917495_0" function="internal">
        <lane id=":378917495_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.93" shape="803.85,359.89 801.52,358.11"/>
    </edge>
    <edge id=":378917495_1" function="internal">
        <lane id=":378917495_1_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="803.85,359.89 803.85,359.89"/>
    </edge>
    <edge id=":378917495_2" function="internal">
        <lane id=":378917495_2_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="803.85,359.89 802.41,359.76"/>
    </edge>
    <edge id=":378917495_9" function="internal">
        <lane id=":378917495_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="802.41,359.76 801.60,360.12 801.41,361.00 801.83,362.38"/>
    </edge>
    <edge id=":378917495_3" function="internal">
        <lane id=":378917495_3_0" index="0" disallow="pedestrian" speed="13.89" length="2.74" shape="799.66,360.71 801.83,362.38"/>
    </edge>
    <edge id=":378917495_4" function="internal">
        <lane id=":378917495_4_0" index="0" allow="rail_urban" speed="20.84" length="2.74" shape="799.66,360.71 801.83,362.38"/>
    </edge>
    <edge id=":378917495_5" function="internal">
        <lane id=":378917495_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="799.66,360.71 801.10,360.76 801.89,360.35 802.03,359.46 801.52,358.11"/>
    </edge>
    <edge id=":378917495_6" function="internal">
        <lane id=":378917495_6_0" index="0" allow="rail_urban" speed="20.84" length="2.74" shape="799.66,360.71 801.83,362.38"/>
    </edge>
    <edge id=":378917495_7" function="internal">
        <lane id=":378917495_7_0" index="0" allow="rail_urban" speed="27.78" length="2.93" shape="801.52,358.11 803.85,359.89"/>
    </edge>
    <edge id=":378917495_8" function="internal">
        <lane id=":378917495_8_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="801.52,358.11 801.52,358.11"/>
    </edge>
    <edge id=":378917495_w0" function="walkingarea">
        <lane id=":378917495_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.07" width="2.00" shape="802.46,356.81 803.62,355.19 806.11,357.09 804.86,358.65"/>
    </edge>
    <edge id=":378917495_w1" function="walkingarea">
        <lane id=":378917495_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.59" width="2.00" shape="800.83,363.62 799.57,365.17 797.55,363.64 798.72,362.01"/>
    </edge>
    <edge id=":381910193_w0" function="walkingarea">
        <lane id=":381910193_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="1080.28,859.93 1081.28,856.89 1079.28,862.97 1080.28,859.93"/>
    </edge>
    <edge id=":429587898_0" function="internal">
        <lane id=":429587898_0_0" index="0" allow="delivery" speed="5.03" length="5.07" shape="934.70,960.55 934.13,961.81 933.29,962.58 932.17,962.85 930.79,962.62"/>
    </edge>
    <edge id=":429587898_1" function="internal">
        <lane id=":429587898_1_0" index="0" allow="delivery" speed="5.56" length="9.50" shape="934.70,960.55 931.78,969.60"/>
    </edge>
    <edge id=":429587898_2" function="internal">
        <lane id=":429587898_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="934.70,960.55 935.14,961.93 935.80,962.53 936.68,962.37 937.77,961.43"/>
    </edge>
    <edge id=":429587898_3" function="internal">
        <lane id=":429587898_3_0" index="0" allow="delivery" speed="5.56" length="9.71" shape="934.79,970.68 937.77,961.43"/>
    </edge>
    <edge id=":429587898_4" function="internal">
        <lane id=":429587898_4_0" index="0" allow="delivery" speed="5.56" length="10.36" shape="934.79,970.68 935.37,967.88 934.89,965.60 933.36,963.85 930.79,962.62"/>
    </edge>
    <edge id=":429587898_5" function="internal">
        <lane id=":429587898_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="934.79,970.68 934.45,969.28 933.83,968.63 932.94,968.74 931.78,969.60"/>
    </edge>
    <edge id=":429587898_6" function="internal">
        <lane id=":429587898_6_0" index="0" allow="delivery" speed="5.00" length="5.05" shape="929.83,965.67 931.09,966.27 931.83,967.13 932.06,968.24 931.78,969.60"/>
    </edge>
    <edge id=":429587898_7" function="internal">
        <lane id=":429587898_7_0" index="0" allow="delivery" speed="5.56" length="10.33" shape="929.83,965.67 932.64,966.13 934.90,965.58 936.61,964.01 937.77,961.43"/>
    </edge>
    <edge id=":429587898_8" function="internal">
        <lane id=":429587898_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="929.83,965.67 931.21,965.27 931.84,964.62 931.69,963.74 930.79,962.62"/>
    </edge>
    <edge id=":429587899_0" function="internal">
        <lane id=":429587899_0_0" index="0" allow="delivery" speed="5.56" length="9.23" shape="943.41,824.06 934.71,820.98"/>
    </edge>
    <edge id=":429587899_1" function="internal">
        <lane id=":429587899_1_0" index="0" allow="delivery" speed="5.56" length="10.11" shape="943.41,824.06 940.69,823.56 938.46,824.05 936.71,825.53 935.44,827.99"/>
    </edge>
    <edge id=":429587899_2" function="internal">
        <lane id=":429587899_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="943.41,824.06 942.02,824.44 941.39,825.07 941.52,825.96 942.40,827.10"/>
    </edge>
    <edge id=":429587899_3" function="internal">
        <lane id=":429587899_3_0" index="0" allow="delivery" speed="5.05" length="4.99" shape="938.47,829.03 939.09,827.82 939.95,827.09 941.06,826.85 942.40,827.10"/>
    </edge>
    <edge id=":429587899_4" function="internal">
        <lane id=":429587899_4_0" index="0" allow="delivery" speed="5.56" length="10.08" shape="938.47,829.03 939.00,826.32 938.55,824.08 937.12,822.30 934.71,820.98"/>
    </edge>
    <edge id=":429587899_5" function="internal">
        <lane id=":429587899_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="938.47,829.03 938.10,827.64 937.48,827.00 936.59,827.12 935.44,827.99"/>
    </edge>
    <edge id=":429587899_6" function="internal">
        <lane id=":429587899_6_0" index="0" allow="delivery" speed="5.08" length="5.01" shape="933.59,823.98 934.78,824.63 935.49,825.52 935.71,826.64 935.44,827.99"/>
    </edge>
    <edge id=":429587899_7" function="internal">
        <lane id=":429587899_7_0" index="0" allow="delivery" speed="5.56" length="9.34" shape="933.59,823.98 942.40,827.10"/>
    </edge>
    <edge id=":429587899_8" function="internal">
        <lane id=":429587899_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="933.59,823.98 935.00,823.65 935.65,823.04 935.55,822.15 934.71,820.98"/>
    </edge>
    <edge id=":429587900_0" function="internal">
        <lane id=":429587900_0_0" index="0" allow="delivery" speed="5.56" length="9.91" shape="910.68,952.22 909.57,954.94 908.85,956.82 908.23,958.74 907.39,961.56"/>
    </edge>
    <edge id=":429587900_1" function="internal">
        <lane id=":429587900_1_0" index="0" allow="delivery" speed="5.56" length="10.43" shape="910.68,952.22 909.97,955.01 910.35,957.32 911.82,959.13 914.38,960.46"/>
    </edge>
    <edge id=":429587900_2" function="internal">
        <lane id=":429587900_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="910.68,952.22 910.96,953.63 911.55,954.31 912.44,954.24 913.64,953.44"/>
    </edge>
    <edge id=":429587900_3" function="internal">
        <lane id=":429587900_3_0" index="0" allow="delivery" speed="4.98" length="5.07" shape="915.43,957.44 914.19,956.80 913.48,955.91 913.30,954.79 913.64,953.44"/>
    </edge>
    <edge id=":429587900_4" function="internal">
        <lane id=":429587900_4_0" index="0" allow="delivery" speed="5.56" length="10.42" shape="915.43,957.44 912.61,956.89 910.33,957.39 908.59,958.94 907.39,961.56"/>
    </edge>
    <edge id=":429587900_5" function="internal">
        <lane id=":429587900_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="915.43,957.44 914.04,957.80 913.40,958.42 913.51,959.31 914.38,960.46"/>
    </edge>
    <edge id=":429587900_6" function="internal">
        <lane id=":429587900_6_0" index="0" allow="delivery" speed="4.99" length="5.07" shape="910.46,962.46 911.04,961.19 911.89,960.43 913.00,960.19 914.38,960.46"/>
    </edge>
    <edge id=":429587900_7" function="internal">
        <lane id=":429587900_7_0" index="0" allow="delivery" speed="5.56" length="9.57" shape="910.46,962.46 911.27,959.74 911.87,957.89 912.56,956.07 913.64,953.44"/>
    </edge>
    <edge id=":429587900_8" function="internal">
        <lane id=":429587900_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="910.46,962.46 910.03,961.08 909.38,960.47 908.50,960.63 907.39,961.56"/>
    </edge>
    <edge id=":429587901_w0" function="walkingarea">
        <lane id=":429587901_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.47" width="3.20" shape="913.38,933.85 910.34,932.86 913.54,932.93 913.54,933.13 913.53,933.28 913.51,933.40 913.49,933.52 913.45,933.66"/>
    </edge>
    <edge id=":429587901_w1" function="walkingarea">
        <lane id=":429587901_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.40" width="3.20" shape="913.54,932.93 916.74,933.00 916.73,933.39 916.71,933.69 916.68,933.93 916.63,934.17 916.55,934.46 916.43,934.83 913.38,933.85 913.45,933.66 913.49,933.52 913.51,933.40 913.53,933.28 913.54,933.13"/>
    </edge>
    <edge id=":429587902_w0" function="walkingarea">
        <lane id=":429587902_w0_0" index="0" allow="pedestrian" speed="1.00" length="7.96" width="3.20" shape="913.56,931.76 910.37,931.69 909.01,927.70 909.97,924.65 910.93,921.60 920.36,924.80 919.28,927.82 917.73,927.46 916.36,927.55 915.23,928.05 914.35,928.93 913.79,930.18"/>
    </edge>
    <edge id=":429587902_w1" function="walkingarea">
        <lane id=":429587902_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.35" width="3.20" shape="919.28,927.82 918.21,930.83 916.76,931.83 913.56,931.76 913.79,930.18 914.35,928.93 915.23,928.05 916.36,927.55 917.73,927.46"/>
    </edge>
    <edge id=":429587903_w0" function="walkingarea">
        <lane id=":429587903_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.12" width="3.20" shape="854.48,907.02 853.30,909.99 847.00,907.72 848.03,904.69 849.07,901.66 851.14,900.55 854.10,901.77 853.61,902.93 853.21,903.99 853.00,904.94 853.07,905.76 853.53,906.46"/>
    </edge>
    <edge id=":429587903_w1" function="walkingarea">
        <lane id=":429587903_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.19" width="3.20" shape="854.10,901.77 857.06,902.99 855.66,904.04 854.48,907.02 853.53,906.46 853.07,905.76 853.00,904.94 853.21,903.99 853.61,902.93"/>
    </edge>
    <edge id=":429587906_w0" function="walkingarea">
        <lane id=":429587906_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.08" width="3.20" shape="912.45,940.47 909.75,942.18 909.13,941.16 908.74,940.33 908.55,939.59 908.55,938.82 908.73,937.92 909.07,936.79 912.11,937.77 911.94,938.34 911.85,938.79 911.85,939.17 911.95,939.55 912.15,939.96"/>
    </edge>
    <edge id=":429587906_w1" function="walkingarea">
        <lane id=":429587906_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.36" width="3.20" shape="912.11,937.77 915.16,938.76 912.45,940.47 912.15,939.96 911.95,939.55 911.85,939.17 911.85,938.79 911.94,938.34"/>
    </edge>
    <edge id=":429587907_0" function="internal">
        <lane id=":429587907_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="905.72,967.24 906.15,968.62 906.81,969.23 907.69,969.07 908.80,968.14"/>
    </edge>
    <edge id=":429587908_0" function="internal">
        <lane id=":429587908_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="916.21,947.21 915.93,945.80 915.34,945.12 914.45,945.19 913.25,945.99"/>
    </edge>
    <edge id=":429587921_0" function="internal">
        <lane id=":429587921_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="925.53,926.63 925.90,928.03 926.52,928.67 927.41,928.55 928.56,927.68"/>
    </edge>
    <edge id=":429587940_0" function="internal">
        <lane id=":429587940_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="921.05,869.67 921.41,871.06 922.04,871.70 922.92,871.59 924.07,870.71"/>
    </edge>
    <edge id=":43242031_0" function="internal">
        <lane id=":43242031_0_0" index="0" disallow="pedestrian" speed="8.33" length="11.79" shape="547.30,397.29 543.65,395.80 540.98,394.11 539.30,392.24 538.60,390.18"/>
    </edge>
    <edge id=":43242031_1" function="internal">
        <lane id=":43242031_1_0" index="0" disallow="pedestrian" speed="7.79" length="17.39" shape="547.30,397.29 542.30,396.35 538.85,397.41 536.94,400.47 536.58,405.55"/>
    </edge>
    <edge id=":43242031_2" function="internal">
        <lane id=":43242031_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="547.30,397.29 545.91,397.66 545.27,398.29 545.40,399.18 546.28,400.32"/>
    </edge>
    <edge id=":43242031_3" function="internal">
        <lane id=":43242031_3_0" index="0" disallow="pedestrian" speed="6.21" length="10.55" shape="539.77,405.33 539.99,402.25 541.15,400.39 543.25,399.75 546.28,400.32"/>
    </edge>
    <edge id=":43242031_4" function="internal">
        <lane id=":43242031_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.20" shape="539.77,405.33 538.60,390.18"/>
    </edge>
    <edge id=":43242031_5" function="internal">
        <lane id=":43242031_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="539.77,405.33 538.90,404.19 538.07,403.84 537.30,404.29 536.58,405.55"/>
    </edge>
    <edge id=":43242031_6" function="internal">
        <lane id=":43242031_6_0" index="0" disallow="pedestrian" speed="8.33" length="15.11" shape="535.42,390.48 536.58,405.55"/>
    </edge>
    <edge id=":43242031_7" function="internal">
        <lane id=":43242031_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.46" shape="535.42,390.48 536.32,393.49 538.44,396.13 541.75,398.41 546.28,400.32"/>
    </edge>
    <edge id=":43242031_8" function="internal">
        <lane id=":43242031_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="535.42,390.48 536.33,391.60 537.16,391.92 537.92,391.45 538.60,390.18"/>
    </edge>
    <edge id=":43242031_c0" function="crossing" crossingEdges="5724308#0 -5724308#0">
        <lane id=":43242031_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="543.87,401.20 545.91,395.13"/>
    </edge>
    <edge id=":43242031_c1" function="crossing" crossingEdges="33070760#2 -33070760#2">
        <lane id=":43242031_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="534.85,403.66 541.24,403.23"/>
    </edge>
    <edge id=":43242031_c2" function="crossing" crossingEdges="-33070760#1 33070760#1">
        <lane id=":43242031_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="540.39,392.02 534.01,392.63"/>
    </edge>
    <edge id=":43242031_w0" function="walkingarea">
        <lane id=":43242031_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.76" width="4.00" shape="540.20,390.03 542.19,389.84 548.45,393.88 547.81,395.77 545.57,394.93 543.72,394.04 542.26,393.11 541.18,392.13 540.49,391.10"/>
    </edge>
    <edge id=":43242031_w1" function="walkingarea">
        <lane id=":43242031_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="545.77,401.84 545.13,403.73 543.37,405.09 541.37,405.22 541.40,403.74 541.71,402.63 542.30,401.89 543.17,401.50 544.33,401.49"/>
    </edge>
    <edge id=":43242031_w2" function="walkingarea">
        <lane id=":43242031_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.46" width="4.00" shape="534.72,401.66 534.99,405.65 532.99,405.79 531.83,390.82 533.83,390.63 534.20,394.62"/>
    </edge>
    <edge id=":43242035_0" function="internal">
        <lane id=":43242035_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.43" shape="727.94,467.85 732.38,455.15"/>
        <lane id=":43242035_0_1" index="1" disallow="pedestrian" speed="13.89" length="13.43" shape="724.93,466.78 729.35,454.12"/>
    </edge>
    <edge id=":43242035_2" function="internal">
        <lane id=":43242035_2_0" index="0" disallow="pedestrian" speed="6.68" length="9.60" shape="724.93,466.78 725.96,463.29 726.27,460.65 725.87,458.86 724.74,457.91"/>
    </edge>
    <edge id=":43242035_3" function="internal">
        <lane id=":43242035_3_0" index="0" disallow="pedestrian" speed="6.68" length="9.60" shape="723.69,460.93 725.15,460.90 726.58,459.75 727.98,457.49 729.35,454.12"/>
    </edge>
    <edge id=":43242035_4" function="internal">
        <lane id=":43242035_4_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="723.69,460.93 725.08,460.58 725.72,459.95 725.61,459.07 724.74,457.91"/>
    </edge>
    <edge id=":43242035_c0" function="crossing" crossingEdges="29136063#3">
        <lane id=":43242035_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="733.24,457.57 727.19,455.49"/>
    </edge>
    <edge id=":43242035_c1" function="crossing" crossingEdges="29136063#2">
        <lane id=":43242035_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="724.09,464.36 730.12,466.50"/>
    </edge>
    <edge id=":43242035_c2" function="crossing" crossingEdges="-5724308#2 5724308#2">
        <lane id=":43242035_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="727.16,457.07 725.04,463.11"/>
    </edge>
    <edge id=":43242035_w0" function="walkingarea">
        <lane id=":43242035_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.41" width="4.00" shape="732.59,459.46 733.89,455.67 735.78,456.32 731.34,469.05 729.45,468.39 730.79,464.62"/>
    </edge>
    <edge id=":43242035_w1" function="walkingarea">
        <lane id=":43242035_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="723.42,466.25 722.49,464.33 723.16,462.44 723.56,462.69 723.82,463.09 723.94,463.65 723.91,464.36 723.74,465.22"/>
    </edge>
    <edge id=":43242035_w2" function="walkingarea">
        <lane id=":43242035_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="725.27,456.40 725.93,454.52 727.84,453.60 727.45,454.59 727.05,455.38 726.63,455.95 726.19,456.32 725.74,456.47"/>
    </edge>
    <edge id=":43242043_0" function="internal">
        <lane id=":43242043_0_0" index="0" disallow="pedestrian" speed="13.89" length="13.52" shape="738.27,456.37 733.70,469.15"/>
        <lane id=":43242043_0_1" index="1" disallow="pedestrian" speed="13.89" length="13.52" shape="741.27,457.50 736.73,470.18"/>
    </edge>
    <edge id=":43242043_2" function="internal">
        <lane id=":43242043_2_0" index="0" disallow="pedestrian" speed="6.63" length="9.77" shape="741.27,457.50 740.17,461.00 739.86,463.65 740.33,465.45 741.58,466.40"/>
    </edge>
    <edge id=":43242043_3" function="internal">
        <lane id=":43242043_3_0" index="0" disallow="pedestrian" speed="6.77" length="9.75" shape="742.56,463.35 741.00,463.40 739.51,464.55 738.09,466.81 736.73,470.18"/>
    </edge>
    <edge id=":43242043_4" function="internal">
        <lane id=":43242043_4_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="742.56,463.35 741.17,463.75 740.55,464.39 740.69,465.27 741.58,466.40"/>
    </edge>
    <edge id=":43242043_c0" function="crossing" crossingEdges="33049438#0">
        <lane id=":43242043_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="742.06,459.94 736.07,457.67"/>
    </edge>
    <edge id=":43242043_c1" function="crossing" crossingEdges="5724307 -5724307">
        <lane id=":43242043_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="739.19,467.31 741.15,461.22"/>
    </edge>
    <edge id=":43242043_c2" function="crossing" crossingEdges="33049438#1">
        <lane id=":43242043_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="732.82,466.75 738.89,468.79"/>
    </edge>
    <edge id=":43242043_w0" function="walkingarea">
        <lane id=":43242043_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.53" width="4.00" shape="733.46,464.85 732.18,468.64 730.29,468.00 734.91,455.09 736.78,455.80 735.36,459.54"/>
    </edge>
    <edge id=":43242043_w1" function="walkingarea">
        <lane id=":43242043_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.81" width="4.00" shape="742.76,458.06 743.66,459.93 743.05,461.83 742.62,461.59 742.34,461.19 742.22,460.64 742.24,459.94 742.43,459.08"/>
    </edge>
    <edge id=":43242043_w2" function="walkingarea">
        <lane id=":43242043_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.88" width="4.00" shape="741.10,467.92 740.49,469.83 738.25,470.69 738.64,469.69 739.06,468.91 739.52,468.34 740.01,467.98 740.54,467.85"/>
    </edge>
    <edge id=":436828486_w0" function="walkingarea">
        <lane id=":436828486_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.48" width="3.20" shape="854.66,907.09 855.85,904.12 862.04,906.25 861.08,909.30 860.13,912.35 858.58,912.16 855.66,910.84 855.99,910.00 856.16,909.24 856.14,908.57 855.90,907.99 855.42,907.49"/>
    </edge>
    <edge id=":436828486_w1" function="walkingarea">
        <lane id=":436828486_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.61" width="3.20" shape="855.66,910.84 852.75,909.52 853.48,910.06 854.66,907.09 855.42,907.49 855.90,907.99 856.14,908.57 856.16,909.24 855.99,910.00"/>
    </edge>
    <edge id=":436828502_0" function="internal">
        <lane id=":436828502_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.40" shape="806.46,891.03 803.51,899.96"/>
    </edge>
    <edge id=":436828502_1" function="internal">
        <lane id=":436828502_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.40" shape="806.55,900.96 809.50,892.04"/>
    </edge>
    <edge id=":436828502_c0" function="crossing" crossingEdges="38167738#2 -38167738#2">
        <lane id=":436828502_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="810.39,894.44 804.31,892.43"/>
    </edge>
    <edge id=":436828502_w0" function="walkingarea">
        <lane id=":436828502_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.37" width="4.00" shape="801.99,899.46 800.09,898.83 803.04,889.90 804.94,890.53 803.69,894.33"/>
    </edge>
    <edge id=":436828502_w1" function="walkingarea">
        <lane id=":436828502_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.32" width="4.00" shape="811.02,892.54 812.92,893.16 813.92,895.09 812.89,898.12 811.72,897.57 810.96,896.87 810.56,896.02 810.47,895.02 810.64,893.86"/>
    </edge>
    <edge id=":436828502_w2" function="walkingarea">
        <lane id=":436828502_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.98" width="3.20" shape="812.89,898.12 811.86,901.15 809.97,902.09 808.07,901.46 808.55,900.18 809.11,899.15 809.78,898.39 810.61,897.95 811.63,897.85"/>
    </edge>
    <edge id=":436828505_w0" function="walkingarea">
        <lane id=":436828505_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.19" width="3.20" shape="818.83,900.14 819.86,897.11 821.64,896.62 824.64,897.71 824.33,898.57 827.34,899.66 825.62,899.06 824.63,902.10 823.63,905.14 817.80,903.17 818.83,900.14"/>
    </edge>
    <edge id=":436828507_w0" function="walkingarea">
        <lane id=":436828507_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.84" width="3.20" shape="852.66,909.70 855.58,911.02 853.66,911.58 854.65,908.54 855.58,911.02 858.49,912.35 852.66,914.63 853.66,911.58"/>
    </edge>
    <edge id=":437327480_w0" function="walkingarea">
        <lane id=":437327480_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.76" width="3.20" shape="848.87,915.27 845.75,914.56 844.79,912.05 845.78,909.01 846.77,905.97 854.46,908.48 853.47,911.52 852.19,911.28 851.17,911.44 850.36,911.96 849.73,912.81 849.24,913.92"/>
    </edge>
    <edge id=":437327480_w1" function="walkingarea">
        <lane id=":437327480_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.62" width="3.20" shape="853.47,911.52 852.47,914.56 851.99,915.98 848.87,915.27 849.24,913.92 849.73,912.81 850.36,911.96 851.17,911.44 852.19,911.28"/>
    </edge>
    <edge id=":440696681_w0" function="walkingarea">
        <lane id=":440696681_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="863.41,858.07 864.39,855.02 865.37,851.97"/>
    </edge>
    <edge id=":440696682_0" function="internal">
        <lane id=":440696682_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.28" shape="824.42,837.91 821.51,846.72"/>
    </edge>
    <edge id=":440696682_1" function="internal">
        <lane id=":440696682_1_0" index="0" disallow="pedestrian" speed="13.89" length="9.34" shape="824.54,847.75 827.47,838.89"/>
    </edge>
    <edge id=":440696682_c0" function="crossing" crossingEdges="38167738#4 -38167738#4">
        <lane id=":440696682_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="828.38,841.28 822.29,839.32"/>
    </edge>
    <edge id=":440696682_w0" function="walkingarea">
        <lane id=":440696682_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.26" width="4.00" shape="820.00,846.20 818.10,845.55 821.00,836.81 822.90,837.42 821.68,841.23"/>
    </edge>
    <edge id=":440696682_w1" function="walkingarea">
        <lane id=":440696682_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="828.99,839.38 830.90,839.99 831.88,841.84 830.98,844.91 829.79,844.41 829.01,843.73 828.59,842.88 828.48,841.87 828.63,840.70"/>
    </edge>
    <edge id=":440696682_w2" function="walkingarea">
        <lane id=":440696682_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.13" width="3.20" shape="830.98,844.91 830.08,847.98 827.94,848.92 826.05,848.27 826.55,846.98 827.12,845.96 827.80,845.22 828.64,844.78 829.69,844.67"/>
    </edge>
    <edge id=":440696683_0" function="internal">
        <lane id=":440696683_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.48" shape="835.25,704.40 826.42,700.89"/>
        <lane id=":440696683_0_1" index="1" disallow="pedestrian" speed="13.89" length="9.48" shape="834.05,707.36 825.27,703.87"/>
    </edge>
    <edge id=":440696683_c0" function="crossing" crossingEdges="61734682#2">
        <lane id=":440696683_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="831.60,708.09 834.00,702.16"/>
    </edge>
    <edge id=":440696683_w0" function="walkingarea">
        <lane id=":440696683_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.46" width="4.00" shape="827.00,699.40 827.73,697.53 836.61,701.06 835.85,702.91 832.15,701.41"/>
    </edge>
    <edge id=":440696683_w1" function="walkingarea">
        <lane id=":440696683_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.23" width="4.00" shape="829.74,707.34 833.45,708.84 831.64,709.72 828.57,708.83 825.49,707.95"/>
    </edge>
    <edge id=":440765481_0" function="internal">
        <lane id=":440765481_0_0" index="0" allow="delivery" speed="5.56" length="6.09" shape="743.64,929.93 741.80,930.51 740.26,930.60 739.02,930.18 738.08,929.27"/>
    </edge>
    <edge id=":440765481_1" function="internal">
        <lane id=":440765481_1_0" index="0" allow="delivery" speed="5.56" length="11.50" shape="743.64,929.93 740.83,931.61 739.48,933.68 739.59,936.15 741.17,939.02"/>
    </edge>
    <edge id=":440765481_2" function="internal">
        <lane id=":440765481_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="743.64,929.93 742.84,931.13 742.78,932.02 743.46,932.61 744.87,932.88"/>
    </edge>
    <edge id=":440765481_3" function="internal">
        <lane id=":440765481_3_0" index="0" allow="delivery" speed="4.82" length="5.33" shape="743.73,937.10 743.00,935.77 742.94,934.62 743.57,933.66 744.87,932.88"/>
    </edge>
    <edge id=":440765481_4" function="internal">
        <lane id=":440765481_4_0" index="0" allow="delivery" speed="5.56" length="9.65" shape="743.73,937.10 738.08,929.27"/>
    </edge>
    <edge id=":440765481_5" function="internal">
        <lane id=":440765481_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="743.73,937.10 742.37,936.62 741.49,936.78 741.09,937.58 741.17,939.02"/>
    </edge>
    <edge id=":440765481_6" function="internal">
        <lane id=":440765481_6_0" index="0" allow="delivery" speed="5.56" length="9.80" shape="735.43,931.07 741.17,939.02"/>
    </edge>
    <edge id=":440765481_7" function="internal">
        <lane id=":440765481_7_0" index="0" allow="delivery" speed="5.56" length="10.51" shape="735.43,931.07 737.17,932.86 739.32,933.76 741.89,933.77 744.87,932.88"/>
    </edge>
    <edge id=":440765481_8" function="internal">
        <lane id=":440765481_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="735.43,931.07 736.77,931.61 737.66,931.50 738.09,930.71 738.08,929.27"/>
    </edge>
    <edge id=":440765482_0" function="internal">
        <lane id=":440765482_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="770.81,936.96 772.14,936.41 772.69,935.70 772.45,934.84 771.43,933.82"/>
    </edge>
    <edge id=":442839521_w0" function="walkingarea">
        <lane id=":442839521_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.94" width="3.20" shape="819.85,727.51 822.93,728.40 826.00,729.29 821.43,725.35 819.77,728.09 825.15,732.00 822.12,730.97 812.77,723.83 811.10,726.56 813.77,727.38 814.97,724.42"/>
    </edge>
    <edge id=":442839527_0" function="internal">
        <lane id=":442839527_0_0" index="0" allow="delivery" speed="5.06" length="4.98" shape="819.99,748.33 819.33,749.53 818.45,750.23 817.34,750.44 816.00,750.16"/>
    </edge>
    <edge id=":442839527_1" function="internal">
        <lane id=":442839527_1_0" index="0" allow="delivery" speed="5.56" length="10.09" shape="819.99,748.33 819.38,751.02 819.77,753.27 821.17,755.09 823.56,756.46"/>
    </edge>
    <edge id=":442839527_2" function="internal">
        <lane id=":442839527_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="819.99,748.33 820.31,749.74 820.92,750.40 821.81,750.31 822.98,749.47"/>
    </edge>
    <edge id=":442839527_3" function="internal">
        <lane id=":442839527_3_0" index="0" allow="delivery" speed="5.06" length="4.98" shape="824.74,753.48 823.56,752.81 822.87,751.91 822.68,750.80 822.98,749.47"/>
    </edge>
    <edge id=":442839527_4" function="internal">
        <lane id=":442839527_4_0" index="0" allow="delivery" speed="5.56" length="9.35" shape="824.74,753.48 816.00,750.16"/>
    </edge>
    <edge id=":442839527_5" function="internal">
        <lane id=":442839527_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="824.74,753.48 823.33,753.78 822.67,754.38 822.74,755.27 823.56,756.46"/>
    </edge>
    <edge id=":442839527_6" function="internal">
        <lane id=":442839527_6_0" index="0" allow="delivery" speed="5.56" length="9.25" shape="814.92,753.17 823.56,756.46"/>
    </edge>
    <edge id=":442839527_7" function="internal">
        <lane id=":442839527_7_0" index="0" allow="delivery" speed="5.56" length="10.08" shape="814.92,753.17 817.61,753.74 819.86,753.31 821.65,751.88 822.98,749.47"/>
    </edge>
    <edge id=":442839527_8" function="internal">
        <lane id=":442839527_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="814.92,753.17 816.32,752.83 816.96,752.21 816.86,751.33 816.00,750.16"/>
    </edge>
    <edge id=":442839529_0" function="internal">
        <lane id=":442839529_0_0" index="0" allow="delivery" speed="5.02" length="5.02" shape="834.68,754.06 834.02,755.28 833.13,755.98 832.01,756.16 830.67,755.84"/>
    </edge>
    <edge id=":442839529_1" function="internal">
        <lane id=":442839529_1_0" index="0" allow="delivery" speed="5.56" length="10.25" shape="834.68,754.06 834.08,756.82 834.50,759.09 835.95,760.88 838.43,762.20"/>
    </edge>
    <edge id=":442839529_2" function="internal">
        <lane id=":442839529_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="834.68,754.06 835.01,755.47 835.62,756.12 836.51,756.03 837.68,755.18"/>
    </edge>
    <edge id=":442839529_3" function="internal">
        <lane id=":442839529_3_0" index="0" allow="delivery" speed="5.03" length="5.04" shape="839.51,759.19 838.30,758.54 837.59,757.66 837.38,756.54 837.68,755.18"/>
    </edge>
    <edge id=":442839529_4" function="internal">
        <lane id=":442839529_4_0" index="0" allow="delivery" speed="5.56" length="9.45" shape="839.51,759.19 830.67,755.84"/>
    </edge>
    <edge id=":442839529_5" function="internal">
        <lane id=":442839529_5_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="839.51,759.19 838.11,759.53 837.47,760.15 837.57,761.04 838.43,762.20"/>
    </edge>
    <edge id=":442839529_6" function="internal">
        <lane id=":442839529_6_0" index="0" allow="delivery" speed="5.56" length="9.56" shape="829.49,758.81 838.43,762.20"/>
    </edge>
    <edge id=":442839529_7" function="internal">
        <lane id=":442839529_7_0" index="0" allow="delivery" speed="5.56" length="10.26" shape="829.49,758.81 832.23,759.47 834.51,759.09 836.33,757.66 837.68,755.18"/>
    </edge>
    <edge id=":442839529_8" function="internal">
        <lane id=":442839529_8_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="829.49,758.81 830.90,758.51 831.57,757.92 831.49,757.03 830.67,755.84"/>
    </edge>
    <edge id=":442839558_0" function="internal">
        <lane id=":442839558_0_0" index="0" allow="delivery" speed="5.56" length="12.09" shape="828.14,727.55 823.62,738.77"/>
    </edge>
    <edge id=":442839558_1" function="internal">
        <lane id=":442839558_1_0" index="0" allow="delivery" speed="3.65" length="4.68" shape="828.14,727.55 828.31,728.99 828.84,729.71 829.73,729.72 830.99,729.01"/>
    </edge>
    <edge id=":442839558_2" function="internal">
        <lane id=":442839558_2_0" index="0" allow="delivery" speed="5.56" length="11.75" shape="826.62,739.91 830.99,729.01"/>
    </edge>
    <edge id=":442839558_3" function="internal">
        <lane id=":442839558_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="826.62,739.91 826.29,738.51 825.69,737.85 824.80,737.94 823.62,738.77"/>
    </edge>
    <edge id=":442839558_w1" function="walkingarea">
        <lane id=":442839558_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.98" width="3.20" shape="821.87,733.69 821.41,730.52 817.06,730.19 818.72,727.45 821.14,729.09 822.18,730.20 822.92,731.35 823.20,732.41 822.90,733.24"/>
    </edge>
    <edge id=":442839576_w0" function="walkingarea">
        <lane id=":442839576_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="821.21,730.55 821.67,733.71 822.13,736.88"/>
    </edge>
    <edge id=":445067630_w0" function="walkingarea">
        <lane id=":445067630_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="172.06,892.73 172.29,895.92 171.83,889.54 172.06,892.73"/>
    </edge>
    <edge id=":445100348_0" function="internal">
        <lane id=":445100348_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="307.26,969.48 307.74,970.83 308.43,971.41 309.30,971.22 310.36,970.24"/>
    </edge>
    <edge id=":445100348_w0" function="walkingarea">
        <lane id=":445100348_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="313.86,971.11 311.92,970.63 303.76,968.61 305.70,969.09"/>
    </edge>
    <edge id=":450519041_w0" function="walkingarea">
        <lane id=":450519041_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.31" width="3.20" shape="861.08,853.96 862.03,850.90 862.34,851.00 861.36,854.05"/>
    </edge>
    <edge id=":450519041_w1" function="walkingarea">
        <lane id=":450519041_w1_0" index="0" allow="pedestrian" speed="1.00" length="0.28" width="3.20" shape="861.36,854.05 860.38,857.09 860.12,857.01 861.08,853.96"/>
    </edge>
    <edge id=":467011002_0" function="internal">
        <lane id=":467011002_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.44" shape="551.87,666.58 551.53,657.15"/>
    </edge>
    <edge id=":467011002_1" function="internal">
        <lane id=":467011002_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.46" shape="548.33,657.25 548.67,666.71"/>
    </edge>
    <edge id=":467011002_c0" function="crossing" crossingEdges="-8034799#5 8034799#5">
        <lane id=":467011002_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="547.00,664.77 553.39,664.52"/>
    </edge>
    <edge id=":467011002_w0" function="walkingarea">
        <lane id=":467011002_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.39" width="4.00" shape="553.12,657.09 555.12,657.03 557.19,658.62 557.05,661.81 556.91,665.01 555.47,666.44 553.47,666.52 553.31,662.52"/>
    </edge>
    <edge id=":467011002_w1" function="walkingarea">
        <lane id=":467011002_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.42" width="4.00" shape="546.92,662.78 547.08,666.77 545.08,666.85 544.73,657.37 546.73,657.31"/>
    </edge>
    <edge id=":467011004_0" function="internal">
        <lane id=":467011004_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.47" shape="652.61,676.05 655.69,667.12"/>
        <lane id=":467011004_0_1" index="1" disallow="pedestrian" speed="13.89" length="9.47" shape="649.58,675.03 652.67,666.05"/>
    </edge>
    <edge id=":467011004_c0" function="crossing" crossingEdges="4314834#2">
        <lane id=":467011004_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="648.70,672.62 654.77,674.67"/>
    </edge>
    <edge id=":467011004_w0" function="walkingarea">
        <lane id=":467011004_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.38" width="4.00" shape="657.20,667.65 659.08,668.32 656.03,677.20 654.13,676.56 655.41,672.77"/>
    </edge>
    <edge id=":467011004_w1" function="walkingarea">
        <lane id=":467011004_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.24" width="4.00" shape="649.34,670.73 648.07,674.52 647.06,672.89 647.50,669.72 647.94,666.55"/>
    </edge>
    <edge id=":467106195_0" function="internal">
        <lane id=":467106195_0_0" index="0" allow="delivery" speed="5.56" length="8.81" shape="429.33,457.11 429.42,465.92"/>
    </edge>
    <edge id=":467106195_1" function="internal">
        <lane id=":467106195_1_0" index="0" allow="delivery" speed="5.05" length="5.30" shape="429.33,457.11 429.77,458.69 430.49,459.40 431.49,459.25 432.78,458.24"/>
    </edge>
    <edge id=":467106195_2" function="internal">
        <lane id=":467106195_2_0" index="0" allow="delivery" speed="5.56" length="7.65" shape="432.61,465.79 432.48,464.19 432.30,461.65 432.32,459.30 432.78,458.24"/>
    </edge>
    <edge id=":467106195_3" function="internal">
        <lane id=":467106195_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="432.61,465.79 431.76,464.62 430.95,464.26 430.17,464.69 429.42,465.92"/>
    </edge>
    <edge id=":467106195_w0" function="walkingarea">
        <lane id=":467106195_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="426.25,464.50 426.23,461.30 426.20,458.10"/>
    </edge>
    <edge id=":480440288_0" function="internal">
        <lane id=":480440288_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.95" shape="999.82,517.35 997.46,515.57"/>
    </edge>
    <edge id=":480440288_1" function="internal">
        <lane id=":480440288_1_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="999.82,517.35 999.82,517.35"/>
    </edge>
    <edge id=":480440288_2" function="internal">
        <lane id=":480440288_2_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="999.82,517.35 998.38,517.28"/>
    </edge>
    <edge id=":480440288_9" function="internal">
        <lane id=":480440288_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="998.38,517.28 997.58,517.69 997.43,518.57 997.92,519.92"/>
    </edge>
    <edge id=":480440288_3" function="internal">
        <lane id=":480440288_3_0" index="0" disallow="pedestrian" speed="13.89" length="3.01" shape="995.51,518.11 997.92,519.92"/>
    </edge>
    <edge id=":480440288_4" function="internal">
        <lane id=":480440288_4_0" index="0" allow="rail_urban" speed="20.84" length="3.01" shape="995.51,518.11 997.92,519.92"/>
    </edge>
    <edge id=":480440288_5" function="internal">
        <lane id=":480440288_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="995.51,518.11 996.95,518.21 997.76,517.82 997.92,516.94 997.46,515.57"/>
    </edge>
    <edge id=":480440288_6" function="internal">
        <lane id=":480440288_6_0" index="0" allow="rail_urban" speed="20.84" length="3.01" shape="995.51,518.11 997.92,519.92"/>
    </edge>
    <edge id=":480440288_7" function="internal">
        <lane id=":480440288_7_0" index="0" allow="rail_urban" speed="27.78" length="2.95" shape="997.46,515.57 999.82,517.35"/>
    </edge>
    <edge id=":480440288_8" function="internal">
        <lane id=":480440288_8_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="997.46,515.57 997.46,515.57"/>
    </edge>
    <edge id=":480440288_w0" function="walkingarea">
        <lane id=":480440288_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.91" width="2.00" shape="998.43,514.30 999.65,512.71 1001.96,514.45 1000.77,516.06"/>
    </edge>
    <edge id=":480440288_w1" function="walkingarea">
        <lane id=":480440288_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.06" width="2.00" shape="996.97,521.21 995.79,522.82 993.32,520.97 994.54,519.38"/>
    </edge>
    <edge id=":48999923_0" function="internal">
        <lane id=":48999923_0_0" index="0" allow="rail_electric" speed="83.33" length="2.98" shape="388.16,955.88 385.34,954.92"/>
    </edge>
    <edge id=":513585702_w0" function="walkingarea">
        <lane id=":513585702_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="249.78,553.38 250.22,556.55 249.34,550.21 249.78,553.38"/>
    </edge>
    <edge id=":53251264_0" function="internal">
        <lane id=":53251264_0_0" index="0" disallow="pedestrian" speed="5.36" length="5.94" shape="652.90,993.79 651.32,994.21 650.00,994.02 648.93,993.21 648.13,991.79"/>
    </edge>
    <edge id=":53251264_1" function="internal">
        <lane id=":53251264_1_0" index="0" disallow="pedestrian" speed="7.10" length="11.22" shape="645.15,992.95 646.67,995.64 648.68,997.17 651.17,997.53 654.15,996.73"/>
    </edge>
    <edge id=":53251264_c0" function="crossing" crossingEdges="-7782975#4 7782975#4">
        <lane id=":53251264_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="652.94,998.99 650.43,993.10"/>
    </edge>
    <edge id=":53251264_w0" function="walkingarea">
        <lane id=":53251264_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.98" width="4.00" shape="649.62,991.21 651.48,990.48 652.27,992.32 651.67,992.51 651.13,992.55 650.65,992.45 650.25,992.18 649.90,991.77"/>
    </edge>
    <edge id=":53251264_w1" function="walkingarea">
        <lane id=":53251264_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.05" width="4.00" shape="654.78,998.20 655.57,1000.04 652.35,1001.12 649.55,1001.39 647.13,1000.86 645.05,999.51 643.28,997.31 641.79,994.26 643.66,993.54 644.84,995.91 646.29,997.64 648.02,998.74 650.00,999.20 652.26,999.02"/>
    </edge>
    <edge id=":560140373_0" function="internal">
        <lane id=":560140373_0_0" index="0" disallow="pedestrian" speed="13.89" length="9.38" shape="389.64,633.80 380.28,634.02"/>
        <lane id=":560140373_0_1" index="1" disallow="pedestrian" speed="13.89" length="9.38" shape="389.74,637.00 380.34,637.22"/>
    </edge>
    <edge id=":560140373_2" function="internal">
        <lane id=":560140373_2_0" index="0" allow="delivery" speed="6.25" length="7.84" shape="389.74,637.00 387.02,637.28 385.06,637.93 383.86,638.95 383.42,640.35"/>
    </edge>
    <edge id=":560140373_3" function="internal">
        <lane id=":560140373_3_0" index="0" allow="delivery" speed="6.03" length="7.91" shape="386.62,640.46 386.27,639.00 385.11,637.97 383.13,637.38 380.34,637.22"/>
    </edge>
    <edge id=":560140373_4" function="internal">
        <lane id=":560140373_4_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="386.62,640.46 385.86,639.23 385.08,638.81 384.26,639.18 383.42,640.35"/>
    </edge>
    <edge id=":560140373_w0" function="walkingarea">
        <lane id=":560140373_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.34" width="2.00" shape="380.25,632.42 380.21,630.42 389.54,630.20 389.60,632.20"/>
    </edge>
    <edge id=":560140375_0" function="internal">
        <lane id=":560140375_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="419.21,767.68 420.53,767.11 421.06,766.39 420.81,765.54 419.77,764.54"/>
    </edge>
    <edge id=":564631546_0" function="internal">
        <lane id=":564631546_0_0" index="0" allow="delivery" speed="5.75" length="6.73" shape="641.30,960.15 639.11,960.77 637.39,960.82 636.13,960.28 635.34,959.16"/>
    </edge>
    <edge id=":564631546_1" function="internal">
        <lane id=":564631546_1_0" index="0" allow="delivery" speed="7.34" length="11.88" shape="641.30,960.15 638.02,961.82 636.01,963.85 635.27,966.26 635.80,969.04"/>
    </edge>
    <edge id=":564631546_2" function="internal">
        <lane id=":564631546_2_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="641.30,960.15 640.46,961.32 640.36,962.21 641.02,962.82 642.43,963.15"/>
    </edge>
    <edge id=":564631546_3" function="internal">
        <lane id=":564631546_3_0" index="0" allow="delivery" speed="5.69" length="2.53" shape="638.78,967.88 638.58,966.49 639.03,965.46"/>
    </edge>
    <edge id=":564631546_4" function="internal">
        <lane id=":564631546_4_0" index="0" disallow="pedestrian" speed="13.89" length="9.37" shape="638.78,967.88 635.34,959.16"/>
    </edge>
    <edge id=":564631546_7" function="internal">
        <lane id=":564631546_7_0" index="0" allow="delivery" speed="5.69" length="4.19" shape="639.03,965.46 639.12,965.23 640.40,964.12 642.43,963.15"/>
    </edge>
    <edge id=":564631546_5" function="internal">
        <lane id=":564631546_5_0" index="0" disallow="pedestrian" speed="13.89" length="9.35" shape="632.37,960.35 635.80,969.04"/>
    </edge>
    <edge id=":564631546_6" function="internal">
        <lane id=":564631546_6_0" index="0" allow="delivery" speed="7.39" length="2.91" shape="632.37,960.35 633.85,962.67 633.98,962.75"/>
    </edge>
    <edge id=":564631546_8" function="internal">
        <lane id=":564631546_8_0" index="0" allow="delivery" speed="7.39" length="8.88" shape="633.98,962.75 636.03,963.91 638.88,964.07 642.43,963.15"/>
    </edge>
    <edge id=":564631546_c0" function="crossing" crossingEdges="44419041 -44419041">
        <lane id=":564631546_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="641.12,965.35 638.86,959.36"/>
    </edge>
    <edge id=":564631546_c1" function="crossing" crossingEdges="-108892340#0 108892340#0">
        <lane id=":564631546_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="633.58,967.76 639.54,965.43"/>
    </edge>
    <edge id=":564631546_c2" function="crossing" crossingEdges="108892340#1 -108892340#1">
        <lane id=":564631546_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="637.57,960.43 631.62,962.80"/>
    </edge>
    <edge id=":564631546_w0" function="walkingarea">
        <lane id=":564631546_w0_0" index="0" allow="pedestrian" speed="1.00" length="1.80" width="4.00" shape="642.99,964.64 642.14,966.57 640.27,967.30 640.19,966.83 640.33,966.37 640.68,965.92 641.24,965.49 642.01,965.06"/>
    </edge>
    <edge id=":564631546_w1" function="walkingarea">
        <lane id=":564631546_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.66" width="4.00" shape="632.86,965.90 634.31,969.63 632.45,970.36 629.02,961.68 630.88,960.94 632.36,964.66"/>
    </edge>
    <edge id=":564631546_w2" function="walkingarea">
        <lane id=":564631546_w2_0" index="0" allow="pedestrian" speed="1.00" length="1.84" width="4.00" shape="636.82,958.57 638.68,957.83 640.73,958.66 639.69,959.01 638.80,959.21 638.07,959.27 637.50,959.18 637.08,958.95"/>
    </edge>
    <edge id=":564631547_0" function="internal">
        <lane id=":564631547_0_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="700.96,941.03 701.80,939.85 701.89,938.96 701.23,938.36 699.82,938.03"/>
    </edge>
    <edge id=":59824154_0" function="internal">
        <lane id=":59824154_0_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="818.42,371.69 816.09,369.80"/>
    </edge>
    <edge id=":59824154_1" function="internal">
        <lane id=":59824154_1_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="818.42,371.69 818.42,371.69"/>
    </edge>
    <edge id=":59824154_2" function="internal">
        <lane id=":59824154_2_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="818.42,371.69 816.99,371.56"/>
    </edge>
    <edge id=":59824154_9" function="internal">
        <lane id=":59824154_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="816.99,371.56 816.17,371.93 815.98,372.80 816.41,374.18"/>
    </edge>
    <edge id=":59824154_3" function="internal">
        <lane id=":59824154_3_0" index="0" disallow="pedestrian" speed="13.89" length="3.00" shape="814.08,372.29 816.41,374.18"/>
    </edge>
    <edge id=":59824154_4" function="internal">
        <lane id=":59824154_4_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="814.08,372.29 816.41,374.18"/>
    </edge>
    <edge id=":59824154_5" function="internal">
        <lane id=":59824154_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="814.08,372.29 815.51,372.42 816.33,372.05 816.52,371.18 816.09,369.80"/>
    </edge>
    <edge id=":59824154_6" function="internal">
        <lane id=":59824154_6_0" index="0" allow="rail_urban" speed="20.84" length="3.00" shape="814.08,372.29 816.41,374.18"/>
    </edge>
    <edge id=":59824154_7" function="internal">
        <lane id=":59824154_7_0" index="0" allow="rail_urban" speed="27.78" length="3.00" shape="816.09,369.80 818.42,371.69"/>
    </edge>
    <edge id=":59824154_8" function="internal">
        <lane id=":59824154_8_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="816.09,369.80 816.09,369.80"/>
    </edge>
    <edge id=":59824154_w0" function="walkingarea">
        <lane id=":59824154_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.00" width="2.00" shape="817.10,368.56 818.36,367.00 820.69,368.90 819.43,370.45"/>
    </edge>
    <edge id=":59824154_w1" function="walkingarea">
        <lane id=":59824154_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.00" width="2.00" shape="815.40,375.42 814.14,376.97 811.81,375.09 813.07,373.53"/>
    </edge>
    <edge id=":59824195_0" function="internal">
        <lane id=":59824195_0_0" index="0" disallow="pedestrian" speed="13.89" length="2.70" shape="1026.75,537.09 1024.52,535.55"/>
    </edge>
    <edge id=":59824195_1" function="internal">
        <lane id=":59824195_1_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="1026.75,537.09 1026.75,537.09"/>
    </edge>
    <edge id=":59824195_2" function="internal">
        <lane id=":59824195_2_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="1026.75,537.09 1025.30,537.11"/>
    </edge>
    <edge id=":59824195_9" function="internal">
        <lane id=":59824195_9_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="1025.30,537.11 1024.53,537.56 1024.44,538.45 1025.01,539.77"/>
    </edge>
    <edge id=":59824195_3" function="internal">
        <lane id=":59824195_3_0" index="0" disallow="pedestrian" speed="13.89" length="2.90" shape="1022.62,538.13 1025.01,539.77"/>
    </edge>
    <edge id=":59824195_4" function="internal">
        <lane id=":59824195_4_0" index="0" allow="rail_urban" speed="20.84" length="2.90" shape="1022.62,538.13 1025.01,539.77"/>
    </edge>
    <edge id=":59824195_5" function="internal">
        <lane id=":59824195_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1022.62,538.13 1024.06,538.19 1024.86,537.79 1025.01,536.91 1024.52,535.55"/>
    </edge>
    <edge id=":59824195_6" function="internal">
        <lane id=":59824195_6_0" index="0" allow="rail_urban" speed="20.84" length="2.90" shape="1022.62,538.13 1025.01,539.77"/>
    </edge>
    <edge id=":59824195_7" function="internal">
        <lane id=":59824195_7_0" index="0" allow="rail_urban" speed="27.78" length="2.70" shape="1024.52,535.55 1026.75,537.09"/>
    </edge>
    <edge id=":59824195_8" function="internal">
        <lane id=":59824195_8_0" index="0" allow="rail_urban" speed="20.84" length="0.10" shape="1024.52,535.55 1024.52,535.55"/>
    </edge>
    <edge id=":59824195_w0" function="walkingarea">
        <lane id=":59824195_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.54" width="2.00" shape="1025.47,534.26 1026.66,532.65 1028.70,534.06 1027.61,535.74"/>
    </edge>
    <edge id=":59824195_w1" function="walkingarea">
        <lane id=":59824195_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.07" width="2.00" shape="1024.14,541.12 1023.06,542.80 1020.49,541.02 1021.67,539.41"/>
    </edge>
    <edge id=":602783338_w0" function="walkingarea">
        <lane id=":602783338_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="827.50,680.41 830.61,681.14 833.72,681.87"/>
    </edge>
    <edge id=":62004677_0" function="internal">
        <lane id=":62004677_0_0" index="0" disallow="pedestrian" speed="6.54" length="8.31" shape="658.42,519.05 657.72,521.28 656.54,522.84 654.88,523.72 652.75,523.91"/>
    </edge>
    <edge id=":62004677_1" function="internal">
        <lane id=":62004677_1_0" index="0" disallow="pedestrian" speed="8.33" length="8.08" shape="660.79,524.63 652.75,523.91"/>
    </edge>
    <edge id=":62004677_c0" function="crossing" crossingEdges="9363503#1">
        <lane id=":62004677_c0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="659.64,521.30 656.49,520.73"/>
    </edge>
    <edge id=":62004677_w0" function="walkingarea">
        <lane id=":62004677_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.30" width="4.00" shape="652.85,522.32 652.97,520.32 654.88,518.41 656.85,518.76 656.55,519.90 656.10,520.83 655.51,521.53 654.77,522.01 653.88,522.27"/>
    </edge>
    <edge id=":62004677_w1" function="walkingarea">
        <lane id=":62004677_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.67" width="4.00" shape="660.00,519.33 661.26,521.06 661.00,523.04 660.52,522.88 660.16,522.54 659.93,522.01 659.83,521.30 659.85,520.41"/>
    </edge>
    <edge id=":622336943_w0" function="walkingarea">
        <lane id=":622336943_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.58" width="3.20" shape="334.73,449.74 332.90,452.36 331.24,450.66 333.91,448.89 336.57,447.12 334.73,449.74"/>
    </edge>
    <edge id=":622336955_w0" function="walkingarea">
        <lane id=":622336955_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.98" width="3.20" shape="341.02,428.93 344.21,428.76 345.62,426.91 345.80,430.11 345.97,433.30 336.58,433.82 336.41,430.63 336.23,427.43 337.82,429.09 341.02,428.93"/>
    </edge>
    <edge id=":622336960_0" function="internal">
        <lane id=":622336960_0_0" index="0" allow="delivery" speed="5.56" length="6.33" shape="367.73,433.72 367.49,427.39"/>
    </edge>
    <edge id=":622336960_1" function="internal">
        <lane id=":622336960_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="367.73,433.72 366.89,432.54 366.08,432.17 365.29,432.59 364.53,433.82"/>
    </edge>
    <edge id=":622336960_2" function="internal">
        <lane id=":622336960_2_0" index="0" allow="delivery" speed="5.56" length="6.24" shape="364.29,427.58 364.53,433.82"/>
    </edge>
    <edge id=":622336960_3" function="internal">
        <lane id=":622336960_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="364.29,427.58 365.16,428.73 365.99,429.08 366.76,428.63 367.49,427.39"/>
    </edge>
    <edge id=":622336960_w0" function="walkingarea">
        <lane id=":622336960_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="361.39,432.45 361.21,429.25 361.03,426.06"/>
    </edge>
    <edge id=":622336968_0" function="internal">
        <lane id=":622336968_0_0" index="0" allow="delivery" speed="5.56" length="6.21" shape="367.48,427.19 367.10,420.99"/>
    </edge>
    <edge id=":622336968_1" function="internal">
        <lane id=":622336968_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="367.48,427.19 366.61,426.04 365.78,425.69 365.01,426.13 364.28,427.38"/>
    </edge>
    <edge id=":622336968_2" function="internal">
        <lane id=":622336968_2_0" index="0" allow="delivery" speed="5.56" length="6.20" shape="363.90,421.19 364.28,427.38"/>
    </edge>
    <edge id=":622336968_3" function="internal">
        <lane id=":622336968_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="363.90,421.19 364.78,422.34 365.60,422.69 366.37,422.24 367.10,420.99"/>
    </edge>
    <edge id=":622336972_w0" function="walkingarea">
        <lane id=":622336972_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.39" width="3.20" shape="343.27,422.36 346.47,422.23 348.03,423.64 348.22,426.83 346.71,426.80 345.49,426.50 344.55,425.92 343.88,425.05 343.46,423.86"/>
    </edge>
    <edge id=":622336972_w1" function="walkingarea">
        <lane id=":622336972_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.91" width="3.20" shape="348.22,426.83 348.41,430.02 342.52,430.38 342.32,427.18"/>
    </edge>
    <edge id=":622336972_w2" function="walkingarea">
        <lane id=":622336972_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="342.32,427.18 342.12,423.99 340.08,422.50 343.27,422.36 343.41,423.56 343.62,424.67 343.75,425.64 343.68,426.41 343.25,426.94"/>
    </edge>
    <edge id=":622336980_w0" function="walkingarea">
        <lane id=":622336980_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.41" width="3.20" shape="341.92,424.00 342.12,427.20 344.20,428.56 341.01,428.73 342.12,427.20 342.32,430.39 341.01,428.73 337.81,428.89 336.40,430.74 336.21,427.55 336.03,424.35"/>
    </edge>
    <edge id=":622336990_0" function="internal">
        <lane id=":622336990_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.41" shape="329.57,402.23 320.19,402.99"/>
    </edge>
    <edge id=":622336990_1" function="internal">
        <lane id=":622336990_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="320.45,406.18 329.83,405.42"/>
    </edge>
    <edge id=":622336990_c0" function="crossing" crossingEdges="-5088373#3 5088373#3">
        <lane id=":622336990_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="327.96,407.17 327.45,400.79"/>
    </edge>
    <edge id=":622336990_w0" function="walkingarea">
        <lane id=":622336990_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.37" width="4.00" shape="320.06,401.39 319.90,399.40 329.28,398.64 329.44,400.63 325.46,400.95"/>
    </edge>
    <edge id=":622336990_w1" function="walkingarea">
        <lane id=":622336990_w1_0" index="0" allow="pedestrian" speed="1.00" length="5.31" width="4.00" shape="325.97,407.33 329.96,407.01 330.12,409.01 328.75,410.62 325.56,410.89 322.37,411.15 320.75,409.76 320.58,407.77"/>
    </edge>
    <edge id=":622336999_0" function="internal">
        <lane id=":622336999_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="346.50,400.86 337.14,401.62"/>
    </edge>
    <edge id=":622336999_1" function="internal">
        <lane id=":622336999_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.40" shape="337.39,404.81 346.76,404.05"/>
    </edge>
    <edge id=":622336999_c0" function="crossing" crossingEdges="-5088373#2 5088373#2">
        <lane id=":622336999_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="344.90,405.81 344.38,399.43"/>
    </edge>
    <edge id=":622336999_w0" function="walkingarea">
        <lane id=":622336999_w0_0" index="0" allow="pedestrian" speed="1.00" length="6.36" width="4.00" shape="337.01,400.02 336.85,398.03 346.21,397.27 346.37,399.27 342.38,399.59"/>
    </edge>
    <edge id=":622336999_w1" function="walkingarea">
        <lane id=":622336999_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.35" width="4.00" shape="346.89,405.65 347.05,407.64 345.66,409.36 342.47,409.57 342.52,408.27 342.87,407.29 343.50,406.59 344.39,406.11 345.53,405.81"/>
    </edge>
    <edge id=":622336999_w2" function="walkingarea">
        <lane id=":622336999_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.98" width="3.20" shape="342.47,409.57 339.27,409.77 337.68,408.40 337.52,406.40 338.89,406.35 340.06,406.47 341.02,406.80 341.75,407.39 342.24,408.30"/>
    </edge>
    <edge id=":633292230_w0" function="walkingarea">
        <lane id=":633292230_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.53" width="3.20" shape="845.08,849.04 845.98,845.97 847.96,844.78 851.00,845.81 850.41,847.22 849.70,848.28 848.85,848.98 847.81,849.34 846.57,849.35"/>
    </edge>
    <edge id=":633292230_w1" function="walkingarea">
        <lane id=":633292230_w1_0" index="0" allow="pedestrian" speed="1.00" length="4.39" width="3.20" shape="851.00,845.81 854.03,846.83 854.98,848.70 854.03,851.75 852.62,851.19 851.59,850.47 850.92,849.59 850.60,848.53 850.63,847.28"/>
    </edge>
    <edge id=":633292230_w2" function="walkingarea">
        <lane id=":633292230_w2_0" index="0" allow="pedestrian" speed="1.00" length="9.32" width="3.20" shape="854.03,851.75 853.07,854.81 844.18,852.11 845.08,849.04"/>
    </edge>
    <edge id=":63357043_0" function="internal">
        <lane id=":63357043_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1139.07,0.58 1138.76,-0.82 1138.16,-1.49 1137.27,-1.41 1136.09,-0.58"/>
    </edge>
    <edge id=":63357043_w0" function="walkingarea">
        <lane id=":63357043_w0_0" index="0" allow="pedestrian" speed="1.00" length="8.40" width="2.00" shape="1134.60,-1.17 1132.74,-1.90 1142.42,1.90 1140.56,1.17"/>
    </edge>
    <edge id=":634580663_0" function="internal">
        <lane id=":634580663_0_0" index="0" disallow="pedestrian" speed="8.33" length="6.84" shape="386.16,507.85 379.33,508.09"/>
    </edge>
    <edge id=":634580663_w0" function="walkingarea">
        <lane id=":634580663_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.66" width="3.20" shape="379.30,506.49 379.26,504.49 378.12,502.80 381.32,502.81 384.52,502.82 386.02,504.25 386.10,506.25"/>
    </edge>
    <edge id=":634580664_0" function="internal">
        <lane id=":634580664_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.46" shape="524.58,503.58 515.12,503.79"/>
    </edge>
    <edge id=":634580664_1" function="internal">
        <lane id=":634580664_1_0" index="0" allow="delivery" speed="6.39" length="7.98" shape="524.58,503.58 521.87,503.83 519.89,504.48 518.64,505.53 518.12,506.98"/>
    </edge>
    <edge id=":634580664_2" function="internal">
        <lane id=":634580664_2_0" index="0" allow="delivery" speed="5.97" length="8.10" shape="521.31,507.27 521.05,505.68 519.93,504.57 517.95,503.94 515.12,503.79"/>
    </edge>
    <edge id=":634580664_3" function="internal">
        <lane id=":634580664_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="521.31,507.27 520.62,506.00 519.86,505.53 519.03,505.86 518.12,506.98"/>
    </edge>
    <edge id=":634580664_w0" function="walkingarea">
        <lane id=":634580664_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.50" width="2.00" shape="515.07,502.19 515.02,500.19 524.53,499.98 524.56,501.98"/>
    </edge>
    <edge id=":667901703_0" function="internal">
        <lane id=":667901703_0_0" index="0" allow="delivery" speed="5.56" length="9.48" shape="930.08,962.39 921.08,959.41"/>
    </edge>
    <edge id=":667901703_1" function="internal">
        <lane id=":667901703_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="930.08,962.39 928.69,962.80 928.07,963.44 928.21,964.32 929.12,965.45"/>
    </edge>
    <edge id=":667901703_2" function="internal">
        <lane id=":667901703_2_0" index="0" allow="delivery" speed="5.56" length="9.59" shape="920.02,962.43 929.12,965.45"/>
    </edge>
    <edge id=":667901703_3" function="internal">
        <lane id=":667901703_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="920.02,962.43 921.42,962.08 922.06,961.45 921.94,960.56 921.08,959.41"/>
    </edge>
    <edge id=":667901703_c0" function="crossing" crossingEdges="-36943288#0 36943288#0">
        <lane id=":667901703_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="926.73,966.38 928.65,960.27"/>
    </edge>
    <edge id=":667901703_w0" function="walkingarea">
        <lane id=":667901703_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.24" width="4.00" shape="923.54,956.90 926.62,957.79 926.56,958.00 929.63,958.89 930.56,960.87 926.74,959.67"/>
    </edge>
    <edge id=":667901703_w1" function="walkingarea">
        <lane id=":667901703_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="924.82,965.78 928.64,966.97 926.69,968.17 923.64,967.21 923.51,967.63 920.45,966.67"/>
    </edge>
    <edge id=":667901706_w0" function="walkingarea">
        <lane id=":667901706_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.70" width="3.20" shape="933.47,924.14 935.58,921.74 937.58,924.06 938.52,926.26 938.95,928.35 939.45,930.36 940.57,932.31 942.87,934.22 941.20,936.94 937.16,934.14 936.00,932.54 935.44,930.87 935.08,929.01 934.54,926.85"/>
    </edge>
    <edge id=":667901706_w1" function="walkingarea">
        <lane id=":667901706_w1_0" index="0" allow="pedestrian" speed="1.00" length="9.14" width="3.20" shape="939.29,935.77 937.61,938.50 934.80,937.96 931.64,937.43 931.77,936.64 928.62,936.11 930.60,925.77 933.42,924.25 935.55,926.53 936.55,928.79 937.05,930.93 937.61,932.98 938.80,934.98"/>
    </edge>
    <edge id=":667901708_0" function="internal">
        <lane id=":667901708_0_0" index="0" allow="delivery" speed="5.56" length="9.78" shape="928.79,916.67 925.76,925.97"/>
    </edge>
    <edge id=":667901708_1" function="internal">
        <lane id=":667901708_1_0" index="0" allow="delivery" speed="3.65" length="1.44" shape="928.79,916.67 929.23,918.04"/>
    </edge>
    <edge id=":667901708_4" function="internal">
        <lane id=":667901708_4_0" index="0" allow="delivery" speed="3.65" length="3.23" shape="929.23,918.04 929.88,918.65 930.76,918.49 931.86,917.56"/>
    </edge>
    <edge id=":667901708_2" function="internal">
        <lane id=":667901708_2_0" index="0" allow="delivery" speed="5.56" length="9.94" shape="928.79,927.01 931.86,917.56"/>
    </edge>
    <edge id=":667901708_3" function="internal">
        <lane id=":667901708_3_0" index="0" allow="delivery" speed="3.65" length="1.44" shape="928.79,927.01 928.42,925.62"/>
    </edge>
    <edge id=":667901708_5" function="internal">
        <lane id=":667901708_5_0" index="0" allow="delivery" speed="3.65" length="3.23" shape="928.42,925.62 927.80,924.98 926.91,925.10 925.76,925.97"/>
    </edge>
    <edge id=":667901709_0" function="internal">
        <lane id=":667901709_0_0" index="0" disallow="pedestrian" speed="8.33" length="9.29" shape="919.77,992.84 911.01,989.76"/>
    </edge>
    <edge id=":667901709_1" function="internal">
        <lane id=":667901709_1_0" index="0" disallow="pedestrian" speed="8.33" length="9.19" shape="909.99,992.79 918.67,995.84"/>
    </edge>
    <edge id=":667901709_c0" function="crossing" crossingEdges="-7782975#1 7782975#1">
        <lane id=":667901709_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="916.24,996.65 918.45,990.65"/>
    </edge>
    <edge id=":667901709_w0" function="walkingarea">
        <lane id=":667901709_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.33" width="4.00" shape="911.51,988.24 912.14,986.34 914.19,985.21 917.18,986.38 920.16,987.54 921.02,989.46 920.33,991.34 916.57,989.96"/>
    </edge>
    <edge id=":667901709_w1" function="walkingarea">
        <lane id=":667901709_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.19" width="4.00" shape="914.36,995.96 918.12,997.34 917.43,999.22 908.85,996.21 909.49,994.31"/>
    </edge>
    <edge id=":70936994_0" function="internal">
        <lane id=":70936994_0_0" index="0" disallow="pedestrian" speed="8.33" length="8.33" shape="676.76,441.10 668.88,438.38"/>
    </edge>
    <edge id=":70936994_1" function="internal">
        <lane id=":70936994_1_0" index="0" disallow="pedestrian" speed="6.53" length="10.19" shape="676.76,441.10 674.92,441.02 673.40,442.18 672.17,444.58 671.25,448.21"/>
    </edge>
    <edge id=":70936994_2" function="internal">
        <lane id=":70936994_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="676.76,441.10 675.36,441.45 674.72,442.08 674.83,442.96 675.70,444.12"/>
    </edge>
    <edge id=":70936994_3" function="internal">
        <lane id=":70936994_3_0" index="0" disallow="pedestrian" speed="6.65" length="8.40" shape="667.85,441.41 669.70,442.39 670.88,443.85 671.40,445.79 671.25,448.21"/>
    </edge>
    <edge id=":70936994_4" function="internal">
        <lane id=":70936994_4_0" index="0" disallow="pedestrian" speed="8.33" length="8.30" shape="667.85,441.41 675.70,444.12"/>
    </edge>
    <edge id=":70936994_5" function="internal">
        <lane id=":70936994_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="667.85,441.41 669.25,441.04 669.88,440.41 669.76,439.53 668.88,438.38"/>
    </edge>
    <edge id=":70936994_c0" function="crossing" crossingEdges="5724308#2 -5724308#2">
        <lane id=":70936994_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="673.28,444.96 675.40,438.92"/>
    </edge>
    <edge id=":70936994_c1" function="crossing" crossingEdges="9363503#0">
        <lane id=":70936994_c1_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="4.00" shape="670.03,445.96 673.18,446.53"/>
    </edge>
    <edge id=":70936994_c2" function="crossing" crossingEdges="-5724308#1 5724308#1">
        <lane id=":70936994_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="671.29,437.51 669.23,443.57"/>
    </edge>
    <edge id=":70936994_w0" function="walkingarea">
        <lane id=":70936994_w0_0" index="0" allow="pedestrian" speed="1.00" length="5.00" width="4.00" shape="673.18,438.15 669.40,436.87 670.04,434.97 677.95,437.70 677.28,439.59 673.51,438.26"/>
    </edge>
    <edge id=":70936994_w1" function="walkingarea">
        <lane id=":70936994_w1_0" index="0" allow="pedestrian" speed="1.00" length="1.82" width="4.00" shape="675.17,445.63 674.51,447.51 672.82,448.49 673.06,447.45 673.36,446.63 673.72,446.04 674.14,445.68 674.63,445.54"/>
    </edge>
    <edge id=":70936994_w2" function="walkingarea">
        <lane id=":70936994_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.18" width="4.00" shape="669.67,447.92 667.71,447.57 666.70,444.82 667.34,442.93 668.25,443.35 668.96,443.94 669.45,444.69 669.73,445.61 669.81,446.68"/>
    </edge>
    <edge id=":721437426_w0" function="walkingarea">
        <lane id=":721437426_w0_0" index="0" allow="pedestrian" speed="1.00" length="9.62" width="3.20" shape="277.61,887.16 278.33,890.28 279.06,893.40 278.98,894.33 277.70,897.27 276.43,900.20 265.16,895.84 265.42,892.65 265.68,889.46"/>
    </edge>
    <edge id=":765703076_0" function="internal">
        <lane id=":765703076_0_0" index="0" allow="rail_electric" speed="83.33" length="3.03" shape="732.72,1400.83 731.07,1398.29"/>
    </edge>
    <edge id=":765703090_w0" function="walkingarea">
        <lane id=":765703090_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.20" width="3.20" shape="546.88,994.02 549.09,996.33 551.30,998.65 542.46,998.65 544.67,996.34 546.88,994.02"/>
    </edge>
    <edge id=":806386164_w0" function="walkingarea">
        <lane id=":806386164_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.20" width="3.20" shape="342.91,527.21 339.71,527.30 336.51,527.39"/>
    </edge>
    <edge id=":806390749_0" function="internal">
        <lane id=":806390749_0_0" index="0" allow="delivery" speed="5.56" length="0.10" shape="302.22,594.18 302.22,594.18"/>
    </edge>
    <edge id=":806390749_1" function="internal">
        <lane id=":806390749_1_0" index="0" allow="delivery" speed="5.56" length="0.10" shape="302.26,597.38 302.26,597.38"/>
    </edge>
    <edge id=":853135507_w0" function="walkingarea">
        <lane id=":853135507_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.40" width="3.20" shape="344.65,533.33 345.25,530.19 344.46,530.04 344.69,533.23"/>
    </edge>
    <edge id=":853135507_w1" function="walkingarea">
        <lane id=":853135507_w1_0" index="0" allow="pedestrian" speed="1.00" length="0.46" width="3.20" shape="344.69,533.23 344.92,536.42 344.06,536.48 344.65,533.33"/>
    </edge>
    <edge id=":853135513_w0" function="walkingarea">
        <lane id=":853135513_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.83" width="3.20" shape="339.74,528.35 342.94,528.26 345.06,530.15 344.46,533.30 342.95,532.94 341.77,532.49 340.88,531.86 340.26,531.01 339.89,529.86"/>
    </edge>
    <edge id=":853135513_w1" function="walkingarea">
        <lane id=":853135513_w1_0" index="0" allow="pedestrian" speed="1.00" length="7.02" width="3.20" shape="344.46,533.30 343.86,536.44 343.23,537.81 340.03,537.91 336.83,538.01 336.54,528.45 339.74,528.35 339.89,529.86 340.26,531.01 340.88,531.86 341.77,532.49 342.95,532.94"/>
    </edge>
    <edge id=":853135516_0" function="internal">
        <lane id=":853135516_0_0" index="0" allow="delivery" speed="5.56" length="9.43" shape="366.02,536.60 365.74,527.17"/>
    </edge>
    <edge id=":853135516_1" function="internal">
        <lane id=":853135516_1_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="366.02,536.60 365.19,535.42 364.38,535.05 363.59,535.47 362.83,536.69"/>
    </edge>
    <edge id=":853135516_2" function="internal">
        <lane id=":853135516_2_0" index="0" allow="delivery" speed="5.56" length="9.41" shape="362.54,527.28 362.83,536.69"/>
    </edge>
    <edge id=":853135516_3" function="internal">
        <lane id=":853135516_3_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="362.54,527.28 363.38,528.45 364.19,528.83 364.98,528.40 365.74,527.17"/>
    </edge>
    <edge id=":979119480_w0" function="walkingarea">
        <lane id=":979119480_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.26" width="3.20" shape="637.62,360.56 634.51,359.82 634.36,360.44 631.25,359.70"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_0" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_0_0" index="0" disallow="pedestrian" speed="12.23" length="30.32" shape="680.56,628.06 676.90,635.32 671.75,640.07 665.09,642.31 656.93,642.05"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_1" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_1_0" index="0" disallow="pedestrian" speed="13.89" length="25.98" shape="680.56,628.06 670.69,652.02"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_1_1" index="1" disallow="pedestrian" speed="13.89" length="25.98" shape="683.56,629.17 673.64,653.25"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_3" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_3_0" index="0" disallow="pedestrian" speed="6.24" length="8.00" shape="683.56,629.17 683.34,630.94 683.96,632.49 685.41,633.84 687.71,634.97"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_4" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_4_0" index="0" disallow="pedestrian" speed="7.04" length="11.71" shape="683.56,629.17 681.88,622.14 678.80,618.87"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_20" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_20_0" index="0" disallow="pedestrian" speed="7.04" length="11.71" shape="678.80,618.87 674.35,619.37 668.51,623.63"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_5" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_5_0" index="0" disallow="pedestrian" speed="11.39" length="30.19" shape="682.47,648.73 675.22,644.94 670.97,639.68 669.74,632.94 671.51,624.74"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_6" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_6_0" index="0" disallow="pedestrian" speed="13.89" length="26.14" shape="682.47,648.73 675.05,646.16 669.91,644.59 664.66,643.41 656.93,642.05"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_6_1" index="1" disallow="pedestrian" speed="13.89" length="26.14" shape="681.33,651.72 674.09,649.22 669.06,647.68 663.94,646.54 656.39,645.20"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_8" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_8_0" index="0" disallow="pedestrian" speed="6.53" length="8.71" shape="681.33,651.72 678.54,651.01 676.32,651.03 674.69,651.77 673.64,653.25"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_9" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_9_0" index="0" disallow="pedestrian" speed="7.41" length="13.08" shape="681.33,651.72 689.21,649.93 692.89,646.54"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_21" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_21_0" index="0" disallow="pedestrian" speed="7.41" length="13.08" shape="692.89,646.54 692.39,641.55 687.71,634.97"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_10" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_10_0" index="0" disallow="pedestrian" speed="11.39" length="30.35" shape="662.27,648.50 666.10,641.31 671.43,637.15 678.25,636.04 686.57,637.97"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_11" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_11_0" index="0" disallow="pedestrian" speed="13.89" length="25.43" shape="662.27,648.50 671.51,624.74"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_11_1" index="1" disallow="pedestrian" speed="13.89" length="25.43" shape="659.32,647.26 668.51,623.63"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_13" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_13_0" index="0" disallow="pedestrian" speed="4.40" length="4.03" shape="659.32,647.26 659.33,646.58 658.85,646.01 657.87,645.55 656.39,645.20"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_14" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_14_0" index="0" disallow="pedestrian" speed="6.96" length="11.33" shape="659.32,647.26 660.65,654.13 663.48,657.42"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_22" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_22_0" index="0" disallow="pedestrian" speed="6.96" length="11.33" shape="663.48,657.42 667.81,657.12 673.64,653.25"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_15" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_15_0" index="0" disallow="pedestrian" speed="10.29" length="29.27" shape="658.76,631.46 666.82,633.58 671.49,637.72 672.78,643.86 670.69,652.02"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_16" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_16_0" index="0" disallow="pedestrian" speed="13.89" length="29.01" shape="658.76,631.46 667.21,632.45 672.98,633.42 678.59,635.04 686.57,637.97"/>
        <lane id=":cluster_104171179_28142770_28298581_28298587_16_1" index="1" disallow="pedestrian" speed="13.89" length="29.01" shape="659.30,628.30 667.94,629.32 673.83,630.32 679.55,631.98 687.71,634.97"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_18" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_18_0" index="0" disallow="pedestrian" speed="7.88" length="11.23" shape="659.30,628.30 662.57,628.32 665.20,627.55 667.18,625.98 668.51,623.63"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_19" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_19_0" index="0" disallow="pedestrian" speed="7.29" length="12.52" shape="659.30,628.30 652.24,631.43 649.39,635.29"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_23" function="internal">
        <lane id=":cluster_104171179_28142770_28298581_28298587_23_0" index="0" disallow="pedestrian" speed="7.29" length="12.52" shape="649.39,635.29 650.78,639.88 656.39,645.20"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w0" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w0_0" index="0" allow="pedestrian" speed="1.00" length="4.44" width="2.00" shape="673.01,625.29 674.89,625.98 677.17,626.84 679.06,627.49"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w1" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w1_0" index="0" allow="pedestrian" speed="1.00" length="6.32" width="2.00" shape="686.00,639.46 685.29,641.33 683.73,645.35 683.07,647.24"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w2" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.91" width="2.00" shape="669.21,651.40 667.36,650.63 665.62,649.84 663.73,649.17"/>
    </edge>
    <edge id=":cluster_104171179_28142770_28298581_28298587_w3" function="walkingarea">
        <lane id=":cluster_104171179_28142770_28298581_28298587_w3_0" index="0" allow="pedestrian" speed="1.00" length="5.54" width="2.00" shape="657.21,640.47 657.54,638.50 658.20,635.02 658.43,633.03"/>
    </edge>
    <edge id=":cluster_26153648_34043448_0" function="internal">
        <lane id=":cluster_26153648_34043448_0_0" index="0" disallow="pedestrian" speed="7.06" length="7.23" shape="622.73,856.91 622.07,859.48 620.44,861.18 618.32,861.85"/>
    </edge>
    <edge id=":cluster_26153648_34043448_1" function="internal">
        <lane id=":cluster_26153648_34043448_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.67" shape="622.73,856.91 621.89,871.48"/>
        <lane id=":cluster_26153648_34043448_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.67" shape="625.94,856.92 625.09,871.65"/>
    </edge>
    <edge id=":cluster_26153648_34043448_3" function="internal">
        <lane id=":cluster_26153648_34043448_3_0" index="0" disallow="pedestrian" speed="6.48" length="9.72" shape="625.94,856.92 622.63,851.92 619.30,850.25"/>
    </edge>
    <edge id=":cluster_26153648_34043448_11" function="internal">
        <lane id=":cluster_26153648_34043448_11_0" index="0" disallow="pedestrian" speed="7.06" length="4.06" shape="618.32,861.85 617.84,862.01 614.28,861.96"/>
    </edge>
    <edge id=":cluster_26153648_34043448_12" function="internal">
        <lane id=":cluster_26153648_34043448_12_0" index="0" disallow="pedestrian" speed="6.48" length="9.72" shape="619.30,850.25 615.97,851.90 612.63,856.88"/>
    </edge>
    <edge id=":cluster_26153648_34043448_4" function="internal">
        <lane id=":cluster_26153648_34043448_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.19" shape="615.44,871.15 615.83,856.89"/>
        <lane id=":cluster_26153648_34043448_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.19" shape="612.25,870.98 612.63,856.88"/>
    </edge>
    <edge id=":cluster_26153648_34043448_6" function="internal">
        <lane id=":cluster_26153648_34043448_6_0" index="0" disallow="pedestrian" speed="6.89" length="9.59" shape="612.25,870.98 612.49,866.96 612.91,864.11 613.50,862.45 614.28,861.96"/>
    </edge>
    <edge id=":cluster_26153648_34043448_7" function="internal">
        <lane id=":cluster_26153648_34043448_7_0" index="0" disallow="pedestrian" speed="6.37" length="9.39" shape="612.25,870.98 615.21,875.96 618.33,877.73"/>
    </edge>
    <edge id=":cluster_26153648_34043448_13" function="internal">
        <lane id=":cluster_26153648_34043448_13_0" index="0" disallow="pedestrian" speed="6.37" length="9.39" shape="618.33,877.73 621.63,876.30 625.09,871.65"/>
    </edge>
    <edge id=":cluster_26153648_34043448_8" function="internal">
        <lane id=":cluster_26153648_34043448_8_0" index="0" disallow="pedestrian" speed="7.38" length="11.34" shape="613.90,865.14 617.50,865.90 620.04,867.22 621.50,869.07 621.89,871.48"/>
    </edge>
    <edge id=":cluster_26153648_34043448_9" function="internal">
        <lane id=":cluster_26153648_34043448_9_0" index="0" disallow="pedestrian" speed="6.17" length="8.59" shape="613.90,865.14 613.28,864.56 612.86,862.99 612.65,860.43 612.63,856.88"/>
    </edge>
    <edge id=":cluster_26153648_34043448_10" function="internal">
        <lane id=":cluster_26153648_34043448_10_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="613.90,865.14 615.19,864.49 615.68,863.74 615.38,862.90 614.28,861.96"/>
    </edge>
    <edge id=":cluster_26153648_34043448_c0" function="crossing" crossingEdges="4314834#0">
        <lane id=":cluster_26153648_34043448_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="610.71,868.93 617.11,869.20"/>
    </edge>
    <edge id=":cluster_26153648_34043448_c1" function="crossing" crossingEdges="4304448#1 -4304448#1">
        <lane id=":cluster_26153648_34043448_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="616.45,860.61 615.70,866.96"/>
    </edge>
    <edge id=":cluster_26153648_34043448_c2" function="crossing" crossingEdges="4314834#1">
        <lane id=":cluster_26153648_34043448_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="617.39,858.92 610.99,858.85"/>
    </edge>
    <edge id=":cluster_26153648_34043448_w0" function="walkingarea">
        <lane id=":cluster_26153648_34043448_w0_0" index="0" allow="pedestrian" speed="1.00" length="2.46" width="4.00" shape="617.43,856.88 619.43,856.92 619.13,856.84 621.13,856.96 620.83,857.34 620.14,857.67 619.24,857.79 618.36,857.72 617.69,857.43"/>
    </edge>
    <edge id=":cluster_26153648_34043448_w1" function="walkingarea">
        <lane id=":cluster_26153648_34043448_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.20" width="4.00" shape="620.29,871.40 618.30,871.29 619.04,871.31 617.04,871.25 617.19,867.20"/>
    </edge>
    <edge id=":cluster_26153648_34043448_w2" function="walkingarea">
        <lane id=":cluster_26153648_34043448_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.57" width="4.00" shape="610.63,870.93 613.48,868.71 613.71,866.73 612.82,866.75 612.08,867.04 611.49,867.61 611.05,868.44 610.77,869.55"/>
    </edge>
    <edge id=":cluster_26153648_34043448_w3" function="walkingarea">
        <lane id=":cluster_26153648_34043448_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.87" width="4.00" shape="614.47,860.37 614.70,858.39 611.01,856.85 611.11,857.81 611.38,858.62 611.86,859.28 612.53,859.80 613.40,860.16"/>
    </edge>
    <edge id=":cluster_26153656_34673725_0" function="internal">
        <lane id=":cluster_26153656_34673725_0_0" index="0" disallow="pedestrian" speed="7.68" length="8.40" shape="556.05,630.83 553.66,630.15 551.92,628.31 550.83,625.30 550.81,625.12"/>
    </edge>
    <edge id=":cluster_26153656_34673725_1" function="internal">
        <lane id=":cluster_26153656_34673725_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.35" shape="556.05,630.83 541.67,630.66"/>
        <lane id=":cluster_26153656_34673725_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.35" shape="555.97,634.03 541.65,633.86"/>
    </edge>
    <edge id=":cluster_26153656_34673725_3" function="internal">
        <lane id=":cluster_26153656_34673725_3_0" index="0" disallow="pedestrian" speed="6.32" length="8.91" shape="555.97,634.03 552.28,633.80 549.64,633.43 548.04,632.91 547.49,632.23"/>
    </edge>
    <edge id=":cluster_26153656_34673725_4" function="internal">
        <lane id=":cluster_26153656_34673725_4_0" index="0" disallow="pedestrian" speed="6.66" length="10.43" shape="555.97,634.03 561.41,630.59 563.28,627.06"/>
    </edge>
    <edge id=":cluster_26153656_34673725_18" function="internal">
        <lane id=":cluster_26153656_34673725_18_0" index="0" disallow="pedestrian" speed="7.68" length="4.01" shape="550.81,625.12 550.39,621.13"/>
    </edge>
    <edge id=":cluster_26153656_34673725_19" function="internal">
        <lane id=":cluster_26153656_34673725_19_0" index="0" disallow="pedestrian" speed="6.66" length="10.43" shape="563.28,627.06 561.59,623.45 556.32,619.75"/>
    </edge>
    <edge id=":cluster_26153656_34673725_5" function="internal">
        <lane id=":cluster_26153656_34673725_5_0" index="0" disallow="pedestrian" speed="7.31" length="12.19" shape="550.69,632.13 550.92,628.06 551.92,625.17 553.69,623.47 556.24,622.95"/>
    </edge>
    <edge id=":cluster_26153656_34673725_6" function="internal">
        <lane id=":cluster_26153656_34673725_6_0" index="0" disallow="pedestrian" speed="8.33" length="11.00" shape="550.69,632.13 550.39,621.13"/>
    </edge>
    <edge id=":cluster_26153656_34673725_7" function="internal">
        <lane id=":cluster_26153656_34673725_7_0" index="0" disallow="pedestrian" speed="6.71" length="9.50" shape="550.69,632.13 550.14,632.85 548.46,633.38 545.62,633.71 541.65,633.86"/>
    </edge>
    <edge id=":cluster_26153656_34673725_8" function="internal">
        <lane id=":cluster_26153656_34673725_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="550.69,632.13 549.85,630.95 549.04,630.58 548.25,631.01 547.49,632.23"/>
    </edge>
    <edge id=":cluster_26153656_34673725_9" function="internal">
        <lane id=":cluster_26153656_34673725_9_0" index="0" disallow="pedestrian" speed="7.38" length="8.06" shape="541.73,623.13 544.13,623.59 545.89,625.27 547.01,628.15 547.03,628.25"/>
    </edge>
    <edge id=":cluster_26153656_34673725_10" function="internal">
        <lane id=":cluster_26153656_34673725_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.53" shape="541.73,623.13 556.24,622.95"/>
        <lane id=":cluster_26153656_34673725_10_1" index="1" disallow="pedestrian" speed="13.89" length="14.53" shape="541.76,619.92 556.32,619.75"/>
    </edge>
    <edge id=":cluster_26153656_34673725_12" function="internal">
        <lane id=":cluster_26153656_34673725_12_0" index="0" disallow="pedestrian" speed="6.57" length="9.03" shape="541.76,619.92 545.52,619.84 548.21,620.01 549.84,620.44 550.39,621.13"/>
    </edge>
    <edge id=":cluster_26153656_34673725_13" function="internal">
        <lane id=":cluster_26153656_34673725_13_0" index="0" disallow="pedestrian" speed="6.62" length="10.18" shape="541.76,619.92 536.51,623.37 534.74,626.84"/>
    </edge>
    <edge id=":cluster_26153656_34673725_20" function="internal">
        <lane id=":cluster_26153656_34673725_20_0" index="0" disallow="pedestrian" speed="7.38" length="4.01" shape="547.03,628.25 547.49,632.23"/>
    </edge>
    <edge id=":cluster_26153656_34673725_21" function="internal">
        <lane id=":cluster_26153656_34673725_21_0" index="0" disallow="pedestrian" speed="6.62" length="10.18" shape="534.74,626.84 536.45,630.33 541.65,633.86"/>
    </edge>
    <edge id=":cluster_26153656_34673725_14" function="internal">
        <lane id=":cluster_26153656_34673725_14_0" index="0" disallow="pedestrian" speed="7.45" length="12.30" shape="547.19,621.21 546.93,625.32 545.92,628.27 544.17,630.04 541.67,630.66"/>
    </edge>
    <edge id=":cluster_26153656_34673725_15" function="internal">
        <lane id=":cluster_26153656_34673725_15_0" index="0" disallow="pedestrian" speed="8.33" length="11.03" shape="547.19,621.21 547.49,632.23"/>
    </edge>
    <edge id=":cluster_26153656_34673725_16" function="internal">
        <lane id=":cluster_26153656_34673725_16_0" index="0" disallow="pedestrian" speed="6.79" length="9.56" shape="547.19,621.21 547.75,620.49 549.45,620.00 552.31,619.76 556.32,619.75"/>
    </edge>
    <edge id=":cluster_26153656_34673725_17" function="internal">
        <lane id=":cluster_26153656_34673725_17_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="547.19,621.21 548.02,622.39 548.83,622.77 549.62,622.35 550.39,621.13"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c0" function="crossing" crossingEdges="30425847#0">
        <lane id=":cluster_26153656_34673725_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="553.91,635.56 554.11,629.16"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c1" function="crossing" crossingEdges="-8034799#6 8034799#6">
        <lane id=":cluster_26153656_34673725_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="545.82,630.29 552.22,630.07"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c2" function="crossing" crossingEdges="30425847#1">
        <lane id=":cluster_26153656_34673725_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="543.66,629.04 543.67,635.44"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c3" function="crossing" crossingEdges="23209601#2">
        <lane id=":cluster_26153656_34673725_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="543.67,618.22 543.81,624.63"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c4" function="crossing" crossingEdges="-25363135#2 25363135#2">
        <lane id=":cluster_26153656_34673725_c4_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="552.04,623.09 545.64,623.25"/>
    </edge>
    <edge id=":cluster_26153656_34673725_c5" function="crossing" crossingEdges="23209601#3">
        <lane id=":cluster_26153656_34673725_c5_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="554.20,624.50 554.36,618.10"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w0" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.36" width="4.00" shape="552.20,624.45 556.20,624.54 556.15,626.54 556.15,627.23 556.07,629.23 552.11,629.10"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w1" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.85" width="4.00" shape="555.91,635.62 554.29,632.01 552.29,632.07 552.42,633.12 552.74,633.99 553.25,634.68 553.95,635.18 554.84,635.49"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w2" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.72" width="4.00" shape="545.89,632.29 543.89,632.35 541.67,635.44 542.99,635.36 544.06,635.09 544.89,634.64 545.47,634.03 545.80,633.24"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w3" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.19" width="4.00" shape="545.66,629.03 541.70,629.06 541.68,627.06 541.76,626.73 541.66,624.73 541.81,624.67 545.81,624.58"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w4" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w4_0" index="0" allow="pedestrian" speed="1.00" length="3.60" width="4.00" shape="541.67,618.27 543.59,621.30 545.59,621.25 545.46,620.30 545.12,619.54 544.57,618.96 543.82,618.56 542.85,618.35"/>
    </edge>
    <edge id=":cluster_26153656_34673725_w5" function="walkingarea">
        <lane id=":cluster_26153656_34673725_w5_0" index="0" allow="pedestrian" speed="1.00" length="3.67" width="4.00" shape="551.99,621.09 553.99,621.04 556.35,618.15 555.00,618.20 553.90,618.43 553.04,618.83 552.44,619.41 552.09,620.16"/>
    </edge>
    <edge id=":cluster_269964112_269964114_0" function="internal">
        <lane id=":cluster_269964112_269964114_0_0" index="0" disallow="pedestrian" speed="7.46" length="12.79" shape="868.00,706.84 866.28,710.88 864.27,713.45 861.99,714.56 859.42,714.19"/>
    </edge>
    <edge id=":cluster_269964112_269964114_1" function="internal">
        <lane id=":cluster_269964112_269964114_1_0" index="0" disallow="pedestrian" speed="11.11" length="11.76" shape="868.00,706.84 864.52,718.07"/>
    </edge>
    <edge id=":cluster_269964112_269964114_2" function="internal">
        <lane id=":cluster_269964112_269964114_2_0" index="0" disallow="pedestrian" speed="7.05" length="10.10" shape="868.00,706.84 868.80,706.35 870.65,706.56 873.56,707.45 877.52,709.02"/>
    </edge>
    <edge id=":cluster_269964112_269964114_3" function="internal">
        <lane id=":cluster_269964112_269964114_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="868.00,706.84 868.38,708.23 869.02,708.86 869.90,708.73 871.04,707.84"/>
    </edge>
    <edge id=":cluster_269964112_269964114_4" function="internal">
        <lane id=":cluster_269964112_269964114_4_0" index="0" disallow="pedestrian" speed="7.91" length="9.17" shape="872.95,719.66 870.90,718.15 869.90,715.67 869.95,712.24 870.07,711.74"/>
    </edge>
    <edge id=":cluster_269964112_269964114_5" function="internal">
        <lane id=":cluster_269964112_269964114_5_0" index="0" disallow="pedestrian" speed="13.89" length="14.56" shape="872.95,719.66 859.42,714.19"/>
        <lane id=":cluster_269964112_269964114_5_1" index="1" disallow="pedestrian" speed="13.89" length="14.56" shape="871.69,722.60 858.22,717.16"/>
    </edge>
    <edge id=":cluster_269964112_269964114_7" function="internal">
        <lane id=":cluster_269964112_269964114_7_0" index="0" disallow="pedestrian" speed="6.32" length="8.75" shape="871.69,722.60 868.36,721.16 866.06,719.92 864.78,718.89 864.52,718.07"/>
    </edge>
    <edge id=":cluster_269964112_269964114_8" function="internal">
        <lane id=":cluster_269964112_269964114_8_0" index="0" disallow="pedestrian" speed="6.78" length="10.79" shape="871.69,722.60 878.24,721.40 881.40,718.73"/>
    </edge>
    <edge id=":cluster_269964112_269964114_18" function="internal">
        <lane id=":cluster_269964112_269964114_18_0" index="0" disallow="pedestrian" speed="7.91" length="4.01" shape="870.07,711.74 871.04,707.84"/>
    </edge>
    <edge id=":cluster_269964112_269964114_19" function="internal">
        <lane id=":cluster_269964112_269964114_19_0" index="0" disallow="pedestrian" speed="6.78" length="10.79" shape="881.40,718.73 881.16,714.60 877.52,709.02"/>
    </edge>
    <edge id=":cluster_269964112_269964114_9" function="internal">
        <lane id=":cluster_269964112_269964114_9_0" index="0" disallow="pedestrian" speed="7.45" length="12.77" shape="867.54,719.13 869.34,715.13 871.39,712.60 873.70,711.55 876.26,711.96"/>
    </edge>
    <edge id=":cluster_269964112_269964114_10" function="internal">
        <lane id=":cluster_269964112_269964114_10_0" index="0" disallow="pedestrian" speed="11.11" length="11.82" shape="867.54,719.13 871.04,707.84"/>
    </edge>
    <edge id=":cluster_269964112_269964114_11" function="internal">
        <lane id=":cluster_269964112_269964114_11_0" index="0" disallow="pedestrian" speed="6.87" length="9.84" shape="867.54,719.13 866.75,719.60 864.93,719.43 862.09,718.61 858.22,717.16"/>
    </edge>
    <edge id=":cluster_269964112_269964114_12" function="internal">
        <lane id=":cluster_269964112_269964114_12_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="867.54,719.13 867.18,717.73 866.56,717.09 865.68,717.20 864.52,718.07"/>
    </edge>
    <edge id=":cluster_269964112_269964114_13" function="internal">
        <lane id=":cluster_269964112_269964114_13_0" index="0" disallow="pedestrian" speed="7.86" length="9.19" shape="862.62,706.30 864.73,707.83 865.75,710.30 865.68,713.72 865.55,714.19"/>
    </edge>
    <edge id=":cluster_269964112_269964114_14" function="internal">
        <lane id=":cluster_269964112_269964114_14_0" index="0" disallow="pedestrian" speed="13.89" length="14.80" shape="862.62,706.30 876.26,711.96"/>
        <lane id=":cluster_269964112_269964114_14_1" index="1" disallow="pedestrian" speed="13.89" length="14.80" shape="863.82,703.33 877.52,709.02"/>
    </edge>
    <edge id=":cluster_269964112_269964114_16" function="internal">
        <lane id=":cluster_269964112_269964114_16_0" index="0" disallow="pedestrian" speed="6.29" length="8.76" shape="863.82,703.33 867.16,704.77 869.47,706.00 870.77,707.03 871.04,707.84"/>
    </edge>
    <edge id=":cluster_269964112_269964114_17" function="internal">
        <lane id=":cluster_269964112_269964114_17_0" index="0" disallow="pedestrian" speed="6.79" length="10.90" shape="863.82,703.33 857.24,704.69 854.11,707.44"/>
    </edge>
    <edge id=":cluster_269964112_269964114_20" function="internal">
        <lane id=":cluster_269964112_269964114_20_0" index="0" disallow="pedestrian" speed="7.86" length="4.01" shape="865.55,714.19 864.52,718.07"/>
    </edge>
    <edge id=":cluster_269964112_269964114_21" function="internal">
        <lane id=":cluster_269964112_269964114_21_0" index="0" disallow="pedestrian" speed="6.79" length="10.90" shape="854.11,707.44 854.43,711.60 858.22,717.16"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c0" function="crossing" crossingEdges="38167741#1 -38167741#1">
        <lane id=":cluster_269964112_269964114_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="871.93,710.25 865.85,708.23"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c1" function="crossing" crossingEdges="23207363#1">
        <lane id=":cluster_269964112_269964114_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="873.79,712.65 876.31,706.76"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c2" function="crossing" crossingEdges="61734682#1">
        <lane id=":cluster_269964112_269964114_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="869.23,723.34 871.69,717.43"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c3" function="crossing" crossingEdges="-38167738#8 38167738#8">
        <lane id=":cluster_269964112_269964114_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="863.68,715.65 869.71,717.78"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c4" function="crossing" crossingEdges="61734682#2">
        <lane id=":cluster_269964112_269964114_c4_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="861.87,713.46 859.47,719.39"/>
    </edge>
    <edge id=":cluster_269964112_269964114_c5" function="crossing" crossingEdges="23207363#0">
        <lane id=":cluster_269964112_269964114_c5_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="866.28,702.59 863.88,708.53"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w0" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.80" width="4.00" shape="864.42,701.84 864.58,705.70 866.48,706.33 866.72,705.31 866.73,704.40 866.50,703.60 866.04,702.90 865.35,702.32"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w1" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w1_0" index="0" allow="pedestrian" speed="1.00" length="3.74" width="4.00" shape="872.56,708.35 874.46,708.98 878.15,707.55 876.70,707.02 875.45,706.75 874.42,706.75 873.59,707.02 872.97,707.55"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w2" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w2_0" index="0" allow="pedestrian" speed="1.00" length="3.71" width="4.00" shape="871.95,711.86 875.62,713.43 874.84,715.27 874.35,716.35 873.60,718.20 869.85,716.66"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w3" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.75" width="4.00" shape="871.08,724.11 870.93,720.33 869.05,719.67 868.80,720.66 868.78,721.56 869.00,722.35 869.46,723.03 870.16,723.61"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w4" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w4_0" index="0" allow="pedestrian" speed="1.00" length="3.76" width="4.00" shape="863.01,717.53 861.13,716.87 857.62,718.64 858.98,719.10 860.16,719.31 861.15,719.25 861.96,718.94 862.58,718.37"/>
    </edge>
    <edge id=":cluster_269964112_269964114_w5" function="walkingarea">
        <lane id=":cluster_269964112_269964114_w5_0" index="0" allow="pedestrian" speed="1.00" length="3.78" width="4.00" shape="863.73,714.21 860.02,712.71 860.77,710.86 861.27,709.63 862.02,707.78 865.74,709.27"/>
    </edge>
    <edge id=":cluster_270703615_622360014_w0" function="walkingarea">
        <lane id=":cluster_270703615_622360014_w0_0" index="0" allow="pedestrian" speed="1.00" length="14.53" width="3.20" shape="379.39,456.37 382.59,456.58 385.78,456.79 387.18,458.28 387.19,461.48 387.20,464.68 384.56,481.26 381.36,481.26 378.16,481.25 376.58,479.72 376.65,476.52 376.75,473.32"/>
    </edge>
    <edge id=":cluster_339975567_43242046_0" function="internal">
        <lane id=":cluster_339975567_43242046_0_0" index="0" disallow="pedestrian" speed="6.85" length="5.09" shape="930.15,521.58 928.74,523.94 927.03,525.37 926.92,525.40"/>
    </edge>
    <edge id=":cluster_339975567_43242046_1" function="internal">
        <lane id=":cluster_339975567_43242046_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.90" shape="930.15,521.58 928.44,525.66 927.45,528.51 926.58,531.42 925.23,535.63"/>
    </edge>
    <edge id=":cluster_339975567_43242046_2" function="internal">
        <lane id=":cluster_339975567_43242046_2_0" index="0" allow="delivery" speed="6.95" length="2.78" shape="930.15,521.58 929.63,524.15 929.68,524.30"/>
    </edge>
    <edge id=":cluster_339975567_43242046_3" function="internal">
        <lane id=":cluster_339975567_43242046_3_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="930.15,521.58 930.39,523.01"/>
    </edge>
    <edge id=":cluster_339975567_43242046_16" function="internal">
        <lane id=":cluster_339975567_43242046_16_0" index="0" disallow="pedestrian" speed="6.85" length="4.36" shape="926.92,525.40 925.00,525.89 922.66,525.49"/>
    </edge>
    <edge id=":cluster_339975567_43242046_17" function="internal">
        <lane id=":cluster_339975567_43242046_17_0" index="0" allow="delivery" speed="6.95" length="9.54" shape="929.68,524.30 930.39,526.61 932.43,528.96 935.76,531.20"/>
    </edge>
    <edge id=":cluster_339975567_43242046_18" function="internal">
        <lane id=":cluster_339975567_43242046_18_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="930.39,523.01 930.96,523.70 931.86,523.66 933.07,522.88"/>
    </edge>
    <edge id=":cluster_339975567_43242046_4" function="internal">
        <lane id=":cluster_339975567_43242046_4_0" index="0" allow="delivery" speed="6.19" length="7.55" shape="937.31,528.40 935.03,526.95 933.56,525.54 932.91,524.19 933.07,522.88"/>
    </edge>
    <edge id=":cluster_339975567_43242046_5" function="internal">
        <lane id=":cluster_339975567_43242046_5_0" index="0" allow="delivery" speed="6.95" length="15.01" shape="937.31,528.40 934.16,527.27 930.99,526.95 927.31,526.63 922.66,525.49"/>
    </edge>
    <edge id=":cluster_339975567_43242046_6" function="internal">
        <lane id=":cluster_339975567_43242046_6_0" index="0" allow="delivery" speed="6.95" length="15.40" shape="937.31,528.40 933.92,527.96 930.31,529.51 927.18,532.31 925.23,535.63"/>
    </edge>
    <edge id=":cluster_339975567_43242046_7" function="internal">
        <lane id=":cluster_339975567_43242046_7_0" index="0" allow="delivery" speed="3.65" length="4.67" shape="937.31,528.40 935.87,528.52 935.13,529.03 935.10,529.92 935.76,531.20"/>
    </edge>
    <edge id=":cluster_339975567_43242046_8" function="internal">
        <lane id=":cluster_339975567_43242046_8_0" index="0" allow="delivery" speed="6.67" length="4.93" shape="928.26,536.66 929.75,533.28 930.56,532.34"/>
    </edge>
    <edge id=":cluster_339975567_43242046_9" function="internal">
        <lane id=":cluster_339975567_43242046_9_0" index="0" disallow="pedestrian" speed="8.33" length="14.60" shape="928.26,536.66 929.58,532.53 930.43,529.68 931.40,526.88 933.07,522.88"/>
    </edge>
    <edge id=":cluster_339975567_43242046_10" function="internal">
        <lane id=":cluster_339975567_43242046_10_0" index="0" disallow="pedestrian" speed="8.03" length="4.15" shape="928.26,536.66 928.96,532.86 928.90,532.58"/>
    </edge>
    <edge id=":cluster_339975567_43242046_11" function="internal">
        <lane id=":cluster_339975567_43242046_11_0" index="0" disallow="pedestrian" speed="3.65" length="1.44" shape="928.26,536.66 927.89,535.26"/>
    </edge>
    <edge id=":cluster_339975567_43242046_19" function="internal">
        <lane id=":cluster_339975567_43242046_19_0" index="0" allow="delivery" speed="6.67" length="5.90" shape="930.56,532.34 931.50,531.25 933.50,530.56 935.76,531.20"/>
    </edge>
    <edge id=":cluster_339975567_43242046_20" function="internal">
        <lane id=":cluster_339975567_43242046_20_0" index="0" disallow="pedestrian" speed="8.03" length="10.08" shape="928.90,532.58 928.26,529.73 926.16,527.27 922.66,525.49"/>
    </edge>
    <edge id=":cluster_339975567_43242046_21" function="internal">
        <lane id=":cluster_339975567_43242046_21_0" index="0" disallow="pedestrian" speed="3.65" length="3.23" shape="927.89,535.26 927.26,534.63 926.37,534.75 925.23,535.63"/>
    </edge>
    <edge id=":cluster_339975567_43242046_12" function="internal">
        <lane id=":cluster_339975567_43242046_12_0" index="0" disallow="pedestrian" speed="6.54" length="9.09" shape="921.62,528.51 923.86,529.66 925.21,531.22 925.67,533.21 925.23,535.63"/>
    </edge>
    <edge id=":cluster_339975567_43242046_13" function="internal">
        <lane id=":cluster_339975567_43242046_13_0" index="0" allow="delivery" speed="6.95" length="14.48" shape="921.62,528.51 926.08,529.58 929.60,529.83 932.66,530.09 935.76,531.20"/>
    </edge>
    <edge id=":cluster_339975567_43242046_14" function="internal">
        <lane id=":cluster_339975567_43242046_14_0" index="0" disallow="pedestrian" speed="8.29" length="14.29" shape="921.62,528.51 925.24,529.17 928.36,528.45 930.97,526.35 933.07,522.88"/>
    </edge>
    <edge id=":cluster_339975567_43242046_15" function="internal">
        <lane id=":cluster_339975567_43242046_15_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="921.62,528.51 923.01,528.15 923.65,527.52 923.53,526.64 922.66,525.49"/>
    </edge>
    <edge id=":cluster_339975567_43242046_c0" function="crossing" crossingEdges="38167741#5 -38167741#5">
        <lane id=":cluster_339975567_43242046_c0_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="933.72,525.36 927.88,522.76"/>
    </edge>
    <edge id=":cluster_339975567_43242046_c1" function="crossing" crossingEdges="-30738461 30738461">
        <lane id=":cluster_339975567_43242046_c1_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="933.24,531.64 936.33,526.03"/>
    </edge>
    <edge id=":cluster_339975567_43242046_c2" function="crossing" crossingEdges="-38167741#3 38167741#3">
        <lane id=":cluster_339975567_43242046_c2_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="924.35,533.22 930.42,535.27"/>
    </edge>
    <edge id=":cluster_339975567_43242046_c3" function="crossing" crossingEdges="-5724307 5724307">
        <lane id=":cluster_339975567_43242046_c3_0" index="0" allow="pedestrian" speed="1.00" length="6.40" width="4.00" shape="925.07,524.63 922.98,530.68"/>
    </edge>
    <edge id=":cluster_339975567_43242046_w0" function="walkingarea">
        <lane id=":cluster_339975567_43242046_w0_0" index="0" allow="pedestrian" speed="1.00" length="3.68" width="4.00" shape="923.18,523.98 923.84,522.09 926.86,520.12 928.69,520.93 928.01,522.21 927.23,523.18 926.36,523.84 925.39,524.19 924.34,524.24"/>
    </edge>
    <edge id=":cluster_339975567_43242046_w1" function="walkingarea">
        <lane id=":cluster_339975567_43242046_w1_0" index="0" allow="pedestrian" speed="1.00" length="2.40" width="4.00" shape="934.54,523.53 936.36,524.35 938.08,527.00 936.85,526.28 935.87,525.61 935.15,525.01 934.69,524.46 934.48,523.97"/>
    </edge>
    <edge id=":cluster_339975567_43242046_w2" function="walkingarea">
        <lane id=":cluster_339975567_43242046_w2_0" index="0" allow="pedestrian" speed="1.00" length="4.40" width="4.00" shape="934.99,532.60 931.67,537.81 929.78,537.17 930.51,535.30 931.30,533.87 932.14,532.89 933.03,532.35 933.98,532.26"/>
    </edge>
    <edge id=":cluster_339975567_43242046_w3" function="walkingarea">
        <lane id=":cluster_339975567_43242046_w3_0" index="0" allow="pedestrian" speed="1.00" length="3.34" width="4.00" shape="923.71,535.12 921.82,534.48 920.44,531.92 921.09,530.03 922.25,530.54 923.11,531.19 923.69,531.97 923.99,532.89 923.99,533.94"/>
    </edge>

    <edge id="-103268088#0" from="1356135515" to="1192507866" priority="-1" type="highway.service">
        <lane id="-103268088#0_0" index="0" allow="delivery" speed="5.56" length="41.71" shape="520.28,829.93 526.32,788.65"/>
    </edge>
    <edge id="-103268088#1" from="260700546" to="1356135515" priority="-1" type="highway.service">
        <lane id="-103268088#1_0" index="0" allow="delivery" speed="5.56" length="4.35" shape="518.30,843.53 518.92,839.22"/>
    </edge>
    <edge id="-108892340#0" from="564631546" to="53251264" priority="-1" type="highway.tertiary">
        <lane id="-108892340#0_0" index="0" allow="pedestrian" speed="13.89" length="25.67" width="2.00" shape="633.38,969.99 642.72,993.90"/>
        <lane id="-108892340#0_1" index="1" disallow="pedestrian" speed="13.89" length="25.67" shape="635.80,969.04 645.15,992.95"/>
    </edge>
    <edge id="-108892340#1" from="26155586" to="564631546" priority="-1" type="highway.tertiary" shape="619.35,917.75 621.82,929.64 635.56,964.03">
        <lane id="-108892340#1_0" index="0" allow="pedestrian" speed="13.89" length="41.60" width="2.00" shape="615.95,922.01 617.78,930.86 629.95,961.31"/>
        <lane id="-108892340#1_1" index="1" disallow="pedestrian" speed="13.89" length="41.60" shape="618.49,921.48 620.28,930.10 632.37,960.35"/>
    </edge>
    <edge id="-121068757" from="1356130762" to="1356130757" priority="-1" type="highway.footway" shape="529.40,567.93 536.29,567.53 547.48,567.02">
        <lane id="-121068757_0" index="0" allow="pedestrian" speed="8.33" length="11.31" shape="529.49,569.53 536.37,569.13 540.79,568.93"/>
    </edge>
    <edge id="-121068763" from="1356130769" to="1356130767" priority="-1" type="highway.service">
        <lane id="-121068763_0" index="0" allow="delivery" speed="5.56" length="34.16" shape="684.31,570.91 651.71,560.70"/>
    </edge>
    <edge id="-121068764" from="1356130749" to="1356130728" priority="-1" type="highway.service" shape="592.31,579.49 592.00,585.50 589.16,590.01 588.42,622.10">
        <lane id="-121068764_0" index="0" allow="delivery" speed="5.56" length="38.79" shape="590.71,579.41 590.42,585.00 587.57,589.53 586.93,617.36"/>
    </edge>
    <edge id="-121068765" from="1356130726" to="1356130740" priority="-1" type="highway.footway" shape="653.35,489.29 659.51,490.01 663.60,490.45">
        <lane id="-121068765_0" index="0" allow="pedestrian" speed="8.33" length="4.99" shape="653.16,490.88 658.12,491.46"/>
    </edge>
    <edge id="-121069898#0" from="1356135516" to="1356135515" priority="-1" type="highway.service">
        <lane id="-121069898#0_0" index="0" allow="delivery" speed="5.56" length="15.74" shape="497.54,833.05 513.13,835.25"/>
    </edge>
    <edge id="-121069898#1" from="1356135510" to="1356135516" priority="-1" type="highway.service" shape="483.92,787.73 476.65,828.48 493.30,830.83">
        <lane id="-121069898#1_0" index="0" allow="delivery" speed="5.56" length="56.63" shape="482.34,787.45 474.78,829.83 488.22,831.73"/>
    </edge>
    <edge id="-121069900" from="1356135516" to="1356135514" priority="-1" type="highway.footway" shape="493.30,830.83 491.66,838.88 490.38,845.88">
        <lane id="-121069900_0" index="0" allow="pedestrian" speed="8.33" length="3.70" shape="490.75,835.31 490.09,838.58 490.02,838.94"/>
    </edge>
    <edge id="-122351619" from="1367507446" to="1367507447" priority="-1" type="highway.service">
        <lane id="-122351619_0" index="0" allow="delivery" speed="5.56" length="30.93" shape="588.24,674.17 557.33,675.35"/>
    </edge>
    <edge id="-129013950" from="1424270250" to="1424270251" priority="-1" type="highway.footway">
        <lane id="-129013950_0" index="0" allow="pedestrian" speed="8.33" length="56.54" shape="788.35,929.02 734.27,912.51"/>
    </edge>
    <edge id="-129014453" from="1424274808" to="1424274807" priority="-1" type="highway.service" shape="890.87,768.77 882.24,795.98 843.94,782.71">
        <lane id="-129014453_0" index="0" allow="delivery" speed="5.56" length="59.03" shape="889.34,768.29 881.21,793.93 850.86,783.41"/>
    </edge>
    <edge id="-134220300" from="1476473561" to="1476473559" priority="-1" type="highway.service">
        <lane id="-134220300_0" index="0" allow="delivery" speed="5.56" length="23.44" shape="599.17,809.91 575.75,809.15"/>
    </edge>
    <edge id="-134220302" from="1476473555" to="1476473564" priority="-1" type="highway.service">
        <lane id="-134220302_0" index="0" allow="delivery" speed="5.56" length="16.18" shape="598.31,826.95 582.14,826.60"/>
    </edge>
    <edge id="-136492644" from="1497216949" to="1497216952" priority="-1" type="highway.service" shape="1017.74,461.14 1001.08,451.59 989.84,472.98 1010.00,485.23">
        <lane id="-136492644_0" index="0" allow="delivery" speed="5.56" length="73.28" shape="1018.54,459.75 1000.44,449.38 987.72,473.57 1009.17,486.60"/>
    </edge>
    <edge id="-159243113" from="63357043" to="34814866" priority="-1" type="highway.residential" shape="1137.58,0.00 1086.65,129.82 1061.04,197.70 1034.20,264.19 1002.99,329.05 979.73,400.06">
        <lane id="-159243113_0" index="0" allow="pedestrian" speed="8.33" length="421.96" width="2.00" shape="1133.67,-1.53 1082.73,128.31 1057.13,196.17 1030.36,262.49 999.09,327.48 978.42,390.56"/>
        <lane id="-159243113_1" index="1" disallow="pedestrian" speed="8.33" length="421.96" shape="1136.09,-0.58 1085.16,129.25 1059.55,197.12 1032.74,263.54 1001.50,328.45 980.89,391.37"/>
    </edge>
    <edge id="-165574143" from="34814866" to="1771199559" priority="-1" type="highway.residential" shape="979.73,400.06 973.52,412.66 938.32,471.05">
        <lane id="-165574143_0" index="0" allow="pedestrian" speed="8.33" length="66.28" width="2.00" shape="972.55,405.13 969.83,410.64 938.84,462.05"/>
        <lane id="-165574143_1" index="1" disallow="pedestrian" speed="8.33" length="66.28" shape="974.88,406.28 972.11,411.89 941.07,463.39"/>
    </edge>
    <edge id="-177688392" from="979119480" to="260700116" priority="-1" type="highway.footway" shape="634.36,360.44 632.59,367.86 637.38,371.69">
        <lane id="-177688392_0" index="0" allow="pedestrian" speed="8.33" length="2.98" shape="632.80,360.07 632.11,362.97"/>
    </edge>
    <edge id="-177688397" from="260700116" to="1881108785" priority="-1" type="highway.footway" shape="637.38,371.69 641.87,370.80 642.84,367.89 643.30,363.34 643.97,357.69 644.61,353.32 646.16,349.52 648.89,348.19 653.34,347.66 660.36,344.53 671.96,341.67">
        <lane id="-177688397_0" index="0" allow="pedestrian" speed="8.33" length="50.45" shape="640.95,372.61 643.09,372.19 644.41,368.23 644.89,363.52 645.56,357.90 646.16,353.74 647.41,350.69 649.35,349.75 653.77,349.22 660.88,346.05 672.34,343.22"/>
    </edge>
    <edge id="-179093197" from="1894312954" to="363611097" priority="-1" type="highway.footway" shape="360.79,511.65 319.89,513.25 316.13,515.82">
        <lane id="-179093197_0" index="0" allow="pedestrian" speed="8.33" length="40.73" shape="355.05,510.27 319.37,511.67 315.23,514.50"/>
    </edge>
    <edge id="-206498911#0" from="247378385" to="34677652" priority="-1" type="highway.residential">
        <lane id="-206498911#0_0" index="0" allow="pedestrian" speed="8.33" length="5.59" width="2.00" shape="568.99,862.38 574.54,863.06"/>
        <lane id="-206498911#0_1" index="1" disallow="pedestrian" speed="8.33" length="5.59" shape="569.31,859.80 574.85,860.48"/>
    </edge>
    <edge id="-206498911#1" from="260700546" to="247378385" priority="-1" type="highway.residential">
        <lane id="-206498911#1_0" index="0" allow="pedestrian" speed="8.33" length="35.29" width="2.00" shape="519.66,854.86 554.51,860.40"/>
        <lane id="-206498911#1_1" index="1" disallow="pedestrian" speed="8.33" length="35.29" shape="520.06,852.29 554.92,857.83"/>
    </edge>
    <edge id="-206498911#2" from="1356135514" to="260700546" priority="-1" type="highway.residential">
        <lane id="-206498911#2_0" index="0" allow="pedestrian" speed="8.33" length="16.10" width="2.00" shape="494.46,850.79 510.35,853.36"/>
        <lane id="-206498911#2_1" index="1" disallow="pedestrian" speed="8.33" length="16.10" shape="494.87,848.23 510.76,850.80"/>
    </edge>
    <edge id="-206498911#3" from="26153898" to="1356135514" priority="-1" type="highway.residential" shape="170.34,794.19 173.56,794.71 490.38,845.88">
        <lane id="-206498911#3_0" index="0" allow="pedestrian" speed="8.33" length="319.59" width="2.00" shape="169.67,798.34 172.89,798.86 485.18,849.29"/>
        <lane id="-206498911#3_1" index="1" disallow="pedestrian" speed="8.33" length="319.59" shape="170.08,795.77 173.30,796.29 485.59,846.73"/>
    </edge>
    <edge id="-22959383" from="247378385" to="1757034233" priority="-1" type="highway.unclassified" shape="561.16,857.20 567.39,929.99 567.35,990.31 565.62,1030.67 575.24,1048.19">
        <lane id="-22959383_0" index="0" allow="pedestrian" speed="22.22" length="186.61" width="2.00" shape="557.69,865.93 563.19,930.17 563.15,990.22 561.37,1031.66 571.56,1050.21"/>
        <lane id="-22959383_1" index="1" disallow="pedestrian" speed="22.22" length="186.61" shape="560.28,865.71 565.79,930.06 565.75,990.28 564.00,1031.05 573.84,1048.96"/>
    </edge>
    <edge id="-24038475#0" from="260700116" to="34677711" priority="-1" type="highway.footway" shape="637.38,371.69 587.12,356.45 581.59,354.78 565.93,346.79 563.39,345.47 542.04,347.09 532.52,343.17">
        <lane id="-24038475#0_0" index="0" allow="pedestrian" speed="8.33" length="90.78" shape="627.84,367.12 587.58,354.92 582.19,353.29 566.66,345.37 563.72,343.84 542.30,345.47 541.51,345.14"/>
    </edge>
    <edge id="-24038475#1" from="277310879" to="260700116" priority="-1" type="highway.footway">
        <lane id="-24038475#1_0" index="0" allow="pedestrian" speed="8.33" length="5.78" shape="635.79,382.19 637.50,376.68"/>
    </edge>
    <edge id="-24038475#2" from="278878848" to="277310879" priority="-1" type="highway.footway">
        <lane id="-24038475#2_0" index="0" allow="pedestrian" speed="8.33" length="27.95" shape="624.70,417.87 633.00,391.18"/>
    </edge>
    <edge id="-24038534#0" from="260700545" to="34677659" priority="-1" type="highway.service">
        <lane id="-24038534#0_0" index="0" allow="delivery" speed="5.56" length="19.37" shape="530.60,781.28 548.49,773.85"/>
    </edge>
    <edge id="-24038534#1" from="271359580" to="260700545" priority="-1" type="highway.service" shape="421.04,634.48 423.47,683.13 440.06,701.59 467.55,703.92 467.62,728.47 482.24,729.37 482.51,768.66 527.28,780.93">
        <lane id="-24038534#1_0" index="0" allow="delivery" speed="5.56" length="218.21" shape="419.68,639.35 421.90,683.78 439.29,703.13 465.95,705.39 466.02,729.97 480.65,730.88 480.92,769.88 522.11,781.17"/>
    </edge>
    <edge id="-24396404" from="264778811" to="264778809" priority="-1" type="highway.service" shape="585.79,519.86 588.61,472.85 542.63,471.45">
        <lane id="-24396404_0" index="0" allow="delivery" speed="5.56" length="84.25" shape="587.69,514.87 590.31,471.30 549.72,470.07"/>
    </edge>
    <edge id="-25068137" from="269964106" to="269964108" priority="-1" type="highway.residential" shape="787.33,952.59 783.77,964.37 767.81,1011.46 755.69,1050.44 741.94,1086.85">
        <lane id="-25068137_0" index="0" allow="pedestrian" speed="8.33" length="133.19" width="2.00" shape="780.89,959.40 779.77,963.09 763.82,1010.16 751.72,1049.07 738.01,1085.37"/>
        <lane id="-25068137_1" index="1" disallow="pedestrian" speed="8.33" length="133.19" shape="783.37,960.15 782.25,963.88 766.29,1010.97 754.18,1049.92 740.44,1086.28"/>
    </edge>
    <edge id="-25068700" from="445100348" to="247378375" priority="-1" type="highway.unclassified" shape="308.81,969.86 309.39,967.52 356.14,970.13 371.60,971.83 382.68,974.47 392.67,976.95 400.93,980.23 418.09,988.27 465.32,1014.37 492.03,1029.94 512.32,1041.88 521.34,1047.86 543.89,1067.37 550.29,1080.00 550.29,1085.68">
        <lane id="-25068700_0" index="0" allow="pedestrian" speed="8.33" length="275.04" width="2.00" shape="312.89,970.87 312.63,971.91 355.79,974.32 370.88,975.98 381.69,978.55 391.38,980.96 399.26,984.09 416.18,992.01 463.25,1018.02 489.91,1033.56 510.09,1045.44 518.80,1051.21 540.52,1070.01 546.09,1081.00 546.09,1085.68"/>
        <lane id="-25068700_1" index="1" disallow="pedestrian" speed="8.33" length="275.04" shape="310.36,970.24 310.62,969.19 356.01,971.73 371.33,973.41 382.30,976.02 392.18,978.48 400.29,981.70 417.36,989.70 464.53,1015.76 491.22,1031.32 511.47,1043.24 520.37,1049.14 542.61,1068.37 548.69,1080.38 548.69,1085.68"/>
    </edge>
    <edge id="-25363135#0" from="276419026" to="35651461" priority="-1" type="highway.residential">
        <lane id="-25363135#0_0" index="0" allow="pedestrian" speed="8.33" length="7.62" width="2.00" shape="549.71,513.93 549.20,506.33"/>
        <lane id="-25363135#0_1" index="1" disallow="pedestrian" speed="8.33" length="7.62" shape="547.12,514.10 546.61,506.50"/>
    </edge>
    <edge id="-25363135#1" from="1356130757" to="276419026" priority="-1" type="highway.residential">
        <lane id="-25363135#1_0" index="0" allow="pedestrian" speed="8.33" length="39.83" width="2.00" shape="551.52,562.24 550.16,522.43"/>
        <lane id="-25363135#1_1" index="1" disallow="pedestrian" speed="8.33" length="39.83" shape="548.92,562.33 547.56,522.52"/>
    </edge>
    <edge id="-25363135#2" from="cluster_26153656_34673725" to="1356130757" priority="-1" type="highway.residential" shape="548.79,621.17 547.48,567.02">
        <lane id="-25363135#2_0" index="0" allow="pedestrian" speed="8.33" length="49.35" width="2.00" shape="552.99,621.07 551.80,571.73"/>
        <lane id="-25363135#2_1" index="1" disallow="pedestrian" speed="8.33" length="49.35" shape="550.39,621.13 549.20,571.79"/>
    </edge>
    <edge id="-25363167" from="467106195" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="430.82,461.27 415.49,461.38 382.26,461.50">
        <lane id="-25363167_0" index="0" allow="pedestrian" speed="8.33" length="39.03" shape="426.21,459.70 415.48,459.78 387.19,459.88"/>
    </edge>
    <edge id="-25446022" from="277310886" to="277310879" priority="-1" type="highway.footway">
        <lane id="-25446022_0" index="0" allow="pedestrian" speed="8.33" length="68.20" shape="702.08,409.66 638.03,386.23"/>
    </edge>
    <edge id="-25485133#0" from="277697625" to="277697623" priority="-1" type="highway.service" shape="339.00,452.73 343.53,450.48 347.85,450.38 352.25,452.22">
        <lane id="-25485133#0_0" index="0" allow="delivery" speed="5.56" length="5.89" shape="342.76,452.65 343.92,452.07 347.55,451.99 348.44,452.36"/>
    </edge>
    <edge id="-25485133#1" from="277697630" to="277697625" priority="-1" type="highway.service" shape="355.65,465.81 352.29,469.77 346.86,471.77 341.07,470.64 337.05,467.17 335.16,461.82 335.87,457.07 339.00,452.73">
        <lane id="-25485133#1_0" index="0" allow="delivery" speed="5.56" length="23.17" shape="351.03,468.53 346.73,470.11 341.79,469.15 338.42,466.24 336.80,461.66 337.39,457.69 337.53,457.50"/>
    </edge>
    <edge id="-25485133#2" from="277697623" to="277697630" priority="-1" type="highway.service" shape="352.25,452.22 355.27,455.51 356.75,460.26 355.65,465.81">
        <lane id="-25485133#2_0" index="0" allow="delivery" speed="5.56" length="5.64" shape="354.06,457.01 355.10,460.35 354.69,462.44"/>
    </edge>
    <edge id="-25952467" from="296924344" to="1835408176" priority="-1" type="highway.footway" shape="624.56,763.06 604.45,783.79 590.81,801.77 564.69,802.34">
        <lane id="-25952467_0" index="0" allow="pedestrian" speed="8.33" length="56.15" shape="614.91,770.71 603.23,782.75 590.00,800.19 572.51,800.57"/>
    </edge>
    <edge id="-26384237#0" from="289047549" to="289047459" priority="-1" type="highway.service">
        <lane id="-26384237#0_0" index="0" allow="delivery" speed="5.56" length="24.06" shape="281.94,600.58 281.53,624.64"/>
    </edge>
    <edge id="-26384237#1" from="806390749" to="289047549" priority="-1" type="highway.service" shape="302.24,595.78 330.35,595.44 329.21,561.03 309.28,561.39 282.86,561.87 283.62,596.00">
        <lane id="-26384237#1_0" index="0" allow="delivery" speed="5.56" length="148.00" shape="302.26,597.38 332.00,597.02 330.76,559.40 309.25,559.79 281.22,560.30 281.92,591.37"/>
    </edge>
    <edge id="-26384237#2" from="289047549" to="806390749" priority="-1" type="highway.service">
        <lane id="-26384237#2_0" index="0" allow="delivery" speed="5.56" length="13.95" shape="288.31,597.54 302.26,597.38"/>
    </edge>
    <edge id="-26384275#0" from="1894312954" to="289047648" priority="-1" type="highway.service">
        <lane id="-26384275#0_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="361.59,508.85 361.53,508.66"/>
    </edge>
    <edge id="-26384275#1" from="853135516" to="1894312954" priority="-1" type="highway.service" shape="364.29,531.80 364.11,526.39 360.79,511.65">
        <lane id="-26384275#1_0" index="0" allow="delivery" speed="5.56" length="12.08" shape="365.74,527.17 365.70,526.19 363.27,515.36"/>
    </edge>
    <edge id="-26384275#2" from="289047670" to="853135516" priority="-1" type="highway.service" shape="365.22,564.88 364.99,556.97 364.29,531.80">
        <lane id="-26384275#2_0" index="0" allow="delivery" speed="5.56" length="28.24" shape="366.82,564.83 366.59,556.93 366.02,536.60"/>
    </edge>
    <edge id="-26384298" from="1192507866" to="260700545" priority="-1" type="highway.service">
        <lane id="-26384298_0" index="0" allow="delivery" speed="5.56" length="2.39" shape="526.39,788.36 527.17,786.10"/>
    </edge>
    <edge id="-26562389#0" from="440765481" to="26189950" priority="-1" type="highway.service">
        <lane id="-26562389#0_0" index="0" allow="delivery" speed="5.56" length="11.12" shape="741.17,939.02 747.86,947.91"/>
    </edge>
    <edge id="-26562389#1" from="1424270251" to="440765481" priority="-1" type="highway.service">
        <lane id="-26562389#1_0" index="0" allow="delivery" speed="5.56" length="12.66" shape="728.31,920.61 735.43,931.07"/>
    </edge>
    <edge id="-26562389#2" from="291185195" to="1424270251" priority="-1" type="highway.service">
        <lane id="-26562389#2_0" index="0" allow="delivery" speed="5.56" length="4.07" shape="718.92,905.76 720.91,909.31"/>
    </edge>
    <edge id="-26562389#3" from="291185192" to="291185195" priority="-1" type="highway.service" shape="715.20,840.44 704.92,870.15 705.04,875.78 718.90,902.47">
        <lane id="-26562389#3_0" index="0" allow="delivery" speed="5.56" length="54.51" shape="712.16,844.33 703.31,869.90 703.45,876.19 713.20,894.97"/>
    </edge>
    <edge id="-26562389#4" from="291185409" to="291185192" priority="-1" type="highway.service" shape="779.76,777.29 732.21,760.46 724.64,762.24 714.46,795.70 717.21,832.89 715.20,840.44">
        <lane id="-26562389#4_0" index="0" allow="delivery" speed="5.56" length="131.86" shape="775.79,774.19 732.30,758.79 723.38,760.89 712.84,795.52 715.59,832.74 714.81,835.68"/>
    </edge>
    <edge id="-26562389#5" from="291185143" to="291185409" priority="-1" type="highway.service">
        <lane id="-26562389#5_0" index="0" allow="delivery" speed="5.56" length="51.29" shape="833.10,794.18 784.67,777.31"/>
    </edge>
    <edge id="-26562391#0" from="291185194" to="291185195" priority="-1" type="highway.service" shape="736.88,848.59 733.06,858.89 727.48,874.84 718.90,902.47">
        <lane id="-26562391#0_0" index="0" allow="delivery" speed="5.56" length="43.00" shape="733.77,852.36 731.55,858.35 725.96,874.34 720.13,893.13"/>
    </edge>
    <edge id="-26562391#1" from="291185148" to="291185194" priority="-1" type="highway.service">
        <lane id="-26562391#1_0" index="0" allow="delivery" speed="5.56" length="24.43" shape="753.15,825.35 738.03,844.54"/>
    </edge>
    <edge id="-26562396" from="291185194" to="291185192" priority="-1" type="highway.service" shape="736.88,848.59 723.46,843.21 715.20,840.44">
        <lane id="-26562396_0" index="0" allow="delivery" speed="5.56" length="13.98" shape="733.19,845.39 724.01,841.71 720.14,840.41"/>
    </edge>
    <edge id="-26562404#0" from="442839527" to="291185409" priority="-1" type="highway.service" shape="819.83,753.25 801.58,746.65 786.83,755.73 779.76,777.29">
        <lane id="-26562404#0_0" index="0" allow="delivery" speed="5.56" length="52.71" shape="816.00,750.16 801.40,744.88 785.49,754.67 779.73,772.25"/>
    </edge>
    <edge id="-26562404#1" from="442839529" to="442839527" priority="-1" type="highway.service">
        <lane id="-26562404#1_0" index="0" allow="delivery" speed="5.56" length="6.38" shape="830.67,755.84 824.74,753.48"/>
    </edge>
    <edge id="-26562404#2" from="291185412" to="442839529" priority="-1" type="highway.service">
        <lane id="-26562404#2_0" index="0" allow="delivery" speed="5.56" length="4.79" shape="844.02,760.80 839.51,759.19"/>
    </edge>
    <edge id="-26775981#0" from="293696006" to="293695864" priority="-1" type="highway.service">
        <lane id="-26775981#0_0" index="0" allow="delivery" speed="5.56" length="14.74" shape="862.89,794.20 849.04,789.17"/>
    </edge>
    <edge id="-26775981#1" from="429587899" to="293696006" priority="-1" type="highway.service">
        <lane id="-26775981#1_0" index="0" allow="delivery" speed="5.56" length="67.20" shape="934.71,820.98 871.76,797.47"/>
    </edge>
    <edge id="-26775981#2" from="293696234" to="429587899" priority="-1" type="highway.service">
        <lane id="-26775981#2_0" index="0" allow="delivery" speed="5.56" length="11.28" shape="954.11,827.64 943.41,824.06"/>
    </edge>
    <edge id="-26775981#3" from="293695883" to="293696234" priority="-1" type="highway.service" shape="1006.24,846.84 1000.94,845.06 958.04,830.64">
        <lane id="-26775981#3_0" index="0" allow="delivery" speed="5.56" length="43.27" shape="1004.05,844.42 1001.45,843.54 963.03,830.63"/>
    </edge>
    <edge id="-26775984" from="293696007" to="293696006" priority="-1" type="highway.service">
        <lane id="-26775984_0" index="0" allow="delivery" speed="5.56" length="38.11" shape="855.09,838.68 866.69,802.38"/>
    </edge>
    <edge id="-26776014#0" from="293696352" to="293696234" priority="-1" type="highway.service">
        <lane id="-26776014#0_0" index="0" allow="delivery" speed="5.56" length="68.26" shape="936.97,900.54 958.10,835.63"/>
    </edge>
    <edge id="-26776014#1" from="293696354" to="293696352" priority="-1" type="highway.service">
        <lane id="-26776014#1_0" index="0" allow="delivery" speed="5.56" length="25.50" shape="963.11,913.62 939.24,904.63"/>
    </edge>
    <edge id="-26776014#2" from="293696356" to="293696354" priority="-1" type="highway.service" shape="942.65,938.60 956.74,943.37 967.01,916.80">
        <lane id="-26776014#2_0" index="0" allow="delivery" speed="5.56" length="36.85" shape="946.74,941.67 957.68,945.38 966.80,921.79"/>
    </edge>
    <edge id="-26776014#3" from="429587898" to="293696356" priority="-1" type="highway.service">
        <lane id="-26776014#3_0" index="0" allow="delivery" speed="5.56" length="18.44" shape="937.77,961.43 942.85,943.71"/>
    </edge>
    <edge id="-26776014#4" from="293696357" to="429587898" priority="-1" type="highway.service">
        <lane id="-26776014#4_0" index="0" allow="delivery" speed="5.56" length="20.84" shape="927.76,990.30 934.79,970.68"/>
    </edge>
    <edge id="-26776026#0" from="293696558" to="293696530" priority="-1" type="highway.service">
        <lane id="-26776026#0_0" index="0" allow="delivery" speed="5.56" length="5.76" shape="822.92,886.16 817.44,884.40"/>
    </edge>
    <edge id="-26776026#1" from="293696556" to="293696558" priority="-1" type="highway.service">
        <lane id="-26776026#1_0" index="0" allow="delivery" speed="5.56" length="23.28" shape="853.93,896.41 831.84,889.06"/>
    </edge>
    <edge id="-26776032" from="293696602" to="293696558" priority="-1" type="highway.service" shape="858.43,883.43 831.67,874.68 826.88,889.10">
        <lane id="-26776032_0" index="0" allow="delivery" speed="5.56" length="41.84" shape="858.93,881.91 830.65,872.66 826.84,884.14"/>
    </edge>
    <edge id="-27059094" from="296893556" to="634580664" priority="-1" type="highway.service" shape="376.55,508.14 380.05,520.73 518.77,517.67 520.03,503.65">
        <lane id="-27059094_0" index="0" allow="delivery" speed="5.56" length="163.78" shape="376.07,512.40 378.84,522.36 520.24,519.24 521.31,507.27"/>
    </edge>
    <edge id="-27059110#0" from="467106195" to="270703391" priority="-1" type="highway.service" shape="430.82,461.27 432.56,501.95 432.88,505.94">
        <lane id="-27059110#0_0" index="0" allow="delivery" speed="5.56" length="34.96" shape="429.42,465.92 430.91,500.85"/>
    </edge>
    <edge id="-27059110#1" from="270703437" to="467106195" priority="-1" type="highway.service" shape="445.91,505.75 445.46,501.65 442.92,456.18 430.94,456.72 430.82,461.27">
        <lane id="-27059110#1_0" index="0" allow="delivery" speed="5.56" length="62.73" shape="446.98,500.18 444.43,454.51 429.38,455.19 429.33,457.11"/>
    </edge>
    <edge id="-30738461" from="cluster_339975567_43242046" to="339975562" priority="-1" type="highway.service" shape="929.88,526.13 960.43,542.99 952.47,559.18 963.11,566.48">
        <lane id="-30738461_0" index="0" allow="delivery" speed="5.56" length="57.95" shape="935.76,531.20 958.32,543.65 950.42,559.72 962.20,567.80"/>
    </edge>
    <edge id="-31281702#0" from="293695883" to="348042902" priority="-1" type="highway.footway" shape="1006.24,846.84 1010.09,854.79 992.30,900.74">
        <lane id="-31281702#0_0" index="0" allow="pedestrian" speed="8.33" length="47.73" shape="1007.43,852.98 1008.35,854.86 991.87,897.42"/>
    </edge>
    <edge id="-31281702#1" from="381910193" to="293695883" priority="-1" type="highway.footway" shape="1080.28,859.93 1040.14,846.66 1027.90,843.63 1013.20,846.09 1006.24,846.84">
        <lane id="-31281702#1_0" index="0" allow="pedestrian" speed="8.33" length="71.44" shape="1080.78,858.41 1040.58,845.12 1027.96,842.00 1012.98,844.50 1012.08,844.60"/>
    </edge>
    <edge id="-31288488" from="293696354" to="348042902" priority="-1" type="highway.service" shape="967.01,916.80 974.49,895.50 992.30,900.74">
        <lane id="-31288488_0" index="0" allow="delivery" speed="5.56" length="30.38" shape="970.10,912.83 975.50,897.46 989.02,901.44"/>
    </edge>
    <edge id="-33049407#0" from="378917495" to="27557127" priority="-1" type="highway.tertiary">
        <lane id="-33049407#0_0" index="0" allow="pedestrian" speed="13.89" length="16.96" width="2.00" shape="803.04,356.00 789.27,346.11"/>
        <lane id="-33049407#0_1" index="1" disallow="pedestrian" speed="13.89" length="16.96" shape="801.52,358.11 787.75,348.22"/>
    </edge>
    <edge id="-33049407#1" from="59824154" to="378917495" priority="-1" type="highway.tertiary">
        <lane id="-33049407#1_0" index="0" allow="pedestrian" speed="13.89" length="15.75" width="2.00" shape="817.73,367.78 805.48,357.87"/>
        <lane id="-33049407#1_1" index="1" disallow="pedestrian" speed="13.89" length="15.75" shape="816.09,369.80 803.85,359.89"/>
    </edge>
    <edge id="-33049407#2" from="1771199559" to="59824154" priority="-1" type="highway.tertiary">
        <lane id="-33049407#2_0" index="0" allow="pedestrian" speed="13.89" length="147.73" width="2.00" shape="934.77,462.76 820.06,369.67"/>
        <lane id="-33049407#2_1" index="1" disallow="pedestrian" speed="13.89" length="147.73" shape="933.13,464.78 818.42,371.69"/>
    </edge>
    <edge id="-33049407#3" from="269964113" to="1771199559" priority="-1" type="highway.tertiary">
        <lane id="-33049407#3_0" index="0" allow="pedestrian" speed="13.89" length="3.16" width="2.00" shape="948.25,474.16 945.87,472.08"/>
        <lane id="-33049407#3_1" index="1" disallow="pedestrian" speed="13.89" length="3.16" shape="946.54,476.12 944.16,474.03"/>
    </edge>
    <edge id="-33049407#4" from="480440288" to="269964113" priority="-1" type="highway.tertiary">
        <lane id="-33049407#4_0" index="0" allow="pedestrian" speed="13.89" length="50.11" width="2.00" shape="999.04,513.51 959.25,483.05"/>
        <lane id="-33049407#4_1" index="1" disallow="pedestrian" speed="13.89" length="50.11" shape="997.46,515.57 957.67,485.11"/>
    </edge>
    <edge id="-33049407#5" from="59824195" to="480440288" priority="-1" type="highway.tertiary">
        <lane id="-33049407#5_0" index="0" allow="pedestrian" speed="13.89" length="30.68" width="2.00" shape="1026.06,533.46 1001.36,515.25"/>
        <lane id="-33049407#5_1" index="1" disallow="pedestrian" speed="13.89" length="30.68" shape="1024.52,535.55 999.82,517.35"/>
    </edge>
    <edge id="-33049407#6" from="266777507" to="59824195" priority="-1" type="highway.tertiary">
        <lane id="-33049407#6_0" index="0" allow="pedestrian" speed="13.89" length="128.34" width="2.00" shape="1136.02,604.45 1028.15,534.90"/>
        <lane id="-33049407#6_1" index="1" disallow="pedestrian" speed="13.89" length="128.34" shape="1134.61,606.63 1026.75,537.09"/>
    </edge>
    <edge id="-33049407#7" from="36745051" to="266777507" priority="-1" type="highway.tertiary">
        <lane id="-33049407#7_0" index="0" allow="pedestrian" speed="13.89" length="2.13" width="2.00" shape="1140.33,607.24 1138.54,606.08"/>
        <lane id="-33049407#7_1" index="1" disallow="pedestrian" speed="13.89" length="2.13" shape="1138.92,609.43 1137.13,608.26"/>
    </edge>
    <edge id="-33070760#0" from="34677711" to="26154191" priority="-1" type="highway.residential" shape="532.52,343.17 531.99,331.89 530.06,300.00 526.51,244.92 526.52,229.65 527.97,214.20 531.02,204.38 535.46,195.39 541.44,187.75">
        <lane id="-33070760#0_0" index="0" allow="pedestrian" speed="8.33" length="151.36" width="2.00" shape="536.44,337.17 536.18,331.66 534.25,299.74 530.71,244.79 530.72,229.85 532.11,215.03 534.93,205.94 539.03,197.64 544.75,190.34"/>
        <lane id="-33070760#0_1" index="1" disallow="pedestrian" speed="8.33" length="151.36" shape="533.85,337.29 533.59,331.80 531.66,299.90 528.11,244.87 528.12,229.73 529.55,214.52 532.51,204.98 536.82,196.25 542.70,188.74"/>
    </edge>
    <edge id="-33070760#1" from="43242031" to="34677711" priority="-1" type="highway.residential">
        <lane id="-33070760#1_0" index="0" allow="pedestrian" speed="8.33" length="38.62" width="2.00" shape="541.19,389.93 537.53,351.48"/>
        <lane id="-33070760#1_1" index="1" disallow="pedestrian" speed="8.33" length="38.62" shape="538.60,390.18 534.94,351.73"/>
    </edge>
    <edge id="-33070760#2" from="264778809" to="43242031" priority="-1" type="highway.residential">
        <lane id="-33070760#2_0" index="0" allow="pedestrian" speed="8.33" length="61.96" width="2.00" shape="546.54,466.97 542.37,405.16"/>
        <lane id="-33070760#2_1" index="1" disallow="pedestrian" speed="8.33" length="61.96" shape="543.94,467.15 539.77,405.33"/>
    </edge>
    <edge id="-33070760#3" from="35651461" to="264778809" priority="-1" type="highway.residential">
        <lane id="-33070760#3_0" index="0" allow="pedestrian" speed="8.33" length="20.80" width="2.00" shape="548.58,497.13 547.17,476.38"/>
        <lane id="-33070760#3_1" index="1" disallow="pedestrian" speed="8.33" length="20.80" shape="545.99,497.31 544.58,476.56"/>
    </edge>
    <edge id="-36943288#0" from="667901703" to="429587898" priority="-1" type="highway.service">
        <lane id="-36943288#0_0" index="0" allow="delivery" speed="5.56" length="0.75" shape="929.12,965.45 929.83,965.67"/>
    </edge>
    <edge id="-36943288#1" from="429587900" to="667901703" priority="-1" type="highway.service">
        <lane id="-36943288#1_0" index="0" allow="delivery" speed="5.56" length="5.98" shape="914.38,960.46 920.02,962.43"/>
    </edge>
    <edge id="-36943289#0" from="429587902" to="429587901" priority="-1" type="highway.footway">
        <lane id="-36943289#0_0" index="0" allow="pedestrian" speed="8.33" length="1.17" shape="911.97,931.72 911.94,932.90"/>
    </edge>
    <edge id="-36943289#1" from="436828486" to="429587902" priority="-1" type="highway.footway">
        <lane id="-36943289#1_0" index="0" allow="pedestrian" speed="8.33" length="51.24" shape="860.61,910.83 909.49,926.18"/>
    </edge>
    <edge id="-36943289#2" from="429587903" to="436828486" priority="-1" type="highway.footway">
        <lane id="-36943289#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="853.89,908.50 854.07,908.58"/>
    </edge>
    <edge id="-36943289#3" from="293696556" to="429587903" priority="-1" type="highway.footway" shape="853.43,897.93 855.40,898.62 852.30,906.15">
        <lane id="-36943289#3_0" index="0" allow="pedestrian" speed="8.33" length="2.12" shape="852.90,899.44 853.28,899.57 852.62,901.16"/>
    </edge>
    <edge id="-36943290" from="429587906" to="429587908" priority="-1" type="highway.footway">
        <lane id="-36943290_0" index="0" allow="pedestrian" speed="8.33" length="3.79" shape="911.10,941.32 913.12,944.53"/>
    </edge>
    <edge id="-36943292#0" from="429587900" to="429587907" priority="-1" type="highway.service">
        <lane id="-36943292#0_0" index="0" allow="delivery" speed="5.56" length="5.92" shape="907.39,961.56 905.72,967.24"/>
    </edge>
    <edge id="-36943292#1" from="429587908" to="429587900" priority="-1" type="highway.service">
        <lane id="-36943292#1_0" index="0" allow="delivery" speed="5.56" length="6.74" shape="913.25,945.99 910.68,952.22"/>
    </edge>
    <edge id="-36943296#0" from="667901708" to="293696352" priority="-1" type="highway.service">
        <lane id="-36943296#0_0" index="0" allow="delivery" speed="5.56" length="8.31" shape="931.86,917.56 934.19,909.59"/>
    </edge>
    <edge id="-36943296#1" from="429587921" to="667901708" priority="-1" type="highway.service">
        <lane id="-36943296#1_0" index="0" allow="delivery" speed="5.56" length="0.70" shape="928.56,927.68 928.79,927.01"/>
    </edge>
    <edge id="-36943301" from="429587899" to="429587940" priority="-1" type="highway.service">
        <lane id="-36943301_0" index="0" allow="delivery" speed="5.56" length="44.09" shape="935.44,827.99 921.05,869.67"/>
    </edge>
    <edge id="-37399604#0" from="436828505" to="436828502" priority="-1" type="highway.footway">
        <lane id="-37399604#0_0" index="0" allow="pedestrian" speed="8.33" length="6.27" shape="819.34,898.63 813.41,896.61"/>
    </edge>
    <edge id="-37399604#1" from="437327480" to="436828505" priority="-1" type="highway.footway">
        <lane id="-37399604#1_0" index="0" allow="pedestrian" speed="8.33" length="22.25" shape="846.28,907.49 825.12,900.58"/>
    </edge>
    <edge id="-37399604#2" from="436828507" to="437327480" priority="-1" type="highway.footway">
        <lane id="-37399604#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="854.16,910.06 853.97,910.00"/>
    </edge>
    <edge id="-37399605" from="436828507" to="436828486" priority="-1" type="highway.steps">
        <lane id="-37399605_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="857.04,911.69 857.12,911.50"/>
    </edge>
    <edge id="-37399606" from="436828505" to="429587903" priority="-1" type="highway.footway" shape="823.22,901.64 824.97,896.81 852.30,906.15">
        <lane id="-37399606_0" index="0" allow="pedestrian" speed="8.33" length="23.11" shape="825.84,899.12 825.94,898.83 847.52,906.21"/>
    </edge>
    <edge id="-37415994" from="437327480" to="307961022" priority="-1" type="highway.footway">
        <lane id="-37415994_0" index="0" allow="pedestrian" speed="8.33" length="1.43" shape="847.31,914.91 846.99,916.30"/>
    </edge>
    <edge id="-37593790#0" from="633292230" to="440696682" priority="-1" type="highway.footway">
        <lane id="-37593790#0_0" index="0" allow="pedestrian" speed="8.33" length="14.70" shape="845.53,847.51 831.43,843.37"/>
    </edge>
    <edge id="-37593790#1" from="450519041" to="633292230" priority="-1" type="highway.footway">
        <lane id="-37593790#1_0" index="0" allow="pedestrian" speed="8.33" length="7.39" shape="861.56,852.43 854.50,850.23"/>
    </edge>
    <edge id="-37593791#0" from="442839521" to="440696683" priority="-1" type="highway.footway">
        <lane id="-37593791#0_0" index="0" allow="pedestrian" speed="8.33" length="20.36" shape="824.46,728.84 830.11,709.28"/>
    </edge>
    <edge id="-37593791#1" from="307961027" to="442839521" priority="-1" type="highway.footway" shape="816.96,728.68 822.18,730.80 822.53,729.77">
        <lane id="-37593791#1_0" index="0" allow="pedestrian" speed="8.33" length="8.85" shape="816.36,730.16 823.15,732.92 823.64,731.48"/>
    </edge>
    <edge id="-37601917" from="429587921" to="429587902" priority="-1" type="highway.footway">
        <lane id="-37601917_0" index="0" allow="pedestrian" speed="8.33" length="3.89" shape="923.48,927.62 919.82,926.31"/>
    </edge>
    <edge id="-37601918" from="440765482" to="440765481" priority="-1" type="highway.service" shape="771.12,935.39 746.50,930.47 739.07,933.57">
        <lane id="-37601918_0" index="0" allow="delivery" speed="5.56" length="28.52" shape="771.43,933.82 746.33,928.81 743.64,929.93"/>
    </edge>
    <edge id="-37752125#0" from="442839558" to="442839529" priority="-1" type="highway.service" shape="827.59,732.85 830.68,725.70 845.08,731.17 839.06,746.92 834.51,759.09">
        <lane id="-37752125#0_0" index="0" allow="delivery" speed="5.56" length="37.15" shape="830.99,729.01 831.54,727.74 843.01,732.10 837.56,746.35 834.68,754.06"/>
    </edge>
    <edge id="-37752125#1" from="442839527" to="442839558" priority="-1" type="highway.service">
        <lane id="-37752125#1_0" index="0" allow="delivery" speed="5.56" length="10.23" shape="822.98,749.47 826.62,739.91"/>
    </edge>
    <edge id="-37752126#0" from="442839558" to="442839576" priority="-1" type="highway.footway">
        <lane id="-37752126#0_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="821.64,732.10 821.44,732.13"/>
    </edge>
    <edge id="-37752126#1" from="442839521" to="442839558" priority="-1" type="highway.footway">
        <lane id="-37752126#1_0" index="0" allow="pedestrian" speed="8.33" length="6.97" shape="811.94,725.19 817.89,728.82"/>
    </edge>
    <edge id="-38167738#0" from="1424270250" to="269964106" priority="-1" type="highway.residential">
        <lane id="-38167738#0_0" index="0" allow="pedestrian" speed="13.89" length="7.45" width="2.00" shape="788.82,935.80 786.34,942.82"/>
        <lane id="-38167738#0_1" index="1" disallow="pedestrian" speed="13.89" length="7.45" shape="791.27,936.67 788.79,943.69"/>
    </edge>
    <edge id="-38167738#1" from="436828502" to="1424270250" priority="-1" type="highway.residential">
        <lane id="-38167738#1_0" index="0" allow="pedestrian" speed="13.89" length="29.21" width="2.00" shape="801.04,899.14 791.88,926.88"/>
        <lane id="-38167738#1_1" index="1" disallow="pedestrian" speed="13.89" length="29.21" shape="803.51,899.96 794.35,927.70"/>
    </edge>
    <edge id="-38167738#2" from="293696530" to="436828502" priority="-1" type="highway.residential">
        <lane id="-38167738#2_0" index="0" allow="pedestrian" speed="13.89" length="3.42" width="2.00" shape="805.06,886.97 803.99,890.22"/>
        <lane id="-38167738#2_1" index="1" disallow="pedestrian" speed="13.89" length="3.42" shape="807.53,887.78 806.46,891.03"/>
    </edge>
    <edge id="-38167738#3" from="440696682" to="293696530" priority="-1" type="highway.residential">
        <lane id="-38167738#3_0" index="0" allow="pedestrian" speed="13.89" length="33.91" width="2.00" shape="819.05,845.88 808.09,877.97"/>
        <lane id="-38167738#3_1" index="1" disallow="pedestrian" speed="13.89" length="33.91" shape="821.51,846.72 810.55,878.81"/>
    </edge>
    <edge id="-38167738#4" from="291185143" to="440696682" priority="-1" type="highway.residential">
        <lane id="-38167738#4_0" index="0" allow="pedestrian" speed="13.89" length="37.95" width="2.00" shape="833.55,800.98 821.95,837.11"/>
        <lane id="-38167738#4_1" index="1" disallow="pedestrian" speed="13.89" length="37.95" shape="836.03,801.78 824.42,837.91"/>
    </edge>
    <edge id="-38167738#5" from="293695864" to="291185143" priority="-1" type="highway.residential">
        <lane id="-38167738#5_0" index="0" allow="pedestrian" speed="13.89" length="0.43" width="2.00" shape="836.60,791.64 836.46,792.05"/>
        <lane id="-38167738#5_1" index="1" disallow="pedestrian" speed="13.89" length="0.43" shape="839.07,792.46 838.93,792.87"/>
    </edge>
    <edge id="-38167738#6" from="1424274807" to="293695864" priority="-1" type="highway.residential">
        <lane id="-38167738#6_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.00" shape="839.02,784.27 838.96,784.46"/>
        <lane id="-38167738#6_1" index="1" disallow="pedestrian" speed="13.89" length="0.20" shape="841.49,785.08 841.43,785.27"/>
    </edge>
    <edge id="-38167738#7" from="291185412" to="1424274807" priority="-1" type="highway.residential">
        <lane id="-38167738#7_0" index="0" allow="pedestrian" speed="13.89" length="9.93" width="2.00" shape="844.41,767.60 841.36,777.05"/>
        <lane id="-38167738#7_1" index="1" disallow="pedestrian" speed="13.89" length="9.93" shape="846.88,768.40 843.83,777.85"/>
    </edge>
    <edge id="-38167738#8" from="cluster_269964112_269964114" to="291185412" priority="-1" type="highway.residential" shape="866.03,718.60 849.80,764.58">
        <lane id="-38167738#8_0" index="0" allow="pedestrian" speed="13.89" length="44.03" width="2.00" shape="862.07,717.20 847.41,758.72"/>
        <lane id="-38167738#8_1" index="1" disallow="pedestrian" speed="13.89" length="44.03" shape="864.52,718.07 849.86,759.59"/>
    </edge>
    <edge id="-38167741#1" from="36854115" to="cluster_269964112_269964114" priority="-1" type="highway.residential" shape="879.39,677.58 869.52,707.34">
        <lane id="-38167741#1_0" index="0" allow="pedestrian" speed="8.33" length="26.48" width="2.00" shape="873.87,680.88 865.53,706.02"/>
        <lane id="-38167741#1_1" index="1" disallow="pedestrian" speed="8.33" length="26.48" shape="876.34,681.70 868.00,706.84"/>
    </edge>
    <edge id="-38167741#2" from="36854116" to="36854115" priority="-1" type="highway.residential" shape="903.77,602.61 887.71,653.23 879.39,677.58">
        <lane id="-38167741#2_0" index="0" allow="pedestrian" speed="8.33" length="67.25" width="2.00" shape="897.64,608.05 883.72,651.92 876.87,671.98"/>
        <lane id="-38167741#2_1" index="1" disallow="pedestrian" speed="8.33" length="67.25" shape="900.12,608.84 886.19,652.73 879.33,672.82"/>
    </edge>
    <edge id="-38167741#3" from="cluster_339975567_43242046" to="36854116" priority="-1" type="highway.residential" shape="929.03,529.38 916.61,566.13 903.77,602.61">
        <lane id="-38167741#3_0" index="0" allow="pedestrian" speed="8.33" length="63.09" width="2.00" shape="922.77,534.80 912.64,564.76 902.20,594.42"/>
        <lane id="-38167741#3_1" index="1" disallow="pedestrian" speed="8.33" length="63.09" shape="925.23,535.63 915.10,565.61 904.65,595.29"/>
    </edge>
    <edge id="-38167741#5" from="269964113" to="cluster_339975567_43242046" priority="-1" type="highway.residential" shape="949.87,481.16 929.88,526.13">
        <lane id="-38167741#5_0" index="0" allow="pedestrian" speed="8.33" length="36.36" width="2.00" shape="942.54,487.31 927.77,520.53"/>
        <lane id="-38167741#5_1" index="1" disallow="pedestrian" speed="8.33" length="36.36" shape="944.92,488.36 930.15,521.58"/>
    </edge>
    <edge id="-38227185" from="440696681" to="450519041" priority="-1" type="highway.steps">
        <lane id="-38227185_0" index="0" allow="pedestrian" speed="1.39" length="3.18" shape="864.88,853.50 861.85,852.52"/>
    </edge>
    <edge id="-38306209" from="429587901" to="429587906" priority="-1" type="highway.steps">
        <lane id="-38306209_0" index="0" allow="pedestrian" speed="1.39" length="4.13" shape="911.86,933.35 910.59,937.28"/>
    </edge>
    <edge id="-39085064" from="467011004" to="467011002" priority="-1" type="highway.footway" shape="652.81,670.46 606.60,664.03 550.07,661.50">
        <lane id="-39085064_0" index="0" allow="pedestrian" speed="8.33" length="91.04" shape="647.72,668.14 606.75,662.43 557.12,660.21"/>
    </edge>
    <edge id="-4304448#1" from="34677652" to="cluster_26153648_34043448" priority="-1" type="highway.residential" shape="585.43,860.15 614.09,863.55">
        <lane id="-4304448#1_0" index="0" allow="pedestrian" speed="8.33" length="23.65" width="2.00" shape="590.11,864.93 613.60,867.72"/>
        <lane id="-4304448#1_1" index="1" disallow="pedestrian" speed="8.33" length="23.65" shape="590.41,862.35 613.90,865.14"/>
    </edge>
    <edge id="-44068783" from="560140375" to="560140373" priority="-1" type="highway.service" shape="419.49,766.11 380.90,759.16 385.19,635.53">
        <lane id="-44068783_0" index="0" allow="delivery" speed="5.56" length="155.27" shape="419.77,764.54 382.55,757.83 386.62,640.46"/>
    </edge>
    <edge id="-44419041" from="564631547" to="564631546" priority="-1" type="highway.service">
        <lane id="-44419041_0" index="0" allow="delivery" speed="5.56" length="62.57" shape="699.82,938.03 641.30,960.15"/>
    </edge>
    <edge id="-47328513" from="602783338" to="36854120" priority="-1" type="highway.path">
        <lane id="-47328513_0" index="0" allow="pedestrian" speed="2.78" length="13.87" shape="832.17,681.51 835.35,668.01"/>
    </edge>
    <edge id="-49042723#0" from="622336955" to="622336943" priority="-1" type="highway.footway" shape="341.09,430.37 332.53,430.84 326.09,437.13 334.24,449.39">
        <lane id="-49042723#0_0" index="0" allow="pedestrian" speed="8.33" length="30.86" shape="336.32,429.03 331.84,429.28 324.02,436.91 332.57,449.77"/>
    </edge>
    <edge id="-49042723#1" from="622336960" to="622336955" priority="-1" type="highway.footway">
        <lane id="-49042723#1_0" index="0" allow="pedestrian" speed="8.33" length="15.44" shape="361.12,427.66 345.71,428.51"/>
    </edge>
    <edge id="-49042724" from="622336943" to="277697625" priority="-1" type="highway.steps">
        <lane id="-49042724_0" index="0" allow="pedestrian" speed="1.39" length="0.47" shape="333.81,451.05 334.20,451.32"/>
    </edge>
    <edge id="-49042726#0" from="622336972" to="622336968" priority="-1" type="highway.footway">
        <lane id="-49042726#0_0" index="0" allow="pedestrian" speed="8.33" length="12.89" shape="348.32,428.43 361.19,427.67"/>
    </edge>
    <edge id="-49042726#1" from="622336980" to="622336972" priority="-1" type="highway.footway">
        <lane id="-49042726#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="342.22,428.79 342.42,428.78"/>
    </edge>
    <edge id="-49042726#2" from="622336990" to="622336980" priority="-1" type="highway.footway" shape="325.00,404.20 326.45,421.63 326.89,428.10 340.93,427.27">
        <lane id="-49042726#2_0" index="0" allow="pedestrian" speed="8.33" length="29.75" shape="323.96,411.02 324.85,421.76 325.40,429.79 336.31,429.15"/>
    </edge>
    <edge id="-49042727" from="622336999" to="622336972" priority="-1" type="highway.footway" shape="342.03,402.83 343.23,421.37 343.48,427.11">
        <lane id="-49042727_0" index="0" allow="pedestrian" speed="8.33" length="12.79" shape="340.87,409.67 341.63,421.46 341.67,422.43"/>
    </edge>
    <edge id="-49042728" from="622336955" to="622336980" priority="-1" type="highway.steps">
        <lane id="-49042728_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="342.61,428.84 342.60,428.64"/>
    </edge>
    <edge id="-49047248" from="277697630" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="355.65,465.81 361.16,471.85 366.29,475.02 371.39,476.40 378.15,476.55 381.37,476.65">
        <lane id="-49047248_0" index="0" allow="pedestrian" speed="8.33" length="20.92" shape="357.93,470.68 360.13,473.09 365.65,476.50 371.16,478.00 376.62,478.12"/>
    </edge>
    <edge id="-49844607" from="633292230" to="293696007" priority="-1" type="highway.footway">
        <lane id="-49844607_0" index="0" allow="pedestrian" speed="8.33" length="7.75" shape="852.51,846.32 854.99,838.98"/>
    </edge>
    <edge id="-50005239#0" from="622336960" to="277697623" priority="-1" type="highway.service" shape="365.98,428.99 366.22,436.76 362.43,443.58 352.25,452.22">
        <lane id="-50005239#0_0" index="0" allow="delivery" speed="5.56" length="17.86" shape="364.53,433.82 364.61,436.37 361.17,442.55 354.89,447.88"/>
    </edge>
    <edge id="-50005239#1" from="622336968" to="622336960" priority="-1" type="highway.service">
        <lane id="-50005239#1_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="364.28,427.38 364.29,427.58"/>
    </edge>
    <edge id="-50005239#2" from="277697633" to="622336968" priority="-1" type="highway.service" shape="364.31,401.02 364.69,407.88 365.79,425.79">
        <lane id="-50005239#2_0" index="0" allow="delivery" speed="5.56" length="13.33" shape="363.09,407.88 363.90,421.19"/>
    </edge>
    <edge id="-5088373#0" from="34677731" to="34677711" priority="-1" type="highway.residential">
        <lane id="-5088373#0_0" index="0" allow="pedestrian" speed="8.33" length="139.75" width="2.00" shape="394.64,398.48 525.76,350.14"/>
        <lane id="-5088373#0_1" index="1" disallow="pedestrian" speed="8.33" length="139.75" shape="393.74,396.04 524.86,347.70"/>
    </edge>
    <edge id="-5088373#1" from="277697633" to="34677731" priority="-1" type="highway.residential">
        <lane id="-5088373#1_0" index="0" allow="pedestrian" speed="8.33" length="8.70" width="2.00" shape="369.12,404.57 377.73,403.33"/>
        <lane id="-5088373#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.70" shape="368.75,402.00 377.36,400.76"/>
    </edge>
    <edge id="-5088373#2" from="622336999" to="277697633" priority="-1" type="highway.residential">
        <lane id="-5088373#2_0" index="0" allow="pedestrian" speed="8.33" length="12.90" width="2.00" shape="346.97,406.64 359.83,405.60"/>
        <lane id="-5088373#2_1" index="1" disallow="pedestrian" speed="8.33" length="12.90" shape="346.76,404.05 359.62,403.01"/>
    </edge>
    <edge id="-5088373#3" from="622336990" to="622336999" priority="-1" type="highway.residential">
        <lane id="-5088373#3_0" index="0" allow="pedestrian" speed="8.33" length="7.59" width="2.00" shape="330.04,408.01 337.60,407.40"/>
        <lane id="-5088373#3_1" index="1" disallow="pedestrian" speed="8.33" length="7.59" shape="329.83,405.42 337.39,404.81"/>
    </edge>
    <edge id="-5088373#4" from="35510535" to="622336990" priority="-1" type="highway.residential">
        <lane id="-5088373#4_0" index="0" allow="pedestrian" speed="8.33" length="12.91" width="2.00" shape="307.80,409.82 320.67,408.77"/>
        <lane id="-5088373#4_1" index="1" disallow="pedestrian" speed="8.33" length="12.91" shape="307.59,407.22 320.45,406.18"/>
    </edge>
    <edge id="-5229164#0" from="34814866" to="34814874" priority="-1" type="highway.residential" shape="979.73,400.06 837.74,311.95 803.16,290.88">
        <lane id="-5229164#0_0" index="0" allow="pedestrian" speed="8.33" length="199.01" width="2.00" shape="974.62,391.95 839.94,308.37 805.35,287.29"/>
        <lane id="-5229164#0_1" index="1" disallow="pedestrian" speed="8.33" length="199.01" shape="973.25,394.16 838.58,310.59 803.99,289.51"/>
    </edge>
    <edge id="-5229164#1" from="27557122" to="34814866" priority="-1" type="highway.residential" shape="1593.78,748.25 1506.54,715.46 1455.13,690.58 1321.22,610.52 1266.64,577.07 1253.76,569.19 1184.74,526.90 1153.07,507.26 1033.98,433.60 979.73,400.06">
        <lane id="-5229164#1_0" index="0" allow="pedestrian" speed="8.33" length="699.18" width="2.00" shape="1595.26,744.32 1508.20,711.60 1457.13,686.88 1323.40,606.93 1268.83,573.49 1255.95,565.61 1186.94,523.32 1155.28,503.69 1036.19,430.03 988.51,400.55"/>
        <lane id="-5229164#1_1" index="1" disallow="pedestrian" speed="8.33" length="699.18" shape="1594.34,746.75 1507.17,713.99 1455.89,689.17 1322.05,609.15 1267.48,575.71 1254.60,567.83 1185.58,525.54 1153.91,505.90 1034.82,432.24 987.14,402.76"/>
    </edge>
    <edge id="-5237595" from="36854116" to="28142772" priority="-1" type="highway.residential">
        <lane id="-5237595_0" index="0" allow="pedestrian" speed="8.33" length="190.18" width="2.00" shape="898.37,596.26 718.99,533.09"/>
        <lane id="-5237595_1" index="1" disallow="pedestrian" speed="8.33" length="190.18" shape="897.51,598.71 718.13,535.55"/>
    </edge>
    <edge id="-5237597" from="36854120" to="36854115" priority="-1" type="highway.service">
        <lane id="-5237597_0" index="0" allow="delivery" speed="5.56" length="36.54" shape="837.36,666.84 872.41,677.19"/>
    </edge>
    <edge id="-52572950#0" from="667901706" to="293696356" priority="-1" type="highway.path" shape="934.08,925.48 935.29,933.31 940.85,936.73 942.65,938.60">
        <lane id="-52572950#0_0" index="0" allow="pedestrian" speed="2.78" length="0.68" shape="938.45,937.13 939.03,937.49"/>
    </edge>
    <edge id="-52572950#1" from="667901708" to="667901706" priority="-1" type="highway.path" shape="929.34,920.51 933.26,923.96 934.08,925.48">
        <lane id="-52572950#1_0" index="0" allow="pedestrian" speed="2.78" length="0.20" shape="931.91,924.84 932.01,925.01"/>
    </edge>
    <edge id="-52572951#0" from="667901703" to="667901709" priority="-1" type="highway.footway" shape="924.94,962.46 924.72,963.77 919.42,980.64 914.71,992.68">
        <lane id="-52572951#0_0" index="0" allow="pedestrian" speed="8.33" length="19.69" shape="921.98,967.15 917.91,980.11 915.69,985.80"/>
    </edge>
    <edge id="-52572951#1" from="667901706" to="667901703" priority="-1" type="highway.footway" shape="934.08,925.48 932.28,929.65 932.53,932.17 930.44,944.54 926.50,958.20 924.94,962.46">
        <lane id="-52572951#1_0" index="0" allow="pedestrian" speed="8.33" length="21.62" shape="930.20,936.37 928.88,944.18 925.08,957.34"/>
    </edge>
    <edge id="-5563258#0" from="cluster_270703615_622360014" to="34677731" priority="-1" type="highway.footway" shape="382.26,461.50 384.82,423.05 387.11,417.04 382.85,398.35">
        <lane id="-5563258#0_0" index="0" allow="pedestrian" speed="8.33" length="53.24" shape="384.18,456.68 386.40,423.40 388.78,417.16 385.84,404.29"/>
    </edge>
    <edge id="-5563258#2" from="634580663" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="381.31,508.05 381.37,476.65">
        <lane id="-5563258#2_0" index="0" allow="pedestrian" speed="8.33" length="21.55" shape="382.92,502.81 382.96,481.26"/>
    </edge>
    <edge id="-5724307" from="cluster_339975567_43242046" to="43242043" priority="-1" type="highway.residential" shape="929.03,529.38 744.14,465.54 737.34,463.36">
        <lane id="-5724307_0" index="0" allow="pedestrian" speed="8.33" length="190.55" width="2.00" shape="923.51,523.03 745.47,461.55 743.36,460.88"/>
        <lane id="-5724307_1" index="1" disallow="pedestrian" speed="8.33" length="190.55" shape="922.66,525.49 744.65,464.02 742.56,463.35"/>
    </edge>
    <edge id="-5724308#0" from="278878848" to="43242031" priority="-1" type="highway.residential">
        <lane id="-5724308#0_0" index="0" allow="pedestrian" speed="8.33" length="73.66" width="2.00" shape="617.93,418.35 548.13,394.82"/>
        <lane id="-5724308#0_1" index="1" disallow="pedestrian" speed="8.33" length="73.66" shape="617.10,420.81 547.30,397.29"/>
    </edge>
    <edge id="-5724308#1" from="70936994" to="278878848" priority="-1" type="highway.residential">
        <lane id="-5724308#1_0" index="0" allow="pedestrian" speed="8.33" length="45.29" width="2.00" shape="669.72,435.92 626.83,421.36"/>
        <lane id="-5724308#1_1" index="1" disallow="pedestrian" speed="8.33" length="45.29" shape="668.88,438.38 626.00,423.82"/>
    </edge>
    <edge id="-5724308#2" from="43242035" to="70936994" priority="-1" type="highway.residential">
        <lane id="-5724308#2_0" index="0" allow="pedestrian" speed="8.33" length="50.85" width="2.00" shape="725.60,455.46 677.62,438.64"/>
        <lane id="-5724308#2_1" index="1" disallow="pedestrian" speed="8.33" length="50.85" shape="724.74,457.91 676.76,441.10"/>
    </edge>
    <edge id="-58149866#0" from="721437426" to="445067630" priority="-1" type="highway.path" shape="267.44,892.82 222.22,889.10 172.06,892.73">
        <lane id="-58149866#0_0" index="0" allow="pedestrian" speed="2.78" length="93.88" shape="265.55,891.06 222.23,887.50 171.94,891.13"/>
    </edge>
    <edge id="-58149866#1" from="765703090" to="721437426" priority="-1" type="highway.path" shape="546.88,998.44 513.42,966.58 492.14,955.35 414.53,933.99 379.59,930.04 318.03,914.75 267.44,892.82">
        <lane id="-58149866#1_0" index="0" allow="pedestrian" speed="2.78" length="290.82" shape="545.77,995.18 514.36,965.27 492.73,953.85 414.83,932.41 379.87,928.46 318.54,913.23 278.34,895.80"/>
    </edge>
    <edge id="-61284122" from="721437426" to="765703090" priority="-1" type="highway.path" shape="267.44,892.82 287.63,888.11 318.30,893.45 355.32,900.70 385.60,903.53 415.12,903.72 447.78,908.66 492.02,915.18 497.44,926.89 512.07,929.25 524.40,925.10 539.59,926.31 555.35,929.73 560.64,985.30 546.88,998.44">
        <lane id="-61284122_0" index="0" allow="pedestrian" speed="2.78" length="355.37" shape="278.70,891.84 287.68,889.74 318.01,895.02 355.09,902.29 385.52,905.13 414.99,905.32 447.54,910.24 490.93,916.64 496.35,928.33 512.21,930.89 524.60,926.72 539.36,927.90 553.87,931.05 558.97,984.68 547.98,995.18"/>
    </edge>
    <edge id="-66654719#0" from="853135513" to="806386164" priority="-1" type="highway.footway">
        <lane id="-66654719#0_0" index="0" allow="pedestrian" speed="8.33" length="1.05" shape="341.34,528.30 341.31,527.25"/>
    </edge>
    <edge id="-66654719#1" from="513585702" to="853135513" priority="-1" type="highway.footway" shape="249.78,553.38 271.84,550.32 309.18,549.17 340.35,548.22 339.86,532.42">
        <lane id="-66654719#1_0" index="0" allow="pedestrian" speed="8.33" length="104.16" shape="250.00,554.96 271.97,551.92 309.23,550.77 342.00,549.77 341.63,537.86"/>
    </edge>
    <edge id="-71763552" from="853135516" to="853135507" priority="-1" type="highway.footway">
        <lane id="-71763552_0" index="0" allow="pedestrian" speed="8.33" length="14.81" shape="359.34,530.56 344.57,531.63"/>
    </edge>
    <edge id="-71763553" from="853135507" to="853135513" priority="-1" type="highway.footway">
        <lane id="-71763553_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="344.95,531.76 344.76,531.72"/>
    </edge>
    <edge id="-7782975#0" from="293696357" to="26189946" priority="-1" type="highway.residential" shape="923.98,996.09 978.17,1018.85 1023.57,1035.41 1156.05,1079.29">
        <lane id="-7782975#0_0" index="0" allow="pedestrian" speed="8.33" length="242.46" width="2.00" shape="926.44,1001.68 976.64,1022.76 1022.19,1039.38 1154.73,1083.28"/>
        <lane id="-7782975#0_1" index="1" disallow="pedestrian" speed="8.33" length="242.46" shape="927.44,999.28 977.59,1020.34 1023.04,1036.92 1155.55,1080.81"/>
    </edge>
    <edge id="-7782975#1" from="667901709" to="293696357" priority="-1" type="highway.residential">
        <lane id="-7782975#1_0" index="0" allow="pedestrian" speed="8.33" length="0.33" width="2.00" shape="917.77,998.28 918.08,998.39"/>
        <lane id="-7782975#1_1" index="1" disallow="pedestrian" speed="8.33" length="0.33" shape="918.67,995.84 918.98,995.95"/>
    </edge>
    <edge id="-7782975#2" from="269964106" to="667901709" priority="-1" type="highway.residential" shape="787.33,952.59 796.17,953.16 914.71,992.68">
        <lane id="-7782975#2_0" index="0" allow="pedestrian" speed="8.33" length="119.75" width="2.00" shape="795.89,957.49 909.17,995.26"/>
        <lane id="-7782975#2_1" index="1" disallow="pedestrian" speed="8.33" length="119.75" shape="796.07,954.81 909.99,992.79"/>
    </edge>
    <edge id="-7782975#3" from="26189950" to="269964106" priority="-1" type="highway.residential" shape="754.24,953.73 760.19,952.68 768.89,951.39 777.83,951.73 787.33,952.59">
        <lane id="-7782975#3_0" index="0" allow="pedestrian" speed="8.33" length="21.73" width="2.00" shape="757.38,957.44 760.86,956.83 769.12,955.60 777.56,955.92 778.60,956.02"/>
        <lane id="-7782975#3_1" index="1" disallow="pedestrian" speed="8.33" length="21.73" shape="756.93,954.88 760.45,954.26 768.98,952.99 777.73,953.33 778.84,953.43"/>
    </edge>
    <edge id="-7782975#4" from="53251264" to="26189950" priority="-1" type="highway.residential" shape="648.59,997.37 740.22,958.18 747.06,955.54 754.24,953.73">
        <lane id="-7782975#4_0" index="0" allow="pedestrian" speed="8.33" length="101.41" width="2.00" shape="655.18,999.12 741.80,962.07 748.33,959.55"/>
        <lane id="-7782975#4_1" index="1" disallow="pedestrian" speed="8.33" length="101.41" shape="654.15,996.73 740.82,959.66 747.55,957.07 747.69,957.03"/>
    </edge>
    <edge id="-8013387" from="34677738" to="34677731" priority="-1" type="highway.residential">
        <lane id="-8013387_0" index="0" allow="pedestrian" speed="8.33" length="58.18" width="2.00" shape="390.51,329.45 380.59,386.78"/>
        <lane id="-8013387_1" index="1" disallow="pedestrian" speed="8.33" length="58.18" shape="393.07,329.90 383.15,387.22"/>
    </edge>
    <edge id="-8034799#0" from="1476473564" to="34677652" priority="-1" type="highway.residential">
        <lane id="-8034799#0_0" index="0" allow="pedestrian" speed="8.33" length="16.77" width="2.00" shape="572.21,835.98 577.92,851.75"/>
        <lane id="-8034799#0_1" index="1" disallow="pedestrian" speed="8.33" length="16.77" shape="574.65,835.09 580.36,850.86"/>
    </edge>
    <edge id="-8034799#1" from="1476473559" to="1476473564" priority="-1" type="highway.residential">
        <lane id="-8034799#1_0" index="0" allow="pedestrian" speed="8.33" length="8.76" width="2.00" shape="565.80,818.57 568.85,826.78"/>
        <lane id="-8034799#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.76" shape="568.24,817.67 571.29,825.88"/>
    </edge>
    <edge id="-8034799#2" from="1835408176" to="1476473559" priority="-1" type="highway.residential">
        <lane id="-8034799#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="562.45,809.16 562.51,809.35"/>
        <lane id="-8034799#2_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" shape="564.92,808.37 564.99,808.56"/>
    </edge>
    <edge id="-8034799#3" from="34677659" to="1835408176" priority="-1" type="highway.residential">
        <lane id="-8034799#3_0" index="0" allow="pedestrian" speed="8.33" length="25.78" width="2.00" shape="551.90,775.88 559.69,800.45"/>
        <lane id="-8034799#3_1" index="1" disallow="pedestrian" speed="8.33" length="25.78" shape="554.38,775.10 562.16,799.67"/>
    </edge>
    <edge id="-8034799#4" from="1367507447" to="34677659" priority="-1" type="highway.residential">
        <lane id="-8034799#4_0" index="0" allow="pedestrian" speed="8.33" length="84.87" width="2.00" shape="546.68,682.07 550.03,766.87"/>
        <lane id="-8034799#4_1" index="1" disallow="pedestrian" speed="8.33" length="84.87" shape="549.28,681.97 552.62,766.77"/>
    </edge>
    <edge id="-8034799#5" from="467011002" to="1367507447" priority="-1" type="highway.residential">
        <lane id="-8034799#5_0" index="0" allow="pedestrian" speed="8.33" length="5.87" width="2.00" shape="546.08,666.81 546.31,672.68"/>
        <lane id="-8034799#5_1" index="1" disallow="pedestrian" speed="8.33" length="5.87" shape="548.67,666.71 548.91,672.57"/>
    </edge>
    <edge id="-8034799#6" from="cluster_26153656_34673725" to="467011002" priority="-1" type="highway.residential" shape="549.09,632.18 550.07,661.50">
        <lane id="-8034799#6_0" index="0" allow="pedestrian" speed="8.33" length="25.03" width="2.00" shape="544.89,632.32 545.73,657.34"/>
        <lane id="-8034799#6_1" index="1" disallow="pedestrian" speed="8.33" length="25.03" shape="547.49,632.23 548.33,657.25"/>
    </edge>
    <edge id="103268088#0" from="1192507866" to="1356135515" priority="-1" type="highway.service">
        <lane id="103268088#0_0" index="0" allow="delivery" speed="5.56" length="41.71" shape="523.15,788.19 517.12,829.46"/>
    </edge>
    <edge id="103268088#1" from="1356135515" to="260700546" priority="-1" type="highway.service">
        <lane id="103268088#1_0" index="0" allow="delivery" speed="5.56" length="4.35" shape="515.76,838.76 515.13,843.07"/>
    </edge>
    <edge id="108892340#0" from="53251264" to="564631546" priority="-1" type="highway.tertiary">
        <lane id="108892340#0_0" index="0" allow="pedestrian" speed="13.89" length="25.67" width="2.00" shape="650.55,990.84 641.20,966.93"/>
        <lane id="108892340#0_1" index="1" disallow="pedestrian" speed="13.89" length="25.67" shape="648.13,991.79 638.78,967.88"/>
    </edge>
    <edge id="108892340#1" from="564631546" to="26155586" priority="-1" type="highway.tertiary" shape="635.56,964.03 621.82,929.64 619.35,917.75">
        <lane id="108892340#1_0" index="0" allow="pedestrian" speed="13.89" length="40.58" width="2.00" shape="637.75,958.20 625.86,928.42 624.17,920.30"/>
        <lane id="108892340#1_1" index="1" disallow="pedestrian" speed="13.89" length="40.58" shape="635.34,959.16 623.36,929.18 621.62,920.83"/>
    </edge>
    <edge id="121068757" from="1356130757" to="1356130762" priority="-1" type="highway.footway" shape="547.48,567.02 536.29,567.53 529.40,567.93">
        <lane id="121068757_0" index="0" allow="pedestrian" speed="8.33" length="11.35" shape="540.64,565.73 536.21,565.93 529.31,566.33"/>
    </edge>
    <edge id="121068763" from="1356130767" to="1356130769" priority="-1" type="highway.service">
        <lane id="121068763_0" index="0" allow="delivery" speed="5.56" length="34.16" shape="650.75,563.76 683.36,573.97"/>
    </edge>
    <edge id="121068764" from="1356130728" to="1356130749" priority="-1" type="highway.service" shape="588.42,622.10 589.16,590.01 592.00,585.50 592.31,579.49">
        <lane id="121068764_0" index="0" allow="delivery" speed="5.56" length="38.70" shape="590.13,617.44 590.75,590.49 593.58,586.00 593.91,579.57"/>
    </edge>
    <edge id="121068765" from="1356130740" to="1356130726" priority="-1" type="highway.footway" shape="663.60,490.45 659.51,490.01 653.35,489.29">
        <lane id="121068765_0" index="0" allow="pedestrian" speed="8.33" length="4.96" shape="658.46,488.28 653.54,487.70"/>
    </edge>
    <edge id="121069898#0" from="1356135515" to="1356135516" priority="-1" type="highway.service">
        <lane id="121069898#0_0" index="0" allow="delivery" speed="5.56" length="15.74" shape="513.58,832.09 497.99,829.88"/>
    </edge>
    <edge id="121069898#1" from="1356135516" to="1356135510" priority="-1" type="highway.service" shape="493.30,830.83 476.65,828.48 483.92,787.73">
        <lane id="121069898#1_0" index="0" allow="delivery" speed="5.56" length="49.99" shape="488.67,828.56 478.52,827.13 485.50,788.01"/>
    </edge>
    <edge id="121069900" from="1356135514" to="1356135516" priority="-1" type="highway.footway" shape="490.38,845.88 491.66,838.88 493.30,830.83">
        <lane id="121069900_0" index="0" allow="pedestrian" speed="8.33" length="3.63" shape="493.17,839.51 493.23,839.18 493.89,835.95"/>
    </edge>
    <edge id="122351619" from="1367507447" to="1367507446" priority="-1" type="highway.service">
        <lane id="122351619_0" index="0" allow="delivery" speed="5.56" length="30.93" shape="557.45,678.54 588.36,677.37"/>
    </edge>
    <edge id="129013950" from="1424270251" to="1424270250" priority="-1" type="highway.footway">
        <lane id="129013950_0" index="0" allow="pedestrian" speed="8.33" length="56.54" shape="733.33,915.57 787.41,932.08"/>
    </edge>
    <edge id="129014453" from="1424274807" to="1424274808" priority="-1" type="highway.service" shape="843.94,782.71 882.24,795.98 890.87,768.77">
        <lane id="129014453_0" index="0" allow="delivery" speed="5.56" length="65.60" shape="849.81,786.44 883.27,798.03 892.40,769.25"/>
    </edge>
    <edge id="134220300" from="1476473559" to="1476473561" priority="-1" type="highway.service">
        <lane id="134220300_0" index="0" allow="delivery" speed="5.56" length="23.44" shape="575.64,812.34 599.07,813.11"/>
    </edge>
    <edge id="134220302" from="1476473564" to="1476473555" priority="-1" type="highway.service">
        <lane id="134220302_0" index="0" allow="delivery" speed="5.56" length="16.18" shape="582.07,829.80 598.25,830.15"/>
    </edge>
    <edge id="136492644" from="1497216952" to="1497216949" priority="-1" type="highway.service" shape="1010.00,485.23 989.84,472.98 1001.08,451.59 1017.74,461.14">
        <lane id="136492644_0" index="0" allow="delivery" speed="5.56" length="60.63" shape="1010.83,483.86 991.96,472.39 1001.72,453.80 1016.94,462.53"/>
    </edge>
    <edge id="159243113" from="34814866" to="63357043" priority="-1" type="highway.residential" shape="979.73,400.06 1002.99,329.05 1034.20,264.19 1061.04,197.70 1086.65,129.82 1137.58,0.00">
        <lane id="159243113_0" index="0" allow="pedestrian" speed="8.33" length="421.62" width="2.00" shape="986.40,393.18 1006.89,330.62 1038.04,265.89 1064.95,199.23 1090.57,131.33 1141.49,1.53"/>
        <lane id="159243113_1" index="1" disallow="pedestrian" speed="8.33" length="421.62" shape="983.93,392.37 1004.48,329.65 1035.66,264.84 1062.53,198.28 1088.14,130.39 1139.07,0.58"/>
    </edge>
    <edge id="165574143" from="1771199559" to="34814866" priority="-1" type="highway.residential" shape="938.32,471.05 973.52,412.66 979.73,400.06">
        <lane id="165574143_0" index="0" allow="pedestrian" speed="8.33" length="66.77" width="2.00" shape="946.04,466.38 977.21,414.68 980.08,408.84"/>
        <lane id="165574143_1" index="1" disallow="pedestrian" speed="8.33" length="66.77" shape="943.81,465.04 974.93,413.43 977.75,407.70"/>
    </edge>
    <edge id="166445405" from="1778997184" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="696.45,583.37 679.32,633.54">
        <lane id="166445405_0" index="0" allow="pedestrian" speed="13.89" length="47.29" width="2.00" shape="693.38,582.48 678.12,627.17"/>
        <lane id="166445405_1" index="1" disallow="pedestrian" speed="13.89" length="47.29" shape="695.84,583.32 680.56,628.06"/>
        <lane id="166445405_2" index="2" disallow="pedestrian" speed="13.89" length="47.29" shape="698.87,584.35 683.56,629.17"/>
    </edge>
    <edge id="166445406" from="28142772" to="1778997184" priority="-1" type="highway.primary" spreadType="center" shape="712.09,535.14 696.45,583.38">
        <lane id="166445406_0" index="0" allow="pedestrian" speed="13.89" length="43.78" width="2.00" shape="706.95,540.61 693.45,582.25"/>
        <lane id="166445406_1" index="1" disallow="pedestrian" speed="13.89" length="43.78" shape="709.43,541.41 695.92,583.05"/>
        <lane id="166445406_2" index="2" disallow="pedestrian" speed="13.89" length="43.78" shape="712.47,542.39 698.97,584.04"/>
    </edge>
    <edge id="166445407" from="1778997188" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.secondary" spreadType="center" shape="753.24,673.78 714.25,660.44 674.59,646.62">
        <lane id="166445407_0" index="0" allow="pedestrian" speed="13.89" length="74.95" width="2.00" shape="754.16,670.72 715.29,657.42 683.40,646.30"/>
        <lane id="166445407_1" index="1" disallow="pedestrian" speed="13.89" length="74.95" shape="753.32,673.18 714.44,659.88 682.47,648.73"/>
        <lane id="166445407_2" index="2" disallow="pedestrian" speed="13.89" length="74.95" shape="752.28,676.20 713.40,662.90 681.33,651.72"/>
    </edge>
    <edge id="166445412" from="1356130728" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.primary" spreadType="center" shape="588.35,623.10 609.38,624.59 628.04,627.32 667.45,631.85">
        <lane id="166445412_0" index="0" allow="pedestrian" speed="13.89" length="66.38" width="2.00" shape="592.66,626.61 609.04,627.78 627.63,630.50 658.32,634.02"/>
        <lane id="166445412_1" index="1" disallow="pedestrian" speed="13.89" length="66.38" shape="592.84,624.02 609.32,625.19 627.96,627.92 658.76,631.46"/>
        <lane id="166445412_2" index="2" disallow="pedestrian" speed="13.89" length="66.38" shape="593.07,620.83 609.66,622.01 628.38,624.74 659.30,628.30"/>
    </edge>
    <edge id="177688392" from="260700116" to="979119480" priority="-1" type="highway.footway" shape="637.38,371.69 632.59,367.86 634.36,360.44">
        <lane id="177688392_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="636.02,360.38 636.06,360.19"/>
    </edge>
    <edge id="177688397" from="1881108785" to="260700116" priority="-1" type="highway.footway" shape="671.96,341.67 660.36,344.53 653.34,347.66 648.89,348.19 646.16,349.52 644.61,353.32 643.97,357.69 643.30,363.34 642.84,367.89 641.87,370.80 637.38,371.69">
        <lane id="177688397_0" index="0" allow="pedestrian" speed="8.33" length="50.22" shape="671.58,340.12 659.84,343.01 652.91,346.10 648.43,346.63 644.91,348.35 643.06,352.90 642.38,357.48 641.71,363.16 641.27,367.55 640.65,369.41 640.17,369.50"/>
    </edge>
    <edge id="179093197" from="363611097" to="1894312954" priority="-1" type="highway.footway" shape="316.13,515.82 319.89,513.25 360.79,511.65">
        <lane id="179093197_0" index="0" allow="pedestrian" speed="8.33" length="38.89" shape="317.03,517.14 320.41,514.83 355.18,513.47"/>
    </edge>
    <edge id="206498903" from="cluster_26153648_34043448" to="26155586" priority="-1" type="highway.tertiary" spreadType="center" shape="622.84,864.98 622.05,879.68 621.53,918.05">
        <lane id="206498903_0" index="0" allow="pedestrian" speed="13.89" length="43.24" width="2.00" shape="619.29,871.35 618.85,879.57 618.37,914.68"/>
        <lane id="206498903_1" index="1" disallow="pedestrian" speed="13.89" length="43.24" shape="621.89,871.48 621.45,879.66 620.97,914.71"/>
        <lane id="206498903_2" index="2" disallow="pedestrian" speed="13.89" length="43.24" shape="625.09,871.65 624.65,879.76 624.17,914.75"/>
    </edge>
    <edge id="206498911#0" from="34677652" to="247378385" priority="-1" type="highway.residential">
        <lane id="206498911#0_0" index="0" allow="pedestrian" speed="8.33" length="5.59" width="2.00" shape="575.55,854.72 570.01,854.04"/>
        <lane id="206498911#0_1" index="1" disallow="pedestrian" speed="8.33" length="5.59" shape="575.24,857.30 569.69,856.63"/>
    </edge>
    <edge id="206498911#1" from="247378385" to="260700546" priority="-1" type="highway.residential">
        <lane id="206498911#1_0" index="0" allow="pedestrian" speed="8.33" length="35.29" width="2.00" shape="555.83,852.10 520.97,846.56"/>
        <lane id="206498911#1_1" index="1" disallow="pedestrian" speed="8.33" length="35.29" shape="555.42,854.67 520.57,849.13"/>
    </edge>
    <edge id="206498911#2" from="260700546" to="1356135514" priority="-1" type="highway.residential">
        <lane id="206498911#2_0" index="0" allow="pedestrian" speed="8.33" length="16.10" width="2.00" shape="511.69,845.07 495.80,842.50"/>
        <lane id="206498911#2_1" index="1" disallow="pedestrian" speed="8.33" length="16.10" shape="511.28,847.64 495.38,845.07"/>
    </edge>
    <edge id="206498911#3" from="1356135514" to="26153898" priority="-1" type="highway.residential" shape="490.38,845.88 173.56,794.71 170.34,794.19">
        <lane id="206498911#3_0" index="0" allow="pedestrian" speed="8.33" length="319.59" width="2.00" shape="486.52,841.00 174.23,790.56 171.01,790.04"/>
        <lane id="206498911#3_1" index="1" disallow="pedestrian" speed="8.33" length="319.59" shape="486.10,843.57 173.82,793.13 170.60,792.61"/>
    </edge>
    <edge id="22959383" from="1757034233" to="247378385" priority="-1" type="highway.unclassified" shape="575.24,1048.19 565.62,1030.67 567.35,990.31 567.39,929.99 561.16,857.20">
        <lane id="22959383_0" index="0" allow="pedestrian" speed="22.22" length="184.11" width="2.00" shape="578.92,1046.17 569.87,1029.68 571.55,990.40 571.59,929.81 566.06,865.21"/>
        <lane id="22959383_1" index="1" disallow="pedestrian" speed="22.22" length="184.11" shape="576.64,1047.42 567.24,1030.29 568.95,990.34 568.99,929.92 563.47,865.43"/>
    </edge>
    <edge id="23204862" from="cluster_104171179_28142770_28298581_28298587" to="cluster_26153648_34043448" priority="-1" type="highway.tertiary" spreadType="center" shape="673.34,647.18 661.79,675.10 650.94,705.28 640.54,738.35 633.90,764.63 628.78,792.86 625.81,816.23 622.84,864.97">
        <lane id="23204862_0" index="0" allow="pedestrian" speed="13.89" length="211.74" width="2.00" shape="668.29,651.01 658.80,673.95 647.91,704.26 637.46,737.47 630.77,763.95 625.62,792.37 622.63,815.93 620.13,856.90"/>
        <lane id="23204862_1" index="1" disallow="pedestrian" speed="13.89" length="211.74" shape="670.69,652.02 661.23,674.88 650.37,705.09 639.96,738.18 633.32,764.50 628.19,792.77 625.22,816.17 622.73,856.91"/>
        <lane id="23204862_2" index="2" disallow="pedestrian" speed="13.89" length="211.74" shape="673.64,653.25 664.21,676.04 653.41,706.11 643.04,739.06 636.44,765.18 631.35,793.25 628.40,816.47 625.94,856.92"/>
    </edge>
    <edge id="23207363#0" from="cluster_104171179_28142770_28298581_28298587" to="cluster_269964112_269964114" priority="-1" type="highway.secondary" spreadType="center" shape="679.91,634.79 795.56,678.74 869.15,708.27">
        <lane id="23207363#0_0" index="0" allow="pedestrian" speed="13.89" length="188.86" width="2.00" shape="685.64,640.40 794.39,681.72 861.64,708.71"/>
        <lane id="23207363#0_1" index="1" disallow="pedestrian" speed="13.89" length="188.86" shape="686.57,637.97 795.34,679.30 862.62,706.30"/>
        <lane id="23207363#0_2" index="2" disallow="pedestrian" speed="13.89" length="188.86" shape="687.71,634.97 796.50,676.32 863.82,703.33"/>
    </edge>
    <edge id="23207363#1" from="cluster_269964112_269964114" to="293667015" priority="-1" type="highway.secondary" spreadType="center" shape="869.13,708.26 907.38,724.62 946.90,742.49">
        <lane id="23207363#1_0" index="0" allow="pedestrian" speed="13.89" length="73.57" width="2.00" shape="875.23,714.35 906.09,727.54 942.50,744.01"/>
        <lane id="23207363#1_1" index="1" disallow="pedestrian" speed="13.89" length="73.57" shape="876.26,711.96 907.14,725.16 943.57,741.64"/>
        <lane id="23207363#1_2" index="2" disallow="pedestrian" speed="13.89" length="73.57" shape="877.52,709.02 908.42,722.24 944.89,738.73"/>
    </edge>
    <edge id="23207363#2" from="293667015" to="377939393" priority="-1" type="highway.secondary" spreadType="center" shape="946.92,742.50 996.66,763.31 1047.12,781.89 1059.56,786.24">
        <lane id="23207363#2_0" index="0" allow="pedestrian" speed="13.89" length="117.97" width="2.00" shape="948.38,746.58 995.49,766.29 1046.04,784.90 1058.50,789.26"/>
        <lane id="23207363#2_1" index="1" disallow="pedestrian" speed="13.89" length="117.97" shape="949.39,744.18 996.44,763.87 1046.92,782.46 1059.36,786.81"/>
        <lane id="23207363#2_2" index="2" disallow="pedestrian" speed="13.89" length="117.97" shape="950.62,741.23 997.62,760.89 1048.00,779.44 1060.42,783.79"/>
    </edge>
    <edge id="23209601#0" from="1797730557" to="34673586" priority="-1" type="highway.primary" spreadType="center" shape="66.79,613.94 124.41,619.15 154.44,621.80 186.42,624.41">
        <lane id="23209601#0_0" index="0" allow="pedestrian" speed="13.89" length="119.94" width="2.00" shape="66.50,617.12 124.12,622.33 154.16,624.98 186.01,627.58"/>
        <lane id="23209601#0_1" index="1" disallow="pedestrian" speed="13.89" length="119.94" shape="66.74,614.53 124.36,619.74 154.38,622.39 186.22,624.99"/>
        <lane id="23209601#0_2" index="2" disallow="pedestrian" speed="13.89" length="119.94" shape="67.02,611.35 124.64,616.56 154.66,619.21 186.48,621.80"/>
    </edge>
    <edge id="23209601#1" from="34673586" to="289047459" priority="-1" type="highway.primary" spreadType="center" shape="186.41,624.41 206.30,626.18 226.10,628.05 230.87,628.21 257.39,629.97 283.03,630.49">
        <lane id="23209601#1_0" index="0" allow="pedestrian" speed="13.89" length="92.02" width="2.00" shape="186.28,627.61 206.01,629.36 225.89,631.24 230.71,631.41 257.25,633.17 278.26,633.59"/>
        <lane id="23209601#1_1" index="1" disallow="pedestrian" speed="13.89" length="92.02" shape="186.51,625.02 206.24,626.77 226.06,628.65 230.84,628.81 257.36,630.57 278.31,630.99"/>
        <lane id="23209601#1_2" index="2" disallow="pedestrian" speed="13.89" length="92.02" shape="186.79,621.83 206.54,623.59 226.26,625.45 231.00,625.61 257.50,627.37 278.37,627.79"/>
    </edge>
    <edge id="23209601#2" from="289047459" to="cluster_26153656_34673725" priority="-1" type="highway.primary" spreadType="center" shape="283.07,630.49 415.37,627.76 482.66,625.52 548.84,622.17">
        <lane id="23209601#2_0" index="0" allow="pedestrian" speed="13.89" length="253.97" width="2.00" shape="287.96,633.59 415.45,630.96 482.80,628.72 541.71,625.73"/>
        <lane id="23209601#2_1" index="1" disallow="pedestrian" speed="13.89" length="253.97" shape="287.90,630.99 415.38,628.36 482.69,626.12 541.73,623.13"/>
        <lane id="23209601#2_2" index="2" disallow="pedestrian" speed="13.89" length="253.97" shape="287.84,627.79 415.30,625.16 482.55,622.92 541.76,619.92"/>
    </edge>
    <edge id="23209601#3" from="cluster_26153656_34673725" to="1356130728" priority="-1" type="highway.primary" spreadType="center" shape="548.77,622.17 588.40,623.10">
        <lane id="23209601#3_0" index="0" allow="pedestrian" speed="13.89" length="27.45" width="2.00" shape="556.18,625.54 583.62,626.19"/>
        <lane id="23209601#3_1" index="1" disallow="pedestrian" speed="13.89" length="27.45" shape="556.24,622.95 583.68,623.59"/>
        <lane id="23209601#3_2" index="2" disallow="pedestrian" speed="13.89" length="27.45" shape="556.32,619.75 583.76,620.39"/>
    </edge>
    <edge id="23335805#0" from="48999821" to="765703076" priority="-1" type="railway.rail" spreadType="center" shape="1467.14,2141.25 1470.42,2132.33 1472.62,2125.24 1474.47,2118.98 1476.16,2111.96 1480.62,2093.36 1486.72,2062.98 1489.17,2052.40 1491.00,2045.38 1502.46,2002.80 1506.33,1986.06 1509.87,1969.32 1516.07,1935.61 1521.80,1899.39 1524.51,1880.70 1526.75,1862.07 1527.27,1855.18 1527.58,1847.83 1527.53,1836.81 1527.34,1831.72 1526.92,1827.13 1524.91,1805.22 1521.92,1785.33 1519.31,1771.64 1518.10,1766.33 1515.09,1755.57 1511.22,1743.38 1506.69,1730.68 1500.52,1716.03 1493.38,1701.92 1485.91,1688.52 1477.68,1675.29 1471.82,1666.78 1456.08,1646.54 1449.83,1638.96 1439.03,1627.72 1429.58,1618.59 1420.35,1610.80 1409.94,1602.70 1398.22,1594.22 1388.46,1587.79 1376.14,1580.35 1367.27,1575.25 1355.66,1569.39 1343.65,1563.98 1330.26,1558.70 1316.59,1554.09 1303.71,1550.40 1288.23,1546.85 1275.73,1544.43 1262.54,1542.55 1240.17,1540.45 1231.34,1539.72 1226.29,1539.31 1223.33,1538.95 1101.60,1527.85 1079.81,1525.96 1058.13,1524.78 1042.00,1524.59 1002.05,1525.28 975.42,1525.64 956.79,1525.25 945.03,1524.49 933.15,1523.23 923.62,1521.69 908.56,1518.88 895.62,1515.98 883.80,1512.76 872.52,1509.06 859.02,1504.01 848.19,1499.24 837.20,1493.89 822.03,1485.80 808.31,1477.25 802.10,1472.91 795.67,1468.36 786.92,1461.92 780.07,1456.54 769.55,1447.39 760.52,1438.09 753.45,1430.14 746.76,1421.77 740.59,1413.03 731.91,1399.58">
        <lane id="23335805#0_0" index="0" allow="rail_electric" speed="83.33" length="1316.32" shape="1467.14,2141.25 1470.42,2132.33 1472.62,2125.24 1474.47,2118.98 1476.16,2111.96 1480.62,2093.36 1486.72,2062.98 1489.17,2052.40 1491.00,2045.38 1502.46,2002.80 1506.33,1986.06 1509.87,1969.32 1516.07,1935.61 1521.80,1899.39 1524.51,1880.70 1526.75,1862.07 1527.27,1855.18 1527.58,1847.83 1527.53,1836.81 1527.34,1831.72 1526.92,1827.13 1524.91,1805.22 1521.92,1785.33 1519.31,1771.64 1518.10,1766.33 1515.09,1755.57 1511.22,1743.38 1506.69,1730.68 1500.52,1716.03 1493.38,1701.92 1485.91,1688.52 1477.68,1675.29 1471.82,1666.78 1456.08,1646.54 1449.83,1638.96 1439.03,1627.72 1429.58,1618.59 1420.35,1610.80 1409.94,1602.70 1398.22,1594.22 1388.46,1587.79 1376.14,1580.35 1367.27,1575.25 1355.66,1569.39 1343.65,1563.98 1330.26,1558.70 1316.59,1554.09 1303.71,1550.40 1288.23,1546.85 1275.73,1544.43 1262.54,1542.55 1240.17,1540.45 1231.34,1539.72 1226.29,1539.31 1223.33,1538.95 1101.60,1527.85 1079.81,1525.96 1058.13,1524.78 1042.00,1524.59 1002.05,1525.28 975.42,1525.64 956.79,1525.25 945.03,1524.49 933.15,1523.23 923.62,1521.69 908.56,1518.88 895.62,1515.98 883.80,1512.76 872.52,1509.06 859.02,1504.01 848.19,1499.24 837.20,1493.89 822.03,1485.80 808.31,1477.25 802.10,1472.91 795.67,1468.36 786.92,1461.92 780.07,1456.54 769.55,1447.39 760.52,1438.09 753.45,1430.14 746.76,1421.77 740.59,1413.03 732.72,1400.83"/>
    </edge>
    <edge id="23335805#1" from="765703076" to="48999923" priority="-1" type="railway.rail" spreadType="center" shape="731.91,1399.58 724.99,1388.94 717.38,1378.54 708.87,1367.80 701.04,1356.93 693.78,1345.74 689.94,1339.15 686.35,1332.44 679.81,1319.33 673.41,1305.58 649.09,1252.71 606.22,1160.80 584.41,1113.84 573.56,1090.72 567.44,1079.78 561.07,1069.24 550.15,1054.37 544.58,1047.27 538.76,1040.54 530.50,1032.13 522.29,1024.10 507.81,1011.82 498.43,1004.78 488.75,998.19 474.70,989.74 461.45,982.95 447.96,977.25 424.90,968.32 412.27,963.92 386.72,955.40">
        <lane id="23335805#1_0" index="0" allow="rail_electric" speed="83.33" length="582.83" shape="731.07,1398.29 724.99,1388.94 717.38,1378.54 708.87,1367.80 701.04,1356.93 693.78,1345.74 689.94,1339.15 686.35,1332.44 679.81,1319.33 673.41,1305.58 649.09,1252.71 606.22,1160.80 584.41,1113.84 573.56,1090.72 567.44,1079.78 561.07,1069.24 550.15,1054.37 544.58,1047.27 538.76,1040.54 530.50,1032.13 522.29,1024.10 507.81,1011.82 498.43,1004.78 488.75,998.19 474.70,989.74 461.45,982.95 447.96,977.25 424.90,968.32 412.27,963.92 388.16,955.88"/>
    </edge>
    <edge id="23335805#2" from="48999923" to="1881838954" priority="-1" type="railway.rail" spreadType="center" shape="386.72,955.40 368.41,949.01 354.46,945.03 345.87,942.99 336.60,941.15 327.62,939.24 318.29,937.73 305.94,936.18">
        <lane id="23335805#2_0" index="0" allow="rail_electric" speed="83.33" length="81.66" shape="385.34,954.92 368.41,949.01 354.46,945.03 345.87,942.99 336.60,941.15 327.62,939.24 318.29,937.73 306.08,936.20"/>
    </edge>
    <edge id="23335805#3" from="1881838954" to="1881881963" priority="-1" type="railway.rail" spreadType="center" shape="305.94,936.18 294.02,934.93 283.03,933.76 159.94,919.25 158.77,919.12 157.58,919.01 23.09,906.23 16.05,905.57">
        <lane id="23335805#3_0" index="0" allow="rail_electric" speed="83.33" length="291.38" shape="305.80,936.17 294.02,934.93 283.03,933.76 159.94,919.25 158.77,919.12 157.58,919.01 23.09,906.23 16.05,905.57"/>
    </edge>
    <edge id="24038475#0" from="34677711" to="260700116" priority="-1" type="highway.footway" shape="532.52,343.17 542.04,347.09 563.39,345.47 565.93,346.79 581.59,354.78 587.12,356.45 637.38,371.69">
        <lane id="24038475#0_0" index="0" allow="pedestrian" speed="8.33" length="91.07" shape="540.30,348.10 541.78,348.71 563.06,347.10 565.20,348.21 580.99,356.27 586.66,357.98 626.91,370.19"/>
    </edge>
    <edge id="24038475#1" from="260700116" to="277310879" priority="-1" type="highway.footway">
        <lane id="24038475#1_0" index="0" allow="pedestrian" speed="8.33" length="5.78" shape="634.45,375.72 632.73,381.24"/>
    </edge>
    <edge id="24038475#2" from="277310879" to="278878848" priority="-1" type="highway.footway">
        <lane id="24038475#2_0" index="0" allow="pedestrian" speed="8.33" length="27.95" shape="629.94,390.23 621.64,416.92"/>
    </edge>
    <edge id="24038534#0" from="34677659" to="260700545" priority="-1" type="highway.service">
        <lane id="24038534#0_0" index="0" allow="delivery" speed="5.56" length="19.37" shape="547.26,770.90 529.38,778.33"/>
    </edge>
    <edge id="24038534#1" from="260700545" to="271359580" priority="-1" type="highway.service" shape="527.28,780.93 482.51,768.66 482.24,729.37 467.62,728.47 467.55,703.92 440.06,701.59 423.47,683.13 421.04,634.48">
        <lane id="24038534#1_0" index="0" allow="delivery" speed="5.56" length="214.40" shape="522.96,778.09 484.10,767.44 483.83,727.86 469.22,726.97 469.15,702.45 440.83,700.05 425.04,682.48 422.88,639.19"/>
    </edge>
    <edge id="24396404" from="264778809" to="264778811" priority="-1" type="highway.service" shape="542.63,471.45 588.61,472.85 585.79,519.86">
        <lane id="24396404_0" index="0" allow="delivery" speed="5.56" length="77.66" shape="549.62,473.26 586.91,474.40 584.50,514.68"/>
    </edge>
    <edge id="25068137" from="269964108" to="269964106" priority="-1" type="highway.residential" shape="741.94,1086.85 755.69,1050.44 767.81,1011.46 783.77,964.37 787.33,952.59">
        <lane id="25068137_0" index="0" allow="pedestrian" speed="8.33" length="133.58" width="2.00" shape="745.87,1088.33 759.66,1051.81 771.80,1012.76 787.77,965.65 788.93,961.83"/>
        <lane id="25068137_1" index="1" disallow="pedestrian" speed="8.33" length="133.58" shape="743.44,1087.42 757.20,1050.96 769.33,1011.95 785.29,964.86 786.44,961.08"/>
    </edge>
    <edge id="25068700" from="247378375" to="445100348" priority="-1" type="highway.unclassified" shape="550.29,1085.68 550.29,1080.00 543.89,1067.37 521.34,1047.86 512.32,1041.88 492.03,1029.94 465.32,1014.37 418.09,988.27 400.93,980.23 392.67,976.95 382.68,974.47 371.60,971.83 356.14,970.13 309.39,967.52 308.81,969.86">
        <lane id="25068700_0" index="0" allow="pedestrian" speed="8.33" length="292.45" width="2.00" shape="554.49,1085.68 554.49,1079.00 547.26,1064.73 523.88,1044.51 514.55,1038.32 494.15,1026.32 467.39,1010.72 420.00,984.53 402.60,976.37 393.96,972.94 383.67,970.39 372.32,967.68 356.49,965.94 306.15,963.13 304.73,968.85"/>
        <lane id="25068700_1" index="1" disallow="pedestrian" speed="8.33" length="292.45" shape="551.89,1085.68 551.89,1079.62 545.17,1066.37 522.31,1046.58 513.17,1040.52 492.84,1028.56 466.11,1012.98 418.82,986.84 401.57,978.76 393.16,975.42 383.06,972.92 371.87,970.25 356.27,968.53 308.16,965.85 307.26,969.48"/>
    </edge>
    <edge id="25363135#0" from="35651461" to="276419026" priority="-1" type="highway.residential">
        <lane id="25363135#0_0" index="0" allow="pedestrian" speed="8.33" length="7.62" width="2.00" shape="540.82,506.89 541.33,514.49"/>
        <lane id="25363135#0_1" index="1" disallow="pedestrian" speed="8.33" length="7.62" shape="543.42,506.71 543.92,514.32"/>
    </edge>
    <edge id="25363135#1" from="276419026" to="1356130757" priority="-1" type="highway.residential">
        <lane id="25363135#1_0" index="0" allow="pedestrian" speed="8.33" length="39.83" width="2.00" shape="541.76,522.71 543.12,562.53"/>
        <lane id="25363135#1_1" index="1" disallow="pedestrian" speed="8.33" length="39.83" shape="544.36,522.63 545.72,562.44"/>
    </edge>
    <edge id="25363135#2" from="1356130757" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="547.48,567.02 548.79,621.17">
        <lane id="25363135#2_0" index="0" allow="pedestrian" speed="8.33" length="49.35" width="2.00" shape="543.40,571.93 544.59,621.27"/>
        <lane id="25363135#2_1" index="1" disallow="pedestrian" speed="8.33" length="49.35" shape="546.00,571.87 547.19,621.21"/>
    </edge>
    <edge id="25363167" from="cluster_270703615_622360014" to="467106195" priority="-1" type="highway.footway" shape="382.26,461.50 415.49,461.38 430.82,461.27">
        <lane id="25363167_0" index="0" allow="pedestrian" speed="8.33" length="39.04" shape="387.20,463.08 415.50,462.98 426.24,462.90"/>
    </edge>
    <edge id="25446022" from="277310879" to="277310886" priority="-1" type="highway.footway">
        <lane id="25446022_0" index="0" allow="pedestrian" speed="8.33" length="68.20" shape="636.93,389.23 700.98,412.66"/>
    </edge>
    <edge id="25485133#0" from="277697623" to="277697625" priority="-1" type="highway.service" shape="352.25,452.22 347.85,450.38 343.53,450.48 339.00,452.73">
        <lane id="25485133#0_0" index="0" allow="delivery" speed="5.56" length="8.68" shape="349.67,449.41 348.15,448.77 343.14,448.89 341.34,449.78"/>
    </edge>
    <edge id="25485133#1" from="277697625" to="277697630" priority="-1" type="highway.service" shape="339.00,452.73 335.87,457.07 335.16,461.82 337.05,467.17 341.07,470.64 346.86,471.77 352.29,469.77 355.65,465.81">
        <lane id="25485133#1_0" index="0" allow="delivery" speed="5.56" length="33.18" shape="334.93,455.64 334.35,456.45 333.52,461.98 335.68,468.10 340.35,472.13 346.99,473.43 353.24,471.13 353.56,470.74"/>
    </edge>
    <edge id="25485133#2" from="277697630" to="277697623" priority="-1" type="highway.service" shape="355.65,465.81 356.75,460.26 355.27,455.51 352.25,452.22">
        <lane id="25485133#2_0" index="0" allow="delivery" speed="5.56" length="8.71" shape="357.83,463.06 358.40,460.17 356.68,454.68"/>
    </edge>
    <edge id="25952467" from="1835408176" to="296924344" priority="-1" type="highway.footway" shape="564.69,802.34 590.81,801.77 604.45,783.79 624.56,763.06">
        <lane id="25952467_0" index="0" allow="pedestrian" speed="8.33" length="58.85" shape="572.58,803.77 591.62,803.35 605.67,784.83 617.20,772.94"/>
    </edge>
    <edge id="26384237#0" from="289047459" to="289047549" priority="-1" type="highway.service">
        <lane id="26384237#0_0" index="0" allow="delivery" speed="5.56" length="24.06" shape="284.73,624.70 285.14,600.64"/>
    </edge>
    <edge id="26384237#1" from="289047549" to="806390749" priority="-1" type="highway.service" shape="283.62,596.00 282.86,561.87 309.28,561.39 329.21,561.03 330.35,595.44 302.24,595.78">
        <lane id="26384237#1_0" index="0" allow="delivery" speed="5.56" length="128.74" shape="285.12,591.30 284.50,563.44 309.31,562.99 327.66,562.66 328.70,593.86 302.22,594.18"/>
    </edge>
    <edge id="26384237#2" from="806390749" to="289047549" priority="-1" type="highway.service">
        <lane id="26384237#2_0" index="0" allow="delivery" speed="5.56" length="13.95" shape="302.22,594.18 288.27,594.34"/>
    </edge>
    <edge id="26384275#0" from="289047648" to="1894312954" priority="-1" type="highway.service">
        <lane id="26384275#0_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="358.48,509.62 358.54,509.81"/>
    </edge>
    <edge id="26384275#1" from="1894312954" to="853135516" priority="-1" type="highway.service" shape="360.79,511.65 364.11,526.39 364.29,531.80">
        <lane id="26384275#1_0" index="0" allow="delivery" speed="5.56" length="11.48" shape="360.14,516.06 362.52,526.59 362.54,527.28"/>
    </edge>
    <edge id="26384275#2" from="853135516" to="289047670" priority="-1" type="highway.service" shape="364.29,531.80 364.99,556.97 365.22,564.88">
        <lane id="26384275#2_0" index="0" allow="delivery" speed="5.56" length="28.25" shape="362.83,536.69 363.39,557.01 363.62,564.93"/>
    </edge>
    <edge id="26384298" from="260700545" to="1192507866" priority="-1" type="highway.service">
        <lane id="26384298_0" index="0" allow="delivery" speed="5.56" length="2.39" shape="524.15,785.05 523.37,787.31"/>
    </edge>
    <edge id="26562389#0" from="26189950" to="440765481" priority="-1" type="highway.service">
        <lane id="26562389#0_0" index="0" allow="delivery" speed="5.56" length="11.12" shape="750.42,945.99 743.73,937.10"/>
    </edge>
    <edge id="26562389#1" from="440765481" to="1424270251" priority="-1" type="highway.service">
        <lane id="26562389#1_0" index="0" allow="delivery" speed="5.56" length="12.66" shape="738.08,929.27 730.95,918.81"/>
    </edge>
    <edge id="26562389#2" from="1424270251" to="291185195" priority="-1" type="highway.service">
        <lane id="26562389#2_0" index="0" allow="delivery" speed="5.56" length="4.07" shape="723.70,907.74 721.71,904.19"/>
    </edge>
    <edge id="26562389#3" from="291185195" to="291185192" priority="-1" type="highway.service" shape="718.90,902.47 705.04,875.78 704.92,870.15 715.20,840.44">
        <lane id="26562389#3_0" index="0" allow="delivery" speed="5.56" length="51.87" shape="716.04,893.49 706.63,875.37 706.53,870.40 715.19,845.38"/>
    </edge>
    <edge id="26562389#4" from="291185192" to="291185409" priority="-1" type="highway.service" shape="715.20,840.44 717.21,832.89 714.46,795.70 724.64,762.24 732.21,760.46 779.76,777.29">
        <lane id="26562389#4_0" index="0" allow="delivery" speed="5.56" length="126.18" shape="717.90,836.50 718.83,833.04 716.08,795.88 725.90,763.59 732.12,762.13 774.72,777.20"/>
    </edge>
    <edge id="26562389#5" from="291185409" to="291185143" priority="-1" type="highway.service">
        <lane id="26562389#5_0" index="0" allow="delivery" speed="5.56" length="51.29" shape="783.62,780.33 832.05,797.20"/>
    </edge>
    <edge id="26562391#0" from="291185195" to="291185194" priority="-1" type="highway.service" shape="718.90,902.47 727.48,874.84 733.06,858.89 736.88,848.59">
        <lane id="26562391#0_0" index="0" allow="delivery" speed="5.56" length="42.83" shape="723.18,894.08 729.00,875.34 734.57,859.43 736.77,853.48"/>
    </edge>
    <edge id="26562391#1" from="291185194" to="291185148" priority="-1" type="highway.service">
        <lane id="26562391#1_0" index="0" allow="delivery" speed="5.56" length="24.43" shape="740.55,846.52 755.67,827.33"/>
    </edge>
    <edge id="26562396" from="291185192" to="291185194" priority="-1" type="highway.service" shape="715.20,840.44 723.46,843.21 736.88,848.59">
        <lane id="26562396_0" index="0" allow="delivery" speed="5.56" length="13.79" shape="719.12,843.44 722.91,844.71 732.00,848.36"/>
    </edge>
    <edge id="26562404#0" from="291185409" to="442839527" priority="-1" type="highway.service" shape="779.76,777.29 786.83,755.73 801.58,746.65 819.83,753.25">
        <lane id="26562404#0_0" index="0" allow="delivery" speed="5.56" length="47.28" shape="782.77,773.25 788.17,756.79 801.76,748.42 814.92,753.17"/>
    </edge>
    <edge id="26562404#1" from="442839527" to="442839529" priority="-1" type="highway.service">
        <lane id="26562404#1_0" index="0" allow="delivery" speed="5.56" length="6.38" shape="823.56,756.46 829.49,758.81"/>
    </edge>
    <edge id="26562404#2" from="442839529" to="291185412" priority="-1" type="highway.service">
        <lane id="26562404#2_0" index="0" allow="delivery" speed="5.56" length="4.79" shape="838.43,762.20 842.94,763.82"/>
    </edge>
    <edge id="26773163" from="293667015" to="293620408" priority="-1" type="highway.service" spreadType="center" shape="947.31,741.58 968.78,680.67 996.66,691.78 1010.88,657.02 1085.52,688.07">
        <lane id="26773163_0" index="0" allow="delivery" speed="5.56" length="208.14" shape="948.92,737.01 968.78,680.67 996.66,691.78 1010.88,657.02 1085.52,688.07"/>
    </edge>
    <edge id="26775981#0" from="293695864" to="293696006" priority="-1" type="highway.service">
        <lane id="26775981#0_0" index="0" allow="delivery" speed="5.56" length="14.74" shape="847.95,792.18 861.80,797.21"/>
    </edge>
    <edge id="26775981#1" from="293696006" to="429587899" priority="-1" type="highway.service">
        <lane id="26775981#1_0" index="0" allow="delivery" speed="5.56" length="67.20" shape="870.64,800.47 933.59,823.98"/>
    </edge>
    <edge id="26775981#2" from="429587899" to="293696234" priority="-1" type="highway.service">
        <lane id="26775981#2_0" index="0" allow="delivery" speed="5.56" length="11.28" shape="942.40,827.10 953.10,830.68"/>
    </edge>
    <edge id="26775981#3" from="293696234" to="293695883" priority="-1" type="highway.service" shape="958.04,830.64 1000.94,845.06 1006.24,846.84">
        <lane id="26775981#3_0" index="0" allow="delivery" speed="5.56" length="43.27" shape="962.01,833.66 1000.43,846.58 1003.03,847.45"/>
    </edge>
    <edge id="26775984" from="293696006" to="293696007" priority="-1" type="highway.service">
        <lane id="26775984_0" index="0" allow="delivery" speed="5.56" length="38.11" shape="863.65,801.41 852.04,837.71"/>
    </edge>
    <edge id="26776014#0" from="293696234" to="293696352" priority="-1" type="highway.service">
        <lane id="26776014#0_0" index="0" allow="delivery" speed="5.56" length="68.26" shape="955.05,834.64 933.93,899.55"/>
    </edge>
    <edge id="26776014#1" from="293696352" to="293696354" priority="-1" type="highway.service">
        <lane id="26776014#1_0" index="0" allow="delivery" speed="5.56" length="25.50" shape="938.11,907.62 961.98,916.61"/>
    </edge>
    <edge id="26776014#2" from="293696354" to="293696356" priority="-1" type="highway.service" shape="967.01,916.80 956.74,943.37 942.65,938.60">
        <lane id="26776014#2_0" index="0" allow="delivery" speed="5.56" length="30.71" shape="963.81,920.63 955.80,941.36 947.76,938.64"/>
    </edge>
    <edge id="26776014#3" from="293696356" to="429587898" priority="-1" type="highway.service">
        <lane id="26776014#3_0" index="0" allow="delivery" speed="5.56" length="18.44" shape="939.77,942.83 934.70,960.55"/>
    </edge>
    <edge id="26776014#4" from="429587898" to="293696357" priority="-1" type="highway.service">
        <lane id="26776014#4_0" index="0" allow="delivery" speed="5.56" length="20.84" shape="931.78,969.60 924.74,989.22"/>
    </edge>
    <edge id="26776026#0" from="293696530" to="293696558" priority="-1" type="highway.service">
        <lane id="26776026#0_0" index="0" allow="delivery" speed="5.56" length="5.76" shape="816.47,887.45 821.95,889.20"/>
    </edge>
    <edge id="26776026#1" from="293696558" to="293696556" priority="-1" type="highway.service">
        <lane id="26776026#1_0" index="0" allow="delivery" speed="5.56" length="23.28" shape="830.83,892.10 852.93,899.45"/>
    </edge>
    <edge id="26776032" from="293696558" to="293696602" priority="-1" type="highway.service" shape="826.88,889.10 831.67,874.68 858.43,883.43">
        <lane id="26776032_0" index="0" allow="delivery" speed="5.56" length="35.47" shape="829.88,885.15 832.69,876.70 857.93,884.95"/>
    </edge>
    <edge id="27059094" from="634580664" to="296893556" priority="-1" type="highway.service" shape="520.03,503.65 518.77,517.67 380.05,520.73 376.55,508.14">
        <lane id="27059094_0" index="0" allow="delivery" speed="5.56" length="153.08" shape="518.12,506.98 517.30,516.10 381.26,519.10 379.16,511.54"/>
    </edge>
    <edge id="27059110#0" from="270703391" to="467106195" priority="-1" type="highway.service" shape="432.88,505.94 432.56,501.95 430.82,461.27">
        <lane id="27059110#0_0" index="0" allow="delivery" speed="5.56" length="34.84" shape="434.10,500.60 432.61,465.79"/>
    </edge>
    <edge id="27059110#1" from="467106195" to="270703437" priority="-1" type="highway.service" shape="430.82,461.27 430.94,456.72 442.92,456.18 445.46,501.65 445.91,505.75">
        <lane id="27059110#1_0" index="0" allow="delivery" speed="5.56" length="51.39" shape="432.78,458.24 441.41,457.85 443.80,500.53"/>
    </edge>
    <edge id="29136063#0" from="cluster_104171179_28142770_28298581_28298587" to="1356130769" priority="-1" type="highway.primary" spreadType="center" shape="668.50,631.20 689.41,574.23">
        <lane id="29136063#0_0" index="0" allow="pedestrian" speed="13.89" length="48.72" width="2.00" shape="673.95,625.63 690.74,579.90"/>
        <lane id="29136063#0_1" index="1" disallow="pedestrian" speed="13.89" length="48.72" shape="671.51,624.74 688.30,579.00"/>
        <lane id="29136063#0_2" index="2" disallow="pedestrian" speed="13.89" length="48.72" shape="668.51,623.63 685.29,577.90"/>
    </edge>
    <edge id="29136063#1" from="1356130769" to="26154200" priority="-1" type="highway.primary" spreadType="center" shape="689.41,574.22 696.72,553.58 704.60,531.87">
        <lane id="29136063#1_0" index="0" allow="pedestrian" speed="13.89" length="34.48" width="2.00" shape="693.96,570.97 699.73,554.66 705.59,538.53"/>
        <lane id="29136063#1_1" index="1" disallow="pedestrian" speed="13.89" length="34.48" shape="691.51,570.10 697.29,553.78 703.14,537.64"/>
        <lane id="29136063#1_2" index="2" disallow="pedestrian" speed="13.89" length="34.48" shape="688.49,569.03 694.27,552.70 700.13,536.55"/>
    </edge>
    <edge id="29136063#2" from="26154200" to="43242035" priority="-1" type="highway.primary" spreadType="center" shape="704.60,531.86 729.62,461.32">
        <lane id="29136063#2_0" index="0" allow="pedestrian" speed="13.89" length="60.81" width="2.00" shape="710.07,526.03 730.39,468.72"/>
        <lane id="29136063#2_1" index="1" disallow="pedestrian" speed="13.89" length="60.81" shape="707.62,525.16 727.94,467.85"/>
        <lane id="29136063#2_2" index="2" disallow="pedestrian" speed="13.89" length="60.81" shape="704.60,524.09 724.93,466.78"/>
    </edge>
    <edge id="29136063#3" from="43242035" to="26193288" priority="-1" type="highway.primary" spreadType="center" shape="729.63,461.31 770.57,342.17 771.84,338.48">
        <lane id="29136063#3_0" index="0" allow="pedestrian" speed="13.89" length="116.81" width="2.00" shape="734.84,456.00 772.79,345.54"/>
        <lane id="29136063#3_1" index="1" disallow="pedestrian" speed="13.89" length="116.81" shape="732.38,455.15 770.33,344.68"/>
        <lane id="29136063#3_2" index="2" disallow="pedestrian" speed="13.89" length="116.81" shape="729.35,454.12 767.31,343.63"/>
    </edge>
    <edge id="30425847#0" from="cluster_104171179_28142770_28298581_28298587" to="cluster_26153656_34673725" priority="-1" type="highway.primary" spreadType="center" shape="662.15,643.54 632.50,638.50 604.06,634.35 576.12,632.15 549.13,631.18">
        <lane id="30425847#0_0" index="0" allow="pedestrian" speed="13.89" length="101.61" width="2.00" shape="657.37,639.49 633.00,635.34 604.42,631.16 576.30,628.96 556.11,628.23"/>
        <lane id="30425847#0_1" index="1" disallow="pedestrian" speed="13.89" length="101.61" shape="656.93,642.05 632.59,637.91 604.13,633.75 576.15,631.55 556.05,630.83"/>
        <lane id="30425847#0_2" index="2" disallow="pedestrian" speed="13.89" length="101.61" shape="656.39,645.20 632.09,641.07 603.77,636.93 575.97,634.75 555.97,634.03"/>
    </edge>
    <edge id="30425847#1" from="cluster_26153656_34673725" to="271359580" priority="-1" type="highway.primary" spreadType="center" shape="549.08,631.18 525.23,631.43 421.02,633.48">
        <lane id="30425847#1_0" index="0" allow="pedestrian" speed="13.89" length="115.88" width="2.00" shape="541.69,628.06 525.19,628.23 425.75,630.19"/>
        <lane id="30425847#1_1" index="1" disallow="pedestrian" speed="13.89" length="115.88" shape="541.67,630.66 525.23,630.83 425.81,632.79"/>
        <lane id="30425847#1_2" index="2" disallow="pedestrian" speed="13.89" length="115.88" shape="541.65,633.86 525.27,634.03 425.87,635.99"/>
    </edge>
    <edge id="30425847#2" from="271359580" to="560140373" priority="-1" type="highway.primary" spreadType="center" shape="421.01,633.48 385.16,634.53">
        <lane id="30425847#2_0" index="0" allow="pedestrian" speed="13.89" length="26.73" width="2.00" shape="416.28,630.42 389.57,631.20"/>
        <lane id="30425847#2_1" index="1" disallow="pedestrian" speed="13.89" length="26.73" shape="416.36,633.02 389.64,633.80"/>
        <lane id="30425847#2_2" index="2" disallow="pedestrian" speed="13.89" length="26.73" shape="416.45,636.21 389.74,637.00"/>
    </edge>
    <edge id="30425847#3" from="560140373" to="21613360" priority="-1" type="highway.primary" spreadType="center" shape="385.17,634.53 329.40,635.60 292.20,636.36 255.39,636.14 236.52,635.40 219.09,634.05 185.73,631.21">
        <lane id="30425847#3_0" index="0" allow="pedestrian" speed="13.89" length="194.57" width="2.00" shape="380.23,631.42 329.34,632.40 292.18,633.16 255.46,632.94 236.70,632.21 219.35,630.86 186.16,628.04"/>
        <lane id="30425847#3_1" index="1" disallow="pedestrian" speed="13.89" length="194.57" shape="380.28,634.02 329.39,635.00 292.20,635.76 255.41,635.54 236.55,634.80 219.14,633.46 185.94,630.63"/>
        <lane id="30425847#3_2" index="2" disallow="pedestrian" speed="13.89" length="194.57" shape="380.34,637.22 329.45,638.20 292.22,638.96 255.33,638.74 236.37,638.00 218.88,636.64 185.67,633.82"/>
    </edge>
    <edge id="30425847#4" from="21613360" to="41240318" priority="-1" type="highway.primary" spreadType="center" shape="185.74,631.21 154.82,628.43 132.76,626.56 93.55,622.41 0.09,613.68">
        <lane id="30425847#4_0" index="0" allow="pedestrian" speed="13.89" length="186.32" width="2.00" shape="185.87,628.01 155.10,625.25 133.07,623.38 93.87,619.23 0.39,610.50"/>
        <lane id="30425847#4_1" index="1" disallow="pedestrian" speed="13.89" length="186.32" shape="185.64,630.60 154.87,627.84 132.82,625.97 93.61,621.82 0.15,613.09"/>
        <lane id="30425847#4_2" index="2" disallow="pedestrian" speed="13.89" length="186.32" shape="185.36,633.79 154.59,631.02 132.52,629.15 93.29,625.00 -0.15,616.27"/>
    </edge>
    <edge id="30738461" from="339975562" to="cluster_339975567_43242046" priority="-1" type="highway.service" shape="963.11,566.48 952.47,559.18 960.43,542.99 929.88,526.13">
        <lane id="30738461_0" index="0" allow="delivery" speed="5.56" length="58.52" shape="964.02,565.16 954.52,558.64 962.54,542.33 937.31,528.40"/>
    </edge>
    <edge id="31281702#0" from="348042902" to="293695883" priority="-1" type="highway.footway" shape="992.30,900.74 1010.09,854.79 1006.24,846.84">
        <lane id="31281702#0_0" index="0" allow="pedestrian" speed="8.33" length="50.51" shape="994.86,898.57 1011.83,854.72 1010.31,851.58"/>
    </edge>
    <edge id="31281702#1" from="293695883" to="381910193" priority="-1" type="highway.footway" shape="1006.24,846.84 1013.20,846.09 1027.90,843.63 1040.14,846.66 1080.28,859.93">
        <lane id="31281702#1_0" index="0" allow="pedestrian" speed="8.33" length="70.06" shape="1012.42,847.78 1013.42,847.68 1027.84,845.26 1039.70,848.20 1079.78,861.45"/>
    </edge>
    <edge id="31288488" from="348042902" to="293696354" priority="-1" type="highway.service" shape="992.30,900.74 974.49,895.50 967.01,916.80">
        <lane id="31288488_0" index="0" allow="delivery" speed="5.56" length="36.46" shape="989.93,898.37 973.48,893.54 967.08,911.77"/>
    </edge>
    <edge id="33049407#0" from="27557127" to="378917495" priority="-1" type="highway.tertiary">
        <lane id="33049407#0_0" index="0" allow="pedestrian" speed="13.89" length="16.96" width="2.00" shape="784.37,352.93 798.14,362.82"/>
        <lane id="33049407#0_1" index="1" disallow="pedestrian" speed="13.89" length="16.96" shape="785.88,350.82 799.66,360.71"/>
    </edge>
    <edge id="33049407#1" from="378917495" to="59824154" priority="-1" type="highway.tertiary">
        <lane id="33049407#1_0" index="0" allow="pedestrian" speed="13.89" length="15.75" width="2.00" shape="800.20,364.40 812.44,374.31"/>
        <lane id="33049407#1_1" index="1" disallow="pedestrian" speed="13.89" length="15.75" shape="801.83,362.38 814.08,372.29"/>
    </edge>
    <edge id="33049407#2" from="59824154" to="1771199559" priority="-1" type="highway.tertiary">
        <lane id="33049407#2_0" index="0" allow="pedestrian" speed="13.89" length="147.73" width="2.00" shape="814.77,376.20 929.48,469.28"/>
        <lane id="33049407#2_1" index="1" disallow="pedestrian" speed="13.89" length="147.73" shape="816.41,374.18 931.12,467.26"/>
    </edge>
    <edge id="33049407#3" from="1771199559" to="269964113" priority="-1" type="highway.tertiary">
        <lane id="33049407#3_0" index="0" allow="pedestrian" speed="13.89" length="3.16" width="2.00" shape="940.34,478.40 942.72,480.48"/>
        <lane id="33049407#3_1" index="1" disallow="pedestrian" speed="13.89" length="3.16" shape="942.05,476.44 944.43,478.52"/>
    </edge>
    <edge id="33049407#4" from="269964113" to="480440288" priority="-1" type="highway.tertiary">
        <lane id="33049407#4_0" index="0" allow="pedestrian" speed="13.89" length="50.11" width="2.00" shape="954.14,489.72 993.93,520.18"/>
        <lane id="33049407#4_1" index="1" disallow="pedestrian" speed="13.89" length="50.11" shape="955.72,487.65 995.51,518.11"/>
    </edge>
    <edge id="33049407#5" from="480440288" to="59824195" priority="-1" type="highway.tertiary">
        <lane id="33049407#5_0" index="0" allow="pedestrian" speed="13.89" length="30.68" width="2.00" shape="996.38,522.02 1021.08,540.22"/>
        <lane id="33049407#5_1" index="1" disallow="pedestrian" speed="13.89" length="30.68" shape="997.92,519.92 1022.62,538.13"/>
    </edge>
    <edge id="33049407#6" from="59824195" to="266777507" priority="-1" type="highway.tertiary">
        <lane id="33049407#6_0" index="0" allow="pedestrian" speed="13.89" length="128.34" width="2.00" shape="1023.60,541.96 1131.46,611.51"/>
        <lane id="33049407#6_1" index="1" disallow="pedestrian" speed="13.89" length="128.34" shape="1025.01,539.77 1132.87,609.32"/>
    </edge>
    <edge id="33049407#7" from="266777507" to="36745051" priority="-1" type="highway.tertiary">
        <lane id="33049407#7_0" index="0" allow="pedestrian" speed="13.89" length="2.13" width="2.00" shape="1133.97,613.13 1135.76,614.29"/>
        <lane id="33049407#7_1" index="1" disallow="pedestrian" speed="13.89" length="2.13" shape="1135.39,610.95 1137.18,612.11"/>
    </edge>
    <edge id="33049438#0" from="27557127" to="43242043" priority="-1" type="highway.primary" spreadType="center" shape="780.87,345.55 779.69,348.61 767.34,381.16 736.40,463.01">
        <lane id="33049438#0_0" index="0" allow="pedestrian" speed="13.89" length="111.01" width="2.00" shape="775.13,351.60 764.35,380.02 735.84,455.45"/>
        <lane id="33049438#0_1" index="1" disallow="pedestrian" speed="13.89" length="111.01" shape="777.56,352.54 766.78,380.94 738.27,456.37"/>
        <lane id="33049438#0_2" index="2" disallow="pedestrian" speed="13.89" length="111.01" shape="780.54,353.69 769.78,382.08 741.27,457.50"/>
    </edge>
    <edge id="33049438#1" from="43242043" to="28142772" priority="-1" type="highway.primary" spreadType="center" shape="736.39,463.04 712.09,535.13">
        <lane id="33049438#1_0" index="0" allow="pedestrian" speed="13.89" length="62.76" width="2.00" shape="731.23,468.32 711.19,527.80"/>
        <lane id="33049438#1_1" index="1" disallow="pedestrian" speed="13.89" length="62.76" shape="733.70,469.15 713.65,528.63"/>
        <lane id="33049438#1_2" index="2" disallow="pedestrian" speed="13.89" length="62.76" shape="736.73,470.18 716.68,529.65"/>
    </edge>
    <edge id="33070760#0" from="26154191" to="34677711" priority="-1" type="highway.residential" shape="541.44,187.75 535.46,195.39 531.02,204.38 527.97,214.20 526.52,229.65 526.51,244.92 530.06,300.00 531.99,331.89 532.52,343.17">
        <lane id="33070760#0_0" index="0" allow="pedestrian" speed="8.33" length="155.49" width="2.00" shape="538.13,185.16 531.89,193.14 527.11,202.82 523.83,213.37 522.32,229.45 522.31,245.05 525.87,300.26 527.80,332.12 528.05,337.56"/>
        <lane id="33070760#0_1" index="1" disallow="pedestrian" speed="8.33" length="155.49" shape="540.18,186.76 534.10,194.53 529.53,203.78 526.39,213.88 524.92,229.57 524.91,244.97 528.46,300.10 530.39,331.98 530.65,337.44"/>
    </edge>
    <edge id="33070760#1" from="34677711" to="43242031" priority="-1" type="highway.residential">
        <lane id="33070760#1_0" index="0" allow="pedestrian" speed="8.33" length="38.62" width="2.00" shape="529.17,352.28 532.83,390.73"/>
        <lane id="33070760#1_1" index="1" disallow="pedestrian" speed="8.33" length="38.62" shape="531.76,352.03 535.42,390.48"/>
    </edge>
    <edge id="33070760#2" from="43242031" to="264778809" priority="-1" type="highway.residential">
        <lane id="33070760#2_0" index="0" allow="pedestrian" speed="8.33" length="61.96" width="2.00" shape="533.99,405.72 538.16,467.54"/>
        <lane id="33070760#2_1" index="1" disallow="pedestrian" speed="8.33" length="61.96" shape="536.58,405.55 540.75,467.36"/>
    </edge>
    <edge id="33070760#3" from="264778809" to="35651461" priority="-1" type="highway.residential">
        <lane id="33070760#3_0" index="0" allow="pedestrian" speed="8.33" length="20.80" width="2.00" shape="538.79,476.95 540.20,497.70"/>
        <lane id="33070760#3_1" index="1" disallow="pedestrian" speed="8.33" length="20.80" shape="541.39,476.77 542.80,497.52"/>
    </edge>
    <edge id="36943288#0" from="429587898" to="667901703" priority="-1" type="highway.service">
        <lane id="36943288#0_0" index="0" allow="delivery" speed="5.56" length="0.75" shape="930.79,962.62 930.08,962.39"/>
    </edge>
    <edge id="36943288#1" from="667901703" to="429587900" priority="-1" type="highway.service">
        <lane id="36943288#1_0" index="0" allow="delivery" speed="5.56" length="5.98" shape="921.08,959.41 915.43,957.44"/>
    </edge>
    <edge id="36943289#0" from="429587901" to="429587902" priority="-1" type="highway.footway">
        <lane id="36943289#0_0" index="0" allow="pedestrian" speed="8.33" length="1.17" shape="915.14,932.96 915.16,931.79"/>
    </edge>
    <edge id="36943289#1" from="429587902" to="436828486" priority="-1" type="highway.footway">
        <lane id="36943289#1_0" index="0" allow="pedestrian" speed="8.33" length="51.24" shape="910.45,923.12 861.56,907.77"/>
    </edge>
    <edge id="36943289#2" from="436828486" to="429587903" priority="-1" type="highway.footway">
        <lane id="36943289#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="855.26,905.60 855.07,905.53"/>
    </edge>
    <edge id="36943289#3" from="429587903" to="293696556" priority="-1" type="highway.footway" shape="852.30,906.15 855.40,898.62 853.43,897.93">
        <lane id="36943289#3_0" index="0" allow="pedestrian" speed="8.33" length="8.87" shape="855.58,902.38 857.52,897.67 853.96,896.42"/>
    </edge>
    <edge id="36943290" from="429587908" to="429587906" priority="-1" type="highway.footway">
        <lane id="36943290_0" index="0" allow="pedestrian" speed="8.33" length="3.79" shape="915.83,942.82 913.80,939.61"/>
    </edge>
    <edge id="36943292#0" from="429587907" to="429587900" priority="-1" type="highway.service">
        <lane id="36943292#0_0" index="0" allow="delivery" speed="5.56" length="5.92" shape="908.80,968.14 910.46,962.46"/>
    </edge>
    <edge id="36943292#1" from="429587900" to="429587908" priority="-1" type="highway.service">
        <lane id="36943292#1_0" index="0" allow="delivery" speed="5.56" length="6.74" shape="913.64,953.44 916.21,947.21"/>
    </edge>
    <edge id="36943296#0" from="293696352" to="667901708" priority="-1" type="highway.service">
        <lane id="36943296#0_0" index="0" allow="delivery" speed="5.56" length="8.31" shape="931.12,908.69 928.79,916.67"/>
    </edge>
    <edge id="36943296#1" from="667901708" to="429587921" priority="-1" type="highway.service">
        <lane id="36943296#1_0" index="0" allow="delivery" speed="5.56" length="0.70" shape="925.76,925.97 925.53,926.63"/>
    </edge>
    <edge id="36943301" from="429587940" to="429587899" priority="-1" type="highway.service">
        <lane id="36943301_0" index="0" allow="delivery" speed="5.56" length="44.09" shape="924.07,870.71 938.47,829.03"/>
    </edge>
    <edge id="37399604#0" from="436828502" to="436828505" priority="-1" type="highway.footway">
        <lane id="37399604#0_0" index="0" allow="pedestrian" speed="8.33" length="6.27" shape="812.37,899.64 818.31,901.66"/>
    </edge>
    <edge id="37399604#1" from="436828505" to="437327480" priority="-1" type="highway.footway">
        <lane id="37399604#1_0" index="0" allow="pedestrian" speed="8.33" length="22.25" shape="824.13,903.62 845.28,910.53"/>
    </edge>
    <edge id="37399604#2" from="437327480" to="436828507" priority="-1" type="highway.footway">
        <lane id="37399604#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="852.97,913.04 853.16,913.10"/>
    </edge>
    <edge id="37399605" from="436828486" to="436828507" priority="-1" type="highway.steps">
        <lane id="37399605_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="854.20,910.18 854.12,910.36"/>
    </edge>
    <edge id="37399606" from="429587903" to="436828505" priority="-1" type="highway.footway" shape="852.30,906.15 824.97,896.81 823.22,901.64">
        <lane id="37399606_0" index="0" allow="pedestrian" speed="8.33" length="28.47" shape="848.55,903.18 824.00,894.79 823.14,897.17"/>
    </edge>
    <edge id="37415994" from="307961022" to="437327480" priority="-1" type="highway.footway">
        <lane id="37415994_0" index="0" allow="pedestrian" speed="8.33" length="1.43" shape="850.11,917.02 850.43,915.62"/>
    </edge>
    <edge id="37593790#0" from="440696682" to="633292230" priority="-1" type="highway.footway">
        <lane id="37593790#0_0" index="0" allow="pedestrian" speed="8.33" length="14.70" shape="830.53,846.44 844.63,850.58"/>
    </edge>
    <edge id="37593790#1" from="633292230" to="450519041" priority="-1" type="highway.footway">
        <lane id="37593790#1_0" index="0" allow="pedestrian" speed="8.33" length="7.39" shape="853.55,853.28 860.60,855.48"/>
    </edge>
    <edge id="37593791#0" from="440696683" to="442839521" priority="-1" type="highway.footway">
        <lane id="37593791#0_0" index="0" allow="pedestrian" speed="8.33" length="20.36" shape="827.03,708.39 821.39,727.96"/>
    </edge>
    <edge id="37593791#1" from="442839521" to="307961027" priority="-1" type="highway.footway" shape="822.53,729.77 822.18,730.80 816.96,728.68">
        <lane id="37593791#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="814.37,725.90 814.19,725.83"/>
    </edge>
    <edge id="37601917" from="429587902" to="429587921" priority="-1" type="highway.footway">
        <lane id="37601917_0" index="0" allow="pedestrian" speed="8.33" length="3.89" shape="918.75,929.32 922.41,930.63"/>
    </edge>
    <edge id="37601918" from="440765481" to="440765482" priority="-1" type="highway.service" shape="739.07,933.57 746.50,930.47 771.12,935.39">
        <lane id="37601918_0" index="0" allow="delivery" speed="5.56" length="26.56" shape="744.87,932.88 746.67,932.13 770.81,936.96"/>
    </edge>
    <edge id="37752125#0" from="442839529" to="442839558" priority="-1" type="highway.service" shape="834.51,759.09 839.06,746.92 845.08,731.17 830.68,725.70 827.59,732.85">
        <lane id="37752125#0_0" index="0" allow="delivery" speed="5.56" length="49.46" shape="837.68,755.18 840.56,747.49 847.15,730.24 829.82,723.66 828.14,727.55"/>
    </edge>
    <edge id="37752125#1" from="442839558" to="442839527" priority="-1" type="highway.service">
        <lane id="37752125#1_0" index="0" allow="delivery" speed="5.56" length="10.23" shape="823.62,738.77 819.99,748.33"/>
    </edge>
    <edge id="37752126#0" from="442839576" to="442839558" priority="-1" type="highway.footway">
        <lane id="37752126#0_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="821.90,735.30 822.10,735.27"/>
    </edge>
    <edge id="37752126#1" from="442839558" to="442839521" priority="-1" type="highway.footway">
        <lane id="37752126#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="820.77,726.82 820.60,726.72"/>
    </edge>
    <edge id="38167738#0" from="269964106" to="1424270250" priority="-1" type="highway.residential">
        <lane id="38167738#0_0" index="0" allow="pedestrian" speed="13.89" length="7.45" width="2.00" shape="794.25,945.62 796.74,938.60"/>
        <lane id="38167738#0_1" index="1" disallow="pedestrian" speed="13.89" length="7.45" shape="791.80,944.76 794.29,937.73"/>
    </edge>
    <edge id="38167738#1" from="1424270250" to="436828502" priority="-1" type="highway.residential">
        <lane id="38167738#1_0" index="0" allow="pedestrian" speed="13.89" length="29.21" width="2.00" shape="799.86,929.52 809.02,901.78"/>
        <lane id="38167738#1_1" index="1" disallow="pedestrian" speed="13.89" length="29.21" shape="797.39,928.70 806.55,900.96"/>
    </edge>
    <edge id="38167738#2" from="436828502" to="293696530" priority="-1" type="highway.residential">
        <lane id="38167738#2_0" index="0" allow="pedestrian" speed="13.89" length="3.42" width="2.00" shape="811.97,892.85 813.04,889.60"/>
        <lane id="38167738#2_1" index="1" disallow="pedestrian" speed="13.89" length="3.42" shape="809.50,892.04 810.57,888.79"/>
    </edge>
    <edge id="38167738#3" from="293696530" to="440696682" priority="-1" type="highway.residential">
        <lane id="38167738#3_0" index="0" allow="pedestrian" speed="13.89" length="33.91" width="2.00" shape="816.04,880.68 827.00,848.59"/>
        <lane id="38167738#3_1" index="1" disallow="pedestrian" speed="13.89" length="33.91" shape="813.58,879.84 824.54,847.75"/>
    </edge>
    <edge id="38167738#4" from="440696682" to="291185143" priority="-1" type="highway.residential">
        <lane id="38167738#4_0" index="0" allow="pedestrian" speed="13.89" length="37.95" width="2.00" shape="829.95,839.68 841.55,803.55"/>
        <lane id="38167738#4_1" index="1" disallow="pedestrian" speed="13.89" length="37.95" shape="827.47,838.89 839.07,802.75"/>
    </edge>
    <edge id="38167738#5" from="291185143" to="293695864" priority="-1" type="highway.residential">
        <lane id="38167738#5_0" index="0" allow="pedestrian" speed="13.89" length="0.43" width="2.00" shape="844.44,794.69 844.57,794.28"/>
        <lane id="38167738#5_1" index="1" disallow="pedestrian" speed="13.89" length="0.43" shape="841.97,793.87 842.11,793.46"/>
    </edge>
    <edge id="38167738#6" from="293695864" to="1424274807" priority="-1" type="highway.residential">
        <lane id="38167738#6_0" index="0" allow="pedestrian" speed="13.89" length="0.20" width="2.00" shape="846.95,787.06 847.01,786.87"/>
        <lane id="38167738#6_1" index="1" disallow="pedestrian" speed="13.89" length="0.20" shape="844.47,786.25 844.53,786.06"/>
    </edge>
    <edge id="38167738#7" from="1424274807" to="291185412" priority="-1" type="highway.residential">
        <lane id="38167738#7_0" index="0" allow="pedestrian" speed="13.89" length="9.93" width="2.00" shape="849.35,779.63 852.40,770.19"/>
        <lane id="38167738#7_1" index="1" disallow="pedestrian" speed="13.89" length="9.93" shape="846.87,778.83 849.93,769.39"/>
    </edge>
    <edge id="38167738#8" from="291185412" to="cluster_269964112_269964114" priority="-1" type="highway.residential" shape="849.80,764.58 866.03,718.60">
        <lane id="38167738#8_0" index="0" allow="pedestrian" speed="13.89" length="44.03" width="2.00" shape="855.33,761.52 869.99,720.00"/>
        <lane id="38167738#8_1" index="1" disallow="pedestrian" speed="13.89" length="44.03" shape="852.88,760.65 867.54,719.13"/>
    </edge>
    <edge id="38167741#1" from="cluster_269964112_269964114" to="36854115" priority="-1" type="highway.residential" shape="869.52,707.34 879.39,677.58">
        <lane id="38167741#1_0" index="0" allow="pedestrian" speed="8.33" length="26.48" width="2.00" shape="873.51,708.66 881.84,683.53"/>
        <lane id="38167741#1_1" index="1" disallow="pedestrian" speed="8.33" length="26.48" shape="871.04,707.84 879.37,682.71"/>
    </edge>
    <edge id="38167741#2" from="36854115" to="36854116" priority="-1" type="highway.residential" shape="879.39,677.58 887.71,653.23 903.77,602.61">
        <lane id="38167741#2_0" index="0" allow="pedestrian" speed="8.33" length="67.38" width="2.00" shape="884.81,674.70 891.70,654.54 905.64,610.59"/>
        <lane id="38167741#2_1" index="1" disallow="pedestrian" speed="8.33" length="67.38" shape="882.35,673.85 889.23,653.73 903.17,609.80"/>
    </edge>
    <edge id="38167741#3" from="36854116" to="cluster_339975567_43242046" priority="-1" type="highway.residential" shape="903.77,602.61 916.61,566.13 929.03,529.38">
        <lane id="38167741#3_0" index="0" allow="pedestrian" speed="8.33" length="63.16" width="2.00" shape="910.12,597.21 920.58,567.50 930.72,537.49"/>
        <lane id="38167741#3_1" index="1" disallow="pedestrian" speed="8.33" length="63.16" shape="907.67,596.35 918.12,566.65 928.26,536.66"/>
    </edge>
    <edge id="38167741#5" from="cluster_339975567_43242046" to="269964113" priority="-1" type="highway.residential" shape="929.88,526.13 949.87,481.16">
        <lane id="38167741#5_0" index="0" allow="pedestrian" speed="8.33" length="36.36" width="2.00" shape="935.45,523.94 950.22,490.72"/>
        <lane id="38167741#5_1" index="1" disallow="pedestrian" speed="8.33" length="36.36" shape="933.07,522.88 947.84,489.66"/>
    </edge>
    <edge id="38227185" from="450519041" to="440696681" priority="-1" type="highway.steps">
        <lane id="38227185_0" index="0" allow="pedestrian" speed="1.39" length="3.18" shape="860.87,855.57 863.90,856.54"/>
    </edge>
    <edge id="38306209" from="429587906" to="429587901" priority="-1" type="highway.steps">
        <lane id="38306209_0" index="0" allow="pedestrian" speed="1.39" length="4.13" shape="913.63,938.27 914.91,934.34"/>
    </edge>
    <edge id="39085064" from="467011002" to="467011004" priority="-1" type="highway.footway" shape="550.07,661.50 606.60,664.03 652.81,670.46">
        <lane id="39085064_0" index="0" allow="pedestrian" speed="8.33" length="90.74" shape="556.98,663.41 606.45,665.63 647.28,671.31"/>
    </edge>
    <edge id="4304448#1" from="cluster_26153648_34043448" to="34677652" priority="-1" type="highway.residential" shape="614.09,863.55 585.43,860.15">
        <lane id="4304448#1_0" index="0" allow="pedestrian" speed="8.33" length="23.65" width="2.00" shape="614.58,859.38 591.10,856.59"/>
        <lane id="4304448#1_1" index="1" disallow="pedestrian" speed="8.33" length="23.65" shape="614.28,861.96 590.79,859.17"/>
    </edge>
    <edge id="4314834#0" from="26155586" to="cluster_26153648_34043448" priority="-1" type="highway.tertiary" spreadType="center" shape="617.26,918.49 614.04,895.60 615.09,863.58">
        <lane id="4314834#0_0" index="0" allow="pedestrian" speed="13.89" length="43.73" width="2.00" shape="619.96,914.70 617.25,895.42 618.04,871.28"/>
        <lane id="4314834#0_1" index="1" disallow="pedestrian" speed="13.89" length="43.73" shape="617.33,914.67 614.64,895.56 615.44,871.15"/>
        <lane id="4314834#0_2" index="2" disallow="pedestrian" speed="13.89" length="43.73" shape="614.09,914.64 611.44,895.74 612.25,870.98"/>
    </edge>
    <edge id="4314834#1" from="cluster_26153648_34043448" to="296924344" priority="-1" type="highway.tertiary" spreadType="center" shape="615.09,863.57 615.80,829.70 618.56,799.59 625.54,763.25">
        <lane id="4314834#1_0" index="0" allow="pedestrian" speed="13.89" length="82.15" width="2.00" shape="618.43,856.90 619.00,829.88 621.73,800.04 626.38,775.85"/>
        <lane id="4314834#1_1" index="1" disallow="pedestrian" speed="13.89" length="82.15" shape="615.83,856.89 616.40,829.73 619.16,799.67 623.83,775.36"/>
        <lane id="4314834#1_2" index="2" disallow="pedestrian" speed="13.89" length="82.15" shape="612.63,856.88 613.20,829.55 615.98,799.23 620.68,774.75"/>
    </edge>
    <edge id="4314834#2" from="296924344" to="467011004" priority="-1" type="highway.tertiary" spreadType="center" shape="625.54,763.27 627.39,754.71 630.45,741.68 638.81,714.88 643.51,701.20 653.76,670.78">
        <lane id="4314834#2_0" index="0" allow="pedestrian" speed="13.89" length="88.96" width="2.00" shape="629.18,761.58 630.51,755.41 633.53,742.53 641.85,715.88 646.54,702.23 655.08,676.88"/>
        <lane id="4314834#2_1" index="1" disallow="pedestrian" speed="13.89" length="88.96" shape="626.63,761.04 627.97,754.84 631.02,741.84 639.38,715.07 644.07,701.40 652.61,676.05"/>
        <lane id="4314834#2_2" index="2" disallow="pedestrian" speed="13.89" length="88.96" shape="623.51,760.36 624.85,754.14 627.94,741.00 636.34,714.07 641.05,700.36 649.58,675.03"/>
    </edge>
    <edge id="4314834#3" from="467011004" to="cluster_104171179_28142770_28298581_28298587" priority="-1" type="highway.tertiary" spreadType="center" shape="653.75,670.79 662.92,644.86">
        <lane id="4314834#3_0" index="0" allow="pedestrian" speed="13.89" length="19.76" width="2.00" shape="658.14,667.98 664.68,649.50"/>
        <lane id="4314834#3_1" index="1" disallow="pedestrian" speed="13.89" length="19.76" shape="655.69,667.12 662.27,648.50"/>
        <lane id="4314834#3_2" index="2" disallow="pedestrian" speed="13.89" length="19.76" shape="652.67,666.05 659.32,647.26"/>
    </edge>
    <edge id="44068783" from="560140373" to="560140375" priority="-1" type="highway.service" shape="385.19,635.53 380.90,759.16 419.49,766.11">
        <lane id="44068783_0" index="0" allow="delivery" speed="5.56" length="160.81" shape="383.42,640.35 379.25,760.49 419.21,767.68"/>
    </edge>
    <edge id="44419041" from="564631546" to="564631547" priority="-1" type="highway.service">
        <lane id="44419041_0" index="0" allow="delivery" speed="5.56" length="62.57" shape="642.43,963.15 700.96,941.03"/>
    </edge>
    <edge id="47328513" from="36854120" to="602783338" priority="-1" type="highway.path">
        <lane id="47328513_0" index="0" allow="pedestrian" speed="2.78" length="13.87" shape="832.24,667.27 829.05,680.77"/>
    </edge>
    <edge id="49042723#0" from="622336943" to="622336955" priority="-1" type="highway.footway" shape="334.24,449.39 326.09,437.13 332.53,430.84 341.09,430.37">
        <lane id="49042723#0_0" index="0" allow="pedestrian" speed="8.33" length="23.15" shape="335.24,448.00 328.16,437.35 333.22,432.40 336.50,432.22"/>
    </edge>
    <edge id="49042723#1" from="622336955" to="622336960" priority="-1" type="highway.footway">
        <lane id="49042723#1_0" index="0" allow="pedestrian" speed="8.33" length="15.44" shape="345.88,431.71 361.30,430.85"/>
    </edge>
    <edge id="49042724" from="277697625" to="622336943" priority="-1" type="highway.steps">
        <lane id="49042724_0" index="0" allow="pedestrian" speed="1.39" length="0.47" shape="336.04,448.70 335.65,448.43"/>
    </edge>
    <edge id="49042726#0" from="622336968" to="622336972" priority="-1" type="highway.footway">
        <lane id="49042726#0_0" index="0" allow="pedestrian" speed="8.33" length="12.89" shape="361.00,424.47 348.13,425.23"/>
    </edge>
    <edge id="49042726#1" from="622336972" to="622336980" priority="-1" type="highway.footway">
        <lane id="49042726#1_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="342.22,425.59 342.02,425.60"/>
    </edge>
    <edge id="49042726#2" from="622336980" to="622336990" priority="-1" type="highway.footway" shape="340.93,427.27 326.89,428.10 326.45,421.63 325.00,404.20">
        <lane id="49042726#2_0" index="0" allow="pedestrian" speed="8.33" length="23.46" shape="336.12,425.95 328.38,426.41 328.05,421.51 327.15,410.75"/>
    </edge>
    <edge id="49042727" from="622336972" to="622336999" priority="-1" type="highway.footway" shape="343.48,427.11 343.23,421.37 342.03,402.83">
        <lane id="49042727_0" index="0" allow="pedestrian" speed="8.33" length="12.86" shape="344.87,422.29 344.83,421.28 344.06,409.46"/>
    </edge>
    <edge id="49042728" from="622336980" to="622336955" priority="-1" type="highway.steps">
        <lane id="49042728_0" index="0" allow="pedestrian" speed="1.39" length="0.20" shape="339.41,428.81 339.42,429.01"/>
    </edge>
    <edge id="49047248" from="cluster_270703615_622360014" to="277697630" priority="-1" type="highway.footway" shape="381.37,476.65 378.15,476.55 371.39,476.40 366.29,475.02 361.16,471.85 355.65,465.81">
        <lane id="49047248_0" index="0" allow="pedestrian" speed="8.33" length="18.34" shape="376.71,474.92 371.62,474.80 366.93,473.54 362.19,470.61 360.29,468.53"/>
    </edge>
    <edge id="49844607" from="293696007" to="633292230" priority="-1" type="highway.footway">
        <lane id="49844607_0" index="0" allow="pedestrian" speed="8.33" length="7.75" shape="851.96,837.95 849.48,845.30"/>
    </edge>
    <edge id="50005239#0" from="277697623" to="622336960" priority="-1" type="highway.service" shape="352.25,452.22 362.43,443.58 366.22,436.76 365.98,428.99">
        <lane id="50005239#0_0" index="0" allow="delivery" speed="5.56" length="20.79" shape="356.97,450.32 363.69,444.61 367.83,437.15 367.73,433.72"/>
    </edge>
    <edge id="50005239#1" from="622336960" to="622336968" priority="-1" type="highway.service">
        <lane id="50005239#1_0" index="0" allow="delivery" speed="5.56" length="0.20" shape="367.49,427.39 367.48,427.19"/>
    </edge>
    <edge id="50005239#2" from="622336968" to="277697633" priority="-1" type="highway.service" shape="365.79,425.79 364.69,407.88 364.31,401.02">
        <lane id="50005239#2_0" index="0" allow="delivery" speed="5.56" length="13.31" shape="367.10,420.99 366.28,407.71"/>
    </edge>
    <edge id="5088373#0" from="34677711" to="34677731" priority="-1" type="highway.residential">
        <lane id="5088373#0_0" index="0" allow="pedestrian" speed="8.33" length="139.75" width="2.00" shape="522.86,342.26 391.73,390.60"/>
        <lane id="5088373#0_1" index="1" disallow="pedestrian" speed="8.33" length="139.75" shape="523.75,344.70 392.63,393.04"/>
    </edge>
    <edge id="5088373#1" from="34677731" to="277697633" priority="-1" type="highway.residential">
        <lane id="5088373#1_0" index="0" allow="pedestrian" speed="8.33" length="8.70" width="2.00" shape="376.53,395.02 367.92,396.26"/>
        <lane id="5088373#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.70" shape="376.90,397.59 368.29,398.83"/>
    </edge>
    <edge id="5088373#2" from="277697633" to="622336999" priority="-1" type="highway.residential">
        <lane id="5088373#2_0" index="0" allow="pedestrian" speed="8.33" length="12.90" width="2.00" shape="359.15,397.23 346.29,398.27"/>
        <lane id="5088373#2_1" index="1" disallow="pedestrian" speed="8.33" length="12.90" shape="359.36,399.82 346.50,400.86"/>
    </edge>
    <edge id="5088373#3" from="622336999" to="622336990" priority="-1" type="highway.residential">
        <lane id="5088373#3_0" index="0" allow="pedestrian" speed="8.33" length="7.59" width="2.00" shape="336.93,399.03 329.36,399.64"/>
        <lane id="5088373#3_1" index="1" disallow="pedestrian" speed="8.33" length="7.59" shape="337.14,401.62 329.57,402.23"/>
    </edge>
    <edge id="5088373#4" from="622336990" to="35510535" priority="-1" type="highway.residential">
        <lane id="5088373#4_0" index="0" allow="pedestrian" speed="8.33" length="12.91" width="2.00" shape="319.98,400.40 307.12,401.44"/>
        <lane id="5088373#4_1" index="1" disallow="pedestrian" speed="8.33" length="12.91" shape="320.19,402.99 307.33,404.04"/>
    </edge>
    <edge id="5229164#0" from="34814874" to="34814866" priority="-1" type="highway.residential" shape="803.16,290.88 837.74,311.95 979.73,400.06">
        <lane id="5229164#0_0" index="0" allow="pedestrian" speed="8.33" length="198.96" width="2.00" shape="800.97,294.47 835.54,315.53 970.19,399.08"/>
        <lane id="5229164#0_1" index="1" disallow="pedestrian" speed="8.33" length="198.96" shape="802.33,292.25 836.90,313.31 971.56,396.88"/>
    </edge>
    <edge id="5229164#1" from="34814866" to="27557122" priority="-1" type="highway.residential" shape="979.73,400.06 1033.98,433.60 1153.07,507.26 1184.74,526.90 1253.76,569.19 1266.64,577.07 1321.22,610.52 1455.13,690.58 1506.54,715.46 1593.78,748.25">
        <lane id="5229164#1_0" index="0" allow="pedestrian" speed="8.33" length="700.31" width="2.00" shape="984.09,407.69 1031.77,437.17 1150.86,510.83 1182.54,530.48 1251.57,572.77 1264.45,580.65 1319.04,614.11 1453.13,694.28 1504.88,719.32 1592.30,752.18"/>
        <lane id="5229164#1_1" index="1" disallow="pedestrian" speed="8.33" length="700.31" shape="985.46,405.48 1033.14,434.96 1152.23,508.62 1183.90,528.26 1252.92,570.55 1265.80,578.43 1320.39,611.89 1454.37,691.99 1505.91,716.93 1593.22,749.75"/>
    </edge>
    <edge id="5237595" from="28142772" to="36854116" priority="-1" type="highway.residential">
        <lane id="5237595_0" index="0" allow="pedestrian" speed="8.33" length="190.18" width="2.00" shape="716.20,541.02 895.58,604.18"/>
        <lane id="5237595_1" index="1" disallow="pedestrian" speed="8.33" length="190.18" shape="717.07,538.56 896.45,601.73"/>
    </edge>
    <edge id="5237597" from="36854115" to="36854120" priority="-1" type="highway.service">
        <lane id="5237597_0" index="0" allow="delivery" speed="5.56" length="36.54" shape="873.31,674.12 838.27,663.77"/>
    </edge>
    <edge id="52572950#0" from="293696356" to="667901706" priority="-1" type="highway.path" shape="942.65,938.60 940.85,936.73 935.29,933.31 934.08,925.48">
        <lane id="52572950#0_0" index="0" allow="pedestrian" speed="2.78" length="0.20" shape="942.21,935.69 942.03,935.58"/>
    </edge>
    <edge id="52572950#1" from="667901706" to="667901708" priority="-1" type="highway.path" shape="934.08,925.48 933.26,923.96 929.34,920.51">
        <lane id="52572950#1_0" index="0" allow="pedestrian" speed="2.78" length="0.20" shape="934.52,922.94 934.37,922.81"/>
    </edge>
    <edge id="52572951#0" from="667901709" to="667901703" priority="-1" type="highway.footway" shape="914.71,992.68 919.42,980.64 924.72,963.77 924.94,962.46">
        <lane id="52572951#0_0" index="0" allow="pedestrian" speed="8.33" length="20.35" shape="918.67,986.96 920.93,981.17 925.17,967.69"/>
    </edge>
    <edge id="52572951#1" from="667901703" to="667901706" priority="-1" type="highway.footway" shape="924.94,962.46 926.50,958.20 930.44,944.54 932.53,932.17 932.28,929.65 934.08,925.48">
        <lane id="52572951#1_0" index="0" allow="pedestrian" speed="8.33" length="21.41" shape="928.09,958.45 932.00,944.90 933.22,937.69"/>
    </edge>
    <edge id="5563258#0" from="34677731" to="cluster_270703615_622360014" priority="-1" type="highway.footway" shape="382.85,398.35 387.11,417.04 384.82,423.05 382.26,461.50">
        <lane id="5563258#0_0" index="0" allow="pedestrian" speed="8.33" length="52.26" shape="382.72,405.00 385.44,416.92 383.24,422.70 380.99,456.47"/>
    </edge>
    <edge id="5563258#2" from="cluster_270703615_622360014" to="634580663" priority="-1" type="highway.footway" shape="381.37,476.65 381.31,508.05">
        <lane id="5563258#2_0" index="0" allow="pedestrian" speed="8.33" length="21.55" shape="379.76,481.25 379.72,502.81"/>
    </edge>
    <edge id="5724307" from="43242043" to="cluster_339975567_43242046" priority="-1" type="highway.residential" shape="737.34,463.36 744.14,465.54 929.03,529.38">
        <lane id="5724307_0" index="0" allow="pedestrian" speed="8.33" length="190.42" width="2.00" shape="740.79,468.88 742.81,469.53 920.77,530.97"/>
        <lane id="5724307_1" index="1" disallow="pedestrian" speed="8.33" length="190.42" shape="741.58,466.40 743.63,467.06 921.62,528.51"/>
    </edge>
    <edge id="5724308#0" from="43242031" to="278878848" priority="-1" type="highway.residential">
        <lane id="5724308#0_0" index="0" allow="pedestrian" speed="8.33" length="73.66" width="2.00" shape="545.45,402.78 615.25,426.31"/>
        <lane id="5724308#0_1" index="1" disallow="pedestrian" speed="8.33" length="73.66" shape="546.28,400.32 616.08,423.85"/>
    </edge>
    <edge id="5724308#1" from="278878848" to="70936994" priority="-1" type="highway.residential">
        <lane id="5724308#1_0" index="0" allow="pedestrian" speed="8.33" length="45.29" width="2.00" shape="624.13,429.31 667.02,443.87"/>
        <lane id="5724308#1_1" index="1" disallow="pedestrian" speed="8.33" length="45.29" shape="624.97,426.85 667.85,441.41"/>
    </edge>
    <edge id="5724308#2" from="70936994" to="43242035" priority="-1" type="highway.residential">
        <lane id="5724308#2_0" index="0" allow="pedestrian" speed="8.33" length="50.85" width="2.00" shape="674.84,446.57 722.83,463.39"/>
        <lane id="5724308#2_1" index="1" disallow="pedestrian" speed="8.33" length="50.85" shape="675.70,444.12 723.69,460.93"/>
    </edge>
    <edge id="58149866#0" from="445067630" to="721437426" priority="-1" type="highway.path" shape="172.06,892.73 222.22,889.10 267.44,892.82">
        <lane id="58149866#0_0" index="0" allow="pedestrian" speed="2.78" length="93.39" shape="172.18,894.33 222.21,890.70 265.29,894.25"/>
    </edge>
    <edge id="58149866#1" from="721437426" to="765703090" priority="-1" type="highway.path" shape="267.44,892.82 318.03,914.75 379.59,930.04 414.53,933.99 492.14,955.35 513.42,966.58 546.88,998.44">
        <lane id="58149866#1_0" index="0" allow="pedestrian" speed="2.78" length="289.69" shape="277.07,898.74 317.52,916.27 379.31,931.62 414.23,935.57 491.55,956.85 512.48,967.89 543.57,997.49"/>
    </edge>
    <edge id="61284120" from="48999923" to="765703076" priority="-1" type="railway.rail" spreadType="center" shape="386.72,955.40 394.77,957.72 402.98,959.90 415.95,962.73 424.86,964.99 432.90,967.29 440.21,969.65 449.23,973.00 462.73,978.75 476.25,985.47 483.95,989.88 491.65,994.58 502.97,1002.35 513.61,1010.35 525.49,1020.39 533.82,1028.63 542.22,1037.29 548.59,1044.73 554.64,1052.51 559.51,1059.13 564.79,1067.09 570.57,1076.59 577.38,1089.23 588.51,1112.94 607.74,1154.40 652.56,1250.56 666.88,1282.03 681.26,1312.83 687.14,1324.80 692.14,1334.01 699.30,1346.40 705.82,1357.03 714.32,1370.62 720.21,1380.52 731.91,1399.58">
        <lane id="61284120_0" index="0" allow="rail_electric" speed="83.33" length="585.96" shape="388.18,955.82 394.77,957.72 402.98,959.90 415.95,962.73 424.86,964.99 432.90,967.29 440.21,969.65 449.23,973.00 462.73,978.75 476.25,985.47 483.95,989.88 491.65,994.58 502.97,1002.35 513.61,1010.35 525.49,1020.39 533.82,1028.63 542.22,1037.29 548.59,1044.73 554.64,1052.51 559.51,1059.13 564.79,1067.09 570.57,1076.59 577.38,1089.23 588.51,1112.94 607.74,1154.40 652.56,1250.56 666.88,1282.03 681.26,1312.83 687.14,1324.80 692.14,1334.01 699.30,1346.40 705.82,1357.03 714.32,1370.62 720.21,1380.52 731.11,1398.27"/>
    </edge>
    <edge id="61284122" from="765703090" to="721437426" priority="-1" type="highway.path" shape="546.88,998.44 560.64,985.30 555.35,929.73 539.59,926.31 524.40,925.10 512.07,929.25 497.44,926.89 492.02,915.18 447.78,908.66 415.12,903.72 385.60,903.53 355.32,900.70 318.30,893.45 287.63,888.11 267.44,892.82">
        <lane id="61284122_0" index="0" allow="pedestrian" speed="2.78" length="364.59" shape="550.19,997.49 562.31,985.92 556.83,928.41 539.82,924.72 524.20,923.48 511.93,927.61 498.53,925.45 493.11,913.72 448.02,907.08 415.25,902.12 385.68,901.93 355.55,899.11 318.59,891.88 287.58,886.48 277.97,888.72"/>
    </edge>
    <edge id="61734682#0" from="769233907" to="26153672" priority="-1" type="highway.secondary" spreadType="center" shape="1391.78,894.47 1363.46,891.79 1335.05,887.47">
        <lane id="61734682#0_0" index="0" allow="pedestrian" speed="13.89" length="57.02" width="2.00" shape="1392.09,891.29 1363.85,888.61 1335.68,884.33"/>
        <lane id="61734682#0_1" index="1" disallow="pedestrian" speed="13.89" length="57.02" shape="1391.84,893.88 1363.54,891.19 1335.29,886.90"/>
        <lane id="61734682#0_2" index="2" disallow="pedestrian" speed="13.89" length="57.02" shape="1391.54,897.06 1363.14,894.37 1334.81,890.06"/>
    </edge>
    <edge id="61734682#1" from="26153672" to="cluster_269964112_269964114" priority="-1" type="highway.secondary" spreadType="center" shape="1335.11,887.48 1290.61,878.09 1268.75,872.71 1247.92,866.95 1217.47,857.75 1188.08,847.18 1131.90,824.92 1107.52,814.93 1096.96,810.68 1078.92,803.26 1023.93,781.15 866.40,717.67">
        <lane id="61734682#1_0" index="0" allow="pedestrian" speed="13.89" length="492.38" width="2.00" shape="1335.62,884.32 1291.33,874.97 1269.56,869.62 1248.81,863.88 1218.48,854.71 1189.21,844.19 1133.10,821.95 1108.72,811.97 1098.16,807.72 1080.12,800.30 1025.13,778.18 873.98,717.27"/>
        <lane id="61734682#1_1" index="1" disallow="pedestrian" speed="13.89" length="492.38" shape="1335.08,886.86 1290.75,877.51 1268.90,872.13 1248.08,866.37 1217.66,857.18 1188.30,846.62 1132.13,824.37 1107.74,814.38 1097.18,810.13 1079.14,802.71 1024.16,780.60 872.95,719.66"/>
        <lane id="61734682#1_2" index="2" disallow="pedestrian" speed="13.89" length="492.38" shape="1334.42,889.99 1290.03,880.63 1268.10,875.23 1247.20,869.45 1216.66,860.22 1187.16,849.62 1130.93,827.33 1106.54,817.34 1095.98,813.09 1077.94,805.67 1022.96,783.56 871.69,722.60"/>
    </edge>
    <edge id="61734682#2" from="cluster_269964112_269964114" to="440696683" priority="-1" type="highway.secondary" spreadType="center" shape="866.41,717.67 830.35,703.05">
        <lane id="61734682#2_0" index="0" allow="pedestrian" speed="13.89" length="26.08" width="2.00" shape="860.40,711.78 836.23,701.99"/>
        <lane id="61734682#2_1" index="1" disallow="pedestrian" speed="13.89" length="26.08" shape="859.42,714.19 835.25,704.40"/>
        <lane id="61734682#2_2" index="2" disallow="pedestrian" speed="13.89" length="26.08" shape="858.22,717.16 834.05,707.36"/>
    </edge>
    <edge id="61734682#3" from="440696683" to="1778997188" priority="-1" type="highway.secondary" spreadType="center" shape="830.33,703.05 792.98,688.55 753.27,673.79">
        <lane id="61734682#3_0" index="0" allow="pedestrian" speed="13.89" length="77.89" width="2.00" shape="827.36,698.46 794.11,685.55 754.50,670.84"/>
        <lane id="61734682#3_1" index="1" disallow="pedestrian" speed="13.89" length="77.89" shape="826.42,700.89 793.19,687.98 753.60,673.27"/>
        <lane id="61734682#3_2" index="2" disallow="pedestrian" speed="13.89" length="77.89" shape="825.27,703.87 792.05,690.98 752.48,676.27"/>
    </edge>
    <edge id="64797654#0" from="28201776" to="1713349266" priority="-1" type="railway.tram" spreadType="center" shape="661.26,258.89 741.93,317.21 761.15,331.10">
        <lane id="64797654#0_0" index="0" allow="rail_urban" speed="27.78" length="123.26" shape="660.32,260.19 740.99,318.51 760.21,332.40"/>
        <lane id="64797654#0_1" index="1" allow="rail_urban" speed="27.78" length="123.26" shape="662.20,257.59 742.87,315.91 762.09,329.80"/>
    </edge>
    <edge id="64797654#1" from="1713349266" to="26193288" priority="-1" type="railway.tram" spreadType="center" shape="761.15,331.10 767.46,335.66 770.90,338.15">
        <lane id="64797654#1_0" index="0" allow="rail_urban" speed="27.78" length="8.15" shape="760.21,332.40 766.52,336.96 766.82,337.17"/>
        <lane id="64797654#1_1" index="1" allow="rail_urban" speed="27.78" length="8.15" shape="762.09,329.80 768.40,334.36 768.70,334.58"/>
    </edge>
    <edge id="64797654#10" from="266777507" to="36745051" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#10_0" index="0" allow="rail_urban" speed="27.78" length="2.13" shape="1135.39,610.95 1137.18,612.11"/>
        <lane id="64797654#10_1" index="1" allow="rail_urban" speed="27.78" length="2.13" shape="1137.13,608.26 1138.92,609.43"/>
    </edge>
    <edge id="64797654#11" from="36745051" to="27557121" priority="-1" type="railway.tram" spreadType="center" shape="1139.30,611.58 1176.35,636.54 1225.13,665.73 1270.83,688.82 1274.21,690.68 1324.83,715.78 1361.88,730.99 1421.00,754.30 1485.54,777.72 1574.03,812.05">
        <lane id="64797654#11_0" index="0" allow="rail_urban" speed="27.78" length="478.76" shape="1139.64,613.74 1175.49,637.89 1224.36,667.13 1270.08,690.24 1273.47,692.10 1324.17,717.24 1361.28,732.47 1420.43,755.80 1484.98,779.22 1573.45,813.54"/>
        <lane id="64797654#11_1" index="1" allow="rail_urban" speed="27.78" length="478.76" shape="1141.43,611.09 1177.21,635.19 1225.90,664.33 1271.58,687.40 1274.95,689.26 1325.49,714.32 1362.48,729.51 1421.57,752.80 1486.10,776.22 1574.61,810.56"/>
    </edge>
    <edge id="64797654#2" from="26193288" to="27557127" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#2_0" index="0" allow="rail_urban" speed="27.78" length="0.20" shape="776.08,343.80 776.24,343.92"/>
        <lane id="64797654#2_1" index="1" allow="rail_urban" speed="27.78" length="0.20" shape="777.93,341.19 778.10,341.31"/>
    </edge>
    <edge id="64797654#3" from="27557127" to="378917495" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#3_0" index="0" allow="rail_urban" speed="27.78" length="16.96" shape="785.88,350.82 799.66,360.71"/>
        <lane id="64797654#3_1" index="1" allow="rail_urban" speed="27.78" length="16.96" shape="787.75,348.22 801.52,358.11"/>
    </edge>
    <edge id="64797654#4" from="378917495" to="59824154" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#4_0" index="0" allow="rail_urban" speed="27.78" length="15.75" shape="801.83,362.38 814.08,372.29"/>
        <lane id="64797654#4_1" index="1" allow="rail_urban" speed="27.78" length="15.75" shape="803.85,359.89 816.09,369.80"/>
    </edge>
    <edge id="64797654#5" from="59824154" to="1771199559" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#5_0" index="0" allow="rail_urban" speed="27.78" length="147.73" shape="816.41,374.18 931.12,467.26"/>
        <lane id="64797654#5_1" index="1" allow="rail_urban" speed="27.78" length="147.73" shape="818.42,371.69 933.13,464.78"/>
    </edge>
    <edge id="64797654#6" from="1771199559" to="269964113" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#6_0" index="0" allow="rail_urban" speed="27.78" length="3.16" shape="942.05,476.44 944.43,478.52"/>
        <lane id="64797654#6_1" index="1" allow="rail_urban" speed="27.78" length="3.16" shape="944.16,474.03 946.54,476.12"/>
    </edge>
    <edge id="64797654#7" from="269964113" to="480440288" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#7_0" index="0" allow="rail_urban" speed="27.78" length="50.11" shape="955.72,487.65 995.51,518.11"/>
        <lane id="64797654#7_1" index="1" allow="rail_urban" speed="27.78" length="50.11" shape="957.67,485.11 997.46,515.57"/>
    </edge>
    <edge id="64797654#8" from="480440288" to="59824195" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#8_0" index="0" allow="rail_urban" speed="27.78" length="30.68" shape="997.92,519.92 1022.62,538.13"/>
        <lane id="64797654#8_1" index="1" allow="rail_urban" speed="27.78" length="30.68" shape="999.82,517.35 1024.52,535.55"/>
    </edge>
    <edge id="64797654#9" from="59824195" to="266777507" priority="-1" type="railway.tram" spreadType="center">
        <lane id="64797654#9_0" index="0" allow="rail_urban" speed="27.78" length="128.34" shape="1025.01,539.77 1132.87,609.32"/>
        <lane id="64797654#9_1" index="1" allow="rail_urban" speed="27.78" length="128.34" shape="1026.75,537.09 1134.61,606.63"/>
    </edge>
    <edge id="66654719#0" from="806386164" to="853135513" priority="-1" type="highway.footway">
        <lane id="66654719#0_0" index="0" allow="pedestrian" speed="8.33" length="1.05" shape="338.11,527.35 338.14,528.40"/>
    </edge>
    <edge id="66654719#1" from="853135513" to="513585702" priority="-1" type="highway.footway" shape="339.86,532.42 340.35,548.22 309.18,549.17 271.84,550.32 249.78,553.38">
        <lane id="66654719#1_0" index="0" allow="pedestrian" speed="8.33" length="98.10" shape="338.43,537.96 338.70,546.67 309.13,547.57 271.71,548.72 249.56,551.80"/>
    </edge>
    <edge id="71763552" from="853135507" to="853135516" priority="-1" type="highway.footway">
        <lane id="71763552_0" index="0" allow="pedestrian" speed="8.33" length="14.81" shape="344.81,534.83 359.57,533.75"/>
    </edge>
    <edge id="71763553" from="853135513" to="853135507" priority="-1" type="highway.footway">
        <lane id="71763553_0" index="0" allow="pedestrian" speed="8.33" length="0.20" shape="344.16,534.87 344.35,534.90"/>
    </edge>
    <edge id="7745711#0" from="26154200" to="62004677" priority="-1" type="highway.residential" spreadType="center" shape="703.91,530.56 693.30,527.86 657.62,523.21">
        <lane id="7745711#0_0" index="0" allow="pedestrian" speed="8.33" length="36.26" width="2.00" shape="697.16,527.19 693.60,526.28 661.13,522.05"/>
        <lane id="7745711#0_1" index="1" disallow="pedestrian" speed="8.33" length="36.26" shape="696.51,529.71 693.11,528.84 660.79,524.63"/>
    </edge>
    <edge id="7745711#1" from="62004677" to="264778811" priority="-1" type="highway.residential" spreadType="center" shape="657.55,523.20 585.85,518.86">
        <lane id="7745711#1_0" index="0" allow="pedestrian" speed="8.33" length="62.39" width="2.00" shape="652.91,521.32 590.64,517.55"/>
        <lane id="7745711#1_1" index="1" disallow="pedestrian" speed="8.33" length="62.39" shape="652.75,523.91 590.48,520.14"/>
    </edge>
    <edge id="7745711#2" from="264778811" to="276419026" priority="-1" type="highway.residential" spreadType="center" shape="585.81,518.86 545.86,518.02">
        <lane id="7745711#2_0" index="0" allow="pedestrian" speed="8.33" length="28.44" width="2.00" shape="581.28,517.16 552.85,516.57"/>
        <lane id="7745711#2_1" index="1" disallow="pedestrian" speed="8.33" length="28.44" shape="581.23,519.76 552.80,519.17"/>
    </edge>
    <edge id="7745716#0" from="35651461" to="634580664" priority="-1" type="highway.residential" spreadType="center" shape="544.78,502.28 520.02,502.65">
        <lane id="7745716#0_0" index="0" allow="pedestrian" speed="8.33" length="12.82" width="2.00" shape="537.35,500.79 524.54,500.98"/>
        <lane id="7745716#0_1" index="1" disallow="pedestrian" speed="8.33" length="12.82" shape="537.39,503.39 524.58,503.58"/>
    </edge>
    <edge id="7745716#1" from="634580664" to="270703437" priority="-1" type="highway.residential" spreadType="center" shape="520.00,502.65 486.82,503.59 445.88,504.75">
        <lane id="7745716#1_0" index="0" allow="pedestrian" speed="8.33" length="64.82" width="2.00" shape="515.05,501.19 486.78,501.99 450.25,503.03"/>
        <lane id="7745716#1_1" index="1" disallow="pedestrian" speed="8.33" length="64.82" shape="515.12,503.79 486.85,504.59 450.33,505.62"/>
    </edge>
    <edge id="7745716#2" from="270703437" to="270703391" priority="-1" type="highway.residential" spreadType="center" shape="445.90,504.75 432.87,504.94">
        <lane id="7745716#2_0" index="0" allow="pedestrian" speed="8.33" length="3.50" width="2.00" shape="440.82,503.22 437.31,503.28"/>
        <lane id="7745716#2_1" index="1" disallow="pedestrian" speed="8.33" length="3.50" shape="440.85,505.82 437.35,505.87"/>
    </edge>
    <edge id="7745716#3" from="270703391" to="634580663" priority="-1" type="highway.residential" spreadType="center" shape="432.84,504.94 381.27,507.05">
        <lane id="7745716#3_0" index="0" allow="pedestrian" speed="8.33" length="41.91" width="2.00" shape="427.93,503.54 386.06,505.25"/>
        <lane id="7745716#3_1" index="1" disallow="pedestrian" speed="8.33" length="41.91" shape="428.04,506.14 386.16,507.85"/>
    </edge>
    <edge id="7745716#4" from="634580663" to="296893556" priority="-1" type="highway.residential" spreadType="center" shape="381.29,507.05 376.53,507.14">
        <lane id="7745716#4_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="379.28,505.49 379.08,505.49"/>
        <lane id="7745716#4_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" shape="379.33,508.09 379.13,508.09"/>
    </edge>
    <edge id="7745716#5" from="296893556" to="289047648" priority="-1" type="highway.residential" spreadType="center" shape="376.54,507.14 359.73,507.29">
        <lane id="7745716#5_0" index="0" allow="pedestrian" speed="8.33" length="7.10" width="2.00" shape="372.14,505.58 365.04,505.64"/>
        <lane id="7745716#5_1" index="1" disallow="pedestrian" speed="8.33" length="7.10" shape="372.17,508.18 365.07,508.24"/>
    </edge>
    <edge id="7745716#6" from="289047648" to="59612368" priority="-1" type="highway.residential" spreadType="center" shape="359.70,507.29 307.16,509.17 302.76,509.06 281.80,509.99 240.73,511.15 194.30,512.08">
        <lane id="7745716#6_0" index="0" allow="pedestrian" speed="8.33" length="161.10" width="2.00" shape="355.27,505.85 307.16,507.57 302.74,507.46 281.75,508.39 240.69,509.55 194.27,510.48"/>
        <lane id="7745716#6_1" index="1" disallow="pedestrian" speed="8.33" length="161.10" shape="355.36,508.45 307.17,510.17 302.77,510.06 281.84,510.99 240.75,512.15 194.32,513.08"/>
    </edge>
    <edge id="7782975#0" from="26189946" to="293696357" priority="-1" type="highway.residential" shape="1156.05,1079.29 1023.57,1035.41 978.17,1018.85 923.98,996.09">
        <lane id="7782975#0_0" index="0" allow="pedestrian" speed="8.33" length="242.01" width="2.00" shape="1157.37,1075.30 1024.95,1031.44 979.70,1014.94 929.69,993.93"/>
        <lane id="7782975#0_1" index="1" disallow="pedestrian" speed="8.33" length="242.01" shape="1156.55,1077.77 1024.10,1033.90 978.75,1017.36 928.68,996.33"/>
    </edge>
    <edge id="7782975#1" from="293696357" to="667901709" priority="-1" type="highway.residential">
        <lane id="7782975#1_0" index="0" allow="pedestrian" speed="8.33" length="0.33" width="2.00" shape="920.98,990.51 920.67,990.40"/>
        <lane id="7782975#1_1" index="1" disallow="pedestrian" speed="8.33" length="0.33" shape="920.08,992.95 919.77,992.84"/>
    </edge>
    <edge id="7782975#2" from="667901709" to="269964106" priority="-1" type="highway.residential" shape="914.71,992.68 796.17,953.16 787.33,952.59">
        <lane id="7782975#2_0" index="0" allow="pedestrian" speed="8.33" length="121.25" width="2.00" shape="911.83,987.29 796.98,949.00 796.46,948.97"/>
        <lane id="7782975#2_1" index="1" disallow="pedestrian" speed="8.33" length="121.25" shape="911.01,989.76 796.48,951.58 796.28,951.56"/>
    </edge>
    <edge id="7782975#3" from="269964106" to="26189950" priority="-1" type="highway.residential" shape="787.33,952.59 777.83,951.73 768.89,951.39 760.19,952.68 754.24,953.73">
        <lane id="7782975#3_0" index="0" allow="pedestrian" speed="8.33" length="23.27" width="2.00" shape="779.36,947.65 778.10,947.54 768.66,947.18 759.52,948.53 755.92,949.17"/>
        <lane id="7782975#3_1" index="1" disallow="pedestrian" speed="8.33" length="23.27" shape="779.13,950.24 777.93,950.13 768.80,949.79 759.93,951.10 756.37,951.73"/>
    </edge>
    <edge id="7782975#4" from="26189950" to="53251264" priority="-1" type="highway.residential" shape="754.24,953.73 747.06,955.54 740.22,958.18 648.59,997.37">
        <lane id="7782975#4_0" index="0" allow="pedestrian" speed="8.33" length="102.33" width="2.00" shape="746.27,951.41 745.79,951.53 738.64,954.29 651.87,991.40"/>
        <lane id="7782975#4_1" index="1" disallow="pedestrian" speed="8.33" length="102.33" shape="746.91,953.93 746.57,954.01 739.62,956.70 652.90,993.79"/>
    </edge>
    <edge id="8013387" from="34677731" to="34677738" priority="-1" type="highway.residential">
        <lane id="8013387_0" index="0" allow="pedestrian" speed="8.33" length="58.18" width="2.00" shape="388.87,388.21 398.79,330.89"/>
        <lane id="8013387_1" index="1" disallow="pedestrian" speed="8.33" length="58.18" shape="386.31,387.77 396.23,330.44"/>
    </edge>
    <edge id="8034799#0" from="34677652" to="1476473564" priority="-1" type="highway.residential">
        <lane id="8034799#0_0" index="0" allow="pedestrian" speed="8.33" length="16.77" width="2.00" shape="585.82,848.89 580.10,833.12"/>
        <lane id="8034799#0_1" index="1" disallow="pedestrian" speed="8.33" length="16.77" shape="583.37,849.77 577.66,834.00"/>
    </edge>
    <edge id="8034799#1" from="1476473564" to="1476473559" priority="-1" type="highway.residential">
        <lane id="8034799#1_0" index="0" allow="pedestrian" speed="8.33" length="8.76" width="2.00" shape="576.72,823.86 573.67,815.65"/>
        <lane id="8034799#1_1" index="1" disallow="pedestrian" speed="8.33" length="8.76" shape="574.29,824.76 571.24,816.55"/>
    </edge>
    <edge id="8034799#2" from="1476473559" to="1835408176" priority="-1" type="highway.residential">
        <lane id="8034799#2_0" index="0" allow="pedestrian" speed="8.33" length="0.20" width="2.00" shape="570.51,806.81 570.45,806.61"/>
        <lane id="8034799#2_1" index="1" disallow="pedestrian" speed="8.33" length="0.20" shape="568.04,807.59 567.97,807.40"/>
    </edge>
    <edge id="8034799#3" from="1835408176" to="34677659" priority="-1" type="highway.residential">
        <lane id="8034799#3_0" index="0" allow="pedestrian" speed="8.33" length="25.78" width="2.00" shape="567.69,797.92 559.90,773.34"/>
        <lane id="8034799#3_1" index="1" disallow="pedestrian" speed="8.33" length="25.78" shape="565.21,798.70 557.43,774.13"/>
    </edge>
    <edge id="8034799#4" from="34677659" to="1367507447" priority="-1" type="highway.residential">
        <lane id="8034799#4_0" index="0" allow="pedestrian" speed="8.33" length="84.87" width="2.00" shape="558.42,766.54 555.07,681.74"/>
        <lane id="8034799#4_1" index="1" disallow="pedestrian" speed="8.33" length="84.87" shape="555.82,766.64 552.47,681.84"/>
    </edge>
    <edge id="8034799#5" from="1367507447" to="467011002" priority="-1" type="highway.residential">
        <lane id="8034799#5_0" index="0" allow="pedestrian" speed="8.33" length="5.87" width="2.00" shape="554.70,672.35 554.47,666.48"/>
        <lane id="8034799#5_1" index="1" disallow="pedestrian" speed="8.33" length="5.87" shape="552.10,672.45 551.87,666.58"/>
    </edge>
    <edge id="8034799#6" from="467011002" to="cluster_26153656_34673725" priority="-1" type="highway.residential" shape="550.07,661.50 549.09,632.18">
        <lane id="8034799#6_0" index="0" allow="pedestrian" speed="8.33" length="25.03" width="2.00" shape="554.12,657.06 553.29,632.04"/>
        <lane id="8034799#6_1" index="1" disallow="pedestrian" speed="8.33" length="25.03" shape="551.53,657.15 550.69,632.13"/>
    </edge>
    <edge id="9363503#0" from="70936994" to="1356130740" priority="-1" type="highway.residential" spreadType="center" shape="671.52,441.12 662.62,490.27">
        <lane id="9363503#0_0" index="0" allow="pedestrian" speed="8.33" length="38.48" width="2.00" shape="668.69,447.74 661.83,485.61"/>
        <lane id="9363503#0_1" index="1" disallow="pedestrian" speed="8.33" length="38.48" shape="671.25,448.21 664.39,486.07"/>
    </edge>
    <edge id="9363503#1" from="1356130740" to="62004677" priority="-1" type="highway.residential" spreadType="center" shape="662.62,490.27 656.51,524.02">
        <lane id="9363503#1_0" index="0" allow="pedestrian" speed="8.33" length="24.10" width="2.00" shape="660.16,494.88 655.86,518.59"/>
        <lane id="9363503#1_1" index="1" disallow="pedestrian" speed="8.33" length="24.10" shape="662.72,495.34 658.42,519.05"/>
    </edge>

    <tlLogic id="cluster_104171179_28142770_28298581_28298587" type="static" programID="0" offset="0">
        <phase duration="42" state="GGGggrrrrrGGGggrrrrr"/>
        <phase duration="3"  state="yyyyyrrrrryyyyyrrrrr"/>
        <phase duration="42" state="rrrrrGGGggrrrrrGGGgg"/>
        <phase duration="3"  state="rrrrryyyyyrrrrryyyyy"/>
    </tlLogic>

    <junction id="1192507866" type="priority" x="524.78" y="788.12" incLanes="26384298_0 -103268088#0_0" intLanes=":1192507866_0_0 :1192507866_1_0" shape="521.86,786.78 527.90,788.88 521.57,787.96 521.64,787.51 521.67,787.36 521.71,787.21 521.77,787.03">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1356130726" type="dead_end" x="653.35" y="489.29" incLanes="121068765_0" intLanes="" shape="653.35,489.29 653.72,486.11 653.35,489.29"/>
    <junction id="1356130728" type="priority" x="588.42" y="622.10" incLanes="-121068764_0 23209601#3_0 23209601#3_1 23209601#3_2" intLanes=":1356130728_0_0 :1356130728_1_0 :1356130728_2_0 :1356130728_2_1 :1356130728_4_0" shape="585.33,617.33 591.73,617.47 591.87,618.40 592.07,618.74 592.36,618.99 592.73,619.15 593.19,619.23 592.59,627.61 583.60,627.19 583.80,618.79 584.63,618.64 584.93,618.44 585.14,618.16 585.28,617.78">
        <request index="0" response="11100" foes="11100" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="00001" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00011" cont="0"/>
    </junction>
    <junction id="1356130740" type="priority" x="663.60" y="490.45" incLanes="9363503#0_0 9363503#0_1 -121068765_0" intLanes=":1356130740_0_0" shape="660.85,485.43 665.97,486.36 664.29,495.62 659.17,494.70 659.16,493.86 659.00,493.55 658.75,493.31 658.40,493.14 657.95,493.05 658.63,486.69 659.75,486.65 660.16,486.49 660.48,486.23 660.71,485.88">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130749" type="priority" x="592.31" y="579.49" incLanes="121068764_0" intLanes=":1356130749_0_0" shape="592.31,579.49 595.51,579.65 592.31,579.49">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130757" type="priority" x="547.48" y="567.02" incLanes="-25363135#2_0 -25363135#2_1 -121068757_0 25363135#1_0 25363135#1_1 :1356130757_w1_0" intLanes=":1356130757_0_0 :1356130757_1_0 :1356130757_c0_0" shape="552.79,571.70 542.40,571.96 542.21,571.13 542.00,570.85 541.70,570.65 541.32,570.55 540.86,570.52 540.57,564.13 541.46,563.92 541.76,563.70 541.97,563.40 542.10,563.02 542.12,562.56 552.52,562.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1356130762" type="dead_end" x="529.40" y="567.93" incLanes="121068757_0" intLanes="" shape="529.40,567.93 529.21,564.74 529.40,567.93"/>
    <junction id="1356130767" type="priority" x="651.23" y="562.23" incLanes="-121068763_0" intLanes=":1356130767_0_0" shape="651.23,562.23 652.19,559.18 651.23,562.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356130769" type="priority" x="688.47" y="573.89" incLanes="29136063#0_0 29136063#0_1 29136063#0_2 121068763_0" intLanes=":1356130769_0_0 :1356130769_0_1 :1356130769_2_0 :1356130769_3_0 :1356130769_4_0" shape="686.98,568.50 694.90,571.30 691.68,580.24 683.79,577.35 683.92,576.52 683.82,576.18 683.62,575.90 683.30,575.67 682.88,575.49 684.79,569.38 685.79,569.52 686.18,569.43 686.52,569.23 686.78,568.92">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00000" foes="01000" cont="0"/>
        <request index="2" response="00000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00100" foes="00100" cont="0"/>
    </junction>
    <junction id="1356135510" type="priority" x="483.92" y="787.73" incLanes="121069898#1_0" intLanes=":1356135510_0_0" shape="483.92,787.73 487.07,788.29 483.92,787.73">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1356135514" type="priority" x="490.38" y="845.88" incLanes="-121069900_0 206498911#2_0 206498911#2_1 -206498911#3_0 -206498911#3_1 :1356135514_w2_0" intLanes=":1356135514_0_0 :1356135514_1_0 :1356135514_c0_0" shape="488.45,838.65 494.75,839.80 494.76,840.65 494.91,840.97 495.16,841.22 495.51,841.40 495.96,841.51 494.30,851.78 485.02,850.28 486.67,840.01 487.53,839.97 487.86,839.79 488.12,839.51 488.32,839.13">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1356135515" type="right_before_left" x="518.02" y="834.33" incLanes="103268088#0_0 -103268088#1_0 -121069898#0_0" intLanes=":1356135515_0_0 :1356135515_1_0 :1356135515_2_0 :1356135515_3_0 :1356135515_4_0 :1356135515_5_0 :1356135515_6_0 :1356135515_7_0 :1356135515_8_0" shape="515.53,829.23 521.86,830.16 520.51,839.45 514.17,838.53 514.13,837.68 513.96,837.37 513.71,837.12 513.35,836.94 512.91,836.84 513.80,830.50 514.67,830.45 514.99,830.29 515.24,830.03 515.42,829.68">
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
    <junction id="1356135516" type="priority" x="493.30" y="830.83" incLanes="121069898#0_0 121069900_0 -121069898#1_0" intLanes=":1356135516_0_0 :1356135516_1_0 :1356135516_2_0 :1356135516_3_0" shape="498.22,828.29 497.32,834.63 496.45,834.72 496.11,834.94 495.83,835.27 495.61,835.71 495.46,836.27 489.19,834.99 489.19,834.15 489.04,833.84 488.79,833.59 488.45,833.42 488.00,833.31 488.89,826.98">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="1367507446" type="priority" x="588.30" y="675.77" incLanes="122351619_0" intLanes=":1367507446_0_0" shape="588.30,675.77 588.42,678.97 588.30,675.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1367507447" type="priority" x="550.69" y="677.20" incLanes="-122351619_0 8034799#4_0 8034799#4_1 -8034799#5_0 -8034799#5_1 :1367507447_w0_0 :1367507447_w1_0 :1367507447_w2_0" intLanes=":1367507447_0_0 :1367507447_1_0 :1367507447_2_0 :1367507447_7_0 :1367507447_4_0 :1367507447_5_0 :1367507447_8_0 :1367507447_c0_0 :1367507447_c1_0 :1367507447_c2_0" shape="557.27,673.75 557.51,680.14 556.69,680.34 556.40,680.56 556.21,680.86 556.10,681.24 556.07,681.70 545.68,682.11 545.31,672.72 555.70,672.31 555.90,673.13 556.12,673.42 556.42,673.61 556.81,673.72">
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
    <junction id="1424270250" type="priority" x="794.43" y="932.55" incLanes="-38167738#1_0 -38167738#1_1 38167738#0_0 38167738#0_1 129013950_0 :1424270250_w1_0" intLanes=":1424270250_0_0 :1424270250_1_0 :1424270250_c0_0" shape="790.93,926.57 800.80,929.83 797.68,938.94 787.88,935.46 788.00,934.63 787.90,934.29 787.69,934.01 787.37,933.78 786.95,933.61 788.82,927.49 789.78,927.61 790.17,927.51 790.49,927.30 790.74,926.99">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1424270251" type="priority" x="723.67" y="910.95" incLanes="-129013950_0 26562389#1_0 -26562389#2_0" intLanes=":1424270251_0_0 :1424270251_1_0 :1424270251_2_0 :1424270251_3_0" shape="734.74,910.98 732.87,917.10 732.16,917.00 732.00,917.08 731.97,917.26 732.06,917.54 732.28,917.91 726.99,921.51 719.52,910.09 725.10,906.96 726.35,908.73 727.62,909.68 729.00,910.10 732.46,910.47">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="1424274807" type="priority" x="843.94" y="782.71" incLanes="-38167738#7_0 -38167738#7_1 -129014453_0 38167738#6_0 38167738#6_1 :1424274807_w1_0 :1424274807_w2_0 :1424274807_w0_0" intLanes=":1424274807_0_0 :1424274807_7_0 :1424274807_2_0 :1424274807_3_0 :1424274807_4_0 :1424274807_8_0 :1424274807_6_0 :1424274807_c0_0 :1424274807_c1_0 :1424274807_c2_0" shape="840.40,776.74 850.30,779.94 850.22,780.79 850.34,781.14 850.57,781.45 850.92,781.70 851.38,781.90 849.28,787.95 848.45,787.83 848.11,787.94 847.82,788.15 847.58,788.46 847.40,788.88 837.51,785.67">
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
    <junction id="1424274808" type="priority" x="890.87" y="768.77" incLanes="129014453_0" intLanes=":1424274808_0_0" shape="890.87,768.77 893.92,769.74 890.87,768.77">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1476473555" type="priority" x="598.28" y="828.55" incLanes="134220302_0" intLanes=":1476473555_0_0" shape="598.28,828.55 598.21,831.75 598.28,828.55">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1476473559" type="priority" x="567.27" y="810.47" incLanes="-134220300_0 8034799#1_0 8034799#1_1 -8034799#2_0 -8034799#2_1 :1476473559_w0_0 :1476473559_w1_0 :1476473559_w2_0" intLanes=":1476473559_0_0 :1476473559_1_0 :1476473559_2_0 :1476473559_7_0 :1476473559_4_0 :1476473559_5_0 :1476473559_8_0 :1476473559_c0_0 :1476473559_c1_0 :1476473559_c2_0" shape="575.80,807.55 575.59,813.94 574.81,814.07 574.59,814.26 574.49,814.52 574.49,814.87 574.61,815.30 564.86,818.92 561.39,809.13 571.30,805.99 572.00,806.79 572.65,807.09 573.50,807.31 574.55,807.47">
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
    <junction id="1476473561" type="priority" x="599.12" y="811.51" incLanes="134220300_0" intLanes=":1476473561_0_0" shape="599.12,811.51 599.02,814.71 599.12,811.51">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1476473564" type="priority" x="573.79" y="828.02" incLanes="-134220302_0 8034799#0_0 8034799#0_1 -8034799#1_0 -8034799#1_1 :1476473564_w0_0 :1476473564_w1_0 :1476473564_w2_0" intLanes=":1476473564_0_0 :1476473564_1_0 :1476473564_2_0 :1476473564_7_0 :1476473564_4_0 :1476473564_5_0 :1476473564_8_0 :1476473564_c0_0 :1476473564_c1_0 :1476473564_c2_0" shape="582.17,825.00 582.03,831.40 581.26,831.54 581.04,831.73 580.93,832.00 580.93,832.35 581.04,832.78 571.27,836.32 567.91,827.13 577.66,823.51 578.39,824.30 579.05,824.58 579.90,824.80 580.94,824.94">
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
    <junction id="1497216949" type="priority" x="1017.74" y="461.14" incLanes="136492644_0" intLanes=":1497216949_0_0" shape="1017.74,461.14 1016.15,463.92 1017.74,461.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1497216952" type="priority" x="1010.00" y="485.23" incLanes="-136492644_0" intLanes=":1497216952_0_0" shape="1010.00,485.23 1008.34,487.96 1010.00,485.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1713349266" type="priority" x="761.15" y="331.10" incLanes="64797654#0_0 64797654#0_1" intLanes=":1713349266_0_0 :1713349266_0_1" shape="763.02,328.51 759.28,333.69 763.02,328.51">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1757034233" type="priority" x="575.24" y="1048.19" incLanes="-22959383_0 -22959383_1" intLanes=":1757034233_0_0" shape="575.24,1048.19 570.68,1050.69 575.24,1048.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1771199559" type="priority" x="938.32" y="471.05" incLanes="-165574143_0 -165574143_1 -33049407#3_0 -33049407#3_1 33049407#2_0 33049407#2_1 64797654#5_0 64797654#5_1 :1771199559_w1_0" intLanes=":1771199559_0_0 :1771199559_1_0 :1771199559_2_0 :1771199559_3_0 :1771199559_17_0 :1771199559_5_0 :1771199559_6_0 :1771199559_18_0 :1771199559_8_0 :1771199559_9_0 :1771199559_10_0 :1771199559_11_0 :1771199559_12_0 :1771199559_13_0 :1771199559_13_1 :1771199559_15_0 :1771199559_16_0 :1771199559_c0_0" shape="937.99,461.53 946.89,466.90 946.02,468.77 945.87,469.56 945.90,470.25 946.12,470.83 946.53,471.32 939.68,479.15 928.85,470.06 935.40,461.98 936.38,462.49 936.82,462.50 937.24,462.34 937.63,462.02">
        <request index="0"  response="010000000000100000" foes="110000100000100000" cont="0"/>
        <request index="1"  response="001111011100100000" foes="101111011110100000" cont="0"/>
        <request index="2"  response="001110010001100000" foes="101110010011100000" cont="0"/>
        <request index="3"  response="001000010000010000" foes="101000010000010000" cont="0"/>
        <request index="4"  response="100000000000000000" foes="101000010000001000" cont="1"/>
        <request index="5"  response="000000000000000000" foes="011000110000000111" cont="0"/>
        <request index="6"  response="000110000000000000" foes="000110000000000100" cont="0"/>
        <request index="7"  response="000111001100000110" foes="000111001100000110" cont="1"/>
        <request index="8"  response="000001000000000000" foes="000001000010000010" cont="0"/>
        <request index="9"  response="000111000000000000" foes="000111000010000010" cont="0"/>
        <request index="10" response="101111000000110000" foes="101111000000111110" cont="0"/>
        <request index="11" response="011111000000100001" foes="011111000000100001" cont="0"/>
        <request index="12" response="000000000000000000" foes="000000111110000010" cont="0"/>
        <request index="13" response="000000000000000000" foes="000000111011000110" cont="0"/>
        <request index="14" response="000000000000000000" foes="000000111011000110" cont="0"/>
        <request index="15" response="100000000000110000" foes="100000110000111110" cont="0"/>
        <request index="16" response="000000000000100000" foes="000000100000100001" cont="0"/>
        <request index="17" response="000000000000001111" foes="001000010000011111" cont="0"/>
    </junction>
    <junction id="1778997184" type="priority" x="697.40" y="583.69" incLanes="166445406_0 166445406_1 166445406_2" intLanes=":1778997184_0_0 :1778997184_0_1" shape="692.50,581.94 700.49,584.53 700.38,584.87 692.43,582.15">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1778997188" type="priority" x="752.92" y="674.73" incLanes="61734682#3_0 61734682#3_1 61734682#3_2" intLanes=":1778997188_0_0 :1778997188_0_1" shape="754.85,669.90 751.92,677.77 751.76,677.72 754.48,669.77">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="1797730557" type="dead_end" x="66.88" y="612.94" incLanes="" intLanes="" shape="67.17,609.75 66.41,618.12"/>
    <junction id="1835408176" type="priority" x="564.69" y="802.34" incLanes="-25952467_0 8034799#2_0 8034799#2_1 -8034799#3_0 -8034799#3_1 :1835408176_w1_0" intLanes=":1835408176_0_0 :1835408176_1_0 :1835408176_c0_0" shape="572.48,798.97 572.62,805.37 571.83,805.54 571.61,805.75 571.49,806.03 571.47,806.39 571.57,806.83 561.66,809.98 558.73,800.76 568.65,797.61 569.27,798.40 569.83,798.67 570.55,798.85 571.43,798.95">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="1881108785" type="dead_end" x="671.96" y="341.67" incLanes="-177688397_0" intLanes="" shape="671.96,341.67 672.73,344.78 671.96,341.67"/>
    <junction id="1881838954" type="priority" x="305.94" y="936.18" incLanes="23335805#2_0" intLanes=":1881838954_0_0" shape="306.28,934.61 305.88,937.78 305.63,937.76 305.97,934.57">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="1881881963" type="dead_end" x="16.05" y="905.57" incLanes="23335805#3_0" intLanes="" shape="16.20,903.98 15.90,907.16"/>
    <junction id="1894312954" type="priority" x="360.79" y="511.65" incLanes="-26384275#1_0 179093197_0 26384275#0_0" intLanes=":1894312954_0_0 :1894312954_1_0 :1894312954_2_0 :1894312954_3_0" shape="364.83,515.01 358.58,516.42 358.07,515.62 357.58,515.35 356.95,515.17 356.17,515.07 355.24,515.07 354.99,508.67 356.04,507.18 362.15,505.28">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="21613360" type="priority" x="185.65" y="632.21" incLanes="30425847#3_0 30425847#3_1 30425847#3_2" intLanes=":21613360_0_0 :21613360_0_1" shape="186.24,627.04 185.53,635.41 185.21,635.38 185.96,627.02">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="247378375" type="priority" x="550.29" y="1085.68" incLanes="-25068700_0 -25068700_1" intLanes=":247378375_0_0" shape="550.29,1085.68 545.09,1085.68 550.29,1085.68">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="247378385" type="priority" x="561.16" y="857.20" incLanes="206498911#0_0 206498911#0_1 22959383_0 22959383_1 -206498911#1_0 -206498911#1_1 :247378385_w1_0 :247378385_w0_0" intLanes=":247378385_0_0 :247378385_1_0 :247378385_2_0 :247378385_9_0 :247378385_4_0 :247378385_5_0 :247378385_6_0 :247378385_7_0 :247378385_8_0 :247378385_c0_0 :247378385_c1_0" shape="570.13,853.05 568.87,863.38 567.79,863.46 567.43,863.69 567.18,864.05 567.06,864.52 567.06,865.13 556.70,866.01 556.27,863.58 555.92,862.70 555.49,862.04 554.96,861.60 554.35,861.38 555.98,851.11">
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
    <junction id="260700116" type="dead_end" x="637.38" y="371.69" incLanes="177688397_0 -24038475#1_0 24038475#0_0 -177688392_0" intLanes="" shape="639.64,367.37 641.34,374.17 640.43,374.63 640.03,375.06 639.66,375.62 639.33,376.32 639.03,377.15 632.92,375.25 632.40,374.22 631.53,373.65 630.24,373.04 628.55,372.40 626.44,371.72 628.30,365.59 629.14,365.67 629.47,365.56 629.73,365.33 629.94,365.00 630.09,364.57 638.19,358.16"/>
    <junction id="260700545" type="right_before_left" x="527.28" y="780.93" incLanes="24038534#0_0 -26384298_0 -24038534#1_0" intLanes=":260700545_0_0 :260700545_1_0 :260700545_2_0 :260700545_3_0 :260700545_4_0 :260700545_5_0 :260700545_6_0 :260700545_7_0 :260700545_8_0" shape="528.76,776.85 531.22,782.76 530.32,783.45 529.89,784.02 529.48,784.74 529.07,785.61 528.69,786.63 522.64,784.53 522.75,783.70 522.65,783.37 522.44,783.09 522.12,782.88 521.69,782.72 523.38,776.54 525.38,777.17 526.11,777.35 526.84,777.39 527.68,777.24">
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
    <junction id="260700546" type="priority" x="515.74" y="849.98" incLanes="103268088#1_0 206498911#1_0 206498911#1_1 -206498911#2_0 -206498911#2_1 :260700546_w0_0 :260700546_w1_0 :260700546_w2_0" intLanes=":260700546_0_0 :260700546_1_0 :260700546_2_0 :260700546_7_0 :260700546_4_0 :260700546_5_0 :260700546_8_0 :260700546_c0_0 :260700546_c1_0 :260700546_c2_0" shape="513.55,842.84 519.88,843.76 519.92,844.66 520.08,845.00 520.33,845.27 520.69,845.46 521.13,845.57 519.50,855.84 510.19,854.35 511.85,844.08 512.70,844.05 513.01,843.89 513.26,843.64 513.44,843.29">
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
    <junction id="26153672" type="priority" x="1334.90" y="888.46" incLanes="61734682#0_0 61734682#0_1 61734682#0_2" intLanes=":26153672_0_0 :26153672_0_1" shape="1335.83,883.34 1334.57,891.65 1334.09,891.56">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="26153898" type="priority" x="170.34" y="794.19" incLanes="206498911#3_0 206498911#3_1" intLanes=":26153898_0_0" shape="170.34,794.19 171.17,789.06 170.34,794.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26154191" type="priority" x="541.44" y="187.75" incLanes="-33070760#0_0 -33070760#0_1" intLanes=":26154191_0_0" shape="541.44,187.75 545.53,190.96 541.44,187.75">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26154200" type="priority" x="703.66" y="531.53" incLanes="29136063#1_0 29136063#1_1 29136063#1_2 :26154200_w0_0" intLanes=":26154200_0_0 :26154200_0_1 :26154200_2_0 :26154200_c0_0" shape="703.09,523.56 711.01,526.37 706.53,538.87 698.63,536.01 698.96,533.81 698.69,532.94 698.12,532.23 697.27,531.66 696.12,531.26 697.40,526.22 699.97,526.42 701.00,526.11 701.87,525.53 702.56,524.68">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0000" foes="1000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0011" foes="0011" cont="0"/>
    </junction>
    <junction id="26155586" type="priority" x="619.35" y="917.75" incLanes="206498903_0 206498903_1 206498903_2 108892340#1_0 108892340#1_1 :26155586_w0_0 :26155586_w1_0 :26155586_w2_0" intLanes=":26155586_0_0 :26155586_1_0 :26155586_1_1 :26155586_c0_0 :26155586_c1_0 :26155586_c2_0" shape="612.47,914.62 625.77,914.76 625.47,916.76 625.24,917.45 625.06,918.14 625.00,918.98 625.15,920.10 614.97,922.22 614.08,919.39 613.62,918.43 613.19,917.48 612.80,916.29">
        <request index="0" response="000000" foes="110110" cont="0"/>
        <request index="1" response="000001" foes="101001" cont="0"/>
        <request index="2" response="000001" foes="101001" cont="0"/>
        <request index="3" response="000110" foes="000110" cont="0"/>
        <request index="4" response="000001" foes="000001" cont="0"/>
        <request index="5" response="000111" foes="000111" cont="0"/>
    </junction>
    <junction id="26189946" type="priority" x="1156.05" y="1079.29" incLanes="-7782975#0_0 -7782975#0_1" intLanes=":26189946_0_0" shape="1156.05,1079.29 1154.42,1084.23 1156.05,1079.29">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="26189950" type="priority" x="754.24" y="953.73" incLanes="7782975#3_0 7782975#3_1 -7782975#4_0 -7782975#4_1 -26562389#0_0 :26189950_w1_0 :26189950_w2_0 :26189950_w0_0" intLanes=":26189950_7_0 :26189950_1_0 :26189950_2_0 :26189950_8_0 :26189950_4_0 :26189950_5_0 :26189950_6_0 :26189950_c0_0 :26189950_c1_0 :26189950_c2_0" shape="755.74,948.18 757.55,958.43 754.19,958.95 753.01,959.15 751.84,959.41 750.47,959.83 748.57,960.53 746.03,950.44 746.74,950.10 746.89,949.86 746.92,949.58 746.82,949.25 746.58,948.87 751.69,945.02 753.29,946.90 753.99,947.52 754.64,947.95 755.22,948.17">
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
    <junction id="26193288" type="priority" x="770.90" y="338.15" incLanes="29136063#3_0 29136063#3_1 29136063#3_2 64797654#1_0 64797654#1_1" intLanes=":26193288_0_0 :26193288_0_1 :26193288_2_0 :26193288_2_1" shape="779.16,340.10 775.45,345.31 774.71,344.99 774.41,345.02 774.14,345.17 773.92,345.45 773.74,345.86 765.80,343.11 766.38,340.92 766.47,340.07 766.41,339.37 766.22,338.84 765.88,338.47 769.63,333.28">
        <request index="0" response="1100" foes="1100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0011" cont="0"/>
    </junction>
    <junction id="264778809" type="priority" x="542.63" y="471.45" incLanes="-24396404_0 -33070760#3_0 -33070760#3_1 33070760#2_0 33070760#2_1 :264778809_w0_0 :264778809_w1_0 :264778809_w2_0" intLanes=":264778809_0_0 :264778809_1_0 :264778809_2_0 :264778809_7_0 :264778809_4_0 :264778809_5_0 :264778809_8_0 :264778809_c0_0 :264778809_c1_0 :264778809_c2_0" shape="549.76,468.47 549.57,474.86 548.75,475.00 548.47,475.20 548.28,475.49 548.18,475.86 548.17,476.31 537.80,477.02 537.16,467.60 547.54,466.90 547.83,467.74 548.14,468.04 548.57,468.26 549.11,468.40">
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
    <junction id="264778811" type="priority" x="585.79" y="519.86" incLanes="24396404_0 7745711#1_0 7745711#1_1 :264778811_w0_0" intLanes=":264778811_0_0 :264778811_1_0 :264778811_4_0 :264778811_3_0 :264778811_c0_0" shape="582.90,514.58 589.29,514.96 589.41,515.80 589.60,516.11 589.88,516.33 590.24,516.48 590.70,516.55 590.38,521.74 581.20,521.36 581.30,516.16 582.15,516.00 582.45,515.78 582.68,515.47 582.83,515.07">
        <request index="0" response="01000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="0"/>
        <request index="2" response="10000" foes="10010" cont="1"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00011" foes="00111" cont="0"/>
    </junction>
    <junction id="266777507" type="priority" x="1135.00" y="608.79" incLanes="-33049407#7_0 -33049407#7_1 33049407#6_0 33049407#6_1 64797654#9_0 64797654#9_1" intLanes=":266777507_0_0 :266777507_1_0 :266777507_9_0 :266777507_3_0 :266777507_4_0 :266777507_5_0 :266777507_6_0 :266777507_7_0 :266777507_8_0" shape="1139.09,605.24 1133.43,613.97 1130.92,612.35 1136.56,603.61">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="010000000" foes="010000000" cont="0"/>
        <request index="2" response="011011000" foes="011011000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000000" foes="011000100" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000000" foes="000100110" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="269964106" type="priority" x="787.33" y="952.59" incLanes="-38167738#0_0 -38167738#0_1 7782975#2_0 7782975#2_1 25068137_0 25068137_1 -7782975#3_0 -7782975#3_1 :269964106_w1_0 :269964106_w2_0 :269964106_w3_0 :269964106_w0_0" intLanes=":269964106_16_0 :269964106_1_0 :269964106_17_0 :269964106_18_0 :269964106_4_0 :269964106_5_0 :269964106_6_0 :269964106_7_0 :269964106_19_0 :269964106_9_0 :269964106_20_0 :269964106_21_0 :269964106_12_0 :269964106_13_0 :269964106_14_0 :269964106_15_0 :269964106_c0_0 :269964106_c1_0 :269964106_c2_0 :269964106_c3_0" shape="785.39,942.49 795.20,945.96 795.05,947.02 795.19,947.40 795.49,947.69 795.93,947.88 796.52,947.97 795.82,958.53 793.20,958.27 792.13,958.69 791.22,959.47 790.47,960.61 789.88,962.12 779.93,959.11 780.03,958.02 779.86,957.63 779.56,957.33 779.11,957.12 778.51,957.01 779.45,946.66 782.03,946.37 783.10,945.81 784.01,944.98 784.78,943.87">
        <request index="0"  response="10000000000000000000" foes="10011000010000100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100000001100000000" foes="00110110001111100000" cont="1"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="1"/>
        <request index="4"  response="00010000001000000000" foes="00110100001000001000" cont="0"/>
        <request index="5"  response="00000000011000000111" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011011000000110" foes="01100111111000000110" cont="0"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100010000010000100" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000000000000000011" foes="11001110000001100011" cont="1"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="1"/>
        <request index="12" response="01000000000000000010" foes="11000000100001000010" cont="0"/>
        <request index="13" response="00000000011100000110" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000011001110110" foes="10010000011001111110" cont="0"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="0"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="269964108" type="priority" x="741.94" y="1086.85" incLanes="-25068137_0 -25068137_1" intLanes=":269964108_0_0" shape="741.94,1086.85 737.08,1085.01 741.94,1086.85">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="269964113" type="priority" x="949.87" y="481.16" incLanes="-33049407#4_0 -33049407#4_1 38167741#5_0 38167741#5_1 33049407#3_0 33049407#3_1 64797654#6_0 64797654#6_1 :269964113_w2_0" intLanes=":269964113_0_0 :269964113_16_0 :269964113_2_0 :269964113_17_0 :269964113_4_0 :269964113_5_0 :269964113_6_0 :269964113_7_0 :269964113_8_0 :269964113_9_0 :269964113_10_0 :269964113_11_0 :269964113_18_0 :269964113_13_0 :269964113_14_0 :269964113_15_0 :269964113_c0_0" shape="959.85,482.25 953.53,490.51 952.56,490.04 952.14,490.06 951.76,490.24 951.42,490.60 951.13,491.12 941.63,486.90 942.54,484.34 942.70,483.31 942.68,482.45 942.46,481.76 942.06,481.23 948.91,473.41">
        <request index="0"  response="00000000000000000" foes="01000100001000000" cont="0"/>
        <request index="1"  response="10111000000000000" foes="10111011111000000" cont="1"/>
        <request index="2"  response="00100000000000000" foes="00100000000000000" cont="0"/>
        <request index="3"  response="00110011000110000" foes="00110011000110000" cont="1"/>
        <request index="4"  response="00010001000000000" foes="10010001000001000" cont="0"/>
        <request index="5"  response="00010011000000000" foes="10010011000001000" cont="0"/>
        <request index="6"  response="01110011000000011" foes="11110111000000011" cont="0"/>
        <request index="7"  response="00001000100000010" foes="10001000100000010" cont="0"/>
        <request index="8"  response="10001000000000010" foes="10001000010000010" cont="0"/>
        <request index="9"  response="00011000000000010" foes="00011000001111010" cont="0"/>
        <request index="10" response="00111000000000010" foes="00111000001101010" cont="0"/>
        <request index="11" response="01111000001000001" foes="01111000001000001" cont="0"/>
        <request index="12" response="10000000000000000" foes="10000111110000010" cont="1"/>
        <request index="13" response="00000000000000000" foes="00000111001111010" cont="0"/>
        <request index="14" response="00000000000000000" foes="00000100001001110" cont="0"/>
        <request index="15" response="00000000000000001" foes="00000100001000001" cont="0"/>
        <request index="16" response="00000000011110000" foes="00001000111110010" cont="0"/>
    </junction>
    <junction id="270703391" type="priority" x="432.88" y="505.94" incLanes="7745716#2_0 7745716#2_1 -27059110#0_0 :270703391_w0_0" intLanes=":270703391_4_0 :270703391_1_0 :270703391_2_0 :270703391_3_0 :270703391_c0_0" shape="437.30,502.28 437.37,507.47 428.11,507.74 427.89,502.54 428.71,502.34 428.99,502.12 429.19,501.82 429.29,501.44 429.32,500.98 435.70,500.47 435.91,501.48 436.14,501.83 436.44,502.08 436.83,502.23">
        <request index="0" response="10000" foes="11000" cont="1"/>
        <request index="1" response="00000" foes="00100" cont="0"/>
        <request index="2" response="00010" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="10001" cont="0"/>
        <request index="4" response="01100" foes="01101" cont="0"/>
    </junction>
    <junction id="270703437" type="priority" x="445.91" y="505.75" incLanes="7745716#1_0 7745716#1_1 27059110#1_0 :270703437_w0_0" intLanes=":270703437_4_0 :270703437_1_0 :270703437_2_0 :270703437_3_0 :270703437_c0_0" shape="450.22,502.03 450.37,507.22 440.88,507.42 440.80,502.22 441.62,502.05 441.89,501.83 442.08,501.54 442.19,501.16 442.20,500.71 448.57,500.01 448.81,501.15 449.04,501.54 449.36,501.82 449.75,501.98">
        <request index="0" response="10000" foes="11000" cont="1"/>
        <request index="1" response="00000" foes="00100" cont="0"/>
        <request index="2" response="00010" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="10001" cont="0"/>
        <request index="4" response="01100" foes="01101" cont="0"/>
    </junction>
    <junction id="271359580" type="priority" x="421.04" y="634.48" incLanes="30425847#1_0 30425847#1_1 30425847#1_2 24038534#1_0" intLanes=":271359580_0_0 :271359580_0_1 :271359580_2_0 :271359580_3_0 :271359580_4_0" shape="425.74,629.19 425.90,637.59 425.08,637.77 424.79,637.98 424.60,638.28 424.49,638.65 424.48,639.11 418.08,639.43 417.87,638.51 417.65,638.20 417.34,637.97 416.96,637.85 416.50,637.81 416.26,629.42">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00000" foes="01000" cont="0"/>
        <request index="2" response="00000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00100" foes="00100" cont="0"/>
    </junction>
    <junction id="27557121" type="dead_end" x="1574.03" y="812.05" incLanes="64797654#11_0 64797654#11_1" intLanes="" shape="1572.87,815.03 1575.19,809.07"/>
    <junction id="27557122" type="priority" x="1593.78" y="748.25" incLanes="5229164#1_0 5229164#1_1" intLanes=":27557122_0_0" shape="1593.78,748.25 1591.95,753.12 1593.78,748.25">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="27557127" type="priority" x="781.80" y="345.91" incLanes="-33049407#0_0 -33049407#0_1 64797654#2_0 64797654#2_1 :27557127_w2_0" intLanes=":27557127_6_0 :27557127_1_0 :27557127_7_0 :27557127_8_0 :27557127_4_0 :27557127_5_0 :27557127_c0_0" shape="789.85,345.29 783.78,353.74 783.05,353.41 782.74,353.43 782.46,353.58 782.23,353.86 782.03,354.27 774.20,351.24 775.19,348.16 775.42,347.00 775.47,346.09 775.33,345.42 775.02,345.01 778.73,339.80 780.96,341.20 782.74,342.02 784.30,342.54 785.85,343.06 787.63,343.88">
        <request index="0" response="1110000" foes="1110000" cont="1"/>
        <request index="1" response="0000000" foes="0000000" cont="0"/>
        <request index="2" response="0110000" foes="0110000" cont="1"/>
        <request index="3" response="1000000" foes="1000000" cont="1"/>
        <request index="4" response="0000000" foes="0000101" cont="0"/>
        <request index="5" response="0000000" foes="0000101" cont="0"/>
        <request index="6" response="0000000" foes="0001001" cont="0"/>
    </junction>
    <junction id="276419026" type="right_before_left" x="545.84" y="519.02" incLanes="7745711#2_0 7745711#2_1 -25363135#1_0 -25363135#1_1 25363135#0_0 25363135#0_1 :276419026_w1_0 :276419026_w2_0 :276419026_w0_0" intLanes=":276419026_0_0 :276419026_1_0 :276419026_2_0 :276419026_3_0 :276419026_4_0 :276419026_5_0 :276419026_c0_0 :276419026_c1_0 :276419026_c2_0" shape="552.87,515.57 552.77,520.77 551.85,520.93 551.53,521.16 551.31,521.47 551.19,521.89 551.16,522.39 540.76,522.75 540.33,514.56 550.71,513.86 551.00,514.79 551.30,515.12 551.72,515.36 552.24,515.51">
        <request index="0" response="100000000" foes="101100100" cont="0"/>
        <request index="1" response="010010000" foes="011011100" cont="0"/>
        <request index="2" response="000000011" foes="110100011" cont="0"/>
        <request index="3" response="000010010" foes="010010010" cont="0"/>
        <request index="4" response="000000000" foes="110001010" cont="0"/>
        <request index="5" response="000000101" foes="100000101" cont="0"/>
        <request index="6" response="000000011" foes="000000011" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000110100" foes="000110101" cont="0"/>
    </junction>
    <junction id="277310879" type="dead_end" x="632.91" y="386.06" incLanes="24038475#1_0 -25446022_0 -24038475#2_0" intLanes="" shape="631.20,380.77 637.32,382.67 637.26,383.53 637.41,383.90 637.68,384.22 638.07,384.49 638.58,384.72 636.38,390.74 635.54,390.61 635.21,390.71 634.93,390.91 634.70,391.23 634.52,391.65 628.41,389.75"/>
    <junction id="277310886" type="dead_end" x="701.53" y="411.16" incLanes="25446022_0" intLanes="" shape="701.53,411.16 700.43,414.17 701.53,411.16"/>
    <junction id="277697623" type="right_before_left" x="352.25" y="452.22" incLanes="-50005239#0_0 25485133#2_0 -25485133#0_0" intLanes=":277697623_0_0 :277697623_1_0 :277697623_2_0 :277697623_3_0 :277697623_4_0 :277697623_5_0 :277697623_6_0 :277697623_7_0 :277697623_8_0" shape="353.86,446.66 358.00,451.54 357.48,452.20 357.40,452.54 357.44,452.89 357.59,453.25 357.87,453.61 352.75,458.17 351.84,456.53 351.11,455.78 350.20,455.08 349.10,454.43 347.82,453.84 350.29,447.93 351.30,448.05 351.88,447.90 352.49,447.62 353.15,447.21">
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
    <junction id="277697625" type="priority" x="339.00" y="452.73" incLanes="25485133#0_0 -25485133#1_0 -49042724_0" intLanes=":277697625_0_0 :277697625_4_0 :277697625_2_0 :277697625_5_0" shape="340.62,448.35 343.47,454.08 341.08,455.51 340.21,456.23 339.56,456.97 339.12,457.72 338.90,458.48 333.63,454.70 333.98,453.93 333.98,453.58 333.87,453.24 333.63,452.92 333.28,452.63 336.96,447.39 338.40,448.22 339.04,448.44 339.62,448.54 340.15,448.51">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="277697630" type="priority" x="355.65" y="465.81" incLanes="-25485133#2_0 49047248_0 25485133#1_0" intLanes=":277697630_0_0 :277697630_1_0 :277697630_2_0 :277697630_3_0" shape="353.12,462.13 359.39,463.38 359.50,464.48 359.77,465.13 360.19,465.84 360.76,466.61 361.48,467.45 356.75,471.76 356.08,471.27 355.75,471.22 355.42,471.28 355.09,471.48 354.77,471.80 349.66,467.33 351.21,466.32 351.83,465.55 352.36,464.59 352.79,463.45">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="277697633" type="priority" x="364.31" y="401.02" incLanes="5088373#1_0 5088373#1_1 50005239#2_0 -5088373#2_0 -5088373#2_1 :277697633_w1_0 :277697633_w2_0 :277697633_w0_0" intLanes=":277697633_0_0 :277697633_7_0 :277697633_2_0 :277697633_3_0 :277697633_4_0 :277697633_8_0 :277697633_6_0 :277697633_c0_0 :277697633_c1_0 :277697633_c2_0" shape="367.78,395.27 369.26,405.56 368.44,405.89 368.17,406.20 367.99,406.60 367.89,407.10 367.88,407.62 361.49,407.97 361.28,407.20 361.05,406.90 360.75,406.70 360.37,406.60 359.91,406.59 359.07,396.23">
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
    <junction id="278878848" type="priority" x="621.16" y="423.87" incLanes="24038475#2_0 -5724308#1_0 -5724308#1_1 5724308#0_0 5724308#0_1 :278878848_w1_0" intLanes=":278878848_0_0 :278878848_1_0 :278878848_c0_0" shape="620.12,416.45 626.23,418.35 626.11,419.28 626.21,419.66 626.42,419.97 626.73,420.22 627.16,420.41 623.81,430.26 614.93,427.26 618.25,417.40 619.09,417.51 619.43,417.40 619.71,417.19 619.94,416.87">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="28142772" type="priority" x="713.04" y="535.45" incLanes="33049438#1_0 33049438#1_1 33049438#1_2 -5237595_0 -5237595_1 :28142772_w1_0 :28142772_w2_0 :28142772_w0_0" intLanes=":28142772_0_0 :28142772_0_1 :28142772_2_0 :28142772_3_0 :28142772_4_0 :28142772_c0_0 :28142772_c1_0 :28142772_c2_0" shape="710.24,527.48 718.20,530.16 718.11,531.02 718.24,531.37 718.49,531.68 718.85,531.94 719.32,532.15 715.87,541.96 715.03,541.84 714.69,541.94 714.41,542.15 714.17,542.47 713.99,542.89 706.00,540.30">
        <request index="0" response="00000000" foes="10101000" cont="0"/>
        <request index="1" response="00000000" foes="10101000" cont="0"/>
        <request index="2" response="01000000" foes="01111000" cont="0"/>
        <request index="3" response="10000111" foes="11000111" cont="0"/>
        <request index="4" response="00000100" foes="01000100" cont="0"/>
        <request index="5" response="00000111" foes="00000111" cont="0"/>
        <request index="6" response="00011000" foes="00011100" cont="0"/>
        <request index="7" response="00000011" foes="00001011" cont="0"/>
    </junction>
    <junction id="28201776" type="dead_end" x="661.26" y="258.89" incLanes="" intLanes="" shape="663.13,256.30 659.39,261.48"/>
    <junction id="289047459" type="priority" x="283.05" y="629.49" incLanes="-26384237#0_0 23209601#1_0 23209601#1_1 23209601#1_2" intLanes=":289047459_0_0 :289047459_1_0 :289047459_2_0 :289047459_2_1 :289047459_4_0" shape="279.93,624.61 286.33,624.72 286.48,625.55 286.69,625.84 286.98,626.04 287.35,626.16 287.81,626.19 287.98,634.59 278.23,634.59 278.41,626.20 279.24,626.03 279.54,625.81 279.75,625.51 279.88,625.11">
        <request index="0" response="11100" foes="11100" cont="0"/>
        <request index="1" response="10000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="00001" cont="0"/>
        <request index="3" response="00000" foes="00001" cont="0"/>
        <request index="4" response="00000" foes="00011" cont="0"/>
    </junction>
    <junction id="289047549" type="right_before_left" x="283.62" y="596.00" incLanes="26384237#2_0 26384237#0_0 -26384237#1_0" intLanes=":289047549_0_0 :289047549_1_0 :289047549_2_0 :289047549_3_0 :289047549_4_0 :289047549_5_0 :289047549_6_0 :289047549_7_0 :289047549_8_0" shape="288.25,592.75 288.32,599.14 287.46,599.32 287.15,599.53 286.93,599.83 286.79,600.20 286.74,600.66 280.34,600.55 280.32,591.41 286.72,591.26 286.90,592.09 287.12,592.38 287.41,592.59 287.79,592.71">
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
    <junction id="289047648" type="priority" x="359.74" y="508.29" incLanes="7745716#5_0 7745716#5_1 -26384275#0_0" intLanes=":289047648_0_0 :289047648_1_0 :289047648_2_0 :289047648_3_0" shape="365.04,504.64 365.08,509.84 364.03,511.29 357.92,513.20 355.42,510.05 355.23,504.85">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="289047670" type="priority" x="365.22" y="564.88" incLanes="26384275#2_0" intLanes=":289047670_0_0" shape="365.22,564.88 362.02,564.97 365.22,564.88">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="291185143" type="priority" x="838.95" y="797.91" incLanes="-38167738#5_0 -38167738#5_1 38167738#4_0 38167738#4_1 26562389#5_0 :291185143_w1_0 :291185143_w2_0 :291185143_w0_0" intLanes=":291185143_7_0 :291185143_1_0 :291185143_2_0 :291185143_8_0 :291185143_4_0 :291185143_5_0 :291185143_6_0 :291185143_c0_0 :291185143_c1_0 :291185143_c2_0" shape="835.51,791.74 845.39,795.00 842.50,803.85 832.60,800.67 832.68,799.82 832.56,799.47 832.32,799.17 831.98,798.91 831.52,798.71 833.63,792.67 834.47,792.78 834.81,792.68 835.10,792.47 835.33,792.16">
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
    <junction id="291185148" type="priority" x="754.41" y="826.34" incLanes="26562391#1_0" intLanes=":291185148_0_0" shape="754.41,826.34 756.92,828.32 754.41,826.34">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="291185192" type="right_before_left" x="715.20" y="840.44" incLanes="-26562389#4_0 -26562396_0 26562389#3_0" intLanes=":291185192_0_0 :291185192_1_0 :291185192_2_0 :291185192_3_0 :291185192_4_0 :291185192_5_0 :291185192_6_0 :291185192_7_0 :291185192_8_0" shape="713.27,835.26 719.45,836.91 719.41,837.78 719.56,838.13 719.81,838.44 720.17,838.69 720.64,838.89 718.61,844.96 717.77,844.85 717.42,844.96 717.13,845.16 716.89,845.48 716.70,845.90 710.65,843.81">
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
    <junction id="291185194" type="right_before_left" x="736.88" y="848.59" incLanes="-26562391#1_0 26562391#0_0 26562396_0" intLanes=":291185194_0_0 :291185194_1_0 :291185194_2_0 :291185194_3_0 :291185194_4_0 :291185194_5_0 :291185194_6_0 :291185194_7_0 :291185194_8_0" shape="736.78,843.55 741.80,847.51 740.16,849.72 739.66,850.56 739.25,851.44 738.82,852.54 738.27,854.03 732.27,851.81 732.41,850.96 732.32,850.61 732.12,850.31 731.81,850.05 731.40,849.84 733.78,843.90 735.03,844.23 735.56,844.23 736.03,844.11 736.44,843.89">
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
    <junction id="291185195" type="right_before_left" x="718.90" y="902.47" incLanes="-26562391#0_0 26562389#2_0 -26562389#3_0" intLanes=":291185195_0_0 :291185195_1_0 :291185195_2_0 :291185195_3_0 :291185195_4_0 :291185195_5_0 :291185195_6_0 :291185195_7_0 :291185195_8_0" shape="718.60,892.65 724.71,894.55 724.01,896.90 723.49,898.89 723.13,900.54 722.95,901.84 722.94,902.80 723.10,903.41 717.52,906.55 711.78,895.71 717.46,892.76 717.89,893.34 718.09,893.40 718.27,893.30 718.44,893.06">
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
    <junction id="291185409" type="right_before_left" x="779.76" y="777.29" incLanes="-26562404#0_0 -26562389#5_0 26562389#4_0" intLanes=":291185409_0_0 :291185409_1_0 :291185409_2_0 :291185409_3_0 :291185409_4_0 :291185409_5_0 :291185409_6_0 :291185409_7_0 :291185409_8_0" shape="778.21,771.76 784.29,773.75 784.16,774.67 784.26,775.04 784.47,775.35 784.78,775.60 785.20,775.80 783.09,781.84 774.19,778.71 776.33,772.68 777.16,772.80 777.50,772.70 777.79,772.49 778.03,772.18">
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
    <junction id="291185412" type="priority" x="849.80" y="764.58" incLanes="-38167738#8_0 -38167738#8_1 38167738#7_0 38167738#7_1 26562404#2_0 :291185412_w1_0 :291185412_w2_0 :291185412_w0_0" intLanes=":291185412_7_0 :291185412_1_0 :291185412_2_0 :291185412_8_0 :291185412_4_0 :291185412_5_0 :291185412_6_0 :291185412_c0_0 :291185412_c1_0 :291185412_c2_0" shape="846.47,758.39 856.28,761.85 853.35,770.49 843.46,767.30 843.54,766.44 843.42,766.09 843.19,765.78 842.85,765.53 842.40,765.32 844.56,759.30 845.40,759.42 845.74,759.32 846.04,759.12 846.28,758.81">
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
    <junction id="293620408" type="dead_end" x="1085.52" y="688.07" incLanes="26773163_0" intLanes="" shape="1084.91,689.55 1086.13,686.59"/>
    <junction id="293667015" type="priority" x="947.31" y="741.58" incLanes="23207363#1_0 23207363#1_1 23207363#1_2" intLanes=":293667015_0_0 :293667015_0_1 :293667015_2_0" shape="947.41,736.47 950.43,737.54 950.26,738.51 950.34,738.91 950.53,739.25 950.83,739.53 951.24,739.75 948.00,747.50 942.09,744.92 945.55,737.27 946.36,737.46 946.70,737.38 946.98,737.19 947.22,736.89">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="293695864" type="priority" x="842.11" y="788.35" incLanes="-38167738#6_0 -38167738#6_1 -26775981#0_0 38167738#5_0 38167738#5_1 :293695864_w1_0 :293695864_w2_0 :293695864_w0_0" intLanes=":293695864_0_0 :293695864_7_0 :293695864_2_0 :293695864_3_0 :293695864_4_0 :293695864_8_0 :293695864_6_0 :293695864_c0_0 :293695864_c1_0 :293695864_c2_0" shape="838.56,782.45 848.45,785.66 848.37,786.51 848.50,786.87 848.75,787.18 849.11,787.45 849.59,787.66 847.40,793.68 846.57,793.55 846.23,793.65 845.94,793.86 845.71,794.17 845.52,794.59 835.65,791.33">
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
    <junction id="293695883" type="priority" x="1006.24" y="846.84" incLanes="-31281702#1_0 31281702#0_0 26775981#3_0" intLanes=":293695883_0_0" shape="1011.91,843.01 1012.59,849.37 1011.84,849.61 1011.64,849.83 1011.56,850.12 1011.60,850.47 1011.75,850.88 1005.99,853.67 1004.70,851.27 1004.10,850.38 1003.54,849.70 1003.02,849.23 1002.52,848.97 1004.56,842.90 1007.20,843.54 1008.17,843.54 1009.15,843.42 1010.34,843.22">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="293696006" type="right_before_left" x="866.65" y="797.27" incLanes="-26775981#1_0 -26775984_0 26775981#0_0" intLanes=":293696006_0_0 :293696006_1_0 :293696006_2_0 :293696006_3_0 :293696006_4_0 :293696006_5_0 :293696006_6_0 :293696006_7_0 :293696006_8_0" shape="872.32,795.97 870.08,801.97 869.25,801.83 868.91,801.93 868.63,802.14 868.40,802.45 868.22,802.87 862.12,800.92 862.27,799.92 862.18,799.52 861.98,799.19 861.67,798.92 861.26,798.71 863.44,792.70">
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
    <junction id="293696007" type="priority" x="853.52" y="838.33" incLanes="26775984_0 -49844607_0" intLanes=":293696007_0_0" shape="850.52,837.22 856.61,839.17 856.51,839.49 850.44,837.44">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="293696234" type="right_before_left" x="958.04" y="830.64" incLanes="-26775981#3_0 -26776014#0_0 26775981#2_0" intLanes=":293696234_0_0 :293696234_1_0 :293696234_2_0 :293696234_3_0 :293696234_4_0 :293696234_5_0 :293696234_6_0 :293696234_7_0 :293696234_8_0" shape="963.54,829.11 961.50,835.18 960.66,835.07 960.32,835.18 960.03,835.39 959.80,835.71 959.62,836.13 953.53,834.15 953.64,833.27 953.54,832.92 953.33,832.62 953.01,832.38 952.59,832.19 954.62,826.12">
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
    <junction id="293696352" type="right_before_left" x="934.04" y="904.38" incLanes="26776014#0_0 -26776014#1_0 -36943296#0_0" intLanes=":293696352_0_0 :293696352_1_0 :293696352_2_0 :293696352_3_0 :293696352_4_0 :293696352_5_0 :293696352_6_0 :293696352_7_0 :293696352_8_0" shape="932.41,899.06 938.49,901.04 938.43,901.90 938.59,902.27 938.87,902.60 939.28,902.89 939.81,903.13 937.55,909.12 936.72,908.99 936.39,909.08 936.12,909.29 935.89,909.61 935.73,910.03 929.58,908.24">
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
    <junction id="293696354" type="right_before_left" x="967.01" y="916.80" incLanes="31288488_0 -26776014#2_0 26776014#1_0" intLanes=":293696354_0_0 :293696354_1_0 :293696354_2_0 :293696354_3_0 :293696354_4_0 :293696354_5_0 :293696354_6_0 :293696354_7_0 :293696354_8_0" shape="965.57,911.24 971.61,913.36 968.29,922.36 962.32,920.06 962.46,919.22 962.36,918.87 962.16,918.57 961.84,918.32 961.42,918.11 963.67,912.12 964.51,912.26 964.85,912.17 965.14,911.96 965.38,911.65">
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
    <junction id="293696356" type="right_before_left" x="942.65" y="938.60" incLanes="26776014#2_0 -26776014#3_0 -52572950#0_0" intLanes=":293696356_0_0 :293696356_1_0 :293696356_2_0 :293696356_3_0" shape="948.28,937.13 946.22,943.19 945.39,943.08 945.05,943.19 944.78,943.40 944.56,943.72 944.39,944.15 938.24,942.39 938.57,940.64 938.57,939.96 938.44,939.40 938.20,938.95 937.84,938.64 942.58,934.04 945.31,935.83 946.05,936.24 946.98,936.65">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="293696357" type="priority" x="923.98" y="996.09" incLanes="26776014#4_0 7782975#0_0 7782975#0_1 -7782975#1_0 -7782975#1_1 :293696357_w0_0 :293696357_w1_0 :293696357_w2_0" intLanes=":293696357_0_0 :293696357_1_0 :293696357_2_0 :293696357_7_0 :293696357_4_0 :293696357_5_0 :293696357_8_0 :293696357_c0_0 :293696357_c1_0 :293696357_c2_0" shape="923.24,988.68 929.26,990.84 929.10,991.79 929.18,992.18 929.37,992.51 929.67,992.79 930.08,993.01 926.05,1002.60 917.73,999.33 921.32,989.57 922.16,989.70 922.51,989.61 922.80,989.41 923.04,989.10">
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
    <junction id="293696530" type="priority" x="810.51" y="883.87" incLanes="-38167738#3_0 -38167738#3_1 -26776026#0_0 38167738#2_0 38167738#2_1 :293696530_w1_0 :293696530_w2_0 :293696530_w0_0" intLanes=":293696530_0_0 :293696530_7_0 :293696530_2_0 :293696530_3_0 :293696530_4_0 :293696530_8_0 :293696530_6_0 :293696530_c0_0 :293696530_c1_0 :293696530_c2_0" shape="807.14,877.64 816.98,881.00 816.87,881.84 816.98,882.18 817.19,882.47 817.50,882.70 817.93,882.88 815.98,888.98 815.08,888.87 814.72,888.97 814.42,889.18 814.18,889.49 813.99,889.92 804.11,886.65">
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
    <junction id="293696556" type="priority" x="853.43" y="897.93" incLanes="36943289#3_0 26776026#1_0" intLanes=":293696556_0_0" shape="854.49,894.91 853.43,897.93 854.44,894.89">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="293696558" type="right_before_left" x="826.88" y="889.10" incLanes="-26776032_0 -26776026#1_0 26776026#0_0" intLanes=":293696558_0_0 :293696558_1_0 :293696558_2_0 :293696558_3_0 :293696558_4_0 :293696558_5_0 :293696558_6_0 :293696558_7_0 :293696558_8_0" shape="825.32,883.63 831.40,885.65 831.29,886.49 831.40,886.84 831.61,887.13 831.93,887.36 832.35,887.55 830.33,893.62 821.46,890.73 823.41,884.63 824.26,884.72 824.60,884.61 824.90,884.39 825.14,884.06">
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
    <junction id="293696602" type="priority" x="858.43" y="883.43" incLanes="26776032_0" intLanes=":293696602_0_0" shape="858.43,883.43 857.44,886.47 858.43,883.43">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="296893556" type="priority" x="376.55" y="508.14" incLanes="7745716#4_0 7745716#4_1 27059094_0" intLanes=":296893556_0_0 :296893556_1_0 :296893556_2_0 :296893556_3_0" shape="381.70,504.44 381.80,509.64 380.70,511.11 374.53,512.83 373.89,511.13 373.52,510.53 373.11,510.11 372.66,509.86 372.18,509.78 372.13,504.58">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="296924344" type="priority" x="624.56" y="763.06" incLanes="4314834#1_0 4314834#1_1 4314834#1_2 25952467_0 :296924344_w1_0" intLanes=":296924344_0_0 :296924344_0_1 :296924344_c0_0" shape="621.94,760.02 630.15,761.80 627.36,776.04 619.11,774.45 618.35,774.06 613.76,769.60 615.79,767.75 617.53,766.48 619.00,765.42 620.20,764.24 621.18,762.56">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="307961022" type="dead_end" x="848.55" y="916.66" incLanes="-37415994_0" intLanes="" shape="848.55,916.66 845.43,915.95 848.55,916.66"/>
    <junction id="307961027" type="dead_end" x="816.96" y="728.68" incLanes="37593791#1_0" intLanes="" shape="816.96,728.68 818.16,725.72 816.96,728.68"/>
    <junction id="339975562" type="priority" x="963.11" y="566.48" incLanes="-30738461_0" intLanes=":339975562_0_0" shape="963.11,566.48 961.30,569.12 963.11,566.48">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="34673586" type="priority" x="186.50" y="623.41" incLanes="23209601#0_0 23209601#0_1 23209601#0_2" intLanes=":34673586_0_0 :34673586_0_1" shape="186.94,620.24 186.19,628.60 185.93,628.58 186.61,620.21">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="34677652" type="right_before_left" x="585.43" y="860.15" incLanes="4304448#1_0 4304448#1_1 -206498911#0_0 -206498911#0_1 -8034799#0_0 -8034799#0_1 :34677652_w1_0 :34677652_w2_0 :34677652_w0_0" intLanes=":34677652_0_0 :34677652_1_0 :34677652_2_0 :34677652_3_0 :34677652_4_0 :34677652_5_0 :34677652_6_0 :34677652_7_0 :34677652_8_0 :34677652_c0_0 :34677652_c1_0 :34677652_c2_0" shape="591.21,855.60 589.99,865.93 574.42,864.05 575.67,853.73 576.70,853.65 576.99,853.44 577.14,853.10 577.13,852.65 576.98,852.09 586.76,848.54 587.57,850.63 588.35,852.36 589.11,853.72 589.84,854.71 590.54,855.34">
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
    <junction id="34677659" type="priority" x="554.34" y="769.69" incLanes="8034799#3_0 8034799#3_1 -24038534#0_0 -8034799#4_0 -8034799#4_1 :34677659_w1_0 :34677659_w2_0 :34677659_w0_0" intLanes=":34677659_0_0 :34677659_7_0 :34677659_2_0 :34677659_3_0 :34677659_4_0 :34677659_8_0 :34677659_6_0 :34677659_c0_0 :34677659_c1_0 :34677659_c2_0" shape="560.86,773.04 550.94,776.18 550.54,775.45 550.26,775.26 549.93,775.17 549.54,775.19 549.11,775.33 546.65,769.42 548.00,768.69 548.46,768.29 548.79,767.85 548.98,767.39 549.03,766.91 559.42,766.50 559.63,768.97 559.81,769.83 560.06,770.67 560.41,771.68">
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
    <junction id="34677711" type="priority" x="532.52" y="343.17" incLanes="-24038475#0_0 -33070760#1_0 -33070760#1_1 -5088373#0_0 -5088373#0_1 33070760#0_0 33070760#0_1 :34677711_w1_0 :34677711_w2_0 :34677711_w0_0" intLanes=":34677711_0_0 :34677711_9_0 :34677711_10_0 :34677711_3_0 :34677711_4_0 :34677711_5_0 :34677711_11_0 :34677711_7_0 :34677711_12_0 :34677711_c0_0 :34677711_c1_0 :34677711_c2_0" shape="542.12,343.66 539.69,349.58 538.94,349.53 538.70,349.75 538.55,350.13 538.50,350.68 538.53,351.39 528.17,352.38 527.86,351.35 527.56,351.06 527.17,350.91 526.69,350.92 526.11,351.08 522.51,341.32 525.08,340.15 525.96,339.54 526.59,338.91 526.95,338.27 527.05,337.61 537.44,337.12 538.06,339.94 538.72,341.11 539.62,342.12 540.75,342.97">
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
    <junction id="34677731" type="priority" x="382.85" y="398.35" incLanes="-8013387_0 -8013387_1 5088373#0_0 5088373#0_1 -5563258#0_0 -5088373#1_0 -5088373#1_1 :34677731_w1_0 :34677731_w2_0 :34677731_w0_0" intLanes=":34677731_0_0 :34677731_1_0 :34677731_2_0 :34677731_9_0 :34677731_4_0 :34677731_10_0 :34677731_6_0 :34677731_11_0 :34677731_12_0 :34677731_c0_0 :34677731_c1_0 :34677731_c2_0" shape="379.60,386.61 389.85,388.38 389.87,389.40 390.07,389.69 390.38,389.83 390.82,389.82 391.39,389.66 394.99,399.42 392.57,400.36 390.61,401.22 389.12,402.01 388.09,402.73 387.51,403.37 387.40,403.93 381.16,405.36 380.65,404.59 380.18,404.37 379.55,404.25 378.79,404.23 377.87,404.32 376.39,394.03 377.63,393.08 378.18,392.03 378.70,390.60 379.17,388.80">
        <request index="0"  response="100000010000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011010000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="1"/>
        <request index="4"  response="000000000000" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="1"/>
        <request index="6"  response="000000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="1"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="1"/>
        <request index="9"  response="000000000111" foes="000010001111" cont="0"/>
        <request index="10" response="000001111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111010000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="34677738" type="priority" x="394.65" y="330.17" incLanes="8013387_0 8013387_1" intLanes=":34677738_0_0" shape="394.65,330.17 399.77,331.06 394.65,330.17">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="348042902" type="priority" x="992.30" y="900.74" incLanes="-31281702#0_0 -31288488_0" intLanes=":348042902_0_0" shape="990.38,896.84 996.35,899.15 994.54,902.02 993.34,902.85 991.95,903.29 990.36,903.33 988.57,902.98">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="34814866" type="right_before_left" x="979.73" y="400.06" incLanes="-159243113_0 -159243113_1 -5229164#1_0 -5229164#1_1 165574143_0 165574143_1 5229164#0_0 5229164#0_1 :34814866_w1_0 :34814866_w2_0 :34814866_w3_0 :34814866_w0_0" intLanes=":34814866_0_0 :34814866_1_0 :34814866_2_0 :34814866_3_0 :34814866_4_0 :34814866_5_0 :34814866_6_0 :34814866_7_0 :34814866_8_0 :34814866_9_0 :34814866_10_0 :34814866_11_0 :34814866_12_0 :34814866_13_0 :34814866_14_0 :34814866_15_0 :34814866_c0_0 :34814866_c1_0 :34814866_c2_0 :34814866_c3_0" shape="977.47,390.25 987.35,393.49 986.91,396.09 987.07,397.19 987.47,398.16 988.13,399.00 989.03,399.70 983.57,408.54 982.52,408.16 982.07,408.20 981.66,408.41 981.30,408.77 980.98,409.29 971.65,404.69 972.02,402.96 971.82,402.15 971.36,401.38 970.64,400.64 969.67,399.93 975.15,391.10 976.16,391.47 976.58,391.41 976.94,391.19 977.23,390.80">
        <request index="0"  response="10000000000000000000" foes="10011000010000100000" cont="0"/>
        <request index="1"  response="00000111000000000000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100110011100000000" foes="00110110011111100000" cont="0"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110100001000001000" cont="0"/>
        <request index="5"  response="00000000000000000111" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011000000000110" foes="01100011111000000110" cont="0"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100010000010000100" cont="0"/>
        <request index="9"  response="00000000000001110000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000000000001100011" foes="11001110000001100111" cont="0"/>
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
    <junction id="34814874" type="priority" x="803.16" y="290.88" incLanes="-5229164#0_0 -5229164#0_1" intLanes=":34814874_0_0" shape="803.16,290.88 805.87,286.44 803.16,290.88">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="35510535" type="priority" x="307.46" y="405.63" incLanes="5088373#4_0 5088373#4_1" intLanes=":35510535_0_0" shape="307.46,405.63 307.04,400.45 307.46,405.63">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="35651461" type="right_before_left" x="544.79" y="503.28" incLanes="-25363135#0_0 -25363135#0_1 33070760#3_0 33070760#3_1 :35651461_w1_0 :35651461_w2_0 :35651461_w0_0" intLanes=":35651461_0_0 :35651461_1_0 :35651461_2_0 :35651461_3_0 :35651461_4_0 :35651461_5_0 :35651461_c0_0 :35651461_c1_0 :35651461_c2_0" shape="550.20,506.26 539.82,506.95 539.50,505.85 539.16,505.46 538.69,505.19 538.12,505.04 537.42,504.99 537.34,499.79 538.44,499.55 538.81,499.27 539.06,498.88 539.19,498.38 539.20,497.77 549.58,497.06">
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
    <junction id="363611097" type="dead_end" x="316.13" y="515.82" incLanes="-179093197_0" intLanes="" shape="316.13,515.82 314.32,513.18 316.13,515.82"/>
    <junction id="36745051" type="priority" x="1139.30" y="611.58" incLanes="33049407#7_0 33049407#7_1 64797654#10_0 64797654#10_1" intLanes=":36745051_0_0 :36745051_1_0 :36745051_2_0 :36745051_2_1 :36745051_4_0" shape="1142.33,609.76 1138.75,615.07 1135.22,615.13 1140.88,606.41">
        <request index="0" response="01100" foes="01100" cont="0"/>
        <request index="1" response="11100" foes="11100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="36854115" type="priority" x="879.39" y="677.58" incLanes="-38167741#2_0 -38167741#2_1 38167741#1_0 38167741#1_1 -5237597_0 :36854115_w1_0 :36854115_w2_0 :36854115_w0_0" intLanes=":36854115_7_0 :36854115_1_0 :36854115_2_0 :36854115_8_0 :36854115_4_0 :36854115_5_0 :36854115_6_0 :36854115_c0_0 :36854115_c1_0 :36854115_c2_0" shape="875.92,671.66 885.76,675.02 882.79,683.84 872.92,680.57 873.02,679.73 872.91,679.40 872.70,679.12 872.38,678.89 871.95,678.72 873.77,672.58 874.75,672.70 875.14,672.60 875.46,672.39 875.72,672.08">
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
    <junction id="36854116" type="right_before_left" x="903.77" y="602.61" incLanes="-38167741#3_0 -38167741#3_1 38167741#2_0 38167741#2_1 5237595_0 5237595_1 :36854116_w1_0 :36854116_w2_0 :36854116_w0_0" intLanes=":36854116_0_0 :36854116_1_0 :36854116_2_0 :36854116_3_0 :36854116_4_0 :36854116_5_0 :36854116_6_0 :36854116_7_0 :36854116_8_0 :36854116_c0_0 :36854116_c1_0 :36854116_c2_0" shape="901.26,594.09 911.07,597.54 906.60,610.89 896.68,607.75 896.79,606.61 896.63,606.14 896.32,605.73 895.86,605.40 895.25,605.12 898.71,595.31 899.83,595.47 900.29,595.34 900.68,595.07 901.00,594.65">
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
    <junction id="36854120" type="priority" x="834.57" y="664.35" incLanes="5237597_0 -47328513_0" intLanes=":36854120_0_0" shape="838.72,662.24 836.91,668.38 830.68,666.91 831.33,664.95 832.26,663.46 833.47,662.45 834.94,661.91 836.69,661.84">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="377939393" type="dead_end" x="1059.89" y="785.30" incLanes="23207363#2_0 23207363#2_1 23207363#2_2" intLanes="" shape="1058.17,790.21 1060.95,782.28"/>
    <junction id="378917495" type="priority" x="801.74" y="360.24" incLanes="-33049407#1_0 -33049407#1_1 33049407#0_0 33049407#0_1 64797654#3_0 64797654#3_1" intLanes=":378917495_0_0 :378917495_1_0 :378917495_9_0 :378917495_3_0 :378917495_4_0 :378917495_5_0 :378917495_6_0 :378917495_7_0 :378917495_8_0" shape="806.11,357.09 799.57,365.17 797.55,363.64 803.62,355.19">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="010000000" foes="010000000" cont="0"/>
        <request index="2" response="011011000" foes="011011000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000000" foes="011000100" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000000" foes="000100110" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="381910193" type="dead_end" x="1080.28" y="859.93" incLanes="31281702#1_0" intLanes="" shape="1080.28,859.93 1079.28,862.97 1080.28,859.93"/>
    <junction id="41240318" type="dead_end" x="0.00" y="614.68" incLanes="30425847#4_0 30425847#4_1 30425847#4_2" intLanes="" shape="0.48,609.50 -0.30,617.87"/>
    <junction id="429587898" type="right_before_left" x="934.92" y="965.59" incLanes="26776014#3_0 -26776014#4_0 -36943288#0_0" intLanes=":429587898_0_0 :429587898_1_0 :429587898_2_0 :429587898_3_0 :429587898_4_0 :429587898_5_0 :429587898_6_0 :429587898_7_0 :429587898_8_0" shape="933.16,960.11 939.31,961.87 936.30,971.22 930.28,969.06 930.40,968.22 930.30,967.89 930.09,967.60 929.77,967.37 929.35,967.20 931.27,961.09 932.14,961.19 932.48,961.08 932.77,960.86 932.99,960.54">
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
    <junction id="429587899" type="right_before_left" x="938.48" y="824.10" incLanes="-26775981#2_0 36943301_0 26775981#1_0" intLanes=":429587899_0_0 :429587899_1_0 :429587899_2_0 :429587899_3_0 :429587899_4_0 :429587899_5_0 :429587899_6_0 :429587899_7_0 :429587899_8_0" shape="943.92,822.55 941.89,828.62 941.05,828.51 940.70,828.61 940.41,828.82 940.17,829.14 939.98,829.56 933.93,827.47 934.06,826.60 933.96,826.24 933.76,825.93 933.45,825.68 933.03,825.48 935.27,819.49">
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
    <junction id="429587900" type="right_before_left" x="910.30" y="957.34" incLanes="-36943292#1_0 36943288#1_0 36943292#0_0" intLanes=":429587900_0_0 :429587900_1_0 :429587900_2_0 :429587900_3_0 :429587900_4_0 :429587900_5_0 :429587900_6_0 :429587900_7_0 :429587900_8_0" shape="909.20,951.61 915.12,954.05 914.96,954.87 915.04,955.21 915.24,955.50 915.55,955.74 915.96,955.93 913.85,961.97 913.01,961.85 912.67,961.96 912.39,962.17 912.17,962.49 912.00,962.91 905.86,961.11 906.47,959.05 906.93,957.53 907.34,956.29 907.80,955.07 908.39,953.59">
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
    <junction id="429587901" type="dead_end" x="913.53" y="933.40" incLanes="-36943289#0_0 38306209_0" intLanes="" shape="910.34,932.86 916.74,933.00 916.71,933.69 916.68,933.93 916.63,934.17 916.55,934.46 916.43,934.83"/>
    <junction id="429587902" type="dead_end" x="913.69" y="925.82" incLanes="-37601917_0 36943289#0_0 -36943289#1_0" intLanes="" shape="920.36,924.80 918.21,930.83 917.42,930.72 917.14,930.83 916.94,931.05 916.81,931.38 916.76,931.83 910.37,931.69 910.25,929.68 910.06,928.93 909.80,928.35 909.44,927.94 909.01,927.70 910.93,921.60"/>
    <junction id="429587903" type="dead_end" x="852.30" y="906.15" incLanes="-36943289#3_0 36943289#2_0 -37399606_0" intLanes="" shape="851.14,900.55 857.06,902.99 856.90,903.82 856.98,904.17 857.17,904.47 857.48,904.72 857.89,904.93 855.52,910.87 847.00,907.72 849.07,901.66"/>
    <junction id="429587906" type="dead_end" x="911.65" y="939.20" incLanes="-38306209_0 36943290_0" intLanes="" shape="909.07,936.79 915.16,938.76 909.75,942.18 908.96,940.45 908.78,939.56 908.73,938.65 908.83,937.73"/>
    <junction id="429587907" type="priority" x="907.26" y="967.69" incLanes="-36943292#0_0" intLanes=":429587907_0_0" shape="907.26,967.69 904.19,966.79 907.26,967.69">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="429587908" type="priority" x="915.36" y="945.07" incLanes="36943292#1_0 -36943290_0" intLanes=":429587908_0_0" shape="917.69,947.82 911.77,945.38 917.18,941.96 918.02,943.86 918.19,944.83 918.19,945.81 918.02,946.81">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="429587921" type="priority" x="925.99" y="930.21" incLanes="36943296#1_0 37601917_0" intLanes=":429587921_0_0" shape="924.02,926.11 930.07,928.20 928.22,931.35 926.96,932.24 925.49,932.67 923.79,932.63 921.87,932.14">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="429587940" type="priority" x="922.56" y="870.19" incLanes="-36943301_0" intLanes=":429587940_0_0" shape="922.56,870.19 919.54,869.15 922.56,870.19">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="43242031" type="right_before_left" x="537.52" y="395.68" incLanes="-5724308#0_0 -5724308#0_1 -33070760#2_0 -33070760#2_1 33070760#1_0 33070760#1_1 :43242031_w1_0 :43242031_w2_0 :43242031_w0_0" intLanes=":43242031_0_0 :43242031_1_0 :43242031_2_0 :43242031_3_0 :43242031_4_0 :43242031_5_0 :43242031_6_0 :43242031_7_0 :43242031_8_0 :43242031_c0_0 :43242031_c1_0 :43242031_c2_0" shape="548.45,393.88 545.13,403.73 544.09,403.60 543.74,403.75 543.50,404.05 543.38,404.50 543.37,405.09 532.99,405.79 531.83,390.82 542.19,389.84 542.97,391.17 543.85,391.84 545.05,392.52 546.59,393.20">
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
    <junction id="43242035" type="priority" x="728.68" y="460.99" incLanes="29136063#2_0 29136063#2_1 29136063#2_2 5724308#2_0 5724308#2_1 :43242035_w0_0 :43242035_w1_0 :43242035_w2_0" intLanes=":43242035_0_0 :43242035_0_1 :43242035_2_0 :43242035_3_0 :43242035_4_0 :43242035_c0_0 :43242035_c1_0 :43242035_c2_0" shape="727.84,453.60 735.78,456.32 731.34,469.05 723.42,466.25 723.54,465.41 723.44,465.06 723.23,464.77 722.92,464.52 722.49,464.33 725.93,454.52 726.77,454.64 727.12,454.53 727.41,454.33 727.65,454.01">
        <request index="0" response="00000000" foes="01101000" cont="0"/>
        <request index="1" response="00000000" foes="01101000" cont="0"/>
        <request index="2" response="10000000" foes="11011000" cont="0"/>
        <request index="3" response="00100111" foes="10100111" cont="0"/>
        <request index="4" response="00000100" foes="10000100" cont="0"/>
        <request index="5" response="00000011" foes="00001011" cont="0"/>
        <request index="6" response="00000111" foes="00000111" cont="0"/>
        <request index="7" response="00011000" foes="00011100" cont="0"/>
    </junction>
    <junction id="43242043" type="priority" x="737.34" y="463.36" incLanes="33049438#0_0 33049438#0_1 33049438#0_2 -5724307_0 -5724307_1 :43242043_w1_0 :43242043_w2_0 :43242043_w0_0" intLanes=":43242043_0_0 :43242043_0_1 :43242043_2_0 :43242043_3_0 :43242043_4_0 :43242043_c0_0 :43242043_c1_0 :43242043_c2_0" shape="734.91,455.09 742.76,458.06 742.63,458.90 742.72,459.23 742.93,459.52 743.24,459.75 743.66,459.93 740.49,469.83 739.46,469.67 739.05,469.76 738.71,469.96 738.44,470.27 738.25,470.69 730.29,468.00">
        <request index="0" response="00000000" foes="10101000" cont="0"/>
        <request index="1" response="00000000" foes="10101000" cont="0"/>
        <request index="2" response="01000000" foes="01111000" cont="0"/>
        <request index="3" response="10000111" foes="11000111" cont="0"/>
        <request index="4" response="00000100" foes="01000100" cont="0"/>
        <request index="5" response="00000111" foes="00000111" cont="0"/>
        <request index="6" response="00011000" foes="00011100" cont="0"/>
        <request index="7" response="00000011" foes="00001011" cont="0"/>
    </junction>
    <junction id="436828486" type="dead_end" x="856.95" y="908.00" incLanes="36943289#1_0 -37399605_0 -36943289#2_0" intLanes="" shape="862.04,906.25 860.13,912.35 857.86,913.74 852.03,911.10 851.26,909.18 853.62,903.23"/>
    <junction id="436828502" type="priority" x="806.52" y="895.95" incLanes="-38167738#2_0 -38167738#2_1 -37399604#0_0 38167738#1_0 38167738#1_1 :436828502_w1_0" intLanes=":436828502_0_0 :436828502_1_0 :436828502_c0_0" shape="803.04,889.90 812.92,893.16 812.82,894.01 812.93,894.36 813.15,894.65 813.48,894.90 813.92,895.09 811.86,901.15 811.02,901.04 810.68,901.14 810.39,901.35 810.15,901.67 809.97,902.09 800.09,898.83">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="436828505" type="dead_end" x="823.22" y="901.64" incLanes="37399606_0 -37399604#1_0 37399604#0_0" intLanes="" shape="821.79,896.19 829.41,901.71 803.37,892.77 787.49,887.23 781.78,885.09 786.23,886.35 800.84,891.00 825.62,899.06 823.63,905.14 817.80,903.17 819.86,897.11 820.71,897.23 821.05,897.13 821.35,896.92 821.60,896.61"/>
    <junction id="436828507" type="dead_end" x="855.11" y="912.06" incLanes="37399605_0 37399604#2_0" intLanes="" shape="853.38,908.13 859.21,910.77 857.29,913.47 856.07,914.24 854.68,914.62 853.12,914.61 851.39,914.21"/>
    <junction id="437327480" type="dead_end" x="849.98" y="910.38" incLanes="-37399604#2_0 37415994_0 37399604#1_0" intLanes="" shape="855.74,908.90 853.75,914.98 852.92,914.88 852.59,915.00 852.33,915.22 852.13,915.54 851.99,915.98 845.75,914.56 845.85,913.37 845.74,912.91 845.53,912.54 845.21,912.25 844.79,912.05 846.77,905.97"/>
    <junction id="440696681" type="dead_end" x="864.39" y="855.02" incLanes="38227185_0" intLanes="" shape="864.39,855.02 863.41,858.07 864.39,855.02"/>
    <junction id="440696682" type="priority" x="824.47" y="843.00" incLanes="-38167738#4_0 -38167738#4_1 -37593790#0_0 38167738#3_0 38167738#3_1 :440696682_w1_0" intLanes=":440696682_0_0 :440696682_1_0 :440696682_c0_0" shape="821.00,836.81 830.90,839.99 830.80,840.83 830.91,841.16 831.13,841.44 831.45,841.67 831.88,841.84 830.08,847.98 829.11,847.87 828.72,847.97 828.40,848.18 828.14,848.49 827.94,848.92 818.10,845.55">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="440696683" type="priority" x="829.97" y="703.98" incLanes="61734682#2_0 61734682#2_1 61734682#2_2 -37593791#0_0 :440696683_w1_0" intLanes=":440696683_0_0 :440696683_0_1 :440696683_c0_0" shape="836.61,701.06 833.45,708.84 832.63,708.69 832.30,708.78 832.03,708.98 831.81,709.30 831.64,709.72 825.49,707.95 825.67,706.75 825.59,706.28 825.40,705.89 825.10,705.58 824.69,705.36 827.73,697.53">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="440765481" type="right_before_left" x="739.07" y="933.57" incLanes="-37601918_0 26562389#0_0 -26562389#1_0" intLanes=":440765481_0_0 :440765481_1_0 :440765481_2_0 :440765481_3_0 :440765481_4_0 :440765481_5_0 :440765481_6_0 :440765481_7_0 :440765481_8_0" shape="743.02,928.45 745.49,934.36 744.82,934.81 744.68,935.09 744.66,935.41 744.77,935.75 745.01,936.14 739.89,939.98 734.11,931.97 739.40,928.37 740.18,928.93 740.73,929.01 741.39,928.96 742.15,928.77">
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
    <junction id="440765482" type="priority" x="771.12" y="935.39" incLanes="37601918_0" intLanes=":440765482_0_0" shape="771.12,935.39 770.49,938.53 771.12,935.39">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="442839521" type="dead_end" x="822.53" y="729.77" incLanes="37593791#0_0 -37593791#1_0 37752126#1_0" intLanes="" shape="819.85,727.51 826.00,729.29 825.10,732.15 821.87,730.67 812.77,723.83 811.10,726.56 808.43,725.22 813.56,723.85 822.64,726.09 820.98,728.83 820.30,728.47 820.05,728.31 819.87,728.12 819.80,727.87"/>
    <junction id="442839527" type="right_before_left" x="819.83" y="753.25" incLanes="37752125#1_0 -26562404#1_0 26562404#0_0" intLanes=":442839527_0_0 :442839527_1_0 :442839527_2_0 :442839527_3_0 :442839527_4_0 :442839527_5_0 :442839527_6_0 :442839527_7_0 :442839527_8_0" shape="818.49,747.76 824.47,750.04 824.33,750.88 824.42,751.23 824.62,751.53 824.92,751.79 825.34,752.00 822.97,757.94 814.37,754.68 816.55,748.66 817.39,748.79 817.74,748.69 818.04,748.49 818.29,748.18">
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
    <junction id="442839529" type="right_before_left" x="834.51" y="759.09" incLanes="-37752125#0_0 -26562404#2_0 26562404#1_0" intLanes=":442839529_0_0 :442839529_1_0 :442839529_2_0 :442839529_3_0 :442839529_4_0 :442839529_5_0 :442839529_6_0 :442839529_7_0 :442839529_8_0" shape="833.18,753.50 839.18,755.75 839.04,756.60 839.13,756.94 839.33,757.24 839.64,757.49 840.05,757.68 837.89,763.70 828.90,760.30 831.26,754.35 832.10,754.51 832.44,754.42 832.74,754.22 832.98,753.92">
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
    <junction id="442839558" type="priority" x="827.59" y="732.85" incLanes="37752125#0_0 -37752125#1_0 37752126#0_0 -37752126#1_0" intLanes=":442839558_0_0 :442839558_1_0 :442839558_2_0 :442839558_3_0" shape="826.71,726.83 832.82,729.94 831.27,732.31 830.25,734.73 829.28,737.25 828.52,739.35 828.11,740.48 822.13,738.21 817.78,737.52 816.86,731.18 817.06,730.19 820.39,724.72">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="442839576" type="dead_end" x="826.22" y="733.05" incLanes="-37752126#0_0" intLanes="" shape="826.22,733.05 825.76,729.88 826.22,733.05"/>
    <junction id="445067630" type="dead_end" x="172.06" y="892.73" incLanes="-58149866#0_0" intLanes="" shape="172.06,892.73 171.83,889.54 172.06,892.73"/>
    <junction id="445100348" type="priority" x="308.81" y="969.86" incLanes="25068700_0 25068700_1" intLanes=":445100348_0_0" shape="308.81,969.86 303.76,968.61 308.81,969.86">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="450519041" type="dead_end" x="861.22" y="854.00" incLanes="-38227185_0 37593790#1_0" intLanes="" shape="862.34,851.00 860.38,857.09 860.12,857.01 862.03,850.90"/>
    <junction id="467011002" type="priority" x="550.07" y="661.50" incLanes="-39085064_0 8034799#5_0 8034799#5_1 -8034799#6_0 -8034799#6_1 :467011002_w1_0" intLanes=":467011002_0_0 :467011002_1_0 :467011002_c0_0" shape="557.19,658.62 556.91,665.01 556.08,665.14 555.80,665.33 555.60,665.62 555.49,665.98 555.47,666.44 545.08,666.85 544.73,657.37 555.12,657.03 555.38,657.87 555.67,658.17 556.07,658.40 556.58,658.55">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="467011004" type="priority" x="652.81" y="670.46" incLanes="4314834#2_0 4314834#2_1 4314834#2_2 39085064_0 :467011004_w1_0" intLanes=":467011004_0_0 :467011004_0_1 :467011004_c0_0" shape="651.16,665.52 659.08,668.32 656.03,677.20 648.07,674.52 648.17,673.71 648.05,673.40 647.83,673.16 647.50,672.99 647.06,672.89 647.94,666.55 649.51,666.61 650.11,666.48 650.58,666.26 650.94,665.94">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="467106195" type="priority" x="430.82" y="461.27" incLanes="-27059110#1_0 27059110#0_0 25363167_0" intLanes=":467106195_0_0 :467106195_1_0 :467106195_2_0 :467106195_3_0" shape="427.74,456.59 437.08,459.65 435.37,460.38 434.80,461.23 434.42,462.41 434.22,463.90 434.21,465.72 427.82,465.99 427.62,465.16 427.39,464.87 427.09,464.66 426.71,464.54 426.25,464.50 426.20,458.10 427.04,457.93 427.34,457.72 427.55,457.43 427.69,457.05">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="480440288" type="priority" x="997.67" y="517.75" incLanes="-33049407#5_0 -33049407#5_1 33049407#4_0 33049407#4_1 64797654#7_0 64797654#7_1" intLanes=":480440288_0_0 :480440288_1_0 :480440288_9_0 :480440288_3_0 :480440288_4_0 :480440288_5_0 :480440288_6_0 :480440288_7_0 :480440288_8_0" shape="1001.96,514.45 995.79,522.82 993.32,520.97 999.65,512.71">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="010000000" foes="010000000" cont="0"/>
        <request index="2" response="011011000" foes="011011000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000000" foes="011000100" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000000" foes="000100110" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="48999821" type="dead_end" x="1467.14" y="2141.25" incLanes="" intLanes="" shape="1465.64,2140.70 1468.64,2141.80"/>
    <junction id="48999923" type="priority" x="386.72" y="955.40" incLanes="23335805#1_0" intLanes=":48999923_0_0" shape="388.68,954.30 387.65,957.40 384.81,956.43 385.87,953.41">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="513585702" type="dead_end" x="249.78" y="553.38" incLanes="66654719#1_0" intLanes="" shape="249.78,553.38 249.34,550.21 249.78,553.38"/>
    <junction id="53251264" type="priority" x="648.59" y="997.37" incLanes="7782975#4_0 7782975#4_1 -108892340#0_0 -108892340#0_1 :53251264_w1_0" intLanes=":53251264_0_0 :53251264_1_0 :53251264_c0_0" shape="651.48,990.48 655.57,1000.04 652.45,1001.05 649.65,1001.27 647.19,1000.71 645.06,999.35 643.26,997.20 641.79,994.26">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="560140373" type="priority" x="385.19" y="635.53" incLanes="30425847#2_0 30425847#2_1 30425847#2_2 -44068783_0" intLanes=":560140373_0_0 :560140373_0_1 :560140373_2_0 :560140373_3_0 :560140373_4_0" shape="389.54,630.20 389.78,638.60 388.94,638.83 388.64,639.10 388.42,639.47 388.28,639.94 388.22,640.52 381.82,640.29 381.69,639.46 381.49,639.18 381.20,638.97 380.83,638.86 380.38,638.82 380.21,630.42">
        <request index="0" response="00000" foes="01000" cont="0"/>
        <request index="1" response="00000" foes="01000" cont="0"/>
        <request index="2" response="00000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00100" foes="00100" cont="0"/>
    </junction>
    <junction id="560140375" type="priority" x="419.49" y="766.11" incLanes="44068783_0" intLanes=":560140375_0_0" shape="419.49,766.11 418.92,769.26 419.49,766.11">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="564631546" type="priority" x="635.56" y="964.03" incLanes="-44419041_0 108892340#0_0 108892340#0_1 -108892340#1_0 -108892340#1_1 :564631546_w0_0 :564631546_w1_0 :564631546_w2_0" intLanes=":564631546_0_0 :564631546_1_0 :564631546_2_0 :564631546_7_0 :564631546_4_0 :564631546_5_0 :564631546_8_0 :564631546_c0_0 :564631546_c1_0 :564631546_c2_0" shape="640.73,958.66 642.99,964.64 642.27,965.09 642.08,965.39 641.99,965.73 642.01,966.13 642.14,966.57 632.45,970.36 629.02,961.68 638.68,957.83 639.16,958.54 639.47,958.73 639.84,958.81 640.26,958.79">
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
    <junction id="564631547" type="priority" x="700.39" y="939.53" incLanes="44419041_0" intLanes=":564631547_0_0" shape="700.39,939.53 701.52,942.52 700.39,939.53">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="59612368" type="dead_end" x="194.32" y="513.08" incLanes="7745716#6_0 7745716#6_1" intLanes="" shape="194.25,509.48 194.35,514.68"/>
    <junction id="59824154" type="priority" x="816.25" y="371.99" incLanes="-33049407#2_0 -33049407#2_1 33049407#1_0 33049407#1_1 64797654#4_0 64797654#4_1" intLanes=":59824154_0_0 :59824154_1_0 :59824154_9_0 :59824154_3_0 :59824154_4_0 :59824154_5_0 :59824154_6_0 :59824154_7_0 :59824154_8_0" shape="820.69,368.90 814.14,376.97 811.81,375.09 818.36,367.00">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="010000000" foes="010000000" cont="0"/>
        <request index="2" response="011011000" foes="011011000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000000" foes="011000100" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000000" foes="000100110" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="59824195" type="priority" x="1024.70" y="537.67" incLanes="-33049407#6_0 -33049407#6_1 33049407#5_0 33049407#5_1 64797654#8_0 64797654#8_1" intLanes=":59824195_0_0 :59824195_1_0 :59824195_9_0 :59824195_3_0 :59824195_4_0 :59824195_5_0 :59824195_6_0 :59824195_7_0 :59824195_8_0" shape="1028.70,534.06 1023.06,542.80 1020.49,541.02 1026.66,532.65">
        <request index="0" response="000000000" foes="100100000" cont="0"/>
        <request index="1" response="010000000" foes="010000000" cont="0"/>
        <request index="2" response="011011000" foes="011011000" cont="1"/>
        <request index="3" response="001000000" foes="001000100" cont="0"/>
        <request index="4" response="011000000" foes="011000100" cont="0"/>
        <request index="5" response="111000001" foes="111000001" cont="0"/>
        <request index="6" response="000000000" foes="000111100" cont="0"/>
        <request index="7" response="000000000" foes="000100110" cont="0"/>
        <request index="8" response="000000001" foes="000100001" cont="0"/>
    </junction>
    <junction id="602783338" type="dead_end" x="830.61" y="681.14" incLanes="47328513_0" intLanes="" shape="830.61,681.14 827.50,680.41 830.61,681.14"/>
    <junction id="62004677" type="right_before_left" x="657.49" y="524.20" incLanes="9363503#1_0 9363503#1_1 7745711#0_0 7745711#0_1 :62004677_w1_0" intLanes=":62004677_0_0 :62004677_1_0 :62004677_c0_0" shape="654.88,518.41 660.00,519.33 660.01,520.20 660.17,520.53 660.44,520.78 660.80,520.96 661.26,521.06 660.59,526.22 652.65,525.51 652.97,520.32 653.87,520.15 654.22,519.89 654.51,519.51 654.73,519.02">
        <request index="0" response="000" foes="110" cont="0"/>
        <request index="1" response="001" foes="001" cont="0"/>
        <request index="2" response="001" foes="001" cont="0"/>
    </junction>
    <junction id="622336943" type="dead_end" x="334.24" y="449.39" incLanes="49042724_0 -49042723#0_0" intLanes="" shape="336.57,447.12 332.90,452.36 332.18,451.83 331.95,451.62 331.75,451.39 331.52,451.08 331.24,450.66"/>
    <junction id="622336955" type="dead_end" x="341.09" y="430.37" incLanes="-49042723#1_0 49042723#0_0 49042728_0" intLanes="" shape="345.62,426.91 345.97,433.30 336.58,433.82 336.23,427.43 337.65,425.83 344.04,425.50"/>
    <junction id="622336960" type="priority" x="365.98" y="428.99" incLanes="50005239#0_0 49042723#1_0 -50005239#1_0" intLanes=":622336960_0_0 :622336960_1_0 :622336960_2_0 :622336960_3_0" shape="369.33,433.67 362.93,433.87 362.74,433.04 362.52,432.76 362.22,432.57 361.84,432.47 361.39,432.45 361.03,426.06 362.51,424.48 368.90,424.10">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="622336968" type="priority" x="365.79" y="425.79" incLanes="50005239#1_0 -49042726#0_0 -50005239#2_0" intLanes=":622336968_0_0 :622336968_1_0 :622336968_2_0 :622336968_3_0" shape="369.26,430.29 362.87,430.67 361.28,429.26 360.90,422.87 361.72,422.66 362.00,422.43 362.19,422.13 362.29,421.75 362.31,421.29 368.70,420.90">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="622336972" type="dead_end" x="343.48" y="427.11" incLanes="49042726#0_0 -49042726#1_0 -49042727_0" intLanes="" shape="348.03,423.64 348.41,430.02 339.05,430.59 338.65,424.21 340.08,422.50 346.47,422.23 346.67,423.05 346.89,423.33 347.19,423.52 347.57,423.62"/>
    <junction id="622336980" type="dead_end" x="340.93" y="427.27" incLanes="49042726#1_0 -49042728_0 -49042726#2_0" intLanes="" shape="345.39,423.78 345.79,430.17 344.37,431.82 337.98,432.15 336.40,430.74 336.03,424.35"/>
    <junction id="622336990" type="priority" x="325.00" y="404.20" incLanes="5088373#3_0 5088373#3_1 49042726#2_0 -5088373#4_0 -5088373#4_1 :622336990_w1_0" intLanes=":622336990_0_0 :622336990_1_0 :622336990_c0_0" shape="329.28,398.64 330.12,409.01 329.30,409.24 329.03,409.47 328.84,409.78 328.75,410.16 328.75,410.62 322.37,411.15 322.13,410.33 321.90,410.05 321.59,409.86 321.21,409.77 320.75,409.76 319.90,399.40">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="622336999" type="priority" x="342.03" y="402.83" incLanes="5088373#2_0 5088373#2_1 49042727_0 -5088373#3_0 -5088373#3_1 :622336999_w1_0" intLanes=":622336999_0_0 :622336999_1_0 :622336999_c0_0" shape="346.21,397.27 347.05,407.64 346.23,407.88 345.96,408.13 345.77,408.46 345.67,408.87 345.66,409.36 339.27,409.77 339.05,408.96 338.83,408.68 338.52,408.50 338.14,408.40 337.68,408.40 336.85,398.03">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="633292230" type="dead_end" x="849.47" y="850.33" incLanes="49844607_0 -37593790#1_0 37593790#0_0" intLanes="" shape="847.96,844.78 854.03,846.83 853.92,847.67 854.03,848.01 854.24,848.29 854.56,848.52 854.98,848.70 853.07,854.81 844.18,852.11 845.98,845.97 846.84,846.03 847.20,845.89 847.50,845.63 847.76,845.26"/>
    <junction id="63357043" type="priority" x="1137.58" y="0.00" incLanes="159243113_0 159243113_1" intLanes=":63357043_0_0" shape="1137.58,-0.00 1142.42,1.90 1137.58,-0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="634580663" type="priority" x="381.31" y="508.05" incLanes="5563258#2_0 7745716#3_0 7745716#3_1" intLanes=":634580663_0_0" shape="378.12,502.80 384.52,502.82 384.68,503.64 384.89,503.93 385.18,504.12 385.56,504.23 386.02,504.25 386.23,509.45 376.72,509.74 376.62,504.54 377.45,504.33 377.74,504.09 377.95,503.75 378.08,503.33">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="634580664" type="priority" x="520.03" y="503.65" incLanes="7745716#0_0 7745716#0_1 -27059094_0" intLanes=":634580664_0_0 :634580664_1_0 :634580664_2_0 :634580664_3_0" shape="524.53,499.98 524.60,505.18 523.75,505.44 523.43,505.75 523.18,506.18 523.01,506.74 522.90,507.41 516.53,506.84 516.44,506.01 516.26,505.73 515.98,505.53 515.62,505.42 515.17,505.39 515.02,500.19">
        <request index="0" response="0000" foes="0100" cont="0"/>
        <request index="1" response="0000" foes="1100" cont="0"/>
        <request index="2" response="0011" foes="0011" cont="0"/>
        <request index="3" response="0010" foes="0010" cont="0"/>
    </junction>
    <junction id="667901703" type="priority" x="924.94" y="962.46" incLanes="-52572951#1_0 36943288#0_0 52572951#0_0 -36943288#1_0 :667901703_w1_0" intLanes=":667901703_0_0 :667901703_1_0 :667901703_2_0 :667901703_3_0 :667901703_c0_0" shape="923.58,956.79 929.60,959.00 929.52,959.85 929.63,960.19 929.84,960.47 930.15,960.70 930.56,960.87 928.64,966.97 927.79,966.88 927.45,967.00 927.17,967.21 926.94,967.53 926.76,967.96 920.39,966.88 920.62,965.50 920.54,964.97 920.32,964.53 919.97,964.19 919.49,963.94 921.60,957.90 922.49,958.01 922.85,957.89 923.15,957.64 923.39,957.28">
        <request index="0" response="00000" foes="11000" cont="0"/>
        <request index="1" response="00100" foes="10100" cont="0"/>
        <request index="2" response="00000" foes="10010" cont="0"/>
        <request index="3" response="00001" foes="00001" cont="0"/>
        <request index="4" response="00111" foes="00111" cont="0"/>
    </junction>
    <junction id="667901706" type="dead_end" x="934.08" y="925.48" incLanes="52572950#0_0 52572951#1_0 -52572950#1_0" intLanes="" shape="944.32,935.72 936.26,937.66 935.52,937.39 935.24,937.44 935.01,937.62 934.84,937.93 934.73,938.36 928.69,935.71 929.17,932.63 929.51,930.04 929.70,927.97 929.73,926.40 929.61,925.33 929.34,924.78 935.29,921.49 937.75,924.05 939.15,926.30 939.99,928.41 940.79,930.57 942.06,932.95"/>
    <junction id="667901708" type="priority" x="929.34" y="920.51" incLanes="36943296#0_0 52572950#1_0 -36943296#1_0" intLanes=":667901708_0_0 :667901708_4_0 :667901708_2_0 :667901708_5_0" shape="927.26,916.22 933.40,918.01 933.50,919.74 934.00,920.27 934.66,920.80 935.38,921.45 936.05,922.38 931.50,927.44 930.30,927.54 924.25,925.45">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="1"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="1"/>
    </junction>
    <junction id="667901709" type="priority" x="914.71" y="992.68" incLanes="-52572951#0_0 7782975#1_0 7782975#1_1 -7782975#2_0 -7782975#2_1 :667901709_w1_0" intLanes=":667901709_0_0 :667901709_1_0 :667901709_c0_0" shape="914.19,985.21 920.16,987.54 920.01,988.38 920.10,988.72 920.30,989.02 920.60,989.26 921.02,989.46 917.43,999.22 908.85,996.21 912.14,986.34 913.00,986.43 913.37,986.30 913.69,986.05 913.96,985.69">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="70936994" type="right_before_left" x="672.50" y="441.30" incLanes="-5724308#2_0 -5724308#2_1 5724308#1_0 5724308#1_1 :70936994_w1_0 :70936994_w2_0 :70936994_w0_0" intLanes=":70936994_0_0 :70936994_1_0 :70936994_2_0 :70936994_3_0 :70936994_4_0 :70936994_5_0 :70936994_c0_0 :70936994_c1_0 :70936994_c2_0" shape="677.95,437.70 674.51,447.51 673.69,447.40 673.38,447.51 673.13,447.73 672.94,448.06 672.82,448.49 667.71,447.57 667.78,446.26 667.66,445.75 667.44,445.34 667.12,445.03 666.70,444.82 670.04,434.97">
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
    <junction id="721437426" type="dead_end" x="267.44" y="892.82" incLanes="61284122_0 -58149866#1_0 58149866#0_0" intLanes="" shape="277.61,887.16 279.06,893.40 278.40,893.65 278.31,893.80 278.37,893.96 278.60,894.14 278.98,894.33 276.43,900.20 274.09,899.08 272.38,898.12 270.97,897.31 269.52,896.66 267.70,896.17 265.16,895.84 265.68,889.46 268.26,889.56 270.15,889.40 271.70,889.02 273.23,888.48 275.09,887.85"/>
    <junction id="765703076" type="priority" x="731.91" y="1399.58" incLanes="23335805#0_0 61284120_0" intLanes=":765703076_0_0" shape="734.06,1399.97 731.38,1401.70 729.76,1399.14 732.41,1397.42">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="765703090" type="dead_end" x="546.88" y="998.44" incLanes="-61284122_0 58149866#1_0" intLanes="" shape="546.88,994.02 551.30,998.65 548.35,1000.52 546.88,1000.76 545.41,1000.52 543.94,999.82 542.46,998.65"/>
    <junction id="769233907" type="dead_end" x="1391.69" y="895.47" incLanes="" intLanes="" shape="1391.39,898.66 1392.18,890.29"/>
    <junction id="806386164" type="dead_end" x="339.71" y="527.30" incLanes="-66654719#0_0" intLanes="" shape="339.71,527.30 342.91,527.21 339.71,527.30"/>
    <junction id="806390749" type="priority" x="302.24" y="595.78" incLanes="26384237#1_0 -26384237#2_0" intLanes=":806390749_0_0 :806390749_1_0" shape="302.20,592.58 302.28,598.98 302.20,592.58">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="853135507" type="dead_end" x="344.27" y="533.26" incLanes="-71763552_0 71763553_0" intLanes="" shape="344.46,530.04 344.92,536.42 344.30,536.46 344.09,536.45 343.87,536.43 343.61,536.39 343.26,536.32"/>
    <junction id="853135513" type="dead_end" x="339.86" y="532.42" incLanes="-71763553_0 -66654719#1_0 66654719#0_0" intLanes="" shape="345.85,530.30 344.66,536.59 343.23,537.81 336.83,538.01 336.54,528.45 342.94,528.26"/>
    <junction id="853135516" type="priority" x="364.29" y="531.80" incLanes="-26384275#2_0 71763552_0 26384275#1_0" intLanes=":853135516_0_0 :853135516_1_0 :853135516_2_0 :853135516_3_0" shape="367.62,536.56 361.23,536.73 361.04,535.91 360.82,535.64 360.52,535.45 360.15,535.35 359.69,535.34 359.22,528.96 360.20,528.72 360.54,528.49 360.77,528.18 360.91,527.79 360.94,527.33 367.34,527.12">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="0100" cont="0"/>
        <request index="2" response="0000" foes="0010" cont="0"/>
        <request index="3" response="0001" foes="0001" cont="0"/>
    </junction>
    <junction id="979119480" type="dead_end" x="634.36" y="360.44" incLanes="177688392_0" intLanes="" shape="634.36,360.44 637.47,361.18 634.36,360.44"/>
    <junction id="cluster_104171179_28142770_28298581_28298587" type="traffic_light" x="671.02" y="639.20" incLanes="166445405_0 166445405_1 166445405_2 166445407_0 166445407_1 166445407_2 4314834#3_0 4314834#3_1 4314834#3_2 166445412_0 166445412_1 166445412_2" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_20_0 :cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_21_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_13_0 :cluster_104171179_28142770_28298581_28298587_22_0 :cluster_104171179_28142770_28298581_28298587_15_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1 :cluster_104171179_28142770_28298581_28298587_18_0 :cluster_104171179_28142770_28298581_28298587_23_0" shape="677.18,626.82 674.89,625.98 673.66,630.53 673.52,634.55 674.46,638.05 676.47,641.01 679.57,643.45 683.75,645.36 685.29,641.33 680.66,640.02 676.57,639.80 673.02,640.68 670.01,642.65 667.54,645.72 665.60,649.89 667.36,650.63 668.70,646.33 668.89,642.72 667.93,639.78 665.82,637.51 662.56,635.92 658.15,635.01 657.54,638.50 662.20,638.88 666.30,638.32 669.85,636.84 672.84,634.43 675.29,631.09" radius="15.00">
        <request index="0"  response="00000000000000000000" foes="00000000000011000000" cont="0"/>
        <request index="1"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01111110000111000000" cont="0"/>
        <request index="3"  response="00000001100000000000" foes="01110001101111000000" cont="0"/>
        <request index="4"  response="01000001100000000000" foes="01000001100000000000" cont="1"/>
        <request index="5"  response="00000001100000000000" foes="00000001100000000000" cont="0"/>
        <request index="6"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="7"  response="00000011100000001111" foes="11000011100000001111" cont="0"/>
        <request index="8"  response="00110011100000001110" foes="00110111100000001110" cont="0"/>
        <request index="9"  response="00110000000000001000" foes="00110000000000001000" cont="1"/>
        <request index="10" response="00000000000000000000" foes="00110000000000000000" cont="0"/>
        <request index="11" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="12" response="00000000000000000000" foes="01110000000111111000" cont="0"/>
        <request index="13" response="00000000000000000110" foes="11110000000111000110" cont="0"/>
        <request index="14" response="00000000000100000110" foes="00000000000100000110" cont="1"/>
        <request index="15" response="00000000000000000110" foes="00000000000000000110" cont="0"/>
        <request index="16" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="17" response="00000011110000001110" foes="00000011111100001110" cont="0"/>
        <request index="18" response="00000011100011001110" foes="00000011100011011110" cont="0"/>
        <request index="19" response="00000010000011000000" foes="00000010000011000000" cont="1"/>
    </junction>
    <junction id="cluster_26153648_34043448" type="priority" x="618.97" y="864.29" incLanes="23204862_0 23204862_1 23204862_2 4314834#0_0 4314834#0_1 4314834#0_2 -4304448#1_0 -4304448#1_1 :cluster_26153648_34043448_w2_0 :cluster_26153648_34043448_w3_0 :cluster_26153648_34043448_w0_0" intLanes=":cluster_26153648_34043448_11_0 :cluster_26153648_34043448_1_0 :cluster_26153648_34043448_1_1 :cluster_26153648_34043448_12_0 :cluster_26153648_34043448_4_0 :cluster_26153648_34043448_4_1 :cluster_26153648_34043448_6_0 :cluster_26153648_34043448_13_0 :cluster_26153648_34043448_8_0 :cluster_26153648_34043448_9_0 :cluster_26153648_34043448_10_0 :cluster_26153648_34043448_c0_0 :cluster_26153648_34043448_c1_0 :cluster_26153648_34043448_c2_0" shape="619.13,856.90 619.43,856.90 619.04,871.33 618.30,871.30 617.81,870.12 617.14,869.65 616.20,869.26 614.98,868.95 613.48,868.71 614.70,858.39 617.11,858.45 617.96,858.27 618.58,857.95 618.97,857.50">
        <request index="0"  response="01000000000000" foes="01010001000000" cont="1"/>
        <request index="1"  response="00000000000000" foes="00001111000000" cont="0"/>
        <request index="2"  response="00000000000000" foes="00001111000000" cont="0"/>
        <request index="3"  response="00001000110000" foes="10001000110000" cont="1"/>
        <request index="4"  response="00000000000000" foes="10101000001000" cont="0"/>
        <request index="5"  response="00000000000000" foes="10101000001000" cont="0"/>
        <request index="6"  response="01000000000111" foes="01111000000111" cont="0"/>
        <request index="7"  response="00000000000110" foes="00100000000110" cont="1"/>
        <request index="8"  response="00000000000110" foes="01000000000110" cont="0"/>
        <request index="9"  response="10000001110110" foes="11000001111110" cont="0"/>
        <request index="10" response="00000001000001" foes="01000001000001" cont="0"/>
        <request index="11" response="00000011110000" foes="00000011110000" cont="0"/>
        <request index="12" response="00011100000000" foes="00011101000001" cont="0"/>
        <request index="13" response="00000000111000" foes="00001000111000" cont="0"/>
    </junction>
    <junction id="cluster_26153656_34673725" type="priority" x="548.94" y="626.67" incLanes="30425847#0_0 30425847#0_1 30425847#0_2 8034799#6_0 8034799#6_1 23209601#2_0 23209601#2_1 23209601#2_2 25363135#2_0 25363135#2_1 :cluster_26153656_34673725_w1_0 :cluster_26153656_34673725_w2_0 :cluster_26153656_34673725_w3_0 :cluster_26153656_34673725_w4_0 :cluster_26153656_34673725_w5_0 :cluster_26153656_34673725_w0_0" intLanes=":cluster_26153656_34673725_18_0 :cluster_26153656_34673725_1_0 :cluster_26153656_34673725_1_1 :cluster_26153656_34673725_3_0 :cluster_26153656_34673725_19_0 :cluster_26153656_34673725_5_0 :cluster_26153656_34673725_6_0 :cluster_26153656_34673725_7_0 :cluster_26153656_34673725_8_0 :cluster_26153656_34673725_20_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_10_1 :cluster_26153656_34673725_12_0 :cluster_26153656_34673725_21_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_15_0 :cluster_26153656_34673725_16_0 :cluster_26153656_34673725_17_0 :cluster_26153656_34673725_c0_0 :cluster_26153656_34673725_c1_0 :cluster_26153656_34673725_c2_0 :cluster_26153656_34673725_c3_0 :cluster_26153656_34673725_c4_0 :cluster_26153656_34673725_c5_0" shape="556.14,627.23 556.15,626.54 555.03,627.13 554.66,627.89 554.41,628.95 554.29,630.32 554.29,632.01 543.89,632.35 543.56,629.19 543.25,628.09 542.84,627.31 542.32,626.86 541.70,626.74 541.70,627.06 542.81,626.41 543.19,625.61 543.44,624.49 543.58,623.05 543.59,621.30 553.99,621.04 554.29,624.45 554.60,625.65 555.01,626.51 555.52,627.04">
        <request index="0"  response="010000000000000000000000" foes="010001100001000001000000" cont="1"/>
        <request index="1"  response="000000000000000000000000" foes="000101011111000011000000" cont="0"/>
        <request index="2"  response="000000000000000000000000" foes="000101011111000011000000" cont="0"/>
        <request index="3"  response="000010000000111000000000" foes="000011011000111111000000" cont="0"/>
        <request index="4"  response="000000010000110000000000" foes="100001010000110000000000" cont="1"/>
        <request index="5"  response="100000000000110000000000" foes="100010000000110000000000" cont="0"/>
        <request index="6"  response="000000000001110000001111" foes="010010110001110000001111" cont="0"/>
        <request index="7"  response="000100001001110000001110" foes="000110001011110000001110" cont="0"/>
        <request index="8"  response="000000001000001000001000" foes="000010001000001000001000" cont="0"/>
        <request index="9"  response="000010000000000000000000" foes="001010001000000100001000" cont="1"/>
        <request index="10" response="000000000000000000000000" foes="101000011000000011111000" cont="0"/>
        <request index="11" response="000000000000000000000000" foes="101000011000000011111000" cont="0"/>
        <request index="12" response="010000000000000000000111" foes="011000111000000011000111" cont="0"/>
        <request index="13" response="000000000000000010000110" foes="001100000000000010000110" cont="1"/>
        <request index="14" response="000100000000000000000110" foes="010100000000000000000110" cont="0"/>
        <request index="15" response="000000000001111000001110" foes="010010000001111110001110" cont="0"/>
        <request index="16" response="100000000001110001001110" foes="110000000001110001011110" cont="0"/>
        <request index="17" response="000000000001000001000001" foes="010000000001000001000001" cont="0"/>
        <request index="18" response="000000000000000000011111" foes="000000000000000000011111" cont="0"/>
        <request index="19" response="000000001000000111100000" foes="000000001000001111101000" cont="0"/>
        <request index="20" response="000000000010000000000110" foes="000000000110000010000110" cont="0"/>
        <request index="21" response="000000000011111000000000" foes="000000000011111000000000" cont="0"/>
        <request index="22" response="000000111100000001000000" foes="000000111101000001000001" cont="0"/>
        <request index="23" response="000000000000110000010000" foes="000000010000110000110000" cont="0"/>
    </junction>
    <junction id="cluster_269964112_269964114" type="priority" x="867.78" y="712.97" incLanes="-38167741#1_0 -38167741#1_1 61734682#1_0 61734682#1_1 61734682#1_2 38167738#8_0 38167738#8_1 23207363#0_0 23207363#0_1 23207363#0_2 :cluster_269964112_269964114_w1_0 :cluster_269964112_269964114_w2_0 :cluster_269964112_269964114_w3_0 :cluster_269964112_269964114_w4_0 :cluster_269964112_269964114_w5_0 :cluster_269964112_269964114_w0_0" intLanes=":cluster_269964112_269964114_0_0 :cluster_269964112_269964114_1_0 :cluster_269964112_269964114_2_0 :cluster_269964112_269964114_3_0 :cluster_269964112_269964114_18_0 :cluster_269964112_269964114_5_0 :cluster_269964112_269964114_5_1 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_19_0 :cluster_269964112_269964114_9_0 :cluster_269964112_269964114_10_0 :cluster_269964112_269964114_11_0 :cluster_269964112_269964114_12_0 :cluster_269964112_269964114_20_0 :cluster_269964112_269964114_14_0 :cluster_269964112_269964114_14_1 :cluster_269964112_269964114_16_0 :cluster_269964112_269964114_21_0 :cluster_269964112_269964114_c0_0 :cluster_269964112_269964114_c1_0 :cluster_269964112_269964114_c2_0 :cluster_269964112_269964114_c3_0 :cluster_269964112_269964114_c4_0 :cluster_269964112_269964114_c5_0" shape="864.58,705.70 874.46,708.98 873.85,711.00 873.48,712.70 873.35,714.09 873.45,715.16 873.79,715.92 874.37,716.35 874.84,715.27 873.59,715.48 872.94,716.14 872.28,717.17 871.62,718.57 870.93,720.33 861.13,716.87 861.76,714.89 862.14,713.23 862.29,711.87 862.19,710.81 861.85,710.07 861.27,709.63 860.77,710.86 862.02,710.62 862.65,709.94 863.29,708.90 863.93,707.49">
        <request index="0"  response="010000000000000001100000" foes="010001000000000001100000" cont="0"/>
        <request index="1"  response="000000011110000011100000" foes="001001011111100011100000" cont="0"/>
        <request index="2"  response="000010011100010011100000" foes="000011011100010111100000" cont="0"/>
        <request index="3"  response="000000010000010000010000" foes="000001010000010000010000" cont="0"/>
        <request index="4"  response="000001000000000000000000" foes="000101010000010000001000" cont="1"/>
        <request index="5"  response="000000000000000000000000" foes="010100110000110000000111" cont="0"/>
        <request index="6"  response="000000000000000000000000" foes="010100110000110000000111" cont="0"/>
        <request index="7"  response="001000001110000000000000" foes="001100001111110000000110" cont="0"/>
        <request index="8"  response="000000001100000000000100" foes="000110001100000000000100" cont="1"/>
        <request index="9"  response="000010001100000000000000" foes="001010001100000000000000" cont="0"/>
        <request index="10" response="000000011100000011110000" foes="001001011100000011111100" cont="0"/>
        <request index="11" response="010000011100000011100010" foes="011000111100000011100010" cont="0"/>
        <request index="12" response="000000000010000010000010" foes="001000000010000010000010" cont="0"/>
        <request index="13" response="001000000000000000000000" foes="101000000001000010000010" cont="1"/>
        <request index="14" response="000000000000000000000000" foes="100010000000111110000110" cont="0"/>
        <request index="15" response="000000000000000000000000" foes="100010000000111110000110" cont="0"/>
        <request index="16" response="000001000000000001110000" foes="100001000000110001111110" cont="0"/>
        <request index="17" response="000000000000100001100000" foes="110000000000100001100000" cont="1"/>
        <request index="18" response="000000000000010000001111" foes="000000010000010000011111" cont="0"/>
        <request index="19" response="000000001100000100000000" foes="000000001100001100000100" cont="0"/>
        <request index="20" response="000000000000000111110000" foes="000000000000000111110000" cont="0"/>
        <request index="21" response="000000000001111000000010" foes="000000000011111010000010" cont="0"/>
        <request index="22" response="000000100000000001100000" foes="000000100000100001100001" cont="0"/>
        <request index="23" response="000000111110000000000000" foes="000000111110000000000000" cont="0"/>
    </junction>
    <junction id="cluster_270703615_622360014" type="dead_end" x="381.82" y="469.08" incLanes="5563258#0_0 -25363167_0 -5563258#2_0 -49047248_0" intLanes="" shape="379.39,456.37 385.78,456.79 385.89,457.62 386.08,457.91 386.36,458.12 386.73,458.24 387.18,458.28 387.20,464.68 385.75,466.53 385.24,468.83 384.87,472.06 384.64,476.20 384.56,481.26 378.16,481.25 377.99,480.41 377.76,480.12 377.45,479.90 377.05,479.77 376.57,479.72 376.76,473.32 377.72,471.45 378.17,469.10 378.60,465.80 379.01,461.56"/>
    <junction id="cluster_339975567_43242046" type="priority" x="929.45" y="527.76" incLanes="-38167741#5_0 -38167741#5_1 30738461_0 38167741#3_0 38167741#3_1 5724307_0 5724307_1 :cluster_339975567_43242046_w1_0 :cluster_339975567_43242046_w2_0 :cluster_339975567_43242046_w3_0 :cluster_339975567_43242046_w0_0" intLanes=":cluster_339975567_43242046_16_0 :cluster_339975567_43242046_1_0 :cluster_339975567_43242046_17_0 :cluster_339975567_43242046_18_0 :cluster_339975567_43242046_4_0 :cluster_339975567_43242046_5_0 :cluster_339975567_43242046_6_0 :cluster_339975567_43242046_7_0 :cluster_339975567_43242046_19_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_20_0 :cluster_339975567_43242046_21_0 :cluster_339975567_43242046_12_0 :cluster_339975567_43242046_13_0 :cluster_339975567_43242046_14_0 :cluster_339975567_43242046_15_0 :cluster_339975567_43242046_c0_0 :cluster_339975567_43242046_c1_0 :cluster_339975567_43242046_c2_0 :cluster_339975567_43242046_c3_0" shape="926.86,520.12 936.36,524.35 936.28,525.25 936.49,525.70 936.86,526.14 937.39,526.57 938.08,527.00 934.99,532.60 934.04,532.86 933.50,533.54 932.93,534.60 932.32,536.02 931.67,537.81 921.82,534.48 921.95,533.36 921.79,532.90 921.49,532.51 921.04,532.18 920.44,531.92 923.84,522.09 925.00,522.15 925.52,521.92 926.01,521.50 926.45,520.90">
        <request index="0"  response="10000000000000000000" foes="10011000010000100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100000001100000000" foes="00110110001111100000" cont="1"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="1"/>
        <request index="4"  response="00010000001000000000" foes="00110100001000001000" cont="0"/>
        <request index="5"  response="00000000011000000111" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000111011000000110" foes="01100111111000000110" cont="0"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100010000010000100" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000000000000000011" foes="11001110000001100011" cont="1"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="1"/>
        <request index="12" response="01000000000000000010" foes="11000000100001000010" cont="0"/>
        <request index="13" response="00000000011100000110" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000011000110110" foes="10010000011001111110" cont="0"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="0"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>

    <junction id=":1367507447_7_0" type="internal" x="553.49" y="679.65" incLanes=":1367507447_3_0" intLanes=":1367507447_2_0 :1367507447_6_0 :1367507447_c0_0 :1367507447_c1_0"/>
    <junction id=":1367507447_8_0" type="internal" x="549.64" y="675.43" incLanes=":1367507447_6_0 8034799#4_1" intLanes=":1367507447_1_0 :1367507447_2_0 :1367507447_3_0 :1367507447_4_0 :1367507447_c0_0 :1367507447_c2_0"/>
    <junction id=":1424274807_7_0" type="internal" x="843.55" y="780.73" incLanes=":1424274807_1_0 38167738#6_1" intLanes=":1424274807_3_0 :1424274807_4_0 :1424274807_5_0 :1424274807_6_0 :1424274807_c0_0 :1424274807_c1_0"/>
    <junction id=":1424274807_8_0" type="internal" x="845.89" y="785.52" incLanes=":1424274807_5_0" intLanes=":1424274807_1_0 :1424274807_4_0 :1424274807_c1_0 :1424274807_c2_0"/>
    <junction id=":1476473559_7_0" type="internal" x="571.52" y="813.30" incLanes=":1476473559_3_0" intLanes=":1476473559_2_0 :1476473559_6_0 :1476473559_c0_0 :1476473559_c1_0"/>
    <junction id=":1476473559_8_0" type="internal" x="566.25" y="810.20" incLanes=":1476473559_6_0 8034799#1_1" intLanes=":1476473559_1_0 :1476473559_2_0 :1476473559_3_0 :1476473559_4_0 :1476473559_c0_0 :1476473559_c2_0"/>
    <junction id=":1476473564_7_0" type="internal" x="577.98" y="830.79" incLanes=":1476473564_3_0" intLanes=":1476473564_2_0 :1476473564_6_0 :1476473564_c0_0 :1476473564_c1_0"/>
    <junction id=":1476473564_8_0" type="internal" x="572.61" y="827.59" incLanes=":1476473564_6_0 8034799#0_1" intLanes=":1476473564_1_0 :1476473564_2_0 :1476473564_3_0 :1476473564_4_0 :1476473564_c0_0 :1476473564_c2_0"/>
    <junction id=":1771199559_17_0" type="internal" x="942.38" y="468.85" incLanes=":1771199559_4_0" intLanes=":1771199559_3_0 :1771199559_10_0 :1771199559_15_0 :1771199559_c0_0"/>
    <junction id=":1771199559_18_0" type="internal" x="942.73" y="473.84" incLanes=":1771199559_7_0 -165574143_1 33049407#2_1 64797654#5_0 64797654#5_1" intLanes=":1771199559_1_0 :1771199559_2_0 :1771199559_8_0 :1771199559_9_0 :1771199559_12_0 :1771199559_13_0 :1771199559_13_1"/>
    <junction id=":247378385_9_0" type="internal" x="565.19" y="860.55" incLanes=":247378385_3_0" intLanes=":247378385_2_0 :247378385_7_0 :247378385_c0_0"/>
    <junction id=":260700546_7_0" type="internal" x="518.58" y="847.61" incLanes=":260700546_3_0" intLanes=":260700546_2_0 :260700546_6_0 :260700546_c0_0 :260700546_c1_0"/>
    <junction id=":260700546_8_0" type="internal" x="513.74" y="850.65" incLanes=":260700546_6_0 206498911#1_1" intLanes=":260700546_1_0 :260700546_2_0 :260700546_3_0 :260700546_4_0 :260700546_c0_0 :260700546_c2_0"/>
    <junction id=":26189950_7_0" type="internal" x="752.94" y="949.09" incLanes=":26189950_0_0" intLanes=":26189950_3_0 :26189950_6_0 :26189950_c0_0 :26189950_c2_0"/>
    <junction id=":26189950_8_0" type="internal" x="751.19" y="955.53" incLanes=":26189950_3_0 7782975#3_1" intLanes=":26189950_0_0 :26189950_1_0 :26189950_5_0 :26189950_6_0 :26189950_c1_0 :26189950_c2_0"/>
    <junction id=":264778809_7_0" type="internal" x="545.59" y="474.16" incLanes=":264778809_3_0" intLanes=":264778809_2_0 :264778809_6_0 :264778809_c0_0 :264778809_c1_0"/>
    <junction id=":264778809_8_0" type="internal" x="541.55" y="469.96" incLanes=":264778809_6_0 -33070760#3_1" intLanes=":264778809_1_0 :264778809_2_0 :264778809_3_0 :264778809_4_0 :264778809_c0_0 :264778809_c2_0"/>
    <junction id=":264778811_4_0" type="internal" x="588.40" y="518.92" incLanes=":264778811_2_0" intLanes=":264778811_1_0 :264778811_c0_0"/>
    <junction id=":266777507_9_0" type="internal" x="1135.69" y="608.28" incLanes=":266777507_2_0 33049407#6_1 64797654#9_0 64797654#9_1" intLanes=":266777507_3_0 :266777507_4_0 :266777507_6_0 :266777507_7_0"/>
    <junction id=":269964106_16_0" type="internal" x="783.19" y="949.74" incLanes=":269964106_0_0" intLanes=":269964106_5_0 :269964106_10_0 :269964106_15_0 :269964106_c0_0 :269964106_c3_0"/>
    <junction id=":269964106_17_0" type="internal" x="788.21" y="947.30" incLanes=":269964106_2_0 25068137_1" intLanes=":269964106_5_0 :269964106_6_0 :269964106_7_0 :269964106_8_0 :269964106_9_0 :269964106_13_0 :269964106_14_0 :269964106_c0_0 :269964106_c1_0"/>
    <junction id=":269964106_18_0" type="internal" x="789.14" y="945.09" incLanes=":269964106_3_0 -7782975#3_1 25068137_1 7782975#2_1" intLanes=":269964106_4_0 :269964106_9_0 :269964106_14_0 :269964106_c0_0 :269964106_c0_0"/>
    <junction id=":269964106_19_0" type="internal" x="791.78" y="954.67" incLanes=":269964106_8_0" intLanes=":269964106_2_0 :269964106_7_0 :269964106_13_0 :269964106_c1_0 :269964106_c2_0"/>
    <junction id=":269964106_20_0" type="internal" x="787.07" y="956.88" incLanes=":269964106_10_0 -38167738#0_1" intLanes=":269964106_0_0 :269964106_1_0 :269964106_5_0 :269964106_6_0 :269964106_13_0 :269964106_14_0 :269964106_15_0 :269964106_c2_0 :269964106_c3_0"/>
    <junction id=":269964106_21_0" type="internal" x="786.02" y="959.70" incLanes=":269964106_11_0 -38167738#0_1 -7782975#3_1 7782975#2_1" intLanes=":269964106_1_0 :269964106_6_0 :269964106_12_0 :269964106_c2_0 :269964106_c2_0"/>
    <junction id=":269964113_16_0" type="internal" x="953.98" y="483.05" incLanes=":269964113_1_0 64797654#6_0 64797654#6_1" intLanes=":269964113_6_0 :269964113_7_0 :269964113_8_0 :269964113_9_0 :269964113_10_0 :269964113_12_0 :269964113_13_0 :269964113_14_0 :269964113_c0_0"/>
    <junction id=":269964113_17_0" type="internal" x="956.23" y="485.02" incLanes=":269964113_3_0 33049407#3_1 38167741#5_1 64797654#6_0 64797654#6_1" intLanes=":269964113_4_0 :269964113_5_0 :269964113_9_0 :269964113_10_0 :269964113_13_0 :269964113_14_0"/>
    <junction id=":269964113_18_0" type="internal" x="946.09" y="484.51" incLanes=":269964113_12_0" intLanes=":269964113_1_0 :269964113_7_0 :269964113_8_0 :269964113_9_0 :269964113_10_0 :269964113_11_0 :269964113_c0_0"/>
    <junction id=":270703391_4_0" type="internal" x="435.03" y="504.58" incLanes=":270703391_0_0" intLanes=":270703391_3_0 :270703391_c0_0"/>
    <junction id=":270703437_4_0" type="internal" x="447.91" y="504.16" incLanes=":270703437_0_0" intLanes=":270703437_3_0 :270703437_c0_0"/>
    <junction id=":27557127_6_0" type="internal" x="786.04" y="347.57" incLanes=":27557127_0_0 64797654#2_0 64797654#2_1" intLanes=":27557127_4_0 :27557127_5_0 :27557127_c0_0"/>
    <junction id=":27557127_7_0" type="internal" x="786.45" y="348.17" incLanes=":27557127_2_0 64797654#2_0 64797654#2_1" intLanes=":27557127_4_0 :27557127_5_0"/>
    <junction id=":27557127_8_0" type="internal" x="778.35" y="348.57" incLanes=":27557127_3_0" intLanes=":27557127_c0_0"/>
    <junction id=":277697625_4_0" type="internal" x="340.62" y="451.03" incLanes=":277697625_1_0 -25485133#1_0" intLanes=":277697625_2_0"/>
    <junction id=":277697625_5_0" type="internal" x="337.58" y="456.06" incLanes=":277697625_3_0 25485133#0_0" intLanes=":277697625_0_0"/>
    <junction id=":277697633_7_0" type="internal" x="365.83" y="399.70" incLanes=":277697633_1_0 -5088373#2_1" intLanes=":277697633_3_0 :277697633_4_0 :277697633_5_0 :277697633_6_0 :277697633_c0_0 :277697633_c1_0"/>
    <junction id=":277697633_8_0" type="internal" x="361.89" y="403.95" incLanes=":277697633_5_0" intLanes=":277697633_1_0 :277697633_4_0 :277697633_c1_0 :277697633_c2_0"/>
    <junction id=":291185143_7_0" type="internal" x="837.20" y="794.58" incLanes=":291185143_0_0" intLanes=":291185143_3_0 :291185143_6_0 :291185143_c0_0 :291185143_c2_0"/>
    <junction id=":291185143_8_0" type="internal" x="839.35" y="799.89" incLanes=":291185143_3_0 -38167738#5_1" intLanes=":291185143_0_0 :291185143_1_0 :291185143_5_0 :291185143_6_0 :291185143_c1_0 :291185143_c2_0"/>
    <junction id=":291185412_7_0" type="internal" x="848.11" y="761.26" incLanes=":291185412_0_0" intLanes=":291185412_3_0 :291185412_6_0 :291185412_c0_0 :291185412_c2_0"/>
    <junction id=":291185412_8_0" type="internal" x="850.22" y="766.57" incLanes=":291185412_3_0 -38167738#8_1" intLanes=":291185412_0_0 :291185412_1_0 :291185412_5_0 :291185412_6_0 :291185412_c1_0 :291185412_c2_0"/>
    <junction id=":293695864_7_0" type="internal" x="841.39" y="787.31" incLanes=":293695864_1_0 38167738#5_1" intLanes=":293695864_3_0 :293695864_4_0 :293695864_5_0 :293695864_6_0 :293695864_c0_0 :293695864_c1_0"/>
    <junction id=":293695864_8_0" type="internal" x="843.86" y="791.73" incLanes=":293695864_5_0" intLanes=":293695864_1_0 :293695864_4_0 :293695864_c1_0 :293695864_c2_0"/>
    <junction id=":293696357_7_0" type="internal" x="927.11" y="994.26" incLanes=":293696357_3_0" intLanes=":293696357_2_0 :293696357_6_0 :293696357_c0_0 :293696357_c1_0"/>
    <junction id=":293696357_8_0" type="internal" x="921.76" y="996.42" incLanes=":293696357_6_0 7782975#0_1" intLanes=":293696357_1_0 :293696357_2_0 :293696357_3_0 :293696357_4_0 :293696357_c0_0 :293696357_c2_0"/>
    <junction id=":293696530_7_0" type="internal" x="810.20" y="881.79" incLanes=":293696530_1_0 38167738#2_1" intLanes=":293696530_3_0 :293696530_4_0 :293696530_5_0 :293696530_6_0 :293696530_c0_0 :293696530_c1_0"/>
    <junction id=":293696530_8_0" type="internal" x="812.39" y="887.07" incLanes=":293696530_5_0" intLanes=":293696530_1_0 :293696530_4_0 :293696530_c1_0 :293696530_c2_0"/>
    <junction id=":34677659_7_0" type="internal" x="555.89" y="771.38" incLanes=":34677659_1_0 -8034799#4_1" intLanes=":34677659_3_0 :34677659_4_0 :34677659_5_0 :34677659_6_0 :34677659_c0_0 :34677659_c1_0"/>
    <junction id=":34677659_8_0" type="internal" x="550.83" y="769.05" incLanes=":34677659_5_0" intLanes=":34677659_1_0 :34677659_4_0 :34677659_c1_0 :34677659_c2_0"/>
    <junction id=":34677711_9_0" type="internal" x="533.91" y="347.45" incLanes=":34677711_1_0 33070760#0_1" intLanes=":34677711_4_0 :34677711_5_0 :34677711_6_0 :34677711_7_0 :34677711_c0_0 :34677711_c1_0"/>
    <junction id=":34677711_10_0" type="internal" x="534.03" y="350.61" incLanes=":34677711_2_0 -5088373#0_1 33070760#0_1" intLanes=":34677711_3_0 :34677711_7_0 :34677711_c0_0 :34677711_c0_0"/>
    <junction id=":34677711_11_0" type="internal" x="527.35" y="342.88" incLanes=":34677711_6_0" intLanes=":34677711_1_0 :34677711_5_0 :34677711_c1_0 :34677711_c2_0"/>
    <junction id=":34677711_12_0" type="internal" x="531.50" y="338.60" incLanes=":34677711_8_0 -33070760#1_1 -5088373#0_1" intLanes=":34677711_0_0 :34677711_4_0 :34677711_c2_0 :34677711_c2_0"/>
    <junction id=":34677731_9_0" type="internal" x="386.54" y="391.87" incLanes=":34677731_3_0" intLanes=":34677731_2_0 :34677731_7_0 :34677731_c0_0 :34677731_c1_0"/>
    <junction id=":34677731_10_0" type="internal" x="391.78" y="394.20" incLanes=":34677731_5_0 -5088373#1_1 -8013387_1" intLanes=":34677731_1_0 :34677731_6_0 :34677731_c1_0 :34677731_c1_0"/>
    <junction id=":34677731_11_0" type="internal" x="380.49" y="399.57" incLanes=":34677731_7_0 5088373#0_1" intLanes=":34677731_1_0 :34677731_2_0 :34677731_3_0 :34677731_4_0 :34677731_c0_0 :34677731_c2_0"/>
    <junction id=":34677731_12_0" type="internal" x="378.43" y="399.79" incLanes=":34677731_8_0 -8013387_1 5088373#0_1" intLanes=":34677731_0_0 :34677731_4_0 :34677731_c2_0 :34677731_c2_0"/>
    <junction id=":36854115_7_0" type="internal" x="877.35" y="674.54" incLanes=":36854115_0_0" intLanes=":36854115_3_0 :36854115_6_0 :36854115_c0_0 :36854115_c2_0"/>
    <junction id=":36854115_8_0" type="internal" x="879.72" y="679.74" incLanes=":36854115_3_0 -38167741#2_1" intLanes=":36854115_0_0 :36854115_1_0 :36854115_5_0 :36854115_6_0 :36854115_c1_0 :36854115_c2_0"/>
    <junction id=":378917495_9_0" type="internal" x="802.41" y="359.76" incLanes=":378917495_2_0 33049407#0_1 64797654#3_0 64797654#3_1" intLanes=":378917495_3_0 :378917495_4_0 :378917495_6_0 :378917495_7_0"/>
    <junction id=":480440288_9_0" type="internal" x="998.38" y="517.28" incLanes=":480440288_2_0 33049407#4_1 64797654#7_0 64797654#7_1" intLanes=":480440288_3_0 :480440288_4_0 :480440288_6_0 :480440288_7_0"/>
    <junction id=":564631546_7_0" type="internal" x="639.03" y="965.46" incLanes=":564631546_3_0" intLanes=":564631546_2_0 :564631546_6_0 :564631546_c0_0 :564631546_c1_0"/>
    <junction id=":564631546_8_0" type="internal" x="633.98" y="962.75" incLanes=":564631546_6_0 108892340#0_1" intLanes=":564631546_1_0 :564631546_2_0 :564631546_3_0 :564631546_4_0 :564631546_c0_0 :564631546_c2_0"/>
    <junction id=":59824154_9_0" type="internal" x="816.99" y="371.56" incLanes=":59824154_2_0 33049407#1_1 64797654#4_0 64797654#4_1" intLanes=":59824154_3_0 :59824154_4_0 :59824154_6_0 :59824154_7_0"/>
    <junction id=":59824195_9_0" type="internal" x="1025.30" y="537.11" incLanes=":59824195_2_0 33049407#5_1 64797654#8_0 64797654#8_1" intLanes=":59824195_3_0 :59824195_4_0 :59824195_6_0 :59824195_7_0"/>
    <junction id=":667901708_4_0" type="internal" x="929.23" y="918.04" incLanes=":667901708_1_0 -36943296#1_0" intLanes=":667901708_2_0"/>
    <junction id=":667901708_5_0" type="internal" x="928.42" y="925.62" incLanes=":667901708_3_0 36943296#0_0" intLanes=":667901708_0_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_20_0" type="internal" x="678.80" y="618.87" incLanes=":cluster_104171179_28142770_28298581_28298587_4_0 166445407_1 166445412_2 4314834#3_1 4314834#3_2" intLanes=":cluster_104171179_28142770_28298581_28298587_5_0 :cluster_104171179_28142770_28298581_28298587_11_0 :cluster_104171179_28142770_28298581_28298587_11_1 :cluster_104171179_28142770_28298581_28298587_18_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_21_0" type="internal" x="692.89" y="646.54" incLanes=":cluster_104171179_28142770_28298581_28298587_9_0 166445405_2 166445412_1 166445412_2 4314834#3_1" intLanes=":cluster_104171179_28142770_28298581_28298587_3_0 :cluster_104171179_28142770_28298581_28298587_10_0 :cluster_104171179_28142770_28298581_28298587_16_0 :cluster_104171179_28142770_28298581_28298587_16_1"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_22_0" type="internal" x="663.48" y="657.42" incLanes=":cluster_104171179_28142770_28298581_28298587_14_0 166445405_1 166445405_2 166445407_2 166445412_1" intLanes=":cluster_104171179_28142770_28298581_28298587_1_0 :cluster_104171179_28142770_28298581_28298587_1_1 :cluster_104171179_28142770_28298581_28298587_8_0 :cluster_104171179_28142770_28298581_28298587_15_0"/>
    <junction id=":cluster_104171179_28142770_28298581_28298587_23_0" type="internal" x="649.39" y="635.29" incLanes=":cluster_104171179_28142770_28298581_28298587_19_0 166445405_1 166445407_1 166445407_2 4314834#3_2" intLanes=":cluster_104171179_28142770_28298581_28298587_0_0 :cluster_104171179_28142770_28298581_28298587_6_0 :cluster_104171179_28142770_28298581_28298587_6_1 :cluster_104171179_28142770_28298581_28298587_13_0"/>
    <junction id=":cluster_26153648_34043448_11_0" type="internal" x="618.32" y="861.85" incLanes=":cluster_26153648_34043448_0_0" intLanes=":cluster_26153648_34043448_6_0 :cluster_26153648_34043448_10_0 :cluster_26153648_34043448_c1_0"/>
    <junction id=":cluster_26153648_34043448_12_0" type="internal" x="619.30" y="850.25" incLanes=":cluster_26153648_34043448_3_0 -4304448#1_1 4314834#0_1 4314834#0_2" intLanes=":cluster_26153648_34043448_4_0 :cluster_26153648_34043448_4_1 :cluster_26153648_34043448_9_0 :cluster_26153648_34043448_c2_0"/>
    <junction id=":cluster_26153648_34043448_13_0" type="internal" x="618.33" y="877.73" incLanes=":cluster_26153648_34043448_7_0 -4304448#1_1 23204862_1 23204862_2" intLanes=":cluster_26153648_34043448_1_0 :cluster_26153648_34043448_1_1 :cluster_26153648_34043448_8_0 :cluster_26153648_34043448_c0_0"/>
    <junction id=":cluster_26153656_34673725_18_0" type="internal" x="550.81" y="625.12" incLanes=":cluster_26153656_34673725_0_0" intLanes=":cluster_26153656_34673725_6_0 :cluster_26153656_34673725_12_0 :cluster_26153656_34673725_17_0 :cluster_26153656_34673725_c0_0 :cluster_26153656_34673725_c4_0"/>
    <junction id=":cluster_26153656_34673725_19_0" type="internal" x="563.28" y="627.06" incLanes=":cluster_26153656_34673725_4_0 23209601#2_1 23209601#2_2 25363135#2_1 8034799#6_1" intLanes=":cluster_26153656_34673725_5_0 :cluster_26153656_34673725_10_0 :cluster_26153656_34673725_10_1 :cluster_26153656_34673725_16_0 :cluster_26153656_34673725_c0_0 :cluster_26153656_34673725_c5_0"/>
    <junction id=":cluster_26153656_34673725_20_0" type="internal" x="547.03" y="628.25" incLanes=":cluster_26153656_34673725_9_0" intLanes=":cluster_26153656_34673725_3_0 :cluster_26153656_34673725_8_0 :cluster_26153656_34673725_15_0 :cluster_26153656_34673725_c1_0 :cluster_26153656_34673725_c3_0"/>
    <junction id=":cluster_26153656_34673725_21_0" type="internal" x="534.74" y="626.84" incLanes=":cluster_26153656_34673725_13_0 25363135#2_1 30425847#0_1 30425847#0_2 8034799#6_1" intLanes=":cluster_26153656_34673725_1_0 :cluster_26153656_34673725_1_1 :cluster_26153656_34673725_7_0 :cluster_26153656_34673725_14_0 :cluster_26153656_34673725_c2_0 :cluster_26153656_34673725_c3_0"/>
    <junction id=":cluster_269964112_269964114_18_0" type="internal" x="870.07" y="711.74" incLanes=":cluster_269964112_269964114_4_0" intLanes=":cluster_269964112_269964114_3_0 :cluster_269964112_269964114_10_0 :cluster_269964112_269964114_16_0 :cluster_269964112_269964114_c0_0 :cluster_269964112_269964114_c2_0"/>
    <junction id=":cluster_269964112_269964114_19_0" type="internal" x="881.40" y="718.73" incLanes=":cluster_269964112_269964114_8_0 -38167741#1_1 23207363#0_1 23207363#0_2 38167738#8_1" intLanes=":cluster_269964112_269964114_2_0 :cluster_269964112_269964114_9_0 :cluster_269964112_269964114_14_0 :cluster_269964112_269964114_14_1 :cluster_269964112_269964114_c1_0 :cluster_269964112_269964114_c2_0"/>
    <junction id=":cluster_269964112_269964114_20_0" type="internal" x="865.55" y="714.19" incLanes=":cluster_269964112_269964114_13_0" intLanes=":cluster_269964112_269964114_1_0 :cluster_269964112_269964114_7_0 :cluster_269964112_269964114_12_0 :cluster_269964112_269964114_c3_0 :cluster_269964112_269964114_c5_0"/>
    <junction id=":cluster_269964112_269964114_21_0" type="internal" x="854.11" y="707.44" incLanes=":cluster_269964112_269964114_17_0 -38167741#1_1 38167738#8_1 61734682#1_1 61734682#1_2" intLanes=":cluster_269964112_269964114_0_0 :cluster_269964112_269964114_5_0 :cluster_269964112_269964114_5_1 :cluster_269964112_269964114_11_0 :cluster_269964112_269964114_c4_0 :cluster_269964112_269964114_c5_0"/>
    <junction id=":cluster_339975567_43242046_16_0" type="internal" x="926.92" y="525.40" incLanes=":cluster_339975567_43242046_0_0" intLanes=":cluster_339975567_43242046_5_0 :cluster_339975567_43242046_10_0 :cluster_339975567_43242046_15_0 :cluster_339975567_43242046_c0_0 :cluster_339975567_43242046_c3_0"/>
    <junction id=":cluster_339975567_43242046_17_0" type="internal" x="929.68" y="524.30" incLanes=":cluster_339975567_43242046_2_0 38167741#3_1" intLanes=":cluster_339975567_43242046_5_0 :cluster_339975567_43242046_6_0 :cluster_339975567_43242046_7_0 :cluster_339975567_43242046_8_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_13_0 :cluster_339975567_43242046_14_0 :cluster_339975567_43242046_c0_0 :cluster_339975567_43242046_c1_0"/>
    <junction id=":cluster_339975567_43242046_18_0" type="internal" x="930.39" y="523.01" incLanes=":cluster_339975567_43242046_3_0 30738461_0 38167741#3_1 5724307_1" intLanes=":cluster_339975567_43242046_4_0 :cluster_339975567_43242046_9_0 :cluster_339975567_43242046_14_0 :cluster_339975567_43242046_c0_0 :cluster_339975567_43242046_c0_0"/>
    <junction id=":cluster_339975567_43242046_19_0" type="internal" x="930.56" y="532.34" incLanes=":cluster_339975567_43242046_8_0" intLanes=":cluster_339975567_43242046_2_0 :cluster_339975567_43242046_7_0 :cluster_339975567_43242046_13_0 :cluster_339975567_43242046_c1_0 :cluster_339975567_43242046_c2_0"/>
    <junction id=":cluster_339975567_43242046_20_0" type="internal" x="928.90" y="532.58" incLanes=":cluster_339975567_43242046_10_0 -38167741#5_1" intLanes=":cluster_339975567_43242046_0_0 :cluster_339975567_43242046_1_0 :cluster_339975567_43242046_5_0 :cluster_339975567_43242046_6_0 :cluster_339975567_43242046_13_0 :cluster_339975567_43242046_14_0 :cluster_339975567_43242046_15_0 :cluster_339975567_43242046_c2_0 :cluster_339975567_43242046_c3_0"/>
    <junction id=":cluster_339975567_43242046_21_0" type="internal" x="927.89" y="535.26" incLanes=":cluster_339975567_43242046_11_0 -38167741#5_1 30738461_0 5724307_1" intLanes=":cluster_339975567_43242046_1_0 :cluster_339975567_43242046_6_0 :cluster_339975567_43242046_12_0 :cluster_339975567_43242046_c2_0 :cluster_339975567_43242046_c2_0"/>

    <connection from="-103268088#0" to="-26384298" fromLane="0" toLane="0" via=":1192507866_1_0" dir="s" state="M"/>
    <connection from="-103268088#1" to="-103268088#0" fromLane="0" toLane="0" via=":1356135515_3_0" dir="s" state="M"/>
    <connection from="-103268088#1" to="121069898#0" fromLane="0" toLane="0" via=":1356135515_4_0" dir="r" state="="/>
    <connection from="-103268088#1" to="103268088#1" fromLane="0" toLane="0" via=":1356135515_5_0" dir="T" state="="/>
    <connection from="-108892340#0" to="-7782975#4" fromLane="1" toLane="1" via=":53251264_1_0" dir="r" state="m"/>
    <connection from="-108892340#1" to="-108892340#0" fromLane="1" toLane="1" via=":564631546_5_0" dir="s" state="M"/>
    <connection from="-108892340#1" to="44419041" fromLane="1" toLane="0" via=":564631546_6_0" dir="r" state="m"/>
    <connection from="-121068763" to="121068763" fromLane="0" toLane="0" via=":1356130767_0_0" dir="T" state="M"/>
    <connection from="-121068764" to="166445412" fromLane="0" toLane="2" via=":1356130728_0_0" dir="r" state="m"/>
    <connection from="-121068764" to="121068764" fromLane="0" toLane="0" via=":1356130728_1_0" dir="T" state="m"/>
    <connection from="-121069898#0" to="103268088#1" fromLane="0" toLane="0" via=":1356135515_6_0" dir="l" state="M"/>
    <connection from="-121069898#0" to="-103268088#0" fromLane="0" toLane="0" via=":1356135515_7_0" dir="r" state="="/>
    <connection from="-121069898#0" to="121069898#0" fromLane="0" toLane="0" via=":1356135515_8_0" dir="T" state="="/>
    <connection from="-121069898#1" to="-121069898#0" fromLane="0" toLane="0" via=":1356135516_2_0" dir="s" state="M"/>
    <connection from="-121069898#1" to="121069898#1" fromLane="0" toLane="0" via=":1356135516_3_0" dir="T" state="m"/>
    <connection from="-122351619" to="8034799#5" fromLane="0" toLane="1" via=":1367507447_0_0" dir="l" state="m"/>
    <connection from="-122351619" to="-8034799#4" fromLane="0" toLane="1" via=":1367507447_1_0" dir="r" state="m"/>
    <connection from="-122351619" to="122351619" fromLane="0" toLane="0" via=":1367507447_2_0" dir="T" state="m"/>
    <connection from="-129014453" to="38167738#7" fromLane="0" toLane="1" via=":1424274807_2_0" dir="l" state="m"/>
    <connection from="-129014453" to="-38167738#6" fromLane="0" toLane="1" via=":1424274807_3_0" dir="r" state="m"/>
    <connection from="-129014453" to="129014453" fromLane="0" toLane="0" via=":1424274807_4_0" dir="T" state="m"/>
    <connection from="-134220300" to="8034799#2" fromLane="0" toLane="1" via=":1476473559_0_0" dir="l" state="m"/>
    <connection from="-134220300" to="-8034799#1" fromLane="0" toLane="1" via=":1476473559_1_0" dir="r" state="m"/>
    <connection from="-134220300" to="134220300" fromLane="0" toLane="0" via=":1476473559_2_0" dir="T" state="m"/>
    <connection from="-134220302" to="8034799#1" fromLane="0" toLane="1" via=":1476473564_0_0" dir="l" state="m"/>
    <connection from="-134220302" to="-8034799#0" fromLane="0" toLane="1" via=":1476473564_1_0" dir="r" state="m"/>
    <connection from="-134220302" to="134220302" fromLane="0" toLane="0" via=":1476473564_2_0" dir="T" state="m"/>
    <connection from="-136492644" to="136492644" fromLane="0" toLane="0" via=":1497216952_0_0" dir="T" state="M"/>
    <connection from="-159243113" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_0_0" dir="l" state="="/>
    <connection from="-159243113" to="-165574143" fromLane="1" toLane="1" via=":34814866_1_0" dir="s" state="="/>
    <connection from="-159243113" to="5229164#1" fromLane="1" toLane="1" via=":34814866_2_0" dir="r" state="="/>
    <connection from="-159243113" to="159243113" fromLane="1" toLane="1" via=":34814866_3_0" dir="T" state="="/>
    <connection from="-165574143" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_0_0" dir="l" state="m"/>
    <connection from="-165574143" to="33049407#3" fromLane="1" toLane="1" via=":1771199559_1_0" dir="R" state="m"/>
    <connection from="-165574143" to="64797654#6" fromLane="1" toLane="1" via=":1771199559_2_0" dir="r" state="m"/>
    <connection from="-165574143" to="165574143" fromLane="1" toLane="1" via=":1771199559_3_0" dir="T" state="m"/>
    <connection from="-206498911#0" to="-4304448#1" fromLane="1" toLane="1" via=":34677652_3_0" dir="s" state="M"/>
    <connection from="-206498911#0" to="8034799#0" fromLane="1" toLane="1" via=":34677652_4_0" dir="r" state="="/>
    <connection from="-206498911#0" to="206498911#0" fromLane="1" toLane="1" via=":34677652_5_0" dir="T" state="="/>
    <connection from="-206498911#1" to="-22959383" fromLane="1" toLane="1" via=":247378385_6_0" dir="l" state="M"/>
    <connection from="-206498911#1" to="-206498911#0" fromLane="1" toLane="1" via=":247378385_7_0" dir="s" state="m"/>
    <connection from="-206498911#1" to="206498911#1" fromLane="1" toLane="1" via=":247378385_8_0" dir="T" state="m"/>
    <connection from="-206498911#2" to="-206498911#1" fromLane="1" toLane="1" via=":260700546_5_0" dir="s" state="M"/>
    <connection from="-206498911#2" to="-103268088#1" fromLane="1" toLane="0" via=":260700546_6_0" dir="r" state="m"/>
    <connection from="-206498911#3" to="-206498911#2" fromLane="1" toLane="1" via=":1356135514_1_0" dir="s" state="M"/>
    <connection from="-22959383" to="22959383" fromLane="1" toLane="1" via=":1757034233_0_0" dir="T" state="M"/>
    <connection from="-24038534#0" to="-8034799#3" fromLane="0" toLane="1" via=":34677659_2_0" dir="l" state="m"/>
    <connection from="-24038534#0" to="8034799#4" fromLane="0" toLane="1" via=":34677659_3_0" dir="r" state="m"/>
    <connection from="-24038534#0" to="24038534#0" fromLane="0" toLane="0" via=":34677659_4_0" dir="T" state="m"/>
    <connection from="-24038534#1" to="26384298" fromLane="0" toLane="0" via=":260700545_6_0" dir="l" state="M"/>
    <connection from="-24038534#1" to="-24038534#0" fromLane="0" toLane="0" via=":260700545_7_0" dir="s" state="="/>
    <connection from="-24038534#1" to="24038534#1" fromLane="0" toLane="0" via=":260700545_8_0" dir="T" state="="/>
    <connection from="-24396404" to="-33070760#2" fromLane="0" toLane="1" via=":264778809_0_0" dir="l" state="m"/>
    <connection from="-24396404" to="33070760#3" fromLane="0" toLane="1" via=":264778809_1_0" dir="r" state="m"/>
    <connection from="-24396404" to="24396404" fromLane="0" toLane="0" via=":264778809_2_0" dir="T" state="m"/>
    <connection from="-25068137" to="25068137" fromLane="1" toLane="1" via=":269964108_0_0" dir="T" state="M"/>
    <connection from="-25068700" to="25068700" fromLane="1" toLane="1" via=":247378375_0_0" dir="T" state="M"/>
    <connection from="-25363135#0" to="-33070760#3" fromLane="1" toLane="1" via=":35651461_0_0" dir="s" state="M"/>
    <connection from="-25363135#0" to="7745716#0" fromLane="1" toLane="1" via=":35651461_1_0" dir="r" state="="/>
    <connection from="-25363135#0" to="25363135#0" fromLane="1" toLane="1" via=":35651461_2_0" dir="T" state="="/>
    <connection from="-25363135#1" to="-25363135#0" fromLane="1" toLane="1" via=":276419026_2_0" dir="s" state="="/>
    <connection from="-25363135#1" to="25363135#1" fromLane="1" toLane="1" via=":276419026_3_0" dir="T" state="="/>
    <connection from="-25363135#2" to="-25363135#1" fromLane="1" toLane="1" via=":1356130757_0_0" dir="s" state="M"/>
    <connection from="-25485133#0" to="-25485133#2" fromLane="0" toLane="0" via=":277697623_6_0" dir="s" state="M"/>
    <connection from="-25485133#0" to="50005239#0" fromLane="0" toLane="0" via=":277697623_7_0" dir="r" state="="/>
    <connection from="-25485133#0" to="25485133#0" fromLane="0" toLane="0" via=":277697623_8_0" dir="T" state="="/>
    <connection from="-25485133#1" to="-25485133#0" fromLane="0" toLane="0" via=":277697625_2_0" dir="s" state="M"/>
    <connection from="-25485133#1" to="25485133#1" fromLane="0" toLane="0" via=":277697625_3_0" dir="T" state="m"/>
    <connection from="-25485133#2" to="-25485133#1" fromLane="0" toLane="0" via=":277697630_0_0" dir="s" state="M"/>
    <connection from="-25485133#2" to="25485133#2" fromLane="0" toLane="0" via=":277697630_1_0" dir="T" state="m"/>
    <connection from="-26384237#0" to="23209601#2" fromLane="0" toLane="2" via=":289047459_0_0" dir="r" state="m"/>
    <connection from="-26384237#0" to="26384237#0" fromLane="0" toLane="0" via=":289047459_1_0" dir="T" state="m"/>
    <connection from="-26384237#1" to="-26384237#0" fromLane="0" toLane="0" via=":289047549_6_0" dir="s" state="M"/>
    <connection from="-26384237#1" to="-26384237#2" fromLane="0" toLane="0" via=":289047549_7_0" dir="r" state="="/>
    <connection from="-26384237#1" to="26384237#1" fromLane="0" toLane="0" via=":289047549_8_0" dir="T" state="="/>
    <connection from="-26384237#2" to="-26384237#1" fromLane="0" toLane="0" via=":806390749_1_0" dir="s" state="M"/>
    <connection from="-26384275#0" to="7745716#6" fromLane="0" toLane="1" via=":289047648_2_0" dir="r" state="m"/>
    <connection from="-26384275#0" to="26384275#0" fromLane="0" toLane="0" via=":289047648_3_0" dir="T" state="m"/>
    <connection from="-26384275#1" to="-26384275#0" fromLane="0" toLane="0" via=":1894312954_0_0" dir="s" state="M"/>
    <connection from="-26384275#1" to="26384275#1" fromLane="0" toLane="0" via=":1894312954_1_0" dir="T" state="m"/>
    <connection from="-26384275#2" to="-26384275#1" fromLane="0" toLane="0" via=":853135516_0_0" dir="s" state="M"/>
    <connection from="-26384275#2" to="26384275#2" fromLane="0" toLane="0" via=":853135516_1_0" dir="T" state="m"/>
    <connection from="-26384298" to="-24038534#0" fromLane="0" toLane="0" via=":260700545_3_0" dir="l" state="M"/>
    <connection from="-26384298" to="24038534#1" fromLane="0" toLane="0" via=":260700545_4_0" dir="r" state="="/>
    <connection from="-26384298" to="26384298" fromLane="0" toLane="0" via=":260700545_5_0" dir="T" state="="/>
    <connection from="-26562389#0" to="7782975#4" fromLane="0" toLane="1" via=":26189950_4_0" dir="l" state="m"/>
    <connection from="-26562389#0" to="-7782975#3" fromLane="0" toLane="1" via=":26189950_5_0" dir="r" state="m"/>
    <connection from="-26562389#0" to="26562389#0" fromLane="0" toLane="0" via=":26189950_6_0" dir="T" state="m"/>
    <connection from="-26562389#1" to="-26562389#0" fromLane="0" toLane="0" via=":440765481_6_0" dir="s" state="M"/>
    <connection from="-26562389#1" to="37601918" fromLane="0" toLane="0" via=":440765481_7_0" dir="r" state="="/>
    <connection from="-26562389#1" to="26562389#1" fromLane="0" toLane="0" via=":440765481_8_0" dir="T" state="="/>
    <connection from="-26562389#2" to="-26562389#1" fromLane="0" toLane="0" via=":1424270251_2_0" dir="s" state="M"/>
    <connection from="-26562389#2" to="26562389#2" fromLane="0" toLane="0" via=":1424270251_3_0" dir="T" state="m"/>
    <connection from="-26562389#3" to="-26562389#2" fromLane="0" toLane="0" via=":291185195_6_0" dir="s" state="M"/>
    <connection from="-26562389#3" to="26562391#0" fromLane="0" toLane="0" via=":291185195_7_0" dir="r" state="="/>
    <connection from="-26562389#3" to="26562389#3" fromLane="0" toLane="0" via=":291185195_8_0" dir="T" state="="/>
    <connection from="-26562389#4" to="-26562389#3" fromLane="0" toLane="0" via=":291185192_0_0" dir="s" state="M"/>
    <connection from="-26562389#4" to="26562396" fromLane="0" toLane="0" via=":291185192_1_0" dir="r" state="="/>
    <connection from="-26562389#4" to="26562389#4" fromLane="0" toLane="0" via=":291185192_2_0" dir="T" state="="/>
    <connection from="-26562389#5" to="26562404#0" fromLane="0" toLane="0" via=":291185409_3_0" dir="l" state="M"/>
    <connection from="-26562389#5" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_4_0" dir="s" state="="/>
    <connection from="-26562389#5" to="26562389#5" fromLane="0" toLane="0" via=":291185409_5_0" dir="T" state="="/>
    <connection from="-26562391#0" to="26562389#3" fromLane="0" toLane="0" via=":291185195_0_0" dir="l" state="M"/>
    <connection from="-26562391#0" to="-26562389#2" fromLane="0" toLane="0" via=":291185195_1_0" dir="r" state="="/>
    <connection from="-26562391#0" to="26562391#0" fromLane="0" toLane="0" via=":291185195_2_0" dir="T" state="="/>
    <connection from="-26562391#1" to="-26562396" fromLane="0" toLane="0" via=":291185194_0_0" dir="l" state="M"/>
    <connection from="-26562391#1" to="-26562391#0" fromLane="0" toLane="0" via=":291185194_1_0" dir="s" state="="/>
    <connection from="-26562391#1" to="26562391#1" fromLane="0" toLane="0" via=":291185194_2_0" dir="T" state="="/>
    <connection from="-26562396" to="26562389#4" fromLane="0" toLane="0" via=":291185192_3_0" dir="l" state="M"/>
    <connection from="-26562396" to="-26562389#3" fromLane="0" toLane="0" via=":291185192_4_0" dir="r" state="="/>
    <connection from="-26562396" to="26562396" fromLane="0" toLane="0" via=":291185192_5_0" dir="T" state="="/>
    <connection from="-26562404#0" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_0_0" dir="l" state="M"/>
    <connection from="-26562404#0" to="26562389#5" fromLane="0" toLane="0" via=":291185409_1_0" dir="r" state="="/>
    <connection from="-26562404#0" to="26562404#0" fromLane="0" toLane="0" via=":291185409_2_0" dir="T" state="="/>
    <connection from="-26562404#1" to="-37752125#1" fromLane="0" toLane="0" via=":442839527_3_0" dir="l" state="M"/>
    <connection from="-26562404#1" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_4_0" dir="s" state="="/>
    <connection from="-26562404#1" to="26562404#1" fromLane="0" toLane="0" via=":442839527_5_0" dir="T" state="="/>
    <connection from="-26562404#2" to="37752125#0" fromLane="0" toLane="0" via=":442839529_3_0" dir="l" state="M"/>
    <connection from="-26562404#2" to="-26562404#1" fromLane="0" toLane="0" via=":442839529_4_0" dir="s" state="="/>
    <connection from="-26562404#2" to="26562404#2" fromLane="0" toLane="0" via=":442839529_5_0" dir="T" state="="/>
    <connection from="-26775981#0" to="38167738#6" fromLane="0" toLane="1" via=":293695864_2_0" dir="l" state="m"/>
    <connection from="-26775981#0" to="-38167738#5" fromLane="0" toLane="1" via=":293695864_3_0" dir="r" state="m"/>
    <connection from="-26775981#0" to="26775981#0" fromLane="0" toLane="0" via=":293695864_4_0" dir="T" state="m"/>
    <connection from="-26775981#1" to="-26775981#0" fromLane="0" toLane="0" via=":293696006_0_0" dir="s" state="M"/>
    <connection from="-26775981#1" to="26775984" fromLane="0" toLane="0" via=":293696006_1_0" dir="r" state="="/>
    <connection from="-26775981#1" to="26775981#1" fromLane="0" toLane="0" via=":293696006_2_0" dir="T" state="="/>
    <connection from="-26775981#2" to="-26775981#1" fromLane="0" toLane="0" via=":429587899_0_0" dir="s" state="M"/>
    <connection from="-26775981#2" to="-36943301" fromLane="0" toLane="0" via=":429587899_1_0" dir="r" state="="/>
    <connection from="-26775981#2" to="26775981#2" fromLane="0" toLane="0" via=":429587899_2_0" dir="T" state="="/>
    <connection from="-26775981#3" to="-26775981#2" fromLane="0" toLane="0" via=":293696234_0_0" dir="s" state="M"/>
    <connection from="-26775981#3" to="26776014#0" fromLane="0" toLane="0" via=":293696234_1_0" dir="r" state="="/>
    <connection from="-26775981#3" to="26775981#3" fromLane="0" toLane="0" via=":293696234_2_0" dir="T" state="="/>
    <connection from="-26775984" to="26775981#1" fromLane="0" toLane="0" via=":293696006_3_0" dir="l" state="M"/>
    <connection from="-26775984" to="-26775981#0" fromLane="0" toLane="0" via=":293696006_4_0" dir="r" state="="/>
    <connection from="-26775984" to="26775984" fromLane="0" toLane="0" via=":293696006_5_0" dir="T" state="="/>
    <connection from="-26776014#0" to="26775981#3" fromLane="0" toLane="0" via=":293696234_3_0" dir="l" state="M"/>
    <connection from="-26776014#0" to="-26775981#2" fromLane="0" toLane="0" via=":293696234_4_0" dir="r" state="="/>
    <connection from="-26776014#0" to="26776014#0" fromLane="0" toLane="0" via=":293696234_5_0" dir="T" state="="/>
    <connection from="-26776014#1" to="-26776014#0" fromLane="0" toLane="0" via=":293696352_3_0" dir="l" state="M"/>
    <connection from="-26776014#1" to="36943296#0" fromLane="0" toLane="0" via=":293696352_4_0" dir="r" state="="/>
    <connection from="-26776014#1" to="26776014#1" fromLane="0" toLane="0" via=":293696352_5_0" dir="T" state="="/>
    <connection from="-26776014#2" to="-31288488" fromLane="0" toLane="0" via=":293696354_3_0" dir="s" state="M"/>
    <connection from="-26776014#2" to="-26776014#1" fromLane="0" toLane="0" via=":293696354_4_0" dir="r" state="="/>
    <connection from="-26776014#2" to="26776014#2" fromLane="0" toLane="0" via=":293696354_5_0" dir="T" state="="/>
    <connection from="-26776014#3" to="-26776014#2" fromLane="0" toLane="0" via=":293696356_2_0" dir="l" state="M"/>
    <connection from="-26776014#3" to="26776014#3" fromLane="0" toLane="0" via=":293696356_3_0" dir="T" state="="/>
    <connection from="-26776014#4" to="-26776014#3" fromLane="0" toLane="0" via=":429587898_3_0" dir="s" state="M"/>
    <connection from="-26776014#4" to="36943288#0" fromLane="0" toLane="0" via=":429587898_4_0" dir="r" state="="/>
    <connection from="-26776014#4" to="26776014#4" fromLane="0" toLane="0" via=":429587898_5_0" dir="T" state="="/>
    <connection from="-26776026#0" to="38167738#3" fromLane="0" toLane="1" via=":293696530_2_0" dir="l" state="m"/>
    <connection from="-26776026#0" to="-38167738#2" fromLane="0" toLane="1" via=":293696530_3_0" dir="r" state="m"/>
    <connection from="-26776026#0" to="26776026#0" fromLane="0" toLane="0" via=":293696530_4_0" dir="T" state="m"/>
    <connection from="-26776026#1" to="26776032" fromLane="0" toLane="0" via=":293696558_3_0" dir="l" state="M"/>
    <connection from="-26776026#1" to="-26776026#0" fromLane="0" toLane="0" via=":293696558_4_0" dir="s" state="="/>
    <connection from="-26776026#1" to="26776026#1" fromLane="0" toLane="0" via=":293696558_5_0" dir="T" state="="/>
    <connection from="-26776032" to="-26776026#0" fromLane="0" toLane="0" via=":293696558_0_0" dir="l" state="M"/>
    <connection from="-26776032" to="26776026#1" fromLane="0" toLane="0" via=":293696558_1_0" dir="r" state="="/>
    <connection from="-26776032" to="26776032" fromLane="0" toLane="0" via=":293696558_2_0" dir="T" state="="/>
    <connection from="-27059094" to="7745716#1" fromLane="0" toLane="1" via=":634580664_2_0" dir="r" state="m"/>
    <connection from="-27059094" to="27059094" fromLane="0" toLane="0" via=":634580664_3_0" dir="T" state="m"/>
    <connection from="-27059110#0" to="7745716#3" fromLane="0" toLane="1" via=":270703391_2_0" dir="l" state="m"/>
    <connection from="-27059110#0" to="27059110#0" fromLane="0" toLane="0" via=":270703391_3_0" dir="T" state="m"/>
    <connection from="-27059110#1" to="-27059110#0" fromLane="0" toLane="0" via=":467106195_0_0" dir="s" state="M"/>
    <connection from="-27059110#1" to="27059110#1" fromLane="0" toLane="0" via=":467106195_1_0" dir="T" state="m"/>
    <connection from="-30738461" to="30738461" fromLane="0" toLane="0" via=":339975562_0_0" dir="T" state="M"/>
    <connection from="-31288488" to="31288488" fromLane="0" toLane="0" via=":348042902_0_0" dir="T" state="M"/>
    <connection from="-33049407#0" to="33049438#0" fromLane="1" toLane="2" via=":27557127_0_0" dir="r" state="m"/>
    <connection from="-33049407#0" to="64797654#3" fromLane="1" toLane="1" via=":27557127_1_0" dir="T" state="M"/>
    <connection from="-33049407#0" to="33049407#0" fromLane="1" toLane="1" via=":27557127_2_0" dir="T" state="m"/>
    <connection from="-33049407#1" to="-33049407#0" fromLane="1" toLane="1" via=":378917495_0_0" dir="s" state="M"/>
    <connection from="-33049407#1" to="64797654#4" fromLane="1" toLane="1" via=":378917495_1_0" dir="T" state="m"/>
    <connection from="-33049407#1" to="33049407#1" fromLane="1" toLane="1" via=":378917495_2_0" dir="T" state="m"/>
    <connection from="-33049407#2" to="-33049407#1" fromLane="1" toLane="1" via=":59824154_0_0" dir="s" state="M"/>
    <connection from="-33049407#2" to="64797654#5" fromLane="1" toLane="1" via=":59824154_1_0" dir="T" state="m"/>
    <connection from="-33049407#2" to="33049407#2" fromLane="1" toLane="1" via=":59824154_2_0" dir="T" state="m"/>
    <connection from="-33049407#3" to="165574143" fromLane="1" toLane="1" via=":1771199559_4_0" dir="l" state="m"/>
    <connection from="-33049407#3" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_5_0" dir="s" state="M"/>
    <connection from="-33049407#3" to="64797654#6" fromLane="1" toLane="1" via=":1771199559_6_0" dir="T" state="m"/>
    <connection from="-33049407#3" to="33049407#3" fromLane="1" toLane="1" via=":1771199559_7_0" dir="T" state="m"/>
    <connection from="-33049407#4" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_0_0" dir="s" state="M"/>
    <connection from="-33049407#4" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_1_0" dir="r" state="m"/>
    <connection from="-33049407#4" to="64797654#7" fromLane="1" toLane="1" via=":269964113_2_0" dir="T" state="m"/>
    <connection from="-33049407#4" to="33049407#4" fromLane="1" toLane="1" via=":269964113_3_0" dir="T" state="m"/>
    <connection from="-33049407#5" to="-33049407#4" fromLane="1" toLane="1" via=":480440288_0_0" dir="s" state="M"/>
    <connection from="-33049407#5" to="64797654#8" fromLane="1" toLane="1" via=":480440288_1_0" dir="T" state="m"/>
    <connection from="-33049407#5" to="33049407#5" fromLane="1" toLane="1" via=":480440288_2_0" dir="T" state="m"/>
    <connection from="-33049407#6" to="-33049407#5" fromLane="1" toLane="1" via=":59824195_0_0" dir="s" state="M"/>
    <connection from="-33049407#6" to="64797654#9" fromLane="1" toLane="1" via=":59824195_1_0" dir="T" state="m"/>
    <connection from="-33049407#6" to="33049407#6" fromLane="1" toLane="1" via=":59824195_2_0" dir="T" state="m"/>
    <connection from="-33049407#7" to="-33049407#6" fromLane="1" toLane="1" via=":266777507_0_0" dir="s" state="M"/>
    <connection from="-33049407#7" to="64797654#10" fromLane="1" toLane="1" via=":266777507_1_0" dir="T" state="m"/>
    <connection from="-33049407#7" to="33049407#7" fromLane="1" toLane="1" via=":266777507_2_0" dir="T" state="m"/>
    <connection from="-33070760#0" to="33070760#0" fromLane="1" toLane="1" via=":26154191_0_0" dir="T" state="M"/>
    <connection from="-33070760#1" to="-33070760#0" fromLane="1" toLane="1" via=":34677711_0_0" dir="s" state="M"/>
    <connection from="-33070760#1" to="5088373#0" fromLane="1" toLane="1" via=":34677711_1_0" dir="r" state="m"/>
    <connection from="-33070760#1" to="33070760#1" fromLane="1" toLane="1" via=":34677711_2_0" dir="T" state="m"/>
    <connection from="-33070760#2" to="5724308#0" fromLane="1" toLane="1" via=":43242031_3_0" dir="l" state="="/>
    <connection from="-33070760#2" to="-33070760#1" fromLane="1" toLane="1" via=":43242031_4_0" dir="s" state="="/>
    <connection from="-33070760#2" to="33070760#2" fromLane="1" toLane="1" via=":43242031_5_0" dir="T" state="="/>
    <connection from="-33070760#3" to="24396404" fromLane="1" toLane="0" via=":264778809_3_0" dir="l" state="m"/>
    <connection from="-33070760#3" to="-33070760#2" fromLane="1" toLane="1" via=":264778809_4_0" dir="s" state="M"/>
    <connection from="-36943288#0" to="26776014#4" fromLane="0" toLane="0" via=":429587898_6_0" dir="l" state="M"/>
    <connection from="-36943288#0" to="-26776014#3" fromLane="0" toLane="0" via=":429587898_7_0" dir="r" state="="/>
    <connection from="-36943288#0" to="36943288#0" fromLane="0" toLane="0" via=":429587898_8_0" dir="T" state="="/>
    <connection from="-36943288#1" to="-36943288#0" fromLane="0" toLane="0" via=":667901703_2_0" dir="s" state="M"/>
    <connection from="-36943288#1" to="36943288#1" fromLane="0" toLane="0" via=":667901703_3_0" dir="T" state="m"/>
    <connection from="-36943292#0" to="36943292#0" fromLane="0" toLane="0" via=":429587907_0_0" dir="T" state="M"/>
    <connection from="-36943292#1" to="-36943292#0" fromLane="0" toLane="0" via=":429587900_0_0" dir="s" state="M"/>
    <connection from="-36943292#1" to="-36943288#1" fromLane="0" toLane="0" via=":429587900_1_0" dir="r" state="="/>
    <connection from="-36943292#1" to="36943292#1" fromLane="0" toLane="0" via=":429587900_2_0" dir="T" state="="/>
    <connection from="-36943296#0" to="26776014#1" fromLane="0" toLane="0" via=":293696352_6_0" dir="l" state="M"/>
    <connection from="-36943296#0" to="-26776014#0" fromLane="0" toLane="0" via=":293696352_7_0" dir="s" state="="/>
    <connection from="-36943296#0" to="36943296#0" fromLane="0" toLane="0" via=":293696352_8_0" dir="T" state="="/>
    <connection from="-36943296#1" to="-36943296#0" fromLane="0" toLane="0" via=":667901708_2_0" dir="s" state="M"/>
    <connection from="-36943296#1" to="36943296#1" fromLane="0" toLane="0" via=":667901708_3_0" dir="T" state="m"/>
    <connection from="-36943301" to="36943301" fromLane="0" toLane="0" via=":429587940_0_0" dir="T" state="M"/>
    <connection from="-37601918" to="26562389#1" fromLane="0" toLane="0" via=":440765481_0_0" dir="l" state="M"/>
    <connection from="-37601918" to="-26562389#0" fromLane="0" toLane="0" via=":440765481_1_0" dir="r" state="="/>
    <connection from="-37601918" to="37601918" fromLane="0" toLane="0" via=":440765481_2_0" dir="T" state="="/>
    <connection from="-37752125#0" to="-26562404#1" fromLane="0" toLane="0" via=":442839529_0_0" dir="l" state="M"/>
    <connection from="-37752125#0" to="26562404#2" fromLane="0" toLane="0" via=":442839529_1_0" dir="r" state="="/>
    <connection from="-37752125#0" to="37752125#0" fromLane="0" toLane="0" via=":442839529_2_0" dir="T" state="="/>
    <connection from="-37752125#1" to="-37752125#0" fromLane="0" toLane="0" via=":442839558_2_0" dir="s" state="M"/>
    <connection from="-37752125#1" to="37752125#1" fromLane="0" toLane="0" via=":442839558_3_0" dir="T" state="m"/>
    <connection from="-38167738#0" to="7782975#3" fromLane="1" toLane="1" via=":269964106_0_0" dir="l" state="m"/>
    <connection from="-38167738#0" to="-25068137" fromLane="1" toLane="1" via=":269964106_1_0" dir="s" state="M"/>
    <connection from="-38167738#0" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_2_0" dir="r" state="m"/>
    <connection from="-38167738#0" to="38167738#0" fromLane="1" toLane="1" via=":269964106_3_0" dir="T" state="m"/>
    <connection from="-38167738#1" to="-38167738#0" fromLane="1" toLane="1" via=":1424270250_0_0" dir="s" state="M"/>
    <connection from="-38167738#2" to="-38167738#1" fromLane="1" toLane="1" via=":436828502_0_0" dir="s" state="M"/>
    <connection from="-38167738#3" to="-38167738#2" fromLane="1" toLane="1" via=":293696530_0_0" dir="s" state="M"/>
    <connection from="-38167738#3" to="26776026#0" fromLane="1" toLane="0" via=":293696530_1_0" dir="r" state="m"/>
    <connection from="-38167738#4" to="-38167738#3" fromLane="1" toLane="1" via=":440696682_0_0" dir="s" state="M"/>
    <connection from="-38167738#5" to="-26562389#5" fromLane="1" toLane="0" via=":291185143_0_0" dir="l" state="m"/>
    <connection from="-38167738#5" to="-38167738#4" fromLane="1" toLane="1" via=":291185143_1_0" dir="s" state="M"/>
    <connection from="-38167738#6" to="-38167738#5" fromLane="1" toLane="1" via=":293695864_0_0" dir="s" state="M"/>
    <connection from="-38167738#6" to="26775981#0" fromLane="1" toLane="0" via=":293695864_1_0" dir="r" state="m"/>
    <connection from="-38167738#7" to="-38167738#6" fromLane="1" toLane="1" via=":1424274807_0_0" dir="s" state="M"/>
    <connection from="-38167738#7" to="129014453" fromLane="1" toLane="0" via=":1424274807_1_0" dir="r" state="m"/>
    <connection from="-38167738#8" to="-26562404#2" fromLane="1" toLane="0" via=":291185412_0_0" dir="l" state="m"/>
    <connection from="-38167738#8" to="-38167738#7" fromLane="1" toLane="1" via=":291185412_1_0" dir="s" state="M"/>
    <connection from="-38167741#1" to="61734682#2" fromLane="1" toLane="1" via=":cluster_269964112_269964114_0_0" dir="l" state="m"/>
    <connection from="-38167741#1" to="-38167738#8" fromLane="1" toLane="1" via=":cluster_269964112_269964114_1_0" dir="s" state="m"/>
    <connection from="-38167741#1" to="23207363#1" fromLane="1" toLane="2" via=":cluster_269964112_269964114_2_0" dir="r" state="m"/>
    <connection from="-38167741#1" to="38167741#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_3_0" dir="T" state="m"/>
    <connection from="-38167741#2" to="5237597" fromLane="1" toLane="0" via=":36854115_0_0" dir="l" state="m"/>
    <connection from="-38167741#2" to="-38167741#1" fromLane="1" toLane="1" via=":36854115_1_0" dir="s" state="M"/>
    <connection from="-38167741#3" to="-5237595" fromLane="1" toLane="1" via=":36854116_0_0" dir="l" state="="/>
    <connection from="-38167741#3" to="-38167741#2" fromLane="1" toLane="1" via=":36854116_1_0" dir="s" state="="/>
    <connection from="-38167741#3" to="38167741#3" fromLane="1" toLane="1" via=":36854116_2_0" dir="T" state="="/>
    <connection from="-38167741#5" to="-5724307" fromLane="1" toLane="1" via=":cluster_339975567_43242046_0_0" dir="l" state="m"/>
    <connection from="-38167741#5" to="-38167741#3" fromLane="1" toLane="1" via=":cluster_339975567_43242046_1_0" dir="s" state="M"/>
    <connection from="-38167741#5" to="-30738461" fromLane="1" toLane="0" via=":cluster_339975567_43242046_2_0" dir="r" state="m"/>
    <connection from="-38167741#5" to="38167741#5" fromLane="1" toLane="1" via=":cluster_339975567_43242046_3_0" dir="T" state="m"/>
    <connection from="-4304448#1" to="206498903" fromLane="1" toLane="1" via=":cluster_26153648_34043448_8_0" dir="l" state="m"/>
    <connection from="-4304448#1" to="4314834#1" fromLane="1" toLane="2" via=":cluster_26153648_34043448_9_0" dir="r" state="m"/>
    <connection from="-4304448#1" to="4304448#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_10_0" dir="T" state="m"/>
    <connection from="-44068783" to="30425847#3" fromLane="0" toLane="2" via=":560140373_3_0" dir="r" state="m"/>
    <connection from="-44068783" to="44068783" fromLane="0" toLane="0" via=":560140373_4_0" dir="T" state="m"/>
    <connection from="-44419041" to="108892340#1" fromLane="0" toLane="1" via=":564631546_0_0" dir="l" state="m"/>
    <connection from="-44419041" to="-108892340#0" fromLane="0" toLane="1" via=":564631546_1_0" dir="r" state="m"/>
    <connection from="-44419041" to="44419041" fromLane="0" toLane="0" via=":564631546_2_0" dir="T" state="m"/>
    <connection from="-50005239#0" to="25485133#0" fromLane="0" toLane="0" via=":277697623_0_0" dir="l" state="M"/>
    <connection from="-50005239#0" to="-25485133#2" fromLane="0" toLane="0" via=":277697623_1_0" dir="r" state="="/>
    <connection from="-50005239#0" to="50005239#0" fromLane="0" toLane="0" via=":277697623_2_0" dir="T" state="="/>
    <connection from="-50005239#1" to="-50005239#0" fromLane="0" toLane="0" via=":622336960_2_0" dir="s" state="M"/>
    <connection from="-50005239#1" to="50005239#1" fromLane="0" toLane="0" via=":622336960_3_0" dir="T" state="m"/>
    <connection from="-50005239#2" to="-50005239#1" fromLane="0" toLane="0" via=":622336968_2_0" dir="s" state="M"/>
    <connection from="-50005239#2" to="50005239#2" fromLane="0" toLane="0" via=":622336968_3_0" dir="T" state="m"/>
    <connection from="-5088373#0" to="33070760#1" fromLane="1" toLane="1" via=":34677711_3_0" dir="l" state="m"/>
    <connection from="-5088373#0" to="-33070760#0" fromLane="1" toLane="1" via=":34677711_4_0" dir="r" state="m"/>
    <connection from="-5088373#0" to="5088373#0" fromLane="1" toLane="1" via=":34677711_5_0" dir="T" state="m"/>
    <connection from="-5088373#1" to="-5088373#0" fromLane="1" toLane="1" via=":34677731_6_0" dir="s" state="M"/>
    <connection from="-5088373#1" to="8013387" fromLane="1" toLane="1" via=":34677731_7_0" dir="r" state="m"/>
    <connection from="-5088373#1" to="5088373#1" fromLane="1" toLane="1" via=":34677731_8_0" dir="T" state="m"/>
    <connection from="-5088373#2" to="-50005239#2" fromLane="1" toLane="0" via=":277697633_5_0" dir="l" state="m"/>
    <connection from="-5088373#2" to="-5088373#1" fromLane="1" toLane="1" via=":277697633_6_0" dir="s" state="M"/>
    <connection from="-5088373#3" to="-5088373#2" fromLane="1" toLane="1" via=":622336999_1_0" dir="s" state="M"/>
    <connection from="-5088373#4" to="-5088373#3" fromLane="1" toLane="1" via=":622336990_1_0" dir="s" state="M"/>
    <connection from="-5229164#0" to="5229164#0" fromLane="1" toLane="1" via=":34814874_0_0" dir="T" state="M"/>
    <connection from="-5229164#1" to="159243113" fromLane="1" toLane="1" via=":34814866_4_0" dir="l" state="="/>
    <connection from="-5229164#1" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_5_0" dir="s" state="="/>
    <connection from="-5229164#1" to="-165574143" fromLane="1" toLane="1" via=":34814866_6_0" dir="r" state="="/>
    <connection from="-5229164#1" to="5229164#1" fromLane="1" toLane="1" via=":34814866_7_0" dir="T" state="="/>
    <connection from="-5237595" to="166445406" fromLane="1" toLane="2" via=":28142772_3_0" dir="r" state="m"/>
    <connection from="-5237595" to="5237595" fromLane="1" toLane="1" via=":28142772_4_0" dir="T" state="m"/>
    <connection from="-5237597" to="-38167741#1" fromLane="0" toLane="1" via=":36854115_4_0" dir="l" state="m"/>
    <connection from="-5237597" to="38167741#2" fromLane="0" toLane="1" via=":36854115_5_0" dir="r" state="m"/>
    <connection from="-5237597" to="5237597" fromLane="0" toLane="0" via=":36854115_6_0" dir="T" state="m"/>
    <connection from="-5724307" to="33049438#1" fromLane="1" toLane="2" via=":43242043_3_0" dir="r" state="m"/>
    <connection from="-5724307" to="5724307" fromLane="1" toLane="1" via=":43242043_4_0" dir="T" state="m"/>
    <connection from="-5724308#0" to="-33070760#1" fromLane="1" toLane="1" via=":43242031_0_0" dir="l" state="="/>
    <connection from="-5724308#0" to="33070760#2" fromLane="1" toLane="1" via=":43242031_1_0" dir="r" state="="/>
    <connection from="-5724308#0" to="5724308#0" fromLane="1" toLane="1" via=":43242031_2_0" dir="T" state="="/>
    <connection from="-5724308#1" to="-5724308#0" fromLane="1" toLane="1" via=":278878848_0_0" dir="s" state="M"/>
    <connection from="-5724308#2" to="-5724308#1" fromLane="1" toLane="1" via=":70936994_0_0" dir="s" state="M"/>
    <connection from="-5724308#2" to="9363503#0" fromLane="1" toLane="1" via=":70936994_1_0" dir="r" state="="/>
    <connection from="-5724308#2" to="5724308#2" fromLane="1" toLane="1" via=":70936994_2_0" dir="T" state="="/>
    <connection from="-7782975#0" to="7782975#0" fromLane="1" toLane="1" via=":26189946_0_0" dir="T" state="M"/>
    <connection from="-7782975#1" to="-7782975#0" fromLane="1" toLane="1" via=":293696357_5_0" dir="s" state="M"/>
    <connection from="-7782975#1" to="-26776014#4" fromLane="1" toLane="0" via=":293696357_6_0" dir="r" state="m"/>
    <connection from="-7782975#2" to="-7782975#1" fromLane="1" toLane="1" via=":667901709_1_0" dir="s" state="M"/>
    <connection from="-7782975#3" to="-25068137" fromLane="1" toLane="1" via=":269964106_12_0" dir="l" state="m"/>
    <connection from="-7782975#3" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_13_0" dir="s" state="m"/>
    <connection from="-7782975#3" to="38167738#0" fromLane="1" toLane="1" via=":269964106_14_0" dir="r" state="m"/>
    <connection from="-7782975#3" to="7782975#3" fromLane="1" toLane="1" via=":269964106_15_0" dir="T" state="m"/>
    <connection from="-7782975#4" to="-7782975#3" fromLane="1" toLane="1" via=":26189950_2_0" dir="s" state="M"/>
    <connection from="-7782975#4" to="26562389#0" fromLane="1" toLane="0" via=":26189950_3_0" dir="r" state="m"/>
    <connection from="-8013387" to="5088373#1" fromLane="1" toLane="1" via=":34677731_0_0" dir="l" state="m"/>
    <connection from="-8013387" to="-5088373#0" fromLane="1" toLane="1" via=":34677731_1_0" dir="r" state="m"/>
    <connection from="-8013387" to="8013387" fromLane="1" toLane="1" via=":34677731_2_0" dir="T" state="m"/>
    <connection from="-8034799#0" to="206498911#0" fromLane="1" toLane="1" via=":34677652_6_0" dir="l" state="="/>
    <connection from="-8034799#0" to="-4304448#1" fromLane="1" toLane="1" via=":34677652_7_0" dir="r" state="="/>
    <connection from="-8034799#0" to="8034799#0" fromLane="1" toLane="1" via=":34677652_8_0" dir="T" state="="/>
    <connection from="-8034799#1" to="-8034799#0" fromLane="1" toLane="1" via=":1476473564_5_0" dir="s" state="M"/>
    <connection from="-8034799#1" to="134220302" fromLane="1" toLane="0" via=":1476473564_6_0" dir="r" state="m"/>
    <connection from="-8034799#2" to="-8034799#1" fromLane="1" toLane="1" via=":1476473559_5_0" dir="s" state="M"/>
    <connection from="-8034799#2" to="134220300" fromLane="1" toLane="0" via=":1476473559_6_0" dir="r" state="m"/>
    <connection from="-8034799#3" to="-8034799#2" fromLane="1" toLane="1" via=":1835408176_1_0" dir="s" state="M"/>
    <connection from="-8034799#4" to="24038534#0" fromLane="1" toLane="0" via=":34677659_5_0" dir="l" state="m"/>
    <connection from="-8034799#4" to="-8034799#3" fromLane="1" toLane="1" via=":34677659_6_0" dir="s" state="M"/>
    <connection from="-8034799#5" to="-8034799#4" fromLane="1" toLane="1" via=":1367507447_5_0" dir="s" state="M"/>
    <connection from="-8034799#5" to="122351619" fromLane="1" toLane="0" via=":1367507447_6_0" dir="r" state="m"/>
    <connection from="-8034799#6" to="-8034799#5" fromLane="1" toLane="1" via=":467011002_1_0" dir="s" state="M"/>
    <connection from="103268088#0" to="121069898#0" fromLane="0" toLane="0" via=":1356135515_0_0" dir="l" state="M"/>
    <connection from="103268088#0" to="103268088#1" fromLane="0" toLane="0" via=":1356135515_1_0" dir="s" state="="/>
    <connection from="103268088#0" to="-103268088#0" fromLane="0" toLane="0" via=":1356135515_2_0" dir="T" state="="/>
    <connection from="103268088#1" to="206498911#2" fromLane="0" toLane="1" via=":260700546_0_0" dir="l" state="m"/>
    <connection from="103268088#1" to="-206498911#1" fromLane="0" toLane="1" via=":260700546_1_0" dir="r" state="m"/>
    <connection from="103268088#1" to="-103268088#1" fromLane="0" toLane="0" via=":260700546_2_0" dir="T" state="m"/>
    <connection from="108892340#0" to="44419041" fromLane="1" toLane="0" via=":564631546_3_0" dir="l" state="m"/>
    <connection from="108892340#0" to="108892340#1" fromLane="1" toLane="1" via=":564631546_4_0" dir="s" state="M"/>
    <connection from="108892340#1" to="4314834#0" fromLane="1" toLane="1" via=":26155586_1_0" dir="s" state="m"/>
    <connection from="108892340#1" to="4314834#0" fromLane="1" toLane="2" via=":26155586_1_1" dir="s" state="m"/>
    <connection from="121068763" to="29136063#1" fromLane="0" toLane="2" via=":1356130769_3_0" dir="r" state="m"/>
    <connection from="121068763" to="-121068763" fromLane="0" toLane="0" via=":1356130769_4_0" dir="T" state="m"/>
    <connection from="121068764" to="-121068764" fromLane="0" toLane="0" via=":1356130749_0_0" dir="T" state="M"/>
    <connection from="121069898#0" to="121069898#1" fromLane="0" toLane="0" via=":1356135516_0_0" dir="s" state="M"/>
    <connection from="121069898#0" to="-121069898#0" fromLane="0" toLane="0" via=":1356135516_1_0" dir="T" state="m"/>
    <connection from="121069898#1" to="-121069898#1" fromLane="0" toLane="0" via=":1356135510_0_0" dir="T" state="M"/>
    <connection from="122351619" to="-122351619" fromLane="0" toLane="0" via=":1367507446_0_0" dir="T" state="M"/>
    <connection from="129014453" to="-129014453" fromLane="0" toLane="0" via=":1424274808_0_0" dir="T" state="M"/>
    <connection from="134220300" to="-134220300" fromLane="0" toLane="0" via=":1476473561_0_0" dir="T" state="M"/>
    <connection from="134220302" to="-134220302" fromLane="0" toLane="0" via=":1476473555_0_0" dir="T" state="M"/>
    <connection from="136492644" to="-136492644" fromLane="0" toLane="0" via=":1497216949_0_0" dir="T" state="M"/>
    <connection from="159243113" to="-159243113" fromLane="1" toLane="1" via=":63357043_0_0" dir="T" state="M"/>
    <connection from="165574143" to="5229164#1" fromLane="1" toLane="1" via=":34814866_8_0" dir="l" state="="/>
    <connection from="165574143" to="159243113" fromLane="1" toLane="1" via=":34814866_9_0" dir="s" state="="/>
    <connection from="165574143" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_10_0" dir="r" state="="/>
    <connection from="165574143" to="-165574143" fromLane="1" toLane="1" via=":34814866_11_0" dir="T" state="="/>
    <connection from="166445405" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_0_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="0" dir="l" state="O"/>
    <connection from="166445405" to="23204862" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_1_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="1" dir="s" state="O"/>
    <connection from="166445405" to="23204862" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_1_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="2" dir="s" state="O"/>
    <connection from="166445405" to="23207363#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_3_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="3" dir="r" state="o"/>
    <connection from="166445405" to="29136063#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_4_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="4" dir="T" state="o"/>
    <connection from="166445406" to="166445405" fromLane="1" toLane="1" via=":1778997184_0_0" dir="s" state="M"/>
    <connection from="166445406" to="166445405" fromLane="2" toLane="2" via=":1778997184_0_1" dir="s" state="M"/>
    <connection from="166445407" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_5_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="5" dir="l" state="o"/>
    <connection from="166445407" to="30425847#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_6_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="6" dir="s" state="o"/>
    <connection from="166445407" to="30425847#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_6_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="7" dir="s" state="o"/>
    <connection from="166445407" to="23204862" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_8_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="8" dir="r" state="o"/>
    <connection from="166445407" to="23207363#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_9_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="9" dir="T" state="o"/>
    <connection from="166445412" to="23204862" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_15_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="15" dir="l" state="o"/>
    <connection from="166445412" to="23207363#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_16_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="16" dir="s" state="o"/>
    <connection from="166445412" to="23207363#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_16_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="17" dir="s" state="o"/>
    <connection from="166445412" to="29136063#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_18_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="18" dir="r" state="o"/>
    <connection from="166445412" to="30425847#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_19_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="19" dir="T" state="o"/>
    <connection from="206498903" to="-108892340#1" fromLane="1" toLane="1" via=":26155586_0_0" dir="s" state="M"/>
    <connection from="206498911#0" to="206498911#1" fromLane="1" toLane="1" via=":247378385_0_0" dir="s" state="m"/>
    <connection from="206498911#0" to="-22959383" fromLane="1" toLane="1" via=":247378385_1_0" dir="r" state="m"/>
    <connection from="206498911#0" to="-206498911#0" fromLane="1" toLane="1" via=":247378385_2_0" dir="T" state="m"/>
    <connection from="206498911#1" to="-103268088#1" fromLane="1" toLane="0" via=":260700546_3_0" dir="l" state="m"/>
    <connection from="206498911#1" to="206498911#2" fromLane="1" toLane="1" via=":260700546_4_0" dir="s" state="M"/>
    <connection from="206498911#2" to="206498911#3" fromLane="1" toLane="1" via=":1356135514_0_0" dir="s" state="M"/>
    <connection from="206498911#3" to="-206498911#3" fromLane="1" toLane="1" via=":26153898_0_0" dir="T" state="M"/>
    <connection from="22959383" to="-206498911#0" fromLane="1" toLane="1" via=":247378385_3_0" dir="l" state="m"/>
    <connection from="22959383" to="206498911#1" fromLane="1" toLane="1" via=":247378385_4_0" dir="r" state="m"/>
    <connection from="22959383" to="-22959383" fromLane="1" toLane="1" via=":247378385_5_0" dir="T" state="m"/>
    <connection from="23204862" to="4304448#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_0_0" dir="l" state="m"/>
    <connection from="23204862" to="206498903" fromLane="1" toLane="1" via=":cluster_26153648_34043448_1_0" dir="s" state="M"/>
    <connection from="23204862" to="206498903" fromLane="2" toLane="2" via=":cluster_26153648_34043448_1_1" dir="s" state="M"/>
    <connection from="23204862" to="4314834#1" fromLane="2" toLane="2" via=":cluster_26153648_34043448_3_0" dir="T" state="m"/>
    <connection from="23207363#0" to="-38167738#8" fromLane="1" toLane="1" via=":cluster_269964112_269964114_13_0" dir="l" state="m"/>
    <connection from="23207363#0" to="23207363#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_14_0" dir="s" state="M"/>
    <connection from="23207363#0" to="23207363#1" fromLane="2" toLane="2" via=":cluster_269964112_269964114_14_1" dir="s" state="M"/>
    <connection from="23207363#0" to="38167741#1" fromLane="2" toLane="1" via=":cluster_269964112_269964114_16_0" dir="r" state="m"/>
    <connection from="23207363#0" to="61734682#2" fromLane="2" toLane="2" via=":cluster_269964112_269964114_17_0" dir="T" state="m"/>
    <connection from="23207363#1" to="23207363#2" fromLane="1" toLane="1" via=":293667015_0_0" dir="s" state="M"/>
    <connection from="23207363#1" to="23207363#2" fromLane="2" toLane="2" via=":293667015_0_1" dir="s" state="M"/>
    <connection from="23207363#1" to="26773163" fromLane="2" toLane="0" via=":293667015_2_0" dir="r" state="M"/>
    <connection from="23209601#0" to="23209601#1" fromLane="1" toLane="1" via=":34673586_0_0" dir="s" state="M"/>
    <connection from="23209601#0" to="23209601#1" fromLane="2" toLane="2" via=":34673586_0_1" dir="s" state="M"/>
    <connection from="23209601#1" to="23209601#2" fromLane="1" toLane="1" via=":289047459_2_0" dir="s" state="M"/>
    <connection from="23209601#1" to="23209601#2" fromLane="2" toLane="2" via=":289047459_2_1" dir="s" state="M"/>
    <connection from="23209601#1" to="26384237#0" fromLane="2" toLane="0" via=":289047459_4_0" dir="r" state="M"/>
    <connection from="23209601#2" to="-8034799#6" fromLane="1" toLane="1" via=":cluster_26153656_34673725_9_0" dir="l" state="m"/>
    <connection from="23209601#2" to="23209601#3" fromLane="1" toLane="1" via=":cluster_26153656_34673725_10_0" dir="s" state="M"/>
    <connection from="23209601#2" to="23209601#3" fromLane="2" toLane="2" via=":cluster_26153656_34673725_10_1" dir="s" state="M"/>
    <connection from="23209601#2" to="-25363135#2" fromLane="2" toLane="1" via=":cluster_26153656_34673725_12_0" dir="r" state="m"/>
    <connection from="23209601#2" to="30425847#1" fromLane="2" toLane="2" via=":cluster_26153656_34673725_13_0" dir="T" state="m"/>
    <connection from="23209601#3" to="166445412" fromLane="1" toLane="1" via=":1356130728_2_0" dir="s" state="M"/>
    <connection from="23209601#3" to="166445412" fromLane="2" toLane="2" via=":1356130728_2_1" dir="s" state="M"/>
    <connection from="23209601#3" to="121068764" fromLane="2" toLane="0" via=":1356130728_4_0" dir="r" state="M"/>
    <connection from="23335805#0" to="23335805#1" fromLane="0" toLane="0" via=":765703076_0_0" dir="s" state="M"/>
    <connection from="23335805#1" to="23335805#2" fromLane="0" toLane="0" via=":48999923_0_0" dir="s" state="M"/>
    <connection from="23335805#2" to="23335805#3" fromLane="0" toLane="0" via=":1881838954_0_0" dir="s" state="M"/>
    <connection from="24038534#0" to="24038534#1" fromLane="0" toLane="0" via=":260700545_0_0" dir="s" state="M"/>
    <connection from="24038534#0" to="26384298" fromLane="0" toLane="0" via=":260700545_1_0" dir="r" state="="/>
    <connection from="24038534#0" to="-24038534#0" fromLane="0" toLane="0" via=":260700545_2_0" dir="T" state="="/>
    <connection from="24038534#1" to="30425847#2" fromLane="0" toLane="2" via=":271359580_3_0" dir="r" state="m"/>
    <connection from="24038534#1" to="-24038534#1" fromLane="0" toLane="0" via=":271359580_4_0" dir="T" state="m"/>
    <connection from="24396404" to="7745711#2" fromLane="0" toLane="1" via=":264778811_0_0" dir="l" state="m"/>
    <connection from="24396404" to="-24396404" fromLane="0" toLane="0" via=":264778811_1_0" dir="T" state="m"/>
    <connection from="25068137" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_8_0" dir="l" state="m"/>
    <connection from="25068137" to="38167738#0" fromLane="1" toLane="1" via=":269964106_9_0" dir="s" state="M"/>
    <connection from="25068137" to="7782975#3" fromLane="1" toLane="1" via=":269964106_10_0" dir="r" state="m"/>
    <connection from="25068137" to="-25068137" fromLane="1" toLane="1" via=":269964106_11_0" dir="T" state="m"/>
    <connection from="25068700" to="-25068700" fromLane="1" toLane="1" via=":445100348_0_0" dir="T" state="M"/>
    <connection from="25363135#0" to="25363135#1" fromLane="1" toLane="1" via=":276419026_4_0" dir="s" state="M"/>
    <connection from="25363135#0" to="-25363135#0" fromLane="1" toLane="1" via=":276419026_5_0" dir="T" state="="/>
    <connection from="25363135#1" to="25363135#2" fromLane="1" toLane="1" via=":1356130757_1_0" dir="s" state="M"/>
    <connection from="25363135#2" to="30425847#1" fromLane="1" toLane="1" via=":cluster_26153656_34673725_14_0" dir="l" state="m"/>
    <connection from="25363135#2" to="-8034799#6" fromLane="1" toLane="1" via=":cluster_26153656_34673725_15_0" dir="s" state="m"/>
    <connection from="25363135#2" to="23209601#3" fromLane="1" toLane="2" via=":cluster_26153656_34673725_16_0" dir="r" state="m"/>
    <connection from="25363135#2" to="-25363135#2" fromLane="1" toLane="1" via=":cluster_26153656_34673725_17_0" dir="T" state="m"/>
    <connection from="25485133#0" to="25485133#1" fromLane="0" toLane="0" via=":277697625_0_0" dir="s" state="M"/>
    <connection from="25485133#0" to="-25485133#0" fromLane="0" toLane="0" via=":277697625_1_0" dir="T" state="m"/>
    <connection from="25485133#1" to="25485133#2" fromLane="0" toLane="0" via=":277697630_2_0" dir="s" state="M"/>
    <connection from="25485133#1" to="-25485133#1" fromLane="0" toLane="0" via=":277697630_3_0" dir="T" state="m"/>
    <connection from="25485133#2" to="50005239#0" fromLane="0" toLane="0" via=":277697623_3_0" dir="l" state="M"/>
    <connection from="25485133#2" to="25485133#0" fromLane="0" toLane="0" via=":277697623_4_0" dir="s" state="="/>
    <connection from="25485133#2" to="-25485133#2" fromLane="0" toLane="0" via=":277697623_5_0" dir="T" state="="/>
    <connection from="26384237#0" to="-26384237#2" fromLane="0" toLane="0" via=":289047549_3_0" dir="l" state="M"/>
    <connection from="26384237#0" to="26384237#1" fromLane="0" toLane="0" via=":289047549_4_0" dir="s" state="="/>
    <connection from="26384237#0" to="-26384237#0" fromLane="0" toLane="0" via=":289047549_5_0" dir="T" state="="/>
    <connection from="26384237#1" to="26384237#2" fromLane="0" toLane="0" via=":806390749_0_0" dir="s" state="M"/>
    <connection from="26384237#2" to="26384237#1" fromLane="0" toLane="0" via=":289047549_0_0" dir="l" state="M"/>
    <connection from="26384237#2" to="-26384237#0" fromLane="0" toLane="0" via=":289047549_1_0" dir="r" state="="/>
    <connection from="26384237#2" to="-26384237#2" fromLane="0" toLane="0" via=":289047549_2_0" dir="T" state="="/>
    <connection from="26384275#0" to="26384275#1" fromLane="0" toLane="0" via=":1894312954_2_0" dir="s" state="M"/>
    <connection from="26384275#0" to="-26384275#0" fromLane="0" toLane="0" via=":1894312954_3_0" dir="T" state="m"/>
    <connection from="26384275#1" to="26384275#2" fromLane="0" toLane="0" via=":853135516_2_0" dir="s" state="M"/>
    <connection from="26384275#1" to="-26384275#1" fromLane="0" toLane="0" via=":853135516_3_0" dir="T" state="m"/>
    <connection from="26384275#2" to="-26384275#2" fromLane="0" toLane="0" via=":289047670_0_0" dir="T" state="M"/>
    <connection from="26384298" to="103268088#0" fromLane="0" toLane="0" via=":1192507866_0_0" dir="s" state="M"/>
    <connection from="26562389#0" to="37601918" fromLane="0" toLane="0" via=":440765481_3_0" dir="l" state="M"/>
    <connection from="26562389#0" to="26562389#1" fromLane="0" toLane="0" via=":440765481_4_0" dir="s" state="="/>
    <connection from="26562389#0" to="-26562389#0" fromLane="0" toLane="0" via=":440765481_5_0" dir="T" state="="/>
    <connection from="26562389#1" to="26562389#2" fromLane="0" toLane="0" via=":1424270251_0_0" dir="s" state="M"/>
    <connection from="26562389#1" to="-26562389#1" fromLane="0" toLane="0" via=":1424270251_1_0" dir="T" state="m"/>
    <connection from="26562389#2" to="26562391#0" fromLane="0" toLane="0" via=":291185195_3_0" dir="l" state="M"/>
    <connection from="26562389#2" to="26562389#3" fromLane="0" toLane="0" via=":291185195_4_0" dir="s" state="="/>
    <connection from="26562389#2" to="-26562389#2" fromLane="0" toLane="0" via=":291185195_5_0" dir="T" state="="/>
    <connection from="26562389#3" to="26562396" fromLane="0" toLane="0" via=":291185192_6_0" dir="l" state="M"/>
    <connection from="26562389#3" to="26562389#4" fromLane="0" toLane="0" via=":291185192_7_0" dir="s" state="="/>
    <connection from="26562389#3" to="-26562389#3" fromLane="0" toLane="0" via=":291185192_8_0" dir="T" state="="/>
    <connection from="26562389#4" to="26562389#5" fromLane="0" toLane="0" via=":291185409_6_0" dir="s" state="M"/>
    <connection from="26562389#4" to="26562404#0" fromLane="0" toLane="0" via=":291185409_7_0" dir="r" state="="/>
    <connection from="26562389#4" to="-26562389#4" fromLane="0" toLane="0" via=":291185409_8_0" dir="T" state="="/>
    <connection from="26562389#5" to="-38167738#4" fromLane="0" toLane="1" via=":291185143_4_0" dir="l" state="m"/>
    <connection from="26562389#5" to="38167738#5" fromLane="0" toLane="1" via=":291185143_5_0" dir="r" state="m"/>
    <connection from="26562389#5" to="-26562389#5" fromLane="0" toLane="0" via=":291185143_6_0" dir="T" state="m"/>
    <connection from="26562391#0" to="26562391#1" fromLane="0" toLane="0" via=":291185194_3_0" dir="s" state="M"/>
    <connection from="26562391#0" to="-26562396" fromLane="0" toLane="0" via=":291185194_4_0" dir="r" state="="/>
    <connection from="26562391#0" to="-26562391#0" fromLane="0" toLane="0" via=":291185194_5_0" dir="T" state="="/>
    <connection from="26562391#1" to="-26562391#1" fromLane="0" toLane="0" via=":291185148_0_0" dir="T" state="M"/>
    <connection from="26562396" to="-26562391#0" fromLane="0" toLane="0" via=":291185194_6_0" dir="l" state="M"/>
    <connection from="26562396" to="26562391#1" fromLane="0" toLane="0" via=":291185194_7_0" dir="r" state="="/>
    <connection from="26562396" to="-26562396" fromLane="0" toLane="0" via=":291185194_8_0" dir="T" state="="/>
    <connection from="26562404#0" to="26562404#1" fromLane="0" toLane="0" via=":442839527_6_0" dir="s" state="M"/>
    <connection from="26562404#0" to="-37752125#1" fromLane="0" toLane="0" via=":442839527_7_0" dir="r" state="="/>
    <connection from="26562404#0" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_8_0" dir="T" state="="/>
    <connection from="26562404#1" to="26562404#2" fromLane="0" toLane="0" via=":442839529_6_0" dir="s" state="M"/>
    <connection from="26562404#1" to="37752125#0" fromLane="0" toLane="0" via=":442839529_7_0" dir="r" state="="/>
    <connection from="26562404#1" to="-26562404#1" fromLane="0" toLane="0" via=":442839529_8_0" dir="T" state="="/>
    <connection from="26562404#2" to="-38167738#7" fromLane="0" toLane="1" via=":291185412_4_0" dir="l" state="m"/>
    <connection from="26562404#2" to="38167738#8" fromLane="0" toLane="1" via=":291185412_5_0" dir="r" state="m"/>
    <connection from="26562404#2" to="-26562404#2" fromLane="0" toLane="0" via=":291185412_6_0" dir="T" state="m"/>
    <connection from="26775981#0" to="26775984" fromLane="0" toLane="0" via=":293696006_6_0" dir="l" state="M"/>
    <connection from="26775981#0" to="26775981#1" fromLane="0" toLane="0" via=":293696006_7_0" dir="s" state="="/>
    <connection from="26775981#0" to="-26775981#0" fromLane="0" toLane="0" via=":293696006_8_0" dir="T" state="="/>
    <connection from="26775981#1" to="-36943301" fromLane="0" toLane="0" via=":429587899_6_0" dir="l" state="M"/>
    <connection from="26775981#1" to="26775981#2" fromLane="0" toLane="0" via=":429587899_7_0" dir="s" state="="/>
    <connection from="26775981#1" to="-26775981#1" fromLane="0" toLane="0" via=":429587899_8_0" dir="T" state="="/>
    <connection from="26775981#2" to="26776014#0" fromLane="0" toLane="0" via=":293696234_6_0" dir="l" state="M"/>
    <connection from="26775981#2" to="26775981#3" fromLane="0" toLane="0" via=":293696234_7_0" dir="s" state="="/>
    <connection from="26775981#2" to="-26775981#2" fromLane="0" toLane="0" via=":293696234_8_0" dir="T" state="="/>
    <connection from="26775981#3" to="-26775981#3" fromLane="0" toLane="0" via=":293695883_0_0" dir="T" state="M"/>
    <connection from="26775984" to="-26775984" fromLane="0" toLane="0" via=":293696007_0_0" dir="T" state="M"/>
    <connection from="26776014#0" to="36943296#0" fromLane="0" toLane="0" via=":293696352_0_0" dir="s" state="M"/>
    <connection from="26776014#0" to="26776014#1" fromLane="0" toLane="0" via=":293696352_1_0" dir="r" state="="/>
    <connection from="26776014#0" to="-26776014#0" fromLane="0" toLane="0" via=":293696352_2_0" dir="T" state="="/>
    <connection from="26776014#1" to="26776014#2" fromLane="0" toLane="0" via=":293696354_6_0" dir="l" state="M"/>
    <connection from="26776014#1" to="-31288488" fromLane="0" toLane="0" via=":293696354_7_0" dir="r" state="="/>
    <connection from="26776014#1" to="-26776014#1" fromLane="0" toLane="0" via=":293696354_8_0" dir="T" state="="/>
    <connection from="26776014#2" to="26776014#3" fromLane="0" toLane="0" via=":293696356_0_0" dir="r" state="M"/>
    <connection from="26776014#2" to="-26776014#2" fromLane="0" toLane="0" via=":293696356_1_0" dir="T" state="="/>
    <connection from="26776014#3" to="36943288#0" fromLane="0" toLane="0" via=":429587898_0_0" dir="l" state="M"/>
    <connection from="26776014#3" to="26776014#4" fromLane="0" toLane="0" via=":429587898_1_0" dir="s" state="="/>
    <connection from="26776014#3" to="-26776014#3" fromLane="0" toLane="0" via=":429587898_2_0" dir="T" state="="/>
    <connection from="26776014#4" to="7782975#1" fromLane="0" toLane="1" via=":293696357_0_0" dir="l" state="m"/>
    <connection from="26776014#4" to="-7782975#0" fromLane="0" toLane="1" via=":293696357_1_0" dir="r" state="m"/>
    <connection from="26776014#4" to="-26776014#4" fromLane="0" toLane="0" via=":293696357_2_0" dir="T" state="m"/>
    <connection from="26776026#0" to="26776026#1" fromLane="0" toLane="0" via=":293696558_6_0" dir="s" state="M"/>
    <connection from="26776026#0" to="26776032" fromLane="0" toLane="0" via=":293696558_7_0" dir="r" state="="/>
    <connection from="26776026#0" to="-26776026#0" fromLane="0" toLane="0" via=":293696558_8_0" dir="T" state="="/>
    <connection from="26776026#1" to="-26776026#1" fromLane="0" toLane="0" via=":293696556_0_0" dir="T" state="M"/>
    <connection from="26776032" to="-26776032" fromLane="0" toLane="0" via=":293696602_0_0" dir="T" state="M"/>
    <connection from="27059094" to="7745716#5" fromLane="0" toLane="1" via=":296893556_2_0" dir="r" state="m"/>
    <connection from="27059094" to="-27059094" fromLane="0" toLane="0" via=":296893556_3_0" dir="T" state="m"/>
    <connection from="27059110#0" to="27059110#1" fromLane="0" toLane="0" via=":467106195_2_0" dir="s" state="M"/>
    <connection from="27059110#0" to="-27059110#0" fromLane="0" toLane="0" via=":467106195_3_0" dir="T" state="m"/>
    <connection from="27059110#1" to="7745716#2" fromLane="0" toLane="1" via=":270703437_2_0" dir="l" state="m"/>
    <connection from="27059110#1" to="-27059110#1" fromLane="0" toLane="0" via=":270703437_3_0" dir="T" state="m"/>
    <connection from="29136063#0" to="29136063#1" fromLane="1" toLane="1" via=":1356130769_0_0" dir="s" state="M"/>
    <connection from="29136063#0" to="29136063#1" fromLane="2" toLane="2" via=":1356130769_0_1" dir="s" state="M"/>
    <connection from="29136063#0" to="-121068763" fromLane="2" toLane="0" via=":1356130769_2_0" dir="r" state="M"/>
    <connection from="29136063#1" to="29136063#2" fromLane="1" toLane="1" via=":26154200_0_0" dir="s" state="M"/>
    <connection from="29136063#1" to="29136063#2" fromLane="2" toLane="2" via=":26154200_0_1" dir="s" state="M"/>
    <connection from="29136063#1" to="7745711#0" fromLane="2" toLane="1" via=":26154200_2_0" dir="r" state="M"/>
    <connection from="29136063#2" to="29136063#3" fromLane="1" toLane="1" via=":43242035_0_0" dir="s" state="M"/>
    <connection from="29136063#2" to="29136063#3" fromLane="2" toLane="2" via=":43242035_0_1" dir="s" state="M"/>
    <connection from="29136063#2" to="-5724308#2" fromLane="2" toLane="1" via=":43242035_2_0" dir="r" state="m"/>
    <connection from="29136063#3" to="64797654#2" fromLane="1" toLane="0" via=":26193288_0_0" dir="l" state="m"/>
    <connection from="29136063#3" to="64797654#2" fromLane="2" toLane="1" via=":26193288_0_1" dir="l" state="m"/>
    <connection from="30425847#0" to="-25363135#2" fromLane="1" toLane="1" via=":cluster_26153656_34673725_0_0" dir="l" state="m"/>
    <connection from="30425847#0" to="30425847#1" fromLane="1" toLane="1" via=":cluster_26153656_34673725_1_0" dir="s" state="M"/>
    <connection from="30425847#0" to="30425847#1" fromLane="2" toLane="2" via=":cluster_26153656_34673725_1_1" dir="s" state="M"/>
    <connection from="30425847#0" to="-8034799#6" fromLane="2" toLane="1" via=":cluster_26153656_34673725_3_0" dir="r" state="m"/>
    <connection from="30425847#0" to="23209601#3" fromLane="2" toLane="2" via=":cluster_26153656_34673725_4_0" dir="T" state="m"/>
    <connection from="30425847#1" to="30425847#2" fromLane="1" toLane="1" via=":271359580_0_0" dir="s" state="M"/>
    <connection from="30425847#1" to="30425847#2" fromLane="2" toLane="2" via=":271359580_0_1" dir="s" state="M"/>
    <connection from="30425847#1" to="-24038534#1" fromLane="2" toLane="0" via=":271359580_2_0" dir="r" state="M"/>
    <connection from="30425847#2" to="30425847#3" fromLane="1" toLane="1" via=":560140373_0_0" dir="s" state="M"/>
    <connection from="30425847#2" to="30425847#3" fromLane="2" toLane="2" via=":560140373_0_1" dir="s" state="M"/>
    <connection from="30425847#2" to="44068783" fromLane="2" toLane="0" via=":560140373_2_0" dir="r" state="M"/>
    <connection from="30425847#3" to="30425847#4" fromLane="1" toLane="1" via=":21613360_0_0" dir="s" state="M"/>
    <connection from="30425847#3" to="30425847#4" fromLane="2" toLane="2" via=":21613360_0_1" dir="s" state="M"/>
    <connection from="30738461" to="38167741#5" fromLane="0" toLane="1" via=":cluster_339975567_43242046_4_0" dir="l" state="m"/>
    <connection from="30738461" to="-5724307" fromLane="0" toLane="1" via=":cluster_339975567_43242046_5_0" dir="s" state="m"/>
    <connection from="30738461" to="-38167741#3" fromLane="0" toLane="1" via=":cluster_339975567_43242046_6_0" dir="r" state="m"/>
    <connection from="30738461" to="-30738461" fromLane="0" toLane="0" via=":cluster_339975567_43242046_7_0" dir="T" state="m"/>
    <connection from="31288488" to="-26776014#1" fromLane="0" toLane="0" via=":293696354_0_0" dir="l" state="M"/>
    <connection from="31288488" to="26776014#2" fromLane="0" toLane="0" via=":293696354_1_0" dir="s" state="="/>
    <connection from="31288488" to="-31288488" fromLane="0" toLane="0" via=":293696354_2_0" dir="T" state="="/>
    <connection from="33049407#0" to="33049407#1" fromLane="1" toLane="1" via=":378917495_3_0" dir="s" state="m"/>
    <connection from="33049407#0" to="64797654#4" fromLane="1" toLane="0" via=":378917495_4_0" dir="s" state="m"/>
    <connection from="33049407#0" to="-33049407#0" fromLane="1" toLane="1" via=":378917495_5_0" dir="T" state="m"/>
    <connection from="33049407#1" to="33049407#2" fromLane="1" toLane="1" via=":59824154_3_0" dir="s" state="m"/>
    <connection from="33049407#1" to="64797654#5" fromLane="1" toLane="0" via=":59824154_4_0" dir="s" state="m"/>
    <connection from="33049407#1" to="-33049407#1" fromLane="1" toLane="1" via=":59824154_5_0" dir="T" state="m"/>
    <connection from="33049407#2" to="33049407#3" fromLane="1" toLane="1" via=":1771199559_8_0" dir="s" state="m"/>
    <connection from="33049407#2" to="64797654#6" fromLane="1" toLane="0" via=":1771199559_9_0" dir="s" state="m"/>
    <connection from="33049407#2" to="165574143" fromLane="1" toLane="1" via=":1771199559_10_0" dir="r" state="m"/>
    <connection from="33049407#2" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_11_0" dir="T" state="m"/>
    <connection from="33049407#3" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_8_0" dir="l" state="m"/>
    <connection from="33049407#3" to="33049407#4" fromLane="1" toLane="1" via=":269964113_9_0" dir="s" state="m"/>
    <connection from="33049407#3" to="64797654#7" fromLane="1" toLane="0" via=":269964113_10_0" dir="s" state="m"/>
    <connection from="33049407#3" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_11_0" dir="T" state="m"/>
    <connection from="33049407#4" to="33049407#5" fromLane="1" toLane="1" via=":480440288_3_0" dir="s" state="m"/>
    <connection from="33049407#4" to="64797654#8" fromLane="1" toLane="0" via=":480440288_4_0" dir="s" state="m"/>
    <connection from="33049407#4" to="-33049407#4" fromLane="1" toLane="1" via=":480440288_5_0" dir="T" state="m"/>
    <connection from="33049407#5" to="33049407#6" fromLane="1" toLane="1" via=":59824195_3_0" dir="s" state="m"/>
    <connection from="33049407#5" to="64797654#9" fromLane="1" toLane="0" via=":59824195_4_0" dir="s" state="m"/>
    <connection from="33049407#5" to="-33049407#5" fromLane="1" toLane="1" via=":59824195_5_0" dir="T" state="m"/>
    <connection from="33049407#6" to="33049407#7" fromLane="1" toLane="1" via=":266777507_3_0" dir="s" state="m"/>
    <connection from="33049407#6" to="64797654#10" fromLane="1" toLane="0" via=":266777507_4_0" dir="s" state="m"/>
    <connection from="33049407#6" to="-33049407#6" fromLane="1" toLane="1" via=":266777507_5_0" dir="T" state="m"/>
    <connection from="33049407#7" to="64797654#11" fromLane="1" toLane="0" via=":36745051_0_0" dir="s" state="m"/>
    <connection from="33049407#7" to="-33049407#7" fromLane="1" toLane="1" via=":36745051_1_0" dir="T" state="m"/>
    <connection from="33049438#0" to="33049438#1" fromLane="1" toLane="1" via=":43242043_0_0" dir="s" state="M"/>
    <connection from="33049438#0" to="33049438#1" fromLane="2" toLane="2" via=":43242043_0_1" dir="s" state="M"/>
    <connection from="33049438#0" to="5724307" fromLane="2" toLane="1" via=":43242043_2_0" dir="r" state="m"/>
    <connection from="33049438#1" to="166445406" fromLane="1" toLane="1" via=":28142772_0_0" dir="s" state="M"/>
    <connection from="33049438#1" to="166445406" fromLane="2" toLane="2" via=":28142772_0_1" dir="s" state="M"/>
    <connection from="33049438#1" to="5237595" fromLane="2" toLane="1" via=":28142772_2_0" dir="r" state="m"/>
    <connection from="33070760#0" to="5088373#0" fromLane="1" toLane="1" via=":34677711_6_0" dir="l" state="m"/>
    <connection from="33070760#0" to="33070760#1" fromLane="1" toLane="1" via=":34677711_7_0" dir="s" state="M"/>
    <connection from="33070760#0" to="-33070760#0" fromLane="1" toLane="1" via=":34677711_8_0" dir="T" state="m"/>
    <connection from="33070760#1" to="33070760#2" fromLane="1" toLane="1" via=":43242031_6_0" dir="s" state="M"/>
    <connection from="33070760#1" to="5724308#0" fromLane="1" toLane="1" via=":43242031_7_0" dir="r" state="="/>
    <connection from="33070760#1" to="-33070760#1" fromLane="1" toLane="1" via=":43242031_8_0" dir="T" state="="/>
    <connection from="33070760#2" to="33070760#3" fromLane="1" toLane="1" via=":264778809_5_0" dir="s" state="M"/>
    <connection from="33070760#2" to="24396404" fromLane="1" toLane="0" via=":264778809_6_0" dir="r" state="m"/>
    <connection from="33070760#3" to="7745716#0" fromLane="1" toLane="1" via=":35651461_3_0" dir="l" state="="/>
    <connection from="33070760#3" to="25363135#0" fromLane="1" toLane="1" via=":35651461_4_0" dir="s" state="M"/>
    <connection from="33070760#3" to="-33070760#3" fromLane="1" toLane="1" via=":35651461_5_0" dir="T" state="="/>
    <connection from="36943288#0" to="36943288#1" fromLane="0" toLane="0" via=":667901703_0_0" dir="s" state="M"/>
    <connection from="36943288#0" to="-36943288#0" fromLane="0" toLane="0" via=":667901703_1_0" dir="T" state="m"/>
    <connection from="36943288#1" to="36943292#1" fromLane="0" toLane="0" via=":429587900_3_0" dir="l" state="M"/>
    <connection from="36943288#1" to="-36943292#0" fromLane="0" toLane="0" via=":429587900_4_0" dir="r" state="="/>
    <connection from="36943288#1" to="-36943288#1" fromLane="0" toLane="0" via=":429587900_5_0" dir="T" state="="/>
    <connection from="36943292#0" to="-36943288#1" fromLane="0" toLane="0" via=":429587900_6_0" dir="l" state="M"/>
    <connection from="36943292#0" to="36943292#1" fromLane="0" toLane="0" via=":429587900_7_0" dir="s" state="="/>
    <connection from="36943292#0" to="-36943292#0" fromLane="0" toLane="0" via=":429587900_8_0" dir="T" state="="/>
    <connection from="36943292#1" to="-36943292#1" fromLane="0" toLane="0" via=":429587908_0_0" dir="T" state="M"/>
    <connection from="36943296#0" to="36943296#1" fromLane="0" toLane="0" via=":667901708_0_0" dir="s" state="M"/>
    <connection from="36943296#0" to="-36943296#0" fromLane="0" toLane="0" via=":667901708_1_0" dir="T" state="m"/>
    <connection from="36943296#1" to="-36943296#1" fromLane="0" toLane="0" via=":429587921_0_0" dir="T" state="M"/>
    <connection from="36943301" to="26775981#2" fromLane="0" toLane="0" via=":429587899_3_0" dir="l" state="M"/>
    <connection from="36943301" to="-26775981#1" fromLane="0" toLane="0" via=":429587899_4_0" dir="r" state="="/>
    <connection from="36943301" to="-36943301" fromLane="0" toLane="0" via=":429587899_5_0" dir="T" state="="/>
    <connection from="37601918" to="-37601918" fromLane="0" toLane="0" via=":440765482_0_0" dir="T" state="M"/>
    <connection from="37752125#0" to="37752125#1" fromLane="0" toLane="0" via=":442839558_0_0" dir="s" state="M"/>
    <connection from="37752125#0" to="-37752125#0" fromLane="0" toLane="0" via=":442839558_1_0" dir="T" state="m"/>
    <connection from="37752125#1" to="-26562404#0" fromLane="0" toLane="0" via=":442839527_0_0" dir="l" state="M"/>
    <connection from="37752125#1" to="26562404#1" fromLane="0" toLane="0" via=":442839527_1_0" dir="r" state="="/>
    <connection from="37752125#1" to="-37752125#1" fromLane="0" toLane="0" via=":442839527_2_0" dir="T" state="="/>
    <connection from="38167738#0" to="38167738#1" fromLane="1" toLane="1" via=":1424270250_1_0" dir="s" state="M"/>
    <connection from="38167738#1" to="38167738#2" fromLane="1" toLane="1" via=":436828502_1_0" dir="s" state="M"/>
    <connection from="38167738#2" to="26776026#0" fromLane="1" toLane="0" via=":293696530_5_0" dir="l" state="m"/>
    <connection from="38167738#2" to="38167738#3" fromLane="1" toLane="1" via=":293696530_6_0" dir="s" state="M"/>
    <connection from="38167738#3" to="38167738#4" fromLane="1" toLane="1" via=":440696682_1_0" dir="s" state="M"/>
    <connection from="38167738#4" to="38167738#5" fromLane="1" toLane="1" via=":291185143_2_0" dir="s" state="M"/>
    <connection from="38167738#4" to="-26562389#5" fromLane="1" toLane="0" via=":291185143_3_0" dir="r" state="m"/>
    <connection from="38167738#5" to="26775981#0" fromLane="1" toLane="0" via=":293695864_5_0" dir="l" state="m"/>
    <connection from="38167738#5" to="38167738#6" fromLane="1" toLane="1" via=":293695864_6_0" dir="s" state="M"/>
    <connection from="38167738#6" to="129014453" fromLane="1" toLane="0" via=":1424274807_5_0" dir="l" state="m"/>
    <connection from="38167738#6" to="38167738#7" fromLane="1" toLane="1" via=":1424274807_6_0" dir="s" state="M"/>
    <connection from="38167738#7" to="38167738#8" fromLane="1" toLane="1" via=":291185412_2_0" dir="s" state="M"/>
    <connection from="38167738#7" to="-26562404#2" fromLane="1" toLane="0" via=":291185412_3_0" dir="r" state="m"/>
    <connection from="38167738#8" to="23207363#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_9_0" dir="l" state="m"/>
    <connection from="38167738#8" to="38167741#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_10_0" dir="s" state="m"/>
    <connection from="38167738#8" to="61734682#2" fromLane="1" toLane="2" via=":cluster_269964112_269964114_11_0" dir="r" state="m"/>
    <connection from="38167738#8" to="-38167738#8" fromLane="1" toLane="1" via=":cluster_269964112_269964114_12_0" dir="T" state="m"/>
    <connection from="38167741#1" to="38167741#2" fromLane="1" toLane="1" via=":36854115_2_0" dir="s" state="M"/>
    <connection from="38167741#1" to="5237597" fromLane="1" toLane="0" via=":36854115_3_0" dir="r" state="m"/>
    <connection from="38167741#2" to="38167741#3" fromLane="1" toLane="1" via=":36854116_3_0" dir="s" state="M"/>
    <connection from="38167741#2" to="-5237595" fromLane="1" toLane="1" via=":36854116_4_0" dir="r" state="="/>
    <connection from="38167741#2" to="-38167741#2" fromLane="1" toLane="1" via=":36854116_5_0" dir="T" state="="/>
    <connection from="38167741#3" to="-30738461" fromLane="1" toLane="0" via=":cluster_339975567_43242046_8_0" dir="l" state="m"/>
    <connection from="38167741#3" to="38167741#5" fromLane="1" toLane="1" via=":cluster_339975567_43242046_9_0" dir="s" state="M"/>
    <connection from="38167741#3" to="-5724307" fromLane="1" toLane="1" via=":cluster_339975567_43242046_10_0" dir="r" state="m"/>
    <connection from="38167741#3" to="-38167741#3" fromLane="1" toLane="1" via=":cluster_339975567_43242046_11_0" dir="T" state="m"/>
    <connection from="38167741#5" to="33049407#4" fromLane="1" toLane="1" via=":269964113_4_0" dir="l" state="m"/>
    <connection from="38167741#5" to="64797654#7" fromLane="1" toLane="0" via=":269964113_5_0" dir="l" state="m"/>
    <connection from="38167741#5" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_6_0" dir="r" state="m"/>
    <connection from="38167741#5" to="-38167741#5" fromLane="1" toLane="1" via=":269964113_7_0" dir="T" state="m"/>
    <connection from="4304448#1" to="8034799#0" fromLane="1" toLane="1" via=":34677652_0_0" dir="l" state="="/>
    <connection from="4304448#1" to="206498911#0" fromLane="1" toLane="1" via=":34677652_1_0" dir="s" state="="/>
    <connection from="4304448#1" to="-4304448#1" fromLane="1" toLane="1" via=":34677652_2_0" dir="T" state="="/>
    <connection from="4314834#0" to="4314834#1" fromLane="1" toLane="1" via=":cluster_26153648_34043448_4_0" dir="s" state="M"/>
    <connection from="4314834#0" to="4314834#1" fromLane="2" toLane="2" via=":cluster_26153648_34043448_4_1" dir="s" state="M"/>
    <connection from="4314834#0" to="4304448#1" fromLane="2" toLane="1" via=":cluster_26153648_34043448_6_0" dir="r" state="m"/>
    <connection from="4314834#0" to="206498903" fromLane="2" toLane="2" via=":cluster_26153648_34043448_7_0" dir="T" state="m"/>
    <connection from="4314834#1" to="4314834#2" fromLane="1" toLane="1" via=":296924344_0_0" dir="s" state="M"/>
    <connection from="4314834#1" to="4314834#2" fromLane="2" toLane="2" via=":296924344_0_1" dir="s" state="M"/>
    <connection from="4314834#2" to="4314834#3" fromLane="1" toLane="1" via=":467011004_0_0" dir="s" state="M"/>
    <connection from="4314834#2" to="4314834#3" fromLane="2" toLane="2" via=":467011004_0_1" dir="s" state="M"/>
    <connection from="4314834#3" to="23207363#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_10_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="10" dir="l" state="O"/>
    <connection from="4314834#3" to="29136063#0" fromLane="1" toLane="1" via=":cluster_104171179_28142770_28298581_28298587_11_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="11" dir="s" state="O"/>
    <connection from="4314834#3" to="29136063#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_11_1" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="12" dir="s" state="O"/>
    <connection from="4314834#3" to="30425847#0" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_13_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="13" dir="r" state="o"/>
    <connection from="4314834#3" to="23204862" fromLane="2" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_14_0" tl="cluster_104171179_28142770_28298581_28298587" linkIndex="14" dir="T" state="o"/>
    <connection from="44068783" to="-44068783" fromLane="0" toLane="0" via=":560140375_0_0" dir="T" state="M"/>
    <connection from="44419041" to="-44419041" fromLane="0" toLane="0" via=":564631547_0_0" dir="T" state="M"/>
    <connection from="50005239#0" to="50005239#1" fromLane="0" toLane="0" via=":622336960_0_0" dir="s" state="M"/>
    <connection from="50005239#0" to="-50005239#0" fromLane="0" toLane="0" via=":622336960_1_0" dir="T" state="m"/>
    <connection from="50005239#1" to="50005239#2" fromLane="0" toLane="0" via=":622336968_0_0" dir="s" state="M"/>
    <connection from="50005239#1" to="-50005239#1" fromLane="0" toLane="0" via=":622336968_1_0" dir="T" state="m"/>
    <connection from="50005239#2" to="-5088373#1" fromLane="0" toLane="1" via=":277697633_2_0" dir="l" state="m"/>
    <connection from="50005239#2" to="5088373#2" fromLane="0" toLane="1" via=":277697633_3_0" dir="r" state="m"/>
    <connection from="50005239#2" to="-50005239#2" fromLane="0" toLane="0" via=":277697633_4_0" dir="T" state="m"/>
    <connection from="5088373#0" to="8013387" fromLane="1" toLane="1" via=":34677731_3_0" dir="l" state="m"/>
    <connection from="5088373#0" to="5088373#1" fromLane="1" toLane="1" via=":34677731_4_0" dir="s" state="M"/>
    <connection from="5088373#0" to="-5088373#0" fromLane="1" toLane="1" via=":34677731_5_0" dir="T" state="m"/>
    <connection from="5088373#1" to="5088373#2" fromLane="1" toLane="1" via=":277697633_0_0" dir="s" state="M"/>
    <connection from="5088373#1" to="-50005239#2" fromLane="1" toLane="0" via=":277697633_1_0" dir="r" state="m"/>
    <connection from="5088373#2" to="5088373#3" fromLane="1" toLane="1" via=":622336999_0_0" dir="s" state="M"/>
    <connection from="5088373#3" to="5088373#4" fromLane="1" toLane="1" via=":622336990_0_0" dir="s" state="M"/>
    <connection from="5088373#4" to="-5088373#4" fromLane="1" toLane="1" via=":35510535_0_0" dir="T" state="M"/>
    <connection from="5229164#0" to="-165574143" fromLane="1" toLane="1" via=":34814866_12_0" dir="l" state="="/>
    <connection from="5229164#0" to="5229164#1" fromLane="1" toLane="1" via=":34814866_13_0" dir="s" state="="/>
    <connection from="5229164#0" to="159243113" fromLane="1" toLane="1" via=":34814866_14_0" dir="r" state="="/>
    <connection from="5229164#0" to="-5229164#0" fromLane="1" toLane="1" via=":34814866_15_0" dir="T" state="="/>
    <connection from="5229164#1" to="-5229164#1" fromLane="1" toLane="1" via=":27557122_0_0" dir="T" state="M"/>
    <connection from="5237595" to="-38167741#2" fromLane="1" toLane="1" via=":36854116_6_0" dir="l" state="="/>
    <connection from="5237595" to="38167741#3" fromLane="1" toLane="1" via=":36854116_7_0" dir="r" state="="/>
    <connection from="5237595" to="-5237595" fromLane="1" toLane="1" via=":36854116_8_0" dir="T" state="="/>
    <connection from="5237597" to="-5237597" fromLane="0" toLane="0" via=":36854120_0_0" dir="T" state="M"/>
    <connection from="5724307" to="-38167741#3" fromLane="1" toLane="1" via=":cluster_339975567_43242046_12_0" dir="l" state="m"/>
    <connection from="5724307" to="-30738461" fromLane="1" toLane="0" via=":cluster_339975567_43242046_13_0" dir="s" state="m"/>
    <connection from="5724307" to="38167741#5" fromLane="1" toLane="1" via=":cluster_339975567_43242046_14_0" dir="r" state="m"/>
    <connection from="5724307" to="-5724307" fromLane="1" toLane="1" via=":cluster_339975567_43242046_15_0" dir="T" state="m"/>
    <connection from="5724308#0" to="5724308#1" fromLane="1" toLane="1" via=":278878848_1_0" dir="s" state="M"/>
    <connection from="5724308#1" to="9363503#0" fromLane="1" toLane="1" via=":70936994_3_0" dir="l" state="="/>
    <connection from="5724308#1" to="5724308#2" fromLane="1" toLane="1" via=":70936994_4_0" dir="s" state="M"/>
    <connection from="5724308#1" to="-5724308#1" fromLane="1" toLane="1" via=":70936994_5_0" dir="T" state="="/>
    <connection from="5724308#2" to="29136063#3" fromLane="1" toLane="2" via=":43242035_3_0" dir="r" state="m"/>
    <connection from="5724308#2" to="-5724308#2" fromLane="1" toLane="1" via=":43242035_4_0" dir="T" state="m"/>
    <connection from="61734682#0" to="61734682#1" fromLane="1" toLane="1" via=":26153672_0_0" dir="s" state="M"/>
    <connection from="61734682#0" to="61734682#1" fromLane="2" toLane="2" via=":26153672_0_1" dir="s" state="M"/>
    <connection from="61734682#1" to="38167741#1" fromLane="1" toLane="1" via=":cluster_269964112_269964114_4_0" dir="l" state="m"/>
    <connection from="61734682#1" to="61734682#2" fromLane="1" toLane="1" via=":cluster_269964112_269964114_5_0" dir="s" state="M"/>
    <connection from="61734682#1" to="61734682#2" fromLane="2" toLane="2" via=":cluster_269964112_269964114_5_1" dir="s" state="M"/>
    <connection from="61734682#1" to="-38167738#8" fromLane="2" toLane="1" via=":cluster_269964112_269964114_7_0" dir="r" state="m"/>
    <connection from="61734682#1" to="23207363#1" fromLane="2" toLane="2" via=":cluster_269964112_269964114_8_0" dir="T" state="m"/>
    <connection from="61734682#2" to="61734682#3" fromLane="1" toLane="1" via=":440696683_0_0" dir="s" state="M"/>
    <connection from="61734682#2" to="61734682#3" fromLane="2" toLane="2" via=":440696683_0_1" dir="s" state="M"/>
    <connection from="61734682#3" to="166445407" fromLane="1" toLane="1" via=":1778997188_0_0" dir="s" state="M"/>
    <connection from="61734682#3" to="166445407" fromLane="2" toLane="2" via=":1778997188_0_1" dir="s" state="M"/>
    <connection from="64797654#0" to="64797654#1" fromLane="0" toLane="0" via=":1713349266_0_0" dir="s" state="M"/>
    <connection from="64797654#0" to="64797654#1" fromLane="1" toLane="1" via=":1713349266_0_1" dir="s" state="M"/>
    <connection from="64797654#1" to="64797654#2" fromLane="0" toLane="0" via=":26193288_2_0" dir="s" state="M"/>
    <connection from="64797654#1" to="64797654#2" fromLane="1" toLane="1" via=":26193288_2_1" dir="s" state="M"/>
    <connection from="64797654#10" to="64797654#11" fromLane="0" toLane="0" keepClear="0" via=":36745051_2_0" dir="s" state="M"/>
    <connection from="64797654#10" to="64797654#11" fromLane="1" toLane="1" keepClear="0" via=":36745051_2_1" dir="s" state="M"/>
    <connection from="64797654#10" to="-33049407#7" fromLane="1" toLane="1" keepClear="0" via=":36745051_4_0" dir="T" state="M"/>
    <connection from="64797654#2" to="33049438#0" fromLane="0" toLane="1" via=":27557127_3_0" dir="l" state="m"/>
    <connection from="64797654#2" to="33049407#0" fromLane="0" toLane="1" via=":27557127_4_0" dir="s" state="M"/>
    <connection from="64797654#2" to="64797654#3" fromLane="1" toLane="0" via=":27557127_5_0" dir="s" state="M"/>
    <connection from="64797654#3" to="33049407#1" fromLane="0" toLane="1" via=":378917495_6_0" dir="s" state="M"/>
    <connection from="64797654#3" to="64797654#4" fromLane="1" toLane="1" via=":378917495_7_0" dir="s" state="M"/>
    <connection from="64797654#3" to="-33049407#0" fromLane="1" toLane="1" via=":378917495_8_0" dir="T" state="m"/>
    <connection from="64797654#4" to="33049407#2" fromLane="0" toLane="1" via=":59824154_6_0" dir="s" state="M"/>
    <connection from="64797654#4" to="64797654#5" fromLane="1" toLane="1" via=":59824154_7_0" dir="s" state="M"/>
    <connection from="64797654#4" to="-33049407#1" fromLane="1" toLane="1" via=":59824154_8_0" dir="T" state="m"/>
    <connection from="64797654#5" to="33049407#3" fromLane="0" toLane="1" via=":1771199559_12_0" dir="s" state="M"/>
    <connection from="64797654#5" to="64797654#6" fromLane="0" toLane="0" via=":1771199559_13_0" dir="s" state="M"/>
    <connection from="64797654#5" to="64797654#6" fromLane="1" toLane="1" via=":1771199559_13_1" dir="s" state="M"/>
    <connection from="64797654#5" to="165574143" fromLane="1" toLane="1" via=":1771199559_15_0" dir="r" state="m"/>
    <connection from="64797654#5" to="-33049407#2" fromLane="1" toLane="1" via=":1771199559_16_0" dir="T" state="m"/>
    <connection from="64797654#6" to="-38167741#5" fromLane="0" toLane="1" via=":269964113_12_0" dir="l" state="m"/>
    <connection from="64797654#6" to="33049407#4" fromLane="0" toLane="1" via=":269964113_13_0" dir="s" state="M"/>
    <connection from="64797654#6" to="64797654#7" fromLane="1" toLane="1" via=":269964113_14_0" dir="s" state="M"/>
    <connection from="64797654#6" to="-33049407#3" fromLane="1" toLane="1" via=":269964113_15_0" dir="T" state="m"/>
    <connection from="64797654#7" to="33049407#5" fromLane="0" toLane="1" via=":480440288_6_0" dir="s" state="M"/>
    <connection from="64797654#7" to="64797654#8" fromLane="1" toLane="1" via=":480440288_7_0" dir="s" state="M"/>
    <connection from="64797654#7" to="-33049407#4" fromLane="1" toLane="1" via=":480440288_8_0" dir="T" state="m"/>
    <connection from="64797654#8" to="33049407#6" fromLane="0" toLane="1" via=":59824195_6_0" dir="s" state="M"/>
    <connection from="64797654#8" to="64797654#9" fromLane="1" toLane="1" via=":59824195_7_0" dir="s" state="M"/>
    <connection from="64797654#8" to="-33049407#5" fromLane="1" toLane="1" via=":59824195_8_0" dir="T" state="m"/>
    <connection from="64797654#9" to="33049407#7" fromLane="0" toLane="1" via=":266777507_6_0" dir="s" state="M"/>
    <connection from="64797654#9" to="64797654#10" fromLane="1" toLane="1" via=":266777507_7_0" dir="s" state="M"/>
    <connection from="64797654#9" to="-33049407#6" fromLane="1" toLane="1" via=":266777507_8_0" dir="T" state="m"/>
    <connection from="7745711#0" to="7745711#1" fromLane="1" toLane="1" via=":62004677_1_0" dir="s" state="="/>
    <connection from="7745711#1" to="-24396404" fromLane="1" toLane="0" via=":264778811_2_0" dir="l" state="m"/>
    <connection from="7745711#1" to="7745711#2" fromLane="1" toLane="1" via=":264778811_3_0" dir="s" state="M"/>
    <connection from="7745711#2" to="-25363135#0" fromLane="1" toLane="1" via=":276419026_0_0" dir="l" state="="/>
    <connection from="7745711#2" to="25363135#1" fromLane="1" toLane="1" via=":276419026_1_0" dir="r" state="="/>
    <connection from="7745716#0" to="7745716#1" fromLane="1" toLane="1" via=":634580664_0_0" dir="s" state="M"/>
    <connection from="7745716#0" to="27059094" fromLane="1" toLane="0" via=":634580664_1_0" dir="r" state="M"/>
    <connection from="7745716#1" to="-27059110#1" fromLane="1" toLane="0" via=":270703437_0_0" dir="l" state="m"/>
    <connection from="7745716#1" to="7745716#2" fromLane="1" toLane="1" via=":270703437_1_0" dir="s" state="M"/>
    <connection from="7745716#2" to="27059110#0" fromLane="1" toLane="0" via=":270703391_0_0" dir="l" state="m"/>
    <connection from="7745716#2" to="7745716#3" fromLane="1" toLane="1" via=":270703391_1_0" dir="s" state="M"/>
    <connection from="7745716#3" to="7745716#4" fromLane="1" toLane="1" via=":634580663_0_0" dir="s" state="M"/>
    <connection from="7745716#4" to="7745716#5" fromLane="1" toLane="1" via=":296893556_0_0" dir="s" state="M"/>
    <connection from="7745716#4" to="-27059094" fromLane="1" toLane="0" via=":296893556_1_0" dir="r" state="M"/>
    <connection from="7745716#5" to="7745716#6" fromLane="1" toLane="1" via=":289047648_0_0" dir="s" state="M"/>
    <connection from="7745716#5" to="26384275#0" fromLane="1" toLane="0" via=":289047648_1_0" dir="r" state="M"/>
    <connection from="7782975#0" to="-26776014#4" fromLane="1" toLane="0" via=":293696357_3_0" dir="l" state="m"/>
    <connection from="7782975#0" to="7782975#1" fromLane="1" toLane="1" via=":293696357_4_0" dir="s" state="M"/>
    <connection from="7782975#1" to="7782975#2" fromLane="1" toLane="1" via=":667901709_0_0" dir="s" state="M"/>
    <connection from="7782975#2" to="38167738#0" fromLane="1" toLane="1" via=":269964106_4_0" dir="l" state="m"/>
    <connection from="7782975#2" to="7782975#3" fromLane="1" toLane="1" via=":269964106_5_0" dir="s" state="m"/>
    <connection from="7782975#2" to="-25068137" fromLane="1" toLane="1" via=":269964106_6_0" dir="r" state="m"/>
    <connection from="7782975#2" to="-7782975#2" fromLane="1" toLane="1" via=":269964106_7_0" dir="T" state="m"/>
    <connection from="7782975#3" to="26562389#0" fromLane="1" toLane="0" via=":26189950_0_0" dir="l" state="m"/>
    <connection from="7782975#3" to="7782975#4" fromLane="1" toLane="1" via=":26189950_1_0" dir="s" state="M"/>
    <connection from="7782975#4" to="108892340#0" fromLane="1" toLane="1" via=":53251264_0_0" dir="l" state="M"/>
    <connection from="8013387" to="-8013387" fromLane="1" toLane="1" via=":34677738_0_0" dir="T" state="M"/>
    <connection from="8034799#0" to="134220302" fromLane="1" toLane="0" via=":1476473564_3_0" dir="l" state="m"/>
    <connection from="8034799#0" to="8034799#1" fromLane="1" toLane="1" via=":1476473564_4_0" dir="s" state="M"/>
    <connection from="8034799#1" to="134220300" fromLane="1" toLane="0" via=":1476473559_3_0" dir="l" state="m"/>
    <connection from="8034799#1" to="8034799#2" fromLane="1" toLane="1" via=":1476473559_4_0" dir="s" state="M"/>
    <connection from="8034799#2" to="8034799#3" fromLane="1" toLane="1" via=":1835408176_0_0" dir="s" state="M"/>
    <connection from="8034799#3" to="8034799#4" fromLane="1" toLane="1" via=":34677659_0_0" dir="s" state="M"/>
    <connection from="8034799#3" to="24038534#0" fromLane="1" toLane="0" via=":34677659_1_0" dir="r" state="m"/>
    <connection from="8034799#4" to="122351619" fromLane="1" toLane="0" via=":1367507447_3_0" dir="l" state="m"/>
    <connection from="8034799#4" to="8034799#5" fromLane="1" toLane="1" via=":1367507447_4_0" dir="s" state="M"/>
    <connection from="8034799#5" to="8034799#6" fromLane="1" toLane="1" via=":467011002_0_0" dir="s" state="M"/>
    <connection from="8034799#6" to="23209601#3" fromLane="1" toLane="1" via=":cluster_26153656_34673725_5_0" dir="l" state="m"/>
    <connection from="8034799#6" to="-25363135#2" fromLane="1" toLane="1" via=":cluster_26153656_34673725_6_0" dir="s" state="m"/>
    <connection from="8034799#6" to="30425847#1" fromLane="1" toLane="2" via=":cluster_26153656_34673725_7_0" dir="r" state="m"/>
    <connection from="8034799#6" to="-8034799#6" fromLane="1" toLane="1" via=":cluster_26153656_34673725_8_0" dir="T" state="m"/>
    <connection from="9363503#0" to="9363503#1" fromLane="1" toLane="1" via=":1356130740_0_0" dir="s" state="M"/>
    <connection from="9363503#1" to="7745711#1" fromLane="1" toLane="1" via=":62004677_0_0" dir="l" state="M"/>

    <connection from=":1192507866_0" to="103268088#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1192507866_1" to="-26384298" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130728_0" to="166445412" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":1356130728_1" to="121068764" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356130728_2" to="166445412" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130728_2" to="166445412" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1356130728_4" to="121068764" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130740_0" to="9363503#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130749_0" to="-121068764" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356130757_0" to="-25363135#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130757_1" to="25363135#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130767_0" to="121068763" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356130769_0" to="29136063#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356130769_0" to="29136063#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1356130769_2" to="-121068763" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356130769_3" to="29136063#1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":1356130769_4" to="-121068763" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135510_0" to="-121069898#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135514_0" to="206498911#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356135514_1" to="-206498911#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1356135515_0" to="121069898#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356135515_1" to="103268088#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135515_2" to="-103268088#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135515_3" to="-103268088#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135515_4" to="121069898#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356135515_5" to="103268088#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135515_6" to="103268088#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":1356135515_7" to="-103268088#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":1356135515_8" to="121069898#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135516_0" to="121069898#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135516_1" to="-121069898#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1356135516_2" to="-121069898#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135516_3" to="121069898#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1367507446_0" to="-122351619" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1367507447_0" to="8034799#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1367507447_1" to="-8034799#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1367507447_2" to="122351619" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1367507447_3" to="122351619" fromLane="0" toLane="0" via=":1367507447_7_0" dir="l" state="m"/>
    <connection from=":1367507447_7" to="122351619" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1367507447_4" to="8034799#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1367507447_5" to="-8034799#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1367507447_6" to="122351619" fromLane="0" toLane="0" via=":1367507447_8_0" dir="r" state="m"/>
    <connection from=":1367507447_8" to="122351619" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":1424270250_0" to="-38167738#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424270250_1" to="38167738#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424270251_0" to="26562389#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270251_1" to="-26562389#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1424270251_2" to="-26562389#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270251_3" to="26562389#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1424274807_0" to="-38167738#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424274807_1" to="129014453" fromLane="0" toLane="0" via=":1424274807_7_0" dir="r" state="m"/>
    <connection from=":1424274807_7" to="129014453" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":1424274807_2" to="38167738#7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1424274807_3" to="-38167738#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1424274807_4" to="129014453" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1424274807_5" to="129014453" fromLane="0" toLane="0" via=":1424274807_8_0" dir="l" state="m"/>
    <connection from=":1424274807_8" to="129014453" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1424274807_6" to="38167738#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1424274808_0" to="-129014453" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1476473555_0" to="-134220302" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1476473559_0" to="8034799#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1476473559_1" to="-8034799#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1476473559_2" to="134220300" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1476473559_3" to="134220300" fromLane="0" toLane="0" via=":1476473559_7_0" dir="l" state="m"/>
    <connection from=":1476473559_7" to="134220300" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1476473559_4" to="8034799#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473559_5" to="-8034799#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473559_6" to="134220300" fromLane="0" toLane="0" via=":1476473559_8_0" dir="r" state="m"/>
    <connection from=":1476473559_8" to="134220300" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":1476473561_0" to="-134220300" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1476473564_0" to="8034799#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1476473564_1" to="-8034799#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1476473564_2" to="134220302" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1476473564_3" to="134220302" fromLane="0" toLane="0" via=":1476473564_7_0" dir="l" state="m"/>
    <connection from=":1476473564_7" to="134220302" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":1476473564_4" to="8034799#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473564_5" to="-8034799#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1476473564_6" to="134220302" fromLane="0" toLane="0" via=":1476473564_8_0" dir="r" state="m"/>
    <connection from=":1476473564_8" to="134220302" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":1497216949_0" to="-136492644" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1497216952_0" to="136492644" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1713349266_0" to="64797654#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1713349266_0" to="64797654#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1757034233_0" to="22959383" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_0" to="-33049407#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1771199559_1" to="33049407#3" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":1771199559_2" to="64797654#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1771199559_3" to="165574143" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_4" to="165574143" fromLane="0" toLane="1" via=":1771199559_17_0" dir="l" state="m"/>
    <connection from=":1771199559_17" to="165574143" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1771199559_5" to="-33049407#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_6" to="64797654#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_7" to="33049407#3" fromLane="0" toLane="1" via=":1771199559_18_0" dir="T" state="m"/>
    <connection from=":1771199559_18" to="33049407#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_8" to="33049407#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_9" to="64797654#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_10" to="165574143" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1771199559_11" to="-33049407#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1771199559_12" to="33049407#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_13" to="64797654#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_13" to="64797654#6" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":1771199559_15" to="165574143" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1771199559_16" to="-33049407#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1778997184_0" to="166445405" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1778997188_0" to="166445407" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1835408176_0" to="8034799#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1835408176_1" to="-8034799#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1881838954_0" to="23335805#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_0" to="-26384275#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_1" to="26384275#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":1894312954_2" to="26384275#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1894312954_3" to="-26384275#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":21613360_0" to="30425847#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":21613360_0" to="30425847#4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":247378375_0" to="25068700" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":247378385_0" to="206498911#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247378385_1" to="-22959383" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":247378385_2" to="-206498911#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":247378385_3" to="-206498911#0" fromLane="0" toLane="1" via=":247378385_9_0" dir="l" state="m"/>
    <connection from=":247378385_9" to="-206498911#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":247378385_4" to="206498911#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":247378385_5" to="-22959383" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":247378385_6" to="-22959383" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":247378385_7" to="-206498911#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":247378385_8" to="206498911#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":260700545_0" to="24038534#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700545_1" to="26384298" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700545_2" to="-24038534#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":260700545_3" to="-24038534#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700545_4" to="24038534#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":260700545_5" to="26384298" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":260700545_6" to="26384298" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":260700545_7" to="-24038534#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700545_8" to="24038534#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":260700546_0" to="206498911#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":260700546_1" to="-206498911#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":260700546_2" to="-103268088#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":260700546_3" to="-103268088#1" fromLane="0" toLane="0" via=":260700546_7_0" dir="l" state="m"/>
    <connection from=":260700546_7" to="-103268088#1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":260700546_4" to="206498911#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260700546_5" to="-206498911#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":260700546_6" to="-103268088#1" fromLane="0" toLane="0" via=":260700546_8_0" dir="r" state="m"/>
    <connection from=":260700546_8" to="-103268088#1" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":26153672_0" to="61734682#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26153672_0" to="61734682#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26153898_0" to="-206498911#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":26154191_0" to="33070760#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":26154200_0" to="29136063#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26154200_0" to="29136063#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26154200_2" to="7745711#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":26155586_0" to="-108892340#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26155586_1" to="4314834#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26155586_1" to="4314834#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":26189946_0" to="7782975#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":26189950_0" to="26562389#0" fromLane="0" toLane="0" via=":26189950_7_0" dir="l" state="m"/>
    <connection from=":26189950_7" to="26562389#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":26189950_1" to="7782975#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26189950_2" to="-7782975#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26189950_3" to="26562389#0" fromLane="0" toLane="0" via=":26189950_8_0" dir="r" state="m"/>
    <connection from=":26189950_8" to="26562389#0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":26189950_4" to="7782975#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":26189950_5" to="-7782975#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":26189950_6" to="26562389#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":26193288_0" to="64797654#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":26193288_0" to="64797654#2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":26193288_2" to="64797654#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26193288_2" to="64797654#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":264778809_0" to="-33070760#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":264778809_1" to="33070760#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":264778809_2" to="24396404" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":264778809_3" to="24396404" fromLane="0" toLane="0" via=":264778809_7_0" dir="l" state="m"/>
    <connection from=":264778809_7" to="24396404" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":264778809_4" to="-33070760#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":264778809_5" to="33070760#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":264778809_6" to="24396404" fromLane="0" toLane="0" via=":264778809_8_0" dir="r" state="m"/>
    <connection from=":264778809_8" to="24396404" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":264778811_0" to="7745711#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":264778811_1" to="-24396404" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":264778811_2" to="-24396404" fromLane="0" toLane="0" via=":264778811_4_0" dir="l" state="m"/>
    <connection from=":264778811_4" to="-24396404" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":264778811_3" to="7745711#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_0" to="-33049407#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_1" to="64797654#10" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":266777507_2" to="33049407#7" fromLane="0" toLane="1" via=":266777507_9_0" dir="T" state="m"/>
    <connection from=":266777507_9" to="33049407#7" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":266777507_3" to="33049407#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_4" to="64797654#10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266777507_5" to="-33049407#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":266777507_6" to="33049407#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_7" to="64797654#10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":266777507_8" to="-33049407#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964106_0" to="7782975#3" fromLane="0" toLane="1" via=":269964106_16_0" dir="l" state="m"/>
    <connection from=":269964106_16" to="7782975#3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":269964106_1" to="-25068137" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_2" to="-7782975#2" fromLane="0" toLane="1" via=":269964106_17_0" dir="r" state="m"/>
    <connection from=":269964106_17" to="-7782975#2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":269964106_3" to="38167738#0" fromLane="0" toLane="1" via=":269964106_18_0" dir="T" state="m"/>
    <connection from=":269964106_18" to="38167738#0" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":269964106_4" to="38167738#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964106_5" to="7782975#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_6" to="-25068137" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964106_7" to="-7782975#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964106_8" to="-7782975#2" fromLane="0" toLane="1" via=":269964106_19_0" dir="l" state="m"/>
    <connection from=":269964106_19" to="-7782975#2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":269964106_9" to="38167738#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_10" to="7782975#3" fromLane="0" toLane="1" via=":269964106_20_0" dir="r" state="m"/>
    <connection from=":269964106_20" to="7782975#3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":269964106_11" to="-25068137" fromLane="0" toLane="1" via=":269964106_21_0" dir="T" state="m"/>
    <connection from=":269964106_21" to="-25068137" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":269964106_12" to="-25068137" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964106_13" to="-7782975#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964106_14" to="38167738#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964106_15" to="7782975#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964108_0" to="25068137" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_0" to="-33049407#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_1" to="-38167741#5" fromLane="0" toLane="1" via=":269964113_16_0" dir="r" state="m"/>
    <connection from=":269964113_16" to="-38167741#5" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":269964113_2" to="64797654#7" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_3" to="33049407#4" fromLane="0" toLane="1" via=":269964113_17_0" dir="T" state="m"/>
    <connection from=":269964113_17" to="33049407#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_4" to="33049407#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964113_5" to="64797654#7" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":269964113_6" to="-33049407#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":269964113_7" to="-38167741#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_8" to="-38167741#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":269964113_9" to="33049407#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_10" to="64797654#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_11" to="-33049407#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":269964113_12" to="-38167741#5" fromLane="0" toLane="1" via=":269964113_18_0" dir="l" state="m"/>
    <connection from=":269964113_18" to="-38167741#5" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":269964113_13" to="33049407#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_14" to="64797654#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":269964113_15" to="-33049407#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":270703391_0" to="27059110#0" fromLane="0" toLane="0" via=":270703391_4_0" dir="l" state="m"/>
    <connection from=":270703391_4" to="27059110#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":270703391_1" to="7745716#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270703391_2" to="7745716#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":270703391_3" to="27059110#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":270703437_0" to="-27059110#1" fromLane="0" toLane="0" via=":270703437_4_0" dir="l" state="m"/>
    <connection from=":270703437_4" to="-27059110#1" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":270703437_1" to="7745716#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":270703437_2" to="7745716#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":270703437_3" to="-27059110#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":271359580_0" to="30425847#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":271359580_0" to="30425847#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":271359580_2" to="-24038534#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":271359580_3" to="30425847#2" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":271359580_4" to="-24038534#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":27557122_0" to="-5229164#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":27557127_0" to="33049438#0" fromLane="0" toLane="2" via=":27557127_6_0" dir="r" state="m"/>
    <connection from=":27557127_6" to="33049438#0" fromLane="0" toLane="2" dir="r" state="m"/>
    <connection from=":27557127_1" to="64797654#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":27557127_2" to="33049407#0" fromLane="0" toLane="1" via=":27557127_7_0" dir="T" state="m"/>
    <connection from=":27557127_7" to="33049407#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":27557127_3" to="33049438#0" fromLane="0" toLane="1" via=":27557127_8_0" dir="l" state="m"/>
    <connection from=":27557127_8" to="33049438#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":27557127_4" to="33049407#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":27557127_5" to="64797654#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_0" to="-25363135#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":276419026_1" to="25363135#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":276419026_2" to="-25363135#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":276419026_3" to="25363135#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":276419026_4" to="25363135#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":276419026_5" to="-25363135#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":277697623_0" to="25485133#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":277697623_1" to="-25485133#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":277697623_2" to="50005239#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697623_3" to="50005239#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":277697623_4" to="25485133#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697623_5" to="-25485133#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697623_6" to="-25485133#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697623_7" to="50005239#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":277697623_8" to="25485133#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697625_0" to="25485133#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697625_1" to="-25485133#0" fromLane="0" toLane="0" via=":277697625_4_0" dir="T" state="m"/>
    <connection from=":277697625_4" to="-25485133#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697625_2" to="-25485133#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697625_3" to="25485133#1" fromLane="0" toLane="0" via=":277697625_5_0" dir="T" state="m"/>
    <connection from=":277697625_5" to="25485133#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697630_0" to="-25485133#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697630_1" to="25485133#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697630_2" to="25485133#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697630_3" to="-25485133#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697633_0" to="5088373#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":277697633_1" to="-50005239#2" fromLane="0" toLane="0" via=":277697633_7_0" dir="r" state="m"/>
    <connection from=":277697633_7" to="-50005239#2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":277697633_2" to="-5088373#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":277697633_3" to="5088373#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":277697633_4" to="-50005239#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":277697633_5" to="-50005239#2" fromLane="0" toLane="0" via=":277697633_8_0" dir="l" state="m"/>
    <connection from=":277697633_8" to="-50005239#2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":277697633_6" to="-5088373#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":278878848_0" to="-5724308#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":278878848_1" to="5724308#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":28142772_0" to="166445406" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":28142772_0" to="166445406" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":28142772_2" to="5237595" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":28142772_3" to="166445406" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":28142772_4" to="5237595" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":289047459_0" to="23209601#2" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":289047459_1" to="26384237#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047459_2" to="23209601#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":289047459_2" to="23209601#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":289047459_4" to="26384237#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047549_0" to="26384237#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":289047549_1" to="-26384237#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047549_2" to="-26384237#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047549_3" to="-26384237#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":289047549_4" to="26384237#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047549_5" to="-26384237#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047549_6" to="-26384237#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047549_7" to="-26384237#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047549_8" to="26384237#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047648_0" to="7745716#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":289047648_1" to="26384275#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":289047648_2" to="7745716#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":289047648_3" to="26384275#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":289047670_0" to="-26384275#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185143_0" to="-26562389#5" fromLane="0" toLane="0" via=":291185143_7_0" dir="l" state="m"/>
    <connection from=":291185143_7" to="-26562389#5" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":291185143_1" to="-38167738#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185143_2" to="38167738#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185143_3" to="-26562389#5" fromLane="0" toLane="0" via=":291185143_8_0" dir="r" state="m"/>
    <connection from=":291185143_8" to="-26562389#5" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":291185143_4" to="-38167738#4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":291185143_5" to="38167738#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":291185143_6" to="-26562389#5" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185148_0" to="-26562391#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185192_0" to="-26562389#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185192_1" to="26562396" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185192_2" to="26562389#4" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185192_3" to="26562389#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185192_4" to="-26562389#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185192_5" to="26562396" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185192_6" to="26562396" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185192_7" to="26562389#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185192_8" to="-26562389#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185194_0" to="-26562396" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185194_1" to="-26562391#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185194_2" to="26562391#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185194_3" to="26562391#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185194_4" to="-26562396" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185194_5" to="-26562391#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185194_6" to="-26562391#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185194_7" to="26562391#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185194_8" to="-26562396" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185195_0" to="26562389#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185195_1" to="-26562389#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185195_2" to="26562391#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185195_3" to="26562391#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185195_4" to="26562389#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185195_5" to="-26562389#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185195_6" to="-26562389#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185195_7" to="26562391#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185195_8" to="26562389#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185409_0" to="-26562389#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185409_1" to="26562389#5" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185409_2" to="26562404#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185409_3" to="26562404#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":291185409_4" to="-26562389#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185409_5" to="26562389#5" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185409_6" to="26562389#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185409_7" to="26562404#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":291185409_8" to="-26562389#4" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":291185412_0" to="-26562404#2" fromLane="0" toLane="0" via=":291185412_7_0" dir="l" state="m"/>
    <connection from=":291185412_7" to="-26562404#2" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":291185412_1" to="-38167738#7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185412_2" to="38167738#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":291185412_3" to="-26562404#2" fromLane="0" toLane="0" via=":291185412_8_0" dir="r" state="m"/>
    <connection from=":291185412_8" to="-26562404#2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":291185412_4" to="-38167738#7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":291185412_5" to="38167738#8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":291185412_6" to="-26562404#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293667015_0" to="23207363#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293667015_0" to="23207363#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":293667015_2" to="26773163" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293695864_0" to="-38167738#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293695864_1" to="26775981#0" fromLane="0" toLane="0" via=":293695864_7_0" dir="r" state="m"/>
    <connection from=":293695864_7" to="26775981#0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":293695864_2" to="38167738#6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":293695864_3" to="-38167738#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":293695864_4" to="26775981#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293695864_5" to="26775981#0" fromLane="0" toLane="0" via=":293695864_8_0" dir="l" state="m"/>
    <connection from=":293695864_8" to="26775981#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":293695864_6" to="38167738#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293695883_0" to="-26775981#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696006_0" to="-26775981#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696006_1" to="26775984" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696006_2" to="26775981#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696006_3" to="26775981#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696006_4" to="-26775981#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696006_5" to="26775984" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696006_6" to="26775984" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696006_7" to="26775981#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696006_8" to="-26775981#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696007_0" to="-26775984" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696234_0" to="-26775981#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696234_1" to="26776014#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696234_2" to="26775981#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696234_3" to="26775981#3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696234_4" to="-26775981#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696234_5" to="26776014#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696234_6" to="26776014#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696234_7" to="26775981#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696234_8" to="-26775981#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696352_0" to="36943296#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696352_1" to="26776014#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696352_2" to="-26776014#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696352_3" to="-26776014#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696352_4" to="36943296#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696352_5" to="26776014#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696352_6" to="26776014#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696352_7" to="-26776014#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696352_8" to="36943296#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696354_0" to="-26776014#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696354_1" to="26776014#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696354_2" to="-31288488" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696354_3" to="-31288488" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696354_4" to="-26776014#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696354_5" to="26776014#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696354_6" to="26776014#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696354_7" to="-31288488" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696354_8" to="-26776014#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696356_0" to="26776014#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696356_1" to="-26776014#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696356_2" to="-26776014#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696356_3" to="26776014#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696357_0" to="7782975#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":293696357_1" to="-7782975#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":293696357_2" to="-26776014#4" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696357_3" to="-26776014#4" fromLane="0" toLane="0" via=":293696357_7_0" dir="l" state="m"/>
    <connection from=":293696357_7" to="-26776014#4" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":293696357_4" to="7782975#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696357_5" to="-7782975#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696357_6" to="-26776014#4" fromLane="0" toLane="0" via=":293696357_8_0" dir="r" state="m"/>
    <connection from=":293696357_8" to="-26776014#4" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":293696530_0" to="-38167738#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696530_1" to="26776026#0" fromLane="0" toLane="0" via=":293696530_7_0" dir="r" state="m"/>
    <connection from=":293696530_7" to="26776026#0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":293696530_2" to="38167738#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":293696530_3" to="-38167738#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":293696530_4" to="26776026#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696530_5" to="26776026#0" fromLane="0" toLane="0" via=":293696530_8_0" dir="l" state="m"/>
    <connection from=":293696530_8" to="26776026#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":293696530_6" to="38167738#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":293696556_0" to="-26776026#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696558_0" to="-26776026#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696558_1" to="26776026#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696558_2" to="26776032" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696558_3" to="26776032" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":293696558_4" to="-26776026#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696558_5" to="26776026#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696558_6" to="26776026#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696558_7" to="26776032" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":293696558_8" to="-26776026#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":293696602_0" to="-26776032" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":296893556_0" to="7745716#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":296893556_1" to="-27059094" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":296893556_2" to="7745716#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":296893556_3" to="-27059094" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":296924344_0" to="4314834#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":296924344_0" to="4314834#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":339975562_0" to="30738461" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":34673586_0" to="23209601#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34673586_0" to="23209601#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":34677652_0" to="8034799#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677652_1" to="206498911#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677652_2" to="-4304448#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677652_3" to="-4304448#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677652_4" to="8034799#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677652_5" to="206498911#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677652_6" to="206498911#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677652_7" to="-4304448#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677652_8" to="8034799#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677659_0" to="8034799#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677659_1" to="24038534#0" fromLane="0" toLane="0" via=":34677659_7_0" dir="r" state="m"/>
    <connection from=":34677659_7" to="24038534#0" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":34677659_2" to="-8034799#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677659_3" to="8034799#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677659_4" to="24038534#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":34677659_5" to="24038534#0" fromLane="0" toLane="0" via=":34677659_8_0" dir="l" state="m"/>
    <connection from=":34677659_8" to="24038534#0" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":34677659_6" to="-8034799#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677711_0" to="-33070760#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677711_1" to="5088373#0" fromLane="0" toLane="1" via=":34677711_9_0" dir="r" state="m"/>
    <connection from=":34677711_9" to="5088373#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":34677711_2" to="33070760#1" fromLane="0" toLane="1" via=":34677711_10_0" dir="T" state="m"/>
    <connection from=":34677711_10" to="33070760#1" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":34677711_3" to="33070760#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677711_4" to="-33070760#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677711_5" to="5088373#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677711_6" to="5088373#0" fromLane="0" toLane="1" via=":34677711_11_0" dir="l" state="m"/>
    <connection from=":34677711_11" to="5088373#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":34677711_7" to="33070760#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677711_8" to="-33070760#0" fromLane="0" toLane="1" via=":34677711_12_0" dir="T" state="m"/>
    <connection from=":34677711_12" to="-33070760#0" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":34677731_0" to="5088373#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34677731_1" to="-5088373#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34677731_2" to="8013387" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34677731_3" to="8013387" fromLane="0" toLane="1" via=":34677731_9_0" dir="l" state="m"/>
    <connection from=":34677731_9" to="8013387" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":34677731_4" to="5088373#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677731_5" to="-5088373#0" fromLane="0" toLane="1" via=":34677731_10_0" dir="T" state="m"/>
    <connection from=":34677731_10" to="-5088373#0" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":34677731_6" to="-5088373#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34677731_7" to="8013387" fromLane="0" toLane="1" via=":34677731_11_0" dir="r" state="m"/>
    <connection from=":34677731_11" to="8013387" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":34677731_8" to="5088373#1" fromLane="0" toLane="1" via=":34677731_12_0" dir="T" state="m"/>
    <connection from=":34677731_12" to="5088373#1" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":34677738_0" to="-8013387" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":348042902_0" to="31288488" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":34814866_0" to="-5229164#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_1" to="-165574143" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_2" to="5229164#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_3" to="159243113" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34814866_4" to="159243113" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_5" to="-5229164#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_6" to="-165574143" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_7" to="5229164#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34814866_8" to="5229164#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_9" to="159243113" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_10" to="-5229164#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_11" to="-165574143" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34814866_12" to="-165574143" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":34814866_13" to="5229164#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":34814866_14" to="159243113" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":34814866_15" to="-5229164#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":34814874_0" to="5229164#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":35510535_0" to="-5088373#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":35651461_0" to="-33070760#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":35651461_1" to="7745716#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":35651461_2" to="25363135#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":35651461_3" to="7745716#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":35651461_4" to="25363135#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":35651461_5" to="-33070760#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36745051_0" to="64797654#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36745051_1" to="-33049407#7" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36745051_2" to="64797654#11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36745051_2" to="64797654#11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":36745051_4" to="-33049407#7" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36854115_0" to="5237597" fromLane="0" toLane="0" via=":36854115_7_0" dir="l" state="m"/>
    <connection from=":36854115_7" to="5237597" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":36854115_1" to="-38167741#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854115_2" to="38167741#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854115_3" to="5237597" fromLane="0" toLane="0" via=":36854115_8_0" dir="r" state="m"/>
    <connection from=":36854115_8" to="5237597" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":36854115_4" to="-38167741#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36854115_5" to="38167741#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":36854115_6" to="5237597" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":36854116_0" to="-5237595" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36854116_1" to="-38167741#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854116_2" to="38167741#3" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36854116_3" to="38167741#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":36854116_4" to="-5237595" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":36854116_5" to="-38167741#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36854116_6" to="-38167741#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":36854116_7" to="38167741#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":36854116_8" to="-5237595" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":36854120_0" to="-5237597" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":378917495_0" to="-33049407#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_1" to="64797654#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":378917495_2" to="33049407#1" fromLane="0" toLane="1" via=":378917495_9_0" dir="T" state="m"/>
    <connection from=":378917495_9" to="33049407#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":378917495_3" to="33049407#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_4" to="64797654#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378917495_5" to="-33049407#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":378917495_6" to="33049407#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_7" to="64797654#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":378917495_8" to="-33049407#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":429587898_0" to="36943288#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587898_1" to="26776014#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587898_2" to="-26776014#3" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587898_3" to="-26776014#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587898_4" to="36943288#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587898_5" to="26776014#4" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587898_6" to="26776014#4" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587898_7" to="-26776014#3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587898_8" to="36943288#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587899_0" to="-26775981#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587899_1" to="-36943301" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587899_2" to="26775981#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587899_3" to="26775981#2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587899_4" to="-26775981#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587899_5" to="-36943301" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587899_6" to="-36943301" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587899_7" to="26775981#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587899_8" to="-26775981#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587900_0" to="-36943292#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587900_1" to="-36943288#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587900_2" to="36943292#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587900_3" to="36943292#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587900_4" to="-36943292#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":429587900_5" to="-36943288#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587900_6" to="-36943288#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":429587900_7" to="36943292#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587900_8" to="-36943292#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587907_0" to="36943292#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587908_0" to="-36943292#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587921_0" to="-36943296#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":429587940_0" to="36943301" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":43242031_0" to="-33070760#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":43242031_1" to="33070760#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242031_2" to="5724308#0" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":43242031_3" to="5724308#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":43242031_4" to="-33070760#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242031_5" to="33070760#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":43242031_6" to="33070760#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242031_7" to="5724308#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242031_8" to="-33070760#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":43242035_0" to="29136063#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242035_0" to="29136063#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":43242035_2" to="-5724308#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242035_3" to="29136063#3" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":43242035_4" to="-5724308#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":43242043_0" to="33049438#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":43242043_0" to="33049438#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":43242043_2" to="5724307" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":43242043_3" to="33049438#1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":43242043_4" to="5724307" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":436828502_0" to="-38167738#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":436828502_1" to="38167738#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696682_0" to="-38167738#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696682_1" to="38167738#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696683_0" to="61734682#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":440696683_0" to="61734682#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":440765481_0" to="26562389#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":440765481_1" to="-26562389#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":440765481_2" to="37601918" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":440765481_3" to="37601918" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":440765481_4" to="26562389#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440765481_5" to="-26562389#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":440765481_6" to="-26562389#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440765481_7" to="37601918" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":440765481_8" to="26562389#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":440765482_0" to="-37601918" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839527_0" to="-26562404#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839527_1" to="26562404#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839527_2" to="-37752125#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839527_3" to="-37752125#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839527_4" to="-26562404#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839527_5" to="26562404#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839527_6" to="26562404#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839527_7" to="-37752125#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839527_8" to="-26562404#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839529_0" to="-26562404#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839529_1" to="26562404#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839529_2" to="37752125#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839529_3" to="37752125#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":442839529_4" to="-26562404#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839529_5" to="26562404#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839529_6" to="26562404#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839529_7" to="37752125#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":442839529_8" to="-26562404#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839558_0" to="37752125#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839558_1" to="-37752125#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":442839558_2" to="-37752125#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839558_3" to="37752125#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":445100348_0" to="-25068700" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":467011002_0" to="8034799#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":467011002_1" to="-8034799#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":467011004_0" to="4314834#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":467011004_0" to="4314834#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":467106195_0" to="-27059110#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467106195_1" to="27059110#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":467106195_2" to="27059110#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467106195_3" to="-27059110#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":480440288_0" to="-33049407#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_1" to="64797654#8" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":480440288_2" to="33049407#5" fromLane="0" toLane="1" via=":480440288_9_0" dir="T" state="m"/>
    <connection from=":480440288_9" to="33049407#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":480440288_3" to="33049407#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_4" to="64797654#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480440288_5" to="-33049407#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":480440288_6" to="33049407#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_7" to="64797654#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":480440288_8" to="-33049407#4" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":48999923_0" to="23335805#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53251264_0" to="108892340#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":53251264_1" to="-7782975#4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":560140373_0" to="30425847#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":560140373_0" to="30425847#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":560140373_2" to="44068783" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":560140373_3" to="30425847#3" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":560140373_4" to="44068783" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":560140375_0" to="-44068783" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":564631546_0" to="108892340#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":564631546_1" to="-108892340#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":564631546_2" to="44419041" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":564631546_3" to="44419041" fromLane="0" toLane="0" via=":564631546_7_0" dir="l" state="m"/>
    <connection from=":564631546_7" to="44419041" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":564631546_4" to="108892340#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":564631546_5" to="-108892340#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":564631546_6" to="44419041" fromLane="0" toLane="0" via=":564631546_8_0" dir="r" state="m"/>
    <connection from=":564631546_8" to="44419041" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":564631547_0" to="-44419041" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":59824154_0" to="-33049407#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_1" to="64797654#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824154_2" to="33049407#2" fromLane="0" toLane="1" via=":59824154_9_0" dir="T" state="m"/>
    <connection from=":59824154_9" to="33049407#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824154_3" to="33049407#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_4" to="64797654#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824154_5" to="-33049407#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824154_6" to="33049407#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_7" to="64797654#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824154_8" to="-33049407#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824195_0" to="-33049407#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_1" to="64797654#9" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824195_2" to="33049407#6" fromLane="0" toLane="1" via=":59824195_9_0" dir="T" state="m"/>
    <connection from=":59824195_9" to="33049407#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824195_3" to="33049407#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_4" to="64797654#9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824195_5" to="-33049407#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":59824195_6" to="33049407#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_7" to="64797654#9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":59824195_8" to="-33049407#5" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":62004677_0" to="7745711#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":62004677_1" to="7745711#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336960_0" to="50005239#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336960_1" to="-50005239#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":622336960_2" to="-50005239#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336960_3" to="50005239#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":622336968_0" to="50005239#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336968_1" to="-50005239#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":622336968_2" to="-50005239#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336968_3" to="50005239#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":622336990_0" to="5088373#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336990_1" to="-5088373#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336999_0" to="5088373#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":622336999_1" to="-5088373#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":63357043_0" to="-159243113" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":634580663_0" to="7745716#4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":634580664_0" to="7745716#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":634580664_1" to="27059094" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":634580664_2" to="7745716#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":634580664_3" to="27059094" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":667901703_0" to="36943288#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_1" to="-36943288#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":667901703_2" to="-36943288#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_3" to="36943288#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":667901708_0" to="36943296#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901708_1" to="-36943296#0" fromLane="0" toLane="0" via=":667901708_4_0" dir="T" state="m"/>
    <connection from=":667901708_4" to="-36943296#0" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":667901708_2" to="-36943296#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901708_3" to="36943296#1" fromLane="0" toLane="0" via=":667901708_5_0" dir="T" state="m"/>
    <connection from=":667901708_5" to="36943296#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":667901709_0" to="7782975#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":667901709_1" to="-7782975#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70936994_0" to="-5724308#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70936994_1" to="9363503#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":70936994_2" to="5724308#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":70936994_3" to="9363503#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":70936994_4" to="5724308#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":70936994_5" to="-5724308#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":765703076_0" to="23335805#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":806390749_0" to="26384237#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":806390749_1" to="-26384237#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135516_0" to="-26384275#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135516_1" to="26384275#2" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":853135516_2" to="26384275#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135516_3" to="-26384275#1" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_0" to="30425847#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_1" to="23204862" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_1" to="23204862" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_3" to="23207363#0" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_4" to="29136063#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_20_0" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_20" to="29136063#0" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_5" to="29136063#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_6" to="30425847#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_6" to="30425847#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_8" to="23204862" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_9" to="23207363#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_21_0" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_21" to="23207363#0" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_10" to="23207363#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_11" to="29136063#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_11" to="29136063#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_13" to="30425847#0" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_14" to="23204862" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_22_0" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_22" to="23204862" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_15" to="23204862" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_16" to="23207363#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_16" to="23207363#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_18" to="29136063#0" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_19" to="30425847#0" fromLane="0" toLane="2" via=":cluster_104171179_28142770_28298581_28298587_23_0" dir="T" state="m"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_23" to="30425847#0" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":cluster_26153648_34043448_0" to="4304448#1" fromLane="0" toLane="1" via=":cluster_26153648_34043448_11_0" dir="l" state="m"/>
    <connection from=":cluster_26153648_34043448_11" to="4304448#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_26153648_34043448_1" to="206498903" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_1" to="206498903" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_3" to="4314834#1" fromLane="0" toLane="2" via=":cluster_26153648_34043448_12_0" dir="T" state="m"/>
    <connection from=":cluster_26153648_34043448_12" to="4314834#1" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_26153648_34043448_4" to="4314834#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_4" to="4314834#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_6" to="4304448#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_26153648_34043448_7" to="206498903" fromLane="0" toLane="2" via=":cluster_26153648_34043448_13_0" dir="T" state="m"/>
    <connection from=":cluster_26153648_34043448_13" to="206498903" fromLane="0" toLane="2" dir="T" state="M"/>
    <connection from=":cluster_26153648_34043448_8" to="206498903" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153648_34043448_9" to="4314834#1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_26153648_34043448_10" to="4304448#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_26153656_34673725_0" to="-25363135#2" fromLane="0" toLane="1" via=":cluster_26153656_34673725_18_0" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_18" to="-25363135#2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_1" to="30425847#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_1" to="30425847#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_3" to="-8034799#6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_4" to="23209601#3" fromLane="0" toLane="2" via=":cluster_26153656_34673725_19_0" dir="T" state="m"/>
    <connection from=":cluster_26153656_34673725_19" to="23209601#3" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_26153656_34673725_5" to="23209601#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_6" to="-25363135#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_7" to="30425847#1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_8" to="-8034799#6" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_26153656_34673725_9" to="-8034799#6" fromLane="0" toLane="1" via=":cluster_26153656_34673725_20_0" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_20" to="-8034799#6" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_26153656_34673725_10" to="23209601#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_10" to="23209601#3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_12" to="-25363135#2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_13" to="30425847#1" fromLane="0" toLane="2" via=":cluster_26153656_34673725_21_0" dir="T" state="m"/>
    <connection from=":cluster_26153656_34673725_21" to="30425847#1" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_26153656_34673725_14" to="30425847#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_26153656_34673725_15" to="-8034799#6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_16" to="23209601#3" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_26153656_34673725_17" to="-25363135#2" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_269964112_269964114_0" to="61734682#2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_269964112_269964114_1" to="-38167738#8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_2" to="23207363#1" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_3" to="38167741#1" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_269964112_269964114_4" to="38167741#1" fromLane="0" toLane="1" via=":cluster_269964112_269964114_18_0" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_18" to="38167741#1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_5" to="61734682#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_5" to="61734682#2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_7" to="-38167738#8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_8" to="23207363#1" fromLane="0" toLane="2" via=":cluster_269964112_269964114_19_0" dir="T" state="m"/>
    <connection from=":cluster_269964112_269964114_19" to="23207363#1" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_269964112_269964114_9" to="23207363#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_269964112_269964114_10" to="38167741#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_11" to="61734682#2" fromLane="0" toLane="2" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_12" to="-38167738#8" fromLane="0" toLane="1" dir="T" state="M"/>
    <connection from=":cluster_269964112_269964114_13" to="-38167738#8" fromLane="0" toLane="1" via=":cluster_269964112_269964114_20_0" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_20" to="-38167738#8" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_269964112_269964114_14" to="23207363#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_14" to="23207363#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_16" to="38167741#1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_269964112_269964114_17" to="61734682#2" fromLane="0" toLane="2" via=":cluster_269964112_269964114_21_0" dir="T" state="m"/>
    <connection from=":cluster_269964112_269964114_21" to="61734682#2" fromLane="0" toLane="2" dir="T" state="m"/>
    <connection from=":cluster_339975567_43242046_0" to="-5724307" fromLane="0" toLane="1" via=":cluster_339975567_43242046_16_0" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_16" to="-5724307" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_1" to="-38167741#3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_2" to="-30738461" fromLane="0" toLane="0" via=":cluster_339975567_43242046_17_0" dir="r" state="m"/>
    <connection from=":cluster_339975567_43242046_17" to="-30738461" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":cluster_339975567_43242046_3" to="38167741#5" fromLane="0" toLane="1" via=":cluster_339975567_43242046_18_0" dir="T" state="m"/>
    <connection from=":cluster_339975567_43242046_18" to="38167741#5" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":cluster_339975567_43242046_4" to="38167741#5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_339975567_43242046_5" to="-5724307" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_6" to="-38167741#3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_339975567_43242046_7" to="-30738461" fromLane="0" toLane="0" dir="T" state="M"/>
    <connection from=":cluster_339975567_43242046_8" to="-30738461" fromLane="0" toLane="0" via=":cluster_339975567_43242046_19_0" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_19" to="-30738461" fromLane="0" toLane="0" dir="l" state="m"/>
    <connection from=":cluster_339975567_43242046_9" to="38167741#5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_10" to="-5724307" fromLane="0" toLane="1" via=":cluster_339975567_43242046_20_0" dir="r" state="m"/>
    <connection from=":cluster_339975567_43242046_20" to="-5724307" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_339975567_43242046_11" to="-38167741#3" fromLane="0" toLane="1" via=":cluster_339975567_43242046_21_0" dir="T" state="m"/>
    <connection from=":cluster_339975567_43242046_21" to="-38167741#3" fromLane="0" toLane="1" dir="T" state="m"/>
    <connection from=":cluster_339975567_43242046_12" to="-38167741#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":cluster_339975567_43242046_13" to="-30738461" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_14" to="38167741#5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":cluster_339975567_43242046_15" to="-5724307" fromLane="0" toLane="1" dir="T" state="M"/>

    <connection from=":1356130726_w0" to="-121068765" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="121068765" to=":1356130726_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130728_w0" to="166445412" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23209601#3" to=":1356130728_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130740_w0" to="121068765" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="9363503#0" to=":1356130740_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130740_w1" to="9363503#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-121068765" to=":1356130740_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_c0" to=":1356130757_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_w0" to="-25363135#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25363135#2" to=":1356130757_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_w1" to=":1356130757_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1356130757_w1" to="25363135#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-121068757" to=":1356130757_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130757_w2" to="121068757" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25363135#1" to=":1356130757_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130762_w0" to="-121068757" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="121068757" to=":1356130762_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356130769_w0" to="29136063#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="29136063#0" to=":1356130769_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135514_c0" to=":1356135514_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135514_w0" to="206498911#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-121069900" to=":1356135514_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135514_w1" to="121069900" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="206498911#2" to=":1356135514_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1356135514_w2" to=":1356135514_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1356135514_w2" to="-206498911#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-206498911#3" to=":1356135514_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_c0" to=":1367507447_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_c1" to=":1367507447_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_c2" to=":1367507447_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_w0" to=":1367507447_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="8034799#4" to=":1367507447_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_w1" to=":1367507447_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1367507447_w1" to="-8034799#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#5" to=":1367507447_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1367507447_w2" to=":1367507447_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1367507447_w2" to="8034799#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270250_c0" to=":1424270250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270250_w0" to="-38167738#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270250_w0" to="-129013950" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="129013950" to=":1424270250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#1" to=":1424270250_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270250_w1" to=":1424270250_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1424270250_w1" to="38167738#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#0" to=":1424270250_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424270251_w0" to="129013950" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-129013950" to=":1424270251_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_c0" to=":1424274807_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_c1" to=":1424274807_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_c2" to=":1424274807_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_w0" to=":1424274807_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1424274807_w0" to="-38167738#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#7" to=":1424274807_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_w1" to=":1424274807_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1424274807_w1" to="38167738#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1424274807_w2" to=":1424274807_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="38167738#6" to=":1424274807_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_c0" to=":1476473559_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_c1" to=":1476473559_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_c2" to=":1476473559_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_w0" to=":1476473559_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="8034799#1" to=":1476473559_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_w1" to=":1476473559_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1476473559_w1" to="-8034799#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#2" to=":1476473559_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473559_w2" to=":1476473559_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1476473559_w2" to="8034799#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_c0" to=":1476473564_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_c1" to=":1476473564_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_c2" to=":1476473564_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_w0" to=":1476473564_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="8034799#0" to=":1476473564_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_w1" to=":1476473564_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1476473564_w1" to="-8034799#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#1" to=":1476473564_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1476473564_w2" to=":1476473564_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1476473564_w2" to="8034799#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1757034233_w0" to="22959383" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-22959383" to=":1757034233_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_c0" to=":1771199559_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_w0" to="-33049407#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-165574143" to=":1771199559_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_w1" to=":1771199559_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1771199559_w1" to="165574143" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#3" to=":1771199559_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1771199559_w2" to="33049407#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#2" to=":1771199559_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1778997184_w0" to="166445405" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="166445406" to=":1778997184_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1778997188_w0" to="166445407" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61734682#3" to=":1778997188_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1835408176_c0" to=":1835408176_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1835408176_w0" to="8034799#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1835408176_w0" to="25952467" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25952467" to=":1835408176_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8034799#2" to=":1835408176_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1835408176_w1" to=":1835408176_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1835408176_w1" to="-8034799#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#3" to=":1835408176_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":247378385_w0" to="206498911#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="206498911#0" to=":247378385_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247378385_w1" to=":247378385_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":247378385_w1" to="-206498911#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="22959383" to=":247378385_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":247378385_w2" to="-22959383" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-206498911#1" to=":247378385_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_w0" to="177688392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_w0" to="-177688397" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="177688397" to=":260700116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24038475#1" to=":260700116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_w1" to="24038475#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700116_w1" to="-24038475#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24038475#0" to=":260700116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-177688392" to=":260700116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_c0" to=":260700546_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_c1" to=":260700546_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_c2" to=":260700546_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_w0" to=":260700546_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="206498911#1" to=":260700546_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_w1" to=":260700546_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":260700546_w1" to="-206498911#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-206498911#2" to=":260700546_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":260700546_w2" to=":260700546_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":260700546_w2" to="206498911#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26153672_w0" to="61734682#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61734682#0" to=":26153672_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26153898_w0" to="-206498911#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="206498911#3" to=":26153898_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154191_w0" to="33070760#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33070760#0" to=":26154191_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154200_c0" to=":26154200_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154200_w0" to=":26154200_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26154200_w0" to="29136063#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="29136063#1" to=":26154200_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26154200_w1" to="7745711#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_c0" to=":26155586_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_c1" to=":26155586_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_c2" to=":26155586_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_w0" to=":26155586_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26155586_w0" to="4314834#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="206498903" to=":26155586_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_w1" to=":26155586_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="108892340#1" to=":26155586_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26155586_w2" to=":26155586_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26155586_w2" to="-108892340#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189946_w0" to="7782975#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7782975#0" to=":26189946_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_c0" to=":26189950_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_c1" to=":26189950_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_c2" to=":26189950_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_w0" to=":26189950_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="7782975#3" to=":26189950_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_w1" to=":26189950_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26189950_w1" to="-7782975#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7782975#4" to=":26189950_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26189950_w2" to=":26189950_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26189950_w2" to="7782975#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_c0" to=":264778809_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_c1" to=":264778809_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_c2" to=":264778809_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_w0" to=":264778809_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-33070760#3" to=":264778809_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_w1" to=":264778809_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":264778809_w1" to="33070760#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33070760#2" to=":264778809_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778809_w2" to=":264778809_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":264778809_w2" to="-33070760#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778811_c0" to=":264778811_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778811_w0" to=":264778811_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="7745711#1" to=":264778811_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":264778811_w1" to="7745711#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266777507_w0" to="-33049407#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#7" to=":266777507_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":266777507_w1" to="33049407#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#6" to=":266777507_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_c0" to=":269964106_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_c1" to=":269964106_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_c2" to=":269964106_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_c3" to=":269964106_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_w0" to=":269964106_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964106_w0" to="7782975#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#0" to=":269964106_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_w1" to=":269964106_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964106_w1" to="38167738#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7782975#2" to=":269964106_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_w2" to=":269964106_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964106_w2" to="-7782975#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25068137" to=":269964106_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964106_w3" to=":269964106_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964106_w3" to="-25068137" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7782975#3" to=":269964106_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964108_w0" to="25068137" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25068137" to=":269964108_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_c0" to=":269964113_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_w0" to="-33049407#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#4" to=":269964113_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_w1" to="33049407#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167741#5" to=":269964113_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":269964113_w2" to=":269964113_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":269964113_w2" to="-38167741#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#3" to=":269964113_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270703391_c0" to=":270703391_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270703391_w0" to=":270703391_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="7745716#2" to=":270703391_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270703391_w1" to="7745716#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270703437_c0" to=":270703437_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270703437_w0" to=":270703437_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="7745716#1" to=":270703437_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":270703437_w1" to="7745716#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":271359580_w0" to="30425847#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="30425847#1" to=":271359580_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27557122_w0" to="-5229164#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5229164#1" to=":27557122_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27557127_c0" to=":27557127_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27557127_w1" to="33049407#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27557127_w2" to=":27557127_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":27557127_w2" to="33049438#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_c0" to=":276419026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_c1" to=":276419026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_c2" to=":276419026_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_w0" to=":276419026_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":276419026_w0" to="-25363135#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745711#2" to=":276419026_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_w1" to=":276419026_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-25363135#1" to=":276419026_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":276419026_w2" to=":276419026_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":276419026_w2" to="25363135#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25363135#0" to=":276419026_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310879_w0" to="-24038475#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310879_w0" to="25446022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310879_w0" to="24038475#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25446022" to=":277310879_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24038475#2" to=":277310879_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24038475#1" to=":277310879_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277310886_w0" to="-25446022" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25446022" to=":277310886_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697630_w0" to="-49047248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49047248" to=":277697630_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_c0" to=":277697633_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_c1" to=":277697633_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_c2" to=":277697633_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_w0" to=":277697633_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":277697633_w0" to="5088373#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5088373#1" to=":277697633_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_w1" to=":277697633_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":277697633_w1" to="-5088373#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":277697633_w2" to=":277697633_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-5088373#2" to=":277697633_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278878848_c0" to=":278878848_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278878848_w0" to="-5724308#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278878848_w0" to="-24038475#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24038475#2" to=":278878848_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5724308#1" to=":278878848_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":278878848_w1" to=":278878848_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":278878848_w1" to="5724308#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5724308#0" to=":278878848_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_c0" to=":28142772_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_c1" to=":28142772_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_c2" to=":28142772_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_w0" to=":28142772_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":28142772_w0" to="166445406" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049438#1" to=":28142772_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_w1" to=":28142772_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-5237595" to=":28142772_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":28142772_w2" to=":28142772_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":28142772_w2" to="5237595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047459_w0" to="23209601#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23209601#1" to=":289047459_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":289047648_w0" to="7745716#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745716#5" to=":289047648_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_c0" to=":291185143_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_c1" to=":291185143_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_c2" to=":291185143_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_w0" to=":291185143_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-38167738#5" to=":291185143_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_w1" to=":291185143_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":291185143_w1" to="38167738#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#4" to=":291185143_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185143_w2" to=":291185143_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":291185143_w2" to="-38167738#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_c0" to=":291185412_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_c1" to=":291185412_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_c2" to=":291185412_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_w0" to=":291185412_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-38167738#8" to=":291185412_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_w1" to=":291185412_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":291185412_w1" to="38167738#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#7" to=":291185412_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":291185412_w2" to=":291185412_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":291185412_w2" to="-38167738#7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293667015_w0" to="23207363#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23207363#1" to=":293667015_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_c0" to=":293695864_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_c1" to=":293695864_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_c2" to=":293695864_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_w0" to=":293695864_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293695864_w0" to="-38167738#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#6" to=":293695864_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_w1" to=":293695864_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293695864_w1" to="38167738#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695864_w2" to=":293695864_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="38167738#5" to=":293695864_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695883_w0" to="31281702#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293695883_w0" to="-31281702#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-31281702#1" to=":293695883_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="31281702#0" to=":293695883_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_c0" to=":293696357_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_c1" to=":293696357_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_c2" to=":293696357_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_w0" to=":293696357_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="7782975#0" to=":293696357_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_w1" to=":293696357_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293696357_w1" to="-7782975#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7782975#1" to=":293696357_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696357_w2" to=":293696357_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293696357_w2" to="7782975#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_c0" to=":293696530_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_c1" to=":293696530_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_c2" to=":293696530_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_w0" to=":293696530_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293696530_w0" to="-38167738#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#3" to=":293696530_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_w1" to=":293696530_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":293696530_w1" to="38167738#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":293696530_w2" to=":293696530_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="38167738#2" to=":293696530_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296893556_w0" to="7745716#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745716#4" to=":296893556_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296924344_c0" to=":296924344_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296924344_w0" to="4314834#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4314834#1" to=":296924344_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":296924344_w1" to=":296924344_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":296924344_w1" to="-25952467" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25952467" to=":296924344_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":34677652_w0" to="8034799#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4304448#1" to=":34677652_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677652_w1" to=":34677652_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677652_w1" to="-4304448#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-206498911#0" to=":34677652_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677652_w2" to=":34677652_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677652_w2" to="206498911#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#0" to=":34677652_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_c0" to=":34677659_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_c1" to=":34677659_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_c2" to=":34677659_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_w0" to=":34677659_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677659_w0" to="8034799#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8034799#3" to=":34677659_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_w1" to=":34677659_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677659_w1" to="-8034799#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677659_w2" to=":34677659_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-8034799#4" to=":34677659_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_c0" to=":34677711_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_c1" to=":34677711_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_c2" to=":34677711_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_w0" to=":34677711_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677711_w0" to="-33070760#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_w0" to="24038475#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-24038475#0" to=":34677711_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33070760#1" to=":34677711_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_w1" to=":34677711_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677711_w1" to="33070760#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5088373#0" to=":34677711_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677711_w2" to=":34677711_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677711_w2" to="5088373#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33070760#0" to=":34677711_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_c0" to=":34677731_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_c1" to=":34677731_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_c2" to=":34677731_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_w0" to=":34677731_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677731_w0" to="5088373#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8013387" to=":34677731_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_w1" to=":34677731_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677731_w1" to="8013387" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5088373#0" to=":34677731_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_w2" to=":34677731_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34677731_w2" to="-5088373#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677731_w2" to="5563258#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5563258#0" to=":34677731_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5088373#1" to=":34677731_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34677738_w0" to="-8013387" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8013387" to=":34677738_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":348042902_w0" to="31281702#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-31281702#0" to=":348042902_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_c0" to=":34814866_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_c1" to=":34814866_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_c2" to=":34814866_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_c3" to=":34814866_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_w0" to=":34814866_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34814866_w0" to="-5229164#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-159243113" to=":34814866_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_w1" to=":34814866_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34814866_w1" to="159243113" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5229164#1" to=":34814866_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_w2" to=":34814866_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34814866_w2" to="5229164#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="165574143" to=":34814866_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814866_w3" to=":34814866_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":34814866_w3" to="-165574143" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5229164#0" to=":34814866_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":34814874_w0" to="5229164#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5229164#0" to=":34814874_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35510535_w0" to="-5088373#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5088373#4" to=":35510535_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_c0" to=":35651461_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_c1" to=":35651461_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_c2" to=":35651461_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_w0" to=":35651461_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":35651461_w0" to="-33070760#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25363135#0" to=":35651461_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_w1" to=":35651461_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":35651461_w1" to="25363135#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":35651461_w2" to=":35651461_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":35651461_w2" to="7745716#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33070760#3" to=":35651461_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":363611097_w0" to="179093197" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-179093197" to=":363611097_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_c0" to=":36854115_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_c1" to=":36854115_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_c2" to=":36854115_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_w0" to=":36854115_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-38167741#2" to=":36854115_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_w1" to=":36854115_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854115_w1" to="38167741#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167741#1" to=":36854115_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854115_w2" to=":36854115_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854115_w2" to="-38167741#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_c0" to=":36854116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_c1" to=":36854116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_c2" to=":36854116_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_w0" to=":36854116_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854116_w0" to="-5237595" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167741#3" to=":36854116_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_w1" to=":36854116_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854116_w1" to="38167741#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167741#2" to=":36854116_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":36854116_w2" to=":36854116_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":36854116_w2" to="-38167741#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5237595" to=":36854116_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378917495_w0" to="-33049407#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#1" to=":378917495_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":378917495_w1" to="33049407#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#0" to=":378917495_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":381910193_w0" to="-31281702#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="31281702#1" to=":381910193_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587901_w0" to="-38306209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-36943289#0" to=":429587901_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587901_w1" to="36943289#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38306209" to=":429587901_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587902_w0" to="-36943289#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587902_w0" to="36943289#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-36943289#1" to=":429587902_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37601917" to=":429587902_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587902_w1" to="37601917" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="36943289#0" to=":429587902_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587903_w0" to="-36943289#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587903_w0" to="37399606" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399606" to=":429587903_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-36943289#3" to=":429587903_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587903_w1" to="36943289#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="36943289#2" to=":429587903_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587906_w0" to="-36943290" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38306209" to=":429587906_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":429587906_w1" to="38306209" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="36943290" to=":429587906_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_c0" to=":43242031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_c1" to=":43242031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_c2" to=":43242031_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_w0" to=":43242031_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242031_w0" to="-33070760#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5724308#0" to=":43242031_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_w1" to=":43242031_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242031_w1" to="5724308#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33070760#2" to=":43242031_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242031_w2" to=":43242031_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242031_w2" to="33070760#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33070760#1" to=":43242031_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_c0" to=":43242035_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_c1" to=":43242035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_c2" to=":43242035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_w0" to=":43242035_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242035_w0" to="29136063#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="29136063#2" to=":43242035_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_w1" to=":43242035_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="5724308#2" to=":43242035_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242035_w2" to=":43242035_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242035_w2" to="-5724308#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_c0" to=":43242043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_c1" to=":43242043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_c2" to=":43242043_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_w0" to=":43242043_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242043_w0" to="33049438#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049438#0" to=":43242043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_w1" to=":43242043_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-5724307" to=":43242043_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":43242043_w2" to=":43242043_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":43242043_w2" to="5724307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828486_w0" to="36943289#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828486_w0" to="-36943289#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="36943289#1" to=":436828486_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399605" to=":436828486_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828486_w1" to="37399605" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-36943289#2" to=":436828486_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828502_c0" to=":436828502_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828502_w0" to="-38167738#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#2" to=":436828502_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828502_w1" to=":436828502_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":436828502_w1" to="38167738#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399604#0" to=":436828502_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828502_w2" to="37399604#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#1" to=":436828502_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828505_w0" to="-37399604#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828505_w0" to="-37399606" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828505_w0" to="37399604#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399606" to=":436828505_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399604#1" to=":436828505_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399604#0" to=":436828505_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828507_w0" to="-37399604#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":436828507_w0" to="-37399605" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399605" to=":436828507_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399604#2" to=":436828507_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437327480_w0" to="-37415994" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437327480_w0" to="-37399604#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37399604#1" to=":437327480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37399604#2" to=":437327480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":437327480_w1" to="37399604#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37415994" to=":437327480_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696681_w0" to="-38227185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38227185" to=":440696681_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696682_c0" to=":440696682_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696682_w0" to="-38167738#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167738#4" to=":440696682_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696682_w1" to=":440696682_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":440696682_w1" to="38167738#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37593790#0" to=":440696682_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696682_w2" to="37593790#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="38167738#3" to=":440696682_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696683_c0" to=":440696683_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696683_w0" to="61734682#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61734682#2" to=":440696683_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":440696683_w1" to=":440696683_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":440696683_w1" to="37593791#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37593791#0" to=":440696683_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839521_w0" to="-37593791#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839521_w0" to="-37752126#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839521_w0" to="37593791#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37593791#0" to=":442839521_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37752126#1" to=":442839521_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37593791#1" to=":442839521_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839558_w1" to="-37752126#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37752126#1" to=":442839558_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":442839576_w0" to="37752126#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37752126#0" to=":442839576_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":445067630_w0" to="58149866#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-58149866#0" to=":445067630_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":445100348_w0" to="-25068700" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25068700" to=":445100348_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":450519041_w0" to="-37593790#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38227185" to=":450519041_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":450519041_w1" to="38227185" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37593790#1" to=":450519041_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_c0" to=":467011002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_w0" to="8034799#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_w0" to="39085064" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-39085064" to=":467011002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8034799#5" to=":467011002_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011002_w1" to=":467011002_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":467011002_w1" to="-8034799#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-8034799#6" to=":467011002_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011004_c0" to=":467011004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011004_w0" to="4314834#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4314834#2" to=":467011004_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467011004_w1" to=":467011004_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":467011004_w1" to="-39085064" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="39085064" to=":467011004_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":467106195_w0" to="-25363167" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25363167" to=":467106195_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480440288_w0" to="-33049407#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#5" to=":480440288_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":480440288_w1" to="33049407#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#4" to=":480440288_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":513585702_w0" to="-66654719#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="66654719#1" to=":513585702_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53251264_c0" to=":53251264_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53251264_w0" to="108892340#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7782975#4" to=":53251264_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":53251264_w1" to=":53251264_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":53251264_w1" to="-7782975#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-108892340#0" to=":53251264_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":560140373_w0" to="30425847#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="30425847#2" to=":560140373_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_c0" to=":564631546_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_c1" to=":564631546_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_c2" to=":564631546_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_w0" to=":564631546_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="108892340#0" to=":564631546_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_w1" to=":564631546_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":564631546_w1" to="-108892340#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-108892340#1" to=":564631546_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":564631546_w2" to=":564631546_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":564631546_w2" to="108892340#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824154_w0" to="-33049407#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#2" to=":59824154_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824154_w1" to="33049407#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#1" to=":59824154_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824195_w0" to="-33049407#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-33049407#6" to=":59824195_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":59824195_w1" to="33049407#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="33049407#5" to=":59824195_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":602783338_w0" to="-47328513" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="47328513" to=":602783338_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62004677_c0" to=":62004677_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62004677_w0" to="7745711#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="9363503#1" to=":62004677_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":62004677_w1" to=":62004677_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="7745711#0" to=":62004677_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336943_w0" to="-49042724" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336943_w0" to="49042723#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042723#0" to=":622336943_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042724" to=":622336943_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336955_w0" to="-49042728" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336955_w0" to="49042723#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336955_w0" to="-49042723#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042723#1" to=":622336955_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042723#0" to=":622336955_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042728" to=":622336955_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336960_w0" to="-49042723#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042723#1" to=":622336960_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336972_w0" to="49042727" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042726#0" to=":622336972_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336972_w1" to="-49042726#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042726#1" to=":622336972_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336972_w2" to="49042726#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042727" to=":622336972_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336980_w0" to="-49042726#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336980_w0" to="49042728" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336980_w0" to="49042726#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042726#1" to=":622336980_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042728" to=":622336980_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49042726#2" to=":622336980_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336990_c0" to=":622336990_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336990_w0" to="5088373#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5088373#3" to=":622336990_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336990_w1" to=":622336990_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":622336990_w1" to="-5088373#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336990_w1" to="-49042726#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042726#2" to=":622336990_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5088373#4" to=":622336990_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336999_c0" to=":622336999_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336999_w0" to="5088373#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5088373#2" to=":622336999_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336999_w1" to=":622336999_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":622336999_w1" to="-5088373#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49042727" to=":622336999_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":622336999_w2" to="-49042727" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5088373#3" to=":622336999_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":633292230_w0" to="-37593790#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="49844607" to=":633292230_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":633292230_w1" to="-49844607" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-37593790#1" to=":633292230_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":633292230_w2" to="37593790#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="37593790#0" to=":633292230_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":63357043_w0" to="-159243113" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="159243113" to=":63357043_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":634580663_w0" to="7745716#4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":634580663_w0" to="-5563258#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5563258#2" to=":634580663_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745716#3" to=":634580663_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":634580664_w0" to="7745716#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7745716#0" to=":634580664_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_c0" to=":667901703_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_w0" to="52572951#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52572951#1" to=":667901703_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901703_w1" to=":667901703_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":667901703_w1" to="-52572951#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52572951#0" to=":667901703_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901706_w0" to="52572950#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52572950#0" to=":667901706_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901706_w1" to="-52572950#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901706_w1" to="-52572951#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="52572951#1" to=":667901706_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52572950#1" to=":667901706_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901709_c0" to=":667901709_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901709_w0" to="7782975#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901709_w0" to="52572951#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-52572951#0" to=":667901709_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7782975#1" to=":667901709_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":667901709_w1" to=":667901709_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":667901709_w1" to="-7782975#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-7782975#2" to=":667901709_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_c0" to=":70936994_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_c1" to=":70936994_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_c2" to=":70936994_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_w0" to=":70936994_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":70936994_w0" to="-5724308#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5724308#2" to=":70936994_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_w1" to=":70936994_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":70936994_w1" to="5724308#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":70936994_w2" to=":70936994_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":70936994_w2" to="9363503#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5724308#1" to=":70936994_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721437426_w0" to="-61284122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721437426_w0" to="58149866#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":721437426_w0" to="-58149866#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61284122" to=":721437426_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-58149866#1" to=":721437426_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="58149866#0" to=":721437426_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":765703090_w0" to="61284122" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":765703090_w0" to="-58149866#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-61284122" to=":765703090_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="58149866#1" to=":765703090_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":806386164_w0" to="66654719#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-66654719#0" to=":806386164_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135507_w0" to="-71763553" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-71763552" to=":853135507_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135507_w1" to="71763552" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="71763553" to=":853135507_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135513_w0" to="-66654719#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-71763553" to=":853135513_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135513_w1" to="71763553" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":853135513_w1" to="66654719#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-66654719#1" to=":853135513_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="66654719#0" to=":853135513_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":979119480_w0" to="-177688392" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="177688392" to=":979119480_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w0" to="29136063#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="166445405" to=":cluster_104171179_28142770_28298581_28298587_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w1" to="23207363#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="166445407" to=":cluster_104171179_28142770_28298581_28298587_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w2" to="23204862" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4314834#3" to=":cluster_104171179_28142770_28298581_28298587_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_104171179_28142770_28298581_28298587_w3" to="30425847#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="166445412" to=":cluster_104171179_28142770_28298581_28298587_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_c0" to=":cluster_26153648_34043448_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_c1" to=":cluster_26153648_34043448_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_c2" to=":cluster_26153648_34043448_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_w0" to=":cluster_26153648_34043448_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153648_34043448_w0" to="4314834#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23204862" to=":cluster_26153648_34043448_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_w1" to="206498903" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4314834#0" to=":cluster_26153648_34043448_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_w2" to=":cluster_26153648_34043448_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-4304448#1" to=":cluster_26153648_34043448_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153648_34043448_w3" to=":cluster_26153648_34043448_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153648_34043448_w3" to="4304448#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c0" to=":cluster_26153656_34673725_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c1" to=":cluster_26153656_34673725_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c2" to=":cluster_26153656_34673725_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c3" to=":cluster_26153656_34673725_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c4" to=":cluster_26153656_34673725_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_c5" to=":cluster_26153656_34673725_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w0" to=":cluster_26153656_34673725_c5" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_w0" to="23209601#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="30425847#0" to=":cluster_26153656_34673725_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w1" to=":cluster_26153656_34673725_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="8034799#6" to=":cluster_26153656_34673725_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w2" to=":cluster_26153656_34673725_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_w2" to="-8034799#6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w3" to=":cluster_26153656_34673725_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_w3" to="30425847#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23209601#2" to=":cluster_26153656_34673725_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w4" to=":cluster_26153656_34673725_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="25363135#2" to=":cluster_26153656_34673725_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_26153656_34673725_w5" to=":cluster_26153656_34673725_c4" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_26153656_34673725_w5" to="-25363135#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c0" to=":cluster_269964112_269964114_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c1" to=":cluster_269964112_269964114_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c2" to=":cluster_269964112_269964114_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c3" to=":cluster_269964112_269964114_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c4" to=":cluster_269964112_269964114_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_c5" to=":cluster_269964112_269964114_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w0" to=":cluster_269964112_269964114_c5" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="-38167741#1" to=":cluster_269964112_269964114_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w1" to=":cluster_269964112_269964114_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_w1" to="38167741#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w2" to=":cluster_269964112_269964114_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_w2" to="23207363#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="61734682#1" to=":cluster_269964112_269964114_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w3" to=":cluster_269964112_269964114_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="38167738#8" to=":cluster_269964112_269964114_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w4" to=":cluster_269964112_269964114_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_w4" to="-38167738#8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_269964112_269964114_w5" to=":cluster_269964112_269964114_c4" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_269964112_269964114_w5" to="61734682#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23207363#0" to=":cluster_269964112_269964114_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_w0" to="-5563258#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_w0" to="25363167" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_w0" to="5563258#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_270703615_622360014_w0" to="49047248" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5563258#0" to=":cluster_270703615_622360014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-25363167" to=":cluster_270703615_622360014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-5563258#2" to=":cluster_270703615_622360014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-49047248" to=":cluster_270703615_622360014_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_c0" to=":cluster_339975567_43242046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_c1" to=":cluster_339975567_43242046_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_c2" to=":cluster_339975567_43242046_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_c3" to=":cluster_339975567_43242046_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_w0" to=":cluster_339975567_43242046_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_339975567_43242046_w0" to="-5724307" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-38167741#5" to=":cluster_339975567_43242046_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_w1" to=":cluster_339975567_43242046_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_339975567_43242046_w1" to="38167741#5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_w2" to=":cluster_339975567_43242046_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from="38167741#3" to=":cluster_339975567_43242046_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_339975567_43242046_w3" to=":cluster_339975567_43242046_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":cluster_339975567_43242046_w3" to="-38167741#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5724307" to=":cluster_339975567_43242046_w3" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
