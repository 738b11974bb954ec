#include "engine/core/error.hpp"

namespace adit::core {
namespace {

std::string compose(const std::string& file, const std::string& record, const std::string& reason) {
  std::string out;
  if (!file.empty()) out += file;
  if (!record.empty()) out += (out.empty() ? "" : ": ") + record;
  out += (out.empty() ? "" : ": ") + reason;
  return out;
}

}  // namespace

Error::Error(std::string file, std::string record, std::string reason)
    : std::runtime_error(compose(file, record, reason)),
      file_(std::move(file)),
      record_(std::move(record)),
      reason_(std::move(reason)) {}

}  // namespace adit::core
