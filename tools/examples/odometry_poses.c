/*
 * odometry_poses: run the LiDAR-inertial odometry over a capture and print the poses.
 *
 *   odometry_poses CAPTURE.pcap[.zst] [KEY=VALUE ...]
 *
 * The capture is a recording (or any pcap) with LiDAR packets (Velodyne or Livox) and IMU samples
 * (recorder IMU records or Livox IMU packets). KEY=VALUE pairs set engine options (the keys of
 * sextant_config_set, e.g. filter_size_surf=0.3); the recording's metadata (extrinsic, IMU noise)
 * fills in the rest. Output: one TUM line per processed scan, "time_s x y z qx qy qz qw", on
 * stdout; a summary with everything discarded on stderr. (sextant_run_capture does this whole
 * loop with a callback; this program spells it out.)
 */
#include <stdio.h>
#include <string.h>

#include <sextant.h>

static int fail(const char *what) {
  fprintf(stderr, "odometry_poses: %s: %s\n", what, sextant_last_error_message());
  return 1;
}

/* Applies the capture's metadata settings, then the KEY=VALUE arguments (which win). */
static int configure(sextant_config *config, sextant_capture *capture, int argc, char **argv) {
  sextant_capture_info info;
  size_t i;
  int a;
  info.size = sizeof info;
  if (sextant_capture_get_info(capture, &info) != SEXTANT_OK) return 0;
  for (i = 0; i < info.setting_count; ++i) {
    const char *key = NULL, *value = NULL;
    if (sextant_capture_setting(capture, i, &key, &value) != SEXTANT_OK) return 0;
    if (sextant_config_set(config, key, value) != SEXTANT_OK) return 0;
  }
  for (a = 2; a < argc; ++a) {
    char key[128];
    const char *eq = strchr(argv[a], '=');
    size_t n = eq != NULL ? (size_t)(eq - argv[a]) : sizeof key;
    if (n >= sizeof key) {
      fprintf(stderr, "odometry_poses: '%s' is not KEY=VALUE\n", argv[a]);
      return 0;
    }
    memcpy(key, argv[a], n);
    key[n] = '\0';
    if (sextant_config_set(config, key, eq + 1) != SEXTANT_OK) return 0;
  }
  return 1;
}

/* Prints every result the engine has ready; returns how many. */
static unsigned long print_results(sextant_odometry *odometry) {
  sextant_odometry_result r;
  unsigned long n = 0;
  int has = 0;
  r.size = sizeof r;
  while (sextant_odometry_pop_result(odometry, &r, &has) == SEXTANT_OK && has) {
    printf("%.9f %.6f %.6f %.6f %.9f %.9f %.9f %.9f\n", (double)r.pose.t_ns * 1e-9, r.pose.position[0],
           r.pose.position[1], r.pose.position[2], r.pose.rotation_wxyz[1], r.pose.rotation_wxyz[2],
           r.pose.rotation_wxyz[3], r.pose.rotation_wxyz[0]);
    ++n;
  }
  return n;
}

/* Feeds every event of the capture to the engine; returns the last status of the capture. */
static sextant_status run(sextant_capture *capture, sextant_odometry *odometry, unsigned long *poses) {
  sextant_capture_event event;
  sextant_status s;
  event.size = sizeof event;
  while ((s = sextant_capture_next(capture, &event)) == SEXTANT_OK) {
    sextant_status pushed = event.kind == SEXTANT_EVENT_SCAN ? sextant_odometry_push_scan(odometry, event.scan)
                                                             : sextant_odometry_push_imu(odometry, &event.imu);
    if (pushed != SEXTANT_OK) fprintf(stderr, "odometry_poses: skipped: %s\n", sextant_last_error_message());
    sextant_scan_destroy(event.scan); /* the event's scan is ours (NULL for IMU events) */
    *poses += print_results(odometry);
  }
  return s;
}

static void summary(const sextant_capture *capture, const sextant_odometry *odometry, unsigned long poses) {
  sextant_odometry_counters c;
  sextant_counter discards[64];
  size_t n = 0, i;
  c.size = sizeof c;
  sextant_odometry_get_counters(odometry, &c);
  fprintf(stderr, "odometry_poses: %lu poses; scans: %llu processed, %llu before initialization; IMU: %llu accepted\n",
          poses, (unsigned long long)c.scans, (unsigned long long)c.scans_before_init,
          (unsigned long long)c.imu_samples);
  if (sextant_odometry_map_points(odometry, NULL, 0, &n) == SEXTANT_OK) { /* a size query: no copy */
    fprintf(stderr, "odometry_poses: map: %lu points\n", (unsigned long)n);
  }
  if (sextant_capture_counters(capture, 1, discards, 64, &n) != SEXTANT_OK) return;
  for (i = 0; i < n; ++i) {
    fprintf(stderr, "odometry_poses: discarded %s: %llu\n", discards[i].name, (unsigned long long)discards[i].count);
  }
}

int main(int argc, char **argv) {
  sextant_capture *capture = NULL;
  sextant_config *config = NULL;
  sextant_odometry *odometry = NULL;
  unsigned long poses = 0;
  sextant_status s;
  if (argc < 2) {
    fprintf(stderr, "usage: odometry_poses CAPTURE.pcap[.zst] [KEY=VALUE ...]\n");
    return 2;
  }
  if (sextant_capture_open(argv[1], NULL, &capture) != SEXTANT_OK) return fail("open");
  if (sextant_config_create(&config) != SEXTANT_OK || !configure(config, capture, argc, argv) ||
      sextant_odometry_create(config, &odometry) != SEXTANT_OK) {
    fail("setup");
    sextant_config_destroy(config);
    sextant_capture_destroy(capture);
    return 1;
  }
  s = run(capture, odometry, &poses);
  if (s != SEXTANT_END_OF_STREAM) fail("read"); /* damage: everything before it was used */
  summary(capture, odometry, poses);
  sextant_odometry_destroy(odometry);
  sextant_config_destroy(config);
  sextant_capture_destroy(capture);
  return s == SEXTANT_END_OF_STREAM && poses > 0 ? 0 : 1;
}
