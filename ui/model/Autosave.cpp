#include "model/Autosave.h"

#include "io/ProjectIO.h"
#include "model/AlignedCursor.h"
#include "model/Playback.h"
#include "model/Session.h"
#include "model/TakeDocument.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>
#include <QTimer>

#include <unistd.h>
#include <cerrno>
#include <csignal>

namespace md::ui {

namespace {

constexpr const char* kPrefix = "session-";

bool processAlive(int64_t pid) {
  if (pid <= 0) return false;
  if (pid == static_cast<int64_t>(::getpid())) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

Autosave::Autosave(Session* session, QString folder, int interval_ms, QObject* parent)
    : QObject(parent), session_(session), folder_(std::move(folder)), timer_(new QTimer(this)) {
  timer_->setInterval(interval_ms);
  connect(timer_, &QTimer::timeout, this, [this] { saveNow(); });
  auto touch = [this] { dirty_ = true; };
  TakeDocument* doc = session_->document();
  connect(doc, &TakeDocument::segmentsChanged, this, touch);
  connect(doc, &TakeDocument::notesChanged, this, touch);
  connect(doc, &TakeDocument::takeChanged, this, touch);
  connect(doc, &TakeDocument::modifiedChanged, this, [this](bool modified) {
    dirty_ = true;
    if (!modified) saveNow();  // saved: nothing left to recover
  });
  connect(session_, &Session::settingsChanged, this, touch);
  connect(session_, &Session::referenceMotionChanged, this, touch);
  if (!folder_.isEmpty() && interval_ms > 0) timer_->start();
}

Autosave::~Autosave() = default;

QString Autosave::defaultFolder() {
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/recovery");
}

QString Autosave::file() const {
  if (folder_.isEmpty()) return {};
  return QDir(folder_).filePath(QStringLiteral("%1%2.json").arg(kPrefix).arg(::getpid()));
}

void Autosave::setInterval(int ms) {
  timer_->setInterval(ms);
  if (!folder_.isEmpty() && ms > 0)
    timer_->start();
  else
    timer_->stop();
}

int Autosave::interval() const { return timer_->interval(); }

bool Autosave::saveNow() {
  if (folder_.isEmpty()) return false;
  if (!session_->isModified()) {
    // Nothing the coach made is unsaved: nothing to recover.
    QFile::remove(file());
    dirty_ = false;
    return false;
  }
  if (!dirty_) return false;
  analysis::Recovery r;
  ProjectState st;
  st.settings = session_->settings();
  st.pair.reference = session_->referenceMotion();
  if (auto picked = session_->pickedTarget(); picked && st.pair.reference) st.pair.target = picked;
  st.view = analysis::ProjectView{session_->cursor()->step(), session_->playback()->speed()};
  r.session = projectFromDocument(*session_->document(), st);
  r.project_file = toPath(session_->projectPath());
  r.saved_at = QDateTime::currentDateTime().toString(Qt::ISODate).toStdString();
  r.pid = static_cast<int64_t>(::getpid());
  try {
    QDir().mkpath(folder_);
    analysis::writeRecovery(toPath(file()), r);
  } catch (const std::exception& e) {
    emit failed(QString::fromStdString(e.what()));
    return false;
  }
  dirty_ = false;
  emit written(file());
  return true;
}

void Autosave::discard() {
  timer_->stop();
  if (!folder_.isEmpty()) QFile::remove(file());
}

std::vector<Autosave::Found> Autosave::recoveries(const QString& folder) {
  std::vector<Found> out;
  if (folder.isEmpty()) return out;
  const QDir dir(folder);
  const QStringList files =
      dir.entryList({QStringLiteral("%1*.json").arg(kPrefix)}, QDir::Files, QDir::Time);
  for (const QString& name : files) {
    Found f;
    f.file = dir.filePath(name);
    // The process id is in the name: a running MotionDiff's file is its own.
    bool ok = false;
    const int64_t pid = name.mid(int(qstrlen(kPrefix))).chopped(5).toLongLong(&ok);
    if (ok && processAlive(pid)) continue;
    try {
      f.recovery = analysis::readRecovery(toPath(f.file));
    } catch (const std::exception& e) {
      f.error = QString::fromStdString(e.what());
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace md::ui
