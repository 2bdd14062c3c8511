#!/usr/bin/env bash
# The test command: install dependencies, build (Release and ASan/UBSan), run the test suite in
# both, then fuzz the case loader for 30 s.
set -euo pipefail
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
# A rank waiting for a message yields its core: the 3- and 4-rank tests oversubscribe the 2 cores.
export OMPI_MCA_mpi_yield_when_idle=1
# The tests on 2 or more ranks (named *_npN, and cli.survive_mpi) run after the others, one at a
# time: an MPI rank beside another busy process waits a time slice for every message. Sanitized,
# dem.ranks_np2 took 103 s beside the stream of one-process tests and 22 s alone; beside a busy
# loop it had done 2 of its 7 tests in 60 s (9 s alone without leak checks).
ranks='_np[2-9]$|^cli[.]survive_mpi$'
bash scripts/install-deps.sh
# Fresh build folders are configured as unity builds (about a third less compile time; see
# scripts/build.sh); folders configured before keep their setting.
export UWBLAST_UNITY=1
bash scripts/build.sh release
# The tests' OpenMP threads wait asleep at a barrier, not spinning (libgomp spins first by
# default): ctest -j2 keeps both cores busy, and a thread spinning for a partner that waits for
# the core another test holds burns that core. The Dem, Coupler, AddedMass, ChargeBurn and
# Fluid unit tests took 48 s of CPU spinning against 12 s asleep; the same threads, the same
# results (the tests that count their threads set them).
export OMP_WAIT_POLICY=passive
# Label known_failure: checks that fail today and are tracked in an open issue (see tests/CMakeLists.txt).
# suite LABELS: the tests not labelled LABELS, the one-process tests two at a time, then the rest.
suite() {
  ctest --output-on-failure -j "$(nproc)" --timeout 900 -LE "$1" -E "$ranks" &&
    ctest --output-on-failure --timeout 900 -LE "$1" -R "$ranks"
}
(cd build && suite known_failure)
if [ "${UWBLAST_SKIP_ASAN:-0}" != 1 ]; then
  bash scripts/build.sh asan
  # Sanitized code is ~3x slower: the slow labels stay in the Release run, as do the viewer
  # tests (the outside programs that open the output are not uwblast's code).
  # Open MPI's start-up allocations are not uwblast's leaks: tests/fluid/lsan.supp.
  # intercept_tls_get_addr=0: GCC 12's LeakSanitizer tracks dynamic TLS through __tls_get_addr
  # and, on Debian 12's glibc, can record a bogus block whose scan crashes its tracer ("Tracer
  # caught signal 11" after "DTLS ... at 0x6469-0x40000756b"; seen on one resume of the small
  # blast, depending only on the memory layout). Without it LSan still scans the static TLS.
  (cd build-asan && export ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0:intercept_tls_get_addr=0 \
     UBSAN_OPTIONS=print_stacktrace=1 LSAN_OPTIONS=suppressions="$PWD/../tests/fluid/lsan.supp":print_suppressions=0 &&
     suite 'slow|viewer|known_failure')
fi
if [ "${UWBLAST_SKIP_FUZZ:-0}" != 1 ]; then
  bash scripts/fuzz.sh 30  # the case loader, a fixed budget of 30 s from the corpus
fi
echo "all tests passed"
