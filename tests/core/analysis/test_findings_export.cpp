// The findings' files read back: the CSV's numbers equal the analysis values
// to the bit, the JSON holds every finding, and the aligned motions written
// as C3D and TRC read back with MotionDiff's readers to the same positions.
#include "analysis/AlignedMotions.h"
#include "analysis/FindingsExport.h"
#include "io/C3dWriter.h"
#include "io/ReadTake.h"
#include "io/TrcWriter.h"

#include <gtest/gtest.h>

#include <charconv>
#include <fstream>
#include <sstream>

#include "FindingsPairs.h"

using namespace md;
using namespace md::analysis;

namespace {

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// An empty field is a gap (NaN); otherwise the number, which must be exact.
void expectField(const std::string& f, double v, const std::string& what) {
  if (!std::isfinite(v)) {
    EXPECT_TRUE(f.empty()) << what << ": " << f;
    return;
  }
  double parsed = std::nan("");
  const auto r = std::from_chars(f.data(), f.data() + f.size(), parsed);
  ASSERT_TRUE(r.ec == std::errc() && r.ptr == f.data() + f.size()) << what << ": '" << f << "'";
  EXPECT_EQ(parsed, v) << what;
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

struct Pair {
  PreparedTake novice;
  Alignment alignment;
  Findings findings;
};

Pair bentPair() {
  const auto& e = test::demoExpert();
  const auto s = test::findingsSettings();
  const Segment m = test::segmentOf(e, "C-10");
  Pair p;
  p.novice = test::delayedCopy(test::bentElbow(e, "L", m.start + 40, m.start + 100, 21.0), m, 10,
                               110, 12.0);
  // A gap in the novice's hand, so gaps are exported too.
  const int fin = p.novice.take.find("LFIN");
  for (int64_t f = m.start + 50; f < m.start + 55; ++f) {
    p.novice.take.valid(f, fin) = false;
    p.novice.take.positions.row(f).segment<3>(3 * fin).setConstant(std::nan(""));
  }
  p.alignment = align(e, m, p.novice, m, s);
  p.findings = computeFindings(e, p.novice, p.alignment, false, s);
  return p;
}

}  // namespace

TEST(FindingsExport, CsvNumbersEqualTheAnalysisValues) {
  const Pair p = bentPair();
  const Findings& r = p.findings;
  const AlignedQuantities& q = r.quantities;
  ASSERT_FALSE(r.findings.empty());
  const auto dir = test::tempDir("findings-csv");
  writeFindingsCsv(dir / "aligned.csv", r);
  std::stringstream in(slurp(dir / "aligned.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(in, line));
  const auto head = fields(line);
  const size_t K = q.markers.size(), J = q.joints.size();
  ASSERT_EQ(head.size(), 7 + 5 * K + 3 * J);
  EXPECT_EQ(head[1], "reference_frame");
  EXPECT_EQ(head[7], q.markers[0].name + " distance (mm)");
  EXPECT_EQ(head[7 + 5 * K + 2], q.joints[0].name + " difference (deg)");
  size_t rows = 0, gaps = 0;
  for (; std::getline(in, line); ++rows) {
    ASSERT_LT(rows, q.points());
    const auto f = fields(line);
    ASSERT_EQ(f.size(), head.size()) << rows;
    const auto p = static_cast<Eigen::Index>(rows);
    EXPECT_EQ(f[0], std::to_string(rows));
    EXPECT_EQ(f[1], std::to_string(q.reference_frame[rows]));
    EXPECT_EQ(f[2], std::to_string(q.target_frame[rows]));
    expectField(f[3], static_cast<double>(q.reference_frame[rows]) / q.reference_rate_hz, "time");
    expectField(f[5], q.percent[rows], "percent");
    expectField(f[6], r.timing.lag_ms[static_cast<size_t>(q.referenceIndex(rows))], "lag");
    for (size_t k = 0; k < K; ++k) {
      const auto c = static_cast<Eigen::Index>(k);
      expectField(f[7 + 5 * k], q.distance(p, c), head[7 + 5 * k]);
      for (int a = 0; a < 3; ++a)
        expectField(f[8 + 5 * k + a], q.offset(p, 3 * c + a), head[8 + 5 * k + a]);
      expectField(f[11 + 5 * k], q.speed(p, c), head[11 + 5 * k]);
      gaps += f[7 + 5 * k].empty();
    }
    for (size_t j = 0; j < J; ++j) {
      const auto c = static_cast<Eigen::Index>(j);
      const size_t at = 7 + 5 * K + 3 * j;
      expectField(f[at], q.reference_angle(p, c), head[at]);
      expectField(f[at + 1], q.target_angle(p, c), head[at + 1]);
      expectField(f[at + 2], q.angle(p, c), head[at + 2]);
    }
  }
  EXPECT_EQ(rows, q.points());
  EXPECT_GE(gaps, 5u);  // the novice's hand gap
}

TEST(FindingsExport, JsonHoldsEveryFinding) {
  const Pair p = bentPair();
  const Findings& r = p.findings;
  const auto dir = test::tempDir("findings-json");
  writeFindingsJson(dir / "findings.json", r);
  const json::Value v = json::parse(slurp(dir / "findings.json"));
  EXPECT_EQ(v.at("motion").asString(), "C-10");
  EXPECT_EQ(v.at("mirrored").asBool(), false);
  EXPECT_EQ(v.at("tempo_ratio").asNumber(), r.timing.tempo_ratio);
  EXPECT_TRUE(v.at("corridor").isNull());
  EXPECT_EQ(v.at("options").at("threshold").at("angle_deg").asNumber(),
            r.options.threshold.angle_deg);
  ASSERT_EQ(v.at("notes").asArray().size(), r.notes.size());
  for (size_t k = 0; k < r.notes.size(); ++k)
    EXPECT_EQ(v.at("notes").asArray()[k].asString(), r.notes[k]);
  const auto& found = v.at("findings").asArray();
  ASSERT_EQ(found.size(), r.findings.size());
  bool timing = false;
  for (size_t k = 0; k < found.size(); ++k) {
    const Finding& f = r.findings[k];
    const json::Value& g = found[k];
    EXPECT_EQ(g.at("quantity").asString(), quantityName(f.quantity));
    EXPECT_EQ(g.at("name").asString(), f.name);
    EXPECT_EQ(g.at("text").asString(), f.text);
    EXPECT_EQ(g.at("value").asNumber(), f.value);
    EXPECT_EQ(g.at("peak").asNumber(), f.peak);
    EXPECT_EQ(g.at("severity").asNumber(), f.severity);
    EXPECT_EQ(g.at("reference_frames").asArray()[0].asInt(), f.reference_first);
    EXPECT_EQ(g.at("target_frames").asArray()[1].asInt(), f.target_last);
    EXPECT_EQ(g.at("percent").asArray()[1].asNumber(), f.end_percent);
    timing = timing || f.quantity == Quantity::Timing;
  }
  EXPECT_TRUE(timing);  // the pair was delayed as well as bent
}

TEST(FindingsExport, AlignedMotionsReadBackAsC3dAndTrc) {
  const auto& e = test::demoExpert();
  const Pair p = bentPair();
  const Take t = alignedMotions(e, p.novice, p.alignment, false);
  const int mr = e.take.markerCount(), mt = p.novice.take.markerCount();
  ASSERT_EQ(t.markerCount(), mr + mt);
  ASSERT_EQ(t.frameCount(), static_cast<int64_t>(p.alignment.path.size()));
  EXPECT_EQ(t.labels[0], std::string("expert:") + e.take.names[0]);
  EXPECT_EQ(t.labels[static_cast<size_t>(mr)], std::string("novice:") + p.novice.take.names[0]);
  const auto dir = test::tempDir("findings-motions");
  io::writeC3d(t, dir / "aligned.c3d");
  io::writeTrc(t, dir / "aligned.trc");
  for (const char* name : {"aligned.c3d", "aligned.trc"}) {
    const Take back = io::readTake(dir / name);
    // C3D stores floats; TRC six decimals.
    const double tol = std::string(name).ends_with("c3d") ? 1e-3 : 1e-6;
    ASSERT_EQ(back.labels, t.labels) << name;
    ASSERT_EQ(back.frameCount(), t.frameCount()) << name;
    EXPECT_NEAR(back.rate_hz, e.take.rate_hz, 1e-9);
    size_t gaps = 0;
    for (size_t q = 0; q < p.alignment.path.size(); ++q) {
      const auto f = static_cast<Eigen::Index>(q);
      const int64_t i = p.alignment.reference.start + p.alignment.path[q].first;
      const int64_t j = p.alignment.target.start + p.alignment.path[q].second;
      for (int m = 0; m < mr + mt; ++m) {
        const Take& src = m < mr ? e.take : p.novice.take;
        const int sm = m < mr ? m : m - mr;
        const int64_t sf = m < mr ? i : j;
        ASSERT_EQ(back.valid(f, m), src.valid(sf, sm)) << name << " " << q << " " << m;
        if (!src.valid(sf, sm)) {
          ++gaps;
          continue;
        }
        for (int a = 0; a < 3; ++a)
          ASSERT_NEAR(back.positions(f, 3 * m + a), src.positions(sf, 3 * sm + a), tol) << name;
      }
    }
    EXPECT_GE(gaps, 5u);
  }
}

TEST(FindingsExport, AMirroredNoviceIsExportedAsRecorded) {
  const auto& e = test::demoExpert();
  const auto s = test::findingsSettings();
  const Segment m = test::segmentOf(e, "C-10");
  const auto novice = mirroredCopy(e);
  const auto compared = mirroredCopy(novice);
  const Alignment a = align(e, m, compared, m, s);
  const Take t = alignedMotions(e, compared, a, true);
  const int mr = e.take.markerCount();
  for (size_t q = 0; q < a.path.size(); ++q) {
    const int64_t j = m.start + a.path[q].second;
    EXPECT_TRUE((t.positions.row(static_cast<Eigen::Index>(q))
                     .tail(3 * novice.take.markerCount())
                     .array() == novice.take.positions.row(j).array())
                    .all())
        << q;
  }
  EXPECT_EQ(t.labels[static_cast<size_t>(mr) + static_cast<size_t>(e.take.find("LELB"))],
            "novice:LELB");
}

TEST(FindingsExport, AnUnwritablePlaceIsAClearError) {
  const Pair p = bentPair();
  const auto bad = test::tempDir("findings-bad") / "missing-dir" / "findings.json";
  try {
    writeFindingsJson(bad, p.findings);
    FAIL() << "no error";
  } catch (const std::runtime_error& err) {
    EXPECT_NE(std::string(err.what()).find("findings.json"), std::string::npos) << err.what();
  }
  EXPECT_THROW(writeFindingsCsv(bad.parent_path() / "a.csv", p.findings), std::runtime_error);
}
