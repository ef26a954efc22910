<?xml version="1.0" ?>
<root>
  <agents number="1">
    <agent id="0" start.x="0" start.y="3" goal.x="5" goal.y="3"/>
  </agents>
  <map type="grid">
    <grid width="2000000000" height="2000000000">
      <row>0 0 0</row>
    </grid>
  </map>
</root>
