// Open / Save-as dialogs built with ImGui (no new dependency): the folder's
// subfolders and *.msketch.json files, a parent-folder button, and the file
// name field (Enter accepts, as in the plain path prompt it replaces).
#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <cctype>
#include <filesystem>

#include "ui/panels.h"

namespace ms::ui {

namespace fs = std::filesystem;

namespace {
bool isSketchFile(const fs::path& p) {
  std::string n = p.filename().string();
  return n.size() > 13 && n.compare(n.size() - 13, 13, ".msketch.json") == 0;
}

bool isExportFile(const fs::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e == ".png" || e == ".exr" || e == ".bvh" || e == ".gltf" || e == ".glb";
}

void list(FileBrowser& b) {
  b.dirs.clear();
  b.files.clear();
  b.listError.clear();
  std::error_code ec;
  for (fs::directory_iterator it(b.folder, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;
    std::error_code e2;
    if (it->is_directory(e2)) b.dirs.push_back(name);
    else if (b.exporting ? isExportFile(it->path()) : isSketchFile(it->path())) b.files.push_back(name);
  }
  if (ec) b.listError = "Cannot list " + b.folder + ": " + ec.message();
  std::sort(b.dirs.begin(), b.dirs.end());
  std::sort(b.files.begin(), b.files.end());
  b.listedFolder = b.folder;
}
}  // namespace

void openFileBrowser(AppState& s, bool saving) {
  FileBrowser& b = s.browser;
  b.saving = saving;
  b.exporting = false;
  fs::path start = s.documentPath.empty() ? fs::path() : fs::path(s.documentPath);
  std::error_code ec;
  // The sketch's own folder; for an untitled sketch the folder last browsed
  // this session, else the user's home (not wherever the program was
  // started from, such as the source checkout scripts/run.sh starts in).
  const char* home = std::getenv("HOME");
  if (start.has_parent_path()) b.folder = fs::absolute(start.parent_path(), ec).string();
  else if (b.folder.empty() || !fs::is_directory(b.folder, ec))
    b.folder = home && *home && fs::is_directory(home, ec) ? std::string(home) : fs::current_path(ec).string();
  b.name = start.has_filename() ? start.filename().string() : saving ? "sketch.msketch.json" : "";
  b.listedFolder.clear();
  b.open = true;
}

std::string exportName(const AppState& s, const std::string& what, const std::string& extension) {
  std::string stem = fs::path(s.documentPath).filename().string();
  for (const char* ending : {".msketch.json", ".json"})
    if (stem.size() > std::strlen(ending) && stem.ends_with(ending)) {
      stem.resize(stem.size() - std::strlen(ending));
      break;
    }
  if (stem.empty()) return what + extension;
  return what.empty() ? stem + extension : stem + "_" + what + extension;
}

void openExportBrowser(AppState& s, const std::string& defaultName) {
  openFileBrowser(s, true);
  s.browser.exporting = true;
  s.browser.name = defaultName;
}

std::optional<std::string> drawFileBrowser(AppState& s) {
  FileBrowser& b = s.browser;
  const char* id = b.exporting ? "Export" : b.saving ? "Save sketch as" : "Open sketch";
  if (b.open) ImGui::OpenPopup(id), b.open = false, b.shown = true;
  std::optional<std::string> chosen;
  ImGui::SetNextWindowSize(ImVec2(620, 440), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(id, nullptr)) {
    b.shown = false;
    return chosen;
  }
  if (b.listedFolder != b.folder) list(b);
  if (ImGui::Button("Up")) {
    fs::path p(b.folder);
    if (p.has_parent_path() && p.parent_path() != p) b.folder = p.parent_path().string();
  }
  ImGui::SameLine();
  ImGui::TextUnformatted(b.folder.c_str());
  float listH = ImGui::GetContentRegionAvail().y - ImGui::GetFrameHeightWithSpacing() * (b.exporting ? 3 : 2) - 8;
  ImGui::BeginChild("##files", ImVec2(0, std::max(80.0f, listH)), true);
  if (!b.listError.empty()) ImGui::TextColored(ImVec4(1, 0.5f, 0.45f, 1), "%s", b.listError.c_str());
  std::string enter;
  for (const auto& d : b.dirs)
    if (ImGui::Selectable((d + "/").c_str(), false, ImGuiSelectableFlags_DontClosePopups)) enter = d;
  for (const auto& f : b.files) {
    if (ImGui::Selectable(f.c_str(), b.name == f,
                          ImGuiSelectableFlags_DontClosePopups | ImGuiSelectableFlags_AllowDoubleClick)) {
      b.name = f;
      if (ImGui::IsMouseDoubleClicked(0)) chosen = (fs::path(b.folder) / f).string();
    }
  }
  if (b.dirs.empty() && b.files.empty() && b.listError.empty())
    ImGui::TextDisabled(b.exporting ? "(no folders or exported files here)"
                                    : "(no folders or *.msketch.json files here)");
  ImGui::EndChild();
  if (b.exporting)
    ImGui::TextDisabled(
        ".png: the canvas   .exr: the 3D view (Z, joint ids)   .bvh / .gltf / .glb: the refined motion");
  if (!enter.empty()) b.folder = (fs::path(b.folder) / enter).string();
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", b.name.c_str());
  ImGui::SetNextItemWidth(-220);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  bool accept = ImGui::InputText("##name", buf, sizeof buf, ImGuiInputTextFlags_EnterReturnsTrue);
  b.name = buf;
  ImGui::SameLine();
  accept |= ImGui::Button(b.exporting ? "Export" : b.saving ? "Save" : "Open", ImVec2(100, 0));
  ImGui::SameLine();
  bool cancel = ImGui::Button("Cancel", ImVec2(100, 0)) || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
  if (accept && !b.name.empty()) {
    fs::path p(b.name);
    if (b.exporting && p.extension().empty()) p += ".png";
    else if (b.saving && !b.exporting && !isSketchFile(p) && p.extension().empty()) p += ".msketch.json";
    chosen = p.is_absolute() ? p.string() : (fs::path(b.folder) / p).string();
  }
  if (chosen || cancel) ImGui::CloseCurrentPopup(), b.shown = false;
  ImGui::EndPopup();
  return chosen;
}

}  // namespace ms::ui
