#include "core/source_registry.hpp"

#include <algorithm>

namespace facsrig::core {

SourceRegistry::SourceRegistry() { names_.push_back("api"); }

SourceId SourceRegistry::registerSource(std::string_view name) {
  std::string clean(name.empty() ? std::string_view("unnamed") : name.substr(0, 200));
  for (char& ch : clean)
    if (static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f || ch == ',' || ch == '"') ch = '_';
  std::lock_guard lock(mutex_);
  const auto it = std::find(names_.begin(), names_.end(), clean);
  if (it != names_.end()) return SourceId(it - names_.begin());
  if (names_.size() + 1 >= kMaxSources) {
    if (names_.size() + 1 == kMaxSources) names_.push_back("other");
    return SourceId(kMaxSources - 1);
  }
  names_.push_back(std::move(clean));
  return SourceId(names_.size() - 1);
}

std::string SourceRegistry::name(SourceId id) const {
  std::lock_guard lock(mutex_);
  if (id < names_.size()) return names_[id];
  return "source#" + std::to_string(id);
}

std::size_t SourceRegistry::size() const {
  std::lock_guard lock(mutex_);
  return names_.size();
}

}  // namespace facsrig::core
