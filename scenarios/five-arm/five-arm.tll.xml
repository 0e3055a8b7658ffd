<?xml version="1.0" encoding="UTF-8"?>
<!-- Written by scripts/gen-scenarios.py from the link indices netconvert gives; 122 s cycle. -->
<tlLogics>
    <tlLogic id="J" type="static" programID="0" offset="0">
        <phase duration="11" state="rrrrGGGGrrrrrrrrrrrrrrrrr" name="A green"/>
        <phase duration="5" state="rrrrGGGGrrrrrrrrrrrrrrrrr" name="A green, pedestrian clearance"/>
        <phase duration="3" state="rrrryyyyrrrrrrrrrrrrrrrrr" name="A green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="11" state="GGGGrrrrrrrrrrrrrrrrrrrrr" name="B green"/>
        <phase duration="5" state="GGGGrrrrrrrrrrrrrrrrrrrrr" name="B green, pedestrian clearance"/>
        <phase duration="3" state="yyyyrrrrrrrrrrrrrrrrrrrrr" name="B green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="11" state="rrrrrrrrrrrrrrrrGGGGrrrrr" name="C green"/>
        <phase duration="5" state="rrrrrrrrrrrrrrrrGGGGrrrrr" name="C green, pedestrian clearance"/>
        <phase duration="3" state="rrrrrrrrrrrrrrrryyyyrrrrr" name="C green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="11" state="rrrrrrrrrrrrGGGGrrrrrrrrr" name="D green"/>
        <phase duration="5" state="rrrrrrrrrrrrGGGGrrrrrrrrr" name="D green, pedestrian clearance"/>
        <phase duration="3" state="rrrrrrrrrrrryyyyrrrrrrrrr" name="D green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="11" state="rrrrrrrrGGGGrrrrrrrrrrrrr" name="F green"/>
        <phase duration="5" state="rrrrrrrrGGGGrrrrrrrrrrrrr" name="F green, pedestrian clearance"/>
        <phase duration="3" state="rrrrrrrryyyyrrrrrrrrrrrrr" name="F green yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
        <phase duration="7" state="rrrrrrrrrrrrrrrrrrrrGGGGG" name="pedestrians"/>
        <phase duration="5" state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="pedestrians, pedestrian clearance"/>
        <phase duration="3" state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="pedestrians yellow"/>
        <phase duration="2" state="rrrrrrrrrrrrrrrrrrrrrrrrr" name="all red"/>
    </tlLogic>
</tlLogics>
