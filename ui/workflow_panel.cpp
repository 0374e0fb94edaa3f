// The Sketch tab: the guided five-step workflow, showing where the user is.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "sketch/facing.h"
#include "ui/commands.h"
#include "ui/elide.h"
#include "ui/flow_layout.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"

namespace ms::ui {

namespace {
int jointCount(const Figure& f, bool requiredOnly) {
  int n = 0;
  for (int j = 0; j < (requiredOnly ? kRequiredSketchJoints : kSketchJointCount); ++j) n += f.joints[j].has_value();
  return n;
}
bool stepDone(const AppState& s, WorkflowStep st) {
  switch (st) {
    case WorkflowStep::tpose:
      return jointCount(s.doc.tpose, true) == kRequiredSketchJoints || !s.doc.tpose.strokes.empty();
    case WorkflowStep::postures: return !s.doc.initial.strokes.empty() && !s.doc.closing.strokes.empty();
    case WorkflowStep::labels:
      return jointCount(s.doc.tpose, true) == kRequiredSketchJoints &&
             jointCount(s.doc.initial, true) == kRequiredSketchJoints &&
             jointCount(s.doc.closing, true) == kRequiredSketchJoints;
    case WorkflowStep::trajectories: return !s.doc.trajectories.empty();
    case WorkflowStep::findMotion: return s.chosenResult >= 0 || motionApplied(s);
  }
  return false;
}
const char* kPenPaceTip =
    "Timing from the pen: the motion follows the line at the pace you drew it, slow where you drew slowly. Off: "
    "the pace comes from the line's shape and the retrieved motion.";
const char* kStepTitles[] = {"1  T-pose", "2  Initial and closing postures", "3  Label joints", "4  Trajectory lines",
                             "5  Find motion"};

// A coloured marker: filled = done, ring = current, dim = to do.
void stepMarker(bool done, bool current) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  ImVec2 p = ImGui::GetCursorScreenPos();
  float h = ImGui::GetFrameHeight();
  ImVec2 c(p.x + h * 0.5f, p.y + h * 0.5f);
  if (done) dl->AddCircleFilled(c, h * 0.3f, IM_COL32(70, 190, 110, 255));
  else if (current) dl->AddCircle(c, h * 0.3f, IM_COL32(240, 190, 60, 255), 16, 2.5f);
  else dl->AddCircle(c, h * 0.3f, IM_COL32(140, 140, 150, 200), 16, 1.5f);
  ImGui::Dummy(ImVec2(h, h));
  ImGui::SameLine();
}

void layerButtons(AppState& s, std::initializer_list<Layer> layers) {
  for (Layer l : layers) {
    LayerColor c = layerColor(l);
    bool on = s.layer == l;
    if (l != *layers.begin()) flow(buttonWidth(layerName(l)));
    ImGui::PushStyleColor(ImGuiCol_Button,
                          on ? ImVec4(c.r / 255.f, c.g / 255.f, c.b / 255.f, 1) : ImVec4(0.25f, 0.27f, 0.31f, 1));
    if (ImGui::Button(layerName(l))) setLayer(s, l);
    ImGui::PopStyleColor();
  }
}

void toolButtons(AppState& s) {
  const char* names[] = {"Pen (P)", "Eraser (E)", "Label (L)"};
  for (int t = 0; t < 3; ++t) {
    if (t > 0) flow(checkboxWidth(names[t]));
    if (ImGui::RadioButton(names[t], s.tool == Tool(t))) setTool(s, Tool(t));
  }
}

// A small front-view figure saying which side is the character's left:
// l_* joints are the character's left, on your right as it faces you.
void leftRightFigure() {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const float h = 54, cx = p.x + 28, top = p.y + 4;
  const ImU32 ink = IM_COL32(200, 205, 215, 255), left = IM_COL32(90, 200, 255, 255),
              right = IM_COL32(255, 160, 90, 255);
  dl->AddCircle(ImVec2(cx, top + 6), 5, ink, 12, 1.5f);
  dl->AddLine(ImVec2(cx, top + 11), ImVec2(cx, top + 32), ink, 1.5f);
  dl->AddLine(ImVec2(cx, top + 17), ImVec2(cx + 16, top + 17), left, 2.5f);   // the character's left arm
  dl->AddLine(ImVec2(cx, top + 17), ImVec2(cx - 16, top + 17), right, 2.5f);  // its right arm
  dl->AddLine(ImVec2(cx, top + 32), ImVec2(cx + 8, top + 48), left, 2.5f);
  dl->AddLine(ImVec2(cx, top + 32), ImVec2(cx - 8, top + 48), right, 2.5f);
  ImGui::Dummy(ImVec2(60, h));
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::TextColored(ImVec4(0.35f, 0.78f, 1, 1), "l_ = the character's left:");
  ImGui::TextColored(ImVec4(0.35f, 0.78f, 1, 1), "on your right as it faces you");
  ImGui::TextColored(ImVec4(1, 0.63f, 0.35f, 1), "r_ = its right, on your left");
  ImGui::EndGroup();
}

// At the right end of the facing row, in view at 1024x600 (the full legend is below the joint list): a tiny
// figure facing you, its hands marked r_ (orange, your left) and l_ (blue, your right); the legend on hover.
void sidesBadge() {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float rowH = ImGui::GetFrameHeight(), top = ImGui::GetCursorScreenPos().y;
  const float cx = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x - 30;
  const float fs = ImGui::GetFontSize() * 0.9f;
  const ImU32 ink = IM_COL32(200, 205, 215, 255), left = IM_COL32(90, 200, 255, 255),
              right = IM_COL32(255, 160, 90, 255);
  const float neck = top + 8, hip = top + rowH - 9, foot = top + rowH - 1;
  dl->AddCircle(ImVec2(cx, top + 4), 3, ink, 10, 1.2f);
  dl->AddLine(ImVec2(cx, top + 7), ImVec2(cx, hip), ink, 1.2f);
  dl->AddLine(ImVec2(cx, neck + 2), ImVec2(cx + 8, neck + 2), left, 2.0f);
  dl->AddLine(ImVec2(cx, neck + 2), ImVec2(cx - 8, neck + 2), right, 2.0f);
  dl->AddLine(ImVec2(cx, hip), ImVec2(cx + 5, foot), left, 2.0f);
  dl->AddLine(ImVec2(cx, hip), ImVec2(cx - 5, foot), right, 2.0f);
  const float wr = ImGui::GetFont()->CalcTextSizeA(fs, 1e9f, 0, "r_").x;
  dl->AddText(ImGui::GetFont(), fs, ImVec2(cx - 10 - wr, neck - fs * 0.5f + 2), right, "r_");
  dl->AddText(ImGui::GetFont(), fs, ImVec2(cx + 10, neck - fs * 0.5f + 2), left, "l_");
  if (ImGui::IsMouseHoveringRect(ImVec2(cx - 28, top), ImVec2(cx + 28, top + rowH)))
    ImGui::SetTooltip("l_ = the character's left: on your right as it faces you\nr_ = its right, on your left");
}

// The last item's tooltip while it is hovered, but not after a press until the pointer leaves it (`key` names the
// item): a tooltip left open over the canvas by the button just pressed covered what the press changed (Suggest's
// and Flip's lay over the figures' hips and arms in walk59's walk-through).
void tooltipUntilPressed(bool pressed, const char* key, const char* text) {
  ImGuiStorage* st = ImGui::GetStateStorage();
  const ImGuiID id = ImGui::GetID((std::string(key) + "##tooltip-pressed").c_str());
  if (pressed) st->SetBool(id, true);
  if (!ImGui::IsItemHovered()) st->SetBool(id, false);
  else if (!st->GetBool(id)) ImGui::SetTooltip("%s", text);
}

// Which way the program reads the figure (its l_ joints on your right: towards you), and the one-click flip.
void facingLine(AppState& s) {
  if (s.layer == Layer::trajectories) return;
  sidesBadge();
  const std::string facing = facingDisplay(layerFigure(s.doc, s.layer));
  ImGui::AlignTextToFramePadding();
  ImGui::Text("Facing: %s", facing.c_str());
  if (facing == facingWords(Facing::unknown)) return;
  ImGui::SameLine();
  const bool flip = ImGui::Button("Flip##facing");
  if (flip) flipFigureSides(s, s.layer);
  tooltipUntilPressed(flip, "Flip", "Swap the figure's left and right labels (blue = its left, orange = its right)");
}

void jointChecklist(AppState& s) {
  const Figure& f = layerFigure(s.doc, s.layer);
  const auto& unsure = s.uncertainJoints[std::min(int(s.layer), 2)];
  ImGui::PushTextWrapPos(0);
  ImGui::TextDisabled("Click a joint to place it next, or to grab it where joints lie on one another; drag placed "
                      "joints to move.");
  ImGui::PopTextWrapPos();
  int doubtful = 0;
  if (ImGui::BeginTable("joints", 3, ImGuiTableFlags_SizingStretchSame)) {
    for (int j = 0; j < kSketchJointCount; ++j) {
      ImGui::TableNextColumn();
      bool has = f.joints[j].has_value();
      const bool guess = has && unsure[j];
      doubtful += guess && j < kRequiredSketchJoints;
      bool next = s.tool == Tool::label && s.labelJoint == SketchJoint(j);
      ImVec4 col = guess ? ImVec4(1, 0.82f, 0.35f, 1)
                   : has ? ImVec4(0.45f, 0.85f, 0.55f, 1)
                   : isOptional(SketchJoint(j)) ? ImVec4(0.6f, 0.6f, 0.65f, 1) : ImVec4(1, 0.45f, 0.4f, 1);
      ImGui::PushStyleColor(ImGuiCol_Text, col);
      std::string label = std::string(next ? "> " : "") + sketchJointName(j) + (guess ? " ?" : "");
      if (ImGui::Selectable(label.c_str(), next)) {
        s.labelJoint = SketchJoint(j);
        s.labelJointPicked = true;
        setTool(s, Tool::label);
      }
      ImGui::PopStyleColor();
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("%s%s", jointDisplayName(SketchJoint(j)).c_str(),
                          guess ? ": a guess; click it on the figure if it is right, or drag it where it belongs" : "");
    }
    ImGui::EndTable();
  }
  int missing = kRequiredSketchJoints - jointCount(f, true);
  ImGui::PushTextWrapPos(0);  // (the panel is narrow at 1024 px: the line wraps rather than runs off)
  if (missing > 0) ImGui::TextColored(ImVec4(1, 0.55f, 0.45f, 1), "%d required joint%s missing on %s", missing,
                                       missing == 1 ? "" : "s", layerName(s.layer));
  else if (doubtful > 0)
    ImGui::TextColored(ImVec4(1, 0.82f, 0.35f, 1),
                       "All placed on %s; %d marked ? are guesses: click each if right, or drag it",
                       layerName(s.layer), doubtful);
  else ImGui::TextColored(ImVec4(0.45f, 0.85f, 0.55f, 1), "All required joints placed on %s", layerName(s.layer));
  ImGui::PopTextWrapPos();
  leftRightFigure();
}

// Whether the applied result is refined after the capture's cleanup low-pass.
void captureCleanupCheckbox(AppState& s) {
  bool cleanup = s.cleanupCapture;
  if (ImGui::Checkbox("Clean up capture (6 Hz)", &cleanup)) setCaptureCleanup(s, cleanup);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Refine the segment after a 6 Hz low-pass, the usual cleanup of captured motion: it takes out\n"
                      "frame-to-frame shake (joints move 0.2 cm RMS). Off: the capture exactly as recorded.");
}

// Green when every drawn bone is met, the usual text colour when some are left unmet but the pose looks as drawn,
// amber when a figure's bones are off on average (refinementTone).
ImVec4 summaryColor(const MotionEditInfo& info) {
  switch (refinementTone(info)) {
    case SummaryTone::met:
      return ImVec4(0.45f, 0.85f, 0.55f, 1);
    case SummaryTone::close:
      return ImGui::GetStyleColorVec4(ImGuiCol_Text);
    case SummaryTone::off:
      break;
  }
  return ImVec4(0.95f, 0.75f, 0.35f, 1);
}

// On hover over the refinement's summary: what its numbers mean, and the end poses in pixels.
void refinementTooltip(const MotionEditInfo& info) {
  if (!ImGui::IsItemHovered() || info.initialBones == 0 || info.closingBones == 0) return;
  const std::string unmet = unmetBonesList(info);
  ImGui::SetTooltip(
      "The bones' angle is the mean angle between each drawn bone and the motion's, on each figure.\n"
      "Your figure's proportions are yours: the joints need not meet it (end poses %.1f / %.1f px away).\n"
      "A bone is not met when its direction or its foreshortening stays beyond what the drawing's\n"
      "own imprecision allows. Refinement turns a bone only as far as keeps the pose natural, so on a\n"
      "loosely drawn figure some stay unmet; the line turns amber when a figure is more than %.0f\u00b0\n"
      "off on average.%s%s",
      info.initialErrorPx, info.closingErrorPx, kCloseSummaryDegrees, unmet.empty() ? "" : "\n\n", unmet.c_str());
}

// A progress line with its elapsed time: a bar against the last run's
// time when known (capped short of full: the estimate may be low), else a
// moving one.
void progressLine(const char* what, double seconds, double expectedSeconds) {
  const float f = expectedSeconds > 0 ? float(std::min(0.95, seconds / expectedSeconds))
                                      : float(std::fmod(seconds * 0.35, 1.0));
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s %.1f s", what, seconds);
  ImGui::ProgressBar(f, ImVec2(std::max(80.0f, ImGui::GetContentRegionAvail().x - 90), 0), overlay);
}

// Apply the chosen result (refine it to the sketch), then edit by redrawing.
// The buttons that replace Apply once it ran sit on the next line, so the
// pointer left on Apply is not over one of them.
void findMotionApplyControls(AppState& s) {
  MotionEditInfo info = motionEditInfo(s);
  if (s.chosenResult >= 0 && !info.applied) {
    ImGui::SameLine();
    if (ImGui::Button("Apply (refine to sketch)")) applyChosenResult(s);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Refine the chosen motion so it follows your figures and lines");
  } else if (info.applied) {
    ImGui::SameLine();
    ImGui::TextDisabled(info.refining && !info.shown ? "applying..." : "applied");
  }
  if (!info.applied) {
    if (s.chosenResult >= 0) captureCleanupCheckbox(s);
    return;
  }
  if (info.refining) {
    const double expected = info.refinements > 0 ? info.lastRefineMs / 1000.0 : 0;
    progressLine(info.shown ? "Refining the edit..." : "Refining the motion to your sketch...", info.refiningSeconds,
                 expected);
    if (!info.shown) {  // the first refinement: Cancel goes back to the unrefined result
      ImGui::SameLine();
      if (ImGui::Button("Cancel##apply")) {
        dropAppliedMotion(s);
        postMessage(s, Message::info, "Apply cancelled: the refinement stopped; the 3D view shows the motion as found",
                    stepTopic(WorkflowStep::findMotion));
        return;
      }
    }
  }
  if (ImGui::Button("Unapply")) {
    dropAppliedMotion(s);
    return;
  }
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Back to the motion as found in the library");
  ImGui::SameLine();
  ImGui::BeginDisabled(info.refining);
  if (ImGui::Button("Refine afresh")) refineAfresh(s);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Refine the whole segment again from the capture, the lines timed anew.\n"
                      "An edit keeps the motion where its stroke was not; after many edits\n"
                      "their seams add up, and this smooths them out.");
  captureCleanupCheckbox(s);
  if (info.refining) {
  } else if (info.refinements > 0) {
    ImGui::PushStyleColor(ImGuiCol_Text, summaryColor(info));
    if (info.lastRefineMs > 0)
      ImGui::TextWrapped("Refined (%.0f ms): %s", info.lastRefineMs, refinementSummary(info).c_str());
    else  // (undone back to the motion saved with the sketch)
      ImGui::TextWrapped("Refined: %s", refinementSummary(info).c_str());
    ImGui::PopStyleColor();
    refinementTooltip(info);
  } else if (info.shown) {
    ImGui::PushStyleColor(ImGuiCol_Text, summaryColor(info));
    ImGui::TextWrapped("Saved with the sketch: %s", refinementSummary(info).c_str());
    ImGui::PopStyleColor();
    refinementTooltip(info);
  }
  if (const std::string d = durationSummary(info); !d.empty()) ImGui::TextWrapped("%s", d.c_str());
  ImGui::TextWrapped(
      "Edit by redrawing: on the trajectory layer, draw over part of a line to replace it, or from a "
      "line's start to redraw it; on a posture, drag its joints. Ctrl+Z undoes the stroke and its motion.");
  // What the pen edits: the lines (pen) or a posture's joints (label tool, drag).
  const struct { Layer layer; const char* name; } targets[] = {
      {Layer::trajectories, "Lines"}, {Layer::initial, "Initial joints"}, {Layer::closing, "Closing joints"}};
  for (const auto& t : targets) {
    LayerColor c = layerColor(t.layer);
    bool on = s.layer == t.layer;
    if (t.layer != Layer::trajectories) flow(buttonWidth(t.name));
    ImGui::PushStyleColor(ImGuiCol_Button,
                          on ? ImVec4(c.r / 255.f, c.g / 255.f, c.b / 255.f, 1) : ImVec4(0.25f, 0.27f, 0.31f, 1));
    if (ImGui::Button(t.name))
      setLayer(s, t.layer), setTool(s, t.layer == Layer::trajectories ? Tool::pen : Tool::label);
    ImGui::PopStyleColor();
  }
  if (ImGui::Button("Export motion...")) openExportBrowser(s, motionExportName(s));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("BVH on the source skeleton; a path ending in .gltf or .glb writes glTF 2.0");
}

// Ranked results, each with a thumbnail of its first, middle and last pose;
// names and scores that do not fit are cut, whole on hover.
void resultList(AppState& s) {
  const float h = 46;
  auto measure = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
  for (int r = 0; r < int(s.results.size()); ++r) {
    const auto& res = s.results[r];
    ImGui::PushID(r);
    std::string name = res.clipIndex >= 0 && res.clipIndex < int(s.clips.size()) ? s.clips[res.clipIndex].name : "?";
    if (name.rfind("dataset-1_", 0) == 0) name = name.substr(10);
    char detail[160];
    std::snprintf(detail, sizeof detail, "%s%sframes %d-%d  score %.3f", res.mirrored ? "mirrored, " : "",
                  res.closingLaidOut ? "in place, " : "", res.startFrame, res.endFrame, res.score);
    const std::string first = std::to_string(r + 1) + ". " + name;
    ImVec2 p = ImGui::GetCursorScreenPos();
    if (ImGui::Selectable("##result", s.chosenResult == r, 0, ImVec2(0, h))) chooseResult(s, r);
    const bool hovered = ImGui::IsItemHovered();
    const float textX = p.x + 3 * (h - 4) + 10;
    const float room = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x - textX - 4;
    const std::string a = elideToWidth(first, room, measure), b = elideToWidth(detail, room, measure);
    if (r < int(s.resultThumbnails.size()))
      drawResultThumbnail(ImGui::GetWindowDrawList(), s.resultThumbnails[r], {p.x + 2, p.y + 2}, {3 * (h - 4), h - 4});
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddText(ImVec2(textX, p.y + 4), ImGui::GetColorU32(ImGuiCol_Text), a.c_str());
    dl->AddText(ImVec2(textX, p.y + 4 + ImGui::GetTextLineHeight()), ImGui::GetColorU32(ImGuiCol_Text), b.c_str());
    if (hovered && (a != first || b != detail)) ImGui::SetTooltip("%s\n%s", first.c_str(), detail);
    ImGui::PopID();
  }
}

// The latest message about a step, under it, with a button that dismisses it.
// Step 4: how long the motion takes ("any" unless ticked); retrieval looks for segments of about that long.
void durationControl(AppState& s) {
  bool on = s.doc.durationSeconds.has_value();
  if (ImGui::Checkbox("Duration", &on)) setSketchDuration(s, on ? std::optional<double>(2.0) : std::nullopt);
  if (ImGui::IsItemHovered())
    wrappedTooltip(
        "How long the motion takes, initial to closing posture. Unticked: any. The search prefers "
        "motions of about that length (a run from a walk over the same ground), and Apply plays the chosen "
        "motion over it where that is within 1.5x of its own length (further, it keeps its own and says why).");
  ImGui::SameLine();
  if (!on) {
    ImGui::TextDisabled("any");
    return;
  }
  float v = float(*s.doc.durationSeconds);
  ImGui::SetNextItemWidth(120);
  if (ImGui::InputFloat("s##duration", &v, 0.1f, 0.5f, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue))
    setSketchDuration(s, std::clamp(double(v), 0.1, kMaxSketchDurationSeconds));
}

// Step 4: the lines, each with its joint and its timing.
void trajectoryLines(AppState& s) {
  ImGui::TextWrapped(
      "Draw a line from a joint of the initial posture along its path. It binds to the joint it starts at; drag "
      "its start to rebind.");
  layerButtons(s, {Layer::trajectories});
  for (int t = 0; t < int(s.doc.trajectories.size()); ++t) {
    ImGui::PushID(t);
    auto& tr = s.doc.trajectories[t];
    ImGui::SetNextItemWidth(110);
    if (ImGui::BeginCombo("##joint", sketchJointName(tr.joint))) {
      for (int j = 0; j < kSketchJointCount; ++j)
        if (ImGui::Selectable(sketchJointName(j), tr.joint == SketchJoint(j))) rebindTrajectory(s, t, SketchJoint(j));
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    ImGui::Text("line %d, %d points", t + 1, int(tr.points.size()));
    flow(checkboxWidth("pen pace"));
    bool pen = tr.penTiming;
    if (ImGui::Checkbox("pen pace", &pen)) setTrajectoryPenTiming(s, t, pen);
    if (ImGui::IsItemHovered()) wrappedTooltip(kPenPaceTip);
    ImGui::PopID();
  }
  if (s.doc.trajectories.empty()) ImGui::TextDisabled("No trajectory lines yet.");
  ImGui::Checkbox("New lines take the pen's pace", &s.penTimingForNewLines);
  if (ImGui::IsItemHovered()) wrappedTooltip(kPenPaceTip);
  durationControl(s);
}

void stepMessage(AppState& s, WorkflowStep st) {
  const Message* m = latestMessage(s, stepTopic(st));
  if (!m) return;
  ImVec4 col = m->tier == Message::error     ? ImVec4(1, 0.5f, 0.45f, 1)
               : m->tier == Message::warning ? ImVec4(1, 0.8f, 0.45f, 1)
                                             : ImVec4(0.6f, 0.85f, 1, 1);
  ImGui::PushStyleColor(ImGuiCol_Text, col);
  ImGui::PushTextWrapPos(ImGui::GetContentRegionMax().x - 28);
  ImGui::TextUnformatted(m->text.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopStyleColor();
  ImGui::SameLine(ImGui::GetContentRegionMax().x - 22);
  if (ImGui::SmallButton("x##stepmsg")) clearMessages(s, stepTopic(st));
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Dismiss");
}

// Why the last open failed, at the top of the panel (not over the ink), until dismissed; a new one scrolls the
// panel up to it (the panel may be scrolled down to step 5, where only the error's tail would show).
void documentErrorBox(AppState& s) {
  if (!s.documentError) return;
  if (s.revealDocumentError) ImGui::SetScrollY(0), s.revealDocumentError = false;
  ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.55f, 0.5f, 1));
  ImGui::PushTextWrapPos(0);
  ImGui::TextUnformatted(s.documentError->c_str());
  ImGui::PopStyleColor();
  ImGui::TextUnformatted(documentErrorNote(s).c_str());
  ImGui::PopTextWrapPos();
  if (ImGui::Button("Dismiss##openerror")) dismissDocumentError(s);
  ImGui::Separator();
}
}  // namespace

void drawWorkflow(AppState& s) {
  documentErrorBox(s);
  int current = int(s.step);
  for (int i = 0; i < 5; ++i) {
    WorkflowStep st = WorkflowStep(i);
    stepMarker(stepDone(s, st), i == current);
    ImGui::SetNextItemOpen(i == current && !s.stepFolded, ImGuiCond_Always);
    bool open = ImGui::CollapsingHeader(kStepTitles[i]);
    if (ImGui::IsItemClicked()) clickStepHeader(s, st);
    if (!open || (i == current && s.stepFolded)) continue;
    // A click just after a header click (which moved the panel) presses nothing: disabled for that frame only,
    // at full alpha, so nothing dims.
    const bool ignoreClick = stepContentIgnoresClick(s, ImGui::IsMouseClicked(ImGuiMouseButton_Left));
    if (ignoreClick) ImGui::PushStyleVar(ImGuiStyleVar_DisabledAlpha, 1.0f), ImGui::BeginDisabled();
    ImGui::Indent(8);
    switch (st) {
      case WorkflowStep::tpose:
        ImGui::TextWrapped(
            "Draw the character standing in a T-pose, facing you, or generate it from the library skeleton.");
        layerButtons(s, {Layer::tpose});
        toolButtons(s);
        {
          float h = float(s.tposeHeightPixels);
          ImGui::SetNextItemWidth(140);
          if (ImGui::SliderFloat("figure height (px)", &h, 150, 900, "%.0f")) s.tposeHeightPixels = h;
        }
        ImGui::BeginDisabled(s.clips.empty());
        if (ImGui::Button("Generate T-pose from library skeleton")) generateTPoseFromLibrary(s);
        ImGui::EndDisabled();
        if (s.clips.empty()) ImGui::TextDisabled("(needs a motion library; see the 3D view)");
        break;
      case WorkflowStep::postures:
        ImGui::TextWrapped(
            "Draw the first and the last posture of the motion freehand. The T-pose stays faint as a reference.");
        layerButtons(s, {Layer::initial, Layer::closing});
        toolButtons(s);
        ImGui::Text("Strokes: initial %d, closing %d", int(s.doc.initial.strokes.size()),
                    int(s.doc.closing.strokes.size()));
        ImGui::SetNextItemWidth(140);
        {
          float sm = float(s.smoothing), w = float(s.inkWidth);
          if (ImGui::SliderFloat("smoothing", &sm, 0, 1, "%.2f")) s.smoothing = sm;
          ImGui::SetNextItemWidth(140);
          if (ImGui::SliderFloat("ink width", &w, 1, 12, "%.1f px")) s.inkWidth = w;
        }
        break;
      case WorkflowStep::labels:
        ImGui::TextWrapped(
            "Place the joints on each figure. Suggest reads them all from your strokes, the T-pose first; then "
            "confirm or drag.");
        layerButtons(s, {Layer::tpose, Layer::initial, Layer::closing});
        {
          const bool suggest = ImGui::Button("Suggest missing joints");
          if (suggest) suggestJointsOnEveryFigure(s);
          tooltipUntilPressed(suggest, "Suggest",
                              "Read the missing joints of every figure from your strokes; guesses are marked ?");
        }
        flow(buttonWidth("Remove selected"));
        if (ImGui::Button("Remove selected")) clearJoint(s, s.layer, s.labelJoint);
        facingLine(s);
        // Its word (what Suggest placed, a flip) under the buttons that made it: below the joint list it is out
        // of the 1024x600 window's view.
        stepMessage(s, st);
        jointChecklist(s);
        break;
      case WorkflowStep::trajectories:
        trajectoryLines(s);
        break;
      case WorkflowStep::findMotion:
        if (!s.retrieve) {
          ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.45f, 1));
          ImGui::TextWrapped("Retrieval is not available yet: the motion search library is still being built. "
                             "When it lands, this step ranks library segments that match your postures and "
                             "trajectories; pick one to see it in the 3D view.");
          ImGui::PopStyleColor();
          if (motionApplied(s)) findMotionApplyControls(s);  // a motion opened with the sketch
        } else {
          if (retrievalRunning(s)) {
            const double f = s.retrievalJob->progress.fraction();
            if (f >= 0)
              ImGui::Text("Searching the library... %.0f%% (%.1f s)", 100 * f, s.now - s.retrievalJob->startedAt);
            else
              ImGui::Text("Searching the library... %.1f s", s.now - s.retrievalJob->startedAt);
            ImGui::SameLine();
            if (ImGui::Button("Cancel")) cancelRetrieval(s);
          } else if (s.retrievalJob) {
            ImGui::TextDisabled("Finishing the cancelled search...");
          } else if (ImGui::Button("Find motion")) {
            startRetrieval(s);
          }
          findMotionApplyControls(s);
          if (!motionApplied(s)) {
            ImGui::Checkbox("Results as you draw", &s.resultsAsYouDraw);
            if (ImGui::IsItemHovered())
              ImGui::SetTooltip("Once every figure is labelled, search again after each stroke or joint drag;\n"
                                "the best segment shows in the 3D view. Apply stays yours to press.");
          }
          if (const std::string missing = missingForSearch(s.doc); !missing.empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.8f, 0.45f, 1));
            ImGui::TextWrapped("%s", missing.c_str());
            ImGui::PopStyleColor();
          }
          resultList(s);
        }
        break;
    }
    if (st != WorkflowStep::labels) stepMessage(s, st);
    ImGui::Unindent(8);
    if (ignoreClick) ImGui::EndDisabled(), ImGui::PopStyleVar();
    ImGui::Spacing();
  }
}

}  // namespace ms::ui
