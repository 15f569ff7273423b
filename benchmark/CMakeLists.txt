# SPDX-License-Identifier: GPL-3.0-or-later
# Benchmarks are added here with the mesher (AFSM_BUILD_BENCHMARKS=ON).
