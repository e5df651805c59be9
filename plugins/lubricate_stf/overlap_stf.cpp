/* ----------------------------------------------------------------------
   Compute overlap/stf: global scalar max(0, max over pairs of a_i + a_j - r)
   (distance units) over the pairs of a perpetual size-based half neighbour
   list (r < a_i + a_j + skin) whose atoms are both in the group; global vector
   (current value, largest value of all invocations so far: with a `fix halt 1`
   on the scalar, the largest overlap of every step of the run). Overlapping
   spheres are always in the list (no sphere moves more than skin/2 between
   rebuilds), so no overlap is missed.

   Fix overlap/stf: at the end of every step, evaluates a compute overlap/stf
   directly (its scalar: the largest overlap now; its running maximum is updated
   as on any invocation) and stops the run with an error above the bound:
     ERROR: Fix overlap/stf condition for fix-id ID met on step N with value X > bound B
   The same check as `fix halt 1 v_X > B error hard` on an equal-style variable of
   the compute, without the variable: a fix that evaluates a variable on every step
   schedules every compute that stores its steps (pressure, stress/atom, pe) for the
   next step, so every pair style would tally energy and per-atom virial on every step.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "overlap_stf.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

// one error for a wrong argument count (narg counts ID, group and style name too)
static void check_arg_count(Error *error, int narg, int expected, const char *kind,
                            const char *usage)
{
  if (narg != expected)
    error->all(FLERR,
               "Illegal {} overlap/stf command: expected '{}', got {} argument(s) after the style",
               kind, usage, narg - 3);
}

/* ----------------------------------------------------------------------
   compute ID group overlap/stf
------------------------------------------------------------------------- */

ComputeOverlapSTF::ComputeOverlapSTF(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), list(nullptr), running_max(0.0)
{
  check_arg_count(error, narg, 3, "compute", "compute ID group overlap/stf");
  if (!atom->radius_flag)
    error->all(FLERR, "Compute overlap/stf requires atom attribute radius (e.g. atom_style "
                      "sphere)");
  scalar_flag = 1;
  extscalar = 0;
  vector_flag = 1;
  size_vector = 2;
  extvector = 0;
  vector = new double[size_vector];
  vector[0] = vector[1] = 0.0;
}

/* ---------------------------------------------------------------------- */

ComputeOverlapSTF::~ComputeOverlapSTF()
{
  delete[] vector;
}

/* ---------------------------------------------------------------------- */

void ComputeOverlapSTF::init()
{
  if (force->pair == nullptr)
    error->all(FLERR, "Compute overlap/stf requires a pair style (its cutoff sets the list)");
  // size-based list: the pairs within a_i + a_j + skin (a copy of pair granular's list)
  neighbor->add_request(this, NeighConst::REQ_SIZE);
}

/* ---------------------------------------------------------------------- */

void ComputeOverlapSTF::init_list(int /*id*/, NeighList *ptr)
{
  list = ptr;
}

/* ---------------------------------------------------------------------- */

double ComputeOverlapSTF::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  scalar = overlap_now();
  return scalar;
}

/* ---------------------------------------------------------------------- */

void ComputeOverlapSTF::compute_vector()
{
  invoked_vector = update->ntimestep;
  vector[0] = overlap_now();
  vector[1] = running_max;
}

/* ----------------------------------------------------------------------
   largest overlap over all ranks now; updates running_max
------------------------------------------------------------------------- */

double ComputeOverlapSTF::overlap_now()
{
  double **x = atom->x;
  const double *const radius = atom->radius;
  const int *const mask = atom->mask;
  const int inum = list->inum;
  const int *const ilist = list->ilist;
  const int *const numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  // largest a_i + a_j - r, compared without a square root while negative
  const bool all = (igroup == 0);
  double worst = 0.0;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    if (!all && !(mask[i] & groupbit)) continue;
    const int *const jlist = firstneigh[i];
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (!all && !(mask[j] & groupbit)) continue;
      const double delx = x[i][0] - x[j][0];
      const double dely = x[i][1] - x[j][1];
      const double delz = x[i][2] - x[j][2];
      const double rsq = delx * delx + dely * dely + delz * delz;
      const double reach = radius[i] + radius[j] - worst;
      if (reach > 0.0 && rsq < reach * reach) worst = radius[i] + radius[j] - sqrt(rsq);
    }
  }
  double largest = 0.0;
  MPI_Allreduce(&worst, &largest, 1, MPI_DOUBLE, MPI_MAX, world);
  if (largest > running_max) running_max = largest;
  return largest;
}

/* ----------------------------------------------------------------------
   fix ID group overlap/stf compute-ID bound
------------------------------------------------------------------------- */

FixOverlapSTF::FixOverlapSTF(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), overlap(nullptr), bound(0.0)
{
  check_arg_count(error, narg, 5, "fix", "fix ID group overlap/stf compute-ID bound");
  compute_id = arg[3];
  bound = utils::numeric(FLERR, arg[4], false, lmp);
  if (bound < 0.0)
    error->all(FLERR, "Illegal fix overlap/stf command: bound = {} is negative", bound);
  nevery = 1;
}

/* ---------------------------------------------------------------------- */

int FixOverlapSTF::setmask()
{
  return END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixOverlapSTF::init()
{
  overlap = modify->get_compute_by_id(compute_id);
  if (overlap == nullptr)
    error->all(FLERR, "Fix overlap/stf: compute '{}' does not exist", compute_id);
  if (strcmp(overlap->style, "overlap/stf") != 0)
    error->all(FLERR, "Fix overlap/stf: compute '{}' is a {} compute, not overlap/stf", compute_id,
               overlap->style);
}

/* ---------------------------------------------------------------------- */

void FixOverlapSTF::end_of_step()
{
  const double value = overlap->compute_scalar();
  if (value > bound)
    error->all(FLERR,
               "Fix overlap/stf condition for fix-id {} met on step {} with value {} > bound {}",
               id, update->ntimestep, value, bound);
}
