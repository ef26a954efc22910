<?xml version="1.0" ?>
<root>
  <agents>
    <agent id="0" start.x="1.5" start.y="3" goal.x="5" goal.y="3"/>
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
