// Named limits of every external input, in one place so the parsers, the docs
// and the tests agree. Each is a bound past which input is refused with a
// message, never a silent clamp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace facsrig::core {

// Timed envelopes (onset, apex, offset), in seconds: an hour.
inline constexpr double kMaxEnvelopeSeconds = 3600.0;
inline constexpr std::string_view kEnvelopeSecondsRule = "seconds in [0, 3600]";
// Times in timelines, OpenFace CSVs and device replays: a week; anything
// longer is a unit mistake (and `play` would run for ever).
inline constexpr double kMaxTimelineSeconds = 86400.0 * 7;
inline constexpr std::string_view kTimelineSecondsRule = "seconds in [0, 604800]";

// One UDP datagram, and how deep its JSON may nest (commands nest 2 levels).
inline constexpr std::size_t kMaxDatagramBytes = 65536;
inline constexpr int kMaxDatagramDepth = 8;
// JSON files (profiles, mappings, timelines, glTF): deep enough for any real file.
inline constexpr int kMaxFileJsonDepth = 64;

// File sizes, per kind of input (see readInputFile).
inline constexpr std::uint64_t kMaxTimelineBytes = std::uint64_t(256) << 20;
inline constexpr std::uint64_t kMaxOpenFaceBytes = std::uint64_t(1) << 30;
inline constexpr std::uint64_t kMaxProfileBytes = std::uint64_t(16) << 20;
inline constexpr std::uint64_t kMaxMappingBytes = std::uint64_t(16) << 20;
inline constexpr std::uint64_t kMaxReplayBytes = std::uint64_t(256) << 20;

// Activation maps simulate the whole timeline and keep every cell (AU rows x
// time columns): a long timeline at a high rate is refused, not simulated for
// minutes into gigabytes. Four hours at 30 columns/s and 18 AUs fit.
inline constexpr double kMaxMapSeconds = 4 * 3600.0;
inline constexpr std::uint64_t kMaxMapCells = std::uint64_t(8) << 20;

}  // namespace facsrig::core
