#include "work/ProposalJob.h"

#include "analysis/PreparedTake.h"
#include "match/Cancelled.h"

#include <chrono>
#include <optional>

namespace md::ui {

namespace {

std::optional<segment::BeatGrid> beatsOf(const ProposalOptions& o) {
  if (!(o.bpm > 0)) return std::nullopt;
  return segment::BeatGrid{o.bpm, o.first_beat_s};
}

}  // namespace

ProposalOutcome runProposal(const ProposalRequest& rq, const std::atomic<bool>& cancel,
                            const std::function<void(double)>& progress) {
  ProposalOutcome out;
  if (!rq.take || (!rq.automatic && !rq.reference)) {
    out.error = rq.automatic ? "no take to cut" : "two takes are needed";
    return out;
  }
  const auto t0 = std::chrono::steady_clock::now();
  analysis::ProposalControl control;
  control.cancel = &cancel;
  control.progress = progress;
  auto r = std::make_shared<ProposalResult>();
  r->role = rq.role;
  r->automatic = rq.automatic;
  try {
    if (rq.automatic) {
      analysis::AutoCutOptions o;
      o.max_segments = rq.options.max_segments;
      o.beats = beatsOf(rq.options);
      r->proposals = analysis::cutAutomatically(*rq.take, rq.settings, o, control);
    } else {
      analysis::LabelOptions o;
      o.max_segments = rq.options.max_segments;
      o.beats = beatsOf(rq.options);
      r->proposals = analysis::labelFromReference(*rq.reference, rq.figures, *rq.take, rq.settings,
                                                  o, control);
    }
  } catch (const match::Cancelled&) {
    out.cancelled = true;
    return out;
  } catch (const std::exception& e) {
    out.error = e.what();
    return out;
  }
  r->elapsed_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  out.result = std::move(r);
  return out;
}

}  // namespace md::ui
