// Project files, segment files, recent files, drag and drop, "save
// changes?" and the settings the window remembers (issue #5): the File
// menu's session part. Reading and writing are core's (analysis/Project.h,
// segment/SegmentFile.h); this wires them to the window.
#include "widgets/MainWindow.h"

#include "analysis/PreparedTake.h"
#include "analysis/SettingNames.h"
#include "io/ProjectIO.h"
#include "io/ReadError.h"
#include "model/AlignedCursor.h"
#include "model/Autosave.h"
#include "model/TakeDocument.h"
#include "segment/SegmentFile.h"
#include "widgets/ComparePanel.h"
#include "widgets/MarkerMappingDialog.h"

#include <QAction>
#include <QCloseEvent>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QPushButton>
#include <QSettings>
#include <QStatusBar>
#include <QUndoStack>
#include <QUrl>

namespace md::ui {

namespace {

QSettings userSettings() {
  return QSettings(QStringLiteral("MotionDiff"), QStringLiteral("MotionDiff"));
}

QString projectFilter() { return QObject::tr("MotionDiff project (*.motiondiff);;All files (*)"); }
QString segmentFilter() { return QObject::tr("Segment file (*.csv);;All files (*)"); }

// The error text of a refused file: the reader's sentence names file and problem.
QString reason(const std::exception& e) { return QString::fromStdString(e.what()); }

}  // namespace

void MainWindow::enableAutosave(const QString& folder, int interval_ms) {
  delete autosave_;
  autosave_ = new Autosave(session_, folder, interval_ms, this);
  connect(autosave_, &Autosave::failed, this, [this](const QString& why) {
    say(tr("Could not write the recovery file: %1").arg(why), 8000);
  });
}

bool MainWindow::offerRecovery() {
  if (!autosave_ || autosave_->folder().isEmpty()) return false;
  bool restored = false;
  for (const Autosave::Found& f : Autosave::recoveries(autosave_->folder())) {
    if (!f.error.isEmpty()) {
      // Refused (truncated, another version): said, and set aside so it is
      // not offered again; never deleted, in case someone wants it.
      QFile::rename(f.file, f.file + QStringLiteral(".refused"));
      if (reporter_)
        reporter_(tr("Could not restore a session"),
                  tr("MotionDiff found a session left by a crash but cannot restore it.\n\n%1")
                      .arg(f.error));
      continue;
    }
    const QString project = toQString(f.recovery.project_file);
    const QString when = QString::fromStdString(f.recovery.saved_at);
    const bool yes = !restored && restoreQuestion_ && restoreQuestion_(when, project);
    if (yes) {
      session_->restore(f.recovery.session);
      suggestedProject_ = project;
      restored = true;
      say(tr("Restored the session saved at %1%2; save it to keep it")
              .arg(when, project.isEmpty() ? QString() : tr(" (from %1)").arg(project)),
          0);
    }
    QFile::remove(f.file);  // restored (the new session autosaves anew) or declined
  }
  return restored;
}

void MainWindow::buildProjectActions() {
  restoreQuestion_ = [this](const QString& when, const QString& project) {
    return QMessageBox::question(
               this, tr("Restore the last session?"),
               tr("MotionDiff was closed without saving (last autosave %1%2). Restore the "
                  "session with its takes, segments, notes and settings?")
                   .arg(when, project.isEmpty() ? QString() : tr(", project %1").arg(project)),
               QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
  };
  saveQuestion_ = [this] {
    const auto b = QMessageBox::question(
        this, tr("Save changes?"),
        tr("The session has unsaved changes (segments, notes or takes). Save them as a "
           "project?"),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    return b == QMessageBox::Save      ? SaveAnswer::Save
           : b == QMessageBox::Discard ? SaveAnswer::Discard
                                       : SaveAnswer::Cancel;
  };
  roleQuestion_ = [this](const QString& file) -> std::optional<Role> {
    QMessageBox box(QMessageBox::Question, tr("Reference or target?"),
                    tr("Use \u201C%1\u201D for the reference (expert) or the target (novice)?")
                        .arg(QFileInfo(file).fileName()),
                    QMessageBox::Cancel, this);
    QPushButton* ref = box.addButton(tr("Reference"), QMessageBox::AcceptRole);
    QPushButton* tgt = box.addButton(tr("Target"), QMessageBox::AcceptRole);
    box.exec();
    if (box.clickedButton() == ref) return Role::Reference;
    if (box.clickedButton() == tgt) return Role::Target;
    return std::nullopt;
  };

  // The File menu exists (buildMenus); the session items go at its top and
  // the segment files after the takes.
  QMenu* file = fileMenu_;
  QAction* first = file->actions().isEmpty() ? nullptr : file->actions().first();
  QAction* lastSeparator = nullptr;
  for (QAction* a : file->actions())
    if (a->isSeparator()) lastSeparator = a;

  auto add = [this](const QString& text, const QString& name, auto slot) {
    auto* a = new QAction(text, this);
    a->setObjectName(name);
    connect(a, &QAction::triggered, this, slot);
    return a;
  };
  QAction* newAct =
      add(tr("&New project"), QStringLiteral("newProjectAction"), [this] { newProject(); });
  newAct->setShortcut(QKeySequence::New);
  QAction* openAct = add(tr("Open &project\u2026"), QStringLiteral("openProjectAction"), [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open project"), lastDir_, projectFilter());
    if (path.isEmpty()) return;
    lastDir_ = QFileInfo(path).absolutePath();
    openProject(path);
  });
  openAct->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
  saveProjectAction_ = add(tr("&Save project"), QStringLiteral("saveProjectAction"), [this] {
    if (projectPath().isEmpty())
      chooseAndSaveProject();
    else
      saveProject(projectPath());
  });
  saveProjectAction_->setShortcut(QKeySequence::Save);
  QAction* saveAs = add(tr("Save project &as\u2026"), QStringLiteral("saveProjectAsAction"),
                        [this] { chooseAndSaveProject(); });
  saveAs->setShortcut(QKeySequence::SaveAs);
  recentMenu_ = new QMenu(tr("Open &recent"), this);
  recentMenu_->setObjectName(QStringLiteral("recentMenu"));
  // Rebuilt on show: a file may have vanished since.
  connect(recentMenu_, &QMenu::aboutToShow, this, &MainWindow::rebuildRecentMenu);
  file->insertActions(first, {newAct, openAct});
  file->insertMenu(first, recentMenu_);
  file->insertActions(first, {saveProjectAction_, saveAs});
  file->insertSeparator(first);

  const char* names[4] = {"loadReferenceSegmentsAction", "loadTargetSegmentsAction",
                          "saveReferenceSegmentsAction", "saveTargetSegmentsAction"};
  for (int k = 0; k < 4; ++k) {
    const Role role = k % 2 == 0 ? Role::Reference : Role::Target;
    const bool save = k >= 2;
    const QString text = save ? tr("Save %1 segments\u2026").arg(roleTitle(role).toLower())
                              : tr("Load %1 segments\u2026").arg(roleTitle(role).toLower());
    segmentActions_[k] = add(text, QString::fromLatin1(names[k]),
                             [this, role, save] { chooseSegmentFile(role, save); });
  }
  if (lastSeparator) {
    file->insertSeparator(lastSeparator);
    file->insertActions(lastSeparator, {segmentActions_.begin(), segmentActions_.end()});
  } else {
    file->addSeparator();
    for (QAction* a : segmentActions_) file->addAction(a);
  }

  setAcceptDrops(true);
  connect(document_, &TakeDocument::modifiedChanged, this, [this] { updateTitle(); });
  connect(document_, &TakeDocument::takeChanged, this, &MainWindow::updateProjectActions);
  connect(session_, &Session::takeLoaded, this,
          [this](Role, const PreparedPtr& p) { rememberFile(toQString(p->file)); });
  connect(session_, &Session::projectPathChanged, this, [this](const QString& path) {
    rememberFile(path);
    updateTitle();
  });
  connect(session_, &Session::projectOpened, this, &MainWindow::projectOpened);
  updateProjectActions();
}

void MainWindow::updateProjectActions() {
  for (int k = 0; k < 4; ++k)
    segmentActions_[k]->setEnabled(document_->has(k % 2 == 0 ? Role::Reference : Role::Target));
}

QString MainWindow::decoratedTitle(const QString& title) const {
  QString t = title;
  const QString project = session_->projectPath();
  if (!project.isEmpty()) t += QStringLiteral(" \u2014 ") + QFileInfo(project).fileName();
  if (document_->isModified()) t += QLatin1Char('*');
  return t;
}

bool MainWindow::maybeSave() {
  if (!document_->isModified()) return true;
  switch (saveQuestion_ ? saveQuestion_() : SaveAnswer::Cancel) {
    case SaveAnswer::Save:
      return projectPath().isEmpty() ? chooseAndSaveProject() : saveProject(projectPath());
    case SaveAnswer::Discard:
      return true;
    case SaveAnswer::Cancel:
      break;
  }
  return false;
}

bool MainWindow::mayReplace(Role role) { return !document_->hasEdits(role) || maybeSave(); }

bool MainWindow::chooseAndSaveProject() {
  QString path = QFileDialog::getSaveFileName(
      this, tr("Save project"),
      !projectPath().isEmpty()       ? projectPath()
      : !suggestedProject_.isEmpty() ? suggestedProject_
                                     : lastDir_ + QStringLiteral("/session.motiondiff"),
      projectFilter());
  if (path.isEmpty()) return false;
  if (!isProjectFile(path)) path += QLatin1String(analysis::kProjectExtension);
  lastDir_ = QFileInfo(path).absolutePath();
  return saveProject(path);
}

bool MainWindow::newProject() {
  if (!maybeSave()) return false;
  session_->newProject();
  updateTitle();
  return true;
}

bool MainWindow::saveProject(const QString& path) {
  QString error;
  if (session_->saveProject(path, &error)) {
    updateTitle();
    return true;
  }
  if (reporter_)
    reporter_(tr("Could not save the project"),
              tr("MotionDiff could not save the project \u201C%1\u201D.\n\n%2").arg(path, error));
  return false;
}

bool MainWindow::openProject(const QString& path) {
  // Read first: a file that cannot be opened should not cost the session;
  // then ask to save what would be replaced.
  analysis::Project probe;
  try {
    probe = analysis::readProject(toPath(path));
  } catch (const std::exception& e) {
    if (reporter_)
      reporter_(
          tr("Could not open the project"),
          tr("MotionDiff could not open the project \u201C%1\u201D.\n\n%2").arg(path, reason(e)));
    say(tr("Could not open %1").arg(QFileInfo(path).fileName()), 8000);
    return false;
  }
  if (!maybeSave()) return false;
  session_->openProject(probe, path);
  return true;
}

bool MainWindow::loadSegments(Role role, const QString& csv) {
  QString error;
  if (session_->loadSegments(role, csv, &error)) {
    rememberFile(csv);
    return true;
  }
  if (!error.isEmpty() && reporter_)
    reporter_(tr("Could not load the segments"),
              tr("MotionDiff could not load \u201C%1\u201D as the %2 take's segments.\n\n%3")
                  .arg(csv, roleTitle(role).toLower(), error));
  return false;
}

bool MainWindow::saveSegments(Role role, const QString& csv) {
  QString error;
  if (session_->saveSegments(role, csv, &error)) return true;
  if (!error.isEmpty() && reporter_)
    reporter_(tr("Could not save the segments"),
              tr("MotionDiff could not save the %1 take's segments to \u201C%2\u201D.\n\n%3")
                  .arg(roleTitle(role).toLower(), csv, error));
  return false;
}

void MainWindow::chooseSegmentFile(Role role, bool save) {
  const QString title =
      (save ? tr("Save %1 segments") : tr("Load %1 segments")).arg(roleTitle(role).toLower());
  QString start = lastDir_;
  if (document_->has(role))
    start = QFileInfo(document_->path(role)).absolutePath() + QLatin1Char('/') +
            QFileInfo(document_->path(role)).completeBaseName() + QStringLiteral(".csv");
  const QString path = save ? QFileDialog::getSaveFileName(this, title, start, segmentFilter())
                            : QFileDialog::getOpenFileName(this, title, start, segmentFilter());
  if (path.isEmpty()) return;
  lastDir_ = QFileInfo(path).absolutePath();
  if (save)
    saveSegments(role, path);
  else
    loadSegments(role, path);
}

void MainWindow::openFiles(const QStringList& paths) {
  QStringList takes, csvs;
  for (const QString& p : paths) {
    if (isProjectFile(p)) {
      openProject(p);  // a project replaces the session: the rest is ignored
      return;
    }
    (isSegmentFile(p) ? csvs : takes) << p;
  }
  if (takes.size() >= 2) {
    if (!mayReplace(Role::Reference) || !mayReplace(Role::Target)) return;
    openTake(Role::Reference, takes[0]);
    openTake(Role::Target, takes[1]);
  } else if (takes.size() == 1) {
    std::optional<Role> role;
    if (!document_->has(Role::Reference))
      role = Role::Reference;
    else if (!document_->has(Role::Target))
      role = Role::Target;
    else if (roleQuestion_)
      role = roleQuestion_(takes[0]);
    if (role && mayReplace(*role)) openTake(*role, takes[0]);
  }
  for (const QString& csv : csvs) {
    std::optional<Role> role;
    if (document_->has(Role::Reference) != document_->has(Role::Target))
      role = document_->has(Role::Reference) ? Role::Reference : Role::Target;
    else if (document_->hasBoth() && roleQuestion_)
      role = roleQuestion_(csv);
    if (!role) {
      if (!document_->has(Role::Reference) && !document_->has(Role::Target) && reporter_)
        reporter_(tr("No take for the segments"),
                  tr("Open a take before loading the segment file \u201C%1\u201D.")
                      .arg(QFileInfo(csv).fileName()));
      continue;
    }
    loadSegments(*role, csv);
  }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QMimeData* m = event->mimeData();
  if (m && m->hasUrls())
    for (const QUrl& u : m->urls())
      if (u.isLocalFile()) {
        event->acceptProposedAction();
        return;
      }
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList paths;
  if (const QMimeData* m = event->mimeData())
    for (const QUrl& u : m->urls())
      if (u.isLocalFile()) paths << u.toLocalFile();
  if (paths.isEmpty()) return;
  event->acceptProposedAction();
  openFiles(paths);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeSave()) {
    event->ignore();
    return;
  }
  storeSettings();
  if (autosave_) autosave_->discard();  // a clean quit leaves nothing to recover
  event->accept();
}

void MainWindow::rememberFile(const QString& path) {
  if (!persistent_ || path.isEmpty()) return;
  RecentFiles::add(path);
  if (!QFileInfo(path).isDir()) {
    lastDir_ = QFileInfo(path).absolutePath();
    userSettings().setValue(QStringLiteral("lastDirectory"), lastDir_);
  }
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList files = RecentFiles::list();
  for (const QString& f : files) {
    QAction* a = recentMenu_->addAction(QFileInfo(f).fileName(), this, [this, f] {
      if (isProjectFile(f)) {
        openProject(f);
      } else {
        openFiles({f});
      }
    });
    a->setToolTip(f);
    a->setData(f);
    // Greyed: the file moved or was deleted since (it stays until cleared).
    if (!QFileInfo::exists(f)) {
      a->setEnabled(false);
      a->setText(tr("%1 (missing)").arg(QFileInfo(f).fileName()));
    }
  }
  if (files.isEmpty()) recentMenu_->addAction(tr("No recent files"))->setEnabled(false);
  recentMenu_->addSeparator();
  recentMenu_->addAction(tr("&Clear recent files"), this, [this] {
    RecentFiles::clear();
    rebuildRecentMenu();
  });
}

void MainWindow::restoreSettings() {
  persistent_ = true;
  // Crash safety, every minute by default (settable: autosave/intervalSeconds, 0 off).
  const int every = userSettings().value(QStringLiteral("autosave/intervalSeconds"), 60).toInt();
  enableAutosave(every > 0 ? Autosave::defaultFolder() : QString(), every * 1000);
  setUserMarkerSetFolder(MarkerMappingDialog::defaultFolder());
  QSettings s = userSettings();
  if (const QByteArray g = s.value(QStringLiteral("widgets/geometry")).toByteArray(); !g.isEmpty())
    restoreGeometry(g);
  if (const QByteArray st = s.value(QStringLiteral("widgets/state")).toByteArray(); !st.isEmpty())
    restoreState(st);
  const QString dir = s.value(QStringLiteral("lastDirectory")).toString();
  if (!dir.isEmpty() && QFileInfo(dir).isDir()) lastDir_ = dir;
  const int speed = speed_->findData(s.value(QStringLiteral("playSpeed"), 1.0).toDouble());
  if (speed >= 0) speed_->setCurrentIndex(speed);
  s.beginGroup(QStringLiteral("match"));
  auto word = [&s](const char* key) {
    return s.value(QString::fromLatin1(key)).toString().toStdString();
  };
  if (const auto c = analysis::tryParseWord<features::Criterion>(word("criterion")))
    session_->setCriterion(*c);
  if (const int n = s.value(QStringLiteral("markers"), 0).toInt(); n > 0) session_->setMarkers(n);
  if (const auto m = analysis::tryParseWord<analysis::MatchSettings::Mirror>(word("mirror")))
    session_->setMirror(*m);
  s.endGroup();
  rebuildRecentMenu();
}

void MainWindow::storeSettings() {
  if (!persistent_) return;
  QSettings s = userSettings();
  s.setValue(QStringLiteral("widgets/geometry"), saveGeometry());
  s.setValue(QStringLiteral("widgets/state"), saveState());
  s.setValue(QStringLiteral("lastDirectory"), lastDir_);
  s.setValue(QStringLiteral("playSpeed"), playSpeed());
  s.beginGroup(QStringLiteral("match"));
  const auto& m = session_->settings();
  auto word = [](std::string_view w) { return QString::fromUtf8(w.data(), qsizetype(w.size())); };
  s.setValue(QStringLiteral("criterion"), word(analysis::nameOf(m.criterion.criterion)));
  s.setValue(QStringLiteral("markers"), m.criterion.markers);
  s.setValue(QStringLiteral("mirror"), word(analysis::nameOf(m.mirror)));
  s.endGroup();
}

}  // namespace md::ui
