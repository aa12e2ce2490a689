// The report's picture; report_picture.hpp says what it shows.
#include "components/recorders/report_picture.hpp"

#include <algorithm>
#include <cmath>

#include "framework/svg_plot.hpp"

namespace rockdem {

std::string report_picture(const analysis::Curve& curve, const analysis::Marked* mk, const std::string& stress_label,
                           bool compression, bool tension, bool brazilian) {
  svg::Chart curves{"stress against strain, bond breaks", std::string("strain [%] (") + (tension ? "extension" : "compression") + " positive)",
                    stress_label, {}, {}, "cumulative bond breaks", {}};
  svg::Line ax{"axial", {}, {}}, lat{"lateral", {}, {}}, vol{"volumetric", {}, {}}, br{"bond breaks", {}, {}};
  for (size_t k = 0; k < curve.axial_stress.size(); ++k) {
    const double s = curve.axial_stress[k] / 1e6;
    ax.x.push_back(100 * curve.axial_strain[k]), ax.y.push_back(s);
    lat.x.push_back(100 * curve.lateral_strain[k]), lat.y.push_back(s);
    vol.x.push_back(100 * (curve.axial_strain[k] + curve.lateral_strain[k])), vol.y.push_back(s);
    br.x.push_back(100 * curve.axial_strain[k]), br.y.push_back(curve.cracks[k]);
  }
  curves.lines = {ax, lat, vol};
  // The interior strain beside the boundary's, where it was measured at every point.
  const auto& ia = curve.interior_axial_strain;
  const auto& il = curve.interior_lateral_strain;
  if (compression && ia.size() == curve.axial_stress.size() && il.size() == ia.size() &&
      std::all_of(ia.begin(), ia.end(), [](double v) { return std::isfinite(v); }) &&
      std::all_of(il.begin(), il.end(), [](double v) { return std::isfinite(v); })) {
    svg::Line iax{"axial, interior", {}, {}}, ilat{"lateral, interior", {}, {}};
    for (size_t k = 0; k < ia.size(); ++k) {
      iax.x.push_back(100 * ia[k]), iax.y.push_back(ax.y[k]);
      ilat.x.push_back(100 * il[k]), ilat.y.push_back(ax.y[k]);
    }
    curves.lines.push_back(iax), curves.lines.push_back(ilat);
  }
  if (brazilian) curves.lines = {ax};
  curves.right = {br};
  if (mk) {
    const char* names[4] = {"σcc", "σci", "σcd", "peak"};
    for (int k = 0; k < 4; ++k) curves.marks.push_back({100 * mk->stages[size_t(k)].strain_to, names[k]});
  }
  return svg::document({curves}, 720, 420);
}

}  // namespace rockdem
