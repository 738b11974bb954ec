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
// visited with v.group("name", sub, "help").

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

/// Implemented by the YAML reader/writer and by the GUI's parameter panel.
class ParamVisitor {
 public:
  virtual ~ParamVisitor() = default;
  virtual void field(const char* key, double& v, const FieldInfo& info) = 0;
  virtual void field(const char* key, int& v, const FieldInfo& info) = 0;
  virtual void field(const char* key, bool& v, const FieldInfo& info) = 0;
  virtual void field(const char* key, std::string& v, const FieldInfo& info) = 0;
  virtual void field(const char* key, std::vector<double>& v, const FieldInfo& info) = 0;
  virtual void beginGroup(const char* key, const char* help) = 0;
  virtual void endGroup() = 0;

  template <class P>
  void group(const char* key, P& p, const char* help = "") {
    beginGroup(key, help);
    p.visit(*this);
    endGroup();
  }
};

/// Reads a YAML document into a visitable struct (see params.cpp). `source` names the
/// file in error messages. Throws core::Error on unknown keys, type mismatches and
/// values out of range, naming the key path and line.
class YamlParamLoader {
 public:
  /// Loads the file at `path`.
  static YamlParamLoader fromFile(const std::string& path);
  static YamlParamLoader fromString(const std::string& yaml, const std::string& source);
  ~YamlParamLoader();
  YamlParamLoader(YamlParamLoader&&) noexcept;

  template <class P>
  void load(P& p) {
    ParamVisitor& v = visitor();
    p.visit(v);
    finish();
  }

 private:
  struct Impl;
  explicit YamlParamLoader(Impl* impl);
  ParamVisitor& visitor();
  void finish();
  Impl* impl_;
};

template <class P>
P loadParamsFile(const std::string& path) {
  P p{};
  YamlParamLoader::fromFile(path).load(p);
  return p;
}

template <class P>
P loadParamsString(const std::string& yaml, const std::string& source = "<string>") {
  P p{};
  YamlParamLoader::fromString(yaml, source).load(p);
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
  void beginGroup(const char* key, const char* help) override;
  void endGroup() override;
  const std::string& text() const { return out_; }

 private:
  void line(const char* key, const std::string& value, const FieldInfo& info);
  std::string out_;
  int depth_ = 0;
};

template <class P>
std::string paramsToYaml(P p) {
  YamlParamWriter w;
  p.visit(w);
  return w.text();
}

}  // namespace adit::core
