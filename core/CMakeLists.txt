# core: pure C11 + libm. One library; one folder per step of the method.
add_library(mc_core STATIC
  mesh/status.c
  mesh/mesh.c
  mesh/text.c
  mesh/deck.c
  mesh/lsdyna.c
  mesh/nastran.c
  mesh/abaqus.c
  mesh/obj.c
  mesh/stl.c
  mesh/quality.c
  mesh/sedan.c
  mesh/leaf.c
)
target_include_directories(mc_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(mc_core PUBLIC m)
if(OpenMP_C_FOUND)
  target_link_libraries(mc_core PRIVATE OpenMP::OpenMP_C)
endif()
