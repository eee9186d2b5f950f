// Minimal JSON text builder for the CLI's single-object outputs.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace safepath::posix {

class JsonWriter {
 public:
  JsonWriter& begin_object() {
    separate();
    text_ += '{';
    first_ = true;
    return *this;
  }
  JsonWriter& end_object() {
    text_ += '}';
    first_ = false;
    return *this;
  }
  JsonWriter& begin_array() {
    separate();
    text_ += '[';
    first_ = true;
    return *this;
  }
  JsonWriter& end_array() {
    text_ += ']';
    first_ = false;
    return *this;
  }
  JsonWriter& key(const char* name) {
    separate();
    append_string(name);
    text_ += ':';
    first_ = true;  // the value that follows needs no comma
    return *this;
  }
  JsonWriter& value(const std::string& s) {
    separate();
    append_string(s.c_str());
    return *this;
  }
  JsonWriter& value(const char* s) {
    separate();
    append_string(s);
    return *this;
  }
  JsonWriter& value(bool b) {
    separate();
    text_ += b ? "true" : "false";
    return *this;
  }
  JsonWriter& value(long long v) {
    separate();
    text_ += std::to_string(v);
    return *this;
  }
  JsonWriter& value(int v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(unsigned v) { return value(static_cast<long long>(v)); }
  JsonWriter& value(std::size_t v) { return value(static_cast<long long>(v)); }
  // Non-finite numbers have no JSON form; they are written as null.
  JsonWriter& value(double v, int decimals = 6) {
    separate();
    if (!std::isfinite(v)) {
      text_ += "null";
      return *this;
    }
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    text_ += buffer;
    return *this;
  }
  JsonWriter& null() {
    separate();
    text_ += "null";
    return *this;
  }

  const std::string& str() const { return text_; }

 private:
  void separate() {
    if (!first_) text_ += ',';
    first_ = false;
  }
  void append_string(const char* s) {
    text_ += '"';
    for (; *s; ++s) {
      const unsigned char c = static_cast<unsigned char>(*s);
      if (c == '"' || c == '\\') {
        text_ += '\\';
        text_ += static_cast<char>(c);
      } else if (c < 0x20) {
        char buffer[8];
        std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
        text_ += buffer;
      } else {
        text_ += static_cast<char>(c);
      }
    }
    text_ += '"';
  }

  std::string text_;
  bool first_ = true;
};

}  // namespace safepath::posix
