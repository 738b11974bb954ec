#!/usr/bin/env bash
# The engine's unit tests built with AddressSanitizer + UndefinedBehaviorSanitizer
# (ADIT_SANITIZE) and run with LeakSanitizer on: a memory error, undefined behaviour or a leak
# fails the test that caused it. README command 2 (packaging/test.sh, what CI runs) runs the
# modules that read what users bring (core, io, bundle, review); `sanitize.sh --all` builds and
# runs every unit test program (a longer, nightly run). Then tests/concurrency's program (studio
# jobs running steps on several threads at once, the project lock raced by threads, the
# correction worker, core::Progress) is built with ThreadSanitizer (ADIT_SANITIZE_THREAD) and
# run: a data race, a lock-order inversion or a lock misuse fails it.
#   ADIT_SANITIZE_BUILD_DIR   build folder (default: <repo>/build-asan)
#   ADIT_TSAN_BUILD_DIR       ThreadSanitizer build folder (default: <repo>/build-tsan)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ADIT_SANITIZE_BUILD_DIR:-$root/build-asan}
tsan_build=${ADIT_TSAN_BUILD_DIR:-$root/build-tsan}

programs=(adit_core_tests adit_io_files_tests adit_io_ros_tests adit_bundle_tests adit_review_tests)
if [[ "${1:-}" == "--all" ]]; then
  mapfile -t programs < <(grep -ho 'adit_gtest(adit_[a-z_]*' "$root"/tests/CMakeLists.txt "$root"/tests/engine/io/*.cmake |
                          sed 's/adit_gtest(//')
fi

bash "$root/packaging/install-deps.sh"
cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DADIT_SANITIZE=ON -DADIT_BUILD_GUI=OFF \
      -DADIT_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" --parallel "$(nproc)" $(printf -- '--target %s ' "${programs[@]}")

# Every finding stops its program with a report; leaks are reported at exit. The programs run
# two at a time from where ctest runs them.
export ASAN_OPTIONS=detect_leaks=1:halt_on_error=1:strict_string_checks=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
# The million-message bag takes half a minute without the sanitizers; its reader code is the
# same as the other bag tests'.
export GTEST_FILTER=-BagLimits.AMillionTinyMessagesAreIndexedAndStreamedWhole
cd "$build/tests"
printf '%s\n' "${programs[@]}" |
  xargs -P "$(nproc)" -I{} sh -c './{} --gtest_brief=1 > {}.sanitize.log 2>&1 || { cat {}.sanitize.log; echo "{}: FAILED under the sanitizers"; exit 255; }'
echo "sanitizers: ${#programs[@]} unit test programs passed with ASan, UBSan and LeakSanitizer"

# ThreadSanitizer. Its suppressions (third-party libraries only) are built into the program
# (tests/concurrency/main.cpp); halt_on_error makes the first report fail the run.
cmake -S "$root" -B "$tsan_build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DADIT_SANITIZE_THREAD=ON -DADIT_BUILD_GUI=OFF \
      -DADIT_BUILD_BENCH=OFF >/dev/null
cmake --build "$tsan_build" --parallel "$(nproc)" --target adit_concurrency_tests
cd "$tsan_build/tests/concurrency"
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 ./adit_concurrency_tests --gtest_brief=1 >tsan.log 2>&1 ||
  { cat tsan.log; echo "adit_concurrency_tests: FAILED under ThreadSanitizer"; exit 1; }
echo "sanitizers: adit_concurrency_tests passed with ThreadSanitizer"
