# `adit grid --params resources/params/grid_survey.yaml`: the truest map of the walls. Each
# beam goes through the trajectory's full 3D pose (method projected: roll and pitch, not only
# yaw) and walls are marked only from returns within 8 m, where the tilted 2D LiDAR plane still
# cuts the walls near its own height. On the 12-minute drive with its SLAM trajectory: mean
# wall distance 1.8 cm, p95 5 cm, no doubled walls (tests/bench/headline_figures.sh mapping).
# Vehicles localize about as well on it as on the default map (the 26 missions: see
# docs/benchmarks.md), but the 8 m limit leaves less of a wide room mapped: use this one for
# surveys and map checks.
method: projected
mapping:
  max_range: 8
