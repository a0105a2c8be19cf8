// A video file decoded on a worker thread (OpenCV VideoCapture), for the
// video panels. The GUI thread asks for frames by index and gets QImages
// back by signal; it never waits for the decoder. One decode is in flight at
// a time and a request made meanwhile replaces any waiting one, so scrubbing
// shows the newest position instead of working through a backlog.
#pragma once

#include <QImage>
#include <QObject>
#include <QSize>
#include <QString>

#include <optional>

class QThread;

namespace md::ui {

struct VideoInfo {
  QString path;
  qint64 frames = 0;  // as the container states it (0: unknown)
  double fps = 0.0;
  QSize size;
  double duration_s() const { return fps > 0 ? static_cast<double>(frames) / fps : 0.0; }
};

class VideoDecoder;

class VideoSource : public QObject {
  Q_OBJECT

 public:
  explicit VideoSource(QObject* parent = nullptr);
  ~VideoSource() override;  // stops the worker (a decode in flight ends first)

  // Opens `path` on the worker; opened() or failed() follows. Drops the
  // previous video and any frame still on its way.
  void open(const QString& path);
  void close();
  bool isOpen() const { return open_; }
  const VideoInfo& info() const { return info_; }

  // Asks for frame `index` (0-based); frameReady() or frameFailed() follows
  // unless a newer request overtakes it while it waits.
  void requestFrame(qint64 index);
  bool busy() const { return inFlight_; }

 signals:
  void opened(const md::ui::VideoInfo& info);
  // `message` names the file and says what is wrong with it.
  void failed(const QString& path, const QString& message);
  void frameReady(qint64 index, const QImage& image);
  // No frame there (past the real end, or a decode error).
  void frameFailed(qint64 index);

 private:
  void dispatch(qint64 index);
  void onDecoded(quint64 generation, qint64 index, const QImage& image);

  QThread* thread_ = nullptr;
  VideoDecoder* decoder_ = nullptr;  // lives in thread_
  quint64 generation_ = 0;           // bumped by open/close: late results are dropped
  bool open_ = false;
  bool inFlight_ = false;
  std::optional<qint64> pending_;
  VideoInfo info_;
};

}  // namespace md::ui

Q_DECLARE_METATYPE(md::ui::VideoInfo)
