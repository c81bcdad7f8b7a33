# The `beltc` command line.
get_target_property(BELTC_EIGEN_INCLUDE Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
get_target_property(BELTC_SUNDIALS_INCLUDE SUNDIALS::cvode_shared INTERFACE_INCLUDE_DIRECTORIES)
set(BELTC_RUNTIME_INCLUDE ${PROJECT_SOURCE_DIR}/runtime/include)
set(BELTC_RUNTIME_LIBRARY $<TARGET_FILE:beltc_runtime>)
set(BELTC_LINK_LIBRARIES
  "$<TARGET_FILE:SUNDIALS::cvode_shared>;$<TARGET_FILE:SUNDIALS::nvecserial_shared>;$<TARGET_FILE:SUNDIALS::sunlinsoldense_shared>;$<TARGET_FILE:SUNDIALS::sunmatrixdense_shared>")
# The runtime's threads: a library where the C library lacks them (empty on
# glibc >= 2.34). Never -pthread: it defines _REENTRANT, and GCC then refuses
# the precompiled header (which -Winvalid-pch below would report).
if(CMAKE_THREAD_LIBS_INIT)
  string(APPEND BELTC_LINK_LIBRARIES ";${CMAKE_THREAD_LIBS_INIT}")
endif()
# The flags of every generated program, and its precompiled runtime header,
# built with exactly these flags (GCC uses a .gch only when they match).
# -Winvalid-pch: a precompiled header GCC cannot use is a warning (an error in
# the tests, which add -Werror), not a silently slower build.
set(BELTC_PROGRAM_FLAGS -std=c++20 -O2 -DNDEBUG -Wall -Wextra -Winvalid-pch ${BELTC_SANITIZE_FLAGS}
    -I${BELTC_RUNTIME_INCLUDE})
foreach(dir ${BELTC_EIGEN_INCLUDE} ${BELTC_SUNDIALS_INCLUDE})
  if(NOT dir STREQUAL "/usr/include" AND NOT dir STREQUAL "/usr/local/include")
    list(APPEND BELTC_PROGRAM_FLAGS -isystem${dir})
  endif()
endforeach()
set(BELTC_PCH_INCLUDE ${PROJECT_BINARY_DIR}/pch)
set(pch_file ${BELTC_PCH_INCLUDE}/beltc/runtime/drive.hpp.gch)
file(GLOB_RECURSE runtime_headers CONFIGURE_DEPENDS ${BELTC_RUNTIME_INCLUDE}/*.hpp)
add_custom_command(OUTPUT ${pch_file}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${BELTC_PCH_INCLUDE}/beltc/runtime
  COMMAND ${CMAKE_CXX_COMPILER} ${BELTC_PROGRAM_FLAGS} -x c++-header
          ${BELTC_RUNTIME_INCLUDE}/beltc/runtime/drive.hpp -o ${pch_file}
  DEPENDS ${runtime_headers}
  COMMENT "Precompiling the runtime header for generated programs"
  VERBATIM)
add_custom_target(beltc_runtime_pch ALL DEPENDS ${pch_file})
string(REPLACE ";" "\\;" BELTC_PROGRAM_FLAGS_ESCAPED "${BELTC_PROGRAM_FLAGS}")
set(BELTC_PROGRAM_FLAGS "${BELTC_PROGRAM_FLAGS}")
configure_file(config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/config.hpp.in2 @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/beltc/config.hpp
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/config.hpp.in2)

add_library(beltc_tools STATIC build_program.cpp commands.cpp files.cpp process.cpp program_cache.cpp)
target_include_directories(beltc_tools PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(beltc_tools PUBLIC beltc_codegen beltc_interpreter beltc_design)
target_compile_options(beltc_tools PRIVATE ${BELTC_WARNINGS})
# Generated programs link the runtime library: build it before beltc can be used.
add_dependencies(beltc_tools beltc_runtime beltc_runtime_pch)

add_executable(beltc beltc.cpp)
target_link_libraries(beltc PRIVATE beltc_tools CLI11::CLI11)
target_compile_options(beltc PRIVATE ${BELTC_WARNINGS})
