#include "suspension_solver.h"

#include "thermal_drift.h"
#include "traceless_basis.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace fcm {

namespace {
  const SuspensionOptions &validated(const SuspensionOptions &o)
  {
    o.mobility.validate();
    o.pcg.validate();
    return o;
  }

  std::string format_number(double v)
  {
    char text[32];
    std::snprintf(text, sizeof(text), "%.2f", v);
    return text;
  }
}    // namespace

InvalidSphere::InvalidSphere(int which, const std::string &what_is_wrong) :
    std::invalid_argument("sphere " + std::to_string(which) + " " + what_is_wrong), sphere(which),
    problem(what_is_wrong)
{
}

SuspensionSolver::SuspensionSolver(MPI_Comm comm, const SuspensionOptions &options) :
    comm_(comm), options_(validated(options)), mobility_(comm, options.mobility)
{
}

SuspensionSolver::~SuspensionSolver() = default;

void SuspensionSolver::with_lubrication(std::shared_ptr<FcmResistanceLibrary> fcm_functions,
                                        double gap_floor)
{
  lubrication_ = std::make_unique<LubricationModel>(std::move(fcm_functions), gap_floor);
}

void SuspensionSolver::with_lubrication(const FcmResistanceTable &table, double gap_floor)
{
  lubrication_ = std::make_unique<LubricationModel>(table, gap_floor);
}

void SuspensionSolver::without_lubrication()
{
  lubrication_.reset();
}

void SuspensionSolver::reset_times()
{
  times.reset();
  mobility_.times.reset();
}

size_t SuspensionSolver::memory_bytes() const
{
  const size_t blocks =
      (share_.correction.capacity() + share_.fcm_excess.capacity()) * sizeof(PairMatrix) +
      share_.flow_shift.capacity() * sizeof(share_.flow_shift[0]) +
      (share_.first.capacity() + share_.second.capacity()) * sizeof(int);
  const size_t vectors = (solution_.velocity.capacity() + solution_.angular_velocity.capacity() +
                          solution_.stresslet.capacity() + solution_.unknowns.capacity()) *
      sizeof(double);
  return mobility_.memory_bytes() + blocks + vectors;
}

/* ----------------------------------------------------------------------
   the configuration: box and spheres validated, the grid's resolution checked (a dipole envelope, eq. 7,
   narrower than half a cell is not resolved at all), the plan
------------------------------------------------------------------------- */

const SolvePlan &SuspensionSolver::prepare(const PeriodicBox &box, const Suspension &s,
                                           const ImposedFlow &flow, const NearPairs &pairs)
{
  box.validate();
  flow.validate();
  auto check = [&](int i, const double *v, const char *quantity) {
    if (std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2])) return;
    char text[160];
    std::snprintf(text, sizeof(text), "has a non-finite %s (%g %g %g)", quantity, v[0], v[1], v[2]);
    throw InvalidSphere(i,
                        std::string(text) +
                            "; check what acts on it (fix addforce and its variables, fix "
                            "setforce, the pair styles, the time step)");
  };
  for (int i = 0; i < s.n; i++) {
    check(i, s.x + 3 * i, "position");
    if (s.force) check(i, s.force + 3 * i, "force");
    if (s.torque) check(i, s.torque + 3 * i, "torque");
    if (!(s.radius[i] > 0.0) || !std::isfinite(s.radius[i]))
      throw InvalidSphere(i,
                          "has radius " + std::to_string(s.radius[i]) +
                              "; every sphere needs a positive radius (set diameter)");
  }
  mobility_.set_configuration(box, s.n, s.x, s.radius);
  warnings_.clear();
  resolution_[0] = resolution_[1] = 0.0;
  if (s.n > 0) {
    const auto [amin, amax] = std::minmax_element(s.radius, s.radius + s.n);
    const double dx = mobility_.grid_spacing();
    resolution_[0] = *amin / dx, resolution_[1] = *amax / dx;
    if (resolution_[0] < 1.0)
      throw std::invalid_argument(
          "grid too coarse for the envelopes: a/dx = " + format_number(resolution_[0]) +
          " for the smallest sphere (a = " + std::to_string(*amin) +
          ", dx = " + std::to_string(dx) +
          " with the box's tilt); use a finer grid (a/dx of about 3 is the paper's choice)");
    if (resolution_[0] < 2.0)
      warnings_.push_back("coarse grid, a/dx = " + format_number(resolution_[0]) +
                          " for the smallest sphere; expect errors above 1e-3 (see "
                          "doc/bench/accuracy.md)");
  }

  if (lubrication_)
    for (size_t p = 0; p < pairs.size(); p++)
      lubrication_->check_size_ratio(s.radius[pairs.first[p]], s.radius[pairs.second[p]]);

  SceneFacts facts;
  facts.stresslet_requested = options_.stresslets;
  double e[5];
  flow.strain_rate(e);
  facts.imposed_strain = std::any_of(e, e + 5, [](double v) {
    return v != 0.0;
  });
  auto any_nonzero = [&](const double *v) {
    return v && std::any_of(v, v + 3 * size_t(s.n), [](double c) {
             return c != 0.0;
           });
  };
  facts.any_force = any_nonzero(s.force);
  facts.any_torque = any_nonzero(s.torque);
  facts.lubrication_requested = lubrication();
  facts.near_pairs = static_cast<int>(pairs.size());
  plan_ = SolvePlan::decide(facts);
  return plan_;
}

/* ----------------------------------------------------------------------
   R^L (eq. 44) of this rank's contiguous share of the pairs, and the flow shifts of the pairs held at
   the gap floor (lubrication_model.h). A block is computed from the same numbers whichever rank holds
   it, so the blocks do not depend on the rank count.
------------------------------------------------------------------------- */

void SuspensionSolver::build_blocks(const Suspension &s, const ImposedFlow &flow,
                                    const NearPairs &pairs)
{
  int nranks, me;
  MPI_Comm_size(comm_, &nranks);
  MPI_Comm_rank(comm_, &me);
  const size_t begin = pairs.size() * me / nranks, end = pairs.size() * (me + 1) / nranks;
  const size_t count = end - begin;
  share_.first.assign(pairs.first.begin() + begin, pairs.first.begin() + end);
  share_.second.assign(pairs.second.begin() + begin, pairs.second.begin() + end);
  // headroom, so that a pair count that creeps up does not reallocate (and fault in) the blocks each step
  if (share_.correction.capacity() < count) share_.correction.reserve(count + count / 4);
  share_.correction.resize(count);
  const bool pairwise = options_.preconditioner == LubricatedPreconditioner::Pairwise;
  if (pairwise && share_.fcm_excess.capacity() < count)
    share_.fcm_excess.reserve(count + count / 4);
  share_.fcm_excess.resize(pairwise ? count : 0);
  share_.flow_shift.clear();
  const double mu = options_.mobility.viscosity;
  const auto &grad = flow.gradient();
  for (size_t p = begin; p < end; p++) {
    const double a1 = s.radius[pairs.first[p]], a2 = s.radius[pairs.second[p]];
    const double *r = pairs.separation.data() + 3 * p;
    share_.correction[p - begin] = lubrication_->correction(a1, a2, r, mu);
    if (pairwise) share_.fcm_excess[p - begin] = lubrication_->fcm_pair_excess(a1, a2, r, mu);
    const auto shift = lubrication_->held_flow_shift(a1, a2, r, grad.data());
    if (std::all_of(shift.begin(), shift.end(), [](double v) {
          return v == 0.0;
        }))
      continue;
    share_.flow_shift.resize(count);
    share_.flow_shift[p - begin] = shift;
  }
}

/* ----------------------------------------------------------------------
   one solve: warm start, R^L blocks, the coupled PCG (or the stresslet PCG), the imposed flow added
   back, the bulk stress
------------------------------------------------------------------------- */

const SuspensionSolution &SuspensionSolver::solve(const Suspension &s, const ImposedFlow &flow,
                                                  const NearPairs &pairs, const double *last,
                                                  const double *before)
{
  const double start_time = MPI_Wtime();
  const int n = s.n;
  constexpr int W = UNKNOWNS_PER_SPHERE;

  // the warm start, extrapolated linearly from the last two solves where both exist: the unknowns move
  // smoothly with the configuration, and the better start takes 2-3x fewer iterations in the
  // section-5.3 runs as gaps close (13 -> 4, 30 -> 9, 42 -> 16 at phi = 0.4, tolerance 1e-3). Only
  // the start changes; the answer is the converged one.
  SuspensionSolution &out = solution_;
  out.unknowns.resize(size_t(W) * n);
  std::vector<double> dipole(5 * size_t(n)), velocity(3 * size_t(n)), omega(3 * size_t(n));
  for (int i = 0; i < n; i++) {
    const double *w = last + size_t(W) * i, *prev = before + size_t(W) * i;
    const bool extrapolate = options_.extrapolate_warm_start && !std::isnan(prev[0]);
    double start[W];
    for (int q = 0; q < W; q++) start[q] = extrapolate ? 2.0 * w[q] - prev[q] : w[q];
    std::copy(start, start + 5, dipole.data() + 5 * i);
    std::copy(start + 5, start + 8, velocity.data() + 3 * i);
    std::copy(start + 8, start + 11, omega.data() + 3 * i);
  }

  share_.first.clear(), share_.second.clear(), share_.correction.clear(), share_.flow_shift.clear();
  share_.fcm_excess.clear();
  if (plan_.lubrication) {
    const double t0 = MPI_Wtime();
    build_blocks(s, flow, pairs);
    times.blocks += MPI_Wtime() - t0;
  }
  MobilityProblem problem;
  problem.force = plan_.forces ? s.force : nullptr;
  problem.torque = plan_.torques ? s.torque : nullptr;
  problem.radius = s.radius;
  flow.strain_rate(problem.imposed_strain);
  out.stresslet.resize(5 * size_t(n));
  out.report =
      solve_lubricated(mobility_, problem, share_,
                       {out.stresslet.data(), dipole.data(), velocity.data(), omega.data()},
                       plan_.stresslets, options_.pcg, options_.preconditioner);

  double omega_inf[3];
  flow.rotation_rate(omega_inf);
  out.velocity.resize(3 * size_t(n));
  out.angular_velocity.resize(3 * size_t(n));
  for (int i = 0; i < n; i++) {
    double *w = out.unknowns.data() + size_t(W) * i;
    std::copy(dipole.data() + 5 * i, dipole.data() + 5 * i + 5, w);
    std::copy(velocity.data() + 3 * i, velocity.data() + 3 * i + 3, w + 5);
    std::copy(omega.data() + 3 * i, omega.data() + 3 * i + 3, w + 8);
    double u[3];
    flow.velocity(s.x + 3 * i, u);
    for (int c = 0; c < 3; c++) {
      out.velocity[3 * i + c] = u[c] + velocity[3 * i + c];
      out.angular_velocity[3 * i + c] = omega_inf[c] + omega[3 * i + c];
    }
  }

  // eq. 78: the particles' share of the bulk stress, (1/V) sum_n S_n
  std::array<double, 6> sum{};
  for (int i = 0; i < n; i++) {
    double v[6];
    basis_to_voigt(out.stresslet.data() + 5 * i, v);
    for (int q = 0; q < 6; q++) sum[q] += v[q];
  }
  const double volume = mobility_.box().volume();
  for (int q = 0; q < 6; q++) out.bulk_stress[q] = sum[q] / volume;
  times.solve += MPI_Wtime() - start_time;
  return out;
}

void SuspensionSolver::brownian_velocities(const PeriodicBox &box, const Suspension &spheres,
                                           double kt, double dt, const ThermalKey &key,
                                           double *velocity, double *angular_velocity)
{
  if (plan_.lubrication)
    throw std::logic_error(
        "Brownian motion with lubrication (near-field noise of covariance 2 kT R^L / dt) is not "
        "implemented yet: use no pair_style fcm/lub with a temperature");
  const int n = spheres.n;
  if (!plan_.stresslets) {
    mobility_.apply_thermal(2.0 * kt / dt, key, {velocity, angular_velocity, nullptr});
    return;
  }
  std::vector<double> vb(3 * size_t(n)), wb(3 * size_t(n)), eb(5 * size_t(n)), s(5 * size_t(n));
  mobility_.apply_thermal(2.0 * kt / dt, key, {vb.data(), wb.data(), eb.data()});
  MobilityProblem noise;
  noise.radius = spheres.radius;
  noise.thermal_velocity = vb.data(), noise.thermal_angular_velocity = wb.data();
  noise.thermal_strain = eb.data();
  const SolveReport rep =
      solve_mobility(mobility_, noise, {s.data(), velocity, angular_velocity}, true, options_.pcg);
  if (!rep.converged)
    throw std::runtime_error("the stresslet PCG of the thermal noise did not converge in " +
                             std::to_string(rep.iterations) + " iterations");
  CgOptions tight = options_.pcg;
  tight.tolerance = std::min(tight.tolerance, 1e-6);
  const double delta = 1e-3 * *std::min_element(spheres.radius, spheres.radius + n);
  std::vector<double> dv(3 * size_t(n)), dw(3 * size_t(n));
  random_finite_difference_drift(mobility_, box, n, spheres.x, spheres.radius, kt, delta, key,
                                 tight, dv.data(), dw.data());
  for (size_t q = 0; q < 3 * size_t(n); q++) velocity[q] += dv[q], angular_velocity[q] += dw[q];
}

}    // namespace fcm
