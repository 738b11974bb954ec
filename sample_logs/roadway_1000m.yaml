# The drone paper's full flight: take-off at marker M0, the whole 1000 m roadway at
# 1.5 m/s. Change flight.takeoff_at to 200, 400 or 600 for the paper's other rows.
name: roadway_1000m
description: drone flight over the whole 1000 m roadway from marker M0
seed: 43
world:
  type: coal_roadway
vehicle:
  type: drone
  flight:
    takeoff_at: 0
