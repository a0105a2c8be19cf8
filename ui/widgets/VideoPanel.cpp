#include "widgets/VideoPanel.h"

#include "io/Take.h"
#include "model/AlignedCursor.h"
#include "model/TakeDocument.h"

#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace md::ui {

// A one-line label that elides what does not fit and shows it all as a tooltip.
class ElidedLabel : public QLabel {
 public:
  explicit ElidedLabel(QWidget* parent) : QLabel(parent) {
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    setMinimumHeight(fontMetrics().height() + 2);
  }
  void setText(const QString& text) {
    full_ = text;
    setToolTip(text);
    refit();
  }
  QString text() const { return full_; }

 protected:
  void resizeEvent(QResizeEvent* e) override {
    QLabel::resizeEvent(e);
    refit();
  }

 private:
  void refit() { QLabel::setText(fontMetrics().elidedText(full_, Qt::ElideRight, width())); }
  QString full_;
};

// The picture, fitted with its aspect kept, or a line of text instead.
class VideoFrameView : public QWidget {
 public:
  explicit VideoFrameView(QWidget* parent) : QWidget(parent) {
    setMinimumSize(120, 68);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
  }
  void setImage(const QImage& img) {
    image_ = img;
    message_.clear();
    update();
  }
  void setMessage(const QString& text) {
    image_ = {};
    message_ = text;
    update();
  }
  const QString& message() const { return message_; }
  QSize sizeHint() const override { return {320, 180}; }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter p(this);
    p.fillRect(rect(), QColor(0x12, 0x14, 0x18));
    if (!image_.isNull()) {
      QSize s = image_.size();
      s.scale(size(), Qt::KeepAspectRatio);
      const QRect target(QPoint((width() - s.width()) / 2, (height() - s.height()) / 2), s);
      p.setRenderHint(QPainter::SmoothPixmapTransform);
      p.drawImage(target, image_);
    } else if (!message_.isEmpty()) {
      p.setPen(QColor(0x9a, 0xa3, 0xb2));
      p.drawText(rect().adjusted(8, 8, -8, -8), Qt::AlignCenter | Qt::TextWordWrap, message_);
    }
  }

 private:
  QImage image_;
  QString message_;
};

VideoPanel::VideoPanel(Role role, TakeDocument* document, AlignedCursor* cursor, QWidget* parent)
    : QWidget(parent),
      role_(role),
      document_(document),
      cursor_(cursor),
      source_(new VideoSource(this)) {
  setObjectName(QStringLiteral("videoPanel%1").arg(roleTitle(role)));
  lastDir_ = QStringLiteral(MOTIONDIFF_DEMO_DIR);
  if (!QFileInfo(lastDir_).isDir()) lastDir_ = QDir::homePath();

  auto* col = new QVBoxLayout(this);
  col->setContentsMargins(6, 6, 6, 6);
  auto* row = new QHBoxLayout;
  openButton_ = new QPushButton(tr("Open video\u2026"), this);
  openButton_->setObjectName(QStringLiteral("openVideoButton"));
  openButton_->setToolTip(tr("Open the video recorded with the %1 take").arg(roleSubject(role)));
  connect(openButton_, &QPushButton::clicked, this, &VideoPanel::chooseVideo);
  offset_ = new QDoubleSpinBox(this);
  offset_->setObjectName(QStringLiteral("videoOffset"));
  offset_->setRange(-600.0, 600.0);
  offset_->setSingleStep(0.01);
  offset_->setDecimals(2);
  offset_->setSuffix(tr(" s"));
  offset_->setToolTip(tr("Video time = take time + offset"));
  connect(offset_, &QDoubleSpinBox::valueChanged, this, &VideoPanel::refresh);
  row->addWidget(openButton_);
  row->addStretch(1);
  row->addWidget(new QLabel(tr("Offset"), this));
  row->addWidget(offset_);
  col->addLayout(row);
  view_ = new VideoFrameView(this);
  col->addWidget(view_, 1);
  // One line, elided to the panel's width, the whole text as its tooltip: a
  // wrapped label in a short dock was squeezed over the picture (issue 12).
  status_ = new ElidedLabel(this);
  status_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  col->addWidget(status_);
  status_->setText(tr("No video. Open the one recorded with this take."));
  view_->setMessage(tr("No video"));

  connect(source_, &VideoSource::opened, this, [this](const VideoInfo& info) {
    status_->setStyleSheet({});
    status_->setText(tr("%1 \u00B7 %2\u00D7%3 \u00B7 %4 fps \u00B7 %5 s")
                         .arg(QFileInfo(info.path).fileName())
                         .arg(info.size.width())
                         .arg(info.size.height())
                         .arg(info.fps, 0, 'g', 4)
                         .arg(info.duration_s(), 0, 'f', 2));
    shown_ = -1;
    refresh();
    emit videoOpened(info.path);
  });
  connect(source_, &VideoSource::failed, this, [this](const QString&, const QString& message) {
    status_->setStyleSheet(QStringLiteral("color: #e5484d"));
    status_->setText(message);
    shown_ = -1;
    wanted_ = -1;
    image_ = {};
    view_->setMessage(tr("No video"));
    emit videoFailed(message);
  });
  connect(source_, &VideoSource::frameReady, this, [this](qint64 index, const QImage& img) {
    // A frame overtaken by a newer position is still shown: scrubbing then
    // shows movement instead of a frozen picture.
    if (wanted_ < 0) return;
    shown_ = index;
    image_ = img;
    view_->setImage(img);
    emit frameShown(index);
  });
  connect(source_, &VideoSource::frameFailed, this, [this](qint64 index) {
    if (index != wanted_) return;
    showMessage(tr("No video at this time"));
  });
  connect(cursor_, &AlignedCursor::framesChanged, this, &VideoPanel::refresh);
  connect(document_, &TakeDocument::takeChanged, this, [this](Role r) {
    if (r == role_) refresh();
  });
}

VideoPanel::~VideoPanel() = default;

void VideoPanel::openVideo(const QString& path) {
  image_ = {};
  shown_ = -1;
  wanted_ = -1;
  view_->setMessage(tr("Opening\u2026"));
  status_->setStyleSheet({});
  status_->setText(tr("Opening %1\u2026").arg(QFileInfo(path).fileName()));
  source_->open(path);
}

QString VideoPanel::videoPath() const { return source_->info().path; }

double VideoPanel::offset() const { return offset_->value(); }

void VideoPanel::setOffset(double seconds) { offset_->setValue(seconds); }

QString VideoPanel::statusText() const { return status_->text(); }

QString VideoPanel::messageText() const { return view_->message(); }

void VideoPanel::chooseVideo() {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open the %1 video (%2)").arg(roleTitle(role_).toLower(), roleSubject(role_)),
      lastDir_, tr("Video (*.avi *.mp4 *.mov *.mkv *.webm *.mpg *.m4v);;All files (*)"));
  if (path.isEmpty()) return;
  lastDir_ = QFileInfo(path).absolutePath();
  openVideo(path);
}

void VideoPanel::showMessage(const QString& text) {
  shown_ = -1;
  image_ = {};
  view_->setMessage(text);
}

void VideoPanel::refresh() {
  if (!source_->isOpen()) return;
  const TakePtr take = document_->take(role_);
  const qint64 frame = cursor_->frame(role_);
  wanted_ = -1;
  if (!take || !(take->rate_hz > 0) || frame < 0) {
    showMessage(tr("No take frame at this time"));
    return;
  }
  const VideoInfo& info = source_->info();
  const double t = static_cast<double>(frame) / take->rate_hz + offset_->value();
  // Video frame k covers [k / fps, (k + 1) / fps); the epsilon keeps a time
  // that lands exactly on a frame start (up to rounding) in that frame.
  const double k = std::floor(t * info.fps + 1e-6);
  if (t < 0 || (info.frames > 0 && k >= static_cast<double>(info.frames))) {
    showMessage(tr("No video at this time"));
    return;
  }
  wanted_ = static_cast<qint64>(k);
  // While a decode runs, always queue the wish: the frame in flight may be
  // an older position than the one shown now.
  if (wanted_ != shown_ || source_->busy()) source_->requestFrame(wanted_);
}

}  // namespace md::ui
