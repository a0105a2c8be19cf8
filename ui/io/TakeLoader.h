// Reads takes on a worker thread. The worker only calls the reader; the
// result comes back to the loader's (the GUI) thread as a signal, so no
// widget is ever touched off the main thread.
#pragma once

#include "model/Role.h"

#include <QObject>
#include <QString>

#include <filesystem>
#include <functional>

namespace md::ui {

class TakeLoader : public QObject {
  Q_OBJECT

 public:
  using ReadFunction = std::function<md::Take(const std::filesystem::path&)>;

  // Reads with md::io::readTake.
  explicit TakeLoader(QObject* parent = nullptr);
  // Reads with `read` (tests, and later other sources); it must be callable
  // from a worker thread.
  explicit TakeLoader(ReadFunction read, QObject* parent = nullptr);
  ~TakeLoader() override;

  // Starts reading `path` for `role`. A newer request for the same role
  // supersedes an older one still running: only the newest result is emitted.
  void load(Role role, const QString& path);

  int pending() const { return pending_; }

 signals:
  void started(md::ui::Role role, const QString& path);
  void loaded(md::ui::Role role, md::ui::TakePtr take);
  // `reason` is the reader's sentence (md::ReadError::what(): file, where, what).
  void failed(md::ui::Role role, const QString& path, const QString& reason);
  // No load is running any more (after the last loaded/failed).
  void idle();

 private:
  ReadFunction read_;
  std::array<quint64, 2> generation_{};  // per role: the newest request
  int pending_ = 0;
};

}  // namespace md::ui
