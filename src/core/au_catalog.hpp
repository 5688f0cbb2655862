// The FACS Action Unit catalog and the engine's channels.
//
// A channel is one independently animated intensity: midline AUs have one
// (AU26), lateral AUs have a left and a right channel (AU12L, AU12R). The
// engine stores state per channel, indexed by ChannelId.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace facsrig::core {

enum class AuRegion : std::uint8_t { UpperFace, LowerFace, Eyelids, Head, Eyes };

struct AuInfo {
  int code;               // FACS number, e.g. 12
  std::string_view name;  // FACS name, e.g. "Lip Corner Puller"
  bool lateral;           // has separate left/right channels
  AuRegion region;
};

enum class Side : std::uint8_t { Both, Left, Right };

using ChannelId = std::uint16_t;

struct Channel {
  ChannelId id;
  int code;
  Side side;          // Both for midline channels
  std::string name;   // "AU12L", "AU26"
};

// Every AU facsrig knows, in FACS order.
std::span<const AuInfo> auCatalog();
const AuInfo* findAu(int code);

// Every channel, in catalog order (left before right); ids are indices.
std::span<const Channel> channels();
std::size_t channelCount();
const Channel& channel(ChannelId id);
std::optional<ChannelId> channelByName(std::string_view name);

// Resolves a key as written by users: "AU12" (both sides of a lateral AU, or
// the single channel of a midline one), "AU12L"/"AU12R", "au12", "AU06".
// Returns the channels it addresses, or nothing for an unknown key.
std::optional<std::vector<ChannelId>> resolveAuKey(std::string_view key);

}  // namespace facsrig::core
