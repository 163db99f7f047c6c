//! virial: SPH + self-gravity. Entry point: parses the subcommand and maps
//! failures to exit codes (INTERFACE.md: 0 ok, 1 runtime failure, 2 bad input).
#include <exception>
#include <iostream>

#include "app/commands.hpp"
#include "core/errors.hpp"

int main(int argc, char** argv) {
  CLI::App root{"virial: smoothed particle hydrodynamics with self-gravity"};
  root.require_subcommand(1);
  root.set_version_flag("--version", "virial 0.1.0");
  virial::app::add_ic_command(root);
  virial::app::add_run_command(root);
  virial::app::add_restart_command(root);
  virial::app::add_forces_command(root);
  virial::app::add_info_command(root);
  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? 0 : 2;
  } catch (const virial::InputError& e) {
    std::cerr << "virial: error: " << e.what() << "\n";
    return 2;
  } catch (const virial::RuntimeFailure& e) {
    std::cerr << "virial: failed: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "virial: failed: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
