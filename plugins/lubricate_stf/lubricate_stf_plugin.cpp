/* ----------------------------------------------------------------------
   Registration of pair style lubricate/stf, fix drag/stf, compute overlap/stf and fix
   overlap/stf as a LAMMPS plugin.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "lammpsplugin_abi.h"

#include "compute_overlap_stf.h"
#include "fix_drag_stf.h"
#include "fix_overlap_stf.h"
#include "lammps.h"
#include "pair_lubricate_stf.h"

using namespace LAMMPS_NS;

static Pair *lubricate_stf_creator(LAMMPS *lmp)
{
  return new PairLubricateSTF(lmp);
}

static Fix *drag_stf_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixDragSTF(lmp, argc, argv);
}

static Fix *overlap_bound_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new FixOverlapSTF(lmp, argc, argv);
}

static Compute *overlap_stf_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new ComputeOverlapSTF(lmp, argc, argv);
}

extern "C" void lammpsplugin_init(void *lmp, void *handle, void *regfunc)
{
  lammpsplugin_t plugin;
  auto register_plugin = (lammpsplugin_regfunc)regfunc;
  auto *instance = (LAMMPS *)lmp;

  plugin.version = (instance && instance->version) ? instance->version : "22 Jul 2025";
  plugin.style = "pair";
  plugin.name = "lubricate/stf";
  plugin.info = "Regularised pairwise lubrication (squeeze, optional log(1/h) shear) for "
                "polydisperse spheres";
  plugin.author = "stf-workflow plugin owner";
  plugin.creator.v1 = (lammpsplugin_factory1 *)&lubricate_stf_creator;
  plugin.handle = handle;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "drag/stf";
  plugin.info = "Stokes drag and rotlet of each sphere relative to an imposed flow and spin";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&drag_stf_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "compute";
  plugin.name = "overlap/stf";
  plugin.info = "Largest overlap of any two spheres (every step it is invoked)";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&overlap_stf_creator;
  (*register_plugin)(&plugin, lmp);

  plugin.style = "fix";
  plugin.name = "overlap/stf";
  plugin.info = "Stops the run when the largest overlap of a compute overlap/stf exceeds a bound";
  plugin.creator.v2 = (lammpsplugin_factory2 *)&overlap_bound_creator;
  (*register_plugin)(&plugin, lmp);
}
