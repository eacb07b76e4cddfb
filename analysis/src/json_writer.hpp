#pragma once
// Just enough JSON output for fits.json: objects, arrays, numbers (NaN/inf -> null), strings.
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

namespace dilatant::analysis::detail {

inline std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", v);
  return text;
}

inline std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof(esc), "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(ch)));
      out += esc;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// Writes "key": value pairs with commas and indentation handled.
class JsonObject {
 public:
  explicit JsonObject(std::ostringstream& out, int indent = 0) : out_(out), indent_(indent) { out_ << "{"; }
  void raw(const std::string& key, const std::string& value) {
    out_ << (first_ ? "\n" : ",\n") << std::string(static_cast<std::size_t>(indent_ + 2), ' ') << json_string(key)
         << ": " << value;
    first_ = false;
  }
  void number(const std::string& key, double v) { raw(key, json_number(v)); }
  void text(const std::string& key, const std::string& v) { raw(key, json_string(v)); }
  void boolean(const std::string& key, bool v) { raw(key, v ? "true" : "false"); }
  void close() { out_ << "\n" << std::string(static_cast<std::size_t>(indent_), ' ') << "}"; }
  int child_indent() const { return indent_ + 2; }

 private:
  std::ostringstream& out_;
  int indent_;
  bool first_ = true;
};

}  // namespace dilatant::analysis::detail
