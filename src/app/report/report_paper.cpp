#include "app/report/report_paper.h"

namespace debrisbox {

namespace {

void find_pairs(const nlohmann::json& v, const std::string& at, std::vector<PaperValue>& out) {
  if (!v.is_object()) return;
  for (auto it = v.begin(); it != v.end(); ++it) {
    const std::string& key = it.key();
    if (it.value().is_object()) {
      find_pairs(it.value(), at + "/" + key, out);
    } else if (key.rfind("paper_", 0) == 0 && it.value().is_number()) {
      const std::string ours = key.substr(6);
      if (v.contains(ours) && v[ours].is_number()) {
        out.push_back({at + "/" + ours, v[ours].get<double>(), it.value().get<double>()});
      }
    }
  }
}

}  // namespace

std::vector<PaperValue> paper_values(const nlohmann::json& summary) {
  std::vector<PaperValue> out;
  find_pairs(summary, "", out);
  return out;
}

}  // namespace debrisbox
