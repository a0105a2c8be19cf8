// File > Export > Everything: every export of the last match into one
// folder, exactly as `motiondiff-cli report` writes it (report::writeReport,
// the same call), on a worker thread with a progress dialog and Cancel: the
// video takes the time. QPainter on images, SVG and PDF is safe off the GUI
// thread, so nothing of it waits for the window.
#pragma once

#include "report/ReportFiles.h"

#include <QObject>
#include <QPointer>
#include <QStringList>

#include <atomic>
#include <memory>

class QProgressDialog;
class QWidget;

namespace md::ui {

class ReportExporter : public QObject {
  Q_OBJECT

 public:
  explicit ReportExporter(QObject* parent = nullptr);
  ~ReportExporter() override;  // cancels and waits

  // False (with `error`) when nothing can start: an incomplete input or one
  // export already running. With `dialogParent` a progress dialog shows.
  bool start(const report::ReportInput& in, const QString& dir, report::ReportOptions options,
             QWidget* dialogParent = nullptr, QString* error = nullptr);
  bool isRunning() const { return running_; }
  void cancel();

 signals:
  // ok: `files` were written (and `message` notes, e.g. the video fallback);
  // else `message` says why not ("cancelled" when cancelled).
  void finished(bool ok, const QString& message, const QStringList& files);

 private:
  struct Job;
  std::shared_ptr<Job> job_;
  bool running_ = false;
  QPointer<QProgressDialog> dialog_;
};

}  // namespace md::ui
