# A 6 s LHD drive with a small LiDAR and sparse truth clouds: simulates in a few
# seconds, for the GUI's end-to-end tests and the project tests.
name: tiny_lhd
description: six seconds of LHD driving along the first heading
seed: 5
world:
  type: room_and_pillar
vehicle:
  type: lhd
  mission:
    start: [30, 5.5, 0]
    initial_dwell: 1
    legs:
      - waypoints: [[38, 5.5]]
sensors:
  lidar:
    columns: 128
    rings: 16
output:
  truth_cloud_density: 2
  survey_density: 1
  truth_map_resolution: 0.2
