/* -*- c++ -*- ----------------------------------------------------------
   fix fcm: the force-coupling method's mobility solve (Yeo & Maxey 2010, section 2) as the integrator of
   a suspension of spheres in Stokes flow. The numerics are in src/core (fcm::FcmMobility,
   fcm::solve_mobility); this adapter gathers the particles, states the imposed flow, and moves atoms.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_FCM_H
#define LMP_FIX_FCM_H

#include "fix.h"

#include <memory>
#include <vector>

namespace fcm {
class FcmMobility;
struct FcmOptions;
struct SolvePlan;
struct LubricationPairs;
}    // namespace fcm

namespace LAMMPS_NS {

class FixFCM : public Fix {
 public:
  FixFCM(class LAMMPS *, int, char **);
  ~FixFCM() override;
  int setmask() override;
  void init() override;
  void setup(int) override;
  void initial_integrate(int) override;
  void pre_exchange() override;
  void final_integrate() override;
  void end_of_step() override;
  void post_run() override;
  void reset_dt() override;
  void set_arrays(int) override;
  double compute_vector(int) override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  double memory_usage() override;

 protected:
  enum Integrator { EULER = 1, AB2 = 2, AB4 = 4 };
  enum { NVECTOR = 10, RESTART_FORMAT = 2 };
  // per-atom state columns: the stresslet output (xx yy zz xy xz yz), its traceless-basis coefficients
  // (the PCG's warm start), the velocity history (newest first: v, or in a deforming box the disturbance
  // velocity in fractional coordinates, H^-1 (v - u_inf)), and the warm
  // start of the solve before (S_tot basis, V - V_inf, Omega - Omega_inf; NaN when there was none)
  enum {
    COL_STRESS = 0,
    COL_BASIS = 6,
    COL_HISTORY = 11,
    NHISTORY = 4,
    COL_PREVIOUS = 23,
    NWARM = 11,
    NSTATE = 34
  };

  std::unique_ptr<fcm::FcmOptions> options;
  std::unique_ptr<fcm::FcmMobility> mobility;
  // this step's near pairs and their R^L blocks (about 4 kB a pair), kept from step to step so that
  // the blocks' memory is reused rather than allocated and faulted in again
  std::unique_ptr<fcm::LubricationPairs> pairs;
  double mu_user;          // viscosity as given (pressure x time units)
  int order;               // Integrator
  int stresslet_flag;      // user's stresslet yes|no
  int extrapolate_flag;    // warmstart extrapolate (1) or last (0)
  int converge_error;      // 1: a PCG that does not converge is an error, 0: a warning
  int flow_flag;           // user gave a constant velocity gradient
  double flow[3][3];       // g_ij, u_inf_i = g_ij x_j
  double **state;          // NSTATE columns per atom
  int nhistory;            // valid entries of the velocity history
  double history_dt;       // time step the history was built with
  bool restored;           // state came from a restart file: the first setup keeps it
  bool setup_logged;
  double vector[NVECTOR];

  // where the time of a run went (reset at set-up, printed by post_run)
  // (the set-up solve apart: it starts cold and builds the tables, as LAMMPS's loop time leaves set-up out)
  struct RunTiming {
    int solves = 0;
    long applies = 0, iterations = 0;
    double seconds = 0.0;         // the whole solve(): gathers, lubrication blocks, PCG, write-back
    double pair_seconds = 0.0;    // near pairs: their gather and the R^L blocks
    double setup_seconds = 0.0;
    long setup_iterations = 0;
  } timing;

  // gathered particles in tag order, identical on every rank (gvel, gomega: V - V_inf, Omega - Omega_inf)
  std::vector<tagint> gtag;
  std::vector<double> gx, gradius, gforce, gtorque, gbasis, gvel, gomega, gstress;
  // warm starts (NWARM per particle, in the order of COL_PREVIOUS): the solve before's, and this
  // solve's as gathered (before extrapolate_warm_start), which becomes the next solve's previous one
  std::vector<double> gwarm_previous, gwarm_gathered;
  std::vector<int> local_index;    // gathered position of each local group atom (-1 otherwise)
  std::vector<double> lamda;       // fractional coordinates (final_integrate to end_of_step; scratch)
  class Fix *deform_fix;           // fix deform, when the box deforms
  bool advance_deferred;           // this step's box advance waits for fix deform's flip
  double h_before_flip[6];         // the box (Domain::h) before that flip

  void solve(bool describe_only = false);    // describe_only: plan and log the solve, do not run it
  void gather();
  void gather_pairs(std::vector<int> &first, std::vector<int> &second, std::vector<double> &sep);
  void lubrication_blocks(const std::vector<double> &sep, fcm::LubricationPairs &pairs) const;
  void extrapolate_warm_start();
  class PairFCMLub *lub_pair;    // the pair style that supplies the lubrication pairs, or null
  void imposed_gradient(double g[3][3]) const;
  void streaming_velocity(const double *x, double *u) const;
  void log_setup(const fcm::SolvePlan &) const;
  void log_timing() const;
  void push_history(bool overwrite_newest);
  void advance_box();
};

}    // namespace LAMMPS_NS

#endif
