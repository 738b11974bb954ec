#include "engine/merge/map_merger.hpp"

#include <fmt/format.h>

#include <chrono>

#include "engine/core/error.hpp"

namespace adit::merge {
namespace {

void checkMap(const core::GridMap& m, const std::string& name) {
  if (m.width <= 0 || m.height <= 0 || m.cells.size() != static_cast<std::size_t>(m.width) * m.height)
    throw core::Error(name, "", "is an empty or inconsistent map");
  if (!(m.resolution > 0)) throw core::Error(name, "resolution", "must be positive");
}

}  // namespace

MergeResult MapMerger::merge(const core::GridMap& a, const core::GridMap& b, const core::Pose2& initial,
                             const std::string& aName, const std::string& bName, core::Progress* progress,
                             bool evenIfRefused) const {
  const auto t0 = std::chrono::steady_clock::now();
  checkMap(a, aName);
  checkMap(b, bName);
  const CellClassifier cls(p_.cells);
  MergeResult r;
  if (const std::string note = resolutionNote(a.resolution, b.resolution); !note.empty()) r.notes.push_back(note);
  if (progress) progress->begin("aligning the update map", 4, "steps");
  r.alignment = alignMaps(a, b, initial, p_.align, cls, aName, bName);
  if (progress) progress->advance();
  if (r.alignment.refused) {
    r.refused = true;
    r.reason = r.alignment.reason;
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!evenIfRefused) return r;
  }
  if (progress) progress->throwIfCancelled();
  if (progress) progress->setMessage("re-gridding and cleaning");
  r.frame = unionFrame(a, b, r.alignment.a_from_b, aName);
  knownBounds(b, r.alignment.a_from_b, cls, r.update_box[0], r.update_box[1], r.update_box[2], r.update_box[3]);
  const core::GridMap aOn = placeOnFrame(a, r.frame);
  r.b_on_frame = resample(b, r.alignment.a_from_b, r.frame, cls);
  r.clean = cleanMap(r.b_on_frame, p_.clean, cls);
  if (progress) progress->advance();
  if (progress) progress->setMessage("merging");
  r.c = mergeMaps(aOn, r.b_on_frame, cls, &r.merge);
  r.c.beam_placement = a.beam_placement;  // the update joins the current map: localized as it is
  if (progress) progress->advance();
  if (progress) progress->setMessage("outlining the change");
  r.diff = diffMaps(aOn, r.b_on_frame, p_.diff, cls);
  if (progress) progress->advance();
  if (r.refused) {
    // refused by the alignment already; merged because asked to
  } else if (r.diff.overlap_agree + r.diff.overlap_disagree == 0) {
    r.refused = true;
    r.reason = "A and B share no known cells outside the change: nothing confirms the alignment";
  } else if (r.diff.wall_omega < p_.align.min_wall_omega) {
    r.refused = true;
    r.reason = fmt::format(
        "A's and B's walls agree on only {:.3f} of their overlap outside the change (wall omega; {:.3f} "
        "required; omega of all cells {:.4f}): a bad alignment, not a blast",
        r.diff.wall_omega, p_.align.min_wall_omega, r.diff.overlap_omega);
  }
  if (r.refused && !evenIfRefused) r.c = core::GridMap();
  if (progress) progress->finish();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace adit::merge
