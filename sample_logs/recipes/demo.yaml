# The README demo (command 1): a commissioning day on the sample logs, small enough for a
# 2-core machine in a few minutes. `adit pipeline sample_logs/recipes/demo.yaml --project
# out/demo.adit` runs it; a second run skips every task (nothing changed).
name: demo
description: >-
  Room-and-pillar mapping (one loop around a pillar: SLAM, trajectory accuracy, 2D grid, grid
  against the true map, AMCL replay), a map update after a blast (heading N3 advanced 8 m:
  before and after grids, merge from a guess 0.7 m / 3 degrees off, review signed with a demo
  key, vehicle layers, a signed bundle, AMCL replayed on the bundle), and the drone's 200 m
  roadway flight corrected against the survey map.
logs:
  loop: {scenario: ../rp_loop_60s.yaml}
  before: {scenario: ../rp_blast_before.yaml}
  after: {scenario: ../rp_blast_after.yaml}
  roadway: {scenario: ../roadway_200m.yaml}
tasks:
  # Mapping: LiDAR-inertial SLAM with loop closure, then the 2D grid from its trajectory.
  - id: loop-slam
    step: slam
    map_id: loop-3d
    inputs: {log: $loop}
  - id: loop-eval
    step: eval
    inputs: {ref: $loop, est: $loop-slam/optimised.tum, map: $loop-slam/map.pcd}
    params: {per_pose: true}  # the studio's Plots tab draws the error over time and distance
  - id: loop-grid
    step: grid
    map_id: loop
    inputs: {log: $loop, trajectory: $loop-slam/optimised.tum, align-to: $loop}
  - id: loop-mapcheck
    step: mapcheck
    inputs: {map: $loop-grid/map.yaml, truth: $loop/truth_map.yaml}
  - id: loop-localize
    step: localize
    inputs: {log: $loop, map: $loop-grid/map.yaml, initial-pose-from: $loop, truth: $loop}
  # Global localization: no start pose, found in the look-alike main tunnel.
  - id: loop-localize-global
    step: localize
    inputs: {log: $loop, map: $loop-grid/map.yaml, truth: $loop}

  # The map update after a blast. Both drives are gridded from the simulator's trajectories;
  # the update's guess is the frame turned 3 degrees about the update drive's start (49.5, 60)
  # and shifted (0.6, -0.4) m, as a localization might be off.
  - id: zone-before
    step: grid
    map_id: zone
    inputs: {log: $before, trajectory: $before/truth_front_body.tum}
  - id: zone-after
    step: grid
    map_id: zone-update
    inputs: {log: $after, trajectory: $after/truth_front_body.tum}
  - id: zone-merge
    step: merge
    map_id: zone
    inputs:
      base: $zone-before/map.yaml
      update: $zone-after/map.yaml
      initial: "3.807995,-2.908402,3"
      truth: $after/truth_map.yaml
  - id: zone-review
    review:
      map: $zone-merge
      # The demo signs for the engineer, and says so. A blocking finding would stop it here.
      sign: {name: Adit demo, role: demo, statement: "demo sign-off: the findings listed were not checked by a person"}
  - id: zone-layers
    zones: {map: zone, file: ../zones/zone_n3.json}
  - id: zone-bundle
    bundle: {map: $zone-merge, key: demo, demo_key: true}
  - id: zone-replay
    step: localize
    inputs:
      log: $after
      bundle: $zone-bundle
      bundle-key: $project/keys/demo.pub
      initial-pose-from: $after
      truth: $after

  # The drone: LiDAR-inertial odometry corrected against the roadway's survey map, the start
  # found by search.
  - id: roadway-correct
    step: correct
    inputs: {log: $roadway, map: $roadway/world_survey.pcd, truth: $roadway}
