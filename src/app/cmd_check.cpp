// `facsrig check FILE...`: validates the files facsrig reads - device
// mappings, rig profiles, timelines, OpenFace CSVs, device replays and glTF
// models - with the loaders (and so the messages) the commands use, without
// starting anything. The way to try a mapping before plugging the device in.
#include <CLI/CLI.hpp>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.hpp"
#include "model/gltf_loader.hpp"
#include "core/strict_json.hpp"
#include "input/mapping.hpp"
#include "input/mapping_engine.hpp"
#include "session/openface.hpp"
#include "render/pose_binding.hpp"
#include "app/profile_coverage.hpp"
#include "devices/replay_source.hpp"
#include "runtime/run_options.hpp"
#include "session/timeline.hpp"

namespace facsrig::app {
namespace {

enum class Kind { Mapping, Profile, Timeline, OpenFace, Replay, Model, Unknown };

const char* kindName(Kind k) {
  switch (k) {
    case Kind::Mapping: return "mapping";
    case Kind::Profile: return "profile";
    case Kind::Timeline: return "timeline";
    case Kind::OpenFace: return "openface";
    case Kind::Replay: return "replay";
    case Kind::Model: return "model";
    case Kind::Unknown: break;
  }
  return "unknown";
}

struct CheckSettings {
  std::vector<std::string> files;
  std::string kind;     // forced kind, empty: detect
  std::string profile;  // for timelines, mappings and models: the face checked against
  bool quiet = false;
};

struct Outcome {
  bool ok = false;
  std::string message;               // the summary (ok) or the error
  std::vector<std::string> notes;    // warnings the commands would print too
};

// The whole file, or false with "path: cannot open file: reason".
bool readFile(const std::string& path, std::string& out, std::string* error) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    *error = path + ": is a directory, not a file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open file: " + std::strerror(errno);
    return false;
  }
  std::ostringstream s;
  s << in.rdbuf();
  out = s.str();
  return true;
}

std::string lowerExtension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// From the content first (a JSON object's keys, a CSV's header), the
// extension where the content does not say (a JSON file too broken to parse).
Kind detect(const std::string& path, const std::string& text) {
  const std::string ext = lowerExtension(path);
  if (text.rfind("glTF", 0) == 0 || ext == ".glb") return Kind::Model;
  const auto first = text.find_first_not_of(" \t\r\n");
  const bool jsonish = first != std::string::npos && text[first] == '{';
  if (jsonish) {
    nlohmann::json j;
    std::string err;
    if (core::parseJson(text, j, &err) && j.is_object()) {
      if (j.contains("facsrig_mapping")) return Kind::Mapping;
      if (j.contains("rows")) return Kind::Timeline;
      if (j.contains("asset")) return Kind::Model;  // a .gltf
      if (j.contains("channels") || j.contains("format")) return Kind::Profile;
      if (j.contains("t") && j.contains("device")) return Kind::Replay;  // a one-line replay
      return Kind::Unknown;
    }
    // Several JSON objects, one a line: a replay.
    const std::string line = text.substr(first, text.find('\n', first) - first);
    if (core::parseJson(line, j, &err) && j.is_object() && (j.contains("t") || j.contains("device"))) return Kind::Replay;
    if (ext == ".jsonl") return Kind::Replay;
    if (ext == ".gltf") return Kind::Model;
    if (text.find("\"facsrig_mapping\"") != std::string::npos) return Kind::Mapping;
    if (text.find("\"rows\"") != std::string::npos) return Kind::Timeline;
    if (text.find("\"channels\"") != std::string::npos) return Kind::Profile;
    return Kind::Unknown;
  }
  if (ext == ".jsonl") return Kind::Replay;
  if (ext == ".gltf") return Kind::Model;
  if (session::looksLikeOpenFace(text)) return Kind::OpenFace;
  if (ext == ".csv" || ext == ".txt" || text.find("time") != std::string::npos) return Kind::Timeline;
  return Kind::Unknown;
}

std::string seconds(double s) {
  std::ostringstream o;
  o << s << " s";
  return o.str();
}

class Checker {
 public:
  explicit Checker(const CheckSettings& s) : s_(s) {}

  Outcome check(const std::string& path) {
    Outcome o;
    std::string text, error;
    if (!readFile(path, text, &error)) {
      o.message = error;
      return o;
    }
    Kind kind = Kind::Unknown;
    if (!s_.kind.empty()) {
      for (Kind k : {Kind::Mapping, Kind::Profile, Kind::Timeline, Kind::OpenFace, Kind::Replay, Kind::Model})
        if (s_.kind == kindName(k)) kind = k;
    } else {
      kind = detect(path, text);
    }
    switch (kind) {
      case Kind::Mapping: return mapping(path, text);
      case Kind::Profile: return profile(path);
      case Kind::Timeline: return timeline(path);
      case Kind::OpenFace: return openface(path);
      case Kind::Replay: return replay(path, text);
      case Kind::Model: return model(path);
      case Kind::Unknown: break;
    }
    o.message = path +
                ": cannot tell what kind of file this is (a mapping has \"facsrig_mapping\", a profile \"channels\", "
                "a JSON timeline \"rows\", a CSV timeline a time column, an OpenFace CSV AUxx_r columns); "
                "give --kind mapping|profile|timeline|openface|replay|model";
    return o;
  }

 private:
  // The face files are checked against: --profile, else the bundled head's.
  const core::RigProfile* face(Outcome& o) {
    if (!faceLoaded_) {
      faceLoaded_ = true;
      auto p = runtime::loadProfile(s_.profile);
      if (auto* e = std::get_if<std::string>(&p)) faceError_ = *e;
      else face_ = std::make_unique<core::RigProfile>(std::get<core::RigProfile>(std::move(p)));
    }
    if (!face_) o.notes.push_back("not checked against a face: " + faceError_);
    return face_.get();
  }

  Outcome mapping(const std::string& path, const std::string& text) {
    Outcome o;
    auto m = input::parseMapping(text, path);
    if (auto* e = std::get_if<std::string>(&m)) {
      o.message = *e;
      return o;
    }
    const input::Mapping& map = std::get<input::Mapping>(m);
    std::size_t bindings = 0;
    for (const input::Bank& b : map.banks) bindings += b.bindings.size() + b.wheels.size();
    o.ok = true;
    o.message = path + ": mapping \"" + map.name + "\" (" + std::string(deviceKindName(map.kind)) + ", " +
                std::to_string(map.banks.size()) + " bank(s), " + std::to_string(bindings) + " binding(s), " +
                std::to_string(map.actions.size()) + " global action(s))";
    if (const core::RigProfile* p = face(o)) {
      // The note the rig prints when the device is plugged in.
      core::AuController c(core::ControllerConfig{});
      c.setSupported(p->supportedChannels());
      const input::MappingEngine engine(map, 100, 60);
      std::string missing;
      for (core::ChannelId ch : engine.unsupported(c)) missing += (missing.empty() ? "" : " ") + core::channel(ch).name;
      if (!missing.empty())
        o.notes.push_back("this face (" + p->source() + ") cannot show " + missing + " (mapping \"" + map.name +
                          "\"); those are skipped");
    }
    return o;
  }

  Outcome profile(const std::string& path) {
    Outcome o;
    auto p = core::RigProfile::load(path);
    if (auto* e = std::get_if<std::string>(&p)) {
      o.message = *e;
      return o;
    }
    const core::RigProfile& r = std::get<core::RigProfile>(p);
    std::size_t channels = 0;
    for (bool b : r.supportedChannels()) channels += b;
    o.ok = true;
    o.message = path + ": rig profile" + (r.name().empty() ? "" : " \"" + r.name() + "\"") + " (" + std::to_string(channels) +
                " AU channels, " + std::to_string(r.targetNames().size()) + " morph targets, " +
                std::to_string(r.nodeNames().size()) + " nodes)";
    return o;
  }

  Outcome timeline(const std::string& path) {
    Outcome o;
    std::vector<std::string> warnings;
    auto r = session::readTimelineFile(path, &warnings);
    o.notes = warnings;
    if (auto* e = std::get_if<std::string>(&r)) {
      o.message = *e;
      return o;
    }
    const session::Timeline& t = std::get<session::Timeline>(r);
    if (const core::RigProfile* p = face(o)) {
      core::AuController c(core::ControllerConfig{});
      c.setSupported(p->supportedChannels());
      if (std::string err = checkTimeline(t, c); !err.empty()) {
        o.message = err + " (checked against " + p->source() + "; --profile checks against another face)";
        return o;
      }
    }
    o.ok = true;
    o.message = path + ": timeline (" + std::to_string(t.rows.size()) + " rows, " + seconds(t.duration()) + ")";
    return o;
  }

  Outcome openface(const std::string& path) {
    Outcome o;
    session::OpenFaceStats st;
    std::vector<std::string> warnings;
    auto r = readOpenFace(path, session::OpenFaceOptions{}, &st, &warnings);
    o.notes = warnings;
    if (auto* e = std::get_if<std::string>(&r)) {
      o.message = *e;
      return o;
    }
    session::Timeline& t = std::get<session::Timeline>(r);
    if (const core::RigProfile* p = face(o)) {
      core::AuController c(core::ControllerConfig{});
      c.setSupported(p->supportedChannels());
      for (const auto& n : dropUnsupported(t, c)) o.notes.push_back("the face does not show " + n + "; left out");
    }
    o.ok = true;
    o.message = path + ": OpenFace CSV (" + std::to_string(st.rows) + " frames, " + std::to_string(st.used) + " used, " +
                std::to_string(st.aus.size()) + " AU columns, " + seconds(t.duration()) + ")";
    return o;
  }

  Outcome replay(const std::string& path, const std::string& text) {
    Outcome o;
    auto r = devices::parseReplay(text, path);
    if (auto* e = std::get_if<std::string>(&r)) {
      o.message = *e;
      return o;
    }
    const auto& ev = std::get<std::vector<devices::TimedEvent>>(r);
    if (ev.empty()) {
      o.message = path + ": no events in the file";
      return o;
    }
    std::size_t devices = 0;
    for (const devices::TimedEvent& e : ev) devices += e.event.type == input::DeviceEvent::Type::Added;
    o.ok = true;
    o.message = path + ": device replay (" + std::to_string(ev.size()) + " events, " + std::to_string(devices) +
                " plug-in(s), " + seconds(ev.back().time) + ")";
    return o;
  }

  Outcome model(const std::string& path) {
    Outcome o;
    auto loaded = model::loadModel(path);
    if (auto* e = std::get_if<std::string>(&loaded)) {
      o.message = *e;
      return o;
    }
    const model::Model& m = std::get<model::Model>(loaded);
    std::size_t targets = 0;
    for (const auto& mesh : m.meshes) targets += mesh.targetNames.size();
    o.ok = true;
    o.message = path + ": glTF model (" + std::to_string(m.meshes.size()) + " meshes, " + std::to_string(targets) +
                " morph targets, " + std::to_string(m.nodes.size()) + " nodes)";
    if (s_.profile.empty()) return o;  // the bundled head's profile is for the bundled head
    const core::RigProfile* p = face(o);
    if (!p) {
      o.ok = false;
      o.message = o.notes.back();
      o.notes.pop_back();
      return o;
    }
    const render::PoseBinding binding(m, *p);
    if (!binding.problems().empty() && !isGenericProfile(s_.profile)) {
      o.ok = false;
      o.message = bindingProblemsMessage(binding.problems());
      return o;
    }
    const ProfileCoverage cov = profileCoverage(binding, *p);
    if (cov.nothing() && !binding.problems().empty()) {
      o.ok = false;
      o.message = nothingBoundMessage(binding.problems(), s_.profile, path);
      return o;
    }
    o.notes.push_back(coverageSummary(cov, s_.profile, path));
    return o;
  }

  const CheckSettings& s_;
  bool faceLoaded_ = false;
  std::unique_ptr<core::RigProfile> face_;
  std::string faceError_;
};

int runCheck(const CheckSettings& s) {
  Checker checker(s);
  std::size_t bad = 0;
  for (const std::string& f : s.files) {
    const Outcome o = checker.check(f);
    if (o.ok) {
      if (!s.quiet) std::cout << o.message << "\n";
    } else {
      ++bad;
      std::cerr << "facsrig check: " << o.message << "\n";
    }
    for (const std::string& n : o.notes) std::cerr << "facsrig check: note: " << n << "\n";
  }
  if (s.files.size() > 1)
    std::cout << s.files.size() << " files: " << s.files.size() - bad << " ok, " << bad << " with errors\n";
  return bad ? 1 : 0;
}

}  // namespace

CommandEntry addCheckCommand(CLI::App& app) {
  auto s = std::make_shared<CheckSettings>();
  CLI::App* sub = app.add_subcommand(
      "check", "Check mappings, rig profiles, timelines, OpenFace CSVs, device replays and glTF models; exit 0 when all are good");
  sub->add_option("FILE", s->files, "Files to check; the kind comes from the content (or the extension)")->required();
  sub->add_option("--kind", s->kind, "Check every FILE as this kind instead of detecting it")
      ->check(CLI::IsMember({"mapping", "profile", "timeline", "openface", "replay", "model"}));
  sub->add_option("--profile", s->profile,
                  "The face to check against: timelines' and mappings' AUs, a model's targets (path or arkit, openfacs; "
                  "default: the bundled head's)");
  sub->add_flag("-q,--quiet", s->quiet, "Print only problems");
  return {sub, [s] { return runCheck(*s); }};
}

}  // namespace facsrig::app
