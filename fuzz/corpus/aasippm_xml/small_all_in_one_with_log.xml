<?xml version="1.0" ?>
<root>
  <agents number="2">
    <defaultparameters size="0.4" movespeed="1" rotationspeed="1" start.heading="0" goal.heading="-1"/>
    <agent id="0" start.x="0" start.y="3" goal.x="5" goal.y="3"/>
    <agent id="1" start.x="5" start.y="0" goal.x="0" goal.y="0" goal.heading="90" size="0.3"/>
  </agents>
  <map type="grid">
    <grid width="6" height="4" cellsize="1">
      <row>0 0 0 0 0 0</row>
      <row>0 0 1 1 0 0</row>
      <row>0 0 0 1 0 0</row>
      <row>0 0 0 0 0 0</row>
    </grid>
  </map>
  <algorithm>
    <allowanyangle>true</allowanyangle>
    <connectedness>3</connectedness>
    <planforturns>true</planforturns>
    <inflatecollisionintervals>0.1</inflatecollisionintervals>
    <rescheduling>no</rescheduling>
    <prioritization>fifo</prioritization>
    <startsafeinterval>0</startsafeinterval>
    <timelimit>-1</timelimit>
    <waitbeforemove>0</waitbeforemove>
  </algorithm>
  <options><loglevel>1</loglevel></options>
  <dynamicobstacles>
    <defaultparameters size="0.3"/>
    <obstacle id="w">
      <section id="0" start.x="5" start.y="2" goal.x="0" goal.y="2" duration="5"/>
      <section id="1" start.x="0" start.y="2" start.heading="90" goal.x="0" goal.y="1" goal.heading="90" duration="1"/>
    </obstacle>
  </dynamicobstacles>
  <log>
    <taskfilename>task.xml</taskfilename>
    <mapfilename>map.xml</mapfilename>
    <agent id="0" start.x="0" start.y="3" goal.x="5" goal.y="3" size="0.4">
      <path pathfound="true" duration="5" runtime="0.01">
        <section id="0" start.x="0" start.y="3" goal.x="5" goal.y="3" duration="5"/>
      </path>
    </agent>
    <agent id="1" start.x="5" start.y="0" goal.x="0" goal.y="0" size="0.3">
      <path pathfound="false"/>
    </agent>
  </log>
</root>
