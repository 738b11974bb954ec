// bundle::readZoneSet on damaged text: a core::Error naming the file, never an exception of
// nlohmann's (the class of failure adit_fuzz_review found in the review reader).
#include <gtest/gtest.h>

#include "engine/bundle/zones.hpp"
#include "tests/support/error_text.hpp"

using adit::test::errorOf;

TEST(ZonesRead, ANumberNoDoubleHoldsIsRefusedNamingTheFile) {
  EXPECT_EQ(errorOf([] {
              adit::bundle::readZoneSet(R"({"zones": [{"id": "K1", "type": "keepout", "polygon": [[0, 1e999]]}]})",
                                        "zones.json");
            }),
            "zones.json: not valid JSON (number overflow parsing '1e999')");
}

TEST(ZonesRead, BadSyntaxStillNamesTheByte) {
  EXPECT_EQ(errorOf([] { adit::bundle::readZoneSet("{\"zones\": [", "zones.json"); }),
            "zones.json: byte 12: not valid JSON");
}
