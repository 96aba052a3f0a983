// A minimal streaming JSON writer: objects, arrays, strings (escaped, invalid UTF-8
// replaced), numbers (non-finite ones as null), booleans and null.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hbcli {

class JsonWriter {
 public:
  JsonWriter &begin_object();
  JsonWriter &end_object();
  JsonWriter &begin_array();
  JsonWriter &end_array();
  JsonWriter &key(const std::string &k);
  JsonWriter &value(const std::string &s);
  JsonWriter &value(const char *s) { return value(std::string(s ? s : "")); }
  JsonWriter &value(double d);
  JsonWriter &value(int64_t i);
  JsonWriter &value(int i) { return value(int64_t(i)); }
  JsonWriter &value(bool b);
  JsonWriter &null();
  template <class T>
  JsonWriter &value(const std::optional<T> &v) { return v ? value(*v) : null(); }
  // key + value in one call.
  template <class T>
  JsonWriter &field(const std::string &k, const T &v) { key(k); return value(v); }

  const std::string &str() const { return out_; }
  static std::string escape(const std::string &s);  // with the quotes

 private:
  void before_value();
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

}  // namespace hbcli
