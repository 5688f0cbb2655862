// One directory as the panel's file browser shows it: sub-directories first,
// then the files whose extension passes the filter, each sorted by name. The
// listing is bounded (a directory of a million files costs a bounded read and
// says it was cut) and never throws: an unreadable or missing directory is a
// message naming it. Runs on the main thread, never on the simulation's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace facsrig::plugins::panel {

struct FileEntry {
  std::string name;  // the file name, no directory
  bool directory = false;
  std::uintmax_t size = 0;  // bytes (files)
};

struct FileListing {
  std::string directory;  // absolute, normalised
  std::vector<FileEntry> entries;
  bool truncated = false;  // more than the limit were there
  std::string error;       // empty when the directory was read
};

inline constexpr std::size_t kMaxListedEntries = 1000;

// `extensions` like {".csv", ".json"} (case-insensitive); empty lists every file.
FileListing listDirectory(const std::string& directory, const std::vector<std::string>& extensions,
                          std::size_t limit = kMaxListedEntries);

}  // namespace facsrig::plugins::panel
