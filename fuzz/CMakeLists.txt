# One libFuzzer target per parser (docs/RELIABILITY.md). Each is
# fuzz_<name> built from <name>_fuzz.cpp; the rest of the build already has
# the fuzzer-no-link, ASan and UBSan flags (top CMakeLists.txt, LX_FUZZ).
function(lx_fuzz_target name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
endfunction()

lx_fuzz_target(esm lx_esm)
lx_fuzz_target(bsa lx_bsa)
lx_fuzz_target(nif lx_nif)
lx_fuzz_target(dds lx_image)
lx_fuzz_target(raster lx_image)
lx_fuzz_target(config lx_vfs)
lx_fuzz_target(cell lx_tes3 lx_sample)
lx_fuzz_target(model lx_tes3)  # the Assimp path: Collada, OBJ, glTF

# Writes the sample data set and its archive's entries as loose files, for
# the seed corpora (scripts/fuzz.sh); an ordinary program, no libFuzzer.
add_executable(lx_fuzz_sample sample_seeds.cpp)
target_link_libraries(lx_fuzz_sample PRIVATE lx_sample lx_bsa)
