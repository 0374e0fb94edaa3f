#!/usr/bin/env bash
# Installs (as root, with apt-get) every Debian 12 package motionsketch needs
# to build, test and run; only what is missing. Idempotent.
set -euo pipefail
PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  libsqlite3-dev nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev
  libglfw3-dev libglm-dev libimgui-dev libstb-dev libxi-dev libx11-dev libgl-dev libgl1-mesa-dri
  libceres-dev libeigen3-dev libopencv-dev libopencv-contrib-dev libtinygltf-dev
  libhidapi-dev libusb-1.0-0-dev libopenexr-dev libbullet-dev
  liblink-grammar-dev wordnet-dev
  libpq-dev postgresql
  clang libclang-rt-14-dev
  xvfb xauth xdotool x11-apps imagemagick python3
)
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "motionsketch: installing ${missing[*]}" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
fi
