#!/usr/bin/env bash
# rigctl_exit_codes.sh RIGD RIGCTL RIG_FILE DIR: rigctl's exit codes against a running rigd --sim
# (issue 22): `status` exits 3 while the rig is not ready and 0 once it is (so scripts can wait
# on it), `captures --limit N` lists at most N, `--limit` with another command is usage (2),
# and a user outside the socket's group is told which group to join.
set -euo pipefail
rigd=$1 rigctl=$2 rig=$3 dir=$4
rm -rf "$dir" && mkdir -p "$dir"
sock=$dir/rigd.sock
"$rigd" --config "$rig" --sim --session-root "$dir/sessions" --socket "$sock" --log-level warn &
pid=$!
trap 'kill $pid 2>/dev/null || true' EXIT
for _ in $(seq 100); do [ -S "$sock" ] && break; sleep 0.05; done
# Right after start the simulated GNSS has no fix yet: not ready, exit 3 (or ready already: 0).
set +e
"$rigctl" --socket "$sock" status > "$dir/status0.txt"; first=$?
set -e
[ "$first" -eq 3 ] || [ "$first" -eq 0 ] || { echo "status exited $first"; exit 1; }
if [ "$first" -eq 3 ]; then grep -q "NOT READY" "$dir/status0.txt"; fi
ready=1
for _ in $(seq 200); do
  set +e
  "$rigctl" --socket "$sock" status > /dev/null; code=$?
  set -e
  [ $code -eq 0 ] && { ready=0; break; }
  [ $code -eq 3 ] || { echo "status exited $code while waiting"; exit 1; }
  sleep 0.1
done
[ $ready -eq 0 ] || { echo "the rig never became ready"; exit 1; }
"$rigctl" --socket "$sock" fire > /dev/null
"$rigctl" --socket "$sock" fire > /dev/null
n=$("$rigctl" --socket "$sock" --json captures --limit 1 | python3 -c 'import json,sys; print(len(json.load(sys.stdin)["captures"]))')
[ "$n" -eq 1 ] || { echo "captures --limit 1 listed $n"; exit 1; }
set +e
"$rigctl" --socket "$sock" status --limit 1 2> "$dir/usage.txt"; usage=$?
set -e
[ "$usage" -eq 2 ] && grep -q "for 'captures' only" "$dir/usage.txt"
# Permission denied names the group (as root the mode check does not bite: skip it then).
if [ "$(id -u)" -ne 0 ]; then
  chmod 000 "$sock"
  set +e
  "$rigctl" --socket "$sock" status 2> "$dir/denied.txt"; denied=$?
  set -e
  chmod 660 "$sock"
  [ "$denied" -eq 1 ] && grep -q "belongs to group" "$dir/denied.txt"
fi
"$rigctl" --socket "$sock" shutdown > /dev/null
wait $pid
trap - EXIT
echo "rigctl exit codes: ok"
