// The local step patterns of the DTW recursion and their normalisations.
// Convention everywhere in md::match: i indexes the reference (N rows), j the
// query/target (M columns); d(i, j) >= 0 is the local cost.
#pragma once

#include <Eigen/Core>

#include <string_view>

namespace md::match {

enum class StepPattern {
  // g(i,j) = min(g(i-1,j) + d, g(i,j-1) + d, g(i-1,j-1) + 2d), g(0,0) = 2 d(0,0).
  // Every path has weight sum exactly N + M, hence the normaliser N + M.
  Symmetric2,
  // g(i,j) = d + min(g(i-1,j), g(i,j-1), g(i-1,j-1)), g(0,0) = d(0,0).
  // Weight sum = path length, between max(N,M) and N+M-1; normalised by N + M
  // (a fixed normaliser keeps the minimiser of the raw cost; see docs/dtw.md).
  Symmetric1,
  // g(i,j) = d + min(g(i-1,j), g(i-1,j-1), g(i-1,j-2)), g(0,0) = d(0,0).
  // Exactly one cell per reference row: weight sum N, normalised by N.
  // Feasible only when M - 1 <= 2 (N - 1).
  Asymmetric,
};

std::string_view toString(StepPattern p);
// Parses "symmetric2" | "symmetric1" | "asymmetric"; throws std::invalid_argument.
StepPattern parseStepPattern(std::string_view s);

// The divisor that turns the raw accumulated cost into the normalised one.
double normaliser(StepPattern p, Eigen::Index n, Eigen::Index m);

// Weight of d(0,0) at the start of a path (2 for Symmetric2: the diagonal
// weight, as if the path entered (0,0) diagonally from (-1,-1)).
double startWeight(StepPattern p);

}  // namespace md::match
