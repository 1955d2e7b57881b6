#!/usr/bin/env bash
# An operator's day in miniature: runs scenarios/regrouping_day.yaml and, from outside
# the launcher as an operator would, replays the forecasts of
# scenarios/forecasts/regrouping_day.csv into it (launch_scripts/forecast.sh).
# usage: launch_scripts/regrouping_day.sh [run_scenario.sh options, e.g. --out DIR]
#        [--scenario FILE] [--forecasts FILE]
# Exit status: the launcher's (run_scenario.sh --help); 3 also when the forecasts could
# not be delivered. Environment: IFOM_BUILD_DIR (default build).
set -euo pipefail
# One compound command, read whole before it runs (run_scenario.sh says why).
{
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
scenario=$repo/scenarios/regrouping_day.yaml
forecasts=$repo/scenarios/forecasts/regrouping_day.csv
build=${IFOM_BUILD_DIR:-$repo/build}
out=""
args=()
while [ $# -gt 0 ]; do
  case $1 in
    --help) sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    --scenario) scenario=$2; shift 2 ;;
    --forecasts) forecasts=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) args+=("$1"); shift ;;
  esac
done
[ -n "$out" ] || out=$repo/runs/$(basename "$scenario" .yaml)-$(date +%Y%m%d-%H%M%S)
"$here/run_scenario.sh" "$scenario" --out "$out" --build-dir "$build" "${args[@]}" &
launcher=$!
trap 'kill -INT $launcher 2>/dev/null; wait $launcher; exit 130' INT TERM
for _ in $(seq 1 600); do
  [ -f "$out/domain.txt" ] && break
  kill -0 $launcher 2>/dev/null || break
  sleep 0.1
done
replay=0
if [ -f "$out/domain.txt" ]; then
  # Each forecast is sent 30 simulated seconds before its time (the ATS books it for its
  # time): at 20 times real time and more, ifom_forecast's own discovery of the ATS can
  # take longer than the tool's default lead of 5 s, and a forecast that arrives after its
  # time is refused, which moved the regrouping day's decisions (seen under ctest -j2).
  # The tool starts with the run, so it waits up to 60 s for the ATS (its default, 10 s, is
  # an operator's patience at a live run, shorter than a loaded machine's start-up).
  IFOM_BUILD_DIR=$build "$here/forecast.sh" "$out" --schedule "$forecasts" --lead 30 --wait 60 --issuer operator.day \
    || replay=$?
fi
status=0
wait $launcher || status=$?
if [ $status -eq 0 ] && [ $replay -ne 0 ]; then
  echo "regrouping_day: the forecasts were not delivered (ifom_forecast status $replay)" >&2
  status=3
fi
exit $status
}
