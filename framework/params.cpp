// The parameter tables of config.hpp: each component's validated block of keys with units, defaults and ranges.
#include <algorithm>
#include <sstream>

#include "framework/config.hpp"

namespace rockdem {

namespace {

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

}  // namespace

std::string ParamSpec::unit_text() const {
  if (type == ParamType::number) return units::si_name(dim);
  return "";
}

std::string ParamSpec::default_text() const {
  if (!default_value) return optional ? "(none)" : "required";
  const YAML::Node& d = *default_value;
  if (d.IsSequence()) {
    std::string s = "[";
    for (size_t i = 0; i < d.size(); ++i) s += (i ? ", " : "") + d[i].Scalar();
    return s + "]";
  }
  return d.Scalar();
}

std::string ParamSpec::number_error(double x) const {
  if ((min && (x < *min || (min_exclusive && x == *min))) || (max && (x > *max || (max_exclusive && x == *max))))
    return "value " + format_number(x) + " " + units::si_name(dim) + " is out of range, expected " + range_text();
  return "";
}

std::string ParamSpec::range_text() const {
  if (!choices.empty()) {
    std::string s;
    for (size_t i = 0; i < choices.size(); ++i) s += (i ? ", " : "") + choices[i];
    return s;
  }
  if (!min && !max) return "";
  std::string s;
  if (min) s += (min_exclusive ? "> " : ">= ") + format_number(*min);
  if (min && max) s += ", ";
  if (max) s += (max_exclusive ? "< " : "<= ") + format_number(*max);
  return s;
}

ParamSpec& ParamBuilder::spec() { return table_.specs()[index_]; }
ParamBuilder& ParamBuilder::def(double v) { spec().default_value.emplace(format_number(v)); return *this; }
ParamBuilder& ParamBuilder::def(int64_t v) { spec().default_value.emplace(std::to_string(v)); return *this; }
ParamBuilder& ParamBuilder::def(bool v) { spec().default_value.emplace(v ? "true" : "false"); return *this; }
ParamBuilder& ParamBuilder::def(const char* v) { spec().default_value.emplace(std::string(v)); return *this; }
ParamBuilder& ParamBuilder::def_list(const std::vector<std::string>& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const auto& s : v) n.push_back(s);
  spec().default_value.emplace(n);  // not `=`: that would write into a node another table shares
  return *this;
}
ParamBuilder& ParamBuilder::optional() { spec().optional = true; return *this; }
ParamBuilder& ParamBuilder::min(double v, bool exclusive) { spec().min = v; spec().min_exclusive = exclusive; return *this; }
ParamBuilder& ParamBuilder::max(double v, bool exclusive) { spec().max = v; spec().max_exclusive = exclusive; return *this; }

ParamBuilder ParamTable::add(ParamSpec s) {
  specs_.push_back(std::move(s));
  return ParamBuilder(*this, specs_.size() - 1);
}
ParamBuilder ParamTable::number(const std::string& n, units::Dim d, const std::string& m) {
  return add({.name = n, .type = ParamType::number, .meaning = m, .dim = d});
}
ParamBuilder ParamTable::integer(const std::string& n, const std::string& m) {
  return add({.name = n, .type = ParamType::integer, .meaning = m});
}
ParamBuilder ParamTable::boolean(const std::string& n, const std::string& m) {
  return add({.name = n, .type = ParamType::boolean, .meaning = m});
}
ParamBuilder ParamTable::choice(const std::string& n, std::vector<std::string> c, const std::string& m) {
  return add({.name = n, .type = ParamType::choice, .meaning = m, .choices = std::move(c)});
}
ParamBuilder ParamTable::string(const std::string& n, const std::string& m) {
  return add({.name = n, .type = ParamType::string, .meaning = m});
}
ParamBuilder ParamTable::string_list(const std::string& n, const std::string& m) {
  return add({.name = n, .type = ParamType::string_list, .meaning = m});
}
ParamBuilder ParamTable::block(const std::string& n, const std::string& m) {
  return add({.name = n, .type = ParamType::block, .meaning = m});
}
ParamBuilder ParamTable::block_list(const std::string& n, const std::string& m) {
  return add({.name = n, .type = ParamType::block_list, .meaning = m});
}
ParamBuilder ParamTable::block_or_list(const std::string& n, const std::string& m) {
  return add({.name = n, .type = ParamType::block_or_list, .meaning = m});
}

Params ParamTable::read(ConfigNode node, const std::vector<std::string>& selectors) const {
  if (!node.defined()) {
    node.yaml() = YAML::Node(YAML::NodeType::Map);
  } else if (!node.is_map()) {
    node.fail("expected a map of parameters");
  }
  Params out;
  out.block_ = node;
  for (const std::string& key : node.keys()) {
    bool known = std::find(selectors.begin(), selectors.end(), key) != selectors.end();
    for (const auto& s : specs_) known = known || s.name == key;
    if (!known) {
      std::string names;
      for (const auto& s : specs_) names += (names.empty() ? "" : ", ") + s.name;
      node.child(key).fail("unknown key, expected one of: " + names);
    }
  }
  for (const auto& s : specs_) {
    ConfigNode v = node.child(s.name);
    // `key:` with nothing after it is a value forgotten, not a request for the default.
    if (v.yaml().IsNull() && node.has(s.name)) v.fail("has no value, expected " + (s.type == ParamType::number ? "a number in " + units::si_name(s.dim) : s.meaning));
    if (!v.defined()) {
      if (s.default_value) {
        node.yaml()[s.name] = YAML::Clone(*s.default_value);
        v = node.child(s.name);
      } else if (s.optional) {
        continue;
      } else {
        v.fail("missing required key (" + s.meaning + ")");
      }
    }
    out.nodes_[s.name] = v;
    switch (s.type) {
      case ParamType::number: {
        double x = v.as_number(s.dim);
        if (const std::string why = s.number_error(x); !why.empty()) v.fail(why);
        out.values_[s.name] = x;
        break;
      }
      case ParamType::integer: {
        int64_t x = v.as_integer();
        if ((s.min && x < *s.min) || (s.max && x > *s.max))
          v.fail("value " + std::to_string(x) + " is out of range, expected " + s.range_text());
        out.values_[s.name] = x;
        break;
      }
      case ParamType::boolean: out.values_[s.name] = v.as_bool(); break;
      case ParamType::string: out.values_[s.name] = v.as_string(); break;
      case ParamType::choice: {
        std::string x = v.as_string();
        if (std::find(s.choices.begin(), s.choices.end(), x) == s.choices.end())
          v.fail("'" + x + "' is not allowed, expected one of: " + s.range_text());
        out.values_[s.name] = x;
        break;
      }
      case ParamType::string_list: {
        std::vector<std::string> xs;
        if (v.is_scalar()) {
          xs.push_back(v.as_string());
        } else if (v.is_sequence()) {
          for (size_t i = 0; i < v.size(); ++i) xs.push_back(v.at(i).as_string());
        } else {
          v.fail("expected a name or a list of names");
        }
        out.values_[s.name] = xs;
        break;
      }
      case ParamType::block:
        if (!v.is_map()) v.fail("expected a map");
        break;
      case ParamType::block_list:
        if (!v.is_sequence()) v.fail("expected a list");
        break;
      case ParamType::block_or_list:
        if (!v.is_sequence() && !v.is_map()) v.fail("expected a map or a list of maps");
        break;
    }
  }
  return out;
}

std::string ParamTable::markdown() const {
  std::string s = "| name | meaning | unit | default | range |\n|---|---|---|---|---|\n";
  for (const auto& p : specs_)
    s += "| " + p.name + " | " + p.meaning + " | " + p.unit_text() + " | " + p.default_text() + " | " + p.range_text() + " |\n";
  return s;
}

// ---------------------------------------------------------------------------------------------------------

bool Params::has(const std::string& n) const {
  auto it = values_.find(n);
  return it != values_.end() && !std::holds_alternative<std::monostate>(it->second);
}
double Params::num(const std::string& n) const { return std::get<double>(values_.at(n)); }
int64_t Params::integer(const std::string& n) const { return std::get<int64_t>(values_.at(n)); }
bool Params::flag(const std::string& n) const { return std::get<bool>(values_.at(n)); }
const std::string& Params::str(const std::string& n) const { return std::get<std::string>(values_.at(n)); }
const std::vector<std::string>& Params::list(const std::string& n) const {
  return std::get<std::vector<std::string>>(values_.at(n));
}
ConfigNode Params::node(const std::string& n) const {
  auto it = nodes_.find(n);
  return it != nodes_.end() ? it->second : block_.child(n);
}

}  // namespace rockdem
