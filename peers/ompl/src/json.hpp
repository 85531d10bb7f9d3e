// A small JSON reader and writer for the external-planner protocol's messages: objects,
// arrays, numbers, strings, booleans and null. Enough for `hello`, `prepare`, `query` and `bye`;
// not a general-purpose library (no \u escapes beyond the basic plane are combined).
#pragma once

#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace json {

/// One JSON value. Numbers are doubles, as the protocol's coordinates are.
struct Value {
    enum class Kind { Null, Bool, Number, String, Array, Object };
    Kind kind = Kind::Null;
    bool boolean = false;
    double number = 0.0;
    std::string text;
    std::vector<Value> items;
    std::map<std::string, Value> fields;

    /// The field `key` of an object, or a null value when it is absent or this is no object.
    const Value &operator[](const std::string &key) const;
    bool is_number() const { return kind == Kind::Number; }
    bool is_string() const { return kind == Kind::String; }
    bool is_array() const { return kind == Kind::Array; }
    bool is_object() const { return kind == Kind::Object; }
};

/// Parses one JSON text; throws std::runtime_error naming the byte offset of a syntax error.
Value parse(const std::string &text);

/// `text` as a JSON string literal, quotes included.
std::string quote(const std::string &text);

/// `x` as a JSON number that reads back to the same double (`null` for a non-finite value).
std::string number(double x);

}  // namespace json
