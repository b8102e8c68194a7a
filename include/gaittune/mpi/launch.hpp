// Whether this process was started by an MPI launcher, from the environment alone: the command line needs to know
// in every build (a build without MPI refuses `mpirun -np K`, whose K copies would each run the whole study), and
// a plain run must never initialize MPI.
#pragma once

#include <algorithm>
#include <cstdlib>
#include <string>

namespace gaittune::mpi {

class Session;  // mpi_farm.hpp (MPI builds only)

// The world size the launcher announced; 0: not started by one. Open MPI's mpirun sets OMPI_COMM_WORLD_SIZE, a
// PMI-2 launcher PMI_SIZE; srun with PMIx sets PMIX_RANK per task and SLURM_NTASKS (not trusted alone: a batch
// script has it outside srun too).
inline int launchedSize() {
  auto num = [](const char* name) {
    const char* v = std::getenv(name);
    return v && *v ? std::atoi(v) : 0;
  };
  if (const int n = num("OMPI_COMM_WORLD_SIZE")) return n;
  if (const int n = num("PMI_SIZE")) return n;
  if (std::getenv("PMIX_RANK")) return std::max(1, num("SLURM_NTASKS"));
  return 0;
}

}  // namespace gaittune::mpi
