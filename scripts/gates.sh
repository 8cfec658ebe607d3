#!/usr/bin/env bash
# segrheo quality gates, one subcommand each; .ci/run calls them after the ordinary tests.
#
#   scripts/gates.sh format          clang-format-14 would change no tracked *.cpp / *.hpp
#   scripts/gates.sh werror          build with warnings as errors (build-werror/), run ctest
#                                    (`all` builds only: the README's ctest ran the same code)
#   scripts/gates.sh sanitize        build with ASan + UBSan (build-asan/), run ctest (less the long
#                                    DEM runs of SANITIZE_SKIP); any sanitizer report, even from a
#                                    child process, fails
#   scripts/gates.sh fuzz [SECONDS]  build the libFuzzer target (build-fuzz/; `all` takes the
#                                    sanitize gate's, built with clang in build-asan/), replay
#                                    fuzz/regressions/ and fuzz/corpus/, then fuzz for SECONDS
#                                    (default 60); a crash, leak, timeout or OOM fails and its
#                                    input is saved into fuzz/regressions/
#   scripts/gates.sh threads         ThreadSanitizer on the threaded DEM tests (build-tsan/; not in
#                                    `all`)
#   scripts/gates.sh all [SECONDS]   the first four in that order; runs every gate, fails if any
#                                    failed
#
# Each gate prints its wall time. Tools: scripts/setup.sh --dev installs them.
# Environment:
#   SEGRHEO_JOBS         parallel build jobs (default 2: the machines have 2 cores)
#   SEGRHEO_WERROR_DONE  a build directory configured with SEGRHEO_WERROR=ON and -Wconversion
#                        that has been built: `all` skips the werror gate's second compile
#   SEGRHEO_WCONVERSION  0 drops -Wconversion from the werror build (default 1)
#   SEGRHEO_WERROR_CXX   compiler of the werror build (default: CMake's choice, g++)
#   SEGRHEO_SANITIZE_CXX compiler of the sanitize build (default clang++-14, else g++)
#   CLANG_FORMAT         clang-format binary (default clang-format-14)
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"
JOBS="${SEGRHEO_JOBS:-2}"

log() { printf '%s\n' "gates: $*" >&2; }
die() {
  log "$*"
  exit 1
}
have() { command -v "$1" >/dev/null 2>&1; }

# Runs "$@" in a subshell and prints how long it took, keeping its exit status. The gates do not
# rely on `set -e` (bash ignores it inside `gate || ...`, as in `all`): each step checks itself.
timed() {
  local name="$1" start status
  shift
  start=$(date +%s)
  log "== $name"
  set +e
  (
    set -e
    "$@"
  )
  status=$?
  set -e
  local took=$(($(date +%s) - start))
  if [[ $status -eq 0 ]]; then
    log "== $name: passed in ${took} s"
  else
    log "== $name: FAILED (status $status) after ${took} s"
  fi
  return "$status"
}

configure_and_build() {  # dir, then cmake arguments; BUILD_TARGET (targets, space-separated) limits the build
  local dir="$1"
  shift
  mkdir -p "$dir"
  cmake -S "$ROOT" -B "$dir" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON "$@" >"$dir/configure.log" 2>&1 ||
    {
      cat "$dir/configure.log" >&2
      die "cmake configure of $dir failed"
    }
  local targets=()
  [[ -n "${BUILD_TARGET:-}" ]] && read -r -a targets <<<"$BUILD_TARGET"
  cmake --build "$dir" -j "$JOBS" ${targets[@]+--target "${targets[@]}"} ||
    die "build of $dir failed"
}

# --- format ---------------------------------------------------------------------------------
gate_format() {
  local cf="${CLANG_FORMAT:-clang-format-14}"
  have "$cf" || die "$cf not found (scripts/setup.sh --dev)"
  local files=() bad=() f
  mapfile -t files < <(git ls-files -- '*.cpp' '*.hpp')
  [[ ${#files[@]} -gt 0 ]] || die "no tracked *.cpp / *.hpp files"
  for f in "${files[@]}"; do
    [[ -f "$f" ]] || continue  # deleted in the work tree
    if ! "$cf" --style=file --dry-run -Werror "$f" >/dev/null 2>&1; then bad+=("$f"); fi
  done
  if [[ ${#bad[@]} -gt 0 ]]; then
    log "clang-format would change ${#bad[@]} of ${#files[@]} tracked files:"
    printf '  %s\n' "${bad[@]}" >&2
    log "see the changes with: $cf --style=file --dry-run FILE; apply with: $cf -i FILE"
    return 1
  fi
  log "all ${#files[@]} tracked *.cpp / *.hpp files are formatted"
}

# --- werror ---------------------------------------------------------------------------------
# -Wall -Wextra -Wpedantic -Wshadow come from the segrheo_warnings target; SEGRHEO_WERROR=ON
# adds -Werror; -Wconversion is added here (the code is clean of it with g++ 12 and clang 14;
# SEGRHEO_WCONVERSION=0 turns it off).
gate_werror() {
  local dir="$ROOT/build-werror" args=(-DSEGRHEO_WERROR=ON -DCMAKE_BUILD_TYPE=Release)
  [[ -n "${SEGRHEO_WERROR_CXX:-}" ]] && args+=(-DCMAKE_CXX_COMPILER="$SEGRHEO_WERROR_CXX")
  if [[ "${SEGRHEO_WCONVERSION:-1}" == 1 ]]; then
    args+=("-DCMAKE_CXX_FLAGS=-Wconversion")
  else
    args+=("-DCMAKE_CXX_FLAGS=")
  fi
  configure_and_build "$dir" "${args[@]}" || return 1
  # -Werror and -Wconversion change diagnostics, not code: after the README's test run of the
  # same sources (CI, `all`) the tests would run the same program a second time.
  [[ "${WERROR_BUILD_ONLY:-0}" == 1 ]] && return 0
  ctest --test-dir "$dir" --output-on-failure -j "$JOBS"
}

# --- sanitize -------------------------------------------------------------------------------
# Left out under the sanitizers (they still run in the README's ctest and the werror gate): long
# DEM runs, 17-56 s each under ASan, whose code is covered by shorter tests here (the protocol
# and its resume by IntruderProtocol.ResumedRunGivesTheSameTrajectories, which holds, releases
# and tracks as HoldReleaseAndTrack does, the engine by the collision, list and OpenMP tests; --set
# on a DEM case by CaseOverrides.*). The Python module is not built here: its tests run the
# interpreter, which is not instrumented.
SANITIZE_SKIP='CalibratePausedAndResumedEqualsUninterrupted|BumpyBase.IsReproducibleForASeed|'\
'RheologySweep.InclinesGiveBulkFriction|TinyChute.FlowsDownA25DegreeIncline|'\
'DepthProfiles.StressRatioOfASteadyLayer|ChuteScene.CollapsesOntoTheBase|'\
'LammpsCalibrationTest.PressureNearTheBase|ChuteScene.WellMixedStartMixesGrainByGrain|'\
'CalibrateWithSetRecordsTheCaseItRan|IntruderProtocol.HoldReleaseAndTrack'
gate_sanitize() {
  local dir="$ROOT/build-asan" cxx="${SEGRHEO_SANITIZE_CXX:-}"
  if [[ -z "$cxx" ]]; then
    if have clang++-14; then cxx="clang++-14"; else cxx="g++"; fi
  fi
  # With clang the same build also makes the libFuzzer binary (the library then carries the
  # fuzzer's coverage instrumentation too): ctest's fuzz_regressions replays the saved inputs
  # through it, and `all` fuzzes with it instead of compiling the library a third time.
  local fuzz=OFF
  [[ "$cxx" == *clang* ]] && fuzz=ON
  configure_and_build "$dir" -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DSEGRHEO_SANITIZE=address,undefined -DSEGRHEO_WERROR=OFF -DSEGRHEO_BUILD_PYTHON=OFF \
    -DSEGRHEO_BUILD_FUZZ="$fuzz" || return 1

  # Reports go to files as well as failing the process: a report from a child process (the CLI
  # tests run the sanitized segrheo binary) whose exit status a test does not check still fails
  # the gate. exitcode=86 keeps a report from passing for the CLI's own exit status 1.
  local reports="$dir/sanitizer-reports"
  rm -rf "$reports"
  mkdir -p "$reports" || return 1
  local status=0
  ASAN_OPTIONS="detect_leaks=1:halt_on_error=1:exitcode=86:log_path=$reports/report" \
    UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1:exitcode=86:log_path=$reports/report" \
    LSAN_OPTIONS="exitcode=86" \
    ctest --test-dir "$dir" --output-on-failure -j "$JOBS" -E "$SANITIZE_SKIP" || status=$?
  if compgen -G "$reports/*" >/dev/null; then
    log "sanitizer reports:"
    local r
    for r in "$reports"/*; do
      printf -- '--- %s\n' "$r" >&2
      cat "$r" >&2
    done
    return 1
  fi
  return "$status"
}

# --- fuzz -----------------------------------------------------------------------------------
gate_fuzz() {
  local seconds="${1:-60}"
  [[ "$seconds" =~ ^[0-9]+$ ]] || die "fuzz: SECONDS must be a whole number, got '$seconds'"
  have clang++-14 || die "clang++-14 not found (scripts/setup.sh --dev)"
  local dir="$ROOT/build-fuzz"
  if [[ -n "${SEGRHEO_FUZZ_BUILT:-}" && -x "$SEGRHEO_FUZZ_BUILT/fuzz/case_loader_fuzzer" ]]; then
    dir="$SEGRHEO_FUZZ_BUILT"  # `all`: the sanitize gate's build, made from this tree just now
    log "fuzz: the libFuzzer binary of $dir"
  else
    BUILD_TARGET=case_loader_fuzzer configure_and_build "$dir" -DCMAKE_CXX_COMPILER=clang++-14 \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEGRHEO_BUILD_FUZZ=ON -DSEGRHEO_SANITIZE=address,undefined \
      -DSEGRHEO_BUILD_TESTS=OFF -DSEGRHEO_WERROR=OFF || return 1
  fi
  local fuzzer="$dir/fuzz/case_loader_fuzzer"
  [[ -x "$fuzzer" ]] || die "fuzz: $fuzzer was not built"

  export ASAN_OPTIONS="detect_leaks=1:halt_on_error=1"
  export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  local common=(-timeout=5 -rss_limit_mb=2048 -max_len=16384)

  # 1. Every saved input: the regressions and the seeds, each run once.
  local inputs=() f
  for f in fuzz/regressions/* fuzz/corpus/*; do
    [[ -f "$f" && "$(basename "$f")" != README* ]] && inputs+=("$f")
  done
  log "replaying ${#inputs[@]} saved inputs (fuzz/regressions/, fuzz/corpus/)"
  if ! "$fuzzer" "${common[@]}" "${inputs[@]}" >"$dir/replay.log" 2>&1; then
    tail -n 60 "$dir/replay.log" >&2
    log "FAIL: a saved input breaks the loader's contract (full log: $dir/replay.log)"
    return 1
  fi

  # 2. The bounded run, on a scratch copy of the corpus so that the tree stays as it is.
  local work
  work="$(mktemp -d "${TMPDIR:-/tmp}/segrheo-fuzz.XXXXXX")"
  mkdir -p "$work/corpus" "$work/artifacts" || return 1
  cp fuzz/corpus/* "$work/corpus/" || return 1
  log "fuzzing for ${seconds} s (scratch: $work)"
  local status=0
  timeout --signal=KILL $((seconds + 300)) \
    "$fuzzer" "${common[@]}" -max_total_time="$seconds" -dict=fuzz/case.dict \
    -artifact_prefix="$work/artifacts/" -print_final_stats=1 "$work/corpus" \
    >"$work/fuzz.log" 2>&1 || status=$?
  local execs
  execs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/fuzz.log" | tail -n 1)"
  log "fuzz: ${execs:-?} executions in ${seconds} s, corpus $(find "$work/corpus" -type f | wc -l) inputs"
  grep -E '^#[0-9]+[[:space:]]' "$work/fuzz.log" | tail -n 1 >&2 || true  # coverage reached

  local found=()
  for f in "$work"/artifacts/*; do [[ -f "$f" ]] && found+=("$f"); done
  if [[ $status -ne 0 || ${#found[@]} -gt 0 ]]; then
    tail -n 80 "$work/fuzz.log" >&2
    mkdir -p fuzz/regressions
    for f in "${found[@]}"; do cp "$f" fuzz/regressions/ || log "cannot copy $f"; done
    log "FAIL: the fuzzer found a problem (exit status $status; full log: $work/fuzz.log)"
    if [[ ${#found[@]} -gt 0 ]]; then
      log "saved into fuzz/regressions/ (commit them with the fix; each is a regression test):"
      for f in "${found[@]}"; do printf '  fuzz/regressions/%s\n' "$(basename "$f")" >&2; done
      log "reproduce: $fuzzer fuzz/regressions/$(basename "${found[0]}")"
    fi
    return 1
  fi
  rm -rf "$work"
}

# --- threads (not in `all`: another full build) ---------------------------------------------
# ThreadSanitizer on the threaded DEM run (Simulation::run's parallel region: the split list
# build, the force arrays and border terms, the barriers and work claims, errors raised inside
# it) and on SpinBarrier and WorkClaims alone. clang with LLVM's libomp and its TSan tool
# (archer), which tells TSan about OpenMP's own barriers; reports from inside libomp itself (not
# instrumented: one on its own mutex initialisation) are left to the log, a race with an access in
# segrheo code fails (TSan's own exit code is off: the tests' status is their own).
gate_threads() {
  have clang++-14 || die "clang++-14 not found (scripts/setup.sh --dev)"
  local archer=/usr/lib/llvm-14/lib/libarcher.so
  [[ -f "$archer" ]] || die "$archer not found (libomp-14-dev)"
  local dir="$ROOT/build-tsan" log
  BUILD_TARGET="test_dem_openmp test_dem_chute test_dem_thread_sync" configure_and_build "$dir" \
    -DCMAKE_CXX_COMPILER=clang++-14 -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSEGRHEO_SANITIZE=thread \
    -DSEGRHEO_WERROR=OFF || return 1
  log="$dir/tsan.log"
  : >"$log"
  local status=0
  export OMP_TOOL_LIBRARIES="$archer" TSAN_OPTIONS="halt_on_error=0:exitcode=0"
  "$dir/tests/dem/test_dem_openmp" >>"$log" 2>&1 || status=1
  "$dir/tests/dem/test_dem_chute" '--gtest_filter=*BlowUp*' >>"$log" 2>&1 || status=1
  "$dir/tests/dem/test_dem_thread_sync" >>"$log" 2>&1 || status=1
  # A race is ours when one of its two accesses happens in segrheo code: the first frame of the
  # access's stack outside the standard library (std::, __gnu_cxx::) is a segrheo one. libomp's
  # own mutex report has segrheo frames only further down (the region that starts the team).
  if awk '/^ +(Previous )?([Aa]tomic )?([Rr]ead|[Ww]rite) of size/ { look = 1; next }
          look && /^ +#[0-9]+ / { if ($0 ~ /segrheo::/) ours = 1; else if ($0 ~ /(std|__gnu_cxx)::/) next; look = 0 }
          END { exit ours ? 0 : 1 }' "$log"; then
    grep -B2 -A30 'WARNING: ThreadSanitizer' "$log" >&2
    log "threads: a data race in segrheo code (full log: $log)"
    return 1
  fi
  log "threads: $(grep -c 'WARNING: ThreadSanitizer' "$log") report(s), none in segrheo code"
  return "$status"
}

# --- all ------------------------------------------------------------------------------------
gate_all() {
  local failed=() g
  timed format gate_format || failed+=(format)
  if [[ -n "${SEGRHEO_WERROR_DONE:-}" && -f "$SEGRHEO_WERROR_DONE/CMakeCache.txt" ]] &&
    grep -q '^SEGRHEO_WERROR:BOOL=ON' "$SEGRHEO_WERROR_DONE/CMakeCache.txt" &&
    grep -q '^CMAKE_CXX_FLAGS:STRING=.*-Wconversion' "$SEGRHEO_WERROR_DONE/CMakeCache.txt"; then
    log "== werror: done by the build in $SEGRHEO_WERROR_DONE (SEGRHEO_WERROR=ON, -Wconversion)"
  else
    WERROR_BUILD_ONLY=1 timed werror gate_werror || failed+=(werror)
  fi
  local fuzz_built=""
  if timed sanitize gate_sanitize; then fuzz_built="$ROOT/build-asan"; else failed+=(sanitize); fi
  SEGRHEO_FUZZ_BUILT="$fuzz_built" timed fuzz gate_fuzz "${1:-60}" || failed+=(fuzz)
  if [[ ${#failed[@]} -gt 0 ]]; then
    log "failed gates: ${failed[*]}"
    return 1
  fi
  log "all gates passed"
}

case "${1:-}" in
  format | werror | sanitize | threads)
    timed "$1" "gate_$1"
    ;;
  fuzz)
    timed fuzz gate_fuzz "${2:-60}"
    ;;
  all)
    timed all gate_all "${2:-60}"
    ;;
  *)
    sed -n '2,16p' "$0" >&2
    exit 64
    ;;
esac
