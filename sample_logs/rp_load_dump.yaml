# A production cycle as in the paper's missions: drive from the main tunnel to the draw
# point at heading N3, load (the bucket pushes into the muck pile, wheels slip), pull
# back 3 m, reverse out, drive to the dump point, dump, and return.
name: rp_load_dump
description: navigate, load at N3, pull back, dump at the dump point
seed: 31
world:
  type: room_and_pillar
  room_and_pillar:
    dump_point: [8, 5.5]
    muck_piles:
      - heading: N3
vehicle:
  type: lhd
  mission:
    start: [20, 5.5, 0]
    legs:
      - mode: navigating
        waypoints: [[49.5, 5.5], [49.5, 76]]
      - mode: loading
        speed_kmh: 1.5
        slip: 0.6
        waypoints: [[49.5, 79]]
        dwell: 4
      - mode: loading
        reverse: true
        speed_kmh: 2
        waypoints: [[49.5, 72.2]]  # the rear axle leads: the front axle pulls back 3 m to 76
      - mode: navigating
        reverse: true
        waypoints: [[49.5, 12], [52, 7.5], [60, 5.5]]
      - mode: navigating
        waypoints: [[38, 5.5], [12, 5.5]]
      - mode: dumping
        dwell: 8
      - mode: navigating
        reverse: true
        waypoints: [[30, 5.5]]
sensors:
  lidar:
    columns: 512
