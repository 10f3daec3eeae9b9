# core: pure C11 + libm (+ LAPACKE for the DFFD's dense solve). One library; one folder per step of the method.
set(MC_CORE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/common/raster.c
  ${CMAKE_CURRENT_SOURCE_DIR}/common/polygon.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/status.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/mesh.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/text.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/deck.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/lsdyna.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/nastran.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/abaqus.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/obj.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/stl.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/quality.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/sedan.c
  ${CMAKE_CURRENT_SOURCE_DIR}/mesh/leaf.c
  ${CMAKE_CURRENT_SOURCE_DIR}/template/frame.c
  ${CMAKE_CURRENT_SOURCE_DIR}/template/contour.c
  ${CMAKE_CURRENT_SOURCE_DIR}/template/features.c
  ${CMAKE_CURRENT_SOURCE_DIR}/template/lattice.c
  ${CMAKE_CURRENT_SOURCE_DIR}/template/analyze.c
  ${CMAKE_CURRENT_SOURCE_DIR}/contour/image.c
  ${CMAKE_CURRENT_SOURCE_DIR}/contour/gvf.c
  ${CMAKE_CURRENT_SOURCE_DIR}/contour/mask.c
  ${CMAKE_CURRENT_SOURCE_DIR}/contour/snake.c
  ${CMAKE_CURRENT_SOURCE_DIR}/contour/find.c
  ${CMAKE_CURRENT_SOURCE_DIR}/morph/align.c
  ${CMAKE_CURRENT_SOURCE_DIR}/morph/assign.c
  ${CMAKE_CURRENT_SOURCE_DIR}/morph/spline.c
  ${CMAKE_CURRENT_SOURCE_DIR}/morph/dffd.c
  ${CMAKE_CURRENT_SOURCE_DIR}/morph/fit.c
)
set(MC_CORE_SOURCES ${MC_CORE_SOURCES} PARENT_SCOPE)
add_library(mc_core STATIC ${MC_CORE_SOURCES})
target_include_directories(mc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mc_core PUBLIC PkgConfig::LAPACKE m)
if(OpenMP_C_FOUND)
  target_link_libraries(mc_core PRIVATE OpenMP::OpenMP_C)
endif()
