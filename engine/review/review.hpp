#pragma once
// A review of one map version: its automatic findings with what the engineer decided
// about each, the edits applied on the way (each application made a new version), and the
// sign-off (name, role, time, statement, the version's hash). A review cannot be signed
// while a finding of severity "blocking" is open. JSON (in project.json) and Markdown.

#include <optional>
#include <string>
#include <vector>

#include "engine/review/finding.hpp"

namespace adit::review {

struct SignOff {
  std::string name, role, time, statement;
  std::string map_sha256;  ///< the version signed for: a changed map is not signed
};

struct Review {
  std::string map_id, version;  ///< "zone", "v0002"
  std::string map_sha256;       ///< the version's content hash when reviewed
  std::string created;          ///< UTC
  std::string findings_run;     ///< the project run that found them ("" when none)
  std::vector<Finding> findings;
  std::optional<SignOff> signoff;

  const Finding* finding(const std::string& id) const;
  /// The open findings of severity blocking.
  std::vector<const Finding*> openBlocking() const;
  /// open (findings open), ready (nothing blocking open), signed.
  std::string state() const;
};

/// Sets a finding's status and note. Throws core::Error naming the finding for an unknown id
/// or status, and for a signed review (its findings are what was signed).
void setStatus(Review& r, const std::string& id, const std::string& status, const std::string& note);

/// Signs the review. Throws core::Error listing the open blocking findings, for an empty
/// name or statement, for a review signed already, and when `mapSha256` is not the
/// reviewed version's.
void sign(Review& r, SignOff s, const std::string& mapSha256);

/// JSON object text; and back (throws core::Error naming `where` and the key).
std::string reviewJson(const Review& r);
Review reviewFromJson(const std::string& json, const std::string& where);

/// The findings table and the sign-off, for people.
std::string reviewMarkdown(const Review& r);

}  // namespace adit::review
