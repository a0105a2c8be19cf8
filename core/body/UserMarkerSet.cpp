#include "body/UserMarkerSet.h"

#include "body/BodyModel.h"
#include "body/Label.h"
#include "io/AtomicWrite.h"
#include "io/Json.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <system_error>

namespace md::body {

MarkerSet markerSetFromMapping(const MarkerMapping& m, const std::filesystem::path& origin) {
  // Built as a marker-set file and parsed, so a mapping obeys exactly the
  // rules (and gives exactly the messages) of a file written by hand.
  auto displayOf = [&](size_t k) {
    return k < m.display.size() && !m.display[k].empty() ? m.display[k] : m.labels[k];
  };
  json::Object markers;
  for (size_t k = 0; k < m.labels.size(); ++k) markers.emplace_back(m.labels[k], displayOf(k));
  json::Object waist;
  if (m.one_sacral)
    waist = {{"right_front", m.right_front}, {"left_front", m.left_front}, {"sacral", m.sacral}};
  else
    waist = {{"right_front", m.right_front},
             {"left_front", m.left_front},
             {"right_back", m.right_back},
             {"left_back", m.left_back}};
  json::Array links;
  std::map<std::string, std::vector<std::string>> neighbours;
  for (const auto& [a, b] : m.bones) {
    links.push_back(json::Array{a, b});
    neighbours[a].push_back(b);
    neighbours[b].push_back(a);
  }
  json::Object angles;
  for (size_t k = 0; k < m.labels.size(); ++k) {
    auto it = neighbours.find(m.labels[k]);
    if (it != neighbours.end() && it->second.size() == 2)
      angles.emplace_back(displayOf(k), json::Array{it->second[0], m.labels[k], it->second[1]});
  }
  json::Array pairs;  // the same words on opposite sides ("L_Elbow" / "R_Elbow")
  for (const auto& [l, r] : sidePairs(m.labels))
    pairs.push_back(json::Array{m.labels[l], m.labels[r]});

  json::Object root{{"name", m.name},
                    {"description", "made with the marker mapping dialog"},
                    {"markers", std::move(markers)},
                    {"waist", std::move(waist)}};
  if (!links.empty()) root.emplace_back("links", std::move(links));
  if (!angles.empty()) root.emplace_back("angles", std::move(angles));
  if (!pairs.empty()) root.emplace_back("lr_pairs", std::move(pairs));
  return parseMarkerSet(json::write(json::Value(std::move(root)), 2), origin);
}

std::filesystem::path saveUserMarkerSet(const MarkerSet& set, const std::filesystem::path& dir) {
  std::string stem;
  for (char c : set.name)
    stem += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ? c : '_';
  if (stem.empty()) stem = "markerset";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw MarkerSetError(dir, "cannot create the folder: " + ec.message());
  const auto file = dir / (stem + ".json");
  io::writeAtomically(file, markerSetJson(set));
  return file;
}

std::vector<MarkerSet> loadUserMarkerSets(const std::filesystem::path& dir,
                                          std::vector<std::string>* problems) {
  std::vector<MarkerSet> out;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return out;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    try {
      out.push_back(loadMarkerSet(f));
    } catch (const MarkerSetError& e) {
      if (problems) problems->push_back(e.what());
    }
  }
  return out;
}

const MarkerSet* findUserMarkerSet(const std::vector<MarkerSet>& user_sets, const Take& take) {
  const MarkerSet* best = nullptr;
  for (const auto& s : user_sets) {
    bool all = true;
    for (const auto& e : s.markers) all = all && take.find(e.label.names().front()) >= 0;
    if (!all || (best && best->markers.size() >= s.markers.size())) continue;
    try {
      bind(s, take);
      best = &s;
    } catch (const std::runtime_error&) {
      // its waist does not fit this take
    }
  }
  return best;
}

}  // namespace md::body
