#include "dem/time_step.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace torshear::dem;

// Science notes section 2: soda-lime glass E = 70 GPa, nu = 0.23,
// rho = 2500 kg/m^3, R = 0.5 mm gives dt_R = 5.1e-7 s (2 digits printed).
TEST(TimeStep, RayleighMatchesPublishedExample)
{
  EXPECT_NEAR(rayleigh_time_step(0.5e-3, 70e9, 0.23, 2500.0), 5.1e-7, 0.05e-7);
}

// Hertz time of Chung & Ooi test 1 (glass, R = 10 mm, 20 m/s): the 2.87
// constant of LIGGGHTS against t_c = 40.3 us (2.868 in the closed form).
TEST(TimeStep, HertzContactTimeMatchesTest1)
{
  const double r = 0.01, m = 4.0 / 3.0 * M_PI * r * r * r * 2800.0;
  const double e_star = 4.8e10 / (2.0 * (1.0 - 0.04));
  EXPECT_NEAR(hertz_contact_time(0.5 * m, 0.5 * r, e_star, 20.0), 40.3e-6,
              0.2e-6);
}
