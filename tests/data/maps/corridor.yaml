# Image in a sub-folder, relative to this file; ROS 1 map_saver thresholds; mode spelled in capitals.
image: images/corridor_3x2.pgm
mode: Trinary
resolution: 0.1
origin: [10.0, -5.0, 0.5]
negate: 0
occupied_thresh: 0.65
free_thresh: 0.196
elevation_image: ignored_by_nav2.pgm
