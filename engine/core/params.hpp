#pragma once
// Parameters: every step's parameters are a plain aggregate with defaults that lists
// its fields once, in a visit() member:
//
//   struct GridParams {
//     double resolution = 0.05;
//     int max_beams = 360;
//     template <class V> void visit(V& v) {
//       v.field("resolution", resolution, {"m", "cell size", 0.005, 1.0});
//       v.field("max_beams", max_beams, {"", "beams used per scan", 1, 10000});
//     }
//   };
//
// The same list drives YAML loading (unknown keys rejected with their name and line,
// ranges checked), YAML saving, and the GUI's parameter panel. Nested structs are
// visited with visitGroup(v, "name", sub, "help"); lists of structs (waypoints of a
// route, blasts of a scenario) with visitList(v, "name", items): the YAML reader and
// writer handle them, other visitors skip them.

#include <limits>
#include <string>
#include <vector>

namespace adit::core {

struct FieldInfo {
  const char* unit = "";  ///< "m", "rad", "s", "" for dimensionless
  const char* help = "";
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  const char* choices = nullptr;  ///< for strings: allowed values separated by '|'
};

/// The parameters of a step that has none.
struct NoParams {
  template <class V>
  void visit(V&) {}
};

/// Implemented by the YAML reader/writer and by the GUI's parameter panel.
class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual void field(const char* key, double& v, const FieldInfo& info) = 0;
  virtual void field(const char* key, int& v, const FieldInfo& info) = 0;
  virtual void field(const char* key, bool& v, const FieldInfo& info) = 0;
  virtual void field(const char* key, std::string& v, const FieldInfo& info) = 0;
  virtual void field(const char* key, std::vector<double>& v, const FieldInfo& info) = 0;
  /// A list of points / rows, e.g. waypoints [[x, y], ...].
  virtual void field(const char* key, std::vector<std::vector<double>>& v, const FieldInfo& info) = 0;
  virtual void beginGroup(const char* key, const char* help) = 0;
  virtual void endGroup() = 0;
};

/// Visits a nested struct as a group; keeps the visitor's static type so that nested
/// visitList calls still reach the YAML reader.
template <class V, class P>
void visitGroup(V& v, const char* key, P& p, const char* help = "") {
  v.beginGroup(key, help);
  p.visit(v);
  v.endGroup();
}

class YamlReader;
class YamlParamWriter;

/// Lists of structs: only YAML reading and writing know them (overloads below).
template <class T>
void visitList(ParamVisitor&, const char*, std::vector<T>&) {}
template <class T>
void visitList(YamlReader& r, const char* key, std::vector<T>& items);
template <class T>
void visitList(YamlParamWriter& w, const char* key, std::vector<T>& items);

/// Reads a YAML document into a visitable struct. `source` names the file in error
/// messages. Throws core::Error on unknown keys, type mismatches and values out of range,
/// naming the key path and line.
class YamlReader final : public ParamVisitor {
 public:
  static YamlReader fromFile(const std::string& path);
  static YamlReader fromString(const std::string& yaml, const std::string& source);
  ~YamlReader() override;
  YamlReader(YamlReader&&) noexcept;
  YamlReader& operator=(YamlReader&&) = delete;

  template <class P>
  void load(P& p) {
    p.visit(*this);
    finish();
  }

  void field(const char* key, double& v, const FieldInfo& info) override;
  void field(const char* key, int& v, const FieldInfo& info) override;
  void field(const char* key, bool& v, const FieldInfo& info) override;
  void field(const char* key, std::string& v, const FieldInfo& info) override;
  void field(const char* key, std::vector<double>& v, const FieldInfo& info) override;
  void field(const char* key, std::vector<std::vector<double>>& v, const FieldInfo& info) override;
  void beginGroup(const char* key, const char* help) override;
  void endGroup() override;

  /// Lists of structs: returns the number of items, or -1 when the key is absent.
  int beginList(const char* key);
  void beginItem(int i);
  void endItem();
  void endList();
  /// Reports keys that no field asked for.
  void finish();

 private:
  struct Impl;
  explicit YamlReader(Impl* impl);
  Impl* impl_;
};

template <class T>
void visitList(YamlReader& r, const char* key, std::vector<T>& items) {
  const int n = r.beginList(key);
  if (n < 0) return;
  items.clear();
  for (int i = 0; i < n; ++i) {
    r.beginItem(i);
    T item{};
    item.visit(r);
    r.endItem();
    items.push_back(std::move(item));
  }
  r.endList();
}

template <class P>
P loadParamsFile(const std::string& path) {
  P p{};
  YamlReader::fromFile(path).load(p);
  return p;
}

template <class P>
P loadParamsString(const std::string& yaml, const std::string& source = "<string>") {
  P p{};
  YamlReader::fromString(yaml, source).load(p);
  return p;
}

/// Writes the struct as YAML with its units and help as comments.
class YamlParamWriter : public ParamVisitor {
 public:
  void field(const char* key, double& v, const FieldInfo& info) override;
  void field(const char* key, int& v, const FieldInfo& info) override;
  void field(const char* key, bool& v, const FieldInfo& info) override;
  void field(const char* key, std::string& v, const FieldInfo& info) override;
  void field(const char* key, std::vector<double>& v, const FieldInfo& info) override;
  void field(const char* key, std::vector<std::vector<double>>& v, const FieldInfo& info) override;
  void beginGroup(const char* key, const char* help) override;
  void endGroup() override;
  const std::string& text() const { return out_; }

  void beginList(const char* key);
  void emptyList(const char* key);
  void beginItem();
  void endItem();
  void endList();

 private:
  void line(const char* key, const std::string& value, const FieldInfo& info);
  std::string out_;
  int depth_ = 0;
  bool item_start_ = false;  // the next line opens a list item ("- ")
};

template <class T>
void visitList(YamlParamWriter& w, const char* key, std::vector<T>& items) {
  if (items.empty()) return w.emptyList(key);
  w.beginList(key);
  for (auto& item : items) {
    w.beginItem();
    item.visit(w);
    w.endItem();
  }
  w.endList();
}

template <class P>
std::string paramsToYaml(P p) {
  YamlParamWriter w;
  p.visit(w);
  return w.text();
}

}  // namespace adit::core
