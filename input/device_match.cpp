// Which mapping a device gets: the most specific one that matches.
#include <cctype>
#include <cstdio>

#include "input/mapping.hpp"

namespace facsrig::input {

std::string_view deviceKindName(DeviceKind k) { return k == DeviceKind::Gamepad ? "gamepad" : "hid"; }

std::string vidPidString(std::uint16_t vid, std::uint16_t pid) {
  char b[16];
  std::snprintf(b, sizeof b, "%04x:%04x", vid, pid);
  return b;
}

bool globMatch(std::string_view pat, std::string_view s) {
  // Iterative * / ? matching with backtracking to the last star.
  std::size_t pi = 0, si = 0, star = std::string_view::npos, mark = 0;
  auto eq = [](char a, char b) { return std::tolower((unsigned char)a) == std::tolower((unsigned char)b); };
  while (si < s.size()) {
    if (pi < pat.size() && (pat[pi] == '?' || (pat[pi] != '*' && eq(pat[pi], s[si])))) {
      ++pi;
      ++si;
    } else if (pi < pat.size() && pat[pi] == '*') {
      star = pi++;
      mark = si;
    } else if (star != std::string_view::npos) {
      pi = star + 1;
      si = ++mark;
    } else {
      return false;
    }
  }
  while (pi < pat.size() && pat[pi] == '*') ++pi;
  return pi == pat.size();
}

bool DeviceMatch::matches(DeviceKind kind, const DeviceInfo& d) const {
  if (kind != d.kind) return false;
  if (vendorId && *vendorId != d.vendorId) return false;
  if (productId && *productId != d.productId) return false;
  if (usagePage && *usagePage != d.usagePage) return false;
  if (usage && *usage != d.usage) return false;
  if (!name.empty() && !globMatch(name, d.name)) return false;
  if (!guid.empty() && !globMatch(guid, d.guid)) return false;
  if (!serial.empty() && serial != d.serial) return false;
  return true;  // anyGamepad: the kind check above is all it asks
}

int DeviceMatch::specificity() const {
  int s = 0;
  if (!guid.empty()) s += 16;
  if (vendorId) s += 4;
  if (productId) s += 4;
  if (!serial.empty()) s += 2;
  if (usagePage) s += 1;
  if (usage) s += 1;
  if (!name.empty()) s += 2;
  return s;
}

const Mapping* findMapping(std::span<const Mapping> mappings, const DeviceInfo& d) {
  const Mapping* best = nullptr;
  for (const Mapping& m : mappings)
    if (m.matches(d) && (!best || m.match.specificity() > best->match.specificity())) best = &m;
  return best;  // ties: the first given wins (--mapping files come before the shipped default)
}

}  // namespace facsrig::input
