/* The imposed linear flow u_inf(x) = u_0 + G (x - x_0) of section 5.3 (simple shear in a sheared
   periodic box), and what the solve needs of it: the rate of strain E_inf = (G + G^T)/2 (in the
   traceless basis) and the rotation rate Omega_inf = (1/2) curl u_inf.

   Two sources: a constant gradient about the origin (fix fcm's flow keyword), or a deforming box,
   G = Hdot H^-1 about the box corner lo moving at dlo/dt (LAMMPS's fix deform, with the streaming
   velocity convention of compute temp/deform). Stokes flow is incompressible: validate() refuses a
   gradient with a trace. */

#ifndef FCM_IMPOSED_FLOW_H
#define FCM_IMPOSED_FLOW_H

#include <array>

namespace fcm {

class ImposedFlow {
 public:
  ImposedFlow() = default;    // fluid at rest

  // u_inf = g x, g row-major (u_i = g[3 i + j] x_j).
  static ImposedFlow constant_gradient(const double g[9]);
  // The flow of a deforming box: h = (lx, ly, lz, yz, xz, xy) and its rate h_rate in LAMMPS's Voigt
  // order, h_inv the inverse of h in the same order, lo the box corner and lo_rate its velocity.
  static ImposedFlow box_rate(const double h_rate[6], const double h_inv[6], const double lo[3],
                              const double lo_rate[3]);

  // Throws std::invalid_argument unless the gradient is finite and traceless to round-off.
  void validate() const;

  const std::array<double, 9> &gradient() const { return g_; }
  void velocity(const double x[3], double u[3]) const;    // u_inf(x)
  void strain_rate(double e[5]) const;                    // E_inf in the traceless basis
  void rotation_rate(double w[3]) const;                  // Omega_inf

 private:
  std::array<double, 9> g_{};
  std::array<double, 3> origin_{}, origin_velocity_{};
};

}    // namespace fcm

#endif
