#!/usr/bin/env bash
# Runs one scenario as separate processes, one DDS participant each: the OC, the ATS,
# and one vehicle plant and one VOBC per vehicle, on a free DDS domain id.
#
# usage: launch_scripts/run_scenario.sh SCENARIO.yaml [options]
#   --out DIR            run folder (default: runs/<scenario>-<date>-<time>)
#   --rate R             paced mode, R simulated seconds per wall second (1.0 = real time)
#   --domain N           DDS domain id (default: the first free one of 10..209, held by
#                        a lock file under $TMPDIR/ifom-domains for the run)
#   --build-dir DIR      where the programs were built (default: build)
#   --step-timeout S     wall seconds an input may take before it is a fault (default 10)
#   --startup-timeout S  wall seconds for discovery and the first inputs (default 60;
#                        discovery grows with the cube of the participants, docs/performance.md)
#   --discovery-server [ADDR]  discovery through a Fast DDS discovery server (fastdds
#                        discovery, listening on the IPv4 address ADDR, default
#                        127.0.0.1, at port 7400 + 250 x domain + 240) instead
#                        of all-to-all: start-up of 100 participants in a minute
#                        rather than never (docs/performance.md, "Scale series")
#   --discovery-client ADDR[:PORT]  discovery through the server another launcher
#                        started (--discovery-server ADDR on another host); the port
#                        defaults to that launcher's (the same domain's)
#   --only PARTS         start only these processes (comma-separated): ats, oc,
#                        vehicles (every plant and VOBC) or a vehicle id (its plant
#                        and VOBC); one launcher per host, each on the same --domain
#                        (required; the lock is shared), e.g. --only ats,oc on the
#                        wayside host and --only vehicles on another (docs/deployment.md).
#                        Each launcher watches and reports its own part (its status
#                        below, its run folder, no report); when a part fails, the
#                        other parts' processes miss its inputs and end with a step
#                        timeout (status 3); a VOBC's fault notice reaches every host
#   --qos FILE           the QoS profiles file of every process (default:
#                        $IFOM_QOS_FILE, else config/qos_profiles.xml);
#                        config/qos_profiles_udp.xml across hosts (docs/deployment.md)
#   --placement P        free (default): the kernel places and schedules the processes
#                        (SCHED_OTHER); paired: each vehicle's plant and VOBC share one
#                        CPU (vehicles round-robin over the CPUs the launcher may use)
#                        and every process runs SCHED_BATCH (no wake-up preemption):
#                        faster on a machine that runs nothing else, much slower beside
#                        other load (docs/performance.md, "Placement")
#   --on-fault F         continue (default): when a vehicle's VOBC dies, the run goes
#                        on (the launcher tells the others, docs/design.md "Faults": its
#                        plant brakes, the vehicle behind protects itself) and ends
#                        with status 5; stop: the first process that dies ends the run
#                        (status 3). The death of any other process always ends it,
#                        except that of a process --restart names.
#   --restart LIST       with --on-fault continue, the processes started again when
#                        they die or hang (comma-separated): oc, ats (default: both),
#                        or none. Each resumes from its journal, <run>/oc.journal and
#                        <run>/ats.journal (oc/README.md and ats/README.md, "Restart"):
#                        the run records the same bytes as without the fault. At most
#                        3 restarts per run.
#   --stall-after S      the stall rule (docs/design.md, "Faults"): a node that is not
#                        waiting while every other running node has waited more than
#                        S wall seconds for an input has stopped answering while
#                        running (a deadlock): the launcher ends it (status 150) and
#                        treats it as dead (default: half the step timeout, at least 2)
#   --no-report          do not write the report
#   --record             record every sample of every topic into <run>/recording.db3
#                        (ifom_record, tools/record/README.md): each node appends the
#                        lock-step samples it writes to <run>/tap, merged at the end
#                        (with --only, as --record-bus: the other hosts' nodes have no tap)
#   --record-bus         the same, every sample read over DDS by the recorder (slower:
#                        each lock-step writer gains a reliable reader, and the plants
#                        hold a step while the recorder is more than 500 steps behind)
#   --statistics         Fast DDS statistics on for every node (FASTDDS_STATISTICS);
#                        ifom_stats writes their table per topic to <run>/statistics.txt
#                        and <run>/statistics.csv (tools/stats/README.md)
#   --secure             DDS Security for every participant (authentication, access
#                        control, encryption; docs/design.md "Security"): the material
#                        of --security-dir, made there by make_security.sh if missing;
#                        not with --discovery-server (the server has no identity)
#   --security-dir DIR   the material of --secure (default: <build-dir>/security)
#   --allow-large-recordings  run even if the recordings may not fit into the free
#                        disk space of the run folder (ifom_validate --output-dir)
#   --help
# Environment: IFOM_QOS_FILE, a QoS profiles file to use instead of
# config/qos_profiles.xml (e.g. one that turns shared memory off); IFOM_SECURITY_DIR,
# what --secure sets (set by hand, it makes every participant secure as well).
#
# Exit status: 0 the run completed; 5 the run completed with faults (processes died and
# the run went on; the message, <run>/status.txt and <run>/faults.csv name them);
# 2 the scenario is invalid (no process started); 3 the run failed (a process failed
# and the run could not go on; the message and <run>/status.txt name it); 4 the
# launcher could not start the run; 130 interrupted (Ctrl-C). Every process is stopped
# in all cases.
set -uo pipefail
# The whole script is one compound command (to the closing brace at the end), which bash
# reads before it runs any of it: a launcher keeps its run when the file is changed under
# it (an edit or a git pull during a long run made it fail mid-run with a syntax error and
# left its processes running).
{

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
repo=$(cd "$here/.." && pwd)

usage() { awk 'NR > 1 && !/^#/ { exit } NR > 1' "${BASH_SOURCE[0]}" | sed 's/^# \{0,1\}//'; }
die() { echo "run_scenario: $*" >&2; exit 4; }

scenario="" out="" rate="0" domain="" build_dir="$repo/build" step_timeout="10" startup_timeout="60" report=1 discovery_server=0 placement=free on_fault=continue restart=oc,ats
allow_large=() stall_after=""
record=0 statistics=0
only="" discovery_listen=127.0.0.1 discovery_client=""
secure=0 security_dir=""
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=${2:?--out needs a value}; shift 2 ;;
    --rate) rate=${2:?--rate needs a value}; shift 2 ;;
    --domain) domain=${2:?--domain needs a value}; shift 2 ;;
    --build-dir) build_dir=${2:?--build-dir needs a value}; shift 2 ;;
    --step-timeout) step_timeout=${2:?--step-timeout needs a value}; shift 2 ;;
    --startup-timeout) startup_timeout=${2:?--startup-timeout needs a value}; shift 2 ;;
    --placement) placement=${2:?--placement needs a value}; shift 2
                 case $placement in paired|free) ;; *) echo "run_scenario: --placement is paired or free, not $placement" >&2; exit 64 ;; esac ;;
    --on-fault) on_fault=${2:?--on-fault needs a value}; shift 2
                case $on_fault in stop|continue) ;; *) echo "run_scenario: --on-fault is stop or continue, not $on_fault" >&2; exit 64 ;; esac ;;
    --restart) restart=${2:?--restart needs a value}; shift 2
               [[ $restart =~ ^(none|(oc|ats)(,(oc|ats))*)$ ]] || { echo "run_scenario: --restart is a list of oc and ats, or none, not $restart (only the wayside can be restarted, docs/design.md \"Faults\")" >&2; exit 64; } ;;
    --stall-after) stall_after=${2:?--stall-after needs a value}; shift 2
                   [[ $stall_after =~ ^[1-9][0-9]*$ ]] || { echo "run_scenario: --stall-after is a whole number of seconds, not $stall_after" >&2; exit 64; } ;;
    --no-report) report=0; shift ;;
    --record) record=1; shift ;;       # 1: taps, 2: over the bus
    --record-bus) record=2; shift ;;
    --statistics) statistics=1; shift ;;
    # Parts of a run over several hosts (docs/deployment.md): --only, the discovery
    # server's address, the QoS file.
    --discovery-server) discovery_server=1; shift
                        if [[ ${1:-} =~ ^[0-9]+(\.[0-9]+){3}$ ]]; then discovery_listen=$1; shift; fi ;;
    --discovery-client) discovery_client=${2:?--discovery-client needs ADDR[:PORT]}; shift 2 ;;
    --only) only=${2:?--only needs a list of parts}; shift 2 ;;
    --qos) export IFOM_QOS_FILE=${2:?--qos needs a file}; shift 2 ;;
    --secure) secure=1; shift ;;
    --security-dir) security_dir=${2:?--security-dir needs a value}; shift 2 ;;
    --allow-large-recordings) allow_large=(--allow-large-recordings); shift ;;
    -h|--help) usage; exit 0 ;;
    -*) echo "run_scenario: unknown option $1" >&2; usage >&2; exit 64 ;;
    *) [ -z "$scenario" ] || { echo "run_scenario: one scenario only" >&2; exit 64; }
       scenario=$1; shift ;;
  esac
done
[ -n "$scenario" ] || { usage >&2; exit 64; }
[ -n "$stall_after" ] || stall_after=$(awk -v t="$step_timeout" 'BEGIN { s = int(t / 2); print (s < 2 ? 2 : s) }')
[ -f "$scenario" ] || { echo "run_scenario: no such scenario file: $scenario" >&2; exit 2; }
scenario=$(cd "$(dirname "$scenario")" && pwd)/$(basename "$scenario")

# --secure: every participant started from here (nodes, observers, fault notices) finds
# its identity through IFOM_SECURITY_DIR (common/dds security.hpp).
if [ $secure -eq 1 ]; then
  # fastdds discovery (the server) takes no identity: the nodes would not authenticate it
  [ $discovery_server -eq 0 ] || { echo "run_scenario: --secure does not work with --discovery-server" >&2; exit 64; }
  [ -n "$security_dir" ] || security_dir="$build_dir/security"
  "$here/make_security.sh" "$security_dir" >/dev/null || die "--secure: cannot make the material in $security_dir"
  export IFOM_SECURITY_DIR
  IFOM_SECURITY_DIR=$(cd "$security_dir" && pwd)
elif [ -n "$security_dir" ]; then
  echo "run_scenario: --security-dir needs --secure" >&2; exit 64
fi

bin() {
  local p
  for p in "$build_dir/$1" "$build_dir/$2/$1" "$build_dir/tools/$1/$1" "$build_dir/tools/${1#ifom_}/$1"; do
    [ -f "$p" ] && [ -x "$p" ] && { echo "$p"; return 0; }
  done
  echo "run_scenario: program $1 not found under $build_dir (build the project first)" >&2
  return 1
}
validate=$(bin ifom_validate tools/validate) || exit 4
plant_bin=$(bin vehicle_plant vehicle_plant) || exit 4
vobc_bin=$(bin vobc vobc) || exit 4
ats_bin=$(bin ats ats) || exit 4
oc_bin=$(bin oc oc) || exit 4
fault_bin=$(bin ifom_fault tools/fault) || exit 4

# 1. The scenario is validated before any process starts.
if ! "$validate" "$scenario" >/dev/null; then
  exit 2
fi
mapfile -t vehicles < <("$validate" --vehicle-ids "$scenario")
[ ${#vehicles[@]} -gt 0 ] || die "no vehicles in $scenario"
name=$("$validate" --name "$scenario")

# The part of the run this launcher starts (--only; default: every process).
parts=()
if [ -n "$only" ]; then
  [ -n "$domain" ] || { echo "run_scenario: --only needs --domain (every host's launcher on the same one)" >&2; exit 64; }
  IFS=, read -ra parts <<<"$only"
  for p in "${parts[@]}"; do
    case " ats oc vehicles ${vehicles[*]} " in *" $p "*) ;;
      *) echo "run_scenario: --only: $p is none of ats, oc, vehicles, ${vehicles[*]}" >&2; exit 64 ;; esac
  done
fi
[ -z "$discovery_client" ] || [ $discovery_server -eq 0 ] ||
  { echo "run_scenario: --discovery-server or --discovery-client, not both" >&2; exit 64; }
wanted() { # process name (oc, ats, plant.V1, vobc.V1): is it this launcher's?
  [ ${#parts[@]} -gt 0 ] || return 0
  local p
  for p in "${parts[@]}"; do
    case $p in
      ats|oc) [ "$1" = "$p" ] && return 0 ;;
      vehicles) case $1 in plant.*|vobc.*) return 0 ;; esac ;;
      *) [ "$1" = "plant.$p" ] || [ "$1" = "vobc.$p" ] && return 0 ;;
    esac
  done
  return 1
}

# 2. A free domain id: held by a lock file for the whole run, so parallel runs and
#    tests on this machine never share one.
lock_dir=${TMPDIR:-/tmp}/ifom-domains
mkdir -p "$lock_dir"
take_domain() {
  local id=$1
  exec {domain_fd}>"$lock_dir/$id.lock" || return 1
  # the parts of one run (--only) share their domain's lock; a whole run has it alone
  if flock -n ${only:+-s} "$domain_fd"; then return 0; fi
  exec {domain_fd}>&-
  return 1
}
if [ -n "$domain" ]; then
  take_domain "$domain" || die "domain $domain is in use by another run"
else
  start=$(( ( $$ % 200 ) + 10 ))
  for offset in $(seq 0 199); do
    id=$(( 10 + ( start - 10 + offset ) % 200 ))
    if take_domain "$id"; then domain=$id; break; fi
  done
  [ -n "$domain" ] || die "no free DDS domain id"
fi

# 3. The run folder.
[ -n "$out" ] || out="$repo/runs/$name-$(date +%Y%m%d-%H%M%S)"
if ! "$validate" --output-dir "$out" "${allow_large[@]}" "$scenario" >/dev/null; then
  exit 2
fi
mkdir -p "$out/logs" "$out/vehicles" || die "cannot create $out"
out=$(cd "$out" && pwd)
cp "$scenario" "$out/scenario.yaml"
# the copy's line and vehicle paths are relative to the original: operator tools load this
echo "$scenario" >"$out/scenario_path.txt"
rm -f "$out/status.txt" "$out/pids.txt" "$out/faults.csv" "$out/oc.journal" "$out/ats.journal"
rm -rf "$out/waits" && mkdir -p "$out/waits" || die "cannot create $out/waits"

common=(--scenario "$scenario" --domain "$domain" --rate "$rate" --step-timeout "$step_timeout" --startup-timeout "$startup_timeout" ${IFOM_QOS_FILE:+--qos "$IFOM_QOS_FILE"})
# --record: every node taps what it writes (tools/record/README.md, "Taps"); a part of a
# run (--only) records over the bus, the other hosts' nodes have no tap here
[ $record -eq 1 ] && [ -n "$only" ] && record=2
tap_dir=""
if [ $record -eq 1 ]; then
  tap_dir="$out/tap"
  rm -rf "$tap_dir" && mkdir -p "$tap_dir" || die "cannot create $tap_dir"
  common+=(--tap "$tap_dir")
fi
names=() pids=() started_at=() server_pid="" notice_pids=() hung_pids=()
# --placement paired: the CPUs this launcher may use (its affinity list, e.g. "0-3,6")
cpus=()
if [ "$placement" = paired ]; then
  IFS=, read -ra ranges <<<"$(sed -n 's/^Cpus_allowed_list:[[:space:]]*//p' /proc/$$/status)"
  for r in "${ranges[@]}"; do
    for ((c = ${r%-*}; c <= ${r#*-}; c++)); do cpus+=("$c"); done
  done
  [ ${#cpus[@]} -gt 0 ] || die "--placement paired: cannot read this process's CPU list"
fi
start_process() { # name, CPU (empty: any), program, args...
  local pname=$1 cpu=$2 wrap=()
  shift 2
  wanted "$pname" || return 0 # another host's (--only)
  if [ "$placement" = paired ]; then
    wrap=(chrt --batch 0)
    [ -z "$cpu" ] || wrap=(taskset --cpu-list "$cpu" "${wrap[@]}")
  fi
  setsid "${wrap[@]}" "$@" --wait-beacon "$out/waits/$pname" >"$out/logs/$pname.log" 2>&1 </dev/null &
  pids+=($!)
  names+=("$pname")
  started_at+=("$SECONDS")
  echo "$pname $!" >>"$out/pids.txt"
}

stop_server() {
  [ -n "$server_pid" ] || return 0
  kill -TERM -- "-$server_pid" 2>/dev/null # its group: fastdds runs fast-discovery-server
  wait "$server_pid" 2>/dev/null
  server_pid=""
}

stop_notices() { # the ifom_fault notices of dead processes: until the run ends
  local p
  for p in "${notice_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${notice_pids[@]}"; do wait "$p" 2>/dev/null; done
  notice_pids=()
}

end_hung() { # the hung processes (stopped, docs/design.md "Faults"): by group, SIGKILL
  local p
  for p in "${hung_pids[@]}"; do kill -KILL -- "-$p" 2>/dev/null; done
  for p in "${hung_pids[@]}"; do wait "$p" 2>/dev/null; done
  hung_pids=()
}

stop_all() {
  local i alive
  end_hung
  for i in "${!pids[@]}"; do kill -TERM "${pids[$i]}" 2>/dev/null; done
  for _ in $(seq 1 50); do
    alive=0
    for i in "${!pids[@]}"; do kill -0 "${pids[$i]}" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  for i in "${!pids[@]}"; do
    kill -0 "${pids[$i]}" 2>/dev/null && kill -KILL -- "-${pids[$i]}" 2>/dev/null
  done
  stop_notices
  stop_server
  wait 2>/dev/null
  # segments left by killed processes; segments of live processes are kept
  command -v fastdds >/dev/null && fastdds shm clean >/dev/null 2>&1
}

# Observers (--record, --statistics): extra participants no node waits for (but see the
# plants' --recorder-lag below, with --record-bus), started
# before the nodes and not as the launcher's children (its waits are for the nodes);
# each ends by itself once <run>/status.txt is written, and the launcher waits for them
# (at most 20 s, 600 s for a recorder merging taps, then SIGTERM) before it exits.
observer_pids=()
start_observer() { # name, log, program, args...
  local oname=$1 olog=$2 pid
  shift 2
  pid=$(setsid "$@" >"$olog" 2>>"$out/logs/$oname.log" </dev/null & echo $!)
  observer_pids+=("$pid")
  echo "$oname $pid" >>"$out/pids.txt"
}
start_observers() {
  local record_bin stats_bin
  if [ $record -ne 0 ]; then
    record_bin=$(bin ifom_record tools/record) || exit 4
    start_observer ifom_record "$out/logs/ifom_record.log" "$record_bin" "$out" --domain "$domain" \
      ${tap_dir:+--tap "$tap_dir"}
  fi
  if [ $statistics -eq 1 ]; then
    stats_bin=$(bin ifom_stats tools/stats) || exit 4
    start_observer ifom_stats "$out/statistics.txt" "$stats_bin" "$out" --domain "$domain" \
      --csv "$out/statistics.csv"
    # every node's participant publishes the statistics topics ifom_stats reads
    export FASTDDS_STATISTICS="HISTORY_LATENCY_TOPIC;PUBLICATION_THROUGHPUT_TOPIC;SUBSCRIPTION_THROUGHPUT_TOPIC;RESENT_DATAS_TOPIC;HEARTBEAT_COUNT_TOPIC;ACKNACK_COUNT_TOPIC;DATA_COUNT_TOPIC;DISCOVERY_TOPIC"
  fi
}
wait_observers() {
  local p alive limit=200 # [0.1 s]; the recorder merges the taps after the run: 600 s
  [ ${#observer_pids[@]} -gt 0 ] || return 0
  [ -z "$tap_dir" ] || limit=6000
  for _ in $(seq 1 $limit); do
    [ -f "$out/status.txt" ] || break # the launcher itself failed: stop them now
    alive=0
    for p in "${observer_pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && break
    sleep 0.1
  done
  for p in "${observer_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${observer_pids[@]}"; do
    for _ in $(seq 1 20); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
  done
}
# Fast DDS 2.9 leaves some of a domain's shared-memory ports (/dev/shm/fastrtps_port<P>
# and its mutex) after the run, without the lock file `fastdds shm clean` looks for: a
# one-vehicle run left 16. Every process of the run has ended, so the domain's ports
# (7400 + 250 x domain + 0..249) go too, except those another process still maps (a
# monitor or a test's reader on the domain); not for a part of a run (--only).
remove_domain_ports() {
  local first p f mapped files=()
  [ -n "${domain:-}" ] && [ -z "$only" ] || return 0
  mapped=$(cat /proc/[0-9]*/maps 2>/dev/null | grep -o '/dev/shm/[a-z._]*fastrtps_port[0-9_a-z]*' | sort -u)
  first=$((7400 + 250 * domain))
  for ((p = first; p < first + 250; p++)); do
    for f in "/dev/shm/fastrtps_port$p" "/dev/shm/sem.fastrtps_port${p}_mutex"; do
      [ -e "$f" ] && ! grep -qxF "$f" <<<"$mapped" && files+=("$f")
    done
  done
  [ ${#files[@]} -eq 0 ] || rm -f "${files[@]}"
}
# the same at the start: what an earlier run on this domain left (a run killed before its
# trap, or one whose observer still mapped a port then), before this run's processes start
remove_domain_ports
trap 'wait_observers; remove_domain_ports' EXIT

interrupted=0
trap 'interrupted=1' INT TERM

echo "run_scenario: $name on DDS domain $domain, ${#vehicles[@]} vehicle(s), run folder $out"
echo "$domain" > "$out/domain.txt" # for operator tools (launch_scripts/forecast.sh)
if [ $discovery_server -eq 1 ]; then
  # A port of the domain's own block of 250 (7400 + 250 d) beyond every participant's
  # (offsets up to 11 + 2 x participant id), so parallel runs never share one.
  server_port=$(( 7400 + 250 * domain + 240 ))
  command -v fastdds >/dev/null || die "--discovery-server: no fastdds tool on the PATH"
  setsid fastdds discovery -i 0 -l "$discovery_listen" -p "$server_port" >"$out/logs/discovery_server.log" 2>&1 </dev/null &
  server_pid=$!
  echo "discovery_server $server_pid" >>"$out/pids.txt"
  export ROS_DISCOVERY_SERVER="$discovery_listen:$server_port" # Fast DDS 2.9: SIMPLE participants become its clients
elif [ -n "$discovery_client" ]; then # the server of another host's launcher
  [[ $discovery_client == *:* ]] || discovery_client="$discovery_client:$(( 7400 + 250 * domain + 240 ))"
  export ROS_DISCOVERY_SERVER="$discovery_client"
fi
start_observers
# the recorder is an observer no node waits for, except that the plants hold a step
# while it is more than 500 steps behind (it would lose samples beyond the writers'
# history of 1000; common/dds/include/ifom/dds/recorder_gate.hpp)
plant_extra=()
[ $record -eq 2 ] && plant_extra=(--recorder-lag 500)
# the wayside journals every cycle's inputs; a restarted node resumes from them (--restart)
oc_command=("$oc_bin" "${common[@]}" --journal "$out/oc.journal")
ats_command=("$ats_bin" "${common[@]}" --out "$out/operation" --journal "$out/ats.journal")
start_process oc "" "${oc_command[@]}"
start_process ats "" "${ats_command[@]}"
for i in "${!vehicles[@]}"; do
  v=${vehicles[$i]} cpu=""
  # a vehicle's plant and VOBC take turns (each waits for the other), so they share a
  # CPU; the run's domain offsets the round so that parallel runs start on different CPUs
  [ "$placement" = free ] || cpu=${cpus[$(((i + domain) % ${#cpus[@]}))]}
  start_process "plant.$v" "$cpu" "$plant_bin" "${common[@]}" --vehicle "$v" --out "$out/vehicles" "${plant_extra[@]}"
  start_process "vobc.$v" "$cpu" "$vobc_bin" "${common[@]}" --vehicle "$v"
done

# 4. Watch: progress of simulated time; the first process that fails stops the run.
status_name() {
  case $1 in
    0) echo "finished" ;; 2) echo "configuration error" ;;
    3) echo "fault: an input did not arrive in time" ;; 4) echo "DDS error" ;;
    5) echo "internal error" ;; 130) echo "interrupted" ;;
    147) echo "hung: stopped, not answering" ;; # 128 + SIGSTOP, which cannot kill
    150) echo "stalled: not answering while running, ended by the launcher" ;;
    *) [ "$1" -gt 128 ] && echo "killed by signal $(( $1 - 128 ))" || echo "status $1" ;;
  esac
}
declare -A done_status=()
failed="" failed_status=0 faults=()
# A hung process: alive and stopped (state T in /proc/PID/stat; an injected hang stops
# itself by SIGSTOP), so it answers nothing. Its status is given as 128 + SIGSTOP.
hung_status=147
is_hung() { # pid
  local rest
  { read -r rest <"/proc/$1/stat"; } 2>/dev/null || return 1 # gone: not hung
  rest=${rest##*) } # after "pid (comm) "
  [ "${rest%% *}" = T ]
}
# A process whose death the others survive (docs/design.md, "Faults"): a VOBC.
survivable() { case $1 in vobc.*) return 0 ;; *) return 1 ;; esac; }
# A dead process the run goes on without: its fault in faults.csv (wall seconds since
# the start) and a ProcessFault notice for the others (ifom_fault, until the run ends).
record_fault() { # name, status
  local what
  what=$(status_name "$2")
  echo "run_scenario: FAULT: $1 status $2 ($what) after ${SECONDS} s; the run goes on (--on-fault continue)" >&2
  faults+=("$1 status $2 ($what)")
  [ -f "$out/faults.csv" ] || echo "process,exit_status,what,wall_time_s" >"$out/faults.csv"
  echo "$1,$2,\"$what\",$SECONDS" >>"$out/faults.csv" # quoted: free text
  # A participant id from the top of the range (119, 118, ...), not the first free one,
  # which is the dead process's own: its shared-memory ports would be reset under the
  # processes still sending to it (docs/design.md, "Faults").
  IFOM_PARTICIPANT_ID=$((120 - ${#faults[@]})) setsid "$fault_bin" --domain "$domain" --process "$1" --exit-status "$2" \
    --detail "exit status $2 ($what)" >"$out/logs/fault.$1.log" 2>&1 </dev/null &
  notice_pids+=($!)
  echo "fault.$1 $!" >>"$out/pids.txt"
}
# A process --restart names (with --on-fault continue), at most 3 restarts per run.
restarts=0
restartable() { [ "$on_fault" = continue ] && [[ ",$restart," == *",$1,"* ]] && [ $restarts -lt 3 ]; }
# Starts the dead or hung process at index $1 (status $2) again, the ATS or the OC: it
# resumes from its journal (oc/README.md, "Restart").
restart_process() { # index, status
  local i=$1 rc=$2 what command=()
  case ${names[$i]} in oc) command=("${oc_command[@]}") ;; ats) command=("${ats_command[@]}") ;; esac
  what=$(status_name "$rc")
  restarts=$((restarts + 1))
  echo "run_scenario: FAULT: ${names[$i]} status $rc ($what) after ${SECONDS} s; restarted (--restart, $restarts of at most 3)" >&2
  faults+=("${names[$i]} status $rc ($what), restarted")
  [ -f "$out/faults.csv" ] || echo "process,exit_status,what,wall_time_s" >"$out/faults.csv"
  echo "${names[$i]},$rc,\"$what; restarted\",$SECONDS" >>"$out/faults.csv"
  if [ "$rc" -eq $hung_status ]; then # alive and silent: its participant must go first
    kill -KILL -- "-${pids[$i]}" 2>/dev/null
    wait "${pids[$i]}" 2>/dev/null
  fi
  # a participant id of its own, from the top of the range (as the notices: record_fault)
  rm -f "$out/waits/${names[$i]}"
  IFOM_PARTICIPANT_ID=$((120 - ${#faults[@]})) setsid "${command[@]}" --resume \
    --wait-beacon "$out/waits/${names[$i]}" >"$out/logs/${names[$i]}.restart$restarts.log" 2>&1 </dev/null &
  pids[$i]=$!
  started_at[$i]=$SECONDS
  unset "done_status[$i]"
  echo "${names[$i]} $! (restart $restarts)" >>"$out/pids.txt"
}
# The stall rule (docs/design.md, "Faults"): each node's wait beacon <run>/waits/<name>
# exists while it has waited more than 1 s for an input. When every running node but one
# has had its beacon for stall_after seconds or more, the one without is stalled (alive,
# not waiting, answering nothing: a deadlock, a busy loop) if it has run for twice that
# long (a restarted node may still be discovering); sets `stalled` to its index. Two or
# more without a beacon: no verdict (a wait cycle, or a node that is merely slow); nor
# for a part of a run (--only).
stalled_status=150
stalled=""
find_stalled() {
  local i now name mtime candidate="" waiting=0
  declare -A since=()
  stalled=""
  [ -z "$only" ] || return 1 # a part of a run: the other hosts' nodes are not seen here
  compgen -G "$out/waits/*" >/dev/null || return 1 # nobody waits long: the usual case
  now=$(date +%s)
  while read -r name mtime; do since[${name##*/}]=$mtime; done < <(stat -c '%n %Y' "$out"/waits/* 2>/dev/null)
  for i in "${!pids[@]}"; do
    [ -n "${done_status[$i]+x}" ] && continue
    if [ -n "${since[${names[$i]}]+x}" ]; then
      [ $((now - since[${names[$i]}])) -ge "$stall_after" ] || return 1 # not long yet
      waiting=$((waiting + 1))
    elif [ -z "$candidate" ]; then
      candidate=$i
    else
      return 1
    fi
  done
  [ -n "$candidate" ] && [ $waiting -ge 1 ] && [ $((SECONDS - started_at[candidate])) -ge $((2 * stall_after)) ] || return 1
  stalled=$candidate
}
show_progress() {
  local f line
  f="$out/vehicles/${vehicles[0]}.progress"
  [ -t 1 ] || return 0
  [ -f "$f" ] && read -r line <"$f" && printf '\r  simulated time %s   ' "$line"
}
SECONDS=0
while [ ${#done_status[@]} -lt ${#pids[@]} ]; do
  if [ $interrupted -eq 1 ]; then break; fi
  find_stalled
  for i in "${!pids[@]}"; do
    [ -n "${done_status[$i]+x}" ] && continue
    if is_hung "${pids[$i]}"; then
      rc=$hung_status # alive: ended at the run's end or with the run (end_hung)
      hung_pids+=("${pids[$i]}")
    elif [ "$i" = "$stalled" ]; then
      echo "run_scenario: ${names[$i]} waits for nothing while every other process has waited ${stall_after} s or more for an input: stalled, ending it" >&2
      kill -KILL -- "-${pids[$i]}" 2>/dev/null
      wait "${pids[$i]}" 2>/dev/null
      rc=$stalled_status
    elif ! kill -0 "${pids[$i]}" 2>/dev/null; then
      wait "${pids[$i]}" 2>/dev/null; rc=$?
    else
      continue
    fi
    done_status[$i]=$rc
    if [ $rc -ne 0 ] && [ -z "$failed" ]; then
      if restartable "${names[$i]}"; then
        restart_process "$i" "$rc"
      elif [ "$on_fault" = continue ] && survivable "${names[$i]}"; then
        record_fault "${names[$i]}" "$rc"
      else
        failed=${names[$i]} failed_status=$rc
      fi
    fi
  done
  [ -n "$failed" ] && break
  show_progress
  sleep 0.2
done
[ -t 1 ] && echo

if [ $interrupted -eq 1 ]; then
  echo "run_scenario: interrupted, stopping every process"
  stop_all
  echo "interrupted" >"$out/status.txt"
  exit 130
fi
if [ -n "$failed" ]; then
  echo "run_scenario: FAILED: $failed exited with status $failed_status ($(status_name "$failed_status"))" >&2
  if [ "$failed_status" -gt 128 ]; then # killed by a signal: its last words (e.g. an abort's)
    tail -n 5 "$out/logs/$failed.log"
  else
    grep -h -E "FAULT|ERROR" "$out/logs/$failed.log" | tail -n 3
  fi | sed 's/^/  /' >&2
  [ ${#faults[@]} -eq 0 ] || echo "run_scenario: after the fault(s): ${faults[*]}" >&2
  case $failed in plant.*) # docs/design.md, "Faults"
    echo "run_scenario: a plant is the simulated vehicle: without it nobody knows where the vehicle is, so the run cannot go on" >&2 ;;
  esac
  stop_all
  # what the others were waiting for when they were stopped (the chain of waits behind
  # the failure; RunReporter::settle)
  grep -H "stopped at step" "$out"/logs/*.log 2>/dev/null | sed -e "s|^$out/logs/||" -e 's/^/  /' | head -n 40 >&2
  echo "failed: $failed status $failed_status ($(status_name "$failed_status"))" >"$out/status.txt"
  echo "run_scenario: logs in $out/logs" >&2
  exit 3
fi
end_hung
stop_notices
stop_server
if [ ${#faults[@]} -eq 0 ]; then
  echo "completed" >"$out/status.txt"
  echo "run_scenario: all ${#pids[@]} processes finished in ${SECONDS} s wall time"
else
  printf -v list '%s; ' "${faults[@]}"
  echo "completed with faults: ${list%; }" >"$out/status.txt"
  echo "run_scenario: completed with faults in ${SECONDS} s wall time: ${list%; }"
fi

if [ $report -eq 1 ] && [ ${#parts[@]} -gt 0 ]; then
  # the report reads the ATS's and every vehicle's recordings from one run folder
  echo "run_scenario: no report for a part of the run (--only): copy the vehicle hosts' vehicles/ and faults.csv into the ATS host's run folder and run ifom_report --run DIR --scenario $scenario there (docs/deployment.md)"
elif [ $report -eq 1 ]; then
  report_bin=$(bin ifom_report tools/report) || exit 4
  "$report_bin" --run "$out" --scenario "$scenario" || die "report failed"
  echo "run_scenario: report: $out/report.md"
fi
[ ${#faults[@]} -eq 0 ] || exit 5
exit 0
}
