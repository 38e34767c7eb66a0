#pragma once
// The strict reading archive: walks a spec struct's Serialize visitor over a ConfigNode tree.
// Unknown keys, wrong types, NaN, unwanted infinities and failed checks are SpecErrors at the
// offending node's location; absent keys keep their in-class defaults. Every key path that is
// present is recorded in the SourceMap ("obstacles[2].ellipsoid.radii", "vehicle.initial").

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "engine/spec/archive_traits.h"
#include "engine/spec/config_tree.h"
#include "engine/spec/key_suggestion.h"
#include "engine/spec/load_world.h"
#include "engine/spec/scalar_parse.h"

namespace auvsim {

// Collects the key names a struct's Serialize visits, in order.
class KeyListArchive {
 public:
  template <class T, class... C>
  void Visit(const char* name, T*, const C&...) {
    keys.push_back(name);
  }
  std::vector<std::string_view> keys;
};

class ReadArchive {
 public:
  explicit ReadArchive(SourceMap* locations) : locations_(locations) {}

  template <class T>
  void ReadRoot(const ConfigNode& root, T* out) {
    locations_->Set("", root.location);
    ReadStruct(root, "", out);
  }

  template <class T, class... C>
  void Visit(const char* name, T* field, const C&... checks) {
    static_assert((archive::CheckApplies<T, C>() && ...), "check does not apply to this type");
    const ConfigEntry* entry = map_->Find(name);
    if (!entry) return;
    const std::string path = Join(path_, name);
    locations_->Set(path, entry->key_location);
    Read(entry->value, path, field, checks...);
  }

 private:
  [[noreturn]] static void Fail(const SourceLocation& where, const std::string& path,
                                const std::string& message) {
    throw SpecError(where, path, message);
  }
  static void FailIf(const std::string& error, const ConfigNode& node, const std::string& path) {
    if (!error.empty()) Fail(node.location, path, error);
  }
  static std::string Join(const std::string& path, std::string_view name) {
    return path.empty() ? std::string(name) : path + "." + std::string(name);
  }
  static std::string Index(const std::string& path, size_t i) {
    return path + "[" + std::to_string(i) + "]";
  }

  // Numeric checks (applied to every element of vectors). Checks for other kinds of fields are
  // no-ops here; CheckApplies() already rejected misplaced ones at compile time.
  static void CheckNumber(double v, const ConfigNode& n, const std::string& path,
                          const check::Positive&) {
    if (!(v > 0)) Fail(n.location, path, "expected a value > 0, got " + n.text);
  }
  static void CheckNumber(double v, const ConfigNode& n, const std::string& path,
                          const check::NonNegative&) {
    if (!(v >= 0)) Fail(n.location, path, "expected a value >= 0, got " + n.text);
  }
  static void CheckNumber(double v, const ConfigNode& n, const std::string& path,
                          const check::InRange& range) {
    if (!(v >= range.lo && v <= range.hi)) {
      Fail(n.location, path,
           "expected a value in [" + FormatDouble(range.lo) + ", " + FormatDouble(range.hi) +
               "], got " + n.text);
    }
  }
  template <class C>
  static void CheckNumber(double, const ConfigNode&, const std::string&, const C&) {}

  static void CheckText(const std::string& v, const ConfigNode& n, const std::string& path,
                        const check::OneOf& one_of) {
    for (std::string_view w : one_of.words) {
      if (v == w) return;
    }
    Fail(n.location, path,
         "expected one of " + JoinWords(one_of.words) + ", got " + DescribeNode(n) +
             DidYouMean(v, one_of.words));
  }
  template <class C>
  static void CheckText(const std::string&, const ConfigNode&, const std::string&, const C&) {}

  static void CheckCount(size_t count, const ConfigNode& n, const std::string& path,
                         const check::Size& size) {
    if (count != static_cast<size_t>(size.n)) {
      Fail(n.location, path,
           "expected a list of " + std::to_string(size.n) + ", got " + DescribeNode(n));
    }
  }
  static void CheckCount(size_t count, const ConfigNode& n, const std::string& path,
                         const check::NonEmpty&) {
    if (count == 0) Fail(n.location, path, "expected a non-empty list, got an empty list");
  }
  template <class C>
  static void CheckCount(size_t, const ConfigNode&, const std::string&, const C&) {}

  template <class T, class... C>
  void Read(const ConfigNode& node, const std::string& path, T* out, const C&... checks) {
    if constexpr (std::is_same_v<T, double>) {
      double v = 0;
      FailIf(ParseDouble(node, archive::kHas<check::AllowInfinite, C...>, &v), node, path);
      (CheckNumber(v, node, path, checks), ...);
      *out = v;
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, unsigned>) {
      std::int64_t v = 0;
      FailIf(ParseInteger(node, std::numeric_limits<T>::min(), std::numeric_limits<T>::max(), &v),
             node, path);
      (CheckNumber(static_cast<double>(v), node, path, checks), ...);
      *out = static_cast<T>(v);
    } else if constexpr (std::is_same_v<T, bool>) {
      FailIf(ParseBool(node, out), node, path);
    } else if constexpr (std::is_same_v<T, std::string>) {
      std::string v;
      FailIf(ParseString(node, &v), node, path);
      (CheckText(v, node, path, checks), ...);
      *out = std::move(v);
    } else if constexpr (archive::NamedEnum<T>) {
      ReadEnum(node, path, out);
    } else if constexpr (archive::IsEigenVector<T>::value) {
      ReadEigen(node, path, out, checks...);
    } else if constexpr (archive::IsStdVector<T>::value) {
      ReadList(node, path, out, checks...);
    } else if constexpr (archive::IsOptional<T>::value) {
      if (node.IsNull()) {
        out->reset();
      } else {
        typename T::value_type v{};
        Read(node, path, &v, checks...);
        *out = std::move(v);
      }
    } else if constexpr (archive::IsVariant<T>::value) {
      ReadVariant(node, path, out);
    } else {
      ReadStruct(node, path, out);
    }
  }

  template <class E>
  static void ReadEnum(const ConfigNode& node, const std::string& path, E* out) {
    std::string v;
    FailIf(ParseString(node, &v), node, path);
    const std::vector<std::string_view>& names = EnumNames(E{});
    for (size_t i = 0; i < names.size(); ++i) {
      if (v == names[i]) {
        *out = static_cast<E>(i);
        return;
      }
    }
    Fail(node.location, path,
         "expected one of " + JoinWords(names) + ", got " + DescribeNode(node) +
             DidYouMean(v, names));
  }

  template <int N, class... C>
  void ReadEigen(const ConfigNode& node, const std::string& path, Eigen::Matrix<double, N, 1>* out,
                 const C&... checks) {
    const std::string expected = N == Eigen::Dynamic
                                     ? "expected a list of numbers"
                                     : "expected a list of " + std::to_string(N) + " numbers";
    if (!node.IsList() || (N != Eigen::Dynamic && node.items.size() != static_cast<size_t>(N))) {
      Fail(node.location, path, expected + ", got " + DescribeNode(node));
    }
    (CheckCount(node.items.size(), node, path, checks), ...);
    Eigen::Matrix<double, N, 1> v;
    if constexpr (N == Eigen::Dynamic) v.resize(static_cast<Eigen::Index>(node.items.size()));
    for (size_t i = 0; i < node.items.size(); ++i) {
      const std::string item_path = Index(path, i);
      locations_->Set(item_path, node.items[i].location);
      Read(node.items[i], item_path, &v[static_cast<Eigen::Index>(i)], checks...);
    }
    *out = v;
  }

  template <class T, class... C>
  void ReadList(const ConfigNode& node, const std::string& path, std::vector<T>* out,
                const C&... checks) {
    if (!node.IsList()) Fail(node.location, path, "expected a list, got " + DescribeNode(node));
    (CheckCount(node.items.size(), node, path, checks), ...);
    std::vector<T> v(node.items.size());
    for (size_t i = 0; i < node.items.size(); ++i) {
      const std::string item_path = Index(path, i);
      locations_->Set(item_path, node.items[i].location);
      Read(node.items[i], item_path, &v[i], checks...);
    }
    *out = std::move(v);
  }

  template <class... Alts>
  void ReadVariant(const ConfigNode& node, const std::string& path, std::variant<Alts...>* out) {
    const std::vector<std::string_view> kinds{Alts::kKey...};
    const std::string expected =
        "expected a single-key map naming the kind (" + JoinWords(kinds) + ")";
    if (!node.IsMap()) Fail(node.location, path, expected + ", got " + DescribeNode(node));
    if (node.entries.size() != 1) {
      std::string keys;
      bool kind_without_fields = false;  // `- ellipsoid:` with its fields not indented under it
      for (const ConfigEntry& e : node.entries) {
        keys += (keys.empty() ? "" : ", ") + e.key;
        for (std::string_view k : kinds) kind_without_fields |= e.key == k && e.value.IsNull();
      }
      Fail(node.location, path,
           expected + ", got " + std::to_string(node.entries.size()) + " keys" +
               (keys.empty() ? std::string() : " (" + keys + ")") +
               (kind_without_fields ? "; indent the fields under the kind" : ""));
    }
    const ConfigEntry& entry = node.entries.front();
    const std::string alt_path = Join(path, entry.key);
    bool matched = false;
    auto try_alternative = [&](auto* tag) {
      using Alt = std::remove_pointer_t<decltype(tag)>;
      if (matched || entry.key != Alt::kKey) return;
      matched = true;
      locations_->Set(alt_path, entry.key_location);
      Alt alt;
      ReadStruct(entry.value, alt_path, &alt);
      *out = std::move(alt);
    };
    (try_alternative(static_cast<Alts*>(nullptr)), ...);
    if (!matched) {
      Fail(entry.key_location, alt_path,
           "expected one of the kinds " + JoinWords(kinds) + ", got '" + entry.key + "'" +
               DidYouMean(entry.key, kinds));
    }
  }

  template <class T>
  void ReadStruct(const ConfigNode& node, const std::string& path, T* out) {
    if (!node.IsMap())
      Fail(node.location, path, "expected a map of keys, got " + DescribeNode(node));
    KeyListArchive known;
    out->Serialize(&known);
    for (const ConfigEntry& entry : node.entries) {
      bool found = false;
      for (std::string_view k : known.keys) found = found || k == entry.key;
      if (!found) {
        const std::string owner = path.empty() ? "a key at the top level" : "a key of " + path;
        Fail(entry.key_location, Join(path, entry.key),
             "expected " + owner + " (" + JoinWords(known.keys) + "), got unknown key '" +
                 entry.key + "'" + DidYouMean(entry.key, known.keys));
      }
    }
    const ConfigNode* saved_map = map_;
    std::string saved_path = std::move(path_);
    map_ = &node;
    path_ = path;
    out->Serialize(this);
    map_ = saved_map;
    path_ = std::move(saved_path);
  }

  SourceMap* locations_;
  const ConfigNode* map_ = nullptr;
  std::string path_;
};

}  // namespace auvsim
