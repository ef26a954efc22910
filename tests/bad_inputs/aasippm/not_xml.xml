agents: 1
map: 6x4
