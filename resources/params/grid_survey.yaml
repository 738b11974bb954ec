# `adit grid --params resources/params/grid_survey.yaml`: the truest map of the walls. Each
# beam goes through the trajectory's full 3D pose (roll and pitch, not only yaw) and walls
# are marked from returns within 8 m, where the tilted 2D LiDAR plane still cuts the walls
# near its own height. On the 12-minute drive: mean wall distance 1.9 cm, p95 5 cm, no
# doubled walls. Vehicles localize better on the default (flattened) map, which shows the
# walls as their flat 2D scans see them: use this one for surveys and map checks.
method: flattened
mapping:
  tilt_projection: true
  max_range: 8
