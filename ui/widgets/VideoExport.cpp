#include "widgets/VideoExport.h"

#include "io/AtomicWrite.h"
#include "model/AlignedCursor.h"
#include "view/SceneView.h"
#include "widgets/DisplayText.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QFont>
#include <QFontMetrics>
#include <QImage>
#include <QPainter>
#include <QProgressDialog>
#include <QScopedValueRollback>
#include <QTemporaryFile>
#include <QTimer>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>

namespace md::ui {

struct VideoExporter::Run {
  Plan plan;
  QString path;
  QString tmpPath;
  cv::VideoWriter writer;
  QSize size;  // of the first frame; later frames are scaled to it
  int done = 0;
  qint64 keepStep = 0;  // the cursor goes back here afterwards
};

VideoExporter::Plan VideoExporter::plan(const AlignedCursor& cursor, double fps, double speed) {
  Plan p;
  p.fps = fps;
  p.speed = speed;
  if (cursor.stepCount() <= 0 || !(fps > 0) || !std::isfinite(fps)) return p;
  if (!(speed >= kMinSpeed - 1e-12 && speed <= kMaxSpeed + 1e-12)) return p;
  if (cursor.isAligned()) {
    p.firstStep = cursor.stepOfPathIndex(0);
    p.lastStep = cursor.stepOfPathIndex(static_cast<qint64>(cursor.path().size()) - 1);
  } else {
    p.firstStep = 0;
    p.lastStep = cursor.stepCount() - 1;
  }
  p.startTime_s = cursor.playTime(p.firstStep);
  p.endTime_s = cursor.playTime(p.lastStep);
  // One frame every speed/fps of play time from the first step, up to the last.
  const double span = std::max(0.0, p.endTime_s - p.startTime_s);
  p.frames = static_cast<int>(std::floor(span * fps / speed + 1e-9)) + 1;
  return p;
}

VideoExporter::VideoExporter(SceneView* view, AlignedCursor* cursor, QObject* parent)
    : QObject(parent), view_(view), cursor_(cursor), timer_(new QTimer(this)) {
  timer_->setInterval(0);  // as fast as frames render, with events handled between them
  connect(timer_, &QTimer::timeout, this, &VideoExporter::writeNext);
}

VideoExporter::~VideoExporter() {
  // The cursor may be gone already (window teardown): only drop the file.
  if (!run_) return;
  timer_->stop();
  run_->writer.release();
  QFile::remove(run_->tmpPath);
}

bool VideoExporter::isRunning() const { return run_ != nullptr; }

bool VideoExporter::start(const QString& path, double fps, QWidget* dialogParent, QString* error,
                          double speed) {
  auto fail = [error](const QString& msg) {
    if (error) *error = msg;
    return false;
  };
  if (run_) return fail(tr("a video export is already running"));
  const Plan p = plan(*cursor_, fps, speed);
  if (p.frames <= 0)
    return fail(
        cursor_->stepCount() <= 0 ? tr("nothing to export: no take is loaded")
        : !(fps > 0)
            ? tr("the frame rate must be positive")
            : tr("the speed must be between %1\u00D7 and %2\u00D7").arg(kMinSpeed).arg(kMaxSpeed));
  const QFileInfo target(path);
  if (!target.absoluteDir().exists())
    return fail(tr("the folder of %1 does not exist").arg(QDir::toNativeSeparators(path)));
  // A unique temporary name beside the target, ending in .avi so OpenCV
  // picks the AVI container; renamed over the target when complete.
  QTemporaryFile tmp(target.absoluteDir().filePath(
      QStringLiteral(".%1-XXXXXX.avi").arg(target.completeBaseName())));
  tmp.setAutoRemove(false);
  if (!tmp.open())
    return fail(tr("cannot write in the folder of %1: %2")
                    .arg(QDir::toNativeSeparators(path), tmp.errorString()));
  tmp.close();

  cancelled_ = false;
  run_ = std::make_unique<Run>();
  run_->plan = p;
  run_->path = target.absoluteFilePath();
  run_->tmpPath = tmp.fileName();
  run_->keepStep = cursor_->step();
  if (dialogParent) {
    dialog_ = new QProgressDialog(tr("Writing %1\u2026").arg(target.fileName()), tr("Cancel"), 0,
                                  p.frames, dialogParent);
    dialog_->setWindowTitle(tr("Export video"));
    dialog_->setWindowModality(Qt::WindowModal);
    dialog_->setMinimumDuration(300);
    dialog_->setValue(0);
    connect(dialog_, &QProgressDialog::canceled, this, &VideoExporter::cancel);
  }
  timer_->start();
  return true;
}

void VideoExporter::stampTimecode(QImage& img, double speed) const {
  // Bottom left, on a dark band: both takes' times and frames, and the speed.
  QStringList parts;
  for (Role r : kRoles) {
    const qint64 f = cursor_->frame(r);
    const double rate = cursor_->frameRate(r);
    if (f >= 0) parts << QStringLiteral("%1 %2").arg(roleSubject(r), frameText(f, rate));
  }
  if (speed != 1.0) parts << QStringLiteral("%1\u00D7 speed").arg(speed);
  const QString text = parts.join(QStringLiteral("  \u00B7  "));
  QPainter p(&img);
  QFont font = p.font();
  font.setPixelSize(std::max(12, img.height() / 32));
  p.setFont(font);
  const QFontMetrics fm(font);
  const QRect box(8, img.height() - fm.height() - 14, fm.horizontalAdvance(text) + 16,
                  fm.height() + 8);
  p.fillRect(box, QColor(0, 0, 0, 170));
  p.setPen(Qt::white);
  p.drawText(box.adjusted(8, 4, -8, -4), Qt::AlignLeft | Qt::AlignVCenter, text);
}

void VideoExporter::cancel() {
  if (!run_) return;
  cancelled_ = true;
  stop(false, tr("cancelled"));
}

void VideoExporter::writeNext() {
  // A modal progress dialog's setValue() processes events, timer ticks
  // included: never write two frames at once.
  if (!run_ || inTick_) return;
  const QScopedValueRollback<bool> guard(inTick_, true);
  Run& r = *run_;
  const double t = r.plan.startTime_s + static_cast<double>(r.done) * r.plan.speed / r.plan.fps;
  const qint64 step =
      std::clamp(cursor_->stepAtPlayTime(t + 1e-9), r.plan.firstStep, r.plan.lastStep);
  // Through the cursor, so the view shows exactly what the window does
  // (difference colours included).
  cursor_->setStep(step);
  // grabFramebuffer renders the current scene now, synchronously.
  QImage img = view_->grabFramebuffer().convertToFormat(QImage::Format_BGR888);
  if (img.isNull()) {
    stop(false, tr("the 3D view could not be read back"));
    return;
  }
  if (!r.writer.isOpened()) {
    // Even sizes: OpenCV's MJPG writer (and any H.264 a user converts to)
    // drops an odd last column or row anyway; cut it here, knowingly.
    r.size = QSize(img.width() & ~1, img.height() & ~1);
    if (r.size.isEmpty()) {
      stop(false, tr("the 3D view is too small to export"));
      return;
    }
    try {
      r.writer.open(r.tmpPath.toStdString(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'),
                    r.plan.fps, cv::Size(r.size.width(), r.size.height()), true);
    } catch (const cv::Exception&) {
    }
    if (!r.writer.isOpened()) {
      stop(false,
           tr("OpenCV cannot write an MJPG AVI to %1").arg(QDir::toNativeSeparators(r.tmpPath)));
      return;
    }
  }
  stampTimecode(img, r.plan.speed);
  if (img.size() != r.size) {
    if (std::abs(img.width() - r.size.width()) <= 1 &&
        std::abs(img.height() - r.size.height()) <= 1)
      img = img.copy(QRect(QPoint(0, 0), r.size));
    else  // the window was resized meanwhile
      img = img.scaled(r.size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
  }
  const cv::Mat frame(img.height(), img.width(), CV_8UC3, img.bits(),
                      static_cast<size_t>(img.bytesPerLine()));
  r.writer.write(frame);
  ++r.done;
  const int done = r.done, total = r.plan.frames;
  emit progress(done, total);
  if (dialog_) dialog_->setValue(done);
  if (run_ && done >= total) stop(true, {});  // run_ is gone if Cancel was pressed meanwhile
}

void VideoExporter::stop(bool ok, const QString& message) {
  timer_->stop();
  std::unique_ptr<Run> r = std::move(run_);
  r->writer.release();
  QString text = message;
  if (ok) {
    // The temporary was private (0600): the video gets a new file's normal
    // permissions, as every other export. rename() then replaces the target
    // in one step: a reader never sees half a file.
    std::error_code ec;
    try {
      io::setNewFilePermissions(r->tmpPath.toStdString());
    } catch (const std::exception&) {
      ec = std::make_error_code(std::errc::operation_not_permitted);
    }
    if (!ec) std::filesystem::rename(r->tmpPath.toStdString(), r->path.toStdString(), ec);
    if (ec) {
      ok = false;
      text = tr("could not move the finished video to %1: %2")
                 .arg(QDir::toNativeSeparators(r->path), QString::fromStdString(ec.message()));
    } else {
      text = tr("wrote %1 frames (%2 fps%3) to %4")
                 .arg(r->done)
                 .arg(r->plan.fps, 0, 'g', 4)
                 .arg(r->plan.speed != 1.0 ? tr(", %1\u00D7 speed").arg(r->plan.speed) : QString())
                 .arg(QDir::toNativeSeparators(r->path));
    }
  }
  if (!ok) QFile::remove(r->tmpPath);
  cursor_->setStep(r->keepStep);
  if (dialog_) {
    dialog_->disconnect(this);  // closing it must not call cancel() again
    dialog_->close();
    dialog_->deleteLater();
  }
  emit finished(ok, text);
}

}  // namespace md::ui
