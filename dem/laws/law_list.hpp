// The machinery behind the contact-law registry (dem/laws/registry.hpp): a closed list of law
// types per slot, looked up by name once, and a dispatch that turns the chosen index into a
// template argument, so the force loop is compiled once per combination and stays non-virtual.
#pragma once
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace vibcon::dem {

// One coefficient a law reads from the [dem] table: key (unit in its name), default, the
// smallest value allowed (inclusive or not), help text.
struct LawParameter {
  std::string_view key;
  double fallback;
  double lower;
  bool lower_inclusive;
  std::string_view help;
};

// The coefficients given for the laws' parameters; a law asks with its own key and gets the
// declared default when nothing was given.
class LawCoefficients {
 public:
  double get(const LawParameter& p) const {
    for (const auto& [k, v] : values_)
      if (k == p.key) return v;
    return p.fallback;
  }
  void set(std::string_view key, double value) {
    for (auto& [k, v] : values_)
      if (k == key) {
        v = value;
        return;
      }
    values_.emplace_back(std::string(key), value);
  }
  bool has(std::string_view key) const {
    for (const auto& kv : values_)
      if (kv.first == key) return true;
    return false;
  }
  bool operator==(const LawCoefficients&) const = default;

 private:
  std::vector<std::pair<std::string, double>> values_;
};

template <class... Laws>
struct LawList {
  static constexpr std::size_t size = sizeof...(Laws);
  static constexpr std::array<std::string_view, size> names = {Laws::name...};

  // Index of the law called `name`, or size when there is none.
  static constexpr std::size_t index_of(std::string_view name) {
    for (std::size_t i = 0; i < size; ++i)
      if (names[i] == name) return i;
    return size;
  }
  // "a, b or c", for messages.
  static std::string name_list() {
    std::string s;
    for (std::size_t i = 0; i < size; ++i) {
      if (i > 0) s += i + 1 == size ? " or " : ", ";
      s += names[i];
    }
    return s;
  }
  // Calls f(std::type_identity<Law>{}) for the law at `index` (index < size).
  template <class F>
  static decltype(auto) dispatch(std::size_t index, F&& f) {
    return dispatch_from<0, Laws...>(index, static_cast<F&&>(f));
  }
  // Calls f(std::type_identity<Law>{}) for every law, in registration order.
  template <class F>
  static void for_each(F&& f) {
    (f(std::type_identity<Laws>{}), ...);
  }

 private:
  template <std::size_t I, class First, class... Rest, class F>
  static decltype(auto) dispatch_from(std::size_t index, F&& f) {
    if constexpr (sizeof...(Rest) == 0) {
      return f(std::type_identity<First>{});
    } else {
      if (index == I) return f(std::type_identity<First>{});
      return dispatch_from<I + 1, Rest...>(index, static_cast<F&&>(f));
    }
  }
};

}  // namespace vibcon::dem
