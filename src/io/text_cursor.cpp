// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Tokenising text mesh formats (PLY ASCII, OFF, OBJ, STL ASCII) without copying the file.

#include "polygon_soup.h"

#include <algorithm>
#include <charconv>

namespace prominent::io::internal {

namespace {
bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}
}  // namespace

bool parse_double(std::string_view token, double& value) {
  if (token.empty()) return false;
  const char* first = token.data();
  const char* last = first + token.size();
  if (*first == '+') ++first;  // from_chars rejects a leading '+', which some exporters write
  const auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last;
}

bool parse_integer(std::string_view token, std::int64_t& value) {
  if (token.empty()) return false;
  const char* first = token.data();
  const char* last = first + token.size();
  if (*first == '+') ++first;
  const auto [end, error] = std::from_chars(first, last, value);
  return error == std::errc() && end == last;
}

bool Text_cursor::skip_blanks() {
  while (position_ != end_) {
    const char c = *position_;
    if (is_blank(c)) {
      ++position_;
    } else if (comment_ != '\0' && c == comment_) {
      position_ = std::find(position_, end_, '\n');
    } else {
      return c == '\n';
    }
  }
  return true;
}

bool Text_cursor::skip_whitespace() {
  while (true) {
    skip_blanks();
    if (position_ == end_) return false;
    if (*position_ != '\n') return true;
    ++position_;
  }
}

void Text_cursor::skip_line() {
  position_ = std::find(position_, end_, '\n');
  if (position_ != end_) ++position_;
}

std::string_view Text_cursor::next_token_on_line() {
  if (skip_blanks()) return {};
  const char* first = position_;
  while (position_ != end_ && !is_blank(*position_) && *position_ != '\n' &&
         !(comment_ != '\0' && *position_ == comment_))
    ++position_;
  return std::string_view(first, static_cast<std::size_t>(position_ - first));
}

std::string_view Text_cursor::next_token() {
  if (!skip_whitespace()) return {};
  return next_token_on_line();
}

bool Text_cursor::read_double(double& value) {
  return parse_double(next_token(), value);
}

bool Text_cursor::read_integer(std::int64_t& value) {
  return parse_integer(next_token(), value);
}

std::size_t Text_cursor::line_number(const char* begin) const {
  return 1 + static_cast<std::size_t>(std::count(begin, position_, '\n'));
}

}  // namespace prominent::io::internal
