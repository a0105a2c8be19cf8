// Synthetic takes for the body and features tests: the 41 dance markers on a
// bilaterally symmetric template body (x right, y forward, z up, mm, pelvis
// centre at the origin), limbs oscillating smoothly in the body frame, the
// whole body moving, turning and tilting in the lab.
#pragma once

#include "TestData.h"
#include "body/MarkerSet.h"
#include "io/Take.h"

#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace md::test {

// Every shipped marker set (resources/markersets), loaded once.
inline const std::vector<body::MarkerSet>& shippedSets() {
  static const std::vector<body::MarkerSet> s =
      body::loadMarkerSets(sourceDir() / "resources" / "markersets");
  return s;
}

// A take of the given stored labels (clean names: prefix removed): marker k
// moves on its own smooth path around its own place, so any three make a
// frame and none is fixed in the lab.
inline Take takeWithLabels(const std::vector<std::string>& labels, int frames = 20) {
  Take t;
  t.name = "named";
  t.rate_hz = 100;
  t.labels = labels;
  for (const auto& l : labels) t.names.push_back(cleanMarkerName(l));
  t.resize(frames, static_cast<int>(labels.size()));
  for (int f = 0; f < frames; ++f)
    for (size_t k = 0; k < labels.size(); ++k) {
      const double a = 0.9 * static_cast<double>(k);
      t.positions.row(f).segment<3>(3 * static_cast<Eigen::Index>(k)) =
          Eigen::RowVector3d(300 * std::cos(a) + 20 * f, 300 * std::sin(a) + 5 * f,
                             100 + 60.0 * static_cast<double>(k));
      t.valid(f, static_cast<Eigen::Index>(k)) = true;
    }
  return t;
}

// The 41-marker dance set of the shared captures, loaded once.
inline const body::MarkerSet& dance41() {
  static const body::MarkerSet s =
      body::loadMarkerSet(sourceDir() / "resources" / "markersets" / "dance41.json");
  return s;
}

struct SyntheticOptions {
  int frames = 240;
  double rate_hz = 80.0;
  double limb_amplitude = 1.0;  // scales the limbs' own motion (0: rigid template)
  bool pelvis_moves = true;     // translation, heading and tilt in the lab
};

inline const std::vector<std::pair<std::string, Eigen::Vector3d>>& dance41Template() {
  using V = Eigen::Vector3d;
  // Left side written once; the right side mirrors x.
  static const std::vector<std::pair<std::string, Eigen::Vector3d>> t = [] {
    std::vector<std::pair<std::string, V>> centre = {{"C7", V(0, -60, 500)},
                                                     {"T10", V(0, -110, 250)},
                                                     {"CLAV", V(0, 60, 450)},
                                                     {"STRN", V(0, 90, 320)},
                                                     {"RBAC", V(80, -100, 380)}};
    std::vector<std::pair<std::string, V>> left = {
        {"FHD", V(-60, 80, 700)},    {"BHD", V(-60, -80, 700)},   {"SHO", V(-180, 0, 460)},
        {"UPA", V(-200, 0, 330)},    {"ELB", V(-220, 0, 200)},    {"FRM", V(-220, 30, 100)},
        {"WRA", V(-220, 40, -30)},   {"WRB", V(-240, 10, -30)},   {"FIN", V(-230, 30, -110)},
        {"FWT", V(-120, 70, 20)},    {"BWT", V(-90, -100, 60)},   {"THI", V(-130, 40, -250)},
        {"KNE", V(-110, 30, -480)},  {"SHN", V(-110, 40, -700)},  {"ANK", V(-110, -10, -920)},
        {"HEE", V(-110, -60, -960)}, {"TOE", V(-110, 140, -970)}, {"MT5", V(-150, 80, -965)}};
    std::vector<std::pair<std::string, V>> all = centre;
    for (const auto& [n, p] : left) {
      all.emplace_back("L" + n, p);
      all.emplace_back("R" + n, V(-p.x(), p.y(), p.z()));
    }
    return all;
  }();
  return t;
}

// Pelvis pose in the lab at time s (seconds).
inline Eigen::Isometry3d syntheticPelvis(double s, bool moves) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, 1000);
  if (!moves) return T;
  T.translation() += Eigen::Vector3d(500 * std::sin(0.3 * s), 300 * std::cos(0.4 * s) - 300,
                                     30 * std::sin(2.0 * s));
  T.linear() = (Eigen::AngleAxisd(0.4 + 1.2 * std::sin(0.5 * s), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(0.08 * std::sin(1.1 * s), Eigen::Vector3d::UnitX()) *
                Eigen::AngleAxisd(0.05 * std::cos(0.7 * s), Eigen::Vector3d::UnitY()))
                   .toRotationMatrix();
  return T;
}

inline Take syntheticDance(const SyntheticOptions& o = {}) {
  const auto& tpl = dance41Template();
  Take t;
  t.name = "synthetic";
  t.format = "synthetic";
  t.rate_hz = o.rate_hz;
  for (const auto& [n, p] : tpl) {
    t.labels.push_back("subj:" + n);
    t.names.push_back(n);
  }
  const int M = static_cast<int>(tpl.size());
  t.resize(o.frames, M);
  for (int f = 0; f < o.frames; ++f) {
    const double s = f / o.rate_hz;
    const Eigen::Isometry3d pelvis = syntheticPelvis(s, o.pelvis_moves);
    for (int m = 0; m < M; ++m) {
      const std::string& n = tpl[m].first;
      Eigen::Vector3d local = tpl[m].second;
      const bool waist = n.size() == 4 && n.substr(2) == "WT";
      if (!waist) {  // limbs: smooth, distinct per marker, larger towards the hands and feet
        const double k = 1.0 + 0.37 * m;
        const double amp = o.limb_amplitude * (std::abs(local.z()) < 150 ? 60.0 : 25.0);
        local += amp * Eigen::Vector3d(std::sin(1.3 * s + k), std::cos(0.9 * s + 0.5 * k),
                                       std::sin(1.7 * s + 0.3 * k));
      }
      t.positions.row(f).segment<3>(3 * m) = (pelvis * local).transpose();
      t.valid(f, m) = true;
    }
  }
  return t;
}

// p -> R p + shift for every tracked sample.
inline void transformTake(Take& t, const Eigen::Matrix3d& R, const Eigen::Vector3d& shift) {
  for (Eigen::Index f = 0; f < t.frameCount(); ++f)
    for (int m = 0; m < t.markerCount(); ++m) {
      auto p = t.positions.row(f).segment<3>(3 * m);
      p = (R * p.transpose() + shift).transpose();
    }
}

}  // namespace md::test
