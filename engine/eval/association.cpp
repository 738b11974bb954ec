#include "engine/eval/association.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/core/error.hpp"

namespace adit::eval {
namespace {

std::string span(const std::vector<std::int64_t>& ns) {
  return fmt::format("{:.3f} .. {:.3f} s", static_cast<double>(ns.front()) * 1e-9,
                     static_cast<double>(ns.back()) * 1e-9);
}

std::int64_t absDiff(std::int64_t a, std::int64_t b) { return a > b ? a - b : b - a; }

}  // namespace

Association associate(const core::Trajectory& ref, const core::Trajectory& est, const AssociationParams& params,
                      const std::string& ref_name, const std::string& est_name) {
  if (ref.empty()) throw core::Error(ref_name, "", "the reference trajectory has no poses");
  if (est.empty()) throw core::Error(est_name, "", "the estimated trajectory has no poses");
  const std::int64_t offset = std::llround(params.offset * 1e9);
  const std::int64_t max_diff = std::llround(params.max_diff * 1e9);
  std::vector<std::int64_t> r, e;
  r.reserve(ref.size());
  e.reserve(est.size());
  for (const auto& p : ref.poses()) r.push_back(p.stamp.ns);
  for (const auto& p : est.poses()) e.push_back(p.stamp.ns + offset);

  if (e.back() < r.front() - max_diff || e.front() > r.back() + max_diff)
    throw core::Error(est_name, "",
                      "does not overlap in time with " + ref_name + ": the estimate spans " + span(e) +
                          (offset ? " (after the offset)" : "") + ", the reference spans " + span(r));

  // evo: the shorter trajectory's stamps look for their nearest partner in the longer one.
  const bool est_longer = e.size() > r.size();
  const std::vector<std::int64_t>& a = est_longer ? r : e;
  const std::vector<std::int64_t>& b = est_longer ? e : r;
  std::vector<std::size_t> ia, ib;
  std::vector<std::int64_t> diffs;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto it = std::lower_bound(b.begin(), b.end(), a[i]);
    std::size_t j = static_cast<std::size_t>(it - b.begin());
    if (j == b.size() || (j > 0 && absDiff(b[j - 1], a[i]) <= absDiff(b[j], a[i]))) --j;
    const std::int64_t d = absDiff(b[j], a[i]);
    if (d > max_diff) continue;
    if (!ib.empty() && ib.back() == j) {  // one-to-one: the closer pair stays
      if (d < diffs.back()) {
        ia.back() = i;
        diffs.back() = d;
      }
      continue;
    }
    ia.push_back(i);
    ib.push_back(j);
    diffs.push_back(d);
  }

  Association out;
  out.ref_index = est_longer ? ia : ib;
  out.est_index = est_longer ? ib : ia;
  if (out.size() < static_cast<std::size_t>(std::max(params.min_pairs, 1))) {
    throw core::Error(est_name, "",
                      fmt::format("only {} of its poses match a reference stamp within {:g} s (at least {} needed); ",
                                  out.size(), params.max_diff, std::max(params.min_pairs, 1)) +
                          "the estimate spans " + span(e) + ", the reference " + ref_name + " spans " + span(r));
  }
  return out;
}

}  // namespace adit::eval
