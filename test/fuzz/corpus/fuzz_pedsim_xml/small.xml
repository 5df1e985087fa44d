<?xml version="1.0" encoding="UTF-8"?>
<!-- A small PedSim scenario for the importer tests. -->
<scenario>
  <obstacle x1="-5" y1="-5" x2="5" y2="-5"/>
  <obstacle x1="5" y1="-5" x2="5" y2="5"/>
  <obstacle x1="5" y1="5" x2="-5" y2="5"/>
  <obstacle x1="-5" y1="5" x2="-5" y2="-5"/>
  <waypoint id="west" x="-3" y="0" r="0.5"/>
  <waypoint id="east" x="3" y="0" r="0.5"/>
  <queue id="info_desk" x="0" y="4" direction="0"/>
  <agent x="-3" y="2" n="4" dx="2" dy="1" type="0">
    <addwaypoint id="east"/>
    <addwaypoint id="west"/>
  </agent>
  <agent x="1" y="-2" n="2" dx="0" dy="0" type="1"/>
  <agent x="0" y="-4" n="1" dx="0" dy="0" type="2"/>
  <attraction id="shop" x="2" y="2" width="1" height="1" strength="1"/>
  <agent x="2" y="3" n="1" dx="0.5" dy="0.5" type="3">
    <addwaypoint id="west"/>
  </agent>
</scenario>
