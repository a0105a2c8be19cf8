// The thread pool MotionDiff's long work runs on (loading takes, matching,
// exports): never QThreadPool::globalInstance(). Qt's raster paint engine
// splits large fills and line drawing across the global pool and waits for
// them on the GUI thread, so a global pool busy with a 30-minute take froze
// every repaint until the work ended (17 s measured; tests/ui/test_long_take).
#pragma once

class QThreadPool;

namespace md::ui {

// One pool per process, as many threads as cores, made on first use.
QThreadPool* workerPool();

}  // namespace md::ui
