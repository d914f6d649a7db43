#!/usr/bin/env bash
# usage: capi_live_e2e.sh SEXTANT LIVE_C WORK_DIR: simulates 6 s (the run_live e2e test's scene and
# settings) and runs the C program on it (live_c.c says what it checks).
set -u
sextant=$1 live_c=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
"$sextant" sim -q --scene office --sensor vlp16 --motion handheld --duration 6 --seed 3 --rate 400 \
  --extrinsic 0,0,0,0,0,0 -o sim.pcap --ground-truth gt.tum >sim.out 2>&1 || { echo "FAIL: sim: $(cat sim.out)"; exit 1; }
"$live_c" "$sextant" sim.pcap "$work"
