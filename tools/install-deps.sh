#!/usr/bin/env bash
# Installs every Debian 12 package that the build, the tests and the viewer need, and the npm
# glTF-Validator (the tests' real client of GLB) into .clients/. Idempotent: when everything is
# present it only runs dpkg-query and looks for the folder (well under a second).
set -euo pipefail
cd "$(dirname "$0")/.."
packages=(
    build-essential cmake ninja-build pkg-config
    libvulkan-dev mesa-vulkan-drivers vulkan-tools vulkan-validationlayers
    glslang-tools spirv-tools
    libglm-dev libeigen3-dev libtinygltf-dev libglfw3-dev libgtest-dev libstb-dev
    libnanoflann-dev libcli11-dev nlohmann-json3-dev libsuitesparse-dev libimgui-dev
    libmeshoptimizer-dev
    libopenblas0-pthread
    xvfb xauth
    python3
    python3-numpy python3-opencv python3-meshio python3-vtk9
    python3-dev pybind11-dev python3-pytest python3-distributed
    clang-14 libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
    status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
    [[ "$status" == "install ok installed" ]] || missing+=("$p")
done
sudo=""
if [[ $(id -u) -ne 0 ]]; then
    sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
# node and npm only where missing: NodeSource's nodejs bundles npm and conflicts with Debian's.
command -v node >/dev/null || missing+=(nodejs)
command -v npm >/dev/null || missing+=(npm)
if ((${#missing[@]} > 0)); then
    echo "install-deps: installing ${missing[*]}" >&2
    $sudo apt-get update -qq
    $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
# The Khronos glTF-Validator (a real client of the GLB output), project-local in .clients/.
if [[ ! -d .clients/node_modules/gltf-validator ]]; then
    npm install --prefix .clients --no-audit --no-fund --silent gltf-validator ||
        echo "install-deps: gltf-validator not installed (its test will skip)" >&2
fi
