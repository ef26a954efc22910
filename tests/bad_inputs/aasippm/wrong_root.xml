<?xml version="1.0" ?>
<map>
  <grid width="1" height="1"><row>0</row></grid>
</map>
