# Sanitizer and fuzzing builds, off by default (scripts/sanitize.sh and scripts/fuzz.sh configure them in
# their own build directories).
#
#   -DPROMINENT_SANITIZE=address,undefined   AddressSanitizer (with LeakSanitizer) and UBSan, any report fatal
#   -DPROMINENT_SANITIZE=thread              ThreadSanitizer
#   -DPROMINENT_BUILD_FUZZERS=ON             the libFuzzer targets of test/fuzz (clang only); every object gets
#                                            libFuzzer's coverage instrumentation, so one build serves both the
#                                            sanitized test suite and the fuzz targets
#
# The flags are added to every target of the build (directory-wide): a sanitizer sees only what it
# instruments, and the library, the CLI and the tests must agree on it. A normal build adds nothing.

set(PROMINENT_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined or thread (empty: none)")
option(PROMINENT_BUILD_FUZZERS "Build the libFuzzer targets of test/fuzz (needs clang)" OFF)

if(PROMINENT_SANITIZE)
  string(REPLACE "," ";" prominent_sanitizers "${PROMINENT_SANITIZE}")
  foreach(sanitizer IN LISTS prominent_sanitizers)
    if(NOT sanitizer MATCHES "^(address|undefined|thread|leak)$")
      message(FATAL_ERROR "PROMINENT_SANITIZE: unknown sanitizer '${sanitizer}' (address, undefined, thread, leak)")
    endif()
  endforeach()
  if("thread" IN_LIST prominent_sanitizers AND "address" IN_LIST prominent_sanitizers)
    message(FATAL_ERROR "PROMINENT_SANITIZE: thread and address cannot be combined")
  endif()
  # Any report stops the program, so a test that triggers one fails instead of printing and passing.
  add_compile_options(-fsanitize=${PROMINENT_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${PROMINENT_SANITIZE})
  # Line tables only: readable stack traces without the compile time and size of full debug information.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_compile_options(-gline-tables-only)
  else()
    add_compile_options(-g1)
  endif()
  message(STATUS "prominent: sanitizers ${PROMINENT_SANITIZE}")
endif()

if(PROMINENT_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PROMINENT_BUILD_FUZZERS needs clang (configure with CXX=clang++)")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
