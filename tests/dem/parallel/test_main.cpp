// doctest main for the MPI tests: every rank runs every case in the same order (the cases call
// collectives). Rank 0 prints the normal report, the other ranks only their failures; the exit
// code is non-zero on every rank if a case failed on any.

#define DOCTEST_CONFIG_IMPLEMENT
#include "parallel_test_support.h"

#include <doctest/doctest.h>

#include <memory>

namespace {
std::unique_ptr<chute::dem::parallel::Communicator> world;
}

namespace chute::dem::parallel::test {
const Communicator& comm() {
  return *world;
}
} // namespace chute::dem::parallel::test

int main(int argc, char** argv) {
  chute::dem::parallel::MpiEnvironment mpi(argc, argv);
  world = std::make_unique<chute::dem::parallel::Communicator>(
      chute::dem::parallel::Communicator::world());
  doctest::Context context(argc, argv);
  if (world->rank() != 0) {
    context.setOption("minimal", true);
    context.setOption("no-colors", true);
  }
  const int result = context.run();
  const bool failed = world->any(result != 0);
  world.reset();
  return failed ? 1 : 0;
}
