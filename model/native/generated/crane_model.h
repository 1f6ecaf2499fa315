/* Interface of the generated model code (crane_model.c, written by `python -m model.derivation`). */
#ifndef CRANE_MODEL_H
#define CRANE_MODEL_H
#include "lanes.h"
#define CRANE_N 18
void crane_mass_forcing(const double *q, const double *u, const double *p, double *out);
void crane_mass_forcing_lanes(const crane_vd *q, const crane_vd *u, const crane_vd *p,
                              crane_vd *out);
void crane_energy(const double *q, const double *u, const double *p, double *out);
void crane_dissipation(const double *q, const double *u, const double *p, double *out);
void crane_points(const double *q, const double *u, const double *p, double *out);
#endif
