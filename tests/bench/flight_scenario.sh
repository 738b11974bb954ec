# Sourced by lio_start.sh and correct_matrix.sh: the drone flights of issue 21 that our sample
# logs do not cover. A consumer IMU (biases 0.002 rad/s and 0.05 m/s^2 per axis, white noise
# 0.005 rad/s and 0.05 m/s^2 per sample at 200 Hz), a 16-ring LiDAR, 2 deg wobble.
# flight_scenario OUT.yaml NAME SEED TAKEOFF_M DISTANCE_M STATIC_S MOUNT_YAW_DEG [WORLD_YAML [OUTPUT_YAML]]
#   WORLD_YAML: lines under world.coal_roadway (indented 4); OUTPUT_YAML: lines under output (indented 2)
flight_scenario() {
  local out=$1 name=$2 seed=$3 at=$4 distance=$5 static=$6 yaw=$7 world=${8:-} output=${9:-}
  {
    echo "name: $name"
    echo "seed: $seed"
    echo "world:"
    echo "  type: coal_roadway"
    if [ -n "$world" ]; then printf '  coal_roadway:\n%s\n' "$world"; fi
    cat <<YAML
vehicle:
  type: drone
  flight:
    takeoff_at: $at
    distance: $distance
    wobble_deg: 2
    static_start: $static
sensors:
  lidar:
    rings: 16
    vfov_min_deg: -15
    vfov_max_deg: 15
    mount: [0.05, 0, 0.12, 0, 0, $yaw]
  imu:
    gyro_noise_density: 0.000354
    accel_noise_density: 0.00354
    gyro_bias: [0.002, 0.002, 0.002]
    accel_bias: [0.05, 0.05, 0.05]
YAML
    if [ -n "$output" ]; then printf 'output:\n%s\n' "$output"; fi
  } >"$out"
}
