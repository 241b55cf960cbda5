# WRI.so, the WRI element for an existing OpenSees build (docs/opensees-plugin.md): compiled
# against that build's own SRC/ headers (DEVELOPER/core is stale: wrong Element layout) and
# linked with the same kernel objects as wrisees. No OpenSees library is linked: the host
# executable provides every OpenSees symbol at load time (it must be linked with -rdynamic).
set(OPS_SRC ${WRISEES_OPENSEES_SRC}/SRC)
if(NOT EXISTS ${OPS_SRC}/element/Element.h OR NOT EXISTS ${OPS_SRC}/api/elementAPI.h)
  message(FATAL_ERROR "WRISEES_OPENSEES_SRC=${WRISEES_OPENSEES_SRC}: no SRC/element/Element.h and "
    "SRC/api/elementAPI.h there; give the root of the OpenSees source tree the host was built from")
endif()
add_library(WRI MODULE OPS_WRI.cpp WRIOpenSees.cpp)
set_target_properties(WRI PROPERTIES PREFIX "" SUFFIX ".so" OUTPUT_NAME WRI
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
set(OPS_INCLUDES
  ${OPS_SRC} ${OPS_SRC}/api ${OPS_SRC}/element ${OPS_SRC}/matrix ${OPS_SRC}/domain/node
  ${OPS_SRC}/domain/domain ${OPS_SRC}/domain/component ${OPS_SRC}/domain/load
  ${OPS_SRC}/domain/pattern ${OPS_SRC}/domain/constraints ${OPS_SRC}/tagged
  ${OPS_SRC}/tagged/storage ${OPS_SRC}/actor/actor ${OPS_SRC}/actor/channel
  ${OPS_SRC}/actor/message ${OPS_SRC}/actor/objectBroker ${OPS_SRC}/handler
  ${OPS_SRC}/recorder/response ${OPS_SRC}/renderer ${OPS_SRC}/material
  ${OPS_SRC}/material/uniaxial ${OPS_SRC}/material/nD ${OPS_SRC}/material/section
  ${OPS_SRC}/coordTransformation ${OPS_SRC}/damping ${OPS_SRC}/utility
  ${OPS_SRC}/system_of_eqn ${OPS_SRC}/system_of_eqn/linearSOE ${OPS_SRC}/graph/graph
  ${OPS_SRC}/analysis/handler)
target_include_directories(WRI PRIVATE ${OPS_INCLUDES})
# The host's definitions (its CMake build compiles every object with these).
target_compile_definitions(WRI PRIVATE _LINUX _UNIX _TCL85)
# OpenSees' headers are not -Wextra clean; they are not ours to fix.
target_compile_options(WRI PRIVATE -Wno-unused-parameter -Wno-overloaded-virtual)
target_link_libraries(WRI PRIVATE wrikernel)
# The plugin's own (Eigen, kernel) references bind to its own definitions, never to same-named
# template instances the host executable exports.
target_link_options(WRI PRIVATE -Wl,-Bsymbolic -Wl,--no-undefined-version)

# WRIUmfPack.so: `system WRIUmfPack` (docs/opensees-plugin.md §4b). OpenSees loads a system
# named X from X.so, so it is its own module. It calls the host's UMFPACK (every OpenSees build
# has one, exported with the rest) through the header of the same tree, falling back to the
# SuiteSparse headers on this machine; it links no UMFPACK of its own.
add_library(WRIUmfPack MODULE WRIUmfPackSOE.cpp)
set_target_properties(WRIUmfPack PROPERTIES PREFIX "" SUFFIX ".so" OUTPUT_NAME WRIUmfPack
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(EXISTS ${WRISEES_OPENSEES_SRC}/OTHER/UMFPACK/umfpack.h)
  set(OPS_UMFPACK_INCLUDES ${WRISEES_OPENSEES_SRC}/OTHER/UMFPACK ${WRISEES_OPENSEES_SRC}/OTHER/AMD)
else()
  set(OPS_UMFPACK_INCLUDES /usr/include/suitesparse)
endif()
target_include_directories(WRIUmfPack PRIVATE ${OPS_INCLUDES} ${OPS_UMFPACK_INCLUDES})
target_compile_definitions(WRIUmfPack PRIVATE _LINUX _UNIX _TCL85)
target_compile_options(WRIUmfPack PRIVATE -Wno-unused-parameter -Wno-overloaded-virtual)
target_link_libraries(WRIUmfPack PRIVATE Eigen3::Eigen)
target_link_options(WRIUmfPack PRIVATE -Wl,-Bsymbolic)
