// Analysis: one sketch figure's default-method figure distance to every frame of one library clip, each frame
// under its best of the refined views (yaw every 10 degrees about the body, elevations 0/10/20), with the terms
// apart (0.6 * the paper's Dist, the centroid offset, the bone-vector offset; Dist's angle / ratio / position
// sums) and the 15 bones' angle differences at that view. The drawing is read as the default method reads it
// (library proportions, leg splay). Prints JSON lines, one per frame.
//   bench_frame_distance SKETCH DB CLIP initial|closing [--as-drawn|--without-arms]
//   bench_frame_distance SKETCH DB --retrieve
// --without-arms: the arms' bones (spine to shoulder, upper arm, forearm) and joints (shoulders, elbows, wrists)
// left out of every term (the sums over the rest, not renormalised).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "motion/joint_roles.h"
#include "motion/library.h"
#include "recon/pelvis_plane.h"
#include "recon/sketch_view.h"
#include "retrieval/drawn_proportions.h"
#include "retrieval/sketch_retrieval.h"
#include "sketch/document.h"

using namespace ms;

// --retrieve in place of CLIP and figure: the default method over the whole library, trajectory threshold 0,
// top 10, one JSON line per result. KICK_BUDGET=N: N initial, paired and trajectory candidates (budget) and the
// top 400; KICK_FIT=N: N segments re-ranked by the camera fit.
int retrieveAll(const std::string& sketch, const std::string& db) {
  auto doc = loadSketch(sketch);
  auto lib = Library::open(db, LibraryMode::create);
  if (!doc || !lib) return 2;
  std::vector<Clip> clips = (*lib)->loadAllClips();
  const SketchRetriever r = SketchRetriever::build(clips);
  RetrievalOptions o;
  o.trajectoryThreshold = 0;
  if (const char* e = std::getenv("KICK_BUDGET")) {
    o.budget.initialCandidates = std::atoi(e), o.budget.pairedCandidates = std::atoi(e);
    o.budget.trajectoryCandidates = std::atoi(e), o.top = 400;
  }
  if (const char* e = std::getenv("KICK_FIT")) o.fit.candidates = std::atoi(e);
  auto res = r.retrieve(*doc, o);
  if (!res) return 2;
  for (const RetrievalResult& x : *res)
    std::printf(
        "{\"clip\":\"%s\",\"frames\":[%d,%d],\"score\":%.1f,\"initial\":%.2f,\"closing\":%.2f,"
        "\"mirrored\":%d}\n",
        x.clip.c_str(), x.startFrame, x.endFrame, x.score, x.initialDistance, x.closingDistance, x.mirrored);
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[3]) == "--retrieve") return retrieveAll(argv[1], argv[2]);
  if (argc < 5) return std::fprintf(stderr, "usage: SKETCH DB CLIP initial|closing [--as-drawn|--without-arms]\n"), 2;
  const bool asDrawn = argc > 5 && std::string(argv[5]) == "--as-drawn";
  const bool noArms = argc > 5 && std::string(argv[5]) == "--without-arms";
  auto armBone = [&](int b) { return noArms && b >= 3 && b <= 8; };
  auto armJoint = [&](int j) { return noArms && j >= 4 && j <= 9; };
  auto doc = loadSketch(argv[1]);
  auto lib = Library::open(argv[2], LibraryMode::create);
  if (!doc || !lib) return std::fprintf(stderr, "cannot open\n"), 2;
  auto clip = (*lib)->loadClip(argv[3]);
  if (!clip) return std::fprintf(stderr, "no clip\n"), 2;
  std::vector<Clip> clips{*clip};
  const SketchRetriever r = SketchRetriever::build(clips);
  const PostureStore& st = r.store();
  const auto& meanBones = r.meanBoneLengths();
  SketchDocument d = asDrawn ? *doc : inLibraryProportions(*doc, meanBones, 0.1, 8, HandsHabits{false, false, true});
  const double scale = *tposeScale(d.tpose, std::span<const double>(meanBones));
  const Figure& f = std::string(argv[4]) == "initial" ? d.initial : d.closing;
  const auto& bones = sketchBones();
  std::array<Vec2, kPostureJoints> tv, fv;
  for (int j = 0; j < kPostureJoints; ++j) tv[j] = canvasToView(d.tpose.at(SketchJoint(j)));
  for (int j = 0; j < kPostureJoints; ++j) fv[j] = canvasToView(f.at(SketchJoint(j)));
  double minY = 1e300, maxY = -1e300;
  for (auto& p : tv) minY = std::min(minY, p.y), maxY = std::max(maxY, p.y);
  const double height = maxY - minY;
  std::array<double, 15> tl;
  for (int b = 0; b < 15; ++b) tl[b] = length(tv[int(bones[b].second)] - tv[int(bones[b].first)]);
  const PostureFeatures sf = postureFeatures(fv, tl);
  Vec2 fc{0, 0};
  for (auto& p : fv) fc = fc + p * (1.0 / kPostureJoints);
  std::array<double, 15> len;
  for (int b = 0; b < 15; ++b) len[b] = st.clips[0].boneLengths[b];
  const double deg = std::numbers::pi / 180;
  for (int g = 0; g < st.clips[0].frameCount; ++g) {
    double best = 1e300, bc = 0, bb = 0, bd = 0, ba = 0, br = 0, bp = 0, byaw = 0, bel = 0;
    std::array<double, 15> bang{}, bratio{};
    for (int yi = 0; yi < 36; ++yi)
      for (double el : {0.0, 10.0, 20.0}) {
        const Quat q = rotationX(el * deg) * rotationY(yi * 10 * deg);
        std::array<Vec2, kPostureJoints> p;
        const Mat3 m = toMatrix(q);
        p[0] = {0, 0};
        for (int j = 1; j < kPostureJoints; ++j) {
          Vec3 c = st.canonicalJoint(g, j);
          p[j] = {m.m[0][0] * c.x + m.m[0][1] * c.y + m.m[0][2] * c.z,
                  m.m[1][0] * c.x + m.m[1][1] * c.y + m.m[1][2] * c.z};
        }
        Vec2 pc{0, 0};
        for (auto& x : p) pc = pc + x * (1.0 / kPostureJoints);
        double cen = 0, bon = 0;
        for (int j = 0; j < kPostureJoints; ++j)
          if (!armJoint(j)) cen += length((p[j] - pc) - (fv[j] - fc) * (1 / scale));
        cen = 100 * scale * cen / kPostureJoints / height;
        for (int b = 0; b < 15; ++b)
          if (!armBone(b))
            bon += length(p[int(bones[b].second)] - p[int(bones[b].first)] -
                          (fv[int(bones[b].second)] - fv[int(bones[b].first)]) * (1 / scale));
        bon = 100 * scale * bon / 15 / height;
        const PostureFeatures pf = postureFeatures(p, len);
        double a = 0, rr = 0, pp = 0;
        std::array<double, 15> ang;
        for (int i = 0; i < 15; ++i) {
          ang[i] = angleDifference(sf.angle[i], pf.angle[i]);
          if (armBone(i)) continue;
          a += ang[i], rr += std::abs(sf.ratio[i] - pf.ratio[i]),
              pp += armJoint(i + 1) ? 0 : length(sf.relative[i] - pf.relative[i]);
        }
        const double total = 0.6 * (a + rr + pp) + cen + bon;
        if (total < best)
          best = total, bc = cen, bb = bon, bd = a + rr + pp, ba = a, br = rr, bp = pp, byaw = yi * 10, bel = el,
          bang = ang, bratio = pf.ratio;
      }
    std::printf(
        "{\"frame\":%d,\"d\":%.2f,\"dist\":%.2f,\"angles\":%.2f,\"ratios\":%.2f,\"positions\":%.2f,"
        "\"centroid\":%.2f,\"bone\":%.2f,\"yaw\":%.0f,\"elev\":%.0f,\"boneAngleDeg\":[",
        g, best, bd, ba, br, bp, bc, bb, byaw, bel);
    for (int b = 0; b < 15; ++b) std::printf("%s%.0f", b ? "," : "", bang[b] / deg);
    std::printf("],\"ratio\":[");
    for (int b = 0; b < 15; ++b) std::printf("%s%.2f", b ? "," : "", bratio[b]);
    std::printf("],\"drawnRatio\":[");
    for (int b = 0; b < 15; ++b) std::printf("%s%.2f", b ? "," : "", sf.ratio[b]);
    std::printf("],\"ankleY\":[%.1f,%.1f],\"kneeY\":[%.1f,%.1f]}\n", st.canonicalJoint(g, int(SketchJoint::l_ankle)).y,
                st.canonicalJoint(g, int(SketchJoint::r_ankle)).y, st.canonicalJoint(g, int(SketchJoint::l_knee)).y,
                st.canonicalJoint(g, int(SketchJoint::r_knee)).y);
  }
}
