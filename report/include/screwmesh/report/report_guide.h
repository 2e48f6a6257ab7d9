#pragma once
// The page's words on the printed parts (issue 27): what print.*, assembly.*, the kit and the
// clearance coupon are, how to use the coupon, and what the printability analysis found.
#include <string>

#include <nlohmann/json.hpp>

namespace screwmesh::report {

// HTML paragraphs for the parts the manifest lists, with report.json's print and kit verdicts in
// words; "" when the run wrote none of them.
std::string parts_guide(const nlohmann::json& report, const nlohmann::json& manifest);

}  // namespace screwmesh::report
