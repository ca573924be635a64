#pragma once
// The text of `gyrorig design`'s files, pure functions of the result (docs/design.md lists
// every key and column): design.json (the optimum, its variables, its predicted and measured
// uncertainty, the constraint margins, the sensitivity, the budget's lines, every confirmed
// design and the base scene beside it) and design.csv (every evaluation, in order). Numbers
// are the shortest text that reads back as the same double, so a file is the same bytes on
// any thread count.
#include <string>

#include "gyrorig/design/advisor.hpp"

namespace gyrorig::design {

std::string design_json(const DesignResult& r);
std::string design_csv(const DesignResult& r);

}  // namespace gyrorig::design
