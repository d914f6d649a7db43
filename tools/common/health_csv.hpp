// The per-scan health table `sextant run --health` writes: one row per ScanResult with every
// field (the deskewed cloud as its size, the state as its values and the covariance as the
// standard deviations of its diagonal), plus the engine time spent on the scan and the process's
// resident memory when the row was written (rss_mb: flatness over long runs) and the map's own
// bytes (map_bytes: what of rss_mb the map accounts for).
#pragma once

#include <cstdio>
#include <string>

#include "sextant/odometry.hpp"
#include "sextant/status.hpp"

namespace sextant::tools {

/// Writes rows to a CSV file. Thread-safety: not thread-safe.
class HealthCsvWriter {
 public:
  /// Creates `path` and writes the header.
  static Result<HealthCsvWriter> Open(const std::string& path);
  HealthCsvWriter(HealthCsvWriter&& other) noexcept;
  HealthCsvWriter& operator=(HealthCsvWriter&&) = delete;
  HealthCsvWriter(const HealthCsvWriter&) = delete;
  ~HealthCsvWriter();

  /// One row; `engine_ms` is the engine time attributed to the scan (wall clock, a report).
  void Write(const ScanResult& r, double engine_ms);
  /// Closes the file; the error if any write failed.
  Status Close();

  /// The header line (without newline): the column contract.
  static const char* Header();

 private:
  HealthCsvWriter(std::FILE* file, std::string path) : file_(file), path_(std::move(path)) {}
  bool WriteRobustness(const ScanResult& r);
  std::FILE* file_ = nullptr;
  std::string path_;
  bool failed_ = false;
};

}  // namespace sextant::tools
