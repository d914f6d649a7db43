// Velodyne packet encoder: raw per-block azimuths and per-channel distances/reflectivities → the
// byte-exact 1206-byte data packet (block flags, trailer) of any model, and 512-byte position
// packets with a $GPRMC sentence. Used by the tests and the simulator (tools/sim); the decoder
// (velodyne.hpp) and ParseVelodyneDataPacket are its inverses. Layout: velodyne_layout.hpp.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sextant/drivers/velodyne.hpp"
#include "sextant/drivers/velodyne_layout.hpp"
#include "sextant/drivers/velodyne_position.hpp"
#include "sextant/status.hpp"
#include "sextant/time.hpp"

namespace sextant::drivers {

/// One channel of a block as on the wire. Thread-safety: a plain value.
struct VelodyneChannelReturn {
  std::uint16_t distance = 0;    ///< counts of the model's distance unit; 0 = no return
  std::uint8_t reflectivity = 0; ///< 0-255
};

/// One block as on the wire, without its flag (the encoder writes the model's). Thread-safety:
/// a plain value.
struct VelodyneBlockContent {
  std::uint16_t azimuth = 0;  ///< 0.01°, 0..35999 (36000 is accepted: real firmware sends it)
  std::array<VelodyneChannelReturn, 32> channels{};  ///< channel j (laser: VelodynePacketLayout)
};

/// Everything a data packet carries besides what the model fixes. Thread-safety: a plain value.
struct VelodyneDataPacketContent {
  std::array<VelodyneBlockContent, 12> blocks{};  ///< VLS-128 dual blocks 8-11 are ignored
  std::uint32_t device_time_us = 0;   ///< µs past the hour, < 3.6e9: of the first firing, plus
                                      ///< layout stamp_after_first_firing_ns (VLS-128)
  VelodyneReturnMode return_mode = VelodyneReturnMode::kStrongest;  ///< byte 1204 (not HDL-64E)
  std::uint8_t hdl64_status_type = 0;   ///< HDL-64E only: byte 1204 (status type)
  std::uint8_t hdl64_status_value = 0;  ///< HDL-64E only: byte 1205 (status value)
};

/// Encodes a data packet of `model` into `out` (resized to 1206 bytes): block flags from the
/// model's layout in single or dual mode (dual = return_mode kDual; HDL-64E flags alternate upper/
/// lower in both modes, its dual packets repeat each column's azimuth), azimuths, channels, the
/// µs-past-the-hour time, return mode and product id (HDL-64E: the status bytes). Unused blocks
/// are written as zeros. kInvalidArgument (naming the block or field) for kUnknown, an azimuth
/// above 36000 in a used block, or a device time ≥ 3.6e9 µs.
Status EncodeVelodyneDataPacket(VelodyneModel model, const VelodyneDataPacketContent& content,
                                std::vector<std::uint8_t>* out);

/// Reads a data packet's blocks and trailer into content form (flags are not kept: the model
/// fixes them; bytes 1204-1205 go to return_mode, or to the HDL-64E status fields when `model` is
/// an HDL-64E). kCorruptData for payloads shorter than 1206 bytes or an unknown return-mode byte.
Result<VelodyneDataPacketContent> ParseVelodyneDataPacket(VelodyneModel model, const std::uint8_t* data,
                                                          std::size_t size);

/// What a position packet carries. Thread-safety: a plain value.
struct VelodynePositionContent {
  std::uint32_t device_time_us = 0;                    ///< µs past the hour, < 3.6e9
  VelodynePpsStatus pps = VelodynePpsStatus::kLocked;  ///< byte 202
  std::string nmea;  ///< sentence written at byte 206, NUL-terminated (≤ 305 characters)
};

/// The $GPRMC sentence of a fix at `utc` (Unix ns; centisecond resolution, valid 'A'), with
/// its checksum: "$GPRMC,hhmmss.ss,A,ddmm.mmmm,N,dddmm.mmmm,E,0.0,0.0,ddmmyy,,,A*hh".
std::string MakeGprmcSentence(TimeNs utc, double latitude_deg, double longitude_deg);

/// Encodes a 512-byte position packet (other bytes zero); kInvalidArgument when the sentence is
/// too long or the device time ≥ 3.6e9 µs.
Status EncodeVelodynePositionPacket(const VelodynePositionContent& content,
                                    std::vector<std::uint8_t>* out);

}  // namespace sextant::drivers
