#include "plugins/livelink/livelink_packet.hpp"

#include <bit>
#include <cmath>
#include <cstring>

namespace facsrig::plugins::livelink {

const std::array<std::string_view, kLiveLinkValues>& liveLinkNames() {
  static const std::array<std::string_view, kLiveLinkValues> names = {
      "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft", "EyeSquintLeft",
      "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight",
      "EyeSquintRight", "EyeWideRight", "JawForward", "JawLeft", "JawRight", "JawOpen", "MouthClose", "MouthFunnel",
      "MouthPucker", "MouthLeft", "MouthRight", "MouthSmileLeft", "MouthSmileRight", "MouthFrownLeft",
      "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft", "MouthStretchRight",
      "MouthRollLower", "MouthRollUpper", "MouthShrugLower", "MouthShrugUpper", "MouthPressLeft", "MouthPressRight",
      "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft", "MouthUpperUpRight", "BrowDownLeft",
      "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft",
      "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight", "TongueOut", "HeadYaw", "HeadPitch", "HeadRoll",
      "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw", "RightEyePitch", "RightEyeRoll"};
  return names;
}

namespace {

class Reader {
 public:
  explicit Reader(std::string_view data) : data_(data) {}
  std::size_t at() const { return at_; }
  bool u8(std::uint8_t& v) {
    if (data_.size() - at_ < 1) return false;
    v = std::uint8_t(data_[at_++]);
    return true;
  }
  bool u32(std::uint32_t& v) {
    if (data_.size() - at_ < 4) return false;
    unsigned char b[4];
    std::memcpy(b, data_.data() + at_, 4);
    at_ += 4;
    v = std::uint32_t(b[0]) << 24 | std::uint32_t(b[1]) << 16 | std::uint32_t(b[2]) << 8 | b[3];
    return true;
  }
  bool f32(float& v) {
    std::uint32_t bits;
    if (!u32(bits)) return false;
    v = std::bit_cast<float>(bits);
    return true;
  }
  bool text(std::string& s, std::string* error, const char* what) {
    std::uint32_t n;
    const std::size_t start = at_;
    if (!u32(n)) return fail(error, start, std::string(what) + " length cut short");
    if (n > kLiveLinkMaxName) return fail(error, start, std::string(what) + " length " + std::to_string(n) + " > 256");
    if (data_.size() - at_ < n) return fail(error, at_, std::string(what) + " cut short");
    s.assign(data_.substr(at_, n));
    at_ += n;
    return true;
  }
  static bool fail(std::string* error, std::size_t at, const std::string& why) {
    *error = "byte " + std::to_string(at) + ": " + why;
    return false;
  }

 private:
  std::string_view data_;
  std::size_t at_ = 0;
};

void put32(std::string& out, std::uint32_t v) {
  const char b[4] = {char(v >> 24), char(v >> 16), char(v >> 8), char(v)};
  out.append(b, 4);
}

}  // namespace

bool parseLiveLink(std::string_view packet, LiveLinkFrame& out, std::string* error) {
  Reader r(packet);
  std::uint8_t version = 0, count = 0;
  if (!r.u8(version)) return Reader::fail(error, 0, "empty packet");
  if (version != kLiveLinkVersion)
    return Reader::fail(error, 0, "packet version " + std::to_string(version) + " (only 6 is known)");
  if (!r.text(out.deviceId, error, "device id") || !r.text(out.subject, error, "subject name")) return false;
  std::uint32_t frame, fps, den;
  if (!r.u32(frame) || !r.f32(out.subframe) || !r.u32(fps) || !r.u32(den))
    return Reader::fail(error, r.at(), "frame time cut short");
  out.frame = std::int32_t(frame);
  out.fps = std::int32_t(fps);
  out.fpsDenominator = std::int32_t(den);
  if (!r.u8(count)) return Reader::fail(error, r.at(), "value count missing");
  if (count != kLiveLinkValues)
    return Reader::fail(error, r.at() - 1, "value count " + std::to_string(count) + " (expected 61)");
  for (std::size_t k = 0; k < kLiveLinkValues; ++k) {
    if (!r.f32(out.values[k])) return Reader::fail(error, r.at(), "values cut short at " + std::string(liveLinkNames()[k]));
    if (!std::isfinite(out.values[k]))
      return Reader::fail(error, r.at() - 4, std::string(liveLinkNames()[k]) + " is not a finite number");
  }
  if (r.at() != packet.size())
    return Reader::fail(error, r.at(), std::to_string(packet.size() - r.at()) + " unexpected bytes after the values");
  return true;
}

std::string encodeLiveLink(const LiveLinkFrame& f) {
  std::string out(1, char(kLiveLinkVersion));
  put32(out, std::uint32_t(f.deviceId.size()));
  out += f.deviceId;
  put32(out, std::uint32_t(f.subject.size()));
  out += f.subject;
  put32(out, std::uint32_t(f.frame));
  put32(out, std::bit_cast<std::uint32_t>(f.subframe));
  put32(out, std::uint32_t(f.fps));
  put32(out, std::uint32_t(f.fpsDenominator));
  out += char(kLiveLinkValues);
  for (float v : f.values) put32(out, std::bit_cast<std::uint32_t>(v));
  return out;
}

}  // namespace facsrig::plugins::livelink
