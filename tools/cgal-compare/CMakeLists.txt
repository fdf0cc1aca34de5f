# CGAL's heat method as a timing and accuracy comparator for `ramus bench geometry` (issues 13
# and 15 state their speed targets against it). Not part of the product or of CI: built on demand
# by tools/compare-cgal.sh where Debian's libcgal-dev is installed.
cmake_minimum_required(VERSION 3.20)
project(ramus_cgal_compare LANGUAGES CXX)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_executable(cgal_heat cgal_heat.cpp)

# The same with CGAL's φ regularization taken out: its build() adds an absolute 1e-8 per face
# corner to the cotan matrix's diagonal, which pulls long distances down by an amount that grows
# with the vertex count (tests/geometry/geodesic_reference_test.cpp). A copy of its
# Heat_method_3 headers with 1e-16 instead, found before the installed ones.
find_path(CGAL_HEAT_METHOD_HEADER CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h
          HINTS ${CGAL_INCLUDE_DIRS} REQUIRED)
set(patched ${CMAKE_CURRENT_BINARY_DIR}/unregularized)
file(COPY ${CGAL_HEAT_METHOD_HEADER}/CGAL/Heat_method_3 DESTINATION ${patched}/CGAL)
file(READ ${patched}/CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h heat_method)
string(REGEX REPLACE "add_coef\\(([ijk]),([ijk]), 1e-8\\)" "add_coef(\\1,\\2, 1e-16)" patched_method
       "${heat_method}")
if(patched_method STREQUAL heat_method)
    message(FATAL_ERROR "cgal-compare: CGAL's 1e-8 diagonal term was not found to patch")
endif()
file(WRITE ${patched}/CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h "${patched_method}")
add_executable(cgal_heat_unregularized cgal_heat.cpp)
target_include_directories(cgal_heat_unregularized BEFORE PRIVATE ${patched})

foreach(target cgal_heat cgal_heat_unregularized)
    target_compile_features(${target} PRIVATE cxx_std_17)
    target_link_libraries(${target} PRIVATE CGAL::CGAL Eigen3::Eigen)
    target_compile_definitions(${target} PRIVATE CGAL_EIGEN3_ENABLED)
endforeach()
