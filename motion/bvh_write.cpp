#include <algorithm>
#include <charconv>
#include <vector>

#include "motion/bvh.h"
#include "motion/file_io.h"

namespace ms {
namespace {

void appendNumber(std::string& out, double v) {
  char buf[64];
  // Fixed with 6 decimals: round trip well inside 1e-4, short and diff-friendly.
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  if (r.ec != std::errc()) {  // too long in fixed form (|v| >= ~1e57): the shortest exact form, with exponent
    r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
    return;
  }
  // Trim trailing zeros ("12.500000" -> "12.5", "3.000000" -> "3").
  char* e = r.ptr;
  char* dot = std::find(buf, e, '.');
  if (dot != e) {
    while (e > dot + 1 && e[-1] == '0') --e;
    if (e == dot + 1) e = dot;
  }
  std::string_view s(buf, size_t(e - buf));
  if (s == "-0") s = "0";
  out += s;
}

// Shortest form that reads back to the same double: OFFSETs are kept exactly.
void appendExact(std::string& out, double v) {
  if (v == 0) v = 0;  // no "-0"
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void appendVec(std::string& out, Vec3 v) {
  appendExact(out, v.x);
  out += ' ';
  appendExact(out, v.y);
  out += ' ';
  appendExact(out, v.z);
}

}  // namespace

std::string writeBvh(const Skeleton& s, double frameTime, int frameCount, const std::vector<double>& channels) {
  std::string out = "HIERARCHY\n";
  const int J = s.jointCount();
  std::vector<std::vector<int>> children(J);
  for (int j = 0; j < J; ++j)
    if (s.joints[j].parent >= 0) children[s.joints[j].parent].push_back(j);
  // Depth-first with an explicit stack; -1 - j marks "close joint j".
  std::vector<int> stack;
  for (int j = J - 1; j >= 0; --j)
    if (s.joints[j].parent < 0) stack.push_back(j);
  std::vector<int> depth(J, 0);
  while (!stack.empty()) {
    int item = stack.back();
    stack.pop_back();
    if (item < 0) {
      int j = -1 - item;
      std::string ind(depth[j], '\t');
      if (s.joints[j].hasEndSite) {
        out += ind + "\tEnd Site\n" + ind + "\t{\n" + ind + "\t\tOFFSET ";
        appendVec(out, s.joints[j].endSite);
        out += "\n" + ind + "\t}\n";
      }
      out += ind + "}\n";
      continue;
    }
    const Joint& jt = s.joints[item];
    if (jt.parent >= 0) depth[item] = depth[jt.parent] + 1;
    std::string ind(depth[item], '\t');
    out += ind + (jt.parent < 0 ? "ROOT " : "JOINT ") + jt.name + "\n" + ind + "{\n" + ind + "\tOFFSET ";
    appendVec(out, jt.offset);
    out += "\n" + ind + "\tCHANNELS " + std::to_string(jt.channels.size());
    for (Channel c : jt.channels) out += std::string(" ") + channelName(c);
    out += "\n";
    stack.push_back(-1 - item);
    for (auto it = children[item].rbegin(); it != children[item].rend(); ++it) stack.push_back(*it);
  }
  out += "MOTION\nFrames: " + std::to_string(frameCount) + "\nFrame Time: ";
  {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, frameTime);  // shortest exact form
    out.append(buf, r.ptr);
  }
  out += "\n";
  const int C = s.channelCount();
  out.reserve(out.size() + size_t(frameCount) * C * 10);
  for (int f = 0; f < frameCount; ++f) {
    for (int c = 0; c < C; ++c) {
      if (c) out += ' ';
      appendNumber(out, channels[size_t(f) * C + c]);
    }
    out += '\n';
  }
  return out;
}

std::string writeBvh(const Clip& clip) {
  return writeBvh(*clip.skeleton, clip.frameTime, clip.frameCount, channelsFromClip(clip));
}

std::optional<Error> saveBvhFile(const Clip& clip, const std::string& path) {
  return writeFileAtomic(path, writeBvh(clip));
}

}  // namespace ms
