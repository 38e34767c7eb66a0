#pragma once
// Type traits shared by the archives that walk the Serialize visitors.

#include <concepts>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "engine/spec/checks.h"

namespace auvsim::archive {

template <class T>
struct IsStdVector : std::false_type {};
template <class T, class A>
struct IsStdVector<std::vector<T, A>> : std::true_type {};

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

template <class T>
struct IsVariant : std::false_type {};
template <class... Ts>
struct IsVariant<std::variant<Ts...>> : std::true_type {};

// Eigen column vectors of doubles, fixed size (Vec3) or dynamic (VectorXd).
template <class T>
struct IsEigenVector : std::false_type {};
template <int N>
struct IsEigenVector<Eigen::Matrix<double, N, 1>> : std::true_type {};

template <class T>
inline constexpr bool kIsNumber =
    std::is_same_v<T, double> || std::is_same_v<T, int> || std::is_same_v<T, unsigned>;

// An enum read and written by name: `EnumNames(value)` (found by ADL next to the enum) lists
// the names in enum order, starting at 0.
template <class T>
concept NamedEnum = std::is_enum_v<T> && requires(T v) {
  { EnumNames(v) } -> std::convertible_to<const std::vector<std::string_view>&>;
};

template <class T>
inline constexpr bool kIsScalar =
    kIsNumber<T> || std::is_same_v<T, bool> || std::is_same_v<T, std::string> || NamedEnum<T>;

// Element type after peeling optional and std::vector (Eigen vectors peel to double).
template <class T>
struct Leaf {
  using type = T;
};
template <class T>
struct Leaf<std::optional<T>> : Leaf<T> {};
template <class T, class A>
struct Leaf<std::vector<T, A>> : Leaf<T> {};
template <int N>
struct Leaf<Eigen::Matrix<double, N, 1>> {
  using type = double;
};
template <class T>
using LeafT = typename Leaf<T>::type;

template <class T>
struct StripOptional {
  using type = T;
};
template <class T>
struct StripOptional<std::optional<T>> {
  using type = T;
};

// Whether check C makes sense on a field of type T; misuse in world_spec.h fails to compile.
template <class T, class C>
constexpr bool CheckApplies() {
  using U = typename StripOptional<T>::type;
  using L = LeafT<T>;
  if constexpr (std::is_same_v<C, check::Size> || std::is_same_v<C, check::NonEmpty>) {
    return IsStdVector<U>::value || std::is_same_v<U, Eigen::VectorXd>;
  } else if constexpr (std::is_same_v<C, check::OneOf>) {
    return std::is_same_v<L, std::string>;
  } else if constexpr (std::is_same_v<C, check::AllowInfinite>) {
    return std::is_same_v<L, double>;
  } else if constexpr (std::is_same_v<C, check::Positive> ||
                       std::is_same_v<C, check::NonNegative> || std::is_same_v<C, check::InRange>) {
    return kIsNumber<L>;
  } else {
    return false;
  }
}

template <class C, class... Cs>
inline constexpr bool kHas = (std::is_same_v<C, Cs> || ...);

}  // namespace auvsim::archive
