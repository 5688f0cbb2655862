// Live Link Face (Epic's iPhone app): `--livelink HOST:PORT` (the app's
// usual port 11111) takes its ARKit frames and head rotation as AUs;
// `--livelink-out HOST:PORT` sends the face as Live Link Face packets (subject
// "facsrig"), e.g. to Unreal's Live Link for a MetaHuman. docs/streams.md.
#pragma once

#include "runtime/plugin.hpp"

namespace facsrig::plugins::livelink {
std::unique_ptr<runtime::Plugin> makeLiveLinkPlugin();
}
