#pragma once
// The report's crack section: the bond breaks of the loading phase by mode, and as macro-cracks (components/analysis/
// cracks.hpp), the flaws' coalescence and the fragments, to cracks.csv, fragments.csv, report.json and
// report.md, with crack maps (cracks.svg at the end, cracks_at_*.svg at the marked stresses).
#include <sstream>
#include <string>
#include <vector>

#include "components/analysis/cracks.hpp"
#include "components/recorders/position_frames.hpp"
#include "framework/config.hpp"
#include "framework/json.hpp"
#include "framework/simulation.hpp"

namespace rockdem {

struct CrackSettings {
  double link_diameters = 1.5;      // micro-cracks closer than this many mean disc diameters link (0: shared discs only)
  double tip_radius_diameters = 3;  // an initiation within this many mean disc diameters of a tip is at the tip
  double touch_diameters = 1;     // a micro-crack within this many mean disc diameters of a flaw touches it
  size_t min_size = 5;
};

struct CrackInputs {
  size_t first_event = 0;                    // the breaks of the analysed phase start here
  const std::vector<double>* time = nullptr;    // the analysed curve's points: time and stress
  const std::vector<double>* stress = nullptr;
  const std::vector<double>* strain = nullptr;     // the curve's axial strain, for how far a map's frame is from its moment
  const PositionFrames* frames = nullptr;          // the discs' positions through the phase (null: the final ones)
  double mean_diameter = 0;
  std::string dir;
};

// The report recorder's crack_* parameters, and the settings they give.
void add_crack_params(ParamTable& t);
CrackSettings read_crack_settings(const Params& p);

void crack_section(Json& json, std::ostringstream& md, const Simulation& sim, const CrackInputs& in, const CrackSettings& s);

}  // namespace rockdem
