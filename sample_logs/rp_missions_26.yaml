# The LHD paper's evaluation drive: 26 production missions chained over three draw points
# (headings N1, N2 and N3 of the default 120 m x 90 m zone; missions 1, 4,
# 7, .. go to N3, 2, 5, .. to N1, 3, 6, .. to N2). Each mission starts at the dump at the main
# tunnel's west end, facing west: navigate forward round through the west drift (and for
# N2 / N3 a cross-cut at y = 26.5, 45.5 or 64.5 in turn) up the draw point's room; load
# (the bucket pushes 2 m into the pile with wheel slip, dwells), pull back 3 m, reverse
# out into the main tunnel, drive to the dump point, dump. Legs carry their
# /vehicle_mode. For AMCL over long runs (loading mode, re-initialisation after loading,
# delocalization checks); no 3D LiDAR. About 69 min of log, 1.3 GB.
# The mine is the one rp_mapping_12min maps (same seed, same muck piles at N3 and N5), so
# that the missions can be localized on the grid map made from that drive, as the paper
# does; N1 and N2 are loaded at their faces without a pile.
name: rp_missions_26
description: 26 chained load-haul-dump missions over draw points N1, N2, N3; 2D LiDARs only
seed: 11
world:
  type: room_and_pillar
  room_and_pillar:
    dump_point: [16, 5.5]
    muck_piles:
      - heading: N3
      - heading: N5
vehicle:
  type: lhd
  mission:
    start: [20, 5.5, 180]
    legs:
      # mission 1: N3 through the cross-cut at y = 26.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 26.5], [49.5, 26.5], [49.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[49.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[49.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 2: N1, straight up the west drift
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[5.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[5.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[5.5, 12], [8, 7.5], [28, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 3: N2 through the cross-cut at y = 45.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 45.5], [28.5, 45.5], [28.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[28.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[28.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[28.5, 12], [31, 7.5], [39, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 4: N3 through the cross-cut at y = 64.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 64.5], [49.5, 64.5], [49.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[49.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[49.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 5: N1, straight up the west drift
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[5.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[5.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[5.5, 12], [8, 7.5], [28, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 6: N2 through the cross-cut at y = 26.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 26.5], [28.5, 26.5], [28.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[28.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[28.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[28.5, 12], [31, 7.5], [39, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 7: N3 through the cross-cut at y = 45.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 45.5], [49.5, 45.5], [49.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[49.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[49.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 8: N1, straight up the west drift
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[5.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[5.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[5.5, 12], [8, 7.5], [28, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 9: N2 through the cross-cut at y = 64.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 64.5], [28.5, 64.5], [28.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[28.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[28.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[28.5, 12], [31, 7.5], [39, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 10: N3 through the cross-cut at y = 26.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 26.5], [49.5, 26.5], [49.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[49.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[49.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 11: N1, straight up the west drift
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[5.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[5.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[5.5, 12], [8, 7.5], [28, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 12: N2 through the cross-cut at y = 45.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 45.5], [28.5, 45.5], [28.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[28.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[28.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[28.5, 12], [31, 7.5], [39, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 13: N3 through the cross-cut at y = 64.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 64.5], [49.5, 64.5], [49.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[49.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[49.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 14: N1, straight up the west drift
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[5.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[5.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[5.5, 12], [8, 7.5], [28, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 15: N2 through the cross-cut at y = 26.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 26.5], [28.5, 26.5], [28.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[28.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[28.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[28.5, 12], [31, 7.5], [39, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 16: N3 through the cross-cut at y = 45.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 45.5], [49.5, 45.5], [49.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[49.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[49.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 17: N1, straight up the west drift
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[5.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[5.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[5.5, 12], [8, 7.5], [28, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 18: N2 through the cross-cut at y = 64.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 64.5], [28.5, 64.5], [28.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[28.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[28.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[28.5, 12], [31, 7.5], [39, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 19: N3 through the cross-cut at y = 26.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 26.5], [49.5, 26.5], [49.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[49.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[49.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 20: N1, straight up the west drift
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[5.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[5.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[5.5, 12], [8, 7.5], [28, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 21: N2 through the cross-cut at y = 45.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 45.5], [28.5, 45.5], [28.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[28.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[28.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[28.5, 12], [31, 7.5], [39, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 22: N3 through the cross-cut at y = 64.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 64.5], [49.5, 64.5], [49.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[49.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[49.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 23: N1, straight up the west drift
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[5.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[5.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[5.5, 12], [8, 7.5], [28, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 24: N2 through the cross-cut at y = 26.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 26.5], [28.5, 26.5], [28.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[28.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[28.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[28.5, 12], [31, 7.5], [39, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 25: N3 through the cross-cut at y = 45.5
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 45.5], [49.5, 45.5], [49.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[49.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[49.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
      # mission 26: N1, straight up the west drift
      - {mode: navigating, waypoints: [[5.5, 5.5], [5.5, 77]]}
      - {mode: loading, speed_kmh: 1.5, slip: 0.6, waypoints: [[5.5, 79]], dwell: 4}
      - {mode: loading, reverse: true, speed_kmh: 2, waypoints: [[5.5, 72.2]]}
      - {mode: navigating, reverse: true, waypoints: [[5.5, 12], [8, 7.5], [28, 5.5]]}
      - {mode: navigating, waypoints: [[20, 5.5]]}
      - {mode: dumping, dwell: 8}
sensors:
  lidar_3d: false
