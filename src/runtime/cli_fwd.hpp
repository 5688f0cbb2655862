// CLI11's App, declared only. Headers that take a CLI::App& include this,
// not <CLI/CLI.hpp>: CLI11 2.1 defines its validator objects in the header,
// so every file that includes it compiles them (about 7 s a file here, most
// of it code generation); only the files that add options include it.
#pragma once

namespace CLI {
class App;
}  // namespace CLI
