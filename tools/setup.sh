#!/usr/bin/env bash
# Install the Debian packages wrisees needs, build into build/ and run the main example.
set -euo pipefail
cd "$(dirname "$0")/.."
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update
$SUDO apt-get install -y --no-install-recommends cmake g++ make tcl-dev libeigen3-dev \
  libsuitesparse-dev liblapack-dev libspectra-dev libgtest-dev libbenchmark-dev gnuplot-nox
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
build/wrisees examples/bridge/seven_span.tcl "$@"
