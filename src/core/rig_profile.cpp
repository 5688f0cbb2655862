#include "core/rig_profile.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

#include "core/intensity.hpp"
#include "core/input_file.hpp"
#include "core/strict_json.hpp"

namespace facsrig::core {

using nlohmann::json;

double IntensityCurve::operator()(double i) const {
  i = std::clamp(i, 0.0, kMaxIntensity);
  if (points.empty()) return i / kMaxIntensity;
  if (i <= points.front().first) return points.front().second;
  for (std::size_t k = 1; k < points.size(); ++k) {
    if (i <= points[k].first) {
      const auto [x0, y0] = points[k - 1];
      const auto [x1, y1] = points[k];
      return y0 + (y1 - y0) * (i - x0) / (x1 - x0);
    }
  }
  return points.back().second;
}

namespace {

bool idleChannelByName(std::string_view name, IdleChannel& out) {
  for (std::size_t i = 0; i < kIdleChannelCount; ++i) {
    if (idleChannelName(IdleChannel(i)) == name) {
      out = IdleChannel(i);
      return true;
    }
  }
  return false;
}

double finiteNumber(const json& v, const std::string& path) {
  if (!v.is_number() || v.is_boolean()) throw ParseError{path, std::string("must be a number, got ") + v.type_name()};
  const double d = v.get<double>();
  if (!std::isfinite(d)) throw ParseError{path, "must be finite"};
  return d;
}

const json& requireObject(const json& v, const std::string& path) {
  if (!v.is_object()) throw ParseError{path, std::string("must be an object, got ") + v.type_name()};
  return v;
}

glm::vec3 vec3(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() != 3) throw ParseError{path, "must be an array of 3 numbers"};
  return {float(finiteNumber(v[0], path + "/0")), float(finiteNumber(v[1], path + "/1")),
          float(finiteNumber(v[2], path + "/2"))};
}

IntensityCurve parseCurve(const json& v, const std::string& path) {
  if (!v.is_array() || v.size() < 2) throw ParseError{path, "must be an array of at least 2 [intensity, factor] points"};
  IntensityCurve c;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const std::string p = path + "/" + std::to_string(k);
    if (!v[k].is_array() || v[k].size() != 2) throw ParseError{p, "must be [intensity, factor]"};
    const double x = finiteNumber(v[k][0], p + "/0");
    const double y = finiteNumber(v[k][1], p + "/1");
    if (x < 0.0 || x > kMaxIntensity) throw ParseError{p + "/0", "intensity must be in 0-5"};
    if (!c.points.empty() && x <= c.points.back().first) throw ParseError{p + "/0", "intensities must increase strictly"};
    c.points.emplace_back(x, y);
  }
  return c;
}

}  // namespace

class ProfileParser {
 public:
  explicit ProfileParser(RigProfile& p) : p_(p) {}

  std::size_t targetIndex(const std::string& name, const std::string& path) {
    auto it = std::find(p_.targets_.begin(), p_.targets_.end(), name);
    if (it != p_.targets_.end()) return std::size_t(it - p_.targets_.begin());
    p_.targets_.push_back(name);
    p_.targetPath_.push_back(path);
    p_.ranges_.emplace_back(0.0, 1.0);
    return p_.targets_.size() - 1;
  }

  void node(const std::string& name, const std::string& path) {
    if (std::find(p_.nodes_.begin(), p_.nodes_.end(), name) == p_.nodes_.end()) {
      p_.nodes_.push_back(name);
      p_.nodePath_.push_back(path);
    }
  }

  void targets(const json& v, const std::string& path, std::vector<std::pair<std::size_t, double>>& out) {
    requireObject(v, path);
    for (const auto& [name, w] : v.items()) {
      const std::string p = jsonPath(path, name);
      if (name.empty()) throw ParseError{p, "target name is empty"};
      out.emplace_back(targetIndex(name, p), finiteNumber(w, p));
    }
  }

  // Walks an array of {"node": ..., ...} objects, checking keys and the node name.
  template <class Fn>
  void forEachNodeEntry(const json& val, const std::string& p, std::initializer_list<const char*> keys, Fn fn) {
    if (!val.is_array()) throw ParseError{p, "must be an array"};
    for (std::size_t k = 0; k < val.size(); ++k) {
      const std::string q = p + "/" + std::to_string(k);
      const json& r = requireObject(val[k], q);
      for (const auto& item : r.items()) {
        const std::string& rk = item.key();  // a plain name: clang 14 cannot capture structured bindings
        if (std::find_if(keys.begin(), keys.end(), [&](const char* key) { return rk == key; }) == keys.end()) {
          std::string expected;
          for (const char* key : keys) expected += std::string(expected.empty() ? "" : ", ") + key;
          throw ParseError{jsonPath(q, rk), "unknown key (expected " + expected + ")"};
        }
      }
      if (!r.contains("node")) throw ParseError{q, "missing \"node\""};
      if (!r["node"].is_string() || r["node"].get_ref<const std::string&>().empty())
        throw ParseError{q + "/node", "must be a node name"};
      const std::string name = r["node"].get<std::string>();
      node(name, q + "/node");
      fn(r, q, name);
    }
  }

  ChannelMapping mapping(const json& v, const std::string& path, bool idle) {
    requireObject(v, path);
    ChannelMapping m;
    for (const auto& [key, val] : v.items()) {
      const std::string p = jsonPath(path, key);
      if (key == "targets") {
        targets(val, p, m.targets);
      } else if (key == "negative" && idle) {
        targets(val, p, m.negative);
        m.hasNegative = true;
      } else if (key == "center" && idle) {
        m.center = finiteNumber(val, p);
      } else if (key == "curve" && !idle) {
        m.curve = parseCurve(val, p);
      } else if (key == "rotate") {
        forEachNodeEntry(val, p, {"node", "axis", "degrees"}, [&](const json& r, const std::string& q, const std::string& node) {
          NodeRotation rot;
          rot.node = node;
          if (r.contains("axis")) {
            rot.axis = vec3(r["axis"], q + "/axis");
            if (glm::length(rot.axis) < 1e-6f) throw ParseError{q + "/axis", "must not be zero"};
            rot.axis = glm::normalize(rot.axis);
          }
          if (r.contains("degrees")) rot.degrees = finiteNumber(r["degrees"], q + "/degrees");
          m.rotate.push_back(rot);
        });
      } else if (key == "translate") {
        forEachNodeEntry(val, p, {"node", "offset"}, [&](const json& r, const std::string& q, const std::string& node) {
          NodeTranslation tr;
          tr.node = node;
          if (r.contains("offset")) tr.offset = vec3(r["offset"], q + "/offset");
          m.translate.push_back(tr);
        });
      } else {
        throw ParseError{p, idle ? "unknown key (expected targets, negative, center, rotate, translate)"
                                   : "unknown key (expected targets, rotate, translate, curve)"};
      }
    }
    return m;
  }

  void parse(const json& root) {
    requireObject(root, "");
    if (!root.contains("format")) throw ParseError{"/format", "missing (expected \"facsrig-profile/1\")"};
    if (root["format"] != "facsrig-profile/1") throw ParseError{"/format", "must be \"facsrig-profile/1\""};
    p_.channels_.assign(channelCount(), std::nullopt);
    // Ranges first, so they apply whatever the key order.
    std::map<std::string, std::pair<double, double>> ranges;
    if (root.contains("ranges")) {
      for (const auto& [name, r] : requireObject(root["ranges"], "/ranges").items()) {
        const std::string p = jsonPath("/ranges", name);
        if (!r.is_array() || r.size() != 2) throw ParseError{p, "must be [min, max]"};
        const double lo = finiteNumber(r[0], p + "/0"), hi = finiteNumber(r[1], p + "/1");
        if (lo > hi) throw ParseError{p, "min is greater than max"};
        ranges[name] = {lo, hi};
      }
    }
    bool anyChannel = false;
    for (const auto& [key, val] : root.items()) {
      if (key == "format" || key == "ranges") continue;
      if (key == "name") {
        if (!val.is_string()) throw ParseError{"/name", "must be a string"};
        p_.name_ = val.get<std::string>();
      } else if (key == "curve") {
        p_.curve_ = parseCurve(val, "/curve");
      } else if (key == "channels") {
        for (const auto& [au, m] : requireObject(val, "/channels").items()) {
          const std::string p = jsonPath("/channels", au);
          auto ids = resolveAuKey(au);
          if (!ids) throw ParseError{p, "unknown AU channel (expected e.g. AU12, AU12L, AU26)"};
          ChannelMapping cm = mapping(m, p, false);
          for (ChannelId id : *ids) {
            if (p_.channels_[id]) throw ParseError{p, channel(id).name + " is mapped twice"};
            p_.channels_[id] = cm;
          }
          anyChannel = true;
        }
      } else if (key == "idle") {
        for (const auto& [name, m] : requireObject(val, "/idle").items()) {
          const std::string p = jsonPath("/idle", name);
          IdleChannel c;
          if (!idleChannelByName(name, c))
            throw ParseError{p, "unknown idle channel (expected mouth_L, mouth_R, eyelid_L, eyelid_R, neck_twist, neck_tilt)"};
          p_.idle_[std::size_t(c)] = mapping(m, p, true);
        }
      } else {
        throw ParseError{jsonPath("", key), "unknown key (expected format, name, curve, ranges, channels, idle)"};
      }
    }
    if (!anyChannel) throw ParseError{"/channels", "a profile must map at least one AU channel"};
    for (const auto& [name, r] : ranges) {
      auto it = std::find(p_.targets_.begin(), p_.targets_.end(), name);
      if (it == p_.targets_.end()) throw ParseError{jsonPath("/ranges", name), "range for a target no channel drives"};
      p_.ranges_[std::size_t(it - p_.targets_.begin())] = r;
    }
  }

 private:
  RigProfile& p_;
};

std::variant<RigProfile, std::string> RigProfile::parse(std::string_view text, const std::string& source) {
  json root;
  std::string error;
  if (!parseJson(text, root, &error)) return source + ": " + error;
  RigProfile p;
  p.source_ = source;
  try {
    ProfileParser(p).parse(root);
  } catch (const ParseError& e) {
    return source + ": " + e.what();
  }
  return p;
}

std::variant<RigProfile, std::string> RigProfile::load(const std::string& path) {
  std::string error;
  auto text = readInputFile(path, kMaxProfileBytes, "a rig profile", &error);
  if (!text) return error;
  return parse(*text, path);
}

RigProfile RigProfile::permissive() {
  RigProfile p;
  p.name_ = "permissive (no face)";
  p.source_ = "<built-in>";
  p.permissive_ = true;
  p.channels_.assign(channelCount(), std::nullopt);
  return p;
}

std::vector<std::string> RigProfile::checkModel(const std::set<std::string>& modelTargets,
                                                const std::set<std::string>& modelNodes,
                                                const std::string& modelName) const {
  std::vector<std::string> errors;
  for (std::size_t i = 0; i < targets_.size(); ++i)
    if (!modelTargets.count(targets_[i]))
      errors.push_back(source_ + ": " + targetPath_[i] + ": morph target \"" + targets_[i] + "\" not in model " + modelName);
  for (std::size_t i = 0; i < nodes_.size(); ++i)
    if (!modelNodes.count(nodes_[i]))
      errors.push_back(source_ + ": " + nodePath_[i] + ": node \"" + nodes_[i] + "\" not in model " + modelName);
  return errors;
}

std::vector<bool> RigProfile::supportedChannels() const {
  std::vector<bool> s(channelCount());
  for (ChannelId c = 0; c < channelCount(); ++c) s[c] = supports(c);
  return s;
}

RigPose RigProfile::evaluate(const FaceState& state) const {
  RigPose pose;
  evaluate(state, pose);
  return pose;
}

namespace {
void applyTransforms(const ChannelMapping& m, double factor, const std::vector<std::string>& nodes,
                     std::vector<NodePose>& out) {
  for (const NodeRotation& r : m.rotate) {
    const auto idx = std::size_t(std::find(nodes.begin(), nodes.end(), r.node) - nodes.begin());
    const float angle = float(glm::radians(r.degrees * factor));
    out[idx].rotation = glm::normalize(out[idx].rotation * glm::angleAxis(angle, r.axis));
  }
  for (const NodeTranslation& t : m.translate) {
    const auto idx = std::size_t(std::find(nodes.begin(), nodes.end(), t.node) - nodes.begin());
    out[idx].translation += t.offset * float(factor);
  }
}
}  // namespace

void RigProfile::evaluate(const FaceState& state, RigPose& out) const {
  std::vector<double> sum(targets_.size(), 0.0);
  out.nodes.resize(nodes_.size());
  for (std::size_t i = 0; i < nodes_.size(); ++i) out.nodes[i] = NodePose{nodes_[i], {1, 0, 0, 0}, {0, 0, 0}};
  if (!permissive_) {
    for (ChannelId c = 0; c < channels_.size() && c < state.output.size(); ++c) {
      const auto& m = channels_[c];
      const double i = state.output[c];
      if (!m || i <= 0.0) continue;
      const double factor = m->curve ? (*m->curve)(i) : curve_(i);
      for (const auto& [t, w] : m->targets) sum[t] += w * factor;
      applyTransforms(*m, factor, nodes_, out.nodes);
    }
    for (std::size_t k = 0; k < kIdleChannelCount; ++k) {
      const auto& m = idle_[k];
      if (!m) continue;
      const double v = (state.idleValue[k] - m->center) * state.idleGain[std::size_t(behaviourOf(IdleChannel(k)))];
      if (v == 0.0) continue;
      if (v < 0.0 && m->hasNegative) {
        for (const auto& [t, w] : m->negative) sum[t] += w * -v;
      } else {
        for (const auto& [t, w] : m->targets) sum[t] += w * v;
      }
      applyTransforms(*m, v, nodes_, out.nodes);
    }
  }
  out.weights.resize(targets_.size());
  for (std::size_t t = 0; t < targets_.size(); ++t)
    out.weights[t] = float(std::clamp(sum[t], ranges_[t].first, ranges_[t].second));
}

}  // namespace facsrig::core
