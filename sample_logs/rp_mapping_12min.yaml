# The full mapping drive of the room-and-pillar paper: about 12 minutes at ~5 km/h
# through the whole 120 m x 90 m zone, with loops, for 3D SLAM and grid mapping.
# Room centre lines of the default layout: x = 5.5, 28.5, 49.5, 70.5, 91.5, 114.5;
# y = 5.5 (main tunnel), 26.5, 45.5, 64.5, 85.
name: rp_mapping_12min
description: full-zone mapping drive with loops (12 min, ~5 km/h)
seed: 11
world:
  type: room_and_pillar
  room_and_pillar:
    muck_piles:
      - heading: N3
      - heading: N5
vehicle:
  type: lhd
  mission:
    start: [8, 5.5, 0]
    legs:
      - mode: navigating
        speed_kmh: 5
        waypoints: [[114.5, 5.5], [114.5, 85], [91.5, 85], [91.5, 26.5], [70.5, 26.5], [70.5, 85], [49.5, 85],
                    [49.5, 45.5], [28.5, 45.5], [28.5, 85], [5.5, 85], [5.5, 26.5], [49.5, 26.5], [49.5, 64.5],
                    [91.5, 64.5], [91.5, 45.5], [114.5, 45.5], [114.5, 26.5], [91.5, 26.5], [91.5, 5.5],
                    [28.5, 5.5], [28.5, 26.5], [5.5, 26.5], [5.5, 5.5], [20, 5.5]]
