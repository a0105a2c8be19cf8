#include "widgets/AnglePlot.h"

#include "model/AlignedCursor.h"
#include "report/Describe.h"
#include "report/PlotFile.h"
#include "report/Plots.h"

#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QSignalBlocker>
#include <QVBoxLayout>

#include <algorithm>
#include <filesystem>

namespace md::ui {

AnglePlot::AnglePlot(AlignedCursor* cursor, QWidget* parent) : QWidget(parent), cursor_(cursor) {
  joints_ = new QComboBox(this);
  joints_->setObjectName(QStringLiteral("jointCombo"));
  joints_->setToolTip(tr("The joint whose angle is plotted"));
  joints_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  empty_ = new QLabel(tr("No match yet: the joint angles of both dancers appear here."), this);
  empty_->setAlignment(Qt::AlignCenter);
  empty_->setWordWrap(true);
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(4, 2, 4, 2);
  layout->addWidget(joints_, 0, Qt::AlignLeft);
  layout->addWidget(empty_, 1);
  layout->addStretch(1);  // keeps the combo on top; the plot is painted below it
  joints_->hide();
  setCursor(Qt::CrossCursor);
  setMinimumSize(320, 160);
  connect(joints_, &QComboBox::currentIndexChanged, this, [this] { rebuild(); });
  connect(cursor_, &AlignedCursor::stepChanged, this, &AnglePlot::onStep);
  connect(cursor_, &AlignedCursor::alignmentChanged, this, &AnglePlot::onStep);
}

void AnglePlot::setResult(MatchResultPtr result) {
  result_ = std::move(result);
  highlight_.reset();
  {
    const QSignalBlocker block(joints_);
    joints_->clear();
    if (result_ && result_->findings) {
      const auto& F = *result_->findings;
      for (size_t k = 0; k < F.quantities.joints.size(); ++k)
        joints_->addItem(report::jointTitle(F.quantities.joints[k], F.mirrored),
                         static_cast<int>(k));
      const auto first = report::reportedJoints(reportInput(result_), 1);
      if (!first.empty()) joints_->setCurrentIndex(joints_->findData(first.front()));
    }
  }
  const bool any = joints_->count() > 0;
  joints_->setVisible(any);
  empty_->setVisible(!any);
  empty_->setText(result_ && !any
                      ? tr("This match has no joint angle both takes share.")
                      : tr("No match yet: the joint angles of both dancers appear here."));
  rebuild();
}

bool AnglePlot::setJoint(int joint) {
  const int row = joints_->findData(joint);
  if (row < 0) return false;
  joints_->setCurrentIndex(row);  // rebuilds
  return true;
}

int AnglePlot::joint() const { return joints_->count() ? joints_->currentData().toInt() : -1; }

void AnglePlot::setHighlight(std::optional<report::Span> span) {
  highlight_ = span;
  cache_ = QPixmap();
  update();
}

void AnglePlot::rebuild() {
  plot_.reset();
  times_.clear();
  cache_ = QPixmap();
  // A tab behind the differences most of the time: the curves are made
  // when it shows, not on the GUI thread's turn that brings a match.
  stale_ = !isVisible();
  if (stale_) return;
  if (result_ && result_->findings && joint() >= 0) {
    report::LinePlot p = report::anglePlot(reportInput(result_), joint());
    // On screen the dock says what and the window which pair: the curves only.
    p.title.clear();
    p.subtitle.clear();
    p.footer.clear();
    plot_ = std::move(p);
    times_ = report::pathTimes(result_->alignment, result_->reference_rate_hz);
  }
  onStep();
  update();
}

QRectF AnglePlot::plotArea() const {
  const double top = joints_->isVisible() ? joints_->geometry().bottom() + 2 : 0;
  return QRectF(0, top, width(), height() - top);
}

QPointF AnglePlot::position(double t_s, double degrees) const { return frame_.map(t_s, degrees); }

bool AnglePlot::cursorOnOurPath() const {
  return result_ && cursor_->follows(result_->alignment.path);
}

void AnglePlot::onStep() {
  const qint64 p = cursorOnOurPath() ? cursor_->pathIndex() : -1;
  std::optional<double> x;
  if (p >= 0 && plot_ && static_cast<size_t>(p) < times_.size()) {
    cursorTime_ = times_[static_cast<size_t>(p)];
    x = frame_.map(cursorTime_, frame_.y0).x();
  }
  if (x == cursorX_) return;
  // Only the old and the new line are repainted (from the cache).
  const double h = height();
  if (cursorX_) update(QRectF(*cursorX_ - 3, 0, 6, h).toAlignedRect());
  cursorX_ = x;
  if (cursorX_) update(QRectF(*cursorX_ - 3, 0, 6, h).toAlignedRect());
}

void AnglePlot::showEvent(QShowEvent*) {
  if (stale_) rebuild();
}

void AnglePlot::resizeEvent(QResizeEvent*) {
  cache_ = QPixmap();
  cursorX_.reset();
  // The frame follows the new size at the next paint; the line then.
  QMetaObject::invokeMethod(this, &AnglePlot::onStep, Qt::QueuedConnection);
}

void AnglePlot::paintEvent(QPaintEvent* e) {
  if (!plot_) return;
  const qreal dpr = devicePixelRatioF();
  if (cache_.isNull() || cache_.size() != size() * dpr) {
    cache_ = QPixmap(size() * dpr);
    cache_.setDevicePixelRatio(dpr);
    cache_.fill(palette().window().color());
    QPainter cp(&cache_);
    report::PlotStyle st;
    const double base = font().pixelSize() > 0 ? font().pixelSize() : font().pointSizeF() * 4 / 3;
    st.text = base;
    st.ticks = base * 0.9;
    frame_ = report::paintPlot(cp, plotArea(), *plot_, st);
    if (highlight_) {
      const QPointF a = frame_.map(highlight_->x0, frame_.y1),
                    b = frame_.map(highlight_->x1, frame_.y0);
      cp.setPen(QPen(QColor(0xd8, 0x14, 0x5a), 2.0, Qt::DashLine));
      cp.setBrush(Qt::NoBrush);
      cp.drawRect(QRectF(a, b).normalized().intersected(frame_.data));
    }
    if (cursorOnOurPath() && cursor_->pathIndex() >= 0 &&
        static_cast<size_t>(cursor_->pathIndex()) < times_.size())
      cursorX_ = frame_.map(times_[static_cast<size_t>(cursor_->pathIndex())], frame_.y0).x();
  }
  QPainter p(this);
  p.setClipRegion(e->region());
  p.drawPixmap(0, 0, cache_);
  if (cursorX_) {
    p.setPen(QPen(QColor(20, 20, 20), 1.5));
    p.drawLine(QPointF(*cursorX_, frame_.data.top()), QPointF(*cursorX_, frame_.data.bottom()));
  }
}

void AnglePlot::seekTo(const QPointF& pos) {
  if (!plot_ || !cursorOnOurPath() || times_.empty()) return;
  if (!frame_.data.adjusted(-4, -4, 4, 4).contains(pos)) return;
  const double t = frame_.xAt(pos.x());
  const auto it = std::lower_bound(times_.begin(), times_.end(), t);
  qint64 p = it == times_.end() ? static_cast<qint64>(times_.size()) - 1 : it - times_.begin();
  if (p > 0 && it != times_.end() && t - times_[static_cast<size_t>(p - 1)] <= *it - t) --p;
  cursor_->setStep(cursor_->stepOfPathIndex(p));
}

void AnglePlot::mousePressEvent(QMouseEvent* e) {
  if (e->button() == Qt::LeftButton) seekTo(e->position());
}

void AnglePlot::mouseMoveEvent(QMouseEvent* e) {
  if (e->buttons() & Qt::LeftButton) seekTo(e->position());
}

bool AnglePlot::exportImage(const QString& path, QString* error) const {
  auto fail = [&](const QString& why) {
    if (error) *error = why;
    return false;
  };
  if (!result_ || !result_->findings || joint() < 0)
    return fail(tr("There is no joint-angle plot to export: match the takes first."));
  const std::filesystem::path file = QFile::encodeName(path).toStdString();
  if (!report::imageFormatOf(file))
    return fail(tr("%1: choose a .png, .svg or .pdf file name").arg(path));
  try {
    report::writePlot(file, report::anglePlot(reportInput(result_), joint()));
  } catch (const std::exception& e) {
    return fail(QString::fromStdString(e.what()));
  }
  return true;
}

}  // namespace md::ui
