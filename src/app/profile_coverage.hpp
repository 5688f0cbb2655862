// How much of a rig profile a model can show: per AU channel, whether all,
// some or none of its morph targets and nodes are in the model. The generic
// bundled profiles (arkit, openfacs) are meant for characters that have only
// some of their shapes, so for them this one line replaces the per-target
// errors; for any other profile the errors stand and hint --allow-missing.
#pragma once

#include <string>
#include <vector>

#include "render/pose_binding.hpp"

namespace facsrig::app {

struct ProfileCoverage {
  std::size_t driven = 0, partly = 0, notDriven = 0;
  std::vector<std::string> notDrivenNames;  // channel names, for the summary
  // None of the profile is in the model: the wrong profile, not a partial character.
  bool nothing() const { return driven == 0 && partly == 0; }
};

ProfileCoverage profileCoverage(const render::PoseBinding& binding, const core::RigProfile& profile);
// "profile arkit on x.glb: 24 AU channels driven, 3 partly, 28 not driven (AU9L AU9R ...)"
std::string coverageSummary(const ProfileCoverage& c, const std::string& profileName, const std::string& modelName);
// A built-in generic profile name as given to --profile ("arkit", "openfacs").
bool isGenericProfile(const std::string& spec);
// The binding problems as one message: the first few, a count, and the --allow-missing hint.
std::string bindingProblemsMessage(const std::vector<std::string>& problems);
// For a generic profile none of whose targets the model has: every problem
// (the names it expects) and the question whether it is the right profile.
std::string nothingBoundMessage(const std::vector<std::string>& problems, const std::string& profileName,
                                const std::string& modelName);

}  // namespace facsrig::app
