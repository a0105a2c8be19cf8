#include "work/WorkerPool.h"

#include <QThread>
#include <QThreadPool>

namespace md::ui {

QThreadPool* workerPool() {
  static QThreadPool* pool = [] {
    auto* p = new QThreadPool;  // lives until exit: workers may outlive any window
    p->setMaxThreadCount(std::max(1, QThread::idealThreadCount()));
    p->setObjectName(QStringLiteral("MotionDiff workers"));
    return p;
  }();
  return pool;
}

}  // namespace md::ui
