// OpenGL implementation of ui::LayerCache: renders a draw list into a
// texture through the ImGui OpenGL3 backend and keeps it until the key changes.
#pragma once

#include "ui/app_state.h"

namespace ms::app {

class GlLayerCache : public ui::LayerCache {
 public:
  ~GlLayerCache() override;
  void* get(std::uint64_t key, Vec2 origin, Vec2 size, const std::function<void(void*)>& fill) override;
  int redraws = 0;  // how often the layer was re-rendered (for the benchmark)

 private:
  unsigned fbo_ = 0, texture_ = 0;
  int width_ = 0, height_ = 0;
  std::uint64_t key_ = 0;
  bool valid_ = false;
};

}  // namespace ms::app
