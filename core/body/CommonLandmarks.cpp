#include "body/CommonLandmarks.h"

#include <algorithm>
#include <map>
#include <tuple>

namespace md::body {

namespace {

std::string numbered(size_t i) {
  std::string s = "take ";
  return s.append(std::to_string(i + 1));
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

const Joint* jointNamed(const std::vector<Joint>& joints, const std::string& n) {
  for (const auto& j : joints)
    if (j.name == n) return &j;
  return nullptr;
}

}  // namespace

std::vector<LeftOut> keepCommonLandmarks(const std::vector<BodyModel*>& models,
                                         const std::vector<std::string>& names) {
  std::vector<LeftOut> out;
  const size_t T = models.size();
  auto label = [&](size_t i) { return i < names.size() ? names[i] : numbered(i); };
  // The models as given: reasons refer to them, not to what is already trimmed.
  std::vector<std::vector<std::string>> landmarksOf;
  std::vector<std::vector<Joint>> jointsOf;
  for (const auto* m : models) {
    landmarksOf.push_back(m->landmarks);
    jointsOf.push_back(m->joints);
  }
  for (size_t i = 0; i < T; ++i) {
    BodyModel& m = *models[i];
    std::vector<int> markers;
    std::vector<std::string> display, landmarks;
    for (size_t k = 0; k < m.markers.size(); ++k) {
      std::vector<std::string> lacking;
      for (size_t o = 0; o < T; ++o) {
        const auto& l = landmarksOf[o];
        if (o != i && std::find(l.begin(), l.end(), m.landmarks[k]) == l.end())
          lacking.push_back(label(o));
      }
      if (lacking.empty()) {
        markers.push_back(m.markers[k]);
        display.push_back(m.display[k]);
        landmarks.push_back(m.landmarks[k]);
      } else {
        const std::string why = "not in " + join(lacking);
        out.push_back({i, m.landmarks[k], false, why, why, {}});
      }
    }
    std::vector<Joint> joints;
    for (const auto& j : m.joints) {
      std::vector<std::string> lacking, differing, differingTakes, theirs;
      for (size_t o = 0; o < T; ++o) {
        if (o == i) continue;
        const Joint* other = jointNamed(jointsOf[o], j.name);
        if (!other) {
          lacking.push_back(label(o));
        } else if (other->definition != j.definition) {
          differing.push_back(label(o) + " (" + other->definition + ")");
          differingTakes.push_back(label(o));
          theirs.push_back(other->definition + " in " + label(o));
        }
      }
      if (lacking.empty() && differing.empty()) {
        joints.push_back(j);
        continue;
      }
      std::string why = lacking.empty() ? std::string() : "not in " + join(lacking);
      std::string reason = why, example;
      if (!differing.empty()) {
        const std::string sep = why.empty() ? "" : "; ";
        why += sep + "defined from other landmarks in " + join(differing) + " than here (" +
               j.definition + ")";
        reason += sep + "defined from other landmarks in " + join(differingTakes);
        example = "the " + j.name + " is " + join(theirs) + " and " + j.definition + " here";
      }
      out.push_back({i, j.name, true, why, reason, example});
    }
    m.markers = std::move(markers);
    m.display = std::move(display);
    m.landmarks = std::move(landmarks);
    m.joints = std::move(joints);
  }
  return out;
}

std::vector<std::string> describeLeftOut(const std::vector<LeftOut>& left_out,
                                         const std::vector<std::string>& names) {
  // Grouped by take, kind and reason, in order of first appearance.
  std::vector<std::tuple<size_t, bool, std::string>> keys;
  std::map<std::tuple<size_t, bool, std::string>, std::vector<std::string>> groups;
  std::map<std::tuple<size_t, bool, std::string>, std::string> example;
  for (const auto& l : left_out) {
    const std::string& reason = l.reason.empty() ? l.why : l.reason;
    auto k = std::make_tuple(l.take, l.joint, reason);
    if (!groups.count(k)) {
      keys.push_back(k);
      example[k] = l.example;
    }
    groups[k].push_back(l.name);
  }
  std::vector<std::string> lines;
  for (const auto& k : keys) {
    const auto& [take, joint, why] = k;
    const auto& v = groups[k];
    const std::string who = take < names.size() ? names[take] : numbered(take);
    lines.push_back(who + ": " + std::to_string(v.size()) + (joint ? " joint" : " marker") +
                    (v.size() == 1 ? "" : "s") + " left out (" + why + "): " + join(v) +
                    (example[k].empty()
                         ? ""
                         : " (" + std::string(v.size() > 1 ? "e.g. " : "") + example[k] + ")"));
  }
  return lines;
}

}  // namespace md::body
