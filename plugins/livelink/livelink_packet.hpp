// Live Link Face's UDP packet (Epic's iPhone app, "packet version 6", as
// documented by the public parsers PyLiveLinkFace (JimWest, decode/encode)
// and think-biq/LLV's frame notes; all big-endian):
//
//   u8   version (6)
//   u32  device id length, then that many bytes (the phone's UUID)
//   u32  subject name length, then that many bytes
//   i32  frame number, f32 subframe, i32 frame rate, i32 rate denominator
//   u8   value count (61)
//   61 x f32: the 52 ARKit blend shapes in Epic's EARFaceBlendShape order,
//        then HeadYaw HeadPitch HeadRoll, LeftEye Yaw Pitch Roll,
//        RightEye Yaw Pitch Roll (radians).
//
// Parsing is strict: every length is bounded, the packet must end exactly
// after the last value, and no value may be NaN or infinite.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace facsrig::plugins::livelink {

inline constexpr std::uint8_t kLiveLinkVersion = 6;
inline constexpr std::size_t kLiveLinkValues = 61;
inline constexpr std::size_t kLiveLinkShapes = 52;
inline constexpr std::size_t kLiveLinkMaxName = 256;
inline constexpr std::size_t kLiveLinkHeadYaw = 52, kLiveLinkHeadPitch = 53, kLiveLinkHeadRoll = 54;

struct LiveLinkFrame {
  std::string deviceId, subject;
  std::int32_t frame = 0;
  float subframe = 0;
  std::int32_t fps = 60, fpsDenominator = 1;
  std::array<float, kLiveLinkValues> values{};
};

// The 61 value names, in packet order ("EyeBlinkLeft", ..., "RightEyeRoll").
const std::array<std::string_view, kLiveLinkValues>& liveLinkNames();

// False with the reason ("byte 41: subject name length 9000 > 256").
bool parseLiveLink(std::string_view packet, LiveLinkFrame& out, std::string* error);
std::string encodeLiveLink(const LiveLinkFrame& frame);

}  // namespace facsrig::plugins::livelink
