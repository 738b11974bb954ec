#!/usr/bin/env bash
# The real logs the realdata test and tests/bench/mrpt_localization.sh run on, made in WORK_DIR:
#   sena.rawlog  the Malaga SENA log Debian's mrpt-common ships (a SICK laser and wheel
#                odometry driven once around the Telecom faculty, 224 scans in 59 s), copied
#                so that the path MRPT's apps read has no spaces
#   icp/         MRPT icp-slam's run on it (its demo configuration); icp.tum its path, the
#                reference, as a TUM file at the scans' times
#   sena.bag     the log as a ROS1 bag (adit_rawlog_to_bag)
#   grid/        `adit grid` of the bag along the icp-slam path: map.yaml, the map both
#                localizers run on (and map.gridmap.gz, the same map for MRPT)
#   demo.rawlog, demo.bag   localization_demo.rawlog (37 scans in 9 s) and its bag
#   demo_map.bag, demo_map.tum, demo_grid/   the map of localization_demo.simplemap (a mapping
#                run of the same building the day before, as MRPT's demo pairs them): its
#                keyframes, their poses and `adit grid` of them (and demo_grid/map.gridmap.gz)
# usage: prepare_malaga.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1
work=$(mkdir -p "$2" && cd "$2" && pwd)
importer="$build/tests/realdata/adit_rawlog_to_bag"
datasets=/usr/share/mrpt/datasets
rawlog="$datasets/2006-01ENE-21-SENA_Telecom Faculty_one_loop_only.rawlog"
for tool in "$build/app/adit" "$importer" /usr/bin/icp-slam /usr/bin/ros-map-yaml2mrpt "$rawlog"; do
  [[ -e $tool ]] || { echo "prepare_malaga.sh: $tool is missing (packaging/install-deps.sh installs MRPT)" >&2; exit 2; }
done

cp "$rawlog" "$work/sena.rawlog"
sed -e "s#^rawlog_file=.*#rawlog_file=$work/sena.rawlog#" -e "s#^logOutput_dir=.*#logOutput_dir=$work/icp#" \
  -e 's/^SHOW_PROGRESS_3D_REAL_TIME=.*/SHOW_PROGRESS_3D_REAL_TIME=0/' -e 's/^SAVE_3D_SCENE=.*/SAVE_3D_SCENE=0/' \
  /usr/share/mrpt/config_files/icp-slam/icp-slam_demo_classic.ini >"$work/icp-slam.ini"
rm -rf "$work/icp" "$work/grid" "$work/demo_grid"
icp-slam "$work/icp-slam.ini" >"$work/icp-slam.log" 2>&1
"$importer" "$work/sena.rawlog" "$work/sena.bag" --path "$work/icp/log_estimated_path.txt" "$work/icp.tum"
"$build/app/adit" grid "$work/sena.bag" --trajectory "$work/icp.tum" --out "$work/grid" >"$work/grid.log" 2>&1
ros-map-yaml2mrpt -q -w -i "$work/grid/map.yaml" -d "$work/grid" >/dev/null

cp "$datasets/localization_demo.rawlog" "$work/demo.rawlog"
"$importer" "$work/demo.rawlog" "$work/demo.bag"
"$importer" "$datasets/localization_demo.simplemap.gz" "$work/demo_map.bag" --poses "$work/demo_map.tum"
"$build/app/adit" grid "$work/demo_map.bag" --trajectory "$work/demo_map.tum" --out "$work/demo_grid" \
  >"$work/demo_grid.log" 2>&1
ros-map-yaml2mrpt -q -w -i "$work/demo_grid/map.yaml" -d "$work/demo_grid" >/dev/null
