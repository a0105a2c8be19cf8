// The settings vocabulary (SettingNames.h) and the one check of
// MatchSettings (ValidateSettings.h): every word printed parses back, a bad
// word or value gets one message naming the setting and what is valid.
#include "analysis/SettingNames.h"
#include "analysis/SettingsJson.h"
#include "analysis/ValidateSettings.h"

#include <gtest/gtest.h>

#include <string>

using namespace md;
using namespace md::analysis;

namespace {

template <class E>
void roundTrips() {
  const auto& ws = words(E{});
  ASSERT_FALSE(ws.empty());
  for (const auto& w : ws) {
    EXPECT_EQ(nameOf(w.value), w.name);
    EXPECT_FALSE(meaningOf(w.value).empty()) << w.name;
    EXPECT_EQ(tryParseWord<E>(w.name), w.value) << w.name;
    std::string upper(w.name);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(tryParseWord<E>(upper), w.value) << upper;
    EXPECT_NE(wordList<E>().find(std::string(w.name)), std::string::npos);
  }
  EXPECT_FALSE(tryParseWord<E>("no-such-word"));
}

std::string failure(const MatchSettings& s) {
  try {
    validate(s);
  } catch (const SettingError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(SettingNames, EveryWordPrintsAndParsesBack) {
  roundTrips<features::Criterion>();
  roundTrips<match::StepPattern>();
  roundTrips<MatchSettings::Mirror>();
  roundTrips<MatchSettings::MirrorChoice>();
  roundTrips<ViewLayout>();
  roundTrips<CameraPreset>();
  EXPECT_EQ(wordList<MatchSettings::Mirror>(), "off, on or either");
  EXPECT_EQ(nameOf(features::Criterion::DistanceVariance),
            features::criterionName(features::Criterion::DistanceVariance));
}

TEST(SettingNames, AnUnknownWordNamesTheSettingAndTheValidWords) {
  try {
    parseWord<MatchSettings::Mirror>("sideways", "--mirror");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--mirror: 'sideways' is not a mirror mode; use off, on or either");
  }
  EXPECT_THROW(parseWord<features::Criterion>("speed", "criterion"), std::invalid_argument);
}

TEST(ValidateSettings, TheDefaultsPassAndEachOutOfRangeSettingIsNamed) {
  EXPECT_NO_THROW(validate(MatchSettings{}));
  struct Case {
    void (*spoil)(MatchSettings&);
    const char* key;
  };
  const Case cases[] = {
      {[](MatchSettings& s) { s.criterion.markers = 0; }, "criterion.markers"},
      {[](MatchSettings& s) { s.clean.filter.order = 13; }, "clean.filter.order"},
      {[](MatchSettings& s) { s.clean.filter.cutoff_hz = -1; }, "clean.filter.cutoff_hz"},
      {[](MatchSettings& s) { s.clean.spikes.max_speed_mm_s = 0; }, "clean.spikes.max_speed_mm_s"},
      {[](MatchSettings& s) { s.clean.gaps.max_gap_s = -0.1; }, "clean.gaps.max_gap_s"},
      {[](MatchSettings& s) { s.dtw.band_percent = 101; }, "dtw.band_percent"},
      {[](MatchSettings& s) { s.whole_take_band_percent = -5; }, "whole_take_band_percent"},
      {[](MatchSettings& s) { s.common_rate_hz = -1; }, "common_rate_hz"},
      {[](MatchSettings& s) { s.read.bvh_unit_mm = 0; }, "read.bvh_unit_mm"},
      {[](MatchSettings& s) { s.features.waist.up.setZero(); }, "features.waist.up"},
      {[](MatchSettings& s) {
         s.criterion.criterion = features::Criterion::Combined;
         s.criterion.combined = {{features::Criterion::Distance, 0.0}};
       },
       "criterion.combined"},
  };
  for (const Case& c : cases) {
    MatchSettings s;
    c.spoil(s);
    const std::string why = failure(s);
    EXPECT_EQ(why.rfind(c.key, 0), 0u) << c.key << ": " << why;
    EXPECT_EQ(why.find("--"), std::string::npos) << "names a CLI flag: " << why;
  }
}

TEST(ValidateSettings, ProjectSettingsAreCheckedByTheSameRule) {
  const MatchSettings d;
  json::Value v = settingsToJson(d);
  EXPECT_DOUBLE_EQ(settingsFromJson(v).whole_take_band_percent, d.whole_take_band_percent);
  v.set("whole_take_band_percent", 250.0);
  try {
    settingsFromJson(v);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("settings.whole_take_band_percent"), std::string::npos)
        << e.what();
  }
}
