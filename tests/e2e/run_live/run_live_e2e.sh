#!/usr/bin/env bash
# `sextant run --live` on loopback, fed by `sextant replay --to` from a simulated recording.
# usage: run_live_e2e.sh CASE SEXTANT WORK_DIR
#  equal:   replay at 1x → live run (with --record) → Ctrl-C. Asserts: nothing dropped; the live
#           trajectory equals, byte for byte, an offline run of what it recorded; the same number
#           of scans as an offline run of the original capture, and poses within a bound of it
#           (live packet times are kernel receive times, not the capture's: see docs/run.md);
#           SIGINT wrote every output.
#  silence: the LiDAR stops for 1.5 s while the IMU goes on: the run reports the loss and the
#           return, stays up, and produces poses after the gap.
#  drops:   a replay far faster than real time into a one-scan queue: every scan accounted for.
#  livox_avia, livox_mid360: a simulated Livox capture (points and the built-in IMU on their two
#           ports) re-emitted into a live run with the Livox model options. With
#           --time-source device the live trajectory is byte-identical to an offline run of the
#           original capture (see the case for why), and to an offline run of its own recording.
#  interface: the same Mid-360 stream taken from the loopback interface with libpcap
#           (--interface lo --filter) instead of sockets; identical to offline as above. Skipped
#           (exit 77) when the process may not capture (needs root or CAP_NET_RAW).
set -u
case_name=$1 sextant=$2 work=$3
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
fail() { echo "FAIL: $*"; for f in live.err; do [[ -f $f ]] && { echo "--- $f"; cat $f; }; done; exit 1; }
# Below 47800/47801, the recording format's record ports (a LiDAR port there is refused).
lidar_port=$(( 42000 + ($$ % 2800) * 2 ))
imu_port=$(( lidar_port + 1 ))
# Engine settings given to every run: a live run has no metadata, so the offline runs must not
# take theirs either (--set overrides the recording's extrinsic and noise).
settings=(--model VLP-16 --set extrinsic_T=0,0,0 --set extrinsic_R=1,0,0,0,1,0,0,0,1
          --set acc_cov=0.001024 --set gyr_cov=2.38e-5 --set b_acc_cov=3.6e-5 --set b_gyr_cov=1.6e-7)

simulate() {  # seconds [sensor]
  "$sextant" sim -q --scene office --sensor "${2:-vlp16}" --motion handheld --duration "$1" --seed 3 --rate 400 \
    --extrinsic 0,0,0,0,0,0 -o sim.pcap --ground-truth gt.tum >sim.out 2>&1 || fail "sim: $(cat sim.out)"
}

start_live() {  # extra args...
  start_live_from --udp 127.0.0.1:$lidar_port --imu udp:127.0.0.1:$imu_port "${settings[@]}" "$@"
}

start_live_from() {  # sources and settings...
  "$sextant" run --live "$@" --trajectory live.tum --health live.csv --map live.ply --png live.png \
    >live.out 2>live.err &
  live=$!
  for _ in $(seq 100); do grep -q "receiving" live.err 2>/dev/null && return; sleep 0.1; done
  fail "live run did not start"
}

stop_live() {
  sleep 1  # the last packets are in flight / in the merge
  kill -INT $live
  wait $live || fail "live run exited $?"
  cat live.err
}

replay() {  # args...: every stream to a port of the live run, or to the discard port
  "$sextant" replay sim.pcap --to 127.0.0.1 --port-map 47801:9 "$@" >>replay.out 2>&1 || fail "replay: $(cat replay.out)"
}

field() { sed -n "s/.*$1 \([0-9][0-9]*\).*/\1/p" live.err | head -1; }

# Livox: the sensor's two destination ports (points, built-in IMU) and its model name.
livox_ports() { case $1 in avia) echo "56001 56002 Avia" ;; mid360) echo "56301 56401 Mid-360" ;; esac; }

# A live run of a Livox capture on device time against offline runs: nothing dropped, the same
# scans, and the trajectory byte-identical to an offline run of the original capture and of the
# live run's own recording. Exact because a Livox packet carries the sensor's own (PTP-synced, in
# the simulator) timestamp, and with --time-source device that, not the kernel receive time, is
# every point's and IMU sample's time: live and offline decode the same times, cut the same 100 ms
# windows and feed the engine the same scans and samples. (With capture times the windows fall at
# another phase of the receive clock: measured 61 live vs 60 offline scans on 6 s of Mid-360.)
check_livox_equal() {  # label
  grep -q " 0 dropped (queue full)" live.err || fail "scans dropped"
  grep -q "kernel drops 0," live.err || fail "kernel drops"
  grep -q "lidar: Livox stream .* time source: device" live.err || fail "not decoded as Livox on device time"
  grep -q "imu: livox" live.err || fail "the Livox IMU was not used"
  [[ -s live.tum && -s live.csv && -s live.ply && -s live.png ]] || fail "SIGINT did not leave every output"
  "$sextant" run -q sim.pcap "${settings[@]}" --time-source device --trajectory off.tum >off.out 2>&1 ||
    fail "offline: $(cat off.out)"
  live_scans=$(sed -n 's/.*scans: \([0-9]*\) assembled.*/\1/p' live.err)
  off_scans=$(sed -n 's/.*scans: \([0-9]*\) decoded.*/\1/p' off.out)
  [[ -n $live_scans && $live_scans -eq $off_scans ]] || fail "scans: live $live_scans, offline $off_scans"
  [[ -s off.tum ]] || fail "offline run produced no pose"
  cmp -s live.tum off.tum || fail "live and offline trajectories differ ($(wc -l <live.tum) vs $(wc -l <off.tum) poses)"
  "$sextant" run -q rec.pcap "${settings[@]}" --trajectory rec.tum >rec.out 2>&1 || fail "offline on recording: $(cat rec.out)"
  cmp -s live.tum rec.tum || fail "live and offline-on-recording trajectories differ"
  echo "$1 ok: $(wc -l <live.tum) poses identical to offline, $live_scans scans"
}

livox_settings() {  # model
  settings=(--model "$1" --set extrinsic_T=0,0,0 --set extrinsic_R=1,0,0,0,1,0,0,0,1
            --set acc_cov=0.001024 --set gyr_cov=2.38e-5 --set b_acc_cov=3.6e-5 --set b_gyr_cov=1.6e-7)
}

case $case_name in
equal)
  simulate 6
  # A queue that never fills: equality must hold however slow the engine is (sanitizer builds);
  # the drop policy itself is checked by case "drops" and the unit tests.
  start_live --record rec.pcap --imu-rate-poses --pose-format csv --max-queued-scans 1000
  replay --port-map 2368:$lidar_port --port-map 47800:$imu_port
  stop_live
  grep -q " 0 dropped (queue full)" live.err || fail "scans dropped"
  grep -q "kernel drops 0," live.err || fail "kernel drops"
  [[ -s live.tum && -s live.csv && -s live.ply && -s live.png ]] || fail "SIGINT did not leave every output"
  poses=$(wc -l <live.tum)
  [[ $(( $(wc -l <live.csv) - 1 )) -eq $poses ]] || fail "health rows $(wc -l <live.csv) for $poses poses"
  [[ $(grep -c '^scan,' live.out) -eq $poses ]] || fail "pose stream has $(grep -c '^scan,' live.out) scan lines, trajectory $poses"
  [[ $(grep -c '^imu,' live.out) -gt $(( poses * 10 )) ]] || fail "too few IMU-rate poses on stdout"
  # What the engine saw live is what an offline run of the recording sees.
  "$sextant" run -q rec.pcap "${settings[@]}" --trajectory rec.tum >rec.out 2>&1 || fail "offline on recording: $(cat rec.out)"
  cmp -s live.tum rec.tum || fail "live and offline-on-recording trajectories differ ($poses vs $(wc -l <rec.tum) poses)"
  # Against the original capture: same scans, poses within a bound.
  "$sextant" run -q sim.pcap "${settings[@]}" --time-source capture --trajectory off.tum >off.out 2>&1 || fail "offline: $(cat off.out)"
  live_scans=$(sed -n 's/.*scans: \([0-9]*\) assembled.*/\1/p' live.err)
  off_scans=$(sed -n 's/.*scans: \([0-9]*\) decoded.*/\1/p' off.out)
  [[ -n $live_scans && $live_scans -eq $off_scans ]] || fail "scans: live $live_scans, offline $off_scans"
  # Receive-time jitter can move the static initialization across one scan boundary: allow one
  # pose more or less at the start, and compare the poses of the same scans (aligned at the end).
  off_poses=$(wc -l <off.tum)
  (( poses - off_poses <= 1 && off_poses - poses <= 1 )) || fail "poses: live $poses, offline $off_poses"
  n=$(( poses < off_poses ? poses : off_poses ))
  paste -d' ' <(tail -n $n live.tum) <(tail -n $n off.tum) | awk -v bound=0.05 '
    { d = sqrt(($2-$10)^2 + ($3-$11)^2 + ($4-$12)^2); if (d > max) max = d }
    END { printf "largest live-offline position difference %.6f m over %d poses (bound %g)\n", max, NR, bound;
          exit !(max < bound) }' || fail "live poses too far from offline"
  echo "equal ok: $poses poses, $live_scans scans"
  ;;
silence)
  simulate 7
  start_live --pose-format jsonl
  replay --port-map 2368:9 --port-map 47800:$imu_port &
  imu_replay=$!
  replay --port-map 2368:$lidar_port --port-map 47800:9 --duration 3
  sleep 1.5
  replay --port-map 2368:$lidar_port --port-map 47800:9 --start 4.5
  wait $imu_replay || fail "IMU replay"
  stop_live
  grep -q "LiDAR lost" live.err || fail "LiDAR loss not reported"
  grep -q "LiDAR back" live.err || fail "LiDAR return not reported"
  # One return, after a gap of about the 1.5 s pause (the end of the replay is a second loss).
  [[ $(grep -c "LiDAR back after" live.err) -eq 1 ]] || fail "expected one LiDAR return"
  gap=$(sed -n 's/.*LiDAR back after \([0-9.]*\) s.*/\1/p' live.err)
  awk -v g="$gap" 'BEGIN { exit !(g > 1.0 && g < 4.0) }' || fail "LiDAR gap $gap s"
  [[ $(field "lidar lost") -ge 1 ]] || fail "lidar lost count $(field 'lidar lost')"
  # Poses after the gap: more than 1 s of scans after the return (the last 2.5 s of 7 s).
  first=$(head -1 live.tum | cut -d' ' -f1) last=$(tail -1 live.tum | cut -d' ' -f1)
  awk -v a="$first" -v b="$last" 'BEGIN { exit !(b - a > 5.0) }' || fail "no poses long after the gap ($first..$last)"
  [[ $(grep -c '^{"kind":"scan","t":[0-9.]*,"x":[-0-9.]*,"y":[-0-9.]*,"z":[-0-9.]*,"qx":[-0-9.]*,"qy":[-0-9.]*,"qz":[-0-9.]*,"qw":[-0-9.]*}$' live.out) -eq $(wc -l <live.tum) ]] ||
    fail "JSON pose lines do not match the trajectory"
  echo "silence ok: $(wc -l <live.tum) poses"
  ;;
drops)
  # 4 s replayed in a fraction of a second into a one-scan queue: every scan is accounted for
  # (delivered or counted as dropped) and no IMU sample is lost on the way. The receive times are
  # compressed, so the static initializer sees motion and the run may end without a pose (exit
  # 1); whether scans are dropped depends on the machine's speed (the unit tests check the drop
  # rule itself).
  simulate 4
  start_live --max-queued-scans 1 --pose-format jsonl
  replay --port-map 2368:$lidar_port --port-map 47800:$imu_port --rate max
  sleep 1
  kill -INT $live
  wait $live
  rc=$?
  cat live.err
  [[ $rc -le 1 ]] || fail "live run exited $rc"
  read -r assembled to_engine dropped < <(sed -n 's/.*scans: \([0-9]*\) assembled, \([0-9]*\) to the engine, \([0-9]*\) dropped.*/\1 \2 \3/p' live.err)
  [[ -n $assembled && $assembled -gt 0 ]] || fail "no scans"
  [[ $(( to_engine + dropped )) -eq $assembled ]] || fail "scans: $assembled assembled != $to_engine + $dropped dropped"
  read -r imu_decoded imu_to_engine < <(sed -n 's/.*imu samples: \([0-9]*\) decoded, \([0-9]*\) to the engine.*/\1 \2/p' live.err)
  [[ -n $imu_decoded && $imu_decoded -eq $imu_to_engine ]] || fail "IMU samples lost in the queue"
  kernel=$(sed -n 's/.*kernel drops \([0-9]*\),.*/\1/p' live.err)
  [[ $kernel -gt 0 || $imu_decoded -eq 1600 ]] || fail "$imu_decoded IMU samples of 1600 without kernel drops"
  echo "drops ok: $assembled scans, $dropped dropped, kernel drops $kernel"
  ;;
livox_avia | livox_mid360)
  sensor=${case_name#livox_}
  read -r points_port livox_imu_port model < <(livox_ports "$sensor")
  livox_settings "$model"
  simulate 5 "$sensor"
  start_live_from --udp 127.0.0.1:$lidar_port --udp 127.0.0.1:$imu_port "${settings[@]}" --time-source device \
    --record rec.pcap --max-queued-scans 1000
  replay --port-map $points_port:$lidar_port --port-map $livox_imu_port:$imu_port
  stop_live
  check_livox_equal "$case_name"
  ;;
interface)
  # May this process capture? A short libpcap capture on lo says; only a permission error skips.
  if ! "$sextant" record -o probe.pcap --interface lo --filter "udp port 9" --duration 0.2 >probe.out 2>&1; then
    if grep -qiE "permission|not permitted|EPERM|CAP_NET_RAW" probe.out; then
      echo "SKIP: no permission to capture on lo (needs root or CAP_NET_RAW): $(cat probe.out)"
      exit 77
    fi
    fail "capture probe on lo: $(cat probe.out)"
  fi
  read -r points_port livox_imu_port model < <(livox_ports mid360)
  livox_settings "$model"
  simulate 5 mid360
  # Nothing listens on the two ports: the datagrams are taken off the interface, not a socket.
  start_live_from --interface lo --filter "udp and (dst port $lidar_port or dst port $imu_port)" "${settings[@]}" \
    --time-source device --record rec.pcap --max-queued-scans 1000
  replay --port-map $points_port:$lidar_port --port-map $livox_imu_port:$imu_port
  stop_live
  grep -q "interface non-UDP 0," live.err || fail "non-UDP frames passed the filter"
  check_livox_equal interface
  ;;
*) fail "unknown case $case_name" ;;
esac
