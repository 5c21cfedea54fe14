// The JSON text of a scene, read strictly, and the `--set` overrides applied to it. nlohmann's parser alone
// would keep the last of two duplicate keys silently and report syntax errors by byte offset; a SAX pass
// first refuses duplicates and nesting deeper than 100 levels and names the line and column of a syntax
// error. An override sets any value by its JSON pointer, creating missing blocks, and is validated like
// the file afterwards (load_scene.h).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace debrisbox {

// One `--set /json/pointer=value` override. The value is parsed as JSON when it parses
// (numbers, true/false, arrays, objects, quoted strings) and taken as a plain string otherwise.
struct Override {
  std::string pointer;  // e.g. "/contact/particle_particle/mu"
  std::string value;    // e.g. "0.3"
  // The scene of a chain it sets, by name ("compaction" in `--set compaction:/particles/generator/seed=7`);
  // empty for the scene asked for. Only the plan routes by it (app/chain/chain_overrides.h): load_scene applies
  // every override it is given.
  std::string scene = {};
};

// Parses "pointer=value"; throws SceneError (file "", path "--set") when malformed.
Override parse_override(const std::string& text);

// The JSON tree of `text` (`file` names it in errors); SceneError on a syntax error, a duplicate key or
// nesting deeper than 100 levels.
nlohmann::json parse_scene_json(const std::string& text, const std::string& file);

// Sets the value at o.pointer in `root` (a null value removes an object's key instead), creating missing objects
// on the way; SceneError when the pointer
// runs into a value that is not an object or array, or an array index out of range.
void apply_override(nlohmann::json& root, const Override& o, const std::string& file);

}  // namespace debrisbox
