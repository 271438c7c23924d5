/* ----------------------------------------------------------------------
   fix fcm: its keywords and checks, and each step's hand-off to the core's suspension solve
   (fcm::SuspensionSolver): gather the group's atoms and the pair style's near pairs, state the box and
   the imposed flow, write v, omega and the stresslets back. The time integration is in
   fix_fcm_integrate.cpp, the per-atom state and restart files in fix_fcm_state.cpp.

   One step in Verlet order: initial_integrate moves x with the stored velocities; pair styles and fixes
   compute forces; final_integrate - after every fix's post_force, so whatever order the fixes were
   defined in - solves the mobility problem for the new forces and stores the velocities; end_of_step
   (after fix deform) moves the particles with a deforming box.
------------------------------------------------------------------------- */

#include "fix_fcm.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "platform.h"
#include "update.h"

#include "fcm_near_field.h"
#include "fcm_resistance_library.h"

#include "adams_bashforth.h"
#include "brownian_measures.h"
#include "imposed_flow.h"
#include "neighbor_skin.h"
#include "suspension_solver.h"
#include "time_step_guard.h"
#include "traceless_basis.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <numeric>
#include <omp.h>
#include <stdexcept>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
// gathered per atom at these offsets: tag (ubuf), x, radius, force, torque, the last solve's unknowns
// (S_tot, V - V_inf, Omega - Omega_inf) and those of the solve before (COL_PREVIOUS)
enum { PACK_TAG = 0, PACK_X = 1, PACK_RADIUS = 4, PACK_FORCE = 5, PACK_TORQUE = 8, PACK_LAST = 11 };
constexpr int PACK_BEFORE = PACK_LAST + fcm::UNKNOWNS_PER_SPHERE;
constexpr int NPACK = PACK_BEFORE + fcm::UNKNOWNS_PER_SPHERE;
// a near pair: two tags (ubuf) and the separation
enum { PAIR_FIRST = 0, PAIR_SECOND = 1, PAIR_SEPARATION = 2, NPAIR_PACK = 5 };

// Threads per rank (DESIGN.md): LAMMPS's package omp where given (its fix package_omp sets
// comm->nthreads; it must come before fix fcm), else OMP_NUM_THREADS; with neither, one. The OpenMP
// runtime's own default, a thread per core on every rank, would oversubscribe the cores under mpirun
// (LAMMPS's OPENMP package defaults to one thread for the same reason).
int thread_count(LAMMPS *lmp)
{
  if (lmp->modify->get_fix_by_id("package_omp")) return lmp->comm->nthreads;
  if (std::getenv("OMP_NUM_THREADS")) return omp_get_max_threads();
  return 1;
}

// every rank's doubles, concatenated in rank order on every rank; offset: where this rank's begin
std::vector<double> gather_all(const std::vector<double> &send, MPI_Comm comm, int &offset)
{
  int nprocs, me;
  MPI_Comm_size(comm, &nprocs);
  MPI_Comm_rank(comm, &me);
  const int mine = static_cast<int>(send.size());
  std::vector<int> counts(nprocs), displs(nprocs);
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  std::exclusive_scan(counts.begin(), counts.end(), displs.begin(), 0);
  std::vector<double> recv(displs.back() + counts.back());
  MPI_Allgatherv(send.data(), mine, MPI_DOUBLE, recv.data(), counts.data(), displs.data(),
                 MPI_DOUBLE, comm);
  offset = displs[me];
  return recv;
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixFCM::FixFCM(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), options(new fcm::SuspensionOptions), near_field(nullptr),
    lubrication_gap_floor(0.0), mu_user(0.0), order(AB4), guard_flag(1), guard_order(AB4),
    warned_stiffness(false), warned_preconditioner(false), warned_clipped_noise(false),
    converge_error(0), temperature(0.0), seed(0), brownian_stress_flag(1), brownian_combined(0),
    flow_flag(0), state(nullptr), nhistory(0), history_dt(0.0), restored(false),
    setup_logged(false), virial(nullptr), warned_skin(false), deform_fix(nullptr),
    advance_deferred(false)
{
  time_integrate = 1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extvector = 0;
  peratom_flag = 1;
  size_peratom_cols = 6;
  peratom_freq = 1;
  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;
  for (double &g : flow) g = 0.0;
  for (double &v : vector) v = 0.0;

  bool have_mu = false, have_grid = false;
  int iarg = 3;
  auto need = [&](int n, const char *what) {
    if (iarg + n >= narg + 1) utils::missing_cmd_args(FLERR, std::string("fix fcm ") + what, error);
  };
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "mu") {
      need(1, "mu");
      mu_user = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      have_mu = true;
      iarg += 2;
    } else if (key == "grid") {
      need(3, "grid");
      for (int d = 0; d < 3; d++)
        options->mobility.grid[d] = utils::inumeric(FLERR, arg[iarg + 1 + d], false, lmp);
      have_grid = true;
      iarg += 4;
    } else if (key == "tol") {
      need(1, "tol");
      options->pcg.tolerance = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "maxiter") {
      need(1, "maxiter");
      options->pcg.max_iterations = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "truncation") {
      need(1, "truncation");
      options->mobility.truncation = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "integrator") {
      need(1, "integrator");
      const std::string v = arg[iarg + 1];
      if (v == "euler")
        order = EULER;
      else if (v == "ab2")
        order = AB2;
      else if (v == "ab4")
        order = AB4;
      else
        error->all(FLERR, "Fix fcm integrator {} unknown: use euler, ab2 or ab4", v);
      iarg += 2;
    } else if (key == "guard") {
      need(1, "guard");
      guard_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "split") {
      need(1, "split");
      options->mobility.envelope_split = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "warmstart") {
      need(1, "warmstart");
      const std::string v = arg[iarg + 1];
      if (v == "extrapolate")
        options->extrapolate_warm_start = true;
      else if (v == "last")
        options->extrapolate_warm_start = false;
      else
        error->all(FLERR, "Fix fcm warmstart {} unknown: use extrapolate or last", v);
      iarg += 2;
    } else if (key == "precondition") {
      need(1, "precondition");
      const std::string v = arg[iarg + 1];
      if (v == "pairwise")
        options->preconditioner = fcm::LubricatedPreconditioner::Pairwise;
      else if (v == "lubrication")
        options->preconditioner = fcm::LubricatedPreconditioner::Lubrication;
      else
        error->all(FLERR, "Fix fcm precondition {} unknown: use pairwise or lubrication (eq. 47)",
                   v);
      iarg += 2;
    } else if (key == "stresslet") {
      need(1, "stresslet");
      options->stresslets = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "brownian_stress") {
      need(1, "brownian_stress");
      brownian_stress_flag = utils::logical(FLERR, arg[iarg + 1], false, lmp);
      iarg += 2;
    } else if (key == "brownian_solve") {
      need(1, "brownian_solve");
      const std::string v = arg[iarg + 1];
      if (v != "separate" && v != "combined")
        error->all(FLERR, "Fix fcm brownian_solve {}: use separate or combined", v);
      brownian_combined = (v == "combined");
      iarg += 2;
    } else if (key == "temp") {
      need(1, "temp");
      temperature = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (!(temperature >= 0.0))
        error->all(FLERR, "Fix fcm temp {}: the temperature must be >= 0", arg[iarg + 1]);
      iarg += 2;
    } else if (key == "seed") {
      need(1, "seed");
      seed = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (seed <= 0)
        error->all(FLERR, "Fix fcm seed {}: the seed must be a positive integer", seed);
      iarg += 2;
    } else if (key == "converge") {
      need(1, "converge");
      const std::string v = arg[iarg + 1];
      if (v != "warn" && v != "error")
        error->all(FLERR, "Fix fcm converge {}: use warn or error", v);
      converge_error = (v == "error");
      iarg += 2;
    } else if (key == "fft") {
      need(1, "fft");
      const std::string v = arg[iarg + 1];
      if (v == "estimate")
        options->mobility.fft_effort = fcm::PlanEffort::Estimate;
      else if (v == "measure")
        options->mobility.fft_effort = fcm::PlanEffort::Measure;
      else if (v == "patient")
        options->mobility.fft_effort = fcm::PlanEffort::Patient;
      else
        error->all(FLERR, "Fix fcm fft {}: use estimate, measure or patient", v);
      iarg += 2;
    } else if (key == "flow") {
      need(9, "flow");
      for (int q = 0; q < 9; q++) flow[q] = utils::numeric(FLERR, arg[iarg + 1 + q], false, lmp);
      flow_flag = 1;
      iarg += 10;
    } else
      error->all(FLERR, "Unknown fix fcm keyword {}", key);
  }
  if (!have_mu) error->all(FLERR, "Fix fcm needs the viscosity: mu <value>");
  if (!have_grid) error->all(FLERR, "Fix fcm needs the grid: grid <nx> <ny> <nz>");
  if (temperature > 0.0 && seed == 0)
    error->all(FLERR, "Fix fcm temp {} needs the thermal noise's seed: seed <positive integer>",
               temperature);
  if (brownian_combined && temperature > 0.0 && order != EULER)
    error->all(FLERR,
               "Fix fcm brownian_solve combined needs integrator euler: its one solve does not "
               "part the deterministic velocities, which an Adams-Bashforth history would take "
               "alone (use brownian_solve separate for integrator ab2 or ab4)");
  if (brownian_combined && temperature > 0.0 && !brownian_stress_flag)
    error->all(FLERR,
               "Fix fcm brownian_solve combined solves the Brownian stress with the step, so "
               "brownian_stress no cannot leave it out: drop brownian_stress no, or use "
               "brownian_solve separate");

  // LAMMPS's viscosity is in pressure x time; the core works in force units: mu / nktv2p
  options->mobility.viscosity = mu_user / force->nktv2p;
  options->mobility.threads = thread_count(lmp);
  try {
    if (flow_flag) fcm::ImposedFlow::constant_gradient(flow).validate();
    solver = std::make_unique<fcm::SuspensionSolver>(world, *options);
  } catch (std::logic_error &e) {
    error->all(FLERR, "Fix fcm: {}", e.what());
  }

  // the virial of every force LAMMPS tallies (pair styles, bonds, fixes with fix_modify virial yes), for
  // the total particle stress (total_stress)
  id_virial = std::string(id) + "_virial";
  virial = modify->add_compute(id_virial + " all pressure NULL virial");

  FixFCM::grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) FixFCM::set_arrays(i);
}

FixFCM::~FixFCM()
{
  if (copymode) return;
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  if (modify->get_compute_by_id(id_virial)) modify->delete_compute(id_virial);
  memory->destroy(state);
}

int FixFCM::setmask()
{
  return INITIAL_INTEGRATE | PRE_EXCHANGE | FINAL_INTEGRATE | END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixFCM::init()
{
  warned_stiffness = false;
  warned_preconditioner = false;
  warned_clipped_noise = false;
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix fcm requires atom_style sphere (radius, omega, torque)");
  if (domain->dimension != 3) error->all(FLERR, "Fix fcm requires a 3d simulation");
  if (!domain->xperiodic || !domain->yperiodic || !domain->zperiodic)
    error->all(FLERR, "Fix fcm requires a periodic box in x, y and z (boundary p p p)");
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix fcm does not support run_style respa");
  if (domain->deform_flag) {
    if (!domain->deform_vremap)
      error->all(FLERR,
                 "Fix fcm needs fix deform with 'remap v': with remap x fix deform moves the "
                 "particles affinely, which is the imposed flow a second time");
    if (flow_flag)
      error->all(FLERR,
                 "Fix fcm: the flow keyword and fix deform both impose a flow; use one of them");
    // fix fcm's pre_exchange completes a box flip of fix deform's, and its end_of_step follows the box
    // that fix deform's end_of_step has just set: both must come after fix deform's
    deform_fix = nullptr;
    for (const auto &f : modify->get_fix_list()) {
      if (f == this) break;
      if (utils::strmatch(f->style, "^deform")) deform_fix = f;
    }
    if (!deform_fix)
      error->all(FLERR,
                 "Fix fcm must be defined after fix deform: move the fix fcm command below it");
  }

  const auto &fixes = modify->get_fix_list();
  bool after = false;
  for (size_t i = 0; i < fixes.size(); i++) {
    Fix *f = fixes[i];
    if (f == this) {
      after = true;
      continue;
    }
    if (f->time_integrate && (f->groupbit & groupbit))
      error->all(FLERR,
                 "Fix fcm is the integrator of its group; fix {} ({}) integrates the same atoms: "
                 "remove it",
                 f->id, f->style);
    // at run set-up fixes are set up in the order they were defined, so forces added by later fixes
    // would be missed by the set-up solve
    if (after && (modify->fmask[i] & POST_FORCE))
      error->all(FLERR,
                 "Fix fcm must be defined after fix {} ({}), which adds forces: move the fix "
                 "fcm command below it",
                 f->id, f->style);
  }
  if (nhistory > 0 && history_dt != update->dt) nhistory = std::min(nhistory, 1);
  virial = modify->get_compute_by_id(id_virial);
  if (!virial)
    error->all(FLERR, "Fix fcm {}: its compute {} was deleted; do not uncompute it", id, id_virial);

  // LAMMPS's own hydrodynamic pair styles would add the suspension's hydrodynamics a second time
  for (const char *style : {"lubricate", "brownian"})
    if (force->pair_match(style, 0))
      error->all(FLERR,
                 "Fix fcm solves the hydrodynamic interactions itself: pair style {}* would count "
                 "them twice; use pair_style fcm/lub for lubrication",
                 style);
  // drag and thermostat fixes add a second, lagged Stokes drag (and noise without FCM's mobility)
  for (const auto &f : modify->get_fix_list())
    if (utils::strmatch(f->style, "^viscous") || utils::strmatch(f->style, "^langevin"))
      error->all(FLERR,
                 "Fix fcm solves the drag on every sphere itself: fix {} ({}) would add a second "
                 "drag; remove it",
                 f->id, f->style);

  // one fluid: a second fix fcm would solve a second, separate Stokes problem
  for (const auto &f : modify->get_fix_by_style("^fcm$"))
    if (f != this)
      error->all(FLERR,
                 "Fix fcm {} and fix fcm {}: two fix fcm are two fluids that do not see each "
                 "other's spheres; use one fix fcm on the group of all suspended spheres",
                 f->id, id);
  // atoms outside the group are neither seen by the fluid nor moved by it
  bigint outside = 0, mine = 0;
  for (int i = 0; i < atom->nlocal; i++)
    if (!(atom->mask[i] & groupbit)) mine++;
  MPI_Allreduce(&mine, &outside, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (outside > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix fcm: {} atom(s) outside group {}: the fluid does not see them and fix fcm "
                   "does not move them; put every suspended sphere in the group unless that is "
                   "intended",
                   outside, group->names[igroup]);

  // the near field's settings, from the pair style that supplies it (its init_style came first)
  near_field = dynamic_cast<FCMNearField *>(force->pair_match("fcm/lub", 1));
  // (a model kept from the run before keeps the exact series of its size ratios)
  std::shared_ptr<fcm::FcmResistanceLibrary> functions =
      near_field ? near_field->lubrication_functions() : nullptr;
  if (!functions) {
    near_field = nullptr;
    solver->without_lubrication();
  }
  const double gap_floor = near_field ? near_field->lubrication_gap_floor() : 0.0;
  const fcm::LubricationTaper taper = near_field ? near_field->lubrication_taper()
                                                 : fcm::LubricationTaper();
  if (near_field &&
      (functions != lubrication_functions || gap_floor != lubrication_gap_floor ||
       taper != lubrication_taper)) {
    try {
      solver->with_lubrication(functions, gap_floor, taper);
    } catch (std::logic_error &e) {
      error->all(FLERR, "Fix fcm: {}", e.what());
    }
  }
  lubrication_functions = functions;
  lubrication_gap_floor = gap_floor;
  lubrication_taper = taper;
  if (near_field && temperature > 0.0 && lubrication_taper.sharp() && comm->me == 0)
    error->warning(FLERR,
                   "Fix fcm: Brownian motion with lubrication cut off sharply: the mobility jumps "
                   "at the cutoff, the thermal drift misses that jump and the equilibrium pair "
                   "distribution is biased by a few percent near the cutoff; taper the corrections "
                   "with pair_style fcm/lub ... lubtaper (e.g. 2.5 with cutoff 2.8)");
  if (near_field && temperature > 0.0 && lubrication_gap_floor > 0.0 && !near_field->contact_law())
    check_floor_noise_step();
}

void FixFCM::setup(int /*vflag*/)
{
  timing = RunTiming();
  if (restored) {    // v, omega, S and the history at this step came from the restart file
    restored = false;
    solve(DESCRIBE);    // the set-up lines, before the first thermo output
    total_stress();
    check_skin();
    return;
  }
  solve(SETUP);
  check_skin();
  push_history(true);
  // the set-up solve is reported apart: keep its totals, restart the step counters
  RunTiming steps;
  steps.setup_seconds = timing.seconds;
  steps.setup_iterations = timing.iterations;
  timing = steps;
  solver->reset_times();
}

/* ----------------------------------------------------------------------
   the imposed flow: the flow keyword's gradient, or fix deform's box rate (remap v), or none
------------------------------------------------------------------------- */

fcm::ImposedFlow FixFCM::imposed_flow() const
{
  if (flow_flag) return fcm::ImposedFlow::constant_gradient(flow);
  if (!domain->deform_vremap) return fcm::ImposedFlow();
  return fcm::ImposedFlow::box_rate(domain->h_rate, domain->h_inv, domain->boxlo, domain->h_ratelo);
}

/* ----------------------------------------------------------------------
   every rank gets every group atom (tag order): the core spreads all of them onto its own planes
------------------------------------------------------------------------- */

void FixFCM::gather(const fcm::ImposedFlow &flow)
{
  static_assert(NWARM == fcm::UNKNOWNS_PER_SPHERE,
                "the per-atom warm starts are the solver's unknowns");
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double omega_inf[3];
  flow.rotation_rate(omega_inf);
  std::vector<double> send;
  send.reserve(size_t(nlocal) * NPACK);
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    double p[NPACK];
    p[PACK_TAG] = ubuf(atom->tag[i]).d;
    std::copy(atom->x[i], atom->x[i] + 3, p + PACK_X);
    p[PACK_RADIUS] = atom->radius[i];
    std::copy(atom->f[i], atom->f[i] + 3, p + PACK_FORCE);
    std::copy(atom->torque[i], atom->torque[i] + 3, p + PACK_TORQUE);
    // the last solve's unknowns as stored, V - V_inf at that solve's positions. Not v - V_inf(x) at
    // the moved ones: in shear that shifts a pair's relative velocity by gammadot dt (v_y,i - v_y,j),
    // which the pair's resistance (of order 1/eps) turns into a residual of 2e-2 a step in the developed
    // phi 0.4 state (17 iterations at tol 1e-4 against 8); and a Brownian step's v holds its noise.
    // Before an atom's first solve (or from an older restart file): its v and omega.
    std::copy(state[i] + COL_BASIS, state[i] + COL_BASIS + 5, p + PACK_LAST);
    if (std::isnan(state[i][COL_MOTION])) {
      double u[3];
      flow.velocity(atom->x[i], u);
      for (int c = 0; c < 3; c++) {
        p[PACK_LAST + 5 + c] = atom->v[i][c] - u[c];
        p[PACK_LAST + 8 + c] = atom->omega[i][c] - omega_inf[c];
      }
    } else
      std::copy(state[i] + COL_MOTION, state[i] + COL_MOTION + 6, p + PACK_LAST + 5);
    std::copy(state[i] + COL_PREVIOUS, state[i] + COL_PREVIOUS + NWARM, p + PACK_BEFORE);
    send.insert(send.end(), p, p + NPACK);
  }
  int offset;
  const std::vector<double> recv = gather_all(send, world, offset);

  const int n = static_cast<int>(recv.size()) / NPACK;
  auto tag_of = [&](int k) {
    return static_cast<tagint>(ubuf(recv[size_t(k) * NPACK + PACK_TAG]).i);
  };
  std::vector<int> order_by_tag(n);
  std::iota(order_by_tag.begin(), order_by_tag.end(), 0);
  std::sort(order_by_tag.begin(), order_by_tag.end(), [&](int a, int b) {
    return tag_of(a) < tag_of(b);
  });
  gtag.resize(n), gx.resize(3 * n), gradius.resize(n), gforce.resize(3 * n), gtorque.resize(3 * n);
  gwarm_last.resize(size_t(NWARM) * n), gwarm_before.resize(size_t(NWARM) * n);
  std::vector<int> slot(n);
  for (int s = 0; s < n; s++) {
    const double *p = recv.data() + size_t(order_by_tag[s]) * NPACK;
    slot[order_by_tag[s]] = s;
    gtag[s] = tag_of(order_by_tag[s]);
    std::copy(p + PACK_X, p + PACK_X + 3, gx.data() + 3 * s);
    gradius[s] = p[PACK_RADIUS];
    std::copy(p + PACK_FORCE, p + PACK_FORCE + 3, gforce.data() + 3 * s);
    std::copy(p + PACK_TORQUE, p + PACK_TORQUE + 3, gtorque.data() + 3 * s);
    std::copy(p + PACK_LAST, p + PACK_LAST + NWARM, gwarm_last.data() + size_t(NWARM) * s);
    std::copy(p + PACK_BEFORE, p + PACK_BEFORE + NWARM, gwarm_before.data() + size_t(NWARM) * s);
  }
  local_index.assign(nlocal, -1);
  int j = offset / NPACK;
  for (int i = 0; i < nlocal; i++)
    if (mask[i] & groupbit) local_index[i] = slot[j++];
}

/* ----------------------------------------------------------------------
   the pair style's near pairs from every rank, in the solve's canonical form (fcm::NearPairs)
------------------------------------------------------------------------- */

fcm::NearPairs FixFCM::gather_pairs(const fcm::PeriodicBox &box)
{
  std::vector<FCMNearField::NearPair> mine;
  near_field->lubrication_pairs(mine);
  std::vector<double> send;
  send.reserve(mine.size() * NPAIR_PACK);
  for (const auto &p : mine) {
    send.push_back(ubuf(p.first).d);
    send.push_back(ubuf(p.second).d);
    send.insert(send.end(), p.separation, p.separation + 3);
  }
  int offset;
  const std::vector<double> recv = gather_all(send, world, offset);
  auto slot_of = [&](double packed) {
    const auto tag = static_cast<tagint>(ubuf(packed).i);
    const auto it = std::lower_bound(gtag.begin(), gtag.end(), tag);
    return (it != gtag.end() && *it == tag) ? int(it - gtag.begin()) : -1;
  };
  std::vector<fcm::FoundPair> found;
  found.reserve(recv.size() / NPAIR_PACK);
  for (size_t k = 0; k < recv.size(); k += NPAIR_PACK) {
    const int i = slot_of(recv[k + PAIR_FIRST]), j = slot_of(recv[k + PAIR_SECOND]);
    if (i < 0 || j < 0) continue;    // a pair with an atom outside the fix group
    found.push_back({i,
                     j,
                     {recv[k + PAIR_SEPARATION], recv[k + PAIR_SEPARATION + 1],
                      recv[k + PAIR_SEPARATION + 2]}});
  }
  return fcm::canonical_near_pairs(box, gx.data(), found);
}

/* ----------------------------------------------------------------------
   one solve for the current configuration and forces: gather, hand to the core, write back
------------------------------------------------------------------------- */

void FixFCM::solve(Mode mode)
{
  const double start = platform::walltime();
  const fcm::ImposedFlow flow = imposed_flow();
  gather(flow);
  const int n = static_cast<int>(gradius.size());

  const fcm::PeriodicBox box = periodic_box();
  const fcm::Suspension spheres{n, gx.data(), gradius.data(), gforce.data(), gtorque.data()};
  fcm::NearPairs pairs;
  const double pair_start = platform::walltime();
  if (near_field) pairs = gather_pairs(box);
  timing.pair_seconds += platform::walltime() - pair_start;

  // the checks and the plan use the same gathered data on every rank: their errors are collective
  try {
    solver->prepare(box, spheres, flow, pairs);
  } catch (fcm::InvalidSphere &e) {
    error->all(FLERR, "Fix fcm: atom {} {} (step {})", gtag[e.sphere], e.problem,
               update->ntimestep);
  } catch (std::logic_error &e) {
    error->all(FLERR, "Fix fcm: {}", e.what());
  }
  if (lubrication_functions)
    log_new_size_ratios(
        lmp, "Fix fcm", *lubrication_functions,
        fmt::format("for the near pairs' new size ratios at step {}", update->ntimestep));
  if (mode != STEP) {
    if (!setup_logged) log_setup();
    setup_logged = true;
    if (comm->me == 0)
      for (const auto &w : solver->warnings()) error->warning(FLERR, "Fix fcm: {}", w);
  }
  if (mode == DESCRIBE) {    // the restart file's stiffness number sets the next step's order
    guard_order = guard_flag
        ? fcm::stable_adams_bashforth_order(vector[VECTOR_STIFFNESS], order, GUARD_SAFETY)
        : order;
    return;
  }

  const double blocks_before = solver->times.blocks;
  const fcm::SuspensionSolution *solution = nullptr;
  // brownian_solve combined: this step's Brownian motion in the same solve (brownian_step otherwise)
  const bool combined = mode == STEP && brownian_combined && temperature > 0.0;
  const fcm::BrownianStep brownian{
      force->boltz * temperature, update->dt, {uint32_t(seed), uint64_t(update->ntimestep)}};
  try {
    solution = &solver->solve(spheres, flow, pairs, gwarm_last.data(), gwarm_before.data(),
                              combined ? &brownian : nullptr);
  } catch (std::exception &e) {    // a pair's block can fail on the rank that holds it alone
    error->one(FLERR, "Fix fcm: {}", e.what());
  }
  timing.pair_seconds += solver->times.blocks - blocks_before;
  const fcm::SolveReport &report = solution->report;
  timing.solves++;
  timing.applies += report.applies;
  timing.iterations += report.iterations;
  if (combined) {
    timing.brownian_iterations += solution->brownian.iterations;
    timing.brownian_applies += solution->brownian.applies;
    warn_clipped_noise();
  }
  if (!report.converged) {
    const auto msg = fmt::format(
        "Fix fcm: the {} PCG did not converge in {} iterations at step {} (residual {:.3g}, "
        "tolerance {:.3g}); raise maxiter or tol",
        solver->plan().lubrication ? "lubrication-coupled (eq. 48-57)" : "stresslet (eq. 33)",
        report.iterations, update->ntimestep, report.residual, options->pcg.tolerance);
    if (converge_error) error->all(FLERR, msg);
    if (comm->me == 0) error->warning(FLERR, msg);
  }
  if (report.preconditioner_fallback && !warned_preconditioner && comm->me == 0) {
    error->warning(FLERR,
                   "Fix fcm: the pairwise preconditioner's resistance matrix was not positive "
                   "definite at step {}; eq. 47's preconditioner was used for that solve (warned "
                   "once per run)",
                   update->ntimestep);
    warned_preconditioner = true;
  }

  double **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; i++) {
    const int s = local_index[i];
    if (s < 0) continue;
    // this solve's start is the next one's solve before, if it came from a solve (an atom's first
    // solve starts from its initial velocities: its history is still unset)
    if (std::isnan(state[i][COL_HISTORY]))
      std::fill(state[i] + COL_PREVIOUS, state[i] + COL_PREVIOUS + NWARM,
                std::numeric_limits<double>::quiet_NaN());
    else
      std::copy(gwarm_last.data() + size_t(NWARM) * s, gwarm_last.data() + size_t(NWARM) * (s + 1),
                state[i] + COL_PREVIOUS);
    for (int c = 0; c < 3; c++) {
      v[i][c] = solution->velocity[3 * s + c];
      omega[i][c] = solution->angular_velocity[3 * s + c];
    }
    fcm::basis_to_voigt(solution->stresslet.data() + 5 * s, state[i] + COL_STRESS);
    const double *unknowns = solution->unknowns.data() + size_t(NWARM) * s;
    std::copy(unknowns, unknowns + 5, state[i] + COL_BASIS);
    std::copy(unknowns + 5, unknowns + 11, state[i] + COL_MOTION);
  }

  // global vector: iterations, residual, bulk particle stress of eq. 78 (pressure units), applies,
  // near pairs
  vector[0] = report.iterations;
  vector[1] = report.residual;
  for (int q = 0; q < 6; q++) vector[2 + q] = force->nktv2p * solution->bulk_stress[q];
  vector[8] = report.applies;
  vector[9] = solver->plan().lubrication ? static_cast<double>(pairs.size()) : 0.0;
  total_stress();
  if (combined) {    // vector 19 needs the Brownian velocities apart; the osmotic -n kT I
    vector[VECTOR_BROWNIAN] = std::numeric_limits<double>::quiet_NaN();
    for (int q = 0; q < 3; q++)
      vector[VECTOR_TOTAL + q] -= force->nktv2p * solution->osmotic_pressure;
  }
  guard_time_step(pairs, flow, solution->velocity.data());
  timing.seconds += platform::walltime() - start;
}

/* ----------------------------------------------------------------------
   vector 11-16: the total particle stress, Batchelor's (1/V) sum_n (S_n - x_n F_n^P) for force-free
   spheres (F^H = -F^P): eq. 78's stresslets (3-8; in FCM-LUB S of eq. 68 holds the lubrication's share,
   so lubrication is not counted again) minus (1/V) sum_pairs r_ij F_ij of the interparticle forces F^P,
   which is the virial LAMMPS tallies for the pair styles (the contact of fcm/lub, its lubrication being
   in no force), bonds and fixes with fix_modify virial yes. LAMMPS's pressure is minus that stress:
   sigma = sigma^S - P_virial.
------------------------------------------------------------------------- */

void FixFCM::total_stress()
{
  // LAMMPS tallies the virial on the steps its computes ask for: fix fcm asks for the next one (the set-up
  // step is asked for by every run's set-up; one started without it, run ... pre no, may have no virial)
  virial->addstep(update->ntimestep + 1);
  if (update->vflag_global != update->ntimestep) {
    for (int q = 0; q < 6; q++) vector[VECTOR_TOTAL + q] = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  virial->compute_vector();
  for (int q = 0; q < 6; q++)
    vector[VECTOR_TOTAL + q] = vector[VECTOR_STRESSLET + q] - virial->vector[q];
}

/* ----------------------------------------------------------------------
   at run set-up: is the neighbor skin large enough for the motion of the atoms and of the box corners
   (fcm::skin_for_steps)? With distance checks the skin should keep the list valid for twice the first
   check's interval, max(every, delay) (a rebuild at the first check is a dangerous build; the factor 2
   leaves room for the disturbance velocities to grow); without, for the interval between builds.
------------------------------------------------------------------------- */

void FixFCM::check_skin()
{
  if (warned_skin) return;
  double mine = 0.0, v_max = 0.0;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit)
      mine = std::max(mine,
                      std::sqrt(atom->v[i][0] * atom->v[i][0] + atom->v[i][1] * atom->v[i][1] +
                                atom->v[i][2] * atom->v[i][2]));
  MPI_Allreduce(&mine, &v_max, 1, MPI_DOUBLE, MPI_MAX, world);
  double corners[2] = {0.0, 0.0};
  if (domain->deform_flag) fcm::fastest_corners(domain->h_rate, domain->h_ratelo, corners);
  const int interval = std::max(neighbor->every, neighbor->delay);
  const int steps = neighbor->dist_check ? 2 * interval : interval;
  // Brownian motion: the isolated smallest sphere's diffusivity, kT / (6 pi mu a_min)
  double diffusivity = 0.0;
  if (temperature > 0.0) {
    const double a_min = smallest_radius();
    if (a_min < HUGE_VAL)
      diffusivity =
          fcm::isolated_diffusivity(force->boltz * temperature, options->mobility.viscosity, a_min);
  }
  double needed = 0.0, brownian = 0.0;
  try {
    brownian = fcm::brownian_skin(steps, update->dt, diffusivity);
    needed = fcm::skin_for_steps(steps, update->dt, v_max, corners) + brownian;
  } catch (std::logic_error &e) {
    error->all(FLERR, "Fix fcm: the neighbor skin check: {}", e.what());
  }
  if (neighbor->skin >= needed) return;
  warned_skin = true;
  if (comm->me != 0) return;
  // the skin lasts k steps while k dt (2 v_max + c_1 + c_2) + b sqrt(k) <= skin, b the Brownian share
  // of one step
  const double drift = (needed - brownian) / steps, b = brownian / std::sqrt(double(steps));
  int lasts = 0;
  if (b == 0.0)
    lasts = static_cast<int>(std::floor(neighbor->skin / drift));
  else if (drift == 0.0)
    lasts = static_cast<int>(std::floor(std::pow(neighbor->skin / b, 2)));
  else
    lasts = static_cast<int>(std::floor(
        std::pow((-b + std::sqrt(b * b + 4.0 * drift * neighbor->skin)) / (2.0 * drift), 2)));
  const double unit = std::pow(10.0, std::floor(std::log10(needed)) - 1.0);
  error->warning(
      FLERR,
      "Fix fcm: neighbor skin {} lasts {} step(s) between list rebuilds in this run (the "
      "atoms move up to {:.3g} and the box corners {:.3g} and {:.3g} per time unit, and "
      "diffuse at up to {:.3g}; a skin lasts k steps if skin >= k dt (2 v_max + c_1 + c_2) + "
      "10 sqrt(2 D_0 k dt)); with neigh_modify every {} delay {} check {} {}: use neighbor "
      "{:.2g} or more (k = {})",
      neighbor->skin, lasts, v_max, corners[0], corners[1], diffusivity, neighbor->every,
      neighbor->delay, neighbor->dist_check ? "yes" : "no",
      neighbor->dist_check
          ? fmt::format("a rebuild within {} step(s) is a dangerous build", interval)
          : fmt::format("the lists are rebuilt every {} step(s)", interval),
      std::ceil(needed / unit) * unit, steps);
}

/* ----------------------------------------------------------------------
   at run set-up, Brownian motion with lubrication and no contact force of pair fcm/lub (pairs may then
   sit at the floor or overlap, as with a soft repulsion): the noise's step along a gap held at the
   lubrication floor, relative to that gap (fcm::floor_noise_step), for the smallest sphere. Above
   fcm::floor_noise_step_limit, Euler-Maruyama biases the pair distribution near contact; warned of
   at each run, as the sharp cutoff is.
------------------------------------------------------------------------- */

void FixFCM::check_floor_noise_step()
{
  const double a_min = smallest_radius();
  if (a_min == HUGE_VAL || comm->me != 0) return;
  const double kt = force->boltz * temperature, mu = options->mobility.viscosity;
  const double s = fcm::floor_noise_step(kt, mu, a_min, update->dt, lubrication_gap_floor);
  if (s <= fcm::floor_noise_step_limit) return;
  error->warning(
      FLERR,
      "Fix fcm: Brownian motion with lubrication: the noise moves a gap held at the "
      "lubrication floor (eps = lubgap {:.3g}, smallest sphere a = {:.3g}) by s = {:.3g} "
      "of itself in a step, s^2 = 8 kT dt / (6 pi mu a^3 lubgap); Euler-Maruyama then "
      "raises the pair distribution inside contact by about 0.24 s^2 of itself "
      "(doc/fix_fcm.rst). For s <= {} use timestep {:.3g} or less, or a larger lubgap",
      lubrication_gap_floor, a_min, s, fcm::floor_noise_step_limit,
      fcm::floor_noise_time_step(fcm::floor_noise_step_limit, kt, mu, a_min,
                                 lubrication_gap_floor));
}

/* the smallest radius in the fix's group, over all ranks (HUGE_VAL for an empty group) */

double FixFCM::smallest_radius() const
{
  double mine = HUGE_VAL, smallest = HUGE_VAL;
  for (int i = 0; i < atom->nlocal; i++)
    if (atom->mask[i] & groupbit) mine = std::min(mine, atom->radius[i]);
  MPI_Allreduce(&mine, &smallest, 1, MPI_DOUBLE, MPI_MIN, world);
  return smallest;
}

void FixFCM::post_run()
{
  log_timing();
}

/* ----------------------------------------------------------------------
   the run's solve time: the set-up solve, then per step solve and per mobility apply phase (rank 0's
   clock; the phases of an apply are collective, so every rank spends about the same)
------------------------------------------------------------------------- */

void FixFCM::log_timing() const
{
  if (comm->me != 0 || !solver) return;
  std::string text = fmt::format("FCM timing: set-up solve {:.4g} s ({} PCG iterations)",
                                 timing.setup_seconds, timing.setup_iterations);
  if (timing.solves > 0) {
    const fcm::PhaseTimes &t = solver->phase_times();
    const double per = 1.0 / timing.solves;
    text += fmt::format(
        "; {} step solves, {:.3g} PCG iterations and {:.3g} mobility applies per solve, {:.4g} s "
        "per solve\n  per solve: spread {:.3g} s, forward FFT {:.3g}, projection {:.3g}, inverse "
        "FFT {:.3g}, integrate {:.3g}, reduce {:.3g}; outside the applies {:.3g}, of which near "
        "pairs (gather, R^L blocks) {:.3g}",
        timing.solves, timing.iterations * per, timing.applies * per, timing.seconds * per,
        t.spread * per, t.forward_fft * per, t.project * per, t.backward_fft * per,
        t.integrate * per, t.reduce * per, (timing.seconds - t.total()) * per,
        timing.pair_seconds * per);
    if (temperature > 0.0)
      text +=
          fmt::format("\n  Brownian motion (in the seconds above): {:.3g} PCG iterations and "
                      "{:.3g} mobility applies per step besides the solve's and the noise's draw",
                      timing.brownian_iterations * per, timing.brownian_applies * per);
  }
  utils::logmesg(lmp, text + "\n");
}

void FixFCM::log_setup() const
{
  if (comm->me != 0 || gradius.empty()) return;
  const fcm::FcmOptions &o = options->mobility;
  const fcm::SolvePlan &plan = solver->plan();
  std::string flow_text = "none";
  if (flow_flag)
    flow_text = "flow keyword (constant velocity gradient)";
  else if (domain->deform_vremap)
    flow_text = "fix deform (h_rate . h_inv, remap v)";
  const double split = solver->mobility().filter_fraction();
  const std::string split_text = split > 0.0
      ? fmt::format("split with a Fourier filter sigma_f^2 = {:.3g} sigma_D^2 (smallest sphere)",
                    split)
      : std::string(o.envelope_split ? "not split (grid too coarse for a split)"
                                     : "not split (split no)");
  std::string text = fmt::format(
      "FCM mobility solve: {} particles, grid {}x{}x{} on {} rank(s) (z-slabs) x {} thread(s), "
      "a/dx {:.3g} to {:.3g}\n"
      "  envelopes truncated at {} sigma (up to {} grid points each), {}, viscosity {}, "
      "PCG tolerance {} "
      "(at most {} iterations), integrator {}, imposed flow: {}\n  solving:",
      gradius.size(), o.grid[0], o.grid[1], o.grid[2], comm->nprocs, o.threads,
      solver->smallest_resolution(), solver->largest_resolution(), o.truncation,
      solver->mobility().spreader().stencil_points(), split_text, mu_user, options->pcg.tolerance,
      options->pcg.max_iterations, order == EULER ? "euler" : (order == AB2 ? "ab2" : "ab4"),
      flow_text);
  if (plan.forces) text += " force monopoles,";
  if (plan.torques) text += " torque dipoles,";
  const bool pairwise = options->preconditioner == fcm::LubricatedPreconditioner::Pairwise;
  if (plan.lubrication)
    text += fmt::format(" lubrication{} (coupled PCG eq. 43-59, preconditioner {})\n",
                        plan.stresslets ? " and stresslets" : ", no stresslets",
                        pairwise ? "pairwise" : "eq. 47");
  else
    text += plan.stresslets ? " stresslets (PCG eq. 33, preconditioner eq. 34)\n"
                            : " no stresslets\n";
  for (const auto &line : plan.left_out) text += "  left out: " + line + "\n";
  if (temperature > 0.0) {
    text += fmt::format("  Brownian motion: kT {}, seed {}, {}", force->boltz * temperature, seed,
                        brownian_combined ? "in the step's solve (brownian_solve combined)"
                                          : "by solves of its own (brownian_solve separate)");
    if (!plan.stresslets && !plan.lubrication)
      text += "; no drift (M is divergence free)";
    else
      text += "; the drift by a random finite difference";
    if (plan.stresslets && brownian_stress_flag) text += "; the Brownian stress";
    text += "\n";
  }
  utils::logmesg(lmp, text);
}

/* ----------------------------------------------------------------------
   the Brownian displacement of the step, Euler-Maruyama: x += dt V_B, with V_B and Omega_B drawn at the
   configuration of this step's solve with covariance 2 kT M / dt (fluctuating FCM), keyed by the seed
   and the step (the same on any decomposition); with stresslets or pair_style fcm/lub's lubrication
   the draw is that of the constrained or lubricated mobility N, of covariance 2 kT N / dt, and
   carries the thermal drift kT div N (fcm::SuspensionSolver::brownian_velocities); pairs whose R^L is
   not positive definite are warned of once. Only the deterministic velocities enter the
   Adams-Bashforth history (noise there would change its variance). v and omega become the
   deterministic plus the Brownian velocities. Vector 19: the step's sum |V_B|^2 dt over sum 6 kT /
   (6 pi mu a), i.e. D_B / D_0 of the step, one sample of the short-time self-diffusion against the
   isolated sphere's.
------------------------------------------------------------------------- */

// the box as the core sees it
fcm::PeriodicBox FixFCM::periodic_box() const
{
  fcm::PeriodicBox box;
  for (int c = 0; c < 3; c++) box.lo[c] = domain->boxlo[c];
  box.lx = domain->xprd, box.ly = domain->yprd, box.lz = domain->zprd;
  if (domain->triclinic) box.xy = domain->xy, box.xz = domain->xz, box.yz = domain->yz;
  return box;
}

void FixFCM::brownian_step()
{
  const double start = platform::walltime();
  const double kt = force->boltz * temperature, dt = update->dt;
  const int n = static_cast<int>(gradius.size());
  std::vector<double> vb(3 * size_t(n)), wb(3 * size_t(n));
  fcm::BrownianStress stress;
  const fcm::Suspension spheres{n, gx.data(), gradius.data(), gforce.data(), gtorque.data()};
  try {
    const fcm::SolveReport cost = solver->brownian_velocities(
        periodic_box(), spheres, kt, dt, {uint32_t(seed), uint64_t(update->ntimestep)}, vb.data(),
        wb.data(), brownian_stress_flag ? &stress : nullptr);
    timing.brownian_iterations += cost.iterations;
    timing.brownian_applies += cost.applies;
  } catch (std::exception &e) {
    error->all(FLERR, "Fix fcm: {} (step {})", e.what(), update->ntimestep);
  }
  warn_clipped_noise();
  double **x = atom->x, **v = atom->v, **omega = atom->omega;
  for (int i = 0; i < atom->nlocal; i++) {
    const int s = local_index[i];
    if (s < 0) continue;
    for (int c = 0; c < 3; c++) {
      v[i][c] += vb[3 * s + c];
      omega[i][c] += wb[3 * s + c];
      x[i][c] += dt * vb[3 * s + c];
    }
  }
  vector[VECTOR_BROWNIAN] = fcm::brownian_diffusion_ratio(n, vb.data(), gradius.data(), kt,
                                                          options->mobility.viscosity, dt);
  if (stress.computed) add_brownian_stress(stress);
  timing.seconds += platform::walltime() - start;    // its applies are in the solves' phase times
}

void FixFCM::warn_clipped_noise()
{
  const fcm::LubricationNoiseReport &clipped = solver->lubrication_noise();
  if (clipped.clipped_pairs > 0 && !warned_clipped_noise && comm->me == 0) {
    error->warning(FLERR,
                   "Fix fcm: {} near pairs' lubrication corrections R^L were not positive definite "
                   "at step {} (unequal spheres); their Brownian forces leave out the negative "
                   "modes, down to -{:.2g} x 6 pi mu a (warned once per run)",
                   clipped.clipped_pairs, update->ntimestep, clipped.largest_clipped);
    warned_clipped_noise = true;
  }
}

/* ----------------------------------------------------------------------
   the Brownian stress of the step (Brady 1993), added to the per-atom stresslets, to their bulk sum
   (vector 3-8) and to the total particle stress (vector 11-16), which also takes the osmotic -n kT I:
   sigma^p = -n kT I + n <S^H + S^B> - (1/V) sum r F^P. S^B is one random finite difference per step
   (fcm::SuspensionSolver::brownian_velocities): its mean over steps is kT div_q of the stresslets per
   unit force, which at equilibrium cancels the mean stresslet of the interparticle forces.
------------------------------------------------------------------------- */

void FixFCM::add_brownian_stress(const fcm::BrownianStress &stress)
{
  for (int i = 0; i < atom->nlocal; i++) {
    const int s = local_index[i];
    if (s < 0) continue;
    double v[6];
    fcm::basis_to_voigt(stress.stresslet.data() + 5 * s, v);
    for (int q = 0; q < 6; q++) state[i][COL_STRESS + q] += v[q];
  }
  for (int q = 0; q < 6; q++) {
    const double bulk = force->nktv2p * stress.bulk[q];
    vector[VECTOR_STRESSLET + q] += bulk;
    vector[VECTOR_TOTAL + q] += bulk - (q < 3 ? force->nktv2p * stress.osmotic_pressure : 0.0);
  }
}

double FixFCM::compute_vector(int i)
{
  if (i == VECTOR_ORDER) return std::min({nhistory + 1, order, guard_order});
  return vector[i];
}

/* ----------------------------------------------------------------------
   The time-step guard: the stiffest gap mode among the near pairs after this solve (fcm::stiffest_gap:
   the contact's relaxation and the lubricated squeeze of closing gaps), as the stiffness number r dt
   (vector 17), and the highest Adams-Bashforth order whose stability interval holds it with a safety
   factor (the rate is a two-sphere estimate). initial_integrate takes at most that order; having used
   a lower one, the history beyond it is dropped, so the order climbs back one step at a time as after
   a start (a velocity history across a contact is no polynomial to extrapolate). A stiffness number
   beyond Euler's interval is warned about, once per run.
------------------------------------------------------------------------- */

void FixFCM::guard_time_step(const fcm::NearPairs &pairs, const fcm::ImposedFlow &flow,
                             const double *velocity)
{
  const fcm::ContactLaw *law = near_field ? near_field->contact_law() : nullptr;
  const fcm::GapRelaxation fluid{options->mobility.viscosity, solver->plan().lubrication,
                                 lubrication_gap_floor};
  const fcm::StiffestGap stiffest =
      fcm::stiffest_gap(pairs, gx.data(), gradius.data(), velocity, flow, law, fluid);
  const double number = stiffest.rate * update->dt;
  vector[VECTOR_STIFFNESS] = number;
  guard_order = guard_flag ? fcm::stable_adams_bashforth_order(number, order, GUARD_SAFETY) : order;
  const double limit = GUARD_SAFETY * fcm::kAdamsBashforthStability[guard_order - 1];
  if (number <= limit || warned_stiffness) return;
  warned_stiffness = true;
  if (comm->me != 0) return;
  error->warning(
      FLERR,
      "Fix fcm: step {}: the gap of atoms {} and {} is a mode decaying at the rate {:.3g} "
      "per time unit, a stiffness number r dt = {:.3g} beyond what {} steps hold ({:.3g}, "
      "doc/stability.md); use a timestep below {:.3g}{}",
      update->ntimestep, gtag[pairs.first[stiffest.pair]], gtag[pairs.second[stiffest.pair]],
      stiffest.rate, number, guard_order == 1 ? "Euler" : "Adams-Bashforth", limit,
      limit / stiffest.rate, guard_flag ? "" : " or fix fcm guard yes");
}
