//! main() of test_mpi: starts the process group (parallel::Session), runs the
//! tests on every process (output from rank 0 only) and fails on every
//! process when a test failed on any.
#include <gtest/gtest.h>

#include "mpi_test_util.hpp"

namespace virial::parallel::test {

const Communicator& world(const Communicator* set) {
  static const Communicator* comm = nullptr;  // test harness only: set once in main
  if (set) comm = set;
  return *comm;
}

}  // namespace virial::parallel::test

int main(int argc, char** argv) {
  virial::parallel::Session session(argc, argv);
  const virial::parallel::Communicator comm = session.world();
  virial::parallel::test::world(&comm);
  ::testing::InitGoogleTest(&argc, argv);
  if (!comm.is_root()) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());
  }
  const int local = RUN_ALL_TESTS();
  const auto failed = comm.allreduce(std::uint64_t(local != 0), virial::parallel::Op::Max);
  if (comm.is_root() && failed && local == 0)
    std::printf("[  FAILED  ] on another process (run it alone to see)\n");
  return failed ? 1 : 0;
}
