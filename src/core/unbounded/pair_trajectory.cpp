#include "pair_trajectory.h"

#include "fcm_pair_mobility.h"
#include "imposed_flow.h"

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <stdexcept>

namespace fcm {

SpheresInFlow::SpheresInFlow(std::vector<double> radii, double mu, const double g[9],
                             const LubricationModel *lubrication, const ContactLaw *contact) :
    radii_(std::move(radii)),
    mu_(mu), lubrication_(lubrication), contact_(contact)
{
  if (radii_.empty() || !(mu > 0.0))
    throw std::invalid_argument("spheres in flow: need spheres and mu > 0");
  for (double a : radii_)
    if (!(a > 0.0)) throw std::invalid_argument("spheres in flow: radii must be positive");
  for (int q = 0; q < 9; q++) g_[q] = g[q];
}

void SpheresInFlow::velocities(const double *x, const double *force, double *v, double *omega) const
{
  const int n = size(), dof = 11 * n;
  // FCM mobility: the sum of pair blocks; then the resistance K = M^-1 + sum of R^L
  Eigen::MatrixXd m(dof, dof);
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) {
      const double r[3] = {x[3 * i] - x[3 * j], x[3 * i + 1] - x[3 * j + 1],
                           x[3 * i + 2] - x[3 * j + 2]};
      m.block<11, 11>(11 * i, 11 * j) = fcm_mobility_block(radii_[i], radii_[j], r, mu_);
    }
  Eigen::MatrixXd k = m.inverse();

  // knowns: external plus contact forces, zero torques (on the fluid), E = -E_inf on every sphere
  Eigen::VectorXd f = Eigen::VectorXd::Zero(6 * n);
  for (int i = 0; i < n; i++)
    for (int c = 0; c < 3; c++) f(6 * i + c) = force ? force[3 * i + c] : 0.0;
  for (int i = 0; i < n; i++)
    for (int j = i + 1; j < n; j++) {
      const double r[3] = {x[3 * j] - x[3 * i], x[3 * j + 1] - x[3 * i + 1],
                           x[3 * j + 2] - x[3 * i + 2]};
      if (lubrication_) {
        const PairMatrix rl = lubrication_->correction(radii_[i], radii_[j], r, mu_);
        // a pair held at the gap floor sees the imposed flow at the floor's separation
        const std::array<double, 6> shift =
            lubrication_->held_flow_shift(radii_[i], radii_[j], r, g_);
        const int at[2] = {i, j};
        for (int a = 0; a < 2; a++)
          for (int b = 0; b < 2; b++) {
            k.block<11, 11>(11 * at[a], 11 * at[b]) += rl.block<11, 11>(11 * a, 11 * b);
            for (int row = 0; row < 6; row++)
              for (int c = 0; c < 3; c++)
                f(6 * at[a] + row) += rl(11 * a + row, 11 * b + c) * shift[3 * b + c];
          }
      }
      if (contact_) {
        const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
        const double a_mean = 0.5 * (radii_[i] + radii_[j]);
        const double push = contact_->evaluate(dist / a_mean - 2.0, a_mean).force;
        for (int c = 0; c < 3; c++)
          f(6 * i + c) -= push * r[c] / dist, f(6 * j + c) += push * r[c] / dist;
      }
    }
  const ImposedFlow flow = ImposedFlow::constant_gradient(g_);
  double e5[5];
  flow.strain_rate(e5);

  Eigen::MatrixXd kgg(6 * n, 6 * n), kge(6 * n, 5 * n);
  Eigen::VectorXd e(5 * n);
  for (int i = 0; i < n; i++)
    for (int c = 0; c < 5; c++) e(5 * i + c) = -e5[c];
  for (int r = 0; r < 6 * n; r++) {
    const int row = 11 * (r / 6) + r % 6;
    for (int c = 0; c < 6 * n; c++) kgg(r, c) = k(row, 11 * (c / 6) + c % 6);
    for (int c = 0; c < 5 * n; c++) kge(r, c) = k(row, 11 * (c / 5) + 6 + c % 5);
  }
  const Eigen::VectorXd gamma = kgg.ldlt().solve(f - kge * e);
  double w_inf[3];
  flow.rotation_rate(w_inf);
  for (int i = 0; i < n; i++) {
    double u[3];
    flow.velocity(x + 3 * i, u);
    for (int d = 0; d < 3; d++) {
      v[3 * i + d] = gamma(6 * i + d) + u[d];
      if (omega) omega[3 * i + d] = gamma(6 * i + 3 + d) + w_inf[d];
    }
  }
}

}    // namespace fcm
