// Any capture a coach brings, through the real binary: every take of
// shared/data opens and a motion cut from it is found at its own place; a take
// compared with a copy named in another convention gives the same costs; a
// copy missing markers compares on the rest and names them; --marker-set.
#include "CliRun.h"
#include "TestData.h"
#include "analysis/PreparedTake.h"
#include "body/FindBody.h"
#include "io/C3dWriter.h"
#include "io/Json.h"
#include "io/ReadError.h"
#include "io/ReadTake.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <thread>

using md::test::runCli;
namespace fs = std::filesystem;
namespace json = md::json;

namespace {

// sample14.c3d (Plug-in Gait lower body, SACR) written as `name` with its
// labels renamed by `rename` (labels it lacks kept) and the columns `drop` left out.
fs::path writeCopy(const fs::path& dir, const std::string& name,
                   const std::map<std::string, std::string>& rename,
                   const std::vector<std::string>& drop = {}) {
  const md::Take in = md::io::readTake(md::test::sharedData("c3d-org/sample_14/sample14.c3d"));
  md::Take t = in;
  std::vector<int> keep;
  for (int k = 0; k < in.markerCount(); ++k)
    if (std::find(drop.begin(), drop.end(), in.names[static_cast<size_t>(k)]) == drop.end())
      keep.push_back(k);
  t.labels.clear();
  t.names.clear();
  t.resize(in.frameCount(), static_cast<int>(keep.size()));
  for (size_t i = 0; i < keep.size(); ++i) {
    const std::string& n = in.names[static_cast<size_t>(keep[i])];
    const auto it = rename.find(n);
    t.labels.push_back(it == rename.end() ? n : it->second);
    t.names.push_back(t.labels.back());
    t.positions.middleCols<3>(3 * static_cast<Eigen::Index>(i)) =
        in.positions.middleCols<3>(3 * keep[i]);
    t.valid.col(static_cast<Eigen::Index>(i)) = in.valid.col(keep[i]);
  }
  const fs::path file = dir / name;
  md::io::writeC3d(t, file);
  return file;
}

// The Cortex / Helen Hayes spelling of sample14's Plug-in Gait labels.
const std::map<std::string, std::string> kHelenHayes = {
    {"SACR", "V.Sacral"}, {"RASI", "R.ASIS"},  {"LASI", "L.ASIS"},  {"RTHI", "R.Thigh"},
    {"LTHI", "L.Thigh"},  {"RKNE", "R.Knee"},  {"LKNE", "L.Knee"},  {"RTIB", "R.Tibia"},
    {"LTIB", "L.Tibia"},  {"RANK", "R.Ankle"}, {"LANK", "L.Ankle"}, {"RTOE", "R.Toe"},
    {"LTOE", "L.Toe"},    {"RHEE", "R.Heel"}};

json::Value alignJson(const fs::path& a, const fs::path& b, const std::string& criterion,
                      std::string* err = nullptr) {
  // As recorded: this is about names, not about which version fits better (a
  // take against itself is never reflected, a copy of it may be).
  const auto r =
      runCli({"align", a.string(), "--segment", "20..80", b.string(), "--segment", "90..150",
              "--criterion", criterion, "--markers", "4", "--mirror", "off", "--json"});
  EXPECT_EQ(r.code, 0) << r.err;
  if (err) *err = r.err;
  return r.code == 0 ? json::parse(r.out) : json::Value();
}

}  // namespace

// Each take opens with a marker set or a body frame made from it, and a short
// motion cut from it (a third into the take, half a second long, 10 to 60
// frames) is found by search within 3 frames of where it was cut. Takes
// without one tracked marker are refused with a message naming the file.
TEST(cli_MarkerSets, EveryTakeFindsAMotionCutFromItAtItsOwnPlace) {
  MD_REQUIRE_SHARED_DATA();
  struct Job {
    std::string folder;
    fs::path file;
  };
  std::vector<Job> jobs;
  for (const char* folder : {"c3d-org", "trc", "bvh", "choreonet", "bandai"})
    for (const auto& f : md::test::sharedTakes(folder)) jobs.push_back({folder, f});
  std::mutex m;
  std::map<std::string, std::map<std::string, int>> count;
  std::vector<std::string> failures;
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      const Job& j = jobs[i];
      std::string outcome, failure;
      md::Take t;
      try {
        t = md::io::readTake(j.file);
      } catch (const md::ReadError&) {
        outcome = "unreadable";
      }
      if (outcome.empty() && (t.markerCount() == 0 || !t.valid.any())) {
        const auto r = runCli({"search", j.file.string(), "--segment", "0..1", j.file.string()});
        outcome = "refused (nothing tracked)";
        if (r.code != 2 || r.err.find(j.file.string()) == std::string::npos)
          failure = j.file.string() + ": expected a refusal naming the file, got " +
                    std::to_string(r.code) + " " + r.err;
      } else if (outcome.empty()) {
        const int64_t F = t.frameCount();
        const int64_t len = std::min<int64_t>(
            std::clamp<int64_t>(static_cast<int64_t>(std::lround(0.5 * t.rate_hz)), 10, 60), F / 3);
        const int64_t s = F / 3, e = s + len - 1;
        const auto r = runCli({"search", j.file.string(), "--segment",
                               std::to_string(s) + ".." + std::to_string(e), j.file.string(),
                               "--count", "1", "--json"});
        outcome = r.err.find("body frame made from the take") != std::string::npos
                      ? "found (frame from the take)"
                      : "found (marker set or hierarchy)";
        if (r.code != 0) {
          failure = j.file.string() + ": search failed: " + r.err;
        } else {
          const json::Value v = json::parse(r.out);
          const auto& occ = v.at("occurrences").asArray();
          if (occ.empty() || std::abs(occ[0].at("start_frame").asInt() - s) > 3 ||
              std::abs(occ[0].at("end_frame").asInt() - e) > 3)
            failure = j.file.string() + ": cut " + std::to_string(s) + ".." + std::to_string(e) +
                      " found at " + r.out;
        }
      }
      std::lock_guard lock(m);
      ++count[j.folder][failure.empty() ? outcome : "FAILED"];
      if (!failure.empty()) failures.push_back(failure);
    }
  };
  std::thread a(work), b(work);  // two processes at a time: the CI machine has two cores
  a.join();
  b.join();
  for (const auto& f : failures) ADD_FAILURE() << f;
  for (const auto& [folder, c] : count) {
    std::string line = folder + ":";
    for (const auto& [k, v] : c) line += " " + k + " " + std::to_string(v) + ";";
    std::printf("%s\n", line.c_str());
  }
}

TEST(cli_MarkerSets, ACopyNamedInAnotherConventionGivesTheSameCosts) {
  MD_REQUIRE_SHARED_DATA();
  const auto dir = md::test::tempDir("markersets-cli");
  const fs::path pig = writeCopy(dir, "pig.c3d", {});
  const fs::path hh = writeCopy(dir, "helenhayes.c3d", kHelenHayes);
  // Two sets: the copy is not read as Plug-in Gait under other names.
  const auto& sets = md::analysis::builtinMarkerSets();
  EXPECT_EQ(md::body::findBody(sets, md::io::readTake(pig)).model.set_name, "plugingait");
  EXPECT_EQ(md::body::findBody(sets, md::io::readTake(hh)).model.set_name, "helenhayes");
  for (const char* c : {"distance", "velocity", "acceleration", "angle"}) {
    SCOPED_TRACE(c);
    std::string err;
    const json::Value same = alignJson(pig, pig, c);
    const json::Value other = alignJson(pig, hh, c, &err);
    // Every landmark is in both: nothing left out, and the same attention markers.
    EXPECT_EQ(err.find("left out"), std::string::npos) << err;
    const double a = same.at("normalized_cost").asNumber(),
                 b = other.at("normalized_cost").asNumber();
    EXPECT_GT(a, 0.0);
    EXPECT_NEAR(a, b, 1e-9 * a);
    EXPECT_NEAR(same.at("cost").asNumber(), other.at("cost").asNumber(), 1e-9 * a);
    EXPECT_EQ(json::write(same.at("markers")), json::write(other.at("markers")));
    EXPECT_EQ(json::write(same.at("path")), json::write(other.at("path")));
  }
}

TEST(cli_MarkerSets, ACopyMissingFiveMarkersComparesOnTheRestAndNamesThem) {
  MD_REQUIRE_SHARED_DATA();
  const auto dir = md::test::tempDir("markersets-cli");
  const std::vector<std::string> five = {"RTHI", "LTHI", "RTIB", "LTIB", "RTOE"};
  const fs::path full = writeCopy(dir, "full.c3d", {});
  const fs::path less = writeCopy(dir, "less.c3d", {}, five);
  for (const char* c : {"distance", "acceleration", "angle"}) {
    SCOPED_TRACE(c);
    std::string err;
    const json::Value v = alignJson(full, less, c, &err);
    EXPECT_NE(err.find("note: full.c3d: 5 markers left out (not in less.c3d): LTHI, LTIB, RTHI, "
                       "RTIB, RTOE"),
              std::string::npos)
        << err;
    for (const auto& mk : v.at("markers").asArray())
      EXPECT_EQ(std::find(five.begin(), five.end(), mk.asString()), five.end()) << mk.asString();
    // Compared on the rest: exactly as the reduced take against itself.
    const json::Value rest = alignJson(less, less, c);
    EXPECT_NEAR(v.at("normalized_cost").asNumber(), rest.at("normalized_cost").asNumber(),
                1e-9 * rest.at("normalized_cost").asNumber());
  }
}

TEST(cli_MarkerSets, AMarkerSetFileIsTriedFirstAndABadOneFallsBack) {
  MD_REQUIRE_SHARED_DATA();
  const std::string take = md::test::sharedData("c3d-org/sample_13/Dance.c3d").string();
  const std::vector<std::string> search = {"search", take,      "--segment", "100..140",
                                           take,     "--count", "1"};
  // Channel labels fit no built-in set: a body frame made from the take, said so.
  auto r = runCli(search);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("body frame made from the take"), std::string::npos) << r.err;

  const auto dir = md::test::tempDir("markersets-cli");
  const fs::path good = dir / "phoenix.json";
  std::ofstream(good) << R"({"name": "phoenix", "markers": {"Channel101": "a", "Channel102": "b",
      "Channel103": "c", "Channel104": "d"},
    "waist": {"right_front": "Channel101", "left_front": "Channel102", "sacral": "Channel103"}})";
  auto args = search;
  args.insert(args.end(), {"--marker-set", good.string()});
  r = runCli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.err.find("body frame made from the take"), std::string::npos) << r.err;

  // A bad file: its error names the file and the key, and the take still opens.
  const fs::path bad = dir / "bad.json";
  std::ofstream(bad) << R"({"name": "bad", "colour": "red", "markers": {"A": "a"},
    "waist": {"right_front": "A", "left_front": "A", "sacral": "A"}})";
  args = search;
  args.insert(args.end(), {"--marker-set", bad.string()});
  r = runCli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ": colour: unknown key 'colour'"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("the built-in marker sets are used instead"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("body frame made from the take"), std::string::npos) << r.err;
  // A set that does not fit the take says so, too.
  args = search;
  const fs::path other = md::test::sourceDir() / "resources/markersets/dance41.json";
  args.insert(args.end(), {"--marker-set", other.string()});
  r = runCli(args);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("dance41.json: no marker set fits take 'Dance'"), std::string::npos)
      << r.err;
  EXPECT_NE(runCli({"search", "--help"}).out.find("--marker-set FILE"), std::string::npos);
}
