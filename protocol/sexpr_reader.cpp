#include "protocol/sexpr_reader.h"

namespace scorpius::protocol {
namespace {

std::string hexByte(unsigned char c) {
  constexpr std::string_view kDigits = "0123456789abcdef";
  std::string s = "0x";
  s += kDigits[c >> 4];
  s += kDigits[c & 0xf];
  return s;
}

}  // namespace

Error makeError(std::string_view source, std::size_t offset, std::string_view what) {
  std::string m;
  m.reserve(source.size() + what.size() + 24);
  m.append(source).append(": byte ").append(std::to_string(offset)).append(": ").append(what);
  return Error{std::move(m)};
}

SExprReader::Token SExprReader::fail(std::string problem) {
  if (!failed_) {
    failed_ = true;
    problem_ = std::move(problem);
  }
  return Token::Error;
}

// The innermost unmatched '(' is found again only now (scanning back from the end), so the
// hot path keeps no stack of offsets.
SExprReader::Token SExprReader::failUnclosed() {
  std::size_t open = 0;
  std::size_t closes = 0;
  for (std::size_t i = text_.size(); i-- > 0;) {
    const ByteClass c = classify(text_[i]);
    if (c == ByteClass::Close) ++closes;
    if (c == ByteClass::Open) {
      if (closes == 0) {
        open = i;
        break;
      }
      --closes;
    }
  }
  return fail("expected ')' to close '(' at byte " + std::to_string(open) + ", found end of input");
}

SExprReader::Token SExprReader::failTooDeep() {
  return fail("nesting deeper than " + std::to_string(maxDepth_) + " levels");
}

SExprReader::Token SExprReader::failStrayClose() {
  return fail("unexpected ')' with no open list");
}

SExprReader::Token SExprReader::failBadByte() {
  return fail("unexpected byte " + hexByte(static_cast<unsigned char>(text_[tokenOffset_])));
}

bool SExprReader::skipToDepth(std::size_t depth) {
  while (depth_ > depth) {
    if (next() == Token::Error) return false;
  }
  return !failed_;
}

Error SExprReader::error(std::string_view source) const {
  return makeError(source, tokenOffset_, problem_);
}

}  // namespace scorpius::protocol
