#include "puppet/mapping_table.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "motion/file_io.h"

namespace ms::puppet {

const std::array<const char*, kPuppetJoints> kPuppetJointNames = {
    "Hips",       "Spine",      "Chest",      "Neck",       "Head",       "Shoulder_L",
    "UpperArm_L", "LowerArm_L", "Shoulder_R", "UpperArm_R", "LowerArm_R", "UpperLeg_L",
    "LowerLeg_L", "Foot_L",     "UpperLeg_R", "LowerLeg_R", "Foot_R"};

namespace {

int jointRow(const char* name) {
  for (int i = 0; i < kPuppetJoints; ++i)
    if (std::string_view(kPuppetJointNames[i]) == name) return i * 3;
  return -1;
}
void set(MappingTable& t, const char* joint, int axis, int finger, double a) {
  t.pi[jointRow(joint) + axis][finger] = a;
}

}  // namespace

MappingSet defaultMapping() {
  MappingSet m;
  m.joints.assign(kPuppetJointNames.begin(), kPuppetJointNames.end());
  MappingTable limbs;
  limbs.name = "limbs";
  for (int f : {2, 3}) set(limbs, "UpperArm_L", 0, f, -1.0);  // index: left arm up in front
  for (int f : {4, 5}) set(limbs, "UpperArm_R", 0, f, -1.0);  // third finger: right arm
  set(limbs, "LowerArm_L", 0, 3, -0.3);
  set(limbs, "LowerArm_R", 0, 5, -0.3);
  for (int f : {0, 1}) set(limbs, "UpperLeg_L", 0, f, -0.5), set(limbs, "LowerLeg_L", 0, f, 0.5);  // thumb
  for (int f : {8, 9}) set(limbs, "UpperLeg_R", 0, f, -0.5), set(limbs, "LowerLeg_R", 0, f, 0.5);  // little
  for (int f : {6, 7}) set(limbs, "Neck", 0, f, 0.2);                                              // ring: nod
  MappingTable spread;
  spread.name = "spread";
  for (int f : {2, 3}) set(spread, "UpperArm_L", 2, f, 0.9);
  for (int f : {4, 5}) set(spread, "UpperArm_R", 2, f, -0.9);
  for (int f : {0, 1}) set(spread, "Spine", 0, f, 0.25);
  for (int f : {8, 9}) set(spread, "Hips", 1, f, 0.5);
  m.tables = {limbs, spread};
  return m;
}

PuppetAngles applyTable(const MappingTable& t, const GloveAngles& h) {
  PuppetAngles p{};
  for (int r = 0; r < kPiRows; ++r) {
    double v = t.pi[r][kGloveAngles];                               // b_i
    for (int k = 0; k < kGloveAngles; ++k) v += t.pi[r][k] * h[k];  // eq. 3.1
    p[r] = std::clamp(v, t.minDeg, t.maxDeg);
  }
  return p;
}

Expected<MappingSet> parseMapping(std::string_view text, const std::string& file) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  auto bad = [&](const std::string& field, const std::string& msg) { return Error{file, 0, field, msg}; };
  if (j.is_discarded()) return bad("", "not valid JSON");
  if (!j.is_object()) return bad("", "expected a JSON object");
  if (j.value("format", std::string()) != "motionsketch.puppet_mapping")
    return bad("format", "expected \"motionsketch.puppet_mapping\"");
  if (!j.contains("version") || !j["version"].is_number_integer() || j["version"].get<int>() != 1)
    return bad("version", "expected 1");
  MappingSet m;
  m.joints.assign(kPuppetJointNames.begin(), kPuppetJointNames.end());
  if (j.contains("joints")) {
    const auto& js = j["joints"];
    if (!js.is_array() || js.size() != kPuppetJoints) return bad("joints", "expected 17 joint names");
    for (int i = 0; i < kPuppetJoints; ++i) {
      if (!js[i].is_string()) return bad("joints[" + std::to_string(i) + "]", "expected a joint name");
      m.joints[i] = js[i].get<std::string>();
    }
  }
  if (j.contains("cross_fade_s")) {
    if (!j["cross_fade_s"].is_number() || !(j["cross_fade_s"].get<double>() >= 0) ||
        j["cross_fade_s"].get<double>() > 60)
      return bad("cross_fade_s", "expected seconds in [0, 60]");
    m.crossFadeSeconds = j["cross_fade_s"].get<double>();
  }
  if (!j.contains("tables") || !j["tables"].is_array() || j["tables"].empty() || j["tables"].size() > 64)
    return bad("tables", "expected 1 to 64 tables");
  for (size_t ti = 0; ti < j["tables"].size(); ++ti) {
    const auto& tj = j["tables"][ti];
    std::string where = "tables[" + std::to_string(ti) + "]";
    if (!tj.is_object()) return bad(where, "expected an object");
    MappingTable t;
    t.name =
        tj.contains("name") && tj["name"].is_string() ? tj["name"].get<std::string>() : "table " + std::to_string(ti);
    if (tj.contains("limits_deg")) {
      const auto& l = tj["limits_deg"];
      if (!l.is_array() || l.size() != 2 || !l[0].is_number() || !l[1].is_number() ||
          !(l[0].get<double>() <= l[1].get<double>()) || !std::isfinite(l[0].get<double>()) ||
          !std::isfinite(l[1].get<double>()))
        return bad(where + ".limits_deg", "expected [lo, hi] degrees, lo <= hi");
      t.minDeg = l[0].get<double>(), t.maxDeg = l[1].get<double>();
    }
    if (tj.contains("rows")) {
      if (!tj["rows"].is_object()) return bad(where + ".rows", "expected an object keyed by joint name");
      for (auto it = tj["rows"].begin(); it != tj["rows"].end(); ++it) {
        int ji = int(std::find(m.joints.begin(), m.joints.end(), it.key()) - m.joints.begin());
        std::string f = where + ".rows." + it.key();
        if (ji >= kPuppetJoints) return bad(f, "not one of the 17 puppet joints");
        if (!it->is_object()) return bad(f, "expected {\"x\": [...], \"y\": [...], \"z\": [...]}");
        for (auto ax = it->begin(); ax != it->end(); ++ax) {
          int a = ax.key() == "x" ? 0 : ax.key() == "y" ? 1 : ax.key() == "z" ? 2 : -1;
          if (a < 0) return bad(f + "." + ax.key(), "expected axis x, y or z");
          if (!ax->is_array() || ax->size() != kPiCols) return bad(f + "." + ax.key(), "expected 11 numbers");
          for (int k = 0; k < kPiCols; ++k) {
            const auto& v = (*ax)[k];
            if (!v.is_number() || !std::isfinite(v.get<double>()))
              return bad(f + "." + ax.key() + "[" + std::to_string(k) + "]", "expected a finite number");
            t.pi[ji * 3 + a][k] = v.get<double>();
          }
        }
      }
    }
    m.tables.push_back(std::move(t));
  }
  return m;
}

Expected<MappingSet> readMappingFile(const std::string& path) {
  auto text = readWholeFile(path);
  if (!text) return text.error();
  return parseMapping(*text, path);
}

std::string mappingToJson(const MappingSet& m) {
  nlohmann::json j = {{"format", "motionsketch.puppet_mapping"},
                      {"version", 1},
                      {"joints", m.joints},
                      {"cross_fade_s", m.crossFadeSeconds}};
  j["tables"] = nlohmann::json::array();
  for (const auto& t : m.tables) {
    nlohmann::json rows = nlohmann::json::object();
    for (int i = 0; i < kPuppetJoints; ++i)
      for (int a = 0; a < 3; ++a) {
        const auto& r = t.pi[i * 3 + a];
        if (std::all_of(r.begin(), r.end(), [](double v) { return v == 0; })) continue;
        rows[m.joints[i]][std::string(1, "xyz"[a])] = std::vector<double>(r.begin(), r.end());
      }
    j["tables"].push_back({{"name", t.name}, {"limits_deg", {t.minDeg, t.maxDeg}}, {"rows", rows}});
  }
  return j.dump(2) + "\n";
}

MappingTable learnTable(const std::vector<DemoPair>& pairs, double lambda, const MappingTable& prior,
                        FitReport* report) {
  // Normal equations of the ridge problem, one solve for all 51 rows:
  //   (sum H H^T + L) Pi^T = sum H P^T + L Pi_prior^T,  L = lambda on the ten a's, 0 on b.
  Eigen::Matrix<double, kPiCols, kPiCols> A = Eigen::Matrix<double, kPiCols, kPiCols>::Zero();
  Eigen::Matrix<double, kPiCols, kPiRows> B = Eigen::Matrix<double, kPiCols, kPiRows>::Zero();
  Eigen::Matrix<double, kPiCols, kPiRows> priorT;
  for (int r = 0; r < kPiRows; ++r)
    for (int k = 0; k < kPiCols; ++k) priorT(k, r) = prior.pi[r][k];
  for (const auto& p : pairs) {
    Eigen::Matrix<double, kPiCols, 1> h;
    for (int k = 0; k < kGloveAngles; ++k) h(k) = p.hand[k];
    h(kGloveAngles) = 1;
    Eigen::Matrix<double, 1, kPiRows> y;
    for (int r = 0; r < kPiRows; ++r) y(r) = p.pose[r];
    A += h * h.transpose();
    B += h * y;
  }
  Eigen::Matrix<double, kPiCols, kPiCols> L = Eigen::Matrix<double, kPiCols, kPiCols>::Zero();
  for (int k = 0; k < kGloveAngles; ++k) L(k, k) = lambda;
  // Without pairs enough to fix b, a tiny pull keeps it at the prior's.
  L(kGloveAngles, kGloveAngles) = 1e-9;
  A += L;
  B += L * priorT;
  Eigen::Matrix<double, kPiCols, kPiRows> X = A.ldlt().solve(B);
  MappingTable t = prior;
  for (int r = 0; r < kPiRows; ++r)
    for (int k = 0; k < kPiCols; ++k) t.pi[r][k] = X(k, r);
  if (report) {
    *report = {};
    report->pairs = int(pairs.size());
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A);
    const auto& s = svd.singularValues();
    report->conditionNumber = s(s.size() - 1) > 0 ? s(0) / s(s.size() - 1) : INFINITY;
    double sum = 0;
    int n = 0;
    for (const auto& p : pairs) {
      MappingTable unclamped = t;
      unclamped.minDeg = -1e300, unclamped.maxDeg = 1e300;
      PuppetAngles got = applyTable(unclamped, p.hand);
      for (int r = 0; r < kPiRows; ++r) {
        double e = got[r] - p.pose[r];
        sum += e * e, ++n;
        if (std::abs(e) > report->maxDeg) report->maxDeg = std::abs(e), report->worstRow = r;
      }
    }
    report->rmsDeg = n ? std::sqrt(sum / n) : 0;
  }
  return t;
}

}  // namespace ms::puppet
