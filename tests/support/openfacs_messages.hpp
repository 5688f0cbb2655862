// Datagrams as OpenFACS's own Python client sends them (json.dumps spacing),
// shared by tests and benchmarks.
#pragma once

namespace facsrig::test {

// Surprise: AU1, AU2, AU5, AU26 at 3, speed 0.05; every other OpenFACS AU at 0.
inline constexpr const char* kOpenFacsSurprise =
    R"({"AU1": 3, "AU2": 3, "AU4": 0, "AU5": 3, "AU6": 0, "AU7": 0, "AU9": 0, "AU10": 0, "AU12": 0, "AU14": 0, )"
    R"("AU15": 0, "AU17": 0, "AU20": 0, "AU23": 0, "AU25": 0, "AU26": 3, "AU28": 0, "AU45": 0, "Speed": 0.05})";

}  // namespace facsrig::test
