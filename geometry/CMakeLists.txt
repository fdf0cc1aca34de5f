# ramus::geometry — mesh, I/O, operators, solvers. Eigen and small I/O libraries only: no Vulkan,
# no engine/ (enforced here: nothing Vulkan is linked).

ramus_module_library(ramus_geometry ${CMAKE_CURRENT_SOURCE_DIR})
add_library(ramus::geometry ALIAS ramus_geometry)
target_link_libraries(ramus_geometry
    PUBLIC ramus_common Eigen3::Eigen
    PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json Threads::Threads
            meshoptimizer::meshoptimizer)
if(EXISTS /usr/include/nanoflann.hpp)
    target_compile_definitions(ramus_geometry PRIVATE RAMUS_HAVE_NANOFLANN=1)
endif()

# CHOLMOD (SuiteSparse) for the supernodal factorization of fill-heavy matrices, AMD and CAMD for
# the orderings. Debian 12 ships neither a CMake config nor a pkg-config file for them.
find_path(RAMUS_CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(RAMUS_CHOLMOD_LIBRARY cholmod REQUIRED)
find_library(RAMUS_AMD_LIBRARY amd REQUIRED)
find_library(RAMUS_CAMD_LIBRARY camd REQUIRED)
target_include_directories(ramus_geometry SYSTEM PRIVATE ${RAMUS_CHOLMOD_INCLUDE_DIR})
target_link_libraries(ramus_geometry PRIVATE ${RAMUS_CHOLMOD_LIBRARY} ${RAMUS_AMD_LIBRARY}
    ${RAMUS_CAMD_LIBRARY})
