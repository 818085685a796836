# libFuzzer harnesses (clang): the deck reader and binder, the unit parser,
# --set assignments, the sweep journal reader.
# Built by scripts/fuzz.sh with CC=clang -DCONING_FUZZ=ON.
foreach(name fuzz_deck fuzz_units fuzz_set fuzz_journal)
  add_executable(${name} ${name}.c)
  target_link_libraries(${name} PRIVATE coning)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
