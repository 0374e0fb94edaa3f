// The GUI entry: flags, the GLFW window (OpenGL 3.3 core, HiDPI aware, size
// and layout remembered), Dear ImGui, pen input, the frame loop, autosave,
// the quit prompt, and the headless hooks (--screenshot, --quit-after-frames,
// --bench-frames).
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>
#include <time.h>
#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>

#include "app/gui.h"
#include "app/gui_bench.h"
#include "app/gui_key_queue.h"
#include "app/gui_layer_cache.h"
#include "app/gui_pen.h"
#include "app/gui_retrieval.h"
#include "app/gui_search.h"
#include "motion/file_io.h"
#include "motion/text_limits.h"
#include "ui/commands.h"
#include "ui/image_export.h"
#include "ui/keys_tab.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"
#include "ui/recovery_writer.h"
#include "ui/script_tab.h"

namespace ms::app {

namespace {
struct GuiOptions {
  std::string open, db, screenshot, exportExr, exportCanvas, savePath, recoveryFile, tab = "sketch", settingsFile;
  std::string searchQuery;              // --search-query: run a Search-tab query at start-up
  std::string scriptText, scriptScene;  // --script-text / --script-scene: make a Script-tab animation at start-up
  double scriptTime = -1;               // --script-time: show it paused at this second
  std::string keyPoses;                 // --key-poses CLIP:F1,F2,...: run an exact key-pose match at start-up
  std::string dumpMotion;               // --dump-motion: write every refined motion shown as BVH here
  int applyResult = -1;                 // --apply-result K: Find motion, choose result K and apply it at start-up
  bool printCanvasView = false;
  bool printKeyView = false;  // --print-key-view: the Keys tab's draggable joints on screen (tests)
  int quitAfterFrames = 0, benchFrames = 0, width = 1600, height = 900;
  double autosaveSeconds = 1;
  bool noRecovery = false;
};

std::string configDir() {
  const char* x = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  return x && *x ? std::string(x) + "/motionsketch" : std::string(home ? home : "/tmp") + "/.config/motionsketch";
}
std::string stateDir() {
  const char* x = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  return x && *x ? std::string(x) + "/motionsketch" : std::string(home ? home : "/tmp") + "/.local/state/motionsketch";
}

// Everything the GLFW callbacks need.
struct WindowContext {
  ui::AppState* state = nullptr;
  PenInput* pen = nullptr;
  KeyQueue keys;  // key and text events on their way to ImGui's callbacks
  GLFWkeyfun imguiKey = nullptr;
  GLFWcharfun imguiChar = nullptr;
};

void queueKey(GLFWwindow* w, int key, int scancode, int action, int mods) {
  static_cast<WindowContext*>(glfwGetWindowUserPointer(w))->keys.push({false, key, scancode, action, mods, 0});
}
void queueChar(GLFWwindow* w, unsigned codepoint) {
  static_cast<WindowContext*>(glfwGetWindowUserPointer(w))->keys.push({true, 0, 0, 0, 0, codepoint});
}
// This frame's share of the queued key and text events, to ImGui (which
// chains the keys to onKey).
void deliverKeys(GLFWwindow* w, WindowContext& ctx) {
  ctx.keys.deliverFrame([&](const KeyEvent& e) {
    if (e.character && ctx.imguiChar)
      ctx.imguiChar(w, e.codepoint);
    else if (!e.character && ctx.imguiKey)
      ctx.imguiKey(w, e.key, e.scancode, e.action, e.mods);
  });
}

void onCursor(GLFWwindow* w, double x, double y) {
  auto* ctx = static_cast<WindowContext*>(glfwGetWindowUserPointer(w));
  if (ctx->pen) ctx->pen->poll();
  PenReading r = ctx->pen ? ctx->pen->reading() : PenReading{};
  ctx->state->penQueue.push_back({x, y, glfwGetTime(), r.pressure, r.tiltX, r.tiltY, r.eraser});
  if (ctx->state->penQueue.size() > 4096) ctx->state->penQueue.pop_front();
}

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  if (action != GLFW_PRESS && action != GLFW_REPEAT) return;
  auto* ctx = static_cast<WindowContext*>(glfwGetWindowUserPointer(w));
  int k = 0;
  if (key >= GLFW_KEY_A && key <= GLFW_KEY_Z)
    k = 'A' + (key - GLFW_KEY_A);
  else if (key == GLFW_KEY_SPACE)
    k = ' ';
  else if (key == GLFW_KEY_ENTER || key == GLFW_KEY_KP_ENTER)
    k = ui::kKeyEnter;
  else if (key == GLFW_KEY_ESCAPE)
    k = ui::kKeyEscape;
  if (k) ctx->state->keyPresses.push_back({k, (mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0});
}

void onClose(GLFWwindow* w) {
  auto* ctx = static_cast<WindowContext*>(glfwGetWindowUserPointer(w));
  if (!ctx->state->quitConfirmed) {
    glfwSetWindowShouldClose(w, GLFW_FALSE);
    ctx->state->quitRequested = true;
  }
}

void loadFont(float scale) {
  ImGuiIO& io = ImGui::GetIO();
  for (const char* f : {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
                        "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
                        "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf"})
    if (std::filesystem::exists(f) && io.Fonts->AddFontFromFileTTF(f, 15.0f * scale)) return;
  ImFontConfig cfg;
  cfg.SizePixels = 13.0f * scale;
  io.Fonts->AddFontDefault(&cfg);
}

void applyStyle(float scale) {
  ImGui::StyleColorsDark();
  ImGuiStyle& st = ImGui::GetStyle();
  st.WindowRounding = 0;
  st.FrameRounding = 4;
  st.GrabRounding = 4;
  st.TabRounding = 4;
  st.FramePadding = ImVec2(8, 5);
  st.ItemSpacing = ImVec2(8, 6);
  st.WindowPadding = ImVec2(10, 10);
  st.Colors[ImGuiCol_WindowBg] = ImVec4(0.12f, 0.13f, 0.15f, 1);
  st.Colors[ImGuiCol_Header] = ImVec4(0.22f, 0.30f, 0.42f, 1);
  st.Colors[ImGuiCol_HeaderHovered] = ImVec4(0.28f, 0.38f, 0.52f, 1);
  st.ScaleAllSizes(scale);
}

// Pixels of the back buffer rectangle (x, y from the top-left, framebuffer pixels), rows top first.
std::vector<std::uint8_t> readFramebuffer(int x, int y, int w, int h, int fbHeight) {
  std::vector<std::uint8_t> px(size_t(w) * h * 4), flipped(px.size());
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(x, fbHeight - y - h, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  for (int r = 0; r < h; ++r) std::copy_n(&px[size_t(h - 1 - r) * w * 4], size_t(w) * 4, &flipped[size_t(r) * w * 4]);
  for (size_t i = 3; i < flipped.size(); i += 4) flipped[i] = 255;  // the window is opaque
  return flipped;
}

double threadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}
// The command line into `o`; an exit status when it says to stop (--help, a
// bad flag).
std::optional<int> parseGuiOptions(int argc, char** argv, GuiOptions& o, bool& sizeGiven) {
  CLI::App cli{"motionsketch: draw stick figures, get 3D motion"};
  cli.add_option("--open", o.open, "sketch file to open (*.msketch.json)");
  cli.add_option("--db", o.db,
                 "motion library file (default: $MOTIONSKETCH_DB or ~/.local/share/motionsketch/library.sqlite)");
  cli.add_option("--screenshot", o.screenshot,
                 "write a PNG of the window after the last frame (with --quit-after-frames)");
  cli.add_option("--export-exr", o.exportExr,
                 "after the first frames, export the 3D view as OpenEXR (RGBA, Z, jointId)");
  cli.add_option("--export-canvas", o.exportCanvas, "after the first frames, export the canvas as PNG");
  cli.add_option("--quit-after-frames", o.quitAfterFrames, "quit after N frames (no prompts)");
  cli.add_option("--save-path", o.savePath, "where Save writes when the sketch has no file yet");
  cli.add_option("--recovery-file", o.recoveryFile,
                 "autosave file (default: ~/.local/state/motionsketch/recovery.msketch.json)");
  cli.add_option("--autosave-seconds", o.autosaveSeconds, "seconds between autosaves of unsaved changes");
  cli.add_option("--tab", o.tab, "side tab to show: sketch, glove, script, search, keys");
  cli.add_option("--key-poses", o.keyPoses,
                 "CLIP:F1,F2,...: exact key-pose match of these frames at start-up (Search tab); "
                 "'sketch': of the opened sketch's initial and closing figures (best Find-motion result)");
  cli.add_option("--script-text", o.scriptText, "make the Script tab's animation from this text at start-up");
  cli.add_option("--script-scene", o.scriptScene, "scene file (*.scene.json) for --script-text");
  cli.add_option("--script-time", o.scriptTime, "with --script-text: pause the animation at this second");
  cli.add_option("--search-query", o.searchQuery,
                 "run a histogram search for this library clip, or this take (a .bvh file), at start-up (Search tab)");
  cli.add_option("--apply-result", o.applyResult,
                 "after --open: find motion, choose result K (0 = best) and apply (refine) it");
  cli.add_option("--dump-motion", o.dumpMotion, "write the refined motion as BVH to this file each time it changes");
  cli.add_flag("--print-canvas-view", o.printCanvasView,
               "print the canvas-to-window mapping after the first frames (tests)");
  cli.add_flag("--print-key-view", o.printKeyView,
               "print the Keys tab's draggable joints' window pixels whenever they change (tests)");
  cli.add_option("--settings-file", o.settingsFile,
                 "window size and layout file (default: ~/.config/motionsketch/gui.json)");
  cli.add_option("--width", o.width, "initial window width");
  cli.add_option("--height", o.height, "initial window height");
  cli.add_option("--bench-frames", o.benchFrames,
                 "benchmark: draw N frames with a 10,000-point sketch, print JSON, quit");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  sizeGiven = cli.count("--width") || cli.count("--height");
  return std::nullopt;
}

// The window's size and layout remembered in settingsPath (not for headless
// runs); a value of the wrong type leaves the defaults.
void readWindowSettings(const std::string& settingsPath, const GuiOptions& o, bool sizeGiven, ui::Layout& layout,
                        int& winW, int& winH, bool& followRoot) {
  auto text = readWholeFile(settingsPath, 1 << 20);
  if (!text || checkJsonDepth(*text, settingsPath) || o.quitAfterFrames != 0 || o.benchFrames != 0) return;
  auto j = nlohmann::json::parse(*text, nullptr, false);
  if (!j.is_object()) return;
  try {
    if (!sizeGiven) winW = j.value("width", winW), winH = j.value("height", winH);
    layout.leftWidth = j.value("left_width", layout.leftWidth);
    layout.rightFraction = j.value("right_fraction", layout.rightFraction);
    followRoot = j.value("follow_root", followRoot);
  } catch (const nlohmann::json::exception& e) {
    std::fprintf(stderr, "motionsketch: ignoring %s: %s\n", settingsPath.c_str(), e.what());
  }
}

void saveWindowSettings(const std::string& settingsPath, GLFWwindow* window, const ui::Layout& layout,
                        const ui::AppState& state) {
  int w, h;
  glfwGetWindowSize(window, &w, &h);
  nlohmann::json j{{"width", w},
                   {"height", h},
                   {"left_width", layout.leftWidth},
                   {"right_fraction", layout.rightFraction},
                   {"follow_root", state.followRoot}};
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(settingsPath).parent_path(), ec);
  writeFileAtomic(settingsPath, j.dump(2));
}

// An OpenGL 3.3 core window (null, with a message, when there is none).
// fitScreen: no larger than the primary monitor's work area (a size asked
// for on the command line is kept as asked).
GLFWwindow* openWindow(int width, int height, bool vsync, bool fitScreen) {
  if (!glfwInit()) {
    std::fprintf(stderr, "motionsketch: cannot open a window (no display? set DISPLAY or use xvfb-run)\n");
    return nullptr;
  }
  if (GLFWmonitor* monitor = fitScreen ? glfwGetPrimaryMonitor() : nullptr) {
    int x = 0, y = 0, w = 0, h = 0;
    glfwGetMonitorWorkarea(monitor, &x, &y, &w, &h);
    if (w > 0 && h > 0) width = std::min(width, w), height = std::min(height, h);
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(width, height, "motionsketch", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "motionsketch: cannot create an OpenGL 3.3 window\n");
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(vsync ? 1 : 0);
  return window;
}

// --search-query: a histogram search for a library clip or a take file.
void startupSearch(ui::AppState& state, const std::string& query) {
  if (query.size() > 4 && query.ends_with(".bvh")) {
    state.search.queryFromTake = true;
    state.search.takePath = query;
    ui::runHistogramSearch(state);
    ui::selectSearchHit(state, 0);
    return;
  }
  for (int i = 0; i < int(state.clips.size()); ++i)
    if (state.clips[i].name == query) state.search.query.clipIndex = i;
  if (state.search.query.clipIndex < 0) {
    ui::postMessage(state, ui::Message::error, "--search-query: no clip named '" + query + "' in the library");
    return;
  }
  ui::runHistogramSearch(state);
  ui::selectSearchHit(state, 0);
}

// --script-text (and --script-scene, --script-time): the Script tab's animation.
void startupScript(ui::AppState& state, const GuiOptions& o) {
  ui::ScriptTabState& st = ui::scriptTabState(state);
  st.text = o.scriptText;
  bool sceneOk = true;
  if (!o.scriptScene.empty()) {
    auto sc = nl::readSceneFile(o.scriptScene);
    if (sc)
      st.scene = *sc;
    else
      ui::postMessage(state, ui::Message::error, "--script-scene: " + sc.error().str()), sceneOk = false;
  }
  if (sceneOk) ui::runScriptCommand(state);
  if (o.scriptTime >= 0) st.time = o.scriptTime, st.playing = false;
}

// --key-poses CLIP:F1,F2,... or 'sketch': an exact key-pose match.
void startupKeyPoses(ui::AppState& state, const std::string& keyPoses) {
  if (keyPoses == "sketch") {
    // The opened sketch's initial and closing figures, as the best Find-motion result's end frames.
    ui::runRetrieval(state);  // chooses the best result
    ui::keyPosesFromSketch(state);
    ui::runKeyPoseSearch(state);
    return;
  }
  size_t colon = keyPoses.rfind(':');
  std::string name = keyPoses.substr(0, colon);
  int clip = -1;
  for (int i = 0; i < int(state.clips.size()); ++i)
    if (state.clips[i].name == name) clip = i;
  if (clip < 0 || colon == std::string::npos) {
    ui::postMessage(state, ui::Message::error,
                    "--key-poses: expected CLIP:F1,F2,... with a library clip, got '" + keyPoses + "'");
    return;
  }
  std::string list = keyPoses.substr(colon + 1);
  for (size_t p = 0; p < list.size();) {
    size_t q = list.find(',', p);
    std::string item = list.substr(p, q == std::string::npos ? std::string::npos : q - p);
    char* end = nullptr;
    long f = std::strtol(item.c_str(), &end, 10);
    if (!item.empty() && end && *end == 0 && f >= 0 && f < state.clips[clip].frameCount)
      state.search.keyPoses.push_back({clip, int(f)});
    if (q == std::string::npos) break;
    p = q + 1;
  }
  ui::runKeyPoseSearch(state);
}

// --apply-result K: Find motion, choose result K and apply it.
void startupApply(ui::AppState& state, int k) {
  ui::setStep(state, ui::WorkflowStep::findMotion);
  ui::runRetrieval(state);
  if (k < int(state.results.size())) {
    ui::chooseResult(state, k);
    ui::applyChosenResult(state);
  } else {
    ui::postMessage(state, ui::Message::error,
                    "--apply-result: " + std::to_string(state.results.size()) + " result(s), result " +
                        std::to_string(k) + " asked for");
  }
}

// The state as the flags ask at start-up: the library, the document and the
// step it needs, the start-up hooks, and the recovery check.
void startState(ui::AppState& state, const GuiOptions& o, const PenInput* pen) {
  state.savePath = o.savePath;
  state.recoveryPath = o.recoveryFile.empty() ? stateDir() + "/recovery.msketch.json" : o.recoveryFile;
  state.autosaveSeconds = o.autosaveSeconds;
  state.recoveryWriter = std::make_shared<ui::RecoveryWriter>();  // autosaves written off the UI thread
  if (o.tab == "glove")
    state.tab = ui::SideTab::glove;
  else if (o.tab == "script")
    state.tab = ui::SideTab::script;
  else if (o.tab == "search")
    state.tab = ui::SideTab::search;
  else if (o.tab == "keys")
    state.tab = ui::SideTab::keys;
  if (o.printKeyView) ui::keysTabState(state).printView = true;
  if (pen)
    ui::postMessage(state, ui::Message::info,
                    "Pen input: " + std::to_string(pen->devices().size()) + " tablet device(s) found");
  wireRetrieval(state);
  wireHistogramSearch(state);
  openLibrary(state, o.db.empty() ? defaultLibraryPath() : o.db);
  // Start where the document needs work: an opened sketch is put on its step as File > Open puts it.
  if (o.open.empty() || !ui::openDocument(state, o.open)) ui::setStep(state, ui::stepDocumentNeeds(state.doc));
  if (o.benchFrames > 0) fillBenchSketch(state);
  if (!o.searchQuery.empty()) startupSearch(state, o.searchQuery);
  if (!o.scriptText.empty()) startupScript(state, o);
  if (!o.keyPoses.empty()) startupKeyPoses(state, o.keyPoses);
  state.dumpMotionPath = o.dumpMotion;
  if (o.applyResult >= 0) startupApply(state, o.applyResult);
  ui::checkRecovery(state);
}

// After a frame is drawn: the screenshot, exports and prints the flags and
// the menus asked for.
void writeFrameOutputs(ui::AppState& state, const GuiOptions& o, int frame, bool lastFrame, int fbw, int fbh) {
  std::string shot = lastFrame && !o.screenshot.empty() ? o.screenshot : state.pendingScreenshot;
  if (frame == 3 && !o.exportExr.empty()) ui::exportViewportExr(state, o.exportExr, 960, 720);
  if (frame == 3 && !o.exportCanvas.empty()) state.pendingCanvasPng = o.exportCanvas;
  if (frame == 3 && o.printCanvasView) {
    Vec2 zero = state.canvas.toScreen({0, 0}), unit = state.canvas.toScreen({1000, 1000});
    std::printf("canvas view: screen = (%.3f, %.3f) + canvas * (%.6f, %.6f)\n", zero.x, zero.y,
                (unit.x - zero.x) / 1000, (unit.y - zero.y) / 1000);
    std::fflush(stdout);
  }
  if (!shot.empty()) {
    if (auto err = ui::writePng(shot, fbw, fbh, readFramebuffer(0, 0, fbw, fbh, fbh)))
      ui::postMessage(state, ui::Message::error, err->str());
    else if (shot == state.pendingScreenshot)
      ui::postMessage(state, ui::Message::info, "Exported " + shot);
    state.pendingScreenshot.clear();
  }
  if (!state.pendingCanvasPng.empty()) {
    // The canvas panel's rectangle, in framebuffer pixels.
    float sx = ImGui::GetIO().DisplayFramebufferScale.x, sy = ImGui::GetIO().DisplayFramebufferScale.y;
    int x = int(state.canvas.panelOrigin.x * sx), y = int(state.canvas.panelOrigin.y * sy);
    int w = std::min(int(state.canvas.panelSize.x * sx), fbw - x),
        h = std::min(int(state.canvas.panelSize.y * sy), fbh - y);
    if (w > 0 && h > 0) {
      if (auto err = ui::writePng(state.pendingCanvasPng, w, h, readFramebuffer(x, y, w, h, fbh)))
        ui::postMessage(state, ui::Message::error, err->str());
      else
        ui::postMessage(state, ui::Message::info, "Exported the canvas to " + state.pendingCanvasPng);
    }
    state.pendingCanvasPng.clear();
  }
}
}  // namespace

int runGui(int argc, char** argv) {
  GuiOptions o;
  bool sizeGiven = false;
  if (auto exit = parseGuiOptions(argc, argv, o, sizeGiven)) return *exit;
  std::string settingsPath = o.settingsFile.empty() ? configDir() + "/gui.json" : o.settingsFile;
  ui::Layout layout;
  bool followRootSetting = true;
  int winW = o.width, winH = o.height;
  readWindowSettings(settingsPath, o, sizeGiven, layout, winW, winH, followRootSetting);
  GLFWwindow* window = openWindow(winW, winH, o.benchFrames == 0, !sizeGiven);
  if (!window) return 2;
  float xs = 1, ys = 1;
  glfwGetWindowContentScale(window, &xs, &ys);
  layout.uiScale = std::max(1.0f, xs);

  ui::AppState state;
  state.followRoot = followRootSetting;
  GlLayerCache inkCache;
  state.inkCache = &inkCache;
  auto pen = PenInput::open();
  WindowContext ctx;
  ctx.state = &state;
  ctx.pen = pen.get();
  glfwSetWindowUserPointer(window, &ctx);
  // Our callbacks first: ImGui's backend chains to them.
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetWindowCloseCallback(window, onClose);
  glfwSetKeyCallback(window, onKey);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // the layout is ours (settingsPath)
  applyStyle(layout.uiScale);
  loadFont(layout.uiScale);
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ctx.imguiKey = glfwSetKeyCallback(window, queueKey);
  ctx.imguiChar = glfwSetCharCallback(window, queueChar);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  startState(state, o, pen.get());

  std::vector<double> frameCpu, frameWall;
  int frame = 0;
  double last = glfwGetTime();
  while (!glfwWindowShouldClose(window)) {
    double cpu0 = threadCpuSeconds(), wall0 = glfwGetTime();
    bool busy = state.playing || (state.keysTab && state.keysTab->playing) ||
                (state.keysTab && state.keysTab->dragJoint >= 0) || state.penDown || ui::motionRefining(state) ||
                state.retrievalJob || state.search.job ||
                o.quitAfterFrames > 0 || o.benchFrames > 0 || ctx.keys.pending() > 0;
    if (busy)
      glfwPollEvents();
    else
      glfwWaitEventsTimeout(0.1);  // idle: wake for input or the autosave clock
    if (pen) pen->poll();
    state.now = glfwGetTime();
    ui::advancePlayback(state, state.now - last);
    ui::pollRetrieval(state);
    ui::pollSearchJob(state);
    last = state.now;
    deliverKeys(window, ctx);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    ui::drawMainWindow(state, layout);
    ImGui::Render();
    int fbw, fbh;
    glfwGetFramebufferSize(window, &fbw, &fbh);
    glViewport(0, 0, fbw, fbh);
    glClearColor(0.1f, 0.1f, 0.12f, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    ++frame;
    bool lastFrame = o.quitAfterFrames > 0 && frame >= o.quitAfterFrames;
    writeFrameOutputs(state, o, frame, lastFrame, fbw, fbh);
    glfwSwapBuffers(window);
    ui::autosaveIfDue(state);
    if (o.benchFrames > 0) {
      glFinish();
      frameCpu.push_back(threadCpuSeconds() - cpu0);
      frameWall.push_back(glfwGetTime() - wall0);
      if (frame >= o.benchFrames) break;
    }
    if (lastFrame) break;
    if (state.quitConfirmed)
      glfwSetWindowShouldClose(window, GLFW_TRUE);
    else if (state.quitRequested && !ui::hasUnsavedChanges(state))
      glfwSetWindowShouldClose(window, GLFW_TRUE), state.quitConfirmed = true;
  }
  if (o.benchFrames > 0) printBenchJson(state, frameCpu, frameWall, inkCache.redraws);
  ui::finishMotionEdit(state);
  state.inkCache = nullptr;

  // A clean exit needs no recovery file (unsaved changes were declined at the prompt).
  if (o.quitAfterFrames == 0 && o.benchFrames == 0) {
    if (state.quitConfirmed) ui::removeRecoveryFiles(state);
    saveWindowSettings(settingsPath, window, layout, state);
  }
  if (state.recoveryWriter) state.recoveryWriter->wait();  // a quit without confirming keeps the last autosave
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return 0;
}

}  // namespace ms::app
