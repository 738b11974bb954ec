# Before/after blast pair, part 2: the same zone after heading N3 advanced 8 m. The
# update drive goes up N3 into the new ground and back (the paper's map update).
name: rp_blast_after
description: update drive into heading N3 after an 8 m blast
seed: 21
world:
  type: room_and_pillar
  state: 1
  room_and_pillar:
    blasts:
      - heading: N3
        advance: 8
vehicle:
  type: lhd
  mission:
    start: [49.5, 60, 90]
    legs:
      - mode: navigating
        speed_kmh: 5
        waypoints: [[49.5, 88]]
      - mode: navigating
        reverse: true
        speed_kmh: 4
        waypoints: [[49.5, 62]]
sensors:
  lidar:
    columns: 512
