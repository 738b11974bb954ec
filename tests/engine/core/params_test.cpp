#include "engine/core/params.hpp"

#include <gtest/gtest.h>

#include "engine/core/error.hpp"

using namespace adit::core;

namespace {

struct ImuParams {
  double gyro_noise = 0.01;
  bool enabled = true;
  template <class V>
  void visit(V& v) {
    v.field("gyro_noise", gyro_noise, {"rad/s", "gyro white noise", 0.0, 1.0});
    v.field("enabled", enabled, {});
  }
};

struct StepParams {
  double voxel_size = 0.5;
  int max_iterations = 4;
  std::string mode = "flattened";
  std::vector<double> extrinsic = {0, 0, 0};
  ImuParams imu;
  template <class V>
  void visit(V& v) {
    v.field("voxel_size", voxel_size, {"m", "scan voxel", 0.01, 10.0});
    v.field("max_iterations", max_iterations, {"", "IEKF iterations", 1, 50});
    v.field("mode", mode, {"", "method", -1e300, 1e300, "flattened|slice|scan-matching"});
    v.field("extrinsic", extrinsic, {"m", "offset"});
    visitGroup(v, "imu", imu, "IMU model");
  }
};

std::string messageOf(const std::string& yaml) {
  try {
    loadParamsString<StepParams>(yaml, "p.yaml");
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(Params, MissingKeysKeepTheirDefaults) {
  const auto p = loadParamsString<StepParams>("voxel_size: 0.25\nimu:\n  enabled: false\n");
  EXPECT_DOUBLE_EQ(p.voxel_size, 0.25);
  EXPECT_EQ(p.max_iterations, 4);
  EXPECT_FALSE(p.imu.enabled);
  EXPECT_DOUBLE_EQ(p.imu.gyro_noise, 0.01);
}

TEST(Params, EmptyDocumentGivesDefaults) { EXPECT_EQ(loadParamsString<StepParams>("").mode, "flattened"); }

TEST(Params, UnknownKeyIsRejectedWithItsNameAndLine) {
  EXPECT_EQ(messageOf("voxel_size: 0.3\nvoxel_sise: 0.2\n"), "p.yaml: line 2: unknown key 'voxel_sise'");
  EXPECT_EQ(messageOf("imu:\n  gyro_noise: 0.1\n  bias: 3\n"), "p.yaml: line 3: unknown key 'imu.bias'");
}

TEST(Params, WrongTypesAndRangesAreNamed) {
  EXPECT_EQ(messageOf("max_iterations: many\n"),
            "p.yaml: line 1: key 'max_iterations': expected an integer, got 'many'");
  EXPECT_EQ(messageOf("voxel_size: 20\n"),
            "p.yaml: line 1: key 'voxel_size': value 20 is outside the allowed range [0.01, 10] m");
  EXPECT_EQ(messageOf("mode: fancy\n"),
            "p.yaml: line 1: key 'mode': 'fancy' is not one of flattened|slice|scan-matching");
  EXPECT_EQ(messageOf("imu: 3\n"), "p.yaml: line 1: key 'imu': expected a mapping");
  EXPECT_EQ(messageOf("- a\n- b\n"), "p.yaml: line 1: the top level must be a mapping of key: value");
}

TEST(Params, SyntaxErrorNamesTheLine) { EXPECT_EQ(messageOf("a: [1, 2\nb: 3\n").rfind("p.yaml: line ", 0), 0u); }

TEST(Params, WrittenYamlLoadsBackEqual) {
  StepParams p;
  p.voxel_size = 0.1 + 0.2;  // not exactly representable in short form
  p.mode = "slice";
  p.extrinsic = {0.5, -1.25, 2};
  p.imu.gyro_noise = 0.003;
  const std::string yaml = paramsToYaml(p);
  EXPECT_NE(yaml.find("voxel_size: 0.30000000000000004  # scan voxel [m]"), std::string::npos) << yaml;
  const auto q = loadParamsString<StepParams>(yaml);
  EXPECT_EQ(q.voxel_size, p.voxel_size);
  EXPECT_EQ(q.mode, "slice");
  EXPECT_EQ(q.extrinsic, p.extrinsic);
  EXPECT_EQ(q.imu.gyro_noise, 0.003);
}

namespace {

struct Blast {
  std::string heading;
  double length = 5;
  template <class V>
  void visit(V& v) {
    v.field("heading", heading, {"", "heading name"});
    v.field("length", length, {"m", "advance", 0.5, 50});
  }
};

struct World {
  std::vector<std::vector<double>> route = {{0, 0}};
  std::vector<Blast> blasts;
  ImuParams imu;
  template <class V>
  void visit(V& v) {
    v.field("route", route, {"m", "waypoints"});
    visitList(v, "blasts", blasts);
    visitGroup(v, "imu", imu);
  }
};

struct Scenario {
  World world;
  template <class V>
  void visit(V& v) {
    visitGroup(v, "world", world);
  }
};

}  // namespace

TEST(Params, ListsOfStructsInsideGroupsAreReadAndChecked) {
  const auto s = loadParamsString<Scenario>(
      "world:\n  route: [[1, 2], [3, 4.5]]\n  blasts:\n    - heading: N2\n      length: 8\n    - heading: E1\n");
  ASSERT_EQ(s.world.blasts.size(), 2u);
  EXPECT_EQ(s.world.blasts[0].heading, "N2");
  EXPECT_EQ(s.world.blasts[0].length, 8);
  EXPECT_EQ(s.world.blasts[1].length, 5);
  EXPECT_EQ(s.world.route, (std::vector<std::vector<double>>{{1, 2}, {3, 4.5}}));
  try {
    loadParamsString<Scenario>("world:\n  blasts:\n    - heading: N2\n      lenght: 8\n", "s.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "s.yaml: line 4: unknown key 'world.blasts[0].lenght'");
  }
}

TEST(Params, ListsRoundTripThroughTheWriter) {
  Scenario s;
  s.world.blasts = {{"N2", 8}, {"W1", 3.5}};
  s.world.route = {{0, 1}, {2.5, 3}};
  const std::string yaml = paramsToYaml(s);
  const auto back = loadParamsString<Scenario>(yaml);
  ASSERT_EQ(back.world.blasts.size(), 2u) << yaml;
  EXPECT_EQ(back.world.blasts[1].heading, "W1");
  EXPECT_EQ(back.world.blasts[1].length, 3.5);
  EXPECT_EQ(back.world.route, s.world.route);
  Scenario empty;
  EXPECT_TRUE(loadParamsString<Scenario>(paramsToYaml(empty)).world.blasts.empty());
}
