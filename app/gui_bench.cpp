#include "app/gui_bench.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include <nlohmann/json.hpp>

#include "ui/commands.h"

namespace ms::app {

void fillBenchSketch(ui::AppState& s) {
  // 100 wavy strokes of 100 points spread over the three figures.
  Figure* figs[3] = {&s.doc.tpose, &s.doc.initial, &s.doc.closing};
  for (int k = 0; k < 100; ++k) {
    Stroke st;
    double cx = 250 + 500 * (k % 3), cy = 150 + 7 * k;
    for (int i = 0; i < 100; ++i) {
      double t = i / 99.0;
      st.points.push_back({cx - 150 + 300 * t, cy + 20 * std::sin(6 * t + k), t * 0.8, 0.3 + 0.7 * t, 0, 0});
    }
    figs[k % 3]->strokes.push_back(std::move(st));
  }
  for (int f = 0; f < 3; ++f)
    for (int j = 0; j < kSketchJointCount; ++j)
      figs[f]->set(SketchJoint(j), {250.0 + 500 * f + 10 * j, 300.0 + 25 * j});
  for (SketchJoint j : {SketchJoint::l_wrist, SketchJoint::r_ankle}) {
    Trajectory t{j, {}, ""};
    Vec2 p = s.doc.initial.at(j);
    for (int i = 0; i < 50; ++i) t.points.push_back({p.x + 6 * i, p.y - 2 * i, i * 0.02, 1, 0, 0});
    s.doc.trajectories.push_back(std::move(t));
  }
  s.playing = true;  // the 3D view animates during the benchmark
  ui::setStep(s, ui::WorkflowStep::labels);
}

void printBenchJson(const ui::AppState& s, std::vector<double> cpu, std::vector<double> wall, int inkLayerRedraws) {
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  // The first frames build fonts and shaders: leave out the first 10.
  if (cpu.size() > 20) cpu.erase(cpu.begin(), cpu.begin() + 10), wall.erase(wall.begin(), wall.begin() + 10);
  auto p95 = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[size_t(0.95 * (v.size() - 1))];
  };
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  nlohmann::json j{{"benchmark", "gui_frame"},
                   {"frames_measured", cpu.size()},
                   {"ink_points", ui::totalInkPoints(s.doc)},
                   {"library_clips", s.clips.size()},
                   {"library_path", s.libraryPath},
                   {"median_cpu_ms_per_frame", 1000 * median(cpu)},
                   {"p95_cpu_ms_per_frame", 1000 * p95(cpu)},
                   {"median_wall_ms_per_frame", 1000 * median(wall)},
                   {"cpu_time_is",
                    "UI thread CPU time (CLOCK_THREAD_CPUTIME_ID) from event poll to glFinish after swap; "
                    "llvmpipe rasteriser threads not included"},
                   {"gl_renderer", renderer ? renderer : "?"},
                   {"hardware_threads", std::thread::hardware_concurrency()},
                   {"ink_layer_redraws", inkLayerRedraws},
                   {"target_ms", 8}};
  std::printf("%s\n", j.dump(2).c_str());
}

}  // namespace ms::app
