#!/usr/bin/env bash
# The rigd fault campaign in one command (issue 22): runs the fault-injection cases of the
# rigd suites and prints their figures — kills, faults injected, captures acknowledged, lost,
# gaps recorded against gaps injected — as docs/validation/rigd-faults.md records them.
#   tools/validate/rigd_faults.sh [BUILD_DIR]       (default build/release; needs its tests built)
set -euo pipefail
cd "$(dirname "$0")/../.."
build=${1:-build/release}
rigd_tests=$build/tests/unit/firmware_daemon/rv_test_rigd
kill_tests=$build/tests/unit/firmware_daemon/rv_test_rigd_kill
for t in "$rigd_tests" "$kill_tests"; do
  [ -x "$t" ] || { echo "rigd_faults: $t missing: cmake --build --preset release" >&2; exit 2; }
done
status=0
run() {  # a test binary with a doctest filter; its figures are its MESSAGE lines
  local out
  if ! out=$("$@" 2>&1); then status=1; echo "FAILED: $*" >&2; echo "$out" | tail -20 >&2; fi
  printf '%s\n' "$out" | grep "MESSAGE:" | sed 's/.*MESSAGE: //' || true
}
echo "== SIGKILL at random moments under two firing clients (rv_test_rigd_kill)"
run "$kill_tests" -tc="rigd kill -9*"
echo "== the disk full from each call of a capture on, the database included"
run "$rigd_tests" -tc="*database's writes included*"
echo "== descriptors used up (EMFILE) while clients come and go"
run "$rigd_tests" -tc="*out of file descriptors*"
echo "== a stop (SIGTERM, rigctl shutdown) with a fire in flight"
run "$rigd_tests" -tc="*fire in flight*"
echo "== signals at each step of a stop: SIGTERM + SIGINT again, SIGKILL"
run "$rigd_tests" -tc="*at each step of a stop*"
echo "== sensor outages: a quiet station, a partial NMEA epoch, a vanished receiver, a babbling"
echo "   receiver, a clock jump, a full store"
run "$rigd_tests" -tc="sensor hub*,sensor history*"
[ $status -eq 0 ] && echo "rigd faults: every case passed" || echo "rigd faults: a case FAILED (above)"
exit $status
