// `--record FILE`: the recorder as a plug-in. Every change of AU targets,
// from any source, goes to FILE as a timeline (src/session/recorder.hpp),
// each row naming its source.
#include <memory>

#include "log.hpp"
#include "recorder.hpp"
#include "record_plugin.hpp"
#include "rig_runtime.hpp"

namespace facsrig {
namespace {

class RecordPlugin : public Plugin {
 public:
  void addOptions(CLI::App& app) override {
    app.add_option("--record", path_,
                   "Record every AU target change (UDP, devices, timelines) to FILE, a CSV timeline for `facsrig play`; "
                   "flushed every tick, never overwrites")
        ->type_name("FILE");
  }

  bool attach(RigRuntime& rig, std::string* error) override {
    if (path_.empty()) return true;
    AuController& face = rig.controllerForSetup();
    recorder_ = Recorder::create(path_, face.config().tickHz, face.tickCount(), error);
    if (!recorder_) return false;
    rig_ = &rig;
    Recorder* r = recorder_.get();
    r->setSourceNames([&rig](SourceId id) { return rig.sourceName(id); });
    face.addObserver([r](const TargetChange& c) { r->observe(c); });
    rig.addFrameObserver([r](const FaceState& f) { r->flush(f.tick); });
    rig.setStatus("record", path_);
    logInfo("recording AU target changes to " + path_);
    return true;
  }

  void detach() override {
    if (!recorder_) return;
    const bool ok = recorder_->close(rig_->latest().tick);
    if (ok) logInfo("recorded " + std::to_string(recorder_->rowsWritten()) + " rows to " + path_);
    else logError("recording " + path_ + " is incomplete: " + recorder_->error());
  }

 private:
  std::string path_;
  std::unique_ptr<Recorder> recorder_;
  RigRuntime* rig_ = nullptr;
};

}  // namespace

std::unique_ptr<Plugin> makeRecordPlugin() { return std::make_unique<RecordPlugin>(); }

}  // namespace facsrig
