// The GUI frame benchmark (motionsketch --bench-frames N): a synthetic
// 10,000-point drawing on the three figure layers, then one JSON object on
// stdout with the median CPU time per frame of the UI thread.
#pragma once

#include <vector>

#include "ui/app_state.h"

namespace ms::app {

void fillBenchSketch(ui::AppState& s);  // 10,000 ink points, joints on every figure, two trajectories
void printBenchJson(const ui::AppState& s, std::vector<double> cpuSeconds, std::vector<double> wallSeconds,
                    int inkLayerRedraws);

}  // namespace ms::app
