// A body point as a marker-set file names it: a marker ("LELB"), alternatives
// tried in order ("LeftUpLeg|LeftHip|lThigh", for skeletons that name the same
// joint differently) or the mean of points ("mid(LWRA,LWRB)", a virtual point
// such as the wrist centre). Resolved against a take it becomes a BodyPoint: a
// fixed weighted sum of marker columns, cheap to evaluate on any frame.
#pragma once

#include "io/Take.h"

#include <Eigen/Core>

#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace md::body {

struct PointExpr {
  enum class Kind { Name, Mid, Alt };
  Kind kind = Kind::Name;
  std::string name;                 // Kind::Name
  std::vector<PointExpr> children;  // Mid: averaged; Alt: first that resolves wins
  std::string text;                 // as written, for messages

  bool isPlainName() const;                // a name or alternatives of names (no mid)
  std::vector<std::string> names() const;  // every marker name mentioned, in order
};

// Grammar: alt := term ('|' term)* ; term := 'mid(' alt (',' alt)* ')' | name.
// Names are trimmed; throws std::invalid_argument with a short reason.
PointExpr parsePointExpr(const std::string& text);

// A resolved point: sum of weight * position of the given take marker columns.
struct BodyPoint {
  std::vector<std::pair<int, double>> terms;
  std::string text;

  bool empty() const { return terms.empty(); }
  // Evaluates on one row of a frames x 3M block (NaN propagates from any gap).
  template <class Derived>
  Eigen::Vector3d at(const Eigen::MatrixBase<Derived>& rows, Eigen::Index f) const {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (const auto& [m, w] : terms) p += w * rows.row(f).template segment<3>(3 * m).transpose();
    return p;
  }
  // True when every marker of the point is tracked at frame f of the take.
  bool valid(const Take& take, Eigen::Index f) const;
};

// Resolves against the take's clean names (Take::find); nullopt-like empty
// BodyPoint when some required marker is absent.
BodyPoint resolve(const PointExpr& e, const Take& take);
// Resolves with a marker set's match (LabelMatch.h): declared name -> take column.
BodyPoint resolve(const PointExpr& e, const std::unordered_map<std::string, int>& columns);

}  // namespace md::body
