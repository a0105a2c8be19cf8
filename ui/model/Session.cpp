#include "model/Session.h"

#include "analysis/PreparedTake.h"
#include "analysis/ValidateSettings.h"
#include "io/LengthUnit.h"
#include "io/ProjectIO.h"
#include "model/AlignedCursor.h"
#include "model/Playback.h"
#include "model/ProposalSet.h"
#include "model/TakeDocument.h"
#include "segment/SegmentFile.h"

#include <QFileInfo>

namespace md::ui {

namespace {

QString describe(const std::exception& e) { return QString::fromStdString(e.what()); }

QString frames(const Segment& s) { return QStringLiteral("%1\u2013%2").arg(s.start).arg(s.end); }

}  // namespace

Session::Session(TakeLoader::ReadFunction read, QObject* parent) : QObject(parent) {
  document_ = new TakeDocument(this);
  cursor_ = new AlignedCursor(this);
  loader_ = read ? new TakeLoader(std::move(read), this) : new TakeLoader(this);
  matcher_ = new MatchRunner(this);
  playback_ = new Playback(cursor_, this);
  proposals_ = new ProposalSet(document_, this);

  connect(loader_, &TakeLoader::loaded, this,
          [this](Role role, const PreparedPtr& p, const QString& note) {
            loadNotes_[index(role)] = note;
            document_->setTake(role, p);
            emit takeLoaded(role, p, note);
          });
  connect(loader_, &TakeLoader::failed, this, [this] {
    if (opening_) openingFailed_ = true;
  });
  connect(loader_, &TakeLoader::idle, this, [this] {
    onProjectTakesIdle();
    if (!opening_) readBvhAgainIfStale();
  });
  connect(document_, &TakeDocument::takeChanged, this, &Session::onTakeChanged);
  connect(document_, &TakeDocument::segmentsChanged, this, [this](Role role) {
    if (role != Role::Reference) return;
    // An edit of the list (rename, new segment) keeps the motion the coach
    // picked when it is still there (same frames); whole takes stay whole;
    // otherwise the first motion.
    const auto& segs = document_->segments(Role::Reference);
    std::optional<Segment> next;
    if (referenceMotion_) {
      for (const Segment& s : segs)
        if (s.start == referenceMotion_->start && s.end == referenceMotion_->end) next = s;
      if (!next && !segs.empty()) next = segs.front();
    } else if (!wholeChosen_ && !segs.empty()) {
      next = segs.front();
    }
    if (next != referenceMotion_) {
      referenceMotion_ = next;
      emit referenceMotionChanged();
    }
  });

  connect(matcher_, &MatchRunner::progress, this, &Session::matchProgress);
  connect(matcher_, &MatchRunner::finished, this, &Session::onMatchFinished);
  connect(matcher_, &MatchRunner::cancelled, this, [this] {
    keepRanking_.clear();
    emit message(tr("Match cancelled"), 4000);
    emit matchCancelled();
    emit matchDone(false);
  });
  connect(matcher_, &MatchRunner::failed, this, [this](const QString& reason) {
    keepRanking_.clear();
    emit message(tr("Could not match: %1").arg(reason), 8000);
    emit matchFailed(reason);
    emit matchDone(false);
  });
  connect(this, &Session::matchDone, this, &Session::onProjectMatchDone);
}

Session::~Session() = default;

void Session::openTake(Role role, const QString& path, const QString& segments) {
  loader_->setSettings(settings_);
  loader_->load(role, path, segments);
}

void Session::setSettings(const analysis::MatchSettings& s) {
  settings_ = s;
  settings_.dtw.cancel = nullptr;
  loader_->setSettings(settings_);
  emit settingsChanged();
}

void Session::setCriterion(features::Criterion c) {
  if (settings_.criterion.criterion == c) return;
  settings_.criterion.criterion = c;
  emit settingsChanged();
}

void Session::setMarkers(int n) {
  if (settings_.criterion.markers == n || n < 1) return;
  settings_.criterion.markers = n;
  emit settingsChanged();
}

void Session::setMirror(analysis::MatchSettings::Mirror m) {
  if (settings_.mirror == m) return;
  settings_.mirror = m;
  emit settingsChanged();
}

void Session::setWholeTakeBand(double percent) {
  if (settings_.whole_take_band_percent == percent) return;
  settings_.whole_take_band_percent = percent;
  emit settingsChanged();
}

void Session::setReferenceMotion(const std::optional<Segment>& motion) {
  wholeChosen_ = !motion.has_value();
  if (motion == referenceMotion_) return;
  referenceMotion_ = motion;
  emit referenceMotionChanged();
}

bool Session::selectReferenceMotion(const QString& label) {
  for (const Segment& s : document_->segments(Role::Reference))
    if (QString::fromStdString(s.label) == label) {
      setReferenceMotion(s);
      return true;
    }
  return false;
}

bool Session::canMatch() const {
  return document_->hasModel(Role::Reference) && document_->hasModel(Role::Target) &&
         !matcher_->isRunning();
}

std::optional<Segment> Session::pickedTarget() const {
  if (!result_ || result_->wholeTakes() || result_->ranking.empty()) return std::nullopt;
  if (result_->alignment.target == result_->ranking.front().segment) return std::nullopt;
  return result_->alignment.target;
}

MatchRequest Session::request() const {
  MatchRequest rq;
  rq.reference = document_->prepared(Role::Reference);
  rq.target = document_->prepared(Role::Target);
  rq.referenceSegment = referenceMotion_;
  rq.referenceSegments = document_->segments(Role::Reference);
  rq.targetSegments = document_->segments(Role::Target);
  rq.settings = settings_;
  return rq;
}

void Session::startMatch() {
  keepRanking_.clear();
  if (!document_->hasModel(Role::Reference) || !document_->hasModel(Role::Target)) {
    emit matchDone(false);
    return;
  }
  playback_->stop();
  MatchRequest rq = request();
  const QString what = rq.referenceSegment
                           ? tr("Matching %1 against the target's motions\u2026")
                                 .arg(QString::fromStdString(rq.referenceSegment->label))
                           : tr("Aligning the whole takes\u2026");
  matcher_->start(std::move(rq));
  emit matchStarted(what);
  emit message(what, 0);
}

void Session::cancelMatch() { matcher_->cancel(); }

void Session::showRankedTarget(int row) {
  if (!result_ || result_->wholeTakes() || matcher_->isRunning()) return;
  if (row < 0 || row >= static_cast<int>(result_->ranking.size())) return;
  const RankedTarget& t = result_->ranking[static_cast<size_t>(row)];
  if (t.segment == result_->alignment.target) return;
  playback_->stop();
  MatchRequest rq = request();
  rq.referenceSegment = result_->alignment.reference;
  rq.targetSegment = t.segment;
  // The version the ranking gave it, whatever rule chose that version.
  rq.settings.mirror =
      t.mirrored ? analysis::MatchSettings::Mirror::On : analysis::MatchSettings::Mirror::Off;
  keepRanking_ = result_->ranking;  // the new result ranks one motion only
  keepCostName_ = result_->cost_name;
  const QString what = tr("Aligning %1 with target %2\u2026")
                           .arg(QString::fromStdString(rq.referenceSegment->label),
                                QString::fromStdString(t.segment.label));
  matcher_->start(std::move(rq));
  emit matchStarted(what);
}

void Session::onMatchFinished(const MatchResultPtr& result) {
  MatchResultPtr r = result;
  if (!keepRanking_.empty()) {
    // A row picked from the ranking: keep the full ranking on show, and its
    // cost for that row (the ranked cost, named as the ranking names it).
    auto merged = std::make_shared<MatchResult>(*result);
    merged->ranking = std::move(keepRanking_);
    for (const auto& row : merged->ranking)
      if (row.segment == merged->alignment.target) merged->cost = row.cost;
    merged->cost_name = keepCostName_;
    keepRanking_.clear();
    r = std::move(merged);
  }
  result_ = r;
  const auto& a = r->alignment;
  AlignedCursor::Path path;
  path.reserve(a.path.size());
  for (auto [i, j] : a.path) path.emplace_back(i, j);
  cursor_->setAlignment(a.reference.start, a.target.start, std::move(path));
  emit resultChanged(r);
  const QString what =
      r->wholeTakes()
          ? tr("Whole takes aligned")
          : tr("%1 (%2) %3 target %4 (%5)")
                .arg(QString::fromStdString(a.reference.label), frames(a.reference),
                     r->mode == analysis::ComparisonMode::Picked ? tr("aligned with")
                     : r->searched() ? tr("searched for in the unsegmented target: found as")
                                     : tr("best matches"),
                     QString::fromStdString(a.target.label), frames(a.target));
  emit message(what, 8000);
  emit matchDone(true);
}

void Session::onTakeChanged(Role role) {
  playback_->stop();
  // A match of the old take no longer applies.
  if (matcher_->isRunning()) matcher_->cancel();
  if (result_) {
    result_.reset();
    emit resultChanged(nullptr);
  }
  // A new reference take starts at its own first motion (its segments follow
  // in segmentsChanged), not at the old pick's frames.
  if (role == Role::Reference) {
    wholeChosen_ = false;
    if (referenceMotion_) {
      referenceMotion_.reset();
      emit referenceMotionChanged();
    }
  }
  const TakePtr take = document_->take(role);
  // The cursor then announces the frames, which the views show.
  cursor_->setTake(role, take ? take->frameCount() : 0, take ? take->rate_hz : 0.0);
}

bool Session::isModified() const { return document_->isModified(); }

ProjectState Session::currentState() const {
  ProjectState st;
  st.settings = settings_;
  st.pair.reference = referenceMotion_;
  // A target motion picked from the ranking (not the best one) is kept.
  if (result_ && st.pair.reference && result_->alignment.reference == *st.pair.reference)
    st.pair.target = pickedTarget();
  st.view = analysis::ProjectView{cursor_->step(), playback_->speed()};
  return st;
}

void Session::setBvhUnit(double unit_mm) {
  if (!(unit_mm > 0) || settings_.read.bvh_unit_mm == unit_mm) return;
  settings_.read.bvh_unit_mm = unit_mm;
  loader_->setSettings(settings_);
  // A project being opened keeps the unit once its takes are in.
  if (opening_) opening_->settings.read = settings_.read;
  emit settingsChanged();
  // Takes still loading were started in the old unit: they are read again
  // when they are in (the loader's idle).
  if (!opening_ && loader_->pending() == 0) readBvhAgainIfStale();
}

void Session::readBvhAgainIfStale() {
  const std::string unit = io::lengthUnitName(settings_.read.bvh_unit_mm);
  QStringList stale;
  for (Role r : kRoles)
    if (const TakePtr t = document_->take(r); t && t->format == "bvh" && t->original_unit != unit)
      stale << document_->path(r);
  if (stale.isEmpty()) return;
  for (const QString& f : stale)
    if (!QFileInfo::exists(f)) {
      emit message(tr("%1 is gone, so it stays in its old unit; the BVH unit applies to takes "
                      "opened from now on")
                       .arg(QFileInfo(f).fileName()),
                   8000);
      return;
    }
  // As its project would open: the coach's segments, notes and pair stay
  // (undo starts afresh); unsaved, since the unit read differs from any file's.
  openProjectAs(projectFromDocument(*document_, currentState()), projectPath_, true);
}

bool Session::saveProject(const QString& path, QString* error) {
  const ProjectState st = currentState();
  try {
    analysis::writeProject(toPath(path), projectFromDocument(*document_, st));
  } catch (const std::exception& e) {
    if (error) *error = describe(e);
    return false;
  }
  projectPath_ = QFileInfo(path).absoluteFilePath();
  document_->markSaved();
  emit projectPathChanged(projectPath_);
  emit message(tr("Saved %1").arg(QFileInfo(path).fileName()), 4000);
  return true;
}

void Session::newProject() {
  cancelMatch();
  opening_.reset();
  pendingTarget_.reset();
  pendingStep_.reset();
  for (Role r : kRoles) document_->setTake(r, nullptr);
  document_->markSaved();
  projectPath_.clear();
  setSettings({});
  emit projectPathChanged(projectPath_);
}

bool Session::openProject(const QString& path, QString* error) {
  // Read first: a file that cannot be opened should not cost the session.
  analysis::Project p;
  try {
    p = analysis::readProject(toPath(path));
  } catch (const std::exception& e) {
    if (error) *error = describe(e);
    emit message(tr("Could not open %1").arg(QFileInfo(path).fileName()), 8000);
    return false;
  }
  openProject(p, path);
  return true;
}

void Session::restore(const analysis::Project& session) { openProjectAs(session, QString(), true); }

void Session::openProject(const analysis::Project& p, const QString& path) {
  openProjectAs(p, path, false);
}

void Session::openProjectAs(const analysis::Project& p, const QString& path, bool restoring) {
  restoring_ = restoring;
  cancelMatch();
  pendingTarget_.reset();
  pendingStep_.reset();
  // The project's settings before its takes load: they are prepared with its
  // cleaning, as `motiondiff-cli project` prepares them.
  setSettings(p.settings);
  if (p.view) playback_->setSpeed(p.view->play_speed);
  openingPath_ = path.isEmpty() ? QString() : QFileInfo(path).absoluteFilePath();
  openingFailed_ = false;
  opening_ = p;
  bool loading = false;
  for (Role r : kRoles) {
    const analysis::ProjectTake& t = r == Role::Reference ? p.reference : p.target;
    if (t.file.empty()) {
      document_->setTake(r, nullptr);
    } else {
      openTake(r, toQString(t.file));
      loading = true;
    }
  }
  emit message(tr("Opening project %1\u2026").arg(QFileInfo(path).fileName()), 0);
  if (!loading) onProjectTakesIdle();
}

void Session::onProjectTakesIdle() {
  if (!opening_) return;
  const analysis::Project p = std::move(*opening_);
  opening_.reset();
  // A take that was refused leaves its role empty, not holding the previous
  // session's take (which saving would then write into this project).
  for (Role r : kRoles) {
    const analysis::ProjectTake& t = r == Role::Reference ? p.reference : p.target;
    if (document_->has(r) && QFileInfo(document_->path(r)).absoluteFilePath() !=
                                 QFileInfo(toQString(t.file)).absoluteFilePath())
      document_->setTake(r, nullptr);
  }
  applyProjectToDocument(*document_, p);
  projectPath_ = openingPath_;
  if (restoring_) {
    // Recovered edits are unsaved until the coach saves them somewhere.
    restoring_ = false;
    document_->markModified();
  }
  if (openingFailed_) {
    // Saving over the project now would write the refused take's role empty:
    // keep the file as it is and ask for a name on the next save.
    projectPath_.clear();
    document_->markModified();
  }
  emit projectPathChanged(projectPath_);

  // The pair: the reference motion (or the whole takes), then the match; a
  // picked target is shown once the ranking is in (onProjectMatchDone).
  if (p.pair.reference) {
    bool found = false;
    for (const Segment& s : document_->segments(Role::Reference))
      if (s == *p.pair.reference) {
        setReferenceMotion(s);
        found = true;
      }
    if (!found) selectReferenceMotion(QString::fromStdString(p.pair.reference->label));
  } else {
    setReferenceMotion(std::nullopt);
  }
  pendingTarget_ = p.pair.target;
  if (p.view) pendingStep_ = p.view->step;
  if (!projectPath_.isEmpty())
    emit message(tr("Opened project %1").arg(QFileInfo(projectPath_).fileName()), 6000);
  emit projectOpened(!openingFailed_);
  if (canMatch()) {
    startMatch();
  } else if (pendingStep_) {
    cursor_->setStep(*pendingStep_);
    pendingStep_.reset();
  }
}

void Session::onProjectMatchDone(bool ok) {
  if (!ok || !result_) {
    pendingTarget_.reset();
    pendingStep_.reset();
    return;
  }
  if (pendingTarget_) {
    const Segment want = *pendingTarget_;
    pendingTarget_.reset();
    for (size_t row = 0; row < result_->ranking.size(); ++row)
      if (result_->ranking[row].segment == want && !(result_->alignment.target == want)) {
        showRankedTarget(static_cast<int>(row));
        return;  // the step is applied after that match
      }
  }
  if (pendingStep_) {
    cursor_->setStep(*pendingStep_);
    pendingStep_.reset();
  }
}

bool Session::loadSegments(Role role, const QString& csv, QString* error) {
  if (!document_->has(role)) return false;
  std::vector<Segment> segs;
  try {
    segs = segment::readSegments(toPath(csv), document_->prepared(role)->take.frameCount());
  } catch (const std::exception& e) {
    if (error) *error = describe(e);
    return false;
  }
  document_->replaceSegments(
      role, std::move(segs),
      tr("Load %1 segments from %2").arg(roleTitle(role).toLower(), QFileInfo(csv).fileName()));
  return true;
}

bool Session::saveSegments(Role role, const QString& csv, QString* error) {
  if (!document_->has(role)) return false;
  try {
    segment::writeSegments(toPath(csv), document_->segments(role));
  } catch (const std::exception& e) {
    if (error) *error = describe(e);
    return false;
  }
  emit message(tr("Saved %1").arg(QFileInfo(csv).fileName()), 4000);
  return true;
}

}  // namespace md::ui
