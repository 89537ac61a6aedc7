# Sourced by scripts/sanitize and scripts/fuzz: installs clang's sanitizer runtimes and libomp where
# missing, and configures and builds a sanitized tree.
#   sanitized_build address|thread [TARGET ...]   builds in build-asan/ or build-tsan/ (no targets: all)
# Sets `dir` to the folder and `preload` to what the tests run with in LD_PRELOAD, and exports the
# sanitizers' options for what runs next.
sanitized_build() {
  local mode=$1
  shift
  local flags link extra=()
  source scripts/packages.sh
  install_missing clang libclang-rt-14-dev libomp-14-dev
  case $mode in
    address)
      dir=build-asan
      # fuzzer-no-link: the same objects serve the tests and the fuzz targets (RHEOMAP_FUZZ).
      flags="-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
      link="-fsanitize=address,undefined"
      extra=(-DRHEOMAP_FUZZ=ON)
      # allocator_may_return_null: C's malloc returns NULL for a size no machine has, as glibc's
      # does (libhdf5 asks for one on some damaged files, and reports the error); C++'s new still
      # stops the test.
      export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:allocator_may_return_null=1
      export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
      export LSAN_OPTIONS=suppressions=$PWD/tests/sanitizer/lsan.supp:print_suppressions=0
      # Mesa's EGL loads its software driver and unloads it at exit, before LeakSanitizer looks: what
      # the driver still holds then reads as leaks of an unknown module. Preloaded (LD_PRELOAD for
      # what runs, not for the build), it stays.
      preload=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
      [[ -f $preload ]] || preload=
      ;;
    thread)
      dir=build-tsan
      preload=
      flags="-fsanitize=thread -fno-omit-frame-pointer"
      link="-fsanitize=thread"
      # libomp's own synchronisation is invisible to TSan without its tool, libarcher.
      OMP_TOOL_LIBRARIES=$(find /usr/lib/llvm-14/lib -name libarcher.so | head -1)
      export OMP_TOOL_LIBRARIES
      export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1:suppressions=$PWD/tests/sanitizer/tsan.supp
      ;;
    *)
      echo "the sanitizer is address or thread, not '$mode'" >&2
      return 2
      ;;
  esac
  mkdir -p "$dir"
  cmake -S . -B "$dir" -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DRHEOMAP_BENCH=OFF -DRHEOMAP_TEST_TIMEOUT=7200 "${extra[@]}" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$link" >"$dir/configure.log"
  local targets=()
  (($#)) && targets=(--target "$@")
  cmake --build "$dir" -j"$(nproc)" "${targets[@]}" >"$dir/build.log" 2>&1 || {
    tail -30 "$dir/build.log"
    return 2
  }
}
