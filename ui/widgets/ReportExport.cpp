#include "widgets/ReportExport.h"

#include "match/Cancelled.h"
#include "work/WorkerPool.h"

#include <QFile>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QtConcurrent/QtConcurrent>

namespace md::ui {

struct ReportExporter::Job {
  std::atomic<bool> cancel{false};
  QFuture<void> future;
  report::WrittenReport written;
  QString error;
  bool cancelled = false;
};

ReportExporter::ReportExporter(QObject* parent) : QObject(parent) {}

ReportExporter::~ReportExporter() {
  if (job_) {
    job_->cancel.store(true);
    job_->future.waitForFinished();
  }
}

bool ReportExporter::start(const report::ReportInput& in, const QString& dir,
                           report::ReportOptions options, QWidget* dialogParent, QString* error) {
  if (options.formats.count(report::Format::Mp4)) {
    try {
      report::validate(options.video);
    } catch (const std::exception& e) {
      if (error) *error = QString::fromStdString(e.what());
      return false;
    }
  }
  const std::filesystem::path folder = QFile::encodeName(dir).toStdString();
  return launch(
      in, tr("Export everything"), tr("Writing the report files\u2026"),
      [in, folder, options](const report::VideoControl& control) {
        report::ReportOptions o = options;
        o.video_control = control;
        return report::writeReport(in, folder, o);
      },
      dialogParent, error);
}

bool ReportExporter::startPdf(const report::ReportInput& in, const QString& file,
                              report::PdfOptions options, QWidget* dialogParent, QString* error) {
  const std::filesystem::path path = QFile::encodeName(file).toStdString();
  return launch(
      in, tr("Export report"), tr("Writing the report\u2026"),
      [in, path, options](const report::VideoControl&) {
        report::WrittenReport w;
        report::writeReportPdf(path, in, options);
        w.files.push_back(path);
        return w;
      },
      dialogParent, error);
}

bool ReportExporter::launch(const report::ReportInput& in, const QString& title,
                            const QString& label, Work work, QWidget* dialogParent,
                            QString* error) {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (running_) return fail(tr("An export is already running."));
  try {
    report::requireComplete(in);
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  auto job = std::make_shared<Job>();
  job_ = job;
  running_ = true;
  if (dialogParent) {
    // A busy bar until the video reports its frames.
    dialog_ = new QProgressDialog(label, tr("Cancel"), 0, 0, dialogParent);
    dialog_->setWindowTitle(title);
    dialog_->setMinimumDuration(300);
    dialog_->setAutoClose(false);
    dialog_->setAutoReset(false);
    connect(dialog_, &QProgressDialog::canceled, this, &ReportExporter::cancel);
  }
  report::VideoControl control;
  control.cancel = &job->cancel;
  QPointer<ReportExporter> self(this);
  control.progress = [self](int done, int total) {
    // From the worker: shown by the GUI thread.
    QMetaObject::invokeMethod(
        self.data(),
        [self, done, total] {
          if (self && self->dialog_) {
            self->dialog_->setMaximum(total);
            self->dialog_->setValue(done);
            self->dialog_->setLabelText(
                tr("Writing the video: frame %1 of %2").arg(done).arg(total));
          }
        },
        Qt::QueuedConnection);
  };
  auto* watcher = new QFutureWatcher<void>(this);
  connect(watcher, &QFutureWatcher<void>::finished, this, [this, watcher, job] {
    watcher->deleteLater();
    if (job != job_) return;
    running_ = false;
    if (dialog_) dialog_->deleteLater();
    QStringList files;
    for (const auto& f : job->written.files) files << QFile::decodeName(f.c_str());
    QStringList notes;
    for (const auto& m : job->written.messages) notes << QString::fromStdString(m);
    if (job->cancelled)
      emit finished(false, tr("cancelled"), files);
    else if (!job->error.isEmpty())
      emit finished(false, job->error, files);
    else
      emit finished(true, notes.join(QLatin1Char('\n')), files);
  });
  // MotionDiff's pool, never the global one the raster painter (drawing the
  // report on this very worker, and the window meanwhile) waits on.
  job->future = QtConcurrent::run(workerPool(), [job, work = std::move(work), control] {
    try {
      job->written = work(control);
    } catch (const match::Cancelled&) {
      job->cancelled = true;
    } catch (const std::exception& e) {
      job->error = QString::fromStdString(e.what());
    }
  });
  watcher->setFuture(job->future);
  return true;
}

void ReportExporter::cancel() {
  if (job_) job_->cancel.store(true);
}

}  // namespace md::ui
