// Wires the retrieval library into the Find-motion step when it is built:
// sets AppState::retrieve, or leaves it empty (the step then says retrieval
// is not available yet).
#pragma once

#include "ui/app_state.h"

namespace ms::app {

void wireRetrieval(ui::AppState& s);

}  // namespace ms::app
