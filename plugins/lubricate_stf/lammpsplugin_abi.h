/* -*- c++ -*- ----------------------------------------------------------------
   Minimal declaration of the LAMMPS plugin ABI (the PLUGIN package's
   lammpsplugin.h is not shipped with the PyPI wheel).  The layout follows the
   documented lammpsplugin_t struct of the LAMMPS "Writing plugins" guide.

   SPDX-License-Identifier: GPL-2.0-or-later
------------------------------------------------------------------------- */

#ifndef LMP_LUBRICATE_STF_PLUGIN_ABI_H
#define LMP_LUBRICATE_STF_PLUGIN_ABI_H

extern "C" {
typedef void *(lammpsplugin_factory1)(void *);
typedef void *(lammpsplugin_factory2)(void *, int, char **);

typedef struct {
  const char *version;
  const char *style;
  const char *name;
  const char *info;
  const char *author;
  union {
    lammpsplugin_factory1 *v1;
    lammpsplugin_factory2 *v2;
  } creator;
  void *handle;
} lammpsplugin_t;

typedef void (*lammpsplugin_regfunc)(lammpsplugin_t *, void *);
typedef void (*lammpsplugin_initfunc)(void *, void *, void *);

void lammpsplugin_init(void *lmp, void *handle, void *regfunc);
}

#endif
