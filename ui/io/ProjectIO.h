// Between the GUI's session (TakeDocument plus what the window holds: match
// settings, the pair shown, the cursor) and core's project file, and the
// list of recently used files. Core owns the format (analysis/Project.h);
// this only moves data across.
#pragma once

#include "analysis/Project.h"

#include <QString>
#include <QStringList>

#include <filesystem>
#include <optional>

namespace md::ui {

class TakeDocument;

// The window's part of a project.
struct ProjectState {
  analysis::MatchSettings settings;
  analysis::ProjectPair pair;
  std::optional<analysis::ProjectView> view;
};

// The document's takes (absolute paths), segments and notes with `state`.
analysis::Project projectFromDocument(const TakeDocument& doc, const ProjectState& state);

// Puts the project's segments (when it has them) and notes on the takes the
// document holds, then leaves the document clean with an empty undo history:
// a freshly opened project has nothing unsaved and nothing to undo.
void applyProjectToDocument(TakeDocument& doc, const analysis::Project& project);

std::filesystem::path toPath(const QString& s);
QString toQString(const std::filesystem::path& p);
bool isProjectFile(const QString& path);
bool isSegmentFile(const QString& path);

// Recently opened or saved takes and projects, newest first, kept in
// QSettings (organisation and application "MotionDiff").
class RecentFiles {
 public:
  static constexpr int kMax = 8;
  static QStringList list();
  // Moves `path` (made absolute) to the front, dropping the oldest beyond kMax.
  static void add(const QString& path);
  static void remove(const QString& path);
  static void clear();
};

}  // namespace md::ui
