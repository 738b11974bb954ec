#include "engine/bundle/manifest_fields.hpp"

#include <limits>

#include "engine/core/error.hpp"

namespace adit::bundle {

using nlohmann::json;

const json* ManifestFields::find(const json& o, const std::string& path, const char* key) const {
  if (!o.is_object()) {
    const std::string where = path.empty() ? member_ : member_ + ": " + path.substr(0, path.size() - 1);
    throw core::Error(file_, where, std::string("expected an object, found ") + o.type_name());
  }
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

void ManifestFields::wrong(const std::string& path, const char* key, const char* expected, const json& found) const {
  throw core::Error(
      file_, member_ + ": " + path + key,
      std::string("expected ") + expected + ", found " + (found.is_number() ? found.dump() : found.type_name()));
}

std::string ManifestFields::text(const json& o, const std::string& path, const char* key,
                                 const std::string& fallback) const {
  const json* v = find(o, path, key);
  if (!v) return fallback;
  if (!v->is_string()) wrong(path, key, "text", *v);
  return v->get<std::string>();
}

bool ManifestFields::flag(const json& o, const std::string& path, const char* key) const {
  const json* v = find(o, path, key);
  if (!v) return false;
  if (!v->is_boolean()) wrong(path, key, "true or false", *v);
  return v->get<bool>();
}

int ManifestFields::integer(const json& o, const std::string& path, const char* key) const {
  const json* v = find(o, path, key);
  if (!v) return 0;
  if (!v->is_number_integer() || v->get<std::int64_t>() < std::numeric_limits<int>::min() ||
      (v->is_number_unsigned() ? v->get<std::uint64_t>() > std::numeric_limits<int>::max()
                               : v->get<std::int64_t>() > std::numeric_limits<int>::max()))
    wrong(path, key, "an integer", *v);
  return v->get<int>();
}

std::uint64_t ManifestFields::size(const json& o, const std::string& path, const char* key) const {
  const json* v = find(o, path, key);
  if (!v) return 0;
  if (!v->is_number_unsigned()) wrong(path, key, "a size in bytes", *v);
  return v->get<std::uint64_t>();
}

double ManifestFields::number(const json& o, const std::string& path, const char* key) const {
  const json* v = find(o, path, key);
  if (!v) return 0;
  if (!v->is_number()) wrong(path, key, "a number", *v);
  return v->get<double>();
}

const json* ManifestFields::object(const json& o, const std::string& path, const char* key) const {
  const json* v = find(o, path, key);
  if (v && !v->is_object()) wrong(path, key, "an object", *v);
  return v;
}

const json* ManifestFields::array(const json& o, const std::string& path, const char* key) const {
  const json* v = find(o, path, key);
  if (v && !v->is_array()) wrong(path, key, "a list", *v);
  return v;
}

}  // namespace adit::bundle
