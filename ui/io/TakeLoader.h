// Reads takes on a worker thread and prepares them for matching (cleaned,
// marker set recognised, segments read: analysis::loadPreparedTake). The
// worker only calls core; the result comes back to the loader's (the GUI)
// thread as a signal, so no widget is ever touched off the main thread.
#pragma once

#include "analysis/MatchSettings.h"
#include "model/Role.h"

#include <QObject>
#include <QString>

#include <filesystem>
#include <functional>

namespace md::ui {

class TakeLoader : public QObject {
  Q_OBJECT

 public:
  using ReadFunction = std::function<md::Take(const std::filesystem::path&)>;

  // Reads with analysis::loadPreparedTake (md::io::readTake underneath).
  explicit TakeLoader(QObject* parent = nullptr);
  // Reads with `read` (tests, and later other sources), then prepares as
  // loadPreparedTake does; `read` must be callable from a worker thread.
  explicit TakeLoader(ReadFunction read, QObject* parent = nullptr);
  ~TakeLoader() override;

  // Starts reading `path` for `role`, with the segment file `segments` (empty:
  // the sibling PATH.csv when it exists). A newer request for the same role
  // supersedes an older one still running: only the newest result is emitted.
  void load(Role role, const QString& path, const QString& segments = {});

  int pending() const { return pending_; }

  // How later loads prepare their takes (cleaning, common rate): the
  // session's settings, e.g. a project's, so the GUI prepares a take as
  // `motiondiff-cli` does with the same settings. Default: MatchSettings{}.
  void setSettings(const analysis::MatchSettings& settings) { settings_ = settings; }
  const analysis::MatchSettings& settings() const { return settings_; }
  // The coach's own marker sets (body/UserMarkerSet.h, made with the mapping
  // dialog): the one made for a take's labels is used before the built-ins.
  // Empty: none (tests never read the user's folder).
  void setUserMarkerSetFolder(const QString& folder) { userFolder_ = folder; }
  const QString& userMarkerSetFolder() const { return userFolder_; }

 signals:
  void started(md::ui::Role role, const QString& path);
  // `note` is non-empty when the take loaded with a limitation the user should
  // know (no marker set fits: markers only, no bones, no matching; or the
  // segment file was refused).
  void loaded(md::ui::Role role, md::ui::PreparedPtr take, const QString& note);
  // `reason` is the reader's sentence (md::ReadError::what(): file, where, what).
  void failed(md::ui::Role role, const QString& path, const QString& reason);
  // No load is running any more (after the last loaded/failed).
  void idle();

 private:
  ReadFunction read_;  // empty: loadPreparedTake
  analysis::MatchSettings settings_;
  QString userFolder_;
  std::array<quint64, 2> generation_{};  // per role: the newest request
  int pending_ = 0;
};

}  // namespace md::ui
