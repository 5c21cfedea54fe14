// The HTML page of a run (app/report/run_report.h gathers what it shows): one self-contained file, CSS inline, no
// script and nothing from the network; images, the video and the frames are relative links into the run
// folder. Every string from the run is escaped.
#pragma once

#include <string>

#include "app/report/run_report.h"

namespace debrisbox {

std::string report_html(const RunReport& report);

}  // namespace debrisbox
