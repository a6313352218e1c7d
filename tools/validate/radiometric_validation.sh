#!/usr/bin/env bash
# Validation of the Hoffman-sphere fit against the virtual rig (issue 6): 40 seeded trials at
# the default noise, each a fresh simulated sensor; reports how often the reported 1σ covers
# the truth (target 60–75 % for the responsivity), the rms z-scores and errors, and the
# error against fit time as the series grows. Writes radiometric-coverage.{json,csv,png} and
# radiometric-convergence.{json,csv,png} into OUT_DIR (default docs/validation/radiometric,
# the copy docs/validation/radiometric.md shows). Exit status 1 if the coverage misses.
#   tools/validate/radiometric_validation.sh [OUT_DIR] [TRIALS] [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-docs/validation/radiometric}
trials=${2:-40}
build=${3:-build/release}
tool=$build/tests/validation/rv_validate_radiometric
[ -x "$tool" ] || { echo "radiometric_validation: $tool missing: cmake --preset release && cmake --build --preset release --target rv_validate_radiometric" >&2; exit 2; }
"$tool" "$out" "$trials"
