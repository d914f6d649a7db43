// Which LiDAR stream a source decodes: the one named ("address:port"; a Livox device by its
// address), else the first that fits the model; after that choice only that device's packets
// (same family, same address, and for Velodyne the same data port). CaptureSource and the live
// decoder apply the same rule through this class.
#pragma once

#include <cstdint>
#include <string>

#include "capture_setup.hpp"
#include "sextant/drivers/capture_source.hpp"
#include "sextant/drivers/demux.hpp"
#include "sextant/drivers/packet.hpp"

namespace sextant::drivers::pipeline {

/// The chosen LiDAR stream. Thread-safety: none (owned by one source).
class LidarSelection {
 public:
  /// True when `p` (a LiDAR packet of `kind`) belongs to the chosen stream. Before a choice,
  /// `p` is chosen when it matches `wanted` (or, with `wanted` empty, fits `choice`); the choice
  /// sets info->lidar and info->lidar_stream.
  bool Selects(const Packet& p, StreamKind kind, const std::string& wanted, const ModelChoice& choice,
               CaptureInfo* info);

  bool selected() const { return selected_; }
  StreamKind kind() const { return kind_; }
  std::uint16_t port() const { return port_; }

 private:
  bool selected_ = false;
  StreamKind kind_ = StreamKind::kUnknown;
  Endpoint address_;        // the chosen device (port ignored for Livox)
  std::uint16_t port_ = 0;  // its data port
};

}  // namespace sextant::drivers::pipeline
