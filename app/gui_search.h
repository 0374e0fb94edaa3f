// Wires the histogram search library into the Search tab: sets
// AppState::histogramSearch and AppState::clipHistograms.
#pragma once

#include "ui/app_state.h"

namespace ms::app {

void wireHistogramSearch(ui::AppState& s);

}  // namespace ms::app
