# The drone paper's headline figures at full scale (not run in CI: the flight's log is
# 4.6 GB and 674 s long): the whole 1000 m roadway from marker M0, LiDAR-inertial odometry
# corrected against the survey map, the marker table (odometry only and corrected) and the
# odometry's own accuracy against the truth.
#   adit pipeline sample_logs/recipes/paper_roadway.yaml --project out/paper-roadway.adit
name: paper_roadway
description: >-
  The 1000 m flight from M0 corrected against the roadway's survey map (start by search), with
  the marker table; and the uncorrected LiDAR-inertial odometry evaluated alone.
logs:
  flight: {scenario: ../roadway_1000m.yaml}
tasks:
  - id: flight-correct
    step: correct
    inputs: {log: $flight, map: $flight/world_survey.pcd, truth: $flight}
  - id: flight-slam
    step: slam
    inputs: {log: $flight}
    params: {loop_closure: {enabled: false}}
  - id: flight-eval
    step: eval
    inputs: {ref: $flight, est: $flight-slam/odometry.tum, markers: $flight/manifest.json}
