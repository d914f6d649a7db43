/*
 * imu_print: read a live IMU and print its samples.
 *
 *   imu_print SOURCE [COUNT]
 *
 * SOURCE is a source string as for `sextant record --imu`, e.g.
 * 'serial:/dev/ttyUSB0?protocol=xsens&baud=921600' or 'hid:0483:5750'. Prints COUNT samples
 * (default 100) as CSV "t_ns,gx,gy,gz,ax,ay,az" (CLOCK_REALTIME ns, rad/s, m/s^2) on stdout, then
 * the source's non-zero counters on stderr. It reads on its own thread with
 * sextant_imu_source_poll; sextant_imu_source_start would call back from the source's thread.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <sextant.h>

static void print_sample(void *user_data, const sextant_imu_sample *s) {
  long *left = (long *)user_data;
  if (*left <= 0) return; /* the rest of the last batch */
  --*left;
  printf("%lld,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", (long long)s->t_ns, s->gyro[0], s->gyro[1], s->gyro[2],
         s->accel[0], s->accel[1], s->accel[2]);
}

static void print_counters(sextant_imu_source *source) {
  sextant_counter counters[64];
  size_t count = 0, i;
  if (sextant_imu_source_counters(source, counters, 64, &count) != SEXTANT_OK) return;
  for (i = 0; i < count; ++i) {
    if (counters[i].count != 0) fprintf(stderr, "%s %llu\n", counters[i].name, (unsigned long long)counters[i].count);
  }
}

int main(int argc, char **argv) {
  sextant_imu_source *source = NULL;
  const char *description = "";
  long left = argc > 2 ? atol(argv[2]) : 100;
  int timeouts = 0;
  if (argc < 2 || argc > 3 || left <= 0) {
    fprintf(stderr, "usage: imu_print SOURCE [COUNT]\n");
    return 2;
  }
  if (sextant_imu_source_open(argv[1], NULL, &source) != SEXTANT_OK) {
    fprintf(stderr, "imu_print: %s\n", sextant_last_error_message());
    return 1;
  }
  sextant_imu_source_description(source, &description);
  fprintf(stderr, "imu_print: reading %s\n", description);
  printf("t_ns,gx,gy,gz,ax,ay,az\n");
  while (left > 0 && timeouts < 20) { /* give up after 20 silent seconds in a row */
    sextant_status status = sextant_imu_source_poll(source, 1000, print_sample, &left, NULL);
    if (status == SEXTANT_TIMEOUT) {
      ++timeouts;
    } else if (status != SEXTANT_OK) {
      fprintf(stderr, "imu_print: %s\n", sextant_last_error_message());
      break;
    } else {
      timeouts = 0;
    }
  }
  print_counters(source);
  sextant_imu_source_destroy(source);
  if (left > 0) fprintf(stderr, "imu_print: %ld samples short\n", left);
  return left == 0 ? 0 : 1;
}
