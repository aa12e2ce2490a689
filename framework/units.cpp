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

const std::unordered_map<std::string, UnitDef>& unit_table() {
  static const std::unordered_map<std::string, UnitDef> table = [] {
    std::unordered_map<std::string, UnitDef> t;
    const double deg = std::numbers::pi / 180.0;
    t["m"] = {1, length};      t["km"] = {1e3, length};   t["cm"] = {1e-2, length};
    t["mm"] = {1e-3, length};  t["um"] = {1e-6, length};  t["nm"] = {1e-9, length};
    t["kg"] = {1, mass};       t["g"] = {1e-3, mass};     t["t"] = {1e3, mass};
    t["s"] = {1, time};        t["ms"] = {1e-3, time};    t["us"] = {1e-6, time};
    t["ns"] = {1e-9, time};    t["min"] = {60, time};     t["h"] = {3600, time};
    t["Hz"] = {1, rate};       t["kHz"] = {1e3, rate};
    t["N"] = {1, force};       t["kN"] = {1e3, force};    t["MN"] = {1e6, force};  t["GN"] = {1e9, force};
    t["Pa"] = {1, stress};     t["kPa"] = {1e3, stress};  t["MPa"] = {1e6, stress}; t["GPa"] = {1e9, stress};
    t["J"] = {1, energy};      t["kJ"] = {1e3, energy};
    t["rad"] = {1, angle};     t["deg"] = {deg, angle};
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
    if (std::abs(e) != 1) s += "^" + std::to_string(std::abs(e));
  };
  add("kg", d.mass);
  add("m", d.length);
  add("s", d.time);
  add("rad", d.angle);
  if (num.empty()) num = "1";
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
