// Project files: what a coach saves is what comes back (takes, segments,
// notes, settings, pair, view), take paths survive moving the folder, and a
// bad file is refused with an error naming it and the problem.
#include "TestData.h"
#include "analysis/Project.h"
#include "analysis/SettingsJson.h"
#include "io/Json.h"
#include "io/ReadError.h"

#include <gtest/gtest.h>

#include <sys/resource.h>

#include <csignal>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using md::analysis::Project;
using md::analysis::readProject;
using md::analysis::writeProject;

namespace {

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The ReadError's message, or "" when `path` was read.
std::string readFailure(const fs::path& path) {
  try {
    readProject(path);
  } catch (const md::ReadError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

Project sample(const fs::path& dir) {
  Project p;
  p.reference.file = dir / "takes" / "expert.c3d";
  p.reference.segments =
      std::vector<md::Segment>{{"C-1", 10, 200, {{"take", "C-1-1"}}}, {"C-2", 201, 400, {}}};
  p.reference.notes = {{15, "arms high"}, {300, "weight forward"}};
  p.target.file = dir / "takes" / "novice.c3d";
  p.target.notes = {{5, "late"}};
  p.settings.criterion.criterion = md::features::Criterion::Velocity;
  p.settings.criterion.markers = 5;
  p.settings.criterion.attention = {"LWRA", "RWRA"};
  p.settings.mirror = md::analysis::MatchSettings::Mirror::Either;
  p.settings.clean.filter.cutoff_hz = 8.5;
  p.settings.clean.gaps.spline_end = md::signal::SplineEnd::Natural;
  p.settings.features.waist.reference_frame = 12;
  p.settings.dtw.step = md::match::StepPattern::Symmetric1;
  p.settings.dtw.band_percent = 15;
  p.settings.common_rate_hz = 100;
  p.pair.reference = md::Segment{"C-2", 201, 400, {}};
  p.pair.target = md::Segment{"C-2", 50, 230, {}};
  p.view = md::analysis::ProjectView{42, 0.5};
  return p;
}

}  // namespace

TEST(Project, RoundTripKeepsEverything) {
  const fs::path dir = md::test::tempDir("project-roundtrip");
  const Project p = sample(dir);
  writeProject(dir / "a.motiondiff", p);
  const Project q = readProject(dir / "a.motiondiff");
  EXPECT_EQ(q.version, md::analysis::kProjectVersion);
  EXPECT_EQ(q.reference.file, p.reference.file);
  EXPECT_EQ(q.target.file, p.target.file);
  ASSERT_TRUE(q.reference.segments);
  EXPECT_EQ(*q.reference.segments, *p.reference.segments);
  ASSERT_EQ((*q.reference.segments)[0].extra.size(), 1u);
  EXPECT_EQ((*q.reference.segments)[0].extra[0].second, "C-1-1");
  EXPECT_FALSE(q.target.segments) << "no segments saved: the take's own file is used";
  EXPECT_EQ(q.reference.notes, p.reference.notes);
  EXPECT_EQ(q.target.notes, p.target.notes);
  EXPECT_EQ(q.settings.criterion.criterion, md::features::Criterion::Velocity);
  EXPECT_EQ(q.settings.criterion.markers, 5);
  EXPECT_EQ(q.settings.criterion.attention, p.settings.criterion.attention);
  EXPECT_EQ(q.settings.mirror, md::analysis::MatchSettings::Mirror::Either);
  EXPECT_DOUBLE_EQ(q.settings.clean.filter.cutoff_hz, 8.5);
  EXPECT_EQ(q.settings.clean.gaps.spline_end, md::signal::SplineEnd::Natural);
  EXPECT_EQ(q.settings.features.waist.reference_frame, 12);
  EXPECT_EQ(q.settings.dtw.step, md::match::StepPattern::Symmetric1);
  EXPECT_DOUBLE_EQ(q.settings.dtw.band_percent, 15);
  EXPECT_DOUBLE_EQ(q.settings.common_rate_hz, 100);
  ASSERT_TRUE(q.pair.reference && q.pair.target);
  EXPECT_EQ(*q.pair.reference, *p.pair.reference);
  EXPECT_EQ(*q.pair.target, *p.pair.target);
  ASSERT_TRUE(q.view);
  EXPECT_EQ(q.view->step, 42);
  EXPECT_DOUBLE_EQ(q.view->play_speed, 0.5);
  // Writing what was read gives the same bytes: saving never drifts.
  writeProject(dir / "b.motiondiff", q);
  EXPECT_EQ(readText(dir / "a.motiondiff"), readText(dir / "b.motiondiff"));
}

TEST(Project, WholeTakesAndEmptyRoleRoundTrip) {
  const fs::path dir = md::test::tempDir("project-whole");
  Project p;
  p.reference.file = dir / "x.trc";
  writeProject(dir / "p.motiondiff", p);
  const Project q = readProject(dir / "p.motiondiff");
  EXPECT_EQ(q.reference.file, p.reference.file);
  EXPECT_TRUE(q.target.file.empty());
  EXPECT_FALSE(q.pair.reference);
  EXPECT_FALSE(q.pair.target);
  EXPECT_FALSE(q.view);
}

TEST(Project, TakePathsAreStoredRelativeAndFollowTheFolder) {
  const fs::path dir = md::test::tempDir("project-relative");
  fs::create_directories(dir / "one" / "takes");
  writeText(dir / "one" / "takes" / "expert.c3d", "x");
  Project p = sample(dir / "one");
  writeProject(dir / "one" / "p.motiondiff", p);
  const auto v = md::json::parse(readText(dir / "one" / "p.motiondiff"));
  EXPECT_EQ(v.at("takes").at("reference").at("file").asString(), "takes/expert.c3d");
  // A take outside the project's folder: relative with "..".
  Project out;
  out.reference.file = dir / "elsewhere" / "t.c3d";
  writeProject(dir / "one" / "q.motiondiff", out);
  EXPECT_EQ(md::json::parse(readText(dir / "one" / "q.motiondiff"))
                .at("takes")
                .at("reference")
                .at("file")
                .asString(),
            "../elsewhere/t.c3d");

  // The whole folder moves: the takes are found beside the project again.
  fs::rename(dir / "one", dir / "two");
  const Project moved = readProject(dir / "two" / "p.motiondiff");
  EXPECT_EQ(moved.reference.file, dir / "two" / "takes" / "expert.c3d");

  // Only the project moves: the relative path finds nothing, the absolute
  // path of the take still exists and is used.
  fs::create_directories(dir / "three");
  writeProject(dir / "two" / "r.motiondiff", sample(dir / "two"));
  fs::rename(dir / "two" / "r.motiondiff", dir / "three" / "r.motiondiff");
  EXPECT_EQ(readProject(dir / "three" / "r.motiondiff").reference.file,
            dir / "two" / "takes" / "expert.c3d");
}

TEST(Project, MissingOptionalKeysTakeDefaults) {
  const fs::path dir = md::test::tempDir("project-defaults");
  writeText(dir / "p.motiondiff",
            R"({"version": 1, "takes": {"reference": {"file": "a.c3d"}, "target": null},
                "settings": {"criterion": {"markers": 3}}})");
  const Project p = readProject(dir / "p.motiondiff");
  const md::analysis::MatchSettings d;
  EXPECT_EQ(p.reference.file, dir / "a.c3d");
  EXPECT_FALSE(p.reference.segments);
  EXPECT_TRUE(p.reference.notes.empty());
  EXPECT_EQ(p.settings.criterion.markers, 3);
  EXPECT_EQ(p.settings.criterion.criterion, d.criterion.criterion);
  EXPECT_EQ(p.settings.mirror, d.mirror);
  EXPECT_DOUBLE_EQ(p.settings.clean.filter.cutoff_hz, d.clean.filter.cutoff_hz);
  EXPECT_EQ(p.settings.dtw.step, d.dtw.step);
  EXPECT_EQ(p.settings.criterion.combined.size(), d.criterion.combined.size());
  EXPECT_FALSE(p.pair.reference);
  EXPECT_FALSE(p.view);
}

TEST(Project, BadFilesNameTheFileAndTheProblem) {
  const fs::path dir = md::test::tempDir("project-bad");
  struct Case {
    const char* name;
    const char* text;
    const char* expect;
  };
  const Case cases[] = {
      {"json", "{\"version\": 1, ", "not valid JSON"},
      {"notobject", "[1, 2]", "expected an object"},
      {"format", R"({"format": "other", "version": 1, "takes": {}})", "not a MotionDiff project"},
      {"version", R"({"version": 7, "takes": {}})", "unsupported project version 7"},
      {"noversion", R"({"takes": {}})", "version: missing"},
      {"notakes", R"({"version": 1})", "takes: missing"},
      {"norole", R"({"version": 1, "takes": {"reference": null}})", "takes.target: missing"},
      {"nofile", R"({"version": 1, "takes": {"reference": {}, "target": null}})",
       "takes.reference.file: missing"},
      {"badsegment",
       R"({"version": 1, "takes": {"reference": {"file": "a.c3d",
           "segments": [{"label": "A", "start": 9, "end": 3}]}, "target": null}})",
       "takes.reference.segments[0]: end frame before start frame"},
      {"badnote",
       R"({"version": 1, "takes": {"reference": {"file": "a.c3d",
           "notes": [{"frame": -2, "text": "x"}]}, "target": null}})",
       "takes.reference.notes[0].frame"},
      {"criterion",
       R"({"version": 1, "takes": {"reference": null, "target": null},
           "settings": {"criterion": {"criterion": "wobble"}}})",
       "unknown criterion 'wobble'"},
      {"type",
       R"({"version": 1, "takes": {"reference": null, "target": null},
           "settings": {"clean": {"filter": {"order": "two"}}}})",
       "settings.clean.filter.order: expected a whole number"},
      {"mirror",
       R"({"version": 1, "takes": {"reference": null, "target": null},
           "settings": {"mirror": "sideways"}})",
       "unknown mirror mode 'sideways'"},
      {"mirror choice",
       R"({"version": 1, "takes": {"reference": null, "target": null},
           "settings": {"mirror_choice": "frame"}})",
       "unknown mirror choice 'frame'"},
      {"pair",
       R"({"version": 1, "takes": {"reference": null, "target": null},
           "pair": {"target": {"label": "A", "start": 1, "end": 2}}})",
       "pair.target: a target segment needs a reference segment"},
  };
  for (const Case& c : cases) {
    const fs::path file = dir / (std::string(c.name) + ".motiondiff");
    writeText(file, c.text);
    const std::string msg = readFailure(file);
    EXPECT_TRUE(contains(msg, file.string())) << c.name << ": " << msg;
    EXPECT_TRUE(contains(msg, c.expect)) << c.name << ": " << msg;
  }
  const std::string missing = readFailure(dir / "none.motiondiff");
  EXPECT_TRUE(contains(missing, "none.motiondiff: cannot open")) << missing;
}

TEST(Project, FailedWriteLeavesTheOldFile) {
  const fs::path dir = md::test::tempDir("project-atomic");
  const fs::path file = dir / "p.motiondiff";
  Project p = sample(dir);
  writeProject(file, p);
  const std::string before = readText(file);
  // A write that fails halfway: the file-size limit (honoured even as root)
  // stops the temporary file at 64 bytes; a big note makes it longer.
  p.reference.notes.push_back({1, std::string(100000, 'x')});
  rlimit old{};
  ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
  auto* previous = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64;
  ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  try {
    writeProject(file, p);
  } catch (const std::runtime_error& e) {
    error = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, previous);
  EXPECT_TRUE(contains(error, file.string())) << error;
  EXPECT_EQ(readText(file), before);
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "p.motiondiff") << "temporary file left behind";
  // A folder that does not exist: an error naming the file, nothing written.
  EXPECT_THROW(writeProject(dir / "no" / "p.motiondiff", p), std::runtime_error);
}

TEST(SettingsJson, EveryPlainSettingRoundTrips) {
  md::analysis::MatchSettings s;
  s.clean.spikes.enabled = false;
  s.clean.spikes.max_speed_mm_s = 12345;
  s.clean.gaps.max_gap_s = 0.3;
  s.clean.gaps.spline_support = 6;
  s.clean.gaps.rigid_body = false;
  s.clean.gaps.rigid_from_s = 0.05;
  s.clean.filter.enabled = false;
  s.clean.filter.order = 4;
  s.clean.filter.winter_correction = true;
  s.clean.filter.min_run_samples = 7;
  s.clean.derivatives = false;
  s.features.waist.level = false;
  s.features.waist.up = {0, 1, 0};
  s.features.bridge_gaps = false;
  s.features.normalise_size = true;
  s.features.standard_size_mm = 1700;
  s.features.body_size_mm = 1650;
  s.criterion.criterion = md::features::Criterion::Combined;
  s.criterion.combined = {{md::features::Criterion::Angle, 2.5}};
  s.dtw.step = md::match::StepPattern::Asymmetric;
  s.dtw.path_memory_limit = 1 << 20;
  s.mirror = md::analysis::MatchSettings::Mirror::On;
  s.mirror_choice = md::analysis::MatchSettings::MirrorChoice::PerSegment;
  s.read.bvh_unit_mm = 25.4;
  const auto t = md::analysis::settingsFromJson(
      md::json::parse(md::json::write(md::analysis::settingsToJson(s))));
  EXPECT_DOUBLE_EQ(t.read.bvh_unit_mm, 25.4);
  // The default unit is not written, so older runs' settings text is today's.
  EXPECT_EQ(md::analysis::settingsToJson(md::analysis::MatchSettings{}).find("read"), nullptr);
  EXPECT_FALSE(t.clean.spikes.enabled);
  EXPECT_DOUBLE_EQ(t.clean.spikes.max_speed_mm_s, 12345);
  EXPECT_DOUBLE_EQ(t.clean.gaps.max_gap_s, 0.3);
  EXPECT_EQ(t.clean.gaps.spline_support, 6);
  EXPECT_FALSE(t.clean.gaps.rigid_body);
  EXPECT_DOUBLE_EQ(t.clean.gaps.rigid_from_s, 0.05);
  EXPECT_FALSE(t.clean.filter.enabled);
  EXPECT_EQ(t.clean.filter.order, 4);
  EXPECT_TRUE(t.clean.filter.winter_correction);
  EXPECT_EQ(t.clean.filter.min_run_samples, 7);
  EXPECT_FALSE(t.clean.derivatives);
  EXPECT_FALSE(t.features.waist.level);
  EXPECT_EQ(t.features.waist.up, Eigen::Vector3d(0, 1, 0));
  EXPECT_FALSE(t.features.bridge_gaps);
  EXPECT_TRUE(t.features.normalise_size);
  EXPECT_DOUBLE_EQ(t.features.standard_size_mm, 1700);
  EXPECT_DOUBLE_EQ(t.features.body_size_mm, 1650);
  EXPECT_EQ(t.criterion.criterion, md::features::Criterion::Combined);
  ASSERT_EQ(t.criterion.combined.size(), 1u);
  EXPECT_EQ(t.criterion.combined[0].criterion, md::features::Criterion::Angle);
  EXPECT_DOUBLE_EQ(t.criterion.combined[0].weight, 2.5);
  EXPECT_EQ(t.dtw.step, md::match::StepPattern::Asymmetric);
  EXPECT_EQ(t.dtw.path_memory_limit, std::size_t{1} << 20);
  EXPECT_EQ(t.mirror, md::analysis::MatchSettings::Mirror::On);
  EXPECT_EQ(t.mirror_choice, md::analysis::MatchSettings::MirrorChoice::PerSegment);
}

TEST(SettingsJson, OutOfRangeValuesAreRefusedByKey) {
  auto failure = [](const char* text) {
    try {
      md::analysis::settingsFromJson(md::json::parse(text));
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_TRUE(contains(failure(R"({"criterion": {"markers": 0}})"), "settings.criterion.markers"));
  EXPECT_TRUE(contains(failure(R"({"dtw": {"band_percent": 150}})"), "settings.dtw.band_percent"));
  EXPECT_TRUE(contains(failure(R"({"dtw": {"step": "giant"}})"), "unknown step pattern 'giant'"));
  EXPECT_TRUE(contains(failure(R"({"clean": {"filter": {"cutoff_hz": -1}}})"),
                       "settings.clean.filter.cutoff_hz"));
  EXPECT_TRUE(contains(failure(R"({"criterion": {"combined": [{"weight": 1}]}})"),
                       "settings.criterion.combined[0].criterion: missing"));
  EXPECT_TRUE(contains(failure("[]"), "settings: expected an object"));
}
