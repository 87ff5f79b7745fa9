#!/bin/sh
# Builds the learner's unit tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (CMakePresets.json, preset "sanitize", in ./build-sanitize) and runs them; any report fails.
# The whole suite's unit tests: cmake --build --preset sanitize && ctest --preset sanitize.
set -eu
cd "$(dirname "$0")/.."
cmake --preset sanitize
cmake --build --preset sanitize-learning
ctest --preset sanitize-learning
