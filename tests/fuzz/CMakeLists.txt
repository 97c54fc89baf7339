# libFuzzer targets (configure with -DGAITKIN_BUILD_FUZZERS=ON -DCMAKE_CXX_COMPILER=clang++;
# scripts/fuzz.sh does it). Never part of scripts/test.sh.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "GAITKIN_BUILD_FUZZERS needs clang++ (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

set(GAITKIN_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)

# gaitkin_add_fuzzer(NAME src): one libFuzzer program against gaitkin::io.
function(gaitkin_add_fuzzer name src)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE gaitkin::io)
  target_compile_options(${name} PRIVATE ${GAITKIN_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${GAITKIN_FUZZ_FLAGS})
  gaitkin_project_options(${name})
endfunction()

gaitkin_add_fuzzer(fuzz_c3d fuzz_c3d.cpp)
gaitkin_add_fuzzer(fuzz_text fuzz_text.cpp)
