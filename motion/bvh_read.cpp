// BVH reader: a line-aware tokenizer for the HIERARCHY, then a tight loop over
// frame lines with std::from_chars.
#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cmath>
#include <unordered_set>

#include "motion/bvh.h"
#include "motion/file_io.h"

namespace ms {
namespace {

struct Token {
  std::string_view text;
  int line;
};

class Tokenizer {
 public:
  Tokenizer(std::string_view s) : s_(s) {}
  // Next whitespace-separated token; empty text at end of input.
  Token next() {
    skipSpace();
    size_t b = i_;
    while (i_ < s_.size() && !isSpace(s_[i_])) ++i_;
    return {s_.substr(b, i_ - b), line_};
  }
  // Rest of the current line (trimmed), consuming it.
  std::string_view restOfLine() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_;
    size_t b = i_;
    while (i_ < s_.size() && s_[i_] != '\n' && s_[i_] != '\r') ++i_;
    std::string_view r = s_.substr(b, i_ - b);
    while (!r.empty() && (r.back() == ' ' || r.back() == '\t')) r.remove_suffix(1);
    return r;
  }
  int line() const { return line_; }
  size_t pos() const { return i_; }

 private:
  static bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skipSpace() {
    while (i_ < s_.size() && isSpace(s_[i_])) {
      if (s_[i_] == '\n') ++line_;
      ++i_;
    }
  }
  std::string_view s_;
  size_t i_ = 0;
  int line_ = 1;
};

bool parseDouble(std::string_view t, double& v) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty()) return false;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}

bool parseChannel(std::string_view t, Channel& c) {
  static const char* names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  for (int i = 0; i < 6; ++i) {
    std::string_view n = names[i];
    if (t.size() == n.size() &&
        std::equal(t.begin(), t.end(), n.begin(), [](char a, char b) { return std::tolower(a) == std::tolower(b); })) {
      c = static_cast<Channel>(i);
      return true;
    }
  }
  return false;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return std::tolower(x) == std::tolower(y); });
}

class Parser {
 public:
  Parser(std::string_view text, const std::string& file, bool headerOnly = false)
      : text_(text), tok_(text), file_(file), headerOnly_(headerOnly) {}

  Expected<BvhData> run() {
    BvhData out;
    out.skeleton = std::make_shared<Skeleton>();
    Token t = tok_.next();
    if (!iequals(t.text, "HIERARCHY")) return err(t.line, "expected HIERARCHY at the start of the file");
    t = tok_.next();
    if (!iequals(t.text, "ROOT")) return err(t.line, "expected ROOT after HIERARCHY, found '" + show(t) + "'");
    while (iequals(t.text, "ROOT")) {
      if (auto e = parseJoint(*out.skeleton, -1, t.line)) return *e;
      t = tok_.next();
    }
    if (!iequals(t.text, "MOTION"))
      return err(t.line, "expected JOINT, End Site, ROOT or MOTION, found '" + show(t) + "'");
    return parseMotion(std::move(out));
  }

 private:
  static std::string show(const Token& t) { return t.text.empty() ? "end of file" : std::string(t.text.substr(0, 40)); }
  Error err(int line, std::string msg) { return Error{file_, line, "", std::move(msg)}; }

  std::optional<Error> expect(std::string_view word) {
    Token t = tok_.next();
    if (t.text != word) return err(t.line, "expected '" + std::string(word) + "', found '" + show(t) + "'");
    return std::nullopt;
  }

  std::optional<Error> parseVec3(Vec3& v) {
    for (int a = 0; a < 3; ++a) {
      Token t = tok_.next();
      double d;
      if (!parseDouble(t.text, d)) return err(t.line, "expected a number for OFFSET, found '" + show(t) + "'");
      if (!std::isfinite(d)) return err(t.line, "OFFSET value is not finite");
      v[a] = d;
    }
    return std::nullopt;
  }

  // Reads the joint name ending the ROOT / JOINT line, and the brace after it.
  Expected<std::string> parseJointName(const Skeleton& s, int line) {
    std::string_view name = tok_.restOfLine();
    bool braceOnLine = false;
    if (!name.empty() && name.back() == '{') {
      braceOnLine = true;
      name.remove_suffix(1);
      while (!name.empty() && (name.back() == ' ' || name.back() == '\t')) name.remove_suffix(1);
    }
    if (name.empty()) return err(line, "expected a joint name after ROOT/JOINT");
    // A brace in a name would not survive a write and read back ("Hip{ {"
    // is read as "Hip" and a brace on its line).
    if (name.find_first_of("{}") != std::string_view::npos)
      return err(line, "joint name '" + std::string(name) + "' contains a brace");
    if (int(s.joints.size()) >= kMaxBvhJoints)
      return err(line, "more than " + std::to_string(kMaxBvhJoints) + " joints");
    std::string n(name);
    if (!names_.insert(n).second) return err(line, "duplicate joint name '" + n + "'");
    if (!braceOnLine)
      if (auto e = expect("{")) return *e;
    return n;
  }

  // Reads "N channel..." after CHANNELS into j.channels.
  std::optional<Error> parseChannels(Joint& j) {
    Token c = tok_.next();
    double cnt;
    if (!parseDouble(c.text, cnt) || cnt != std::floor(cnt) || cnt < 0 || cnt > 6)
      return err(c.line, "expected a channel count from 0 to 6 in joint '" + j.name + "', found '" + show(c) + "'");
    bool seen[6] = {};
    for (int k = 0; k < int(cnt); ++k) {
      Token ct = tok_.next();
      Channel ch;
      if (!parseChannel(ct.text, ch))
        return err(ct.line, "unknown channel '" + show(ct) + "' in joint '" + j.name +
                                "' (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or Zrotation)");
      if (seen[int(ch)]) return err(ct.line, "channel '" + show(ct) + "' repeated in joint '" + j.name + "'");
      seen[int(ch)] = true;
      j.channels.push_back(ch);
    }
    return std::nullopt;
  }

  // Reads a joint's head (name, brace, OFFSET, CHANNELS if any) after ROOT /
  // JOINT and appends the joint to s; its children and brace come after.
  std::optional<Error> openJoint(Skeleton& s, int parent, int line) {
    auto name = parseJointName(s, line);
    if (!name) return name.error();
    Joint j;
    j.name = *name;
    j.parent = parent;
    Token t = tok_.next();
    if (t.text != "OFFSET") return err(t.line, "expected OFFSET in joint '" + j.name + "', found '" + show(t) + "'");
    if (auto e = parseVec3(j.offset)) return e;
    t = tok_.next();
    if (t.text == "CHANNELS") {
      if (auto e = parseChannels(j)) return e;
      pending_ = std::nullopt;
    } else {
      pending_ = t;  // joint without CHANNELS
    }
    s.joints.push_back(std::move(j));
    return std::nullopt;
  }

  // Reads "Site { OFFSET x y z }" after End into j's end site.
  std::optional<Error> parseEndSite(Joint& j) {
    Token site = tok_.next();
    if (site.text != "Site") return err(site.line, "expected 'Site' after 'End', found '" + show(site) + "'");
    if (auto e = expect("{")) return e;
    if (auto e = expect("OFFSET")) return e;
    if (auto e = parseVec3(j.endSite)) return e;
    j.hasEndSite = true;
    return expect("}");
  }

  // Parses "name { OFFSET .. CHANNELS .. children }" after ROOT/JOINT.
  // Iterative over an explicit stack so deep hierarchies cannot overflow.
  std::optional<Error> parseJoint(Skeleton& s, int parent, int keywordLine) {
    std::vector<int> open;  // the joints whose closing brace is still to come
    if (auto e = openJoint(s, parent, keywordLine)) return e;
    open.push_back(int(s.joints.size()) - 1);
    while (!open.empty()) {
      Token t = pending_ ? *pending_ : tok_.next();
      pending_ = std::nullopt;
      if (t.text == "}") {
        open.pop_back();
      } else if (t.text == "JOINT") {
        if (auto e = openJoint(s, open.back(), t.line)) return e;
        open.push_back(int(s.joints.size()) - 1);
      } else if (t.text == "End" || t.text == "End Site") {
        if (auto e = parseEndSite(s.joints[open.back()])) return e;
      } else {
        return err(t.line, "expected JOINT, End Site or '}' in joint '" + s.joints[open.back()].name + "', found '" +
                               show(t) + "'");
      }
    }
    return std::nullopt;
  }

  // Reads "Key: value" where the colon may be glued or spaced.
  Expected<double> keyValue(std::string_view key, const char* what) {
    // Key may be one or two words ("Frames:" / "Frame Time:").
    Token t = tok_.next();
    int line = t.line;
    std::string acc(t.text);
    while (acc.find(':') == std::string::npos && !t.text.empty() && acc.size() < key.size() + 2) {
      t = tok_.next();
      acc += " " + std::string(t.text);
    }
    size_t colon = acc.find(':');
    std::string k = acc.substr(0, colon == std::string::npos ? acc.size() : colon);
    while (!k.empty() && k.back() == ' ') k.pop_back();
    if (colon == std::string::npos || !iequals(k, key))
      return err(line, "expected '" + std::string(key) + ":' (" + what + "), found '" + acc.substr(0, 40) + "'");
    std::string rest = acc.substr(colon + 1);
    while (!rest.empty() && rest.front() == ' ') rest.erase(0, 1);
    if (rest.empty()) rest = std::string(tok_.next().text);
    double v;
    if (!parseDouble(rest, v))
      return err(line, std::string("expected a number for ") + what + ", found '" + rest.substr(0, 40) + "'");
    return v;
  }

  Expected<BvhData> parseMotion(BvhData out) {
    auto frames = keyValue("Frames", "the frame count");
    if (!frames) return frames.error();
    int framesLine = tok_.line();
    double fc = *frames;
    if (!std::isfinite(fc) || fc != std::floor(fc)) return err(framesLine, "frame count must be a whole number");
    if (fc < 0) return err(framesLine, "frame count is negative");
    if (fc > double(kMaxBvhFrames))
      return err(framesLine, "frame count " + (fc < 1e15 ? std::to_string((long long)fc) : std::string("over 1e15")) +
                                 " is absurd: more than the limit of " + std::to_string(kMaxBvhFrames) +
                                 " frames per clip (docs/limits.md)");
    auto ft = keyValue("Frame Time", "seconds per frame");
    if (!ft) return ft.error();
    int ftLine = tok_.line();
    if (!std::isfinite(*ft) || *ft <= 0 || *ft > 3600)
      return err(ftLine, "Frame Time must be a positive number of seconds");
    out.frameTime = *ft;
    out.frameCount = int(fc);
    const int C = out.skeleton->channelCount();
    if (double(C) * fc > double(kMaxBvhValues))
      return err(framesLine, std::to_string(out.frameCount) + " frames of " + std::to_string(C) +
                                 " channels exceed the limit of " + std::to_string(kMaxBvhValues) +
                                 " values per clip (docs/limits.md)");
    if (headerOnly_) return out;

    // Frame lines start after the Frame Time line.
    size_t i = tok_.pos();
    while (i < text_.size() && text_[i] != '\n') ++i;
    int line = ftLine;
    // Reserve no more than the text can hold (two bytes per value at least).
    size_t maxValues = (text_.size() - std::min(i, text_.size())) / 2 + 1;
    out.channels.reserve(std::min(size_t(out.frameCount) * size_t(C), maxValues));
    int frame = 0;
    const char* p = text_.data() + i;
    const char* end = text_.data() + text_.size();
    while (p < end) {
      // p at '\n' (or start); go to next line.
      if (*p == '\n') {
        ++p;
        ++line;
      }
      const char* ls = p;
      while (p < end && *p != '\n') ++p;
      const char* le = p;
      // Trim and skip blank lines.
      const char* q = ls;
      auto isWs = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; };
      while (q < le && isWs(*q)) ++q;
      if (q == le) continue;
      if (frame >= out.frameCount)
        return err(line, "more frame lines than 'Frames: " + std::to_string(out.frameCount) + "'");
      int n = 0;
      while (q < le) {
        const char* vs = q;
        while (q < le && !isWs(*q)) ++q;
        std::string_view tokv(vs, size_t(q - vs));
        double v;
        if (!parseDouble(tokv, v))
          return err(line, "frame " + std::to_string(frame) + ", value " + std::to_string(n + 1) +
                               ": expected a number, found '" + std::string(tokv.substr(0, 40)) + "'");
        if (!std::isfinite(v))
          return err(line, "frame " + std::to_string(frame) + ", value " + std::to_string(n + 1) + " is not finite");
        if (n < C) out.channels.push_back(v);
        ++n;
        while (q < le && isWs(*q)) ++q;
      }
      if (n != C)
        return err(line, "frame " + std::to_string(frame) + " has " + std::to_string(n) + " values, expected " +
                             std::to_string(C) + " (one per channel)");
      ++frame;
    }
    if (frame < out.frameCount)
      return err(line, "file is truncated: expected " + std::to_string(out.frameCount) + " frames, found " +
                           std::to_string(frame));
    return out;
  }

  std::string_view text_;
  Tokenizer tok_;
  std::string file_;
  std::optional<Token> pending_;
  std::unordered_set<std::string> names_;
  bool headerOnly_ = false;
};

}  // namespace

Expected<BvhData> parseBvh(std::string_view text, const std::string& fileName) { return Parser(text, fileName).run(); }

Expected<std::string> readBvhText(const std::string& path) {
  // The header first (its frame count and channels say how much the frames
  // will take), from the file's first MiB; a header longer than that is
  // checked after the whole read, which the file size bounds.
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f) {
    std::string head(1 << 20, '\0');
    head.resize(std::fread(head.data(), 1, head.size(), f));
    std::fclose(f);
    size_t motion = head.find("Frame Time");
    if (motion != std::string::npos) {
      size_t eol = head.find('\n', motion);
      if (eol != std::string::npos) {
        auto h = Parser(std::string_view(head).substr(0, eol), path, true).run();
        if (!h && h.error().message.find("limit") != std::string::npos) return h.error();
      }
    }
  }
  return readWholeFile(path, kMaxBvhFileBytes);
}

Expected<BvhData> readBvhFile(const std::string& path) {
  auto text = readBvhText(path);
  if (!text) return text.error();
  return parseBvh(*text, path);
}

Expected<Clip> loadBvhClip(const std::string& path) {
  auto d = readBvhFile(path);
  if (!d) return d.error();
  Clip c = clipFromChannels(d->skeleton, d->frameTime, d->frameCount, d->channels);
  c.name = fileStem(path);
  return c;
}

}  // namespace ms
