<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 70 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="27" state="rrrrgGGgrrrrgGGgGrGr" name="E+W green"/>
        <phase duration="5" state="rrrrgGGgrrrrgGGgrrrr" name="E+W green, pedestrian clearance"/>
        <phase duration="3" state="rrrryyyyrrrryyyyrrrr" name="E+W green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="23" state="gGGgrrrrgGGgrrrrrGrG" name="N+S green"/>
        <phase duration="5" state="gGGgrrrrgGGgrrrrrrrr" name="N+S green, pedestrian clearance"/>
        <phase duration="3" state="yyyyrrrryyyyrrrrrrrr" name="N+S green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
