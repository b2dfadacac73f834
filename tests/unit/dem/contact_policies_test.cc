#include "dem/contact_models/normal_hertz.h"

#include <gtest/gtest.h>

using namespace torshear::dem;

TEST(HertzNormal, ElasticForceScalesWithOverlapToThreeHalves)
{
  const HertzNormal::Params p{1.0e9};
  const double f1 = HertzNormal::evaluate(p, 1.0e-6, 1.0e-3).elastic_force;
  const double f2 = HertzNormal::evaluate(p, 4.0e-6, 1.0e-3).elastic_force;
  EXPECT_NEAR(f2 / f1, 8.0, 1e-12);
}
