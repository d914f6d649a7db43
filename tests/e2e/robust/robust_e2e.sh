#!/usr/bin/env bash
# Issue #11's end-to-end checks on short simulated sequences (sextant sim -> sextant run --health):
#   degenerate SCENE MIN_SHARE MAX_SHARE MAX_ROT_SHARE: the share of updated scans whose position
#     information is degenerate along the world x axis (the corridor's and the tunnel's axis) lies
#     in [MIN_SHARE, MAX_SHARE] (the corridor must be flagged; the office, a closed room, must
#     not); no more than MAX_ROT_SHARE of them flag any rotation, and none flags a position
#     direction other than x (walls, floor and ceiling hold y, z and every rotation);
#   dust: the tunnel in airborne dust with range_image_filter on: no divergence, a pose for every
#     processed scan, dust dropped as small clusters, APE within a loose bound.
# usage: robust_e2e.sh SEXTANT WORKDIR degenerate SCENE DURATION MIN MAX MAX_ROT | dust DURATION DENSITY APE_LIMIT
set -euo pipefail
sextant=$1 work=$2 mode=$3
shift 3
rm -rf "$work" && mkdir -p "$work" && cd "$work"
fail() { echo "robust $mode: FAIL: $*" >&2; exit 1; }
# column NAME: the 1-based index of NAME in health.csv's header.
column() { head -1 health.csv | tr ',' '\n' | grep -nx "$1" | cut -d: -f1; }

if [[ $mode == degenerate ]]; then
  scene=$1 duration=$2 min=$3 max=$4 max_rot=$5
  "$sextant" sim --scene "$scene" --sensor vlp16 --motion handheld --duration "$duration" --seed 1 --quiet \
    -o rec.pcap.zst --ground-truth gt.tum > sim.txt 2>&1 || fail "sim: $(cat sim.txt)"
  "$sextant" run rec.pcap.zst --quiet --trajectory est.tum --health health.csv > run.txt 2>&1 || fail "run: $(cat run.txt)"
  m=$(column matches) d=$(column degenerate_position) ax=$(column pos_axis0_x) f=$(column first_scan)
  dr=$(column degenerate_rotation)
  [[ -n $m && -n $d && -n $ax && -n $f && -n $dr ]] || fail "health.csv lacks the degeneracy columns"
  # along x / more than one position direction / any rotation, each as a share of updated scans
  read -r share multi rot < <(awk -F, -v m="$m" -v d="$d" -v ax="$ax" -v f="$f" -v dr="$dr" 'NR > 1 && $f == 0 && $m > 0 {
      n++; if ($d >= 1 && ($ax > 0.9 || $ax < -0.9)) k++; if ($d >= 2) two++; if ($dr >= 1) r++ }
      END { if (n == 0) exit 1; printf "%.3f %.3f %.3f\n", k / n, two / n, r / n }' health.csv) \
    || fail "no updated scans in health.csv"
  echo "robust degenerate $scene ${duration}s: share of scans degenerate along x: $share (expected $min..$max)," \
       "with 2+ position directions: $multi (expected 0), with a rotation: $rot (expected <= $max_rot)"
  awk -v s="$share" -v lo="$min" -v hi="$max" 'BEGIN { exit !(s >= lo && s <= hi) }' || fail "share $share outside $min..$max"
  awk -v s="$multi" 'BEGIN { exit !(s == 0) }' || fail "$multi of the scans flag more than the corridor axis in position"
  awk -v s="$rot" -v hi="$max_rot" 'BEGIN { exit !(s <= hi) }' || fail "rotation flagged in $rot of the scans (> $max_rot)"
elif [[ $mode == dust ]]; then
  duration=$1 density=$2 limit=$3
  "$sextant" sim --scene tunnel --sensor vlp16 --motion handheld --duration "$duration" --seed 1 --dust "$density" \
    --quiet -o rec.pcap.zst --ground-truth gt.tum > sim.txt 2>&1 || fail "sim: $(cat sim.txt)"
  "$sextant" run rec.pcap.zst --quiet --set range_image_filter=true --trajectory est.tum --health health.csv \
    > run.txt 2>&1 || fail "run: $(cat run.txt)"
  "$sextant" eval -r gt.tum -e est.tum --align se3 --json > eval.json 2> eval.err || fail "eval: $(cat eval.err)"
  rmse=$(sed -n 's/.*"ape_trans": {"rmse": \([0-9.eE+-]*\).*/\1/p' eval.json)
  processed=$(sed -n 's/.*scans: [0-9]* decoded, \([0-9]*\) processed.*/\1/p' run.txt)
  poses=$(grep -vc '^#' est.tum || true)
  nz=$(column points_noise) dv=$(column diverged)
  noise=$(awk -F, -v c="$nz" 'NR > 1 { s += $c } END { print s + 0 }' health.csv)
  diverged=$(awk -F, -v c="$dv" 'NR > 1 { s += $c } END { print s + 0 }' health.csv)
  echo "robust dust ${density}/m ${duration}s: APE RMSE $rmse m, $processed scans processed, $poses poses, $noise dust points dropped, $diverged divergences"
  [[ "$diverged" == 0 ]] || fail "$diverged scans diverged"
  [[ "$processed" == "$poses" && "$poses" -gt 0 ]] || fail "$processed scans processed but $poses poses"
  [[ "$noise" -gt 0 ]] || fail "range_image_filter dropped no dust"
  awk -v e="$rmse" -v l="$limit" 'BEGIN { exit !(e <= l) }' || fail "APE RMSE $rmse m above $limit m"
else
  fail "unknown mode"
fi
echo "passed"
