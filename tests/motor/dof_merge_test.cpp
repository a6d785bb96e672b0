#include "prehend/motor/dof_merge.h"

#include <gtest/gtest.h>

#include <vector>

#include "prehend/engine/anthropometry.h"

namespace prehend {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

class DofMergeTest : public ::testing::Test {
 protected:
  DofMergeTest() : body_(make_body()), merge_(body_), q_(Eigen::VectorXd::Zero(body_.dof_count())) {}
  Body body_;
  DofMerge merge_;
  Eigen::VectorXd q_;
};

TEST_F(DofMergeTest, HighestPriorityWins) {
  const DofId elbow = body_.dof("r_elbow.flexion");
  const std::vector<DofRequest> requests{{elbow, 30 * kDeg, 1, 5, 100}, {elbow, 60 * kDeg, 2, 1, 200}};
  merge_.merge(requests, q_);
  EXPECT_DOUBLE_EQ(q_[elbow], 60 * kDeg);
  EXPECT_EQ(merge_.winners()[elbow], 200);
}

TEST_F(DofMergeTest, TieGoesToTheMostRecentlyStarted) {
  const DofId elbow = body_.dof("r_elbow.flexion");
  std::vector<DofRequest> requests{{elbow, 30 * kDeg, 1, 7, 1}, {elbow, 60 * kDeg, 1, 3, 2}};
  merge_.merge(requests, q_);
  EXPECT_DOUBLE_EQ(q_[elbow], 30 * kDeg);
  std::swap(requests[0], requests[1]);  // order of the requests does not matter
  merge_.merge(requests, q_);
  EXPECT_DOUBLE_EQ(q_[elbow], 30 * kDeg);
}

TEST_F(DofMergeTest, UnclaimedDofsKeepTheirValue) {
  const DofId wrist = body_.dof("r_radiocarpal.flexion");
  q_[wrist] = 12 * kDeg;
  merge_.merge(std::vector<DofRequest>{{body_.dof("r_elbow.flexion"), 0.5, 0, 0, 0}}, q_);
  EXPECT_DOUBLE_EQ(q_[wrist], 12 * kDeg);
  EXPECT_EQ(merge_.winners()[wrist], -1);
}

TEST_F(DofMergeTest, LimitsAndCouplingsApplyAfterTheMerge) {
  const DofId pip = body_.dof("r_carpal_proximal_interphalangeal_3.flexion");
  const DofId dip = body_.dof("r_carpal_distal_interphalangeal_3.flexion");
  const DofId elbow = body_.dof("r_elbow.flexion");
  // A program asks for the DIP directly and another for an elbow past its limit.
  merge_.merge(std::vector<DofRequest>{{pip, 90 * kDeg, 0, 0, 1}, {dip, 10 * kDeg, 5, 0, 2}, {elbow, 3.0, 0, 0, 3}},
               q_);
  EXPECT_NEAR(q_[dip], 60 * kDeg, 1e-12);  // the coupling overrides the request
  EXPECT_DOUBLE_EQ(q_[elbow], 150 * kDeg);
  EXPECT_EQ(body_.count_limit_violations(q_), 0);
}

TEST_F(DofMergeTest, RejectsAnUnknownDof) {
  EXPECT_THROW(merge_.merge(std::vector<DofRequest>{{body_.dof_count(), 0.0, 0, 0, 0}}, q_), std::exception);
}

}  // namespace
}  // namespace prehend
