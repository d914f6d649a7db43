/* The live odometry of the C ABI from plain C99, end to end on loopback:
 *   capi_live_c equal|silence SEXTANT_CLI SIM_PCAP WORK_DIR
 * MODE equal binds a LiDAR port and an IMU-record port (port 0: any free), starts `sextant replay SIM_PCAP`
 * at 1x into them, polls the handle (scan- and IMU-rate poses through the callback) until the
 * replay has ended, stops, drains, and checks:
 *  - nothing dropped (queue, kernel), every assembled scan and every IMU sample fed to the engine,
 *    one SCAN_POSE per processed scan, IMU-rate poses, latencies measured;
 *  - the live trajectory equals, bit for bit, sextant_run_capture on what the handle recorded;
 *  - against sextant_run_capture on SIM_PCAP itself: the same scans, the same number of poses
 *    (one more or less: receive-time jitter can move static initialization across a scan
 *    boundary) and positions of the same scans within 5 cm (live packet times are kernel receive
 *    times, not the capture's: docs/run.md, "Live").
 * With MODE silence: the IMU stream throughout, the LiDAR stream for 3 s, silent for 1.5 s, then
 * from 4.5 s on: one LIDAR_LOST before one LIDAR_BACK (about the pause apart), counted in the
 * stats, and poses after the return.
 * Prints a summary and exits 0, or names each failed check and exits 1. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include "sextant.h"

#define MAX_POSES 4096

typedef struct poses {
  sextant_pose items[MAX_POSES];
  size_t count;
  size_t overflow;
} poses;

typedef struct live_run {
  poses scan;
  size_t imu_poses;
  size_t sensor_events;
  size_t lidar_lost, lidar_back;
  int64_t first_lost_ns, back_ns; /* receive-clock times of the first loss and of the return */
  size_t poses_after_back;
  size_t bad_outputs;   /* outputs whose fields contradict their kind */
  size_t health_checked; /* scan outputs whose result carried the health fields */
} live_run;

static int failures = 0;

static void check(int ok, const char *what) {
  if (!ok) {
    fprintf(stderr, "FAILED: %s (last error: %s)\n", what, sextant_last_error_message());
    ++failures;
  }
}

static void add_pose(poses *p, const sextant_pose *pose) {
  if (p->count < MAX_POSES) {
    p->items[p->count++] = *pose;
  } else {
    ++p->overflow;
  }
}

static void on_output(void *user_data, const sextant_live_output *o) {
  live_run *run = (live_run *)user_data;
  if (o->kind == SEXTANT_LIVE_SCAN_POSE) {
    if (o->result == NULL || o->result->pose.t_ns != o->pose.t_ns || o->latency_ms <= 0.0) ++run->bad_outputs;
    if (o->result != NULL && o->result->size >= sizeof(sextant_odometry_result) &&
        o->result->divergence_reason != NULL && o->result->voxel_leaf > 0.0) {
      ++run->health_checked;
    }
    add_pose(&run->scan, &o->pose);
  } else if (o->kind == SEXTANT_LIVE_IMU_POSE) {
    if (o->result != NULL) ++run->bad_outputs;
    ++run->imu_poses;
  } else {
    ++run->sensor_events;
    if (o->kind == SEXTANT_LIVE_LIDAR_LOST && run->lidar_lost++ == 0) run->first_lost_ns = o->received_ns;
    if (o->kind == SEXTANT_LIVE_LIDAR_BACK && run->lidar_back++ == 0) run->back_ns = o->received_ns;
  }
  if (o->kind == SEXTANT_LIVE_SCAN_POSE && run->lidar_back > 0 && o->pose.t_ns > run->back_ns) ++run->poses_after_back;
}

static int on_result(void *user_data, const sextant_odometry_result *result, const sextant_point *deskewed,
                     size_t deskewed_count) {
  (void)deskewed;
  (void)deskewed_count;
  add_pose((poses *)user_data, &result->pose);
  return 0;
}

/* The engine settings of every run: a live run has no metadata, so the offline runs must not take
 * the recording's either (explicitly set keys win over metadata). */
static sextant_config *make_config(void) {
  static const char *const kv[][2] = {{"extrinsic_T", "0,0,0"},       {"extrinsic_R", "1,0,0,0,1,0,0,0,1"},
                                      {"acc_cov", "0.001024"},        {"gyr_cov", "2.38e-5"},
                                      {"b_acc_cov", "3.6e-5"},        {"b_gyr_cov", "1.6e-7"}};
  sextant_config *config = NULL;
  size_t i;
  check(sextant_config_create(&config) == SEXTANT_OK, "config create");
  for (i = 0; config != NULL && i < sizeof kv / sizeof kv[0]; ++i) {
    check(sextant_config_set(config, kv[i][0], kv[i][1]) == SEXTANT_OK, kv[i][0]);
  }
  return config;
}

/* `sextant replay SIM` with the LiDAR (2368) and IMU-record (47800) streams sent to the given
 * ports (9 = discard) and optional extra arguments (e.g. "--duration", "3"; NULL = none). */
static pid_t start_replay(const char *cli, const char *sim, unsigned lidar_port, unsigned imu_port, const char *extra,
                          const char *extra_value) {
  char lidar_map[32], imu_map[32];
  pid_t pid;
  snprintf(lidar_map, sizeof lidar_map, "2368:%u", lidar_port);
  snprintf(imu_map, sizeof imu_map, "47800:%u", imu_port);
  pid = fork();
  if (pid == 0) {
    if (freopen("/dev/null", "w", stdout) == NULL || freopen("/dev/null", "w", stderr) == NULL) _exit(126);
    execl(cli, cli, "replay", sim, "--to", "127.0.0.1", "--port-map", lidar_map, "--port-map", imu_map,
          "--port-map", "47801:9", extra, extra_value, (char *)NULL);
    _exit(127);
  }
  check(pid > 0, "fork replay");
  return pid;
}

/* 1 once `pid` has exited (checking it exited 0), else 0. */
static int exited(pid_t pid) {
  int status = 0;
  if (waitpid(pid, &status, WNOHANG) != pid) return 0;
  check(WIFEXITED(status) && WEXITSTATUS(status) == 0, "sextant replay exits 0");
  return 1;
}

static double now_s(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Polls until `done` says the replays are over (it is called after every poll with the seconds
 * since start), then 1 s more for packets in flight and the merge, then stops and drains. */
typedef int (*done_fn)(void *state, double elapsed_s);

static void run_live(sextant_live *live, done_fn done, void *state, live_run *run) {
  int stopped = 0;
  const double start = now_s();
  double done_at = 0.0;
  sextant_status st;
  for (;;) {
    st = sextant_live_poll(live, 50, on_output, run, NULL);
    if (st == SEXTANT_END_OF_STREAM) break;
    check(st == SEXTANT_OK || st == SEXTANT_TIMEOUT, "poll gives ok or timeout while running");
    if (st != SEXTANT_OK && st != SEXTANT_TIMEOUT) break;
    if (done_at == 0.0 && done(state, now_s() - start)) done_at = now_s();
    if (done_at != 0.0 && !stopped && now_s() - done_at > 1.0) {
      check(sextant_live_stop(live) == SEXTANT_OK, "stop");
      stopped = 1;
    }
  }
  check(stopped, "the run ended only after stop");
  check(sextant_live_poll(live, 0, on_output, run, NULL) == SEXTANT_END_OF_STREAM, "end of stream repeats");
}

static int one_replay_done(void *state, double elapsed_s) {
  (void)elapsed_s;
  return exited(*(pid_t *)state);
}

/* The silence case: the IMU stream throughout; the LiDAR for 3 s, silent 1.5 s, then from 4.5 s. */
typedef struct silence {
  const char *cli, *sim;
  unsigned lidar_port, imu_port;
  pid_t imu, lidar;
  int phase; /* 0: first LiDAR part, 1: pause, 2: second part, 3: done */
  double paused_at;
} silence;

static int silence_done(void *state, double elapsed_s) {
  silence *s = (silence *)state;
  if (s->phase == 0 && exited(s->lidar)) {
    s->phase = 1;
    s->paused_at = elapsed_s;
  }
  if (s->phase == 1 && elapsed_s - s->paused_at > 1.5) {
    s->lidar = start_replay(s->cli, s->sim, s->lidar_port, 9, "--start", "4.5");
    s->phase = 2;
  }
  if (s->phase == 2 && exited(s->lidar)) s->phase = 3;
  if (s->phase == 3 && s->imu > 0 && exited(s->imu)) s->imu = 0;
  return s->phase == 3 && s->imu == 0;
}

static void check_stats(sextant_live *live, const live_run *run) {
  sextant_live_stats s;
  sextant_odometry_counters c;
  memset(&s, 0, sizeof s);
  memset(&c, 0, sizeof c);
  s.size = sizeof s;
  c.size = sizeof c;
  check(sextant_live_stats_get(live, &s) == SEXTANT_OK, "stats");
  check(sextant_live_odometry_counters(live, &c) == SEXTANT_OK, "odometry counters");
  printf("live: %llu scans assembled, %llu to the engine, %llu dropped; %llu IMU samples; kernel drops %llu; "
         "%llu scan poses (latency median %.3f ms, p99 %.3f ms), %llu IMU poses (median %.3f ms, p99 %.3f ms)\n",
         (unsigned long long)s.scans, (unsigned long long)s.scans_to_engine, (unsigned long long)s.scans_dropped,
         (unsigned long long)s.imu_samples, (unsigned long long)s.kernel_drops, (unsigned long long)s.scan_poses,
         s.scan_latency_median_ms, s.scan_latency_p99_ms, (unsigned long long)s.imu_poses, s.imu_latency_median_ms,
         s.imu_latency_p99_ms);
  printf("engine: %llu scans processed, %llu before initialization, %llu clock mismatch, %llu out of order\n",
         (unsigned long long)c.scans, (unsigned long long)c.scans_before_init,
         (unsigned long long)c.scans_clock_mismatch, (unsigned long long)c.scans_out_of_order);
  check(s.scans > 20, "scans assembled");
  check(s.scans_dropped == 0 && s.scans_to_engine == s.scans, "every scan fed, none dropped");
  check(s.kernel_drops == 0 && s.truncated == 0, "no kernel drops");
  check(s.imu_samples > 0 && s.imu_to_engine == s.imu_samples, "every IMU sample fed");
  check(s.recorded > s.packets / 2, "the recording holds the packets");
  check(c.scans > 0 && s.scan_poses == c.scans && run->scan.count == c.scans, "one scan pose per processed scan");
  /* Every scan fed was processed or dropped before initialization, except at most the last one:
   * the IMU stream ends with it, so no sample covers its end (offline the same holds). */
  check(c.scans + c.scans_before_init <= s.scans_to_engine && s.scans_to_engine - c.scans - c.scans_before_init <= 1,
        "every scan fed processed or dropped before initialization (but the last)");
  check(run->imu_poses == s.imu_poses && s.imu_poses > 10 * s.scan_poses, "IMU-rate poses");
  check(s.scan_latency_median_ms > 0.0 && s.scan_latency_p99_ms >= s.scan_latency_median_ms, "scan latency");
  check(s.imu_latency_p99_ms >= s.imu_latency_median_ms && s.imu_latency_median_ms > 0.0, "IMU latency");
  check(run->bad_outputs == 0, "outputs consistent with their kind");
  check(run->health_checked == run->scan.count, "scan outputs carry the full result");
  check(run->scan.overflow == 0, "pose array large enough");
}

static void run_offline(const char *path, int time_source, poses *out) {
  sextant_capture_options options;
  sextant_config *config = make_config();
  sextant_capture_options_init(&options);
  options.sensor_model = "VLP-16";
  options.time_source = time_source;
  check(sextant_run_capture(path, &options, config, on_result, out, NULL) == SEXTANT_OK, path);
  sextant_config_destroy(config);
}

static size_t count_scans(const char *path) {
  sextant_capture_options options;
  sextant_capture *capture = NULL;
  sextant_capture_event event;
  size_t scans = 0;
  sextant_capture_options_init(&options);
  options.sensor_model = "VLP-16";
  options.time_source = 1;
  check(sextant_capture_open(path, &options, &capture) == SEXTANT_OK, "open the simulated capture");
  memset(&event, 0, sizeof event);
  event.size = sizeof event;
  while (capture != NULL && sextant_capture_next(capture, &event) == SEXTANT_OK) {
    if (event.kind == SEXTANT_EVENT_SCAN) {
      ++scans;
      sextant_scan_destroy(event.scan);
    }
  }
  sextant_capture_destroy(capture);
  return scans;
}

static void compare(const live_run *run, const char *recording, const char *sim, size_t live_scans) {
  static poses rec, off;
  size_t i, n, offline_scans = count_scans(sim);
  double worst = 0.0;
  run_offline(recording, 0, &rec);
  check(rec.count == run->scan.count, "as many poses offline on the recording as live");
  check(rec.count == run->scan.count && memcmp(rec.items, run->scan.items, rec.count * sizeof rec.items[0]) == 0,
        "live trajectory equals the offline run of the recording bit for bit");
  run_offline(sim, 1, &off);
  check(offline_scans == live_scans, "the same scans live and offline");
  check(off.count + 1 >= run->scan.count && run->scan.count + 1 >= off.count, "poses live vs offline within one");
  n = off.count < run->scan.count ? off.count : run->scan.count;
  for (i = 0; i < n; ++i) { /* aligned at the end */
    const double *a = run->scan.items[run->scan.count - n + i].position, *b = off.items[off.count - n + i].position;
    const double d = sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    if (d > worst) worst = d;
  }
  printf("offline: %zu poses on the recording, %zu on the capture (%zu scans); largest live-offline position "
         "difference %.6f m over %zu poses (bound 0.05)\n", rec.count, off.count, offline_scans, worst, n);
  check(n > 10 && worst < 0.05, "live poses within 5 cm of the offline run");
}

static sextant_live *open_live(const char *record_path, live_run *run, uint16_t *lidar_port, uint16_t *imu_port) {
  const char *udp[1] = {"127.0.0.1:0"}, *imu[1] = {"udp:127.0.0.1:0"};
  sextant_capture_options decode;
  sextant_live_options options;
  sextant_live *live = NULL;
  sextant_config *config;
  sextant_capture_options_init(&decode);
  decode.sensor_model = "VLP-16";
  sextant_live_options_init(&options);
  options.udp = udp;
  options.udp_count = 1;
  options.imu = imu;
  options.imu_count = 1;
  options.decode = &decode;
  options.record_path = record_path;
  options.max_queued_scans = 1000; /* never full: equality must hold however slow the engine is */
  options.imu_rate_poses = 1;
  config = make_config();
  check(sextant_live_create(&options, config, &live) == SEXTANT_OK, "create");
  sextant_config_destroy(config); /* the handle keeps its own copy */
  if (live == NULL) return NULL;
  check(sextant_live_poll(live, 0, on_output, run, NULL) == SEXTANT_BUSY, "poll before start is BUSY");
  check(sextant_live_start(live) == SEXTANT_OK, "start");
  check(sextant_live_start(live) == SEXTANT_BUSY, "a second start is BUSY");
  check(sextant_live_port(live, 0, lidar_port) == SEXTANT_OK && *lidar_port != 0, "LiDAR port bound");
  check(sextant_live_port(live, 1, imu_port) == SEXTANT_OK && *imu_port != 0, "IMU port bound");
  check(sextant_live_port(live, 2, imu_port) == SEXTANT_INVALID_ARGUMENT, "port index out of range");
  check(sextant_live_port(live, 1, imu_port) == SEXTANT_OK, "IMU port again");
  return live;
}

static int equal_case(const char *cli, const char *sim, const char *work) {
  static live_run run;
  char record_path[4096];
  sextant_live_stats stats;
  uint16_t lidar_port = 0, imu_port = 0;
  pid_t replay;
  sextant_live *live;
  snprintf(record_path, sizeof record_path, "%s/rec.pcap", work);
  live = open_live(record_path, &run, &lidar_port, &imu_port);
  if (live == NULL || failures != 0) return 1;
  replay = start_replay(cli, sim, lidar_port, imu_port, NULL, NULL);
  if (replay <= 0) return 1;
  run_live(live, one_replay_done, &replay, &run);
  check_stats(live, &run);
  check(run.lidar_back == 0, "no LiDAR return without a gap");
  memset(&stats, 0, sizeof stats);
  stats.size = sizeof stats;
  check(sextant_live_stats_get(live, &stats) == SEXTANT_OK, "stats");
  sextant_live_destroy(live);
  compare(&run, record_path, sim, (size_t)stats.scans);
  if (failures != 0) return 1;
  printf("capi live equal ok: %zu scan poses, %zu IMU poses\n", run.scan.count, run.imu_poses);
  return 0;
}

static int silence_case(const char *cli, const char *sim) {
  static live_run run;
  silence s;
  sextant_live_stats stats;
  uint16_t lidar_port = 0, imu_port = 0;
  sextant_live *live = open_live(NULL, &run, &lidar_port, &imu_port);
  if (live == NULL || failures != 0) return 1;
  memset(&s, 0, sizeof s);
  s.cli = cli;
  s.sim = sim;
  s.lidar_port = lidar_port;
  s.imu_port = imu_port;
  s.imu = start_replay(cli, sim, 9, imu_port, NULL, NULL);
  s.lidar = start_replay(cli, sim, lidar_port, 9, "--duration", "3");
  run_live(live, silence_done, &s, &run);
  memset(&stats, 0, sizeof stats);
  stats.size = sizeof stats;
  check(sextant_live_stats_get(live, &stats) == SEXTANT_OK, "stats");
  printf("silence: LiDAR lost %zu times (stats %llu), back %zu times after %.3f s; %zu poses after the return\n",
         run.lidar_lost, (unsigned long long)stats.lidar_losses, run.lidar_back,
         1e-9 * (double)(run.back_ns - run.first_lost_ns), run.poses_after_back);
  check(run.lidar_lost >= 1 && stats.lidar_losses == run.lidar_lost, "LiDAR loss reported and counted");
  /* One return, after about the 1.5 s pause (the end of the replays is a second loss). */
  check(run.lidar_back == 1 && run.back_ns > run.first_lost_ns, "one LiDAR return, after the loss");
  check(run.back_ns - run.first_lost_ns > 500000000LL && run.back_ns - run.first_lost_ns < 4000000000LL,
        "the gap lasts about the pause");
  check(run.poses_after_back >= 5, "poses after the return");
  sextant_live_destroy(live);
  if (failures != 0) return 1;
  printf("capi live silence ok\n");
  return 0;
}

int main(int argc, char **argv) {
  if (argc != 5 || (strcmp(argv[1], "equal") != 0 && strcmp(argv[1], "silence") != 0)) {
    fprintf(stderr, "usage: capi_live_c equal|silence SEXTANT_CLI SIM_PCAP WORK_DIR\n");
    return 2;
  }
  return strcmp(argv[1], "equal") == 0 ? equal_case(argv[2], argv[3], argv[4]) : silence_case(argv[2], argv[3]);
}
