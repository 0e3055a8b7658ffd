<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-16T15:58:19.059059+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="five-arm.nod.xml"/>
        <edge-files value="five-arm.edg.xml"/>
        <connection-files value="five-arm.con.xml"/>
        <tllogic-files value="five-arm.tll.xml"/>
        <type-files value="five-arm.typ.xml"/>
    </input>

    <output>
        <output-file value="five-arm.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

    <pedestrian>
        <walkingareas value="true"/>
    </pedestrian>

    <report>
        <no-warnings value="false"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-134.82,-132.44,147.72,148.54" origBoundary="-134.82,-132.44,147.72,148.54" projParameter="!"/>

    <type id="A_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="A_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="B_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="B_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="C_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="C_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="D_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="D_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="F_in" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>
    <type id="F_out" priority="2" numLanes="2" speed="13.89" width="3.20" sidewalkWidth="2.00"/>

    <edge id=":A_w0" function="walkingarea">
        <lane id=":A_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="146.61,32.35 146.26,34.32 149.18,17.78 148.83,19.75"/>
    </edge>
    <edge id=":B_w0" function="walkingarea">
        <lane id=":B_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="14.54,149.43 12.56,149.71 29.20,147.37 27.22,147.65"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-137.63,60.01 -138.50,58.21 -131.14,73.31 -132.01,71.51"/>
    </edge>
    <edge id=":D_w0" function="walkingarea">
        <lane id=":D_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="-99.60,-112.35 -98.16,-113.74 -110.24,-102.06 -108.80,-103.45"/>
    </edge>
    <edge id=":F_w0" function="walkingarea">
        <lane id=":F_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="76.07,-129.44 77.84,-128.50 63.00,-136.38 64.77,-135.44"/>
    </edge>
    <edge id=":J_0" function="internal">
        <lane id=":J_0_0" index="0" disallow="pedestrian" speed="6.24" length="5.93" width="3.20" shape="-2.87,14.10 -3.68,11.28 -5.15,9.69 -5.97,9.56"/>
    </edge>
    <edge id=":J_1" function="internal">
        <lane id=":J_1_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.20" shape="-2.87,14.10 -3.98,7.28 -5.49,2.68 -8.19,-1.34 -10.16,-3.48"/>
    </edge>
    <edge id=":J_2" function="internal">
        <lane id=":J_2_0" index="0" disallow="pedestrian" speed="13.89" length="27.57" width="3.20" shape="0.30,13.65 -0.64,5.60 -0.43,-0.08 1.31,-5.48 4.95,-12.73"/>
    </edge>
    <edge id=":J_3" function="internal">
        <lane id=":J_3_0" index="0" disallow="pedestrian" speed="9.10" length="19.08" width="3.20" shape="0.30,13.65 0.31,6.99 2.54,2.63 6.98,0.56 9.60,0.64"/>
    </edge>
    <edge id=":J_20" function="internal">
        <lane id=":J_20_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" width="3.20" shape="-5.97,9.56 -7.29,9.36 -10.08,10.26"/>
    </edge>
    <edge id=":J_21" function="internal">
        <lane id=":J_21_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-10.16,-3.48 -12.87,-6.42"/>
    </edge>
    <edge id=":J_22" function="internal">
        <lane id=":J_22_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" width="3.20" shape="9.60,0.64 13.63,0.78"/>
    </edge>
    <edge id=":J_4" function="internal">
        <lane id=":J_4_0" index="0" disallow="pedestrian" speed="6.24" length="5.93" width="3.20" shape="12.52,7.08 9.59,6.98 7.63,7.90 7.25,8.64"/>
    </edge>
    <edge id=":J_5" function="internal">
        <lane id=":J_5_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.20" shape="12.52,7.08 5.69,6.04 0.85,6.05 -3.80,7.37 -6.45,8.59"/>
    </edge>
    <edge id=":J_6" function="internal">
        <lane id=":J_6_0" index="0" disallow="pedestrian" speed="13.89" length="27.57" width="3.20" shape="13.08,3.93 5.13,2.34 -0.20,0.38 -4.81,-2.94 -10.57,-8.64"/>
    </edge>
    <edge id=":J_7" function="internal">
        <lane id=":J_7_0" index="0" disallow="pedestrian" speed="9.10" length="19.08" width="3.20" shape="13.08,3.93 6.75,1.86 3.28,-1.60 2.69,-6.46 3.58,-8.93"/>
    </edge>
    <edge id=":J_23" function="internal">
        <lane id=":J_23_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" width="3.20" shape="7.25,8.64 6.65,9.82 6.64,12.76"/>
    </edge>
    <edge id=":J_24" function="internal">
        <lane id=":J_24_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="-6.45,8.59 -10.08,10.26"/>
    </edge>
    <edge id=":J_25" function="internal">
        <lane id=":J_25_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" width="3.20" shape="3.58,-8.93 4.95,-12.73"/>
    </edge>
    <edge id=":J_8" function="internal">
        <lane id=":J_8_0" index="0" disallow="pedestrian" speed="6.24" length="5.93" width="3.20" shape="10.60,-9.72 9.60,-6.96 9.87,-4.81 10.46,-4.23"/>
    </edge>
    <edge id=":J_9" function="internal">
        <lane id=":J_9_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.20" shape="10.60,-9.72 7.50,-3.55 6.02,1.06 5.84,5.90 6.18,8.79"/>
    </edge>
    <edge id=":J_10" function="internal">
        <lane id=":J_10_0" index="0" disallow="pedestrian" speed="13.89" length="27.57" width="3.20" shape="7.78,-11.22 3.81,-4.15 0.30,0.31 -4.28,3.66 -11.49,7.38"/>
    </edge>
    <edge id=":J_11" function="internal">
        <lane id=":J_11_0" index="0" disallow="pedestrian" speed="9.10" length="19.08" width="3.20" shape="7.78,-11.22 3.86,-5.84 -0.51,-3.62 -5.32,-4.55 -7.38,-6.16"/>
    </edge>
    <edge id=":J_26" function="internal">
        <lane id=":J_26_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" width="3.20" shape="10.46,-4.23 11.40,-3.28 14.19,-2.37"/>
    </edge>
    <edge id=":J_27" function="internal">
        <lane id=":J_27_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="6.18,8.79 6.64,12.76"/>
    </edge>
    <edge id=":J_28" function="internal">
        <lane id=":J_28_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" width="3.20" shape="-7.38,-6.16 -10.57,-8.64"/>
    </edge>
    <edge id=":J_12" function="internal">
        <lane id=":J_12_0" index="0" disallow="pedestrian" speed="6.24" length="5.93" width="3.20" shape="-5.97,-13.09 -3.65,-11.28 -1.53,-10.87 -0.79,-11.25"/>
    </edge>
    <edge id=":J_13" function="internal">
        <lane id=":J_13_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.20" shape="-5.97,-13.09 -1.05,-8.23 2.87,-5.39 7.41,-3.73 10.27,-3.16"/>
    </edge>
    <edge id=":J_14" function="internal">
        <lane id=":J_14_0" index="0" disallow="pedestrian" speed="13.89" length="27.57" width="3.20" shape="-8.27,-10.87 -2.77,-4.91 0.39,-0.19 2.16,5.21 3.47,13.21"/>
    </edge>
    <edge id=":J_15" function="internal">
        <lane id=":J_15_0" index="0" disallow="pedestrian" speed="9.10" length="19.08" width="3.20" shape="-8.27,-10.87 -4.36,-5.47 -3.60,-0.63 -5.97,3.65 -8.14,5.12"/>
    </edge>
    <edge id=":J_29" function="internal">
        <lane id=":J_29_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" width="3.20" shape="-0.79,-11.25 0.40,-11.85 2.13,-14.23"/>
    </edge>
    <edge id=":J_30" function="internal">
        <lane id=":J_30_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="10.27,-3.16 14.19,-2.37"/>
    </edge>
    <edge id=":J_31" function="internal">
        <lane id=":J_31_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" width="3.20" shape="-8.14,5.12 -11.49,7.38"/>
    </edge>
    <edge id=":J_16" function="internal">
        <lane id=":J_16_0" index="0" disallow="pedestrian" speed="6.24" length="5.93" width="3.20" shape="-14.29,1.63 -11.86,-0.02 -10.81,-1.91 -10.94,-2.73"/>
    </edge>
    <edge id=":J_17" function="internal">
        <lane id=":J_17_0" index="0" disallow="pedestrian" speed="13.89" length="19.50" width="3.20" shape="-14.29,1.63 -8.15,-1.54 -4.24,-4.40 -1.26,-8.20 0.17,-10.74"/>
    </edge>
    <edge id=":J_18" function="internal">
        <lane id=":J_18_0" index="0" disallow="pedestrian" speed="13.89" length="27.57" width="3.20" shape="-12.89,4.51 -5.52,1.12 -0.06,-0.43 5.62,-0.44 13.63,0.78"/>
    </edge>
    <edge id=":J_19" function="internal">
        <lane id=":J_19_0" index="0" disallow="pedestrian" speed="9.10" length="19.08" width="3.20" shape="-12.89,4.51 -6.55,2.46 -1.72,3.23 1.63,6.81 2.35,9.33"/>
    </edge>
    <edge id=":J_32" function="internal">
        <lane id=":J_32_0" index="0" disallow="pedestrian" speed="6.24" length="4.27" width="3.20" shape="-10.94,-2.73 -11.15,-4.04 -12.87,-6.42"/>
    </edge>
    <edge id=":J_33" function="internal">
        <lane id=":J_33_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.20" shape="0.17,-10.74 2.13,-14.23"/>
    </edge>
    <edge id=":J_34" function="internal">
        <lane id=":J_34_0" index="0" disallow="pedestrian" speed="9.10" length="4.04" width="3.20" shape="2.35,9.33 3.47,13.21"/>
    </edge>
    <edge id=":J_c0" function="crossing" crossingEdges="J2B B2J">
        <lane id=":J_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="7.95,10.56 -4.73,12.34" outlineShape="8.23,12.54 -4.45,14.32 -4.77,12.94 -5.29,11.94 -6.01,11.31 -6.94,11.06 -5.01,10.36 7.67,8.58 9.72,8.72 8.90,9.22 8.38,10.02 8.15,11.12"/>
    </edge>
    <edge id=":J_c1" function="crossing" crossingEdges="J2A A2J">
        <lane id=":J_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="12.50,-4.29 10.28,8.31" outlineShape="14.48,-4.05 12.24,8.66 10.83,8.54 9.72,8.72 8.90,9.22 8.38,10.02 8.31,7.96 10.53,-4.64 11.30,-6.55 11.51,-5.62 12.11,-4.87 13.10,-4.32"/>
    </edge>
    <edge id=":J_c2" function="crossing" crossingEdges="J2F F2J">
        <lane id=":J_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-0.22,-13.21 11.08,-7.20" outlineShape="0.72,-14.98 12.02,-8.97 11.47,-7.66 11.30,-6.55 11.51,-5.62 12.11,-4.87 10.14,-5.44 -1.16,-11.45 -2.74,-12.77 -1.78,-12.69 -0.89,-13.03 -0.06,-13.79"/>
    </edge>
    <edge id=":J_c3" function="crossing" crossingEdges="J2D D2J">
        <lane id=":J_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-12.64,-3.87 -3.43,-12.76" outlineShape="-14.02,-5.31 -4.82,-14.20 -3.75,-13.27 -2.73,-12.77 -1.78,-12.69 -0.89,-13.03 -2.04,-11.32 -11.25,-2.43 -12.99,-1.34 -12.62,-2.22 -12.66,-3.18 -13.13,-4.21"/>
    </edge>
    <edge id=":J_c4" function="crossing" crossingEdges="J2C C2J">
        <lane id=":J_c4_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="-7.59,10.82 -13.20,-0.68" outlineShape="-9.38,11.70 -14.99,0.19 -13.78,-0.54 -12.99,-1.34 -12.62,-2.22 -12.66,-3.18 -11.40,-1.56 -5.79,9.94 -5.29,11.94 -6.01,11.31 -6.94,11.06 -8.06,11.19"/>
    </edge>
    <edge id=":J_w0" function="walkingarea">
        <lane id=":J_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="-9.38,11.70 -8.51,13.50 -6.43,14.60 -4.45,14.32 -4.77,12.94 -5.29,11.94 -6.01,11.31 -6.94,11.06 -8.06,11.19"/>
    </edge>
    <edge id=":J_w1" function="walkingarea">
        <lane id=":J_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="8.23,12.54 10.21,12.26 11.90,10.63 12.24,8.66 10.83,8.54 9.72,8.72 8.90,9.22 8.38,10.02 8.15,11.12"/>
    </edge>
    <edge id=":J_w2" function="walkingarea">
        <lane id=":J_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="14.47,-3.95 14.81,-5.92 13.78,-8.03 12.02,-8.97 11.47,-7.66 11.30,-6.55 11.51,-5.62 12.11,-4.87 13.10,-4.32"/>
    </edge>
    <edge id=":J_w3" function="walkingarea">
        <lane id=":J_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="0.72,-14.98 -1.05,-15.92 -3.38,-15.59 -4.82,-14.20 -3.75,-13.27 -2.73,-12.77 -1.78,-12.69 -0.89,-13.03 -0.06,-13.79"/>
    </edge>
    <edge id=":J_w4" function="walkingarea">
        <lane id=":J_w4_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="-14.02,-5.31 -15.46,-3.92 -15.87,-1.60 -14.99,0.19 -13.78,-0.54 -12.99,-1.34 -12.62,-2.22 -12.66,-3.18 -13.13,-4.21"/>
    </edge>

    <edge id="A2J" from="A" to="J" priority="2" type="A_in">
        <lane id="A2J_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="146.43,33.34 12.07,9.64"/>
        <lane id="A2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="146.89,30.78 12.52,7.08"/>
        <lane id="A2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="147.44,27.63 13.08,3.93"/>
    </edge>
    <edge id="B2J" from="B" to="J" priority="2" type="B_in">
        <lane id="B2J_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="13.55,149.57 -5.44,14.46"/>
        <lane id="B2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="16.13,149.21 -2.87,14.10"/>
        <lane id="B2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="19.30,148.76 0.30,13.65"/>
    </edge>
    <edge id="C2J" from="C" to="J" priority="2" type="C_in">
        <lane id="C2J_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="-138.06,59.11 -15.43,-0.71"/>
        <lane id="C2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="-136.92,61.45 -14.29,1.63"/>
        <lane id="C2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="-135.52,64.32 -12.89,4.51"/>
    </edge>
    <edge id="D2J" from="D" to="J" priority="2" type="D_in">
        <lane id="D2J_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="-98.88,-113.04 -4.10,-14.90"/>
        <lane id="D2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="-100.75,-111.23 -5.97,-13.09"/>
        <lane id="D2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="-103.05,-109.01 -8.27,-10.87"/>
    </edge>
    <edge id="F2J" from="F" to="J" priority="2" type="F_in">
        <lane id="F2J_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="76.95,-128.97 12.90,-8.50"/>
        <lane id="F2J_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="74.66,-130.19 10.60,-9.72"/>
        <lane id="F2J_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="71.83,-131.69 7.78,-11.22"/>
    </edge>
    <edge id="J2A" from="J" to="A" priority="2" type="A_out">
        <lane id="J2A_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="14.64,-4.93 149.01,18.76"/>
        <lane id="J2A_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="14.19,-2.37 148.55,21.32"/>
        <lane id="J2A_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="13.63,0.78 148.00,24.47"/>
    </edge>
    <edge id="J2B" from="J" to="B" priority="2" type="B_out">
        <lane id="J2B_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="9.22,12.40 28.21,147.51"/>
        <lane id="J2B_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="6.64,12.76 25.63,147.87"/>
        <lane id="J2B_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="3.47,13.21 22.46,148.32"/>
    </edge>
    <edge id="J2C" from="J" to="C" priority="2" type="C_out">
        <lane id="J2C_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="-8.94,12.60 -131.58,72.41"/>
        <lane id="J2C_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="-10.08,10.26 -132.72,70.07"/>
        <lane id="J2C_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="-11.49,7.38 -134.12,67.20"/>
    </edge>
    <edge id="J2D" from="J" to="D" priority="2" type="D_out">
        <lane id="J2D_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="-14.74,-4.61 -109.52,-102.76"/>
        <lane id="J2D_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="-12.87,-6.42 -107.65,-104.57"/>
        <lane id="J2D_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="-10.57,-8.64 -105.35,-106.79"/>
    </edge>
    <edge id="J2F" from="J" to="F" priority="2" type="F_out">
        <lane id="J2F_0" index="0" allow="pedestrian" speed="13.89" length="136.44" width="2.00" shape="-0.17,-15.45 63.89,-135.91"/>
        <lane id="J2F_1" index="1" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="2.13,-14.23 66.18,-134.69"/>
        <lane id="J2F_2" index="2" disallow="pedestrian" speed="13.89" length="136.44" width="3.20" shape="4.95,-12.73 69.01,-133.19"/>
    </edge>

    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="11" state="rrrrGGGGrrrrrrrrrrrrrrrrr" name="A green"/>
        <phase duration="5"  state="rrrrGGGGrrrrrrrrrrrrrrrrr" name="A green, pedestrian clearance"/>
        <phase duration="3"  state="rrrryyyyrrrrrrrrrrrrrrrrr" name="A green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="11" state="GGGGrrrrrrrrrrrrrrrrrrrrr" name="B green"/>
        <phase duration="5"  state="GGGGrrrrrrrrrrrrrrrrrrrrr" name="B green, pedestrian clearance"/>
        <phase duration="3"  state="yyyyrrrrrrrrrrrrrrrrrrrrr" name="B green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="11" state="rrrrrrrrrrrrrrrrGGGGrrrrr" name="C green"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrGGGGrrrrr" name="C green, pedestrian clearance"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrryyyyrrrrr" name="C green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="11" state="rrrrrrrrrrrrGGGGrrrrrrrrr" name="D green"/>
        <phase duration="5"  state="rrrrrrrrrrrrGGGGrrrrrrrrr" name="D green, pedestrian clearance"/>
        <phase duration="3"  state="rrrrrrrrrrrryyyyrrrrrrrrr" name="D green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="11" state="rrrrrrrrGGGGrrrrrrrrrrrrr" name="F green"/>
        <phase duration="5"  state="rrrrrrrrGGGGrrrrrrrrrrrrr" name="F green, pedestrian clearance"/>
        <phase duration="3"  state="rrrrrrrryyyyrrrrrrrrrrrrr" name="F green yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="7"  state="rrrrrrrrrrrrrrrrrrrrGGGGG" name="pedestrians"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="pedestrians, pedestrian clearance"/>
        <phase duration="3"  state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="pedestrians yellow"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>

    <junction id="A" type="dead_end" x="147.72" y="26.05" incLanes="J2A_0 J2A_1 J2A_2" intLanes="" shape="147.72,26.05 149.18,17.78 147.72,26.05"/>
    <junction id="B" type="dead_end" x="20.88" y="148.54" incLanes="J2B_0 J2B_1 J2B_2" intLanes="" shape="20.88,148.54 29.20,147.37 20.88,148.54"/>
    <junction id="C" type="dead_end" x="-134.82" y="65.76" incLanes="J2C_0 J2C_1 J2C_2" intLanes="" shape="-134.82,65.76 -131.14,73.31 -134.82,65.76"/>
    <junction id="D" type="dead_end" x="-104.20" y="-107.90" incLanes="J2D_0 J2D_1 J2D_2" intLanes="" shape="-104.20,-107.90 -110.24,-102.06 -104.20,-107.90"/>
    <junction id="F" type="dead_end" x="70.42" y="-132.44" incLanes="J2F_0 J2F_1 J2F_2" intLanes="" shape="70.42,-132.44 63.00,-136.38 70.42,-132.44"/>
    <junction id="J" type="traffic_light" x="0.00" y="0.00" incLanes="B2J_0 B2J_1 B2J_2 A2J_0 A2J_1 A2J_2 F2J_0 F2J_1 F2J_2 D2J_0 D2J_1 D2J_2 C2J_0 C2J_1 C2J_2 :J_w1_0 :J_w2_0 :J_w3_0 :J_w4_0 :J_w0_0" intLanes=":J_20_0 :J_21_0 :J_2_0 :J_22_0 :J_23_0 :J_24_0 :J_6_0 :J_25_0 :J_26_0 :J_27_0 :J_10_0 :J_28_0 :J_29_0 :J_30_0 :J_14_0 :J_31_0 :J_32_0 :J_33_0 :J_18_0 :J_34_0 :J_c0_0 :J_c1_0 :J_c2_0 :J_c3_0 :J_c4_0" shape="-6.43,14.60 10.21,12.26 10.27,11.20 10.49,10.86 10.83,10.65 11.30,10.58 11.90,10.63 14.81,-5.92 13.82,-6.31 13.57,-6.62 13.48,-7.01 13.55,-7.48 13.78,-8.03 -1.05,-15.92 -1.73,-15.10 -2.10,-14.95 -2.50,-14.99 -2.93,-15.20 -3.38,-15.59 -15.46,-3.92 -14.89,-3.02 -14.87,-2.62 -15.03,-2.25 -15.36,-1.91 -15.87,-1.60 -8.51,13.50 -7.48,13.23 -7.09,13.33 -6.78,13.60 -6.57,14.02">
        <request index="0"  response="1000100000000000000100000" foes="1000100000000000000100000" cont="1"/>
        <request index="1"  response="0100111111000010000100000" foes="0100111111000010000100000" cont="1"/>
        <request index="2"  response="0010111000110100011100000" foes="0010111000110110011100000" cont="0"/>
        <request index="3"  response="0001111000100001011100000" foes="0001111000100001011100000" cont="1"/>
        <request index="4"  response="0001100000000001000000000" foes="0001100000000001000000000" cont="1"/>
        <request index="5"  response="1001010000100001000001011" foes="1001010000100001000001111" cont="1"/>
        <request index="6"  response="0101000101000101000001000" foes="0101001101100111000001100" cont="0"/>
        <request index="7"  response="0011000000010101000001000" foes="0011001000010111000001100" cont="1"/>
        <request index="8"  response="0011000000010000000000000" foes="0011000000010000000000000" cont="1"/>
        <request index="9"  response="0010101000010000011111000" foes="0010101000010000011111000" cont="1"/>
        <request index="10" response="1010010001110000011000110" foes="1010011001110000011000110" cont="0"/>
        <request index="11" response="0110000101110000011000100" foes="0110000101110000011000100" cont="1"/>
        <request index="12" response="0110000100000000000000000" foes="0110000100000000000000000" cont="1"/>
        <request index="13" response="0101000100000101110000000" foes="0101000100000111110000100" cont="1"/>
        <request index="14" response="0100110100000100001101000" foes="0100111100000110001101100" cont="0"/>
        <request index="15" response="1100010100000100001000010" foes="1100011100000110001000010" cont="1"/>
        <request index="16" response="1100000000000000000000010" foes="1100000000000000000000010" cont="1"/>
        <request index="17" response="1010000001111100001000010" foes="1010000001111100001000010" cont="1"/>
        <request index="18" response="1001000001100011011001010" foes="1001000001100011011001110" cont="0"/>
        <request index="19" response="1000100001100010000101110" foes="1000100001100010000101110" cont="1"/>
        <request index="20" response="0000000000000000000000000" foes="0000010000100001000011111" cont="0"/>
        <request index="21" response="0000000000000000000000000" foes="0000001000010000111111000" cont="0"/>
        <request index="22" response="0000000000000000000000000" foes="0000000100001111110000100" cont="0"/>
        <request index="23" response="0000000000000000000000000" foes="0000000011111100001000010" cont="0"/>
        <request index="24" response="0000000000000000000000000" foes="0000011111000010000100001" cont="0"/>
    </junction>

    <junction id=":J_20_0" type="internal" x="-5.97" y="9.56" incLanes=":J_0_0" intLanes=":J_5_0 :J_10_0 :J_15_0 :J_c0_0 :J_c4_0"/>
    <junction id=":J_21_0" type="internal" x="-10.16" y="-3.48" incLanes=":J_1_0" intLanes=":J_5_0 :J_6_0 :J_10_0 :J_11_0 :J_15_0 :J_16_0 :J_17_0 :J_18_0 :J_19_0 :J_c0_0 :J_c3_0"/>
    <junction id=":J_22_0" type="internal" x="9.60" y="0.64" incLanes=":J_3_0" intLanes=":J_5_0 :J_6_0 :J_7_0 :J_8_0 :J_9_0 :J_13_0 :J_14_0 :J_18_0 :J_19_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_23_0" type="internal" x="7.25" y="8.64" incLanes=":J_4_0" intLanes=":J_9_0 :J_14_0 :J_19_0 :J_c0_0 :J_c1_0"/>
    <junction id=":J_24_0" type="internal" x="-6.45" y="8.59" incLanes=":J_5_0" intLanes=":J_0_0 :J_1_0 :J_2_0 :J_3_0 :J_9_0 :J_10_0 :J_14_0 :J_15_0 :J_19_0 :J_c1_0 :J_c4_0"/>
    <junction id=":J_25_0" type="internal" x="3.58" y="-8.93" incLanes=":J_7_0" intLanes=":J_2_0 :J_3_0 :J_9_0 :J_10_0 :J_11_0 :J_12_0 :J_13_0 :J_17_0 :J_18_0 :J_c1_0 :J_c2_0"/>
    <junction id=":J_26_0" type="internal" x="10.46" y="-4.23" incLanes=":J_8_0" intLanes=":J_3_0 :J_13_0 :J_18_0 :J_c1_0 :J_c2_0"/>
    <junction id=":J_27_0" type="internal" x="6.18" y="8.79" incLanes=":J_9_0" intLanes=":J_3_0 :J_4_0 :J_5_0 :J_6_0 :J_7_0 :J_13_0 :J_14_0 :J_18_0 :J_19_0 :J_c0_0 :J_c2_0"/>
    <junction id=":J_28_0" type="internal" x="-7.38" y="-6.16" incLanes=":J_11_0" intLanes=":J_1_0 :J_2_0 :J_6_0 :J_7_0 :J_13_0 :J_14_0 :J_15_0 :J_16_0 :J_17_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_29_0" type="internal" x="-0.79" y="-11.25" incLanes=":J_12_0" intLanes=":J_2_0 :J_7_0 :J_17_0 :J_c2_0 :J_c3_0"/>
    <junction id=":J_30_0" type="internal" x="10.27" y="-3.16" incLanes=":J_13_0" intLanes=":J_2_0 :J_3_0 :J_7_0 :J_8_0 :J_9_0 :J_10_0 :J_11_0 :J_17_0 :J_18_0 :J_c1_0 :J_c3_0"/>
    <junction id=":J_31_0" type="internal" x="-8.14" y="5.12" incLanes=":J_15_0" intLanes=":J_0_0 :J_1_0 :J_5_0 :J_6_0 :J_10_0 :J_11_0 :J_17_0 :J_18_0 :J_19_0 :J_c3_0 :J_c4_0"/>
    <junction id=":J_32_0" type="internal" x="-10.94" y="-2.73" incLanes=":J_16_0" intLanes=":J_1_0 :J_6_0 :J_11_0 :J_c3_0 :J_c4_0"/>
    <junction id=":J_33_0" type="internal" x="0.17" y="-10.74" incLanes=":J_17_0" intLanes=":J_1_0 :J_2_0 :J_6_0 :J_7_0 :J_11_0 :J_12_0 :J_13_0 :J_14_0 :J_15_0 :J_c2_0 :J_c4_0"/>
    <junction id=":J_34_0" type="internal" x="2.35" y="9.33" incLanes=":J_19_0" intLanes=":J_1_0 :J_2_0 :J_3_0 :J_4_0 :J_5_0 :J_9_0 :J_10_0 :J_14_0 :J_15_0 :J_c0_0 :J_c4_0"/>

    <connection from="A2J" to="J2B" fromLane="1" toLane="1" via=":J_4_0" tl="J" linkIndex="4" dir="r" state="o"/>
    <connection from="A2J" to="J2C" fromLane="1" toLane="1" via=":J_5_0" tl="J" linkIndex="5" dir="R" state="o"/>
    <connection from="A2J" to="J2D" fromLane="2" toLane="2" via=":J_6_0" tl="J" linkIndex="6" dir="s" state="o"/>
    <connection from="A2J" to="J2F" fromLane="2" toLane="2" via=":J_7_0" tl="J" linkIndex="7" dir="l" state="o"/>
    <connection from="B2J" to="J2C" fromLane="1" toLane="1" via=":J_0_0" tl="J" linkIndex="0" dir="r" state="o"/>
    <connection from="B2J" to="J2D" fromLane="1" toLane="1" via=":J_1_0" tl="J" linkIndex="1" dir="R" state="o"/>
    <connection from="B2J" to="J2F" fromLane="2" toLane="2" via=":J_2_0" tl="J" linkIndex="2" dir="s" state="o"/>
    <connection from="B2J" to="J2A" fromLane="2" toLane="2" via=":J_3_0" tl="J" linkIndex="3" dir="l" state="o"/>
    <connection from="C2J" to="J2D" fromLane="1" toLane="1" via=":J_16_0" tl="J" linkIndex="16" dir="r" state="o"/>
    <connection from="C2J" to="J2F" fromLane="1" toLane="1" via=":J_17_0" tl="J" linkIndex="17" dir="R" state="o"/>
    <connection from="C2J" to="J2A" fromLane="2" toLane="2" via=":J_18_0" tl="J" linkIndex="18" dir="s" state="o"/>
    <connection from="C2J" to="J2B" fromLane="2" toLane="2" via=":J_19_0" tl="J" linkIndex="19" dir="l" state="o"/>
    <connection from="D2J" to="J2F" fromLane="1" toLane="1" via=":J_12_0" tl="J" linkIndex="12" dir="r" state="o"/>
    <connection from="D2J" to="J2A" fromLane="1" toLane="1" via=":J_13_0" tl="J" linkIndex="13" dir="R" state="o"/>
    <connection from="D2J" to="J2B" fromLane="2" toLane="2" via=":J_14_0" tl="J" linkIndex="14" dir="s" state="o"/>
    <connection from="D2J" to="J2C" fromLane="2" toLane="2" via=":J_15_0" tl="J" linkIndex="15" dir="l" state="o"/>
    <connection from="F2J" to="J2A" fromLane="1" toLane="1" via=":J_8_0" tl="J" linkIndex="8" dir="r" state="o"/>
    <connection from="F2J" to="J2B" fromLane="1" toLane="1" via=":J_9_0" tl="J" linkIndex="9" dir="R" state="o"/>
    <connection from="F2J" to="J2C" fromLane="2" toLane="2" via=":J_10_0" tl="J" linkIndex="10" dir="s" state="o"/>
    <connection from="F2J" to="J2D" fromLane="2" toLane="2" via=":J_11_0" tl="J" linkIndex="11" dir="l" state="o"/>

    <connection from=":J_0" to="J2C" fromLane="0" toLane="1" via=":J_20_0" dir="r" state="m"/>
    <connection from=":J_20" to="J2C" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_1" to="J2D" fromLane="0" toLane="1" via=":J_21_0" dir="R" state="m"/>
    <connection from=":J_21" to="J2D" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":J_2" to="J2F" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J_3" to="J2A" fromLane="0" toLane="2" via=":J_22_0" dir="l" state="m"/>
    <connection from=":J_22" to="J2A" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_4" to="J2B" fromLane="0" toLane="1" via=":J_23_0" dir="r" state="m"/>
    <connection from=":J_23" to="J2B" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_5" to="J2C" fromLane="0" toLane="1" via=":J_24_0" dir="R" state="m"/>
    <connection from=":J_24" to="J2C" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":J_6" to="J2D" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J_7" to="J2F" fromLane="0" toLane="2" via=":J_25_0" dir="l" state="m"/>
    <connection from=":J_25" to="J2F" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_8" to="J2A" fromLane="0" toLane="1" via=":J_26_0" dir="r" state="m"/>
    <connection from=":J_26" to="J2A" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_9" to="J2B" fromLane="0" toLane="1" via=":J_27_0" dir="R" state="m"/>
    <connection from=":J_27" to="J2B" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":J_10" to="J2C" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J_11" to="J2D" fromLane="0" toLane="2" via=":J_28_0" dir="l" state="m"/>
    <connection from=":J_28" to="J2D" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_12" to="J2F" fromLane="0" toLane="1" via=":J_29_0" dir="r" state="m"/>
    <connection from=":J_29" to="J2F" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_13" to="J2A" fromLane="0" toLane="1" via=":J_30_0" dir="R" state="m"/>
    <connection from=":J_30" to="J2A" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":J_14" to="J2B" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J_15" to="J2C" fromLane="0" toLane="2" via=":J_31_0" dir="l" state="m"/>
    <connection from=":J_31" to="J2C" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J_16" to="J2D" fromLane="0" toLane="1" via=":J_32_0" dir="r" state="m"/>
    <connection from=":J_32" to="J2D" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J_17" to="J2F" fromLane="0" toLane="1" via=":J_33_0" dir="R" state="m"/>
    <connection from=":J_33" to="J2F" fromLane="0" toLane="1" dir="R" state="m"/>
    <connection from=":J_18" to="J2A" fromLane="0" toLane="2" dir="s" state="M"/>
    <connection from=":J_19" to="J2B" fromLane="0" toLane="2" via=":J_34_0" dir="l" state="m"/>
    <connection from=":J_34" to="J2B" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":A_w0" to="A2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2A" to=":A_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B_w0" to="B2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2B" to=":B_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w0" to="C2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2C" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":D_w0" to="D2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2D" to=":D_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":F_w0" to="F2J" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J2F" to=":F_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c0" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c1" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c2" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c3" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_c4" to=":J_w4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w0" to=":J_c4" fromLane="0" toLane="0" tl="J" linkIndex="24" dir="s" state="M"/>
    <connection from=":J_w0" to="J2C" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="B2J" to=":J_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w1" to=":J_c0" fromLane="0" toLane="0" tl="J" linkIndex="20" dir="s" state="M"/>
    <connection from=":J_w1" to="J2B" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="A2J" to=":J_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w2" to=":J_c1" fromLane="0" toLane="0" tl="J" linkIndex="21" dir="s" state="M"/>
    <connection from=":J_w2" to="J2A" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="F2J" to=":J_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w3" to=":J_c2" fromLane="0" toLane="0" tl="J" linkIndex="22" dir="s" state="M"/>
    <connection from=":J_w3" to="J2F" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="D2J" to=":J_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J_w4" to=":J_c3" fromLane="0" toLane="0" tl="J" linkIndex="23" dir="s" state="M"/>
    <connection from=":J_w4" to="J2D" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="C2J" to=":J_w4" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
