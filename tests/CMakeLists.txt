# Tests mirror the source tree. Labels: unit, golden, fuzz (ui and hw come with their
# issues). Tests that need ../shared/data skip (exit 77) when it is absent.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)
if(DEFINED ENV{MC_SHARED_DATA})
  set(MC_SHARED_DATA "$ENV{MC_SHARED_DATA}")
else()
  get_filename_component(MC_SHARED_DATA "${CMAKE_SOURCE_DIR}/../shared/data" ABSOLUTE)
endif()
message(STATUS "morphcam tests: shared data ${MC_SHARED_DATA}")

function(mc_test name label)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE mc_app PkgConfig::CMOCKA)
  target_compile_definitions(${name} PRIVATE MC_SHARED_DATA="${MC_SHARED_DATA}"
                             MC_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label} SKIP_RETURN_CODE 77)
endfunction()

mc_test(test_mesh unit core/mesh/test_mesh.c)
mc_test(test_quality unit core/mesh/test_quality.c)
mc_test(test_codecs golden core/mesh/test_codecs.c)
mc_test(test_templates golden core/mesh/test_templates.c)
mc_test(test_gltf golden app/test_gltf.c)
mc_test(test_segment golden app/test_segment.c)
mc_test(test_template golden core/template/test_template.c)
mc_test(test_gvf golden core/contour/test_gvf.c)
mc_test(test_contour golden core/contour/test_contour.c)
target_include_directories(test_contour PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
mc_test(test_fit golden core/morph/test_fit.c)

# Truncation and corruption loop against a copy of core built with AddressSanitizer
# and UBSan, whatever the main build type.
add_library(mc_core_asan STATIC ${MC_CORE_SOURCES})
target_include_directories(mc_core_asan PUBLIC ${CMAKE_SOURCE_DIR}/core/include)
target_link_libraries(mc_core_asan PUBLIC PkgConfig::LAPACKE m)
target_compile_options(mc_core_asan PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -O1 -g)
if(OpenMP_C_FOUND)
  target_link_libraries(mc_core_asan PRIVATE OpenMP::OpenMP_C)
endif()
add_executable(test_truncation core/mesh/test_truncation.c)
target_compile_options(test_truncation PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer -g)
target_link_options(test_truncation PRIVATE -fsanitize=address,undefined)
target_link_libraries(test_truncation PRIVATE mc_core_asan PkgConfig::CMOCKA m)
target_compile_definitions(test_truncation PRIVATE MC_SHARED_DATA="${MC_SHARED_DATA}")
add_test(NAME test_truncation COMMAND test_truncation)
set_tests_properties(test_truncation PROPERTIES LABELS fuzz ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1")

# Every public header compiles as C11 and as C++17.
add_executable(test_headers_c headers.c)
target_link_libraries(test_headers_c PRIVATE mc_app)
add_executable(test_headers_cpp headers.cpp)
target_link_libraries(test_headers_cpp PRIVATE mc_app)
add_test(NAME test_headers COMMAND test_headers_cpp)
set_tests_properties(test_headers PROPERTIES LABELS unit)

# The command line on real files, with the Khronos validator on every GLB written.
add_test(NAME cli COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/app/cli.sh $<TARGET_FILE:morphcam>
         ${CMAKE_SOURCE_DIR}/tools ${MC_SHARED_DATA} ${CMAKE_CURRENT_BINARY_DIR}/cli $<TARGET_FILE:studio_frame>)
set_tests_properties(cli PROPERTIES LABELS golden SKIP_RETURN_CODE 77 TIMEOUT 600)
