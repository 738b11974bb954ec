# The room-and-pillar paper's headline figures at full scale (not run in CI: the mapping log
# is ~11 GB and takes a long time to simulate and map on a 2-core machine): the 12-minute
# mapping drive through the whole zone mapped with LiDAR-inertial SLAM and loop closure,
# its grid checked against the true map, and the 26 load-haul-dump missions (69 minutes,
# 2D LiDARs only) localized on that grid, as the paper does.
#   adit pipeline sample_logs/recipes/paper_room_and_pillar.yaml --project out/paper-rp.adit
name: paper_room_and_pillar
description: >-
  Full-zone mapping (12 min, loops) with SLAM and a grid, the grid against the true map, and
  AMCL over the 26 missions on that grid (the paper's localization statistics and histograms).
logs:
  mapping: {scenario: ../rp_mapping_12min.yaml}
  missions: {scenario: ../rp_missions_26.yaml}
tasks:
  - id: mapping-slam
    step: slam
    map_id: zone-3d
    inputs: {log: $mapping}
  - id: mapping-eval
    step: eval
    inputs: {ref: $mapping, est: $mapping-slam/optimised.tum, map: $mapping-slam/map.pcd}
  - id: mapping-grid
    step: grid
    map_id: zone
    inputs: {log: $mapping, trajectory: $mapping-slam/optimised.tum, align-to: $mapping}
  - id: mapping-mapcheck
    step: mapcheck
    inputs: {map: $mapping-grid/map.yaml, truth: $mapping/truth_map.yaml}
  - id: missions-localize
    step: localize
    inputs: {log: $missions, map: $mapping-grid/map.yaml, initial-pose-from: $missions, truth: $missions}
  - id: zone-review
    review: {map: $mapping-grid}
