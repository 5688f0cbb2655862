#include "plugins/panel/file_listing.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace facsrig::plugins::panel {
namespace fs = std::filesystem;

namespace {

bool passes(const fs::path& p, const std::vector<std::string>& extensions) {
  if (extensions.empty()) return true;
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return std::find(extensions.begin(), extensions.end(), ext) != extensions.end();
}

}  // namespace

FileListing listDirectory(const std::string& directory, const std::vector<std::string>& extensions, std::size_t limit) {
  FileListing out;
  std::error_code ec;
  fs::path dir = fs::absolute(directory.empty() ? "." : directory, ec).lexically_normal();
  if (dir.has_filename() == false && dir != dir.root_path()) dir = dir.parent_path();  // "a/b/" -> "a/b"
  out.directory = dir.string();
  fs::directory_iterator it(dir, fs::directory_options::skip_permission_denied, ec);
  if (ec) {
    out.error = out.directory + ": " + ec.message();
    return out;
  }
  // Entries are read until the limit and a little beyond, so a huge
  // directory costs bounded work; what is shown is the sorted first part.
  std::size_t seen = 0;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) {
      out.error = out.directory + ": " + ec.message() + " (listing stopped)";
      break;
    }
    if (++seen > limit) {
      out.truncated = true;
      break;
    }
    const fs::directory_entry& e = *it;
    FileEntry f;
    f.name = e.path().filename().string();
    std::error_code typeError;
    f.directory = e.is_directory(typeError);  // follows links; a broken link is a file
    if (!f.directory && !passes(e.path(), extensions)) continue;
    if (!f.directory) f.size = e.file_size(typeError);
    if (typeError) f.size = 0;
    out.entries.push_back(std::move(f));
  }
  std::sort(out.entries.begin(), out.entries.end(), [](const FileEntry& a, const FileEntry& b) {
    return a.directory != b.directory ? a.directory : a.name < b.name;
  });
  return out;
}

}  // namespace facsrig::plugins::panel
