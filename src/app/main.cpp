//! virial: SPH + self-gravity. Entry point: subcommands (INTERFACE.md).
#include <iostream>

int main() {
  std::cout << "virial: under construction\n";
  return 0;
}
