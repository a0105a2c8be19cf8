// The report exports of the GUI on a worker thread with a progress dialog
// and Cancel, never on the GUI thread: File > Export > Everything (every
// export of the last match into one folder, exactly as `motiondiff-cli
// report` writes it: report::writeReport, the same call; the video takes
// the time) and File > Export report… (the A4 PDF alone, the same
// report::writeReportPdf). QPainter on images, SVG and PDF is safe off the
// GUI thread, so nothing of it waits for the window.
#pragma once

#include "report/ReportFiles.h"

#include <QObject>
#include <QPointer>
#include <QStringList>

#include <atomic>
#include <functional>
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
  // The dancer's report alone into `file` (report.pdf of writeReport).
  bool startPdf(const report::ReportInput& in, const QString& file, report::PdfOptions options,
                QWidget* dialogParent = nullptr, QString* error = nullptr);
  bool isRunning() const { return running_; }
  void cancel();

 signals:
  // ok: `files` were written (and `message` notes, e.g. the video fallback);
  // else `message` says why not ("cancelled" when cancelled).
  void finished(bool ok, const QString& message, const QStringList& files);

 private:
  struct Job;
  using Work = std::function<report::WrittenReport(const report::VideoControl&)>;
  bool launch(const report::ReportInput& in, const QString& title, const QString& label, Work work,
              QWidget* dialogParent, QString* error);
  std::shared_ptr<Job> job_;
  bool running_ = false;
  QPointer<QProgressDialog> dialog_;
};

}  // namespace md::ui
