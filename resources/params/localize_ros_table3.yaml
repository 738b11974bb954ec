# `adit localize --params resources/params/localize_ros_table3.yaml`: the room-and-pillar
# paper's ROS AMCL as it ran (Table 3 parameters, which are Adit's defaults too) with ROS's
# own choices where Adit's defaults differ: nav2's p = 1 + sum(pz^3) beam combination, kld_z
# plugged in as the quantile, resampling at every update, no augmented MCL, no global
# relocalizer and the alpha3-only loading model. For side-by-side comparisons.
filter:
  kld_z_mode: ros
  selective_resampling: false
  recovery_alpha_slow: 0
  recovery_alpha_fast: 0
laser:
  combination: cubic_sum
loading:
  max_slip: 0
relocalizer:
  enabled: false
