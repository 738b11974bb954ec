#include "engine/core/json_text.hpp"

#include "engine/core/error.hpp"

namespace adit::core {

nlohmann::json parseJsonText(const std::string& text, const std::string& file) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(file, "byte " + std::to_string(e.byte), "not valid JSON");
  } catch (const nlohmann::json::exception& e) {
    // what() is "[json.exception.out_of_range.406] number overflow parsing '1e999'".
    const std::string what = e.what();
    const auto end = what.find("] ");
    throw Error(file, "", "not valid JSON (" + (end == std::string::npos ? what : what.substr(end + 2)) + ")");
  }
}

}  // namespace adit::core
