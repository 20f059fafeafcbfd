#!/usr/bin/env bash
# Installs everything voxsurf needs to build, test and benchmark on Debian 12 (run as root).
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update
# libcairo2-dev + fonts-dejavu-core: legends, labels, path plots and contact sheets on PNG previews;
# ffmpeg: `voxsurf movie` runs it as a program, and its test reads the movie back with ffprobe.
$SUDO apt-get install -y --no-install-recommends \
  g++ cmake ninja-build pkg-config \
  libopenvdb-dev libboost1.74-dev libboost-iostreams1.74-dev libopenmesh-dev libopenexr-dev libimath-dev libtbb-dev \
  libyaml-cpp-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libpng-dev zlib1g-dev liblz4-dev liblzma-dev \
  libcairo2-dev fonts-dejavu-core \
  ffmpeg \
  clang libclang-rt-14-dev \
  libopenvdb-tools \
  slurm-wlm munge  # vdb_render, the peer in docs/benchmarks-peer.md; a real Slurm for tests/farm; clang: the fuzz build (docs/fuzzing.md)
