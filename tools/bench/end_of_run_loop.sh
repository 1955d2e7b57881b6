#!/usr/bin/env bash
# Runs a scenario cut to a few seconds N times in a row, with core dumps on, and counts
# the runs that failed: how the end-of-run segfault of Fast DDS 2.9.1's content filters
# was found and how its absence was checked (docs/performance.md, "Start-up and end of
# run"). Run folders and any core file stay in the temporary folder it prints.
# usage: tools/bench/end_of_run_loop.sh [N (150)] [SCENARIO (three_vehicle_svom)] [DURATION_S (5)]
set -uo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
n=${1:-150}
scenario=${2:-$repo/scenarios/three_vehicle_svom.yaml}
duration=${3:-5}
work=$(mktemp -d)
dir=$(cd "$(dirname "$scenario")" && pwd)
# the cut copy lives elsewhere: its data paths made absolute
sed -e "s|^duration_s: .*|duration_s: $duration|" -e "s|\.\./data/|$dir/../data/|g" \
  "$scenario" >"$work/cut.yaml"
ulimit -c unlimited
cd "$work" || exit 4
failed=0
for i in $(seq 1 "$n"); do
  if ! "$repo/launch_scripts/run_scenario.sh" "$work/cut.yaml" --out "$work/run$i" --no-report \
    --build-dir "$repo/build" >"$work/run$i.log" 2>&1; then
    failed=$((failed + 1))
    echo "run $i: $(cat "$work/run$i/status.txt" 2>/dev/null)"
  fi
done
echo "$failed of $n runs failed; run folders and any core file in $work"
[ "$failed" -eq 0 ]
