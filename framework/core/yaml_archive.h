#pragma once

// Strict YAML reading and writing of config structs (after Drake's yaml_read_archive).
//
// A config struct declares its fields once, in a Serialize template; that one declaration gives
// defaults (the in-class initializers), reading, writing, documentation and error messages:
//
//   struct SegmenterConfig {
//     std::string kind = "tdnn";
//     double zero_threshold = 0.001;  // metres
//     template <class Archive> void Serialize(Archive* a) {
//       a->Visit("kind", &kind, OneOf{{"tdnn", "foa"}}, Doc{"segmenter variant"});
//       a->Visit("zero_threshold", &zero_threshold, Range{0.0, 0.1}, Doc{"metres"});
//     }
//   };
//
// Reading is strict: unknown keys, duplicate keys, wrong types, values outside a Range or OneOf
// and missing Required keys throw ConfigError, such as
//   experiment.yaml:12:5: segmenter.kind: expected one of [tdnn, foa]; got 'tdn'
// (line and column 1-based). YAML syntax errors throw ParseError; unreadable files IoError.
// Absent keys keep their defaults. Field types: bool, int, int64_t, uint64_t, double, std::string,
// std::vector<T>, std::optional<T> (absent or null: nullopt), std::map<std::string, T>,
// Eigen::Vector2d/3d/4d/VectorXd (sequences of numbers), Distribution, and structs with Serialize.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "framework/core/atomic_file.h"
#include "framework/core/distribution.h"
#include "framework/core/error.h"

namespace rpd::core {

/// The key must be present.
struct Required {};
/// A number (or every number of a sequence) must lie in [min, max].
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
};
/// A string (or every string of a sequence) must be one of the choices.
struct OneOf {
  std::vector<std::string> choices;
};
/// Help text, shown by DescribeConfig (and so by `rpd list` and the config reference).
struct Doc {
  std::string text;
};

/// One field of a config, as DescribeConfig reports it.
struct FieldDescription {
  std::string path;           // dotted key path, "segmenter.kind"
  std::string type;           // "string", "number", "integer", "bool", "list of number", ...
  std::string default_value;  // the default, in YAML notation
  std::string doc;
  std::string constraint;  // "one of [a, b]", "in [0, 1]", or empty
  bool required = false;
};

// Reading YAML by hand (for files whose structure a Serialize cannot express: a scenario's world,
// an experiment's sweep, a scripted oracle's answers), with the same messages as the archive's.

/// Parses YAML text. Throws ParseError "file:line:col: YAML syntax error: ..." (1-based), and
/// "file:line:col: expected YAML text; got a NUL byte" (yaml-cpp would stop reading there).
YAML::Node ParseYaml(std::string_view text, std::string_view file_name);
/// "file:line:col" of a node's mark (1-based; yaml-cpp's marks are 0-based).
std::string YamlLocation(std::string_view file, const YAML::Mark& mark);
/// What a node holds, for "got ..." in messages: 'text' for a scalar, "a sequence", "a map",
/// "null".
std::string DescribeYamlNode(const YAML::Node& node);
/// The key path of `key` under `parent` ("parent.key"; "key" when parent is empty).
std::string JoinKeyPath(std::string_view parent, std::string_view key);
/// Throws ConfigError "file:line:col: path: message" (without "path: " when path is empty).
[[noreturn]] void ThrowConfigErrorAt(std::string_view file, const YAML::Mark& mark,
                                     std::string_view path, std::string_view message);

namespace internal {

template <typename T>
struct IsVector : std::false_type {};
template <typename T, typename A>
struct IsVector<std::vector<T, A>> : std::true_type {};
template <typename T>
struct IsOptional : std::false_type {};
template <typename T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <typename T>
struct IsStringMap : std::false_type {};
template <typename T>
struct IsStringMap<std::map<std::string, T>> : std::true_type {};
template <typename T>
struct IsEigenVector : std::false_type {};
template <int N>
struct IsEigenVector<Eigen::Matrix<double, N, 1>> : std::true_type {};

class YamlReadArchive;
// true for structs with a `template <class A> void Serialize(A*)` (C++17 detection: this header is
// also included by sources that include Simbody, whose headers need C++17)
template <typename T, typename = void>
struct HasSerialize : std::false_type {};
template <typename T>
struct HasSerialize<
    T, std::void_t<decltype(std::declval<T&>().Serialize(std::declval<YamlReadArchive*>()))>>
    : std::true_type {};
template <typename T>
constexpr bool Serializable = HasSerialize<T>::value;

void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path, bool* out);
void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path, int* out);
void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path,
                std::int64_t* out);
void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path,
                std::uint64_t* out);
void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path, double* out);
void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path,
                std::string* out);
void ReadScalar(const YAML::Node& n, std::string_view file, std::string_view path,
                Distribution* out);

void WriteScalar(YAML::Emitter& out, bool v);
void WriteScalar(YAML::Emitter& out, int v);
void WriteScalar(YAML::Emitter& out, std::int64_t v);
void WriteScalar(YAML::Emitter& out, std::uint64_t v);
void WriteScalar(YAML::Emitter& out, double v);
void WriteScalar(YAML::Emitter& out, const std::string& v);
void WriteScalar(YAML::Emitter& out, const Distribution& v);

template <typename T>
constexpr bool kIsScalar =
    std::is_same_v<T, bool> || std::is_same_v<T, int> || std::is_same_v<T, std::int64_t> ||
    std::is_same_v<T, std::uint64_t> || std::is_same_v<T, double> ||
    std::is_same_v<T, std::string> || std::is_same_v<T, Distribution>;

template <typename T>
constexpr bool kIsNumber = std::is_same_v<T, int> || std::is_same_v<T, std::int64_t> ||
                           std::is_same_v<T, std::uint64_t> || std::is_same_v<T, double>;

/// Applies Range / OneOf to one read value (elementwise for sequences).
template <typename T>
void CheckValue(const YAML::Node& n, std::string_view file, std::string_view path, const T& v,
                const Range& range) {
  if constexpr (kIsNumber<T>) {
    const double x = static_cast<double>(v);
    if (!(x >= range.min && x <= range.max)) {
      ThrowConfigErrorAt(
          file, n.Mark(), path,
          fmt::format("expected a value in [{}, {}]; got {}", range.min, range.max, v));
    }
  } else if constexpr (std::is_same_v<T, Distribution>) {
    if (!(v.Min() >= range.min && v.Max() <= range.max)) {
      ThrowConfigErrorAt(file, n.Mark(), path,
                         fmt::format("expected values in [{}, {}]; got {} (range [{}, {}])",
                                     range.min, range.max, v.ToString(), v.Min(), v.Max()));
    }
  } else if constexpr (IsVector<T>::value) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      CheckValue(n[i], file, fmt::format("{}[{}]", path, i), v[i], range);
    }
  } else if constexpr (IsEigenVector<T>::value) {
    for (Eigen::Index i = 0; i < v.size(); ++i) {
      CheckValue(n[static_cast<std::size_t>(i)], file, fmt::format("{}[{}]", path, i), v[i], range);
    }
  } else if constexpr (IsOptional<T>::value) {
    if (v) CheckValue(n, file, path, *v, range);
  } else {
    static_assert(kIsNumber<T>, "Range applies to numbers, distributions and sequences of them");
  }
}

std::string FormatChoices(const std::vector<std::string>& choices);

template <typename T>
void CheckValue(const YAML::Node& n, std::string_view file, std::string_view path, const T& v,
                const OneOf& one_of) {
  if constexpr (std::is_same_v<T, std::string>) {
    for (const auto& c : one_of.choices) {
      if (c == v) return;
    }
    ThrowConfigErrorAt(
        file, n.Mark(), path,
        fmt::format("expected one of {}; got '{}'", FormatChoices(one_of.choices), v));
  } else if constexpr (IsVector<T>::value) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      CheckValue(n[i], file, fmt::format("{}[{}]", path, i), v[i], one_of);
    }
  } else if constexpr (IsOptional<T>::value) {
    if (v) CheckValue(n, file, path, *v, one_of);
  } else {
    static_assert(std::is_same_v<T, std::string>, "OneOf applies to strings");
  }
}

template <typename T>
void CheckValue(const YAML::Node&, std::string_view, std::string_view, const T&, const Required&) {}
template <typename T>
void CheckValue(const YAML::Node&, std::string_view, std::string_view, const T&, const Doc&) {}

template <typename T>
void ReadValue(const YAML::Node& n, std::string_view file, std::string_view path, T* out);

/// Reads the keys of one YAML map into a struct through its Serialize.
class YamlReadArchive {
 public:
  /// `node` must be a map (or null: an empty map). Throws ConfigError on duplicate keys.
  YamlReadArchive(const YAML::Node& node, std::string_view file, std::string_view path);

  bool reading() const { return true; }

  template <typename T, typename... Options>
  void Visit(std::string_view key, T* value, const Options&... options) {
    const std::string k(key);
    if (std::find(visited_.begin(), visited_.end(), k) == visited_.end()) visited_.push_back(k);
    const std::string path = JoinKeyPath(path_, key);
    const YAML::Node child = Find(k);
    if (!child) {
      constexpr bool kRequired = (std::is_same_v<Options, Required> || ...);
      if constexpr (kRequired) {
        ThrowConfigErrorAt(file_, node_.Mark(), path, "required key is missing");
      }
      return;
    }
    ReadValue(child, file_, path, value);
    (CheckValue(child, file_, path, *value, options), ...);
  }

  /// Throws ConfigError located at `key` (or at this map when the key is absent).
  [[noreturn]] void Fail(std::string_view key, std::string_view message) const;

  /// Throws ConfigError for the first key that no Visit asked for.
  void CheckNoUnknownKeys() const;

 private:
  YAML::Node Find(const std::string& key) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::vector<std::string> visited_;  // in declaration order, for messages
};

template <typename T>
void ReadValue(const YAML::Node& n, std::string_view file, std::string_view path, T* out) {
  if constexpr (kIsScalar<T>) {
    ReadScalar(n, file, path, out);
  } else if constexpr (IsOptional<T>::value) {
    if (n.IsNull()) {
      out->reset();
      return;
    }
    typename T::value_type v{};
    ReadValue(n, file, path, &v);
    *out = std::move(v);
  } else if constexpr (IsVector<T>::value) {
    if (!n.IsSequence()) {
      ThrowConfigErrorAt(file, n.Mark(), path,
                         fmt::format("expected a sequence; got {}", DescribeYamlNode(n)));
    }
    T result;
    result.reserve(n.size());
    for (std::size_t i = 0; i < n.size(); ++i) {
      typename T::value_type v{};
      ReadValue(n[i], file, fmt::format("{}[{}]", path, i), &v);
      result.push_back(std::move(v));
    }
    *out = std::move(result);
  } else if constexpr (IsEigenVector<T>::value) {
    if (!n.IsSequence()) {
      ThrowConfigErrorAt(
          file, n.Mark(), path,
          fmt::format("expected a sequence of numbers; got {}", DescribeYamlNode(n)));
    }
    if (T::SizeAtCompileTime != Eigen::Dynamic &&
        n.size() != static_cast<std::size_t>(T::SizeAtCompileTime)) {
      ThrowConfigErrorAt(file, n.Mark(), path,
                         fmt::format("expected {} numbers; got {}",
                                     static_cast<int>(T::SizeAtCompileTime), n.size()));
    }
    T result(static_cast<Eigen::Index>(n.size()));
    for (std::size_t i = 0; i < n.size(); ++i) {
      ReadScalar(n[i], file, fmt::format("{}[{}]", path, i), &result[static_cast<Eigen::Index>(i)]);
    }
    *out = result;
  } else if constexpr (IsStringMap<T>::value) {
    if (!n.IsMap()) {
      ThrowConfigErrorAt(file, n.Mark(), path,
                         fmt::format("expected a map; got {}", DescribeYamlNode(n)));
    }
    T result;
    for (auto it = n.begin(); it != n.end(); ++it) {
      const std::string key = it->first.Scalar();
      if (result.count(key)) {
        ThrowConfigErrorAt(file, it->first.Mark(), JoinKeyPath(path, key), "duplicate key");
      }
      typename T::mapped_type v{};
      ReadValue(it->second, file, JoinKeyPath(path, key), &v);
      result.emplace(key, std::move(v));
    }
    *out = std::move(result);
  } else if constexpr (Serializable<T>) {
    if (!n.IsMap() && !n.IsNull()) {
      ThrowConfigErrorAt(file, n.Mark(), path,
                         fmt::format("expected a map; got {}", DescribeYamlNode(n)));
    }
    YamlReadArchive archive(n, file, path);
    out->Serialize(&archive);
    archive.CheckNoUnknownKeys();
  } else {
    static_assert(Serializable<T>, "type not supported by YamlReadArchive");
  }
}

/// Writes a struct's fields through its Serialize (to a YAML::Emitter).
class YamlWriteArchive {
 public:
  explicit YamlWriteArchive(YAML::Emitter* out) : out_(out) {}

  bool reading() const { return false; }

  template <typename T, typename... Options>
  void Visit(std::string_view key, T* value, const Options&...) {
    if constexpr (IsOptional<T>::value) {
      if (!value->has_value()) return;
    }
    *out_ << YAML::Key << std::string(key) << YAML::Value;
    Write(*out_, *value);
  }

  void Fail(std::string_view, std::string_view) const {}

  template <typename T>
  static void Write(YAML::Emitter& out, const T& value) {
    if constexpr (kIsScalar<T>) {
      WriteScalar(out, value);
    } else if constexpr (IsOptional<T>::value) {
      if (value) {
        Write(out, *value);
      } else {
        out << YAML::Null;
      }
    } else if constexpr (IsVector<T>::value) {
      constexpr bool kFlow =
          kIsNumber<typename T::value_type> || IsEigenVector<typename T::value_type>::value;
      if (kFlow) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& v : value) Write(out, v);
      out << YAML::EndSeq;
    } else if constexpr (IsEigenVector<T>::value) {
      out << YAML::Flow << YAML::BeginSeq;
      for (Eigen::Index i = 0; i < value.size(); ++i) WriteScalar(out, value[i]);
      out << YAML::EndSeq;
    } else if constexpr (IsStringMap<T>::value) {
      out << YAML::BeginMap;
      for (const auto& [k, v] : value) {
        out << YAML::Key << k << YAML::Value;
        Write(out, v);
      }
      out << YAML::EndMap;
    } else {
      out << YAML::BeginMap;
      YamlWriteArchive archive(&out);
      const_cast<T&>(value).Serialize(&archive);
      out << YAML::EndMap;
    }
  }

 private:
  YAML::Emitter* out_;
};

/// Collects FieldDescriptions through a struct's Serialize.
class DescribeArchive {
 public:
  DescribeArchive(std::string path, std::vector<FieldDescription>* out)
      : path_(std::move(path)), out_(out) {}

  bool reading() const { return false; }
  void Fail(std::string_view, std::string_view) const {}

  template <typename T, typename... Options>
  void Visit(std::string_view key, T* value, const Options&... options) {
    FieldDescription d;
    d.path = JoinKeyPath(path_, key);
    d.type = TypeName<T>();
    d.required = (std::is_same_v<Options, Required> || ...);
    (Apply(&d, options), ...);
    using Inner = std::conditional_t<IsOptional<T>::value, typename OptionalInner<T>::type, T>;
    if constexpr (Serializable<Inner> && !kIsScalar<Inner>) {
      out_->push_back(d);
      Inner inner{};
      if constexpr (IsOptional<T>::value) {
        if (*value) inner = **value;
      } else {
        inner = *value;
      }
      DescribeArchive nested(d.path, out_);
      inner.Serialize(&nested);
    } else {
      YAML::Emitter e;
      e << YAML::Flow;
      YamlWriteArchive::Write(e, *value);
      d.default_value = e.c_str();
      out_->push_back(d);
    }
  }

 private:
  template <typename T>
  struct OptionalInner {
    using type = T;
  };
  template <typename T>
  struct OptionalInner<std::optional<T>> {
    using type = T;
  };

  template <typename T>
  static std::string TypeName() {
    if constexpr (std::is_same_v<T, bool>)
      return "bool";
    else if constexpr (std::is_same_v<T, double>)
      return "number";
    else if constexpr (kIsNumber<T>)
      return "integer";
    else if constexpr (std::is_same_v<T, std::string>)
      return "string";
    else if constexpr (std::is_same_v<T, Distribution>)
      return "number or distribution";
    else if constexpr (IsOptional<T>::value)
      return "optional " + TypeName<typename T::value_type>();
    else if constexpr (IsVector<T>::value)
      return "list of " + TypeName<typename T::value_type>();
    else if constexpr (IsEigenVector<T>::value) {
      return T::SizeAtCompileTime == Eigen::Dynamic
                 ? std::string("list of number")
                 : fmt::format("{} numbers", static_cast<int>(T::SizeAtCompileTime));
    } else if constexpr (IsStringMap<T>::value) {
      return "map of " + TypeName<typename T::mapped_type>();
    } else {
      return "map";
    }
  }
  static void Apply(FieldDescription* d, const Required&) { d->required = true; }
  static void Apply(FieldDescription* d, const Doc& doc) { d->doc = doc.text; }
  static void Apply(FieldDescription* d, const Range& r) {
    d->constraint = fmt::format("in [{}, {}]", r.min, r.max);
  }
  static void Apply(FieldDescription* d, const OneOf& o) {
    d->constraint = "one of " + FormatChoices(o.choices);
  }

  std::string path_;
  std::vector<FieldDescription>* out_;
};

}  // namespace internal

/// Reads `*out` from a YAML node that was parsed from `file_name`; `key_path` prefixes messages.
template <typename T>
void LoadYamlNode(const YAML::Node& node, std::string_view file_name, std::string_view key_path,
                  T* out) {
  internal::ReadValue(node, file_name, key_path, out);
}

/// Parses `text` (named `file_name` in messages) into a T whose defaults fill absent keys.
template <typename T>
T LoadYamlString(std::string_view text, std::string_view file_name = "<string>") {
  const YAML::Node root = ParseYaml(text, file_name);
  T result{};
  LoadYamlNode(root, file_name, "", &result);
  return result;
}

/// LoadYamlString(ReadFile(path), path).
template <typename T>
T LoadYamlFile(const std::string& path) {
  return LoadYamlString<T>(ReadFile(path), path);
}

/// The YAML text of `value` (block style, numbers in shortest round-trip form).
template <typename T>
std::string SaveYamlString(const T& value) {
  YAML::Emitter out;
  internal::YamlWriteArchive::Write(out, value);
  std::string text = out.c_str();
  text += "\n";
  return text;
}

/// WriteFileAtomically(path, SaveYamlString(value)).
template <typename T>
void SaveYamlFile(const T& value, const std::string& path) {
  WriteFileAtomically(path, SaveYamlString(value));
}

/// Every field of T (recursively) with type, default, doc and constraint.
template <typename T>
std::vector<FieldDescription> DescribeConfig(const T& defaults) {
  std::vector<FieldDescription> out;
  internal::DescribeArchive archive("", &out);
  T copy = defaults;
  copy.Serialize(&archive);
  return out;
}

/// DescribeConfig of a default-constructed T (a named object, not a temporary: GCC 12 warns
/// falsely about temporaries of large aggregates here).
template <typename T>
std::vector<FieldDescription> DescribeConfig() {
  T defaults;
  return DescribeConfig(defaults);
}

}  // namespace rpd::core
