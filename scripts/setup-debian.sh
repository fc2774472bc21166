#!/usr/bin/env bash
# Installs every build and run dependency from Debian 12's packages. Idempotent: when everything is
# already installed it only checks (no apt-get update), so repeated runs take a second.
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config ninja-build
  libeigen3-dev libbullet-dev libtomlplusplus-dev libcli11-dev libfuzzylite-dev
  libosmesa6-dev libimgui-dev libstb-dev libglfw3-dev python3-glad
  ffmpeg xvfb xauth x11-apps imagemagick fonts-dejavu-core
  libgtest-dev libgmock-dev libbenchmark-dev
  clang libclang-rt-14-dev clang-format
  slurm-wlm munge
  help2man dpkg-dev strace
  pybind11-dev python3-dev python3-numpy python3-scipy python3-pytest python3-matplotlib
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#PACKAGES[@]} Debian packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
echo "setup: installing ${missing[*]}"
# libosmesa6 must match the Mesa version of libglapi-mesa: update first so both come from the same release.
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
