#!/usr/bin/env bash
# Component test: a foreign reader, MONITOR (the Cyclone DDS reader ifom_cyclone_monitor,
# or ifom_dynamic_reader, Fast DDS with dynamic types from discovery alone), receives the
# VehicleState samples of a Fast DDS writer (ifom_fastdds_state_publisher, profile
# step_data_writer). Both readers take the same options and print the same lines. See
# docs/interoperability.md.
#
#   run_interop.sh CASE MONITOR PUBLISHER QOS_XML
#
# CASE  object   the writer announces its TypeObject but no TypeInformation:
#                the monitor must receive every sample with the right values
#       none     the writer announces the type name only: same expectation
#       full     TypeInformation + TypeObject (Fast DDS's default once the types are
#                registered): the local TypeObjectFactory must hold both, and
#                Cyclone DDS 0.10 is expected to reject the writer (no sample); if
#                it ever receives the samples, the test fails so that the docs and
#                the choice of announced type information get revisited.
# Each run takes its own DDS domain (flock on $TMPDIR/ifom-domains/<id>.lock, the
# scheme of launch_scripts/run_scenario.sh and ifom::dds::DomainLock), stops the
# processes it started by PID (also on failure) and cleans Fast DDS shared memory.
set -u
CASE=$1 MONITOR=$2 PUBLISHER=$3 QOS=$4
SAMPLES=10
WORK=$(mktemp -d /tmp/ifom-interop-XXXXXX)
MON_PID=""

cleanup() {
  if [[ -n "$MON_PID" ]] && kill -0 "$MON_PID" 2>/dev/null; then
    kill -TERM "$MON_PID" 2>/dev/null
    wait "$MON_PID" 2>/dev/null
  fi
  fastdds shm clean >/dev/null 2>&1 || true
  rm -rf "$WORK"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  echo "--- monitor stdout"; cat "$WORK/mon.out" 2>/dev/null
  echo "--- monitor stderr"; cat "$WORK/mon.err" 2>/dev/null
  echo "--- publisher";      cat "$WORK/pub.out" 2>/dev/null
  exit 1
}

# A domain id of our own, in the project's range 10..209: start from a hash of the
# case (fewer collisions to retry), take the first free lock and hold it to the end.
LOCK_DIR=${TMPDIR:-/tmp}/ifom-domains
mkdir -p "$LOCK_DIR"
start=$(( $(printf '%s' "interop-$CASE-$(basename "$MONITOR")" | cksum | cut -d' ' -f1) % 200 ))
DOMAIN=""
for i in $(seq 0 199); do
  id=$(( 10 + (start + i) % 200 ))
  exec 9>"$LOCK_DIR/$id.lock"
  if flock -n 9; then DOMAIN=$id; break; fi
  exec 9>&-
done
[[ -n "$DOMAIN" ]] || fail "no free domain id in 10..209"
echo "case $CASE on domain $DOMAIN"

if [[ $CASE == full ]]; then MON_TIMEOUT=5; else MON_TIMEOUT=15; fi
"$MONITOR" --domain "$DOMAIN" --count "$SAMPLES" --timeout "$MON_TIMEOUT" --typeinfo \
  >"$WORK/mon.out" 2>"$WORK/mon.err" &
MON_PID=$!
sleep 0.3
timeout -s TERM 30 "$PUBLISHER" --domain "$DOMAIN" --samples "$SAMPLES" --qos "$QOS" \
  --typeinfo "$CASE" --ack-timeout 3 >"$WORK/pub.out" 2>&1
PUB_RC=$?
# the monitor ends by itself (count reached or its timeout); bound the wait anyway
for _ in $(seq 1 200); do kill -0 "$MON_PID" 2>/dev/null || break; sleep 0.1; done
kill -0 "$MON_PID" 2>/dev/null && fail "monitor still running after its timeout"
wait "$MON_PID"; MON_RC=$?; MON_PID=""

grep -q "TYPEINFO local type_object=yes type_information=yes" "$WORK/pub.out" ||
  fail "the TypeObject/TypeInformation of ifom::msg::VehicleState is not registered"
received=$(grep -cE '^V[12] ' "$WORK/mon.out")

if [[ $CASE == full ]]; then
  [[ $received -eq 0 && $MON_RC -ne 0 ]] ||
    fail "Cyclone DDS received $received samples from a writer announcing TypeInformation:" \
         "the known incompatibility is gone, revisit docs/interoperability.md"
  echo "PASS (known limitation confirmed: Cyclone 0.10 rejects Fast DDS TypeInformation)"
  exit 0
fi

[[ $PUB_RC -eq 0 ]] || fail "publisher exit code $PUB_RC (no match or not acknowledged)"
[[ $MON_RC -eq 0 ]] || fail "monitor exit code $MON_RC"
[[ $received -eq $SAMPLES ]] || fail "monitor printed $received samples, expected $SAMPLES"
# every sample: V1 on even steps, V2 on odd, position_m = 10 k + 0.5, speed_mps = 0.25 k
for k in $(seq 0 $((SAMPLES - 1))); do
  vid=V$(( k % 2 + 1 ))
  expect=$(awk -v k="$k" -v v="$vid" 'BEGIN { printf "%s %d %.3f %.3f", v, k, 10*k+0.5, 0.25*k }')
  grep -qxF "$expect" "$WORK/mon.out" || fail "missing or wrong sample: '$expect'"
done
grep -q "TYPEINFO .*type=ifom::msg::VehicleState" "$WORK/mon.out" ||
  fail "monitor did not report the matched writer's type name"
echo "PASS: $received samples, values checked"
