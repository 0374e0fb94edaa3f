// glTF export: write a real clip, read it back with tinygltf's loader and
// compare the hierarchy, the keys and a joint's world position with FK.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cmath>
#include <filesystem>

#include "../test_util.h"
#include "motion/bvh.h"
#include "motion/clip_ops.h"
#include "motion/forward_kinematics.h"
#include "motion/gltf_write.h"
#include "testsupport/fixture_clips.h"

using namespace ms;

namespace {

// Reads `count` floats of accessor `a` starting at element `index`.
std::vector<float> readAccessor(const tinygltf::Model& m, int a, int index, int count) {
  const tinygltf::Accessor& acc = m.accessors[a];
  const tinygltf::BufferView& view = m.bufferViews[acc.bufferView];
  const auto* base = reinterpret_cast<const float*>(m.buffers[view.buffer].data.data() + view.byteOffset +
                                                    acc.byteOffset);
  return std::vector<float>(base + index * count, base + index * count + count);
}

// World position of `node` at key `frame`, evaluated from the glTF file
// alone: animated rotation/translation where a channel targets the node, the
// node's static TRS otherwise.
Vec3 gltfWorldPosition(const tinygltf::Model& m, int node, int frame) {
  std::vector<int> parent(m.nodes.size(), -1);
  for (size_t i = 0; i < m.nodes.size(); ++i)
    for (int c : m.nodes[i].children) parent[c] = int(i);
  std::vector<int> path;
  for (int j = node; j >= 0; j = parent[j]) path.insert(path.begin(), j);
  Vec3 P{};
  Quat W{};
  for (int j : path) {
    const tinygltf::Node& n = m.nodes[j];
    Vec3 t{n.translation[0], n.translation[1], n.translation[2]};
    Quat r{n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]};
    for (const auto& ch : m.animations[0].channels) {
      if (ch.target_node != j) continue;
      const auto& s = m.animations[0].samplers[ch.sampler];
      if (ch.target_path == "rotation") {
        auto q = readAccessor(m, s.output, frame, 4);
        r = {q[3], q[0], q[1], q[2]};
      } else if (ch.target_path == "translation") {
        auto v = readAccessor(m, s.output, frame, 3);
        t = {v[0], v[1], v[2]};
      }
    }
    P = P + rotate(W, t);
    W = W * r;
  }
  return P;
}

void checkRoundTrip(const Clip& clip, const std::string& path) {
  ASSERT_FALSE(saveGltfFile(clip, path).has_value());
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  bool ok = path.ends_with(".glb") ? loader.LoadBinaryFromFile(&m, &err, &warn, path)
                                   : loader.LoadASCIIFromFile(&m, &err, &warn, path);
  ASSERT_TRUE(ok) << err;
  EXPECT_TRUE(err.empty()) << err;
  ASSERT_EQ(int(m.nodes.size()), clip.jointCount());
  ASSERT_EQ(m.animations.size(), 1u);
  ASSERT_FALSE(m.animations[0].samplers.empty());
  const auto& times = m.accessors[m.animations[0].samplers[0].input];
  EXPECT_EQ(int(times.count), clip.frameCount);
  EXPECT_NEAR(times.maxValues.at(0), (clip.frameCount - 1) * clip.frameTime, 1e-5);
  for (const auto& s : m.animations[0].samplers) EXPECT_EQ(s.interpolation, "LINEAR");
  int wrist = clip.skeleton->find("RightHand") >= 0 ? clip.skeleton->find("RightHand") : clip.jointCount() - 1;
  for (int f : {0, clip.frameCount / 2, clip.frameCount - 1}) {
    Vec3 fk = framePositions(clip, f)[wrist] * 0.01;  // cm -> m
    Vec3 g = gltfWorldPosition(m, wrist, f);
    EXPECT_NEAR(g.x, fk.x, 1e-3) << "frame " << f;
    EXPECT_NEAR(g.y, fk.y, 1e-3) << "frame " << f;
    EXPECT_NEAR(g.z, fk.z, 1e-3) << "frame " << f;
  }
}

}  // namespace

TEST(GltfWrite, TextAndBinaryReadBackWithTheClipsHierarchyKeysAndPositions) {
  auto clip = loadBvhClip(fixture::fixturePath("walk"));
  ASSERT_TRUE(clip.ok()) << clip.error().str();
  Clip seg = subClip(*clip, 40, 99);
  auto dir = ms::test::tempDir("gltf");
  checkRoundTrip(seg, (dir / "walk.gltf").string());
  checkRoundTrip(seg, (dir / "walk.glb").string());
  std::filesystem::remove_all(dir);
}

TEST(GltfWrite, BadInputAndUnwritablePathsAreErrors) {
  Clip empty;
  EXPECT_FALSE(gltfFromClip(empty, false).ok());
  auto s = std::make_shared<Skeleton>();
  Joint j;
  j.name = "root";
  s->joints.push_back(j);
  Clip one = restClip(s, 2, 1.0 / 30);
  auto e = saveGltfFile(one, "/nonexistent-folder/x.gltf");
  ASSERT_TRUE(e.has_value());
  EXPECT_NE(e->str().find("/nonexistent-folder/x.gltf"), std::string::npos);
  EXPECT_TRUE(isGltfPath("a/B.GLB"));
  EXPECT_TRUE(isGltfPath("x.gltf"));
  EXPECT_FALSE(isGltfPath("x.bvh"));
}
