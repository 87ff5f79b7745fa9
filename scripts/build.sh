#!/bin/sh
# Configures and builds causact in ./build (Release, 2 jobs).
set -eu
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
