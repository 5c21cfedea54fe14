// `--set` for any scene of a chain (docs/design.md, "A run"). A plain `/json/pointer=value` sets the scene asked
// for; `NAME:/json/pointer=value` sets the scene of its chain named NAME (its "name", or its file stem when it
// has none, as the file says before any override), e.g. `--set compaction:/particles/generator/seed=7` for
// deposition.json, whose chain is compaction -> debris_flow -> deposition. The asked-for scene's own name
// works as a prefix too. The plan loads each scene of the chain with the overrides that name it, so the
// cache key of every prerequisite (its effective content) follows them.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_json.h"

namespace debrisbox {

// "NAME:/pointer=value" or "/pointer=value" (the value as parse_override reads it); SceneError (file "",
// path "--set") when malformed.
Override parse_chain_override(const std::string& text);

// The text parse_chain_override reads back into `o`.
std::string override_text(const Override& o);

// The overrides for the scene called `name`: those naming it and, for the scene asked for (`asked_for`),
// the plain ones, in the order given (a later one wins).
std::vector<Override> overrides_for(const std::vector<Override>& all, const std::string& name, bool asked_for);

// The name a scene file gives itself (what a prefix matches): its "name", else its file stem (also when the
// file cannot be read or parsed: loading it then says why).
std::string scene_file_name(const std::string& file);

// SceneError of `file` (the scene asked for) unless every override with a scene prefix names exactly one of
// `chain_names` (the chain's scenes, asked-for first), e.g. "scenes/deposition.json: --set: expected the name of a
// scene of the chain (deposition, debris_flow, compaction) before ':', found \"compction\"".
void check_override_targets(const std::vector<Override>& all, const std::vector<std::string>& chain_names,
                            const std::string& file);

}  // namespace debrisbox
