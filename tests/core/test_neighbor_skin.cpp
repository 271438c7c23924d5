// The skin formula of neighbor_skin.h against hand-computed boxes: simple shear (the top four corners
// move at gammadot Ly), a stretching box (the far corner fastest), and the parameter checks.

#include "neighbor_skin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

TEST(NeighborSkin, SimpleShearMovesTheTopCorners)
{
  // fix deform xy erate 0.5 in a box of Ly = 20: Hdot_xy = 0.5 x 20 = 10, the corners at y = hi move at 10
  const double h_rate[6] = {0, 0, 0, 0, 0, 10.0}, lo_rate[3] = {0, 0, 0};
  double c[2];
  fcm::fastest_corners(h_rate, lo_rate, c);
  EXPECT_DOUBLE_EQ(c[0], 10.0);
  EXPECT_DOUBLE_EQ(c[1], 10.0);
  // k dt (2 v + c1 + c2) = 3 x 0.004 x (2 x 10.5 + 20) = 0.492
  EXPECT_NEAR(fcm::skin_for_steps(3, 0.004, 10.5, c), 0.492, 1e-15);
}

TEST(NeighborSkin, StretchingBoxAndMovingCorner)
{
  // x, y and z grow at rates 3, 4 and 12 about a corner moving at (1, 0, 0): the corner lambda = (1,1,1)
  // moves at (4, 4, 12), |.| = sqrt(176); the next fastest, (0,1,1), at (1, 4, 12): sqrt(161)
  const double h_rate[6] = {3.0, 4.0, 12.0, 0, 0, 0}, lo_rate[3] = {1.0, 0, 0};
  double c[2];
  fcm::fastest_corners(h_rate, lo_rate, c);
  EXPECT_DOUBLE_EQ(c[0], std::sqrt(176.0));
  EXPECT_DOUBLE_EQ(c[1], std::sqrt(161.0));
}

TEST(NeighborSkin, RefusesBadParameters)
{
  const double c[2] = {1.0, 1.0};
  EXPECT_THROW(fcm::skin_for_steps(0, 0.01, 1.0, c), std::invalid_argument);
  EXPECT_THROW(fcm::skin_for_steps(1, 0.0, 1.0, c), std::invalid_argument);
  EXPECT_THROW(fcm::skin_for_steps(1, 0.01, NAN, c), std::invalid_argument);
  EXPECT_THROW(fcm::skin_for_steps(1, 0.01, -1.0, c), std::invalid_argument);
}

TEST(NeighborSkin, BrownianShareIsTenStandardDeviationsOfTheSteps)
{
  // two spheres, 5 standard deviations each of sqrt(2 D k dt) per component
  EXPECT_NEAR(fcm::brownian_skin(2, 0.01, 0.5), 10.0 * std::sqrt(2.0 * 0.5 * 2 * 0.01), 1e-15);
  EXPECT_EQ(fcm::brownian_skin(3, 0.01, 0.0), 0.0);
  EXPECT_THROW(fcm::brownian_skin(1, 0.01, -1.0), std::invalid_argument);
  EXPECT_THROW(fcm::brownian_skin(0, 0.01, 1.0), std::invalid_argument);
}
