/* ----------------------------------------------------------------------
   Compute overlap/stf: global scalar max(0, max over pairs of a_i + a_j - r)
   (distance units) over the pairs of a perpetual size-based half neighbour
   list (r < a_i + a_j + skin) whose atoms are both in the group; global vector
   (current value, largest value of all invocations so far: with a `fix halt 1`
   on the scalar, the largest overlap of every step of the run). Overlapping
   spheres are always in the list (no sphere moves more than skin/2 between
   rebuilds), so no overlap is missed.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "compute_overlap_stf.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include <cmath>
#include <mpi.h>

using namespace LAMMPS_NS;

/* ----------------------------------------------------------------------
   compute ID group overlap/stf
------------------------------------------------------------------------- */

ComputeOverlapSTF::ComputeOverlapSTF(LAMMPS *lmp, int narg, char **arg)
    : Compute(lmp, narg, arg), list(nullptr), running_max(0.0)
{
  if (narg != 3)
    error->all(FLERR,
               "Illegal compute overlap/stf command: expected 'compute ID group "
               "overlap/stf', got {} extra argument(s)",
               narg - 3);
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
