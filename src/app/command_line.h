// The command line of debrisbox: one table of its commands, each a name, a one-line description, the function
// that declares its options and the function that runs it. main.cpp declares the table on a CLI::App, parses and
// runs the command given; the unit tests check every entry. A bash completion or a man page is to be made from
// here too: declare_command_line builds the whole App, and walking it gives every command in the table's order
// (get_subcommands with a filter that keeps all), each with its options' names, help texts and types
// (get_options(), get_description(), get_type_name()); help2man reads `debrisbox --help`, which lists the table.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/bench/bench.h"
#include "app/calibrate/calibrate_command.h"
#include "app/export/export_command.h"
#include "app/render/render_run.h"
#include "app/run/run_scene.h"
#include "app/sweep/sweep_command.h"
#include "app/verify/verify_command.h"

namespace debrisbox {

// `debrisbox check SCENE`: what check_command takes, as the command line gives it.
struct CheckValues {
  std::string scene_file;
  std::vector<std::string> sets;  // --set, read into overrides when the command runs
  std::string verify_dir;         // empty: out/verify
};

// `debrisbox compare RUN_A RUN_B`.
struct CompareValues {
  std::string run_a, run_b;
  double every = 2.0;  // s, the interval of the velocity table
};

// `debrisbox export csv|lammps SOURCE`: csv takes `options`; lammps takes the source as its scene, the output,
// and the two options only it has.
struct ExportValues {
  ExportOptions options;
  std::vector<std::string> sets;  // lammps: --set
  std::string cache_dir;          // lammps: empty, out/.cache
};

// Everything the command line fills, for every command. The --set texts stay text until the command runs, so
// that a malformed one is refused by the program (exit 2, "error: ..."), as a bad scene value is.
struct CommandLineValues {
  RunOptions run;
  std::vector<std::string> run_sets;
  CheckValues check;
  BenchOptions bench;
  CompareValues compare;
  std::string report_dir;
  ExportValues export_state;
  RenderOptions render;
  SweepOptions sweep;
  VerifyOptions verify;
  CalibrateOptions calibrate;
};

struct Command {
  const char* name;         // the subcommand; empty for the run, which is the program's own (`debrisbox SCENE`)
  const char* description;  // one line: --help's list of commands, a completion's hint, the man page
  void (*declare)(CLI::App& command, CommandLineValues& values);  // its options and positionals, bound to values
  int (*run)(CommandLineValues& values);                          // its exit status
};

// `debrisbox SCENE.json [OPTIONS]`: the command that runs when no subcommand is named.
const Command& run_scene_command();

// The subcommands, in the order --help lists them.
std::span<const Command> subcommands();

// Declares the program on `app` (its description, --version, the run's options) and each subcommand of the
// table, all bound to `values`, which must outlive `app`.
void declare_command_line(CLI::App& app, CommandLineValues& values);

// Parses the arguments into the values `app` is bound to. The exit status when the parse ends the program: 0
// after --help or --version (printed to stdout), 2 after a bad argument (CLI11's message on stderr); nullopt when
// a command is to run.
std::optional<int> parse_command_line(CLI::App& app, int argc, const char* const* argv);

// The command a parsed `app` names: the subcommand given, else the run.
const Command& chosen_command(const CLI::App& app);

// Runs the chosen command and returns its exit status: 2 with the program's help on stderr when nothing was
// asked (no subcommand and no scene); a SceneError escaping the command exits 2 and any other exception 1, each
// with "error: " and its message on stderr.
int run_command_line(const CLI::App& app, CommandLineValues& values);

}  // namespace debrisbox
