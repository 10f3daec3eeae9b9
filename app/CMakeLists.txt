# app: the morphcam executable and the application library the tests link.
add_library(mc_app STATIC io.c meshio.c profile_io.c pipeline.c segment.c gltf_tinygltf.cpp draw_cv.cpp image_cv.cpp
            segment_cv.cpp)
target_include_directories(mc_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mc_app PUBLIC mc_core PRIVATE TinyGLTF::TinyGLTF PkgConfig::CJSON ${OpenCV_LIBS})
target_include_directories(mc_app PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(mc_app PRIVATE _POSIX_C_SOURCE=200809L)

add_executable(morphcam main.c run.c)
target_compile_definitions(morphcam PRIVATE MC_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
find_package(Threads REQUIRED)
target_link_libraries(morphcam PRIVATE mc_app Threads::Threads)
target_compile_definitions(morphcam PRIVATE _POSIX_C_SOURCE=200809L)
