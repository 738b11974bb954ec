// Parameter YAML whose keys are not names (YAML allows a list, a mapping or null as a key):
// refused with the file, the line and where, never yaml-cpp's TypedBadConversion (what the
// fuzz target adit_fuzz_scenario found: "? legs:" inside a scenario's mission).
#include <gtest/gtest.h>

#include "engine/core/params.hpp"
#include "tests/support/error_text.hpp"

using adit::test::errorOf;

namespace {

struct Mission {
  double speed = 1;
  template <class V>
  void visit(V& v) {
    v.field("speed", speed, {"m/s", "speed"});
  }
};

struct Vehicle {
  Mission mission;
  template <class V>
  void visit(V& v) {
    adit::core::visitGroup(v, "mission", mission);
  }
};

}  // namespace

TEST(ParamsKeys, AMappingAsAKeyIsRefusedNamingTheLineAndTheGroup) {
  EXPECT_EQ(errorOf([] { adit::core::loadParamsString<Vehicle>("mission:\n  speed: 2\n  ? legs:\n", "lhd.yaml"); }),
            "lhd.yaml: line 3: a key that is not a name (a list, a mapping or null) in 'mission'");
}

TEST(ParamsKeys, AListAsAKeyIsRefusedNamingTheLine) {
  EXPECT_EQ(errorOf([] { adit::core::loadParamsString<Vehicle>("? [a, b]\n: 1\n", "lhd.yaml"); }),
            "lhd.yaml: line 1: a key that is not a name (a list, a mapping or null)");
}
