#include "app/help_text.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>
#include <map>

namespace facsrig::app {

std::string docPage(const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "doc" / "facsrig" / name;
    if (fs::exists(installed, ec)) return installed.string();
  }
  return "docs/" + name + " (in the source tree)";
}

namespace {

struct Help {
  const char* examples;
  const char* doc;
};

const std::map<std::string, Help>& helps() {
  static const std::map<std::string, Help> h{
      {"", {"  facsrig --headless --listen 127.0.0.1:5000\n"
            "  facsrig --mapping my-box.json --record take.csv\n"
            "  clients/facsrig.sh '{\"cmd\":\"set\",\"aus\":{\"AU12\":3}}'",
            "api.md"}},
      {"render", {"  facsrig render --aus AU1=3,AU2=3,AU5=3,AU26=3 --out surprise.png\n"
                  "  facsrig render --openface take.csv --frames 60 --out frames/\n"
                  "  facsrig render --timeline examples/surprise_then_smile.csv --video smile.mp4",
                  "rendering.md"}},
      {"inspect", {"  facsrig inspect character.glb --profile arkit", "profile-format.md"}},
      {"bench", {"  facsrig bench --size 1280x720 --aa fxaa --frames 100", "rendering.md"}},
      {"play", {"  facsrig play examples/surprise_then_smile.csv --headless --record out.csv\n"
                "  facsrig play --openface take.csv --hold",
                "sessions.md"}},
      {"heatmap", {"  facsrig heatmap take.csv --out take.png\n"
                   "  facsrig heatmap a.csv b.csv --out compare.png",
                   "sessions.md"}},
      {"devices", {"  facsrig devices --mapping my-box.json", "mappings.md"}},
      {"hid-learn", {"  facsrig hid-learn 16c0:05df -o my-box.json", "mappings.md"}},
      {"check", {"  facsrig check my-box.json\n"
                 "  facsrig check assets/profiles/arkit.json take.csv character.glb",
                 "mappings.md"}},
  };
  return h;
}

std::string footer(const Help& h) {
  return std::string("Examples:\n") + h.examples + "\n\nDocumentation: " + docPage(h.doc);
}

}  // namespace

void addHelpFooters(CLI::App& app) {
  for (const auto& [name, h] : helps()) {
    if (name.empty()) {
      app.footer(footer(h) + "\nEach command has its own help: facsrig COMMAND --help");
      continue;
    }
    try {
      app.get_subcommand(name)->footer(footer(h));
    } catch (const CLI::OptionNotFound&) {
      // a command not built into this binary
    }
  }
}

}  // namespace facsrig::app
