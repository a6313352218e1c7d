#!/usr/bin/env bash
# Sets everything up, builds and runs every test:
#   1. installs the Debian packages (tools/setup.sh), then checks that every C++ file is as
#      clang-format writes it (tools/check_format.sh)
#   2. release build with warnings as errors, all tests (CTest), then the main job
#      (tools/demo.sh, skip with RV_SKIP_DEMO=1) and the check of its report
#   3. firmware-only build (no OpenCV/Ceres/Embree/LibRaw/OpenEXR) and its tests
#   4. ASan + UBSan build and all tests (skip with RV_SKIP_ASAN=1 for a quick local run)
#   5. the libFuzzer targets, each for RV_FUZZ_SECONDS (20 s; 0 skips them), tools/fuzz.sh
# The suites include the command-line checks of tests/cli (exit codes, messages, no partial
# output), run against each build's rview and rigd.
set -euo pipefail
cd "$(dirname "$0")/.."

tools/setup.sh
echo "=== clang-format (tools/check_format.sh) ==="
tools/check_format.sh
jobs=$(nproc)

run_preset() {
  local preset=$1
  echo "=== ${preset}: configure, build, test ==="
  cmake --preset "$preset" >/dev/null
  cmake --build --preset "$preset" -j "$jobs"
  ctest --preset "$preset" -j "$jobs"
}

run_preset release
# The main job end to end on the simulated rig (issue 11: the demo runs in CI), and a check
# that its report holds this run's numbers.
if [ "${RV_SKIP_DEMO:-0}" != "1" ]; then
  echo "=== the main job (tools/demo.sh) and its report ==="
  tools/demo.sh
  python3 tools/demo/check_report.py out/demo
fi
run_preset firmware
if [ "${RV_SKIP_ASAN:-0}" != "1" ]; then
  run_preset asan
fi
if [ "${RV_FUZZ_SECONDS:-20}" != "0" ]; then
  tools/fuzz.sh "${RV_FUZZ_SECONDS:-20}"
fi
