<?xml version="1.0" ?>
<root>
  <agents number="1">
    <agent id="0" start.x="0" start.y="3" goal.x="5" goal.y="3"/>
  </agents>
  <map type="grid">
    <grid width="6" height="4">
      <row>0 0 0 0 0 0</row>
      <row>0 0 1 1 0 0</row>
      <row>0 0 0 1 0 0</row>
      <row>0 0 0 0 0 0</row>
    </grid>
  </map>
  <dynamicobstacles>
    <obstacle id="a">
      <section start.x="4.5" start.y="0" goal.x="0" goal.y="0" duration="5"/>
    </obstacle>
    <obstacle id="a">
      <section start.x="3" start.y="0" goal.x="3" goal.y="2" duration="2"/>
    </obstacle>
  </dynamicobstacles>
</root>
