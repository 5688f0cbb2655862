// `facsrig hid-learn`'s loop over any HidBackend, so tests drive it with the mock.
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

#include "devices/hid_backend.hpp"

namespace facsrig::app {

struct HidLearnOptions {
  std::uint16_t vendorId = 0, productId = 0;
  std::string output;            // mapping skeleton to write; empty: print only
  enum class Numbering : std::uint8_t { Auto, Numbered, Unnumbered } numbering = Numbering::Auto;
};

// Opens the first interface with that VID:PID, prints reports as they change
// and which bytes/bits moved, and when `keepGoing` says stop prints the
// candidate fields and writes the skeleton. Returns the exit status.
int runHidLearn(devices::HidBackend& backend, const HidLearnOptions& o, std::ostream& out, std::ostream& err,
                const std::function<bool()>& keepGoing);

}  // namespace facsrig::app
