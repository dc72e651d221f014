#pragma once

// Test helper: the full YAML round trip of a config struct (its Serialize template).
//
// ExpectFullRoundTrip(value) checks that
//   1. every leaf field of `value` differs from the default-constructed struct's (so a field that
//      the test forgot, or a field added later, fails here instead of round-tripping unseen);
//   2. the text SaveYamlString(value) reads back (LoadYamlString, strict) into a fresh struct;
//   3. writing that struct again gives the same text (numbers are written in shortest round-trip
//      form, so equal text means equal values, field by field);
//   4. where the struct has operator==, the struct read back equals `value`.
// It returns the text for further checks.

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "framework/core/yaml_archive.h"

namespace rpd::test {

namespace internal {
template <typename T, typename = void>
struct HasEquality : std::false_type {};
template <typename T>
struct HasEquality<T, std::void_t<decltype(std::declval<const T&>() == std::declval<const T&>())>>
    : std::true_type {};
}  // namespace internal

/// The leaf paths of `value` whose value (as written) equals the one in `defaults`.
template <typename T>
std::vector<std::string> FieldsAtDefault(const T& value, const T& defaults) {
  const std::vector<core::FieldDescription> now = core::DescribeConfig(value);
  const std::vector<core::FieldDescription> before = core::DescribeConfig(defaults);
  std::vector<std::string> same;
  for (std::size_t i = 0; i < now.size() && i < before.size(); ++i) {
    // a nested struct's own entry carries no value (its fields follow it)
    if (now[i].default_value.empty() && before[i].default_value.empty()) continue;
    if (now[i].default_value == before[i].default_value) same.push_back(now[i].path);
  }
  if (now.size() != before.size()) same.push_back("<different field counts>");
  return same;
}

template <typename T>
std::string ExpectFullRoundTrip(const T& value, const T& defaults) {
  EXPECT_EQ(FieldsAtDefault(value, defaults), std::vector<std::string>{})
      << "these fields still hold their defaults, so the round trip does not exercise them";
  const std::string text = core::SaveYamlString(value);
  T back;  // read in place (assigning a returned large aggregate trips GCC 12's
           // -Wmaybe-uninitialized)
  try {
    core::LoadYamlNode(core::ParseYaml(text, "round_trip.yaml"), "round_trip.yaml", "", &back);
  } catch (const std::exception& e) {
    ADD_FAILURE() << "reading back failed: " << e.what() << "\n" << text;
    return text;
  }
  EXPECT_EQ(core::SaveYamlString(back), text);
  if constexpr (internal::HasEquality<T>::value) {
    EXPECT_TRUE(back == value) << text;
  }
  return text;
}

/// ExpectFullRoundTrip against a default-constructed T.
template <typename T>
std::string ExpectFullRoundTrip(const T& value) {
  const T defaults;  // a named object: GCC 12 warns falsely about temporaries of large aggregates
  return ExpectFullRoundTrip(value, defaults);
}

}  // namespace rpd::test
