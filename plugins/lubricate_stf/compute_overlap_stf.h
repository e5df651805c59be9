/* -*- c++ -*- ----------------------------------------------------------------
   Compute overlap/stf: largest overlap a_i + a_j - r of any two spheres of the
   group now (scalar) and since the first invocation (vector element 2), part of
   the lubricate/stf plugin of the stf-workflow project.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_COMPUTE_OVERLAP_STF_H
#define LMP_COMPUTE_OVERLAP_STF_H

#include "compute.h"

namespace LAMMPS_NS
{

class ComputeOverlapSTF : public Compute
{
 public:
  ComputeOverlapSTF(class LAMMPS *, int, char **);
  ~ComputeOverlapSTF() override;

  void init() override;
  void init_list(int, class NeighList *) override;
  double compute_scalar() override;
  void compute_vector() override;

 protected:
  class NeighList *list;
  double running_max; // largest overlap of all invocations so far
  double overlap_now();
};

} // namespace LAMMPS_NS

#endif
