<?xml version="1.0" encoding="UTF-8"?>
<!-- The bundled house as a PedSim scenario: walls as obstacles (centre lines of
     scenarios/maps/house_walls.yaml, without the furniture), the robot's start (type 2), one
     person walking between the living room and the kitchen, two children in the bedroom
     spread over 1 x 1 m, and an elder walking to the study. -->
<scenario>
  <!-- outer walls -->
  <obstacle x1="-5" y1="-7" x2="13" y2="-7"/>
  <obstacle x1="-5" y1="6" x2="13" y2="6"/>
  <obstacle x1="-5" y1="-7" x2="-5" y2="6"/>
  <obstacle x1="13" y1="-7" x2="13" y2="6"/>
  <!-- living room | kitchen, doorway y in [-3.6, -2.4] -->
  <obstacle x1="5" y1="-7" x2="5" y2="-3.6"/>
  <obstacle x1="5" y1="-2.4" x2="5" y2="0"/>
  <!-- y = 0 wall with doors -->
  <obstacle x1="-5" y1="0" x2="-3" y2="0"/>
  <obstacle x1="-2" y1="0" x2="5.5" y2="0"/>
  <obstacle x1="6.5" y1="0" x2="10" y2="0"/>
  <obstacle x1="11" y1="0" x2="13" y2="0"/>
  <obstacle x1="4" y1="0" x2="4" y2="6"/>
  <obstacle x1="8" y1="0" x2="8" y2="6"/>

  <waypoint id="living" x="1" y="-5" r="0.4"/>
  <waypoint id="door_living" x="4.3" y="-3" r="0.3"/>
  <waypoint id="door_kitchen" x="5.7" y="-3" r="0.3"/>
  <waypoint id="kitchen" x="9" y="-3" r="0.4"/>
  <waypoint id="door_study_out" x="10.5" y="-0.6" r="0.3"/>
  <waypoint id="door_study_in" x="10.5" y="0.6" r="0.3"/>
  <waypoint id="study" x="10.5" y="3" r="0.4"/>

  <!-- the robot's start -->
  <agent x="-1" y="-3" n="1" dx="0" dy="0" type="2"/>
  <!-- an adult walking living room <-> kitchen -->
  <agent x="1" y="-5" n="1" dx="0" dy="0" type="0">
    <addwaypoint id="living"/>
    <addwaypoint id="door_living"/>
    <addwaypoint id="door_kitchen"/>
    <addwaypoint id="kitchen"/>
    <addwaypoint id="door_kitchen"/>
    <addwaypoint id="door_living"/>
  </agent>
  <!-- two children standing in the bedroom -->
  <agent x="-1" y="3" n="2" dx="1" dy="1" type="1"/>
  <!-- an elder walking from the kitchen to the study and back -->
  <agent x="9" y="-5" n="1" dx="0.5" dy="0.5" type="3">
    <addwaypoint id="kitchen"/>
    <addwaypoint id="door_study_out"/>
    <addwaypoint id="door_study_in"/>
    <addwaypoint id="study"/>
    <addwaypoint id="door_study_in"/>
    <addwaypoint id="door_study_out"/>
  </agent>
  <!-- PedSim features proxnav does not simulate: reported by `proxnav scenario-info` -->
  <queue id="info_desk" x="11" y="-6" direction="0"/>
</scenario>
