#include "core/au_catalog.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>

namespace facsrig::core {
namespace {

using R = AuRegion;
constexpr std::array kCatalog{
    AuInfo{1, "Inner Brow Raiser", true, R::UpperFace},
    AuInfo{2, "Outer Brow Raiser", true, R::UpperFace},
    AuInfo{4, "Brow Lowerer", true, R::UpperFace},
    AuInfo{5, "Upper Lid Raiser", true, R::UpperFace},
    AuInfo{6, "Cheek Raiser", true, R::UpperFace},
    AuInfo{7, "Lid Tightener", true, R::UpperFace},
    AuInfo{9, "Nose Wrinkler", true, R::LowerFace},
    AuInfo{10, "Upper Lip Raiser", true, R::LowerFace},
    AuInfo{11, "Nasolabial Deepener", true, R::LowerFace},
    AuInfo{12, "Lip Corner Puller", true, R::LowerFace},
    AuInfo{13, "Sharp Lip Puller", true, R::LowerFace},
    AuInfo{14, "Dimpler", true, R::LowerFace},
    AuInfo{15, "Lip Corner Depressor", true, R::LowerFace},
    AuInfo{16, "Lower Lip Depressor", true, R::LowerFace},
    AuInfo{17, "Chin Raiser", false, R::LowerFace},
    AuInfo{18, "Lip Pucker", false, R::LowerFace},
    AuInfo{20, "Lip Stretcher", true, R::LowerFace},
    AuInfo{22, "Lip Funneler", false, R::LowerFace},
    AuInfo{23, "Lip Tightener", false, R::LowerFace},
    AuInfo{24, "Lip Pressor", false, R::LowerFace},
    AuInfo{25, "Lips Part", false, R::LowerFace},
    AuInfo{26, "Jaw Drop", false, R::LowerFace},
    AuInfo{27, "Mouth Stretch", false, R::LowerFace},
    AuInfo{28, "Lip Suck", false, R::LowerFace},
    AuInfo{38, "Nostril Dilator", true, R::LowerFace},
    AuInfo{39, "Nostril Compressor", false, R::LowerFace},
    AuInfo{41, "Lid Droop", true, R::Eyelids},
    AuInfo{42, "Slit", true, R::Eyelids},
    AuInfo{43, "Eyes Closed", true, R::Eyelids},
    AuInfo{44, "Squint", true, R::Eyelids},
    AuInfo{45, "Blink", false, R::Eyelids},
    AuInfo{46, "Wink", true, R::Eyelids},
    AuInfo{51, "Head Turn Left", false, R::Head},
    AuInfo{52, "Head Turn Right", false, R::Head},
    AuInfo{53, "Head Up", false, R::Head},
    AuInfo{54, "Head Down", false, R::Head},
    AuInfo{55, "Head Tilt Left", false, R::Head},
    AuInfo{56, "Head Tilt Right", false, R::Head},
    AuInfo{57, "Head Forward", false, R::Head},
    AuInfo{58, "Head Back", false, R::Head},
    AuInfo{61, "Eyes Turn Left", false, R::Eyes},
    AuInfo{62, "Eyes Turn Right", false, R::Eyes},
    AuInfo{63, "Eyes Up", false, R::Eyes},
    AuInfo{64, "Eyes Down", false, R::Eyes},
};

std::vector<Channel> buildChannels() {
  std::vector<Channel> out;
  for (const AuInfo& au : kCatalog) {
    const std::string base = "AU" + std::to_string(au.code);
    if (au.lateral) {
      out.push_back({static_cast<ChannelId>(out.size()), au.code, Side::Left, base + "L"});
      out.push_back({static_cast<ChannelId>(out.size()), au.code, Side::Right, base + "R"});
    } else {
      out.push_back({static_cast<ChannelId>(out.size()), au.code, Side::Both, base});
    }
  }
  return out;
}

const std::vector<Channel>& channelTable() {
  static const std::vector<Channel> table = buildChannels();
  return table;
}

}  // namespace

std::span<const AuInfo> auCatalog() { return kCatalog; }

const AuInfo* findAu(int code) {
  auto it = std::find_if(kCatalog.begin(), kCatalog.end(),
                         [code](const AuInfo& a) { return a.code == code; });
  return it == kCatalog.end() ? nullptr : &*it;
}

std::span<const Channel> channels() { return channelTable(); }
std::size_t channelCount() { return channelTable().size(); }
const Channel& channel(ChannelId id) { return channelTable().at(id); }

std::optional<ChannelId> channelByName(std::string_view name) {
  auto ids = resolveAuKey(name);
  if (!ids || ids->size() != 1) return std::nullopt;
  return ids->front();
}

std::optional<std::vector<ChannelId>> resolveAuKey(std::string_view key) {
  if (key.size() < 3 || std::toupper(static_cast<unsigned char>(key[0])) != 'A' ||
      std::toupper(static_cast<unsigned char>(key[1])) != 'U')
    return std::nullopt;
  std::string_view rest = key.substr(2);
  Side side = Side::Both;
  if (!rest.empty()) {
    const char last = static_cast<char>(std::toupper(static_cast<unsigned char>(rest.back())));
    if (last == 'L' || last == 'R') {
      side = last == 'L' ? Side::Left : Side::Right;
      rest.remove_suffix(1);
    }
  }
  if (rest.empty() || rest.size() > 3) return std::nullopt;
  int code = 0;
  auto [ptr, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), code);
  if (ec != std::errc{} || ptr != rest.data() + rest.size()) return std::nullopt;
  const AuInfo* au = findAu(code);
  if (!au) return std::nullopt;
  if (!au->lateral && side != Side::Both) return std::nullopt;  // AU26L is not a thing
  std::vector<ChannelId> ids;
  for (const Channel& c : channelTable()) {
    if (c.code != code) continue;
    if (side == Side::Both || c.side == side) ids.push_back(c.id);
  }
  return ids;
}

}  // namespace facsrig::core
