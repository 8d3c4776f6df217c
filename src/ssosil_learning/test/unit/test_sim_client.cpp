// The action SimClient sends answers exactly the observation it was computed for.
#include <gtest/gtest.h>

#include "ssosil_learning/ros_glue/sim_client.h"

namespace ssosil_learning {
namespace {

TEST(SimClient, TheActionCarriesTheObservationsStampAndStep) {
  ssosil_msgs::EpisodeStatus status;
  status.header.stamp = ros::Time(12, 345);
  status.step = 7;
  PolicyAction continuous;
  continuous.ok = true;
  continuous.continuous = {0.25f, -0.5f};
  const auto c = SimClient::actionFor(status, continuous);
  EXPECT_EQ(c->header.stamp, status.header.stamp);
  EXPECT_EQ(c->observation_seq, 7u);
  EXPECT_EQ(c->type, ssosil_msgs::Action::TYPE_CONTINUOUS);
  EXPECT_EQ(c->continuous, (std::vector<float>{0.25f, -0.5f}));

  PolicyAction discrete;
  discrete.ok = true;
  discrete.discrete = true;
  discrete.index = 3;
  status.step = 8;
  const auto d = SimClient::actionFor(status, discrete);
  EXPECT_EQ(d->observation_seq, 8u);
  EXPECT_EQ(d->type, ssosil_msgs::Action::TYPE_DISCRETE);
  EXPECT_EQ(d->discrete, 3);
  EXPECT_TRUE(d->continuous.empty());
}

}  // namespace
}  // namespace ssosil_learning
