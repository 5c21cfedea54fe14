// debrisbox: Distinct Element simulation of debris flows and dry rock avalanches on top of Box2D.
// The command table (app/command_line.h) declares every command on CLI11, which fills its options; one call runs it.
#include <CLI/CLI.hpp>

#include "app/command_line.h"

int main(int argc, char** argv) {
  using namespace debrisbox;
  CommandLineValues values;
  CLI::App app;
  declare_command_line(app, values);
  if (const std::optional<int> status = parse_command_line(app, argc, argv)) return *status;
  return run_command_line(app, values);
}
