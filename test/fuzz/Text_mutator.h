// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TEST_FUZZ_TEXT_MUTATOR_H
#define CGAL_AFSM_TEST_FUZZ_TEXT_MUTATOR_H

// Mutants of a text input file for the fuzz drivers: bytes flipped, tokens of the format
// inserted, lines dropped or repeated, numbers made NaN, infinite, huge, zero or negative,
// the text cut, brackets nested deeply. A function of the random engine's state only.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace afsm_fuzz {

struct Text_vocabulary {
  std::vector<std::string> tokens;  ///< inserted anywhere
  std::vector<std::string> numbers; ///< put in place of a number
  std::string openers;              ///< repeated to nest deeply
};

inline void repeat_or_drop_line(std::string& s, std::mt19937_64& rng) {
  std::vector<std::string> lines;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  if (lines.empty())
    return;
  const std::size_t i = std::size_t(rng() % lines.size());
  if (rng() % 2)
    lines.erase(lines.begin() + std::ptrdiff_t(i));
  else
    lines.insert(lines.begin() + std::ptrdiff_t(i), lines[i]);
  s.clear();
  for (const std::string& l : lines)
    s += l + "\n";
}

inline void replace_number(std::string& s, const std::vector<std::string>& numbers,
                           std::mt19937_64& rng) {
  std::vector<std::size_t> starts;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (std::isdigit(static_cast<unsigned char>(s[i])) &&
        (i == 0 || !std::isalnum(static_cast<unsigned char>(s[i - 1]))))
      starts.push_back(i);
  if (starts.empty() || numbers.empty())
    return;
  const std::size_t a = starts[std::size_t(rng() % starts.size())];
  std::size_t b = a;
  while (b < s.size() && (std::isalnum(static_cast<unsigned char>(s[b])) || s[b] == '.' ||
                          s[b] == '-' || s[b] == '+'))
    ++b;
  s.replace(a, b - a, numbers[std::size_t(rng() % numbers.size())]);
}

/// One mutant of `s`: one to four edits.
inline std::string mutate(std::string s, const Text_vocabulary& v, std::mt19937_64& rng) {
  const auto pick = [&](std::size_t n) { return std::size_t(rng() % std::max<std::size_t>(n, 1)); };
  const int edits = 1 + int(rng() % 4);
  for (int k = 0; k < edits; ++k) {
    switch (rng() % 6) {
    case 0: // flip bytes
      for (int i = 0; i < 1 + int(rng() % 8) && !s.empty(); ++i)
        s[pick(s.size())] = char(rng() % 256);
      break;
    case 1:
      if (!v.tokens.empty())
        s.insert(pick(s.size() + 1), v.tokens[pick(v.tokens.size())]);
      break;
    case 2:
      repeat_or_drop_line(s, rng);
      break;
    case 3:
      replace_number(s, v.numbers, rng);
      break;
    case 4: // cut
      s.resize(pick(s.size() + 1));
      break;
    default: // nest deeply
      if (!v.openers.empty())
        s.insert(pick(s.size() + 1),
                 std::string(1 + pick(300), v.openers[std::size_t(rng() % v.openers.size())]));
      break;
    }
  }
  return s;
}

} // namespace afsm_fuzz

#endif
