#pragma once
// Internal to engine/bundle: typed reads of a bundle's JSON members (manifest.json,
// manifest.sig). An absent key gives the fallback; a value of another type, or a path through
// something that is not an object, is a core::Error naming the bundle, the member and the key
// ("zone.aditbundle: manifest.json: map.width: expected an integer, found string"), never one
// of nlohmann's exceptions.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

namespace adit::bundle {

class ManifestFields {
 public:
  ManifestFields(std::string file, std::string member) : file_(std::move(file)), member_(std::move(member)) {}

  /// `path` names `o` in messages: "" for the document, "map." for the map object.
  std::string text(const nlohmann::json& o, const std::string& path, const char* key,
                   const std::string& fallback = "") const;
  bool flag(const nlohmann::json& o, const std::string& path, const char* key) const;           ///< false when absent
  int integer(const nlohmann::json& o, const std::string& path, const char* key) const;         ///< 0 when absent
  std::uint64_t size(const nlohmann::json& o, const std::string& path, const char* key) const;  ///< 0 when absent
  double number(const nlohmann::json& o, const std::string& path, const char* key) const;       ///< 0 when absent
  /// The object or array under `key`, nullptr when absent.
  const nlohmann::json* object(const nlohmann::json& o, const std::string& path, const char* key) const;
  const nlohmann::json* array(const nlohmann::json& o, const std::string& path, const char* key) const;

 private:
  const nlohmann::json* find(const nlohmann::json& o, const std::string& path, const char* key) const;
  [[noreturn]] void wrong(const std::string& path, const char* key, const char* expected,
                          const nlohmann::json& found) const;

  std::string file_, member_;
};

}  // namespace adit::bundle
