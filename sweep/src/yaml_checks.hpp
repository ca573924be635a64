#pragma once
// Small checks on yaml-cpp nodes shared by the sweep's readers: where a node is, finite
// numbers, whole numbers, and mappings without repeated keys (yaml-cpp keeps the first of two
// and drops the other without a word).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>

#include "gyrorig/core/error.hpp"

namespace gyrorig::sweep::detail {

// file, the node's 1-based line, key.
core::Where where_of(const YAML::Node& node, const std::string& file, const std::string& key);

[[noreturn]] void fail_at(const YAML::Node& node, const std::string& file, const std::string& key,
                          const std::string& message);

// A finite number, or an InputError naming the key.
double finite_number(const YAML::Node& node, const std::string& file, const std::string& key);

// A whole number in [min, max].
std::int64_t whole_number(const YAML::Node& node, const std::string& file, const std::string& key,
                          std::int64_t min, std::int64_t max);

// Refuses a node that is not a mapping, or a mapping with a key given twice.
void check_mapping(const YAML::Node& node, const std::string& file, const std::string& key);

}  // namespace gyrorig::sweep::detail
