// The command table (src/app/command_line.h) and the options several commands share (src/app/shared_options.h):
// every command has a name and a one-line description, is declared in the table's order, answers --help with
// exit 0 and a bad option with exit 2; each shared option has one help text everywhere; parsed values reach the
// command that is chosen. Parsing only: no command runs.
#include "app/command_line.h"

#include <gtest/gtest.h>

#include <iostream>
#include <set>
#include <sstream>

namespace debrisbox {
namespace {

const std::string kScene = std::string(DEBRISBOX_SOURCE_DIR) + "/scenes/compaction.json";
const std::string kFolder = std::string(DEBRISBOX_SOURCE_DIR) + "/scenes";

// The program's command line, declared afresh (an App parses once).
struct Program {
  CommandLineValues values;
  CLI::App app;
  Program() { declare_command_line(app, values); }

  std::optional<int> parse(const std::vector<std::string>& args) {
    std::vector<const char*> argv{"debrisbox"};
    for (const std::string& a : args) argv.push_back(a.c_str());
    return parse_command_line(app, static_cast<int>(argv.size()), argv.data());
  }
};

// What is written to `stream` while it lives.
class Captured {
 public:
  explicit Captured(std::ostream& stream) : stream_(stream), old_(stream.rdbuf(text_.rdbuf())) {}
  ~Captured() { stream_.rdbuf(old_); }
  std::string text() const { return text_.str(); }

 private:
  std::ostream& stream_;
  std::ostringstream text_;
  std::streambuf* old_;
};

// The program's own App (the run's options) and each subcommand's, as declared.
std::vector<const CLI::App*> every_command(const CLI::App& app) {
  std::vector<const CLI::App*> all{&app};
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) all.push_back(sub);
  return all;
}

// Each option called `name` on any command, with its command's name ("" for the run).
std::vector<std::pair<std::string, const CLI::Option*>> options_named(const CLI::App& app, const std::string& name) {
  std::vector<std::pair<std::string, const CLI::Option*>> found;
  for (const CLI::App* command : every_command(app)) {
    for (const CLI::Option* o : command->get_options()) {
      if (o->check_name(name)) found.emplace_back(command == &app ? "" : command->get_name(), o);
    }
  }
  return found;
}

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

TEST(CommandLine, EveryCommandHasANameAndAOneLineDescription) {
  std::set<std::string> names;
  for (const Command& c : subcommands()) {
    SCOPED_TRACE(c.name);
    ASSERT_NE(c.name, nullptr);
    EXPECT_FALSE(std::string(c.name).empty());
    EXPECT_TRUE(names.insert(c.name).second) << "two commands named " << c.name;
    ASSERT_NE(c.description, nullptr);
    const std::string description = c.description;
    EXPECT_GE(description.size(), 20u);
    EXPECT_EQ(description.find('\n'), std::string::npos);
    EXPECT_NE(c.declare, nullptr);
    EXPECT_NE(c.run, nullptr);
  }
  EXPECT_EQ(names, (std::set<std::string>{"check", "bench", "compare", "report", "export", "render", "sweep", "verify", "calibrate"}));
  EXPECT_STREQ(run_scene_command().name, "");
  EXPECT_GE(std::string(run_scene_command().description).size(), 20u);
}

TEST(CommandLine, TheProgramDeclaresTheTableInItsOrder) {
  Program p;
  const std::vector<const CLI::App*> declared = every_command(p.app);
  ASSERT_EQ(declared.size(), subcommands().size() + 1);
  for (std::size_t i = 0; i < subcommands().size(); ++i) {
    EXPECT_EQ(declared[i + 1]->get_name(), subcommands()[i].name);
    EXPECT_EQ(declared[i + 1]->get_description(), subcommands()[i].description);
  }
}

TEST(CommandLine, HelpOfTheProgramListsEveryCommandAndExitsZero) {
  Program p;
  Captured out(std::cout);
  EXPECT_EQ(p.parse({"--help"}), 0);
  const std::string help = out.text();
  EXPECT_NE(help.find("Usage:"), std::string::npos);
  EXPECT_NE(help.find("distinct element simulation"), std::string::npos);
  for (const Command& c : subcommands()) {
    EXPECT_NE(help.find(std::string(c.name) + " "), std::string::npos) << c.name;
    EXPECT_NE(help.find(c.description), std::string::npos) << c.name;
  }
}

TEST(CommandLine, HelpOfEachCommandShowsItsDescriptionAndExitsZero) {
  for (const Command& c : subcommands()) {
    SCOPED_TRACE(c.name);
    Program p;
    Captured out(std::cout);
    EXPECT_EQ(p.parse({c.name, "--help"}), 0);
    const std::string help = out.text();
    EXPECT_EQ(help.rfind(c.description, 0), 0u) << help;
    EXPECT_NE(help.find(std::string(" ") + c.name + " [OPTIONS]"), std::string::npos) << help;
  }
}

TEST(CommandLine, AnUnknownOptionExitsTwoWithCli11sMessage) {
  for (const Command& c : subcommands()) {
    SCOPED_TRACE(c.name);
    Program p;
    Captured err(std::cerr);
    EXPECT_EQ(p.parse({c.name, "--no-such-option"}), 2);
    EXPECT_NE(err.text().find("Run with --help for more information."), std::string::npos) << err.text();
  }
  Program p;
  Captured err(std::cerr);
  EXPECT_EQ(p.parse({"bench", "--no-such-option"}), 2);
  EXPECT_EQ(err.text(), "The following argument was not expected: --no-such-option\nRun with --help for more information.\n");
}

TEST(CommandLine, VersionExitsZero) {
  Program p;
  Captured out(std::cout);
  EXPECT_EQ(p.parse({"--version"}), 0);
  EXPECT_EQ(out.text().rfind("debrisbox ", 0), 0u) << out.text();
}

// Each shared option is found on exactly the commands that take it, with the one help text (a format of export
// prefixes its own), so that no command declares it by hand.
TEST(CommandLine, SharedOptionsHaveOneHelpTextEverywhere) {
  Program p;
  using Where = std::multiset<std::string>;
  const auto commands_of = [&](const std::string& name) {
    Where where;
    for (const auto& [command, option] : options_named(p.app, name)) where.insert(command);
    return where;
  };
  EXPECT_EQ(commands_of("--cache"), (Where{"", "calibrate", "export", "sweep", "verify"}));
  for (const auto& [command, option] : options_named(p.app, "--cache")) {
    EXPECT_TRUE(ends_with(option->get_description(), "folder for cached prerequisite states (default out/.cache/)"))
        << command << ": " << option->get_description();
  }
  EXPECT_EQ(commands_of("--set"), (Where{"", "check", "export", "sweep"}));
  for (const auto& [command, option] : options_named(p.app, "--set")) {
    if (command == "sweep") continue;  // a list of values per override, not an override (declare_sweep)
    EXPECT_TRUE(ends_with(option->get_description(), "override a scene value: /json/pointer=value, or "
                                                     "SCENE:/json/pointer=value for the scene of the chain named "
                                                     "SCENE (repeatable)"))
        << command << ": " << option->get_description();
  }
  EXPECT_EQ(commands_of("--jobs"), (Where{"calibrate", "sweep", "verify"}));
  for (const auto& [command, option] : options_named(p.app, "--jobs")) {
    EXPECT_EQ(option->get_description(), "runs at once (default: one per core)") << command;
  }
  EXPECT_EQ(commands_of("-o"), (Where{"", "calibrate", "export", "render", "sweep", "verify"}));
  for (const auto& [command, option] : options_named(p.app, "-o")) {
    EXPECT_TRUE(option->check_name("--output")) << command;
    EXPECT_NE(option->get_description().find(" (default "), std::string::npos) << command;
  }
  EXPECT_EQ(commands_of("-q"), (Where{"", "calibrate", "sweep", "verify"}));
  for (const auto& [command, option] : options_named(p.app, "-q")) EXPECT_TRUE(option->check_name("--quiet")) << command;
  EXPECT_EQ(commands_of("--no-render"), (Where{"", "calibrate", "sweep"}));
}

TEST(CommandLine, TheRunIsChosenWithoutASubcommandAndGetsItsValues) {
  Program p;
  ASSERT_EQ(p.parse({kScene, "--set", "/time/end=1", "-o", "there", "--cache", "cached", "-q", "--no-render",
                     "--until", "0.5"}),
            std::nullopt);
  EXPECT_EQ(&chosen_command(p.app), &run_scene_command());
  EXPECT_EQ(p.values.run.scene_file, kScene);
  EXPECT_EQ(p.values.run_sets, (std::vector<std::string>{"/time/end=1"}));
  EXPECT_EQ(p.values.run.output_dir, "there");
  EXPECT_EQ(p.values.run.cache_dir, "cached");
  EXPECT_TRUE(p.values.run.quiet);
  EXPECT_TRUE(p.values.run.no_render);
  ASSERT_TRUE(p.values.run.until.has_value());
  EXPECT_DOUBLE_EQ(*p.values.run.until, 0.5);
}

TEST(CommandLine, SweepAndVerifyGetJobsAndSeedsOnlyWhenGiven) {
  Program sweep;
  ASSERT_EQ(sweep.parse({"sweep", kScene, "--set", "/a=1,2", "--seeds", "2", "--jobs", "3", "--no-render"}),
            std::nullopt);
  EXPECT_STREQ(chosen_command(sweep.app).name, "sweep");
  EXPECT_EQ(sweep.values.sweep.sets, (std::vector<std::string>{"/a=1,2"}));
  EXPECT_EQ(sweep.values.sweep.seeds, 2);
  EXPECT_EQ(sweep.values.sweep.jobs, std::optional<int>(3));
  EXPECT_TRUE(sweep.values.sweep.no_plots);
  EXPECT_FALSE(sweep.values.sweep.quiet);

  Program verify;
  ASSERT_EQ(verify.parse({"verify", "--quick", "--seeds", "5"}), std::nullopt);
  EXPECT_STREQ(chosen_command(verify.app).name, "verify");
  EXPECT_TRUE(verify.values.verify.quick);
  EXPECT_EQ(verify.values.verify.seeds, std::optional<int>(5));
  EXPECT_EQ(verify.values.verify.jobs, std::nullopt);
}

TEST(CommandLine, ExportKeepsTheLammpsOptionsBesideTheCsvOnes) {
  Program p;
  ASSERT_EQ(p.parse({"export", "lammps", kScene, "--set", "/time/end=2", "--cache", "c", "-o", "deck"}), std::nullopt);
  EXPECT_STREQ(chosen_command(p.app).name, "export");
  EXPECT_EQ(p.values.export_state.options.format, "lammps");
  EXPECT_EQ(p.values.export_state.options.source, kScene);
  EXPECT_EQ(p.values.export_state.options.output, "deck");
  EXPECT_EQ(p.values.export_state.sets, (std::vector<std::string>{"/time/end=2"}));
  EXPECT_EQ(p.values.export_state.cache_dir, "c");
}

TEST(CommandLine, CompareKeepsItsDefaultIntervalUnlessGiven) {
  Program p;
  ASSERT_EQ(p.parse({"compare", kFolder, kFolder}), std::nullopt);
  EXPECT_STREQ(chosen_command(p.app).name, "compare");
  EXPECT_DOUBLE_EQ(p.values.compare.every, 2.0);
  Program q;
  ASSERT_EQ(q.parse({"compare", kFolder, kFolder, "--every", "0.5"}), std::nullopt);
  EXPECT_DOUBLE_EQ(q.values.compare.every, 0.5);
}

TEST(CommandLine, NothingAskedPrintsTheHelpToStderrAndExitsTwo) {
  Program p;
  ASSERT_EQ(p.parse({}), std::nullopt);
  Captured err(std::cerr);
  EXPECT_EQ(run_command_line(p.app, p.values), 2);
  EXPECT_NE(err.text().find("Usage:"), std::string::npos);
  EXPECT_NE(err.text().find("Subcommands:"), std::string::npos);
}

}  // namespace
}  // namespace debrisbox
