#pragma once
// The configuration layer: a YAML tree whose every node remembers its file, line and key path, and parameter
// tables that validate a block (names, types, units, ranges) and fill in defaults. The same tables generate
// `rockdem list`, so the documentation cannot drift from what the parser accepts.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "framework/units.hpp"

namespace rockdem {

struct SourceInfo {
  std::string file;                              // scenario file as the user named it
  std::map<std::string, std::string> overrides;  // key path -> text of a --set
  std::map<std::string, std::string> included;   // key path -> the law file it came from (`law: name`)
  std::map<std::string, YAML::Mark> from_vars;    // key path -> where its `$name` was written
};

// A node of the scenario tree with its provenance. Copies share the underlying YAML node.
class ConfigNode {
 public:
  ConfigNode() = default;
  ConfigNode(YAML::Node node, std::shared_ptr<const SourceInfo> src, std::string path)
      : node_(std::move(node)), src_(std::move(src)), path_(std::move(path)) {}
  ConfigNode(const ConfigNode&) = default;
  // YAML::Node's operator= assigns *into* the tree; a ConfigNode assignment must only rebind the handle.
  ConfigNode& operator=(const ConfigNode& o) {
    node_.reset(o.node_);
    src_ = o.src_;
    path_ = o.path_;
    mark_ = o.mark_;
    return *this;
  }

  const YAML::Node& yaml() const { return node_; }
  YAML::Node& yaml() { return node_; }
  const std::string& path() const { return path_; }
  const SourceInfo& source() const { return *src_; }
  std::shared_ptr<const SourceInfo> source_ptr() const { return src_; }
  bool defined() const { return node_.IsDefined() && !node_.IsNull(); }
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  bool is_scalar() const { return node_.IsScalar(); }
  bool has(const std::string& key) const { return node_.IsMap() && node_[key].IsDefined(); }
  size_t size() const { return node_.size(); }

  ConfigNode child(const std::string& key) const;  // undefined child keeps this node's location
  ConfigNode at(size_t index) const;
  std::vector<std::string> keys() const;

  // One-line error "file:line:col: key.path: message"; exits through ConfigError.
  [[noreturn]] void fail(const std::string& message) const;
  std::string where() const;

  // Scalar readers with type checks (they fail with this node's location).
  std::string as_string() const;
  double as_number(const units::Dim& dim) const;  // plain SI number or "value unit" of dimension dim
  int64_t as_integer() const;
  bool as_bool() const;

 private:
  YAML::Node node_;
  std::shared_ptr<const SourceInfo> src_;
  std::string path_;
  YAML::Mark mark_;  // location of the nearest defined ancestor, for children that are missing
  friend class ConfigTree;
};

// A `vars: {name: value}` block as the --set overrides "vars.name=value" that hand it to another scenario
// (none when the block is absent; a block that is not a map fails with its location).
std::vector<std::string> vars_overrides(const ConfigNode& vars);
// The var a --set key names ("vars.confining" -> "confining"), or "" for any other key.
std::string set_var_name(const std::string& key);

// Loads a scenario file and applies --set overrides. Malformed YAML and missing files are ConfigErrors.
class ConfigTree {
 public:
  // A .lua file is run (sandboxed unless unsafe_lua) and the table it returns is the tree.
  static ConfigNode load_file(const std::string& path, const std::vector<std::string>& sets = {}, bool unsafe_lua = false);
  static ConfigNode from_yaml(YAML::Node root, const std::string& label);
};

// ---------------------------------------------------------------------------------------------------------
// Parameter tables

enum class ParamType { number, integer, boolean, choice, string, string_list, block, block_list, block_or_list };

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::number;
  std::string meaning;
  units::Dim dim{};
  std::optional<YAML::Node> default_value;  // absent: required (unless optional)
  bool optional = false;                    // may be absent without a default
  std::optional<double> min, max;
  bool min_exclusive = false, max_exclusive = false;
  std::vector<std::string> choices;

  std::string unit_text() const;
  std::string default_text() const;
  std::string range_text() const;
  // Why a number is not allowed here ("value -5 Pa is out of range, expected > 0"), or "" when it is.
  std::string number_error(double x) const;
};

class ParamTable;

// Fluent builder, so that a component's table reads like its documentation.
class ParamBuilder {
 public:
  ParamBuilder(ParamTable& t, size_t index) : table_(t), index_(index) {}
  ParamBuilder& def(double v);
  ParamBuilder& def(int64_t v);
  ParamBuilder& def(bool v);
  ParamBuilder& def(const char* v);
  ParamBuilder& def_list(const std::vector<std::string>& v);
  ParamBuilder& optional();
  ParamBuilder& min(double v, bool exclusive = false);
  ParamBuilder& above(double v) { return min(v, true); }
  ParamBuilder& max(double v, bool exclusive = false);
  ParamBuilder& below(double v) { return max(v, true); }

 private:
  ParamSpec& spec();
  ParamTable& table_;
  size_t index_;
};

class Params;

class ParamTable {
 public:
  ParamBuilder number(const std::string& name, units::Dim dim, const std::string& meaning);
  ParamBuilder integer(const std::string& name, const std::string& meaning);
  ParamBuilder boolean(const std::string& name, const std::string& meaning);
  ParamBuilder choice(const std::string& name, std::vector<std::string> choices, const std::string& meaning);
  ParamBuilder string(const std::string& name, const std::string& meaning);
  ParamBuilder string_list(const std::string& name, const std::string& meaning);
  ParamBuilder block(const std::string& name, const std::string& meaning);       // nested map, parsed by its owner
  ParamBuilder block_list(const std::string& name, const std::string& meaning);  // list of maps
  ParamBuilder block_or_list(const std::string& name, const std::string& meaning);

  // Validates `node` (a map) against the table: unknown keys, types, units, ranges. Missing keys with a default
  // are written into the node, so the tree becomes the resolved configuration. `selector` names a key the
  // caller already consumed (e.g. "kind").
  Params read(ConfigNode node, const std::vector<std::string>& selectors = {}) const;

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const {
    for (const auto& s : specs_)
      if (s.name == name) return &s;
    return nullptr;
  }
  std::vector<ParamSpec>& specs() { return specs_; }
  std::string markdown() const;  // the uniform table: name | meaning | unit | default | range

 private:
  ParamBuilder add(ParamSpec s);
  std::vector<ParamSpec> specs_;
};

// A physical bound a parameter set breaks (contact_laws/README.md, section 4): the key and the bound with its
// numbers, for the error that refuses the set and for the report of a set run with `admissible: false`.
struct Violation {
  std::string key;
  std::string bound;
};

using ParamValue = std::variant<std::monostate, double, int64_t, bool, std::string, std::vector<std::string>>;

// A validated block: values in SI, each with the node it came from (for errors that need two keys).
class Params {
 public:
  bool has(const std::string& name) const;
  double num(const std::string& name) const;
  int64_t integer(const std::string& name) const;
  bool flag(const std::string& name) const;
  const std::string& str(const std::string& name) const;
  const std::vector<std::string>& list(const std::string& name) const;
  ConfigNode node(const std::string& name) const;  // the value's node, or the block itself when absent
  const ConfigNode& block() const { return block_; }

 private:
  friend class ParamTable;
  ConfigNode block_;
  std::map<std::string, ParamValue> values_;
  std::map<std::string, ConfigNode> nodes_;
};

}  // namespace rockdem
