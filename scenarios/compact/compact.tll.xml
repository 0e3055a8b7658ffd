<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 58 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="4" state="rrrrrrrrrrrrGrGr" name="E+W green: leading pedestrian interval"/>
        <phase duration="15" state="rrrgGgrrrgGgGrGr" name="E+W green"/>
        <phase duration="5" state="rrrgGgrrrgGgrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3" state="rrryyyrrryyyrrrr" name="E+W green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="4" state="rrrrrrrrrrrrrGrG" name="N+S green: leading pedestrian interval"/>
        <phase duration="15" state="gGgrrrgGgrrrrGrG" name="N+S green"/>
        <phase duration="5" state="gGgrrrgGgrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3" state="yyyrrryyyrrrrrrr" name="N+S green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
