// Ipopt's MA27 interface, served by kkt_factor.hpp instead of HSL's MA27: Ipopt 3.11 loads the
// Harwell routines through function pointers (HSLLoader.h's LSL_setMA27), so a program can give
// its own. Ipopt's Ma27TSolverInterface then drives the factorisation (workspace sizes, the
// inertia check, the pivot tolerance it raises when a solve is inaccurate) exactly as with MA27.
#pragma once

namespace safemotion::planner {

/// Installs the routines (once per process); ipopt_options selects them with
/// linear_solver = ma27 and linear_system_scaling = none (MA27's usual MC19 scaling is HSL's).
void install_kkt_factor();

/// The four routines as installed (MA27's arguments, Fortran integers being int), for tests that
/// drive them as Ipopt's Ma27TSolverInterface does.
struct Ma27Routines {
  void (*ma27id)(int* icntl, double* cntl);
  void (*ma27ad)(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw, int* ikeep,
                 int* iw1, int* nsteps, int* iflag, int* icntl, double* cntl, int* info,
                 double* ops);
  void (*ma27bd)(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw,
                 int* liw, int* ikeep, int* nsteps, int* maxfrt, int* iw1, int* icntl, double* cntl,
                 int* info);
  void (*ma27cd)(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt, double* rhs,
                 int* iw1, int* nsteps, int* icntl, double* cntl);
};
Ma27Routines ma27_routines();

}  // namespace safemotion::planner
