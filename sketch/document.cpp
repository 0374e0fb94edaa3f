// Sketch document I/O with nlohmann::ordered_json, so that unknown keys and
// their order survive a load/save round trip.
#include "sketch/document.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "motion/file_io.h"
#include "motion/text_limits.h"

namespace ms {
namespace {

using Json = nlohmann::ordered_json;

struct ParseError {
  std::string field, message;
};

bool finiteNumber(const Json& v) { return v.is_number() && std::isfinite(v.get<double>()); }

std::string extrasOf(const Json& obj, std::initializer_list<const char*> known) {
  Json extra = Json::object();
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    bool isKnown = false;
    for (const char* k : known)
      if (it.key() == k) isKnown = true;
    if (!isKnown) extra[it.key()] = it.value();
  }
  return extra.empty() ? std::string() : extra.dump();
}

void mergeExtras(Json& obj, const std::string& extras) {
  if (extras.empty()) return;
  Json e = Json::parse(extras, nullptr, false);
  if (!e.is_object()) return;
  for (auto it = e.begin(); it != e.end(); ++it)
    if (!obj.contains(it.key())) obj[it.key()] = it.value();
}

void readPoints(const Json& arr, const std::string& field, std::vector<InkPoint>& out, size_t& total) {
  if (!arr.is_array()) throw ParseError{field, "expected an array of points"};
  if (arr.size() > size_t(kMaxStrokePoints))
    throw ParseError{field, std::to_string(arr.size()) + " points, more than the limit of " +
                                std::to_string(kMaxStrokePoints) + " per stroke (docs/limits.md)"};
  total += arr.size();
  if (total > size_t(kMaxSketchPoints))
    throw ParseError{field, "more than the limit of " + std::to_string(kMaxSketchPoints) +
                                " points in one sketch (docs/limits.md)"};
  out.reserve(arr.size());
  for (size_t i = 0; i < arr.size(); ++i) {
    const Json& p = arr[i];
    std::string f = field + "[" + std::to_string(i) + "]";
    if (!p.is_array() || p.size() < 2 || p.size() > 6)
      throw ParseError{f, "expected [x, y, t, pressure] (2 to 6 numbers)"};
    for (size_t k = 0; k < p.size(); ++k)
      if (!finiteNumber(p[k])) throw ParseError{f, "expected finite numbers"};
    InkPoint q;
    q.x = p[0].get<double>();
    q.y = p[1].get<double>();
    if (p.size() > 2) q.t = p[2].get<double>();
    if (p.size() > 3) q.pressure = p[3].get<double>();
    if (p.size() > 4) q.tiltX = p[4].get<double>();
    if (p.size() > 5) q.tiltY = p[5].get<double>();
    if (q.pressure < 0 || q.pressure > 1) throw ParseError{f, "pressure must be within 0..1"};
    out.push_back(q);
  }
}

Json writePoints(const std::vector<InkPoint>& pts) {
  Json a = Json::array();
  for (const auto& p : pts) {
    Json q = {p.x, p.y, p.t, p.pressure};
    if (p.tiltX != 0 || p.tiltY != 0) {
      q.push_back(p.tiltX);
      q.push_back(p.tiltY);
    }
    a.push_back(std::move(q));
  }
  return a;
}

Figure readFigure(const Json& j, const std::string& name, size_t& total) {
  Figure fig;
  if (!j.is_object()) throw ParseError{name, "expected an object"};
  fig.extras = extrasOf(j, {"joints", "strokes"});
  if (j.contains("joints")) {
    const Json& js = j["joints"];
    if (!js.is_object()) throw ParseError{name + ".joints", "expected an object of joint positions"};
    Json unknown = Json::object();
    for (auto it = js.begin(); it != js.end(); ++it) {
      auto sj = sketchJointFromName(it.key());
      std::string f = name + ".joints." + it.key();
      if (!sj) {
        unknown[it.key()] = it.value();
        continue;
      }
      const Json& v = it.value();
      if (v.is_null()) continue;
      if (!v.is_array() || v.size() != 2 || !finiteNumber(v[0]) || !finiteNumber(v[1]))
        throw ParseError{f, "expected [x, y] in canvas pixels"};
      fig.set(*sj, {v[0].get<double>(), v[1].get<double>()});
    }
    if (!unknown.empty()) fig.jointExtras = unknown.dump();
  }
  if (j.contains("strokes")) {
    const Json& ss = j["strokes"];
    if (!ss.is_array()) throw ParseError{name + ".strokes", "expected an array"};
    if (ss.size() > size_t(kMaxFigureStrokes))
      throw ParseError{name + ".strokes", std::to_string(ss.size()) + " strokes, more than the limit of " +
                                              std::to_string(kMaxFigureStrokes) + " (docs/limits.md)"};
    for (size_t i = 0; i < ss.size(); ++i) {
      std::string f = name + ".strokes[" + std::to_string(i) + "]";
      if (!ss[i].is_object() || !ss[i].contains("points")) throw ParseError{f, "expected {\"points\": [...]}"};
      Stroke s;
      readPoints(ss[i]["points"], f + ".points", s.points, total);
      s.extras = extrasOf(ss[i], {"points"});
      fig.strokes.push_back(std::move(s));
    }
  }
  return fig;
}

Json writeFigure(const Figure& fig, bool withStrokes) {
  Json j = Json::object();
  Json js = Json::object();
  for (int i = 0; i < kSketchJointCount; ++i)
    if (fig.joints[i]) js[sketchJointName(i)] = {fig.joints[i]->x, fig.joints[i]->y};
  mergeExtras(js, fig.jointExtras);
  j["joints"] = std::move(js);
  if (withStrokes || !fig.strokes.empty()) {
    Json ss = Json::array();
    for (const auto& s : fig.strokes) {
      Json o = {{"points", writePoints(s.points)}};
      mergeExtras(o, s.extras);
      ss.push_back(std::move(o));
    }
    j["strokes"] = std::move(ss);
  }
  mergeExtras(j, fig.extras);
  return j;
}

SketchDocument readDocument(const Json& j) {
  if (!j.is_object()) throw ParseError{"", "expected a JSON object"};
  if (!j.contains("format") || j["format"] != "motionsketch.sketch")
    throw ParseError{"format", "expected \"motionsketch.sketch\" (is this a motionsketch sketch?)"};
  if (!j.contains("version") || !j["version"].is_number_integer()) throw ParseError{"version", "expected an integer"};
  int version = j["version"].get<int>();
  if (version < 1 || version > SketchDocument::kVersion)
    throw ParseError{"version", "version " + std::to_string(version) + " is not one this program reads (1 to " +
                                    std::to_string(SketchDocument::kVersion) + ")"};
  SketchDocument d;
  size_t total = 0;  // points read so far
  d.extras = extrasOf(
      j, {"format", "version", "canvas", "tpose", "initial", "closing", "trajectories", "settings", "duration"});
  if (j.contains("canvas")) {
    const Json& c = j["canvas"];
    if (!c.is_object()) throw ParseError{"canvas", "expected an object"};
    for (const char* k : {"width", "height"}) {
      if (!c.contains(k)) continue;
      if (!finiteNumber(c[k]) || c[k].get<double>() <= 0)
        throw ParseError{std::string("canvas.") + k, "expected a positive number of pixels"};
    }
    if (c.contains("width")) d.canvasWidth = c["width"].get<double>();
    if (c.contains("height")) d.canvasHeight = c["height"].get<double>();
    d.canvasExtras = extrasOf(c, {"width", "height"});
  }
  if (j.contains("tpose")) d.tpose = readFigure(j["tpose"], "tpose", total);
  if (j.contains("initial")) d.initial = readFigure(j["initial"], "initial", total);
  if (j.contains("closing")) d.closing = readFigure(j["closing"], "closing", total);
  if (j.contains("trajectories")) {
    const Json& ts = j["trajectories"];
    if (!ts.is_array()) throw ParseError{"trajectories", "expected an array"};
    if (ts.size() > size_t(kMaxTrajectories))
      throw ParseError{"trajectories", std::to_string(ts.size()) + " lines, more than the limit of " +
                                           std::to_string(kMaxTrajectories) + " (docs/limits.md)"};
    for (size_t i = 0; i < ts.size(); ++i) {
      std::string f = "trajectories[" + std::to_string(i) + "]";
      const Json& t = ts[i];
      if (!t.is_object()) throw ParseError{f, "expected an object"};
      if (!t.contains("joint") || !t["joint"].is_string()) throw ParseError{f + ".joint", "missing"};
      auto sj = sketchJointFromName(t["joint"].get<std::string>());
      if (!sj) throw ParseError{f + ".joint", "unknown joint '" + t["joint"].get<std::string>() + "'"};
      Trajectory tr;
      tr.joint = *sj;
      if (!t.contains("points")) throw ParseError{f + ".points", "missing"};
      readPoints(t["points"], f + ".points", tr.points, total);
      if (t.contains("timing")) {
        const Json& timing = t["timing"];
        if (!timing.is_string() || (timing.get<std::string>() != "pen" && timing.get<std::string>() != "shape"))
          throw ParseError{f + ".timing", "expected \"pen\" or \"shape\""};
        tr.penTiming = timing.get<std::string>() == "pen";
      }
      tr.extras = extrasOf(t, {"joint", "points", "timing"});
      d.trajectories.push_back(std::move(tr));
    }
  }
  if (j.contains("duration") && !j["duration"].is_null()) {
    const Json& v = j["duration"];
    if (!finiteNumber(v) || v.get<double>() <= 0 || v.get<double>() > kMaxSketchDurationSeconds)
      throw ParseError{"duration", "expected a number of seconds above 0 and at most " +
                                       std::to_string(int(kMaxSketchDurationSeconds)) + " (or null: any)"};
    d.durationSeconds = v.get<double>();
  }
  if (j.contains("settings")) {
    const Json& s = j["settings"];
    if (!s.is_object()) throw ParseError{"settings", "expected an object"};
    if (s.contains("posture_weights")) {
      const Json& w = s["posture_weights"];
      if (!w.is_array() || w.size() != 3) throw ParseError{"settings.posture_weights", "expected 3 numbers"};
      for (int k = 0; k < 3; ++k) {
        if (!finiteNumber(w[k]) || w[k].get<double>() < 0)
          throw ParseError{"settings.posture_weights[" + std::to_string(k) + "]", "expected a number >= 0"};
        d.settings.postureWeights[k] = w[k].get<double>();
      }
    }
    if (s.contains("trajectory_threshold")) {
      if (!finiteNumber(s["trajectory_threshold"]))
        throw ParseError{"settings.trajectory_threshold", "expected a number"};
      d.settings.trajectoryThreshold = s["trajectory_threshold"].get<double>();
    }
    d.settings.extras = extrasOf(s, {"posture_weights", "trajectory_threshold"});
  }
  return d;
}

}  // namespace

// nlohmann's message without its "[json.exception.parse_error.101] " prefix, which names the library's
// exception, not the file's problem.
static std::string jsonMessage(const Json::exception& e) {
  const std::string w = e.what();
  const size_t close = w.find("] ");
  return w.rfind("[json.exception.", 0) == 0 && close != std::string::npos ? w.substr(close + 2) : w;
}

Expected<SketchDocument> parseSketch(const std::string& text, const std::string& fileName) {
  if (text.size() > size_t(kMaxSketchFileBytes))
    return Error{fileName, 0, "", "sketch file of " + std::to_string(text.size()) + " bytes, more than the limit of " +
                                      std::to_string(kMaxSketchFileBytes) + " (docs/limits.md)"};
  // nlohmann's DOM copies and dumps recursively: refuse deep nesting first.
  if (auto e = checkJsonDepth(text, fileName)) return *e;
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    // Byte offset to a line number.
    size_t upto = std::min(size_t(e.byte), text.size());
    int line = 1 + int(std::count(text.begin(), text.begin() + long(upto), '\n'));
    return Error{fileName, line, "", "not valid JSON: " + jsonMessage(e)};
  } catch (const Json::exception& e) {  // a number too large for a double (out_of_range 406): no byte offset
    return Error{fileName, 0, "", "not valid JSON: " + jsonMessage(e)};
  }
  try {
    return readDocument(j);
  } catch (const ParseError& e) {
    return Error{fileName, 0, e.field, e.message};
  } catch (const Json::exception& e) {
    return Error{fileName, 0, "", jsonMessage(e)};
  }
}

Expected<SketchDocument> loadSketch(const std::string& path) {
  auto text = readWholeFile(path, kMaxSketchFileBytes);
  if (!text) return text.error();
  return parseSketch(*text, path);
}

std::string serializeSketch(const SketchDocument& d) {
  Json j = Json::object();
  j["format"] = "motionsketch.sketch";
  j["version"] = SketchDocument::kVersion;
  Json c = {{"width", d.canvasWidth}, {"height", d.canvasHeight}};
  mergeExtras(c, d.canvasExtras);
  j["canvas"] = std::move(c);
  j["tpose"] = writeFigure(d.tpose, false);
  j["initial"] = writeFigure(d.initial, true);
  j["closing"] = writeFigure(d.closing, true);
  Json ts = Json::array();
  for (const auto& t : d.trajectories) {
    Json o = {{"joint", sketchJointName(t.joint)}, {"points", writePoints(t.points)}};
    if (t.penTiming) o["timing"] = "pen";
    mergeExtras(o, t.extras);
    ts.push_back(std::move(o));
  }
  j["trajectories"] = std::move(ts);
  Json s = {{"posture_weights", d.settings.postureWeights}, {"trajectory_threshold", d.settings.trajectoryThreshold}};
  mergeExtras(s, d.settings.extras);
  j["settings"] = std::move(s);
  if (d.durationSeconds) j["duration"] = *d.durationSeconds;
  mergeExtras(j, d.extras);
  return j.dump(1) + "\n";
}

std::optional<Error> saveSketch(const SketchDocument& doc, const std::string& path) {
  return writeFileAtomic(path, serializeSketch(doc));
}

bool farOutsideCanvas(const SketchDocument& d, double x, double y) {
  const double W = d.canvasWidth, H = d.canvasHeight;
  return !std::isfinite(x) || !std::isfinite(y) || x < -kFarCanvases * W || x > (1 + kFarCanvases) * W ||
         y < -kFarCanvases * H || y > (1 + kFarCanvases) * H;
}

std::vector<Error> validateSketch(const SketchDocument& d, const std::string& file) {
  std::vector<Error> out;
  const std::pair<const char*, const Figure*> figs[] = {
      {"tpose", &d.tpose}, {"initial", &d.initial}, {"closing", &d.closing}};
  for (auto [name, fig] : figs)
    for (int i = 0; i < kRequiredSketchJoints; ++i)
      if (!fig->joints[i]) out.push_back({file, 0, std::string(name) + ".joints." + sketchJointName(i), "missing"});
  for (size_t i = 0; i < d.trajectories.size(); ++i)
    if (d.trajectories[i].points.size() < 2)
      out.push_back(
          {file, 0, "trajectories[" + std::to_string(i) + "].points", "a trajectory needs at least 2 points"});
  return out;
}

}  // namespace ms
