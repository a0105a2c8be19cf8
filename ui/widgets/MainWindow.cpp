#include "widgets/MainWindow.h"

#include "Theme.h"
#include "analysis/Comparison.h"
#include "analysis/PreparedTake.h"
#include "io/Take.h"
#include "model/AlignedCursor.h"
#include "model/Autosave.h"
#include "model/Playback.h"
#include "model/TakeDocument.h"
#include "view/SceneView.h"
#include "widgets/AboutDialog.h"
#include "widgets/AlignedTimeline.h"
#include "widgets/ComparePanel.h"
#include "widgets/DisplayText.h"
#include "widgets/FindingsPanel.h"
#include "widgets/MarkerMappingDialog.h"
#include "widgets/TakeLegend.h"
#include "widgets/TimelineSlider.h"

#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QImageWriter>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalBlocker>
#include <QSlider>
#include <QStatusBar>
#include <QStyle>
#include <QTableWidget>
#include <QTime>
#include <QTimer>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

// Resources of a static library must be registered by hand (outside any
// namespace: Q_INIT_RESOURCE declares a global function).
static void initUiResources() { Q_INIT_RESOURCE(resources); }

namespace md::ui {

namespace {

QString clockText(double s) {
  if (!(s >= 0)) s = 0;
  const int whole = static_cast<int>(s);
  return QStringLiteral("%1:%2.%3")
      .arg(whole / 60)
      .arg(whole % 60, 2, 10, QLatin1Char('0'))
      .arg(static_cast<int>((s - whole) * 100), 2, 10, QLatin1Char('0'));
}

}  // namespace

MainWindow::MainWindow(TakeLoader::ReadFunction read, QWidget* parent) : QMainWindow(parent) {
  initUiResources();
  session_ = new Session(std::move(read), this);
  document_ = session_->document();
  cursor_ = session_->cursor();
  reporter_ = [this](const QString& title, const QString& text) {
    QMessageBox::warning(this, title, text);
  };
  lastDir_ = QStringLiteral(MOTIONDIFF_DEMO_DIR);
  if (!QFileInfo(lastDir_).isDir()) lastDir_ = QDir::homePath();

  autosave_ = new Autosave(session_, QString(), 0, this);  // off until enableAutosave()
  buildUi();
  buildMenus();
  buildBvhUnitMenu();
  buildProjectActions();
  buildViews();
  buildTimeline();
  buildPlots();

  TakeLoader* loader = session_->loader();
  connect(loader, &TakeLoader::started, this, [this](Role role, const QString& path) {
    busy_->show();
    say(tr("Loading %1 take %2…").arg(roleTitle(role).toLower(), QFileInfo(path).fileName()));
  });
  connect(session_, &Session::takeLoaded, this,
          [this](Role role, const PreparedPtr& p, const QString& note) {
            const Take& take = p->take;
            QString msg = tr("Loaded %1 as %2: %3 frames, %4 markers, %5 Hz")
                              .arg(QString::fromStdString(take.name), roleTitle(role).toLower())
                              .arg(take.frameCount())
                              .arg(take.markerCount())
                              .arg(take.rate_hz);
            if (!p->set_name.empty())
              msg += tr(", marker set %1, %2 segments")
                         .arg(QString::fromStdString(p->set_name))
                         .arg(p->segments.size());
            // A limitation stays in the status bar until the next message.
            if (!note.isEmpty())
              say(msg + QStringLiteral(" — ") + note);
            else
              say(msg, 6000);
          });
  connect(loader, &TakeLoader::failed, this, &MainWindow::onLoadFailed);
  connect(loader, &TakeLoader::idle, busy_, &QWidget::hide);

  connect(document_, &TakeDocument::takeChanged, this, &MainWindow::onTakeChanged);
  connect(document_, &TakeDocument::segmentsChanged, this, [this](Role role) {
    if (role == Role::Reference)
      panel_->setReferenceSegments(document_->segments(role), session_->referenceMotion());
  });
  connect(session_, &Session::referenceMotionChanged, this, [this] {
    panel_->setReferenceSegment(session_->referenceMotion());
    updateActions();
  });
  connect(session_, &Session::settingsChanged, this, [this] {
    const auto& s = session_->settings();
    // Shown, not fed back: the panel's own signal would write its old values.
    const QSignalBlocker block(panel_);
    panel_->setCriterion(s.criterion.criterion);
    panel_->setMarkers(s.criterion.markers);
    panel_->setMirror(s.mirror);
  });
  connect(panel_, &ComparePanel::referenceChosen, session_, &Session::setReferenceMotion);
  connect(panel_, &ComparePanel::settingsChanged, this, [this] {
    session_->setCriterion(panel_->criterion());
    session_->setMarkers(panel_->markers());
    session_->setMirror(panel_->mirror());
    updateActions();
  });
  connect(cursor_, &AlignedCursor::timelineChanged, this, &MainWindow::onTimelineChanged);
  connect(cursor_, &AlignedCursor::framesChanged, this, &MainWindow::onFramesChanged);
  connect(cursor_, &AlignedCursor::stepChanged, this, [this](qint64 step) {
    const QSignalBlocker block(slider_);
    slider_->setValue(static_cast<int>(step));
  });
  connect(slider_, &QSlider::valueChanged, cursor_, [this](int v) { cursor_->setStep(v); });

  connect(session_, &Session::matchStarted, this, [this](const QString& what) {
    panel_->setRunning(true);
    panel_->setStatus(tr("Matching…"));
    say(what);
    updateActions();
  });
  connect(session_, &Session::matchProgress, panel_, &ComparePanel::setProgress);
  connect(session_, &Session::resultChanged, this, &MainWindow::onResultChanged);
  // updateActions() first: without a result it sets the panel's "choose the
  // motion, then Match" hint, which would hide why the match ended.
  connect(session_, &Session::matchCancelled, this, [this] {
    panel_->setRunning(false);
    updateActions();
    panel_->setStatus(tr("Match cancelled."));
  });
  connect(session_, &Session::matchFailed, this, [this](const QString& reason) {
    panel_->setRunning(false);
    updateActions();
    panel_->setStatus(tr("Could not match: %1").arg(reason));
  });
  connect(session_, &Session::matchDone, this, &MainWindow::matchDone);
  connect(session_, &Session::message, this,
          [this](const QString& text, int timeout) { say(text, timeout); });
  connect(panel_, &ComparePanel::rankingRowActivated, session_, &Session::showRankedTarget);
  connect(session_->playback(), &Playback::playingChanged, this, [this](bool playing) {
    playButton_->setIcon(
        style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  });
  connect(session_->playback(), &Playback::speedChanged, this, [this](double v) {
    const int i = speed_->findData(v);
    if (i >= 0 && i != speed_->currentIndex()) speed_->setCurrentIndex(i);
  });

  onTimelineChanged(0);
  onFramesChanged(-1, -1);
  updateTitle();
  updateActions();
  resize(1280, 800);
}

MainWindow::~MainWindow() = default;

void MainWindow::buildUi() {
  setWindowIcon(QIcon(QStringLiteral(":/icons/motiondiff.svg")));
  auto* central = new QWidget(this);
  auto* col = new QVBoxLayout(central);
  col->setContentsMargins(0, 0, 0, 0);
  col->setSpacing(0);

  legend_ = new TakeLegend(central);
  view_ = new SceneView(central);
  for (Role r : kRoles) view_->setColor(r, dancerColor(r));
  col->addWidget(legend_);
  col->addWidget(view_, 1);

  auto* transport = new QWidget(central);
  auto* row = new QHBoxLayout(transport);
  row->setContentsMargins(10, 6, 10, 6);
  playButton_ = new QToolButton(transport);
  playButton_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  playButton_->setToolTip(tr("Play / pause (Space)"));
  playButton_->setAutoRaise(true);
  connect(playButton_, &QToolButton::clicked, this, &MainWindow::togglePlay);
  slider_ = new TimelineSlider(transport);
  slider_->setObjectName(QStringLiteral("frameSlider"));
  slider_->setToolTip(
      tr("Frame (Left/Right step, Home/End); the red mark under it is the aligned pair"));
  timeLabel_ = new QLabel(transport);
  timeLabel_->setMinimumWidth(130);
  timeLabel_->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
  speed_ = new QComboBox(transport);
  speed_->setObjectName(QStringLiteral("speedCombo"));
  speed_->setToolTip(tr("Playback speed"));
  for (double v : {0.25, 0.5, 0.75, 1.0, 1.5, 2.0})
    speed_->addItem(QStringLiteral("%1×").arg(v), v);
  speed_->setCurrentIndex(3);
  connect(speed_, &QComboBox::currentIndexChanged, this,
          [this] { session_->playback()->setSpeed(playSpeed()); });
  row->addWidget(playButton_);
  row->addWidget(slider_, 1);
  row->addWidget(timeLabel_);
  row->addWidget(speed_);
  col->addWidget(transport);
  // What the cursor shows, in words, on its own line (never cut by a status
  // message): frames count from 0, as in the segment files, with seconds.
  frameStatus_ = new QLabel(central);
  frameStatus_->setObjectName(QStringLiteral("frameReadout"));
  frameStatus_->setContentsMargins(14, 0, 14, 4);
  frameStatus_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  frameStatus_->setStyleSheet(QStringLiteral("color: palette(mid);"));
  // Never widens the window (its text changes every frame).
  frameStatus_->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
  col->addWidget(frameStatus_);
  setCentralWidget(central);

  // Match / Cancel: toolbar and menu share the actions.
  matchAction_ = new QAction(style()->standardIcon(QStyle::SP_BrowserReload), tr("&Match"), this);
  matchAction_->setObjectName(QStringLiteral("matchAction"));
  matchAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_M));
  matchAction_->setStatusTip(tr("Align the reference motion with the most similar target motion"));
  connect(matchAction_, &QAction::triggered, this, &MainWindow::startMatch);
  cancelAction_ =
      new QAction(style()->standardIcon(QStyle::SP_BrowserStop), tr("&Cancel match"), this);
  cancelAction_->setObjectName(QStringLiteral("cancelAction"));
  cancelAction_->setShortcut(QKeySequence(Qt::Key_Escape));
  connect(cancelAction_, &QAction::triggered, this, &MainWindow::cancelMatch);
  QToolBar* bar = addToolBar(tr("Analysis"));
  bar->setObjectName(QStringLiteral("analysisToolBar"));
  bar->setMovable(false);
  bar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
  bar->addAction(matchAction_);
  bar->addAction(cancelAction_);

  panel_ = new ComparePanel(matchAction_, cancelAction_, this);
  auto* dock = new QDockWidget(tr("Comparison"), this);
  dock->setObjectName(QStringLiteral("compareDock"));
  dock->setFeatures(QDockWidget::NoDockWidgetFeatures);
  // Scrolls rather than forcing the window taller than a laptop screen.
  auto* scroll = new QScrollArea(dock);
  scroll->setWidget(panel_);
  scroll->setWidgetResizable(true);
  scroll->setFrameShape(QFrame::NoFrame);
  // Sideways too when the panel grows wider than the dock later (longer
  // motion labels from another lab): nothing is ever cut off unreachably.
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
  dock->setWidget(scroll);
  // As wide as the panel needs at first: a narrower dock cut off the Cancel
  // button and the tables' last columns at the default 1280-pixel window.
  dock->setMinimumWidth(std::max(
      350, panel_->minimumSizeHint().width() + scroll->verticalScrollBar()->sizeHint().width()));
  addDockWidget(Qt::RightDockWidgetArea, dock);
  // The comparison panel runs the full height; the plots dock below the view
  // only, so together they still fit a 1280 x 800 screen.
  setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);
  setCorner(Qt::TopRightCorner, Qt::RightDockWidgetArea);

  busy_ = new QProgressBar(this);
  busy_->setRange(0, 0);  // indeterminate: the reader reports no progress yet
  busy_->setMaximumWidth(120);
  busy_->hide();
  statusBar()->addPermanentWidget(busy_);

  // Every message, in full, with its time (View > Message log): a status bar
  // line may be too short for a file name and a reason.
  messageLog_ = new QPlainTextEdit(this);
  messageLog_->setObjectName(QStringLiteral("messageLog"));
  messageLog_->setReadOnly(true);
  messageLog_->setMaximumBlockCount(2000);
  auto* logDock = new QDockWidget(tr("Message log"), this);
  logDock->setObjectName(QStringLiteral("messageLogDock"));
  logDock->setWidget(messageLog_);
  addDockWidget(Qt::BottomDockWidgetArea, logDock);
  logDock->hide();
}

void MainWindow::say(const QString& text, int timeout_ms) {
  statusBar()->showMessage(text, timeout_ms);
  statusBar()->setToolTip(text);
  if (text.isEmpty() || text == lastLogged_) return;
  lastLogged_ = text;
  messageLog_->appendPlainText(QStringLiteral("%1  %2").arg(
      QTime::currentTime().toString(QStringLiteral("HH:mm:ss")), text));
}

void MainWindow::buildMenus() {
  // The menus other parts add to (MainWindow*.cpp), kept as members.
  QMenu* file = fileMenu_ = menuBar()->addMenu(tr("&File"));
  file->setObjectName(QStringLiteral("fileMenu"));
  QAction* openRef = file->addAction(tr("Open &reference\u2026"), this,
                                     [this] { chooseAndOpen(Role::Reference); });
  openRef->setShortcut(QKeySequence::Open);
  openRef->setStatusTip(tr("Open the expert's take"));
  QAction* openTgt =
      file->addAction(tr("Open &target\u2026"), this, [this] { chooseAndOpen(Role::Target); });
  openTgt->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  openTgt->setStatusTip(tr("Open the novice's take"));
  // Also on the toolbar, first: opening the two takes is where a session starts.
  if (auto* bar = findChild<QToolBar*>(QStringLiteral("analysisToolBar"))) {
    openRef->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
    openRef->setIconText(tr("Expert…"));
    openRef->setObjectName(QStringLiteral("openReferenceAction"));
    openTgt->setIcon(style()->standardIcon(QStyle::SP_DialogOpenButton));
    openTgt->setIconText(tr("Novice…"));
    openTgt->setObjectName(QStringLiteral("openTargetAction"));
    QAction* first = bar->actions().isEmpty() ? nullptr : bar->actions().first();
    bar->insertAction(first, openRef);
    bar->insertAction(first, openTgt);
    bar->insertSeparator(first);
  }
  file->addSeparator();
  exportMenu_ = file->addMenu(tr("&Export"));
  exportMenu_->setObjectName(QStringLiteral("exportMenu"));
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
  quit->setShortcut(QKeySequence::Quit);
  quit->setMenuRole(QAction::QuitRole);

  QMenu* edit = editMenu_ = menuBar()->addMenu(tr("&Edit"));
  edit->setObjectName(QStringLiteral("editMenu"));
  QAction* undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  undo->setObjectName(QStringLiteral("undoAction"));
  QAction* redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  redo->setObjectName(QStringLiteral("redoAction"));
  edit->addAction(undo);
  edit->addAction(redo);

  QMenu* view = viewMenu_ = menuBar()->addMenu(tr("&View"));
  view->setObjectName(QStringLiteral("viewMenu"));
  QAction* reset = view->addAction(tr("&Reset camera"), view_, &SceneView::resetCamera);
  reset->setShortcut(QKeySequence(Qt::Key_R));
  if (auto* logDock = findChild<QDockWidget*>(QStringLiteral("messageLogDock"))) {
    QAction* log = logDock->toggleViewAction();
    log->setObjectName(QStringLiteral("messageLogAction"));
    log->setStatusTip(tr("Every message of this session, in full"));
    view->addAction(log);
  }

  QMenu* analysis = menuBar()->addMenu(tr("&Analysis"));
  analysis->addAction(matchAction_);
  analysis->addAction(cancelAction_);
  analysis->addSeparator();
  mapMarkersAction_ =
      analysis->addAction(tr("Map the take's &markers\u2026"), this, [this] { mapMarkers(); });
  mapMarkersAction_->setObjectName(QStringLiteral("mapMarkersAction"));
  mapMarkersAction_->setStatusTip(
      tr("Tell MotionDiff which of the active take's markers are the pelvis (and name them): "
         "saved as your own marker set and used for takes with these labels"));

  QMenu* play = playMenu_ = menuBar()->addMenu(tr("&Playback"));
  play->setObjectName(QStringLiteral("playbackMenu"));
  playAction_ = play->addAction(tr("&Play / pause"), this, &MainWindow::togglePlay);
  playAction_->setShortcut(QKeySequence(Qt::Key_Space));
  auto stepBy = [this](qint64 n) { session_->playback()->stepBy(n); };
  play->addAction(tr("Step &back"), this, [stepBy] { stepBy(-1); })
      ->setShortcut(QKeySequence(Qt::Key_Left));
  play->addAction(tr("Step &forward"), this, [stepBy] { stepBy(1); })
      ->setShortcut(QKeySequence(Qt::Key_Right));
  play->addAction(tr("&Start"), this, [this] { cursor_->setStep(0); })
      ->setShortcut(QKeySequence(Qt::Key_Home));
  play->addAction(tr("&End"), this, [this] { cursor_->setStep(cursor_->stepCount() - 1); })
      ->setShortcut(QKeySequence(Qt::Key_End));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->setObjectName(QStringLiteral("helpMenu"));
  QAction* about = help->addAction(tr("&About MotionDiff"), this, [this] {
    AboutDialog dialog(this);
    dialog.exec();
  });
  about->setObjectName(QStringLiteral("aboutAction"));
  about->setMenuRole(QAction::AboutRole);
}

void MainWindow::openTake(Role role, const QString& path, const QString& segments) {
  session_->openTake(role, path, segments);
}

void MainWindow::setErrorReporter(ErrorReporter reporter) { reporter_ = std::move(reporter); }

void MainWindow::setUserMarkerSetFolder(const QString& folder) {
  session_->loader()->setUserMarkerSetFolder(folder);
}

bool MainWindow::mapMarkers(std::optional<Role> which) {
  const Role role = which ? *which : alignedTimeline_->activeRole();
  const PreparedPtr p = document_->prepared(role);
  if (!p) return false;
  QString folder = session_->loader()->userMarkerSetFolder();
  if (folder.isEmpty()) folder = MarkerMappingDialog::defaultFolder();
  QStringList labels;
  for (const auto& n : p->take.names) labels << QString::fromStdString(n);
  MarkerMappingDialog dialog(labels, folder, this);
  dialog.setWindowTitle(tr("Map the %1 take's markers").arg(roleTitle(role).toLower()));
  if (mappingShown_) mappingShown_(dialog);  // tests fill it in
  if (dialog.result() != QDialog::Accepted && dialog.exec() != QDialog::Accepted) return false;
  if (dialog.savedFile().isEmpty() || !mayReplace(role)) return false;
  // The same file again: the loader now finds the coach's set for its labels.
  session_->loader()->setUserMarkerSetFolder(folder);
  say(tr("Saved your marker set %1; reopening %2 with it")
          .arg(QDir::toNativeSeparators(dialog.savedFile()),
               QFileInfo(document_->path(role)).fileName()),
      8000);
  openTake(role, document_->path(role));
  return true;
}

void MainWindow::chooseAndOpen(Role role) {
  const QString path = QFileDialog::getOpenFileName(
      this, tr("Open %1 take (%2)").arg(roleTitle(role).toLower(), roleSubject(role)), lastDir_,
      tr("Motion capture (*.c3d *.C3D *.trc *.bvh);;All files (*)"));
  if (path.isEmpty() || !mayReplace(role)) return;
  lastDir_ = QFileInfo(path).absolutePath();
  openTake(role, path);
}

void MainWindow::onTakeChanged(Role role) {
  const TakePtr take = document_->take(role);
  const PreparedPtr prepared = document_->prepared(role);
  view_->setMarkerColors(Role::Target, {});
  view_->setTake(role, take);
  if (prepared) view_->setBones(role, prepared->model.links);
  if (prepared) view_->setWaist(role, prepared->model.waist);  // Overlay / Ghost layouts
  legend_->setTake(role, take);
  // The cursor may have placed the frames before the view had the take (the
  // session hears of a new take first): show them now, or the dancer stays
  // undrawn until the cursor next moves.
  onFramesChanged(cursor_->frame(Role::Reference), cursor_->frame(Role::Target));
  updateActions();
  updateTitle();
}

void MainWindow::onTimelineChanged(qint64 steps) {
  const QSignalBlocker block(slider_);
  if (cursor_->isAligned())
    slider_->setAlignedRange(
        cursor_->stepOfPathIndex(0),
        cursor_->stepOfPathIndex(static_cast<qint64>(cursor_->path().size()) - 1));
  else
    slider_->setAlignedRange(-1, -1);
  slider_->setRange(0, static_cast<int>(std::max<qint64>(0, steps - 1)));
  slider_->setPageStep(static_cast<int>(std::max(1.0, std::round(cursor_->stepRate()))));
  slider_->setValue(static_cast<int>(cursor_->step()));
  slider_->setEnabled(steps > 1);
  playButton_->setEnabled(steps > 1);
}

void MainWindow::onFramesChanged(qint64 reference, qint64 target) {
  showDifferencesAtCursor();
  view_->showFrames(reference, target);
  for (Role r : kRoles) legend_->setFrame(r, cursor_->frame(r), view_->visibleMarkerCount(r));
  const double total = cursor_->timeAt(std::max<qint64>(0, cursor_->stepCount() - 1));
  timeLabel_->setText(
      QStringLiteral("%1 / %2").arg(clockText(cursor_->time_s()), clockText(total)));
  frameStatus_->setText(frameStatus());
}

QString MainWindow::frameStatus() const {
  if (cursor_->stepCount() == 0) return tr("No takes loaded");
  QStringList parts;
  switch (cursor_->phase()) {
    case AlignedCursor::Phase::Unaligned:
      break;
    case AlignedCursor::Phase::Before:
      parts << tr("before the aligned pair");
      break;
    case AlignedCursor::Phase::Aligned:
      parts << tr("aligned point %1 of 0\u2013%2")
                   .arg(cursor_->pathIndex())
                   .arg(cursor_->path().size() - 1);
      break;
    case AlignedCursor::Phase::After:
      parts << tr("after the aligned pair");
      break;
  }
  for (Role r : kRoles) {
    const TakePtr take = document_->take(r);
    const qint64 f = cursor_->frame(r);
    if (take && f >= 0)
      parts << tr("%1 frame %2 of 0\u2013%3 (%4)")
                   .arg(roleSubject(r))
                   .arg(f)
                   .arg(take->frameCount() - 1)
                   .arg(secondsText(f, take->rate_hz));
  }
  QString s = parts.join(QStringLiteral("  \u00B7  "));
  if (!s.isEmpty()) s[0] = s[0].toUpper();
  return s;
}

void MainWindow::onLoadFailed(Role role, const QString& path, const QString& reason) {
  const QString title = tr("Could not open the %1 take").arg(roleTitle(role).toLower());
  const QString text =
      tr("MotionDiff could not open \u201C%1\u201D as the %2 take (%3).\n\n%4")
          .arg(QFileInfo(path).fileName(), roleTitle(role).toLower(), roleSubject(role), reason);
  say(tr("Could not open %1").arg(QFileInfo(path).fileName()), 8000);
  emit loadFailed(role, path, text);
  if (reporter_) reporter_(title, text);
}

void MainWindow::togglePlay() { session_->playback()->toggle(); }

void MainWindow::updateTitle() {
  auto name = [this](Role r) {
    const TakePtr t = document_->take(r);
    return t ? QString::fromStdString(t->name) : QStringLiteral("\u2014");
  };
  if (!document_->has(Role::Reference) && !document_->has(Role::Target))
    setWindowTitle(QStringLiteral("MotionDiff"));
  else
    setWindowTitle(QStringLiteral("MotionDiff \u2014 %1 vs %2")
                       .arg(name(Role::Reference), name(Role::Target)));
  setWindowTitle(decoratedTitle(windowTitle()));  // Project (MainWindowProject.cpp)
}

QSlider* MainWindow::slider() const { return slider_; }

double MainWindow::playSpeed() const {
  const double v = speed_->currentData().toDouble();
  return v > 0 ? v : 1.0;
}

bool MainWindow::selectReferenceSegment(const QString& label) {
  return session_->selectReferenceMotion(label);
}

void MainWindow::updateActions() {
  mapMarkersAction_->setEnabled(document_->has(Role::Reference) || document_->has(Role::Target));
  const bool running = session_->matcher()->isRunning();
  const bool canMatch = document_->hasModel(Role::Reference) && document_->hasModel(Role::Target);
  matchAction_->setEnabled(canMatch && !running);
  cancelAction_->setEnabled(running);
  if (running) return;
  if (!document_->hasBoth())
    panel_->setStatus(tr("Load both takes, then Match."));
  else if (!canMatch)
    panel_->setStatus(tr("Matching needs a recognised marker set in both takes."));
  else if (!session_->result())
    panel_->setStatus(tr("Both takes are loaded: choose the reference motion, then Match."));
}

void MainWindow::startMatch() { session_->startMatch(); }

void MainWindow::cancelMatch() { session_->cancelMatch(); }

void MainWindow::showRankedTarget(int row) { session_->showRankedTarget(row); }

void MainWindow::onResultChanged(const MatchResultPtr& r) {
  panel_->setRunning(session_->matcher()->isRunning());
  panel_->showResult(r.get());
  if (!r) {
    showDifferencesAtCursor();
    updateActions();
    return;
  }
  const auto& a = r->alignment;
  // Criterion auto: what was chosen and why, as the CLI prints it.
  const QString choice = r->choice.empty() ? QString() : QString::fromStdString(r->choice) + "\n";
  panel_->setStatus(tr("%1%2. Path of %3 points, %4 s.")
                        .arg(choice)
                        .arg(QString::fromStdString(analysis::summaryLine(*r)))
                        .arg(a.path.size())
                        .arg(r->elapsed_ms / 1000.0, 0, 'f', 1));
  view_->resetCamera();  // frame both dancers at the start of the aligned pair
  updateActions();
}

void MainWindow::showDifferencesAtCursor() {
  const qint64 p = cursor_->pathIndex();
  const MatchResultPtr match = session_->result();
  if (!match || p < 0 || static_cast<size_t>(p) >= match->differences.points()) {
    view_->setMarkerColors(Role::Target, {});
    panel_->showDifferences(
        match ? tr("Outside the aligned pair: each take plays its own time.") : tr("No match yet."),
        {});
    return;
  }
  const analysis::Differences& d = match->differences;
  std::vector<QRgb> colors(static_cast<size_t>(d.markers), 0);  // alpha 0: dancer colour
  for (int m = 0; m < d.markers; ++m)
    if (const float v = d.at(static_cast<size_t>(p), m); std::isfinite(v))
      colors[static_cast<size_t>(m)] = differenceColor(v, d.scale_mm).rgb();
  view_->setMarkerColors(Role::Target, std::move(colors));
  std::vector<ComparePanel::Row> rows;
  for (const auto& e : d.top(static_cast<size_t>(p), 5))
    rows.push_back({QString::fromStdString(d.names[static_cast<size_t>(e.marker)]), e.mm,
                    differenceColor(e.mm, d.scale_mm),
                    QString::fromStdString(analysis::markerTitle(d, e.marker))});
  // Points count from 0, as the difference table's path_index; a mirrored
  // pair states its rule (analysis/Differences.h).
  panel_->showDifferences(
      tr("Aligned point %1 of 0\u2013%2: mean distance %3 mm. Most different:%4")
          .arg(p)
          .arg(cursor_->path().size() - 1)
          .arg(std::lround(d.mean(static_cast<size_t>(p))))
          .arg(match->mirrored ? tr("\nNovice mirrored: the novice's left is compared with the "
                                    "expert's right.")
                               : QString()),
      rows);
}

QImage MainWindow::renderWindow() {
  // Lay out what changed just before (legend text, status) so the grab shows it.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  // A match just made: the findings' rows laid out, and drawn, which the list
  // does only once the event loop has run after they changed (a grab at once
  // after the match showed an empty list).
  findings_->finishLayout();
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  QPixmap shot = grab();
  // Draw the GL view's own framebuffer over its place in the window grab.
  const QImage gl = view_->grabFramebuffer();
  QPainter p(&shot);
  p.drawImage(QRect(view_->mapTo(this, QPoint(0, 0)), view_->size()), gl);
  p.end();
  return shot.toImage();
}

bool MainWindow::saveScreenshot(const QString& path, QString* error) {
  const QImage img = renderWindow();
  QImageWriter writer(path, "png");
  if (img.isNull() || !writer.write(img)) {
    if (error) *error = img.isNull() ? tr("nothing to grab") : writer.errorString();
    return false;
  }
  return true;
}

}  // namespace md::ui
