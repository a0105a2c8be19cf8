// Crash safety for the session (issue 16): while something the coach made is
// unsaved, the whole session is written every `interval` to a recovery file
// of this process (analysis/Recovery.h), atomically, and only when it
// changed since the last write. Saving the project or a clean quit removes
// it. On the next start, recoveries() lists the files left by processes that
// are gone (a crash, a kill, a power cut), for the window to offer.
#pragma once

#include "analysis/Recovery.h"

#include <QObject>
#include <QString>

#include <vector>

class QTimer;

namespace md::ui {

class Session;

class Autosave : public QObject {
  Q_OBJECT

 public:
  // `folder` empty: off (tests that do not test this never write).
  Autosave(Session* session, QString folder, int interval_ms = 60000, QObject* parent = nullptr);
  ~Autosave() override;

  // QStandardPaths::AppDataLocation + "/recovery".
  static QString defaultFolder();
  QString folder() const { return folder_; }
  QString file() const;  // this process's recovery file
  void setInterval(int ms);
  int interval() const;

  // Writes now when the session has unsaved changes not yet written; removes
  // the file when nothing is unsaved. Returns whether a file was written.
  bool saveNow();
  // A clean quit: nothing is left to recover.
  void discard();

  struct Found {
    QString file;
    analysis::Recovery recovery;  // valid when error is empty
    QString error;                // a refused file: why (names the file)
  };
  // Recovery files in `folder` written by processes no longer running.
  static std::vector<Found> recoveries(const QString& folder);

 signals:
  void written(const QString& file);
  void failed(const QString& message);

 private:
  Session* session_;
  QString folder_;
  QTimer* timer_;
  bool dirty_ = false;  // changed since the last write
};

}  // namespace md::ui
