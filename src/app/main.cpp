//! virial: SPH + self-gravity. Entry point: parses the subcommand and maps
//! failures to exit codes (docs/interface.md §2: 0 ok, 1 runtime failure, 2 bad input,
//! 3 stopped by a signal with a checkpoint).
#include <malloc.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string_view>

#include "app/commands.hpp"
#include "core/errors.hpp"
#include "parallel/communicator.hpp"

namespace {
//! How long a failing process waits for the others to fail too before it
//! ends them (Session::all_failing): an error agreed collectively reaches
//! every process within milliseconds of the first.
constexpr double kFailureAgreementSeconds = 3.0;

//! Prints the error and ends the process without the library exit handlers:
//! after a failed write (disk full) libhdf5 1.10 can crash while closing the
//! half-written file at exit. Our own files are closed by then (RAII).
//! Several processes: when every process failed (an error agreed on by all,
//! or the same bad input), process 0 prints it and each exits with `status`;
//! when this one failed alone, the others wait for it in their next
//! collective call, so it prints its message and ends them all (MPI_Abort
//! with `status`).
int fail(const virial::parallel::Session& session, int status, const char* kind,
         const std::exception& e) {
  const virial::parallel::Communicator world = session.world();
  const bool together = world.size() == 1 || session.all_failing(kFailureAgreementSeconds);
  if (!together || world.is_root())
    std::cerr << "virial: " << kind << ": " << e.what() << std::endl;
  std::fflush(stdout);
  if (!together) world.abort(status);
  std::_Exit(status);
}

//! glibc's allocator by default hands large freed blocks back to the system
//! and maps fresh pages for the next ones: the work stores and the locally
//! essential tree, rebuilt at every bin step, then page-fault their way in
//! again (Evrard 1e5 on 2 processes: 1.6e5 minor faults and 0.6-1 s of
//! system time on one process, against 2e4 with this; docs/benchmarks.md).
//! Blocks up to 32 MB (glibc's upper limit) come from the heap and up to
//! 1 GB of freed heap is kept for reuse; the peak memory is unchanged.
void keep_freed_memory() {
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
}
}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory();
  // A file-size limit (ulimit -f) or quota should fail a write with EFBIG, which
  // the I/O layer reports and recovers from, not kill the process mid-write.
  std::signal(SIGXFSZ, SIG_IGN);
  // MPI only when a launcher started us (mpirun -np P virial run ...): a
  // plain call is one process without MPI's start-up (docs/notes/parallel.md).
  virial::parallel::Session session(argc, argv, virial::parallel::Session::Start::WhenLaunched);
  const virial::parallel::Communicator world = session.world();
  if (world.size() > 1 && (argc < 2 || (std::string_view(argv[1]) != "run" &&
                                        std::string_view(argv[1]) != "restart"))) {
    if (world.is_root())
      std::cerr << "virial: error: only `virial run` and `virial restart` work on several "
                   "processes (this is one of "
                << world.size() << "); run other commands without mpirun" << std::endl;
    return 2;
  }
  CLI::App root{"virial: smoothed particle hydrodynamics with self-gravity"};
  root.require_subcommand(1);
  root.set_version_flag("--version", "virial 0.1.0");
  virial::app::add_ic_command(root);
  int run_status = 0;  // 0, or driver::kStoppedBySignal
  virial::app::add_run_command(root, world, run_status);
  virial::app::add_restart_command(root, world, run_status);
  virial::app::add_forces_command(root);
  virial::app::add_info_command(root);
  virial::app::add_render_command(root);
  virial::app::add_fof_command(root);
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const virial::InputError& e) {
    return fail(session, 2, "error", e);
  } catch (const std::exception& e) {  // RuntimeFailure and anything unexpected
    return fail(session, 1, "failed", e);
  }
  return run_status;
}
