#pragma once
// The tables the calibrate and run commands print: the paper's Table 1 and, beside it, the
// least-squares Kc's uncertainty budget.
#include <nlohmann/json.hpp>
#include <string>

namespace gyrorig::app {

// The paper's Table 1 for a calibration JSON: the specification, the calibrated scale factor
// per method with its 95 % interval, ZB, polarity and verdict, one column per gyro axis.
std::string format_table1(const nlohmann::json& calibration);

// calibration.json's uncertainty_budget per gyro: each source's contribution in % of Kc with
// its type, then the combined, effective dof, expanded uncertainty and the dominant source;
// "" when no gyro has a budget.
std::string format_budget_table(const nlohmann::json& calibration);

// calibration.json's all_references per gyro: each reference's least-squares Kc and weight,
// the combined Kc with its 95 % interval, and each pair's normalized error, marked DISAGREE
// beyond 1; "" when no gyro has more than one reference.
std::string format_references_table(const nlohmann::json& calibration);

}  // namespace gyrorig::app
