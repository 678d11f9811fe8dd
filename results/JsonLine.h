#pragma once
// One flat JSON object per line, written field by field (numbers with ten significant digits; not finite
// numbers as null).
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>

namespace pdamp {

class JsonLine {
public:
  JsonLine& number(const std::string& key, double v) { return raw(key, numberText(v)); }
  // An array of numbers, each written as number() writes it.
  JsonLine& numbers(const std::string& key, std::initializer_list<double> vs) {
    std::string a = "[";
    for (double v : vs) a += (a.size() > 1 ? "," : "") + numberText(v);
    return raw(key, a + "]");
  }
  JsonLine& integer(const std::string& key, long v) { return raw(key, std::to_string(v)); }
  JsonLine& text(const std::string& key, const std::string& v) {
    std::string q = "\"";
    for (char c : v) {
      if (c == '"' || c == '\\') {
        q += '\\';
        q += c;
      } else if (static_cast<unsigned char>(c) < 0x20) { // control characters as \u00XX
        char esc[8];
        std::snprintf(esc, sizeof esc, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
        q += esc;
      } else {
        q += c;
      }
    }
    return raw(key, q + "\"");
  }
  JsonLine& raw(const std::string& key, const std::string& value) {
    body_ += (body_.empty() ? "" : ",") + std::string("\"") + key + "\":" + value;
    return *this;
  }
  std::string str() const { return "{" + body_ + "}"; }

private:
  static std::string numberText(double v) {
    char buf[64];
    if (std::isfinite(v))
      std::snprintf(buf, sizeof buf, "%.10g", v);
    else
      std::snprintf(buf, sizeof buf, "null");
    return buf;
  }
  std::string body_;
};

} // namespace pdamp
