#include "scene/read_contact.h"

#include <algorithm>
#include <map>
#include <utility>

#include "common/scene_error.h"

namespace debrisbox {

namespace {

using nlohmann::json;

constexpr const char* kNs = "N\u00b7s/m";  // N·s/m
constexpr const char* kClassWhat = "an interaction class {\"kn\", \"ks\", \"mu\", ...}";

// One interaction class block (particle_particle or particle_wall) of `contact`.
JsonReader class_object(const JsonReader& contact, std::string_view key) {
  return contact.object(key, {"kn", "ks", "mu", "eta_n", "eta_s", "restitution", "rolling_resistance"},
                        "an interaction class {\"kn\", \"ks\", \"mu\", and \"eta_n\" + \"eta_s\" or \"restitution\"}");
}

// The law's fields of an object already checked with expect_object: a default class or a pair.
InteractionClass read_class(const JsonReader& c) {
  InteractionClass ic;
  ic.kn = c.number("kn", NumberRule::positive(), "N/m");
  ic.ks = c.number("ks", NumberRule::non_negative(), "N/m");
  ic.mu = c.number("mu", NumberRule::non_negative());
  // The lever of the resisting torque as a fraction of the rolling radius: above 1 it would reach past the disk.
  ic.rolling_resistance = c.number_or("rolling_resistance", 0.0, NumberRule::interval(0.0, false, 1.0, false));
  const bool coefficients = c.has("eta_n") || c.has("eta_s");
  const bool restitution = c.has("restitution");
  const std::string choose = std::string("exactly one damping model: either \"eta_n\" and \"eta_s\" (dashpot coefficients, ") +
                             kNs + ") or \"restitution\" (in (0, 1])";
  if (coefficients && restitution) {
    c.fail(choose + "; remove one of them", "both \"eta_n\"/\"eta_s\" and \"restitution\"");
  }
  if (!coefficients && !restitution) c.fail(choose, "neither");
  if (restitution) {
    ic.damping = InteractionClass::Damping::restitution;
    ic.restitution = c.number("restitution", NumberRule::interval(0.0, true, 1.0, false));
  } else {
    ic.damping = InteractionClass::Damping::coefficients;
    ic.eta_n = c.number("eta_n", NumberRule::non_negative(), kNs);
    ic.eta_s = c.number("eta_s", NumberRule::non_negative(), kNs);
  }
  return ic;
}

json class_json(const InteractionClass& ic) {
  json j = {{"kn", ic.kn}, {"ks", ic.ks}, {"mu", ic.mu}, {"rolling_resistance", ic.rolling_resistance}};
  if (ic.damping == InteractionClass::Damping::restitution) {
    j["restitution"] = ic.restitution;
  } else {
    j["eta_n"] = ic.eta_n;
    j["eta_s"] = ic.eta_s;
  }
  return j;
}

// contact.materials: a non-empty array of distinct non-empty names, at most kMaxMaterials.
std::vector<std::string> material_names(const JsonReader& list) {
  const std::vector<JsonReader> entries = list.as_array(1, "a non-empty array of material names [\"rock\", ...]");
  if (entries.size() > kMaxMaterials) {
    list.fail("at most " + std::to_string(kMaxMaterials) + " materials (each contact looks its law up in a table of "
                  "(n + 1)^2 laws)",
              std::to_string(entries.size()) + " names");
  }
  std::vector<std::string> names;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    std::string name = entries[k].as_string(true);
    const auto seen = std::find(names.begin(), names.end(), name);
    if (seen != names.end()) {
      entries[k].fail("a material name not declared before",
                      json_quote(name) + " (already /contact/materials/" + std::to_string(seen - names.begin()) + ")");
    }
    names.push_back(std::move(name));
  }
  return names;
}

// "\"rock\", \"rubber\"", in declaration order.
std::string quoted_list(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + json_quote(n);
  return out;
}

// A material name (a string) as its row in `declared`; refused when not declared, with a suggestion.
MaterialRow material_row(const JsonReader& name_reader, const std::vector<std::string>& declared) {
  const std::string name = name_reader.as_string(true);
  const auto it = std::find(declared.begin(), declared.end(), name);
  if (it != declared.end()) return static_cast<MaterialRow>(1 + (it - declared.begin()));
  const std::string expected = "a material declared in /contact/materials (" +
                               (declared.empty() ? std::string("the scene declares none") : quoted_list(declared)) + ")";
  std::string found = json_quote(name);
  const std::vector<std::string_view> candidates(declared.begin(), declared.end());
  if (auto s = JsonReader::suggest(name, candidates)) found += " (did you mean " + json_quote(*s) + "?)";
  name_reader.fail(expected, found);
}

// One entry of contact.pairs: {"materials": [a, b], and an interaction class's fields}.
MaterialPair read_pair(JsonReader& e, const std::vector<std::string>& declared) {
  e.expect_object({"materials", "kn", "ks", "mu", "eta_n", "eta_s", "restitution", "rolling_resistance"},
                  "a pair law {\"materials\": [a, b], \"kn\", \"ks\", \"mu\", and \"eta_n\" + \"eta_s\" or \"restitution\"}");
  const std::string what = "two declared material names [a, b] (a == b: among disks of one material)";
  const std::vector<JsonReader> names = e.array("materials", 2, what);
  if (names.size() != 2) e.child("materials").fail(what);
  MaterialPair p;
  p.a = material_row(names[0], declared);
  p.b = material_row(names[1], declared);
  p.law = read_class(e);
  return p;
}

// contact.pairs: a non-empty array of pair laws, no two joining the same two materials (in either order).
std::vector<MaterialPair> read_pairs(const JsonReader& c, const std::vector<std::string>& declared) {
  std::vector<JsonReader> entries = c.array("pairs", 1, "a non-empty array of pair laws {\"materials\": [a, b], ...}");
  std::vector<MaterialPair> pairs;
  std::map<std::pair<MaterialRow, MaterialRow>, std::size_t> joined;
  for (std::size_t k = 0; k < entries.size(); ++k) {
    MaterialPair p = read_pair(entries[k], declared);
    const auto key = std::minmax(p.a, p.b);
    const auto [it, inserted] = joined.emplace(key, k);
    if (!inserted) {
      entries[k].child("materials").fail(
          "a pair of materials no other pair joins (the order of the two does not matter)",
          "[" + json_quote(declared[p.a - 1]) + ", " + json_quote(declared[p.b - 1]) + "] (already joined by /contact/pairs/" +
              std::to_string(it->second) + ")");
    }
    pairs.push_back(std::move(p));
  }
  return pairs;
}

}  // namespace

std::vector<std::string> read_material_names(const json& root, const std::string& file) {
  const auto contact = root.find("contact");
  if (contact == root.end() || !contact->is_object()) return {};
  const auto list = contact->find("materials");
  if (list == contact->end()) return {};
  return material_names(JsonReader(*list, file, "/contact/materials"));
}

MaterialRow read_material(const JsonReader& o, const std::vector<std::string>& declared) {
  const JsonReader m = o.child("material");
  return m.is_missing() ? MaterialRow{0} : material_row(m, declared);
}

void read_contact(const JsonReader& r, Scene& s) {
  const JsonReader c = r.object("contact", {"particle_particle", "particle_wall", "materials", "pairs"},
                                "an object {\"particle_particle\": ..., \"particle_wall\": ..., \"materials\": [...], "
                                "\"pairs\": [...]}");
  s.particle_particle = read_class(class_object(c, "particle_particle"));
  if (c.has("particle_wall")) {
    s.particle_wall = read_class(class_object(c, "particle_wall"));
  } else if (!s.walls.empty()) {
    c.fail_missing("particle_wall", std::string(kClassWhat) + " (required because the scene has walls)");
  } else {
    s.particle_wall = s.particle_particle;
    c.set_output("particle_wall", class_json(s.particle_wall));
  }
  if (c.has("materials")) s.materials = material_names(c.child("materials"));
  if (c.has("pairs")) s.pairs = read_pairs(c, s.materials);
}

}  // namespace debrisbox
