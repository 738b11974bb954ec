// Edits change only what they name and fix their findings; a review is signed only when
// nothing blocking is open, for the hash it reviewed, and survives its JSON.
#include <gtest/gtest.h>

#include "engine/review/edits.hpp"
#include "engine/review/findings.hpp"
#include "engine/review/review.hpp"
#include "tests/support/error_text.hpp"

using namespace adit;

namespace {

core::GridMap roadway() {
  core::GridMap m(200, 100, 0.05, core::Pose2(0, 0, 0));
  for (int y = 20; y <= 81; ++y)
    for (int x = 0; x < 200; ++x) m.at(x, y) = (y <= 21 || y >= 80) ? 100 : 0;
  return m;
}

review::Review reviewOf(const core::GridMap& m) {
  review::ReviewInput in;
  in.map = &m;
  review::Review r;
  r.map_id = "zone", r.version = "v0002", r.map_sha256 = "abc", r.created = "2026-12-18T08:00:00Z";
  r.findings = review::findFindings(in);
  return r;
}

}  // namespace

TEST(Edits, EraseWallAndFillChangeOnlyTheirCells) {
  const core::GridMap m = roadway();
  const auto edits = review::readEdits(R"({"edits": [
      {"op": "wall", "polyline": [[2, 1], [2, 4]], "width": 0.1, "fixes": ["F009"], "note": "a door frame"},
      {"op": "erase", "polygon": [[8, 0.9], [9, 0.9], [9, 1.2], [8, 1.2]]},
      {"op": "fill_unknown", "polygon": [[0, 4.2], [1, 4.2], [1, 4.8], [0, 4.8]], "value": "occupied"}]})",
                                       "edits.json");
  ASSERT_EQ(edits.size(), 3u);
  EXPECT_EQ(edits[0].fixes, std::vector<std::string>{"F009"});
  std::vector<std::size_t> changed;
  const core::GridMap e = review::applyEdits(m, edits, &changed);
  EXPECT_EQ(e.at(40, 50), 100);      // the new wall at x = 2 m
  EXPECT_EQ(e.at(170, 21), 0);       // the erased part of the lower wall
  EXPECT_EQ(e.at(10, 90), 100);      // unknown filled as rock
  EXPECT_EQ(e.at(10, 82 - 2), 100);  // the wall it touches is unchanged
  ASSERT_EQ(changed.size(), 3u);
  EXPECT_GT(changed[0], 50u);
  EXPECT_EQ(m.at(40, 50), 0);  // the reviewed map is not changed
  // A fill only touches unknown cells: the free roadway under the polygon stays free.
  const auto fillFree = review::readEdits(
      R"({"edits": [{"op": "fill_unknown", "polygon": [[0, 0.5], [1, 0.5], [1, 2], [0, 2]], "value": "free"}]})",
      "f.json");
  const core::GridMap g = review::applyEdits(m, fillFree);
  EXPECT_EQ(g.at(10, 15), 0);
  EXPECT_EQ(g.at(10, 21), 100);
}

TEST(Edits, AnEditedMapKeepsHowItsBeamsWerePlaced) {
  core::GridMap m = roadway();
  m.beam_placement = "flat";
  const auto erase =
      review::readEdits(R"({"edits": [{"op": "erase", "polygon": [[8, 0.9], [9, 0.9], [9, 1.2]]}]})", "e.json");
  EXPECT_EQ(review::applyEdits(m, erase).beam_placement, "flat");
}

TEST(Edits, ABrushStrokeChangesTheCellsWithinHalfItsSizeOfTheStrokeAndSurvivesItsJson) {
  const core::GridMap m = roadway();
  // A 0.3 m eraser dragged along the lower wall from x = 3 to 4 m, and a dab of unknown-fill.
  const auto edits = review::readEdits(R"({"edits": [
      {"op": "erase", "polyline": [[3, 1.05], [4, 1.05]], "width": 0.3},
      {"op": "fill_unknown", "polyline": [[6, 4.6]], "width": 0.4, "value": "occupied"}]})",
                                       "b.json");
  ASSERT_EQ(edits.size(), 2u);
  EXPECT_TRUE(edits[0].stroke);
  const core::GridMap e = review::applyEdits(m, edits);
  EXPECT_EQ(e.at(70, 21), 0);     // on the stroke
  EXPECT_EQ(e.at(58, 21), 0);     // its round start cap (2.9 m), within 0.15 m of the start
  EXPECT_EQ(e.at(55, 21), 100);   // 0.25 m before the start: untouched
  EXPECT_EQ(e.at(90, 21), 100);   // past its end
  EXPECT_EQ(e.at(120, 92), 100);  // the dab (6 m, 4.6 m) filled unknown as rock
  EXPECT_EQ(e.at(120, 97), -1);   // 0.25 m from it: still unknown
  // Written back, the stroke reads as the same stroke.
  const auto again = review::readEdits(review::editsJson(edits), "again.json");
  ASSERT_EQ(again.size(), 2u);
  EXPECT_TRUE(again[0].stroke);
  EXPECT_DOUBLE_EQ(again[1].width, 0.4);
  EXPECT_EQ(again[1].points.size(), 1u);
  EXPECT_EQ(test::errorOf([] {
              review::readEdits(R"({"edits": [{"op": "erase", "polyline": [[0, 0]], "width": "big"}]})", "e.json");
            }),
            "e.json: edits[0].width: expected 0 < width < 10 m");
}

TEST(Edits, ABadEditFileNamesTheEditAndWhatIsWrong) {
  EXPECT_EQ(test::errorOf([] { review::readEdits(R"({"edits": [{"op": "paint"}]})", "e.json"); }),
            "e.json: edits[0].op: 'paint' is not an edit (erase, wall or fill_unknown)");
  EXPECT_EQ(test::errorOf(
                [] { review::readEdits(R"({"edits": [{"op": "erase", "polygon": [[0, 0], [1, 1]]}]})", "e.json"); }),
            "e.json: edits[0].polygon: a polygon needs at least 3 points");
  EXPECT_EQ(test::errorOf([] {
              review::readEdits(
                  R"({"edits": [{"op": "fill_unknown", "polygon": [[0,0],[1,0],[1,1]], "value": "grey"}]})", "e.json");
            }),
            "e.json: edits[0].value: expected free or occupied");
  EXPECT_EQ(test::errorOf([] { review::readEdits("[1, 2", "e.json"); }).rfind("e.json: byte", 0), 0u);
}

TEST(Edits, AnEraseFixesTheSpeckleItCovers) {
  core::GridMap m = roadway();
  m.at(50, 50) = 100;
  ASSERT_EQ(reviewOf(m).findings.size(), 1u);
  const auto edits = review::readEdits(
      R"({"edits": [{"op": "erase", "polygon": [[2.3, 2.3], [2.8, 2.3], [2.8, 2.8], [2.3, 2.8]]}]})", "e.json");
  EXPECT_TRUE(reviewOf(review::applyEdits(m, edits)).findings.empty());
}

TEST(Review, ItCannotBeSignedWhileABlockingFindingIsOpen) {
  core::GridMap m = roadway();
  for (int x = 60; x < 140; ++x) m.at(x, 70) = m.at(x, 71) = 100;  // a double wall: blocking
  m.at(30, 40) = 100;                                              // speckle: a warning
  review::Review r = reviewOf(m);
  ASSERT_EQ(r.openBlocking().size(), 1u);
  EXPECT_EQ(r.state(), "open");
  const review::SignOff s{"A. Engineer", "mine surveyor", "", "checked against the survey", ""};
  const std::string msg = test::errorOf([&] { review::sign(r, s, "abc"); });
  EXPECT_NE(msg.find("cannot be signed while blocking findings are open: F001 (double_wall)"), std::string::npos)
      << msg;
  review::setStatus(r, "F001", "accepted", "a steel set beside the wall");
  EXPECT_EQ(r.state(), "ready");  // the speckle is open, but not blocking
  EXPECT_NE(test::errorOf([&] { review::sign(r, s, "another hash"); }).find("the map changed"), std::string::npos);
  review::sign(r, s, "abc");
  EXPECT_EQ(r.state(), "signed");
  EXPECT_EQ(r.signoff->map_sha256, "abc");
  EXPECT_FALSE(r.signoff->time.empty());
  EXPECT_NE(test::errorOf([&] { review::setStatus(r, "F002", "fixed", ""); }).find("is signed"), std::string::npos);
  EXPECT_NE(test::errorOf([&] { review::sign(r, s, "abc"); }).find("signed already"), std::string::npos);
}

TEST(Review, UnknownFindingsOrStatusesAreNamed) {
  review::Review r = reviewOf(roadway());
  EXPECT_NE(test::errorOf([&] { review::setStatus(r, "F042", "accepted", ""); }).find("finding F042: no such finding"),
            std::string::npos);
  core::GridMap m = roadway();
  m.at(30, 40) = 100;
  r = reviewOf(m);
  EXPECT_NE(test::errorOf([&] { review::setStatus(r, "F001", "maybe", ""); }).find("'maybe' is not a status"),
            std::string::npos);
  // Noted: left as it is, which needs a note saying why; then it is no longer open.
  EXPECT_EQ(test::errorOf([&] { review::setStatus(r, "F001", "noted", ""); }),
            "finding F001: a finding is noted with a note saying what was seen");
  review::setStatus(r, "F001", "noted", "a pipe rack on the wall");
  EXPECT_EQ(r.findings[0].status, "noted");
  EXPECT_NE(r.state(), "open");
}

TEST(Review, TheJsonHoldsEverythingAndAMarkdownTableListsTheFindings) {
  core::GridMap m = roadway();
  m.at(30, 40) = 100;
  for (int x = 60; x < 140; ++x) m.at(x, 70) = m.at(x, 71) = 100;
  review::Review r = reviewOf(m);
  review::setStatus(r, "F002", "fixed", "erased | by edit");
  review::setStatus(r, "F001", "accepted", "a steel set");
  review::sign(r, {"A. Engineer", "surveyor", "2026-12-18T09:00:00Z", "fit for operation", ""}, "abc");
  const review::Review back = review::reviewFromJson(review::reviewJson(r), "project.json: reviews[0]");
  EXPECT_EQ(review::reviewJson(back), review::reviewJson(r));
  EXPECT_EQ(back.findings.at(1).note, "erased | by edit");
  EXPECT_EQ(back.signoff->statement, "fit for operation");
  const std::string md = review::reviewMarkdown(back);
  EXPECT_NE(md.find("| F002 | speckle | warning |"), std::string::npos) << md;
  EXPECT_NE(md.find("erased \\| by edit"), std::string::npos) << md;
  EXPECT_NE(md.find("A. Engineer (surveyor), 2026-12-18T09:00:00Z: fit for operation"), std::string::npos) << md;
  EXPECT_NE(test::errorOf([] {
              review::reviewFromJson(R"({"format": "adit-review", "format_version": 9})", "r.json");
            }).find("format version 9 is not supported"),
            std::string::npos);
}
