#include "framework/recorder.hpp"
#include "framework/registry.hpp"

namespace rockdem {

void register_series(Catalog& c);
void register_events(Catalog& c);
void register_report(Catalog& c);
void register_specimen_report(Catalog& c);
void register_xdmf(Catalog& c);

void register_recorders(Catalog& c) {
  register_series(c);
  register_events(c);
  register_report(c);
  register_specimen_report(c);
  register_xdmf(c);
}

}  // namespace rockdem
