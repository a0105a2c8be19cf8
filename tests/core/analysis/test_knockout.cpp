// Knock-out validation of gap filling on real takes: measured samples of gap-free
// captures are deleted, filled again and compared with what was measured. Lives
// in test_analysis (not test_signal) because it needs the marker set's rigid groups
// (core/body). The table it prints is the one in docs/gapfill-evaluation.md.
#include "analysis/PreparedTake.h"
#include "body/BodyModel.h"
#include "io/ReadTake.h"
#include "signal/GapFill.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "TestData.h"

namespace md::analysis {
namespace {

using signal::GapFillOptions;

constexpr std::array<double, 5> kLengthsS = {0.05, 0.1, 0.2, 0.5, 1.0};
// Spread over the body: head, upper back, shoulder, elbow, wrist, waist, knee, ankle, toe.
// No two share a rigid group, so deleting them at the same time never takes a donor away.
const std::vector<std::string> kMarkers = {"LFHD", "C7",   "RSHO", "LELB", "RWRA",
                                           "LFWT", "RKNE", "LANK", "RTOE"};
constexpr int kGapsPerMarker = 6;    // per take and length
constexpr double kEndMarginS = 2.0;  // no gap this close to either end of the take
constexpr double kGuardS = 1.0;      // measured time kept between gaps of one marker
constexpr uint32_t kSeed = 20261212u;

enum Method { Spline, Rigid, Default, kMethods };
const std::array<const char*, kMethods> kMethodNames = {"spline", "rigid", "default"};

GapFillOptions methodOptions(Method m) {
  GapFillOptions o;  // Default: the shipped combination
  if (m == Spline) {
    o.rigid_body = false;
    o.max_gap_s = 10.0;  // longer than any gap here: the spline bridges all of them
  } else if (m == Rigid) {
    o.max_gap_s = 0.0;  // no gap is short enough for the spline: all go to the rigid groups
  }
  return o;
}

struct Acc {
  double sq = 0.0, max = 0.0;
  int64_t deleted = 0, filled = 0;
  double rms() const { return filled ? std::sqrt(sq / static_cast<double>(filled)) : NAN; }
  double share() const { return deleted ? static_cast<double>(filled) / deleted : NAN; }
};

struct KnockoutResult {
  // [method][length][0: all markers, 1: markers of a rigid group that can donate]
  std::array<std::array<std::array<Acc, 2>, kLengthsS.size()>, kMethods> total;
  // [method][length][index into kMarkers]
  std::array<std::array<std::vector<Acc>, kLengthsS.size()>, kMethods> perMarker;
  std::array<int64_t, kLengthsS.size()> planned{};  // samples meant to be deleted per length
  std::vector<bool> rigidFillable;                  // per kMarkers entry
  std::string takes;
};

// True when some group holds `m` and at least three others: the least a rigid fit needs.
bool rigidFillable(const signal::RigidGroups& groups, int m) {
  return std::any_of(groups.begin(), groups.end(), [m](const std::vector<int>& g) {
    return g.size() >= 4 && std::find(g.begin(), g.end(), m) != g.end();
  });
}

// Gap centres: kGapsPerMarker equal slots between the end margins, a centre drawn in each
// slot so that the longest gap plus the guard fits. Raw mt19937 output (its sequence is
// fixed by the standard, unlike the distributions') keeps the positions identical on every
// platform. The same centres serve every length, so lengths are compared on the same motion.
std::vector<int64_t> gapCentres(int64_t frames, double rate, std::mt19937& gen) {
  const auto margin = static_cast<int64_t>(kEndMarginS * rate);
  const auto longest = static_cast<int64_t>(std::lround(kLengthsS.back() * rate));
  const auto guard = static_cast<int64_t>(kGuardS * rate);
  const int64_t slot = (frames - 2 * margin) / kGapsPerMarker;
  const int64_t room = slot - longest - guard;
  std::vector<int64_t> c;
  if (room <= 0) return c;
  for (int k = 0; k < kGapsPerMarker; ++k)
    c.push_back(margin + k * slot + longest / 2 + static_cast<int64_t>(gen() % room));
  return c;
}

KnockoutResult runKnockout() {
  KnockoutResult res;
  for (auto& per_method : res.perMarker)
    for (auto& per_len : per_method) per_len.assign(kMarkers.size(), Acc{});
  const auto dir = test::sourceDir() / "resources/demo";
  uint32_t take_no = 0;
  for (const char* file : {"15.c3d", "ll_qq_02_2.c3d"}) {
    // Raw (not cleaned) positions: the truth is what the cameras measured.
    const Take truth = io::readTake(dir / file);
    const body::Recognition rec = body::recognise(builtinMarkerSets(), truth);
    const signal::RigidGroups& groups = rec.model.rigid_groups;
    EXPECT_EQ(truth.valid.count(), truth.valid.size()) << file << " is not gap-free";
    res.takes += (res.takes.empty() ? "" : ", ") + truth.name + " (" +
                 std::to_string(truth.frameCount()) + " frames, " +
                 std::to_string(static_cast<int>(truth.rate_hz)) + " Hz)";

    std::vector<int> idx;
    res.rigidFillable.clear();
    for (const auto& name : kMarkers) {
      idx.push_back(truth.find(name));
      EXPECT_GE(idx.back(), 0) << name << " missing in " << file;
      res.rigidFillable.push_back(idx.back() >= 0 && rigidFillable(groups, idx.back()));
    }
    std::mt19937 gen(kSeed + take_no++);
    std::vector<std::vector<int64_t>> centres;
    for (size_t k = 0; k < kMarkers.size(); ++k)
      centres.push_back(gapCentres(truth.frameCount(), truth.rate_hz, gen));

    for (size_t li = 0; li < kLengthsS.size(); ++li) {
      const auto n = static_cast<int64_t>(std::lround(kLengthsS[li] * truth.rate_hz));
      res.planned[li] += n * kGapsPerMarker * static_cast<int64_t>(kMarkers.size());
      Take holed = truth;
      for (size_t k = 0; k < kMarkers.size(); ++k) {
        if (idx[k] < 0) continue;
        for (int64_t c : centres[k])
          for (int64_t f = c - n / 2; f < c - n / 2 + n; ++f) {
            holed.valid(f, idx[k]) = false;
            for (int a = 0; a < 3; ++a) holed.positions(f, 3 * idx[k] + a) = NAN;
          }
      }
      for (int mi = 0; mi < kMethods; ++mi) {
        Take t = holed;
        signal::fillGaps(t, methodOptions(static_cast<Method>(mi)), groups);
        for (size_t k = 0; k < kMarkers.size(); ++k) {
          if (idx[k] < 0) continue;
          const int m = idx[k];
          for (int64_t c : centres[k])
            for (int64_t f = c - n / 2; f < c - n / 2 + n; ++f) {
              Acc* accs[3] = {&res.total[mi][li][0], &res.perMarker[mi][li][k],
                              res.rigidFillable[k] ? &res.total[mi][li][1] : nullptr};
              double e = 0.0;
              const bool filled = t.valid(f, m);
              if (filled)
                e = (t.positions.block<1, 3>(f, 3 * m) - truth.positions.block<1, 3>(f, 3 * m))
                        .norm();
              for (Acc* acc : accs) {
                if (!acc) continue;
                ++acc->deleted;
                if (!filled) continue;
                ++acc->filled;
                acc->sq += e * e;
                acc->max = std::max(acc->max, e);
              }
            }
        }
      }
    }
  }
  return res;
}

const KnockoutResult& knockout() {
  static const KnockoutResult r = runKnockout();
  return r;
}

std::string cell(const Acc& a, bool share) {
  std::ostringstream s;
  if (a.filled == 0)
    s << "-";
  else
    s << std::fixed << std::setprecision(1) << a.rms();
  if (share) s << " (" << std::lround(100.0 * a.share()) << "%)";
  return s.str();
}

void printTable(const KnockoutResult& r) {
  std::ostringstream o;
  o << "Knock-out gap filling: " << r.takes << "; " << kMarkers.size() << " markers x "
    << kGapsPerMarker << " gaps per take and length, seed " << kSeed << "\n";
  auto header = [&](const char* title, const char* first = "method") {
    o << "\n" << title << "\n" << std::left << std::setw(22) << first;
    for (double l : kLengthsS)
      o << std::right << std::setw(14) << (std::to_string(l).substr(0, 4) + " s");
    o << "\n";
  };
  const char* subset[2] = {"RMS mm (filled share), all markers",
                           "RMS mm (filled share), markers of a >=4-marker rigid group:"};
  for (int s = 0; s < 2; ++s) {
    std::string title = subset[s];
    if (s == 1)
      for (size_t k = 0; k < kMarkers.size(); ++k)
        if (r.rigidFillable[k]) title += " " + kMarkers[k];
    header(title.c_str());
    for (int mi = 0; mi < kMethods; ++mi) {
      o << std::left << std::setw(22) << kMethodNames[mi];
      for (size_t li = 0; li < kLengthsS.size(); ++li)
        o << std::right << std::setw(14) << cell(r.total[mi][li][s], true);
      o << "\n";
    }
  }
  header("max error mm, all markers");
  for (int mi = 0; mi < kMethods; ++mi) {
    o << std::left << std::setw(22) << kMethodNames[mi];
    for (size_t li = 0; li < kLengthsS.size(); ++li) {
      std::ostringstream c;
      c << std::fixed << std::setprecision(1) << r.total[mi][li][0].max;
      o << std::right << std::setw(14) << c.str();
    }
    o << "\n";
  }
  header("RMS mm per marker (spline / rigid; '-' = not filled)", "marker");
  for (size_t k = 0; k < kMarkers.size(); ++k) {
    o << std::left << std::setw(22) << kMarkers[k];
    for (size_t li = 0; li < kLengthsS.size(); ++li)
      o << std::right << std::setw(14)
        << (cell(r.perMarker[Spline][li][k], false) + " / " +
            cell(r.perMarker[Rigid][li][k], false));
    o << "\n";
  }
  std::cout << o.str() << std::flush;
}

size_t lengthIndex(double s) {
  return static_cast<size_t>(std::find(kLengthsS.begin(), kLengthsS.end(), s) - kLengthsS.begin());
}

TEST(GapFillKnockout, PrintsTheTable) {
  const KnockoutResult& r = knockout();
  printTable(r);
  ASSERT_EQ(r.rigidFillable.size(), kMarkers.size());
  // Every gap of every marker was placed (none fell off a take too short for its slots).
  for (size_t li = 0; li < kLengthsS.size(); ++li)
    EXPECT_EQ(r.total[Spline][li][0].deleted, r.planned[li]) << kLengthsS[li] << " s";
}

TEST(GapFillKnockout, SplineBridgesShortGapsWithinMillimetres) {
  const KnockoutResult& r = knockout();
  for (size_t li = 0; li < kLengthsS.size(); ++li)
    EXPECT_EQ(r.total[Spline][li][0].share(), 1.0) << kLengthsS[li] << " s";
  // 0.05 s at 80 Hz is 4 samples. Body motion has little power above ~10 Hz (which is
  // why 6 Hz low-pass is usual); the cubic spline's error over a gap of length T is of
  // order T^4/384 * |x''''|, and a 10 mm component at 10 Hz (|x''''| = (2 pi 10)^4 * 10 mm)
  // gives ~2.5 mm at T = 0.05 s. So 5 mm RMS is generous on all markers, wrists included.
  EXPECT_LT(r.total[Spline][lengthIndex(0.05)][0].rms(), 5.0);
  // The interpolation error grows with the gap (the motion in it is less and less cubic):
  // each length doubles or more than doubles T, so the RMS must rise at every step.
  for (size_t li = 1; li < kLengthsS.size(); ++li)
    EXPECT_GT(r.total[Spline][li][0].rms(), r.total[Spline][li - 1][0].rms())
        << kLengthsS[li] << " s";
}

TEST(GapFillKnockout, RigidBodyKeepsLongGapsWithinCentimetres) {
  const KnockoutResult& r = knockout();
  // Head, waist, upper back and feet each have a >= 4-marker group; the arm and shank
  // groups have three markers: two donors, one fewer than a rigid fit needs; they stay unfilled.
  for (size_t k = 0; k < kMarkers.size(); ++k)
    EXPECT_EQ(r.rigidFillable[k], kMarkers[k] != "RSHO" && kMarkers[k] != "LELB" &&
                                      kMarkers[k] != "RWRA" && kMarkers[k] != "RKNE")
        << kMarkers[k];
  for (size_t li = 0; li < kLengthsS.size(); ++li)
    EXPECT_EQ(r.total[Rigid][li][1].share(), 1.0) << kLengthsS[li] << " s";
  // The rigid estimate does not extrapolate motion, so its error depends on how rigid the
  // group is (skin and soft tissue move markers on a segment by ~1 cm, the trunk bends)
  // rather than on the gap length; 30 mm is three times the usual soft-tissue artefact.
  EXPECT_LT(r.total[Rigid][lengthIndex(1.0)][1].rms(), 30.0);
  // Over a whole second a dancer's head, pelvis and feet do not move on a cubic; the
  // group geometry still holds, so the rigid fill must win clearly at 1 s.
  EXPECT_LT(2.0 * r.total[Rigid][lengthIndex(1.0)][1].rms(),
            r.total[Spline][lengthIndex(1.0)][1].rms());
}

TEST(GapFillKnockout, DefaultIsNeverWorseThanTheWorseMethod) {
  const KnockoutResult& r = knockout();
  for (size_t li = 0; li < kLengthsS.size(); ++li) {
    // On markers every method fills completely the three RMS are over the same samples.
    const Acc& d = r.total[Default][li][1];
    EXPECT_EQ(d.share(), 1.0) << kLengthsS[li] << " s";
    const double worse = std::max(r.total[Spline][li][1].rms(), r.total[Rigid][li][1].rms());
    EXPECT_LE(d.rms(), worse + 0.5) << kLengthsS[li] << " s";  // 0.5 mm: marker noise
    // Up to max_gap_s the default splines every gap; beyond it only rigid fills happen.
    const bool short_gap = kLengthsS[li] <= GapFillOptions{}.max_gap_s;
    EXPECT_EQ(r.total[Default][li][0].share() == 1.0, short_gap) << kLengthsS[li] << " s";
  }
}

}  // namespace
}  // namespace md::analysis
