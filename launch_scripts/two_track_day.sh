#!/usr/bin/env bash
# The scripted day on the two-track line: runs scenarios/two_track_day.yaml and, from
# outside the launcher as an operator would, replays scenarios/forecasts/two_track_day.csv
# into it (launch_scripts/regrouping_day.sh with that scenario and those forecasts).
# usage: launch_scripts/two_track_day.sh [regrouping_day.sh options, e.g. --out DIR]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
if [ "${1:-}" = --help ]; then
  sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//'
  exit 0
fi
exec "$here/regrouping_day.sh" --scenario "$repo/scenarios/two_track_day.yaml" \
  --forecasts "$repo/scenarios/forecasts/two_track_day.csv" "$@"
