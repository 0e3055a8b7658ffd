<?xml version="1.0" encoding="UTF-8"?>
<!-- Fixed-time program of signal C, two signal groups (north-south and east-west), 82 s cycle.
     Link indices as netconvert numbers them (clockwise from north, crossings last):
       N2C 0-4, E2C 5-9, S2C 10-14, W2C 15-19, each as (right, straight x3, left);
       crossings 20 (over N arm), 21 (E), 22 (S), 23 (W).
     - right turns (0, 5, 10, 15) are 'g' in every phase: not signal-controlled, they merge
       into the cross street's lane 1 when a gap allows and yield to pedestrians;
     - left turns share their group's green as 'g': permissive, yielding to oncoming traffic;
     - pedestrians walk with the parallel vehicle group and are cleared 5 s before its yellow;
       one still on the crosswalk when it turns red keeps walking (SUMO's pedestrian model).
     tests/scenario.rs checks these properties on the built net. -->
<tlLogics>
    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="31" state="gGGGggrrrrgGGGggrrrrrGrG" name="NS green, NS pedestrians walk"/>
        <phase duration="5"  state="gGGGggrrrrgGGGggrrrrrrrr" name="NS green, pedestrian clearance"/>
        <phase duration="3"  state="gyyyygrrrrgyyyygrrrrrrrr" name="NS yellow"/>
        <phase duration="2"  state="grrrrgrrrrgrrrrgrrrrrrrr" name="all red"/>
        <phase duration="31" state="grrrrgGGGggrrrrgGGGgGrGr" name="EW green, EW pedestrians walk"/>
        <phase duration="5"  state="grrrrgGGGggrrrrgGGGgrrrr" name="EW green, pedestrian clearance"/>
        <phase duration="3"  state="grrrrgyyyygrrrrgyyyyrrrr" name="EW yellow"/>
        <phase duration="2"  state="grrrrgrrrrgrrrrgrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
