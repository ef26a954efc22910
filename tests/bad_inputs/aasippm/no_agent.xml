<?xml version="1.0" ?>
<root>
  <agents number="0"/>
  <map type="grid">
    <grid width="6" height="4">
      <row>0 0 0 0 0 0</row>
      <row>0 0 1 1 0 0</row>
      <row>0 0 0 1 0 0</row>
      <row>0 0 0 0 0 0</row>
    </grid>
  </map>
</root>
