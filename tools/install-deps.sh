#!/usr/bin/env bash
# Installs every Debian 12 package that the build, the tests and the viewer need.
# Idempotent: when everything is present it only runs dpkg-query (well under a second).
set -euo pipefail
packages=(
    build-essential cmake ninja-build pkg-config
    libvulkan-dev mesa-vulkan-drivers vulkan-tools vulkan-validationlayers
    glslang-tools spirv-tools
    libglm-dev libeigen3-dev libtinygltf-dev libglfw3-dev libgtest-dev libstb-dev
    libnanoflann-dev libcli11-dev nlohmann-json3-dev libsuitesparse-dev libimgui-dev
    libopenblas0-pthread
    xvfb xauth
    python3
    python3-numpy python3-opencv python3-meshio python3-vtk9
    clang-14 libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
    status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
    [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
    exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
sudo=""
if [[ $(id -u) -ne 0 ]]; then
    sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
