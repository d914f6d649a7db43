// A frame from a libpcap live capture as a UDP datagram (the pcap reader's link-layer and IP
// parsers; IPv4 fragments are not reassembled live and are counted by the caller).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "sextant/drivers/packet.hpp"

namespace sextant::drivers::pipeline {

/// The datagram in `frame`, or nothing when it is not one whole UDP datagram.
std::optional<Packet> UdpFromFrame(int link_type, TimeNs time, const std::uint8_t* frame, std::size_t size);

}  // namespace sextant::drivers::pipeline
