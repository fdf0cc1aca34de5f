# CGAL's heat method as a timing and accuracy comparator for `ramus bench geometry` (issues 13
# and 15 state their speed targets against it). Not part of the product or of CI: built on demand
# by tools/compare-cgal.sh where Debian's libcgal-dev is installed.
cmake_minimum_required(VERSION 3.20)
project(ramus_cgal_compare LANGUAGES CXX)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_executable(cgal_heat cgal_heat.cpp)
target_compile_features(cgal_heat PRIVATE cxx_std_17)
target_link_libraries(cgal_heat PRIVATE CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(cgal_heat PRIVATE CGAL_EIGEN3_ENABLED)
