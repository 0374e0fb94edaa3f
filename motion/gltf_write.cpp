#include "motion/gltf_write.h"

// tinygltf from Debian's libtinygltf-dev: the declarations only; the
// implementation comes from its shared library (TinyGLTF::TinyGLTF).
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <sstream>

#include "motion/file_io.h"

namespace ms {

namespace {

// Appends floats to the buffer (4-byte aligned) and returns a view + accessor.
int addAccessor(tinygltf::Model& m, const std::vector<float>& values, int type, int count) {
  tinygltf::Buffer& buf = m.buffers[0];
  size_t offset = buf.data.size();
  buf.data.resize(offset + values.size() * sizeof(float));
  std::memcpy(buf.data.data() + offset, values.data(), values.size() * sizeof(float));
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = offset;
  view.byteLength = values.size() * sizeof(float);
  m.bufferViews.push_back(view);
  tinygltf::Accessor a;
  a.bufferView = int(m.bufferViews.size()) - 1;
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = type;
  a.count = size_t(count);
  m.accessors.push_back(a);
  return int(m.accessors.size()) - 1;
}

void addChannel(tinygltf::Model& m, int node, int input, int output, const char* path) {
  tinygltf::Animation& anim = m.animations[0];
  tinygltf::AnimationSampler s;
  s.input = input;
  s.output = output;
  s.interpolation = "LINEAR";
  anim.samplers.push_back(s);
  tinygltf::AnimationChannel c;
  c.sampler = int(anim.samplers.size()) - 1;
  c.target_node = node;
  c.target_path = path;
  anim.channels.push_back(c);
}

}  // namespace

bool isGltfPath(const std::string& path) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  auto endsWith = [&](const char* e) {
    size_t n = std::strlen(e);
    return lower.size() >= n && lower.compare(lower.size() - n, n, e) == 0;
  };
  return endsWith(".gltf") || endsWith(".glb");
}

Expected<std::string> gltfFromClip(const Clip& clip, bool binary, const GltfWriteOptions& o) {
  if (!clip.skeleton || clip.jointCount() == 0) return Error{"", 0, "clip", "has no skeleton"};
  if (clip.frameCount < 1) return Error{"", 0, "clip", "has no frames"};
  if (!(clip.frameTime > 0)) return Error{"", 0, "clip.frameTime", "must be > 0"};
  const Skeleton& s = *clip.skeleton;
  const int n = clip.frameCount, J = s.jointCount();
  const double k = o.metresPerUnit;

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "motionsketch";
  m.buffers.resize(1);
  m.animations.resize(1);
  m.animations[0].name = clip.name.empty() ? "motion" : clip.name;
  tinygltf::Scene scene;
  scene.name = clip.name;
  for (int j = 0; j < J; ++j) {
    tinygltf::Node node;
    node.name = s.joints[j].name;
    Vec3 t = clip.translation(0, j);
    Quat r = clip.rotation(0, j);
    node.translation = {t.x * k, t.y * k, t.z * k};
    node.rotation = {r.x, r.y, r.z, r.w};  // glTF order: x y z w
    m.nodes.push_back(node);
    if (s.joints[j].parent < 0) scene.nodes.push_back(j);
    else m.nodes[s.joints[j].parent].children.push_back(j);
  }
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  std::vector<float> times(n);
  for (int f = 0; f < n; ++f) times[f] = float(f * clip.frameTime);
  int input = addAccessor(m, times, TINYGLTF_TYPE_SCALAR, n);
  m.accessors[input].minValues = {times.front()};
  m.accessors[input].maxValues = {times.back()};
  for (int j = 0; j < J; ++j) {
    std::vector<float> q(size_t(n) * 4);
    for (int f = 0; f < n; ++f) {
      Quat r = normalized(clip.rotation(f, j));
      // Keep consecutive keys in one hemisphere so LINEAR takes the short way.
      if (f > 0 && r.x * q[4 * (f - 1)] + r.y * q[4 * (f - 1) + 1] + r.z * q[4 * (f - 1) + 2] +
                           r.w * q[4 * (f - 1) + 3] < 0)
        r = {-r.w, -r.x, -r.y, -r.z};
      q[4 * f] = float(r.x), q[4 * f + 1] = float(r.y), q[4 * f + 2] = float(r.z), q[4 * f + 3] = float(r.w);
    }
    addChannel(m, j, input, addAccessor(m, q, TINYGLTF_TYPE_VEC4, n), "rotation");
    if (!s.hasPositionChannels(j)) continue;
    std::vector<float> t(size_t(n) * 3);
    for (int f = 0; f < n; ++f) {
      Vec3 p = clip.translation(f, j);
      t[3 * f] = float(p.x * k), t[3 * f + 1] = float(p.y * k), t[3 * f + 2] = float(p.z * k);
    }
    addChannel(m, j, input, addAccessor(m, t, TINYGLTF_TYPE_VEC3, n), "translation");
  }

  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&m, out, !binary, binary))
    return Error{"", 0, "", "tinygltf could not serialise the model"};
  return out.str();
}

std::optional<Error> saveGltfFile(const Clip& clip, const std::string& path, const GltfWriteOptions& o) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  bool binary = lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".glb") == 0;
  auto data = gltfFromClip(clip, binary, o);
  if (!data) {
    Error e = data.error();
    e.file = path;
    return e;
  }
  return writeFileAtomic(path, *data);
}

}  // namespace ms
