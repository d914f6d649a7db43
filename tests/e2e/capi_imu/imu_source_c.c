/* The live IMU source of the C ABI from plain C99: `imu_source_c SPEC` reads a (simulated) Xsens
 * device both ways (poll, then start/stop with a callback on the reader thread), checks the
 * documented rules (BUSY from inside the callback and while started, idempotent stop, destroy
 * while started) and that every sample arrives once, in order. The simulator sends accel x = its
 * frame counter, so consecutive samples differ by exactly 1. Prints "polled=N started=M" and
 * exits 0, or names the failed check and exits 1. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "sextant.h"

#define MAX_SAMPLES 20000

typedef struct samples {
  sextant_imu_sample *items; /* MAX_SAMPLES of them */
  size_t count;
  size_t overflow;
  sextant_imu_source *source; /* for the calls the callback makes on its own source */
  sextant_status stop_from_callback;
  sextant_status counters_from_callback;
} samples;

static int failures = 0;

static void check(int ok, const char *what) {
  if (!ok) {
    fprintf(stderr, "FAILED: %s (last error: %s)\n", what, sextant_last_error_message());
    ++failures;
  }
}

static void on_sample(void *user_data, const sextant_imu_sample *sample) {
  samples *s = (samples *)user_data;
  size_t n = 0;
  if (s->count < MAX_SAMPLES) {
    s->items[s->count++] = *sample;
  } else {
    ++s->overflow;
  }
  if (s->source != NULL && s->stop_from_callback == SEXTANT_OK) {
    s->stop_from_callback = sextant_imu_source_stop(s->source); /* must be refused: BUSY */
    s->counters_from_callback = sextant_imu_source_counters(s->source, NULL, 0, &n);
  }
}

static void sleep_ms(long ms) {
  struct timespec ts;
  ts.tv_sec = ms / 1000;
  ts.tv_nsec = (ms % 1000) * 1000000L;
  nanosleep(&ts, NULL);
}

static uint64_t counter(sextant_imu_source *source, const char *name) {
  sextant_counter list[64];
  size_t count = 0;
  size_t i;
  if (sextant_imu_source_counters(source, list, 64, &count) != SEXTANT_OK) return (uint64_t)-1;
  for (i = 0; i < count; ++i) {
    if (strcmp(list[i].name, name) == 0) return list[i].count;
  }
  return (uint64_t)-1;
}

static void check_errors(void) {
  sextant_imu_source *none = NULL;
  check(sextant_imu_source_open("serial:/nonexistent/ttyIMU?protocol=xsens", NULL, &none) == SEXTANT_NOT_FOUND,
        "a missing device is SEXTANT_NOT_FOUND");
  check(strstr(sextant_last_error_message(), "/nonexistent/ttyIMU") != NULL, "the error names the device");
  check(none == NULL, "no handle on failure");
  check(sextant_imu_source_open("telepathy:/dev/null", NULL, &none) == SEXTANT_INVALID_ARGUMENT,
        "a bad source string is SEXTANT_INVALID_ARGUMENT");
  check(sextant_imu_source_open(NULL, NULL, &none) == SEXTANT_INVALID_ARGUMENT, "NULL spec");
  check(sextant_imu_source_start(NULL, on_sample, NULL) == SEXTANT_INVALID_ARGUMENT, "start(NULL)");
  check(sextant_imu_source_stop(NULL) == SEXTANT_INVALID_ARGUMENT, "stop(NULL)");
  sextant_imu_source_destroy(NULL);
}

/* Every sample once and in order: accel x counts up by one, times strictly increase. */
static void check_sequence(const samples *s) {
  size_t i;
  time_t now = time(NULL);
  for (i = 1; i < s->count; ++i) {
    if (s->items[i].accel[0] != s->items[i - 1].accel[0] + 1.0 || s->items[i].t_ns <= s->items[i - 1].t_ns) {
      fprintf(stderr, "sample %lu: accel x %g after %g, t %lld after %lld\n", (unsigned long)i,
              s->items[i].accel[0], s->items[i - 1].accel[0], (long long)s->items[i].t_ns,
              (long long)s->items[i - 1].t_ns);
      check(0, "samples consecutive and strictly increasing in time");
      return;
    }
  }
  check(s->count > 0 && llabs((long long)(s->items[s->count - 1].t_ns / 1000000000) - (long long)now) < 60,
        "times are on the epoch clock");
  check(s->count > 0 && s->items[0].gyro[0] > 0.2499 && s->items[0].gyro[0] < 0.2501, "gyro x as sent");
}

static size_t poll_some(sextant_imu_source *source, samples *s, size_t wanted) {
  int timeouts = 0;
  while (timeouts < 30 && s->count < wanted) { /* each poll returns with what the next read completed */
    size_t delivered = 0;
    sextant_status status = sextant_imu_source_poll(source, 100, on_sample, s, &delivered);
    if (status == SEXTANT_TIMEOUT) {
      ++timeouts;
      check(delivered == 0, "a timeout delivers nothing");
    } else if (status != SEXTANT_OK) {
      check(0, "poll gives OK or TIMEOUT");
      break;
    }
  }
  return s->count;
}

static size_t run_started(sextant_imu_source *source, samples *s, size_t wanted) {
  int waited;
  size_t before = s->count;
  s->source = source;
  check(sextant_imu_source_start(source, on_sample, s) == SEXTANT_OK, "start");
  check(sextant_imu_source_start(source, on_sample, s) == SEXTANT_BUSY, "start twice is BUSY");
  check(sextant_imu_source_poll(source, 0, on_sample, s, NULL) == SEXTANT_BUSY, "poll while started is BUSY");
  for (waited = 0; waited < 300 && counter(source, "delivered") < before + wanted; ++waited) sleep_ms(10);
  check(counter(source, "running") == 1, "running while started");
  check(sextant_imu_source_stop(source) == SEXTANT_OK, "stop");
  check(sextant_imu_source_stop(source) == SEXTANT_OK, "stop again (idempotent)");
  check(counter(source, "running") == 0, "not running after stop");
  check(s->stop_from_callback == SEXTANT_BUSY, "stop from the callback is BUSY");
  check(s->counters_from_callback == SEXTANT_OK, "counters from the callback");
  return s->count - before;
}

int main(int argc, char **argv) {
  samples s;
  sextant_imu_source *source = NULL;
  const char *description = NULL;
  size_t polled, started;
  if (argc != 2) {
    fprintf(stderr, "usage: imu_source_c SOURCE\n");
    return 2;
  }
  check_errors();
  memset(&s, 0, sizeof s);
  s.items = (sextant_imu_sample *)malloc(MAX_SAMPLES * sizeof *s.items);
  if (s.items == NULL || sextant_imu_source_open(argv[1], NULL, &source) != SEXTANT_OK) {
    fprintf(stderr, "cannot open %s: %s\n", argv[1], sextant_last_error_message());
    return 1;
  }
  check(sextant_imu_source_description(source, &description) == SEXTANT_OK && strstr(description, "xsens") != NULL,
        "description names the protocol");
  polled = poll_some(source, &s, 50);
  check(polled >= 50, "poll delivered 50 samples");
  started = run_started(source, &s, 200);
  check(started >= 200, "the reader thread delivered 200 samples");
  check(s.overflow == 0, "buffer large enough");
  check(counter(source, "delivered") == s.count, "delivered counts every sample the callbacks got");
  check(counter(source, "frames_bad_checksum") == 0, "no damaged frames");
  check_sequence(&s);

  /* Restart, and destroy while started (destroy stops the reader first). */
  s.source = NULL;
  check(sextant_imu_source_start(source, on_sample, &s) == SEXTANT_OK, "start again after stop");
  sleep_ms(50);
  sextant_imu_source_destroy(source);
  printf("polled=%lu started=%lu total=%lu\n", (unsigned long)polled, (unsigned long)started, (unsigned long)s.count);
  free(s.items);
  return failures == 0 ? 0 : 1;
}
