// `facsrig hid-learn VID:PID`: find out which bits a control moves.
#include <CLI/CLI.hpp>
#include <csignal>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "app/commands.hpp"
#include "app/hid_learn.hpp"
#include "devices/hidapi_backend.hpp"
#include "input/mapping.hpp"
#include "input/report_learner.hpp"

namespace facsrig::app {
namespace {

volatile std::sig_atomic_t gStop = 0;
void onSignal(int) { gStop = 1; }

std::string hex(std::span<const std::uint8_t> r) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (std::uint8_t b : r) {
    if (!s.empty()) s += ' ';
    s += d[b >> 4];
    s += d[b & 15];
  }
  return s;
}

struct LearnSettings {
  std::string device;
  HidLearnOptions o;
  double duration = 0.0;
  bool numbered = false, unnumbered = false;
};

}  // namespace

int runHidLearn(devices::HidBackend& backend, const HidLearnOptions& o, std::ostream& out, std::ostream& err,
                const std::function<bool()>& keepGoing) {
  const std::string id = input::vidPidString(o.vendorId, o.productId);
  input::DeviceInfo dev;
  bool found = false;
  for (const input::DeviceInfo& d : backend.enumerate())
    if (d.vendorId == o.vendorId && d.productId == o.productId) {
      dev = d;
      found = true;
      break;
    }
  if (!found) {
    err << "facsrig hid-learn: no HID device " << id << " found (see `facsrig devices`)\n";
    return 1;
  }
  std::string error;
  auto h = backend.open(dev, &error);
  if (!h) {
    err << "facsrig hid-learn: " << id << ": " << error << "\n";
    return 1;
  }
  out << "Listening to " << id << " \"" << dev.name << "\" (" << dev.path << "). Move one control at a time; Ctrl-C ends.\n";
  std::unique_ptr<input::ReportLearner> learner;
  std::vector<std::uint8_t> buf(4096);
  while (keepGoing()) {
    const int n = h->read(buf);
    if (n < 0) {
      err << "facsrig hid-learn: " << id << " went away\n";
      break;
    }
    if (n == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    std::span<const std::uint8_t> r(buf.data(), std::size_t(n));
    if (!learner) {
      // hidraw puts the report id first when the device numbers its reports;
      // a rest report starting with a non-zero byte usually means it does.
      const bool numbered = o.numbering == HidLearnOptions::Numbering::Numbered ||
                            (o.numbering == HidLearnOptions::Numbering::Auto && r[0] != 0);
      learner = std::make_unique<input::ReportLearner>(numbered);
      out << "first report (" << n << " bytes" << (numbered ? ", numbered: byte 0 is the report id" : ", unnumbered")
          << "): " << hex(r) << "\n";
    }
    const auto changes = learner->feed(r);
    if (changes.empty()) continue;
    out << "report: " << hex(r) << "\n";
    for (const input::ByteChange& c : changes) out << "  " << describeChange(c) << "\n";
  }
  if (!learner) {
    out << "No input reports received.\n";
    return 0;
  }
  const auto fields = learner->fields();
  out << "Fields (from every bit that moved, " << learner->reportsSeen() << " reports):\n";
  for (const input::HidField& f : fields)
    out << "  " << f.name << ": report " << f.report << " byte " << f.byte << " bit " << f.bit << ", " << f.bits << " bits\n";
  if (fields.empty()) {
    out << "  none: nothing changed. Move a control while hid-learn runs.\n";
    return 0;
  }
  if (!o.output.empty()) {
    const nlohmann::json sk = learner->skeleton(o.vendorId, o.productId, dev.name.empty() ? id : dev.name);
    std::ofstream f(o.output);
    f << sk.dump(2) << "\n";
    if (!f) {
      err << "facsrig hid-learn: cannot write " << o.output << "\n";
      return 1;
    }
    out << "Wrote a mapping skeleton to " << o.output << ": set each binding's AU, then run facsrig --mapping " << o.output << "\n";
  }
  return 0;
}

CommandEntry addHidLearnCommand(CLI::App& app) {
  auto s = std::make_shared<LearnSettings>();
  CLI::App* sub = app.add_subcommand("hid-learn", "Show a HID device's input reports, which bits each control moves, and write a mapping skeleton");
  sub->add_option("device", s->device, "VID:PID in hex, e.g. 16c0:05df")->required();
  sub->add_option("-o,--output", s->o.output, "Write a mapping skeleton here")->type_name("FILE");
  sub->add_option("--duration", s->duration, "Stop after this many seconds (0: at Ctrl-C)")->check(CLI::NonNegativeNumber);
  sub->add_flag("--numbered", s->numbered, "The device numbers its reports (byte 0 is the report id)");
  sub->add_flag("--unnumbered", s->unnumbered, "The device does not number its reports");
  return {sub, [s] {
            if (!devices::parseVidPid(s->device, &s->o.vendorId, &s->o.productId)) {
              std::cerr << "facsrig hid-learn: \"" << s->device << "\" is not VID:PID (hex, e.g. 16c0:05df)\n";
              return 2;
            }
            if (s->numbered && s->unnumbered) {
              std::cerr << "facsrig hid-learn: --numbered and --unnumbered exclude each other\n";
              return 2;
            }
            if (s->numbered) s->o.numbering = HidLearnOptions::Numbering::Numbered;
            if (s->unnumbered) s->o.numbering = HidLearnOptions::Numbering::Unnumbered;
            std::signal(SIGINT, onSignal);
            std::signal(SIGTERM, onSignal);
            const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s->duration);
            devices::HidapiBackend backend;
            return runHidLearn(backend, s->o, std::cout, std::cerr, [&] {
              return !gStop && (s->duration <= 0.0 || std::chrono::steady_clock::now() < end);
            });
          }};
}

}  // namespace facsrig::app
