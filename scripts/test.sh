#!/bin/sh
# Builds causact and runs the whole test suite.
set -eu
cd "$(dirname "$0")/.."
./scripts/build.sh
ctest --test-dir build -j2 --output-on-failure
./scripts/test-sanitized.sh
