// A small JSON value with a strict parser and a writer. Core needs JSON for
// marker-set definitions and the CLI's machine-readable output; the standard
// library has none and core may depend on nothing else.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

namespace md::json {

class Value;
using Array = std::vector<Value>;
// Keys keep insertion order so written files stay readable and stable.
using Object = std::vector<std::pair<std::string, Value>>;

class ParseError : public std::runtime_error {
 public:
  ParseError(const std::string& what, int line, int column);
  int line() const { return line_; }
  int column() const { return column_; }

 private:
  int line_, column_;
};

class Value {
 public:
  using Storage = std::variant<std::nullptr_t, bool, double, std::string, std::shared_ptr<Array>,
                               std::shared_ptr<Object>>;

  Value() : v_(nullptr) {}
  Value(std::nullptr_t) : v_(nullptr) {}
  Value(bool b) : v_(b) {}
  Value(double d) : v_(d) {}
  Value(int i) : v_(static_cast<double>(i)) {}
  Value(int64_t i) : v_(static_cast<double>(i)) {}
  Value(size_t i) : v_(static_cast<double>(i)) {}
  Value(const char* s) : v_(std::string(s)) {}
  Value(std::string s) : v_(std::move(s)) {}
  Value(Array a) : v_(std::make_shared<Array>(std::move(a))) {}
  Value(Object o) : v_(std::make_shared<Object>(std::move(o))) {}

  bool isNull() const { return std::holds_alternative<std::nullptr_t>(v_); }
  bool isBool() const { return std::holds_alternative<bool>(v_); }
  bool isNumber() const { return std::holds_alternative<double>(v_); }
  bool isString() const { return std::holds_alternative<std::string>(v_); }
  bool isArray() const { return std::holds_alternative<std::shared_ptr<Array>>(v_); }
  bool isObject() const { return std::holds_alternative<std::shared_ptr<Object>>(v_); }

  // Typed access; throws std::runtime_error naming the expected type.
  bool asBool() const;
  double asNumber() const;
  int64_t asInt() const;
  const std::string& asString() const;
  const Array& asArray() const;
  Array& asArray();
  const Object& asObject() const;
  Object& asObject();

  // Object lookup: nullptr when absent (or not an object).
  const Value* find(const std::string& key) const;
  // Object lookup that throws "missing key 'k'" when absent.
  const Value& at(const std::string& key) const;
  // Appends or replaces a key of an object value.
  void set(const std::string& key, Value v);

 private:
  Storage v_;
};

Value parse(const std::string& text);

// indent < 0: compact on one line; otherwise pretty with that many spaces.
std::string write(const Value& v, int indent = -1);

}  // namespace md::json
