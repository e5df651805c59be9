/* -*- c++ -*- ----------------------------------------------------------------
   Fix drag/stf: one-body Stokes drag and rotlet of each sphere relative to an
   imposed fluid velocity u_inf and fluid spin W_inf (half the vorticity), part of
   the lubricate/stf plugin of the stf-workflow project.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_FIX_DRAG_STF_H
#define LMP_FIX_DRAG_STF_H

#include "fix.h"

#include <string>

namespace LAMMPS_NS
{

class FixDragSTF : public Fix
{
 public:
  FixDragSTF(class LAMMPS *, int, char **);
  ~FixDragSTF() override;

  int setmask() override;
  void init() override;
  void setup(int) override;
  void post_force(int) override;
  double compute_vector(int) override;
  double memory_usage() override;

  static constexpr int NCOMP = 6; // ux uy uz wx wy wz, and Fx Fy Fz Tx Ty Tz

 protected:
  enum { CONSTANT = 0, EQUAL = 1, ATOM = 2 };
  double eta;
  double value[NCOMP]; // constant values, or the last equal-style values
  int style[NCOMP];    // CONSTANT, EQUAL or ATOM
  int varindex[NCOMP]; // index of the variable (EQUAL, ATOM)
  std::string varname[NCOMP];

  int maxatom;
  double **flow;    // per-atom u_inf, W_inf of atom-style components (nmax x 6)
  double **applied; // per-atom drag force and torque (nmax x 6), the per-atom output
  double sums[NCOMP], sums_all[NCOMP];
  int sums_done; // 1 once sums_all holds the reduction of the current sums

  void grow();
  void schedule_invoked_computes(bigint next);
};

} // namespace LAMMPS_NS

#endif
