#!/usr/bin/env bash
# The progressive method of two builds of the tool side by side on the same tubes: the
# eight generated shapes, three tubes of CGAL's data set and the punched armadillo, at the
# conformal height and at the optimal height (the tool's default), one core each run.
# Prints one line per tube and height: the symmetric stretch and flipped faces of each
# build, the relative change of the stretch, and the seconds of each run.
#   benchmark/compare_tool_builds.sh NEW_TOOL BASE_TOOL [GENERATE_TUBE] [FACES]
set -euo pipefail
new=$1 base=$2 generate=${3:-$(dirname "$1")/generate_tube} faces=${4:-20000}
work=$(mktemp -d /tmp/compare_tool_builds.XXXXXX)
trap 'rm -rf "$work"' EXIT
inputs=()
for shape in straight screwdriver star_pipe bent spring knot head bow; do
  "$generate" "$shape" "$faces" "$work/$shape.off" > /dev/null
  inputs+=("$work/$shape.off")
done
tar -xzf /usr/share/doc/libcgal-demo/data.tar.gz -C "$work" \
  data/meshes/ChineseDragon-10kv.off data/meshes/blade.off data/meshes/triangular_hole.off
inputs+=("$work"/data/meshes/*.off)
[ -f /tmp/cylindrical_scaling_scan/armadillo_punched.off ] && inputs+=(/tmp/cylindrical_scaling_scan/armadillo_punched.off)

field() { sed -n "s/.*\"$1\": *\([-0-9.e+]*\).*/\1/p" "$2" | head -1; }
run() { # tool input height json
  taskset -c 1 "$1" "$2" --method progressive --height "$3" --threads 1 --quiet -o "$work/out.obj" \
    --stats-json "$4" > /dev/null 2>&1 || echo '{"symmetric_stretch": nan, "flipped_faces": -1, "total": nan}' > "$4"
}
printf '%-28s %-8s %12s %12s %9s %6s %6s %8s %8s\n' input height sym_new sym_base change flips_n flips_b s_new s_base
for input in "${inputs[@]}"; do
  for height in auto optimal; do
    run "$new" "$input" $height "$work/new.json"
    run "$base" "$input" $height "$work/base.json"
    sn=$(field symmetric_stretch "$work/new.json"); sb=$(field symmetric_stretch "$work/base.json")
    printf '%-28s %-8s %12.6f %12.6f %+8.3f%% %6s %6s %8.3f %8.3f\n' "$(basename "$input" .off)" $height "$sn" "$sb" \
      "$(awk -v a="$sn" -v b="$sb" 'BEGIN { print 100 * (a / b - 1) }')" \
      "$(field flipped_faces "$work/new.json")" "$(field flipped_faces "$work/base.json")" \
      "$(field total "$work/new.json")" "$(field total "$work/base.json")"
  done
done
