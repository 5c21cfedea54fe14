// The runs of one scene's study in `debrisbox verify` (app/verify/verify_command.h), decided before any run: the
// reference (the scene as its files say), N generator seeds of the chain's root, N perturbations of the
// reference assembly, and the variants judged against them:
//   - Δt x 0.5, x 2, x 4, ... up to the largest step the scene allows (0.2 of the critical step, `check`),
//     that largest step itself last (quick: x 0.5 and x 2, or the largest allowed when it is smaller);
//   - Kn x 0.3 and x 0.1 (quick: x 0.3): kn and ks of both interaction classes times the factor, dashpots given
//     as coefficients (eta_n, eta_s) times its square root, which keeps each contact's damping ratio (a
//     restitution keeps it by itself), and Δt divided by its square root: the critical step grows as
//     1 / sqrt(Kn), the usual DEM trade of stiffness for speed;
//   - the other velocity scheme (scene/scene.h, VelocityScheme; "lagged" for a scene under the default
//     semi-implicit one) at Δt x 1, and at x 0.5 and x 2 where allowed (quick: x 1 only): how far the scheme moves
//     the headline numbers, in seed spreads, and the energy residual's order under it. These inform; the advice
//     (the largest Δt, the softest Kn within the criterion) is the scene's own scheme's.
// Every variant changes the scene asked for only: its prerequisites (the compaction, the debris flow to 6.5 s)
// are the reference's, shared through the cache, so each variant starts from the reference's own state.
#pragma once

#include <string>
#include <vector>

#include "scene/scene.h"

namespace debrisbox {

struct VariantSpec {
  std::string name;               // "dt_x0.5", "kn_x0.3": its columns in scenes.csv, its row in frontier.csv
  double dt_factor = 1.0;         // Δt / the reference's
  double kn_factor = 1.0;         // Kn / the reference's
  double dt = 0.0;                // s
  std::vector<std::string> sets;  // the --set values of the scene asked for ("/time/dt=...", contact blocks)
  bool other_scheme = false;      // run under the velocity scheme the scene does not use
};

struct SceneStudyPlan {
  std::string file, name;
  double dt = 0.0;          // s, the reference's
  double allowed_dt = 0.0;  // s, the largest the scene allows (0.2 of its critical step)
  std::vector<VariantSpec> variants;  // the Δt ones (factor order), the Kn ones (stiffest first), the other scheme's
};

// The Δt factors to try besides 1 for a scene whose largest allowed factor is `cap` (allowed / dt): 0.5, then
// 2, 4, ... below the cap, and the cap itself (unless within 10 % of the last power of two); quick: 0.5 and
// min(2, cap). Factors at or below 1 besides 0.5 are left out; the cap is at most 16 (a scene without a limit).
std::vector<double> dt_factors(double cap, bool quick);

// One interaction class as the JSON object a --set of it takes, Kn and Ks times `kn_factor`, given dashpot
// coefficients times its square root.
std::string scaled_class_json(const InteractionClass& c, double kn_factor);
// The scene's contact.pairs as the JSON array a --set of it takes, each law scaled as scaled_class_json.
std::string scaled_pairs_json(const Scene& s, double kn_factor);

// The variants of `scene` (loaded with its chain) whose largest allowed step is `allowed_dt`.
std::vector<VariantSpec> study_variants(const Scene& scene, double allowed_dt, bool quick);

// Loads `file` with its chain (SceneError as a run would refuse it) and plans its variants.
SceneStudyPlan plan_scene_study(const std::string& file, bool quick);

// A number as a --set value that reads back as the same double: the shortest of %.15g, %.16g, %.17g that does.
std::string exact_number(double v);

}  // namespace debrisbox
