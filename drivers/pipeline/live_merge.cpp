#include "live_merge.hpp"

#include <algorithm>
#include <limits>
#include <utility>

namespace sextant::drivers::pipeline {

PacketMerge::PacketMerge(std::size_t inputs)
    : watermarks_(inputs, std::numeric_limits<TimeNs>::min()) {}

bool PacketMerge::Later::operator()(const Held& a, const Held& b) const {
  if (a.time != b.time) return a.time > b.time;
  if (a.input != b.input) return a.input > b.input;
  return a.arrival > b.arrival;
}

void PacketMerge::Add(std::size_t input, Packet packet) {
  TimeNs key = packet.time;
  if (any_released_ && key < last_released_) {
    ++late_;
    key = last_released_;  // released next, after what is already out
  }
  heap_.push_back(Held{key, input, arrivals_++, std::move(packet)});
  std::push_heap(heap_.begin(), heap_.end(), Later());
}

void PacketMerge::SetWatermark(std::size_t input, TimeNs time) {
  watermarks_[input] = std::max(watermarks_[input], time);
}

void PacketMerge::Pop(std::vector<Packet>* out) {
  std::pop_heap(heap_.begin(), heap_.end(), Later());
  Held top = std::move(heap_.back());
  heap_.pop_back();
  last_released_ = top.time;
  any_released_ = true;
  top.packet.index = released_++;
  out->push_back(std::move(top.packet));
}

void PacketMerge::Release(std::vector<Packet>* out) {
  const TimeNs through = *std::min_element(watermarks_.begin(), watermarks_.end());
  while (!heap_.empty() && heap_.front().time <= through) Pop(out);
}

void PacketMerge::ReleaseAll(std::vector<Packet>* out) {
  while (!heap_.empty()) Pop(out);
}

}  // namespace sextant::drivers::pipeline
