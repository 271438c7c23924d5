// Two rigid spheres in an unbounded linear flow from the exact two-sphere resistance functions alone
// (resistance_exact.h, Jeffrey & Onishi; assembled with pair_tensors.h): no FCM, no lubrication
// correction. The reference for FCM-LUB pair results: FCM-LUB is M_FCM^-1 + (R_exact - R_FCM), which for an
// isolated pair differs from R_exact only by the fit error of the FCM resistance functions (eq. 45).
#ifndef FCM_TEST_EXACT_PAIR_H
#define FCM_TEST_EXACT_PAIR_H

#include "contact_law.h"
#include "pair_tensors.h"
#include "resistance_exact.h"
#include "traceless_basis.h"

#include <Eigen/Dense>

#include <cmath>
#include <vector>

namespace fcmtest {

class ExactPair {
 public:
  // radii a1, a2, viscosity mu, velocity gradient grad (u_inf,i = grad[3 i + j] x_j, traceless), contact
  // law (may be null)
  ExactPair(double a1, double a2, double mu, const double grad[9], const fcm::ContactLaw *contact) :
      a1_(a1), a2_(a2), mu_(mu), exact_(a2 / a1), contact_(contact)
  {
    for (int q = 0; q < 9; q++) grad_[q] = grad[q];
  }

  // Velocities v (6) and angular velocities w (6, may be null) of the spheres at centres x (6) under
  // external forces f (6, may be null) and the contact force. Torque-free.
  void velocities(const double *x, const double *f, double *v, double *w) const
  {
    const double r[3] = {x[3] - x[0], x[4] - x[1], x[5] - x[2]};
    const double dist = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
    const double xi = 2.0 * (dist - a1_ - a2_) / (a1_ + a2_);
    const fcm::PairMatrix R = fcm::assemble_resistance(exact_.evaluate(xi), a1_, a2_, r, mu_);
    // (F, T, S) = R (V - V_inf, Omega - Omega_inf, -E_inf); F, T known (on the fluid: the external
    // forces), so R_gg gamma = F + R_ge E_inf
    double e_sym[9], e5[5];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) e_sym[3 * a + b] = 0.5 * (grad_[3 * a + b] + grad_[3 * b + a]);
    fcm::tensor_to_basis(e_sym, e5);
    Eigen::Matrix<double, 12, 1> rhs = Eigen::Matrix<double, 12, 1>::Zero();
    Eigen::Matrix<double, 12, 12> rgg;
    const int motion[12] = {0, 1, 2, 3, 4, 5, 11, 12, 13, 14, 15, 16};
    double push = 0.0;
    if (contact_) push = contact_->evaluate(xi, 0.5 * (a1_ + a2_)).force;
    for (int i = 0; i < 12; i++) {
      const int s = i / 6, c = i % 6;
      if (c < 3) {
        if (f) rhs(i) += f[3 * s + c];
        rhs(i) += (s == 0 ? -1.0 : 1.0) * push * r[c] / dist;    // repulsive
      }
      for (int j = 0; j < 12; j++) rgg(i, j) = R(motion[i], motion[j]);
      for (int b = 0; b < 2; b++)
        for (int k = 0; k < 5; k++) rhs(i) += R(motion[i], 11 * b + 6 + k) * e5[k];
    }
    const Eigen::Matrix<double, 12, 1> gamma = rgg.ldlt().solve(rhs);
    const double w_inf[3] = {0.5 * (grad_[7] - grad_[5]), 0.5 * (grad_[2] - grad_[6]),
                             0.5 * (grad_[3] - grad_[1])};
    for (int s = 0; s < 2; s++)
      for (int d = 0; d < 3; d++) {
        v[3 * s + d] = gamma(6 * s + d);
        for (int k = 0; k < 3; k++) v[3 * s + d] += grad_[3 * d + k] * x[3 * s + k];
        if (w) w[3 * s + d] = gamma(6 * s + 3 + d) + w_inf[d];
      }
  }

  // Adams-Bashforth 4 (started by orders 1-3) from x (6, in place) with step dt until stop(x) or
  // max_steps; returns the smallest reduced gap met.
  template <class Stop>
  double integrate(std::vector<double> &x, double dt, long max_steps, Stop &&stop) const
  {
    static const double ab[4][4] = {{1.0, 0, 0, 0},
                                    {3.0 / 2, -1.0 / 2, 0, 0},
                                    {23.0 / 12, -16.0 / 12, 5.0 / 12, 0},
                                    {55.0 / 24, -59.0 / 24, 37.0 / 24, -9.0 / 24}};
    std::vector<std::vector<double>> history;    // newest first
    double eps_min = HUGE_VAL;
    for (long step = 0; step < max_steps && !stop(x); step++) {
      std::vector<double> v(6);
      velocities(x.data(), nullptr, v.data(), nullptr);
      history.insert(history.begin(), v);
      if (history.size() > 4) history.pop_back();
      const double *c = ab[history.size() - 1];
      for (int q = 0; q < 6; q++)
        for (size_t k = 0; k < history.size(); k++) x[q] += dt * c[k] * history[k][q];
      const double d[3] = {x[3] - x[0], x[4] - x[1], x[5] - x[2]};
      eps_min = std::min(eps_min, 2.0 * (std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - a1_ - a2_) /
                                      (a1_ + a2_));
    }
    return eps_min;
  }

 private:
  double a1_, a2_, mu_;
  double grad_[9];
  fcm::ExactResistance exact_;
  const fcm::ContactLaw *contact_;
};

}    // namespace fcmtest

#endif
