#pragma once
// Checked access to a JSON document with the place of every value, so that a
// message says "session.json: tests[1].pairs[3].b: ..." (private to core).
#include <cstdint>
#include <initializer_list>
#include <string>

#include <nlohmann/json.hpp>

#include "lfview/util/error.hpp"

namespace lf::detail {

class JsonPlace {
 public:
  JsonPlace(const nlohmann::json& value, std::string source, std::string where)
      : value_(value), source_(std::move(source)), where_(std::move(where)) {}

  const nlohmann::json& value() const { return value_; }
  const std::string& where() const { return where_; }

  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(source_ + ": " + (where_.empty() ? "" : where_ + ": ") + problem);
  }

  bool has(const char* key) const { return value_.is_object() && value_.contains(key); }
  JsonPlace operator[](const char* key) const {  // a required member
    if (!value_.is_object()) fail("expected an object");
    if (!value_.contains(key)) fail(std::string("missing \"") + key + "\"");
    return {value_.at(key), source_, where_.empty() ? key : where_ + "." + key};
  }
  JsonPlace operator[](size_t index) const {
    return {value_.at(index), source_, where_ + "[" + std::to_string(index) + "]"};
  }
  JsonPlace member(const std::string& key) const {
    return {value_.at(key), source_, where_.empty() ? key : where_ + "." + key};
  }

  const nlohmann::json& object(std::initializer_list<const char*> allowed) const {
    if (!value_.is_object()) fail("expected an object, got " + type_name());
    for (auto it = value_.begin(); it != value_.end(); ++it) {
      bool known = false;
      for (const char* k : allowed) known = known || it.key() == k;
      if (!known) {
        std::string list;
        for (const char* k : allowed) list += std::string(list.empty() ? "" : ", ") + k;
        fail("unknown key \"" + it.key() + "\" (valid: " + list + ")");
      }
    }
    return value_;
  }
  const nlohmann::json& array(bool allow_empty) const {
    if (!value_.is_array()) fail("expected an array, got " + type_name());
    if (!allow_empty && value_.empty()) fail("the list is empty");
    return value_;
  }
  std::string string() const {
    if (!value_.is_string()) fail("expected a string, got " + type_name());
    return value_.get<std::string>();
  }
  int64_t integer(int64_t lo, int64_t hi) const {
    if (!value_.is_number_integer()) fail("expected an integer, got " + type_name());
    const int64_t v = value_.is_number_unsigned() && value_.get<uint64_t>() > uint64_t(INT64_MAX)
                          ? INT64_MAX
                          : value_.get<int64_t>();
    if (v < lo || v > hi)
      fail(std::to_string(v) + " is out of range (" + std::to_string(lo) + ".." + std::to_string(hi) + ")");
    return v;
  }
  std::string type_name() const {
    std::string t = value_.type_name();
    return value_.is_primitive() && !value_.is_null() ? t + " " + value_.dump() : t;
  }

 private:
  const nlohmann::json& value_;
  std::string source_, where_;
};

}  // namespace lf::detail
