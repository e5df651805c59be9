/* ----------------------------------------------------------------------
   Registration of pair style lubricate/stf, fix drag/stf, compute overlap/stf and fix
   overlap/stf as a LAMMPS plugin.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#include "lammpsplugin_abi.h"

#include "fix_drag_stf.h"
#include "lammps.h"
#include "overlap_stf.h"
#include "pair_lubricate_stf.h"

using namespace LAMMPS_NS;

namespace
{

Pair *lubricate_stf_creator(LAMMPS *lmp)
{
  return new PairLubricateSTF(lmp);
}

template <class T> T *style_creator(LAMMPS *lmp, int argc, char **argv)
{
  return new T(lmp, argc, argv);
}

// the fix and compute styles: all made by a (LAMMPS *, int, char **) constructor
struct Style {
  const char *style;
  const char *name;
  const char *info;
  lammpsplugin_factory2 *creator;
};

const Style STYLES[] = {
    {"fix", "drag/stf",
     "Stokes drag and rotlet of each sphere relative to an imposed flow and spin",
     (lammpsplugin_factory2 *)&style_creator<FixDragSTF>},
    {"compute", "overlap/stf", "Largest overlap of any two spheres (every step it is invoked)",
     (lammpsplugin_factory2 *)&style_creator<ComputeOverlapSTF>},
    {"fix", "overlap/stf",
     "Stops the run when the largest overlap of a compute overlap/stf exceeds a bound",
     (lammpsplugin_factory2 *)&style_creator<FixOverlapSTF>},
};

} // namespace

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

  for (const Style &s : STYLES) {
    plugin.style = s.style;
    plugin.name = s.name;
    plugin.info = s.info;
    plugin.creator.v2 = s.creator;
    (*register_plugin)(&plugin, lmp);
  }
}
