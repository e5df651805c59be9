/* ----------------------------------------------------------------------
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

#include "fix_overlap_stf.h"

#include "compute.h"
#include "error.h"
#include "modify.h"
#include "update.h"
#include "utils.h"

#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

/* ----------------------------------------------------------------------
   fix ID group overlap/stf compute-ID bound
------------------------------------------------------------------------- */

FixOverlapSTF::FixOverlapSTF(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), overlap(nullptr), bound(0.0)
{
  if (narg != 5)
    error->all(FLERR,
               "Illegal fix overlap/stf command: expected 'fix ID group overlap/stf compute-ID "
               "bound', got {} argument(s) after the style",
               narg - 3);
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
