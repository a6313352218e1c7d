#!/usr/bin/env bash
# Installs every Debian package RenderView needs to build, test and run, and nothing else
# from outside. Idempotent: packages already installed are left alone and listed as such.
#   tools/setup.sh              everything (host tools, firmware, tests, benchmarks)
#   tools/setup.sh --firmware   only what the firmware-only build needs (rigd, rigctl)
#   tools/setup.sh --bench      everything, and the peers the benchmarks compare against
#                               (Blender for tools/bench/render_vs_blender.sh; not for CI)
set -euo pipefail

firmware_packages=(
  cmake ninja-build g++ pkg-config git
  libgpiod-dev libgphoto2-dev libboost-dev libgeographiclib-dev libsqlite3-dev
  nlohmann-json3-dev libtomlplusplus-dev libcli11-dev libspdlog-dev doctest-dev
  libsystemd-dev libssl-dev
  gpsd gpsd-clients python3-gps
  clang libclang-rt-14-dev clang-format
)
host_packages=(
  libraw-dev libopencv-dev libopencv-contrib-dev libceres-dev libembree-dev libopenexr-dev
  libtiff-dev libbenchmark-dev libraw-bin libassimp-dev
)

packages=("${firmware_packages[@]}")
case "${1:-}" in
  --firmware) ;;
  "") packages+=("${host_packages[@]}") ;;
  --bench) packages+=("${host_packages[@]}" blender) ;;
  -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
  *) echo "setup.sh: unknown option '$1' (expected --firmware, --bench or nothing)" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  if dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    :
  else
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages already installed"
  exit 0
fi

echo "setup: installing ${#missing[@]} package(s): ${missing[*]}"
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
