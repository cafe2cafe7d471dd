#pragma once
// SExprReader: a pull tokenizer over a byte buffer, zero-copy. Tokens are '(' ')' and atoms
// (runs of bytes other than whitespace and parentheses); whitespace between tokens is optional,
// as on the SimSpark wire (simspark-protocols.md section 1). The hot monitor path walks a
// message with it directly; SExprTree (sexpr.h) builds a tree with the same rules. next() is
// inline because it runs once per token of every monitor message (bench/parse).

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "protocol/sexpr_number.h"
#include "soccer/result.h"

namespace scorpius::protocol {

inline constexpr std::size_t kDefaultMaxDepth = 64;

// "<source>: byte <offset>: <what>", the one-line error form of every protocol reader.
Error makeError(std::string_view source, std::size_t offset, std::string_view what);

// Byte classes of the tokenizer. Control bytes other than whitespace are never part of a
// SimSpark message, so they are reported instead of being folded into atoms.
enum class ByteClass : std::uint8_t { Atom, Space, Open, Close, Invalid };

constexpr std::array<ByteClass, 256> makeByteClassTable() {
  std::array<ByteClass, 256> t{};
  for (std::size_t c = 0; c < 256; ++c) {
    t[c] = (c < 0x20 || c == 0x7f) ? ByteClass::Invalid : ByteClass::Atom;
  }
  for (unsigned char c : {' ', '\t', '\n', '\r', '\f', '\v'}) t[c] = ByteClass::Space;
  t[static_cast<unsigned char>('(')] = ByteClass::Open;
  t[static_cast<unsigned char>(')')] = ByteClass::Close;
  return t;
}
inline constexpr std::array<ByteClass, 256> kByteClass = makeByteClassTable();

inline ByteClass classify(char c) {
  return kByteClass[static_cast<unsigned char>(c)];
}

class SExprReader {
 public:
  enum class Token : std::uint8_t { Open, Close, Atom, End, Error };

  explicit SExprReader(std::string_view text, std::size_t maxDepth = kDefaultMaxDepth)
      : text_(text), maxDepth_(maxDepth) {}

  // Advances to the next token. End is returned once the input is used up with every list
  // closed; Error (with problem() and offset()) for a bad byte, an unmatched ')', an unclosed
  // '(' at the end, or nesting deeper than maxDepth. After Error, next() keeps returning Error.
  Token next() {
    if (failed_) return Token::Error;
    const char* s = text_.data();
    const std::size_t n = text_.size();
    std::size_t p = pos_;
    while (p < n && classify(s[p]) == ByteClass::Space) ++p;
    tokenOffset_ = p;
    if (p == n) {
      pos_ = p;
      return depth_ == 0 ? Token::End : failUnclosed();
    }
    switch (classify(s[p])) {
      case ByteClass::Open:
        if (depth_ >= maxDepth_) return failTooDeep();
        ++depth_;
        pos_ = p + 1;
        return Token::Open;
      case ByteClass::Close:
        if (depth_ == 0) return failStrayClose();
        --depth_;
        pos_ = p + 1;
        return Token::Close;
      case ByteClass::Invalid:
        return failBadByte();
      case ByteClass::Atom:
      case ByteClass::Space:
        break;
    }
    const std::size_t start = p;
    while (p < n && classify(s[p]) == ByteClass::Atom) ++p;
    atom_ = std::string_view(s + start, p - start);
    pos_ = p;
    return Token::Atom;
  }

  // next(), and when the token is an atom, its value as a float in `value` (`numeric` false
  // when it is not a number). Short decimals ("0.0402764", "-1") are converted while they are
  // scanned; other forms ("-8.74228e-08", "nan") go through parseFloat.
  Token nextFloat(float& value, bool& numeric) {
    if (!failed_) {
      const char* s = text_.data();
      const std::size_t n = text_.size();
      std::size_t p = pos_;
      while (p < n && classify(s[p]) == ByteClass::Space) ++p;
      if (scanShortDecimal(s, n, p, value)) {
        numeric = true;
        return Token::Atom;
      }
    }
    const Token t = next();
    if (t == Token::Atom) {
      const auto v = parseFloat(atom_);
      numeric = v.has_value();
      if (numeric) value = *v;
    }
    return t;
  }

  // next(), and when the token is an atom of scanShortDouble's form ([-]digits[.digits], at most
  // 15 digits: the "%.2f" numbers of perceptor messages), its value in `value` with `isShort`
  // true: the digits are converted while the atom is scanned, so its bytes are read once. Any
  // other token (another atom form too) comes from next() with `isShort` false; the value is
  // the one scanShortDouble gives for the atom.
  Token nextShortDouble(double& value, bool& isShort) {
    isShort = false;
    if (!failed_) {
      const char* s = text_.data();
      const std::size_t n = text_.size();
      std::size_t p = pos_;
      while (p < n && classify(s[p]) == ByteClass::Space) ++p;
      if (scanShortDoubleAt(s, n, p, value)) {
        isShort = true;
        return Token::Atom;
      }
    }
    return next();
  }

  // Skips tokens until depth() == depth (e.g. the rest of a list just opened: pass the depth
  // before its '('). Returns false on a syntax error.
  bool skipToDepth(std::size_t depth);

  [[nodiscard]] std::string_view atom() const { return atom_; }
  [[nodiscard]] std::size_t offset() const { return tokenOffset_; }
  [[nodiscard]] std::size_t depth() const { return depth_; }
  [[nodiscard]] bool failed() const { return failed_; }
  [[nodiscard]] std::string_view problem() const { return problem_; }
  [[nodiscard]] std::string_view text() const { return text_; }
  [[nodiscard]] Error error(std::string_view source) const;

  // Marks a grammar error found by the caller at the current token (keeps an earlier one).
  Token fail(std::string problem);

 private:
  // A short decimal that ends at a delimiter, converted while scanned (scanFloatFast).
  bool scanShortDecimal(const char* s, std::size_t n, std::size_t p, float& value) {
    const std::size_t start = p;
    if (!scanFloatFast(s, n, p, value)) return false;
    if (p < n && classify(s[p]) != ByteClass::Space && classify(s[p]) != ByteClass::Open &&
        classify(s[p]) != ByteClass::Close) {
      return false;  // more atom follows: not a plain number
    }
    tokenOffset_ = start;
    atom_ = std::string_view(s + start, p - start);
    pos_ = p;
    return true;
  }

  // scanShortDouble on the atom that starts at s[p], when it has that form and ends at a
  // delimiter; on success the atom is the current token.
  bool scanShortDoubleAt(const char* s, std::size_t n, std::size_t p, double& value) {
    static constexpr double kPow10[16] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                          1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
    const std::size_t start = p;
    const bool negative = p < n && s[p] == '-';
    p += negative ? 1 : 0;
    std::uint64_t m = 0;
    int digits = 0;
    int fraction = -1;  // digits after the '.', -1 before it
    for (; p < n; ++p) {
      const char c = s[p];
      if (c >= '0' && c <= '9') {
        if (++digits > 15) return false;
        m = m * 10 + static_cast<std::uint64_t>(c - '0');
        fraction += fraction >= 0 ? 1 : 0;
      } else if (c == '.' && fraction < 0) {
        fraction = 0;
      } else if (classify(c) == ByteClass::Atom) {
        return false;  // more atom follows: not this form
      } else {
        break;  // the atom ends here, as in next() (a bad byte is next()'s error after it)
      }
    }
    if (digits == 0) return false;
    const double v = static_cast<double>(m) / kPow10[fraction < 0 ? 0 : fraction];
    value = negative ? -v : v;
    tokenOffset_ = start;
    atom_ = std::string_view(s + start, p - start);
    pos_ = p;
    return true;
  }

  // Cold paths, out of line.
  Token failUnclosed();
  Token failTooDeep();
  Token failStrayClose();
  Token failBadByte();

  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t tokenOffset_ = 0;
  std::size_t depth_ = 0;
  std::size_t maxDepth_;
  std::string_view atom_;
  std::string problem_;
  bool failed_ = false;
};

}  // namespace scorpius::protocol
