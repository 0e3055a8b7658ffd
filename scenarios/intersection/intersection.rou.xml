<?xml version="1.0" encoding="UTF-8"?>
<!-- Demand at density scale 1.0. `maip simulate` multiplies it with SUMO's scale option
     (scenario.toml gives the presets). Arrivals are Poisson (period="exp(rate)").
     Vehicle types vary length, acceleration, deceleration, minGap, tau, speed factor and
     junction impatience (impatience; jmTimegapMinor, the gap a driver accepts on a minor
     link, 2.5-5 s around the 4-6 s critical gaps of turning traffic) so that behaviour is not
     uniform.
     Pedestrians cross each of the four crosswalks in both directions at varied speeds. -->
<routes>
    <!-- per approach: 100 veh/h straight, 45 left, 75 right (880 veh/h in all) -->
    <vTypeDistribution id="cars">
        <vType id="compact"  probability="0.30" vClass="passenger" length="3.8" width="1.7" accel="2.9" decel="4.8" minGap="2.0" tau="1.0" speedFactor="normc(1.00,0.08,0.8,1.2)" impatience="0.2" jmTimegapMinor="3.0" color="0.9,0.9,0.2"/>
        <vType id="sedan"    probability="0.30" vClass="passenger" length="4.7" width="1.8" accel="2.6" decel="4.5" minGap="2.5" tau="1.1" speedFactor="normc(1.00,0.10,0.8,1.2)" impatience="0.1" jmTimegapMinor="3.5" color="0.2,0.6,0.9"/>
        <vType id="suv"      probability="0.15" vClass="passenger" length="5.0" width="2.0" accel="2.2" decel="4.2" minGap="2.5" tau="1.3" speedFactor="normc(0.95,0.08,0.8,1.2)" impatience="0.0" jmTimegapMinor="4.0" color="0.4,0.8,0.4"/>
        <vType id="sporty"   probability="0.10" vClass="passenger" length="4.4" width="1.8" accel="3.6" decel="5.5" minGap="1.5" tau="0.8" speedFactor="normc(1.10,0.08,0.9,1.3)" impatience="0.6" jmTimegapMinor="2.5" color="0.9,0.3,0.3"/>
        <vType id="cautious" probability="0.10" vClass="passenger" length="4.5" width="1.8" accel="1.8" decel="3.8" minGap="3.0" tau="1.6" speedFactor="normc(0.85,0.06,0.7,1.0)" impatience="0.0" jmTimegapMinor="5.0" color="0.7,0.7,0.7"/>
        <vType id="van"      probability="0.05" vClass="delivery"  length="6.5" width="2.1" accel="1.6" decel="4.0" minGap="2.5" tau="1.4" speedFactor="normc(0.90,0.06,0.75,1.05)" impatience="0.1" jmTimegapMinor="4.5" color="0.6,0.4,0.2"/>
    </vTypeDistribution>
    <vTypeDistribution id="walkers">
        <vType id="ped_slow"   probability="0.25" vClass="pedestrian" length="0.3" width="0.5" speed="0.9" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="ped_normal" probability="0.55" vClass="pedestrian" length="0.3" width="0.5" speed="1.3" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
        <vType id="ped_fast"   probability="0.20" vClass="pedestrian" length="0.3" width="0.5" speed="1.8" speedFactor="normc(1.0,0.10,0.7,1.3)"/>
    </vTypeDistribution>

    <route id="N_straight" edges="N2C C2S"/>
    <route id="N_left" edges="N2C C2E"/>
    <route id="N_right" edges="N2C C2W"/>
    <route id="E_straight" edges="E2C C2W"/>
    <route id="E_left" edges="E2C C2S"/>
    <route id="E_right" edges="E2C C2N"/>
    <route id="S_straight" edges="S2C C2N"/>
    <route id="S_left" edges="S2C C2W"/>
    <route id="S_right" edges="S2C C2E"/>
    <route id="W_straight" edges="W2C C2E"/>
    <route id="W_left" edges="W2C C2N"/>
    <route id="W_right" edges="W2C C2S"/>

    <flow id="N_straight" route="N_straight" type="cars" begin="0" end="1e6" period="exp(0.02778)" departLane="first" departSpeed="max" departPos="base"/>
    <flow id="N_left" route="N_left" type="cars" begin="0" end="1e6" period="exp(0.01250)" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="N_right" route="N_right" type="cars" begin="0" end="1e6" period="exp(0.02083)" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="E_straight" route="E_straight" type="cars" begin="0" end="1e6" period="exp(0.02778)" departLane="first" departSpeed="max" departPos="base"/>
    <flow id="E_left" route="E_left" type="cars" begin="0" end="1e6" period="exp(0.01250)" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="E_right" route="E_right" type="cars" begin="0" end="1e6" period="exp(0.02083)" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="S_straight" route="S_straight" type="cars" begin="0" end="1e6" period="exp(0.02778)" departLane="first" departSpeed="max" departPos="base"/>
    <flow id="S_left" route="S_left" type="cars" begin="0" end="1e6" period="exp(0.01250)" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="S_right" route="S_right" type="cars" begin="0" end="1e6" period="exp(0.02083)" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="W_straight" route="W_straight" type="cars" begin="0" end="1e6" period="exp(0.02778)" departLane="first" departSpeed="max" departPos="base"/>
    <flow id="W_left" route="W_left" type="cars" begin="0" end="1e6" period="exp(0.01250)" departLane="best" departSpeed="max" departPos="base"/>
    <flow id="W_right" route="W_right" type="cars" begin="0" end="1e6" period="exp(0.02083)" departLane="best" departSpeed="max" departPos="base"/>

    <personFlow id="walk_Na" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="12">
        <walk from="C2N" to="N2C" arrivalPos="-12"/>
    </personFlow>
    <personFlow id="walk_Nb" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="-12">
        <walk from="N2C" to="C2N" arrivalPos="12"/>
    </personFlow>
    <personFlow id="walk_Ea" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="12">
        <walk from="C2E" to="E2C" arrivalPos="-12"/>
    </personFlow>
    <personFlow id="walk_Eb" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="-12">
        <walk from="E2C" to="C2E" arrivalPos="12"/>
    </personFlow>
    <personFlow id="walk_Sa" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="12">
        <walk from="C2S" to="S2C" arrivalPos="-12"/>
    </personFlow>
    <personFlow id="walk_Sb" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="-12">
        <walk from="S2C" to="C2S" arrivalPos="12"/>
    </personFlow>
    <personFlow id="walk_Wa" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="12">
        <walk from="C2W" to="W2C" arrivalPos="-12"/>
    </personFlow>
    <personFlow id="walk_Wb" type="walkers" begin="0" end="1e6" period="exp(0.01)" departPos="-12">
        <walk from="W2C" to="C2W" arrivalPos="12"/>
    </personFlow>
</routes>
