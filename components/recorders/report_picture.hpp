#pragma once
// The report's picture (report.svg): stress against axial, lateral and volumetric strain (in compression also
// the interior strains), the cumulative bond breaks against the axial strain on a second axis, the stage bounds
// marked (compression).
#include <string>

#include "components/analysis/macro_properties.hpp"

namespace rockdem {

std::string report_picture(const analysis::Curve& curve, const analysis::Marked* mk, const std::string& stress_label,
                           bool compression, bool tension, bool brazilian);

}  // namespace rockdem
