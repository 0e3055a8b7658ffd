<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T04:25:32.633685+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="junction.osm"/>
    </input>

    <output>
        <output-file value="osm.net.xml"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <processing>
        <geometry.remove value="true"/>
        <offset.disable-normalization value="true"/>
    </processing>

    <tls_building>
        <tls.guess-signals value="true"/>
    </tls_building>

    <junctions>
        <junctions.join value="true"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <crossings.guess value="true"/>
    </pedestrian>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="391542.05,5819872.41,392016.47,5820271.76" origBoundary="13.401500,52.518200,13.408500,52.521800" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.cycleway" priority="1" numLanes="1" speed="5.56" allow="bicycle" oneway="0" width="2.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.54" length="7.07" shape="391779.38,5820083.17 391778.51,5820080.47 391776.87,5820078.57 391775.30,5820077.84"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.91" shape="391779.38,5820083.17 391776.32,5820061.47"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.59" length="5.85" shape="391779.38,5820083.17 391779.12,5820077.66 391779.22,5820077.34"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="1.44" shape="391779.38,5820083.17 391779.98,5820081.86"/>
    </edge>
    <edge id=":1_18" function="internal">
        <lane id=":1_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.54" length="4.12" shape="391775.30,5820077.84 391774.46,5820077.46 391771.29,5820077.14"/>
    </edge>
    <edge id=":1_19" function="internal">
        <lane id=":1_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.59" length="11.79" shape="391779.22,5820077.34 391780.32,5820073.64 391782.98,5820071.09 391787.09,5820070.02"/>
    </edge>
    <edge id=":1_20" function="internal">
        <lane id=":1_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="3.23" shape="391779.98,5820081.86 391780.71,5820081.34 391781.56,5820081.61 391782.54,5820082.67"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.41" length="5.04" shape="391787.53,5820076.40 391785.00,5820076.95 391783.33,5820078.17 391783.18,5820078.52"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.19" shape="391787.53,5820076.40 391771.29,5820077.14"/>
        <lane id=":1_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="16.19" shape="391787.31,5820073.21 391771.22,5820073.94"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.14" length="4.16" shape="391787.31,5820073.21 391783.18,5820072.73"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="1.44" shape="391787.31,5820073.21 391786.06,5820072.49"/>
    </edge>
    <edge id=":1_21" function="internal">
        <lane id=":1_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.41" length="4.29" shape="391783.18,5820078.52 391782.51,5820080.08 391782.54,5820082.67"/>
    </edge>
    <edge id=":1_22" function="internal">
        <lane id=":1_22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.14" length="13.88" shape="391783.18,5820072.73 391783.08,5820072.72 391779.84,5820070.60 391777.58,5820066.85 391776.32,5820061.47"/>
    </edge>
    <edge id=":1_23" function="internal">
        <lane id=":1_23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="3.23" shape="391786.06,5820072.49 391785.61,5820071.72 391785.95,5820070.90 391787.09,5820070.02"/>
    </edge>
    <edge id=":1_9" function="internal">
        <lane id=":1_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.11" length="6.36" shape="391779.50,5820061.07 391780.25,5820063.76 391781.73,5820065.61 391782.81,5820066.12"/>
    </edge>
    <edge id=":1_10" function="internal">
        <lane id=":1_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="21.81" shape="391779.50,5820061.07 391782.54,5820082.67"/>
    </edge>
    <edge id=":1_11" function="internal">
        <lane id=":1_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.58" length="5.44" shape="391779.50,5820061.07 391779.57,5820066.52"/>
    </edge>
    <edge id=":1_12" function="internal">
        <lane id=":1_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="1.44" shape="391779.50,5820061.07 391778.85,5820062.36"/>
    </edge>
    <edge id=":1_24" function="internal">
        <lane id=":1_24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="7.11" length="4.18" shape="391782.81,5820066.12 391783.93,5820066.64 391786.87,5820066.82"/>
    </edge>
    <edge id=":1_25" function="internal">
        <lane id=":1_25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.58" length="12.33" shape="391779.57,5820066.52 391779.57,5820066.62 391778.21,5820070.61 391775.43,5820073.05 391771.22,5820073.94"/>
    </edge>
    <edge id=":1_26" function="internal">
        <lane id=":1_26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="3.23" shape="391778.85,5820062.36 391778.11,5820062.86 391777.26,5820062.56 391776.32,5820061.47"/>
    </edge>
    <edge id=":1_13" function="internal">
        <lane id=":1_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.40" length="5.09" shape="391771.08,5820067.54 391773.65,5820067.11 391775.38,5820065.96 391775.55,5820065.59"/>
    </edge>
    <edge id=":1_14" function="internal">
        <lane id=":1_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.89" shape="391771.08,5820067.54 391786.87,5820066.82"/>
        <lane id=":1_14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.89" shape="391771.15,5820070.74 391787.09,5820070.02"/>
    </edge>
    <edge id=":1_16" function="internal">
        <lane id=":1_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.48" length="3.60" shape="391771.15,5820070.74 391774.71,5820071.30"/>
    </edge>
    <edge id=":1_17" function="internal">
        <lane id=":1_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="1.44" shape="391771.15,5820070.74 391772.36,5820071.51"/>
    </edge>
    <edge id=":1_27" function="internal">
        <lane id=":1_27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.40" length="4.29" shape="391775.55,5820065.59 391776.27,5820064.08 391776.32,5820061.47"/>
    </edge>
    <edge id=":1_28" function="internal">
        <lane id=":1_28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.48" length="14.63" shape="391774.71,5820071.30 391775.41,5820071.41 391778.73,5820073.62 391781.11,5820077.37 391782.54,5820082.67"/>
    </edge>
    <edge id=":1_29" function="internal">
        <lane id=":1_29_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="3.23" shape="391772.36,5820071.51 391772.78,5820072.30 391772.40,5820073.11 391771.22,5820073.94"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="-12 12">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391783.81,5820080.44 391777.49,5820081.44" outlineShape="391784.12,5820082.42 391777.80,5820083.42 391777.41,5820081.95 391776.74,5820080.76 391775.80,5820079.84 391775.57,5820079.72 391777.18,5820079.47 391783.50,5820078.47 391785.63,5820078.52 391785.40,5820078.62 391784.68,5820079.25 391784.22,5820080.09 391784.04,5820081.15"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="11 -11">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="391784.77,5820065.37 391785.65,5820078.13" outlineShape="391786.76,5820065.23 391787.64,5820078.00 391786.39,5820078.20 391785.40,5820078.62 391784.68,5820079.25 391784.22,5820080.09 391784.18,5820080.34 391783.65,5820078.27 391782.77,5820065.50 391782.68,5820064.19 391782.80,5820064.32 391783.87,5820064.90 391785.19,5820065.20"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="13 -13">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391774.98,5820063.65 391781.33,5820062.86" outlineShape="391774.73,5820061.67 391781.08,5820060.88 391781.40,5820062.30 391781.97,5820063.45 391782.80,5820064.32 391783.36,5820064.63 391781.58,5820064.85 391775.23,5820065.64 391773.10,5820065.50 391773.32,5820065.42 391774.07,5820064.82 391774.55,5820064.00 391774.78,5820062.95"/>
    </edge>
    <edge id=":1_c3" function="crossing" crossingEdges="-10#1 10#1">
        <lane id=":1_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="391773.32,5820078.69 391773.04,5820065.90" outlineShape="391771.32,5820078.74 391771.04,5820065.94 391772.31,5820065.80 391773.32,5820065.42 391774.07,5820064.82 391774.55,5820064.00 391774.60,5820063.77 391775.04,5820065.85 391775.32,5820078.65 391775.34,5820079.60 391774.58,5820079.20 391773.09,5820078.83"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.75" width="4.00" shape="391771.32,5820078.74 391771.37,5820080.74 391775.82,5820083.73 391777.80,5820083.42 391777.41,5820081.95 391776.74,5820080.76 391775.80,5820079.84 391774.58,5820079.20 391773.09,5820078.83"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="391784.12,5820082.42 391786.10,5820082.11 391787.78,5820079.99 391787.64,5820078.00 391786.39,5820078.20 391785.40,5820078.62 391784.68,5820079.25 391784.22,5820080.09 391784.04,5820081.15"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.23" width="4.00" shape="391786.76,5820065.23 391786.62,5820063.23 391783.07,5820060.63 391781.08,5820060.88 391781.40,5820062.30 391781.97,5820063.45 391782.80,5820064.32 391783.87,5820064.90 391785.19,5820065.20"/>
    </edge>
    <edge id=":1_w3" function="walkingarea">
        <lane id=":1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="391774.73,5820061.67 391772.75,5820061.91 391771.00,5820063.94 391771.04,5820065.94 391772.31,5820065.80 391773.32,5820065.42 391774.07,5820064.82 391774.55,5820064.00 391774.78,5820062.95"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="391555.73,5820089.08 391554.47,5820088.38 391554.01,5820087.61 391554.35,5820086.78 391555.48,5820085.89"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.74" width="2.00" shape="391555.11,5820081.11 391554.96,5820079.11 391554.86,5820098.48 391555.99,5820096.82 391556.25,5820095.86 391556.09,5820093.87"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" allow="bicycle" speed="7.76" length="22.99" width="2.00" shape="392002.84,5820045.04 392007.32,5820049.94 392008.84,5820055.44 392007.09,5820060.03 392001.80,5820062.22"/>
        <lane id=":3_0_1" index="1" allow="bicycle" speed="7.05" length="18.77" width="2.00" shape="392002.84,5820045.04 392006.43,5820049.04 392007.53,5820053.51 392005.96,5820057.25 392001.58,5820059.03"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" allow="bicycle" speed="5.07" length="8.53" width="2.00" shape="392001.06,5820051.45 392003.64,5820050.98 392004.61,5820050.02 392003.96,5820048.59 392001.69,5820046.67"/>
    </edge>
    <edge id=":3_3" function="internal">
        <lane id=":3_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="392001.32,5820055.24 392002.57,5820055.96 392003.02,5820056.73 392002.68,5820057.55 392001.54,5820058.43"/>
    </edge>
    <edge id=":3_c0" function="crossing" crossingEdges="-11 11">
        <lane id=":3_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="392003.86,5820063.08 392002.98,5820050.32" outlineShape="392001.87,5820063.22 392000.99,5820050.45 392002.09,5820050.29 392002.76,5820050.00 392003.00,5820049.58 392002.81,5820049.02 392004.98,5820050.18 392005.86,5820062.95 392001.87,5820063.32 392002.00,5820065.22 392005.09,5820063.40"/>
    </edge>
    <edge id=":3_w0" function="walkingarea">
        <lane id=":3_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="392000.85,5820048.46 392000.99,5820050.45 392002.09,5820050.29 392002.76,5820050.00 392003.00,5820049.58 392002.81,5820049.02 392002.18,5820048.32"/>
    </edge>
    <edge id=":3_w1" function="walkingarea">
        <lane id=":3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="392005.86,5820062.95 392001.87,5820063.22 392002.00,5820065.22"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="391811.19,5820263.84 391810.58,5820265.15 391809.86,5820265.67 391809.00,5820265.40 391808.03,5820264.34"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.56" width="2.00" shape="391806.45,5820264.59 391804.47,5820264.90 391803.47,5820265.54 391802.34,5820267.19 391814.74,5820263.27 391812.77,5820263.59"/>
    </edge>
    <edge id=":5_0" function="internal">
        <lane id=":5_0_0" index="0" allow="bicycle" speed="6.69" length="14.99" width="2.00" shape="391754.58,5819881.35 391754.62,5819876.97 391756.13,5819874.86 391759.08,5819875.04 391763.50,5819877.50"/>
    </edge>
    <edge id=":5_1" function="internal">
        <lane id=":5_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="391753.99,5819881.43 391754.63,5819880.14 391755.38,5819879.64 391756.22,5819879.94 391757.16,5819881.03"/>
    </edge>
    <edge id=":5_2" function="internal">
        <lane id=":5_2_0" index="0" allow="bicycle" speed="4.82" length="7.60" width="2.00" shape="391762.35,5819879.14 391760.09,5819877.87 391758.56,5819877.75 391757.79,5819878.78 391757.76,5819880.96"/>
    </edge>
    <edge id=":5_c0" function="crossing" crossingEdges="-13 13">
        <lane id=":5_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391758.50,5819878.85 391752.15,5819879.64" outlineShape="391758.75,5819880.83 391752.40,5819881.62 391751.91,5819877.65 391758.26,5819876.87 391759.92,5819878.99 391759.30,5819878.98 391758.91,5819879.28 391758.72,5819879.90"/>
    </edge>
    <edge id=":5_w0" function="walkingarea">
        <lane id=":5_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="391750.41,5819881.87 391752.40,5819881.62 391751.91,5819877.65"/>
    </edge>
    <edge id=":5_w1" function="walkingarea">
        <lane id=":5_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="391758.75,5819880.83 391760.73,5819880.59 391760.74,5819879.32 391759.92,5819878.99 391759.30,5819878.98 391758.91,5819879.28 391758.72,5819879.90"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.45" length="9.22" shape="391743.98,5820083.64 391743.56,5820081.13 391742.43,5820079.40 391740.60,5820078.45 391738.06,5820078.28"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.73" length="17.10" shape="391743.98,5820083.64 391744.41,5820078.25 391745.97,5820074.37 391748.67,5820072.00 391752.50,5820071.15"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="391743.98,5820083.64 391744.75,5820082.42 391745.54,5820082.00 391746.35,5820082.39 391747.18,5820083.57"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.58" length="5.03" shape="391752.64,5820077.55 391750.20,5820077.97 391748.48,5820079.12 391748.25,5820079.54"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.69" shape="391752.64,5820077.55 391738.06,5820078.28"/>
        <lane id=":6_4_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="14.69" shape="391752.57,5820074.35 391737.82,5820075.09"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="1.44" shape="391752.57,5820074.35 391751.36,5820073.58"/>
    </edge>
    <edge id=":6_11" function="internal">
        <lane id=":6_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.58" length="4.24" shape="391748.25,5820079.54 391747.47,5820080.98 391747.18,5820083.57"/>
    </edge>
    <edge id=":6_12" function="internal">
        <lane id=":6_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="3.23" shape="391751.36,5820073.58 391750.94,5820072.79 391751.32,5820071.98 391752.50,5820071.15"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.04" shape="391737.33,5820068.71 391752.43,5820067.95"/>
        <lane id=":6_7_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.04" shape="391737.57,5820071.90 391752.50,5820071.15"/>
    </edge>
    <edge id=":6_9" function="internal">
        <lane id=":6_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.62" length="4.12" shape="391737.57,5820071.90 391741.67,5820072.36"/>
    </edge>
    <edge id=":6_10" function="internal">
        <lane id=":6_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="1.44" shape="391737.57,5820071.90 391738.83,5820072.61"/>
    </edge>
    <edge id=":6_13" function="internal">
        <lane id=":6_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.62" length="13.21" shape="391741.67,5820072.36 391744.64,5820074.46 391746.47,5820078.20 391747.18,5820083.57"/>
    </edge>
    <edge id=":6_14" function="internal">
        <lane id=":6_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="3.23" shape="391738.83,5820072.61 391739.29,5820073.37 391738.95,5820074.20 391737.82,5820075.09"/>
    </edge>
    <edge id=":6_c0" function="crossing" crossingEdges="14 -14">
        <lane id=":6_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391748.73,5820081.53 391742.33,5820081.68" outlineShape="391748.78,5820083.53 391742.38,5820083.67 391742.24,5820082.43 391741.87,5820081.43 391741.28,5820080.67 391740.47,5820080.16 391740.19,5820080.09 391742.29,5820079.68 391748.69,5820079.53 391750.72,5820079.58 391750.47,5820079.68 391749.70,5820080.29 391749.17,5820081.14 391748.86,5820082.22"/>
    </edge>
    <edge id=":6_c1" function="crossing" crossingEdges="10#1 -10#1">
        <lane id=":6_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="391750.40,5820066.40 391750.68,5820079.19" outlineShape="391752.40,5820066.35 391752.68,5820079.15 391751.46,5820079.30 391750.47,5820079.68 391749.70,5820080.29 391749.17,5820081.14 391749.11,5820081.35 391748.68,5820079.24 391748.40,5820066.44 391752.39,5820066.25 391752.35,5820064.35 391748.36,5820064.55"/>
    </edge>
    <edge id=":6_c2" function="crossing" crossingEdges="-10#0 10#0">
        <lane id=":6_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="391740.18,5820079.73 391739.20,5820066.96" outlineShape="391738.19,5820079.88 391737.21,5820067.12 391741.05,5820064.92 391737.05,5820065.12 391737.21,5820067.12 391741.19,5820066.81 391742.17,5820079.57 391741.97,5820081.70 391741.87,5820081.43 391741.28,5820080.67 391740.47,5820080.16 391739.44,5820079.90"/>
    </edge>
    <edge id=":6_w0" function="walkingarea">
        <lane id=":6_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="391738.19,5820079.88 391738.34,5820081.87 391740.38,5820083.72 391742.38,5820083.67 391742.24,5820082.43 391741.87,5820081.43 391741.28,5820080.67 391740.47,5820080.16 391739.44,5820079.90"/>
    </edge>
    <edge id=":6_w1" function="walkingarea">
        <lane id=":6_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.43" width="4.00" shape="391748.78,5820083.53 391750.77,5820083.49 391752.72,5820081.15 391752.68,5820079.15 391751.46,5820079.30 391750.47,5820079.68 391749.70,5820080.29 391749.17,5820081.14 391748.86,5820082.22"/>
    </edge>
    <edge id=":6_w2" function="walkingarea">
        <lane id=":6_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.58" width="4.00" shape="391748.40,5820066.44 391752.40,5820066.35 391752.35,5820064.35 391737.05,5820065.12 391737.21,5820067.12 391741.19,5820066.81"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="391749.15,5820172.97 391748.38,5820174.19 391747.59,5820174.61 391746.78,5820174.23 391745.95,5820173.05"/>
    </edge>
    <edge id=":7_w0" function="walkingarea">
        <lane id=":7_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="391744.35,5820173.08 391742.35,5820173.12 391752.75,5820172.90 391750.75,5820172.94"/>
    </edge>

    <edge id="-10#0" from="6" to="2" priority="12" type="highway.primary">
        <lane id="-10#0_0" index="0" allow="pedestrian" speed="13.89" length="182.63" width="2.00" shape="391738.26,5820080.88 391556.17,5820094.87"/>
        <lane id="-10#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="182.63" shape="391738.06,5820078.28 391555.97,5820092.27"/>
        <lane id="-10#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="182.63" shape="391737.82,5820075.09 391555.73,5820089.08"/>
    </edge>
    <edge id="-10#1" from="1" to="6" priority="12" type="highway.primary">
        <lane id="-10#1_0" index="0" allow="pedestrian" speed="13.89" length="18.65" width="2.00" shape="391771.34,5820079.74 391752.70,5820080.15"/>
        <lane id="-10#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.65" shape="391771.29,5820077.14 391752.64,5820077.55"/>
        <lane id="-10#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.65" shape="391771.22,5820073.94 391752.57,5820074.35"/>
    </edge>
    <edge id="-11" from="3" to="1" priority="12" type="highway.primary">
        <lane id="-11_0" index="0" allow="pedestrian" speed="13.89" length="214.73" width="2.00" shape="392001.94,5820064.22 391787.71,5820078.99"/>
        <lane id="-11_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="214.73" shape="392001.76,5820061.63 391787.53,5820076.40"/>
        <lane id="-11_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="214.73" shape="392001.54,5820058.43 391787.31,5820073.21"/>
    </edge>
    <edge id="-12" from="1" to="4" priority="11" type="highway.secondary">
        <lane id="-12_0" index="0" allow="pedestrian" speed="8.33" length="183.42" width="2.00" shape="391785.11,5820082.26 391813.76,5820263.43"/>
        <lane id="-12_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="183.42" shape="391782.54,5820082.67 391811.19,5820263.84"/>
    </edge>
    <edge id="-13" from="5" to="1" priority="11" type="highway.secondary">
        <lane id="-13_0" index="0" allow="pedestrian" speed="8.33" length="181.42" width="2.00" shape="391759.74,5819880.71 391782.08,5820060.75"/>
        <lane id="-13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="181.42" shape="391757.16,5819881.03 391779.50,5820061.07"/>
    </edge>
    <edge id="-14" from="7" to="6" priority="3" type="highway.residential">
        <lane id="-14_0" index="0" allow="pedestrian" speed="13.89" length="89.43" width="2.00" shape="391743.35,5820173.10 391741.38,5820083.70"/>
        <lane id="-14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.43" shape="391745.95,5820173.05 391743.98,5820083.64"/>
    </edge>
    <edge id="-15" from="3" to="5" priority="1" type="highway.cycleway">
        <lane id="-15_0" index="0" allow="bicycle" speed="5.56" length="292.15" width="2.00" shape="392001.69,5820046.67 391762.35,5819879.14"/>
    </edge>
    <edge id="10#0" from="2" to="6" priority="12" type="highway.primary">
        <lane id="10#0_0" index="0" allow="pedestrian" speed="13.89" length="182.63" width="2.00" shape="391555.04,5820080.11 391737.13,5820066.12"/>
        <lane id="10#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="182.63" shape="391555.24,5820082.70 391737.33,5820068.71"/>
        <lane id="10#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="182.63" shape="391555.48,5820085.89 391737.57,5820071.90"/>
    </edge>
    <edge id="10#1" from="6" to="1" priority="12" type="highway.primary">
        <lane id="10#1_0" index="0" allow="pedestrian" speed="13.89" length="18.65" width="2.00" shape="391752.37,5820065.35 391771.02,5820064.94"/>
        <lane id="10#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.65" shape="391752.43,5820067.95 391771.08,5820067.54"/>
        <lane id="10#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="18.65" shape="391752.50,5820071.15 391771.15,5820070.74"/>
    </edge>
    <edge id="11" from="1" to="3" priority="12" type="highway.primary">
        <lane id="11_0" index="0" allow="pedestrian" speed="13.89" length="214.73" width="2.00" shape="391786.69,5820064.23 392000.92,5820049.46"/>
        <lane id="11_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="214.73" shape="391786.87,5820066.82 392001.10,5820052.05"/>
        <lane id="11_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="214.73" shape="391787.09,5820070.02 392001.32,5820055.24"/>
    </edge>
    <edge id="12" from="4" to="1" priority="11" type="highway.secondary">
        <lane id="12_0" index="0" allow="pedestrian" speed="8.33" length="183.42" width="2.00" shape="391805.46,5820264.74 391776.81,5820083.57"/>
        <lane id="12_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="183.42" shape="391808.03,5820264.34 391779.38,5820083.17"/>
    </edge>
    <edge id="13" from="1" to="5" priority="11" type="highway.secondary">
        <lane id="13_0" index="0" allow="pedestrian" speed="8.33" length="181.42" width="2.00" shape="391773.74,5820061.79 391751.41,5819881.75"/>
        <lane id="13_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="181.42" shape="391776.32,5820061.47 391753.99,5819881.43"/>
    </edge>
    <edge id="14" from="6" to="7" priority="3" type="highway.residential">
        <lane id="14_0" index="0" allow="pedestrian" speed="13.89" length="89.43" width="2.00" shape="391749.78,5820083.51 391751.75,5820172.92"/>
        <lane id="14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="89.43" shape="391747.18,5820083.57 391749.15,5820172.97"/>
    </edge>
    <edge id="15" from="5" to="3" priority="1" type="highway.cycleway">
        <lane id="15_0" index="0" allow="bicycle" speed="5.56" length="292.15" width="2.00" shape="391763.50,5819877.50 392002.84,5820045.04"/>
    </edge>
    <edge id="16" from="2" to="4" priority="1" type="highway.footway" spreadType="center">
        <lane id="16_0" index="0" allow="pedestrian" speed="2.78" length="299.51" width="2.00" shape="391555.43,5820097.65 391802.90,5820266.36"/>
    </edge>

    <tlLogic id="1" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGggrrrrgGGggGrGr"/>
        <phase duration="5"  state="rrrrgGGggrrrrgGGggrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="37" state="gGggrrrrrgGggrrrrrrGrG"/>
        <phase duration="5"  state="gGggrrrrrgGggrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="traffic_light" x="391779.26" y="5820072.16" incLanes="12_0 12_1 -11_0 -11_1 -11_2 -13_0 -13_1 10#1_0 10#1_1 10#1_2 :1_w1_0 :1_w2_0 :1_w3_0 :1_w0_0" intLanes=":1_18_0 :1_1_0 :1_19_0 :1_20_0 :1_21_0 :1_5_0 :1_5_1 :1_22_0 :1_23_0 :1_24_0 :1_10_0 :1_25_0 :1_26_0 :1_27_0 :1_14_0 :1_14_1 :1_28_0 :1_29_0 :1_c0_0 :1_c1_0 :1_c2_0 :1_c3_0" shape="391775.82,5820083.73 391786.10,5820082.11 391786.15,5820080.99 391786.36,5820080.59 391786.71,5820080.29 391787.18,5820080.09 391787.78,5820079.99 391786.62,5820063.23 391784.81,5820063.04 391784.13,5820062.69 391783.62,5820062.17 391783.27,5820061.49 391783.07,5820060.63 391772.75,5820061.91 391772.66,5820063.02 391772.43,5820063.41 391772.08,5820063.70 391771.60,5820063.87 391771.00,5820063.94 391771.37,5820080.74 391773.63,5820081.03 391774.47,5820081.44 391775.11,5820082.03 391775.57,5820082.79">
        <request index="0"  response="1001000000000001100000" foes="1001000000000001100000" cont="1"/>
        <request index="1"  response="0101011110000011100000" foes="0101011111100011100000" cont="0"/>
        <request index="2"  response="0011011100010011100000" foes="0011011100010111100000" cont="1"/>
        <request index="3"  response="0001010000010000010000" foes="0001010000010000010000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011010000010000001000" cont="1"/>
        <request index="5"  response="1010000000000000000101" foes="1010110000110000000111" cont="0"/>
        <request index="6"  response="1010000000100000000100" foes="1010110000110000000111" cont="0"/>
        <request index="7"  response="0110001110100000000100" foes="0110001111110000000110" cont="1"/>
        <request index="8"  response="0010001100000000000100" foes="0010001100000000000100" cont="1"/>
        <request index="9"  response="0110001100000000000000" foes="0110001100000000000000" cont="1"/>
        <request index="10" response="0101011100000011110000" foes="0101011100000011111100" cont="0"/>
        <request index="11" response="1100011100000011100010" foes="1100111100000011100010" cont="1"/>
        <request index="12" response="0100000010000010000010" foes="0100000010000010000010" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000001000010000010" cont="1"/>
        <request index="14" response="1010000000101000000000" foes="1010000000111110000110" cont="0"/>
        <request index="15" response="1010000000100000000100" foes="1010000000111110000110" cont="0"/>
        <request index="16" response="1001000000100001110100" foes="1001000000110001111110" cont="1"/>
        <request index="17" response="1000000000100001100000" foes="1000000000100001100000" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000010000010000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000001100001111110100" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111010000010" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111110100001100001" cont="0"/>
    </junction>
    <junction id="2" type="priority" x="391542.05" y="5820088.53" incLanes="-10#0_0 -10#0_1 -10#0_2" intLanes=":2_0_0" shape="391554.86,5820098.48 391555.99,5820096.82 391555.47,5820096.34 391555.44,5820096.16 391555.55,5820096.02 391555.82,5820095.92 391556.25,5820095.86 391554.96,5820079.11 391547.84,5820080.20 391543.57,5820082.14 391542.13,5820084.94 391543.53,5820088.59 391547.78,5820093.11">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="3" type="priority" x="392016.47" y="5820055.80" incLanes="15_0 11_0 11_1 11_2 :3_w1_0" intLanes=":3_0_0 :3_0_1 :3_2_0 :3_3_0 :3_c0_0" shape="392003.41,5820044.22 392001.12,5820047.49 392001.63,5820047.98 392001.66,5820048.16 392001.54,5820048.30 392001.27,5820048.40 392000.85,5820048.46 392002.00,5820065.22 392009.99,5820064.09 392014.87,5820062.01 392016.65,5820058.98 392015.34,5820055.01 392010.92,5820050.09">
        <request index="0" response="10000" foes="11000" cont="0"/>
        <request index="1" response="10000" foes="11000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00010" foes="10010" cont="0"/>
        <request index="4" response="01100" foes="01111" cont="0"/>
    </junction>
    <junction id="4" type="priority" x="391810.82" y="5820271.76" incLanes="-12_0 -12_1 16_0" intLanes=":4_0_0" shape="391814.74,5820263.27 391804.47,5820264.90 391804.46,5820265.63 391804.34,5820265.80 391804.13,5820265.84 391803.84,5820265.75 391803.47,5820265.54 391802.34,5820267.19 391806.74,5820269.84 391810.20,5820271.18 391812.74,5820271.19 391814.34,5820269.87 391815.01,5820267.23">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="5" type="priority" x="391754.48" y="5819872.41" incLanes="13_0 13_1 -15_0 :5_w1_0" intLanes=":5_0_0 :5_1_0 :5_2_0 :5_c0_0" shape="391750.41,5819881.87 391760.73,5819880.59 391760.77,5819879.86 391760.90,5819879.69 391761.12,5819879.65 391761.41,5819879.74 391761.78,5819879.96 391764.07,5819876.68 391759.34,5819873.78 391755.59,5819872.39 391752.83,5819872.50 391751.04,5819874.12 391750.24,5819877.24">
        <request index="0" response="0000" foes="1000" cont="0"/>
        <request index="1" response="0100" foes="1100" cont="0"/>
        <request index="2" response="1000" foes="1010" cont="0"/>
        <request index="3" response="0011" foes="0111" cont="0"/>
    </junction>
    <junction id="6" type="priority" x="391745.34" y="5820072.91" incLanes="-14_0 -14_1 -10#1_0 -10#1_1 -10#1_2 10#0_0 10#0_1 10#0_2 :6_w1_0 :6_w2_0 :6_w0_0" intLanes=":6_0_0 :6_1_0 :6_2_0 :6_11_0 :6_4_0 :6_4_1 :6_12_0 :6_7_0 :6_7_1 :6_13_0 :6_14_0 :6_c0_0 :6_c1_0 :6_c2_0" shape="391740.38,5820083.72 391750.77,5820083.49 391750.97,5820082.21 391751.24,5820081.76 391751.62,5820081.43 391752.11,5820081.23 391752.72,5820081.15 391752.35,5820064.35 391737.05,5820065.12 391738.34,5820081.87 391739.45,5820082.01 391739.85,5820082.26 391740.13,5820082.63 391740.31,5820083.11">
        <request index="0"  response="10000000110000" foes="10100000110000" cont="0"/>
        <request index="1"  response="01001110110000" foes="01101111110000" cont="0"/>
        <request index="2"  response="00001000001000" foes="00101000001000" cont="0"/>
        <request index="3"  response="00100000000000" foes="01101000000100" cont="1"/>
        <request index="4"  response="00000000000000" foes="11011000000011" cont="0"/>
        <request index="5"  response="00000000000000" foes="11011000000011" cont="0"/>
        <request index="6"  response="00000110000010" foes="01000110000010" cont="1"/>
        <request index="7"  response="00000000000000" foes="11000001000010" cont="0"/>
        <request index="8"  response="00000000000000" foes="11000001000010" cont="0"/>
        <request index="9"  response="00100000111000" foes="10100000111110" cont="1"/>
        <request index="10" response="00000000110000" foes="10000000110000" cont="1"/>
        <request index="11" response="00000000000111" foes="00001000001111" cont="0"/>
        <request index="12" response="00000111111000" foes="00000111111010" cont="0"/>
        <request index="13" response="00011110110000" foes="00011110110001" cont="0"/>
    </junction>
    <junction id="7" type="priority" x="391747.55" y="5820173.01" incLanes="14_0 14_1" intLanes=":7_0_0" shape="391747.55,5820173.01 391752.75,5820172.90 391747.55,5820173.01">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>

    <junction id=":1_18_0" type="internal" x="391775.30" y="5820077.84" incLanes=":1_0_0" intLanes=":1_5_0 :1_5_1 :1_11_0 :1_17_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_19_0" type="internal" x="391779.22" y="5820077.34" incLanes=":1_2_0 -13_1" intLanes=":1_5_0 :1_5_1 :1_7_0 :1_8_0 :1_9_0 :1_10_0 :1_14_0 :1_14_1 :1_16_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_20_0" type="internal" x="391779.98" y="5820081.86" incLanes=":1_3_0 -11_1 -13_1 10#1_2" intLanes=":1_4_0 :1_10_0 :1_16_0 :1_c0_0 :1_c0_0"/>
    <junction id=":1_21_0" type="internal" x="391783.18" y="5820078.52" incLanes=":1_4_0" intLanes=":1_3_0 :1_10_0 :1_16_0 :1_c0_0 :1_c1_0"/>
    <junction id=":1_22_0" type="internal" x="391783.18" y="5820072.73" incLanes=":1_7_0 10#1_1 10#1_2" intLanes=":1_1_0 :1_2_0 :1_10_0 :1_11_0 :1_12_0 :1_13_0 :1_14_0 :1_14_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_23_0" type="internal" x="391786.06" y="5820072.49" incLanes=":1_8_0 -13_1 10#1_1 10#1_2 12_1" intLanes=":1_2_0 :1_9_0 :1_14_0 :1_14_1 :1_c1_0 :1_c1_0"/>
    <junction id=":1_24_0" type="internal" x="391782.81" y="5820066.12" incLanes=":1_9_0" intLanes=":1_2_0 :1_8_0 :1_14_0 :1_14_1 :1_c1_0 :1_c2_0"/>
    <junction id=":1_25_0" type="internal" x="391779.57" y="5820066.52" incLanes=":1_11_0 12_1" intLanes=":1_0_0 :1_1_0 :1_5_0 :1_5_1 :1_7_0 :1_14_0 :1_14_1 :1_16_0 :1_17_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_26_0" type="internal" x="391778.85" y="5820062.36" incLanes=":1_12_0 -11_2 10#1_1 12_1" intLanes=":1_1_0 :1_7_0 :1_13_0 :1_c2_0 :1_c2_0"/>
    <junction id=":1_27_0" type="internal" x="391775.55" y="5820065.59" incLanes=":1_13_0" intLanes=":1_1_0 :1_7_0 :1_12_0 :1_c2_0 :1_c3_0"/>
    <junction id=":1_28_0" type="internal" x="391774.71" y="5820071.30" incLanes=":1_16_0 -11_1 -11_2" intLanes=":1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_5_0 :1_5_1 :1_10_0 :1_11_0 :1_c0_0 :1_c3_0"/>
    <junction id=":1_29_0" type="internal" x="391772.36" y="5820071.51" incLanes=":1_17_0 -11_1 -11_2 -13_1 12_1" intLanes=":1_0_0 :1_5_0 :1_5_1 :1_11_0 :1_c3_0 :1_c3_0"/>
    <junction id=":6_11_0" type="internal" x="391748.25" y="5820079.54" incLanes=":6_3_0" intLanes=":6_2_0 :6_9_0 :6_c0_0 :6_c1_0"/>
    <junction id=":6_12_0" type="internal" x="391751.36" y="5820073.58" incLanes=":6_6_0 -14_1 10#0_1 10#0_2" intLanes=":6_1_0 :6_7_0 :6_7_1 :6_c1_0 :6_c1_0"/>
    <junction id=":6_13_0" type="internal" x="391741.67" y="5820072.36" incLanes=":6_9_0 -10#1_1 -10#1_2" intLanes=":6_1_0 :6_2_0 :6_3_0 :6_4_0 :6_4_1 :6_c0_0 :6_c2_0"/>
    <junction id=":6_14_0" type="internal" x="391738.83" y="5820072.61" incLanes=":6_10_0 -10#1_1 -10#1_2 -14_1" intLanes=":6_0_0 :6_4_0 :6_4_1 :6_c2_0 :6_c2_0"/>

    <connection from="-10#0" to="10#0" fromLane="2" toLane="2" via=":2_0_0" dir="t" state="M"/>
    <connection from="-10#1" to="14" fromLane="1" toLane="1" via=":6_3_0" dir="r" state="m"/>
    <connection from="-10#1" to="-10#0" fromLane="1" toLane="1" via=":6_4_0" dir="s" state="M"/>
    <connection from="-10#1" to="-10#0" fromLane="2" toLane="2" via=":6_4_1" dir="s" state="M"/>
    <connection from="-10#1" to="10#1" fromLane="2" toLane="2" via=":6_6_0" dir="t" state="m"/>
    <connection from="-11" to="-12" fromLane="1" toLane="1" via=":1_4_0" tl="1" linkIndex="4" dir="r" state="o"/>
    <connection from="-11" to="-10#1" fromLane="1" toLane="1" via=":1_5_0" tl="1" linkIndex="5" dir="s" state="o"/>
    <connection from="-11" to="-10#1" fromLane="2" toLane="2" via=":1_5_1" tl="1" linkIndex="6" dir="s" state="o"/>
    <connection from="-11" to="13" fromLane="2" toLane="1" via=":1_7_0" tl="1" linkIndex="7" dir="l" state="o"/>
    <connection from="-11" to="11" fromLane="2" toLane="2" via=":1_8_0" tl="1" linkIndex="8" dir="t" state="o"/>
    <connection from="-12" to="12" fromLane="1" toLane="1" via=":4_0_0" dir="t" state="M"/>
    <connection from="-13" to="11" fromLane="1" toLane="1" via=":1_9_0" tl="1" linkIndex="9" dir="r" state="o"/>
    <connection from="-13" to="-12" fromLane="1" toLane="1" via=":1_10_0" tl="1" linkIndex="10" dir="s" state="o"/>
    <connection from="-13" to="-10#1" fromLane="1" toLane="2" via=":1_11_0" tl="1" linkIndex="11" dir="l" state="o"/>
    <connection from="-13" to="13" fromLane="1" toLane="1" via=":1_12_0" tl="1" linkIndex="12" dir="t" state="o"/>
    <connection from="-14" to="-10#0" fromLane="1" toLane="1" via=":6_0_0" dir="r" state="m"/>
    <connection from="-14" to="10#1" fromLane="1" toLane="2" via=":6_1_0" dir="l" state="m"/>
    <connection from="-14" to="14" fromLane="1" toLane="1" via=":6_2_0" dir="t" state="m"/>
    <connection from="-15" to="-13" fromLane="0" toLane="1" via=":5_2_0" dir="r" state="m"/>
    <connection from="10#0" to="10#1" fromLane="1" toLane="1" via=":6_7_0" dir="s" state="M"/>
    <connection from="10#0" to="10#1" fromLane="2" toLane="2" via=":6_7_1" dir="s" state="M"/>
    <connection from="10#0" to="14" fromLane="2" toLane="1" via=":6_9_0" dir="l" state="m"/>
    <connection from="10#0" to="-10#0" fromLane="2" toLane="2" via=":6_10_0" dir="t" state="m"/>
    <connection from="10#1" to="13" fromLane="1" toLane="1" via=":1_13_0" tl="1" linkIndex="13" dir="r" state="o"/>
    <connection from="10#1" to="11" fromLane="1" toLane="1" via=":1_14_0" tl="1" linkIndex="14" dir="s" state="o"/>
    <connection from="10#1" to="11" fromLane="2" toLane="2" via=":1_14_1" tl="1" linkIndex="15" dir="s" state="o"/>
    <connection from="10#1" to="-12" fromLane="2" toLane="1" via=":1_16_0" tl="1" linkIndex="16" dir="l" state="o"/>
    <connection from="10#1" to="-10#1" fromLane="2" toLane="2" via=":1_17_0" tl="1" linkIndex="17" dir="t" state="o"/>
    <connection from="11" to="-15" fromLane="1" toLane="0" via=":3_2_0" dir="r" state="M"/>
    <connection from="11" to="-11" fromLane="2" toLane="2" via=":3_3_0" dir="t" state="m"/>
    <connection from="12" to="-10#1" fromLane="1" toLane="1" via=":1_0_0" tl="1" linkIndex="0" dir="r" state="o"/>
    <connection from="12" to="13" fromLane="1" toLane="1" via=":1_1_0" tl="1" linkIndex="1" dir="s" state="o"/>
    <connection from="12" to="11" fromLane="1" toLane="2" via=":1_2_0" tl="1" linkIndex="2" dir="l" state="o"/>
    <connection from="12" to="-12" fromLane="1" toLane="1" via=":1_3_0" tl="1" linkIndex="3" dir="t" state="o"/>
    <connection from="13" to="15" fromLane="1" toLane="0" via=":5_0_0" dir="l" state="M"/>
    <connection from="13" to="-13" fromLane="1" toLane="1" via=":5_1_0" dir="t" state="m"/>
    <connection from="14" to="-14" fromLane="1" toLane="1" via=":7_0_0" dir="t" state="M"/>
    <connection from="15" to="-11" fromLane="0" toLane="1" via=":3_0_0" dir="l" state="m"/>
    <connection from="15" to="-11" fromLane="0" toLane="2" via=":3_0_1" dir="l" state="m"/>

    <connection from=":1_0" to="-10#1" fromLane="0" toLane="1" via=":1_18_0" dir="r" state="m"/>
    <connection from=":1_18" to="-10#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_1" to="13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_2" to="11" fromLane="0" toLane="2" via=":1_19_0" dir="l" state="m"/>
    <connection from=":1_19" to="11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_3" to="-12" fromLane="0" toLane="1" via=":1_20_0" dir="t" state="m"/>
    <connection from=":1_20" to="-12" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1_4" to="-12" fromLane="0" toLane="1" via=":1_21_0" dir="r" state="m"/>
    <connection from=":1_21" to="-12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_5" to="-10#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_5" to="-10#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_7" to="13" fromLane="0" toLane="1" via=":1_22_0" dir="l" state="m"/>
    <connection from=":1_22" to="13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_8" to="11" fromLane="0" toLane="2" via=":1_23_0" dir="t" state="m"/>
    <connection from=":1_23" to="11" fromLane="0" toLane="2" dir="t" state="m"/>
    <connection from=":1_9" to="11" fromLane="0" toLane="1" via=":1_24_0" dir="r" state="m"/>
    <connection from=":1_24" to="11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_10" to="-12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_11" to="-10#1" fromLane="0" toLane="2" via=":1_25_0" dir="l" state="m"/>
    <connection from=":1_25" to="-10#1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":1_12" to="13" fromLane="0" toLane="1" via=":1_26_0" dir="t" state="m"/>
    <connection from=":1_26" to="13" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":1_13" to="13" fromLane="0" toLane="1" via=":1_27_0" dir="r" state="m"/>
    <connection from=":1_27" to="13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":1_14" to="11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":1_14" to="11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":1_16" to="-12" fromLane="0" toLane="1" via=":1_28_0" dir="l" state="m"/>
    <connection from=":1_28" to="-12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":1_17" to="-10#1" fromLane="0" toLane="2" via=":1_29_0" dir="t" state="m"/>
    <connection from=":1_29" to="-10#1" fromLane="0" toLane="2" dir="t" state="m"/>
    <connection from=":2_0" to="10#0" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":3_0" to="-11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_0" to="-11" fromLane="1" toLane="2" dir="l" state="M"/>
    <connection from=":3_2" to="-15" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_3" to="-11" fromLane="0" toLane="2" dir="t" state="M"/>
    <connection from=":4_0" to="12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":5_0" to="15" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":5_1" to="-13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":5_2" to="-13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":6_0" to="-10#0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":6_1" to="10#1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":6_2" to="14" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":6_3" to="14" fromLane="0" toLane="1" via=":6_11_0" dir="r" state="m"/>
    <connection from=":6_11" to="14" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_4" to="-10#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_4" to="-10#0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":6_6" to="10#1" fromLane="0" toLane="2" via=":6_12_0" dir="t" state="m"/>
    <connection from=":6_12" to="10#1" fromLane="0" toLane="2" dir="t" state="m"/>
    <connection from=":6_7" to="10#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_7" to="10#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":6_9" to="14" fromLane="0" toLane="1" via=":6_13_0" dir="l" state="m"/>
    <connection from=":6_13" to="14" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":6_10" to="-10#0" fromLane="0" toLane="2" via=":6_14_0" dir="t" state="m"/>
    <connection from=":6_14" to="-10#0" fromLane="0" toLane="2" dir="t" state="m"/>
    <connection from=":7_0" to="-14" fromLane="0" toLane="1" dir="t" state="M"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c3" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c3" fromLane="0" toLane="0" tl="1" linkIndex="21" dir="s" state="M"/>
    <connection from=":1_w0" to="-10#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="12" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" tl="1" linkIndex="18" dir="s" state="M"/>
    <connection from=":1_w1" to="-12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-11" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" tl="1" linkIndex="19" dir="s" state="M"/>
    <connection from=":1_w2" to="11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-13" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w3" to=":1_c2" fromLane="0" toLane="0" tl="1" linkIndex="20" dir="s" state="M"/>
    <connection from=":1_w3" to="13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="10#1" to=":1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to="10#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to="16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-10#0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_c0" to=":3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="11" to=":3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_w1" to=":3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3_w1" to="-11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to="12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="16" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-12" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_c0" to=":5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="13" to=":5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_w1" to=":5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":5_w1" to="-13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c0" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c1" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c2" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w0" to=":6_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w0" to="-10#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-14" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w1" to=":6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w1" to="14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-10#1" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w2" to=":6_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w2" to="10#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="10#0" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_w0" to="-14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="14" to=":7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
