#!/usr/bin/env bash
# Installs every Debian 12 package this project needs. Quick when they are already installed:
# apt is only called for the packages that dpkg does not report as installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  glslang-tools glslang-dev spirv-tools
  libglfw3-dev libglm-dev
  libopenimageio-dev openimageio-tools libimath-dev zlib1g-dev libsquish-dev
  libtinygltf-dev
  libcli11-dev libeigen3-dev libtbb-dev nlohmann-json3-dev libimgui-dev
  libboost-dev libmpfr-dev libgmp-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth
  python3-numpy python3-matplotlib python3-openimageio
  clang-14 libclang-rt-14-dev clang-format
  parallel
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  [[ $(id -u) -eq 0 ]] || sudo_cmd=(sudo)
  export DEBIAN_FRONTEND=noninteractive
  "${sudo_cmd[@]}" apt-get update -qq
  "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
else
  echo "setup: all packages present"
fi
