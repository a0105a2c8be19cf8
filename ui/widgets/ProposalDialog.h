// The options of "Label from expert" and "Cut automatically": the music's
// tempo and the time of a beat (boundaries snap to beats) and the most
// segments wanted. A self-contained widget; the proposal bar asks with it.
#pragma once

#include "work/ProposalJob.h"

#include <QDialog>

class QDoubleSpinBox;
class QSpinBox;

namespace md::ui {

class ProposalDialog : public QDialog {
  Q_OBJECT

 public:
  // `what`: a sentence saying what will be proposed; `initial`: the last choice.
  ProposalDialog(const QString& title, const QString& what, const ProposalOptions& initial,
                 QWidget* parent = nullptr);

  ProposalOptions options() const;
  void setOptions(const ProposalOptions& options);
  QDoubleSpinBox* tempoBox() const { return bpm_; }
  QDoubleSpinBox* firstBeatBox() const { return firstBeat_; }
  QSpinBox* maxBox() const { return max_; }

 private:
  QDoubleSpinBox* bpm_ = nullptr;
  QDoubleSpinBox* firstBeat_ = nullptr;
  QSpinBox* max_ = nullptr;
};

}  // namespace md::ui
