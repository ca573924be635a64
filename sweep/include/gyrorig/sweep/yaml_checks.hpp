#pragma once
// Small checks on yaml-cpp nodes shared by the sweep's and the dataset's readers: where a node is,
// finite numbers, whole numbers, and mappings without repeated keys (yaml-cpp keeps the first of
// two and drops the other without a word).
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <set>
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

// Refuses (naming the key and the allowed ones) a key of the mapping `node` outside `allowed`.
void only_keys(const YAML::Node& node, const std::string& file, const std::string& path,
               const std::set<std::string>& allowed);

// A non-empty scalar's text.
std::string text_value(const YAML::Node& node, const std::string& file, const std::string& key);

// The file's header `section: {name: NAME, description: ...}`: the name required and a plain
// file name (it names output files), the description optional.
void read_name_section(const YAML::Node& root, const std::string& file, const std::string& section,
                       std::string& name, std::string& description);

}  // namespace gyrorig::sweep::detail
