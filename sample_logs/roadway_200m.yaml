# The coal roadway of the drone paper (1000 m, steel sets every metre, cables and a
# pipe on one wall); the drone takes off at marker M0 and flies 200 m.
name: roadway_200m
description: drone flight of 200 m from marker M0
seed: 41
world:
  type: coal_roadway
vehicle:
  type: drone
  flight:
    takeoff_at: 0
    distance: 200
sensors:
  lidar:
    rings: 16
    vfov_min_deg: -15
    vfov_max_deg: 15
