# The drone paper's correction schedule: one two-step correction every 20 s (0.05 Hz) of
# log time. Everything else keeps Adit's defaults (`adit correct --print-params`).
# Usage: adit correct LOG --map MAP.pcd --params resources/params/correct_paper.yaml --out DIR
rate_hz: 0.05
