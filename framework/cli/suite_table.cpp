// The table that sets a suite's (or a comparison's) properties beside the lab targets and their bands.
#include <cmath>
#include <sstream>

#include "framework/cli/suite_parts.hpp"

namespace rockdem::suite {

namespace {

// Display: the unit each property is shown in.
struct Shown {
  const char* key;
  const char* label;
  double scale;
  const char* unit;
};
const Shown shown[] = {
    {"young_modulus", "E", 1e9, "GPa"},
    {"poisson_ratio", "ν", 1, ""},
    {"young_modulus_interior", "E, interior", 1e9, "GPa"},
    {"poisson_ratio_interior", "ν, interior", 1, ""},
    {"initial_tangent_modulus", "initial tangent modulus (5–20 % of UCS)", 1e9, "GPa"},
    {"tangent_modulus_at_half_peak", "tangent modulus at 50 % of UCS", 1e9, "GPa"},
    {"secant_modulus_at_half_peak", "secant modulus at 50 % of UCS", 1e9, "GPa"},
    {"broken_bond_fraction_at_half_peak", "bonds broken by 50 % of UCS", 1, ""},
    {"ucs", "UCS", 1e6, "MPa"},
    {"crack_initiation_ratio", "σ_ci / UCS", 1, ""},
    {"crack_initiation_ratio_bond_breakage", "σ_ci (bond breakage) / UCS", 1, ""},
    {"crack_damage_ratio", "σ_cd / UCS", 1, ""},
    {"brazilian_strength", "Brazilian σ_t", 1e6, "MPa"},
    {"direct_tensile_strength", "direct tensile strength", 1e6, "MPa"},
    {"friction_angle", "friction angle φ", 1, "°"},
    {"cohesion", "cohesion c", 1e6, "MPa"},
    {"envelope_r2", "R² of the envelope fit", 1, ""},
    {"ucs_to_tensile_ratio", "σ_c / σ_t (Brazilian)", 1, ""},
    {"ucs_to_direct_tensile_ratio", "σ_c / σ_t (direct tension)", 1, ""},
};

}  // namespace

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

std::string flags_text(const Json& report) {
  if (!report.is_object() || !report.contains("flags") || !report["flags"].is_array() || report["flags"].empty()) return "–";
  std::string out;
  for (const auto& f : report["flags"]) out += (out.empty() ? "" : ", ") + f.get<std::string>();
  return out;
}

namespace {

// Whether a value is within the target's band: a relative or absolute tolerance, a range or a minimum.
std::string verdict(const YAML::Node& t, double v) {
  if (!t || !std::isfinite(v)) return "";
  if (t["range"]) return v >= t["range"][0].as<double>() && v <= t["range"][1].as<double>() ? "yes" : "no";
  if (t["minimum"]) return v >= t["minimum"].as<double>() ? "yes" : "no";
  if (!t["tolerance"]) return "";
  const double target = t["value"].as<double>(), tol = t["tolerance"].as<double>();
  const bool relative = !t["relative"] || t["relative"].as<bool>();
  return std::abs(v - target) <= (relative ? tol * std::abs(target) : tol) ? "yes" : "no";
}

std::string band(const YAML::Node& t, const Shown& s) {
  if (!t) return "";
  if (t["range"]) return fmt(t["range"][0].as<double>() / s.scale) + "–" + fmt(t["range"][1].as<double>() / s.scale);
  if (t["minimum"]) return "≥ " + fmt(t["minimum"].as<double>() / s.scale);
  if (!t["tolerance"]) return "";
  const bool relative = !t["relative"] || t["relative"].as<bool>();
  return "± " + (relative ? fmt(100 * t["tolerance"].as<double>()) + " %" : fmt(t["tolerance"].as<double>() / s.scale));
}

}  // namespace

std::string table(const std::vector<std::string>& columns, const std::vector<Properties>& props, const YAML::Node& targets) {
  std::ostringstream md;
  md << "| property |";
  for (const auto& c : columns) md << " " << c << " |";
  md << " lab | band |";
  for (const auto& c : columns) md << " " << c << " / lab | " << c << " in band |";
  md << " source |\n|---|";
  for (size_t k = 0; k < columns.size(); ++k) md << "---|";
  md << "---|---|";
  for (size_t k = 0; k < columns.size(); ++k) md << "---|---|";
  md << "---|\n";
  for (const Shown& s : shown) {
    bool any = false;
    for (const auto& p : props) any = any || p.count(s.key);
    if (!any) continue;
    const YAML::Node t = targets ? targets[s.key] : YAML::Node();
    const double lab = t && t["value"] && t["value"].IsScalar() ? t["value"].as<double>() : std::nan("");
    md << "| " << s.label << (s.unit[0] ? std::string(" [") + s.unit + "]" : "") << " |";
    // A Brazilian test that did not split through the centre is shown, marked, and judged invalid.
    auto invalid = [&](const Properties& p) { return std::string(s.key) == "brazilian_strength" && brazilian_failed_off_centre(p); };
    for (const auto& p : props)
      md << " " << fmt(p.count(s.key) ? p.at(s.key) / s.scale : std::nan("")) << (invalid(p) ? " (failed under a platen)" : "") << " |";
    md << " " << fmt(lab / s.scale) << " | " << band(t, s) << " |";
    for (const auto& p : props) {
      const double v = p.count(s.key) ? p.at(s.key) : std::nan("");
      md << " " << fmt(v / lab, 3) << " | " << (invalid(p) ? "invalid" : verdict(t, v)) << " |";
    }
    md << " " << (t && t["source"] ? t["source"].Scalar() : "") << " |\n";
  }
  return md.str();
}

}  // namespace rockdem::suite
