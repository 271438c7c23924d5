/* -*- c++ -*- ----------------------------------------------------------
   fix fcm: the force-coupling method's mobility solve (Yeo & Maxey 2010, section 2) as the integrator of
   a suspension of spheres in Stokes flow. The numerics are in src/core (fcm::SuspensionSolver);
   this adapter gathers the particles, states the box and the imposed flow, and moves the atoms.
------------------------------------------------------------------------- */

#ifndef LMP_FIX_FCM_H
#define LMP_FIX_FCM_H

#include "fix.h"
#include "lubrication_taper.h"

#include <memory>
#include <string>
#include <vector>

namespace fcm {
class SuspensionSolver;
struct SuspensionOptions;
class ImposedFlow;
class FcmResistanceLibrary;
struct NearPairs;
struct PeriodicBox;
struct BrownianStress;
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
  // the global vector (NVECTOR values); restart files hold its first NVECTOR_RESTART, those of format 2
  enum {
    NVECTOR = 19,
    NVECTOR_RESTART = 10,    // and the stiffness number (format 3)
    VECTOR_STRESSLET = 2,
    VECTOR_TOTAL = 10,
    VECTOR_STIFFNESS = 16,
    VECTOR_ORDER = 17,
    VECTOR_BROWNIAN = 18,
    RESTART_FORMAT = 3
  };
  // per-atom state columns: the stresslet output (xx yy zz xy xz yz), the last solve's S_tot in the
  // traceless basis, the velocity history (newest first: v, or in a deforming box the disturbance
  // velocity in fractional coordinates, H^-1 (v - u_inf)), the unknowns of the solve before the last
  // (S_tot, V - V_inf, Omega - Omega_inf; NaN when there was none), and the last solve's V - V_inf and
  // Omega - Omega_inf (NaN before an atom's first solve): with S_tot the two warm starts of
  // fcm::SuspensionSolver::solve. Restart files of 34 columns (before the last) are read with them NaN.
  enum {
    COL_STRESS = 0,
    COL_BASIS = 6,
    COL_HISTORY = 11,
    NHISTORY = 4,
    COL_PREVIOUS = 23,
    NWARM = 11,
    COL_MOTION = 34,
    NSTATE = 40,
    NSTATE_WITHOUT_MOTION = 34
  };

  std::unique_ptr<fcm::SuspensionOptions> options;
  std::unique_ptr<fcm::SuspensionSolver> solver;
  class FCMNearField *near_field;    // the pair style that supplies lubrication pairs, or null
  std::shared_ptr<fcm::FcmResistanceLibrary>
      lubrication_functions;    // the FCM functions the solver's model was built from
  double lubrication_gap_floor;
  fcm::LubricationTaper lubrication_taper;
  double mu_user;                // viscosity as given (pressure x time units)
  int order;                     // Integrator
  int guard_flag;                // lower the Adams-Bashforth order on steps too stiff for it
  int guard_order;               // the highest order the contact stiffness of the last solve allows
  bool warned_stiffness;         // the stiffness warning is given once per run
  bool warned_preconditioner;    // the pairwise preconditioner's fallback warning, once per run
  bool warned_clipped_noise;     // the lubrication noise's indefinite pairs, once per run
  int converge_error;            // 1: a PCG that does not converge is an error, 0: a warning
  double temperature;            // temp keyword: Brownian motion at kT = boltz T (0: none)
  int seed;                      // seed keyword: the thermal noise's key with the step number
  int brownian_stress_flag;    // add the Brownian stress kT div (stresslets per force) to the stress
  int brownian_combined;       // brownian_solve combined: the Brownian motion in the forces' solve
  int flow_flag;               // user gave a constant velocity gradient
  double flow[9];              // g_ij row-major, u_inf_i = g_ij x_j
  double **state;              // NSTATE columns per atom
  int nhistory;                // valid entries of the velocity history
  double history_dt;           // time step the history was built with
  bool restored;               // state came from a restart file: the first setup keeps it
  bool setup_logged;
  double vector[NVECTOR];
  std::string id_virial;    // the internal compute pressure NULL virial (the fix's ID + "_virial")
  class Compute *virial;    // ... which fix fcm asks LAMMPS to tally on every step
  bool warned_skin;         // the neighbor-skin warning is given once

  // where the time of a run went (reset at set-up, printed by post_run)
  // (the set-up solve apart: it starts cold and builds the tables, as LAMMPS's loop time leaves set-up out)
  struct RunTiming {
    int solves = 0;
    long applies = 0, iterations = 0;
    double seconds = 0.0;         // the whole solve(): gathers, lubrication blocks, PCG, write-back
    double pair_seconds = 0.0;    // near pairs: their gather and the R^L blocks
    double setup_seconds = 0.0;
    long setup_iterations = 0;
    long brownian_iterations = 0, brownian_applies = 0;    // temp > 0: the Brownian solves'
  } timing;

  // the group's atoms gathered in tag order, identical on every rank; warm starts NWARM per atom
  std::vector<tagint> gtag;
  std::vector<double> gx, gradius, gforce, gtorque, gwarm_last, gwarm_before;
  std::vector<int> local_index;    // gathered position of each local group atom (-1 otherwise)
  std::vector<double> lamda;    // fractional coordinates (final_integrate to end_of_step; scratch)
  class Fix *deform_fix;        // fix deform, when the box deforms
  bool advance_deferred;        // this step's box advance waits for fix deform's flip
  double h_before_flip[6];      // the box (Domain::h) before that flip

  // a step's solve; at set-up also the log lines, or those alone (DESCRIBE: after a restart)
  enum Mode { STEP, SETUP, DESCRIBE };
  void solve(Mode);
  void gather(const fcm::ImposedFlow &);
  fcm::NearPairs gather_pairs(const fcm::PeriodicBox &);
  fcm::ImposedFlow imposed_flow() const;
  void total_stress();
  void check_skin();
  void check_floor_noise_step();
  double smallest_radius() const;
  void guard_time_step(const fcm::NearPairs &, const fcm::ImposedFlow &, const double *velocity);
  static constexpr double GUARD_SAFETY = 0.5;
  void log_setup() const;
  void log_timing() const;
  void push_history(bool overwrite_newest);
  void brownian_step();
  void warn_clipped_noise();
  void add_brownian_stress(const fcm::BrownianStress &stress);
  fcm::PeriodicBox periodic_box() const;
  void advance_box();
};

}    // namespace LAMMPS_NS

#endif
