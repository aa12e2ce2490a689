#include "framework/config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>

#include "framework/errors.hpp"
#include "framework/locations.hpp"
#include "framework/lua_sandbox.hpp"
#include "framework/yaml_checks.hpp"

namespace rockdem {

namespace {

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Null: return "nothing";
    default: return "nothing";
  }
}

}  // namespace

ConfigNode ConfigNode::child(const std::string& key) const {
  // A mutable handle, so that a default written into a missing child lands in the resolved tree.
  YAML::Node handle = node_;
  YAML::Node c = node_.IsMap() ? handle[key] : YAML::Node(YAML::NodeType::Undefined);
  ConfigNode out(c, src_, join_path(path_, key));
  out.mark_ = (c.IsDefined() && c.Mark().line >= 0) ? c.Mark() : mark_;
  return out;
}

ConfigNode ConfigNode::at(size_t index) const {
  YAML::Node handle = node_;
  YAML::Node c = handle[index];
  ConfigNode out(c, src_, path_ + "[" + std::to_string(index) + "]");
  out.mark_ = c.Mark().line >= 0 ? c.Mark() : mark_;
  return out;
}

std::vector<std::string> ConfigNode::keys() const {
  std::vector<std::string> out;
  if (!node_.IsMap()) return out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

std::string ConfigNode::where() const {
  if (!src_) return "(state file)";
  // A value that came from --set is reported as such: it has no line in the file.
  // A node a --set created on its way to a deeper key (--set specimen.bogus.x=1 makes specimen.bogus) has no
  // mark of its own, and is the --set's too.
  const bool created = node_.IsDefined() && node_.Mark().line < 0;
  for (const auto& [key, text] : src_->overrides) {
    if (path_ == key || path_.starts_with(key + ".") || path_.starts_with(key + "[") || (created && key.starts_with(path_ + ".")))
      return src_->file + ": --set " + key + "=" + text;
  }
  // A value put in by $name is reported where $name was written.
  for (const auto& [key, mark] : src_->from_vars)
    if (path_ == key || path_.starts_with(key + ".") || path_.starts_with(key + "["))
      return src_->file + ":" + std::to_string(mark.line + 1) + ":" + std::to_string(mark.column + 1);
  std::string file = src_->file;
  for (const auto& [key, from] : src_->included)
    if (path_ == key || path_.starts_with(key + ".") || path_.starts_with(key + "[")) file = from;
  if (mark_.line < 0) return file;
  return file + ":" + std::to_string(mark_.line + 1) + ":" + std::to_string(mark_.column + 1);
}

void ConfigNode::fail(const std::string& message) const {
  std::string key = path_.empty() ? "(top level)" : path_;
  throw ConfigError(where() + ": " + key + ": " + message);
}

std::string ConfigNode::as_string() const {
  if (!defined()) fail("missing, expected a string");
  if (!node_.IsScalar()) fail(std::string("is ") + type_name(node_) + ", expected a string");
  return node_.Scalar();
}

double ConfigNode::as_number(const units::Dim& dim) const {
  if (!defined()) fail("missing, expected a number in " + units::si_name(dim));
  if (!node_.IsScalar()) fail(std::string("is ") + type_name(node_) + ", expected a number in " + units::si_name(dim));
  bool has_unit = false;
  units::Quantity q;
  try {
    q = units::parse(node_.Scalar(), has_unit);
  } catch (const std::invalid_argument& e) {
    fail("'" + node_.Scalar() + "': " + e.what() + " (expected a quantity in " + units::si_name(dim) + ")");
  }
  if (has_unit && !(q.dim == dim))
    fail("'" + node_.Scalar() + "' has dimension " + units::si_name(q.dim) + ", expected " + units::si_name(dim));
  if (!std::isfinite(q.value)) fail("'" + node_.Scalar() + "' is not a finite number");
  return q.value;
}

int64_t ConfigNode::as_integer() const {
  if (!defined() || !node_.IsScalar()) fail("expected a whole number");
  const std::string& s = node_.Scalar();
  try {
    size_t used = 0;
    // Accept 1e5-style whole numbers: step counts are often written that way.
    double d = std::stod(s, &used);
    if (used != s.size() || d != std::floor(d) || std::abs(d) > 9.0e15) throw std::invalid_argument(s);
    return static_cast<int64_t>(d);
  } catch (const std::exception&) {
    fail("'" + s + "' is not a whole number");
  }
}

bool ConfigNode::as_bool() const {
  if (!defined() || !node_.IsScalar()) fail("expected true or false");
  const std::string& s = node_.Scalar();
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail("'" + s + "' is not true or false");
}

// ---------------------------------------------------------------------------------------------------------

std::vector<std::string> vars_overrides(const ConfigNode& vars) {
  std::vector<std::string> sets;
  if (!vars.defined()) return sets;
  if (!vars.is_map()) vars.fail("expected a map of name: value");
  for (const auto& k : vars.keys()) {
    YAML::Emitter em;
    em << YAML::Flow << vars.child(k).yaml();
    sets.push_back("vars." + k + "=" + em.c_str());
  }
  return sets;
}

ConfigNode ConfigTree::from_yaml(YAML::Node root, const std::string& label) {
  auto src = std::make_shared<SourceInfo>();
  src->file = label;
  ConfigNode n(root, src, "");
  n.mark_ = root.Mark();
  return n;
}

namespace {

// `law: NAME` takes the blocks of a law's parameter set from laws/NAME.yaml (or from the file NAME names):
// contact_law, wall_contact_law, group_contact_law. The file is looked up beside the scenario, then in the
// shipped scenario folders, then in ROCKDEM_PATH (find_scenario_file). A key the scenario itself sets inside
// contact_law (or by --set) wins over the file's, so a calibrated set can be varied one parameter at a time.
void include_law_file(YAML::Node& root, const std::string& scenario_path, SourceInfo& src) {
  if (!root["law"].IsDefined() || root["suite"].IsDefined()) return;  // a suite hands its law to its tests
  const YAML::Node law = root["law"];
  const std::string where = src.overrides.count("law") ? scenario_path + ": --set law=" + src.overrides.at("law")
                                                        : scenario_path + ":" + std::to_string(law.Mark().line + 1) + ":" +
                                                              std::to_string(law.Mark().column + 1);
  if (!law.IsScalar()) throw ConfigError(where + ": law: expected the name of a law parameter file");
  const std::filesystem::path folder = root["scenario_folder"].IsDefined() && root["scenario_folder"].IsScalar()
                                           ? std::filesystem::path(root["scenario_folder"].Scalar())
                                           : std::filesystem::path(scenario_path).parent_path();
  const FileSearch search = find_scenario_file(folder, law_file_name(law.Scalar()));
  if (search.found.empty()) throw ConfigError(where + ": law: " + missing_law_message(law.Scalar(), search));
  const std::filesystem::path file = search.found;
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw ConfigError(file.string() + ":" + std::to_string(e.mark.line + 1) + ": (yaml): " + yaml_error_text(e));
  }
  check_yaml_tree(doc, file.string());
  if (!doc.IsMap() || !doc["contact_law"].IsMap())
    throw ConfigError(file.string() + ":1:1: (top level): a law file needs a contact_law block");
  for (const auto& it : doc) {
    const std::string key = it.first.Scalar();
    if (key != "contact_law" && key != "wall_contact_law" && key != "group_contact_law" && key != "description")
      throw ConfigError(file.string() + ":" + std::to_string(it.first.Mark().line + 1) + ":1: " + key +
                        ": a law file holds contact_law, wall_contact_law, group_contact_law and description only");
  }
  for (const char* key : {"contact_law", "wall_contact_law", "group_contact_law"}) {
    if (!doc[key].IsDefined()) continue;
    YAML::Node mine = root[key];
    if (key == std::string("contact_law") && mine.IsDefined() && mine.IsMap()) {
      // Built from the file's own nodes (a clone would lose their line numbers).
      YAML::Node merged(YAML::NodeType::Map);
      for (const auto& it : doc[key]) {
        merged[it.first.Scalar()] = it.second;
        src.included[std::string(key) + "." + it.first.Scalar()] = file.string();
      }
      for (const auto& it : mine) {
        merged[it.first.Scalar()] = it.second;
        src.included.erase(std::string(key) + "." + it.first.Scalar());
      }
      root[key] = merged;
    } else if (!mine.IsDefined()) {
      root[key] = doc[key];
      src.included[key] = file.string();
    }
  }
}

// Length of the var name that starts at t[k] (letters, digits, '_', not starting with a digit); 0 if none.
size_t var_name_length(const std::string& t, size_t k) {
  size_t n = 0;
  while (k + n < t.size() && (std::isalnum(static_cast<unsigned char>(t[k + n])) || t[k + n] == '_')) ++n;
  return (n > 0 && !std::isdigit(static_cast<unsigned char>(t[k]))) ? n : 0;
}

// The var a whole value names (`$n` or `${n}`), or "" when the value is not exactly one reference.
std::string whole_reference(const YAML::Node& v) {
  if (!v.IsScalar()) return "";
  const std::string& t = v.Scalar();
  if (t.size() < 2 || t[0] != '$') return "";
  if (t[1] == '{') {
    const size_t n = var_name_length(t, 2);
    return (n > 0 && t.size() == n + 3 && t.back() == '}') ? t.substr(2, n) : "";
  }
  const size_t n = var_name_length(t, 1);
  return (n > 0 && t.size() == n + 1) ? t.substr(1) : "";
}

// `vars: {confining: 5 MPa}` at the top level, and `$confining` as any value: one number a scenario is
// about, stated once and varied with --set vars.confining=10MPa (a suite varies it per test). A whole value
// `$name` (or `${name}`) takes the var's value, of any type; inside a longer string (`file: chain$n.txt`,
// `${n}mm`) a reference takes the var's text; `$$` is a literal `$`.
void substitute_vars(YAML::Node& root, const std::string& path, SourceInfo& src) {
  const YAML::Node vars = root["vars"];
  auto loc = [&](const YAML::Mark& m) { return path + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1); };
  if (vars.IsDefined() && !vars.IsMap()) {
    YAML::Mark at = vars.Mark();  // an empty value has no place of its own (it may sit at the end of the file): the key's
    for (const auto& kv : root)
      if (kv.first.IsScalar() && kv.first.Scalar() == "vars") at = kv.first.Mark();
    throw ConfigError(loc(at) + ": vars: expected a map of name: value");
  }
  // The value $name stands for; a var may name another var, but not in a cycle.
  // A var's own text may hold references too (`out: runs/${name}`): it is expanded where it is used, whole or
  // inside a string alike; `depth` stops a cycle through strings (`a: x$a`).
  std::function<YAML::Node(const YAML::Node&, const YAML::Mark&, const std::string&)> interpolate;
  int depth = 0;
  auto value_of = [&](std::string name, const YAML::Mark& mark, const std::string& at) {
    std::string chain;
    std::vector<std::string> seen;
    YAML::Node v;
    while (!name.empty()) {
      chain += (chain.empty() ? "$" : " -> $") + name;
      if (std::find(seen.begin(), seen.end(), name) != seen.end())
        throw ConfigError(loc(mark) + ": " + at + ": a cycle of vars (" + chain + "), expected a var that has a value");
      seen.push_back(name);
      if (!vars.IsDefined() || !vars[name].IsDefined())
        throw ConfigError(loc(mark) + ": " + at + ": no variable '" + name + "' in vars");
      v.reset(vars[name]);
      name = whole_reference(v);
    }
    src.from_vars[at] = mark;
    if (v.IsScalar() && v.Scalar().find('$') != std::string::npos) return interpolate(v, mark, at);
    return YAML::Clone(v);
  };
  interpolate = [&](const YAML::Node& use, const YAML::Mark& mark, const std::string& at) {
    if (++depth > 32) throw ConfigError(loc(mark) + ": " + at + ": a cycle of vars through strings, expected a var that has a value");
    const std::string t = use.Scalar();
    std::string out;
    for (size_t k = 0; k < t.size(); ++k) {
      if (t[k] != '$') {
        out += t[k];
        continue;
      }
      if (k + 1 < t.size() && t[k + 1] == '$') {
        out += '$';
        ++k;
        continue;
      }
      const bool braced = k + 1 < t.size() && t[k + 1] == '{';
      const size_t start = k + 1 + (braced ? 1 : 0), n = var_name_length(t, start);
      if (n == 0 || (braced && (start + n >= t.size() || t[start + n] != '}')))
        throw ConfigError(loc(mark) + ": " + at + ": '$' must start a var ($name or ${name}); write $$ for a literal $");
      const std::string name = t.substr(start, n);
      const YAML::Node v = value_of(name, mark, at);
      if (!v.IsScalar())
        throw ConfigError(loc(mark) + ": " + at + ": the var '" + name + "' is " + type_name(v) +
                          "; only a single value can go inside a string");
      out += v.Scalar();
      k = start + n - 1 + (braced ? 1 : 0);
    }
    --depth;
    return YAML::Node(out);
  };
  std::function<void(YAML::Node&, const std::string&)> substitute = [&](YAML::Node& slot, const std::string& at) {
    if (const std::string name = whole_reference(slot); !name.empty()) slot = value_of(name, slot.Mark(), at);
    else if (slot.IsScalar() && slot.Scalar().find('$') != std::string::npos) slot = interpolate(slot, slot.Mark(), at);
  };
  std::function<void(YAML::Node, const std::string&)> walk = [&](YAML::Node n, const std::string& at) {
    if (n.IsMap()) {
      for (auto it = n.begin(); it != n.end(); ++it) {
        const std::string key = it->first.Scalar();
        if (at.empty() && key == "vars") continue;
        // A yaml-cpp node is a handle: assigning to the copy rewrites the value in the tree.
        YAML::Node value = it->second;
        if (value.IsScalar()) substitute(value, join_path(at, key));
        else walk(value, join_path(at, key));
      }
    } else if (n.IsSequence()) {
      for (size_t k = 0; k < n.size(); ++k) {
        const std::string here = at + "[" + std::to_string(k) + "]";
        YAML::Node item = n[k];
        if (item.IsScalar()) substitute(item, here);
        else walk(item, here);
      }
    }
  };
  walk(root, "");
}

}  // namespace

std::string set_var_name(const std::string& key) {
  if (!key.starts_with("vars.")) return "";
  const std::string rest = key.substr(5);
  return rest.substr(0, rest.find('.'));
}

ConfigNode ConfigTree::load_file(const std::string& path, const std::vector<std::string>& sets, bool unsafe_lua) {
  auto src = std::make_shared<SourceInfo>();
  src->file = path;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw ConfigError(path + ": cannot open scenario file: " +
                      (std::filesystem::exists(path, ec) ? "not a regular file" : "no such file"));
  YAML::Node root;
  if (path.ends_with(".lua")) {
    root = lua::load_scenario(path, unsafe_lua);
  } else {
    std::ifstream in(path);
    if (!in) throw ConfigError(path + ": cannot open scenario file");
    try {
      root = YAML::Load(in);
    } catch (const YAML::Exception& e) {
      throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                        ": (yaml): " + yaml_error_text(e));
    }
    check_yaml_tree(root, path);
  }
  if (!root.IsMap())
    throw ConfigError(path + ":1:1: (top level): a scenario must be a map of keys, found " +
                      std::string(root.IsNull() ? "an empty file" : type_name(root)));

  // A --set of a var the file does not declare would change nothing, silently (a misspelt name runs the
  // default): it is an error, naming the vars there are.
  std::vector<std::string> declared;
  auto declare = [&](const YAML::Node& vars) {
    declared.clear();
    if (vars.IsMap())
      for (const auto& kv : vars) declared.push_back(kv.first.as<std::string>());
  };
  declare(root["vars"]);
  for (const std::string& s : sets) {
    auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(path + ": --set " + s + ": expected key.path=value");
    std::string key = s.substr(0, eq), text = s.substr(eq + 1);
    if (const std::string name = set_var_name(key);
        !name.empty() && std::find(declared.begin(), declared.end(), name) == declared.end()) {
      std::string known;
      for (const auto& d : declared) known += (known.empty() ? "" : ", ") + d;
      throw ConfigError(path + ": --set " + s + ": the scenario has no var '" + name + "'" +
                        (known.empty() ? std::string(" (it has no vars)") : ", expected one of: " + known));
    }
    YAML::Node value;
    try {
      value = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw ConfigError(path + ": --set " + s + ": value is not valid YAML: " + e.msg);
    }
    if (key == "vars") declare(value);  // the whole block replaced: its names are the ones a later --set may set
    // Walk the dotted path; list elements are addressed by their index ("phases.1.stop.steps").
    YAML::Node cur = root;
    std::string walked;
    size_t start = 0;
    while (true) {
      auto dot = key.find('.', start);
      std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
      bool last = dot == std::string::npos;
      if (part.empty()) throw ConfigError(path + ": --set " + s + ": empty key in path");
      if (cur.IsSequence()) {
        size_t idx = 0;
        try {
          idx = std::stoul(part);
        } catch (...) {
          throw ConfigError(path + ": --set " + s + ": '" + walked + "' is a list, expected an index");
        }
        if (idx >= cur.size())
          throw ConfigError(path + ": --set " + s + ": index " + part + " is past the end of '" + walked + "'");
        if (last) {
          cur[idx] = value;
          break;
        }
        YAML::Node next = cur[idx];
        cur.reset(next);
      } else {
        if (cur.IsDefined() && !cur.IsMap() && !cur.IsNull())
          throw ConfigError(path + ": --set " + s + ": '" + walked + "' is not a map");
        if (last) {
          cur[part] = value;
          break;
        }
        YAML::Node next = cur[part];
        cur.reset(next);
      }
      walked = join_path(walked, part);
      start = dot + 1;
    }
    // Paths in error messages use [i] for list elements.
    std::string shown;
    std::istringstream parts(key);
    std::string part;
    while (std::getline(parts, part, '.')) {
      bool index = !part.empty() && std::all_of(part.begin(), part.end(), ::isdigit);
      shown = index ? shown + "[" + part + "]" : join_path(shown, part);
    }
    src->overrides[shown] = text;
  }
  include_law_file(root, path, *src);
  substitute_vars(root, path, *src);
  ConfigNode n(root, src, "");
  n.mark_ = root.Mark();
  return n;
}

}  // namespace rockdem
