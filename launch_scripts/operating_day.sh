#!/usr/bin/env bash
# The operating day's morning: runs scenarios/morning_peak.yaml (06:00-09:00 on the
# two-track line: the service plan, the day's forecast, passengers and loads; about 3 h
# of simulated time) through the launcher, with its report in the run folder.
# usage: launch_scripts/operating_day.sh [run_scenario.sh options, e.g. --out DIR]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
if [ "${1:-}" = --help ]; then
  sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
exec "$here/run_scenario.sh" "$repo/scenarios/morning_peak.yaml" "$@"
