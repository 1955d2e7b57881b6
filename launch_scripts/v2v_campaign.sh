#!/usr/bin/env bash
# The V2V channel campaign (docs/v2v_channel.md): runs a formation scenario (default
# scenarios/three_vehicle_ifom.yaml) under every V2V loss probability x delay given,
# 9 runs one after the other, each with the scenario's own keys and a v2v_channel block
# {seed, loss_probability, delay_s} added, then ifom_campaign writes the table of the
# runs' index systems (report.json) and what the channels did (the VOBCs' end logs):
# OUT/v2v_campaign.md, .csv and the picture .png.
# usage: launch_scripts/v2v_campaign.sh [--scenario FILE] [--out DIR] [--seed N]
#        [--losses "0 0.05 0.2"] [--delays "0 0.05 0.1"] [--build-dir DIR]
# A scenario that already has a v2v_channel block is refused (the campaign sets it).
set -euo pipefail
# One compound command, read whole before it runs (run_scenario.sh says why).
{
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)
scenario="$repo/scenarios/three_vehicle_ifom.yaml"
out="$repo/runs/v2v_campaign"
seed=1
losses="0 0.05 0.2"
delays="0 0.05 0.1"
build_dir="$repo/build"
while [ $# -gt 0 ]; do
  case "$1" in
    --scenario) scenario=${2:?--scenario needs a file}; shift 2 ;;
    --out) out=${2:?--out needs a folder}; shift 2 ;;
    --seed) seed=${2:?--seed needs a number}; shift 2 ;;
    --losses) losses=${2:?--losses needs a list}; shift 2 ;;
    --delays) delays=${2:?--delays needs a list}; shift 2 ;;
    --build-dir) build_dir=${2:?--build-dir needs a folder}; shift 2 ;;
    --help) sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "v2v_campaign: unknown option $1" >&2; exit 64 ;;
  esac
done
[ -f "$scenario" ] || { echo "v2v_campaign: no such scenario: $scenario" >&2; exit 2; }
if grep -q '^v2v_channel:' "$scenario"; then
  echo "v2v_campaign: $scenario already has a v2v_channel block" >&2
  exit 2
fi
campaign="$build_dir/tools/report/ifom_campaign"
[ -x "$campaign" ] || { echo "v2v_campaign: $campaign not built" >&2; exit 4; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
scenario_dir=$(cd "$(dirname "$scenario")" && pwd)
runs=()
copy=""
trap 'rm -f "$copy"' EXIT
for loss in $losses; do
  for delay in $delays; do
    tag="loss${loss}_delay${delay}"
    # The copy lies beside the original, so its relative paths name the same files; it
    # is removed after the run (the run folder keeps its own copy).
    copy=$(mktemp "$scenario_dir/.v2v_campaign_XXXXXX.yaml")
    { cat "$scenario"; echo; echo "v2v_channel: {seed: $seed, loss_probability: $loss, delay_s: $delay}"; } > "$copy"
    rm -rf "${out:?}/$tag"
    status=0
    "$here/run_scenario.sh" "$copy" --out "$out/$tag" --build-dir "$build_dir" \
      > "$out/$tag.log" 2>&1 || status=$?
    rm -f "$copy"
    echo "v2v_campaign: loss $loss, delay $delay s: run status $status ($out/$tag)"
    runs+=("$loss:$delay:$out/$tag")
  done
done
"$campaign" --out "$out/v2v_campaign" "${runs[@]}"
exit
}
