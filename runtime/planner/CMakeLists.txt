# The planner core: the NLP (classical and safe discretisation), the Ipopt adapter,
# certification and verification, and `safeplan plan`'s driver. Ipopt 3.11 has no CMake
# config: pkg-config `ipopt` (headers under coin/).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Threads REQUIRED)

add_library(safemotion_planner
  boundary.cpp
  evaluation_threads.cpp
  nlp.cpp
  joined_nlp.cpp
  setup.cpp
  initial_guess.cpp
  dense_bfgs.cpp
  kkt_factor.cpp
  ma27_interface.cpp
  ipopt_solver.cpp
  certify.cpp
  continuity.cpp
  walk.cpp
  step_pair.cpp
  integrity.cpp
  plan.cpp
  step_figures.cpp
  summary.cpp
)
target_link_libraries(safemotion_planner PUBLIC safemotion_runtime Threads::Threads
                      PRIVATE PkgConfig::IPOPT)
