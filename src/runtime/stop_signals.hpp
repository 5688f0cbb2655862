// The signals that end a live session. Each would otherwise kill the process
// with no end row in a recording: Ctrl-C (INT), kill (TERM), a dropped ssh
// session (HUP), alarm(1) (ALRM) and the user signals (USR1, USR2). They are
// blocked in every thread and taken by the main thread with sigwait, so the
// session stops and closes its files. SIGPIPE and SIGXFSZ are ignored: a
// closed pipe or a file-size limit is then a write error that is reported
// (a failed recording), not a silent death.
#pragma once

#include <csignal>

namespace facsrig::runtime {

// Blocks the stop signals in the calling thread (call before any thread
// starts: threads inherit the mask), ignores SIGPIPE and SIGXFSZ, and returns
// the set to sigwait on.
sigset_t blockStopSignals();

}  // namespace facsrig::runtime
