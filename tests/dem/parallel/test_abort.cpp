// An exception on one rank inside communicating work must end the whole job with the rank and
// the particle in the message, not leave the other ranks waiting. Run with 2 ranks; ctest
// expects "chute: rank 1: ... particle 42" on stderr and a non-hanging exit.

#include "core/errors.h"
#include "dem/parallel/communicator.h"

int main(int argc, char** argv) {
  chute::dem::parallel::MpiEnvironment mpi(argc, argv);
  const auto comm = chute::dem::parallel::Communicator::world();
  const int failing = comm.size() > 1 ? 1 : 0;
  comm.abort_on_error([&] {
    if (comm.rank() == failing)
      throw chute::InternalError("particle 42 has a non-finite position");
    comm.barrier(); // the others wait here for the failing rank, which never comes
  });
  return 0;
}
