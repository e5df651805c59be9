/* ----------------------------------------------------------------------
   Fix drag/stf: Stokes drag and rotlet of an isolated sphere in an imposed
   linear flow (Stokes 1851; Kim & Karrila, Microhydrodynamics, 1991, ch. 2-3):
     F = -6 pi eta a (v - u_inf(x)),   T = -8 pi eta a^3 (omega - W_inf(x))
   with W_inf = curl(u_inf)/2 the fluid spin. Each of the six components of
   u_inf and W_inf is a number or an equal-style or atom-style variable.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "fix_drag_stf.h"

#include "atom.h"
#include "compute.h"
#include "error.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <cstring>
#include <mpi.h>

using namespace LAMMPS_NS;
using namespace FixConst;

static constexpr double PI = 3.14159265358979323846;
static const char *const COMPONENT[FixDragSTF::NCOMP] = {"ux", "uy", "uz", "wx", "wy", "wz"};

/* ----------------------------------------------------------------------
   fix ID group drag/stf eta ux uy uz wx wy wz
------------------------------------------------------------------------- */

FixDragSTF::FixDragSTF(LAMMPS *lmp, int narg, char **arg)
    : Fix(lmp, narg, arg), eta(0.0), maxatom(0), flow(nullptr), applied(nullptr), sums_done(0)
{
  if (narg != 4 + NCOMP)
    error->all(FLERR,
               "Illegal fix drag/stf command: expected 'fix ID group drag/stf eta ux uy uz wx wy "
               "wz', got {} argument(s) after the style",
               narg - 3);
  if (!atom->radius_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, "Fix drag/stf requires atom attributes radius, omega and torque (e.g. "
                      "atom_style sphere)");

  eta = utils::numeric(FLERR, arg[3], false, lmp);
  if (eta < 0.0)
    error->all(FLERR, "Illegal fix drag/stf command: viscosity eta = {} is negative", eta);

  for (int k = 0; k < NCOMP; k++) {
    value[k] = 0.0;
    varindex[k] = -1;
    const char *word = arg[4 + k];
    if (utils::strmatch(word, "^v_")) {
      varname[k] = word + 2;
      style[k] = EQUAL; // resolved to EQUAL or ATOM in init()
    } else {
      value[k] = utils::numeric(FLERR, word, false, lmp);
      style[k] = CONSTANT;
    }
  }

  vector_flag = 1;
  size_vector = NCOMP;
  global_freq = 1;
  extvector = 1;
  peratom_flag = 1;
  size_peratom_cols = NCOMP;
  peratom_freq = 1;
  dynamic_group_allow = 1;
  for (double &s : sums) s = 0.0;
  for (double &s : sums_all) s = 0.0;
  grow();
}

/* ---------------------------------------------------------------------- */

FixDragSTF::~FixDragSTF()
{
  memory->destroy(flow);
  memory->destroy(applied);
}

/* ---------------------------------------------------------------------- */

int FixDragSTF::setmask()
{
  return POST_FORCE;
}

/* ----------------------------------------------------------------------
   resolve the variables (they may be defined after the fix command)
------------------------------------------------------------------------- */

void FixDragSTF::init()
{
  for (int k = 0; k < NCOMP; k++) {
    if (varname[k].empty()) continue;
    varindex[k] = input->variable->find(varname[k].c_str());
    if (varindex[k] < 0)
      error->all(FLERR, "Fix drag/stf: variable '{}' for {} does not exist", varname[k],
                 COMPONENT[k]);
    if (input->variable->equalstyle(varindex[k]))
      style[k] = EQUAL;
    else if (input->variable->atomstyle(varindex[k]))
      style[k] = ATOM;
    else
      error->all(FLERR, "Fix drag/stf: variable '{}' for {} is neither equal- nor atom-style",
                 varname[k], COMPONENT[k]);
  }
}

/* ---------------------------------------------------------------------- */

void FixDragSTF::setup(int vflag)
{
  post_force(vflag);
}

/* ---------------------------------------------------------------------- */

void FixDragSTF::grow()
{
  maxatom = atom->nmax;
  memory->destroy(flow);
  memory->destroy(applied);
  memory->create(flow, maxatom, NCOMP, "drag/stf:flow");
  memory->create(applied, maxatom, NCOMP, "drag/stf:applied");
  array_atom = applied;
}

/* ----------------------------------------------------------------------
   schedule for step next the computes the variables invoked (and only those):
   Modify::addstep_compute schedules every compute that stores its steps (pressure,
   stress/atom, pe), whether a variable used it or not, so calling it on every step
   made every pair style tally energy and per-atom virial on every step
------------------------------------------------------------------------- */

void FixDragSTF::schedule_invoked_computes(bigint next)
{
  for (Compute *c : modify->get_compute_list())
    if (c->timeflag && c->invoked_flag) c->addstep(next);
}

/* ---------------------------------------------------------------------- */

void FixDragSTF::post_force(int /*vflag*/)
{
  if (atom->nmax > maxatom) grow();
  const int nlocal = atom->nlocal;
  const int *const mask = atom->mask;
  const double *const radius = atom->radius;
  double **v = atom->v;
  double **omega = atom->omega;
  double **f = atom->f;
  double **torque = atom->torque;

  // the fluid velocity and spin at every local atom of the group
  bool any_variable = false;
  for (int k = 0; k < NCOMP; k++) {
    if (style[k] == CONSTANT) continue;
    if (!any_variable) modify->clearstep_compute();
    any_variable = true;
    if (style[k] == EQUAL) {
      value[k] = input->variable->compute_equal(varindex[k]);
    } else if (nlocal > 0) {
      input->variable->compute_atom(varindex[k], igroup, &flow[0][k], NCOMP, 0);
    }
  }
  if (any_variable) schedule_invoked_computes(update->ntimestep + 1);

  for (double &s : sums) s = 0.0;
  sums_done = 0;
  const double ctrans = 6.0 * PI * eta;
  const double crot = 8.0 * PI * eta;
  for (int i = 0; i < nlocal; i++) {
    double *const out = applied[i];
    if (!(mask[i] & groupbit)) {
      for (int k = 0; k < NCOMP; k++) out[k] = 0.0;
      continue;
    }
    double uw[NCOMP];
    for (int k = 0; k < NCOMP; k++) uw[k] = (style[k] == ATOM) ? flow[i][k] : value[k];
    const double a = radius[i];
    const double gt = ctrans * a;       // 6 pi eta a
    const double gr = crot * a * a * a; // 8 pi eta a^3
    for (int d = 0; d < 3; d++) {
      out[d] = -gt * (v[i][d] - uw[d]);
      out[3 + d] = -gr * (omega[i][d] - uw[3 + d]);
      f[i][d] += out[d];
      torque[i][d] += out[3 + d];
    }
    for (int k = 0; k < NCOMP; k++) sums[k] += out[k];
  }
}

/* ----------------------------------------------------------------------
   total drag force (1-3) and torque (4-6) on the group, applied on the last step
------------------------------------------------------------------------- */

double FixDragSTF::compute_vector(int n)
{
  if (!sums_done) {
    MPI_Allreduce(sums, sums_all, NCOMP, MPI_DOUBLE, MPI_SUM, world);
    sums_done = 1;
  }
  return sums_all[n];
}

/* ---------------------------------------------------------------------- */

double FixDragSTF::memory_usage()
{
  return 2.0 * maxatom * NCOMP * sizeof(double);
}
