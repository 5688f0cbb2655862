// `--record FILE`: the recorder as a plug-in. Every change of AU targets,
// from any source, goes to FILE as a timeline (src/session/recorder.hpp),
// each row naming its source.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <signal.h>
#include <unistd.h>

#include <memory>

#include "core/log.hpp"
#include "session/recorder.hpp"
#include "plugins/record/record_plugin.hpp"
#include "runtime/rig_runtime.hpp"

namespace facsrig::plugins::record {
namespace {

class RecordPlugin : public runtime::Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--record", path_,
                   "Record every AU target change (UDP, devices, timelines) to FILE, a CSV timeline for `facsrig play`; "
                   "flushed every tick, never overwrites")
        ->type_name("FILE");
    app.add_option("--record-fail", onFail_,
                   "When the recording fails (disk full): keep running (warn: every reply and the log say so) "
                   "or stop the rig (exit status 1)")
        ->check(CLI::IsMember({"warn", "stop"}))
        ->capture_default_str();
  }

  bool attach(runtime::RigRuntime& rig, std::string* error) override {
    if (path_.empty()) return true;
    core::AuController& face = rig.controllerForSetup();
    recorder_ = session::Recorder::create(path_, face.config().tickHz, face.tickCount(), error);
    if (!recorder_) return false;
    rig_ = &rig;
    session::Recorder* r = recorder_.get();
    r->setSourceNames([&rig](core::SourceId id) { return rig.sourceName(id); });
    face.addObserver([r](const core::TargetChange& c) { r->observe(c); });
    // Written before the reply acknowledges it (kill -9 loses nothing acknowledged).
    rig.api().addBeforeReply([r, &face] { r->flush(face.tickCount()); });
    rig.api().addReplyFields([r] { return nlohmann::json{{"recording", r->state()}}; });
    rig.addTickHook([this, r, &rig](core::AuController& c) {
      if (r->flush(c.tickCount()) || reported_) return;
      reported_ = true;
      rig.setStatus("record", "FAILED: " + r->error());
      // The main thread sigwaits for SIGTERM: the rig stops as on kill.
      if (onFail_ == "stop") ::kill(::getpid(), SIGTERM);
    });
    rig.setStatus("record", path_);
    core::logInfo("recording AU target changes to " + path_);
    return true;
  }

  int exitStatus() const override { return recorder_ && recorder_->failed() ? 1 : 0; }

  void detach() override {
    if (!recorder_) return;
    const bool ok = recorder_->close(rig_->latest().tick);
    if (ok) core::logInfo("recorded " + std::to_string(recorder_->rowsWritten()) + " rows to " + path_);
    else core::logError("recording " + path_ + " is incomplete: " + recorder_->error());
  }

 private:
  std::string path_;
  std::string onFail_ = "warn";
  bool reported_ = false;
  std::unique_ptr<session::Recorder> recorder_;
  runtime::RigRuntime* rig_ = nullptr;
};

}  // namespace

std::unique_ptr<runtime::Plugin> makeRecordPlugin() { return std::make_unique<RecordPlugin>(); }

}  // namespace facsrig::plugins::record
