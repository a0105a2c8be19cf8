// The row under the aligned timeline while segments are being proposed or
// wait for the coach: what is running, its progress and Cancel; then how many
// proposals a track has, with Accept all and Reject all. It starts a run
// (asking the options: tempo, first beat, most segments) with the session's
// match settings, as `motiondiff-cli segment` takes the match options.
#pragma once

#include "model/Role.h"
#include "work/ProposalJob.h"

#include <QWidget>

#include <functional>
#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;

namespace md::ui {

class ProposalSet;
class Session;

class ProposalBar : public QWidget {
  Q_OBJECT

 public:
  // Asks the coach for a run's options; nullopt cancels. The default shows
  // a ProposalDialog; tests install their own.
  using OptionsProvider = std::function<std::optional<ProposalOptions>(
      const QString& title, const QString& what, const ProposalOptions& last)>;

  explicit ProposalBar(Session* session, QWidget* parent = nullptr);

  void setOptionsProvider(OptionsProvider provider) { ask_ = std::move(provider); }
  // The track Accept all / Reject all apply to: the last one proposed for.
  Role role() const { return role_; }
  QLabel* statusLabel() const { return status_; }
  QProgressBar* progressBar() const { return progress_; }
  QPushButton* cancelButton() const { return cancel_; }
  QPushButton* acceptAllButton() const { return acceptAll_; }
  QPushButton* rejectAllButton() const { return rejectAll_; }

 public slots:
  // Labels `role` from the other take's segments (automatic: cuts it from
  // its motion alone) after asking the options; false when not started (the
  // reason goes to message()).
  bool propose(md::ui::Role role, bool automatic);

 signals:
  void message(const QString& text, int timeout_ms);  // for the status bar

 private:
  void refresh();
  ProposalSet* set() const;

  Session* session_;
  OptionsProvider ask_;
  ProposalOptions last_;
  Role role_ = Role::Target;
  QString running_;  // what is running, for the status line
  QLabel* status_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QPushButton* cancel_ = nullptr;
  QPushButton* acceptAll_ = nullptr;
  QPushButton* rejectAll_ = nullptr;
};

}  // namespace md::ui
