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

YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw Error(source, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
}

std::string formatDouble(double v) {
  // Short form when it reads back exactly, else 17 significant digits.
  std::ostringstream shortForm;
  shortForm << v;
  if (std::stod(shortForm.str()) == v) return shortForm.str();
  std::ostringstream full;
  full.precision(17);
  full << v;
  return full.str();
}

}  // namespace

// Walks the visited struct and the YAML tree side by side. Each map level remembers
// which keys the struct asked for; whatever is left over is an unknown key.
struct YamlReader::Impl {
  struct Level {
    YAML::Node node;
    std::string path;
    std::set<std::string> used;
    bool checkUnknown = true;  // false for list levels (a sequence has no keys)
  };
  std::string source;
  std::vector<Level> stack;

  std::string path(const char* key) const {
    const std::string& p = stack.back().path;
    return p.empty() ? key : p + "." + key;
  }

  std::optional<YAML::Node> lookup(const char* key) {
    Level& l = stack.back();
    l.used.insert(key);
    // Iterate instead of operator[]: operator[] on a non-const node would insert.
    for (const auto& kv : l.node)
      if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;  // reportUnknown refuses other keys
    return std::nullopt;
  }

  [[noreturn]] void fail(const YAML::Node& n, const char* key, const std::string& reason) const {
    throw Error(source, lineOf(n), (key && *key ? "key '" + path(key) + "': " : std::string()) + reason);
  }

  template <class T>
  T scalar(const YAML::Node& n, const char* key, const char* what) const {
    if (!n.IsScalar()) fail(n, key, std::string("expected ") + what);
    try {
      return n.as<T>();
    } catch (const YAML::Exception&) {
      fail(n, key, std::string("expected ") + what + ", got '" + n.Scalar() + "'");
    }
  }

  void checkRange(const YAML::Node& n, const char* key, double v, const FieldInfo& info) const {
    if (!std::isfinite(v)) fail(n, key, "must be a finite number");
    if (v < info.min || v > info.max) {
      std::ostringstream ss;
      ss << "value " << v << " is outside the allowed range [" << info.min << ", " << info.max << "]";
      if (*info.unit) ss << " " << info.unit;
      fail(n, key, ss.str());
    }
  }

  std::vector<double> numbers(const YAML::Node& n, const char* key, const FieldInfo& info) const {
    if (!n.IsSequence()) fail(n, key, "expected a list of numbers");
    std::vector<double> v;
    for (const auto& e : n) {
      v.push_back(scalar<double>(e, key, "a number"));
      checkRange(e, key, v.back(), info);
    }
    return v;
  }

  void reportUnknown(const Level& l) const {
    if (!l.checkUnknown) return;
    for (const auto& kv : l.node) {
      if (!kv.first.IsScalar())  // "? [a, b]: ..." or "~: ...": YAML allows it, no field is named so
        throw Error(source, lineOf(kv.first),
                    std::string("a key that is not a name (a list, a mapping or null)") +
                        (l.path.empty() ? "" : " in '" + l.path + "'"));
      const std::string k = kv.first.Scalar();
      if (!l.used.count(k)) {
        const std::string full = l.path.empty() ? k : l.path + "." + k;
        throw Error(source, lineOf(kv.first), "unknown key '" + full + "'");
      }
    }
  }
};

YamlReader::YamlReader(Impl* impl) : impl_(impl) {}
YamlReader::~YamlReader() { delete impl_; }
YamlReader::YamlReader(YamlReader&& o) noexcept : impl_(o.impl_) { o.impl_ = nullptr; }

YamlReader YamlReader::fromFile(const std::string& path) { return fromString(readFile(path), path); }

YamlReader YamlReader::fromString(const std::string& yaml, const std::string& source) {
  auto* impl = new Impl;
  impl->source = source;
  YamlReader r(impl);  // owns impl from here on, also if parsing throws
  YAML::Node root = parseYaml(yaml, source);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
  if (!root.IsMap()) impl->fail(root, "", "the top level must be a mapping of key: value");
  impl->stack.push_back({root, "", {}, true});
  return r;
}

void YamlReader::field(const char* key, double& v, const FieldInfo& info) {
  if (auto n = impl_->lookup(key)) {
    v = impl_->scalar<double>(*n, key, "a number");
    impl_->checkRange(*n, key, v, info);
  }
}

void YamlReader::field(const char* key, int& v, const FieldInfo& info) {
  if (auto n = impl_->lookup(key)) {
    v = impl_->scalar<int>(*n, key, "an integer");
    impl_->checkRange(*n, key, v, info);
  }
}

void YamlReader::field(const char* key, bool& v, const FieldInfo&) {
  if (auto n = impl_->lookup(key)) v = impl_->scalar<bool>(*n, key, "true or false");
}

void YamlReader::field(const char* key, std::string& v, const FieldInfo& info) {
  if (auto n = impl_->lookup(key)) {
    v = impl_->scalar<std::string>(*n, key, "a string");
    if (info.choices) {
      std::set<std::string> allowed;
      std::stringstream ss(info.choices);
      for (std::string c; std::getline(ss, c, '|');) allowed.insert(c);
      if (!allowed.count(v)) impl_->fail(*n, key, "'" + v + "' is not one of " + std::string(info.choices));
    }
  }
}

void YamlReader::field(const char* key, std::vector<double>& v, const FieldInfo& info) {
  if (auto n = impl_->lookup(key)) v = impl_->numbers(*n, key, info);
}

void YamlReader::field(const char* key, std::vector<std::vector<double>>& v, const FieldInfo& info) {
  if (auto n = impl_->lookup(key)) {
    if (!n->IsSequence()) impl_->fail(*n, key, "expected a list of lists of numbers");
    v.clear();
    for (const auto& row : *n) v.push_back(impl_->numbers(row, key, info));
  }
}

void YamlReader::beginGroup(const char* key, const char*) {
  const std::optional<YAML::Node> n = impl_->lookup(key);
  if (n && !n->IsMap()) impl_->fail(*n, key, "expected a mapping");
  impl_->stack.push_back({n ? *n : YAML::Node(YAML::NodeType::Map), impl_->path(key), {}, true});
}

void YamlReader::endGroup() {
  impl_->reportUnknown(impl_->stack.back());
  impl_->stack.pop_back();
}

int YamlReader::beginList(const char* key) {
  const std::optional<YAML::Node> n = impl_->lookup(key);
  if (!n) return -1;
  if (!n->IsSequence() && !n->IsNull()) impl_->fail(*n, key, "expected a list");
  impl_->stack.push_back({*n, impl_->path(key), {}, false});
  return n->IsNull() ? 0 : static_cast<int>(n->size());
}

void YamlReader::beginItem(int i) {
  const Impl::Level& list = impl_->stack.back();
  const YAML::Node item = list.node[static_cast<std::size_t>(i)];
  const std::string path = list.path + "[" + std::to_string(i) + "]";
  if (!item.IsMap()) throw Error(impl_->source, lineOf(item), "key '" + path + "': expected a mapping");
  impl_->stack.push_back({item, path, {}, true});
}

void YamlReader::endItem() { endGroup(); }
void YamlReader::endList() { impl_->stack.pop_back(); }
void YamlReader::finish() { impl_->reportUnknown(impl_->stack.front()); }

// ---------------------------------------------------------------------------- writer

void YamlParamWriter::line(const char* key, const std::string& value, const FieldInfo& info) {
  std::string indent(static_cast<std::size_t>(depth_) * 2, ' ');
  if (item_start_) {
    indent.replace(indent.size() - 2, 2, "- ");
    item_start_ = false;
  }
  out_ += indent + key + ": " + value;
  std::string comment = info.help;
  if (*info.unit) comment += std::string(comment.empty() ? "" : " ") + "[" + info.unit + "]";
  if (info.choices) comment += std::string(comment.empty() ? "" : " ") + "(" + info.choices + ")";
  if (!comment.empty()) out_ += "  # " + comment;
  out_ += "\n";
}

namespace {
std::string flowList(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatDouble(v[i]);
  return s + "]";
}
}  // namespace

void YamlParamWriter::field(const char* key, double& v, const FieldInfo& info) { line(key, formatDouble(v), info); }
void YamlParamWriter::field(const char* key, int& v, const FieldInfo& info) { line(key, std::to_string(v), info); }
void YamlParamWriter::field(const char* key, bool& v, const FieldInfo& info) { line(key, v ? "true" : "false", info); }
void YamlParamWriter::field(const char* key, std::string& v, const FieldInfo& info) {
  YAML::Emitter e;
  e << v;
  line(key, e.c_str(), info);
}
void YamlParamWriter::field(const char* key, std::vector<double>& v, const FieldInfo& info) {
  line(key, flowList(v), info);
}
void YamlParamWriter::field(const char* key, std::vector<std::vector<double>>& v, const FieldInfo& info) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + flowList(v[i]);
  line(key, s + "]", info);
}
void YamlParamWriter::beginGroup(const char* key, const char* help) {
  line(key, "", FieldInfo{"", help});
  // line() wrote "key: " with a trailing blank; a group header reads "key:".
  const auto pos = out_.rfind(std::string(key) + ": ");
  out_.erase(pos + std::string(key).size() + 1, 1);
  ++depth_;
}
void YamlParamWriter::endGroup() { --depth_; }
void YamlParamWriter::beginList(const char* key) { beginGroup(key, ""); }
void YamlParamWriter::emptyList(const char* key) { line(key, "[]", FieldInfo{}); }
void YamlParamWriter::beginItem() {
  item_start_ = true;
  ++depth_;
}
void YamlParamWriter::endItem() { --depth_; }
void YamlParamWriter::endList() { --depth_; }

}  // namespace adit::core
