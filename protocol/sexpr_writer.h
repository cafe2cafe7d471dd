#pragma once
// SExprWriter: builds "(name v1 v2)(...)" text into one growing buffer, with numbers formatted
// as SimSpark's C++ ostreams print them (%g, 6 significant digits), so our messages read like
// the real server's and parse back with SExprTree / SExprReader.
//
//   SExprWriter w;
//   w.open("beam").number(-2).number(1).number(0).close();   // "(beam -2 1 0)"

#include <cstdint>
#include <string>
#include <string_view>

namespace scorpius::protocol {

class SExprWriter {
 public:
  // "(" or "(name"; a space is put before it only when `spaced` (the server writes both forms).
  SExprWriter& open();
  SExprWriter& open(std::string_view name, bool spaced = false);
  SExprWriter& close();
  // An atom, separated from a preceding atom or ')' by one space.
  SExprWriter& atom(std::string_view text);
  SExprWriter& number(double v);
  SExprWriter& integer(std::int64_t v);
  // Verbatim text, for exact reproductions of the server's spacing.
  SExprWriter& raw(std::string_view text);
  // "(name v)" for the common one-value predicates.
  SExprWriter& pair(std::string_view name, double v);
  SExprWriter& pair(std::string_view name, std::string_view v);

  [[nodiscard]] std::string_view view() const { return buffer_; }
  [[nodiscard]] std::size_t size() const { return buffer_.size(); }
  [[nodiscard]] int depth() const { return depth_; }
  std::string take();  // moves the text out and clears the writer
  void clear();
  void reserve(std::size_t bytes) { buffer_.reserve(bytes); }

 private:
  void separate();
  std::string buffer_;
  int depth_ = 0;
};

}  // namespace scorpius::protocol
