#include "lidar_selection.hpp"

namespace sextant::drivers::pipeline {
namespace {

// The address part of "address:port" (IPv6 "[a::b]:port" loses its brackets).
std::string AddressOf(const std::string& id) {
  const std::size_t colon = id.rfind(':');
  std::string address = colon == std::string::npos ? id : id.substr(0, colon);
  if (address.size() > 1 && address.front() == '[' && address.back() == ']') {
    address = address.substr(1, address.size() - 2);
  }
  return address;
}

// "address:port" of a packet's stream: its source address and destination port.
std::string StreamId(const Packet& p) {
  return p.source.AddressString() + ":" + std::to_string(p.destination.port);
}

}  // namespace

bool LidarSelection::Selects(const Packet& p, StreamKind kind, const std::string& wanted,
                             const ModelChoice& choice, CaptureInfo* info) {
  const bool livox = kind == StreamKind::kLivoxSdk1 || kind == StreamKind::kLivoxSdk2;
  if (selected_) {
    const bool same_family = livox == (kind_ != StreamKind::kVelodyneData);
    const bool same_address = p.source.is_ipv6 == address_.is_ipv6 && p.source.address == address_.address;
    return same_family && same_address && (livox || p.destination.port == port_);
  }
  if (!wanted.empty()) {
    const bool match = livox ? p.source.AddressString() == AddressOf(wanted) : StreamId(p) == wanted;
    if (!match) return false;
  } else if (!StreamFitsModel(kind, choice)) {
    return false;
  }
  selected_ = true;
  kind_ = kind;
  address_ = p.source;
  port_ = p.destination.port;
  info->lidar = livox ? CaptureLidarKind::kLivox : CaptureLidarKind::kVelodyne;
  info->lidar_stream = livox && !wanted.empty() ? wanted : StreamId(p);
  return true;
}

}  // namespace sextant::drivers::pipeline
