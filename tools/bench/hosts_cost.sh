#!/usr/bin/env bash
# The cost of a run spread over two hosts (docs/deployment.md, "Cost of the split"): the
# scenario on one host (default QoS profile) and split over two network namespaces (the
# ATS and the OC in one, the vehicles in the other; UDP-only profile, default discovery)
# joined by a veth pair (namespaces), by a token bucket on it that queues and drops
# (token_bucket: tbf 2 Mbit/s, 2 ms) or through lossy_link (delay_loss: each frame 2 ms
# late, 5 % lost; this kernel has no netem), N rounds interleaved. Prints each run's mean
# of the plants' "step loop:" microseconds per step and its wall time, then the medians,
# and checks that every run recorded the bytes of the first one-host run. Needs root and
# the build's tests/support/lossy_link.
# usage: tools/bench/hosts_cost.sh [N (3)] [SCENARIO (three_vehicle_ifom)]
set -uo pipefail
repo=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
n=${1:-3}
scenario=${2:-$repo/scenarios/three_vehicle_ifom.yaml}
[ "$(id -u)" -eq 0 ] || { echo "hosts_cost: needs root (ip netns, veth, tc)" >&2; exit 4; }
launcher=$repo/launch_scripts/run_scenario.sh
udp=$repo/config/qos_profiles_udp.xml
work=$(mktemp -d)
# the namespaces' domain: a free one, its lock then shared with the launchers (--only)
lock_dir=${TMPDIR:-/tmp}/ifom-domains domain=""
mkdir -p "$lock_dir"
for id in $(seq 10 209); do
  exec {fd}>"$lock_dir/$id.lock"
  if flock -n "$fd"; then flock -n -s "$fd" && domain=$id && break; fi
  exec {fd}>&-
done
[ -n "$domain" ] || { echo "hosts_cost: no free DDS domain id" >&2; exit 4; }
w=ifom-bench-w-$$ v=ifom-bench-v-$$ lw=ifom-bench-lw-$$ lv=ifom-bench-lv-$$ l=ifom-bench-l-$$
link_pid=""
cleanup() {
  [ -z "$link_pid" ] || kill -TERM "$link_pid" 2>/dev/null
  for ns in "$w" "$v" "$lw" "$lv" "$l"; do ip netns del "$ns" 2>/dev/null; done
}
trap cleanup EXIT
for ns in "$w" "$v" "$lw" "$lv" "$l"; do ip netns add "$ns" && ip -n "$ns" link set lo up || exit 4; done
# w and v: one veth pair; lw and lv: each a veth pair to l, where lossy_link forwards
ip link add w0 netns "$w" type veth peer name v0 netns "$v" || exit 4
ip link add w0 netns "$lw" type veth peer name lw netns "$l" || exit 4
ip link add v0 netns "$lv" type veth peer name lv netns "$l" || exit 4
ip -n "$l" link set lw up && ip -n "$l" link set lv up || exit 4
for end in "$w w0 10.78.0.1" "$v v0 10.78.0.2" "$lw w0 10.78.0.1" "$lv v0 10.78.0.2"; do
  read -r ns dev addr <<<"$end"
  ip -n "$ns" addr add "$addr/24" dev "$dev"
  ip -n "$ns" link set "$dev" up
  ip -n "$ns" route add 224.0.0.0/4 dev "$dev"
done
step_us() { # run folder: the mean of its plants' microseconds per step
  sed -n 's/.*step loop: .* (\([0-9.]*\) us per step.*/\1/p' "$1"/logs/plant.*.log |
    awk '{ s += $1; n++ } END { if (n) printf "%.0f", s / n }'
}
split() { # run folder, wayside namespace, vehicles namespace
  local common=(--domain "$domain" --qos "$udp" --no-report --build-dir "$repo/build")
  ip netns exec "$2" "$launcher" "$scenario" --out "$1/wayside" "${common[@]}" --only ats,oc \
    >"$1.wayside.log" 2>&1 &
  ip netns exec "$3" "$launcher" "$scenario" --out "$1/vehicles" "${common[@]}" --only vehicles \
    >"$1.vehicles.log" 2>&1
  local rv=$?
  wait $!
  local rw=$?
  [ $rv -eq 0 ] && [ $rw -eq 0 ]
}
same() { # reference run folder, vehicles folder, operation folder
  local f ok=0
  for f in "$1"/vehicles/*.csv; do cmp -s "$f" "$2/$(basename "$f")" || { echo "  differs: $f"; ok=1; }; done
  for f in "$1"/operation/*.csv; do cmp -s "$f" "$3/$(basename "$f")" || { echo "  differs: $f"; ok=1; }; done
  return $ok
}
declare -A results=()
ref=""
for i in $(seq 1 "$n"); do
  for kind in one_host namespaces token_bucket delay_loss; do
    run=$work/$kind$i
    start=$SECONDS
    lost=""
    case $kind in
      one_host) "$launcher" "$scenario" --out "$run" --no-report --build-dir "$repo/build" >"$run.log" 2>&1 ;;
      namespaces) split "$run" "$w" "$v" ;;
      token_bucket)
        tc -n "$w" qdisc add dev w0 root tbf rate 2mbit burst 4kb latency 2ms
        tc -n "$v" qdisc add dev v0 root tbf rate 2mbit burst 4kb latency 2ms
        split "$run" "$w" "$v"
        rc=$?
        lost=$( (tc -s -n "$w" qdisc show dev w0; tc -s -n "$v" qdisc show dev v0) |
          sed -n 's/.*dropped \([0-9]*\).*/\1/p' | awk '{ s += $1 } END { print s " packets dropped" }')
        tc -n "$w" qdisc del dev w0 root
        tc -n "$v" qdisc del dev v0 root
        (exit $rc) ;;
      delay_loss)
        ip netns exec "$l" "$repo/build/tests/support/lossy_link" lw lv 2 0.05 "$i" >"$run.link.log" 2>&1 &
        link_pid=$!
        split "$run" "$lw" "$lv"
        rc=$?
        kill -TERM "$link_pid"
        wait "$link_pid"
        link_pid=""
        lost=$(cat "$run.link.log")
        (exit $rc) ;;
    esac || { echo "$kind run $i failed: $run"; exit 3; }
    wall=$((SECONDS - start))
    if [ $kind = one_host ]; then
      us=$(step_us "$run") vdir=$run/vehicles odir=$run/operation
    else
      us=$(step_us "$run/vehicles") vdir=$run/vehicles/vehicles odir=$run/wayside/operation
    fi
    [ -n "$ref" ] || ref=$run
    same "$ref" "$vdir" "$odir" && verdict="same recordings" || verdict="RECORDINGS DIFFER"
    echo "$kind run $i: $us us per step, $wall s wall, $verdict${lost:+, $lost}"
    results[$kind]+="$us "
  done
done
for kind in one_host namespaces token_bucket delay_loss; do
  echo "$kind: median $(tr ' ' '\n' <<<"${results[$kind]}" | sed '/^$/d' | sort -n | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }') us per step"
done
echo "run folders in $work"
