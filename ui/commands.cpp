// Commands, in sections: messages; strokes and joints; selection; files and
// recovery; library and playback; retrieval.
#include "ui/commands.h"
#include "ui/keys_tab.h"
#include "ui/script_tab.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "motion/file_io.h"
#include "motion/forward_kinematics.h"
#include "motion/hash.h"
#include "motion/mirror.h"
#include "sketch/joint_suggestion.h"
#include "sketch/facing.h"
#include "sketch/joint_snap.h"
#include "sketch/stroke_labelling.h"
#include "sketch/tpose_figure.h"
#include "ui/motion_edit.h"
#include "ui/panels.h"
#include "ui/recovery_writer.h"

namespace ms::ui {

const char* layerName(Layer l) {
  switch (l) {
    case Layer::tpose: return "T-pose";
    case Layer::initial: return "Initial posture";
    case Layer::closing: return "Closing posture";
    case Layer::trajectories: return "Trajectory lines";
  }
  return "?";
}

Figure& layerFigure(SketchDocument& doc, Layer l) {
  return l == Layer::tpose ? doc.tpose : l == Layer::closing ? doc.closing : doc.initial;
}
const Figure& layerFigure(const SketchDocument& doc, Layer l) {
  return l == Layer::tpose ? doc.tpose : l == Layer::closing ? doc.closing : doc.initial;
}

int totalInkPoints(const SketchDocument& doc) {
  int n = 0;
  for (const Figure* f : {&doc.tpose, &doc.initial, &doc.closing})
    for (const auto& s : f->strokes) n += int(s.points.size());
  for (const auto& t : doc.trajectories) n += int(t.points.size());
  return n;
}

std::string statusCounts(const AppState& s) {
  auto counted = [](int n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  return counted(totalInkPoints(s.doc), "ink point", "ink points") + "   " +
         counted(int(s.doc.trajectories.size()), "line", "lines") +
         "   library: " + counted(int(s.clips.size()), "clip", "clips");
}

void postMessage(AppState& s, Message::Tier tier, std::string text, std::string topic) {
  std::fprintf(stderr, "motionsketch: %s\n", text.c_str());
  if (!topic.empty()) clearMessages(s, topic);  // the newest word on a topic replaces the older ones
  s.messages.push_back({tier, std::move(text), std::move(topic), s.docRevision});
  if (s.messages.size() > 50) s.messages.erase(s.messages.begin());
}

void postSketchTabMessage(AppState& s, Message::Tier tier, std::string text) {
  postMessage(s, tier, std::move(text));
  s.messages.back().tab = SideTab::sketch;
}

void clearMessages(AppState& s, const std::string& topic) {
  std::erase_if(s.messages, [&](const Message& m) { return m.topic == topic; });
}

const char* stepTopic(WorkflowStep step) {
  switch (step) {
    case WorkflowStep::tpose: return "step:tpose";
    case WorkflowStep::postures: return "step:postures";
    case WorkflowStep::labels: return "step:labels";
    case WorkflowStep::trajectories: return "step:trajectories";
    case WorkflowStep::findMotion: return "step:find";
  }
  return "";
}

const Message* latestMessage(const AppState& s, const std::string& topic) {
  for (auto it = s.messages.rbegin(); it != s.messages.rend(); ++it)
    if (it->topic == topic) return &*it;
  return nullptr;
}

const Message* statusLineMessage(const AppState& s) {
  if (s.messages.empty()) return nullptr;
  const Message& m = s.messages.back();
  if (m.topic.empty() && m.revision != s.docRevision) return nullptr;
  if (m.tab && *m.tab != s.tab) return nullptr;  // another tab's word (the Sketch tab's refinement)
  return &m;
}

void dismissDocumentError(AppState& s) {
  s.documentError.reset();
  s.revealDocumentError = false;
  clearMessages(s, kOpenErrorTopic);
}

std::string documentErrorNote(const AppState& s) {
  if (totalInkPoints(s.doc) == 0) return "The canvas holds a new, empty sketch. File > Open to try another file.";
  return "The sketch you had is still open, unchanged" +
         std::string(s.documentPath.empty() ? "" : " (" + s.documentPath + ")") + ". File > Open to try another file.";
}

std::string jointDisplayName(SketchJoint j) {
  std::string n = sketchJointName(j);
  if (n.rfind("l_", 0) == 0) n = "left " + n.substr(2);
  else if (n.rfind("r_", 0) == 0) n = "right " + n.substr(2);
  return n;
}

std::string boneDisplayName(const std::string& bone) {
  const size_t dash = bone.find('-');
  if (dash == std::string::npos) return bone;
  const auto a = sketchJointFromName(bone.substr(0, dash)), b = sketchJointFromName(bone.substr(dash + 1));
  if (!a || !b) return bone;
  std::string first = jointDisplayName(*a), second = jointDisplayName(*b);
  for (const char* side : {"left ", "right "})
    if (first.rfind(side, 0) == 0 && second.rfind(side, 0) == 0) second = second.substr(std::strlen(side));
  return first + "-" + second;
}

std::string missingForSearch(const SketchDocument& d) {
  std::string out;
  const std::pair<const char*, const Figure*> figs[] = {
      {"The T-pose", &d.tpose}, {"The initial posture", &d.initial}, {"The closing posture", &d.closing}};
  for (auto [name, f] : figs) {
    std::string list;
    int n = 0;
    for (int j = 0; j < kRequiredSketchJoints; ++j)
      if (!f->joints[j]) list += std::string(n++ ? ", " : "") + jointDisplayName(SketchJoint(j));
    if (n == 0) continue;
    if (n == kRequiredSketchJoints) list = "all its joints";
    out += std::string(out.empty() ? "" : "\n") + name + " still needs: " + list +
           " (click on the figure to place them, or Suggest missing joints in step 3)";
  }
  for (size_t i = 0; i < d.trajectories.size(); ++i)
    if (d.trajectories[i].points.size() < 2)
      out += std::string(out.empty() ? "" : "\n") + "Trajectory line " + std::to_string(i + 1) +
             " is a single dot: draw it again as a line";
  return out;
}

static void edit(AppState& s, const std::string& label) {
  // What Find motion said was missing is shown live in step 5 now; its old word goes.
  std::erase_if(s.messages, [](const Message& m) {
    return m.topic == stepTopic(WorkflowStep::findMotion) && m.tier == Message::warning;
  });
  s.history.record(label, s.doc);
  ++s.docRevision;
  ++s.editCount;
  s.dirty = true;
  s.autosavedSinceEdit = false;
}

// ---------------------------------------------------------------- strokes
void beginStroke(AppState& s, Vec2 c, double time, double pressure, double tiltX, double tiltY) {
  s.liveStroke = Stroke{};
  s.liveStrokeStart = time;
  s.liveStrokeAutosavedPoints = 0;
  s.smoother.strength = s.smoothing;
  s.smoother.begin();
  s.liveStroke->points.push_back(s.smoother.add({c.x, c.y, 0, pressure, tiltX, tiltY}));
}

void extendStroke(AppState& s, Vec2 c, double time, double pressure, double tiltX, double tiltY) {
  if (!s.liveStroke) return;
  auto& pts = s.liveStroke->points;
  InkPoint raw{c.x, c.y, std::max(0.0, time - s.liveStrokeStart), pressure, tiltX, tiltY};
  if (!pts.empty() && std::hypot(raw.x - s.smoother.last.x, raw.y - s.smoother.last.y) < 0.25) return;
  pts.push_back(s.smoother.add(raw));
}

// How often a line is meant for a joint, where two lie about as near its start: the root (drawn on the hips,
// where the labels put the hips too), the hands, the feet, the head, then the rest.
static int lineJointRank(SketchJoint j) {
  switch (j) {
    case SketchJoint::root:
      return 0;
    case SketchJoint::l_wrist:
    case SketchJoint::r_wrist:
      return 1;
    case SketchJoint::l_ankle:
    case SketchJoint::r_ankle:
      return 2;
    case SketchJoint::head:
      return 3;
    default:
      return 4;
  }
}

SketchJoint lineJointAt(const Figure& f, Vec2 p, double tie, double* distance) {
  double best = 1e300;
  for (const auto& j : f.joints)
    if (j) best = std::min(best, length(*j - p));
  SketchJoint chosen = SketchJoint::root;
  int rank = 1 << 30;
  for (int j = 0; j < kSketchJointCount; ++j)
    if (f.joints[j] && length(*f.joints[j] - p) <= best + tie && lineJointRank(SketchJoint(j)) < rank)
      chosen = SketchJoint(j), rank = lineJointRank(chosen);
  if (distance) *distance = best;
  return chosen;
}

std::optional<SketchJoint> jointUnderPress(const Figure& f, Vec2 p, double radius, std::optional<SketchJoint> chosen) {
  if (chosen && f.joints[int(*chosen)] && length(*f.joints[int(*chosen)] - p) <= radius) return chosen;
  std::optional<SketchJoint> found;
  double best = radius;
  for (int j = 0; j < kSketchJointCount; ++j)
    if (f.joints[j] && length(*f.joints[j] - p) <= best) best = length(*f.joints[j] - p), found = SketchJoint(j);
  return found;
}

std::optional<int> lineStartUnderPress(const SketchDocument& d, Vec2 p, double radius) {
  std::optional<int> found;
  double best = radius;
  for (int t = 0; t < int(d.trajectories.size()); ++t) {
    const auto& pts = d.trajectories[t].points;
    if (pts.empty()) continue;
    const double dist = length(Vec2{pts[0].x, pts[0].y} - p);
    if (dist <= best) best = dist, found = t;
  }
  return found;
}

// Joints closer together than this many screen pixels are a tie for a line's start (lineJointAt).
static double lineJointTie(const AppState& s) { return 6.0 / std::max(1e-6, s.canvas.scale()); }

void endStroke(AppState& s) {
  if (!s.liveStroke) return;
  Stroke stroke = std::move(*s.liveStroke);
  s.liveStroke.reset();
  if (stroke.points.empty()) return;
  s.autosaveAtPenUp = true;  // the finished stroke goes to the recovery file at once
  if (s.layer == Layer::trajectories && motionApplied(s)) {
    // Editing by redrawing: a stroke over a line replaces that part of it,
    // one from a line's start replaces the line; the motion follows
    // (ui/motion_edit.h re-refines once the document changed).
    double snap = 30.0 / std::max(1e-6, s.canvas.scale());  // 30 screen pixels
    TrajectoryStrokeEdit e = classifyTrajectoryStroke(s.doc, stroke.points, snap);
    if (e.kind != TrajectoryStrokeEdit::newLine) {
      edit(s, e.kind == TrajectoryStrokeEdit::overdraw ? "Overdraw line" : "Redraw line");
      s.doc.trajectories[e.trajectory].points = std::move(e.points);
      return;
    }
  }
  if (s.layer == Layer::trajectories) {
    // A trajectory binds to the initial-posture joint nearest its start.
    double d = 0;
    const SketchJoint j =
        lineJointAt(s.doc.initial, {stroke.points.front().x, stroke.points.front().y}, lineJointTie(s), &d);
    edit(s, "Draw line");
    s.doc.trajectories.push_back({j, std::move(stroke.points), ""});
    s.doc.trajectories.back().penTiming = s.penTimingForNewLines;
    if (d > 60)
      postMessage(
          s, Message::warning,
          "Line " + std::to_string(s.doc.trajectories.size()) + " follows the " + jointDisplayName(j) +
              ", the nearest joint, though it starts far from it: drag its start onto the joint it should follow",
          stepTopic(s.step));  // in the step the user is in (step 5 draws lines too), where they look
    return;
  }
  edit(s, "Draw stroke");
  layerFigure(s.doc, s.layer).strokes.push_back(std::move(stroke));
}

// One undo step per eraser drag: the first hit of a drag records it, later
// hits of the same drag only change the document.
static void eraseEdit(AppState& s, const char* label) {
  if (!s.eraseRecorded) {
    edit(s, label);
    s.eraseRecorded = true;
    return;
  }
  ++s.docRevision;
  s.dirty = true;
  s.autosavedSinceEdit = false;
}

void beginErase(AppState& s) { s.eraseRecorded = false; }

void eraseAt(AppState& s, Vec2 c, double radius) {
  if (s.layer == Layer::trajectories) {
    for (int i = int(s.doc.trajectories.size()) - 1; i >= 0; --i)
      if (distanceToPolyline(s.doc.trajectories[i].points, c) <= radius) {
        eraseEdit(s, "Erase");
        s.doc.trajectories.erase(s.doc.trajectories.begin() + i);
      }
    return;
  }
  Figure& f = layerFigure(s.doc, s.layer);
  auto hits = strokesNear(f, c, radius);
  if (hits.empty()) return;
  eraseEdit(s, "Erase");
  for (auto it = hits.rbegin(); it != hits.rend(); ++it) f.strokes.erase(f.strokes.begin() + *it);
}

void setJoint(AppState& s, Layer layer, SketchJoint j, Vec2 c, const std::string& label) {
  clearMessages(s, stepTopic(WorkflowStep::labels));  // e.g. "Suggestions need the T-pose joints"
  if (layer != Layer::trajectories) s.uncertainJoints[int(layer)][int(j)] = false;  // the user's own place
  edit(s, label + " " + sketchJointName(j));
  layerFigure(s.doc, layer).set(j, c);
}

void clearJoint(AppState& s, Layer layer, SketchJoint j) {
  if (!layerFigure(s.doc, layer).has(j)) return;
  edit(s, std::string("Remove joint ") + sketchJointName(j));
  layerFigure(s.doc, layer).joints[int(j)].reset();
}

namespace {
bool hasSidedJoint(const Figure& f) {
  for (int j = 0; j < kSketchJointCount; ++j)
    if (f.joints[j] && mirrorJoint(SketchJoint(j)) != SketchJoint(j)) return true;
  return false;
}
}  // namespace

std::string facingDisplay(const Figure& f) {
  const Facing facing = figureFacing(f);
  if (facing == Facing::unknown && hasSidedJoint(f)) return "side on";
  return facingWords(facing);
}

namespace {
std::string figureWords(Layer layer);
}  // namespace

void flipFigureSides(AppState& s, Layer layer) {
  if (layer == Layer::trajectories) return;
  Figure& f = layerFigure(s.doc, layer);
  if (!hasSidedJoint(f)) {
    postMessage(s, Message::warning, "Label the figure first (Suggest missing joints): then its facing can be flipped",
                stepTopic(WorkflowStep::labels));
    return;
  }
  edit(s, "Flip left and right");
  flipSides(f);
  auto& flags = s.uncertainJoints[int(layer)];
  for (int j = 0; j < kSketchJointCount; ++j)
    if (const int m = int(mirrorJoint(SketchJoint(j))); m > j) std::swap(flags[j], flags[m]);
  // The note names the figure: it stays in step 3 while another figure is chosen, whose facing may differ.
  const std::string now = figureFacing(f) == Facing::unknown
                              ? std::string("its left and right swapped, blue now its left")
                              : std::string("it faces ") + facingWords(figureFacing(f));
  postMessage(s, Message::info, "Flipped " + figureWords(layer) + ": " + now + " (Ctrl+Z undoes it)",
              stepTopic(WorkflowStep::labels));
}

namespace {
// The joints Suggest would place on a figure, read from its strokes
// (sketch/stroke_labelling.h) with the T-pose's proportions when it is
// labelled, else the T-pose fitted to the drawing; `why` when it does not read.
struct FigureSuggestion {
  JointSuggestion sug;
  std::array<bool, kSketchJointCount> unsure{};
  std::string why;
  bool any = false;  // a joint the figure does not have yet
};
FigureSuggestion readSuggestion(const SketchDocument& d, Layer layer) {
  const Figure& f = layerFigure(d, layer);
  const Figure& templ = d.tpose;
  const bool templLabelled = layer != Layer::tpose && templ.joints[0].has_value();
  const StrokeLabelling read = labelStrokes(f, templLabelled ? &templ : nullptr);
  FigureSuggestion out;
  if (read.ok) {
    out.sug.joints = read.joints;
    out.unsure = read.uncertain;
    // The raster's half-pixel rounding undone: onto a stroke crossing, end or corner within 4 px.
    std::vector<Vec2> exact = strokeCrossings(f);
    for (const Vec2& p : strokeFeaturePoints(f)) exact.push_back(p);
    for (auto& j : out.sug.joints) {
      if (!j) continue;
      const Vec2 at = *j;
      double best = 4.0;
      for (const Vec2& p : exact)
        if (length(p - at) < best) best = length(p - at), j = p;
    }
  } else if (templLabelled) {
    out.sug = suggestJointsSnapped(templ, f);  // ends, corners and crossings
    out.unsure.fill(true);
  }
  if (!read.ok) out.why = read.why;
  for (int j = 0; j < kSketchJointCount; ++j) out.any |= out.sug.joints[j] && !f.joints[j];
  return out;
}
// Places the suggested joints the figure does not have, their guess marks
// into `flags` when given; returns how many, the guesses' names in `check`.
int placeSuggestion(Figure& f, std::array<bool, kSketchJointCount>* flags, const FigureSuggestion& fs,
                    std::string& check) {
  int placed = 0;
  for (int j = 0; j < kSketchJointCount; ++j)
    if (fs.sug.joints[j] && !f.joints[j]) {
      f.joints[j] = fs.sug.joints[j];
      if (flags) (*flags)[j] = fs.unsure[j];
      ++placed;
      if (fs.unsure[j]) check += std::string(check.empty() ? "" : ", ") + jointDisplayName(SketchJoint(j));
    }
  return placed;
}
std::string figureWords(Layer layer) {  // "the T-pose", "the initial posture"
  std::string where = layerName(layer);
  if (layer != Layer::tpose) where[0] = char(std::tolower(where[0]));
  return "the " + where;
}
}  // namespace

void acceptJointSuggestions(AppState& s, Layer layer) {
  if (layer == Layer::trajectories) return;
  const FigureSuggestion fs = readSuggestion(s.doc, layer);
  const char* topic = stepTopic(WorkflowStep::labels);
  if (!fs.any) {
    postMessage(s, Message::warning,
                layerFigure(s.doc, layer).strokes.empty() ? "Nothing to suggest: draw the figure first"
                : !fs.why.empty()                         ? fs.why
                                                          : "Every joint is placed already: drag any that are off",
                topic);
    return;
  }
  edit(s, "Suggest joints");
  std::string check;
  const int placed = placeSuggestion(layerFigure(s.doc, layer), &s.uncertainJoints[int(layer)], fs, check);
  const std::string where = figureWords(layer);
  if (!check.empty())
    postMessage(s, Message::warning,
                "Placed " + std::to_string(placed) + " joints on " + where + ". Not sure of: " + check +
                    " (marked ?): drag them where they belong" + (fs.why.empty() ? "" : " (" + fs.why + ")"),
                topic);
  else
    postMessage(s, Message::info,
                "Placed " + std::to_string(placed) + " joints on " + where +
                    " from your strokes: drag any that are off",
                topic);
}

void suggestJointsOnEveryFigure(AppState& s) {
  std::vector<Layer> todo;
  for (Layer l : {Layer::tpose, Layer::initial, Layer::closing}) {
    const Figure& f = layerFigure(s.doc, l);
    bool missing = false;
    for (int j = 0; j < kRequiredSketchJoints; ++j) missing |= !f.joints[j];
    if (!f.strokes.empty() && missing) todo.push_back(l);
  }
  // One figure to read (or none): what Suggest says of that figure alone.
  if (todo.size() <= 1) return acceptJointSuggestions(s, todo.empty() ? s.layer : todo[0]);
  // Read on a copy, the T-pose first, so the postures are read with its proportions; then placed in one undo step.
  SketchDocument d = s.doc;
  std::vector<std::pair<Layer, FigureSuggestion>> read;
  std::string placedWords, checkWords, notRead;
  for (Layer l : todo) {
    FigureSuggestion fs = readSuggestion(d, l);
    if (!fs.any) {
      if (!fs.why.empty()) notRead += (notRead.empty() ? "" : "; ") + figureWords(l) + ": " + fs.why;
      continue;
    }
    std::string unused;
    placeSuggestion(layerFigure(d, l), nullptr, fs, unused);
    read.emplace_back(l, std::move(fs));
  }
  if (!read.empty()) edit(s, "Suggest joints");
  for (const auto& [l, fs] : read) {
    std::string check;
    const int placed = placeSuggestion(layerFigure(s.doc, l), &s.uncertainJoints[int(l)], fs, check);
    placedWords += (placedWords.empty() ? "" : ", ") + std::to_string(placed) + " on " + figureWords(l);
    if (!check.empty()) checkWords += (checkWords.empty() ? "" : "; ") + figureWords(l) + ": " + check;
  }
  const char* topic = stepTopic(WorkflowStep::labels);
  if (placedWords.empty()) {
    postMessage(s, Message::warning,
                notRead.empty() ? "Every joint your strokes show is placed already: drag any that are off"
                                : "Nothing placed. Not read: " + notRead,
                topic);
    return;
  }
  std::string text = "Placed joints from your strokes: " + placedWords + ".";
  if (!checkWords.empty()) text += " Not sure of (marked ?): " + checkWords + ". Drag them where they belong.";
  else text += " Drag any that are off.";
  if (!notRead.empty()) text += " Not read: " + notRead + ".";
  postMessage(s, checkWords.empty() && notRead.empty() ? Message::info : Message::warning, text, topic);
}

void clearLayer(AppState& s, Layer layer) {
  edit(s, std::string("Clear ") + layerName(layer));
  if (layer == Layer::trajectories) s.doc.trajectories.clear();
  else layerFigure(s.doc, layer) = Figure{};
}

void rebindTrajectory(AppState& s, int t, SketchJoint j) {
  if (t < 0 || t >= int(s.doc.trajectories.size()) || s.doc.trajectories[t].joint == j) return;
  edit(s, std::string("Rebind line to ") + sketchJointName(j));
  s.doc.trajectories[t].joint = j;
}

void setTrajectoryPenTiming(AppState& s, int t, bool on) {
  if (t < 0 || t >= int(s.doc.trajectories.size()) || s.doc.trajectories[t].penTiming == on) return;
  edit(s, on ? "Time line from the pen" : "Time line from its shape");
  s.doc.trajectories[t].penTiming = on;
}

void setSketchDuration(AppState& s, std::optional<double> seconds) {
  if (seconds && !(*seconds > 0 && *seconds <= kMaxSketchDurationSeconds)) return;
  if (seconds == s.doc.durationSeconds) return;
  char label[64];
  if (seconds) std::snprintf(label, sizeof label, "Set duration %.2f s", *seconds);
  edit(s, seconds ? label : "Duration: any");
  s.doc.durationSeconds = seconds;
}

bool generateTPoseFromLibrary(AppState& s) {
  if (s.clips.empty() || !s.roles) {
    postMessage(s, Message::warning, "No library skeleton loaded: import a BVH folder first (see the 3D view)",
                stepTopic(WorkflowStep::tpose));
    return false;
  }
  auto lengths = restBoneLengths(*s.clips.front().skeleton, *s.roles);
  // A symmetric figure: the skeleton's left and right bones can differ (the
  // shoulders were 53 and 26 px apart from the neck in a 420 px figure of
  // the Bandai Namco skeleton, the rest pose's clavicles not alike), so each
  // pair takes the mean of its two lengths.
  const auto& bones = sketchBones();
  for (size_t b = 0; b < bones.size() && b < lengths.size(); ++b) {
    const std::string child = sketchJointName(bones[b].second);
    if (child.rfind("l_", 0) != 0) continue;
    for (size_t m = 0; m < bones.size() && m < lengths.size(); ++m)
      if (sketchJointName(bones[m].second) == "r_" + child.substr(2)) {
        const double a = lengths[b], c = lengths[m];
        lengths[b] = lengths[m] = a > 0 && c > 0 ? 0.5 * (a + c) : std::max(a, c);
      }
  }
  double scale = tposeScaleForHeight(lengths, s.tposeHeightPixels);
  // Root placed so the figure stands centred in the left third of the canvas.
  Figure probe = tposeFigure(lengths, {0, 0}, scale);
  double top = 0;
  for (auto& j : probe.joints) if (j) top = std::min(top, j->y);
  Vec2 root{s.doc.canvasWidth * 0.2, 0.5 * (s.doc.canvasHeight - s.tposeHeightPixels) - top};
  edit(s, "Generate T-pose");
  s.doc.tpose = tposeFigure(lengths, root, scale);
  return true;
}

void undo(AppState& s) {
  std::string label = s.history.undoLabel();
  if (s.history.undo(s.doc)) {
    ++s.docRevision, ++s.editCount;
    s.dirty = true, s.autosavedSinceEdit = false;
    postMessage(s, Message::info, "Undid " + label);
  }
}
void redo(AppState& s) {
  std::string label = s.history.redoLabel();
  if (s.history.redo(s.doc)) {
    ++s.docRevision, ++s.editCount;
    s.dirty = true, s.autosavedSinceEdit = false;
    postMessage(s, Message::info, "Redid " + label);
  }
}

// ---------------------------------------------------------------- selection
void setLayer(AppState& s, Layer l) { s.layer = l; }
void setTool(AppState& s, Tool t) { s.tool = t; }
void setStep(AppState& s, WorkflowStep step) {
  if (step != s.step)  // a step's messages are about that step
    for (int i = 0; i < 5; ++i) clearMessages(s, stepTopic(WorkflowStep(i)));
  s.step = step;
  s.stepFolded = false;
  switch (step) {
    case WorkflowStep::tpose: s.layer = Layer::tpose, s.tool = Tool::pen; break;
    case WorkflowStep::postures: if (s.layer != Layer::closing) s.layer = Layer::initial; s.tool = Tool::pen; break;
    case WorkflowStep::labels:
      if (s.layer == Layer::trajectories) s.layer = Layer::initial;
      s.tool = Tool::label;
      nextLabelJoint(s);
      break;
    case WorkflowStep::trajectories: s.layer = Layer::trajectories, s.tool = Tool::pen; break;
    case WorkflowStep::findMotion: break;
  }
}
WorkflowStep stepDocumentNeeds(const SketchDocument& d) {
  auto drawn = [](const Figure& f) { return !f.strokes.empty() || f.has(SketchJoint::root); };
  if (!drawn(d.tpose)) return WorkflowStep::tpose;
  if (drawn(d.initial)) return WorkflowStep::labels;  // (a T-pose not labelled yet is labelled there too)
  return d.tpose.has(SketchJoint::root) ? WorkflowStep::postures : WorkflowStep::tpose;  // unlabelled: maybe unfinished
}
namespace {
// A document just put in place (New, Open, a recovered autosave) starts on the step it needs, its joint list
// afresh: the sketch before's choice in step 3's list is not this one's.
void startWhereTheDocumentNeedsWork(AppState& s) {
  s.labelJoint = SketchJoint::root, s.labelJointPicked = false;
  setStep(s, stepDocumentNeeds(s.doc));
}
}  // namespace
void clickStepHeader(AppState& s, WorkflowStep step) {
  if (step == s.step)
    s.stepFolded = !s.stepFolded;
  else
    setStep(s, step);
  s.stepHeaderClickedAt = s.now;
}
bool stepContentIgnoresClick(const AppState& s, bool clicked) { return clicked && s.now - s.stepHeaderClickedAt < 0.5; }
void nextLabelJoint(AppState& s) {
  const Figure& f = layerFigure(s.doc, s.layer);
  for (int k = 0; k < kSketchJointCount; ++k) {
    int j = (int(s.labelJoint) + k) % kSketchJointCount;
    if (!f.joints[j]) {
      s.labelJoint = SketchJoint(j);
      return;
    }
  }
}

// ---------------------------------------------------------------- files
namespace {
std::uint64_t contentHash(const AppState& s) {
  Fnv1aWords h;  // (in memory only: compared within a session)
  h.add(std::uint64_t(std::hash<std::string>{}(serializeSketch(s.doc))));
  h.add(motionToSaveIdentity(s));
  return h.value();
}
}  // namespace

void markDocumentSaved(AppState& s) {
  s.savedContentHash = contentHash(s);
  s.savedContentKnown = true;
  s.unsavedCheckedRevision = ~0ull;
}

bool hasUnsavedChanges(AppState& s) {
  const std::uint64_t motion = motionToSaveIdentity(s);
  if (s.unsavedCheckedRevision == s.docRevision && s.unsavedCheckedMotion == motion) return s.unsavedCached;
  if (!s.savedContentKnown) {  // a new sketch never saved: compared with an empty one
    AppState empty;
    s.savedContentHash = contentHash(empty);
    s.savedContentKnown = true;
  }
  s.unsavedCached = contentHash(s) != s.savedContentHash;
  s.unsavedCheckedRevision = s.docRevision;
  s.unsavedCheckedMotion = motion;
  return s.unsavedCached;
}

void replaceDocument(AppState& s, std::string what, std::function<void(AppState&)> run) {
  if (s.pendingReplace) return;  // one question at a time
  if (!hasUnsavedChanges(s)) {
    run(s);
    return;
  }
  std::fprintf(stderr, "motionsketch: unsaved changes: asking before %s\n", what.c_str());
  s.pendingReplace = PendingReplace{std::move(what), std::move(run), false};
}

void resolvePendingReplace(AppState& s, UnsavedChoice c) {
  if (!s.pendingReplace) return;
  if (c == UnsavedChoice::cancel) {
    s.pendingReplace.reset();
    s.quitRequested = false;
    return;
  }
  if (c == UnsavedChoice::save) {
    const bool noFile = s.documentPath.empty() && s.savePath.empty();
    if (noFile) {  // the Save-as dialog; the action runs once it saved (saveDocument)
      s.pendingReplace->awaitingSave = true;
      s.showSavePrompt = true;
      return;
    }
    if (!saveDocument(s, "")) return;  // the error is shown; the question stays
  }
  auto run = std::move(s.pendingReplace->run);
  s.pendingReplace.reset();
  run(s);
}

void requestNew(AppState& s) { replaceDocument(s, "starting a new sketch", [](AppState& a) { newDocument(a); }); }
void requestOpen(AppState& s, const std::string& path) {
  replaceDocument(s, "opening " + std::filesystem::path(path).filename().string(),
                  [path](AppState& a) { openDocument(a, path); });
}
void requestQuit(AppState& s) {
  s.quitRequested = true;
  replaceDocument(s, "quitting", [](AppState& a) { a.quitConfirmed = true; });
}

void newDocument(AppState& s) {
  dropAppliedMotion(s);  // the refined motion belongs to the old sketch
  s.savedMotion.reset();
  if (s.keysTab) {  // the Keys tab's work belonged to the old sketch
    const bool printView = s.keysTab->printView;
    s.keysTab.reset();
    if (printView) keysTabState(s).printView = true;
  }
  s.doc = SketchDocument{};
  ++s.docRevision;
  fitCanvas(s);  // the whole paper in view, not the last sketch's zoom or fitted drawing
  s.history.clear();
  s.documentPath.clear();
  s.dirty = false;
  s.documentError.reset();
  s.results.clear(), s.resultThumbnails.clear(), s.chosenResult = -1;  // found for the old sketch
  s.sketchCamera.reset();
  s.uncertainJoints = {};
  startWhereTheDocumentNeedsWork(s);  // a new sketch starts at step 1, on the T-pose layer
  markDocumentSaved(s);
  // The old sketch's words go with it (a Keys tab "undid ..." must not stay on the status line).
  s.messages.clear();
  postMessage(s, Message::info, "New sketch: draw the T-pose (step 1)");
}

bool openDocument(AppState& s, const std::string& path) {
  auto d = loadSketch(path);
  if (!d) {
    Error e = d.error();
    e.file.clear();  // named once, in the first line
    s.documentError = "Could not open " + path + ":\n" + e.str();
    s.revealDocumentError = true;
    postMessage(s, Message::error, *s.documentError, kOpenErrorTopic);
    return false;
  }
  dropAppliedMotion(s);
  s.doc = std::move(*d);
  ++s.docRevision;
  s.history.clear();
  s.documentPath = path;
  s.dirty = false;
  dismissDocumentError(s);
  s.canvas.canvasSize = {s.doc.canvasWidth, s.doc.canvasHeight};
  s.pendingReplace.reset();
  s.uncertainJoints = {};
  s.results.clear(), s.resultThumbnails.clear(), s.chosenResult = -1;  // found for the sketch before
  s.sketchCamera.reset();
  startWhereTheDocumentNeedsWork(s);  // (before "Opened": a step change clears the old step's words)
  const auto bounds = drawingBounds(s.doc);
  if (bounds && (bounds->first.x < 0 || bounds->first.y < 0 || bounds->second.x > s.doc.canvasWidth ||
                 bounds->second.y > s.doc.canvasHeight)) {
    fitDrawing(s);
    postMessage(s, Message::info,
                "Opened " + path +
                    ": the drawing reaches beyond the canvas, so the view shows all of it (View > Fit canvas returns)");
  } else {
    postMessage(s, Message::info, "Opened " + path);
  }
  takeSavedMotionOf(s, s.doc, path);  // (after "Opened": a message about it stays on the status line)
  takeSavedKeysOf(s, s.doc, path);
  markDocumentSaved(s);
  return true;
}

std::optional<std::pair<Vec2, Vec2>> drawingBounds(const SketchDocument& d) {
  Vec2 lo{1e300, 1e300}, hi{-1e300, -1e300};
  auto add = [&](double x, double y) {
    if (farOutsideCanvas(d, x, y)) return;  // a broken point would send the view to infinity
    lo = {std::min(lo.x, x), std::min(lo.y, y)};
    hi = {std::max(hi.x, x), std::max(hi.y, y)};
  };
  for (const Figure* f : {&d.tpose, &d.initial, &d.closing}) {
    for (const auto& j : f->joints)
      if (j) add(j->x, j->y);
    for (const Stroke& st : f->strokes)
      for (const InkPoint& p : st.points) add(p.x, p.y);
  }
  for (const Trajectory& t : d.trajectories)
    for (const InkPoint& p : t.points) add(p.x, p.y);
  if (lo.x > hi.x) return std::nullopt;
  return std::pair{lo, hi};
}

void fitCanvas(AppState& s) {
  s.canvas.canvasSize = {s.doc.canvasWidth, s.doc.canvasHeight};
  s.canvas.pan = {}, s.canvas.zoom = 1, s.canvas.rotationDegrees = 0;
  s.fitDrawingPending = false;
}

void fitDrawing(AppState& s) {
  s.canvas.canvasSize = {s.doc.canvasWidth, s.doc.canvasHeight};
  const auto bounds = drawingBounds(s.doc);
  // A margin of 4% of the larger side, so joints on the rim stay pickable.
  Vec2 lo{0, 0}, hi = s.canvas.canvasSize;
  if (bounds) {
    const double margin = 0.04 * std::max(bounds->second.x - bounds->first.x, bounds->second.y - bounds->first.y);
    lo = bounds->first - Vec2{margin, margin}, hi = bounds->second + Vec2{margin, margin};
  }
  s.fitDrawingPending = !s.canvas.showCanvasRect(lo, hi);
}

bool saveDocument(AppState& s, const std::string& path) {
  std::string target = !path.empty() ? path : !s.documentPath.empty() ? s.documentPath : s.savePath;
  if (target.empty()) {
    s.showSavePrompt = true;
    return false;
  }
  if (auto err = saveSketch(documentToSave(s), target)) {
    postMessage(s, Message::error, "Save failed: " + err->str());
    return false;
  }
  s.documentPath = target;
  s.dirty = false;
  removeRecoveryFiles(s);
  s.autosavedSinceEdit = true;
  markDocumentSaved(s);
  postMessage(s, Message::info, "Saved " + target);
  if (s.pendingReplace && s.pendingReplace->awaitingSave) {  // Save chosen at the unsaved-changes prompt
    auto run = std::move(s.pendingReplace->run);
    s.pendingReplace.reset();
    run(s);
  }
  return true;
}

namespace {
// `d` (s.doc, or it as saved) with the stroke being drawn placed as pen-up would place it.
SketchDocument withLiveStroke(const AppState& s, SketchDocument d) {
  if (!s.liveStroke || s.liveStroke->points.empty()) return d;
  const std::vector<InkPoint>& pts = s.liveStroke->points;
  if (s.layer != Layer::trajectories) {
    layerFigure(d, s.layer).strokes.push_back(*s.liveStroke);
    return d;
  }
  if (motionApplied(s)) {  // as endStroke: an overdraw or redraw of a line
    double snap = 30.0 / std::max(1e-6, s.canvas.scale());
    TrajectoryStrokeEdit e = classifyTrajectoryStroke(d, pts, snap);
    if (e.kind != TrajectoryStrokeEdit::newLine) {
      d.trajectories[e.trajectory].points = std::move(e.points);
      return d;
    }
  }
  const SketchJoint j = lineJointAt(d.initial, {pts.front().x, pts.front().y}, lineJointTie(s));
  d.trajectories.push_back({j, pts, ""});
  d.trajectories.back().penTiming = s.penTimingForNewLines;
  return d;
}
}  // namespace

SketchDocument documentWithLiveStroke(const AppState& s) { return withLiveStroke(s, documentToSave(s)); }

RecoverySnapshot recoverySnapshot(const AppState& s) { return {withLiveStroke(s, s.doc), blocksToSave(s)}; }

std::string renderRecovery(const RecoverySnapshot& snap) {
  return serializeSketch(withSavedBlocks(snap.document, snap.blocks));
}

bool autosaveIfDue(AppState& s) {
  if (s.recoveryPath.empty() || s.recoveryOffer) return false;
  if (s.recoveryWriter)
    if (auto err = s.recoveryWriter->takeError()) {  // a write on the worker failed: say so, and try again when due
      postMessage(s, Message::warning, "Autosave failed: " + err->str());
      if (s.dirty) s.autosavedSinceEdit = false;
      s.liveStrokeAutosavedPoints = ~size_t(0);
    }
  const bool editDue = s.dirty && !s.autosavedSinceEdit;
  // Ink of a stroke still being drawn, grown since the last autosave.
  const size_t livePoints = s.liveStroke ? s.liveStroke->points.size() : 0;
  const bool liveDue = livePoints != s.liveStrokeAutosavedPoints;  // grew, or was dropped without an edit
  if (!editDue && !liveDue) return false;
  const bool penUp = s.autosaveAtPenUp && !s.penDown;
  if (!penUp && s.now - s.lastAutosaveTime < s.autosaveSeconds) return false;
  s.autosaveAtPenUp = false;
  s.lastAutosaveTime = s.now;
  if (s.recoveryWriter) {
    // The snapshot is taken here; JSON, the write and its fsync happen on the worker.
    s.recoveryWriter->write(s.recoveryPath, [snap = recoverySnapshot(s)] { return renderRecovery(snap); },
                            s.documentPath);
  } else {
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(s.recoveryPath).parent_path(), ec);
    if (auto err = writeFileAtomic(s.recoveryPath, renderRecovery(recoverySnapshot(s)))) {
      postMessage(s, Message::warning, "Autosave failed: " + err->str());
      return false;
    }
    writeFileAtomic(s.recoveryPath + ".origin", s.documentPath);
  }
  s.liveStrokeAutosavedPoints = livePoints;
  // A live stroke alone keeps the document's own state: it is not an edit
  // (yet); pen-up makes it one, autosaved at once.
  if (editDue) s.autosavedSinceEdit = true;
  return true;
}

void removeRecoveryFiles(AppState& s) {
  if (s.recoveryWriter) s.recoveryWriter->cancelAndWait();  // no late write may bring them back
  if (s.recoveryPath.empty()) return;
  std::error_code ec;
  std::filesystem::remove(s.recoveryPath, ec);
  std::filesystem::remove(s.recoveryPath + ".origin", ec);
}

void checkRecovery(AppState& s) {
  if (s.recoveryPath.empty() || !std::filesystem::exists(s.recoveryPath)) return;
  auto d = loadSketch(s.recoveryPath);
  if (!d) {
    postMessage(s, Message::warning, "Ignoring an unreadable recovery file: " + d.error().str());
    return;
  }
  auto origin = readWholeFile(s.recoveryPath + ".origin");
  std::string from = origin && !origin->empty() ? *origin : "an unsaved sketch";
  s.recoveryOfferInfo = "motionsketch did not close cleanly. An autosaved copy of " + from + " (" +
                        std::to_string(totalInkPoints(*d)) + " ink points) can be recovered.";
  s.recoveryOffer = std::move(*d);
  postMessage(s, Message::info, "Recovery file found: " + s.recoveryPath);
}

void acceptRecovery(AppState& s) {
  if (!s.recoveryOffer) return;
  auto origin = readWholeFile(s.recoveryPath + ".origin");
  edit(s, "Recover autosave");
  dropAppliedMotion(s);
  s.doc = std::move(*s.recoveryOffer);
  ++s.docRevision;
  s.recoveryOffer.reset();
  if (origin && !origin->empty()) s.documentPath = *origin;
  s.canvas.canvasSize = {s.doc.canvasWidth, s.doc.canvasHeight};
  startWhereTheDocumentNeedsWork(s);
  postMessage(s, Message::info, "Recovered the autosaved sketch (save it to keep it)");
  takeSavedMotionOf(s, s.doc, s.recoveryPath);
  takeSavedKeysOf(s, s.doc, s.recoveryPath);
}

void discardRecovery(AppState& s) {
  s.recoveryOffer.reset();
  removeRecoveryFiles(s);
  postMessage(s, Message::info, "Discarded the recovery file");
}

// ---------------------------------------------------------------- library
void openLibrary(AppState& s, const std::string& location) {
  s.libraryPath = location;
  const std::string path = printableLocation(location);  // a server URI without its password
  // Read-write without creating: only `motionsketch library import` makes a library.
  auto lib = Library::open(location, LibraryMode::readWrite);
  if (!lib && lib.error().message.rfind(kLibraryMissingMessage, 0) == 0) {
    s.libraryMessage = "There is no motion library at " + path + " yet.\nImport a folder of BVH files:\n"
                       "  motionsketch library import FOLDER --db " + path;
    return;
  }
  if (!lib) {
    s.libraryMessage = "Could not open the motion library " + path + ": " + lib.error().str();
    postMessage(s, Message::error, *s.libraryMessage);
    return;
  }
  finishRetrievalBeforeClipsChange(s);
  s.library = std::move(*lib);
  s.clips = s.library->loadAllClips();
  if (s.clips.empty()) {
    s.libraryMessage = "The motion library is empty (" + path + ").\nImport a folder of BVH files:\n"
                       "  motionsketch library import FOLDER --db " + path;
    return;
  }
  auto roles = mapJointRoles(*s.clips.front().skeleton);
  if (roles) s.roles = *roles;
  else postMessage(s, Message::warning, "Library skeleton has unmapped joints: " + roles.error().str());
  s.libraryMessage.reset();
  showClip(s, 0);
}

void showClip(AppState& s, int clipIndex, int startFrame, int endFrame, bool mirrored) {
  if (clipIndex < 0 || clipIndex >= int(s.clips.size())) return;
  const Clip& c = s.clips[clipIndex];
  if (c.frameCount <= 0) return;
  // Another clip or range than the applied result's: back to library motion. The applied one's keeps the
  // refined motion shown (and its range, which a motion retimed to the duration makes longer or shorter).
  const bool applied = appliedMotionIs(s, clipIndex, startFrame, endFrame, mirrored);
  if (s.motionEditor && !applied) dropAppliedMotion(s);
  const bool keepShown = applied && s.previewEdited && s.previewClip == clipIndex && s.previewMirrored == mirrored;
  if (!keepShown && (s.previewClip != clipIndex || s.previewEdited || s.previewMirrored != mirrored))
    s.previewPositions = clipPositions(mirrored ? mirrorClip(c) : c), s.previewEdited = false;
  s.previewMirrored = mirrored;
  s.previewClip = clipIndex;
  s.rangeStart = std::clamp(startFrame, 0, c.frameCount - 1);
  if (!keepShown) s.rangeEnd = endFrame < 0 ? c.frameCount - 1 : std::clamp(endFrame, s.rangeStart, c.frameCount - 1);
  s.frame = s.rangeStart;
  s.playTime = 0;
  // Centre the orbit on the clip's average root position.
  Vec3 sum;
  int J = c.jointCount(), n = 0;
  for (int f = s.rangeStart; f <= s.rangeEnd; ++f, ++n) {
    const float* p = &s.previewPositions[(size_t(f) * J) * 3];
    sum = sum + Vec3{p[0], p[1], p[2]};
  }
  if (n > 0) s.camera.target = Vec3{sum.x / n, 85, sum.z / n};
}

void advancePlayback(AppState& s, double dt) {
  keysAdvance(s, dt);
  if (!s.playing || s.previewClip < 0) return;
  const Clip& c = s.clips[s.previewClip];
  s.playTime += dt;
  int frames = s.rangeEnd - s.rangeStart + 1;
  int f = int(s.playTime / c.frameTime);
  if (f >= frames) {
    if (s.loop) {
      s.playTime = std::fmod(s.playTime, frames * c.frameTime);
      f = int(s.playTime / c.frameTime);
    } else {
      f = frames - 1;
      s.playing = false;
    }
  }
  s.frame = s.rangeStart + std::clamp(f, 0, frames - 1);
}

void setFrame(AppState& s, int frame) {
  if (s.previewClip < 0) return;
  s.frame = std::clamp(frame, s.rangeStart, s.rangeEnd);
  s.playTime = (s.frame - s.rangeStart) * s.clips[s.previewClip].frameTime;
}

void followRoot(AppState& s) {
  if (s.followRoot && s.tab == SideTab::keys && keysOpen(s)) {  // the Keys tab's motion
    const KeysTabState& t = *s.keysTab;
    if (t.bodyRoot < 0) return;
    const float* p = &t.positions[(size_t(t.frame) * t.motion.jointCount() + t.bodyRoot) * 3];
    s.camera.target.x = p[0], s.camera.target.z = p[2];
    return;
  }
  if (s.followRoot && s.tab == SideTab::glove && !s.glove.livePositions.empty()) {  // the live puppet
    if (s.glove.dragging) return;  // the drag moves the puppet under the pointer, in the view it started in
    double x = 0, z = 0;
    for (const Vec3& p : s.glove.livePositions) x += p.x, z += p.z;
    s.camera.target.x = float(x / double(s.glove.livePositions.size()));
    s.camera.target.z = float(z / double(s.glove.livePositions.size()));
    return;
  }
  if (!s.followRoot || s.previewClip < 0 || !s.roles || (*s.roles)[SketchJoint::root] < 0) return;
  if (s.tab == SideTab::script && s.scriptTab && !s.scriptTab->animation.empty()) return;  // it follows its own
  int J = s.clips[s.previewClip].jointCount(), root = (*s.roles)[SketchJoint::root];
  const float* p = &s.previewPositions[(size_t(s.frame) * J + root) * 3];
  s.camera.target.x = p[0], s.camera.target.z = p[2];
}

void viewFromSketchCamera(AppState& s) {
  if (!s.sketchCamera) return;
  s.camera.fixedRotation = s.sketchCamera->rotation;
  s.camera.orthographic = true;
}

// ---------------------------------------------------------------- retrieval
namespace {
bool readyToRetrieve(AppState& s) {
  if (!s.retrieve) {
    postMessage(s, Message::info, "Retrieval is not available in this build yet");
    return false;
  }
  const std::string missing = missingForSearch(s.doc);
  if (!missing.empty()) {
    postMessage(s, Message::warning, missing, stepTopic(WorkflowStep::findMotion));
    return false;
  }
  clearMessages(s, stepTopic(WorkflowStep::findMotion));
  return true;
}

void installResults(AppState& s, Expected<std::vector<ResultRow>> r);
}  // namespace

void runRetrieval(AppState& s) {
  JobProgress progress;
  if (readyToRetrieve(s)) installResults(s, s.retrieve(s.doc, progress));
}

bool retrievalRunning(const AppState& s) { return s.retrievalJob && !s.retrievalJob->cancelled; }

void startRetrieval(AppState& s) {
  if (s.retrievalJob) return;  // one at a time (a cancelled one still finishing included)
  if (!readyToRetrieve(s)) return;
  auto job = std::make_unique<RetrievalJob>();
  job->startedAt = s.now;
  RetrievalJob* j = job.get();
  RetrieveFunction retrieve = s.retrieve;
  job->worker = std::thread([j, retrieve, doc = s.doc] {
    j->answer = retrieve(doc, j->progress);
    j->done.store(true, std::memory_order_release);
  });
  s.retrievalJob = std::move(job);
}

void searchAsYouDraw(AppState& s) {
  if (!s.resultsAsYouDraw || !s.retrieve || s.editCount == s.searchedAtEdit) return;
  if (s.penDown || s.draggingJoint || s.retrievalJob || motionApplied(s) || s.tab != SideTab::sketch) return;
  if (!missingForSearch(s.doc).empty()) return;  // (and no "still needs" word: Find motion says it when pressed)
  if (s.clips.empty()) return;  // nothing to find: the 3D view says so, Find motion says it when pressed
  s.searchedAtEdit = s.editCount;
  startRetrieval(s);
}

void cancelRetrieval(AppState& s) {
  if (!s.retrievalJob || s.retrievalJob->cancelled) return;
  s.retrievalJob->cancelled = true;
  postMessage(s, Message::info, "Search cancelled", stepTopic(WorkflowStep::findMotion));
}

void pollRetrieval(AppState& s) {
  if (!s.retrievalJob || !s.retrievalJob->done.load(std::memory_order_acquire)) return;
  std::unique_ptr<RetrievalJob> job = std::move(s.retrievalJob);
  if (job->worker.joinable()) job->worker.join();
  if (!job->cancelled) installResults(s, std::move(*job->answer));
}

void finishRetrievalBeforeClipsChange(AppState& s) {
  if (!s.retrievalJob) return;
  if (s.retrievalJob->worker.joinable()) s.retrievalJob->worker.join();
  pollRetrieval(s);
}

namespace {
void installResults(AppState& s, Expected<std::vector<ResultRow>> r) {
  if (!r) {
    postMessage(s, Message::error, "Finding motion failed: " + r.error().str(), stepTopic(WorkflowStep::findMotion));
    return;
  }
  s.results = std::move(*r);
  s.chosenResult = -1;
  s.resultThumbnails.clear();
  for (const auto& res : s.results)
    s.resultThumbnails.push_back(res.clipIndex >= 0 && res.clipIndex < int(s.clips.size())
                                     ? makeResultThumbnail(res.mirrored ? mirrorClip(s.clips[res.clipIndex])
                                                                        : s.clips[res.clipIndex],
                                                           s.roles ? &*s.roles : nullptr,
                                                           res.startFrame, res.endFrame, res.camera)
                                     : ResultThumbnail{});
  if (!s.results.empty()) chooseResult(s, 0);
  postMessage(s, Message::info,
              s.results.empty() ? "No motion in the library matches: try other postures or lines"
                                : std::to_string(s.results.size()) + " motions found: pick one" +
                                      (s.step == WorkflowStep::findMotion ? "" : " in step 5") + ", then Apply",
              stepTopic(WorkflowStep::findMotion));
}
}  // namespace

void chooseResult(AppState& s, int index) {
  if (index < 0 || index >= int(s.results.size())) return;
  s.chosenResult = index;
  const auto& r = s.results[index];
  showClip(s, r.clipIndex, r.startFrame, r.endFrame, r.mirrored);
  s.sketchCamera = r.camera;
}

}  // namespace ms::ui
