#include "app/shared_options.h"

namespace debrisbox {

namespace {

std::string scoped(std::string_view applies_to, std::string_view help) {
  return applies_to.empty() ? std::string(help) : std::string(applies_to) + ": " + std::string(help);
}

}  // namespace

void add_output_option(CLI::App& command, std::string& path, std::string_view what, std::string_view default_path) {
  command.add_option("-o,--output", path, std::string(what) + " (default " + std::string(default_path) + ")");
}

void add_overrides_option(CLI::App& command, std::vector<std::string>& sets, std::string_view applies_to) {
  command.add_option("--set", sets,
                     scoped(applies_to, "override a scene value: /json/pointer=value, or SCENE:/json/pointer=value for "
                                        "the scene of the chain named SCENE (repeatable)"));
}

void add_cache_option(CLI::App& command, std::string& dir, std::string_view applies_to) {
  command.add_option("--cache", dir,
                     scoped(applies_to, "folder for cached prerequisite states (default out/.cache/)"));
}

void add_jobs_option(CLI::App& command, std::optional<int>& jobs) {
  command.add_option("--jobs", jobs, "runs at once (default: one per core)");
}

void add_quiet_option(CLI::App& command, bool& quiet, std::string_view leaves_out) {
  command.add_flag("-q,--quiet", quiet, std::string(leaves_out));
}

void add_no_render_option(CLI::App& command, bool& no_render, std::string_view leaves_out) {
  command.add_flag("--no-render", no_render, std::string(leaves_out));
}

}  // namespace debrisbox
