# nav2 map_server map, as map_saver writes it (free_thresh 0.25).
image: nav2_6x4.pgm
mode: trinary
resolution: 0.5
origin: [-1.5, 2.0, 0.0]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.25
