#include "protocol/sexpr_writer.h"

#include <charconv>

#include "protocol/sexpr_number.h"

namespace scorpius::protocol {

void SExprWriter::separate() {
  if (!buffer_.empty() && buffer_.back() != '(' && buffer_.back() != ' ') buffer_.push_back(' ');
}

SExprWriter& SExprWriter::open() {
  buffer_.push_back('(');
  ++depth_;
  return *this;
}

SExprWriter& SExprWriter::open(std::string_view name, bool spaced) {
  if (spaced) separate();
  buffer_.push_back('(');
  buffer_.append(name);
  ++depth_;
  return *this;
}

SExprWriter& SExprWriter::close() {
  buffer_.push_back(')');
  --depth_;
  return *this;
}

SExprWriter& SExprWriter::atom(std::string_view text) {
  separate();
  buffer_.append(text);
  return *this;
}

SExprWriter& SExprWriter::number(double v) {
  separate();
  appendNumber(buffer_, v);
  return *this;
}

SExprWriter& SExprWriter::integer(std::int64_t v) {
  separate();
  char buf[24];
  auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;  // 24 bytes hold any int64
  buffer_.append(buf, ptr);
  return *this;
}

SExprWriter& SExprWriter::raw(std::string_view text) {
  buffer_.append(text);
  return *this;
}

SExprWriter& SExprWriter::pair(std::string_view name, double v) {
  return open(name).number(v).close();
}

SExprWriter& SExprWriter::pair(std::string_view name, std::string_view v) {
  return open(name).atom(v).close();
}

std::string SExprWriter::take() {
  std::string out = std::move(buffer_);
  clear();
  return out;
}

void SExprWriter::clear() {
  buffer_.clear();
  depth_ = 0;
}

}  // namespace scorpius::protocol
