// Ipopt's MA27 interface, served by kkt_factor.hpp instead of HSL's MA27: Ipopt 3.11 loads the
// Harwell routines through function pointers (HSLLoader.h's LSL_setMA27), so a program can give
// its own. Ipopt's Ma27TSolverInterface then drives the factorisation (workspace sizes, the
// inertia check, the pivot tolerance it raises when a solve is inaccurate) exactly as with MA27.
#pragma once

namespace safemotion::planner {

/// Installs the routines (once per process); ipopt_options selects them with
/// linear_solver = ma27 and linear_system_scaling = none (MA27's usual MC19 scaling is HSL's).
void install_kkt_factor();

}  // namespace safemotion::planner
