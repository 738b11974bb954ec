# The rp_loop_60s drive in a flat room-and-pillar zone: no floor rise, vertical walls.
# The fair case for the 2D baselines (a height slice and 2D scan matching), in which all
# grid mapping methods should do well; compare with rp_loop_60s (4 m rise, leaning walls).
name: rp_flat_loop
description: one mapping loop around a pillar in a flat zone with vertical walls
seed: 7
world:
  type: room_and_pillar
  room_and_pillar:
    elevation_change: 0
    wall_tilt_max_deg: 0
    muck_piles:
      - heading: N3
vehicle:
  type: lhd
  mission:
    start: [30, 5.5, 0]
    legs:
      - mode: navigating
        speed_kmh: 5
        waypoints: [[49.5, 5.5], [49.5, 26.5], [28.5, 26.5], [28.5, 5.5], [40, 5.5]]
sensors:
  lidar:
    columns: 512
