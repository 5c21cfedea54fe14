// The paper's values beside ours in a run's summary: every "paper_X" number the analyses put next to
// their own "X" (e.g. analysis.deposit.paper_length_m beside analysis.deposit.length_m).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace debrisbox {

struct PaperValue {
  std::string where;  // the JSON pointer of ours, e.g. /analysis/deposit/length_m
  double ours = 0.0, paper = 0.0;
};

std::vector<PaperValue> paper_values(const nlohmann::json& summary);

}  // namespace debrisbox
