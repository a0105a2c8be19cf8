// The video recorded with one take, shown at the take's current time:
// video time = take frame / take rate + offset (the offset lines the two
// clocks up; the coach sets it once per video). It follows the shared
// AlignedCursor like every other view; decoding runs on VideoSource's worker.
#pragma once

#include "io/VideoSource.h"
#include "model/Role.h"

#include <QImage>
#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QPushButton;

namespace md::ui {

class ElidedLabel;

class AlignedCursor;
class TakeDocument;
class VideoFrameView;

class VideoPanel : public QWidget {
  Q_OBJECT

 public:
  VideoPanel(Role role, TakeDocument* document, AlignedCursor* cursor, QWidget* parent = nullptr);
  ~VideoPanel() override;

  Role role() const { return role_; }
  // Opens `path` (asynchronously: videoOpened or videoFailed follows).
  void openVideo(const QString& path);
  QString videoPath() const;
  bool hasVideo() const { return source_->isOpen(); }

  // Seconds added to the take's time to get the video's (+-600 s).
  double offset() const;
  void setOffset(double seconds);
  QDoubleSpinBox* offsetBox() const { return offset_; }

  // The video frame for the cursor's current position; -1 when the time lies
  // outside the video (or there is no video or no take frame).
  qint64 wantedFrame() const { return wanted_; }
  qint64 shownFrame() const { return shown_; }  // -1: none on screen
  QImage shownImage() const { return image_; }
  // What the panel says under the picture (errors name the file).
  QString statusText() const;
  QString messageText() const;  // text shown instead of a picture ("" when a picture shows)

 signals:
  void videoOpened(const QString& path);
  void videoFailed(const QString& message);
  void frameShown(qint64 videoFrame);

 private:
  void chooseVideo();
  void refresh();
  void showMessage(const QString& text);

  Role role_;
  TakeDocument* document_;
  AlignedCursor* cursor_;
  VideoSource* source_;
  QPushButton* openButton_ = nullptr;
  QDoubleSpinBox* offset_ = nullptr;
  VideoFrameView* view_ = nullptr;
  ElidedLabel* status_ = nullptr;  // one line, whole text as tooltip
  QString lastDir_;
  qint64 wanted_ = -1;
  qint64 shown_ = -1;
  QImage image_;
};

}  // namespace md::ui
