#pragma once
// The writing archive: emits a spec struct's Serialize visitor as block-style YAML with every
// key, in schema order. Doubles are written in their shortest round-trip form (std::to_chars),
// so reading the text back gives bit-identical values; infinities are .inf / -.inf; strings
// are double-quoted; absent optionals are null.

#include <string>
#include <string_view>

#include "engine/spec/archive_traits.h"
#include "engine/spec/scalar_parse.h"

namespace auvsim {

// `text` as a double-quoted YAML scalar with escapes.
std::string QuoteYamlString(std::string_view text);

class WriteArchive {
 public:
  template <class T>
  void WriteRoot(T* spec) {
    indent_ = 0;
    spec->Serialize(this);
  }

  template <class T, class... C>
  void Visit(const char* name, T* field, const C&...) {
    WriteEntry(name, *field);
  }

  const std::string& text() const { return out_; }

 private:
  template <class T>
  void WriteEntry(std::string_view key, const T& value) {
    using archive::IsOptional;
    using archive::IsStdVector;
    if constexpr (IsOptional<T>::value) {
      if (value) {
        WriteEntry(key, *value);
      } else {
        Line(key, "null");
      }
    } else if constexpr (IsBlock<T>()) {
      if constexpr (IsStdVector<T>::value) {
        if (value.empty()) {
          Line(key, "[]");
          return;
        }
      }
      out_ += std::string(indent_, ' ') + std::string(key) + ":\n";
      indent_ += 2;
      WriteBlock(value);
      indent_ -= 2;
    } else {
      Line(key, Flow(value));
    }
  }

  // Structs, variants and lists of them are written as nested blocks; the rest inline.
  template <class T>
  static constexpr bool IsBlock() {
    if constexpr (archive::IsStdVector<T>::value) {
      return IsBlock<typename T::value_type>();
    } else {
      return !archive::kIsScalar<T> && !archive::IsEigenVector<T>::value;
    }
  }

  template <class T>
  void WriteBlock(const T& value) {
    if constexpr (archive::IsStdVector<T>::value) {
      for (const auto& item : value) {
        // Write the item one level deeper, then turn the first line's indent into "- ".
        const size_t start = out_.size();
        indent_ += 2;
        WriteBlock(item);
        indent_ -= 2;
        out_[start + indent_] = '-';
      }
    } else if constexpr (archive::IsVariant<T>::value) {
      std::visit(
          [&](const auto& alternative) {
            using Alt = std::decay_t<decltype(alternative)>;
            WriteEntry(Alt::kKey, alternative);
          },
          value);
    } else {
      T copy = value;  // Serialize takes non-const pointers
      copy.Serialize(this);
    }
  }

  template <class T>
  static std::string Flow(const T& value) {
    if constexpr (std::is_same_v<T, double>) {
      return FormatDouble(value);
    } else if constexpr (std::is_same_v<T, bool>) {
      return value ? "true" : "false";
    } else if constexpr (std::is_same_v<T, std::string>) {
      return QuoteYamlString(value);
    } else if constexpr (archive::NamedEnum<T>) {
      return QuoteYamlString(EnumNames(value)[static_cast<size_t>(value)]);
    } else if constexpr (archive::kIsNumber<T>) {
      return std::to_string(value);
    } else if constexpr (archive::IsEigenVector<T>::value) {
      std::string s = "[";
      for (Eigen::Index i = 0; i < value.size(); ++i) s += (i ? ", " : "") + FormatDouble(value[i]);
      return s + "]";
    } else {
      static_assert(archive::IsStdVector<T>::value, "unsupported field type");
      std::string s = "[";
      for (size_t i = 0; i < value.size(); ++i) s += (i ? ", " : "") + Flow(value[i]);
      return s + "]";
    }
  }

  void Line(std::string_view key, const std::string& value) {
    out_ += std::string(indent_, ' ') + std::string(key) + ": " + value + "\n";
  }

  std::string out_;
  int indent_ = 0;
};

}  // namespace auvsim
