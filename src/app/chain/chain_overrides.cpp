#include "app/chain/chain_overrides.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/scene_error.h"
#include "scene/json_reader.h"

namespace debrisbox {

namespace {

constexpr const char* kSyntax = "/json/pointer=value or SCENE:/json/pointer=value";

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

Override parse_chain_override(const std::string& text) {
  if (!text.empty() && text[0] == '/') return parse_override(text);
  const auto colon = text.find(':');
  const auto eq = text.find('=');
  if (colon == std::string::npos || colon == 0 || colon + 1 >= text.size() || text[colon + 1] != '/' ||
      (eq != std::string::npos && eq < colon)) {
    throw SceneError("", "--set", kSyntax, json_quote(text));
  }
  Override o = parse_override(text.substr(colon + 1));
  o.scene = text.substr(0, colon);
  return o;
}

std::string override_text(const Override& o) {
  return (o.scene.empty() ? std::string() : o.scene + ":") + o.pointer + "=" + o.value;
}

std::vector<Override> overrides_for(const std::vector<Override>& all, const std::string& name, bool asked_for) {
  std::vector<Override> out;
  for (const Override& o : all) {
    if (o.scene == name || (asked_for && o.scene.empty())) out.push_back(o);
  }
  return out;
}

std::string scene_file_name(const std::string& file) {
  const std::string stem = std::filesystem::path(file).stem().string();
  try {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const nlohmann::json root = parse_scene_json(text.str(), file);
    const auto name = root.is_object() ? root.find("name") : root.end();
    if (root.is_object() && name != root.end() && name->is_string() && !name->get<std::string>().empty()) {
      return name->get<std::string>();
    }
  } catch (const std::exception&) {
    // Loading the file reports what is wrong with it.
  }
  return stem;
}

void check_override_targets(const std::vector<Override>& all, const std::vector<std::string>& chain_names,
                            const std::string& file) {
  for (const Override& o : all) {
    if (o.scene.empty()) continue;
    const auto count = std::count(chain_names.begin(), chain_names.end(), o.scene);
    if (count == 1) continue;
    const std::string what = count == 0 ? "the name of a scene of the chain (" + joined(chain_names) + ") before ':'"
                                        : "a name that only one scene of the chain (" + joined(chain_names) + ") has";
    throw SceneError(file, "--set", what, json_quote(o.scene) + " in " + json_quote(override_text(o)));
  }
}

}  // namespace debrisbox
