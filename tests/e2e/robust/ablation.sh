#!/usr/bin/env bash
# Issue #11's ablation (not a ctest test: minutes of work): each sequence simulated once, then
# `sextant run` with the baseline and with each robustness method on, APE RMSE after SE(3)
# alignment (`sextant eval`), the median engine ms per scan from the run summary (wall clock:
# unreliable on a loaded machine) and the CPU time of the whole run (decode + engine, user + system
# from /usr/bin/time) per processed scan. Speed figures come from the Google Benchmark program
# tests/bench/ablation (sextant_ablation_bench: the same sequences, engine CPU per scan).
# usage: ablation.sh SEXTANT WORKDIR DURATION_S [SEQUENCE...]   (a SEQUENCE is scene:motion[:dust])
set -euo pipefail
sextant=$(realpath "$1") work=$2 duration=$3
shift 3
sequences=("$@")
[[ ${#sequences[@]} -gt 0 ]] || sequences=(office:handheld long_corridor:handheld tunnel:handheld:0.05 field:handheld forest:handheld)
# Every method is off in the baseline (the engine's own defaults may differ: they are set from this table).
base="${ABLATION_SET:-} --set adaptive_voxel=false --set range_image_filter=false --set stability_weighting=false --set degeneracy_remap=false"
methods=(baseline "adaptive_voxel=true" "range_image_filter=true" "stability_weighting=true" "degeneracy_remap=true")
mkdir -p "$work"
echo "| sequence | method | APE RMSE m | wall ms/scan (median) | CPU ms/scan | divergences | degenerate scans |"
echo "|---|---|---|---|---|---|---|"
for seq in "${sequences[@]}"; do
  IFS=: read -r scene motion dust <<< "$seq"
  dir="$work/${scene}_${motion}${dust:+_dust$dust}"
  mkdir -p "$dir"
  if [[ ! -f "$dir/rec.pcap.zst" ]]; then
    "$sextant" sim --scene "$scene" --sensor vlp16 --motion "$motion" --duration "$duration" --seed 1 \
      ${dust:+--dust $dust} --quiet -o "$dir/rec.pcap.zst" --ground-truth "$dir/gt.tum" > "$dir/sim.txt" 2>&1
  fi
  for m in "${methods[@]}"; do
    name=${m%%=*}
    extra=()
    [[ $m == baseline ]] || extra=(--set "$m")
    # shellcheck disable=SC2086
    /usr/bin/time -f "%U %S" -o "$dir/$name.time" "$sextant" run "$dir/rec.pcap.zst" --quiet --threads 1 $base "${extra[@]}" --trajectory "$dir/$name.tum" \
      --health "$dir/$name.csv" > "$dir/$name.run.txt" 2>&1 || { echo "| $seq | $name | run failed | | | | |"; continue; }
    "$sextant" eval -r "$dir/gt.tum" -e "$dir/$name.tum" --align se3 --json > "$dir/$name.eval.json" 2>/dev/null || true
    rmse=$(sed -n 's/.*"ape_trans": {"rmse": \([0-9.eE+-]*\).*/\1/p' "$dir/$name.eval.json")
    ms=$(sed -n 's/.*ms per scan: median \([0-9.]*\).*/\1/p' "$dir/$name.run.txt")
    stats=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
                     { d += $c["diverged"]; g += ($c["degenerate_position"] + $c["degenerate_rotation"] > 0) }
                     END { printf "%d | %d/%d", d, g, NR - 1 }' "$dir/$name.csv")
    poses=$(grep -vc '^#' "$dir/$name.tum" || true)
    cpu=$(awk -v n="$poses" '{ if (n > 0) printf "%.1f", 1000 * ($1 + $2) / n }' "$dir/$name.time")
    echo "| $seq | $name | ${rmse:-n/a} | ${ms:-n/a} | ${cpu:-n/a} | $stats |"
  done
done
