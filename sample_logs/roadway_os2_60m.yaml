# The drone with the 1000 m flight's LiDAR (OS2-32 class, 32 x 1024) over 60 m of the
# roadway from marker M300: the scans the correction benchmark registers to the survey map.
name: roadway_os2_60m
description: drone flight of 60 m from marker M300 with the 32 x 1024 LiDAR
seed: 47
world:
  type: coal_roadway
vehicle:
  type: drone
  flight:
    takeoff_at: 300
    distance: 60
