/* -*- c++ -*- ----------------------------------------------------------------
   Compute overlap/stf: largest overlap a_i + a_j - r of any two spheres of the
   group now (scalar) and since the first invocation (vector element 2); fix
   overlap/stf: stops the run with an error when the largest overlap of a compute
   overlap/stf exceeds a bound, checked on every step. Part of the lubricate/stf
   plugin of the stf-workflow project.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_OVERLAP_STF_H
#define LMP_OVERLAP_STF_H

#include "compute.h"
#include "fix.h"

#include <string>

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

class FixOverlapSTF : public Fix
{
 public:
  FixOverlapSTF(class LAMMPS *, int, char **);

  int setmask() override;
  void init() override;
  void end_of_step() override;

 protected:
  std::string compute_id;
  class Compute *overlap; // the compute overlap/stf it reads
  double bound;           // largest tolerated overlap (distance units)
};

} // namespace LAMMPS_NS

#endif
