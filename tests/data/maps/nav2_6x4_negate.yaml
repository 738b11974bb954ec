# no mode: trinary by default; negate as a YAML boolean
image: nav2_6x4.pgm
resolution: 0.5
origin: [-1.5, 2.0, 0.0]
negate: true
occupied_thresh: 0.65
free_thresh: 0.25
