// The live merge: packets from several inputs (sockets, IMU readers) into one capture-time order.
// Each input promises, through its watermark, that it will bring nothing older; a packet is
// released once every input's watermark has passed it. Ties break by input number, then arrival
// order, so the released order depends only on the packets and their times.
#pragma once

#include <cstdint>
#include <vector>

#include "sextant/drivers/packet.hpp"
#include "sextant/time.hpp"

namespace sextant::drivers::pipeline {

/// Thread-safety: not thread-safe; the receiving thread owns it.
class PacketMerge {
 public:
  explicit PacketMerge(std::size_t inputs);

  /// Adds a packet of `input`. One older than a packet already released is "late": it is
  /// released next (arrival order), and counted.
  void Add(std::size_t input, Packet packet);
  /// `input` will bring nothing older than `time` (watermarks only move forward).
  void SetWatermark(std::size_t input, TimeNs time);
  /// Appends the packets every watermark has passed, in (time, input, arrival) order; each gets
  /// its merged packet number as Packet::index.
  void Release(std::vector<Packet>* out);
  /// Appends every held packet (end of input), same order.
  void ReleaseAll(std::vector<Packet>* out);

  std::uint64_t late() const { return late_; }
  std::size_t held() const { return heap_.size(); }

 private:
  struct Held {
    TimeNs time;
    std::size_t input;
    std::uint64_t arrival;
    Packet packet;
  };
  struct Later {
    bool operator()(const Held& a, const Held& b) const;
  };
  void Pop(std::vector<Packet>* out);

  std::vector<TimeNs> watermarks_;
  std::vector<Held> heap_;  // a heap under Later: front() is the next packet out
  std::uint64_t arrivals_ = 0;
  std::uint64_t released_ = 0;
  std::uint64_t late_ = 0;
  TimeNs last_released_ = 0;
  bool any_released_ = false;
};

}  // namespace sextant::drivers::pipeline
