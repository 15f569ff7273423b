#!/bin/bash
# Copyright (c) 2026 The Advancing_front_surface_mesher authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# An interrupted run (SIGTERM, as from `timeout` or a batch system) ends within the tool's grace
# time with exit 130 and leaves no mesh and no temporary file; a second signal ends it at once.
# usage: run_interrupt.sh AFSM MODEL WORKDIR
set -u
afsm=$1 model=$2 work=$3
rm -rf "$work" && mkdir -p "$work" || exit 1
grace=5 # interrupt_grace_seconds in src/Interrupt.h

# A run long enough to be interrupted while meshing: the model at a thousandth of its diagonal.
run() {
  "$afsm" mesh "$model" --relative-size 0.001 -o "$work/$1.msh" --report "$work/$1.json" -q &
  pid=$!
}
check() { # name, signals sent, longest wait in seconds
  local start=$SECONDS
  wait "$pid"
  local rc=$? took=$((SECONDS - start))
  echo "$1: exit $rc after $took s"
  [ "$rc" = 130 ] || { echo "FAIL $1: exit $rc, expected 130"; exit 1; }
  [ "$took" -le "$2" ] || { echo "FAIL $1: took $took s, more than $2 s"; exit 1; }
  if ls "$work/$1.msh"* >/dev/null 2>&1; then
    echo "FAIL $1: left $(ls "$work/$1.msh"*)"
    exit 1
  fi
}

run once
sleep 2
kill -0 "$pid" 2>/dev/null || { echo "FAIL: the run ended before it could be interrupted"; exit 1; }
kill -TERM "$pid" 2>/dev/null
check once $((grace + 2))
grep -q '"interrupted": true' "$work/once.json" 2>/dev/null ||
  echo "note: no report (the run was ended by the grace timer)"

run twice
sleep 2
kill -TERM "$pid" 2>/dev/null
sleep 0.2
kill -TERM "$pid" 2>/dev/null
check twice 2
echo "PASSED"
