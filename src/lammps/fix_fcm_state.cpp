/* ----------------------------------------------------------------------
   fix fcm's per-atom state (the stresslets, the warm starts and the velocity history): it migrates with
   its atom, travels through restart files, and counts in LAMMPS's memory line with the core's share.
------------------------------------------------------------------------- */

#include "fix_fcm.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "memory.h"

#include "suspension_solver.h"

#include <algorithm>
#include <cstring>
#include <limits>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   per-atom state: migrates with its atom and travels through restart files
------------------------------------------------------------------------- */

void FixFCM::grow_arrays(int nmax)
{
  memory->grow(state, nmax, NSTATE, "fcm:state");
  array_atom = state;
}

void FixFCM::copy_arrays(int i, int j, int /*delflag*/)
{
  std::memcpy(state[j], state[i], NSTATE * sizeof(double));
}

void FixFCM::set_arrays(int i)
{
  // a new atom (create_atoms between runs, fix deposit or pour during one) has no velocity history:
  // marked unset, it is not moved before its first solve, which then fills every level
  std::memset(state[i], 0, NSTATE * sizeof(double));
  std::fill(state[i] + COL_HISTORY, state[i] + NSTATE, std::numeric_limits<double>::quiet_NaN());
}

int FixFCM::pack_exchange(int i, double *buf)
{
  std::memcpy(buf, state[i], NSTATE * sizeof(double));
  return NSTATE;
}

int FixFCM::unpack_exchange(int nlocal, double *buf)
{
  std::memcpy(state[nlocal], buf, NSTATE * sizeof(double));
  return NSTATE;
}

// The first value is -RESTART_FORMAT; files of the first format began with nhistory >= 0 and held the
// deforming box's history in x, y, z rather than in fractional coordinates; those of the second end
// before the stiffness number of the time-step guard.
void FixFCM::write_restart(FILE *fp)
{
  double list[4 + NVECTOR_RESTART] = {-double(RESTART_FORMAT), double(nhistory), history_dt};
  std::copy(vector, vector + NVECTOR_RESTART, list + 3);
  list[3 + NVECTOR_RESTART] = vector[VECTOR_STIFFNESS];
  if (comm->me == 0) {
    const int size = sizeof(list);
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list, sizeof(double), 4 + NVECTOR_RESTART, fp);
  }
}

void FixFCM::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  if (list[0] >= 0.0) {
    if (comm->me == 0)
      error->warning(FLERR,
                     "Fix fcm: the restart file was written by an earlier fix fcm; its velocity "
                     "history is not used and Adams-Bashforth restarts from its first step");
    nhistory = 0;
    std::copy(list + 2, list + 2 + NVECTOR_RESTART, vector);
    return;
  }
  nhistory = static_cast<int>(list[1]);
  history_dt = list[2];
  std::copy(list + 3, list + 3 + NVECTOR_RESTART, vector);
  vector[VECTOR_STIFFNESS] = list[0] <= -3.0 ? list[3 + NVECTOR_RESTART] : 0.0;
  restored = true;
}

int FixFCM::pack_restart(int i, double *buf)
{
  buf[0] = NSTATE + 1;    // LAMMPS convention: the count comes first
  std::memcpy(buf + 1, state[i], NSTATE * sizeof(double));
  return NSTATE + 1;
}

void FixFCM::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int stored = static_cast<int>(extra[nlocal][m]) - 1;
  if (stored != NSTATE && stored != NSTATE_WITHOUT_MOTION)
    error->one(
        FLERR,
        "Fix fcm: the restart file holds {} per-atom values, this fix fcm {}: it was written "
        "by another version; restart from a data file (write_data) of that version",
        stored, int(NSTATE));
  // a file from before COL_MOTION lacks it: NaN, so the first solve after it starts from v and omega as
  // that version did
  set_arrays(nlocal);
  std::memcpy(state[nlocal], &extra[nlocal][m + 1], stored * sizeof(double));
}

int FixFCM::size_restart(int /*nlocal*/)
{
  return NSTATE + 1;
}

int FixFCM::maxsize_restart()
{
  return NSTATE + 1;
}

double FixFCM::memory_usage()
{
  // the per-atom state, the gathered copies of every atom, and the core's grid, blocks and vectors
  const double gathered = 4.0 * NWARM * gtag.size() + local_index.capacity() / 2.0;
  return (double(atom->nmax) * NSTATE + gathered) * sizeof(double) + double(solver->memory_bytes());
}
