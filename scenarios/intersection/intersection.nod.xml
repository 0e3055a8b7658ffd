<?xml version="1.0" encoding="UTF-8"?>
<!-- A 4-way urban intersection. The junction C sits at the origin; each arm is 120 m long so
     vehicles are inserted well outside the 100 m x 100 m area of interest (|x|, |y| <= 50 m). -->
<nodes>
    <node id="C" x="0.0" y="0.0" type="traffic_light" tl="C"/>
    <node id="N" x="0.0" y="120.0" type="dead_end"/>
    <node id="S" x="0.0" y="-120.0" type="dead_end"/>
    <node id="E" x="120.0" y="0.0" type="dead_end"/>
    <node id="W" x="-120.0" y="0.0" type="dead_end"/>
</nodes>
