<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-24T07:32:14.798901+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="divided.osm"/>
    </input>

    <output>
        <output-file value="divided.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="391541.70,5819872.26,392016.82,5820272.06" origBoundary="13.401500,52.518200,13.408500,52.521800" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" oneway="0"/>

    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="391798.84,5820271.91 391798.16,5820273.18 391797.40,5820273.65 391796.56,5820273.33 391795.66,5820272.21"/>
    </edge>
    <edge id=":7_w0" function="walkingarea">
        <lane id=":7_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="391794.06,5820272.35 391792.07,5820272.53 391802.43,5820271.59 391800.44,5820271.77"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="4.67" shape="391759.68,5819872.41 391760.36,5819871.14 391761.12,5819870.67 391761.96,5819870.99 391762.86,5819872.11"/>
    </edge>
    <edge id=":8_w0" function="walkingarea">
        <lane id=":8_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="391764.46,5819871.97 391766.45,5819871.79 391756.09,5819872.73 391758.08,5819872.55"/>
    </edge>
    <edge id=":cluster_1_2_0" function="internal">
        <lane id=":cluster_1_2_0_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.98" length="5.77" shape="391778.46,5820084.30 391777.83,5820081.66 391776.52,5820079.79 391775.85,5820079.42"/>
    </edge>
    <edge id=":cluster_1_2_1" function="internal">
        <lane id=":cluster_1_2_1_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.03" shape="391778.46,5820084.30 391776.88,5820060.31"/>
    </edge>
    <edge id=":cluster_1_2_2" function="internal">
        <lane id=":cluster_1_2_2_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.12" length="7.21" shape="391778.46,5820084.30 391778.46,5820077.75 391778.65,5820077.11"/>
    </edge>
    <edge id=":cluster_1_2_3" function="internal">
        <lane id=":cluster_1_2_3_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="1.44" shape="391778.46,5820084.30 391779.14,5820083.03"/>
    </edge>
    <edge id=":cluster_1_2_18" function="internal">
        <lane id=":cluster_1_2_18_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.98" length="4.23" shape="391775.85,5820079.42 391774.52,5820078.70 391771.82,5820078.38"/>
    </edge>
    <edge id=":cluster_1_2_19" function="internal">
        <lane id=":cluster_1_2_19_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.12" length="12.51" shape="391778.65,5820077.11 391779.85,5820073.04 391782.62,5820070.17 391786.77,5820069.14"/>
    </edge>
    <edge id=":cluster_1_2_20" function="internal">
        <lane id=":cluster_1_2_20_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="3.23" shape="391779.14,5820083.03 391779.90,5820082.56 391780.74,5820082.88 391781.64,5820084.01"/>
    </edge>
    <edge id=":cluster_1_2_4" function="internal">
        <lane id=":cluster_1_2_4_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.43" length="4.98" shape="391786.97,5820078.04 391784.44,5820078.46 391782.71,5820079.60 391782.55,5820079.91"/>
    </edge>
    <edge id=":cluster_1_2_5" function="internal">
        <lane id=":cluster_1_2_5_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.15" shape="391786.97,5820078.04 391771.82,5820078.38"/>
        <lane id=":cluster_1_2_5_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.15" shape="391786.90,5820074.84 391771.75,5820075.18"/>
    </edge>
    <edge id=":cluster_1_2_7" function="internal">
        <lane id=":cluster_1_2_7_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.54" length="7.15" shape="391786.90,5820074.84 391783.02,5820074.01 391780.67,5820071.86"/>
    </edge>
    <edge id=":cluster_1_2_8" function="internal">
        <lane id=":cluster_1_2_8_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.51" length="4.94" shape="391786.90,5820074.84 391784.73,5820073.47 391783.98,5820072.06 391784.31,5820071.36"/>
    </edge>
    <edge id=":cluster_1_2_21" function="internal">
        <lane id=":cluster_1_2_21_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.43" length="4.29" shape="391782.55,5820079.91 391781.78,5820081.45 391781.64,5820084.01"/>
    </edge>
    <edge id=":cluster_1_2_22" function="internal">
        <lane id=":cluster_1_2_22_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.54" length="12.36" shape="391780.67,5820071.86 391780.05,5820071.31 391778.01,5820066.74 391776.88,5820060.31"/>
    </edge>
    <edge id=":cluster_1_2_23" function="internal">
        <lane id=":cluster_1_2_23_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.51" length="3.39" shape="391784.31,5820071.36 391784.66,5820070.61 391786.77,5820069.14"/>
    </edge>
    <edge id=":cluster_1_2_9" function="internal">
        <lane id=":cluster_1_2_9_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.98" length="5.77" shape="391780.06,5820060.02 391780.69,5820062.66 391782.00,5820064.53 391782.68,5820064.90"/>
    </edge>
    <edge id=":cluster_1_2_10" function="internal">
        <lane id=":cluster_1_2_10_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="24.03" shape="391780.06,5820060.02 391781.64,5820084.01"/>
    </edge>
    <edge id=":cluster_1_2_11" function="internal">
        <lane id=":cluster_1_2_11_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.12" length="7.21" shape="391780.06,5820060.02 391780.06,5820066.57 391779.87,5820067.21"/>
    </edge>
    <edge id=":cluster_1_2_12" function="internal">
        <lane id=":cluster_1_2_12_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="1.44" shape="391780.06,5820060.02 391779.38,5820061.29"/>
    </edge>
    <edge id=":cluster_1_2_24" function="internal">
        <lane id=":cluster_1_2_24_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.98" length="4.23" shape="391782.68,5820064.90 391784.00,5820065.62 391786.70,5820065.94"/>
    </edge>
    <edge id=":cluster_1_2_25" function="internal">
        <lane id=":cluster_1_2_25_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.12" length="12.51" shape="391779.87,5820067.21 391778.67,5820071.28 391775.90,5820074.15 391771.75,5820075.18"/>
    </edge>
    <edge id=":cluster_1_2_26" function="internal">
        <lane id=":cluster_1_2_26_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="3.65" length="3.23" shape="391779.38,5820061.29 391778.62,5820061.76 391777.78,5820061.44 391776.88,5820060.31"/>
    </edge>
    <edge id=":cluster_1_2_13" function="internal">
        <lane id=":cluster_1_2_13_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.43" length="4.98" shape="391771.55,5820066.28 391774.08,5820065.86 391775.81,5820064.72 391775.97,5820064.41"/>
    </edge>
    <edge id=":cluster_1_2_14" function="internal">
        <lane id=":cluster_1_2_14_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.15" shape="391771.55,5820066.28 391786.70,5820065.94"/>
        <lane id=":cluster_1_2_14_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="15.15" shape="391771.62,5820069.48 391786.77,5820069.14"/>
    </edge>
    <edge id=":cluster_1_2_16" function="internal">
        <lane id=":cluster_1_2_16_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.54" length="7.15" shape="391771.62,5820069.48 391775.50,5820070.31 391777.85,5820072.46"/>
    </edge>
    <edge id=":cluster_1_2_17" function="internal">
        <lane id=":cluster_1_2_17_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.51" length="4.94" shape="391771.62,5820069.48 391773.79,5820070.85 391774.54,5820072.26 391774.21,5820072.96"/>
    </edge>
    <edge id=":cluster_1_2_27" function="internal">
        <lane id=":cluster_1_2_27_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="6.43" length="4.29" shape="391775.97,5820064.41 391776.74,5820062.87 391776.88,5820060.31"/>
    </edge>
    <edge id=":cluster_1_2_28" function="internal">
        <lane id=":cluster_1_2_28_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="9.54" length="12.36" shape="391777.85,5820072.46 391778.47,5820073.01 391780.51,5820077.58 391781.64,5820084.01"/>
    </edge>
    <edge id=":cluster_1_2_29" function="internal">
        <lane id=":cluster_1_2_29_0" index="0" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="4.51" length="3.39" shape="391774.21,5820072.96 391773.86,5820073.71 391771.75,5820075.18"/>
    </edge>
    <edge id=":cluster_1_2_c0" function="crossing" crossingEdges="-22#0 22#0">
        <lane id=":cluster_1_2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391783.05,5820081.87 391776.68,5820082.45" outlineShape="391783.24,5820083.86 391776.86,5820084.44 391776.61,5820083.05 391776.12,5820081.92 391775.40,5820081.04 391774.75,5820080.62 391776.50,5820080.46 391782.87,5820079.88 391785.00,5820080.06 391784.74,5820080.15 391783.99,5820080.74 391783.49,5820081.56 391783.24,5820082.60"/>
    </edge>
    <edge id=":cluster_1_2_c1" function="crossing" crossingEdges="20#0">
        <lane id=":cluster_1_2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391784.86,5820073.29 391785.00,5820079.69" outlineShape="391786.86,5820073.24 391787.00,5820079.64 391785.75,5820079.78 391784.74,5820080.15 391783.99,5820080.74 391783.49,5820081.56 391783.42,5820081.82 391783.00,5820079.73 391782.86,5820073.33 391786.86,5820073.24 391782.86,5820073.33"/>
    </edge>
    <edge id=":cluster_1_2_c2" function="crossing" crossingEdges="21#1">
        <lane id=":cluster_1_2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391784.66,5820064.39 391784.81,5820070.79" outlineShape="391786.66,5820064.24 391786.81,5820070.74 391782.81,5820070.83 391786.81,5820070.74 391782.81,5820071.05 391782.63,5820062.68 391783.12,5820063.28 391784.07,5820063.89 391785.25,5820064.25"/>
    </edge>
    <edge id=":cluster_1_2_c3" function="crossing" crossingEdges="22#2 -22#2">
        <lane id=":cluster_1_2_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391775.47,5820062.45 391781.84,5820061.87" outlineShape="391775.28,5820060.46 391781.66,5820059.88 391781.91,5820061.27 391782.40,5820062.40 391783.12,5820063.28 391783.77,5820063.70 391782.02,5820063.86 391775.65,5820064.44 391773.52,5820064.26 391773.78,5820064.17 391774.53,5820063.58 391775.03,5820062.76 391775.28,5820061.72"/>
    </edge>
    <edge id=":cluster_1_2_c4" function="crossing" crossingEdges="21#0">
        <lane id=":cluster_1_2_c4_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391773.66,5820071.03 391773.52,5820064.63" outlineShape="391771.66,5820071.08 391771.52,5820064.68 391772.77,5820064.54 391773.78,5820064.17 391774.53,5820063.58 391775.03,5820062.76 391775.10,5820062.50 391775.52,5820064.59 391775.66,5820070.99 391771.66,5820071.18 391775.66,5820070.99 391775.70,5820072.99"/>
    </edge>
    <edge id=":cluster_1_2_c5" function="crossing" crossingEdges="20#1">
        <lane id=":cluster_1_2_c5_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="391773.86,5820079.93 391773.71,5820073.53" outlineShape="391771.86,5820080.08 391771.71,5820073.48 391771.66,5820071.08 391775.66,5820070.99 391775.70,5820072.78 391775.89,5820081.64 391775.40,5820081.04 391774.45,5820080.43 391773.27,5820080.07"/>
    </edge>
    <edge id=":cluster_1_2_w0" function="walkingarea">
        <lane id=":cluster_1_2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.94" width="4.00" shape="391771.86,5820079.98 391771.90,5820081.98 391774.87,5820084.63 391776.86,5820084.44 391776.61,5820083.05 391776.12,5820081.92 391775.40,5820081.04 391774.45,5820080.43 391773.27,5820080.07"/>
    </edge>
    <edge id=":cluster_1_2_w1" function="walkingarea">
        <lane id=":cluster_1_2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="391783.24,5820083.86 391785.23,5820083.68 391787.05,5820081.64 391787.00,5820079.64 391785.75,5820079.78 391784.74,5820080.15 391783.99,5820080.74 391783.49,5820081.56 391783.24,5820082.60"/>
    </edge>
    <edge id=":cluster_1_2_w2" function="walkingarea">
        <lane id=":cluster_1_2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.94" width="4.00" shape="391786.66,5820064.34 391786.62,5820062.34 391783.65,5820059.69 391781.66,5820059.88 391781.91,5820061.27 391782.40,5820062.40 391783.12,5820063.28 391784.07,5820063.89 391785.25,5820064.25"/>
    </edge>
    <edge id=":cluster_1_2_w3" function="walkingarea">
        <lane id=":cluster_1_2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="391775.28,5820060.46 391773.29,5820060.64 391771.47,5820062.68 391771.52,5820064.68 391772.77,5820064.54 391773.78,5820064.17 391774.53,5820063.58 391775.03,5820062.76 391775.28,5820061.72"/>
    </edge>
    <edge id=":cluster_1_2_w4" function="walkingarea">
        <lane id=":cluster_1_2_w4_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="391782.81,5820070.83 391786.81,5820070.74 391786.86,5820073.24 391782.86,5820073.33"/>
    </edge>
    <edge id=":cluster_1_2_w5" function="walkingarea">
        <lane id=":cluster_1_2_w5_0" index="0" allow="pedestrian" speed="2.78" length="2.50" width="4.00" shape="391775.71,5820073.49 391771.72,5820073.58 391771.66,5820071.08 391775.66,5820070.99"/>
    </edge>

    <edge id="-22#0" from="cluster_1_2" to="7" priority="11" type="highway.secondary" shape="391779.36,5820076.61 391797.25,5820272.06">
        <lane id="-22#0_0" index="0" allow="pedestrian" speed="8.33" length="188.69" width="2.00" shape="391784.23,5820083.77 391801.43,5820271.68"/>
        <lane id="-22#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="188.69" shape="391781.64,5820084.01 391798.84,5820271.91"/>
    </edge>
    <edge id="-22#2" from="8" to="cluster_1_2" priority="11" type="highway.secondary" shape="391761.27,5819872.26 391779.16,5820067.71">
        <lane id="-22#2_0" index="0" allow="pedestrian" speed="8.33" length="188.69" width="2.00" shape="391765.45,5819871.88 391782.65,5820059.79"/>
        <lane id="-22#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="188.69" shape="391762.86,5819872.11 391780.06,5820060.02"/>
    </edge>
    <edge id="20#0" from="3" to="cluster_1_2" priority="12" type="highway.primary" spreadType="center" shape="392016.84,5820072.37 391779.38,5820077.61">
        <lane id="20#0_0" index="0" allow="pedestrian" speed="13.89" length="229.94" width="2.00" shape="392016.91,5820075.57 391787.02,5820080.64"/>
        <lane id="20#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="229.94" shape="392016.86,5820072.97 391786.97,5820078.04"/>
        <lane id="20#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="229.94" shape="392016.78,5820069.77 391786.90,5820074.84"/>
    </edge>
    <edge id="20#1" from="cluster_1_2" to="4" priority="12" type="highway.primary" spreadType="center" shape="391779.38,5820077.61 391541.92,5820082.86">
        <lane id="20#1_0" index="0" allow="pedestrian" speed="13.89" length="229.94" width="2.00" shape="391771.88,5820080.98 391541.99,5820086.06"/>
        <lane id="20#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="229.94" shape="391771.82,5820078.38 391541.94,5820083.46"/>
        <lane id="20#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="229.94" shape="391771.75,5820075.18 391541.86,5820080.26"/>
    </edge>
    <edge id="21#0" from="5" to="cluster_1_2" priority="12" type="highway.primary" spreadType="center" shape="391541.68,5820071.96 391779.14,5820066.71">
        <lane id="21#0_0" index="0" allow="pedestrian" speed="13.89" length="229.95" width="2.00" shape="391541.61,5820068.76 391771.50,5820063.68"/>
        <lane id="21#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="229.95" shape="391541.66,5820071.36 391771.55,5820066.28"/>
        <lane id="21#0_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="229.95" shape="391541.74,5820074.56 391771.62,5820069.48"/>
    </edge>
    <edge id="21#1" from="cluster_1_2" to="6" priority="12" type="highway.primary" spreadType="center" shape="391779.14,5820066.71 392016.60,5820061.47">
        <lane id="21#1_0" index="0" allow="pedestrian" speed="13.89" length="229.94" width="2.00" shape="391786.64,5820063.34 392016.53,5820058.27"/>
        <lane id="21#1_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="229.94" shape="391786.70,5820065.94 392016.58,5820060.87"/>
        <lane id="21#1_2" index="2" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="13.89" length="229.94" shape="391786.77,5820069.14 392016.66,5820064.07"/>
    </edge>
    <edge id="22#0" from="7" to="cluster_1_2" priority="11" type="highway.secondary" shape="391797.25,5820272.06 391779.36,5820076.61">
        <lane id="22#0_0" index="0" allow="pedestrian" speed="8.33" length="188.69" width="2.00" shape="391793.07,5820272.44 391775.87,5820084.53"/>
        <lane id="22#0_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="188.69" shape="391795.66,5820272.21 391778.46,5820084.30"/>
    </edge>
    <edge id="22#2" from="cluster_1_2" to="8" priority="11" type="highway.secondary" shape="391779.16,5820067.71 391761.27,5819872.26">
        <lane id="22#2_0" index="0" allow="pedestrian" speed="8.33" length="188.69" width="2.00" shape="391774.29,5820060.55 391757.09,5819872.64"/>
        <lane id="22#2_1" index="1" disallow="pedestrian tram rail_urban rail rail_electric rail_fast ship container cable_car subway aircraft wheelchair scooter drone" speed="8.33" length="188.69" shape="391776.88,5820060.31 391759.68,5819872.41"/>
    </edge>

    <tlLogic id="cluster_1_2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrrgGGggrrrrgGGggGrrGrr"/>
        <phase duration="5"  state="rrrrgGGggrrrrgGGggrrrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrrrr"/>
        <phase duration="37" state="gGggrrrrrgGggrrrrrrGGrGG"/>
        <phase duration="5"  state="gGggrrrrrgGggrrrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="3" type="dead_end" x="392016.82" y="5820071.37" incLanes="" intLanes="" shape="392016.75,5820068.17 392016.93,5820076.57"/>
    <junction id="4" type="dead_end" x="391541.90" y="5820081.86" incLanes="20#1_0 20#1_1 20#1_2" intLanes="" shape="391542.01,5820087.06 391541.83,5820078.66"/>
    <junction id="5" type="dead_end" x="391541.70" y="5820072.96" incLanes="" intLanes="" shape="391541.77,5820076.16 391541.59,5820067.76"/>
    <junction id="6" type="dead_end" x="392016.62" y="5820062.47" incLanes="21#1_0 21#1_1 21#1_2" intLanes="" shape="392016.51,5820057.27 392016.69,5820065.67"/>
    <junction id="7" type="priority" x="391797.25" y="5820272.06" incLanes="-22#0_0 -22#0_1" intLanes=":7_0_0" shape="391797.25,5820272.06 391802.43,5820271.59 391797.25,5820272.06">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="8" type="priority" x="391761.27" y="5819872.26" incLanes="22#2_0 22#2_1" intLanes=":8_0_0" shape="391761.27,5819872.26 391756.09,5819872.73 391761.27,5819872.26">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="cluster_1_2" type="traffic_light" x="391779.26" y="5820072.16" incLanes="22#0_0 22#0_1 20#0_0 20#0_1 20#0_2 -22#2_0 -22#2_1 21#0_0 21#0_1 21#0_2 :cluster_1_2_w1_0 :cluster_1_2_w4_0 :cluster_1_2_w2_0 :cluster_1_2_w3_0 :cluster_1_2_w5_0 :cluster_1_2_w0_0" intLanes=":cluster_1_2_18_0 :cluster_1_2_1_0 :cluster_1_2_19_0 :cluster_1_2_20_0 :cluster_1_2_21_0 :cluster_1_2_5_0 :cluster_1_2_5_1 :cluster_1_2_22_0 :cluster_1_2_23_0 :cluster_1_2_24_0 :cluster_1_2_10_0 :cluster_1_2_25_0 :cluster_1_2_26_0 :cluster_1_2_27_0 :cluster_1_2_14_0 :cluster_1_2_14_1 :cluster_1_2_28_0 :cluster_1_2_29_0 :cluster_1_2_c0_0 :cluster_1_2_c1_0 :cluster_1_2_c2_0 :cluster_1_2_c3_0 :cluster_1_2_c4_0 :cluster_1_2_c5_0" shape="391774.87,5820084.63 391785.23,5820083.68 391785.35,5820082.57 391785.59,5820082.17 391785.96,5820081.89 391786.44,5820081.71 391787.05,5820081.64 391786.62,5820062.34 391785.08,5820062.08 391784.52,5820061.71 391784.09,5820061.19 391783.80,5820060.52 391783.65,5820059.69 391773.29,5820060.64 391773.17,5820061.75 391772.93,5820062.15 391772.56,5820062.43 391772.08,5820062.61 391771.47,5820062.68 391771.90,5820081.98 391773.44,5820082.24 391774.01,5820082.61 391774.43,5820083.13 391774.72,5820083.80">
        <request index="0"  response="100001000000000001100000" foes="100001000000000001100000" cont="1"/>
        <request index="1"  response="001001011110000011100000" foes="001001011111100011100000" cont="0"/>
        <request index="2"  response="000101011100010011100000" foes="000101011100110111100000" cont="1"/>
        <request index="3"  response="000001010000010000010000" foes="000001010000010000010000" cont="1"/>
        <request index="4"  response="000011000000000000000000" foes="000011010000010000001000" cont="1"/>
        <request index="5"  response="100010000000000000000101" foes="100010110000110000000111" cont="0"/>
        <request index="6"  response="100010000000100000000100" foes="100010110000110000000111" cont="0"/>
        <request index="7"  response="001010011110100000000100" foes="001010011111110000000110" cont="1"/>
        <request index="8"  response="000110001100000000000100" foes="000110001100000000000100" cont="1"/>
        <request index="9"  response="001100001100000000000000" foes="001100001100000000000000" cont="1"/>
        <request index="10" response="001001011100000011110000" foes="001001011100000011111100" cont="0"/>
        <request index="11" response="101000011100000011100110" foes="101000111100000011100110" cont="1"/>
        <request index="12" response="001000000010000010000010" foes="001000000010000010000010" cont="1"/>
        <request index="13" response="011000000000000000000000" foes="011000000001000010000010" cont="1"/>
        <request index="14" response="010100000000101000000000" foes="010100000000111110000110" cont="0"/>
        <request index="15" response="010100000000100000000100" foes="010100000000111110000110" cont="0"/>
        <request index="16" response="010001000000100001110100" foes="010001000000110011111110" cont="1"/>
        <request index="17" response="110000000000100001100000" foes="110000000000100001100000" cont="1"/>
        <request index="18" response="000000000000000000000000" foes="000000010000010000011111" cont="0"/>
        <request index="19" response="000000000000000000000000" foes="000000000000000111110000" cont="0"/>
        <request index="20" response="000000000000000000000000" foes="000000001100001100000100" cont="0"/>
        <request index="21" response="000000000000000000000000" foes="000000000011111010000010" cont="0"/>
        <request index="22" response="000000000000000000000000" foes="000000111110000000000000" cont="0"/>
        <request index="23" response="000000000000000000000000" foes="000000100000100001100001" cont="0"/>
    </junction>

    <junction id=":cluster_1_2_18_0" type="internal" x="391775.85" y="5820079.42" incLanes=":cluster_1_2_0_0" intLanes=":cluster_1_2_5_0 :cluster_1_2_5_1 :cluster_1_2_11_0 :cluster_1_2_17_0 :cluster_1_2_c0_0 :cluster_1_2_c5_0"/>
    <junction id=":cluster_1_2_19_0" type="internal" x="391778.65" y="5820077.11" incLanes=":cluster_1_2_2_0 -22#2_1" intLanes=":cluster_1_2_5_0 :cluster_1_2_5_1 :cluster_1_2_7_0 :cluster_1_2_8_0 :cluster_1_2_9_0 :cluster_1_2_10_0 :cluster_1_2_14_0 :cluster_1_2_14_1 :cluster_1_2_16_0 :cluster_1_2_c0_0 :cluster_1_2_c2_0"/>
    <junction id=":cluster_1_2_20_0" type="internal" x="391779.14" y="5820083.03" incLanes=":cluster_1_2_3_0 -22#2_1 20#0_1 21#0_2" intLanes=":cluster_1_2_4_0 :cluster_1_2_10_0 :cluster_1_2_16_0 :cluster_1_2_c0_0 :cluster_1_2_c0_0"/>
    <junction id=":cluster_1_2_21_0" type="internal" x="391782.55" y="5820079.91" incLanes=":cluster_1_2_4_0" intLanes=":cluster_1_2_3_0 :cluster_1_2_10_0 :cluster_1_2_16_0 :cluster_1_2_c0_0 :cluster_1_2_c1_0"/>
    <junction id=":cluster_1_2_22_0" type="internal" x="391780.67" y="5820071.86" incLanes=":cluster_1_2_7_0 21#0_1 21#0_2" intLanes=":cluster_1_2_1_0 :cluster_1_2_2_0 :cluster_1_2_10_0 :cluster_1_2_11_0 :cluster_1_2_12_0 :cluster_1_2_13_0 :cluster_1_2_14_0 :cluster_1_2_14_1 :cluster_1_2_c1_0 :cluster_1_2_c3_0"/>
    <junction id=":cluster_1_2_23_0" type="internal" x="391784.31" y="5820071.36" incLanes=":cluster_1_2_8_0 -22#2_1 21#0_1 21#0_2 22#0_1" intLanes=":cluster_1_2_2_0 :cluster_1_2_9_0 :cluster_1_2_14_0 :cluster_1_2_14_1 :cluster_1_2_c1_0 :cluster_1_2_c2_0"/>
    <junction id=":cluster_1_2_24_0" type="internal" x="391782.68" y="5820064.90" incLanes=":cluster_1_2_9_0" intLanes=":cluster_1_2_2_0 :cluster_1_2_8_0 :cluster_1_2_14_0 :cluster_1_2_14_1 :cluster_1_2_c2_0 :cluster_1_2_c3_0"/>
    <junction id=":cluster_1_2_25_0" type="internal" x="391779.87" y="5820067.21" incLanes=":cluster_1_2_11_0 22#0_1" intLanes=":cluster_1_2_0_0 :cluster_1_2_1_0 :cluster_1_2_5_0 :cluster_1_2_5_1 :cluster_1_2_7_0 :cluster_1_2_14_0 :cluster_1_2_14_1 :cluster_1_2_16_0 :cluster_1_2_17_0 :cluster_1_2_c3_0 :cluster_1_2_c5_0"/>
    <junction id=":cluster_1_2_26_0" type="internal" x="391779.38" y="5820061.29" incLanes=":cluster_1_2_12_0 20#0_2 21#0_1 22#0_1" intLanes=":cluster_1_2_1_0 :cluster_1_2_7_0 :cluster_1_2_13_0 :cluster_1_2_c3_0 :cluster_1_2_c3_0"/>
    <junction id=":cluster_1_2_27_0" type="internal" x="391775.97" y="5820064.41" incLanes=":cluster_1_2_13_0" intLanes=":cluster_1_2_1_0 :cluster_1_2_7_0 :cluster_1_2_12_0 :cluster_1_2_c3_0 :cluster_1_2_c4_0"/>
    <junction id=":cluster_1_2_28_0" type="internal" x="391777.85" y="5820072.46" incLanes=":cluster_1_2_16_0 20#0_1 20#0_2" intLanes=":cluster_1_2_1_0 :cluster_1_2_2_0 :cluster_1_2_3_0 :cluster_1_2_4_0 :cluster_1_2_5_0 :cluster_1_2_5_1 :cluster_1_2_10_0 :cluster_1_2_11_0 :cluster_1_2_c0_0 :cluster_1_2_c4_0"/>
    <junction id=":cluster_1_2_29_0" type="internal" x="391774.21" y="5820072.96" incLanes=":cluster_1_2_17_0 -22#2_1 20#0_1 20#0_2 22#0_1" intLanes=":cluster_1_2_0_0 :cluster_1_2_5_0 :cluster_1_2_5_1 :cluster_1_2_11_0 :cluster_1_2_c4_0 :cluster_1_2_c5_0"/>

    <connection from="-22#0" to="22#0" fromLane="1" toLane="1" via=":7_0_0" dir="t" state="M"/>
    <connection from="-22#2" to="21#1" fromLane="1" toLane="1" via=":cluster_1_2_9_0" tl="cluster_1_2" linkIndex="9" dir="r" state="o"/>
    <connection from="-22#2" to="-22#0" fromLane="1" toLane="1" via=":cluster_1_2_10_0" tl="cluster_1_2" linkIndex="10" dir="s" state="o"/>
    <connection from="-22#2" to="20#1" fromLane="1" toLane="2" via=":cluster_1_2_11_0" tl="cluster_1_2" linkIndex="11" dir="l" state="o"/>
    <connection from="-22#2" to="22#2" fromLane="1" toLane="1" via=":cluster_1_2_12_0" tl="cluster_1_2" linkIndex="12" dir="t" state="o"/>
    <connection from="20#0" to="-22#0" fromLane="1" toLane="1" via=":cluster_1_2_4_0" tl="cluster_1_2" linkIndex="4" dir="r" state="o"/>
    <connection from="20#0" to="20#1" fromLane="1" toLane="1" via=":cluster_1_2_5_0" tl="cluster_1_2" linkIndex="5" dir="s" state="o"/>
    <connection from="20#0" to="20#1" fromLane="2" toLane="2" via=":cluster_1_2_5_1" tl="cluster_1_2" linkIndex="6" dir="s" state="o"/>
    <connection from="20#0" to="22#2" fromLane="2" toLane="1" via=":cluster_1_2_7_0" tl="cluster_1_2" linkIndex="7" dir="l" state="o"/>
    <connection from="20#0" to="21#1" fromLane="2" toLane="2" via=":cluster_1_2_8_0" tl="cluster_1_2" linkIndex="8" dir="t" state="o"/>
    <connection from="21#0" to="22#2" fromLane="1" toLane="1" via=":cluster_1_2_13_0" tl="cluster_1_2" linkIndex="13" dir="r" state="o"/>
    <connection from="21#0" to="21#1" fromLane="1" toLane="1" via=":cluster_1_2_14_0" tl="cluster_1_2" linkIndex="14" dir="s" state="o"/>
    <connection from="21#0" to="21#1" fromLane="2" toLane="2" via=":cluster_1_2_14_1" tl="cluster_1_2" linkIndex="15" dir="s" state="o"/>
    <connection from="21#0" to="-22#0" fromLane="2" toLane="1" via=":cluster_1_2_16_0" tl="cluster_1_2" linkIndex="16" dir="l" state="o"/>
    <connection from="21#0" to="20#1" fromLane="2" toLane="2" via=":cluster_1_2_17_0" tl="cluster_1_2" linkIndex="17" dir="t" state="o"/>
    <connection from="22#0" to="20#1" fromLane="1" toLane="1" via=":cluster_1_2_0_0" tl="cluster_1_2" linkIndex="0" dir="r" state="o"/>
    <connection from="22#0" to="22#2" fromLane="1" toLane="1" via=":cluster_1_2_1_0" tl="cluster_1_2" linkIndex="1" dir="s" state="o"/>
    <connection from="22#0" to="21#1" fromLane="1" toLane="2" via=":cluster_1_2_2_0" tl="cluster_1_2" linkIndex="2" dir="l" state="o"/>
    <connection from="22#0" to="-22#0" fromLane="1" toLane="1" via=":cluster_1_2_3_0" tl="cluster_1_2" linkIndex="3" dir="t" state="o"/>
    <connection from="22#2" to="-22#2" fromLane="1" toLane="1" via=":8_0_0" dir="t" state="M"/>

    <connection from=":7_0" to="22#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":8_0" to="-22#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":cluster_1_2_0" to="20#1" fromLane="0" toLane="1" via=":cluster_1_2_18_0" dir="r" state="m"/>
    <connection from=":cluster_1_2_18" to="20#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1_2_1" to="22#2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1_2_2" to="21#1" fromLane="0" toLane="2" via=":cluster_1_2_19_0" dir="l" state="m"/>
    <connection from=":cluster_1_2_19" to="21#1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1_2_3" to="-22#0" fromLane="0" toLane="1" via=":cluster_1_2_20_0" dir="t" state="m"/>
    <connection from=":cluster_1_2_20" to="-22#0" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":cluster_1_2_4" to="-22#0" fromLane="0" toLane="1" via=":cluster_1_2_21_0" dir="r" state="m"/>
    <connection from=":cluster_1_2_21" to="-22#0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1_2_5" to="20#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1_2_5" to="20#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1_2_7" to="22#2" fromLane="0" toLane="1" via=":cluster_1_2_22_0" dir="l" state="m"/>
    <connection from=":cluster_1_2_22" to="22#2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1_2_8" to="21#1" fromLane="0" toLane="2" via=":cluster_1_2_23_0" dir="t" state="m"/>
    <connection from=":cluster_1_2_23" to="21#1" fromLane="0" toLane="2" dir="t" state="m"/>
    <connection from=":cluster_1_2_9" to="21#1" fromLane="0" toLane="1" via=":cluster_1_2_24_0" dir="r" state="m"/>
    <connection from=":cluster_1_2_24" to="21#1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1_2_10" to="-22#0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1_2_11" to="20#1" fromLane="0" toLane="2" via=":cluster_1_2_25_0" dir="l" state="m"/>
    <connection from=":cluster_1_2_25" to="20#1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":cluster_1_2_12" to="22#2" fromLane="0" toLane="1" via=":cluster_1_2_26_0" dir="t" state="m"/>
    <connection from=":cluster_1_2_26" to="22#2" fromLane="0" toLane="1" dir="t" state="m"/>
    <connection from=":cluster_1_2_13" to="22#2" fromLane="0" toLane="1" via=":cluster_1_2_27_0" dir="r" state="m"/>
    <connection from=":cluster_1_2_27" to="22#2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":cluster_1_2_14" to="21#1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":cluster_1_2_14" to="21#1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":cluster_1_2_16" to="-22#0" fromLane="0" toLane="1" via=":cluster_1_2_28_0" dir="l" state="m"/>
    <connection from=":cluster_1_2_28" to="-22#0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":cluster_1_2_17" to="20#1" fromLane="0" toLane="2" via=":cluster_1_2_29_0" dir="t" state="m"/>
    <connection from=":cluster_1_2_29" to="20#1" fromLane="0" toLane="2" dir="t" state="m"/>

    <connection from=":7_w0" to="22#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-22#0" to=":7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w0" to="-22#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="22#2" to=":8_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_c0" to=":cluster_1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_c1" to=":cluster_1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_c2" to=":cluster_1_2_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_c3" to=":cluster_1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_c4" to=":cluster_1_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_c5" to=":cluster_1_2_w5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_w0" to=":cluster_1_2_c5" fromLane="0" toLane="0" tl="cluster_1_2" linkIndex="23" dir="s" state="M"/>
    <connection from=":cluster_1_2_w0" to="20#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="22#0" to=":cluster_1_2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_w1" to=":cluster_1_2_c0" fromLane="0" toLane="0" tl="cluster_1_2" linkIndex="18" dir="s" state="M"/>
    <connection from=":cluster_1_2_w1" to="-22#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="20#0" to=":cluster_1_2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_w2" to=":cluster_1_2_c2" fromLane="0" toLane="0" tl="cluster_1_2" linkIndex="20" dir="s" state="M"/>
    <connection from=":cluster_1_2_w2" to="21#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="-22#2" to=":cluster_1_2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_w3" to=":cluster_1_2_c3" fromLane="0" toLane="0" tl="cluster_1_2" linkIndex="21" dir="s" state="M"/>
    <connection from=":cluster_1_2_w3" to="22#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="21#0" to=":cluster_1_2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":cluster_1_2_w4" to=":cluster_1_2_c1" fromLane="0" toLane="0" tl="cluster_1_2" linkIndex="19" dir="s" state="M"/>
    <connection from=":cluster_1_2_w5" to=":cluster_1_2_c4" fromLane="0" toLane="0" tl="cluster_1_2" linkIndex="22" dir="s" state="M"/>
</net>
