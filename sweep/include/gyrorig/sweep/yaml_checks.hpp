#pragma once
// Small checks on yaml-cpp nodes shared by the sweep's, dataset/'s and validate/'s readers: where a
// node is, finite numbers, whole numbers, texts, mappings without repeated keys (yaml-cpp keeps the
// first of two and drops the other without a word) or keys outside a list, and the file itself.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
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

// true or false (yaml-cpp's spellings of a boolean), or an InputError naming the key.
bool boolean_value(const YAML::Node& node, const std::string& file, const std::string& key);

// Refuses a node that is not a mapping, or a mapping with a key given twice.
void check_mapping(const YAML::Node& node, const std::string& file, const std::string& key);

// check_mapping, then refuses keys of `node` outside `allowed`, naming the ones allowed.
void only_keys(const YAML::Node& node, const std::string& file, const std::string& path,
               const std::set<std::string>& allowed);

// A non-empty scalar.
std::string text_value(const YAML::Node& node, const std::string& file, const std::string& key);

// The SECTION: {name, description} header of a sweep or suite file; the name a plain file name.
void read_named_header(const YAML::Node& root, const std::string& file, const std::string& section,
                       std::string& name, std::string& description);

// The root's required `base:` scene, resolved against `folder` when relative; refused naming
// the file and line when missing or not a file.
std::string base_scene_path(const YAML::Node& root, const std::string& file,
                            const std::filesystem::path& folder);

// The file's root mapping; `what` names it in messages ("the sweep file").
YAML::Node load_yaml_mapping(const std::string& path, const std::string& what);
// The same for a text held in memory, `name` standing for the file in messages.
YAML::Node parse_yaml_mapping(const std::string& text, const std::string& name,
                              const std::string& what);

}  // namespace gyrorig::sweep::detail
