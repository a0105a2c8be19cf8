#include "signal/RigidFit.h"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include <vector>

namespace md::signal {
namespace {

TEST(SignalRigidFit, RecoversAKnownMotion) {
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, -1.0, 0.4).normalized()).toRotationMatrix();
  const Eigen::Vector3d t(120.0, -40.0, 900.0);
  const std::vector<Eigen::Vector3d> from{{0, 0, 0}, {100, 0, 0}, {0, 80, 0}, {30, 20, 60}};
  std::vector<Eigen::Vector3d> to;
  for (const auto& p : from) to.push_back(R * p + t);
  const auto fit = fitRigid(from, to);
  ASSERT_TRUE(fit);
  EXPECT_LT((fit->rotation - R).norm(), 1e-12);
  EXPECT_LT((fit->translation - t).norm(), 1e-9);
  EXPECT_NEAR(fit->rotation.determinant(), 1.0, 1e-12);
}

TEST(SignalRigidFit, NeverReturnsAReflectionAndRejectsCollinearPoints) {
  // Mirror image of a planar set: the best proper rotation, not the reflection.
  const std::vector<Eigen::Vector3d> from{{0, 0, 0}, {100, 0, 0}, {0, 80, 0}, {50, 50, 10}};
  std::vector<Eigen::Vector3d> to;
  for (const auto& p : from) to.emplace_back(p.x(), p.y(), -p.z());
  const auto fit = fitRigid(from, to);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->rotation.determinant(), 1.0, 1e-12);
  const std::vector<Eigen::Vector3d> line{{0, 0, 0}, {1, 1, 1}, {5, 5, 5}};
  EXPECT_FALSE(fitRigid(line, line));
  EXPECT_FALSE(fitRigid(std::vector<Eigen::Vector3d>(from.begin(), from.begin() + 2),
                        std::vector<Eigen::Vector3d>(to.begin(), to.begin() + 2)));
}

}  // namespace
}  // namespace md::signal
