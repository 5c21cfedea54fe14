// The terminal report of `debrisbox verify` (app/verify/verify_command.h): per scene its quantities (reference,
// seed mean and spread, perturbation spread) and its variants (Δt, Kn, CPU time, speed-up, largest error,
// energy residual, largest overlap, within), then the advice.
#pragma once

#include <string>

#include "app/verify/verify_advice.h"
#include "app/verify/verify_study.h"

namespace debrisbox {

std::string scene_report(const SceneStudy& s, const VerifyResult& r);

}  // namespace debrisbox
