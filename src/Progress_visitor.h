// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TOOL_PROGRESS_VISITOR_H
#define CGAL_AFSM_TOOL_PROGRESS_VISITOR_H

// The mesher visitor of the `afsm` tool: a progress bar redrawn in place on a terminal, plain
// lines (one per tenth of the faces) otherwise; an interrupt (Ctrl-C) asks the mesher to stop.

#include "Interrupt.h"

#include <CGAL/Advancing_front_surface_mesher/Mesher_visitor.h>

#include <chrono>
#include <csignal>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <vector>
#include <unistd.h>

namespace afsm_tool {

class Progress_visitor : public CGAL::Advancing_front_surface_mesher::Default_mesher_visitor {
public:
  Progress_visitor(std::size_t faces, bool quiet)
      : m_total(faces), m_quiet(quiet), m_tty(isatty(fileno(stderr)) != 0),
        m_start(std::chrono::steady_clock::now()) {}

  template <class FaceIndex>
  void on_triangle_created(FaceIndex, std::size_t, std::size_t, std::size_t) {
    if ((++m_triangles & 0xffff) == 0 && m_tty)
      draw();
  }
  template <class FaceIndex, class Status>
  void on_face_finished(FaceIndex f, const Status&) {
    // A face meshed again by the intersection repair counts once.
    if (f.id() >= m_finished.size())
      m_finished.resize(f.id() + 1, false);
    if (m_finished[f.id()])
      return;
    m_finished[f.id()] = true;
    ++m_done;
    if (m_quiet)
      return;
    if (m_tty)
      draw();
    else if (m_done == m_total || m_done * 10 / m_total != (m_done - 1) * 10 / m_total)
      std::fprintf(stderr, "afsm: %zu of %zu faces meshed, %zu triangles, %.1f s\n", m_done,
                   m_total, m_triangles, elapsed());
  }
  void on_stage_finished(const char* stage, double seconds) {
    if (m_quiet)
      return;
    if (m_tty && m_drawn)
      std::fputc('\n', stderr);
    m_drawn = false;
    std::fprintf(stderr, "afsm: %s done in %.2f s\n", stage, seconds);
  }
  bool stop_requested() const {
    if (interrupted != 0)
      return true;
    // The clock is read once every 256 steps: the check stays off the profile.
    if (m_deadline && (++m_polls & 0xff) == 0 && std::chrono::steady_clock::now() > *m_deadline)
      m_timed_out = true;
    return m_timed_out;
  }
  /// After `deadline`, every face still being meshed stops (and fails).
  void set_deadline(std::chrono::steady_clock::time_point deadline) { m_deadline = deadline; }
  bool timed_out() const { return m_timed_out; }

private:
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }
  void draw() {
    if (m_quiet)
      return;
    const int width = 30;
    const int filled = m_total ? int(width * m_done / m_total) : width;
    char bar[width + 1];
    for (int i = 0; i < width; ++i)
      bar[i] = i < filled ? '#' : '.';
    bar[width] = 0;
    std::fprintf(stderr, "\rafsm: [%s] %zu/%zu faces, %zu triangles, %.1f s", bar, m_done, m_total,
                 m_triangles, elapsed());
    m_drawn = true;
  }

  std::size_t m_total, m_done = 0, m_triangles = 0;
  std::vector<bool> m_finished;
  bool m_quiet, m_tty, m_drawn = false;
  std::chrono::steady_clock::time_point m_start;
  std::optional<std::chrono::steady_clock::time_point> m_deadline;
  mutable std::size_t m_polls = 0;
  mutable bool m_timed_out = false;
};

} // namespace afsm_tool

#endif
