// verify.json, the machine-readable result of `debrisbox verify` (app/verify/verify_command.h), and the advice it
// gives: per scene family (a scene's name; a scene whose name starts with it belongs to it) the largest Δt
// factor and the softest Kn factor that kept every headline quantity within the criterion, with the speed-up
// each bought. `debrisbox check SCENE` prints that advice for its scene when a verify.json has its family.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/verify/verify_study.h"

namespace debrisbox {

struct VariantSummary {
  std::string name;
  double dt = 0.0, dt_factor = 1.0, kn_factor = 1.0;
  std::optional<int> status;
  double cpu_s = 0.0, speedup = 1.0, largest_seed_error = 0.0;
  std::string largest_seed_quantity;
  double energy_residual = 0.0, max_overlap_ratio = 0.0;
  bool within = false, strictly_within = false;
};

struct FamilyAdvice {
  std::string name, file;
  double dt = 0.0, allowed_dt = 0.0;
  std::size_t seeds = 0, perturbations = 0;
  SceneAdvice advice;
  std::vector<VariantSummary> variants;  // the reference and the variants (frontier.csv without the median)
};

struct VerifyResult {
  std::string version;    // of the program that wrote it
  std::string mode;       // "quick" or "full"
  double displacement = 0.0;  // m, of each perturbation
  std::string criterion;  // in words
  std::vector<FamilyAdvice> families;
};

// The criterion in words, as verify.json, the tables and the report state it.
std::string criterion_text();

FamilyAdvice family_advice(const SceneStudy& s);

// verify.json's text (NaN and the infinities as null), and read back (null as NaN): std::runtime_error naming
// `source` when it is not one. verify_json(parse_verify_json(verify_json(r))) == verify_json(r).
std::string verify_json(const VerifyResult& r);
VerifyResult parse_verify_json(const std::string& text, const std::string& source);

// The family a scene called `scene_name` belongs to: the one of that name, else the longest name it starts
// with; null when none.
const FamilyAdvice* find_family(const VerifyResult& r, const std::string& scene_name);

// The advice as lines for a terminal (no line breaks in them).
std::vector<std::string> advice_lines(const VerifyResult& r, const FamilyAdvice& f);

}  // namespace debrisbox
