<?xml version="1.0" encoding="UTF-8"?>

<!-- built by SUMO netconvert from src/highway.nod.xml and src/highway.edg.xml with options crossings.guess no-turnarounds.except-deadend -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,110.00" convBoundary="0.00,0.00,4500.00,220.00" origBoundary="0.00,-110.00,4500.00,110.00" projParameter="!"/>

    <edge id=":E_0" function="internal">
        <lane id=":E_0_0" index="0" disallow="pedestrian bicycle" speed="3.65" length="4.67" shape="4500.01,108.40 4501.21,109.20 4501.61,110.00 4501.21,110.80 4500.01,111.60"/>
    </edge>
    <edge id=":W_0" function="internal">
        <lane id=":W_0_0" index="0" disallow="pedestrian bicycle" speed="3.65" length="4.67" shape="-0.00,111.60 -1.20,110.80 -1.60,110.00 -1.20,109.20 -0.00,108.40"/>
    </edge>
    <edge id=":eD1_0" function="internal">
        <lane id=":eD1_0_0" index="0" disallow="pedestrian bicycle" speed="23.62" length="15.99" shape="1510.37,98.98 1515.42,98.53 1519.16,97.40 1522.29,95.91 1525.48,94.36"/>
    </edge>
    <edge id=":eD1_1" function="internal">
        <lane id=":eD1_1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="16.06" shape="1510.37,98.98 1526.43,99.00"/>
        <lane id=":eD1_1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="16.06" shape="1510.37,102.18 1526.43,102.20"/>
        <lane id=":eD1_1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="16.06" shape="1510.38,105.38 1526.43,105.40"/>
    </edge>
    <edge id=":eD2_0" function="internal">
        <lane id=":eD2_0_0" index="0" disallow="pedestrian bicycle" speed="23.62" length="16.07" shape="3010.30,99.00 3015.37,98.55 3019.14,97.42 3022.28,95.91 3025.48,94.36"/>
    </edge>
    <edge id=":eD2_1" function="internal">
        <lane id=":eD2_1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="3010.30,99.00 3026.43,99.00"/>
        <lane id=":eD2_1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="3010.30,102.20 3026.43,102.20"/>
        <lane id=":eD2_1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="3010.30,105.40 3026.43,105.40"/>
    </edge>
    <edge id=":eM1_0" function="internal">
        <lane id=":eM1_0_0" index="0" disallow="pedestrian bicycle" speed="23.62" length="16.07" shape="2074.52,94.36 2077.72,95.91 2080.86,97.42 2084.63,98.55 2089.70,99.00"/>
    </edge>
    <edge id=":eM1_1" function="internal">
        <lane id=":eM1_1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="2073.57,99.00 2089.70,99.00"/>
        <lane id=":eM1_1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="2073.57,102.20 2089.70,102.20"/>
        <lane id=":eM1_1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="2073.57,105.40 2089.70,105.40"/>
    </edge>
    <edge id=":eM2_0" function="internal">
        <lane id=":eM2_0_0" index="0" disallow="pedestrian bicycle" speed="23.62" length="15.94" shape="3574.52,94.36 3577.71,95.90 3580.82,97.39 3584.56,98.51 3589.59,98.97"/>
    </edge>
    <edge id=":eM2_1" function="internal">
        <lane id=":eM2_1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="16.00" shape="3573.57,99.00 3589.59,98.97"/>
        <lane id=":eM2_1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="16.00" shape="3573.57,102.20 3589.57,102.17"/>
        <lane id=":eM2_1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="16.00" shape="3573.57,105.40 3589.56,105.37"/>
    </edge>
    <edge id=":n1_0" function="internal">
        <lane id=":n1_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="1872.28,221.60 1860.15,221.60"/>
    </edge>
    <edge id=":n1_1" function="internal">
        <lane id=":n1_1_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="3.59" shape="1871.49,212.54 1868.28,214.16"/>
    </edge>
    <edge id=":n1_2" function="internal">
        <lane id=":n1_2_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="15.09" shape="1871.49,212.54 1868.80,214.79 1866.82,217.81 1864.34,220.46 1860.15,221.60"/>
    </edge>
    <edge id=":n1_4" function="internal">
        <lane id=":n1_4_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="12.24" shape="1868.28,214.16 1866.41,215.10 1864.85,216.94 1866.80,218.03 1872.28,218.40"/>
    </edge>
    <edge id=":n1_3" function="internal">
        <lane id=":n1_3_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="1860.15,218.40 1872.28,218.40"/>
    </edge>
    <edge id=":n1_c0" function="crossing" crossingEdges="n1z n1z-">
        <lane id=":n1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1870.28,216.80 1870.28,223.20" outlineShape="1872.28,216.70 1872.28,223.30 1868.28,225.20 1872.28,225.20 1872.28,223.20 1868.28,223.20 1868.28,216.80 1869.24,215.56 1868.91,216.10 1869.30,216.49 1870.42,216.72"/>
    </edge>
    <edge id=":n1_c1" function="crossing" crossingEdges="xw1">
        <lane id=":n1_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="1869.02,211.86 1870.28,214.80" outlineShape="1870.86,211.07 1872.12,214.01 1870.32,214.86 1869.24,215.56 1868.91,216.10 1869.30,216.49 1869.42,216.52 1868.44,215.59 1867.18,212.65 1867.07,212.39 1860.15,214.80 1860.15,216.80 1862.66,216.54 1864.39,215.85 1865.69,214.83 1866.95,213.62 1868.55,212.33"/>
    </edge>
    <edge id=":n1_c2" function="crossing" crossingEdges="n1m- n1m">
        <lane id=":n1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1862.15,223.20 1862.15,216.80" outlineShape="1860.15,223.30 1860.15,216.70 1862.66,216.54 1864.15,215.94 1864.15,223.20"/>
    </edge>
    <edge id=":n1_w0" function="walkingarea">
        <lane id=":n1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="1864.15,223.20 1860.15,223.20 1860.15,225.20 1872.28,225.20 1872.28,223.20 1868.28,223.20"/>
    </edge>
    <edge id=":n1_w1" function="walkingarea">
        <lane id=":n1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="1872.28,216.80 1872.28,214.80 1872.12,214.01 1870.32,214.86 1869.24,215.56 1868.91,216.10 1869.30,216.49 1870.42,216.72"/>
    </edge>
    <edge id=":n1_w2" function="walkingarea">
        <lane id=":n1_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="1870.86,211.07 1860.15,214.80 1860.15,216.80 1862.66,216.54 1864.39,215.85 1865.69,214.83 1866.95,213.62 1868.55,212.33"/>
    </edge>
    <edge id=":n1b_0" function="internal">
        <lane id=":n1b_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="1739.85,221.60 1727.72,221.60"/>
    </edge>
    <edge id=":n1b_1" function="internal">
        <lane id=":n1b_1_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="2.79" shape="1739.85,221.60 1737.16,220.87"/>
    </edge>
    <edge id=":n1b_4" function="internal">
        <lane id=":n1b_4_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="12.30" shape="1737.16,220.87 1735.66,220.46 1733.18,217.81 1731.20,214.79 1728.51,212.54"/>
    </edge>
    <edge id=":n1b_2" function="internal">
        <lane id=":n1b_2_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="2.72" shape="1727.72,218.40 1730.43,218.22"/>
    </edge>
    <edge id=":n1b_3" function="internal">
        <lane id=":n1b_3_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="1727.72,218.40 1739.85,218.40"/>
    </edge>
    <edge id=":n1b_5" function="internal">
        <lane id=":n1b_5_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="13.12" shape="1730.43,218.22 1733.20,218.03 1735.15,216.94 1733.59,215.10 1728.51,212.54"/>
    </edge>
    <edge id=":n1b_c0" function="crossing" crossingEdges="n1m n1m-">
        <lane id=":n1b_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1737.85,216.80 1737.85,223.20" outlineShape="1739.85,216.70 1739.85,223.30 1735.85,223.20 1735.85,215.94 1737.34,216.54"/>
    </edge>
    <edge id=":n1b_c1" function="crossing" crossingEdges="iw1">
        <lane id=":n1b_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="1729.72,214.80 1730.98,211.86" outlineShape="1727.88,214.01 1729.14,211.07 1732.93,212.39 1729.14,211.07 1732.82,212.65 1731.56,215.59 1730.58,216.52 1730.70,216.49 1731.09,216.10 1730.76,215.56 1729.68,214.86"/>
    </edge>
    <edge id=":n1b_c2" function="crossing" crossingEdges="n1a- n1a">
        <lane id=":n1b_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1729.72,223.20 1729.72,216.80" outlineShape="1727.72,223.30 1727.72,216.70 1729.58,216.72 1730.70,216.49 1731.09,216.10 1730.76,215.56 1731.72,216.80 1731.72,223.20"/>
    </edge>
    <edge id=":n1b_w0" function="walkingarea">
        <lane id=":n1b_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="1731.72,223.20 1727.72,223.20 1727.72,225.20 1739.85,225.20 1739.85,223.20 1735.85,223.20"/>
    </edge>
    <edge id=":n1b_w1" function="walkingarea">
        <lane id=":n1b_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="1739.85,216.80 1739.85,214.80 1729.14,211.07 1731.45,212.33 1733.05,213.62 1734.31,214.83 1735.61,215.85 1737.34,216.54"/>
    </edge>
    <edge id=":n1b_w2" function="walkingarea">
        <lane id=":n1b_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="1727.88,214.01 1727.72,214.80 1727.72,216.80 1729.58,216.72 1730.70,216.49 1731.09,216.10 1730.76,215.56 1729.68,214.86"/>
    </edge>
    <edge id=":n1e_0" function="internal">
        <lane id=":n1e_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="2200.00,218.40 2201.20,219.20 2201.60,220.00 2201.20,220.80 2200.00,221.60"/>
    </edge>
    <edge id=":n1e_w0" function="walkingarea">
        <lane id=":n1e_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="2200.00,223.20 2200.00,225.20 2200.00,214.80 2200.00,216.80"/>
    </edge>
    <edge id=":n1w_0" function="internal">
        <lane id=":n1w_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1400.00,221.60 1398.80,220.80 1398.40,220.00 1398.80,219.20 1400.00,218.40"/>
    </edge>
    <edge id=":n1w_w0" function="walkingarea">
        <lane id=":n1w_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1400.00,216.80 1400.00,214.80 1400.00,225.20 1400.00,223.20"/>
    </edge>
    <edge id=":n2_0" function="internal">
        <lane id=":n2_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="3372.28,221.60 3360.15,221.60"/>
    </edge>
    <edge id=":n2_1" function="internal">
        <lane id=":n2_1_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="3.59" shape="3371.49,212.54 3368.28,214.16"/>
    </edge>
    <edge id=":n2_2" function="internal">
        <lane id=":n2_2_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="15.09" shape="3371.49,212.54 3368.80,214.79 3366.82,217.81 3364.34,220.46 3360.15,221.60"/>
    </edge>
    <edge id=":n2_4" function="internal">
        <lane id=":n2_4_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="12.24" shape="3368.28,214.16 3366.41,215.10 3364.85,216.94 3366.80,218.03 3372.28,218.40"/>
    </edge>
    <edge id=":n2_3" function="internal">
        <lane id=":n2_3_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="3360.15,218.40 3372.28,218.40"/>
    </edge>
    <edge id=":n2_c0" function="crossing" crossingEdges="n2z n2z-">
        <lane id=":n2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3370.28,216.80 3370.28,223.20" outlineShape="3372.28,216.70 3372.28,223.30 3368.28,225.20 3372.28,225.20 3372.28,223.20 3368.28,223.20 3368.28,216.80 3369.24,215.56 3368.91,216.10 3369.30,216.49 3370.42,216.72"/>
    </edge>
    <edge id=":n2_c1" function="crossing" crossingEdges="xw2">
        <lane id=":n2_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="3369.02,211.86 3370.28,214.80" outlineShape="3370.86,211.07 3372.12,214.01 3370.32,214.86 3369.24,215.56 3368.91,216.10 3369.30,216.49 3369.42,216.52 3368.44,215.59 3367.18,212.65 3367.07,212.39 3360.15,214.80 3360.15,216.80 3362.66,216.54 3364.39,215.85 3365.69,214.83 3366.95,213.62 3368.55,212.33"/>
    </edge>
    <edge id=":n2_c2" function="crossing" crossingEdges="n2m- n2m">
        <lane id=":n2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3362.15,223.20 3362.15,216.80" outlineShape="3360.15,223.30 3360.15,216.70 3362.66,216.54 3364.15,215.94 3364.15,223.20"/>
    </edge>
    <edge id=":n2_w0" function="walkingarea">
        <lane id=":n2_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="3364.15,223.20 3360.15,223.20 3360.15,225.20 3372.28,225.20 3372.28,223.20 3368.28,223.20"/>
    </edge>
    <edge id=":n2_w1" function="walkingarea">
        <lane id=":n2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="3372.28,216.80 3372.28,214.80 3372.12,214.01 3370.32,214.86 3369.24,215.56 3368.91,216.10 3369.30,216.49 3370.42,216.72"/>
    </edge>
    <edge id=":n2_w2" function="walkingarea">
        <lane id=":n2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="3370.86,211.07 3360.15,214.80 3360.15,216.80 3362.66,216.54 3364.39,215.85 3365.69,214.83 3366.95,213.62 3368.55,212.33"/>
    </edge>
    <edge id=":n2b_0" function="internal">
        <lane id=":n2b_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="3239.85,221.60 3227.72,221.60"/>
    </edge>
    <edge id=":n2b_1" function="internal">
        <lane id=":n2b_1_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="2.79" shape="3239.85,221.60 3237.16,220.87"/>
    </edge>
    <edge id=":n2b_4" function="internal">
        <lane id=":n2b_4_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="12.30" shape="3237.16,220.87 3235.66,220.46 3233.18,217.81 3231.20,214.79 3228.51,212.54"/>
    </edge>
    <edge id=":n2b_2" function="internal">
        <lane id=":n2b_2_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="2.72" shape="3227.72,218.40 3230.43,218.22"/>
    </edge>
    <edge id=":n2b_3" function="internal">
        <lane id=":n2b_3_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="3227.72,218.40 3239.85,218.40"/>
    </edge>
    <edge id=":n2b_5" function="internal">
        <lane id=":n2b_5_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="13.12" shape="3230.43,218.22 3233.20,218.03 3235.15,216.94 3233.59,215.10 3228.51,212.54"/>
    </edge>
    <edge id=":n2b_c0" function="crossing" crossingEdges="n2m n2m-">
        <lane id=":n2b_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3237.85,216.80 3237.85,223.20" outlineShape="3239.85,216.70 3239.85,223.30 3235.85,223.20 3235.85,215.94 3237.34,216.54"/>
    </edge>
    <edge id=":n2b_c1" function="crossing" crossingEdges="iw2">
        <lane id=":n2b_c1_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="3229.72,214.80 3230.98,211.86" outlineShape="3227.88,214.01 3229.14,211.07 3232.93,212.39 3229.14,211.07 3232.82,212.65 3231.56,215.59 3230.58,216.52 3230.70,216.49 3231.09,216.10 3230.76,215.56 3229.68,214.86"/>
    </edge>
    <edge id=":n2b_c2" function="crossing" crossingEdges="n2a- n2a">
        <lane id=":n2b_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3229.72,223.20 3229.72,216.80" outlineShape="3227.72,223.30 3227.72,216.70 3229.58,216.72 3230.70,216.49 3231.09,216.10 3230.76,215.56 3231.72,216.80 3231.72,223.20"/>
    </edge>
    <edge id=":n2b_w0" function="walkingarea">
        <lane id=":n2b_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="3231.72,223.20 3227.72,223.20 3227.72,225.20 3239.85,225.20 3239.85,223.20 3235.85,223.20"/>
    </edge>
    <edge id=":n2b_w1" function="walkingarea">
        <lane id=":n2b_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="3239.85,216.80 3239.85,214.80 3229.14,211.07 3231.45,212.33 3233.05,213.62 3234.31,214.83 3235.61,215.85 3237.34,216.54"/>
    </edge>
    <edge id=":n2b_w2" function="walkingarea">
        <lane id=":n2b_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="3227.88,214.01 3227.72,214.80 3227.72,216.80 3229.58,216.72 3230.70,216.49 3231.09,216.10 3230.76,215.56 3229.68,214.86"/>
    </edge>
    <edge id=":n2e_0" function="internal">
        <lane id=":n2e_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="3700.00,218.40 3701.20,219.20 3701.60,220.00 3701.20,220.80 3700.00,221.60"/>
    </edge>
    <edge id=":n2e_w0" function="walkingarea">
        <lane id=":n2e_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="3700.00,223.20 3700.00,225.20 3700.00,214.80 3700.00,216.80"/>
    </edge>
    <edge id=":n2w_0" function="internal">
        <lane id=":n2w_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="2900.00,221.60 2898.80,220.80 2898.40,220.00 2898.80,219.20 2900.00,218.40"/>
    </edge>
    <edge id=":n2w_w0" function="walkingarea">
        <lane id=":n2w_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="2900.00,216.80 2900.00,214.80 2900.00,225.20 2900.00,223.20"/>
    </edge>
    <edge id=":s1_0" function="internal">
        <lane id=":s1_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="1739.85,1.60 1727.72,1.60"/>
    </edge>
    <edge id=":s1_1" function="internal">
        <lane id=":s1_1_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="1727.72,-1.60 1739.85,-1.60"/>
    </edge>
    <edge id=":s1_2" function="internal">
        <lane id=":s1_2_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="3.59" shape="1728.51,7.46 1731.72,5.84"/>
    </edge>
    <edge id=":s1_3" function="internal">
        <lane id=":s1_3_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="15.09" shape="1728.51,7.46 1731.20,5.21 1733.18,2.19 1735.66,-0.46 1739.85,-1.60"/>
    </edge>
    <edge id=":s1_4" function="internal">
        <lane id=":s1_4_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="12.24" shape="1731.72,5.84 1733.59,4.90 1735.15,3.06 1733.20,1.97 1727.72,1.60"/>
    </edge>
    <edge id=":s1_c0" function="crossing" crossingEdges="s1m s1m-">
        <lane id=":s1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1737.85,-3.20 1737.85,3.20" outlineShape="1739.85,-3.20 1739.85,3.30 1739.85,3.20 1737.34,3.46 1735.85,4.06 1735.85,-3.20"/>
    </edge>
    <edge id=":s1_c1" function="crossing" crossingEdges="s1a- s1a">
        <lane id=":s1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1729.72,3.20 1729.72,-3.20" outlineShape="1727.72,3.20 1727.72,-3.20 1731.72,-5.20 1727.72,-5.20 1727.72,-3.20 1731.72,-3.20 1731.72,3.20 1730.76,4.44 1731.09,3.90 1730.70,3.51 1729.58,3.28"/>
    </edge>
    <edge id=":s1_c2" function="crossing" crossingEdges="xe1">
        <lane id=":s1_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="1730.98,8.14 1729.72,5.20" outlineShape="1729.14,8.93 1727.88,5.99 1729.68,5.14 1730.76,4.44 1731.09,3.90 1730.70,3.51 1730.58,3.48 1731.56,4.41 1732.82,7.35 1732.93,7.61 1739.85,5.20 1739.85,3.20 1737.34,3.46 1735.61,4.15 1734.31,5.17 1733.05,6.38 1731.45,7.67"/>
    </edge>
    <edge id=":s1_w0" function="walkingarea">
        <lane id=":s1_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="1729.14,8.93 1739.85,5.20 1739.85,3.20 1737.34,3.46 1735.61,4.15 1734.31,5.17 1733.05,6.38 1731.45,7.67"/>
    </edge>
    <edge id=":s1_w1" function="walkingarea">
        <lane id=":s1_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="1735.85,-3.20 1739.85,-3.20 1739.85,-5.20 1727.72,-5.20 1727.72,-3.20 1731.72,-3.20"/>
    </edge>
    <edge id=":s1_w2" function="walkingarea">
        <lane id=":s1_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="1727.72,3.20 1727.72,5.20 1727.88,5.99 1729.68,5.14 1730.76,4.44 1731.09,3.90 1730.70,3.51 1729.58,3.28"/>
    </edge>
    <edge id=":s1b_0" function="internal">
        <lane id=":s1b_0_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="2.72" shape="1872.28,1.60 1869.57,1.78"/>
    </edge>
    <edge id=":s1b_1" function="internal">
        <lane id=":s1b_1_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="1872.28,1.60 1860.15,1.60"/>
    </edge>
    <edge id=":s1b_4" function="internal">
        <lane id=":s1b_4_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="13.12" shape="1869.57,1.78 1866.80,1.97 1864.85,3.06 1866.41,4.90 1871.49,7.46"/>
    </edge>
    <edge id=":s1b_2" function="internal">
        <lane id=":s1b_2_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="1860.15,-1.60 1872.28,-1.60"/>
    </edge>
    <edge id=":s1b_3" function="internal">
        <lane id=":s1b_3_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="2.79" shape="1860.15,-1.60 1862.84,-0.87"/>
    </edge>
    <edge id=":s1b_5" function="internal">
        <lane id=":s1b_5_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="12.30" shape="1862.84,-0.87 1864.34,-0.46 1866.82,2.19 1868.80,5.21 1871.49,7.46"/>
    </edge>
    <edge id=":s1b_c0" function="crossing" crossingEdges="ie1">
        <lane id=":s1b_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="1870.28,5.20 1869.02,8.14" outlineShape="1872.12,5.99 1870.86,8.93 1867.07,7.61 1870.86,8.93 1867.18,7.35 1868.44,4.41 1869.42,3.48 1869.30,3.51 1868.91,3.90 1869.24,4.44 1870.32,5.14"/>
    </edge>
    <edge id=":s1b_c1" function="crossing" crossingEdges="s1z s1z-">
        <lane id=":s1b_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1870.28,-3.20 1870.28,3.20" outlineShape="1872.28,-3.20 1872.28,3.20 1870.42,3.28 1869.30,3.51 1868.91,3.90 1869.24,4.44 1868.28,3.20 1868.28,-3.20"/>
    </edge>
    <edge id=":s1b_c2" function="crossing" crossingEdges="s1m- s1m">
        <lane id=":s1b_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1862.15,3.20 1862.15,-3.20" outlineShape="1860.15,3.20 1860.15,-3.20 1864.15,-3.20 1864.15,4.06 1862.66,3.46"/>
    </edge>
    <edge id=":s1b_w0" function="walkingarea">
        <lane id=":s1b_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="1872.12,5.99 1872.28,5.20 1872.28,3.20 1870.42,3.28 1869.30,3.51 1868.91,3.90 1869.24,4.44 1870.32,5.14"/>
    </edge>
    <edge id=":s1b_w1" function="walkingarea">
        <lane id=":s1b_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="1868.28,-3.20 1872.28,-3.20 1872.28,-5.20 1860.15,-5.20 1860.15,-3.20 1864.15,-3.20"/>
    </edge>
    <edge id=":s1b_w2" function="walkingarea">
        <lane id=":s1b_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="1860.15,3.20 1860.15,5.20 1870.86,8.93 1868.55,7.67 1866.95,6.38 1865.69,5.17 1864.39,4.15 1862.66,3.46"/>
    </edge>
    <edge id=":s1e_0" function="internal">
        <lane id=":s1e_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="2200.00,-1.60 2201.20,-0.80 2201.60,0.00 2201.20,0.80 2200.00,1.60"/>
    </edge>
    <edge id=":s1e_w0" function="walkingarea">
        <lane id=":s1e_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="2200.00,3.20 2200.00,5.20 2200.00,-5.20 2200.00,-3.20"/>
    </edge>
    <edge id=":s1w_0" function="internal">
        <lane id=":s1w_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="1400.00,1.60 1398.80,0.80 1398.40,0.00 1398.80,-0.80 1400.00,-1.60"/>
    </edge>
    <edge id=":s1w_w0" function="walkingarea">
        <lane id=":s1w_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1400.00,-3.20 1400.00,-5.20 1400.00,5.20 1400.00,3.20"/>
    </edge>
    <edge id=":s2_0" function="internal">
        <lane id=":s2_0_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="3239.85,1.60 3227.72,1.60"/>
    </edge>
    <edge id=":s2_1" function="internal">
        <lane id=":s2_1_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="3227.72,-1.60 3239.85,-1.60"/>
    </edge>
    <edge id=":s2_2" function="internal">
        <lane id=":s2_2_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="3.59" shape="3228.51,7.46 3231.72,5.84"/>
    </edge>
    <edge id=":s2_3" function="internal">
        <lane id=":s2_3_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="15.09" shape="3228.51,7.46 3231.20,5.21 3233.18,2.19 3235.66,-0.46 3239.85,-1.60"/>
    </edge>
    <edge id=":s2_4" function="internal">
        <lane id=":s2_4_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="12.24" shape="3231.72,5.84 3233.59,4.90 3235.15,3.06 3233.20,1.97 3227.72,1.60"/>
    </edge>
    <edge id=":s2_c0" function="crossing" crossingEdges="s2m s2m-">
        <lane id=":s2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3237.85,-3.20 3237.85,3.20" outlineShape="3239.85,-3.20 3239.85,3.20 3237.34,3.46 3235.85,4.06 3235.85,-3.20"/>
    </edge>
    <edge id=":s2_c1" function="crossing" crossingEdges="s2a- s2a">
        <lane id=":s2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3229.72,3.20 3229.72,-3.20" outlineShape="3227.72,3.20 3227.72,-3.20 3231.72,-5.20 3227.72,-5.20 3227.72,-3.20 3231.72,-3.20 3231.72,3.20 3230.76,4.44 3231.09,3.90 3230.70,3.51 3229.58,3.28"/>
    </edge>
    <edge id=":s2_c2" function="crossing" crossingEdges="xe2">
        <lane id=":s2_c2_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="3230.98,8.14 3229.72,5.20" outlineShape="3229.14,8.93 3227.88,5.99 3229.68,5.14 3230.76,4.44 3231.09,3.90 3230.70,3.51 3230.58,3.48 3231.56,4.41 3232.82,7.35 3232.93,7.61 3239.85,5.20 3239.85,3.20 3237.34,3.46 3235.61,4.15 3234.31,5.17 3233.05,6.38 3231.45,7.67"/>
    </edge>
    <edge id=":s2_w0" function="walkingarea">
        <lane id=":s2_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="3229.14,8.93 3239.85,5.20 3239.85,3.20 3237.34,3.46 3235.61,4.15 3234.31,5.17 3233.05,6.38 3231.45,7.67"/>
    </edge>
    <edge id=":s2_w1" function="walkingarea">
        <lane id=":s2_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="3235.85,-3.20 3239.85,-3.20 3239.85,-5.20 3227.72,-5.20 3227.72,-3.20 3231.72,-3.20"/>
    </edge>
    <edge id=":s2_w2" function="walkingarea">
        <lane id=":s2_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="3227.72,3.20 3227.72,5.20 3227.88,5.99 3229.68,5.14 3230.76,4.44 3231.09,3.90 3230.70,3.51 3229.58,3.28"/>
    </edge>
    <edge id=":s2b_0" function="internal">
        <lane id=":s2b_0_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="2.72" shape="3372.28,1.60 3369.57,1.78"/>
    </edge>
    <edge id=":s2b_1" function="internal">
        <lane id=":s2b_1_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="3372.28,1.60 3360.15,1.60"/>
    </edge>
    <edge id=":s2b_4" function="internal">
        <lane id=":s2b_4_0" index="0" disallow="pedestrian bicycle" speed="6.29" length="13.12" shape="3369.57,1.78 3366.80,1.97 3364.85,3.06 3366.41,4.90 3371.49,7.46"/>
    </edge>
    <edge id=":s2b_2" function="internal">
        <lane id=":s2b_2_0" index="0" disallow="pedestrian" speed="13.89" length="12.13" shape="3360.15,-1.60 3372.28,-1.60"/>
    </edge>
    <edge id=":s2b_3" function="internal">
        <lane id=":s2b_3_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="2.79" shape="3360.15,-1.60 3362.84,-0.87"/>
    </edge>
    <edge id=":s2b_5" function="internal">
        <lane id=":s2b_5_0" index="0" disallow="pedestrian bicycle" speed="15.28" length="12.30" shape="3362.84,-0.87 3364.34,-0.46 3366.82,2.19 3368.80,5.21 3371.49,7.46"/>
    </edge>
    <edge id=":s2b_c0" function="crossing" crossingEdges="ie2">
        <lane id=":s2b_c0_0" index="0" allow="pedestrian" speed="2.78" length="3.20" width="4.00" shape="3370.28,5.20 3369.02,8.14" outlineShape="3372.12,5.99 3370.86,8.93 3367.07,7.61 3370.86,8.93 3367.18,7.35 3368.44,4.41 3369.42,3.48 3369.30,3.51 3368.91,3.90 3369.24,4.44 3370.32,5.14"/>
    </edge>
    <edge id=":s2b_c1" function="crossing" crossingEdges="s2z s2z-">
        <lane id=":s2b_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3370.28,-3.20 3370.28,3.20" outlineShape="3372.28,-3.20 3372.28,3.30 3372.28,3.20 3370.42,3.28 3369.30,3.51 3368.91,3.90 3369.24,4.44 3368.28,3.20 3368.28,-3.20"/>
    </edge>
    <edge id=":s2b_c2" function="crossing" crossingEdges="s2m- s2m">
        <lane id=":s2b_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="3362.15,3.20 3362.15,-3.20" outlineShape="3360.15,3.20 3360.15,-3.20 3364.15,-3.20 3364.15,4.06 3362.66,3.46"/>
    </edge>
    <edge id=":s2b_w0" function="walkingarea">
        <lane id=":s2b_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.16" width="4.00" shape="3372.12,5.99 3372.28,5.20 3372.28,3.20 3370.42,3.28 3369.30,3.51 3368.91,3.90 3369.24,4.44 3370.32,5.14"/>
    </edge>
    <edge id=":s2b_w1" function="walkingarea">
        <lane id=":s2b_w1_0" index="0" allow="pedestrian" speed="2.78" length="7.52" width="4.00" shape="3368.28,-3.20 3372.28,-3.20 3372.28,-5.20 3360.15,-5.20 3360.15,-3.20 3364.15,-3.20"/>
    </edge>
    <edge id=":s2b_w2" function="walkingarea">
        <lane id=":s2b_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.80" width="4.00" shape="3360.15,3.20 3360.15,5.20 3370.86,8.93 3368.55,7.67 3366.95,6.38 3365.69,5.17 3364.39,4.15 3362.66,3.46"/>
    </edge>
    <edge id=":s2e_0" function="internal">
        <lane id=":s2e_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="3700.00,-1.60 3701.20,-0.80 3701.60,0.00 3701.20,0.80 3700.00,1.60"/>
    </edge>
    <edge id=":s2e_w0" function="walkingarea">
        <lane id=":s2e_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="3700.00,3.20 3700.00,5.20 3700.00,-5.20 3700.00,-3.20"/>
    </edge>
    <edge id=":s2w_0" function="internal">
        <lane id=":s2w_0_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="2900.00,1.60 2898.80,0.80 2898.40,0.00 2898.80,-0.80 2900.00,-1.60"/>
    </edge>
    <edge id=":s2w_w0" function="walkingarea">
        <lane id=":s2w_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="2900.00,-3.20 2900.00,-5.20 2900.00,5.20 2900.00,3.20"/>
    </edge>
    <edge id=":wD1_0" function="internal">
        <lane id=":wD1_0_0" index="0" disallow="pedestrian bicycle" speed="23.62" length="16.07" shape="2089.70,121.00 2084.63,121.45 2080.86,122.58 2077.72,124.09 2074.52,125.64"/>
    </edge>
    <edge id=":wD1_1" function="internal">
        <lane id=":wD1_1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="2089.70,121.00 2073.57,121.00"/>
        <lane id=":wD1_1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="2089.70,117.80 2073.57,117.80"/>
        <lane id=":wD1_1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="2089.70,114.60 2073.57,114.60"/>
    </edge>
    <edge id=":wD2_0" function="internal">
        <lane id=":wD2_0_0" index="0" disallow="pedestrian bicycle" speed="23.62" length="15.94" shape="3589.59,121.03 3584.56,121.49 3580.82,122.61 3577.71,124.10 3574.52,125.64"/>
    </edge>
    <edge id=":wD2_1" function="internal">
        <lane id=":wD2_1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="16.00" shape="3589.59,121.03 3573.57,121.00"/>
        <lane id=":wD2_1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="16.00" shape="3589.57,117.83 3573.57,117.80"/>
        <lane id=":wD2_1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="16.00" shape="3589.56,114.63 3573.57,114.60"/>
    </edge>
    <edge id=":wM1_0" function="internal">
        <lane id=":wM1_0_0" index="0" disallow="pedestrian bicycle" speed="23.62" length="15.99" shape="1525.48,125.64 1522.29,124.09 1519.16,122.60 1515.42,121.47 1510.37,121.02"/>
    </edge>
    <edge id=":wM1_1" function="internal">
        <lane id=":wM1_1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="16.06" shape="1526.43,121.00 1510.37,121.02"/>
        <lane id=":wM1_1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="16.06" shape="1526.43,117.80 1510.37,117.82"/>
        <lane id=":wM1_1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="16.06" shape="1526.43,114.60 1510.38,114.62"/>
    </edge>
    <edge id=":wM2_0" function="internal">
        <lane id=":wM2_0_0" index="0" disallow="pedestrian bicycle" speed="23.62" length="16.07" shape="3025.48,125.64 3022.28,124.09 3019.14,122.58 3015.37,121.45 3010.30,121.00"/>
    </edge>
    <edge id=":wM2_1" function="internal">
        <lane id=":wM2_1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="3026.43,121.00 3010.30,121.00"/>
        <lane id=":wM2_1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="3026.43,117.80 3010.30,117.80"/>
        <lane id=":wM2_1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="16.13" shape="3026.43,114.60 3010.30,114.60"/>
    </edge>

    <edge id="e0" from="W" to="eD1" priority="-1">
        <lane id="e0_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="1510.39" shape="-0.02,102.00 1510.37,98.98"/>
        <lane id="e0_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="1510.39" shape="-0.01,105.20 1510.37,102.18"/>
        <lane id="e0_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="1510.39" shape="-0.00,108.40 1510.38,105.38"/>
    </edge>
    <edge id="e1" from="eD1" to="eM1" priority="-1">
        <lane id="e1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="1526.43,99.00 2073.57,99.00"/>
        <lane id="e1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="1526.43,102.20 2073.57,102.20"/>
        <lane id="e1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="1526.43,105.40 2073.57,105.40"/>
    </edge>
    <edge id="e2" from="eM1" to="eD2" priority="-1">
        <lane id="e2_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="920.59" shape="2089.70,99.00 3010.30,99.00"/>
        <lane id="e2_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="920.59" shape="2089.70,102.20 3010.30,102.20"/>
        <lane id="e2_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="920.59" shape="2089.70,105.40 3010.30,105.40"/>
    </edge>
    <edge id="e3" from="eD2" to="eM2" priority="-1">
        <lane id="e3_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="3026.43,99.00 3573.57,99.00"/>
        <lane id="e3_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="3026.43,102.20 3573.57,102.20"/>
        <lane id="e3_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="3026.43,105.40 3573.57,105.40"/>
    </edge>
    <edge id="e4" from="eM2" to="E" priority="-1">
        <lane id="e4_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="910.45" shape="3589.59,98.97 4500.03,102.00"/>
        <lane id="e4_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="910.45" shape="3589.57,102.17 4500.02,105.20"/>
        <lane id="e4_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="910.45" shape="3589.56,105.37 4500.01,108.40"/>
    </edge>
    <edge id="ie1" from="s1b" to="eM1" priority="-1">
        <lane id="ie1_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="220.85" shape="1871.49,7.46 2074.52,94.36"/>
    </edge>
    <edge id="ie2" from="s2b" to="eM2" priority="-1">
        <lane id="ie2_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="220.85" shape="3371.49,7.46 3574.52,94.36"/>
    </edge>
    <edge id="iw1" from="n1b" to="wM1" priority="-1">
        <lane id="iw1_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="220.85" shape="1728.51,212.54 1525.48,125.64"/>
    </edge>
    <edge id="iw2" from="n2b" to="wM2" priority="-1">
        <lane id="iw2_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="220.85" shape="3228.51,212.54 3025.48,125.64"/>
    </edge>
    <edge id="n1a" from="n1w" to="n1b" priority="-1">
        <lane id="n1a_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="1400.00,215.80 1727.72,215.80"/>
        <lane id="n1a_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="1400.00,218.40 1727.72,218.40"/>
    </edge>
    <edge id="n1a-" from="n1b" to="n1w" priority="-1">
        <lane id="n1a-_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="1727.72,224.20 1400.00,224.20"/>
        <lane id="n1a-_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="1727.72,221.60 1400.00,221.60"/>
    </edge>
    <edge id="n1m" from="n1b" to="n1" priority="-1">
        <lane id="n1m_0" index="0" allow="pedestrian" speed="13.89" length="120.30" width="2.00" shape="1739.85,215.80 1860.15,215.80"/>
        <lane id="n1m_1" index="1" disallow="pedestrian" speed="13.89" length="120.30" shape="1739.85,218.40 1860.15,218.40"/>
    </edge>
    <edge id="n1m-" from="n1" to="n1b" priority="-1">
        <lane id="n1m-_0" index="0" allow="pedestrian" speed="13.89" length="120.30" width="2.00" shape="1860.15,224.20 1739.85,224.20"/>
        <lane id="n1m-_1" index="1" disallow="pedestrian" speed="13.89" length="120.30" shape="1860.15,221.60 1739.85,221.60"/>
    </edge>
    <edge id="n1z" from="n1" to="n1e" priority="-1">
        <lane id="n1z_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="1872.28,215.80 2200.00,215.80"/>
        <lane id="n1z_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="1872.28,218.40 2200.00,218.40"/>
    </edge>
    <edge id="n1z-" from="n1e" to="n1" priority="-1">
        <lane id="n1z-_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="2200.00,224.20 1872.28,224.20"/>
        <lane id="n1z-_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="2200.00,221.60 1872.28,221.60"/>
    </edge>
    <edge id="n2a" from="n2w" to="n2b" priority="-1">
        <lane id="n2a_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="2900.00,215.80 3227.72,215.80"/>
        <lane id="n2a_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="2900.00,218.40 3227.72,218.40"/>
    </edge>
    <edge id="n2a-" from="n2b" to="n2w" priority="-1">
        <lane id="n2a-_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="3227.72,224.20 2900.00,224.20"/>
        <lane id="n2a-_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="3227.72,221.60 2900.00,221.60"/>
    </edge>
    <edge id="n2m" from="n2b" to="n2" priority="-1">
        <lane id="n2m_0" index="0" allow="pedestrian" speed="13.89" length="120.30" width="2.00" shape="3239.85,215.80 3360.15,215.80"/>
        <lane id="n2m_1" index="1" disallow="pedestrian" speed="13.89" length="120.30" shape="3239.85,218.40 3360.15,218.40"/>
    </edge>
    <edge id="n2m-" from="n2" to="n2b" priority="-1">
        <lane id="n2m-_0" index="0" allow="pedestrian" speed="13.89" length="120.30" width="2.00" shape="3360.15,224.20 3239.85,224.20"/>
        <lane id="n2m-_1" index="1" disallow="pedestrian" speed="13.89" length="120.30" shape="3360.15,221.60 3239.85,221.60"/>
    </edge>
    <edge id="n2z" from="n2" to="n2e" priority="-1">
        <lane id="n2z_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="3372.28,215.80 3700.00,215.80"/>
        <lane id="n2z_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="3372.28,218.40 3700.00,218.40"/>
    </edge>
    <edge id="n2z-" from="n2e" to="n2" priority="-1">
        <lane id="n2z-_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="3700.00,224.20 3372.28,224.20"/>
        <lane id="n2z-_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="3700.00,221.60 3372.28,221.60"/>
    </edge>
    <edge id="s1a" from="s1w" to="s1" priority="-1">
        <lane id="s1a_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="1400.00,-4.20 1727.72,-4.20"/>
        <lane id="s1a_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="1400.00,-1.60 1727.72,-1.60"/>
    </edge>
    <edge id="s1a-" from="s1" to="s1w" priority="-1">
        <lane id="s1a-_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="1727.72,4.20 1400.00,4.20"/>
        <lane id="s1a-_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="1727.72,1.60 1400.00,1.60"/>
    </edge>
    <edge id="s1m" from="s1" to="s1b" priority="-1">
        <lane id="s1m_0" index="0" allow="pedestrian" speed="13.89" length="120.30" width="2.00" shape="1739.85,-4.20 1860.15,-4.20"/>
        <lane id="s1m_1" index="1" disallow="pedestrian" speed="13.89" length="120.30" shape="1739.85,-1.60 1860.15,-1.60"/>
    </edge>
    <edge id="s1m-" from="s1b" to="s1" priority="-1">
        <lane id="s1m-_0" index="0" allow="pedestrian" speed="13.89" length="120.30" width="2.00" shape="1860.15,4.20 1739.85,4.20"/>
        <lane id="s1m-_1" index="1" disallow="pedestrian" speed="13.89" length="120.30" shape="1860.15,1.60 1739.85,1.60"/>
    </edge>
    <edge id="s1z" from="s1b" to="s1e" priority="-1">
        <lane id="s1z_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="1872.28,-4.20 2200.00,-4.20"/>
        <lane id="s1z_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="1872.28,-1.60 2200.00,-1.60"/>
    </edge>
    <edge id="s1z-" from="s1e" to="s1b" priority="-1">
        <lane id="s1z-_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="2200.00,4.20 1872.28,4.20"/>
        <lane id="s1z-_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="2200.00,1.60 1872.28,1.60"/>
    </edge>
    <edge id="s2a" from="s2w" to="s2" priority="-1">
        <lane id="s2a_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="2900.00,-4.20 3227.72,-4.20"/>
        <lane id="s2a_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="2900.00,-1.60 3227.72,-1.60"/>
    </edge>
    <edge id="s2a-" from="s2" to="s2w" priority="-1">
        <lane id="s2a-_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="3227.72,4.20 2900.00,4.20"/>
        <lane id="s2a-_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="3227.72,1.60 2900.00,1.60"/>
    </edge>
    <edge id="s2m" from="s2" to="s2b" priority="-1">
        <lane id="s2m_0" index="0" allow="pedestrian" speed="13.89" length="120.30" width="2.00" shape="3239.85,-4.20 3360.15,-4.20"/>
        <lane id="s2m_1" index="1" disallow="pedestrian" speed="13.89" length="120.30" shape="3239.85,-1.60 3360.15,-1.60"/>
    </edge>
    <edge id="s2m-" from="s2b" to="s2" priority="-1">
        <lane id="s2m-_0" index="0" allow="pedestrian" speed="13.89" length="120.30" width="2.00" shape="3360.15,4.20 3239.85,4.20"/>
        <lane id="s2m-_1" index="1" disallow="pedestrian" speed="13.89" length="120.30" shape="3360.15,1.60 3239.85,1.60"/>
    </edge>
    <edge id="s2z" from="s2b" to="s2e" priority="-1">
        <lane id="s2z_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="3372.28,-4.20 3700.00,-4.20"/>
        <lane id="s2z_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="3372.28,-1.60 3700.00,-1.60"/>
    </edge>
    <edge id="s2z-" from="s2e" to="s2b" priority="-1">
        <lane id="s2z-_0" index="0" allow="pedestrian" speed="13.89" length="327.72" width="2.00" shape="3700.00,4.20 3372.28,4.20"/>
        <lane id="s2z-_1" index="1" disallow="pedestrian" speed="13.89" length="327.72" shape="3700.00,1.60 3372.28,1.60"/>
    </edge>
    <edge id="w0" from="E" to="wD2" priority="-1">
        <lane id="w0_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="910.45" shape="4500.03,118.00 3589.59,121.03"/>
        <lane id="w0_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="910.45" shape="4500.02,114.80 3589.57,117.83"/>
        <lane id="w0_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="910.45" shape="4500.01,111.60 3589.56,114.63"/>
    </edge>
    <edge id="w1" from="wD2" to="wM2" priority="-1">
        <lane id="w1_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="3573.57,121.00 3026.43,121.00"/>
        <lane id="w1_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="3573.57,117.80 3026.43,117.80"/>
        <lane id="w1_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="3573.57,114.60 3026.43,114.60"/>
    </edge>
    <edge id="w2" from="wM2" to="wD1" priority="-1">
        <lane id="w2_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="920.59" shape="3010.30,121.00 2089.70,121.00"/>
        <lane id="w2_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="920.59" shape="3010.30,117.80 2089.70,117.80"/>
        <lane id="w2_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="920.59" shape="3010.30,114.60 2089.70,114.60"/>
    </edge>
    <edge id="w3" from="wD1" to="wM1" priority="-1">
        <lane id="w3_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="2073.57,121.00 1526.43,121.00"/>
        <lane id="w3_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="2073.57,117.80 1526.43,117.80"/>
        <lane id="w3_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="547.14" shape="2073.57,114.60 1526.43,114.60"/>
    </edge>
    <edge id="w4" from="wM1" to="W" priority="-1">
        <lane id="w4_0" index="0" disallow="pedestrian bicycle" speed="30.56" length="1510.39" shape="1510.37,121.02 -0.02,118.00"/>
        <lane id="w4_1" index="1" disallow="pedestrian bicycle" speed="30.56" length="1510.39" shape="1510.37,117.82 -0.01,114.80"/>
        <lane id="w4_2" index="2" disallow="pedestrian bicycle" speed="30.56" length="1510.39" shape="1510.38,114.62 -0.00,111.60"/>
    </edge>
    <edge id="xe1" from="eD1" to="s1" priority="-1">
        <lane id="xe1_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="220.85" shape="1525.48,94.36 1728.51,7.46"/>
    </edge>
    <edge id="xe2" from="eD2" to="s2" priority="-1">
        <lane id="xe2_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="220.85" shape="3025.48,94.36 3228.51,7.46"/>
    </edge>
    <edge id="xw1" from="wD1" to="n1" priority="-1">
        <lane id="xw1_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="220.85" shape="2074.52,125.64 1871.49,212.54"/>
    </edge>
    <edge id="xw2" from="wD2" to="n2" priority="-1">
        <lane id="xw2_0" index="0" disallow="pedestrian bicycle" speed="16.67" length="220.85" shape="3574.52,125.64 3371.49,212.54"/>
    </edge>

    <tlLogic id="n1" type="static" programID="0" offset="0">
        <phase duration="31" state="rgGrGrr"/>
        <phase duration="5"  state="rgGrrrr"/>
        <phase duration="4"  state="ryyrrrr"/>
        <phase duration="31" state="GrrGrGr"/>
        <phase duration="5"  state="GrrGrrr"/>
        <phase duration="4"  state="yrryrrr"/>
        <phase duration="5"  state="rrrrGGG"/>
        <phase duration="5"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="n1b" type="static" programID="0" offset="0">
        <phase duration="77" state="GgGGrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="5"  state="rrrrGGG"/>
        <phase duration="5"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="n2" type="static" programID="0" offset="0">
        <phase duration="31" state="rgGrGrr"/>
        <phase duration="5"  state="rgGrrrr"/>
        <phase duration="4"  state="ryyrrrr"/>
        <phase duration="31" state="GrrGrGr"/>
        <phase duration="5"  state="GrrGrrr"/>
        <phase duration="4"  state="yrryrrr"/>
        <phase duration="5"  state="rrrrGGG"/>
        <phase duration="5"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="n2b" type="static" programID="0" offset="0">
        <phase duration="77" state="GgGGrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="5"  state="rrrrGGG"/>
        <phase duration="5"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="s1" type="static" programID="0" offset="0">
        <phase duration="31" state="rrgGrGr"/>
        <phase duration="5"  state="rrgGrrr"/>
        <phase duration="4"  state="rryyrrr"/>
        <phase duration="31" state="GGrrrrG"/>
        <phase duration="5"  state="GGrrrrr"/>
        <phase duration="4"  state="yyrrrrr"/>
        <phase duration="5"  state="rrrrGGG"/>
        <phase duration="5"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="s1b" type="static" programID="0" offset="0">
        <phase duration="77" state="GGGgrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="5"  state="rrrrGGG"/>
        <phase duration="5"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="s2" type="static" programID="0" offset="0">
        <phase duration="31" state="rrgGrGr"/>
        <phase duration="5"  state="rrgGrrr"/>
        <phase duration="4"  state="rryyrrr"/>
        <phase duration="31" state="GGrrrrG"/>
        <phase duration="5"  state="GGrrrrr"/>
        <phase duration="4"  state="yyrrrrr"/>
        <phase duration="5"  state="rrrrGGG"/>
        <phase duration="5"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="s2b" type="static" programID="0" offset="0">
        <phase duration="77" state="GGGgrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="5"  state="rrrrGGG"/>
        <phase duration="5"  state="rrrrrrr"/>
    </tlLogic>

    <junction id="E" type="priority" x="4500.00" y="110.00" incLanes="e4_0 e4_1 e4_2" intLanes=":E_0_0" shape="4500.00,110.00 4500.03,119.60 4500.03,100.40">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="W" type="priority" x="0.00" y="110.00" incLanes="w4_0 w4_1 w4_2" intLanes=":W_0_0" shape="0.00,110.00 -0.02,100.40 -0.02,119.60">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="eD1" type="priority" x="1500.00" y="107.00" incLanes="e0_0 e0_1 e0_2" intLanes=":eD1_0_0 :eD1_1_0 :eD1_1_1 :eD1_1_2" shape="1526.43,107.00 1526.43,97.40 1526.11,95.83 1524.85,92.88 1521.88,94.25 1519.68,95.37 1517.84,96.24 1515.94,96.87 1513.59,97.25 1510.36,97.38 1510.38,106.98">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eD2" type="priority" x="3000.00" y="107.00" incLanes="e2_0 e2_1 e2_2" intLanes=":eD2_0_0 :eD2_1_0 :eD2_1_1 :eD2_1_2" shape="3026.43,107.00 3026.43,97.40 3026.11,95.83 3024.85,92.88 3021.87,94.26 3019.66,95.39 3017.80,96.27 3015.90,96.90 3013.53,97.27 3010.30,97.40 3010.30,107.00">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eM1" type="zipper" x="2100.00" y="107.00" incLanes="ie1_0 e1_0 e1_1 e1_2" intLanes=":eM1_0_0 :eM1_1_0 :eM1_1_1 :eM1_1_2" shape="2089.70,107.00 2089.70,97.40 2086.47,97.27 2084.10,96.90 2082.20,96.27 2080.34,95.39 2078.13,94.26 2075.15,92.88 2073.89,95.83 2073.57,97.40 2073.57,107.00">
        <request index="0" response="0010" foes="0010" cont="0"/>
        <request index="1" response="0001" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="eM2" type="zipper" x="3600.00" y="107.00" incLanes="ie2_0 e3_0 e3_1 e3_2" intLanes=":eM2_0_0 :eM2_1_0 :eM2_1_1 :eM2_1_2" shape="3589.56,106.97 3589.59,97.37 3586.38,97.23 3584.03,96.85 3582.14,96.23 3580.30,95.36 3578.11,94.25 3575.15,92.88 3573.89,95.83 3573.57,97.40 3573.57,107.00">
        <request index="0" response="0010" foes="0010" cont="0"/>
        <request index="1" response="0001" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="n1" type="traffic_light" x="1850.00" y="220.00" incLanes="n1z-_0 n1z-_1 xw1_0 n1m_0 n1m_1 :n1_w1_0 :n1_w2_0 :n1_w0_0" intLanes=":n1_0_0 :n1_4_0 :n1_2_0 :n1_3_0 :n1_c0_0 :n1_c1_0 :n1_c2_0" shape="1872.28,225.20 1872.28,214.80 1872.12,214.01 1870.86,211.07 1868.65,212.12 1867.03,213.03 1865.68,213.77 1864.29,214.33 1862.55,214.68 1860.15,214.80 1860.15,225.20">
        <request index="0" response="1010100" foes="1010100" cont="0"/>
        <request index="1" response="0111000" foes="0111000" cont="1"/>
        <request index="2" response="1100000" foes="1101001" cont="0"/>
        <request index="3" response="1010110" foes="1010110" cont="0"/>
        <request index="4" response="0000000" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000110" cont="0"/>
        <request index="6" response="0000000" foes="0001101" cont="0"/>
    </junction>
    <junction id="n1b" type="traffic_light" x="1750.00" y="220.00" incLanes="n1m-_0 n1m-_1 n1a_0 n1a_1 :n1b_w1_0 :n1b_w2_0 :n1b_w0_0" intLanes=":n1b_0_0 :n1b_4_0 :n1b_5_0 :n1b_3_0 :n1b_c0_0 :n1b_c1_0 :n1b_c2_0" shape="1739.85,225.20 1739.85,214.80 1737.45,214.68 1735.71,214.33 1734.32,213.77 1732.97,213.03 1731.35,212.12 1729.14,211.07 1727.88,214.01 1727.72,214.80 1727.72,225.20">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="0111100" foes="0111100" cont="1"/>
        <request index="2" response="1100000" foes="1100010" cont="1"/>
        <request index="3" response="1010000" foes="1010010" cont="0"/>
        <request index="4" response="0000000" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000110" cont="0"/>
        <request index="6" response="0000000" foes="0001101" cont="0"/>
    </junction>
    <junction id="n1e" type="priority" x="2200.00" y="220.00" incLanes="n1z_0 n1z_1" intLanes=":n1e_0_0" shape="2200.00,220.00 2200.00,214.80 2200.00,220.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n1w" type="priority" x="1400.00" y="220.00" incLanes="n1a-_0 n1a-_1" intLanes=":n1w_0_0" shape="1400.00,220.00 1400.00,225.20 1400.00,220.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n2" type="traffic_light" x="3350.00" y="220.00" incLanes="n2z-_0 n2z-_1 xw2_0 n2m_0 n2m_1 :n2_w1_0 :n2_w2_0 :n2_w0_0" intLanes=":n2_0_0 :n2_4_0 :n2_2_0 :n2_3_0 :n2_c0_0 :n2_c1_0 :n2_c2_0" shape="3372.28,225.20 3372.28,214.80 3372.12,214.01 3370.86,211.07 3368.65,212.12 3367.03,213.03 3365.68,213.77 3364.29,214.33 3362.55,214.68 3360.15,214.80 3360.15,225.20">
        <request index="0" response="1010100" foes="1010100" cont="0"/>
        <request index="1" response="0111000" foes="0111000" cont="1"/>
        <request index="2" response="1100000" foes="1101001" cont="0"/>
        <request index="3" response="1010110" foes="1010110" cont="0"/>
        <request index="4" response="0000000" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000110" cont="0"/>
        <request index="6" response="0000000" foes="0001101" cont="0"/>
    </junction>
    <junction id="n2b" type="traffic_light" x="3250.00" y="220.00" incLanes="n2m-_0 n2m-_1 n2a_0 n2a_1 :n2b_w1_0 :n2b_w2_0 :n2b_w0_0" intLanes=":n2b_0_0 :n2b_4_0 :n2b_5_0 :n2b_3_0 :n2b_c0_0 :n2b_c1_0 :n2b_c2_0" shape="3239.85,225.20 3239.85,214.80 3237.45,214.68 3235.71,214.33 3234.32,213.77 3232.97,213.03 3231.35,212.12 3229.14,211.07 3227.88,214.01 3227.72,214.80 3227.72,225.20">
        <request index="0" response="1010000" foes="1010000" cont="0"/>
        <request index="1" response="0111100" foes="0111100" cont="1"/>
        <request index="2" response="1100000" foes="1100010" cont="1"/>
        <request index="3" response="1010000" foes="1010010" cont="0"/>
        <request index="4" response="0000000" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000110" cont="0"/>
        <request index="6" response="0000000" foes="0001101" cont="0"/>
    </junction>
    <junction id="n2e" type="priority" x="3700.00" y="220.00" incLanes="n2z_0 n2z_1" intLanes=":n2e_0_0" shape="3700.00,220.00 3700.00,214.80 3700.00,220.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="n2w" type="priority" x="2900.00" y="220.00" incLanes="n2a-_0 n2a-_1" intLanes=":n2w_0_0" shape="2900.00,220.00 2900.00,225.20 2900.00,220.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s1" type="traffic_light" x="1750.00" y="0.00" incLanes="s1m-_0 s1m-_1 s1a_0 s1a_1 xe1_0 :s1_w1_0 :s1_w2_0 :s1_w0_0" intLanes=":s1_0_0 :s1_1_0 :s1_4_0 :s1_3_0 :s1_c0_0 :s1_c1_0 :s1_c2_0" shape="1739.85,5.20 1739.85,-5.20 1727.72,-5.20 1727.72,5.20 1727.88,5.99 1729.14,8.93 1731.35,7.88 1732.97,6.97 1734.32,6.23 1735.71,5.67 1737.45,5.32">
        <request index="0" response="0111100" foes="0111100" cont="0"/>
        <request index="1" response="0111000" foes="0111000" cont="0"/>
        <request index="2" response="1100001" foes="1100001" cont="1"/>
        <request index="3" response="1010000" foes="1010011" cont="0"/>
        <request index="4" response="0000000" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000111" cont="0"/>
        <request index="6" response="0000000" foes="0001100" cont="0"/>
    </junction>
    <junction id="s1b" type="traffic_light" x="1850.00" y="0.00" incLanes="s1z-_0 s1z-_1 s1m_0 s1m_1 :s1b_w0_0 :s1b_w1_0 :s1b_w2_0" intLanes=":s1b_4_0 :s1b_1_0 :s1b_2_0 :s1b_5_0 :s1b_c0_0 :s1b_c1_0 :s1b_c2_0" shape="1870.86,8.93 1872.12,5.99 1872.28,5.20 1872.28,-5.20 1860.15,-5.20 1860.15,5.20 1862.55,5.32 1864.29,5.67 1865.68,6.23 1867.03,6.97 1868.65,7.88">
        <request index="0" response="0110000" foes="0111000" cont="1"/>
        <request index="1" response="1100000" foes="1101000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1010011" foes="1010011" cont="1"/>
        <request index="4" response="0000000" foes="0001001" cont="0"/>
        <request index="5" response="0000000" foes="0000111" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="s1e" type="priority" x="2200.00" y="0.00" incLanes="s1z_0 s1z_1" intLanes=":s1e_0_0" shape="2200.00,0.00 2200.00,-5.20 2200.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s1w" type="priority" x="1400.00" y="0.00" incLanes="s1a-_0 s1a-_1" intLanes=":s1w_0_0" shape="1400.00,0.00 1400.00,5.20 1400.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s2" type="traffic_light" x="3250.00" y="0.00" incLanes="s2m-_0 s2m-_1 s2a_0 s2a_1 xe2_0 :s2_w1_0 :s2_w2_0 :s2_w0_0" intLanes=":s2_0_0 :s2_1_0 :s2_4_0 :s2_3_0 :s2_c0_0 :s2_c1_0 :s2_c2_0" shape="3239.85,5.20 3239.85,-5.20 3227.72,-5.20 3227.72,5.20 3227.88,5.99 3229.14,8.93 3231.35,7.88 3232.97,6.97 3234.32,6.23 3235.71,5.67 3237.45,5.32">
        <request index="0" response="0111100" foes="0111100" cont="0"/>
        <request index="1" response="0111000" foes="0111000" cont="0"/>
        <request index="2" response="1100001" foes="1100001" cont="1"/>
        <request index="3" response="1010000" foes="1010011" cont="0"/>
        <request index="4" response="0000000" foes="0001011" cont="0"/>
        <request index="5" response="0000000" foes="0000111" cont="0"/>
        <request index="6" response="0000000" foes="0001100" cont="0"/>
    </junction>
    <junction id="s2b" type="traffic_light" x="3350.00" y="0.00" incLanes="s2z-_0 s2z-_1 s2m_0 s2m_1 :s2b_w0_0 :s2b_w1_0 :s2b_w2_0" intLanes=":s2b_4_0 :s2b_1_0 :s2b_2_0 :s2b_5_0 :s2b_c0_0 :s2b_c1_0 :s2b_c2_0" shape="3370.86,8.93 3372.12,5.99 3372.28,5.20 3372.28,-5.20 3360.15,-5.20 3360.15,5.20 3362.55,5.32 3364.29,5.67 3365.68,6.23 3367.03,6.97 3368.65,7.88">
        <request index="0" response="0110000" foes="0111000" cont="1"/>
        <request index="1" response="1100000" foes="1101000" cont="0"/>
        <request index="2" response="1100000" foes="1100000" cont="0"/>
        <request index="3" response="1010011" foes="1010011" cont="1"/>
        <request index="4" response="0000000" foes="0001001" cont="0"/>
        <request index="5" response="0000000" foes="0000111" cont="0"/>
        <request index="6" response="0000000" foes="0001110" cont="0"/>
    </junction>
    <junction id="s2e" type="priority" x="3700.00" y="0.00" incLanes="s2z_0 s2z_1" intLanes=":s2e_0_0" shape="3700.00,0.00 3700.00,-5.20 3700.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="s2w" type="priority" x="2900.00" y="0.00" incLanes="s2a-_0 s2a-_1" intLanes=":s2w_0_0" shape="2900.00,0.00 2900.00,5.20 2900.00,0.00">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="wD1" type="priority" x="2100.00" y="113.00" incLanes="w2_0 w2_1 w2_2" intLanes=":wD1_0_0 :wD1_1_0 :wD1_1_1 :wD1_1_2" shape="2089.70,122.60 2089.70,113.00 2073.57,113.00 2073.57,122.60 2073.89,124.17 2075.15,127.12 2078.13,125.74 2080.34,124.61 2082.20,123.73 2084.10,123.10 2086.47,122.73">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wD2" type="priority" x="3600.00" y="113.00" incLanes="w0_0 w0_1 w0_2" intLanes=":wD2_0_0 :wD2_1_0 :wD2_1_1 :wD2_1_2" shape="3589.59,122.63 3589.56,113.03 3573.57,113.00 3573.57,122.60 3573.89,124.17 3575.15,127.12 3578.11,125.75 3580.30,124.64 3582.14,123.77 3584.03,123.15 3586.38,122.77">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wM1" type="zipper" x="1500.00" y="113.00" incLanes="iw1_0 w3_0 w3_1 w3_2" intLanes=":wM1_0_0 :wM1_1_0 :wM1_1_1 :wM1_1_2" shape="1524.85,127.12 1526.11,124.17 1526.43,122.60 1526.43,113.00 1510.38,113.02 1510.36,122.62 1513.59,122.75 1515.94,123.13 1517.84,123.76 1519.68,124.63 1521.88,125.75">
        <request index="0" response="0010" foes="0010" cont="0"/>
        <request index="1" response="0001" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="wM2" type="zipper" x="3000.00" y="113.00" incLanes="iw2_0 w1_0 w1_1 w1_2" intLanes=":wM2_0_0 :wM2_1_0 :wM2_1_1 :wM2_1_2" shape="3024.85,127.12 3026.11,124.17 3026.43,122.60 3026.43,113.00 3010.30,113.00 3010.30,122.60 3013.53,122.73 3015.90,123.10 3017.80,123.73 3019.66,124.61 3021.87,125.74">
        <request index="0" response="0010" foes="0010" cont="0"/>
        <request index="1" response="0001" foes="0001" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":n1_4_0" type="internal" x="1868.28" y="214.16" incLanes=":n1_1_0" intLanes=":n1_3_0 :n1_c0_0 :n1_c1_0"/>
    <junction id=":n1b_4_0" type="internal" x="1737.16" y="220.87" incLanes=":n1b_1_0 n1a_1" intLanes=":n1b_2_0 :n1b_3_0 :n1b_c0_0 :n1b_c1_0"/>
    <junction id=":n1b_5_0" type="internal" x="1730.43" y="218.22" incLanes=":n1b_2_0" intLanes=":n1b_1_0 :n1b_c1_0 :n1b_c2_0"/>
    <junction id=":n2_4_0" type="internal" x="3368.28" y="214.16" incLanes=":n2_1_0" intLanes=":n2_3_0 :n2_c0_0 :n2_c1_0"/>
    <junction id=":n2b_4_0" type="internal" x="3237.16" y="220.87" incLanes=":n2b_1_0 n2a_1" intLanes=":n2b_2_0 :n2b_3_0 :n2b_c0_0 :n2b_c1_0"/>
    <junction id=":n2b_5_0" type="internal" x="3230.43" y="218.22" incLanes=":n2b_2_0" intLanes=":n2b_1_0 :n2b_c1_0 :n2b_c2_0"/>
    <junction id=":s1_4_0" type="internal" x="1731.72" y="5.84" incLanes=":s1_2_0" intLanes=":s1_0_0 :s1_c1_0 :s1_c2_0"/>
    <junction id=":s1b_4_0" type="internal" x="1869.57" y="1.78" incLanes=":s1b_0_0" intLanes=":s1b_3_0 :s1b_c0_0 :s1b_c1_0"/>
    <junction id=":s1b_5_0" type="internal" x="1862.84" y="-0.87" incLanes=":s1b_3_0 s1z-_1" intLanes=":s1b_0_0 :s1b_1_0 :s1b_c0_0 :s1b_c2_0"/>
    <junction id=":s2_4_0" type="internal" x="3231.72" y="5.84" incLanes=":s2_2_0" intLanes=":s2_0_0 :s2_c1_0 :s2_c2_0"/>
    <junction id=":s2b_4_0" type="internal" x="3369.57" y="1.78" incLanes=":s2b_0_0" intLanes=":s2b_3_0 :s2b_c0_0 :s2b_c1_0"/>
    <junction id=":s2b_5_0" type="internal" x="3362.84" y="-0.87" incLanes=":s2b_3_0 s2z-_1" intLanes=":s2b_0_0 :s2b_1_0 :s2b_c0_0 :s2b_c2_0"/>

    <connection from="e0" to="xe1" fromLane="0" toLane="0" via=":eD1_0_0" dir="R" state="M"/>
    <connection from="e0" to="e1" fromLane="0" toLane="0" via=":eD1_1_0" dir="s" state="M"/>
    <connection from="e0" to="e1" fromLane="1" toLane="1" via=":eD1_1_1" dir="s" state="M"/>
    <connection from="e0" to="e1" fromLane="2" toLane="2" via=":eD1_1_2" dir="s" state="M"/>
    <connection from="e1" to="e2" fromLane="0" toLane="0" via=":eM1_1_0" dir="s" state="Z"/>
    <connection from="e1" to="e2" fromLane="1" toLane="1" via=":eM1_1_1" dir="s" state="M"/>
    <connection from="e1" to="e2" fromLane="2" toLane="2" via=":eM1_1_2" dir="s" state="M"/>
    <connection from="e2" to="xe2" fromLane="0" toLane="0" via=":eD2_0_0" dir="R" state="M"/>
    <connection from="e2" to="e3" fromLane="0" toLane="0" via=":eD2_1_0" dir="s" state="M"/>
    <connection from="e2" to="e3" fromLane="1" toLane="1" via=":eD2_1_1" dir="s" state="M"/>
    <connection from="e2" to="e3" fromLane="2" toLane="2" via=":eD2_1_2" dir="s" state="M"/>
    <connection from="e3" to="e4" fromLane="0" toLane="0" via=":eM2_1_0" dir="s" state="Z"/>
    <connection from="e3" to="e4" fromLane="1" toLane="1" via=":eM2_1_1" dir="s" state="M"/>
    <connection from="e3" to="e4" fromLane="2" toLane="2" via=":eM2_1_2" dir="s" state="M"/>
    <connection from="e4" to="w0" fromLane="2" toLane="2" via=":E_0_0" dir="t" state="M"/>
    <connection from="ie1" to="e2" fromLane="0" toLane="0" via=":eM1_0_0" dir="s" state="Z"/>
    <connection from="ie2" to="e4" fromLane="0" toLane="0" via=":eM2_0_0" dir="s" state="Z"/>
    <connection from="iw1" to="w4" fromLane="0" toLane="0" via=":wM1_0_0" dir="s" state="Z"/>
    <connection from="iw2" to="w2" fromLane="0" toLane="0" via=":wM2_0_0" dir="s" state="Z"/>
    <connection from="n1a" to="iw1" fromLane="1" toLane="0" via=":n1b_2_0" tl="n1b" linkIndex="2" dir="r" state="o"/>
    <connection from="n1a" to="n1m" fromLane="1" toLane="1" via=":n1b_3_0" tl="n1b" linkIndex="3" dir="s" state="o"/>
    <connection from="n1a-" to="n1a" fromLane="1" toLane="1" via=":n1w_0_0" dir="t" state="M"/>
    <connection from="n1m" to="n1z" fromLane="1" toLane="1" via=":n1_3_0" tl="n1" linkIndex="3" dir="s" state="o"/>
    <connection from="n1m-" to="n1a-" fromLane="1" toLane="1" via=":n1b_0_0" tl="n1b" linkIndex="0" dir="s" state="o"/>
    <connection from="n1m-" to="iw1" fromLane="1" toLane="0" via=":n1b_1_0" tl="n1b" linkIndex="1" dir="L" state="o"/>
    <connection from="n1z" to="n1z-" fromLane="1" toLane="1" via=":n1e_0_0" dir="t" state="M"/>
    <connection from="n1z-" to="n1m-" fromLane="1" toLane="1" via=":n1_0_0" tl="n1" linkIndex="0" dir="s" state="o"/>
    <connection from="n2a" to="iw2" fromLane="1" toLane="0" via=":n2b_2_0" tl="n2b" linkIndex="2" dir="r" state="o"/>
    <connection from="n2a" to="n2m" fromLane="1" toLane="1" via=":n2b_3_0" tl="n2b" linkIndex="3" dir="s" state="o"/>
    <connection from="n2a-" to="n2a" fromLane="1" toLane="1" via=":n2w_0_0" dir="t" state="M"/>
    <connection from="n2m" to="n2z" fromLane="1" toLane="1" via=":n2_3_0" tl="n2" linkIndex="3" dir="s" state="o"/>
    <connection from="n2m-" to="n2a-" fromLane="1" toLane="1" via=":n2b_0_0" tl="n2b" linkIndex="0" dir="s" state="o"/>
    <connection from="n2m-" to="iw2" fromLane="1" toLane="0" via=":n2b_1_0" tl="n2b" linkIndex="1" dir="L" state="o"/>
    <connection from="n2z" to="n2z-" fromLane="1" toLane="1" via=":n2e_0_0" dir="t" state="M"/>
    <connection from="n2z-" to="n2m-" fromLane="1" toLane="1" via=":n2_0_0" tl="n2" linkIndex="0" dir="s" state="o"/>
    <connection from="s1a" to="s1m" fromLane="1" toLane="1" via=":s1_1_0" tl="s1" linkIndex="1" dir="s" state="o"/>
    <connection from="s1a-" to="s1a" fromLane="1" toLane="1" via=":s1w_0_0" dir="t" state="M"/>
    <connection from="s1m" to="s1z" fromLane="1" toLane="1" via=":s1b_2_0" tl="s1b" linkIndex="2" dir="s" state="o"/>
    <connection from="s1m" to="ie1" fromLane="1" toLane="0" via=":s1b_3_0" tl="s1b" linkIndex="3" dir="L" state="o"/>
    <connection from="s1m-" to="s1a-" fromLane="1" toLane="1" via=":s1_0_0" tl="s1" linkIndex="0" dir="s" state="o"/>
    <connection from="s1z" to="s1z-" fromLane="1" toLane="1" via=":s1e_0_0" dir="t" state="M"/>
    <connection from="s1z-" to="ie1" fromLane="1" toLane="0" via=":s1b_0_0" tl="s1b" linkIndex="0" dir="r" state="o"/>
    <connection from="s1z-" to="s1m-" fromLane="1" toLane="1" via=":s1b_1_0" tl="s1b" linkIndex="1" dir="s" state="o"/>
    <connection from="s2a" to="s2m" fromLane="1" toLane="1" via=":s2_1_0" tl="s2" linkIndex="1" dir="s" state="o"/>
    <connection from="s2a-" to="s2a" fromLane="1" toLane="1" via=":s2w_0_0" dir="t" state="M"/>
    <connection from="s2m" to="s2z" fromLane="1" toLane="1" via=":s2b_2_0" tl="s2b" linkIndex="2" dir="s" state="o"/>
    <connection from="s2m" to="ie2" fromLane="1" toLane="0" via=":s2b_3_0" tl="s2b" linkIndex="3" dir="L" state="o"/>
    <connection from="s2m-" to="s2a-" fromLane="1" toLane="1" via=":s2_0_0" tl="s2" linkIndex="0" dir="s" state="o"/>
    <connection from="s2z" to="s2z-" fromLane="1" toLane="1" via=":s2e_0_0" dir="t" state="M"/>
    <connection from="s2z-" to="ie2" fromLane="1" toLane="0" via=":s2b_0_0" tl="s2b" linkIndex="0" dir="r" state="o"/>
    <connection from="s2z-" to="s2m-" fromLane="1" toLane="1" via=":s2b_1_0" tl="s2b" linkIndex="1" dir="s" state="o"/>
    <connection from="w0" to="xw2" fromLane="0" toLane="0" via=":wD2_0_0" dir="R" state="M"/>
    <connection from="w0" to="w1" fromLane="0" toLane="0" via=":wD2_1_0" dir="s" state="M"/>
    <connection from="w0" to="w1" fromLane="1" toLane="1" via=":wD2_1_1" dir="s" state="M"/>
    <connection from="w0" to="w1" fromLane="2" toLane="2" via=":wD2_1_2" dir="s" state="M"/>
    <connection from="w1" to="w2" fromLane="0" toLane="0" via=":wM2_1_0" dir="s" state="Z"/>
    <connection from="w1" to="w2" fromLane="1" toLane="1" via=":wM2_1_1" dir="s" state="M"/>
    <connection from="w1" to="w2" fromLane="2" toLane="2" via=":wM2_1_2" dir="s" state="M"/>
    <connection from="w2" to="xw1" fromLane="0" toLane="0" via=":wD1_0_0" dir="R" state="M"/>
    <connection from="w2" to="w3" fromLane="0" toLane="0" via=":wD1_1_0" dir="s" state="M"/>
    <connection from="w2" to="w3" fromLane="1" toLane="1" via=":wD1_1_1" dir="s" state="M"/>
    <connection from="w2" to="w3" fromLane="2" toLane="2" via=":wD1_1_2" dir="s" state="M"/>
    <connection from="w3" to="w4" fromLane="0" toLane="0" via=":wM1_1_0" dir="s" state="Z"/>
    <connection from="w3" to="w4" fromLane="1" toLane="1" via=":wM1_1_1" dir="s" state="M"/>
    <connection from="w3" to="w4" fromLane="2" toLane="2" via=":wM1_1_2" dir="s" state="M"/>
    <connection from="w4" to="e0" fromLane="2" toLane="2" via=":W_0_0" dir="t" state="M"/>
    <connection from="xe1" to="s1a-" fromLane="0" toLane="1" via=":s1_2_0" tl="s1" linkIndex="2" dir="r" state="o"/>
    <connection from="xe1" to="s1m" fromLane="0" toLane="1" via=":s1_3_0" tl="s1" linkIndex="3" dir="s" state="o"/>
    <connection from="xe2" to="s2a-" fromLane="0" toLane="1" via=":s2_2_0" tl="s2" linkIndex="2" dir="r" state="o"/>
    <connection from="xe2" to="s2m" fromLane="0" toLane="1" via=":s2_3_0" tl="s2" linkIndex="3" dir="s" state="o"/>
    <connection from="xw1" to="n1z" fromLane="0" toLane="1" via=":n1_1_0" tl="n1" linkIndex="1" dir="r" state="o"/>
    <connection from="xw1" to="n1m-" fromLane="0" toLane="1" via=":n1_2_0" tl="n1" linkIndex="2" dir="s" state="o"/>
    <connection from="xw2" to="n2z" fromLane="0" toLane="1" via=":n2_1_0" tl="n2" linkIndex="1" dir="r" state="o"/>
    <connection from="xw2" to="n2m-" fromLane="0" toLane="1" via=":n2_2_0" tl="n2" linkIndex="2" dir="s" state="o"/>

    <connection from=":E_0" to="w0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":W_0" to="e0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":eD1_0" to="xe1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":eD1_1" to="e1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eD1_1" to="e1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eD1_1" to="e1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eD2_0" to="xe2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":eD2_1" to="e3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eD2_1" to="e3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eD2_1" to="e3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eM1_0" to="e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eM1_1" to="e2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eM1_1" to="e2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eM1_1" to="e2" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":eM2_0" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eM2_1" to="e4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":eM2_1" to="e4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":eM2_1" to="e4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":n1_0" to="n1m-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_1" to="n1z" fromLane="0" toLane="1" via=":n1_4_0" dir="r" state="m"/>
    <connection from=":n1_4" to="n1z" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n1_2" to="n1m-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1_3" to="n1z" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1b_0" to="n1a-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1b_1" to="iw1" fromLane="0" toLane="0" via=":n1b_4_0" dir="L" state="m"/>
    <connection from=":n1b_4" to="iw1" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from=":n1b_2" to="iw1" fromLane="0" toLane="0" via=":n1b_5_0" dir="r" state="m"/>
    <connection from=":n1b_5" to="iw1" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":n1b_3" to="n1m" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n1e_0" to="n1z-" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n1w_0" to="n1a" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n2_0" to="n2m-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2_1" to="n2z" fromLane="0" toLane="1" via=":n2_4_0" dir="r" state="m"/>
    <connection from=":n2_4" to="n2z" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":n2_2" to="n2m-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2_3" to="n2z" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2b_0" to="n2a-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2b_1" to="iw2" fromLane="0" toLane="0" via=":n2b_4_0" dir="L" state="m"/>
    <connection from=":n2b_4" to="iw2" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from=":n2b_2" to="iw2" fromLane="0" toLane="0" via=":n2b_5_0" dir="r" state="m"/>
    <connection from=":n2b_5" to="iw2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":n2b_3" to="n2m" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":n2e_0" to="n2z-" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":n2w_0" to="n2a" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1_0" to="s1a-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1_1" to="s1m" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1_2" to="s1a-" fromLane="0" toLane="1" via=":s1_4_0" dir="r" state="m"/>
    <connection from=":s1_4" to="s1a-" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s1_3" to="s1m" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1b_0" to="ie1" fromLane="0" toLane="0" via=":s1b_4_0" dir="r" state="m"/>
    <connection from=":s1b_4" to="ie1" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":s1b_1" to="s1m-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1b_2" to="s1z" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s1b_3" to="ie1" fromLane="0" toLane="0" via=":s1b_5_0" dir="L" state="m"/>
    <connection from=":s1b_5" to="ie1" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from=":s1e_0" to="s1z-" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s1w_0" to="s1a" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2_0" to="s2a-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s2_1" to="s2m" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s2_2" to="s2a-" fromLane="0" toLane="1" via=":s2_4_0" dir="r" state="m"/>
    <connection from=":s2_4" to="s2a-" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":s2_3" to="s2m" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s2b_0" to="ie2" fromLane="0" toLane="0" via=":s2b_4_0" dir="r" state="m"/>
    <connection from=":s2b_4" to="ie2" fromLane="0" toLane="0" dir="r" state="m"/>
    <connection from=":s2b_1" to="s2m-" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s2b_2" to="s2z" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":s2b_3" to="ie2" fromLane="0" toLane="0" via=":s2b_5_0" dir="L" state="m"/>
    <connection from=":s2b_5" to="ie2" fromLane="0" toLane="0" dir="L" state="m"/>
    <connection from=":s2e_0" to="s2z-" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":s2w_0" to="s2a" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":wD1_0" to="xw1" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":wD1_1" to="w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wD1_1" to="w3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wD1_1" to="w3" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wD2_0" to="xw2" fromLane="0" toLane="0" dir="R" state="M"/>
    <connection from=":wD2_1" to="w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wD2_1" to="w1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wD2_1" to="w1" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wM1_0" to="w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wM1_1" to="w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wM1_1" to="w4" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wM1_1" to="w4" fromLane="2" toLane="2" dir="s" state="M"/>
    <connection from=":wM2_0" to="w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wM2_1" to="w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":wM2_1" to="w2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":wM2_1" to="w2" fromLane="2" toLane="2" dir="s" state="M"/>

    <connection from=":n1_c0" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c1" to=":n1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_c2" to=":n1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w0" to=":n1_c2" fromLane="0" toLane="0" tl="n1" linkIndex="6" dir="s" state="M"/>
    <connection from=":n1_w0" to="n1m-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1z-" to=":n1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w1" to=":n1_c0" fromLane="0" toLane="0" tl="n1" linkIndex="4" dir="s" state="M"/>
    <connection from=":n1_w1" to="n1z" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1_w2" to=":n1_c1" fromLane="0" toLane="0" tl="n1" linkIndex="5" dir="s" state="M"/>
    <connection from="n1m" to=":n1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1b_c0" to=":n1b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1b_c1" to=":n1b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1b_c2" to=":n1b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1b_w0" to=":n1b_c2" fromLane="0" toLane="0" tl="n1b" linkIndex="6" dir="s" state="M"/>
    <connection from=":n1b_w0" to="n1a-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1m-" to=":n1b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1b_w1" to=":n1b_c0" fromLane="0" toLane="0" tl="n1b" linkIndex="4" dir="s" state="M"/>
    <connection from=":n1b_w1" to="n1m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1b_w2" to=":n1b_c1" fromLane="0" toLane="0" tl="n1b" linkIndex="5" dir="s" state="M"/>
    <connection from="n1a" to=":n1b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1e_w0" to="n1z-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1z" to=":n1e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n1w_w0" to="n1a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n1a-" to=":n1w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_c0" to=":n2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_c1" to=":n2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_c2" to=":n2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_w0" to=":n2_c2" fromLane="0" toLane="0" tl="n2" linkIndex="6" dir="s" state="M"/>
    <connection from=":n2_w0" to="n2m-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n2z-" to=":n2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_w1" to=":n2_c0" fromLane="0" toLane="0" tl="n2" linkIndex="4" dir="s" state="M"/>
    <connection from=":n2_w1" to="n2z" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2_w2" to=":n2_c1" fromLane="0" toLane="0" tl="n2" linkIndex="5" dir="s" state="M"/>
    <connection from="n2m" to=":n2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2b_c0" to=":n2b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2b_c1" to=":n2b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2b_c2" to=":n2b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2b_w0" to=":n2b_c2" fromLane="0" toLane="0" tl="n2b" linkIndex="6" dir="s" state="M"/>
    <connection from=":n2b_w0" to="n2a-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n2m-" to=":n2b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2b_w1" to=":n2b_c0" fromLane="0" toLane="0" tl="n2b" linkIndex="4" dir="s" state="M"/>
    <connection from=":n2b_w1" to="n2m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2b_w2" to=":n2b_c1" fromLane="0" toLane="0" tl="n2b" linkIndex="5" dir="s" state="M"/>
    <connection from="n2a" to=":n2b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2e_w0" to="n2z-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n2z" to=":n2e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":n2w_w0" to="n2a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n2a-" to=":n2w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c0" to=":s1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c1" to=":s1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_c2" to=":s1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w0" to=":s1_c2" fromLane="0" toLane="0" tl="s1" linkIndex="6" dir="s" state="M"/>
    <connection from="s1m-" to=":s1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w1" to=":s1_c0" fromLane="0" toLane="0" tl="s1" linkIndex="4" dir="s" state="M"/>
    <connection from=":s1_w1" to="s1m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1a" to=":s1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1_w2" to=":s1_c1" fromLane="0" toLane="0" tl="s1" linkIndex="5" dir="s" state="M"/>
    <connection from=":s1_w2" to="s1a-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1b_c0" to=":s1b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1b_c1" to=":s1b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1b_c2" to=":s1b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1b_w0" to=":s1b_c0" fromLane="0" toLane="0" tl="s1b" linkIndex="4" dir="s" state="M"/>
    <connection from="s1z-" to=":s1b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1b_w1" to=":s1b_c1" fromLane="0" toLane="0" tl="s1b" linkIndex="5" dir="s" state="M"/>
    <connection from=":s1b_w1" to="s1z" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1m" to=":s1b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1b_w2" to=":s1b_c2" fromLane="0" toLane="0" tl="s1b" linkIndex="6" dir="s" state="M"/>
    <connection from=":s1b_w2" to="s1m-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1e_w0" to="s1z-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1z" to=":s1e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s1w_w0" to="s1a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s1a-" to=":s1w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_c0" to=":s2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_c1" to=":s2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_c2" to=":s2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_w0" to=":s2_c2" fromLane="0" toLane="0" tl="s2" linkIndex="6" dir="s" state="M"/>
    <connection from="s2m-" to=":s2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_w1" to=":s2_c0" fromLane="0" toLane="0" tl="s2" linkIndex="4" dir="s" state="M"/>
    <connection from=":s2_w1" to="s2m" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s2a" to=":s2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2_w2" to=":s2_c1" fromLane="0" toLane="0" tl="s2" linkIndex="5" dir="s" state="M"/>
    <connection from=":s2_w2" to="s2a-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2b_c0" to=":s2b_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2b_c1" to=":s2b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2b_c2" to=":s2b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2b_w0" to=":s2b_c0" fromLane="0" toLane="0" tl="s2b" linkIndex="4" dir="s" state="M"/>
    <connection from="s2z-" to=":s2b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2b_w1" to=":s2b_c1" fromLane="0" toLane="0" tl="s2b" linkIndex="5" dir="s" state="M"/>
    <connection from=":s2b_w1" to="s2z" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s2m" to=":s2b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2b_w2" to=":s2b_c2" fromLane="0" toLane="0" tl="s2b" linkIndex="6" dir="s" state="M"/>
    <connection from=":s2b_w2" to="s2m-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2e_w0" to="s2z-" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s2z" to=":s2e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":s2w_w0" to="s2a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s2a-" to=":s2w_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
