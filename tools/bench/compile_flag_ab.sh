#!/usr/bin/env bash
# Compiles each named source twice with its own command from a configured build's
# compile_commands.json, as it is and with FLAG appended (GCC: a later -g1 overrides -g),
# and prints the CPU time (user + system) of each compile and the totals with their
# ratio (docs/performance.md, "Build time"). The objects go to a temporary file.
# Usage: tools/bench/compile_flag_ab.sh BUILD_DIR FLAG SOURCE...
#   BUILD_DIR  configured with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON (and, for the -g1
#              question, -DIFOM_FULL_DEBUG_INFO=ON, so that the command has -g alone)
#   FLAG       e.g. -g1
#   SOURCE     a file name as its path ends, e.g. multibody_stepper.cpp
set -euo pipefail
if [ "${1:-}" = --help ] || [ $# -lt 3 ]; then
  sed -n '2,10p' "$0" | sed 's/^# \{0,1\}//'
  [ "${1:-}" = --help ] && exit 0 || exit 64
fi
build_dir=$1 flag=$2
shift 2
db="$build_dir/compile_commands.json"
[ -f "$db" ] || { echo "compile_flag_ab: no $db (configure with -DCMAKE_EXPORT_COMPILE_COMMANDS=ON)" >&2; exit 2; }
object=$(mktemp --suffix=.o) times=$(mktemp)
trap 'rm -f "$object" "$times"' EXIT
cpu_of() { # runs the command in $1's folder; prints its user + system seconds
  local dir=$1
  shift
  (cd "$dir" && /usr/bin/time -o "$times" -f '%U %S' "$@" >/dev/null) ||
    { echo "compile_flag_ab: the compile failed: $*" >&2; exit 2; }
  awk '{printf "%.2f", $1 + $2}' "$times"
}
total_a=0 total_b=0
for source in "$@"; do
  entry=$(awk -v want="$source" '
    /"directory":/ { dir = $0; sub(/.*"directory": "/, "", dir); sub(/",?$/, "", dir) }
    /"command":/   { cmd = $0; sub(/.*"command": "/, "", cmd); sub(/",?$/, "", cmd) }
    /"file":/      { f = $0; sub(/.*"file": "/, "", f); sub(/",?$/, "", f)
                     if (substr(f, length(f) - length(want)) == "/" want) { print dir; print cmd; exit } }' "$db")
  [ -n "$entry" ] || { echo "compile_flag_ab: $source is not in $db" >&2; exit 2; }
  dir=$(echo "$entry" | sed -n 1p)
  # JSON's escapes undone (\\ and \"), then the shell's by eval.
  command=$(echo "$entry" | sed -n 2p | sed 's/\\\\/\x01/g; s/\\"/"/g; s/\x01/\\/g')
  eval "words=($command)"
  # Replace the object after -o with the temporary one.
  for i in "${!words[@]}"; do [ "${words[$i]}" = -o ] && words[$((i + 1))]=$object; done
  a=$(cpu_of "$dir" "${words[@]}")
  b=$(cpu_of "$dir" "${words[@]:0:${#words[@]}-2}" "$flag" "${words[@]: -2}")
  printf '%-32s as is %6.1f s, with %s %6.1f s\n' "$source" "$a" "$flag" "$b"
  total_a=$(echo "$total_a + $a" | bc) total_b=$(echo "$total_b + $b" | bc)
done
printf 'total: as is %.1f s, with %s %.1f s, ratio %.2f\n' "$total_a" "$flag" "$total_b" \
  "$(echo "$total_b / $total_a" | bc -l)"
