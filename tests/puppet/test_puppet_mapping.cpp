// Mapping tables: eq. 3.1-3.3, the file format, learning from pairs, cross-fades.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "puppet/mapping_table.h"
#include "puppet/puppet_engine.h"
#include "puppet/puppet_skeleton.h"

namespace ms::puppet {
namespace {

MappingTable randomTable(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  MappingTable t;
  t.name = "random";
  for (auto& row : t.pi)
    for (auto& v : row) v = u(rng);
  t.minDeg = -1e9, t.maxDeg = 1e9;
  return t;
}

TEST(PuppetMapping, TableIsEquation31ForEveryRow) {
  std::mt19937 rng(5);
  MappingTable t = randomTable(rng);
  std::uniform_real_distribution<double> deg(0, 90);
  for (int trial = 0; trial < 20; ++trial) {
    GloveAngles h;
    for (auto& x : h) x = deg(rng);
    PuppetAngles p = applyTable(t, h);
    for (int r = 0; r < kPiRows; ++r) {
      double want = t.pi[r][10];
      for (int k = 0; k < 10; ++k) want += t.pi[r][k] * h[k];
      ASSERT_NEAR(p[r], want, 1e-9);
    }
  }
  MappingTable clamped = t;
  clamped.minDeg = -5, clamped.maxDeg = 5;
  for (double v : applyTable(clamped, GloveAngles{90, 90, 90, 90, 90, 90, 90, 90, 90, 90})) {
    EXPECT_LE(v, 5);
    EXPECT_GE(v, -5);
  }
}

TEST(PuppetMapping, FileRoundTripsAndBadFieldsAreNamed) {
  MappingSet m = defaultMapping();
  auto back = parseMapping(mappingToJson(m), "m.json");
  ASSERT_TRUE(back.ok()) << back.error().str();
  ASSERT_EQ(back->tables.size(), m.tables.size());
  for (size_t i = 0; i < m.tables.size(); ++i) EXPECT_EQ(back->tables[i].pi, m.tables[i].pi);
  struct Bad {
    const char* json;
    const char* field;
  } bad[] = {
      {"[]", ""},
      {R"({"format":"motionsketch.puppet_mapping","version":1})", "tables"},
      {R"({"format":"motionsketch.puppet_mapping","version":1,"tables":[{"rows":{"Tail":{}}}]})",
       "tables[0].rows.Tail"},
      {R"({"format":"motionsketch.puppet_mapping","version":1,"tables":[{"rows":{"Hips":{"w":[]}}}]})",
       "tables[0].rows.Hips.w"},
      {R"({"format":"motionsketch.puppet_mapping","version":1,"tables":[{"rows":{"Hips":{"x":[1,2]}}}]})",
       "tables[0].rows.Hips.x"},
      {R"({"format":"motionsketch.puppet_mapping","version":1,"tables":[{"limits_deg":[5,-5]}]})",
       "tables[0].limits_deg"},
      {R"({"format":"motionsketch.puppet_mapping","version":1,"joints":["Hips"],"tables":[{}]})", "joints"},
  };
  for (const auto& b : bad) {
    auto r = parseMapping(b.json, "m.json");
    ASSERT_FALSE(r.ok()) << b.json;
    EXPECT_EQ(r.error().field, b.field) << b.json;
    EXPECT_EQ(r.error().file, "m.json");
  }
}

TEST(PuppetMapping, LearningRecoversATableFromEnoughPairs) {
  std::mt19937 rng(11);
  MappingTable truth = randomTable(rng);
  std::uniform_real_distribution<double> deg(0, 90);
  std::vector<DemoPair> pairs;
  for (int i = 0; i < 30; ++i) {
    DemoPair p;
    for (auto& x : p.hand) x = deg(rng);
    p.pose = applyTable(truth, p.hand);
    pairs.push_back(p);
  }
  FitReport rep;
  MappingTable prior;
  MappingTable got = learnTable(pairs, 1e-6, prior, &rep);
  EXPECT_EQ(rep.pairs, 30);
  EXPECT_LT(rep.rmsDeg, 1e-3);
  for (int r = 0; r < kPiRows; ++r)
    for (int k = 0; k < kPiCols; ++k) ASSERT_NEAR(got.pi[r][k], truth.pi[r][k], 1e-3);
  // Two pairs cannot fix 11 coefficients: the ridge keeps the rest at the prior, the pairs still fit.
  std::vector<DemoPair> few(pairs.begin(), pairs.begin() + 2);
  MappingTable small = learnTable(few, 10, defaultMapping().tables[0], &rep);
  EXPECT_LT(rep.rmsDeg, 5);
  EXPECT_GT(rep.conditionNumber, 1);
  (void)small;
}

TEST(PuppetMapping, SwitchingTablesCrossFadesWithoutAJump) {
  auto model = makeBodyModel(builtinBandaiSkeleton());
  ASSERT_TRUE(model.ok());
  EngineOptions o;
  o.mode = Mode::puppet;
  PuppetEngine e(*model, defaultMapping(), o);
  PuppetInput in;
  in.fingersDeg = {60, 60, 80, 80, 80, 80, 0, 0, 60, 60};
  double dt = 1.0 / 60;
  PuppetAngles prev = e.puppetAngles(in, dt);
  in.table = 1;
  double biggest = 0;
  PuppetAngles last{};
  for (int f = 0; f < 60; ++f) {
    PuppetAngles a = e.puppetAngles(in, dt);
    for (int r = 0; r < kPiRows; ++r) biggest = std::max(biggest, std::abs(a[r] - prev[r]));
    prev = last = a;
  }
  PuppetAngles target = applyTable(defaultMapping().tables[1], in.fingersDeg);
  for (int r = 0; r < kPiRows; ++r) EXPECT_NEAR(last[r], target[r], 1e-9);
  EXPECT_LT(biggest, 160.0 * dt / 0.3 * 1.6);  // the largest change spread over the 0.3 s fade
}

}  // namespace
}  // namespace ms::puppet
