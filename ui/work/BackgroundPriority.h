// Lowers the calling thread's CPU priority while it lives: on a busy machine
// a worker thread then yields to the GUI thread, which keeps the window
// responsive (Linux: per-thread nice; Qt's thread priorities do nothing for
// normal threads there). Restored afterwards, as pool threads are reused.
#pragma once

namespace md::ui {

class BackgroundPriority {
 public:
  BackgroundPriority();
  ~BackgroundPriority();
  BackgroundPriority(const BackgroundPriority&) = delete;
  BackgroundPriority& operator=(const BackgroundPriority&) = delete;

 private:
  long tid_ = 0;
  int old_ = 0;
  bool ok_ = false;
};

}  // namespace md::ui
