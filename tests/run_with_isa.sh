#!/usr/bin/env bash
# run_with_isa.sh ISA RAYTRACE_TESTS FIGURES_TESTS CLI_TESTS: the renderer's tests, the presets'
# tests and the run tests with Embree pinned to one instruction set
# (SCREWMESH_EMBREE_CONFIG=isa=ISA, docs/cli.md), so that the narrower paths users' CPUs take are
# tested on this one. Exit 77 (ctest: skipped) when this CPU cannot execute ISA: Embree would
# run it anyway and die of an illegal instruction.
set -euo pipefail
isa=$1 raytrace_tests=$2 figures_tests=$3 cli_tests=$4
flags=" $(grep -m1 '^flags' /proc/cpuinfo | cut -d: -f2) "
need() {
  for f in "$@"; do
    [[ $flags == *" $f "* ]] || { echo "this CPU has no $f: isa=$isa skipped"; exit 77; }
  done
}
case $isa in
  sse4.2) need sse4_2 ;;
  avx) need avx ;;
  avx2) need avx2 fma ;;
  avx512) need avx512f avx512dq avx512cd avx512bw avx512vl ;;
  *) echo "run_with_isa.sh: unknown isa $isa" >&2; exit 2 ;;
esac
export SCREWMESH_EMBREE_CONFIG="isa=$isa"
"$raytrace_tests" --gtest_brief=1
"$figures_tests" --gtest_brief=1
"$cli_tests" --gtest_brief=1 --gtest_filter='CliRun*'
