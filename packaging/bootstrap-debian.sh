#!/usr/bin/env bash
# Installs everything HandEye Workbench needs to build and test on Debian 12 (bookworm),
# compiler and CMake included. Idempotent: packages already present are skipped, so a
# second run costs one dpkg query. Run as root (or with sudo available).
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config git
  # core
  libeigen3-dev libceres-dev libopencv-dev libopencv-contrib-dev libapriltag-dev
  nlohmann-json3-dev libyaml-cpp-dev libcli11-dev
  # core/acquisition: GenICam cameras through Aravis (libaravis-dev's aravis-0.8.pc needs
  # libusb-1.0.pc, which Debian 12 does not pull in), arv-tool-0.8, the fake GigE Vision
  # camera, and python3 for the reference robot server and its loopback tests
  libaravis-dev libusb-1.0-0-dev aravis-tools aravis-tools-cli python3
  # widgets / app (Qt6 first, then VTK; VTK's CMake config wants MPI's C bindings)
  qt6-base-dev libqt6opengl6-dev qt6-svg-dev libvtk9-dev libopenmpi-dev
  libegl-dev libgl-dev libgl1-mesa-dri libegl-mesa0
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth
  # packaging tests (ctest -L package): desktop-file-validate, appstreamcli, xmllint,
  # update-mime-database; CPack's DEB needs dpkg-shlibdeps (dpkg-dev, in build-essential)
  desktop-file-utils appstream libxml2-utils shared-mime-info dpkg-dev
  # habits enforced by .ci/run: formatting, clang-tidy (run-clang-tidy-14 is in clang-tidy-14),
  # clang with its sanitizer/libFuzzer runtime (`clang` gives the unversioned clang++ the fuzz
  # preset names), and ccache (used by CMake when found)
  clang-format-14 clang-tidy-14 clang-14 clang libclang-rt-14-dev ccache
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "bootstrap: all ${#packages[@]} packages already installed"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "bootstrap: installing ${#missing[@]} packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# --no-install-recommends: libvtk9-dev otherwise pulls a JDK, GDAL's extras and docs.
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "bootstrap: done"
