# rp_load_dump with the bucket in the front 2D LiDAR's view: while the two loading legs
# are driven (pushing into the N3 muck pile, dwell, pulling back 3 m) the full bucket
# hides the front laser's central 95 degrees (half its 190 degree view), whose beams
# return the bucket's 2 m instead of the walls (manifest.json "occlusions"). For AMCL's
# loading mode. No 3D LiDAR. About 3 min of log.
name: rp_loading_occluded
description: navigate, load at N3 with the front 2D LiDAR half hidden by the bucket, pull back, dump, return
seed: 32
world:
  type: room_and_pillar
  room_and_pillar:
    dump_point: [8, 5.5]
    muck_piles:
      - heading: N3
vehicle:
  type: lhd
  mission:
    start: [20, 5.5, 0]
    legs:
      - mode: navigating
        waypoints: [[49.5, 5.5], [49.5, 76]]
      - mode: loading
        speed_kmh: 1.5
        slip: 0.6
        waypoints: [[49.5, 79]]
        dwell: 4
        occlude_front: [-47.5, 47.5]
        occluder_range: 2.0
      - mode: loading
        reverse: true
        speed_kmh: 2
        waypoints: [[49.5, 72.2]]  # the rear axle leads: the front axle pulls back 3 m to 76
        occlude_front: [-47.5, 47.5]
        occluder_range: 2.0
      - mode: navigating
        reverse: true
        waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]
      - mode: navigating
        waypoints: [[38, 5.5], [12, 5.5]]
      - mode: dumping
        dwell: 8
      - mode: navigating
        reverse: true
        waypoints: [[30, 5.5]]
sensors:
  lidar_3d: false
