/* -*- c++ -*- ----------------------------------------------------------------
   Fix overlap/stf: stops the run with an error when the largest overlap of a
   compute overlap/stf exceeds a bound, checked on every step; part of the
   lubricate/stf plugin of the stf-workflow project.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_FIX_OVERLAP_STF_H
#define LMP_FIX_OVERLAP_STF_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS
{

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
