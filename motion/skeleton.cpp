#include "motion/skeleton.h"

#include <cstring>

#include "motion/hash.h"

namespace ms {

const char* channelName(Channel c) {
  static const char* names[] = {"Xposition", "Yposition", "Zposition", "Xrotation", "Yrotation", "Zrotation"};
  return names[static_cast<int>(c)];
}

int Skeleton::find(const std::string& name) const {
  for (int i = 0; i < jointCount(); ++i)
    if (joints[i].name == name) return i;
  return -1;
}

int Skeleton::channelCount() const {
  int n = 0;
  for (const auto& j : joints) n += static_cast<int>(j.channels.size());
  return n;
}

std::vector<int> Skeleton::channelOffsets() const {
  std::vector<int> off(joints.size());
  int n = 0;
  for (size_t i = 0; i < joints.size(); ++i) {
    off[i] = n;
    n += static_cast<int>(joints[i].channels.size());
  }
  return off;
}

bool Skeleton::hasPositionChannels(int j) const {
  for (Channel c : joints[j].channels)
    if (!isRotation(c)) return true;
  return false;
}

std::uint64_t Skeleton::hash() const {
  Fnv1a h;
  for (const auto& j : joints) {
    h.add(j.name.data(), j.name.size());
    h.add(&j.parent, sizeof j.parent);
    // Offsets that position channels replace on every axis do not change
    // the motion, so they do not make a different skeleton.
    int posAxes = 0;
    for (Channel c : j.channels) posAxes += !isRotation(c);
    if (posAxes < 3) {
      double o[3] = {j.offset.x, j.offset.y, j.offset.z};
      h.add(o, sizeof o);
    }
    for (Channel c : j.channels) h.add(&c, 1);
    h.add(&j.hasEndSite, 1);
  }
  return h.value();
}

std::vector<Vec3> restPositions(const Skeleton& s) {
  std::vector<Vec3> p(s.joints.size());
  for (size_t i = 0; i < s.joints.size(); ++i) {
    const auto& j = s.joints[i];
    p[i] = j.parent < 0 ? j.offset : p[j.parent] + j.offset;
  }
  return p;
}

}  // namespace ms
