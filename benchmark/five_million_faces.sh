#!/usr/bin/env bash
# The very large input of the hardening checklist: a generated tube of 5 million faces
# through the whole command-line tool (read, check, map, measure, write), for each
# method, printing wall time and peak memory, or the tool's clean error. Then the same
# input under an address-space limit, which must end in "out of memory" (exit status 1,
# nothing written), never in a crash. Not a test: minutes and gigabytes.
#   benchmark/five_million_faces.sh [BUILD_DIR [SCRATCH_DIR]]
# Environment: METHODS (default "harmonic progressive"), FACES (default 5000000),
# SHAPE (default spring), LIMIT_MB (the limited run's address space, default 1500; 0 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
scratch=${2:-/tmp/cylindrical_5M}
faces=${FACES:-5000000}
shape=${SHAPE:-spring}
limit_mb=${LIMIT_MB:-1500}
tool="$build/bin/cylindrical_parameterization"
mkdir -p "$scratch"
[ -x "$tool" ] && [ -x "$build/bin/generate_tube" ] || {
  echo "build first: cmake --build $build --target cylindrical_parameterization generate_tube"; exit 2; }

input="$scratch/${shape}_$faces.off"
[ -f "$input" ] || /usr/bin/time -f "generate_tube: %e s, peak %M KB" "$build/bin/generate_tube" "$shape" "$faces" "$input"
echo "input: $input ($(du -h "$input" | cut -f1))"

run() { # label, extra shell setup, tool arguments...
  local label=$1 setup=$2; shift 2
  local status=0
  ( eval "$setup"; exec /usr/bin/time -f "%e %M" -o "$scratch/time.txt" "$tool" "$@" --quiet ) \
    2> "$scratch/stderr.txt" || status=$?
  read -r wall peak_kb < <(tail -1 "$scratch/time.txt")
  printf '%-26s exit %d  %8.1f s  peak %6d MB  %s\n' "$label" "$status" "$wall" $((peak_kb / 1024)) \
    "$(grep -v '^Command exited' "$scratch/stderr.txt" | tail -1)"
}

for method in ${METHODS:-harmonic progressive}; do
  out="$scratch/${shape}_${faces}_$method.obj"
  run "$method" "" "$input" --method "$method" --height auto -o "$out" --stats-json "$scratch/$method.json"
  [ -f "$scratch/$method.json" ] && grep -o '"total": [0-9.e+-]*\|"symmetric_stretch": [0-9.e+-]*\|"flipped_faces": [0-9]*' \
    "$scratch/$method.json" | tr '\n' ' ' && echo
  rm -f "$out"
done

if [ "$limit_mb" -gt 0 ]; then
  out="$scratch/limited.obj"
  run "harmonic, ${limit_mb} MB limit" "ulimit -v $((limit_mb * 1024))" "$input" --method harmonic -o "$out"
  ls "$scratch"/limited.obj* 2> /dev/null && echo "FAILED: the limited run left output behind" && exit 1
  echo "limited run: nothing written"
fi
