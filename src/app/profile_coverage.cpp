#include "app/profile_coverage.hpp"

namespace facsrig::app {

bool isGenericProfile(const std::string& spec) { return spec == "arkit" || spec == "openfacs"; }

ProfileCoverage profileCoverage(const render::PoseBinding& binding, const core::RigProfile& profile) {
  ProfileCoverage c;
  const auto& nodes = profile.nodeNames();
  for (std::size_t ch = 0; ch < core::channelCount(); ++ch) {
    const auto& m = profile.mapping(core::ChannelId(ch));
    if (!m) continue;
    std::size_t total = 0, bound = 0;
    for (const auto& [t, _] : m->targets) {
      ++total;
      bound += binding.targetBound(t);
    }
    auto nodeBound = [&](const std::string& name) {
      for (std::size_t i = 0; i < nodes.size(); ++i)
        if (nodes[i] == name) return binding.nodeBound(i);
      return false;
    };
    for (const auto& r : m->rotate) ++total, bound += nodeBound(r.node);
    for (const auto& t : m->translate) ++total, bound += nodeBound(t.node);
    if (total == 0 || bound == total) {
      ++c.driven;
    } else if (bound > 0) {
      ++c.partly;
    } else {
      ++c.notDriven;
      c.notDrivenNames.push_back(core::channel(core::ChannelId(ch)).name);
    }
  }
  return c;
}

std::string coverageSummary(const ProfileCoverage& c, const std::string& profileName, const std::string& modelName) {
  std::string s = "profile " + profileName + " on " + modelName + ": " + std::to_string(c.driven) + " AU channels driven, " +
                  std::to_string(c.partly) + " partly, " + std::to_string(c.notDriven) + " not driven";
  if (!c.notDrivenNames.empty()) {
    s += " (";
    for (std::size_t i = 0; i < c.notDrivenNames.size() && i < 12; ++i) s += (i ? " " : "") + c.notDrivenNames[i];
    if (c.notDrivenNames.size() > 12) s += " ...";
    s += ")";
  }
  return s;
}

std::string bindingProblemsMessage(const std::vector<std::string>& problems) {
  constexpr std::size_t kShown = 5;
  std::string s;
  for (std::size_t i = 0; i < problems.size() && i < kShown; ++i) s += (i ? "\n" : "") + problems[i];
  if (problems.size() > kShown) s += "\n... and " + std::to_string(problems.size() - kShown) + " more";
  s += "\n" + std::to_string(problems.size()) + " profile target(s) or node(s) are not in the model; "
       "--allow-missing renders without them (`facsrig inspect MODEL --profile P` lists them all)";
  return s;
}

std::string nothingBoundMessage(const std::vector<std::string>& problems, const std::string& profileName,
                                const std::string& modelName) {
  std::string s;
  for (const auto& p : problems) s += p + "\n";
  return s + "profile " + profileName + " drives nothing on " + modelName +
         ": none of its morph targets or nodes are in the model; is it the right profile? (`facsrig inspect " + modelName + "`)";
}

}  // namespace facsrig::app
