// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

// Fuzzing the sizing-file reader of `afsm mesh --sizing` (YAML sources, Cartesian background,
// tetrahedral background grid). Every input must be read or refused with an error naming the
// file (or the grid file it names); what is read must give positive, finite sizes. Anything
// else aborts.
//
// With -DAFSM_LIBFUZZER (clang, -fsanitize=fuzzer) this is a libFuzzer target. Without it, the
// program is its own deterministic mutation driver:
//   afsm_fuzz_sizing COUNT SEED FILE...   mutate the FILEs COUNT times from SEED

#include "../../src/Sizing_file.h"
#include "Text_mutator.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Reader = afsm_tool::Sizing_file_reader<K>;

const std::string& scratch() {
  static const std::string path = "/tmp/afsm_fuzz_sizing_" + std::to_string(::getpid()) + ".yaml";
  return path;
}

void check_size(double h, const char* what) {
  if (!(h > 0) || !std::isfinite(h)) {
    std::cerr << "accepted a sizing file whose " << what << " is " << h << "\n";
    std::abort();
  }
}

// 0 read, 1 refused.
int read_one(const std::uint8_t* data, std::size_t size) {
  {
    std::ofstream out(scratch(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    const Reader::Result r = Reader(scratch()).read_all();
    check_size(CGAL::to_double(r.sources.background()), "background");
    for (const K::Point_3& p :
         {K::Point_3(0, 0, 0), K::Point_3(1, 2, 3), K::Point_3(-50, 7, 1e3)}) {
      check_size(CGAL::to_double(r.sources.spacing(p)), "size at a point");
      if (r.grid)
        check_size(CGAL::to_double(r.grid->spacing(p)), "grid size at a point");
      if (r.cartesian)
        check_size(CGAL::to_double(r.cartesian->spacing(p)), "Cartesian size at a point");
    }
    return 0;
  } catch (const std::runtime_error& e) {
    // The sizing file, or the grid file it names, is named first.
    const std::string what = e.what();
    if (what.empty() || what[0] != '/' || what.find(": ") == std::string::npos) {
      std::cerr << "an error that does not name the file: " << e.what() << "\n";
      std::abort();
    }
    return 1;
  }
}

// YAML's own tokens, and keys and lists of the sizing formats with bad values.
const afsm_fuzz::Text_vocabulary& vocabulary() {
  static const afsm_fuzz::Text_vocabulary v{
      {"[",
       "]",
       "{",
       "}",
       ":",
       "- ",
       ",",
       "\n",
       " ",
       "nan",
       ".nan",
       "-.inf",
       ".inf",
       "1e308",
       "-1e308",
       "0",
       "-1",
       "1e-320",
       "18446744073709551617",
       "*a",
       "&a ",
       "!!binary ",
       "? ",
       "'",
       "\"",
       "#",
       "|",
       ">",
       "~",
       "null",
       "[[[[[[[[",
       "background_grid: /dev/zero\n",
       "background_grid: .\n",
       "sources: 7\n",
       "tetrahedra: [[0, 0, 0, 0]]\n",
       "nodes: [[0, 0, 0, 1], [1e308, 0, 0, 1], [0, 1, 0, 1], [0, 0, 1, 1]]\n"},
      {".nan", "1e308", "-1e308", "0", "-3", "1e-320", ".inf", "99999999999999999999",
       "4294967297"},
      "[{"};
  return v;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  read_one(data, size);
  return 0;
}

#ifndef AFSM_LIBFUZZER
int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: afsm_fuzz_sizing COUNT SEED FILE...\n";
    return 1;
  }
  const long count = std::atol(argv[1]);
  std::mt19937_64 rng(std::strtoull(argv[2], nullptr, 10));
  std::vector<std::string> seeds;
  for (int i = 3; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    seeds.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const auto start = std::chrono::steady_clock::now();
  long read = 0, refused = 0;
  for (long n = 0; n < count; ++n) {
    const std::string input =
        afsm_fuzz::mutate(seeds[std::size_t(n) % seeds.size()], vocabulary(), rng);
    (read_one(reinterpret_cast<const std::uint8_t*>(input.data()), input.size()) == 0 ? read
                                                                                      : refused)++;
  }
  std::remove(scratch().c_str());
  std::printf("%ld sizing files (%ld read, %ld refused with the file named) in %.1f s\n", count,
              read, refused,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
#endif
