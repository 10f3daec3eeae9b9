# CMake generated Testfile for 
# Source directory: /work/main/tests
# Build directory: /work/main/build/tests
# 
# This file includes the relevant testing commands required for 
# testing this directory and lists subdirectories to be tested as well.
add_test(test_mesh "/work/main/build/tests/test_mesh")
set_tests_properties(test_mesh PROPERTIES  LABELS "unit" SKIP_RETURN_CODE "77" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;12;add_test;/work/main/tests/CMakeLists.txt;16;mc_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_quality "/work/main/build/tests/test_quality")
set_tests_properties(test_quality PROPERTIES  LABELS "unit" SKIP_RETURN_CODE "77" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;12;add_test;/work/main/tests/CMakeLists.txt;17;mc_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_codecs "/work/main/build/tests/test_codecs")
set_tests_properties(test_codecs PROPERTIES  LABELS "golden" SKIP_RETURN_CODE "77" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;12;add_test;/work/main/tests/CMakeLists.txt;18;mc_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_templates "/work/main/build/tests/test_templates")
set_tests_properties(test_templates PROPERTIES  LABELS "golden" SKIP_RETURN_CODE "77" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;12;add_test;/work/main/tests/CMakeLists.txt;19;mc_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_gltf "/work/main/build/tests/test_gltf")
set_tests_properties(test_gltf PROPERTIES  LABELS "golden" SKIP_RETURN_CODE "77" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;12;add_test;/work/main/tests/CMakeLists.txt;20;mc_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_truncation "/work/main/build/tests/test_truncation")
set_tests_properties(test_truncation PROPERTIES  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1" LABELS "fuzz" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;32;add_test;/work/main/tests/CMakeLists.txt;0;")
add_test(test_headers "/work/main/build/tests/test_headers_cpp")
set_tests_properties(test_headers PROPERTIES  LABELS "unit" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;40;add_test;/work/main/tests/CMakeLists.txt;0;")
add_test(cli "sh" "/work/main/tests/app/cli.sh" "/work/main/build/app/morphcam" "/work/main/tools" "/work/shared/data" "/work/main/build/tests/cli")
set_tests_properties(cli PROPERTIES  LABELS "golden" SKIP_RETURN_CODE "77" TIMEOUT "600" _BACKTRACE_TRIPLES "/work/main/tests/CMakeLists.txt;44;add_test;/work/main/tests/CMakeLists.txt;0;")
