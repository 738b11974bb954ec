#!/usr/bin/env bash
# The Debian package: `cpack -G DEB` builds it; it holds both programs, the desktop entry,
# the icon, the AppStream metainfo and the sample scenarios; its Depends name the runtime
# packages and apt can install it (simulated: the test changes nothing on the machine);
# and the adit-studio it contains starts and renders a map.
# usage: deb_test.sh SOURCE_DIR BUILD_DIR WORK_DIR
set -euo pipefail
src=$1
build=$2
work=$3
rm -rf "$work"
mkdir -p "$work"

(cd "$build" && cpack -G DEB -B "$work" > "$work/cpack.log")
deb=$(ls "$work"/adit_*.deb)
echo "built $(basename "$deb") ($(du -h "$deb" | cut -f1))"

dpkg-deb -c "$deb" | awk '{print $NF}' > "$work/contents"
for f in ./usr/bin/adit ./usr/bin/adit-studio ./usr/share/applications/adit-studio.desktop \
         ./usr/share/icons/hicolor/scalable/apps/adit-studio.svg \
         ./usr/share/metainfo/io.github.adit.Studio.metainfo.xml ./usr/share/adit/sample_logs/rp_loop_60s.yaml; do
  grep -qx "$f" "$work/contents" || { echo "the package lacks $f"; exit 1; }
done

depends=$(dpkg-deb -f "$deb" Depends)
echo "Depends: $depends"
for p in libqt5widgets5 libvtk9.1 libvtk9.1-qt libyaml-cpp0.7 libgl1-mesa-dri libqt5svg5; do
  grep -q "$p" <<< "$depends" || { echo "Depends lacks $p"; exit 1; }
done
apt-get install --simulate --no-install-recommends "$deb" > "$work/apt.log" 2>&1 || {
  cat "$work/apt.log"
  echo "apt cannot install the package"
  exit 1
}

dpkg-deb -x "$deb" "$work/root"
desktop-file-validate "$work/root/usr/share/applications/adit-studio.desktop"
appstreamcli validate --no-net "$work/root/usr/share/metainfo/io.github.adit.Studio.metainfo.xml" > /dev/null

studio="$work/root/usr/bin/adit-studio"
env -u DISPLAY "$studio" --version | grep -q "adit-studio"  # needs no display
"$studio" "$src/tests/data/maps/corridor.yaml" --screenshot "$work/started.png" --size 640x480 > /dev/null
test -s "$work/started.png"
echo "the packaged adit-studio started and wrote $work/started.png"
