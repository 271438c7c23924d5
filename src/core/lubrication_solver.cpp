#include "lubrication_solver.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace fcm {

namespace {

  // generalized vectors, 6 per particle (force/velocity, torque/angular velocity) or 5 (S, E)
  using Vec = std::vector<double>;

  double dot(const Vec &a, const Vec &b)
  {
    double s = 0.0;
    for (size_t i = 0; i < a.size(); i++) s += a[i] * b[i];
    return s;
  }

  // y = R x, R the velocity-force blocks of the pair corrections (rows/columns 0-5 and 11-16)
  void apply_resistance(const LubricationPairs &pairs, const Vec &x, Vec &y)
  {
    std::fill(y.begin(), y.end(), 0.0);
    constexpr int motion[12] = {0, 1, 2, 3, 4, 5, 11, 12, 13, 14, 15, 16};
    for (size_t p = 0; p < pairs.size(); p++) {
      const int particle[2] = {pairs.first[p], pairs.second[p]};
      double in[12];
      for (int q = 0; q < 12; q++) in[q] = x[6 * particle[q / 6] + q % 6];
      const PairMatrix &m = pairs.correction[p];
      for (int r = 0; r < 12; r++) {
        double sum = 0.0;
        for (int q = 0; q < 12; q++) sum += m(motion[r], motion[q]) * in[q];
        y[6 * particle[r / 6] + r % 6] += sum;
      }
    }
  }

  // split a 6n vector into force and torque arrays for the mobility
  void split(const Vec &g, Vec &lin, Vec &ang)
  {
    const size_t n = g.size() / 6;
    for (size_t i = 0; i < n; i++)
      for (int c = 0; c < 3; c++) lin[3 * i + c] = g[6 * i + c], ang[3 * i + c] = g[6 * i + 3 + c];
  }

  void join(const Vec &lin, const Vec &ang, Vec &g)
  {
    const size_t n = g.size() / 6;
    for (size_t i = 0; i < n; i++)
      for (int c = 0; c < 3; c++) g[6 * i + c] = lin[3 * i + c], g[6 * i + 3 + c] = ang[3 * i + c];
  }

}    // namespace

SolveReport solve_lubricated(FcmMobility &mobility, const MobilityProblem &pb,
                             const LubricationPairs &pairs, const LubricatedSolution &sol,
                             bool constrain)
{
  const int n = mobility.particles();
  if (pairs.size() == 0) {
    const SolveReport rep = solve_mobility(
        mobility, pb, {sol.fcm_dipole, sol.velocity, sol.angular_velocity}, constrain);
    std::copy(sol.fcm_dipole, sol.fcm_dipole + 5 * n, sol.stresslet);
    return rep;
  }
  const double mu = mobility.options().viscosity;
  SolveReport rep;
  rep.strain_scale = strain_rate_scale(pb, n, mu);
  if (rep.strain_scale == 0.0) {
    std::fill(sol.stresslet, sol.stresslet + 5 * n, 0.0);
    std::fill(sol.fcm_dipole, sol.fcm_dipole + 5 * n, 0.0);
    std::fill(sol.velocity, sol.velocity + 3 * n, 0.0);
    std::fill(sol.angular_velocity, sol.angular_velocity + 3 * n, 0.0);
    return rep;
  }

  // particles with neighbours carry the F_lub unknowns
  std::vector<char> paired(n, 0);
  for (size_t p = 0; p < pairs.size(); p++) paired[pairs.first[p]] = paired[pairs.second[p]] = 1;
  auto restrict_to_pairs = [&](Vec &g) {
    for (int i = 0; i < n; i++)
      if (!paired[i]) std::fill(g.begin() + 6 * i, g.begin() + 6 * i + 6, 0.0);
  };

  // F_tot = F - L_ge e with e = -E_inf (eq. 41)
  Vec f_tot(6 * size_t(n), 0.0);
  for (int i = 0; i < n; i++)
    for (int c = 0; c < 3; c++) {
      if (pb.force) f_tot[6 * i + c] = pb.force[3 * i + c];
      if (pb.torque) f_tot[6 * i + 3 + c] = pb.torque[3 * i + c];
    }
  // and pairs held at the gap floor see the imposed flow at the held separation: gamma' = gamma - shift
  // in their corrections, so F_tot gains L_gg shift here and S loses L_eg shift in eq. 68 below
  auto held = [&](size_t p) {
    return p < pairs.flow_shift.size() &&
        std::any_of(pairs.flow_shift[p].begin(), pairs.flow_shift[p].end(), [](double v) {
             return v != 0.0;
           });
  };
  for (size_t p = 0; p < pairs.size(); p++) {
    const int particle[2] = {pairs.first[p], pairs.second[p]};
    const PairMatrix &m = pairs.correction[p];
    const bool shifted = held(p);
    for (int a = 0; a < 2; a++)
      for (int r = 0; r < 6; r++)
        for (int b = 0; b < 2; b++) {
          for (int c = 0; c < 5; c++)
            f_tot[6 * particle[a] + r] += m(11 * a + r, 11 * b + 6 + c) * pb.imposed_strain[c];
          if (shifted)
            for (int c = 0; c < 3; c++)
              f_tot[6 * particle[a] + r] +=
                  m(11 * a + r, 11 * b + c) * pairs.flow_shift[p][3 * b + c];
        }
  }

  // warm start: psi_0 = previous gamma on the paired particles, F_0 = R psi_0, S_0 = previous S_tot
  Vec psi0(6 * size_t(n)), f0(6 * size_t(n));
  for (int i = 0; i < n; i++)
    for (int c = 0; c < 3; c++)
      psi0[6 * i + c] = sol.velocity[3 * i + c],
                   psi0[6 * i + 3 + c] = sol.angular_velocity[3 * i + c];
  restrict_to_pairs(psi0);
  apply_resistance(pairs, psi0, f0);
  if (!constrain) std::fill(sol.fcm_dipole, sol.fcm_dipole + 5 * n, 0.0);

  Vec lin(3 * size_t(n)), ang(3 * size_t(n)), out_v(3 * size_t(n)), out_w(3 * size_t(n));
  Vec moved(6 * size_t(n)), strain(5 * size_t(n)), dipole(5 * size_t(n));
  // one apply of the FCM mobility with generalized force g and dipoles s -> gamma' (6n) and E' (5n)
  auto mobility_apply = [&](const Vec &g, const double *s, Vec &gamma, Vec &e) {
    split(g, lin, ang);
    mobility.apply({lin.data(), ang.data(), s},
                   {out_v.data(), out_w.data(), constrain ? e.data() : nullptr});
    join(out_v, out_w, gamma);
    rep.applies++;
  };

  // eq. 48: r_f = M_Fg (F_tot - F_0) + M_Sg S_0 - psi_0,  r_s = M_FE (F_tot - F_0) + M_SE S_0 + E_inf
  Vec g(6 * size_t(n)), gamma_fcm(6 * size_t(n)), rf(6 * size_t(n)), rs(5 * size_t(n), 0.0);
  for (size_t q = 0; q < g.size(); q++) g[q] = f_tot[q] - f0[q];
  mobility_apply(g, constrain ? sol.fcm_dipole : nullptr, gamma_fcm, rs);
  for (size_t q = 0; q < rf.size(); q++) rf[q] = gamma_fcm[q] - psi0[q];
  restrict_to_pairs(rf);
  if (constrain)
    for (int i = 0; i < n; i++)
      for (int c = 0; c < 5; c++) rs[5 * i + c] += pb.imposed_strain[c];

  // residual norm of eq. 77 with the scalings of the header
  auto residual = [&]() {
    double sum = 0.0;
    for (int i = 0; i < n; i++) {
      const double a = pb.radius[i];
      for (int c = 0; c < 3; c++)
        sum += std::pow(rf[6 * i + c] / a, 2) + std::pow(rf[6 * i + 3 + c], 2);
      for (int c = 0; c < 5; c++) sum += rs[5 * i + c] * rs[5 * i + c];
    }
    return std::sqrt(sum / n) / rep.strain_scale;
  };
  Vec kappa(n);
  for (int i = 0; i < n; i++) kappa[i] = 20.0 / 3.0 * M_PI * mu * std::pow(pb.radius[i], 3);
  Vec zf(6 * size_t(n)), zs(5 * size_t(n));
  auto precondition = [&]() {    // eq. 49, 54: psi = P^-1 r = (R r_f, kappa r_s)
    apply_resistance(pairs, rf, zf);
    for (int i = 0; i < n; i++)
      for (int c = 0; c < 5; c++) zs[5 * i + c] = kappa[i] * rs[5 * i + c];
  };

  // unknowns: F_lub = F_0 + sum alpha phi_f, S_tot = S_0 + sum alpha phi_s; velocities as they accrue
  Vec f_lub = f0, gamma_all = gamma_fcm, gamma_paired = psi0;
  rep.residual = residual();
  rep.converged = rep.residual <= mobility.options().tolerance;
  precondition();
  Vec pf = zf, ps = zs, q = rf;    // q = R^-1 phi_f (eq. 58)
  double rz = dot(rf, zf) + dot(rs, zs);
  Vec apf(6 * size_t(n)), aps(5 * size_t(n)), neg_ps(5 * size_t(n)), gamma_it(6 * size_t(n));

  for (int it = 1; !rep.converged && it <= mobility.options().max_iterations; it++) {
    // A phi = (R^-1 phi_f + M_Fg phi_f - M_Sg phi_s,  M_FE phi_f - M_SE phi_s): one apply with (phi_f, -phi_s)
    for (size_t k = 0; k < ps.size(); k++) neg_ps[k] = -ps[k];
    mobility_apply(pf, constrain ? neg_ps.data() : nullptr, gamma_it, aps);
    for (size_t k = 0; k < apf.size(); k++) apf[k] = q[k] + gamma_it[k];
    restrict_to_pairs(apf);
    if (!constrain) std::fill(aps.begin(), aps.end(), 0.0);
    const double alpha = rz / (dot(pf, apf) + dot(ps, aps));    // eq. 51
    for (size_t k = 0; k < f_lub.size(); k++) {                 // eq. 52, 53
      f_lub[k] += alpha * pf[k];
      rf[k] -= alpha * apf[k];
      gamma_all[k] -= alpha * gamma_it[k];    // eq. 61, accumulated
      gamma_paired[k] += alpha * q[k];        // eq. 60: R^-1 F_lub
    }
    for (size_t k = 0; k < rs.size(); k++) {
      sol.fcm_dipole[k] += alpha * ps[k];
      rs[k] -= alpha * aps[k];
    }
    rep.iterations = it;
    rep.residual = residual();
    rep.converged = rep.residual <= mobility.options().tolerance;
    if (rep.converged) break;
    precondition();    // eq. 54
    const double rz_next = dot(rf, zf) + dot(rs, zs);
    const double beta = rz_next / rz;    // eq. 55
    rz = rz_next;
    for (size_t k = 0; k < pf.size(); k++) {
      pf[k] = zf[k] + beta * pf[k];    // eq. 56
      q[k] = rf[k] + beta * q[k];      // eq. 59
    }
    for (size_t k = 0; k < ps.size(); k++) ps[k] = zs[k] + beta * ps[k];
  }

  // velocities: eq. 60 with neighbours, eq. 61 without
  for (int i = 0; i < n; i++) {
    const Vec &src = paired[i] ? gamma_paired : gamma_all;
    for (int c = 0; c < 3; c++) {
      sol.velocity[3 * i + c] = src[6 * i + c];
      sol.angular_velocity[3 * i + c] = src[6 * i + 3 + c];
    }
  }

  // eq. 68: S = S_tot + L_eg gamma + L_ee e, e = -E_inf
  std::copy(sol.fcm_dipole, sol.fcm_dipole + 5 * n, sol.stresslet);
  for (size_t p = 0; p < pairs.size(); p++) {
    const int particle[2] = {pairs.first[p], pairs.second[p]};
    const PairMatrix &m = pairs.correction[p];
    for (int a = 0; a < 2; a++)
      for (int r = 0; r < 5; r++) {
        double sum = 0.0;
        for (int b = 0; b < 2; b++) {
          const int pb_ = particle[b];
          for (int c = 0; c < 3; c++)
            sum += m(11 * a + 6 + r, 11 * b + c) * sol.velocity[3 * pb_ + c] +
                m(11 * a + 6 + r, 11 * b + 3 + c) * sol.angular_velocity[3 * pb_ + c];
          for (int c = 0; c < 5; c++)
            sum -= m(11 * a + 6 + r, 11 * b + 6 + c) * pb.imposed_strain[c];
          if (held(p))
            for (int c = 0; c < 3; c++)
              sum -= m(11 * a + 6 + r, 11 * b + c) * pairs.flow_shift[p][3 * b + c];
        }
        sol.stresslet[5 * particle[a] + r] += sum;
      }
  }
  return rep;
}

}    // namespace fcm
