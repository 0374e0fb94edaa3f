#include "puppet/puppet_skeleton.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

#include "motion/bvh.h"
#include "motion/library.h"
#include "puppet/body_model.h"

#ifndef MS_PUPPET_SHARED_DIR
#define MS_PUPPET_SHARED_DIR ""
#endif

namespace ms::puppet {

namespace {
// The hierarchy of the Bandai Namco Research motion dataset's BVH files.
const char* kBandaiHierarchy =
    "HIERARCHY\n"
    "ROOT joint_Root\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Hips\n"
    "  {\n"
    "    OFFSET 0 93.9241 -3\n"
    "    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "    JOINT Spine\n"
    "    {\n"
    "      OFFSET 15.7357 0 0\n"
    "      CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "      JOINT Chest\n"
    "      {\n"
    "        OFFSET 8.98455 -0.406207 0\n"
    "        CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "        JOINT Neck\n"
    "        {\n"
    "          OFFSET 16.3773 0 0\n"
    "          CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "          JOINT Head\n"
    "          {\n"
    "            OFFSET 6.45672 0 0\n"
    "            CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "            End Site\n"
    "            {\n"
    "              OFFSET 0 0 0\n"
    "            }\n"
    "          }\n"
    "        }\n"
    "        JOINT Shoulder_L\n"
    "        {\n"
    "          OFFSET 12.9942 -0.242716 4.98039\n"
    "          CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "          JOINT UpperArm_L\n"
    "          {\n"
    "            OFFSET 5.34809 0 0\n"
    "            CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "            JOINT LowerArm_L\n"
    "            {\n"
    "              OFFSET 24.3286 1.87007e-05 0\n"
    "              CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "              JOINT Hand_L\n"
    "              {\n"
    "                OFFSET 22.2916 0 0\n"
    "                CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "                End Site\n"
    "                {\n"
    "                  OFFSET 0 0 0\n"
    "                }\n"
    "              }\n"
    "            }\n"
    "          }\n"
    "        }\n"
    "        JOINT Shoulder_R\n"
    "        {\n"
    "          OFFSET 12.9945 -0.242716 -4.98039\n"
    "          CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "          JOINT UpperArm_R\n"
    "          {\n"
    "            OFFSET -5.34813 0 0\n"
    "            CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "            JOINT LowerArm_R\n"
    "            {\n"
    "              OFFSET -24.3289 0.000322201 0\n"
    "              CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "              JOINT Hand_R\n"
    "              {\n"
    "                OFFSET -22.2915 -0.000108084 0\n"
    "                CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "                End Site\n"
    "                {\n"
    "                  OFFSET 0 0 0\n"
    "                }\n"
    "              }\n"
    "            }\n"
    "          }\n"
    "        }\n"
    "      }\n"
    "    }\n"
    "    JOINT UpperLeg_L\n"
    "    {\n"
    "      OFFSET -2.19248 -6.46944 0\n"
    "      CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "      JOINT LowerLeg_L\n"
    "      {\n"
    "        OFFSET 39.0811 0 -1.23785e-05\n"
    "        CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "        JOINT Foot_L\n"
    "        {\n"
    "          OFFSET 40.9854 0 -1.26872e-05\n"
    "          CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "          JOINT Toes_L\n"
    "          {\n"
    "            OFFSET 11.7543 0 0\n"
    "            CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "            End Site\n"
    "            {\n"
    "              OFFSET 0 0 0\n"
    "            }\n"
    "          }\n"
    "        }\n"
    "      }\n"
    "    }\n"
    "    JOINT UpperLeg_R\n"
    "    {\n"
    "      OFFSET -2.19251 6.46944 0\n"
    "      CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "      JOINT LowerLeg_R\n"
    "      {\n"
    "        OFFSET -39.0811 -0.00228153 -0.0401928\n"
    "        CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "        JOINT Foot_R\n"
    "        {\n"
    "          OFFSET -40.9854 0 0\n"
    "          CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "          JOINT Toes_R\n"
    "          {\n"
    "            OFFSET -11.7543 0 0\n"
    "            CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "            End Site\n"
    "            {\n"
    "              OFFSET 0 0 0\n"
    "            }\n"
    "          }\n"
    "        }\n"
    "      }\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 0\n"
    "Frame Time: 0.0333333\n";
}  // namespace

std::shared_ptr<const Skeleton> builtinBandaiSkeleton() {
  static const std::shared_ptr<const Skeleton> s = [] {
    auto d = parseBvh(kBandaiHierarchy, "built-in Bandai Namco hierarchy");
    return d ? std::shared_ptr<const Skeleton>(d->skeleton) : std::make_shared<const Skeleton>();
  }();
  return s;
}

std::string defaultSharedDataDir() {
  if (const char* e = std::getenv("MS_SHARED_DIR"); e && *e) return std::string(e) + "/data";
  return std::string(MS_PUPPET_SHARED_DIR).empty() ? "" : std::string(MS_PUPPET_SHARED_DIR) + "/data";
}

SkeletonSource findPuppetSkeleton(const std::string& dbPath, const std::string& sharedDir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!dbPath.empty() && fs::exists(dbPath, ec)) {
    if (auto lib = Library::open(dbPath)) {
      for (const auto& [id, sk] : (*lib)->skeletons())
        if (makeBodyModel(sk)) return {sk, "library"};
    }
  }
  if (!sharedDir.empty() && fs::is_directory(sharedDir, ec)) {
    std::vector<std::string> files;
    for (auto it = fs::recursive_directory_iterator(sharedDir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
      if (it->is_regular_file(ec) && it->path().extension() == ".bvh") files.push_back(it->path().string());
    std::sort(files.begin(), files.end());
    for (size_t i = 0; i < files.size() && i < 8; ++i) {
      auto d = readBvhFile(files[i]);
      if (d && makeBodyModel(d->skeleton)) return {d->skeleton, files[i]};
    }
  }
  return {builtinBandaiSkeleton(), "built-in"};
}

}  // namespace ms::puppet
