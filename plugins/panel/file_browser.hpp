// The panel's file browser: pick a timeline or OpenFace CSV to open, or the
// directory a recording goes to, by clicking through directories instead of
// typing a path blindly. Drawn inside the panel (no modal window), listing
// read once per directory change (file_listing.hpp: bounded, never throws).
#pragma once

#include <optional>
#include <string>

#include "plugins/panel/file_listing.hpp"

namespace facsrig::plugins::panel {

class WidgetMap;

class FileBrowser {
 public:
  enum class Purpose { Open, RecordInto };
  void start(Purpose purpose, const std::string& directory);
  void cancel() { active_ = false; }
  bool active() const { return active_; }
  Purpose purpose() const { return purpose_; }
  const FileListing& listing() const { return listing_; }
  // Draws the browser; returns the choice once: a file (Open) or a directory (RecordInto).
  std::optional<std::string> draw(WidgetMap& widgets);

 private:
  void enter(const std::string& directory);

  bool active_ = false;
  Purpose purpose_ = Purpose::Open;
  bool allFiles_ = false;  // false: only .csv and .json
  FileListing listing_;
};

}  // namespace facsrig::plugins::panel
