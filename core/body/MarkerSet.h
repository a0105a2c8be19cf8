// A marker-set definition (resources/markersets/*.json): which markers a
// capture system puts where on the body, and what MotionDiff builds from them:
// the waist frame, bones to draw, rigid groups for gap filling, joint angles,
// left/right pairs for mirroring, head/feet for the vertical-axis check and
// the chains that measure body size. Kept as data so a new lab's set is a
// file, not a code change. File format: docs/body.md.
#pragma once

#include "body/PointExpr.h"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace md::body {

// How the waist frame's axes come from the pelvis points (see WaistFrame.h).
enum class WaistKind {
  Four,    // right/left front and back markers (method.md)
  Sacral,  // right/left front and one sacral marker standing for both back markers
  Hips,    // skeletons: left/right hip joints, the root (origin) and a point above it
  Cloud,   // no pelvis: a body frame made from the take's markers (TakeFrame.h); not in files
};

struct WaistSpec {
  WaistKind kind = WaistKind::Four;
  // Four: all four; Sacral: right_front, left_front, sacral; Hips: the hip fields.
  PointExpr right_front, left_front, right_back, left_back, sacral;
  PointExpr left_hip, right_hip, root, up;
  std::vector<std::string> names() const;  // every marker name it needs
};

struct MarkerEntry {
  PointExpr label;      // a name or alternatives ("Hips|hip")
  std::string display;  // "left elbow"
  // The landmark it marks, the name under which takes recorded with different
  // sets are compared (docs/body.md, "Landmarks"); default: the first name of `label`.
  std::string landmark;
  // Other spellings of the first name ("L.ASIS", "L_IAS" for LASI), matched by
  // their readings (Label.h) like the name itself.
  std::vector<std::string> synonyms;
};

struct AngleSpec {
  std::string name;   // "left elbow"
  PointExpr a, b, c;  // angle at b between b->a and b->c, degrees
};

struct MarkerSet {
  std::string name;  // "dance41"
  std::string description;
  std::filesystem::path file;  // where it was loaded from (empty if parsed from text)
  std::vector<MarkerEntry> markers;
  std::vector<WaistSpec> waist;  // alternatives, the first the take can build is used
  std::vector<std::pair<PointExpr, PointExpr>> links;
  std::vector<std::vector<PointExpr>> rigid_groups;
  std::vector<AngleSpec> angles;
  std::vector<std::pair<PointExpr, PointExpr>> lr_pairs;  // (left, right)
  std::vector<PointExpr> head, feet;
  // Body size: each chain is a polyline of points; the measure is the median
  // over frames of the mean chain length (BodySize.h). standard_size_mm is the
  // measure of the standard body everyone is scaled to.
  std::vector<std::vector<PointExpr>> size_chains;
  double standard_size_mm = 0.0;
  // Labels this convention's files hold that are not on the body (model
  // outputs such as "LHipAngles", props): patterns with '*' and '?', compared with the
  // clean name ignoring case. Kept out of a body made from the take itself.
  std::vector<std::string> non_body;
};

// A marker-set file that cannot be used. what() reads
// "<file>: line L, column C: <problem>" (line/column for JSON syntax errors)
// or "<file>: <where>: <problem>" for content errors such as an unknown marker.
class MarkerSetError : public std::runtime_error {
 public:
  MarkerSetError(const std::filesystem::path& file, const std::string& problem, int line = -1,
                 int column = -1);
  const std::filesystem::path& file() const { return file_; }
  const std::string& problem() const { return problem_; }
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  std::filesystem::path file_;
  std::string problem_;
  int line_, column_;
};

// Parses and validates one definition. Every name a section uses must be
// declared in "markers" (catches typos); links, groups, pairs, head and feet
// take marker names (with alternatives), angles, waist and size chains may use
// mid(...). A key the format does not know, a label or synonym listed twice
// and a waist naming undeclared markers are errors naming the key path.
// `origin` names the text in messages.
MarkerSet parseMarkerSet(const std::string& json_text, const std::filesystem::path& origin);
// The definition as a marker-set file (parseMarkerSet reads it back equal).
std::string markerSetJson(const MarkerSet& set);
// True when `clean_name` matches one of the set's non_body patterns.
bool isNonBody(const MarkerSet& set, const std::string& clean_name);
MarkerSet loadMarkerSet(const std::filesystem::path& file);
// Every *.json of a directory, sorted by file name. Throws MarkerSetError for
// a missing or empty directory and for the first bad file.
std::vector<MarkerSet> loadMarkerSets(const std::filesystem::path& dir);

}  // namespace md::body
