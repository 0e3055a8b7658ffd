<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 75 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="30" state="gGGgrrrrgGGgrrrrrr" name="N+S green"/>
        <phase duration="5" state="gGGgrrrrgGGgrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3" state="yyyyrrrryyyyrrrrrr" name="N+S green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="25" state="rrrrgGGgrrrrgGGgGG" name="E+W green"/>
        <phase duration="5" state="rrrrgGGgrrrrgGGgrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3" state="rrrryyyyrrrryyyyrr" name="E+W green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
