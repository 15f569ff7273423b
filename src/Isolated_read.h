// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TOOL_ISOLATED_READ_H
#define CGAL_AFSM_TOOL_ISOLATED_READ_H

// Reading a CAD file in a child process. OpenCASCADE's STEP, IGES and BREP readers dereference
// missing entities of malformed files and loop on corrupted numbers; neither can be caught in
// the process that runs them (a segmentation fault is no exception, an endless loop no error).
// The child reads, heals and sews, and sends the shape back in OpenCASCADE's binary format
// (exact: the same doubles, the same order of sub-shapes, so the same mesh); the parent names
// the file and the reason when the child dies or runs past its time.

#include <CGAL/Advancing_front_surface_mesher/OCCT/read_cad.h>

#include <BinTools.hxx>

#include <poll.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace afsm_tool {

namespace isolated {

namespace AFSM = CGAL::Advancing_front_surface_mesher;

inline void put(std::ostream& os, std::uint64_t x) {
  os.write(reinterpret_cast<char*>(&x), 8);
}
inline void put(std::ostream& os, double x) {
  os.write(reinterpret_cast<char*>(&x), 8);
}
inline void put(std::ostream& os, const std::string& s) {
  put(os, std::uint64_t(s.size()));
  os.write(s.data(), std::streamsize(s.size()));
}
inline void put(std::ostream& os, const std::vector<std::string>& v) {
  put(os, std::uint64_t(v.size()));
  for (const std::string& s : v)
    put(os, s);
}

struct Input {
  std::istream& is;
  std::uint64_t u() {
    std::uint64_t x = 0;
    if (!is.read(reinterpret_cast<char*>(&x), 8))
      throw std::runtime_error("truncated");
    return x;
  }
  double d() {
    double x = 0;
    if (!is.read(reinterpret_cast<char*>(&x), 8))
      throw std::runtime_error("truncated");
    return x;
  }
  std::string s() {
    const std::uint64_t n = u();
    if (n > (std::uint64_t(1) << 32))
      throw std::runtime_error("corrupt");
    std::string x(n, '\0');
    if (!is.read(x.data(), std::streamsize(n)))
      throw std::runtime_error("truncated");
    return x;
  }
  std::vector<std::string> strings() {
    std::vector<std::string> v(u());
    for (std::string& x : v)
      x = s();
    return v;
  }
};

// Everything of the model but the cavities' shells (read_cad_model has removed them already).
inline void write_model(std::ostream& os, const AFSM::Cad_model& m) {
  for (const std::string* s : {&m.path, &m.format, &m.file_unit})
    put(os, *s);
  for (double x : {m.unit_in_metres, m.sewing_tolerance, m.diagonal, m.area})
    put(os, x);
  for (std::size_t x : {m.solids, m.shells, m.faces, m.free_edges_read, m.free_edges,
                        std::size_t(m.healed), std::size_t(m.sewn), m.cavities_removed})
    put(os, std::uint64_t(x));
  put(os, std::uint64_t(m.stray_cavities.size()));
  for (const AFSM::Stray_cavity& c : m.stray_cavities) {
    put(os, std::uint64_t(c.solid));
    put(os, std::uint64_t(c.shell));
    put(os, std::uint64_t(c.faces.size()));
    for (std::size_t f : c.faces)
      put(os, std::uint64_t(f));
  }
  put(os, m.solid_names);
  put(os, m.face_names);
  BinTools::Write(m.shape, os);
}

inline AFSM::Cad_model read_model(std::istream& is) {
  Input in{is};
  AFSM::Cad_model m;
  for (std::string* s : {&m.path, &m.format, &m.file_unit})
    *s = in.s();
  for (double* x : {&m.unit_in_metres, &m.sewing_tolerance, &m.diagonal, &m.area})
    *x = in.d();
  for (std::size_t* x : {&m.solids, &m.shells, &m.faces, &m.free_edges_read, &m.free_edges})
    *x = std::size_t(in.u());
  m.healed = in.u() != 0;
  m.sewn = in.u() != 0;
  m.cavities_removed = std::size_t(in.u());
  m.stray_cavities.resize(std::size_t(in.u()));
  for (AFSM::Stray_cavity& c : m.stray_cavities) {
    c.solid = std::size_t(in.u());
    c.shell = std::size_t(in.u());
    c.faces.resize(std::size_t(in.u()));
    for (std::size_t& f : c.faces)
      f = std::size_t(in.u());
  }
  m.solid_names = in.strings();
  m.face_names = in.strings();
  BinTools::Read(m.shape, is);
  if (m.shape.IsNull())
    throw std::runtime_error("no shape");
  return m;
}

inline bool write_all(int fd, const std::string& s) {
  std::size_t done = 0;
  while (done < s.size()) {
    const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return false;
    done += std::size_t(n);
  }
  return true;
}

// In the child: the model, or the error the reader threw ('I' for a bad option).
[[noreturn]] inline void child(int fd, const std::string& path, const AFSM::Cad_read_options& o) {
  std::ostringstream os(std::ios::binary);
  try {
    const AFSM::Cad_model m = AFSM::read_cad_model(path, o);
    os.put('M');
    write_model(os, m);
  } catch (const std::invalid_argument& e) {
    os.str("");
    os.put('I');
    put(os, std::string(e.what()));
  } catch (const std::exception& e) {
    os.str("");
    os.put('E');
    put(os, std::string(e.what()));
  } catch (...) {
    os.str("");
    os.put('E');
    put(os, path + ": the reader failed");
  }
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  const bool sent = write_all(fd, os.str());
  ::close(fd);
  ::_exit(sent ? 0 : 1);
}

// In the parent: what the child sent until it closed the pipe, or until the deadline.
inline bool receive(int fd, std::chrono::steady_clock::time_point deadline, std::string& data) {
  char buffer[1 << 16];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    if (left <= 0)
      return false;
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, int(std::min<long long>(left, 1000)));
    if (r < 0 && errno == EINTR)
      continue;
    if (r < 0)
      return false;
    if (r == 0)
      continue;
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      return true; // end of file: the child is done or dead
    data.append(buffer, std::size_t(n));
  }
}

} // namespace isolated

/// Reading ran past its time and was stopped.
struct Read_timeout : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// How long reading `path` may take when the run sets no limit: two minutes, and 20 s more
/// per megabyte (OpenCASCADE reads a few megabytes a second).
inline double default_read_seconds(const std::string& path) {
  struct stat st {};
  const double mb = ::stat(path.c_str(), &st) == 0 ? double(st.st_size) / 1e6 : 0;
  return 120 + 20 * mb;
}

/// `read_cad_model(path, options)` in a child process, bounded by `seconds`. Throws what the
/// reader throws, `std::runtime_error` naming the file when the reader crashes, `Read_timeout`
/// when it runs past the time.
inline CGAL::Advancing_front_surface_mesher::Cad_model
read_cad_model_isolated(const std::string& path,
                        const CGAL::Advancing_front_surface_mesher::Cad_read_options& options,
                        double seconds) {
  namespace AFSM = CGAL::Advancing_front_surface_mesher;
  if (!std::ifstream(path).good())
    throw std::runtime_error(path + ": cannot open the file");
  int fd[2];
  if (::pipe(fd) != 0)
    return AFSM::read_cad_model(path, options); // no pipe: read here, as without isolation
  std::cout.flush();
  std::cerr.flush();
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd[0]);
    ::close(fd[1]);
    return AFSM::read_cad_model(path, options);
  }
  if (pid == 0) {
    ::close(fd[0]);
    isolated::child(fd[1], path, options);
  }
  ::close(fd[1]);
  std::string data;
  const bool finished =
      isolated::receive(fd[0],
                        std::chrono::steady_clock::now() +
                            std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                std::chrono::duration<double>(seconds)),
                        data);
  ::close(fd[0]);
  if (!finished)
    ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  const std::string format = AFSM::internal::cad_format(path);
  const std::string reader = "OpenCASCADE's " + (format.empty() ? "" : format + " ") + "reader";
  if (!finished) {
    std::ostringstream os;
    os << path << ": reading took longer than " << seconds << " s and was stopped (" << reader
       << " can loop on a malformed file)";
    throw Read_timeout(os.str());
  }
  if (WIFSIGNALED(status)) {
    if (WTERMSIG(status) == SIGINT || WTERMSIG(status) == SIGTERM)
      std::raise(WTERMSIG(status)); // interrupted while reading: as without the child
    throw std::runtime_error(path + ": " + reader + " crashed on this file (" +
                             strsignal(WTERMSIG(status)) +
                             "): it is malformed (an entity refers to one that is missing or "
                             "holds values out of range)");
  }
  std::istringstream is(data, std::ios::binary);
  const int kind = is.get();
  // The reader's own error, passed on as thrown; a message cut short says nothing.
  if (kind == 'I' || kind == 'E') {
    std::string what;
    try {
      what = isolated::Input{is}.s();
    } catch (const std::runtime_error&) {
    }
    if (!what.empty() && kind == 'I')
      throw std::invalid_argument(what);
    if (!what.empty())
      throw std::runtime_error(what);
  }
  if (kind == 'M' && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    try {
      return isolated::read_model(is);
    } catch (const std::runtime_error&) { // truncated or corrupt
    } catch (const Standard_Failure&) {   // BinTools on a truncated shape
    }
  }
  throw std::runtime_error(path + ": " + reader + " stopped without a result on this file");
}

} // namespace afsm_tool

#endif
