#include "io/ProjectIO.h"

#include "analysis/PreparedTake.h"
#include "model/TakeDocument.h"

#include <QFileInfo>
#include <QSettings>
#include <QUndoStack>

namespace md::ui {

namespace {

const char* kRecentKey = "recentFiles";

QSettings store() { return QSettings(QStringLiteral("MotionDiff"), QStringLiteral("MotionDiff")); }

}  // namespace

std::filesystem::path toPath(const QString& s) { return std::filesystem::path(s.toStdString()); }

QString toQString(const std::filesystem::path& p) { return QString::fromStdString(p.string()); }

bool isProjectFile(const QString& path) {
  return path.endsWith(QLatin1String(analysis::kProjectExtension), Qt::CaseInsensitive);
}

bool isSegmentFile(const QString& path) {
  return path.endsWith(QLatin1String(".csv"), Qt::CaseInsensitive);
}

analysis::Project projectFromDocument(const TakeDocument& doc, const ProjectState& state) {
  analysis::Project p;
  p.settings = state.settings;
  p.pair = state.pair;
  p.view = state.view;
  for (Role r : kRoles) {
    analysis::ProjectTake& t = r == Role::Reference ? p.reference : p.target;
    if (!doc.has(r)) continue;
    t.file = toPath(QFileInfo(doc.path(r)).absoluteFilePath());
    // Always the document's list: the project holds what the coach saw.
    t.segments = doc.segments(r);
    t.notes = doc.notes(r);
  }
  return p;
}

void applyProjectToDocument(TakeDocument& doc, const analysis::Project& project) {
  for (Role r : kRoles) {
    const analysis::ProjectTake& t = r == Role::Reference ? project.reference : project.target;
    if (!doc.has(r)) continue;
    if (t.segments) doc.replaceSegments(r, *t.segments, QObject::tr("Project segments"));
    doc.replaceNotes(r, t.notes, QObject::tr("Project notes"));
  }
  // Undoing the replace would bring back the take's CSV segments: not an
  // edit of the coach's, so it is not offered.
  doc.undoStack()->clear();
  doc.markSaved();
}

QStringList RecentFiles::list() { return store().value(QLatin1String(kRecentKey)).toStringList(); }

void RecentFiles::add(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  QStringList l = list();
  l.removeAll(abs);
  l.prepend(abs);
  while (l.size() > kMax) l.removeLast();
  store().setValue(QLatin1String(kRecentKey), l);
}

void RecentFiles::remove(const QString& path) {
  QStringList l = list();
  l.removeAll(path);
  store().setValue(QLatin1String(kRecentKey), l);
}

void RecentFiles::clear() { store().remove(QLatin1String(kRecentKey)); }

}  // namespace md::ui
