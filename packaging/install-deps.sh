#!/usr/bin/env bash
# Installs the Debian 12 packages Adit needs, and only those that are missing.
# On a prepared machine it calls neither apt-get update nor apt-get install, so it
# returns in well under a second. Safe to run any number of times.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build ccache pkg-config git
  # engine
  libeigen3-dev libpcl-dev libopencv-dev libyaml-cpp-dev nlohmann-json3-dev
  libtbb-dev libembree-dev libceres-dev libsodium-dev libarchive-dev libcli11-dev
  libfmt-dev libmstch-dev libboost-dev
  # ROS1 bag storage and message headers
  librosbag-storage-dev libroslz4-dev libbz2-dev libstd-msgs-dev libsensor-msgs-dev
  libnav-msgs-dev libgeometry-msgs-dev libtf2-msgs-dev
  # workstation
  qtbase5-dev libqt5opengl5-dev libvtk9-qt-dev libvtk9-dev libqcustomplot-dev libqt5svg5
  # packaging checks (.desktop, AppStream, dpkg-shlibdeps)
  desktop-file-utils appstream dpkg-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev python3-rosbag
  # real logs: MRPT's Malaga rawlogs, read with libmrpt-obs; icp-slam and pf-localization to
  # compare with (tests/realdata, tests/bench/mrpt_localization.sh)
  libmrpt-obs-dev mrpt-common mrpt-apps
  xvfb xauth libgl1-mesa-dri mesa-utils
)

missing=()
for p in "${packages[@]}"; do
  # dpkg-query prints "install ok installed" only for a fully installed package.
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
sudo=()
[[ $(id -u) -eq 0 ]] || sudo=(sudo)
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
