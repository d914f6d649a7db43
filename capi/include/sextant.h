/*
 * sextant.h: the stable C ABI of the Sextant LiDAR-inertial odometry SDK.
 *
 * Conventions (docs/c-api.md has the full guide):
 *  - Every fallible call returns a sextant_status; outputs go through pointer arguments.
 *  - On failure, sextant_last_error_message() gives this thread's description of the last error.
 *  - Objects are opaque handles with create/destroy pairs; destroy(NULL) is a no-op.
 *  - Structs that may grow start with a `size` field the caller sets to sizeof(the struct)
 *    (the *_init() functions do that and fill in the defaults).
 *  - Memory: the caller owns what it passes in; pointers the library hands out point into a
 *    handle and stay valid for as long as each function's comment says (never past destroy).
 *  - Threads: a handle is used by one thread at a time (calls on distinct handles may run
 *    concurrently). Callbacks run on the calling thread, inside the call that triggers them, and
 *    must not call functions on the same handle; the one exception is sextant_imu_source_start,
 *    whose callback runs on the source's own reader thread (see there).
 *  - No C++ exception ever crosses this boundary.
 *  - Compiles as C99 and as C++; only sextant_* symbols are exported.
 */
#ifndef SEXTANT_H
#define SEXTANT_H

#include <stddef.h>
#include <stdint.h>

#include "sextant_version.h"

#if defined(_WIN32)
#define SEXTANT_API __declspec(dllimport)
#elif defined(__GNUC__)
#define SEXTANT_API __attribute__((visibility("default")))
#else
#define SEXTANT_API
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ============================== status, version, errors ============================== */

/** Status codes. The numbers are fixed forever once released; new codes are only appended. */
typedef enum sextant_status {
  SEXTANT_OK = 0,                /**< success */
  SEXTANT_INVALID_ARGUMENT = 1,  /**< a parameter or setting is out of its domain */
  SEXTANT_NOT_FOUND = 2,         /**< a file, device, key or stream does not exist */
  SEXTANT_IO_ERROR = 3,          /**< the operating system reported an I/O failure */
  SEXTANT_CORRUPT_DATA = 4,      /**< input bytes violate their format */
  SEXTANT_UNSUPPORTED = 5,       /**< valid input this build cannot handle */
  SEXTANT_PERMISSION_DENIED = 6, /**< the OS refused access */
  SEXTANT_BUSY = 7,              /**< the resource is held by someone else */
  SEXTANT_TIMEOUT = 8,           /**< nothing arrived in time */
  SEXTANT_END_OF_STREAM = 9,     /**< a source has no more data */
  SEXTANT_OUT_OF_MEMORY = 10,    /**< an allocation failed or a configured bound was reached */
  SEXTANT_INTERNAL = 11          /**< a bug in Sextant: please report it */
} sextant_status;

/** The runtime library's version as SEXTANT_VERSION_NUMBER computes it (MAJOR*10000+MINOR*100+PATCH).
 *  Compare with the compile-time SEXTANT_VERSION_NUMBER to detect a mismatched shared library.
 *  Thread-safe. */
SEXTANT_API unsigned sextant_version_number(void);

/** The runtime library's version as "MAJOR.MINOR.PATCH". Static storage; never NULL. Thread-safe. */
SEXTANT_API const char *sextant_version(void);

/** A short English name for a status ("ok", "corrupt data", ...). Static storage; never NULL,
 *  "unknown status" for values outside the enum. Thread-safe. */
SEXTANT_API const char *sextant_status_string(sextant_status status);

/** The message of the last failed call made by this thread ("" if none yet, or after a call
 *  that succeeded). The pointer stays valid until this thread's next call into the library.
 *  Thread-safe (per-thread storage). */
SEXTANT_API const char *sextant_last_error_message(void);

/* ============================== plain values ============================== */
/* The structs below (and every struct filled by a call) are plain values: copy them freely;
 * reading one from several threads is safe, writing needs exclusive access. */

/** One LiDAR return in the sensor frame (x forward, y left, z up; metres). 24 bytes, the same
 *  layout as the C++ sextant::Point. */
typedef struct sextant_point {
  float x;                 /**< metres */
  float y;                 /**< metres */
  float z;                 /**< metres */
  float intensity;         /**< reflectivity as the sensor reports it */
  uint32_t time_offset_ns; /**< firing time after the owning scan's (or packet's) base time */
  uint16_t ring;           /**< laser / line index */
  uint8_t return_index;    /**< 0 = first or only return */
  uint8_t flags;           /**< SEXTANT_POINT_* bits */
} sextant_point;

#define SEXTANT_POINT_STRONGEST 1u /**< the strongest return of its firing */
#define SEXTANT_POINT_LAST 2u      /**< the last return of its firing */
#define SEXTANT_POINT_NOISE 4u     /**< tagged as noise */

/** An IMU sample in the IMU frame, SI units, on the capture clock. */
typedef struct sextant_imu_sample {
  int64_t t_ns;     /**< sample time, nanoseconds */
  double gyro[3];   /**< angular rate, rad/s */
  double accel[3];  /**< specific force, m/s² (reads +9.81 up at rest) */
} sextant_imu_sample;

/** A rigid transform world <- body at a time. */
typedef struct sextant_pose {
  int64_t t_ns;              /**< the time the pose holds for */
  double rotation_wxyz[4];   /**< unit quaternion, body to world (Hamilton) */
  double position[3];        /**< body origin in the world frame, metres */
} sextant_pose;

/** A UDP endpoint: IPv4 in address[0..3] (network order, rest zero) or IPv6 in all 16. */
typedef struct sextant_endpoint {
  uint8_t address[16]; /**< the address bytes */
  uint16_t port;       /**< UDP port, host order */
  uint8_t is_ipv6;     /**< 1 when address holds IPv6 */
  uint8_t reserved;    /**< set to 0 */
} sextant_endpoint;

/* ============================== logging ============================== */

/** Log severity, lowest first. */
typedef enum sextant_log_level {
  SEXTANT_LOG_TRACE = 0,
  SEXTANT_LOG_DEBUG = 1,
  SEXTANT_LOG_INFO = 2,
  SEXTANT_LOG_WARN = 3,
  SEXTANT_LOG_ERROR = 4,
  SEXTANT_LOG_OFF = 5
} sextant_log_level;

/** Receives one log message (NUL-terminated, no trailing newline, valid only during the call).
 *  Runs on the thread that called into the object that logs, inside that call; it must not call
 *  functions on that object (other handles are fine). */
typedef void (*sextant_log_callback)(void *user_data, sextant_log_level level, const char *message);

/* ============================== configuration ============================== */

/** Engine settings by key, the same keys as the C++ SetOdometryOption, YAML files and the
 *  command line (FAST-LIO names: blind, filter_size_surf, acc_cov, extrinsic_T, ...), plus the
 *  log callback that objects created from it use. Thread-safety: one thread at a time. */
typedef struct sextant_config sextant_config;

/** A config holding every default. *config receives the handle (NULL on failure). */
SEXTANT_API sextant_status sextant_config_create(sextant_config **config);

/** Frees a config. NULL is a no-op. Objects created from it keep their own copy. */
SEXTANT_API void sextant_config_destroy(sextant_config *config);

/** Sets `key` to `value` (text: "0.5", "true", "x,y,z" for extrinsic_T, 9 numbers for
 *  extrinsic_R). SEXTANT_NOT_FOUND for an unknown key, SEXTANT_INVALID_ARGUMENT for a value it
 *  cannot parse; the config is unchanged then. */
SEXTANT_API sextant_status sextant_config_set(sextant_config *config, const char *key, const char *value);

/** The current value of `key` as text that sextant_config_set accepts (round trip exact).
 *  Writes at most `capacity` bytes including the terminating NUL into `buffer` (which may be
 *  NULL when capacity is 0); *length (if not NULL) receives the full length without the NUL.
 *  A buffer too small gives SEXTANT_INVALID_ARGUMENT and leaves `buffer` untouched: call with
 *  capacity 0 first to learn the size. */
SEXTANT_API sextant_status sextant_config_get(const sextant_config *config, const char *key, char *buffer,
                                              size_t capacity, size_t *length);

/** The number of keys (in a stable order). */
SEXTANT_API sextant_status sextant_config_key_count(const sextant_config *config, size_t *count);

/** The name of key `index` (< key count). *key points into the config, valid until it is
 *  destroyed. SEXTANT_INVALID_ARGUMENT when index is out of range. */
SEXTANT_API sextant_status sextant_config_key(const sextant_config *config, size_t index, const char **key);

/** Routes the log messages of objects created from this config to `callback` (NULL: silence)
 *  at `min_level` and above. Default: no callback, nothing logged. */
SEXTANT_API sextant_status sextant_config_set_log_callback(sextant_config *config, sextant_log_level min_level,
                                                           sextant_log_callback callback, void *user_data);

/* ============================== scans ============================== */

/** A LiDAR sweep: points with their common time base. Owned by whoever received it (destroy
 *  it). Thread-safety: read-only once created; concurrent reads are safe. */
typedef struct sextant_scan sextant_scan;

/** Facts of a scan. */
typedef struct sextant_scan_info {
  size_t size;          /**< sizeof(sextant_scan_info), set by the caller */
  int64_t start_ns;     /**< time of the earliest firing; point offsets count from here */
  int64_t end_ns;       /**< time of the latest firing */
  uint32_t sequence;    /**< scans of one stream count up from 0 */
  size_t point_count;   /**< number of points */
} sextant_scan_info;

/** A scan from the caller's points (copied). end_ns must be >= start_ns. */
SEXTANT_API sextant_status sextant_scan_create(int64_t start_ns, int64_t end_ns, uint32_t sequence,
                                               const sextant_point *points, size_t count, sextant_scan **scan);

/** Frees a scan. NULL is a no-op. */
SEXTANT_API void sextant_scan_destroy(sextant_scan *scan);

/** Fills *info (info->size must be set). */
SEXTANT_API sextant_status sextant_scan_get_info(const sextant_scan *scan, sextant_scan_info *info);

/** *points receives the scan's points (owned by the scan, valid until it is destroyed), *count
 *  their number. An empty scan gives *points NULL and *count 0. */
SEXTANT_API sextant_status sextant_scan_points(const sextant_scan *scan, const sextant_point **points,
                                               size_t *count);

/* ============================== raw packet decoders ============================== */

/** Counts of a decoder: nothing it discards goes uncounted. */
typedef struct sextant_decoder_stats {
  size_t size;                /**< sizeof(sextant_decoder_stats), set by the caller */
  uint64_t packets;           /**< payloads fed */
  uint64_t packets_rejected;  /**< payloads refused as a whole (too short, bad header, ...) */
  uint64_t points;            /**< points decoded */
  uint64_t points_discarded;  /**< returns dropped (no return, range, decimation, late, ...) */
  uint64_t imu_samples;       /**< IMU samples decoded (Livox) */
  uint64_t scans;             /**< scans completed */
} sextant_decoder_stats;

/** Velodyne decoder settings. */
typedef struct sextant_velodyne_options {
  size_t size;                   /**< sizeof(sextant_velodyne_options), set by _init */
  const char *model;             /**< "VLP-16", "vlp32c", ...; NULL or "" = detect (default NULL) */
  const char *calibration_path;  /**< VeloView XML or YAML file; NULL = built-in (default NULL) */
  double min_range_m;            /**< drop returns nearer than this (default 0: keep all) */
  double max_range_m;            /**< drop returns farther than this (default 0: no limit) */
  uint32_t decimation;           /**< keep every N-th return (default 1) */
  int use_capture_time;          /**< 1: capture time is the first firing's; 0: device clock (default 0) */
  double cut_azimuth_deg;        /**< scans start where the azimuth crosses this (default 0) */
  int64_t scan_period_ns;        /**< > 0: cut scans on this time grid instead (default 0) */
} sextant_velodyne_options;

/** Fills *options with the defaults and sets options->size. */
SEXTANT_API void sextant_velodyne_options_init(sextant_velodyne_options *options);

/** Decodes Velodyne data packets (UDP 2368, 1206 bytes) and assembles scans.
 *  Thread-safety: one thread at a time; one decoder per sensor stream. */
typedef struct sextant_velodyne_decoder sextant_velodyne_decoder;

/** A decoder (options NULL = defaults). Errors: unknown model name, unreadable calibration. */
SEXTANT_API sextant_status sextant_velodyne_decoder_create(const sextant_velodyne_options *options,
                                                           sextant_velodyne_decoder **decoder);
/** Frees a decoder (and the scans it still queues). NULL is a no-op. */
SEXTANT_API void sextant_velodyne_decoder_destroy(sextant_velodyne_decoder *decoder);

/** Decodes one UDP payload captured at `capture_time_ns`. Malformed payloads are counted (stats)
 *  and give SEXTANT_CORRUPT_DATA naming the packet; the decoder goes on with the next one.
 *  Completed scans queue up for sextant_velodyne_decoder_next_scan. With auto-detection the first
 *  packet may be held until the second settles the model. */
SEXTANT_API sextant_status sextant_velodyne_decoder_feed(sextant_velodyne_decoder *decoder, const uint8_t *payload,
                                                         size_t size, int64_t capture_time_ns);

/** The points of the last fed packet: *points (owned by the decoder, valid until its next feed,
 *  flush or destroy), *count, *base_ns (the time point offsets count from). */
SEXTANT_API sextant_status sextant_velodyne_decoder_packet_points(const sextant_velodyne_decoder *decoder,
                                                                  const sextant_point **points, size_t *count,
                                                                  int64_t *base_ns);

/** Ends the stream: decodes a held packet and completes the partial scan. */
SEXTANT_API sextant_status sextant_velodyne_decoder_flush(sextant_velodyne_decoder *decoder);

/** Takes the oldest completed scan: *scan receives it (the caller destroys it) or NULL when none
 *  is queued (still SEXTANT_OK). */
SEXTANT_API sextant_status sextant_velodyne_decoder_next_scan(sextant_velodyne_decoder *decoder, sextant_scan **scan);

/** Counts so far (stats->size must be set). */
SEXTANT_API sextant_status sextant_velodyne_decoder_stats(const sextant_velodyne_decoder *decoder,
                                                          sextant_decoder_stats *stats);

/** Decodes Livox SDK1/SDK2 point and IMU packets and cuts scans (time windows by default).
 *  Thread-safety: one thread at a time; one decoder per device. */
typedef struct sextant_livox_decoder sextant_livox_decoder;

/** A decoder for `model` ("mid40", "mid70", "horizon", "tele15", "avia", "mid360", "hap"). */
SEXTANT_API sextant_status sextant_livox_decoder_create(const char *model, sextant_livox_decoder **decoder);
/** Frees a decoder (and the scans it still queues). NULL is a no-op. */
SEXTANT_API void sextant_livox_decoder_destroy(sextant_livox_decoder *decoder);

/** Sets a decoder or scan option by key (docs/livox.md: "drop_noise", "check_crc32",
 *  "scan_window_ns", "scan_mode", ...). Only before the first feed: SEXTANT_BUSY after. */
SEXTANT_API sextant_status sextant_livox_decoder_set_option(sextant_livox_decoder *decoder, const char *key,
                                                            const char *value);

/** Decodes one UDP payload captured at `capture_time_ns`. A bad packet gives
 *  SEXTANT_CORRUPT_DATA naming the field (and is counted); the decoder goes on with the next. */
SEXTANT_API sextant_status sextant_livox_decoder_feed(sextant_livox_decoder *decoder, const uint8_t *payload,
                                                      size_t size, int64_t capture_time_ns);

/** The points of the last fed packet, as sextant_velodyne_decoder_packet_points. */
SEXTANT_API sextant_status sextant_livox_decoder_packet_points(const sextant_livox_decoder *decoder,
                                                               const sextant_point **points, size_t *count,
                                                               int64_t *base_ns);

/** The IMU sample of the last fed packet: *has_sample = 1 and *sample filled when it was an IMU
 *  packet (acceleration converted from g to m/s²), else *has_sample = 0. */
SEXTANT_API sextant_status sextant_livox_decoder_packet_imu(const sextant_livox_decoder *decoder,
                                                            sextant_imu_sample *sample, int *has_sample);

/** Ends the stream: completes the partial scan. */
SEXTANT_API sextant_status sextant_livox_decoder_flush(sextant_livox_decoder *decoder);

/** Takes the oldest completed scan (NULL when none), as sextant_velodyne_decoder_next_scan. */
SEXTANT_API sextant_status sextant_livox_decoder_next_scan(sextant_livox_decoder *decoder, sextant_scan **scan);

/** Counts so far (stats->size must be set). */
SEXTANT_API sextant_status sextant_livox_decoder_stats(const sextant_livox_decoder *decoder,
                                                       sextant_decoder_stats *stats);

/* ============================== reading capture files ============================== */

/** Reads the UDP datagrams of a pcap/pcapng file, plain or zstd-compressed, in file order.
 *  Thread-safety: one thread at a time. */
typedef struct sextant_pcap_reader sextant_pcap_reader;

/** One datagram. The payload belongs to the reader. */
typedef struct sextant_packet {
  size_t size;                  /**< sizeof(sextant_packet), set by the caller */
  int64_t time_ns;              /**< capture time */
  sextant_endpoint source;      /**< sender */
  sextant_endpoint destination; /**< receiver */
  const uint8_t *payload;       /**< UDP payload, valid until the reader's next call or destroy */
  size_t payload_size;          /**< bytes of payload */
  uint64_t index;               /**< 0-based record index in the file */
  uint64_t file_offset;         /**< byte offset of the record in the (decompressed) stream */
} sextant_packet;

/** Opens `path`. Errors name the file (SEXTANT_NOT_FOUND, SEXTANT_CORRUPT_DATA, ...). */
SEXTANT_API sextant_status sextant_pcap_reader_open(const char *path, sextant_pcap_reader **reader);
/** Closes the file. NULL is a no-op. */
SEXTANT_API void sextant_pcap_reader_destroy(sextant_pcap_reader *reader);

/** The next datagram into *packet (packet->size must be set). SEXTANT_END_OF_STREAM after the
 *  last; SEXTANT_CORRUPT_DATA naming record and offset for a damaged file (and from then on). */
SEXTANT_API sextant_status sextant_pcap_reader_next(sextant_pcap_reader *reader, sextant_packet *packet);

/** UDP destination port of the IMU-sample datagrams in a Sextant recording. */
#define SEXTANT_RECORDING_IMU_PORT 47800
/** UDP destination port of the metadata datagrams in a Sextant recording. */
#define SEXTANT_RECORDING_METADATA_PORT 47801

/** Decodes the payload of a recording's IMU datagram (destination port SEXTANT_RECORDING_IMU_PORT)
 *  into *sample (time: the host time it was recorded at, the recording's clock) and, if not NULL,
 *  *stream_id. SEXTANT_CORRUPT_DATA naming the field for a damaged record, SEXTANT_UNSUPPORTED for
 *  a newer layout version. Thread-safe (no state). */
SEXTANT_API sextant_status sextant_recording_decode_imu(const uint8_t *payload, size_t size,
                                                        sextant_imu_sample *sample, uint32_t *stream_id);

/* ============================== captures ============================== */

/** A capture (pcap or recording, plain or zstd) opened as the engine's inputs: complete scans and
 *  IMU samples pulled one event at a time in file order, with the recording's metadata
 *  (docs/run.md). Thread-safety: one thread at a time. */
typedef struct sextant_capture sextant_capture;

/** Capture settings. */
typedef struct sextant_capture_options {
  size_t size;                  /**< sizeof(sextant_capture_options), set by _init */
  const char *sensor_model;     /**< NULL/"" = the metadata's, else detected; "VLP-16", "mid360", ... */
  const char *calibration_path; /**< Velodyne calibration; NULL/"" = the metadata's, else built-in */
  const char *lidar_stream;     /**< "address:port"; NULL/"" = the metadata's, else the first */
  int32_t time_source;          /**< 0 = auto (default), 1 = capture clock, 2 = device clocks */
  int32_t lidar_only;           /**< 1: scans only, IMU samples counted as ignored (default 0) */
  uint32_t imu_stream_id;       /**< recorder IMU stream to use (default 0) */
} sextant_capture_options;

/** Fills *options with the defaults and sets options->size. */
SEXTANT_API void sextant_capture_options_init(sextant_capture_options *options);

/** Opens `path` (options NULL = defaults; strings read during the call only), reading ahead for
 *  the metadata and the LiDAR stream. Errors name the file or the option. */
SEXTANT_API sextant_status sextant_capture_open(const char *path, const sextant_capture_options *options,
                                                sextant_capture **capture);
/** Closes the capture. NULL is a no-op. */
SEXTANT_API void sextant_capture_destroy(sextant_capture *capture);

/** Event kinds of sextant_capture_event. */
#define SEXTANT_EVENT_SCAN 0
#define SEXTANT_EVENT_IMU 1

/** One event of a capture. */
typedef struct sextant_capture_event {
  size_t size;              /**< sizeof(sextant_capture_event), set by the caller */
  int32_t kind;             /**< SEXTANT_EVENT_SCAN or SEXTANT_EVENT_IMU */
  sextant_scan *scan;       /**< SCAN: a complete scan, now owned by the caller (destroy it); else NULL */
  sextant_imu_sample imu;   /**< IMU: the sample */
  uint64_t packet_index;    /**< index of the packet that completed the event */
} sextant_capture_event;

/** The next event. SEXTANT_END_OF_STREAM after the last; a damaged capture gives its error (file,
 *  packet, offset) once everything before the damage was delivered, and keeps giving it. */
SEXTANT_API sextant_status sextant_capture_next(sextant_capture *capture, sextant_capture_event *event);

/** What is known about a capture. The strings belong to the capture and stay valid until its
 *  next sextant_capture_next or destroy (the model settles with the first packets). */
typedef struct sextant_capture_info {
  size_t size;                 /**< sizeof(sextant_capture_info), set by the caller */
  const char *path;            /**< the file opened */
  const char *lidar;           /**< "velodyne", "livox" or "none" */
  const char *lidar_model;     /**< e.g. "VLP-16", "mid360"; "auto" while detecting */
  const char *lidar_stream;    /**< "address:port", "" if none */
  const char *imu;             /**< "record", "livox" or "none" */
  const char *time_source;     /**< "capture" or "device" */
  int32_t has_metadata;        /**< 1 when the recording's metadata record was read */
  size_t setting_count;        /**< engine settings the metadata implies (sextant_capture_setting) */
} sextant_capture_info;

/** Fills *info (info->size must be set). */
SEXTANT_API sextant_status sextant_capture_get_info(sextant_capture *capture, sextant_capture_info *info);

/** Engine setting `index` (< info.setting_count) the metadata implies (extrinsic_T, acc_cov, ...),
 *  as a sextant_config_set key and value, owned by the capture (valid until it is destroyed). */
SEXTANT_API sextant_status sextant_capture_setting(const sextant_capture *capture, size_t index, const char **key,
                                                   const char **value);

/** One counter of a capture: a stable snake_case name (static storage) and its count. */
typedef struct sextant_counter {
  const char *name;  /**< e.g. "packets", "scans", "imu_out_of_order" */
  uint64_t count;    /**< how many */
} sextant_counter;

/** The capture's counters (every one, or with discards_only != 0 only the non-zero discard
 *  counters: what was read and not delivered) into the caller's array of `capacity`; *count gets
 *  how many there are. Too small an array gives SEXTANT_INVALID_ARGUMENT with *count set: call
 *  with capacity 0 (counters may be NULL) to learn the number. */
SEXTANT_API sextant_status sextant_capture_counters(const sextant_capture *capture, int discards_only,
                                                    sextant_counter *counters, size_t capacity, size_t *count);

/* ============================== live UDP ============================== */

/** A bound UDP socket delivering datagrams with kernel receive times (CLOCK_REALTIME ns).
 *  Thread-safety: one thread at a time. */
typedef struct sextant_udp_receiver sextant_udp_receiver;

/** Receives one datagram during sextant_udp_receiver_poll: `packet` (size set, payload valid
 *  during the call only; index counts datagrams of this receiver, file_offset is 0). Runs on the
 *  thread calling poll, inside it; it must not call functions on this receiver. Return 0 to go
 *  on, non-zero to stop delivering the rest of this batch. */
typedef int (*sextant_packet_callback)(void *user_data, const sextant_packet *packet);

/** Binds `bind_address` ("0.0.0.0" or NULL = every interface) and `port` (0 = any free port:
 *  see sextant_udp_receiver_port). SEXTANT_BUSY when the port is in use, SEXTANT_PERMISSION_DENIED
 *  for a privileged port, SEXTANT_INVALID_ARGUMENT for a bad address. */
SEXTANT_API sextant_status sextant_udp_receiver_open(const char *bind_address, uint16_t port,
                                                     sextant_udp_receiver **receiver);
/** Closes the socket. NULL is a no-op. */
SEXTANT_API void sextant_udp_receiver_destroy(sextant_udp_receiver *receiver);

/** The bound port. */
SEXTANT_API sextant_status sextant_udp_receiver_port(const sextant_udp_receiver *receiver, uint16_t *port);

/** Waits up to `timeout_ms` (0 = poll, -1 = forever) and calls `callback` for each datagram of
 *  the batch that arrived; *delivered (optional) gets how many. SEXTANT_TIMEOUT when none came. */
SEXTANT_API sextant_status sextant_udp_receiver_poll(sextant_udp_receiver *receiver, int timeout_ms,
                                                     sextant_packet_callback callback, void *user_data,
                                                     size_t *delivered);

/* ============================== live IMU ============================== */

/** A live IMU on a serial port (Xsens MTi, MicroStrain MIP) or USB HID, opened from the same
 *  source strings as `sextant record --imu` and `sextant imu`:
 *    "serial:/dev/ttyUSB0?protocol=xsens&baud=921600&rate=400", "serial:...?protocol=mip",
 *    "hid:0483:5750", "hid:/dev/hidraw3" (docs/imu.md lists every query key).
 *  Samples are stamped on CLOCK_REALTIME (the clock of sextant_udp_receiver and of recordings),
 *  device time mapped to it when the device has a clock. After an unplug the source reopens the
 *  device by itself (counted: "disconnects", "reconnects").
 *  Read it one of two ways: sextant_imu_source_poll on a thread of yours, or
 *  sextant_imu_source_start, which reads on a thread of the source's own and calls back.
 *  Thread-safety: one thread at a time, except sextant_imu_source_counters and
 *  sextant_imu_source_description, which any thread may call at any time (also while started
 *  and from the callback). */
typedef struct sextant_imu_source sextant_imu_source;

/** Receives one sample (valid during the call only), in time order. With
 *  sextant_imu_source_start it runs on the source's reader thread; with sextant_imu_source_poll on
 *  the thread calling poll, inside it. It may call sextant_imu_source_counters and
 *  _description on this source and any function of other handles (e.g. push the sample into an
 *  odometry that no other thread uses meanwhile). On the reader thread, stop and poll on this
 *  source fail with SEXTANT_BUSY and destroy must not be called (see there); from a poll callback
 *  no function of this source but those two may be called. Keep it short: reading waits for it. */
typedef void (*sextant_imu_sample_callback)(void *user_data, const sextant_imu_sample *sample);

/** Opens the device `spec` names and configures it (rate=...); nothing is read yet. `config`
 *  (NULL = silent) supplies the log callback for disconnects, reconnects and configuration; it
 *  runs on whichever thread reads. The first open must succeed: SEXTANT_NOT_FOUND for a missing
 *  device, SEXTANT_PERMISSION_DENIED, SEXTANT_BUSY for a port in use, SEXTANT_INVALID_ARGUMENT
 *  naming the bad part of `spec`, SEXTANT_UNSUPPORTED for HID in a build without hidapi. */
SEXTANT_API sextant_status sextant_imu_source_open(const char *spec, const sextant_config *config,
                                                   sextant_imu_source **source);

/** Stops the reader thread if started (waiting for a running callback to return), then closes
 *  the device. NULL is a no-op. Must not be called from the callback: there it only asks the
 *  reader to stop and the handle is leaked rather than freed under the running thread. */
SEXTANT_API void sextant_imu_source_destroy(sextant_imu_source *source);

/** Starts the reader thread, which calls `callback` (not NULL) with `user_data` for every sample
 *  until sextant_imu_source_stop or destroy. SEXTANT_BUSY when already started; the source's
 *  error if it has already failed. May be started again after a stop. */
SEXTANT_API sextant_status sextant_imu_source_start(sextant_imu_source *source, sextant_imu_sample_callback callback,
                                                    void *user_data);

/** Stops the reader thread: when it returns, no callback runs any more and every sample the
 *  callback got is counted. Idempotent (SEXTANT_OK when not started). Returns the source's error
 *  when reading ended because the device could not go on (e.g. SEXTANT_IO_ERROR), else
 *  SEXTANT_OK. SEXTANT_BUSY from the callback. */
SEXTANT_API sextant_status sextant_imu_source_stop(sextant_imu_source *source);

/** Reads on the calling thread: waits up to `timeout_ms` (0 = no wait, -1 = up to an hour) and
 *  calls `callback` (not NULL) for each sample completed; *delivered (optional) gets how many.
 *  SEXTANT_TIMEOUT when none was, SEXTANT_BUSY while started, the source's error when the device
 *  cannot go on (a disconnect alone is not an error: the source reconnects). */
SEXTANT_API sextant_status sextant_imu_source_poll(sextant_imu_source *source, int timeout_ms,
                                                   sextant_imu_sample_callback callback, void *user_data,
                                                   size_t *delivered);

/** E.g. "serial:/dev/ttyUSB0 (xsens, 921600 baud)". Owned by the source, valid until destroy. */
SEXTANT_API sextant_status sextant_imu_source_description(const sextant_imu_source *source,
                                                          const char **description);

/** The source's counters, as sextant_capture_counters: "samples" (completed), "delivered" (handed
 *  to callbacks), "incomplete", "disconnects", "reconnects", "connected" (0/1), "running" (0/1),
 *  the parser's "bytes_*", "frames_*", "fields_*", "measurements*" and the clock's "clock_*"
 *  (docs/c-api.md lists them). A snapshot taken after the latest read. Too small an array gives
 *  SEXTANT_INVALID_ARGUMENT with *count set: call with capacity 0 (counters NULL) first. */
SEXTANT_API sextant_status sextant_imu_source_counters(sextant_imu_source *source, sextant_counter *counters,
                                                       size_t capacity, size_t *count);

/* ============================== odometry ============================== */

/** The LiDAR-inertial odometry engine. Feed IMU samples and scans in time order; each scan is
 *  processed (synchronously, inside a push call) once IMU data covers its end. Deterministic.
 *  Thread-safety: one thread at a time; instances are independent. */
typedef struct sextant_odometry sextant_odometry;

/** The state at a scan's end, with the scan's health. */
typedef struct sextant_odometry_result {
  size_t size;                      /**< sizeof(sextant_odometry_result), set by the caller */
  uint32_t sequence;                /**< the input scan's sequence */
  sextant_pose pose;                /**< IMU pose in the world frame (z up, gravity-aligned) */
  double velocity[3];               /**< m/s, world frame */
  double gyro_bias[3];              /**< rad/s */
  double accel_bias[3];             /**< m/s² */
  double gravity[3];                /**< m/s², world frame */
  double extrinsic_rotation_wxyz[4];  /**< LiDAR-to-IMU rotation */
  double extrinsic_translation[3];  /**< LiDAR origin in the IMU frame, metres */
  /** Error-state covariance, row-major 24 × 24, order: rotation, position, velocity, gyro bias,
   *  accel bias, gravity, extrinsic rotation, extrinsic translation. */
  double covariance[576];
  uint32_t points_in;               /**< points of the input scan */
  uint32_t points_blind;            /**< dropped: nearer than `blind` or non-finite */
  uint32_t points_used;             /**< after decimation and downsampling */
  uint32_t matches;                 /**< point-to-plane measurements at the last iterate */
  int32_t iterations;               /**< iterated-update iterations */
  int32_t converged;                /**< 1 when the update converged */
  int32_t first_scan;               /**< 1 when the scan only seeded the map */
  double information_eigenvalues[6];  /**< ascending; a small one flags a degenerate direction */
  uint64_t map_points;              /**< points in the map the scan was matched against (before its insert) */
  size_t deskewed_count;            /**< points sextant_odometry_deskewed_points gives */
  /* The struct of the first release ends here (SEXTANT_ODOMETRY_RESULT_V1_SIZE bytes); a caller
   * whose size is that gets the fields above only. Health fields (docs/robustness.md): */
  double residual_rms;              /**< m: RMS point-to-plane residual at the last iterate */
  /** Largest over smallest information eigenvalue (1 = isotropic; capped at 1e15 when a direction
   *  is unconstrained; 0 without update). */
  double information_condition;
  /** 1 when the estimate diverged at this scan (non-finite state, velocity or residual beyond the
   *  divergence_* limits, ...): the engine reset to the last good state carried forward, and the
   *  pose is that reset state; divergence_reason says what diverged. */
  int32_t diverged;
  /** 1 when the scan matched fewer than min_match_ratio of its points: its update was discarded,
   *  it was not inserted into the map, and the pose is the prediction. */
  int32_t rejected;
  /** What diverged, with the offending value ("" when nothing did; never NULL). Owned by the
   *  engine: valid until the next pop_result or destroy (in a sextant_state_callback: during the
   *  call). */
  const char *divergence_reason;
  double voxel_leaf;                /**< m: leaf the scan was downsampled with (adaptive_voxel moves it) */
  uint32_t points_noise;            /**< range_image_filter: dropped as clusters too small (dust, spray) */
  uint32_t points_ground;           /**< labelled ground by range_image_filter or ground_weight (kept) */
  int32_t segmentation_skipped;     /**< 1 when range_image_filter is on but the scan has < 8 rings */
  uint32_t stable_matches;          /**< stability_weighting: matches whose neighbourhood is stable */
  /** Ascending eigenvalues (m⁻²) of the position 3 × 3 block of the measurement information
   *  HᵀR⁻¹H at the last iterate (0 without update). */
  double position_eigenvalues[3];
  /** Unit axes of position_eigenvalues in the world frame: axis i is elements [3i, 3i+3). */
  double position_axes[9];
  double rotation_eigenvalues[3];   /**< ascending, 0..1: each rotation direction's information as a share of what ideal normals at the points' lever arms would give (docs/robustness.md) */
  double rotation_axes[9];          /**< unit axes of rotation_eigenvalues (world frame), as position_axes */
  /** Unconstrained position directions (0-3): the first degenerate_position of position_axes
   *  have an eigenvalue below degeneracy_ratio × the block's largest. */
  uint32_t degenerate_position;
  uint32_t degenerate_rotation;     /**< unconstrained rotation directions (0-3), as degenerate_position */
  /** Wall-clock time the engine spent on this scan, ns (steady clock; diagnostics only, not
   *  deterministic; with overlap_map_insert the scan's own insert runs after it, in the background). */
  int64_t processing_ns;
  /** Bytes the map of map_points holds (its storage, counted by the map; the process RSS is
   *  above it by the allocator's slack and the engine's buffers: docs/architecture.md). */
  uint64_t map_bytes;
} sextant_odometry_result;

/** The size of the first published sextant_odometry_result (up to deskewed_count): callers built
 *  against it set size to this; every call that fills the struct accepts any size from it up. */
#define SEXTANT_ODOMETRY_RESULT_V1_SIZE (offsetof(sextant_odometry_result, residual_rms))

/** Counts of everything the engine discarded, by reason. */
typedef struct sextant_odometry_counters {
  size_t size;                     /**< sizeof(sextant_odometry_counters), set by the caller */
  uint64_t imu_samples;            /**< accepted IMU samples */
  uint64_t imu_out_of_order;       /**< rejected: older than the previous sample */
  uint64_t scans;                  /**< scans processed */
  uint64_t scans_before_init;      /**< dropped: arrived before static initialization */
  uint64_t scans_out_of_order;     /**< rejected: ended before the previous scan */
  uint64_t scans_without_matches;  /**< processed with too few matches (no update) */
  /* The struct of the first release ends here (SEXTANT_ODOMETRY_COUNTERS_V1_SIZE bytes). */
  uint64_t imu_nonfinite;          /**< rejected: NaN or infinite gyro / accel */
  uint64_t imu_ignored;            /**< ignored: lidar_only mode */
  uint64_t imu_gaps;               /**< steps between samples longer than max_imu_gap (kept, counted) */
  uint64_t scans_clock_mismatch;   /**< dropped: farther than max_clock_offset from the IMU stream */
  uint64_t scans_rejected;         /**< matched below min_match_ratio (sextant_odometry_result.rejected) */
  uint64_t divergences;            /**< scans whose estimate diverged (sextant_odometry_result.diverged) */
  uint64_t reinitializations;      /**< full restarts after repeated divergence */
  uint64_t scans_degenerate;       /**< scans with at least one degenerate direction */
  uint64_t scans_segmentation_skipped;  /**< range_image_filter skipped: < 8 rings */
  uint64_t points_noise;           /**< points dropped by range_image_filter */
  /** Registered points not offered to the map because their filter_size_map cube already holds a
   *  point the map's downsampling keeps over them (the map is the same as if they were offered). */
  uint64_t points_map_skipped;
} sextant_odometry_counters;

/** The size of the first published sextant_odometry_counters (up to scans_without_matches). */
#define SEXTANT_ODOMETRY_COUNTERS_V1_SIZE (offsetof(sextant_odometry_counters, imu_nonfinite))

/** An engine with the settings and log callback of `config` (copied; NULL = defaults).
 *  SEXTANT_INVALID_ARGUMENT names the offending setting. */
SEXTANT_API sextant_status sextant_odometry_create(const sextant_config *config, sextant_odometry **odometry);
/** Frees an engine. NULL is a no-op. */
SEXTANT_API void sextant_odometry_destroy(sextant_odometry *odometry);

/** Adds an IMU sample. An out-of-order sample gives SEXTANT_INVALID_ARGUMENT (counted). */
SEXTANT_API sextant_status sextant_odometry_push_imu(sextant_odometry *odometry, const sextant_imu_sample *sample);

/** Queues a scan (LiDAR frame; copied, the caller keeps ownership). A scan ending before the
 *  previous one gives SEXTANT_INVALID_ARGUMENT (counted). */
SEXTANT_API sextant_status sextant_odometry_push_scan(sextant_odometry *odometry, const sextant_scan *scan);

/** Takes the oldest unread result: *has_result = 1 and *result filled (result->size must be set),
 *  or *has_result = 0 when there is none. The result's deskewed points stay available through
 *  sextant_odometry_deskewed_points until the next pop. */
SEXTANT_API sextant_status sextant_odometry_pop_result(sextant_odometry *odometry, sextant_odometry_result *result,
                                                       int *has_result);

/** The downsampled, deskewed points of the last popped result, in the LiDAR frame at the scan
 *  end (owned by the engine, valid until the next pop or destroy). */
SEXTANT_API sextant_status sextant_odometry_deskewed_points(const sextant_odometry *odometry,
                                                            const sextant_point **points, size_t *count);

/** The IMU-rate pose: the last scan's state carried forward with every IMU sample since.
 *  SEXTANT_NOT_FOUND before initialization. */
SEXTANT_API sextant_status sextant_odometry_imu_pose(const sextant_odometry *odometry, sextant_pose *pose);

/** *initialized = 1 once static initialization succeeded. *reason (if not NULL) receives why it
 *  has not yet ("" when it has): owned by the engine, valid until its next call. */
SEXTANT_API sextant_status sextant_odometry_initialized(const sextant_odometry *odometry, int *initialized,
                                                        const char **reason);

/** Discard counters (counters->size must be set). */
SEXTANT_API sextant_status sextant_odometry_get_counters(const sextant_odometry *odometry,
                                                         sextant_odometry_counters *counters);

/** Copies the engine's local map into the caller's `xyz`: 3 floats per point (x, y, z; world
 *  frame, metres), in insertion order, at most `capacity` points; *count receives the number of
 *  points the map holds. Too small a buffer gives SEXTANT_INVALID_ARGUMENT with *count set and
 *  `xyz` untouched: call with capacity 0 (xyz may be NULL) to learn the size. The map changes only
 *  inside push calls (when a scan is processed); it is empty before the first scan. */
SEXTANT_API sextant_status sextant_odometry_map_points(const sextant_odometry *odometry, float *xyz,
                                                       size_t capacity, size_t *count);

/* ============================== live odometry ============================== */

/** Live sensors in, poses out: UDP sockets (LiDAR data, Sextant IMU records), a libpcap
 *  interface and IMU devices read on the library's receiving threads, merged into capture-time
 *  order, decoded into scans and samples, queued (bounded) to the engine, which runs on the
 *  thread calling sextant_live_poll. When the engine falls behind, whole scans are dropped (the
 *  oldest queued one), never partial scans and never IMU samples; every drop is counted.
 *  docs/run.md ("Live") describes threads, queues, latency and what equality with an offline
 *  run holds. Thread-safety: create, start, poll, odometry_counters and destroy from one thread
 *  at a time (the engine thread); stop, stats, counters and port from any thread at any time
 *  (also from the callback). */
typedef struct sextant_live sextant_live;

/** Live settings. The strings and arrays are read during sextant_live_create only. */
typedef struct sextant_live_options {
  size_t size;                     /**< sizeof(sextant_live_options), set by _init */
  /** LiDAR UDP ports as "[ADDR:]PORT" ("2368", "127.0.0.1:2368"; port 0 = any free port, see
   *  sextant_live_port); ADDR is the local IPv4 address to bind (default every interface).
   *  NULL when udp_count is 0 (default). */
  const char *const *udp;
  size_t udp_count;                /**< entries of udp (default 0) */
  /** IMU sources, the strings of `sextant record --imu`: "serial:/dev/ttyUSB0?protocol=xsens",
   *  "hid:VID:PID", or "udp:[ADDR:]PORT" for Sextant IMU records (what `sextant replay`
   *  re-emits from a recording). NULL when imu_count is 0 (default). */
  const char *const *imu;
  size_t imu_count;                /**< entries of imu (default 0) */
  const char *interface;           /**< libpcap interface to capture UDP on; NULL/"" = none (default) */
  const char *filter;              /**< BPF filter for interface; NULL/"" = all UDP (default) */
  /** Decoding: model, calibration, LiDAR stream, clock (0 = auto means capture: live packets
   *  carry kernel receive times), lidar_only, IMU stream id. NULL = defaults (default). */
  const sextant_capture_options *decode;
  /** Record everything received into this file (.pcap or .pcap.zst) in the merged order the
   *  decoders see, so sextant_run_capture on it reproduces the live run. NULL/"" = no (default). */
  const char *record_path;
  uint32_t max_queued_scans;       /**< scans waiting for the engine before the oldest is dropped (default 4) */
  uint32_t max_queued_imu;         /**< IMU samples waiting; beyond it receiving waits, never drops (default 65536) */
  uint32_t receive_buffer_mb;      /**< socket receive buffer per UDP port, MB (default 64) */
  int32_t imu_rate_poses;          /**< 1: also deliver a pose after every IMU sample once initialized (default 0) */
  int64_t lidar_timeout_ns;        /**< LiDAR silent this long is reported lost (default 500 ms) */
  int64_t imu_timeout_ns;          /**< IMU silent this long is reported lost (default 200 ms) */
} sextant_live_options;

/** Fills *options with the defaults and sets options->size. */
SEXTANT_API void sextant_live_options_init(sextant_live_options *options);

/** Kinds of sextant_live_output. */
#define SEXTANT_LIVE_SCAN_POSE 0  /**< a scan was processed: pose and full result */
#define SEXTANT_LIVE_IMU_POSE 1   /**< the IMU-rate pose after a sample (imu_rate_poses) */
#define SEXTANT_LIVE_LIDAR_LOST 2 /**< no LiDAR packet for lidar_timeout_ns */
#define SEXTANT_LIVE_LIDAR_BACK 3 /**< LiDAR packets again after a loss */
#define SEXTANT_LIVE_IMU_LOST 4   /**< no IMU sample for imu_timeout_ns */
#define SEXTANT_LIVE_IMU_BACK 5   /**< IMU samples again after a loss */

/** One output of a live run, valid during the callback only. `size` is the library's
 *  sizeof(sextant_live_output): a caller built against an older header reads what it knows. */
typedef struct sextant_live_output {
  size_t size;                           /**< sizeof(sextant_live_output) of the library */
  int32_t kind;                          /**< SEXTANT_LIVE_* */
  sextant_pose pose;                     /**< SCAN_POSE, IMU_POSE: the pose (world <- IMU body) */
  /** SCAN_POSE: the full result with its health (size set to the library's); else NULL. */
  const sextant_odometry_result *result;
  const sextant_point *deskewed;         /**< SCAN_POSE: the deskewed points (NULL if none) */
  size_t deskewed_count;                 /**< SCAN_POSE: their number */
  /** CLOCK_REALTIME ns: receive time of the packet that completed the scan or carried the
   *  sample; for a loss or return, when the pipeline noticed it. */
  int64_t received_ns;
  /** SCAN_POSE, IMU_POSE: ms from received_ns to the pose being available (before this call);
   *  0 for sensor events. */
  double latency_ms;
} sextant_live_output;

/** Receives each output, in order. Runs on the thread calling sextant_live_poll, inside it. It
 *  may call sextant_live_stop, _stats, _counters, _port and _odometry_counters on this handle
 *  and any function of other handles; sextant_live_poll on this handle fails with SEXTANT_BUSY
 *  from here and destroy must not be called. Keep it short: the engine waits for it. */
typedef void (*sextant_live_callback)(void *user_data, const sextant_live_output *output);

/** A live run with the engine settings and log callback of `config` (copied; NULL = defaults)
 *  and `options` (NULL = defaults, which receive nothing: start then fails). Nothing is opened
 *  yet. Errors: SEXTANT_INVALID_ARGUMENT naming a bad option or setting. The log callback may
 *  run on the receiving threads (sensor lost/back, decoder notes) concurrently with poll. */
SEXTANT_API sextant_status sextant_live_create(const sextant_live_options *options, const sextant_config *config,
                                               sextant_live **live);

/** Stops (if started) and frees. NULL is a no-op. Not from the callback, and not while another
 *  thread is inside sextant_live_poll. */
SEXTANT_API void sextant_live_destroy(sextant_live *live);

/** Opens every source and starts the receiving threads. SEXTANT_BUSY when the port is in use
 *  or the handle was already started (a live handle starts once), SEXTANT_NOT_FOUND for a missing
 *  device or interface, SEXTANT_PERMISSION_DENIED, SEXTANT_INVALID_ARGUMENT when no source was
 *  given or for a bad filter. */
SEXTANT_API sextant_status sextant_live_start(sextant_live *live);

/** Runs the engine on the calling thread: waits up to `timeout_ms` (0 = no wait, -1 = up to an
 *  hour) for the pipeline's next item, feeds it and every item ready after it to the engine and
 *  calls `callback` (NULL = none: read the poses another way, e.g. the counters) for each output;
 *  *delivered (optional) gets how many outputs. SEXTANT_TIMEOUT when no item came, SEXTANT_OK
 *  when some did (possibly without output: e.g. an IMU sample without imu_rate_poses),
 *  SEXTANT_END_OF_STREAM once stopped and drained, a receiving error (socket, recorder) once,
 *  after what came before it, SEXTANT_BUSY before start or from the callback. */
SEXTANT_API sextant_status sextant_live_poll(sextant_live *live, int timeout_ms, sextant_live_callback callback,
                                             void *user_data, size_t *delivered);

/** Stops receiving (idempotent; any thread, also the callback): what was received is still
 *  merged and decoded, the scan in progress is emitted and the recording closed; poll then
 *  drains the queue and returns SEXTANT_END_OF_STREAM. Before start it only marks the handle
 *  stopped. */
SEXTANT_API sextant_status sextant_live_stop(sextant_live *live);

/** Counters of a live run (all counts since start; a snapshot). */
typedef struct sextant_live_stats {
  size_t size;                    /**< sizeof(sextant_live_stats), set by the caller */
  uint64_t packets;               /**< datagrams released by the merge to the decoders */
  uint64_t late_packets;          /**< arrived older than one already released (kept, arrival order) */
  uint64_t kernel_drops;          /**< lost in socket / capture buffers (kernel counts) */
  uint64_t truncated;             /**< datagrams longer than the receive buffer (dropped) */
  uint64_t interface_non_udp;     /**< interface frames that are not whole UDP datagrams */
  uint64_t scans;                 /**< scans assembled */
  uint64_t scans_dropped;         /**< scans dropped because the engine fell behind (queue full) */
  uint64_t scans_to_engine;       /**< scans fed to the engine (scans - scans_dropped once drained) */
  uint64_t imu_samples;           /**< IMU samples queued (none is ever dropped) */
  uint64_t imu_to_engine;         /**< IMU samples fed to the engine */
  uint64_t imu_waits;             /**< times the IMU bound made the receiving side wait */
  uint64_t max_queued_scans;      /**< largest number of scans waiting at once */
  uint64_t lidar_losses;          /**< LiDAR lost reports */
  uint64_t imu_losses;            /**< IMU lost reports */
  uint64_t imu_disconnects;       /**< IMU devices unplugged */
  uint64_t imu_reconnects;        /**< IMU devices reopened */
  uint64_t recorded;              /**< records written to the recording */
  uint64_t scan_poses;            /**< SCAN_POSE outputs */
  uint64_t imu_poses;             /**< IMU_POSE outputs */
  /** Scan-to-pose latency (receive time of a scan's last packet to its pose), ms, median and p99
   *  over every scan pose so far (histogram bins 1 % wide: within 1 %); 0 before the first. */
  double scan_latency_median_ms;
  double scan_latency_p99_ms;     /**< see scan_latency_median_ms */
  double imu_latency_median_ms;   /**< the same for IMU_POSE outputs */
  double imu_latency_p99_ms;      /**< see imu_latency_median_ms */
} sextant_live_stats;

/** Fills *stats (stats->size must be set). Any thread. */
SEXTANT_API sextant_status sextant_live_stats_get(const sextant_live *live, sextant_live_stats *stats);

/** The decoders' counters (sextant_capture_counters' names and rules; discards_only != 0: only
 *  the non-zero discard counters). Empty before start. Any thread. */
SEXTANT_API sextant_status sextant_live_counters(const sextant_live *live, int discards_only,
                                                 sextant_counter *counters, size_t capacity, size_t *count);

/** The local port bound for UDP endpoint `index`: the udp entries first, then the "udp:" entries
 *  of imu, in order (port 0 resolved). SEXTANT_BUSY before start, SEXTANT_INVALID_ARGUMENT for an
 *  index out of range. Any thread. */
SEXTANT_API sextant_status sextant_live_port(const sextant_live *live, size_t index, uint16_t *port);

/** The engine's discard counters (counters->size set). The engine thread only (or the callback). */
SEXTANT_API sextant_status sextant_live_odometry_counters(const sextant_live *live,
                                                          sextant_odometry_counters *counters);

/* ============================== running a capture ============================== */

/** Receives each scan's result while a capture runs: the state (result, a size-first struct of
 *  this library's size) and the deskewed points (valid during the call only). Return 0 to go on,
 *  non-zero to stop the run (sextant_run_capture then returns SEXTANT_OK). Runs on the thread
 *  that called sextant_run_capture, inside it; it may call any function of other handles. */
typedef int (*sextant_state_callback)(void *user_data, const sextant_odometry_result *result,
                                      const sextant_point *deskewed, size_t deskewed_count);

/** Runs the odometry over a whole capture: opens `path` (capture_options NULL = defaults),
 *  creates an engine from `config` (NULL = defaults) with the metadata's settings filling in
 *  every key the config was not explicitly given (sextant_config_set), feeds every event in file
 *  order and calls `callback` per result. *counters (optional, size set) receives the engine's
 *  counters at the end. Errors: opening, a setting, or a damaged capture (after the results
 *  before the damage were delivered). */
SEXTANT_API sextant_status sextant_run_capture(const char *path, const sextant_capture_options *capture_options,
                                               const sextant_config *config, sextant_state_callback callback,
                                               void *user_data, sextant_odometry_counters *counters);

/* ============================== recorder ============================== */

/** Writes a recording: a nanosecond pcap, zstd-compressed when the path ends in ".zst", with
 *  IMU samples and metadata as UDP datagrams on the reserved ports (docs/recording-format.md).
 *  Thread-safety: one thread at a time. */
typedef struct sextant_recorder sextant_recorder;

/** Creates (truncates) `path`. */
SEXTANT_API sextant_status sextant_recorder_open(const char *path, sextant_recorder **recorder);

/** Writes one UDP datagram captured at `time_ns` from `source` to `destination`. */
SEXTANT_API sextant_status sextant_recorder_write_packet(sextant_recorder *recorder, int64_t time_ns,
                                                         const sextant_endpoint *source,
                                                         const sextant_endpoint *destination,
                                                         const uint8_t *payload, size_t size);

/** Writes one IMU sample of IMU stream `stream_id` (0 for the first IMU). */
SEXTANT_API sextant_status sextant_recorder_write_imu(sextant_recorder *recorder, const sextant_imu_sample *sample,
                                                      uint32_t stream_id);

/** Writes the metadata document at `time_ns`: the software version plus `count` key/value pairs
 *  (keys[i] = values[i], in order; both arrays may be NULL when count is 0). */
SEXTANT_API sextant_status sextant_recorder_write_metadata(sextant_recorder *recorder, int64_t time_ns,
                                                           const char *const *keys, const char *const *values,
                                                           size_t count);

/** Flushes and closes the file; its error, if any, is the return value. Further writes fail. */
SEXTANT_API sextant_status sextant_recorder_close(sextant_recorder *recorder);

/** Frees the recorder (closing it if needed; errors then are lost: call close first to see them).
 *  NULL is a no-op. */
SEXTANT_API void sextant_recorder_destroy(sextant_recorder *recorder);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* SEXTANT_H */
