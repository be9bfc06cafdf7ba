// A small JSON value for the output files: objects keep insertion order, numbers print with 9
// significant digits (locale-independent), non-finite numbers become null.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace hallway::harness {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };

  Json() = default;
  Json(bool b) : type_(Type::kBool), bool_(b) {}                        // NOLINT: implicit by design
  Json(double d) : type_(Type::kNumber), number_(d) {}                  // NOLINT
  Json(int i) : Json(double(i)) {}                                      // NOLINT
  Json(long long i) : Json(double(i)) {}                                // NOLINT
  Json(unsigned long long i) : Json(double(i)) {}                       // NOLINT
  Json(unsigned long i) : Json(double(i)) {}                            // NOLINT
  Json(const char* s) : type_(Type::kString), string_(s) {}             // NOLINT
  Json(std::string s) : type_(Type::kString), string_(std::move(s)) {}  // NOLINT

  static Json object() {
    Json j;
    j.type_ = Type::kObject;
    return j;
  }
  static Json array() {
    Json j;
    j.type_ = Type::kArray;
    return j;
  }

  // Object member (inserted when absent); the value becomes an object if it was null.
  Json& operator[](const std::string& key);
  void push_back(Json value);  // array element; a null value becomes an array

  std::string dump(int indent = 2) const;

 private:
  void dump_to(std::string& out, int indent, int depth) const;

  Type type_ = Type::kNull;
  bool bool_ = false;
  double number_ = 0.0;
  std::string string_;
  std::vector<Json> items_;
  std::vector<std::pair<std::string, Json>> members_;
};

}  // namespace hallway::harness
