#include "analysis/SettingNames.h"

#include <stdexcept>

namespace md::analysis {

using features::Criterion;
using Mirror = MatchSettings::Mirror;
using MirrorChoice = MatchSettings::MirrorChoice;

const std::vector<Word<Criterion>>& words(Criterion) {
  // Names from features (criterionName), meanings for people.
  static const std::vector<Word<Criterion>> w = [] {
    const std::pair<Criterion, std::string_view> meanings[] = {
        {Criterion::Distance, "posture: where each body part is relative to the hips"},
        {Criterion::DistanceVariance,
         "how unevenly the body parts are off (variance of the marker distances)"},
        {Criterion::Velocity, "speed: how fast each body part moves"},
        {Criterion::Acceleration, "dynamics: how sharply each body part speeds up and slows down"},
        {Criterion::Angle, "joint angles: how bent each joint is"},
        {Criterion::AngleVariance, "how unevenly the joint angles are off"},
        {Criterion::Combined, "a weighted mix of posture, speed, dynamics and joint angles"},
        {Criterion::Auto,
         "chosen from the expert's own repeated motions: the criterion and n that find them best"},
    };
    std::vector<Word<Criterion>> out;
    for (const auto& [c, m] : meanings) out.push_back({c, features::criterionName(c), m});
    return out;
  }();
  return w;
}

const std::vector<Word<match::StepPattern>>& words(match::StepPattern) {
  using match::StepPattern;
  static const std::vector<Word<StepPattern>> w = [] {
    const std::pair<StepPattern, std::string_view> meanings[] = {
        {StepPattern::Symmetric2, "symmetric, diagonal steps weighted 2 (the paper's)"},
        {StepPattern::Symmetric1, "symmetric, every step weighted 1"},
        {StepPattern::Asymmetric, "one target frame per reference frame, skips of one allowed"},
    };
    std::vector<Word<StepPattern>> out;
    for (const auto& [p, m] : meanings) out.push_back({p, match::toString(p), m});
    return out;
  }();
  return w;
}

const std::vector<Word<Mirror>>& words(Mirror) {
  static const std::vector<Word<Mirror>> w = {
      {Mirror::Off, "off", "compare the novice as recorded"},
      {Mirror::On, "on",
       "compare the novice reflected left<->right (partners dancing mirror "
       "images)"},
      {Mirror::Either, "either", "as recorded or reflected, whichever fits better"},
  };
  return w;
}

const std::vector<Word<MirrorChoice>>& words(MirrorChoice) {
  static const std::vector<Word<MirrorChoice>> w = {
      {MirrorChoice::PerSegment, "segment", "decided for each pair of motions"},
      {MirrorChoice::PerTakePair, "take",
       "decided once for the pair of takes, from all their motions"},
  };
  return w;
}

const std::vector<Word<ViewLayout>>& words(ViewLayout) {
  static const std::vector<Word<ViewLayout>> w = {
      {ViewLayout::SideBySide, "side", "both dancers where they were recorded"},
      {ViewLayout::Overlay, "overlay", "both dancers in their waist frame at one spot"},
      {ViewLayout::Ghost, "ghost", "overlay with the expert see-through"},
  };
  return w;
}

const std::vector<Word<CameraPreset>>& words(CameraPreset) {
  static const std::vector<Word<CameraPreset>> w = {
      {CameraPreset::Front, "front", "from the front (the expert's heading)"},
      {CameraPreset::Side, "side", "from the dancers' right"},
      {CameraPreset::Top, "top", "from above"},
      {CameraPreset::Follow, "follow", "the current view, moving with the dancers"},
  };
  return w;
}

std::string_view kindName(Criterion) { return "criterion"; }
std::string_view kindName(match::StepPattern) { return "step pattern"; }
std::string_view kindName(Mirror) { return "mirror mode"; }
std::string_view kindName(MirrorChoice) { return "mirror choice"; }
std::string_view kindName(ViewLayout) { return "layout"; }
std::string_view kindName(CameraPreset) { return "camera preset"; }

void unknownWord(std::string_view setting, std::string_view text, std::string_view kind,
                 const std::string& valid) {
  throw std::invalid_argument(std::string(setting) + ": '" + std::string(text) + "' is not a " +
                              std::string(kind) + "; use " + valid);
}

}  // namespace md::analysis
