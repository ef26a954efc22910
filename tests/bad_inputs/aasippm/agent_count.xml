<?xml version="1.0" ?>
<root>
  <agents number="3">
    <agent id="0" start.x="0" start.y="3" goal.x="5" goal.y="3"/>
    <agent id="1" start.x="0" start.y="0" goal.x="5" goal.y="0"/>
  </agents>
  <map type="grid">
    <grid width="6" height="4">
      <row>0 0 0 0 0 0</row>
      <row>0 0 1 1 0 0</row>
      <row>0 0 0 1 0 0</row>
      <row>0 0 0 0 0 0</row>
    </grid>
  </map>
</root>
