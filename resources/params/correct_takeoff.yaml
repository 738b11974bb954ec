# For a start from a given pose or marker in the middle of a plain roadway (the drone
# paper's take-offs at M200-M600): the LIO holds the accelerometer bias and gravity it
# levelled on at rest, so the few scans of a take-off cannot start a lasting drift along
# the roadway, where neither the LIO nor the map can see it. Take-off at M200 of the
# 1000 m roadway: worst marker 0.079 m after correction instead of 0.17 m (see
# engine/lio/lio_params.hpp). Not for the automatic start search yet.
# Usage: adit correct LOG --map MAP.pcd --initial-marker M200 --markers manifest.json \
#          --params resources/params/correct_takeoff.yaml --out DIR
odometry:
  initial_accel_bias_sigma: 0.003
  initial_gravity_sigma: 0.003
