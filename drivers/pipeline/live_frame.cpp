#include "live_frame.hpp"

#include "net/ip_udp.hpp"
#include "net/link_layer.hpp"

namespace sextant::drivers::pipeline {

std::optional<Packet> UdpFromFrame(int link_type, TimeNs time, const std::uint8_t* frame, std::size_t size) {
  if (!net::IsSupportedLinkType(link_type)) return std::nullopt;
  net::LinkPayload link;
  if (net::ParseLinkLayer(link_type, frame, size, &link) != net::LinkParse::kOk) return std::nullopt;
  net::UdpView udp;
  net::Ipv4Fragment fragment;
  const std::uint8_t* ip = frame + link.offset;
  const std::size_t ip_size = size - link.offset;
  net::IpParse parsed = net::IpParse::kNotUdp;
  if (link.protocol == net::NetworkLayer::kIpv4) parsed = net::ParseIpv4(ip, ip_size, &udp, &fragment);
  if (link.protocol == net::NetworkLayer::kIpv6) parsed = net::ParseIpv6(ip, ip_size, &udp);
  if (parsed != net::IpParse::kUdp) return std::nullopt;
  Packet p;
  p.time = time;
  p.source = udp.source;
  p.destination = udp.destination;
  p.payload.assign(udp.payload, udp.payload + udp.payload_size);
  return p;
}

}  // namespace sextant::drivers::pipeline
