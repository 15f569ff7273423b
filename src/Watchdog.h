// Copyright (c) 2026 The Advancing_front_surface_mesher authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Author(s): The Advancing_front_surface_mesher authors

#ifndef CGAL_AFSM_TOOL_WATCHDOG_H
#define CGAL_AFSM_TOOL_WATCHDOG_H

// The last word of `--time-limit`. The mesher looks at the deadline between steps, but a call
// into OpenCASCADE on damaged geometry (a projection that does not converge, an approximation
// that subdivides without end) does not return to look. Past the deadline and a grace period the
// run is ended from a thread of its own: the reason on the error stream, the partial output
// removed, exit 3 (faces failed) as when the deadline stops the faces.

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <unistd.h>

namespace afsm_tool {

class Watchdog {
public:
  /// Ends the process `seconds` plus a grace (a tenth, at least 5 s) after `start`, unless
  /// destroyed before; `partial` is the file to remove then ("" for none).
  Watchdog(std::chrono::steady_clock::time_point start, double seconds, std::string input,
           std::string partial, int exit_code)
      : m_input(std::move(input)), m_partial(std::move(partial)), m_seconds(seconds),
        m_exit_code(exit_code) {
    const double grace = std::max(5.0, 0.1 * seconds);
    const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(seconds + grace));
    m_thread = std::thread([this, deadline] { watch(deadline); });
  }
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(m_mutex);
      m_done = true;
    }
    m_wake.notify_all();
    m_thread.join();
  }

private:
  void watch(std::chrono::steady_clock::time_point deadline) {
    std::unique_lock<std::mutex> lock(m_mutex);
    if (m_wake.wait_until(lock, deadline, [this] { return m_done; }))
      return;
    std::cerr << "afsm: " << m_input << ": time limit of " << m_seconds
              << " s reached inside a stage that did not stop for it (damaged geometry can "
                 "keep OpenCASCADE computing): stopped, nothing written\n";
    std::cerr.flush();
    if (!m_partial.empty())
      std::remove(m_partial.c_str());
    ::_exit(m_exit_code);
  }

  std::string m_input, m_partial;
  double m_seconds;
  int m_exit_code;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  bool m_done = false;
  std::thread m_thread;
};

} // namespace afsm_tool

#endif
