// report.md: a short human-readable account of one design run: every assumption
// and switch used, the results, and every check with its margin.
#pragma once

#include <string>
#include <vector>

#include "analytical/design.h"
#include "design_config.h"

namespace voidspan::cli {

std::string design_report_md(const DesignConfig& cfg, const std::string& source,
                             const std::vector<analytical::DesignResult>& results,
                             const std::vector<std::string>& files);

}  // namespace voidspan::cli
