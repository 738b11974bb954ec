# Before/after blast pair, part 1: the zone before heading N3 is blasted. A short drive
# from the main tunnel up room N3 to its face and back, to map the area around it.
name: rp_blast_before
description: drive to heading N3 before the blast
seed: 21
world:
  type: room_and_pillar
  state: 0
  room_and_pillar:
    blasts:
      - heading: N3
        advance: 8
vehicle:
  type: lhd
  mission:
    start: [38, 5.5, 0]
    legs:
      - mode: navigating
        speed_kmh: 5
        waypoints: [[49.5, 5.5], [49.5, 80]]
      - mode: navigating
        reverse: true
        speed_kmh: 4
        waypoints: [[49.5, 66]]
sensors:
  lidar:
    columns: 512
