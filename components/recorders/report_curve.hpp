#pragma once
// curve.csv, the report's points (one row per record step): its columns in file order, and the row writer and
// reader that a run and its resume share.
#include <array>
#include <cstdlib>
#include <istream>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "framework/errors.hpp"

namespace rockdem {

inline constexpr std::array<const char*, 15> curve_columns = {
    "axial_strain", "lateral_strain", "stress", "bond_breaks", "platen_ratio", "platen_force", "time",
    "kinetic_to_strain_energy", "interior_axial_strain", "interior_lateral_strain", "platen_contacts",
    "platen_contact_arc", "platen_contact_offset", "interior_axial_stress", "interior_lateral_stress"};
using CurveColumns = std::array<std::vector<double>*, curve_columns.size()>;

// Each column's last value, as one row.
inline void write_curve_row(std::ostream& row, const CurveColumns& cols) {
  for (size_t k = 0; k < cols.size(); ++k) row << (k ? "," : "") << cols[k]->back();
  row << "\n";
}

// The rows that follow the header into the columns ("nan" reads as NaN); a short row is a run begun by an older
// rockdem, which cannot be resumed.
inline void read_curve_rows(std::istream& lines, const CurveColumns& cols, const std::string& path) {
  for (std::string line; std::getline(lines, line);) {
    std::istringstream row(line);
    std::vector<double> v;
    for (std::string cell; v.size() < cols.size() && std::getline(row, cell, ',');) v.push_back(std::strtod(cell.c_str(), nullptr));
    if (v.size() < cols.size())
      throw ConfigError(path + ": a row has " + std::to_string(v.size()) + " columns, not " + std::to_string(cols.size()) +
                        " (a run begun by an older rockdem: start it afresh)");
    for (size_t k = 0; k < cols.size(); ++k) cols[k]->push_back(v[k]);
  }
}

}  // namespace rockdem
