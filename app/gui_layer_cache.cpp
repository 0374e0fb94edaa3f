#define GL_GLEXT_PROTOTYPES 1
#include "app/gui_layer_cache.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cmath>

namespace ms::app {

GlLayerCache::~GlLayerCache() {
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (texture_) glDeleteTextures(1, &texture_);
}

void* GlLayerCache::get(std::uint64_t key, Vec2 origin, Vec2 size, const std::function<void(void*)>& fill) {
  ImGuiIO& io = ImGui::GetIO();
  int w = std::max(1, int(std::lround(size.x * io.DisplayFramebufferScale.x)));
  int h = std::max(1, int(std::lround(size.y * io.DisplayFramebufferScale.y)));
  if (!texture_ || w != width_ || h != height_) {
    if (!texture_) glGenTextures(1, &texture_);
    if (!fbo_) glGenFramebuffers(1, &fbo_);
    GLint prevTex;
    glGetIntegerv(GL_TEXTURE_BINDING_2D, &prevTex);
    glBindTexture(GL_TEXTURE_2D, texture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glBindTexture(GL_TEXTURE_2D, GLuint(prevTex));
    width_ = w, height_ = h;
    valid_ = false;
  }
  if (valid_ && key == key_) return reinterpret_cast<void*>(std::uintptr_t(texture_));

  ImDrawList list(ImGui::GetDrawListSharedData());
  list._ResetForNewFrame();
  list.PushTextureID(io.Fonts->TexID);
  list.PushClipRect(ImVec2(float(origin.x), float(origin.y)),
                    ImVec2(float(origin.x + size.x), float(origin.y + size.y)));
  fill(&list);
  ImDrawList* lists[1] = {&list};
  ImDrawData data;
  data.Valid = true;
  data.CmdLists = lists;
  data.CmdListsCount = 1;
  data.TotalVtxCount = list.VtxBuffer.Size;
  data.TotalIdxCount = list.IdxBuffer.Size;
  data.DisplayPos = ImVec2(float(origin.x), float(origin.y));
  data.DisplaySize = ImVec2(float(size.x), float(size.y));
  data.FramebufferScale = io.DisplayFramebufferScale;

  GLint prevFbo, prevViewport[4];
  glGetIntegerv(GL_FRAMEBUFFER_BINDING, &prevFbo);
  glGetIntegerv(GL_VIEWPORT, prevViewport);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  glViewport(0, 0, w, h);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(&data);
  glBindFramebuffer(GL_FRAMEBUFFER, GLuint(prevFbo));
  glViewport(prevViewport[0], prevViewport[1], prevViewport[2], prevViewport[3]);
  key_ = key;
  valid_ = true;
  ++redraws;
  return reinterpret_cast<void*>(std::uintptr_t(texture_));
}

}  // namespace ms::app
