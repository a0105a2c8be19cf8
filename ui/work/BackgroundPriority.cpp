#include "work/BackgroundPriority.h"

#include <QtGlobal>

#include <algorithm>
#include <cerrno>

#ifdef Q_OS_LINUX
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

namespace md::ui {

BackgroundPriority::BackgroundPriority() {
#ifdef Q_OS_LINUX
  tid_ = syscall(SYS_gettid);
  errno = 0;
  old_ = getpriority(PRIO_PROCESS, static_cast<id_t>(tid_));
  ok_ =
      errno == 0 && setpriority(PRIO_PROCESS, static_cast<id_t>(tid_), std::min(old_ + 5, 19)) == 0;
#endif
}

BackgroundPriority::~BackgroundPriority() {
#ifdef Q_OS_LINUX
  // Lowering the nice value back may be refused without privileges; then it stays.
  if (ok_) setpriority(PRIO_PROCESS, static_cast<id_t>(tid_), old_);
#endif
}

}  // namespace md::ui
