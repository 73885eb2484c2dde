#!/usr/bin/env bash
# Installs, from Debian 12's packages, whatever phong needs that is missing. Idempotent and
# non-interactive: a machine that has everything is left alone and nothing is downloaded.
#   scripts/install-deps.sh          build + test dependencies
#   scripts/install-deps.sh --web    also emscripten and headless chromium (make web, web tests)
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libglm-dev libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri
  libpng-dev libjpeg62-turbo-dev nlohmann-json3-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev glslang-tools
  libfreetype-dev fonts-dejavu-core libgif-dev libopenexr-dev
  libwebp-dev # .webp textures (src/image/webp.cpp); the build works without it and says so
  libglfw3-dev libimgui-dev
  libtinyobjloader-dev # bench/load only: the speed reference for the OBJ loader, never linked into phong
)
# The Python module (PHONG_PYTHON), its tests and examples; help2man writes the man page.
packages+=(python3-dev pybind11-dev python3-pybind11 python3-numpy python3-pytest python3-matplotlib help2man)
packages+=(python3-distributed python3-dask) # phong.dask and its tests (src/python/batch, python/phong)
packages+=(clang libclang-rt-14-dev llvm) # make fuzz (libFuzzer), llvm-symbolizer for sanitizer reports
if [[ "${1:-}" == "--web" ]]; then
  packages+=(emscripten nodejs chromium xvfb xauth)
  # npm comes with NodeSource's nodejs, which conflicts with Debian's npm package.
  command -v npm >/dev/null 2>&1 || packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi

echo "phong: installing ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
