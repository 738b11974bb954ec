#pragma once
// What every fuzz target shares: scratch files (one folder per process, each file reused by
// every input) for readers that take a path, and the one rule of the harness: a reader either
// accepts the input or refuses it with core::Error naming the input; any other exception
// escapes (libFuzzer reports it as a crash), as do sanitizer reports.

#include <cstddef>
#include <cstdint>
#include <string>

#include "engine/core/error.hpp"

namespace adit::fuzz {

/// The path of `name` in this process's scratch folder (created on first use, removed at exit).
std::string scratchPath(const std::string& name);
/// Writes the input to scratchPath(name) and returns that path.
std::string writeScratch(const std::string& name, const std::uint8_t* data, std::size_t size);
std::string writeScratch(const std::string& name, const std::string& bytes);

/// Aborts (a finding) when a refusal does not name `source` (a path, or the name a reader of
/// text was given): an error must say which file it is about.
void checkNamesSource(const core::Error& e, const std::string& source);

/// Runs `read`; a core::Error naming `source` is a refusal and fine.
template <class F>
void acceptOrRefuse(const std::string& source, F&& read) {
  try {
    read();
  } catch (const core::Error& e) {
    checkNamesSource(e, source);
  }
}

}  // namespace adit::fuzz
