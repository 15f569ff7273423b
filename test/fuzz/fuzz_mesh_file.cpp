// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

// Fuzzing the mesh readers of `afsm grade` (read_triangle_soup: Gmsh .msh 2.2 and 4.1 by the
// package's reader; .off, .obj, .stl, .ply by CGAL's) and the grading behind them. Every input
// must be read or refused with an error naming the file; what is read must be graded without
// a crash, its points finite, its corners among them. Anything else aborts.
//
// With -DAFSM_LIBFUZZER (clang, -fsanitize=fuzzer) this is a libFuzzer target, the format
// chosen by the first byte. Without it, the program is its own deterministic mutation driver:
//   afsm_fuzz_mesh COUNT SEED FILE...   mutate the FILEs COUNT times from SEED

#include "Text_mutator.h"

#include <CGAL/Advancing_front_surface_mesher/IO/read_triangle_soup.h>
#include <CGAL/Advancing_front_surface_mesher/Mesh_quality.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

namespace AFSM = CGAL::Advancing_front_surface_mesher;

const std::vector<std::string> extensions = {"msh", "off", "obj", "stl", "ply"};

std::string scratch(const std::string& ext) {
  return "/tmp/afsm_fuzz_mesh_" + std::to_string(::getpid()) + "." + ext;
}

[[noreturn]] void wrong(const std::string& what) {
  std::cerr << what << "\n";
  std::abort();
}

void check_read(const AFSM::Triangle_soup& s) {
  for (const auto& p : s.points)
    for (double x : p)
      if (!std::isfinite(x))
        wrong("read a point that is not finite");
  for (const auto& t : s.triangles)
    for (std::size_t v : t)
      if (v >= s.points.size())
        wrong("read a corner beyond the points");
  const AFSM::Mesh_quality q =
      AFSM::mesh_quality(s.points, s.triangles, [](const std::array<double, 3>&) { return 1.0; });
  if (q.triangles + q.degenerate_triangles > s.triangles.size() ||
      (q.triangles > 0 && !(q.gamma.min >= 0 && q.gamma.max <= 1 + 1e-9)))
    wrong("graded " + std::to_string(q.triangles) + " of " + std::to_string(s.triangles.size()) +
          " triangles, gamma in [" + std::to_string(q.gamma.min) + ", " +
          std::to_string(q.gamma.max) + "]");
}

// 0 read, 1 refused.
int read_one(const std::string& ext, const std::uint8_t* data, std::size_t size) {
  const std::string path = scratch(ext);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    check_read(AFSM::read_triangle_soup(path));
    return 0;
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).rfind(path + ":", 0) != 0)
      wrong(std::string("an error that does not name the file: ") + e.what());
    return 1;
  }
}

// Keywords and section names of the formats, and bad values.
const afsm_fuzz::Text_vocabulary& vocabulary() {
  static const afsm_fuzz::Text_vocabulary v{{"$MeshFormat\n4.1 0 8\n$EndMeshFormat\n",
                                             "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n",
                                             "$Nodes\n",
                                             "$EndNodes\n",
                                             "$Elements\n",
                                             "$EndElements\n",
                                             "1 1 1 1\n2 1 0 1\n",
                                             "2 1 2 4294967296\n",
                                             "OFF\n",
                                             "3 0 0 0\n",
                                             "4 0 1 2 3\n",
                                             "f 1 2 3\n",
                                             "f -1 -2 -3\n",
                                             "v nan 0 0\n",
                                             "v 1e308 0 0\n",
                                             "vn 0 0 1\n",
                                             "facet normal 0 0 1\n",
                                             "endfacet\n",
                                             "element vertex 4294967295\n",
                                             "element face 99999999\n",
                                             "property list uchar int",
                                             "end_header\n",
                                             "format ascii 1.0\n",
                                             "format binary_big_endian 1.0\n",
                                             "\n",
                                             " ",
                                             "\r",
                                             "-",
                                             "#"},
                                            {"nan", "1e308", "-1e308", "0", "-3", "1e-320", "inf",
                                             "99999999999999999999", "4294967297",
                                             "18446744073709551615", "2147483648"},
                                            ""};
  return v;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 0)
    read_one(extensions[data[0] % extensions.size()], data + 1, size - 1);
  return 0;
}

#ifndef AFSM_LIBFUZZER
int main(int argc, char** argv) {
  if (argc < 4) {
    std::cerr << "usage: afsm_fuzz_mesh COUNT SEED FILE...\n";
    return 1;
  }
  const long count = std::atol(argv[1]);
  std::mt19937_64 rng(std::strtoull(argv[2], nullptr, 10));
  std::vector<std::pair<std::string, std::string>> seeds; // (extension, content)
  for (int i = 3; i < argc; ++i) {
    const std::string name = argv[i];
    std::ifstream in(name, std::ios::binary);
    if (!in)
      wrong(name + ": cannot open the seed");
    seeds.push_back({name.substr(name.find_last_of('.') + 1),
                     std::string(std::istreambuf_iterator<char>(in), {})});
  }
  const auto start = std::chrono::steady_clock::now();
  long read = 0, refused = 0;
  for (long n = 0; n < count; ++n) {
    const auto& [ext, content] = seeds[std::size_t(n) % seeds.size()];
    const std::string input = afsm_fuzz::mutate(content, vocabulary(), rng);
    const auto t0 = std::chrono::steady_clock::now();
    (read_one(ext, reinterpret_cast<const std::uint8_t*>(input.data()), input.size()) == 0
         ? read
         : refused)++;
    // A slow input is a hang in waiting: kept to be looked at.
    if (const double s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        s > 1) {
      const std::string keep = "afsm_fuzz_mesh_slow_" + std::to_string(n) + "." + ext;
      std::ofstream(keep, std::ios::binary) << input;
      std::printf("mutant %ld took %.1f s: kept as %s\n", n, s, keep.c_str());
    }
  }
  for (const std::string& ext : extensions)
    std::remove(scratch(ext).c_str());
  std::printf("%ld mesh files (%ld read, %ld refused with the file named) in %.1f s\n", count, read,
              refused,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return 0;
}
#endif
