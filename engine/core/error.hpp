#pragma once
// The one error type of the engine. Every reader and every pipeline step reports bad
// input by throwing adit::core::Error, which names the file, the record inside it (a
// message index, a line, a key) and what was wrong, so that the CLI and the GUI can
// print one clear sentence.

#include <stdexcept>
#include <string>

namespace adit::core {

class Error : public std::runtime_error {
 public:
  /// file: path of the input ("" when not a file); record: where inside it ("" if the
  /// whole file); reason: what is wrong, as a sentence fragment.
  Error(std::string file, std::string record, std::string reason);

  const std::string& file() const { return file_; }
  const std::string& record() const { return record_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::string record_;
  std::string reason_;
};

/// A step that ran to its end and refused its result (a merge that would not align):
/// bad input as far as the caller is concerned, but the files that say why were written
/// and are kept.
class Refused : public Error {
 public:
  using Error::Error;
};

/// Thrown when a step stops because its Progress was cancelled; not an input error.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace adit::core
