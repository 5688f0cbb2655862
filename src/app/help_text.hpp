// The end of each command's --help: an example or two and its docs page.
#pragma once

#include <string>

#include "runtime/cli_fwd.hpp"

namespace facsrig::app {

// Sets the footer of the top-level app and of every subcommand it knows.
void addHelpFooters(CLI::App& app);
// Where a docs page is: <prefix>/share/doc/facsrig/NAME when installed,
// else docs/NAME (the source tree).
std::string docPage(const std::string& name);

}  // namespace facsrig::app
