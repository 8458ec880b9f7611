# `safeplan multistart` and `safeplan sweep`: worker processes (and MPI ranks), the resumable
# results CSV, progress, the repeatability summary and the motion library (docs/MULTISTART.md,
# docs/MPI.md).
add_library(safemotion_multistart
  run_record.cpp
  results_file.cpp
  job_reply.cpp
  worker_pool.cpp
  progress.cpp
  summary.cpp
  multistart.cpp
  sweep_grid.cpp
  sweep_library.cpp
  sweep.cpp
)
target_link_libraries(safemotion_multistart PUBLIC safemotion_planner)

# MPI is optional (Debian's libopenmpi-dev): without it, --mpi says how to get it. Configure with
# -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON to build without it although it is installed.
find_package(MPI COMPONENTS C)
if(MPI_C_FOUND)
  target_sources(safemotion_multistart PRIVATE mpi_world.cpp)
  # Installed, the library names Open MPI's by its path: FindMPI's imported target would need
  # the C language enabled in every project that links the package (docs/AOT.md).
  target_link_libraries(safemotion_multistart PRIVATE $<BUILD_INTERFACE:MPI::MPI_C>
                        $<INSTALL_INTERFACE:${MPI_C_LIBRARIES}>)
else()
  target_sources(safemotion_multistart PRIVATE mpi_world_unavailable.cpp)
endif()
set(SAFEMOTION_HAVE_MPI ${MPI_C_FOUND} CACHE INTERNAL "whether safeplan --mpi works")
