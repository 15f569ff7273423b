// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TOOL_INTERRUPT_H
#define CGAL_AFSM_TOOL_INTERRUPT_H

// An interrupt (Ctrl-C, SIGTERM) asks the run to stop: the mesher polls the flag between front
// steps and faces, and the tool ends with exit 130, nothing written. Some stages do not poll (a
// curve's discretization, a repair round's re-discretization, the closing check): a process
// that has not ended `interrupt_grace_seconds` after the signal, or that gets a second one, ends
// at once, removing the temporary files it was writing. `Watchdog` does the same for
// `--time-limit` from a thread armed at the start; a signal handler cannot wake that thread
// (no condition variable is async-signal-safe), so the grace here is `alarm`'s.

#include <csignal>
#include <cstring>
#include <string>
#include <unistd.h>

namespace afsm_tool {

inline volatile std::sig_atomic_t interrupted = 0;
constexpr unsigned interrupt_grace_seconds = 5;
constexpr int interrupt_exit_code = 130;

namespace detail {
constexpr int max_partial_files = 4;
inline char partial_path[max_partial_files][4096];
inline volatile std::sig_atomic_t partial_count = 0;
} // namespace detail

inline void end_now(int) {
  for (int i = 0; i < detail::partial_count; ++i)
    unlink(detail::partial_path[i]);
  _exit(interrupt_exit_code);
}

inline void on_interrupt(int signal) {
  if (interrupted != 0)
    end_now(signal);
  interrupted = 1;
  alarm(interrupt_grace_seconds);
}

inline void install_interrupt_handlers() {
  std::signal(SIGALRM, end_now);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
}

/// While alive, `path` is removed if the process is ended at once (a stack: the innermost
/// file last). Paths too long for the table are not recorded.
class Partial_file {
public:
  explicit Partial_file(const std::string& path) {
    const int i = detail::partial_count;
    if (i < detail::max_partial_files && path.size() < sizeof(detail::partial_path[i])) {
      std::memcpy(detail::partial_path[i], path.c_str(), path.size() + 1);
      detail::partial_count = i + 1; // after the copy: the handler sees whole paths only
      m_recorded = true;
    }
  }
  ~Partial_file() {
    if (m_recorded)
      detail::partial_count = detail::partial_count - 1;
  }
  Partial_file(const Partial_file&) = delete;
  Partial_file& operator=(const Partial_file&) = delete;

private:
  bool m_recorded = false;
};

} // namespace afsm_tool

#endif
