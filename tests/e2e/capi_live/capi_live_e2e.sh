#!/usr/bin/env bash
# usage: capi_live_e2e.sh equal|silence SEXTANT LIVE_C WORK_DIR: simulates the run_live e2e test's
# scene (6 s; 7 s for silence) and runs the C program on it (live_c.c says what it checks).
set -u
mode=$1 sextant=$2 live_c=$3 work=$4
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
duration=6
[[ $mode == silence ]] && duration=7
"$sextant" sim -q --scene office --sensor vlp16 --motion handheld --duration $duration --seed 3 --rate 400 \
  --extrinsic 0,0,0,0,0,0 -o sim.pcap --ground-truth gt.tum >sim.out 2>&1 || { echo "FAIL: sim: $(cat sim.out)"; exit 1; }
"$live_c" "$mode" "$sextant" sim.pcap "$work"
