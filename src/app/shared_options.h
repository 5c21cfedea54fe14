// The options several commands take, each declared once, so that a name, its type and its help text are the same
// in every command that has it (and in the bash completion and man page made from the command table,
// app/command_line.h). Where the meaning differs by command (what -q silences, what --no-render leaves out, the
// default output folder), the caller gives that part and the rest of the text is fixed here.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace debrisbox {

// `-o,--output PATH`, help "WHAT (default DEFAULT_PATH)".
void add_output_option(CLI::App& command, std::string& path, std::string_view what, std::string_view default_path);

// `--set /json/pointer=value` (repeatable; app/chain/chain_overrides.h reads each one after parsing, so that a
// malformed one is the program's error, exit 2). `applies_to` non-empty (a format of `export`) prefixes the help
// with "APPLIES_TO: ".
void add_overrides_option(CLI::App& command, std::vector<std::string>& sets, std::string_view applies_to = {});

// `--cache DIR`: where prerequisite states are cached (empty: out/.cache/); `applies_to` as for --set.
void add_cache_option(CLI::App& command, std::string& dir, std::string_view applies_to = {});

// `--jobs J`: runs at once; none: one per core.
void add_jobs_option(CLI::App& command, std::optional<int>& jobs);

inline constexpr std::string_view kQuietLeavesOut = "no progress line and no closing line";
// `-q,--quiet`; `leaves_out` says what the command then does not print.
void add_quiet_option(CLI::App& command, bool& quiet, std::string_view leaves_out = kQuietLeavesOut);

// `--no-render`; `leaves_out` says what the command then does not draw.
void add_no_render_option(CLI::App& command, bool& no_render, std::string_view leaves_out);

}  // namespace debrisbox
