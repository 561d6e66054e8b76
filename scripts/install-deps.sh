#!/usr/bin/env bash
# Installs everything quatray needs on Debian 12 (bookworm): compiler, CMake and libraries.
#   --tests   also what the test suite runs beside quatray: Slurm and munge (the render
#             farm's integration test starts a single-node cluster), ffmpeg (MP4s),
#             poppler-utils and librsvg2-bin (the slide tests draw the PDFs and SVGs),
#             curl (the serve tests' HTTP client), and the Python module's tests and
#             example: pytest, Pillow (reads the CLI's PNGs), SciPy (its Slerp beside
#             quatray's) and matplotlib (headless plots)
#   --browser also chromium and chromium-driver, for the explorer page's browser test
#             (CTest label browser; skipped without them): 142 MB to download and some
#             four minutes to install on a fresh machine; .ci/run asks for them, so
#             CI runs the browser test instead of skipping it
set -euo pipefail
packages=(
  build-essential cmake pkg-config file clang libclang-rt-14-dev
  libembree-dev libopenimageio-dev libglm-dev libtbb-dev libyaml-dev
  libtinyobjloader-dev libcli11-dev catch2
  libpango1.0-dev libcairo2-dev fonts-dejavu-core fonts-dejavu-extra libgif-dev libpng-dev zlib1g-dev
  libtinygltf-dev libcpp-httplib-dev
  pybind11-dev python3-dev python3-numpy
)
case ${1:-} in
  --tests) packages+=(slurm-wlm munge ffmpeg poppler-utils librsvg2-bin curl
                     python3-pytest python3-pil python3-scipy python3-matplotlib) ;;
  --browser) packages+=(chromium chromium-driver) ;;
  "") ;;
  *) echo "usage: $0 [--tests | --browser]" >&2; exit 2 ;;
esac
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
