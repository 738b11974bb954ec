#include "engine/core/params.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include "engine/core/atomic_file.hpp"
#include "engine/core/error.hpp"

namespace adit::core {
namespace {

std::string lineOf(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? "line " + std::to_string(m.line + 1) : "";
}

// Walks the visited struct and the YAML tree side by side. Each map level remembers
// which keys the struct asked for; whatever is left over is an unknown key.
class Reader : public ParamVisitor {
 public:
  Reader(YAML::Node root, std::string source) : source_(std::move(source)) {
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) fail(root, "", "the top level must be a mapping of key: value");
    stack_.push_back({root, "", {}});
  }

  void field(const char* key, double& v, const FieldInfo& info) override {
    if (auto n = lookup(key)) {
      v = scalar<double>(*n, key, "a number");
      checkRange(*n, key, v, info);
    }
  }
  void field(const char* key, int& v, const FieldInfo& info) override {
    if (auto n = lookup(key)) {
      v = scalar<int>(*n, key, "an integer");
      checkRange(*n, key, v, info);
    }
  }
  void field(const char* key, bool& v, const FieldInfo&) override {
    if (auto n = lookup(key)) v = scalar<bool>(*n, key, "true or false");
  }
  void field(const char* key, std::string& v, const FieldInfo& info) override {
    if (auto n = lookup(key)) {
      v = scalar<std::string>(*n, key, "a string");
      if (info.choices) {
        std::set<std::string> allowed;
        std::stringstream ss(info.choices);
        for (std::string c; std::getline(ss, c, '|');) allowed.insert(c);
        if (!allowed.count(v)) fail(*n, key, "'" + v + "' is not one of " + std::string(info.choices));
      }
    }
  }
  void field(const char* key, std::vector<double>& v, const FieldInfo& info) override {
    if (auto n = lookup(key)) {
      if (!n->IsSequence()) fail(*n, key, "expected a list of numbers");
      v.clear();
      for (const auto& e : *n) {
        v.push_back(scalar<double>(e, key, "a number"));
        checkRange(e, key, v.back(), info);
      }
    }
  }
  void beginGroup(const char* key, const char*) override {
    const std::optional<YAML::Node> n = lookup(key);
    if (n && !n->IsMap()) fail(*n, key, "expected a mapping");
    stack_.push_back({n ? *n : YAML::Node(YAML::NodeType::Map), path(key), {}});
  }
  void endGroup() override {
    reportUnknown(stack_.back());
    stack_.pop_back();
  }

  void finish() { reportUnknown(stack_.front()); }

 private:
  struct Level {
    YAML::Node node;
    std::string path;
    std::set<std::string> used;
  };

  std::string path(const char* key) const {
    const std::string& p = stack_.back().path;
    return p.empty() ? key : p + "." + key;
  }

  std::optional<YAML::Node> lookup(const char* key) {
    Level& l = stack_.back();
    l.used.insert(key);
    // Iterate instead of operator[]: operator[] on a non-const node would insert.
    for (const auto& kv : l.node)
      if (kv.first.as<std::string>() == key) return kv.second;
    return std::nullopt;
  }

  template <class T>
  T scalar(const YAML::Node& n, const char* key, const char* what) {
    if (!n.IsScalar()) fail(n, key, std::string("expected ") + what);
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, key, std::string("expected ") + what + ", got '" + n.Scalar() + "'");
    }
  }

  void checkRange(const YAML::Node& n, const char* key, double v, const FieldInfo& info) {
    if (!std::isfinite(v)) fail(n, key, "must be a finite number");
    if (v < info.min || v > info.max) {
      std::ostringstream ss;
      ss << "value " << v << " is outside the allowed range [" << info.min << ", " << info.max << "]";
      if (*info.unit) ss << " " << info.unit;
      fail(n, key, ss.str());
    }
  }

  void reportUnknown(const Level& l) {
    for (const auto& kv : l.node) {
      const std::string k = kv.first.as<std::string>();
      if (!l.used.count(k)) {
        const std::string full = l.path.empty() ? k : l.path + "." + k;
        throw Error(source_, lineOf(kv.first), "unknown key '" + full + "'");
      }
    }
  }

  [[noreturn]] void fail(const YAML::Node& n, const char* key, const std::string& reason) {
    const std::string rec = lineOf(n);
    throw Error(source_, rec, (key && *key ? "key '" + path(key) + "': " : std::string()) + reason);
  }

  std::string source_;
  std::vector<Level> stack_;
};

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(source, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

std::string formatDouble(double v) {
  std::ostringstream ss;
  ss.precision(17);
  ss << v;
  std::string s = ss.str();
  // Round-trip exact, but prefer the short form when it is also exact.
  std::ostringstream shortForm;
  shortForm << v;
  if (std::stod(shortForm.str()) == v) s = shortForm.str();
  return s;
}

}  // namespace

struct YamlParamLoader::Impl {
  Reader reader;
};

YamlParamLoader::YamlParamLoader(Impl* impl) : impl_(impl) {}
YamlParamLoader::~YamlParamLoader() { delete impl_; }
YamlParamLoader::YamlParamLoader(YamlParamLoader&& o) noexcept : impl_(o.impl_) { o.impl_ = nullptr; }

YamlParamLoader YamlParamLoader::fromFile(const std::string& path) { return fromString(readFile(path), path); }

YamlParamLoader YamlParamLoader::fromString(const std::string& yaml, const std::string& source) {
  return YamlParamLoader(new Impl{Reader(parseYaml(yaml, source), source)});
}

ParamVisitor& YamlParamLoader::visitor() { return impl_->reader; }
void YamlParamLoader::finish() { impl_->reader.finish(); }

void YamlParamWriter::line(const char* key, const std::string& value, const FieldInfo& info) {
  out_ += std::string(static_cast<std::size_t>(depth_) * 2, ' ') + key + ": " + value;
  std::string comment = info.help;
  if (*info.unit) comment += std::string(comment.empty() ? "" : " ") + "[" + info.unit + "]";
  if (info.choices) comment += std::string(comment.empty() ? "" : " ") + "(" + info.choices + ")";
  if (!comment.empty()) out_ += "  # " + comment;
  out_ += "\n";
}

void YamlParamWriter::field(const char* key, double& v, const FieldInfo& info) { line(key, formatDouble(v), info); }
void YamlParamWriter::field(const char* key, int& v, const FieldInfo& info) { line(key, std::to_string(v), info); }
void YamlParamWriter::field(const char* key, bool& v, const FieldInfo& info) { line(key, v ? "true" : "false", info); }
void YamlParamWriter::field(const char* key, std::string& v, const FieldInfo& info) {
  YAML::Emitter e;
  e << v;
  line(key, e.c_str(), info);
}
void YamlParamWriter::field(const char* key, std::vector<double>& v, const FieldInfo& info) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatDouble(v[i]);
  line(key, s + "]", info);
}
void YamlParamWriter::beginGroup(const char* key, const char* help) {
  out_ += std::string(static_cast<std::size_t>(depth_) * 2, ' ') + key + ":";
  if (*help) out_ += std::string("  # ") + help;
  out_ += "\n";
  ++depth_;
}
void YamlParamWriter::endGroup() { --depth_; }

}  // namespace adit::core
