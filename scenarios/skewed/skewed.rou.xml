<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py. -->
<routes>
    <!-- Demand at density scale 1.0; per lane allowing a movement: 100 veh/h straight, 45 left, 75 right. -->
    <vTypeDistribution id="cars">
        <vType id="compact"  probability="0.30" vClass="passenger" length="3.8" width="1.7" accel="2.9" decel="4.8" minGap="2.0" tau="1.0" speedFactor="normc(1.00,0.08,0.8,1.2)" impatience="0.2" jmTimegapMinor="3.0"/>
        <vType id="sedan"    probability="0.30" vClass="passenger" length="4.7" width="1.8" accel="2.6" decel="4.5" minGap="2.5" tau="1.1" speedFactor="normc(1.00,0.10,0.8,1.2)" impatience="0.1" jmTimegapMinor="3.5"/>
        <vType id="suv"      probability="0.15" vClass="passenger" length="5.0" width="2.0" accel="2.2" decel="4.2" minGap="2.5" tau="1.3" speedFactor="normc(0.95,0.08,0.8,1.2)" impatience="0.0" jmTimegapMinor="4.0"/>
        <vType id="sporty"   probability="0.10" vClass="passenger" length="4.4" width="1.8" accel="3.6" decel="5.5" minGap="1.5" tau="0.8" speedFactor="normc(1.10,0.08,0.9,1.3)" impatience="0.6" jmTimegapMinor="2.5"/>
        <vType id="cautious" probability="0.10" vClass="passenger" length="4.5" width="1.8" accel="1.8" decel="3.8" minGap="3.0" tau="1.6" speedFactor="normc(0.85,0.06,0.7,1.0)" impatience="0.0" jmTimegapMinor="5.0"/>
        <vType id="van"      probability="0.05" vClass="delivery"  length="6.5" width="2.1" accel="1.6" decel="4.0" minGap="2.5" tau="1.4" speedFactor="normc(0.90,0.06,0.75,1.05)" impatience="0.1" jmTimegapMinor="4.5"/>
    </vTypeDistribution>
    <vTypeDistribution id="walkers">
        <vType id="ped_slow"   probability="0.25" vClass="pedestrian" length="0.3" width="0.5" speed="0.9" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="ped_normal" probability="0.55" vClass="pedestrian" length="0.3" width="0.5" speed="1.3" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="ped_fast"   probability="0.20" vClass="pedestrian" length="0.3" width="0.5" speed="1.8" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
    </vTypeDistribution>
    <flow id="E_W" type="cars" begin="0" end="1e6" period="exp(0.02778)" from="E2J" to="J2W" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="E_S" type="cars" begin="0" end="1e6" period="exp(0.01250)" from="E2J" to="J2S" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="E_N" type="cars" begin="0" end="1e6" period="exp(0.02083)" from="E2J" to="J2N" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="N_S" type="cars" begin="0" end="1e6" period="exp(0.02778)" from="N2J" to="J2S" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="N_E" type="cars" begin="0" end="1e6" period="exp(0.01250)" from="N2J" to="J2E" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="N_W" type="cars" begin="0" end="1e6" period="exp(0.02083)" from="N2J" to="J2W" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="W_E" type="cars" begin="0" end="1e6" period="exp(0.02778)" from="W2J" to="J2E" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="W_N" type="cars" begin="0" end="1e6" period="exp(0.01250)" from="W2J" to="J2N" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="W_S" type="cars" begin="0" end="1e6" period="exp(0.02083)" from="W2J" to="J2S" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="S_N" type="cars" begin="0" end="1e6" period="exp(0.02778)" from="S2J" to="J2N" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="S_W" type="cars" begin="0" end="1e6" period="exp(0.01250)" from="S2J" to="J2W" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="S_E" type="cars" begin="0" end="1e6" period="exp(0.02083)" from="S2J" to="J2E" departLane="best" departSpeed="max" departPos="base"/>
    <personFlow id="walk_Ea" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="12">
        <walk from="J2E" to="E2J" arrivalPos="-12"/>
    </personFlow>
    <personFlow id="walk_Eb" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="-12">
        <walk from="E2J" to="J2E" arrivalPos="12"/>
    </personFlow>
    <personFlow id="walk_Na" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="12">
        <walk from="J2N" to="N2J" arrivalPos="-12"/>
    </personFlow>
    <personFlow id="walk_Nb" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="-12">
        <walk from="N2J" to="J2N" arrivalPos="12"/>
    </personFlow>
    <personFlow id="walk_Wa" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="12">
        <walk from="J2W" to="W2J" arrivalPos="-12"/>
    </personFlow>
    <personFlow id="walk_Wb" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="-12">
        <walk from="W2J" to="J2W" arrivalPos="12"/>
    </personFlow>
    <personFlow id="walk_Sa" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="12">
        <walk from="J2S" to="S2J" arrivalPos="-12"/>
    </personFlow>
    <personFlow id="walk_Sb" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="-12">
        <walk from="S2J" to="J2S" arrivalPos="12"/>
    </personFlow>
</routes>
