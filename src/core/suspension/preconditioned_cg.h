/* The preconditioned conjugate gradients that both FCM solves use: the stresslet solve of eq. 33 and
   the lubrication-coupled solve of eq. 48-57 (Yeo & Maxey 2010). The algorithm is written here once;
   each solve states its operator, preconditioner and residual norm as a CgSystem, and keeps whatever it
   accumulates beside the unknowns (velocities by linearity, eq. 60-61) through two hooks.

   Every rank holds the same vectors (the particle data are replicated, mobility.h), so the dot
   products need no reduction; agreed() makes every rank take rank 0's convergence decision. */

#ifndef FCM_PRECONDITIONED_CG_H
#define FCM_PRECONDITIONED_CG_H

#include <vector>

namespace fcm {

// The solve's own knobs, apart from the operator's (FcmOptions).
struct CgOptions {
  double tolerance = 1.0e-4;    // on CgSystem::residual_norm (the scene's relative residual)
  int max_iterations = 500;     // dense lubricated cold starts need 100-250
  // Throws std::invalid_argument naming the offending option.
  void validate() const;
};

struct CgReport {
  int iterations = 0;
  double residual = 0.0;
  bool converged = false;
};

// The symmetric positive definite system A x = b of one solve.
class CgSystem {
 public:
  using Vec = std::vector<double>;
  virtual ~CgSystem() = default;
  virtual void apply(const Vec &p, Vec &ap) = 0;           // ap = A p
  virtual void precondition(const Vec &r, Vec &z) = 0;     // z = P^-1 r
  virtual double residual_norm(const Vec &r) const = 0;    // compared with the tolerance
  virtual double dot(const Vec &a, const Vec &b) const;    // the inner product of A's space
  // The convergence decision that every rank takes (a system whose vectors are replicated over ranks
  // returns one rank's, so that round-off differences cannot split the ranks around a collective apply)
  virtual bool agreed(bool converged) const { return converged; }
  // true: the preconditioner is not symmetric (or changes), and beta takes the flexible form
  virtual bool flexible() const { return false; }
  // x += alpha p has just been made (p the direction last applied)
  virtual void stepped(double alpha) { (void) alpha; }
  // the direction has become p = z + beta p for the residual r (beta = 0: the first direction)
  virtual void redirected(const Vec &r, double beta)
  {
    (void) r;
    (void) beta;
  }
};

// From x and its residual r = b - A x (both in/out), iterate until residual_norm(r) <= tolerance or
// max_iterations applies of A.
CgReport conjugate_gradients(CgSystem &system, std::vector<double> &x, std::vector<double> &r,
                             const CgOptions &options);

}    // namespace fcm

#endif
