#include "framework/units.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <unordered_map>

namespace rockdem::units {

namespace {

struct UnitDef {
  double factor;
  Dim dim;
};

// Every SI prefix on every SI unit (TPa, mN, µs, kHz, mrad...); "u" and both Unicode micro signs mean micro.
const std::unordered_map<std::string, UnitDef>& unit_table() {
  static const std::unordered_map<std::string, UnitDef> table = [] {
    const std::pair<const char*, double> prefixes[] = {
        {"Q", 1e30}, {"R", 1e27}, {"Y", 1e24}, {"Z", 1e21}, {"E", 1e18}, {"P", 1e15}, {"T", 1e12}, {"G", 1e9},
        {"M", 1e6},  {"k", 1e3},  {"h", 1e2},  {"da", 1e1}, {"d", 1e-1}, {"c", 1e-2}, {"m", 1e-3}, {"u", 1e-6},
        {"\u00b5", 1e-6}, {"\u03bc", 1e-6}, {"n", 1e-9}, {"p", 1e-12}, {"f", 1e-15}, {"a", 1e-18}, {"z", 1e-21},
        {"y", 1e-24}, {"r", 1e-27}, {"q", 1e-30}};
    // The gram, not the kilogram, takes the prefixes; its factor is in kilograms.
    const std::pair<const char*, UnitDef> si[] = {{"m", {1, length}}, {"g", {1e-3, mass}}, {"s", {1, time}},
                                                  {"Hz", {1, rate}},  {"N", {1, force}},   {"Pa", {1, stress}},
                                                  {"J", {1, energy}}, {"W", {1, energy * rate}}, {"rad", {1, angle}}};
    std::unordered_map<std::string, UnitDef> t;
    for (const auto& [name, def] : si) {
      t[name] = def;
      for (const auto& [prefix, factor] : prefixes) t[std::string(prefix) + name] = {factor * def.factor, def.dim};
    }
    // Units outside SI that the field uses, without prefixes.
    t["t"] = {1e3, mass};
    t["min"] = {60, time};
    t["h"] = {3600, time};
    t["deg"] = {std::numbers::pi / 180.0, angle};
    t["bar"] = {1e5, stress};
    return t;
  }();
  return table;
}

// One factor of a unit expression: a name with an optional integer exponent ("m^3", "s^-1").
UnitDef parse_factor(std::string_view tok) {
  int exponent = 1;
  if (auto caret = tok.find('^'); caret != std::string_view::npos) {
    auto ex = tok.substr(caret + 1);
    auto [ptr, ec] = std::from_chars(ex.data(), ex.data() + ex.size(), exponent);
    if (ec != std::errc() || ptr != ex.data() + ex.size())
      throw std::invalid_argument("bad exponent in unit '" + std::string(tok) + "'");
    tok = tok.substr(0, caret);
  }
  const auto& table = unit_table();
  auto it = table.find(std::string(tok));
  if (it == table.end()) throw std::invalid_argument("unknown unit '" + std::string(tok) + "'");
  return {std::pow(it->second.factor, exponent), it->second.dim.pow(exponent)};
}

// A unit expression: factors joined by '*' or '/' ("kg/m^3", "N*s/m", "/s", "1/s").
UnitDef parse_unit(std::string_view expr) {
  UnitDef total{1, none};
  bool divide = false;
  size_t i = 0;
  if (expr.starts_with("1/")) i = 1;
  while (i < expr.size()) {
    char c = expr[i];
    if (c == '/' || c == '*') {
      divide = (c == '/');
      ++i;
      continue;
    }
    size_t j = i;
    while (j < expr.size() && expr[j] != '/' && expr[j] != '*') ++j;
    UnitDef f = parse_factor(expr.substr(i, j - i));
    if (divide) {
      total.factor /= f.factor;
      total.dim = total.dim * f.dim.pow(-1);
    } else {
      total.factor *= f.factor;
      total.dim = total.dim * f.dim;
    }
    divide = false;
    i = j;
  }
  return total;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string si_name(const Dim& d) {
  if (d == none) return "-";
  if (d == angle) return "rad";
  if (d == stress) return "Pa";
  if (d == force) return "N";
  if (d == stiffness) return "N/m";
  if (d == energy) return "J";
  if (d == density) return "kg/m^3";
  if (d == velocity) return "m/s";
  if (d == rate) return "1/s";
  std::string num, den;
  auto add = [&](const char* name, int e) {
    if (e == 0) return;
    std::string& s = e > 0 ? num : den;
    if (!s.empty()) s += "*";
    s += name;
    // Appended piece by piece: "^" + std::to_string(…) trips GCC 12's -Wrestrict (a false positive in its
    // inlined insert), and a fresh build must show no warning.
    if (std::abs(e) != 1) s.append("^").append(std::to_string(std::abs(e)));
  };
  add("kg", d.mass);
  add("m", d.length);
  add("s", d.time);
  add("rad", d.angle);
  if (num.empty()) num.push_back('1');
  return den.empty() ? num : num + "/" + den;
}

Quantity parse(std::string_view text, bool& has_unit) {
  text = trim(text);
  double value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr == text.data())
    throw std::invalid_argument("expected a number, optionally followed by a unit");
  std::string_view rest = trim(std::string_view(ptr, text.data() + text.size() - ptr));
  has_unit = !rest.empty();
  if (!has_unit) return {value, none};
  UnitDef u = parse_unit(rest);
  return {value * u.factor, u.dim};
}

}  // namespace rockdem::units
