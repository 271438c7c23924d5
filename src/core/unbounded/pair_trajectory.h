/* Spheres in an unbounded linear flow with FCM-LUB, as the seed's section 4 computes them: the FCM
   mobility from the closed-form Gaussian pair kernels (fcm_pair_mobility.h, the paper's "FCM Oseen
   tensors"; the FCM mobility of N spheres is exactly the sum of its pair blocks), the pairwise
   lubrication corrections R^L (lubrication_model.h) and a contact force, solved densely
   ((M^-1 + L)(gamma, -E_inf) = (F, S), 11 N unknowns) and integrated by Adams-Bashforth. For the
   few-body results (chains, Table 4, Figs. 7-8) that a periodic box would need very large cells for. */

#ifndef FCM_PAIR_TRAJECTORY_H
#define FCM_PAIR_TRAJECTORY_H

#include "adams_bashforth.h"
#include "contact_law.h"
#include "lubrication_model.h"

#include <vector>

namespace fcm {

class SpheresInFlow {
 public:
  // Radii (n of them), viscosity mu, velocity gradient g (row-major, u_inf = g x, traceless), lubrication
  // model (null: FCM-MD) and contact law between every pair (null: none).
  SpheresInFlow(std::vector<double> radii, double mu, const double g[9],
                const LubricationModel *lubrication, const ContactLaw *contact);

  // Velocities and angular velocities (imposed flow included) at centres x (3n) under external forces
  // (3n, may be null) besides the contact forces; omega may be null.
  void velocities(const double *x, const double *force, double *v, double *omega) const;

  // Integrate x (3n, in place) with Adams-Bashforth of order 1, 2 or 4 (lower orders start it) for at
  // most max_steps or until stop(x) is true; calls record(step, x) every `every` steps and at the end.
  template <class Stop, class Record>
  void integrate(std::vector<double> &x, const double *force, double dt, int order, long max_steps,
                 int every, Stop &&stop, Record &&record) const;

  int size() const { return static_cast<int>(radii_.size()); }

 private:
  std::vector<double> radii_;
  double mu_;
  double g_[9];
  const LubricationModel *lubrication_;
  const ContactLaw *contact_;
};

template <class Stop, class Record>
void SpheresInFlow::integrate(std::vector<double> &x, const double *force, double dt, int order,
                              long max_steps, int every, Stop &&stop, Record &&record) const
{
  std::vector<std::vector<double>> history;    // newest first
  std::vector<double> v(x.size());
  for (long step = 0; step <= max_steps; step++) {
    velocities(x.data(), force, v.data(), nullptr);
    const bool done = stop(x) || step == max_steps;
    if (step % every == 0 || done) record(step, x);
    if (done) break;
    history.insert(history.begin(), v);
    if (static_cast<int>(history.size()) > order) history.pop_back();    // order 1, 2 or 4
    const double *w = kAdamsBashforth[history.size() - 1];               // start-up: lower orders
    for (size_t q = 0; q < x.size(); q++) {
      double dx = 0.0;
      for (size_t k = 0; k < history.size(); k++) dx += w[k] * history[k][q];
      x[q] += dt * dx;
    }
  }
}

}    // namespace fcm

#endif
