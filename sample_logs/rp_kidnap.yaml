# Kidnapped-robot test for 2D localization (AMCL's recovery): the LHD drives ~30 s from
# the main tunnel up room N3, stands, and is then carried ~30 m to room N4 (front axle
# at (70.5, 50), heading north, between cross-cuts), where it drives ~20 s more. The
# ground truth jumps at the teleport (manifest.json "events"); /odom does not. No 3D
# LiDAR: the 2D LiDARs, IMU, odometry, modes and truth are all there. About 60 s of log.
name: rp_kidnap
description: drive up N3, teleport ~30 m to N4 (kidnapping), drive on; 2D LiDARs only
seed: 41
world:
  type: room_and_pillar
  room_and_pillar:
    muck_piles:
      - heading: N3
vehicle:
  type: lhd
  mission:
    start: [20, 5.5, 0]
    legs:
      - mode: navigating
        waypoints: [[49.5, 5.5], [49.5, 30]]
        dwell: 3
      - mode: navigating
        teleport: true
        waypoints: [[70.5, 50], [70.5, 64.5], [88, 64.5]]
        dwell: 2
sensors:
  lidar_3d: false
