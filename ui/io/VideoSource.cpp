#include "io/VideoSource.h"

#include <QFileInfo>
#include <QThread>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>

namespace md::ui {

// Owns the cv::VideoCapture; only ever touched on the worker thread.
class VideoDecoder : public QObject {
 public:
  struct Opened {
    VideoInfo info;
    QString error;  // empty: opened
  };

  Opened open(const QString& path) {
    cap_.release();
    next_ = -1;
    Opened r;
    r.info.path = path;
    const QString name = QFileInfo(path).fileName();
    if (!QFileInfo(path).isFile()) {
      r.error = QStringLiteral("Could not open video \u201C%1\u201D: no such file.").arg(name);
      return r;
    }
    try {
      // FFmpeg first: it reads what cameras write, and trying every backend
      // on a bad file floods the log; the others only if FFmpeg refuses.
      if (!cap_.open(path.toStdString(), cv::CAP_FFMPEG) &&
          !cap_.open(path.toStdString(), cv::CAP_ANY)) {
        r.error =
            QStringLiteral("Could not open video \u201C%1\u201D: not a video format OpenCV reads.")
                .arg(name);
        return r;
      }
      r.info.fps = cap_.get(cv::CAP_PROP_FPS);
      const double frames = cap_.get(cv::CAP_PROP_FRAME_COUNT);
      r.info.frames = std::isfinite(frames) && frames > 0 ? static_cast<qint64>(frames) : 0;
      // A file can open and still hold nothing decodable (truncated, wrong codec).
      cv::Mat first;
      if (!cap_.read(first) || first.empty()) {
        r.error = QStringLiteral("Could not open video \u201C%1\u201D: no frame could be decoded.")
                      .arg(name);
        cap_.release();
        return r;
      }
      next_ = 1;
      r.info.size = QSize(first.cols, first.rows);
      if (!(r.info.fps > 0) || !std::isfinite(r.info.fps)) {
        r.error = QStringLiteral("Could not open video \u201C%1\u201D: it states no frame rate.")
                      .arg(name);
        cap_.release();
        return r;
      }
    } catch (const cv::Exception& e) {
      r.error = QStringLiteral("Could not open video \u201C%1\u201D: %2")
                    .arg(name, QString::fromStdString(e.what()));
      cap_.release();
    }
    return r;
  }

  void close() {
    cap_.release();
    next_ = -1;
  }

  QImage decode(qint64 index) {
    if (!cap_.isOpened() || index < 0) return {};
    try {
      // Playing forward reads on; any other move seeks (exact for intra-only
      // codecs such as MJPG, nearest decodable frame for others).
      if (index != next_) cap_.set(cv::CAP_PROP_POS_FRAMES, static_cast<double>(index));
      cv::Mat frame;
      if (!cap_.read(frame) || frame.empty()) {
        next_ = -1;  // position unknown now: seek next time
        return {};
      }
      next_ = index + 1;
      cv::Mat rgb;
      switch (frame.channels()) {
        case 1:
          cv::cvtColor(frame, rgb, cv::COLOR_GRAY2RGB);
          break;
        case 4:
          cv::cvtColor(frame, rgb, cv::COLOR_BGRA2RGB);
          break;
        default:
          cv::cvtColor(frame, rgb, cv::COLOR_BGR2RGB);
          break;
      }
      // copy(): the QImage must own its pixels once the Mat goes.
      return QImage(rgb.data, rgb.cols, rgb.rows, static_cast<qsizetype>(rgb.step),
                    QImage::Format_RGB888)
          .copy();
    } catch (const cv::Exception&) {
      next_ = -1;
      return {};
    }
  }

 private:
  cv::VideoCapture cap_;
  qint64 next_ = -1;  // the frame a plain read() returns
};

VideoSource::VideoSource(QObject* parent) : QObject(parent) {
  qRegisterMetaType<VideoInfo>();
  thread_ = new QThread(this);
  thread_->setObjectName(QStringLiteral("video decoder"));
  decoder_ = new VideoDecoder;
  decoder_->moveToThread(thread_);
  thread_->start();
}

VideoSource::~VideoSource() {
  thread_->quit();
  thread_->wait();
  // The worker has stopped, so nothing else can touch the decoder now.
  delete decoder_;
}

void VideoSource::open(const QString& path) {
  const quint64 gen = ++generation_;
  open_ = false;
  inFlight_ = false;
  pending_.reset();
  info_ = {};
  info_.path = path;
  VideoDecoder* dec = decoder_;
  QMetaObject::invokeMethod(dec, [this, dec, gen, path] {
    const VideoDecoder::Opened r = dec->open(path);
    QMetaObject::invokeMethod(this, [this, gen, r] {
      if (gen != generation_) return;  // another open or close came since
      if (!r.error.isEmpty()) {
        emit failed(r.info.path, r.error);
        return;
      }
      info_ = r.info;
      open_ = true;
      emit opened(info_);
    });
  });
}

void VideoSource::close() {
  ++generation_;
  open_ = false;
  inFlight_ = false;
  pending_.reset();
  info_ = {};
  VideoDecoder* dec = decoder_;
  QMetaObject::invokeMethod(dec, [dec] { dec->close(); });
}

void VideoSource::requestFrame(qint64 index) {
  if (!open_) return;
  if (inFlight_) {
    pending_ = index;  // newest wins: an older waiting request is dropped
    return;
  }
  dispatch(index);
}

void VideoSource::dispatch(qint64 index) {
  inFlight_ = true;
  const quint64 gen = generation_;
  VideoDecoder* dec = decoder_;
  QMetaObject::invokeMethod(dec, [this, dec, gen, index] {
    const QImage img = dec->decode(index);
    QMetaObject::invokeMethod(this, [this, gen, index, img] { onDecoded(gen, index, img); });
  });
}

void VideoSource::onDecoded(quint64 generation, qint64 index, const QImage& image) {
  if (generation != generation_) return;
  inFlight_ = false;
  if (image.isNull())
    emit frameFailed(index);
  else
    emit frameReady(index, image);
  if (pending_) {
    const qint64 next = *pending_;
    pending_.reset();
    if (next != index) dispatch(next);
  }
}

}  // namespace md::ui
