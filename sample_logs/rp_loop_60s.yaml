# Room-and-pillar zone of the LHD paper (120 m x 90 m, 4 m floor rise, leaning rough
# walls); the LHD drives one loop around a pillar at ~5 km/h, as a short mapping drive.
# Used by the demo and the tests. About 65 s of log.
name: rp_loop_60s
description: one mapping loop around a pillar in the room-and-pillar zone
seed: 7
world:
  type: room_and_pillar
  room_and_pillar:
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
