# The drone with a forward-looking rosette LiDAR (Livox style, non-repetitive, per-point
# float64 time stamps) flying 100 m of the roadway.
name: roadway_livox_100m
description: drone with a rosette LiDAR, 100 m from marker M200
seed: 45
world:
  type: coal_roadway
vehicle:
  type: drone
  flight:
    takeoff_at: 200
    distance: 100
sensors:
  lidar:
    pattern: rosette
    layout: timestamp
    topic: /livox/lidar
    frame_id: livox_frame
